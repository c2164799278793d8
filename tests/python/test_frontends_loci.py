"""The loci, design, fit and hull commands through the three front ends:
the same request through the CLI (its JSON), Python and the ship file gives
bitwise the same numbers (compared with ==), because all three spell the
same capsize::spec requests (LociSpec, MelnikovSpec, HbSpec, WedgeSpec,
TwoParameterSpec, DesignSpec, HydrostaticsSpec, GzSpec, ScanSpec, KnSpec,
CriteriaSpec) and call the same run(). Also: the Python keywords', the
stubs' and the CLI help's defaults are the specs'."""

import inspect
import json
import math
import subprocess

import numpy as np
import pytest

import capsize
from capsize import roll

from cli_fixtures import EXE, ROOT, SMALL_WIGLEY

BOX = "box:L=40,B=10,D=6"
from stubs import ROLL_STUBS, STUBS, stub_defaults


def cli(*args):
    r = subprocess.run([EXE, *map(str, args)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def cli_help(*args):
    r = subprocess.run([EXE, *map(str, args), "--help"], capture_output=True, text=True, check=True)
    return " ".join(r.stdout.split())


def nan_to_none(a):
    return [None if (isinstance(v, float) and math.isnan(v)) else v for v in np.asarray(a, dtype=float).tolist()]


def plain(x):
    """A Python result as its JSON would read back (NaN → None)."""
    return json.loads(json.dumps(x, default=lambda o: o.tolist()).replace("NaN", "null"))


# ---- the defaults: spec, Python runtime, stubs, CLI help -------------------


def runtime_defaults(f):
    return {k: p.default for k, p in inspect.signature(f).parameters.items() if p.default is not inspect.Parameter.empty}


def spec_defaults():
    return capsize._capsize._spec_defaults()


def expected_defaults():
    """Each binding's keyword defaults, from the specs."""
    d = spec_defaults()
    rho = d["hull"]["rho"]
    lcg, tcg = d["loading"]["lcg_m"], d["loading"]["tcg_m"]
    ax = d["axes"]
    w, tp, hb, oh = d["wedge"], d["two_parameter"], d["hb"], d["one_harmonic"]
    b = d["builtin"]
    return [
        (STUBS, "Hull.box", capsize.Hull.box, dict(zip(["nx", "ny", "nz"], b["box"]))),
        (STUBS, "Hull.pontoon", capsize.Hull.pontoon, dict(zip(["nx", "ny", "nz"], b["pontoon"]))),
        (STUBS, "Hull.wigley", capsize.Hull.wigley, dict(zip(["nx", "nz_below", "nz_above"], b["wigley"]))),
        (STUBS, "Hull.horizontal_cylinder", capsize.Hull.horizontal_cylinder, dict(zip(["n", "nx"], b["cylinder"]))),
        (STUBS, "Hull.vertical_cylinder", capsize.Hull.vertical_cylinder, dict(zip(["n", "nz"], b["cylinder"]))),
        (STUBS, "Hull.hydrostatics", capsize.Hull.hydrostatics,
         {"heel": d["hydrostatics"]["heel_deg"], "trim": d["hydrostatics"]["trim_deg"], "rho": d["hydrostatics"]["rho"]}),
        (STUBS, "Hull.equilibrium", capsize.Hull.equilibrium, {"lcg": lcg, "tcg": tcg, "rho": rho}),
        (STUBS, "Hull.upright", capsize.Hull.upright, {"lcg": lcg, "tcg": tcg, "rho": rho}),
        (STUBS, "Hull.criteria", capsize.Hull.criteria, {"lcg": lcg, "axis": d["criteria"]["axis"], "rho": rho}),
        (STUBS, "Hull.roll_table", capsize.Hull.roll_table, {"lcg": lcg, "axis": ax["held"], "rho": rho}),
        (STUBS, "Hull.gz_curve", capsize.Hull.gz_curve,
         {"lcg": lcg, "tcg": tcg, "trim": d["hydrostatics"]["trim_deg"], "rho": rho}),
        (STUBS, "Hull.gz_free_trim", capsize.Hull.gz_free_trim,
         {"axis": ax["free_trim"], "lcg": lcg, "tcg": tcg, "azimuth": d["gz"]["azimuth_deg"],
          "solver": ax["solver"], "rho": rho}),
        (STUBS, "Hull.azimuth_scan", capsize.Hull.azimuth_scan,
         {"axis": d["scan"]["axis"], "lcg": lcg, "tcg": tcg, "azimuth": d["scan"]["azimuth_deg"],
          "steps": d["scan"]["steps"], "rho": rho}),
        (ROLL_STUBS, "hb_response", roll.hb_response,
         {k: hb[k] for k in ("harmonics", "omega_min", "omega_max", "max_amplitude")}),
        (ROLL_STUBS, "loci", roll.loci, {k: w[k] for k in ("method", "f_max", "max_amplitude")}),
        (ROLL_STUBS, "loci_two_parameter", roll.loci_two_parameter,
         {"method": w["method"], "f_max": w["f_max"], "max_amplitude": w["max_amplitude"],
          "omega_min": tp["omega_min"], "omega_max": tp["omega_max"], "h_max": tp["h_max"]}),
        (ROLL_STUBS, "one_harmonic_loci", roll.one_harmonic_loci,
         {k: oh[k] for k in ("x0_max", "n", "omega_lo", "omega_hi")}),
    ]


@pytest.mark.parametrize("stub, name, f, want", expected_defaults(), ids=lambda x: x if isinstance(x, str) else "")
def test_python_and_stub_defaults_are_the_specs(stub, name, f, want):
    s = stub_defaults(stub, name)
    r = runtime_defaults(f)
    for k, v in want.items():
        # The binding computes the default from the spec (pyo3 shows
        # `...`); the stub gives its value (for IDEs and help), the spec's.
        assert r[k] is Ellipsis, (name, k, r[k])
        assert s[k] == v and type(s[k]) is type(v), (name, k, s[k], v)


def test_the_specs_defaults_hang_together():
    d = spec_defaults()
    # The single wedge and the two-parameter loci take the diagram's F_max,
    # escape amplitude and Ω range; the Melnikov grid is the diagram's.
    assert d["wedge"]["f_max"] == d["loci"]["f_max"]
    assert d["two_parameter"]["wedge"] == d["wedge"]
    assert (d["two_parameter"]["omega_min"], d["two_parameter"]["omega_max"]) == (d["loci"]["omega_min"], d["loci"]["omega_max"])
    assert d["two_parameter"]["h_max"] == d["locus"]["h_max"]
    assert (d["melnikov"]["omega_min"], d["melnikov"]["points"]) == (d["loci"]["omega_min"], d["loci"]["points"])
    assert d["ranges"]["loci_methods"].split(",") == d["loci"]["methods"]
    # The range strings are the specs' lists.
    assert capsize.parse_range(d["ranges"]["gz_heels"]) == d["gz"]["heels_deg"]
    assert capsize.parse_range(d["ranges"]["kn_heels"]) == d["kn"]["heels_deg"]
    assert d["gz"]["axis"] == d["axes"]["held"] and d["scan"]["axis"] == d["axes"]["free_trim"]


def test_the_cli_help_shows_the_specs_defaults():
    d = spec_defaults()
    h = cli_help("loci")
    for v in (d["loci"]["omega_min"], d["loci"]["omega_max"], d["loci"]["points"], d["loci"]["f_max"],
              d["loci"]["max_amplitude"], d["loci"]["seeds"], d["ranges"]["loci_methods"]):
        assert f"[default: {v:g}]" in h if not isinstance(v, str) else f"[default: {v}]" in h, v
    h = cli_help("hb")
    for k in ("harmonics", "omega_min", "omega_max", "max_amplitude"):
        assert f"[default: {d['hb'][k]:g}]" in h, k
    assert f"[default: {d['ranges']['gz_heels']}]" in cli_help("gz")
    assert f"[default: {d['axes']['solver']}]" in cli_help("gz")
    assert f"[default: {d['ranges']['kn_heels']}]" in cli_help("kn")
    h = cli_help("scan")
    assert f"[default: {d['scan']['steps']}]" in h and f"[default: {d['scan']['axis']}]" in h
    assert f"[default: {d['hydrostatics']['stations']}]" in cli_help("hydrostatics")
    h = cli_help("design")
    ds = d["design"]
    for v in (ds["grid"], ds["zeta"], ds["phi_v_deg"], ds["omega_points"], ds["max_iters"], ds["slice_grid"],
              ds["integrity_grid"], ds["f_max"]):
        assert f"[default: {v:g}]" in h, v
    assert f"[default: {ds['method']}]" in h
    assert f"[default: {ds['a1_range'][0]:g} {ds['a1_range'][1]:g}]" in h


# ---- the loci commands ------------------------------------------------------


SEVENTH = ["--model", "seventh", "--a1", "1.2", "--a2", "0.8", "--zeta", "0.07"]


def seventh():
    return roll.Model.seventh_order(1.2, 0.8, zeta=0.07)


def test_melnikov_is_the_same_through_the_cli_and_python(tmp_path):
    p = tmp_path / "mel"
    c = cli("melnikov", *SEVENTH, "--points", "17", "--omega-min", "0.6", "--area", "0.7", "1.1", "--out", p)
    full = json.loads(p.with_suffix(".json").read_text())
    omegas = [q["omega"] for q in full["curve"]]
    assert len(omegas) == 17 and omegas[0] == 0.6
    m = roll.melnikov(seventh(), omegas)
    assert list(m["F"]) == [q["f"] for q in full["curve"]]
    assert list(m["Ak"]) == [q["ak"] for q in full["curve"]]
    assert (m["integral_h2_sq"], m["integral_abs_h2_cubed"], m["integral_h2_fourth"]) == (
        c["integral_h2_sq"], c["integral_abs_h2_cubed"], c["integral_h2_fourth"])
    assert m["separatrix"] == c["separatrix"]
    # Criterion 1 on the range, criterion 2 on --area.
    k1 = roll.melnikov_criteria(seventh(), 0.6, 1.3)
    assert {k: k1[k] for k in ("omega_f", "f_min", "omega_ak", "ak_min")} == c["criterion1"]
    assert roll.melnikov_criteria(seventh(), 0.7, 1.1)["area_S"] == c["criterion2"]["area_S"]
    assert (c["criterion2"]["omega1"], c["criterion2"]["omega2"]) == (0.7, 1.1)
    # φ_v for Ak reaches both.
    c40 = cli("melnikov", *SEVENTH, "--points", "17", "--omega-min", "0.6", "--phi-v", "40")
    assert roll.melnikov_criteria(seventh(), 0.6, 1.3, phi_v_deg=40.0)["ak_min"] == c40["criterion1"]["ak_min"]
    assert c40["phi_v_deg"] == 40.0


def test_the_response_curve_is_the_same_through_the_cli_and_python(tmp_path):
    p = tmp_path / "hb"
    c = cli("hb", "--model", "escape", "--forcing", "0.05", "--harmonics", "3", "--omega-max", "1.2", "--out", p)
    full = json.loads(p.with_suffix(".json").read_text())
    r = roll.hb_response(roll.Model.escape(forcing=0.05), harmonics=3, omega_max=1.2)
    assert list(r["omega"]) == [q["omega"] for q in full["curve"]]
    assert list(r["amplitude"]) == [q["amplitude"] for q in full["curve"]]
    assert r["stable"] == [q["stable"] for q in full["curve"]]
    assert [(e[1], e[2]) for e in r["events"]] == [(e["omega"], e["amplitude"]) for e in c["events"]]
    assert c["harmonics"] == 3 and c["points"] == len(r["omega"])
    # The defaults: the same curve with nothing given.
    p0 = tmp_path / "hb0"
    cli("hb", "--model", "escape", "--out", p0)
    r0 = roll.hb_response(roll.Model.escape())
    assert list(r0["amplitude"]) == [q["amplitude"] for q in json.loads(p0.with_suffix(".json").read_text())["curve"]]


LOCI = ["--method", "hb,hb-3", "--points", "9", "--omega-min", "0.6", "--omega-max", "1.2", "--f-max", "0.4"]


def same_wedge(w, p):
    """A diagram's wedge (CLI JSON) and a Python loci() dict are the same
    wedge, bit for bit."""
    pts = w["points"]
    assert list(p["omega"]) == [q["omega"] for q in pts]
    for key, py in (("f_fold", "F_fold"), ("f_instability", "F_instability"), ("f", "F")):
        assert nan_to_none(p[py]) == [q[key] for q in pts], key
    assert nan_to_none(p["Ak"]) == w["ak"]
    assert p["instability"] == w["instability"]
    low = w["lowest_point"]
    assert (p["lowest"] is None) == (low is None)
    if low is not None:
        assert {k: p["lowest"][k] for k in ("omega_f", "f0", "omega_ak", "ak0")} == {
            k: low[k] for k in ("omega_f", "f0", "omega_ak", "ak0")}


def test_the_wedges_are_the_same_through_the_cli_and_python(tmp_path):
    p = tmp_path / "loci"
    summary = cli("loci", "--model", "escape", *LOCI, "--out", p)
    d = json.loads(p.with_suffix(".json").read_text())
    assert [w["method"] for w in d["wedges"]] == ["hb", "hb-3"]
    omegas = d["omegas"]
    m = roll.Model.escape()
    for w in d["wedges"]:
        same_wedge(w, roll.loci(m, omegas, method=w["method"], f_max=0.4))
    # The Melnikov curve of the diagram is roll.melnikov's.
    mel = roll.melnikov(m, omegas)
    assert list(mel["F"]) == [q["f"] for q in d["melnikov"]["curve"]]
    # The printed summary's headline is the diagram's.
    assert summary["headline"] == d["headline"]


def test_the_two_parameter_loci_are_the_same_through_the_cli_and_python(tmp_path):
    p = tmp_path / "loci2"
    cli("loci", "--model", "escape", "--method", "hb", "--points", "9", "--omega-min", "0.6", "--omega-max", "1.2",
        "--f-max", "0.4", "--two-parameter", "--seeds", "2", "--out", p)
    d = json.loads(p.with_suffix(".json").read_text())
    tp = d["wedges"][0]["two_parameter"]
    r = roll.loci_two_parameter(roll.Model.escape(), tp["seeds"], method="hb", omega_min=0.6, omega_max=1.2, f_max=0.4)
    assert len(r["loci"]) == len(tp["loci"]) > 0
    for pl, cl in zip(r["loci"], tp["loci"]):
        assert list(pl["omega"]) == cl["omega"]
        assert list(pl["F"]) == cl["f"]
    low = tp["lowest_point"]
    assert (r["lowest"] is None) == (low is None)
    if low is not None:
        assert (r["lowest"]["omega"], r["lowest"]["F"], r["lowest"]["Ak"]) == (low["omega"], low["f"], low["ak"])


def ship_file(tmp_path, text=SMALL_WIGLEY, extra=""):
    t = tmp_path / "ship.toml"
    t.write_text(text + extra)
    return t


WIGLEY_SPEC = "wigley:L=100,B=10,T=6.25,D=8,nx=40,nz_below=10,nz_above=4"
WIGLEY_LOAD = ["--kg", "4.9", "--volume", "2776.741017366469"]


def test_the_ship_files_diagram_is_loci_of_the_same_hull(tmp_path):
    # The ship file's [diagram] and `loci --model hull` of the same hull,
    # loading and axis spell one LociSpec: the same wedges and Melnikov curve.
    toml = ship_file(tmp_path, extra='\n[diagram]\nmethods = ["hb"]\npoints = 9\nomega_min = 0.6\nomega_max = 1.2\nf_max = 0.4\n')
    out = tmp_path / "out"
    subprocess.run([EXE, "diagram", toml, "--out", out, "-q"], check=True, capture_output=True, text=True)
    ship = json.loads((out / "diagram.json").read_text())
    p = tmp_path / "hull"
    cli("loci", "--model", "hull", "--hull", WIGLEY_SPEC, *WIGLEY_LOAD, "--method", "hb", "--points", "9",
        "--omega-min", "0.6", "--omega-max", "1.2", "--f-max", "0.4", "--out", p)
    c = json.loads(p.with_suffix(".json").read_text())
    sd = ship["diagram"]
    assert sd["omegas"] == c["omegas"]
    assert sd["wedges"][0]["points"] == c["wedges"][0]["points"]
    assert sd["melnikov"]["curve"] == c["melnikov"]["curve"]
    # ... and Python's ship diagram is the file's (the diagram command).
    py = json.loads(json.dumps(capsize.Ship.from_file(toml).diagram()))
    pd = py["diagram"]
    assert pd["wedges"][0]["points"] == c["wedges"][0]["points"]


# ---- fit and design ---------------------------------------------------------


def test_the_fit_is_the_same_through_the_ship_file_the_cli_and_python(tmp_path):
    toml = ship_file(tmp_path)
    by_file = cli("fit", toml, "--json")
    by_hull = cli("fit", "--model", "hull", "--hull", WIGLEY_SPEC, *WIGLEY_LOAD, "--json")
    assert by_file["seventh"] == by_hull["seventh"]
    assert (by_file["gm_m"], by_file["phi_v_deg"]) == (by_hull["gm_m"], by_hull["phi_v_deg"])
    # Python's ship: the same restoring curve's scales.
    r = capsize.Ship.from_file(toml).restoring()
    assert (r["gm_m"], r["phi_v_deg"]) == (by_file["gm_m"], by_file["phi_v_deg"])


DESIGN = ["--grid", "3", "--omega-points", "5", "--max-iters", "2", "--f-max", "0.6"]


def test_the_design_is_the_same_through_the_cli_and_python(tmp_path):
    c = cli("design", "--out", tmp_path / "d", *DESIGN, "--json", "-q")
    p = capsize.design(grid=3, omega_points=5, max_iters=2, f_max=0.6)
    assert plain(p["optima"]) == c["optima"]
    assert p["criteria"] == [o["criterion"] for o in c["optima"]]
    # Constraint (a) and the breaking band reach both.
    c = cli("design", "--out", tmp_path / "e", *DESIGN, "--energy", "0.45", "--omega-band", "breaking", "--json", "-q")
    p = capsize.design(grid=3, omega_points=5, max_iters=2, f_max=0.6, energy=0.45, omega_band="breaking")
    assert plain(p["optima"]) == c["optima"]
    assert c["map"]["options"]["constraint"] == {"kind": "fixed_energy", "energy": 0.45}
    assert "0.45" in p["constraint"]


def test_design_with_a_ship_is_the_same_through_the_cli_and_python(tmp_path):
    toml = ship_file(tmp_path)
    c = cli("design", "--out", tmp_path / "d", "--ship", toml, *DESIGN, "--json", "-q")
    p = capsize.design(ship=toml, grid=3, omega_points=5, max_iters=2, f_max=0.6)
    assert plain(p["ship"]) == c["ship"]
    assert plain(p["optima"]) == c["optima"]
    assert (list(p["a1_range"]), list(p["a2_range"])) == (c["map"]["options"]["a1_range"], c["map"]["options"]["a2_range"])
    # The ship's (a1, a2) is `capsize fit SHIP.toml`'s seventh-order fit.
    fit = cli("fit", toml, "--json")
    assert (c["ship"]["a1"], c["ship"]["a2"]) == (fit["seventh"]["a1"], fit["seventh"]["a2"])


# ---- the hull commands ------------------------------------------------------


LOAD = ["--volume", "1200", "--kg", "4", "--lcg", "1.5"]
PLOAD = dict(volume=1200.0, kg=4.0, lcg=1.5)


def hull():
    return capsize.Hull.from_spec(BOX)


def test_hydrostatics_is_the_same_through_the_cli_and_python():
    c = cli("hydrostatics", BOX, "--draft", "2.5", "--heel", "3", "--trim", "0.5", "--kg", "3", "--stations", "9", "--json")
    p = plain(hull().hydrostatics(2.5, heel=3.0, trim=0.5, kg=3.0, stations=9))
    assert p == c
    assert len(c["sectional_area_curve"]["x_m"]) == 9
    # By draughts at given perpendiculars, fresh water.
    c = cli("hydrostatics", BOX, "--draft-aft", "2.2", "--draft-fwd", "2.6", "--perpendiculars", "-18,18", "--rho", "1.0", "--json")
    p = plain(hull().hydrostatics(draft_aft=2.2, draft_fwd=2.6, perpendiculars=(-18.0, 18.0), rho=1.0))
    assert p == c
    # A table over drafts is the single waterplanes, row by row.
    t = cli("hydrostatics", BOX, "--drafts", "1:3:1", "--kg", "3", "--json")
    for row, draft in zip(t, [1.0, 2.0, 3.0]):
        one = plain(hull().hydrostatics(draft, kg=3.0))
        one.pop("sectional_area_curve")
        assert row == one


def test_equilibrium_is_the_same_through_the_cli_and_python():
    c = cli("equilibrium", BOX, *LOAD, "--tcg", "0.2", "--json")
    p = plain(hull().equilibrium(tcg=0.2, **PLOAD))
    assert p == c


def test_gz_is_the_same_through_the_cli_and_python():
    heels = [0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0]
    c = cli("gz", BOX, *LOAD, "--heels", "0:60:10", "--axis", "y", "--azimuth", "15", "--solver", "krylov", "--json")
    p = hull().gz_free_trim(heels, axis="y", azimuth=15.0, solver="krylov", **PLOAD)
    assert [q["gz_m"] for q in c["points"]] == nan_to_none(p.gz_m)
    assert [q["trim_deg"] for q in c["points"]] == nan_to_none(p.trim_deg)
    assert [q["le_m"] for q in c["points"]] == list(p.le_m)
    assert plain(p.summary) == c["summary"]
    # The trim held: --axis fixed --initial-trim 0 is gz_curve(trim=0).
    c = cli("gz", BOX, *LOAD, "--heels", "0:60:10", "--initial-trim", "0", "--json")
    g = hull().gz_curve(heels, **PLOAD)
    assert [q["gz_m"] for q in c["points"]] == list(g.gz_m)
    assert [q["ld_mrad"] for q in c["points"]] == list(g.ld_mrad)
    # The default heels are the spec's range.
    c = cli("gz", BOX, *LOAD, "--initial-trim", "0", "--json")
    assert [q["heel_deg"] for q in c["points"]] == spec_defaults()["gz"]["heels_deg"]


def test_kn_is_the_same_through_the_cli_and_python():
    c = cli("kn", BOX, "--volumes", "800:1600:400", "--heels", "0:60:20", "--json")
    vols, heels = [800.0, 1200.0, 1600.0], [0.0, 20.0, 40.0, 60.0]
    kn = hull().kn(vols, heels)
    assert c["heels_deg"] == heels
    assert [r["kn_m"] for r in c["curves"]] == kn.tolist()
    assert [r["displacement_t"] for r in c["curves"]] == [v * 1.025 for v in vols]
    # By mass: V = m/ρ, the same division in both.
    c = cli("kn", BOX, "--masses", "820,1230", "--rho", "1.0", "--json")
    assert [r["kn_m"] for r in c["curves"]] == hull().kn([820.0 / 1.0, 1230.0 / 1.0], c["heels_deg"]).tolist()
    assert c["heels_deg"] == spec_defaults()["kn"]["heels_deg"]


def test_scan_is_the_same_through_the_cli_and_python():
    c = cli("scan", BOX, *LOAD, "--heel", "12", "--steps", "36", "--json")
    p = hull().azimuth_scan(12.0, steps=36, **PLOAD)
    for k in ("trim_deg", "le_m", "gz_m", "ld_mrad"):
        assert c[k] == list(p[k]), k
    assert c["roots"] == plain(p["roots"])
    # The scan's ends are both in: steps + 1 trims.
    assert len(c["trim_deg"]) == 36 + 1


def test_criteria_are_the_same_through_the_cli_and_python():
    for axis in ("fixed", "x"):
        c = cli("criteria", BOX, *LOAD, "--axis", axis, "--flooding-angle", "40", "--json")
        p = plain(hull().criteria(axis=axis, flooding_angle=40.0, **PLOAD))
        assert p == c, axis


def test_the_ship_files_upright_hydrostatics_are_pythons(tmp_path):
    # The ship file's hull and loading, and the same hull and loading in
    # Python: the equilibrium the fit is taken at is Hull.equilibrium's.
    toml = ship_file(tmp_path)
    fit = cli("fit", toml, "--json")
    h = capsize.Hull.from_spec(WIGLEY_SPEC)
    e = h.equilibrium(kg=4.9, volume=2776.741017366469)
    r = capsize.Ship.from_file(toml).restoring()
    assert r["gm_m"] == fit["gm_m"]
    assert e["hydrostatics"]["gmt_m"] == pytest.approx(fit["gm_m"], rel=1e-9)
