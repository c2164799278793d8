//! The mean-matched surface ([`SurfaceFit::Mean`]): its nodes give each
//! strip the sinusoid's mean elevation (against the closed-form integral of
//! the cosine), its elevation error stays within the stated bound (by dense
//! sampling), its integrals converge faster than the interpolant's (a box
//! against its closed form, a Wigley hull against the Richardson limit of
//! the interpolant), its default resolution keeps the volume within 1e-6,
//! and the balanced GZ surface on it is a balance by the reference kernel,
//! agrees with the interpolant's and is the same on one and two threads.

use crate::common::{box_hull, rel, wigley};
use capsize_hydro::free_trim::{Axis, BalanceSolver, Orientation};
use capsize_hydro::math::Vec3;
use capsize_hydro::wave::surface::{VOLUME_RTOL, default_panels_mean};
use capsize_hydro::wave::{RegularWave, SurfaceFit, WaveOptions};
use capsize_hydro::{Hull, Loading, Waterplane};

fn y_axis() -> Orientation {
    Orientation {
        axis: Axis::Y,
        theta0: 0.0,
        psi: 0.0,
    }
}

fn mean_fit(m: Option<usize>) -> WaveOptions {
    WaveOptions {
        panels_per_wavelength: m,
        fit: SurfaceFit::Mean,
        ..Default::default()
    }
}

/// Each strip's mean of the chord is (1/Δ)∫η = A/(kΔ)·[sin k(s − x_c)]
/// over it, and the largest |ζ − η| (sampled at 64 points a strip) lies
/// within the bound A·ε(M) and near it (the bound is not loose).
#[test]
fn each_strip_has_the_sinusoids_mean_and_the_error_is_within_its_bound() {
    let wave = RegularWave::new(80.0, 6.0, 30.0).unwrap();
    let (a, k) = (wave.amplitude(), wave.wavenumber());
    let mean = Waterplane::from_draft_heel_trim(3.0, 10.0, 1.0).unwrap();
    for m in [16, 36, 100, 292] {
        for xc in [0.0, 7.5, -13.0, 41.0] {
            let s = wave.surface_fitted(&mean, xc, m, (-50.0, 50.0), SurfaceFit::Mean);
            assert!(s.s0 <= -50.0 && s.s0 + s.ds * (s.zeta.len() - 1) as f64 >= 50.0);
            let mut worst: f64 = 0.0;
            for j in 0..s.zeta.len() - 1 {
                let (sa, sb) = (s.s0 + s.ds * j as f64, s.s0 + s.ds * (j + 1) as f64);
                let chord = (s.zeta[j] + s.zeta[j + 1]) / 2.0;
                let exact = a / (k * s.ds) * ((k * (sb - xc)).sin() - (k * (sa - xc)).sin());
                assert!(
                    (chord - exact).abs() < 1e-12 * a,
                    "M {m} x_c {xc} strip {j}: {chord} {exact}"
                );
                for i in 0..=64 {
                    let x = sa + s.ds * i as f64 / 64.0;
                    let e = s.elevation(x).unwrap() - wave.elevation(x, xc);
                    worst = worst.max(e.abs());
                }
            }
            let bound = a * SurfaceFit::Mean.max_error(m);
            assert!(worst <= bound * (1.0 + 1e-9), "M {m}: {worst} > {bound}");
            assert!(worst > 0.9 * bound, "M {m}: {worst} ≪ {bound}");
        }
    }
    // The interpolant's bound likewise, and the gain is 1 there.
    assert_eq!(SurfaceFit::Nodes.gain(64), 1.0);
    let h = std::f64::consts::PI / 64.0;
    assert!((SurfaceFit::Mean.gain(64) - h.tan() / h).abs() < 1e-15);
}

/// The box of length L upright under a following sea of length 1.5·L:
/// V = B·(L·T + (A/k)·[sin k(x − x_c)]) exactly. The mean-matched surface
/// errs within A·ε(M)·Δ·2B (the chord across the wave is B, its variation
/// 2B at the two ends), converges at third order at least (the ends'
/// partial strips), far below the interpolant at the same M, and its
/// default resolution keeps the volume within 1e-6.
#[test]
fn box_volume_converges_at_third_order_within_the_bound() {
    let (l, b, t) = (40.0, 10.0, 5.0);
    let hull = box_hull(l, b, 10.0, [5, 3, 3]);
    let wave = RegularWave::new(1.5 * l, 3.0, 0.0).unwrap();
    let (a, k) = (wave.amplitude(), wave.wavenumber());
    let mean = Waterplane::from_draft_heel_trim(t, 0.0, 0.0).unwrap();
    for xc in [7.0, 0.0, 22.5] {
        let exact =
            b * (l * t + a / k * ((k * (l / 2.0 - xc)).sin() - (k * (-l / 2.0 - xc)).sin()));
        let err = |o: &WaveOptions| {
            (hull.submerged_in_wave(&mean, &wave, xc, o).unwrap().volume - exact).abs()
        };
        let ms = [16, 32, 64, 128, 256];
        let errs: Vec<f64> = ms.iter().map(|&m| err(&mean_fit(Some(m)))).collect();
        eprintln!("box x_c {xc}: errors {errs:?}");
        for (&m, &e) in ms.iter().zip(&errs) {
            let bound = a * SurfaceFit::Mean.max_error(m) * (wave.length_m / m as f64) * 2.0 * b;
            assert!(e <= bound, "x_c {xc} M {m}: {e} > {bound}");
            let nodes = err(&WaveOptions {
                panels_per_wavelength: Some(m),
                fit: SurfaceFit::Nodes,
                ..Default::default()
            });
            assert!(e < nodes / 5.0, "x_c {xc} M {m}: {e} against {nodes}");
        }
        // Third order: 16× finer is at least 16³/4 times better.
        assert!(
            errs[4] < errs[0] / 1024.0 || errs[4] < 1e-12 * exact,
            "x_c {xc}: {errs:?}"
        );
        let def = hull
            .submerged_in_wave(&mean, &wave, xc, &mean_fit(None))
            .unwrap();
        assert!(
            rel(def.volume, exact) < VOLUME_RTOL,
            "{}",
            rel(def.volume, exact)
        );
    }
}

/// A heeled, trimmed Wigley hull in the steepest wave: volume and centre
/// under the mean-matched surface against the Richardson limit of the
/// interpolant at 4096 and 8192 panels (second order, V ≈ (4·V_2M − V_M)/3,
/// an independent route): fourth order here (the chord across the wave is
/// smooth, the ends pointed), and the default resolution within 1e-6.
#[test]
fn wigley_converges_at_fourth_order_to_the_interpolants_limit() {
    let hull = wigley([40, 12, 6]);
    let wave = RegularWave::new(100.0, 100.0 / 7.0, 180.0).unwrap();
    let mean = Waterplane::from_draft_heel_trim(6.0, 5.0, 0.5).unwrap();
    let xc = 13.0;
    let at = |o: &WaveOptions| hull.submerged_in_wave(&mean, &wave, xc, o).unwrap();
    let nodes = |m| {
        at(&WaveOptions {
            panels_per_wavelength: Some(m),
            fit: SurfaceFit::Nodes,
            ..Default::default()
        })
    };
    let (s1, s2) = (nodes(4096), nodes(8192));
    let v = (4.0 * s2.volume - s1.volume) / 3.0;
    let cob = (s2.cob * 4.0 - s1.cob) / 3.0;
    let errs: Vec<(f64, f64)> = [16, 32, 64]
        .iter()
        .map(|&m| {
            let s = at(&mean_fit(Some(m)));
            ((s.volume - v).abs() / v, (s.cob - cob).norm())
        })
        .collect();
    eprintln!("Wigley: errors {errs:?}");
    for p in errs.windows(2) {
        assert!(p[1].0 < p[0].0 / 10.0, "volume: {errs:?}");
        assert!(p[1].1 < p[0].1 / 10.0, "centre: {errs:?}");
    }
    let def = at(&mean_fit(None));
    assert!(rel(def.volume, v) < VOLUME_RTOL, "{}", rel(def.volume, v));
    assert!((def.cob - cob).norm() < 1e-6 * 100.0);
    // The default is far fewer panels than the interpolant's default.
    let load = Loading::from_volume(def.volume, Vec3::new(0.0, 0.0, 4.0)).unwrap();
    let mm = hull.wave_panels(&load, &wave, &mean_fit(None)).unwrap();
    let mn = hull
        .wave_panels(
            &load,
            &wave,
            &WaveOptions {
                fit: SurfaceFit::Nodes,
                ..Default::default()
            },
        )
        .unwrap();
    // The default fit is the mean-matched one, at its default M.
    assert_eq!(WaveOptions::default().fit, SurfaceFit::Mean);
    assert_eq!(
        hull.wave_panels(&load, &wave, &WaveOptions::default())
            .unwrap(),
        mm
    );
    assert!(mm * 3 < mn, "{mm} {mn}");
    assert_eq!(
        mm,
        default_panels_mean(
            wave.amplitude(),
            wave.length_m,
            hull.wave_width(&wave),
            load.volume
        )
    );
}

/// The balanced GZ surface on the mean-matched surface: every point a
/// balance by the reference kernel under the same surface (V = V0, l_e = 0
/// and the reported GZ, to 1e-9), close to the interpolant's surface at its
/// default resolution (both within 1e-6 of the sinusoid's volume), and the
/// same bit for bit on one and two threads.
#[test]
fn balanced_gz_surface_on_the_mean_fit() {
    let hull: Hull = wigley([120, 24, 8]);
    let g = Vec3::new(0.0, 0.0, 4.0);
    let load = Loading::from_volume(2600.0, g).unwrap();
    let wave = RegularWave::new(100.0, 5.0, 180.0).unwrap();
    let heels: Vec<f64> = (0..=8).map(|k| 7.5 * k as f64).collect();
    let crests = [0.0, 25.0, 50.0, 75.0];
    let o = y_axis();
    let opts = WaveOptions {
        solver: BalanceSolver::Krylov,
        fit: SurfaceFit::Mean,
        ..Default::default()
    };
    let run = |n: usize, opts: &WaveOptions| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .unwrap()
            .install(|| {
                hull.gz_surface(&load, &heels, &crests, &o, &wave, opts)
                    .unwrap()
            })
    };
    let (one, two) = (run(1, &opts), run(2, &opts));
    for (a, b) in one.gz_m.iter().zip(&two.gz_m) {
        assert_eq!(a.to_bits(), b.to_bits());
    }
    let nodes = run(
        2,
        &WaveOptions {
            solver: BalanceSolver::Krylov,
            fit: SurfaceFit::Nodes,
            ..Default::default()
        },
    );
    assert!(one.panels_per_wavelength * 3 < nodes.panels_per_wavelength);
    let diff = one
        .gz_m
        .iter()
        .zip(&nodes.gz_m)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    eprintln!(
        "M {} against {}: GZ within {diff:e}",
        one.panels_per_wavelength, nodes.panels_per_wavelength
    );
    for (a, b) in one.gz_m.iter().zip(&nodes.gz_m) {
        assert!((a - b).abs() < 2e-5, "{a} {b}");
    }
    // The surface varies with the crest (the checks above could fail).
    assert!((one.gz_m[3] - one.gz_m[2 * heels.len() + 3]).abs() > 1e-3);
    let m = one.panels_per_wavelength;
    for &xc in &crests {
        let curve = hull
            .gz_in_wave(&load, &heels, &o, &wave, xc, &opts)
            .unwrap();
        for p in &curve.points {
            assert!(p.balanced);
            let mean = Waterplane::from_draft_heel_trim(
                p.draft_m.unwrap(),
                p.analytic_heel_deg.unwrap(),
                p.analytic_trim_deg.unwrap(),
            )
            .unwrap();
            let w = wave.direction(&mean.n);
            let (lo, hi) = hull.bounds();
            let r = w.abs().dot(&((hi - lo) / 2.0));
            let sm = w.dot(&((lo + hi) / 2.0));
            let surface = wave.surface_fitted(&mean, xc, m, (sm - r, sm + r), SurfaceFit::Mean);
            let slow = hull.submerged_under_brute_force(&surface).unwrap();
            let at = format!("crest {xc} heel {}", p.heel_deg);
            assert!(
                rel(slow.volume, load.volume) < 1e-9,
                "{at}: V {}",
                slow.volume
            );
            let f = o.frame(p.heel_deg.to_radians(), p.trim_deg.unwrap().to_radians());
            let r = slow.cob - g;
            assert!(f.e.dot(&r).abs() < 1e-9, "{at}: l_e {}", f.e.dot(&r));
            let gz = f.e.dot(&r.cross(&mean.n));
            assert!(
                (gz - p.gz_m.unwrap()).abs() < 1e-9,
                "{at}: GZ {gz} {:?}",
                p.gz_m
            );
        }
    }
}
