//! The seventh-order restoring family of [SCT] section 3 and its one
//! admissibility rule.
//!
//! R(x) = x + a1·x³ − a2·x⁵ + c·x⁷, c = −1 − a1 + a2, so R(±1) = 0. With
//! u = x², R(x)/x = P(u) = 1 + a1·u − a2·u² + c·u³ and P(1) = 0, hence
//!
//! ```text
//! P(u) = (1 − u)·Q(u),  Q(u) = 1 + (1 + a1)·u + (1 + a1 − a2)·u²,
//! R'(1) = 2·P'(1) = −2·Q(1) = −2·(3 + 2a1 − a2).
//! ```
//!
//! The curve is a capsize model (R > 0 on (0, 1), saddles exactly at ±1,
//! R'(1) < 0) iff Q > 0 on [0, 1]. Q(0) = 1; so iff Q(1) > 0 and Q has no
//! root in (0, 1). Minimising Q over u = 1/t, t ≥ 1, gives the boundary
//! a2 < a2_max(a1) = 3 + 2a1 (a1 ≥ −3), (1 + a1) − (1 + a1)²/4 (a1 < −3),
//! increasing in a1.
//!
//! The energy to the vanishing angle is ∫₀¹ R dx = 1/2 + a1/4 − a2/6 + c/8

use crate::error::RollError;

/// Why a seventh-order curve (a1, a2) is not a capsize model.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("(a1, a2) = ({a1}, {a2}) is not admissible: {reason}")]
pub struct Inadmissible {
    /// a1.
    pub a1: f64,
    /// a2.
    pub a2: f64,
    /// Why.
    pub reason: String,
}

impl From<Inadmissible> for RollError {
    fn from(e: Inadmissible) -> Self {
        RollError::InvalidParameter {
            name: "restoring curve (a1, a2)",
            reason: e.to_string(),
        }
    }
}

/// `Ok` if R(x) = x + a1·x³ − a2·x⁵ + (−1 − a1 + a2)·x⁷ is > 0 on (0, 1)
/// with R'(1) < 0 (exact: by the quadratic Q of the module doc).
pub fn admissible(a1: f64, a2: f64) -> Result<(), Inadmissible> {
    let bad = |reason: String| Err(Inadmissible { a1, a2, reason });
    if !(a1.is_finite() && a2.is_finite()) {
        return bad("a1 and a2 must be finite".into());
    }
    let (q1, q2) = (1.0 + a1, 1.0 + a1 - a2);
    let q_at_1 = 1.0 + q1 + q2;
    if q_at_1 <= 0.0 {
        return bad(format!(
            "R'(1) = {} ≥ 0, so x = 1 is not a saddle (need a2 < 3 + 2·a1)",
            0.0 - 2.0 * q_at_1 // +0, not −0, on the edge
        ));
    }
    // An interior minimum of Q on (0, 1) only when Q is convex with its
    // vertex inside.
    if q2 > 0.0 {
        let u = -q1 / (2.0 * q2);
        if u > 0.0 && u < 1.0 {
            let disc = q1 * q1 - 4.0 * q2;
            if disc >= 0.0 {
                let root = (-q1 - disc.sqrt()) / (2.0 * q2);
                return bad(format!(
                    "R has a zero at x = {:.6} inside (0, 1), before the vanishing angle",
                    root.max(0.0).sqrt()
                ));
            }
        }
    }
    Ok(())
}

/// The admissible region's edge: a2 < a2_max(a1) (increasing in a1).
pub fn a2_max(a1: f64) -> f64 {
    if a1 >= -3.0 {
        3.0 + 2.0 * a1
    } else {
        (1.0 + a1) - (1.0 + a1) * (1.0 + a1) / 4.0
    }
}

/// The energy to the vanishing angle, ∫₀¹ R dx = (9 + 3a1 − a2)/24.
pub fn energy_to_vanishing(a1: f64, a2: f64) -> f64 {
    (9.0 + 3.0 * a1 - a2) / 24.0
}

#[cfg(test)]
mod tests {
    use crate::Model;
    use crate::model::Polynomial;

    #[test]
    fn the_constructors_carry_the_rule() {
        // a2 past 3 + 2·a1: x = 1 is no saddle.
        assert!(Polynomial::seventh_order(0.0, 3.5).is_err());
        assert!(Model::seventh_order(0.0, 3.5, 0.05, 0.1, 0.8).is_err());
        // A zero inside (0, 1): a1 = −6, a2 = −8 gives Q(u) = 1 − 5u + 3u².
        assert!(super::admissible(-6.0, -8.0).is_err());
        assert!(Polynomial::seventh_order(-6.0, -8.0).is_err());
        let p = Polynomial::seventh_order_unchecked(-6.0, -8.0);
        let sign_change = (1..1000).any(|k| p.eval(k as f64 / 1000.0) < 0.0);
        assert!(sign_change);
        // [SCT]'s example design passes and R(1) = 0.
        let p = Polynomial::seventh_order(1.5, 1.0).unwrap();
        assert!(p.eval(1.0).abs() < 1e-15);
    }
}
