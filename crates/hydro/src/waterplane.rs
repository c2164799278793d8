//! The waterplane: a plane in ship coordinates, n·p = c, with the water on
//! the side n·p < c (n is the unit normal pointing out of the water).
//!
//! [P eq. 1] writes it with the analytical angles φ (heel, positive
//! to port) and θ (trim, positive by the bow) and the draught T0 on the z
//! axis: z = T0 + x·tanθ + y·tanφ. Then n ∝ (−tanθ, −tanφ, 1). For heel
//! beyond 90° the same plane family is continued as
//! n ∝ (−tanθ·cosφ, −sinφ, cosφ), which is the same normal for |φ| < 90°.

use crate::error::{HydroError, Result, finite};
use crate::math::{Vec3, unit};
use serde::{Deserialize, Serialize};

/// A waterplane n·p = c in ship coordinates (m); water where n·p < c.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Waterplane {
    /// Unit normal, pointing up out of the water, in ship axes.
    pub n: Vec3,
    /// Offset (m): the signed distance of the plane from the ship origin.
    pub c: f64,
}

/// The unnormalised normal m(φ, θ) = (−tanθ·cosφ, −sinφ, cosφ) (radians).
fn normal_direction(phi: f64, theta: f64) -> Vec3 {
    Vec3::new(-theta.tan() * phi.cos(), -phi.sin(), phi.cos())
}

impl Waterplane {
    /// A plane from a unit normal (normalised here) and an offset.
    pub fn new(n: Vec3, c: f64) -> Result<Self> {
        finite("plane offset", c)?;
        let n = unit(n).ok_or(HydroError::InvalidParameter {
            name: "plane normal",
            reason: format!("must be a finite non-zero vector, got {n:?}"),
        })?;
        Ok(Self { n, c })
    }

    /// The plane z = T0 + x·tanθ + y·tanφ: draught T0 (m) at the origin,
    /// heel φ and trim θ in degrees (|φ|, |θ| < 90).
    pub fn from_draft_heel_trim(draft: f64, heel_deg: f64, trim_deg: f64) -> Result<Self> {
        finite("draft", draft)?;
        check_angle("heel", heel_deg, 90.0)?;
        check_angle("trim", trim_deg, 90.0)?;
        let m = Vec3::new(
            -trim_deg.to_radians().tan(),
            -heel_deg.to_radians().tan(),
            1.0,
        );
        let len = m.norm();
        Ok(Self {
            n: m / len,
            c: draft / len,
        })
    }

    /// The unit normal for heel φ (any angle) at fixed trim θ in the plane of
    /// symmetry (|θ| < 90), both in radians.
    pub fn normal_at(phi: f64, theta: f64) -> Vec3 {
        normal_direction(phi, theta).normalize()
    }

    /// ∂n/∂φ and ∂n/∂θ of [`Waterplane::normal_at`], analytically:
    /// dn = (I − n nᵀ) dm / |m|.
    pub fn normal_derivatives(phi: f64, theta: f64) -> (Vec3, Vec3) {
        let m = normal_direction(phi, theta);
        let len = m.norm();
        let n = m / len;
        let dm_dphi = Vec3::new(theta.tan() * phi.sin(), -phi.cos(), -phi.sin());
        let sec2 = 1.0 / theta.cos().powi(2);
        let dm_dtheta = Vec3::new(-sec2 * phi.cos(), 0.0, 0.0);
        let project = |d: Vec3| (d - n * n.dot(&d)) / len;
        (project(dm_dphi), project(dm_dtheta))
    }

    /// The analytical angles (φ, θ) in radians of a unit normal, inverting
    /// [`Waterplane::normal_at`]: φ = atan2(−n_y, n_z·…), θ from n_x.
    pub fn angles_of(n: &Vec3) -> (f64, f64) {
        // m ∝ (−tanθ cosφ, −sinφ, cosφ): sinφ and cosφ are the last two
        // components up to a common positive factor.
        let phi = (-n.y).atan2(n.z);
        let k = (n.y * n.y + n.z * n.z).sqrt();
        let theta = if k > 0.0 {
            let cphi = phi.cos();
            // n_x = −tanθ cosφ · k  ⇒ tanθ = −n_x / (k cosφ) when cosφ ≠ 0.
            if cphi.abs() > 1e-12 {
                (-n.x / (k * cphi)).atan()
            } else {
                0.0
            }
        } else {
            (-n.x).signum() * std::f64::consts::FRAC_PI_2
        };
        (phi, theta)
    }

    /// The draught T0 on the z axis (m), defined while |φ| < 90°.
    pub fn draft_at_origin(&self) -> Option<f64> {
        (self.n.z > 1e-12).then(|| self.c / self.n.z)
    }

    /// The signed height of `p` above the plane (m).
    #[inline]
    pub fn height(&self, p: &Vec3) -> f64 {
        self.n.dot(p) - self.c
    }

    /// The in-plane frame (ξ, η): ξ is ship x projected on the plane
    /// (forward), η = n × ξ (to port when upright); (ξ, η, n) is
    /// right-handed.
    pub fn frame(&self) -> (Vec3, Vec3) {
        let xi = unit(Vec3::x() - self.n * self.n.x)
            .or_else(|| unit(Vec3::y() - self.n * self.n.y))
            .unwrap_or(Vec3::y());
        (xi, self.n.cross(&xi))
    }

    /// The same plane with the origin moved to `o`: n·(p − o) = c − n·o.
    pub fn relative_to(&self, o: &Vec3) -> Self {
        Self {
            n: self.n,
            c: self.c - self.n.dot(o),
        }
    }
}

fn check_angle(name: &'static str, deg: f64, limit: f64) -> Result<()> {
    finite(name, deg)?;
    if deg.abs() >= limit {
        return Err(HydroError::InvalidParameter {
            name,
            reason: format!("must be within ±{limit} deg for this form, got {deg}"),
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn analytic_form_matches_normal_at_and_inverts() {
        let p = Waterplane::from_draft_heel_trim(3.0, 20.0, -4.0).unwrap();
        let n = Waterplane::normal_at(20f64.to_radians(), (-4f64).to_radians());
        assert!((p.n - n).norm() < 1e-15);
        // A point on z = T0 + x tanθ + y tanφ lies on the plane.
        let (x, y) = (7.0, -2.0);
        let z = 3.0 + x * (-4f64).to_radians().tan() + y * 20f64.to_radians().tan();
        assert!(p.height(&Vec3::new(x, y, z)).abs() < 1e-14);
        for &(phi, th) in &[(0.3, 0.1), (2.5, -0.2), (-1.7, 0.05), (-3.0, 0.3)] {
            let (a, b) = Waterplane::angles_of(&Waterplane::normal_at(phi, th));
            assert!(
                (a - phi).abs() < 1e-12 && (b - th).abs() < 1e-12,
                "{phi} {th} -> {a} {b}"
            );
        }
    }

    #[test]
    fn normal_derivatives_match_finite_differences() {
        let (phi, th) = (0.7, 0.15);
        let (dp, dt) = Waterplane::normal_derivatives(phi, th);
        let h = 1e-6;
        let fp =
            (Waterplane::normal_at(phi + h, th) - Waterplane::normal_at(phi - h, th)) / (2.0 * h);
        let ft =
            (Waterplane::normal_at(phi, th + h) - Waterplane::normal_at(phi, th - h)) / (2.0 * h);
        assert!((dp - fp).norm() < 1e-9 && (dt - ft).norm() < 1e-9);
    }

    #[test]
    fn port_heel_lowers_the_port_side() {
        let p = Waterplane::from_draft_heel_trim(0.0, 10.0, 0.0).unwrap();
        // A port point at z = 0 is below the heeled plane (in the water)?
        // The plane rises to port: z = y tanφ, so (0, 1, 0) is under water.
        assert!(p.height(&Vec3::new(0.0, 1.0, 0.0)) < 0.0);
        let q = Waterplane::from_draft_heel_trim(0.0, 0.0, 5.0).unwrap();
        assert!(
            q.height(&Vec3::new(1.0, 0.0, 0.0)) < 0.0,
            "bow trim immerses the bow"
        );
    }
}
