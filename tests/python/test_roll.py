"""Roll model, simulation, Poincare maps and sweeps from Python, checked
against scipy's DOP853 and closed forms."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from capsize import roll


def reference(model_rhs, y0, t_eval):
    sol = solve_ivp(
        lambda t, y: model_rhs(t, y[0], y[1]),
        (t_eval[0], t_eval[-1]),
        y0,
        method="DOP853",
        rtol=1e-12,
        atol=1e-13,
        t_eval=t_eval,
    )
    assert sol.success
    return sol.y


def escape_rhs(zeta, f, om):
    return lambda t, x, v: (v, f * math.cos(om * t) - 2 * zeta * v - x + x * x)


def test_simulate_matches_scipy_dop853_escape():
    m = roll.Model.escape(zeta=0.05, forcing=0.06, omega=0.85)
    r = m.simulate(y0=(0.1, 0.0), periods=30, samples_per_period=0, rtol=1e-10, atol=1e-12)
    assert r["stop"] == "end_time"
    assert isinstance(r["tau"], np.ndarray) and r["tau"].shape == r["x"].shape == r["xdot"].shape
    ref = reference(escape_rhs(0.05, 0.06, 0.85), [0.1, 0.0], r["tau"])
    assert np.max(np.abs(r["x"] - ref[0])) < 1e-8
    assert np.max(np.abs(r["xdot"] - ref[1])) < 1e-8


def test_simulate_matches_scipy_seventh_order_with_nonlinear_damping():
    a1, a2 = 1.5, 1.0
    m = roll.Model.seventh_order(a1=a1, a2=a2, zeta=0.04, forcing=0.2, omega=1.1, d2=0.05, psi0_deg=30.0)
    c7 = -1 - a1 + a2

    def rhs(t, x, v):
        r = x + a1 * x**3 - a2 * x**5 + c7 * x**7
        return (v, 0.2 * math.cos(1.1 * t + math.radians(30.0)) - 0.08 * v - 0.05 * abs(v) * v - r)

    for t, x, v in [(0.3, 0.2, -0.1), (2.0, -0.5, 0.4)]:
        assert np.allclose(m.rhs(t, x, v), rhs(t, x, v), rtol=1e-14, atol=1e-15)
    r = m.simulate(y0=(0.0, 0.0), periods=20, samples_per_period=16, rtol=1e-11, atol=1e-13)
    ref = reference(rhs, [0.0, 0.0], r["tau"])
    # Interpolated samples: dense output error dominates, still ~1e-9.
    assert np.max(np.abs(r["x"] - ref[0])) < 1e-7


def test_linear_oscillator_exact_solution():
    zeta, f, om = 0.1, 0.2, 0.7
    m = roll.Model.polynomial([0.0, 1.0], zeta=zeta, forcing=f, omega=om)
    r = m.simulate(y0=(0.0, 0.0), periods=10, stroboscopic=True, rtol=1e-11, atol=1e-13)
    t = r["tau"]
    den = (1 - om**2) ** 2 + (2 * zeta * om) ** 2
    a, b = f * (1 - om**2) / den, f * 2 * zeta * om / den
    wd = math.sqrt(1 - zeta**2)
    # x = e^{-zeta t}(C cos wd t + D sin wd t) + a cos om t + b sin om t with x(0)=x'(0)=0.
    c = -a
    d = (zeta * c - b * om) / wd
    exact = np.exp(-zeta * t) * (c * np.cos(wd * t) + d * np.sin(wd * t)) + a * np.cos(om * t) + b * np.sin(om * t)
    assert np.allclose(t, np.arange(len(t)) * m.period, rtol=0, atol=1e-12)
    assert np.max(np.abs(r["x"] - exact)) < 1e-9


def test_events_zero_crossings_and_capsize():
    m = roll.Model.polynomial([0.0, 1.0], zeta=0.0, forcing=0.0, omega=1.0)
    r = m.simulate(y0=(1.0, 0.0), tau_end=10.0, zero_crossings=True, capsize=False, rtol=1e-12, atol=1e-14)
    taus = np.array([e["tau"] for e in r["events"] if e["kind"] == "x = 0"])
    assert np.max(np.abs(taus - (np.pi / 2 + np.pi * np.arange(len(taus))))) < 1e-10
    hard = roll.Model.escape(zeta=0.05, forcing=0.3, omega=0.85)
    r = hard.simulate(periods=50)
    assert r["stop"] == "capsize"
    assert abs(r["y_final"][0] - 1.0) < 1e-9
    r = hard.simulate(periods=50, x_cap=0.5)
    assert abs(abs(r["y_final"][0]) - 0.5) < 1e-9


def test_poincare_period_one_and_floquet_product():
    m = roll.Model.escape(zeta=0.05, forcing=0.06, omega=0.85)
    p = m.poincare()
    assert p["outcome"] == "periodic" and p["period"] == 1 and p["stable"]
    mu = p["multipliers"]
    assert abs(mu[0] * mu[1] - math.exp(-2 * math.pi * 0.1 / 0.85)) < 1e-8
    # The refined fixed point maps to itself under scipy's DOP853.
    y = p["orbit_points"][0]
    ref = reference(escape_rhs(0.05, 0.06, 0.85), list(y), np.array([0.0, m.period]))
    assert np.max(np.abs(ref[:, -1] - y)) < 1e-7


def test_poincare_period_two_in_the_cascade():
    m = roll.Model.escape(zeta=0.05, forcing=0.103, omega=0.85)
    # Follow the resonant branch up from F = 0.07 (from rest), then iterate.
    s = m.sweep(list(np.linspace(0.07, 0.103, 34)), direction="up")
    assert not s["escaped"].any()
    y0 = tuple(s["points"][-1][-1])
    p = m.poincare(y0=y0)
    assert p["outcome"] == "periodic" and p["period"] == 2
    assert p["orbit_points"].shape == (2, 2) and p["stable"]
    mu = p["multipliers"]
    assert abs(mu[0] * mu[1] - math.exp(-2 * 2 * math.pi * 0.1 / 0.85)) < 1e-8


def test_sweep_shows_period_doubling_and_escape():
    m = roll.Model.escape(zeta=0.05, forcing=0.06, omega=0.85)
    values = np.linspace(0.09, 0.1095, 60)
    s = m.sweep(list(values), parameter="forcing", direction="up", y0=(0.0, 0.0))
    periods = set(int(p) for p in s["period"])
    assert {1, 2, 4} <= periods
    assert s["escaped"][-1]
    assert s["section_x"].shape == s["section_value"].shape


def test_ship_scaling():
    w, gm, i, b = 3.0e6 * 9.81, 1.2, 7.5e7, 2.0e6
    d = roll.ship_scaling(w, gm, i, b, 60.0, wave_slope=0.05, omega_wave=0.5)
    assert math.isclose(d["omega0"], math.sqrt(w * gm / i))
    assert math.isclose(d["two_zeta"], b / math.sqrt(w * gm * i))
    om = 0.5 / d["omega0"]
    assert math.isclose(d["forcing"], 0.05 * om**2 / math.radians(60.0))


def test_bad_inputs_raise_value_error():
    with pytest.raises(ValueError):
        roll.Model.escape(zeta=-0.1)
    with pytest.raises(ValueError):
        roll.Model.escape(omega=0.0)
    with pytest.raises(ValueError):
        roll.Model.seventh_order(a1=float("nan"))
    # An inadmissible seventh-order curve is refused saying why (the
    # admissible region of capsize.design): x = 1 no saddle, a zero inside.
    with pytest.raises(ValueError, match="not admissible.*not a saddle"):
        roll.Model.seventh_order(a1=0.0, a2=3.5)
    with pytest.raises(ValueError, match="not admissible.*zero at x ="):
        roll.Model.seventh_order(a1=-5.0, a2=-7.5)
    roll.Model.seventh_order(a1=0.0, a2=2.9)
    m = roll.Model.escape()
    with pytest.raises(ValueError):
        m.simulate(rtol=0.0)
    with pytest.raises(ValueError):
        m.simulate(y0=(float("nan"), 0.0))
    with pytest.raises(ValueError):
        m.sweep([0.1], parameter="zeta")
    with pytest.raises(ValueError):
        m.sweep([])
    with pytest.raises(ValueError):
        m.poincare(max_period=0)
    with pytest.raises(ValueError):
        roll.ship_scaling(-1.0, 1.0, 1.0, 0.0, 60.0)
    with pytest.raises(ValueError):
        roll.Model.from_gz([0.0, 10.0], [0.0, 0.1], 1.0)


def test_seventh_order_sweep_breaks_symmetry_and_doubles():
    m = roll.Model.seventh_order(1.5, 1.0, zeta=0.05, forcing=0.1, omega=1.1)
    s = m.sweep(list(np.linspace(0.02, 0.329, 120)), direction="up")
    assert {1, 2} <= set(int(p) for p in s["period"])
    # Symmetric restoring: the escape bounds are the saddles at +-1.
    assert np.all(np.abs(s["section_x"]) < 1.0)
