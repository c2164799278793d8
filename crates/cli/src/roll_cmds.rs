//! `capsize roll …`: simulate, poincare, sweep.

use crate::CliResult;
use capsize_roll::{Damping, Forcing, Model, Polynomial, Restoring, TabulatedGz};
use clap::{Args, Subcommand, ValueEnum};
use std::path::PathBuf;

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
    /// Linear damping ratio ζ (D = 2ζẋ + …).
    #[arg(long, default_value_t = 0.05)]
    pub zeta: f64,
    /// Quadratic damping coefficient d2 of |ẋ|ẋ.
    #[arg(long, default_value_t = 0.0)]
    pub d2: f64,
    /// Cubic damping coefficient d3 of ẋ³.
    #[arg(long, default_value_t = 0.0)]
    pub d3: f64,
    /// Constant bias B (e.g. steady wind heel moment, scaled).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub bias: f64,
    /// Scaled forcing amplitude F.
    #[arg(long, default_value_t = 0.06, allow_hyphen_values = true)]
    pub forcing: f64,
    /// Frequency ratio Ω = ω/ω0.
    #[arg(long, default_value_t = 0.85)]
    pub omega: f64,
    /// Forcing phase ψ0 in degrees.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub psi0: f64,
}

/// The error type of [`ModelArgs::build`].
pub type BuildError = Box<dyn std::error::Error + Send + Sync>;

impl ModelArgs {
    /// Builds and checks the model (typed errors for bad values).
    pub fn build(&self) -> Result<Model, BuildError> {
        let restoring = match self.model {
            ModelKind::Escape => Restoring::Polynomial(Polynomial::escape()),
            ModelKind::Cubic => Restoring::Polynomial(Polynomial::symmetric_cubic()),
            ModelKind::Seventh => {
                if !self.a1.is_finite() || !self.a2.is_finite() {
                    return Err("--a1 and --a2 must be finite".into());
                }
                Restoring::Polynomial(Polynomial::seventh_order(self.a1, self.a2))
            }
            ModelKind::Poly => {
                if self.coeffs.is_empty() {
                    return Err("--model poly needs --coeffs c0,c1,...".into());
                }
                Restoring::Polynomial(Polynomial::new(self.coeffs.clone())?)
            }
            ModelKind::Gz => {
                let path = self.gz_file.as_ref().ok_or("--model gz needs --gz-file")?;
                let gm = self.gm.ok_or("--model gz needs --gm (metres)")?;
                let (heel, gz) = read_gz_csv(path)?;
                Restoring::Tabulated(TabulatedGz::from_gz(&heel, &gz, gm)?)
            }
        };
        let damping = Damping {
            linear: 2.0 * self.zeta,
            quadratic: self.d2,
            cubic: self.d3,
        };
        let forcing = Forcing {
            f: self.forcing,
            omega: self.omega,
            psi0: self.psi0.to_radians(),
        };
        Ok(Model::new(restoring, damping, self.bias, forcing)?)
    }
}

/// Reads `heel_deg,gz_m` rows; lines that do not parse as two numbers at the
/// top (a header) are skipped, elsewhere they are an error.
fn read_gz_csv(path: &std::path::Path) -> Result<(Vec<f64>, Vec<f64>), BuildError> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let (mut heel, mut gz) = (Vec::new(), Vec::new());
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let cells: Vec<&str> = line.split([',', ';', '\t', ' ']).filter(|c| !c.is_empty()).collect();
        let parsed: Option<(f64, f64)> = match cells.as_slice() {
            [a, b, ..] => a.parse().ok().zip(b.parse().ok()),
            _ => None,
        };
        match parsed {
            Some((a, b)) => {
                heel.push(a);
                gz.push(b);
            }
            None if heel.is_empty() => continue,
            None => return Err(format!("{}:{}: expected `heel_deg,gz_m`", path.display(), i + 1).into()),
        }
    }
    Ok((heel, gz))
}

/// Roll-dynamics commands.
#[derive(Subcommand)]
pub enum RollCommand {}

impl RollCommand {
    /// Runs the command.
    pub fn run(self) -> CliResult {
        match self {}
    }
}
