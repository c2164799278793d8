//! [`SimulateSpec`]: one integration of the scaled roll equation from
//! (τ0, y0), for a number of forcing periods or to τ_end, with its sampling,
//! zero crossings and thresholds (`capsize roll simulate`,
//! `Model.simulate`).

use super::{RunSpec, bad, check_start, event_name};
use crate::error::Result;
use capsize_roll::Model;
use capsize_roll::events::{Direction, Event};
use capsize_roll::solve::{self, Sampling, SimulateOptions, Solution, StopReason};
use serde::{Deserialize, Serialize};

/// A simulation, with every default.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SimulateSpec {
    /// The integration settings.
    pub run: RunSpec,
    /// The initial state y0 = (x0, ẋ0) (scaled).
    pub y0: [f64; 2],
    /// The start time τ0 (scaled).
    pub tau0: f64,
    /// The duration in forcing periods T = 2π/Ω (> 0; not read with
    /// `tau_end`).
    pub periods: f64,
    /// The end time τ_end instead of τ0 + periods·T.
    pub tau_end: Option<f64>,
    /// Samples per forcing period, interpolated on the dense output
    /// (dt = T/n); 0 records every step.
    pub samples_per_period: usize,
    /// Record the exact times τ0 + k·T instead (stepped onto, no
    /// interpolation).
    pub stroboscopic: bool,
    /// Record the zero crossings of x (non-terminal).
    pub zero_crossings: bool,
    /// Record the crossings of x through these values (non-terminal).
    pub thresholds: Vec<f64>,
}

impl Default for SimulateSpec {
    fn default() -> Self {
        Self {
            run: RunSpec::default(),
            y0: [0.0, 0.0],
            tau0: 0.0,
            periods: 50.0,
            tau_end: None,
            samples_per_period: 64,
            stroboscopic: false,
            zero_crossings: false,
            thresholds: Vec::new(),
        }
    }
}

/// A finished simulation: the solution and the names of its events
/// ([`event_name`], indexed as `solution.events[k].index`).
#[derive(Debug, Clone)]
pub struct SimulateRun {
    /// The time series, events, stop and step counts.
    pub solution: Solution<2>,
    /// The name of each event of the run's event list.
    pub event_names: Vec<String>,
}

impl SimulateRun {
    /// Whether a terminal event (capsize) stopped the run.
    pub fn capsized(&self) -> bool {
        matches!(self.solution.stop, StopReason::Event { .. })
    }

    /// Why the run stopped: `end_time`, or the terminal event's name.
    pub fn stop_name(&self) -> String {
        match self.solution.stop {
            StopReason::EndTime => "end_time".to_string(),
            StopReason::Event { index } => self.event_names[index].clone(),
        }
    }
}

impl SimulateSpec {
    /// Checks the settings that do not need the model: the run's, the
    /// start, periods > 0 (or a finite τ_end) and finite thresholds.
    pub fn check(&self) -> Result<()> {
        self.run.check()?;
        check_start(self.y0, self.tau0)?;
        match self.tau_end {
            Some(t) if !t.is_finite() => {
                return Err(bad("end time tau_end", format!("must be finite, got {t}")));
            }
            None if !(self.periods.is_finite() && self.periods > 0.0) => {
                return Err(bad(
                    "periods",
                    format!("must be finite and > 0, got {}", self.periods),
                ));
            }
            _ => {}
        }
        if let Some(v) = self.thresholds.iter().find(|v| !v.is_finite()) {
            return Err(bad("threshold", format!("must be finite, got {v}")));
        }
        Ok(())
    }

    /// The end time: τ_end, or τ0 + periods·T.
    pub fn end(&self, model: &Model) -> f64 {
        self.tau_end
            .unwrap_or(self.tau0 + self.periods * model.forcing.period())
    }

    /// The options of [`solve::simulate`] on `model`.
    pub fn options(&self, model: &Model) -> Result<SimulateOptions> {
        self.check()?;
        let t = model.forcing.period();
        let sampling = if self.stroboscopic {
            Sampling::Exact { dt: t }
        } else if self.samples_per_period == 0 {
            Sampling::Steps
        } else {
            Sampling::Interpolated {
                dt: t / self.samples_per_period as f64,
            }
        };
        let thresholds = self
            .thresholds
            .iter()
            .map(|&v| Event::crossing(0, v, Direction::Either))
            .collect::<std::result::Result<Vec<_>, _>>()?;
        Ok(SimulateOptions {
            tol: self.run.tolerances()?,
            stepper: self.run.stepper(model)?,
            sampling,
            capsize: self.run.capsize_mode(),
            zero_crossings: self.zero_crossings,
            thresholds,
        })
    }

    /// Runs the simulation of `model`.
    pub fn run(&self, model: &Model) -> Result<SimulateRun> {
        let opts = self.options(model)?;
        let event_names = opts
            .events(model)?
            .iter()
            .map(|e| event_name(&e.kind))
            .collect();
        let solution = solve::simulate(model, self.tau0, self.y0, self.end(model), &opts)?;
        Ok(SimulateRun {
            solution,
            event_names,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spec::ModelSpec;

    fn bad_spec(s: SimulateSpec) {
        let m = ModelSpec::default().build().unwrap();
        assert!(s.check().is_err(), "{s:?}");
        assert!(s.run(&m).is_err(), "{s:?}");
    }

    #[test]
    fn bad_values_are_typed_errors() {
        for periods in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            bad_spec(SimulateSpec {
                periods,
                ..SimulateSpec::default()
            });
        }
        bad_spec(SimulateSpec {
            tau_end: Some(f64::NAN),
            ..SimulateSpec::default()
        });
        bad_spec(SimulateSpec {
            y0: [f64::INFINITY, 0.0],
            ..SimulateSpec::default()
        });
        bad_spec(SimulateSpec {
            thresholds: vec![f64::NAN],
            ..SimulateSpec::default()
        });
        bad_spec(SimulateSpec {
            run: RunSpec {
                rk4_steps: Some(0),
                ..RunSpec::default()
            },
            ..SimulateSpec::default()
        });
        // τ_end replaces the periods, which are then not read.
        let s = SimulateSpec {
            periods: 0.0,
            tau_end: Some(3.0),
            ..SimulateSpec::default()
        };
        assert!(s.check().is_ok());
    }

    #[test]
    fn samples_fall_every_t_over_n_to_the_end() {
        // The samples are the grid τ0 + k·T/n (k = 0, 1, …) up to the end
        // τ0 + periods·T: 3·8 + 1 of them, the last within round-off.
        let m = ModelSpec::default().build().unwrap();
        let s = SimulateSpec {
            periods: 3.0,
            samples_per_period: 8,
            tau0: 0.5,
            ..SimulateSpec::default()
        };
        let r = s.run(&m).unwrap();
        let t = m.forcing.period();
        let n = r.solution.t.len();
        assert!(n == 24 || n == 25, "{n}");
        for (k, tau) in r.solution.t.iter().enumerate() {
            let want = 0.5 + k as f64 * t / 8.0;
            assert!((tau - want).abs() < 1e-9 * t, "{k}: {tau} vs {want}");
        }
        assert!((r.solution.t_final - (0.5 + 3.0 * t)).abs() < 1e-9 * t);
        assert!(!r.capsized());
        assert_eq!(r.stop_name(), "end_time");
        // The capsize stop is the first event, then the thresholds.
        let s = SimulateSpec {
            thresholds: vec![0.25],
            zero_crossings: true,
            ..SimulateSpec::default()
        };
        assert_eq!(
            s.run(&m).unwrap().event_names,
            ["capsize", "x = 0", "x = 0.25"]
        );
    }

    #[test]
    fn a_large_start_capsizes_at_the_hilltop() {
        // The escape equation's hilltop is x = 1: from x0 = 0.99 moving
        // outward with ẋ0 = 0.5 (energy 0.29 above the hilltop's 1/6), the
        // run stops on the capsize event at x = 1.
        let m = ModelSpec::default().build().unwrap();
        let s = SimulateSpec {
            y0: [0.99, 0.5],
            ..SimulateSpec::default()
        };
        let r = s.run(&m).unwrap();
        assert!(r.capsized());
        assert_eq!(r.stop_name(), "capsize");
        assert!(
            (r.solution.y_final[0] - 1.0).abs() < 1e-6,
            "{:?}",
            r.solution.y_final
        );
    }
}
