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
//! That is the reference kernel ([`Hull::submerged_under_brute_force`]),
//! which splits every wet triangle at the strips.
//!
//! # The fast kernel: the wave's part moved onto the cap
//!
//! Write g = u − ζ with u = Z − c. A field f(X, Y)·e_Z of the horizontal
//! coordinates alone is divergence-free, so over the closed surface
//! S_w ∪ C, −∫_{S_w} f·N_Z dS = ∫_C f·N_Z dS = ∬ f dA over the cap's
//! horizontal projection. Every ζ-term moves there:
//!
//!   V = ∫_{S_w} u·N_Z dS + ∬ ζ dA,
//!   ∫_W p dV = ∫_{S_w} (p_h·u + e_Z·(Z² − c²)/2)·N_Z dS
//!              + ∬ (p_h·ζ + e_Z·(c·ζ + ζ²/2)) dA,
//!
//! (p_h the horizontal part of p). The surface integrals no longer see the
//! wave: a triangle (or a whole block of them) below the lowest surface
//! point nearby adds its moments ∫N dS, ∫p·Nᵀ dS, ∫p·pᵀ·N_k dS contracted
//! with n (precomputed per block), as in calm water; only triangles that
//! the local surface crosses are split at the strips and clipped. The
//! projected integrals go by Green's theorem over the waterline alone (the
//! cap's boundary, the reversed cut segments, counter-clockwise seen from
//! above): with (s, t) along w and v = n × w, ∬ ∂G/∂s dA = ∮ G dt, so
//! ∬ζ = ∮Φ₁ dt, ∬sζ = ∮Φ_s dt, ∬tζ = ∮t·Φ₁ dt, ∬ζ² = ∮Φ₂ dt with the
//! continuous antiderivatives Φ₁' = ζ, Φ_s' = s·ζ, Φ₂' = ζ² (piecewise
//! polynomials of degree ≤ 3, exact by Simpson's rule on each segment,
//! which lies in one strip). The waterplane's projection (area A_WL, the
//! centre F, second moments) is ∮ of X, X²/2, XY, X³/3, X²Y/2, XY² dY.
//! Newton's derivative for the draught is dV/dc = A_WL; the second moments
//! about F give the metacentric radius and Newton's derivative for the trim
//! as in calm water.

use super::WaveError;
use super::fast::SlopeSums;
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
    /// The Smith correction: ΔV and Δ∫p dV (see [`Local::smith_piece`]).
    sv: f64,
    sm: [f64; 3],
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
            sv: 0.0,
            sm: [0.0; 3],
        }
    }

    fn add(&mut self, o: &Self) {
        self.vol += o.vol;
        self.sv += o.sv;
        for k in 0..3 {
            self.sm[k] += o.sm[k];
        }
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
pub(super) struct Poly {
    pub(super) p: [Vec3; 8],
    pub(super) len: usize,
}

impl Poly {
    pub(super) fn empty() -> Self {
        Self {
            p: [Vec3::zeros(); 8],
            len: 0,
        }
    }
    #[inline]
    pub(super) fn push(&mut self, v: Vec3) {
        self.p[self.len] = v;
        self.len += 1;
    }
}

/// Splits a convex polygon by the affine function f into its parts where
/// f < 0 and f ≥ 0, with the exit point (on an edge from f < 0 to f ≥ 0)
/// and the entry point. Crossing points are computed from the f < 0 end,
/// so a shared edge gets the same point in both parts.
#[inline(always)]
pub(super) fn split(poly: &Poly, f: impl Fn(&Vec3) -> f64) -> (Poly, Poly, [Option<Vec3>; 2]) {
    let (mut neg, mut pos) = (Poly::empty(), Poly::empty());
    let cuts = split_into(poly, f, &mut neg, &mut pos);
    (neg, pos, cuts)
}

/// [`split`] into the caller's polygons `neg` and `pos` (emptied first),
/// so that the hot loops move no polygons around.
#[inline(always)]
pub(super) fn split_into(
    poly: &Poly,
    f: impl Fn(&Vec3) -> f64,
    neg: &mut Poly,
    pos: &mut Poly,
) -> [Option<Vec3>; 2] {
    neg.len = 0;
    pos.len = 0;
    let mut cuts = [None, None];
    let vals: [f64; 8] = std::array::from_fn(|i| if i < poly.len { f(&poly.p[i]) } else { 0.0 });
    for i in 0..poly.len {
        let j = if i + 1 == poly.len { 0 } else { i + 1 };
        let (a, b, fa, fb) = (poly.p[i], poly.p[j], vals[i], vals[j]);
        if fa < 0.0 {
            neg.push(a);
        } else {
            pos.push(a);
        }
        if (fa < 0.0) != (fb < 0.0) {
            let x = edge_cut(a, b, fa, fb);
            neg.push(x);
            pos.push(x);
            cuts[usize::from(fa >= 0.0)] = Some(x);
        }
    }
    cuts
}

/// Where the edge a→b crosses g = 0 (g = fa at a, fb at b, of opposite
/// signs), interpolated from its g < 0 end, so that the two polygons of a
/// split share the point bit for bit.
#[inline(always)]
fn edge_cut(a: Vec3, b: Vec3, fa: f64, fb: f64) -> Vec3 {
    if fa < 0.0 {
        a + (b - a) * (fa / (fa - fb))
    } else {
        b + (a - b) * (fb / (fb - fa))
    }
}

/// The part of a convex polygon where g < 0 (g its affine function's
/// values at the vertices, some < 0 and some ≥ 0) into `neg`, with the
/// exit point (on the edge from g < 0 to g ≥ 0) and the entry point,
/// computed as in [`split_into`] from the g < 0 end.
#[inline(always)]
pub(super) fn clip_below(poly: &Poly, g: &[f64; 8], neg: &mut Poly) -> [Vec3; 2] {
    neg.len = 0;
    let mut cuts = [Vec3::zeros(); 2];
    for i in 0..poly.len {
        let j = if i + 1 == poly.len { 0 } else { i + 1 };
        let (a, b, fa, fb) = (poly.p[i], poly.p[j], g[i], g[j]);
        if fa < 0.0 {
            neg.push(a);
        }
        if (fa < 0.0) != (fb < 0.0) {
            let x = edge_cut(a, b, fa, fb);
            neg.push(x);
            cuts[usize::from(fa >= 0.0)] = x;
        }
    }
    cuts
}

/// The surface prepared for the kernel, hull-local.
pub(super) struct Local {
    pub(super) n: Vec3,
    pub(super) w: Vec3,
    /// v = n × w.
    pub(super) v: Vec3,
    pub(super) xh: Vec3,
    pub(super) yh: Vec3,
    pub(super) c: f64,
    pub(super) s0: f64,
    pub(super) ds: f64,
    pub(super) zeta: Vec<f64>,
    pub(super) zmax: f64,
    /// The lowest node.
    pub(super) zmin: f64,
    /// 1/Δ.
    pub(super) inv_ds: f64,
    /// The nodes' ranges over windows, for [`Local::range`].
    pub(super) spans: Vec<[f64; 2]>,
    /// Φ₁, Φ_s, Φ₂ at the nodes (from 0 at the first).
    pub(super) phi: Vec<[f64; 3]>,
    /// The wave number k of the Smith correction (rad/m); 0 for none.
    pub(super) smith_k: f64,
}

/// The 7-point rule of degree 5 on a triangle (Dunavant 1985): barycentric
/// points (a, b, b) and their permutations, weights summing to 1.
const DUNAVANT5: [([f64; 3], f64); 7] = {
    // a1 = (9 − 2√15)/21, b1 = (6 + √15)/21, w1 = (155 + √15)/1200;
    // a2 = (9 + 2√15)/21, b2 = (6 − √15)/21, w2 = (155 − √15)/1200.
    const A1: f64 = 0.059_715_871_789_769_81;
    const B1: f64 = 0.470_142_064_105_115_05;
    const W1: f64 = 0.132_394_152_788_506_16;
    const A2: f64 = 0.797_426_985_353_087_2;
    const B2: f64 = 0.101_286_507_323_456_33;
    const W2: f64 = 0.125_939_180_544_827_17;
    const T: f64 = 1.0 / 3.0;
    [
        ([T, T, T], 0.225),
        ([A1, B1, B1], W1),
        ([B1, A1, B1], W1),
        ([B1, B1, A1], W1),
        ([A2, B2, B2], W2),
        ([B2, A2, B2], W2),
        ([B2, B2, A2], W2),
    ]
};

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
            if self.smith_k > 0.0 {
                self.smith_piece([p0, p1, p2], az, (zj, sigma, sj), &g, s);
            }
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

    /// The Smith correction over one wet flat triangle (projected area `az`
    /// = A·n) in a strip where η = ζ_j + σ·(s − s_j) and g = Z − c − η.
    ///
    /// The pressure is p = ρg·P with, at the depth d = c + η − Z ≥ 0 below
    /// the local surface,
    ///
    ///   P = d − η·(1 − e^{−k·d}),
    ///
    /// the quasi-static Froude–Krylov pressure of the linear deep-water
    /// wave, hydrostatic ρg·(c − Z) plus the dynamic ρg·η·e^{k·z}, with its
    /// depth z measured from the local surface (Wheeler's stretching,
    /// z = Z − c − η = −d) so that P = 0 on the surface itself. Deep down
    /// P → c − Z (the wave's pressure fades); at the surface ∂P/∂d = 1 − kη:
    /// under a crest the pressure grows more slowly than hydrostatic (the
    /// Smith effect), under a trough faster. As without Smith, only the
    /// vertical force is kept: the buoyancy is ρg·∫_W ρ_w dV upward, with
    /// the effective density ρ_w = ∂P/∂d = 1 − kη·e^{−kd}, through the
    /// ρ_w-weighted centre. Since ρ_w − 1 = −∂/∂Z (η·(1 − e^{−kd})) and
    /// η·(1 − e^{−kd}) vanishes on the cap (d = 0), the divergence theorem
    /// moves the correction onto the wetted hull S_w:
    ///
    ///   ΔV = ∫_{S_w} η·E·N_Z dS,  E = 1 − e^{−kd},
    ///   Δ∫p dV = ∫_{S_w} p_h·η·E·N_Z dS − e_Z·∫_{S_w} f·N_Z dS,
    ///   f = η·(−(c + η)·E − d·(1 − E) + E/k),
    ///
    /// (p_h the horizontal part of p; ∂f/∂Z = Z·kη·e^{−kd}, f = 0 at d = 0).
    /// Each integrand is smooth on the triangle and taken by the 7-point
    /// rule of degree 5: the error falls as (k·h)⁶ with the piece's size h
    /// (below 1e-12 of the correction for k·h < 0.01).
    #[inline]
    fn smith_piece(
        &self,
        tri: [Vec3; 3],
        az: f64,
        (zj, sigma, sj): (f64, f64, f64),
        g: &impl Fn(&Vec3) -> f64,
        s: &mut WaveSums,
    ) {
        let k = self.smith_k;
        let (mut dv, mut dm, mut dz) = (0.0, Vec3::zeros(), 0.0);
        for (b, wt) in DUNAVANT5 {
            let p = tri[0] * b[0] + tri[1] * b[1] + tri[2] * b[2];
            let eta = zj + sigma * (self.w.dot(&p) - sj);
            let d = (-g(&p)).max(0.0);
            let e = -(-k * d).exp_m1();
            let h = eta * e;
            dv += wt * h;
            dm += (p - self.n * self.n.dot(&p)) * (wt * h);
            dz += wt * eta * (-(self.c + eta) * e - d * (1.0 - e) + e / k);
        }
        s.sv += az * dv;
        let m = dm * az - self.n * (az * dz);
        s.sm[0] += m.x;
        s.sm[1] += m.y;
        s.sm[2] += m.z;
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
        self.strip_pieces([a, b, c], (j0, j1), |piece, j| {
            self.strip_piece(piece, j, s)
        });
    }

    /// Cuts the triangle at the boundaries of the strips j0..=j1 it spans
    /// and hands each piece to `f` with its strip.
    #[inline(always)]
    pub(super) fn strip_pieces(
        &self,
        [a, b, c]: [Vec3; 3],
        (j0, j1): (usize, usize),
        mut f: impl FnMut(&Poly, usize),
    ) {
        let (mut p, mut q, mut left) = (Poly::empty(), Poly::empty(), Poly::empty());
        p.push(a);
        p.push(b);
        p.push(c);
        // The rest to the right, and the buffer its next right part goes to.
        let (mut rest, mut next) = (&mut p, &mut q);
        for j in j0..j1 {
            let sb = self.s0 + self.ds * (j + 1) as f64;
            split_into(rest, |p| self.w.dot(p) - sb, &mut left, next);
            f(&left, j);
            std::mem::swap(&mut rest, &mut next);
        }
        f(rest, j1);
    }
}

impl PiecewiseSurface {
    /// The surface elevation above the mean level at s (m), linear between
    /// nodes (clamped to the end nodes outside them); `None` with fewer than
    /// two nodes.
    pub fn elevation(&self, s: f64) -> Option<f64> {
        if self.zeta.len() < 2 {
            return None;
        }
        let last = self.zeta.len() - 2;
        let x = (s - self.s0) / self.ds;
        let j = (x.floor().max(0.0) as usize).min(last);
        let t = x - j as f64;
        Some(self.zeta[j] + (self.zeta[j + 1] - self.zeta[j]) * t)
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

/// What both kernels deliver, hull-local.
struct Totals {
    volume: f64,
    /// ∫p dV.
    moment: Vec3,
    wet: f64,
    /// ∬(1, X, Y, X², XY, Y²) over the projected cap.
    wp: [f64; 6],
    wet_pieces: u64,
    dry_pieces: u64,
    x_range: [f64; 2],
    y_range: [f64; 2],
    /// The slope sums (the fast kernel only).
    slope: Option<[f64; 8]>,
}

impl Hull {
    fn wave_totals(
        &self,
        surface: &PiecewiseSurface,
        brute: bool,
        smith_k: f64,
    ) -> (Totals, Local) {
        let mut l = Local::new(self, surface);
        l.smith_k = smith_k;
        // The Smith correction sees every wet triangle's depth: the
        // reference kernel, which visits each one.
        if brute || smith_k > 0.0 {
            let s = self.fold_blocks(
                WaveSums::zero,
                |s, _, tris, _, _| {
                    for t in tris {
                        l.triangle(t, s);
                    }
                },
                |a, b| a.add(b),
            );
            let t = Totals {
                volume: s.vol + s.sv,
                moment: Vec3::from(s.pg) - l.n * (0.5 * s.gg) + Vec3::from(s.sm),
                wet: s.wet,
                wp: [s.area, s.sx, s.sy, s.sxx, s.sxy, s.syy],
                wet_pieces: s.wet_pieces,
                dry_pieces: s.dry_pieces,
                x_range: s.x_range,
                y_range: s.y_range,
                slope: None,
            };
            return (t, l);
        }
        let s = l.fast_sums(self);
        let n = l.n;
        let pu = Vec3::from(s.pu);
        let moment = pu - n * n.dot(&pu)
            + n * s.zz
            + l.w * s.iz[1]
            + l.v * s.iz[2]
            + n * (l.c * s.iz[0] + 0.5 * s.iz[3]);
        let t = Totals {
            volume: s.vol + s.iz[0],
            moment,
            wet: s.wet,
            wp: s.wp,
            wet_pieces: s.wet_pieces,
            dry_pieces: s.dry_pieces,
            x_range: s.x_range,
            y_range: s.y_range,
            slope: Some(s.sg),
        };
        (t, l)
    }

    fn wave_finish(&self, t: &Totals, l: &Local, surface: &PiecewiseSurface) -> Submerged {
        let o = self.origin();
        let plane = Waterplane {
            n: surface.n,
            c: surface.c,
        };
        let volume = t.volume;
        let cob = if volume > 0.0 {
            t.moment / volume + o
        } else {
            o + l.n * l.c
        };
        let [area, sx, sy, sxx, sxy, syy] = t.wp;
        let (xb, yb) = if area > 0.0 {
            (sx / area, sy / area)
        } else {
            (0.0, 0.0)
        };
        let span = |r: [f64; 2]| if r[1] >= r[0] { r[1] - r[0] } else { 0.0 };
        Submerged {
            plane,
            volume,
            cob,
            wetted: t.wet,
            area,
            cof: o + l.n * l.c + l.xh * xb + l.yh * yb,
            xi: l.xh,
            eta: l.yh,
            j_eta: sxx - area * xb * xb,
            j_xi: syy - area * yb * yb,
            d: sxy - area * xb * yb,
            length_wl: span(t.x_range),
            breadth_wl: span(t.y_range),
        }
    }

    fn wave_under(&self, surface: &PiecewiseSurface, brute: bool, smith_k: f64) -> Submerged {
        let (t, l) = self.wave_totals(surface, brute, smith_k);
        self.with_lost(self.wave_finish(&t, &l, surface), surface, brute, smith_k)
    }

    /// [`Hull::submerged_under_unchecked`] without the Smith correction,
    /// with the slope sums of the exact trim derivatives ([`SlopeSums`];
    /// `None` for a hull with lost buoyancy, whose compartments would need
    /// theirs taken off too).
    pub(crate) fn submerged_under_slope(
        &self,
        surface: &PiecewiseSurface,
    ) -> (Submerged, Option<SlopeSums>) {
        if !self.lost_compartments().is_empty() {
            return (self.wave_under(surface, false, 0.0), None);
        }
        let (t, l) = self.wave_totals(surface, false, 0.0);
        let slope = t.slope.map(|sg| SlopeSums {
            sg,
            origin: self.origin(),
            c_l: l.c,
            w: l.w,
            v: l.v,
            n: l.n,
        });
        (self.wave_finish(&t, &l, surface), slope)
    }

    /// `intact` with the lost buoyancy under `surface` taken off.
    fn with_lost(
        &self,
        intact: Submerged,
        surface: &PiecewiseSurface,
        brute: bool,
        smith_k: f64,
    ) -> Submerged {
        self.lost_compartments()
            .iter()
            .fold(intact, |acc, (c, mu)| {
                acc.minus(&c.wave_under(surface, brute, smith_k), *mu)
            })
    }

    /// The submerged state under a piecewise-linear surface, in ship axes,
    /// with lost buoyancy taken off; zero volume or area as they are. Its
    /// `plane` is the mean plane n·p = c, its waterplane (area, F, J) the
    /// horizontal projection of the cap, F on the mean plane.
    /// With `smith_k` > 0 the Smith-corrected buoyancy of wave number k
    /// (see [`Hull::submerged_under_smith`]).
    pub(crate) fn submerged_under_unchecked(
        &self,
        surface: &PiecewiseSurface,
        smith_k: f64,
    ) -> Submerged {
        self.wave_under(surface, false, smith_k)
    }

    fn check_surface(&self, surface: &PiecewiseSurface) -> crate::Result<()> {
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
        Ok(())
    }

    /// The submerged state under a piecewise-linear surface (exact for it;
    /// see [`crate::wave::submerged`]): volume, centre of buoyancy, wetted
    /// area, and the horizontal projection of the waterplane. Errors when
    /// the nodes do not cover the hull, when the hull is entirely dry
    /// ([`WaveError::Dry`]) or entirely submerged ([`WaveError::Submerged`]).
    pub fn submerged_under(&self, surface: &PiecewiseSurface) -> crate::Result<Submerged> {
        self.checked_under(surface, false, 0.0)
    }

    /// [`Hull::submerged_under`] with the Smith correction of a wave of
    /// wave number k (rad/m, > 0): `volume` is the effective volume
    /// ∫_W (1 − kη·e^{−kd}) dV, the vertical Froude–Krylov force over ρg,
    /// and `cob` its weighted centre, through which it acts (the pressure
    /// and its derivation: the module's `smith_piece`). The waterplane
    /// (area, F, J) is the cap's projection, as without Smith.
    pub fn submerged_under_smith(
        &self,
        surface: &PiecewiseSurface,
        wavenumber: f64,
    ) -> crate::Result<Submerged> {
        if !(wavenumber.is_finite() && wavenumber > 0.0) {
            return Err(crate::HydroError::InvalidParameter {
                name: "wave number",
                reason: format!("must be finite and > 0, got {wavenumber}"),
            });
        }
        self.checked_under(surface, true, wavenumber)
    }

    /// [`Hull::submerged_under`] by the reference kernel, which splits
    /// every wet triangle at the strips and integrates the wave's part on
    /// the wetted surface itself: the check of the fast kernel.
    pub fn submerged_under_brute_force(
        &self,
        surface: &PiecewiseSurface,
    ) -> crate::Result<Submerged> {
        self.checked_under(surface, true, 0.0)
    }

    fn checked_under(
        &self,
        surface: &PiecewiseSurface,
        brute: bool,
        smith_k: f64,
    ) -> crate::Result<Submerged> {
        self.check_surface(surface)?;
        let (t, l) = self.wave_totals(surface, brute, smith_k);
        if t.wet_pieces == 0 || t.volume <= 0.0 {
            return Err(WaveError::Dry.into());
        }
        if t.dry_pieces == 0 {
            return Err(WaveError::Submerged.into());
        }
        Ok(self.with_lost(self.wave_finish(&t, &l, surface), surface, brute, smith_k))
    }
}
