//! The hull in a wave: one submerged state under a wave surface and the GZ
//! surface GZ(φ, x_c) (16 crest positions × 91 heels, each balanced in heave
//! and pitch) on a 250k-triangle Wigley hull.

use capsize::hydro::free_trim::Solver;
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
    let mut g = c.benchmark_group("wave_gz_surface_16x91");
    g.sample_size(10).measurement_time(Duration::from_secs(30));
    let hull = wigley_250k();
    let load = Loading::from_volume(0.45 * hull.volume(), Vec3::new(0.0, 0.0, 4.5)).unwrap();
    let wave = RegularWave::new(100.0, 5.0, 180.0).unwrap();
    let heels: Vec<f64> = (0..=90).map(|i| i as f64).collect();
    let crests: Vec<f64> = (0..16).map(|i| 100.0 * i as f64 / 16.0).collect();
    let o = Orientation {
        axis: Axis::Y,
        theta0: 0.0,
        psi: 0.0,
    };
    // The Krylov–Dargnies stepper: about 5 times fewer wave surfaces than
    // Newton's nested iteration, to the same curve.
    let opts = WaveOptions {
        solver: Solver::Krylov,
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
