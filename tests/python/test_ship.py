"""capsize.Ship: hull, loading and roll particulars to the roll model and the diagram in waves."""

import math
import json
import subprocess
import shutil
from pathlib import Path

import numpy as np
import pytest

import capsize
from capsize import roll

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
    exe = shutil.which("capsize") or str(ROOT / "target/release/capsize")
    if not Path(exe).exists():
        pytest.skip("capsize CLI not built")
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
    exe = shutil.which("capsize") or str(ROOT / "target/release/capsize")
    if not Path(exe).exists():
        pytest.skip("capsize CLI not built")
    toml = tmp_path / "bad.toml"
    toml.write_text('[hull]\nsource = "box:L=40,B=10,D=6"\ncolour = "red"\n')
    r = subprocess.run([exe, "diagram", str(toml), "--out", str(tmp_path / "o")], capture_output=True, text=True)
    assert r.returncode == 1
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "colour" in lines[0] and "line 3" in lines[0]
    assert not (tmp_path / "o").exists()


def test_cli_fit_places_the_seed_polynomial_back_on_its_a1_a2(tmp_path):
    exe = shutil.which("capsize") or str(ROOT / "target/release/capsize")
    if not Path(exe).exists():
        pytest.skip("capsize CLI not built")
    # The R(x) of [SCT] = x + 1.5x³ − x⁵ − 1.5x⁷ as a GZ table: GZ = GM·φ_v·R(φ/φ_v).
    gm, pv = 1.3, math.radians(50.0)
    heel = np.arange(0.0, 71.0)
    x = np.radians(heel) / pv
    r = x + 1.5 * x**3 - 1.0 * x**5 + (-1 - 1.5 + 1.0) * x**7
    table = tmp_path / "seed.csv"
    table.write_text("heel_deg,gz_m\n" + "".join(f"{float(h)!r},{float(gm * pv * v)!r}\n" for h, v in zip(heel, r)))
    args = ["--model", "gz", "--gz-file", str(table), "--gm", str(gm)]
    out = subprocess.run([exe, "fit", *args, "--degree", "7"], check=True, capture_output=True, text=True)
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
