# The compiled module. Its public names are typed by capsize/__init__.pyi (and
# its submodule `roll` by capsize/roll.pyi) and re-exported from there; the
# private helpers that the Python layer calls are typed here.
import os
from typing import Any, Optional, Sequence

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
]

def _spec_defaults() -> dict[str, Any]:
    """The library's request defaults (capsize::spec), for the test of the bindings' keyword defaults."""

def _booklet(path: str | os.PathLike[str]) -> dict[str, Any]:
    """The stability booklet of a ship file as nested dicts and lists (capsize.booklet makes numpy arrays)."""

def _design_unit(spec: str, rows: Sequence[int], threads: Optional[int] = None) -> list[str]:
    """The store lines of rows `rows` of the design map `spec` (a DesignStore.spec), on `threads` threads."""
