//! The split-time method at a rate near 1e-7 per hour (issue 21): wall
//! time on the machine's cores and the width of the rate's 95% interval.
//! Not a criterion bench (one run takes seconds); `cargo bench --bench
//! seas_split_time` prints one line per tail choice.
//!
//! The escape equation ẍ + 0.1ẋ + x − x² = F(τ) (ζ = 0.05), a flat forcing
//! band S_F = S0 on [0.6, 1.2] (S0 = 0.00054), 200 components, ω0 = 2π/10 s
//! (a natural period of 10 s: a rate λ per unit τ is λ·ω0·3600 per hour),
//! h = 2π/40, x_s = 0.3 (upper side; the rate per hour is reported for
//! that side), 1000 realisations of 2000 periods (5600 ship-hours). Each
//! realisation's excitation is its FFT record on the half-step grid
//! (`capsize_roll::seas::synthesis`), read by the rare problem at the step
//! ends (`RareStart::StepEnd`).
//!
//! The timed run is the default, `Metric::Auto`: both distances from the
//! same critical rates, the energy metric with an exponential tail kept
//! unless the likelihood-ratio test rejects ξ = 0 (its choice is printed).
//! The same non-rare run is then estimated again with each explicit choice
//! (energy with an exponential or a free GPD tail, and the published
//! roll-rate metric with a free GPD) for comparison (not timed). The
//! exponential tail's scale is printed beside the Fokker–Planck
//! D = πS0/(4ζ) it should be near.
//!
//! Environment: `S0`, `XS`, `REALISATIONS`, `PERIODS` (record per
//! realisation after a 50 τ transient) override the defaults; `DUMP=path`
//! writes each upcrossing's start rate v and default-metric distance d.

use capsize::roll::Model;
use capsize::roll::seas::split_time::{
    self, Excitation, Metric, RareStart, SplitTimeOptions, TailModel,
};
use capsize::roll::seas::synthesis::RecordPlan;
use capsize::roll::seas::{ForcingSpectrum, Realisation, RealisationOptions};
use rayon::prelude::*;
use std::f64::consts::{PI, TAU};
use std::time::Instant;

fn env(name: &str, default: f64) -> f64 {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn line(name: &str, st: &split_time::SplitTime, per_hour: f64) -> String {
    let (r, (lo, hi)) = (
        st.tail.rate * per_hour,
        (
            st.tail.rate_interval.0 * per_hour,
            st.tail.rate_interval.1 * per_hour,
        ),
    );
    let fit = st
        .tail
        .fit
        .as_ref()
        .map(|f| format!("u={:.4e} xi={:.4} sigma={:.4e}", f.threshold, f.xi, f.sigma))
        .unwrap_or_default();
    format!(
        "{name}: rate {r:.3e}/h [{lo:.3e}, {hi:.3e}] (hi/rate {:.2}, rate/lo {:.2}); {fit}; p(xi=0) {:?}",
        hi / r,
        r / lo,
        st.tail.exponential_p_value
    )
}

fn main() {
    let model = Model::escape(0.05, 0.0, 1.0).expect("model");
    let s0 = env("S0", 0.00054);
    let x_s = env("XS", 0.3);
    let n_real = env("REALISATIONS", 1000.0) as usize;
    let periods = env("PERIODS", 2000.0);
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
    let exc = |i: usize| {
        let r = &records[i];
        move |t: f64| r.eval(t)
    };
    let nr = split_time::non_rare(&model, exc, n_real, &o).expect("non-rare");
    let st = split_time::estimate(&model, exc, n_real, &o, &nr).expect("split time");
    let t = t0.elapsed().as_secs_f64();
    println!(
        "split-time S0={s0} x_s={x_s}: {n_real} realisations x {periods} periods on {} threads: {t:.2} s ({t_rec:.2} s for the FFT records); N_up={}, observed capsizes {}, ship-hours {:.0}; Fokker-Planck D = {:.4e}",
        rayon::current_num_threads(),
        st.upcrossings,
        st.observed_capsizes,
        st.exposure / per_hour,
        PI * s0 / (4.0 * 0.05)
    );
    println!(
        "{}",
        line(
            &format!(
                "auto, the default (timed): {:?} with {:?}, chosen by {:?}",
                st.options.metric, st.options.tail, st.auto
            ),
            &st,
            per_hour
        )
    );
    for (name, metric, tail) in [
        (
            "energy, exponential",
            Metric::Energy,
            TailModel::Exponential,
        ),
        ("energy, free GPD", Metric::Energy, TailModel::Gpd),
        (
            "roll rate, free GPD (published)",
            Metric::RollRate,
            TailModel::Gpd,
        ),
    ] {
        let mut op = o;
        op.metric = metric;
        op.tail = tail;
        let sp = split_time::estimate(&model, exc, n_real, &op, &nr).expect("split time");
        println!("{}", line(name, &sp, per_hour));
    }
    if let Ok(path) = std::env::var("DUMP") {
        let mut text = String::from("v,d\n");
        for (u, d) in nr.upcrossings.iter().zip(&st.distances) {
            text.push_str(&format!("{:e},{d:e}\n", u.step_state[1]));
        }
        std::fs::write(path, text).expect("dump");
    }
}
