//! A ship's restoring curve as the polynomials of [SCT]: R(x) fitted by least
//! squares on 0 ≤ x ≤ 1 (upright to φ_v) to the seventh-order family
//! x + a1·x³ − a2·x⁵ + (−1 − a1 + a2)·x⁷, which places the ship on the
//! (a1, a2) plane of [SCT], or to an odd polynomial of a chosen degree.
//! Back in metres, GZ(φ) = GM·φ_v·R(φ/φ_v).

use crate::error::Result;
use crate::ship_file::ShipFile;
use capsize_roll::fit::{OddPolynomialFit, SeventhOrderFit};
use capsize_roll::{Polynomial, TabulatedGz};
use serde::{Deserialize, Serialize};

pub use crate::spec::fit::FitKind;
use std::path::Path;

/// The fits of a restoring curve, with the GZ they give back.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RestoringFit {
    /// φ_v (deg) of the curve.
    pub phi_v_deg: f64,
    /// GM (m) of the scaling.
    pub gm_m: f64,
    /// The seventh-order fit: the ship's (a1, a2).
    pub seventh: SeventhOrderFit,
    /// The odd-polynomial fit, if a degree was asked for.
    pub odd: Option<OddPolynomialFit>,
    /// The heels fitted (deg), 0 to φ_v.
    pub heel_deg: Vec<f64>,
    /// GZ there (m).
    pub gz_m: Vec<f64>,
    /// GZ of the seventh-order fit (m).
    pub gz_seventh_m: Vec<f64>,
    /// GZ of the odd fit (m), if any.
    pub gz_odd_m: Option<Vec<f64>>,
}

/// Fits `curve` on 0 ≤ x ≤ 1 to the seventh-order family and, if given, to
/// an odd polynomial of `degree`.
pub fn fit_restoring(curve: &TabulatedGz, degree: Option<usize>) -> Result<RestoringFit> {
    let seventh = curve.fit_seventh_order()?;
    let odd = degree.map(|n| curve.fit_odd_polynomial(n)).transpose()?;
    let (x, r) = curve.unit_nodes();
    let scale = curve.gm * curve.phi_v;
    let gz = |p: &Polynomial| x.iter().map(|&x| scale * p.eval(x)).collect::<Vec<_>>();
    Ok(RestoringFit {
        phi_v_deg: curve.phi_v.to_degrees(),
        gm_m: curve.gm,
        heel_deg: x.iter().map(|&x| (x * curve.phi_v).to_degrees()).collect(),
        gz_m: r.iter().map(|&r| scale * r).collect(),
        gz_seventh_m: gz(&seventh.polynomial),
        gz_odd_m: odd.as_ref().map(|o| gz(&o.polynomial)),
        seventh,
        odd,
    })
}

/// Fits the restoring curve of the ship in `file` (files relative to
/// `base`), in the loading condition `condition` (as
/// [`ShipFile::ship_in`]), about the file's `[roll] axis` (the trim held
/// by default): the curve `capsize fit --model hull` fits for the same hull,
/// loading and axis.
pub fn fit_ship(
    file: &ShipFile,
    base: &Path,
    condition: Option<&str>,
    degree: Option<usize>,
) -> Result<RestoringFit> {
    let ship = file.ship_in(base, condition)?;
    let axis = file.diagram_request().axis;
    fit_restoring(&ship.restoring(axis)?.curve, degree)
}
