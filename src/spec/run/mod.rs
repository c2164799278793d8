//! The requests of the roll runs, as data: [`RunSpec`], the integration
//! settings every run shares (the stepper: adaptive Dormand–Prince, or
//! fixed-step RK4 with a whole number of steps per forcing period; the
//! capsize stop), and one spec per command, each with one `run()`:
//! [`SimulateSpec`] (`capsize roll simulate`, `Model.simulate`),
//! [`PoincareSpec`] (`roll poincare`, `Model.poincare`), [`FloquetSpec`]
//! (`roll floquet`, `Model.floquet`) and [`SweepSpec`] (`roll sweep`,
//! `Model.sweep`). The CLI's options and Python's keywords are spellings of
//! these types; their defaults are the `Default`s here.

mod poincare;
mod simulate;
mod sweep;

pub use poincare::{FloquetSpec, PoincareSpec};
pub use simulate::{SimulateRun, SimulateSpec};
pub use sweep::{DEFAULT_SWEEP_STEPS, SweepOrder, SweepSpec, SweptParameter};

use crate::error::{CapsizeError, Result};
use capsize_roll::Model;
use capsize_roll::events::EventKind;
use capsize_roll::integrate::{Method, StepperOptions, Tolerances};
use capsize_roll::solve::Capsize;
use serde::{Deserialize, Serialize};

pub(crate) fn bad(name: &'static str, reason: String) -> CapsizeError {
    CapsizeError::InvalidParameter { name, reason }
}

/// The integration settings of a roll run: the error tolerances of the
/// adaptive Dormand–Prince 5(4), or RK4 with `rk4_steps` = n steps per
/// forcing period T = 2π/Ω (h = T/n), and the capsize stop.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RunSpec {
    /// Relative tolerance of the adaptive integrator (> 0).
    pub rtol: f64,
    /// Absolute tolerance (> 0).
    pub atol: f64,
    /// Fixed-step RK4 with this many steps per forcing period (≥ 1)
    /// instead of the adaptive integrator.
    pub rk4_steps: Option<usize>,
    /// Stop at capsize (a terminal event).
    pub capsize: bool,
    /// The capsize bound |x| ≥ x_cap (> 0); `None` for the model's
    /// hilltops (|x| = 1 for the cubic and seventh-order families, x = 1
    /// for the escape equation).
    pub x_cap: Option<f64>,
}

impl Default for RunSpec {
    fn default() -> Self {
        let tol = Tolerances::default();
        Self {
            rtol: tol.rtol,
            atol: tol.atol,
            rk4_steps: None,
            capsize: true,
            x_cap: None,
        }
    }
}

impl RunSpec {
    /// The error tolerances (checked: finite and > 0).
    pub fn tolerances(&self) -> Result<Tolerances> {
        Ok(Tolerances::new(self.rtol, self.atol)?)
    }

    /// The stepper: Dormand–Prince 5(4), or RK4 with h = T/n for
    /// `rk4_steps` = n (n ≥ 1) on the model's forcing period T.
    pub fn stepper(&self, model: &Model) -> Result<StepperOptions> {
        let method = match self.rk4_steps {
            None => Method::Dopri5,
            Some(0) => {
                return Err(bad(
                    "RK4 steps per period (rk4_steps)",
                    "must be >= 1, got 0".into(),
                ));
            }
            Some(n) => Method::Rk4 {
                h: model.forcing.period() / n as f64,
            },
        };
        Ok(StepperOptions {
            method,
            ..StepperOptions::default()
        })
    }

    /// The capsize stop: none unless `capsize`; else at |x| ≥ `x_cap`, or
    /// by default at the model's hilltops.
    pub fn capsize_mode(&self) -> Capsize {
        match (self.capsize, self.x_cap) {
            (false, _) => Capsize::Off,
            (true, Some(x)) => Capsize::Symmetric(x),
            (true, None) => Capsize::Default,
        }
    }

    /// Checks the tolerances, the RK4 steps (≥ 1) and x_cap (finite, > 0).
    pub fn check(&self) -> Result<()> {
        self.tolerances()?;
        if self.rk4_steps == Some(0) {
            return Err(bad(
                "RK4 steps per period (rk4_steps)",
                "must be >= 1, got 0".into(),
            ));
        }
        if let Some(x) = self.x_cap
            && self.capsize
            && !(x.is_finite() && x > 0.0)
        {
            return Err(bad("x_cap", format!("must be finite and > 0, got {x}")));
        }
        Ok(())
    }
}

/// Checks a start: y0 = (x0, ẋ0) and τ0 finite.
pub(crate) fn check_start(y0: [f64; 2], tau0: f64) -> Result<()> {
    if !(y0[0].is_finite() && y0[1].is_finite()) {
        return Err(bad(
            "initial state y0 = (x0, xdot0)",
            format!("must be finite, got ({}, {})", y0[0], y0[1]),
        ));
    }
    if !tau0.is_finite() {
        return Err(bad(
            "start time tau0",
            format!("must be finite, got {tau0}"),
        ));
    }
    Ok(())
}

/// The name of an event in results: `capsize`, or `x = v` for a crossing
/// of x through v (`xdot = v` for ẋ), the zero crossings being `x = 0`.
pub fn event_name(kind: &EventKind) -> String {
    match *kind {
        EventKind::Capsize { .. } => "capsize".to_string(),
        EventKind::Crossing {
            component, value, ..
        } => {
            let var = if component == 0 { "x" } else { "xdot" };
            format!("{var} = {value}")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use capsize_roll::events::Direction;

    #[test]
    fn rk4_takes_whole_steps_per_period() {
        let m = crate::spec::ModelSpec::default().build().unwrap();
        let run = |n| RunSpec {
            rk4_steps: n,
            ..RunSpec::default()
        };
        match run(Some(100)).stepper(&m).unwrap().method {
            // T = 2π/Ω with the default Ω.
            Method::Rk4 { h } => {
                let t = std::f64::consts::TAU / crate::spec::model::DEFAULT_OMEGA;
                assert!((h * 100.0 - t).abs() < 1e-12 * t, "{h}");
            }
            other => panic!("{other:?}"),
        }
        assert!(run(Some(0)).stepper(&m).is_err());
        assert!(run(Some(0)).check().is_err());
        assert!(matches!(
            run(None).stepper(&m).unwrap().method,
            Method::Dopri5
        ));
    }

    #[test]
    fn the_defaults_are_the_integrators() {
        let d = RunSpec::default();
        let t = Tolerances::default();
        assert_eq!((d.rtol, d.atol), (t.rtol, t.atol));
        assert_eq!(d.capsize_mode(), Capsize::Default);
        assert!(d.check().is_ok());
    }

    #[test]
    fn bad_settings_are_typed_errors() {
        let bad = [
            RunSpec {
                rtol: 0.0,
                ..RunSpec::default()
            },
            RunSpec {
                atol: f64::NAN,
                ..RunSpec::default()
            },
            RunSpec {
                x_cap: Some(-1.0),
                ..RunSpec::default()
            },
            RunSpec {
                x_cap: Some(f64::INFINITY),
                ..RunSpec::default()
            },
        ];
        for s in bad {
            assert!(
                matches!(
                    s.check(),
                    Err(CapsizeError::InvalidParameter { .. } | CapsizeError::Roll(_))
                ),
                "{s:?}"
            );
        }
        // Without the stop, x_cap is not read.
        let off = RunSpec {
            capsize: false,
            x_cap: Some(-1.0),
            ..RunSpec::default()
        };
        assert!(off.check().is_ok());
        assert_eq!(off.capsize_mode(), Capsize::Off);
        let sym = RunSpec {
            x_cap: Some(0.8),
            ..RunSpec::default()
        };
        assert_eq!(sym.capsize_mode(), Capsize::Symmetric(0.8));
        assert!(check_start([f64::NAN, 0.0], 0.0).is_err());
        assert!(check_start([0.0, 0.0], f64::INFINITY).is_err());
    }

    #[test]
    fn event_names() {
        assert_eq!(
            event_name(&EventKind::Capsize {
                x_min: -1.0,
                x_max: 1.0
            }),
            "capsize"
        );
        let c = |component, value| EventKind::Crossing {
            component,
            value,
            direction: Direction::Either,
        };
        assert_eq!(event_name(&c(0, 0.5)), "x = 0.5");
        assert_eq!(event_name(&c(0, 0.0)), "x = 0");
        assert_eq!(event_name(&c(1, -0.25)), "xdot = -0.25");
    }
}
