"""Integrity maps and curves, design maps, GZ sweeps and roll sweeps on a Dask cluster."""

import os
from dataclasses import dataclass, field
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np
import numpy.typing as npt

from .. import Hull, Ship
from ..roll import Model

__all__ = [
    "sgisc",
    "VersionMismatchError",
    "Unit",
    "connect",
    "check_versions",
    "default_points_per_task",
    "integrity_map",
    "integrity_curve",
    "design_map",
    "default_rows_per_task",
    "seas",
    "default_realisations_per_task",
    "gz_sweep",
    "roll_sweeps",
    "parametric_roll_map",
    "run_units",
]

TARGET_CELL_STEPS: float

class VersionMismatchError(RuntimeError):
    """A worker runs another capsize version than this client."""

@dataclass
class Unit:
    """One task: func(*args, *results of deps) -> (payload, (pid, start, end)); keys it fills."""
    func: Callable[..., Tuple[Any, Tuple[int, float, float]]]
    args: Tuple[Any, ...]
    deps: Tuple[int, ...] = ()
    keys: List[Any] = field(default_factory=list)

def connect(scheduler: Optional[str] = None, *, workers: Optional[int] = None,
            threads_per_worker: int = 1, timeout: float = 10.0) -> Any:
    """A dask Client of a scheduler address or of a new LocalCluster of `workers` processes.
    ConnectionError if unreachable within `timeout` s; VersionMismatchError if a worker differs."""

def check_versions(client: Any) -> Dict[str, str]:
    """{worker address: capsize version}; VersionMismatchError if any differs from this process."""

def default_points_per_task(nx: int, nv: int, cycles: int, steps_per_cycle: int) -> int:
    """Points per task for about 1.5 s of single-threaded work (TARGET_CELL_STEPS cell-steps)."""

def run_units(client: Any, units: Sequence[Unit],
              on_result: Callable[[int, Any], None]) -> List[Tuple[int, float, float]]:
    """Runs the units (client None: here, in order), on_result(index, payload) as each ends;
    the (pid, start, end) of each unit's work."""

def integrity_map(
    model: Model,
    omegas: Sequence[float],
    forcings: Sequence[float],
    *,
    client: Any = None,
    store: Optional[str] = None,
    points_per_task: Optional[int] = None,
    threads_per_task: int = 1,
    progress: Optional[Callable[[int, int], None]] = None,
    stats: Optional[Dict[str, Any]] = None,
    x_range: Tuple[float, float] = (-1.0, 1.2),
    v_range: Tuple[float, float] = (-1.0, 1.0),
    nx: int = 101,
    nv: int = 101,
    cycles: int = 16,
    steps_per_cycle: int = 64,
    psi0_deg: Optional[float] = None,
    rtol: Optional[float] = None,
    atol: float = 1e-10,
    x_cap: Optional[Tuple[float, float]] = None,
    attractor_cycles: int = 200,
) -> Dict[str, npt.NDArray[np.float64]]:
    """capsize.roll.integrity_map on `client`, streamed into the CLI's resumable JSONL `store`; bit for bit."""

def integrity_curve(
    model: Model,
    forcings: Sequence[float],
    *,
    client: Any = None,
    store: Optional[str] = None,
    points_per_task: Optional[int] = None,
    threads_per_task: int = 1,
    progress: Optional[Callable[[int, int], None]] = None,
    stats: Optional[Dict[str, Any]] = None,
    x_range: Tuple[float, float] = (-1.0, 1.2),
    v_range: Tuple[float, float] = (-1.0, 1.0),
    nx: int = 201,
    nv: int = 201,
    cycles: int = 16,
    steps_per_cycle: int = 64,
    psi0_deg: Optional[float] = None,
    rtol: Optional[float] = None,
    atol: float = 1e-10,
    x_cap: Optional[Tuple[float, float]] = None,
    attractor_cycles: int = 200,
) -> Dict[str, npt.NDArray[np.float64]]:
    """capsize.roll.integrity_curve on `client`, streamed into `store` (capsize integrity's file)."""

DESIGN_SECONDS_PER_OMEGA: float
TARGET_DESIGN_TASK_SECONDS: float

def default_rows_per_task(row_len: int, omega_points: int = 21, one_harmonic: bool = True) -> int:
    """Rows per design task for about TARGET_DESIGN_TASK_SECONDS of single-threaded work, at least 1."""

def design_map(
    client: Any = None,
    *,
    rows_per_task: Optional[int] = None,
    store: Optional[str] = None,
    threads_per_task: int = 1,
    progress: Optional[Callable[[int, int], None]] = None,
    stats: Optional[Dict[str, Any]] = None,
    zeta: float = 0.1,
    phi_v_deg: float = 50.0,
    omega_min: float = 0.5,
    omega_max: float = 1.3,
    omega_points: int = 21,
    method: str = "hb-7",
    one_harmonic: bool = True,
    f_max: float = 1.0,
    a1_range: Tuple[float, float] = (-2.0, 2.0),
    a2_range: Tuple[float, float] = (-2.0, 4.0),
    grid: int = 21,
    energy: Optional[float] = None,
) -> Dict[str, Any]:
    """capsize.design_map(**options) on `client` (None: here, on all cores), in tasks of
    `rows_per_task` rows of the map, streamed in row order into the resumable JSONL `store`
    (capsize.DesignStore; another configuration's is refused, OSError); bit for bit whatever
    the split. progress(rows done, rows); stats as integrity_map's (plus rows_per_task)."""

def gz_sweep(
    hulls: Sequence[Hull],
    loadings: Sequence[Dict[str, float]],
    heels: Sequence[float],
    *,
    axis: str = "fixed",
    client: Any = None,
    loadings_per_task: int = 8,
) -> List[List[Dict[str, Any]]]:
    """result[i_hull][i_loading] = {"curve": GzCurve | FreeTrimCurve, "criteria": list | None}."""

def roll_sweeps(models: Sequence[Model], values: Sequence[float], *, client: Any = None,
                **sweep_kwargs: Any) -> List[Dict[str, Any]]:
    """model.sweep(values, **sweep_kwargs) for each model, in order."""

TARGET_COMPONENT_STEPS: float

def default_realisations_per_task(spec: Dict[str, Any]) -> int:
    """Realisations per brute-force task for about TARGET_COMPONENT_STEPS component-steps, at least 1."""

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
    """Ship.seas(**request) (target a Ship) or roll.seas(target, **request) (a roll.Model) on
    `client` (None: here): each sea state's brute-force run in tasks of realisations_per_task
    realisations, the sea state summarised from their records; bit for bit the in-process
    answer whatever the split. `store`: the JSON-lines file of `capsize seas --store`, resumed
    (sea states in it skipped) and flushed in sea-state order, so the CLI and this finish each
    other's stores byte for byte; another request's store is refused (FileError).
    progress(sea states done, total). The wind keywords (wind, gusts, gust_kappa) as Ship.seas."""

def parametric_roll_map(ship: Ship, speeds: Sequence[float], heights: Sequence[float],
                        wavelengths: Sequence[float], *, client: Any = None,
                        heights_per_task: int = 1, **kwargs: Any) -> Dict[str, Any]:
    """The steady parametric roll over speeds (kn) x heights (m) x wavelengths
    (m), one task per wavelength and run of heights, each
    Ship.parametric_amplitude over every speed (kwargs are its keywords).
    numpy arrays [i_wavelength, i_height, i_speed]: amplitude_deg, capsized,
    upright_unstable, max_modulus; omega_e_rad_s [i_wavelength, i_speed]; the
    axes speed_kn, speed_ms, height_m, wavelength_m. Bit for bit the serial
    map whatever the client and tasks."""


def sgisc(path: str | os.PathLike[str], condition: Optional[str] = None, client: Any = None, *,
          stats: Optional[Dict[str, Any]] = None) -> Dict[str, Any]:
    """The second-generation assessment of the ship file at path (as
    capsize.sgisc) spread over Dask in two rounds: one task per loading
    condition (the five modes at both levels, the Level 2 sea-state sums,
    parametric roll's direct assessment and the plan of dead ship's) and,
    without condition, one for the limiting KG curves; then one task per
    simulated sea state of dead ship's direct assessment, combined in the
    library. client None runs the tasks here. The workers read path
    themselves. stats, when a dict, receives tasks and spans per round. The
    same result as capsize.sgisc(path, condition), to the bit."""
