"""Dead ship's direct assessment (issue 23, item 3) in Python: the Dask path
(one task per condition, then one per simulated sea state, combined in the
library) returns exactly the serial capsize.sgisc, here and on a
LocalCluster; the result's numpy array of direct indices."""

import math

import numpy as np
import pytest

import capsize
import capsize.distributed as cd

from cli_fixtures import SGISC_BOX
from test_sgisc_distributed import same


@pytest.fixture(scope="module")
def ship(tmp_path_factory):
    """The SGISC box barge, its Loaded condition, a small direct assessment
    (three sea states of 40 h, fixed seed) and no limiting curves."""
    text = SGISC_BOX.read_text()
    lines = [l for l in text.splitlines() if not l.startswith("direct_dead_ship")]
    text = "\n".join(lines) + "\nlimiting_kg = false\ndirect_dead_ship = { cells = 3, hours = 40.0, seed = 5 }\n"
    p = tmp_path_factory.mktemp("direct") / "box.toml"
    p.write_text(text)
    return p


@pytest.fixture(scope="module")
def serial(ship):
    return capsize.sgisc(ship, condition="Loaded")


def test_the_dask_path_is_the_serial_path_to_the_bit(ship, serial):
    stats = {}
    here = cd.sgisc(ship, condition="Loaded", stats=stats)
    same(serial, here)
    n_cells = stats["tasks"][1]
    assert stats["tasks"][0] == 1 and 1 <= n_cells <= 3, stats["tasks"]
    distributed = pytest.importorskip("dask.distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            same(serial, cd.sgisc(str(ship), condition="Loaded", client=client))


def test_the_direct_index_array_and_its_interval(serial):
    d = serial["direct_index"]
    assert d.shape == (1, len(capsize.SGISC_MODES)) and d.dtype == np.float64
    j = capsize.SGISC_MODES.index("dead_ship")
    mode = serial["conditions"][0]["page"]["modes"][j]
    direct = mode["direct"]
    assert direct is not None and direct["index_name"] == "C_direct"
    assert d[0, j] == direct["index"] and math.isfinite(d[0, j])
    for k, name in enumerate(capsize.SGISC_MODES):
        m = serial["conditions"][0]["page"]["modes"][k]
        assert (m["direct"] is None) == bool(np.isnan(d[0, k])), name
    value = {i["symbol"]: i["value"] for i in direct["intermediates"]}
    assert value["C_direct,lower"] <= direct["index"] <= value["C_direct,upper"]
    assert 1 <= value["cells simulated"] <= 3
    assert "seed 5" in direct["method"] and "40 h" in direct["method"]
    assert any("Level 2" in c for c in direct["comparison"])


def test_a_bad_plan_or_cell_is_a_value_error(ship):
    cond, plan, n = capsize._capsize._sgisc_condition_parts(str(ship), "Loaded")
    assert plan is not None and n >= 1
    with pytest.raises(ValueError):
        capsize._capsize._sgisc_dead_ship_cell("{not json", 0)
    with pytest.raises(ValueError, match="past the plan"):
        capsize._capsize._sgisc_dead_ship_cell(plan, n)
    with pytest.raises(ValueError, match="in order"):
        capsize._capsize._sgisc_condition_finish(cond, plan, [])
