//! The hull in a wave: one submerged state under a wave surface and the GZ
//! surface GZ(φ, x_c) (16 crest positions × 91 heels, each balanced in heave
//! and pitch) on a 250k-triangle Wigley hull.
//!
//! `cargo bench --bench wave -- gz_surface`; `WAVE_BENCH_CRESTS=2` times a
//! surface of fewer crest positions (the time scales with their number).
//!
//! # Figures (issue #22; 2 cores shared with other builds, load average
//! 8–10, so the CPU time of the process is quoted, and the 2-core wall
//! time as CPU/2: the crest positions run in parallel and scale)
//!
//! | | before | after |
//! |---|---|---|
//! | one wave surface, fast kernel (`submerged_under`, 1 thread) | 3.2 ms | 2.3–2.5 ms |
//! | wave surfaces per balanced heel, Krylov–Dargnies | 3.67 | 2.69 |
//! | wave surfaces per balanced heel, Newton | 6.71 | 6.71 |
//! | 3 crests × 91 heels, Krylov, CPU | 3.6 s | 2.0–2.3 s |
//! | 16 × 91, Krylov, on 2 idle cores (from CPU) | ≈ 9.5 s | ≈ 5.3–6.1 s |
//!
//! At 250k triangles a surface clips about 2.7k triangles into 13k strip
//! pieces (M = 1656 panels per 100 m wave, 6 cm strips against 20 cm
//! triangles) and takes about 1100 of the 1961 blocks of 128 whole from
//! their moments; before, the 262 crossed blocks opened 33.5k triangles,
//! now only their 16-triangle sub-blocks that the surface may cross.
//! What remains is mostly the crossed triangles' strip pieces (split,
//! clip, cap segment): the 2 s of the issue is not reached.

use capsize::hydro::free_trim::BalanceSolver;
use capsize::hydro::math::Vec3;
use capsize::hydro::wave::{RegularWave, WaveOptions};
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
    let opts = WaveOptions::default();
    g.throughput(Throughput::Elements(hull.triangle_count() as u64));
    g.bench_function(format!("wigley_250k_tris_{}", hull.triangle_count()), |b| {
        b.iter(|| black_box(hull.submerged_in_wave(&plane, &wave, 10.0, &opts).unwrap()))
    });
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
    // The Krylov–Dargnies stepper: 2.7 wave surfaces per heel against
    // Newton's 6.7, to the same curve.
    let opts = WaveOptions {
        solver: BalanceSolver::Krylov,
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
