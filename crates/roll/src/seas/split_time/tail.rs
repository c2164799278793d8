//! The extrapolation of the split-time method: from the distances d of
//! every upcrossing to the rate of d > 0 with its interval (see the parent
//! module's doc for the construction).

use super::super::evt::{self, GpdFit};
use super::super::stats::{CONFIDENCE, gamma_quantile};
use crate::error::{Result, RollError, positive};
use serde::{Deserialize, Serialize};

/// How P(capsize | upcrossing) was estimated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum TailMethod {
    /// ζ_u·P_GPD(d > 0 | d > u), u < 0.
    Gpd,
    /// The fraction of d > 0 (u ≥ 0: not rare at this x_s).
    Empirical,
}

/// The model of the tail of d above the threshold u.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TailModel {
    /// The generalised Pareto distribution, shape ξ and scale σ both
    /// fitted; P_T's interval is the profile likelihood's (the default).
    #[default]
    Gpd,
    /// The exponential tail, the GPD of shape ξ = 0 (the domain of the
    /// Rayleigh and Gaussian tails, and so of [`super::Metric::Energy`] for
    /// a near-Gaussian roll); σ = the mean excess, and P_T = e^(u/σ) has
    /// the exact interval of [`GpdFit::exponential_tail_interval`]. The
    /// likelihood-ratio p-value of ξ = 0 is reported beside it.
    Exponential,
}

/// The extrapolation of the split-time method from the distances d of
/// every upcrossing over an exposure T: the rate of capsize with its
/// interval (see the module doc for the construction).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TailRate {
    /// The fit of the tail model used (None when empirical).
    pub fit: Option<GpdFit>,
    /// The likelihood-ratio p-value of ξ = 0 against a free shape (None
    /// when empirical).
    pub exponential_p_value: Option<f64>,
    /// Which estimate of P was used.
    pub method: TailMethod,
    /// P(capsize | upcrossing) = ζ_u·P_T (or k/N_up).
    pub p_capsize: f64,
    /// Its interval: ζ_u times the tail's profile interval at √0.95
    /// (conditional on ζ_u; Clopper–Pearson 95% when empirical).
    pub p_interval: (f64, f64),
    /// λ = ν·P per unit τ.
    pub rate: f64,
    /// Its 95% interval (≥ 95% coverage).
    pub rate_interval: (f64, f64),
}

/// The rate of d > 0 from the distances of all N_up upcrossings seen in
/// the exposure `exposure`, the top `tail_fraction` of them fitted by the
/// tail model `model` (see the module doc).
pub fn tail_rate(
    distances: &[f64],
    exposure: f64,
    tail_fraction: f64,
    model: TailModel,
) -> Result<TailRate> {
    positive("exposure", exposure)?;
    let n_up = distances.len();
    if n_up < 2 * evt::MIN_EXCEEDANCES {
        return Err(RollError::InvalidParameter {
            name: "upcrossings",
            reason: format!(
                "{n_up} distances: need at least {}",
                2 * evt::MIN_EXCEEDANCES
            ),
        });
    }
    if let Some(d) = distances.iter().find(|d| !d.is_finite()) {
        return Err(RollError::InvalidParameter {
            name: "distances",
            reason: format!("a distance is {d}"),
        });
    }
    let n_u = ((tail_fraction * n_up as f64).round() as usize).clamp(1, n_up - 1);
    let mut sorted = distances.to_vec();
    sorted.sort_by(f64::total_cmp);
    // u between the (n_u + 1)-th and n_u-th largest: n_u exceedances.
    let u = 0.5 * (sorted[n_up - n_u - 1] + sorted[n_up - n_u]);
    let nu = n_up as f64 / exposure;
    // Garwood's interval of a Poisson count k over the exposure, level c.
    let garwood = |k: usize, c: f64| -> Result<(f64, f64)> {
        let lo = if k == 0 {
            0.0
        } else {
            gamma_quantile(k as f64, 0.5 * (1.0 - c))?
        };
        let hi = gamma_quantile(k as f64 + 1.0, 0.5 * (1.0 + c))?;
        Ok((lo / exposure, hi / exposure))
    };
    if u < 0.0 {
        let c = CONFIDENCE.sqrt();
        let (fit, (tl, th)) = match model {
            TailModel::Gpd => {
                let fit = GpdFit::fit(distances, u)?;
                let i = fit.tail_profile_interval(distances, 0.0, c)?;
                (fit, i)
            }
            TailModel::Exponential => {
                let fit = GpdFit::fit_exponential(distances, u)?;
                let i = fit.exponential_tail_interval(0.0, c)?;
                (fit, i)
            }
        };
        let exponential_p_value = Some(evt::exponential_shape_p_value(distances, u)?);
        let zeta = fit.exceedances as f64 / n_up as f64;
        let pt = fit.tail_probability(0.0)?;
        let (ul, uh) = garwood(fit.exceedances, c)?;
        Ok(TailRate {
            method: TailMethod::Gpd,
            p_capsize: zeta * pt,
            p_interval: (zeta * tl, zeta * th),
            rate: nu * zeta * pt,
            rate_interval: (ul * tl, uh * th),
            fit: Some(fit),
            exponential_p_value,
        })
    } else {
        use statrs::distribution::{Beta, ContinuousCDF};
        let k = distances.iter().filter(|&&d| d > 0.0).count();
        let a = 1.0 - CONFIDENCE;
        let beta_q = |x: f64, y: f64, q: f64| -> Result<f64> {
            let b = Beta::new(x, y).map_err(|e| RollError::InvalidParameter {
                name: "Clopper-Pearson",
                reason: e.to_string(),
            })?;
            Ok(b.inverse_cdf(q))
        };
        let (n, kf) = (n_up as f64, k as f64);
        let pl = if k == 0 {
            0.0
        } else {
            beta_q(kf, n - kf + 1.0, 0.5 * a)?
        };
        let ph = if k == n_up {
            1.0
        } else {
            beta_q(kf + 1.0, n - kf, 1.0 - 0.5 * a)?
        };
        Ok(TailRate {
            fit: None,
            exponential_p_value: None,
            method: TailMethod::Empirical,
            p_capsize: kf / n,
            p_interval: (pl, ph),
            rate: kf / exposure,
            rate_interval: garwood(k, CONFIDENCE)?,
        })
    }
}
