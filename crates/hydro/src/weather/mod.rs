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

//!
//! The Code's tables and coefficients are in [`tables`]; the curve as the
//! criterion reads it in `curve`; the criterion itself in `evaluate`.

use crate::error::{HydroError, Result};
use crate::exact::ExactCurve;
use serde::{Deserialize, Serialize};

mod curve;
mod evaluate;
pub mod tables;

pub use tables::*;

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

/// The weather criterion on the curve and particulars of `inputs`, with θ1
/// from the Code's formula.
pub fn weather_criterion(inputs: &WeatherInputs) -> Result<WeatherReport> {
    evaluate::evaluate(inputs, None, None)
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
    evaluate::evaluate(inputs, theta1_deg, Some(exact))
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
    evaluate::evaluate(inputs, Some(theta1_deg), None)
}
