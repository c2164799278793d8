"""A mean wind in `capsize seas`: the ship file's [seas] table, the CLI's
flags and Python's keywords are one request (SeasSpec's wind, gusts and
gust_kappa), so all four spellings give bitwise the same answer; the wind
goes through capsize.distributed.seas to the same bits; bad wind input is a
ValueError with the Rust message."""

import json
import subprocess

import pytest

import capsize
import capsize.distributed as cd
from capsize import roll

from cli_fixtures import EXE, SMALL_WIGLEY
from test_seas import dump, same

WINDAGE = """[wind]
profile = { kind = "area", area_m2 = 700.0, centroid_z_m = 10.0 }
"""
REQUEST = """[seas]
hs_m = [4.0, 6.0]
tz_s = [9.0]
realisations = 4
components = 40
record_periods = 60.0
transient_periods = 10.0
methods = ["brute_force", "flux"]
"""
WIND_LINES = 'wind = 15.0\ngusts = true\n'


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp("seas_wind")
    plain = d / "plain.toml"
    plain.write_text(SMALL_WIGLEY + WINDAGE + REQUEST)
    windy = d / "windy.toml"
    windy.write_text(SMALL_WIGLEY + WINDAGE + REQUEST + WIND_LINES)
    bare = d / "bare.toml"
    bare.write_text(SMALL_WIGLEY + REQUEST)
    return dict(plain=plain, windy=windy, bare=bare)


def cli_json(out, *args):
    r = subprocess.run([EXE, "seas", *map(str, args), "--out", str(out)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return json.loads((out / "seas.json").read_text())


def test_file_cli_and_python_give_one_request_bit_for_bit(files, tmp_path):
    by_file = cli_json(tmp_path / "a", files["windy"])
    by_flags = cli_json(tmp_path / "b", files["plain"], "--wind", "15", "--gusts")
    assert by_file == by_flags
    assert by_file["spec"]["wind"] == 15.0 and by_file["spec"]["gusts"] is True
    py_kw = capsize.Ship.from_file(str(files["plain"])).seas(wind=15.0, gusts=True)
    py_file = capsize.Ship.from_file(str(files["windy"])).seas()
    same(by_file, py_kw)
    same(by_file, py_file)
    # The wind per sea state: the same U, a lever and a heel, the gusts' σ_u.
    for c in py_kw["cells"]:
        w = c["wind"]
        assert w["speed_m_s"] == 15.0 and w["lever_m"] > 0
        assert 0 < w["static_heel_deg"] < w["capsize_lee_deg"] and w["capsize_windward_deg"] < 0
        assert w["gusts"] and w["gust_std_m_s"] == pytest.approx((6 * 0.003) ** 0.5 * 15.0, rel=1e-12)
    # "from_hs" and an integer speed are spelled alike everywhere too.
    a = cli_json(tmp_path / "c", files["plain"], "--wind", "from_hs")
    same(a, capsize.Ship.from_file(str(files["plain"])).seas(wind="from_hs"))
    assert a["cells"][1]["wind"]["speed_m_s"] > a["cells"][0]["wind"]["speed_m_s"]
    p = capsize.Ship.from_file(str(files["plain"])).seas(wind=15, gusts=True)
    assert dump(p["cells"]) == dump(py_kw["cells"])


def test_wind_goes_through_dask_to_the_same_bits(files):
    ship = capsize.Ship.from_file(str(files["windy"]))
    whole = ship.seas()
    p = cd.seas(ship, None, realisations_per_task=3)
    assert dump(p["cells"]) == dump(whole["cells"])
    assert p["cells"][0]["wind"] == whole["cells"][0]["wind"]


@pytest.mark.parametrize("kw, words", [
    (dict(wind=-5.0), "wind speed"),
    (dict(wind=0.0), "wind speed"),
    (dict(wind="breeze"), "from_hs"),
    (dict(gusts=True), "gusts need a mean wind"),
    (dict(wind=15.0, gusts=True, gust_kappa=0.5), "kappa"),
    (dict(wind=1000.0), "the wind alone capsizes"),
])
def test_bad_wind_is_a_value_error(files, kw, words):
    with pytest.raises(ValueError, match=words):
        capsize.Ship.from_file(str(files["plain"])).seas(**kw)


def test_wind_needs_a_windage_and_the_model_its_bias(files):
    with pytest.raises(ValueError, match="no windage"):
        capsize.Ship.from_file(str(files["bare"])).seas(wind=15.0)
    m = roll.Model.escape()
    kw = dict(omega0_rad_s=0.6, phi_v_deg=35.0, realisations=2, components=10, record_periods=10.0,
              methods=["flux"])
    with pytest.raises(ValueError, match="no windage"):
        roll.seas(m, wind=15.0, **kw)
    with pytest.raises(ValueError, match="bias"):
        roll.seas(m, wind=15.0, gusts=True, **kw)
