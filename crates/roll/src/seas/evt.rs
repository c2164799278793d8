//! Extreme-value statistics: the generalised Pareto distribution (GPD)
//! fitted to the exceedances of a threshold, for the split-time method's
//! extrapolation of rare events.
//!
//! Above a threshold u the excess Y = X − u of X > u is taken as GPD(ξ, σ):
//!
//! ```text
//! P(Y > y) = (1 + ξ·y/σ)^(−1/ξ)   (e^(−y/σ) at ξ = 0),   1 + ξy/σ > 0,
//! ℓ(ξ, σ) = −n·ln σ − (1 + 1/ξ)·Σ ln(1 + ξ·y_i/σ).
//! ```
//!
//! **The fit** is the maximum-likelihood estimate by Grimshaw's (1993)
//! reduction to one dimension: with θ = ξ/σ, for fixed θ the likelihood is
//! maximised by ξ(θ) = (1/n)Σ ln(1 + θy_i) (so σ = ξ/θ), leaving the
//! profile ℓ*(θ) = −n·ln(ξ(θ)/θ) − n − n·ξ(θ) (→ −n·ln ȳ − n, the
//! exponential, at θ = 0). ℓ* is maximised over θ > −1/max y by a scan and
//! golden section ([`crate::numerics::minimise_scanned`]), restricted to
//! ξ ≥ −1 (the likelihood is unbounded below that).
//!
//! **The intervals** are the delta method (Wald) with the inverse expected
//! information of Smith (1985), valid for ξ > −0.5:
//! Var ξ̂ = (1 + ξ)²/n, Var σ̂ = 2σ²(1 + ξ)/n, Cov = −σ(1 + ξ)/n. The 95%
//! interval of a tail probability P(X > x | X > u) is the range of P over
//! the Wald ellipse (ϑ − ϑ̂)ᵀC⁻¹(ϑ − ϑ̂) ≤ χ²₁(0.95) = 3.841 of ϑ = (ξ, σ):
//! for a P linear in ϑ this is the delta-method interval ±1.96·√(∇Pᵀ C ∇P);
//! it also gives a sensible upper bound when x lies beyond the fitted
//! endpoint u − σ/ξ (ξ < 0), where the estimate is 0.
//!
//! **The profile-likelihood interval** of a tail probability p = P(X > x |
//! X > u), z = x − u > 0 ([`GpdFit::tail_profile_interval`]): p fixes the
//! scale for each shape, p = (1 + ξz/σ)^(−1/ξ) ⟺ σ(ξ; p) = ξ·z/(e^(ξL) − 1)
//! with L = −ln p > 0 (σ = z/L at ξ = 0; σ > 0 for every ξ since e^(ξL) − 1
//! has the sign of ξ), so the profile is ℓ_p(p) = max_ξ ℓ(ξ, σ(ξ; p)) over
//! ξ ∈ [−1, 5], and the interval is {p : 2(ℓ̂ − ℓ_p(p)) ≤ χ²₁(c)} (Wilks;
//! c the level), its ends found by bisection in ln p on each side of p̂.
//! Unlike the Wald ellipse it follows the likelihood's skew far out in the
//! tail (where ln p, not p, is near-linear in (ξ, σ)); its lower end is 0
//! when even p = 1e-300 is not rejected, its upper end 1 when p → 1 is not.

use super::stats::{CONFIDENCE, gamma_quantile};
use crate::error::{Result, RollError, finite};
use crate::numerics::{bisect, minimise_scanned};
use serde::Serialize;

/// The fewest exceedances a fit accepts.
pub const MIN_EXCEEDANCES: usize = 10;
/// χ²₁(0.95), the squared 97.5% normal quantile 1.959964².
pub const CHI2_1_95: f64 = 3.841_458_820_694_124;
/// The 97.5% standard normal quantile.
pub const Z_975: f64 = 1.959_963_984_540_054;

/// A generalised Pareto fit to the exceedances of a threshold.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GpdFit {
    /// The threshold u.
    pub threshold: f64,
    /// The number n of exceedances (data > u).
    pub exceedances: usize,
    /// The shape ξ.
    pub xi: f64,
    /// The scale σ.
    pub sigma: f64,
    /// The maximised log-likelihood ℓ(ξ̂, σ̂).
    pub log_likelihood: f64,
    /// The asymptotic covariance of (ξ̂, σ̂), row-major.
    pub covariance: [[f64; 2]; 2],
    /// The 95% (Wald) interval of ξ.
    pub xi_interval: (f64, f64),
    /// The 95% (Wald) interval of σ (its lower end kept > 0).
    pub sigma_interval: (f64, f64),
}

/// ln P(Y > y) for the excess y ≥ 0 of GPD(ξ, σ); −∞ beyond the endpoint.
fn log_tail(xi: f64, sigma: f64, y: f64) -> f64 {
    let a = y / sigma;
    if xi == 0.0 {
        -a
    } else if 1.0 + xi * a <= 0.0 {
        f64::NEG_INFINITY
    } else {
        -(xi * a).ln_1p() / xi
    }
}

/// The GPD log-likelihood ℓ(ξ, σ) of the excesses `y` (−∞ when a y lies
/// outside the support or σ ≤ 0).
pub fn log_likelihood(xi: f64, sigma: f64, y: &[f64]) -> f64 {
    if sigma.is_nan() || sigma <= 0.0 || !xi.is_finite() {
        return f64::NEG_INFINITY;
    }
    let n = y.len() as f64;
    if xi == 0.0 {
        return -n * sigma.ln() - y.iter().sum::<f64>() / sigma;
    }
    let mut s = 0.0;
    for &yi in y {
        let t = xi * yi / sigma;
        if 1.0 + t <= 0.0 {
            return f64::NEG_INFINITY;
        }
        s += t.ln_1p();
    }
    -n * sigma.ln() - (1.0 + 1.0 / xi) * s
}

/// Checks the excesses: at least [`MIN_EXCEEDANCES`], every one finite and
/// ≥ 0, not all zero.
fn check_excesses(y: &[f64]) -> Result<()> {
    if y.len() < MIN_EXCEEDANCES {
        return Err(RollError::InvalidParameter {
            name: "exceedances",
            reason: format!(
                "a GPD fit needs at least {MIN_EXCEEDANCES} exceedances of the threshold, got {}",
                y.len()
            ),
        });
    }
    for &v in y {
        if !v.is_finite() || v < 0.0 {
            return Err(RollError::InvalidParameter {
                name: "exceedances",
                reason: format!("excesses must be finite and >= 0, got {v}"),
            });
        }
    }
    if y.iter().all(|&v| v == 0.0) {
        return Err(RollError::InvalidParameter {
            name: "exceedances",
            reason: "every excess is 0: no scale to fit".into(),
        });
    }
    Ok(())
}

/// The maximum over σ of ℓ(ξ, σ) at a fixed shape ξ (a scan of ln σ and
/// golden section), as (σ, ℓ). At ξ = 0 this is the exponential MLE σ = ȳ.
pub fn fit_fixed_shape(y: &[f64], xi: f64) -> Result<(f64, f64)> {
    check_excesses(y)?;
    finite("xi", xi)?;
    let ymax = y.iter().fold(0.0f64, |a, &b| a.max(b));
    let ybar = y.iter().sum::<f64>() / y.len() as f64;
    let lo = if xi < 0.0 {
        (-xi * ymax * (1.0 + 1e-12)).max(1e-6 * ybar)
    } else {
        1e-6 * ybar
    };
    let hi = 1e3 * ybar.max(ymax);
    let (s, v) = minimise_scanned(
        |ls: f64| {
            let l = log_likelihood(xi, ls.exp(), y);
            Ok(if l.is_finite() { -l } else { f64::INFINITY })
        },
        lo.ln(),
        hi.ln(),
        400,
    )?;
    if !v.is_finite() {
        return Err(RollError::NoConvergence {
            method: "GPD fixed-shape fit",
            reason: format!("no scale gives a finite likelihood at xi = {xi}"),
        });
    }
    Ok((s.exp(), -v))
}

/// The excesses y = x − u of the data x > u (an error on a NaN datum or
/// a threshold that is not finite).
fn excesses(data: &[f64], threshold: f64) -> Result<Vec<f64>> {
    finite("threshold", threshold)?;
    if let Some(v) = data.iter().find(|v| v.is_nan()) {
        return Err(RollError::InvalidParameter {
            name: "data",
            reason: format!("a value is {v}"),
        });
    }
    Ok(data
        .iter()
        .filter(|&&v| v > threshold)
        .map(|&v| v - threshold)
        .collect())
}

impl GpdFit {
    /// Fits the exceedances of `data` over `threshold` (the data > u).
    pub fn fit(data: &[f64], threshold: f64) -> Result<Self> {
        Self::fit_excesses(&excesses(data, threshold)?, threshold)
    }

    /// Fits excesses y_i = x_i − u ≥ 0 directly (`threshold` u is recorded).
    pub fn fit_excesses(y: &[f64], threshold: f64) -> Result<Self> {
        finite("threshold", threshold)?;
        check_excesses(y)?;
        let n = y.len() as f64;
        let ymax = y.iter().fold(0.0f64, |a, &b| a.max(b));
        let ybar = y.iter().sum::<f64>() / n;
        // ξ(θ) = mean ln(1 + θy) and ξ/θ (→ ȳ at θ = 0).
        let k_of = |theta: f64| y.iter().map(|&v| (theta * v).ln_1p()).sum::<f64>() / n;
        let scale_of = |theta: f64, k: f64| if theta == 0.0 { ybar } else { k / theta };
        // −ℓ*(θ)/n, +∞ where ξ < −1 or outside the domain.
        let neg_profile = |theta: f64| {
            let k = k_of(theta);
            let s = scale_of(theta, k);
            if !k.is_finite() || k < -1.0 || s.is_nan() || s <= 0.0 {
                f64::INFINITY
            } else {
                s.ln() + 1.0 + k
            }
        };
        // θ·y_max = −1 + e^s, s from ln 1e-9 (next to the boundary) to
        // ln(1 + 1e4) (ξ of order ln(1e4·…)).
        let to_theta = |s: f64| (s.exp() - 1.0) / ymax;
        let (s, v) = minimise_scanned(
            |s| Ok(neg_profile(to_theta(s))),
            (1e-9f64).ln(),
            (1.0 + 1e4f64).ln(),
            600,
        )?;
        // The exponential (θ = 0) is the scan's point s = 0 only by chance:
        // compare it explicitly.
        let (theta, v) = if neg_profile(0.0) <= v {
            (0.0, neg_profile(0.0))
        } else {
            (to_theta(s), v)
        };
        if !v.is_finite() {
            return Err(RollError::NoConvergence {
                method: "GPD fit",
                reason: "no shape gives a finite likelihood".into(),
            });
        }
        let xi = k_of(theta);
        let sigma = scale_of(theta, xi);
        let c = 1.0 + xi;
        let covariance = [
            [c * c / n, -sigma * c / n],
            [-sigma * c / n, 2.0 * sigma * sigma * c / n],
        ];
        let (sx, ss) = (covariance[0][0].sqrt(), covariance[1][1].sqrt());
        Ok(Self {
            threshold,
            exceedances: y.len(),
            xi,
            sigma,
            log_likelihood: log_likelihood(xi, sigma, y),
            covariance,
            xi_interval: (xi - Z_975 * sx, xi + Z_975 * sx),
            sigma_interval: ((sigma - Z_975 * ss).max(1e-300), sigma + Z_975 * ss),
        })
    }

    /// P(X > x | X > u) = (1 + ξ(x − u)/σ)^(−1/ξ) for x ≥ u (1 below u;
    /// 0 beyond the endpoint u − σ/ξ when ξ < 0).
    pub fn tail_probability(&self, x: f64) -> Result<f64> {
        finite("x", x)?;
        let y = (x - self.threshold).max(0.0);
        Ok(log_tail(self.xi, self.sigma, y).exp())
    }

    /// The 95% interval of [`Self::tail_probability`]: its range over the
    /// Wald ellipse of (ξ, σ) (see the module doc), sampled at 720 points
    /// of the boundary (and the centre).
    pub fn tail_interval(&self, x: f64) -> Result<(f64, f64)> {
        let p = self.tail_probability(x)?;
        let y = (x - self.threshold).max(0.0);
        // ϑ = ϑ̂ + r·L·(cos t, sin t), L the Cholesky factor of C, r² = χ²₁.
        let [[a, b], [_, d]] = self.covariance;
        let l11 = a.sqrt();
        let l21 = b / l11;
        let l22 = (d - l21 * l21).max(0.0).sqrt();
        let r = CHI2_1_95.sqrt();
        let (mut lo, mut hi) = (p, p);
        for k in 0..720 {
            let t = std::f64::consts::TAU * k as f64 / 720.0;
            let (s, c) = t.sin_cos();
            let xi = self.xi + r * l11 * c;
            let sigma = self.sigma + r * (l21 * c + l22 * s);
            if sigma.is_nan() || sigma <= 0.0 {
                continue;
            }
            let q = log_tail(xi, sigma, y).exp();
            lo = lo.min(q);
            hi = hi.max(q);
        }
        Ok((lo, hi.min(1.0)))
    }
}

/// The smallest ln p the profile interval searches (p = e^(−690) ≈ 1e-300).
const LN_P_MIN: f64 = -690.0;

/// The profile log-likelihood ℓ_p at ln p = `lnp` < 0 of a tail
/// probability at excess `z` > 0 (see the module doc).
fn profile_tail(y: &[f64], z: f64, lnp: f64) -> Result<f64> {
    let l = -lnp;
    let sigma_of = |xi: f64| {
        if xi == 0.0 {
            z / l
        } else {
            xi * z / (xi * l).exp_m1()
        }
    };
    let (_, v) = minimise_scanned(
        |xi| {
            let v = log_likelihood(xi, sigma_of(xi), y);
            Ok(if v.is_finite() { -v } else { f64::INFINITY })
        },
        -1.0,
        5.0,
        60,
    )?;
    Ok(-v)
}

/// The χ²₁ quantile at level c: z((1 + c)/2)².
fn chi2_1(level: f64) -> Result<f64> {
    use statrs::distribution::{ContinuousCDF, Normal};
    if !(level > 0.0 && level < 1.0) {
        return Err(RollError::InvalidParameter {
            name: "confidence level",
            reason: format!("must be in (0, 1), got {level}"),
        });
    }
    let n = Normal::new(0.0, 1.0).map_err(|e| RollError::InvalidParameter {
        name: "normal",
        reason: e.to_string(),
    })?;
    let q = n.inverse_cdf(0.5 * (1.0 + level));
    Ok(q * q)
}

impl GpdFit {
    /// The profile-likelihood interval at confidence `level` of
    /// [`Self::tail_probability`]`(x)`, x > u (see the module doc); `data`
    /// is what the fit was made from (its values above the threshold are
    /// the excesses). At x ≤ u the probability is 1 and so is the interval.
    pub fn tail_profile_interval(&self, data: &[f64], x: f64, level: f64) -> Result<(f64, f64)> {
        finite("x", x)?;
        let crit = chi2_1(level)?;
        let u = self.threshold;
        let z = x - u;
        if z <= 0.0 {
            return Ok((1.0, 1.0));
        }
        let y: Vec<f64> = data.iter().filter(|&&v| v > u).map(|&v| v - u).collect();
        check_excesses(&y)?;
        let p_hat = self.tail_probability(x)?;
        let ln_hat = if p_hat > 0.0 {
            p_hat.ln().max(LN_P_MIN)
        } else {
            LN_P_MIN
        };
        let l_hat = self.log_likelihood.max(profile_tail(&y, z, ln_hat)?);
        let mut failed = None;
        let mut dev = |lnp: f64| match profile_tail(&y, z, lnp) {
            Ok(l) => 2.0 * (l_hat - l),
            Err(e) => {
                failed = Some(e);
                f64::INFINITY
            }
        };
        // ln p just below 0 (p = 1 − 1e-12).
        let top = -1e-12;
        let hi = if dev(top) <= crit {
            1.0
        } else {
            let (_, b) = bisect(|lp| dev(lp) <= crit, ln_hat, top, 30);
            b.exp()
        };
        let lo = if p_hat == 0.0 || dev(LN_P_MIN) <= crit {
            0.0
        } else {
            let (_, b) = bisect(|lp| dev(lp) <= crit, ln_hat, LN_P_MIN, 30);
            b.exp()
        };
        match failed {
            Some(e) => Err(e),
            None => Ok((lo.min(p_hat), hi.max(p_hat))),
        }
    }
}

impl GpdFit {
    /// The exponential tail (ξ = 0) fitted to the exceedances of `data`
    /// over `threshold`: σ̂ = ȳ, the mean excess (the MLE), Var σ̂ = σ²/n;
    /// the σ interval is the exact one of [`Self::exponential_tail_interval`].
    pub fn fit_exponential(data: &[f64], threshold: f64) -> Result<Self> {
        let y = excesses(data, threshold)?;
        check_excesses(&y)?;
        let n = y.len() as f64;
        let sigma = y.iter().sum::<f64>() / n;
        let mut f = Self {
            threshold,
            exceedances: y.len(),
            xi: 0.0,
            sigma,
            log_likelihood: log_likelihood(0.0, sigma, &y),
            covariance: [[0.0, 0.0], [0.0, sigma * sigma / n]],
            xi_interval: (0.0, 0.0),
            sigma_interval: (sigma, sigma),
        };
        f.sigma_interval = f.exponential_sigma_interval(CONFIDENCE)?;
        Ok(f)
    }

    /// The exact interval of σ at confidence `level` under the exponential
    /// model: S = Σy_i = n·σ̂ is Gamma(n, σ) (shape n, scale σ), so
    /// S/σ ~ Gamma(n, 1) and σ ∈ [S/G⁻¹((1 + c)/2; n), S/G⁻¹((1 − c)/2; n)]
    /// with coverage exactly c.
    fn exponential_sigma_interval(&self, level: f64) -> Result<(f64, f64)> {
        if !(level > 0.0 && level < 1.0) {
            return Err(RollError::InvalidParameter {
                name: "confidence level",
                reason: format!("must be in (0, 1), got {level}"),
            });
        }
        let n = self.exceedances as f64;
        let s = n * self.sigma;
        Ok((
            s / gamma_quantile(n, 0.5 * (1.0 + level))?,
            s / gamma_quantile(n, 0.5 * (1.0 - level))?,
        ))
    }

    /// The exact interval at confidence `level` of P(X > x | X > u) =
    /// e^(−(x − u)/σ) under the exponential model (an exponential fit,
    /// [`Self::fit_exponential`]): P is increasing in σ, so the σ interval
    /// maps onto it end to end. At x ≤ u it is (1, 1).
    pub fn exponential_tail_interval(&self, x: f64, level: f64) -> Result<(f64, f64)> {
        finite("x", x)?;
        if self.xi != 0.0 {
            return Err(RollError::InvalidParameter {
                name: "tail model",
                reason: format!("an exponential interval of a fit with xi = {}", self.xi),
            });
        }
        let z = x - self.threshold;
        if z <= 0.0 {
            return Ok((1.0, 1.0));
        }
        let (lo, hi) = self.exponential_sigma_interval(level)?;
        Ok(((-z / lo).exp(), (-z / hi).exp()))
    }
}

/// The likelihood-ratio test of an exponential tail (ξ = 0) against a
/// free GPD shape for the exceedances of `data` over `threshold`: the
/// p-value P(χ²₁ > 2(ℓ̂_GPD − ℓ̂_exp)) (Wilks; ξ = 0 is inside the shape's
/// range). A small value says the exponential tail does not fit.
pub fn exponential_shape_p_value(data: &[f64], threshold: f64) -> Result<f64> {
    use statrs::distribution::{ChiSquared, ContinuousCDF};
    let free = GpdFit::fit(data, threshold)?;
    let exp = GpdFit::fit_exponential(data, threshold)?;
    let stat = (2.0 * (free.log_likelihood - exp.log_likelihood)).max(0.0);
    let chi = ChiSquared::new(1.0).map_err(|e| RollError::InvalidParameter {
        name: "chi-squared",
        reason: e.to_string(),
    })?;
    Ok(chi.sf(stat))
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// Inverse-CDF draws: y = σ((1 − U)^(−ξ) − 1)/ξ, −σ ln(1 − U) at ξ = 0.
    fn draws(xi: f64, sigma: f64, n: usize, seed: u64) -> Vec<f64> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        (0..n)
            .map(|_| {
                let u: f64 = rng.random();
                if xi == 0.0 {
                    -sigma * (-u).ln_1p()
                } else {
                    sigma * ((-u).ln_1p() * -xi).exp_m1() / xi
                }
            })
            .collect()
    }

    #[test]
    fn fits_recover_known_gpds_within_their_intervals() {
        // 150 samples of 400 per shape: the 95% intervals must cover the
        // true ξ, σ and a tail probability in 88–99% of them (a binomial
        // 150·0.95 has sd 2.7, so 88% is 2.6 sd below).
        let sigma = 1.5;
        for (xi, seed0) in [(-0.2, 1000u64), (0.0, 2000), (0.2, 3000)] {
            let (mut cx, mut cs, mut cp) = (0, 0, 0);
            let reps = 150;
            let z = 3.0 * sigma;
            let p_true = log_tail(xi, sigma, z).exp();
            for r in 0..reps {
                let y = draws(xi, sigma, 400, seed0 + r);
                let f = GpdFit::fit_excesses(&y, 0.0).unwrap();
                cx += usize::from(f.xi_interval.0 <= xi && xi <= f.xi_interval.1);
                cs += usize::from(f.sigma_interval.0 <= sigma && sigma <= f.sigma_interval.1);
                let (lo, hi) = f.tail_interval(z).unwrap();
                cp += usize::from(lo <= p_true && p_true <= hi);
            }
            for (name, c) in [("xi", cx), ("sigma", cs), ("tail", cp)] {
                let frac = c as f64 / reps as f64;
                assert!((0.88..=0.99).contains(&frac), "xi={xi} {name}: {frac}");
            }
            // One large sample pins both down.
            let f = GpdFit::fit_excesses(&draws(xi, sigma, 20000, seed0 + 999), 0.0).unwrap();
            assert!((f.xi - xi).abs() < 0.03, "{} vs {xi}", f.xi);
            assert!((f.sigma / sigma - 1.0).abs() < 0.04, "{}", f.sigma);
        }
    }

    #[test]
    fn the_fit_is_the_likelihood_maximum_and_the_exponential_is_closed_form() {
        let y = draws(0.0, 2.0, 500, 7);
        let ybar = y.iter().sum::<f64>() / y.len() as f64;
        let n = y.len() as f64;
        // Exponential: σ̂ = ȳ, ℓ = −n ln ȳ − n. A maximum found from values
        // of ℓ is located to about √ε relative.
        let (s, l) = fit_fixed_shape(&y, 0.0).unwrap();
        assert!((s / ybar - 1.0).abs() < 1e-7, "{s} vs {ybar}");
        assert!((l - (-n * ybar.ln() - n)).abs() < 1e-8 * n);
        // The free fit is at least as likely as every fixed shape, and
        // equals the best of them (the profile in ξ peaks at ξ̂).
        let f = GpdFit::fit_excesses(&y, 0.0).unwrap();
        let mut best = f64::NEG_INFINITY;
        for k in 0..=60 {
            let xi = -0.6 + 0.02 * k as f64;
            let (_, l) = fit_fixed_shape(&y, xi).unwrap();
            assert!(
                l <= f.log_likelihood + 1e-9,
                "xi={xi}: {l} > {}",
                f.log_likelihood
            );
            best = best.max(l);
        }
        assert!(f.log_likelihood - best < 0.02 * 0.02 * n);
        let (s_hat, _) = fit_fixed_shape(&y, f.xi).unwrap();
        assert!(
            (s_hat / f.sigma - 1.0).abs() < 1e-6,
            "{s_hat} vs {}",
            f.sigma
        );
    }

    #[test]
    fn covariance_matches_the_observed_information() {
        // A finite-difference Hessian of −ℓ at the MLE of a large sample,
        // inverted, against Smith's asymptotic covariance.
        for xi in [-0.2, 0.2] {
            let y = draws(xi, 1.0, 40000, 11);
            let f = GpdFit::fit_excesses(&y, 0.0).unwrap();
            let l = |a: f64, b: f64| -log_likelihood(a, b, &y);
            let (h1, h2) = (1e-4, 1e-4);
            let (a, b) = (f.xi, f.sigma);
            let haa = (l(a + h1, b) - 2.0 * l(a, b) + l(a - h1, b)) / (h1 * h1);
            let hbb = (l(a, b + h2) - 2.0 * l(a, b) + l(a, b - h2)) / (h2 * h2);
            let hab = (l(a + h1, b + h2) - l(a + h1, b - h2) - l(a - h1, b + h2)
                + l(a - h1, b - h2))
                / (4.0 * h1 * h2);
            let det = haa * hbb - hab * hab;
            let inv = [hbb / det, -hab / det, haa / det];
            let c = f.covariance;
            for (got, want) in [(inv[0], c[0][0]), (inv[1], c[0][1]), (inv[2], c[1][1])] {
                assert!((got / want - 1.0).abs() < 0.1, "xi={xi}: {got} vs {want}");
            }
        }
    }

    #[test]
    fn tail_probability_and_threshold() {
        let y = draws(-0.3, 1.0, 2000, 5);
        let data: Vec<f64> = y.iter().map(|v| v + 4.0).chain([1.0, 2.0, 3.9]).collect();
        let f = GpdFit::fit(&data, 4.0).unwrap();
        assert_eq!(f.exceedances, 2000);
        assert_eq!(f.tail_probability(3.0).unwrap(), 1.0);
        // The empirical exceedance frequency at x = 4.5 inside the interval.
        let emp = y.iter().filter(|&&v| v > 0.5).count() as f64 / 2000.0;
        let (lo, hi) = f.tail_interval(4.5).unwrap();
        assert!(lo <= emp && emp <= hi, "{lo} {emp} {hi}");
        // Beyond the fitted endpoint u − σ/ξ the estimate is 0 and the
        // interval's upper end is still a finite bound.
        let end = 4.0 - f.sigma / f.xi;
        assert_eq!(f.tail_probability(end + 0.5).unwrap(), 0.0);
        let (lo, hi) = f.tail_interval(end + 0.01).unwrap();
        assert!(lo == 0.0 && hi > 0.0 && hi < 1e-2, "{lo} {hi}");
    }

    #[test]
    fn profile_intervals_cover_far_tail_probabilities() {
        // 120 samples of 150 excesses of GPD(0.1, 1) and a tail
        // probability far beyond the data, p = P(Y > 15) ≈ 1.2e-4 (the
        // largest of 150 draws is near the 1/150 quantile): the 95%
        // profile interval covers it in 90–99% of samples, and its ends
        // are those where the deviance is χ²₁ (checked on one sample).
        let (xi, sigma, z) = (0.1, 1.0, 15.0);
        let p_true = log_tail(xi, sigma, z).exp();
        let reps = 120;
        let covered: usize = (0..reps)
            .map(|r| {
                let y = draws(xi, sigma, 150, 7000 + r);
                let f = GpdFit::fit_excesses(&y, 0.0).unwrap();
                let (lo, hi) = f.tail_profile_interval(&y, z, 0.95).unwrap();
                assert!(lo <= f.tail_probability(z).unwrap());
                usize::from(lo <= p_true && p_true <= hi)
            })
            .sum();
        let frac = covered as f64 / reps as f64;
        assert!((0.90..=0.99).contains(&frac), "coverage {frac}");
        let y = draws(xi, sigma, 150, 99);
        let f = GpdFit::fit_excesses(&y, 0.0).unwrap();
        let (lo, hi) = f.tail_profile_interval(&y, z, 0.95).unwrap();
        for end in [lo, hi] {
            // The profile by brute force: the best fixed-shape fit with σ
            // tied to p, over a fine grid of ξ.
            let l = -end.ln();
            let best = (0..=3000)
                .map(|k| {
                    let x = -0.5 + 1.5 * k as f64 / 3000.0;
                    log_likelihood(x, x * z / (x * l).exp_m1(), &y)
                })
                .fold(f64::NEG_INFINITY, f64::max);
            let dev = 2.0 * (f.log_likelihood - best);
            assert!(
                (dev - CHI2_1_95).abs() < 0.02,
                "end {end:e}: deviance {dev}"
            );
        }
        assert!(lo > 0.0 && hi < 1.0 && lo < hi);
    }

    #[test]
    fn bad_input_is_an_error() {
        let y = draws(0.1, 1.0, 100, 3);
        assert!(GpdFit::fit_excesses(&y[..9], 0.0).is_err());
        assert!(GpdFit::fit_excesses(&y[..10], 0.0).is_ok());
        let mut bad = y.clone();
        bad[3] = f64::NAN;
        assert!(GpdFit::fit_excesses(&bad, 0.0).is_err());
        assert!(GpdFit::fit(&bad, 0.0).is_err());
        bad[3] = -1.0;
        assert!(GpdFit::fit_excesses(&bad, 0.0).is_err());
        assert!(GpdFit::fit(&y, f64::NAN).is_err());
        assert!(GpdFit::fit(&y, 1e9).is_err());
        assert!(GpdFit::fit_excesses(&[0.0; 20], 0.0).is_err());
        let f = GpdFit::fit(&y, 0.0).unwrap();
        assert!(f.tail_probability(f64::NAN).is_err());
        assert!(f.tail_profile_interval(&y, 3.0, 1.0).is_err());
        assert!(f.tail_profile_interval(&y, f64::NAN, 0.95).is_err());
        assert!(f.tail_profile_interval(&y[..5], 3.0, 0.95).is_err());
        assert_eq!(f.tail_profile_interval(&y, -1.0, 0.95).unwrap(), (1.0, 1.0));
    }
}
