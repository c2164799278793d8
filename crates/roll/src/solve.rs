//! A solver built on the [`Stepper`]: sampling, events and stop reasons.
//!
//! [`Solver::step`] takes one accepted step and reports the samples and
//! events that fell in it, and whether the run stopped (and why).
//! [`solve`] runs it to the end and returns a [`Solution`] with the times,
//! states, events and the stop reason. [`simulate`] does that for the roll
//! model with its default capsize event.
//!
//! Sampling ([`Sampling`]):
//! - `Steps`: every accepted step;
//! - `Exact { dt }`: the times t0 + k·dt, which the integrator steps onto
//!   exactly (t_k is computed as t0 + k·dt, never accumulated), as needed for
//!   stroboscopic (Poincaré) sampling with dt = T;
//! - `Interpolated { dt }`: the times t0 + k·dt from the dense output
//!   (cheaper for plotting; accurate to the interpolant's order).

use crate::error::{Result, RollError, finite};
use crate::events::{Event, EventRecord, locate};
use crate::integrate::{StepStats, Stepper, StepperOptions, System, Tolerances};
use crate::model::Model;

/// Which times are recorded.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Sampling {
    /// Every accepted step (and the start).
    Steps,
    /// t0 + k·dt, stepped onto exactly (no interpolation).
    Exact {
        /// The sampling interval (> 0).
        dt: f64,
    },
    /// t0 + k·dt, interpolated on the dense output.
    Interpolated {
        /// The sampling interval (> 0).
        dt: f64,
    },
}

/// Why a run stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum StopReason {
    /// The end time was reached.
    EndTime,
    /// A terminal event fired (its index in the event list).
    Event {
        /// Index of the event.
        index: usize,
    },
}

/// Options of [`solve`].
#[derive(Clone, Debug, PartialEq)]
pub struct SolveOptions {
    /// Error tolerances.
    pub tol: Tolerances,
    /// Method and step limits.
    pub stepper: StepperOptions,
    /// What to record.
    pub sampling: Sampling,
    /// The events to watch.
    pub events: Vec<Event>,
}

impl Default for SolveOptions {
    fn default() -> Self {
        Self {
            tol: Tolerances::default(),
            stepper: StepperOptions::default(),
            sampling: Sampling::Steps,
            events: Vec::new(),
        }
    }
}

/// The result of [`solve`].
#[derive(Clone, Debug, PartialEq)]
pub struct Solution<const N: usize> {
    /// The sample times.
    pub t: Vec<f64>,
    /// The states at the sample times.
    pub y: Vec<[f64; N]>,
    /// Every event that fired, in time order.
    pub events: Vec<EventRecord<N>>,
    /// Why the run stopped.
    pub stop: StopReason,
    /// The final time (the end time, or the terminal event's time).
    pub t_final: f64,
    /// The final state.
    pub y_final: [f64; N],
    /// Step counters.
    pub stats: StepStats,
}

/// One sample of a roll solution: a row of `capsize roll simulate --csv`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct SolutionSample {
    /// The scaled time τ = ω0·t.
    pub tau: f64,
    /// The scaled roll x = φ/φ_v.
    pub x: f64,
    /// The scaled roll rate dx/dτ.
    pub xdot: f64,
}

impl Solution<2> {
    /// The samples (τ, x, ẋ) in time order.
    pub fn samples(&self) -> Vec<SolutionSample> {
        self.t
            .iter()
            .zip(&self.y)
            .map(|(&tau, y)| SolutionSample {
                tau,
                x: y[0],
                xdot: y[1],
            })
            .collect()
    }
}

/// One step's report from [`Solver::step`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Progress {
    /// The run goes on.
    Running,
    /// The run is over.
    Stopped(StopReason),
}

/// A stepping solver with events and sampling (see the module docs).
#[derive(Debug)]
pub struct Solver<'a, const N: usize, S: System<N> + ?Sized> {
    stepper: Stepper<'a, N, S>,
    events: Vec<Event>,
    t0: f64,
    t_end: f64,
    dir: f64,
    sampling: Sampling,
    next_k: u64,
    samples: Vec<(f64, [f64; N])>,
    found: Vec<EventRecord<N>>,
    stopped: Option<StopReason>,
    t_final: f64,
    y_final: [f64; N],
}

impl<'a, const N: usize, S: System<N> + ?Sized> Solver<'a, N, S> {
    /// A solver from (t0, y0) to t_end (either direction).
    pub fn new(sys: &'a S, t0: f64, y0: [f64; N], t_end: f64, opts: &SolveOptions) -> Result<Self> {
        finite("end time", t_end)?;
        finite("start time", t0)?;
        for e in &opts.events {
            e.validate(N)?;
        }
        match opts.sampling {
            Sampling::Exact { dt } | Sampling::Interpolated { dt } => {
                crate::error::positive("sampling interval dt", dt)?;
                let n = ((t_end - t0) / dt).abs();
                if n > 1e8 {
                    return Err(RollError::InvalidParameter {
                        name: "sampling interval dt",
                        reason: format!("{n:.3e} samples is too many (limit 1e8)"),
                    });
                }
            }
            Sampling::Steps => {}
        }
        let stepper = Stepper::new(sys, t0, y0, opts.tol, opts.stepper)?;
        let mut s = Self {
            stepper,
            events: opts.events.clone(),
            t0,
            t_end,
            dir: if t_end >= t0 { 1.0 } else { -1.0 },
            sampling: opts.sampling,
            next_k: 1,
            samples: Vec::with_capacity(16),
            found: Vec::with_capacity(4),
            stopped: None,
            t_final: t0,
            y_final: y0,
        };
        s.samples.push((t0, y0));
        // A start already outside the capsize bounds stops at once.
        for (i, e) in s.events.iter().enumerate() {
            if e.terminal
                && matches!(e.kind, crate::events::EventKind::Capsize { .. })
                && e.g(&y0) <= 0.0
            {
                s.found.push(EventRecord {
                    index: i,
                    t: t0,
                    y: y0,
                });
                s.stopped = Some(StopReason::Event { index: i });
                break;
            }
        }
        if t_end == t0 && s.stopped.is_none() {
            s.stopped = Some(StopReason::EndTime);
        }
        Ok(s)
    }

    /// The samples recorded by the last call (the start sample after
    /// [`Solver::new`]).
    pub fn samples(&self) -> &[(f64, [f64; N])] {
        &self.samples
    }

    /// The events found by the last call.
    pub fn found(&self) -> &[EventRecord<N>] {
        &self.found
    }

    /// The current time and state (the terminal event's after a stop).
    pub fn current(&self) -> (f64, [f64; N]) {
        if self.stopped.is_some() {
            (self.t_final, self.y_final)
        } else {
            (self.stepper.t(), self.stepper.y())
        }
    }

    /// Interpolates within the last step.
    pub fn interpolate(&self, t: f64) -> [f64; N] {
        self.stepper.dense(t)
    }

    /// The step counters.
    pub fn stats(&self) -> StepStats {
        self.stepper.stats()
    }

    /// The stop reason, once stopped.
    pub fn stop_reason(&self) -> Option<StopReason> {
        self.stopped
    }

    #[inline]
    fn grid(&self, k: u64) -> f64 {
        let dt = match self.sampling {
            Sampling::Exact { dt } | Sampling::Interpolated { dt } => dt,
            Sampling::Steps => 0.0,
        };
        self.t0 + self.dir * k as f64 * dt
    }

    /// Takes one accepted step; afterwards [`Solver::samples`] and
    /// [`Solver::found`] hold what fell into it.
    pub fn step(&mut self) -> Result<Progress> {
        self.samples.clear();
        self.found.clear();
        if let Some(r) = self.stopped {
            return Ok(Progress::Stopped(r));
        }
        let past = |a: f64, b: f64, dir: f64| dir * (a - b) >= 0.0;
        let limit = match self.sampling {
            Sampling::Exact { .. } => {
                let g = self.grid(self.next_k);
                if past(g, self.t_end, self.dir) {
                    self.t_end
                } else {
                    g
                }
            }
            _ => self.t_end,
        };
        let y_a = self.stepper.y();
        self.stepper.step_toward(limit)?;
        let (ta, tb) = (self.stepper.t_prev(), self.stepper.t());
        let y_b = self.stepper.y();
        // Events: scan [ta, tm, tb] for the earliest sign change.
        let tm = 0.5 * (ta + tb);
        let y_m = self.stepper.dense(tm);
        let mut terminal: Option<(usize, f64, [f64; N])> = None;
        for (i, e) in self.events.iter().enumerate() {
            let (g0, g1, g2) = (e.g(&y_a), e.g(&y_m), e.g(&y_b));
            let bracket = if e.triggers(g0, g1) {
                Some(((ta, g0), (tm, g1)))
            } else if e.triggers(g1, g2) {
                Some(((tm, g1), (tb, g2)))
            } else {
                None
            };
            if let Some((a, b)) = bracket {
                let (t, y) = locate(&self.stepper, e, a, b);
                self.found.push(EventRecord { index: i, t, y });
                if e.terminal && terminal.is_none_or(|(_, tt, _)| self.dir * (t - tt) < 0.0) {
                    terminal = Some((i, t, y));
                }
            }
        }
        self.found
            .sort_by(|a, b| (self.dir * a.t).total_cmp(&(self.dir * b.t)));
        let t_stop = terminal.map_or(tb, |(_, t, _)| t);
        if terminal.is_some() {
            // Drop non-terminal events after the terminal one.
            let d = self.dir;
            self.found.retain(|r| d * (r.t - t_stop) <= 0.0);
        }
        // Samples in (ta, t_stop].
        match self.sampling {
            Sampling::Steps => {
                if let Some((_, t, y)) = terminal {
                    self.samples.push((t, y));
                } else {
                    self.samples.push((tb, y_b));
                }
            }
            Sampling::Exact { .. } => {
                if terminal.is_none() && tb == limit && tb == self.grid(self.next_k) {
                    self.samples.push((tb, y_b));
                    self.next_k += 1;
                }
            }
            Sampling::Interpolated { .. } => loop {
                let g = self.grid(self.next_k);
                if !past(t_stop, g, self.dir) {
                    break;
                }
                let y = if g == tb { y_b } else { self.stepper.dense(g) };
                self.samples.push((g, y));
                self.next_k += 1;
            },
        }
        if let Some((i, t, y)) = terminal {
            self.stopped = Some(StopReason::Event { index: i });
            self.t_final = t;
            self.y_final = y;
            return Ok(Progress::Stopped(StopReason::Event { index: i }));
        }
        if tb == self.t_end {
            self.stopped = Some(StopReason::EndTime);
            self.t_final = tb;
            self.y_final = y_b;
            return Ok(Progress::Stopped(StopReason::EndTime));
        }
        Ok(Progress::Running)
    }
}

/// Integrates from (t0, y0) to t_end with sampling and events.
pub fn solve<const N: usize, S: System<N> + ?Sized>(
    sys: &S,
    t0: f64,
    y0: [f64; N],
    t_end: f64,
    opts: &SolveOptions,
) -> Result<Solution<N>> {
    let mut s = Solver::new(sys, t0, y0, t_end, opts)?;
    let mut t = Vec::new();
    let mut y = Vec::new();
    let mut events = Vec::new();
    let mut collect = |s: &Solver<'_, N, S>| {
        for &(ti, yi) in s.samples() {
            t.push(ti);
            y.push(yi);
        }
        events.extend_from_slice(s.found());
    };
    collect(&s);
    let mut steps = 0usize;
    let stop = loop {
        if let Some(r) = s.stop_reason() {
            break r;
        }
        let p = s.step()?;
        collect(&s);
        steps += 1;
        if steps > opts.stepper.max_steps {
            let (tc, _) = s.current();
            return Err(RollError::TooManySteps { steps, tau: tc });
        }
        if let Progress::Stopped(r) = p {
            break r;
        }
    };
    let (t_final, y_final) = s.current();
    Ok(Solution {
        t,
        y,
        events,
        stop,
        t_final,
        y_final,
        stats: s.stats(),
    })
}

/// How capsize is detected in [`simulate`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Capsize {
    /// At the model's hilltops ([`crate::events::hilltops`]).
    Default,
    /// Never (the run may blow up and fail for an escaping solution).
    Off,
    /// When |x| ≥ x_cap.
    Symmetric(f64),
    /// When x leaves (x_min, x_max).
    Bounds(f64, f64),
}

/// Options of [`simulate`].
#[derive(Clone, Debug, PartialEq)]
pub struct SimulateOptions {
    /// Error tolerances.
    pub tol: Tolerances,
    /// Method and step limits.
    pub stepper: StepperOptions,
    /// What to record.
    pub sampling: Sampling,
    /// Capsize detection (a terminal event, index 0 when on).
    pub capsize: Capsize,
    /// Record zero crossings of x (non-terminal).
    pub zero_crossings: bool,
    /// Further user thresholds.
    pub thresholds: Vec<Event>,
}

impl Default for SimulateOptions {
    fn default() -> Self {
        Self {
            tol: Tolerances::default(),
            stepper: StepperOptions::default(),
            sampling: Sampling::Steps,
            capsize: Capsize::Default,
            zero_crossings: false,
            thresholds: Vec::new(),
        }
    }
}

impl SimulateOptions {
    /// The event list: capsize first (if on), then zero crossings of x (if
    /// on), then the thresholds.
    pub fn events(&self, model: &Model) -> Result<Vec<Event>> {
        let mut ev = Vec::new();
        match self.capsize {
            Capsize::Default => ev.push(Event::default_capsize(model)?),
            Capsize::Off => {}
            Capsize::Symmetric(x) => {
                crate::error::positive("x_cap", x)?;
                ev.push(Event::capsize(-x, x)?)
            }
            Capsize::Bounds(a, b) => ev.push(Event::capsize(a, b)?),
        }
        if self.zero_crossings {
            ev.push(Event::crossing(0, 0.0, crate::events::Direction::Either)?);
        }
        ev.extend_from_slice(&self.thresholds);
        Ok(ev)
    }
}

/// Simulates the roll model from (τ0, y0) to τ_end.
pub fn simulate(
    model: &Model,
    tau0: f64,
    y0: [f64; 2],
    tau_end: f64,
    opts: &SimulateOptions,
) -> Result<Solution<2>> {
    let so = SolveOptions {
        tol: opts.tol,
        stepper: opts.stepper,
        sampling: opts.sampling,
        events: opts.events(model)?,
    };
    solve(model, tau0, y0, tau_end, &so)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::events::Direction;

    #[test]
    fn zero_crossings_of_cos_are_located_to_1e_10() {
        // Undamped linear oscillator: x = cos τ, zeros at π/2 + kπ.
        let m = Model::unforced(
            crate::model::Restoring::Polynomial(
                crate::model::Polynomial::new(vec![0.0, 1.0]).unwrap(),
            ),
            crate::model::Damping::linear_ratio(0.0),
        )
        .unwrap();
        let opts = SimulateOptions {
            tol: Tolerances::new(1e-12, 1e-14).unwrap(),
            capsize: Capsize::Off,
            zero_crossings: true,
            ..SimulateOptions::default()
        };
        let sol = simulate(&m, 0.0, [1.0, 0.0], 20.0, &opts).unwrap();
        assert_eq!(sol.events.len(), 6);
        for (k, e) in sol.events.iter().enumerate() {
            let exact = std::f64::consts::FRAC_PI_2 + k as f64 * std::f64::consts::PI;
            assert!((e.t - exact).abs() < 1e-10, "event {k}: {} vs {exact}", e.t);
            assert!(e.y[0].abs() < 1e-10);
        }
        assert_eq!(sol.stop, StopReason::EndTime);
    }

    #[test]
    fn threshold_and_terminal_capsize() {
        // Free escape from x = 0 with energy above the hilltop: x rises
        // through 0.5 and reaches the hilltop x = 1 and stops there.
        let m = Model::escape(0.0, 0.0, 1.0).unwrap();
        let opts = SimulateOptions {
            tol: Tolerances::new(1e-12, 1e-14).unwrap(),
            thresholds: vec![Event::crossing(0, 0.5, Direction::Rising).unwrap()],
            ..SimulateOptions::default()
        };
        let sol = simulate(&m, 0.0, [0.0, 1.0], 100.0, &opts).unwrap();
        assert_eq!(sol.stop, StopReason::Event { index: 0 });
        assert!((sol.y_final[0] - 1.0).abs() < 1e-10);
        // Energy check at the threshold: ẋ² /2 + x²/2 − x³/3 = 1/2.
        let e = sol.events.iter().find(|e| e.index == 1).unwrap();
        assert!((e.y[0] - 0.5).abs() < 1e-10);
        let en = 0.5 * e.y[1] * e.y[1] + 0.125 - 0.125 / 3.0;
        assert!((en - 0.5).abs() < 1e-9);
        // Time to reach 0.5 from τ = ∫ dx / sqrt(1 − x² + 2x³/3) by Simpson.
        let n = 20000;
        let h = 0.5 / n as f64;
        let f = |x: f64| 1.0 / (1.0 - x * x + 2.0 * x * x * x / 3.0).sqrt();
        let mut s = f(0.0) + f(0.5);
        for i in 1..n {
            s += if i % 2 == 1 { 4.0 } else { 2.0 } * f(i as f64 * h);
        }
        let tau = s * h / 3.0;
        assert!((e.t - tau).abs() < 1e-10, "{} vs {tau}", e.t);
    }

    #[test]
    fn exact_sampling_hits_the_grid() {
        let m = Model::escape(0.05, 0.06, 0.85).unwrap();
        let period = m.forcing.period();
        let opts = SimulateOptions {
            sampling: Sampling::Exact { dt: period },
            ..SimulateOptions::default()
        };
        let sol = simulate(&m, 0.0, [0.0, 0.0], 200.0 * period, &opts).unwrap();
        assert_eq!(sol.t.len(), 201);
        for (k, t) in sol.t.iter().enumerate() {
            assert_eq!(*t, k as f64 * period);
        }
    }
}
