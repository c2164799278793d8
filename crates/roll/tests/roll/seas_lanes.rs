//! The irregular-sea Monte Carlo kernel: one component is the regular wave,
//! every lane follows its realisation's own trajectory bit for bit, and the
//! results do not depend on the thread count or the batch size.

use capsize_roll::batch::{Class, scalar_fixed_step};
use capsize_roll::model::{Damping, Forcing, Model, Polynomial, Restoring};
use capsize_roll::seas::monte_carlo::{self, trajectory};
use capsize_roll::seas::{
    ForcingSpectrum, MonteCarloOptions, Realisation, RealisationOptions, Start, Synthesis,
};
use std::f64::consts::TAU;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

fn escape_with(f: f64, omega: f64, psi0: f64) -> Model {
    Model::new(
        Restoring::Polynomial(Polynomial::escape()),
        Damping::from_ratio(0.05, 0.02, 0.0),
        0.0,
        Forcing { f, omega, psi0 },
    )
    .unwrap()
}

#[test]
fn one_component_reproduces_the_regular_wave() {
    // F cos(Ωτ + ψ0) as a one-component sea, against the regular-wave
    // fixed-step RK4 with the same step T/n, at every cycle end.
    for (f, omega, psi0, y0) in [
        (0.06, 0.85, 0.4, [0.0, 0.0]),
        (0.09, 0.95, 2.5, [0.2, -0.1]),
        (0.03, 1.6, -1.0, [-0.3, 0.2]),
    ] {
        let regular = escape_with(f, omega, psi0);
        let unforced = escape_with(0.0, omega, psi0);
        let n = 40;
        let h = TAU / omega / n as f64;
        let cycles = 40;
        let sea = Realisation::from_components(vec![omega], vec![f], vec![psi0]).unwrap();
        let t = trajectory(&unforced, &sea, h, cycles * n, y0, (-1e6, 1e6)).unwrap();
        assert_eq!(t.x.len(), cycles * n + 1);
        for c in 1..=cycles as u32 {
            let o = scalar_fixed_step(&regular, y0, c, n, (-1e6, 1e6));
            assert_eq!(o.class, Class::Safe);
            let k = c as usize * n;
            let (dx, dv) = ((t.x[k] - o.end[0]).abs(), (t.v[k] - o.end[1]).abs());
            assert!(
                dx < 1e-12 && dv < 1e-12,
                "Ω={omega} cycle {c}: {dx:e} {dv:e}"
            );
        }
        // The forcing the phasors gave is the cosine.
        for (k, &fk) in t.forcing.iter().enumerate() {
            let want = f * (omega * k as f64 * h + psi0).cos();
            assert!((fk - want).abs() < 1e-13, "step {k}");
        }
    }
}

fn sea() -> ForcingSpectrum {
    ForcingSpectrum::band(0.6, 1.5, 0.004).unwrap()
}

fn options(realisations: usize) -> MonteCarloOptions {
    let mut ro = RealisationOptions::new(60, (0.6, 1.5)).unwrap();
    ro.seed = 2026;
    let mut o = MonteCarloOptions::new(ro, realisations, 60.0);
    // The phasors, as `trajectory` (the FFT lanes: seas_fft.rs).
    o.synthesis = Synthesis::Phasors;
    o.transient_periods = 5.0;
    o.levels = vec![0.2, 0.5, 0.8];
    o
}

fn pool(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
}

#[test]
fn results_do_not_depend_on_threads_or_batches() {
    let model = escape_with(0.0, 1.0, 0.0);
    let mut a_opts = options(37);
    a_opts.batch = 3;
    let mut b_opts = options(37);
    b_opts.batch = 32;
    let a = pool(1).install(|| monte_carlo::run(&model, &sea(), &a_opts, None, None).unwrap());
    let b = pool(2).install(|| monte_carlo::run(&model, &sea(), &b_opts, None, None).unwrap());
    assert_eq!(
        serde_json::to_string(&a).unwrap(),
        serde_json::to_string(&b).unwrap()
    );
    // The case is not trivial: some capsize, some survive.
    assert!(a.capsize.count > 0 && (a.capsize.count as usize) < a.realisations);
    // A run split in two parts holds the same realisations.
    let mut first = options(20);
    first.batch = 7;
    let mut second = options(17);
    second.first = 20;
    let p = monte_carlo::run(&model, &sea(), &first, None, None).unwrap();
    let q = monte_carlo::run(&model, &sea(), &second, None, None).unwrap();
    let joined: Vec<_> = p.records.iter().chain(&q.records).collect();
    assert_eq!(joined.len(), a.records.len());
    for (x, y) in joined.iter().zip(&a.records) {
        assert_eq!(
            serde_json::to_string(x).unwrap(),
            serde_json::to_string(y).unwrap()
        );
    }
}

#[test]
fn every_lane_follows_its_own_trajectory_bit_for_bit() {
    let model = escape_with(0.0, 1.0, 0.0);
    for start in [Start::Rest, Start::LinearStationary] {
        let mut o = options(19);
        o.start = start;
        let r = monte_carlo::run(&model, &sea(), &o, None, None).unwrap();
        let steps = ((o.transient_periods + o.exposure_periods) * 40.0) as usize;
        let mut checked = 0;
        for rec in &r.records {
            let real = Realisation::draw(&sea(), &o.realisation, rec.index).unwrap();
            let y0 = match start {
                Start::Rest => [0.0, 0.0],
                Start::LinearStationary => real.linear_state(model.damping.linear, 1.0),
            };
            let t = trajectory(&model, &real, o.step(), steps, y0, r.bounds).unwrap();
            let (x, v) = (*t.x.last().unwrap(), *t.v.last().unwrap());
            assert_eq!(
                x.to_bits(),
                rec.end[0].to_bits(),
                "realisation {}",
                rec.index
            );
            assert_eq!(v.to_bits(), rec.end[1].to_bits());
            if let Some((tc, _)) = rec.capsize {
                // Capsized at the trajectory's last step.
                let tt = t.tau.last().unwrap() - o.transient_periods * TAU;
                assert!((tt - tc).abs() < 1e-9 * tt.max(1.0), "{tt} vs {tc}");
            } else if rec.capsized_in_transient {
                assert!(t.tau.len() <= (o.transient_periods * 40.0) as usize + 1);
            } else {
                assert_eq!(t.x.len(), steps + 1);
            }
            checked += 1;
        }
        assert_eq!(checked, 19);
    }
}

#[test]
fn zero_capsizes_give_an_upper_bound_and_cancel_keeps_what_finished() {
    // A calm sea: no capsize, the rate is None and the bound is 3.69/T.
    let model = escape_with(0.0, 1.0, 0.0);
    let calm = ForcingSpectrum::band(0.6, 1.5, 1e-5).unwrap();
    let mut o = options(16);
    o.omega0_rad_s = Some(TAU / 10.0);
    let r = monte_carlo::run(&model, &calm, &o, None, None).unwrap();
    assert_eq!(r.capsize.count, 0);
    assert_eq!(r.capsize.rate, None);
    let t = r.capsize.exposure;
    assert!((t - 16.0 * 60.0 * TAU).abs() < 1e-6 * t);
    assert!((r.capsize.upper * t - 3.688_879_454_1).abs() < 1e-8);
    let hour = r.capsize_per_hour.unwrap();
    // 16 realisations of 60 periods of 10 s: 9600 s.
    assert!((hour.exposure - 9600.0 / 3600.0).abs() < 1e-9);
    let (p, _, hi) = r.capsize_probability(100.0);
    assert!(p.is_none() && hi > 0.0 && hi < 1.0);
    // Cancelled from the start: nothing finished, a clear error.
    let stop = AtomicBool::new(true);
    assert!(monte_carlo::run(&model, &calm, &o, Some(&stop), None).is_err());
    // Progress reaches the total.
    let seen = AtomicUsize::new(0);
    let progress = |d: usize, n: usize| {
        assert_eq!(n, 16);
        seen.fetch_max(d, Ordering::Relaxed);
    };
    let mut o2 = o.clone();
    o2.batch = 4;
    monte_carlo::run(&model, &calm, &o2, None, Some(&progress)).unwrap();
    assert_eq!(seen.load(Ordering::Relaxed), 16);
}

#[test]
fn bad_inputs_are_errors() {
    let model = escape_with(0.0, 1.0, 0.0);
    let ok = options(4);
    assert!(monte_carlo::run(&escape_with(0.1, 1.0, 0.0), &sea(), &ok, None, None).is_err());
    let mut o = ok.clone();
    o.realisations = 0;
    assert!(monte_carlo::run(&model, &sea(), &o, None, None).is_err());
    let mut o = ok.clone();
    o.realisations = 1;
    assert!(monte_carlo::run(&model, &sea(), &o, None, None).is_err());
    let mut o = ok.clone();
    o.exposure_periods = 0.0;
    assert!(monte_carlo::run(&model, &sea(), &o, None, None).is_err());
    let mut o = ok.clone();
    o.exposure_periods = -1.0;
    assert!(monte_carlo::run(&model, &sea(), &o, None, None).is_err());
    let mut o = ok.clone();
    o.exposure_periods = 1e12;
    assert!(monte_carlo::run(&model, &sea(), &o, None, None).is_err());
    let mut o = ok.clone();
    o.realisation.components = 0;
    assert!(monte_carlo::run(&model, &sea(), &o, None, None).is_err());
    let mut o = ok.clone();
    o.steps_per_period = 2;
    assert!(monte_carlo::run(&model, &sea(), &o, None, None).is_err());
    let mut o = ok.clone();
    o.bounds = Some((1.0, -1.0));
    assert!(monte_carlo::run(&model, &sea(), &o, None, None).is_err());
    let mut o = ok.clone();
    o.levels = vec![f64::NAN];
    assert!(monte_carlo::run(&model, &sea(), &o, None, None).is_err());
    let mut o = ok.clone();
    o.transient_periods = f64::NAN;
    assert!(monte_carlo::run(&model, &sea(), &o, None, None).is_err());
    let mut o = ok.clone();
    o.realisations = usize::MAX / 2;
    let e = monte_carlo::run(&model, &sea(), &o, None, None).unwrap_err();
    assert!(e.to_string().contains("memory budget"), "{e}");
    let mut o = ok;
    o.omega0_rad_s = Some(0.0);
    assert!(monte_carlo::run(&model, &sea(), &o, None, None).is_err());
    let one = Realisation::from_components(vec![1.0], vec![0.1], vec![0.0]).unwrap();
    assert!(trajectory(&model, &one, 0.0, 10, [0.0, 0.0], (-1.0, 1.0)).is_err());
    assert!(trajectory(&model, &one, 0.1, 10, [f64::NAN, 0.0], (-1.0, 1.0)).is_err());
    assert!(trajectory(&model, &one, 0.1, usize::MAX, [0.0, 0.0], (-1.0, 1.0)).is_err());
}

#[test]
fn every_record_holds_the_statistics_of_its_own_trajectory() {
    // The lanes' masked statistics against a plain loop over the scalar
    // trajectory: a moderate and a strong sea (survivors, capsizes, some
    // within the transient), three levels, a histogram over [0, 1) in 9
    // bins, both starts.
    let model = escape_with(0.0, 1.0, 0.0);
    let (mut capsized, mut in_transient, mut survived) = (0, 0, 0);
    for (level, start) in [
        (0.004, Start::Rest),
        (0.012, Start::Rest),
        (0.012, Start::LinearStationary),
    ] {
        let strong = ForcingSpectrum::band(0.6, 1.5, level).unwrap();
        let mut o = options(23);
        o.start = start;
        o.batch = 5;
        o.maxima_range = (0.0, 1.0);
        o.maxima_bins = 9;
        let r = monte_carlo::run(&model, &strong, &o, None, None).unwrap();
        let transient = (o.transient_periods * 40.0) as usize;
        let steps = transient + (o.exposure_periods * 40.0) as usize;
        let h = o.step();
        for rec in &r.records {
            let real = Realisation::draw(&strong, &o.realisation, rec.index).unwrap();
            let y0 = match start {
                Start::Rest => [0.0, 0.0],
                Start::LinearStationary => real.linear_state(model.damping.linear, 1.0),
            };
            let t = trajectory(&model, &real, h, steps, y0, r.bounds).unwrap();
            let last = t.x.len() - 1;
            let escaped = !(t.x[last] < r.bounds.1 && t.x[last] > r.bounds.0);
            // Samples: the steps after the transient, but an escape's.
            let end = if escaped { last - 1 } else { last };
            let (mut n, mut sx, mut sx2, mut max_abs) = (0u64, 0.0, 0.0, 0.0f64);
            let mut ups = vec![0u64; o.levels.len()];
            let mut maxima = vec![0u64; o.maxima_bins];
            let mut cycle_max: Option<f64> = None;
            for k in transient + 1..=end {
                let (p, x) = (t.x[k - 1], t.x[k]);
                n += 1;
                sx += x;
                sx2 += x * x;
                max_abs = max_abs.max(x.abs());
                for (u, &a) in ups.iter_mut().zip(&o.levels) {
                    *u += u64::from(p < a && x >= a);
                }
                if p < 0.0 && x >= 0.0 {
                    if let Some(m) = cycle_max {
                        let b = (m * 9.0).floor().clamp(0.0, 8.0) as usize;
                        maxima[b] += 1;
                    }
                    cycle_max = Some(x);
                } else if let Some(m) = cycle_max.as_mut() {
                    *m = m.max(x);
                }
            }
            let i = rec.index;
            assert_eq!(rec.samples, n, "realisation {i}");
            assert_eq!(rec.sum_x.to_bits(), sx.to_bits(), "realisation {i}");
            assert_eq!(rec.sum_x2.to_bits(), sx2.to_bits(), "realisation {i}");
            assert_eq!(rec.max_abs.to_bits(), max_abs.to_bits(), "realisation {i}");
            assert_eq!(rec.upcrossings, ups, "realisation {i}");
            assert_eq!(rec.maxima, maxima, "realisation {i}");
            assert_eq!(rec.capsize.is_some(), escaped && last > transient);
            assert_eq!(rec.capsized_in_transient, escaped && last <= transient);
            let exposure = last.saturating_sub(transient) as f64 * h;
            assert!((rec.exposure - exposure).abs() <= 1e-12 * exposure.max(1.0));
            capsized += usize::from(rec.capsize.is_some());
            in_transient += usize::from(rec.capsized_in_transient);
            survived += usize::from(!escaped);
        }
    }
    // The cases exercise every path.
    assert!(
        capsized > 0 && in_transient > 0 && survived > 0,
        "{capsized} {in_transient} {survived}"
    );
}
