//! The stroboscopic (Poincaré) map y(τ0) ↦ y(τ0 + T), T = 2π/Ω, iterated to
//! a steady state: period-n detection (n ≤ 16), escape, transient length.
//!
//! The map is sampled by stepping exactly onto τ0 + kT ([`Sampling::Exact`]).
//! After each new point p_k the iteration checks, for n = 1, 2, …, max_period,
//! whether the last n points repeat the n before them, |p_{k−j} − p_{k−j−n}|∞
//! ≤ `convergence` for j = 0..n; the smallest such n is the period. The
//! transient is the index of the first point from which the orbit repeats
//! with that period within the tolerance. Escape is the terminal capsize
//! event (see [`crate::events`]) during any period.

use crate::error::{Result, RollError};
use crate::floquet::{PeriodicOrbit, periodic_orbit};
use crate::integrate::{StepperOptions, Tolerances};
use crate::model::Model;
use crate::solve::{Capsize, Progress, Sampling, SimulateOptions, SolveOptions, Solver};

/// Options of [`iterate`].
#[derive(Clone, Debug, PartialEq)]
pub struct PoincareOptions {
    /// Error tolerances of the integration.
    pub tol: Tolerances,
    /// Method and step limits.
    pub stepper: StepperOptions,
    /// Capsize detection (escape).
    pub capsize: Capsize,
    /// The most iterations of the map (forcing periods).
    pub max_iterations: usize,
    /// The largest period looked for (1..=16 is typical).
    pub max_period: usize,
    /// The max-norm distance under which two section points are the same.
    pub convergence: f64,
    /// Refine the detected orbit by Newton and compute its Floquet
    /// multipliers.
    pub refine: bool,
}

impl Default for PoincareOptions {
    fn default() -> Self {
        Self {
            tol: Tolerances::default(),
            stepper: StepperOptions::default(),
            capsize: Capsize::Default,
            max_iterations: 2000,
            max_period: 16,
            convergence: 1e-6,
            refine: true,
        }
    }
}

impl PoincareOptions {
    fn validate(&self) -> Result<()> {
        if self.max_iterations == 0 || self.max_iterations > 100_000_000 {
            return Err(RollError::InvalidParameter {
                name: "max_iterations",
                reason: format!("must be in 1..=1e8, got {}", self.max_iterations),
            });
        }
        if self.max_period == 0 || self.max_period > 1024 {
            return Err(RollError::InvalidParameter {
                name: "max_period",
                reason: format!("must be in 1..=1024, got {}", self.max_period),
            });
        }
        crate::error::positive("convergence tolerance", self.convergence)?;
        Ok(())
    }
}

/// How the iteration ended.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub enum Outcome {
    /// Converged to a period-n orbit.
    Periodic {
        /// The period n (in forcing periods).
        period: usize,
        /// The number of map iterations before the orbit repeats.
        transient: usize,
        /// The orbit refined by Newton with its multipliers (when asked for
        /// and Newton converged).
        orbit: Option<PeriodicOrbit>,
    },
    /// Capsize (escape) during forcing period number `iteration` (1-based).
    Escaped {
        /// The forcing period in which it happened.
        iteration: usize,
        /// The time of capsize.
        tau: f64,
    },
    /// No period ≤ max_period within max_iterations (chaos, a long
    /// transient, or a high period).
    NotConverged,
}

/// The iterates and outcome of [`iterate`].
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct PoincareResult {
    /// The section phase τ0.
    pub tau0: f64,
    /// The forcing period T.
    pub period_t: f64,
    /// All section points p_0 = y0, p_1, … up to the stop.
    pub points: Vec<[f64; 2]>,
    /// How it ended.
    pub outcome: Outcome,
}

/// One Poincaré section point: a row of `capsize roll poincare --csv`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct SectionPoint {
    /// The iterate k (0: the start y0).
    pub k: usize,
    /// x at τ0 + k·T.
    pub x: f64,
    /// ẋ at τ0 + k·T.
    pub xdot: f64,
}

impl PoincareResult {
    /// The section points p_k = (x, ẋ) with their index k (p_0 = y0).
    pub fn section_points(&self) -> Vec<SectionPoint> {
        self.points
            .iter()
            .enumerate()
            .map(|(k, p)| SectionPoint {
                k,
                x: p[0],
                xdot: p[1],
            })
            .collect()
    }

    /// The last `n` points (the attractor's section for a periodic orbit).
    pub fn tail(&self, n: usize) -> &[[f64; 2]] {
        &self.points[self.points.len().saturating_sub(n)..]
    }
}

#[inline]
fn dist(a: &[f64; 2], b: &[f64; 2]) -> f64 {
    (a[0] - b[0]).abs().max((a[1] - b[1]).abs())
}

/// Detects the smallest period n ≤ max_period with which the end of `p`
/// repeats; returns (n, transient).
pub fn detect_period(p: &[[f64; 2]], max_period: usize, tol: f64) -> Option<(usize, usize)> {
    let k = p.len().checked_sub(1)?;
    for n in 1..=max_period {
        if k < 2 * n - 1 {
            break;
        }
        if (0..n).all(|j| k >= j + n && dist(&p[k - j], &p[k - j - n]) <= tol) {
            // Transient: first m with |p_j − p_{j+n}| ≤ tol for all j ≥ m.
            let mut m = k - n;
            while m > 0 && dist(&p[m - 1], &p[m - 1 + n]) <= tol {
                m -= 1;
            }
            return Some((n, m));
        }
    }
    None
}

/// Iterates the stroboscopic map from y0 at phase τ0.
pub fn iterate(
    model: &Model,
    tau0: f64,
    y0: [f64; 2],
    opts: &PoincareOptions,
) -> Result<PoincareResult> {
    opts.validate()?;
    let t = model.forcing.period();
    let sim = SimulateOptions {
        tol: opts.tol,
        stepper: opts.stepper,
        sampling: Sampling::Exact { dt: t },
        capsize: opts.capsize,
        zero_crossings: false,
        thresholds: Vec::new(),
    };
    let so = SolveOptions {
        tol: opts.tol,
        stepper: opts.stepper,
        sampling: Sampling::Exact { dt: t },
        events: sim.events(model)?,
    };
    let has_capsize = !matches!(opts.capsize, Capsize::Off);
    let t_end = tau0 + opts.max_iterations as f64 * t;
    let mut solver = Solver::new(model, tau0, y0, t_end, &so)?;
    let mut points = Vec::with_capacity(opts.max_iterations.min(4096) + 1);
    points.push(y0);
    if let Some(r) = solver.found().first().filter(|_| has_capsize) {
        return Ok(PoincareResult {
            tau0,
            period_t: t,
            points,
            outcome: Outcome::Escaped {
                iteration: 0,
                tau: r.t,
            },
        });
    }
    loop {
        let p = solver.step()?;
        if let Some(r) = solver.found().iter().find(|r| has_capsize && r.index == 0) {
            return Ok(PoincareResult {
                tau0,
                period_t: t,
                points: points.clone(),
                outcome: Outcome::Escaped {
                    iteration: points.len(),
                    tau: r.t,
                },
            });
        }
        let mut new_point = false;
        for &(_, y) in solver.samples() {
            points.push(y);
            new_point = true;
        }
        if new_point
            && let Some((n, transient)) = detect_period(&points, opts.max_period, opts.convergence)
        {
            let orbit = if opts.refine {
                let guess = points[points.len() - n];
                let phase = tau0 + (points.len() - n) as f64 * t;
                periodic_orbit(model, phase, guess, n, &opts.tol).ok()
            } else {
                None
            };
            return Ok(PoincareResult {
                tau0,
                period_t: t,
                points,
                outcome: Outcome::Periodic {
                    period: n,
                    transient,
                    orbit,
                },
            });
        }
        if let Progress::Stopped(_) = p {
            return Ok(PoincareResult {
                tau0,
                period_t: t,
                points,
                outcome: Outcome::NotConverged,
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn detects_periods_and_transients() {
        let mut p: Vec<[f64; 2]> = (0..5).map(|i| [i as f64, 0.0]).collect();
        for k in 0..9 {
            p.push([10.0 + (k % 3) as f64, 1.0]);
        }
        assert_eq!(detect_period(&p, 16, 1e-9), Some((3, 5)));
        assert_eq!(detect_period(&p[..7], 16, 1e-9), None);
    }

    #[test]
    fn escape_equation_reaches_period_one_and_escapes_when_forced_hard() {
        let m = Model::escape(0.05, 0.06, 0.85).unwrap();
        let r = iterate(&m, 0.0, [0.0, 0.0], &PoincareOptions::default()).unwrap();
        match &r.outcome {
            Outcome::Periodic { period, orbit, .. } => {
                assert_eq!(*period, 1);
                let o = orbit.as_ref().unwrap();
                assert!(o.is_stable());
                // Liouville: μ1 μ2 = exp(−2ζ T).
                let prod = o.multipliers[0].re * o.multipliers[1].re
                    - o.multipliers[0].im * o.multipliers[1].im;
                assert!((prod - (-0.1 * r.period_t).exp()).abs() < 1e-8);
            }
            other => panic!("{other:?}"),
        }
        let hard = Model::escape(0.05, 0.3, 0.85).unwrap();
        let r = iterate(&hard, 0.0, [0.0, 0.0], &PoincareOptions::default()).unwrap();
        assert!(
            matches!(r.outcome, Outcome::Escaped { .. }),
            "{:?}",
            r.outcome
        );
    }
}
