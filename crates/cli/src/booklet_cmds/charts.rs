//! The booklet's charts: GZ with its criteria, the weather criterion's
//! areas, and the KN curves.

use super::*;

pub(super) fn gz_chart(p: &ConditionPage, j: &JudgedPage) -> LineChart {
    let line = |h: &[f64], g: &[Option<f64>]| -> Vec<(f64, f64)> {
        h.iter()
            .zip(g)
            .map(|(h, g)| (*h, g.unwrap_or(f64::NAN)))
            .collect()
    };
    let mut exact = match &j.gz_starboard {
        Some(st) => {
            let n = st.heels_deg.len().saturating_sub(1);
            line(&st.heels_deg[..n], &st.gz_m[..n])
        }
        None => vec![],
    };
    exact.extend(line(&j.gz.heels_deg, &j.gz.gz_m));
    let conv = line(&j.gz_conventional.heels_deg, &j.gz_conventional.gz_m);
    let gz_max = exact
        .iter()
        .map(|q| q.1)
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max);
    let end = j.gz.heels_deg.last().copied().unwrap_or(90.0);
    let mut series = vec![
        Series::line("GZ, liquids moving", exact, 0),
        Series::dashed("GZ, KG + ΣFSM/Δ", conv, 1),
    ];
    // The GM tangent from the equilibrium heel (the list), GZ ≈ GM·(φ − φ_e),
    // up to the curve's maximum; none when GM ≤ 0 (the ship lolls).
    if j.gm_m > 0.0 {
        let from = j.list_deg.unwrap_or(0.0);
        let to = (from + (gz_max.max(0.05) / j.gm_m).to_degrees()).min(end);
        series.push(Series::dashed(
            format!("GM_T = {:.3} m (tangent at {from:.2}°)", j.gm_m),
            vec![(from, 0.0), (to, j.gm_m * (to - from).to_radians())],
            6,
        ));
    }
    let mut markers = vec![];
    let vertical = |name: String, x: f64, color: usize| {
        Series::dashed(name, vec![(x, 0.0), (x, gz_max.max(0.05))], color)
    };
    if let Some(f) = &j.flooding {
        series.push(vertical(
            format!("θf {:.1}° ({})", f.angle_deg, f.opening),
            f.angle_deg,
            3,
        ));
    }
    if let Some(d) = j.deck_immersion_deg {
        series.push(vertical(format!("deck edge {d:.1}°"), d, 4));
    }
    if let Some(w) = &j.weather {
        for (name, v, color) in [("lw1", w.wind.lw1_m, 2), ("lw2", w.wind.lw2_m, 5)] {
            series.push(Series::line(
                format!("{name} = {v:.4} m"),
                vec![(0.0, v), (end, v)],
                color,
            ));
        }
        if let Some(t0) = w.code.theta0_deg {
            markers.push((t0, w.wind.lw1_m, format!("θ0 {t0:.1}°")));
        }
    }
    LineChart {
        title: format!("GZ: {}", p.condition.name),
        x_label: "heel φ (deg)".into(),
        y_label: "GZ (m)".into(),
        series,
        markers,
        legend: Legend::Outside,
        ..Default::default()
    }
}

/// The weather criterion drawn (IS Code 2.3, figure 2.3.1): the GZ curve as
/// the wind sees it, lw1 and lw2, θ0, θ0 − θ1, the first intercept of lw2,
/// θ2 and the areas a and b shaded.
pub(super) fn weather_chart(p: &ConditionPage, j: &JudgedPage) -> Option<LineChart> {
    let w = j.weather.as_ref()?;
    let (r, inputs) = (&w.code, &w.inputs);
    let areas = capsize::booklet::weather_areas(inputs, r);
    let curve = areas.curve.clone();
    let (h0, h1) = (
        curve.first().map_or(0.0, |p| p.0),
        curve.last().map_or(90.0, |p| p.0),
    );
    // From a little before the roll to windward to past θ2 (or θc).
    let lo = r.roll_start_deg.map_or(h0, |s| (s - 5.0).max(h0)).min(0.0);
    let far = r
        .theta_c_deg
        .into_iter()
        .chain(r.theta2_deg)
        .fold(30.0f64, f64::max);
    let hi = (far + 10.0).min(h1);
    let ys = curve
        .iter()
        .filter(|(h, _)| *h >= lo && *h <= hi)
        .map(|p| p.1)
        .chain([0.0, r.lw2_m]);
    let (ymin, ymax) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    let pad = 0.08 * (ymax - ymin).max(1e-3);
    let side = if w.wind_heels_to > 0.0 {
        "port"
    } else {
        "starboard"
    };
    let mut series = vec![
        Series::line(format!("GZ (heel to {side} positive)"), curve, 0),
        Series::line(
            format!("lw1 = {:.4} m", r.lw1_m),
            vec![(lo, r.lw1_m), (hi, r.lw1_m)],
            2,
        ),
        Series::line(
            format!("lw2 = {:.4} m", r.lw2_m),
            vec![(lo, r.lw2_m), (hi, r.lw2_m)],
            5,
        ),
    ];
    let vertical = |name: String, x: f64, color: usize| {
        Series::dashed(name, vec![(x, ymin - pad), (x, ymax + pad)], color)
    };
    if let Some(s) = r.roll_start_deg {
        series.push(vertical(
            format!("θ0 − θ1 = {s:.2}° (θ1 = {:.2}°)", r.theta1_deg),
            s,
            1,
        ));
    }
    if let Some(t2) = r.theta2_deg {
        let by = r
            .theta2_governed_by
            .map_or(String::new(), |g| format!(" ({})", governs(g)));
        series.push(vertical(format!("θ2 = {t2:.2}°{by}"), t2, 3));
    }
    let mut markers = vec![];
    if let Some(t0) = r.theta0_deg {
        markers.push((t0, r.lw1_m, format!("θ0 {t0:.2}°")));
    }
    let mut shaded = vec![];
    if !areas.a.is_empty() {
        shaded.push((areas.a, 1, format!("a = {} m·rad", opt(r.area_a_mrad, 4))));
    }
    if !areas.b.is_empty() {
        shaded.push((areas.b, 2, format!("b = {} m·rad", opt(r.area_b_mrad, 4))));
    }
    Some(LineChart {
        title: format!(
            "Weather criterion: {} ({}, b − a = {} m·rad)",
            p.condition.name,
            pass(r.pass),
            opt(r.area_margin_mrad, 4)
        ),
        x_label: "heel φ (deg)".into(),
        y_label: "arm (m)".into(),
        series,
        areas: shaded,
        markers,
        x_range: Some((lo, hi)),
        y_range: Some((ymin - pad, ymax + pad)),
        legend: Legend::Outside,
        ..Default::default()
    })
}

pub(super) fn kn_chart(p: &ConditionPage, j: &JudgedPage) -> LineChart {
    let kn = &j.kn;
    let series = kn
        .heels_deg
        .iter()
        .enumerate()
        .map(|(j, h)| {
            let pts = kn
                .displacements_t
                .iter()
                .zip(&kn.kn_m)
                .map(|(m, row)| (*m, row[j].unwrap_or(f64::NAN)))
                .collect();
            Series::nth(format!("{h}°"), pts, j)
        })
        .collect();
    LineChart {
        title: format!(
            "KN cross curves, free trim at LCG {:.3} m: {}",
            p.condition.g_m[0], p.condition.name
        ),
        x_label: "displacement Δ (t)".into(),
        y_label: "KN (m)".into(),
        series,
        legend: Legend::Outside,
        ..Default::default()
    }
}
