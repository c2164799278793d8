"""capsize.Ship: hull, loading and roll particulars to the roll model and the diagram in waves."""

import math
import json
import subprocess
from pathlib import Path

import numpy as np
import pytest

import capsize
from capsize import roll
from cli_fixtures import require_cli

ROOT = Path(__file__).resolve().parents[2]
G = 9.80665


def barge(**kw):
    hull = capsize.Hull.from_spec("box:L=40,B=10,D=6")
    return capsize.Ship(hull, kg=4.0, volume=1200.0, **kw)


def test_restoring_is_gm_t_upright_and_the_model_is_from_hull():
    s = barge()
    r = s.restoring()
    gm = 1.5 + 100 / 36 - 4.0
    assert r["gm_m"] == pytest.approx(gm, rel=1e-12)
    assert r["slope_gm_m"] == pytest.approx(gm, rel=1e-6)
    assert isinstance(r["gz_m"], np.ndarray) and r["gz_m"].shape == (181,)
    # Model.from_hull goes through the same bridge: the same R(x) bit for bit.
    m = roll.Model.from_hull(capsize.Hull.from_spec("box:L=40,B=10,D=6"), kg=4.0, volume=1200.0)
    ship_m = barge(inertia={"kind": "period", "t_phi_s": 9.0}, damping={"kind": "zeta", "zeta": 0.05}).model()
    for x in np.linspace(-1.2, 1.2, 25):
        assert m.restoring(x) == ship_m.restoring(x)


def test_natural_period_from_gyradius_by_hand():
    s = barge(inertia={"kind": "gyradius", "kxx_m": 4.0, "added_fraction": 0.2}, damping={"kind": "zeta", "zeta": 0.05})
    gm = s.restoring()["gm_m"]
    assert s.natural_period() == pytest.approx(2 * math.pi * 4.0 * math.sqrt(1.2) / math.sqrt(G * gm), rel=1e-12)


def test_bad_particulars_raise_value_error():
    with pytest.raises(ValueError, match="roll period"):
        barge(inertia={"kind": "period", "t_phi_s": -1.0}, damping={"kind": "zeta", "zeta": 0.05})
    with pytest.raises(ValueError, match="inertia"):
        barge(inertia={"kind": "nonsense"}, damping={"kind": "zeta", "zeta": 0.05})
    with pytest.raises(ValueError):
        barge(inertia={"kind": "period", "t_phi_s": 9.0})
    with pytest.raises(ValueError, match="upright"):
        capsize.Ship(capsize.Hull.from_spec("box:L=40,B=10,D=6"), kg=6.0, volume=1200.0).restoring()
    with pytest.raises(ValueError, match="roll inertia"):
        barge().natural_period()


def test_diagram_in_waves_matches_the_cli(tmp_path):
    exe = require_cli()
    toml = tmp_path / "barge.toml"
    toml.write_text(
        """name = "barge"
[hull]
source = "box:L=40,B=10,D=6"
[loading]
volume_m3 = 1200.0
kg_m = 4.0
[roll]
inertia = { kind = "period", t_phi_s = 9.0 }
damping = { kind = "zeta", zeta = 0.05 }
[diagram]
methods = ["hb"]
points = 9
omega_min = 0.6
omega_max = 1.2
f_max = 0.4
"""
    )
    out = tmp_path / "out"
    subprocess.run([exe, "diagram", str(toml), "--out", str(out)], check=True, capture_output=True, text=True)
    cli = json.loads((out / "diagram.json").read_text())
    ship = capsize.Ship.from_file(str(toml))
    py = ship.diagram(options={"methods": ["hb"], "points": 9, "omega_min": 0.6, "omega_max": 1.2, "f_max": 0.4})
    assert py["waves"] == cli["waves"]
    assert py["diagram"]["wedges"] == cli["diagram"]["wedges"]
    assert py["waves"]["natural_period_s"] == pytest.approx(9.0, rel=1e-12)
    for name in ["capsize_diagram.png", "waves.png", "gz.png", "report.md"]:
        assert (out / name).stat().st_size > 0


def test_cli_diagram_names_a_bad_key(tmp_path):
    exe = require_cli()
    toml = tmp_path / "bad.toml"
    toml.write_text('[hull]\nsource = "box:L=40,B=10,D=6"\ncolour = "red"\n')
    r = subprocess.run([exe, "diagram", str(toml), "--out", str(tmp_path / "o")], capture_output=True, text=True)
    assert r.returncode == 1
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "colour" in lines[0] and "line 3" in lines[0]
    assert not (tmp_path / "o").exists()


def test_cli_fit_places_the_seed_polynomial_back_on_its_a1_a2(tmp_path):
    exe = require_cli()
    # The R(x) of [SCT] = x + 1.5x³ − x⁵ − 1.5x⁷ as a GZ table: GZ = GM·φ_v·R(φ/φ_v).
    gm, pv = 1.3, math.radians(50.0)
    heel = np.arange(0.0, 71.0)
    x = np.radians(heel) / pv
    r = x + 1.5 * x**3 - 1.0 * x**5 + (-1 - 1.5 + 1.0) * x**7
    table = tmp_path / "seed.csv"
    table.write_text("heel_deg,gz_m\n" + "".join(f"{float(h)!r},{float(gm * pv * v)!r}\n" for h, v in zip(heel, r)))
    args = ["--model", "gz", "--gz-file", str(table), "--gm", str(gm)]
    out = subprocess.run([exe, "fit", *args, "--degree", "7", "--json"], check=True, capture_output=True, text=True)
    fit = json.loads(out.stdout)
    assert fit["seventh"]["a1"] == pytest.approx(1.5, abs=1e-9)
    assert fit["seventh"]["a2"] == pytest.approx(1.0, abs=1e-9)
    np.testing.assert_allclose(fit["odd"]["coefficients"], [1.5, -1.0, -1.5], atol=1e-9)
    # The fitted model works in the roll commands, with Ak on the table's φ_v.
    mel = lambda extra: json.loads(subprocess.run([exe, "melnikov", *extra, "--points", "5"], check=True, capture_output=True, text=True).stdout)
    fitted = mel([*args, "--fit", "seventh"])
    direct = mel(["--model", "seventh", "--a1", "1.5", "--a2", "1.0", "--phi-v", "50"])
    assert fitted["phi_v_deg"] == pytest.approx(50.0, abs=1e-9)
    assert fitted["criterion1"]["ak_min"] == pytest.approx(direct["criterion1"]["ak_min"], rel=1e-8)


def test_ship_pickles_bit_for_bit():
    import pickle

    s = barge(inertia={"kind": "gyradius", "kxx_m": 4.0, "added_fraction": 0.2}, damping={"kind": "extinction", "a": 0.1, "b_per_deg": 0.002})
    t = pickle.loads(pickle.dumps(s))
    a, b = s.restoring(), t.restoring()
    assert np.array_equal(a["gz_m"], b["gz_m"]) and a["gm_m"] == b["gm_m"]
    assert s.natural_period() == t.natural_period()
    assert s.model().zeta == t.model().zeta == pytest.approx(0.1 / math.pi, rel=1e-12)


# --- The ship's particulars, its file's conditions, repr, pickling with
# tanks, and numpy or whole-float values for integer options.

import pickle
import tomllib

BOOKLET = ROOT / "examples" / "wigley_booklet.toml"

CONDITIONS = """name = "Barge"
[hull]
source = "box:L=40,B=10,D=6"
[lightship]
mass_t = 1000.0
kg_m = 3.5
lcg_m = -0.5
tcg_m = 0.02
[[conditions]]
name = "Light"
[[conditions]]
name = "Loaded"
items = [{ name = "cargo", mass_t = 200.0, x_m = 2.5, y_m = -0.1, z_m = 4.1 }]
[roll]
inertia = { kind = "period", t_phi_s = 9.0 }
damping = { kind = "zeta", zeta = 0.05 }
"""


def test_the_particulars_are_attributes_checked_by_hand():
    s = barge()
    assert (s.name, s.condition) == ("", None) and isinstance(s.hull_source, str)
    assert (s.kg_m, s.lcg_m, s.tcg_m) == (4.0, 0.0, 0.0)
    assert s.rho == 1.025 and s.volume_m3 == 1200.0
    assert s.displacement_t == s.displacement == pytest.approx(1200.0 * 1.025, rel=1e-15)
    # A box at T = V/(L·B) = 3 m: GM = KB + BM − KG = T/2 + B²/(12T) − KG.
    assert s.draft_m == pytest.approx(3.0, abs=1e-9)
    assert s.gm_m == pytest.approx(1.5 + 100.0 / 36.0 - 4.0, rel=1e-9)
    assert s.heel_deg == pytest.approx(0.0, abs=1e-9) and s.trim_deg == pytest.approx(0.0, abs=1e-9)
    assert s.roll_particulars is None and not s.has_liquids
    assert s.equilibrium_state()["hydrostatics"]["gmt_m"] == s.gm_m
    r = barge(inertia={"kind": "period", "t_phi_s": 9.0}, damping={"kind": "zeta", "zeta": 0.05}).roll_particulars
    assert r["inertia"] == {"kind": "period", "t_phi_s": 9.0}


def test_a_files_conditions_are_listed_and_the_ship_knows_its_own(tmp_path):
    f = tmp_path / "barge.toml"
    f.write_text(CONDITIONS)
    assert capsize.Ship.conditions(f) == ["Light", "Loaded"]
    with open(BOOKLET, "rb") as fh:
        names = [c["name"] for c in tomllib.load(fh)["conditions"]]
    assert capsize.Ship.conditions(BOOKLET) == names and len(names) >= 2
    loaded = capsize.Ship.from_file(f, condition="Loaded")
    assert (loaded.name, loaded.condition) == ("Barge", "Loaded")
    # G summed by hand over the lightship and the cargo.
    m = 1000.0 + 200.0
    assert loaded.displacement_t == m
    assert loaded.kg_m == pytest.approx((1000 * 3.5 + 200 * 4.1) / m, rel=1e-15)
    assert loaded.lcg_m == pytest.approx((1000 * -0.5 + 200 * 2.5) / m, abs=1e-15)
    assert loaded.tcg_m == pytest.approx((1000 * 0.02 + 200 * -0.1) / m, abs=1e-15)
    # The first condition by default, and named so.
    first = capsize.Ship.from_file(f)
    assert first.condition == "Light" and first.tcg_m == pytest.approx(0.02)
    # G to port lists the barge to port: the equilibrium's heel has G's sign.
    assert first.heel_deg > 0.0
    # A file with a [loading] has no conditions and the ship none.
    toml = tmp_path / "one.toml"
    toml.write_text('[hull]\nsource = "box:L=40,B=10,D=6"\n[loading]\nvolume_m3 = 1200.0\nkg_m = 4.0\n')
    assert capsize.Ship.conditions(toml) == []
    assert capsize.Ship.from_file(toml).condition is None
    with pytest.raises(OSError):
        capsize.Ship.conditions(tmp_path / "missing.toml")


def test_repr_is_plain(tmp_path):
    f = tmp_path / "barge.toml"
    f.write_text(CONDITIONS)
    for s in (barge(), capsize.Ship.from_file(f, condition="Loaded"), capsize.Ship.from_file(BOOKLET)):
        text = repr(s)
        assert "Some(" not in text and "None" not in text, text
        assert text.startswith("Ship(") and f"kg_m={s.kg_m}" in text
    assert repr(capsize.Ship.from_file(f, condition="Loaded")).startswith('Ship(name="Barge", condition="Loaded"')


def test_a_ship_with_tanks_pickles_bit_for_bit():
    s = capsize.Ship.from_file(BOOKLET, condition="Full load departure")
    assert s.has_liquids
    t = pickle.loads(pickle.dumps(s))
    assert (t.name, t.condition, repr(t)) == (s.name, s.condition, repr(s))
    for axis in ("fixed", "x"):
        a, b = s.restoring(axis), t.restoring(axis)
        assert a["gz_m"].tobytes() == b["gz_m"].tobytes(), axis
        assert a["gm_m"] == b["gm_m"]
    assert (s.gm_m, s.heel_deg, s.trim_deg) == (t.gm_m, t.heel_deg, t.trim_deg)
    # The liquids act: the same Δ and G without them gives another GM.
    dry = capsize.Ship(capsize.Hull.from_spec(s.hull_source), kg=s.kg_m, displacement=s.displacement_t, lcg=s.lcg_m)
    assert dry.gm_m != s.gm_m


def test_integer_options_take_numpy_integers_and_whole_floats():
    s = barge(inertia={"kind": "period", "t_phi_s": np.float64(9.0)}, damping={"kind": "zeta", "zeta": np.float32(0.05)})
    base = {"methods": ["hb-3"], "f_max": 0.3, "omega_min": 0.7, "omega_max": 1.1}
    a = s.diagram(options={**base, "points": 7})
    b = s.diagram(options={**base, "points": np.int64(7), "f_max": np.float64(0.3)})
    c = s.diagram(options={**base, "points": 7.0})
    assert json.dumps(a, sort_keys=True, default=str) == json.dumps(b, sort_keys=True, default=str)
    assert json.dumps(a, sort_keys=True, default=str) == json.dumps(c, sort_keys=True, default=str)
    assert len(a["diagram"]["omegas"]) == 7
    # A value that is no count names the option, not a place in some JSON.
    with pytest.raises(ValueError, match="points") as e:
        s.diagram(options={**base, "points": 7.5})
    assert "column" not in str(e.value)
    with pytest.raises(ValueError, match="kxx_m"):
        barge(inertia={"kind": "gyradius", "kxx_m": "four"}, damping={"kind": "zeta", "zeta": 0.05})
    # Keyword counts: whole floats and numpy integers; else a TypeError naming it.
    with pytest.raises(TypeError, match="crests"):
        s.in_wave(crests=2.5)
    small = dict(omega_points=np.int64(5), method="hb-3", a1_range=(0.0, 1.5), a2_range=(-1.0, 2.0))
    m1 = capsize.design_map(grid=3, **small)
    m2 = capsize.design_map(grid=3.0, **small)
    assert m1["wedge_ak0"].tobytes() == m2["wedge_ak0"].tobytes()
    with pytest.raises(TypeError, match="grid"):
        capsize.design_map(grid=2.5, **small)
