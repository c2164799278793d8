//! The capsize wedge of a hull's own GZ curve, tabulated.
//!
//! - On a deep Wigley hull (D = 10 m, KG = 4.5 m, GZ positive to 180°) the
//!   boundary continued from rest stays in [0, f_max] even where the branch
//!   folds back through F = 0 or leaves the range in one long step with an
//!   event beyond it.
//! - On the demo's hull (D = 8 m, KG = 4.9 m, φ_v ≈ 62°) seven-harmonic
//!   balance and shooting, two independent routes, find the same lowest
//!   point of the wedge.

use capsize::hydro::math::Vec3;
use capsize::hydro::{Hull, Loading, RHO_SEA, Waterplane};
use capsize::roll::wedge::{ResponseMethod, WedgeOptions, response_branch, wedge, wedge_point};
use capsize::roll::{Damping, Forcing, Model, Restoring, TabulatedGz};

/// The roll model of a Wigley hull of depth `d` loaded to T = 6.25 m with
/// KG = `kg`, from its level-keel GZ curve over 0–180°.
fn wigley_model(d: f64, kg: f64) -> Model {
    let hull = Hull::from_spec_or_path(&format!(
        "wigley:L=100,B=10,T=6.25,D={d},nx=120,nz_below=24,nz_above=8"
    ))
    .unwrap();
    let g = Vec3::new(0.0, 0.0, kg);
    let design = hull
        .hydrostatics(
            &Waterplane::from_draft_heel_trim(6.25, 0.0, 0.0).unwrap(),
            RHO_SEA,
            Some(g),
        )
        .unwrap();
    let load = Loading::from_volume(design.volume_m3, g).unwrap();
    let heels: Vec<f64> = (0..=180).map(f64::from).collect();
    let curve = hull.gz_fixed_trim(&load, &heels, 0.0).unwrap();
    let h: Vec<f64> = curve.points.iter().map(|p| p.heel_deg).collect();
    let gz: Vec<f64> = curve.points.iter().map(|p| p.gz_m).collect();
    // GM as the slope of the GZ curve at upright (the curve's own GM).
    let table = TabulatedGz::from_gz(&h, &gz, curve.summary.gm0_m.unwrap()).unwrap();
    Model::new(
        Restoring::Tabulated(table),
        Damping::linear_ratio(0.05),
        0.0,
        Forcing {
            f: 0.0,
            omega: 1.0,
            psi0: 0.0,
        },
    )
    .unwrap()
}

#[test]
fn hull_wedge_boundaries_stay_in_the_forcing_range() {
    let m = wigley_model(10.0, 4.5);
    let f_max = 0.4;
    let opts = WedgeOptions {
        f_max,
        ..WedgeOptions::default()
    };
    // Ω = 1.1: the resonant branch's instability lies past f_max; Ω = 1.26:
    // the branch folds back to F < 0.
    for omega in [0.5 + 30.0 * 0.02, 0.5 + 38.0 * 0.02] {
        let b = response_branch(&m, ResponseMethod::Shooting, omega, &opts).unwrap();
        for e in &b.events {
            assert!(
                (0.0..=f_max).contains(&e.p),
                "Ω={omega}: event at F={}",
                e.p
            );
        }
        let wp = wedge_point(&m, ResponseMethod::Shooting, omega, &opts).unwrap();
        for f in [wp.f, wp.f_fold, wp.f_instability].into_iter().flatten() {
            assert!((0.0..=f_max).contains(&f), "Ω={omega}: boundary F={f}");
        }
    }
}

#[test]
fn demo_hull_wedge_agrees_between_harmonic_balance_and_shooting() {
    let m = wigley_model(8.0, 4.9);
    let opts = WedgeOptions {
        f_max: 0.4,
        ..WedgeOptions::default()
    };
    let omegas: Vec<f64> = (0..9).map(|i| 0.74 + 0.01 * i as f64).collect();
    let phi_v = match &m.restoring {
        Restoring::Tabulated(t) => t.phi_v,
        Restoring::Polynomial(_) => unreachable!(),
    };
    assert!(
        (phi_v.to_degrees() - 62.0).abs() < 0.5,
        "φ_v = {}°",
        phi_v.to_degrees()
    );
    let low = |method| {
        wedge(&m, method, &omegas, &opts)
            .unwrap()
            .lowest_point(&m, phi_v, &opts)
            .unwrap()
            .expect("a lowest point inside the Ω range")
    };
    let (hb, sh) = (
        low(ResponseMethod::HarmonicBalance(7)),
        low(ResponseMethod::Shooting),
    );
    // Truncation of HB-7 and the golden-section refinement: 1e-3 in F, 2e-3 in Ω.
    assert!(
        (hb.f0 - sh.f0).abs() < 1e-3 * sh.f0,
        "F0 {} vs {}",
        hb.f0,
        sh.f0
    );
    assert!(
        (hb.omega_f - sh.omega_f).abs() < 2e-3,
        "Ω0 {} vs {}",
        hb.omega_f,
        sh.omega_f
    );
    // The wedge lies above the Melnikov threshold of transient capsize there.
    let mel = capsize::roll::melnikov::Melnikov::new(&m).unwrap();
    assert!(mel.threshold(sh.omega_f).unwrap() < sh.f0);
}
