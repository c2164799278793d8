//! Grim's effective wave: the transfer function against a brute-force
//! least-squares fit of a cosine of the ship's length to a wave profile,
//! and the effective amplitude's standard deviation for narrow and broad
//! spectra.

use capsize_hydro::HydroError;
use capsize_hydro::wave::{WaveError, grim_effective_wave, grim_effective_wave_fn, grim_transfer};

const G: f64 = 9.80665;

/// The least-squares amplitude ζ of ζ·cos(2πx/L) fitted to cos(κx + ε) on
/// n equally spaced points over [−L/2, L/2] (normal equation of one
/// unknown).
fn fit(kappa: f64, eps: f64, l: f64, n: usize) -> f64 {
    let (mut num, mut den) = (0.0, 0.0);
    for i in 0..n {
        let x = -l / 2.0 + l * (i as f64 + 0.5) / n as f64;
        let c = (std::f64::consts::TAU * x / l).cos();
        num += (kappa * x + eps).cos() * c;
        den += c * c;
    }
    num / den
}

#[test]
fn transfer_function_is_the_least_squares_fit() {
    let l = 120.0;
    let kl = std::f64::consts::TAU / l;
    for ratio in [0.1, 0.5, 0.9, 0.999_999, 1.0, 1.000_01, 1.5, 2.0, 3.3] {
        for eps in [0.0, 0.7, 2.0] {
            for heading in [0.0, 180.0, 30.0] {
                // κ = k·cos β is the wave number along the ship.
                let k = ratio * kl / f64::cos(f64::to_radians(heading)).abs();
                let want = fit(ratio * kl, eps, l, 20_000);
                let got = grim_transfer(k, l, heading) * eps.cos();
                assert!(
                    (got - want).abs() < 1e-6,
                    "{ratio} {eps} {heading}: {got} {want}"
                );
            }
        }
    }
    assert!((grim_transfer(kl, l, 0.0) - 1.0).abs() < 1e-15);
    assert!(
        grim_transfer(kl, l, 90.0).abs() < 1e-12,
        "beam sea: no effective wave"
    );
}

#[test]
fn effective_amplitude_standard_deviation() {
    let l = 120.0;
    // A narrow spectrum at the frequency whose deep-water wave is L long:
    // σ_eff → √m0.
    let wl = (G * std::f64::consts::TAU / l).sqrt();
    let width = 1e-3 * wl;
    let s = |w: f64| 0.5 * (-0.5 * ((w - wl) / width).powi(2)).exp();
    let g =
        grim_effective_wave_fn(s, (wl - 10.0 * width, wl + 10.0 * width), 2001, l, 180.0).unwrap();
    assert!(
        (g.sigma_amplitude_m / g.m0_m2.sqrt() - 1.0).abs() < 1e-5,
        "{g:?}"
    );
    assert_eq!(g.sigma_height_m, 2.0 * g.sigma_amplitude_m);
    // A broad (Pierson–Moskowitz-like) sea: σ_eff below √m0, and zero in beam seas.
    let pm = |w: f64| {
        if w > 0.0 {
            0.78 / w.powi(5) * (-3.1 / (4.0f64.powi(2) * w.powi(4))).exp()
        } else {
            0.0
        }
    };
    let broad = grim_effective_wave_fn(pm, (0.05, 3.0), 3000, l, 0.0).unwrap();
    assert!(broad.sigma_amplitude_m > 0.0 && broad.sigma_amplitude_m < broad.m0_m2.sqrt());
    let beam = grim_effective_wave_fn(pm, (0.05, 3.0), 3000, l, 90.0).unwrap();
    assert!(beam.sigma_amplitude_m < 1e-6 * broad.sigma_amplitude_m);
    // Arrays: the same numbers.
    let w: Vec<f64> = (0..3000).map(|i| 0.05 + 2.95 * i as f64 / 2999.0).collect();
    let v: Vec<f64> = w.iter().map(|&x| pm(x)).collect();
    let a = grim_effective_wave(&w, &v, l, 0.0).unwrap();
    assert_eq!(a.sigma_amplitude_m, broad.sigma_amplitude_m);
    // Bad input.
    assert!(matches!(
        grim_effective_wave(&w, &v[..10], l, 0.0),
        Err(HydroError::InvalidParameter { .. })
    ));
    assert!(matches!(
        grim_effective_wave(&w, &v, -1.0, 0.0),
        Err(HydroError::InvalidParameter { .. })
    ));
    assert_eq!(
        grim_effective_wave(&w, &v, l, 360.0).unwrap_err(),
        HydroError::Wave(WaveError::Heading(360.0))
    );
    let mut bad = v.clone();
    bad[3] = f64::NAN;
    assert!(grim_effective_wave(&w, &bad, l, 0.0).is_err());
    bad[3] = -1.0;
    assert!(grim_effective_wave(&w, &bad, l, 0.0).is_err());
    let mut back = w.clone();
    back.swap(1, 2);
    assert!(grim_effective_wave(&back, &v, l, 0.0).is_err());
}
