
# ---- safe basins and integrity (helper C) ----
import numpy as _np
from numpy.typing import NDArray as _NDArray
from typing import Optional as _Optional, Tuple as _Tuple, Dict as _Dict, Sequence as _Sequence

class Basin:
    """A safe basin on an nx x nv grid of initial conditions (cell centres)."""
    @property
    def classes(self) -> _NDArray[_np.uint8]:
        """(nv, nx): 0 safe, 1 capsized to x > 0, 2 capsized to x < 0; row 0 at the lowest xdot."""
    @property
    def capsize_cycle(self) -> _NDArray[_np.uint32]:
        """(nv, nx): forcing cycle (1-based) of capsize, 0 when safe."""
    @property
    def x(self) -> _NDArray[_np.float64]: ...
    @property
    def xdot(self) -> _NDArray[_np.float64]: ...
    @property
    def safe_fraction(self) -> float: ...
    @property
    def gim(self) -> _Optional[float]:
        """Safe area over the safe area of the same model with F = 0 (same grid, cycles, integrator)."""
    @property
    def lim(self) -> float:
        """Radius of the largest capsize-free disk about the main attractor's Poincare point."""
    @property
    def lim_normalized(self) -> _Optional[float]: ...
    @property
    def attractor(self) -> _Optional[_Tuple[float, float]]: ...
    @property
    def bounds(self) -> _Tuple[float, float]: ...
    @property
    def cycles(self) -> int: ...

def basin(
    model: Model,
    x_range: _Tuple[float, float] = (-1.0, 1.2),
    v_range: _Tuple[float, float] = (-1.0, 1.0),
    nx: int = 201,
    nv: int = 201,
    cycles: int = 16,
    steps_per_cycle: int = 64,
    psi0_deg: _Optional[float] = None,
    rtol: _Optional[float] = None,
    atol: float = 1e-10,
    x_cap: _Optional[_Tuple[float, float]] = None,
    attractor_cycles: int = 200,
    reference: bool = True,
) -> Basin: ...

def integrity_curve(
    model: Model,
    forcings: _Sequence[float],
    x_range: _Tuple[float, float] = (-1.0, 1.2),
    v_range: _Tuple[float, float] = (-1.0, 1.0),
    nx: int = 201,
    nv: int = 201,
    cycles: int = 16,
    steps_per_cycle: int = 64,
    psi0_deg: _Optional[float] = None,
    rtol: _Optional[float] = None,
    atol: float = 1e-10,
    x_cap: _Optional[_Tuple[float, float]] = None,
    attractor_cycles: int = 200,
) -> _Dict[str, _NDArray[_np.float64]]:
    """Keys f, gim, lim, lim_normalized, safe_fraction (one value per F), omega."""

def integrity_map(
    model: Model,
    omegas: _Sequence[float],
    forcings: _Sequence[float],
    x_range: _Tuple[float, float] = (-1.0, 1.2),
    v_range: _Tuple[float, float] = (-1.0, 1.0),
    nx: int = 101,
    nv: int = 101,
    cycles: int = 16,
    steps_per_cycle: int = 64,
    psi0_deg: _Optional[float] = None,
    rtol: _Optional[float] = None,
    atol: float = 1e-10,
    x_cap: _Optional[_Tuple[float, float]] = None,
    attractor_cycles: int = 200,
) -> _Dict[str, _NDArray[_np.float64]]:
    """Keys omega, f and gim, lim, lim_normalized, safe_fraction of shape (len(f), len(omega))."""
# ---- end of safe basins and integrity ----
