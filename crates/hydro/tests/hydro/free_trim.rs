//! Free-trim GZ curves: symmetric hulls give the fixed-trim curve for every
//! axis; an asymmetric pontoon balances to |l_e| < 1e-9 m, agrees with a
//! brute-force trim scan, and obeys the theory's identities.

use capsize_hydro::free_trim::{BalanceSolver, RootKind};
use capsize_hydro::math::Vec3;
use capsize_hydro::{Axis, Hull, Loading, Orientation, builtin};

fn orientation(axis: Axis, theta0_deg: f64) -> Orientation {
    Orientation {
        axis,
        theta0: theta0_deg.to_radians(),
        psi: 0.0,
    }
}

#[test]
fn a_symmetric_hull_gives_the_fixed_trim_curve_for_every_axis() {
    let hull =
        Hull::from_mesh(builtin::wigley(100.0, 10.0, 6.25, 10.0, 40, 8, 4).unwrap()).unwrap();
    let load = Loading::from_volume(0.5 * hull.volume(), Vec3::new(0.0, 0.0, 4.0)).unwrap();
    let heels: Vec<f64> = (0..=18).map(|i| 10.0 * i as f64 - 90.0).collect();
    let fixed = hull.gz_fixed_trim(&load, &heels, 0.0).unwrap();
    for axis in [Axis::X, Axis::Y, Axis::Z] {
        let c = hull
            .gz_free_trim(&load, &heels, &orientation(axis, 0.0))
            .unwrap();
        for (p, q) in c.points.iter().zip(&fixed.points) {
            assert!(p.balanced, "{axis:?} {}", p.heel_deg);
            assert!(
                (p.gz_m.unwrap() - q.gz_m).abs() < 1e-9,
                "{axis:?} {}: {} vs {}",
                p.heel_deg,
                p.gz_m.unwrap(),
                q.gz_m
            );
            assert!(p.trim_deg.unwrap().abs() < 1e-7);
        }
    }
}

struct Case {
    hull: Hull,
    load: Loading,
    theta0: f64,
}

/// The trapezoidal pontoon floating at its own equilibrium trim.
fn pontoon() -> Case {
    let hull = Hull::from_mesh(builtin::pontoon(20.0, 14.0, 6.0, 6.0, [6, 4, 4]).unwrap()).unwrap();
    let g = Vec3::new(0.0, 0.0, 3.5);
    let v = 0.45 * hull.volume();
    // G is put over the upright centre of buoyancy at level keel, so the
    // initial trim is zero, then moved aft to give a real initial trim.
    let s = hull.float_at(&Vec3::z(), v, None).unwrap();
    let load = Loading::from_volume(v, Vec3::new(s.cob.x - 0.4, 0.0, g.z)).unwrap();
    let e = hull.equilibrium(&load, 1.025).unwrap();
    Case {
        hull,
        load,
        theta0: e.trim_deg,
    }
}

#[test]
fn pontoon_balances_exactly_and_matches_a_brute_force_trim_scan() {
    let Case { hull, load, theta0 } = pontoon();
    assert!(
        theta0.abs() > 0.1,
        "the case needs an initial trim, got {theta0}"
    );
    let heels: Vec<f64> = (0..=12).map(|i| 5.0 * i as f64).collect();
    for axis in [Axis::X, Axis::Y, Axis::Z] {
        let o = orientation(axis, theta0);
        let c = hull.gz_free_trim(&load, &heels, &o).unwrap();
        for p in &c.points {
            assert!(p.balanced, "{axis:?} at {}", p.heel_deg);
            assert!(p.le_m.abs() < 1e-9, "{axis:?} l_e = {}", p.le_m);
            if axis == Axis::Z && p.heel_deg == 0.0 {
                // Upright, the twist does not move the waterplane and
                // every twist balances: there is no root to scan for.
                continue;
            }
            // Brute force: scan τ in 0.05° steps, find the sign change of
            // l_e nearest the reported trim, interpolate GZ linearly.
            let eta = p.heel_deg.to_radians();
            let tau_ref = p.trim_deg.unwrap().to_radians();
            let eval = |tau: f64| {
                let f = o.frame(eta, tau);
                let s = hull.float_at(&f.n, load.volume, None).unwrap();
                let r = s.cob - load.g;
                (f.e.dot(&r), f.e.dot(&r.cross(&f.n)))
            };
            let h = 0.05f64.to_radians();
            let mut found = None;
            for k in -40..40 {
                let (a, b) = (tau_ref + k as f64 * h, tau_ref + (k + 1) as f64 * h);
                let ((la, ga), (lb, gb)) = (eval(a), eval(b));
                if la.signum() != lb.signum() {
                    let t = la / (la - lb);
                    found = Some((a + t * (b - a), ga + t * (gb - ga)));
                    break;
                }
            }
            let (tau_bf, gz_bf) = found
                .unwrap_or_else(|| panic!("{axis:?} {}: brute force finds no root", p.heel_deg));
            assert!(
                (tau_bf - tau_ref).abs() < 1e-4,
                "{axis:?} {}: trim {} vs {}",
                p.heel_deg,
                tau_bf,
                tau_ref
            );
            assert!(
                (gz_bf - p.gz_m.unwrap()).abs() < 1e-4,
                "{axis:?} {}: GZ {} vs {}",
                p.heel_deg,
                gz_bf,
                p.gz_m.unwrap()
            );
        }
    }
}

#[test]
fn dynamic_arm_equals_bz_minus_a_and_balancing_minimises_the_potential_energy() {
    let Case { hull, load, theta0 } = pontoon();
    let heels: Vec<f64> = (0..=60).map(|i| i as f64).collect();
    let mut final_ld = vec![];
    for axis in [Axis::X, Axis::Y, Axis::Z] {
        let o = orientation(axis, theta0);
        let c = hull.gz_free_trim(&load, &heels, &o).unwrap();
        let a = c.points[0].bz_m.unwrap();
        for p in &c.points {
            let ld = p.ld_mrad.unwrap();
            let bz = p.bz_m.unwrap();
            // l_d by integrating GZ against the classic BZ − a.
            assert!(
                (ld - (bz - a)).abs() < 2e-5 * (1.0 + ld.abs()),
                "{axis:?} {}: {} vs {}",
                p.heel_deg,
                ld,
                bz - a
            );
            // Balancing minimises the potential energy Δ·BZ at a given
            // heel: BZ with free trim never exceeds BZ at the initial trim.
            let f = o.frame(p.heel_deg.to_radians(), 0.0);
            let s = hull.float_at(&f.n, load.volume, None).unwrap();
            let bz_fixed = -(s.cob - load.g).dot(&f.n);
            assert!(
                bz <= bz_fixed + 1e-12,
                "{axis:?} {}: {} > {}",
                p.heel_deg,
                bz,
                bz_fixed
            );
        }
        final_ld.push(c.points.last().unwrap().ld_mrad.unwrap());
    }
    eprintln!("l_d(60°) by axis x', y, z': {final_ld:?}");
}

#[test]
fn azimuth_scan_roots_are_the_extremes_of_the_dynamic_arm() {
    let Case { hull, load, theta0 } = pontoon();
    let o = orientation(Axis::Z, theta0);
    let scan = hull.azimuth_scan(&load, 15.0, &o, 144).unwrap();
    assert!(scan.roots.len() >= 2, "{:?}", scan.roots);
    for r in &scan.roots {
        // The scanned l_d around the root: a minimum at a stable root, a
        // maximum at an unstable one (Pawłowski: the zeros of l_e coincide
        // with the extremes of l_d).
        let k = scan.trim_deg.iter().position(|t| *t > r.trim_deg).unwrap();
        let (a, b) = (k.saturating_sub(3), (k + 2).min(scan.trim_deg.len() - 1));
        let window = &scan.ld_mrad[a..=b];
        let inner = window.iter().cloned().fold(f64::INFINITY, f64::min);
        let outer = window.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        match r.kind {
            RootKind::Minimum => assert!(r.ld_mrad <= inner + 1e-9, "{r:?}"),
            RootKind::Maximum => assert!(r.ld_mrad >= outer - 1e-9, "{r:?}"),
            RootKind::Degenerate => {}
        }
    }
    // The minimum-stability root is the balanced free-trim curve's point.
    let best = scan.roots.iter().find(|r| r.minimum_stability).unwrap();
    assert_eq!(best.kind, RootKind::Minimum);
    let c = hull
        .gz_free_trim(&load, &[0.0, 5.0, 10.0, 15.0], &o)
        .unwrap();
    let p = c.points.last().unwrap();
    assert!(
        (p.gz_m.unwrap() - best.gz_m).abs() < 1e-8,
        "{} vs {}",
        p.gz_m.unwrap(),
        best.gz_m
    );
}

#[test]
fn krylov_dargnies_stepping_agrees_with_newton() {
    let Case { hull, load, theta0 } = pontoon();
    let heels: Vec<f64> = (0..=40).map(|i| i as f64).collect();
    for axis in [Axis::X, Axis::Y, Axis::Z] {
        let o = orientation(axis, theta0);
        let a = hull
            .gz_free_trim_with(&load, &heels, &o, BalanceSolver::Newton)
            .unwrap();
        let b = hull
            .gz_free_trim_with(&load, &heels, &o, BalanceSolver::Krylov)
            .unwrap();
        for (p, q) in a.points.iter().zip(&b.points) {
            assert_eq!(p.balanced, q.balanced, "{axis:?} {}", p.heel_deg);
            if p.balanced {
                assert!(
                    (p.gz_m.unwrap() - q.gz_m.unwrap()).abs() < 1e-9,
                    "{axis:?} {}",
                    p.heel_deg
                );
                assert!(q.le_m.abs() < 1e-9);
            }
        }
    }
}

/// The jack-up-like pontoon of the Pawłowski example (coarse mesh), with
/// G over the upright centre of buoyancy shifted by `tcg`.
fn jackup(tcg: f64) -> (Hull, Loading) {
    let hull =
        Hull::from_spec_or_path("pontoon:L=58.1,B_aft=72.2,B_fwd=14,H=7,nx=8,ny=8,nz=2").unwrap();
    let s = hull
        .float_at(&Vec3::z(), hull.volume() * 4.65 / 7.0, None)
        .unwrap();
    let load = Loading::from_volume(s.volume, Vec3::new(s.cob.x, tcg, 24.37)).unwrap();
    (hull, load)
}

#[test]
fn an_initial_heel_fades_stability_on_the_other_side_of_zero() {
    let (hull, load) = jackup(-0.5);
    let e = hull.equilibrium(&load, 1.025).unwrap();
    assert!(
        e.heel_deg < -0.5,
        "G to starboard heels to starboard: {}",
        e.heel_deg
    );
    let o = orientation(Axis::Z, e.trim_deg);
    let heels: Vec<f64> = (0..=34).map(|i| -5.0 + 0.5 * i as f64).collect();
    let c = hull.gz_free_trim(&load, &heels, &o).unwrap();
    // One gap, on the port side, from just after zero to a finite heel.
    assert_eq!(
        c.unbalanced_intervals_deg.len(),
        1,
        "{:?}",
        c.unbalanced_intervals_deg
    );
    let [a, b] = c.unbalanced_intervals_deg[0];
    assert!(a > 0.0 && a <= 0.5 + 1e-9 && b < 12.0, "gap {a}..{b}");
    assert!(
        c.points
            .iter()
            .filter(|p| p.heel_deg <= 0.0)
            .all(|p| p.balanced)
    );
    // The independent full-circle scan agrees: inside the gap no stable
    // root keeps the heel on the port side (|Ψ| < 90°); just past it one does.
    let port_minimum = |heel: f64| {
        let s = hull.azimuth_scan(&load, heel, &o, 720).unwrap();
        s.roots
            .iter()
            .any(|r| r.kind == RootKind::Minimum && r.trim_deg.abs() < 90.0)
    };
    assert!(
        !port_minimum(0.5 * (a + b)),
        "a stable port balance inside the gap"
    );
    assert!(
        port_minimum(b + 0.5),
        "no stable port balance after the gap"
    );
}

#[test]
fn free_trim_curves_converge_under_mesh_refinement() {
    let g = Vec3::new(-0.9, 0.0, 3.5);
    let heels: Vec<f64> = (0..=8).map(|i| 5.0 * i as f64).collect();
    let curve = |n: usize| {
        let hull = Hull::from_spec_or_path(&format!(
            "wigley:L=60,B=10,T=4,D=7,nx={},nz_below={},nz_above={}",
            10 * n,
            2 * n,
            n
        ))
        .unwrap();
        let load = Loading::from_volume(2.0 * 60.0 * 10.0 * 4.0 / 9.0 * 0.9, g).unwrap();
        let e = hull.equilibrium(&load, 1.025).unwrap();
        hull.gz_free_trim(&load, &heels, &orientation(Axis::Z, e.trim_deg))
            .unwrap()
    };
    let (c1, c2, c4) = (curve(2), curve(4), curve(8));
    let diff = |a: &capsize_hydro::FreeTrimCurve, b: &capsize_hydro::FreeTrimCurve| {
        a.points
            .iter()
            .zip(&b.points)
            .map(|(p, q)| (p.gz_m.unwrap() - q.gz_m.unwrap()).abs())
            .fold(0.0, f64::max)
    };
    let (d1, d2) = (diff(&c1, &c2), diff(&c2, &c4));
    assert!(d2 < d1 / 2.5, "differences {d1} then {d2}");
    assert!(c4.points.iter().all(|p| p.balanced));
}

#[test]
fn areas_for_the_three_axes_agree_up_to_the_common_vanishing_angle() {
    // A hull with trim change but balanced to vanishing on every axis:
    // l_d at the vanishing angle is the same (the maximum potential energy).
    let Case { hull, load, theta0 } = pontoon();
    let heels: Vec<f64> = (0..=180).map(|i| 0.5 * i as f64).collect();
    let mut tops = vec![];
    for axis in [Axis::X, Axis::Y, Axis::Z] {
        let c = hull
            .gz_free_trim(&load, &heels, &orientation(axis, theta0))
            .unwrap();
        let top = c
            .points
            .iter()
            .filter_map(|p| p.ld_mrad)
            .fold(f64::NEG_INFINITY, f64::max);
        tops.push((top, c.summary.angle_vanishing_deg));
    }
    eprintln!("max l_d and vanishing angle by axis: {tops:?}");
    for t in &tops[1..] {
        assert!((t.0 - tops[0].0).abs() < 2e-3 * tops[0].0, "{tops:?}");
    }
}

#[test]
fn an_axisymmetric_hull_is_indifferent_to_the_azimuth() {
    // A vertical cylinder looks the same from every azimuth: the balanced
    // curves about y and z' must not depend on ψ.
    let hull = Hull::from_spec_or_path("vcyl:R=5,H=8,n=96").unwrap();
    let load = Loading::from_volume(0.5 * hull.volume(), Vec3::new(0.0, 0.0, 3.0)).unwrap();
    let heels: Vec<f64> = (0..=10).map(|i| 4.0 * i as f64).collect();
    for axis in [Axis::Y, Axis::Z] {
        let base = hull
            .gz_free_trim(
                &load,
                &heels,
                &Orientation {
                    axis,
                    theta0: 0.0,
                    psi: 0.0,
                },
            )
            .unwrap();
        let turned = hull
            .gz_free_trim(
                &load,
                &heels,
                &Orientation {
                    axis,
                    theta0: 0.0,
                    psi: 360.0f64.to_radians() / 96.0 * 13.0,
                },
            )
            .unwrap();
        for (p, q) in base.points.iter().zip(&turned.points) {
            assert!(p.balanced && q.balanced);
            assert!(
                (p.gz_m.unwrap() - q.gz_m.unwrap()).abs() < 1e-9,
                "{axis:?} {}: {} vs {}",
                p.heel_deg,
                p.gz_m.unwrap(),
                q.gz_m.unwrap()
            );
        }
    }
}
