//! Loading conditions: the lightship, deadweight items and tanks at their
//! fillings, summed to the displacement Δ and the centre of gravity G.
//!
//! With masses m_i at centres g_i (the liquids at level trim):
//!
//! ```text
//! Δ = Σ m_i,   G = Σ m_i·g_i / Δ,
//! FSM = Σ ρ_f·μ·i_t (t·m),   KG_fluid = KG + ΣFSM/Δ,
//! ```
//!
//! the conventional free-surface correction of the criteria. The exact
//! route moves each liquid with the waterplane at every heel and trim
//! ([`capsize_hydro::tank`]); both are reported.

use crate::error::{CapsizeError, Result};
use capsize_hydro::math::Vec3;
use capsize_hydro::{Fill, FilledTank, Hull, Liquids, Loading, Tank};
use serde::{Deserialize, Serialize};

/// A mass: the lightship or a deadweight item.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MassItem {
    /// What it is.
    pub name: String,
    /// Mass (t).
    pub mass_t: f64,
    /// Centre x, forward of x = 0 (m).
    pub x_m: f64,
    /// Centre y, to port of the centreplane (m).
    #[serde(default)]
    pub y_m: f64,
    /// Centre z, above z = 0 (m).
    pub z_m: f64,
}

/// The lightship: mass and centre of gravity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Lightship {
    /// Lightship mass (t).
    pub mass_t: f64,
    /// KG (m).
    pub kg_m: f64,
    /// LCG, forward of x = 0 (m).
    #[serde(default)]
    pub lcg_m: f64,
    /// TCG, to port (m).
    #[serde(default)]
    pub tcg_m: f64,
}

/// The filling of one tank in a condition: exactly one of `percent`,
/// `level_m` and `mass_t`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TankFilling {
    /// The tank's name.
    pub tank: String,
    /// Percent of the capacity μ·V.
    #[serde(default)]
    pub percent: Option<f64>,
    /// The level z of the free surface at level trim (m).
    #[serde(default)]
    pub level_m: Option<f64>,
    /// The liquid's mass (t).
    #[serde(default)]
    pub mass_t: Option<f64>,
    /// The liquid's density (t/m³), if not the tank's own.
    #[serde(default)]
    pub density_t_m3: Option<f64>,
}

impl TankFilling {
    /// The fill it names.
    pub fn fill(&self) -> Result<Fill> {
        match (self.percent, self.level_m, self.mass_t) {
            (Some(p), None, None) => Ok(Fill::Percent(p)),
            (None, Some(z), None) => Ok(Fill::Level(z)),
            (None, None, Some(m)) => Ok(Fill::Mass(m)),
            _ => Err(CapsizeError::InvalidParameter {
                name: "tank filling",
                reason: format!(
                    "tank {:?}: give exactly one of percent, level_m and mass_t",
                    self.tank
                ),
            }),
        }
    }
}

/// A tank of the ship and the liquid it is meant for.
#[derive(Debug, Clone)]
pub struct ShipTank {
    /// The tank.
    pub tank: Tank,
    /// The density of its liquid ρ_f (t/m³).
    pub density_t_m3: f64,
}

/// A loading condition as described: its items and tank fillings (the
/// lightship is the ship's).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConditionSpec {
    /// Its name, e.g. "Full load departure".
    pub name: String,
    /// Deadweight items.
    #[serde(default)]
    pub items: Vec<MassItem>,
    /// Tank fillings; tanks not named are empty.
    #[serde(default)]
    pub tanks: Vec<TankFilling>,
}

/// A tank as loaded in a condition, with the figures of the booklet.
#[derive(Debug, Clone, Serialize)]
pub struct TankLine {
    /// The tank.
    pub name: String,
    /// Fill (% of capacity).
    pub percent: f64,
    /// Liquid density ρ_f (t/m³).
    pub density_t_m3: f64,
    /// Liquid volume (m³).
    pub volume_m3: f64,
    /// Liquid mass (t).
    pub mass_t: f64,
    /// Liquid centre at level trim (m).
    pub centre_m: [f64; 3],
    /// Free-surface moment ρ_f·μ·i_t (t·m).
    pub fsm_t_m: f64,
}

/// A loading condition summed up.
#[derive(Debug, Clone, Serialize)]
pub struct LoadingCondition {
    /// Its name.
    pub name: String,
    /// The lightship and deadweight items (tanks apart).
    pub items: Vec<MassItem>,
    /// The tanks with liquid.
    pub tanks: Vec<TankLine>,
    /// Displacement Δ (t).
    pub displacement_t: f64,
    /// Deadweight (t): Δ less the lightship.
    pub deadweight_t: f64,
    /// G with the liquids at level trim (m).
    pub g_m: [f64; 3],
    /// ΣFSM (t·m).
    pub fsm_t_m: f64,
    /// KG_fluid = KG + ΣFSM/Δ (m): the conventionally corrected KG.
    pub kg_fluid_m: f64,
    #[serde(skip)]
    filled: Vec<FilledTank>,
}

impl LoadingCondition {
    /// Sums `spec` over the lightship and the ship's `tanks`.
    pub fn new(spec: &ConditionSpec, lightship: &Lightship, tanks: &[ShipTank]) -> Result<Self> {
        let bad = |reason: String| CapsizeError::InvalidParameter {
            name: "loading condition",
            reason: format!("{:?}: {reason}", spec.name),
        };
        let mut items = vec![MassItem {
            name: "lightship".into(),
            mass_t: lightship.mass_t,
            x_m: lightship.lcg_m,
            y_m: lightship.tcg_m,
            z_m: lightship.kg_m,
        }];
        items.extend(spec.items.iter().cloned());
        for it in &items {
            let coords = [it.mass_t, it.x_m, it.y_m, it.z_m];
            if coords.iter().any(|v| !v.is_finite()) {
                return Err(bad(format!("item {:?} has a non-finite value", it.name)));
            }
            if it.mass_t < 0.0 {
                return Err(bad(format!(
                    "item {:?} has a negative mass {} t",
                    it.name, it.mass_t
                )));
            }
        }
        if lightship.mass_t <= 0.0 {
            return Err(bad("the lightship mass must be > 0".into()));
        }
        let mut filled = Vec::new();
        let mut seen = std::collections::HashSet::new();
        for f in &spec.tanks {
            if !seen.insert(f.tank.as_str()) {
                return Err(bad(format!("tank {:?} is filled twice", f.tank)));
            }
            let tank = tanks
                .iter()
                .find(|t| t.tank.name == f.tank)
                .ok_or_else(|| {
                    let names: Vec<&str> = tanks.iter().map(|t| t.tank.name.as_str()).collect();
                    bad(format!(
                        "no tank named {:?} (tanks: {})",
                        f.tank,
                        names.join(", ")
                    ))
                })?;
            let density = f.density_t_m3.unwrap_or(tank.density_t_m3);
            filled.push(tank.tank.fill(f.fill()?, density)?);
        }
        let mut mass = 0.0;
        let mut moment = Vec3::zeros();
        for it in &items {
            mass += it.mass_t;
            moment += Vec3::new(it.x_m, it.y_m, it.z_m) * it.mass_t;
        }
        let mut lines = Vec::new();
        let mut fsm = 0.0;
        for t in &filled {
            let c = t.upright()?.centre;
            let m = t.mass_t();
            mass += m;
            moment += c * m;
            let f = t.fsm_t_m()?;
            fsm += f;
            lines.push(TankLine {
                name: t.tank().name.clone(),
                percent: t.percent(),
                density_t_m3: t.density,
                volume_m3: t.volume_m3,
                mass_t: m,
                centre_m: c.into(),
                fsm_t_m: f,
            });
        }
        let g = moment / mass;
        Ok(Self {
            name: spec.name.clone(),
            items,
            tanks: lines,
            displacement_t: mass,
            deadweight_t: mass - lightship.mass_t,
            g_m: g.into(),
            fsm_t_m: fsm,
            kg_fluid_m: g.z + fsm / mass,
            filled,
        })
    }

    /// The hydrostatic loading in water of density `rho`, carrying the
    /// liquids, which move with the waterplane. A condition heavier than
    /// the hull's whole buoyancy is refused here, by name.
    pub fn loading(&self, hull: &Hull, rho: f64) -> Result<Loading> {
        let g = Vec3::from(self.g_m);
        let buoyancy = rho * hull.volume();
        if self.displacement_t >= buoyancy {
            return Err(CapsizeError::InvalidParameter {
                name: "loading condition",
                reason: format!(
                    "{:?}: Δ = {:.3} t does not float: the whole hull displaces {buoyancy:.3} t",
                    self.name, self.displacement_t
                ),
            });
        }
        let liquids = Liquids::new(&self.filled, self.displacement_t)?;
        Ok(Loading::from_mass(self.displacement_t, rho, g)?.with_liquids(liquids))
    }

    /// The liquids (filled tanks).
    pub fn filled_tanks(&self) -> &[FilledTank] {
        &self.filled
    }
}
