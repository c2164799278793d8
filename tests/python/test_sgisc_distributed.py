"""capsize.distributed.sgisc: the second-generation assessment spread over
Dask (one task per loading condition and one for the limiting KG curves)
returns exactly what the serial capsize.sgisc returns, here and on a
LocalCluster."""

import numpy as np
import pytest

import capsize
import capsize.distributed as cd

from cli_fixtures import SGISC_BOX as BOX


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


def test_a_local_cluster_is_the_serial_assessment(sgisc_box):
    distributed = pytest.importorskip("dask.distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            same(sgisc_box, cd.sgisc(BOX, client=client))
    assert len(sgisc_box["conditions"]) == 2
    assert sgisc_box["limiting"] is not None


def test_one_condition_here_is_the_serial_page(sgisc_box):
    one = cd.sgisc(str(BOX), condition="Light")
    assert [c["name"] for c in one["conditions"]] == ["Light"]
    assert one["limiting"] is None and one["limiting_note"] is None
    i = [c["name"] for c in sgisc_box["conditions"]].index("Light")
    same(sgisc_box["conditions"][i], one["conditions"][0])
    for key in ("index", "standard", "margin", "passed", "assessed"):
        same(sgisc_box[key][i:i + 1], one[key], key)


def test_a_bad_condition_is_refused_before_any_task():
    with pytest.raises(ValueError, match="Loaded"):
        cd.sgisc(BOX, condition="Nope")
