//! The one bridge from a hull to the roll equation's restoring term:
//! R(x) = GZ(φ_v·x)/(GM·φ_v), from the GZ table over 0–180° of a loading's
//! upright equilibrium, with GM = GM_T there (from the waterplane).
//!
//! The curve's own slope at 0 must equal GM_T (dGZ/dφ at φ = 0 is GM for
//! any reference axis: the trim a free-trim axis adds is of second order in
//! φ). It is measured from the table, by the odd-function Richardson
//! estimate GZ'(0) ≈ (8·GZ(h) − GZ(2h))/(6h), exact for GZ = a·φ + c·φ³, and
//! reported when it differs from GM_T by more than [`GM_SLOPE_TOLERANCE`].

use crate::error::{CapsizeError, Result};
use capsize_hydro::RightingTable;
use capsize_roll::TabulatedGz;
use serde::Serialize;

/// The relative difference between GM_T and the GZ curve's slope at 0 above
/// which it is reported (mesh facets make them differ slightly).
pub const GM_SLOPE_TOLERANCE: f64 = 0.01;

/// A ship's restoring curve: the GZ table and the scaled R(x) built on it.
#[derive(Debug, Clone, Serialize)]
pub struct ShipRestoring {
    /// GZ over 0–180° from the upright equilibrium.
    pub table: RightingTable,
    /// R(x) = GZ(φ_v·x)/(GM·φ_v), the C2 spline of the table.
    pub curve: TabulatedGz,
    /// GM = GM_T at the upright equilibrium (m).
    pub gm_m: f64,
    /// The GZ curve's own slope at 0 (m/rad).
    pub slope_gm_m: f64,
    /// A sentence when the slope and GM_T differ beyond the tolerance.
    pub gm_mismatch: Option<String>,
}

impl ShipRestoring {
    /// The restoring curve of a righting table from a stable upright
    /// equilibrium (see `Hull::roll_table`).
    pub fn from_table(table: RightingTable) -> Result<Self> {
        let gm = table.gm_m().unwrap_or(f64::NAN);
        if !(gm.is_finite() && gm > 0.0) {
            return Err(CapsizeError::InvalidParameter {
                name: "loading",
                reason: format!("a roll model needs GM_T > 0 upright, got {gm}"),
            });
        }
        let slope = slope_at_zero(&table.heel_deg, &table.gz_m).unwrap_or(f64::NAN);
        let curve = TabulatedGz::from_gz(&table.heel_deg, &table.gz_m, gm).map_err(|e| {
            if no_vanishing(&table.gz_m) {
                let (i, gz_max) = table
                    .gz_m
                    .iter()
                    .copied()
                    .enumerate()
                    .fold((0, f64::NEG_INFINITY), |a, (i, g)| if g > a.1 { (i, g) } else { a });
                CapsizeError::InvalidParameter {
                    name: "GZ curve",
                    reason: format!(
                        "GZ stays positive over 0–180° (largest {gz_max:.4} m at {:.0}°), so φ_v is undefined and this loading cannot capsize in the roll model; raise KG, or cap the curve by giving a GZ table (`--model gz`) that ends at the downflooding angle",
                        table.heel_deg[i]
                    ),
                }
            } else {
                e.into()
            }
        })?;
        let rel = (slope - gm).abs() / gm;
        let gm_mismatch = (rel.is_nan() || rel > GM_SLOPE_TOLERANCE).then(|| {
            format!(
                "the GZ curve's slope at 0 is {slope:.4} m/rad, {:.1}% off GM_T = {gm:.4} m (coarse mesh or a free-trim axis that changes the trim at small heel)",
                100.0 * rel
            )
        });
        Ok(Self {
            table,
            curve,
            gm_m: gm,
            slope_gm_m: slope,
            gm_mismatch,
        })
    }

    /// The angle of vanishing stability φ_v (deg).
    pub fn phi_v_deg(&self) -> f64 {
        self.curve.phi_v.to_degrees()
    }
}

fn no_vanishing(gz: &[f64]) -> bool {
    gz.iter().skip(1).all(|&g| g > 0.0)
}

/// GZ'(0) (m/rad) from a table starting at φ = 0 with even steps h, by
/// (8·GZ(h) − GZ(2h))/(6h); `None` if the table does not start so, if
/// `gz_m` is shorter than three points, or if the slope is not finite.
pub fn slope_at_zero(heel_deg: &[f64], gz_m: &[f64]) -> Option<f64> {
    let (&h0, &h1, &h2) = (heel_deg.first()?, heel_deg.get(1)?, heel_deg.get(2)?);
    let (&g1, &g2) = (gz_m.get(1)?, gz_m.get(2)?);
    let h = (h1 - h0).to_radians();
    // A NaN step fails `h > 0.0` too.
    let even = ((h2 - h1) - (h1 - h0)).abs() <= 1e-9 * (h1 - h0).abs();
    if h0 != 0.0 || !even || h.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
        return None;
    }
    let slope = (8.0 * g1 - g2) / (6.0 * h);
    slope.is_finite().then_some(slope)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slope_estimate_is_exact_for_odd_cubics() {
        let heel: Vec<f64> = (0..=10).map(f64::from).collect();
        let gz: Vec<f64> = heel
            .iter()
            .map(|&d: &f64| {
                let p = d.to_radians();
                1.3 * p - 0.7 * p * p * p
            })
            .collect();
        let s = slope_at_zero(&heel, &gz).unwrap();
        assert!((s - 1.3).abs() < 1e-13, "{s}");
        assert!(slope_at_zero(&heel[1..], &gz[1..]).is_none());
    }

    #[test]
    fn short_mismatched_or_non_finite_tables_give_none() {
        let heel = [0.0, 1.0, 2.0, 3.0];
        assert!(slope_at_zero(&heel, &[0.0, 0.1]).is_none());
        assert!(slope_at_zero(&heel, &[]).is_none());
        assert!(slope_at_zero(&heel, &[0.0, f64::NAN, 0.2, 0.3]).is_none());
        assert!(slope_at_zero(&[0.0, f64::NAN, 2.0], &[0.0, 0.1, 0.2]).is_none());
        assert!(slope_at_zero(&[0.0, -1.0, -2.0], &[0.0, 0.1, 0.2]).is_none());
    }
}
