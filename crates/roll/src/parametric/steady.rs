//! The steady parametric roll on the principal resonance by first-order
//! averaging of
//!
//! ```text
//! ẍ + 2ζẋ + (1 + h·cos Ω_e τ)·x + c3·x³ + c5·x⁵ = 0
//! ```
//!
//! with the response at half the encounter frequency, ω = Ω_e/2.
//!
//! **Derivation.** Write ẍ + ω²x = f with
//! f = (ω² − 1)·x − 2ζẋ − h·cos(Ω_e τ)·x − c3·x³ − c5·x⁵, and vary the
//! parameters: x = A·cos ψ, ẋ = −A·ω·sin ψ, ψ = ωτ + ϕ, so that
//! A' = −(f/ω)·sin ψ and A·ϕ' = −(f/ω)·cos ψ. With Ω_e τ = 2ψ − 2ϕ and the
//! averages over ψ (⟨cos⁴⟩ = 3/8, ⟨cos⁶⟩ = 5/16,
//! ⟨cos(2ψ − 2ϕ)·cos ψ·sin ψ⟩ = ¼·sin 2ϕ, ⟨cos(2ψ − 2ϕ)·cos²ψ⟩ = ¼·cos 2ϕ):
//!
//! ```text
//! A' = −ζ·A + (h·A/(4ω))·sin 2ϕ
//! ϕ' = −(1/ω)·[(ω² − 1)/2 − (h/4)·cos 2ϕ − Q(A²)],   Q(s) = (3/8)·c3·s + (5/16)·c5·s².
//! ```
//!
//! Steady nonzero roll: sin 2ϕ = 4ωζ/h and Q(A²) = (ω² − 1)/2 − (h/4)·cos 2ϕ,
//! cos 2ϕ = ±√(1 − (4ωζ/h)²). At A = 0 this is the **tongue**
//! (ω² − 1)² + 4ω²ζ² = h²/4, i.e. ω² = 1 − 2ζ² ± √(h²/4 − 4ζ² + 4ζ⁴): the
//! threshold at ω = 1 is h = 4ζ, and undamped ω² = 1 ± h/2, the first
//! Mathieu tongue δ = 1/4 ∓ ε/2 under δ = 1/Ω_e², ε = h/Ω_e² ([`super::chart`]).
//!
//! **The amplitude curve** is explicit in A: eliminating ϕ,
//! ((w − 1)/2 − Q)² = h²/16 − ζ²·w with w = ω², so
//! w = (1 + 2Q − 2ζ²) ± √D, D = h²/4 + 4ζ⁴ − 4ζ²·(1 + 2Q). The two branches
//! leave the tongue's edges at A = 0 and join at the **fold** D = 0, the
//! largest amplitude (for a hardening curve). No continuation is needed:
//! [`Averaged::curve`] samples A, [`Averaged::amplitudes_at`] solves the
//! quadratic in A² at one Ω_e.
//!
//! **Stability** of a steady roll: the Jacobian of (A', ϕ') there is
//! [[0, A·(h/(2ω))·cos 2ϕ], [(2A/ω)·Q'(A²), −2ζ]]: the trace is −2ζ < 0, so
//! it is stable iff the determinant −(h·A²/ω²)·cos 2ϕ·Q'(A²) > 0, i.e.
//! cos 2ϕ·Q'(A²) < 0.

use crate::error::{Result, RollError, finite, non_negative, positive};
use serde::Serialize;

/// The averaged principal parametric resonance.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Averaged {
    /// ζ ≥ 0.
    pub zeta: f64,
    /// h > 0, the relative stiffness modulation.
    pub h: f64,
    /// c3, the cubic coefficient of the restoring.
    pub c3: f64,
    /// c5, the quintic coefficient.
    pub c5: f64,
}

/// A steady parametric roll of the averaged equations.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AveragedPoint {
    /// Ω_e.
    pub omega_e: f64,
    /// The roll amplitude A (scaled).
    pub amplitude: f64,
    /// 2ϕ (rad): x = A·cos(Ω_e τ/2 + ϕ).
    pub two_phi: f64,
    /// Whether the averaged equations make it stable.
    pub stable: bool,
}

/// The amplitude curve: the branch from the lower tongue edge, the one
/// from the upper edge, and their fold if they meet.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AmplitudeCurve {
    /// w = (1 + 2Q − 2ζ²) − √D: from the lower edge.
    pub lower: Vec<AveragedPoint>,
    /// w = (1 + 2Q − 2ζ²) + √D: from the upper edge.
    pub upper: Vec<AveragedPoint>,
    /// Where D = 0 (the largest amplitude of a closed curve).
    pub fold: Option<AveragedPoint>,
}

/// The positive roots of a·s² + b·s + c = 0, increasing.
fn positive_roots(a: f64, b: f64, c: f64) -> Vec<f64> {
    let mut r = Vec::new();
    if a == 0.0 {
        if b != 0.0 {
            r.push(-c / b);
        }
    } else {
        let d = b * b - 4.0 * a * c;
        if d >= 0.0 {
            let q = -0.5 * (b + b.signum() * d.sqrt());
            let (r1, r2) = (q / a, if q != 0.0 { c / q } else { 0.0 });
            r.push(r1);
            if d > 0.0 {
                r.push(r2);
            }
        }
    }
    r.retain(|s| *s > 0.0 && s.is_finite());
    r.sort_by(f64::total_cmp);
    r
}

impl Averaged {
    /// Checked: ζ ≥ 0, h > 0, c3 and c5 finite.
    pub fn new(zeta: f64, h: f64, c3: f64, c5: f64) -> Result<Self> {
        non_negative("zeta", zeta)?;
        positive("h", h)?;
        finite("c3", c3)?;
        finite("c5", c5)?;
        Ok(Self { zeta, h, c3, c5 })
    }

    /// Q(s) = (3/8)·c3·s + (5/16)·c5·s².
    pub fn q(&self, s: f64) -> f64 {
        s * (0.375 * self.c3 + 0.3125 * self.c5 * s)
    }

    /// Q'(s).
    fn dq(&self, s: f64) -> f64 {
        0.375 * self.c3 + 0.625 * self.c5 * s
    }

    /// The tongue's edges (Ω_lo, Ω_hi) where the roll bifurcates from zero,
    /// or `None` when h ≤ 4ζ·√(1 − ζ²) (no instability).
    pub fn tongue_edges(&self) -> Option<(f64, f64)> {
        let z2 = self.zeta * self.zeta;
        let d = 0.25 * self.h * self.h - 4.0 * z2 + 4.0 * z2 * z2;
        if d <= 0.0 {
            return None;
        }
        let (w_lo, w_hi) = (1.0 - 2.0 * z2 - d.sqrt(), 1.0 - 2.0 * z2 + d.sqrt());
        Some((2.0 * w_lo.max(0.0).sqrt(), 2.0 * w_hi.sqrt()))
    }

    fn point(&self, w: f64, s: f64) -> Option<AveragedPoint> {
        if w <= 0.0 || s < 0.0 {
            return None;
        }
        let om = w.sqrt();
        let sin2 = 4.0 * om * self.zeta / self.h;
        let cos2 = (4.0 / self.h) * (0.5 * (w - 1.0) - self.q(s));
        Some(AveragedPoint {
            omega_e: 2.0 * om,
            amplitude: s.sqrt(),
            two_phi: sin2.atan2(cos2),
            stable: cos2 * self.dq(s) < 0.0,
        })
    }

    /// The steady nonzero rolls at Ω_e > 0, increasing in amplitude
    /// (none outside the resonance).
    pub fn amplitudes_at(&self, omega_e: f64) -> Result<Vec<AveragedPoint>> {
        positive("Omega_e", omega_e)?;
        let om = 0.5 * omega_e;
        let r = 4.0 * om * self.zeta / self.h;
        if r > 1.0 {
            return Ok(Vec::new());
        }
        let root = (1.0 - r * r).sqrt();
        let mut out = Vec::new();
        for sign in [1.0, -1.0] {
            let rhs = 0.5 * (om * om - 1.0) - 0.25 * self.h * sign * root;
            for s in positive_roots(0.3125 * self.c5, 0.375 * self.c3, -rhs) {
                out.extend(self.point(om * om, s));
            }
            if root == 0.0 {
                break;
            }
        }
        out.sort_by(|a, b| a.amplitude.total_cmp(&b.amplitude));
        Ok(out)
    }

    /// The amplitude curve sampled at `n` amplitudes in (0, a_max], each
    /// branch stopping at the fold (D < 0) or where ω² ≤ 0.
    pub fn curve(&self, a_max: f64, n: usize) -> Result<AmplitudeCurve> {
        positive("a_max", a_max)?;
        if !(1..=1_000_000).contains(&n) {
            return Err(RollError::InvalidParameter {
                name: "n",
                reason: format!("must be in 1..=1000000, got {n}"),
            });
        }
        let z2 = self.zeta * self.zeta;
        let disc =
            |s: f64| 0.25 * self.h * self.h + 4.0 * z2 * z2 - 4.0 * z2 * (1.0 + 2.0 * self.q(s));
        let mut c = AmplitudeCurve {
            lower: Vec::new(),
            upper: Vec::new(),
            fold: None,
        };
        for i in 0..=n {
            let a = a_max * i as f64 / n as f64;
            let s = a * a;
            let d = disc(s);
            if d < 0.0 {
                continue;
            }
            let mid = 1.0 + 2.0 * self.q(s) - 2.0 * z2;
            c.lower.extend(self.point(mid - d.sqrt(), s));
            c.upper.extend(self.point(mid + d.sqrt(), s));
        }
        // The fold: Q(s) = ((h²/4 + 4ζ⁴)/(4ζ²) − 1)/2, the smallest s > 0.
        if self.zeta > 0.0 {
            let qf = 0.5 * ((0.25 * self.h * self.h + 4.0 * z2 * z2) / (4.0 * z2) - 1.0);
            if let Some(&s) = positive_roots(0.3125 * self.c5, 0.375 * self.c3, -qf).first() {
                c.fold = self.point(1.0 + 2.0 * qf - 2.0 * z2, s);
            }
        }
        Ok(c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn curve_and_pointwise_solution_agree() {
        let av = Averaged::new(0.01, 0.1, 0.3, 0.05).unwrap();
        let c = av.curve(1.0, 50).unwrap();
        for p in c.lower.iter().chain(&c.upper).filter(|p| p.amplitude > 0.0) {
            let at = av.amplitudes_at(p.omega_e).unwrap();
            assert!(
                at.iter()
                    .any(|q| (q.amplitude - p.amplitude).abs() < 1e-9 && q.stable == p.stable),
                "{p:?} not in {at:?}"
            );
        }
        // A = 0 lies on the tongue's edges.
        let (lo, hi) = av.tongue_edges().unwrap();
        assert!((c.lower[0].omega_e - lo).abs() < 1e-12);
        assert!((c.upper[0].omega_e - hi).abs() < 1e-12);
        // The fold: D = 0, the two branches meet at the largest amplitude.
        let f = c.fold.unwrap();
        assert!(c.lower.iter().all(|p| p.amplitude <= f.amplitude + 1e-12));
        // Hardening: the branch from the lower edge bends over the tongue and
        // is stable (supercritical), the one from the upper edge unstable.
        assert!(c.lower[1..].iter().all(|p| p.stable));
        assert!(c.upper[1..].iter().all(|p| !p.stable));
    }

    #[test]
    fn threshold_at_exact_tuning_is_h_equals_4_zeta() {
        let below = Averaged::new(0.02, 0.0799, 0.5, 0.0).unwrap();
        let above = Averaged::new(0.02, 0.0801, 0.5, 0.0).unwrap();
        assert!(below.amplitudes_at(2.0).unwrap().is_empty());
        assert!(!above.amplitudes_at(2.0).unwrap().is_empty());
        assert!(Averaged::new(-0.1, 0.1, 0.0, 0.0).is_err());
        assert!(Averaged::new(0.1, 0.0, 0.0, 0.0).is_err());
        assert!(above.curve(0.0, 10).is_err());
    }
}
