//! The settings of a Monte Carlo run ([`MonteCarloOptions`]) and how each
//! realisation starts ([`Start`]).

use super::super::realisation::RealisationOptions;
use super::super::synthesis::Synthesis;
use super::{MAX_REALISATIONS, MAX_STEPS_PER_REALISATION, MEMORY_BUDGET_BYTES};
use crate::error::{Result, RollError, finite, positive};
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// How each realisation starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Start {
    /// At rest at the equilibrium x_e.
    #[default]
    Rest,
    /// At the realisation's linear stationary state at τ = 0.
    LinearStationary,
}

/// The settings of a Monte Carlo run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MonteCarloOptions {
    /// How the realisations are drawn (N, band, amplitudes, seed).
    pub realisation: RealisationOptions,
    /// The number of realisations.
    pub realisations: usize,
    /// The index of the first realisation (a run split in parts takes
    /// consecutive ranges; realisation i is the same in every split).
    pub first: u64,
    /// RK4 steps per natural period 2π (h = 2π/n); ≥ 8.
    pub steps_per_period: usize,
    /// The transient discarded at the start, in natural periods (≥ 0).
    pub transient_periods: f64,
    /// The exposure of each realisation after the transient, in natural
    /// periods (> 0).
    pub exposure_periods: f64,
    /// The initial state.
    pub start: Start,
    /// Capsize bounds (x_cap−, x_cap+); `None` takes the model's.
    pub bounds: Option<(f64, f64)>,
    /// The levels a (in x) whose upcrossings are counted.
    pub levels: Vec<f64>,
    /// The roll-maxima histogram: `bins` equal bins over [lo, hi) in x.
    pub maxima_range: (f64, f64),
    /// The number of bins of the maxima histogram.
    pub maxima_bins: usize,
    /// Realisations per parallel work item.
    pub batch: usize,
    /// The natural frequency ω0 (rad/s) for the conversion to hours.
    pub omega0_rad_s: Option<f64>,
    /// How each realisation's excitation is evaluated: an FFT record on the
    /// half-step grid (the default; [`super::super::synthesis`]: frequencies
    /// rounded to the record's grid, several times faster) or rotating
    /// phasors (exact).
    #[serde(default)]
    pub synthesis: Synthesis,
}

impl MonteCarloOptions {
    /// Defaults: 40 steps per period, 20 periods of transient, start at
    /// rest, the model's bounds, no levels, maxima over [0, 1.5) in 60
    /// bins, batches of 32, FFT synthesis.
    pub fn new(
        realisation: RealisationOptions,
        realisations: usize,
        exposure_periods: f64,
    ) -> Self {
        Self {
            realisation,
            realisations,
            first: 0,
            steps_per_period: 40,
            transient_periods: 20.0,
            exposure_periods,
            start: Start::Rest,
            bounds: None,
            levels: Vec::new(),
            maxima_range: (0.0, 1.5),
            maxima_bins: 60,
            batch: 32,
            omega0_rad_s: None,
            synthesis: Synthesis::Fft,
        }
    }

    /// Checks every setting.
    pub fn validate(&self) -> Result<()> {
        if self.realisations < 2 {
            return Err(RollError::InvalidParameter {
                name: "realisations",
                reason: format!(
                    "must be >= 2 (the intervals come from the spread between realisations), got {}",
                    self.realisations
                ),
            });
        }
        self.validate_part()
    }

    /// Checks every setting but the number of realisations (≥ 1 here): the
    /// check of a part of a run ([`records`]), whose summary
    /// ([`from_records`]) is over the whole.
    pub fn validate_part(&self) -> Result<()> {
        self.realisation.validate()?;
        if self.realisations == 0 {
            return Err(RollError::InvalidParameter {
                name: "realisations",
                reason: "must be >= 1".into(),
            });
        }
        if self.steps_per_period < 8 || self.steps_per_period > 100_000 {
            return Err(RollError::InvalidParameter {
                name: "steps per period",
                reason: format!("must be in 8..=100000, got {}", self.steps_per_period),
            });
        }
        crate::error::non_negative("transient (natural periods)", self.transient_periods)?;
        positive("exposure (natural periods)", self.exposure_periods)?;
        let steps = (self.transient_periods + self.exposure_periods) * self.steps_per_period as f64;
        if steps > MAX_STEPS_PER_REALISATION as f64 {
            return Err(RollError::InvalidParameter {
                name: "exposure (natural periods)",
                reason: format!("{steps:e} steps per realisation exceed 2^40"),
            });
        }
        if let Some((lo, hi)) = self.bounds
            && (lo.is_nan() || hi.is_nan() || lo >= hi)
        {
            return Err(RollError::InvalidParameter {
                name: "capsize bounds",
                reason: format!("need x_cap- < x_cap+, got ({lo}, {hi})"),
            });
        }
        for &a in &self.levels {
            finite("upcrossing level", a)?;
        }
        if self.levels.len() > 1000 {
            return Err(RollError::InvalidParameter {
                name: "upcrossing levels",
                reason: format!("at most 1000, got {}", self.levels.len()),
            });
        }
        finite("maxima range", self.maxima_range.0)?;
        finite("maxima range", self.maxima_range.1)?;
        if self.maxima_range.1 <= self.maxima_range.0
            || self.maxima_bins == 0
            || self.maxima_bins > 100_000
        {
            return Err(RollError::InvalidParameter {
                name: "maxima histogram",
                reason: format!(
                    "need lo < hi and 1..=100000 bins, got [{}, {}) in {}",
                    self.maxima_range.0, self.maxima_range.1, self.maxima_bins
                ),
            });
        }
        let record_bytes = 160 + 8 * (self.levels.len() + self.maxima_bins);
        if self.realisations > MAX_REALISATIONS
            || self.realisations.saturating_mul(record_bytes) > MEMORY_BUDGET_BYTES
        {
            return Err(RollError::InvalidParameter {
                name: "realisations",
                reason: format!(
                    "{} realisations of {record_bytes} bytes each exceed the memory budget ({} realisations, {} GiB of records): split the run (realisations are independent)",
                    self.realisations,
                    MAX_REALISATIONS,
                    MEMORY_BUDGET_BYTES >> 30
                ),
            });
        }
        if self.batch == 0 {
            return Err(RollError::InvalidParameter {
                name: "batch",
                reason: "must be >= 1".into(),
            });
        }
        if let Some(w) = self.omega0_rad_s {
            positive("omega0 (rad/s)", w)?;
        }
        Ok(())
    }

    /// The step h = 2π/n.
    pub fn step(&self) -> f64 {
        TAU / self.steps_per_period as f64
    }

    pub(super) fn transient_steps(&self) -> u64 {
        (self.transient_periods * self.steps_per_period as f64).round() as u64
    }

    pub(super) fn exposure_steps(&self) -> u64 {
        ((self.exposure_periods * self.steps_per_period as f64).round() as u64).max(1)
    }
}
