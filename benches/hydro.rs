//! Hydrostatics throughput: one waterplane on 250k- and 1M-triangle Wigley
//! hulls (triangles per second), and a 91-point fixed-trim GZ curve.

use capsize::hydro::free_trim::BalanceSolver;
use capsize::hydro::math::Vec3;
use capsize::hydro::{Axis, Hull, Loading, Orientation, Waterplane, builtin};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;

fn wigley(nx: usize, nz_below: usize, nz_above: usize) -> Hull {
    Hull::from_mesh(builtin::wigley(100.0, 10.0, 6.25, 10.0, nx, nz_below, nz_above).unwrap())
        .unwrap()
}

fn waterplane(c: &mut Criterion) {
    let mut g = c.benchmark_group("hydrostatics_one_waterplane");
    g.sample_size(10).measurement_time(Duration::from_secs(3));
    for (name, hull) in [
        ("250k", wigley(500, 100, 25)),
        ("1M", wigley(1000, 200, 50)),
    ] {
        let plane = Waterplane::from_draft_heel_trim(5.3, 12.0, 0.4).unwrap();
        g.throughput(Throughput::Elements(hull.triangle_count() as u64));
        g.bench_function(
            format!("wigley_{name}_tris_{}", hull.triangle_count()),
            |b| b.iter(|| black_box(hull.submerged(black_box(&plane)))),
        );
    }
    g.finish();
}

fn gz_curve(c: &mut Criterion) {
    let mut g = c.benchmark_group("gz_fixed_trim_91_points");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    let hull = wigley(500, 100, 25);
    let load = Loading::from_volume(0.45 * hull.volume(), Vec3::new(0.0, 0.0, 4.5)).unwrap();
    let heels: Vec<f64> = (0..=90).map(|i| i as f64).collect();
    g.throughput(Throughput::Elements(heels.len() as u64));
    g.bench_function(format!("wigley_250k_tris_{}", hull.triangle_count()), |b| {
        b.iter(|| black_box(hull.gz_fixed_trim(&load, &heels, 0.0).unwrap()))
    });
    g.finish();
}

fn free_trim(c: &mut Criterion) {
    let mut g = c.benchmark_group("gz_free_trim_91_points");
    g.sample_size(10).measurement_time(Duration::from_secs(10));
    let hull = wigley(500, 100, 25);
    // Forward G: the Wigley hull trims by the bow and re-balances at every heel.
    let load = Loading::from_volume(0.45 * hull.volume(), Vec3::new(1.0, 0.0, 4.5)).unwrap();
    let theta0 = hull
        .equilibrium(&load, 1.025)
        .unwrap()
        .trim_deg
        .to_radians();
    let heels: Vec<f64> = (0..=90).map(|i| i as f64).collect();
    g.throughput(Throughput::Elements(heels.len() as u64));
    for axis in [Axis::Z] {
        let o = Orientation {
            axis,
            theta0,
            psi: 0.0,
        };
        for solver in [BalanceSolver::Newton, BalanceSolver::Krylov] {
            g.bench_function(format!("{axis:?}_wigley_250k_{solver:?}"), |b| {
                b.iter(|| black_box(hull.gz_free_trim_with(&load, &heels, &o, solver).unwrap()))
            });
        }
    }
    g.finish();
}

criterion_group!(benches, waterplane, gz_curve, free_trim);
criterion_main!(benches);
