//! [`PoincareSpec`]: the stroboscopic (Poincaré) map iterated from (τ0, y0),
//! with period detection, escape and the refined orbit's Floquet
//! multipliers (`capsize roll poincare`, `Model.poincare`); and
//! [`FloquetSpec`]: the multipliers of the orbit through one point over n
//! forcing periods (`capsize roll floquet`, `Model.floquet`).

use super::{RunSpec, bad, check_start};
use crate::error::Result;
use capsize_roll::Model;
use capsize_roll::floquet::{Complex, floquet_multipliers};
use capsize_roll::integrate::Tolerances;
use capsize_roll::poincare::{self, PoincareOptions, PoincareResult};
use serde::{Deserialize, Serialize};

/// An iteration of the stroboscopic map, with every default (those of
/// [`PoincareOptions`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PoincareSpec {
    /// The integration settings.
    pub run: RunSpec,
    /// The initial state y0 = (x0, ẋ0).
    pub y0: [f64; 2],
    /// The section phase τ0.
    pub tau0: f64,
    /// The most map iterations (forcing periods), 1..=1e8.
    pub iterations: usize,
    /// The largest period looked for, 1..=1024.
    pub max_period: usize,
    /// The max-norm distance under which section points coincide (> 0).
    pub convergence: f64,
    /// Refine a detected orbit by Newton and compute its multipliers.
    pub refine: bool,
    /// Stop at the first period found; `false` iterates all `iterations`
    /// (to draw a chaotic section), looking for no period.
    pub stop: bool,
}

impl Default for PoincareSpec {
    fn default() -> Self {
        let o = PoincareOptions::default();
        Self {
            run: RunSpec::default(),
            y0: [0.0, 0.0],
            tau0: 0.0,
            iterations: o.max_iterations,
            max_period: o.max_period,
            convergence: o.convergence,
            refine: o.refine,
            stop: true,
        }
    }
}

impl PoincareSpec {
    /// The options of [`poincare::iterate`] on `model` (checked). Without
    /// `stop`, the period looked for is 1 within f64::MIN_POSITIVE: in
    /// effect none.
    pub fn options(&self, model: &Model) -> Result<PoincareOptions> {
        self.run.check()?;
        check_start(self.y0, self.tau0)?;
        if !(self.convergence.is_finite() && self.convergence > 0.0) {
            return Err(bad(
                "convergence",
                format!("must be finite and > 0, got {}", self.convergence),
            ));
        }
        if self.max_period == 0 {
            return Err(bad("max_period", "must be >= 1, got 0".into()));
        }
        Ok(PoincareOptions {
            tol: self.run.tolerances()?,
            stepper: self.run.stepper(model)?,
            capsize: self.run.capsize_mode(),
            max_iterations: self.iterations,
            max_period: if self.stop { self.max_period } else { 1 },
            convergence: if self.stop {
                self.convergence
            } else {
                f64::MIN_POSITIVE
            },
            refine: self.refine,
        })
    }

    /// Iterates the map of `model`.
    pub fn run(&self, model: &Model) -> Result<PoincareResult> {
        let opts = self.options(model)?;
        Ok(poincare::iterate(model, self.tau0, self.y0, &opts)?)
    }
}

/// The Floquet multipliers of the orbit through y0 at phase τ0 over n
/// forcing periods (y0 not refined), with every default. Tighter
/// tolerances than a run's by default: the monodromy matrix is
/// differentiated along the orbit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FloquetSpec {
    /// The point y0 = (x0, ẋ0) on the orbit.
    pub y0: [f64; 2],
    /// The section phase τ0.
    pub tau0: f64,
    /// The forcing periods n of the orbit (1..=1024).
    pub n: usize,
    /// Relative tolerance of the integration (> 0).
    pub rtol: f64,
    /// Absolute tolerance (> 0).
    pub atol: f64,
}

impl Default for FloquetSpec {
    fn default() -> Self {
        Self {
            y0: [0.0, 0.0],
            tau0: 0.0,
            n: 1,
            rtol: 1e-10,
            atol: 1e-12,
        }
    }
}

/// Floquet multipliers μ1, μ2 and the 2×2 monodromy matrix.
pub type FloquetResult = ([Complex; 2], [[f64; 2]; 2]);

impl FloquetSpec {
    /// The multipliers and monodromy matrix of `model`'s orbit.
    pub fn run(&self, model: &Model) -> Result<FloquetResult> {
        check_start(self.y0, self.tau0)?;
        let tol = Tolerances::new(self.rtol, self.atol)?;
        Ok(floquet_multipliers(
            model, self.tau0, self.y0, self.n, &tol,
        )?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::CapsizeError;
    use crate::spec::ModelSpec;
    use capsize_roll::poincare::Outcome;

    #[test]
    fn the_defaults_are_the_librarys() {
        let m = ModelSpec::default().build().unwrap();
        let o = PoincareSpec::default().options(&m).unwrap();
        assert_eq!(o, PoincareOptions::default());
    }

    #[test]
    fn bad_values_are_typed_errors() {
        let m = ModelSpec::default().build().unwrap();
        let cases = [
            PoincareSpec {
                iterations: 0,
                ..PoincareSpec::default()
            },
            PoincareSpec {
                max_period: 0,
                ..PoincareSpec::default()
            },
            PoincareSpec {
                convergence: 0.0,
                ..PoincareSpec::default()
            },
            PoincareSpec {
                convergence: f64::NAN,
                ..PoincareSpec::default()
            },
            PoincareSpec {
                y0: [f64::NAN, 0.0],
                ..PoincareSpec::default()
            },
            PoincareSpec {
                run: RunSpec {
                    rtol: -1.0,
                    ..RunSpec::default()
                },
                ..PoincareSpec::default()
            },
        ];
        for s in cases {
            assert!(
                matches!(
                    s.run(&m),
                    Err(CapsizeError::InvalidParameter { .. } | CapsizeError::Roll(_))
                ),
                "{s:?}"
            );
        }
        for s in [
            FloquetSpec {
                n: 0,
                ..FloquetSpec::default()
            },
            FloquetSpec {
                rtol: 0.0,
                ..FloquetSpec::default()
            },
            FloquetSpec {
                y0: [0.0, f64::INFINITY],
                ..FloquetSpec::default()
            },
        ] {
            assert!(s.run(&m).is_err(), "{s:?}");
        }
    }

    #[test]
    fn without_stop_every_iteration_is_taken() {
        let m = ModelSpec::default().build().unwrap();
        let s = PoincareSpec {
            iterations: 30,
            stop: false,
            ..PoincareSpec::default()
        };
        let r = s.run(&m).unwrap();
        assert_eq!(r.points.len(), 31);
        assert_eq!(r.outcome, Outcome::NotConverged);
    }

    #[test]
    fn floquet_of_the_damped_linear_oscillator() {
        // ẍ + 2ζẋ + x = 0 (the polynomial R = x, unforced): the monodromy
        // over T = 2π/Ω is exp(A·T), its multipliers e^{(−ζ ± i√(1−ζ²))T},
        // so |μ| = e^{−ζT} and μ1·μ2 = det = e^{−2ζT} (Liouville).
        let zeta = 0.05;
        let spec = ModelSpec {
            restoring: crate::spec::RestoringSpec::Poly {
                coeffs: vec![0.0, 1.0],
            },
            zeta,
            forcing: 0.0,
            omega: 0.9,
            ..ModelSpec::default()
        };
        let m = spec.build().unwrap();
        let t = std::f64::consts::TAU / 0.9;
        let (mu, mono) = FloquetSpec::default().run(&m).unwrap();
        let det = mono[0][0] * mono[1][1] - mono[0][1] * mono[1][0];
        assert!((det - (-2.0 * zeta * t).exp()).abs() < 1e-8, "{det}");
        for z in mu {
            assert!((z.norm() - (-zeta * t).exp()).abs() < 1e-8, "{z}");
        }
        let wd = (1.0 - zeta * zeta).sqrt();
        let arg = mu[0].arg().abs();
        let want = (wd * t).rem_euclid(std::f64::consts::TAU);
        let want = if want > std::f64::consts::PI {
            std::f64::consts::TAU - want
        } else {
            want
        };
        assert!((arg - want).abs() < 1e-7, "{arg} vs {want}");
    }
}
