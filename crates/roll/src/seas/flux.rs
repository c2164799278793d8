//! The random Melnikov function and the mean phase-space flux out of the
//! safe region under a stationary Gaussian forcing (Frey & Simiu 1993;
//! Hsieh, Troesch & Shaw 1994): a cheap screening estimate of capsize in
//! irregular beam seas.
//!
//! # The forcing spectrum
//!
//! The forcing f(τ) of the scaled equation ẍ + D(ẋ) + R(x) = B + f(τ) is a
//! stationary Gaussian process with the **one-sided spectrum S_F(Ω) per
//! unit Ω** (Ω = ω/ω0): Var f = ∫0^∞ S_F(Ω) dΩ. A realisation as a sum of
//! cosines a_k cos(Ω_k τ + ε_k) has a_k = √(2·S_F(Ω_k)·ΔΩ). Here it is a
//! [`BandDensity`] (not [`super::forcing::ForcingSpectrum`], whose
//! density it can wrap): a closure Ω ↦ S_F(Ω) and the band [Ωa, Ωb] outside
//! which S_F is taken as zero. Any spectrum type (a wave-slope spectrum
//! turned into S_F, a table) plugs in through its density closure.
//!
//! # The random Melnikov function
//!
//! Along the separatrix h2(τ) = ẋ of ẍ + R(x) = 0 the Melnikov function is
//! M(τ0) = −μ + M_r(τ0), M_r(τ0) = ∫ h2(τ)·f(τ + τ0) dτ, with
//! μ = ∫h2·D(h2) dτ − B·Δx the mean (dissipation less the bias's work on
//! the branch, Δx its net displacement; see [`crate::melnikov`]). With the
//! **Melnikov transfer function** H(Ω) = ∫ h2(τ) e^{iΩτ} dτ a component
//! a·cos(Ω(τ + τ0) + ε) contributes a·|H(Ω)|·cos(Ωτ0 + ε + arg H), whose
//! mean square is a²|H|²/2 = S_F·ΔΩ·|H|², so
//!
//! ```text
//! σ_M² = Var M_r = ∫0^∞ S_F(Ω)·|H(Ω)|² dΩ      (one-sided S_F, factor 1).
//! ```
//!
//! A single spectral line of amplitude F (area F²/2) gives σ_M = F|H|/√2:
//! the amplitude of M's oscillating part is √2·σ_M, and the deterministic
//! threshold F_M = μ/|H| ([`crate::melnikov::Melnikov::threshold`]) is
//! √2·σ_M = μ.
//!
//! # The flux
//!
//! To first order the lobes between the broken stable and unstable manifolds
//! carry phase-space area out of (and into) the safe region at the rate
//! max(M(τ0), 0) per unit τ0 (the distance between the manifolds is
//! M/|f(q0)|, swept at the speed |f(q0)| along the orbit). Averaged over τ0
//! (ergodicity of the stationary forcing) with M ~ N(−μ, σ_M²):
//!
//! ```text
//! Φ = E[max(M, 0)] = σ_M·φ(μ/σ_M) − μ·Q(μ/σ_M)
//!   = (σ_M/√(2π))·exp(−μ²/(2σ_M²)) − μ·Q(μ/σ_M),
//! ```
//!
//! φ the standard normal density, Q = 1 − Φ_N its upper tail. Φ is a
//! **phase-space area per unit scaled time** (x·ẋ per τ; x = φ/φ_v). It is
//! summed over the separatrix branches: one for a homoclinic loop, two
//! (the upper and the lower heteroclinic orbit, means −(d ∓ |B·Δx|)) for a
//! heteroclinic eye.
//!
//! The **normalised flux** Φ/A, A the area of the safe region (the loop's
//! ∮ẋ dx = ∫h2² dτ, or twice that for the eye), is the fraction of the safe
//! region's area transported out per unit τ: a rate estimate λ_Φ per unit
//! scaled time, λ_Φ·ω0·3600 per hour ([`FluxEstimate::rate_per_hour`]).
//!
//! # Limits
//!
//! It is a screening curve, not a capsize rate: first order in the
//! forcing and damping (accurate for small μ and σ_M); it counts transport
//! of area, part of which re-enters in later lobes; it assumes the safe
//! region is uniformly occupied, while a ship rolls near the bottom of the
//! well; and it never vanishes: Φ > 0 for any σ_M > 0, decaying as
//! exp(−μ²/(2σ_M²)), so it has no threshold of its own. Use it to rank sea states and to locate the onset
//! (σ_M ≈ μ) cheaply, and the Monte Carlo or split-time method for rates.

use crate::error::{Result, RollError, finite, positive};
use crate::melnikov::Melnikov;
use crate::model::Model;
use crate::quadrature::gauss_legendre_unit;
use crate::separatrix::SeparatrixKind;
use rayon::prelude::*;
use serde::Serialize;

/// A one-sided forcing spectrum S_F(Ω) per unit Ω on the band [Ωa, Ωb]
/// (zero outside it).
#[derive(Clone, Copy)]
pub struct BandDensity<'a> {
    /// Ω ↦ S_F(Ω) ≥ 0 (finite on the band).
    pub density: &'a (dyn Fn(f64) -> f64 + Sync),
    /// [Ωa, Ωb], 0 ≤ Ωa < Ωb.
    pub band: (f64, f64),
}

impl std::fmt::Debug for BandDensity<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BandDensity")
            .field("band", &self.band)
            .finish_non_exhaustive()
    }
}

/// Checks a band 0 ≤ Ωa < Ωb < ∞.
fn check_band((a, b): (f64, f64)) -> Result<()> {
    finite("band Omega_a", a)?;
    positive("band Omega_b", b)?;
    if !b.is_finite() || a < 0.0 || b <= a {
        return Err(RollError::InvalidParameter {
            name: "spectrum band",
            reason: format!("need 0 <= Omega_a < Omega_b < inf, got [{a}, {b}]"),
        });
    }
    Ok(())
}

/// Checks one value S_F(Ω) of a spectrum.
fn check_density(omega: f64, s: f64) -> Result<f64> {
    if s.is_finite() && s >= 0.0 {
        Ok(s)
    } else {
        Err(RollError::InvalidParameter {
            name: "spectrum",
            reason: format!("S_F({omega}) = {s}: must be finite and >= 0"),
        })
    }
}

/// Gauss–Legendre points per panel of a [`TransferTable`].
const TABLE_POINTS: usize = 8;
/// Default panels over a band.
pub const DEFAULT_PANELS: usize = 64;

/// |H(Ω)|² tabulated at the nodes of a composite Gauss–Legendre rule over a
/// band, so that σ_M² = Σ w_i·S_F(Ω_i)·|H(Ω_i)|² costs one pass.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TransferTable {
    /// The band [Ωa, Ωb].
    pub band: (f64, f64),
    /// The nodes Ω_i.
    pub omega: Vec<f64>,
    /// The weights w_i (sum Ωb − Ωa).
    pub weight: Vec<f64>,
    /// |H(Ω_i)|².
    pub h2: Vec<f64>,
}

impl TransferTable {
    /// σ_M² = ∫ S_F |H|² dΩ for the density `s` (errors on a NaN or
    /// negative value).
    pub fn variance(&self, s: impl Fn(f64) -> f64) -> Result<f64> {
        let mut acc = 0.0;
        for ((&w, &om), &h2) in self.weight.iter().zip(&self.omega).zip(&self.h2) {
            acc += w * check_density(om, s(om))? * h2;
        }
        Ok(acc)
    }
}

/// The flux estimate of one forcing spectrum.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FluxEstimate {
    /// σ_M, the standard deviation of the Melnikov function's random part.
    pub sigma_m: f64,
    /// The mean −μ of M on each separatrix branch (one for a homoclinic
    /// loop, two for a heteroclinic eye).
    pub mean_m: Vec<f64>,
    /// Φ = Σ_branches E[max(M, 0)]: phase-space area per unit τ.
    pub flux: f64,
    /// A, the area of the safe region inside the separatrix.
    pub area: f64,
    /// λ_Φ = Φ/A per unit scaled time τ.
    pub rate: f64,
}

impl FluxEstimate {
    /// λ_Φ per hour for a natural frequency ω0 (rad/s): λ_Φ·ω0·3600.
    pub fn rate_per_hour(&self, omega0: f64) -> Result<f64> {
        positive("omega0", omega0)?;
        Ok(self.rate * omega0 * 3600.0)
    }
}

/// A grid of flux estimates over two spectrum parameters.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FluxMap {
    /// The first parameter's values.
    pub p1: Vec<f64>,
    /// The second parameter's values.
    pub p2: Vec<f64>,
    /// The cells, row-major: cell (i, j) at `i * p2.len() + j`.
    pub cells: Vec<FluxEstimate>,
}

impl FluxMap {
    /// The cell at (p1[i], p2[j]).
    pub fn get(&self, i: usize, j: usize) -> Option<&FluxEstimate> {
        if j < self.p2.len() {
            self.cells.get(i * self.p2.len() + j)
        } else {
            None
        }
    }
}

/// E[max(M, 0)] for M ~ N(−μ, σ²): σ·φ(μ/σ) − μ·Q(μ/σ), any sign of μ;
/// max(−μ, 0) at σ = 0.
pub fn mean_positive_part(mu: f64, sigma: f64) -> Result<f64> {
    finite("mu", mu)?;
    finite("sigma_M", sigma)?;
    if sigma < 0.0 {
        return Err(RollError::InvalidParameter {
            name: "sigma_M",
            reason: format!("must be >= 0, got {sigma}"),
        });
    }
    if sigma == 0.0 {
        return Ok((-mu).max(0.0));
    }
    let z = mu / sigma;
    let pdf = (-0.5 * z * z).exp() / (2.0 * std::f64::consts::PI).sqrt();
    let q = 0.5 * statrs::function::erf::erfc(z / std::f64::consts::SQRT_2);
    Ok((sigma * pdf - mu * q).max(0.0))
}

/// The random Melnikov analysis of a model (its regular forcing ignored).
#[derive(Debug, Clone, PartialEq)]
pub struct RandomMelnikov {
    /// The separatrix and its integrals.
    pub melnikov: Melnikov,
}

impl RandomMelnikov {
    /// The separatrix of `model`'s restoring curve (any R with a saddle).
    pub fn new(model: &Model) -> Result<Self> {
        Ok(Self {
            melnikov: Melnikov::new(model)?,
        })
    }

    /// |H(Ω)| = |∫h2(τ) e^{iΩτ} dτ| (its phase does not enter σ_M); Ω ≥ 0,
    /// H(0) = Δx.
    pub fn transfer(&self, omega: f64) -> Result<f64> {
        finite("Omega", omega)?;
        if omega < 0.0 {
            return Err(RollError::InvalidParameter {
                name: "Omega",
                reason: format!("must be >= 0, got {omega}"),
            });
        }
        Ok(self.melnikov.separatrix.forcing_amplitude(omega))
    }

    /// |H|² at the nodes of `panels` Gauss–Legendre panels over `band`.
    pub fn table(&self, band: (f64, f64), panels: usize) -> Result<TransferTable> {
        check_band(band)?;
        if panels == 0 {
            return Err(RollError::InvalidParameter {
                name: "panels",
                reason: "must be >= 1".into(),
            });
        }
        let (x, w) = gauss_legendre_unit(TABLE_POINTS);
        let h = (band.1 - band.0) / panels as f64;
        let mut omega = Vec::with_capacity(panels * TABLE_POINTS);
        let mut weight = Vec::with_capacity(panels * TABLE_POINTS);
        for p in 0..panels {
            for (&t, &wt) in x.iter().zip(&w) {
                omega.push(band.0 + (p as f64 + t) * h);
                weight.push(wt * h);
            }
        }
        let h2 = omega
            .par_iter()
            .map(|&om| self.transfer(om).map(|a| a * a))
            .collect::<Result<Vec<_>>>()?;
        Ok(TransferTable {
            band,
            omega,
            weight,
            h2,
        })
    }

    /// σ_M = √(∫ S_F |H|² dΩ) over the spectrum's band
    /// ([`DEFAULT_PANELS`] panels).
    pub fn sigma_m(&self, spectrum: &BandDensity) -> Result<f64> {
        let t = self.table(spectrum.band, DEFAULT_PANELS)?;
        Ok(t.variance(spectrum.density)?.sqrt())
    }

    /// σ_M of a sum of spectral lines a_k cos(Ω_k τ + ε_k), given as
    /// (Ω_k, a_k): √(Σ a_k²|H(Ω_k)|²/2) (distinct Ω_k).
    pub fn sigma_m_lines(&self, lines: &[(f64, f64)]) -> Result<f64> {
        let mut acc = 0.0;
        for &(om, a) in lines {
            finite("line amplitude", a)?;
            let h = self.transfer(om)?;
            acc += 0.5 * a * a * h * h;
        }
        Ok(acc.sqrt())
    }

    /// The means −μ_b of M on the separatrix branches: −(d − |B·Δx|) for a
    /// loop (Δx = 0) and −(d − |B·Δx|), −(d + |B·Δx|) for the eye's two
    /// orbits, d = ∫h2·D(h2) dτ.
    pub fn branch_means(&self) -> Vec<f64> {
        let d = self.melnikov.orbit_dissipation();
        let w = (self.melnikov.bias * self.melnikov.separatrix.displacement()).abs();
        match self.melnikov.separatrix.kind {
            SeparatrixKind::Homoclinic { .. } => vec![-d],
            SeparatrixKind::Heteroclinic { .. } => vec![-(d - w), -(d + w)],
        }
    }

    /// The area A of the safe region: ∫h2² dτ for a loop, twice that for
    /// the eye.
    pub fn safe_area(&self) -> f64 {
        match self.melnikov.separatrix.kind {
            SeparatrixKind::Homoclinic { .. } => self.melnikov.i2,
            SeparatrixKind::Heteroclinic { .. } => 2.0 * self.melnikov.i2,
        }
    }

    /// The flux estimate for a given σ_M.
    pub fn flux(&self, sigma_m: f64) -> Result<FluxEstimate> {
        let mean_m = self.branch_means();
        let mut flux = 0.0;
        for &m in &mean_m {
            flux += mean_positive_part(-m, sigma_m)?;
        }
        let area = self.safe_area();
        Ok(FluxEstimate {
            sigma_m,
            mean_m,
            flux,
            area,
            rate: flux / area,
        })
    }

    /// The flux estimate of a forcing spectrum.
    pub fn flux_of(&self, spectrum: &BandDensity) -> Result<FluxEstimate> {
        self.flux(self.sigma_m(spectrum)?)
    }

    /// The flux over a grid of two spectrum parameters: cell (i, j) takes
    /// S_F(Ω) = `density(p1[i], p2[j], Ω)` on the table's band. |H|² is
    /// tabulated once, so each cell is one quadrature pass; the cells run in
    /// parallel and each is summed in a fixed order (the map is the same
    /// whatever the threads).
    pub fn flux_map(
        &self,
        table: &TransferTable,
        p1: &[f64],
        p2: &[f64],
        density: impl Fn(f64, f64, f64) -> f64 + Sync,
    ) -> Result<FluxMap> {
        for &v in p1.iter().chain(p2) {
            finite("map parameter", v)?;
        }
        let n2 = p2.len();
        let cells = (0..p1.len() * n2)
            .into_par_iter()
            .map(|k| {
                let (a, b) = (p1[k / n2], p2[k % n2]);
                let var = table.variance(|om| density(a, b, om))?;
                self.flux(var.sqrt())
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(FluxMap {
            p1: p1.to_vec(),
            p2: p2.to_vec(),
            cells,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{PI, SQRT_2};

    fn rel(a: f64, b: f64) -> f64 {
        ((a - b) / b).abs()
    }

    /// Cubic x − x³: h2 = sech²(τ/√2)/√2, so with u = τ/√2
    /// H = ∫sech²u·e^{i√2Ωu} du = π√2Ω / sinh(πΩ/√2) (∫sech²u e^{iku} du =
    /// πk/sinh(πk/2), by residues at u = iπ/2; checked with mpmath).
    fn h_cubic(w: f64) -> f64 {
        PI * SQRT_2 * w / (PI * w / SQRT_2).sinh()
    }

    /// Escape x − x²: h2 = (3/2)sech²(τ/2)tanh(τ/2), |H| = 6πΩ²/sinh(πΩ).
    fn h_escape(w: f64) -> f64 {
        6.0 * PI * w * w / (PI * w).sinh()
    }

    fn cubic(zeta: f64) -> RandomMelnikov {
        RandomMelnikov::new(&Model::symmetric_cubic(zeta, 0.0, 1.0).unwrap()).unwrap()
    }

    #[test]
    fn transfer_function_matches_the_closed_forms() {
        let c = cubic(0.05);
        let e = RandomMelnikov::new(&Model::escape(0.05, 0.0, 1.0).unwrap()).unwrap();
        for w in [0.05, 0.3, 0.7, 1.0, 1.4, 2.0, 3.0, 4.5] {
            assert!(rel(c.transfer(w).unwrap(), h_cubic(w)) < 1e-8, "cubic {w}");
            assert!(
                rel(e.transfer(w).unwrap(), h_escape(w)) < 1e-8,
                "escape {w}"
            );
        }
        // H(0) = ∫h2 dτ = Δx: 2 across the cubic's eye, 0 round the loop.
        assert!((c.transfer(0.0).unwrap() - 2.0).abs() < 1e-10);
        assert!(e.transfer(0.0).unwrap().abs() < 1e-10);
        assert!(c.transfer(-1.0).is_err() && c.transfer(f64::NAN).is_err());
    }

    #[test]
    fn variance_under_a_flat_band_matches_brute_force_quadratures() {
        // S_F = S0 on [0.4, 1.6]; σ_M² = S0·∫|H|² dΩ by Simpson on the
        // closed form, and by the time-domain double integral
        // ∫∫h2(s)h2(t)R_f(s − t) ds dt, R_f(τ) = S0(sin Ωb τ − sin Ωa τ)/τ.
        let c = cubic(0.05);
        let (wa, wb, s0) = (0.4, 1.6, 0.02);
        let density = move |_: f64| s0;
        let spec = BandDensity {
            density: &density,
            band: (wa, wb),
        };
        let var = c.sigma_m(&spec).unwrap().powi(2);
        let n = 20000;
        let dw = (wb - wa) / n as f64;
        let simpson: f64 = (0..=n)
            .map(|i| {
                let k = if i == 0 || i == n {
                    1.0
                } else if i % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                k * s0 * h_cubic(wa + i as f64 * dw).powi(2)
            })
            .sum::<f64>()
            * dw
            / 3.0;
        assert!(rel(var, simpson) < 1e-10, "{var} vs {simpson}");
        // Time domain: trapezoid on τ ∈ [−30, 30] (h2 ~ e^{−√2|τ|}).
        let m = 1200;
        let dt = 60.0 / m as f64;
        let taus: Vec<f64> = (0..=m).map(|i| -30.0 + i as f64 * dt).collect();
        let h2: Vec<f64> = taus
            .iter()
            .map(|&t| (1.0 / (t / SQRT_2).cosh()).powi(2) / SQRT_2)
            .collect();
        let rf = |tau: f64| {
            if tau == 0.0 {
                s0 * (wb - wa)
            } else {
                s0 * ((wb * tau).sin() - (wa * tau).sin()) / tau
            }
        };
        let mut dbl = 0.0;
        for i in 0..=m {
            for j in 0..=m {
                dbl += h2[i] * h2[j] * rf(taus[i] - taus[j]);
            }
        }
        dbl *= dt * dt;
        assert!(rel(var, dbl) < 1e-6, "{var} vs {dbl}");
    }

    #[test]
    fn a_realised_sum_of_cosines_has_the_predicted_melnikov_variance() {
        // M_r(τ0) = ∫h2(τ) f(τ + τ0) dτ computed in the time domain on the
        // closed-form escape orbit, for f = Σ a_k cos(Ω_k τ + ε_k) with
        // a_k = √(2 S ΔΩ): its mean square over τ0 must be ∫S|H|² dΩ (up
        // to the binning of the band and the finite average).
        let e = RandomMelnikov::new(&Model::escape(0.05, 0.0, 1.0).unwrap()).unwrap();
        let (wa, wb) = (0.5, 1.5);
        let s = |w: f64| 0.01 * (1.0 + w);
        let spec = BandDensity {
            density: &s,
            band: (wa, wb),
        };
        let var = e.sigma_m(&spec).unwrap().powi(2);
        let nk = 400;
        let dw = (wb - wa) / nk as f64;
        let comps: Vec<(f64, f64, f64)> = (0..nk)
            .map(|k| {
                let w = wa + (k as f64 + 0.5) * dw;
                (w, (2.0 * s(w) * dw).sqrt(), 2.3 * k as f64 * k as f64)
            })
            .collect();
        // C_k = ∫h2 cos Ω_kτ, S_k = ∫h2 sin Ω_kτ by trapezoid in τ.
        let m = 3000;
        let dt = 100.0 / m as f64;
        let cs: Vec<(f64, f64)> = comps
            .iter()
            .map(|&(w, _, _)| {
                (0..=m).fold((0.0, 0.0), |(c, sn), i| {
                    let t = -50.0 + i as f64 * dt;
                    let sech = 1.0 / (0.5 * t).cosh();
                    let h2 = 1.5 * sech * sech * (0.5 * t).tanh() * dt;
                    (c + h2 * (w * t).cos(), sn + h2 * (w * t).sin())
                })
            })
            .collect();
        // Average M_r² over τ0 ∈ [0, T), T = 2π/ΔΩ·... (one repeat period).
        let period = 2.0 * PI / dw * 2.0;
        let n0 = 40000;
        let mut ms = 0.0;
        for i in 0..n0 {
            let t0 = period * i as f64 / n0 as f64;
            let mut mr = 0.0;
            for (&(w, a, eps), &(c, sn)) in comps.iter().zip(&cs) {
                let ph = w * t0 + eps;
                mr += a * (ph.cos() * c - ph.sin() * sn);
            }
            ms += mr * mr / n0 as f64;
        }
        assert!(rel(ms, var) < 1e-6, "{ms} vs {var}");
    }

    #[test]
    fn one_spectral_line_gives_the_deterministic_threshold() {
        // A narrow band of area F²/2 about Ω0 is the line F cos Ω0τ: at
        // F = F_M(Ω0) the oscillating part's amplitude √2·σ_M equals μ.
        for (model, w0) in [
            (Model::escape(0.05, 0.0, 1.0).unwrap(), 0.8),
            (Model::symmetric_cubic(0.1, 0.0, 1.0).unwrap(), 1.2),
            (Model::seventh_order(1.5, 1.0, 0.05, 0.0, 1.0).unwrap(), 1.0),
        ] {
            let r = RandomMelnikov::new(&model).unwrap();
            let f_m = r.melnikov.threshold(w0).unwrap();
            let eps = 1e-4;
            let s = move |_: f64| f_m * f_m / 2.0 / (2.0 * eps);
            let spec = BandDensity {
                density: &s,
                band: (w0 - eps, w0 + eps),
            };
            let sig = r.sigma_m(&spec).unwrap();
            let mu = r.melnikov.dissipation();
            assert!(rel(SQRT_2 * sig, mu) < 1e-7, "{} vs {mu}", SQRT_2 * sig);
            let line = r.sigma_m_lines(&[(w0, f_m)]).unwrap();
            assert!(rel(SQRT_2 * line, mu) < 1e-12);
        }
    }

    #[test]
    fn mean_positive_part_matches_quadrature() {
        for (mu, sigma) in [(0.3f64, 0.1f64), (0.1, 0.3), (-0.2, 0.1), (0.5, 0.05)] {
            // ∫0^∞ m·N(m; −μ, σ²) dm by Simpson's rule to 12σ.
            let n = 200000;
            let top = (-mu + 12.0 * sigma).max(12.0 * sigma);
            let h = top / n as f64;
            let q: f64 = (0..=n)
                .map(|i| {
                    let m = i as f64 * h;
                    let k = if i == 0 || i == n {
                        1.0 / 3.0
                    } else if i % 2 == 1 {
                        4.0 / 3.0
                    } else {
                        2.0 / 3.0
                    };
                    let z = (m + mu) / sigma;
                    k * m * (-0.5 * z * z).exp() / (sigma * (2.0 * PI).sqrt()) * h
                })
                .sum();
            let v = mean_positive_part(mu, sigma).unwrap();
            assert!(rel(v, q) < 1e-8, "mu={mu} sigma={sigma}: {v} vs {q}");
        }
        assert_eq!(mean_positive_part(0.3, 0.0).unwrap(), 0.0);
        assert_eq!(mean_positive_part(-0.3, 0.0).unwrap(), 0.3);
        assert!(mean_positive_part(0.3, -1.0).is_err());
        assert!(mean_positive_part(f64::NAN, 1.0).is_err());
    }

    #[test]
    fn flux_sums_the_branches_and_normalises_by_the_safe_area() {
        // Cubic with a bias: the eye's two orbits have means −(d ∓ |BΔx|),
        // Δx = 2; A = 2∫h2² = 4√2/3.
        let mut model = Model::symmetric_cubic(0.05, 0.0, 1.0).unwrap();
        model.bias = 0.01;
        let r = RandomMelnikov::new(&model).unwrap();
        let d = 0.1 * 2.0 * SQRT_2 / 3.0;
        let mut means = r.branch_means();
        means.sort_by(f64::total_cmp);
        assert!((means[0] + d + 0.02).abs() < 1e-12 && (means[1] + d - 0.02).abs() < 1e-12);
        let est = r.flux(0.05).unwrap();
        let expect = mean_positive_part(d - 0.02, 0.05).unwrap()
            + mean_positive_part(d + 0.02, 0.05).unwrap();
        assert!(rel(est.flux, expect) < 1e-12);
        assert!(rel(est.area, 4.0 * SQRT_2 / 3.0) < 1e-12);
        assert!(rel(est.rate, expect / est.area) < 1e-12);
        assert!(rel(est.rate_per_hour(0.5).unwrap(), est.rate * 1800.0) < 1e-12);
        assert!(est.rate_per_hour(0.0).is_err());
        // The flux grows with σ_M.
        assert!(r.flux(0.1).unwrap().flux > est.flux);
    }

    #[test]
    fn flux_map_is_one_quadrature_per_cell_and_deterministic() {
        // 41 × 41 cells of a two-parameter spectrum (level, centre) over a
        // precomputed table: each cell must equal the direct evaluation.
        let e = RandomMelnikov::new(&Model::escape(0.05, 0.0, 1.0).unwrap()).unwrap();
        let table = e.table((0.2, 2.5), DEFAULT_PANELS).unwrap();
        let p1: Vec<f64> = (0..41).map(|i| 1e-3 * (1.0 + i as f64)).collect();
        let p2: Vec<f64> = (0..41).map(|i| 0.6 + 0.02 * i as f64).collect();
        let density = |a: f64, c: f64, w: f64| a * (-((w - c) / 0.2).powi(2)).exp();
        let map = e.flux_map(&table, &p1, &p2, density).unwrap();
        assert_eq!(map.cells.len(), 41 * 41);
        let again = e.flux_map(&table, &p1, &p2, density).unwrap();
        assert_eq!(map, again);
        for &(i, j) in &[(0, 0), (20, 7), (40, 40), (3, 33)] {
            let (a, c) = (p1[i], p2[j]);
            let s = move |w: f64| density(a, c, w);
            let spec = BandDensity {
                density: &s,
                band: (0.2, 2.5),
            };
            let direct = e.flux_of(&spec).unwrap();
            let cell = map.get(i, j).unwrap();
            assert!(rel(cell.flux, direct.flux) < 1e-12);
        }
        assert!(map.get(0, 41).is_none());
        // More energy, more flux.
        assert!(map.get(40, 10).unwrap().flux > map.get(0, 10).unwrap().flux);
        // A NaN or negative spectrum value is an error, not a NaN cell.
        assert!(
            e.flux_map(&table, &p1, &p2, |_, _, _| f64::NAN).is_err()
                && e.flux_map(&table, &p1, &p2, |_, _, _| -1.0).is_err()
        );
        assert!(e.table((1.0, 0.5), 10).is_err() && e.table((0.1, 1.0), 0).is_err());
    }
}
