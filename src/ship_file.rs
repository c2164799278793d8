//! The ship description file (TOML): hull, loading, roll particulars and
//! what to compute.
//!
//! ```toml
//! name = "Wigley demo"
//!
//! [hull]
//! source = "wigley:L=100,B=10,T=6.25,D=8"   # a spec, or a mesh file relative to this file
//! rho = 1.025                                # t/m³ (default sea water)
//! lost = []                                  # compartments, as for `--lost`
//! units = "m"                                # mm, cm, m, in, ft; also scale,
//!                                            # close_deck, mirror, weld_tol
//!
//! [loading]
//! volume_m3 = 2776.7                         # or mass_t
//! kg_m = 4.9
//! lcg_m = 0.0
//!
//! [roll]
//! inertia = { kind = "gyradius", kxx_m = 3.9, added_fraction = 0.15 }
//! damping = { kind = "zeta", zeta = 0.05 }
//! axis = "fixed"                             # or "x", "y", "z" (free trim)
//! wave_slope_coefficient = 1.0               # r
//!
//! [deck]                                     # optional: the deck edge as a polyline,
//! edge = [[-50, 4.5, 8], [0, 5, 8], [50, 0.1, 8]]  # port only: mirrored to starboard
//!
//! [diagram]                                  # optional; see DiagramOptions
//! methods = ["hb-7", "shooting"]
//! ```
//!
//! Unknown keys and missing fields are errors that name the key and line.

use crate::diagram::DiagramOptions;
use crate::error::{CapsizeError, Result};
use crate::loading::{ConditionSpec, Lightship, LoadingCondition, ShipTank};
use crate::ship::{RollDamping, RollInertia, Ship, ShipLoading};
use crate::spec::HullSpec;
use crate::spec::booklet::{BookletOptions, WeatherSection};
use crate::spec::hull::resolve;
use capsize_hydro::openings::Opening;
use capsize_hydro::wind::Wind;
use capsize_hydro::{Axis, Hull, Tank};
use capsize_roll::ikeda::{IkedaDamping, IkedaInputs, simplified_ikeda};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The `[hull]` table: a [`HullSpec`], mesh files relative to the ship
/// file.
pub type HullSection = HullSpec;

fn one() -> f64 {
    1.0
}

/// The `[roll]` table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RollSection {
    /// The roll inertia.
    pub inertia: RollInertia,
    /// The roll damping: one of [`RollDamping`]'s forms, or estimated from
    /// the hull (`kind = "ikeda"`, see [`HullDamping`]).
    pub damping: DampingSpec,
    /// The GZ curve's reference axis.
    #[serde(default = "fixed")]
    pub axis: Axis,
    /// The effective wave-slope coefficient r (see [`crate::waves`]).
    #[serde(default = "one")]
    pub wave_slope_coefficient: f64,
}

fn fixed() -> Axis {
    Axis::Fixed
}

/// A roll damping estimated from the hull in its loading condition.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum HullDamping {
    /// The simplified Ikeda method at zero speed
    /// ([`capsize_roll::ikeda::simplified_ikeda`], Kawahara, Maekawa and
    /// Ikeda's regression): L, B, d, C_B, C_M and OG = d − KG of the ship at
    /// its upright equilibrium ([`crate::particulars::particulars`], L and d_full
    /// from `[sgisc]` where given), the bilge keels of the top-level
    /// `[bilge_keels]` table (none without it), at the natural roll
    /// frequency ω0 = √(Δ·g·GM/I) and the roll amplitude φ_a given; the
    /// equivalent linear coefficient is split into b1 (friction and wave)
    /// and b2 (eddy and bilge keel), [`IkedaDamping::dimensional`].
    Ikeda {
        /// The roll amplitude φ_a (deg) the equivalent linear damping is
        /// taken at.
        roll_amplitude_deg: f64,
    },
}

/// The `[roll] damping` of a ship file: given as one of the roll model's
/// forms, or estimated from the hull.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(untagged)]
pub enum DampingSpec {
    /// Estimated from the hull in its condition.
    Hull(HullDamping),
    /// Given (`zeta`, `extinction` or `dimensional`).
    Given(RollDamping),
}

impl From<RollDamping> for DampingSpec {
    fn from(d: RollDamping) -> Self {
        Self::Given(d)
    }
}

impl<'de> Deserialize<'de> for DampingSpec {
    /// By its `kind`: `ikeda` a [`HullDamping`], else a [`RollDamping`].
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        use serde::de::Error;
        let v = serde_json::Value::deserialize(d)?;
        let hull = matches!(v.get("kind").and_then(|k| k.as_str()), Some("ikeda"));
        if hull {
            HullDamping::deserialize(v).map(Self::Hull)
        } else {
            RollDamping::deserialize(v).map(Self::Given)
        }
        .map_err(D::Error::custom)
    }
}

/// The simplified Ikeda damping of a ship in its condition: what went in,
/// the components and the dimensional b1, b2 the roll model uses.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct IkedaEstimate {
    /// The method's inputs (the hull's particulars, ω0, φ_a).
    pub inputs: IkedaInputs,
    /// The components B̂_F, B̂_W, B̂_E, B̂_BK, the total B̂44 and the
    /// regression-range warnings.
    pub damping: IkedaDamping,
    /// b1 (N·m·s/rad): friction and wave.
    pub b1: f64,
    /// b2 (N·m·s²/rad²): eddy and bilge keel.
    pub b2: f64,
}

impl IkedaEstimate {
    /// The simplified Ikeda damping of `ship` (no roll particulars needed)
    /// with the roll `inertia`, the bilge keels `keels` and the `[sgisc]`
    /// inputs (L, d_full), at the roll amplitude `roll_amplitude_deg`.
    pub fn of(
        ship: &Ship,
        inertia: &RollInertia,
        keels: Option<&crate::spec::sgisc::BilgeKeels>,
        sgisc: &crate::spec::sgisc::SgiscSection,
        roll_amplitude_deg: f64,
    ) -> Result<Self> {
        let bad = |reason: String| CapsizeError::InvalidParameter {
            name: "[roll] damping (ikeda)",
            reason,
        };
        if !(roll_amplitude_deg.is_finite() && roll_amplitude_deg > 0.0) {
            return Err(bad(format!(
                "roll_amplitude_deg must be finite and > 0, got {roll_amplitude_deg}"
            )));
        }
        if let Some(k) = keels {
            k.check()?;
        }
        let p = crate::particulars::particulars(ship, sgisc)?;
        if p.gm_m.is_nan() || p.gm_m <= 0.0 {
            return Err(bad(format!(
                "the natural roll frequency needs GM > 0, got GM = {:.4} m",
                p.gm_m
            )));
        }
        let i = inertia.inertia_kg_m2(p.displacement_t, p.gm_m)?;
        // ω0 = √(Δ·g·GM/I), Δ in kg.
        let omega0 = (p.displacement_t * 1e3 * capsize_hydro::G * p.gm_m / i).sqrt();
        let mut inputs = p.ikeda_inputs(keels, roll_amplitude_deg, omega0, ship.rho);
        // A full section's C_B, C_M integrated on the mesh are 1 within
        // rounding (1 + 2e-16 on a box): taken as 1, which the method allows.
        for c in [&mut inputs.cb, &mut inputs.cm] {
            if *c > 1.0 && *c <= 1.0 + 1e-9 {
                *c = 1.0;
            }
        }
        let damping = simplified_ikeda(&inputs)?;
        let (b1, b2) = damping.dimensional(&inputs);
        Ok(Self {
            inputs,
            damping,
            b1,
            b2,
        })
    }

    /// The damping as the roll model takes it.
    pub fn roll_damping(&self) -> RollDamping {
        RollDamping::Dimensional {
            b1: self.b1,
            b2: self.b2,
        }
    }

    /// The estimate in words, for reports: the components, b1 and b2, and
    /// each regression-range warning.
    pub fn notes(&self) -> Vec<String> {
        let (i, d) = (&self.inputs, &self.damping);
        let mut v = vec![format!(
            "roll damping by the simplified Ikeda method at φ_a = {}° and ω0 = {:.4} rad/s \
             (L {:.2} m, B {:.2} m, d {:.3} m, C_B {:.4}, C_M {:.4}, OG {:.3} m, bilge keels {}): \
             B̂_F {:.3e}, B̂_W {:.3e}, B̂_E {:.3e}, B̂_BK {:.3e}, total B̂44 {:.3e} (ω̂ {:.4}); \
             b1 = {:.4e} N·m·s/rad, b2 = {:.4e} N·m·s²/rad²",
            i.roll_amplitude_deg,
            i.omega_rad_s,
            i.length_m,
            i.breadth_m,
            i.draught_m,
            i.cb,
            i.cm,
            i.og_m,
            if i.bilge_keel_length_m > 0.0 {
                format!("{} m × {} m", i.bilge_keel_length_m, i.bilge_keel_breadth_m)
            } else {
                "none".into()
            },
            d.friction,
            d.wave,
            d.eddy,
            d.bilge_keel,
            d.total,
            d.omega_hat,
            self.b1,
            self.b2
        )];
        v.extend(
            d.warnings
                .iter()
                .map(|w| format!("simplified Ikeda damping: {w}")),
        );
        v
    }
}

/// A `[[tanks]]` entry: a tank's shape, permeability and liquid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TankSection {
    /// The tank's name, unique in the ship.
    pub name: String,
    /// A built-in spec or mesh file, optionally moved: `SPEC_OR_FILE[@at=x,y,z]`.
    #[serde(default)]
    pub shape: Option<String>,
    /// Or the part of the hull within these bounds (m): `x`, `y`, `z`, each
    /// `[low, high]`, an axis left out being unbounded.
    #[serde(default)]
    pub cut: Option<CutSection>,
    /// Permeability μ in (0, 1].
    #[serde(default = "one")]
    pub permeability: f64,
    /// The density of its liquid ρ_f (t/m³).
    pub density_t_m3: f64,
}

/// The bounds of a tank cut from the hull.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CutSection {
    /// [aft, forward] bulkheads (m).
    #[serde(default)]
    pub x: Option<[f64; 2]>,
    /// [starboard, port] limits (m).
    #[serde(default)]
    pub y: Option<[f64; 2]>,
    /// [tank top below, top] (m).
    #[serde(default)]
    pub z: Option<[f64; 2]>,
}

/// The `[deck]` table: the deck edge as a polyline.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DeckSection {
    /// The deck edge's points [x, y, z] (m), in order along the sheer line;
    /// when every y ≥ 0 (the port side only) they are mirrored to
    /// starboard. Its least height above a plane is at one of its points.
    pub edge: Vec<[f64; 3]>,
}

impl DeckSection {
    /// The points of the deck edge, both sides: the points given, and
    /// their mirror images (x, −y, z) when no y is negative (those on the
    /// centreline once). At least two finite points.
    pub fn points(&self) -> Result<Vec<capsize_hydro::math::Vec3>> {
        let bad = |reason: String| CapsizeError::InvalidParameter {
            name: "deck edge",
            reason,
        };
        if self.edge.len() < 2 {
            return Err(bad(format!(
                "[deck] edge needs at least two points [x, y, z], got {}",
                self.edge.len()
            )));
        }
        if let Some((k, p)) = self
            .edge
            .iter()
            .enumerate()
            .find(|(_, p)| p.iter().any(|c| !c.is_finite()))
        {
            return Err(bad(format!(
                "[deck] edge point {k} (from 0) is not finite: {p:?}"
            )));
        }
        let mut out: Vec<capsize_hydro::math::Vec3> =
            self.edge.iter().map(|p| (*p).into()).collect();
        if self.edge.iter().all(|p| p[1] >= 0.0) {
            out.extend(
                self.edge
                    .iter()
                    .filter(|p| p[1] > 0.0)
                    .map(|p| capsize_hydro::math::Vec3::new(p[0], -p[1], p[2])),
            );
        }
        Ok(out)
    }
}

/// A whole ship description file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShipFile {
    /// The ship's name, for reports.
    #[serde(default)]
    pub name: String,
    /// The hull.
    pub hull: HullSection,
    /// One loading condition given by Δ and G (or use `lightship` and
    /// `conditions`).
    #[serde(default)]
    pub loading: Option<ShipLoading>,
    /// The lightship of the loading conditions.
    #[serde(default)]
    pub lightship: Option<Lightship>,
    /// The ship's tanks.
    #[serde(default)]
    pub tanks: Vec<TankSection>,
    /// Loading conditions: items and tank fillings over the lightship.
    #[serde(default)]
    pub conditions: Vec<ConditionSpec>,
    /// Files of more loading conditions (CSV or JSON, as `capsize
    /// conditions --csv/--json` writes them; relative to this file), added
    /// after `conditions` by [`ShipFile::read`].
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub conditions_files: Vec<String>,
    /// The roll particulars (needed for dimensional answers).
    #[serde(default)]
    pub roll: Option<RollSection>,
    /// Downflooding openings, which set θf.
    #[serde(default)]
    pub openings: Vec<Opening>,
    /// The windage and wind pressure of the weather criterion.
    #[serde(default)]
    pub wind: Option<Wind>,
    /// The weather criterion's particulars (the bilge).
    #[serde(default)]
    pub weather: Option<WeatherSection>,
    /// The deck edge, given as a polyline (by default the sheer line found
    /// on the hull, [`Hull::deck_edge`]).
    #[serde(default)]
    pub deck: Option<DeckSection>,
    /// What the stability booklet computes.
    #[serde(default)]
    pub booklet: Option<BookletOptions>,
    /// What the capsize diagram computes.
    #[serde(default)]
    pub diagram: DiagramOptions,
    /// What `capsize seas` computes (see [`crate::spec::SeasSpec`]).
    #[serde(default)]
    pub seas: Option<crate::spec::SeasSpec>,
    /// What `capsize waves` computes (see [`crate::spec::WavesSpec`]).
    #[serde(default)]
    pub waves: Option<crate::spec::WavesSpec>,
    /// The bilge keels, if any.
    #[serde(default)]
    pub bilge_keels: Option<crate::spec::sgisc::BilgeKeels>,
    /// What the second-generation criteria need (see
    /// [`crate::spec::sgisc::SgiscSection`]).
    #[serde(default)]
    pub sgisc: Option<crate::spec::sgisc::SgiscSection>,
}

impl ShipFile {
    /// Parses a description; `path` names it in errors.
    pub fn parse(text: &str, path: &Path) -> Result<Self> {
        toml::from_str(text).map_err(|e| CapsizeError::ShipFile {
            path: path.to_path_buf(),
            message: one_line(&e, text),
        })
    }

    /// Reads and parses a description file, with the loading conditions of
    /// its `conditions_files` added (read relative to its folder).
    pub fn read(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|reason| CapsizeError::Io {
            path: path.to_path_buf(),
            reason,
        })?;
        let mut file = Self::parse(&text, path)?;
        let base = path.parent().unwrap_or(Path::new("."));
        for f in std::mem::take(&mut file.conditions_files) {
            let more = crate::loading::read_conditions(&base.join(&f))?;
            file.conditions.extend(more);
        }
        Ok(file)
    }

    /// The hull with its lost compartments, reading files relative to
    /// `base` (the folder of the ship file) unless they are specs or
    /// absolute paths.
    pub fn hull(&self, base: &Path) -> Result<Hull> {
        self.hull.build_in(Some(base))
    }

    /// The deck edge: the `[deck]` polyline (mirrored when only port is
    /// given) or else the hull's sheer line ([`Hull::deck_edge`]).
    pub fn deck_edge(&self, hull: &Hull) -> Result<Vec<capsize_hydro::math::Vec3>> {
        match &self.deck {
            Some(d) => d.points(),
            None => Ok(hull.deck_edge()),
        }
    }

    /// The ship's tanks, with unique names, each inside `hull`.
    pub fn tanks(&self, hull: &Hull, base: &Path) -> Result<Vec<ShipTank>> {
        let mut out: Vec<ShipTank> = Vec::with_capacity(self.tanks.len());
        for t in &self.tanks {
            if out.iter().any(|o| o.tank.name == t.name) {
                return Err(CapsizeError::InvalidParameter {
                    name: "tanks",
                    reason: format!("two tanks are named {:?}", t.name),
                });
            }
            out.push(ShipTank::from_section(t, hull, base)?);
        }
        Ok(out)
    }

    /// The loading conditions, summed over the lightship and the tanks.
    pub fn conditions(&self, hull: &Hull, base: &Path) -> Result<Vec<LoadingCondition>> {
        if self.conditions.is_empty() {
            return Ok(vec![]);
        }
        let lightship = self.lightship.ok_or(CapsizeError::InvalidParameter {
            name: "conditions",
            reason: "loading conditions need a [lightship] table".into(),
        })?;
        let tanks = self.tanks(hull, base)?;
        let mut seen = std::collections::HashSet::new();
        self.conditions
            .iter()
            .map(|c| {
                if !seen.insert(c.name.as_str()) {
                    return Err(CapsizeError::InvalidParameter {
                        name: "conditions",
                        reason: format!("two conditions are named {:?}", c.name),
                    });
                }
                LoadingCondition::new(c, &lightship, &tanks)
            })
            .collect()
    }

    /// Builds the ship: in its `[loading]`, or else in its first loading
    /// condition; with its roll particulars if the file has them.
    pub fn ship(&self, base: &Path) -> Result<Ship> {
        self.ship_in(base, None)
    }

    /// Builds the ship in the loading condition named `condition`, or as
    /// [`ShipFile::ship`] when `None`.
    pub fn ship_in(&self, base: &Path, condition: Option<&str>) -> Result<Ship> {
        let hull = self.hull(base)?;
        let ship = match (&self.loading, condition) {
            (Some(l), None) => Ship::new(hull, self.hull.source.clone(), self.hull.rho, *l)?,
            _ => {
                let all = self.conditions(&hull, base)?;
                let names: Vec<&str> = all.iter().map(|c| c.name.as_str()).collect();
                let chosen = match condition {
                    None => all.first(),
                    Some(n) => all.iter().find(|c| c.name == n),
                }
                .ok_or_else(|| CapsizeError::InvalidParameter {
                    name: "ship file",
                    reason: match condition {
                        None => {
                            "give a [loading] table or [[conditions]] with a [lightship]".into()
                        }
                        Some(n) => format!(
                            "no loading condition named {n:?} (conditions: {})",
                            names.join(", ")
                        ),
                    },
                })?;
                Ship::in_condition(hull, self.hull.source.clone(), self.hull.rho, chosen)?
            }
        };
        self.with_roll(ship)
    }

    /// `ship` with this file's roll particulars, if it has a `[roll]`
    /// table: the damping as given, or estimated for the ship in its
    /// condition ([`IkedaEstimate`], its notes in [`Ship::damping_notes`]).
    pub fn with_roll(&self, ship: Ship) -> Result<Ship> {
        match &self.roll {
            Some(r) => match r.damping {
                DampingSpec::Given(d) => ship.with_roll(r.inertia, d),
                DampingSpec::Hull(HullDamping::Ikeda { roll_amplitude_deg }) => {
                    let e = IkedaEstimate::of(
                        &ship,
                        &r.inertia,
                        self.bilge_keels.as_ref(),
                        &self.sgisc.clone().unwrap_or_default(),
                        roll_amplitude_deg,
                    )?;
                    Ok(ship
                        .with_roll(r.inertia, e.roll_damping())?
                        .with_damping_notes(e.notes()))
                }
            },
            None => Ok(ship),
        }
    }

    /// The simplified Ikeda estimate of `ship`'s damping when the file's
    /// `[roll] damping` is `kind = "ikeda"`, else `None`.
    pub fn ikeda(&self, ship: &Ship) -> Result<Option<IkedaEstimate>> {
        match &self.roll {
            Some(RollSection {
                inertia,
                damping: DampingSpec::Hull(HullDamping::Ikeda { roll_amplitude_deg }),
                ..
            }) => IkedaEstimate::of(
                ship,
                inertia,
                self.bilge_keels.as_ref(),
                &self.sgisc.clone().unwrap_or_default(),
                *roll_amplitude_deg,
            )
            .map(Some),
            _ => Ok(None),
        }
    }

    /// The `[roll]` table, which dimensional answers need.
    pub fn roll(&self) -> Result<&RollSection> {
        self.roll.as_ref().ok_or(CapsizeError::InvalidParameter {
            name: "ship file",
            reason: "the capsize diagram needs a [roll] table (inertia and damping)".into(),
        })
    }

    /// What the capsize diagram of this ship computes: the `[roll]`
    /// table's axis and r, and the `[diagram]` options (each defaulted as
    /// in [`DiagramRequest::default`]).
    pub fn diagram_request(&self) -> DiagramRequest {
        let d = DiagramRequest::default();
        DiagramRequest {
            axis: self.roll.as_ref().map_or(d.axis, |r| r.axis),
            r: self.roll.as_ref().map_or(d.r, |r| r.wave_slope_coefficient),
            options: self.diagram.clone(),
        }
    }
}

/// What a ship's capsize diagram computes, beyond the ship: the GZ
/// curve's reference axis, the effective wave-slope coefficient r and the
/// diagram's options.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DiagramRequest {
    /// The GZ curve's reference axis.
    pub axis: Axis,
    /// The effective wave-slope coefficient r (see [`crate::waves`]).
    pub r: f64,
    /// What the diagram computes.
    pub options: DiagramOptions,
}

impl Default for DiagramRequest {
    /// The equilibrium trim held ([`crate::ship::DEFAULT_AXIS`]), r = 1, the
    /// default [`DiagramOptions`].
    fn default() -> Self {
        Self {
            axis: crate::ship::DEFAULT_AXIS,
            r: one(),
            options: DiagramOptions::default(),
        }
    }
}

impl ShipTank {
    /// Builds a tank from its `[[tanks]]` entry: exactly one of `shape` and
    /// `cut`.
    pub fn from_section(t: &TankSection, hull: &Hull, base: &Path) -> Result<Self> {
        let bad = |reason: String| CapsizeError::InvalidParameter {
            name: "tanks",
            reason: format!("tank {:?}: {reason}", t.name),
        };
        let shape = match (&t.shape, &t.cut) {
            (Some(spec), None) => {
                let (shape, mu) = capsize_hydro::spec::parse_compartment(&resolve(spec, base))?;
                if mu != 1.0 {
                    return Err(bad(
                        "give the permeability as `permeability`, not @mu".into()
                    ));
                }
                check_inside(&t.name, &shape, hull)?;
                shape
            }
            (None, Some(cut)) => {
                let span = |r: Option<[f64; 2]>| r.unwrap_or([f64::NEG_INFINITY, f64::INFINITY]);
                let (x, y, z) = (span(cut.x), span(cut.y), span(cut.z));
                hull.cut_box(
                    capsize_hydro::math::Vec3::new(x[0], y[0], z[0]),
                    capsize_hydro::math::Vec3::new(x[1], y[1], z[1]),
                )?
            }
            _ => return Err(bad("give exactly one of `shape` and `cut`".into())),
        };
        crate::error::positive("tank liquid density (t/m^3)", t.density_t_m3)
            .map_err(|e| bad(e.to_string()))?;
        Ok(ShipTank {
            tank: Tank::new(t.name.clone(), shape, t.permeability)?,
            density_t_m3: t.density_t_m3,
        })
    }
}

/// The most vertices of a tank's shape tested against the hull.
const INSIDE_SAMPLES: usize = 4096;

/// Refuses a tank shape that is not inside the hull: every vertex of the
/// tank (at most [`INSIDE_SAMPLES`] of them, evenly spread, for a finer
/// mesh), drawn a millionth of the way towards the tank's centroid, must lie
/// inside. A tank cut from the hull is inside by construction.
fn check_inside(name: &str, shape: &Hull, hull: &Hull) -> Result<()> {
    let c = shape.centroid();
    let vertices = &shape.mesh().vertices;
    let stride = vertices.len().div_ceil(INSIDE_SAMPLES).max(1);
    for v in vertices.iter().step_by(stride) {
        let p = capsize_hydro::math::Vec3::from(*v);
        let q = p + (c - p) * 1e-6;
        if !hull.contains_point(&q) {
            return Err(CapsizeError::InvalidParameter {
                name: "tanks",
                reason: format!(
                    "tank {name:?} reaches outside the hull, at ({:.3}, {:.3}, {:.3}) m",
                    p.x, p.y, p.z
                ),
            });
        }
    }
    Ok(())
}

/// The parser's message on one line: "line L: what".
fn one_line(e: &toml::de::Error, text: &str) -> String {
    let what = e.message().trim().replace('\n', " ");
    match e.span() {
        Some(span) => {
            let before = &text[..span.start.min(text.len())];
            format!("line {}: {what}", before.matches('\n').count() + 1)
        }
        None => what,
    }
}
