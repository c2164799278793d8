//! The submerged part of a hull under a piecewise-planar surface, exactly.
//!
//! The surface is Z = c + ζ(s) over the along-wave coordinate s = w·p, with
//! ζ linear between nodes s_j = s0 + j·Δ: a continuous ruled surface made of
//! planar strips. The water is where g(p) = Z − c − ζ(s) < 0 (a point on the
//! surface counts as dry, as in calm water).
//!
//! # Why no cap is needed
//!
//! The solid W under the surface is bounded by the wetted hull S_w and the
//! cap C on the surface. Take the fields F₁ = g·e_Z, F₂ = (h·p)·g·e_Z for a
//! horizontal h, and F₃ = ½(Z² − (c + ζ)²)·e_Z. Since ζ does not depend on Z,
//! div F₁ = 1, div F₂ = h·p, div F₃ = Z, and all three vanish on C (g = 0
//! there). They are continuous across the strips' boundaries (ζ is), so the
//! divergence theorem over W needs only S_w:
//!
//!   V = ∫_{S_w} g·N_Z dS,  ∫_W p dV = ∫_{S_w} (p·g − e_Z·g²/2)·N_Z dS,
//!
//! with N the hull's outward normal (the second from F₂ for the horizontal
//! part and F₃ = (g·Z − g²/2)·e_Z for the vertical). Within one strip g is
//! linear in p, so on each planar piece of S_w the integrands are
//! polynomials of degree 1 and 2, integrated exactly by the centroid rule
//! and the edge-midpoint rule. Each triangle is split at the strip
//! boundaries it crosses and each part clipped by its strip's plane, so the
//! result is exact for the piecewise-planar surface (up to round-off).
//!
//! The horizontal projection of the cap (the waterplane in a wave) follows
//! the same way from fields f(X, Y)·e_Z, divergence-free:
//! ∫_C f·N_Z dS = −∫_{S_w} f·N_Z dS, for f = 1, X, Y, X², XY, Y²: its area
//! A_WL (dV/dc, Newton's derivative for the draught), its centre F and its
//! second moments about F (the metacentric radius, and Newton's derivative
//! for the trim as in calm water).

use super::WaveError;
use crate::hull::Hull;
use crate::hydrostatics::Submerged;
use crate::math::Vec3;
use crate::waterplane::Waterplane;

/// A continuous piecewise-linear surface n·p = c + ζ(w·p) in ship axes.
#[derive(Debug, Clone, PartialEq)]
pub struct PiecewiseSurface {
    /// The vertical (unit, up, out of the water).
    pub n: Vec3,
    /// The along-wave direction (unit, horizontal: w·n = 0).
    pub w: Vec3,
    /// The mean level: the plane n·p = c (m).
    pub c: f64,
    /// s = w·p of the first node (m).
    pub s0: f64,
    /// The node spacing Δ (m).
    pub ds: f64,
    /// The elevations ζ_j above the mean level at the nodes (m); at least 2.
    pub zeta: Vec<f64>,
}

/// Raw sums over the wetted pieces, hull-local (see the module docs).
#[derive(Debug, Clone, Copy)]
struct WaveSums {
    vol: f64,
    /// ∫ p·g·N_Z dS.
    pg: [f64; 3],
    /// ∫ g²·N_Z dS.
    gg: f64,
    wet: f64,
    /// −∫ N_Z dS and −∫ (X, Y, X², XY, Y²)·N_Z dS: the projected cap.
    area: f64,
    sx: f64,
    sy: f64,
    sxx: f64,
    sxy: f64,
    syy: f64,
    wet_pieces: u64,
    dry_pieces: u64,
    x_range: [f64; 2],
    y_range: [f64; 2],
}

impl WaveSums {
    fn zero() -> Self {
        Self {
            vol: 0.0,
            pg: [0.0; 3],
            gg: 0.0,
            wet: 0.0,
            area: 0.0,
            sx: 0.0,
            sy: 0.0,
            sxx: 0.0,
            sxy: 0.0,
            syy: 0.0,
            wet_pieces: 0,
            dry_pieces: 0,
            x_range: [f64::INFINITY, f64::NEG_INFINITY],
            y_range: [f64::INFINITY, f64::NEG_INFINITY],
        }
    }

    fn add(&mut self, o: &Self) {
        self.vol += o.vol;
        for k in 0..3 {
            self.pg[k] += o.pg[k];
        }
        self.gg += o.gg;
        self.wet += o.wet;
        self.area += o.area;
        self.sx += o.sx;
        self.sy += o.sy;
        self.sxx += o.sxx;
        self.sxy += o.sxy;
        self.syy += o.syy;
        self.wet_pieces += o.wet_pieces;
        self.dry_pieces += o.dry_pieces;
        self.x_range = [
            self.x_range[0].min(o.x_range[0]),
            self.x_range[1].max(o.x_range[1]),
        ];
        self.y_range = [
            self.y_range[0].min(o.y_range[0]),
            self.y_range[1].max(o.y_range[1]),
        ];
    }
}

/// A convex planar polygon (a triangle cut by at most three planes).
#[derive(Clone, Copy)]
struct Poly {
    p: [Vec3; 8],
    len: usize,
}

impl Poly {
    fn empty() -> Self {
        Self {
            p: [Vec3::zeros(); 8],
            len: 0,
        }
    }
    #[inline]
    fn push(&mut self, v: Vec3) {
        self.p[self.len] = v;
        self.len += 1;
    }
}

/// Splits a convex polygon by the affine function f into its parts where
/// f < 0 and f ≥ 0. Crossing points are computed from the f < 0 end, so a
/// shared edge gets the same point in both parts.
#[inline]
fn split(poly: &Poly, f: impl Fn(&Vec3) -> f64) -> (Poly, Poly, [Option<Vec3>; 2]) {
    let (mut neg, mut pos) = (Poly::empty(), Poly::empty());
    let mut cuts = [None, None];
    let mut nc = 0;
    let vals: [f64; 8] = std::array::from_fn(|i| if i < poly.len { f(&poly.p[i]) } else { 0.0 });
    for i in 0..poly.len {
        let j = (i + 1) % poly.len;
        let (a, b, fa, fb) = (poly.p[i], poly.p[j], vals[i], vals[j]);
        if fa < 0.0 {
            neg.push(a);
        } else {
            pos.push(a);
        }
        if (fa < 0.0) != (fb < 0.0) {
            let x = if fa < 0.0 {
                a + (b - a) * (fa / (fa - fb))
            } else {
                b + (a - b) * (fb / (fb - fa))
            };
            neg.push(x);
            pos.push(x);
            if nc < 2 {
                cuts[nc] = Some(x);
                nc += 1;
            }
        }
    }
    (neg, pos, cuts)
}

/// The surface prepared for the kernel, hull-local.
struct Local {
    n: Vec3,
    w: Vec3,
    xh: Vec3,
    yh: Vec3,
    c: f64,
    s0: f64,
    ds: f64,
    zeta: Vec<f64>,
    zmax: f64,
}

impl Local {
    /// Adds the wet part of a piece lying in strip j.
    #[inline]
    fn strip_piece(&self, poly: &Poly, j: usize, s: &mut WaveSums) {
        if poly.len < 3 {
            return;
        }
        let sj = self.s0 + self.ds * j as f64;
        let zj = self.zeta[j];
        let sigma = (self.zeta[j + 1] - zj) / self.ds;
        // g = n·p − c − ζ_j − σ·(w·p − s_j) = m·p − q, linear in the strip.
        let m = self.n - self.w * sigma;
        let q = self.c + zj - sigma * sj;
        let g = |p: &Vec3| m.dot(p) - q;
        let (wet, dry, cuts) = split(poly, g);
        if dry.len >= 3 {
            s.dry_pieces += 1;
        }
        if wet.len < 3 {
            return;
        }
        s.wet_pieces += 1;
        for x in cuts.iter().flatten() {
            let (u, v) = (self.xh.dot(x), self.yh.dot(x));
            s.x_range = [s.x_range[0].min(u), s.x_range[1].max(u)];
            s.y_range = [s.y_range[0].min(v), s.y_range[1].max(v)];
        }
        let p0 = wet.p[0];
        let g0 = g(&p0);
        for i in 1..wet.len - 1 {
            let (p1, p2) = (wet.p[i], wet.p[i + 1]);
            let av = (p1 - p0).cross(&(p2 - p0)) * 0.5;
            s.wet += av.norm();
            let az = av.dot(&self.n);
            if az == 0.0 {
                continue;
            }
            let (g1, g2) = (g(&p1), g(&p2));
            s.vol += az * (g0 + g1 + g2) / 3.0;
            // Edge midpoints: exact for quadratics.
            let mids = [
                ((p0 + p1) * 0.5, 0.5 * (g0 + g1)),
                ((p1 + p2) * 0.5, 0.5 * (g1 + g2)),
                ((p2 + p0) * 0.5, 0.5 * (g2 + g0)),
            ];
            let w3 = az / 3.0;
            let centroid = (p0 + p1 + p2) / 3.0;
            let (cx, cy) = (self.xh.dot(&centroid), self.yh.dot(&centroid));
            s.area -= az;
            s.sx -= az * cx;
            s.sy -= az * cy;
            for (pm, gm) in mids {
                let pg = pm * (gm * w3);
                s.pg[0] += pg.x;
                s.pg[1] += pg.y;
                s.pg[2] += pg.z;
                s.gg += w3 * gm * gm;
                let (x, y) = (self.xh.dot(&pm), self.yh.dot(&pm));
                s.sxx -= w3 * x * x;
                s.sxy -= w3 * x * y;
                s.syy -= w3 * y * y;
            }
        }
    }

    /// Adds triangle `t`'s wet part, split at the strip boundaries.
    #[inline]
    fn triangle(&self, t: &[f64; 9], s: &mut WaveSums) {
        let a = Vec3::new(t[0], t[1], t[2]);
        let b = Vec3::new(t[3], t[4], t[5]);
        let c = Vec3::new(t[6], t[7], t[8]);
        let h = |p: &Vec3| self.n.dot(p) - self.c;
        if h(&a).min(h(&b)).min(h(&c)) >= self.zmax {
            s.dry_pieces += 1;
            return;
        }
        let sa = [self.w.dot(&a), self.w.dot(&b), self.w.dot(&c)];
        let (lo, hi) = (sa[0].min(sa[1]).min(sa[2]), sa[0].max(sa[1]).max(sa[2]));
        let last = self.zeta.len() - 2;
        let strip = |v: f64| (((v - self.s0) / self.ds).floor().max(0.0) as usize).min(last);
        let (j0, j1) = (strip(lo), strip(hi));
        let mut rest = Poly::empty();
        rest.push(a);
        rest.push(b);
        rest.push(c);
        for j in j0..j1 {
            let sb = self.s0 + self.ds * (j + 1) as f64;
            let (left, right, _) = split(&rest, |p| self.w.dot(p) - sb);
            self.strip_piece(&left, j, s);
            rest = right;
        }
        self.strip_piece(&rest, j1, s);
    }
}

impl PiecewiseSurface {
    /// The surface elevation above the mean level at s (m), linear between
    /// nodes (clamped to the end nodes outside them).
    pub fn elevation(&self, s: f64) -> f64 {
        let last = self.zeta.len() - 2;
        let x = (s - self.s0) / self.ds;
        let j = (x.floor().max(0.0) as usize).min(last);
        let t = x - j as f64;
        self.zeta[j] + (self.zeta[j + 1] - self.zeta[j]) * t
    }

    /// The largest |ζ| (m).
    pub fn max_elevation(&self) -> f64 {
        self.zeta.iter().fold(0.0f64, |a, z| a.max(z.abs()))
    }

    fn check(&self, hull: &Hull) -> Result<(), WaveError> {
        let (lo, hi) = s_range(hull, &self.w);
        let to = self.s0 + self.ds * (self.zeta.len().max(1) - 1) as f64;
        if self.zeta.len() < 2 || !(self.s0 <= lo && to >= hi) {
            return Err(WaveError::Coverage {
                from_m: self.s0,
                to_m: to,
                lo_m: lo,
                hi_m: hi,
            });
        }
        Ok(())
    }
}

/// The range of s = w·p over the hull's bounding box (m).
pub(crate) fn s_range(hull: &Hull, w: &Vec3) -> (f64, f64) {
    let (lo, hi) = hull.bounds();
    let (mid, half) = ((lo + hi) / 2.0, (hi - lo) / 2.0);
    let r = w.abs().dot(&half);
    (w.dot(&mid) - r, w.dot(&mid) + r)
}

impl Hull {
    /// The submerged state under `surface` (no damage), unchecked: zero
    /// volume or area are returned as they are.
    fn wave_sums(&self, surface: &PiecewiseSurface) -> (WaveSums, Local) {
        let o = self.origin();
        let (xh, yh) = Waterplane {
            n: surface.n,
            c: 0.0,
        }
        .frame();
        let zeta = surface.zeta.clone();
        let local = Local {
            n: surface.n,
            w: surface.w,
            xh,
            yh,
            c: surface.c - surface.n.dot(&o),
            s0: surface.s0 - surface.w.dot(&o),
            ds: surface.ds,
            zmax: zeta.iter().fold(f64::NEG_INFINITY, |a, &z| a.max(z)),
            zeta,
        };
        let an = local.n.abs();
        let sums = self.fold_blocks(
            WaveSums::zero,
            |s, tris, centre, half| {
                if local.n.dot(centre) - an.dot(half) - local.c >= local.zmax {
                    s.dry_pieces += tris.len() as u64;
                    return;
                }
                for t in tris {
                    local.triangle(t, s);
                }
            },
            |a, b| a.add(b),
        );
        (sums, local)
    }

    /// The submerged state under a piecewise-linear surface, in ship axes,
    /// with lost buoyancy taken off; zero volume or area as they are. Its
    /// `plane` is the mean plane n·p = c, its waterplane (area, F, J) the
    /// horizontal projection of the cap, F on the mean plane.
    pub(crate) fn submerged_under_unchecked(&self, surface: &PiecewiseSurface) -> Submerged {
        let (s, l) = self.wave_sums(surface);
        let o = self.origin();
        let plane = Waterplane {
            n: surface.n,
            c: surface.c,
        };
        let volume = s.vol;
        let mom = Vec3::from(s.pg) - l.n * (0.5 * s.gg);
        let cob = if volume > 0.0 {
            mom / volume + o
        } else {
            o + l.n * l.c
        };
        let area = s.area;
        let (xb, yb) = if area > 0.0 {
            (s.sx / area, s.sy / area)
        } else {
            (0.0, 0.0)
        };
        let span = |r: [f64; 2]| if r[1] >= r[0] { r[1] - r[0] } else { 0.0 };
        let intact = Submerged {
            plane,
            volume,
            cob,
            wetted: s.wet,
            area,
            cof: o + l.n * l.c + l.xh * xb + l.yh * yb,
            xi: l.xh,
            eta: l.yh,
            j_eta: s.sxx - area * xb * xb,
            j_xi: s.syy - area * yb * yb,
            d: s.sxy - area * xb * yb,
            length_wl: span(s.x_range),
            breadth_wl: span(s.y_range),
        };
        self.lost_compartments()
            .iter()
            .fold(intact, |acc, (c, mu)| {
                acc.minus(&c.submerged_under_unchecked(surface), *mu)
            })
    }

    /// The submerged state under a piecewise-linear surface (exact for it;
    /// see [`crate::wave::submerged`]): volume, centre of buoyancy, wetted
    /// area, and the horizontal projection of the waterplane. Errors when
    /// the nodes do not cover the hull, when the hull is entirely dry
    /// ([`WaveError::Dry`]) or entirely submerged ([`WaveError::Submerged`]).
    pub fn submerged_under(&self, surface: &PiecewiseSurface) -> crate::Result<Submerged> {
        for v in [surface.c, surface.s0, surface.ds] {
            crate::error::finite("surface", v)?;
        }
        if surface.ds <= 0.0 || surface.zeta.iter().any(|z| !z.is_finite()) {
            return Err(crate::HydroError::InvalidParameter {
                name: "surface",
                reason: "node spacing must be > 0 and elevations finite".into(),
            });
        }
        if (surface.n.norm() - 1.0).abs() > 1e-9
            || (surface.w.norm() - 1.0).abs() > 1e-9
            || surface.w.dot(&surface.n).abs() > 1e-9
        {
            return Err(crate::HydroError::InvalidParameter {
                name: "surface",
                reason: "n and w must be orthogonal unit vectors".into(),
            });
        }
        surface.check(self)?;
        let (s, _) = self.wave_sums(surface);
        if s.wet_pieces == 0 || s.vol <= 0.0 {
            return Err(WaveError::Dry.into());
        }
        if s.dry_pieces == 0 {
            return Err(WaveError::Submerged.into());
        }
        Ok(self.submerged_under_unchecked(surface))
    }
}
