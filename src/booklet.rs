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
use capsize_hydro::criteria::{Criterion, imo_general};
use capsize_hydro::math::Vec3;
use capsize_hydro::openings::{Flooding, Opening, least_height};
use capsize_hydro::weather::{
    Bilge, WeatherInputs, WeatherReport, weather_criterion, weather_criterion_with_theta1,
};
use capsize_hydro::wind::{Wind, WindLevers};
use capsize_hydro::{Axis, Equilibrium, FreeTrimCurve, Hull, Loading, Orientation};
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
    /// With the Code's θ1 (the verdict).
    pub code: WeatherReport,
    /// The simulated roll, when the ship has roll particulars.
    pub simulated_roll: Option<SimulatedRoll>,
    /// The criterion with the simulated θ1, for comparison.
    pub simulated: Option<WeatherReport>,
}

/// One loading condition's page of the booklet.
#[derive(Debug, Clone, Serialize)]
pub struct ConditionPage {
    /// The condition: items, tanks, Δ, G, FSM, KG_fluid.
    pub condition: LoadingCondition,
    /// The free-floating equilibrium (liquids moving).
    pub equilibrium: Equilibrium,
    /// The upright waterplane's trim (deg): the curves' initial trim.
    pub upright_trim_deg: f64,
    /// GM_T upright with the liquids moving (m): GM_solid − η·T·η.
    pub gm_m: f64,
    /// GM_T upright by the conventional correction, KM − KG_fluid (m).
    pub gm_conventional_m: f64,
    /// The least freeboard to the deck edge at the equilibrium (m).
    pub freeboard_m: Option<f64>,
    /// The GZ curve with the liquids moving (free trim).
    pub gz: GzLine,
    /// The GZ curve with G at KG_fluid and the liquids frozen (free trim).
    pub gz_conventional: GzLine,
    /// θf, the flooding angle, and the opening that sets it.
    pub flooding: Option<Flooding>,
    /// The deck-edge immersion angle (deg).
    pub deck_immersion_deg: Option<f64>,
    /// IS Code Part A 2.2 on the exact curve (the verdict).
    pub criteria: Vec<Criterion>,
    /// IS Code Part A 2.2 on the conventional curve.
    pub criteria_conventional: Vec<Criterion>,
    /// IS Code Part A 2.3, when the ship has a `[wind]` and a `[weather]`.
    pub weather: Option<WeatherPage>,
    /// KN cross curves with free trim at this condition's LCG.
    pub kn: KnTable,
    /// Whether every criterion judged passes.
    pub pass: bool,
    /// Notes on what was or could not be judged.
    pub notes: Vec<String>,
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
    /// One page per loading condition.
    pub pages: Vec<ConditionPage>,
}

/// The booklet of the ship in `file` (files relative to `base`).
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
        .map(|c| page(file, &hull, &geometry, c, &opts, &kn_masses))
        .collect::<Result<Vec<_>>>()?;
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

fn page(
    file: &ShipFile,
    hull: &Hull,
    geometry: &Geometry,
    condition: LoadingCondition,
    opts: &BookletOptions,
    kn_masses: &[f64],
) -> Result<ConditionPage> {
    let rho = file.hull.rho;
    let load = condition.loading(hull, rho)?;
    let mut notes = vec![];
    let equilibrium = hull.equilibrium(&load, rho)?;
    let upright = hull.upright(&load, rho)?;
    let gm = upright.gmt_m.unwrap_or(f64::NAN);
    let gm_conventional = upright.km_m - condition.kg_fluid_m;
    let o = Orientation {
        axis: opts.axis,
        theta0: upright.trim_deg.to_radians(),
        psi: 0.0,
    };
    let heels = opts.heels();
    let gz = GzLine::of(hull.gz_free_trim(&load, &heels, &o)?);
    let g = Vec3::from(condition.g_m);
    let frozen = Loading::from_mass(
        condition.displacement_t,
        rho,
        Vec3::new(g.x, g.y, condition.kg_fluid_m),
    )?;
    let gz_conventional = GzLine::of(hull.gz_free_trim(&frozen, &heels, &o)?);
    // θf and the deck immersion on the exact curve's own waterplanes.
    let flooding = hull
        .immersion_on_curve(&load, &o, &gz.curve, &geometry.openings)?
        .map(|(angle_deg, k)| Flooding {
            angle_deg,
            opening: file.openings[k].name.clone(),
        });
    let deck_immersion_deg = hull
        .immersion_on_curve(&load, &o, &gz.curve, &geometry.deck_edge)?
        .map(|(a, _)| a);
    let freeboard_m = least_height(&geometry.deck_edge, &equilibrium_plane(&equilibrium)?);
    let theta_f = flooding.as_ref().map(|f| f.angle_deg);
    let judge = |line: &GzLine, gm0: f64| -> Result<Vec<Criterion>> {
        let (h, z) = line.balanced_run();
        if h.len() < 2 {
            return Ok(vec![]);
        }
        Ok(imo_general(&h, &z, gm0, theta_f)?)
    };
    let criteria = judge(&gz, gm)?;
    let criteria_conventional = judge(&gz_conventional, gm_conventional)?;
    if criteria.is_empty() {
        notes.push("the hull does not balance beyond upright: 2.2 not judged".into());
    }
    if !gz.curve.unbalanced_intervals_deg.is_empty() {
        notes.push(format!(
            "the hull does not balance about the {:?} axis over {:?} deg (fading stability); the criteria judge the balanced run from 0",
            opts.axis, gz.curve.unbalanced_intervals_deg
        ));
    }
    let weather = match (&file.wind, &file.weather) {
        (Some(wind), Some(w)) => Some(weather_page(
            file,
            hull,
            &condition,
            &upright,
            wind,
            w,
            &gz,
            gm,
            theta_f,
            deck_immersion_deg,
            &mut notes,
        )?),
        _ => {
            notes.push(
                "no [wind] and [weather] tables: the weather criterion (2.3) is not judged".into(),
            );
            None
        }
    };
    let kn = kn_table(hull, rho, g.x, kn_masses, opts)?;
    let pass = !criteria.is_empty()
        && criteria.iter().all(|c| c.pass)
        && weather.as_ref().is_none_or(|w| w.code.pass);
    Ok(ConditionPage {
        condition,
        equilibrium,
        upright_trim_deg: upright.trim_deg,
        gm_m: gm,
        gm_conventional_m: gm_conventional,
        freeboard_m,
        gz,
        gz_conventional,
        flooding,
        deck_immersion_deg,
        criteria,
        criteria_conventional,
        weather,
        kn,
        pass,
        notes,
    })
}

fn equilibrium_plane(eq: &Equilibrium) -> Result<capsize_hydro::Waterplane> {
    let n = Vec3::from(eq.hydrostatics.normal);
    let c = Vec3::from(eq.hydrostatics.cof_m).dot(&n);
    Ok(capsize_hydro::Waterplane::new(n, c)?)
}

#[allow(clippy::too_many_arguments)]
fn weather_page(
    file: &ShipFile,
    hull: &Hull,
    condition: &LoadingCondition,
    upright: &capsize_hydro::Hydrostatics,
    wind: &Wind,
    w: &WeatherSection,
    gz: &GzLine,
    gm: f64,
    theta_f: Option<f64>,
    deck_immersion_deg: Option<f64>,
    notes: &mut Vec<String>,
) -> Result<WeatherPage> {
    let n = Vec3::from(upright.normal);
    let plane = capsize_hydro::Waterplane::new(n, Vec3::from(upright.cof_m).dot(&n))?;
    let levers = wind.levers(hull, &plane, condition.displacement_t)?;
    let d = levers.mean_draught_m;
    let (b, l) = (upright.breadth_wl_m, upright.length_wl_m);
    let (heels_deg, gz_m) = gz.balanced_run();
    let inputs = WeatherInputs {
        heels_deg,
        gz_m,
        lw1_m: levers.lw1_m,
        flooding_angle_deg: theta_f,
        deck_immersion_deg,
        breadth_m: b,
        draught_m: d,
        block_coefficient: upright.volume_m3 / (l * b * d),
        length_wl_m: l,
        kg_m: condition.g_m[2] - hull.bounds().0.z,
        gm_m: gm,
        bilge: w.bilge,
    };
    let code = weather_criterion(&inputs)?;
    let (simulated_roll, simulated) = match &file.roll {
        Some(roll) => match simulated_theta1(file, hull, condition, roll, &inputs, code.r) {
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
        Some(t1) => Some(weather_criterion_with_theta1(inputs, t1)?),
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
