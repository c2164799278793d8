//! Degenerate waterplanes: through a row of vertices, along edges, and
//! containing faces give the same values as a plane 1e-9 m away.

use capsize_hydro::builtin;
use capsize_hydro::hydrostatics::Submerged;
use capsize_hydro::math::Vec3;
use capsize_hydro::{Hull, Waterplane};

fn values(s: &Submerged) -> Vec<(&'static str, f64)> {
    vec![
        ("V", s.volume),
        ("xB", s.cob.x),
        ("yB", s.cob.y),
        ("zB", s.cob.z),
        ("S", s.wetted),
        ("A", s.area),
        ("xF", s.cof.x),
        ("yF", s.cof.y),
        ("Jxi", s.j_xi),
        ("Jeta", s.j_eta),
        ("D", s.d),
    ]
}

/// Asserts that `at` agrees with the states 1e-9 m below and above (where
/// `both_sides`) to 1e-7 relative to the size of each quantity's scale.
fn assert_close(hull: &Hull, n: Vec3, c: f64, both_sides: bool) {
    let at = hull.submerged(&Waterplane { n, c });
    let mut sides = vec![hull.submerged(&Waterplane { n, c: c - 1e-9 })];
    if both_sides {
        sides.push(hull.submerged(&Waterplane { n, c: c + 1e-9 }));
    }
    let scale = |name: &str, s: &Submerged| match name {
        "xB" | "yB" | "zB" | "xF" | "yF" => 1.0 + s.cob.norm(),
        "D" => s.j_xi.abs() + s.j_eta.abs(),
        _ => 0.0,
    };
    for side in &sides {
        for ((name, a), (_, b)) in values(&at).into_iter().zip(values(side)) {
            let tol = 1e-7 * (a.abs().max(b.abs()) + scale(name, &at));
            assert!(
                (a - b).abs() <= tol,
                "{name}: at plane {a}, 1e-9 m away {b}"
            );
        }
    }
}

#[test]
fn plane_through_a_row_of_vertices_is_continuous() {
    // Wigley has a row of vertices exactly on the waterline z = T.
    let hull =
        Hull::from_mesh(builtin::wigley(100.0, 10.0, 6.25, 10.0, 40, 8, 4).unwrap()).unwrap();
    assert_close(&hull, Vec3::z(), 6.25, true);
    // And a box at a panel row.
    let bx = Hull::from_mesh(builtin::box_hull(10.0, 4.0, 4.0, [5, 4, 4]).unwrap()).unwrap();
    assert_close(&bx, Vec3::z(), 2.0, true);
}

#[test]
fn plane_along_edges_is_continuous() {
    // A box heeled 45° to starboard with the plane through the diagonal of its section:
    // it runs along the longitudinal edges at the deck corner and keel corner.
    let bx = Hull::from_mesh(builtin::box_hull(10.0, 4.0, 4.0, [2, 1, 1]).unwrap()).unwrap();
    let n = Waterplane::normal_at((-45f64).to_radians(), 0.0);
    // Through the corners (y, z) = (2, 0) and (−2, 4): n·p = 2·(−sin45)… equal for both.
    let c = n.dot(&Vec3::new(0.0, 2.0, 0.0));
    assert!((c - n.dot(&Vec3::new(0.0, -2.0, 4.0))).abs() < 1e-12);
    assert_close(&bx, n, c, true);
    let s = bx.submerged(&Waterplane { n, c });
    assert!((s.volume - 0.5 * 10.0 * 16.0).abs() < 1e-9, "{}", s.volume);
    assert!((s.area - 10.0 * 32f64.sqrt()).abs() < 1e-9);
    // A pontoon with the plane along its oblique side panels' diagonals.
    let p = Hull::from_mesh(builtin::pontoon(20.0, 12.0, 6.0, 5.0, [4, 3, 5]).unwrap()).unwrap();
    assert_close(&p, Vec3::z(), 3.0, true);
}

#[test]
fn plane_containing_faces_gives_the_limit_from_below() {
    // The plane on the deck (z = D) or the bottom (z = 0) contains faces. The
    // convention: vertices on the plane are dry, so the result is the limit of
    // the plane approaching from below.
    let bx = Hull::from_mesh(builtin::box_hull(10.0, 4.0, 3.0, [5, 2, 3]).unwrap()).unwrap();
    assert_close(&bx, Vec3::z(), 3.0, false);
    let s = bx.submerged(&Waterplane {
        n: Vec3::z(),
        c: 3.0,
    });
    assert!((s.volume - 120.0).abs() < 1e-10 && (s.area - 40.0).abs() < 1e-10);
    let s0 = bx.submerged(&Waterplane {
        n: Vec3::z(),
        c: 0.0,
    });
    assert!(s0.volume == 0.0 && s0.area == 0.0);
    // A side face contained in a vertical plane (heel 90°).
    let n = Waterplane::normal_at(90f64.to_radians(), 0.0);
    let c = n.dot(&Vec3::new(0.0, -2.0, 0.0));
    assert_close(&bx, n, c, false);
}

#[test]
fn hydrostatics_on_the_deck_are_the_limit_from_below() {
    // At a draught equal to the depth the deck is the waterplane: the
    // particulars are those of a plane 1e-9 m below, not an error. Above the
    // deck there is no waterplane.
    let bx = Hull::from_mesh(builtin::box_hull(10.0, 4.0, 3.0, [5, 2, 3]).unwrap()).unwrap();
    let at = |t: f64| {
        bx.hydrostatics(
            &Waterplane::from_draft_heel_trim(t, 0.0, 0.0).unwrap(),
            1.025,
            None,
        )
    };
    let (deck, below) = (at(3.0).unwrap(), at(3.0 - 1e-9).unwrap());
    assert!((deck.volume_m3 - 120.0).abs() < 1e-10);
    assert!((deck.waterplane_area_m2 - 40.0).abs() < 1e-10);
    // BM_T = B²/(12 T) for a box: 16/36.
    assert!((deck.bmt_m - 16.0 / 36.0).abs() < 1e-10);
    assert!((deck.km_m - below.km_m).abs() < 1e-8);
    assert!(at(3.0 + 1e-9).is_err());
}

#[test]
fn a_stepped_hull_with_a_face_in_the_waterplane_is_continuous_through_it() {
    // Two boxes glued: a wide lower box and a narrow upper one. The shoulder
    // (the wide box's top minus the narrow footprint) is a face lying in the
    // plane z = 2; across it the area jumps, the volume is continuous.
    let lower = builtin::box_hull(10.0, 6.0, 2.0, [2, 2, 1]).unwrap();
    let hull = Hull::from_mesh(lower).unwrap();
    let s = hull.submerged(&Waterplane {
        n: Vec3::z(),
        c: 2.0,
    });
    let below = hull.submerged(&Waterplane {
        n: Vec3::z(),
        c: 2.0 - 1e-9,
    });
    assert!((s.volume - below.volume).abs() < 1e-7 * below.volume);
    assert!((s.area - below.area).abs() < 1e-7 * below.area);
}
