"""Safe basins and integrity from Python, checked against scipy and closed forms."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from capsize import roll


def test_basin_arrays_and_metadata():
    m = roll.Model.escape(zeta=0.05, forcing=0.07, omega=0.85)
    b = roll.basin(m, nx=61, nv=51, cycles=16)
    assert b.classes.shape == (51, 61) and b.classes.dtype == np.uint8
    assert b.capsize_cycle.shape == (51, 61) and b.capsize_cycle.dtype == np.uint32
    assert set(np.unique(b.classes)) <= {0, 1}  # the escape equation capsizes only to x > 0
    assert np.all((b.capsize_cycle == 0) == (b.classes == 0))
    assert b.capsize_cycle.max() <= 16
    assert b.x.shape == (61,) and b.xdot.shape == (51,)
    assert np.isclose(b.x[0], -1.0 + 2.2 / 61 / 2) and np.isclose(b.xdot[-1], 1.0 - 2.0 / 51 / 2)
    assert 0.0 < b.safe_fraction < 1.0 and b.gim > 0.0 and b.lim > 0.0
    assert b.attractor is not None
    assert b.bounds[1] == pytest.approx(1.5)
    on = b.on_main_attractor
    assert on.shape == (51, 61) and np.all(on[b.classes != 0] == 0) and on.sum() > 0


def _escape_class(x0, v0, zeta, f, omega, cycles, x_cap=1.5):
    """Independent reference: scipy DOP853 with a terminal event at x = x_cap."""

    def rhs(t, y):
        return [y[1], f * np.cos(omega * t) - 2 * zeta * y[1] - y[0] + y[0] ** 2]

    def hit(t, y):
        return y[0] - x_cap

    hit.terminal = True
    sol = solve_ivp(rhs, (0, cycles * 2 * np.pi / omega), [x0, v0], method="DOP853",
                    rtol=1e-10, atol=1e-12, events=hit)
    if sol.t_events[0].size:
        return 1, int(sol.t_events[0][0] // (2 * np.pi / omega)) + 1
    return 0, 0


def test_classification_matches_scipy_away_from_the_boundary():
    zeta, f, omega = 0.05, 0.07, 0.85
    m = roll.Model.escape(zeta=zeta, forcing=f, omega=omega)
    b = roll.basin(m, nx=41, nv=37, cycles=12, reference=False)
    c = b.classes
    rng = np.random.default_rng(7)
    checked = 0
    for _ in range(400):
        j, i = rng.integers(1, 36), rng.integers(1, 40)
        if np.any(c[j - 1:j + 2, i - 1:i + 2] != c[j, i]):
            continue  # boundary cell
        cls, cyc = _escape_class(b.x[i], b.xdot[j], zeta, f, omega, 12)
        assert cls == c[j, i], (b.x[i], b.xdot[j])
        if cls:
            assert abs(cyc - b.capsize_cycle[j, i]) <= 1
        checked += 1
        if checked == 30:
            break
    assert checked == 30


def test_unforced_undamped_basin_is_the_energy_well():
    m = roll.Model.escape(zeta=0.0, forcing=0.0, omega=1.0)
    b = roll.basin(m, nx=90, nv=80, cycles=8)
    x, v = np.meshgrid(b.x, b.xdot)
    well = (x < 1.0) & (0.5 * v**2 + 0.5 * x**2 - x**3 / 3 < 1 / 6)
    safe = b.classes == 0
    assert np.count_nonzero(safe != well) < 0.03 * np.count_nonzero(well)
    assert b.gim == 1.0


def test_gim_falls_with_forcing_and_map_shape():
    # At psi0 = 180 deg the linear-in-F change of the safe area is a loss
    # (at psi0 = 0 it is a gain: see tests/basin_classification.rs).
    m = roll.Model.escape(zeta=0.05, forcing=0.0, omega=0.85, psi0_deg=180.0)
    r = roll.integrity_curve(m, [0.0, 0.02, 0.04, 0.06, 0.08], nx=81, nv=75)
    assert r["gim"][0] == 1.0
    assert np.all(np.diff(r["gim"]) < 0)
    mp = roll.integrity_map(m, [0.8, 0.9, 1.0], [0.0, 0.05], nx=31, nv=31, cycles=8)
    assert mp["gim"].shape == (2, 3)
    assert np.all(mp["gim"][0] == 1.0)


def test_bad_input_raises_value_error():
    m = roll.Model.escape()
    with pytest.raises(ValueError):
        roll.basin(m, nx=0)
    with pytest.raises(ValueError):
        roll.basin(m, x_range=(1.0, -1.0))
    with pytest.raises(ValueError):
        roll.basin(m, psi0_deg=float("nan"))
    with pytest.raises(ValueError):
        roll.basin(m, cycles=0)
    with pytest.raises(ValueError):
        roll.basin(m, rtol=-1.0)
    with pytest.raises(ValueError):
        roll.integrity_curve(m, [])
