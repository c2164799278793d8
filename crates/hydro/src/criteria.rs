//! The IMO 2008 IS Code general intact stability criteria (Part A, 2.2),
//! evaluated on any GZ curve.

use crate::error::{HydroError, Result};
use serde::Serialize;

/// One criterion's verdict.
#[derive(Debug, Clone, Serialize)]
pub struct Criterion {
    /// What is checked.
    pub name: String,
    /// The required value.
    pub required: f64,
    /// The value found, if the curve allows it to be found.
    pub actual: Option<f64>,
    /// The unit of both.
    pub unit: &'static str,
    /// Whether it passes.
    pub pass: bool,
    /// actual − required (positive when passing).
    pub margin: Option<f64>,
}

fn verdict(name: String, required: f64, actual: Option<f64>, unit: &'static str) -> Criterion {
    Criterion {
        name,
        required,
        actual,
        unit,
        pass: actual.is_some_and(|a| a >= required),
        margin: actual.map(|a| a - required),
    }
}

/// Evaluates the criteria on a curve given at heels (deg, increasing, from
/// 0) with GZ (m), the initial metacentric height GM0 (m), and the
/// downflooding angle θf (deg) if it is below 40°.
///
/// Areas use the same piecewise-cubic integral as the dynamic arm.
pub fn imo_general(
    heels_deg: &[f64],
    gz_m: &[f64],
    gm0_m: f64,
    flooding_deg: Option<f64>,
) -> Result<Vec<Criterion>> {
    crate::gz::check_heels(heels_deg)?;
    if heels_deg.len() != gz_m.len() {
        return Err(HydroError::InvalidParameter {
            name: "gz",
            reason: format!("{} heels but {} GZ values", heels_deg.len(), gz_m.len()),
        });
    }
    if gz_m.iter().any(|g| !g.is_finite()) || !gm0_m.is_finite() {
        return Err(HydroError::InvalidParameter {
            name: "gz",
            reason: "GZ and GM0 must be finite".into(),
        });
    }
    if heels_deg[0] > 0.0 {
        return Err(HydroError::InvalidParameter {
            name: "heels",
            reason: "the curve must start at 0 deg or below".into(),
        });
    }
    if let Some(f) = flooding_deg {
        crate::error::positive("flooding angle", f)?;
    }
    let x: Vec<f64> = heels_deg.iter().map(|d| d.to_radians()).collect();
    let last = heels_deg[heels_deg.len() - 1];
    let area_to = |deg: f64| {
        (deg <= last + 1e-12).then(|| crate::gz::integral_at(&x, gz_m, deg.to_radians()))
    };
    let end = flooding_deg.map_or(40.0, |f| f.min(40.0));
    let a30 = area_to(30.0);
    let a40 = area_to(end);
    let a3040 = a40.zip(a30).map(|(a, b)| a - b);
    let gz30 = heels_deg
        .iter()
        .zip(gz_m)
        .filter(|(h, _)| **h >= 30.0)
        .map(|(_, g)| *g)
        .fold(None, |m: Option<f64>, g| Some(m.map_or(g, |m| m.max(g))));
    let s = crate::gz::summarise(&x, gz_m);
    let end_label = if end < 40.0 {
        format!("{end}° (θf)")
    } else {
        "40°".into()
    };
    Ok(vec![
        verdict("area under GZ 0-30°".into(), 0.055, a30, "m·rad"),
        verdict(format!("area under GZ 0-{end_label}"), 0.090, a40, "m·rad"),
        verdict(
            format!("area under GZ 30-{end_label}"),
            0.030,
            a3040,
            "m·rad",
        ),
        verdict("GZ at an angle ≥ 30°".into(), 0.20, gz30, "m"),
        verdict(
            "angle of GZ_max".into(),
            25.0,
            Some(s.angle_gz_max_deg),
            "deg",
        ),
        verdict("GM0".into(), 0.15, Some(gm0_m), "m"),
    ])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sine_curve_is_judged_against_its_own_closed_form_areas() {
        // GZ = A sin 2φ: ∫0^b = A (1 − cos 2b)/2.
        let a = 0.5;
        let heels: Vec<f64> = (0..=90).map(|i| i as f64).collect();
        let gz: Vec<f64> = heels
            .iter()
            .map(|h| a * (2.0 * h.to_radians()).sin())
            .collect();
        let c = imo_general(&heels, &gz, 2.0 * a, None).unwrap();
        let area = |deg: f64| a * (1.0 - (2.0 * deg.to_radians()).cos()) / 2.0;
        assert!((c[0].actual.unwrap() - area(30.0)).abs() < 1e-6);
        assert!((c[1].actual.unwrap() - area(40.0)).abs() < 1e-6);
        assert!((c[2].actual.unwrap() - (area(40.0) - area(30.0))).abs() < 1e-6);
        assert!((c[3].actual.unwrap() - 0.5).abs() < 1e-12);
        assert!((c[4].actual.unwrap() - 45.0).abs() < 0.1);
        assert!(c.iter().all(|k| k.pass));
        // A downflooding angle of 35° shortens the last two areas.
        let f = imo_general(&heels, &gz, 1.0, Some(35.0)).unwrap();
        assert!((f[1].actual.unwrap() - area(35.0)).abs() < 1e-6);
        // A weak curve fails with negative margins.
        let weak: Vec<f64> = gz.iter().map(|g| g * 0.1).collect();
        let w = imo_general(&heels, &weak, 0.1, None).unwrap();
        assert!(!w[0].pass && w[0].margin.unwrap() < 0.0 && !w[5].pass);
        assert!(imo_general(&heels, &gz[..10], 1.0, None).is_err());
    }
}
