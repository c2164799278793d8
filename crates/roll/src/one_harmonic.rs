//! The paper's one-harmonic balance x = x0 cos(Ωτ − θ) for a symmetric
//! polynomial restoring R(x) = Σ c_k x^k (odd k), with linear damping 2ζ.
//!
//! Projecting R(x0 cos ψ) on cos ψ gives R ≈ x0·M(x0)·cos ψ with the
//! describing coefficient derived here from (1/π)∫cos^{k+1}ψ dψ =
//! C(k+1, (k+1)/2)/2^k:
//!
//! ```text
//! M(x0) = Σ_{k odd} c_k · C(k+1, (k+1)/2)/2^k · x0^{k−1}
//!       (= 1 + 3/4·c3 x0² + 5/8·c5 x0⁴ + 35/64·c7 x0⁶ + …),
//! F² = x0²·[(M − Ω²)² + 4ζ²Ω²]                       (amplitude equation),
//! ```
//!
//! Everything is then parametrised by x0. At fixed F, Ω² = M − 2ζ² ±
//! √((M − 2ζ²)² − M² + F²/x0²). The fold (∂F/∂x0 = 0 at fixed Ω) solves
//! w² − (2M + x0M' − 4ζ²)w + M² + x0MM' = 0 for w = Ω². The
//! symmetry-breaking locus is the zero set of the Hill determinant of the
//! variational equation with the perturbation b0 + b2c cos 2ψ + b2s sin 2ψ
//! (see [`crate::harmonic_balance`]), found in Ω for each x0.

use crate::error::{Result, RollError, positive};
use crate::harmonic_balance::HarmonicBalance;
use crate::model::{Model, Restoring};
use serde::{Deserialize, Serialize};

/// The one-harmonic balance of a symmetric polynomial model.
#[derive(Debug, Clone)]
pub struct OneHarmonic {
    /// M(x0) = Σ_j m[j]·x0^j (even powers only).
    pub m: Vec<f64>,
    /// ζ.
    pub zeta: f64,
    hb: HarmonicBalance,
}

/// A point (Ω, F) of a locus with its amplitude x0.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LocusPoint {
    /// The amplitude x0.
    pub x0: f64,
    /// Ω.
    pub omega: f64,
    /// F.
    pub f: f64,
}

fn binomial(n: usize, k: usize) -> f64 {
    (0..k).fold(1.0, |acc, i| acc * (n - i) as f64 / (i + 1) as f64)
}

impl OneHarmonic {
    /// Requires an odd polynomial R, B = 0 and linear damping only.
    pub fn new(model: &Model) -> Result<Self> {
        let Restoring::Polynomial(p) = &model.restoring else {
            return Err(RollError::InvalidParameter {
                name: "restoring",
                reason: "the one-harmonic closed forms need a polynomial R".into(),
            });
        };
        if !p.is_odd() || model.bias != 0.0 {
            return Err(RollError::InvalidParameter {
                name: "restoring",
                reason: "x0 cos(Omega tau - theta) needs a symmetric system (odd R, B = 0); use harmonic balance with a bias term".into(),
            });
        }
        if model.damping.quadratic != 0.0 || model.damping.cubic != 0.0 {
            return Err(RollError::InvalidParameter {
                name: "damping",
                reason: "the one-harmonic closed forms take linear damping only".into(),
            });
        }
        let mut m = vec![0.0; p.coeffs.len().max(1)];
        for (k, &c) in p.coeffs.iter().enumerate() {
            if k % 2 == 1 {
                m[k - 1] += c * binomial(k + 1, k.div_ceil(2)) / f64::powi(2.0, k as i32);
            }
        }
        Ok(Self {
            m,
            zeta: 0.5 * model.damping.linear,
            hb: HarmonicBalance::new(model, 1)?,
        })
    }

    /// M(x0).
    pub fn m_of(&self, x0: f64) -> f64 {
        self.m.iter().rev().fold(0.0, |a, &c| a * x0 + c)
    }

    /// M'(x0).
    pub fn dm_of(&self, x0: f64) -> f64 {
        self.m
            .iter()
            .enumerate()
            .skip(1)
            .rev()
            .fold(0.0, |a, (j, &c)| a * x0 + j as f64 * c)
    }

    /// F(x0, Ω) from the amplitude equation.
    pub fn forcing(&self, x0: f64, omega: f64) -> f64 {
        let w = omega * omega;
        x0 * ((self.m_of(x0) - w).powi(2) + 4.0 * self.zeta * self.zeta * w).sqrt()
    }

    /// The response curve at fixed F: for each x0 in (0, x0_max] (n points)
    /// the real Ω > 0 (low and high branch) with F(x0, Ω) = F.
    pub fn response(&self, f: f64, x0_max: f64, n: usize) -> Result<Vec<LocusPoint>> {
        positive("forcing F", f)?;
        positive("x0_max", x0_max)?;
        let z2 = self.zeta * self.zeta;
        let mut out = Vec::new();
        for i in 1..=n.max(2) {
            let x0 = x0_max * i as f64 / n.max(2) as f64;
            let m = self.m_of(x0);
            let disc = (m - 2.0 * z2).powi(2) - m * m + (f / x0).powi(2);
            if disc < 0.0 {
                continue;
            }
            for s in [-1.0, 1.0] {
                let w = m - 2.0 * z2 + s * disc.sqrt();
                if w > 0.0 {
                    out.push(LocusPoint {
                        x0,
                        omega: w.sqrt(),
                        f,
                    });
                }
            }
        }
        Ok(out)
    }

    /// The fold locus: for each x0 in (0, x0_max] the roots w = Ω² > 0 of the
    /// fold quadratic, as (x0, Ω, F); `branch` 0 is the lower-Ω root.
    pub fn fold_locus(&self, x0_max: f64, n: usize) -> Result<[Vec<LocusPoint>; 2]> {
        positive("x0_max", x0_max)?;
        let z2 = self.zeta * self.zeta;
        let mut out = [Vec::new(), Vec::new()];
        for i in 1..=n.max(2) {
            let x0 = x0_max * i as f64 / n.max(2) as f64;
            let (m, dm) = (self.m_of(x0), self.dm_of(x0));
            let b = 2.0 * m + x0 * dm - 4.0 * z2;
            let c = m * m + x0 * m * dm;
            let disc = b * b - 4.0 * c;
            if disc < 0.0 {
                continue;
            }
            for (k, s) in [-1.0, 1.0].into_iter().enumerate() {
                let w = 0.5 * (b + s * disc.sqrt());
                if w > 0.0 {
                    out[k].push(LocusPoint {
                        x0,
                        omega: w.sqrt(),
                        f: self.forcing(x0, w.sqrt()),
                    });
                }
            }
        }
        Ok(out)
    }

    /// The cosine coefficients (p0, p2, p4) of the stiffness
    /// R'(x0 cos ψ) = p0 + p2 cos 2ψ + p4 cos 4ψ + … (trapezoidal rule on
    /// the discretisation's points, exact for the polynomial).
    pub fn stiffness_harmonics(&self, x0: f64) -> [f64; 3] {
        let q = 2 * self.hb.q;
        let mut p = [0.0; 3];
        for i in 0..q {
            let psi = std::f64::consts::TAU * i as f64 / q as f64;
            let a = self.hb.model.restoring.derivative(x0 * psi.cos());
            p[0] += a / q as f64;
            p[1] += 2.0 * a * (2.0 * psi).cos() / q as f64;
            p[2] += 2.0 * a * (4.0 * psi).cos() / q as f64;
        }
        p
    }

    /// The determinant of the variational equation balanced on
    /// ξ = b0 + b2c cos 2ψ + b2s sin 2ψ (derived here; cf. [SCT eqs. 27–29]):
    ///
    /// ```text
    /// | p0    p2/2               0                 |
    /// | p2    p0 + p4/2 − 4Ω²    4ζΩ               |
    /// | 0     −4ζΩ               p0 − p4/2 − 4Ω²   |
    /// ```
    pub fn symmetry_breaking_determinant(&self, p: [f64; 3], omega: f64) -> f64 {
        let [p0, p2, p4] = p;
        let w2 = 4.0 * omega * omega;
        let d = 4.0 * self.zeta * omega;
        let (a22, a33) = (p0 + 0.5 * p4 - w2, p0 - 0.5 * p4 - w2);
        p0 * (a22 * a33 + d * d) - 0.5 * p2 * (p2 * a33)
    }

    /// The symmetry-breaking locus: for each x0 in (0, x0_max] the Ω in
    /// [Ω_lo, Ω_hi] where the Hill determinant vanishes (scan of 120 points,
    /// then bisection), with F from the amplitude equation.
    pub fn symmetry_breaking_locus(
        &self,
        x0_max: f64,
        n: usize,
        omega_lo: f64,
        omega_hi: f64,
    ) -> Result<Vec<LocusPoint>> {
        positive("x0_max", x0_max)?;
        crate::numerics::check_range(omega_lo, omega_hi)?;
        let mut out = Vec::new();
        let scan = 120;
        for i in 1..=n.max(2) {
            let x0 = x0_max * i as f64 / n.max(2) as f64;
            let p = self.stiffness_harmonics(x0);
            let det = |w: f64| self.symmetry_breaking_determinant(p, w);
            let mut w0 = omega_lo;
            let mut d0 = det(w0);
            for k in 1..=scan {
                let w1 = omega_lo + (omega_hi - omega_lo) * k as f64 / scan as f64;
                let d1 = det(w1);
                if d0.signum() != d1.signum() {
                    let (a, b) =
                        crate::numerics::bisect(|c| det(c).signum() == d0.signum(), w0, w1, 52);
                    let w = 0.5 * (a + b);
                    out.push(LocusPoint {
                        x0,
                        omega: w,
                        f: self.forcing(x0, w),
                    });
                }
                w0 = w1;
                d0 = d1;
            }
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn describing_coefficient_matches_numerical_projection() {
        let model = Model::seventh_order(1.5, 1.0, 0.05, 0.0, 1.0).unwrap();
        let oh = OneHarmonic::new(&model).unwrap();
        // Printed values of [SCT eq. 16] would be 3/4, −5/8, 9/16; ours
        // come from the binomials (35/64 for x⁷), checked by quadrature here.
        for i in 1..10 {
            let x0 = 0.1 * i as f64;
            let n = 4096;
            let proj: f64 = (0..n)
                .map(|k| {
                    let psi = 2.0 * PI * k as f64 / n as f64;
                    model.restoring.eval(x0 * psi.cos()) * psi.cos()
                })
                .sum::<f64>()
                * 2.0
                / n as f64;
            assert!((oh.m_of(x0) - proj / x0).abs() < 1e-13, "x0={x0}");
            let h = 1e-6;
            let fd = (oh.m_of(x0 + h) - oh.m_of(x0 - h)) / (2.0 * h);
            assert!((fd - oh.dm_of(x0)).abs() < 1e-8);
        }
    }

    #[test]
    fn fold_locus_is_where_the_one_harmonic_continuation_folds() {
        let model = Model::symmetric_cubic(0.05, 0.0, 1.0).unwrap();
        let oh = OneHarmonic::new(&model).unwrap();
        let folds = oh.fold_locus(0.7, 50).unwrap();
        // On the fold locus dF/dx0 = 0 at fixed Ω: check by differences.
        for p in folds.iter().flatten() {
            let h = 1e-5;
            let d = (oh.forcing(p.x0 + h, p.omega) - oh.forcing(p.x0 - h, p.omega)) / (2.0 * h);
            assert!(d.abs() < 1e-6, "{p:?} dF/dx0={d}");
        }
        // And the continuation of the same balance (N = 1) from rest folds
        // at the lower fold's F.
        let p = folds[0][10];
        let wp = crate::wedge::wedge_point(
            &model,
            crate::wedge::ResponseMethod::HarmonicBalance(1),
            p.omega,
            &Default::default(),
        )
        .unwrap();
        assert!((wp.f_fold.unwrap() - p.f).abs() < 1e-7, "{wp:?} vs {p:?}");
    }

    #[test]
    fn closed_form_hill_determinant_matches_the_numerical_one() {
        let model = Model::seventh_order(1.5, 1.0, 0.05, 0.0, 1.0).unwrap();
        let oh = OneHarmonic::new(&model).unwrap();
        for i in 1..10 {
            let x0 = 0.1 * i as f64;
            let p = oh.stiffness_harmonics(x0);
            for w in [0.5, 0.9, 1.3] {
                let a = oh.symmetry_breaking_determinant(p, w);
                let b = oh.hb.hill_determinant(&[x0, 0.0], w);
                assert!(
                    (a - b).abs() < 1e-10 * b.abs().max(1e-3),
                    "x0={x0} Omega={w}: {a} vs {b}"
                );
            }
        }
    }

    #[test]
    fn asymmetric_or_tabulated_is_refused() {
        assert!(OneHarmonic::new(&Model::escape(0.05, 0.0, 1.0).unwrap()).is_err());
    }
}
