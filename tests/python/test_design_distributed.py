"""The design bindings (capsize.admissible, design_scores, design_map,
DesignStore) and the distributed design map on a LocalCluster of 2 worker
processes: the same bits as in-process whatever the task split, one design's
scores equal to its map entry, the resumable store, and bad input."""

import math
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import capsize

ROOT = Path(__file__).resolve().parents[2]
# A small map: 5 x 5 designs (some inadmissible) of 5 Omega points each, the
# wedge by HB-3 (about a second of work).
OPTS = dict(grid=5, omega_points=5, method="hb-3", a1_range=(-2.0, 2.0), a2_range=(-2.0, 4.0))
# Constraint (a): a2 = 3*a1, partly outside the a2 bounds.
ENERGY = dict(grid=6, omega_points=7, energy=0.375, one_harmonic=False)
CRITERIA = ["energy", "melnikov_ak_min", "melnikov_omega", "melnikov_area", "wedge_ak0",
            "wedge_omega", "wedge_area", "one_harmonic_ak0", "one_harmonic_area"]
OPTIONAL = ["wedge_ak0", "wedge_omega", "one_harmonic_ak0"]
ARRAYS = ["a1", "a2", "admissible", "scored", *CRITERIA]


def _same(a, b):
    assert set(a) == set(b)
    for k in ARRAYS:
        assert a[k].dtype == b[k].dtype and a[k].shape == b[k].shape, k
        assert a[k].tobytes() == b[k].tobytes(), k
    assert a["constraint"] == b["constraint"] and a["options"] == b["options"]


def _a2_max(a1):
    return 3 + 2 * a1 if a1 >= -3 else (1 + a1) - (1 + a1) ** 2 / 4


@pytest.fixture(scope="module")
def reference():
    """The in-process (rayon) maps."""
    return capsize.design_map(**OPTS), capsize.design_map(**ENERGY)


def test_map_layout_and_nan_only_where_unscored(reference):
    m, e = reference
    assert m["a1"].tolist() == [-2.0, -1.0, 0.0, 1.0, 2.0]
    assert m["a2"].tolist() == [-2.0, -0.5, 1.0, 2.5, 4.0]
    assert m["melnikov_ak_min"].shape == (5, 5) and m["admissible"].dtype == np.bool_
    assert m["constraint"].startswith("(c)") and m["options"]["grid"] == 5
    # Admissible by brute force: R > 0 on a fine grid of (0, 1) and R'(1) < 0.
    x = np.linspace(1e-3, 1 - 1e-3, 4001)
    for j, a2 in enumerate(m["a2"]):
        for i, a1 in enumerate(m["a1"]):
            c = -1 - a1 + a2
            r = x + a1 * x**3 - a2 * x**5 + c * x**7
            dr1 = 1 + 3 * a1 - 5 * a2 + 7 * c
            brute = bool(np.all(r > 0) and dr1 < 0)
            assert m["admissible"][j, i] == brute == (a2 < _a2_max(a1)), (a1, a2)
    # Every admissible design of this map is scored; NaN exactly elsewhere,
    # and where a value does not exist (a wedge without a lowest point).
    assert m["admissible"].sum() == 17
    assert (m["scored"] == m["admissible"]).all()
    for k in CRITERIA:
        if k in OPTIONAL:
            assert np.isnan(m[k])[~m["scored"]].all(), k
        else:
            assert (np.isnan(m[k]) == ~m["scored"]).all(), k
    assert np.isfinite(m["wedge_ak0"][m["scored"]]).sum() >= 15
    assert np.allclose(m["energy"][m["scored"]],
                       ((9 + 3 * m["a1"][None, :] - m["a2"][:, None]) / 24)[m["scored"]], rtol=0, atol=1e-15)
    # Constraint (a): one design per a1 on a2 = 9 + 3*a1 - 24*E = 3*a1.
    assert e["a1"].shape == e["a2"].shape == e["wedge_area"].shape == (6,)
    assert np.allclose(e["a2"], 3 * e["a1"], rtol=0, atol=1e-12)
    inside = (e["a2"] >= -2.0) & (e["a2"] <= 4.0)
    assert (e["scored"] == inside).all() and 0 < inside.sum() < 6
    assert np.isnan(e["one_harmonic_ak0"]).all() and e["constraint"].startswith("(a)")
    assert np.allclose(e["energy"][inside], 0.375, rtol=0, atol=1e-15)


def test_design_scores_bit_for_bit_the_map_entry(reference):
    m, e = reference
    for (j, i) in [(1, 2), (2, 4), (0, 0)]:
        s = capsize.design_scores(float(m["a1"][i]), float(m["a2"][j]), **OPTS)
        assert m["scored"][j, i]
        for k in CRITERIA:
            v = math.nan if s[k] is None else s[k]
            assert np.float64(v).tobytes() == m[k][j, i].tobytes(), (k, j, i)
    i = int(np.flatnonzero(e["scored"])[0])
    s = capsize.design_scores(float(e["a1"][i]), float(e["a2"][i]), **ENERGY)
    assert s["one_harmonic_ak0"] is None and s["one_harmonic_area"] is None
    for k in CRITERIA:
        v = math.nan if s[k] is None else s[k]
        assert np.float64(v).tobytes() == e[k][i].tobytes(), k


def test_bad_input_raises_value_error():
    capsize.admissible(0.0, 0.0)
    capsize.admissible(-3.5, -4.1)  # a2_max(-3.5) = -4.0625
    with pytest.raises(ValueError, match=r"not admissible: R'\(1\)"):
        capsize.admissible(1.0, 5.0)  # a2 >= 3 + 2*a1
    with pytest.raises(ValueError, match=r"zero at x = 0\.\d+ inside \(0, 1\)"):
        capsize.admissible(-3.5, -4.05)
    with pytest.raises(ValueError, match="finite"):
        capsize.admissible(math.nan, 0.0)
    with pytest.raises(ValueError, match="not admissible"):
        capsize.design_scores(1.0, 5.0, omega_points=5)
    bad = [
        dict(a1_range=(1.0, 1.0)),  # empty bounds
        dict(a2_range=(2.0, -2.0)),
        dict(a1_range=(-2.0, -1.0), a2_range=(2.0, 4.0)),  # no admissible design inside
        dict(energy=5.0),  # no admissible curve in the bounds has it
        dict(zeta=-0.1),
        dict(zeta=0.0),
        dict(method="hb-x"),
        dict(grid=1),
        dict(omega_points=0),
        dict(omega_min=1.3, omega_max=0.5),
        dict(f_max=-1.0),
        dict(phi_v_deg=0.0),
    ]
    for b in bad:
        with pytest.raises(ValueError):
            capsize.design_map(**b)
        with pytest.raises(ValueError):
            capsize.design_scores(0.0, 0.0, **b)
    with pytest.raises(ValueError, match="exclude the whole admissible region"):
        capsize.design_map(a1_range=(-2.0, -1.0), a2_range=(2.0, 4.0))
    with pytest.raises(TypeError):
        capsize.design_map(gird=5)


class Stop(Exception):
    pass


def test_store_resumes_and_refuses_another_configuration(reference, tmp_path):
    import capsize.distributed as cd

    m, _ = reference
    full = tmp_path / "full.jsonl"
    _same(m, cd.design_map(None, rows_per_task=2, store=str(full), **OPTS))
    lines = full.read_bytes().split(b"\n")
    assert len(lines) == 1 + 5 + 1 and lines[-1] == b""
    assert lines[0].startswith(b'{"capsize_sweep":{"kind":"design_map"') and b"max_iters" not in lines[0]
    # Interrupted after 2 rows, and a third cut mid-line: resumed to the same bytes.
    cut = tmp_path / "cut.jsonl"

    def stop(done, total):
        if done >= 2:
            raise Stop

    with pytest.raises(Stop):
        cd.design_map(None, rows_per_task=1, store=str(cut), progress=stop, **OPTS)
    assert len(capsize.DesignStore(str(cut), **OPTS)) == 2
    cut.write_bytes(cut.read_bytes() + lines[3][:25])
    seen = []
    r = cd.design_map(None, rows_per_task=1, store=str(cut), progress=lambda d, t: seen.append((d, t)), **OPTS)
    _same(m, r)
    assert seen == [(3, 5), (4, 5), (5, 5)]
    assert cut.read_bytes() == full.read_bytes()
    # Another configuration is refused, not mixed.
    for other in [dict(OPTS, zeta=0.11), dict(OPTS, grid=6), dict(OPTS, one_harmonic=False)]:
        with pytest.raises(OSError, match="another configuration"):
            cd.design_map(None, store=str(full), **other)
    st = capsize.DesignStore(str(full), **OPTS)
    assert st.rows == 5 and st.row_len == 5 and st.done == [0, 1, 2, 3, 4]
    with pytest.raises(ValueError, match="already stored"):
        st.append([lines[1].decode()])
    part = capsize.DesignStore(str(tmp_path / "part.jsonl"), **OPTS)
    with pytest.raises(ValueError, match="not finished"):
        part.result()
    # A row of another map (its designs' a1, a2 differ) is refused.
    other = capsize.DesignStore(str(tmp_path / "o.jsonl"), **dict(OPTS, a1_range=(-2.0, 1.0)))
    with pytest.raises(ValueError, match="not one of this map's"):
        other.append([lines[1].decode()])
    with pytest.raises(ValueError):
        cd.design_map(None, rows_per_task=0, **OPTS)


@pytest.fixture(scope="module")
def client():
    pytest.importorskip("distributed")
    from dask.distributed import Client, LocalCluster

    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    c = Client(cluster)
    yield c
    c.close()
    cluster.close()


def test_bitwise_identical_whatever_the_split(client, reference, tmp_path):
    import capsize.distributed as cd

    m, e = reference
    for rpt in [1, 3]:
        st = {}
        r = cd.design_map(client, rows_per_task=rpt, stats=st, store=str(tmp_path / f"d{rpt}.jsonl"), **OPTS)
        _same(m, r)
        assert st["tasks"] == -(-5 // rpt) and st["rows_per_task"] == rpt
        # The tasks ran on both workers' processes (rows_per_task=1: 5 tasks).
        if rpt == 1:
            assert len({pid for pid, _, _ in st["task_spans"]}) == 2
    assert (tmp_path / "d1.jsonl").read_bytes() == (tmp_path / "d3.jsonl").read_bytes()
    # Tasks on two threads each; constraint (a) in tasks of 1 and 4 designs.
    _same(m, cd.design_map(client, threads_per_task=2, **OPTS))
    for rpt in [1, 4]:
        _same(e, cd.design_map(client, rows_per_task=rpt, **ENERGY))
    # A store started in-process is finished on the cluster.
    p = tmp_path / "mixed.jsonl"

    def stop(done, total):
        raise Stop

    with pytest.raises(Stop):
        cd.design_map(None, rows_per_task=1, store=str(p), progress=stop, **OPTS)
    assert len(capsize.DesignStore(str(p), **OPTS)) == 1
    _same(m, cd.design_map(client, rows_per_task=2, store=str(p), **OPTS))
    assert p.read_bytes() == (tmp_path / "d1.jsonl").read_bytes()
    with pytest.raises(ValueError):
        cd.design_map(client, a1_range=(1.0, 1.0))


def test_readme_design_example_runs_as_written(tmp_path):
    pytest.importorskip("distributed")
    text = (ROOT / "README.md").read_text()
    block = re.search(r"<!-- design-distributed-example -->\s*```python\n(.*?)```", text, re.S)
    assert block, "README lacks the distributed design example"
    (tmp_path / "example.py").write_text(block.group(1))
    out = subprocess.run([sys.executable, "example.py"], cwd=tmp_path, capture_output=True, text=True,
                         timeout=300)
    assert out.returncode == 0, out.stderr
    assert (tmp_path / "design.jsonl").exists()


def test_design_gives_optima_and_the_report():
    d = capsize.design(grid=3, omega_points=5, method="hb-3", one_harmonic=False, max_iters=3)
    assert d["criteria"] == ["melnikov_min", "melnikov_area", "wedge_min", "wedge_area"]
    assert len(d["optima"]) == 4
    assert "(c) no constraint" in d["constraint"]
    assert "Optima" in d["report"]
    best = [o for o in d["optima"] if o is not None]
    assert best, d["optima"]
    with pytest.raises(ValueError):
        capsize.design(grid=3, zeta=-1.0)


def test_design_slices_and_the_hull_family_from_python():
    s = capsize.design_slices([0.2], [], grid=3, omega_points=5, max_iters=2)
    values = [(x["parameter"], x["value"]) for x in s["slices"]]
    assert ("zeta", 0.2) in values and ("zeta", 0.1) in values
    assert "report" in s and all(len(x["optima"]) == 4 for x in s["slices"])
    f = capsize.hull_family([4.8], [8.0], tabulated=False, omega_points=5)
    (m,) = f["members"]
    assert m["kg_m"] == 4.8 and m["depth_m"] == 8.0
    # GM_T of the hull falls by exactly ΔKG with KG: check against KG 4.9.
    g = capsize.hull_family([4.9], [8.0], tabulated=False, omega_points=5)["members"][0]
    assert abs((m["gm_m"] - g["gm_m"]) - 0.1) < 1e-9
    with pytest.raises(ValueError):
        capsize.design_slices([-1.0], [], grid=3)


def test_omega_band_from_python():
    opts = dict(omega_points=5, method="hb-3", one_harmonic=False)
    given = capsize.design_scores(-1.0, 0.0, **opts)
    breaking = capsize.design_scores(-1.0, 0.0, omega_band="breaking", **opts)
    assert given["melnikov_band"] is None
    band = breaking["melnikov_band"]
    assert band is not None and 0.5 <= band["omega1"] < band["omega2"] <= 1.3
    with pytest.raises(ValueError, match="given or breaking"):
        capsize.design_scores(-1.0, 0.0, omega_band="nope")
