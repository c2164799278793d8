//! Brute-force Monte Carlo of the scaled roll equation
//! ẍ + D(ẋ) + R(x) = B + F(τ) in irregular seas: many realisations of
//! F(τ) advanced together in SIMD lanes.
//!
//! - **Integration**: fixed-step classical RK4 with h = 2π/n (n steps per
//!   natural period, 40 by default), the same lane step as the basins
//!   ([`crate::batch`]); each lane is one realisation with its own
//!   excitation: an FFT record by default, or rotating phasors
//!   ([`super::synthesis`], [`super::realisation`]). The lanes advance in
//!   chunks of 256 steps (512 half steps, when the phasors are recomputed
//!   exactly); a lane
//!   that capsizes or ends idles until the chunk ends and is then refilled
//!   with the next realisation of its batch. A lane's arithmetic depends only
//!   on its realisation, never on its lane, batch or thread: results are
//!   bitwise the same whatever the thread count or batch size (tested).
//! - **Capsize**: x leaves (x_cap−, x_cap+): the model's bounds
//!   ([`crate::basin::Well::capsize_bounds`], half as far again beyond the
//!   saddles as they lie from the equilibrium, as for the basins; ±1e6 on a
//!   side without a saddle) or the user's.
//! - **Start**: at rest at the equilibrium x_e, or at the linear stationary
//!   state of the realisation ([`Realisation::linear_state`], with
//!   stiffness R'(x_e) and damping D'(0)); then a transient (20 natural
//!   periods by default) is discarded: nothing is counted in it, and a
//!   realisation that capsizes within it is reported apart
//!   (`transient_capsizes`), with no exposure.
//! - **Statistics** over the exposure (after the transient, sampled at the
//!   end of every step): capsize count, exposure and rate with its exact
//!   Poisson interval ([`RateEstimate`]); the times to capsize; the mean and
//!   variance of x; for each level a the upcrossings (x_prev < a ≤ x) and
//!   their rate, with both the Poisson interval and the between-realisation
//!   interval ([`Estimate`]); the roll maxima, one per cycle between
//!   successive upcrossings of x_e (the largest x in it), as a histogram;
//!   the largest |x − x_e| of each realisation. Crossings are detected
//!   between samples one step apart, so an excursion above a that starts
//!   and ends within one step is missed: against 160 steps per period, the
//!   rate of a = σ is about 1% low at 40 steps for a broadband response
//!   (an ITTC-derived forcing, `crates/roll/tests/roll/seas_linear.rs`), less for narrower
//!   ones and lower levels.
//! - **Time**: τ = ω0·t. With ω0 (rad/s) given, exposure and rates are also
//!   reported in hours (1 h = 3600·ω0 units of τ).

mod lanes;
mod options;
mod record;
mod summary;

pub use options::{MonteCarloOptions, Start};
pub use record::{LevelCrossings, MonteCarloResult, RealisationRecord, Side};

use super::forcing::ForcingSpectrum;
use super::realisation::RECOMPUTE_HALF_STEPS;
use crate::error::{Result, RollError};
use crate::model::Model;
use lanes::Ctx;
use std::sync::atomic::AtomicBool;
use summary::summarise;

/// Lanes per kernel.
pub const MC_LANES: usize = 8;

/// Steps per chunk: the phasors are recomputed at every chunk start.
pub(super) const CHUNK_STEPS: u64 = RECOMPUTE_HALF_STEPS / 2;

/// The most steps one realisation may take (transient + exposure).
pub const MAX_STEPS_PER_REALISATION: u64 = 1 << 40;

/// The most realisations one run may hold (split larger runs with
/// [`MonteCarloOptions::first`]).
pub const MAX_REALISATIONS: usize = 10_000_000;

/// The memory the per-realisation records of one run may take.
pub const MEMORY_BUDGET_BYTES: usize = 2 << 30;

/// Checks that the model carries no regular forcing of its own.
pub(super) fn check_unforced(model: &Model) -> Result<()> {
    if model.forcing.f != 0.0 {
        return Err(RollError::InvalidParameter {
            name: "forcing F",
            reason: format!(
                "the model's regular forcing must be 0 in a sea (the sea is the forcing), got F = {}",
                model.forcing.f
            ),
        });
    }
    Ok(())
}

/// Progress: called with (realisations done, total) after each batch.
pub type Progress<'a> = &'a (dyn Fn(usize, usize) + Sync);

/// Runs the Monte Carlo of `model` (whose own forcing F must be 0) in the
/// sea `spectrum`. `cancel`, when set, stops the run at the next chunk of
/// steps: the result then covers the realisations that finished.
pub fn run(
    model: &Model,
    spectrum: &ForcingSpectrum,
    opts: &MonteCarloOptions,
    cancel: Option<&AtomicBool>,
    progress: Option<Progress<'_>>,
) -> Result<MonteCarloResult> {
    opts.validate()?;
    let ctx = Ctx::new(model, spectrum, opts, cancel)?;
    let records = ctx.records(progress)?;
    let cancelled = records.len() < opts.realisations;
    summarise(&ctx, records, cancelled)
}

/// The records of realisations `opts.first .. opts.first + opts.realisations`
/// (one part of a run, at least one realisation), in index order: each is
/// bitwise the record [`run`] makes of it in any split, so that a run cut
/// into parts (on other threads, processes or machines) and summarised by
/// [`from_records`] is bitwise the run in one piece. A cancel returns the
/// records finished.
pub fn records(
    model: &Model,
    spectrum: &ForcingSpectrum,
    opts: &MonteCarloOptions,
    cancel: Option<&AtomicBool>,
    progress: Option<Progress<'_>>,
) -> Result<Vec<RealisationRecord>> {
    opts.validate_part()?;
    Ctx::new(model, spectrum, opts, cancel)?.records(progress)
}

/// The result of the run `opts` from the records of its parts (from
/// [`records`], in any order and split): they must be exactly the
/// realisations `opts.first .. opts.first + opts.realisations`, each once.
pub fn from_records(
    model: &Model,
    spectrum: &ForcingSpectrum,
    opts: &MonteCarloOptions,
    mut records: Vec<RealisationRecord>,
) -> Result<MonteCarloResult> {
    opts.validate()?;
    let ctx = Ctx::new(model, spectrum, opts, None)?;
    records.sort_by_key(|r| r.index);
    let expected = opts.first..opts.first + opts.realisations as u64;
    let complete = records.len() == opts.realisations
        && records
            .iter()
            .zip(expected.clone())
            .all(|(r, i)| r.index == i);
    let shape = opts.levels.len();
    if !complete
        || records
            .iter()
            .any(|r| r.upcrossings.len() != shape || r.maxima.len() != opts.maxima_bins)
    {
        return Err(RollError::InvalidParameter {
            name: "records",
            reason: format!(
                "need one record of these options for each realisation {}..{}, got {} records",
                expected.start,
                expected.end,
                records.len()
            ),
        });
    }
    summarise(&ctx, records, false)
}

pub use super::trajectory::{Trajectory, trajectory, trajectory_synthesised};
