//! The dead ship condition (MSC.1/Circ.1627, 2.2): a ship without
//! propulsion lying beam-on to wind and waves.
//!
//! - **Level 1** (Circ.1627 2.2.2): the IS Code's weather criterion
//!   (Part A 2.3) with the wave steepness s read from the Circular's own
//!   table of s against the Code's roll period T, which goes on beyond the
//!   Code's 20 s. The criterion is the booklet's evaluation of the same
//!   condition ([`crate::booklet`]: the free-trim curve with the liquids
//!   moving, both sides for a listed ship, θf and the deck-edge limit, the
//!   intercepts refined on the exact curve) with θ1 = 109·k·X1·X2·√(r·s)
//!   recomputed with the Circular's s. Index min(b/a, θ0,lim/θ0) ≥ 1.
//! - **Level 2** (Circ.1627 2.2.3): over every (Hs, Tz) cell of the scatter
//!   table, the short-term probability C_S of capsize within T_exp = 3600 s
//!   from the linear roll response to the waves' effective slope and the
//!   wind's gusts ([`super::roll_spectrum`]) about the steady wind heel,
//!   and the long-term index C = Σ W·C_S ≤ R_DS0 ([`level2`]).
//!
//! **Sources.** The application and the two-level structure were read in
//! the Circular's text as imorules.com gives it (MSC.1/Circ.1627, annex,
//! 2.2.1). The Level 1 table and every Level 2 formula and constant could
//! not be read there; each is labelled in [`LevelResult::unverified`].
//!
//! The Circular's steepness table is taken to be the table of
//! MSC.1/Circ.1200 (4.5.1; [`capsize_hydro::weather::S_TABLE_CIRC1200`]:
//! s = 0.100 at T ≤ 6 s, the Code's values to 18 s, then 0.032 at 20 s down
//! to 0.020 at T ≥ 30 s). The issue's lead recalled a table ending at
//! 0.035 at T ≥ 30 s instead; neither is checked against the Circular.

use super::{Context, FailureMode, Intermediate, Level, LevelResult, ModeResult, Sense};
use crate::error::Result;
use crate::intact::{FreeTrimGz, WeatherPage};
use capsize_hydro::Orientation;
use capsize_hydro::weather::{
    S_TABLE_CIRC1200, WeatherReport, interpolate, theta1_formula_deg, weather_criterion_exact,
};

pub mod direct;
pub mod level2;

pub use direct::{DirectCell, DirectPlan};
pub use level2::{CellResult, cells};

/// The wave steepness table of Level 1: (T s, s), as taken (see the
/// module).
pub const S_TABLE: &[(f64, f64)] = &S_TABLE_CIRC1200;

/// The line every Level 1 output repeats about its steepness table.
pub const S_TABLE_UNVERIFIED: &str = "the Circular's steepness table s(T) is taken as \
MSC.1/Circ.1200's table 4.5.1 (the IS Code's values to 18 s, 0.032 at 20 s, 0.020 at T ≥ 30 s), \
as recalled, not checked against the Circular's text (another recollection ends at 0.035 at \
T ≥ 30 s)";

/// The capped value of a ratio whose denominator vanishes (b/a with a ≤ 0,
/// θ0,lim/θ0 with θ0 ≤ 0): the part passes, shown as this.
pub const RATIO_CAP: f64 = 1000.0;

const L1_INDEX: &str = "min(b/a, θ0,lim/θ0)";

/// The booklet's weather criterion of the condition, and what the exact
/// curve behind it needs.
pub struct WeatherCase {
    /// The booklet's weather page (the IS Code's s; the governing side).
    pub page: WeatherPage,
    /// The condition's loading (liquids moving).
    pub load: capsize_hydro::Loading,
    /// The free-trim curve's axis and initial trim.
    pub orientation: Orientation,
    /// The θf used (deg), if any.
    pub flooding_angle_deg: Option<f64>,
}

impl WeatherCase {
    /// The exact free-trim curve as the governing wind sees it.
    pub fn exact<'a>(&'a self, ctx: &'a Context) -> FreeTrimGz<'a> {
        FreeTrimGz {
            hull: ctx.hull(),
            load: &self.load,
            orientation: self.orientation,
            side: self.page.wind_heels_to,
        }
    }
}

/// The booklet's weather criterion of the condition of `ctx`, or why it
/// cannot be had (no `[wind]`, the condition could not be judged). A
/// missing `[weather]` (the bilge) is taken as round bilges here; Level 1
/// needs it and says so.
pub fn weather_case(ctx: &Context) -> Result<std::result::Result<WeatherCase, String>> {
    let file = ctx.file;
    if file.wind.is_none() {
        return Ok(Err(
            "the ship file has no [wind] table (windage and pressure): no wind heeling lever"
                .into(),
        ));
    }
    let mut f = file.clone();
    // The booklet's simulated θ1 is not needed here.
    f.roll = None;
    f.conditions_files.clear();
    if f.weather.is_none() {
        f.weather = Some(crate::spec::booklet::WeatherSection {
            bilge: capsize_hydro::weather::Bilge::Round,
        });
    }
    // The booklet of this one condition assesses no second-generation
    // criteria of its own (which would call back here).
    f.sgisc = None;
    let named = ctx
        .condition
        .as_ref()
        .filter(|n| file.conditions.iter().any(|c| &c.name == *n));
    match named {
        Some(name) => {
            f.conditions.retain(|c| &c.name == name);
            f.loading = None;
        }
        None if ctx.condition.is_none() && file.loading.is_none() => {
            let Some(first) = file.conditions.first() else {
                return Ok(Err("the ship file has no loading condition".into()));
            };
            let name = first.name.clone();
            f.conditions.retain(|c| c.name == name);
        }
        None => {
            // The ship's own loading (the file's [loading], or a loading of
            // a limiting curve) as a lightship with no deadweight, liquids
            // frozen.
            let l = &ctx.ship.loading;
            let mass = ctx.particulars.displacement_t;
            f.lightship = Some(crate::loading::Lightship {
                mass_t: mass,
                kg_m: l.kg_m,
                lcg_m: l.lcg_m,
                tcg_m: l.tcg_m,
            });
            f.tanks.clear();
            f.conditions = vec![crate::loading::ConditionSpec {
                name: ctx
                    .condition
                    .clone()
                    .unwrap_or_else(|| match file.name.is_empty() {
                        true => "loading".into(),
                        false => file.name.clone(),
                    }),
                items: vec![],
                tanks: vec![],
            }];
            f.loading = None;
        }
    }
    let mut opts = f.booklet.clone().unwrap_or_default();
    opts.kn_heels_deg = vec![10.0];
    opts.kn_displacements_t = Some(vec![ctx.particulars.displacement_t]);
    f.booklet = Some(opts.clone());
    let judging = crate::intact::Judging::of(&f, ctx.base)?;
    let (judged, failures, notes) = match judging.judge(&f, 0) {
        Ok(page) => page,
        Err(e) => return Ok(Err(format!("the condition could not be judged: {e}"))),
    };
    let Some(weather) = judged.weather else {
        let why: Vec<String> = failures.iter().chain(&notes).cloned().collect();
        return Ok(Err(format!(
            "the booklet's weather criterion could not be evaluated{}",
            if why.is_empty() {
                String::new()
            } else {
                format!(": {}", why.join("; "))
            }
        )));
    };
    let hull = ctx.hull();
    let conditions = f.conditions(hull, ctx.base)?;
    let load = conditions[0].loading(hull, f.hull.rho)?;
    Ok(Ok(WeatherCase {
        flooding_angle_deg: weather.inputs.flooding_angle_deg,
        page: weather,
        load,
        orientation: Orientation {
            axis: opts.axis,
            theta0: judged.upright_trim_deg.to_radians(),
            psi: 0.0,
        },
    }))
}

/// Both levels of the dead ship condition for the condition of `ctx`, and
/// the direct assessment beside them ([`direct`]) unless it is turned off
/// or Level 2 was not assessed.
pub fn assess(ctx: &Context) -> Result<ModeResult> {
    let (mut m, plan) = assess_planned(ctx)?;
    if let Ok(p) = &plan {
        m.direct = Some(direct::run(p)?);
    }
    Ok(m)
}

/// Both levels with the direct assessment still to run: its plan, or why
/// there is none (then [`assess`]'s `direct` is `None`).
pub fn assess_planned(
    ctx: &Context,
) -> Result<(ModeResult, std::result::Result<DirectPlan, String>)> {
    let case = weather_case(ctx)?;
    let level1 = level1(ctx, &case)?;
    let (level2, data) = level2::level2_with_data(ctx, &case)?;
    let plan = direct::plan(ctx, &case, &level1, &level2, data.as_ref())?;
    Ok((
        ModeResult {
            mode: FailureMode::DeadShip,
            level1,
            level2,
            direct: None,
        },
        plan,
    ))
}

fn l1_sources(l: LevelResult) -> LevelResult {
    l.source("MSC.1/Circ.1627 2.2.1 (application; read in the Circular's text as imorules.com gives it)")
        .source("MSC.1/Circ.1627 2.2.2: the weather criterion of the 2008 IS Code, Part A 2.3, with the Circular's steepness table (as recalled)")
        .source("[IS 2.3]: lw1, lw2 = 1.5·lw1, θ0, θ1 = 109·k·X1·X2·√(r·s), areas a and b, θ2 = min(θf, 50°, θc), θ0 ≤ min(16°, 0.8·deck-edge angle); tables 2.3.4-1 to -3")
        .source("MSC.1/Circ.1200 table 4.5.1: s(T) beyond 20 s ([C1200])")
        .unverified(S_TABLE_UNVERIFIED)
}

/// One level (for the limiting KG curves).
pub fn assess_level(ctx: &Context, level: Level) -> Result<LevelResult> {
    let case = weather_case(ctx)?;
    match level {
        Level::One => level1(ctx, &case),
        Level::Two => level2::level2(ctx, &case),
    }
}

/// Level 1: the weather criterion with the Circular's s.
pub fn level1(
    ctx: &Context,
    case: &std::result::Result<WeatherCase, String>,
) -> Result<LevelResult> {
    let na = |reason: String| {
        l1_sources(LevelResult::not_assessed(
            Level::One,
            L1_INDEX,
            1.0,
            Sense::AtLeast,
            reason,
        ))
    };
    let c = match case {
        Err(r) => return Ok(na(r.clone())),
        Ok(c) => c,
    };
    if ctx.file.weather.is_none() {
        return Ok(na(
            "the ship file has no [weather] table (the bilge, which sets k)".into(),
        ));
    }
    let code = &c.page.code;
    let period = code.roll_period_s;
    let s = interpolate(S_TABLE, period);
    let theta1 = theta1_formula_deg(code.k, code.x1, code.x2, code.r, s);
    let exact = c.exact(ctx);
    let rep = weather_criterion_exact(&c.page.inputs, Some(theta1), &exact)?;
    let (index, ratio, theta_ratio) = level1_index(&rep);
    let mut l = LevelResult::assessed(Level::One, L1_INDEX, index, 1.0, Sense::AtLeast);
    if !rep.reasons.is_empty() {
        l.reason = Some(rep.reasons.join("; "));
    }
    let rows: Vec<(&str, Option<f64>, &str, &str)> = vec![
        (
            "lw1",
            Some(rep.lw1_m),
            "m",
            "steady wind heeling lever P·A·Z/(1000·g·Δ)",
        ),
        ("lw2", Some(rep.lw2_m), "m", "gust lever 1.5·lw1"),
        (
            "T",
            Some(period),
            "s",
            "the IS Code's roll period 2·C·B/√GM",
        ),
        (
            "s",
            Some(s),
            "",
            "wave steepness, the Circular's table at T",
        ),
        (
            "s_IS",
            Some(code.s),
            "",
            "wave steepness, the IS Code's table 2.3.4-4 at T (for comparison)",
        ),
        ("r", Some(code.r), "", "0.73 + 0.6·OG/d, OG = KG − d"),
        ("X1", Some(code.x1), "", "table 2.3.4-1 at B/d"),
        ("X2", Some(code.x2), "", "table 2.3.4-2 at C_B"),
        (
            "k",
            Some(code.k),
            "",
            "bilge factor (table 2.3.4-3 for keels)",
        ),
        (
            "θ1",
            Some(theta1),
            "deg",
            "109·k·X1·X2·√(r·s) with the Circular's s",
        ),
        (
            "θ1_IS",
            Some(code.theta1_formula_deg),
            "deg",
            "the same with the IS Code's s",
        ),
        (
            "θ0",
            rep.theta0_deg,
            "deg",
            "first intercept of lw1 with GZ (absent: lw1 never meets it)",
        ),
        (
            "θ0,lim",
            Some(rep.theta0_limit_deg),
            "deg",
            "min(16°, 0.8·deck-edge immersion angle)",
        ),
        (
            "θ0 − θ1",
            rep.roll_start_deg,
            "deg",
            "where the roll to windward starts",
        ),
        ("θ2", rep.theta2_deg, "deg", "min(θf, 50°, θc)"),
        ("a", rep.area_a_mrad, "m·rad", "area a"),
        ("b", rep.area_b_mrad, "m·rad", "area b"),
        (
            "b/a",
            Some(ratio),
            "",
            "area ratio (capped at 1000; 0 when an area does not exist)",
        ),
        (
            "θ0,lim/θ0",
            Some(theta_ratio),
            "",
            "the heel limit's ratio (capped at 1000)",
        ),
        (
            "b/a (IS s)",
            Some(level1_index(code).1),
            "",
            "the booklet's IS Code 2.3 area ratio, for comparison",
        ),
        (
            "wind side",
            Some(c.page.wind_heels_to),
            "",
            "+1: the wind heels the ship to port, −1 to starboard (the worse side)",
        ),
    ];
    for (symbol, v, unit, note) in rows {
        if let Some(v) = v {
            l = l.with(Intermediate::new(symbol, v, unit, note));
        }
    }
    Ok(l1_sources(l))
}

/// (min(b/a, θ0,lim/θ0), b/a, θ0,lim/θ0) of a weather report, each part
/// capped at [`RATIO_CAP`]; a missing quantity (the wind capsizes the ship,
/// lw2 never meets GZ) gives 0.
pub fn level1_index(rep: &WeatherReport) -> (f64, f64, f64) {
    let ratio = match (rep.area_a_mrad, rep.area_b_mrad) {
        (Some(a), Some(b)) if a > 0.0 => (b / a).min(RATIO_CAP),
        (Some(_), Some(b)) if b >= 0.0 => RATIO_CAP,
        _ => 0.0,
    };
    let theta = match rep.theta0_deg {
        Some(t) if t > 0.0 => (rep.theta0_limit_deg / t).min(RATIO_CAP),
        Some(_) => RATIO_CAP,
        None => 0.0,
    };
    (ratio.min(theta), ratio, theta)
}
