
# ---- safe basins and integrity (helper C) ----
import numpy as _np
from numpy.typing import NDArray as _NDArray
from typing import Optional as _Optional, Tuple as _Tuple, Dict as _Dict, Sequence as _Sequence, List as _List
from . import Hull as _Hull
from typing import final as _final

@_final
class Basin:
    """A safe basin on an nx x nv grid of initial conditions (cell centres). Picklable."""
    @property
    def classes(self) -> _NDArray[_np.uint8]:
        """(nv, nx): 0 safe, 1 capsized to x > 0, 2 capsized to x < 0; row 0 at the lowest xdot."""
    @property
    def capsize_cycle(self) -> _NDArray[_np.uint32]:
        """(nv, nx): forcing cycle (1-based) of capsize, 0 when safe."""
    @property
    def on_main_attractor(self) -> _NDArray[_np.uint8]:
        """(nv, nx): 1 if safe and settled onto the main attractor's Poincare orbit, else 0."""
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
    x_range: _Tuple[float, float] = ...,
    v_range: _Tuple[float, float] = ...,
    nx: int = ...,
    nv: int = ...,
    cycles: int = ...,
    steps_per_cycle: int = ...,
    psi0_deg: _Optional[float] = None,
    rtol: _Optional[float] = None,
    atol: float = ...,
    x_cap: _Optional[_Tuple[float, float]] = None,
    attractor_cycles: int = ...,
    reference: bool = ...,
) -> Basin:
    """Defaults (capsize::spec::BasinSpec): x_range=(-1.0, 1.2), v_range=(-1.0, 1.0), nx=201, nv=201, cycles=16, steps_per_cycle=64, atol=1e-10, attractor_cycles=200, reference=True."""

def integrity_curve(
    model: Model,
    forcings: _Sequence[float],
    x_range: _Tuple[float, float] = ...,
    v_range: _Tuple[float, float] = ...,
    nx: int = ...,
    nv: int = ...,
    cycles: int = ...,
    steps_per_cycle: int = ...,
    psi0_deg: _Optional[float] = None,
    rtol: _Optional[float] = None,
    atol: float = ...,
    x_cap: _Optional[_Tuple[float, float]] = None,
    attractor_cycles: int = ...,
) -> _Dict[str, _NDArray[_np.float64]]:
    """Keys f, gim, lim, lim_normalized, safe_fraction (one value per F), omega.

    Defaults (capsize::spec::IntegritySpec): x_range=(-1.0, 1.2), v_range=(-1.0, 1.0), nx=201, nv=201, cycles=16, steps_per_cycle=64, atol=1e-10, attractor_cycles=200."""

def integrity_map(
    model: Model,
    omegas: _Sequence[float],
    forcings: _Sequence[float],
    x_range: _Tuple[float, float] = ...,
    v_range: _Tuple[float, float] = ...,
    nx: int = ...,
    nv: int = ...,
    cycles: int = ...,
    steps_per_cycle: int = ...,
    psi0_deg: _Optional[float] = None,
    rtol: _Optional[float] = None,
    atol: float = ...,
    x_cap: _Optional[_Tuple[float, float]] = None,
    attractor_cycles: int = ...,
) -> _Dict[str, _NDArray[_np.float64]]:
    """Keys omega, f and gim, lim, lim_normalized, safe_fraction of shape (len(f), len(omega)).

    Defaults (capsize::spec::IntegrityMapSpec): x_range=(-1.0, 1.2), v_range=(-1.0, 1.0), nx=101, nv=101, cycles=16, steps_per_cycle=64, atol=1e-10, attractor_cycles=200."""

import pathlib as _pathlib

@_final
class IntegrityStore:
    """The resumable JSON-lines store of an integrity map or curve: the file
    `capsize integrity-map --out PREFIX` writes as PREFIX.jsonl. Opening a
    store of another configuration raises OSError (as the CLI refuses it)."""
    def __new__(
        cls,
        path: "str | _pathlib.Path",
        model: Model,
        omegas: _Sequence[float],
        forcings: _Sequence[float],
        map: bool = True,
        x_range: _Tuple[float, float] = ...,
        v_range: _Tuple[float, float] = ...,
        nx: int = ...,
        nv: int = ...,
        cycles: int = ...,
        steps_per_cycle: int = ...,
        psi0_deg: _Optional[float] = None,
        rtol: _Optional[float] = None,
        atol: float = ...,
        x_cap: _Optional[_Tuple[float, float]] = None,
        attractor_cycles: int = ...,
    ) -> "IntegrityStore":
        """Defaults (capsize::spec::IntegrityMapSpec): x_range=(-1.0, 1.2), v_range=(-1.0, 1.0), nx=101, nv=101, cycles=16, steps_per_cycle=64, atol=1e-10, attractor_cycles=200."""
    @property
    def spec(self) -> str:
        """The JSON configuration of the store's header line (what the units read)."""
    @property
    def path(self) -> "_pathlib.Path": ...
    @property
    def omegas(self) -> _NDArray[_np.float64]: ...
    @property
    def forcings(self) -> _NDArray[_np.float64]: ...
    @property
    def map(self) -> bool: ...
    @property
    def total(self) -> int:
        """len(omegas) * len(forcings)."""
    @property
    def done(self) -> _NDArray[_np.int64]:
        """(k, 2): (i_omega, i_f) of the stored points, in stored order."""
    def append(self, lines: _Sequence[str]) -> None:
        """Appends unit lines (checked against the sweep, not yet stored), flushed to disk."""
    def result(self) -> _Dict[str, _NDArray[_np.float64]]:
        """The finished sweep as integrity_map / integrity_curve return it; ValueError while incomplete."""
    def __len__(self) -> int: ...

def _reference_unit(spec: str, i_omega: int, i_fs: _Sequence[int], threads: _Optional[int] = None) -> _Tuple[str, _List[str]]:
    """The unforced reference of omegas[i_omega] (JSON) and the store lines of its F = 0 points among i_fs."""

def _points_unit(spec: str, i_omega: int, i_fs: _Sequence[int], reference: str, threads: _Optional[int] = None) -> _List[str]:
    """The store lines of the points with F != 0 among i_fs, against `reference`."""
# ---- end of safe basins and integrity ----

# ---- roll model, simulation, Poincare maps, sweeps (helper A) ----
import numpy as _np
from numpy.typing import NDArray as _NDArray
from typing import Any as _Any, Dict as _Dict, List as _List, Optional as _Optional, Sequence as _Sequence, Tuple as _Tuple

@_final
class Model:
    """The scaled roll model x'' + 2 zeta x' + d2|x'|x' + d3 x'^3 + R(x) = B + F cos(Omega tau + psi0).

    ``Model(coeffs, ...)`` builds a polynomial R(x) = sum coeffs[k] x^k of the scaled equation
    (coeffs[0] = 0, coeffs[1] = 1). psi0 is in degrees. Picklable (bit for bit). Each
    constructor builds the library's ``ModelSpec`` (the CLI's ``--model`` options), so the
    same request gives bitwise the same model; its defaults are the spec's (the escape
    equation forced at F = 0.06, Omega = 0.85; the other families unforced, F = 0, Omega = 1).
    Bad input raises ``capsize.InputError`` (a ValueError).
    """
    def __new__(cls, coeffs: _Sequence[float], zeta: float = ..., forcing: float = ..., omega: float = ...,
                psi0_deg: float = ..., bias: float = ..., d2: float = ..., d3: float = ...) -> Model:
        """A polynomial model R(x) = coeffs[0] x + coeffs[1] x^2 + ...

        Defaults (capsize::spec::ModelSpec; unforced): zeta=0.05, forcing=0.0, omega=1.0, psi0_deg=0.0, bias=0.0, d2=0.0, d3=0.0."""
    @staticmethod
    def escape(zeta: float = ..., forcing: float = ..., omega: float = ..., psi0_deg: float = ...,
               bias: float = ..., d2: float = ..., d3: float = ...) -> Model:
        """The escape equation R(x) = x - x^2 (hilltop at x = 1).

        Defaults (capsize::spec::ModelSpec): zeta=0.05, forcing=0.06, omega=0.85, psi0_deg=0.0, bias=0.0, d2=0.0, d3=0.0."""
    @staticmethod
    def cubic(zeta: float = ..., forcing: float = ..., omega: float = ..., psi0_deg: float = ...,
              bias: float = ..., d2: float = ..., d3: float = ...) -> Model:
        """The symmetric cubic R(x) = x - x^3 (saddles at +-1).

        Defaults (capsize::spec::ModelSpec; unforced): zeta=0.05, forcing=0.0, omega=1.0, psi0_deg=0.0, bias=0.0, d2=0.0, d3=0.0."""
    @staticmethod
    def seventh_order(a1: float = ..., a2: float = ..., zeta: float = ..., forcing: float = ..., omega: float = ...,
                      psi0_deg: float = ..., bias: float = ..., d2: float = ..., d3: float = ...) -> Model:
        """R(x) = x + a1 x^3 - a2 x^5 + (-1 - a1 + a2) x^7 (saddles at +-1).

        Defaults (capsize::spec::ModelSpec; unforced): a1=1.5, a2=1.0, zeta=0.05, forcing=0.0, omega=1.0, psi0_deg=0.0, bias=0.0, d2=0.0, d3=0.0."""
    @staticmethod
    def polynomial(coeffs: _Sequence[float], zeta: float = ..., forcing: float = ..., omega: float = ...,
                   psi0_deg: float = ..., bias: float = ..., d2: float = ..., d3: float = ...) -> Model:
        """R(x) = coeffs[0] x + coeffs[1] x^2 + ...

        Defaults (capsize::spec::ModelSpec; unforced): zeta=0.05, forcing=0.0, omega=1.0, psi0_deg=0.0, bias=0.0, d2=0.0, d3=0.0."""
    @staticmethod
    def from_gz(heel_deg: _Sequence[float], gz_m: _Sequence[float], gm: float, zeta: float = ...,
                forcing: float = ..., omega: float = ..., psi0_deg: float = ..., bias: float = ...,
                d2: float = ..., d3: float = ...) -> Model:
        """A tabulated GZ curve (heel in degrees, GZ in m, given for heel >= 0 and
        extended as an odd function), interpolated by the C2 cubic spline and
        scaled as R(x) = GZ(x phi_v)/(GM phi_v). A table that starts at 0 with
        even steps must have its slope at 0 within 25% of `gm` (else ValueError),
        as for the CLI's ``--model gz``.

        Defaults (capsize::spec::ModelSpec; unforced): zeta=0.05, forcing=0.0, omega=1.0, psi0_deg=0.0, bias=0.0, d2=0.0, d3=0.0."""
    @staticmethod
    def from_hull(hull: "_Hull", *, kg: float, volume: _Optional[float] = None,
                  displacement: _Optional[float] = None, lcg: float = ..., axis: str = "fixed",
                  rho: float = ..., zeta: float = ..., forcing: float = ..., omega: float = ...,
                  psi0_deg: float = ..., bias: float = ..., d2: float = ..., d3: float = ...) -> Model:
        """The roll model of a hull at a loading (kg in m, volume in m³ or
        displacement in t): its GZ curve every degree over 0-180 deg from the
        equilibrium trim, held (axis="fixed") or free about "x", "y" or "z",
        scaled by GM_T there. Raises ValueError unless the loading floats
        upright and stable.

        Defaults (capsize::spec::ModelSpec, HullSpec, capsize::ShipLoading; unforced): lcg=0.0, rho=1.025, zeta=0.05, forcing=0.0, omega=1.0, psi0_deg=0.0, bias=0.0, d2=0.0, d3=0.0."""
    @property
    def zeta(self) -> float: ...
    @property
    def forcing(self) -> float: ...
    @property
    def omega(self) -> float: ...
    @property
    def psi0_deg(self) -> float: ...
    @property
    def bias(self) -> float: ...
    @property
    def period(self) -> float:
        """The forcing period T = 2 pi / Omega."""
    def with_forcing(self, forcing: float) -> Model: ...
    def with_omega(self, omega: float) -> Model: ...
    def restoring(self, x: float) -> float: ...
    def rhs(self, tau: float, x: float, v: float) -> _Tuple[float, float]: ...
    def energy(self, x: float, v: float) -> float: ...
    def simulate(self, y0: _Tuple[float, float] = ..., tau0: float = ..., periods: float = ...,
                 tau_end: _Optional[float] = None, samples_per_period: int = ..., stroboscopic: bool = ...,
                 rtol: float = ..., atol: float = ..., rk4_steps: _Optional[int] = None, capsize: bool = ...,
                 x_cap: _Optional[float] = None, zero_crossings: bool = ...,
                 thresholds: _Sequence[float] = ...) -> _Dict[str, _Any]:
        """Time series: keys tau, x, xdot (arrays), events, stop, tau_final, y_final, steps, rejected, evaluations.

        Each event is a dict with kind, tau, x, xdot; kind is the event's name as in the CLI's
        JSON: "capsize", or "x = v" for a crossing of x through v (the zero crossings are
        "x = 0"). stop is "end_time" or the name of the terminal event. rk4_steps = n uses
        fixed-step RK4 with h = T/n (n >= 1).

        Defaults (capsize::spec::SimulateSpec): y0=(0.0, 0.0), tau0=0.0, periods=50.0, samples_per_period=64, stroboscopic=False, rtol=1e-8, atol=1e-10, capsize=True, zero_crossings=False, thresholds=()."""
    def poincare(self, y0: _Tuple[float, float] = ..., tau0: float = ..., iterations: int = ...,
                 max_period: int = ..., convergence: float = ..., refine: bool = ..., rtol: float = ...,
                 atol: float = ..., capsize: bool = ..., x_cap: _Optional[float] = None,
                 rk4_steps: _Optional[int] = None, stop: bool = ...) -> _Dict[str, _Any]:
        """Stroboscopic map: keys points (n x 2), outcome, period, transient, orbit_points, multipliers, monodromy, stable.

        rk4_steps = n uses fixed-step RK4 with h = T/n; stop=False iterates all `iterations`
        looking for no period (as the CLI's --no-stop).

        Defaults (capsize::spec::PoincareSpec): y0=(0.0, 0.0), tau0=0.0, iterations=2000, max_period=16, convergence=1e-6, refine=True, rtol=1e-8, atol=1e-10, capsize=True, stop=True."""
    def floquet(self, y0: _Tuple[float, float], tau0: float = ..., n: int = ..., rtol: float = ...,
                atol: float = ...) -> _Tuple[_List[complex], _NDArray[_np.float64]]:
        """Floquet multipliers and the 2x2 monodromy matrix over n forcing periods.

        Defaults (capsize::spec::FloquetSpec): tau0=0.0, n=1, rtol=1e-10, atol=1e-12."""
    def sweep(self, values: _Sequence[float], parameter: str = ..., direction: str = ...,
              y0: _Tuple[float, float] = ..., transient: int = ..., record: int = ..., max_period: int = ...,
              convergence: float = ..., rtol: float = ..., atol: float = ..., capsize: bool = ...,
              x_cap: _Optional[float] = None, rk4_steps: _Optional[int] = None) -> _Dict[str, _Any]:
        """Steady-state sweep: keys value, up, escaped, period, amplitude, x_max, x_min, points, section_*.

        parameter is "forcing" (or "F") or "omega"; direction "up", "down" or "both".

        Defaults (capsize::spec::SweepSpec): parameter="forcing", direction="both", y0=(0.0, 0.0), transient=300, record=48, max_period=16, convergence=1e-6, rtol=1e-8, atol=1e-10, capsize=True."""

def ship_scaling(weight: float, gm: float, inertia: float, damping: float, phi_v_deg: float,
                 wave_slope: _Optional[float] = None, omega_wave: _Optional[float] = None) -> _Dict[str, float]:
    """omega0 = sqrt(W GM / I), 2 zeta = b / sqrt(W GM I), Omega = omega/omega0, F = Ak Omega^2 / phi_v."""
# ---- end of roll model section ----

# ---- capsize thresholds: Melnikov, harmonic balance, wedge (helper B) ----
from typing import Any as _Any, List as _List

def melnikov(model: Model, omegas: _Sequence[float], phi_v_deg: _Optional[float] = None) -> _Dict[str, _Any]:
    """Melnikov threshold along Omega: keys omega, F (F_M), Ak (= F_M*phi_v/Omega^2), separatrix,
    integral_h2_sq, integral_abs_h2_cubed, integral_h2_fourth. phi_v_deg (for Ak) defaults to the
    GZ table's angle of vanishing stability, else 50 deg; the same holds for every phi_v_deg below."""

def melnikov_criteria(model: Model, omega1: float, omega2: float, phi_v_deg: _Optional[float] = None) -> _Dict[str, float]:
    """Criterion 1 (omega_f, f_min, omega_ak, ak_min) and criterion 2 (area_S = int Ak_min dOmega)."""

def hb_response(
    model: Model, harmonics: int = ..., omega_min: float = ..., omega_max: float = ..., max_amplitude: float = ...
) -> _Dict[str, _Any]:
    """Harmonic-balance response curve at the model's F: omega, amplitude (max |x|), half_range, mean,
    stable (list of bool), events (list of (kind, omega, amplitude)).

    Defaults (capsize::spec::HbSpec): harmonics=1, omega_min=0.4, omega_max=1.5, max_amplitude=1.2."""

def loci(
    model: Model,
    omegas: _Sequence[float],
    method: str = ...,
    f_max: float = ...,
    max_amplitude: float = ...,
    phi_v_deg: _Optional[float] = None,
) -> _Dict[str, _Any]:
    """Steady-state wedge by method 'hb', 'hb-N' or 'shooting': omega, F_fold, F_instability, F (boundary),
    Ak, instability ('flip' or 'pitchfork'), lowest (dict omega_f, f0, omega_ak, ak0, or None). NaN = none.

    Defaults (capsize::spec::WedgeSpec): method="hb", f_max=0.6, max_amplitude=1.2."""

def loci_two_parameter(
    model: Model,
    seeds: _Sequence[float],
    method: str = ...,
    omega_min: float = ...,
    omega_max: float = ...,
    f_max: float = ...,
    max_amplitude: float = ...,
    h_max: float = ...,
    phi_v_deg: _Optional[float] = None,
) -> _Dict[str, _Any]:
    """Fold and flip/pitchfork loci continued in (Omega, F) by the extended system (r = 0 and the test
    function = 0, pseudo-arclength in Omega), seeded by the one-parameter events at the Omega in `seeds`
    (method 'hb', 'hb-N' or 'shooting'). Returns loci (a list of dicts: kind 'fold' | 'flip' | 'pitchfork',
    omega, F, amplitude numpy arrays) and lowest (dict omega, F, Ak, amplitude: the wedge's lowest point on
    the loci, or None). Raises ValueError on bad input.

    Defaults (capsize::spec::TwoParameterSpec): method="hb", omega_min=0.5, omega_max=1.3, f_max=0.6, max_amplitude=1.2, h_max=0.02."""

def one_harmonic_loci(
    model: Model, x0_max: float = ..., n: int = ..., omega_lo: float = ..., omega_hi: float = ...
) -> _Dict[str, _Any]:
    """Paper's one-harmonic loci for a symmetric polynomial model: fold_low, fold_high, symmetry_breaking
    (each a dict of x0, omega, F arrays) and M_coefficients (M(x0) = sum m_j x0^j).

    Defaults (capsize::spec::OneHarmonicSpec): x0_max=0.99, n=200, omega_lo=0.2, omega_hi=2.0."""
# ---- end of capsize thresholds ----


def seas(
    model: Model,
    *,
    store: _Optional[str] = None,
    omega0_rad_s: _Optional[float] = None,
    phi_v_deg: _Optional[float] = None,
    forcing_band: _Optional[_Sequence[float]] = None,
    spectrum: _Optional[str] = None,
    hs_m: _Optional[float | _Sequence[float]] = None,
    tz_s: _Optional[float | _Sequence[float]] = None,
    tp_s: _Optional[float | _Sequence[float]] = None,
    gamma: _Optional[float] = None,
    scatter: _Optional[str] = None,
    exposure_h: _Optional[float] = None,
    seed: _Optional[int] = None,
    realisations: _Optional[int] = None,
    components: _Optional[int] = None,
    steps_per_period: _Optional[int] = None,
    transient_periods: _Optional[float] = None,
    record_periods: _Optional[float] = None,
    angle_deg: _Optional[float] = None,
    split_fraction: _Optional[float] = None,
    methods: _Optional[_Sequence[str]] = None,
    wave_slope_coefficient: _Optional[float] = None,
    wind: _Optional[str | float] = None,
    gusts: _Optional[bool] = None,
    gust_kappa: _Optional[float] = None,
    synthesis: _Optional[str] = None,
    split_metric: _Optional[str] = None,
    split_tail: _Optional[str] = None,
) -> _Dict[str, _Any]:
    """Capsize in irregular beam seas of the scaled model, as `capsize seas --model ...`
    writes seas.json (see capsize.Ship.seas for the keywords, SeasSpec's fields, and the
    numpy arrays). A sea needs omega0_rad_s (for hours) and phi_v_deg (to scale the sea
    to S_F); or give a flat forcing spectrum forcing_band = [Omega_a, Omega_b, S0]. The
    model's own regular forcing is replaced by the sea. The scaled model has no windage:
    its mean wind moment is its own bias B; wind (a speed U10 in m/s or "from_hs") only
    sets the speed of its Davenport gusts, so it needs gusts=True and a bias B > 0. Bad
    input raises InputError."""
