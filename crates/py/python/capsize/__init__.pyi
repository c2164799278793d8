"""capsize: hydrostatics of freely floating hulls and nonlinear capsize in beam seas.

Units are SI (m, m^3, t, s); angles are in degrees. Ship axes: x forward,
y to port, z up; heel to port and trim by the bow are positive.
"""

import os
import pathlib
from typing import Any, Optional, Sequence, final

import numpy as np
import numpy.typing as npt

from . import roll as roll
from . import _capsize as _capsize

__version__: str
RHO_SEA: float

class InputError(ValueError):
    """Bad input to capsize: an invalid parameter, mesh, curve or file content."""

class ComputationError(RuntimeError):
    """A numerical failure in capsize, such as a solver that does not converge."""

class FileError(OSError):
    """A file capsize cannot read or write."""

@final
class Hull:
    """A closed, consistently oriented triangle-mesh hull in ship axes (m). Picklable."""

    @staticmethod
    def from_file(path: str | os.PathLike[str], *, scale: float = ..., units: str = "m", close_deck: bool = False, mirror: bool = False, weld_tol: Optional[float] = None) -> "Hull":
        """Read an STL (binary or ASCII) or OBJ file; raises OSError or ValueError.

        Coordinates in `units` ("mm", "cm", "m", "in", "ft") times `scale`; `mirror`
        completes a half hull open on y = 0; `close_deck` caps planar open loops (a deck,
        a transom); `weld_tol` (m) welds closer vertices (default 1e-9 of the extent).
        What was done is in `notes`.

        Defaults (capsize::spec::HullSpec): scale=1.0."""
    @staticmethod
    def from_spec(spec: str, *, scale: float = ..., units: str = "m", close_deck: bool = False, mirror: bool = False, weld_tol: Optional[float] = None) -> "Hull":
        """A built-in hull such as "box:L=10,B=10,D=10", or a file path, with the options of from_file.

        Defaults (capsize::spec::HullSpec): scale=1.0."""
    @staticmethod
    def from_arrays(vertices: npt.ArrayLike, triangles: npt.ArrayLike) -> "Hull":
        """A hull from vertices (N×3, m) and triangles (M×3, counter-clockwise from outside):
        numpy arrays of any integer or floating dtype, or nested sequences."""
    @staticmethod
    def box(L: float, B: float, D: float, nx: int = ..., ny: int = ..., nz: int = ...) -> "Hull":
        """A box L × B × D (m); keel at z = 0, midships at x = 0.

        Defaults (capsize::hydro::builtin::BOX_PANELS): nx=4, ny=4, nz=4."""
    @staticmethod
    def pontoon(L: float, B_aft: float, B_fwd: float, H: float, nx: int = ..., ny: int = ..., nz: int = ...) -> "Hull":
        """A pontoon with a trapezoidal plan (m).

        Defaults (capsize::hydro::builtin::PONTOON_PANELS): nx=8, ny=8, nz=4."""
    @staticmethod
    def wigley(L: float, B: float, T: float, D: float, nx: int = ..., nz_below: int = ..., nz_above: int = ...) -> "Hull":
        """The Wigley hull, wall-sided above the waterline T up to the deck D (m).

        Defaults (capsize::hydro::builtin::WIGLEY_PANELS): nx=80, nz_below=16, nz_above=4."""
    @staticmethod
    def horizontal_cylinder(R: float, L: float, n: int = ..., nx: int = ...) -> "Hull":
        """A horizontal circular cylinder, axis along x at z = R (m).

        Defaults (capsize::hydro::builtin::CYLINDER_PANELS_AROUND, _ALONG): n=64, nx=1."""
    @staticmethod
    def vertical_cylinder(R: float, H: float, n: int = ..., nz: int = ...) -> "Hull":
        """A vertical circular cylinder (m).

        Defaults (capsize::hydro::builtin::CYLINDER_PANELS_AROUND, _ALONG): n=64, nz=1."""
    def with_lost_buoyancy(self, compartments: Sequence[tuple["Hull", float]]) -> "Hull":
        """This hull damaged: each (compartment, permeability μ) loses μ of its buoyancy."""
    @property
    def volume(self) -> float:
        """Total (buoyant) volume (m³)."""
    @property
    def centroid(self) -> npt.NDArray[np.float64]:
        """Centroid of the enclosed volume (m)."""
    @property
    def triangle_count(self) -> int: ...
    @property
    def warnings(self) -> list[str]: ...
    @property
    def notes(self) -> list[str]:
        """What the loading options did (scaling, welding, mirroring, caps added)."""
    @property
    def bounds(self) -> npt.NDArray[np.float64]:
        """[[xmin, ymin, zmin], [xmax, ymax, zmax]] (m)."""
    def hydrostatics(self, draft: Optional[float] = None, heel: float = ..., trim: float = ..., kg: Optional[float] = None, rho: float = ..., *, draft_aft: Optional[float] = None, draft_fwd: Optional[float] = None, perpendiculars: Optional[tuple[float, float]] = None, stations: Optional[int] = None) -> dict[str, Any]:
        """Hydrostatics at z = draft + x·tan(trim) + y·tan(heel), or loaded by the draughts
        draft_aft, draft_fwd (m above the hull's lowest point) at the perpendiculars (x, m; by
        default the hull's ends), the trim following from them; keys as in the CLI's JSON, with
        form (c_b, c_m, c_p, c_wp on L_WL, B_WL and the depth T), stiffness (the 3×3 heave, roll,
        pitch matrix in kN/m, kN, kN·m/rad, when kg is given) and the sectional_area_curve
        (x_m, area_m2) at `stations` stations over the waterline's length (default 21, the
        CLI's `--stations` default).

        Defaults (capsize::spec::HydrostaticsSpec): heel=0.0, trim=0.0, rho=1.025."""
    def equilibrium(self, *, kg: float, volume: Optional[float] = None, displacement: Optional[float] = None, lcg: float = ..., tcg: float = ..., rho: float = ...) -> dict[str, Any]:
        """Free-floating equilibrium: draft_m, heel_deg, trim_deg, stable, hydrostatics, condition
        ("upright", "heeled", "loll", "inverted" or "unstable"), alternatives (the other stable
        equilibria found) and note (which one is returned and why).

        Defaults (capsize::spec::HullSpec, capsize::ShipLoading): lcg=0.0, tcg=0.0, rho=1.025."""
    def upright(self, *, kg: float, volume: Optional[float] = None, displacement: Optional[float] = None, lcg: float = ..., tcg: float = ..., rho: float = ...) -> dict[str, Any]:
        """Hydrostatics at the upright waterplane (heel 0, trim balanced); gmt_m is GM0 = KM - KG.

        Defaults (capsize::spec::HullSpec, capsize::ShipLoading): lcg=0.0, tcg=0.0, rho=1.025."""
    def criteria(self, *, kg: float, volume: Optional[float] = None, displacement: Optional[float] = None, lcg: float = ..., axis: str = ..., flooding_angle: Optional[float] = None, rho: float = ...) -> dict[str, Any]:
        """The IMO 2008 IS Code general criteria on the GZ curve from upright, GM0 taken upright:
        criteria, pass, gm0_m, angle_of_loll_deg, heel_deg, gz_m.

        Defaults (capsize::spec::CriteriaSpec, HullSpec, capsize::ShipLoading): lcg=0.0, axis="fixed", rho=1.025."""
    def roll_table(self, *, kg: float, volume: Optional[float] = None, displacement: Optional[float] = None, lcg: float = ..., axis: str = ..., rho: float = ...) -> dict[str, Any]:
        """GZ every degree over 0-180 deg from the upright equilibrium (trim held, or free about "x", "y", "z"):
        heel_deg, gz_m (numpy arrays), gm_m (GM_T upright), slope_gm_m (the curve's own slope at 0), phi_v_deg,
        gm_mismatch (a sentence when the two differ by over 1%, else None), axis, equilibrium.
        ValueError unless the loading floats upright and stable.

        Defaults (capsize::spec::HullSpec, capsize::ShipLoading; the trim held): lcg=0.0, axis="fixed", rho=1.025."""
    def gz_curve(self, heels: Sequence[float], *, kg: float, volume: Optional[float] = None, displacement: Optional[float] = None, lcg: float = ..., tcg: float = ..., trim: float = ..., rho: float = ...) -> "GzCurve":
        """The fixed-trim GZ curve over increasing heels (deg).

        Defaults (capsize::spec::HullSpec, capsize::ShipLoading; level keel): lcg=0.0, tcg=0.0, trim=0.0, rho=1.025."""
    def gz_free_trim(self, heels: Sequence[float], *, kg: float, axis: str = ..., volume: Optional[float] = None, displacement: Optional[float] = None, lcg: float = ..., tcg: float = ..., initial_trim: Optional[float] = None, azimuth: float = ..., solver: str = ..., rho: float = ...) -> "FreeTrimCurve":
        """The GZ curve balanced about axis "fixed", "x", "y" or "z"; NaN where unbalanced.
        initial_trim defaults to the trim of the upright waterplane (heel 0, trim balanced);
        a given one must be within ±45 deg (else ValueError), as for the CLI's --initial-trim.

        Defaults (capsize::spec::GzSpec, HullSpec, capsize::ShipLoading; about z'): axis="z", lcg=0.0, tcg=0.0, azimuth=0.0, solver="newton", rho=1.025."""
    def azimuth_scan(self, heel: float, *, kg: float, axis: str = ..., volume: Optional[float] = None, displacement: Optional[float] = None, lcg: float = ..., tcg: float = ..., initial_trim: Optional[float] = None, azimuth: float = ..., steps: int = ..., rho: float = ...) -> dict[str, Any]:
        """l_e, GZ and l_d (numpy arrays) against the trim or twist at one heel, with the classified roots.
        initial_trim as for gz_free_trim.

        Defaults (capsize::spec::ScanSpec, HullSpec, capsize::ShipLoading): axis="z", lcg=0.0, tcg=0.0, azimuth=0.0, steps=360, rho=1.025."""
    def kn(self, volumes: Sequence[float], heels: Sequence[float]) -> npt.NDArray[np.float64]:
        """KN (m) at level keel, one row per volume (m³), one column per heel (deg)."""

@final
class Ship:
    """A ship: a hull at a loading, with its roll inertia and damping (dicts in the ship file's tagged forms).

    inertia: {"kind": "gyradius", "kxx_m": k, "added_fraction": a} (I = Δ k² (1 + a)),
    {"kind": "gyradius_added", "kxx_m": k, "added_t_m2": dI} or {"kind": "period", "t_phi_s": T}.
    damping: {"kind": "zeta", "zeta": z, "d2": 0.0, "d3": 0.0}.
    """
    def __new__(cls, hull: Hull, *, kg: float, volume: Optional[float] = None, displacement: Optional[float] = None, lcg: float = ..., rho: float = ..., inertia: Optional[dict[str, Any]] = None, damping: Optional[dict[str, Any]] = None) -> "Ship":
        """rho's default is the hull spec's (sea water; tests/python/test_frontends.py checks
        it). Dict values may be numpy numbers; a bad value raises InputError naming its key.

        Defaults (capsize::spec::HullSpec, capsize::ShipLoading): lcg=0.0, rho=1.025."""
    @staticmethod
    def from_file(path: str, condition: str | None = None) -> "Ship":
        """A ship from its TOML description file (as for `capsize diagram`): in its
        [loading], or in the loading condition named `condition` (default: the
        first), its tanks' liquids moving as it heels. It pickles with its tanks
        (their shapes and liquid volumes), bit for bit."""
    @staticmethod
    def conditions(path: str | os.PathLike[str]) -> list[str]:
        """The names of the loading conditions of the ship file at `path`, in order
        (empty when it has only a [loading])."""
    @property
    def displacement(self) -> float:
        """Displacement Δ (t)."""
    @property
    def displacement_t(self) -> float:
        """Displacement Δ (t), as `displacement`."""
    @property
    def volume_m3(self) -> float:
        """Displacement volume ∇ = Δ/ρ (m³)."""
    @property
    def name(self) -> str:
        """The ship file's name ("" for a ship built here)."""
    @property
    def condition(self) -> Optional[str]:
        """The loading condition the ship is in (None for a [loading] or a ship built here)."""
    @property
    def hull_source(self) -> str:
        """What the hull was made from (a spec or a mesh file)."""
    @property
    def rho(self) -> float:
        """Water density ρ (t/m³)."""
    @property
    def kg_m(self) -> float:
        """KG: G above z = 0 (m), with the liquids at level trim."""
    @property
    def lcg_m(self) -> float:
        """LCG: G forward of x = 0 (m)."""
    @property
    def tcg_m(self) -> float:
        """TCG: G to port of the centreplane (m)."""
    @property
    def gm_m(self) -> Optional[float]:
        """GM_T (m) at the free-floating equilibrium, from the waterplane (free surfaces included)."""
    @property
    def heel_deg(self) -> float:
        """The heel of the free-floating equilibrium (deg, to port): the list."""
    @property
    def trim_deg(self) -> float:
        """The trim of the free-floating equilibrium (deg, by the bow)."""
    @property
    def draft_m(self) -> Optional[float]:
        """The draught at the origin of the free-floating equilibrium (m)."""
    def equilibrium_state(self) -> dict[str, Any]:
        """The free-floating equilibrium as a dict (heel, trim, draught, hydrostatics)."""
    @property
    def has_liquids(self) -> bool:
        """Whether the ship carries liquids in tanks, which move as it heels."""
    @property
    def roll_particulars(self) -> Optional[dict[str, Any]]:
        """The roll inertia and damping (dicts in the ship file's forms), or None."""
    def restoring(self, axis: Optional[str] = None) -> dict[str, Any]:
        """GZ over 0-180 deg from the upright equilibrium (numpy arrays), gm_m, slope_gm_m, phi_v_deg, gm_mismatch, equilibrium.

        `axis` ("fixed", "x", "y", "z") defaults, here and in model, natural_period, diagram and
        warnings, to the ship file's [roll] axis, else "fixed". Computed once per axis."""
    def model(self, axis: Optional[str] = None, forcing: float = ..., omega: float = ...) -> roll.Model:
        """The scaled roll model R(x) = GZ(φ_v x)/(GM φ_v) with the ship's damping.

        Defaults (capsize::spec::model, unforced): forcing=0.0, omega=1.0."""
    def natural_period(self, axis: Optional[str] = None) -> float:
        """The natural roll period T_φ (s)."""
    def diagram(self, axis: Optional[str] = None, options: Optional[dict[str, Any]] = None, r: Optional[float] = None) -> dict[str, Any]:
        """The capsize diagram, scaled and in waves (T_w in s, H in m), as `capsize diagram` writes it.

        `options` and `r` default to the ship file's [diagram] table and [roll]
        wave_slope_coefficient (else the default options and r = 1), so that
        Ship.from_file(p).diagram() is `capsize diagram p`."""
    def in_wave(self, *, steepness: Optional[float] = None, wavelength: Optional[float] = None, heading: Optional[float] = None, speeds: Optional[list[float]] = None, headings: Optional[list[float]] = None, axis: Optional[str] = None, crests: Optional[int] = None, heel_step: Optional[float] = None, max_heel: Optional[float] = None, chart_heights: Optional[int] = None, chart_periods: Optional[int] = None, amplitude_heights: Optional[int] = None, transient_periods: Optional[int] = None, measure_periods: Optional[int] = None, panels: Optional[int] = None, smith: Optional[bool] = None) -> dict[str, Any]:
        """The ship in regular waves, as `capsize waves` writes waves.json: GZ in calm
        water, on the crest and in the trough (curves), GM over a wave passage
        (passage), the GZ surface (surface, gz_m crests x heels), and per heading
        the Ince-Strutt chart in (T_e s, H m), the operating points and the
        parametric roll amplitude. Keywords are WavesSpec's (None: the ship
        file's [waves] value, else its default): steepness H/lambda (1/20),
        wavelength in m (the waterline length), heading of the curves in deg
        (180, head sea), speeds in knots, headings in deg (0 following sea),
        axis "y", panels per wavelength of the mean-matched wave surface
        (None: the least within 1e-6 of the volume), smith (the Smith
        correction, False).
        NaN in a curve's gz_m marks a heel that does not balance. Tanks'
        liquids are frozen as in calm water. The integer options take ints,
        numpy integers or whole floats (5.0)."""
    def seas(self, *, axis: Optional[str] = None, store: Optional[str | os.PathLike[str]] = None, spectrum: Optional[str] = None, hs_m: Optional[float | Sequence[float]] = None, tz_s: Optional[float | Sequence[float]] = None, tp_s: Optional[float | Sequence[float]] = None, gamma: Optional[float] = None, scatter: Optional[str] = None, exposure_h: Optional[float] = None, seed: Optional[int] = None, realisations: Optional[int] = None, components: Optional[int] = None, steps_per_period: Optional[int] = None, transient_periods: Optional[float] = None, record_periods: Optional[float] = None, angle_deg: Optional[float] = None, split_fraction: Optional[float] = None, methods: Optional[Sequence[str]] = None, wave_slope_coefficient: Optional[float] = None, wind: Optional[str | float] = None, gusts: Optional[bool] = None, gust_kappa: Optional[float] = None, synthesis: Optional[str] = None, split_metric: Optional[str] = None, split_tail: Optional[str] = None) -> dict[str, Any]:
        """Capsize in irregular beam seas, as `capsize seas` writes seas.json:
        brute-force Monte Carlo, split-time and the random-Melnikov flux, side by
        side, for one sea state, a grid (hs_m x tz_s, or tp_s with
        spectrum="jonswap"; "pierson_moskowitz" in hs_m alone) or every cell of a
        `scatter` table (CSV, ITTC). The keywords are capsize::spec::SeasSpec's
        fields, as in the ship file's [seas] table (None: the ship file's, else
        SeasSpec's default; a number for a list of one). `axis` as for
        restoring(); `store`: a resumable JSON-lines file of the finished sea
        states (a run stopped and started again computes only the rest, to the
        same bits). Rates are per hour with exact Poisson 95% intervals.

        Wind: `wind` = "none", "from_hs" (U10 of the fully developed
        Pierson-Moskowitz sea of each Hs) or a mean speed U10 in m/s; the ship
        heels under the IS Code's lever lw1 = P*A*Z/(1000*g*Delta) of its
        [wind] windage at P = (504/26**2)*U10**2 (a ship file without [wind]
        is an InputError), a bias B = l_w/(GM*phi_v) of the roll equation;
        capsize is counted past the lee or windward angle where GZ - l_w
        vanishes. `gusts=True` adds Davenport's gust spectrum (surface drag
        coefficient `gust_kappa`, 0.003). Each sea state's cells[i]["wind"]
        gives speed_m_s, lever_m, static_heel_deg, capsize_lee_deg,
        capsize_windward_deg; brute_force's roll_mean is the mean heel.

        `synthesis`: "phasors" (the jittered frequencies exactly, the
        default) or "fft" (one inverse FFT record per realisation on the
        half-step grid, the frequencies rounded to the record's grid;
        several times faster, for brute force and split-time alike).

        Split-time: `split_metric` = "auto" (the default: the energy
        distance with an exponential tail where the likelihood-ratio test
        does not reject xi = 0 at 5%, else the roll-rate distance with a
        free GPD, as published), "roll_rate" (v - v_c) or "energy" (the
        kinetic-energy surplus (v|v| - v_c^2)/2 at the intermediate angle);
        `split_tail` = "gpd" (xi fitted, the profile-likelihood interval,
        the default) or "exponential" (xi = 0, the exact interval of its
        scale; not with "auto"). Each sea state's cells[i]["split_time"]
        gives the fit (u, xi, sigma), the metric and tail_model used,
        exponential_p_value (the likelihood-ratio test of xi = 0) and auto
        (energy_p_value and whether the energy tail was kept; None when the
        metric was given).

        numpy arrays: over the sea states, hs_m, tz_s, tp_s, p_cell and the
        headline estimate's rate_per_h (NaN: an upper bound only),
        rate_lower_per_h, rate_upper_per_h, probability (of capsize within
        exposure_h), p_lower, p_upper; per sea state, in cells[i]["brute_force"],
        times_to_capsize_s, maxima_edges_deg and maxima_counts (the roll-maxima
        histogram), upcrossing_angle_deg, upcrossing_rate_per_h (NaN: none),
        upcrossing_lower_per_h, upcrossing_upper_per_h, upcrossing_rice_per_h.
        Bad input raises capsize.InputError."""
    def parametric_amplitude(self, wavelength: float, heights: list[float], *, heading: Optional[float] = None, speeds: Optional[list[float]] = None, axis: Optional[str] = None, crests: Optional[int] = None, heel_step: Optional[float] = None, max_heel: Optional[float] = None, transient_periods: Optional[int] = None, measure_periods: Optional[int] = None, panels: Optional[int] = None, smith: Optional[bool] = None) -> dict[str, Any]:
        """The steady parametric roll over speeds (kn) x heights (m) in the
        regular wave of length wavelength (m) at heading (deg), as in_wave
        computes its amplitude: numpy arrays amplitude_deg, capsized,
        upright_unstable, max_modulus (heights x speeds; NaN/False where the
        crest stands still), speed_ms, omega_e_rad_s, height_m; wavelength_m,
        heading_deg."""
    def parametric_basin(self, *, height: Optional[float] = None, speed: Optional[float] = None, crest_phase: Optional[float] = None, roll: Optional[tuple[float, float] | list[float]] = None, roll_rate: Optional[tuple[float, float] | list[float]] = None, nx: Optional[int] = None, nv: Optional[int] = None, cycles: Optional[int] = None, steps: Optional[int] = None, steepness: Optional[float] = None, wavelength: Optional[float] = None, heading: Optional[float] = None, axis: Optional[str] = None, crests: Optional[int] = None, heel_step: Optional[float] = None, max_heel: Optional[float] = None, panels: Optional[int] = None, smith: Optional[bool] = None) -> dict[str, Any]:
        """The safe basin under parametric excitation, as `capsize waves --basin`
        writes param_basin.json: the ship in the regular wave of length
        wavelength (m; the waterline length), height (m; steepness times
        lambda) at heading (deg, 180 head sea), met at speed (kn), its
        initial roll (deg, [min, max], default +-phi_v) x roll rate (deg/s,
        default +-phi_v*omega0) on nx x nv cells (101 x 101), each started at
        the crest phase crest_phase (deg, 0) and followed for cycles
        encounter periods (16; steps RK4 steps each, 64). The GZ surface is
        in_wave's (crests, heel_step, max_heel, axis, panels, smith). None
        keeps the ship file's [waves] / [waves.basin] value, else the
        default. numpy arrays classes (0 safe, 1 capsized to port, 2 to
        starboard), capsize_cycle, upright (nv x nx, row 0 the lowest roll
        rate), roll_deg, roll_rate_deg_s (cell centres); beside them
        safe_fraction, upright_fraction, encounter_period_s, omega_e_rad_s,
        natural_period_s (on the passage's mean GM), gm_mean_m, phi_v_deg,
        upright_unstable (Floquet), the scaled model and basin. Bad input
        (H < 0, lambda <= 0, a breaking wave, a negative speed, zero cycles)
        raises ValueError."""
    def warnings(self, axis: Optional[str] = None) -> list[str]:
        """Particulars that are implausible together."""

@final
class GzCurve:
    """A GZ curve: numpy arrays of its points and a summary dict. Picklable."""

    @property
    def heel_deg(self) -> npt.NDArray[np.float64]: ...
    @property
    def gz_m(self) -> npt.NDArray[np.float64]: ...
    @property
    def trim_deg(self) -> npt.NDArray[np.float64]: ...
    @property
    def ld_mrad(self) -> npt.NDArray[np.float64]: ...
    @property
    def le_m(self) -> npt.NDArray[np.float64]: ...
    @property
    def bz_m(self) -> npt.NDArray[np.float64]: ...
    @property
    def balanced(self) -> npt.NDArray[np.bool_]: ...
    @property
    def summary(self) -> dict[str, Optional[float]]: ...
    def __len__(self) -> int: ...

@final
class FreeTrimCurve:
    """A free-trim GZ curve: numpy arrays (NaN where unbalanced) and a summary. Picklable."""

    @property
    def heel_deg(self) -> npt.NDArray[np.float64]: ...
    @property
    def gz_m(self) -> npt.NDArray[np.float64]: ...
    @property
    def trim_deg(self) -> npt.NDArray[np.float64]: ...
    @property
    def le_m(self) -> npt.NDArray[np.float64]: ...
    @property
    def ld_mrad(self) -> npt.NDArray[np.float64]: ...
    @property
    def bz_m(self) -> npt.NDArray[np.float64]: ...
    @property
    def hl_m(self) -> npt.NDArray[np.float64]: ...
    @property
    def chi_deg(self) -> npt.NDArray[np.float64]: ...
    @property
    def balanced(self) -> npt.NDArray[np.bool_]: ...
    @property
    def unbalanced_intervals_deg(self) -> list[list[float]]: ...
    @property
    def summary(self) -> dict[str, Optional[float]]: ...
    def __len__(self) -> int: ...

def parse_range(s: str) -> list[float]:
    """A list of numbers as the CLI reads it: start:stop:step (inclusive, values as written) or a,b,c. ValueError if malformed."""

def imo_criteria(heels: Sequence[float], gz: Sequence[float], gm0: float, flooding_angle: Optional[float] = None) -> list[dict[str, Any]]:
    """The IMO 2008 IS Code general criteria (Part A 2.2) on a GZ curve of at least two points;
    areas and maxima are taken within the downflooding angle θf (0 < θf <= 180)."""

# ---- designing against capsize ([SCT] sections 3-5) -------------------
#
# The seventh-order restoring curve R(x) = x + a1*x^3 - a2*x^5 + (-1 - a1 + a2)*x^7
# (x = phi/phi_v, so R(+-1) = 0). The design options, shared by design_scores,
# design_map, DesignStore and capsize.distributed.design_map (the defaults are
# capsize::design::DesignOptions's, as `capsize design`):
#   zeta=0.1            linear damping ratio
#   phi_v_deg=50.0      angle of vanishing stability (deg), for Ak
#   omega_min=0.5, omega_max=1.3, omega_points=21
#                       Omega1, Omega2 (the area criteria's limits) and the points between
#   method="hb-7"       the wedge's method: "hb-N" or "shooting"
#   one_harmonic=True   also the one-harmonic balance, for comparison
#   f_max=1.0           the largest F followed along each response
#   a1_range=(-2.0, 2.0), a2_range=(-2.0, 4.0)
#                       the bounds of the map (finite, lo < hi)
#   grid=21             map points per axis (2..=401)
#   energy=None         None: constraint (c), every admissible design in the bounds;
#                       a value E: constraint (a), the energy to the vanishing angle
#                       (9 + 3*a1 - a2)/24 = E, the designs on a2 = 9 + 3*a1 - 24*E
#   integrity=None      a GIM threshold g in (0, 1] (0.9: the Dover cliff): also the
#                       integrity criterion integrity_ak_min, min over Omega of
#                       Ak_I = F_I*phi_v/Omega^2 with F_I where the GIM of a 101^2 basin
#                       falls through g, at each design's Melnikov-minimum Omega
#                       (integrity_omega); ValueError outside (0, 1]
# Bad options (a bound that is empty, bounds excluding the whole admissible region,
# an energy no admissible curve in the bounds has, zeta or f_max or phi_v <= 0, an
# unknown method) raise ValueError.

def admissible(a1: float, a2: float) -> None:
    """None if R is a capsize model: R > 0 on (0, 1) with the saddles exactly at +-1
    (a2 < a2_max(a1) = 3 + 2*a1 for a1 >= -3); else ValueError saying why
    (R'(1) >= 0, or the zero of R inside (0, 1))."""

def design_scores(
    a1: float,
    a2: float,
    *,
    zeta: float = 0.1,
    phi_v_deg: float = 50.0,
    omega_min: float = 0.5,
    omega_max: float = 1.3,
    omega_points: int = 21,
    method: str = "hb-7",
    one_harmonic: bool = True,
    f_max: float = 1.0,
    a1_range: tuple[float, float] = (-2.0, 2.0),
    a2_range: tuple[float, float] = (-2.0, 4.0),
    grid: int = 21,
    energy: Optional[float] = None,
    integrity: Optional[float] = None,
    omega_band: Optional[str] = None,
) -> dict[str, Optional[float]]:
    """The criteria of [SCT] of the design (a1, a2), each a wave slope Ak (larger is safer):
    a1, a2; energy (the integral of R over (0, 1)); melnikov_ak_min and melnikov_omega
    (criterion 1 and its Omega), melnikov_area (criterion 2, over [omega_min, omega_max]);
    wedge_ak0 and wedge_omega (the wedge's lowest point, None if it has none on the grid),
    wedge_area; one_harmonic_ak0, one_harmonic_area (None unless one_harmonic);
    integrity_ak_min, integrity_omega (None unless integrity). The same
    bits as the map's entry at (a1, a2). ValueError if (a1, a2) is inadmissible, if its
    diagram has no separatrix (too close to the admissible edge), or for bad options
    (the bounds, grid and energy are checked but not used here)."""

def design_map(
    *,
    zeta: float = 0.1,
    phi_v_deg: float = 50.0,
    omega_min: float = 0.5,
    omega_max: float = 1.3,
    omega_points: int = 21,
    method: str = "hb-7",
    one_harmonic: bool = True,
    f_max: float = 1.0,
    a1_range: tuple[float, float] = (-2.0, 2.0),
    a2_range: tuple[float, float] = (-2.0, 4.0),
    grid: int = 21,
    energy: Optional[float] = None,
    integrity: Optional[float] = None,
    omega_band: Optional[str] = None,
) -> dict[str, Any]:
    """The criteria of [SCT] over a grid of designs, in parallel (as `capsize design`'s map).

    Keys: ``a1`` (grid,) the columns' a1; ``a2``: free, (grid,) the rows' a2; fixed
    energy, (grid,) the line's a2 at each a1; ``constraint`` (the constraint in words);
    ``options`` (the options used, a dict); and arrays of shape (len(a2), len(a1)) (free,
    row 0 at the lowest a2) or (grid,) (fixed energy): ``admissible`` and ``scored``
    (bool), and float64 ``energy``, ``melnikov_ak_min``, ``melnikov_omega``,
    ``melnikov_area``, ``wedge_ak0``, ``wedge_omega``, ``wedge_area``,
    ``one_harmonic_ak0``, ``one_harmonic_area``, ``integrity_ak_min``,
    ``integrity_omega`` (the keys of design_scores). A value is
    NaN only where the design is not scored (inadmissible, outside the a2 bounds on the
    energy line, or its diagram failed next to the admissible edge) or where it does not
    exist (no wedge lowest point; the one-harmonic values without one_harmonic)."""

@final
class DesignStore:
    """The resumable JSON-lines file of a design map (capsize.distributed.design_map's
    store): a header of the map's configuration (its options without max_iters) and one
    line per finished row (free: one a2 with all its a1; fixed energy: one design).
    Opening a file of another configuration raises OSError."""

    def __new__(
        cls,
        path: str | os.PathLike[str],
        *,
        zeta: float = 0.1,
        phi_v_deg: float = 50.0,
        omega_min: float = 0.5,
        omega_max: float = 1.3,
        omega_points: int = 21,
        method: str = "hb-7",
        one_harmonic: bool = True,
        f_max: float = 1.0,
        a1_range: tuple[float, float] = (-2.0, 2.0),
        a2_range: tuple[float, float] = (-2.0, 4.0),
        grid: int = 21,
        energy: Optional[float] = None,
        integrity: Optional[float] = None,
        omega_band: Optional[str] = None,
    ) -> "DesignStore": ...
    @property
    def spec(self) -> str:
        """The map's configuration, the JSON of the header line (what the units read)."""
    @property
    def path(self) -> pathlib.Path: ...
    @property
    def rows(self) -> int:
        """Rows of the map: len(a2) (free) or grid (fixed energy)."""
    @property
    def row_len(self) -> int:
        """Designs per row: len(a1) (free) or 1 (fixed energy)."""
    @property
    def done(self) -> list[int]:
        """The rows stored, in increasing order."""
    def append(self, lines: Sequence[str]) -> None:
        """Appends rows (store lines from the units), checked against the map, flushed to disk."""
    def result(self) -> dict[str, Any]:
        """The finished map as design_map returns it, bit for bit; ValueError while rows are missing."""
    def __len__(self) -> int: ...

def design_imo_criteria(a1: float, a2: float, gm_m: float, phi_v_deg: float) -> list[dict[str, Any]]:
    """Constraint (b)'s test: the IS Code 2.2 criteria (as imo_criteria) of the design (a1, a2)
    on GZ(phi) = gm_m*phi_v*R(phi/phi_v) sampled every <= 0.25 deg from 0 to phi_v (the
    model's curve ends there, so phi_v < 40 deg leaves the 0-40 deg areas unreached and
    failing). ValueError for gm_m <= 0, phi_v outside (0, 180] or a non-finite a1, a2."""

def design_slices(
    zetas: Sequence[float],
    phi_vs_deg: Sequence[float],
    *,
    grid: int | float | None = None,
    zeta: float = 0.1,
    phi_v_deg: float = 50.0,
    omega_points: int = 21,
    a1_range: tuple[float, float] = (-2.0, 2.0),
    a2_range: tuple[float, float] = (-2.0, 4.0),
    energy: Optional[float] = None,
    imo_gm_m: Optional[float] = None,
    max_iters: int = 25,
) -> dict[str, Any]:
    """How the optima move with zeta and phi_v (as `capsize design --slice-zetas/--slice-phi-v`):
    the full design (map and Nelder-Mead optima) at each zeta in `zetas` (phi_v the base's)
    and each phi_v in `phi_vs_deg` (zeta the base's), the base values added, each on a
    grid x grid map. imo_gm_m: constraint (b) at that GM (m), phi_v moving with the slice.
    Keys: ``grid``; ``slices``, a list of dicts (``parameter`` "zeta" or "phi_v", ``value``,
    ``options``, ``scored``, ``optima``: four dicts or None in the order melnikov_min,
    melnikov_area, wedge_min, wedge_area); ``report`` (markdown). ValueError for bad options
    or a slice value <= 0."""

def hull_family(
    kgs_m: Sequence[float],
    depths_m: Optional[Sequence[float]] = None,
    *,
    tabulated: bool = True,
    zeta: float = 0.1,
    phi_v_deg: float = 50.0,
    omega_points: int = 21,
) -> dict[str, Any]:
    """The Wigley family (L = 100, B = 10, T = 6.25 m; mesh nx = 40, nz = 8 + 4) at each KG and
    depth D (default 7.5 and 8 m), placed on the (a1, a2) plane through the seventh-order GZ fit.
    Keys: ``options``; ``members``, dicts with hull, depth_m, kg_m, volume_m3, gm_m, phi_v_deg,
    a1, a2, fit_rms, inadmissible (None or why), imo_pass_hull, imo_pass_fit, fitted (the
    design_scores of the fit at the hull's phi_v), on_map (at phi_v_deg), tabulated (the four
    criteria on the hull's own curve, or None), note. zeta is the same for every hull.
    ValueError naming the hull if one cannot float upright and stable or its GZ never vanishes."""


def booklet(path: str) -> dict[str, Any]:
    """The stability booklet of a ship description file (as `capsize booklet`):
    one page per loading condition in `pages`, with the loading (Δ, G, FSM,
    KG_fluid), equilibrium, free-trim GZ curves with the liquids moving and by
    the conventional correction (numpy arrays `gz.heels_deg`, `gz.gz_m`, NaN
    where unbalanced; `gz.freeboard_m`, the deck edge's least height above
    the heeled waterplane), θf, deck immersion, IS Code 2.2 and 2.3 criteria, and KN
    cross curves (`kn.kn_m`, one row per displacement). A ship that lists or
    lolls has `gz_starboard` (negative heels, computed) and `list_deg`
    (positive to port). Every condition has a page: `failures` says in words
    why it fails (GM ≤ 0 and the angle of loll, the deck edge under water, a
    criterion not met or not assessed); a page that could not be judged at
    all holds only `condition`, `pass`, `failures` and `notes`. Raises
    ValueError on a bad file (a loading heavier than the hull can float)."""


SGISC_MODES: tuple[str, str, str, str, str]

def sgisc(path: str | os.PathLike[str], condition: Optional[str] = None) -> dict[str, Any]:
    """The second-generation intact stability criteria (MSC.1/Circ.1627) of
    a ship file (as `capsize sgisc`): `conditions` (each with its `page` of
    five modes × two levels, or the `error` that kept it from being
    assessed), `limiting` (the limiting KG curves, with numpy arrays
    `displacement_t` and `kg_max_m` per curve), `unverified` (the lines not
    checked against the Circular's text), and numpy arrays over (condition,
    mode, level) in the order of `SGISC_MODES` and levels 1, 2: `index`,
    `standard`, `margin` (NaN where not assessed), `passed`, `assessed`;
    over (condition, mode) `direct_index` (C_direct of dead ship's direct
    assessment, NaN where there is none).
    Raises ValueError on a bad file or input."""


def design(
    *,
    zeta: float | None = None,
    phi_v_deg: float | None = None,
    omega_min: float | None = None,
    omega_max: float | None = None,
    omega_points: int | None = None,
    method: str | None = None,
    one_harmonic: bool | None = None,
    f_max: float | None = None,
    a1_range: tuple[float, float] | None = None,
    a2_range: tuple[float, float] | None = None,
    grid: int | None = None,
    energy: float | None = None,
    integrity: float | None = None,
    omega_band: str | None = None,
    imo_gm_m: float | None = None,
    max_iters: int | None = None,
    ship: str | os.PathLike[str] | None = None,
    condition: str | None = None,
) -> dict[str, Any]:
    """The whole run of `capsize design`: each criterion's optimum (`optima`, refined by
    Nelder–Mead from the map's best and checked against a finer local grid; None where
    none exists), their names (`criteria`), the `constraint` in words, and the
    markdown `report` answering [SCT] section 5 (do the optima coincide, how far
    apart, how each scores on the others). Raises ValueError on bad options.

    `ship` (a ship description file, TOML) places that ship on the maps as
    `capsize design --ship` does: its restoring curve's seventh-order fit (a1, a2) in
    the loading condition `condition` (default: its `[loading]`, else its first
    condition), the bounds widened to hold it (`a1_range`, `a2_range` give the map's
    bounds as computed), and the ship with its scores in `ship` (None without one).
    OSError for a file that cannot be read."""
