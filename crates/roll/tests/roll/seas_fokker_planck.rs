//! A hardening restoring curve R = x + x³ under broadband forcing, against
//! the stationary Fokker–Planck density.
//!
//! For ẍ + 2ζẋ + R(x) = F(τ) with F white noise of one-sided level S0 per
//! unit Ω, the two-sided density is S0/2, so the autocorrelation is
//! E[F(τ)F(τ + s)] = ∫ (S0/2)·e^(iΩs) dΩ over all Ω = π·S0·δ(s): F = √(πS0)·ξ
//! with ξ unit white noise. The Itô system dx = v dτ,
//! dv = (−2ζv − R(x)) dτ + √(πS0) dW has the stationary density
//! p(x, v) ∝ exp(−(v²/2 + V(x))/D) with D = σ²/(2γ) = πS0/(2·2ζ) = πS0/(4ζ)
//! (γ = 2ζ, σ² = πS0). Check: for R = x it gives Var x = D = πS0/(4ζ), which
//! is S0·∫₀^∞ |H|² dΩ = S0·π/(2·2ζ). x and v are independent, v ~ N(0, D),
//! and the upcrossing rate of a is Rice's
//! ν(a) = p_x(a)·E[v⁺] = p_x(a)·√(D/2π), p_x(a) = exp(−V(a)/D)/Z,
//! Z = ∫ exp(−V/D) dx.

use capsize_roll::model::{Damping, Forcing, Model, Polynomial, Restoring};
use capsize_roll::quadrature::gauss_legendre_unit;
use capsize_roll::seas::monte_carlo;
use capsize_roll::seas::stats::{linear_gain_squared, rice_rate};
use capsize_roll::seas::{
    Amplitudes, ForcingSpectrum, MonteCarloOptions, RealisationOptions, Start, Synthesis,
};
use std::f64::consts::{PI, TAU};

const ZETA: f64 = 0.1;
/// The band of the (band-limited) white noise.
const BAND: (f64, f64) = (0.01, 10.0);

fn model(coeffs: Vec<f64>) -> Model {
    Model::new(
        Restoring::Polynomial(Polynomial::scaled(coeffs).unwrap()),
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

/// ∫ f over [a, b] by 16-point Gauss–Legendre on 400 panels.
fn quad(f: impl Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    let (x, w) = gauss_legendre_unit(16);
    let h = (b - a) / 400.0;
    (0..400)
        .map(|p| {
            let lo = a + p as f64 * h;
            x.iter()
                .zip(&w)
                .map(|(u, wt)| wt * h * f(lo + u * h))
                .sum::<f64>()
        })
        .sum()
}

#[test]
fn the_diffusion_constant_is_right_for_linear_restoring() {
    // D = πS0/(4ζ) against the linear response's variance S0·∫|H|² dΩ,
    // integrated independently over (0, 200) (the tail beyond holds
    // S0/(3·200³)).
    let s0 = 0.03;
    let var = s0 * quad(|w| linear_gain_squared(w, 2.0 * ZETA, 1.0), 0.0, 200.0);
    assert!((var - PI * s0 / (4.0 * ZETA)).abs() < 1e-6 * var, "{var}");
}

#[test]
fn hardening_upcrossings_follow_the_fokker_planck_density() {
    let d = 0.25;
    let s0 = 4.0 * ZETA * d / PI;
    let hard = model(vec![0.0, 1.0, 0.0, 1.0]);
    let pot = |x: f64| 0.5 * x * x + 0.25 * x.powi(4);
    let z = quad(|x| (-pot(x) / d).exp(), -6.0, 6.0);
    let px = |a: f64| (-pot(a) / d).exp() / z;
    let nu = |a: f64| px(a) * (d / TAU).sqrt();
    let var_fp = quad(|x| x * x * px(x), -6.0, 6.0);

    let fs = ForcingSpectrum::band(BAND.0, BAND.1, s0).unwrap();
    // Rayleigh amplitudes make the forcing exactly Gaussian over the
    // ensemble, as the Fokker-Planck density assumes (deterministic ones
    // thin the tails: with 400 components, the rate of a = 1.2 came out 21%
    // low); each realisation's variance is then random, so many short ones.
    let mut ro = RealisationOptions::new(400, BAND).unwrap();
    ro.amplitudes = Amplitudes::Rayleigh;
    ro.seed = 4321;
    // From the linear stationary state, 10 periods of transient suffice.
    let mut o = MonteCarloOptions::new(ro, 1024, 20.0);
    o.start = Start::LinearStationary;
    o.transient_periods = 10.0;
    o.steps_per_period = 80;
    // The phasors: the band starts far below an FFT record's grid spacing
    // 2π/T_rec of these short realisations.
    o.synthesis = Synthesis::Phasors;
    o.levels = vec![0.0, 0.5, 1.0];
    let r = monte_carlo::run(&hard, &fs, &o, None, None).unwrap();
    assert_eq!(r.capsize.count, 0);
    // Allowance for the band limit (the velocity variance above Ω = 10,
    // ≈ 1.3% of D, costs ≈ 0.6% of ν; with the band to Ω = 20 the rate of
    // a = 1 rose by 0.9%) and the sampling of crossings.
    let allow = 0.03;
    let v = r.variance;
    assert!(
        (v.value - var_fp).abs() < 3.0 * v.std_error + allow * var_fp,
        "variance {v:?} vs Fokker-Planck {var_fp}"
    );
    for lc in &r.upcrossings {
        let want = nu(lc.level);
        let b = lc.rate_between;
        assert!(
            (b.value - want).abs() < 3.0 * b.std_error + allow * want,
            "a = {}: {b:?} vs Fokker-Planck {want}",
            lc.level
        );
        assert!(3.0 * b.std_error < 0.12 * want, "a = {}: {b:?}", lc.level);
    }
    // The check has teeth: the linear oscillator of the same D (Gaussian,
    // Var x = D) would cross a = 1 2.4 times as often.
    let top = r.upcrossings.last().unwrap();
    let linear = rice_rate(top.level, d, d);
    assert!(
        linear > 2.0 * top.rate_between.upper,
        "{linear} vs {:?}",
        top.rate_between
    );
}
