//! The free-floating equilibrium for any centre of gravity inside the hull
//! (issue 20): found, balanced, stable, and at the bottom of the potential
//! energy, checked against a brute-force scan of orientations.
//!
//! The potential energy of a floating body at constant displacement is
//! E(n) = Δ·g·(z_G − z_B) with the heights taken along the upward normal n
//! of the waterplane, so E(n)/(Δ·g) = (G − B(n))·n with B(n) the centre of
//! buoyancy of the plane of normal n displacing the loading's volume
//! ([`Hull::float_at`], the volume solve alone). The scan below evaluates
//! that on a latitude–longitude grid of normals over the whole sphere, an
//! independent route from the equilibrium search (Newton on the arm
//! (B − G) × n from its own starts).

use capsize_hydro::builtin;
use capsize_hydro::math::Vec3;
use capsize_hydro::{Equilibrium, Hull, Loading, Waterplane};
use proptest::prelude::*;

const RHO: f64 = 1.025;

/// (G − B)·n (m) at the unit normal `n`.
fn potential(hull: &Hull, load: &Loading, n: &Vec3) -> f64 {
    let sub = hull.float_at(n, load.volume, None).unwrap();
    (load.g - sub.cob).dot(n)
}

/// The least potential over normals every `step_deg` in polar angle and
/// azimuth over the whole sphere.
fn brute_force_minimum(hull: &Hull, load: &Loading, step_deg: f64) -> f64 {
    let (na, nb) = (
        (180.0 / step_deg).round() as usize,
        (360.0 / step_deg).round() as usize,
    );
    let mut best = f64::INFINITY;
    for i in 0..=na {
        let a = (i as f64 * step_deg).to_radians();
        for j in 0..nb {
            let b = (j as f64 * step_deg).to_radians();
            let n = Vec3::new(a.sin() * b.cos(), a.sin() * b.sin(), a.cos());
            best = best.min(potential(hull, load, &n));
            if i == 0 || i == na {
                break;
            }
        }
    }
    best
}

/// The potential at an equilibrium's own orientation, B recomputed.
fn potential_at(hull: &Hull, load: &Loading, e: &Equilibrium) -> f64 {
    let n = Waterplane::normal_at(e.heel_deg.to_radians(), e.trim_deg.to_radians());
    potential(hull, load, &n)
}

/// Checks the equilibrium of `load` on `hull`, `size` the hull's diagonal.
fn check(hull: &Hull, load: &Loading, size: f64) -> Result<(), TestCaseError> {
    let e = hull.equilibrium(load, RHO).unwrap();
    prop_assert!(e.stable, "{:?}: {}", e.condition, e.note);
    prop_assert!(
        e.residual_arm_m < 1e-9 * size,
        "residual {}",
        e.residual_arm_m
    );
    let h = &e.hydrostatics;
    prop_assert!(h.gmt_m.unwrap() > 0.0 && h.gml_m.unwrap() > 0.0);
    // A local minimum of the energy: no orientation 1° away is lower.
    let u = potential_at(hull, load, &e);
    let (phi, theta) = (e.heel_deg.to_radians(), e.trim_deg.to_radians());
    let d = 1f64.to_radians();
    for (dp, dt) in [(d, 0.0), (-d, 0.0), (0.0, d), (0.0, -d), (d, d), (-d, -d)] {
        let n = Waterplane::normal_at(phi + dp, theta + dt);
        let un = potential(hull, load, &n);
        prop_assert!(un >= u - 1e-10 * size, "{un} below {u} at ({dp}, {dt})");
    }
    // Every stable equilibrium the search finds, the lowest one no higher
    // than the lowest orientation of a 4° scan of the whole sphere.
    let all = hull.stable_equilibria(load, RHO).unwrap();
    prop_assert!(!all.is_empty());
    let lowest = all
        .iter()
        .map(|a| potential_at(hull, load, a))
        .fold(f64::INFINITY, f64::min);
    let scan = brute_force_minimum(hull, load, 4.0);
    prop_assert!(
        lowest <= scan + 1e-9 * size,
        "lowest equilibrium found {lowest} m above the scan's {scan} m"
    );
    Ok(())
}

#[test]
fn a_cube_with_g_at_its_centre_and_forward_of_it_floats_stably() {
    // GM_T and GM_L are both < 0 at level trim: the cube turns to an edge
    // or a corner; with G 1 m forward, to a trimmed position.
    let hull = Hull::from_mesh(builtin::box_hull(10.0, 10.0, 10.0, [4, 4, 4]).unwrap()).unwrap();
    for lcg in [0.0, 1.0, 2.5, -3.0] {
        let load = Loading::from_volume(500.0, Vec3::new(lcg, 0.0, 5.0)).unwrap();
        check(&hull, &load, 17.3).unwrap();
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12, .. ProptestConfig::default() })]

    #[test]
    fn a_box_floats_stably_at_its_lowest_energy_for_any_g_inside(
        l in 12.0f64..30.0, d in 6.0f64..12.0, fill in 0.2f64..0.8,
        u in -0.8f64..0.8, v in -0.8f64..0.8, w in 0.1f64..0.9,
    ) {
        let b = 8.0;
        let hull = Hull::from_mesh(builtin::box_hull(l, b, d, [4, 3, 3]).unwrap()).unwrap();
        let g = Vec3::new(u * l / 2.0, v * b / 2.0, w * d);
        let load = Loading::from_volume(fill * l * b * d, g).unwrap();
        check(&hull, &load, (l * l + b * b + d * d).sqrt())?;
    }

    #[test]
    fn a_wigley_hull_floats_stably_at_its_lowest_energy_for_any_g_inside(
        fill in 0.25f64..0.8, u in -0.6f64..0.6, v in -0.6f64..0.6, w in 0.15f64..0.9,
    ) {
        let (l, b, t, depth) = (20.0, 4.0, 1.5, 3.0);
        let hull = Hull::from_mesh(builtin::wigley(l, b, t, depth, 24, 6, 3).unwrap()).unwrap();
        // G inside: within the half-breadth at its own x and z.
        let (x, z) = (u * l / 2.0, w * depth);
        let xi = 2.0 * x / l;
        let zeta = ((t - z) / t).max(0.0);
        let half = 0.5 * b * (1.0 - xi * xi) * (1.0 - zeta * zeta);
        let load = Loading::from_volume(fill * hull.volume(), Vec3::new(x, v * half, z)).unwrap();
        check(&hull, &load, (l * l + b * b + depth * depth).sqrt())?;
    }
}
