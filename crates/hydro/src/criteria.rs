//! The IMO 2008 IS Code general intact stability criteria (Part A, 2.2),
//! evaluated on any GZ curve.

use crate::error::{HydroError, Result};
use crate::exact::ExactCurve;
use crate::{Axis, Hull, Loading};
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
/// 0 or below) with GZ (m), the initial metacentric height GM0 (m, upright),
/// and the downflooding angle θf (deg, in (0, 180]) if any.
///
/// With e30 = min(θf, 30°) and e40 = min(θf, 40°): the areas run from 0 to
/// e30, from 0 to e40 and from 30° to e40 (zero when θf ≤ 30°); "GZ at an
/// angle ≥ 30°" is the largest GZ over [30°, min(θf, end)] (none when
/// θf < 30°), and GZ_max is sought over [0, min(θf, end)]. A value the curve
/// does not reach is `None` and fails. Areas and maxima use the same
/// piecewise-cubic interpolant as the dynamic arm.
pub fn imo_general(
    heels_deg: &[f64],
    gz_m: &[f64],
    gm0_m: f64,
    flooding_deg: Option<f64>,
) -> Result<Vec<Criterion>> {
    if let Some(f) = flooding_deg
        && !(f.is_finite() && f > 0.0 && f <= 180.0)
    {
        return Err(HydroError::InvalidParameter {
            name: "flooding angle",
            reason: format!("θf must be in (0, 180] deg, got {f}"),
        });
    }
    imo_general_from(heels_deg, gz_m, gm0_m, flooding_deg, 0.0, None)
}

/// [`imo_general`] (θf may also be 0, an opening under water at the
/// equilibrium: every area and GZ reading then fails) judged from the
/// equilibrium heel `from_deg` (≥ 0, the
/// list or the angle of loll on the side it lies to, the curve given with
/// that side positive): the areas start there instead of at 0 (0–30° reads
/// φ_e–30°), and GZ_max is sought from there. With `exact`, the maxima
/// (GZ at an angle ≥ 30°, the angle of GZ_max) are refined on the exact
/// curve (see [`crate::exact`]) instead of the interpolant; the areas stay
/// the interpolant's integral.
pub fn imo_general_from(
    heels_deg: &[f64],
    gz_m: &[f64],
    gm0_m: f64,
    flooding_deg: Option<f64>,
    from_deg: f64,
    exact: Option<&dyn ExactCurve>,
) -> Result<Vec<Criterion>> {
    crate::gz::check_heels(heels_deg)?;
    if heels_deg.len() != gz_m.len() {
        return Err(HydroError::InvalidParameter {
            name: "gz",
            reason: format!("{} heels but {} GZ values", heels_deg.len(), gz_m.len()),
        });
    }
    if heels_deg.len() < 2 {
        return Err(HydroError::InvalidParameter {
            name: "heels",
            reason: "the criteria need a curve of at least two points".into(),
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
    // θf = 0: an opening already under water at the equilibrium.
    if let Some(f) = flooding_deg
        && !(f.is_finite() && (0.0..=180.0).contains(&f))
    {
        return Err(HydroError::InvalidParameter {
            name: "flooding angle",
            reason: format!("θf must be in [0, 180] deg, got {f}"),
        });
    }
    if !(from_deg.is_finite() && from_deg >= 0.0) {
        return Err(HydroError::InvalidParameter {
            name: "equilibrium heel",
            reason: format!("must be finite and >= 0 deg, got {from_deg}"),
        });
    }
    let x: Vec<f64> = heels_deg.iter().map(|d| d.to_radians()).collect();
    let last = heels_deg[heels_deg.len() - 1];
    let reached = |deg: f64| deg <= last + 1e-12;
    let from = from_deg;
    let base = crate::gz::integral_at(&x, gz_m, from.to_radians());
    let area_to = |deg: f64| {
        reached(deg).then(|| {
            if deg <= from {
                0.0
            } else {
                crate::gz::integral_at(&x, gz_m, deg.to_radians()) - base
            }
        })
    };
    let theta_f = flooding_deg.unwrap_or(f64::INFINITY);
    let (e30, e40) = (theta_f.min(30.0), theta_f.min(40.0));
    let a30 = area_to(e30);
    let a40 = area_to(e40);
    let a3040 = if e40 <= 30.0 {
        Some(0.0)
    } else {
        area_to(e40).zip(area_to(30.0)).map(|(a, b)| a - b)
    };
    // The range over which GZ may be read: up to θf and the curve's end.
    let top = theta_f.min(last);
    let maximum = |a: f64, b: f64| -> Result<Option<(f64, f64)>> {
        let Some(coarse) = crate::gz::max_within(&x, gz_m, a, b) else {
            return Ok(None);
        };
        match exact {
            Some(e) => refine_maximum(&x, e, a, b, coarse).map(Some),
            None => Ok(Some(coarse)),
        }
    };
    let gz30 = if reached(30.0) && top >= 30.0 {
        maximum(30f64.max(from).to_radians(), top.to_radians())?.map(|(_, g)| g)
    } else {
        None
    };
    let gz_max_angle = maximum(from.max(x[0].to_degrees()).to_radians(), top.to_radians())?
        .map(|(v, _)| v.to_degrees());
    // θf in labels to 0.01° (25 stays "25", 63.2636… reads "63.26").
    let short = |deg: f64| (deg * 100.0).round() / 100.0;
    let label = |deg: f64, limit: f64| {
        if deg < limit {
            format!("{}° (θf)", short(deg))
        } else {
            format!("{limit}°")
        }
    };
    let (start, tail) = if from > 0.0 {
        (format!("{}°", short(from)), " (from the equilibrium)")
    } else {
        ("0".into(), "")
    };
    let gz_range = if theta_f < last {
        format!("GZ at an angle ≥ 30° (to θf = {}°)", short(theta_f))
    } else {
        "GZ at an angle ≥ 30°".into()
    };
    let gz_max_label = if theta_f < last {
        format!("angle of GZ_max (within θf = {}°)", short(theta_f))
    } else {
        "angle of GZ_max".into()
    };
    Ok(vec![
        verdict(
            format!("area under GZ {start}-{}{tail}", label(e30, 30.0)),
            0.055,
            a30,
            "m·rad",
        ),
        verdict(
            format!("area under GZ {start}-{}{tail}", label(e40, 40.0)),
            0.090,
            a40,
            "m·rad",
        ),
        verdict(
            if e40 <= 30.0 {
                format!("area under GZ 30-θf (θf = {}°: none)", short(theta_f))
            } else {
                format!("area under GZ 30-{}", label(e40, 40.0))
            },
            0.030,
            a3040,
            "m·rad",
        ),
        verdict(gz_range, 0.20, gz30, "m"),
        verdict(gz_max_label, 25.0, gz_max_angle, "deg"),
        verdict("GM0".into(), 0.15, Some(gm0_m), "m"),
    ])
}

/// The interpolant's maximum `coarse` = (φ, GZ) over [a, b] (rad) refined on
/// the exact curve: an end of the range is evaluated there; an interior
/// maximum is sought between the table's nodes on either side of it.
fn refine_maximum(
    x: &[f64],
    exact: &dyn ExactCurve,
    a: f64,
    b: f64,
    coarse: (f64, f64),
) -> Result<(f64, f64)> {
    let (bx, _) = coarse;
    if bx <= a || bx >= b {
        return Ok((bx, exact.gz(bx)?));
    }
    let lo = x.iter().copied().filter(|&v| v < bx).fold(a, f64::max);
    let hi = x.iter().copied().filter(|&v| v > bx).fold(b, f64::min);
    let (px, py) = exact.maximum(lo, hi)?;
    // The ends of the range bound the search: keep the larger.
    let ends = [(a, exact.gz(a)?), (b, exact.gz(b)?)];
    Ok(ends
        .into_iter()
        .fold((px, py), |best, e| if e.1 > best.1 { e } else { best }))
}

/// The criteria of a loading, with what they were judged on.
#[derive(Debug, Clone, Serialize)]
pub struct CriteriaReport {
    /// The reference axis of the GZ curve.
    pub axis: Axis,
    /// GM0 (m): GM_T upright, from the upright waterplane (heel 0, trim
    /// balanced) and the loading's G, i.e. KM − KG there.
    pub gm0_m: f64,
    /// The trim of the upright waterplane (deg), the curve's initial trim.
    pub upright_trim_deg: f64,
    /// The downflooding angle θf (deg), if given.
    pub flooding_angle_deg: Option<f64>,
    /// The equilibrium the loading floats at.
    pub equilibrium_heel_deg: f64,
    /// The angle of loll (deg) when the upright is unstable (GM0 ≤ 0) and
    /// the hull lolls to a stable heel below 90°.
    pub angle_of_loll_deg: Option<f64>,
    /// The heels (deg) and GZ (m) judged.
    pub heel_deg: Vec<f64>,
    /// GZ (m) at each heel.
    pub gz_m: Vec<f64>,
    /// The verdicts.
    pub criteria: Vec<Criterion>,
    /// Whether every criterion passes.
    pub pass: bool,
}

impl Hull {
    /// The IMO 2008 IS Code general criteria for a loading: the GZ curve
    /// every degree from 0 to 90° (or to θf when beyond) from the upright
    /// waterplane, trim held ([`Axis::Fixed`]) or balanced about `axis`,
    /// judged with GM0 taken upright ([`Hull::upright`]).
    pub fn imo_criteria(
        &self,
        load: &Loading,
        rho: f64,
        axis: Axis,
        flooding_deg: Option<f64>,
    ) -> Result<CriteriaReport> {
        if let Some(f) = flooding_deg
            && !(f.is_finite() && f > 0.0 && f <= 180.0)
        {
            return Err(HydroError::InvalidParameter {
                name: "flooding angle",
                reason: format!("θf must be in (0, 180] deg, got {f}"),
            });
        }
        let upright = self.upright(load, rho)?;
        let gm0 = upright.gmt_m.ok_or(HydroError::InvalidParameter {
            name: "loading",
            reason: "no centre of gravity".into(),
        })?;
        let end = flooding_deg.map_or(90.0, |f| f.max(90.0)).ceil() as i32;
        let heels: Vec<f64> = (0..=end).map(f64::from).collect();
        let gz_m = self.gz_at_trim(load, &heels, axis, upright.trim_deg)?;
        let criteria = imo_general(&heels, &gz_m, gm0, flooding_deg)?;
        let eq = self.equilibrium(load, rho)?;
        let loll = (gm0 <= 0.0 && eq.stable && eq.heel_deg.abs() < 90.0 && eq.heel_deg != 0.0)
            .then_some(eq.heel_deg);
        Ok(CriteriaReport {
            axis,
            gm0_m: gm0,
            upright_trim_deg: upright.trim_deg,
            flooding_angle_deg: flooding_deg,
            equilibrium_heel_deg: eq.heel_deg,
            angle_of_loll_deg: loll,
            pass: criteria.iter().all(|c| c.pass),
            heel_deg: heels,
            gz_m,
            criteria,
        })
    }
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
