//! The severe wind and rolling criterion (weather criterion) of the 2008 IS
//! Code, Part A 2.3 (the same as 3.2 of resolution A.749(18)), evaluated on
//! a GZ curve.
//!
//! A dead ship lies beam-on to wind and waves:
//! 1. the steady wind lever lw1 heels it to θ0, the first intercept of
//!    lw1 with GZ;
//! 2. the waves roll it to windward by θ1 = 109·k·X1·X2·√(r·s) (deg), so the
//!    roll starts at θ0 − θ1;
//! 3. a gust acts with lw2 = 1.5·lw1;
//! 4. area a lies between lw2 and GZ from θ0 − θ1 to the first intercept of
//!    lw2 with GZ; area b between GZ and lw2 from there to
//!    θ2 = min(θf, 50°, θc), θc the second intercept of lw2 with GZ;
//! 5. the criterion holds when b ≥ a; θ0 is limited to 16° or 80% of the
//!    deck-edge immersion angle, whichever is less (2.3.1.2).
//!
//! with r = 0.73 + 0.6·OG/d, OG = KG − d, T = 2·C·B/√GM,
//! C = 0.373 + 0.023·(B/d) − 0.043·(L_wl/100), and X1, X2, k, s from the
//! Code's tables 2.3.4-1 to 2.3.4-4, linearly interpolated, the end values
//! held beyond.
//!
//! The curve is read through the same piecewise-cubic Hermite interpolant as
//! the dynamic arm and the 2.2 criteria ([`crate::gz::integral_at`]), so the
//! areas agree with theirs. A curve that starts at 0° (no negative heels)
//! is extended by antisymmetry, GZ(−φ) = −GZ(φ), which needs GZ(0) = 0 (a
//! loading with a transverse G must give the curve over negative heels); a
//! curve that already covers negative heels is used as it is.
//!
//! **A list.** The curve is read with the wind heeling the ship towards
//! positive heels (to leeward). For a ship listed by a transverse G, GZ(0)
//! ≠ 0 and θ0 is the first heel, going up from 0 when GZ(0) ≤ lw1 (the list
//! to leeward: θ0 lies above the list), going down when GZ(0) > lw1 (the
//! list to windward, strong enough that the wind does not bring the ship
//! upright: θ0 < 0), where GZ = lw1. θ0 and its limit are heels from the
//! upright. The other side is the same criterion on G(φ) = −GZ(−φ); the
//! caller ([`crate::exact`], the booklet) evaluates both and takes the
//! worse, as the Code's wind may blow from either side.
//!
//! **Exact intercepts.** [`weather_criterion_exact`] refines θ0, the first
//! intercept of lw2 and θc on the exact curve behind the table (see
//! [`crate::exact`]); the areas stay the interpolant's integrals.

use crate::error::{HydroError, Result, finite};
use crate::exact::ExactCurve;
use crate::gz::{check_heels, hermite_at, hermite_slopes, integral_at};
use serde::{Deserialize, Serialize};

/// Table 2.3.4-1: B/d (nodes) against the factor X1. Source: 2008 IS Code,
/// Part A, 2.3.4 (resolution MSC.267(85)).
pub const X1_TABLE: [(f64, f64); 11] = [
    (2.4, 1.00),
    (2.5, 0.98),
    (2.6, 0.96),
    (2.7, 0.95),
    (2.8, 0.93),
    (2.9, 0.91),
    (3.0, 0.90),
    (3.1, 0.88),
    (3.2, 0.86),
    (3.4, 0.82),
    (3.5, 0.80),
];

/// Table 2.3.4-2: the block coefficient C_B against the factor X2. Source:
/// 2008 IS Code, Part A, 2.3.4.
pub const X2_TABLE: [(f64, f64); 6] = [
    (0.45, 0.75),
    (0.50, 0.82),
    (0.55, 0.89),
    (0.60, 0.95),
    (0.65, 0.97),
    (0.70, 1.00),
];

/// Table 2.3.4-3: A_k·100/(L·B) against the factor k, for a ship with bilge
/// keels, a bar keel or both (A_k their total overall area, m²). Source:
/// 2008 IS Code, Part A, 2.3.4.
pub const K_TABLE: [(f64, f64); 8] = [
    (0.0, 1.00),
    (1.0, 0.98),
    (1.5, 0.95),
    (2.0, 0.88),
    (2.5, 0.79),
    (3.0, 0.74),
    (3.5, 0.72),
    (4.0, 0.70),
];

/// Table 2.3.4-4: the roll period T (s) against the wave steepness s.
/// Source: 2008 IS Code, Part A, 2.3.4.
pub const S_TABLE: [(f64, f64); 8] = [
    (6.0, 0.100),
    (7.0, 0.098),
    (8.0, 0.093),
    (12.0, 0.065),
    (14.0, 0.053),
    (16.0, 0.044),
    (18.0, 0.038),
    (20.0, 0.035),
];

/// Table 4.5.1 of MSC.1/Circ.1200 (interim guidelines for the alternative
/// assessment of the weather criterion): the natural roll period T_φ (s)
/// against the steepness s = H/λ of the regular waves of a roll test. It
/// agrees with [`S_TABLE`] to 18 s and goes on beyond 20 s (0.032 at 20 s,
/// where the Code holds 0.035).
pub const S_TABLE_CIRC1200: [(f64, f64); 14] = [
    (6.0, 0.100),
    (7.0, 0.098),
    (8.0, 0.093),
    (12.0, 0.065),
    (14.0, 0.053),
    (16.0, 0.044),
    (18.0, 0.038),
    (20.0, 0.032),
    (22.0, 0.028),
    (24.0, 0.025),
    (26.0, 0.023),
    (28.0, 0.021),
    (30.0, 0.020),
    (31.0, 0.020),
];

/// Linear interpolation in a table of increasing nodes, the end values held
/// beyond the ends.
pub fn interpolate(table: &[(f64, f64)], v: f64) -> f64 {
    let (first, last) = (table[0], table[table.len() - 1]);
    if v <= first.0 {
        return first.1;
    }
    if v >= last.0 {
        return last.1;
    }
    let i = table.partition_point(|&(x, _)| x <= v) - 1;
    let ((x0, y0), (x1, y1)) = (table[i], table[i + 1]);
    y0 + (y1 - y0) * (v - x0) / (x1 - x0)
}

/// X1 of B/d (table 2.3.4-1).
pub fn x1(b_over_d: f64) -> f64 {
    interpolate(&X1_TABLE, b_over_d)
}

/// X2 of C_B (table 2.3.4-2).
pub fn x2(block_coefficient: f64) -> f64 {
    interpolate(&X2_TABLE, block_coefficient)
}

/// k of A_k·100/(L·B) (table 2.3.4-3).
pub fn k_keels(ratio: f64) -> f64 {
    interpolate(&K_TABLE, ratio)
}

/// s of the roll period T (s) (table 2.3.4-4).
pub fn s_code(period_s: f64) -> f64 {
    interpolate(&S_TABLE, period_s)
}

/// s of the natural roll period (s) for a roll test in regular waves
/// (MSC.1/Circ.1200, table 4.5.1).
pub fn s_circ1200(period_s: f64) -> f64 {
    interpolate(&S_TABLE_CIRC1200, period_s)
}

/// C = 0.373 + 0.023·(B/d) − 0.043·(L_wl/100).
pub fn c_coefficient(breadth_m: f64, draught_m: f64, length_wl_m: f64) -> f64 {
    0.373 + 0.023 * (breadth_m / draught_m) - 0.043 * (length_wl_m / 100.0)
}

/// The Code's roll period T = 2·C·B/√GM (s).
pub fn roll_period_s(c: f64, breadth_m: f64, gm_m: f64) -> f64 {
    2.0 * c * breadth_m / gm_m.sqrt()
}

/// r = 0.73 + 0.6·OG/d, OG = KG − d (m).
pub fn r_factor(og_m: f64, draught_m: f64) -> f64 {
    0.73 + 0.6 * og_m / draught_m
}

/// θ1 = 109·k·X1·X2·√(r·s) (deg).
pub fn theta1_formula_deg(k: f64, x1: f64, x2: f64, r: f64, s: f64) -> f64 {
    109.0 * k * x1 * x2 * (r * s).sqrt()
}

/// The bilge of the ship, which sets the factor k.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Bilge {
    /// Round bilges, no bilge or bar keels: k = 1.0.
    Round,
    /// Sharp bilges: k = 0.7.
    Sharp,
    /// Bilge keels, a bar keel or both, of total overall area A_k (m²):
    /// k from table 2.3.4-3 on A_k·100/(L_wl·B).
    Keels {
        /// A_k (m², ≥ 0).
        area_m2: f64,
    },
}

/// What the criterion is judged on.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WeatherInputs {
    /// Heels of the GZ curve (deg, strictly increasing, from 0 or below).
    pub heels_deg: Vec<f64>,
    /// GZ (m), corrected for free surfaces.
    pub gz_m: Vec<f64>,
    /// The steady wind lever lw1 (m, ≥ 0).
    pub lw1_m: f64,
    /// The downflooding angle θf (deg), if any.
    #[serde(default)]
    pub flooding_angle_deg: Option<f64>,
    /// The deck-edge immersion angle (deg), if known.
    #[serde(default)]
    pub deck_immersion_deg: Option<f64>,
    /// The moulded breadth B (m).
    pub breadth_m: f64,
    /// The mean moulded draught d (m).
    pub draught_m: f64,
    /// The block coefficient C_B.
    pub block_coefficient: f64,
    /// The waterline length L_wl (m).
    pub length_wl_m: f64,
    /// KG above the keel (m), corrected for free surfaces.
    pub kg_m: f64,
    /// GM (m), corrected for free surfaces.
    pub gm_m: f64,
    /// The bilge.
    pub bilge: Bilge,
}

/// Which angle sets θ2.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Theta2Limit {
    /// θf, the downflooding angle.
    Flooding,
    /// 50°.
    Fifty,
    /// θc, the second intercept of lw2 with GZ.
    SecondIntercept,
}

/// The weather criterion with every intermediate quantity.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WeatherReport {
    /// lw1 (m).
    pub lw1_m: f64,
    /// lw2 = 1.5·lw1 (m).
    pub lw2_m: f64,
    /// θ0, the first intercept of lw1 with GZ (deg); none when lw1 never
    /// meets the curve.
    pub theta0_deg: Option<f64>,
    /// B/d.
    pub b_over_d: f64,
    /// KG/d − 1.
    pub kg_over_d_minus_1: f64,
    /// OG = KG − d (m), positive when G is above the waterline.
    pub og_m: f64,
    /// r = 0.73 + 0.6·OG/d.
    pub r: f64,
    /// C = 0.373 + 0.023·B/d − 0.043·L_wl/100.
    pub c: f64,
    /// The Code's roll period T = 2·C·B/√GM (s).
    pub roll_period_s: f64,
    /// s (table 2.3.4-4 at T).
    pub s: f64,
    /// X1 (table 2.3.4-1 at B/d).
    pub x1: f64,
    /// X2 (table 2.3.4-2 at C_B).
    pub x2: f64,
    /// A_k·100/(L_wl·B), for a ship with keels.
    pub keel_ratio: Option<f64>,
    /// k.
    pub k: f64,
    /// θ1 = 109·k·X1·X2·√(r·s) (deg), the Code's formula.
    pub theta1_formula_deg: f64,
    /// θ1 used for the areas (deg): the formula's, or the one given.
    pub theta1_deg: f64,
    /// Whether θ1 was given (e.g. from a roll simulation) instead of the
    /// formula's.
    pub theta1_given: bool,
    /// θ0 − θ1 (deg), where the roll to windward starts (may be negative).
    pub roll_start_deg: Option<f64>,
    /// The first intercept of lw2 with GZ above θ0 (deg).
    pub theta_lw2_deg: Option<f64>,
    /// θc, the second intercept of lw2 with GZ (deg), if within the curve.
    pub theta_c_deg: Option<f64>,
    /// θf as given (deg).
    pub flooding_angle_deg: Option<f64>,
    /// θ2 = min(θf, 50°, θc) (deg).
    pub theta2_deg: Option<f64>,
    /// Which of the three sets θ2.
    pub theta2_governed_by: Option<Theta2Limit>,
    /// Area a (m·rad).
    pub area_a_mrad: Option<f64>,
    /// Area b (m·rad).
    pub area_b_mrad: Option<f64>,
    /// b − a (m·rad).
    pub area_margin_mrad: Option<f64>,
    /// b/a.
    pub area_ratio: Option<f64>,
    /// Whether b ≥ a.
    pub areas_pass: bool,
    /// The limit of θ0: min(16°, 0.8·deck-edge immersion) (deg).
    pub theta0_limit_deg: f64,
    /// Limit − θ0 (deg).
    pub theta0_margin_deg: Option<f64>,
    /// Whether θ0 ≤ its limit.
    pub theta0_pass: bool,
    /// Whether the criterion holds (areas and θ0).
    pub pass: bool,
    /// Why it fails when a quantity does not exist (no intercept, ...).
    pub reasons: Vec<String>,
    /// The ranges of the Code's tables (2.3.4, and MSC.1/Circ.1200 2.1)
    /// the ship lies outside: B/d < 3.5, −0.3 ≤ KG/d − 1 ≤ 0.5, T < 20 s.
    pub outside_tables: Vec<String>,
    /// Whether the curve was extended to negative heels by antisymmetry.
    pub curve_mirrored: bool,
    /// Whether θ0, the first intercept of lw2 and θc were refined on the
    /// exact curve ([`weather_criterion_exact`]), not read from the table's
    /// interpolant.
    #[serde(default)]
    pub intercepts_exact: bool,
}

fn bad(name: &'static str, reason: String) -> HydroError {
    HydroError::InvalidParameter { name, reason }
}

fn positive_input(name: &'static str, v: f64) -> Result<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(bad(name, format!("must be finite and > 0, got {v}")))
    }
}

/// The GZ curve as the criterion reads it (radians inside).
struct Curve {
    x: Vec<f64>,
    y: Vec<f64>,
    m: Vec<f64>,
    mirrored: bool,
}

impl Curve {
    fn lowest(&self) -> f64 {
        if self.mirrored {
            -self.x[self.x.len() - 1]
        } else {
            self.x[0]
        }
    }
    fn highest(&self) -> f64 {
        self.x[self.x.len() - 1]
    }
    fn gz(&self, phi: f64) -> f64 {
        if self.mirrored && phi < 0.0 {
            -hermite_at(&self.x, &self.y, &self.m, -phi)
        } else {
            hermite_at(&self.x, &self.y, &self.m, phi)
        }
    }
    /// ∫0^φ GZ (even in φ for the mirrored curve).
    fn integral(&self, phi: f64) -> f64 {
        if self.mirrored && phi < 0.0 {
            integral_at(&self.x, &self.y, -phi)
        } else {
            integral_at(&self.x, &self.y, phi)
        }
    }
    /// The breakpoints of the interpolant in (a, b), in order from a to b.
    fn scan_points(&self, a: f64, b: f64) -> Vec<f64> {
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
    fn nodes(&self) -> Vec<f64> {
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
    fn refine(&self, exact: Option<&dyn ExactCurve>, lever: f64, root: f64) -> Result<(f64, bool)> {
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
    fn first(&self, f: &dyn Fn(f64) -> f64, a: f64, b: f64, test: fn(f64) -> bool) -> Option<f64> {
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

fn check(inputs: &WeatherInputs) -> Result<Curve> {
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

/// The weather criterion on the curve and particulars of `inputs`, with θ1
/// from the Code's formula.
pub fn weather_criterion(inputs: &WeatherInputs) -> Result<WeatherReport> {
    evaluate(inputs, None, None)
}

/// The weather criterion with its intercepts θ0, θ(lw2) and θc refined on
/// the exact curve behind the table of `inputs` (see [`crate::exact`]),
/// θ1 from the Code's formula or given (deg, ≥ 0).
pub fn weather_criterion_exact(
    inputs: &WeatherInputs,
    theta1_deg: Option<f64>,
    exact: &dyn ExactCurve,
) -> Result<WeatherReport> {
    if let Some(t) = theta1_deg {
        check_theta1(t)?;
    }
    evaluate(inputs, theta1_deg, Some(exact))
}

fn check_theta1(theta1_deg: f64) -> Result<()> {
    if theta1_deg.is_finite() && theta1_deg >= 0.0 {
        Ok(())
    } else {
        Err(bad(
            "θ1 (deg)",
            format!("must be finite and >= 0, got {theta1_deg}"),
        ))
    }
}

/// The weather criterion with θ1 (deg, ≥ 0) given, e.g. from a roll
/// simulation; the formula's θ1 is still reported beside it.
pub fn weather_criterion_with_theta1(
    inputs: &WeatherInputs,
    theta1_deg: f64,
) -> Result<WeatherReport> {
    check_theta1(theta1_deg)?;
    evaluate(inputs, Some(theta1_deg), None)
}

fn evaluate(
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_hold_their_ends() {
        assert_eq!(x1(1.0), 1.0);
        assert_eq!(x1(9.0), 0.80);
        assert_eq!(s_code(3.0), 0.100);
        assert_eq!(s_code(25.0), 0.035);
        assert!((s_code(10.0) - 0.079).abs() < 1e-15);
        assert!((s_circ1200(25.0) - 0.024).abs() < 1e-15);
    }
}
