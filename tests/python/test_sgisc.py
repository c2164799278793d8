"""capsize.sgisc: the same assessment as `capsize sgisc`, numpy arrays over
(condition, mode, level) consistent with the nested results, and bad input
raised as ValueError."""

import json
import subprocess
from pathlib import Path

import numpy as np
import pytest

import capsize
from cli_fixtures import EXE, ROOT, SGISC_BOX as BOX


def test_python_is_the_cli(tmp_path, sgisc_box):
    r = sgisc_box
    out = subprocess.run(
        [EXE, "sgisc", str(BOX), "--out", str(tmp_path), "-q", "--json"],
        check=True,
        capture_output=True,
        text=True,
    )
    cli = json.loads(out.stdout)
    assert [c["name"] for c in cli["conditions"]] == [c["name"] for c in r["conditions"]]
    for a, b in zip(cli["conditions"], r["conditions"]):
        assert a["page"]["modes"] == b["page"]["modes"]
    assert cli["unverified"] == r["unverified"]


def test_arrays_follow_the_nested_results(sgisc_box):
    r = sgisc_box
    n = len(r["conditions"])
    assert r["index"].shape == (n, 5, 2) and r["passed"].dtype == bool
    for i, c in enumerate(r["conditions"]):
        for m in c["page"]["modes"]:
            j = capsize.SGISC_MODES.index(m["mode"])
            for k, key in enumerate(("level1", "level2")):
                lv = m[key]
                assert r["passed"][i, j, k] == (lv["verdict"] == "pass")
                assert r["assessed"][i, j, k] == (lv["verdict"] != "not_assessed")
                if lv["index"] is None:
                    assert np.isnan(r["index"][i, j, k])
                else:
                    assert r["index"][i, j, k] == lv["index"]
                    # The margin's sign is the verdict.
                    assert (r["margin"][i, j, k] >= 0) == r["passed"][i, j, k]
    lim = r["limiting"]
    if lim is not None:
        for curve in lim["curves"]:
            assert curve["kg_max_m"].shape == curve["displacement_t"].shape


def test_one_condition_and_bad_input():
    r = capsize.sgisc(BOX, condition="Light")
    assert [c["name"] for c in r["conditions"]] == ["Light"]
    assert r["limiting"] is None
    with pytest.raises(ValueError, match="Loaded"):
        capsize.sgisc(BOX, condition="Nope")
    with pytest.raises(OSError):
        capsize.sgisc(ROOT / "no/such/ship.toml")


def test_a_negative_speed_is_a_value_error(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(BOX.read_text().replace("service_speed_kn = 10.0", "service_speed_kn = -1.0"))
    with pytest.raises(ValueError, match="service_speed_kn"):
        capsize.sgisc(bad)
