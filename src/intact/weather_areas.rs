//! The weather criterion's areas a and b as polygons in (heel, arm), for
//! drawing (IS Code 2.3.1, figure 2.3.1): a lies between lw2 above and the
//! GZ curve below from the roll to windward θ0 − θ1 to the first intercept
//! of lw2; b between the GZ curve above and lw2 below from that intercept
//! to θ2. The curve is the criterion's own: the table's piecewise-cubic
//! Hermite interpolant, whose integrals the areas are, as the wind sees it
//! (the heeled side positive), extended to negative heels by antisymmetry
//! where the criterion did so (`curve_mirrored`), sampled 64 times per
//! table interval (the outline's area is the criterion's to ~1e-7).

use capsize_hydro::gz::{hermite_at, hermite_slopes};
use capsize_hydro::weather::{WeatherInputs, WeatherReport};
use serde::Serialize;

/// The areas' outlines, each closed (the first point repeated at the end),
/// (heel deg, arm m); empty when the area does not exist.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct WeatherAreas {
    /// The curve the areas lie on, (heel deg, GZ m).
    pub curve: Vec<(f64, f64)>,
    /// Area a.
    pub a: Vec<(f64, f64)>,
    /// Area b.
    pub b: Vec<(f64, f64)>,
}

/// Samples per table interval.
const SAMPLES: usize = 64;

/// The outline between the curve `gz` (nodes `nodes`) and the line y = lw
/// from φ0 to φ1 (deg): along the curve, back along the line.
fn between(
    nodes: &[f64],
    gz: &dyn Fn(f64) -> f64,
    lw: f64,
    phi0: f64,
    phi1: f64,
) -> Vec<(f64, f64)> {
    if !(phi0.is_finite() && phi1.is_finite() && phi1 > phi0) {
        return vec![];
    }
    let mut breaks = vec![phi0];
    breaks.extend(nodes.iter().copied().filter(|h| *h > phi0 && *h < phi1));
    breaks.push(phi1);
    let mut pts = vec![(phi0, gz(phi0))];
    for w in breaks.windows(2) {
        for k in 1..=SAMPLES {
            let h = w[0] + (w[1] - w[0]) * k as f64 / SAMPLES as f64;
            pts.push((h, gz(h)));
        }
    }
    pts.push((phi1, lw));
    pts.push((phi0, lw));
    pts.push(pts[0]);
    pts
}

/// The areas a and b of `report`, on the curve of `inputs`.
pub fn weather_areas(inputs: &WeatherInputs, report: &WeatherReport) -> WeatherAreas {
    let (x, y) = (&inputs.heels_deg, &inputs.gz_m);
    if x.len() < 2 || x.len() != y.len() {
        return WeatherAreas::default();
    }
    let m = hermite_slopes(x, y);
    let mirrored = report.curve_mirrored;
    let gz = |h: f64| {
        if mirrored && h < 0.0 {
            -hermite_at(x, y, &m, -h)
        } else {
            hermite_at(x, y, &m, h)
        }
    };
    let mut nodes: Vec<f64> = x.clone();
    if mirrored {
        let neg: Vec<f64> = x.iter().rev().filter(|h| **h > 0.0).map(|h| -h).collect();
        nodes.splice(0..0, neg);
    }
    let lw2 = report.lw2_m;
    let a = match (report.roll_start_deg, report.theta_lw2_deg) {
        (Some(s), Some(i)) if report.area_a_mrad.is_some() => between(&nodes, &gz, lw2, s, i),
        _ => vec![],
    };
    let b = match (report.theta_lw2_deg, report.theta2_deg) {
        (Some(i), Some(t2)) if report.area_b_mrad.is_some() => between(&nodes, &gz, lw2, i, t2),
        _ => vec![],
    };
    // The curve drawn: the interpolant on the same sampling.
    let curve = nodes
        .windows(2)
        .flat_map(|w| (0..SAMPLES).map(move |k| w[0] + (w[1] - w[0]) * k as f64 / SAMPLES as f64))
        .chain(nodes.last().copied())
        .map(|h| (h, gz(h)))
        .collect();
    WeatherAreas { curve, a, b }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Shoelace area of a closed polygon, in m·deg.
    fn shoelace(p: &[(f64, f64)]) -> f64 {
        0.5 * p
            .windows(2)
            .map(|w| w[0].0 * w[1].1 - w[1].0 * w[0].1)
            .sum::<f64>()
            .abs()
    }

    #[test]
    fn outline_encloses_the_integral_under_the_line() {
        // GZ = 0.01·φ; the line at 0.2 from 2.5° to 20°:
        // ∫ (0.2 − 0.01 φ) dφ = 0.2·17.5 − 0.005·(400 − 6.25).
        let nodes: Vec<f64> = (0..=10).map(|k| 5.0 * k as f64).collect();
        let gz = |h: f64| 0.01 * h;
        let p = between(&nodes, &gz, 0.2, 2.5, 20.0);
        let exact = 0.2 * 17.5 - 0.005 * (400.0 - 6.25);
        assert!((shoelace(&p) - exact).abs() < 1e-12, "{}", shoelace(&p));
        assert!(between(&nodes, &gz, 0.2, 20.0, 20.0).is_empty());
    }
}
