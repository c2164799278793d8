//! The exact GZ curve behind a table, on which the criteria's angles are
//! refined.
//!
//! The 2.2 and 2.3 criteria read a GZ curve given at heels (a 1° table, say)
//! through its piecewise-cubic interpolant. Their areas are integrals, and
//! the interpolant's are accurate; but their angles (θ0, the intercepts of
//! lw2, the angle of GZ_max, the angle of vanishing stability) are roots and
//! maxima, and the interpolant's lie up to ~1e-4° off the curve's. With an
//! [`ExactCurve`] they are refined on the curve itself: a root in the table
//! interval whose end values (exact, they are the curve's own samples)
//! bracket it, a maximum in the interval around the table's best sample.
//! The areas keep the interpolant's integral between the refined angles.
//!
//! The library implementing the curve (a hull balanced in free trim at each
//! trial heel, say) supplies the root finder and the maximiser, so that the
//! one Illinois iteration of the code base serves every caller.

use crate::error::Result;

/// A GZ curve that can be evaluated at any heel (radians inside).
pub trait ExactCurve {
    /// GZ (m) at the heel φ (rad).
    fn gz(&self, phi: f64) -> Result<f64>;
    /// The root of GZ(φ) − `lever` between `a` and `b` (rad): the pairs are
    /// (φ, GZ(φ) − lever) at the two ends, of opposite signs (or one zero).
    fn root(&self, lever: f64, a: (f64, f64), b: (f64, f64)) -> Result<f64>;
    /// The largest GZ over [a, b] (rad), a < b, where the interior maximum
    /// is taken to lie: (φ, GZ(φ)).
    fn maximum(&self, a: f64, b: f64) -> Result<(f64, f64)>;
}

/// The stability range of a curve, refined on the exact curve.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StabilityRange {
    /// The largest GZ from the equilibrium heel to the curve's end (m).
    pub gz_max_m: f64,
    /// Its heel (deg).
    pub angle_gz_max_deg: f64,
    /// The angle of vanishing stability (deg): the first heel after the
    /// maximum where GZ falls through zero, if within the curve.
    pub angle_vanishing_deg: Option<f64>,
}

/// The GZ maximum over [`from_deg`, end] and the angle of vanishing
/// stability of the curve at `heels_deg` (increasing), read on the table,
/// then refined on `exact`: the maximum between the nodes either side of
/// the largest sample, the vanishing angle in the node interval where the
/// samples change sign. `None` when no sample from `from_deg` on is
/// positive (no positive stability).
pub fn stability_range(
    heels_deg: &[f64],
    gz_m: &[f64],
    from_deg: f64,
    exact: &dyn ExactCurve,
) -> Result<Option<StabilityRange>> {
    let idx: Vec<usize> = (0..heels_deg.len())
        .filter(|&i| heels_deg[i] >= from_deg)
        .collect();
    let Some(&imax) = idx
        .iter()
        .filter(|&&i| gz_m[i] > 0.0)
        .max_by(|&&a, &&b| gz_m[a].total_cmp(&gz_m[b]))
    else {
        return Ok(None);
    };
    let rad = |i: usize| heels_deg[i].to_radians();
    let first = idx[0];
    let last = heels_deg.len() - 1;
    let (lo, hi) = (imax.saturating_sub(1).max(first), (imax + 1).min(last));
    let (mut at, mut gz_max) = (rad(imax), gz_m[imax]);
    if lo < imax && imax < hi {
        let (x, g) = exact.maximum(rad(lo), rad(hi))?;
        if g > gz_max {
            (at, gz_max) = (x, g);
        }
    }
    let mut vanishing = None;
    for i in imax..last {
        if gz_m[i] > 0.0 && gz_m[i + 1] <= 0.0 {
            vanishing = Some(if gz_m[i + 1] == 0.0 {
                heels_deg[i + 1]
            } else {
                exact
                    .root(0.0, (rad(i), gz_m[i]), (rad(i + 1), gz_m[i + 1]))?
                    .to_degrees()
            });
            break;
        }
    }
    Ok(Some(StabilityRange {
        gz_max_m: gz_max,
        angle_gz_max_deg: at.to_degrees(),
        angle_vanishing_deg: vanishing,
    }))
}
