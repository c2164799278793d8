"""`capsize waves --basin` and `Ship.parametric_basin` are one request
(capsize::spec::ParamBasinSpec, the ship file's [waves.basin]): the same
ship file and options give bitwise the same basin from the CLI's
param_basin.json and from Python, the grids come as numpy arrays, and bad
input is a ValueError with the library's message."""

import json
import subprocess

import numpy as np
import pytest

import capsize

from cli_fixtures import EXE, SMALL_WIGLEY

SHIP = SMALL_WIGLEY + """[waves]
crests = 8
heel_step_deg = 5.0
[waves.basin]
nx = 27
nv = 21
cycles = 6
"""

KW = dict(height=5.0, speed=4.0, wavelength=100.0, crest_phase=45.0)


@pytest.fixture(scope="module")
def ship_file(tmp_path_factory):
    p = tmp_path_factory.mktemp("pbasin") / "ship.toml"
    p.write_text(SHIP)
    return p


def test_python_is_the_cli_bit_for_bit(ship_file, tmp_path):
    out = tmp_path / "out"
    r = subprocess.run(
        [EXE, "waves", str(ship_file), "--out", str(out), "--basin", "--height", "5",
         "--speed", "4", "--wavelength", "100", "--crest-phase", "45"],
        capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    cli = json.loads((out / "param_basin.json").read_text())
    py = capsize.Ship.from_file(ship_file).parametric_basin(**KW)
    # numpy arrays over the grid, row 0 the lowest roll rate.
    assert py["classes"].shape == (21, 27) and py["classes"].dtype == np.uint8
    assert py["upright"].shape == (21, 27)
    assert py["capsize_cycle"].shape == (21, 27)
    assert py["roll_deg"].shape == (27,) and py["roll_rate_deg_s"].shape == (21,)
    assert py["classes"].ravel().tolist() == cli["basin"]["basin"]["classes"]
    assert py["capsize_cycle"].ravel().tolist() == cli["basin"]["basin"]["capsize_cycle"]
    assert py["upright"].ravel().tolist() == cli["basin"]["upright"]
    assert py["roll_deg"].tolist() == cli["roll_deg"]
    assert py["roll_rate_deg_s"].tolist() == cli["roll_rate_deg_s"]
    # Every other number, bit for bit (JSON floats round-trip exactly).
    for key in ("basin", "model", "request", "notes"):
        assert py[key] == cli[key], key
    for key, v in cli.items():
        if isinstance(v, float):
            assert py[key] == v and repr(py[key]) == repr(v), key
    assert cli["height_m"] == 5.0 and cli["speed_kn"] == 4.0
    assert cli["crest_phase_deg"] == 45.0
    # The classes agree with the safe fraction.
    assert np.count_nonzero(py["classes"] == 0) / py["classes"].size == py["safe_fraction"]


def test_the_files_basin_table_is_the_default(ship_file):
    r = capsize.Ship.from_file(ship_file).parametric_basin(height=0.0, speed=6.0, wavelength=100.0)
    assert r["classes"].shape == (21, 27)
    assert r["basin"]["basin"]["cycles"] == 6
    # Calm water: no variation over the passage.
    assert r["gm_min_m"] == r["gm_max_m"]
    assert not r["upright_unstable"]
    # The default window is ±φ_v and ±φ_v·ω0.
    assert r["roll_window_deg"] == pytest.approx([-r["phi_v_deg"], r["phi_v_deg"]], rel=1e-12)
    w = np.degrees(np.radians(r["phi_v_deg"]) * r["omega0_rad_s"])
    assert r["roll_rate_window_deg_s"] == pytest.approx([-w, w], rel=1e-12)


@pytest.mark.parametrize("kw, match", [
    (dict(height=-1.0), "height"),
    (dict(wavelength=0.0), "lambda"),
    (dict(wavelength=-10.0), "lambda"),
    (dict(height=30.0, wavelength=100.0), "breaks"),
    (dict(speed=-1.0), "speed"),
    (dict(cycles=0), "cycles"),
    (dict(roll=[5.0, -5.0]), "roll window"),
])
def test_bad_input_is_a_value_error(ship_file, kw, match):
    s = capsize.Ship.from_file(ship_file)
    with pytest.raises(ValueError, match=match):
        s.parametric_basin(**kw)
