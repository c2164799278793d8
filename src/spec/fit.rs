//! Which polynomial `capsize fit` and the design commands fit to a ship's
//! restoring curve ([`crate::fit`] does the fitting).

use crate::error::{CapsizeError, Result};
use capsize_roll::{Polynomial, TabulatedGz};
use serde::{Deserialize, Serialize};

/// Which polynomial to fit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum FitKind {
    /// The seventh-order family (a1, a2).
    Seventh,
    /// An odd polynomial x + c3·x³ + … + c_N·x^N of degree N.
    Odd(usize),
}

impl std::str::FromStr for FitKind {
    type Err = CapsizeError;
    fn from_str(s: &str) -> Result<Self> {
        let bad = || CapsizeError::InvalidParameter {
            name: "fit",
            reason: format!("expected seventh or odd-N (N odd, 3..=21), got {s:?}"),
        };
        match s {
            "seventh" => Ok(Self::Seventh),
            _ => {
                let n: usize = s
                    .strip_prefix("odd-")
                    .ok_or_else(bad)?
                    .parse()
                    .map_err(|_| bad())?;
                if !(3..=21).contains(&n) || n.is_multiple_of(2) {
                    return Err(bad());
                }
                Ok(Self::Odd(n))
            }
        }
    }
}

impl FitKind {
    /// The fitted R(x) of `curve`.
    pub fn polynomial(&self, curve: &TabulatedGz) -> Result<Polynomial> {
        Ok(match *self {
            Self::Seventh => curve.fit_seventh_order()?.polynomial,
            Self::Odd(n) => curve.fit_odd_polynomial(n)?.polynomial,
        })
    }
}
