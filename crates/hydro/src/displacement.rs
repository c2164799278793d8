//! Finding the waterplane offset that displaces a given volume at a given
//! orientation: a bracketed Newton iteration on V(c), whose derivative is the
//! waterplane area, dV/dc = A_WL.
//!
//! At a fixed normal only the triangles that straddle the plane change as the
//! offset moves, so a [`Slab`] sums the triangles wholly below a window of
//! offsets once, keeps the band that may cross it, and evaluates every later
//! offset in the window from the band alone.

use crate::clip::{Cutter, Sums};
use crate::error::{HydroError, Result};
use crate::hull::{Hull, sum_band, sum_triangles};
use crate::hydrostatics::Submerged;
use crate::math::Vec3;
use crate::waterplane::Waterplane;
use rayon::prelude::*;

/// The relative tolerance on the displaced volume.
pub const VOLUME_RTOL: f64 = 1e-13;

/// A window [c_lo, c_hi] of plane offsets (hull-local) at a fixed normal,
/// with the sums of the triangles wholly under it and the band that may cut.
pub struct Slab<'h> {
    hull: &'h Hull,
    cut: Cutter,
    lo: f64,
    hi: f64,
    base: Sums,
    band: Vec<u32>,
}

impl<'h> Slab<'h> {
    /// Builds the slab for normal `n` around the ship-axis offset `c` with
    /// half-width `w` (m), in one pass over the triangles.
    pub fn new(hull: &'h Hull, n: Vec3, c: f64, w: f64) -> Self {
        let plane = Waterplane { n, c };
        let cut = hull.cutter(&plane);
        let (lo, hi) = (cut.c - w, cut.c + w);
        let tris = hull.triangles();
        let parts: Vec<(Sums, Vec<u32>)> = tris
            .par_chunks(16 * 1024)
            .enumerate()
            .map(|(k, ch)| {
                let below = Cutter { c: hi + 1.0, ..cut };
                let mut s = Sums::zero();
                let mut band = Vec::new();
                for (j, t) in ch.iter().enumerate() {
                    let (hmin, hmax) = cut.height_range(t);
                    if hmax + cut.c < lo {
                        below.triangle(t, &mut s);
                    } else if hmin + cut.c < hi {
                        band.push((k * 16 * 1024 + j) as u32);
                    }
                }
                (s, band)
            })
            .collect();
        let mut base = Sums::zero();
        let mut band = Vec::new();
        for (s, b) in &parts {
            base.add(s);
            band.extend_from_slice(b);
        }
        Self { hull, cut, lo, hi, base, band }
    }

    /// Whether the ship-axis offset `c` lies in the window.
    pub fn contains(&self, c: f64) -> bool {
        let local = c - self.cut.n.dot(&self.hull.origin());
        local >= self.lo && local <= self.hi
    }

    /// The number of triangles that may cut in this window.
    pub fn band_len(&self) -> usize {
        self.band.len()
    }

    /// The submerged state at ship-axis offset `c`, which must be in the window.
    pub fn eval(&self, c: f64) -> Submerged {
        let plane = Waterplane { n: self.cut.n, c };
        let cut = Cutter { c: c - self.cut.n.dot(&self.hull.origin()), ..self.cut };
        let s = sum_band(&cut, self.hull.triangles(), &self.band, &self.base);
        Submerged::from_sums(&s, &cut, &self.hull.origin(), &plane)
    }
}

impl Hull {
    /// Checks that a displacement volume V0 (m³) can float this hull.
    pub fn check_volume(&self, v0: f64) -> Result<()> {
        if !(v0.is_finite() && v0 > 0.0 && v0 < self.volume()) {
            return Err(HydroError::DisplacementOutOfRange { requested_m3: v0, capacity_m3: self.volume() });
        }
        Ok(())
    }

    /// The plane with unit normal `n` that displaces V0 (m³), starting from
    /// the offset `guess` if given. Returns the submerged state there.
    ///
    /// Newton on V(c) with dV/dc = A_WL, safeguarded by bisection inside the
    /// bracket [min n·p, max n·p]; converges to |V − V0| ≤ 1e-13·V_hull.
    pub fn float_at(&self, n: &Vec3, v0: f64, guess: Option<f64>) -> Result<Submerged> {
        self.check_volume(v0)?;
        let (mut lo, mut hi) = self.offset_range(n);
        let depth = hi - lo;
        let mut c = match guess {
            Some(g) if g > lo && g < hi => g,
            _ => lo + depth * (v0 / self.volume()),
        };
        let tol = VOLUME_RTOL * self.volume();
        // The window: wide enough that Newton's later steps stay in it.
        let w = 0.02 * depth;
        let mut slab: Option<Slab> = None;
        for _ in 0..200 {
            if !slab.as_ref().is_some_and(|s| s.contains(c)) {
                slab = Some(Slab::new(self, *n, c, w));
            }
            let s = slab.as_ref().map(|s| s.eval(c)).unwrap_or_else(|| self.submerged(&Waterplane { n: *n, c }));
            let f = s.volume - v0;
            if f.abs() <= tol {
                return Ok(s);
            }
            if f < 0.0 {
                lo = lo.max(c);
            } else {
                hi = hi.min(c);
            }
            let newton = if s.area > 0.0 { c - f / s.area } else { f64::NAN };
            let next = if newton.is_finite() && newton > lo && newton < hi { newton } else { 0.5 * (lo + hi) };
            if (next - c).abs() <= 1e-15 * depth.max(1.0) || hi - lo <= 1e-15 * depth.max(1.0) {
                return Ok(s);
            }
            c = next;
        }
        Err(HydroError::NoConvergence { method: "draught iteration", reason: format!("V = {v0} m³ not reached in 200 steps") })
    }

    /// The submerged state by the plain full pass (no slab), for checks.
    pub fn submerged_full(&self, plane: &Waterplane) -> Submerged {
        let cut = self.cutter(plane);
        Submerged::from_sums(&sum_triangles(&cut, self.triangles()), &cut, &self.origin(), plane)
    }
}
