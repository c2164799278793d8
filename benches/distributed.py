"""Bench of capsize.distributed (issue 15): an integrity map (or a design
map) on a LocalCluster of single-threaded worker processes against the
in-process (rayon) run.

    .venv/bin/python benches/distributed.py                 # 41 x 41 map of 201^2 grids
    .venv/bin/python benches/distributed.py --n-omega 11 --n-f 11
    .venv/bin/python benches/distributed.py design          # 21 x 21 design map (--design-grid)

Prints, for the same map: the in-process wall time and CPU time, the
cluster's, their throughput ratio (target >= 0.90) by wall clock and by CPU
time (the CPU figure is robust to other load on the machine), and the
per-task overhead: the mean gap between consecutive tasks on a worker,
against the mean task's work (target < 5%), beside the workers' idle
fraction from all causes (start-up, the tail, overhead). The load average is printed before and
after: on a shared machine, compare the CPU-time figures.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import sys
import time

# This file's name would shadow the `distributed` package: drop its folder.
_HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:] = [p for p in sys.path if os.path.abspath(p or ".") != _HERE]

import numpy as np  # noqa: E402


def _cpu_self() -> float:
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


def _load() -> str:
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--n-omega", type=int, default=41)
    ap.add_argument("--n-f", type=int, default=41)
    ap.add_argument("--grid", type=int, default=201)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--points-per-task", type=int, default=None)
    ap.add_argument("--json", help="also write the figures here")
    ap.add_argument("workload", nargs="?", choices=["integrity", "design"], default="integrity")
    ap.add_argument("--design-grid", type=int, default=21, help="design map points per axis")
    ap.add_argument("--rows-per-task", type=int, default=None, help="design map rows per task")
    a = ap.parse_args()

    from dask.distributed import Client, LocalCluster

    from capsize import roll
    import capsize.distributed as cd

    if a.workload == "design":
        return _design(a)

    model = roll.Model.escape(zeta=0.05)
    omegas = list(np.linspace(0.6, 1.2, a.n_omega))
    forcings = list(np.linspace(0.0, 0.12, a.n_f))
    grid = dict(nx=a.grid, nv=a.grid)
    points = a.n_omega * a.n_f
    print(f"integrity map {a.n_omega} x {a.n_f} of {a.grid}^2 grids ({points} points); "
          f"{os.cpu_count()} cores; load {_load()}")

    t0, c0 = time.perf_counter(), _cpu_self()
    inproc = roll.integrity_map(model, omegas, forcings, **grid)
    t_in, c_in = time.perf_counter() - t0, _cpu_self() - c0
    print(f"in-process (rayon): {t_in:.1f} s wall, {c_in:.1f} s CPU, {points / t_in:.2f} points/s; "
          f"load {_load()}")

    with LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        client.wait_for_workers(a.workers)
        cpu0 = client.run(_cpu_self)
        st: dict = {}
        t0 = time.perf_counter()
        dist = cd.integrity_map(model, omegas, forcings, client=client, stats=st,
                                points_per_task=a.points_per_task, **grid)
        t_cl = time.perf_counter() - t0
        cpu1 = client.run(_cpu_self)
        c_cl = sum(cpu1[w] - cpu0[w] for w in cpu1 if w in cpu0)
    same = all(inproc[k].tobytes() == dist[k].tobytes() for k in inproc)
    work = np.array(st["task_seconds"])
    tasks = len(work)
    # Per-task overhead: the gaps between one task's end and the next's start
    # on the same worker (dispatch, transfer, scheduling); idle time after a
    # worker's last task (the tail) is not per task and is reported apart.
    overhead = _overhead(st["task_spans"])
    idle = 1.0 - work.sum() / (a.workers * t_cl)
    ppt = a.points_per_task or cd.default_points_per_task(a.grid, a.grid, 16, 64)
    print(f"LocalCluster {a.workers} x 1 thread: {t_cl:.1f} s wall, {c_cl:.1f} s worker CPU, "
          f"{points / t_cl:.2f} points/s; {tasks} tasks ({ppt} points per task), "
          f"mean task {work.mean():.2f} s (max {work.max():.2f}); load {_load()}")
    figures = {
        "points": points,
        "grid": a.grid,
        "inprocess_wall_s": t_in,
        "inprocess_cpu_s": c_in,
        "cluster_wall_s": t_cl,
        "cluster_worker_cpu_s": c_cl,
        "throughput_ratio_wall": t_in / t_cl,
        "throughput_ratio_cpu": c_in / c_cl,
        "tasks": tasks,
        "points_per_task": ppt,
        "mean_task_s": float(work.mean()),
        "overhead_per_task_s": float(overhead),
        "overhead_fraction": float(overhead / work.mean()),
        "idle_fraction_all_causes": float(idle),
        "bitwise_identical": same,
    }
    print(f"throughput cluster / in-process: {figures['throughput_ratio_wall']:.3f} (wall), "
          f"{figures['throughput_ratio_cpu']:.3f} (CPU time)  [target >= 0.90]")
    print(f"overhead per task: {overhead * 1e3:.1f} ms = {100 * figures['overhead_fraction']:.2f}% "
          f"of the mean task  [target < 5%]; workers idle {100 * idle:.1f}% of the run in all "
          f"(start, tail, overhead); bitwise identical: {same}")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(figures, f, indent=2)


def _overhead(spans) -> float:
    """The mean gap between one task's end and the next's start on a worker."""
    by_pid: dict = {}
    for pid, s0, s1 in spans:
        by_pid.setdefault(pid, []).append((s0, s1))
    gaps = [b[0] - a_[1] for sp in by_pid.values() for a_, b in zip(sorted(sp), sorted(sp)[1:])]
    return float(np.mean(gaps)) if gaps else 0.0


def _design(a) -> None:
    """The design map (capsize.design_map's defaults, a.design_grid per axis)
    in-process against the cluster."""
    from dask.distributed import Client, LocalCluster

    import capsize
    import capsize.distributed as cd

    opts = dict(grid=a.design_grid)
    print(f"design map {a.design_grid} x {a.design_grid} (defaults: 21 Omega points, hb-7 and hb); "
          f"{os.cpu_count()} cores; load {_load()}")
    t0, c0 = time.perf_counter(), _cpu_self()
    inproc = capsize.design_map(**opts)
    t_in, c_in = time.perf_counter() - t0, _cpu_self() - c0
    scored = int(inproc["scored"].sum())
    print(f"in-process (rayon): {t_in:.1f} s wall, {c_in:.1f} s CPU ({scored} designs scored); load {_load()}")
    with LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        client.wait_for_workers(a.workers)
        cpu0 = client.run(_cpu_self)
        st: dict = {}
        t0 = time.perf_counter()
        dist = cd.design_map(client, rows_per_task=a.rows_per_task, stats=st, **opts)
        t_cl = time.perf_counter() - t0
        cpu1 = client.run(_cpu_self)
        c_cl = sum(cpu1[w] - cpu0[w] for w in cpu1 if w in cpu0)
    keys = [k for k in inproc if isinstance(inproc[k], np.ndarray)]
    same = all(inproc[k].tobytes() == dist[k].tobytes() for k in keys)
    work = np.array(st["task_seconds"])
    overhead = _overhead(st["task_spans"])
    idle = 1.0 - work.sum() / (a.workers * t_cl)
    print(f"LocalCluster {a.workers} x 1 thread: {t_cl:.1f} s wall, {c_cl:.1f} s worker CPU; "
          f"{len(work)} tasks ({st['rows_per_task']} rows per task), mean task {work.mean():.2f} s "
          f"(max {work.max():.2f}); load {_load()}")
    figures = {
        "workload": "design",
        "grid": a.design_grid,
        "designs_scored": scored,
        "inprocess_wall_s": t_in,
        "inprocess_cpu_s": c_in,
        "cluster_wall_s": t_cl,
        "cluster_worker_cpu_s": c_cl,
        "throughput_ratio_wall": t_in / t_cl,
        "throughput_ratio_cpu": c_in / c_cl,
        "tasks": len(work),
        "rows_per_task": st["rows_per_task"],
        "mean_task_s": float(work.mean()),
        "overhead_per_task_s": overhead,
        "overhead_fraction": overhead / float(work.mean()),
        "idle_fraction_all_causes": float(idle),
        "bitwise_identical": same,
    }
    print(f"throughput cluster / in-process: {figures['throughput_ratio_wall']:.3f} (wall), "
          f"{figures['throughput_ratio_cpu']:.3f} (CPU time); overhead per task {overhead * 1e3:.1f} ms = "
          f"{100 * figures['overhead_fraction']:.2f}% of the mean task; workers idle {100 * idle:.1f}% "
          f"in all; bitwise identical: {same}")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(figures, f, indent=2)


if __name__ == "__main__":
    main()
