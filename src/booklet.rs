//! The stability booklet of a ship: for each loading condition, the
//! equilibrium and hydrostatics, the GZ curve with free trim (the liquids
//! moving), θf and the deck-immersion angle, the IS Code 2008 criteria of
//! Part A 2.2 and 2.3, and KN cross curves with free trim at the
//! condition's LCG.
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
use capsize_hydro::weather::{Bilge, WeatherInputs, WeatherReport, weather_criterion_exact};
use capsize_hydro::wind::{Wind, WindLevers};
use capsize_hydro::{Axis, Equilibrium, FreeTrimCurve, Hull, Loading, Orientation};
use capsize_roll::numerics::{golden_section, illinois};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// What the booklet computes (`[booklet]` in the ship file).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BookletOptions {
    /// The reference axis of the free-trim GZ curves: x' by default, the
    /// vertical frame station ("engineering" trimming), which stays regular
    /// to 90° where the y axis' trim grows without bound.
    #[serde(default = "axis_x")]
    pub axis: Axis,
    /// The last heel of the GZ curves (deg).
    #[serde(default = "ninety")]
    pub max_heel_deg: f64,
    /// The heel step of the GZ curves (deg).
    #[serde(default = "one")]
    pub heel_step_deg: f64,
    /// The heels of the KN cross curves (deg).
    #[serde(default = "kn_heels")]
    pub kn_heels_deg: Vec<f64>,
    /// The displacements of the KN cross curves (t); by default seven from
    /// 0.7 of the lightest condition to 1.1 of the heaviest.
    #[serde(default)]
    pub kn_displacements_t: Option<Vec<f64>>,
}

fn axis_x() -> Axis {
    Axis::X
}
fn ninety() -> f64 {
    90.0
}
fn one() -> f64 {
    1.0
}
fn kn_heels() -> Vec<f64> {
    (1..=9).map(|k| f64::from(k) * 10.0).collect()
}

impl Default for BookletOptions {
    fn default() -> Self {
        Self {
            axis: axis_x(),
            max_heel_deg: ninety(),
            heel_step_deg: one(),
            kn_heels_deg: kn_heels(),
            kn_displacements_t: None,
        }
    }
}

impl BookletOptions {
    fn check(&self) -> Result<()> {
        let bad = |reason: String| CapsizeError::InvalidParameter {
            name: "booklet",
            reason,
        };
        if !(self.max_heel_deg.is_finite() && self.max_heel_deg > 0.0 && self.max_heel_deg <= 180.0)
        {
            return Err(bad(format!(
                "max_heel_deg must be in (0, 180], got {}",
                self.max_heel_deg
            )));
        }
        if !(self.heel_step_deg.is_finite()
            && self.heel_step_deg >= 0.05
            && self.heel_step_deg <= self.max_heel_deg)
        {
            return Err(bad(format!(
                "heel_step_deg must be in [0.05, max_heel_deg], got {}",
                self.heel_step_deg
            )));
        }
        capsize_hydro::gz::check_heels(&self.kn_heels_deg)?;
        if let Some(d) = &self.kn_displacements_t
            && (d.is_empty() || d.iter().any(|v| !(v.is_finite() && *v > 0.0)))
        {
            return Err(bad("kn_displacements_t must be positive masses (t)".into()));
        }
        Ok(())
    }

    /// The heels of the GZ curves: 0 to the last heel by the step.
    pub fn heels(&self) -> Vec<f64> {
        let n = (self.max_heel_deg / self.heel_step_deg).floor() as usize;
        let mut h: Vec<f64> = (0..=n).map(|k| k as f64 * self.heel_step_deg).collect();
        if self.max_heel_deg - h[n] > 1e-9 {
            h.push(self.max_heel_deg);
        }
        h
    }
}

/// The weather criterion's particulars of the ship (`[weather]`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WeatherSection {
    /// The bilge, which sets k.
    pub bilge: Bilge,
}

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
    /// The curve as computed.
    pub curve: FreeTrimCurve,
}

impl GzLine {
    fn of(curve: FreeTrimCurve) -> Self {
        Self {
            heels_deg: curve.points.iter().map(|p| p.heel_deg).collect(),
            gz_m: curve.points.iter().map(|p| p.gz_m).collect(),
            curve,
        }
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

/// One loading condition's page of the booklet. A condition that cannot be
/// judged (no equilibrium, a solver failure) still has its page: the
/// loading, `judged` absent, FAIL, and the reason in `failures`.
#[derive(Debug, Clone, Serialize)]
pub struct ConditionPage {
    /// The condition: items, tanks, Δ, G, FSM, KG_fluid.
    pub condition: LoadingCondition,
    /// What was computed (its fields sit beside `condition` in the JSON);
    /// absent when the condition could not be judged.
    #[serde(flatten)]
    pub judged: Option<JudgedPage>,
    /// Whether every criterion judged passes (false when any is not
    /// assessed).
    pub pass: bool,
    /// Why the condition fails or could not be judged, in words: GM ≤ 0 and
    /// the angle of loll, the deck edge under water and the freeboard, a
    /// criterion not met or not assessed.
    pub failures: Vec<String>,
    /// Notes on what was or could not be judged.
    pub notes: Vec<String>,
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
    /// GM_T upright by the conventional correction, KM − KG_fluid (m).
    pub gm_conventional_m: f64,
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

/// A ship's stability booklet.
#[derive(Debug, Clone, Serialize)]
pub struct Booklet {
    /// The ship's name.
    pub name: String,
    /// The hull's source.
    pub hull_source: String,
    /// The hull's triangles.
    pub triangles: usize,
    /// Water density ρ (t/m³).
    pub rho: f64,
    /// The options.
    pub options: BookletOptions,
    /// The openings.
    pub openings: Vec<Opening>,
    /// One page per loading condition, every condition given.
    pub pages: Vec<ConditionPage>,
}

impl Booklet {
    /// Whether every condition passes.
    pub fn all_pass(&self) -> bool {
        self.pages.iter().all(|p| p.pass)
    }
}

/// The booklet of the ship in `file` (files relative to `base`).
///
/// Each condition is computed on its own: a condition that cannot be judged
/// gets a FAIL page saying why, and the others are unaffected. The file
/// itself (hull, tanks, openings, wind, a loading heavier than the hull can
/// float) is checked first, and an error there is returned.
pub fn booklet(file: &ShipFile, base: &Path) -> Result<Booklet> {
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
        deck_edge: hull.deck_edge(),
        openings: file.openings.iter().map(Opening::point).collect(),
    };
    let pages = conditions
        .into_par_iter()
        .zip(loads)
        .map(
            |(c, load)| match judge(file, &hull, &geometry, &c, &load, &opts, &kn_masses) {
                Ok((judged, failures, notes)) => ConditionPage {
                    condition: c,
                    judged: Some(judged),
                    pass: failures.is_empty(),
                    failures,
                    notes,
                },
                Err(e) => ConditionPage {
                    failures: vec![format!("the condition could not be judged: {e}")],
                    condition: c,
                    judged: None,
                    pass: false,
                    notes: vec![],
                },
            },
        )
        .collect();
    Ok(Booklet {
        name: file.name.clone(),
        hull_source: file.hull.source.clone(),
        triangles: hull.triangle_count(),
        rho: file.hull.rho,
        options: opts,
        openings: file.openings.clone(),
        pages,
    })
}

/// Seven masses from 0.7 of the lightest condition to 1.1 of the heaviest,
/// kept below 0.98 of the hull's whole buoyancy.
fn default_kn_masses(conditions: &[LoadingCondition], hull: &Hull, rho: f64) -> Vec<f64> {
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
    (0..7).map(|k| a + (b - a) * f64::from(k) / 6.0).collect()
}

/// What the pages share: the deck edge and the openings' points.
struct Geometry {
    deck_edge: Vec<Vec3>,
    openings: Vec<Vec3>,
}

/// The free-trim GZ curve of a loading evaluated at any heel, seen from one
/// side: G(φ) = s·GZ(s·φ), s = ±1 (s = −1 reads heels to starboard as
/// positive; it is the same curve, computed at the negative heel). Roots by
/// the Illinois iteration and maxima by golden section of
/// [`capsize_roll::numerics`], to [`HEEL_TOL_DEG`].
pub struct FreeTrimGz<'a> {
    /// The hull.
    pub hull: &'a Hull,
    /// The loading (liquids moving).
    pub load: &'a Loading,
    /// The reference axis and initial trim.
    pub orientation: Orientation,
    /// The side s = ±1.
    pub side: f64,
}

/// The tolerance of the refined angles (deg), as θf's.
pub const HEEL_TOL_DEG: f64 = capsize_hydro::openings::HEEL_TOL_DEG;

impl ExactCurve for FreeTrimGz<'_> {
    fn gz(&self, phi: f64) -> capsize_hydro::Result<f64> {
        let heel = (self.side * phi).to_degrees();
        let c = self
            .hull
            .gz_free_trim(self.load, &[heel], &self.orientation)?;
        let p = &c.points[0];
        match (p.balanced || self.orientation.axis == Axis::Fixed, p.gz_m) {
            (true, Some(g)) => Ok(self.side * g),
            _ => Err(capsize_hydro::HydroError::Unbalanced {
                from_deg: heel,
                to_deg: heel,
            }),
        }
    }

    fn root(&self, lever: f64, a: (f64, f64), b: (f64, f64)) -> capsize_hydro::Result<f64> {
        let mut failure = None;
        let r = illinois(
            |p| match self.gz(p) {
                Ok(v) => Ok(Some((v - lever, ()))),
                Err(e) => {
                    failure = Some(e);
                    Ok(None)
                }
            },
            a,
            b,
            (),
            HEEL_TOL_DEG.to_radians(),
            200,
        );
        if let Some(e) = failure {
            return Err(e);
        }
        r.map(|r| r.best_end())
            .map_err(|e| capsize_hydro::HydroError::NoConvergence {
                method: "GZ intercept (Illinois)",
                reason: e.to_string(),
            })
    }

    fn maximum(&self, a: f64, b: f64) -> capsize_hydro::Result<(f64, f64)> {
        let failure = std::sync::Mutex::new(None);
        let f = |p: f64| -> capsize_roll::Result<f64> {
            match self.gz(p) {
                Ok(v) => Ok(-v),
                Err(e) => {
                    if let Ok(mut slot) = failure.lock() {
                        *slot = Some(e);
                    }
                    Ok(f64::INFINITY)
                }
            }
        };
        let r = golden_section(&f, a, b, 200, HEEL_TOL_DEG.to_radians());
        if let Some(e) = failure.into_inner().ok().flatten() {
            return Err(e);
        }
        r.map(|(x, v)| (x, -v))
            .map_err(|e| capsize_hydro::HydroError::NoConvergence {
                method: "GZ maximum (golden section)",
                reason: e.to_string(),
            })
    }
}

/// A curve seen from side s: heels s·h ≥ 0 in increasing order, GZ s·g,
/// over its balanced run from 0.
fn side_table(line: &GzLine, side: f64) -> (Vec<f64>, Vec<f64>) {
    if side > 0.0 {
        return line.balanced_run();
    }
    // The starboard line runs from −max to 0: walk it from 0 down.
    line.heels_deg
        .iter()
        .zip(&line.gz_m)
        .rev()
        .map_while(|(h, g)| g.map(|g| (-*h, -g)))
        .unzip()
}

/// The first root of a side's GZ (rising through zero, the stable one)
/// from 0, refined on the exact curve: the list or the angle of loll (deg,
/// ≥ 0); 0 when the curve is not negative at its start.
fn equilibrium_heel(
    h: &[f64],
    g: &[f64],
    exact: &dyn ExactCurve,
    scale: f64,
) -> Result<Option<f64>> {
    let zero = 1e-9 * scale.max(1e-3);
    if g.first().is_none_or(|g0| *g0 >= -zero) && g.get(1).is_none_or(|g1| *g1 >= 0.0) {
        return Ok(Some(0.0));
    }
    let Some(i) = (0..g.len().saturating_sub(1)).find(|&i| g[i] < 0.0 && g[i + 1] >= 0.0) else {
        return Ok(None);
    };
    if g[i + 1] == 0.0 {
        return Ok(Some(h[i + 1]));
    }
    let (a, b) = (h[i].to_radians(), h[i + 1].to_radians());
    Ok(Some(
        exact.root(0.0, (a, g[i]), (b, g[i + 1]))?.to_degrees(),
    ))
}

/// Everything on a condition's page, the failures in words and the notes.
#[allow(clippy::too_many_arguments)]
fn judge(
    file: &ShipFile,
    hull: &Hull,
    geometry: &Geometry,
    condition: &LoadingCondition,
    load: &Loading,
    opts: &BookletOptions,
    kn_masses: &[f64],
) -> Result<(JudgedPage, Vec<String>, Vec<String>)> {
    let rho = file.hull.rho;
    let mut notes = vec![];
    let mut failures = vec![];
    let equilibrium = hull.equilibrium(load, rho)?;
    let upright = hull.upright(load, rho)?;
    let gm = upright.gmt_m.ok_or(CapsizeError::InvalidParameter {
        name: "loading",
        reason: "no centre of gravity".into(),
    })?;
    let gm_conventional = upright.km_m - condition.kg_fluid_m;
    let o = Orientation {
        axis: opts.axis,
        theta0: upright.trim_deg.to_radians(),
        psi: 0.0,
    };
    let heels = opts.heels();
    let gz = GzLine::of(hull.gz_free_trim(load, &heels, &o)?);
    let g = Vec3::from(condition.g_m);
    let frozen = Loading::from_mass(
        condition.displacement_t,
        rho,
        Vec3::new(g.x, g.y, condition.kg_fluid_m),
    )?;
    let gz_conventional = GzLine::of(hull.gz_free_trim(&frozen, &heels, &o)?);
    // A list (GZ(0) ≠ 0) or an unstable upright: the curve to starboard too.
    let scale = gz.gz_m.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
    let gz0 = gz.gz_m[0].unwrap_or(0.0);
    let listed = gz0.abs() > 1e-9 * scale.max(1e-3);
    let gz_starboard = if listed || gm <= 0.0 {
        let neg: Vec<f64> = heels.iter().rev().map(|h| -h).collect();
        Some(GzLine::of(hull.gz_free_trim(load, &neg, &o)?))
    } else {
        None
    };
    // The judged side: that of the list (GZ(0) < 0 heels the ship to
    // port), port when upright or lolling either way.
    let side = if listed && gz0 > 0.0 { -1.0 } else { 1.0 };
    let exact_side = FreeTrimGz {
        hull,
        load,
        orientation: o,
        side,
    };
    let side_line = if side > 0.0 {
        &gz
    } else {
        gz_starboard.as_ref().unwrap_or(&gz)
    };
    let (sh, sg) = side_table(side_line, side);
    let list = equilibrium_heel(&sh, &sg, &exact_side, scale)?;
    let list_deg = list.map(|l| side * l);
    let angle_of_loll_deg = (gm <= 0.0).then_some(list).flatten().map(|l| side * l);
    let port = |p: f64| if p > 0.0 { "port" } else { "starboard" };
    if gm <= 0.0 {
        failures.push(match list {
            Some(l) => format!(
                "GM_T = {gm:.4} m is not positive: the upright is unstable and the ship lolls to {l:.3}° to {}",
                port(side)
            ),
            None => format!(
                "GM_T = {gm:.4} m is not positive and the ship finds no stable heel within {}°: it capsizes",
                opts.max_heel_deg
            ),
        });
    } else if listed {
        match list {
            Some(l) => notes.push(format!(
                "G lies {:.4} m off the centreline: the ship lists {l:.4}° to {}; the criteria are judged on that side from the listed equilibrium",
                condition.g_m[1],
                port(side)
            )),
            None => failures.push(format!(
                "G lies {:.4} m off the centreline and the ship finds no stable heel within {}° to {}: it capsizes",
                condition.g_m[1],
                opts.max_heel_deg,
                port(side)
            )),
        }
    }
    // θf and the deck immersion on the judged side's own waterplanes.
    let side_curve = |s: f64| -> Option<FreeTrimCurve> {
        if s > 0.0 {
            Some(gz.curve.clone())
        } else {
            gz_starboard.as_ref().map(|l| {
                let mut c = l.curve.clone();
                c.points.reverse();
                c
            })
        }
    };
    let immersion = |s: f64, points: &[Vec3]| -> Result<Option<(f64, usize)>> {
        match side_curve(s) {
            Some(c) => Ok(hull
                .immersion_on_curve(load, &o, &c, points)?
                .map(|(a, k)| (a.abs(), k))),
            None => Ok(None),
        }
    };
    let flooding_on = |s: f64| -> Result<Option<Flooding>> {
        Ok(
            immersion(s, &geometry.openings)?.map(|(angle_deg, k)| Flooding {
                angle_deg,
                opening: file.openings[k].name.clone(),
            }),
        )
    };
    let deck_on =
        |s: f64| -> Result<Option<f64>> { Ok(immersion(s, &geometry.deck_edge)?.map(|(a, _)| a)) };
    let flooding = flooding_on(side)?;
    let deck_immersion_deg = deck_on(side)?;
    let freeboard_m = least_height(&geometry.deck_edge, &equilibrium_plane(&equilibrium)?);
    if let Some(f) = freeboard_m
        && f < 0.0
    {
        failures.push(format!(
            "the deck edge is under water at equilibrium: the least freeboard is {f:.4} m"
        ));
    }
    if let Some(f) = &flooding
        && f.angle_deg == 0.0
    {
        failures.push(format!(
            "the opening \"{}\" is under water at equilibrium (θf = 0°)",
            f.opening
        ));
    }
    let theta_f = flooding.as_ref().map(|f| f.angle_deg);
    let stability = stability_range(&sh, &sg, list.unwrap_or(0.0), &exact_side)?;
    if stability.is_none() {
        failures.push(format!(
            "no positive stability: GZ is nowhere positive to {} within {}°",
            port(side),
            opts.max_heel_deg
        ));
    }
    let criteria = {
        let from = list.unwrap_or(0.0);
        if sh.len() < 2 || sh.last().is_none_or(|l| *l <= from) {
            vec![]
        } else {
            imo_general_from(&sh, &sg, gm, theta_f, from, Some(&exact_side))?
        }
    };
    let criteria_conventional = {
        let (h, z) = gz_conventional.balanced_run();
        let exact = FreeTrimGz {
            hull,
            load: &frozen,
            orientation: o,
            side: 1.0,
        };
        // From its own equilibrium heel to port when the list is to port.
        let from = if side > 0.0 {
            equilibrium_heel(&h, &z, &exact, scale)?.unwrap_or(0.0)
        } else {
            0.0
        };
        if h.len() < 2 || h.last().is_none_or(|l| *l <= from) {
            vec![]
        } else {
            imo_general_from(&h, &z, gm_conventional, theta_f, from, Some(&exact))?
        }
    };
    if criteria.is_empty() {
        failures.push("2.2 not assessed: the hull does not balance beyond the equilibrium".into());
    }
    for c in criteria.iter().filter(|c| !c.pass) {
        failures.push(match c.actual {
            Some(a) => format!(
                "2.2 {}: {a:.4} {} is below the required {} {}",
                c.name, c.unit, c.required, c.unit
            ),
            None => format!("2.2 {}: not reached on the curve", c.name),
        });
    }
    if !gz.curve.unbalanced_intervals_deg.is_empty() {
        notes.push(format!(
            "the hull does not balance about the {:?} axis over {:?} deg (fading stability); the criteria judge the balanced run from 0",
            opts.axis, gz.curve.unbalanced_intervals_deg
        ));
    }
    let weather = match (&file.wind, &file.weather) {
        (Some(wind), Some(w)) if gm > 0.0 => {
            let sides = Sides {
                port: &gz,
                starboard: gz_starboard.as_ref(),
                load,
                o,
            };
            let starboard_angles = if gz_starboard.is_some() {
                (flooding_on(-1.0)?.map(|f| f.angle_deg), deck_on(-1.0)?)
            } else {
                (None, None)
            };
            let port_angles = if side > 0.0 {
                (theta_f, deck_immersion_deg)
            } else {
                (flooding_on(1.0)?.map(|f| f.angle_deg), deck_on(1.0)?)
            };
            match weather_page(
                file,
                hull,
                condition,
                &upright,
                wind,
                w,
                &sides,
                gm,
                [port_angles, starboard_angles],
                &mut notes,
            ) {
                Ok(page) => {
                    if !page.code.pass {
                        let why = if page.code.reasons.is_empty() {
                            String::new()
                        } else {
                            format!(": {}", page.code.reasons.join("; "))
                        };
                        failures.push(format!("2.3 weather criterion not met{why}"));
                    }
                    Some(page)
                }
                Err(e) => {
                    failures.push(format!("2.3 weather criterion not assessed: {e}"));
                    None
                }
            }
        }
        (Some(_), Some(_)) => {
            failures.push(format!(
                "2.3 weather criterion not assessed: GM_T = {gm:.4} m is not positive, so the Code's roll period T = 2·C·B/√GM and its θ1 do not exist"
            ));
            None
        }
        _ => {
            notes.push(
                "no [wind] and [weather] tables: the weather criterion (2.3) is not judged".into(),
            );
            None
        }
    };
    let kn = kn_table(hull, rho, g.x, kn_masses, opts)?;
    Ok((
        JudgedPage {
            equilibrium,
            upright_trim_deg: upright.trim_deg,
            gm_m: gm,
            gm_conventional_m: gm_conventional,
            freeboard_m,
            list_deg,
            angle_of_loll_deg,
            judged_side: side,
            gz,
            gz_starboard,
            gz_conventional,
            flooding,
            deck_immersion_deg,
            stability,
            criteria,
            criteria_conventional,
            weather,
            kn,
        },
        failures,
        notes,
    ))
}

fn equilibrium_plane(eq: &Equilibrium) -> Result<capsize_hydro::Waterplane> {
    let n = Vec3::from(eq.hydrostatics.normal);
    let c = Vec3::from(eq.hydrostatics.cof_m).dot(&n);
    Ok(capsize_hydro::Waterplane::new(n, c)?)
}

/// The curve on both sides, for the weather criterion.
struct Sides<'a> {
    port: &'a GzLine,
    starboard: Option<&'a GzLine>,
    load: &'a Loading,
    o: Orientation,
}

impl Sides<'_> {
    /// The balanced curve over both sides as the wind heeling the ship to
    /// `side` sees it (that side positive): from the starboard line's
    /// balanced run through 0 to the port line's.
    fn table(&self, side: f64) -> (Vec<f64>, Vec<f64>) {
        let (mut h, mut g) = self.port.balanced_run();
        if let Some(s) = self.starboard {
            let (nh, ng): (Vec<f64>, Vec<f64>) = s
                .heels_deg
                .iter()
                .zip(&s.gz_m)
                .rev()
                .skip(1)
                .map_while(|(h, g)| g.map(|g| (*h, g)))
                .unzip();
            let mut hh: Vec<f64> = nh.into_iter().rev().collect();
            let mut gg: Vec<f64> = ng.into_iter().rev().collect();
            hh.append(&mut h);
            gg.append(&mut g);
            (h, g) = (hh, gg);
        }
        if side < 0.0 {
            h = h.into_iter().rev().map(|v| -v).collect();
            g = g.into_iter().rev().map(|v| -v).collect();
        }
        (h, g)
    }
}

/// The weather criterion with the wind heeling the ship to each side the
/// curve is known on, and the worse of the two (see [`WeatherPage`]).
#[allow(clippy::too_many_arguments)]
fn weather_page(
    file: &ShipFile,
    hull: &Hull,
    condition: &LoadingCondition,
    upright: &capsize_hydro::Hydrostatics,
    wind: &Wind,
    w: &WeatherSection,
    sides: &Sides,
    gm: f64,
    angles: [(Option<f64>, Option<f64>); 2],
    notes: &mut Vec<String>,
) -> Result<WeatherPage> {
    let n = Vec3::from(upright.normal);
    let plane = capsize_hydro::Waterplane::new(n, Vec3::from(upright.cof_m).dot(&n))?;
    let levers = wind.levers(hull, &plane, condition.displacement_t)?;
    let d = levers.mean_draught_m;
    let (b, l) = (upright.breadth_wl_m, upright.length_wl_m);
    // C_B = ∇/(L_wl·B·d) exceeds 1 when the waterline does not span the
    // immersed hull (a deck edge under water): X2 holds its end value from
    // C_B = 0.70, so 1 stands for it without changing θ1.
    let mut cb = upright.volume_m3 / (l * b * d);
    if cb > 1.0 {
        notes.push(format!(
            "C_B = ∇/(L_wl·B·d) = {cb:.4} exceeds 1 (the waterline does not span the immersed hull); taken as 1 for X2, which is 1.00 either way"
        ));
        cb = 1.0;
    }
    let inputs_to = |side: f64, (theta_f, deck): (Option<f64>, Option<f64>)| {
        let (heels_deg, gz_m) = sides.table(side);
        WeatherInputs {
            heels_deg,
            gz_m,
            lw1_m: levers.lw1_m,
            flooding_angle_deg: theta_f,
            deck_immersion_deg: deck,
            breadth_m: b,
            draught_m: d,
            block_coefficient: cb,
            length_wl_m: l,
            kg_m: condition.g_m[2] - hull.bounds().0.z,
            gm_m: gm,
            bilge: w.bilge,
        }
    };
    let exact = |side: f64| FreeTrimGz {
        hull,
        load: sides.load,
        orientation: sides.o,
        side,
    };
    let port_inputs = inputs_to(1.0, angles[0]);
    let port = weather_criterion_exact(&port_inputs, None, &exact(1.0))?;
    let (inputs, code, other_side, wind_heels_to) = match sides.starboard {
        Some(_) => {
            let stbd_inputs = inputs_to(-1.0, angles[1]);
            let stbd = weather_criterion_exact(&stbd_inputs, None, &exact(-1.0))?;
            // The worse side governs: a failure, else the smaller b − a.
            let key = |r: &WeatherReport| (r.pass, r.area_margin_mrad.unwrap_or(f64::NEG_INFINITY));
            let (kp, ks) = (key(&port), key(&stbd));
            if (ks.0, ks.1) < (kp.0, kp.1) {
                (stbd_inputs, stbd, Some(port), -1.0)
            } else {
                (port_inputs, port, Some(stbd), 1.0)
            }
        }
        None => (port_inputs, port, None, 1.0),
    };
    let (simulated_roll, simulated) = match &file.roll {
        Some(roll) => match simulated_theta1(
            file,
            hull,
            condition,
            roll,
            &inputs,
            code.r,
            &exact(wind_heels_to),
        ) {
            Ok(x) => x,
            Err(e) => {
                notes.push(format!("θ1 by simulation not computed: {e}"));
                (None, None)
            }
        },
        None => (None, None),
    };
    Ok(WeatherPage {
        wind: levers,
        inputs,
        code,
        wind_heels_to,
        other_side,
        simulated_roll,
        simulated,
    })
}

/// The roll of the ship in the Code's wave (the ship in `condition` with
/// the file's roll particulars, its restoring curve about the `[roll]`
/// axis), and the criterion with that θ1.
fn simulated_theta1(
    file: &ShipFile,
    hull: &Hull,
    condition: &LoadingCondition,
    roll: &crate::ship_file::RollSection,
    inputs: &WeatherInputs,
    r: f64,
    exact: &dyn ExactCurve,
) -> Result<(Option<SimulatedRoll>, Option<WeatherReport>)> {
    let ship = Ship::in_condition(
        hull.clone(),
        file.hull.source.clone(),
        file.hull.rho,
        condition,
    )?
    .with_roll(roll.inertia, roll.damping)?;
    let restoring = ship.restoring(roll.axis)?;
    let sim = theta1_simulated_code_wave(&ship, &restoring, r)?;
    let with = match sim.theta1_deg {
        Some(t1) => Some(weather_criterion_exact(inputs, Some(t1), exact)?),
        None => None,
    };
    Ok((Some(sim), with))
}

/// KN with free trim about `opts.axis`, G at (LCG, 0, 0): the righting arm
/// of G on the keel plane.
fn kn_table(
    hull: &Hull,
    rho: f64,
    lcg: f64,
    masses: &[f64],
    opts: &BookletOptions,
) -> Result<KnTable> {
    let mut heels = vec![0.0];
    heels.extend(opts.kn_heels_deg.iter().copied().filter(|h| *h > 0.0));
    let rows = masses
        .iter()
        .map(|&m| {
            let load = Loading::from_mass(m, rho, Vec3::new(lcg, 0.0, 0.0))?;
            let up = hull.upright(&load, rho)?;
            let o = Orientation {
                axis: opts.axis,
                theta0: up.trim_deg.to_radians(),
                psi: 0.0,
            };
            let c = hull.gz_free_trim(&load, &heels, &o)?;
            Ok(c.points[1..].iter().map(|p| p.gz_m).collect())
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(KnTable {
        heels_deg: heels[1..].to_vec(),
        displacements_t: masses.to_vec(),
        kn_m: rows,
    })
}
