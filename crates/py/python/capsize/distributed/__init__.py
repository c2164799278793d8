"""Integrity maps and curves, design maps, GZ sweeps and roll sweeps on a Dask cluster.

``pip install capsize[distributed]`` adds Dask. Every function takes a
``client``: a ``dask.distributed.Client`` (of a ``LocalCluster`` or of a
scheduler address, see :func:`connect`), or ``None`` to run in this process
on all cores. The results are bitwise identical either way, whatever the
number of workers and tasks.

Integrity sweeps are cut into units: per Omega, runs of at most
``points_per_task`` points; the first run also computes the unforced
reference (and the points at F = 0), the others use it. Results are gathered in order and streamed into the
resumable JSON-lines store of ``capsize integrity-map --out PREFIX``
(``PREFIX.jsonl``): a run started on a cluster is resumed locally, by the
CLI or by these functions, and the other way round. A worker that dies loses
nothing (Dask computes its units again); an interrupted client resumes from
the store.

Design maps (:func:`design_map`) are cut into runs of rows of the (a1, a2)
map, scored by the route of the in-process ``capsize.design_map`` and
streamed, in row order, into a resumable ``capsize.DesignStore``.

Capsize in irregular seas (:func:`seas`) is cut into parts of the
realisations of each sea state's brute-force run; a sea state is summarised
from the records of its parts (and runs split-time and the flux there), so
the answer is bitwise ``Ship.seas`` / ``roll.seas`` whatever the split. Its
sea states stream into the resumable store of ``capsize seas --store``.

Maps of the steady parametric roll amplitude over (speed, H, lambda)
(:func:`parametric_roll_map`) are cut into one unit per (lambda, H), each
``Ship.parametric_amplitude`` of one wave height over every speed.

Extension point: a new workload is a unit function in
``crates/py/src/sweep_units.rs`` (or its area's file) plus a store kind,
planned as a list of :class:`Unit` and run by :func:`run_units`.

The command line mirrors ``capsize integrity-map`` / ``capsize integrity``:
``python -m capsize.distributed integrity-map ... --scheduler tcp://HOST:8786``
or ``--workers N``.
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
import time
from dataclasses import dataclass, field
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np

from .. import _capsize
from .. import roll as _roll

# The keyword defaults of the basin sweeps and the design rows are the
# library's (capsize::spec's IntegrityMapSpec, IntegritySpec, DesignSpec).
_SPEC = _capsize._spec_defaults()
_MAP_GRID = _SPEC["integrity_map"]["grid"]
_CURVE_GRID = _SPEC["integrity"]["grid"]

__all__ = [
    "VersionMismatchError",
    "Unit",
    "connect",
    "check_versions",
    "default_points_per_task",
    "integrity_map",
    "integrity_curve",
    "design_map",
    "default_rows_per_task",
    "gz_sweep",
    "roll_sweeps",
    "parametric_roll_map",
    "sgisc",
    "run_units",
    "seas",
    "default_realisations_per_task",
]

#: Basin cell-steps (cells x cycles x RK4 steps) one single-threaded task
#: should hold: about 1.5 s of work on this project's machine (a 201 x 201
#: basin of 16 cycles x 64 steps takes 0.06 s of one core), short enough
#: that the last tasks leave little idle time, long enough that Dask's
#: per-task cost (milliseconds) is under 1%.
TARGET_CELL_STEPS = 1.0e9


class VersionMismatchError(RuntimeError):
    """A worker runs another capsize version than this client."""


def _version() -> str:
    return _capsize.__version__


def _require_version(expected: str) -> None:
    got = _version()
    if got != expected:
        raise VersionMismatchError(
            f"this worker runs capsize {got}, the client {expected}: "
            "install the same capsize on every worker"
        )


def check_versions(client: Any) -> Dict[str, str]:
    """The capsize version of every worker of ``client`` ({address: version});
    raises VersionMismatchError naming the workers that differ from this
    process's version."""
    versions = client.run(_version)
    mine = _version()
    bad = {w: v for w, v in versions.items() if v != mine}
    if bad:
        listed = ", ".join(f"{w} runs {v}" for w, v in sorted(bad.items()))
        raise VersionMismatchError(
            f"capsize {mine} here, but {listed}: install the same capsize on every worker"
        )
    return versions


def connect(
    scheduler: Optional[str] = None,
    *,
    workers: Optional[int] = None,
    threads_per_worker: int = 1,
    timeout: float = 10.0,
) -> Any:
    """A Dask client: of the scheduler at ``scheduler`` (e.g.
    ``"tcp://HOST:8786"``), or of a new LocalCluster of ``workers``
    processes with ``threads_per_worker`` threads each. Raises
    ConnectionError if the scheduler cannot be reached within ``timeout``
    seconds, VersionMismatchError if a worker runs another capsize."""
    try:
        from dask.distributed import Client, LocalCluster
    except ImportError as e:  # pragma: no cover - depends on the install
        raise ImportError(
            "capsize.distributed needs Dask: pip install 'capsize[distributed]'"
        ) from e
    if (scheduler is None) == (workers is None):
        raise ValueError("give exactly one of scheduler (an address) or workers (a count)")
    if workers is not None:
        if workers < 1 or threads_per_worker < 1:
            raise ValueError("workers and threads_per_worker must be >= 1")
        cluster = LocalCluster(
            n_workers=workers,
            threads_per_worker=threads_per_worker,
            processes=True,
            dashboard_address=None,
        )
        client = Client(cluster)
    else:
        if not (timeout > 0):
            raise ValueError(f"timeout must be > 0, got {timeout}")
        try:
            client = Client(scheduler, timeout=timeout)
        except (OSError, TimeoutError) as e:
            raise ConnectionError(
                f"cannot reach the Dask scheduler at {scheduler} within {timeout:g} s ({e})"
            ) from None
    try:
        check_versions(client)
    except BaseException:
        client.close()
        raise
    return client


def default_points_per_task(nx: int, nv: int, cycles: int, steps_per_cycle: int) -> int:
    """Points per task for about 1.5 s of single-threaded work each
    (:data:`TARGET_CELL_STEPS` cell-steps), at least 1."""
    work = max(1, nx * nv * cycles * steps_per_cycle)
    return max(1, int(TARGET_CELL_STEPS // work))


# ---- units and their scheduling -------------------------------------------


@dataclass
class Unit:
    """One task: ``func(*args, *[results of deps])`` returns (payload, span),
    span = (process id, start, end) in wall-clock seconds (see :func:`_timed`).

    ``keys`` are the store keys (or result slots) the unit fills; ``deps``
    index earlier units of the same plan whose results are appended to the
    arguments."""

    func: Callable[..., Tuple[Any, Tuple[int, float, float]]]
    args: Tuple[Any, ...]
    deps: Tuple[int, ...] = ()
    keys: List[Any] = field(default_factory=list)


Span = Tuple[int, float, float]


def _timed(f: Callable[[], Any]) -> Tuple[Any, Span]:
    """f() and its span (process id, start, end): the work of a unit."""
    t = time.time()
    out = f()
    return out, (os.getpid(), t, time.time())


def _reference_task(version, spec, i_omega, i_fs, threads):
    _require_version(version)
    return _timed(lambda: _roll._reference_unit(spec, i_omega, i_fs, threads))


def _points_task(version, spec, i_omega, i_fs, threads, reference):
    _require_version(version)
    ref_json = reference[0][0]
    return _timed(lambda: _roll._points_unit(spec, i_omega, i_fs, ref_json, threads))


def run_units(
    client: Any,
    units: Sequence[Unit],
    on_result: Callable[[int, Any], None],
) -> List[Span]:
    """Runs ``units`` on ``client`` (None: here, in order) and calls
    ``on_result(index, payload)`` as each finishes; returns the span of each
    unit's work. On any error (or an exception from ``on_result``) the units
    not yet finished are cancelled and the error raised."""
    spans: List[Span] = [(0, 0.0, 0.0)] * len(units)
    if client is None:
        results: List[Any] = []
        for k, u in enumerate(units):
            out = u.func(*u.args, *[results[d] for d in u.deps])
            results.append(out)
            spans[k] = out[1]
            on_result(k, out[0])
        return spans
    from dask.distributed import as_completed

    futures: List[Any] = []
    index: Dict[str, int] = {}
    # A result is let go once taken and no unit left needs it, so that a
    # worker dying later does not make Dask compute it again.
    waiting = [0] * len(units)
    for k, u in enumerate(units):
        f = client.submit(u.func, *u.args, *[futures[d] for d in u.deps], pure=False)
        futures.append(f)
        index[f.key] = k
        for d in u.deps:
            waiting[d] += 1
    taken = [False] * len(units)

    def let_go(k: int) -> None:
        if taken[k] and waiting[k] == 0 and futures[k] is not None:
            futures[k].release()
            futures[k] = None

    try:
        for f in as_completed(list(futures)):
            payload, span = f.result()
            k = index[f.key]
            del f
            spans[k] = span
            on_result(k, payload)
            taken[k] = True
            for d in units[k].deps:
                waiting[d] -= 1
                let_go(d)
            let_go(k)
    finally:
        client.cancel([f for f in futures if f is not None and not f.done()])
    return spans


def _plan_integrity(store: Any, omegas, forcings, points_per_task: int, threads) -> List[Unit]:
    done = {(int(a), int(b)) for a, b in store.done}
    spec, version = store.spec, _version()
    units: List[Unit] = []
    for io in range(len(omegas)):
        pending = [i for i in range(len(forcings)) if (io, i) not in done]
        if not pending:
            continue
        zeros = [i for i in pending if forcings[i] == 0.0]
        nonzero = [i for i in pending if forcings[i] != 0.0]
        # Runs of at most points_per_task points, as even as can be; the
        # first is computed with the reference (and the F = 0 points).
        n_runs = max(1, -(-len(nonzero) // points_per_task))
        runs = [nonzero[r * len(nonzero) // n_runs:(r + 1) * len(nonzero) // n_runs] for r in range(n_runs)]
        first = sorted(zeros + runs[0])
        ref = len(units)
        units.append(
            Unit(_reference_task, (version, spec, io, first, threads), keys=[(io, i) for i in first])
        )
        for run in runs[1:]:
            units.append(
                Unit(_points_task, (version, spec, io, run, threads), deps=(ref,),
                     keys=[(io, i) for i in run])
            )
    return units


def _run_integrity(store, client, points_per_task, threads, progress, stats):
    omegas = [float(w) for w in store.omegas]
    forcings = [float(f) for f in store.forcings]
    units = _plan_integrity(store, omegas, forcings, points_per_task, threads)
    # The store receives points in (i_omega, i_f) order, as the CLI writes
    # them; points finished out of order wait here.
    order = sorted(k for u in units for k in u.keys)
    ready: Dict[Tuple[int, int], str] = {}
    nxt = 0
    total, base = store.total, len(store)

    def on_result(k: int, payload: Any) -> None:
        nonlocal nxt
        lines = payload[1] if units[k].func is _reference_task else payload
        for key, line in zip(units[k].keys, lines):
            ready[key] = line
        batch = []
        while nxt < len(order) and order[nxt] in ready:
            batch.append(ready.pop(order[nxt]))
            nxt += 1
        if batch:
            store.append(batch)
            if progress is not None:
                progress(base + nxt, total)

    spans = run_units(client, units, on_result)
    if stats is not None:
        stats["task_seconds"] = [e - s for _, s, e in spans]
        stats["task_spans"] = spans
        stats["tasks"] = len(units)


def _integrity(model, omegas, forcings, map_, client, store, points_per_task,
               threads_per_task, progress, stats, grid) -> Dict[str, np.ndarray]:
    if points_per_task is None:
        points_per_task = default_points_per_task(
            grid["nx"], grid["nv"], grid["cycles"], grid["steps_per_cycle"])
    if int(points_per_task) < 1:
        raise ValueError(f"points_per_task must be >= 1, got {points_per_task}")
    threads = None if client is None else threads_per_task
    tmp = None
    path = store
    if path is None:
        tmp = tempfile.mkdtemp(prefix="capsize_sweep_")
        path = os.path.join(tmp, "sweep.jsonl")
    try:
        s = _roll.IntegrityStore(os.fspath(path), model, list(omegas), list(forcings), map=map_, **grid)
        if client is not None:
            check_versions(client)
        _run_integrity(s, client, int(points_per_task), threads, progress, stats)
        return s.result()
    finally:
        if tmp is not None:
            shutil.rmtree(tmp, ignore_errors=True)


def _grid(x_range, v_range, nx, nv, cycles, steps_per_cycle, psi0_deg, rtol, atol, x_cap,
          attractor_cycles) -> Dict[str, Any]:
    return dict(x_range=tuple(x_range), v_range=tuple(v_range), nx=nx, nv=nv, cycles=cycles,
                steps_per_cycle=steps_per_cycle, psi0_deg=psi0_deg, rtol=rtol, atol=atol,
                x_cap=None if x_cap is None else tuple(x_cap), attractor_cycles=attractor_cycles)


def integrity_map(
    model: Any,
    omegas: Sequence[float],
    forcings: Sequence[float],
    *,
    client: Any = None,
    store: Optional[str] = None,
    points_per_task: Optional[int] = None,
    threads_per_task: int = 1,
    progress: Optional[Callable[[int, int], None]] = None,
    stats: Optional[Dict[str, Any]] = None,
    x_range: Tuple[float, float] = tuple(_MAP_GRID["x_range"]),
    v_range: Tuple[float, float] = tuple(_MAP_GRID["v_range"]),
    nx: int = _MAP_GRID["nx"],
    nv: int = _MAP_GRID["nv"],
    cycles: int = _MAP_GRID["cycles"],
    steps_per_cycle: int = _MAP_GRID["steps_per_cycle"],
    psi0_deg: Optional[float] = None,
    rtol: Optional[float] = None,
    atol: float = _MAP_GRID["atol"],
    x_cap: Optional[Tuple[float, float]] = None,
    attractor_cycles: int = _MAP_GRID["attractor_cycles"],
) -> Dict[str, np.ndarray]:
    """``capsize.roll.integrity_map`` on ``client``, streamed into ``store``.

    Returns the same dict of numpy arrays (``omega``, ``f``; ``gim``,
    ``lim``, ``lim_normalized``, ``safe_fraction`` of shape (len(f),
    len(omega))), bit for bit. ``store`` is a JSON-lines path (the CLI's
    PREFIX.jsonl): points already in it are skipped, each new one is flushed
    as it arrives; a store of another configuration is refused (OSError).
    Without ``store`` a temporary file is used. ``points_per_task`` defaults
    to :func:`default_points_per_task`; each task runs on
    ``threads_per_task`` threads (``client=None``: all cores).
    ``progress(done, total)`` is called after every flush; ``stats``, if a
    dict, receives ``tasks``, ``task_seconds`` (the work of each) and
    ``task_spans`` ((process id, start, end) of each, wall clock)."""
    grid = _grid(x_range, v_range, nx, nv, cycles, steps_per_cycle, psi0_deg, rtol, atol, x_cap,
                 attractor_cycles)
    return _integrity(model, omegas, forcings, True, client, store, points_per_task,
                      threads_per_task, progress, stats, grid)


def integrity_curve(
    model: Any,
    forcings: Sequence[float],
    *,
    client: Any = None,
    store: Optional[str] = None,
    points_per_task: Optional[int] = None,
    threads_per_task: int = 1,
    progress: Optional[Callable[[int, int], None]] = None,
    stats: Optional[Dict[str, Any]] = None,
    x_range: Tuple[float, float] = tuple(_CURVE_GRID["x_range"]),
    v_range: Tuple[float, float] = tuple(_CURVE_GRID["v_range"]),
    nx: int = _CURVE_GRID["nx"],
    nv: int = _CURVE_GRID["nv"],
    cycles: int = _CURVE_GRID["cycles"],
    steps_per_cycle: int = _CURVE_GRID["steps_per_cycle"],
    psi0_deg: Optional[float] = None,
    rtol: Optional[float] = None,
    atol: float = _CURVE_GRID["atol"],
    x_cap: Optional[Tuple[float, float]] = None,
    attractor_cycles: int = _CURVE_GRID["attractor_cycles"],
) -> Dict[str, np.ndarray]:
    """``capsize.roll.integrity_curve`` (GIM, LIM against F at the model's
    Omega) on ``client``, streamed into ``store`` (the CLI's
    ``capsize integrity --out PREFIX`` file); arguments as
    :func:`integrity_map`. Returns arrays of one value per F, bit for bit."""
    grid = _grid(x_range, v_range, nx, nv, cycles, steps_per_cycle, psi0_deg, rtol, atol, x_cap,
                 attractor_cycles)
    return _integrity(model, [model.omega], forcings, False, client, store, points_per_task,
                      threads_per_task, progress, stats, grid)


# ---- design maps -----------------------------------------------------------

#: Single-threaded CPU seconds one admissible design costs per Omega point
#: and per wedge method (HB-7, and the one-harmonic balance if asked): 3.1 ms
#: measured on this project's machine (rows of the 21 x 21 map of the
#: defaults); inadmissible designs cost nothing, so a row's estimate is an
#: upper bound.
DESIGN_SECONDS_PER_OMEGA = 3.0e-3

#: Seconds of single-threaded work one design task should hold.
TARGET_DESIGN_TASK_SECONDS = 2.0


def default_rows_per_task(row_len: int, omega_points: int = _SPEC["design"]["omega_points"],
                          one_harmonic: bool = True) -> int:
    """Rows per design task for about :data:`TARGET_DESIGN_TASK_SECONDS` of
    single-threaded work each (rows of ``row_len`` designs, each of
    ``omega_points`` Omega points), at least 1."""
    per_row = max(1, row_len) * max(1, omega_points) * (2 if one_harmonic else 1) * DESIGN_SECONDS_PER_OMEGA
    return max(1, int(round(TARGET_DESIGN_TASK_SECONDS / per_row)))


def _design_task(version, spec, rows, threads):
    _require_version(version)
    return _timed(lambda: _capsize._design_unit(spec, rows, threads))


def design_map(
    client: Any = None,
    *,
    rows_per_task: Optional[int] = None,
    store: Optional[str] = None,
    threads_per_task: int = 1,
    progress: Optional[Callable[[int, int], None]] = None,
    stats: Optional[Dict[str, Any]] = None,
    **options: Any,
) -> Dict[str, Any]:
    """``capsize.design_map(**options)`` on ``client``, streamed into ``store``.

    Returns the same dict (``a1``, ``a2``, ``constraint``, ``options``,
    ``admissible``, ``scored`` and one array per criterion), bit for bit,
    whatever the number of workers and ``rows_per_task``. The map is cut
    into rows (under the free constraint one a2 with all its a1; under a
    fixed ``energy`` one design each), ``rows_per_task`` rows per task
    (default :func:`default_rows_per_task`), each task on
    ``threads_per_task`` threads (``client=None``: in this process on all
    cores). ``store`` is a JSON-lines path (``capsize.DesignStore``): rows
    already in it are skipped, each new one is flushed in row order; a store
    of another configuration is refused (OSError). Without ``store`` a
    temporary file is used. ``progress(rows done, rows)`` is called after
    every flush; ``stats``, if a dict, receives ``tasks``, ``rows_per_task``,
    ``task_seconds`` and ``task_spans`` as for :func:`integrity_map`. Bad
    options raise ValueError, before any task is sent."""
    if threads_per_task < 1:
        raise ValueError(f"threads_per_task must be >= 1, got {threads_per_task}")
    tmp = None
    path = store
    if path is None:
        tmp = tempfile.mkdtemp(prefix="capsize_design_")
        path = os.path.join(tmp, "design.jsonl")
    try:
        s = _capsize.DesignStore(os.fspath(path), **options)
        if rows_per_task is None:
            o = json.loads(s.spec)["options"]
            rows_per_task = default_rows_per_task(s.row_len, o["omega_points"], o["one_harmonic"])
        if int(rows_per_task) < 1:
            raise ValueError(f"rows_per_task must be >= 1, got {rows_per_task}")
        rows_per_task = int(rows_per_task)
        if client is not None:
            check_versions(client)
        threads = None if client is None else threads_per_task
        done = set(s.done)
        pending = [r for r in range(s.rows) if r not in done]
        version, spec = _version(), s.spec
        units = [
            Unit(_design_task, (version, spec, pending[k:k + rows_per_task], threads),
                 keys=pending[k:k + rows_per_task])
            for k in range(0, len(pending), rows_per_task)
        ]
        # Rows reach the store in order, so its bytes do not depend on the
        # split; rows finished early wait here.
        ready: Dict[int, str] = {}
        nxt = 0

        def on_result(k: int, lines: Any) -> None:
            nonlocal nxt
            for row, line in zip(units[k].keys, lines):
                ready[row] = line
            batch = []
            while nxt < len(pending) and pending[nxt] in ready:
                batch.append(ready.pop(pending[nxt]))
                nxt += 1
            if batch:
                s.append(batch)
                if progress is not None:
                    progress(len(s), s.rows)

        spans = run_units(client, units, on_result)
        if stats is not None:
            stats["tasks"] = len(units)
            stats["rows_per_task"] = rows_per_task
            stats["task_seconds"] = [e - b for _, b, e in spans]
            stats["task_spans"] = spans
        return s.result()
    finally:
        if tmp is not None:
            shutil.rmtree(tmp, ignore_errors=True)


# ---- sweeps over hulls and loadings, and roll sweeps ----------------------


def _gz_task(version, hull, loadings, heels, axis):
    _require_version(version)

    def work():
        out = []
        for load in loadings:
            if axis == "fixed":
                curve = hull.gz_curve(heels, **load)
            else:
                curve = hull.gz_free_trim(heels, axis=axis, **load)
            gm0 = curve.summary.get("gm0_m")
            crit = None
            if gm0 is not None and heels[0] == 0.0 and axis == "fixed":
                crit = _capsize.imo_criteria(list(curve.heel_deg), list(curve.gz_m), gm0)
            out.append({"curve": curve, "criteria": crit})
        return out

    return _timed(work)


def gz_sweep(
    hulls: Sequence[Any],
    loadings: Sequence[Dict[str, float]],
    heels: Sequence[float],
    *,
    axis: str = "fixed",
    client: Any = None,
    loadings_per_task: int = 8,
) -> List[List[Dict[str, Any]]]:
    """GZ curves (and, for a fixed-trim curve from 0 deg, the IMO 2008
    general criteria) of every hull at every loading.

    ``loadings`` are keyword dicts of ``Hull.gz_curve`` (``kg`` and
    ``volume`` or ``displacement``, optional ``lcg``, ``tcg``, ``rho``).
    ``axis="fixed"`` holds the trim; ``"x"``, ``"y"``, ``"z"`` balance it
    (``Hull.gz_free_trim``). Returns ``result[i_hull][i_loading]`` =
    ``{"curve": GzCurve | FreeTrimCurve, "criteria": list | None}``, the
    same objects as in-process."""
    if loadings_per_task < 1:
        raise ValueError(f"loadings_per_task must be >= 1, got {loadings_per_task}")
    heels = [float(h) for h in heels]
    version = _version()
    units, slots = [], []
    for ih, hull in enumerate(hulls):
        for k in range(0, len(loadings), loadings_per_task):
            units.append(Unit(_gz_task, (version, hull, [dict(l) for l in loadings[k:k + loadings_per_task]],
                                         heels, axis)))
            slots.append((ih, k))
    out: List[List[Any]] = [[None] * len(loadings) for _ in hulls]

    def on_result(k: int, payload: Any) -> None:
        ih, start = slots[k]
        out[ih][start:start + len(payload)] = payload

    if client is not None:
        check_versions(client)
    run_units(client, units, on_result)
    return out


def _roll_task(version, model, values, kwargs):
    _require_version(version)
    return _timed(lambda: model.sweep(values, **kwargs))


def roll_sweeps(
    models: Sequence[Any],
    values: Sequence[float],
    *,
    client: Any = None,
    **sweep_kwargs: Any,
) -> List[Dict[str, Any]]:
    """``model.sweep(values, **sweep_kwargs)`` for every model (one task
    each: a sweep continues from one value to the next), in order: a list of
    the dicts ``capsize.roll.Model.sweep`` returns, bit for bit."""
    version = _version()
    values = [float(v) for v in values]
    units = [Unit(_roll_task, (version, m, values, dict(sweep_kwargs))) for m in models]
    out: List[Any] = [None] * len(units)

    def on_result(k: int, payload: Any) -> None:
        out[k] = payload

    if client is not None:
        check_versions(client)
    run_units(client, units, on_result)
    return out


# ---- capsize in irregular seas ---------------------------------------------

#: Component-steps (components x RK4 steps, transient and record) one
#: brute-force task should hold: a few seconds of one core here at the
#: bench's ~1e8 component-steps per second of one lane of the SIMD kernel,
#: well above Dask's per-task cost.
TARGET_COMPONENT_STEPS = 4.0e8


def default_realisations_per_task(spec: Dict[str, Any]) -> int:
    """Realisations per brute-force task for about
    :data:`TARGET_COMPONENT_STEPS` component-steps each, from a resolved
    request (the ``spec`` of an answer, ``SeasSpec``'s fields), at least 1."""
    periods = float(spec["transient_periods"]) + float(spec["record_periods"])
    work = max(1.0, periods * int(spec["steps_per_period"]) * int(spec["components"]))
    return max(1, int(TARGET_COMPONENT_STEPS // work))


def _seas_records_task(version, target, axis, spec_json, cell, first, count):
    _require_version(version)
    return _timed(lambda: _capsize._seas_records_unit(target, axis, spec_json, cell, first, count))


def _seas_cell_task(version, target, axis, spec_json, cell, *parts):
    _require_version(version)
    payloads = [p[0] for p in parts]
    return _timed(lambda: _capsize._seas_cell_unit(target, axis, spec_json, cell, payloads))


def seas(
    target: Any,
    client: Any = None,
    *,
    realisations_per_task: Optional[int] = None,
    axis: Optional[str] = None,
    store: Optional[str] = None,
    progress: Optional[Callable[[int, int], None]] = None,
    stats: Optional[Dict[str, Any]] = None,
    **request: Any,
) -> Dict[str, Any]:
    """``Ship.seas`` (``target`` a :class:`capsize.Ship`, with ``axis``) or
    ``roll.seas`` (``target`` a :class:`capsize.roll.Model`) on ``client``:
    the keywords of ``request`` are the same (``SeasSpec``'s fields, the
    wind's ``wind``, ``gusts`` and ``gust_kappa`` among them). Each
    sea state's brute-force run is cut into parts of at most
    ``realisations_per_task`` realisations (default
    :func:`default_realisations_per_task`), each a task; the sea state is
    then summarised from its parts' records in a task of its own, with
    split-time and the flux. Realisations are independent and drawn from
    their own counter-based streams, so the answer is bitwise the in-process
    one whatever the split and the workers.

    ``store`` is a JSON-lines path, the file of ``capsize seas --store``:
    the sea states already in it are skipped, each new one is flushed in
    sea-state order (those finished early wait), so a store begun by the
    CLI is finished here and the other way round, byte for byte; a store of
    another request or target is refused (capsize.FileError, an OSError).
    An interrupted run (an exception, Ctrl-C) keeps the sea states flushed.
    ``progress(done, total)`` is called as sea states are flushed (or
    finish, without a store); ``stats``, when a dict, receives ``tasks``
    and ``spans`` (process id, start, end of each task)."""
    spec_json, n_cells, n_real, brute = _capsize._seas_request(target, axis, request)
    if realisations_per_task is None:
        realisations_per_task = default_realisations_per_task(json.loads(spec_json))
    if int(realisations_per_task) < 1:
        raise ValueError(f"realisations_per_task must be >= 1, got {realisations_per_task}")
    per = int(realisations_per_task)
    st = None if store is None else _capsize._SeasStore(os.fspath(store), target, axis, spec_json)
    cells: List[Optional[str]] = [None] * n_cells
    if st is not None:
        for k, c in enumerate(st.done):
            cells[k] = c
    pending = [c for c in range(n_cells) if cells[c] is None]
    if client is not None and pending:
        check_versions(client)
    version = _version()
    units: List[Unit] = []
    for cell in pending:
        deps: List[int] = []
        if brute:
            for first in range(0, n_real, per):
                deps.append(len(units))
                units.append(Unit(_seas_records_task,
                                  (version, target, axis, spec_json, cell, first, min(per, n_real - first))))
        units.append(Unit(_seas_cell_task, (version, target, axis, spec_json, cell),
                          deps=tuple(deps), keys=[cell]))
    finished = n_cells - len(pending)
    nxt = 0

    def on_result(k: int, payload: Any) -> None:
        nonlocal finished, nxt
        if units[k].func is not _seas_cell_task:
            return
        cells[units[k].keys[0]] = payload
        if st is None:
            finished += 1
            if progress is not None:
                progress(finished, n_cells)
            return
        # Sea states reach the store in order, as the CLI writes them.
        flushed = False
        while nxt < len(pending) and cells[pending[nxt]] is not None:
            st.append(pending[nxt], cells[pending[nxt]])
            nxt += 1
            flushed = True
        if flushed and progress is not None:
            progress(len(st), n_cells)

    spans = run_units(client, units, on_result)
    if stats is not None:
        stats["tasks"] = len(units)
        stats["spans"] = spans
    return _capsize._seas_answer(target, axis, spec_json, cells)


# ---- parametric roll maps --------------------------------------------------


def _parametric_task(version, ship, wavelength, heights, speeds, kwargs):
    _require_version(version)
    return _timed(lambda: ship.parametric_amplitude(wavelength, heights, speeds=speeds, **kwargs))


_PARAMETRIC_KEYS = ("amplitude_deg", "capsized", "upright_unstable", "max_modulus")


def parametric_roll_map(
    ship: Any,
    speeds: Sequence[float],
    heights: Sequence[float],
    wavelengths: Sequence[float],
    *,
    client: Any = None,
    heights_per_task: int = 1,
    **kwargs: Any,
) -> Dict[str, Any]:
    """The steady parametric roll of ``ship`` (a ``capsize.Ship`` with roll
    particulars, picklable: no liquids) over ``speeds`` (knots) x
    ``heights`` (m) x ``wavelengths`` (m), one unit per wavelength and run of
    ``heights_per_task`` heights, each ``Ship.parametric_amplitude`` over
    every speed; ``kwargs`` are its keywords (``heading``, ``crests``,
    ``heel_step``, ``transient_periods``, ``smith``, ...).

    Returns numpy arrays indexed ``[i_wavelength, i_height, i_speed]``:
    ``amplitude_deg``, ``capsized``, ``upright_unstable``, ``max_modulus``
    (NaN and False where the crest stands still), ``omega_e_rad_s``
    ``[i_wavelength, i_speed]``, and the axes ``speed_kn``, ``speed_ms``,
    ``height_m``, ``wavelength_m``. Bit for bit the serial map, one
    ``Ship.parametric_amplitude`` per wavelength over all the heights,
    whatever the client, workers and tasks."""
    if heights_per_task < 1:
        raise ValueError(f"heights_per_task must be >= 1, got {heights_per_task}")
    speeds = [float(v) for v in speeds]
    heights = [float(h) for h in heights]
    wavelengths = [float(w) for w in wavelengths]
    if not speeds or not heights or not wavelengths:
        raise ValueError("parametric_roll_map needs at least one speed, height and wavelength")
    version = _version()
    units, slots = [], []
    for il, lam in enumerate(wavelengths):
        for k in range(0, len(heights), heights_per_task):
            units.append(Unit(_parametric_task,
                              (version, ship, lam, heights[k:k + heights_per_task], speeds, dict(kwargs))))
            slots.append((il, k))
    nl, nh, nu = len(wavelengths), len(heights), len(speeds)
    out: Dict[str, Any] = {
        "amplitude_deg": np.full((nl, nh, nu), np.nan),
        "max_modulus": np.full((nl, nh, nu), np.nan),
        "capsized": np.zeros((nl, nh, nu), dtype=bool),
        "upright_unstable": np.zeros((nl, nh, nu), dtype=bool),
        "omega_e_rad_s": np.full((nl, nu), np.nan),
        "speed_kn": np.array(speeds),
        "speed_ms": None,
        "height_m": np.array(heights),
        "wavelength_m": np.array(wavelengths),
    }

    def on_result(k: int, payload: Any) -> None:
        il, start = slots[k]
        n = len(payload["height_m"])
        for key in _PARAMETRIC_KEYS:
            out[key][il, start:start + n, :] = payload[key]
        out["omega_e_rad_s"][il, :] = payload["omega_e_rad_s"]
        out["speed_ms"] = payload["speed_ms"]

    if client is not None:
        check_versions(client)
    run_units(client, units, on_result)
    return out


# ---- second-generation criteria -------------------------------------------


def _sgisc_parts_task(version, path, name):
    _require_version(version)
    return _timed(lambda: _capsize._sgisc_condition_parts(path, name))


def _sgisc_dead_ship_cell_task(version, plan, cell):
    _require_version(version)
    return _timed(lambda: _capsize._sgisc_dead_ship_cell(plan, cell))


def _sgisc_limiting_task(version, path):
    _require_version(version)
    return _timed(lambda: _capsize._sgisc_limiting(path))


def sgisc(
    path: Any,
    condition: Optional[str] = None,
    client: Any = None,
    *,
    stats: Optional[Dict[str, Any]] = None,
) -> Dict[str, Any]:
    """The second-generation assessment of the ship file at ``path`` (as
    ``capsize.sgisc``), spread over Dask in two rounds: first one task per
    loading condition (all five modes at both levels, the Level 2 sea-state
    sums, parametric roll's direct assessment, and the plan of dead ship's
    direct assessment) and, without ``condition``, one for the limiting KG
    curves; then one task per sea state of each condition's dead ship direct
    assessment (Monte Carlo and split-time), combined in the library as the
    serial path combines them. ``client`` None runs the tasks here, in
    order. The workers read ``path`` (and the files it names) themselves:
    give a path they can all see. ``stats``, when a dict, receives
    ``tasks`` (per round) and ``spans`` (process id, start, end of each
    task, per round).

    Returns exactly what ``capsize.sgisc(path, condition)`` returns (the
    same nested results, ``unverified`` the conditions' lines each once in
    their order, and the numpy arrays over (condition, mode, level)),
    whatever the client and workers."""
    from .. import _sgisc_arrays

    path = os.fspath(path)
    version = _version()
    # Refuses a bad file or condition here, before any task.
    names = _capsize._sgisc_conditions(path, condition)
    if client is not None:
        check_versions(client)
    units = [Unit(_sgisc_parts_task, (version, path, n)) for n in names]
    if condition is None:
        units.append(Unit(_sgisc_limiting_task, (version, path)))
    parts: List[Any] = [None] * len(units)

    def on_result(k: int, payload: Any) -> None:
        parts[k] = payload

    spans1 = run_units(client, units, on_result)
    limiting = parts[len(names)] if condition is None else None
    heads = parts[: len(names)]
    cell_units: List[Unit] = []
    for i, (_, plan, n_cells) in enumerate(heads):
        for k in range(n_cells):
            cell_units.append(Unit(_sgisc_dead_ship_cell_task, (version, plan, k), keys=[(i, k)]))
    cells: List[List[Any]] = [[None] * h[2] for h in heads]

    def on_cell(k: int, payload: Any) -> None:
        i, j = cell_units[k].keys[0]
        cells[i][j] = payload

    spans2 = run_units(client, cell_units, on_cell)
    if stats is not None:
        stats["tasks"] = [len(units), len(cell_units)]
        stats["spans"] = [spans1, spans2]
    conditions = [
        _capsize._sgisc_condition_finish(c, plan, cells[i]) for i, (c, plan, _) in enumerate(heads)
    ]
    unverified: List[str] = []
    for c in conditions:
        page = c.get("page")
        if page is None:
            continue
        for m in page["modes"]:
            for key in ("level1", "level2"):
                for u in m[key]["unverified"]:
                    if u not in unverified:
                        unverified.append(u)
    name, hull_source = _capsize._sgisc_head(path)
    r = {
        "name": name,
        "hull_source": hull_source,
        "conditions": conditions,
        "limiting": None if limiting is None else limiting["limiting"],
        "limiting_note": None if limiting is None else limiting["limiting_note"],
        "unverified": unverified,
    }
    # The key order of the serial result (serde's, sorted).
    return _sgisc_arrays(dict(sorted(r.items())))
