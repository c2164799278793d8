//! The FFT synthesis of the Monte Carlo excitation: reproducible whatever
//! the threads or batches, every lane bitwise its own trajectory, and the
//! same forcing variance and roll variance as the exact phasors within the
//! Monte Carlo interval (the frequencies only move to the record's grid).

use capsize_roll::model::{Damping, Model, Polynomial, Restoring};
use capsize_roll::seas::monte_carlo::{self, trajectory_synthesised};
use capsize_roll::seas::stats::linear_gain_squared;
use capsize_roll::seas::synthesis::RecordPlan;
use capsize_roll::seas::{
    ForcingSpectrum, MonteCarloOptions, Realisation, RealisationOptions, Synthesis,
};

fn model(restoring: Vec<f64>) -> Model {
    Model::unforced(
        Restoring::Polynomial(Polynomial::new(restoring).unwrap()),
        Damping::from_ratio(0.05, 0.02, 0.0),
    )
    .unwrap()
}

fn escape() -> Model {
    model(vec![0.0, 1.0, -1.0])
}

fn sea() -> ForcingSpectrum {
    ForcingSpectrum::band(0.6, 1.5, 0.004).unwrap()
}

fn options(realisations: usize) -> MonteCarloOptions {
    let mut ro = RealisationOptions::new(60, (0.6, 1.5)).unwrap();
    ro.seed = 2026;
    let mut o = MonteCarloOptions::new(ro, realisations, 60.0);
    o.transient_periods = 5.0;
    o.levels = vec![0.2, 0.5, 0.8];
    o.synthesis = Synthesis::Fft;
    o
}

fn pool(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
}

#[test]
fn fft_results_do_not_depend_on_threads_or_batches() {
    let m = escape();
    let mut a_opts = options(37);
    a_opts.batch = 3;
    let mut b_opts = options(37);
    b_opts.batch = 32;
    let a = pool(1).install(|| monte_carlo::run(&m, &sea(), &a_opts, None, None).unwrap());
    let b = pool(2).install(|| monte_carlo::run(&m, &sea(), &b_opts, None, None).unwrap());
    assert_eq!(
        serde_json::to_string(&a).unwrap(),
        serde_json::to_string(&b).unwrap()
    );
    // Not trivial: some capsize, some survive.
    assert!(a.capsize.count > 0 && (a.capsize.count as usize) < a.realisations);
    // The record's period is at least the simulated time.
    assert!(
        a.repeat_period
            >= (a_opts.transient_periods + a_opts.exposure_periods) * std::f64::consts::TAU
    );
    // A run split in two parts holds the same realisations.
    let mut first = options(20);
    first.batch = 7;
    let mut second = options(17);
    second.first = 20;
    let p = monte_carlo::run(&m, &sea(), &first, None, None).unwrap();
    let q = monte_carlo::run(&m, &sea(), &second, None, None).unwrap();
    let joined: Vec<_> = p.records.iter().chain(&q.records).collect();
    assert_eq!(joined.len(), a.records.len());
    for (x, y) in joined.iter().zip(&a.records) {
        assert_eq!(
            serde_json::to_string(x).unwrap(),
            serde_json::to_string(y).unwrap()
        );
    }
    // And the FFT run is not the phasor run (the frequencies moved).
    let mut ph = options(37);
    ph.synthesis = Synthesis::Phasors;
    let c = monte_carlo::run(&m, &sea(), &ph, None, None).unwrap();
    assert_ne!(c.records[0].end, a.records[0].end);
}

#[test]
fn every_fft_lane_follows_its_own_trajectory_bit_for_bit() {
    let m = escape();
    let o = options(19);
    let r = monte_carlo::run(&m, &sea(), &o, None, None).unwrap();
    let steps = ((o.transient_periods + o.exposure_periods) * 40.0) as usize;
    for rec in &r.records {
        let real = Realisation::draw(&sea(), &o.realisation, rec.index).unwrap();
        let t = trajectory_synthesised(
            &m,
            &real,
            Synthesis::Fft,
            o.step(),
            steps,
            [0.0, 0.0],
            r.bounds,
        )
        .unwrap();
        let (x, v) = (*t.x.last().unwrap(), *t.v.last().unwrap());
        assert_eq!(
            x.to_bits(),
            rec.end[0].to_bits(),
            "realisation {}",
            rec.index
        );
        assert_eq!(v.to_bits(), rec.end[1].to_bits());
    }
}

#[test]
fn fft_keeps_the_forcing_and_roll_variance_of_the_phasors() {
    // A linear roll ẍ + 2ζẋ + x = F (ζ = 0.05) in a flat band around
    // resonance, 96 realisations of 400 periods: the forcing variance of
    // each record over its period is Σ A_j²/2 (Parseval on distinct grid
    // lines), and the roll variance of both syntheses lies within 3
    // standard errors (about 0.5% each) of the linear theory ∫ S_F |H|² dΩ
    // (an independent route) and of each other: a bias of 2% from the
    // rounding to the grid would fail.
    let lin = Model::unforced(
        Restoring::Polynomial(Polynomial::new(vec![0.0, 1.0]).unwrap()),
        Damping::from_ratio(0.05, 0.0, 0.0),
    )
    .unwrap();
    let band = (0.6, 1.5);
    let fs = ForcingSpectrum::band(band.0, band.1, 0.0005).unwrap();
    let mut ro = RealisationOptions::new(200, band).unwrap();
    ro.seed = 77;
    let mut o = MonteCarloOptions::new(ro, 96, 400.0);
    o.transient_periods = 20.0;
    o.bounds = Some((-1e6, 1e6));
    let h2 = |w: f64| linear_gain_squared(w, 0.1, 1.0);
    let theory = fs.integrate(band.0, band.1, 0, &h2);
    let mut results = Vec::new();
    for s in [Synthesis::Phasors, Synthesis::Fft] {
        o.synthesis = s;
        let r = monte_carlo::run(&lin, &fs, &o, None, None).unwrap();
        let v = r.variance;
        eprintln!(
            "{s:?}: variance {:e} [{:e}, {:e}], theory {theory:e}",
            v.value, v.lower, v.upper
        );
        assert!((v.value - theory).abs() < 3.0 * v.std_error, "{s:?}");
        // The test is not vacuous: a standard error under 1%.
        assert!(v.std_error < 0.01 * theory);
        results.push(v);
    }
    let (a, b) = (results[0], results[1]);
    let se = (a.std_error.powi(2) + b.std_error.powi(2)).sqrt();
    assert!((a.value - b.value).abs() < 3.0 * se);
    // Parseval on each record: its mean square over the period.
    let steps = ((o.transient_periods + o.exposure_periods) * 40.0) as usize;
    let plan = RecordPlan::new(0.5 * o.step(), 2 * steps + 1).unwrap();
    for i in 0..8 {
        let r = Realisation::draw(&fs, &o.realisation, i).unwrap();
        let rec = plan.record(&r).unwrap();
        let ms = rec.samples.iter().map(|f| f * f).sum::<f64>() / rec.samples.len() as f64;
        let mut lines: Vec<f64> = rec.grid.omega.clone();
        lines.dedup();
        if lines.len() == r.len() {
            assert!(
                (ms / r.variance() - 1.0).abs() < 1e-10,
                "{ms} vs {}",
                r.variance()
            );
        }
        assert_eq!(rec.grid.variance(), r.variance());
    }
}

#[test]
fn fft_records_too_long_or_too_coarse_are_errors() {
    let m = escape();
    let mut o = options(4);
    o.exposure_periods = 1e6;
    assert!(monte_carlo::run(&m, &sea(), &o, None, None).is_err());
    // A band above the half-step grid's Nyquist frequency (8 steps per
    // period: Ω_Nyquist = 8).
    let mut ro = RealisationOptions::new(10, (6.0, 9.0)).unwrap();
    ro.seed = 1;
    let mut o = MonteCarloOptions::new(ro, 4, 10.0);
    o.steps_per_period = 8;
    o.synthesis = Synthesis::Fft;
    let fs = ForcingSpectrum::band(6.0, 9.0, 1e-6).unwrap();
    assert!(monte_carlo::run(&m, &fs, &o, None, None).is_err());
}
