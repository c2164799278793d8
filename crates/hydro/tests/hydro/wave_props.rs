//! Properties of the hull in a wave: the crest at x_c and x_c + λ, no heel
//! moment upright for a symmetric hull in a head or following sea, GM from
//! the waterplane against the GZ curve's slope, the GZ surface (bit for bit
//! with 1 and 2 threads), H = 0 bit for bit, bad input.

use crate::common::wigley;
use capsize_hydro::math::Vec3;
use capsize_hydro::wave::{RegularWave, WaveError, WaveOptions};
use capsize_hydro::{Axis, HydroError, Loading, Orientation};

fn y_axis() -> Orientation {
    Orientation {
        axis: Axis::Y,
        theta0: 0.0,
        psi: 0.0,
    }
}

fn load() -> Loading {
    Loading::from_volume(2600.0, Vec3::new(0.0, 0.0, 4.0)).unwrap()
}

#[test]
fn crest_at_xc_and_xc_plus_lambda_agree() {
    let hull = wigley([30, 10, 5]);
    let wave = RegularWave::new(100.0, 5.0, 180.0).unwrap();
    let heels = [0.0, 20.0, 40.0];
    let o = WaveOptions::default();
    let a = hull
        .gz_in_wave(&load(), &heels, &y_axis(), &wave, 17.0, &o)
        .unwrap();
    let b = hull
        .gz_in_wave(&load(), &heels, &y_axis(), &wave, 117.0, &o)
        .unwrap();
    let c = hull
        .gz_in_wave(&load(), &heels, &y_axis(), &wave, -83.0, &o)
        .unwrap();
    for ((p, q), r) in a.points.iter().zip(&b.points).zip(&c.points) {
        for other in [q, r] {
            assert!((p.gz_m.unwrap() - other.gz_m.unwrap()).abs() < 1e-10);
            assert!((p.trim_deg.unwrap() - other.trim_deg.unwrap()).abs() < 1e-8);
            assert!((p.draft_m.unwrap() - other.draft_m.unwrap()).abs() < 1e-10);
        }
    }
    // Off the crest and trough the hull trims (the test above can fail).
    assert!(a.points[0].trim_deg.unwrap().abs() > 0.1);
}

#[test]
fn symmetric_hull_in_head_and_following_seas_has_no_heel_moment_upright() {
    let hull = wigley([30, 10, 5]);
    let o = WaveOptions::default();
    for heading in [0.0, 180.0] {
        let wave = RegularWave::new(100.0, 5.0, heading).unwrap();
        for xc in [0.0, 25.0, 40.0, 50.0] {
            let c = hull
                .gz_in_wave(&load(), &[0.0], &y_axis(), &wave, xc, &o)
                .unwrap();
            assert!(
                c.points[0].gz_m.unwrap().abs() < 1e-12,
                "{heading} {xc}: {:?}",
                c.points[0].gz_m
            );
        }
    }
    // An oblique sea does heel it.
    let wave = RegularWave::new(100.0, 5.0, 150.0).unwrap();
    let c = hull
        .gz_in_wave(&load(), &[0.0], &y_axis(), &wave, 25.0, &o)
        .unwrap();
    assert!(
        c.points[0].gz_m.unwrap().abs() > 1e-3,
        "{:?}",
        c.points[0].gz_m
    );
}

/// GM from the waterplane in the wave against the GZ curve's slope at 0 by
/// Richardson-extrapolated central differences, on the crest and in the
/// trough (level trim; elsewhere the trim couples the wave's slope in).
#[test]
fn gm_from_the_waterplane_is_the_gz_slope_on_crest_and_trough() {
    let hull = wigley([40, 12, 6]);
    let wave = RegularWave::new(100.0, 5.0, 0.0).unwrap();
    let o = WaveOptions::default();
    let gms = hull
        .gm_in_wave(&load(), &y_axis(), &wave, &[0.0, 25.0, 50.0], &o)
        .unwrap();
    for g in &gms {
        let d = 0.25f64;
        let c = hull
            .gz_in_wave(
                &load(),
                &[-2.0 * d, -d, d, 2.0 * d],
                &y_axis(),
                &wave,
                g.crest_m,
                &o,
            )
            .unwrap();
        let gz: Vec<f64> = c.points.iter().map(|p| p.gz_m.unwrap()).collect();
        let s1 = (gz[2] - gz[1]) / (2.0 * d.to_radians());
        let s2 = (gz[3] - gz[0]) / (4.0 * d.to_radians());
        let slope = (4.0 * s1 - s2) / 3.0;
        eprintln!(
            "x_c {}: GM {} slope {slope} trim {}",
            g.crest_m, g.gm_m, g.trim_deg
        );
        if g.crest_m != 25.0 {
            assert!(g.trim_deg.abs() < 1e-9);
            assert!(
                (g.gm_m - slope).abs() < 1e-6 * g.gm_m.abs().max(1.0),
                "{} {slope}",
                g.gm_m
            );
        }
    }
    // GM does vary over the passage.
    assert!((gms[0].gm_m - gms[2].gm_m).abs() > 0.05);
}

#[test]
fn gz_surface_rows_are_the_curves_and_bitwise_with_one_and_two_threads() {
    let hull = wigley([24, 8, 4]);
    let wave = RegularWave::new(100.0, 5.0, 180.0).unwrap();
    let heels = [0.0, 15.0, 30.0, 45.0];
    let crests = [0.0, 12.5, 25.0, 50.0, 75.0];
    let o = WaveOptions {
        panels_per_wavelength: Some(256),
        ..Default::default()
    };
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| hull.gz_surface(&load(), &heels, &crests, &y_axis(), &wave, &o))
            .unwrap()
    };
    let (one, two) = (run(1), run(2));
    assert_eq!(one.gz_m.len(), crests.len() * heels.len());
    assert!(
        one.gz_m
            .iter()
            .zip(&two.gz_m)
            .all(|(a, b)| a.to_bits() == b.to_bits())
    );
    assert!(
        one.gm_m
            .iter()
            .zip(&two.gm_m)
            .all(|(a, b)| a.to_bits() == b.to_bits())
    );
    assert_eq!(one.gm_m.len(), crests.len());
    for (i, &xc) in crests.iter().enumerate() {
        let c = hull
            .gz_in_wave(&load(), &heels, &y_axis(), &wave, xc, &o)
            .unwrap();
        for j in 0..heels.len() {
            assert_eq!(
                one.gz(i, j).unwrap().to_bits(),
                c.points[j].gz_m.unwrap().to_bits()
            );
        }
    }
    assert_eq!(one.gz(crests.len(), 0), None);
    assert_eq!(one.gz(0, heels.len()), None);
    let json = serde_json::to_string(&one).unwrap();
    assert!(
        json.contains("\"heel_deg\"") && json.contains("\"crest_m\"") && json.contains("\"gz_m\"")
    );
}

#[test]
fn zero_height_gives_the_calm_curve_bit_for_bit() {
    let hull = wigley([24, 8, 4]);
    let wave = RegularWave::new(100.0, 0.0, 180.0).unwrap();
    let heels = [0.0, 10.0, 30.0, 60.0];
    let got = hull
        .gz_in_wave(
            &load(),
            &heels,
            &y_axis(),
            &wave,
            13.0,
            &WaveOptions::default(),
        )
        .unwrap();
    let want = hull.gz_free_trim(&load(), &heels, &y_axis()).unwrap();
    for (p, q) in got.points.iter().zip(&want.points) {
        assert_eq!(p.gz_m.unwrap().to_bits(), q.gz_m.unwrap().to_bits());
        assert_eq!(p.trim_deg.unwrap().to_bits(), q.trim_deg.unwrap().to_bits());
    }
    assert_eq!(got.summary.gm0_m, want.summary.gm0_m);
    let s = hull
        .gz_surface(
            &load(),
            &heels,
            &[0.0, 30.0],
            &y_axis(),
            &wave,
            &WaveOptions::default(),
        )
        .unwrap();
    assert!(
        s.gz_m[..4]
            .iter()
            .zip(&want.points)
            .all(|(a, p)| a.to_bits() == p.gz_m.unwrap().to_bits())
    );
}

#[test]
fn vanishing_angle_on_the_crest() {
    // A box barge 40 × 12 × 8 at draught 2 with G at 5, above half depth
    // (so GZ vanishes before 180°) but with GM = B²/12T + T/2 − KG = 2 m.
    let hull = crate::common::box_hull(40.0, 12.0, 8.0, [4, 2, 2]);
    let load = Loading::from_volume(960.0, Vec3::new(0.0, 0.0, 5.0)).unwrap();
    let heels: Vec<f64> = (0..=36).map(|k| 5.0 * k as f64).collect();
    let o = WaveOptions::default();
    let wave = RegularWave::new(40.0, 2.0, 180.0).unwrap();
    let crest = hull
        .gz_on_crest(&load, &heels, &y_axis(), &wave, &o)
        .unwrap();
    let calm = hull.gz_free_trim(&load, &heels, &y_axis()).unwrap();
    let (vc, v0) = (
        crest.summary.angle_vanishing_deg.unwrap(),
        calm.summary.angle_vanishing_deg.unwrap(),
    );
    eprintln!("vanishing angle: crest {vc}, calm {v0}");
    // GZ changes sign there, on the curve's own samples.
    let k = crest.points.iter().position(|p| p.heel_deg > vc).unwrap();
    assert!(crest.points[k - 1].gz_m.unwrap() > 0.0 && crest.points[k].gz_m.unwrap() <= 0.0);
    assert!(vc < 180.0 && (vc - v0).abs() > 0.1);
}

#[test]
fn bad_input_is_a_typed_error() {
    let hull = wigley([16, 6, 3]);
    let o = WaveOptions::default();
    let heels = [0.0, 10.0];
    let gz = |w: RegularWave, xc: f64| hull.gz_in_wave(&load(), &heels, &y_axis(), &w, xc, &o);
    let w = |l, h, b| RegularWave {
        length_m: l,
        height_m: h,
        heading_deg: b,
    };
    assert_eq!(
        gz(w(-1.0, 1.0, 0.0), 0.0).unwrap_err(),
        HydroError::Wave(WaveError::Length(-1.0))
    );
    assert_eq!(
        gz(w(100.0, -1.0, 0.0), 0.0).unwrap_err(),
        HydroError::Wave(WaveError::Height(-1.0))
    );
    assert!(matches!(
        gz(w(100.0, 15.0, 0.0), 0.0),
        Err(HydroError::Wave(WaveError::Breaking { .. }))
    ));
    assert_eq!(
        gz(w(100.0, 1.0, 360.0), 0.0).unwrap_err(),
        HydroError::Wave(WaveError::Heading(360.0))
    );
    assert!(matches!(
        gz(w(f64::INFINITY, 1.0, 0.0), 0.0),
        Err(HydroError::Wave(WaveError::NotFinite { .. }))
    ));
    assert!(matches!(
        gz(w(100.0, 1.0, 0.0), f64::NAN),
        Err(HydroError::Wave(WaveError::Crests(_)))
    ));
    let wave = w(100.0, 1.0, 0.0);
    assert!(matches!(
        hull.gz_surface(&load(), &heels, &[], &y_axis(), &wave, &o),
        Err(HydroError::Wave(WaveError::Crests(_)))
    ));
    assert!(matches!(
        hull.gm_in_wave(&load(), &y_axis(), &wave, &[0.0, f64::INFINITY], &o),
        Err(HydroError::Wave(WaveError::Crests(_)))
    ));
    // A wave far shorter than the hull, finely resolved, is refused before
    // its surface is built.
    let ripple = w(1e-4, 1e-5, 0.0);
    assert!(matches!(
        hull.gz_in_wave(&load(), &heels, &y_axis(), &ripple, 0.0, &o),
        Err(HydroError::Wave(WaveError::TooManyNodes { .. }))
    ));
    // A crest position far away is the same wave, reduced to [0, λ).
    let far = hull
        .gz_in_wave(&load(), &heels, &y_axis(), &wave, 1e12 + 30.0, &o)
        .unwrap();
    let near = hull
        .gz_in_wave(&load(), &heels, &y_axis(), &wave, 30.0, &o)
        .unwrap();
    for (p, q) in far.points.iter().zip(&near.points) {
        assert!((p.gz_m.unwrap() - q.gz_m.unwrap()).abs() < 1e-6);
    }
    // The loading is checked as in calm water.
    let heavy = Loading::from_volume(1e6, Vec3::new(0.0, 0.0, 4.0)).unwrap();
    assert!(matches!(
        hull.gz_in_wave(&heavy, &heels, &y_axis(), &wave, 0.0, &o),
        Err(HydroError::DisplacementOutOfRange { .. })
    ));
}

/// The Krylov–Dargnies stepper (an option, several times faster) balances
/// to the same curve as Newton in a wave.
#[test]
fn krylov_and_newton_agree_in_a_wave() {
    let hull = wigley([30, 10, 5]);
    let wave = RegularWave::new(100.0, 5.0, 180.0).unwrap();
    let heels: Vec<f64> = (0..=12).map(|k| 5.0 * k as f64).collect();
    let newton = WaveOptions::default();
    let krylov = WaveOptions {
        solver: capsize_hydro::free_trim::BalanceSolver::Krylov,
        ..Default::default()
    };
    for xc in [0.0, 30.0] {
        let a = hull
            .gz_in_wave(&load(), &heels, &y_axis(), &wave, xc, &newton)
            .unwrap();
        let b = hull
            .gz_in_wave(&load(), &heels, &y_axis(), &wave, xc, &krylov)
            .unwrap();
        for (p, q) in a.points.iter().zip(&b.points) {
            assert!(p.balanced && q.balanced);
            assert!((p.gz_m.unwrap() - q.gz_m.unwrap()).abs() < 1e-9);
            assert!((p.trim_deg.unwrap() - q.trim_deg.unwrap()).abs() < 1e-7);
        }
    }
}
