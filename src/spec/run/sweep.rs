//! [`SweepSpec`]: Ω or F swept up and/or down reusing the last state, the
//! steady state at each value (a bifurcation diagram; `capsize roll sweep`,
//! `Model.sweep`).

use super::{RunSpec, bad, check_start};
use crate::error::{CapsizeError, Result};
use capsize_roll::Model;
use capsize_roll::sweep::{self, SweepDirection, SweepOptions, SweepParameter, SweepResult};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// The number of values of a sweep given by its ends (`--from`, `--to`).
pub const DEFAULT_SWEEP_STEPS: usize = 200;

/// The most values of a sweep given by its ends.
const MAX_SWEEP_STEPS: usize = 1_000_000;

/// The swept parameter, written `forcing` (or `F`, `f`) and `omega` (or
/// `Omega`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SweptParameter {
    /// The forcing amplitude F.
    Forcing,
    /// The frequency ratio Ω.
    Omega,
}

impl FromStr for SweptParameter {
    type Err = CapsizeError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "forcing" | "F" | "f" => Ok(Self::Forcing),
            "omega" | "Omega" => Ok(Self::Omega),
            other => Err(bad(
                "swept parameter",
                format!("expected 'forcing' or 'omega', got {other:?}"),
            )),
        }
    }
}

impl fmt::Display for SweptParameter {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Forcing => "forcing",
            Self::Omega => "omega",
        })
    }
}

impl From<SweptParameter> for SweepParameter {
    fn from(p: SweptParameter) -> Self {
        match p {
            SweptParameter::Forcing => Self::Forcing,
            SweptParameter::Omega => Self::Omega,
        }
    }
}

/// The order the values are visited in: `up`, `down`, or `both`
/// (independently, each from the initial state).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SweepOrder {
    /// Increasing values.
    Up,
    /// Decreasing values.
    Down,
    /// Both.
    Both,
}

impl FromStr for SweepOrder {
    type Err = CapsizeError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "up" => Ok(Self::Up),
            "down" => Ok(Self::Down),
            "both" => Ok(Self::Both),
            other => Err(bad(
                "sweep direction",
                format!("expected 'up', 'down' or 'both', got {other:?}"),
            )),
        }
    }
}

impl fmt::Display for SweepOrder {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Up => "up",
            Self::Down => "down",
            Self::Both => "both",
        })
    }
}

impl From<SweepOrder> for SweepDirection {
    fn from(o: SweepOrder) -> Self {
        match o {
            SweepOrder::Up => Self::Up,
            SweepOrder::Down => Self::Down,
            SweepOrder::Both => Self::Both,
        }
    }
}

/// A sweep, with every default (those of [`SweepOptions`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SweepSpec {
    /// The integration settings.
    pub run: RunSpec,
    /// The initial state y0 = (x0, ẋ0) of the first value (of each
    /// direction).
    pub y0: [f64; 2],
    /// The swept parameter.
    pub parameter: SweptParameter,
    /// The values (at least one; see [`SweepSpec::linspace`]).
    pub values: Vec<f64>,
    /// The direction.
    pub direction: SweepOrder,
    /// The most transient forcing periods per value.
    pub transient: usize,
    /// Periods recorded per value when no period ≤ `max_period` is found.
    pub record: usize,
    /// The largest period detected (≥ 1).
    pub max_period: usize,
    /// The max-norm distance under which section points coincide (> 0).
    pub convergence: f64,
}

impl Default for SweepSpec {
    fn default() -> Self {
        let o = SweepOptions::default();
        Self {
            run: RunSpec::default(),
            y0: [0.0, 0.0],
            parameter: SweptParameter::Forcing,
            values: Vec::new(),
            direction: SweepOrder::Both,
            transient: o.transient,
            record: o.record,
            max_period: o.max_period,
            convergence: o.convergence,
        }
    }
}

impl SweepSpec {
    /// `steps` equally spaced values from `from` to `to` (both included;
    /// 1..=1e6 of them, the ends and every value finite): a + (b − a)·i/(n − 1).
    pub fn linspace(from: f64, to: f64, steps: usize) -> Result<Vec<f64>> {
        if !(1..=MAX_SWEEP_STEPS).contains(&steps) {
            return Err(bad(
                "sweep steps",
                format!("must be in 1..=1e6, got {steps}"),
            ));
        }
        if !(from.is_finite() && to.is_finite()) {
            return Err(bad(
                "sweep ends (from, to)",
                format!("must be finite, got {from}, {to}"),
            ));
        }
        // Finite ends so far apart that (b − a)·i overflows give ±∞ or NaN.
        let values = sweep::linspace(from, to, steps);
        if values.iter().any(|v| !v.is_finite()) {
            return Err(bad(
                "sweep ends (from, to)",
                format!("too far apart: the values from {from} to {to} overflow"),
            ));
        }
        Ok(values)
    }

    /// The options of [`sweep::sweep`] on `model` (checked).
    pub fn options(&self, model: &Model) -> Result<SweepOptions> {
        self.run.check()?;
        check_start(self.y0, 0.0)?;
        if self.max_period == 0 {
            return Err(bad("max_period", "must be >= 1, got 0".into()));
        }
        if !(self.convergence.is_finite() && self.convergence > 0.0) {
            return Err(bad(
                "convergence",
                format!("must be finite and > 0, got {}", self.convergence),
            ));
        }
        Ok(SweepOptions {
            tol: self.run.tolerances()?,
            stepper: self.run.stepper(model)?,
            capsize: self.run.capsize_mode(),
            transient: self.transient,
            record: self.record,
            max_period: self.max_period,
            convergence: self.convergence,
        })
    }

    /// Sweeps `model`.
    pub fn run(&self, model: &Model) -> Result<SweepResult> {
        let opts = self.options(model)?;
        Ok(sweep::sweep(
            model,
            self.parameter.into(),
            &self.values,
            self.direction.into(),
            self.y0,
            &opts,
        )?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spec::ModelSpec;

    #[test]
    fn the_defaults_are_the_librarys() {
        let m = ModelSpec::default().build().unwrap();
        assert_eq!(
            SweepSpec::default().options(&m).unwrap(),
            SweepOptions::default()
        );
    }

    #[test]
    fn names_parse_and_print_back() {
        for p in [SweptParameter::Forcing, SweptParameter::Omega] {
            assert_eq!(p.to_string().parse::<SweptParameter>().unwrap(), p);
        }
        assert_eq!(
            "F".parse::<SweptParameter>().unwrap(),
            SweptParameter::Forcing
        );
        assert_eq!(
            "Omega".parse::<SweptParameter>().unwrap(),
            SweptParameter::Omega
        );
        for o in [SweepOrder::Up, SweepOrder::Down, SweepOrder::Both] {
            assert_eq!(o.to_string().parse::<SweepOrder>().unwrap(), o);
        }
        assert!("sideways".parse::<SweepOrder>().is_err());
        assert!("zeta".parse::<SweptParameter>().is_err());
    }

    #[test]
    fn linspace_has_both_ends_and_even_steps() {
        let v = SweepSpec::linspace(0.8, 0.9, 5).unwrap();
        assert_eq!(v.len(), 5);
        assert_eq!(v[0], 0.8);
        assert!((v[4] - 0.9).abs() < 1e-15, "{}", v[4]);
        for w in v.windows(2) {
            assert!((w[1] - w[0] - 0.025).abs() < 1e-15);
        }
        assert_eq!(SweepSpec::linspace(0.8, 0.9, 1).unwrap(), [0.8]);
        assert!(SweepSpec::linspace(0.8, 0.9, 0).is_err());
        assert!(SweepSpec::linspace(0.8, 0.9, 1_000_001).is_err());
        assert!(SweepSpec::linspace(f64::NAN, 0.9, 3).is_err());
    }

    #[test]
    fn bad_values_are_typed_errors() {
        let m = ModelSpec::default().build().unwrap();
        let with = |f: &dyn Fn(&mut SweepSpec)| {
            let mut s = SweepSpec {
                values: vec![0.05],
                transient: 5,
                record: 2,
                ..SweepSpec::default()
            };
            f(&mut s);
            s
        };
        assert!(with(&|_| {}).run(&m).is_ok());
        for s in [
            with(&|s| s.values.clear()),
            with(&|s| s.max_period = 0),
            with(&|s| s.convergence = -1.0),
            with(&|s| s.y0 = [f64::NAN, 0.0]),
            with(&|s| s.run.rk4_steps = Some(0)),
        ] {
            assert!(s.run(&m).is_err(), "{s:?}");
        }
    }
}
