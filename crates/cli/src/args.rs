//! The argument types shared by the commands: the hull and its loading,
//! the output format, and the roll model. Each turns raw parsed values into
//! the libraries' checked types; the commands then call the operations.

use capsize::hydro::{Hull, Loading, RHO_SEA};
use capsize::roll::{Damping, Forcing, Model, Polynomial, Restoring, TabulatedGz};
use clap::{Args, ValueEnum};
use std::path::{Path, PathBuf};

/// The hull and the water.
#[derive(Args, Clone)]
pub struct HullArgs {
    /// A mesh file (.stl, .obj) or a built-in spec such as
    /// `box:L=10,B=10,D=10` or `wigley:L=100,B=10,T=6.25,D=10`.
    pub hull: String,
    /// Water density (t/m³).
    #[arg(long, default_value_t = RHO_SEA)]
    pub rho: f64,
    /// A damaged compartment whose buoyancy is lost:
    /// `SPEC_OR_FILE[@mu=PERMEABILITY][@at=X,Y,Z]`, e.g.
    /// `box:L=10,B=6,D=10@mu=0.95@at=15,3,0`. May be repeated.
    #[arg(long = "lost", value_name = "COMPARTMENT")]
    pub lost: Vec<String>,
    /// Multiply the mesh's coordinates by this factor (after --units).
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub scale: f64,
    /// The unit of the mesh's coordinates: mm, cm, m, in or ft.
    #[arg(long, default_value = "m")]
    pub units: String,
    /// Cap planar open boundary loops (an open deck or transom).
    #[arg(long)]
    pub close_deck: bool,
    /// Complete a half hull, open on y = 0, by its mirror image.
    #[arg(long)]
    pub mirror: bool,
    /// Weld vertices closer than this (m, after scaling); by default 1e-9
    /// of the mesh's extent.
    #[arg(long, value_name = "METRES", allow_hyphen_values = true)]
    pub weld_tol: Option<f64>,
}

impl HullArgs {
    /// Loads the hull, printing what the mesh options did and mesh warnings
    /// to stderr.
    pub fn load(&self) -> Result<Hull, capsize_hydro::HydroError> {
        let opts = capsize_hydro::MeshOptions {
            units: self.units.parse()?,
            scale: self.scale,
            weld_tol: self.weld_tol,
            mirror: self.mirror,
            close_deck: self.close_deck,
        };
        let hull = Hull::from_spec_or_path_with(&self.hull, &opts)?;
        for n in hull.notes() {
            eprintln!("capsize: note: {n}");
        }
        for w in hull.warnings() {
            eprintln!("capsize: warning: {w}");
        }
        if self.lost.is_empty() {
            return Ok(hull);
        }
        let compartments = self
            .lost
            .iter()
            .map(|c| capsize_hydro::spec::parse_compartment(c))
            .collect::<Result<Vec<_>, _>>()?;
        hull.with_lost_buoyancy(compartments)
    }
}

/// The loading condition: displacement and centre of gravity.
#[derive(Args, Clone)]
pub struct LoadArgs {
    /// Displacement volume (m³).
    #[arg(long, conflicts_with = "mass")]
    pub volume: Option<f64>,
    /// Displacement mass (t); the volume is mass/rho.
    #[arg(long)]
    pub mass: Option<f64>,
    /// Vertical centre of gravity KG above z = 0 (m).
    #[arg(long)]
    pub kg: f64,
    /// Longitudinal centre of gravity (m, forward of x = 0).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub lcg: f64,
    /// Transverse centre of gravity (m, to port).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub tcg: f64,
}

impl LoadArgs {
    /// The checked loading.
    pub fn loading(&self, rho: f64) -> Result<Loading, capsize::CapsizeError> {
        capsize::ShipLoading {
            mass_t: self.mass,
            volume_m3: self.volume,
            kg_m: self.kg,
            lcg_m: self.lcg,
            tcg_m: self.tcg,
        }
        .loading(rho)
    }
}

/// Output format.
#[derive(Args, Clone)]
pub struct FormatArgs {
    /// Print one JSON document.
    #[arg(long, conflicts_with = "csv")]
    pub json: bool,
    /// Print a CSV table.
    #[arg(long)]
    pub csv: bool,
    /// Draw a plot to FILE.png or FILE.svg.
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
}

/// The restoring family of the scaled roll model.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ModelKind {
    /// The escape equation, R(x) = x − x² (hilltop at x = 1).
    Escape,
    /// The symmetric cubic, R(x) = x − x³ (saddles at ±1).
    Cubic,
    /// The seed's seventh-order family x + a1·x³ − a2·x⁵ + (−1−a1+a2)·x⁷.
    Seventh,
    /// A general polynomial given by `--coeffs`.
    Poly,
    /// A tabulated GZ curve read from `--gz-file` (with `--gm`).
    Gz,
    /// The GZ curve of a hull (`--hull`, with `--kg` and `--volume` or
    /// `--mass`), computed over 0–180° with GM_T at its equilibrium.
    Hull,
}

/// Model selection shared by every roll command (reusable by other areas:
/// `#[command(flatten)] model: ModelArgs`, then `args.model.build()?`).
///
/// The scaled equation is ẍ + 2ζẋ + d2|ẋ|ẋ + d3ẋ³ + R(x) = B + F cos(Ωτ + ψ0),
/// with x = φ/φ_v and τ = ω0·t (all dimensionless).
#[derive(Args, Clone, Debug)]
pub struct ModelArgs {
    /// Restoring family.
    #[arg(long, value_enum, default_value = "escape")]
    pub model: ModelKind,
    /// Seventh-order coefficient a1 (x³).
    #[arg(long, default_value_t = 1.5, allow_hyphen_values = true)]
    pub a1: f64,
    /// Seventh-order coefficient a2 (−x⁵).
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub a2: f64,
    /// Polynomial coefficients c0,c1,c2,… of R(x) (for `--model poly`).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub coeffs: Vec<f64>,
    /// CSV file of `heel_deg,gz_m` rows (for `--model gz`; a header line is skipped).
    #[arg(long)]
    pub gz_file: Option<PathBuf>,
    /// Metacentric height GM in metres (for `--model gz`).
    #[arg(long)]
    pub gm: Option<f64>,
    /// For `--model hull`: a mesh file (.stl, .obj) or a built-in spec such
    /// as `wigley:L=100,B=10,T=6.25,D=8`, symmetric about its centreplane.
    #[arg(long)]
    pub hull: Option<String>,
    /// For `--model hull`: KG, the centre of gravity above z = 0 (m).
    #[arg(long)]
    pub kg: Option<f64>,
    /// For `--model hull`: the displacement volume (m³).
    #[arg(long, conflicts_with = "mass")]
    pub volume: Option<f64>,
    /// For `--model hull`: the displacement mass (t) in sea water.
    #[arg(long)]
    pub mass: Option<f64>,
    /// For `--model hull`: LCG, forward of x = 0 (m).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub lcg: f64,
    /// For `--model hull`: the GZ curve's reference axis, `fixed` (the
    /// equilibrium trim held) or the free-trim axes `x`, `y`, `z`.
    #[arg(long, default_value = "fixed")]
    pub trim_axis: String,
    /// Linear damping ratio ζ (D = 2ζẋ + …).
    #[arg(long, default_value_t = 0.05, allow_hyphen_values = true)]
    pub zeta: f64,
    /// Quadratic damping coefficient d2 of |ẋ|ẋ.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub d2: f64,
    /// Cubic damping coefficient d3 of ẋ³.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub d3: f64,
    /// Constant bias B (e.g. steady wind heel moment, scaled).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub bias: f64,
    /// Scaled forcing amplitude F.
    #[arg(long, default_value_t = 0.06, allow_hyphen_values = true)]
    pub forcing: f64,
    /// Frequency ratio Ω = ω/ω0.
    #[arg(long, default_value_t = 0.85, allow_hyphen_values = true)]
    pub omega: f64,
    /// Forcing phase ψ0 in degrees.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub psi0: f64,
    /// For `--model gz` or `hull`: replace the tabulated curve by its least
    /// squares fit on 0 ≤ φ ≤ φ_v, `seventh` (the seed's family: a1, a2) or
    /// `odd-N` (an odd polynomial of degree N); Ak keeps the table's φ_v.
    #[arg(long)]
    pub fit: Option<String>,
    /// φ_v (deg) of the table a fitted model came from, once built.
    #[arg(skip)]
    fitted_phi_v_deg: std::sync::OnceLock<f64>,
}

/// The error type of [`ModelArgs::build`].
pub type BuildError = Box<dyn std::error::Error + Send + Sync>;

impl ModelArgs {
    /// For `--model hull`: the ship's restoring curve about `--trim-axis`
    /// ([`capsize::Ship::restoring`]).
    pub fn hull_restoring(&self) -> Result<capsize::ShipRestoring, BuildError> {
        let spec = self.hull.as_deref().ok_or("--model hull needs --hull")?;
        let kg = self.kg.ok_or("--model hull needs --kg (metres)")?;
        let loading = capsize::ShipLoading {
            mass_t: self.mass,
            volume_m3: self.volume,
            kg_m: kg,
            lcg_m: self.lcg,
            tcg_m: 0.0,
        };
        let hull = Hull::from_spec_or_path(spec)?;
        let ship = capsize::Ship::new(hull, spec, RHO_SEA, loading)?;
        Ok(ship.restoring(self.trim_axis.parse()?)?)
    }

    /// The default φ_v (deg) for Ak of a built model: a fitted model's
    /// table's, else none (the model's own, see `Model::phi_v_for_ak`).
    pub fn phi_v_hint_deg(&self) -> Option<f64> {
        self.fitted_phi_v_deg.get().copied()
    }

    /// The tabulated curve of `--model gz` or `--model hull`.
    pub fn table(&self) -> Result<TabulatedGz, BuildError> {
        match self.model {
            ModelKind::Gz => {
                let path = self.gz_file.as_ref().ok_or("--model gz needs --gz-file")?;
                let gm = self.gm.ok_or("--model gz needs --gm (metres)")?;
                let (heel, gz) = read_pairs(path, "heel_deg,gz_m")?;
                check_gm_against_table(gm, &heel, &gz, path)?;
                Ok(TabulatedGz::from_gz(&heel, &gz, gm)?)
            }
            ModelKind::Hull => Ok(self.hull_restoring()?.curve),
            _ => Err("a tabulated curve needs --model gz or --model hull".into()),
        }
    }

    /// Builds and checks the model (typed errors for bad values).
    pub fn build(&self) -> Result<Model, BuildError> {
        if self.fit.is_some() && !matches!(self.model, ModelKind::Gz | ModelKind::Hull) {
            return Err("--fit needs --model gz or --model hull".into());
        }
        let restoring = match self.model {
            ModelKind::Escape => Restoring::Polynomial(Polynomial::escape()),
            ModelKind::Cubic => Restoring::Polynomial(Polynomial::symmetric_cubic()),
            ModelKind::Seventh => {
                Restoring::Polynomial(capsize::design::seventh_order(self.a1, self.a2)?)
            }
            ModelKind::Poly => {
                if self.coeffs.is_empty() {
                    return Err("--model poly needs --coeffs c0,c1,...".into());
                }
                Restoring::Polynomial(Polynomial::scaled(self.coeffs.clone())?)
            }
            ModelKind::Gz | ModelKind::Hull => {
                let t = self.table()?;
                match &self.fit {
                    Some(kind) => {
                        let kind: capsize::fit::FitKind = kind.parse()?;
                        let _ = self.fitted_phi_v_deg.set(t.phi_v.to_degrees());
                        Restoring::Polynomial(kind.polynomial(&t)?)
                    }
                    None => Restoring::Tabulated(t),
                }
            }
        };
        let damping = Damping::from_ratio(self.zeta, self.d2, self.d3);
        let forcing = Forcing {
            f: self.forcing,
            omega: self.omega,
            psi0: self.psi0.to_radians(),
        };
        Ok(Model::new(restoring, damping, self.bias, forcing)?)
    }
}

/// Refuses a `--gm` that differs from the table's own slope at 0 by more
/// than 25%, when the table starts at 0 with even steps (else no check).
fn check_gm_against_table(
    gm: f64,
    heel: &[f64],
    gz: &[f64],
    path: &Path,
) -> Result<(), BuildError> {
    if let Some(slope) = capsize::restoring::slope_at_zero(heel, gz)
        && slope.is_finite()
        && (gm - slope).abs() > 0.25 * slope.abs()
    {
        return Err(format!(
            "--gm {gm} m disagrees with the slope of {} at 0, {slope:.4} m/rad (more than 25%): give the GM of this curve",
            path.display()
        )
        .into());
    }
    Ok(())
}

/// Reads a table of two numbers a row (`heel_deg,gz_m`, `omega,value`):
/// cells split at commas, semicolons, tabs or spaces; blank lines and `#`
/// comments skipped; lines that do not parse at the top (a header) are
/// skipped, elsewhere they are an error naming the line and `what`.
pub fn read_pairs(path: &Path, what: &str) -> Result<(Vec<f64>, Vec<f64>), BuildError> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let (mut a_col, mut b_col) = (Vec::new(), Vec::new());
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let cells: Vec<&str> = line
            .split([',', ';', '\t', ' '])
            .filter(|c| !c.is_empty())
            .collect();
        let parsed: Option<(f64, f64)> = match cells.as_slice() {
            [a, b, ..] => a.parse().ok().zip(b.parse().ok()),
            _ => None,
        };
        match parsed {
            Some((a, b)) if a.is_finite() && b.is_finite() => {
                a_col.push(a);
                b_col.push(b);
            }
            None if a_col.is_empty() => continue,
            _ => {
                return Err(format!("{}:{}: expected `{what}`", path.display(), i + 1).into());
            }
        }
    }
    if a_col.is_empty() {
        return Err(format!("{}: no `{what}` rows", path.display()).into());
    }
    Ok((a_col, b_col))
}
