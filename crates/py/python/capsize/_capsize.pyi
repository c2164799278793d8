# The compiled module. Its public names are typed by capsize/__init__.pyi (and
# its submodule `roll` by capsize/roll.pyi) and re-exported from there; the
# private helpers that the Python layer calls are typed here.
import os
from typing import Any, Optional, Sequence, final

from . import (
    ComputationError as ComputationError,
    DesignStore as DesignStore,
    FileError as FileError,
    FreeTrimCurve as FreeTrimCurve,
    GzCurve as GzCurve,
    Hull as Hull,
    InputError as InputError,
    RHO_SEA as RHO_SEA,
    Ship as Ship,
    __version__ as __version__,
    admissible as admissible,
    design as design,
    design_imo_criteria as design_imo_criteria,
    design_map as design_map,
    design_scores as design_scores,
    design_slices as design_slices,
    hull_family as hull_family,
    imo_criteria as imo_criteria,
    parse_range as parse_range,
)
from . import roll as roll

__all__ = [
    "__version__",
    "parse_range",
    "_spec_defaults",
    "InputError",
    "ComputationError",
    "FileError",
    "Hull",
    "FreeTrimCurve",
    "imo_criteria",
    "GzCurve",
    "RHO_SEA",
    "Ship",
    "_booklet",
    "_sgisc",
    "_sgisc_conditions",
    "_sgisc_condition",
    "_sgisc_limiting",
    "_sgisc_head",
    "_sgisc_condition_parts",
    "_sgisc_dead_ship_cell",
    "_sgisc_condition_finish",
    "DesignStore",
    "admissible",
    "design_scores",
    "design_map",
    "design",
    "_design_unit",
    "design_imo_criteria",
    "design_slices",
    "hull_family",
    "roll",
    "_seas_request",
    "_seas_records_unit",
    "_seas_cell_unit",
    "_seas_answer",
    "_SeasStore",
]

def _spec_defaults() -> dict[str, Any]:
    """The library's request defaults (capsize::spec), for the test of the bindings' keyword defaults."""

def _booklet(path: str | os.PathLike[str]) -> dict[str, Any]:
    """The stability booklet of a ship file as nested dicts and lists (capsize.booklet makes numpy arrays)."""

def _sgisc(path: str | os.PathLike[str], condition: Optional[str] = None) -> dict[str, Any]:
    """The second-generation assessment of a ship file as nested dicts and lists (capsize.sgisc makes numpy arrays)."""

def _sgisc_conditions(path: str | os.PathLike[str], condition: Optional[str] = None) -> list[Optional[str]]:
    """The conditions _sgisc assesses, in order (None: the file's [loading]); a bad file or condition raises."""

def _sgisc_condition(path: str | os.PathLike[str], name: Optional[str] = None) -> dict[str, Any]:
    """One entry of _sgisc's conditions: {name, page, error}."""

def _sgisc_limiting(path: str | os.PathLike[str]) -> Optional[dict[str, Any]]:
    """_sgisc's limiting KG curves as {limiting, limiting_note}; None when the file turns them off."""

def _sgisc_head(path: str | os.PathLike[str]) -> tuple[str, str]:
    """The ship file's name and hull source."""

def _sgisc_condition_parts(path: str | os.PathLike[str], name: Optional[str] = None) -> tuple[str, Optional[str], int]:
    """One entry of _sgisc's conditions with dead ship's direct assessment still to run: (the entry as JSON, the plan as JSON or None, its number of sea states)."""

def _sgisc_dead_ship_cell(plan: str, cell: int) -> str:
    """Sea state cell of a dead ship direct plan (JSON), simulated: its result as JSON."""

def _sgisc_condition_finish(condition: str, plan: Optional[str], cells: list[str]) -> dict[str, Any]:
    """The entry of _sgisc_condition_parts with the direct assessment of plan and its cells put in: _sgisc_condition's entry, to the bit."""

def _design_unit(spec: str, rows: Sequence[int], threads: Optional[int] = None) -> list[str]:
    """The store lines of rows `rows` of the design map `spec` (a DesignStore.spec), on `threads` threads."""

def _seas_request(target: Any, axis: Optional[str] = None, request: Optional[dict[str, Any]] = None) -> tuple[str, int, int, bool]:
    """The seas request resolved for a Ship or roll.Model: (SeasSpec JSON, sea states, realisations, brute force?)."""

def _seas_records_unit(target: Any, axis: Optional[str], spec_json: str, cell: int, first: int, count: int) -> bytes:
    """The brute-force records (JSON) of realisations first..first+count of sea state `cell`."""

def _seas_cell_unit(target: Any, axis: Optional[str], spec_json: str, cell: int, parts: Sequence[bytes]) -> str:
    """Sea state `cell` (CellAnswer JSON) from the records of its parts."""

@final
class _SeasStore:
    """The resumable store of a seas request (capsize seas --store's file), for capsize.distributed.seas."""
    def __new__(cls, path: str, target: Any, axis: Optional[str], spec_json: str) -> "_SeasStore": ...
    @property
    def done(self) -> list[str]:
        """The stored sea states (CellAnswer JSON), in order."""
    @property
    def total(self) -> int:
        """The sea states of the request."""
    def __len__(self) -> int: ...
    def append(self, cell: int, cell_json: str) -> None:
        """Appends sea state `cell` (it must be the next) and flushes it."""

def _seas_answer(target: Any, axis: Optional[str], spec_json: str, cells: Sequence[str]) -> dict[str, Any]:
    """The answer of the sea states (CellAnswer JSON, in order), as Ship.seas returns it."""
