//! Explicit Runge–Kutta integration of y' = f(t, y) with a fixed-size state.
//!
//! The workhorse is the Dormand–Prince 5(4) pair (Hairer, Nørsett & Wanner,
//! *Solving ODEs I*, §II.4–5) with
//!
//! - FSAL: the last stage of a step is the first stage of the next, so an
//!   accepted step costs six evaluations of f;
//! - PI step-size control (Gustafsson; Hairer's `dopri5` with β = 0.04);
//! - the continuous extension of order 4 (dense output) on the last step;
//! - steps that land *exactly* on a requested time (the last step before a
//!   target is shortened; the time is then set to the target itself, so no
//!   round-off drift accumulates over many stroboscopic samples).
//!
//! Fixed-step classical RK4 (with cubic Hermite dense output) is available
//! through [`Method::Rk4`]. Stepping allocates nothing: the state and the
//! stages are `[f64; N]` arrays on the stack.
//!
//! Integration may go forward or backward in time; the direction is taken
//! from the target of each call.

use crate::error::{Result, RollError, positive};
use crate::model::Model;

/// A first-order system y' = f(t, y) with a fixed-size state.
pub trait System<const N: usize> {
    /// The right-hand side f(t, y).
    fn rhs(&self, t: f64, y: &[f64; N]) -> [f64; N];

    /// When f depends on t only through c = cos(Ωt + ψ) (and s = sin), the
    /// pair (Ω, ψ). The DOPRI5 stepper then evaluates the harmonic once per
    /// step and rotates it to the stage times by angle addition (no libm
    /// call per stage), calling [`System::rhs_harmonic`]. Default: `None`.
    fn harmonic(&self) -> Option<(f64, f64)> {
        None
    }

    /// f(t, y) given c = cos(Ωt + ψ) and s = sin(Ωt + ψ) at t (see
    /// [`System::harmonic`]). Default: `rhs(t, y)`.
    fn rhs_harmonic(&self, t: f64, _c: f64, _s: f64, y: &[f64; N]) -> [f64; N] {
        self.rhs(t, y)
    }
}

impl System<2> for Model {
    #[inline]
    fn rhs(&self, t: f64, y: &[f64; 2]) -> [f64; 2] {
        Model::rhs(self, t, *y)
    }

    #[inline]
    fn harmonic(&self) -> Option<(f64, f64)> {
        Some((self.forcing.omega, self.forcing.psi0))
    }

    #[inline]
    fn rhs_harmonic(&self, _t: f64, c: f64, _s: f64, y: &[f64; 2]) -> [f64; 2] {
        let [x, v] = *y;
        [
            v,
            self.bias + self.forcing.f * c - self.damping.eval(v) - self.restoring.eval(x),
        ]
    }
}

impl<const N: usize, S: System<N> + ?Sized> System<N> for &S {
    #[inline]
    fn rhs(&self, t: f64, y: &[f64; N]) -> [f64; N] {
        (**self).rhs(t, y)
    }

    #[inline]
    fn harmonic(&self) -> Option<(f64, f64)> {
        (**self).harmonic()
    }

    #[inline]
    fn rhs_harmonic(&self, t: f64, c: f64, s: f64, y: &[f64; N]) -> [f64; N] {
        (**self).rhs_harmonic(t, c, s, y)
    }
}

/// Estrin's scheme for a degree-6 polynomial in d².
#[inline(always)]
fn estrin(p: &[f64; 7], d2: f64, d4: f64, d8: f64) -> f64 {
    let q0 = (p[0] + d2 * p[1]) + d4 * (p[2] + d2 * p[3]);
    let q1 = (p[4] + d2 * p[5]) + d4 * p[6];
    q0 + d8 * q1
}

/// The Taylor coefficients of (sin d − d)/d³ and (cos d − 1)/d² in d².
const SIN_SERIES: [f64; 7] = [
    -1.0 / 6.0,
    1.0 / 120.0,
    -1.0 / 5040.0,
    1.0 / 362880.0,
    -1.0 / 39916800.0,
    1.0 / 6227020800.0,
    -1.0 / 1307674368000.0,
];
const COS_SERIES: [f64; 7] = [
    -0.5,
    1.0 / 24.0,
    -1.0 / 720.0,
    1.0 / 40320.0,
    -1.0 / 3628800.0,
    1.0 / 479001600.0,
    -1.0 / 87178291200.0,
];

/// The series part of [`small_sin_cos`], for |d| < 0.5.
#[inline(always)]
fn sin_cos_series(d: f64) -> (f64, f64) {
    let d2 = d * d;
    let d4 = d2 * d2;
    let d8 = d4 * d4;
    let s = d + (d * d2) * estrin(&SIN_SERIES, d2, d4, d8);
    let c = 1.0 + d2 * estrin(&COS_SERIES, d2, d4, d8);
    (s, c)
}

/// (sin d, cos d): Taylor series for |d| < 0.5 (error < 1e-16), libm beyond.
///
/// The series in d² are summed by Estrin's scheme, which halves the chain of
/// dependent operations against Horner's rule: the rotation of the forcing
/// to the second stage lies on the step's critical path.
#[inline]
pub(crate) fn small_sin_cos(d: f64) -> (f64, f64) {
    if d.abs() >= 0.5 {
        return d.sin_cos();
    }
    sin_cos_series(d)
}

/// [`small_sin_cos`] of every lane, bitwise the same: the series for all
/// lanes without a branch (so it vectorises), libm for the rare lane with
/// |d| ≥ 0.5.
#[inline(always)]
pub(crate) fn small_sin_cos_lanes<const L: usize>(d: &[f64; L]) -> ([f64; L], [f64; L]) {
    let mut s = [0.0; L];
    let mut c = [0.0; L];
    for l in 0..L {
        (s[l], c[l]) = sin_cos_series(d[l]);
    }
    let mut wide = false;
    for &dl in d {
        wide |= dl.abs() >= 0.5;
    }
    if wide {
        for l in 0..L {
            if d[l].abs() >= 0.5 {
                (s[l], c[l]) = d[l].sin_cos();
            }
        }
    }
    (s, c)
}

/// Error tolerances of the adaptive integrator.
///
/// A step is accepted when the weighted RMS norm of the local error
/// estimate, with weights `atol + rtol·max(|y_old|, |y_new|)` per component,
/// is at most 1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerances {
    /// Relative tolerance (> 0).
    pub rtol: f64,
    /// Absolute tolerance (> 0).
    pub atol: f64,
}

impl Default for Tolerances {
    fn default() -> Self {
        Self {
            rtol: 1e-8,
            atol: 1e-10,
        }
    }
}

impl Tolerances {
    /// Tolerances with the given relative and absolute parts.
    pub fn new(rtol: f64, atol: f64) -> Result<Self> {
        let t = Self { rtol, atol };
        t.validate()?;
        Ok(t)
    }

    /// Checks that both tolerances are finite and positive, and not so small
    /// that no step could ever meet them.
    pub fn validate(&self) -> Result<()> {
        positive("rtol", self.rtol)?;
        positive("atol", self.atol)?;
        if self.rtol < 1e-15 {
            return Err(RollError::InvalidParameter {
                name: "rtol",
                reason: format!("must be >= 1e-15 (below round-off), got {:e}", self.rtol),
            });
        }
        Ok(())
    }
}

/// The integration method.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Method {
    /// Adaptive Dormand–Prince 5(4) with PI control (the default).
    Dopri5,
    /// Classical fourth-order Runge–Kutta with a fixed step `h` (> 0); the
    /// step before a target time is shortened to land on it.
    Rk4 {
        /// The step size (in units of the independent variable).
        h: f64,
    },
}

/// Options of a [`Stepper`] beyond the tolerances.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepperOptions {
    /// The method.
    pub method: Method,
    /// Initial step size; `None` picks one automatically (Hairer's `hinit`).
    pub h0: Option<f64>,
    /// The largest step size allowed (> 0; infinite by default).
    pub h_max: f64,
    /// The most step attempts (accepted or rejected) one call of
    /// [`Stepper::advance_to`] may take.
    pub max_steps: usize,
}

impl Default for StepperOptions {
    fn default() -> Self {
        Self {
            method: Method::Dopri5,
            h0: None,
            h_max: f64::INFINITY,
            max_steps: 10_000_000,
        }
    }
}

impl StepperOptions {
    /// Checks the options.
    pub fn validate(&self) -> Result<()> {
        if let Method::Rk4 { h } = self.method {
            positive("RK4 step h", h)?;
        }
        if let Some(h0) = self.h0 {
            positive("initial step h0", h0)?;
        }
        if self.h_max.is_nan() || self.h_max <= 0.0 {
            return Err(RollError::InvalidParameter {
                name: "h_max",
                reason: format!("must be > 0, got {}", self.h_max),
            });
        }
        if self.max_steps == 0 {
            return Err(RollError::InvalidParameter {
                name: "max_steps",
                reason: "must be >= 1".into(),
            });
        }
        Ok(())
    }
}

// Dormand–Prince 5(4) coefficients (Hairer's dopri5).

pub(crate) mod dopri5;
pub(crate) mod stepper;

pub use stepper::{StepStats, Stepper};

/// Integrates from (t0, y0) to t1 with adaptive Dormand–Prince 5(4) and
/// returns y(t1) exactly at t1 (t1 < t0 integrates backward).
pub fn advance<const N: usize, S: System<N>>(
    sys: &S,
    t0: f64,
    y0: [f64; N],
    t1: f64,
    tol: &Tolerances,
) -> Result<[f64; N]> {
    let mut st = Stepper::new(sys, t0, y0, *tol, StepperOptions::default())?;
    st.advance_to(t1)?;
    Ok(st.y())
}

/// As [`advance`] with explicit [`StepperOptions`] (method, h0, h_max,
/// max_steps).
pub fn advance_with<const N: usize, S: System<N>>(
    sys: &S,
    t0: f64,
    y0: [f64; N],
    t1: f64,
    tol: &Tolerances,
    opts: &StepperOptions,
) -> Result<[f64; N]> {
    let mut st = Stepper::new(sys, t0, y0, *tol, *opts)?;
    st.advance_to(t1)?;
    Ok(st.y())
}
