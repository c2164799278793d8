//! Free-floating equilibrium against the wall-sided closed forms, and the
//! invariance of hydrostatics under rigid motions of the mesh.

use capsize_hydro::builtin;
use capsize_hydro::math::Vec3;
use capsize_hydro::mesh::RawMesh;
use capsize_hydro::{Condition, Hull, Loading, Waterplane};
use proptest::prelude::*;

/// Solves tan φ·(GM + ½BM·tan²φ) = y by bisection on t = tan φ.
fn wall_sided_root(gm: f64, bm: f64, y: f64) -> f64 {
    let f = |t: f64| t * (gm + 0.5 * bm * t * t) - y;
    let (mut a, mut b) = (0.0, 10.0);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if f(m) < 0.0 { a = m } else { b = m }
    }
    (0.5 * (a + b)).atan()
}

#[test]
fn box_with_off_centre_g_heels_and_trims_as_the_wall_sided_formulas_say() {
    let (l, b, d, t, kg) = (40.0, 10.0, 10.0, 4.0, 4.0);
    let hull = Hull::from_mesh(builtin::box_hull(l, b, d, [4, 2, 2]).unwrap()).unwrap();
    let bm = b * b / (12.0 * t);
    let gm = t / 2.0 + bm - kg;
    let yg = 0.3;
    let e = hull
        .equilibrium(
            &Loading::from_volume(l * b * t, Vec3::new(0.0, yg, kg)).unwrap(),
            1.025,
        )
        .unwrap();
    let phi = wall_sided_root(gm, bm, yg).to_degrees();
    assert!((e.heel_deg - phi).abs() < 1e-8, "{} vs {}", e.heel_deg, phi);
    assert!(e.trim_deg.abs() < 1e-8 && e.stable);
    assert!((e.draft_m.unwrap() - t).abs() < 1e-9);
    // Trim: G forward by x_G.
    let bml = l * l / (12.0 * t);
    let gml = t / 2.0 + bml - kg;
    let xg = 1.5;
    let e = hull
        .equilibrium(
            &Loading::from_volume(l * b * t, Vec3::new(xg, 0.0, kg)).unwrap(),
            1.025,
        )
        .unwrap();
    let theta = wall_sided_root(gml, bml, xg).to_degrees();
    assert!(
        (e.trim_deg - theta).abs() < 1e-8,
        "{} vs {}",
        e.trim_deg,
        theta
    );
    assert!(e.heel_deg.abs() < 1e-8);
    assert!(e.residual_arm_m < 1e-8);
}

#[test]
fn the_bracketed_fallback_agrees_with_newton() {
    let hull = Hull::from_mesh(builtin::pontoon(30.0, 12.0, 8.0, 8.0, [3, 2, 2]).unwrap()).unwrap();
    let load = Loading::from_volume(0.4 * hull.volume(), Vec3::new(0.5, 0.2, 3.0)).unwrap();
    let a = hull.equilibrium(&load, 1.025).unwrap();
    let b = hull.equilibrium_bracketed(&load, 1.025).unwrap();
    assert!(
        (a.heel_deg - b.heel_deg).abs() < 1e-6 && (a.trim_deg - b.trim_deg).abs() < 1e-6,
        "{a:?} {b:?}"
    );
    assert!(a.heel_deg.abs() > 0.1 && a.trim_deg.abs() > 0.1);
}

#[test]
fn an_unstable_upright_box_finds_its_angle_of_loll() {
    // GM < 0 upright: the stable state is at the angle of loll,
    // tan²φ = −2GM/BM (wall-sided).
    let (l, b, d, t) = (40.0, 10.0, 10.0, 4.0);
    let bm = b * b / (12.0 * t);
    let kg = t / 2.0 + bm + 0.2;
    let hull = Hull::from_mesh(builtin::box_hull(l, b, d, [4, 2, 2]).unwrap()).unwrap();
    let e = hull
        .equilibrium(
            &Loading::from_volume(l * b * t, Vec3::new(0.0, 0.0, kg)).unwrap(),
            1.025,
        )
        .unwrap();
    let loll = (2.0 * 0.2 / bm).sqrt().atan().to_degrees();
    assert!(e.stable);
    assert!(
        (e.heel_deg.abs() - loll).abs() < 1e-7,
        "{} vs {}",
        e.heel_deg,
        loll
    );
}

#[test]
fn equilibrium_of_a_mass_uses_the_density() {
    let hull = Hull::from_spec_or_path("wigley:L=100,B=10,T=6.25,D=10,nx=40,nz_below=8").unwrap();
    let mass = 1.025 * 0.5 * hull.volume();
    let e = hull
        .equilibrium(
            &Loading::from_mass(mass, 1.025, Vec3::new(0.0, 0.0, 3.0)).unwrap(),
            1.025,
        )
        .unwrap();
    assert!((e.hydrostatics.displacement_t - mass).abs() < 1e-9 * mass);
    assert!(e.heel_deg.abs() < 1e-9 && e.trim_deg.abs() < 1e-9);
}

fn rotate(v: [f64; 3], r: &nalgebra::Rotation3<f64>, t: &Vec3) -> [f64; 3] {
    (r * Vec3::from(v) + t).into()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, .. ProptestConfig::default() })]
    #[test]
    fn rigid_motions_change_nothing(
        ax in -1.0f64..1.0, ay in -1.0f64..1.0, az in -1.0f64..1.0,
        tx in -500.0f64..500.0, ty in -500.0f64..500.0, tz in -500.0f64..500.0,
        heel in -60.0f64..60.0, trim in -5.0f64..5.0, draft in 2.0f64..5.0,
    ) {
        let raw = builtin::pontoon(20.0, 12.0, 6.0, 7.0, [4, 3, 3]).unwrap();
        let hull = Hull::from_mesh(raw.clone()).unwrap();
        let r = nalgebra::Rotation3::new(Vec3::new(ax, ay, az));
        let t = Vec3::new(tx, ty, tz);
        let moved = RawMesh { vertices: raw.vertices.iter().map(|v| rotate(*v, &r, &t)).collect(), triangles: raw.triangles.clone() };
        let hull2 = Hull::from_mesh(moved).unwrap();
        let p = Waterplane::from_draft_heel_trim(draft, heel, trim).unwrap();
        let n2 = r * p.n;
        let p2 = Waterplane { n: n2, c: p.c + n2.dot(&t) };
        let (s1, s2) = (hull.submerged(&p), hull2.submerged(&p2));
        let tol = 1e-9;
        prop_assert!((s1.volume - s2.volume).abs() < tol * s1.volume);
        prop_assert!((s1.area - s2.area).abs() < tol * s1.area);
        prop_assert!((s1.wetted - s2.wetted).abs() < tol * s1.wetted);
        prop_assert!((r * s1.cob + t - s2.cob).norm() < tol * 100.0);
        prop_assert!((r * s1.cof + t - s2.cof).norm() < tol * 100.0);
        // In-plane invariants of the second moments: trace and determinant.
        let (tr1, tr2) = (s1.j_xi + s1.j_eta, s2.j_xi + s2.j_eta);
        prop_assert!((tr1 - tr2).abs() < tol * tr1);
        let (d1, d2) = (s1.j_xi * s1.j_eta - s1.d * s1.d, s2.j_xi * s2.j_eta - s2.d * s2.d);
        prop_assert!((d1 - d2).abs() < 1e-8 * d1.abs());
    }
}

#[test]
fn results_are_bitwise_identical_with_one_and_two_threads_and_blocks_match_brute_force() {
    let hull =
        Hull::from_spec_or_path("wigley:L=100,B=10,T=6.25,D=10,nx=400,nz_below=60,nz_above=10")
            .unwrap();
    assert!(hull.triangle_count() > 50_000);
    let p = Waterplane::from_draft_heel_trim(5.0, 12.0, 0.5).unwrap();
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(|| hull.sums(&p));
    let two = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap()
        .install(|| hull.sums(&p));
    assert_eq!(format!("{one:?}"), format!("{two:?}"));
    let load = Loading::from_volume(0.4 * hull.volume(), Vec3::new(0.0, 0.0, 4.0)).unwrap();
    let heels: Vec<f64> = (0..=30).map(|i| 3.0 * i as f64).collect();
    let g1 = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(|| hull.gz_fixed_trim(&load, &heels, 0.0).unwrap());
    let g2 = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap()
        .install(|| hull.gz_fixed_trim(&load, &heels, 0.0).unwrap());
    for (a, b) in g1.points.iter().zip(&g2.points) {
        assert_eq!(a.gz_m.to_bits(), b.gz_m.to_bits());
    }
    // The block test against brute-force clipping of every triangle, at
    // generic and degenerate planes (through the vertex row at z = T).
    for q in [
        p,
        Waterplane {
            n: Vec3::z(),
            c: 6.25,
        },
        Waterplane::from_draft_heel_trim(9.0, -30.0, 2.0).unwrap(),
    ] {
        let (a, b) = (hull.sums(&q), hull.sums_brute_force(&q));
        assert!((a.vol6 - b.vol6).abs() < 1e-12 * b.vol6.abs().max(1.0));
        assert!((a.a2 - b.a2).abs() < 1e-12 * b.a2.abs());
        assert!((a.wet2 - b.wet2).abs() < 1e-12 * b.wet2);
        for k in 0..3 {
            assert!((a.mom24[k] - b.mom24[k]).abs() < 1e-11 * b.vol6.abs() * 100.0);
        }
        assert_eq!(
            a.wet_triangles + a.dry_triangles,
            b.wet_triangles + b.dry_triangles
        );
    }
}

/// G above M on a box 40 × 10 × 10 at draught 4 with KG 9: GZ is negative
/// at every heel in (0°, 180°) (the balanced curve is odd about 0 and 180),
/// so the only stable position is inverted, where the box floats with its
/// deck 4 m under water: G is 1 m above the deck, B 2 m above it, and
/// GM_T = 2 + 100/48 − 1.
#[test]
fn g_above_m_with_no_angle_of_loll_floats_inverted_and_says_so() {
    let hull = Hull::from_mesh(builtin::box_hull(40.0, 10.0, 10.0, [4, 2, 2]).unwrap()).unwrap();
    let load = Loading::from_volume(1600.0, Vec3::new(0.0, 0.0, 9.0)).unwrap();
    let e = hull.equilibrium(&load, 1.025).unwrap();
    assert_eq!(e.condition, Condition::Inverted);
    assert!(e.stable);
    assert_eq!(e.heel_deg, 180.0, "never −180°");
    assert!(e.trim_deg.abs() < 1e-9);
    // The water stands at z = 6 in ship axes: the deck (z = 10) is 4 m under.
    assert!((e.draft_m.expect("a draught when inverted") - 6.0).abs() < 1e-9);
    assert!((e.hydrostatics.gmt_m.unwrap() - (2.0 + 100.0 / 48.0 - 1.0)).abs() < 1e-9);
    assert_eq!(e.hydrostatics.heel_deg, 180.0);
    assert!(
        e.note.contains("inverted") && e.note.contains("upright GM_T = -4.9167"),
        "{}",
        e.note
    );
    assert!(e.alternatives.is_empty());
    let all = hull.stable_equilibria(&load, 1.025).unwrap();
    assert_eq!(all.len(), 1);
}

/// G above M with a loll: box B = 20, T = 10, D = 20, KG 8.6, wall-sided to
/// 45°, so the loll is at tan φ = √(−2 GM/BM) = 0.4 to either side. With
/// no upright moment the port one is returned and the starboard one listed;
/// G off to starboard drives the hull to the starboard loll, although the
/// port one is then nearer upright.
#[test]
fn g_above_m_lolls_to_the_nearest_side_and_lists_the_other() {
    let hull = Hull::from_mesh(builtin::box_hull(40.0, 20.0, 20.0, [2, 2, 2]).unwrap()).unwrap();
    let load = Loading::from_volume(8000.0, Vec3::new(0.0, 0.0, 8.6)).unwrap();
    let loll = 0.4f64.atan().to_degrees();
    let e = hull.equilibrium(&load, 1.025).unwrap();
    assert_eq!(e.condition, Condition::Loll);
    assert!((e.heel_deg - loll).abs() < 1e-6, "{}", e.heel_deg);
    assert_eq!(e.alternatives.len(), 1, "{:?}", e.alternatives);
    assert!((e.alternatives[0].heel_deg + loll).abs() < 1e-6);
    assert_eq!(e.alternatives[0].condition, Condition::Loll);
    assert!(e.note.contains("lolls to 21.8014° to port"), "{}", e.note);
    assert!(
        e.note.contains("also stable: 21.8014° to starboard"),
        "{}",
        e.note
    );
    // An off-centre G to starboard picks the starboard loll.
    let load = Loading::from_volume(8000.0, Vec3::new(0.0, -0.01, 8.6)).unwrap();
    let e = hull.equilibrium(&load, 1.025).unwrap();
    assert!(
        e.heel_deg < -loll && e.condition == Condition::Loll,
        "{e:?}"
    );
    assert!(
        e.alternatives[0].heel_deg.abs() < loll,
        "{:?}",
        e.alternatives
    );
    // The upright GM is negative although the equilibrium's is positive.
    let up = hull.upright(&load, 1.025).unwrap();
    assert!((up.gmt_m.unwrap() - (5.0 + 400.0 / 120.0 - 8.6)).abs() < 1e-9);
    assert!(e.hydrostatics.gmt_m.unwrap() > 0.0);
}

#[test]
fn stable_upright_and_heeled_loadings_are_named() {
    let hull = Hull::from_mesh(builtin::box_hull(40.0, 10.0, 10.0, [4, 2, 2]).unwrap()).unwrap();
    let e = hull
        .equilibrium(
            &Loading::from_volume(1600.0, Vec3::new(0.0, 0.0, 4.0)).unwrap(),
            1.025,
        )
        .unwrap();
    assert_eq!(e.condition, Condition::Upright);
    let e = hull
        .equilibrium(
            &Loading::from_volume(1600.0, Vec3::new(0.0, 0.3, 4.0)).unwrap(),
            1.025,
        )
        .unwrap();
    assert_eq!(e.condition, Condition::Heeled);
    assert!(e.heel_deg > 0.0 && e.note.contains("to port"), "{}", e.note);
}

/// About z' the heel-0 waterplane is the initial one whatever the twist: its
/// GZ is zero by construction when the initial waterplane is the balanced
/// upright one, and the point is unbalanced (not a spurious ±90° twist)
/// when it is not.
#[test]
fn z_axis_reference_heel_has_zero_gz_and_no_spurious_twist() {
    use capsize_hydro::{Axis, Orientation};
    let hull = Hull::from_mesh(builtin::box_hull(40.0, 10.0, 10.0, [4, 2, 2]).unwrap()).unwrap();
    for lcg in [0.0, 2.0] {
        let load = Loading::from_volume(1600.0, Vec3::new(lcg, 0.0, 9.0)).unwrap();
        let up = hull.upright(&load, 1.025).unwrap();
        let o = Orientation {
            axis: Axis::Z,
            theta0: up.trim_deg.to_radians(),
            psi: 0.0,
        };
        let c = hull.gz_free_trim(&load, &[0.0, 5.0, 10.0], &o).unwrap();
        let p0 = &c.points[0];
        assert!(p0.balanced && p0.gz_m.unwrap().abs() < 1e-12, "{p0:?}");
        assert_eq!(p0.trim_deg, Some(0.0));
        for p in &c.points {
            assert!(p.trim_deg.unwrap().abs() < 89.5, "{p:?}");
        }
        // G above M: the arm capsizes.
        assert!(c.points[1].gz_m.unwrap() < 0.0);
        // An initial trim that does not balance leaves heel 0 unbalanced.
        let off = Orientation {
            theta0: (up.trim_deg - 0.5).to_radians(),
            ..o
        };
        let c = hull.gz_free_trim(&load, &[0.0, 5.0], &off).unwrap();
        assert!(!c.points[0].balanced && c.points[0].gz_m.is_none());
        assert!(
            c.points
                .iter()
                .all(|p| p.trim_deg.is_none_or(|t| t.abs() < 89.5))
        );
    }
}
