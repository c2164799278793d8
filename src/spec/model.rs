//! [`ModelSpec`]: the scaled roll model
//! ẍ + 2ζẋ + d2|ẋ|ẋ + d3ẋ³ + R(x) = B + F cos(Ωτ + ψ0)
//! as the CLI's `--model …` options, Python's `roll.Model` constructors and
//! a file give it: the restoring family ([`RestoringSpec`]), an optional
//! polynomial fit of a tabulated curve, the damping, the bias and the
//! forcing.

use super::fit::FitKind;
use super::hull::HullSpec;
use super::pairs::read_pairs;
use crate::error::{CapsizeError, Result};
use crate::restoring::slope_at_zero;
use crate::ship::ShipLoading;
use capsize_hydro::Axis;
use capsize_roll::{Damping, Forcing, Model, Polynomial, Restoring, TabulatedGz};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// The default linear damping ratio ζ.
pub const DEFAULT_ZETA: f64 = 0.05;
/// The default scaled forcing amplitude F (the escape equation's demo value).
pub const DEFAULT_FORCING: f64 = 0.06;
/// The default frequency ratio Ω = ω/ω0 (the escape equation's demo value).
pub const DEFAULT_OMEGA: f64 = 0.85;
/// The forcing of an unforced model, F = 0 (Python's default for every
/// family but the escape equation).
pub const UNFORCED_FORCING: f64 = 0.0;
/// The frequency ratio of an unforced model, Ω = 1.
pub const UNFORCED_OMEGA: f64 = 1.0;
/// The default seventh-order coefficient a1 (of x³).
pub const DEFAULT_A1: f64 = 1.5;
/// The default seventh-order coefficient a2 (of −x⁵).
pub const DEFAULT_A2: f64 = 1.0;
/// How far a given GM may differ from a GZ table's own slope at 0 (a
/// fraction of the slope) before the table is refused: a GM that far off
/// scales R(x) with the wrong stiffness.
pub const GM_TABLE_TOLERANCE: f64 = 0.25;

/// The restoring term R(x) of the scaled equation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum RestoringSpec {
    /// The escape equation, R(x) = x − x² (hilltop at x = 1).
    Escape,
    /// The symmetric cubic, R(x) = x − x³ (saddles at ±1).
    Cubic,
    /// The seventh-order family x + a1·x³ − a2·x⁵ + (−1 − a1 + a2)·x⁷ of
    /// [SCT], admissible (a1, a2) only ([`seventh_order`]).
    Seventh {
        /// a1 (x³).
        #[serde(default = "a1")]
        a1: f64,
        /// a2 (−x⁵).
        #[serde(default = "a2")]
        a2: f64,
    },
    /// A polynomial R(x) = Σ c_k·x^k with c0 = 0 and c1 = 1
    /// ([`Polynomial::scaled`]).
    Poly {
        /// c0, c1, c2, …
        coeffs: Vec<f64>,
    },
    /// A tabulated GZ curve with its GM: from a file of `heel_deg,gz_m`
    /// rows, or from the arrays. GM must be within
    /// [`GM_TABLE_TOLERANCE`] of the table's own slope at 0 (when the
    /// table starts at 0 with even steps).
    Gz {
        /// A file of `heel_deg,gz_m` rows ([`read_pairs`]); or give the arrays.
        #[serde(default)]
        file: Option<PathBuf>,
        /// Heel φ (deg).
        #[serde(default)]
        heel_deg: Vec<f64>,
        /// GZ (m).
        #[serde(default)]
        gz_m: Vec<f64>,
        /// GM (m).
        gm_m: f64,
    },
    /// The GZ curve of a hull at a loading, over 0–180° from its upright
    /// equilibrium about `axis`, scaled by GM_T there
    /// ([`crate::Ship::restoring`]).
    Hull {
        /// The hull and the water.
        hull: HullSpec,
        /// Its loading (TCG must be 0 for the roll model).
        loading: ShipLoading,
        /// The GZ curve's reference axis (default: the trim held).
        #[serde(default = "fixed")]
        axis: Axis,
    },
}

fn a1() -> f64 {
    DEFAULT_A1
}
fn a2() -> f64 {
    DEFAULT_A2
}
fn fixed() -> Axis {
    crate::ship::DEFAULT_AXIS
}

impl Default for RestoringSpec {
    /// The escape equation.
    fn default() -> Self {
        Self::Escape
    }
}

impl RestoringSpec {
    /// The family's name, as the CLI's `--model` spells it.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Escape => "escape",
            Self::Cubic => "cubic",
            Self::Seventh { .. } => "seventh",
            Self::Poly { .. } => "poly",
            Self::Gz { .. } => "gz",
            Self::Hull { .. } => "hull",
        }
    }

    /// The tabulated curve of a `gz` or `hull` restoring.
    pub fn table(&self) -> Result<TabulatedGz> {
        match self {
            Self::Gz {
                file,
                heel_deg,
                gz_m,
                gm_m,
            } => {
                let (heel, gz, what) = match (file, heel_deg.is_empty() && gz_m.is_empty()) {
                    (Some(path), true) => {
                        let (h, g) = read_pairs(path, "heel_deg,gz_m")?;
                        (h, g, path.display().to_string())
                    }
                    (None, false) => (heel_deg.clone(), gz_m.clone(), "the GZ table".into()),
                    _ => {
                        return Err(CapsizeError::InvalidParameter {
                            name: "GZ table",
                            reason: "give a file of heel_deg,gz_m rows or the heel_deg and gz_m arrays, one of them".into(),
                        });
                    }
                };
                check_gm_against_table(*gm_m, &heel, &gz, &what)?;
                Ok(TabulatedGz::from_gz(&heel, &gz, *gm_m)?)
            }
            Self::Hull {
                hull,
                loading,
                axis,
            } => Ok(hull.ship(*loading)?.restoring(*axis)?.curve),
            _ => Err(CapsizeError::InvalidParameter {
                name: "model",
                reason: format!(
                    "a tabulated curve needs a gz or hull model, not {}",
                    self.name()
                ),
            }),
        }
    }
}

/// Refuses a GM that differs from the table's own slope at 0 by more than
/// [`GM_TABLE_TOLERANCE`] of it, when the table starts at 0 with even steps
/// (else there is no slope to check against). `what` names the table.
pub fn check_gm_against_table(gm: f64, heel_deg: &[f64], gz_m: &[f64], what: &str) -> Result<()> {
    if heel_deg.len() != gz_m.len() {
        return Ok(()); // TabulatedGz::from_gz refuses it, naming both lengths.
    }
    if let Some(slope) = slope_at_zero(heel_deg, gz_m)
        && slope.is_finite()
        && (gm - slope).abs() > GM_TABLE_TOLERANCE * slope.abs()
    {
        return Err(CapsizeError::InvalidParameter {
            name: "GM",
            reason: format!(
                "GM {gm} m disagrees with the slope of {what} at 0, {slope:.4} m/rad (more than {:.0}%): give the GM of this curve",
                100.0 * GM_TABLE_TOLERANCE
            ),
        });
    }
    Ok(())
}

/// The scaled roll model: restoring, fit, damping, bias and forcing.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ModelSpec {
    /// The restoring family.
    pub restoring: RestoringSpec,
    /// For a `gz` or `hull` restoring: replace the table by its least
    /// squares fit on 0 ≤ x ≤ 1 ([`FitKind`]).
    pub fit: Option<FitKind>,
    /// The linear damping ratio ζ (the term 2ζẋ).
    pub zeta: f64,
    /// The quadratic damping coefficient d2 of |ẋ|ẋ.
    pub d2: f64,
    /// The cubic damping coefficient d3 of ẋ³.
    pub d3: f64,
    /// The constant bias B (a steady heeling moment, scaled).
    pub bias: f64,
    /// The scaled forcing amplitude F.
    pub forcing: f64,
    /// The frequency ratio Ω = ω/ω0.
    pub omega: f64,
    /// The forcing phase ψ0 (deg).
    pub psi0_deg: f64,
}

impl Default for ModelSpec {
    /// The escape equation with ζ = [`DEFAULT_ZETA`], F = [`DEFAULT_FORCING`],
    /// Ω = [`DEFAULT_OMEGA`], no bias, no nonlinear damping, ψ0 = 0.
    fn default() -> Self {
        Self {
            restoring: RestoringSpec::Escape,
            fit: None,
            zeta: DEFAULT_ZETA,
            d2: 0.0,
            d3: 0.0,
            bias: 0.0,
            forcing: DEFAULT_FORCING,
            omega: DEFAULT_OMEGA,
            psi0_deg: 0.0,
        }
    }
}

/// A built model and, for a fitted table, the table's φ_v (deg), which Ak
/// keeps.
#[derive(Debug, Clone)]
pub struct BuiltModel {
    /// The checked model.
    pub model: Model,
    /// φ_v (deg) of the table a fitted model came from.
    pub fitted_phi_v_deg: Option<f64>,
}

impl ModelSpec {
    /// Builds and checks the model.
    pub fn build(&self) -> Result<Model> {
        Ok(self.build_with_fit()?.model)
    }

    /// [`ModelSpec::build`], with the φ_v of a fitted table.
    pub fn build_with_fit(&self) -> Result<BuiltModel> {
        if self.fit.is_some()
            && !matches!(
                self.restoring,
                RestoringSpec::Gz { .. } | RestoringSpec::Hull { .. }
            )
        {
            return Err(CapsizeError::InvalidParameter {
                name: "fit",
                reason: format!(
                    "a fit needs a gz or hull model, not {}",
                    self.restoring.name()
                ),
            });
        }
        let mut fitted_phi_v_deg = None;
        let restoring = match &self.restoring {
            RestoringSpec::Escape => Restoring::Polynomial(Polynomial::escape()),
            RestoringSpec::Cubic => Restoring::Polynomial(Polynomial::symmetric_cubic()),
            RestoringSpec::Seventh { a1, a2 } => Restoring::Polynomial(seventh_order(*a1, *a2)?),
            RestoringSpec::Poly { coeffs } => {
                if coeffs.is_empty() {
                    return Err(CapsizeError::InvalidParameter {
                        name: "polynomial coefficients",
                        reason: "give c0, c1, ... of R(x)".into(),
                    });
                }
                Restoring::Polynomial(Polynomial::scaled(coeffs.clone())?)
            }
            RestoringSpec::Gz { .. } | RestoringSpec::Hull { .. } => {
                let t = self.restoring.table()?;
                match self.fit {
                    Some(kind) => {
                        fitted_phi_v_deg = Some(t.phi_v.to_degrees());
                        Restoring::Polynomial(kind.polynomial(&t)?)
                    }
                    None => Restoring::Tabulated(t),
                }
            }
        };
        Ok(BuiltModel {
            model: self.build_with(restoring)?,
            fitted_phi_v_deg,
        })
    }

    /// The model of this spec's damping, bias and forcing on a restoring
    /// term already built (such as the curve of a hull given as a mesh
    /// rather than a [`HullSpec`]); `restoring` and `fit` are not used.
    pub fn build_with(&self, restoring: Restoring) -> Result<Model> {
        let damping = Damping::from_ratio(self.zeta, self.d2, self.d3);
        let forcing = Forcing {
            f: self.forcing,
            omega: self.omega,
            psi0: self.psi0_deg.to_radians(),
        };
        Ok(Model::new(restoring, damping, self.bias, forcing)?)
    }
}

/// The seventh-order curve R(x) = x + a1·x³ − a2·x⁵ + (−1 − a1 + a2)·x⁷,
/// refused by [`capsize_roll::seventh::admissible`] if it is not a capsize model: the one check of
/// every (a1, a2) a user gives (the CLI's `--model seventh`, Python's
/// `Model.seventh_order`, the design commands).
pub fn seventh_order(
    a1: f64,
    a2: f64,
) -> std::result::Result<capsize_roll::Polynomial, capsize_roll::seventh::Inadmissible> {
    capsize_roll::seventh::admissible(a1, a2)?;
    Ok(capsize_roll::Polynomial::seventh_order_unchecked(a1, a2))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// GZ = GM·sin φ·(1 − φ/φ_v)-like table every degree from 0 with slope GM.
    fn table(gm: f64) -> (Vec<f64>, Vec<f64>) {
        let heel: Vec<f64> = (0..=90).map(f64::from).collect();
        let gz = heel
            .iter()
            .map(|d: &f64| {
                let p = d.to_radians();
                gm * p * (1.0 - p / 1.2)
            })
            .collect();
        (heel, gz)
    }

    #[test]
    fn gm_far_from_the_tables_slope_is_refused() {
        let (h, g) = table(0.5);
        // Slope at 0 is 0.5 m/rad: 0.6 (20% off) passes, 0.65 (30%) and 0.3 fail.
        assert!(check_gm_against_table(0.6, &h, &g, "t").is_ok());
        for gm in [0.65, 0.3, 10.0] {
            let e = check_gm_against_table(gm, &h, &g, "t").unwrap_err();
            assert!(e.to_string().contains("25%"), "{e}");
        }
        let spec = ModelSpec {
            restoring: RestoringSpec::Gz {
                file: None,
                heel_deg: h,
                gz_m: g,
                gm_m: 10.0,
            },
            ..ModelSpec::default()
        };
        assert!(spec.build().is_err());
    }

    #[test]
    fn defaults_agree_between_serde_and_default() {
        let s: ModelSpec = serde_json::from_str("{}").unwrap();
        assert_eq!(s, ModelSpec::default());
        let s: ModelSpec = serde_json::from_str(r#"{"restoring": {"kind": "seventh"}}"#).unwrap();
        assert_eq!(
            s.restoring,
            RestoringSpec::Seventh {
                a1: DEFAULT_A1,
                a2: DEFAULT_A2
            }
        );
    }

    #[test]
    fn the_model_carries_the_spec() {
        let spec = ModelSpec {
            zeta: 0.1,
            psi0_deg: 90.0,
            forcing: 0.2,
            omega: 0.7,
            bias: 0.01,
            ..ModelSpec::default()
        };
        let m = spec.build().unwrap();
        // Damping.linear holds 2ζ.
        assert_eq!(m.damping.linear, 0.2);
        assert_eq!(m.forcing.f, 0.2);
        assert_eq!(m.forcing.omega, 0.7);
        assert!((m.forcing.psi0 - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        assert_eq!(m.bias, 0.01);
        // Escape: R(x) = x − x².
        assert!((m.restoring.eval(0.5) - 0.25).abs() < 1e-15);
    }

    #[test]
    fn inadmissible_and_unscaled_restorings_are_refused() {
        let bad = [
            RestoringSpec::Seventh { a1: 0.0, a2: 3.5 },
            RestoringSpec::Poly { coeffs: vec![] },
            RestoringSpec::Poly {
                coeffs: vec![0.1, 1.0, -1.0],
            },
            RestoringSpec::Poly {
                coeffs: vec![0.0, 2.0, -1.0],
            },
        ];
        for r in bad {
            let s = ModelSpec {
                restoring: r.clone(),
                ..ModelSpec::default()
            };
            assert!(s.build().is_err(), "{r:?}");
        }
        let fit_of_escape = ModelSpec {
            fit: Some(FitKind::Seventh),
            ..ModelSpec::default()
        };
        assert!(fit_of_escape.build().is_err());
    }
}
