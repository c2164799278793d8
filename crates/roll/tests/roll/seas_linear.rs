//! Linear roll in irregular seas, ẍ + 2ζẋ + x = F(τ), against its closed
//! forms: the variance ∫ S_F |H|² dΩ and Rice's upcrossing rates, for
//! forcing derived from an ITTC (Bretschneider) and a JONSWAP sea; the
//! convergence in the number of components and in the time step.

use capsize_roll::model::{Damping, Forcing, Model, Polynomial, Restoring};
use capsize_roll::seas::monte_carlo::{self, trajectory};
use capsize_roll::seas::stats::{linear_gain_squared, rice_rate};
use capsize_roll::seas::{
    Amplitudes, ForcingSpectrum, MonteCarloOptions, Realisation, RealisationOptions, SeaSpectrum,
    SlopeCoefficient, Start,
};
use std::f64::consts::TAU;

const ZETA: f64 = 0.1;

fn linear() -> Model {
    Model::new(
        Restoring::Polynomial(Polynomial::scaled(vec![0.0, 1.0]).unwrap()),
        Damping::linear_ratio(ZETA),
        0.0,
        Forcing {
            f: 0.0,
            omega: 1.0,
            psi0: 0.0,
        },
    )
    .unwrap()
}

/// A ship of natural period 10 s and φ_v = 0.8 rad, r = 1.
fn forcing_of(sea: SeaSpectrum) -> ForcingSpectrum {
    ForcingSpectrum::from_sea(sea, TAU / 10.0, 0.8, SlopeCoefficient::Constant(1.0)).unwrap()
}

fn h2(w: f64) -> f64 {
    linear_gain_squared(w, 2.0 * ZETA, 1.0)
}

/// The response moments m0, m2 over the band.
fn response_moments(fs: &ForcingSpectrum, band: (f64, f64)) -> (f64, f64) {
    (
        fs.integrate(band.0, band.1, 0, &h2),
        fs.integrate(band.0, band.1, 2, &h2),
    )
}

fn check_sea(name: &str, fs: ForcingSpectrum) {
    let band = fs.default_band().unwrap();
    let (m0, m2) = response_moments(&fs, band);
    let sigma = m0.sqrt();
    // Sea states that roll the ship by a few degrees: σ of 0.02..0.2 in x.
    assert!(sigma > 0.01 && sigma < 0.3, "{name}: σ = {sigma}");
    let mut ro = RealisationOptions::new(200, band).unwrap();
    ro.seed = 99;
    let model = linear();
    // Variance, deterministic amplitudes, from rest after 20 periods.
    let mut o = MonteCarloOptions::new(ro, 64, 250.0);
    o.levels = vec![0.0, sigma, 2.0 * sigma];
    let r = monte_carlo::run(&model, &fs, &o, None, None).unwrap();
    // Within 3 standard errors (the 99.7% interval; the 95% interval
    // misses 1 in 20 seeds by design), which are tight enough to see a
    // wrong answer: 3 se < 3% of m0.
    let v = r.variance;
    assert!(
        (v.value - m0).abs() < 3.0 * v.std_error,
        "{name}: variance {v:?} vs {m0}"
    );
    assert!(3.0 * v.std_error < 0.03 * m0, "{name}: {v:?}");
    let mean = r.mean;
    assert!(mean.value.abs() < 4.0 * mean.std_error && mean.value.abs() < 1e-3 * sigma);
    assert_eq!(r.capsize.count, 0);
    // Rice's formula, with Rayleigh amplitudes (exactly Gaussian), from the
    // linear stationary state with no transient.
    let mut o = o.clone();
    o.realisation.amplitudes = Amplitudes::Rayleigh;
    o.start = Start::LinearStationary;
    o.transient_periods = 0.0;
    // Rayleigh amplitudes make each realisation's variance random (the
    // record is not ergodic), so many shorter realisations.
    o.realisations = 320;
    o.exposure_periods = 60.0;
    let r = monte_carlo::run(&model, &fs, &o, None, None).unwrap();
    let v = r.variance;
    assert!(
        (v.value - m0).abs() < 3.0 * v.std_error,
        "{name}: {v:?} vs {m0}"
    );
    for lc in &r.upcrossings {
        let want = rice_rate(lc.level, m0, m2);
        let b = lc.rate_between;
        // Upcrossings are counted between samples one step apart, which
        // misses excursions above a that start and end within a step:
        // against 160 steps per period, about 1% at a = σ for the
        // broadband ITTC response at 40 steps; allowed for as 1.5%.
        assert!(
            (b.value - want).abs() < 3.0 * b.std_error + 0.015 * want,
            "{name}: a = {}: {b:?} vs Rice {want}",
            lc.level
        );
        assert!(
            3.0 * b.std_error < 0.1 * want,
            "{name}: a = {}: {b:?}",
            lc.level
        );
        // The Poisson interval of the pooled count says the same.
        let p = lc.rate;
        assert!(p.rate.is_some() && p.lower < p.upper);
    }
    // Upcrossings of 2σ are rarer than of σ by about e^(−3/2).
    let (n1, n2) = (r.upcrossings[1].rate.count, r.upcrossings[2].rate.count);
    assert!(n2 < n1 && n1 > 1000);
}

#[test]
fn linear_roll_in_an_ittc_sea_matches_variance_and_rice() {
    check_sea(
        "ITTC",
        forcing_of(SeaSpectrum::bretschneider_tz(4.0, 8.0).unwrap()),
    );
}

#[test]
fn linear_roll_in_a_jonswap_sea_matches_variance_and_rice() {
    check_sea(
        "JONSWAP",
        forcing_of(SeaSpectrum::jonswap(4.0, 11.0, 3.3).unwrap()),
    );
}

#[test]
fn the_realised_variance_converges_in_the_number_of_components() {
    // The variance of a realisation's lines, Σ A_j²|H_j|²/2, is unbiased
    // for m0 at every N, and its spread across realisations falls as
    // N^(−3/2) (stratified sampling of a smooth integrand).
    let fs = forcing_of(SeaSpectrum::jonswap(4.0, 11.0, 3.3).unwrap());
    let band = fs.default_band().unwrap();
    let (m0, _) = response_moments(&fs, band);
    let spread = |n: usize| {
        let ro = RealisationOptions::new(n, band).unwrap();
        let vals: Vec<f64> = (0..400)
            .map(|i| {
                let r = Realisation::draw(&fs, &ro, i).unwrap();
                (0..r.len())
                    .map(|j| 0.5 * r.amplitude[j].powi(2) * h2(r.omega[j]))
                    .sum()
            })
            .collect();
        let mean = vals.iter().sum::<f64>() / vals.len() as f64;
        let sd = (vals.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / 399.0).sqrt();
        (mean, sd)
    };
    let (m50, s50) = spread(50);
    let (m200, s200) = spread(200);
    assert!((m50 - m0).abs() < 4.0 * s50 / 20.0, "{m50} vs {m0}");
    assert!((m200 - m0).abs() < 4.0 * s200 / 20.0, "{m200} vs {m0}");
    let ratio = s50 / s200;
    assert!(
        ratio > 5.0 && ratio < 12.0,
        "spread ratio {ratio} (8 expected)"
    );
}

#[test]
fn the_kernel_converges_at_fourth_order_to_the_exact_linear_response() {
    // From the linear stationary state the exact solution is the steady
    // response x(τ) = Σ A_j|H_j| cos(Ω_j τ + ψ_j − arg H_j), all τ.
    let fs = forcing_of(SeaSpectrum::bretschneider_tz(4.0, 8.0).unwrap());
    let band = fs.default_band().unwrap();
    let ro = RealisationOptions::new(100, band).unwrap();
    let r = Realisation::draw(&fs, &ro, 5).unwrap();
    let model = linear();
    let y0 = r.linear_state(2.0 * ZETA, 1.0);
    let periods = 30;
    let exact = |tau: f64| -> f64 {
        (0..r.len())
            .map(|j| {
                let w = r.omega[j];
                let lag = (2.0 * ZETA * w).atan2(1.0 - w * w);
                r.amplitude[j] * h2(w).sqrt() * (w * tau + r.phase[j] - lag).cos()
            })
            .sum()
    };
    let err = |n: usize| {
        let h = TAU / n as f64;
        let t = trajectory(&model, &r, h, periods * n, y0, (-1e6, 1e6)).unwrap();
        let mut e: f64 = 0.0;
        for k in (0..t.x.len()).step_by(n) {
            e = e.max((t.x[k] - exact(k as f64 * h)).abs());
        }
        e
    };
    let (e20, e40, e80) = (err(20), err(40), err(80));
    let sigma = fs.integrate(band.0, band.1, 0, &h2).sqrt();
    assert!(e40 < 2e-3 * sigma, "error at 40 steps per period: {e40:e}");
    for (a, b) in [(e20, e40), (e40, e80)] {
        let order = (a / b).log2();
        assert!((3.5..4.6).contains(&order), "order {order}: {a:e} -> {b:e}");
    }
}
