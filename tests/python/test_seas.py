"""`capsize seas`, `Ship.seas` and `roll.seas` are one request
(capsize::spec::SeasSpec): the same ship file or model and options give
bitwise the CLI's seas.json from Python (compared with ==); the arrays come
as numpy and say what the dict says; the keywords default to SeasSpec's; a
store resumes to the same bits; capsize.distributed.seas gives the same bits
whatever the split of the realisations; bad input is capsize.InputError."""

import json
import math
import pickle
import subprocess
from pathlib import Path

import numpy as np
import pytest

import capsize
import capsize.distributed as cd
from capsize import roll

from cli_fixtures import EXE, ROOT, SMALL_WIGLEY

SHIP = SMALL_WIGLEY + """[seas]
hs_m = [8.0]
tz_s = [9.0, 10.0]
realisations = 8
components = 60
record_periods = 120.0
transient_periods = 10.0
"""

# The scaled model's request: small enough for a second.
MODEL_KW = dict(omega0_rad_s=0.6, phi_v_deg=35.0, hs_m=[5.0, 6.0], tz_s=[8.0, 10.0], realisations=6,
                components=40, record_periods=60.0, transient_periods=5.0,
                methods=["brute_force", "flux"])
MODEL_CLI = ["--omega0", "0.6", "--phi-v", "35", "--hs", "5,6", "--tz", "8,10", "--realisations", "6",
             "--components", "40", "--record-periods", "60", "--transient-periods", "5",
             "--methods", "brute-force,flux"]


def same(c, p, where="answer"):
    """The CLI's JSON value c is the Python value p, bit for bit (numpy
    arrays as lists, NaN where the JSON has null); keys Python adds are
    ignored."""
    if isinstance(p, np.ndarray):
        p = [None if (isinstance(x, float) and math.isnan(x)) else x for x in p.tolist()]
    if isinstance(c, dict):
        assert isinstance(p, dict), where
        for k, v in c.items():
            assert k in p, f"{where}.{k}"
            same(v, p[k], f"{where}.{k}")
    elif isinstance(c, list):
        assert isinstance(p, (list, tuple)) and len(c) == len(p), where
        for i, (a, b) in enumerate(zip(c, p)):
            same(a, b, f"{where}[{i}]")
    else:
        assert c == p and type(c) is type(p), (where, c, p)


def dump(x):
    """JSON text of an answer's part, numpy arrays as lists: equal text,
    equal bits (floats are written to round-trip)."""
    return json.dumps(x, default=lambda a: a.tolist())


def run_cli(*args):
    r = subprocess.run([EXE, "seas", *map(str, args)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r


@pytest.fixture(scope="module")
def ship_file(tmp_path_factory):
    p = tmp_path_factory.mktemp("seas") / "ship.toml"
    p.write_text(SHIP)
    return p


@pytest.fixture(scope="module")
def ship_answer(ship_file):
    return capsize.Ship.from_file(str(ship_file)).seas()


def test_ship_cli_and_python_agree_bit_for_bit(ship_file, ship_answer, tmp_path):
    out = tmp_path / "out"
    run_cli(ship_file, "--out", out)
    c = json.loads((out / "seas.json").read_text())
    same(c, ship_answer)
    # The ship file's [seas] table is the request Python ran.
    assert ship_answer["spec"]["tz_s"] == [9.0, 10.0] and ship_answer["spec"]["realisations"] == 8
    assert len(ship_answer["cells"]) == 2
    # A keyword replaces the file's value, as an option does on the command line.
    out2 = tmp_path / "out2"
    run_cli(ship_file, "--out", out2, "--tz", "9", "--seed", "3", "--methods", "brute-force")
    c2 = json.loads((out2 / "seas.json").read_text())
    p2 = capsize.Ship.from_file(str(ship_file)).seas(tz_s=9.0, seed=3, methods=["brute_force"])
    same(c2, p2)


def test_fft_synthesis_is_one_request_in_the_cli_python_and_the_file(ship_file, tmp_path):
    # --synthesis fft, the keyword and the [seas] key are the same request.
    out = tmp_path / "fft"
    run_cli(ship_file, "--out", out, "--synthesis", "fft", "--tz", "9")
    c = json.loads((out / "seas.json").read_text())
    p = capsize.Ship.from_file(str(ship_file)).seas(synthesis="fft", tz_s=9.0)
    same(c, p)
    assert p["spec"]["synthesis"] == "fft"
    f = tmp_path / "fft.toml"
    f.write_text(ship_file.read_text().replace("[seas]", '[seas]\nsynthesis = "fft"', 1))
    same(c, capsize.Ship.from_file(str(f)).seas(tz_s=9.0))
    # Not the phasors' bits: the frequencies sit on the record's grid.
    ph = capsize.Ship.from_file(str(ship_file)).seas(tz_s=9.0)
    assert dump(ph["cells"]) != dump(p["cells"])
    with pytest.raises(capsize.InputError):
        capsize.Ship.from_file(str(ship_file)).seas(synthesis="wavelets")


def test_model_cli_and_python_agree_bit_for_bit(tmp_path):
    out = tmp_path / "m"
    run_cli("--model", "escape", *MODEL_CLI, "--out", out)
    c = json.loads((out / "seas.json").read_text())
    p = roll.seas(roll.Model.escape(), **MODEL_KW)
    same(c, p)
    assert p["target"] == "scaled model" and len(p["cells"]) == 4


def test_the_arrays_say_what_the_dict_says(ship_answer):
    a = ship_answer
    n = len(a["cells"])
    for key in ("hs_m", "tz_s", "tp_s", "p_cell", "rate_per_h", "rate_lower_per_h",
                "rate_upper_per_h", "probability", "p_lower", "p_upper"):
        assert isinstance(a[key], np.ndarray) and a[key].shape == (n,), key
    assert list(a["hs_m"]) == [8.0, 8.0] and list(a["tz_s"]) == [9.0, 10.0]
    assert np.isnan(a["tp_s"]).all() and np.isnan(a["p_cell"]).all()
    T = a["spec"]["exposure_h"]
    for k, c in enumerate(a["cells"]):
        b = c["brute_force"]
        t = b["times_to_capsize_s"]
        assert isinstance(t, np.ndarray) and t.size == b["capsizes"]
        # Each capsize happens within its realisation's record.
        record_s = a["spec"]["record_periods"] * a["natural_period_s"]
        assert ((t > 0) & (t <= record_s * (1 + 1e-12))).all()
        # The maxima histogram: one count per bin, edges increasing.
        e, m = b["maxima_edges_deg"], b["maxima_counts"]
        assert e.size == m.size + 1 and (np.diff(e) > 0).all() and m.sum() > 0
        assert m.dtype.kind == "u"
        # The upcrossing arrays are the list's columns; rates fall with the angle.
        ups = b["upcrossings"]
        assert list(b["upcrossing_angle_deg"]) == [u["angle_deg"] for u in ups]
        assert list(b["upcrossing_upper_per_h"]) == [u["upper_per_h"] for u in ups]
        r = b["upcrossing_rate_per_h"]
        seen = ~np.isnan(r)
        assert all((u["rate_per_h"] is None) == (not s) for u, s in zip(ups, seen))
        assert r[seen][0] >= r[seen][-1]
        assert (b["upcrossing_lower_per_h"] <= np.where(seen, r, np.inf)).all()
        # The headline rate is the best method's, P = 1 - exp(-λT) at its ends.
        best = c["best"]
        src = c["split_time"] if best["method"] == "split_time" else b
        assert a["rate_upper_per_h"][k] == src["upper_per_h"]
        assert a["p_upper"][k] == best["p_upper"]
        assert abs(best["p_upper"] - (1 - math.exp(-src["upper_per_h"] * T))) < 1e-12
        if best["probability"] is None:
            assert np.isnan(a["rate_per_h"][k]) and np.isnan(a["probability"][k])
        else:
            assert a["rate_lower_per_h"][k] <= a["rate_per_h"][k] <= a["rate_upper_per_h"][k]


def test_split_time_chooses_its_metric_from_the_data_and_says_so():
    kw = {**MODEL_KW, "methods": ["split_time"], "hs_m": [3.0], "tz_s": [10.0], "realisations": 20,
          "record_periods": 100.0}
    st = roll.seas(roll.Model.escape(), **kw)["cells"][0]["split_time"]
    auto = st["auto"]
    assert auto["energy"] == (auto["energy_p_value"] >= 0.05)
    assert (st["metric"], st["tail_model"]) == (("energy", "exponential") if auto["energy"] else ("roll_rate", "gpd"))
    # The metric and tail it chose, given explicitly: the same estimate, bit for bit.
    given = roll.seas(roll.Model.escape(), **kw, split_metric=st["metric"], split_tail=st["tail_model"])
    g = given["cells"][0]["split_time"]
    assert g["auto"] is None and g["metric"] == st["metric"]
    assert (g["rate_per_h"], g["lower_per_h"], g["upper_per_h"]) == (st["rate_per_h"], st["lower_per_h"], st["upper_per_h"])


def test_keywords_default_to_the_spec():
    d = capsize._capsize._spec_defaults()["seas"]
    p = roll.seas(roll.Model.escape(), omega0_rad_s=0.6, phi_v_deg=35.0, realisations=2,
                  components=10, record_periods=10.0, methods=["flux"])
    got = dict(p["spec"])
    for k in ("omega0_rad_s", "phi_v_deg", "realisations", "components", "record_periods", "methods"):
        got.pop(k)
        d.pop(k)
    assert got == d
    assert d["hs_m"] == [4.0] and d["spectrum"] == "ittc"
    # A built ship has no [seas] table: the spec's defaults, its hull source as its name.
    s = capsize.Ship(capsize.Hull.from_spec("box:L=40,B=10,D=6"), kg=3.0, volume=1200.0,
                     inertia={"kind": "gyradius", "kxx_m": 4.0, "added_fraction": 0.15},
                     damping={"kind": "zeta", "zeta": 0.05})
    a = s.seas(methods=["flux"], components=10)
    assert f'hull="{a["target"]}"' in repr(s) and a["spec"]["hs_m"] == [4.0]


def test_a_store_resumes_to_the_same_bits(tmp_path):
    store = tmp_path / "seas.jsonl"
    whole = roll.seas(roll.Model.escape(), **MODEL_KW)
    first = roll.seas(roll.Model.escape(), store=str(store), **MODEL_KW)
    lines = store.read_text().splitlines()
    assert len(lines) == 1 + 4
    # Cut the store back to one finished sea state, as a stopped run leaves it.
    store.write_text("\n".join(lines[:2]) + "\n")
    again = roll.seas(roll.Model.escape(), store=str(store), **MODEL_KW)
    for a in (first, again):
        assert dump(a["cells"]) == dump(whole["cells"])
        assert a["rate_upper_per_h"].tobytes() == whole["rate_upper_per_h"].tobytes()
    assert len(store.read_text().splitlines()) == 5
    # Another request's store is refused.
    with pytest.raises(capsize.FileError):
        roll.seas(roll.Model.escape(), store=str(store), **{**MODEL_KW, "seed": 9})


def test_distributed_totals_are_bitwise_whatever_the_split(ship_file, ship_answer):
    model = roll.Model.escape()
    whole = roll.seas(model, **MODEL_KW)
    ref = dump(whole["cells"])
    for per in (1, 4, 6, 100):
        stats = {}
        p = cd.seas(model, None, realisations_per_task=per, stats=stats, **MODEL_KW)
        assert dump(p["cells"]) == ref, per
        assert stats["tasks"] == 4 * (1 + -(-6 // per))
        assert p["probability"].tobytes() == whole["probability"].tobytes()
    # A ship, pickled as a worker receives it.
    ship = pickle.loads(pickle.dumps(capsize.Ship.from_file(str(ship_file))))
    p = cd.seas(ship, None, realisations_per_task=3)
    assert dump(p["cells"]) == dump(ship_answer["cells"])
    with pytest.raises(ValueError):
        cd.seas(model, None, realisations_per_task=0, **MODEL_KW)


def test_distributed_on_an_in_process_dask_client():
    pytest.importorskip("distributed")
    from dask.distributed import Client

    model = roll.Model.escape()
    whole = roll.seas(model, **MODEL_KW)
    with Client(processes=False, n_workers=1, threads_per_worker=2, dashboard_address=None) as client:
        done = []
        p = cd.seas(model, client, realisations_per_task=4, progress=lambda d, n: done.append((d, n)),
                    **MODEL_KW)
    assert dump(p["cells"]) == dump(whole["cells"])
    assert done[-1] == (4, 4)


@pytest.mark.parametrize("kw", [
    dict(hs_m=-2.0), dict(tz_s=[0.0]), dict(gamma=0.5, spectrum="jonswap", tp_s=[10.0]),
    dict(components=0), dict(exposure_h=0.0), dict(realisations=0), dict(split_fraction=1.0),
    dict(methods=[]), dict(methods=["guess"]), dict(spectrum="nope"), dict(no_such_key=1),
    dict(hs_m="big"), dict(hs_m=[float("nan")]), dict(scatter="/no/such/table.csv"),
    dict(split_tail="exponential"), dict(split_metric="guess"),
])
def test_bad_input_is_an_input_error(kw):
    with pytest.raises((capsize.InputError, capsize.FileError)) as e:
        roll.seas(roll.Model.escape(), **{**MODEL_KW, **kw})
    if "scatter" not in kw:
        assert e.type is capsize.InputError
    assert str(e.value)
    if "no_such_key" in kw:
        assert "no_such_key" in str(e.value)


def test_wrong_targets_are_input_errors(ship_file):
    with pytest.raises(capsize.InputError):
        roll.seas(capsize.Ship.from_file(str(ship_file)))
    with pytest.raises(capsize.InputError):
        cd.seas("not a ship", None)
    with pytest.raises(capsize.InputError):
        capsize.Ship.from_file(str(ship_file)).seas(axis="w")
    # A scaled model in a sea needs its omega0 (for hours).
    with pytest.raises(capsize.InputError, match="omega0"):
        roll.seas(roll.Model.escape(), phi_v_deg=35.0, methods=["flux"])
