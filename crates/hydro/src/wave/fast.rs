//! The fast kernel: the wave's part of the submerged solid moved onto its
//! cap and integrated by Green's theorem over the waterline, blocks below
//! the local surface taken whole from their precomputed moments, and only
//! the triangles the surface crosses split at the strips.

use super::submerged::{Local, PiecewiseSurface, Poly, clip_below};
use crate::hull::Hull;
use crate::math::Vec3;
use crate::moments::{BlockMoments, BoxBounds, LEAF, PAIRS};
use crate::waterplane::Waterplane;

/// The surface slope's sums over the cap, for the exact trim derivatives
/// of V and l_e in a wave (the part the calm-water Jacobian leaves out).
///
/// The water is g(p) = n·p − c − ζ(w·p) < 0. Turning the ship by dτ at a
/// fixed mean level c moves n and the wave's direction w in ship axes, so
/// g changes at a fixed point by g_τ = n_τ·p − σ·(w_τ·p), σ = ζ'(s) the
/// surface's slope. The cap moves with the normal speed −g_τ/|∇g|, and its
/// area element is dS = |∇g|·dA over the horizontal projection (n·∇g = 1),
/// so V_τ = −∬ g_τ dA and M_τ = −∬ p·g_τ dA (M = ∫p dV). Calm water's
/// Jacobian has the n_τ terms; the wave adds
///
///   V_τ^w = ∬ σ·(w_τ·p) dA,   (e·M_τ − (e·B)·V_τ)^w = ∬ σ·(e·(p − B))·(w_τ·p) dA,
///
/// and l_e = e·(M/V − G) gains the second over V. On the cap, hull-local
/// x = s·w + t·v + (c_l + ζ)·n, so w_τ·p = k0 + (w_τ·v)·t + (w_τ·n)·ζ with
/// k0 = w_τ·o + (w_τ·n)·c_l, and e·(p − B) = (e·w)·s + (e·v)·t − e·(B − o)
/// (e ⊥ n): both need only ∬σ·(1, s, t, ζ, st, sζ, t², tζ) dA. Each is
/// ∬ ∂G/∂s dA = ∮ G dt by Green's theorem over the waterline with a
/// continuous G: ζ, sζ − Φ₁, tζ, ζ²/2, t(sζ − Φ₁), sζ²/2 − Φ₂/2, t²ζ,
/// tζ²/2 (Φ₁' = ζ, Φ₂' = ζ², as for the cap's other integrals), of degree
/// ≤ 3 along a segment: Simpson's rule is exact.
#[derive(Debug, Clone, Copy)]
pub(crate) struct SlopeSums {
    pub(super) sg: [f64; 8],
    /// The hull's origin o, and the mean level c_l = c − n·o.
    pub(super) origin: Vec3,
    pub(super) c_l: f64,
    pub(super) w: Vec3,
    pub(super) v: Vec3,
    pub(super) n: Vec3,
}

impl SlopeSums {
    /// (V_τ^w, (e·M_τ − (e·B)·V_τ)^w / V): the wave's additions to dV/dτ
    /// and dl_e/dτ at a fixed mean level, for the axis e (⊥ n), the
    /// direction's derivative w_τ, the centre of buoyancy B and volume V.
    pub(crate) fn terms(&self, e: &Vec3, w_tau: &Vec3, cob: &Vec3, volume: f64) -> [f64; 2] {
        let [s1, ss, st, sz, sst, ssz, stt, stz] = self.sg;
        let (av, an) = (w_tau.dot(&self.v), w_tau.dot(&self.n));
        let k0 = w_tau.dot(&self.origin) + an * self.c_l;
        let v_tau = k0 * s1 + av * st + an * sz;
        let (ew, ev, eb) = (e.dot(&self.w), e.dot(&self.v), e.dot(&(cob - self.origin)));
        let m = ew * (k0 * ss + av * sst + an * ssz) + ev * (k0 * st + av * stt + an * stz)
            - eb * v_tau;
        [v_tau, if volume > 0.0 { m / volume } else { 0.0 }]
    }
}

/// The fast kernel's sums, hull-local (see the module docs).
#[derive(Debug, Clone, Copy)]
pub(super) struct FastSums {
    /// ∫u·N_Z, ∫p·u·N_Z, ∫(Z² − c²)/2·N_Z over S_w.
    pub(super) vol: f64,
    pub(super) pu: [f64; 3],
    pub(super) zz: f64,
    pub(super) wet: f64,
    /// ∬ζ, ∬sζ, ∬tζ, ∬ζ² over the projected cap.
    pub(super) iz: [f64; 4],
    /// ∬(1, X, Y, X², XY, Y²) over the projected cap.
    pub(super) wp: [f64; 6],
    /// ∬σ·(1, s, t, ζ, st, sζ, t², tζ) over the projected cap, σ = ζ' the
    /// surface's slope along the wave (see [`SlopeSums`]).
    pub(super) sg: [f64; 8],
    pub(super) wet_pieces: u64,
    pub(super) dry_pieces: u64,
    pub(super) x_range: [f64; 2],
    pub(super) y_range: [f64; 2],
}

impl FastSums {
    pub(super) fn zero() -> Self {
        Self {
            vol: 0.0,
            pu: [0.0; 3],
            zz: 0.0,
            wet: 0.0,
            iz: [0.0; 4],
            wp: [0.0; 6],
            sg: [0.0; 8],
            wet_pieces: 0,
            dry_pieces: 0,
            x_range: [f64::INFINITY, f64::NEG_INFINITY],
            y_range: [f64::INFINITY, f64::NEG_INFINITY],
        }
    }

    pub(super) fn add(&mut self, o: &Self) {
        self.vol += o.vol;
        self.zz += o.zz;
        self.wet += o.wet;
        for k in 0..3 {
            self.pu[k] += o.pu[k];
        }
        for k in 0..4 {
            self.iz[k] += o.iz[k];
        }
        for k in 0..6 {
            self.wp[k] += o.wp[k];
        }
        for k in 0..8 {
            self.sg[k] += o.sg[k];
        }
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

/// Where a box of triangles lies against the local surface; a crossed one
/// carries the surface's range (lowest, highest node) over its strips.
enum Side {
    Dry,
    Wet,
    Crossed(f64, f64),
}

/// The window levels of [`Local::spans`]: windows of up to 2^5 nodes, so
/// ranges of up to 63 nodes in two look-ups.
const SPAN_LEVELS: usize = 5;

/// The most nodes for which [`Local::spans`] is built.
const SPAN_NODES: usize = 1 << 16;

/// The sparse table of the nodes' (lowest, highest) over windows of 2^k
/// consecutive nodes from each node, k = 1..=[`SPAN_LEVELS`], level k at
/// [(k − 1)·N, k·N) (a window past the last node cut short); empty above
/// [`SPAN_NODES`] nodes.
fn spans(zeta: &[f64]) -> Vec<[f64; 2]> {
    let n = zeta.len();
    if n > SPAN_NODES {
        return vec![];
    }
    let mut t: Vec<[f64; 2]> = Vec::with_capacity(n * SPAN_LEVELS);
    t.extend((0..n).map(|i| {
        let (a, b) = (zeta[i], zeta[(i + 1).min(n - 1)]);
        [a.min(b), a.max(b)]
    }));
    for k in 2..=SPAN_LEVELS {
        let (prev, half) = ((k - 2) * n, 1 << (k - 1));
        for i in 0..n {
            let a = t[prev + i];
            let b = t[prev + (i + half).min(n - 1)];
            t.push([a[0].min(b[0]), a[1].max(b[1])]);
        }
    }
    t
}

impl Local {
    pub(super) fn new(hull: &Hull, surface: &PiecewiseSurface) -> Self {
        let o = hull.origin();
        let (xh, yh) = Waterplane {
            n: surface.n,
            c: 0.0,
        }
        .frame();
        let zeta = surface.zeta.clone();
        let s0 = surface.s0 - surface.w.dot(&o);
        let ds = surface.ds;
        let mut phi = Vec::with_capacity(zeta.len());
        let mut acc = [0.0f64; 3];
        phi.push(acc);
        for j in 0..zeta.len() - 1 {
            let (z0, z1) = (zeta[j], zeta[j + 1]);
            let (sa, sb) = (s0 + ds * j as f64, s0 + ds * (j + 1) as f64);
            acc[0] += ds * (z0 + z1) / 2.0;
            acc[1] += ds / 6.0 * (sa * (2.0 * z0 + z1) + sb * (z0 + 2.0 * z1));
            acc[2] += ds / 3.0 * (z0 * z0 + z0 * z1 + z1 * z1);
            phi.push(acc);
        }
        Local {
            n: surface.n,
            w: surface.w,
            v: surface.n.cross(&surface.w),
            xh,
            yh,
            c: surface.c - surface.n.dot(&o),
            s0,
            ds,
            zmax: zeta.iter().fold(f64::NEG_INFINITY, |a, &z| a.max(z)),
            zmin: zeta.iter().fold(f64::INFINITY, |a, &z| a.min(z)),
            inv_ds: 1.0 / ds,
            spans: spans(&zeta),
            zeta,
            phi,
            smith_k: 0.0,
        }
    }

    /// The strip holding s (clamped to the nodes; the float-to-integer
    /// cast truncates, which is the floor for s ≥ s0, and saturates; the
    /// signed cast is the cheaper one, clamped to 0 below).
    #[inline]
    pub(super) fn strip(&self, s: f64) -> usize {
        let j = ((s - self.s0) * self.inv_ds) as i64;
        j.clamp(0, self.zeta.len() as i64 - 2) as usize
    }

    /// Strip j's plane: the water is g = m·p − q < 0 there, with
    /// g = n·p − c − ζ_j − σ·(w·p − s_j) and σ the strip's slope.
    #[inline]
    fn strip_plane(&self, j: usize) -> (Vec3, f64) {
        let sj = self.s0 + self.ds * j as f64;
        let zj = self.zeta[j];
        let sigma = (self.zeta[j + 1] - zj) / self.ds;
        (self.n - self.w * sigma, self.c + zj - sigma * sj)
    }

    /// The lowest and highest node over strips j0..=j1: from two windows
    /// of [`Local::spans`] that cover its nodes, or over the nodes.
    #[inline]
    pub(super) fn range(&self, j0: usize, j1: usize) -> (f64, f64) {
        let (len, n) = (j1 + 2 - j0, self.zeta.len());
        // The window length 2^k ≤ len < 2^(k+1), k ≥ 1.
        let k = (usize::BITS - 1 - len.leading_zeros()) as usize;
        if k <= SPAN_LEVELS && !self.spans.is_empty() {
            let a = self.spans[(k - 1) * n + j0];
            let b = self.spans[(k - 1) * n + j0 + len - (1 << k)];
            return (a[0].min(b[0]), a[1].max(b[1]));
        }
        self.zeta[j0..=j1 + 1]
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &z| {
                (a.min(z), b.max(z))
            })
    }

    /// A box against the local surface: wholly above it (dry), wholly below
    /// it (wet), or crossed, with the surface's range over the box's strips;
    /// `an`, `aw` are |n|, |w| componentwise.
    #[inline]
    fn classify(&self, b: &BoxBounds, an: &Vec3, aw: &Vec3) -> Side {
        let mid = self.n.dot(&b.centre) - self.c;
        let reach = an.dot(&b.half);
        if mid - reach >= self.zmax {
            return Side::Dry;
        }
        if mid + reach < self.zmin {
            return Side::Wet;
        }
        let (sm, sr) = (self.w.dot(&b.centre), aw.dot(&b.half));
        let (zlo, zhi) = self.range(self.strip(sm - sr), self.strip(sm + sr));
        if mid - reach >= zhi {
            Side::Dry
        } else if mid + reach < zlo {
            Side::Wet
        } else {
            Side::Crossed(zlo, zhi)
        }
    }

    /// The fast kernel's sums over the hull: blocks, then the sub-blocks of
    /// a crossed block, then the leaves of a crossed sub-block, each taken
    /// whole from its moments when below the surface and skipped when above
    /// it; only a crossed leaf's triangles are visited.
    pub(super) fn fast_sums(&self, hull: &Hull) -> FastSums {
        let w = hull.wave_moments();
        let (an, aw) = (self.n.abs(), self.w.abs());
        hull.fold_blocks(
            FastSums::zero,
            |s, k, tris, centre, half| {
                let bounds = BoxBounds {
                    centre: *centre,
                    half: *half,
                };
                match self.classify(&bounds, &an, &aw) {
                    Side::Dry => s.dry_pieces += tris.len() as u64,
                    Side::Wet => self.add_block(&w.top[k], s),
                    Side::Crossed(..) => {
                        for i in w.first[k]..w.first[k + 1] {
                            let b = &w.sub[i];
                            let run = &tris[b.start as usize..b.end as usize];
                            match self.classify(&b.bounds, &an, &aw) {
                                Side::Dry => s.dry_pieces += run.len() as u64,
                                Side::Wet => self.add_block(&w.sub_moments[i], s),
                                Side::Crossed(..) => {
                                    for (q, leaf) in (b.leaves as usize..).zip(run.chunks(LEAF)) {
                                        match self.classify(&w.leaf[q], &an, &aw) {
                                            Side::Dry => s.dry_pieces += leaf.len() as u64,
                                            Side::Wet => self.add_block(&w.leaf_moments[q], s),
                                            Side::Crossed(zlo, zhi) => {
                                                for t in leaf {
                                                    self.fast_triangle(t, (zlo, zhi), s);
                                                }
                                            }
                                        }
                                    }
                                }
                            }
                        }
                    }
                }
            },
            |a, b| a.add(b),
        )
    }

    /// Adds the u-integrands and the area of a flat triangle of S_w.
    #[inline]
    fn add_full(&self, p0: &Vec3, p1: &Vec3, p2: &Vec3, s: &mut FastSums) {
        let av = (p1 - p0).cross(&(p2 - p0)) * 0.5;
        s.wet += av.norm();
        self.add_u(p0, p1, p2, &av, s);
    }

    /// Adds the u-integrands of a flat triangle of S_w with area vector av.
    #[inline]
    fn add_u(&self, p0: &Vec3, p1: &Vec3, p2: &Vec3, av: &Vec3, s: &mut FastSums) {
        let az = av.dot(&self.n);
        if az == 0.0 {
            return;
        }
        let u = |p: &Vec3| self.n.dot(p) - self.c;
        let (u0, u1, u2) = (u(p0), u(p1), u(p2));
        s.vol += az * (u0 + u1 + u2) / 3.0;
        let w3 = az / 3.0;
        for (pm, um) in [
            ((p0 + p1) * 0.5, 0.5 * (u0 + u1)),
            ((p1 + p2) * 0.5, 0.5 * (u1 + u2)),
            ((p2 + p0) * 0.5, 0.5 * (u2 + u0)),
        ] {
            let q = pm * (um * w3);
            s.pu[0] += q.x;
            s.pu[1] += q.y;
            s.pu[2] += q.z;
            s.zz += w3 * 0.5 * um * (um + 2.0 * self.c);
        }
    }

    /// Adds a whole block below the surface from its moments.
    #[inline]
    pub(super) fn add_block(&self, b: &BlockMoments, s: &mut FastSums) {
        let n = self.n;
        let a = Vec3::from(b.a);
        let mn = Vec3::from_fn(|k, _| (0..3).map(|j| b.m[k][j] * n[j]).sum());
        let nn = PAIRS.map(|(i, j)| n[i] * n[j]);
        let q = Vec3::from_fn(|k, _| (0..6).map(|p| b.t[k][p] * nn[p]).sum());
        let na = n.dot(&a);
        s.vol += n.dot(&mn) - self.c * na;
        let pu = q - mn * self.c;
        s.pu[0] += pu.x;
        s.pu[1] += pu.y;
        s.pu[2] += pu.z;
        s.zz += 0.5 * (n.dot(&q) - self.c * self.c * na);
        s.wet += b.wet;
        s.wet_pieces += b.count;
    }

    /// Adds the cap boundary segment P → Q (on the surface, in strip j).
    #[inline]
    fn add_segment(&self, p: &Vec3, q: &Vec3, j: usize, s: &mut FastSums) {
        let sj = self.s0 + self.ds * j as f64;
        let a = self.zeta[j];
        let sigma = (self.zeta[j + 1] - a) / self.ds;
        let [f1, fs, f2] = self.phi[j];
        // (Φ₁, Φ_s, Φ₂, t·Φ₁), (X, Y) and the slope sums' G at a point.
        let at = |x: &Vec3| {
            let (sx, t) = (self.w.dot(x), self.v.dot(x));
            let r = sx - sj;
            let p1 = f1 + r * (a + 0.5 * sigma * r);
            let ps = fs + r * (sj * a + r * (0.5 * (sj * sigma + a) + sigma * r / 3.0));
            let p2 = f2 + r * (a * a + r * (a * sigma + sigma * sigma * r / 3.0));
            let z = a + sigma * r;
            let (sz, zz) = (sx * z - p1, 0.5 * z * z);
            let sg = [
                z,
                sz,
                t * z,
                zz,
                t * sz,
                sx * zz - 0.5 * p2,
                t * t * z,
                t * zz,
            ];
            ([p1, ps, t * p1, p2], t, self.xh.dot(x), self.yh.dot(x), sg)
        };
        let m = (p + q) * 0.5;
        let (gp, tp, xp, yp, hp) = at(p);
        let (gm, _, xm, ym, hm) = at(&m);
        let (gq, tq, xq, yq, hq) = at(q);
        let dt = tq - tp;
        fn simpson(f: impl Fn(usize) -> f64) -> f64 {
            (f(0) + 4.0 * f(1) + f(2)) / 6.0
        }
        let g = [gp, gm, gq];
        s.iz[0] += dt * simpson(|i| g[i][0]);
        s.iz[1] += dt * simpson(|i| g[i][1]);
        s.iz[2] += dt * simpson(|i| g[i][2]);
        s.iz[3] += dt * simpson(|i| g[i][3]);
        let h = [hp, hm, hq];
        for (k, acc) in s.sg.iter_mut().enumerate() {
            *acc += dt * simpson(|i| h[i][k]);
        }
        let dy = yq - yp;
        let xs = [xp, xm, xq];
        let ys = [yp, ym, yq];
        s.wp[0] += dy * 0.5 * (xp + xq);
        s.wp[1] += dy * simpson(|i| xs[i] * xs[i] / 2.0);
        s.wp[2] += dy * simpson(|i| xs[i] * ys[i]);
        s.wp[3] += dy * simpson(|i| xs[i] * xs[i] * xs[i] / 3.0);
        s.wp[4] += dy * simpson(|i| xs[i] * xs[i] * ys[i] / 2.0);
        s.wp[5] += dy * simpson(|i| xs[i] * ys[i] * ys[i]);
        for (x, y) in [(xp, yp), (xq, yq)] {
            s.x_range = [s.x_range[0].min(x), s.x_range[1].max(x)];
            s.y_range = [s.y_range[0].min(y), s.y_range[1].max(y)];
        }
    }

    /// A piece of a triangle in strip j: its wet part's u-integrands, and
    /// its cut segment on the cap. A piece wholly on one side of the strip's
    /// plane is decided by the signs of g at its vertices, without a copy.
    #[inline]
    fn fast_piece(&self, poly: &Poly, j: usize, s: &mut FastSums) {
        if poly.len < 3 {
            return;
        }
        let (m, q) = self.strip_plane(j);
        let g: [f64; 8] = std::array::from_fn(|i| {
            if i < poly.len {
                m.dot(&poly.p[i]) - q
            } else {
                0.0
            }
        });
        let wet_vertices = g[..poly.len].iter().filter(|&&v| v < 0.0).count();
        if wet_vertices == 0 {
            s.dry_pieces += 1;
            return;
        }
        s.wet_pieces += 1;
        if wet_vertices == poly.len {
            self.add_fan(poly, s);
            return;
        }
        // Cut: the dry part has the other vertices and the two cut points.
        s.dry_pieces += 1;
        let mut wet = Poly::empty();
        let [x, y] = clip_below(poly, &g, &mut wet);
        self.add_fan(&wet, s);
        // The wet part runs exit → entry along the surface; the cap, Y → X.
        self.add_segment(&y, &x, j, s);
    }

    /// Adds the u-integrands and the area of a wet convex planar polygon:
    /// its fan's triangles share its plane, so one norm gives its area.
    #[inline]
    fn add_fan(&self, poly: &Poly, s: &mut FastSums) {
        let mut area = Vec3::zeros();
        let p0 = poly.p[0];
        for i in 1..poly.len - 1 {
            let (p1, p2) = (poly.p[i], poly.p[i + 1]);
            let av = (p1 - p0).cross(&(p2 - p0)) * 0.5;
            area += av;
            self.add_u(&p0, &p1, &p2, &av, s);
        }
        s.wet += area.norm();
    }

    /// A triangle within strip j: g = m·p − q at its vertices (the strip's
    /// plane, as in [`Local::fast_piece`]) decides dry (all g ≥ 0), wet
    /// (all g < 0) or cut, without building the strip pieces.
    #[inline]
    fn one_strip(&self, [a, b, c]: [Vec3; 3], j: usize, s: &mut FastSums) {
        let (m, q) = self.strip_plane(j);
        let (ga, gb, gc) = (m.dot(&a) - q, m.dot(&b) - q, m.dot(&c) - q);
        if ga >= 0.0 && gb >= 0.0 && gc >= 0.0 {
            s.dry_pieces += 1;
            return;
        }
        if ga < 0.0 && gb < 0.0 && gc < 0.0 {
            s.wet_pieces += 1;
            self.add_full(&a, &b, &c, s);
            return;
        }
        let mut poly = Poly::empty();
        poly.push(a);
        poly.push(b);
        poly.push(c);
        self.fast_piece(&poly, j, s);
    }

    /// A triangle: dry, wholly wet under the local surface, or split;
    /// (zlo, zhi) bound the surface over its block.
    #[inline]
    pub(super) fn fast_triangle(&self, t: &[f64; 9], block: (f64, f64), s: &mut FastSums) {
        let a = Vec3::new(t[0], t[1], t[2]);
        let b = Vec3::new(t[3], t[4], t[5]);
        let c = Vec3::new(t[6], t[7], t[8]);
        let h = [
            self.n.dot(&a) - self.c,
            self.n.dot(&b) - self.c,
            self.n.dot(&c) - self.c,
        ];
        let (hlo, hhi) = (h[0].min(h[1]).min(h[2]), h[0].max(h[1]).max(h[2]));
        if hlo >= block.1 {
            s.dry_pieces += 1;
            return;
        }
        if hhi < block.0 {
            s.wet_pieces += 1;
            self.add_full(&a, &b, &c, s);
            return;
        }
        let sv = [self.w.dot(&a), self.w.dot(&b), self.w.dot(&c)];
        let (j0, j1) = (
            self.strip(sv[0].min(sv[1]).min(sv[2])),
            self.strip(sv[0].max(sv[1]).max(sv[2])),
        );
        if j0 == j1 {
            // One strip: the surface is a plane over the triangle.
            self.one_strip([a, b, c], j0, s);
            return;
        }
        let (zlo, zhi) = self.range(j0, j1);
        if hlo >= zhi {
            s.dry_pieces += 1;
            return;
        }
        if hhi < zlo {
            s.wet_pieces += 1;
            self.add_full(&a, &b, &c, s);
            return;
        }
        self.strip_pieces([a, b, c], (j0, j1), |piece, j| self.fast_piece(piece, j, s));
    }
}
