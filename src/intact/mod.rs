//! The intact stability of one loading condition by the IS Code 2008: the
//! equilibrium, the GZ curve with free trim (the liquids moving), θf and
//! the deck-immersion angle, the criteria of Part A 2.2 and 2.3 (the
//! weather criterion's page and areas), KN cross curves with free trim at
//! the condition's LCG, and the limiting KG curve. The booklet
//! ([`crate::booklet`]) puts these pages together; the second-generation
//! criteria ([`crate::sgisc`]) take the weather criterion from here.
//!
//! Free surfaces are taken two ways, both reported:
//! - exactly: every liquid moves with the waterplane at every heel and trim
//!   ([`capsize_hydro::tank`]), the "actual moment of fluid transfer for each
//!   angle of heel" that the Code (Part B, 3.1) allows; the verdicts use it;
//! - conventionally: G raised by ΣFSM/Δ, FSM = ρ_f·μ·i_t, the liquids frozen.

use crate::error::{CapsizeError, Result};
use crate::loading::LoadingCondition;
use crate::ship::Ship;
use crate::ship_file::ShipFile;
use crate::weather::{SimulatedRoll, theta1_simulated_code_wave};
use capsize_hydro::criteria::{Criterion, imo_general_from};
use capsize_hydro::exact::{ExactCurve, StabilityRange, stability_range};
use capsize_hydro::math::Vec3;
use capsize_hydro::openings::{Flooding, Opening, least_height};
use capsize_hydro::weather::{WeatherInputs, WeatherReport, weather_criterion_exact};
use capsize_hydro::wind::{Wind, WindLevers};
use capsize_hydro::{Axis, BalanceStart, Equilibrium, FreeTrimCurve, Hull, Loading, Orientation};
use capsize_roll::numerics::{brent_minimise, illinois};
use rayon::prelude::*;
use serde::Serialize;
use std::path::Path;

mod curve;
mod draughts;
mod judge;
mod kn;
mod limiting_kg;
mod weather_areas;
mod weather_page;

pub(crate) use curve::Geometry;
use curve::*;
pub use curve::{FreeTrimGz, HEEL_TOL_DEG};
pub use draughts::{Draughts, MarkDraught, draughts};
pub(crate) use judge::judge;
use kn::*;
pub use limiting_kg::{KG_TOL_M, LimitingKg, LimitingKgPoint, limiting_kg};
pub use weather_areas::{WeatherAreas, weather_areas};
use weather_page::*;

pub use crate::spec::booklet::{BookletOptions, WeatherSection};

/// KN cross curves with free trim.
#[derive(Debug, Clone, Serialize)]
pub struct KnTable {
    /// The heels (deg).
    pub heels_deg: Vec<f64>,
    /// The displacements (t).
    pub displacements_t: Vec<f64>,
    /// KN (m), one row per displacement; none where the hull does not
    /// balance.
    pub kn_m: Vec<Vec<Option<f64>>>,
}

/// The free-trim GZ curve of a loading, with the values the plots need.
#[derive(Debug, Clone, Serialize)]
pub struct GzLine {
    /// Heels (deg).
    pub heels_deg: Vec<f64>,
    /// GZ (m), none where the hull does not balance.
    pub gz_m: Vec<Option<f64>>,
    /// The freeboard at each heel (m): the least height of the deck edge
    /// above the heeled waterplane, normal to it, negative where the deck
    /// edge is under water; none where the hull does not balance.
    pub freeboard_m: Vec<Option<f64>>,
    /// The curve as computed.
    pub curve: FreeTrimCurve,
}

impl GzLine {
    /// The line of `curve` (of `load` about `o`) with the freeboard of
    /// `deck_edge` at every heel ([`Hull::freeboards_on_curve`]).
    fn of(
        curve: FreeTrimCurve,
        hull: &Hull,
        load: &Loading,
        o: &Orientation,
        deck_edge: &[Vec3],
    ) -> Result<Self> {
        Ok(Self {
            heels_deg: curve.points.iter().map(|p| p.heel_deg).collect(),
            gz_m: curve.points.iter().map(|p| p.gz_m).collect(),
            freeboard_m: hull.freeboards_on_curve(load, o, &curve, deck_edge)?,
            curve,
        })
    }

    /// The balanced run from 0 (heels and GZ), as the criteria judge it.
    pub fn balanced_run(&self) -> (Vec<f64>, Vec<f64>) {
        self.heels_deg
            .iter()
            .zip(&self.gz_m)
            .map_while(|(h, g)| g.map(|g| (*h, g)))
            .unzip()
    }
}

/// The weather criterion of a condition, by the Code's θ1 and, with roll
/// particulars, by the simulated one.
#[derive(Debug, Clone, Serialize)]
pub struct WeatherPage {
    /// The wind levers.
    pub wind: WindLevers,
    /// What the criterion was judged on.
    pub inputs: WeatherInputs,
    /// With the Code's θ1 (the verdict), the wind heeling the ship to the
    /// worse side.
    pub code: WeatherReport,
    /// The side the governing wind heels the ship to: +1 to port (the wind
    /// from starboard), −1 to starboard. A ship with a list is assessed
    /// with the wind from either side (its list to leeward, and to
    /// windward) and the worse governs; an upright ship to port.
    pub wind_heels_to: f64,
    /// The criterion with the wind from the other side, for a ship with a
    /// list.
    pub other_side: Option<WeatherReport>,
    /// The simulated roll, when the ship has roll particulars.
    pub simulated_roll: Option<SimulatedRoll>,
    /// The criterion with the simulated θ1, for comparison.
    pub simulated: Option<WeatherReport>,
}

/// What a condition's page holds when it could be computed.
#[derive(Debug, Clone, Serialize)]
pub struct JudgedPage {
    /// The free-floating equilibrium (liquids moving).
    pub equilibrium: Equilibrium,
    /// The upright waterplane's trim (deg): the curves' initial trim.
    pub upright_trim_deg: f64,
    /// GM_T upright with the liquids moving (m): GM_solid − η·T·η.
    pub gm_m: f64,
    /// GM_T upright by the conventional correction (m): BM_T − (G_fluid −
    /// B)·n at the upright waterplane, G raised to KG_fluid, the liquids
    /// frozen; KM − KG_fluid at level trim.
    pub gm_conventional_m: f64,
    /// The draughts at the equilibrium: at the perpendiculars, midships and
    /// the marks, and the trim in metres; none when the ship lies on her
    /// beam ends.
    pub draughts: Option<Draughts>,
    /// The least freeboard to the deck edge at the equilibrium (m),
    /// negative when the deck edge is under water.
    pub freeboard_m: Option<f64>,
    /// The heel of equilibrium on the free-trim GZ curve (deg, positive to
    /// port): the list (G off the centreline) or the angle of loll
    /// (GM ≤ 0), the root of GZ refined on the exact curve; 0 upright;
    /// none when the ship finds no stable heel within the curve (it
    /// capsizes).
    pub list_deg: Option<f64>,
    /// The angle of loll (deg, positive to port) when GM_T ≤ 0 and the
    /// ship finds a stable heel within the curve.
    pub angle_of_loll_deg: Option<f64>,
    /// The side the criteria are judged on: +1 to port, −1 to starboard
    /// (the side of the list or loll; port when upright).
    pub judged_side: f64,
    /// The GZ curve with the liquids moving (free trim), heels 0 to the
    /// last heel (to port).
    pub gz: GzLine,
    /// The same over negative heels (to starboard), from the last heel to
    /// 0, computed (not mirrored) when the ship lists or lolls.
    pub gz_starboard: Option<GzLine>,
    /// The GZ curve with G at KG_fluid and the liquids frozen (free trim).
    pub gz_conventional: GzLine,
    /// θf, the flooding angle, and the opening that sets it, on the judged
    /// side (the angle's magnitude).
    pub flooding: Option<Flooding>,
    /// The deck-edge immersion angle on the judged side (deg, magnitude);
    /// 0 when the deck edge is under water at the upright.
    pub deck_immersion_deg: Option<f64>,
    /// GZ_max and the angle of vanishing stability on the judged side from
    /// the equilibrium heel, refined on the exact curve (angles as
    /// magnitudes on that side); none when GZ is nowhere positive there.
    pub stability: Option<StabilityRange>,
    /// IS Code Part A 2.2 on the exact curve (the verdict), on the judged
    /// side from the equilibrium heel.
    pub criteria: Vec<Criterion>,
    /// IS Code Part A 2.2 on the conventional curve (to port, from its own
    /// equilibrium heel when the list is to port, else from 0).
    pub criteria_conventional: Vec<Criterion>,
    /// IS Code Part A 2.3, when the ship has a `[wind]` and a `[weather]`
    /// and it could be assessed.
    pub weather: Option<WeatherPage>,
    /// KN cross curves with free trim at this condition's LCG.
    pub kn: KnTable,
}

/// `n` displacements from 0.7 of the lightest condition's to 1.1 of the
/// heaviest's (at most 0.98 of the hull's whole volume): the KN table's and
/// the limiting curves' default.
pub fn displacement_span(
    conditions: &[LoadingCondition],
    hull: &Hull,
    rho: f64,
    n: usize,
) -> Vec<f64> {
    let lo = conditions
        .iter()
        .map(|c| c.displacement_t)
        .fold(f64::INFINITY, f64::min);
    let hi = conditions
        .iter()
        .map(|c| c.displacement_t)
        .fold(0.0, f64::max);
    let cap = 0.98 * rho * hull.volume();
    let (a, b) = (0.7 * lo, (1.1 * hi).min(cap));
    let last = (n.max(2) - 1) as f64;
    (0..n.max(2))
        .map(|k| a + (b - a) * k as f64 / last)
        .collect()
}

pub(crate) fn default_kn_masses(
    conditions: &[LoadingCondition],
    hull: &Hull,
    rho: f64,
) -> Vec<f64> {
    displacement_span(conditions, hull, rho, 7)
}

/// A file's conditions ready to be judged: the file-level checks done once
/// (the booklet options, the hull, the openings, the windage, at least one
/// condition), each condition's loading, the KN table's displacements and
/// the pages' geometry.
pub struct Judging {
    /// The booklet options (defaults when the file has none).
    pub opts: BookletOptions,
    /// The hull.
    pub hull: Hull,
    /// The file's loading conditions.
    pub conditions: Vec<LoadingCondition>,
    /// Their loadings (liquids moving), in the same order.
    pub loads: Vec<Loading>,
    /// The KN table's displacements (t).
    pub kn_masses: Vec<f64>,
    pub(crate) geometry: Geometry,
}

impl Judging {
    /// The conditions of the ship in `file` (files relative to `base`),
    /// after the file-level checks; an error there is returned.
    pub fn of(file: &ShipFile, base: &Path) -> Result<Self> {
        let opts = file.booklet.clone().unwrap_or_default();
        opts.check()?;
        let hull = file.hull(base)?;
        capsize_hydro::openings::check_openings(&hull, &file.openings)?;
        if let Some(w) = &file.wind {
            w.profile.validate()?;
        }
        let conditions = file.conditions(&hull, base)?;
        if conditions.is_empty() {
            return Err(CapsizeError::InvalidParameter {
                name: "ship file",
                reason: "a booklet needs [[conditions]] (with a [lightship])".into(),
            });
        }
        let loads = conditions
            .iter()
            .map(|c| c.loading(&hull, file.hull.rho))
            .collect::<Result<Vec<_>>>()?;
        let kn_masses = match &opts.kn_displacements_t {
            Some(d) => d.clone(),
            None => default_kn_masses(&conditions, &hull, file.hull.rho),
        };
        let geometry = Geometry {
            deck_edge: file.deck_edge(&hull)?,
            openings: file.openings.iter().map(Opening::point).collect(),
        };
        Ok(Self {
            opts,
            hull,
            conditions,
            loads,
            kn_masses,
            geometry,
        })
    }

    /// Condition `k`'s judged page with its failures and notes (an error
    /// when it cannot be judged, or when there is no condition `k`).
    pub fn judge(
        &self,
        file: &ShipFile,
        k: usize,
    ) -> Result<(JudgedPage, Vec<String>, Vec<String>)> {
        let (Some(c), Some(load)) = (self.conditions.get(k), self.loads.get(k)) else {
            return Err(CapsizeError::InvalidParameter {
                name: "condition",
                reason: format!("no condition {k} of {}", self.conditions.len()),
            });
        };
        judge(
            file,
            &self.hull,
            &self.geometry,
            c,
            load,
            &self.opts,
            &self.kn_masses,
        )
    }
}
