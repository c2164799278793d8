"""capsize.distributed.sgisc: the second-generation assessment spread over
Dask (one task per loading condition and one for the limiting KG curves)
returns exactly what the serial capsize.sgisc returns, here and on a
LocalCluster."""

import numpy as np
import pytest

import capsize
import capsize.distributed as cd

from cli_fixtures import ROOT

BOX = ROOT / "examples/sgisc/box.toml"


def same(a, b, path="r"):
    """a and b equal to the bit: dicts, lists, numpy arrays (NaN = NaN), numbers."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and list(a) == list(b), path
        for k in a:
            same(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, (list, tuple)):
        assert len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            same(x, y, f"{path}[{i}]")
    elif isinstance(a, np.ndarray):
        assert a.dtype == b.dtype and a.shape == b.shape, path
        assert a.tobytes() == b.tobytes(), path
    elif isinstance(a, float):
        assert repr(a) == repr(b), f"{path}: {a} != {b}"
    else:
        assert a == b, path


@pytest.fixture(scope="module")
def serial(sgisc_box):
    """The serial assessment (computed once for the session)."""
    return sgisc_box


def test_a_local_cluster_is_the_serial_assessment(serial):
    distributed = pytest.importorskip("dask.distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            same(serial, cd.sgisc(BOX, client=client))
    assert len(serial["conditions"]) == 2
    assert serial["limiting"] is not None


def test_one_condition_here_is_the_serial_page(serial):
    one = cd.sgisc(str(BOX), condition="Light")
    assert [c["name"] for c in one["conditions"]] == ["Light"]
    assert one["limiting"] is None and one["limiting_note"] is None
    i = [c["name"] for c in serial["conditions"]].index("Light")
    same(serial["conditions"][i], one["conditions"][0])
    for key in ("index", "standard", "margin", "passed", "assessed"):
        same(serial[key][i:i + 1], one[key], key)


def test_a_bad_condition_is_refused_before_any_task():
    with pytest.raises(ValueError, match="Loaded"):
        cd.sgisc(BOX, condition="Nope")
