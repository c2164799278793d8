//! The harmonic-balance response curve at a fixed forcing F: the periodic
//! response continued in Ω by pseudo-arclength through its folds, with
//! stability from the fold parity and the Hill test.

use crate::continuation::{BranchEventKind, ContinuationOptions, continue_branch};
use crate::error::{Result, RollError, finite, positive};
use crate::harmonic_balance::{HarmonicBalance, Instability};
use crate::model::Model;
use crate::numerics::check_range;
use crate::wedge::HbProblem;
use serde::{Deserialize, Serialize};

/// One point of a response curve.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ResponsePoint {
    /// Ω.
    pub omega: f64,
    /// max |x| over a period.
    pub amplitude: f64,
    /// (max x − min x)/2.
    pub half_range: f64,
    /// The mean c0 (0 for a symmetric system).
    pub mean: f64,
    /// Whether the point is (approximately) stable: an even number of folds
    /// from the start and the Hill test's sign of the start.
    pub stable: bool,
}

/// A response point as a row of the curve's table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ResponseRow {
    /// Ω.
    pub omega: f64,
    /// max |x| over a period.
    pub max_abs_x: f64,
    /// (max x − min x)/2.
    pub half_range: f64,
    /// The mean c0.
    pub mean: f64,
    /// 1 when (approximately) stable, else 0.
    pub stable: u8,
}

impl ResponsePoint {
    /// The point as a row of the curve's table.
    pub fn row(&self) -> ResponseRow {
        ResponseRow {
            omega: self.omega,
            max_abs_x: self.amplitude,
            half_range: self.half_range,
            mean: self.mean,
            stable: u8::from(self.stable),
        }
    }
}

/// A fold or instability on the response curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ResponseEvent {
    /// Fold or flip/pitchfork.
    pub kind: BranchEventKind,
    /// Ω there.
    pub omega: f64,
    /// max |x| there.
    pub amplitude: f64,
}

/// A response curve x(Ω) at fixed F.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ResponseCurve {
    /// F.
    pub f: f64,
    /// The number of harmonics N.
    pub harmonics: usize,
    /// The kind the Hill test detects.
    pub instability: Instability,
    /// The points in order along the curve.
    pub points: Vec<ResponsePoint>,
    /// Folds and instabilities along it.
    pub events: Vec<ResponseEvent>,
}

/// Continues the N-harmonic response at the model's F from Ω_min to Ω_max.
/// The start at Ω_min is reached from rest by 40 Newton steps in F.
pub fn response_curve(
    model: &Model,
    n: usize,
    omega_min: f64,
    omega_max: f64,
    max_amplitude: f64,
) -> Result<ResponseCurve> {
    check_range(omega_min, omega_max)?;
    positive("max_amplitude", max_amplitude)?;
    let f = finite("forcing F", model.forcing.f)?;
    let hb = HarmonicBalance::new(model, n)?;
    let mut z = hb.rest()?;
    for k in 1..=40 {
        hb.solve(&mut z, omega_min, f * k as f64 / 40.0).map_err(|_| RollError::NoConvergence {
            method: "harmonic balance",
            reason: format!("cannot reach F = {f} at Omega_min = {omega_min} from rest; lower Omega_min or F"),
        })?;
    }
    let pb = HbProblem {
        hb: &hb,
        fixed: f,
        in_omega: true,
    };
    let opts = ContinuationOptions {
        h0: 1e-3,
        h_max: 0.01,
        p_min: omega_min - 1e-9,
        p_max: omega_max,
        max_amplitude,
        max_steps: 20000,
        ..ContinuationOptions::default()
    };
    let branch = continue_branch(&pb, &z, omega_min, 1.0, &opts, &|_| false)?;
    let sign0 = branch.points.first().map_or(1.0, |p| p.test.signum());
    let inc0 = branch.points.first().is_none_or(|p| p.p_increasing);
    let mean_slot = hb.harmonics[0] == 0;
    let points = branch
        .points
        .iter()
        .map(|p| ResponsePoint {
            omega: p.p,
            amplitude: hb.amplitude(&p.z),
            half_range: hb.half_range(&p.z),
            mean: if mean_slot { p.z[0] } else { 0.0 },
            stable: p.p_increasing == inc0 && p.test.signum() == sign0,
        })
        .collect();
    let events = branch
        .events
        .iter()
        .map(|e| ResponseEvent {
            kind: e.kind,
            omega: e.p,
            amplitude: e.amplitude,
        })
        .collect();
    Ok(ResponseCurve {
        f,
        harmonics: n,
        instability: hb.instability(),
        points,
        events,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weak_forcing_gives_the_linear_resonance_curve() {
        let m = Model::symmetric_cubic(0.1, 1e-5, 1.0).unwrap();
        let rc = response_curve(&m, 3, 0.5, 1.5, 1.0).unwrap();
        assert!(rc.points.len() > 20 && rc.events.is_empty());
        for p in &rc.points {
            let w = p.omega;
            let lin = 1e-5 / ((1.0 - w * w).powi(2) + (0.2 * w).powi(2)).sqrt();
            assert!(
                (p.amplitude - lin).abs() < 1e-8 * lin.max(1e-5),
                "Omega={w}"
            );
        }
    }

    #[test]
    fn softening_response_folds_twice() {
        let m = Model::symmetric_cubic(0.05, 0.05, 1.0).unwrap();
        let rc = response_curve(&m, 3, 0.5, 1.3, 1.0).unwrap();
        let folds = rc
            .events
            .iter()
            .filter(|e| e.kind == BranchEventKind::Fold)
            .count();
        assert!(folds >= 2, "{:?}", rc.events);
        assert!(response_curve(&m, 3, 1.3, 0.5, 1.0).is_err());
    }
}
