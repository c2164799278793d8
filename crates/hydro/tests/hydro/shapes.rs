//! Curved hulls: the Wigley hull against its analytic integrals, converging
//! under refinement; the horizontal cylinder's vanishing GZ; parry's mass
//! properties as an independent check of the enclosed volume.

use capsize_hydro::builtin;
use capsize_hydro::math::Vec3;
use capsize_hydro::{Hull, Loading, Waterplane};

#[test]
fn wigley_volume_centroid_and_waterplane_converge_to_the_analytic_values() {
    let (l, b, t, d) = (100.0, 10.0, 6.25, 10.0);
    // V = 4LBT/9, KB = 5T/8, A_WL = 2LB/3 (the analytic Wigley integrals).
    let v_exact = 4.0 * l * b * t / 9.0;
    let kb_exact = 5.0 * t / 8.0;
    let a_exact = 2.0 * l * b / 3.0;
    let mut errors = vec![];
    for k in [1usize, 2, 4] {
        let hull = Hull::from_mesh(builtin::wigley(l, b, t, d, 20 * k, 4 * k, 2).unwrap()).unwrap();
        let s = hull.submerged(&Waterplane::from_draft_heel_trim(t, 0.0, 0.0).unwrap());
        let ev = (s.volume - v_exact).abs() / v_exact;
        let ez = (s.cob.z - kb_exact).abs() / kb_exact;
        let ea = (s.area - a_exact).abs() / a_exact;
        assert!(s.cob.x.abs() < 1e-10 && s.cob.y.abs() < 1e-10);
        errors.push((ev, ez, ea));
    }
    for w in errors.windows(2) {
        // Second-order convergence: halving the panels divides the error by ~4.
        let (r0, r1, r2) = (w[0].0 / w[1].0, w[0].1 / w[1].1, w[0].2 / w[1].2);
        assert!(r0 > 3.5 && r1 > 3.0 && r2 > 3.5, "ratios {r0} {r1} {r2}");
    }
    assert!(
        errors[2].0 < 2e-3 && errors[2].1 < 2e-3 && errors[2].2 < 2e-3,
        "{errors:?}"
    );
}

#[test]
fn wigley_total_volume_agrees_with_parry_mass_properties() {
    let hull =
        Hull::from_mesh(builtin::wigley(100.0, 10.0, 6.25, 10.0, 40, 8, 4).unwrap()).unwrap();
    let tm = hull.trimesh();
    let mp = parry3d_f64::mass_properties::MassProperties::from_trimesh(
        1.0,
        tm.vertices(),
        tm.indices(),
    );
    assert!(((mp.mass() - hull.volume()) / hull.volume()).abs() < 1e-9);
    let c: Vec3 = Vec3::new(mp.local_com.x, mp.local_com.y, mp.local_com.z);
    assert!((c - hull.centroid()).norm() < 1e-9);
}

#[test]
fn horizontal_cylinder_with_g_on_its_axis_has_gz_tending_to_zero() {
    let (r, l) = (5.0, 20.0);
    let mut worst = vec![];
    for n in [16usize, 32, 64, 128] {
        let hull = Hull::from_mesh(builtin::horizontal_cylinder(r, l, n, 1).unwrap()).unwrap();
        let load = Loading::from_volume(0.4 * hull.volume(), Vec3::new(0.0, 0.0, r)).unwrap();
        let heels: Vec<f64> = (0..=36).map(|i| 5.0 * i as f64).collect();
        let c = hull.gz_fixed_trim(&load, &heels, 0.0).unwrap();
        worst.push(c.points.iter().map(|p| p.gz_m.abs()).fold(0.0, f64::max));
    }
    for w in worst.windows(2) {
        assert!(w[1] < w[0] / 2.5, "{worst:?}");
    }
    assert!(worst[3] < 5e-3 * r, "{worst:?}");
}

#[test]
fn vertical_cylinder_hydrostatics_match_closed_forms() {
    let (r, h, t, n) = (3.0, 10.0, 4.0, 256usize);
    let hull = Hull::from_mesh(builtin::vertical_cylinder(r, h, n, 2).unwrap()).unwrap();
    // The inscribed n-gon: area (n/2) R² sin(2π/n); J = A R²(2 + cos(2π/n))/12... checked by
    // its own closed form: a regular polygon's polar moment is A·R²(1 + 2cos²(π/n))/6.
    let a = 0.5 * n as f64 * r * r * (std::f64::consts::TAU / n as f64).sin();
    let polar = a * r * r * (1.0 + 2.0 * (std::f64::consts::PI / n as f64).cos().powi(2)) / 6.0;
    let s = hull.submerged(&Waterplane::from_draft_heel_trim(t, 0.0, 0.0).unwrap());
    assert!(((s.area - a) / a).abs() < 1e-12);
    assert!(((s.volume - a * t) / (a * t)).abs() < 1e-12);
    assert!(((s.j_xi + s.j_eta - polar) / polar).abs() < 1e-12);
    assert!(((s.j_xi - s.j_eta) / polar).abs() < 1e-12);
}
