//! A ship in regular waves: its GZ curves in calm water, on the crest and in
//! the trough, GM over a wave passage, the GZ surface GZ(φ, x_c), the angle
//! of vanishing stability on the crest, the Ince–Strutt chart in (T_e, H)
//! from its own GM variation with its operating points, and its steady
//! parametric roll against speed and wave height.
//!
//! The hull under the wave surface is [`capsize_hydro::wave`] (quasi-static
//! Froude–Krylov, with the Smith correction if asked for, balanced in heave and pitch at every
//! heel and crest position); the roll with the varying restoring is
//! [`capsize_roll::parametric`]. Tanks' liquids are frozen as in calm water:
//! their free surfaces stay normal to the calm vertical and do not see the
//! wave. Conventions (heading β, crest position x_c, ω_e = ω − k·U·cosβ)
//! are the engines'; speeds are given in knots ([`crate::spec::waves`]).
//! Safe basins under the time-varying restoring are [`basin`].

pub mod basin;

use crate::error::{CapsizeError, Result};
use crate::ship::{DEFAULT_AXIS, Ship};
use crate::spec::waves::{KNOT_MS, WavesSpec};
use capsize_hydro::wave::{GzSurface, RegularWave, WaveOptions};
use capsize_hydro::{FreeTrimCurve, Hull, Loading, Orientation};
use capsize_roll::parametric::chart::{GmChart, RollParticulars, UprightLevel, gm_chart_of_levels};
use capsize_roll::parametric::response::{AmplitudeMap, amplitude_map};
use capsize_roll::parametric::varying::{SteadyOptions, encounter_for_wavelength};
use serde::Serialize;
use std::collections::HashMap;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};

/// A GZ curve in one water: heels, GZ (`None` where the hull does not
/// balance) and its angle of vanishing stability.
#[derive(Debug, Clone, Serialize)]
pub struct WaveGzCurve {
    /// Where the wave is: `calm`, `crest` (x_c = 0) or `trough` (x_c = λ/2).
    pub name: String,
    /// GZ (m) at each heel of [`ShipInWave::heel_deg`].
    pub gz_m: Vec<Option<f64>>,
    /// The trim at the balance (deg).
    pub trim_deg: Vec<Option<f64>>,
    /// GM_T (m) at the upright balance, from the waterplane.
    pub gm_m: Option<f64>,
    /// The largest GZ (m).
    pub gz_max_m: f64,
    /// The angle of vanishing stability φ_v (deg), if within the heels.
    pub vanishing_deg: Option<f64>,
}

impl WaveGzCurve {
    fn new(name: &str, c: &FreeTrimCurve) -> Self {
        Self {
            name: name.into(),
            gz_m: c.points.iter().map(|p| p.gz_m).collect(),
            trim_deg: c.points.iter().map(|p| p.trim_deg).collect(),
            gm_m: c.summary.gm0_m,
            gz_max_m: c.summary.gz_max_m,
            vanishing_deg: c.summary.angle_vanishing_deg,
        }
    }
}

/// GM over one wave passage (the crest positions of the GZ surface).
#[derive(Debug, Clone, Serialize)]
pub struct GmPassage {
    /// Crest positions x_c (m), 0 ≤ x_c < λ.
    pub crest_m: Vec<f64>,
    /// GM_T (m) at the upright balance at each.
    pub gm_m: Vec<f64>,
    /// The least GM (m).
    pub gm_min_m: f64,
    /// The largest GM (m).
    pub gm_max_m: f64,
    /// The mean over the passage (m).
    pub gm_mean_m: f64,
}

/// The ship at one speed and heading in the wave of height H.
#[derive(Debug, Clone, Serialize)]
pub struct OperatingPoint {
    /// Speed U (kn).
    pub speed_kn: f64,
    /// Speed U (m/s).
    pub speed_ms: f64,
    /// Heading β (deg).
    pub heading_deg: f64,
    /// ω_e = ω − k·U·cosβ (rad/s; negative when overtaking the waves).
    pub omega_e_rad_s: f64,
    /// T_e = 2π/|ω_e| (s); `None` when the crest stands still (ω_e = 0).
    pub te_s: Option<f64>,
    /// T_e over the calm natural roll period T_φ.
    pub te_over_t_phi: Option<f64>,
    /// Whether the upright state is unstable there (parametric roll
    /// possible), at the wave height H; `None` when ω_e = 0.
    pub unstable: Option<bool>,
    /// The largest Floquet multiplier modulus there.
    pub max_modulus: Option<f64>,
}

/// The Ince–Strutt chart, operating points and amplitude at one heading.
#[derive(Debug, Clone, Serialize)]
pub struct HeadingResult {
    /// Heading β (deg).
    pub heading_deg: f64,
    /// max |μ| over (T_e, H) from the ship's own GM variation.
    pub chart: GmChart,
    /// The operating points at the wave height H, one per speed.
    pub operating_points: Vec<OperatingPoint>,
    /// The steady parametric roll over speed (m/s) × wave height.
    pub amplitude: AmplitudeMap,
}

/// Everything `capsize waves` and `Ship.in_wave` answer.
#[derive(Debug, Clone, Serialize)]
pub struct ShipInWave {
    /// The request, with its defaults.
    pub request: WavesSpec,
    /// The calm upright waterline length L (m).
    pub length_wl_m: f64,
    /// λ (m).
    pub wavelength_m: f64,
    /// H = (H/λ)·λ (m).
    pub height_m: f64,
    /// The deep-water wave period 2π/ω (s), ω = √(2πg/λ).
    pub wave_period_s: f64,
    /// Panels per wavelength of the piecewise surface (0 in calm water).
    pub panels_per_wavelength: usize,
    /// The pressure model, in words.
    pub pressure: String,
    /// Whether the ship carries liquids (frozen as in calm water).
    pub liquids_frozen: bool,
    /// GM_T (m) of the calm upright ship.
    pub gm_calm_m: f64,
    /// The calm natural roll period T_φ (s).
    pub natural_period_s: f64,
    /// The heels of the curves and surfaces (deg).
    pub heel_deg: Vec<f64>,
    /// GZ in calm water, on the crest and in the trough (heading
    /// `request.heading_deg`).
    pub curves: Vec<WaveGzCurve>,
    /// GM over the wave passage (heading `request.heading_deg`).
    pub passage: GmPassage,
    /// The GZ surface GZ(φ, x_c) at H (heading `request.heading_deg`).
    pub surface: GzSurface,
    /// Per heading of `request.headings_deg`.
    pub headings: Vec<HeadingResult>,
    /// What the numbers cannot say themselves.
    pub notes: Vec<String>,
}

/// One heel of the GZ curves in waves as a row of their table: the heel,
/// then GZ (m) of each curve as `gz_<name>_m` (empty where it does not
/// balance).
#[derive(Debug, Clone, PartialEq)]
pub struct WaveGzRow {
    /// Heel φ (deg).
    pub heel_deg: f64,
    /// (curve name, GZ) in the order of the curves.
    pub gz_m: Vec<(String, Option<f64>)>,
}

impl Serialize for WaveGzRow {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut m = s.serialize_map(Some(1 + self.gz_m.len()))?;
        m.serialize_entry("heel_deg", &self.heel_deg)?;
        for (name, gz) in &self.gz_m {
            m.serialize_entry(&format!("gz_{name}_m"), gz)?;
        }
        m.end()
    }
}

/// One (heading, height, speed) of the steady parametric roll as a row of
/// its table (empty where no steady roll was computed).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AmplitudeRow {
    /// Heading β (deg).
    pub heading_deg: f64,
    /// Speed U (kn).
    pub speed_kn: f64,
    /// Speed U (m/s).
    pub speed_ms: f64,
    /// Wave height H (m).
    pub height_m: f64,
    /// ω_e (rad/s).
    pub omega_e_rad_s: f64,
    /// The steady roll amplitude (deg).
    pub amplitude_deg: Option<f64>,
    /// Whether it capsized.
    pub capsized: Option<bool>,
    /// Whether the upright state is unstable there.
    pub upright_unstable: Option<bool>,
    /// The largest Floquet multiplier modulus.
    pub max_modulus: Option<f64>,
}

impl ShipInWave {
    /// The GZ curves (calm, crest, trough) as rows, one per heel.
    pub fn gz_rows(&self) -> Vec<WaveGzRow> {
        self.heel_deg
            .iter()
            .enumerate()
            .map(|(j, &heel_deg)| WaveGzRow {
                heel_deg,
                gz_m: self
                    .curves
                    .iter()
                    .map(|c| (c.name.clone(), c.gz_m.get(j).copied().flatten()))
                    .collect(),
            })
            .collect()
    }

    /// The steady parametric roll of every heading as rows: per heading,
    /// per wave height, per speed.
    pub fn amplitude_rows(&self) -> Vec<AmplitudeRow> {
        let mut rows = Vec::new();
        for h in &self.headings {
            let a = &h.amplitude;
            let n = a.speed_ms.len();
            for (i, &height_m) in a.height_m.iter().enumerate() {
                for j in 0..n {
                    let roll = a.roll.get(i * n + j).copied().flatten();
                    rows.push(AmplitudeRow {
                        heading_deg: h.heading_deg,
                        speed_kn: self.request.speeds_kn.get(j).copied().unwrap_or(f64::NAN),
                        speed_ms: a.speed_ms[j],
                        height_m,
                        omega_e_rad_s: a.omega_e_rad_s.get(j).copied().unwrap_or(f64::NAN),
                        amplitude_deg: roll.map(|x| x.amplitude_deg),
                        capsized: roll.map(|x| x.capsized),
                        upright_unstable: roll.map(|x| x.upright_unstable),
                        max_modulus: roll.map(|x| x.max_modulus),
                    });
                }
            }
        }
        rows
    }
}

/// The work done and to do, in GZ surfaces and amplitude maps.
pub use crate::progress::Progress;

fn interrupted() -> CapsizeError {
    CapsizeError::InvalidParameter {
        name: "run",
        reason: "interrupted".into(),
    }
}

/// The heels 0..=max step d, as written (i·d), the last one max.
fn heels(spec: &WavesSpec, both_sides: bool) -> Vec<f64> {
    let n = (spec.max_heel_deg / spec.heel_step_deg + 1e-9).floor() as usize;
    let mut h: Vec<f64> = (0..=n).map(|i| i as f64 * spec.heel_step_deg).collect();
    if h.last()
        .is_some_and(|&l| l < spec.max_heel_deg * (1.0 - 1e-12))
    {
        h.push(spec.max_heel_deg);
    }
    if both_sides {
        let mut s: Vec<f64> = h.iter().skip(1).rev().map(|x| -x).collect();
        s.extend(h);
        s
    } else {
        h
    }
}

/// Whether GZ(−φ) = −GZ(φ) may be assumed: a ship with no transverse
/// offset of G in a head or following sea (the wave does not vary across
/// the ship).
fn odd_in_heel(ship: &Ship, heading_deg: f64) -> bool {
    ship.loading.tcg_m == 0.0 && (heading_deg == 0.0 || heading_deg == 180.0)
}

/// The hydro surface as the roll engine's table (row-major by heel).
pub fn roll_surface(s: &GzSurface) -> capsize_roll::parametric::GzSurface {
    let (nh, nc) = (s.heel_deg.len(), s.crest_m.len());
    let mut gz_m = Vec::with_capacity(nh * nc);
    for j in 0..nh {
        for i in 0..nc {
            gz_m.push(s.gz_m[i * nh + j]);
        }
    }
    capsize_roll::parametric::GzSurface {
        heel_deg: s.heel_deg.clone(),
        crest_m: s.crest_m.clone(),
        wavelength_m: s.wave.length_m,
        gz_m,
    }
}

struct Ctx<'a> {
    hull: &'a Hull,
    load: Loading,
    o: Orientation,
    opts: WaveOptions,
    wavelength: f64,
    crests: Vec<f64>,
    cache: Mutex<HashMap<(u64, u64), GzSurface>>,
    /// (heading, H, first unbalanced heel) of each surface cut short.
    truncated: Mutex<Vec<(f64, f64, f64)>>,
}

impl Ctx<'_> {
    fn surface(&self, ship: &Ship, spec: &WavesSpec, heading: f64, h: f64) -> Result<GzSurface> {
        let key = (heading.to_bits(), h.to_bits());
        if let Some(s) = self.cache.lock().ok().and_then(|c| c.get(&key).cloned()) {
            return Ok(s);
        }
        let wave = RegularWave::new(self.wavelength, h, heading)
            .map_err(capsize_hydro::HydroError::from)?;
        let mut heel = heels(spec, !odd_in_heel(ship, heading));
        let s = loop {
            match self
                .hull
                .gz_surface(&self.load, &heel, &self.crests, &self.o, &wave, &self.opts)
            {
                // A final stretch that does not balance is cut off, as in
                // calm water's restoring table; too short a table is not.
                Err(capsize_hydro::HydroError::Unbalanced { from_deg, .. })
                    if from_deg.abs() > 10.0 * spec.heel_step_deg =>
                {
                    heel.retain(|h| h.abs() < from_deg.abs());
                    if let Ok(mut t) = self.truncated.lock() {
                        t.push((heading, h, from_deg.abs()));
                    }
                }
                r => break r?,
            }
        };
        if let Ok(mut c) = self.cache.lock() {
            c.insert(key, s.clone());
        }
        Ok(s)
    }
}

/// The calm particulars of the roll: W, I (with the calm GM), the damping
/// as b1, b2.
struct RollTerms {
    particulars: RollParticulars,
    b2: f64,
    t_phi: f64,
    cubic: f64,
    gm_calm_m: f64,
}

fn roll_terms(ship: &Ship, roll: &crate::ship::RollParticulars) -> Result<RollTerms> {
    let restoring = ship.restoring(DEFAULT_AXIS)?;
    let p = ship.particulars(&restoring)?;
    let d = p.damping_model(&roll.damping)?;
    Ok(RollTerms {
        particulars: RollParticulars {
            weight_n: p.weight,
            inertia_kgm2: p.inertia,
            damping_nms: p.damping_for(d.linear),
        },
        b2: d.quadratic * p.inertia / p.phi_v,
        t_phi: p.natural_period(),
        cubic: d.cubic,
        gm_calm_m: restoring.gm_m,
    })
}

fn needs_roll(ship: &Ship) -> Result<crate::ship::RollParticulars> {
    ship.roll.ok_or(CapsizeError::InvalidParameter {
        name: "ship",
        reason: "parametric roll needs the roll inertia and damping ([roll] in the ship file)"
            .into(),
    })
}

/// The steady parametric roll over the speeds of `spec` × `heights_m` in
/// the regular wave of length `wavelength_m` at `heading_deg`: one slice
/// of a map over (speed, H, λ), with the GZ surfaces, the balance and the
/// roll settings of `spec` (its steepness, wave length and heading lists
/// are not used), exactly as [`in_wave`] computes its amplitude. Each
/// slice is deterministic: a map cut into slices (on Dask, by
/// `capsize.distributed`) is the serial map bit for bit.
pub fn amplitude_slice(
    ship: &Ship,
    spec: &WavesSpec,
    wavelength_m: f64,
    heights_m: &[f64],
    heading_deg: f64,
) -> Result<AmplitudeMap> {
    spec.check()?;
    let roll = needs_roll(ship)?;
    if heights_m.is_empty() {
        return Err(CapsizeError::InvalidParameter {
            name: "wave heights",
            reason: "give at least one".into(),
        });
    }
    // Each wave checked as a wave (λ > 0, H ≥ 0, not breaking, β).
    for &h in heights_m {
        RegularWave::new(wavelength_m, h, heading_deg).map_err(capsize_hydro::HydroError::from)?;
    }
    let hull = ship.hull();
    let load = ship.hydro_loading()?;
    let terms = roll_terms(ship, &roll)?;
    let opts = WaveOptions {
        panels_per_wavelength: spec.panels_per_wavelength,
        smith: spec.smith,
        ..WaveOptions::default()
    };
    let nc = spec.crests;
    let ctx = Ctx {
        hull,
        load,
        o: Orientation {
            axis: spec.axis,
            theta0: 0.0,
            psi: 0.0,
        },
        opts,
        wavelength: wavelength_m,
        crests: (0..nc)
            .map(|j| wavelength_m * j as f64 / nc as f64)
            .collect(),
        cache: Mutex::new(HashMap::new()),
        truncated: Mutex::new(vec![]),
    };
    let steady = SteadyOptions {
        transient_periods: spec.transient_periods,
        measure_periods: spec.measure_periods,
        ..SteadyOptions::default()
    };
    let speeds_ms: Vec<f64> = spec.speeds_kn.iter().map(|u| u * KNOT_MS).collect();
    let mut surfaces = HashMap::new();
    for &h in heights_m {
        let s = roll_surface(&ctx.surface(ship, spec, heading_deg, h)?);
        surfaces.insert(h.to_bits(), s);
    }
    Ok(amplitude_map(
        &terms.particulars,
        wavelength_m,
        heading_deg,
        &speeds_ms,
        heights_m,
        |h| Ok(surfaces[&h.to_bits()].clone()),
        terms.b2,
        &steady,
    )?)
}

impl WavesSpec {
    /// The ship in waves (see [`in_wave`]), with no progress report.
    pub fn run(&self, ship: &Ship) -> Result<ShipInWave> {
        in_wave(ship, self, &|_, _| {}, &AtomicBool::new(false))
    }
}

/// The ship in waves: see [`ShipInWave`]. `progress(done, total)` is called
/// as GZ surfaces and amplitude maps finish; `cancel` set stops the run
/// between them with an error.
pub fn in_wave(
    ship: &Ship,
    spec: &WavesSpec,
    progress: Progress<'_>,
    cancel: &AtomicBool,
) -> Result<ShipInWave> {
    spec.check()?;
    let roll = needs_roll(ship)?;
    let hull = ship.hull();
    let load = ship.hydro_loading()?;
    let upright = hull.upright(&load, ship.rho)?;
    let length_wl_m = upright.length_wl_m;
    let wavelength = spec.wavelength_m.unwrap_or(length_wl_m);
    if !(wavelength.is_finite() && wavelength > 0.0) {
        return Err(CapsizeError::InvalidParameter {
            name: "wave length lambda (m)",
            reason: format!("the waterline length is {wavelength} m: give the wave length"),
        });
    }
    let height = spec.steepness * wavelength;
    let wave = RegularWave::new(wavelength, height, spec.heading_deg)
        .map_err(capsize_hydro::HydroError::from)?;
    let opts = WaveOptions {
        panels_per_wavelength: spec.panels_per_wavelength,
        smith: spec.smith,
        ..WaveOptions::default()
    };
    let o = Orientation {
        axis: spec.axis,
        theta0: 0.0,
        psi: 0.0,
    };
    let panels = if height > 0.0 {
        hull.wave_panels(&load, &wave, &opts)?
    } else {
        0
    };

    let RollTerms {
        particulars,
        b2,
        t_phi,
        cubic,
        gm_calm_m,
    } = roll_terms(ship, &roll)?;
    let mut notes = vec![];
    if cubic != 0.0 {
        notes.push(
            "the cubic roll damping d3 is left out of the parametric roll (its engine takes linear and quadratic damping)".into(),
        );
    }
    if spec.smith {
        notes.push("with the Smith correction, GM_T (the curves, the passage, the chart) is the balanced GZ curve's slope at upright (a central difference over +-0.5 deg): the waterplane's J/V leaves out the variation of the effective density 1 - k*eta*exp(-k*d) as the ship heels".into());
    }
    if ship.has_liquids() {
        notes.push("the tanks' liquids are frozen as in calm water: their free surfaces stay level and do not see the wave".into());
    }

    let nc = spec.crests;
    let ctx = Ctx {
        hull,
        load: load.clone(),
        o,
        opts,
        wavelength,
        crests: (0..nc).map(|j| wavelength * j as f64 / nc as f64).collect(),
        cache: Mutex::new(HashMap::new()),
        truncated: Mutex::new(vec![]),
    };
    let chart_h: Vec<f64> = (0..=spec.chart_heights)
        .map(|i| height * i as f64 / spec.chart_heights as f64)
        .collect();
    let amp_h: Vec<f64> = (1..=spec.amplitude_heights)
        .map(|i| height * i as f64 / spec.amplitude_heights as f64)
        .collect();
    let mut hs: Vec<f64> = chart_h.iter().chain(&amp_h).copied().collect();
    hs.sort_by(f64::total_cmp);
    hs.dedup_by(|a, b| a.to_bits() == b.to_bits());
    let total = 3 + spec.headings_deg.len() * (hs.len() + 1);
    let done = std::sync::atomic::AtomicUsize::new(0);
    let tick = |n: usize| {
        let k = done.fetch_add(n, Ordering::Relaxed) + n;
        progress(k, total);
    };
    let check = || {
        if cancel.load(Ordering::Relaxed) {
            Err(interrupted())
        } else {
            Ok(())
        }
    };

    // The curves: calm (H = 0, the calm code path), crest and trough.
    let heel = heels(spec, false);
    let calm_wave = RegularWave::new(wavelength, 0.0, spec.heading_deg)
        .map_err(capsize_hydro::HydroError::from)?;
    let calm = hull.gz_in_wave(&load, &heel, &o, &calm_wave, 0.0, &opts)?;
    let crest = hull.gz_on_crest(&load, &heel, &o, &wave, &opts)?;
    let trough = hull.gz_in_trough(&load, &heel, &o, &wave, &opts)?;
    tick(1);
    check()?;
    let curves = vec![
        WaveGzCurve::new("calm", &calm),
        WaveGzCurve::new("crest", &crest),
        WaveGzCurve::new("trough", &trough),
    ];

    let surface = ctx.surface(ship, spec, spec.heading_deg, height)?;
    tick(2);
    check()?;
    let gm = if surface.gm_m.len() == nc {
        surface.gm_m.clone()
    } else {
        hull.gm_in_wave(&load, &o, &wave, &ctx.crests, &opts)?
            .iter()
            .map(|g| g.gm_m)
            .collect()
    };
    let passage = GmPassage {
        crest_m: ctx.crests.clone(),
        gm_min_m: gm.iter().copied().fold(f64::INFINITY, f64::min),
        gm_max_m: gm.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        gm_mean_m: gm.iter().sum::<f64>() / gm.len() as f64,
        gm_m: gm,
    };

    let te_range = spec.te_range_s.unwrap_or([0.2 * t_phi, 1.5 * t_phi]);
    let np = spec.chart_periods;
    let te: Vec<f64> = (0..np)
        .map(|j| te_range[0] + (te_range[1] - te_range[0]) * j as f64 / (np - 1) as f64)
        .collect();
    let steady = SteadyOptions {
        transient_periods: spec.transient_periods,
        measure_periods: spec.measure_periods,
        ..SteadyOptions::default()
    };
    let speeds_ms: Vec<f64> = spec.speeds_kn.iter().map(|u| u * KNOT_MS).collect();
    let tol = steady.run.tol;
    let mut headings = Vec::with_capacity(spec.headings_deg.len());
    for &beta in &spec.headings_deg {
        let mut surfaces = HashMap::new();
        for &h in &hs {
            check()?;
            let s = roll_surface(&ctx.surface(ship, spec, beta, h)?);
            surfaces.insert(h.to_bits(), s);
            tick(1);
        }
        let levels: Vec<UprightLevel> = chart_h
            .iter()
            .map(|&h| Ok(UprightLevel::new(&particulars, h, &surfaces[&h.to_bits()])?))
            .collect::<Result<_>>()?;
        let chart = gm_chart_of_levels(&te, &levels, &tol)?;
        let top = UprightLevel::new(&particulars, height, &surfaces[&height.to_bits()])?;
        let operating_points = spec
            .speeds_kn
            .iter()
            .zip(&speeds_ms)
            .map(|(&kn, &u)| {
                let e = encounter_for_wavelength(wavelength, u, beta)?;
                let te_s = e.period_e_s.is_finite().then_some(e.period_e_s);
                let f = te_s.map(|t| top.floquet(t, &tol)).transpose()?;
                Ok(OperatingPoint {
                    speed_kn: kn,
                    speed_ms: u,
                    heading_deg: beta,
                    omega_e_rad_s: e.omega_e,
                    te_s,
                    te_over_t_phi: te_s.map(|t| t / t_phi),
                    unstable: f.as_ref().map(|f| f.is_unstable()),
                    max_modulus: f.map(|f| f.max_modulus),
                })
            })
            .collect::<Result<Vec<_>>>()?;
        check()?;
        let amplitude = amplitude_map(
            &particulars,
            wavelength,
            beta,
            &speeds_ms,
            &amp_h,
            |h| Ok(surfaces[&h.to_bits()].clone()),
            b2,
            &steady,
        )?;
        tick(1);
        headings.push(HeadingResult {
            heading_deg: beta,
            chart,
            operating_points,
            amplitude,
        });
    }
    if let Ok(t) = ctx.truncated.lock() {
        for &(beta, h, from) in t.iter() {
            notes.push(format!(
                "the GZ surface at heading {beta} deg and H = {h} m stops at the last heel below {from} deg: from there the hull does not balance at some crest position"
            ));
        }
    }
    if spec.heading_deg != 0.0 && spec.heading_deg != 180.0 {
        notes.push("at an oblique heading the wave also heels the ship; the GZ curves are balanced in heave and pitch only, and the surfaces are given on both sides of upright".into());
    }
    Ok(ShipInWave {
        request: spec.clone(),
        length_wl_m,
        wavelength_m: wavelength,
        height_m: height,
        wave_period_s: std::f64::consts::TAU / (std::f64::consts::TAU * crate::waves::G / wavelength).sqrt(),
        panels_per_wavelength: panels,
        pressure: if spec.smith {
            "quasi-static Froude-Krylov with the Smith correction (the linear wave's pressure rho*g*(d - eta*(1 - exp(-k*d))) at the depth d below the local surface)"
        } else {
            "quasi-static Froude-Krylov (hydrostatic below the local wave surface), no Smith correction"
        }
        .into(),
        liquids_frozen: ship.has_liquids(),
        gm_calm_m,
        natural_period_s: t_phi,
        heel_deg: heel,
        curves,
        passage,
        surface,
        headings,
        notes,
    })
}
