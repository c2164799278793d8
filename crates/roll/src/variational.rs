//! The variational equation of the roll model ([SCT eq. 23] written
//! for the general model).
//!
//! A perturbation ξ of a solution x(τ) obeys, to first order,
//!
//! ```text
//! ξ'' + D'(ẋ)·ξ' + R'(x)·ξ = 0,
//! ```
//!
//! i.e. (ξ, ξ')' = J(x, ẋ)·(ξ, ξ') with J the Jacobian of the right-hand
//! side ([`Model::jacobian`]). Integrating the fundamental matrix Φ with
//! Φ' = J·Φ, Φ(τ0) = I alongside the orbit over one forcing period gives the
//! monodromy matrix, whose eigenvalues are the Floquet multipliers. By
//! Liouville's formula det Φ(τ) = exp(∫ tr J) = exp(−∫ D'(ẋ) dτ); for
//! linear damping that is exp(−2ζ·τ).

use crate::error::Result;
use crate::integrate::{Stepper, StepperOptions, System, Tolerances};
use crate::model::Model;

/// The roll equation augmented with its variational equation: the state is
/// (x, ẋ, Φ11, Φ12, Φ21, Φ22) with Φ the 2×2 fundamental matrix, row-major.
#[derive(Clone, Copy, Debug)]
pub struct Variational<'a> {
    /// The roll model.
    pub model: &'a Model,
}

impl Variational<'_> {
    #[inline]
    fn augment(&self, f: [f64; 2], y: &[f64; 6]) -> [f64; 6] {
        let j = self.model.jacobian([y[0], y[1]]);
        // (JΦ)_{ik} = Σ_m J_im Φ_mk, Φ_mk = y[2 + 2m + k].
        let p = [[y[2], y[3]], [y[4], y[5]]];
        [
            f[0],
            f[1],
            j[0][0] * p[0][0] + j[0][1] * p[1][0],
            j[0][0] * p[0][1] + j[0][1] * p[1][1],
            j[1][0] * p[0][0] + j[1][1] * p[1][0],
            j[1][0] * p[0][1] + j[1][1] * p[1][1],
        ]
    }
}

impl System<6> for Variational<'_> {
    #[inline]
    fn rhs(&self, t: f64, y: &[f64; 6]) -> [f64; 6] {
        self.augment(self.model.rhs(t, [y[0], y[1]]), y)
    }

    #[inline]
    fn harmonic(&self) -> Option<(f64, f64)> {
        System::<2>::harmonic(self.model)
    }

    #[inline]
    fn rhs_harmonic(&self, t: f64, c: f64, s: f64, y: &[f64; 6]) -> [f64; 6] {
        self.augment(
            System::<2>::rhs_harmonic(self.model, t, c, s, &[y[0], y[1]]),
            y,
        )
    }
}

/// The augmented initial state (y0, Φ = I).
#[inline]
pub fn augmented(y0: [f64; 2]) -> [f64; 6] {
    [y0[0], y0[1], 1.0, 0.0, 0.0, 1.0]
}

/// Splits an augmented state into (y, Φ).
#[inline]
pub fn split(z: &[f64; 6]) -> ([f64; 2], [[f64; 2]; 2]) {
    ([z[0], z[1]], [[z[2], z[3]], [z[4], z[5]]])
}

/// Integrates the orbit from (t0, y0) over `period` together with Φ and
/// returns the end state and the monodromy matrix Φ(t0 + period).
///
/// The tolerances apply to all six components. `period` may be any nonzero
/// duration (e.g. n forcing periods for a period-n orbit).
pub fn monodromy(
    model: &Model,
    t0: f64,
    y0: [f64; 2],
    period: f64,
    tol: &Tolerances,
) -> Result<([f64; 2], [[f64; 2]; 2])> {
    crate::error::finite("period", period)?;
    let sys = Variational { model };
    let mut st = Stepper::new(&sys, t0, augmented(y0), *tol, StepperOptions::default())?;
    st.advance_to(t0 + period)?;
    Ok(split(&st.y()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn monodromy_matches_finite_differences_of_the_flow() {
        let m = Model::escape(0.05, 0.06, 0.85).unwrap();
        let tol = Tolerances::new(1e-12, 1e-14).unwrap();
        let t = m.forcing.period();
        let y0 = [0.1, -0.05];
        let (_, phi) = monodromy(&m, 0.0, y0, t, &tol).unwrap();
        let h = 1e-6;
        for k in 0..2 {
            let mut yp = y0;
            let mut ym = y0;
            yp[k] += h;
            ym[k] -= h;
            let fp = crate::integrate::advance(&m, 0.0, yp, t, &tol).unwrap();
            let fm = crate::integrate::advance(&m, 0.0, ym, t, &tol).unwrap();
            for i in 0..2 {
                let fd = (fp[i] - fm[i]) / (2.0 * h);
                assert!(
                    (fd - phi[i][k]).abs() < 1e-6,
                    "Φ[{i}][{k}] {} vs {fd}",
                    phi[i][k]
                );
            }
        }
    }
}
