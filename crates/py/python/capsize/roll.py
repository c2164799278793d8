"""Nonlinear roll dynamics in beam seas: models, simulation, Poincare maps,
sweeps, safe basins, Melnikov thresholds and capsize loci.

The scaled roll equation is  x'' + D(x') + R(x) = B + F cos(Omega*tau + psi0).
"""

from ._capsize import roll as _roll

globals().update({k: getattr(_roll, k) for k in dir(_roll) if not k.startswith("__")})
