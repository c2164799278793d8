//! Capsize thresholds: a 200-point Melnikov curve (separatrix included) of
//! the seventh-order model, 200-point one-harmonic loci (the paper's
//! x0-parametrised fold and symmetry-breaking loci, and the continuation
//! wedge with N = 1), and a 21-point shooting wedge of the escape equation.
//! Targets: Melnikov < 10 ms, hb1 wedge < 50 ms, shooting < 10 s.

use capsize::roll::Model;
use capsize::roll::melnikov::Melnikov;
use capsize::roll::one_harmonic::OneHarmonic;
use capsize::roll::wedge::{LociOptions, Method, wedge};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;

fn grid(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
        .collect()
}

fn loci(c: &mut Criterion) {
    let seventh = Model::seventh_order(1.5, 1.0, 0.05, 0.0, 1.0).expect("model");
    let escape = Model::escape(0.05, 0.0, 1.0).expect("model");
    let omegas = grid(0.3, 2.0, 200);
    let mut g = c.benchmark_group("loci");
    g.sample_size(10)
        .measurement_time(Duration::from_secs(3))
        .warm_up_time(Duration::from_secs(1));
    g.throughput(Throughput::Elements(200));
    g.bench_function("melnikov_curve_200", |b| {
        b.iter(|| {
            let m = Melnikov::new(&seventh).expect("separatrix");
            black_box(m.curve(&omegas, 0.8).expect("curve"))
        })
    });
    g.bench_function("one_harmonic_fold_and_symmetry_breaking_200", |b| {
        b.iter(|| {
            let oh = OneHarmonic::new(&seventh).expect("symmetric");
            let f = oh.fold_locus(0.99, 200).expect("fold");
            let s = oh.symmetry_breaking_locus(0.99, 200, 0.3, 2.0).expect("sb");
            black_box((f, s))
        })
    });
    let opts = LociOptions {
        f_max: 0.4,
        ..LociOptions::default()
    };
    let w200 = grid(0.5, 1.2, 200);
    g.bench_function("hb1_wedge_continuation_200", |b| {
        b.iter(|| {
            black_box(wedge(&escape, Method::HarmonicBalance(1), &w200, &opts).expect("wedge"))
        })
    });
    g.finish();
    let mut g = c.benchmark_group("loci_shooting");
    g.sample_size(10)
        .measurement_time(Duration::from_secs(10))
        .warm_up_time(Duration::from_secs(1));
    g.throughput(Throughput::Elements(21));
    let w21 = grid(0.5, 1.2, 21);
    g.bench_function("shooting_wedge_21", |b| {
        b.iter(|| black_box(wedge(&escape, Method::Shooting, &w21, &opts).expect("wedge")))
    });
    g.finish();
}

criterion_group!(benches, loci);
criterion_main!(benches);
