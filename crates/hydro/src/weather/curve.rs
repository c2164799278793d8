//! The GZ curve as the weather criterion reads it: radians, the Hermite
//! interpolant, mirrored by antisymmetry when it starts at 0°.

use super::*;
use crate::error::{Result, finite};
use crate::exact::ExactCurve;
use crate::gz::{check_heels, hermite_at, hermite_slopes, integral_at};

/// The GZ curve as the criterion reads it (radians inside).
pub(super) struct Curve {
    x: Vec<f64>,
    y: Vec<f64>,
    m: Vec<f64>,
    pub(super) mirrored: bool,
}

impl Curve {
    pub(super) fn lowest(&self) -> f64 {
        if self.mirrored {
            -self.x[self.x.len() - 1]
        } else {
            self.x[0]
        }
    }
    pub(super) fn highest(&self) -> f64 {
        self.x[self.x.len() - 1]
    }
    pub(super) fn gz(&self, phi: f64) -> f64 {
        if self.mirrored && phi < 0.0 {
            -hermite_at(&self.x, &self.y, &self.m, -phi)
        } else {
            hermite_at(&self.x, &self.y, &self.m, phi)
        }
    }
    /// ∫0^φ GZ (even in φ for the mirrored curve).
    pub(super) fn integral(&self, phi: f64) -> f64 {
        if self.mirrored && phi < 0.0 {
            integral_at(&self.x, &self.y, -phi)
        } else {
            integral_at(&self.x, &self.y, phi)
        }
    }
    /// The breakpoints of the interpolant in (a, b), in order from a to b.
    pub(super) fn scan_points(&self, a: f64, b: f64) -> Vec<f64> {
        let mut nodes: Vec<f64> = self.x.clone();
        if self.mirrored {
            nodes.extend(self.x.iter().map(|v| -v));
        }
        nodes.retain(|&v| v > a.min(b) && v < a.max(b));
        nodes.sort_by(f64::total_cmp);
        if b < a {
            nodes.reverse();
        }
        let mut pts = vec![a];
        pts.extend(nodes);
        pts.push(b);
        // 32 sub-steps per interval of the interpolant: a cubic has at most
        // three roots per interval, and the sign scan must not step over two.
        let mut out = vec![a];
        for w in pts.windows(2) {
            for k in 1..=32 {
                out.push(w[0] + (w[1] - w[0]) * f64::from(k) / 32.0);
            }
        }
        out
    }
    /// The nodes of the interpolant (both sides for the mirrored curve), in
    /// increasing order.
    pub(super) fn nodes(&self) -> Vec<f64> {
        let mut nodes: Vec<f64> = self.x.clone();
        if self.mirrored {
            nodes.extend(self.x.iter().filter(|v| **v > 0.0).map(|v| -v));
            nodes.sort_by(f64::total_cmp);
        }
        nodes
    }
    /// The intercept of GZ with `lever` at `root` (found on the
    /// interpolant), refined on the exact curve when one is given and the
    /// table interval holding `root` brackets it (its end values are the
    /// curve's own samples). Returns the angle and whether it was refined.
    pub(super) fn refine(
        &self,
        exact: Option<&dyn ExactCurve>,
        lever: f64,
        root: f64,
    ) -> Result<(f64, bool)> {
        let Some(exact) = exact else {
            return Ok((root, false));
        };
        let nodes = self.nodes();
        let g = |p: f64| self.gz(p) - lever;
        if let Some(k) = nodes.iter().position(|&v| v == root) {
            // On a node: exact already when the sample meets the lever.
            if g(nodes[k]) == 0.0 {
                return Ok((root, true));
            }
        }
        let i = nodes.partition_point(|&v| v <= root);
        if i == 0 || i >= nodes.len() {
            return Ok((root, false));
        }
        let (a, b) = (nodes[i - 1], nodes[i]);
        let (ga, gb) = (g(a), g(b));
        if ga == 0.0 {
            return Ok((a, true));
        }
        if gb == 0.0 {
            return Ok((b, true));
        }
        if ga.signum() == gb.signum() {
            return Ok((root, false));
        }
        Ok((exact.root(lever, (a, ga), (b, gb))?, true))
    }
    /// The first φ from a towards b where `test(f(φ))` becomes true, refined
    /// by bisection; a itself when the test already holds there.
    pub(super) fn first(
        &self,
        f: &dyn Fn(f64) -> f64,
        a: f64,
        b: f64,
        test: fn(f64) -> bool,
    ) -> Option<f64> {
        if test(f(a)) {
            return Some(a);
        }
        let pts = self.scan_points(a, b);
        for w in pts.windows(2) {
            if test(f(w[1])) {
                let (mut lo, mut hi) = (w[0], w[1]);
                for _ in 0..200 {
                    let mid = 0.5 * (lo + hi);
                    if mid == lo || mid == hi {
                        break;
                    }
                    if test(f(mid)) {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                }
                return Some(hi);
            }
        }
        None
    }
}

pub(super) fn check(inputs: &WeatherInputs) -> Result<Curve> {
    let h = &inputs.heels_deg;
    check_heels(h)?;
    if h.len() != inputs.gz_m.len() {
        return Err(bad(
            "gz",
            format!("{} heels but {} GZ values", h.len(), inputs.gz_m.len()),
        ));
    }
    if h.len() < 3 {
        return Err(bad(
            "heels",
            "the weather criterion needs a GZ curve of at least three points".into(),
        ));
    }
    if let Some(i) = inputs.gz_m.iter().position(|g| !g.is_finite()) {
        return Err(bad(
            "gz",
            format!("GZ must be finite, got {} at {}°", inputs.gz_m[i], h[i]),
        ));
    }
    if h[0] > 0.0 {
        return Err(bad(
            "heels",
            format!("the curve must start at 0° or below, got {}°", h[0]),
        ));
    }
    finite("lw1 (m)", inputs.lw1_m)?;
    if inputs.lw1_m < 0.0 {
        return Err(bad(
            "lw1 (m)",
            format!("the wind lever must be >= 0, got {}", inputs.lw1_m),
        ));
    }
    // θf = 0: an opening under water at the upright; θ2 is then 0.
    if let Some(a) = inputs.flooding_angle_deg
        && !(a.is_finite() && (0.0..=180.0).contains(&a))
    {
        return Err(bad(
            "flooding angle θf (deg)",
            format!("must be in [0, 180] deg, got {a}"),
        ));
    }
    // 0 is a deck edge already under water upright: θ0's limit is then 0.
    if let Some(a) = inputs.deck_immersion_deg
        && !(a.is_finite() && (0.0..=180.0).contains(&a))
    {
        return Err(bad(
            "deck-edge immersion angle (deg)",
            format!("must be in [0, 180] deg, got {a}"),
        ));
    }
    positive_input("breadth B (m)", inputs.breadth_m)?;
    positive_input("draught d (m)", inputs.draught_m)?;
    positive_input("block coefficient C_B", inputs.block_coefficient)?;
    if inputs.block_coefficient > 1.0 {
        return Err(bad(
            "block coefficient C_B",
            format!("must be <= 1, got {}", inputs.block_coefficient),
        ));
    }
    positive_input("waterline length L_wl (m)", inputs.length_wl_m)?;
    finite("KG (m)", inputs.kg_m)?;
    positive_input("GM (m), corrected for free surfaces", inputs.gm_m)?;
    if let Bilge::Keels { area_m2 } = inputs.bilge
        && !(area_m2.is_finite() && area_m2 >= 0.0)
    {
        return Err(bad(
            "bilge keel area A_k (m^2)",
            format!("must be finite and >= 0, got {area_m2}"),
        ));
    }
    let x: Vec<f64> = h.iter().map(|d| d.to_radians()).collect();
    let y = inputs.gz_m.clone();
    let mirrored = h[0] == 0.0;
    if mirrored {
        let scale = y.iter().fold(0.0f64, |a, g| a.max(g.abs()));
        if y[0].abs() > 1e-9 * scale.max(1e-3) {
            return Err(bad(
                "gz",
                format!(
                    "the curve starts at 0° with GZ(0) = {} m, not 0: it cannot be extended to negative heels by symmetry; give the curve over negative heels too",
                    y[0]
                ),
            ));
        }
    }
    let m = hermite_slopes(&x, &y);
    Ok(Curve { x, y, m, mirrored })
}
