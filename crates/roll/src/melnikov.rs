//! The Melnikov threshold of transient capsize (first homoclinic or
//! heteroclinic tangency), for any restoring curve with saddles.
//!
//! Treating D(ẋ), B and F cos Ω(τ + τ0) as a perturbation of ẍ + R(x) = 0,
//! the distance between the saddle's stable and unstable manifolds is
//! proportional to
//!
//! ```text
//! M(τ0) = F·Re(e^{iΩτ0} C(Ω)) − ∫h2·D(h2) dτ + B·∫h2 dτ,
//! C(Ω) = ∫h2(τ) e^{iΩτ} dτ,
//! ∫h2·D(h2) dτ = 2ζ·∫h2² dτ + d2·∫|h2|³ dτ + d3·∫h2⁴ dτ,
//! ```
//!
//! so M has simple zeros (tangency is passed) once F > F_M(Ω) =
//! (∫h2 D(h2) dτ − |B·Δx|)/|C(Ω)|, Δx = ∫h2 dτ the orbit's net displacement
//! (zero for a homoclinic loop). In wave slope, F = Ak·Ω²/φ_v gives
//! Ak_min(Ω) = F_M(Ω)·φ_v/Ω². Criterion 1 is min_Ω Ak_min; criterion 2 the
//! area S = ∫_{Ω1}^{Ω2} Ak_min dΩ.

use crate::error::{Result, RollError, positive};
use crate::model::{Damping, Model};
use crate::numerics::{check_range, minimise_scanned};
use crate::quadrature::gauss_legendre_unit;
use crate::separatrix::Separatrix;
use crate::ship::wave_slope;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// The Melnikov integrals of a model's separatrix.
#[derive(Debug, Clone, PartialEq)]
pub struct Melnikov {
    /// The unperturbed separatrix.
    pub separatrix: Separatrix,
    /// ∫h2² dτ.
    pub i2: f64,
    /// ∫|h2|³ dτ.
    pub i3: f64,
    /// ∫h2⁴ dτ.
    pub i4: f64,
    /// The damping D(ẋ).
    pub damping: Damping,
    /// The bias B.
    pub bias: f64,
}

/// One point of the Melnikov curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MelnikovPoint {
    /// Ω.
    pub omega: f64,
    /// F_M(Ω).
    pub f: f64,
    /// Ak_min(Ω) = F_M·φ_v/Ω².
    pub ak: f64,
}

/// A point of the Melnikov curve as a row of its table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MelnikovRow {
    /// Ω.
    pub omega: f64,
    /// F_M(Ω).
    #[serde(rename = "F_M")]
    pub f_m: f64,
    /// Ak_min(Ω).
    #[serde(rename = "Ak_min")]
    pub ak_min: f64,
}

impl MelnikovPoint {
    /// The point as a row of the curve's table.
    pub fn row(&self) -> MelnikovRow {
        MelnikovRow {
            omega: self.omega,
            f_m: self.f,
            ak_min: self.ak,
        }
    }
}

/// Criterion 1: the lowest points of the Melnikov curve on [Ω1, Ω2].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MelnikovMinimum {
    /// Ω at the minimum of F_M.
    pub omega_f: f64,
    /// min F_M.
    pub f_min: f64,
    /// Ω at the minimum of Ak_min.
    pub omega_ak: f64,
    /// min Ak_min (criterion 1).
    pub ak_min: f64,
}

impl Melnikov {
    /// The separatrix and integrals of `model` (its forcing is ignored).
    pub fn new(model: &Model) -> Result<Self> {
        let separatrix = Separatrix::new(&model.restoring)?;
        Ok(Self {
            i2: separatrix.moment(2),
            i3: separatrix.moment(3),
            i4: separatrix.moment(4),
            separatrix,
            damping: model.damping,
            bias: model.bias,
        })
    }

    /// The energy dissipated along the orbit, ∫h2·D(h2) dτ, less the bias's
    /// work |B·Δx| (never negative).
    pub fn dissipation(&self) -> f64 {
        (self.orbit_dissipation() - (self.bias * self.separatrix.displacement()).abs()).max(0.0)
    }

    /// The energy dissipated along the orbit, ∫h2·D(h2) dτ, without the
    /// bias's work.
    pub fn orbit_dissipation(&self) -> f64 {
        self.damping.linear * self.i2
            + self.damping.quadratic * self.i3
            + self.damping.cubic * self.i4
    }

    /// |C(Ω)| = |∫h2 e^{iΩτ} dτ|.
    pub fn forcing_integral(&self, omega: f64) -> Result<f64> {
        positive("frequency Omega", omega)?;
        Ok(self.separatrix.forcing_amplitude(omega))
    }

    /// The threshold F_M(Ω).
    pub fn threshold(&self, omega: f64) -> Result<f64> {
        let c = self.forcing_integral(omega)?;
        if c.is_nan() || c <= 0.0 || c.is_infinite() {
            return Err(RollError::NoConvergence {
                method: "Melnikov",
                reason: format!("the forcing integral vanishes at Omega = {omega} (no threshold)"),
            });
        }
        Ok(self.dissipation() / c)
    }

    /// Ak_min(Ω) = F_M(Ω)·φ_v/Ω² (φ_v in radians).
    pub fn ak_min(&self, omega: f64, phi_v: f64) -> Result<f64> {
        positive("phi_v", phi_v)?;
        Ok(wave_slope(self.threshold(omega)?, omega, phi_v))
    }

    /// The curve at the given Ω (in parallel; the order is kept).
    pub fn curve(&self, omegas: &[f64], phi_v: f64) -> Result<Vec<MelnikovPoint>> {
        positive("phi_v", phi_v)?;
        omegas
            .par_iter()
            .map(|&omega| {
                let f = self.threshold(omega)?;
                Ok(MelnikovPoint {
                    omega,
                    f,
                    ak: wave_slope(f, omega, phi_v),
                })
            })
            .collect()
    }

    /// Criterion 1: the minima of F_M and of Ak_min over [Ω1, Ω2] (a 200-point
    /// scan refined by golden-section search).
    pub fn criterion1(&self, omega1: f64, omega2: f64, phi_v: f64) -> Result<MelnikovMinimum> {
        check_range(omega1, omega2)?;
        positive("phi_v", phi_v)?;
        let (omega_f, f_min) = minimise_scanned(|w| self.threshold(w), omega1, omega2, 200)?;
        let (omega_ak, ak_min) = minimise_scanned(|w| self.ak_min(w, phi_v), omega1, omega2, 200)?;
        Ok(MelnikovMinimum {
            omega_f,
            f_min,
            omega_ak,
            ak_min,
        })
    }

    /// Criterion 2: S = ∫_{Ω1}^{Ω2} Ak_min(Ω) dΩ (composite Gauss–Legendre).
    pub fn criterion2(&self, omega1: f64, omega2: f64, phi_v: f64) -> Result<f64> {
        check_range(omega1, omega2)?;
        positive("phi_v", phi_v)?;
        let (x, w) = gauss_legendre_unit(10);
        let panels = 32;
        let h = (omega2 - omega1) / panels as f64;
        let mut s = 0.0;
        for p in 0..panels {
            for (&t, &wt) in x.iter().zip(&w) {
                s += wt * h * self.ak_min(omega1 + (p as f64 + t) * h, phi_v)?;
            }
        }
        Ok(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    // Closed forms derived by hand in the module's tests doc:
    // escape: h2 = (3/2)sech²(τ/2)tanh(τ/2), ∫h2² = 6/5, |C| = 6πΩ²/sinh(πΩ)
    //   ⇒ F_M/2ζ = sinh(πΩ)/(5πΩ²);
    // cubic: h2 = sech²(τ/√2)/√2, ∫h2² = 2√2/3, |C| = √2πΩ/sinh(πΩ/√2)
    //   ⇒ F_M/2ζ = 2 sinh(πΩ/√2)/(3πΩ).
    fn rel(a: f64, b: f64) -> f64 {
        ((a - b) / b).abs()
    }

    #[test]
    fn escape_threshold_matches_closed_form() {
        let zeta = 0.05;
        let m = Melnikov::new(&Model::escape(zeta, 0.0, 1.0).unwrap()).unwrap();
        for i in 1..=60 {
            let w = 0.05 * i as f64;
            let exact = 2.0 * zeta * (PI * w).sinh() / (5.0 * PI * w * w);
            assert!(rel(m.threshold(w).unwrap(), exact) < 1e-10, "Omega={w}");
        }
    }

    #[test]
    fn cubic_and_seventh_order_reduction_match_closed_form() {
        let zeta = 0.1;
        let cubic = Melnikov::new(&Model::symmetric_cubic(zeta, 0.0, 1.0).unwrap()).unwrap();
        let seventh =
            Melnikov::new(&Model::seventh_order(-1.0, 0.0, zeta, 0.0, 1.0).unwrap()).unwrap();
        for i in 1..=60 {
            let w = 0.05 * i as f64;
            let exact = 2.0 * zeta * 2.0 * (PI * w / 2f64.sqrt()).sinh() / (3.0 * PI * w);
            assert!(rel(cubic.threshold(w).unwrap(), exact) < 1e-10, "Omega={w}");
            assert!(
                rel(seventh.threshold(w).unwrap(), exact) < 1e-10,
                "Omega={w}"
            );
        }
    }

    #[test]
    fn criteria_agree_with_brute_force() {
        let m = Melnikov::new(&Model::seventh_order(1.5, 1.0, 0.05, 0.0, 1.0).unwrap()).unwrap();
        let phi_v = 50f64.to_radians();
        let c1 = m.criterion1(0.3, 2.5, phi_v).unwrap();
        let brute = (0..=20000)
            .map(|i| 0.3 + 2.2 * i as f64 / 20000.0)
            .map(|w| m.ak_min(w, phi_v).unwrap())
            .fold(f64::INFINITY, f64::min);
        assert!(c1.ak_min <= brute + 1e-12 && brute - c1.ak_min < 1e-7);
        let s = m.criterion2(0.5, 1.5, phi_v).unwrap();
        let n = 20000;
        let trap: f64 = (0..=n)
            .map(|i| {
                let w = 0.5 + i as f64 / n as f64;
                let k = if i == 0 || i == n { 0.5 } else { 1.0 };
                k * m.ak_min(w, phi_v).unwrap() / n as f64
            })
            .sum();
        assert!(rel(s, trap) < 1e-7);
    }

    #[test]
    fn nonlinear_damping_adds_the_higher_moments() {
        // Escape: ∫|h2|³ dτ by brute force in τ on the closed-form orbit.
        let mut model = Model::escape(0.0, 0.0, 1.0).unwrap();
        model.damping.quadratic = 0.1;
        let m = Melnikov::new(&model).unwrap();
        let n = 200000;
        let h = 80.0 / n as f64;
        let i3: f64 = (0..=n)
            .map(|i| {
                let t = -40.0 + i as f64 * h;
                let c = 1.0 / (0.5 * t).cosh();
                (1.5 * c * c * (0.5 * t).tanh()).abs().powi(3) * h
            })
            .sum();
        assert!(rel(m.i3, i3) < 1e-9);
        assert!(rel(m.dissipation(), 0.1 * i3) < 1e-9);
    }

    #[test]
    fn bad_input_is_an_error() {
        let m = Melnikov::new(&Model::escape(0.05, 0.0, 1.0).unwrap()).unwrap();
        assert!(m.threshold(0.0).is_err());
        assert!(m.threshold(f64::NAN).is_err());
        assert!(m.criterion1(1.0, 0.5, 1.0).is_err());
        assert!(m.ak_min(1.0, -1.0).is_err());
    }
}
