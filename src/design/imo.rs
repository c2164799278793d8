//! Designing against capsize at a ship's scale (issue #14): constraint (b), the IS Code 2.2 criteria met at a
//! fixed GM and φ_v; slices of the optima in ζ and φ_v; and a family of real
//! hulls placed on the (a1, a2) maps through the GZ fit.
//!
//! # Constraint (b)
//!
//! With x = φ/φ_v and R(x) = GZ(φ_v·x)/(GM·φ_v), the seventh-order design's
//! curve in metres is GZ(φ) = GM·φ_v·R(φ/φ_v) (φ_v in rad), so GZ'(0) = GM.
//! Its area to φ is
//!
//! ```text
//! A(φ) = GM·φ_v²·E(φ/φ_v),
//! E(x) = x²/2 − x⁸/8 + a1·(x⁴/4 − x⁸/8) + a2·(x⁸/8 − x⁶/6),
//! ```
//!
//! linear in (a1, a2). The IS Code 2.2 conditions become, with
//! x30 = 30°/φ_v, x40 = 40°/φ_v:
//!
//! - A(30°) ≥ 0.055 m·rad, A(40°) ≥ 0.090 m·rad, A(40°) − A(30°) ≥ 0.030
//!   m·rad: three half-planes in (a1, a2) (the a1 coefficient is > 0 and
//!   the a2 one < 0 for 0 < x < 1, so each is a2 ≤ a line rising in a1);
//! - GM·φ_v·max R over [x30, 1] ≥ 0.20 m and the angle of max R over
//!   [0, 1] ≥ 25°/φ_v;
//! - GM ≥ 0.15 m.
//!
//! The curve is the model's from 0 to φ_v (R is the capsize model only
//! there), so φ_v < 40° leaves the 0–40° areas unreached and fails. The
//! criteria are judged by the one implementation,
//! [`capsize_hydro::criteria::imo_general`], on GZ sampled from the
//! polynomial every ≤ [`IMO_STEP_DEG`]°. The constraint fixes GM and φ_v;
//! ζ (which includes GM in the scaling of [SCT], 2ζ = b/√(W·GM·I)) is the
//! options' ζ, as given.
//!
//! # Slices

use crate::error::{CapsizeError, Result, positive};
use capsize_hydro::criteria::{Criterion as ImoCriterion, imo_general};
use capsize_roll::model::Polynomial;

/// The largest heel step (deg) at which a design's GZ is sampled for the
/// IS Code criteria.
pub const IMO_STEP_DEG: f64 = 0.25;

/// The design's GZ curve at a ship's scale: heels (deg) from 0 to φ_v every
/// ≤ [`IMO_STEP_DEG`] and GZ = GM·φ_v·R(φ/φ_v) (m).
pub fn design_gz(a1: f64, a2: f64, gm_m: f64, phi_v_deg: f64) -> (Vec<f64>, Vec<f64>) {
    let n = ((phi_v_deg / IMO_STEP_DEG).ceil() as usize).max(2);
    let p = Polynomial::seventh_order_unchecked(a1, a2);
    let scale = gm_m * phi_v_deg.to_radians();
    (0..=n)
        .map(|i| {
            let x = i as f64 / n as f64;
            (phi_v_deg * x, scale * p.eval(x))
        })
        .unzip()
}

pub(super) fn check_scale(gm_m: f64, phi_v_deg: f64) -> Result<()> {
    positive("GM (m)", gm_m)?;
    if !(phi_v_deg.is_finite() && phi_v_deg > 0.0 && phi_v_deg <= 180.0) {
        return Err(CapsizeError::InvalidParameter {
            name: "phi_v",
            reason: format!("φ_v must be in (0, 180] deg, got {phi_v_deg}"),
        });
    }
    Ok(())
}

/// The IS Code 2.2 criteria of the design (a1, a2) at GM (m) and φ_v (deg),
/// by [`imo_general`] on [`design_gz`] (no downflooding angle).
pub fn imo_criteria(a1: f64, a2: f64, gm_m: f64, phi_v_deg: f64) -> Result<Vec<ImoCriterion>> {
    check_scale(gm_m, phi_v_deg)?;
    if !(a1.is_finite() && a2.is_finite()) {
        return Err(CapsizeError::InvalidParameter {
            name: "restoring curve (a1, a2)",
            reason: "a1 and a2 must be finite".into(),
        });
    }
    let (heels, gz) = design_gz(a1, a2, gm_m, phi_v_deg);
    Ok(imo_general(&heels, &gz, gm_m, None)?)
}

/// Whether the design (a1, a2) meets every IS Code 2.2 criterion at GM and
/// φ_v (false on bad input).
pub fn meets_imo(a1: f64, a2: f64, gm_m: f64, phi_v_deg: f64) -> bool {
    imo_criteria(a1, a2, gm_m, phi_v_deg).is_ok_and(|c| c.iter().all(|c| c.pass))
}

/// Constraint (b) in words.
pub fn describe_imo(gm_m: f64, phi_v_deg: f64) -> String {
    format!(
        "(b) fixed GM = {gm_m} m and φ_v = {phi_v_deg}°, with the IS Code 2.2 criteria met on GZ(φ) = GM·φ_v·R(φ/φ_v) from 0 to φ_v (areas 0–30° ≥ 0.055, 0–40° ≥ 0.090, 30–40° ≥ 0.030 m·rad; GZ ≥ 0.20 m at ≥ 30°; GZ_max at ≥ 25°; GM0 ≥ 0.15 m); ζ as given"
    )
}
