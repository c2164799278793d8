"""Scaling of dead ship's direct assessment on Dask (issue 23): the
second-generation assessment of one condition of the trial ship
(``examples/trial/ship.toml``, "Full load departure") by
``capsize.distributed.sgisc`` on a LocalCluster of 1 and then 2 worker
processes, one thread each (``RAYON_NUM_THREADS=1`` in the workers, so that
the scaling measured is Dask's, not rayon's inside one task). Round 1 is
the condition's page (one task), round 2 the simulated sea states of the
direct assessment (one task each); the result is checked to be the same to
the bit on both clusters.

    python benches/sgisc_direct_dask.py [SHIP.toml [CONDITION [HOURS]]]

The ship file is run with ``[sgisc] direct_dead_ship = { hours = HOURS }``
(3000 h per sea state by default, ten times the default, so that the
direct cells are long enough to time).

Measured on this project's 2-core machine on 2026-12-21, shared with four
other sessions' builds (load average 8.5 on 2 cores, so the figures are a
floor of the scaling, not its ceiling), 3000 h per sea state:

    workers 1: total 54.6 s, round 2 (10 direct cells) 25.3 s
    workers 2: total 45.5 s, round 2 (10 direct cells) 18.1 s
    round 2 speed-up 1.40x on 2 workers (ideal 2x)

Round 1 (the page: hull, booklet weather page, Levels 1 and 2 of the five
modes, one task) does not split; round 2 does. At the default 300 h per
sea state round 2 took 3.3 s on 1 worker (0.3 s per task), too little for
Dask to gain.
"""

import json
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

os.environ["RAYON_NUM_THREADS"] = "1"
# benches/distributed.py would shadow Dask's `distributed` package.
_HERE = Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != _HERE]

import capsize.distributed as cd  # noqa: E402
from dask.distributed import Client, LocalCluster  # noqa: E402

ROOT = _HERE.parent
#: Simulated hours per sea state (the default of [sgisc] is 300 h, about a
#: second of work per sea state: too little to time Dask's scaling).
HOURS = 3000.0


def main() -> None:
    src = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "examples/trial/ship.toml"
    condition = sys.argv[2] if len(sys.argv) > 2 else "Full load departure"
    hours = float(sys.argv[3]) if len(sys.argv) > 3 else HOURS
    # The ship file with its [sgisc] direct_dead_ship sized to `hours` (the
    # file's other paths must be absolute or built-in, as the trial ship's).
    text = src.read_text().replace("[sgisc]\n", f"[sgisc]\ndirect_dead_ship = {{ hours = {hours} }}\n", 1)
    tmp = tempfile.mkdtemp(prefix="sgisc-direct-bench-")
    ship = Path(tmp) / src.name
    ship.write_text(text)
    results = {}
    for workers in (1, 2):
        with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                          dashboard_address=None) as cluster, Client(cluster) as client:
            stats: dict = {}
            t0 = time.perf_counter()
            r = cd.sgisc(ship, condition=condition, client=client, stats=stats)
            total = time.perf_counter() - t0
            spans = stats["spans"][1]
            round2 = max(s[2] for s in spans) - min(s[1] for s in spans) if spans else 0.0
            results[workers] = (total, round2, stats["tasks"][1], r)
            print(f"workers {workers}: total {total:.1f} s, round 2 ({stats['tasks'][1]} direct cells) "
                  f"{round2:.1f} s", flush=True)
    shutil.rmtree(tmp, ignore_errors=True)
    a, b = results[1][3], results[2][3]
    strip = lambda r: json.dumps(r["conditions"], sort_keys=True)  # noqa: E731
    assert strip(a) == strip(b), "the result depends on the cluster"
    if results[2][1] > 0:
        print(f"round 2 speed-up {results[1][1] / results[2][1]:.2f}x on 2 workers (ideal 2x)")


if __name__ == "__main__":
    main()
