//! The hull in a wave: one submerged state under a wave surface and the GZ
//! surface GZ(φ, x_c) (16 crest positions × 91 heels, each balanced in heave
//! and pitch) on a 250k-triangle Wigley hull.
//!
//! `cargo bench --bench wave -- gz_surface`; `WAVE_BENCH_CRESTS=2` times a
//! surface of fewer crest positions (the time scales with their number).
//!
//! # Figures (issue #22)
//!
//! First round (2 cores shared with other builds, load average 8–10, so
//! the CPU time of the process is quoted, and the 2-core wall time as
//! CPU/2: the crest positions run in parallel and scale):
//!
//! | | before | after |
//! |---|---|---|
//! | one wave surface, fast kernel (`submerged_in_wave`, 1 thread) | 3.2 ms | 2.3–2.5 ms |
//! | wave surfaces per balanced heel, Krylov–Dargnies | 3.67 | 2.69 |
//! | wave surfaces per balanced heel, Newton | 6.71 | 6.71 |
//! | 3 crests × 91 heels, Krylov, CPU | 3.6 s | 2.0–2.3 s |
//! | 16 × 91, Krylov, on 2 idle cores (from CPU) | ≈ 9.5 s | ≈ 5.3–6.1 s |
//!
//! Second round (the same machine, load average 6–10; CPU times of the
//! process from /proc; before is main at 29580ed):
//!
//! | | before | after |
//! |---|---|---|
//! | one surface, kernel alone (`submerged_under`, 1 thread, CPU), interpolant M = 1856 | 2.2 ms | 2.0 ms |
//! | the same, [`SurfaceFit::Mean`] at its default M = 216 | – | 1.1–1.2 ms |
//! | wave surfaces per balanced heel over the 16 × 91 surface, Krylov | 3.46 | 2.6 |
//! | 16 × 91, Krylov, CPU, interpolant (M = 1856) | 11.8 s | 7.4–7.9 s |
//! | 16 × 91, Krylov, CPU, [`SurfaceFit::Mean`] (M = 216, the bench's) | – | 4.1–4.8 s |
//! | 16 × 91 on 2 idle cores (CPU/2) | ≈ 5.9 s | ≈ 2.1–2.4 s |
//! | 16 × 91 wall, 2 cores at load average 5 (`Mean`) | – | 7.3 s |
//! | this bench's wall time on the loaded machine (load 8–9) | – | 13.2 s |
//!
//! What changed: the mean-matched surface ([`SurfaceFit::Mean`]: nodes
//! scaled by tan(h)/h so that every strip has the sinusoid's mean
//! elevation; third order, fourth on smooth waterplanes) needs 216 panels
//! per wavelength here for the same 1e-6 of the volume as the
//! interpolant's 1856 (its actual error at the bench's plane: 4e-10 of the
//! volume and 1e-8 m in B, against the interpolant's 1.6e-7 and 3.7e-6 m),
//! so 5.8k strip pieces instead of 13k; a triangle within one strip is
//! decided by the strip's plane without building pieces; the
//! Krylov–Dargnies corrector has the exact trim Jacobian in a wave (the
//! wave slope's part from the cap's slope sums), so it converges
//! quadratically; and its predictor extrapolates from six heels at fine
//! steps: two surfaces per heel up to about 70° here, against three before
//! at the crest positions off the symmetric ones.
//!
//! After the second round the 2 s of the issue was not quite reached:
//! ≈ 2.1–2.4 s on 2 idle cores by the CPU time. What remained then: the
//! heels beyond about 70° took three surfaces; the first heel of each crest
//! position (Newton from level trim) 20–25; one surface about 1.1 ms.
//!
//! Third round (the machine shared with three other engineers' builds,
//! load average 7–9, so the CPU times are noisy by ±20%; surfaces counted
//! by a temporary counter in the kernel of the same code, deterministic;
//! CPU of the process from /proc/self/stat; before is main at 1313e4a,
//! the same default M = 216 of the mean-matched fit on both sides):
//!
//! | | before | after |
//! |---|---|---|
//! | wave surfaces, 16 × 91 (with the 16 GM states) | 3800 | 3345 |
//! | per balanced heel | 2.61 | 2.30 |
//! | first heel of a crest position | 20–25 (6–7 at the symmetric crests) | 4–5 |
//! | heels 60–70 / 70–80 / 80–86 / 86–90, per heel | 2.5 / 2.9 / 2.9 / 3.8 | 2.3 / 2.4 / 2.9 / 3.45 |
//! | one surface within the balance, 1 thread, CPU, best of 5 | 1.37 ms | 1.35 ms |
//! | 16 × 91, CPU, 2 threads, at load 7–9 | 7.7–9.5 s | 6.3 s |
//! | 16 × 91 on 2 idle cores, surfaces × 1.1–1.2 ms / 2 | ≈ 2.1–2.3 s | ≈ 1.85–2.0 s |
//!
//! What changed: each crest position's first heel starts from the calm
//! water's balance at that heel (cheap: calm surfaces) and goes straight
//! to the Krylov–Dargnies corrector with the exact Jacobian in the wave,
//! instead of Newton from level trim with a float at every trim, and the
//! fallback's balanced state is kept, not recomputed; the corrector's
//! Jacobian gains the heel's column (the slope sums with w_η), so every
//! balanced heel carries its exact tangent (dτ/dη, dc/dη), and the
//! predictor is the Hermite polynomial through the last three heels with
//! their tangents (its error 0.05·f⁽⁶⁾·Δη⁶ against the quintic Lagrange's
//! f⁽⁶⁾·Δη⁶): heels 60–80 mostly take two surfaces; the kernel's
//! sub-block boxes are kept apart from their moments (fewer cache lines
//! read where a block is crossed). The results are the same to the
//! balance's tolerance (GZ within 2e-11 m of before's) and bit for bit
//! on one and two threads.
//!
//! Measured on 2 idle cores (load average 0.1, main at 75cfc51,
//! `cargo bench --bench wave -- gz_surface`, 10 samples of 2 iterations):
//! **16 × 91 in 2.26 s** [2.20, 2.32], 104 s of user time over the 54 s
//! run (1.92 cores busy). The 2 s is not met, by 13%: the idle
//! CPU per surface is higher than the loaded machine's estimate above
//! suggested (≈ 1.3 ms, not 1.1–1.2 ms).
//!
//! What remains: beyond about 77° the trim turns ever faster
//! toward 90° (τ from 0.15 rad at 77° to 1.24 at 90° here), its high
//! derivatives grow, and even the Hermite predictor errs by more than one
//! quadratic step can take to the balance's tolerances (1e-13 of the
//! volume, 1e-10 m): those heels take three surfaces, 86–90° three or
//! four. One surface is memory-bound: the triangles of the crossed
//! sub-blocks (about 11k of 72 bytes, 4k of them crossed) are the hot
//! loads; a third level of boxes (4 triangles) would read fewer of them.
//!
//! Fourth round (h-wave2s; the machine shared with other builds at load
//! average 7–9, where the CPU time of the process does not resolve the
//! change: before (main at 0ec9a6f) and after, interleaved, 2.9–3.0 ms of
//! CPU a surface both; so the kernel's instructions and its simulated
//! cache misses are counted by callgrind over the wave kernel alone,
//! 1 crest × 91 heels, 190 surfaces, deterministic):
//!
//! | | before | after |
//! |---|---|---|
//! | instructions a surface | 9.26 M | 7.64 M (−17.5%) |
//! | last-level misses a surface, a 1 MB cache | 27.5 k | 25.7 k (−6.5%) |
//! | wave surfaces, 16 × 91 | 3345 | 3345 |
//! | one surface, 1 thread, CPU, load 7, three planes (after: before the smaller moments) | 2.28 / 2.44 / 1.88 ms | 1.96 / 2.06 / 1.80 ms |
//!
//! What changed: leaves of 4 triangles under the sub-blocks (the
//! triangles visited one by one fall by about a half; a leaf below the
//! surface from its moments); the surface's range over a box's strips from
//! a sparse table of the nodes' (min, max) (the fold over the strips was a
//! fifth of the instructions with the leaves); a strip piece on one side of
//! its plane decided without a copy, a cut one clipped to its wet part only;
//! one norm per piece for its area; the blocks' moments only the part the
//! contraction with n·n sees (256 bytes, not 328). GZ within 2.4e-13 m of
//! before's. Whether the idle 2 cores reach 2 s is to be measured there:
//! the fewer instructions count most where the band of opened triangles
//! stays in the cache; on the loaded machine the misses dominate.
//!
//! Fifth round (session 16; the machine at load average 1.8–2.0 from its
//! own background, both builds of the same binary: the bounded steps
//! switched off for "before" by a temporary flag):
//!
//! | | before | after |
//! |---|---|---|
//! | wave surfaces, 1 crest (x_c = 25 m) × 91 heels | 213 | 134 |
//! | the same at x_c = 0 / 62.5 m | 190 / 212 | 117 / 141 |
//! | 16 × 91 on 2 cores, criterion | 3.00 s [2.93, 3.06], 3.15 s | **1.70 s** [1.68, 1.72], 1.80 s [1.76, 1.85] |
//!
//! What changed: the GZ surface keeps GZ alone, so its Krylov–Dargnies
//! corrector may end a heel on a Newton step whose Taylor remainder
//! ½·K·|Δ|² is bounded below the balance's tolerances, without the
//! surface that verified it (`Hull::gz_in_wave_with`, the
//! `bounded_steps` of `free_trim::balance`): V and B are carried to the
//! step's end to first order. K is each residual's curvature, the larger
//! of two estimates times 10: over the last two surfaces, and along the
//! last verified step within 11.5° of heel (the direction in which the
//! predictor errs; the heel's path alone underestimates it about
//! fivefold). Most heels below about 75° now take one surface; the
//! heels beyond take two or three, as the predictor errs there by 1e-4
//! to 1 m, and every 11.5° one heel is verified to refresh the curvature.
//! The test `bounded_steps_end_balanced` evaluates a fresh surface at
//! every reported plane: V and l_e within the tolerances there, and GZ
//! within 1e-11 m of the reported one.

use capsize::hydro::free_trim::BalanceSolver;
use capsize::hydro::math::Vec3;
use capsize::hydro::wave::{RegularWave, SurfaceFit, WaveOptions};
use capsize::hydro::{Axis, Hull, Loading, Orientation, Waterplane, builtin};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;

fn wigley_250k() -> Hull {
    Hull::from_mesh(builtin::wigley(100.0, 10.0, 6.25, 10.0, 500, 100, 25).unwrap()).unwrap()
}

fn one_surface(c: &mut Criterion) {
    let mut g = c.benchmark_group("wave_one_surface");
    g.sample_size(10).measurement_time(Duration::from_secs(3));
    let hull = wigley_250k();
    let plane = Waterplane::from_draft_heel_trim(5.3, 12.0, 0.4).unwrap();
    let wave = RegularWave::new(100.0, 5.0, 180.0).unwrap();
    g.throughput(Throughput::Elements(hull.triangle_count() as u64));
    for (name, fit) in [("nodes", SurfaceFit::Nodes), ("mean", SurfaceFit::Mean)] {
        let opts = WaveOptions {
            fit,
            ..Default::default()
        };
        g.bench_function(
            format!("wigley_250k_tris_{}_{name}", hull.triangle_count()),
            |b| b.iter(|| black_box(hull.submerged_in_wave(&plane, &wave, 10.0, &opts).unwrap())),
        );
    }
    g.finish();
}

fn gz_surface(c: &mut Criterion) {
    let n: usize = std::env::var("WAVE_BENCH_CRESTS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(16);
    let mut g = c.benchmark_group(format!("wave_gz_surface_{n}x91"));
    g.sample_size(10).measurement_time(Duration::from_secs(30));
    let hull = wigley_250k();
    let load = Loading::from_volume(0.45 * hull.volume(), Vec3::new(0.0, 0.0, 4.5)).unwrap();
    let wave = RegularWave::new(100.0, 5.0, 180.0).unwrap();
    let heels: Vec<f64> = (0..=90).map(|i| i as f64).collect();
    let crests: Vec<f64> = (0..n).map(|i| 100.0 * i as f64 / n as f64).collect();
    let o = Orientation {
        axis: Axis::Y,
        theta0: 0.0,
        psi: 0.0,
    };
    // The Krylov–Dargnies stepper (about 1.4 wave surfaces per heel with
    // the exact Jacobian and the bounded steps, against Newton's 6.7, to
    // the same curve) on the
    // default, mean-matched surface (its default M: 216 panels per
    // wavelength here, against the interpolant's 1856, both within 1e-6 of
    // the volume); `WAVE_BENCH_FIT=nodes` times the interpolant.
    let fit = match std::env::var("WAVE_BENCH_FIT").as_deref() {
        Ok("nodes") => SurfaceFit::Nodes,
        _ => SurfaceFit::default(),
    };
    let opts = WaveOptions {
        solver: BalanceSolver::Krylov,
        fit,
        ..Default::default()
    };
    g.throughput(Throughput::Elements((heels.len() * crests.len()) as u64));
    g.bench_function(format!("wigley_250k_tris_{}", hull.triangle_count()), |b| {
        b.iter(|| {
            black_box(
                hull.gz_surface(&load, &heels, &crests, &o, &wave, &opts)
                    .unwrap(),
            )
        })
    });
    g.finish();
}

criterion_group!(benches, one_surface, gz_surface);
criterion_main!(benches);
