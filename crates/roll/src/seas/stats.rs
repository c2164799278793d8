//! Rate intervals and the linear-response formulas the Monte Carlo is
//! checked against.
//!
//! - **Exact Poisson interval** (Garwood 1936): for k events in an exposure
//!   T, the two-sided 1 − α interval of the rate λ is
//!   [G⁻¹(α/2; k)/T, G⁻¹(1 − α/2; k + 1)/T] with G⁻¹(p; s) the quantile of
//!   the Gamma(shape s, rate 1) distribution, equivalently
//!   [χ²(α/2; 2k)/(2T), χ²(1 − α/2; 2k + 2)/(2T)]; the lower end is 0 when
//!   k = 0. The Gamma quantile is `statrs`'s.
//! - **Between-realisation interval**: realisations are independent, so a
//!   per-realisation quantity q_i with weights w_i (its exposure) has the
//!   ratio estimate q̄ = Σw_i q_i/Σw_i and the standard error
//!   √(n/(n − 1)·Σw_i²(q_i − q̄)²)/Σw_i, and the interval q̄ ± z·se
//!   (z = 1.96 for 95%: a normal approximation, valid for many realisations).
//! - **The linear response** of ẍ + 2ζẋ + x = F(τ): |H(Ω)|² =
//!   1/((1 − Ω²)² + (2ζΩ)²), the response spectrum S_x = S_F·|H|², its
//!   moments m_n = ∫ Ω^n·S_x dΩ, the variance m0 and **Rice's formula** for
//!   the mean upcrossing rate of a level a by a stationary Gaussian process
//!   of zero mean: ν(a) = (1/2π)·√(m2/m0)·exp(−a²/(2m0)) per unit τ.

use crate::error::{Result, RollError, positive};
use serde::{Deserialize, Serialize};
use statrs::distribution::{ContinuousCDF, Gamma};

/// The confidence level of every interval here.
pub const CONFIDENCE: f64 = 0.95;

/// The normal quantile z for the two-sided 95% interval.
pub const Z95: f64 = 1.959_963_984_540_054;

/// The q-quantile of the Gamma(shape, rate 1) distribution, 0 < q < 1.
pub fn gamma_quantile(shape: f64, q: f64) -> Result<f64> {
    positive("Gamma shape", shape)?;
    if !(q > 0.0 && q < 1.0) {
        return Err(RollError::InvalidParameter {
            name: "quantile level",
            reason: format!("must be in (0, 1), got {q}"),
        });
    }
    let g = Gamma::new(shape, 1.0).map_err(|e| RollError::InvalidParameter {
        name: "Gamma shape",
        reason: e.to_string(),
    })?;
    Ok(g.inverse_cdf(q))
}

/// A rate from an event count over an exposure, with its exact Poisson
/// interval. `rate` is `None` when no event was seen: then only the upper
/// bound says anything, and the rate is never reported as 0.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RateEstimate {
    /// Events observed.
    pub count: u64,
    /// The exposure (in the unit the rate is per).
    pub exposure: f64,
    /// count/exposure, or `None` when count = 0.
    pub rate: Option<f64>,
    /// The lower end of the 95% interval (0 when count = 0).
    pub lower: f64,
    /// The upper end of the 95% interval.
    pub upper: f64,
}

impl RateEstimate {
    /// The estimate for `count` events over `exposure` > 0.
    pub fn poisson(count: u64, exposure: f64) -> Result<Self> {
        positive("exposure", exposure)?;
        let a = 1.0 - CONFIDENCE;
        let k = count as f64;
        let lower = if count == 0 {
            0.0
        } else {
            gamma_quantile(k, 0.5 * a)? / exposure
        };
        let upper = gamma_quantile(k + 1.0, 1.0 - 0.5 * a)? / exposure;
        Ok(Self {
            count,
            exposure,
            rate: (count > 0).then(|| k / exposure),
            lower,
            upper,
        })
    }

    /// The same estimate per another unit: exposure divided and rates
    /// multiplied by `factor` (e.g. 3600·ω0 turns a rate per unit τ into
    /// one per hour).
    pub fn scaled(&self, factor: f64) -> Self {
        Self {
            count: self.count,
            exposure: self.exposure / factor,
            rate: self.rate.map(|r| r * factor),
            lower: self.lower * factor,
            upper: self.upper * factor,
        }
    }

    /// P(at least one event within `t`) = 1 − exp(−λt) at the estimate and
    /// at the ends of its interval: (estimate or `None`, lower, upper).
    pub fn probability_within(&self, t: f64) -> (Option<f64>, f64, f64) {
        let p = |l: f64| -(-l * t).exp_m1();
        (self.rate.map(p), p(self.lower), p(self.upper))
    }
}

/// A mean over independent realisations with its 95% interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Estimate {
    /// The (weighted) mean.
    pub value: f64,
    /// Its standard error.
    pub std_error: f64,
    /// value − 1.96·se.
    pub lower: f64,
    /// value + 1.96·se.
    pub upper: f64,
}

impl Estimate {
    /// The ratio estimate of weighted values (w_i, q_i); the standard error
    /// is NaN for fewer than two (the Monte Carlo refuses such runs).
    pub fn weighted(values: &[(f64, f64)]) -> Self {
        let sw: f64 = values.iter().map(|(w, _)| w).sum();
        let value = values.iter().map(|(w, q)| w * q).sum::<f64>() / sw;
        let n = values.len() as f64;
        let se = if values.len() < 2 {
            f64::NAN
        } else {
            let s2: f64 = values.iter().map(|(w, q)| (w * (q - value)).powi(2)).sum();
            (n / (n - 1.0) * s2).sqrt() / sw
        };
        Self {
            value,
            std_error: se,
            lower: value - Z95 * se,
            upper: value + Z95 * se,
        }
    }

    /// Whether `x` lies within the interval.
    pub fn contains(&self, x: f64) -> bool {
        x >= self.lower && x <= self.upper
    }
}

/// |H(Ω)|² = 1/((k − Ω²)² + (cΩ)²) of ẍ + c·ẋ + k·x = F (c = 2ζ, k = 1 in
/// the scaled equation).
pub fn linear_gain_squared(omega: f64, c: f64, k: f64) -> f64 {
    let re = k - omega * omega;
    let im = c * omega;
    1.0 / (re * re + im * im)
}

/// Rice's mean upcrossing rate of level `a` (per unit time) by a zero-mean
/// stationary Gaussian process with spectral moments m0 and m2.
pub fn rice_rate(a: f64, m0: f64, m2: f64) -> f64 {
    (m2 / m0).sqrt() / std::f64::consts::TAU * (-a * a / (2.0 * m0)).exp()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn poisson_interval_matches_independent_values() {
        // Garwood's interval from scipy 1.x, computed independently:
        // `chi2.ppf(0.025, 2k)/2, chi2.ppf(0.975, 2k + 2)/2`; k = 0 gives
        // chi2.ppf(0.975, 2)/2 = 3.6888794541 = −ln 0.025.
        let r0 = RateEstimate::poisson(0, 1.0).unwrap();
        assert_eq!(r0.rate, None);
        assert_eq!(r0.lower, 0.0);
        assert!((r0.upper - 3.688_879_454_1).abs() < 1e-9);
        assert!((r0.upper + (0.025f64).ln()).abs() < 1e-12);
        let cases = [
            (5u64, 1.623_486_390_1, 11.668_332_079_3),
            (50, 37.110_963_737_5, 65.918_766_664_3),
        ];
        for (k, lo, hi) in cases {
            let r = RateEstimate::poisson(k, 2.0).unwrap();
            assert!(
                (r.lower * 2.0 - lo).abs() < 1e-8,
                "k={k} lower {}",
                r.lower * 2.0
            );
            assert!(
                (r.upper * 2.0 - hi).abs() < 1e-8,
                "k={k} upper {}",
                r.upper * 2.0
            );
            assert_eq!(r.rate, Some(k as f64 / 2.0));
        }
        assert!(RateEstimate::poisson(3, 0.0).is_err());
        assert!(RateEstimate::poisson(3, f64::NAN).is_err());
    }

    #[test]
    fn scaled_rates_and_probabilities() {
        let r = RateEstimate::poisson(4, 1000.0).unwrap();
        let h = r.scaled(3600.0 * 0.5);
        assert!((h.rate.unwrap() - 4.0 / 1000.0 * 1800.0).abs() < 1e-12);
        assert!((h.exposure - 1000.0 / 1800.0).abs() < 1e-12);
        let (p, lo, hi) = r.probability_within(100.0);
        assert!((p.unwrap() - (1.0 - (-0.4f64).exp())).abs() < 1e-15);
        assert!(lo < p.unwrap() && p.unwrap() < hi);
        let (p0, lo0, hi0) = RateEstimate::poisson(0, 10.0)
            .unwrap()
            .probability_within(1.0);
        assert!(p0.is_none() && lo0 == 0.0 && hi0 > 0.0);
    }

    #[test]
    fn weighted_estimate_of_equal_weights_is_the_sample_mean() {
        let v: Vec<(f64, f64)> = [1.0, 2.0, 3.0, 4.0].iter().map(|&q| (1.0, q)).collect();
        let e = Estimate::weighted(&v);
        assert_eq!(e.value, 2.5);
        // Sample standard deviation √(5/3) over √4.
        assert!((e.std_error - (5.0f64 / 3.0).sqrt() / 2.0).abs() < 1e-15);
        assert!(e.contains(2.0) && !e.contains(4.0));
    }

    #[test]
    fn rice_rate_at_zero_is_the_zero_crossing_frequency() {
        // A single sinusoid's spectral moments m2/m0 = Ω²: ν(0) = Ω/2π.
        assert!((rice_rate(0.0, 2.0, 2.0 * 0.81) - 0.9 / std::f64::consts::TAU).abs() < 1e-15);
        assert!((linear_gain_squared(1.0, 0.1, 1.0) - 100.0).abs() < 1e-12);
        assert!((linear_gain_squared(0.0, 0.1, 1.0) - 1.0).abs() < 1e-15);
    }
}
