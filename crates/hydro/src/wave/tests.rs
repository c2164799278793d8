//! The fast kernel's culling (blocks, sub-blocks and leaves below the local
//! surface taken whole from their moments, those above it skipped) against
//! the same kernel visiting every triangle, on random wave surfaces and
//! heels, and on surfaces through vertices and along edges.

use super::fast::FastSums;
use super::submerged::{Local, PiecewiseSurface, s_range};
use super::surface::{RegularWave, SurfaceFit};
use crate::hull::Hull;
use crate::math::Vec3;
use crate::waterplane::Waterplane;

/// The fast kernel's sums with no box test: every triangle decided against
/// the range of the whole surface.
fn unculled(hull: &Hull, surface: &PiecewiseSurface) -> FastSums {
    let l = Local::new(hull, surface);
    hull.fold_blocks(
        FastSums::zero,
        |s, _, tris, _, _| {
            for t in tris {
                l.fast_triangle(t, (l.zmin, l.zmax), s);
            }
        },
        |a, b| a.add(b),
    )
}

/// The culled sums equal the unculled ones to 1e-12 of each sum's scale
/// (V·L^(d−3) for a sum of length dimension d, L the hull's size);
/// whether anything is wet.
fn check(hull: &Hull, surface: &PiecewiseSurface, at: &str) -> bool {
    let fast = Local::new(hull, surface).fast_sums(hull);
    let all = unculled(hull, surface);
    let (lo, hi) = hull.bounds();
    let (v, l) = (hull.volume(), (hi - lo).norm());
    let pairs = [
        (fast.vol, all.vol, 3),
        (fast.zz, all.zz, 4),
        (fast.wet, all.wet, 2),
    ]
    .into_iter()
    .chain((0..3).map(|k| (fast.pu[k], all.pu[k], 4)))
    .chain((0..4).map(|k| (fast.iz[k], all.iz[k], [3, 4, 4, 4][k])))
    .chain((0..6).map(|k| (fast.wp[k], all.wp[k], [2, 3, 3, 4, 4, 4][k])))
    .chain((0..8).map(|k| (fast.sg[k], all.sg[k], [2, 3, 3, 3, 4, 4, 4, 4][k])));
    for (i, (a, b, d)) in pairs.enumerate() {
        let scale = b.abs().max(v * l.powi(d - 3));
        assert!(
            (a - b).abs() <= 1e-12 * scale,
            "{at}: sum {i}: culled {a} against {b} (scale {scale})"
        );
    }
    all.vol > 0.0 && fast.wet_pieces > 0 && fast.dry_pieces > 0
}

/// xorshift64*: reproducible draws in [0, 1).
struct Draw(u64);

impl Draw {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn pick<T: Copy>(&mut self, xs: &[T]) -> T {
        xs[((self.next() * xs.len() as f64) as usize).min(xs.len() - 1)]
    }
}

fn hulls() -> Vec<(&'static str, Hull)> {
    let wigley = crate::builtin::wigley(100.0, 10.0, 6.0, 9.0, 120, 24, 8).unwrap();
    let boxed = crate::builtin::box_hull(60.0, 12.0, 9.0, [90, 18, 12]).unwrap();
    let hulls = vec![
        ("wigley", Hull::from_mesh(wigley).unwrap()),
        ("box", Hull::from_mesh(boxed).unwrap()),
    ];
    for (name, h) in &hulls {
        // Enough blocks of 128 triangles that the fold runs in tasks.
        assert!(h.triangle_count() > 64 * 128, "{name}");
    }
    hulls
}

/// Random regular waves (any heading, length, steepness, fit and
/// resolution) about random mean planes (any heel up to 90°, trim ±5°),
/// some through a random vertex of the mesh.
#[test]
fn culled_kernel_equals_the_unculled_on_random_surfaces() {
    let mut d = Draw(0x9e37_79b9_7f4a_7c15);
    for (name, hull) in hulls() {
        let (lo, hi) = hull.bounds();
        let mut crossed = 0;
        for case in 0..60 {
            let heel = 90.0 * d.next();
            let trim = 10.0 * d.next() - 5.0;
            let draft = lo.z + (0.25 + 0.5 * d.next()) * (hi.z - lo.z);
            let mean = Waterplane::from_draft_heel_trim(draft, heel, trim).unwrap();
            let length = 20.0 + 130.0 * d.next();
            let wave =
                RegularWave::new(length, 0.14 * length * d.next(), 360.0 * d.next()).unwrap();
            let fit = d.pick(&[SurfaceFit::Mean, SurfaceFit::Nodes]);
            let panels = d.pick(&[8, 24, 64, 216]);
            let w = wave.direction(&mean.n);
            let mut surface =
                wave.surface_fitted(&mean, length * d.next(), panels, s_range(&hull, &w), fit);
            if case % 3 == 0 {
                // Through a vertex: c + ζ(w·p) = n·p.
                let p = d.pick(&hull.mesh().vertices);
                let p = Vec3::from(p);
                surface.c = surface.n.dot(&p) - surface.elevation(surface.w.dot(&p)).unwrap();
            }
            crossed += usize::from(check(&hull, &surface, &format!("{name} case {case}")));
        }
        // Most surfaces cross the hull (a deep trough may leave it dry).
        assert!(crossed >= 45, "{name}: {crossed} of 60");
    }
}

/// Upright in a head sea with the surface's nodes on the mesh's vertex
/// columns and at the heights of its vertex rows, flat over some strips: the
/// surface passes through vertices and along the edges of the sides and
/// ends; and flat surfaces at the level of a vertex row.
#[test]
fn culled_kernel_equals_the_unculled_through_vertices_and_along_edges() {
    let mut d = Draw(0x2545_f491_4f6c_dd1d);
    for (name, hull) in hulls() {
        let rows = |k: usize| {
            let mut v: Vec<f64> = hull.mesh().vertices.iter().map(|p| p[k]).collect();
            v.sort_by(f64::total_cmp);
            v.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
            v
        };
        let (xs, zs) = (rows(0), rows(2));
        let (lo, hi) = hull.bounds();
        // The rows between a quarter and three quarters of the depth.
        let mid: Vec<f64> = zs
            .iter()
            .copied()
            .filter(|&z| z > lo.z + 0.25 * (hi.z - lo.z) && z < lo.z + 0.75 * (hi.z - lo.z))
            .collect();
        assert!(mid.len() > 2 && xs.len() > 10, "{name}");
        for case in 0..24 {
            let c = d.pick(&mid);
            // Nodes every few vertex columns of the box; on the Wigley's
            // (not evenly spaced) columns only at the ends.
            let step = 1 + (3.0 * d.next()) as usize;
            let ds = (xs[step] - xs[0]).max(1e-3);
            let nodes = ((hi.x - lo.x) / ds).ceil() as usize + 3;
            let mut zeta = Vec::with_capacity(nodes);
            for j in 0..nodes {
                let z = if case % 4 == 0 || (j > 0 && d.next() < 0.4) {
                    zeta.last().map_or(0.0, |&z| z)
                } else {
                    d.pick(&mid) - c
                };
                zeta.push(z);
            }
            // s = −x from the bow's vertex column, one strip beyond it.
            let surface = PiecewiseSurface {
                n: Vec3::z(),
                w: -Vec3::x(),
                c,
                s0: -hi.x - ds,
                ds,
                zeta,
            };
            assert!(check(&hull, &surface, &format!("{name} grid case {case}")));
        }
    }
}

/// The surface's range over strips j0..=j1 from the windows of the sparse
/// table equals the lowest and highest node over them, for every span of a
/// random surface (those of 64 nodes and more over the nodes themselves).
#[test]
fn strip_ranges_from_the_windows_equal_the_nodes() {
    let hull =
        Hull::from_mesh(crate::builtin::box_hull(60.0, 12.0, 9.0, [6, 2, 2]).unwrap()).unwrap();
    let mut d = Draw(0x5851_f42d_4c95_7f2d);
    for nodes in [2, 3, 7, 64, 65, 300] {
        let surface = PiecewiseSurface {
            n: Vec3::z(),
            w: Vec3::x(),
            c: 0.0,
            s0: -40.0,
            ds: 80.0 / (nodes - 1) as f64,
            zeta: (0..nodes).map(|_| d.next() - 0.5).collect(),
        };
        let l = Local::new(&hull, &surface);
        for j0 in 0..nodes - 1 {
            for j1 in j0..nodes - 1 {
                let z = &surface.zeta[j0..=j1 + 1];
                let lo = z.iter().copied().fold(f64::INFINITY, f64::min);
                let hi = z.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                assert_eq!(
                    l.range(j0, j1),
                    (lo, hi),
                    "{nodes} nodes, strips {j0}..={j1}"
                );
            }
        }
    }
}
