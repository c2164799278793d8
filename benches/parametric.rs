//! The Ince–Strutt chart of a ship's own GM variation, 101 × 101 in
//! (T_e, H): a synthetic surface GZ = (GM0 + ΔGM·cos(2π·x_c/λ))·sin φ·(1 − (φ/φ_v)²)
//! with ΔGM = 0.05·H (GM0 = 1.5 m, φ_v = 70°, 1° heels, 16 crest
//! positions), a ship of Δ = 10 000 t, k_xx = 8 m, ζ = 0.03 at GM0;
//! T_e from 0.3 to 1.5 natural roll periods (Ω_e from 3.3 to 0.67), H from
//! 0 to 10 m; the monodromy at rtol 1e-12. Each of the 101 surfaces is
//! built from its closure inside the timing. Target: under 5 s on 2 cores.

use capsize::roll::parametric::chart::{RollParticulars, gm_chart};
use capsize::roll::parametric::mathieu::tight_tolerances;
use capsize::roll::parametric::varying::synthetic_surface;
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;

fn grid(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
        .collect()
}

fn chart(c: &mut Criterion) {
    let (w, gm0, inertia): (f64, f64, f64) = (1.0e7 * 9.80665, 1.5, 1.0e7 * 64.0);
    let ship = RollParticulars {
        weight_n: w,
        inertia_kgm2: inertia,
        damping_nms: 2.0 * 0.03 * (w * gm0 * inertia).sqrt(),
    };
    let t_roll = std::f64::consts::TAU / (w * gm0 / inertia).sqrt();
    let te = grid(0.3 * t_roll, 1.5 * t_roll, 101);
    let hs = grid(0.0, 10.0, 101);
    let tol = tight_tolerances();
    let surface = |h: f64| synthetic_surface(gm0, 0.05 * h, 70.0, 150.0, 1.0, 16);
    let mut g = c.benchmark_group("parametric");
    g.sample_size(10)
        .measurement_time(Duration::from_secs(10))
        .warm_up_time(Duration::from_secs(1));
    g.throughput(Throughput::Elements(101 * 101));
    g.bench_function("ince_strutt_chart_101x101_te_h", |b| {
        b.iter(|| black_box(gm_chart(&ship, &te, &hs, surface, &tol).expect("chart")))
    });
    g.finish();
}

criterion_group!(benches, chart);
criterion_main!(benches);
