//! Openings, the deck edge, θf and the deck-immersion angle.
//!
//! - Inside/outside by the winding number against the analytic box and
//!   cylinder, a re-entrant L-prism, and brute-force ray parity.
//! - A wall-sided box barge, where the waterplane turns about the centreline
//!   at constant volume while the deck edge is dry and the bilge wet:
//!   an opening at (x, y0, z0) floods at φ = atan((z0 − T)/y0), the deck
//!   edge at atan((D − T)/(B/2)), and the freeboard is D − T upright.
//! - The same box trimmed by an LCG off the centre of buoyancy, balanced
//!   about the y axis: θf from the box's closed-form centre of buoyancy and a
//!   scalar root solve of the trim balance, written out here independently.
//! - Every bad input.

use capsize_hydro::math::Vec3;
use capsize_hydro::mesh::RawMesh;
use capsize_hydro::{
    Axis, Hull, HydroError, Loading, Opening, OpeningError, Orientation, Waterplane, builtin,
    check_openings,
};

const L: f64 = 100.0;
const B: f64 = 10.0;
const D: f64 = 8.0;
const T: f64 = 5.0;

fn box_barge() -> Hull {
    Hull::from_mesh(builtin::box_hull(L, B, D, [4, 2, 2]).unwrap()).unwrap()
}

fn orientation(axis: Axis) -> Orientation {
    Orientation {
        axis,
        theta0: 0.0,
        psi: 0.0,
    }
}

/// A deterministic xorshift in [0, 1).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

/// Inside by ray parity: crossings of a ray from `p` along `d` with the
/// triangles (Möller–Trumbore); `None` when the ray grazes an edge or a
/// vertex (a barycentric coordinate within 1e-9 of its bounds).
fn ray_parity(mesh: &RawMesh, p: &Vec3, d: &Vec3) -> Option<bool> {
    let v = |i: u32| {
        let q = mesh.vertices[i as usize];
        Vec3::new(q[0], q[1], q[2])
    };
    let mut crossings = 0;
    for t in &mesh.triangles {
        let (a, b, c) = (v(t[0]), v(t[1]), v(t[2]));
        let (e1, e2) = (b - a, c - a);
        let h = d.cross(&e2);
        let det = e1.dot(&h);
        if det.abs() < 1e-14 {
            continue;
        }
        let s = p - a;
        let u = s.dot(&h) / det;
        let q = s.cross(&e1);
        let w = d.dot(&q) / det;
        let dist = e2.dot(&q) / det;
        let eps = 1e-9;
        if dist <= 0.0 {
            continue;
        }
        if u < -eps || w < -eps || u + w > 1.0 + eps {
            continue;
        }
        if u < eps || w < eps || u + w > 1.0 - eps {
            return None;
        }
        crossings += 1;
    }
    Some(crossings % 2 == 1)
}

/// An L-shaped prism, z in [0, 1], with a re-entrant vertical edge at
/// (1, 1): the polygon (0,0) (2,0) (2,1) (1,1) (1,2) (0,2).
fn l_prism() -> Hull {
    let poly = [
        [0.0, 0.0],
        [2.0, 0.0],
        [2.0, 1.0],
        [1.0, 1.0],
        [1.0, 2.0],
        [0.0, 2.0],
    ];
    let p = |i: usize, z: f64| [poly[i][0], poly[i][1], z];
    let mut soup = vec![];
    // Caps: a fan from the re-entrant vertex 3.
    for (a, b) in [(4, 5), (5, 0), (0, 1), (1, 2)] {
        soup.push([p(3, 1.0), p(a, 1.0), p(b, 1.0)]);
        soup.push([p(3, 0.0), p(b, 0.0), p(a, 0.0)]);
    }
    for i in 0..6 {
        let j = (i + 1) % 6;
        soup.push([p(i, 0.0), p(j, 0.0), p(j, 1.0)]);
        soup.push([p(i, 0.0), p(j, 1.0), p(i, 1.0)]);
    }
    let raw = RawMesh::from_soup(&soup).weld(1e-12);
    Hull::from_mesh(raw).unwrap()
}

#[test]
fn the_winding_number_classifies_box_points_inside_outside_and_on_faces() {
    let hull = box_barge();
    let inside = [
        Vec3::new(0.0, 0.0, 4.0),
        Vec3::new(49.999, 4.999, 7.999),
        Vec3::new(-49.9, -4.9, 0.1),
    ];
    for p in &inside {
        assert!(
            (hull.winding_number(p) - 1.0).abs() < 1e-12,
            "{p:?}: {}",
            hull.winding_number(p)
        );
        assert!(hull.contains_point(p), "{p:?}");
    }
    // 1e-9 m over a panel edge of the bottom: w is within ε·ℓ/d of 1.
    let near = Vec3::new(10.0, 0.0, 1e-9);
    assert!((hull.winding_number(&near) - 1.0).abs() < 1e-5);
    assert!(hull.contains_point(&near));
    let outside = [
        Vec3::new(0.0, 0.0, 8.001),
        Vec3::new(50.001, 0.0, 4.0),
        Vec3::new(0.0, -5.0 - 1e-9, 4.0),
        Vec3::new(1e3, 1e3, -1e3),
        Vec3::new(0.0, 0.0, -1e-9),
    ];
    for p in &outside {
        assert!(
            hull.winding_number(p).abs() < 1e-5,
            "{p:?}: {}",
            hull.winding_number(p)
        );
        assert!(!hull.contains_point(p), "{p:?}");
    }
    // On a face: w = 1/2; on an edge of the box (90°): 1/4; at a corner: 1/8.
    for (p, w) in [
        (Vec3::new(0.0, 0.0, 8.0), 0.5),
        (Vec3::new(12.5, 5.0, 3.0), 0.5),
        (Vec3::new(-50.0, 1.0, 2.0), 0.5),
        (Vec3::new(0.0, 0.0, 0.0), 0.5),
        (Vec3::new(20.0, 5.0, 8.0), 0.25),
        (Vec3::new(50.0, -5.0, 4.0), 0.25),
        (Vec3::new(50.0, 5.0, 8.0), 0.125),
        (Vec3::new(-50.0, -5.0, 0.0), 0.125),
    ] {
        let got = hull.winding_number(&p);
        assert!((got - w).abs() < 1e-12, "{p:?}: {got} vs {w}");
        assert!(!hull.contains_point(&p), "{p:?} is on the surface");
    }
    assert!(!hull.contains_point(&Vec3::new(f64::NAN, 0.0, 4.0)));
}

#[test]
fn the_winding_number_of_a_cylinder_and_a_re_entrant_prism() {
    // A vertical cylinder, 64 facets: the inscribed radius is R cos(π/64).
    let (r, h) = (3.0, 6.0);
    let cyl = Hull::from_mesh(builtin::vertical_cylinder(r, h, 64, 3).unwrap()).unwrap();
    let rin = r * (std::f64::consts::PI / 64.0).cos();
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for _ in 0..300 {
        let ang = rng.range(0.0, std::f64::consts::TAU);
        let z = rng.range(-1.0, h + 1.0);
        let rho = rng.range(0.0, 1.3 * r);
        let p = Vec3::new(rho * ang.cos(), rho * ang.sin(), z);
        let inside = rho < rin - 1e-9 && z > 1e-9 && z < h - 1e-9;
        let outside = rho > r + 1e-9 || z < -1e-9 || z > h + 1e-9;
        if inside {
            assert!(cyl.contains_point(&p), "{p:?}");
        } else if outside {
            assert!(!cyl.contains_point(&p), "{p:?}");
        }
    }
    // On the top cap, and on the rim (a 90° edge).
    assert!((cyl.winding_number(&Vec3::new(0.5, 0.3, h)) - 0.5).abs() < 1e-12);
    // The middle of the rim edge between the vertices at angles 0 and 2π/64.
    let a1 = std::f64::consts::TAU / 64.0;
    let rim = Vec3::new(0.5 * r * (1.0 + a1.cos()), 0.5 * r * a1.sin(), h);
    assert!((cyl.winding_number(&rim) - 0.25).abs() < 1e-12);
    assert!(!cyl.contains_point(&rim));

    let lp = l_prism();
    assert!(lp.contains_point(&Vec3::new(0.5, 1.5, 0.5)));
    assert!(lp.contains_point(&Vec3::new(1.5, 0.5, 0.5)));
    assert!(!lp.contains_point(&Vec3::new(1.5, 1.5, 0.5)), "the notch");
    // On the re-entrant edge the solid fills 270° of the dihedral: w = 3/4,
    // over 1/2, yet the point is on the surface and not inside.
    let reentrant = Vec3::new(1.0, 1.0, 0.5);
    assert!((lp.winding_number(&reentrant) - 0.75).abs() < 1e-12);
    assert!(!lp.contains_point(&reentrant));
}

#[test]
fn the_winding_number_agrees_with_ray_parity_on_random_points() {
    let hulls = [
        box_barge(),
        Hull::from_mesh(builtin::horizontal_cylinder(2.0, 12.0, 24, 5).unwrap()).unwrap(),
        Hull::from_mesh(builtin::wigley(20.0, 4.0, 2.0, 3.0, 12, 4, 2).unwrap()).unwrap(),
        l_prism(),
    ];
    let mut rng = Rng(0x2545_f491_4f6c_dd1d);
    for hull in &hulls {
        let (lo, hi) = hull.bounds();
        let pad = 0.2 * (hi - lo);
        let (mut n_in, mut n_out) = (0, 0);
        for _ in 0..400 {
            let p = Vec3::new(
                rng.range(lo.x - pad.x, hi.x + pad.x),
                rng.range(lo.y - pad.y, hi.y + pad.y),
                rng.range(lo.z - pad.z, hi.z + pad.z),
            );
            // Two random directions must agree, else the point is skipped.
            let mut dir = || {
                Vec3::new(
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                )
                .normalize()
            };
            let (d1, d2) = (dir(), dir());
            let (Some(a), Some(b)) = (
                ray_parity(hull.mesh(), &p, &d1),
                ray_parity(hull.mesh(), &p, &d2),
            ) else {
                continue;
            };
            assert_eq!(a, b, "ray parity disagrees with itself at {p:?}");
            assert_eq!(
                hull.contains_point(&p),
                a,
                "{p:?}: w = {}",
                hull.winding_number(&p)
            );
            if a {
                n_in += 1;
            } else {
                n_out += 1;
            }
        }
        assert!(n_in > 20 && n_out > 20, "{n_in} inside, {n_out} outside");
    }
}

#[test]
fn the_deck_edge_of_a_box_and_a_cylinder() {
    let hull = box_barge();
    let edge = hull.deck_edge();
    // The boundary of a 4 × 2 grid of deck panels: 2·(4 + 2) vertices.
    assert_eq!(edge.len(), 12);
    for p in &edge {
        assert!(
            p.z == D && (p.x.abs() == 0.5 * L || p.y.abs() == 0.5 * B),
            "{p:?}"
        );
    }
    let cyl = Hull::from_mesh(builtin::vertical_cylinder(3.0, 6.0, 32, 2).unwrap()).unwrap();
    let ring = cyl.deck_edge();
    assert_eq!(ring.len(), 32);
    for p in &ring {
        assert!((p.z - 6.0).abs() < 1e-12 && (p.xy().norm() - 3.0).abs() < 1e-12);
    }
}

#[test]
fn the_freeboard_of_a_box() {
    let hull = box_barge();
    let upright = Waterplane::from_draft_heel_trim(T, 0.0, 0.0).unwrap();
    assert!((hull.freeboard(&upright).unwrap() - (D - T)).abs() < 1e-12);
    // Heeled 10° to port and trimmed 2° by the bow about the origin: the
    // forward port corner (L/2, B/2, D) is the lowest, and its height above
    // z = T + x tanθ + y tanφ, measured along the unit normal, is the
    // vertical gap times n_z.
    let (phi, theta) = (10f64.to_radians(), 2f64.to_radians());
    let plane = Waterplane::from_draft_heel_trim(T, 10.0, 2.0).unwrap();
    let gap = D - T - 0.5 * L * theta.tan() - 0.5 * B * phi.tan();
    let nz = 1.0 / (1.0 + theta.tan().powi(2) + phi.tan().powi(2)).sqrt();
    assert!((hull.freeboard(&plane).unwrap() - gap * nz).abs() < 1e-12);
}

/// Side-shell openings on the wall-sided box at level trim, all axes.
#[test]
fn flooding_and_deck_immersion_of_a_wall_sided_box() {
    let hull = box_barge();
    let load = Loading::from_volume(L * B * T, Vec3::new(0.0, 0.0, 4.0)).unwrap();
    let openings = vec![
        Opening::new("port forward", 30.0, 0.5 * B, 7.0),
        Opening::new("port aft", -20.0, 0.5 * B, 6.5),
        Opening::new("starboard", 10.0, -0.5 * B, 6.0),
        // Above the deck, inboard: floods well after the deck edge.
        Opening::new("air pipe", 0.0, 2.0, 9.0),
    ];
    check_openings(&hull, &openings).unwrap();
    let to_port = (1.5f64 / (0.5 * B)).atan().to_degrees();
    let to_starboard = -(1.0f64 / (0.5 * B)).atan().to_degrees();
    let deck = ((D - T) / (0.5 * B)).atan().to_degrees();
    for axis in [Axis::Fixed, Axis::X, Axis::Y, Axis::Z] {
        let o = orientation(axis);
        let f = hull
            .flooding_angle(&load, &openings, &o, 60.0)
            .unwrap()
            .unwrap();
        assert_eq!(f.opening, "port aft", "{axis:?}");
        assert!(
            (f.angle_deg - to_port).abs() < 1e-9,
            "{axis:?}: {} vs {to_port}",
            f.angle_deg
        );
        let s = hull
            .flooding_angle(&load, &openings, &o, -60.0)
            .unwrap()
            .unwrap();
        assert_eq!(s.opening, "starboard", "{axis:?}");
        assert!(
            (s.angle_deg - to_starboard).abs() < 1e-9,
            "{axis:?}: {}",
            s.angle_deg
        );
        let d = hull.deck_immersion_angle(&load, &o, 60.0).unwrap().unwrap();
        eprintln!(
            "{axis:?}: θf {} (error {:.1e}), starboard error {:.1e}, deck {d} (error {:.1e})",
            f.angle_deg,
            f.angle_deg - to_port,
            s.angle_deg - to_starboard,
            d - deck
        );
        assert!((d - deck).abs() < 1e-9, "{axis:?}: {d} vs {deck}");
        let d = hull
            .deck_immersion_angle(&load, &o, -60.0)
            .unwrap()
            .unwrap();
        assert!((d + deck).abs() < 1e-9, "{axis:?}: {d} vs {deck}");
    }
    let o = orientation(Axis::Y);
    // Only the air pipe, in a search stopping short of it: none; the
    // search's last heel need not be on the coarse grid.
    let pipe = &openings[3..];
    assert_eq!(hull.flooding_angle(&load, pipe, &o, 35.5).unwrap(), None);
    assert_eq!(hull.flooding_angle(&load, &[], &o, 35.5).unwrap(), None);
    assert!(
        hull.flooding_angle(&load, pipe, &o, 80.0)
            .unwrap()
            .unwrap()
            .angle_deg
            > deck
    );
    // An opening under water upright floods at 0.
    let wet = [Opening::new("sea chest", 0.0, 0.5 * B, 2.0)];
    let f = hull.flooding_angle(&load, &wet, &o, 30.0).unwrap().unwrap();
    assert_eq!((f.angle_deg, f.opening.as_str()), (0.0, "sea chest"));
    // The balanced plane at the flooding angle passes through the opening.
    let f = hull
        .flooding_angle(&load, &openings, &o, 60.0)
        .unwrap()
        .unwrap();
    let plane = hull.balanced_plane(&load, &o, f.angle_deg, 0.0).unwrap();
    assert!(plane.height(&openings[1].point()).abs() < 1e-10);
    assert!(
        (hull.freeboard(&plane).unwrap()
            - (D - T - 0.5 * B * f.angle_deg.to_radians().tan()) * f.angle_deg.to_radians().cos())
        .abs()
            < 1e-9
    );
}

/// The wall-sided box with G forward of B, balanced about the y axis
/// (Pawłowski): the plane z = T + a·x + b·y with a = tan Θ (Θ the trim) and
/// b = tan ϕ / cos Θ (ϕ the heel about y). The prism under it has
/// x_B = a L²/(12T), z_B = T/2 + (a²L² + b²B²)/(24T), and the balance
/// e·(B − G) = 0 with e = (cos Θ, 0, sin Θ) reads
/// x_B − x_G + a (z_B − z_G) = 0.
fn box_trim(phi: f64, g: Vec3) -> f64 {
    let f = |a: f64| {
        let b = phi.tan() * (1.0 + a * a).sqrt();
        let xb = a * L * L / (12.0 * T);
        let zb = 0.5 * T + (a * a * L * L + b * b * B * B) / (24.0 * T);
        xb - g.x + a * (zb - g.z)
    };
    let (mut lo, mut hi) = (-0.2, 0.2);
    assert!(f(lo) < 0.0 && f(hi) > 0.0);
    for _ in 0..200 {
        let m = 0.5 * (lo + hi);
        if f(m) < 0.0 { lo = m } else { hi = m }
    }
    0.5 * (lo + hi)
}

/// The heel ϕ (deg) at which p reaches the free-trim plane of the box.
fn box_immersion(p: Vec3, g: Vec3) -> f64 {
    let h = |phi: f64| {
        let a = box_trim(phi, g);
        let b = phi.tan() * (1.0 + a * a).sqrt();
        p.z - T - a * p.x - b * p.y
    };
    let (mut lo, mut hi) = (0.0, 0.6);
    assert!(h(lo) > 0.0 && h(hi) < 0.0);
    for _ in 0..200 {
        let m = 0.5 * (lo + hi);
        if h(m) > 0.0 { lo = m } else { hi = m }
    }
    (0.5 * (lo + hi)).to_degrees()
}

#[test]
fn flooding_with_free_trim_on_a_trimmed_box() {
    let hull = box_barge();
    let g = Vec3::new(3.0, 0.0, 4.0);
    let load = Loading::from_volume(L * B * T, g).unwrap();
    let bow = Opening::new("bow vent", 0.5 * L, 0.5 * B, 7.0);
    let amid = Opening::new("midship door", 0.0, 0.5 * B, 6.9);
    let openings = [amid.clone(), bow.clone()];
    let o = orientation(Axis::Y);
    let f = hull
        .flooding_angle(&load, &openings, &o, 60.0)
        .unwrap()
        .unwrap();
    let want = box_immersion(bow.point(), g);
    assert_eq!(f.opening, "bow vent");
    eprintln!(
        "trimmed box: θf {} (error {:.1e})",
        f.angle_deg,
        f.angle_deg - want
    );
    assert!(
        (f.angle_deg - want).abs() < 1e-9,
        "{} vs {want}",
        f.angle_deg
    );
    // Check the box stays wall-sided there: every corner between 0 and D.
    let a = box_trim(want.to_radians(), g);
    let b = want.to_radians().tan() * (1.0 + a * a).sqrt();
    for (x, y) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
        let z = T + a * x * 0.5 * L + b * y * 0.5 * B;
        assert!(z > 0.0 && z < D, "corner at {z}");
    }
    // Without the trim the bow vent would flood at atan(2/5) = 21.8°; the
    // midship door, which trim hardly moves, floods at about atan(1.9/5).
    assert!(f.angle_deg < 15.0);
    // At the upright trim held fixed (plane z = T + a0·x + y·tan φ), the bow
    // vent floods at atan((z0 − T − a0·x0)/y0): sooner, since in free trim
    // the trim eases as the heel lifts B (the b² term of z_B).
    let a0 = box_trim(0.0, g);
    let fixed = Orientation {
        axis: Axis::Fixed,
        theta0: a0.atan(),
        psi: 0.0,
    };
    let ff = hull
        .flooding_angle(&load, std::slice::from_ref(&bow), &fixed, 60.0)
        .unwrap()
        .unwrap();
    let want_fixed = ((bow.z - T - a0 * bow.x) / bow.y).atan().to_degrees();
    eprintln!(
        "trimmed box, trim fixed at {:.6}°: θf {} (error {:.1e})",
        a0.atan().to_degrees(),
        ff.angle_deg,
        ff.angle_deg - want_fixed
    );
    assert!((ff.angle_deg - want_fixed).abs() < 1e-9);
    assert!(
        f.angle_deg - ff.angle_deg > 1e-4,
        "{} vs {}",
        ff.angle_deg,
        f.angle_deg
    );
    let f = hull
        .flooding_angle(&load, std::slice::from_ref(&amid), &o, 60.0)
        .unwrap()
        .unwrap();
    let want = box_immersion(amid.point(), g);
    assert!(
        (f.angle_deg - want).abs() < 1e-9,
        "{} vs {want}",
        f.angle_deg
    );
    // The deck edge first dips at the forward port corner.
    let d = hull.deck_immersion_angle(&load, &o, 60.0).unwrap().unwrap();
    let want = box_immersion(Vec3::new(0.5 * L, 0.5 * B, D), g);
    eprintln!("trimmed box: deck immersion {d} (error {:.1e})", d - want);
    assert!((d - want).abs() < 1e-9, "{d} vs {want}");
}

fn opening_error(e: HydroError) -> OpeningError {
    match e {
        HydroError::Opening(o) => o,
        other => panic!("not an opening error: {other:?}"),
    }
}

#[test]
fn bad_openings_are_refused_with_typed_errors() {
    let hull = box_barge();
    let ok = Opening::new("vent", 0.0, 0.0, 9.0);
    let cases: Vec<(Vec<Opening>, OpeningError)> = vec![
        (
            vec![ok.clone(), Opening::new("", 0.0, 0.0, 10.0)],
            OpeningError::EmptyName { index: 1 },
        ),
        (
            vec![Opening::new("  ", 0.0, 0.0, 10.0)],
            OpeningError::EmptyName { index: 0 },
        ),
        (
            vec![Opening::new("nan", f64::NAN, 0.0, 10.0)],
            OpeningError::NonFinite {
                name: "nan".into(),
                x: f64::NAN,
                y: 0.0,
                z: 10.0,
            },
        ),
        (
            vec![ok.clone(), Opening::new("vent", 1.0, 0.0, 9.0)],
            OpeningError::Duplicate {
                name: "vent".into(),
            },
        ),
        (
            vec![Opening::new("hold", 0.0, 0.0, 4.0)],
            OpeningError::InsideHull {
                name: "hold".into(),
                x: 0.0,
                y: 0.0,
                z: 4.0,
            },
        ),
    ];
    let load = Loading::from_volume(L * B * T, Vec3::new(0.0, 0.0, 4.0)).unwrap();
    let o = orientation(Axis::Y);
    for (openings, want) in cases {
        let e = opening_error(check_openings(&hull, &openings).unwrap_err());
        let e2 = opening_error(hull.flooding_angle(&load, &openings, &o, 60.0).unwrap_err());
        match (&want, &e) {
            // NaN ≠ NaN: compare the message.
            (OpeningError::NonFinite { .. }, _) => {
                assert_eq!(e.to_string(), want.to_string());
                assert_eq!(e2.to_string(), want.to_string());
            }
            _ => {
                assert_eq!(e, want);
                assert_eq!(e2, want);
            }
        }
        assert!(!e.to_string().is_empty());
    }
    for bad in [f64::INFINITY, f64::NEG_INFINITY] {
        let e = check_openings(&hull, &[Opening::new("inf", 0.0, bad, 10.0)]).unwrap_err();
        assert!(matches!(opening_error(e), OpeningError::NonFinite { .. }));
    }
    // On the surface is allowed: deck, side shell, edges, corners.
    check_openings(
        &hull,
        &[
            Opening::new("hatch", 0.0, 0.0, D),
            Opening::new("door", 0.0, 0.5 * B, 6.0),
            Opening::new("edge", 10.0, 0.5 * B, D),
            Opening::new("corner", 0.5 * L, 0.5 * B, D),
        ],
    )
    .unwrap();
}

#[test]
fn bad_search_parameters_and_loadings_are_refused() {
    let hull = box_barge();
    let load = Loading::from_volume(L * B * T, Vec3::new(0.0, 0.0, 4.0)).unwrap();
    let o = orientation(Axis::Y);
    let ok = [Opening::new("vent", 0.0, 0.5 * B, 7.0)];
    for bad in [0.0, f64::NAN, f64::INFINITY, 180.5, -200.0] {
        assert!(
            matches!(
                hull.flooding_angle(&load, &ok, &o, bad),
                Err(HydroError::InvalidParameter {
                    name: "max heel",
                    ..
                })
            ),
            "{bad}"
        );
        assert!(
            matches!(
                hull.deck_immersion_angle(&load, &o, bad),
                Err(HydroError::InvalidParameter {
                    name: "max heel",
                    ..
                })
            ),
            "{bad}"
        );
    }
    // About z' from a level initial waterplane that the trimmed box does
    // not balance in: unbalanced at zero heel.
    let trimmed = Loading::from_volume(L * B * T, Vec3::new(3.0, 0.0, 4.0)).unwrap();
    assert!(matches!(
        hull.flooding_angle(&trimmed, &ok, &orientation(Axis::Z), 60.0),
        Err(HydroError::Unbalanced { .. })
    ));
    // A loading that does not float: more than the hull's volume.
    let sunk = Loading::from_volume(1.01 * hull.volume(), Vec3::new(0.0, 0.0, 4.0)).unwrap();
    assert!(matches!(
        hull.flooding_angle(&sunk, &ok, &o, 60.0),
        Err(HydroError::DisplacementOutOfRange { .. })
    ));
    assert!(matches!(
        hull.deck_immersion_angle(&sunk, &o, 60.0),
        Err(HydroError::DisplacementOutOfRange { .. })
    ));
}

#[test]
fn openings_read_from_toml_refuse_unknown_fields() {
    let o: Opening = toml::from_str("name = \"vent\"\nx = 1.0\ny = 2.0\nz = 3.0\n").unwrap();
    assert_eq!(o, Opening::new("vent", 1.0, 2.0, 3.0));
    assert!(
        toml::from_str::<Opening>("name = \"vent\"\nx = 1.0\ny = 2.0\nz = 3.0\nw = 1.0\n").is_err()
    );
    assert!(toml::from_str::<Opening>("name = \"vent\"\nx = 1.0\ny = 2.0\n").is_err());
}

/// A free-trim point's plane two ways: from the axis frame at (η, τ) floated
/// to V0, and from its analytic heel, trim and draught (Pawłowski eq. 1).
#[test]
fn the_balanced_plane_round_trips_through_the_analytic_angles() {
    let hull = box_barge();
    let g = Vec3::new(3.0, 0.0, 4.0);
    let load = Loading::from_volume(L * B * T, g).unwrap();
    // From the equilibrium trim, where z' balances at zero heel.
    let theta0 = box_trim(0.0, g).atan();
    for axis in [Axis::X, Axis::Y, Axis::Z] {
        let o = Orientation {
            axis,
            theta0,
            psi: 0.0,
        };
        let curve = hull.gz_free_trim(&load, &[0.0, 7.0, 15.0], &o).unwrap();
        for p in &curve.points {
            let a = hull
                .balanced_plane(&load, &o, p.heel_deg, p.trim_deg.unwrap())
                .unwrap();
            let b = Waterplane::from_draft_heel_trim(
                p.draft_m.unwrap(),
                p.analytic_heel_deg.unwrap(),
                p.analytic_trim_deg.unwrap(),
            )
            .unwrap();
            assert!(
                (a.n - b.n).norm() < 1e-12 && (a.c - b.c).abs() < 1e-11,
                "{axis:?} {}: {a:?} vs {b:?}",
                p.heel_deg
            );
        }
    }
}
