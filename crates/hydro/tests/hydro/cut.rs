//! Parts of hulls cut by planes (tanks): boxes against closed forms, a
//! Wigley hull against the kernel's own waterplane clipping and the analytic
//! offsets, additivity of complementary pieces, non-convex and holed
//! sections, and every error.

use crate::common::{box_hull, rel, wigley};

use capsize_hydro::math::Vec3;
use capsize_hydro::mesh::RawMesh;
use capsize_hydro::{Hull, HydroError, Tank, Waterplane};

fn plane(n: [f64; 3], c: f64) -> Waterplane {
    Waterplane::new(Vec3::from(n), c).unwrap()
}

/// A prism along x from `x0` to `x1` over a section in (y, z): `loops` are
/// closed rings of section points with the solid on their left (outer
/// boundary anticlockwise seen from +x, holes clockwise), `cap` triangles the
/// section anticlockwise.
fn prism(pts: &[[f64; 2]], loops: &[Vec<usize>], cap: &[[usize; 3]], x0: f64, x1: f64) -> Hull {
    let p = |x: f64, i: usize| [x, pts[i][0], pts[i][1]];
    let mut soup = vec![];
    for t in cap {
        soup.push([p(x1, t[0]), p(x1, t[1]), p(x1, t[2])]);
        soup.push([p(x0, t[0]), p(x0, t[2]), p(x0, t[1])]);
    }
    for lp in loops {
        for k in 0..lp.len() {
            let (a, b) = (lp[k], lp[(k + 1) % lp.len()]);
            soup.push([p(x0, a), p(x0, b), p(x1, b)]);
            soup.push([p(x0, a), p(x1, b), p(x1, a)]);
        }
    }
    let hull = Hull::from_mesh(RawMesh::from_soup(&soup).weld(1e-9)).unwrap();
    assert!(hull.warnings().is_empty(), "{:?}", hull.warnings());
    hull
}

/// The L-shaped section [0, 3] × [0, 1] ∪ [0, 1] × [0, 3] (area 5).
fn l_prism(x0: f64, x1: f64) -> Hull {
    let pts = [
        [0.0, 0.0],
        [3.0, 0.0],
        [3.0, 1.0],
        [1.0, 1.0],
        [1.0, 3.0],
        [0.0, 3.0],
    ];
    let cap = [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 5]];
    prism(&pts, &[vec![0, 1, 2, 3, 4, 5]], &cap, x0, x1)
}

/// The square ring [−2, 2]² minus (−1, 1)² (area 12).
fn ring_prism(x0: f64, x1: f64) -> Hull {
    let pts = [
        [-2.0, -2.0],
        [2.0, -2.0],
        [2.0, 2.0],
        [-2.0, 2.0],
        [-1.0, -1.0],
        [1.0, -1.0],
        [1.0, 1.0],
        [-1.0, 1.0],
    ];
    let mut cap = vec![];
    for k in 0..4 {
        let (o0, o1, i0, i1) = (k, (k + 1) % 4, 4 + k, 4 + (k + 1) % 4);
        cap.push([o0, o1, i1]);
        cap.push([o0, i1, i0]);
    }
    prism(&pts, &[vec![0, 1, 2, 3], vec![4, 7, 6, 5]], &cap, x0, x1)
}

fn assert_close(v: Vec3, w: Vec3, scale: f64, what: &str) {
    assert!((v - w).norm() <= 1e-12 * scale, "{what}: {v:?} vs {w:?}");
}

#[test]
fn a_box_cut_by_bulkheads_and_a_deck_is_the_smaller_box_exactly() {
    let (l, b, d) = (20.0, 8.0, 6.0);
    // Vertex rows every 2 m in x and y and every 1 m in z.
    let hull = box_hull(l, b, d, [10, 4, 6]);
    // On vertex rows, then between them.
    for (a, bb, h) in [(-6.0, 4.0, 3.0), (-5.3, 3.7, 2.6)] {
        let piece = hull
            .cut(&[
                plane([-1.0, 0.0, 0.0], -a),
                plane([1.0, 0.0, 0.0], bb),
                plane([0.0, 0.0, 1.0], h),
            ])
            .unwrap();
        assert!(piece.warnings().is_empty(), "{:?}", piece.warnings());
        let lp = bb - a;
        assert!(
            rel(piece.volume(), lp * b * h) < 1e-12,
            "{}",
            piece.volume()
        );
        assert_close(
            piece.centroid(),
            Vec3::new((a + bb) / 2.0, 0.0, h / 2.0),
            l,
            "centroid",
        );
        let (lo, hi) = piece.bounds();
        assert_close(lo, Vec3::new(a, -b / 2.0, 0.0), l, "lo");
        assert_close(hi, Vec3::new(bb, b / 2.0, h), l, "hi");
        // The same piece from cut_box, with unbounded y.
        let boxed = hull
            .cut_box(
                Vec3::new(a, f64::NEG_INFINITY, f64::NEG_INFINITY),
                Vec3::new(bb, f64::INFINITY, h),
            )
            .unwrap();
        assert!(rel(boxed.volume(), piece.volume()) < 1e-14);
        // The piece floats as a box of length b − a at a draught t < h.
        let t = 0.55 * h;
        let g = Vec3::new(0.0, 0.0, 1.0);
        let hs = piece
            .hydrostatics(&plane([0.0, 0.0, 1.0], t), 1.025, Some(g))
            .unwrap();
        assert!(rel(hs.volume_m3, lp * b * t) < 1e-12);
        assert_close(
            Vec3::from(hs.cob_m),
            Vec3::new((a + bb) / 2.0, 0.0, t / 2.0),
            l,
            "B",
        );
        assert_close(
            Vec3::from(hs.cof_m),
            Vec3::new((a + bb) / 2.0, 0.0, t),
            l,
            "F",
        );
        assert!(rel(hs.waterplane_area_m2, lp * b) < 1e-12);
        assert!(rel(hs.wetted_surface_m2, lp * b + 2.0 * (lp + b) * t) < 1e-12);
        assert!(rel(hs.bmt_m, b * b / (12.0 * t)) < 1e-12);
        assert!(rel(hs.bml_m, lp * lp / (12.0 * t)) < 1e-12);
        assert!(rel(hs.j_xi_m4, lp * b.powi(3) / 12.0) < 1e-12);
        assert!(rel(hs.j_eta_m4, b * lp.powi(3) / 12.0) < 1e-12);
        assert!(rel(hs.gmt_m.unwrap(), t / 2.0 + b * b / (12.0 * t) - 1.0) < 1e-12);
        // Its total volume is the box's: the top of the piece at z = h is
        // a cap of the cut, the deck is gone.
        assert!(piece.submerged(&plane([0.0, 0.0, 1.0], h + 1.0)).volume > 0.0);
    }
}

#[test]
fn a_cut_along_a_face_keeps_the_face_once() {
    let (l, b, d) = (20.0, 8.0, 6.0);
    let hull = box_hull(l, b, d, [10, 4, 6]);
    let n_tri = hull.triangle_count();
    // The deck z = D and the bow x = L/2 are faces with outward normal +n:
    // kept, nothing capped, nothing changes.
    for p in [
        plane([0.0, 0.0, 1.0], d),
        plane([1.0, 0.0, 0.0], l / 2.0),
        plane([0.0, 0.0, -1.0], 0.0),
    ] {
        let piece = hull.cut(&[p]).unwrap();
        assert_eq!(piece.triangle_count(), n_tri);
        assert!(rel(piece.volume(), l * b * d) < 1e-14);
    }
    // A plane beyond the hull on the kept side changes nothing either.
    let piece = hull.cut(&[plane([0.3, -0.2, 1.0], 50.0)]).unwrap();
    assert_eq!(piece.triangle_count(), n_tri);
    // The same plane twice: the first cap lies in the second plane with
    // normal +n, so it is kept and not capped again.
    let x = plane([1.0, 0.0, 0.0], 3.0);
    let once = hull.cut(&[x]).unwrap();
    let twice = hull.cut(&[x, x]).unwrap();
    assert_eq!(once.triangle_count(), twice.triangle_count());
    assert!(rel(twice.volume(), (l / 2.0 + 3.0) * b * d) < 1e-12);
    // A tank on the bottom, against the stern, to starboard of the
    // centreplane: three of its planes hold existing faces, one of them
    // (y = 0) a row of vertices inside the bottom and the transom.
    let tank = hull
        .cut_box(
            Vec3::new(-l / 2.0, -b / 2.0, 0.0),
            Vec3::new(-4.0, 0.0, 2.5),
        )
        .unwrap();
    assert!(rel(tank.volume(), 6.0 * 4.0 * 2.5) < 1e-12);
    assert_close(tank.centroid(), Vec3::new(-7.0, -2.0, 1.25), l, "tank");
}

/// The Wigley piece a ≤ x ≤ b, z ≤ h against the kernel: `hull` clipped
/// by the waterplane z = h (analytic cap) against the cut (built cap), and
/// the piece as the difference of the kernel's volumes of the part below
/// z = h aft of x = b and aft of x = a.
fn check_against_kernel(hull: &Hull, a: f64, bb: f64, h: f64) -> Hull {
    let l = 100.0;
    let below = hull.cut(&[plane([0.0, 0.0, 1.0], h)]).unwrap();
    let s = hull.submerged(&plane([0.0, 0.0, 1.0], h));
    assert!(rel(below.volume(), s.volume) < 1e-12);
    assert_close(below.centroid(), s.cob, l, "below z = h");
    let piece = hull
        .cut(&[
            plane([0.0, 0.0, 1.0], h),
            plane([1.0, 0.0, 0.0], bb),
            plane([-1.0, 0.0, 0.0], -a),
        ])
        .unwrap();
    let (sb, sa) = (
        below.submerged(&plane([1.0, 0.0, 0.0], bb)),
        below.submerged(&plane([1.0, 0.0, 0.0], a)),
    );
    let v = sb.volume - sa.volume;
    let m = sb.cob * sb.volume - sa.cob * sa.volume;
    assert!(rel(piece.volume(), v) < 1e-12, "{} vs {v}", piece.volume());
    assert_close(piece.centroid() * piece.volume(), m, l * v, "moment");
    piece
}

#[test]
fn a_wigley_piece_matches_the_kernel_and_the_analytic_offsets() {
    let (l, b, t) = (100.0, 10.0, 6.0);
    let (a, bb, h) = (-20.3, 13.7, 0.63 * t);
    let mut errors = vec![];
    for n in [[16, 8, 4], [32, 16, 8], [64, 32, 16]] {
        let hull = wigley(n);
        // Route 1, exact for the mesh: the kernel. Also on stations and a
        // vertex row (x = −25, 12.5 and z = 3 are on every mesh here).
        check_against_kernel(&hull, -25.0, 12.5, 3.0);
        let piece = check_against_kernel(&hull, a, bb, h);
        // Route 2: the analytic offsets y = ±(B/2)(1 − ξ²)(1 − ζ²).
        let x0 = (bb - a) - 4.0 / (3.0 * l * l) * (bb.powi(3) - a.powi(3));
        let x1 = (bb * bb - a * a) / 2.0 - (bb.powi(4) - a.powi(4)) / (l * l);
        let w0 = (t - h) / t;
        let z0 = t * (2.0 / 3.0 - (w0 - w0.powi(3) / 3.0));
        let f = |w: f64| w - w * w / 2.0 - w.powi(3) / 3.0 + w.powi(4) / 4.0;
        let z1 = t * t * (f(1.0) - f(w0));
        let v_exact = b * x0 * z0;
        let c_exact = Vec3::new(x1 / x0, 0.0, z1 / z0);
        let ev = rel(piece.volume(), v_exact);
        let ec = (piece.centroid() - c_exact).norm() / l;
        println!(
            "n = {n:?}: V = {:.6} (exact {v_exact:.6}, rel {ev:.3e}), centroid error / L {ec:.3e}",
            piece.volume()
        );
        errors.push((ev, ec));
    }
    // Second order: each halving of the panels divides the error by ~4.
    for k in 1..errors.len() {
        let r = errors[k - 1].0 / errors[k].0;
        assert!((3.5..4.5).contains(&r), "volume error ratio {r}");
    }
    let last = errors.last().unwrap();
    assert!(last.0 < 1e-3 && last.1 < 1e-5, "{last:?}");
}

#[test]
fn complementary_pieces_add_up_to_the_hull() {
    let hull = wigley([40, 12, 6]);
    let (v, m) = (hull.volume(), hull.centroid() * hull.volume());
    for (n, c) in [
        ([1.0, 0.0, 0.0], 7.3),
        ([1.0, 0.0, 0.0], 0.0), // through a station
        ([0.0, 0.0, 1.0], 6.0), // through the waterline's vertex row
        ([0.2, -0.4, 1.0], 4.1),
        ([0.0, 1.0, 0.0], 0.0), // the centreplane, through stem and keel
    ] {
        let p = plane(n, c);
        let q = Waterplane { n: -p.n, c: -p.c };
        let (a, b) = (hull.cut(&[p]).unwrap(), hull.cut(&[q]).unwrap());
        assert!(
            a.warnings().is_empty() && b.warnings().is_empty(),
            "{:?} {:?}",
            a.warnings(),
            b.warnings()
        );
        let sum = a.volume() + b.volume();
        assert!(rel(sum, v) < 1e-12, "{n:?} {c}: {sum} vs {v}");
        let ms = a.centroid() * a.volume() + b.centroid() * b.volume();
        println!(
            "{n:?}·p = {c}: volume rel error {:.1e}, moment error / (V L) {:.1e}",
            rel(sum, v),
            (ms - m).norm() / (v * 100.0)
        );
        assert!(
            (ms - m).norm() <= 1e-12 * v * 100.0,
            "{n:?} {c}: {ms:?} vs {m:?}"
        );
        // Each is the kernel's submerged part on its side.
        let s = hull.submerged(&p);
        assert!(rel(a.volume(), s.volume) < 1e-12);
    }
}

#[test]
fn non_convex_and_holed_sections_are_capped_exactly() {
    let len = 4.0;
    let lp = l_prism(0.0, len);
    assert!(rel(lp.volume(), 5.0 * len) < 1e-14);
    // A transverse cut: the section is the non-convex L.
    let piece = lp
        .cut_box(
            Vec3::new(1.0, f64::NEG_INFINITY, f64::NEG_INFINITY),
            Vec3::repeat(f64::INFINITY),
        )
        .unwrap();
    assert!(rel(piece.volume(), 5.0 * 3.0) < 1e-14);
    assert_close(piece.centroid(), Vec3::new(2.5, 1.1, 1.1), 4.0, "L");
    // Its surface is 2 × 5 + 12 × 3: the L cap is triangulated without
    // overlap (a fan from a corner would fold over the concave corner).
    let all = piece.submerged(&plane([0.0, 0.0, 1.0], 10.0));
    assert!(rel(all.wetted, 46.0) < 1e-14, "{}", all.wetted);
    // A slanted cut y + z ≥ 2.5 across the concave corner leaves the two
    // arms' ends: two loops, each of section area 1 with centroid
    // (ȳ, z̄) = (59/24, 7/12) in the horizontal arm and mirrored in the
    // vertical one.
    let s = 0.5f64.sqrt();
    let arms = lp.cut(&[plane([0.0, -s, -s], -2.5 * s)]).unwrap();
    assert!(rel(arms.volume(), 2.0 * len) < 1e-13, "{}", arms.volume());
    let yz = (59.0 / 24.0 + 7.0 / 12.0) / 2.0;
    assert_close(arms.centroid(), Vec3::new(len / 2.0, yz, yz), 4.0, "arms");
    // Through the concave corner exactly: y + z ≥ 2 (the arms touch along
    // the corner's edge; the cut is one loop passing through it).
    let arms = lp.cut(&[plane([0.0, -s, -s], -2.0 * s)]).unwrap();
    assert!(rel(arms.volume(), 3.0 * len) < 1e-13, "{}", arms.volume());
    // A ring: a transverse cut has a section with a hole (an outer loop and
    // a hole loop), a cut z ≤ 0 two separate strips.
    let ring = ring_prism(-1.0, 2.0);
    assert!(rel(ring.volume(), 12.0 * 3.0) < 1e-14);
    let holed = ring.cut(&[plane([1.0, 0.0, 0.0], 0.5)]).unwrap();
    assert!(rel(holed.volume(), 12.0 * 1.5) < 1e-14);
    assert_close(holed.centroid(), Vec3::new(-0.25, 0.0, 0.0), 4.0, "ring");
    // The hole is capped with its outer loop (earcut with holes), so the cap does not cover
    // it: the surface is 2 × 12 + (16 + 8) × 1.5.
    let all = holed.submerged(&plane([0.0, 0.0, 1.0], 10.0));
    assert!(rel(all.wetted, 60.0) < 1e-14, "{}", all.wetted);
    // Cut again by a slanted plane through the hole, and by one that
    // misses it: the kernel agrees.
    for (n, c) in [([1.0, 0.3, -0.2], 0.1), ([-0.2, 1.0, 0.1], 1.5)] {
        let p = plane(n, c);
        let v = holed.cut(&[p]).unwrap().volume();
        assert!(rel(v, holed.submerged(&p).volume) < 1e-13, "{n:?}");
    }
    let u = ring.cut(&[plane([0.0, 0.0, 1.0], 0.0)]).unwrap();
    assert!(rel(u.volume(), 6.0 * 3.0) < 1e-14);
    // z̄ of the U: the bottom bar (4 × 1 at z̄ = −1.5) and two legs
    // (1 × 1 each at z̄ = −0.5).
    assert_close(
        u.centroid(),
        Vec3::new(0.5, 0.0, (-1.5 * 4.0 - 0.5 * 2.0) / 6.0),
        4.0,
        "U",
    );
    // The U's waterplane at z = −0.2 is the two strips: area 2 × 3.
    let hs = u.submerged(&plane([0.0, 0.0, 1.0], -0.2));
    assert!(rel(hs.area, 6.0) < 1e-14);
    let all = u.submerged(&plane([0.0, 0.0, 1.0], 10.0));
    assert!(rel(all.wetted, 54.0) < 1e-14, "{}", all.wetted);
}

#[test]
fn every_bad_cut_is_a_typed_error() {
    let hull = box_hull(10.0, 4.0, 3.0, [2, 2, 2]);
    let bad = |r: Result<Hull, HydroError>, what: &str| match r {
        Err(HydroError::InvalidParameter { reason, .. }) => {
            assert!(reason.contains(what), "{reason}")
        }
        other => panic!("expected an invalid parameter ({what}), got {other:?}"),
    };
    let nothing = "the planes leave nothing of the hull";
    // Non-finite or zero planes.
    for p in [
        Waterplane {
            n: Vec3::z(),
            c: f64::NAN,
        },
        Waterplane {
            n: Vec3::z(),
            c: f64::INFINITY,
        },
        Waterplane {
            n: Vec3::new(f64::NAN, 0.0, 1.0),
            c: 1.0,
        },
        Waterplane {
            n: Vec3::zeros(),
            c: 1.0,
        },
    ] {
        bad(
            hull.cut(&[plane([1.0, 0.0, 0.0], 0.0), p]),
            "cutting plane 1",
        );
    }
    // Planes that leave nothing: below the keel, the bottom face's far side,
    // two bulkheads facing apart, a box of no length.
    bad(hull.cut(&[plane([0.0, 0.0, 1.0], -1.0)]), nothing);
    bad(hull.cut(&[plane([0.0, 0.0, 1.0], 0.0)]), nothing);
    bad(hull.cut(&[plane([-1.0, 0.0, 0.0], -5.0)]), nothing);
    bad(
        hull.cut(&[plane([1.0, 0.0, 0.0], -1.0), plane([-1.0, 0.0, 0.0], 1.0)]),
        nothing,
    );
    bad(
        hull.cut_box(Vec3::new(1.0, -9.0, -9.0), Vec3::new(1.0, 9.0, 9.0)),
        nothing,
    );
    // Bad boxes.
    let inf = f64::INFINITY;
    bad(
        hull.cut_box(Vec3::new(f64::NAN, 0.0, 0.0), Vec3::repeat(inf)),
        "bounds on x",
    );
    bad(
        hull.cut_box(Vec3::new(0.0, inf, 0.0), Vec3::repeat(inf)),
        "bounds on y",
    );
    bad(
        hull.cut_box(Vec3::repeat(-inf), Vec3::new(1.0, 1.0, -inf)),
        "bounds on z",
    );
    bad(
        hull.cut_box(Vec3::new(0.0, 0.0, 2.0), Vec3::new(1.0, 1.0, 1.0)),
        "exceeds",
    );
    // A normal that is not unit: the half-space 2x ≤ 2 is x ≤ 1.
    let half = hull
        .cut(&[Waterplane {
            n: Vec3::new(2.0, 0.0, 0.0),
            c: 2.0,
        }])
        .unwrap();
    assert!(rel(half.volume(), 6.0 * 4.0 * 3.0) < 1e-14);
    // No planes: a copy.
    assert!(rel(hull.cut(&[]).unwrap().volume(), 120.0) < 1e-14);
}

#[test]
fn wing_tanks_cut_from_a_wigley_hull_are_mirror_images_and_fill_by_level() {
    let hull = wigley([40, 12, 6]);
    let inf = f64::INFINITY;
    // Between stations at x = −10 and 15, above a tank top at z = 0.5,
    // below z = 4, on each side of the centreline bulkhead y = 0.
    let stbd = hull
        .cut_box(Vec3::new(-10.0, -inf, 0.5), Vec3::new(15.0, 0.0, 4.0))
        .unwrap();
    let port = hull
        .cut_box(Vec3::new(-10.0, 0.0, 0.5), Vec3::new(15.0, inf, 4.0))
        .unwrap();
    assert!(rel(stbd.volume(), port.volume()) < 1e-12);
    let (cs, cp) = (stbd.centroid(), port.centroid());
    assert!(cs.y < 0.0 && (cs.y + cp.y).abs() < 1e-12 * 100.0);
    assert!((cs.x - cp.x).abs() < 1e-12 * 100.0 && (cs.z - cp.z).abs() < 1e-12 * 100.0);
    // Both together are the piece without the centreline bulkhead.
    let both = hull
        .cut_box(Vec3::new(-10.0, -inf, 0.5), Vec3::new(15.0, inf, 4.0))
        .unwrap();
    assert!(rel(stbd.volume() + port.volume(), both.volume()) < 1e-12);
    // As a tank, its liquid at level z = 2 is the piece cut at z = 2.
    let tank = Tank::new("2S", stbd.clone(), 0.98).unwrap();
    assert!(rel(tank.capacity_m3(), 0.98 * stbd.volume()) < 1e-15);
    let lower = stbd.cut(&[plane([0.0, 0.0, 1.0], 2.0)]).unwrap();
    assert!(rel(tank.volume_at_level(2.0).unwrap(), 0.98 * lower.volume()) < 1e-12);
}
