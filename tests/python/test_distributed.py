"""capsize.distributed on a LocalCluster of 2 worker processes: the same bits
as in-process whatever the workers and tasks, the CLI's store (resumable
either way), worker and client faults, and bad input."""

import json
import os
import re
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

distributed = pytest.importorskip("distributed")

import capsize  # noqa: E402
import capsize.distributed as cd  # noqa: E402
from capsize import roll  # noqa: E402
from cli_fixtures import require_cli  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
# A small grid: every test stays within seconds.
GRID = dict(nx=41, nv=35, cycles=8, steps_per_cycle=48, attractor_cycles=60)
CLI_GRID = ["--nx", "41", "--nv", "35", "--cycles", "8", "--steps", "48", "--attractor-cycles", "60"]
OMEGAS = [0.8, 0.875, 0.95]
FORCINGS = [0.0, 0.02, 0.04, 0.06, 0.08]
KEYS = ["omega", "f", "gim", "lim", "lim_normalized", "safe_fraction"]


def _same(a, b):
    for k in KEYS:
        assert a[k].dtype == b[k].dtype and a[k].shape == b[k].shape, k
        assert a[k].tobytes() == b[k].tobytes(), k


def _cli():
    exe = require_cli()
    return exe


def _cli_map(out, *extra):
    return subprocess.run(
        [_cli(), "integrity-map", "--omega", ",".join(map(str, OMEGAS)),
         "--forcing", ",".join(map(str, FORCINGS)), *CLI_GRID, "--out", str(out), *extra],
        capture_output=True, text=True, timeout=300)


@pytest.fixture(scope="module")
def client():
    from dask.distributed import Client, LocalCluster

    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    c = Client(cluster)
    yield c
    c.close()
    cluster.close()


@pytest.fixture(scope="module")
def reference():
    """The in-process (rayon) map."""
    return roll.integrity_map(roll.Model.escape(), OMEGAS, FORCINGS, **GRID)


class Stop(Exception):
    pass


def test_bitwise_identical_whatever_the_workers_and_tasks(client, reference, tmp_path):
    m = roll.Model.escape()
    for ppt in [1, 3, 100]:
        st = {}
        r = cd.integrity_map(m, OMEGAS, FORCINGS, client=client, points_per_task=ppt, stats=st,
                             store=str(tmp_path / f"m{ppt}.jsonl"), **GRID)
        _same(reference, r)
        # Per Omega, runs of at most ppt of its 4 points with F != 0.
        assert st["tasks"] == len(OMEGAS) * -(-4 // ppt)
        assert len(st["task_spans"]) == st["tasks"]
        assert all(s <= e for _, s, e in st["task_spans"])
    # Tasks on two threads each, and in this process (no client).
    _same(reference, cd.integrity_map(m, OMEGAS, FORCINGS, client=client, threads_per_task=2, **GRID))
    _same(reference, cd.integrity_map(m, OMEGAS, FORCINGS, client=None, points_per_task=2, **GRID))
    # Every stored file is the same bytes, whatever the task size.
    files = {(tmp_path / f"m{p}.jsonl").read_bytes() for p in [1, 3, 100]}
    assert len(files) == 1
    # The curve too.
    fs = [0.0, 0.03, 0.06, 0.09]
    curve = roll.integrity_curve(m, fs, **GRID)
    _same(curve, cd.integrity_curve(m, fs, client=client, points_per_task=1, **GRID))


def test_store_is_the_clis_and_resumes_either_way(client, tmp_path):
    m = roll.Model.escape()
    cli = _cli_map(tmp_path / "cli")
    assert cli.returncode == 0, cli.stderr
    cli_bytes = (tmp_path / "cli.jsonl").read_bytes()
    cli_json = json.loads((tmp_path / "cli.json").read_text())
    # A cluster run writes the CLI's file byte for byte.
    cd.integrity_map(m, OMEGAS, FORCINGS, client=client, points_per_task=2,
                     store=str(tmp_path / "dist.jsonl"), **GRID)
    assert (tmp_path / "dist.jsonl").read_bytes() == cli_bytes
    # A CLI run cut after 4 points (and mid-line) is finished on the cluster.
    lines = cli_bytes.split(b"\n")
    (tmp_path / "cut.jsonl").write_bytes(b"\n".join(lines[:5]) + b"\n" + lines[5][:30])
    seen = []
    r = cd.integrity_map(m, OMEGAS, FORCINGS, client=client, points_per_task=1,
                         store=str(tmp_path / "cut.jsonl"), progress=lambda d, t: seen.append((d, t)), **GRID)
    assert seen[0][0] > 4 and seen[-1] == (15, 15)
    assert (tmp_path / "cut.jsonl").read_bytes() == cli_bytes
    gim = np.array([[p["gim"] for p in cli_json["points"] if p["i_f"] == i] for i in range(len(FORCINGS))])
    assert gim.tobytes() == r["gim"].tobytes()
    # A cluster run interrupted after some points is finished by the CLI.
    def stop(done, total):
        if done >= 6:
            raise Stop
    with pytest.raises(Stop):
        cd.integrity_map(m, OMEGAS, FORCINGS, client=client, points_per_task=1,
                         store=str(tmp_path / "half.jsonl"), progress=stop, **GRID)
    half = (tmp_path / "half.jsonl").read_bytes()
    n = len(half.splitlines()) - 1
    # The store is flushed in point order, so one flush may carry every
    # point at once when the first ones finish last: then the interruption
    # came after the end. Cut such a store back to its first 6 points, so
    # the CLI always has a rest to finish.
    assert 6 <= n <= 15
    if n == 15:
        n = 6
        (tmp_path / "half.jsonl").write_bytes(b"\n".join(half.split(b"\n")[:n + 1]) + b"\n")
    resumed = _cli_map(tmp_path / "half")
    assert resumed.returncode == 0, resumed.stderr
    assert f"resuming {tmp_path / 'half.jsonl'}: {n} of 15 points done" in resumed.stderr
    assert (tmp_path / "half.jsonl").read_bytes() == cli_bytes


def test_a_killed_worker_loses_nothing(client, tmp_path):
    m = roll.Model.escape()
    grid = dict(GRID, nx=121, nv=121, cycles=16, steps_per_cycle=64)
    reference = roll.integrity_map(m, OMEGAS, FORCINGS, **grid)
    pids = client.run(os.getpid)
    killed = []

    def kill_one(done, total):
        if not killed:
            addr, pid = sorted(pids.items())[0]
            os.kill(pid, signal.SIGKILL)
            killed.append((addr, done))

    store = tmp_path / "killed.jsonl"
    r = cd.integrity_map(m, OMEGAS, FORCINGS, client=client, points_per_task=1, store=str(store),
                         progress=kill_one, **grid)
    # Killed with most of the map still to compute ...
    assert killed and killed[0][1] <= 5
    # ... while it held work, which Dask computed again elsewhere.
    removed = [msg for _, msg in client.get_events(killed[0][0])
               if isinstance(msg, dict) and msg.get("action") == "remove-worker"]
    assert removed and (removed[-1]["processing-tasks"] or removed[-1]["lost-computed-tasks"])
    _same(reference, r)
    # Every point once, in order.
    pts = [json.loads(line) for line in store.read_text().splitlines()[1:]]
    assert [(p["i_omega"], p["i_f"]) for p in pts] == [(i, j) for i in range(3) for j in range(5)]
    # The nanny restarts the worker for the next tests.
    client.wait_for_workers(2, timeout=60)
    assert set(client.run(os.getpid).values()) != set(pids.values())


def test_an_interrupted_client_resumes_locally(client, reference, tmp_path):
    m = roll.Model.escape()
    store = str(tmp_path / "int.jsonl")

    def stop(done, total):
        if done >= 4:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        cd.integrity_map(m, OMEGAS, FORCINGS, client=client, points_per_task=1, store=store,
                         progress=stop, **GRID)
    s = roll.IntegrityStore(store, m, OMEGAS, FORCINGS, **GRID)
    assert 4 <= len(s) < 15
    del s
    # No client: the rest is computed here.
    calls = []
    r = cd.integrity_map(m, OMEGAS, FORCINGS, store=store, progress=lambda d, t: calls.append(d), **GRID)
    _same(reference, r)
    assert calls[0] > 4


def test_unreachable_scheduler_fails_fast():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    t = time.monotonic()
    with pytest.raises(ConnectionError, match=f"cannot reach the Dask scheduler at tcp://127.0.0.1:{port}"):
        cd.connect(f"tcp://127.0.0.1:{port}", timeout=1.5)
    assert time.monotonic() - t < 30
    with pytest.raises(ValueError):
        cd.connect()


def test_store_of_another_configuration_is_refused(client, tmp_path):
    m = roll.Model.escape()
    store = str(tmp_path / "a.jsonl")
    cd.integrity_map(m, OMEGAS[:1], FORCINGS[:2], client=client, store=store, **GRID)
    before = Path(store).read_bytes()
    other = dict(GRID, nx=43)
    for kw in [dict(omegas=OMEGAS[:1], forcings=FORCINGS[:2], grid=other),
               dict(omegas=OMEGAS[:1], forcings=FORCINGS[:3], grid=GRID)]:
        with pytest.raises(OSError, match="another configuration"):
            cd.integrity_map(m, kw["omegas"], kw["forcings"], client=client, store=store, **kw["grid"])
    with pytest.raises(OSError, match="another configuration"):
        cd.integrity_map(roll.Model.escape(zeta=0.06), OMEGAS[:1], FORCINGS[:2], store=store, **GRID)
    # A curve is not a map.
    with pytest.raises(OSError, match="another configuration"):
        cd.integrity_curve(m.with_omega(OMEGAS[0]), FORCINGS[:2], store=store, **GRID)
    assert Path(store).read_bytes() == before
    # And the CLI refuses it the same way.
    cli = subprocess.run([_cli(), "integrity-map", "--omega", str(OMEGAS[0]), "--forcing", "0,0.03",
                          *CLI_GRID, "--out", store[:-6]], capture_output=True, text=True, timeout=120)
    assert cli.returncode == 1 and "another configuration" in cli.stderr
    # Bad lines and bad values.
    s = roll.IntegrityStore(store, m, OMEGAS[:1], FORCINGS[:2], **GRID)
    with pytest.raises(ValueError, match="already stored"):
        s.append([Path(store).read_text().splitlines()[1]])
    with pytest.raises(ValueError, match="not a store line"):
        s.append(["{}"])
    with pytest.raises(ValueError):
        cd.integrity_map(m, OMEGAS, FORCINGS, points_per_task=0, **GRID)
    with pytest.raises(ValueError):
        cd.integrity_map(m, [], FORCINGS, store=str(tmp_path / "empty.jsonl"), **GRID)
    assert not (tmp_path / "empty.jsonl").exists()
    with pytest.raises(ValueError):
        cd.integrity_map(m, OMEGAS, FORCINGS, store=str(tmp_path / "c0.jsonl"), **dict(GRID, cycles=0))
    assert not (tmp_path / "c0.jsonl").exists()


def test_a_worker_with_another_version_is_refused(client):
    addr = sorted(client.scheduler_info()["workers"])[0]
    m = roll.Model.escape()
    client.run(exec, "import capsize._capsize as c; c.__version__ = '0.0.0-other'", workers=[addr])
    try:
        with pytest.raises(cd.VersionMismatchError, match=f"{addr} runs 0.0.0-other"):
            cd.check_versions(client)
        with pytest.raises(cd.VersionMismatchError):
            cd.integrity_map(m, OMEGAS[:1], FORCINGS[:2], client=client, **GRID)
        with pytest.raises(cd.VersionMismatchError):
            cd.connect(client.scheduler.address, timeout=10)
        # A task landing on that worker refuses to run too.
        f = client.submit(cd._roll_task, capsize.__version__, m, [0.05], {}, workers=[addr], pure=False)
        with pytest.raises(cd.VersionMismatchError, match="this worker runs capsize 0.0.0-other"):
            f.result()
    finally:
        client.run(exec, f"import capsize._capsize as c; c.__version__ = {capsize.__version__!r}")
    assert set(cd.check_versions(client).values()) == {capsize.__version__}


def test_gz_and_roll_sweeps_match_in_process(client):
    hulls = [capsize.Hull.box(20.0, 8.0, 6.0), capsize.Hull.wigley(100.0, 10.0, 6.25, 8.0, nx=24, nz_below=6)]
    heels = [0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0]
    loadings = [dict(kg=1.0, volume=300.0), dict(kg=1.5, volume=400.0), dict(kg=2.0, volume=500.0)]
    for axis, per in [("fixed", 2), ("z", 1)]:
        r = cd.gz_sweep(hulls, loadings, heels, axis=axis, client=client, loadings_per_task=per)
        local = cd.gz_sweep(hulls, loadings, heels, axis=axis, client=None)
        for ih, h in enumerate(hulls):
            for il, load in enumerate(loadings):
                c = h.gz_curve(heels, **load) if axis == "fixed" else h.gz_free_trim(heels, axis="z", **load)
                for got in [r[ih][il], local[ih][il]]:
                    assert got["curve"].gz_m.tobytes() == c.gz_m.tobytes()
                    assert got["curve"].summary == c.summary
                    if axis == "fixed":
                        gm0 = c.summary["gm0_m"]
                        assert got["criteria"] == capsize.imo_criteria(heels, list(c.gz_m), gm0)
                    else:
                        assert got["criteria"] is None
    models = [roll.Model.escape(omega=w) for w in [0.8, 0.9]]
    values = [0.02, 0.04, 0.06]
    sw = cd.roll_sweeps(models, values, client=client, transient=40, record=8)
    for m, s in zip(models, sw):
        want = m.sweep(values, transient=40, record=8)
        for k in ["value", "up", "escaped", "period", "amplitude", "x_max", "x_min", "section_x"]:
            assert s[k].tobytes() == want[k].tobytes(), k


def test_command_line_mirrors_the_cli(client, tmp_path):
    from capsize.distributed.__main__ import parse_range

    ranges = ["--omega", "0.8:0.95:0.075", "--forcing", "0:0.08:0.02", *CLI_GRID]
    cli = subprocess.run([_cli(), "integrity-map", *ranges, "--out", str(tmp_path / "cli")],
                         capture_output=True, text=True, timeout=300)
    assert cli.returncode == 0, cli.stderr
    args = [sys.executable, "-m", "capsize.distributed", "integrity-map", *ranges]
    out = subprocess.run([*args, "--scheduler", client.scheduler.address, "--out", str(tmp_path / "py")],
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout)["points"] == 15
    assert (tmp_path / "py.jsonl").read_bytes() == (tmp_path / "cli.jsonl").read_bytes()
    # Ranges are read by the CLI's own parser, values as written.
    assert parse_range("0:0.08:0.02") == [0.0, 0.02, 0.04, 0.06, 0.08]
    assert parse_range("0.3, 0.5") == [0.3, 0.5]
    for bad in ["1:0:0.1", "0:1", "a,b", "0:1:0", "", "0.3, 0.5,"]:
        with pytest.raises(ValueError):
            parse_range(bad)
    bad = subprocess.run([*args, "--scheduler", "tcp://127.0.0.1:9", "--timeout", "1",
                          "--out", str(tmp_path / "x")], capture_output=True, text=True, timeout=120)
    assert bad.returncode == 1
    assert re.search(r"capsize: error: cannot reach the Dask scheduler at tcp://127.0.0.1:9", bad.stderr)
    bad = subprocess.run([*args, "--nx", "0", "--out", str(tmp_path / "y")], capture_output=True, text=True,
                         timeout=120)
    assert bad.returncode == 1 and "capsize: error:" in bad.stderr
    # A model from a hull: the same store (header and point) as the CLI's.
    hull = ["--model", "hull", "--hull", "box:L=10,B=10,D=10", "--kg", "3", "--volume", "500",
            "--zeta", "0.04", "--omega", "0.9", "--forcing", "0,0.05", "--nx", "21", "--nv", "17",
            "--cycles", "4", "--attractor-cycles", "20"]
    cli = subprocess.run([_cli(), "integrity-map", *hull, "--out", str(tmp_path / "hc")],
                         capture_output=True, text=True, timeout=300)
    assert cli.returncode == 0, cli.stderr
    py = subprocess.run([sys.executable, "-m", "capsize.distributed", "integrity-map", *hull,
                         "--out", str(tmp_path / "hp")], capture_output=True, text=True, timeout=300)
    assert py.returncode == 0, py.stderr
    assert (tmp_path / "hp.jsonl").read_bytes() == (tmp_path / "hc.jsonl").read_bytes()


def test_readme_cluster_example_runs_as_written(tmp_path):
    text = (ROOT / "README.md").read_text()
    block = re.search(r"<!-- distributed-example -->\s*```python\n(.*?)```", text, re.S)
    assert block, "README lacks the distributed example"
    (tmp_path / "example.py").write_text(block.group(1))
    out = subprocess.run([sys.executable, "example.py"], cwd=tmp_path, capture_output=True, text=True,
                         timeout=300)
    assert out.returncode == 0, out.stderr
    assert (tmp_path / "map.jsonl").exists()
