//! Adaptive (DOPRI5, rtol 1e-8, atol 1e-10) safe-basin cells per second on
//! one thread, escape equation (ζ = 0.05, F = 0.08, Ω = 0.85), 16 forcing
//! cycles from each cell of an N × N grid over x ∈ [−0.8, 1.1],
//! ẋ ∈ [−0.8, 0.8] (cell k: x index k / N, ẋ index k % N), capsize outside
//! (−1.5, 1.5): the scalar per-point integrator ([`adaptive_outcome`])
//! against the batch ([`AdaptiveBatch`]) in 4, 8 and 16 lanes, which gives the
//! same outcomes bit for bit. N = 41 and N = 201; the numba peer of the
//! latter is `benches/adaptive_basin_numba.py`.
//!
//! `CAPSIZE_CLASSES=PATH` writes the 201² classes (u8 per cell: 0 safe,
//! 1 capsized to x > 0, 2 to x < 0) for an element-wise comparison with the
//! peer's `--classes`.

use capsize::roll::Model;
use capsize::roll::basin::adaptive_outcome;
use capsize::roll::batch::adaptive::AdaptiveBatch;
use capsize::roll::integrate::Tolerances;
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;

const CYCLES: u32 = 16;
const BOUNDS: (f64, f64) = (-1.5, 1.5);

fn cells(n: usize) -> Vec<[f64; 2]> {
    (0..n * n)
        .map(|k| {
            let (i, j) = (k / n, k % n);
            [
                -0.8 + 1.9 * (i as f64 + 0.5) / n as f64,
                -0.8 + 1.6 * (j as f64 + 0.5) / n as f64,
            ]
        })
        .collect()
}

/// The class code of every cell by the 8-lane batch.
fn classes(batch: &AdaptiveBatch, pts: &[[f64; 2]]) -> Vec<u8> {
    let mut out = vec![0u8; pts.len()];
    batch.run::<8>(
        pts.len(),
        CYCLES,
        |k| pts[k],
        |k, r| out[k] = r.expect("integrates").class as u8,
    );
    out
}

fn lanes<const L: usize>(batch: &AdaptiveBatch, pts: &[[f64; 2]]) -> usize {
    let mut safe = 0usize;
    batch.run::<L>(
        pts.len(),
        CYCLES,
        |k| pts[k],
        |_, r| safe += usize::from(!r.expect("integrates").class.is_capsized()),
    );
    safe
}

fn group(c: &mut Criterion, n: usize) {
    let model = Model::escape(0.05, 0.08, 0.85).expect("valid model");
    let tol = Tolerances::new(1e-8, 1e-10).expect("valid tolerances");
    let pts = cells(n);
    let batch = AdaptiveBatch::new(&model, BOUNDS, tol).expect("valid batch");
    let cls = classes(&batch, &pts);
    let safe = cls.iter().filter(|&&c| c == 0).count();
    println!(
        "adaptive basin {n}x{n}x{CYCLES}: safe cells {safe} of {}",
        pts.len()
    );
    if n == 201
        && let Ok(path) = std::env::var("CAPSIZE_CLASSES")
    {
        std::fs::write(&path, &cls).expect("classes written");
    }
    let mut g = c.benchmark_group(format!("adaptive_basin_{n}x{n}x{CYCLES}"));
    g.throughput(Throughput::Elements(pts.len() as u64));
    g.sample_size(10).measurement_time(Duration::from_secs(10));
    g.bench_function("scalar", |b| {
        b.iter(|| {
            let safe = pts
                .iter()
                .filter(|&&y| {
                    !adaptive_outcome(&model, y, CYCLES, BOUNDS, &tol)
                        .expect("integrates")
                        .class
                        .is_capsized()
                })
                .count();
            black_box(safe)
        })
    });
    g.bench_function("lanes4", |b| b.iter(|| black_box(lanes::<4>(&batch, &pts))));
    g.bench_function("lanes8", |b| b.iter(|| black_box(lanes::<8>(&batch, &pts))));
    g.bench_function("lanes16", |b| {
        b.iter(|| black_box(lanes::<16>(&batch, &pts)))
    });
    g.finish();
}

fn adaptive_basin(c: &mut Criterion) {
    group(c, 41);
    group(c, 201);
}

criterion_group!(benches, adaptive_basin);
criterion_main!(benches);
