//! Tests of [`super`] (split_time).

use super::super::evt::Z_975;
use super::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A sum of cosines over a flat band, a_k = √(2·S0·ΔΩ), frequencies
/// jittered in equal bins and phases uniform, from ChaCha8 stream i.
struct Cosines {
    comps: Vec<(f64, f64, f64)>,
}

impl Excitation for Cosines {
    fn eval(&self, tau: f64) -> f64 {
        self.comps
            .iter()
            .map(|&(w, a, e)| a * (w * tau + e).cos())
            .sum()
    }
}

fn cosines(seed: u64, i: usize, band: (f64, f64), s0: f64, n: usize) -> Cosines {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(i as u64);
    let dw = (band.1 - band.0) / n as f64;
    Cosines {
        comps: (0..n)
            .map(|k| {
                let w = band.0 + (k as f64 + rng.random::<f64>()) * dw;
                let e = std::f64::consts::TAU * rng.random::<f64>();
                (w, (2.0 * s0 * dw).sqrt(), e)
            })
            .collect(),
    }
}

#[test]
fn hermite_crossings_and_the_fixed_step_agree_with_a_sinusoid() {
    // Undamped linear oscillator ẍ + x = 0 from rest forced by nothing
    // is still; with f = A cos(Ωτ) the exact response from rest is
    // x = A(cos Ωτ − cos τ)/(1 − Ω²): check upcrossing times and rates.
    let model = Model::unforced(
        crate::model::Restoring::Polynomial(crate::model::Polynomial::new(vec![0.0, 1.0]).unwrap()),
        crate::model::Damping::linear_ratio(0.0),
    )
    .unwrap();
    let (a, w) = (0.3, 0.6);
    let exact = |t: f64| a * ((w * t).cos() - t.cos()) / (1.0 - w * w);
    let dexact = |t: f64| a * (-w * (w * t).sin() + t.sin()) / (1.0 - w * w);
    let mut o = SplitTimeOptions {
        x_s: 0.2,
        step: 0.02,
        transient: 0.0,
        duration: 200.0,
        horizon: 10.0,
        bounds: (-10.0, 10.0),
        v_max: 5.0,
        bisection_steps: 30,
        tail_fraction: 0.1,
        start: RareStart::Crossing,
        metric: Metric::RollRate,
        tail: TailModel::Gpd,
    };
    let exc = move |t: f64| a * (w * t).cos();
    let nr = non_rare(&model, |_| exc, 1, &o).unwrap();
    assert!(nr.upcrossings.len() > 10);
    for u in &nr.upcrossings {
        // RK4's phase error over 200/h steps is ~1e-7 here.
        assert!((exact(u.tau) - o.x_s).abs() < 1e-6, "{}", exact(u.tau));
        assert!(
            (u.v - dexact(u.tau)).abs() < 1e-6,
            "{} {}",
            u.v,
            dexact(u.tau)
        );
    }
    // The exposure is the whole record; nothing capsizes.
    assert!((nr.exposure - 200.0).abs() < o.step && nr.capsizes.is_empty());
    o.x_s = -1.0;
    assert!(non_rare(&model, |_| exc, 1, &o).is_err());
}

/// Split-time at each x_s against brute force on other realisations
/// (another seed) of the same sea, escape equation ζ = 0.05, a flat
/// band of 16 components.
fn check_sea_state(band: (f64, f64), s0: f64, xs: &[f64], metric: Metric, tail: TailModel) {
    let model = Model::escape(0.05, 0.0, 1.0).unwrap();
    let nc = 16;
    let n_real = 240;
    // Brute force: the capsizes and exposure of 240 other records.
    let o = SplitTimeOptions::new(&model, xs[0], 1200.0).unwrap();
    let bf_run = non_rare(&model, |i| cosines(7, i, band, s0, nc), n_real, &o).unwrap();
    let caps = bf_run.capsizes.len();
    assert!(caps >= 50, "brute force saw only {caps}");
    let bf = caps as f64 / bf_run.exposure;
    let bf_ln_sd = 1.0 / (caps as f64).sqrt();
    let (bf_lo, bf_hi) = (
        bf * (-Z_975 * bf_ln_sd).exp(),
        bf * (Z_975 * bf_ln_sd).exp(),
    );
    let flux = {
        let r = super::super::flux::RandomMelnikov::new(&model).unwrap();
        let d = move |_: f64| s0;
        r.flux_of(&super::super::flux::BandDensity { density: &d, band })
            .unwrap()
    };
    eprintln!(
        "band {band:?} S0 {s0}: brute force {caps} capsizes, rate {bf:e} [{bf_lo:e}, {bf_hi:e}]; flux rate {:e} (sigma_M {:e}, mu {:e})",
        flux.rate, flux.sigma_m, -flux.mean_m[0]
    );
    let mut results = Vec::new();
    for &x_s in xs {
        let mut o = SplitTimeOptions::new(&model, x_s, 1200.0).unwrap();
        o.bisection_steps = 20;
        o.metric = metric;
        o.tail = tail;
        // Fit the top 30%: the threshold lies well below d = 0, so P is
        // an extrapolation by the GPD at every x_s.
        o.tail_fraction = 0.3;
        let r = split_time(&model, |i| cosines(42, i, band, s0, nc), n_real, &o).unwrap();
        let k = r.distances.iter().filter(|&&d| d > 0.0).count();
        eprintln!(
            "x_s={x_s}: N_up={} caps={} d>0={k} P={:e} [{:e}, {:e}] rate={:e} [{:e}, {:e}] xi={:?}",
            r.upcrossings,
            r.observed_capsizes,
            r.tail.p_capsize,
            r.tail.p_interval.0,
            r.tail.p_interval.1,
            r.tail.rate,
            r.tail.rate_interval.0,
            r.tail.rate_interval.1,
            r.tail.fit.as_ref().map(|f| (f.xi, f.xi_interval, f.sigma))
        );
        // Each capsize of a record is owed to its last upcrossing: the
        // rare problem sees the records' own capsizes (to the few that
        // the restart off the step grid may tip either way).
        assert!(
            k.abs_diff(r.observed_capsizes) <= 3,
            "{k} vs {}",
            r.observed_capsizes
        );
        assert_eq!(r.tail.method, TailMethod::Gpd, "x_s = {x_s}");
        assert!(r.tail.fit.as_ref().unwrap().threshold < 0.0);
        let (lo, hi) = r.tail.rate_interval;
        assert!(lo < r.tail.rate && r.tail.rate < hi);
        // Brute force and split-time agree within their intervals.
        assert!(
            lo <= bf_hi && bf_lo <= hi,
            "x_s = {x_s}: [{lo:e}, {hi:e}] vs brute force [{bf_lo:e}, {bf_hi:e}]"
        );
        results.push(r);
    }
    // Independent of x_s: every pair of intervals overlaps.
    for a in &results {
        for b in &results {
            assert!(a.tail.rate_interval.0 <= b.tail.rate_interval.1);
        }
    }
}

#[test]
fn bad_input_is_an_error() {
    let model = Model::escape(0.05, 0.0, 1.0).unwrap();
    let o = SplitTimeOptions::new(&model, 0.5, 100.0).unwrap();
    assert_eq!(o.bounds.1, 1.0);
    assert!(o.bounds.0 == f64::NEG_INFINITY);
    for bad in [0.0, -0.2, 1.0, 1.5, f64::NAN] {
        assert!(
            SplitTimeOptions::new(&model, bad, 100.0).is_err(),
            "x_s = {bad}"
        );
    }
    assert!(SplitTimeOptions::new(&model, 0.5, 0.0).is_err());
    let mut b = o;
    b.tail_fraction = 1.0;
    assert!(b.validate().is_err());
    b = o;
    b.step = 0.0;
    assert!(b.validate().is_err());
    // The automatic metric chooses its tail.
    b = o;
    assert_eq!((b.metric, b.tail), (Metric::Auto, TailModel::Gpd));
    b.tail = TailModel::Exponential;
    assert!(b.validate().is_err());
    b = o;
    b.bisection_steps = 0;
    assert!(b.validate().is_err());
    // A NaN excitation is an error, never a count.
    let nan = |t: f64| if t > 60.0 { f64::NAN } else { 0.1 * t.cos() };
    assert!(non_rare(&model, |_| nan, 2, &o).is_err());
    // Too few upcrossings to fit a tail: an error naming the remedy.
    let calm = |t: f64| 0.01 * t.cos();
    let e = split_time(&model, |_| calm, 2, &o).unwrap_err();
    assert!(e.to_string().contains("upcrossings"), "{e}");
    // The critical rate propagates a NaN met in the rare problem.
    let late_nan = |t: f64| if t > 5.0 { f64::NAN } else { 0.0 };
    let up = Upcrossing {
        realisation: 0,
        tau: 4.9,
        v: 0.1,
        step: 32,
        step_state: [0.51, 0.1],
    };
    assert!(critical_rate(&model, &late_nan, &o, &up).is_err());
}

#[test]
fn the_two_pass_rare_problem_equals_full_bisection_in_the_tail() {
    let model = Model::escape(0.05, 0.0, 1.0).unwrap();
    let exc = |i: usize| cosines(42, i, (0.6, 1.2), 0.0028, 16);
    let mut o = SplitTimeOptions::new(&model, 0.7, 1200.0).unwrap();
    o.tail_fraction = 0.4;
    // The roll-rate distance, whose coarse error is the bracket's.
    o.metric = Metric::RollRate;
    let nr = non_rare(&model, exc, 120, &o).unwrap();
    let r = estimate(&model, exc, 120, &o, &nr).unwrap();
    assert!(r.auto.is_none());
    let n_u = r.tail.fit.as_ref().unwrap().exceedances;
    let mut order: Vec<usize> = (0..r.upcrossings).collect();
    order.sort_by(|&a, &b| r.distances[b].total_cmp(&r.distances[a]));
    // The n_u + 1 largest (and the threshold between them) are exact.
    for &i in &order[..=n_u] {
        let u = nr.upcrossings[i];
        let d = distance(
            &u,
            &o,
            o.metric,
            critical_rate(&model, &exc(u.realisation), &o, &u).unwrap(),
        );
        assert_eq!(d.to_bits(), r.distances[i].to_bits(), "upcrossing {i}");
    }
    // The rest are within the coarse tolerance.
    for &i in order.iter().skip(n_u + 1).step_by(7) {
        let u = nr.upcrossings[i];
        let d = distance(
            &u,
            &o,
            o.metric,
            critical_rate(&model, &exc(u.realisation), &o, &u).unwrap(),
        );
        assert!((d - r.distances[i]).abs() <= o.v_max / 256.0);
    }
}

#[test]
fn auto_is_the_energy_tail_unless_the_data_reject_it_bit_for_bit() {
    // Both distances from the same critical rates: Auto's estimate is the
    // explicit run of the metric and tail it chose, to the bit, and it
    // chose by the energy tail's likelihood-ratio p-value.
    let model = Model::escape(0.05, 0.0, 1.0).unwrap();
    let exc = |i: usize| cosines(42, i, (0.6, 1.2), 0.0028, 16);
    let mut o = SplitTimeOptions::new(&model, 0.7, 1200.0).unwrap();
    assert_eq!(o.metric, Metric::Auto);
    o.tail_fraction = 0.4;
    let nr = non_rare(&model, exc, 120, &o).unwrap();
    let auto = estimate(&model, exc, 120, &o, &nr).unwrap();
    let run = |m: Metric, t: TailModel| {
        let mut e = o;
        (e.metric, e.tail) = (m, t);
        estimate(&model, exc, 120, &e, &nr).unwrap()
    };
    let energy = run(Metric::Energy, TailModel::Exponential);
    let published = run(Metric::RollRate, TailModel::Gpd);
    let choice = auto.auto.unwrap();
    assert!(energy.auto.is_none() && published.auto.is_none());
    assert!(energy.tail.fit.is_some(), "rare at x_s: a tail is fitted");
    assert_eq!(choice.energy_p_value, energy.tail.exponential_p_value);
    let p = choice.energy_p_value.unwrap();
    assert_eq!(choice.energy, p >= AUTO_P_MIN);
    let kept = if choice.energy { &energy } else { &published };
    assert_eq!(auto.tail, kept.tail);
    assert_eq!(
        (auto.options.metric, auto.options.tail),
        (kept.options.metric, kept.options.tail)
    );
    assert_ne!(auto.options.metric, Metric::Auto);
}

#[test]
fn starting_at_the_step_end_is_the_records_own_continuation() {
    // At v = v_m the perturbed trajectory is the record itself, so the
    // upcrossings with d > 0 are exactly those after which the record
    // capsized (the bisection's v_c aside, to v_max·2^−30), and the
    // estimate agrees with the one started at the crossing.
    let model = Model::escape(0.05, 0.0, 1.0).unwrap();
    let exc = |i: usize| cosines(42, i, (0.6, 1.2), 0.0028, 16);
    let mut o = SplitTimeOptions::new(&model, 0.6, 1200.0).unwrap();
    o.tail_fraction = 0.3;
    o.start = RareStart::StepEnd;
    let nr = non_rare(&model, exc, 120, &o).unwrap();
    let r = estimate(&model, exc, 120, &o, &nr).unwrap();
    let mut last_up = vec![None; 120];
    for (j, u) in nr.upcrossings.iter().enumerate() {
        last_up[u.realisation] = Some(j);
    }
    let mut owed: Vec<usize> = nr
        .capsizes
        .iter()
        .map(|&(i, _)| last_up[i].unwrap())
        .collect();
    owed.sort_unstable();
    let positive: Vec<usize> = (0..r.upcrossings)
        .filter(|&j| r.distances[j] > 0.0)
        .collect();
    assert!(nr.capsizes.len() > 30);
    assert_eq!(positive, owed);
    o.start = RareStart::Crossing;
    let c = estimate(&model, exc, 120, &o, &nr).unwrap();
    assert!(
        r.tail.rate_interval.0 <= c.tail.rate_interval.1
            && c.tail.rate_interval.0 <= r.tail.rate_interval.1,
        "{:?} vs {:?}",
        r.tail.rate_interval,
        c.tail.rate_interval
    );
}

#[test]
fn split_time_agrees_with_brute_force_and_is_independent_of_x_s() {
    let published = (Metric::RollRate, TailModel::Gpd);
    let energy = (Metric::Energy, TailModel::Exponential);
    for (m, t) in [published, energy, (Metric::Auto, TailModel::Gpd)] {
        check_sea_state((0.6, 1.2), 0.0028, &[0.5, 0.6, 0.7], m, t);
    }
}

#[test]
fn split_time_agrees_with_brute_force_in_a_second_sea() {
    let published = (Metric::RollRate, TailModel::Gpd);
    let energy = (Metric::Energy, TailModel::Exponential);
    for (m, t) in [published, energy, (Metric::Auto, TailModel::Gpd)] {
        check_sea_state((0.9, 1.6), 0.0065, &[0.6, 0.7], m, t);
    }
}

#[test]
fn the_rate_interval_covers_a_known_rate() {
    // Upcrossings a Poisson process of rate ν = 1 over T = 4000, each with
    // a distance d = −c + Y, Y ~ GPD(ξ = 0.1, σ = 1) (threshold-stable, so
    // every threshold's excesses are GPD): λ = ν·(1 + ξc/σ)^(−1/ξ)
    // exactly, c = 15 so that λ ≈ 1.2e-4 lies far beyond the data. Over
    // 100 samples the interval covers λ in at least 92% (it is built
    // conservative at 95%), a rate 10 times higher in at most 15%, and its
    // median width hi/lo (about 70–100: three decades of extrapolation
    // from 400 exceedances) stays below 200.
    let (nu, t_exp, xi, sigma, c) = (1.0, 4000.0, 0.1, 1.0, 15.0);
    let lambda = nu * (1.0f64 + xi * c / sigma).powf(-1.0 / xi);
    let reps = 100u64;
    let out: Vec<(bool, bool, bool, f64)> = (0..reps)
        .into_par_iter()
        .map(|r| {
            let mut rng = ChaCha8Rng::seed_from_u64(5000 + r);
            let mut t = 0.0;
            let mut d = Vec::new();
            loop {
                t += -(1.0 - rng.random::<f64>()).ln() / nu;
                if t > t_exp {
                    break;
                }
                let u: f64 = rng.random();
                d.push(-c + sigma * ((-u).ln_1p() * -xi).exp_m1() / xi);
            }
            let e = tail_rate(&d, t_exp, 0.1, TailModel::Gpd).unwrap();
            assert_eq!(e.method, TailMethod::Gpd);
            let (lo, hi) = e.rate_interval;
            assert!(lo <= e.rate && e.rate <= hi);
            let p = e.p_interval;
            assert!(p.0 <= e.p_capsize && e.p_capsize <= p.1);
            (
                lo <= lambda && lambda <= hi,
                lo <= 10.0 * lambda && 10.0 * lambda <= hi,
                lo <= 0.1 * lambda && 0.1 * lambda <= hi,
                hi / lo,
            )
        })
        .collect();
    let frac = |k: usize| out.iter().filter(|o| [o.0, o.1, o.2][k]).count() as f64 / reps as f64;
    let mut widths: Vec<f64> = out.iter().map(|o| o.3).collect();
    widths.sort_by(f64::total_cmp);
    eprintln!(
        "coverage {} (10x: {}, 0.1x: {}), median hi/lo {}",
        frac(0),
        frac(1),
        frac(2),
        widths[widths.len() / 2]
    );
    assert!(frac(0) >= 0.92, "coverage {}", frac(0));
    assert!(frac(1) <= 0.15, "{}", frac(1));
    assert!(widths[widths.len() / 2] < 200.0);
}

#[test]
fn the_empirical_rate_is_garwoods_interval() {
    // u ≥ 0 (the top 10% all > 0): k of the distances are > 0, λ = k/T
    // with Garwood's interval
    // (checked against the Gamma quantiles of statrs directly).
    let mut d: Vec<f64> = (0..100).map(|i| -1.0 + 0.01 * i as f64).collect();
    d.extend((0..30).map(|i| 0.5 + 0.01 * i as f64));
    let e = tail_rate(&d, 200.0, 0.1, TailModel::Gpd).unwrap();
    assert_eq!(e.method, TailMethod::Empirical);
    assert_eq!(e.rate, 30.0 / 200.0);
    use statrs::distribution::{ContinuousCDF, Gamma};
    let lo = Gamma::new(30.0, 1.0).unwrap().inverse_cdf(0.025) / 200.0;
    let hi = Gamma::new(31.0, 1.0).unwrap().inverse_cdf(0.975) / 200.0;
    assert!((e.rate_interval.0 - lo).abs() < 1e-12 && (e.rate_interval.1 - hi).abs() < 1e-12);
    assert!(e.p_interval.0 < 30.0 / 130.0 && 30.0 / 130.0 < e.p_interval.1);
    assert!(tail_rate(&d[..10], 200.0, 0.3, TailModel::Gpd).is_err());
    assert!(tail_rate(&d, 0.0, 0.3, TailModel::Gpd).is_err());
    let mut bad = d.clone();
    bad[0] = f64::NAN;
    assert!(tail_rate(&bad, 200.0, 0.3, TailModel::Gpd).is_err());
}

/// Upcrossings a Poisson process of rate 1 over `t_exp`, each with a
/// distance −c + Y, Y ~ GPD(ξ, σ = 1) drawn by the inverse CDF.
fn poisson_distances(seed: u64, t_exp: f64, xi: f64, c: f64) -> Vec<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (mut t, mut d) = (0.0, Vec::new());
    loop {
        t += -(1.0 - rng.random::<f64>()).ln();
        if t > t_exp {
            return d;
        }
        let u: f64 = rng.random();
        let y = if xi == 0.0 {
            -(-u).ln_1p()
        } else {
            ((-u).ln_1p() * -xi).exp_m1() / xi
        };
        d.push(-c + y);
    }
}

#[test]
fn the_exponential_tail_interval_covers_a_known_rate_and_is_narrow() {
    // Exponential excesses (ξ = 0, σ = 1), c = 9: λ = e^(−9) ≈ 1.2e-4 per
    // unit time, far beyond the 400 exceedances of T = 4000. The interval
    // (exact for P_T given the threshold, Garwood for the count) covers λ
    // in ≥ 92% of 100 samples, 10λ in ≤ 5%, and is far narrower than the
    // free GPD's (median hi/lo below 12, against 70–100 with ξ free); the
    // likelihood-ratio test of ξ = 0 rejects at 5% in ≤ 12% of them.
    let (t_exp, c) = (4000.0, 9.0f64);
    let lambda = (-c).exp();
    let reps = 100u64;
    let out: Vec<(bool, bool, f64, f64)> = (0..reps)
        .into_par_iter()
        .map(|r| {
            let d = poisson_distances(7000 + r, t_exp, 0.0, c);
            let e = tail_rate(&d, t_exp, 0.1, TailModel::Exponential).unwrap();
            let f = e.fit.as_ref().unwrap();
            assert_eq!(f.xi, 0.0);
            let (lo, hi) = e.rate_interval;
            assert!(lo <= e.rate && e.rate <= hi);
            (
                lo <= lambda && lambda <= hi,
                lo <= 10.0 * lambda && 10.0 * lambda <= hi,
                hi / lo,
                e.exponential_p_value.unwrap(),
            )
        })
        .collect();
    let n = reps as f64;
    let cover = out.iter().filter(|o| o.0).count() as f64 / n;
    let cover10 = out.iter().filter(|o| o.1).count() as f64 / n;
    let rejected = out.iter().filter(|o| o.3 < 0.05).count() as f64 / n;
    let mut widths: Vec<f64> = out.iter().map(|o| o.2).collect();
    widths.sort_by(f64::total_cmp);
    let median = widths[widths.len() / 2];
    eprintln!("coverage {cover} (10x: {cover10}), median hi/lo {median}, rejected {rejected}");
    assert!(cover >= 0.92, "coverage {cover}");
    assert!(cover10 <= 0.05, "{cover10}");
    assert!(median < 12.0, "{median}");
    assert!(rejected <= 0.12, "{rejected}");
}

#[test]
fn the_shape_test_rejects_a_bounded_tail() {
    // GPD(ξ = −0.25) excesses: 400 exceedances put ξ̂ some 6 standard
    // errors below 0, so the likelihood-ratio test rejects ξ = 0 at 1% in
    // at least 9 of 10 samples.
    let rejected = (0..10u64)
        .filter(|&r| {
            let d = poisson_distances(9000 + r, 4000.0, -0.25, 3.0);
            let e = tail_rate(&d, 4000.0, 0.1, TailModel::Exponential).unwrap();
            e.exponential_p_value.unwrap() < 0.01
        })
        .count();
    assert!(rejected >= 9, "{rejected}");
}

#[test]
fn the_energy_metric_of_a_rayleigh_rate_has_an_exponential_tail() {
    // v Rayleigh (σ_v = 1) at the upcrossings, v_c fixed at 4.5: the
    // energy metric d = (v² − v_c²)/2 is exactly exponential above any
    // threshold, so the free GPD fit finds ξ near 0 and the exponential
    // tail extrapolates to P(v > v_c) = e^(−v_c²/2) ≈ 4.0e-5 within its
    // interval; the roll-rate metric's free fit finds ξ clearly < 0.
    let mut rng = ChaCha8Rng::seed_from_u64(31);
    let v_c = 4.5;
    let v: Vec<f64> = (0..20_000)
        .map(|_| (-2.0 * (1.0 - rng.random::<f64>()).ln()).sqrt())
        .collect();
    let of = |m: Metric| v.iter().map(|&x| m.distance(x, v_c)).collect::<Vec<_>>();
    let (de, dr) = (of(Metric::Energy), of(Metric::RollRate));
    assert!(de.iter().zip(&dr).all(|(a, b)| (*a > 0.0) == (*b > 0.0)));
    let t = 20_000.0;
    let e = tail_rate(&de, t, 0.1, TailModel::Exponential).unwrap();
    let p_true = (-0.5 * v_c * v_c).exp();
    assert!(
        e.p_interval.0 <= p_true && p_true <= e.p_interval.1,
        "{:?}",
        e.p_interval
    );
    assert!(e.exponential_p_value.unwrap() > 0.01);
    let free_e = tail_rate(&de, t, 0.1, TailModel::Gpd).unwrap();
    let free_r = tail_rate(&dr, t, 0.1, TailModel::Gpd).unwrap();
    let (xe, xr) = (free_e.fit.unwrap().xi, free_r.fit.unwrap().xi);
    eprintln!("xi energy {xe}, xi roll rate {xr}");
    assert!(xe.abs() < 0.06, "{xe}");
    assert!(xr < -0.08, "{xr}");
}

#[test]
fn the_energy_at_the_upcrossings_is_exponential_with_the_fokker_planck_scale() {
    // ẍ + 2ζẋ + x − x² = f, f broadband (200 components on [0.2, 3.0],
    // wide enough for the roll's response and its second harmonic; a
    // narrower band feeds the nonlinear roll's harmonics less, and its
    // energies come out lower): the stationary density is
    // ∝ e^(−E/D), E = ẋ²/2 + V(x), D = πS0/(4ζ) (as in the Fokker–Planck
    // test of the Monte Carlo), so at the upcrossings of x_s the rate is
    // Rayleigh and v²/2 is exponential with mean D. Then the tail of the
    // energy distance d = (v² − v_c²)/2 has the same scale: the
    // exponential fit's σ is D too. (The roll-rate metric's σ is of the
    // order of √D, 10 times larger: it fails this.)
    use super::super::synthesis::RecordPlan;
    use super::super::{ForcingSpectrum, Realisation, RealisationOptions};
    let model = Model::escape(0.05, 0.0, 1.0).unwrap();
    let (band, s0) = ((0.2, 3.0), 0.0008);
    let d_fp = std::f64::consts::PI * s0 / (4.0 * 0.05);
    let fs = ForcingSpectrum::band(band.0, band.1, s0).unwrap();
    // Rayleigh amplitudes: an exactly Gaussian forcing (equal amplitudes
    // give a lighter tail: the few components within the resonance make
    // the envelope's largest values rarer than Rayleigh's).
    let mut ro = RealisationOptions::new(200, band).unwrap();
    ro.amplitudes = super::super::Amplitudes::Rayleigh;
    let n_real = 120;
    let mut o = SplitTimeOptions::new(&model, 0.3, 1000.0 * std::f64::consts::TAU).unwrap();
    o.start = RareStart::StepEnd;
    o.bisection_steps = 20;
    o.metric = Metric::Energy;
    o.tail = TailModel::Exponential;
    let steps = ((o.transient + o.duration) / o.step).ceil() as usize;
    let plan = RecordPlan::new(0.5 * o.step, 2 * steps + 2).unwrap();
    let records = (0..n_real as u64)
        .into_par_iter()
        .map(|i| plan.record(&Realisation::draw(&fs, &ro, i)?))
        .collect::<Result<Vec<_>>>()
        .unwrap();
    let exc = |i: usize| {
        let r = &records[i];
        move |t: f64| r.eval(t)
    };
    let nr = non_rare(&model, exc, n_real, &o).unwrap();
    let n = nr.upcrossings.len() as f64;
    let mean_e = nr.upcrossings.iter().map(|u| 0.5 * u.v * u.v).sum::<f64>() / n;
    // The mean of n exponentials has a relative sd of 1/√n (about 1.2%
    // here: 5% is 4 sd; equal amplitudes come out 10% low).
    eprintln!("N_up {n}, mean v^2/2 {mean_e:e} vs D {d_fp:e}");
    assert!(n > 1000.0, "{n}");
    assert!((mean_e / d_fp - 1.0).abs() < 0.05, "{mean_e} vs {d_fp}");
    let r = estimate(&model, exc, n_real, &o, &nr).unwrap();
    let f = r.tail.fit.as_ref().unwrap();
    let free = {
        let mut og = o;
        og.tail = TailModel::Gpd;
        estimate(&model, exc, n_real, &og, &nr)
            .unwrap()
            .tail
            .fit
            .unwrap()
    };
    eprintln!(
        "sigma {:e}, p(xi = 0) {:?}; free GPD xi {} sigma {:e}",
        f.sigma, r.tail.exponential_p_value, free.xi, free.sigma
    );
    // The tail's scale is D's (11% above it measured: v_c varies, and the
    // free shape is ξ ≈ −0.09, a little lighter than exponential, so the
    // exponential tail errs on the high side).
    assert!((f.sigma / d_fp - 1.0).abs() < 0.25, "{} vs {d_fp}", f.sigma);
    assert!(free.xi.abs() < 0.2, "{}", free.xi);
}
