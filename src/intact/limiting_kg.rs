//! The limiting KG curve: at each displacement, the highest centre of
//! gravity at which every IS Code Part A 2.2 criterion still holds.
//!
//! At the displacement Δ, G = (LCG, 0, KG) with LCG the longitudinal centre
//! of buoyancy of the even-keel waterplane of volume Δ/ρ (the ship floats
//! level upright, as limiting-KG curves are drawn) and no liquids moving, so
//! the KG the curve gives is compared with a condition's KG corrected for
//! free surfaces (KG_fluid). For each KG the free-trim GZ curve about the
//! booklet's axis is computed and the criteria judged on the exact curve
//! ([`imo_general_from`], θf from the openings on that curve). The worst
//! relative margin m(KG) = min_i (actual_i − required_i)/required_i (−1 for
//! a criterion not reached) falls as G rises; its root in KG, found by the
//! Illinois iteration of [`capsize_roll::numerics`] to
//! [`KG_TOL_M`], is the limiting KG, and the criterion with the least
//! margin there governs. The minimum GM is KM − KG_max at that
//! displacement, KM of the level waterplane.

use super::*;

/// The tolerance of the limiting KG (m).
pub const KG_TOL_M: f64 = 1e-4;

/// The limiting KG at one displacement.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LimitingKgPoint {
    /// The displacement Δ (t).
    pub displacement_t: f64,
    /// The LCG used (m): the level waterplane's LCB.
    pub lcg_m: f64,
    /// The highest KG meeting every 2.2 criterion (m); none when no KG
    /// between the keel and the hull's top does (see `note`).
    pub kg_max_m: Option<f64>,
    /// The least GM_T, KM − KG_max (m).
    pub gm_min_m: Option<f64>,
    /// The criterion that governs at the limit (the least margin).
    pub governing: Option<String>,
    /// Why there is no limit, in words.
    pub note: Option<String>,
}

/// The limiting KG curve of the booklet.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LimitingKg {
    /// The reference axis of the free-trim curves.
    pub axis: Axis,
    /// What the curve is, in words.
    pub basis: String,
    /// One point per displacement.
    pub points: Vec<LimitingKgPoint>,
}

impl LimitingKg {
    /// The limiting KG at the displacement `mass` (t), linear between the
    /// two nearest displacements that have a limit; none outside them.
    pub fn kg_max_at(&self, mass: f64) -> Option<f64> {
        let mut pts: Vec<(f64, f64)> = self
            .points
            .iter()
            .filter_map(|p| p.kg_max_m.map(|k| (p.displacement_t, k)))
            .collect();
        pts.sort_by(|a, b| a.0.total_cmp(&b.0));
        pts.windows(2).find_map(|w| {
            let ((m0, k0), (m1, k1)) = (w[0], w[1]);
            (m0 <= mass && mass <= m1 && m1 > m0).then(|| k0 + (k1 - k0) * (mass - m0) / (m1 - m0))
        })
    }
}

/// The worst relative margin of the 2.2 criteria with G at `g` and the
/// criterion that sets it.
fn worst_margin(
    hull: &Hull,
    openings: &[Vec3],
    mass: f64,
    rho: f64,
    g: Vec3,
    opts: &BookletOptions,
) -> Result<(f64, String, f64)> {
    let load = Loading::from_mass(mass, rho, g)?;
    let up = hull.upright(&load, rho)?;
    let km = up.km_m;
    let gm = up.gmt_m.unwrap_or(f64::NAN);
    let o = Orientation {
        axis: opts.axis,
        theta0: up.trim_deg.to_radians(),
        psi: 0.0,
    };
    let line = GzLine::of(
        hull.gz_free_trim(&load, &opts.heels(), &o)?,
        hull,
        &load,
        &o,
        &[],
    )?;
    let (h, z) = line.balanced_run();
    if h.len() < 2 {
        return Ok((-1.0, "the hull does not balance".into(), km));
    }
    let theta_f = hull
        .immersion_on_curve(&load, &o, &line.curve, openings)?
        .map(|(a, _)| a.abs());
    let exact = FreeTrimGz {
        hull,
        load: &load,
        orientation: o,
        side: 1.0,
    };
    let criteria = imo_general_from(&h, &z, gm, theta_f, 0.0, Some(&exact))?;
    let (m, name) = criteria
        .iter()
        .map(|c| {
            let m = c.margin.map_or(-1.0, |m| m / c.required.abs().max(1e-12));
            (m, c.name.clone())
        })
        .fold((f64::INFINITY, String::new()), |a, b| {
            if b.0 < a.0 { b } else { a }
        });
    Ok((m, name, km))
}

/// The limiting KG at each of `masses` (t).
pub fn limiting_kg(
    hull: &Hull,
    openings: &[Vec3],
    masses: &[f64],
    rho: f64,
    opts: &BookletOptions,
) -> Result<LimitingKg> {
    let (lo, hi) = hull.bounds();
    let depth = hi.z - lo.z;
    let points = masses
        .par_iter()
        .map(|&mass| -> Result<LimitingKgPoint> {
            let level = hull.float_at(&Vec3::z(), mass / rho, None)?;
            let lcg = level.cob.x;
            let at = |kg: f64| worst_margin(hull, openings, mass, rho, Vec3::new(lcg, 0.0, kg), opts);
            let (a, b) = (lo.z + 0.02 * depth, hi.z);
            let (ma, why_a, km_a) = at(a)?;
            let (mb, _, _) = at(b)?;
            let mut point = LimitingKgPoint {
                displacement_t: mass,
                lcg_m: lcg,
                kg_max_m: None,
                gm_min_m: None,
                governing: None,
                note: None,
            };
            if ma < 0.0 {
                point.note = Some(format!(
                    "no KG meets 2.2: even at KG = {a:.3} m, {why_a} fails"
                ));
                point.governing = Some(why_a);
                return Ok(point);
            }
            if mb >= 0.0 {
                point.note = Some(format!(
                    "every 2.2 criterion holds up to the hull's top, KG = {b:.3} m: the limit lies above"
                ));
                return Ok(point);
            }
            // The highest KG evaluated that passes: at the end the passing
            // end of the final bracket, within KG_TOL_M of the limit.
            let mut best = (a, why_a.clone(), km_a);
            let mut failure = None;
            illinois(
                |kg| match at(kg) {
                    Ok((m, name, km)) => {
                        if m >= 0.0 && kg > best.0 {
                            best = (kg, name, km);
                        }
                        Ok(Some((m, ())))
                    }
                    Err(e) => {
                        failure = Some(e);
                        Ok(None)
                    }
                },
                (a, ma),
                (b, mb),
                (),
                KG_TOL_M,
                100,
            )
            .map_err(|e| CapsizeError::InvalidParameter {
                name: "limiting KG",
                reason: e.to_string(),
            })?;
            if let Some(e) = failure {
                return Err(e);
            }
            let (kg, governing, km) = best;
            point.kg_max_m = Some(kg);
            point.gm_min_m = Some(km - kg);
            point.governing = Some(governing);
            Ok(point)
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(LimitingKg {
        axis: opts.axis,
        basis: "IS Code Part A 2.2 on the exact free-trim GZ curve, G on the centreline at the level waterplane's LCB, liquids frozen (compare with KG corrected for free surfaces)".into(),
        points,
    })
}
