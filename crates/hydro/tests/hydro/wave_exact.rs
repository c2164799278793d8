//! The submerged part under a piecewise-planar surface: exact against the
//! calm kernel (a planar surface is a tilted waterplane) and against closed
//! forms (a box under a two-strip surface), second-order convergence to the
//! sinusoid, the default resolution's error, H = 0 bit for bit, and the
//! typed errors.

use crate::common::{box_hull, rel, wigley};
use capsize_hydro::math::Vec3;
use capsize_hydro::wave::{PiecewiseSurface, RegularWave, SurfaceFit, WaveError, WaveOptions};
use capsize_hydro::{HydroError, Waterplane};

/// A planar "wave": ζ_j = a + b·s_j on an arbitrary grid is the plane
/// (n − b·w)·p = c + a, which the calm kernel clips exactly.
#[test]
fn planar_surface_matches_the_tilted_waterplane() {
    for (hull, mean, heading) in [
        (
            box_hull(40.0, 10.0, 10.0, [5, 3, 3]),
            Waterplane::from_draft_heel_trim(4.0, 0.0, 0.0).unwrap(),
            0.0,
        ),
        (
            box_hull(40.0, 10.0, 10.0, [5, 3, 3]),
            Waterplane::from_draft_heel_trim(5.0, 12.0, 1.5).unwrap(),
            35.0,
        ),
        (
            wigley([24, 8, 4]),
            Waterplane::from_draft_heel_trim(5.0, 20.0, -2.0).unwrap(),
            200.0,
        ),
    ] {
        let wave = RegularWave::new(100.0, 1.0, heading).unwrap();
        let w = wave.direction(&mean.n);
        let (a, b) = (0.3, 0.02);
        let (s0, ds) = (-80.0, 7.3);
        let zeta: Vec<f64> = (0..24).map(|j| a + b * (s0 + ds * j as f64)).collect();
        let surface = PiecewiseSurface {
            n: mean.n,
            w,
            c: mean.c,
            s0,
            ds,
            zeta,
        };
        let got = hull.submerged_under(&surface).unwrap();
        let m = mean.n - w * b;
        let plane = Waterplane::new(m, (mean.c + a) / m.norm()).unwrap();
        let want = hull.submerged(&plane);
        assert!(
            rel(got.volume, want.volume) < 1e-12,
            "{} {}",
            got.volume,
            want.volume
        );
        assert!(
            (got.cob - want.cob).norm() < 1e-11 * 40.0,
            "{:?} {:?}",
            got.cob,
            want.cob
        );
        // The projected waterplane is the tilted one's times cos(tilt).
        let cos = plane.n.dot(&mean.n);
        assert!(
            rel(got.area, want.area * cos) < 1e-11,
            "{} {}",
            got.area,
            want.area * cos
        );
        assert!(rel(got.wetted, want.wetted) < 1e-11);
    }
}

/// Closed form for a box [−L/2, L/2] × [−B/2, B/2] × [0, D] upright under
/// Z = z(x), linear between the given nodes and inside (0, D): V = B∫z dx,
/// V·x_B = B∫x·z dx, V·z_B = B∫z²/2 dx.
fn box_closed_form(l: f64, b: f64, nodes: &[(f64, f64)]) -> (f64, f64, f64) {
    let z_at = |x: f64| {
        let k = nodes.windows(2).position(|p| x <= p[1].0).unwrap();
        let ((x0, z0), (x1, z1)) = (nodes[k], nodes[k + 1]);
        z0 + (z1 - z0) * (x - x0) / (x1 - x0)
    };
    let mut cuts: Vec<f64> = vec![-l / 2.0, l / 2.0];
    cuts.extend(nodes.iter().map(|n| n.0).filter(|&x| x.abs() < l / 2.0));
    cuts.sort_by(f64::total_cmp);
    let (mut v, mut mx, mut mz) = (0.0, 0.0, 0.0);
    for p in cuts.windows(2) {
        let (x0, x1) = (p[0], p[1]);
        let (z0, z1) = (z_at(x0), z_at(x1));
        let h = x1 - x0;
        v += h * (z0 + z1) / 2.0;
        // ∫x·z over a segment with z linear: h/6·(x0(2z0 + z1) + x1(z0 + 2z1)).
        mx += h / 6.0 * (x0 * (2.0 * z0 + z1) + x1 * (z0 + 2.0 * z1));
        // ∫z²/2 over it: h/6·(z0² + z0·z1 + z1²).
        mz += h / 6.0 * (z0 * z0 + z0 * z1 + z1 * z1);
    }
    (b * v, mx / v, mz / v)
}

#[test]
fn box_under_two_strips_matches_closed_form() {
    let (l, b, d) = (40.0, 10.0, 10.0);
    // nx = 4 puts a column of vertices on the kink at x = 0.
    for n in [[4, 2, 2], [7, 3, 5]] {
        let hull = box_hull(l, b, d, n);
        let mean = Waterplane::from_draft_heel_trim(5.0, 0.0, 0.0).unwrap();
        let zeta = vec![-2.0, 3.0, 1.0];
        let surface = PiecewiseSurface {
            n: Vec3::z(),
            w: Vec3::x(),
            c: mean.c,
            s0: -21.0,
            ds: 21.0,
            zeta: zeta.clone(),
        };
        let got = hull.submerged_under(&surface).unwrap();
        let nodes: Vec<(f64, f64)> = (0..3)
            .map(|j| (-21.0 + 21.0 * j as f64, 5.0 + zeta[j]))
            .collect();
        let (v, xb, zb) = box_closed_form(l, b, &nodes);
        assert!(rel(got.volume, v) < 1e-12, "{} {v}", got.volume);
        assert!((got.cob.x - xb).abs() < 1e-12 * l, "{} {xb}", got.cob.x);
        assert!(got.cob.y.abs() < 1e-12 * l);
        assert!(rel(got.cob.z, zb) < 1e-12, "{} {zb}", got.cob.z);
        assert!(
            rel(got.area, l * b) < 1e-12,
            "projected waterplane {}",
            got.area
        );
    }
}

/// The box of length L under the sinusoid of length λ = 1.5·L, crest at
/// x_c, upright at mean level T: V = B·(L·T + (A/k)·[sin k(x − x_c)]).
fn box_true_volume(l: f64, b: f64, t: f64, wave: &RegularWave, xc: f64) -> f64 {
    let (a, k) = (wave.amplitude(), wave.wavenumber());
    b * (l * t + a / k * ((k * (l / 2.0 - xc)).sin() - (k * (-l / 2.0 - xc)).sin()))
}

#[test]
fn second_order_convergence_to_the_sinusoid() {
    // The interpolant (SurfaceFit::Nodes) converges at second order; the
    // default (the mean-matched fit) within 1e-6 at its default M.
    let (l, b, t) = (40.0, 10.0, 5.0);
    let hull = box_hull(l, b, 10.0, [5, 3, 3]);
    let wave = RegularWave::new(1.5 * l, 3.0, 0.0).unwrap();
    let mean = Waterplane::from_draft_heel_trim(t, 0.0, 0.0).unwrap();
    let xc = 7.0;
    let exact = box_true_volume(l, b, t, &wave, xc);
    let err = |m: usize| {
        let opts = WaveOptions {
            panels_per_wavelength: Some(m),
            fit: SurfaceFit::Nodes,
            ..Default::default()
        };
        (hull
            .submerged_in_wave(&mean, &wave, xc, &opts)
            .unwrap()
            .volume
            - exact)
            .abs()
    };
    let errs: Vec<f64> = [16, 32, 64, 128, 256].iter().map(|&m| err(m)).collect();
    for p in errs.windows(2) {
        let ratio = p[0] / p[1];
        assert!((ratio - 4.0).abs() < 0.1, "error ratio {ratio} ({errs:?})");
    }
    // The default resolution keeps the error below 1e-6 of the volume.
    let def = hull
        .submerged_in_wave(&mean, &wave, xc, &WaveOptions::default())
        .unwrap();
    assert!(rel(def.volume, exact) < 1e-6, "{}", rel(def.volume, exact));
}

/// The default (the mean-matched fit at its default M) on a Wigley hull in
/// the steepest wave, against the Richardson extrapolation of two fine
/// interpolants (second order, so V ≈ (4·V_2M − V_M)/3), and the
/// interpolant's default resolution likewise.
#[test]
fn default_resolution_bounds_the_volume_error_on_a_wigley_hull() {
    let hull = wigley([40, 12, 6]);
    let wave = RegularWave::new(100.0, 100.0 / 7.0, 180.0)
        .map_err(|e| e.to_string())
        .unwrap();
    let mean = Waterplane::from_draft_heel_trim(6.0, 5.0, 0.5).unwrap();
    let xc = 13.0;
    let m = hull
        .submerged_in_wave(&mean, &wave, xc, &WaveOptions::default())
        .unwrap();
    let at = |p: usize| {
        let o = WaveOptions {
            panels_per_wavelength: Some(p),
            fit: SurfaceFit::Nodes,
            ..Default::default()
        };
        hull.submerged_in_wave(&mean, &wave, xc, &o).unwrap().volume
    };
    let (v1, v2) = (at(4096), at(8192));
    let v = (4.0 * v2 - v1) / 3.0;
    assert!(rel(m.volume, v) < 1e-6, "{}", rel(m.volume, v));
    assert!(rel(m.volume, v) > 0.0);
    let nodes = WaveOptions {
        fit: SurfaceFit::Nodes,
        ..Default::default()
    };
    let n = hull.submerged_in_wave(&mean, &wave, xc, &nodes).unwrap();
    assert!(rel(n.volume, v) < 1e-6, "{}", rel(n.volume, v));
}

#[test]
fn zero_height_is_calm_water_bit_for_bit() {
    let hull = wigley([24, 8, 4]);
    let wave = RegularWave::new(100.0, 0.0, 30.0).unwrap();
    let mean = Waterplane::from_draft_heel_trim(5.5, 17.0, -1.0).unwrap();
    let got = hull
        .submerged_in_wave(&mean, &wave, 3.0, &WaveOptions::default())
        .unwrap();
    let want = hull.submerged(&mean);
    assert_eq!(got.volume.to_bits(), want.volume.to_bits());
    assert!(got.cob == want.cob && got.area == want.area && got.j_xi == want.j_xi);
}

#[test]
fn dry_submerged_and_bad_inputs_are_typed_errors() {
    let hull = box_hull(40.0, 10.0, 10.0, [4, 2, 2]);
    let wave = RegularWave::new(60.0, 4.0, 0.0).unwrap();
    let o = WaveOptions::default();
    let low = Waterplane::from_draft_heel_trim(-2.5, 0.0, 0.0).unwrap();
    assert_eq!(
        hull.submerged_in_wave(&low, &wave, 0.0, &o).unwrap_err(),
        HydroError::Wave(WaveError::Dry)
    );
    let high = Waterplane::from_draft_heel_trim(12.5, 0.0, 0.0).unwrap();
    assert_eq!(
        hull.submerged_in_wave(&high, &wave, 0.0, &o).unwrap_err(),
        HydroError::Wave(WaveError::Submerged)
    );
    // In calm water (H = 0) too.
    let calm = RegularWave::new(60.0, 0.0, 0.0).unwrap();
    assert_eq!(
        hull.submerged_in_wave(&low, &calm, 0.0, &o).unwrap_err(),
        HydroError::Wave(WaveError::Dry)
    );
    // A wave that leaves the middle dry and the ends wet is fine.
    let mid = Waterplane::from_draft_heel_trim(1.0, 0.0, 0.0).unwrap();
    assert!(hull.submerged_in_wave(&mid, &wave, 30.0, &o).is_ok());
    let mean = Waterplane::from_draft_heel_trim(5.0, 0.0, 0.0).unwrap();
    for (bad, want) in [
        (
            RegularWave {
                length_m: 0.0,
                height_m: 1.0,
                heading_deg: 0.0,
            },
            WaveError::Length(0.0),
        ),
        (
            RegularWave {
                length_m: 60.0,
                height_m: -1.0,
                heading_deg: 0.0,
            },
            WaveError::Height(-1.0),
        ),
        (
            RegularWave {
                length_m: 60.0,
                height_m: 9.0,
                heading_deg: 0.0,
            },
            WaveError::Breaking {
                height_m: 9.0,
                length_m: 60.0,
            },
        ),
        (
            RegularWave {
                length_m: 60.0,
                height_m: 1.0,
                heading_deg: 400.0,
            },
            WaveError::Heading(400.0),
        ),
    ] {
        assert_eq!(
            hull.submerged_in_wave(&mean, &bad, 0.0, &o).unwrap_err(),
            HydroError::Wave(want)
        );
    }
    assert!(matches!(
        hull.submerged_in_wave(&mean, &wave, f64::NAN, &o),
        Err(HydroError::Wave(WaveError::Crests(_)))
    ));
    let few = WaveOptions {
        panels_per_wavelength: Some(2),
        ..Default::default()
    };
    assert_eq!(
        hull.submerged_in_wave(&mean, &wave, 0.0, &few).unwrap_err(),
        HydroError::Wave(WaveError::Panels(2))
    );
    // A surface that does not cover the hull.
    let short = PiecewiseSurface {
        n: Vec3::z(),
        w: Vec3::x(),
        c: 5.0,
        s0: -10.0,
        ds: 10.0,
        zeta: vec![0.0; 3],
    };
    assert!(matches!(
        hull.submerged_under(&short),
        Err(HydroError::Wave(WaveError::Coverage { .. }))
    ));
}

/// The fast kernel (the wave's part moved onto the cap, whole blocks from
/// their moments) against the reference kernel (every wet triangle split
/// at the strips), on hulls heeled, trimmed and in oblique seas, with a
/// damaged compartment too.
#[test]
fn fast_kernel_matches_the_reference_kernel() {
    let damaged = wigley([40, 12, 6])
        .with_lost_buoyancy(vec![(box_hull(10.0, 3.0, 4.0, [2, 2, 2]), 0.8)])
        .unwrap();
    let cases: [(capsize_hydro::Hull, f64, f64, f64, f64, f64); 6] = [
        (wigley([60, 16, 8]), 6.0, 0.0, 0.0, 180.0, 0.0),
        (wigley([60, 16, 8]), 5.5, 25.0, 1.0, 180.0, 21.0),
        (wigley([60, 16, 8]), 7.0, 70.0, -2.0, 30.0, -8.0),
        (wigley([60, 16, 8]), 4.0, 130.0, 3.0, 95.0, 40.0),
        (
            box_hull(40.0, 10.0, 10.0, [9, 5, 5]),
            5.0,
            40.0,
            2.0,
            300.0,
            3.0,
        ),
        (damaged, 5.0, 10.0, 0.5, 170.0, 10.0),
    ];
    for (hull, draft, heel, trim, heading, xc) in cases {
        // The plane of heel φ and trim θ through (0, 0, draft), any heel.
        let n = Waterplane::normal_at(f64::to_radians(heel), f64::to_radians(trim));
        let mean = Waterplane::new(n, n.dot(&Vec3::new(0.0, 0.0, draft))).unwrap();
        let wave = RegularWave::new(100.0, 6.0, heading).unwrap();
        let w = wave.direction(&mean.n);
        let (lo, hi) = hull.bounds();
        let r = w.abs().dot(&((hi - lo) / 2.0));
        let sm = w.dot(&((lo + hi) / 2.0));
        let surface = wave.surface(&mean, xc, 96, (sm - r, sm + r));
        let fast = hull.submerged_under(&surface).unwrap();
        let slow = hull.submerged_under_brute_force(&surface).unwrap();
        assert!(
            rel(fast.volume, slow.volume) < 1e-12,
            "{} {}",
            fast.volume,
            slow.volume
        );
        assert!(
            (fast.cob - slow.cob).norm() < 1e-10,
            "{:?} {:?}",
            fast.cob,
            slow.cob
        );
        assert!(
            rel(fast.area, slow.area) < 1e-10,
            "{} {}",
            fast.area,
            slow.area
        );
        assert!((fast.cof - slow.cof).norm() < 1e-9);
        for (a, b) in [(fast.j_xi, slow.j_xi), (fast.j_eta, slow.j_eta)] {
            assert!(rel(a, b) < 1e-9, "{a} {b}");
        }
        assert!((fast.d - slow.d).abs() < 1e-9 * fast.j_eta.abs());
        assert!(rel(fast.wetted, slow.wetted) < 1e-11);
    }
}
