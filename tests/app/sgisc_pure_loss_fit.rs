//! The wave surface of pure loss Level 2: the mean-matched fit at
//! [`level2::PANELS_PER_WAVELENGTH`] = 32 panels per wavelength against the
//! interpolant at 128 (Level 2's surface before), both against a fine
//! reference at M = 2048, on the values the criteria use: the in-wave GZ
//! at the table's heels and the heels where GZ reaches a lever (φ_s, and
//! φ_v for a zero lever), over short, middle and long wave cases and
//! several crest positions. The reference is checked in turn: the two fits
//! agree at M = 2048 far closer than either coarse surface errs.

use capsize::sgisc::pure_loss::level2;
use capsize::sgisc::wave_cases::wave_cases;
use capsize_hydro::math::Vec3;
use capsize_hydro::wave::{RegularWave, SurfaceFit, WaveOptions};
use capsize_hydro::{Axis, Hull, Loading, Orientation, builtin};
use rayon::prelude::*;

/// GZ (m) at 0, 2.5, …, 40° with the crest at `x_c`, for `fit` at `m`.
fn curve(
    hull: &Hull,
    load: &Loading,
    wave: &RegularWave,
    x_c: f64,
    fit: SurfaceFit,
    m: usize,
) -> Vec<f64> {
    let heels: Vec<f64> = (0..=16).map(|k| 2.5 * k as f64).collect();
    let o = Orientation {
        axis: Axis::Y,
        theta0: 0.0,
        psi: 0.0,
    };
    let opts = WaveOptions {
        panels_per_wavelength: Some(m),
        fit,
        ..level2::wave_options()
    };
    let c = hull.gz_in_wave(load, &heels, &o, wave, x_c, &opts).unwrap();
    assert!(c.points.iter().all(|p| p.balanced));
    c.points.iter().map(|p| p.gz_m.unwrap()).collect()
}

/// The first heel (deg) where the table `g` (every 2.5°) reaches `lever`
/// from below, by linear interpolation (the same rule on every surface, so
/// the differences between surfaces are the surfaces').
fn reach(g: &[f64], lever: f64) -> Option<f64> {
    let k = g.iter().position(|&v| v >= lever)?;
    (k > 0).then(|| 2.5 * (k as f64 - 1.0 + (lever - g[k - 1]) / (g[k] - g[k - 1])))
}

/// The first heel (deg) where `g` falls through zero after being positive.
fn vanish(g: &[f64]) -> Option<f64> {
    let p = g.iter().position(|&v| v > 0.0)?;
    let k = (p..g.len()).find(|&k| g[k] <= 0.0)?;
    Some(2.5 * (k as f64 - 1.0 + g[k - 1] / (g[k - 1] - g[k])))
}

#[test]
fn mean_fit_at_32_is_more_accurate_than_the_interpolant_at_128() {
    assert_eq!(level2::PANELS_PER_WAVELENGTH, 32);
    assert_eq!(level2::wave_options().fit, SurfaceFit::Mean);
    // The Wigley hull at about T = 6 m (∇ = 2389 m³): D = 10 m with G at
    // 4.2 m (GM ≈ 0.9 m, GZ rising to 40°), and D = 7.5 m with G at
    // 5.05 m (GM ≈ 0.05 m, φ_v ≈ 41° in calm water, within 40° on crests).
    let wigley = |d: f64| {
        Hull::from_mesh(builtin::wigley(100.0, 10.0, 6.25, d, 120, 24, 8).unwrap()).unwrap()
    };
    let ships = [
        (
            wigley(10.0),
            Loading::from_volume(2389.0, Vec3::new(0.0, 0.0, 4.2)).unwrap(),
        ),
        (
            wigley(7.5),
            Loading::from_volume(2389.0, Vec3::new(0.0, 0.0, 5.05)).unwrap(),
        ),
    ];
    let cases = wave_cases();
    // Short, middle and long waves of the table (cases 2, 5, 7, 9).
    let picked = [1usize, 4, 6, 8];
    let mut jobs = vec![];
    for l in 0..ships.len() {
        for &i in &picked {
            for j in [0usize, 3, 5, 8] {
                jobs.push((l, i, j));
            }
        }
    }
    // Per job: (GZ errors of mean 32, nodes 128, nodes 2048 against mean
    // 2048), and the roots' errors.
    let out: Vec<([f64; 3], Vec<[f64; 3]>, bool)> = jobs
        .par_iter()
        .map(|&(l, i, j)| {
            let c = &cases[i];
            let wave = RegularWave::new(c.length_m, c.height_m, 0.0).unwrap();
            let x_c = c.length_m * j as f64 / 10.0;
            let run = |fit, m| curve(&ships[l].0, &ships[l].1, &wave, x_c, fit, m);
            let reference = run(SurfaceFit::Mean, 2048);
            let others = [
                run(SurfaceFit::Mean, 32),
                run(SurfaceFit::Nodes, 128),
                run(SurfaceFit::Nodes, 2048),
            ];
            let gz_err = others.clone().map(|g| {
                g.iter()
                    .zip(&reference)
                    .map(|(a, b)| (a - b).abs())
                    .fold(0.0, f64::max)
            });
            let mut roots = vec![];
            // A root every surface has (one a coarse surface misses, the
            // lever grazing the curve's top, is not an error in heel).
            let mut push = |f: &dyn Fn(&[f64]) -> Option<f64>| {
                if let (Some(r), [Some(a), Some(b), Some(c)]) =
                    (f(&reference), others.clone().map(|g| f(&g)))
                {
                    roots.push([a, b, c].map(|v| (v - r).abs()));
                }
            };
            for lever in [0.02, 0.05, 0.1, 0.2] {
                push(&|g| reach(g, lever));
            }
            push(&vanish);
            (gz_err, roots, vanish(&reference).is_some())
        })
        .collect();
    let mut gz = [0.0f64; 3];
    let mut root = [0.0f64; 3];
    let mut roots = 0;
    let mut vanishing = 0;
    for ((l, i, j), (e, r, v)) in jobs.iter().zip(&out) {
        for k in 0..3 {
            gz[k] = gz[k].max(e[k]);
        }
        for x in r {
            for k in 0..3 {
                root[k] = root[k].max(x[k]);
            }
        }
        roots += r.len();
        vanishing += usize::from(*v);
        eprintln!(
            "ship {l}, case {}, crest {j}: GZ errors mean32 {:.2e}, nodes128 {:.2e}, nodes2048 {:.2e} m",
            i + 1,
            e[0],
            e[1],
            e[2]
        );
    }
    eprintln!(
        "max GZ error (m): mean 32 {:.3e}, nodes 128 {:.3e}, nodes 2048 {:.3e}; max root error (deg, {roots} roots, {vanishing} of them φ_v): {:.3e}, {:.3e}, {:.3e}",
        gz[0], gz[1], gz[2], root[0], root[1], root[2]
    );
    assert!(
        vanishing >= 8 && roots >= 2 * jobs.len(),
        "{roots} roots, {vanishing} φ_v"
    );
    // The coarse surfaces err measurably, and the reference is settled: the
    // interpolant at 2048 agrees with it far closer.
    assert!(gz[1] > 1e-6, "{gz:?}");
    assert!(gz[2] < 0.1 * gz[0].min(gz[1]), "{gz:?}");
    assert!(root[2] < 0.1 * root[0].min(root[1]), "{root:?}");
    // The mean-matched 32 is at least as accurate as the interpolant at
    // 128, on GZ and on the heels the criteria take from it.
    assert!(
        gz[0] <= gz[1],
        "GZ: mean 32 {} vs nodes 128 {}",
        gz[0],
        gz[1]
    );
    assert!(
        root[0] <= root[1],
        "roots: mean 32 {} vs nodes 128 {}",
        root[0],
        root[1]
    );
}
