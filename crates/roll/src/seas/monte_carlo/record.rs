//! What a run records: one [`RealisationRecord`] per realisation, and the
//! run's outcome ([`MonteCarloResult`]).

use super::super::stats::{Estimate, RateEstimate};
use serde::{Deserialize, Serialize};

/// Which side a realisation capsized to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    /// Past x_cap+.
    Positive,
    /// Past x_cap− (or a non-finite state).
    Negative,
}

/// What one realisation did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RealisationRecord {
    /// The realisation index.
    pub index: u64,
    /// Capsize: (time τ after the transient, side), if any.
    pub capsize: Option<(f64, Side)>,
    /// Whether it capsized within the transient (then it has no exposure).
    pub capsized_in_transient: bool,
    /// The exposure τ after the transient: to the capsize, or the whole.
    pub exposure: f64,
    /// Steps sampled (after the transient, before any capsize).
    pub samples: u64,
    /// Σ x over the samples.
    pub sum_x: f64,
    /// Σ x² over the samples.
    pub sum_x2: f64,
    /// Upcrossings of each level.
    pub upcrossings: Vec<u64>,
    /// The roll maxima per bin (below and above the range: clamped into the
    /// first and last bin).
    pub maxima: Vec<u64>,
    /// The largest |x − x_e| over the exposure.
    pub max_abs: f64,
    /// The state at the end (after the last step, or just past the bound).
    pub end: [f64; 2],
}

/// Upcrossings of one level.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LevelCrossings {
    /// The level a (x).
    pub level: f64,
    /// The rate per unit τ with the Poisson interval.
    pub rate: RateEstimate,
    /// The rate per unit τ with the between-realisation interval.
    pub rate_between: Estimate,
}

/// The outcome of a Monte Carlo run (over the realisations that finished).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MonteCarloResult {
    /// The realisations finished.
    pub realisations: usize,
    /// Whether the run was cancelled before all were done.
    pub cancelled: bool,
    /// The step h (τ).
    pub step: f64,
    /// The capsize bounds used.
    pub bounds: (f64, f64),
    /// The equilibrium x_e.
    pub x_e: f64,
    /// The band and components of the realisations.
    pub band: (f64, f64),
    /// Components per realisation.
    pub components: usize,
    /// The repeat period 2π/ΔΩ (τ); with the FFT synthesis the record's
    /// exact period M·h/2 (at least the simulated time).
    pub repeat_period: f64,
    /// The transient per realisation (τ).
    pub transient: f64,
    /// Capsizes after the transient, over the total exposure (τ).
    pub capsize: RateEstimate,
    /// The same per hour, when ω0 is given.
    pub capsize_per_hour: Option<RateEstimate>,
    /// Realisations that capsized within the transient (not counted).
    pub transient_capsizes: usize,
    /// The capsizes: (realisation, time τ after its transient, side).
    pub times_to_capsize: Vec<(u64, f64, Side)>,
    /// The mean of x with its between-realisation interval.
    pub mean: Estimate,
    /// The variance of x (about the pooled mean) with its
    /// between-realisation interval.
    pub variance: Estimate,
    /// Upcrossings per level.
    pub upcrossings: Vec<LevelCrossings>,
    /// The edges of the maxima histogram (bins + 1).
    pub maxima_edges: Vec<f64>,
    /// The roll maxima per bin (per cycle between upcrossings of x_e).
    pub maxima_counts: Vec<u64>,
    /// Every realisation's record, in index order.
    pub records: Vec<RealisationRecord>,
}

impl MonteCarloResult {
    /// P(capsize within `t` units of τ) = 1 − exp(−λt), with its interval.
    pub fn capsize_probability(&self, t: f64) -> (Option<f64>, f64, f64) {
        self.capsize.probability_within(t)
    }
}
