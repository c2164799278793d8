//! Wind over the sea (`capsize_roll::seas::wind`): the Davenport spectrum
//! integrates to its stated variance 6κU10² (by quadrature in log f, not by
//! its closed form), the wind tied to Hs gives back the Pierson–Moskowitz
//! sea of that Hs (by the spectrum's own moments), and under a mean heeling
//! B with gusts and waves the Monte Carlo mean roll is the static heel of
//! the roll model, R(x_s) = B, found here by bisection, within its interval.

use capsize_roll::model::{Damping, Forcing, Model, Polynomial, Restoring};
use capsize_roll::seas::monte_carlo;
use capsize_roll::seas::wind::{Davenport, GustForcing, pm_wind_speed_19_5, u10_of_u19_5};
use capsize_roll::seas::{ForcingSpectrum, MonteCarloOptions, RealisationOptions, SeaSpectrum};

/// ∫ S(f) df = ∫ S(e^s)·e^s ds by the trapezoid rule in s over
/// [−40, 15] (the integrand decays as e^{2s} below and e^{−2s/3} above).
fn integral_log(s: impl Fn(f64) -> f64) -> f64 {
    let (a, b, n) = (-40.0f64, 15.0f64, 200_000);
    let h = (b - a) / n as f64;
    (0..=n)
        .map(|k| {
            let t = a + k as f64 * h;
            let w = if k == 0 || k == n { 0.5 } else { 1.0 };
            w * s(t.exp()) * t.exp()
        })
        .sum::<f64>()
        * h
}

#[test]
fn davenport_integrates_to_its_variance_per_hz_and_per_rad_s() {
    for (u, kappa) in [(10.0, 0.003), (25.0, 0.005), (40.0, 0.0015)] {
        let d = Davenport::new(u, kappa).unwrap();
        let want = 6.0 * kappa * u * u;
        assert!((d.variance() - want).abs() <= 1e-15 * want);
        // The upper tail beyond e^15 Hz holds ≈ 4κU²·(3/2)·(L f/U)^(-2/3).
        let hz = integral_log(|f| d.density_hz(f));
        let rad = integral_log(|w| d.density(w));
        assert!((hz / want - 1.0).abs() < 1e-4, "{hz} {want}");
        assert!((rad / want - 1.0).abs() < 1e-4, "{rad} {want}");
        // The peak of f·S_u is at x = L f/U = √3 (d/dx of x²(1+x²)^{-4/3} = 0).
        let fs = |f: f64| f * d.density_hz(f);
        let fp = 3f64.sqrt() * u / 1200.0;
        assert!(fs(fp) > fs(fp * 1.01) && fs(fp) > fs(fp * 0.99));
    }
    assert!(Davenport::new(0.0, 0.003).is_err());
    assert!(Davenport::new(10.0, 0.0).is_err());
    assert!(Davenport::new(10.0, 0.5).is_err());
    assert!(Davenport::new(f64::NAN, 0.003).is_err());
    assert_eq!(Davenport::new(10.0, 0.003).unwrap().density_hz(-1.0), 0.0);
}

#[test]
fn the_wind_tied_to_hs_raises_the_pierson_moskowitz_sea_of_that_hs() {
    for hs in [2.0, 5.5, 12.0] {
        let u = pm_wind_speed_19_5(hs).unwrap();
        let m = SeaSpectrum::pierson_moskowitz_wind(u).unwrap().moments();
        assert!(
            (16.0 * m.m0 / (hs * hs) - 1.0).abs() < 1e-6,
            "Hs {hs}: m0 {}",
            m.m0
        );
        // Hs ≈ 0.21·U²/g, the textbook rule.
        assert!((hs / (u * u / 9.80665) - 0.209).abs() < 1e-3);
    }
    // 1/7 power law: U10 < U19.5, and back up by (19.5/10)^(1/7).
    let u = 20.0;
    assert!((u10_of_u19_5(u) * (19.5f64 / 10.0).powf(1.0 / 7.0) - u).abs() < 1e-12);
    assert!(pm_wind_speed_19_5(0.0).is_err());
}

#[test]
fn with_wind_the_mean_roll_is_the_static_heel_under_the_mean_lever() {
    // R = x − 4x³ (hilltops ±1/2), a steady heeling B, waves over a band
    // and the gusts of a 20 m/s wind; ω0 = 0.6 rad/s.
    let bias = 0.1;
    let (omega0, u10) = (0.6, 20.0);
    let r = |x: f64| x - 4.0 * x.powi(3);
    let model = Model::new(
        Restoring::Polynomial(Polynomial::new(vec![0.0, 1.0, 0.0, -4.0]).unwrap()),
        Damping::from_ratio(0.2, 0.0, 0.0),
        bias,
        Forcing {
            f: 0.0,
            omega: 1.0,
            psi0: 0.0,
        },
    )
    .unwrap();
    let gusts = GustForcing::new(Davenport::new(u10, 0.001).unwrap(), bias, omega0).unwrap();
    let waves = ForcingSpectrum::band(0.6, 1.5, 5e-6).unwrap();
    let fs = waves.clone().with_gusts(gusts);
    // The gusts add to the waves, Ω by Ω, and dominate here.
    for w in [0.7, 1.0, 1.4] {
        let want = waves.density(w) + gusts.density(w);
        assert_eq!(fs.density(w), want);
        assert!(gusts.density(w) > waves.density(w), "Ω = {w}");
    }
    assert_eq!(fs.default_band().unwrap(), (0.6, 1.5));
    let mut ro = RealisationOptions::new(60, (0.6, 1.5)).unwrap();
    ro.seed = 7;
    let mut o = MonteCarloOptions::new(ro, 64, 200.0);
    o.transient_periods = 20.0;
    let mc = monte_carlo::run(&model, &fs, &o, None, None).unwrap();
    assert_eq!(mc.capsize.count, 0);
    // The static heel: R(x_s) = B on (0, 1/√12), where R' > 0, by bisection.
    let (mut lo, mut hi) = (0.0f64, 1.0 / 12f64.sqrt());
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if r(mid) < bias {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let x_s = 0.5 * (lo + hi);
    // The mean of a weakly nonlinear response about it: E[R(x_s + y)] = B
    // gives R'·E[y] + R''·E[y²]/2 = 0 to second order, so the mean heel is
    // x_s − R''·σ²/(2R') (σ² the roll variance, a small correction here).
    let (r1, r2) = (1.0 - 12.0 * x_s * x_s, -24.0 * x_s);
    let var = mc.variance.value;
    let want = x_s - 0.5 * r2 * var / r1;
    let m = mc.mean;
    assert!(
        m.lower <= want && want <= m.upper,
        "{m:?} against {want} (x_s = {x_s})"
    );
    // The interval is tight enough to tell: the linear answer B/R'(0) = B
    // lies outside it, and the correction is small beside x_s − B.
    assert!(m.upper - m.lower < 0.2 * (x_s - bias), "{m:?}");
    assert!(m.lower > bias);
    assert!(want - x_s < 0.2 * (x_s - bias), "{want} {x_s}");
    assert!(var > 1e-5, "the roll is not still: {:?}", mc.variance);
}
