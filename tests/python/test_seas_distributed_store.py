"""capsize.distributed.seas with store=PATH on a LocalCluster (threads, in
this process): the store is the file of `capsize seas --store`, byte for
byte whatever the split; a store begun by the CLI is finished on Dask and
one begun on Dask is finished by the CLI, to the CLI's own seas.json; an
interrupted Dask run keeps the sea states flushed; another request's store
is refused."""

import json
import subprocess

import pytest

distributed = pytest.importorskip("distributed")

import capsize  # noqa: E402
import capsize.distributed as cd  # noqa: E402
from capsize import roll  # noqa: E402

from cli_fixtures import EXE  # noqa: E402
from test_seas import MODEL_CLI, MODEL_KW, dump, same  # noqa: E402

N_CELLS = 4


class Stop(Exception):
    pass


@pytest.fixture(scope="module")
def client():
    from dask.distributed import Client, LocalCluster

    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None)
    c = Client(cluster)
    yield c
    c.close()
    cluster.close()


def cli(store, out):
    r = subprocess.run([EXE, "seas", "--model", "escape", *MODEL_CLI, "--store", str(store), "--out", str(out)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return json.loads((out / "seas.json").read_text())


def test_store_is_the_clis_and_resumes_either_way(client, tmp_path):
    m = roll.Model.escape()
    cli_json = cli(tmp_path / "cli.jsonl", tmp_path / "cli")
    cli_bytes = (tmp_path / "cli.jsonl").read_bytes()
    assert len(cli_bytes.splitlines()) == 1 + N_CELLS
    # A cluster run writes the CLI's file byte for byte, whatever the split,
    # and answers the CLI's seas.json.
    for per in (2, 6):
        path = tmp_path / f"dist{per}.jsonl"
        seen = []
        r = cd.seas(m, client, realisations_per_task=per, store=str(path),
                    progress=lambda d, t: seen.append((d, t)), **MODEL_KW)
        assert path.read_bytes() == cli_bytes, per
        same(cli_json, r)
        assert seen[-1] == (N_CELLS, N_CELLS)
    # A CLI store cut after one sea state (and mid-line) is finished on the
    # cluster: only the rest is computed.
    lines = cli_bytes.split(b"\n")
    cut = tmp_path / "cut.jsonl"
    cut.write_bytes(b"\n".join(lines[:2]) + b"\n" + lines[2][:40])
    seen, st = [], {}
    r = cd.seas(m, client, realisations_per_task=2, store=str(cut), stats=st,
                progress=lambda d, t: seen.append((d, t)), **MODEL_KW)
    assert cut.read_bytes() == cli_bytes
    same(cli_json, r)
    assert seen[0][0] > 1 and seen[-1] == (N_CELLS, N_CELLS)
    # Three sea states left, each of 6 realisations in 3 parts and a summary.
    assert st["tasks"] == 3 * (3 + 1)
    # A complete store computes nothing and answers the same.
    st = {}
    r = cd.seas(m, client, store=str(cut), stats=st, **MODEL_KW)
    assert st["tasks"] == 0
    same(cli_json, r)

    # A cluster run interrupted after some sea states is finished by the CLI.
    def stop(done, total):
        if done >= 2:
            raise Stop

    half = tmp_path / "half.jsonl"
    with pytest.raises(Stop):
        cd.seas(m, client, realisations_per_task=1, store=str(half), progress=stop, **MODEL_KW)
    kept = half.read_bytes()
    n = len(kept.splitlines()) - 1
    # The store is flushed in sea-state order, so one flush may carry every
    # sea state at once when the first finish last: then the interruption
    # came after the end. Cut such a store back to its first 2 sea states,
    # so the CLI always has a rest to finish.
    assert 2 <= n <= N_CELLS
    assert cli_bytes.startswith(kept)
    if n == N_CELLS:
        half.write_bytes(b"\n".join(kept.split(b"\n")[:3]) + b"\n")
    resumed = cli(half, tmp_path / "half")
    assert half.read_bytes() == cli_bytes
    assert resumed == cli_json


def test_an_interrupted_client_resumes_in_process_and_other_requests_are_refused(client, tmp_path):
    m = roll.Model.escape()
    whole = roll.seas(m, **MODEL_KW)
    store = tmp_path / "int.jsonl"

    def stop(done, total):
        if done >= 1:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        cd.seas(m, client, realisations_per_task=3, store=str(store), progress=stop, **MODEL_KW)
    assert 1 <= len(store.read_text().splitlines()) - 1 <= N_CELLS
    # No client: the rest is computed here, to the in-process bits.
    r = cd.seas(m, None, store=str(store), **MODEL_KW)
    assert dump(r["cells"]) == dump(whole["cells"])
    # The same store for another request (seed) or target is a FileError.
    with pytest.raises(capsize.FileError):
        cd.seas(m, client, store=str(store), **{**MODEL_KW, "seed": 9})
    with pytest.raises(OSError):
        cd.seas(roll.Model.escape(zeta=0.06), None, store=str(store), **MODEL_KW)
