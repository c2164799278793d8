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
//!
//! Each case runs with both syntheses of the excitation: `fft` (one
//! inverse real FFT record per realisation on the half-step grid,
//! frequencies rounded to the record's grid;
//! `capsize_roll::seas::synthesis`) and `phasors` (200 rotating phasors
//! summed per half step, the exact reference and the library's default).
//!
//! **Reading it**: ship-hours/s = criterion's elements/s ÷ 3600 (e.g.
//! 7.2 Melem/s is 2000 ship-h/s); "per core" is the `one_core` figure
//! (the `two_cores` one over two). The target is 2000 ship-h/s per
//! core for both cases (met with the FFT records, not with the phasors). Its peer,
//! `benches/seas_mc_numba.py`, runs the same cases, method and statistics
//! and prints ship-h/s per core directly; compare the two in one session,
//! interleaved (criterion, numba, criterion), with the load average beside
//! each figure: the machine's load moves them more than most changes do.
//!
//! **The 120 m ship**: the trial ship of `benches/common/trial_ship.rs`
//! (its tabulated GZ as the roll crate's restoring: the root's `Ship` would
//! rebuild the hull in the bench; ω0 ≈ 0.25 rad/s, T_φ ≈ 25 s, ζ = 0.05);
//! JONSWAP Hs = 2 m, Tp = 12 s, γ = 3.3, r = 1; the same 200 components,
//! 40 steps per natural period,
//! 20 + 500 periods and 64 realisations (no capsize, asserted).
//!
//! # Figures (session 16, one core, load average 1.2–1.5, the numba peer
//! run right after in the same session; ship-h/s per core)
//!
//! | case | ours | numba | ratio |
//! |---|---|---|---|
//! | escape, FFT | 2322 (8.36 Melem/s) | 727 | 3.2× |
//! | ship120, FFT | 2885 (10.39 Melem/s) | 1732 | 1.7× |
//! | escape, phasors | 223 | 106 | 2.1× |
//! | ship120, phasors | 509 | 261 | 2.0× |
//!
//! Escape FFT was 1707 ship-h/s at the session's start. What changed: the
//! lanes' statistics run unmasked over every step (a lane's transient
//! wiped at its end, so the sums are bitwise the masked ones) and take
//! their maxima by `f64::max`: the per-lane select had compiled to masked
//! stores (`vmaskmovpd`) whose values the next step's vector loads could
//! not forward; the polynomial restoring is straight-line Horner from its
//! top coefficient; linear damping skips its zero terms. The kernel is now
//! about half the time and the FFT records about 35%.

use capsize::roll::Model;
use capsize::roll::seas::monte_carlo;
use capsize::roll::seas::{
    ForcingSpectrum, MonteCarloOptions, RealisationOptions, SeaSpectrum, SlopeCoefficient,
    Synthesis,
};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::f64::consts::TAU;
use std::hint::black_box;
use std::time::Duration;

#[path = "common/trial_ship.rs"]
mod trial_ship;

const REALISATIONS: usize = 64;
const PERIODS: f64 = 500.0;
const TRANSIENT: f64 = 20.0;
const T_PHI_S: f64 = 10.0;

/// One case: a model, its forcing spectrum and its natural period (s).
struct Case {
    name: &'static str,
    model: Model,
    forcing: ForcingSpectrum,
    t_phi_s: f64,
}

fn cases() -> Vec<Case> {
    let escape = Model::escape(0.05, 0.0, 1.0).expect("valid model");
    let sea = SeaSpectrum::jonswap(1.5, 10.0, 3.3).expect("valid sea");
    let fs = ForcingSpectrum::from_sea(sea, TAU / T_PHI_S, 0.8, SlopeCoefficient::Constant(1.0))
        .expect("valid forcing");
    let (ship, omega0, phi_v) = trial_ship::trial_ship();
    let ship_sea = SeaSpectrum::jonswap(2.0, 12.0, 3.3).expect("valid sea");
    let ship_fs =
        ForcingSpectrum::from_sea(ship_sea, omega0, phi_v, SlopeCoefficient::Constant(1.0))
            .expect("valid forcing");
    vec![
        Case {
            name: "escape",
            model: escape,
            forcing: fs,
            t_phi_s: T_PHI_S,
        },
        Case {
            name: "ship120",
            model: ship,
            forcing: ship_fs,
            t_phi_s: TAU / omega0,
        },
    ]
}

fn seas_mc(c: &mut Criterion) {
    for case in cases() {
        let band = case.forcing.default_band().expect("band");
        let ro = RealisationOptions::new(200, band).expect("valid options");
        let ship_seconds = (REALISATIONS as f64 * (PERIODS + TRANSIENT) * case.t_phi_s) as u64;
        let mut group = c.benchmark_group(format!(
            "seas_mc_{}_200_components_40_steps (elements = ship-seconds)",
            case.name
        ));
        group
            .sample_size(10)
            .measurement_time(Duration::from_secs(6))
            .warm_up_time(Duration::from_secs(1));
        group.throughput(Throughput::Elements(ship_seconds));
        for synthesis in [Synthesis::Phasors, Synthesis::Fft] {
            let mut opts = MonteCarloOptions::new(ro, REALISATIONS, PERIODS);
            opts.transient_periods = TRANSIENT;
            opts.omega0_rad_s = Some(TAU / case.t_phi_s);
            opts.synthesis = synthesis;
            for threads in [1, 2] {
                let pool = rayon::ThreadPoolBuilder::new()
                    .num_threads(threads)
                    .build()
                    .expect("pool");
                let name = format!(
                    "{}_{}",
                    if synthesis == Synthesis::Fft {
                        "fft"
                    } else {
                        "phasors"
                    },
                    if threads == 1 {
                        "one_core"
                    } else {
                        "two_cores"
                    }
                );
                group.bench_function(name, |b| {
                    b.iter(|| {
                        let r = pool
                            .install(|| {
                                monte_carlo::run(&case.model, &case.forcing, &opts, None, None)
                            })
                            .expect("runs");
                        assert_eq!(r.capsize.count + r.transient_capsizes as u64, 0);
                        black_box(r.variance.value)
                    })
                });
            }
        }
        group.finish();
    }
}

criterion_group!(benches, seas_mc);
criterion_main!(benches);
