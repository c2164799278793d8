"""Capsize thresholds from Python, checked against independent references."""

import math

import numpy as np
import pytest
from scipy.integrate import quad, solve_ivp

from capsize import roll
from cli_fixtures import require_cli


def test_melnikov_escape_matches_closed_form():
    m = roll.Model.escape(zeta=0.05)
    w = np.linspace(0.2, 2.5, 40)
    r = roll.melnikov(m, w)
    exact = 0.1 * np.sinh(np.pi * w) / (5 * np.pi * w**2)
    np.testing.assert_allclose(r["F"], exact, rtol=1e-10)
    np.testing.assert_allclose(r["Ak"], r["F"] * math.radians(50) / w**2, rtol=1e-14)


def test_melnikov_integrals_match_scipy_on_the_cubic_orbit():
    # Heteroclinic orbit of x'' + x - x^3 = 0: x = tanh(t/sqrt2), by hand.
    m = roll.Model([0.0, 1.0, 0.0, -1.0], zeta=0.05)
    r = roll.melnikov(m, [1.0])
    h2 = lambda t: (1 / np.cosh(t / np.sqrt(2))) ** 2 / np.sqrt(2)
    i2 = quad(lambda t: h2(t) ** 2, -60, 60, epsabs=1e-14, limit=400)[0]
    c = quad(lambda t: h2(t) * np.cos(t), -60, 60, epsabs=1e-14, limit=400)[0]
    assert r["integral_h2_sq"] == pytest.approx(i2, rel=1e-10)
    assert r["F"][0] == pytest.approx(0.1 * i2 / c, rel=1e-9)


def test_criteria_and_bad_input():
    m = roll.Model.escape(zeta=0.05)
    c = roll.melnikov_criteria(m, 0.3, 1.5)
    w = np.linspace(0.3, 1.5, 4001)
    ak = roll.melnikov(m, w)["Ak"]
    assert c["ak_min"] == pytest.approx(ak.min(), rel=1e-6)
    assert c["area_S"] == pytest.approx(np.trapezoid(ak, w), rel=1e-6)
    with pytest.raises(ValueError):
        roll.melnikov(m, [0.0])
    with pytest.raises(ValueError):
        roll.melnikov_criteria(m, 1.0, 0.5)
    with pytest.raises(ValueError):
        roll.loci(m, [0.8], method="hb-x")


def test_loci_shooting_fold_agrees_with_scipy_periodic_orbit():
    m = roll.Model.escape(zeta=0.05)
    r = roll.loci(m, [0.85], method="shooting", f_max=0.4)
    fa = r["F_fold"][0]
    hb = roll.loci(m, [0.85], method="hb-7", f_max=0.4)
    assert hb["F_fold"][0] == pytest.approx(fa, rel=1e-6)
    # Just below F_A a slowly ramped response (scipy) stays on the small branch.
    f = 0.97 * fa
    T = 2 * np.pi / 0.85
    ramp = lambda t: f * min(1.0, t / (150 * T))
    rhs = lambda t, y: [y[1], ramp(t) * np.cos(0.85 * t) - 0.1 * y[1] - y[0] + y[0] ** 2]
    sol = solve_ivp(rhs, (0, 250 * T), [0.0, 0.0], rtol=1e-9, atol=1e-11, dense_output=True)
    tail = sol.sol(np.linspace(240 * T, 250 * T, 400))[0]
    assert np.abs(tail).max() < 0.5


def test_hb_response_and_one_harmonic():
    m = roll.Model([0.0, 1.0, 0.0, -1.0], zeta=0.05, forcing=0.05)
    r = roll.hb_response(m, harmonics=3, omega_min=0.5, omega_max=1.3)
    assert len(r["omega"]) == len(r["amplitude"]) > 10
    assert any(k == "fold" for k, _, _ in r["events"])
    oh = roll.one_harmonic_loci(m, x0_max=0.9, n=50)
    # M(x0) = 1 - 3/4 x0^2 for x - x^3.
    np.testing.assert_allclose(oh["M_coefficients"][:3], [1.0, 0.0, -0.75], atol=1e-15)
    assert len(oh["fold_low"]["F"]) > 0


def test_two_parameter_loci_pass_through_one_parameter_folds_and_flips():
    # The (Omega, F) loci continued from one seed must contain the folds and
    # flips the one-parameter continuations in F find at other Omega.
    m = roll.Model.escape(zeta=0.05)
    r = roll.loci_two_parameter(m, [0.8], method="hb-3", omega_min=0.5, omega_max=1.2, f_max=0.4)
    kinds = {c["kind"] for c in r["loci"]}
    assert kinds == {"fold", "flip"}
    for c in r["loci"]:
        assert isinstance(c["omega"], np.ndarray) and c["omega"].shape == c["F"].shape
    w = np.array([0.7, 0.85])
    one = roll.loci(m, w, method="hb-3", f_max=0.4)
    for kind, key in [("fold", "F_fold"), ("flip", "F_instability")]:
        for wi, fi in zip(w, one[key]):
            if np.isnan(fi):
                continue
            # Linear interpolation along the polyline (steps <= 0.02): 1e-3.
            near = min(
                np.min(np.hypot(c["omega"] - wi, c["F"] - fi))
                for c in r["loci"]
                if c["kind"] == kind
            )
            assert near < 2e-2, (kind, wi, fi, near)
    low = r["lowest"]
    grid = roll.loci(m, np.linspace(0.7, 0.95, 26), method="hb-3", f_max=0.4)["lowest"]
    assert low["F"] == pytest.approx(grid["f0"], rel=1e-4)
    assert low["omega"] == pytest.approx(grid["omega_f"], abs=1e-3)
    with pytest.raises(ValueError):
        roll.loci_two_parameter(m, [0.8], omega_min=1.0, omega_max=0.5)
    with pytest.raises(ValueError):
        roll.loci_two_parameter(m, [0.8], method="nope")


def test_cli_two_parameter_matches_python(tmp_path):
    import json
    import subprocess
    from pathlib import Path

    exe = require_cli()
    out = subprocess.run(
        [exe, "loci", "--model", "escape", "--method", "hb", "--f-max", "0.4", "--two-parameter",
         "--out", str(tmp_path / "w")],
        check=True, capture_output=True, text=True,
    )
    summary = json.loads(out.stdout)
    cli = summary["methods"][0]["two_parameter_lowest_point"]
    m = roll.Model.escape(zeta=0.05)
    py = roll.loci_two_parameter(m, [0.6, 0.8, 1.0], method="hb", f_max=0.4)["lowest"]
    assert cli["F"] == pytest.approx(py["F"], rel=1e-6)
    assert (tmp_path / "w.png").exists()
    bad = subprocess.run([exe, "loci", "--two-parameter", "--seeds", "1000"], capture_output=True, text=True)
    assert bad.returncode != 0 and len(bad.stderr.strip().splitlines()) == 1


def test_cli_hull_model_is_the_python_chain():
    """`--model hull` equals the chain hull → GZ curve → Model.from_gz by hand."""
    import json
    import subprocess
    from pathlib import Path

    import capsize

    exe = require_cli()
    spec = "wigley:L=100,B=10,T=6.25,D=8,nx=60,nz_below=12,nz_above=6"
    hull = capsize.Hull.from_spec(spec)
    eq = hull.equilibrium(volume=2776.7, kg=4.9)
    gz = hull.gz_curve(np.arange(0.0, 181.0), volume=2776.7, kg=4.9, trim=eq["trim_deg"])
    # At the (upright) equilibrium GZ is zero by definition: the sampled
    # value there is rounding only, and the roll table sets it to 0 exactly.
    assert abs(gz.gz_m[0]) < 1e-12
    gz_m = gz.gz_m.copy()
    gz_m[0] = 0.0
    m = roll.Model.from_gz(gz.heel_deg, gz_m, eq["hydrostatics"]["gmt_m"], zeta=0.05)
    py = roll.melnikov(m, [0.8], phi_v_deg=62.0)
    # Hull.roll_table is the table of that chain, with GM_T at equilibrium.
    t = hull.roll_table(kg=4.9, volume=2776.7)
    assert isinstance(t["gz_m"], np.ndarray) and t["heel_deg"].shape == (181,)
    assert t["gz_m"][0] == 0.0
    assert np.array_equal(t["gz_m"], gz_m) and t["gm_m"] == eq["hydrostatics"]["gmt_m"]
    # Model.from_hull is the same chain in one call.
    mh = roll.Model.from_hull(hull, kg=4.9, volume=2776.7)
    for x in np.linspace(-1.4, 1.4, 29):
        assert mh.restoring(x) == m.restoring(x)
    # R'(0) = 1: GZ'(0) = GM_T, from the hull's own hydrostatics.
    h = 1e-4
    assert (mh.restoring(h) - mh.restoring(-h)) / (2 * h) == pytest.approx(1.0, abs=2e-3)
    with pytest.raises(ValueError, match="upright"):
        roll.Model.from_hull(hull, kg=7.0, volume=2776.7)
    with pytest.raises(ValueError):
        roll.Model.from_hull(hull, kg=4.9, volume=2776.7, axis="q")
    hull_args = ["--model", "hull", "--hull", spec, "--kg", "4.9", "--volume", "2776.7"]
    out = subprocess.run(
        [exe, "melnikov", *hull_args, "--omega-min", "0.8", "--omega-max", "1.0", "--points", "2"],
        check=True, capture_output=True, text=True,
    )
    cli = json.loads(out.stdout)
    assert cli["criterion1"]["omega_f"] == pytest.approx(0.8)
    assert cli["criterion1"]["f_min"] == pytest.approx(py["F"][0], rel=1e-12)
    assert cli["phi_v_deg"] == pytest.approx(gz.summary["angle_vanishing_deg"], abs=0.05)
    # A loading unstable upright has no roll model: one line, non-zero exit.
    bad = subprocess.run(
        [exe, "melnikov", "--model", "hull", "--hull", spec, "--kg", "7", "--volume", "2776.7"],
        capture_output=True, text=True,
    )
    assert bad.returncode != 0 and len(bad.stderr.strip().splitlines()) == 1, bad.stderr
    # Ak = F·φ_v/Ω² takes the table's own φ_v unless told otherwise.
    own = roll.melnikov(mh, [0.8])
    assert own["Ak"][0] == pytest.approx(own["F"][0] * math.radians(cli["phi_v_deg"]) / 0.64, rel=1e-12)
    with pytest.raises(ValueError, match="phi_v"):
        roll.melnikov(mh, [0.8], phi_v_deg=200.0)
