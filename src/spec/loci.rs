//! The capsize-threshold requests on a built roll model: the Melnikov
//! curve and criteria ([`MelnikovSpec`], `capsize melnikov`,
//! `roll.melnikov`/`melnikov_criteria`), the harmonic-balance response
//! curve ([`HbSpec`], `capsize hb`, `roll.hb_response`), the steady-state
//! wedge of one method ([`WedgeSpec`], `roll.loci`), the whole capsize
//! diagram ([`LociSpec`], `capsize loci` and the ship file's `[diagram]`),
//! the two-parameter continuation of the loci ([`TwoParameterSpec`],
//! `roll.loci_two_parameter`) and the one-harmonic loci of [SCT]
//! ([`OneHarmonicSpec`], `roll.one_harmonic_loci`).
//!
//! Each holds every default of its request and checks its fields in
//! `run()` as typed errors; the model (ẍ + D(ẋ) + R(x) = B + F cos(Ωτ + ψ0))
//! is given built ([`super::ModelSpec::build`]), as Python's `roll.Model`
//! holds it. Ak = F·φ_v/Ω² takes `phi_v_deg`, else the model's own φ_v
//! ([`Model::phi_v_for_ak`]).

use crate::diagram::{CapsizeDiagram, DiagramOptions, capsize_diagram_with, omega_grid};
use crate::error::{CapsizeError, Result};
use capsize_roll::Model;
use capsize_roll::locus::{Loci, LocusOptions, two_parameter_loci};
use capsize_roll::melnikov::{Melnikov, MelnikovMinimum, MelnikovPoint};
use capsize_roll::one_harmonic::{LocusPoint, OneHarmonic};
use capsize_roll::response::{ResponseCurve, response_curve};
use capsize_roll::separatrix::SeparatrixKind;
use capsize_roll::wedge::{LowestPoint, ResponseMethod, Wedge, WedgeOptions, wedge};
use serde::{Deserialize, Serialize};

pub use crate::diagram::DEFAULT_METHODS;

/// The capsize diagram of a model (`capsize loci`, the ship file's
/// `[diagram]`): the Melnikov curve and the wedge by each method over an Ω
/// grid, with the optional two-parameter loci and simulated escape.
pub type LociSpec = DiagramOptions;

impl DiagramOptions {
    /// The diagram of `model` (its own F and Ω are not used), reporting
    /// each part done to `progress`.
    pub fn run_with(
        &self,
        model: &Model,
        progress: crate::progress::Progress<'_>,
    ) -> Result<CapsizeDiagram> {
        capsize_diagram_with(model, self, progress)
    }

    /// [`DiagramOptions::run_with`] without progress.
    pub fn run(&self, model: &Model) -> Result<CapsizeDiagram> {
        self.run_with(model, crate::progress::NO_PROGRESS)
    }
}

fn bad(name: &'static str, reason: String) -> CapsizeError {
    CapsizeError::InvalidParameter { name, reason }
}

/// A checked `0 < lo < hi` range of Ω (both finite).
fn omega_range(name: &'static str, lo: f64, hi: f64) -> Result<()> {
    if lo.is_finite() && hi.is_finite() && lo > 0.0 && hi > lo {
        Ok(())
    } else {
        Err(bad(
            name,
            format!("need finite 0 < lo < hi, got [{lo}, {hi}]"),
        ))
    }
}

/// A finite `v > 0` ([`crate::error::positive`]).
fn positive(name: &'static str, v: f64) -> Result<()> {
    crate::error::positive(name, v).map(|_| ())
}

/// φ_v (rad) for Ak: `phi_v_deg` if given (finite, in (0°, 180°]), else the
/// model's own.
fn phi_v(model: &Model, phi_v_deg: Option<f64>) -> Result<f64> {
    Ok(model.phi_v_for_ak(phi_v_deg)?)
}

/// The Melnikov threshold of transient capsize F_M(Ω) and Ak_min(Ω) over
/// an Ω grid, with criterion 1 (its minima on [Ω_min, Ω_max]) and
/// criterion 2 (the area S = ∫Ak_min dΩ on `area`, by default the range).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MelnikovSpec {
    /// Lowest Ω (and criterion 1's lower limit).
    pub omega_min: f64,
    /// Highest Ω.
    pub omega_max: f64,
    /// Points of the grid from Ω_min to Ω_max ([`omega_grid`]).
    pub points: usize,
    /// The Ω of the curve as given, in place of the grid (Python's
    /// `roll.melnikov(model, omegas)`).
    pub omegas: Option<Vec<f64>>,
    /// φ_v (deg) for Ak; `None` for the model's own.
    pub phi_v_deg: Option<f64>,
    /// Criterion 2's interval [Ω1, Ω2]; `None` for [Ω_min, Ω_max].
    pub area: Option<[f64; 2]>,
}

impl Default for MelnikovSpec {
    /// The diagram's Ω grid ([`LociSpec`]'s default range and points), the
    /// model's φ_v, criterion 2 on the whole range.
    fn default() -> Self {
        let d = LociSpec::default();
        Self {
            omega_min: d.omega_min,
            omega_max: d.omega_max,
            points: d.points,
            omegas: None,
            phi_v_deg: None,
            area: None,
        }
    }
}

/// The Melnikov curve of a model and its criteria ([`MelnikovSpec::run`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MelnikovReport {
    /// The unperturbed separatrix's kind.
    pub separatrix: SeparatrixKind,
    /// The saddle's energy.
    pub saddle_energy: f64,
    /// ∫h2² dτ along the separatrix.
    pub integral_h2_sq: f64,
    /// ∫|h2|³ dτ.
    pub integral_abs_h2_cubed: f64,
    /// ∫h2⁴ dτ.
    pub integral_h2_fourth: f64,
    /// φ_v used for Ak (deg).
    pub phi_v_deg: f64,
    /// Criterion 1 on [Ω_min, Ω_max].
    pub criterion1: MelnikovMinimum,
    /// Criterion 2's [Ω1, Ω2].
    pub area_omegas: [f64; 2],
    /// Criterion 2: S = ∫Ak_min dΩ over it.
    pub area_s: f64,
    /// The curve.
    pub curve: Vec<MelnikovPoint>,
}

impl MelnikovSpec {
    /// Checks the fields: 0 < Ω_min < Ω_max, the grid's points (or the
    /// given Ω, finite and > 0), criterion 2's interval within (0, ∞).
    pub fn check(&self) -> Result<()> {
        omega_range("Omega range", self.omega_min, self.omega_max)?;
        if let Some([a, b]) = self.area {
            omega_range("criterion 2's [Omega1, Omega2]", a, b)?;
        }
        match &self.omegas {
            Some(w) => {
                if let Some(o) = w.iter().find(|o| !(o.is_finite() && **o > 0.0)) {
                    return Err(bad("omegas", format!("must be finite and > 0, got {o}")));
                }
            }
            None => {
                omega_grid(self.omega_min, self.omega_max, self.points)?;
            }
        }
        Ok(())
    }

    /// The Ω of the curve: as given, else the grid.
    pub fn omegas(&self) -> Result<Vec<f64>> {
        match &self.omegas {
            Some(w) => Ok(w.clone()),
            None => omega_grid(self.omega_min, self.omega_max, self.points),
        }
    }

    /// Only the curve of `model` (no criteria), with its Melnikov
    /// integrals and the φ_v (rad) of its Ak; refused where F or Ak is not
    /// finite (an Ω whose Ω² underflows).
    pub fn curve(&self, model: &Model) -> Result<(Melnikov, Vec<MelnikovPoint>, f64)> {
        self.check()?;
        let omegas = self.omegas()?;
        let pv = phi_v(model, self.phi_v_deg)?;
        let mel = Melnikov::new(model)?;
        let curve = mel.curve(&omegas, pv)?;
        // Ak = F·φ_v/Ω² over- or underflows at an Ω so small that Ω² does.
        if let Some(p) = curve
            .iter()
            .find(|p| !(p.f.is_finite() && p.ak.is_finite()))
        {
            return Err(bad(
                "omegas",
                format!(
                    "Omega = {} is too small: F = {} and Ak = F*phi_v/Omega^2 = {} are not both finite",
                    p.omega, p.f, p.ak
                ),
            ));
        }
        Ok((mel, curve, pv))
    }

    /// The curve and both criteria of `model`.
    pub fn run(&self, model: &Model) -> Result<MelnikovReport> {
        let (mel, curve, pv) = self.curve(model)?;
        let (c1, [w1, w2], s) = self.criteria_of(&mel, pv)?;
        Ok(MelnikovReport {
            separatrix: mel.separatrix.kind,
            saddle_energy: mel.separatrix.energy,
            integral_h2_sq: mel.i2,
            integral_abs_h2_cubed: mel.i3,
            integral_h2_fourth: mel.i4,
            phi_v_deg: pv.to_degrees(),
            criterion1: c1,
            area_omegas: [w1, w2],
            area_s: s,
            curve,
        })
    }

    /// Only the criteria of `model` (no curve): criterion 1 on [Ω_min,
    /// Ω_max], criterion 2's interval and area.
    pub fn criteria(&self, model: &Model) -> Result<(MelnikovMinimum, [f64; 2], f64)> {
        omega_range("Omega range", self.omega_min, self.omega_max)?;
        if let Some([a, b]) = self.area {
            omega_range("criterion 2's [Omega1, Omega2]", a, b)?;
        }
        let pv = phi_v(model, self.phi_v_deg)?;
        let mel = Melnikov::new(model)?;
        self.criteria_of(&mel, pv)
    }

    fn criteria_of(&self, mel: &Melnikov, pv: f64) -> Result<(MelnikovMinimum, [f64; 2], f64)> {
        let [w1, w2] = self.area.unwrap_or([self.omega_min, self.omega_max]);
        let c1 = mel.criterion1(self.omega_min, self.omega_max, pv)?;
        let s = mel.criterion2(w1, w2, pv)?;
        Ok((c1, [w1, w2], s))
    }
}

/// The N-harmonic response curve x(Ω) at the model's F, continued in Ω
/// from Ω_min to Ω_max until max |x| passes `max_amplitude`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct HbSpec {
    /// The number of harmonics N (1 = the one-harmonic balance).
    pub harmonics: usize,
    /// Lowest Ω.
    pub omega_min: f64,
    /// Highest Ω.
    pub omega_max: f64,
    /// The response stops when max |x| exceeds this.
    pub max_amplitude: f64,
}

impl Default for HbSpec {
    /// One harmonic over 0.4 ≤ Ω ≤ 1.5, up to max |x| = 1.2 (the diagram's
    /// escape amplitude, [`LociSpec`]).
    fn default() -> Self {
        Self {
            harmonics: 1,
            omega_min: 0.4,
            omega_max: 1.5,
            max_amplitude: LociSpec::default().max_amplitude,
        }
    }
}

/// The most harmonics a balance takes (the Hill matrices grow as (2N+1)²).
pub const MAX_HARMONICS: usize = 64;

impl HbSpec {
    /// Checks the fields: 1 ≤ N ≤ [`MAX_HARMONICS`], 0 < Ω_min < Ω_max,
    /// max_amplitude > 0.
    pub fn check(&self) -> Result<()> {
        if !(1..=MAX_HARMONICS).contains(&self.harmonics) {
            return Err(bad(
                "harmonics",
                format!("must be 1..={MAX_HARMONICS}, got {}", self.harmonics),
            ));
        }
        omega_range("Omega range", self.omega_min, self.omega_max)?;
        positive("max_amplitude", self.max_amplitude)
    }

    /// The response curve of `model`.
    pub fn run(&self, model: &Model) -> Result<ResponseCurve> {
        self.check()?;
        Ok(response_curve(
            model,
            self.harmonics,
            self.omega_min,
            self.omega_max,
            self.max_amplitude,
        )?)
    }
}

/// The steady-state wedge of one method along given Ω, with its lowest
/// point (`roll.loci`; [`LociSpec`] does every method over a grid).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WedgeSpec {
    /// The method: `hb`, `hb-N` or `shooting`.
    pub method: String,
    /// The largest F followed along each response.
    pub f_max: f64,
    /// A response beyond this max |x| counts as escaped.
    pub max_amplitude: f64,
    /// φ_v (deg) for Ak; `None` for the model's own.
    pub phi_v_deg: Option<f64>,
}

/// The default method of a single wedge: the one-harmonic balance.
pub const DEFAULT_WEDGE_METHOD: &str = "hb";

impl Default for WedgeSpec {
    /// The one-harmonic balance, with the diagram's F_max and escape
    /// amplitude ([`LociSpec`]).
    fn default() -> Self {
        let d = LociSpec::default();
        Self {
            method: DEFAULT_WEDGE_METHOD.into(),
            f_max: d.f_max,
            max_amplitude: d.max_amplitude,
            phi_v_deg: None,
        }
    }
}

/// A wedge with its lowest point and the φ_v of its Ak.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WedgeReport {
    /// The wedge along the Ω given.
    pub wedge: Wedge,
    /// Its lowest points in F and in Ak (None with fewer than 3 boundary
    /// points).
    pub lowest: Option<LowestPoint>,
    /// φ_v used for Ak (rad).
    pub phi_v: f64,
}

impl WedgeSpec {
    /// The method, parsed.
    pub fn method(&self) -> Result<ResponseMethod> {
        Ok(self.method.parse()?)
    }

    /// The continuation's options (F_max and the escape amplitude checked,
    /// the rest [`LociOptions`]' defaults, as the diagram takes them).
    pub fn loci_options(&self) -> Result<WedgeOptions> {
        positive("f_max", self.f_max)?;
        positive("max_amplitude", self.max_amplitude)?;
        Ok(WedgeOptions {
            f_max: self.f_max,
            max_amplitude: self.max_amplitude,
            ..WedgeOptions::default()
        })
    }

    /// The wedge of `model` along `omegas`, and its lowest point.
    pub fn run(&self, model: &Model, omegas: &[f64]) -> Result<WedgeReport> {
        let method = self.method()?;
        let opts = self.loci_options()?;
        let pv = phi_v(model, self.phi_v_deg)?;
        let wg = wedge(model, method, omegas, &opts)?;
        let lowest = wg.lowest_point(model, pv, &opts)?;
        Ok(WedgeReport {
            wedge: wg,
            lowest,
            phi_v: pv,
        })
    }
}

/// The fold and flip/pitchfork loci continued in two parameters (Ω, F) by
/// the extended system from seeds at given Ω, and the wedge's lowest point
/// on them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TwoParameterSpec {
    /// The one-parameter wedge that seeds the loci (method, F_max, the
    /// escape amplitude, φ_v).
    pub wedge: WedgeSpec,
    /// The Ω range the loci are continued over.
    pub omega_min: f64,
    /// Highest Ω.
    pub omega_max: f64,
    /// The largest arclength step of the continuation.
    pub h_max: f64,
}

impl Default for TwoParameterSpec {
    /// [`WedgeSpec`]'s defaults over the diagram's Ω range, with
    /// [`LocusOptions::DEFAULT_H_MAX`].
    fn default() -> Self {
        let d = LociSpec::default();
        Self {
            wedge: WedgeSpec::default(),
            omega_min: d.omega_min,
            omega_max: d.omega_max,
            h_max: LocusOptions::DEFAULT_H_MAX,
        }
    }
}

/// Two-parameter loci with the φ_v of their Ak.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TwoParameterReport {
    /// The loci and the corner.
    pub loci: Loci,
    /// φ_v used for Ak (rad).
    pub phi_v: f64,
}

impl TwoParameterSpec {
    /// The loci of `model` seeded at the Ω of `seeds`.
    pub fn run(&self, model: &Model, seeds: &[f64]) -> Result<TwoParameterReport> {
        omega_range("Omega range", self.omega_min, self.omega_max)?;
        positive("h_max", self.h_max)?;
        let method = self.wedge.method()?;
        let opts = self.wedge.loci_options()?;
        let pv = phi_v(model, self.wedge.phi_v_deg)?;
        let lopts = LocusOptions {
            h_max: self.h_max,
            ..LocusOptions::in_range(self.omega_min, self.omega_max)
        };
        Ok(TwoParameterReport {
            loci: two_parameter_loci(model, method, seeds, &opts, &lopts)?,
            phi_v: pv,
        })
    }
}

/// [SCT]'s one-harmonic loci x = x0·cos(Ωτ − θ) of a symmetric polynomial
/// model, parametrised by x0 ∈ (0, x0_max]: the two fold branches and the
/// symmetry-breaking locus.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OneHarmonicSpec {
    /// The largest amplitude x0 (< 1, the saddles).
    pub x0_max: f64,
    /// Points along x0.
    pub n: usize,
    /// The lowest Ω the symmetry-breaking locus is searched from.
    pub omega_lo: f64,
    /// The highest.
    pub omega_hi: f64,
}

impl Default for OneHarmonicSpec {
    /// x0 up to 0.99 in 200 points, Ω searched over [0.2, 2].
    fn default() -> Self {
        Self {
            x0_max: 0.99,
            n: 200,
            omega_lo: 0.2,
            omega_hi: 2.0,
        }
    }
}

/// The one-harmonic loci ([`OneHarmonicSpec::run`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OneHarmonicReport {
    /// The lower fold branch.
    pub fold_low: Vec<LocusPoint>,
    /// The upper fold branch.
    pub fold_high: Vec<LocusPoint>,
    /// The symmetry-breaking locus.
    pub symmetry_breaking: Vec<LocusPoint>,
    /// The coefficients M of the balance.
    pub m_coefficients: Vec<f64>,
}

impl OneHarmonicSpec {
    /// The loci of `model`.
    pub fn run(&self, model: &Model) -> Result<OneHarmonicReport> {
        omega_range("Omega search range", self.omega_lo, self.omega_hi)?;
        let oh = OneHarmonic::new(model)?;
        let [fold_low, fold_high] = oh.fold_locus(self.x0_max, self.n)?;
        let symmetry_breaking =
            oh.symmetry_breaking_locus(self.x0_max, self.n, self.omega_lo, self.omega_hi)?;
        Ok(OneHarmonicReport {
            fold_low,
            fold_high,
            symmetry_breaking,
            m_coefficients: oh.m.clone(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn escape() -> Model {
        super::super::ModelSpec::default().build().unwrap()
    }

    #[test]
    fn defaults_agree_between_serde_and_default() {
        let m: MelnikovSpec = serde_json::from_str("{}").unwrap();
        assert_eq!(m, MelnikovSpec::default());
        let h: HbSpec = serde_json::from_str("{}").unwrap();
        assert_eq!(h, HbSpec::default());
        let t: TwoParameterSpec = serde_json::from_str(r#"{"wedge": {}}"#).unwrap();
        assert_eq!(t, TwoParameterSpec::default());
        let o: OneHarmonicSpec = serde_json::from_str("{}").unwrap();
        assert_eq!(o, OneHarmonicSpec::default());
        // The shared defaults come from the diagram's.
        let d = LociSpec::default();
        assert_eq!(
            (m.omega_min, m.omega_max, m.points),
            (d.omega_min, d.omega_max, d.points)
        );
        assert_eq!(WedgeSpec::default().f_max, d.f_max);
        assert!(serde_json::from_str::<HbSpec>(r#"{"harmonic": 3}"#).is_err());
        assert_eq!(d.methods, ["hb", "hb-7", "shooting"]);
    }

    #[test]
    fn bad_fields_are_refused_as_typed_errors() {
        let m = escape();
        let bad_mel = [
            MelnikovSpec {
                omega_min: 1.3,
                omega_max: 0.5,
                ..MelnikovSpec::default()
            },
            MelnikovSpec {
                points: 1,
                ..MelnikovSpec::default()
            },
            MelnikovSpec {
                area: Some([0.9, f64::NAN]),
                ..MelnikovSpec::default()
            },
            MelnikovSpec {
                omegas: Some(vec![0.5, -1.0]),
                ..MelnikovSpec::default()
            },
        ];
        for s in bad_mel {
            assert!(
                matches!(s.run(&m), Err(CapsizeError::InvalidParameter { .. })),
                "{s:?}"
            );
        }
        for s in [
            HbSpec {
                harmonics: 0,
                ..HbSpec::default()
            },
            HbSpec {
                harmonics: MAX_HARMONICS + 1,
                ..HbSpec::default()
            },
            HbSpec {
                max_amplitude: f64::INFINITY,
                ..HbSpec::default()
            },
            HbSpec {
                omega_min: 0.0,
                ..HbSpec::default()
            },
        ] {
            assert!(
                matches!(s.run(&m), Err(CapsizeError::InvalidParameter { .. })),
                "{s:?}"
            );
        }
        let w = WedgeSpec {
            f_max: -0.1,
            ..WedgeSpec::default()
        };
        assert!(w.run(&m, &[0.8, 0.9]).is_err());
        let w = WedgeSpec {
            method: "hb-x".into(),
            ..WedgeSpec::default()
        };
        assert!(w.run(&m, &[0.8, 0.9]).is_err());
        let t = TwoParameterSpec {
            h_max: 0.0,
            ..TwoParameterSpec::default()
        };
        assert!(t.run(&m, &[0.8]).is_err());
        let o = OneHarmonicSpec {
            omega_lo: 2.0,
            omega_hi: 1.0,
            ..OneHarmonicSpec::default()
        };
        assert!(o.run(&m).is_err());
    }

    #[test]
    fn the_melnikov_criteria_are_the_curves_minima() {
        // Criterion 1 is the minimum of F_M over the range: a fine grid's
        // least value can be no lower than it, and comes close.
        let m = escape();
        let s = MelnikovSpec {
            points: 401,
            ..MelnikovSpec::default()
        };
        let r = s.run(&m).unwrap();
        let least = r.curve.iter().map(|p| p.f).fold(f64::INFINITY, f64::min);
        assert!(least >= r.criterion1.f_min * (1.0 - 1e-9), "{least}");
        assert!(least <= r.criterion1.f_min * (1.0 + 1e-3), "{least}");
        // The criteria alone are the same numbers.
        let (c1, w, area) = s.criteria(&m).unwrap();
        assert_eq!((c1, w, area), (r.criterion1, r.area_omegas, r.area_s));
        assert_eq!(w, [s.omega_min, s.omega_max]);
        // Criterion 2 is additive over adjacent intervals.
        let part = |a: f64, b: f64| {
            MelnikovSpec {
                area: Some([a, b]),
                ..s.clone()
            }
            .criteria(&m)
            .unwrap()
            .2
        };
        let (whole, a, b) = (part(0.6, 1.2), part(0.6, 0.9), part(0.9, 1.2));
        assert!((whole - a - b).abs() <= 1e-4 * whole, "{whole} {a} {b}");
    }

    #[test]
    fn a_given_grid_is_the_curves_grid() {
        let m = escape();
        let s = MelnikovSpec {
            omegas: Some(vec![0.7, 0.8, 0.95]),
            ..MelnikovSpec::default()
        };
        let r = s.run(&m).unwrap();
        let w: Vec<f64> = r.curve.iter().map(|p| p.omega).collect();
        assert_eq!(w, vec![0.7, 0.8, 0.95]);
        // Ak_min = F_M·φ_v/Ω² with the φ_v asked for.
        let s = MelnikovSpec {
            phi_v_deg: Some(40.0),
            ..s
        };
        let r = s.run(&m).unwrap();
        for p in &r.curve {
            let ak = p.f * 40f64.to_radians() / (p.omega * p.omega);
            assert!((p.ak - ak).abs() <= 1e-12 * ak, "{} {ak}", p.ak);
        }
        assert_eq!(r.phi_v_deg, 40.0);
    }
}
