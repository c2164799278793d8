//! Fixed-trim righting-arm (GZ) curves, KN cross curves, the dynamic arm
//! and the curve's summary.
//!
//! At each heel φ the plane normal is n(φ, θ) at the fixed trim θ and the
//! offset displaces V0. With r = B − G and e the rotation axis (ξ, ship x
//! projected on the waterplane):
//! - GZ = e·(r × n) = r·η, positive when righting a heel to port;
//! - l_e = e·r, the distance of B from the plane of rotation through G
//!   (zero only where the trim happens to balance);
//! - BZ = −r·n, the height of G above B along n;
//! - l_d(φ) = ∫0^φ GZ dφ (m·rad).

use crate::equilibrium::Loading;
use crate::error::{HydroError, Result, finite};
use crate::hull::Hull;
use crate::math::Vec3;
use crate::waterplane::Waterplane;
use serde::{Deserialize, Serialize};

/// The righting arm GZ = e·(r × n) (m) of [P]: r = B − G, n the
/// waterplane's upward unit normal, e the unit vector of the axis of heel.
/// Positive when the couple of weight and buoyancy rights the ship. (The
/// fixed-trim curves use the same arm as r·(n × e) with n × e precomputed.)
#[inline]
pub fn righting_arm(e: &Vec3, r: &Vec3, n: &Vec3) -> f64 {
    e.dot(&r.cross(n))
}

/// One point of a GZ curve.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct GzPoint {
    /// Heel φ (deg).
    pub heel_deg: f64,
    /// Righting arm GZ (m).
    pub gz_m: f64,
    /// Trim θ (deg).
    pub trim_deg: f64,
    /// Dynamic arm l_d = ∫0^φ GZ dφ (m·rad).
    pub ld_mrad: f64,
    /// l_e = e·r: distance of B from the plane of rotation (m).
    pub le_m: f64,
    /// BZ = −r·n (m).
    pub bz_m: f64,
    /// Draught at the origin (m), while |φ| < 90°.
    pub draft_m: Option<f64>,
    /// Whether the point is longitudinally balanced (|l_e| small); a
    /// fixed-trim point is reported as it is, balanced or not.
    pub balanced: bool,
}

/// The summary of a curve over positive heel.
#[derive(Debug, Clone, Serialize, Deserialize, Default)]
pub struct GzSummary {
    /// The largest GZ (m).
    pub gz_max_m: f64,
    /// The heel of GZ_max (deg).
    pub angle_gz_max_deg: f64,
    /// The angle of vanishing stability (deg), if within the curve.
    pub angle_vanishing_deg: Option<f64>,
    /// Area under GZ from 0 to 30° (m·rad), if the curve reaches 30°.
    pub area_0_30_mrad: Option<f64>,
    /// Area from 0 to 40° (m·rad).
    pub area_0_40_mrad: Option<f64>,
    /// Area from 30 to 40° (m·rad).
    pub area_30_40_mrad: Option<f64>,
    /// GM0 (m), when the curve holds φ = 0: from the upright waterplane
    /// (KM_T − KG) for a hull's curve, else the interpolant's slope at 0.
    pub gm0_m: Option<f64>,
    /// Whether GZ is positive anywhere over positive heel. `false` means the
    /// curve has no positive stability: GZ_max and its angle then only name
    /// the least negative sample, and [`GzSummary::note`] says so.
    #[serde(default)]
    pub positive_stability: bool,
    /// What the numbers above cannot say in themselves (no positive
    /// stability), in words; `None` when there is nothing to add.
    #[serde(default)]
    pub note: Option<String>,
}

/// A GZ curve with its summary.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct GzCurve {
    /// The points, in the order of the heels asked for.
    pub points: Vec<GzPoint>,
    /// The summary.
    pub summary: GzSummary,
}

/// A GZ point as a row of the curve's table (`capsize gz --csv`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct GzRow {
    /// Heel φ (deg).
    pub heel_deg: f64,
    /// GZ (m).
    pub gz_m: f64,
    /// Trim θ (deg).
    pub trim_deg: f64,
    /// l_d (m·rad).
    pub ld_mrad: f64,
    /// l_e (m).
    pub le_m: f64,
    /// BZ (m).
    pub bz_m: f64,
}

impl GzCurve {
    /// The points as rows of the curve's table.
    pub fn rows(&self) -> Vec<GzRow> {
        self.points
            .iter()
            .map(|p| GzRow {
                heel_deg: p.heel_deg,
                gz_m: p.gz_m,
                trim_deg: p.trim_deg,
                ld_mrad: p.ld_mrad,
                le_m: p.le_m,
                bz_m: p.bz_m,
            })
            .collect()
    }
}

/// Checks a list of heel angles: finite, strictly increasing, within ±180°.
pub fn check_heels(heels_deg: &[f64]) -> Result<()> {
    if heels_deg.is_empty() {
        return Err(HydroError::InvalidParameter {
            name: "heels",
            reason: "no heel angles given".into(),
        });
    }
    for &h in heels_deg {
        finite("heel", h)?;
        if h.abs() > 180.0 {
            return Err(HydroError::InvalidParameter {
                name: "heels",
                reason: format!("heel {h} deg is outside ±180"),
            });
        }
    }
    if heels_deg.windows(2).any(|w| w[1] <= w[0]) {
        return Err(HydroError::InvalidParameter {
            name: "heels",
            reason: "heel angles must be strictly increasing".into(),
        });
    }
    Ok(())
}

impl Hull {
    /// The GZ curve at fixed trim `trim_deg` (0 = level keel) over `heels_deg`.
    pub fn gz_fixed_trim(
        &self,
        load: &Loading,
        heels_deg: &[f64],
        trim_deg: f64,
    ) -> Result<GzCurve> {
        self.check_load(load)?;
        self.gz_fixed_trim_any_g(load, heels_deg, trim_deg)
    }

    /// [`Hull::gz_fixed_trim`] for any finite G, below the keel too (the
    /// KN curves put G at the origin, whatever the mesh's datum).
    fn gz_fixed_trim_any_g(
        &self,
        load: &Loading,
        heels_deg: &[f64],
        trim_deg: f64,
    ) -> Result<GzCurve> {
        check_heels(heels_deg)?;
        finite("trim", trim_deg)?;
        if trim_deg.abs() >= 90.0 {
            return Err(HydroError::InvalidParameter {
                name: "trim",
                reason: format!("must be within ±90 deg, got {trim_deg}"),
            });
        }
        self.check_load_any_g(load)?;
        let theta = trim_deg.to_radians();
        // March outward from the heel nearest zero, warm-starting the offset.
        let mut points: Vec<Option<GzPoint>> = vec![None; heels_deg.len()];
        let start = heels_deg
            .iter()
            .enumerate()
            .min_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
            .map(|(i, _)| i)
            .unwrap_or(0);
        let (lo, hi) = self.bounds();
        let tol_le = 1e-9 * (hi - lo).norm();
        let mut upright_plane = None;
        let mut solve = |i: usize, guess: Option<f64>| -> Result<f64> {
            let phi = heels_deg[i].to_radians();
            let n = Waterplane::normal_at(phi, theta);
            let s = self.float_at(&n, load.volume, guess)?;
            if heels_deg[i] == 0.0 {
                upright_plane = Some(s.plane);
            }
            let r = s.cob - load.gravity(&n)?.0;
            let le = s.xi.dot(&r);
            points[i] = Some(GzPoint {
                heel_deg: heels_deg[i],
                gz_m: r.dot(&s.eta),
                trim_deg,
                ld_mrad: 0.0,
                le_m: le,
                bz_m: -r.dot(&n),
                draft_m: s.plane.draft_at_origin(),
                balanced: le.abs() <= tol_le,
            });
            Ok(s.plane.c)
        };
        // The guess for the next heel extrapolates the last two offsets.
        let c0 = solve(start, None)?;
        let mut last = (c0, None::<f64>);
        for i in start + 1..heels_deg.len() {
            let guess = last.1.map_or(last.0, |prev| 2.0 * last.0 - prev);
            last = (solve(i, Some(guess))?, Some(last.0));
        }
        let mut last = (c0, None::<f64>);
        for i in (0..start).rev() {
            let guess = last.1.map_or(last.0, |prev| 2.0 * last.0 - prev);
            last = (solve(i, Some(guess))?, Some(last.0));
        }
        let mut points: Vec<GzPoint> = points
            .into_iter()
            .map(|p| p.expect("every heel solved"))
            .collect();
        let heels: Vec<f64> = points.iter().map(|p| p.heel_deg.to_radians()).collect();
        let gz: Vec<f64> = points.iter().map(|p| p.gz_m).collect();
        let ld = dynamic_arm(&heels, &gz, 0.0);
        for (p, l) in points.iter_mut().zip(ld) {
            p.ld_mrad = l;
        }
        let mut summary = summarise(&heels, &gz);
        // GM0 from the upright waterplane (KM_T − KG), not the sampled slope.
        if let Some(plane) = upright_plane {
            summary.gm0_m = load.hydrostatics(&self.submerged(&plane), 1.0)?.gmt_m;
        }
        Ok(GzCurve { points, summary })
    }

    /// KN cross curves: for each displacement volume (m³), KN(φ) at level
    /// keel, i.e. the righting arm with G at the keel point (0, 0, 0).
    /// Returns one row of KN (m) per volume.
    pub fn kn_curves(&self, volumes_m3: &[f64], heels_deg: &[f64]) -> Result<Vec<Vec<f64>>> {
        if volumes_m3.is_empty() {
            return Err(HydroError::InvalidParameter {
                name: "volumes",
                reason: "no displacement volumes given".into(),
            });
        }
        check_heels(heels_deg)?;
        volumes_m3
            .iter()
            .map(|&v| {
                let load = Loading::from_volume(v, Vec3::zeros())?;
                Ok(self
                    .gz_fixed_trim_any_g(&load, heels_deg, 0.0)?
                    .points
                    .iter()
                    .map(|p| p.gz_m)
                    .collect())
            })
            .collect()
    }
}

/// Slopes of the piecewise-cubic Hermite interpolant through (x, y): the
/// three-point (quadratic) derivative, one-sided at the ends.
pub fn hermite_slopes(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    if n < 2 {
        return vec![0.0; n];
    }
    if n == 2 {
        let s = (y[1] - y[0]) / (x[1] - x[0]);
        return vec![s, s];
    }
    let d3 = |i: usize, j: usize, k: usize, at: usize| {
        // Derivative at x[at] of the quadratic through points i, j, k.
        let (x0, x1, x2) = (x[i], x[j], x[k]);
        let t = x[at];
        y[i] * ((t - x1) + (t - x2)) / ((x0 - x1) * (x0 - x2))
            + y[j] * ((t - x0) + (t - x2)) / ((x1 - x0) * (x1 - x2))
            + y[k] * ((t - x0) + (t - x1)) / ((x2 - x0) * (x2 - x1))
    };
    (0..n)
        .map(|i| {
            if i == 0 {
                d3(0, 1, 2, 0)
            } else if i == n - 1 {
                d3(n - 3, n - 2, n - 1, n - 1)
            } else {
                d3(i - 1, i, i + 1, i)
            }
        })
        .collect()
}

/// ∫ over [x_i, x_i + t·h] of the Hermite cubic on interval i.
fn hermite_integral(y0: f64, y1: f64, m0: f64, m1: f64, h: f64, t: f64) -> f64 {
    let (t2, t3, t4) = (t * t, t * t * t, t * t * t * t);
    h * (y0 * (t4 / 2.0 - t3 + t)
        + h * m0 * (t4 / 4.0 - 2.0 * t3 / 3.0 + t2 / 2.0)
        + y1 * (-t4 / 2.0 + t3)
        + h * m1 * (t4 / 4.0 - t3 / 3.0))
}

/// The cumulative integral ∫_{x0}^{x_i} y dx of the Hermite interpolant,
/// with the origin of integration at `x0` (which may lie inside the range).
pub fn dynamic_arm(x: &[f64], y: &[f64], x0: f64) -> Vec<f64> {
    let (x_u, y_u) = distinct(x, y);
    let m = hermite_slopes(&x_u, &y_u);
    let at = |v: f64| integral_to(&x_u, &y_u, &m, v);
    let base = at(x0);
    x.iter().map(|&v| at(v) - base).collect()
}

/// The points with equal neighbouring abscissae taken once (the first):
/// a heel given twice, or two heels equal once in radians (1e-324° is 0
/// rad), is one point of the interpolant, which divides by the steps.
fn distinct(x: &[f64], y: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let mut x_u = Vec::with_capacity(x.len());
    let mut y_u = Vec::with_capacity(y.len());
    for (&xi, &yi) in x.iter().zip(y) {
        if x_u.last() != Some(&xi) {
            x_u.push(xi);
            y_u.push(yi);
        }
    }
    (x_u, y_u)
}

/// ∫ from 0 to v of the Hermite interpolant through (x, y).
pub fn integral_at(x: &[f64], y: &[f64], v: f64) -> f64 {
    let (x, y) = distinct(x, y);
    let m = hermite_slopes(&x, &y);
    integral_to(&x, &y, &m, v) - integral_to(&x, &y, &m, 0.0)
}

/// ∫ from x[0] to v of the Hermite interpolant (linear beyond the ends).
fn integral_to(x: &[f64], y: &[f64], m: &[f64], v: f64) -> f64 {
    let n = x.len();
    if n == 1 {
        return y[0] * (v - x[0]);
    }
    if v <= x[0] {
        return y[0] * (v - x[0]);
    }
    let mut acc = 0.0;
    for i in 0..n - 1 {
        let h = x[i + 1] - x[i];
        if v <= x[i + 1] {
            return acc + hermite_integral(y[i], y[i + 1], m[i], m[i + 1], h, (v - x[i]) / h);
        }
        acc += hermite_integral(y[i], y[i + 1], m[i], m[i + 1], h, 1.0);
    }
    acc + y[n - 1] * (v - x[n - 1])
}

/// Evaluates the Hermite interpolant at v (inside the range).
pub fn hermite_at(x: &[f64], y: &[f64], m: &[f64], v: f64) -> f64 {
    if x.len() < 2 {
        return y.first().copied().unwrap_or(0.0);
    }
    let i = x.partition_point(|&xi| xi <= v).clamp(1, x.len() - 1) - 1;
    let h = x[i + 1] - x[i];
    let t = (v - x[i]) / h;
    let (t2, t3) = (t * t, t * t * t);
    (2.0 * t3 - 3.0 * t2 + 1.0) * y[i]
        + (t3 - 2.0 * t2 + t) * h * m[i]
        + (-2.0 * t3 + 3.0 * t2) * y[i + 1]
        + (t3 - t2) * h * m[i + 1]
}

/// The summary over the positive-heel part of a curve (heels in radians).
pub fn summarise(heels: &[f64], gz: &[f64]) -> GzSummary {
    let m = hermite_slopes(heels, gz);
    let mut s = GzSummary::default();
    let pos: Vec<usize> = (0..heels.len()).filter(|&i| heels[i] >= 0.0).collect();
    if let Some(&imax) = pos.iter().max_by(|&&a, &&b| gz[a].total_cmp(&gz[b])) {
        // Refine the maximum on the interpolant around the best sample.
        let (a, b) = (
            heels[imax.saturating_sub(1)],
            heels[(imax + 1).min(heels.len() - 1)],
        );
        let (mut best_x, mut best_y) = (heels[imax], gz[imax]);
        for k in 0..=400 {
            let v = a + (b - a) * k as f64 / 400.0;
            let g = hermite_at(heels, gz, &m, v);
            if g > best_y {
                best_x = v;
                best_y = g;
            }
        }
        s.gz_max_m = best_y;
        s.angle_gz_max_deg = best_x.to_degrees();
        // Vanishing: the first fall through zero after the maximum.
        // Values within round-off of zero count as zero (GZ(180°) of an
        // upright-symmetric hull is 1e-16, not exactly 0).
        let zero = 1e-9 * gz.iter().fold(0.0f64, |a, g| a.max(g.abs()));
        s.positive_stability = best_y > zero;
        if !s.positive_stability {
            let (a, b) = (heels[pos[0]], heels[pos[pos.len() - 1]]);
            s.note = Some(format!(
                "no positive stability: GZ ≤ 0 at every heel from {}° to {}°",
                a.to_degrees(),
                b.to_degrees()
            ));
        }
        s.angle_vanishing_deg = (imax..heels.len() - 1)
            .find(|&i| gz[i] > zero && gz[i + 1] <= zero)
            .map(|i| {
                if gz[i + 1].abs() <= zero {
                    return heels[i + 1].to_degrees();
                }
                let (mut a, mut b) = (heels[i], heels[i + 1]);
                for _ in 0..60 {
                    let mid = 0.5 * (a + b);
                    if hermite_at(heels, gz, &m, mid) > 0.0 {
                        a = mid
                    } else {
                        b = mid
                    }
                }
                (0.5 * (a + b)).to_degrees()
            });
    }
    let last = heels.last().copied().unwrap_or(0.0);
    let area = |deg: f64| {
        (heels[0] <= 0.0 && last >= deg.to_radians())
            .then(|| integral_to(heels, gz, &m, deg.to_radians()) - integral_to(heels, gz, &m, 0.0))
    };
    s.area_0_30_mrad = area(30.0);
    s.area_0_40_mrad = area(40.0);
    s.area_30_40_mrad = s.area_0_40_mrad.zip(s.area_0_30_mrad).map(|(a, b)| a - b);
    // A single point has no slope.
    s.gm0_m = heels
        .iter()
        .position(|&h| h == 0.0)
        .filter(|_| heels.len() > 1)
        .map(|i| m[i]);
    s
}

/// The largest value of the Hermite interpolant through (x, y) over
/// [a, b] (inside the range of x): (where, value). The samples inside and
/// the ends are compared, then the best is refined on a fine grid between
/// its neighbours.
pub(crate) fn max_within(x: &[f64], y: &[f64], a: f64, b: f64) -> Option<(f64, f64)> {
    if x.is_empty() || a.is_nan() || b.is_nan() || a > b {
        return None;
    }
    let m = hermite_slopes(x, y);
    let at = |v: f64| hermite_at(x, y, &m, v);
    let mut cands: Vec<f64> = vec![a, b];
    cands.extend(x.iter().copied().filter(|&v| v > a && v < b));
    let (mut bx, mut by) = (a, at(a));
    for &v in &cands {
        let g = at(v);
        if g > by {
            bx = v;
            by = g;
        }
    }
    // Refine between the neighbouring candidates.
    let lo = cands.iter().copied().filter(|&v| v < bx).fold(a, f64::max);
    let hi = cands.iter().copied().filter(|&v| v > bx).fold(b, f64::min);
    for k in 0..=400 {
        let v = lo + (hi - lo) * k as f64 / 400.0;
        let g = at(v);
        if g > by {
            bx = v;
            by = g;
        }
    }
    Some((bx, by))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_heel_given_twice_is_one_point_of_the_dynamic_arm() {
        // 5e-324° is 0 rad: the table has the heel 0 twice.
        let x = [0.0, 5e-324f64.to_radians(), 0.5, 1.0];
        let y = [0.0, 0.0, 0.5f64.sin(), 1.0f64.sin()];
        let ld = dynamic_arm(&x, &y, 0.0);
        assert!(ld.iter().all(|l| l.is_finite()), "{ld:?}");
        let once = dynamic_arm(&[0.0, 0.5, 1.0], &[0.0, 0.5f64.sin(), 1.0f64.sin()], 0.0);
        assert_eq!((ld[0], ld[2], ld[3]), (once[0], once[1], once[2]));
        assert!(integral_at(&x, &y, 0.7).is_finite());
    }

    #[test]
    fn dynamic_arm_of_a_sine_converges_to_one_minus_cosine() {
        let errors: Vec<f64> = [19usize, 37, 73]
            .iter()
            .map(|&n| {
                let x: Vec<f64> = (0..n)
                    .map(|i| std::f64::consts::PI * i as f64 / (n - 1) as f64)
                    .collect();
                let y: Vec<f64> = x.iter().map(|v| v.sin()).collect();
                let ld = dynamic_arm(&x, &y, 0.0);
                x.iter()
                    .zip(&ld)
                    .map(|(xi, l)| (l - (1.0 - xi.cos())).abs())
                    .fold(0.0, f64::max)
            })
            .collect();
        // Third order at least: halving the step divides the error by > 6.
        assert!(
            errors[0] / errors[1] > 6.0 && errors[1] / errors[2] > 6.0,
            "{errors:?}"
        );
        assert!(errors[2] < 2e-6, "{errors:?}");
    }

    #[test]
    fn summary_of_a_sine_curve() {
        let x: Vec<f64> = (0..=36).map(|i| (5.0 * i as f64).to_radians()).collect();
        let y: Vec<f64> = x.iter().map(|v| 0.5 * (2.0 * v).sin()).collect();
        let s = summarise(&x, &y);
        assert!((s.angle_gz_max_deg - 45.0).abs() < 0.05);
        assert!((s.gz_max_m - 0.5).abs() < 1e-5);
        assert!((s.angle_vanishing_deg.unwrap() - 90.0).abs() < 1e-3);
        let exact30 = 0.25 * (1.0 - (60f64).to_radians().cos());
        assert!((s.area_0_30_mrad.unwrap() - exact30).abs() < 1e-5);
        assert!((s.gm0_m.unwrap() - 1.0).abs() < 2e-2);
    }

    /// GM0 of a box sampled every 10° is the exact KB + B²/(12T) − KG, not
    /// the sampled slope (which is 9% low at this step).
    #[test]
    fn gm0_is_the_upright_metacentric_height() {
        let hull = Hull::from_spec_or_path("box:L=40,B=10,D=10").unwrap();
        // Draft 5 m: KB 2.5, BM 100/60, KG 4.
        let load = Loading::from_volume(2000.0, Vec3::new(0.0, 0.0, 4.0)).unwrap();
        let heels: Vec<f64> = (0..=9).map(|k| 10.0 * f64::from(k)).collect();
        let curve = hull.gz_fixed_trim(&load, &heels, 0.0).unwrap();
        let exact = 2.5 + 100.0 / 60.0 - 4.0;
        let gm0 = curve.summary.gm0_m.unwrap();
        assert!((gm0 - exact).abs() < 1e-9 * exact, "{gm0} vs {exact}");
        // The sampled slope differs: the summary does not use it.
        let x: Vec<f64> = heels.iter().map(|h| h.to_radians()).collect();
        let y: Vec<f64> = curve.points.iter().map(|p| p.gz_m).collect();
        let sampled = summarise(&x, &y).gm0_m.unwrap();
        assert!((sampled - exact).abs() > 1e-3, "{sampled}");
    }
}
