//! `capsize waves SHIP.toml --basin`: the safe basin under parametric
//! excitation of the ship in one regular wave at one speed, written as
//! JSON, CSV, a plot and a report in words. The work is
//! `capsize::in_wave::basin`; this only parses and formats.

use crate::CliResult;
use crate::output::{cancel_flag, progress_bar};
use crate::output::{csv_rows, format_number, print_text, write_atomic};
use capsize::ShipFile;
use capsize::in_wave::basin::{ShipParametricBasin, parametric_basin};
use capsize::roll::basin::Monitor;
use capsize::spec::{ParamBasinSpec, WavesSpec};
use clap::Args;
use std::path::Path;

/// The options of `capsize waves --basin` (the wave length, heading and GZ
/// surface settings are `capsize waves`' own).
#[derive(Args, Clone, Debug, Default)]
#[command(next_help_heading = "Parametric basin (with --basin)")]
pub struct ParamBasinArgs {
    /// Write the safe basin over (φ0, φ̇0) under the time-varying restoring
    /// of one wave at one speed (param_basin.{json,csv,md,png}) instead of
    /// the waves report.
    #[arg(long)]
    pub basin: bool,
    /// The wave height H (m); default the steepness times λ.
    #[arg(long, requires = "basin")]
    pub height: Option<f64>,
    /// The ship speed (kn); default 0.
    #[arg(long, requires = "basin")]
    pub speed: Option<f64>,
    /// The crest phase θ0 = 2π·x_c0/λ the cells start at (deg); default 0.
    #[arg(long, requires = "basin")]
    pub crest_phase: Option<f64>,
    /// The initial roll window `min,max` (deg); default ±φ_v.
    #[arg(
        long,
        value_delimiter = ',',
        requires = "basin",
        allow_hyphen_values = true
    )]
    pub roll: Option<Vec<f64>>,
    /// The initial roll rate window `min,max` (deg/s); default ±φ_v·ω0.
    #[arg(
        long,
        value_delimiter = ',',
        requires = "basin",
        allow_hyphen_values = true
    )]
    pub roll_rate: Option<Vec<f64>>,
    /// Cells along φ0 (default 101).
    #[arg(long, requires = "basin")]
    pub nx: Option<usize>,
    /// Cells along φ̇0 (default 101).
    #[arg(long, requires = "basin")]
    pub nv: Option<usize>,
    /// Encounter periods each cell is followed for (default 16).
    #[arg(long, requires = "basin")]
    pub cycles: Option<u32>,
    /// Fixed RK4 steps per encounter period (default 64).
    #[arg(long, requires = "basin")]
    pub steps: Option<usize>,
}

fn pair(name: &str, v: &Option<Vec<f64>>) -> Result<Option<[f64; 2]>, String> {
    match v {
        None => Ok(None),
        Some(v) if v.len() == 2 => Ok(Some([v[0], v[1]])),
        Some(v) => Err(format!("{name} takes two values min,max, got {}", v.len())),
    }
}

impl ParamBasinArgs {
    /// The ship file's `[waves.basin]` (else the defaults) with the options
    /// given here put over it.
    fn spec(&self, file: Option<ParamBasinSpec>) -> Result<ParamBasinSpec, String> {
        let mut s = file.unwrap_or_default();
        s.height_m = self.height.or(s.height_m);
        macro_rules! set {
            ($($f:ident => $g:ident),*) => { $(if let Some(v) = self.$f { s.$g = v; })* };
        }
        set!(speed => speed_kn, crest_phase => crest_phase_deg, nx => nx, nv => nv,
             cycles => cycles, steps => steps_per_cycle);
        if let Some(r) = pair("--roll", &self.roll)? {
            s.roll_deg = Some(r);
        }
        if let Some(r) = pair("--roll-rate", &self.roll_rate)? {
            s.roll_rate_deg_s = Some(r);
        }
        Ok(s)
    }

    /// Runs `capsize waves --basin` for the ship of `file` (at `path`) with
    /// the waves request `waves`, writing into `out`.
    pub fn run(&self, file: &ShipFile, path: &Path, waves: &WavesSpec, out: &Path) -> CliResult {
        let spec = self.spec(waves.basin.clone())?;
        spec.check()?;
        let base = path.parent().unwrap_or(Path::new("."));
        let ship = file.ship(base)?;
        let cancel = cancel_flag();
        let pb = progress_bar((spec.nx * spec.nv) as u64, "parametric basin");
        let inc = |n: u64| pb.inc(n);
        let mon = Monitor {
            cancel,
            progress: &inc,
        };
        let r = parametric_basin(&ship, waves, &spec, mon);
        pb.finish_and_clear();
        let r = r?;
        std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
        let name = if file.name.is_empty() {
            file.hull.source.clone()
        } else {
            file.name.clone()
        };
        write_atomic(
            &out.join("param_basin.json"),
            serde_json::to_string_pretty(&r)?.as_bytes(),
        )?;
        write_atomic(
            &out.join("param_basin.csv"),
            csv_rows(&r.cells())?.as_bytes(),
        )?;
        crate::plot_param::basin_raster(&r, &name).save(&out.join("param_basin.png"))?;
        let md = report(&r, &name, path);
        write_atomic(&out.join("param_basin.md"), md.as_bytes())?;
        print_text(&md)?;
        Ok(())
    }
}

/// The fraction in words: "most", "about half", ...
fn share(f: f64) -> &'static str {
    match f {
        f if f >= 0.995 => "all",
        f if f >= 0.9 => "nearly all",
        f if f >= 0.6 => "most",
        f if f >= 0.4 => "about half",
        f if f >= 0.1 => "a minority",
        f if f > 0.0 => "few",
        _ => "none",
    }
}

fn report(r: &ShipParametricBasin, name: &str, ship: &Path) -> String {
    let heading = crate::output::heading_words(r.heading_deg);
    let mut s = format!(
        "# Parametric roll basin of {name}\n\n\
Ship file `{}`. The wave: λ = {:.3} m, H = {:.4} m (H/λ = {:.4}), period {:.3} s in deep water, {heading}. \
Ship speed {} kn ({:.3} m/s): encounter frequency ω_e = {:.4} rad/s, encounter period T_e = {:.3} s.\n\n\
Over the wave passage GM_T varies from {:.4} m to {:.4} m (mean {:.4} m); the mean GZ curve vanishes at φ_v = {:.2}°. \
On the mean GM the natural roll period is T_φ = {:.3} s (calm water {:.3} s), so T_e/T_φ = {:.3} \
(parametric roll's principal resonance is at T_e/T_φ = 1/2); damping ζ = {:.4}. \
By Floquet theory the upright state is {} here (largest multiplier {:.4}).\n\n",
        ship.display(),
        r.wavelength_m,
        r.height_m,
        r.steepness,
        r.wave_period_s,
        format_number(r.speed_kn),
        r.speed_ms,
        r.omega_e_rad_s,
        r.encounter_period_s,
        r.gm_min_m,
        r.gm_max_m,
        r.gm_mean_m,
        r.phi_v_deg,
        r.natural_period_s,
        r.calm_natural_period_s,
        r.te_over_t_phi,
        r.zeta,
        if r.upright_unstable {
            "**unstable: parametric roll grows from any disturbance**"
        } else {
            "stable"
        },
        r.max_modulus,
    );
    s.push_str(&format!(
        "## The safe basin\n\n{} × {} initial states, roll φ0 from {:.2}° to {:.2}° and roll rate φ̇0 from {:.3} to {:.3} °/s, \
each started with the crest at phase {}° and followed for {} encounter periods ({:.1} s). \
**{:.1}% of them stay safe** ({} of the window), and {:.1}% end on the upright state.\n\n",
        r.roll_deg.len(),
        r.roll_rate_deg_s.len(),
        r.roll_window_deg[0],
        r.roll_window_deg[1],
        r.roll_rate_window_deg_s[0],
        r.roll_rate_window_deg_s[1],
        format_number(r.crest_phase_deg),
        r.basin.basin.cycles,
        f64::from(r.basin.basin.cycles) * r.encounter_period_s,
        100.0 * r.safe_fraction,
        share(r.safe_fraction),
        100.0 * r.upright_fraction,
    ));
    if r.upright_unstable && r.upright_fraction < 0.01 {
        s.push_str("Inside the Ince–Strutt tongue no initial state settles upright: the roll grows into steady parametric roll or capsize.\n\n");
    }
    for n in &r.notes {
        s.push_str(&format!("Note: {n}.\n\n"));
    }
    s.push_str("Files: param_basin.json (everything), param_basin.csv (one row per cell), param_basin.png.\n");
    s
}
