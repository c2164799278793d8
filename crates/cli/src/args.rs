//! The argument types shared by the commands: the hull and its loading,
//! the output format, and the roll model. Each turns raw parsed values into
//! the libraries' checked types; the commands then call the operations.

use capsize::hydro::{Hull, Loading};
use capsize::roll::{Model, TabulatedGz};
use capsize::spec::HullSpec;
use capsize::spec::model::{self as model_spec, ModelSpec, RestoringSpec};
use clap::{Args, ValueEnum};
use std::path::PathBuf;

/// The hull and the water: the positional hull and [`HullOptionArgs`], a
/// [`HullSpec`].
#[derive(Args, Clone)]
pub struct HullArgs {
    /// A mesh file (.stl, .obj) or a built-in spec such as
    /// `box:L=10,B=10,D=10` or `wigley:L=100,B=10,T=6.25,D=10`.
    pub hull: String,
    #[command(flatten)]
    pub opts: HullOptionArgs,
}

/// The options of a hull and its water (every field of a [`HullSpec`] but
/// its source), shared by the hull commands and `--model hull`.
#[derive(Args, Clone, Debug)]
pub struct HullOptionArgs {
    /// Water density (t/m³).
    #[arg(long, default_value_t = HullSpec::default().rho)]
    pub rho: f64,
    /// A damaged compartment whose buoyancy is lost:
    /// `SPEC_OR_FILE[@mu=PERMEABILITY][@at=X,Y,Z]`, e.g.
    /// `box:L=10,B=6,D=10@mu=0.95@at=15,3,0`. May be repeated.
    #[arg(long = "lost", value_name = "COMPARTMENT")]
    pub lost: Vec<String>,
    /// Multiply the mesh's coordinates by this factor (after --units).
    #[arg(long, default_value_t = HullSpec::default().scale, allow_hyphen_values = true)]
    pub scale: f64,
    /// The unit of the mesh's coordinates: mm, cm, m, in or ft.
    #[arg(long, default_value_t = HullSpec::default().units)]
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

impl HullOptionArgs {
    /// The hull spec of `source` with these options.
    pub fn spec(&self, source: &str) -> HullSpec {
        HullSpec {
            source: source.to_string(),
            rho: self.rho,
            lost: self.lost.clone(),
            units: self.units.clone(),
            scale: self.scale,
            close_deck: self.close_deck,
            mirror: self.mirror,
            weld_tol: self.weld_tol,
        }
    }
}

impl HullArgs {
    /// The water density ρ (t/m³).
    pub fn rho(&self) -> f64 {
        self.opts.rho
    }

    /// The hull's spec.
    pub fn spec(&self) -> HullSpec {
        self.opts.spec(&self.hull)
    }

    /// Loads the hull ([`HullSpec::build`]), printing what the mesh options
    /// did and mesh warnings to stderr.
    pub fn load(&self) -> Result<Hull, capsize::CapsizeError> {
        let hull = self.spec().build()?;
        for n in hull.notes() {
            eprintln!("capsize: note: {n}");
        }
        for w in hull.warnings() {
            eprintln!("capsize: warning: {w}");
        }
        Ok(hull)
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
    #[arg(long, default_value_t = capsize::ShipLoading::DEFAULT_LCG_M, allow_hyphen_values = true)]
    pub lcg: f64,
    /// Transverse centre of gravity (m, to port).
    #[arg(long, default_value_t = capsize::ShipLoading::DEFAULT_TCG_M, allow_hyphen_values = true)]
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

/// What a command that writes its results into a folder prints: a
/// readable table by default, or the result as JSON or CSV; and whether it
/// shows a progress bar.
#[derive(Args, Clone, Debug)]
pub struct PrintArgs {
    /// Print the whole result as one JSON document (the one written to the
    /// folder).
    #[arg(long, conflicts_with = "csv")]
    pub json: bool,
    /// Print the result as a CSV table.
    #[arg(long)]
    pub csv: bool,
    /// Show no progress bar (none is shown either when stderr is not a
    /// terminal).
    #[arg(long, short)]
    pub quiet: bool,
}

impl PrintArgs {
    /// Prints `table` (readable), else the JSON of `value` or `csv()`, as
    /// asked.
    pub fn print<T: serde::Serialize>(
        &self,
        value: &T,
        csv: impl FnOnce() -> Result<String, crate::output::CsvError>,
        table: impl FnOnce() -> String,
    ) -> crate::CliResult {
        if self.json {
            crate::output::print_json(value)
        } else if self.csv {
            crate::output::print_text(&csv()?)
        } else {
            crate::output::print_text(&table())
        }
    }
}

/// The restoring family of the scaled roll model.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ModelKind {
    /// The escape equation, R(x) = x − x² (hilltop at x = 1).
    Escape,
    /// The symmetric cubic, R(x) = x − x³ (saddles at ±1).
    Cubic,
    /// The seventh-order family of [SCT] x + a1·x³ − a2·x⁵ + (−1−a1+a2)·x⁷.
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
/// `#[command(flatten)] model: ModelArgs`, then `args.model.build()?`):
/// the options of a [`ModelSpec`], its defaults.
///
/// The scaled equation is ẍ + 2ζẋ + d2|ẋ|ẋ + d3ẋ³ + R(x) = B + F cos(Ωτ + ψ0),
/// with x = φ/φ_v and τ = ω0·t (all dimensionless).
#[derive(Args, Clone, Debug)]
pub struct ModelArgs {
    /// Restoring family.
    #[arg(long, value_enum, default_value = RestoringSpec::default().name())]
    pub model: ModelKind,
    /// Seventh-order coefficient a1 (x³).
    #[arg(long, default_value_t = model_spec::DEFAULT_A1, allow_hyphen_values = true)]
    pub a1: f64,
    /// Seventh-order coefficient a2 (−x⁵).
    #[arg(long, default_value_t = model_spec::DEFAULT_A2, allow_hyphen_values = true)]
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
    /// as `wigley:L=100,B=10,T=6.25,D=8`, symmetric about its centreplane;
    /// read with the hull options `--rho`, `--lost`, `--units`, `--scale`,
    /// `--mirror`, `--close-deck` and `--weld-tol`.
    #[arg(long)]
    pub hull: Option<String>,
    #[command(flatten)]
    pub hull_opts: HullOptionArgs,
    /// For `--model hull`: KG, the centre of gravity above z = 0 (m).
    #[arg(long)]
    pub kg: Option<f64>,
    /// For `--model hull`: the displacement volume (m³).
    #[arg(long, conflicts_with = "mass")]
    pub volume: Option<f64>,
    /// For `--model hull`: the displacement mass (t) in water of `--rho`.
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
    #[arg(long, default_value_t = ModelSpec::default().zeta, allow_hyphen_values = true)]
    pub zeta: f64,
    /// Quadratic damping coefficient d2 of |ẋ|ẋ.
    #[arg(long, default_value_t = ModelSpec::default().d2, allow_hyphen_values = true)]
    pub d2: f64,
    /// Cubic damping coefficient d3 of ẋ³.
    #[arg(long, default_value_t = ModelSpec::default().d3, allow_hyphen_values = true)]
    pub d3: f64,
    /// Constant bias B (e.g. steady wind heel moment, scaled).
    #[arg(long, default_value_t = ModelSpec::default().bias, allow_hyphen_values = true)]
    pub bias: f64,
    /// Scaled forcing amplitude F.
    #[arg(long, default_value_t = ModelSpec::default().forcing, allow_hyphen_values = true)]
    pub forcing: f64,
    /// Frequency ratio Ω = ω/ω0.
    #[arg(long, default_value_t = ModelSpec::default().omega, allow_hyphen_values = true)]
    pub omega: f64,
    /// Forcing phase ψ0 in degrees.
    #[arg(long, default_value_t = ModelSpec::default().psi0_deg, allow_hyphen_values = true)]
    pub psi0: f64,
    /// For `--model gz` or `hull`: replace the tabulated curve by its least
    /// squares fit on 0 ≤ φ ≤ φ_v, `seventh` (the family of [SCT]: a1, a2) or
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
    /// The model's spec: the options mapped onto a [`ModelSpec`] (each
    /// family's required options checked here, the values by the spec).
    pub fn spec(&self) -> Result<ModelSpec, BuildError> {
        let restoring = match self.model {
            ModelKind::Escape => RestoringSpec::Escape,
            ModelKind::Cubic => RestoringSpec::Cubic,
            ModelKind::Seventh => RestoringSpec::Seventh {
                a1: self.a1,
                a2: self.a2,
            },
            ModelKind::Poly => {
                if self.coeffs.is_empty() {
                    return Err("--model poly needs --coeffs c0,c1,...".into());
                }
                RestoringSpec::Poly {
                    coeffs: self.coeffs.clone(),
                }
            }
            ModelKind::Gz => RestoringSpec::Gz {
                file: Some(self.gz_file.clone().ok_or("--model gz needs --gz-file")?),
                heel_deg: Vec::new(),
                gz_m: Vec::new(),
                gm_m: self.gm.ok_or("--model gz needs --gm (metres)")?,
            },
            ModelKind::Hull => {
                let source = self.hull.as_deref().ok_or("--model hull needs --hull")?;
                let kg = self.kg.ok_or("--model hull needs --kg (metres)")?;
                RestoringSpec::Hull {
                    hull: self.hull_opts.spec(source),
                    loading: capsize::ShipLoading {
                        mass_t: self.mass,
                        volume_m3: self.volume,
                        kg_m: kg,
                        lcg_m: self.lcg,
                        tcg_m: 0.0,
                    },
                    axis: self.trim_axis.parse()?,
                }
            }
        };
        let fit = match (
            &self.fit,
            matches!(self.model, ModelKind::Gz | ModelKind::Hull),
        ) {
            (None, _) => None,
            (Some(_), false) => return Err("--fit needs --model gz or --model hull".into()),
            (Some(kind), true) => Some(kind.parse()?),
        };
        Ok(ModelSpec {
            restoring,
            fit,
            zeta: self.zeta,
            d2: self.d2,
            d3: self.d3,
            bias: self.bias,
            forcing: self.forcing,
            omega: self.omega,
            psi0_deg: self.psi0,
        })
    }

    /// The default φ_v (deg) for Ak of a built model: a fitted model's
    /// table's, else none (the model's own, see `Model::phi_v_for_ak`).
    pub fn phi_v_hint_deg(&self) -> Option<f64> {
        self.fitted_phi_v_deg.get().copied()
    }

    /// The tabulated curve of `--model gz` or `--model hull`.
    pub fn table(&self) -> Result<TabulatedGz, BuildError> {
        if !matches!(self.model, ModelKind::Gz | ModelKind::Hull) {
            return Err("a tabulated curve needs --model gz or --model hull".into());
        }
        Ok(self.spec()?.restoring.table()?)
    }

    /// Builds and checks the model ([`ModelSpec::build`]).
    pub fn build(&self) -> Result<Model, BuildError> {
        let built = self.spec()?.build_with_fit()?;
        if let Some(p) = built.fitted_phi_v_deg {
            let _ = self.fitted_phi_v_deg.set(p);
        }
        Ok(built.model)
    }
}
