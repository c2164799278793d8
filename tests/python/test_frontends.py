"""The front ends agree: the same request through the CLI (its JSON), Python
and the ship file gives bitwise the same numbers (compared with ==), because
all three spell the same library specs (capsize::spec::HullSpec and
ModelSpec) and call the same build()."""

import json
import math
import subprocess
from pathlib import Path

import numpy as np
import pytest

import capsize
from capsize import roll

from cli_fixtures import EXE, ROOT

BOX = "box:L=40,B=10,D=6"


def cli(*args):
    r = subprocess.run([EXE, *map(str, args)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def cli_error(*args):
    r = subprocess.run([EXE, *map(str, args)], capture_output=True, text=True)
    assert r.returncode == 1, (r.returncode, r.stdout)
    return r.stderr


def same_run(c, p):
    """A CLI `roll simulate` summary and a Python simulate() dict are the
    same run: the same end, events and step counts, bit for bit."""
    assert c["tau_final"] == p["tau_final"]
    assert c["x_final"] == p["y_final"][0]
    assert c["xdot_final"] == p["y_final"][1]
    assert c["steps_accepted"] == p["steps"]
    assert c["steps_rejected"] == p["rejected"]
    assert c["rhs_evaluations"] == p["evaluations"]
    assert [e["event"] for e in c["events"]] == [e["kind"] for e in p["events"]]
    for ce, pe in zip(c["events"], p["events"]):
        assert (ce["tau"], ce["x"], ce["xdot"]) == (pe["tau"], pe["x"], pe["xdot"])
    assert c["capsized"] == (p["stop"] != "end_time")


def gz_table(path, gm=0.8, phi_v_deg=70.0):
    """GZ = GM·φ·(1 − (φ/φ_v)²) every 5° to 90°, written so that the CLI
    reads back the very doubles Python passes (repr round-trips)."""
    heel = [5.0 * k for k in range(19)]
    gz = [gm * math.radians(h) * (1.0 - (h / phi_v_deg) ** 2) for h in heel]
    path.write_text("heel_deg,gz_m\n" + "".join(f"{h!r},{g!r}\n" for h, g in zip(heel, gz)))
    return heel, gz


def test_the_default_model_is_the_same_in_both():
    # No options at all: the spec's defaults (escape, zeta 0.05, F 0.06,
    # Omega 0.85, 50 periods) on both sides.
    same_run(cli("roll", "simulate"), roll.Model.escape().simulate())


@pytest.mark.parametrize(
    "args, model",
    [
        (["--model", "cubic", "--zeta", "0.1", "--forcing", "0.2", "--omega", "0.9", "--psi0", "30",
          "--bias", "0.01", "--d2", "0.02", "--d3", "0.01"],
         lambda: roll.Model.cubic(zeta=0.1, forcing=0.2, omega=0.9, psi0_deg=30.0, bias=0.01, d2=0.02, d3=0.01)),
        (["--model", "seventh", "--a1", "1.2", "--a2", "0.8", "--forcing", "0.15", "--omega", "1.1"],
         lambda: roll.Model.seventh_order(1.2, 0.8, forcing=0.15, omega=1.1)),
        (["--model", "poly", "--coeffs", "0,1,0.1,-0.5", "--forcing", "0.1", "--omega", "0.8"],
         lambda: roll.Model([0.0, 1.0, 0.1, -0.5], forcing=0.1, omega=0.8)),
        (["--model", "escape", "--forcing", "0.09", "--omega", "0.7"],
         lambda: roll.Model.escape(forcing=0.09, omega=0.7)),
    ],
)
def test_every_polynomial_family_gives_the_same_run(args, model):
    run = ["--periods", "20", "--threshold", "0.5", "--threshold", "-0.25", "--zero-crossings"]
    c = cli("roll", "simulate", *args, *run)
    p = model().simulate(periods=20.0, thresholds=[0.5, -0.25], zero_crossings=True)
    same_run(c, p)
    assert len(c["events"]) > 0
    # The RK4 step T/n is the library's on both sides.
    c = cli("roll", "simulate", *args, "--periods", "5", "--rk4-steps", "64")
    same_run(c, model().simulate(periods=5.0, rk4_steps=64))


def test_a_gz_table_gives_the_same_model_and_gm_check(tmp_path):
    f = tmp_path / "gz.csv"
    heel, gz = gz_table(f)
    args = ["--model", "gz", "--gz-file", f, "--gm", "0.8", "--forcing", "0.05", "--omega", "0.9"]
    c = cli("roll", "simulate", *args, "--periods", "20")
    p = roll.Model.from_gz(heel, gz, 0.8, forcing=0.05, omega=0.9).simulate(periods=20.0)
    same_run(c, p)
    # A GM 30% off the table's slope (0.8 m/rad) is refused by both.
    assert "25%" in cli_error("roll", "simulate", "--model", "gz", "--gz-file", f, "--gm", "1.04")
    with pytest.raises(ValueError, match="25%"):
        roll.Model.from_gz(heel, gz, 1.04)
    with pytest.raises(capsize.InputError):
        roll.Model.from_gz(heel, gz, 1.04)


def ship_toml(tmp_path, hull_lines, loading_lines, zeta=0.05):
    t = tmp_path / "ship.toml"
    t.write_text(
        "[hull]\n" + hull_lines + "\n[loading]\n" + loading_lines
        + f'\n[roll]\ninertia = {{ kind = "period", t_phi_s = 9.0 }}\ndamping = {{ kind = "zeta", zeta = {zeta!r} }}\n'
    )
    return t


def test_a_hull_model_honours_rho_and_agrees_with_python_and_the_ship_file(tmp_path):
    # The displacement is a mass, so the water density sets the volume:
    # --rho must reach the hull model (it was once always sea water).
    hull = ["--model", "hull", "--hull", BOX, "--kg", "4", "--mass", "1230", "--forcing", "0.05", "--omega", "0.9"]
    c_fresh = cli("roll", "simulate", *hull, "--rho", "1.0", "--periods", "20")
    c_sea = cli("roll", "simulate", *hull, "--periods", "20")
    assert c_fresh["x_final"] != c_sea["x_final"]
    m = roll.Model.from_hull(capsize.Hull.from_spec(BOX), kg=4.0, displacement=1230.0, rho=1.0,
                             forcing=0.05, omega=0.9)
    same_run(c_fresh, m.simulate(periods=20.0))
    toml = ship_toml(tmp_path, f'source = "{BOX}"\nrho = 1.0', "mass_t = 1230.0\nkg_m = 4.0")
    ship = capsize.Ship.from_file(toml)
    same_run(c_fresh, ship.model(forcing=0.05, omega=0.9).simulate(periods=20.0))
    # The curve's scales: `capsize fit` prints the GM and φ_v of the curve
    # the model is built on.
    fit = cli("fit", *hull, "--rho", "1.0", "--json")
    r = ship.restoring()
    assert fit["gm_m"] == r["gm_m"]
    assert fit["phi_v_deg"] == r["phi_v_deg"]


def half_box_stl(path, L=40000.0, B=10000.0, D=6000.0):
    """A box in mm, only its half y >= 0, open on y = 0 and at the deck z = D
    (for --mirror and --close-deck), faces counter-clockwise from outside."""
    x0, x1, y1 = -L / 2, L / 2, B / 2
    quads = [
        [(x0, 0, 0), (x0, y1, 0), (x1, y1, 0), (x1, 0, 0)],  # bottom, normal -z
        [(x0, y1, 0), (x0, y1, D), (x1, y1, D), (x1, y1, 0)],  # side y = B/2, normal +y
        [(x0, 0, 0), (x0, 0, D), (x0, y1, D), (x0, y1, 0)],  # aft end, normal -x
        [(x1, 0, 0), (x1, y1, 0), (x1, y1, D), (x1, 0, D)],  # forward end, normal +x
    ]
    lines = ["solid half"]
    for a, b, c, d in quads:
        for tri in ((a, b, c), (a, c, d)):
            lines.append("facet normal 0 0 0\nouter loop")
            lines += [f"vertex {v[0]!r} {v[1]!r} {v[2]!r}" for v in tri]
            lines.append("endloop\nendfacet")
    lines.append("endsolid half")
    path.write_text("\n".join(lines) + "\n")


def test_mesh_options_and_lost_compartments_agree(tmp_path):
    stl = tmp_path / "half.stl"
    half_box_stl(stl)
    opts = ["--units", "mm", "--mirror", "--close-deck"]
    c = cli("hydrostatics", stl, *opts, "--draft", "2.5", "--kg", "3", "--json")
    h = capsize.Hull.from_file(stl, units="mm", mirror=True, close_deck=True)
    p = h.hydrostatics(2.5, kg=3.0)
    for k in ("volume_m3", "displacement_t", "bmt_m", "km_m", "gmt_m", "waterplane_area_m2", "wetted_surface_m2"):
        assert c[k] == p[k], k
    # The completed mesh is the 40 × 10 × 6 m box: V = L·B·T at T = 2.5 m.
    assert c["volume_m3"] == pytest.approx(1000.0, rel=1e-12)
    # A damaged compartment, through the CLI and the ship file's [hull].
    lost = "box:L=8,B=4,D=5@mu=0.6@at=10,0,0.5"
    hull = ["--model", "hull", "--hull", stl, *opts, "--lost", lost, "--kg", "3", "--volume", "1100"]
    toml = ship_toml(
        tmp_path,
        f'source = "half.stl"\nunits = "mm"\nmirror = true\nclose_deck = true\nlost = ["{lost}"]',
        "volume_m3 = 1100.0\nkg_m = 3.0",
    )
    ship = capsize.Ship.from_file(toml)
    fit = cli("fit", *hull, "--json")
    r = ship.restoring()
    assert (fit["gm_m"], fit["phi_v_deg"]) == (r["gm_m"], r["phi_v_deg"])
    c = cli("roll", "simulate", *hull, "--forcing", "0.05", "--omega", "0.9", "--periods", "10")
    same_run(c, ship.model(forcing=0.05, omega=0.9).simulate(periods=10.0))
    # The compartment acts: the intact ship has another GM.
    intact = cli("fit", "--model", "hull", "--hull", stl, *opts, "--kg", "3", "--volume", "1100", "--json")
    assert intact["gm_m"] != fit["gm_m"]


def test_the_initial_trim_default_and_limit_agree():
    load = ["--volume", "1200", "--kg", "4", "--lcg", "1.5"]
    c = cli("gz", BOX, *load, "--heels", "0:40:10", "--axis", "z", "--json")
    p = capsize.Hull.from_spec(BOX).gz_free_trim([0.0, 10.0, 20.0, 30.0, 40.0], kg=4.0, volume=1200.0, lcg=1.5, axis="z")
    assert [q["gz_m"] for q in c["points"]] == [None if np.isnan(g) else g for g in p.gz_m]
    assert "--initial-trim" in cli_error("gz", BOX, *load, "--axis", "z", "--initial-trim", "50")
    with pytest.raises(ValueError, match="45"):
        capsize.Hull.from_spec(BOX).gz_free_trim([0.0], kg=4.0, volume=1200.0, axis="z", initial_trim=50.0)


def test_the_ship_files_axis_is_pythons_default(tmp_path):
    toml = ship_toml(tmp_path, f'source = "{BOX}"', "volume_m3 = 1200.0\nkg_m = 4.0\nlcg_m = 1.0")
    toml.write_text(toml.read_text().replace("[roll]\n", '[roll]\naxis = "x"\n'))
    s = capsize.Ship.from_file(toml)
    assert list(s.restoring()["gz_m"]) == list(s.restoring("x")["gz_m"])
    assert list(s.restoring()["gz_m"]) != list(s.restoring("fixed")["gz_m"])
    assert s.natural_period() == s.natural_period("x")
    # A ship built in Python holds the trim by default.
    b = capsize.Ship(capsize.Hull.from_spec(BOX), kg=4.0, volume=1200.0, lcg=1.0)
    assert list(b.restoring()["gz_m"]) == list(s.restoring("fixed")["gz_m"])


def test_the_ship_files_diagram_is_pythons_default(tmp_path):
    toml = ship_toml(tmp_path, f'source = "{BOX}"', "volume_m3 = 1200.0\nkg_m = 4.0")
    toml.write_text(
        toml.read_text().replace("[roll]\n", '[roll]\naxis = "x"\nwave_slope_coefficient = 0.8\n')
        + '\n[diagram]\nmethods = ["hb"]\npoints = 9\nomega_min = 0.6\nomega_max = 1.2\nf_max = 0.4\n'
    )
    out = tmp_path / "out"
    subprocess.run([EXE, "diagram", toml, "--out", out], check=True, capture_output=True, text=True)
    c = json.loads((out / "diagram.json").read_text())
    p = capsize.Ship.from_file(toml).diagram()
    assert c == json.loads(json.dumps(p))
    assert p["waves"]["scale"]["r"] == 0.8


def test_errors_are_capsize_classes():
    assert issubclass(capsize.InputError, ValueError)
    assert issubclass(capsize.ComputationError, RuntimeError)
    assert issubclass(capsize.FileError, OSError)
    with pytest.raises(capsize.FileError):
        capsize.Hull.from_file("/nonexistent/capsize_hull.stl")
    with pytest.raises(capsize.InputError):
        roll.Model.escape(zeta=-1.0)


def _defaults(f, stub, name):
    """The keyword defaults of `f` as the stub gives them (its "Defaults"
    line for those pyo3 shows as `...`, computed from the specs), the stub
    naming the same keywords as the runtime signature."""
    import inspect

    from stubs import stub_defaults

    runtime = {k: p.default for k, p in inspect.signature(f).parameters.items()
               if p.default is not inspect.Parameter.empty}
    listed = stub_defaults(stub, name)
    assert set(listed) == set(runtime), name
    return listed


def test_python_keyword_defaults_are_the_specs():
    from stubs import ROLL_STUBS, STUBS, stub_defaults

    d = capsize._capsize._spec_defaults()
    hull, model = d["hull"], d["model"]
    for f, name in ((capsize.Hull.from_file, "Hull.from_file"), (capsize.Hull.from_spec, "Hull.from_spec")):
        k = _defaults(f, STUBS, name)
        assert (k["scale"], k["units"], k["close_deck"], k["mirror"], k["weld_tol"]) == (
            hull["scale"], hull["units"], hull["close_deck"], hull["mirror"], hull["weld_tol"])
    assert _defaults(capsize.Ship, STUBS, "Ship.__new__")["rho"] == hull["rho"]
    assert _defaults(roll.Model.from_hull, ROLL_STUBS, "Model.from_hull")["rho"] == hull["rho"]
    k = _defaults(capsize.Ship.model, STUBS, "Ship.model")
    assert (k["forcing"], k["omega"]) == (d["unforced"]["forcing"], d["unforced"]["omega"])
    damping = ("zeta", "bias", "d2", "d3")
    esc = _defaults(roll.Model.escape, ROLL_STUBS, "Model.escape")
    assert all(esc[k] == model[k] for k in damping + ("forcing", "omega", "psi0_deg"))
    for f, name in ((roll.Model, "Model.__new__"), (roll.Model.cubic, "Model.cubic"),
                    (roll.Model.seventh_order, "Model.seventh_order"), (roll.Model.polynomial, "Model.polynomial"),
                    (roll.Model.from_gz, "Model.from_gz"), (roll.Model.from_hull, "Model.from_hull")):
        k = _defaults(f, ROLL_STUBS, name)
        assert all(k[x] == model[x] for x in damping + ("psi0_deg",)), f
        assert (k["forcing"], k["omega"]) == (d["unforced"]["forcing"], d["unforced"]["omega"]), f
    k = _defaults(roll.Model.seventh_order, ROLL_STUBS, "Model.seventh_order")
    assert (k["a1"], k["a2"]) == (d["seventh"]["a1"], d["seventh"]["a2"])
    assert stub_defaults(ROLL_STUBS, "loci_two_parameter")["h_max"] == d["locus"]["h_max"]
    # The CLI's clap defaults are the spec's by construction (default_value_t
    # = ModelSpec::default().…); its help shows them.
    r = subprocess.run([EXE, "roll", "simulate", "--help"], capture_output=True, text=True, check=True)
    assert f"[default: {model['zeta']}]" in r.stdout and f"[default: {model['omega']}]" in r.stdout
