//! The split-time method at a rate near 1e-7 per hour (issue 21): wall
//! time on the machine's cores and the width of the rate's 95% interval.
//! Not a criterion bench (one run takes seconds); `cargo bench --bench
//! seas_split_time` prints one line per case.
//!
//! The escape equation ẍ + 0.1ẋ + x − x² = F(τ) (ζ = 0.05), a flat forcing
//! band S_F = S0 on [0.6, 1.2], 200 components, ω0 = 2π/10 s (a natural
//! period of 10 s: a rate λ per unit τ is λ·ω0·3600 per hour), h = 2π/40,
//! x_s = 0.6 (upper side; the rate per hour is reported for that side).
//! Each realisation's excitation is its FFT record on the half-step grid
//! (`capsize_roll::seas::synthesis`), read by the rare problem at the step
//! ends (`RareStart::StepEnd`). Environment: `S0`, `XS`, `REALISATIONS`,
//! `PERIODS` (record per realisation after a 50 τ transient) override the
//! defaults; `DIRECT=1` also times the same run with the excitation
//! evaluated as a direct sum of cosines at the crossings (the method as
//! the root crate calls it today).

use capsize::roll::Model;
use capsize::roll::seas::split_time::{self, Excitation, RareStart, SplitTimeOptions};
use capsize::roll::seas::synthesis::RecordPlan;
use capsize::roll::seas::{ForcingSpectrum, Realisation, RealisationOptions};
use rayon::prelude::*;
use std::f64::consts::TAU;
use std::time::Instant;

fn env(name: &str, default: f64) -> f64 {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn main() {
    let model = Model::escape(0.05, 0.0, 1.0).expect("model");
    let s0 = env("S0", 0.0011);
    let x_s = env("XS", 0.6);
    let n_real = env("REALISATIONS", 200.0) as usize;
    let periods = env("PERIODS", 1000.0);
    let per_hour = TAU / 10.0 * 3600.0;
    let band = (0.6, 1.2);
    let fs = ForcingSpectrum::band(band.0, band.1, s0).expect("forcing");
    let mut ro = RealisationOptions::new(200, band).expect("options");
    ro.seed = 21;
    let mut o = SplitTimeOptions::new(&model, x_s, periods * TAU).expect("split-time options");
    o.start = RareStart::StepEnd;
    let t0 = Instant::now();
    let steps = ((o.transient + o.duration) / o.step).ceil() as usize;
    let plan = RecordPlan::new(0.5 * o.step, 2 * steps + 2).expect("plan");
    let records = (0..n_real as u64)
        .into_par_iter()
        .map(|i| plan.record(&Realisation::draw(&fs, &ro, i)?))
        .collect::<capsize::roll::Result<Vec<_>>>()
        .expect("records");
    let t_rec = t0.elapsed().as_secs_f64();
    let st = split_time::split_time(
        &model,
        |i: usize| {
            let r = &records[i];
            move |t: f64| r.eval(t)
        },
        n_real,
        &o,
    )
    .expect("split time");
    let t = t0.elapsed().as_secs_f64();
    let (r, (lo, hi)) = st.rate_per_hour(TAU / 10.0).expect("rate");
    println!(
        "split-time S0={s0} x_s={x_s}: {n_real} realisations x {periods} periods on {} threads: {t:.2} s ({t_rec:.2} s for the FFT records); N_up={} observed capsizes {}; rate {r:.3e}/h [{lo:.3e}, {hi:.3e}] (hi/lo {:.2}, hi/rate {:.2}, rate/lo {:.2}); {:?}; ship-hours simulated {:.0}",
        rayon::current_num_threads(),
        st.upcrossings,
        st.observed_capsizes,
        hi / lo,
        hi / r,
        r / lo,
        st.method,
        st.exposure / per_hour
    );
    if std::env::var("DIRECT").is_ok() {
        let reals = (0..n_real as u64)
            .map(|i| Realisation::draw(&fs, &ro, i))
            .collect::<capsize::roll::Result<Vec<_>>>()
            .expect("realisations");
        let mut od = o;
        od.start = RareStart::Crossing;
        let t0 = Instant::now();
        let sd = split_time::split_time(
            &model,
            |i: usize| {
                let r = &reals[i];
                move |t: f64| r.eval(t)
            },
            n_real,
            &od,
        )
        .expect("split time (direct)");
        println!(
            "direct cosine sums at the crossings: {:.2} s, rate {:.3e}/h",
            t0.elapsed().as_secs_f64(),
            sd.rate * per_hour
        );
    }
}
