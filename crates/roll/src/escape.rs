//! The steady-state escape boundary by simulation: at each Ω, the attractor
//! followed from rest as F is raised step by step, until the motion leaves
//! the well.
//!
//! At each Ω the roll starts from rest at the upright equilibrium with
//! F = `f_start`. At each F the motion is integrated (DOPRI5) for
//! `transient_periods` forcing periods, which are discarded, and then for
//! `sample_periods` more, on which the stroboscopic (Poincaré) section at
//! phase Ωτ = 0 mod 2π and the turning points ẋ = 0 are recorded. The next
//! F starts from the last section point, so the attractor reached from rest
//! is followed. Escape is the capsize event of the basin computations: x
//! leaves the well's bounds x_s + ½(x_s − x_e) ([`Well::capsize_bounds`]).
//!
//! The escape F is then refined by bisection between the last bounded F and
//! the first escaping one, each trial starting from the bounded attractor of
//! the bracket's lower end (which moves up with each bounded trial).
//!
//! Along the way the path records each step's amplitude and section period
//! (1, 2, … up to 8, or none: chaos or a long transient) and marks:
//! - a jump to another bounded attractor: the amplitude departs from its
//!   linear extrapolation from the two steps before by more than
//!   `jump_tol`, with no change of period (e.g. the jump up to the resonant
//!   branch at a fold);
//! - a period change of the section (period doubling 1 → 2 at a flip, the
//!   onset of chaos), recorded at the first F showing it.
//!
//! The computation at each Ω is sequential; Ω values run in parallel with
//! results in grid order, so the output does not depend on the thread count.

use crate::basin::Well;
use crate::error::{Result, RollError, non_negative, positive};
use crate::events::{Direction, Event};
use crate::integrate::{StepperOptions, Tolerances};
use crate::model::Model;
use crate::solve::{Progress, Sampling, SolveOptions, Solver, StopReason, solve};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// The largest section period looked for.
const MAX_PERIOD: usize = 8;

/// Options of [`simulated_escape`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EscapeOptions {
    /// The first F (from rest).
    pub f_start: f64,
    /// The step dF (> 0).
    pub f_step: f64,
    /// The largest F tried.
    pub f_max: f64,
    /// Forcing periods discarded at each F.
    pub transient_periods: usize,
    /// Forcing periods sampled after the transient.
    pub sample_periods: usize,
    /// The bisection stops when the bracket of the escape F is this narrow.
    pub refine_tol: f64,
    /// The amplitude departure (in x) from the extrapolated path that counts
    /// as a jump to another attractor.
    pub jump_tol: f64,
    /// The max-norm distance under which section points repeat.
    pub period_tol: f64,
    /// Relative integration tolerance.
    pub rtol: f64,
    /// Absolute integration tolerance.
    pub atol: f64,
}

impl Default for EscapeOptions {
    fn default() -> Self {
        Self {
            f_start: 0.0,
            f_step: 0.002,
            f_max: 1.0,
            transient_periods: 100,
            sample_periods: 16,
            refine_tol: 1e-4,
            jump_tol: 0.05,
            period_tol: 1e-5,
            rtol: 1e-8,
            atol: 1e-10,
        }
    }
}

impl EscapeOptions {
    /// Checks the options.
    pub fn validate(&self) -> Result<()> {
        non_negative("f_start", self.f_start)?;
        positive("f_step", self.f_step)?;
        positive("f_max", self.f_max)?;
        if self.f_max < self.f_start {
            return Err(RollError::InvalidParameter {
                name: "f_max",
                reason: format!("must be >= f_start = {}, got {}", self.f_start, self.f_max),
            });
        }
        if (self.f_max - self.f_start) / self.f_step > 1e6 {
            return Err(RollError::InvalidParameter {
                name: "f_step",
                reason: format!(
                    "{} steps from f_start to f_max: too many (at most 1e6)",
                    ((self.f_max - self.f_start) / self.f_step).ceil()
                ),
            });
        }
        if self.sample_periods < 2 * MAX_PERIOD || self.sample_periods > 100_000 {
            return Err(RollError::InvalidParameter {
                name: "sample_periods",
                reason: format!(
                    "must be in {}..=100000 (twice the largest period detected), got {}",
                    2 * MAX_PERIOD,
                    self.sample_periods
                ),
            });
        }
        if self.transient_periods > 1_000_000 {
            return Err(RollError::InvalidParameter {
                name: "transient_periods",
                reason: format!("must be <= 1e6, got {}", self.transient_periods),
            });
        }
        positive("refine_tol", self.refine_tol)?;
        positive("jump_tol", self.jump_tol)?;
        positive("period_tol", self.period_tol)?;
        Tolerances::new(self.rtol, self.atol)?;
        Ok(())
    }
}

/// The attractor at one F of the path.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EscapePoint {
    /// F.
    pub f: f64,
    /// The largest x over the sampled periods.
    pub x_max: f64,
    /// The smallest x over the sampled periods.
    pub x_min: f64,
    /// max |x| over the sampled periods.
    pub amplitude: f64,
    /// The period of the section (in forcing periods), if it repeats with
    /// a period ≤ 8 within `period_tol`.
    pub period: Option<usize>,
}

/// What changed between two steps of the path.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum JumpKind {
    /// The amplitude jumped: another bounded attractor (same period).
    Attractor,
    /// The section's period changed (e.g. 1 → 2 at a flip, or a periodic
    /// orbit gave way to chaos).
    Period,
}

/// A jump of the followed attractor between F steps.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AttractorJump {
    /// What changed.
    pub kind: JumpKind,
    /// The last F before the jump.
    pub f_before: f64,
    /// The first F after it.
    pub f_after: f64,
    /// The amplitude before.
    pub amplitude_before: f64,
    /// The amplitude after.
    pub amplitude_after: f64,
    /// The section period before.
    pub period_before: Option<usize>,
    /// The section period after.
    pub period_after: Option<usize>,
}

/// The simulated boundary at one Ω.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SimulatedEscapePoint {
    /// Ω.
    pub omega: f64,
    /// The escape F (refined), or `None` if the motion stays in the well
    /// up to `f_max`.
    pub f_escape: Option<f64>,
    /// The attractor at each F step (bounded ones only).
    pub path: Vec<EscapePoint>,
    /// The jumps along the path.
    pub jumps: Vec<AttractorJump>,
}

/// The simulated escape boundary along an Ω grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SimulatedEscape {
    /// The options used.
    pub options: EscapeOptions,
    /// The capsize bounds (x_min, x_max) used.
    pub bounds: (f64, f64),
    /// One entry per Ω, in grid order.
    pub points: Vec<SimulatedEscapePoint>,
}

/// The simulated steady-state escape boundary along `omegas` (see the
/// module docs), in parallel over Ω.
pub fn simulated_escape(
    model: &Model,
    omegas: &[f64],
    opts: &EscapeOptions,
) -> Result<SimulatedEscape> {
    opts.validate()?;
    for &w in omegas {
        positive("frequency Omega", w)?;
    }
    let well = Well::of(model)?;
    let bounds = well.capsize_bounds();
    let points = omegas
        .par_iter()
        .map(|&w| escape_at(&model.with_omega(w), well.x_e, bounds, opts))
        .collect::<Result<Vec<_>>>()?;
    Ok(SimulatedEscape {
        options: *opts,
        bounds,
        points,
    })
}

/// One F: the state after the transient and sampling, or escape.
enum Trial {
    Escaped,
    Bounded(EscapePoint, [f64; 2]),
}

/// Runs the transient and the sampled periods at F from the section state y.
fn trial(
    model: &Model,
    f: f64,
    y: [f64; 2],
    bounds: (f64, f64),
    opts: &EscapeOptions,
) -> Result<Trial> {
    let m = model.with_forcing_amplitude(f);
    let t = m.forcing.period();
    let tol = Tolerances::new(opts.rtol, opts.atol)?;
    let capsize = Event::capsize(bounds.0, bounds.1)?;
    let stepper = StepperOptions::default();
    // The transient, ended early once the section repeats (within a tenth
    // of `period_tol`, with a period ≤ 8): the attractor is reached.
    let mut y = y;
    if opts.transient_periods > 0 {
        let mut solver = Solver::new(
            &m,
            0.0,
            y,
            opts.transient_periods as f64 * t,
            &SolveOptions {
                tol,
                stepper,
                sampling: Sampling::Exact { dt: t },
                events: vec![capsize],
            },
        )?;
        let mut section = vec![y];
        loop {
            let progress = solver.step()?;
            if !solver.found().is_empty() {
                return Ok(Trial::Escaped);
            }
            let before = section.len();
            section.extend(solver.samples().iter().map(|s| s.1));
            if section.len() > before {
                y = section[section.len() - 1];
                if crate::poincare::detect_period(&section, MAX_PERIOD, 0.1 * opts.period_tol)
                    .is_some()
                {
                    break;
                }
            }
            if let Progress::Stopped(_) = progress {
                break;
            }
        }
    }
    let sol = solve(
        &m,
        0.0,
        y,
        opts.sample_periods as f64 * t,
        &SolveOptions {
            tol,
            stepper,
            sampling: Sampling::Exact { dt: t },
            events: vec![capsize, Event::crossing(1, 0.0, Direction::Either)?],
        },
    )?;
    if matches!(sol.stop, StopReason::Event { index: 0 }) {
        return Ok(Trial::Escaped);
    }
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for x in sol
        .y
        .iter()
        .map(|s| s[0])
        .chain(sol.events.iter().map(|e| e.y[0]))
    {
        lo = lo.min(x);
        hi = hi.max(x);
    }
    let period = crate::poincare::detect_period(&sol.y, MAX_PERIOD, opts.period_tol).map(|p| p.0);
    Ok(Trial::Bounded(
        EscapePoint {
            f,
            x_max: hi,
            x_min: lo,
            amplitude: hi.abs().max(lo.abs()),
            period,
        },
        sol.y_final,
    ))
}

/// The path and escape at one Ω.
fn escape_at(
    model: &Model,
    x_e: f64,
    bounds: (f64, f64),
    opts: &EscapeOptions,
) -> Result<SimulatedEscapePoint> {
    let mut path: Vec<EscapePoint> = Vec::new();
    let mut jumps = Vec::new();
    let mut y = [x_e, 0.0];
    let mut f_escape = None;
    let steps = ((opts.f_max - opts.f_start) / opts.f_step).floor() as usize;
    for k in 0..=steps {
        let f = opts.f_start + k as f64 * opts.f_step;
        match trial(model, f, y, bounds, opts)? {
            Trial::Bounded(p, y_end) => {
                // The amplitude is extrapolated only along a smooth stretch
                // (no jump at the last step).
                let smooth = jumps
                    .last()
                    .is_none_or(|j: &AttractorJump| Some(j.f_after) != path.last().map(|q| q.f));
                if let Some(jump) = jump_between(&path, &p, smooth, opts.jump_tol) {
                    jumps.push(jump);
                }
                path.push(p);
                y = y_end;
            }
            Trial::Escaped => {
                f_escape = Some(match path.last() {
                    None => f,
                    Some(last) => refine(model, (last.f, y), f, bounds, opts)?,
                });
                break;
            }
        }
    }
    Ok(SimulatedEscapePoint {
        omega: model.forcing.omega,
        f_escape,
        path,
        jumps,
    })
}

/// A jump from the end of the path to the new point, if any: a change of
/// the section's period, or (along a smooth stretch of the path) an
/// amplitude departing from its extrapolation by more than `jump_tol`.
fn jump_between(
    path: &[EscapePoint],
    p: &EscapePoint,
    smooth: bool,
    jump_tol: f64,
) -> Option<AttractorJump> {
    let last = path.last()?;
    let kind = if last.period != p.period {
        JumpKind::Period
    } else {
        // The amplitude expected from the two steps before (or the last).
        let expect = match path.len() {
            _ if !smooth => return None,
            1 => last.amplitude,
            n => {
                let prev = &path[n - 2];
                last.amplitude
                    + (last.amplitude - prev.amplitude) * (p.f - last.f) / (last.f - prev.f)
            }
        };
        if (p.amplitude - expect).abs() <= jump_tol {
            return None;
        }
        JumpKind::Attractor
    };
    Some(AttractorJump {
        kind,
        f_before: last.f,
        f_after: p.f,
        amplitude_before: last.amplitude,
        amplitude_after: p.amplitude,
        period_before: last.period,
        period_after: p.period,
    })
}

/// Bisection of the escape F between a bounded F (with its section state)
/// and an escaping one.
fn refine(
    model: &Model,
    (mut f_lo, mut y_lo): (f64, [f64; 2]),
    mut f_hi: f64,
    bounds: (f64, f64),
    opts: &EscapeOptions,
) -> Result<f64> {
    while f_hi - f_lo > opts.refine_tol {
        let f = 0.5 * (f_lo + f_hi);
        if f == f_lo || f == f_hi {
            break;
        }
        match trial(model, f, y_lo, bounds, opts)? {
            Trial::Escaped => f_hi = f,
            Trial::Bounded(_, y) => {
                f_lo = f;
                y_lo = y;
            }
        }
    }
    Ok(0.5 * (f_lo + f_hi))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_options_are_errors() {
        let m = Model::escape(0.05, 0.0, 0.85).unwrap();
        let base = EscapeOptions::default();
        for bad in [
            EscapeOptions {
                f_step: 0.0,
                ..base
            },
            EscapeOptions {
                f_step: f64::NAN,
                ..base
            },
            EscapeOptions {
                f_start: 0.5,
                f_max: 0.1,
                ..base
            },
            EscapeOptions {
                sample_periods: 3,
                ..base
            },
            EscapeOptions {
                f_step: 1e-9,
                ..base
            },
            EscapeOptions { rtol: 0.0, ..base },
        ] {
            assert!(simulated_escape(&m, &[0.85], &bad).is_err(), "{bad:?}");
        }
        assert!(simulated_escape(&m, &[0.0], &base).is_err());
    }

    #[test]
    fn weak_forcing_stays_bounded_with_a_smooth_path() {
        // Far below the escape: every step bounded, period 1, no jumps, the
        // amplitude growing with F; the linear response |x| ≈ F/√((1−Ω²)² +
        // (2ζΩ)²) at the smallest F.
        let m = Model::escape(0.05, 0.0, 0.6).unwrap();
        let opts = EscapeOptions {
            f_start: 0.002,
            f_max: 0.02,
            ..EscapeOptions::default()
        };
        let r = simulated_escape(&m, &[0.6], &opts).unwrap();
        let p = &r.points[0];
        assert_eq!(p.f_escape, None);
        assert_eq!(p.path.len(), 10);
        assert!(p.jumps.is_empty(), "{:?}", p.jumps);
        assert!(p.path.iter().all(|q| q.period == Some(1)));
        assert!(p.path.windows(2).all(|w| w[1].amplitude > w[0].amplitude));
        let lin = 0.002 / ((1.0f64 - 0.36).powi(2) + (0.1f64 * 0.6).powi(2)).sqrt();
        let half = 0.5 * (p.path[0].x_max - p.path[0].x_min);
        assert!((half - lin).abs() < 0.02 * lin, "{half} vs {lin}");
        let back: SimulatedEscape =
            serde_json::from_str(&serde_json::to_string(&r).unwrap()).unwrap();
        assert_eq!(back, r);
    }
}
