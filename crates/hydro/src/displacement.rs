//! Finding the waterplane offset that displaces a given volume at a given
//! orientation: a bracketed Newton iteration on V(c), whose derivative is the
//! waterplane area, dV/dc = A_WL.

use crate::error::{HydroError, Result};
use crate::hull::Hull;
use crate::hydrostatics::Submerged;
use crate::math::Vec3;
use crate::waterplane::Waterplane;

/// How far G may lie from the hull's bounding box, in hull sizes (its
/// diagonal): a numerical safeguard (no mass of a ship lies a million hull
/// lengths away), so that GZ, l_d and GM stay finite.
pub const G_REACH: f64 = 1e6;

/// The least displacement, as a fraction of the hull's volume: below it the
/// waterplane lies within the hull's rounding of its lowest point, and its
/// stability (BM = I/∇) is not resolved.
pub const MIN_VOLUME_FRACTION: f64 = 1e-9;

/// The relative tolerance on the displaced volume.
pub const VOLUME_RTOL: f64 = 1e-13;

impl Hull {
    /// Checks that a displacement volume V0 (m³) can float this hull.
    pub fn check_volume(&self, v0: f64) -> Result<()> {
        if !(v0.is_finite() && v0 >= MIN_VOLUME_FRACTION * self.volume() && v0 < self.volume()) {
            return Err(HydroError::DisplacementOutOfRange {
                requested_m3: v0,
                least_m3: MIN_VOLUME_FRACTION * self.volume(),
                capacity_m3: self.volume(),
            });
        }
        Ok(())
    }

    /// Checks a loading built field by field: a volume this hull can float
    /// and a finite centre of gravity no lower than the hull's lowest point.
    ///
    /// KG is G's height above z = 0, which is the keel only on the built-in
    /// hulls; a mesh whose z = 0 lies above its keel takes a negative KG.
    /// What is refused is G below the keel (the hull's lowest point): the
    /// ship's mass lies inside or above its hull, never below it.
    pub fn check_load(&self, load: &crate::Loading) -> Result<()> {
        self.check_load_any_g(load)?;
        self.check_g_above_keel(&load.g)
    }

    /// G not below the keel (the hull's lowest point), to a rounding
    /// tolerance of 1e-9 of the hull's size.
    pub(crate) fn check_g_above_keel(&self, g: &crate::math::Vec3) -> Result<()> {
        let keel = self.bounds().0.z;
        let tol = 1e-9 * (self.bounds().1 - self.bounds().0).norm();
        if g.z < keel - tol {
            return Err(HydroError::InvalidParameter {
                name: "KG",
                reason: format!(
                    "G at z = {} m is {} m below the keel (the hull's lowest point, z = {keel} m); \
                     KG is measured from z = 0 and no mass lies below the hull",
                    g.z,
                    keel - g.z
                ),
            });
        }
        Ok(())
    }

    /// [`Hull::check_load`] without the keel check, for reference loadings
    /// such as the KN curves' G at the origin.
    pub(crate) fn check_load_any_g(&self, load: &crate::Loading) -> Result<()> {
        self.check_volume(load.volume)?;
        self.check_g_near(&load.g)
    }

    /// G finite and within [`G_REACH`] hull sizes of the hull's bounding
    /// box, so that arms, moments and their integrals stay finite.
    pub(crate) fn check_g_near(&self, g: &Vec3) -> Result<()> {
        for k in 0..3 {
            crate::error::finite("centre of gravity", g[k])?;
        }
        let (lo, hi) = self.bounds();
        let size = (hi - lo).norm();
        let outside = (lo - g).sup(&(g - hi)).sup(&Vec3::zeros()).norm();
        if outside > G_REACH * size {
            return Err(HydroError::InvalidParameter {
                name: "centre of gravity",
                reason: format!(
                    "G at ({}, {}, {}) m is {outside} m from the hull, more than {G_REACH} times the hull's size ({size} m)",
                    g.x, g.y, g.z
                ),
            });
        }
        Ok(())
    }

    /// The plane with unit normal `n` that displaces V0 (m³), starting from
    /// the offset `guess` if given. Returns the submerged state there.
    ///
    /// Newton on V(c) with dV/dc = A_WL, safeguarded by bisection inside the
    /// bracket [min n·p, max n·p]; converges to |V − V0| ≤ 1e-13·V_hull.
    pub fn float_at(&self, n: &Vec3, v0: f64, guess: Option<f64>) -> Result<Submerged> {
        self.float_by(
            n,
            v0,
            guess,
            self.offset_range(n),
            |p| Ok(self.submerged(p)),
        )
    }

    /// [`Hull::float_at`] for any water surface of mean level n·p = c:
    /// `submerged` gives the state for a mean plane, `range` the offsets
    /// below which the hull is dry and above which it is submerged (the
    /// wave's crests and troughs widen it). dV/dc is the area of the
    /// state's waterplane (for a wave, its horizontal projection).
    pub(crate) fn float_by(
        &self,
        n: &Vec3,
        v0: f64,
        guess: Option<f64>,
        range: (f64, f64),
        submerged: impl Fn(&Waterplane) -> Result<Submerged>,
    ) -> Result<Submerged> {
        self.check_volume(v0)?;
        let (mut lo, mut hi) = range;
        let depth = hi - lo;
        let mut c = match guess {
            Some(g) if g > lo && g < hi => g,
            _ => lo + depth * (v0 / self.volume()),
        };
        let tol = VOLUME_RTOL * self.volume();
        for _ in 0..200 {
            let s = submerged(&Waterplane { n: *n, c })?;
            let f = s.volume - v0;
            if f.abs() <= tol {
                return Ok(s);
            }
            if f < 0.0 {
                lo = lo.max(c);
            } else {
                hi = hi.min(c);
            }
            let newton = if s.area > 0.0 {
                c - f / s.area
            } else {
                f64::NAN
            };
            let next = if newton.is_finite() && newton > lo && newton < hi {
                newton
            } else {
                0.5 * (lo + hi)
            };
            if (next - c).abs() <= 1e-15 * depth.max(1.0) || hi - lo <= 1e-15 * depth.max(1.0) {
                return Ok(s);
            }
            c = next;
        }
        Err(HydroError::NoConvergence {
            method: "draught iteration",
            reason: format!("V = {v0} m³ not reached in 200 steps"),
        })
    }
}
