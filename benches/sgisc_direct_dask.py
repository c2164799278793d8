"""Scaling of dead ship's direct assessment on Dask (issue 23): the
second-generation assessment of one condition of the trial ship
(``examples/trial/ship.toml``, "Full load departure") by
``capsize.distributed.sgisc`` on a LocalCluster of 1 and then 2 worker
processes, one thread each (``RAYON_NUM_THREADS=1`` in the workers, so that
the scaling measured is Dask's, not rayon's inside one task). Round 1 is
the condition's page (one task), round 2 the simulated sea states of the
direct assessment (one task each); the result is checked to be the same to
the bit on both clusters.

    python benches/sgisc_direct_dask.py [SHIP.toml [CONDITION]]

Measured on this project's 2-core machine (shared with other jobs, so
the figures are indicative), default [sgisc] direct_dead_ship (10 sea
states, 300 h each):

    workers 1: total 15.6 s, round 2 (10 direct cells) 7.9 s
    workers 2: total 12.4 s, round 2 (10 direct cells) 4.3 s
    round 2 speed-up 1.84x on 2 workers (ideal 2x)
"""

import json
import os
import sys
import time
from pathlib import Path

os.environ["RAYON_NUM_THREADS"] = "1"

import capsize.distributed as cd  # noqa: E402
from dask.distributed import Client, LocalCluster  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ship = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "examples/trial/ship.toml"
    condition = sys.argv[2] if len(sys.argv) > 2 else "Full load departure"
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
    a, b = results[1][3], results[2][3]
    strip = lambda r: json.dumps(r["conditions"], sort_keys=True)  # noqa: E731
    assert strip(a) == strip(b), "the result depends on the cluster"
    if results[2][1] > 0:
        print(f"round 2 speed-up {results[1][1] / results[2][1]:.2f}x on 2 workers (ideal 2x)")


if __name__ == "__main__":
    main()
