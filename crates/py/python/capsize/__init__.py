"""capsize: hydrostatics of freely floating hulls and nonlinear capsize in beam seas.

Units are SI (m, m^3, t, s); angles are in degrees at every interface.
Ship axes: x forward, y to port, z up; heel to port is positive.
"""

from . import _capsize
from ._capsize import *  # noqa: F401,F403
from . import roll

__version__ = _capsize.__version__
