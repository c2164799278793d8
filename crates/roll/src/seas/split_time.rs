//! The split-time method (Belenky, Weems, Lin, Pipiras, Sapsis, Ocean
//! Engineering 292, 2024) for capsize rates too small to observe by direct
//! simulation, generic over the excitation.
//!
//! The roll equation is ẍ + D(ẋ) + R(x) = B + f(τ), the model's restoring,
//! damping and bias with its regular forcing replaced by an excitation
//! f(τ) per realisation ([`Excitation`]). Capsize is x leaving the
//! interval `bounds` (by default between the model's hilltops).
//!
//! - **Non-rare problem**: each realisation is integrated from rest by
//!   fixed-step RK4 (step h); after the transient, every upcrossing of the
//!   intermediate angle x_s is located (the root of the cubic Hermite
//!   interpolant of x on the step, the roll rate v_u from the Hermite
//!   interpolant of ẋ with the accelerations at both ends: O(h⁴) like the
//!   steps). ν(x_s) = N_up / T, T the exposure (time at risk after the
//!   transient, up to capsize or the end of the record).
//! - **Rare problem**: at each upcrossing (τ_u, x_s, v_u), the trajectory
//!   from (x_s, v) at τ_u in the same excitation *capsizes* if it leaves
//!   `bounds` before it falls back below x_s (within `horizon`): every
//!   capsize is then owed to exactly one upcrossing, the last before it.
//!   The critical roll rate v_c is the boundary between the rates that
//!   capsize and those that do not, by bisection on v ∈ [0, v_max]
//!   ([`crate::numerics::bisect`]; capsize is taken as monotone in v). The
//!   distance is d = v_u − v_c: capsize iff d > 0. Every v_c is first
//!   bracketed to v_max/2^8; only the upcrossings whose d can rank in the
//!   fitted tail are bisected on to `bisection_steps` halvings. With
//!   [`RareStart::StepEnd`] the trajectories start instead at the end of
//!   the step that crossed, on the record's step grid (for excitations
//!   tabulated at multiples of h/2).
//! - **Extrapolation**: the upper tail of d over the threshold u (the
//!   (1 − q) quantile, q = `tail_fraction`) is fitted by a generalised
//!   Pareto distribution ([`super::evt::GpdFit`]), and
//!   P(capsize | upcrossing) = P(d > 0) = ζ_u·P_GPD(d > 0 | d > u),
//!   ζ_u = n_u/N_up. When u ≥ 0 (capsize is not rare at this x_s) the
//!   empirical fraction of d > 0 is used instead.
//! - **Rate** λ = ν·P per unit τ (λ·ω0·3600 per hour), written as
//!   λ = λ_u·P_T with λ_u = ν·ζ_u = n_u/T the rate of the exceedances of
//!   u and P_T = P_GPD(d > 0 | d > u) ([`tail_rate`]). Its 95% interval is
//!   the product of two independent intervals at level c = √0.95 each:
//!   - λ_u: the exceedances of u are a thinning of the upcrossings, so
//!     (taking u as fixed, as the GPD fit does) n_u is Poisson with mean
//!     λ_u·T, and Garwood's exact interval [G⁻¹((1 − c)/2; n_u),
//!     G⁻¹((1 + c)/2; n_u + 1)]/T covers λ_u with probability ≥ c;
//!   - P_T: the profile-likelihood interval of the GPD tail at d = 0
//!     ([`super::evt::GpdFit::tail_profile_interval`]) at level c;
//!   - given n_u the excesses are independent of the count (a marked
//!     Poisson process), so both cover with probability ≥ c·c = 0.95, and
//!     then λ = λ_u·P_T, increasing in both, lies in [lo_u·lo_T,
//!     hi_u·hi_T]: coverage ≥ 95% (conservative: the rectangle's image is
//!     wider than the joint region needs; tested by simulation on a case
//!     with a known rate). P(capsize | upcrossing) is reported as
//!     ζ_u·P_T with ζ_u·(the tail's profile interval at level c).
//!
//!   When u ≥ 0 (not rare at this x_s: [`TailMethod::Empirical`]) the
//!   k upcrossings with d > 0 are themselves Poisson over T: λ = k/T with
//!   Garwood's exact 95% interval, and P = k/N_up with the Clopper–Pearson
//!   interval.
//!
//! **The metric and the tail model** ([`Metric`], [`TailModel`]). The
//! published method measures d in roll rate and fits a free GPD. The rate
//! at the upcrossings of a level by a near-Gaussian roll is near-Rayleigh,
//! whose tail is lighter than exponential: fitted shapes come out ξ < 0,
//! and when the fitted endpoint u − σ/ξ falls short of d = 0 the estimate
//! is 0, while a free ξ makes the interval of a far extrapolation very
//! wide. [`Metric::Energy`] measures d as the kinetic-energy surplus
//! (v·|v| − v_c²)/2 instead (the same event d > 0), whose tail is
//! exponential for a Rayleigh v; [`TailModel::Exponential`] then fits ξ = 0
//! with the exact Gamma interval of its scale, and the likelihood-ratio
//! p-value of ξ = 0 against a free shape says whether the data reject it.
//! That derivation assumes broadband forcing and linear damping; where
//! they do not hold (the linear dead-ship roll under a wave spectrum: the
//! energy tail is lighter there and the exponential extrapolation
//! overestimates 8-fold), the test rejects ξ = 0 (p = 8e-4 there). [`Metric::Auto`], the default,
//! makes that choice from the data: both distances come from the same
//! critical rates, the energy one with the exponential tail is kept where
//! the p-value is at least [`AUTO_P_MIN`], and the published roll-rate
//! metric with a free GPD is used where it is below.
//!
//! Only capsize to the side of x_s is estimated (x_s > 0 and the upper
//! bound; for a symmetric model the rate to either side is twice it);
//! capsizes to the other side still end a realisation's exposure.

use crate::error::{Result, RollError, finite, positive};
use crate::events::hilltops;
use crate::model::Model;
use crate::numerics::{bisect, bisect_root};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

mod tail;
pub use tail::{TailMethod, TailModel, TailRate, tail_rate};

/// An excitation f(τ) of the scaled roll equation, one realisation.
pub trait Excitation: Sync {
    /// f(τ).
    fn eval(&self, tau: f64) -> f64;
}

impl<F: Fn(f64) -> f64 + Sync> Excitation for F {
    #[inline]
    fn eval(&self, tau: f64) -> f64 {
        self(tau)
    }
}

/// The settings of a split-time estimate.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SplitTimeOptions {
    /// The intermediate angle x_s (scaled, inside `bounds`, > 0).
    pub x_s: f64,
    /// The RK4 step h (τ).
    pub step: f64,
    /// The transient discarded at the start of each realisation (τ).
    pub transient: f64,
    /// The record after the transient per realisation (τ).
    pub duration: f64,
    /// The longest a perturbed trajectory is followed (τ).
    pub horizon: f64,
    /// Capsize when x leaves (lo, hi).
    pub bounds: (f64, f64),
    /// The top of the bracket [0, v_max] of the critical roll rate.
    pub v_max: f64,
    /// The bisection halvings of the bracket.
    pub bisection_steps: usize,
    /// The fraction q of the largest distances fitted by the GPD.
    pub tail_fraction: f64,
    /// Where the perturbed trajectories of the rare problem start.
    pub start: RareStart,
    /// How the distance d between the record's roll rate and the critical
    /// one is measured.
    pub metric: Metric,
    /// The model of the tail of d above the threshold.
    pub tail: TailModel,
}

/// The least likelihood-ratio p-value of ξ = 0 at which [`Metric::Auto`]
/// keeps the energy metric's exponential tail.
pub const AUTO_P_MIN: f64 = 0.05;

/// The distance d of an upcrossing from capsize, from the record's roll
/// rate v where the rare problem starts and the critical rate v_c ≥ 0:
/// capsize iff d > 0 for either, both increasing in v and decreasing in
/// v_c.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Metric {
    /// Chosen from the data (the default): [`Metric::Energy`] with the
    /// exponential tail where the likelihood-ratio test of ξ = 0 against a
    /// free shape gives p ≥ [`AUTO_P_MIN`], else [`Metric::RollRate`] with
    /// a free GPD (the method as published). An estimate reports the
    /// metric and tail it used in [`SplitTime::options`] and why in
    /// [`SplitTime::auto`]; the tail option must be left at
    /// [`TailModel::Gpd`].
    #[default]
    Auto,
    /// d = v − v_c, the roll-rate surplus (the method as published).
    RollRate,
    /// d = (v·|v| − v_c²)/2, the kinetic-energy surplus per unit inertia
    /// at x_s. For a Gaussian roll process the rate at the upcrossings of
    /// a level is Rayleigh distributed, p(v) ∝ v·e^(−v²/2σ_v²), so v²/2 is
    /// exponential above every level: the tail of d is then a GPD of
    /// shape ξ = 0, where the rate metric's tail has ξ < 0 (lighter than
    /// exponential) and a fitted endpoint that can fall short of d = 0.
    Energy,
}

impl Metric {
    /// d from v and v_c ([`Metric::Auto`] measures as its fallback,
    /// [`Metric::RollRate`]).
    #[inline]
    pub fn distance(self, v: f64, v_c: f64) -> f64 {
        match self {
            Self::RollRate | Self::Auto => v - v_c,
            Self::Energy => 0.5 * (v * v.abs() - v_c * v_c.abs()),
        }
    }

    /// Whether `tail` may go with this metric: [`Metric::Auto`] chooses its
    /// tail itself, so it takes only the default [`TailModel::Gpd`].
    pub fn check_tail(self, tail: TailModel) -> Result<()> {
        if self == Self::Auto && tail != TailModel::Gpd {
            return Err(RollError::InvalidParameter {
                name: "split tail",
                reason: "the automatic split metric chooses the tail itself: give the energy or roll-rate metric with an exponential tail".into(),
            });
        }
        Ok(())
    }

    /// The metrics an estimate measures: both for [`Metric::Auto`] (the
    /// energy one first), else this one.
    fn candidates(self) -> &'static [Metric] {
        match self {
            Self::Auto => &[Self::Energy, Self::RollRate],
            Self::Energy => &[Self::Energy],
            Self::RollRate => &[Self::RollRate],
        }
    }
}

/// What [`Metric::Auto`] chose and why.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AutoChoice {
    /// The likelihood-ratio p-value of ξ = 0 against a free shape for the
    /// energy distances' tail; none when capsize is not rare at x_s (both
    /// metrics then count the same d > 0).
    pub energy_p_value: Option<f64>,
    /// Whether the energy metric with the exponential tail was kept
    /// (p ≥ [`AUTO_P_MIN`], or not rare); else the roll-rate metric with a
    /// free GPD.
    pub energy: bool,
}

/// Where the rare problem's perturbed trajectories start.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RareStart {
    /// At the crossing itself, (x_s, v) at τ_u (off the step grid): the
    /// method as published.
    Crossing,
    /// At the end of the step that crossed, (x_m, v) at τ_m = m·h, on the
    /// record's own step grid: the excitation is only read at multiples of
    /// h/2 (a tabulated or phasor excitation fits), and at v = v_m the
    /// perturbed trajectory is the record's own continuation, bit for bit.
    StepEnd,
}

impl SplitTimeOptions {
    /// Defaults for `model`: bounds between its hilltops, a step of
    /// 2π/40, a transient of 50 and a horizon of 4π (two natural
    /// periods), v_max twice the unforced speed that reaches the upper
    /// bound from x_s (plus 0.5), 30 halvings, the top 10% of d, starting
    /// at the crossing, and the metric and tail chosen from the data
    /// ([`Metric::Auto`]: the energy metric's exponential tail unless the
    /// data reject it, else the roll-rate metric and a free GPD as
    /// published).
    pub fn new(model: &Model, x_s: f64, duration: f64) -> Result<Self> {
        let (lo, hi) = hilltops(model);
        let bounds = (lo.unwrap_or(f64::NEG_INFINITY), hi.unwrap_or(f64::INFINITY));
        let r = &model.restoring;
        let top = if bounds.1.is_finite() { bounds.1 } else { 1.0 };
        let ve = (2.0 * (r.potential(top) - r.potential(x_s)).max(0.0)).sqrt();
        let o = Self {
            x_s,
            step: std::f64::consts::TAU / 40.0,
            transient: 50.0,
            duration,
            horizon: 4.0 * std::f64::consts::PI,
            bounds,
            v_max: 2.0 * ve + 0.5,
            bisection_steps: 30,
            tail_fraction: 0.1,
            start: RareStart::Crossing,
            metric: Metric::default(),
            tail: TailModel::default(),
        };
        o.validate()?;
        Ok(o)
    }

    /// Checks every field.
    pub fn validate(&self) -> Result<()> {
        positive("x_s", self.x_s)?;
        positive("step", self.step)?;
        finite("transient", self.transient)?;
        if self.transient < 0.0 {
            return Err(RollError::InvalidParameter {
                name: "transient",
                reason: format!("must be >= 0, got {}", self.transient),
            });
        }
        positive("duration", self.duration)?;
        positive("horizon", self.horizon)?;
        positive("v_max", self.v_max)?;
        let (lo, hi) = self.bounds;
        if lo.is_nan() || hi.is_nan() || !(lo < 0.0 && self.x_s < hi) {
            return Err(RollError::InvalidParameter {
                name: "bounds",
                reason: format!(
                    "need lo < 0 < x_s < hi, got ({lo}, {hi}) with x_s = {}",
                    self.x_s
                ),
            });
        }
        let steps = (self.transient + self.duration) / self.step;
        if steps > 1e9 || self.horizon / self.step > 1e9 {
            return Err(RollError::InvalidParameter {
                name: "step",
                reason: format!("{steps:e} steps per realisation: too many"),
            });
        }
        if self.bisection_steps == 0 || self.bisection_steps > 200 {
            return Err(RollError::InvalidParameter {
                name: "bisection_steps",
                reason: format!("must be in 1..=200, got {}", self.bisection_steps),
            });
        }
        if !(self.tail_fraction > 0.0 && self.tail_fraction < 1.0) {
            return Err(RollError::InvalidParameter {
                name: "tail_fraction",
                reason: format!("must be in (0, 1), got {}", self.tail_fraction),
            });
        }
        self.metric.check_tail(self.tail)
    }
}

/// One upcrossing of x_s.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Upcrossing {
    /// The realisation.
    pub realisation: usize,
    /// The time τ_u.
    pub tau: f64,
    /// The roll rate v_u = ẋ(τ_u) > 0.
    pub v: f64,
    /// The index m of the end of the step that crossed (τ_m = m·h).
    pub step: usize,
    /// The record's state (x_m, v_m) at τ_m.
    pub step_state: [f64; 2],
}

impl Upcrossing {
    /// The start (origin, first step index, x) of the rare problem's
    /// trajectories and the record's own roll rate there.
    fn start(&self, o: &SplitTimeOptions) -> ((f64, usize, f64), f64) {
        match o.start {
            RareStart::Crossing => ((self.tau, 0, o.x_s), self.v),
            RareStart::StepEnd => ((0.0, self.step, self.step_state[0]), self.step_state[1]),
        }
    }
}

/// The time origin + (i + ½·half)·h of a stage (with origin 0 it is the
/// record's own grid, the same expression bit for bit).
#[inline]
fn at(origin: f64, i: usize, half: bool, h: f64) -> f64 {
    origin + (i as f64 + if half { 0.5 } else { 0.0 }) * h
}

/// The non-rare problem: upcrossings, exposure and the capsizes seen.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NonRare {
    /// Every upcrossing after the transient, realisation by realisation.
    pub upcrossings: Vec<Upcrossing>,
    /// The exposure T (τ): time at risk after the transient, summed.
    pub exposure: f64,
    /// (realisation, τ) of each capsize after the transient (brute force).
    pub capsizes: Vec<(usize, f64)>,
    /// Realisations that capsized during the transient (no exposure).
    pub transient_capsizes: usize,
}

/// A split-time estimate.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SplitTime {
    /// The settings.
    pub options: SplitTimeOptions,
    /// The realisations run.
    pub realisations: usize,
    /// N_up.
    pub upcrossings: usize,
    /// T (τ).
    pub exposure: f64,
    /// ν = N_up/T per unit τ.
    pub upcrossing_rate: f64,
    /// The metric and tail used are those of `options` ([`Metric::Auto`]
    /// resolved); what the automatic choice saw, if it was made.
    pub auto: Option<AutoChoice>,
    /// The distances d ([`Metric::distance`]), in the order of the
    /// upcrossings: to the full `bisection_steps` for those that can rank
    /// among the n_u + 1 largest, to v_max/2^8 for the rest (which only
    /// count).
    pub distances: Vec<f64>,
    /// The capsizes seen in the non-rare runs (brute force, same records).
    pub observed_capsizes: usize,
    /// The extrapolation: the tail fit, P(capsize | upcrossing) and the
    /// rate λ = ν·P per unit τ with their intervals.
    #[serde(flatten)]
    pub tail: TailRate,
}

impl SplitTime {
    /// λ and its interval per hour for a natural frequency ω0 (rad/s).
    pub fn rate_per_hour(&self, omega0: f64) -> Result<(f64, (f64, f64))> {
        positive("omega0", omega0)?;
        let k = omega0 * 3600.0;
        Ok((
            self.tail.rate * k,
            (self.tail.rate_interval.0 * k, self.tail.rate_interval.1 * k),
        ))
    }
}

/// ẋ, ẍ of ẍ + D(ẋ) + R(x) = B + f.
#[inline]
fn rhs(model: &Model, f: f64, [x, v]: [f64; 2]) -> [f64; 2] {
    [
        v,
        model.bias + f - model.damping.eval(v) - model.restoring.eval(x),
    ]
}

/// One classical RK4 step from (τ, y) with the stage forcings f(τ), f(τ + h/2),
/// f(τ + h); returns the new state.
#[inline]
fn rk4(model: &Model, h: f64, (f0, fh, f1): (f64, f64, f64), y: [f64; 2]) -> [f64; 2] {
    let add = |y: [f64; 2], k: [f64; 2], s: f64| [y[0] + s * k[0], y[1] + s * k[1]];
    let k1 = rhs(model, f0, y);
    let k2 = rhs(model, fh, add(y, k1, 0.5 * h));
    let k3 = rhs(model, fh, add(y, k2, 0.5 * h));
    let k4 = rhs(model, f1, add(y, k3, h));
    [
        y[0] + h / 6.0 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0]),
        y[1] + h / 6.0 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1]),
    ]
}

/// The cubic Hermite interpolant on s ∈ [0, 1] of values p0, p1 and
/// derivatives (per unit s) m0, m1.
#[inline]
fn hermite(p0: f64, m0: f64, p1: f64, m1: f64, s: f64) -> f64 {
    let s2 = s * s;
    let s3 = s2 * s;
    (2.0 * s3 - 3.0 * s2 + 1.0) * p0
        + (s3 - 2.0 * s2 + s) * m0
        + (-2.0 * s3 + 3.0 * s2) * p1
        + (s3 - s2) * m1
}

/// The non-rare run of one realisation.
fn run_one<E: Excitation + ?Sized>(
    model: &Model,
    exc: &E,
    o: &SplitTimeOptions,
    index: usize,
) -> Result<(Vec<Upcrossing>, f64, Option<f64>, bool)> {
    let h = o.step;
    let total = o.transient + o.duration;
    let n = (total / h).ceil() as usize;
    let mut y = [0.0, 0.0];
    let mut f_prev = exc.eval(at(0.0, 0, false, h));
    let mut a_prev = rhs(model, f_prev, y)[1];
    let mut ups = Vec::new();
    for k in 0..n {
        let t0 = at(0.0, k, false, h);
        let fh = exc.eval(at(0.0, k, true, h));
        let f1 = exc.eval(at(0.0, k + 1, false, h));
        let y1 = rk4(model, h, (f_prev, fh, f1), y);
        if !(y1[0].is_finite() && y1[1].is_finite()) {
            return Err(RollError::NonFinite { tau: t0 + h });
        }
        let a1 = rhs(model, f1, y1)[1];
        if y[0] < o.x_s && y1[0] >= o.x_s {
            let g = |s: f64| hermite(y[0], h * y[1], y1[0], h * y1[1], s) - o.x_s;
            let s = bisect_root(g, 0.0, 1.0);
            let tau = t0 + s * h;
            if tau > o.transient {
                ups.push(Upcrossing {
                    realisation: index,
                    tau,
                    v: hermite(y[1], h * a_prev, y1[1], h * a1, s),
                    step: k + 1,
                    step_state: y1,
                });
            }
        }
        if !(y1[0] > o.bounds.0 && y1[0] < o.bounds.1) {
            let tau = t0 + h;
            return Ok(if tau > o.transient {
                (ups, tau - o.transient, Some(tau), false)
            } else {
                (ups, 0.0, None, true)
            });
        }
        (y, f_prev, a_prev) = (y1, f1, a1);
    }
    Ok((ups, n as f64 * h - o.transient, None, false))
}

/// The non-rare problem over `realisations` excitations, `excitation(i)`
/// giving realisation i (run in parallel, collected in order).
pub fn non_rare<E: Excitation>(
    model: &Model,
    excitation: impl Fn(usize) -> E + Sync,
    realisations: usize,
    options: &SplitTimeOptions,
) -> Result<NonRare> {
    options.validate()?;
    let runs = (0..realisations)
        .into_par_iter()
        .map(|i| run_one(model, &excitation(i), options, i))
        .collect::<Result<Vec<_>>>()?;
    let mut out = NonRare {
        upcrossings: Vec::new(),
        exposure: 0.0,
        capsizes: Vec::new(),
        transient_capsizes: 0,
    };
    for (i, (ups, t, cap, early)) in runs.into_iter().enumerate() {
        out.upcrossings.extend(ups);
        out.exposure += t;
        if let Some(tau) = cap {
            out.capsizes.push((i, tau));
        }
        out.transient_capsizes += usize::from(early);
    }
    Ok(out)
}

/// Whether the trajectory from (x0, v) at origin + i0·h capsizes before
/// it falls back below x_s, within the horizon (an error on a non-finite
/// state).
fn capsizes<E: Excitation + ?Sized>(
    model: &Model,
    exc: &E,
    o: &SplitTimeOptions,
    (origin, i0, x0): (f64, usize, f64),
    v: f64,
) -> Result<bool> {
    let h = o.step;
    let n = (o.horizon / h).ceil() as usize;
    let mut y = [x0, v];
    let mut f0 = exc.eval(at(origin, i0, false, h));
    for k in i0..i0 + n {
        let f1 = exc.eval(at(origin, k + 1, false, h));
        y = rk4(model, h, (f0, exc.eval(at(origin, k, true, h)), f1), y);
        if y[0].is_nan() || y[1].is_nan() {
            return Err(RollError::NonFinite {
                tau: at(origin, k + 1, false, h),
            });
        }
        if !(y[0] > o.bounds.0 && y[0] < o.bounds.1) {
            return Ok(true);
        }
        if y[0] < o.x_s {
            return Ok(false);
        }
        f0 = f1;
    }
    Ok(false)
}

/// The first bracket of v_c: [0, v_max], or a single end when the whole
/// bracket capsizes ([0, 0]) or none of it does ([v_max, v_max]).
fn initial_bracket<E: Excitation + ?Sized>(
    model: &Model,
    exc: &E,
    o: &SplitTimeOptions,
    start: (f64, usize, f64),
) -> Result<(f64, f64)> {
    Ok(if capsizes(model, exc, o, start, 0.0)? {
        (0.0, 0.0)
    } else if !capsizes(model, exc, o, start, o.v_max)? {
        (o.v_max, o.v_max)
    } else {
        (0.0, o.v_max)
    })
}

/// `halvings` more bisection steps of a bracket (a: no capsize, b:
/// capsize) of v_c; a degenerate bracket stays as it is.
fn refine_bracket<E: Excitation + ?Sized>(
    model: &Model,
    exc: &E,
    o: &SplitTimeOptions,
    start: (f64, usize, f64),
    (a, b): (f64, f64),
    halvings: usize,
) -> Result<(f64, f64)> {
    let mut failed = None;
    let br = bisect(
        |v| match capsizes(model, exc, o, start, v) {
            Ok(c) => !c,
            Err(e) => {
                failed = Some(e);
                true
            }
        },
        a,
        b,
        halvings,
    );
    match failed {
        Some(e) => Err(e),
        None => Ok(br),
    }
}

/// The critical roll rate v_c at an upcrossing (at its crossing or at the
/// end of its step, as `options.start` says), in the realisation's
/// excitation `exc`: the midpoint of the bracket after `bisection_steps`
/// halvings of [0, v_max] (clamped to an end when the whole bracket
/// capsizes or none of it does). The distance is then
/// [`distance`]`(up, options, v_c)`.
pub fn critical_rate<E: Excitation + ?Sized>(
    model: &Model,
    exc: &E,
    options: &SplitTimeOptions,
    up: &Upcrossing,
) -> Result<f64> {
    let (start, _) = up.start(options);
    let br = initial_bracket(model, exc, options, start)?;
    let (a, b) = refine_bracket(model, exc, options, start, br, options.bisection_steps)?;
    Ok(0.5 * (a + b))
}

/// The distance d ([`Metric::distance`] of `metric`) from v, the record's
/// roll rate where the rare problem starts (v_u at the crossing, v_m at the
/// step end), and v_c.
pub fn distance(up: &Upcrossing, options: &SplitTimeOptions, metric: Metric, v_c: f64) -> f64 {
    metric.distance(up.start(options).1, v_c)
}

/// The halvings of the first, coarse pass of the rare problem.
const COARSE_HALVINGS: usize = 8;

/// The split-time estimate: the non-rare problem, the rare problem at each
/// upcrossing, the GPD extrapolation and the combined interval.
pub fn split_time<E: Excitation>(
    model: &Model,
    excitation: impl Fn(usize) -> E + Sync,
    realisations: usize,
    options: &SplitTimeOptions,
) -> Result<SplitTime> {
    let nr = non_rare(model, &excitation, realisations, options)?;
    estimate(model, excitation, realisations, options, &nr)
}

/// The rare problem and the estimate from a finished non-rare run `nr` of
/// the same excitations (so a run can be reused for several tail choices).
pub fn estimate<E: Excitation>(
    model: &Model,
    excitation: impl Fn(usize) -> E + Sync,
    realisations: usize,
    options: &SplitTimeOptions,
    nr: &NonRare,
) -> Result<SplitTime> {
    options.validate()?;
    let n_up = nr.upcrossings.len();
    if n_up < 10 * super::evt::MIN_EXCEEDANCES || nr.exposure.is_nan() || nr.exposure <= 0.0 {
        return Err(RollError::InvalidParameter {
            name: "realisations",
            reason: format!(
                "{n_up} upcrossings of x_s = {} in an exposure of {}: need at least {} (lower x_s or simulate longer)",
                options.x_s,
                nr.exposure,
                10 * super::evt::MIN_EXCEEDANCES
            ),
        });
    }
    // The rare problem in two passes: every v_c to v_max/2^8, then only the
    // upcrossings that can be among the n_u + 1 largest d to the full
    // `bisection_steps` (the same bisection continued, so those d are
    // exactly what [`critical_rate`] gives).
    let o = options;
    let coarse = o.bisection_steps.min(COARSE_HALVINGS);
    let mut brackets = nr
        .upcrossings
        .par_iter()
        .map(|u| {
            let exc = excitation(u.realisation);
            let (start, _) = u.start(o);
            let br = initial_bracket(model, &exc, o, start)?;
            refine_bracket(model, &exc, o, start, br, coarse)
        })
        .collect::<Result<Vec<_>>>()?;
    let n_u = ((o.tail_fraction * n_up as f64).round() as usize).clamp(1, n_up - 1);
    // Per metric measured: at least n_u + 1 distances are ≥ its cut, so no
    // d below it ranks higher.
    let metrics = o.metric.candidates();
    let cuts: Vec<f64> = metrics
        .iter()
        .map(|&m| {
            let mut lower: Vec<f64> = nr
                .upcrossings
                .iter()
                .zip(&brackets)
                .map(|(u, br)| distance(u, o, m, br.1))
                .collect();
            lower.sort_by(|a, b| b.total_cmp(a));
            lower[n_u]
        })
        .collect();
    let refined = nr
        .upcrossings
        .par_iter()
        .zip(brackets.par_iter())
        .map(|(u, &br)| {
            let ranks = metrics
                .iter()
                .zip(&cuts)
                .any(|(&m, &cut)| distance(u, o, m, br.0) >= cut);
            if ranks {
                let exc = excitation(u.realisation);
                let (start, _) = u.start(o);
                refine_bracket(model, &exc, o, start, br, o.bisection_steps - coarse)
            } else {
                Ok(br)
            }
        })
        .collect::<Result<Vec<_>>>()?;
    brackets = refined;
    let distances_of = |m: Metric| -> Vec<f64> {
        nr.upcrossings
            .iter()
            .zip(&brackets)
            .map(|(u, br)| distance(u, o, m, 0.5 * (br.0 + br.1)))
            .collect()
    };
    let fit = |m: Metric, t: TailModel| -> Result<(Vec<f64>, TailRate)> {
        let d = distances_of(m);
        let tail = tail_rate(&d, nr.exposure, o.tail_fraction, t)?;
        Ok((d, tail))
    };
    let mut used = *options;
    let (distances, tail, auto) = if o.metric == Metric::Auto {
        let (d, tail) = fit(Metric::Energy, TailModel::Exponential)?;
        let p = tail.exponential_p_value;
        let energy = p.is_none_or(|p| p >= AUTO_P_MIN);
        let choice = Some(AutoChoice {
            energy_p_value: p,
            energy,
        });
        if energy {
            (used.metric, used.tail) = (Metric::Energy, TailModel::Exponential);
            (d, tail, choice)
        } else {
            (used.metric, used.tail) = (Metric::RollRate, TailModel::Gpd);
            let (d, tail) = fit(Metric::RollRate, TailModel::Gpd)?;
            (d, tail, choice)
        }
    } else {
        let (d, tail) = fit(o.metric, o.tail)?;
        (d, tail, None)
    };
    let nu = n_up as f64 / nr.exposure;
    Ok(SplitTime {
        options: used,
        realisations,
        upcrossings: n_up,
        exposure: nr.exposure,
        upcrossing_rate: nu,
        auto,
        distances,
        observed_capsizes: nr.capsizes.len(),
        tail,
    })
}

#[cfg(test)]
mod tests;
