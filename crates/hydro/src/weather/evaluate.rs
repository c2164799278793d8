//! The criterion on a curve: θ0, θ1, the areas a and b, θ2 and the verdict.

use super::curve::check;
use super::*;
use crate::error::Result;
use crate::exact::ExactCurve;

pub(super) fn evaluate(
    inputs: &WeatherInputs,
    theta1_given: Option<f64>,
    exact: Option<&dyn ExactCurve>,
) -> Result<WeatherReport> {
    let curve = check(inputs)?;
    let (b, d) = (inputs.breadth_m, inputs.draught_m);
    let lw1 = inputs.lw1_m;
    let lw2 = 1.5 * lw1;
    // θ1 from the tables.
    let b_over_d = b / d;
    let kg_rel = inputs.kg_m / d - 1.0;
    let og = inputs.kg_m - d;
    let r = r_factor(og, d);
    if r < 0.0 {
        return Err(bad(
            "KG (m)",
            format!(
                "r = 0.73 + 0.6·OG/d = {r:.4} < 0 (G lies {:.3} m below the waterline), √(r·s) does not exist",
                -og
            ),
        ));
    }
    let c = c_coefficient(b, d, inputs.length_wl_m);
    let period = roll_period_s(c, b, inputs.gm_m);
    let s = s_code(period);
    let (x1v, x2v) = (x1(b_over_d), x2(inputs.block_coefficient));
    let (k, keel_ratio) = match inputs.bilge {
        Bilge::Round => (1.0, None),
        Bilge::Sharp => (0.7, None),
        Bilge::Keels { area_m2 } => {
            let ratio = area_m2 * 100.0 / (inputs.length_wl_m * b);
            (k_keels(ratio), Some(ratio))
        }
    };
    let theta1_formula = theta1_formula_deg(k, x1v, x2v, r, s);
    let theta1 = theta1_given.unwrap_or(theta1_formula);
    let mut outside = Vec::new();
    if b_over_d >= 3.5 {
        outside.push(format!("B/d = {b_over_d:.3} is not below 3.5"));
    }
    if !(-0.3..=0.5).contains(&kg_rel) {
        outside.push(format!("KG/d − 1 = {kg_rel:.3} is outside [−0.3, 0.5]"));
    }
    if period >= 20.0 {
        outside.push(format!("T = {period:.2} s is not below 20 s"));
    }
    let theta0_limit = inputs
        .deck_immersion_deg
        .map_or(16.0, |a| 16f64.min(0.8 * a));
    let mut report = WeatherReport {
        lw1_m: lw1,
        lw2_m: lw2,
        theta0_deg: None,
        b_over_d,
        kg_over_d_minus_1: kg_rel,
        og_m: og,
        r,
        c,
        roll_period_s: period,
        s,
        x1: x1v,
        x2: x2v,
        keel_ratio,
        k,
        theta1_formula_deg: theta1_formula,
        theta1_deg: theta1,
        theta1_given: theta1_given.is_some(),
        roll_start_deg: None,
        theta_lw2_deg: None,
        theta_c_deg: None,
        flooding_angle_deg: inputs.flooding_angle_deg,
        theta2_deg: None,
        theta2_governed_by: None,
        area_a_mrad: None,
        area_b_mrad: None,
        area_margin_mrad: None,
        area_ratio: None,
        areas_pass: false,
        theta0_limit_deg: theta0_limit,
        theta0_margin_deg: None,
        theta0_pass: false,
        pass: false,
        reasons: Vec::new(),
        outside_tables: outside,
        curve_mirrored: curve.mirrored,
        intercepts_exact: false,
    };
    let mut refined = true;
    let end = curve.highest();
    let end_deg = end.to_degrees();
    // θ0: where GZ − lw1 turns from < 0 to ≥ 0 going up from 0; when GZ(0)
    // is already ≥ lw1 (a list away from the wind), going down.
    let f1 = |p: f64| curve.gz(p) - lw1;
    let theta0 = if f1(0.0) <= 0.0 {
        curve.first(&f1, 0.0, end, |v| v >= 0.0)
    } else {
        curve.first(&f1, 0.0, curve.lowest(), |v| v <= 0.0)
    };
    let Some(theta0) = theta0 else {
        report.reasons.push(format!(
            "the steady wind lever lw1 = {lw1:.4} m never meets the GZ curve (to {end_deg}°): the wind alone capsizes the ship"
        ));
        return Ok(report);
    };
    let (theta0, ok) = curve.refine(exact, lw1, theta0)?;
    refined &= ok;
    report.theta0_deg = Some(theta0.to_degrees());
    report.theta0_margin_deg = Some(theta0_limit - theta0.to_degrees());
    report.theta0_pass = theta0.to_degrees() <= theta0_limit;
    if !report.theta0_pass && inputs.deck_immersion_deg == Some(0.0) {
        report.reasons.push(format!(
            "the deck edge is under water at equilibrium (deck-edge immersion angle 0°), so θ0 may not exceed 0.8·0° = 0°; θ0 = {:.2}°",
            theta0.to_degrees()
        ));
    } else if !report.theta0_pass {
        report.reasons.push(format!(
            "θ0 = {:.2}° exceeds its limit {theta0_limit:.2}°",
            theta0.to_degrees()
        ));
    }
    // Roll start.
    let start = theta0 - theta1.to_radians();
    report.roll_start_deg = Some(start.to_degrees());
    if start < curve.lowest() - 1e-12 {
        return Err(bad(
            "heels",
            format!(
                "the roll starts at θ0 − θ1 = {:.2}°, below the curve's first heel {:.2}°: give the curve further to negative heels",
                start.to_degrees(),
                curve.lowest().to_degrees()
            ),
        ));
    }
    // First intercept of lw2 above θ0, then the second.
    let f2 = |p: f64| curve.gz(p) - lw2;
    let Some(theta_x) = curve.first(&f2, theta0, end, |v| v >= 0.0) else {
        report.reasons.push(format!(
            "the gust lever lw2 = {lw2:.4} m never meets the GZ curve above θ0 (to {end_deg}°): GZ stays below it"
        ));
        report.areas_pass = false;
        report.pass = false;
        return Ok(report);
    };
    // θc is sought on the interpolant from its own first intercept (where
    // it is ≥ lw2), before that is refined on the exact curve.
    let theta_c = curve.first(&f2, theta_x, end, |v| v < 0.0);
    let (theta_x, ok) = curve.refine(exact, lw2, theta_x)?;
    refined &= ok;
    report.theta_lw2_deg = Some(theta_x.to_degrees());
    let theta_c = match theta_c {
        Some(tc) => {
            let (tc, ok) = curve.refine(exact, lw2, tc)?;
            refined &= ok;
            Some(tc)
        }
        None => None,
    };
    report.theta_c_deg = theta_c.map(f64::to_degrees);
    let theta_f = inputs.flooding_angle_deg.map(f64::to_radians);
    let mut cands = vec![(50f64.to_radians(), Theta2Limit::Fifty)];
    if let Some(f) = theta_f {
        cands.push((f, Theta2Limit::Flooding));
    }
    if let Some(tc) = theta_c {
        cands.push((tc, Theta2Limit::SecondIntercept));
    }
    let (theta2, limit) = cands
        .into_iter()
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .expect("50° is always a candidate");
    if theta2 > end + 1e-12 {
        return Err(bad(
            "heels",
            format!(
                "θ2 = {:.2}° lies beyond the curve's last heel {end_deg}°: give the curve to at least θ2",
                theta2.to_degrees()
            ),
        ));
    }
    report.theta2_deg = Some(theta2.to_degrees());
    report.theta2_governed_by = Some(limit);
    // Areas (m·rad) from the curve's own integral.
    let a = lw2 * (theta_x - start) - (curve.integral(theta_x) - curve.integral(start));
    let b_area = if theta2 > theta_x {
        (curve.integral(theta2) - curve.integral(theta_x)) - lw2 * (theta2 - theta_x)
    } else {
        report.reasons.push(format!(
            "θ2 = {:.2}° is not above the first intercept of lw2 ({:.2}°): area b is zero",
            theta2.to_degrees(),
            theta_x.to_degrees()
        ));
        0.0
    };
    report.area_a_mrad = Some(a);
    report.area_b_mrad = Some(b_area);
    report.area_margin_mrad = Some(b_area - a);
    report.area_ratio = (a > 0.0).then(|| b_area / a);
    report.areas_pass = b_area >= a;
    if !report.areas_pass {
        report.reasons.push(format!(
            "area b = {b_area:.5} m·rad is less than area a = {a:.5} m·rad"
        ));
    }
    report.pass = report.areas_pass && report.theta0_pass;
    report.intercepts_exact = exact.is_some() && refined;
    Ok(report)
}
