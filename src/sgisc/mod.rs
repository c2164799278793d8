//! The second-generation intact stability criteria (SGISC): the IMO's
//! Interim Guidelines, MSC.1/Circ.1627 (2020), with the explanatory notes
//! of a later circular. Five failure modes, each at two levels of
//! increasing physics:
//!
//! - [`dead_ship`]: the dead ship condition;
//! - [`acceleration`]: excessive acceleration;
//! - [`pure_loss`]: pure loss of stability on a wave crest;
//! - [`parametric_roll`]: parametric roll;
//! - [`surf_riding`]: surf-riding and broaching.
//!
//! Each level gives its index, its standard and its margin with every
//! intermediate ([`LevelResult`]). A ship that passes Level 1 of a mode is
//! not vulnerable to it and Level 1 decides; one that fails Level 1 is
//! judged by Level 2 ([`ModeResult::deciding`]).
//!
//! **Sources.** The Circular's own text could not be read while this was
//! written. Each formula and number names its source in the code and in
//! [`LevelResult::sources`]; what could not be checked against the
//! Circular's text is listed, in words, in [`LevelResult::unverified`], and
//! every output repeats those lines.

pub mod acceleration;
pub mod dead_ship;
/// The `[sgisc]` and `[bilge_keels]` inputs (the schema lives in [`crate::spec::sgisc`]).
pub use crate::spec::sgisc as inputs;
pub mod limiting;
pub mod parametric_roll;
pub mod pure_loss;
pub mod report;
pub mod roll_spectrum;
pub mod surf_riding;
pub mod wave_cases;

pub use crate::particulars::{Particulars, particulars};
pub use inputs::{BilgeKeels, Propeller, SgiscSection};
pub use limiting::{LimitingCurve, LimitingPoint, SgiscLimiting};
pub use report::{SgiscReport, sgisc, sgisc_with};

use crate::error::Result;
use crate::seas::ScatterTable;
use crate::ship::Ship;
use crate::ship_file::ShipFile;
use capsize_hydro::Hull;
use serde::Serialize;
use std::path::Path;
use std::sync::OnceLock;

/// Standard gravity g (m/s²).
pub const G: f64 = capsize_hydro::G;

/// One knot in m/s.
pub use crate::spec::waves::KNOT_MS as KNOT_M_S;

/// A failure mode of the second-generation criteria.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FailureMode {
    /// Dead ship condition: beam seas and wind, no propulsion.
    DeadShip,
    /// Excessive acceleration at a crew location.
    ExcessiveAcceleration,
    /// Pure loss of stability on a wave crest.
    PureLoss,
    /// Parametric roll.
    ParametricRoll,
    /// Surf-riding and broaching.
    SurfRiding,
}

impl FailureMode {
    /// Every mode, in the Circular's order of presentation here.
    pub const ALL: [FailureMode; 5] = [
        FailureMode::DeadShip,
        FailureMode::ExcessiveAcceleration,
        FailureMode::PureLoss,
        FailureMode::ParametricRoll,
        FailureMode::SurfRiding,
    ];

    /// The mode's name in words.
    pub fn name(self) -> &'static str {
        match self {
            FailureMode::DeadShip => "dead ship condition",
            FailureMode::ExcessiveAcceleration => "excessive acceleration",
            FailureMode::PureLoss => "pure loss of stability",
            FailureMode::ParametricRoll => "parametric roll",
            FailureMode::SurfRiding => "surf-riding/broaching",
        }
    }
}

/// A level of assessment.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
pub enum Level {
    /// Level 1: simple, conservative.
    #[serde(rename = "1")]
    One,
    /// Level 2: more physics, less conservative.
    #[serde(rename = "2")]
    Two,
}

/// The verdict of one level.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// Not vulnerable at this level.
    Pass,
    /// Vulnerable at this level (judge at the next level).
    Fail,
    /// Could not be assessed (an input missing, or the mode does not apply
    /// computably); never counted as a pass.
    NotAssessed,
}

impl Verdict {
    /// "PASS", "FAIL" or "NOT ASSESSED".
    pub fn word(self) -> &'static str {
        match self {
            Verdict::Pass => "PASS",
            Verdict::Fail => "FAIL",
            Verdict::NotAssessed => "NOT ASSESSED",
        }
    }
}

/// How a level's index is compared with its standard.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Sense {
    /// Pass when index ≤ standard (a probability, a ratio); margin =
    /// standard − index.
    AtMost,
    /// Pass when index ≥ standard (a GM, an area ratio); margin = index −
    /// standard.
    AtLeast,
}

/// One intermediate quantity of a level, for the report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Intermediate {
    /// Its symbol as in the Circular or the papers (GM_min, ΔGM1, φ_v, C1…).
    pub symbol: String,
    /// Its value.
    pub value: f64,
    /// Its unit ("m", "deg", "s", "" for none).
    pub unit: String,
    /// What it is, in words.
    pub note: String,
}

impl Intermediate {
    /// An intermediate `symbol = value unit` described by `note`.
    pub fn new(symbol: &str, value: f64, unit: &str, note: &str) -> Self {
        Self {
            symbol: symbol.into(),
            value,
            unit: unit.into(),
            note: note.into(),
        }
    }
}

/// One level of one mode: its index against its standard.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LevelResult {
    /// The level.
    pub level: Level,
    /// The verdict.
    pub verdict: Verdict,
    /// The index (the level's criterion value), when assessed.
    pub index: Option<f64>,
    /// The index's symbol and unit, e.g. "GM_min (m)", "C".
    pub index_name: String,
    /// The standard it is compared with.
    pub standard: f64,
    /// How index and standard compare.
    pub sense: Sense,
    /// The margin, positive when the level passes (see [`Sense`]).
    pub margin: Option<f64>,
    /// Every intermediate, in the order computed.
    pub intermediates: Vec<Intermediate>,
    /// Why the level could not be assessed, or the verdict's reason, in
    /// words.
    pub reason: Option<String>,
    /// The source of each formula and number used ("MSC.1/Circ.1627
    /// 2.10.2.2 as given in [PG20]", "[KMI] eq. 9", …).
    pub sources: Vec<String>,
    /// What could not be checked against the Circular's own text, one line
    /// each, repeated wherever the level is shown.
    pub unverified: Vec<String>,
}

impl LevelResult {
    /// An assessed level: the verdict from `index` against `standard` by
    /// `sense` (a non-finite index is not assessed).
    pub fn assessed(
        level: Level,
        index_name: &str,
        index: f64,
        standard: f64,
        sense: Sense,
    ) -> Self {
        let margin = match sense {
            Sense::AtMost => standard - index,
            Sense::AtLeast => index - standard,
        };
        let (verdict, index, margin, reason) = if index.is_finite() {
            let v = if margin >= 0.0 {
                Verdict::Pass
            } else {
                Verdict::Fail
            };
            (v, Some(index), Some(margin), None)
        } else {
            (
                Verdict::NotAssessed,
                None,
                None,
                Some(format!("the index {index_name} is not finite ({index})")),
            )
        };
        Self {
            level,
            verdict,
            index,
            index_name: index_name.into(),
            standard,
            sense,
            margin,
            intermediates: vec![],
            reason,
            sources: vec![],
            unverified: vec![],
        }
    }

    /// A level that could not be assessed, and why.
    pub fn not_assessed(
        level: Level,
        index_name: &str,
        standard: f64,
        sense: Sense,
        reason: impl Into<String>,
    ) -> Self {
        Self {
            level,
            verdict: Verdict::NotAssessed,
            index: None,
            index_name: index_name.into(),
            standard,
            sense,
            margin: None,
            intermediates: vec![],
            reason: Some(reason.into()),
            sources: vec![],
            unverified: vec![],
        }
    }

    /// The same with an intermediate added.
    pub fn with(mut self, i: Intermediate) -> Self {
        self.intermediates.push(i);
        self
    }

    /// The same with a source added.
    pub fn source(mut self, s: impl Into<String>) -> Self {
        self.sources.push(s.into());
        self
    }

    /// The same with a line on what could not be checked against the
    /// Circular's text.
    pub fn unverified(mut self, s: impl Into<String>) -> Self {
        self.unverified.push(s.into());
        self
    }
}

/// A direct assessment beside the levels: a simulation of the same ship
/// (Monte Carlo or split-time capsize rates for dead ship, simulated
/// amplitudes for parametric roll), and how the levels compare with it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DirectAssessment {
    /// What was simulated, in words.
    pub method: String,
    /// The directly computed counterpart of the Level 2 index.
    pub index: f64,
    /// Its symbol and unit.
    pub index_name: String,
    /// The intermediates (per sea state or speed, summed).
    pub intermediates: Vec<Intermediate>,
    /// Whether each level is conservative against it, in words.
    pub comparison: Vec<String>,
}

/// One failure mode at both levels.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModeResult {
    /// The mode.
    pub mode: FailureMode,
    /// Level 1.
    pub level1: LevelResult,
    /// Level 2.
    pub level2: LevelResult,
    /// The direct assessment, where computed.
    pub direct: Option<DirectAssessment>,
}

impl ModeResult {
    /// The level that decides: Level 1 when it passes, else Level 2 when
    /// assessed; none when neither could be assessed (the mode is not
    /// assessed).
    pub fn deciding(&self) -> Option<Level> {
        match (self.level1.verdict, self.level2.verdict) {
            (Verdict::Pass, _) => Some(Level::One),
            (_, Verdict::Pass | Verdict::Fail) => Some(Level::Two),
            (Verdict::Fail, Verdict::NotAssessed) => Some(Level::One),
            (Verdict::NotAssessed, Verdict::NotAssessed) => None,
        }
    }

    /// The mode's verdict: that of the deciding level (not assessed when
    /// none decides).
    pub fn verdict(&self) -> Verdict {
        match self.deciding() {
            Some(Level::One) => self.level1.verdict,
            Some(Level::Two) => self.level2.verdict,
            None => Verdict::NotAssessed,
        }
    }
}

/// Everything a mode's assessment needs: the ship in its condition, its
/// particulars, the `[sgisc]` inputs and the scatter table.
#[derive(Debug)]
pub struct Context<'a> {
    /// The ship file.
    pub file: &'a ShipFile,
    /// The ship file's folder.
    pub base: &'a Path,
    /// The condition's name (none for the file's `[loading]`).
    pub condition: Option<String>,
    /// The ship in the condition, with its roll particulars if given.
    pub ship: Ship,
    /// The `[sgisc]` inputs (all defaults when the table is absent).
    pub inputs: SgiscSection,
    /// The wave scatter table.
    pub scatter: ScatterTable,
    /// The particulars at the upright equilibrium.
    pub particulars: Particulars,
    /// The frequency grid with the hull's r(ω), once computed ([`Context::grid`]).
    grid: OnceLock<roll_spectrum::Grid>,
}

impl<'a> Context<'a> {
    /// The context of `condition` (none: the file's `[loading]` or first
    /// condition) of the ship in `file`.
    pub fn new(file: &'a ShipFile, base: &'a Path, condition: Option<&str>) -> Result<Self> {
        let ship = file.ship_in(base, condition)?;
        Self::with_ship(file, base, condition.map(str::to_owned), ship)
    }

    /// The context of `ship` (any loading) with the `[sgisc]` inputs of
    /// `file`; `condition` names it.
    pub fn with_ship(
        file: &'a ShipFile,
        base: &'a Path,
        condition: Option<String>,
        ship: Ship,
    ) -> Result<Self> {
        let (inputs, scatter) = inputs_of(file, base)?;
        let particulars = particulars(&ship, &inputs)?;
        Ok(Self {
            file,
            base,
            condition,
            ship,
            inputs,
            scatter,
            particulars,
            grid: OnceLock::new(),
        })
    }

    /// The frequency grid of the roll spectra with the hull's effective wave
    /// slope coefficient r(ω) at the upright equilibrium
    /// ([`roll_spectrum::Grid::of_ship`]: a Froude–Krylov integration over
    /// the wetted mesh per frequency node), computed once per context: dead
    /// ship's Level 2 and excessive acceleration's share it.
    pub fn grid(&self) -> Result<&roll_spectrum::Grid> {
        if let Some(g) = self.grid.get() {
            return Ok(g);
        }
        let g = roll_spectrum::Grid::of_ship(self)?;
        Ok(self.grid.get_or_init(|| g))
    }

    /// The hull.
    pub fn hull(&self) -> &Hull {
        self.ship.hull()
    }
}

impl SgiscSection {
    /// The levels of the limiting KG curves (`limiting_levels`, default
    /// [1]), each 1 or 2, once.
    pub fn levels_of_limiting(&self) -> Result<Vec<Level>> {
        let given = self.limiting_levels.clone().unwrap_or_else(|| vec![1]);
        let mut out = vec![];
        for l in given {
            let level = match l {
                1 => Level::One,
                2 => Level::Two,
                _ => {
                    return Err(crate::spec::sgisc::bad(format!(
                        "limiting_levels holds 1 and 2, got {l}"
                    )));
                }
            };
            if !out.contains(&level) {
                out.push(level);
            }
        }
        if out.is_empty() {
            return Err(crate::spec::sgisc::bad(
                "limiting_levels is empty (set limiting_kg = false instead)".into(),
            ));
        }
        out.sort();
        Ok(out)
    }
}

/// The checked `[sgisc]` inputs of `file` (defaults when absent), its
/// `[bilge_keels]` checked, and the scatter table they name (relative to
/// `base`; the bundled Rec. 34 table by default).
pub fn inputs_of(file: &ShipFile, base: &Path) -> Result<(SgiscSection, ScatterTable)> {
    let inputs = file.sgisc.clone().unwrap_or_default();
    inputs.check()?;
    if let Some(k) = &file.bilge_keels {
        k.check()?;
    }
    let scatter = match &inputs.scatter {
        Some(p) => ScatterTable::read(&crate::spec::hull::resolve_path(p, base))?,
        None => ScatterTable::rec34(),
    };
    Ok((inputs, scatter))
}

/// The second-generation assessment of one condition.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SgiscPage {
    /// The condition's name (the ship's name for a file's `[loading]`).
    pub condition: String,
    /// The particulars used.
    pub particulars: Particulars,
    /// The scatter table's name.
    pub scatter: String,
    /// The scatter table's caveat, if any.
    pub scatter_caveat: Option<String>,
    /// The five modes, in [`FailureMode::ALL`]'s order.
    pub modes: Vec<ModeResult>,
}

impl SgiscPage {
    /// Whether every mode's deciding level passes (false when any is not
    /// assessed).
    pub fn pass(&self) -> bool {
        self.modes.iter().all(|m| m.verdict() == Verdict::Pass)
    }

    /// The condition's verdict: FAIL when any mode fails, else NOT ASSESSED
    /// when any mode could not be assessed, else PASS.
    pub fn verdict(&self) -> Verdict {
        let v: Vec<Verdict> = self.modes.iter().map(ModeResult::verdict).collect();
        if v.contains(&Verdict::Fail) {
            Verdict::Fail
        } else if v.contains(&Verdict::NotAssessed) {
            Verdict::NotAssessed
        } else {
            Verdict::Pass
        }
    }
}

/// One mode at both levels.
pub fn assess_mode(ctx: &Context, mode: FailureMode) -> Result<ModeResult> {
    match mode {
        FailureMode::DeadShip => dead_ship::assess(ctx),
        FailureMode::ExcessiveAcceleration => acceleration::assess(ctx),
        FailureMode::PureLoss => pure_loss::assess(ctx),
        FailureMode::ParametricRoll => parametric_roll::assess(ctx),
        FailureMode::SurfRiding => surf_riding::assess(ctx),
    }
}

/// One level of one mode, without a direct assessment (the limiting KG
/// curves' evaluation).
pub fn assess_level(ctx: &Context, mode: FailureMode, level: Level) -> Result<LevelResult> {
    match mode {
        FailureMode::DeadShip => dead_ship::assess_level(ctx, level),
        FailureMode::ExcessiveAcceleration => acceleration::assess_level(ctx, level),
        FailureMode::PureLoss => pure_loss::assess_level(ctx, level),
        FailureMode::ParametricRoll => parametric_roll::assess_level(ctx, level),
        FailureMode::SurfRiding => surf_riding::assess_level(ctx, level),
    }
}

/// Every mode at both levels for one condition, with the direct
/// assessments.
pub fn assess(ctx: &Context) -> Result<SgiscPage> {
    let (mut page, plan) = assess_planned(ctx)?;
    if let Some(p) = plan {
        dead_ship::direct::fill(&mut page, &p, &dead_ship::direct::run_cells(&p)?)?;
    }
    Ok(page)
}

/// [`assess`] with dead ship's direct assessment still to run: the page
/// (its `direct` none) and the plan, if any ([`dead_ship::direct`]: its
/// cells are run apart, e.g. on Dask, then [`dead_ship::direct::fill`]).
pub fn assess_planned(ctx: &Context) -> Result<(SgiscPage, Option<dead_ship::DirectPlan>)> {
    let (mut page, plan) = levels_planned(ctx)?;
    if let Some(m) = page
        .modes
        .iter_mut()
        .find(|m| m.mode == FailureMode::ParametricRoll)
    {
        m.direct = parametric_roll::direct_assessment(ctx, &m.level1, &m.level2)?;
    }
    Ok((page, plan))
}

/// Every mode at both levels for one condition, without any direct
/// assessment (the "all five modes at both levels"; `benches/sgisc.rs`
/// times it).
pub fn assess_levels(ctx: &Context) -> Result<SgiscPage> {
    Ok(levels_planned(ctx)?.0)
}

/// Both levels of every mode (no direct assessment) and dead ship's direct
/// plan, if any.
fn levels_planned(ctx: &Context) -> Result<(SgiscPage, Option<dead_ship::DirectPlan>)> {
    let mut plan = None;
    let modes = FailureMode::ALL
        .iter()
        .map(|&m| match m {
            FailureMode::DeadShip => {
                let (r, p) = dead_ship::assess_planned(ctx)?;
                plan = p.ok();
                Ok(r)
            }
            FailureMode::ParametricRoll => {
                let (level1, level2) = parametric_roll::assess_levels(ctx)?;
                Ok(ModeResult {
                    mode: m,
                    level1,
                    level2,
                    direct: None,
                })
            }
            _ => assess_mode(ctx, m),
        })
        .collect::<Result<Vec<_>>>()?;
    let page = SgiscPage {
        condition: ctx
            .condition
            .clone()
            .unwrap_or_else(|| ctx.file.name.clone()),
        particulars: ctx.particulars.clone(),
        scatter: ctx.scatter.name.clone(),
        scatter_caveat: ctx.scatter.caveat.clone(),
        modes,
    };
    Ok((page, plan))
}
