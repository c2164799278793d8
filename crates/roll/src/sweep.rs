//! Steady-state response and bifurcation diagrams: sweeps of Ω or F.
//!
//! A sweep visits the parameter values in order and starts each one from
//! the last state of the previous value (at the section phase τ = 0, where
//! the forcing phase is ψ0 whatever Ω), so the response follows a branch
//! until it ends: jumps at folds, hysteresis between up and down sweeps, and
//! period doubling show. At each value the map is iterated for up to
//! `transient` periods (stopping early once a period ≤ `max_period` is
//! detected), then `record` periods (or n for a period-n orbit) are
//! recorded: the Poincaré points and the extremes of x, located as the
//! zeros of ẋ on the dense output.
//!
//! After an escape (capsize) the next value restarts from the initial state.
//! Independent sweeps ([`sweep_many`], or [`SweepDirection::Both`]) run in
//! parallel with rayon; each sweep is sequential, so the results do not
//! depend on the number of threads.

use crate::error::{Result, RollError};
use crate::events::{Direction, Event};
use crate::integrate::{StepperOptions, Tolerances};
use crate::model::Model;
use crate::poincare::{Outcome, PoincareOptions, detect_period, iterate};
use crate::solve::{Capsize, Progress, Sampling, SimulateOptions, SolveOptions, Solver};
use rayon::prelude::*;

/// The swept parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum SweepParameter {
    /// The frequency ratio Ω.
    Omega,
    /// The forcing amplitude F.
    Forcing,
}

/// The order of the values.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum SweepDirection {
    /// Increasing values.
    Up,
    /// Decreasing values.
    Down,
    /// Up and down, each from the initial state, in parallel.
    Both,
}

/// Options of a sweep.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepOptions {
    /// Error tolerances.
    pub tol: Tolerances,
    /// Method and step limits.
    pub stepper: StepperOptions,
    /// Capsize detection.
    pub capsize: Capsize,
    /// The most transient forcing periods per value.
    pub transient: usize,
    /// Forcing periods recorded per value when no short period is found.
    pub record: usize,
    /// The largest period detected.
    pub max_period: usize,
    /// The section-point distance under which points coincide.
    pub convergence: f64,
}

impl Default for SweepOptions {
    fn default() -> Self {
        Self {
            tol: Tolerances::default(),
            stepper: StepperOptions::default(),
            capsize: Capsize::Default,
            transient: 300,
            record: 48,
            max_period: 16,
            convergence: 1e-6,
        }
    }
}

/// The steady state at one parameter value.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct SweepPoint {
    /// The parameter value.
    pub value: f64,
    /// Whether this value was visited going up (false: down).
    pub up: bool,
    /// Capsize happened (transient or steady).
    pub escaped: bool,
    /// The detected period (None: chaotic, long transient or escaped).
    pub period: Option<usize>,
    /// The recorded Poincaré points.
    pub points: Vec<[f64; 2]>,
    /// The largest x over the recorded periods.
    pub x_max: f64,
    /// The smallest x over the recorded periods.
    pub x_min: f64,
    /// The amplitude (x_max − x_min)/2.
    pub amplitude: f64,
}

/// A sweep's results, in visiting order.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct SweepResult {
    /// The parameter.
    pub parameter: SweepParameter,
    /// One entry per value and direction.
    pub points: Vec<SweepPoint>,
}

/// One row of a sweep's table: a recorded Poincaré point of one value
/// and direction (x and ẋ empty when none was recorded).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct SweepRow {
    /// The value of Ω, when Ω is swept.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub omega: Option<f64>,
    /// The value of F, when F is swept.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub forcing: Option<f64>,
    /// 1 when visited going up, 0 going down.
    pub up: u8,
    /// 1 when it capsized.
    pub escaped: u8,
    /// The detected period.
    pub period: Option<usize>,
    /// The amplitude (x_max − x_min)/2.
    pub amplitude: f64,
    /// The recorded point's x.
    pub x: Option<f64>,
    /// The recorded point's ẋ.
    pub xdot: Option<f64>,
}

impl SweepResult {
    /// The table: a row per recorded point, one row for a value without
    /// any, in visiting order.
    pub fn rows(&self) -> Vec<SweepRow> {
        let mut rows = Vec::new();
        for sp in &self.points {
            let (omega, forcing) = match self.parameter {
                SweepParameter::Omega => (Some(sp.value), None),
                SweepParameter::Forcing => (None, Some(sp.value)),
            };
            let row = |p: Option<&[f64; 2]>| SweepRow {
                omega,
                forcing,
                up: u8::from(sp.up),
                escaped: u8::from(sp.escaped),
                period: sp.period,
                amplitude: sp.amplitude,
                x: p.map(|p| p[0]),
                xdot: p.map(|p| p[1]),
            };
            if sp.points.is_empty() {
                rows.push(row(None));
            }
            rows.extend(sp.points.iter().map(|p| row(Some(p))));
        }
        rows
    }
}

/// `n` equally spaced values from `a` to `b` (a + (b − a)·i/(n − 1)).
pub fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    match n {
        0 => Vec::new(),
        1 => vec![a],
        _ => (0..n)
            .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
            .collect(),
    }
}

fn with_value(model: &Model, p: SweepParameter, v: f64) -> Result<Model> {
    let m = match p {
        SweepParameter::Omega => model.with_omega(v),
        SweepParameter::Forcing => model.with_forcing_amplitude(v),
    };
    Model::new(m.restoring, m.damping, m.bias, m.forcing)
}

/// Steady state at one model from `y0`; returns the point and the state to
/// continue from.
fn steady(
    model: &Model,
    value: f64,
    up: bool,
    y0: [f64; 2],
    opts: &SweepOptions,
) -> Result<(SweepPoint, [f64; 2])> {
    let escaped = |points: Vec<[f64; 2]>| SweepPoint {
        value,
        up,
        escaped: true,
        period: None,
        points,
        x_max: f64::NAN,
        x_min: f64::NAN,
        amplitude: f64::NAN,
    };
    let po = PoincareOptions {
        tol: opts.tol,
        stepper: opts.stepper,
        capsize: opts.capsize,
        max_iterations: opts.transient.max(1),
        max_period: opts.max_period,
        convergence: opts.convergence,
        refine: false,
    };
    let r = iterate(model, 0.0, y0, &po)?;
    let (start, n_record) = match r.outcome {
        Outcome::Escaped { .. } => return Ok((escaped(Vec::new()), y0)),
        Outcome::Periodic { period, .. } => (*r.points.last().unwrap_or(&y0), period),
        Outcome::NotConverged => (*r.points.last().unwrap_or(&y0), opts.record.max(1)),
    };
    // Record: exact section points plus the extremes of x (ẋ = 0).
    let t = model.forcing.period();
    let sim = SimulateOptions {
        capsize: opts.capsize,
        thresholds: vec![Event::crossing(1, 0.0, Direction::Either)?],
        ..SimulateOptions::default()
    };
    let events = sim.events(model)?;
    let has_capsize = !matches!(opts.capsize, Capsize::Off);
    let so = SolveOptions {
        tol: opts.tol,
        stepper: opts.stepper,
        sampling: Sampling::Exact { dt: t },
        events,
    };
    let mut solver = Solver::new(model, 0.0, start, n_record as f64 * t, &so)?;
    let mut points = Vec::with_capacity(n_record);
    let (mut x_max, mut x_min) = (start[0], start[0]);
    loop {
        let p = solver.step()?;
        if has_capsize && solver.found().iter().any(|e| e.index == 0) {
            return Ok((escaped(points), y0));
        }
        for e in solver.found() {
            x_max = x_max.max(e.y[0]);
            x_min = x_min.min(e.y[0]);
        }
        for &(_, y) in solver.samples() {
            points.push(y);
            x_max = x_max.max(y[0]);
            x_min = x_min.min(y[0]);
        }
        if let Progress::Stopped(_) = p {
            break;
        }
    }
    let end = *points.last().unwrap_or(&start);
    let period = match r.outcome {
        Outcome::Periodic { period, .. } => Some(period),
        _ => {
            let mut all = r.points.clone();
            all.extend_from_slice(&points);
            detect_period(&all, opts.max_period, opts.convergence).map(|(n, _)| n)
        }
    };
    Ok((
        SweepPoint {
            value,
            up,
            escaped: false,
            period,
            points,
            x_max,
            x_min,
            amplitude: 0.5 * (x_max - x_min),
        },
        end,
    ))
}

/// One directed pass over `values` (already ordered).
fn pass(
    model: &Model,
    parameter: SweepParameter,
    values: &[f64],
    up: bool,
    y0: [f64; 2],
    opts: &SweepOptions,
) -> Result<Vec<SweepPoint>> {
    let mut out = Vec::with_capacity(values.len());
    let mut y = y0;
    for &v in values {
        let m = with_value(model, parameter, v)?;
        let (p, next) = steady(&m, v, up, y, opts)?;
        y = if p.escaped { y0 } else { next };
        out.push(p);
    }
    Ok(out)
}

/// Sweeps `parameter` over `values` (any order; sorted per direction) from
/// the initial state y0, reusing the last state at each step.
pub fn sweep(
    model: &Model,
    parameter: SweepParameter,
    values: &[f64],
    direction: SweepDirection,
    y0: [f64; 2],
    opts: &SweepOptions,
) -> Result<SweepResult> {
    if values.is_empty() {
        return Err(RollError::InvalidParameter {
            name: "sweep values",
            reason: "need at least one value".into(),
        });
    }
    if !y0.iter().all(|v| v.is_finite()) {
        return Err(RollError::InvalidParameter {
            name: "initial state",
            reason: format!("must be finite, got {y0:?}"),
        });
    }
    let mut up: Vec<f64> = values.to_vec();
    for &v in &up {
        with_value(model, parameter, v)?;
    }
    up.sort_by(f64::total_cmp);
    let down: Vec<f64> = up.iter().rev().copied().collect();
    let points = match direction {
        SweepDirection::Up => pass(model, parameter, &up, true, y0, opts)?,
        SweepDirection::Down => pass(model, parameter, &down, false, y0, opts)?,
        SweepDirection::Both => {
            let (a, b) = rayon::join(
                || pass(model, parameter, &up, true, y0, opts),
                || pass(model, parameter, &down, false, y0, opts),
            );
            let mut a = a?;
            a.extend(b?);
            a
        }
    };
    Ok(SweepResult { parameter, points })
}

/// An independent sweep for [`sweep_many`].
#[derive(Clone, Debug)]
pub struct SweepJob {
    /// The base model.
    pub model: Model,
    /// The swept parameter.
    pub parameter: SweepParameter,
    /// The values.
    pub values: Vec<f64>,
    /// The direction.
    pub direction: SweepDirection,
    /// The initial state.
    pub y0: [f64; 2],
    /// The options.
    pub opts: SweepOptions,
}

/// Runs independent sweeps in parallel (results in job order).
pub fn sweep_many(jobs: &[SweepJob]) -> Vec<Result<SweepResult>> {
    jobs.par_iter()
        // One sweep per task: sweeps differ widely in cost.
        .with_max_len(1)
        .map(|j| sweep(&j.model, j.parameter, &j.values, j.direction, j.y0, &j.opts))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_are_one_per_recorded_point_and_one_for_a_value_without() {
        let sp = |value: f64, points: Vec<[f64; 2]>, escaped: bool| SweepPoint {
            value,
            up: !escaped,
            escaped,
            period: (!escaped).then_some(points.len()),
            points,
            x_max: 0.3,
            x_min: -0.1,
            amplitude: 0.2,
        };
        let r = SweepResult {
            parameter: SweepParameter::Forcing,
            points: vec![
                sp(0.1, vec![[0.5, -0.5], [0.25, 0.75]], false),
                sp(0.2, Vec::new(), true),
            ],
        };
        let rows = r.rows();
        assert_eq!(rows.len(), 3);
        assert!(
            rows.iter()
                .all(|w| w.omega.is_none() && w.forcing.is_some())
        );
        assert_eq!((rows[1].x, rows[1].xdot), (Some(0.25), Some(0.75)));
        assert_eq!(
            (rows[1].up, rows[1].escaped, rows[1].period),
            (1, 0, Some(2))
        );
        assert_eq!(rows[2].forcing, Some(0.2));
        assert_eq!(
            (rows[2].x, rows[2].escaped, rows[2].period),
            (None, 1, None)
        );
        // The swept parameter names the first column; the other is absent.
        let v = serde_json::to_value(rows[0]).unwrap();
        assert!(v.get("forcing").is_some() && v.get("omega").is_none());
    }

    #[test]
    fn linear_sweep_matches_the_response_curve() {
        let m = Model::new(
            crate::Restoring::Polynomial(crate::Polynomial::new(vec![0.0, 1.0]).unwrap()),
            crate::Damping::linear_ratio(0.1),
            0.0,
            crate::Forcing {
                f: 0.1,
                omega: 1.0,
                psi0: 0.0,
            },
        )
        .unwrap();
        let values = linspace(0.5, 1.5, 5);
        let opts = SweepOptions {
            capsize: Capsize::Off,
            ..SweepOptions::default()
        };
        let r = sweep(
            &m,
            SweepParameter::Omega,
            &values,
            SweepDirection::Both,
            [0.0, 0.0],
            &opts,
        )
        .unwrap();
        assert_eq!(r.points.len(), 10);
        for p in &r.points {
            let o = p.value;
            let amp = 0.1 / ((1.0 - o * o).powi(2) + (0.2 * o).powi(2)).sqrt();
            assert_eq!(p.period, Some(1));
            assert!(
                (p.amplitude - amp).abs() < 1e-5,
                "Ω={o}: {} vs {amp}",
                p.amplitude
            );
        }
        assert!(
            sweep(
                &m,
                SweepParameter::Omega,
                &[-1.0],
                SweepDirection::Up,
                [0.0, 0.0],
                &opts
            )
            .is_err()
        );
        assert!(
            sweep(
                &m,
                SweepParameter::Omega,
                &[],
                SweepDirection::Up,
                [0.0, 0.0],
                &opts
            )
            .is_err()
        );
    }
}
