//! Brute-force Monte Carlo in irregular beam seas: simulated ship-hours per
//! second for the escape equation ẍ + 0.1ẋ + x − x² = F(τ) (ζ = 0.05) in
//! a JONSWAP sea (Hs = 1.5 m, Tp = 10 s, γ = 3.3; φ_v = 0.8 rad, r = 1),
//! 200 components over the sea's default band, 40 RK4 steps per natural
//! period, from rest with 20 periods of transient, 64 realisations of 500
//! periods (exposure counted after the transient). The sea is mild enough
//! that no realisation capsizes (asserted), so every realisation runs its
//! whole length and the elements are the work done.
//!
//! The conversion to hours takes ω0 = 2π/10 s (a natural roll period of
//! 10 s): one natural period is 10 s of ship time. Criterion's elements are
//! simulated ship-seconds (transient included, the work done), so
//! elements/s ÷ 3600 is ship-hours per second; "one_core" runs in a
//! one-thread rayon pool.

use capsize::roll::Model;
use capsize::roll::seas::monte_carlo;
use capsize::roll::seas::{
    ForcingSpectrum, MonteCarloOptions, RealisationOptions, SeaSpectrum, SlopeCoefficient,
};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::f64::consts::TAU;
use std::hint::black_box;
use std::time::Duration;

const REALISATIONS: usize = 64;
const PERIODS: f64 = 500.0;
const TRANSIENT: f64 = 20.0;
const T_PHI_S: f64 = 10.0;

fn seas_mc(c: &mut Criterion) {
    let model = Model::escape(0.05, 0.0, 1.0).expect("valid model");
    let sea = SeaSpectrum::jonswap(1.5, 10.0, 3.3).expect("valid sea");
    let fs = ForcingSpectrum::from_sea(sea, TAU / T_PHI_S, 0.8, SlopeCoefficient::Constant(1.0))
        .expect("valid forcing");
    let band = fs.default_band().expect("band");
    let ro = RealisationOptions::new(200, band).expect("valid options");
    let mut opts = MonteCarloOptions::new(ro, REALISATIONS, PERIODS);
    opts.transient_periods = TRANSIENT;
    opts.omega0_rad_s = Some(TAU / T_PHI_S);
    let ship_seconds = (REALISATIONS as f64 * (PERIODS + TRANSIENT) * T_PHI_S) as u64;
    let mut group =
        c.benchmark_group("seas_mc_escape_200_components_40_steps (elements = ship-seconds)");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(8))
        .warm_up_time(Duration::from_secs(1));
    group.throughput(Throughput::Elements(ship_seconds));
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
        group.bench_function(name, |b| {
            b.iter(|| {
                let r = pool
                    .install(|| monte_carlo::run(&model, &fs, &opts, None, None))
                    .expect("runs");
                assert_eq!(r.capsize.count + r.transient_capsizes as u64, 0);
                black_box(r.variance.value)
            })
        });
    }
    group.finish();
}

criterion_group!(benches, seas_mc);
criterion_main!(benches);
