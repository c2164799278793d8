//! Least-squares fits of a restoring curve R(x) to the polynomial of [SCT]
//! families, so that a real ship's GZ can be placed on the (a1, a2) plane.
//!
//! Both families keep R(0) = 0 and R'(0) = 1, as the scaling x = φ/φ_v,
//! R = GZ/(GM·φ_v) requires, so only the higher coefficients are fitted:
//!
//! - the seventh-order family R = x + a1·x³ − a2·x⁵ + (−1 − a1 + a2)·x⁷,
//!   which also keeps R(1) = 0 (the angle of vanishing stability at x = 1).
//!   It is linear in (a1, a2): R − x + x⁷ = a1·(x³ − x⁷) + a2·(x⁷ − x⁵);
//! - a general odd polynomial R = x + Σ c_k·x^k over odd k = 3..=degree.
//!
//! The overdetermined systems are solved by faer's Householder QR (columns
//! scaled to unit norm first; a rank-deficient or ill-conditioned design is
//! an error, not a silent answer).

use crate::error::{Result, RollError};
use crate::model::{Polynomial, TabulatedGz};
use faer::Mat;
use faer::prelude::*;
use serde::{Deserialize, Serialize};

/// The seventh-order family fitted to samples of R(x).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SeventhOrderFit {
    /// The coefficient a1 of x³.
    pub a1: f64,
    /// The coefficient a2 of −x⁵.
    pub a2: f64,
    /// The root-mean-square residual of R over the samples.
    pub rms_residual: f64,
    /// The largest |residual| of R over the samples.
    pub max_residual: f64,
    /// The number of samples fitted.
    pub samples: usize,
    /// The fitted R(x) ([`Polynomial::seventh_order`]`(a1, a2)`).
    pub polynomial: Polynomial,
}

/// An odd polynomial R = x + Σ c_k·x^k fitted to samples of R(x).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OddPolynomialFit {
    /// The (odd) degree.
    pub degree: usize,
    /// The fitted c_3, c_5, …, c_degree in order.
    pub coefficients: Vec<f64>,
    /// The root-mean-square residual of R over the samples.
    pub rms_residual: f64,
    /// The largest |residual| of R over the samples.
    pub max_residual: f64,
    /// The number of samples fitted.
    pub samples: usize,
    /// The fitted R(x), coefficients in increasing powers.
    pub polynomial: Polynomial,
}

/// Checks the samples: equal lengths, every value finite.
fn check_samples(x: &[f64], r: &[f64], unknowns: usize) -> Result<()> {
    if x.len() != r.len() {
        return Err(RollError::InvalidCurve(format!(
            "{} abscissae but {} values to fit",
            x.len(),
            r.len()
        )));
    }
    if let Some(i) = (0..x.len()).find(|&i| !x[i].is_finite() || !r[i].is_finite()) {
        return Err(RollError::InvalidCurve(format!(
            "sample {i} is not finite: x = {}, R = {}",
            x[i], r[i]
        )));
    }
    // x = 0 carries no information (every column vanishes there).
    let informative = x.iter().filter(|v| **v != 0.0).count();
    if informative < unknowns + 1 {
        return Err(RollError::InvalidCurve(format!(
            "need at least {} samples with x != 0 to fit {unknowns} coefficients, got {informative}",
            unknowns + 1
        )));
    }
    Ok(())
}

/// The least-squares solution of a·c ≈ y, with the columns of a scaled to
/// unit norm before the QR factorisation (and the scaling undone).
fn least_squares(a: Mat<f64>, y: &[f64]) -> Result<Vec<f64>> {
    let (m, n) = (a.nrows(), a.ncols());
    let norms: Vec<f64> = (0..n)
        .map(|j| (0..m).map(|i| a[(i, j)] * a[(i, j)]).sum::<f64>().sqrt())
        .collect();
    if norms.iter().any(|&s| !(s > 0.0 && s.is_finite())) {
        return Err(RollError::InvalidCurve(
            "the samples do not determine the coefficients (a column of the design vanishes)"
                .into(),
        ));
    }
    let scaled = Mat::<f64>::from_fn(m, n, |i, j| a[(i, j)] / norms[j]);
    let qr = scaled.qr();
    let rr = qr.R();
    let diag: Vec<f64> = (0..n).map(|k| rr[(k, k)].abs()).collect();
    let top = diag.iter().fold(0.0f64, |a, &b| a.max(b));
    if diag.iter().any(|&d| d.is_nan() || d <= 1e-12 * top) {
        return Err(RollError::InvalidCurve(format!(
            "the fit is ill-conditioned (R diagonal {:.1e} of {:.1e}): too few distinct samples or too high a degree",
            diag.iter().fold(f64::INFINITY, |a, &b| a.min(b)),
            top
        )));
    }
    let b = Mat::<f64>::from_fn(m, 1, |i, _| y[i]);
    let c = qr.solve_lstsq(&b);
    let out: Vec<f64> = (0..n).map(|j| c[(j, 0)] / norms[j]).collect();
    if out.iter().any(|v| !v.is_finite()) {
        return Err(RollError::NoConvergence {
            method: "least squares",
            reason: "non-finite coefficients".into(),
        });
    }
    Ok(out)
}

/// (rms, max) of R(x_i) − r_i.
fn residuals(p: &Polynomial, x: &[f64], r: &[f64]) -> (f64, f64) {
    let (mut s, mut mx) = (0.0, 0.0f64);
    for (&xi, &ri) in x.iter().zip(r) {
        let e = p.eval(xi) - ri;
        s += e * e;
        mx = mx.max(e.abs());
    }
    ((s / x.len() as f64).sqrt(), mx)
}

/// Fits R(x) = x + a1·x³ − a2·x⁵ + (−1 − a1 + a2)·x⁷ to the samples
/// (x_i, r_i) by least squares; x is the heel over the curve's own φ_v, so
/// the samples normally lie in [0, 1].
///
/// Errors on unequal lengths, a non-finite sample, fewer than 3 samples
/// with x ≠ 0, or samples that do not determine a1 and a2.
pub fn fit_seventh_order(x: &[f64], r: &[f64]) -> Result<SeventhOrderFit> {
    check_samples(x, r, 2)?;
    let a = Mat::<f64>::from_fn(x.len(), 2, |i, j| {
        let (x3, x5, x7) = (x[i].powi(3), x[i].powi(5), x[i].powi(7));
        if j == 0 { x3 - x7 } else { x7 - x5 }
    });
    let y: Vec<f64> = x
        .iter()
        .zip(r)
        .map(|(&xi, &ri)| ri - xi + xi.powi(7))
        .collect();
    let c = least_squares(a, &y)?;
    let polynomial = Polynomial::seventh_order_unchecked(c[0], c[1]);
    let (rms_residual, max_residual) = residuals(&polynomial, x, r);
    Ok(SeventhOrderFit {
        a1: c[0],
        a2: c[1],
        rms_residual,
        max_residual,
        samples: x.len(),
        polynomial,
    })
}

/// Fits R(x) = x + Σ c_k·x^k, odd k = 3..=degree, to the samples by least
/// squares (R'(0) = 1 kept).
///
/// Errors on a degree that is even or below 3, unequal lengths, a
/// non-finite sample, too few samples with x ≠ 0 (one more than the
/// (degree − 1)/2 coefficients), or an ill-conditioned design.
pub fn fit_odd_polynomial(x: &[f64], r: &[f64], degree: usize) -> Result<OddPolynomialFit> {
    if degree < 3 || degree.is_multiple_of(2) || degree > 61 {
        return Err(RollError::InvalidParameter {
            name: "degree",
            reason: format!("must be odd and in 3..=61, got {degree}"),
        });
    }
    let n = (degree - 1) / 2;
    check_samples(x, r, n)?;
    let a = Mat::<f64>::from_fn(x.len(), n, |i, j| x[i].powi(2 * j as i32 + 3));
    let y: Vec<f64> = x.iter().zip(r).map(|(&xi, &ri)| ri - xi).collect();
    let coefficients = least_squares(a, &y)?;
    let mut coeffs = vec![0.0; degree + 1];
    coeffs[1] = 1.0;
    for (j, &c) in coefficients.iter().enumerate() {
        coeffs[2 * j + 3] = c;
    }
    let polynomial = Polynomial::new(coeffs)?;
    let (rms_residual, max_residual) = residuals(&polynomial, x, r);
    Ok(OddPolynomialFit {
        degree,
        coefficients,
        rms_residual,
        max_residual,
        samples: x.len(),
        polynomial,
    })
}

impl TabulatedGz {
    /// The table's own nodes with 0 ≤ x ≤ 1 (upright to φ_v): (x_i, R_i).
    pub fn unit_nodes(&self) -> (Vec<f64>, Vec<f64>) {
        let (x, r) = self.nodes();
        x.iter()
            .zip(r)
            .filter(|(x, _)| (0.0..=1.0).contains(*x))
            .map(|(&x, &r)| (x, r))
            .unzip()
    }

    /// [`fit_seventh_order`] over the table's nodes on [0, 1].
    pub fn fit_seventh_order(&self) -> Result<SeventhOrderFit> {
        let (x, r) = self.unit_nodes();
        fit_seventh_order(&x, &r)
    }

    /// [`fit_odd_polynomial`] over the table's nodes on [0, 1].
    pub fn fit_odd_polynomial(&self, degree: usize) -> Result<OddPolynomialFit> {
        let (x, r) = self.unit_nodes();
        fit_odd_polynomial(&x, &r, degree)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// The polynomial of [SCT] (a1 = 1.5, a2 = 1) as a GZ table in metres,
    /// every degree from 0° to 70°, φ_v = 50°, GM = 1.3 m.
    fn seed_table() -> TabulatedGz {
        let (gm, phi_v) = (1.3, 50f64.to_radians());
        let p = Polynomial::seventh_order(1.5, 1.0).unwrap();
        let deg: Vec<f64> = (0..=70).map(f64::from).collect();
        let gz: Vec<f64> = deg
            .iter()
            .map(|d| gm * phi_v * p.eval(d.to_radians() / phi_v))
            .collect();
        TabulatedGz::from_gz(&deg, &gz, gm).unwrap()
    }

    #[test]
    fn seed_polynomial_fits_back_to_its_coefficients() {
        let t = seed_table();
        assert!((t.phi_v - 50f64.to_radians()).abs() < 1e-12);
        let fit = t.fit_seventh_order().unwrap();
        assert_eq!(fit.samples, 51);
        assert!((fit.a1 - 1.5).abs() < 1e-9, "a1 = {}", fit.a1);
        assert!((fit.a2 - 1.0).abs() < 1e-9, "a2 = {}", fit.a2);
        assert!(fit.max_residual < 1e-12 && fit.rms_residual <= fit.max_residual);
        // The general odd fit of degree 7 finds the same three coefficients.
        let odd = t.fit_odd_polynomial(7).unwrap();
        let want = [1.5, -1.0, -1.0 - 1.5 + 1.0];
        for (c, w) in odd.coefficients.iter().zip(want) {
            assert!((c - w).abs() < 1e-9, "{:?}", odd.coefficients);
        }
        for (c, w) in odd.polynomial.coeffs.iter().zip(&fit.polynomial.coeffs) {
            assert!((c - w).abs() < 1e-9);
        }
        // Degree 9 finds a zero x⁹ term.
        let nine = t.fit_odd_polynomial(9).unwrap();
        assert!(nine.coefficients[3].abs() < 1e-8, "{:?}", nine.coefficients);
    }

    #[test]
    fn residual_falls_with_degree_on_a_sine() {
        // GZ = GM·sin φ: φ_v = 180°, R = sin(πx)/π, on 1° nodes.
        let deg: Vec<f64> = (0..=180).map(f64::from).collect();
        let gz: Vec<f64> = deg.iter().map(|d| 0.9 * d.to_radians().sin()).collect();
        let t = TabulatedGz::from_gz(&deg, &gz, 0.9).unwrap();
        let seventh = t.fit_seventh_order().unwrap();
        assert!(seventh.rms_residual > 0.0 && seventh.max_residual < 0.05);
        let mut last = f64::INFINITY;
        for degree in [3, 5, 7, 9, 11] {
            let f = t.fit_odd_polynomial(degree).unwrap();
            assert!(f.rms_residual < 0.5 * last, "degree {degree}: {f:?}");
            last = f.rms_residual;
        }
        assert!(last < 1e-7, "{last}");
        // The high-degree fit approaches the Taylor coefficient −π²/6 of x³.
        let f = t.fit_odd_polynomial(13).unwrap();
        assert!(
            (f.coefficients[0] + PI * PI / 6.0).abs() < 1e-4,
            "{:?}",
            f.coefficients
        );
    }

    #[test]
    fn bad_fits_are_errors() {
        let x = [0.0, 0.25, 0.5, 0.75, 1.0];
        let r: Vec<f64> = x.iter().map(|x| x - x * x * x).collect();
        assert!(fit_seventh_order(&x, &r).is_ok());
        assert!(fit_seventh_order(&x[..3], &r[..3]).is_err());
        assert!(fit_seventh_order(&x, &r[..4]).is_err());
        let mut nan = r.clone();
        nan[2] = f64::NAN;
        assert!(fit_seventh_order(&x, &nan).is_err());
        for degree in [0, 1, 2, 4, 8, 63] {
            assert!(fit_odd_polynomial(&x, &r, degree).is_err(), "{degree}");
        }
        // Four unknowns from four informative samples: too few.
        assert!(fit_odd_polynomial(&x, &r, 9).is_err());
        // Repeated abscissae do not determine the coefficients.
        let same = [0.5; 8];
        assert!(fit_odd_polynomial(&same, &[0.3; 8], 5).is_err());
        let fit = fit_odd_polynomial(&x, &r, 3).unwrap();
        assert!((fit.coefficients[0] + 1.0).abs() < 1e-12);
        let back: OddPolynomialFit =
            serde_json::from_str(&serde_json::to_string(&fit).unwrap()).unwrap();
        assert_eq!(back, fit);
    }
}
