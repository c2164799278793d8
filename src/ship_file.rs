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
//! [diagram]                                  # optional; see DiagramOptions
//! methods = ["hb-7", "shooting"]
//! ```
//!
//! Unknown keys and missing fields are errors that name the key and line.

use crate::diagram::DiagramOptions;
use crate::error::{CapsizeError, Result};
use crate::ship::{RollDamping, RollInertia, Ship, ShipLoading};
use capsize_hydro::{Axis, Hull, RHO_SEA};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The `[hull]` table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HullSection {
    /// A built-in spec or a mesh file (relative to the ship file).
    pub source: String,
    /// Water density ρ (t/m³).
    #[serde(default = "sea")]
    pub rho: f64,
    /// Lost compartments, `SPEC_OR_FILE[@mu=..][@at=x,y,z]`.
    #[serde(default)]
    pub lost: Vec<String>,
    /// The unit of the mesh's coordinates: `mm`, `cm`, `m`, `in` or `ft`.
    #[serde(default = "metre")]
    pub units: String,
    /// A further factor on the coordinates.
    #[serde(default = "one")]
    pub scale: f64,
    /// Cap planar open boundary loops (an open deck or transom).
    #[serde(default)]
    pub close_deck: bool,
    /// Complete a half hull, open on y = 0, by its mirror image.
    #[serde(default)]
    pub mirror: bool,
    /// The weld tolerance (m); by default 1e-9 of the mesh's extent.
    #[serde(default)]
    pub weld_tol: Option<f64>,
}

fn metre() -> String {
    "m".into()
}

fn sea() -> f64 {
    RHO_SEA
}

fn one() -> f64 {
    1.0
}

/// The `[roll]` table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RollSection {
    /// The roll inertia.
    pub inertia: RollInertia,
    /// The roll damping.
    pub damping: RollDamping,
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

/// A whole ship description file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShipFile {
    /// The ship's name, for reports.
    #[serde(default)]
    pub name: String,
    /// The hull.
    pub hull: HullSection,
    /// The loading condition.
    pub loading: ShipLoading,
    /// The roll particulars.
    pub roll: RollSection,
    /// What the capsize diagram computes.
    #[serde(default)]
    pub diagram: DiagramOptions,
}

impl ShipFile {
    /// Parses a description; `path` names it in errors.
    pub fn parse(text: &str, path: &Path) -> Result<Self> {
        toml::from_str(text).map_err(|e| CapsizeError::ShipFile {
            path: path.to_path_buf(),
            message: one_line(&e, text),
        })
    }

    /// Reads and parses a description file.
    pub fn read(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|source| CapsizeError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Self::parse(&text, path)
    }

    /// Builds the ship, reading the hull relative to `base` (the folder of
    /// the ship file) unless it is a spec or an absolute path.
    pub fn ship(&self, base: &Path) -> Result<Ship> {
        let source = resolve(&self.hull.source, base);
        let opts = capsize_hydro::MeshOptions {
            units: self.hull.units.parse()?,
            scale: self.hull.scale,
            weld_tol: self.hull.weld_tol,
            mirror: self.hull.mirror,
            close_deck: self.hull.close_deck,
        };
        let mut hull = Hull::from_spec_or_path_with(&source, &opts)?;
        if !self.hull.lost.is_empty() {
            let compartments = self
                .hull
                .lost
                .iter()
                .map(|c| capsize_hydro::spec::parse_compartment(&resolve(c, base)))
                .collect::<std::result::Result<Vec<_>, _>>()?;
            hull = hull.with_lost_buoyancy(compartments)?;
        }
        Ship::new(hull, self.hull.source.clone(), self.hull.rho, self.loading)?
            .with_roll(self.roll.inertia, self.roll.damping)
    }
}

/// A relative mesh path is taken from the ship file's folder; specs
/// (`name:...`) and absolute paths are left as they are.
fn resolve(source: &str, base: &Path) -> String {
    let head = source.split('@').next().unwrap_or(source);
    let is_spec = head.contains(':') && !Path::new(head).exists();
    if is_spec || Path::new(head).is_absolute() {
        return source.to_string();
    }
    let joined: PathBuf = base.join(head);
    format!("{}{}", joined.display(), &source[head.len()..])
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
