//! The random-Melnikov flux as a screening map (issue 21): a 41 × 41 grid
//! over (Hs, Tp) of JONSWAP seas (γ = 3.3, Hs 0.5–10.5 m, Tp 6–22 s) on the
//! 120 m trial ship (`benches/common/trial_ship.rs`: its tabulated GZ,
//! ω0 ≈ 0.25 rad/s, φ_v = 60.7°; r = 1). Timed from the model: the
//! separatrix and its Melnikov transfer function (`RandomMelnikov::new`),
//! |H|² tabulated once on the band that holds every cell's default band,
//! then one quadrature of S_F·|H|² per cell (`RandomMelnikov::flux_map`).
//! Elements are map cells; the target is the whole map in under 1 s.
//!
//! JONSWAP scales as S(ω; Hs, Tp) = Hs²·S(ω; 1, Tp), so the cells'
//! spectra are built once per Tp at Hs = 1 (inside the timed region) and
//! scaled by Hs².

use capsize::roll::Model;
use capsize::roll::seas::flux::RandomMelnikov;
use capsize::roll::seas::{ForcingSpectrum, SeaSpectrum, SlopeCoefficient};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;

#[path = "common/trial_ship.rs"]
mod trial_ship;

const N: usize = 41;

/// The map: the rate per hour of every cell, row-major in (Hs, Tp).
fn flux_map(model: &Model, omega0: f64, phi_v: f64, hs: &[f64], tp: &[f64]) -> Vec<f64> {
    let unit: Vec<ForcingSpectrum> = tp
        .iter()
        .map(|&t| {
            let sea = SeaSpectrum::jonswap(1.0, t, 3.3).expect("valid sea");
            ForcingSpectrum::from_sea(sea, omega0, phi_v, SlopeCoefficient::Constant(1.0))
                .expect("valid forcing")
        })
        .collect();
    let band = unit.iter().fold((f64::INFINITY, 0.0f64), |b, f| {
        let (lo, hi) = f.default_band().expect("band");
        (b.0.min(lo), b.1.max(hi))
    });
    let m = RandomMelnikov::new(model).expect("separatrix");
    let table = m.table(band, 64).expect("table");
    let map = m
        .flux_map(&table, hs, tp, |h, t, om| {
            let j = tp.iter().position(|&x| x == t).expect("a grid Tp");
            h * h * unit[j].density(om)
        })
        .expect("map");
    map.cells
        .iter()
        .map(|c| c.rate_per_hour(omega0).expect("rate"))
        .collect()
}

fn seas_flux(c: &mut Criterion) {
    let (model, omega0, phi_v) = trial_ship::trial_ship();
    let hs: Vec<f64> = (0..N)
        .map(|i| 0.5 + 10.0 * i as f64 / (N - 1) as f64)
        .collect();
    let tp: Vec<f64> = (0..N)
        .map(|j| 6.0 + 16.0 * j as f64 / (N - 1) as f64)
        .collect();
    let rates = flux_map(&model, omega0, phi_v, &hs, &tp);
    // A screening map must rise with Hs at every Tp.
    for j in 0..N {
        for i in 1..N {
            assert!(
                rates[i * N + j] >= rates[(i - 1) * N + j],
                "cell ({i}, {j})"
            );
        }
    }
    let mut g = c.benchmark_group("seas_flux_map_41x41 (elements = cells)");
    g.sample_size(10)
        .measurement_time(Duration::from_secs(5))
        .throughput(Throughput::Elements((N * N) as u64));
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("pool");
        let name = if threads == 1 {
            "one_core"
        } else {
            "two_cores"
        };
        g.bench_function(name, |b| {
            b.iter(|| pool.install(|| black_box(flux_map(&model, omega0, phi_v, &hs, &tp))))
        });
    }
    g.finish();
}

criterion_group!(benches, seas_flux);
criterion_main!(benches);
