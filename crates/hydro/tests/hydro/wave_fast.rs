//! The fast wave kernel (blocks and sub-blocks below the local surface
//! from their moments, the cap by Green's theorem) against the reference
//! kernel, which splits every wet triangle at the strips: the submerged
//! state at many heels and crest positions on a Wigley hull and a box, and
//! the balanced GZ surface checked point by point by the reference kernel;
//! the surface is the same bit for bit on 1 and 2 threads.

use crate::common::{box_hull, rel, wigley};
use capsize_hydro::math::Vec3;
use capsize_hydro::wave::{PiecewiseSurface, RegularWave, WaveOptions};
use capsize_hydro::{Axis, Hull, Loading, Orientation, Waterplane};

fn y_axis() -> Orientation {
    Orientation {
        axis: Axis::Y,
        theta0: 0.0,
        psi: 0.0,
    }
}

/// The wave's surface about `mean` over the whole hull, its nodes set by
/// the default fit (the one the balance uses).
fn surface_over(
    hull: &Hull,
    wave: &RegularWave,
    mean: &Waterplane,
    crest: f64,
    m: usize,
) -> PiecewiseSurface {
    let w = wave.direction(&mean.n);
    let (lo, hi) = hull.bounds();
    let r = w.abs().dot(&((hi - lo) / 2.0));
    let sm = w.dot(&((lo + hi) / 2.0));
    let fit = WaveOptions::default().fit;
    wave.surface_fitted(mean, crest, m, (sm - r, sm + r), fit)
}

/// Fast against reference at heels 0°..80° and eight crest positions, in a
/// head and an oblique sea: the hulls are fine enough (many blocks of 128
/// triangles, each of several sub-blocks) that every branch of the block
/// hierarchy is taken: blocks dry, wet and crossed, and inside a crossed
/// block sub-blocks dry, wet and crossed.
#[test]
fn fast_kernel_matches_the_reference_at_many_heels_and_crests() {
    let cases = [
        (wigley([120, 24, 8]), 5.5, 100.0, 6.0),
        (box_hull(60.0, 12.0, 9.0, [90, 18, 12]), 4.0, 60.0, 4.0),
    ];
    for (hull, draft, length, height) in &cases {
        assert!(
            hull.triangle_count() > 64 * 128,
            "{}",
            hull.triangle_count()
        );
        for heading in [180.0, 30.0] {
            let wave = RegularWave::new(*length, *height, heading).unwrap();
            for heel in (0..=8).map(|k| 10.0 * k as f64) {
                for xc in (0..8).map(|k| length * k as f64 / 8.0) {
                    let mean = Waterplane::from_draft_heel_trim(*draft, heel, 0.7).unwrap();
                    let surface = surface_over(hull, &wave, &mean, xc, 64);
                    let fast = hull.submerged_under(&surface).unwrap();
                    let slow = hull.submerged_under_brute_force(&surface).unwrap();
                    let at = format!("heel {heel} crest {xc} heading {heading}");
                    assert!(
                        rel(fast.volume, slow.volume) < 1e-9,
                        "{at}: V {} {}",
                        fast.volume,
                        slow.volume
                    );
                    // The centre to 1e-9 of the hull's size.
                    let size = (hull.bounds().1 - hull.bounds().0).norm();
                    assert!(
                        (fast.cob - slow.cob).norm() < 1e-9 * size,
                        "{at}: B {:?} {:?}",
                        fast.cob,
                        slow.cob
                    );
                    assert!(rel(fast.area, slow.area) < 1e-9, "{at}: A_WL");
                    assert!(rel(fast.wetted, slow.wetted) < 1e-9, "{at}: S");
                }
            }
        }
    }
}

/// Every point of the balanced GZ surface (the fast kernel, the
/// Krylov–Dargnies stepper) is a balance by the reference kernel: at its
/// mean plane the reference volume is V0 and its arms l_e = e·(B − G) ≈ 0
/// and GZ = e·((B − G) × n) are the reported ones, to 1e-9 (m, and
/// relative for V); and Newton's surface is the same to 1e-9 m.
#[test]
fn balanced_gz_surface_is_a_balance_by_the_reference_kernel() {
    let hull = wigley([60, 12, 6]);
    let g = Vec3::new(0.0, 0.0, 4.0);
    let load = Loading::from_volume(2600.0, g).unwrap();
    let wave = RegularWave::new(100.0, 5.0, 180.0).unwrap();
    let heels: Vec<f64> = (0..=12).map(|k| 5.0 * k as f64).collect();
    let crests = [0.0, 25.0, 50.0, 75.0];
    let o = y_axis();
    let krylov = WaveOptions {
        solver: capsize_hydro::free_trim::BalanceSolver::Krylov,
        ..Default::default()
    };
    let s = hull
        .gz_surface(&load, &heels, &crests, &o, &wave, &krylov)
        .unwrap();
    let newton = hull
        .gz_surface(&load, &heels, &crests, &o, &wave, &WaveOptions::default())
        .unwrap();
    for (a, b) in s.gz_m.iter().zip(&newton.gz_m) {
        assert!((a - b).abs() < 1e-9, "{a} {b}");
    }
    let m = s.panels_per_wavelength;
    for &xc in &crests {
        let curve = hull
            .gz_in_wave(&load, &heels, &o, &wave, xc, &krylov)
            .unwrap();
        for p in &curve.points {
            assert!(p.balanced);
            let mean = Waterplane::from_draft_heel_trim(
                p.draft_m.unwrap(),
                p.analytic_heel_deg.unwrap(),
                p.analytic_trim_deg.unwrap(),
            )
            .unwrap();
            let f = o.frame(p.heel_deg.to_radians(), p.trim_deg.unwrap().to_radians());
            assert!((f.n - mean.n).norm() < 1e-12, "{:?} {:?}", f.n, mean.n);
            let slow = hull
                .submerged_under_brute_force(&surface_over(&hull, &wave, &mean, xc, m))
                .unwrap();
            let at = format!("crest {xc} heel {}", p.heel_deg);
            assert!(
                rel(slow.volume, load.volume) < 1e-9,
                "{at}: V {}",
                slow.volume
            );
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

/// The GZ surface on a hull of many blocks (the kernel's block fold runs in
/// parallel tasks, the crest positions too) is the same bit for bit on one
/// thread and on two.
#[test]
fn gz_surface_is_bitwise_the_same_on_one_and_two_threads() {
    let hull = wigley([120, 24, 8]);
    assert!(hull.triangle_count() > 64 * 128);
    let load = Loading::from_volume(2600.0, Vec3::new(0.0, 0.0, 4.0)).unwrap();
    let wave = RegularWave::new(100.0, 5.0, 180.0).unwrap();
    let heels: Vec<f64> = (0..=6).map(|k| 10.0 * k as f64).collect();
    let crests = [0.0, 20.0, 40.0, 60.0, 80.0];
    let opts = WaveOptions {
        solver: capsize_hydro::free_trim::BalanceSolver::Krylov,
        ..Default::default()
    };
    let run = |n: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .unwrap()
            .install(|| {
                hull.gz_surface(&load, &heels, &crests, &y_axis(), &wave, &opts)
                    .unwrap()
            })
    };
    let (one, two) = (run(1), run(2));
    assert_eq!(one.gz_m.len(), heels.len() * crests.len());
    for (a, b) in one.gz_m.iter().zip(&two.gz_m) {
        assert_eq!(a.to_bits(), b.to_bits());
    }
    for (a, b) in one.gm_m.iter().zip(&two.gm_m) {
        assert_eq!(a.to_bits(), b.to_bits());
    }
    // The surface varies with the crest (the check above could fail).
    assert!((one.gz_m[3] - one.gz_m[2 * heels.len() + 3]).abs() > 1e-3);
}

/// In calm water the stepper's analytic Jacobian is exact, and its learned
/// secant correction and extrapolated predictor leave it on Newton's curve:
/// the two solvers agree to 1e-9 m over 0°..90° in 1° steps.
#[test]
fn krylov_stepper_matches_newton_in_calm_water() {
    let hull = wigley([60, 12, 6]);
    let load = Loading::from_volume(2600.0, Vec3::new(0.0, 0.0, 4.0)).unwrap();
    let heels: Vec<f64> = (0..=90).map(f64::from).collect();
    let newton = hull.gz_free_trim(&load, &heels, &y_axis()).unwrap();
    let krylov = hull
        .gz_free_trim_with(
            &load,
            &heels,
            &y_axis(),
            capsize_hydro::free_trim::BalanceSolver::Krylov,
        )
        .unwrap();
    for (p, q) in newton.points.iter().zip(&krylov.points) {
        assert!(p.balanced && q.balanced, "{}", p.heel_deg);
        assert!(
            (p.gz_m.unwrap() - q.gz_m.unwrap()).abs() < 1e-9,
            "{}",
            p.heel_deg
        );
        assert!((p.trim_deg.unwrap() - q.trim_deg.unwrap()).abs() < 1e-7);
    }
}
