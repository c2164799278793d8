//! The seventh-order restoring family of the designs ([SCT] section 3).
//!
//! The family and its admissibility are defined once, in
//! [`capsize_roll::seventh`]; here they meet the application's errors.

use crate::error::Result;
pub use crate::spec::model::seventh_order;
use capsize_roll::Model;
use capsize_roll::model::{Damping, Forcing, Restoring};
pub use capsize_roll::seventh::{Inadmissible, a2_max, admissible, energy_to_vanishing};

/// The seventh-order roll model with linear damping ratio ζ (F = 0, Ω = 1:
/// the criteria ignore the forcing), refused if inadmissible.
pub fn design_model(a1: f64, a2: f64, zeta: f64) -> Result<Model> {
    Ok(Model::new(
        Restoring::Polynomial(seventh_order(a1, a2)?),
        Damping::from_ratio(zeta, 0.0, 0.0),
        0.0,
        Forcing {
            f: 0.0,
            omega: 1.0,
            psi0: 0.0,
        },
    )?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn energy_is_the_integral_of_r() {
        // Simpson on 2000 intervals (exact for a degree-7 polynomial up to
        // the O(h⁴) error, ~1e-14 here).
        for (a1, a2) in [(1.5, 1.0), (-1.0, 0.0), (0.3, -0.7)] {
            let p = capsize_roll::Polynomial::seventh_order_unchecked(a1, a2);
            let n = 2000;
            let h = 1.0 / n as f64;
            let s: f64 = (0..=n)
                .map(|i| {
                    let w = if i == 0 || i == n {
                        1.0
                    } else if i % 2 == 1 {
                        4.0
                    } else {
                        2.0
                    };
                    w * p.eval(i as f64 * h)
                })
                .sum::<f64>()
                * h
                / 3.0;
            assert!((s - energy_to_vanishing(a1, a2)).abs() < 1e-12, "{s}");
        }
    }
}
