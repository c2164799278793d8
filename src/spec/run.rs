//! The integration settings every roll run shares: the stepper (adaptive
//! Dormand–Prince, or fixed-step RK4 with a whole number of steps per
//! forcing period), the capsize stop, and the names of events.

use crate::error::{CapsizeError, Result};
use capsize_roll::Model;
use capsize_roll::events::EventKind;
use capsize_roll::integrate::{Method, StepperOptions};
use capsize_roll::solve::Capsize;

/// The stepper: adaptive Dormand–Prince 5(4) by default, or RK4 with
/// `rk4_steps` = n steps per forcing period T = 2π/Ω, h = T/n (n ≥ 1).
pub fn stepper(model: &Model, rk4_steps: Option<usize>) -> Result<StepperOptions> {
    let method = match rk4_steps {
        None => Method::Dopri5,
        Some(0) => {
            return Err(CapsizeError::InvalidParameter {
                name: "RK4 steps per period",
                reason: "must be >= 1, got 0".into(),
            });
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

/// The capsize stop: none unless `stop`; else at |x| ≥ `x_cap`, or by
/// default at the model's hilltops.
pub fn capsize_mode(stop: bool, x_cap: Option<f64>) -> Capsize {
    match (stop, x_cap) {
        (false, _) => Capsize::Off,
        (true, Some(x)) => Capsize::Symmetric(x),
        (true, None) => Capsize::Default,
    }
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
        let s = stepper(&m, Some(100)).unwrap();
        match s.method {
            // T = 2π/Ω with the default Ω.
            Method::Rk4 { h } => {
                let t = std::f64::consts::TAU / crate::spec::model::DEFAULT_OMEGA;
                assert!((h * 100.0 - t).abs() < 1e-12 * t, "{h}");
            }
            other => panic!("{other:?}"),
        }
        assert!(stepper(&m, Some(0)).is_err());
        assert!(matches!(stepper(&m, None).unwrap().method, Method::Dopri5));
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
