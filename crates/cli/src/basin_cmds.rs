//! `capsize basin`, `capsize integrity`, `capsize integrity-map`: safe basins
//! and their integrity sweeps. Progress bars on stderr, Ctrl-C stops cleanly;
//! sweeps stream their results into a resumable JSON-lines file. Each maps
//! its options onto its spec ([`capsize::spec::basin`]) and runs it.

use crate::CliResult;
use crate::args::BuildError;
use crate::args::ModelArgs;
use crate::outln;
use crate::output::with_ext;
use crate::output::{cancel_flag, progress_bar};
use crate::output::{csv_rows, fixed, print_text, write_atomic};
use crate::plot::{LineChart, Raster, Series};
use capsize::CapsizeError;
use capsize::spec::basin::{BasinSpec, IntegrityMapSpec, IntegritySpec, NumberList, SweepPlan};
use capsize_roll::Model;
use capsize_roll::basin::{Basin, BasinOptions, Monitor, Window};
use capsize_roll::integrity::{IntegrityPoint, pending_basins};
use capsize_roll::sweep_store::SweepStore;
use clap::{Args, Subcommand};
use plotters::style::RGBColor;
use serde::Serialize;
use std::collections::HashSet;
use std::path::{Path, PathBuf};

/// Safe-basin and integrity commands.
#[derive(Subcommand)]
pub enum BasinCommand {
    /// The safe basin on a grid of initial conditions (x0, ẋ0) at phase ψ0:
    /// PNG (safe / capsized to either side, attractor marked) and JSON with
    /// safe_fraction, gim and lim.
    Basin(BasinArgs),
    /// The integrity curve GIM, LIM against F at fixed Ω (the Dover cliff):
    /// CSV, JSON and PNG; streamed to PREFIX.jsonl and resumable.
    #[command(mut_arg("forcing", |a| a.long("model-forcing").hide(true)))]
    Integrity(IntegrityArgs),
    /// The integrity map GIM over (Ω, F): CSV, JSON and PNG; streamed to
    /// PREFIX.jsonl and resumable.
    #[command(mut_arg("forcing", |a| a.long("model-forcing").hide(true)))]
    #[command(mut_arg("omega", |a| a.long("model-omega").hide(true)))]
    #[command(mut_arg("nx", |a| a.default_value(map_grid())))]
    #[command(mut_arg("nv", |a| a.default_value(map_grid())))]
    IntegrityMap(IntegrityMapArgs),
}

/// Grid and integrator settings shared by the basin commands: a
/// [`BasinSpec`] (its defaults; `integrity-map` has a coarser grid).
#[derive(Args, Clone, Debug)]
pub struct GridArgs {
    /// The x window `min,max` (x = φ/φ_v).
    #[arg(long, value_delimiter = ',', default_values_t = BasinSpec::default().x_range, allow_hyphen_values = true)]
    pub x_range: Vec<f64>,
    /// The ẋ window `min,max`.
    #[arg(long, value_delimiter = ',', default_values_t = BasinSpec::default().v_range, allow_hyphen_values = true)]
    pub v_range: Vec<f64>,
    /// Cells along x.
    #[arg(long, default_value_t = BasinSpec::default().nx)]
    pub nx: usize,
    /// Cells along ẋ.
    #[arg(long, default_value_t = BasinSpec::default().nv)]
    pub nv: usize,
    /// Forcing cycles N integrated per point.
    #[arg(long, default_value_t = BasinSpec::default().cycles)]
    pub cycles: u32,
    /// Fixed RK4 steps per forcing cycle (h = T/n).
    #[arg(long, default_value_t = BasinSpec::default().steps_per_cycle)]
    pub steps: usize,
    /// Use the adaptive Dormand–Prince integrator with this relative
    /// tolerance instead of the fixed step (much slower).
    #[arg(long)]
    pub rtol: Option<f64>,
    /// Absolute tolerance of the adaptive integrator (with --rtol).
    #[arg(long, default_value_t = BasinSpec::default().atol)]
    pub atol: f64,
    /// Capsize bounds `x_cap-,x_cap+` (default: 1.5× the saddles' distance
    /// from the equilibrium).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub x_cap: Option<Vec<f64>>,
    /// Transient cycles before the main attractor's Poincaré point is taken.
    #[arg(long, default_value_t = BasinSpec::default().attractor_cycles)]
    pub attractor_cycles: u32,
}

/// Two values `a,b` of the option `name`.
fn pair(name: &str, v: &[f64], what: &str) -> Result<[f64; 2], BuildError> {
    <[f64; 2]>::try_from(v)
        .map_err(|_| format!("{name} takes two values {what}, got {}", v.len()).into())
}

impl GridArgs {
    /// The spec of these options (the phase ψ0 the model's).
    fn spec(&self) -> Result<BasinSpec, BuildError> {
        Ok(BasinSpec {
            x_range: pair("--x-range", &self.x_range, "min,max")?,
            v_range: pair("--v-range", &self.v_range, "min,max")?,
            nx: self.nx,
            nv: self.nv,
            cycles: self.cycles,
            steps_per_cycle: self.steps,
            psi0_deg: None,
            rtol: self.rtol,
            atol: self.atol,
            x_cap: match &self.x_cap {
                Some(b) => Some(pair("--x-cap", b, "x_cap-,x_cap+")?),
                None => None,
            },
            attractor_cycles: self.attractor_cycles,
            reference: true,
        })
    }
}

/// Arguments of `capsize basin`.
#[derive(Args, Clone, Debug)]
pub struct BasinArgs {
    #[command(flatten)]
    model: ModelArgs,
    #[command(flatten)]
    grid: GridArgs,
    /// Write the basin plot here (.png or .svg).
    #[arg(long)]
    png: Option<PathBuf>,
    /// Write the full JSON summary (with the model) here; stdout gets a
    /// short readable summary.
    #[arg(long)]
    json: Option<PathBuf>,
    /// Write the grid as CSV rows `x,xdot,class,capsize_cycle` (class 0 safe,
    /// 1 capsized to x > 0, 2 capsized to x < 0).
    #[arg(long)]
    grid_csv: Option<PathBuf>,
}

/// Arguments of `capsize integrity`.
#[derive(Args, Clone, Debug)]
pub struct IntegrityArgs {
    #[command(flatten)]
    model: ModelArgs,
    #[command(flatten)]
    grid: GridArgs,
    /// Forcing amplitudes F as `start:stop:step` or `a,b,c`.
    #[arg(long = "forcing", id = "forcing_range", default_value_t = IntegritySpec::default().forcings)]
    forcings: NumberList,
    /// Output prefix: PREFIX.jsonl (streamed, resumable), PREFIX.csv,
    /// PREFIX.json and PREFIX.png.
    #[arg(long, default_value = "integrity")]
    out: PathBuf,
}

/// Arguments of `capsize integrity-map`.
#[derive(Args, Clone, Debug)]
pub struct IntegrityMapArgs {
    #[command(flatten)]
    model: ModelArgs,
    #[command(flatten)]
    grid: GridArgs,
    /// Frequency ratios Ω as `start:stop:step` or `a,b,c`.
    #[arg(long = "omega", id = "omega_range", default_value_t = IntegrityMapSpec::default().omegas)]
    omegas: NumberList,
    /// Forcing amplitudes F as `start:stop:step` or `a,b,c`.
    #[arg(long = "forcing", id = "forcing_range", default_value_t = IntegrityMapSpec::default().forcings)]
    forcings: NumberList,
    /// Output prefix: PREFIX.jsonl (streamed, resumable), PREFIX.csv,
    /// PREFIX.json and PREFIX.png.
    #[arg(long, default_value = "integrity_map")]
    out: PathBuf,
}

/// The map's grid default ([`IntegrityMapSpec`]'s), as clap shows it.
fn map_grid() -> &'static str {
    static S: std::sync::OnceLock<String> = std::sync::OnceLock::new();
    S.get_or_init(|| IntegrityMapSpec::default().grid.nx.to_string())
}

impl BasinCommand {
    /// Runs the command.
    pub fn run(self) -> CliResult {
        match self {
            Self::Basin(a) => run_basin(a),
            Self::Integrity(a) => {
                let model = a.model.build()?;
                let spec = IntegritySpec {
                    grid: a.grid.spec()?,
                    forcings: a.forcings,
                };
                run_sweep(&spec.plan(&model)?, &a.out)
            }
            Self::IntegrityMap(a) => {
                let model = a.model.build()?;
                let spec = IntegrityMapSpec {
                    grid: a.grid.spec()?,
                    omegas: a.omegas,
                    forcings: a.forcings,
                };
                run_sweep(&spec.plan(&model)?, &a.out)
            }
        }
    }
}

#[derive(Serialize)]
struct BasinSummary<'a> {
    model: &'a Model,
    window: Window,
    cycles: u32,
    steps_per_cycle: usize,
    integrator: &'static str,
    psi0_deg: f64,
    capsize_bounds: (f64, f64),
    safe_fraction: f64,
    gim: f64,
    lim: f64,
    lim_normalized: f64,
    attractor: Option<[f64; 2]>,
    main_attractor_fraction: f64,
    cells_safe: usize,
    cells_capsized_positive: usize,
    cells_capsized_negative: usize,
    unforced_safe_fraction: f64,
    unforced_lim: f64,
}

fn run_basin(a: BasinArgs) -> CliResult {
    let model = a.model.build()?;
    let spec = a.grid.spec()?;
    let cancel = cancel_flag();
    let cells = (spec.nx * spec.nv) as u64;
    let pb = progress_bar(2 * cells, "basin");
    let inc = |n: u64| pb.inc(n);
    let mon = Monitor {
        cancel,
        progress: &inc,
    };
    let run = spec.run(&model, mon)?;
    pb.finish_and_clear();
    let (model, opts, basin, p) = (&run.model, &run.options, &run.basin, &run.point);
    let reference = run
        .reference
        .ok_or("the basin's unforced reference was not computed")?;
    let summary = BasinSummary {
        model,
        window: opts.window,
        cycles: opts.cycles,
        steps_per_cycle: opts.steps_per_cycle,
        integrator: if opts.tolerance.is_some() {
            "dopri5"
        } else {
            "rk4-fixed"
        },
        psi0_deg: model.forcing.psi0.to_degrees(),
        capsize_bounds: basin.bounds,
        safe_fraction: p.safe_fraction,
        gim: p.gim,
        lim: p.lim,
        lim_normalized: p.lim_normalized,
        attractor: p.attractor,
        main_attractor_fraction: basin.main_attractor_fraction(),
        cells_safe: p.counts[0],
        cells_capsized_positive: p.counts[1],
        cells_capsized_negative: p.counts[2],
        unforced_safe_fraction: reference.safe_fraction,
        unforced_lim: reference.lim,
    };
    if let Some(path) = &a.json {
        write_atomic(path, serde_json::to_string_pretty(&summary)?.as_bytes())?;
    }
    if let Some(path) = &a.grid_csv {
        write_atomic(path, csv_rows(&basin.cells())?.as_bytes())?;
    }
    if let Some(path) = &a.png {
        basin_raster(basin, model, p.gim).save(path)?;
    }
    print_text(&basin_report(&summary))
}

/// The short readable summary of a basin printed to stdout (the full
/// summary, with the model, goes to `--json FILE`).
fn basin_report(s: &BasinSummary) -> String {
    let w = &s.window;
    let f = &s.model.forcing;
    let mut out = String::new();
    outln!(
        out,
        "safe basin: F = {}, Ω = {}, ψ0 = {}°; grid {}×{} over x {}…{}, ẋ {}…{}",
        f.f,
        f.omega,
        s.psi0_deg,
        w.nx,
        w.nv,
        w.x.0,
        w.x.1,
        w.v.0,
        w.v.1
    );
    outln!(
        out,
        "  {} cycles, {} ({} steps a cycle); capsize bounds x = {:.4}, {:.4}",
        s.cycles,
        s.integrator,
        s.steps_per_cycle,
        s.capsize_bounds.0,
        s.capsize_bounds.1
    );
    outln!(
        out,
        "  safe fraction {:.4} (unforced {:.4})",
        s.safe_fraction,
        s.unforced_safe_fraction
    );
    outln!(
        out,
        "  GIM {}   LIM {} (normalised {})",
        fixed(s.gim, 4),
        fixed(s.lim, 4),
        fixed(s.lim_normalized, 4)
    );
    match s.attractor {
        Some([x, v]) => outln!(
            out,
            "  attractor (x, ẋ) = ({x:.4}, {v:.4}), its basin {:.4} of the cells",
            s.main_attractor_fraction
        ),
        None => outln!(out, "  no bounded attractor found"),
    }
    outln!(
        out,
        "  cells: {} safe, {} capsized to x > 0, {} to x < 0",
        s.cells_safe,
        s.cells_capsized_positive,
        s.cells_capsized_negative
    );
    out
}

pub(crate) fn basin_raster(basin: &Basin, model: &Model, gim: f64) -> Raster {
    let w = basin.window;
    Raster {
        legend: crate::plot::Legend::UpperRight,
        title: format!(
            "Safe basin: F = {:.5}, Ω = {}, ψ0 = {}°, {} cycles (GIM {:.3}, safe {:.1}%)",
            model.forcing.f,
            model.forcing.omega,
            model.forcing.psi0.to_degrees(),
            basin.cycles,
            gim,
            100.0 * basin.safe_fraction()
        ),
        x_label: "x0 = φ/φv".into(),
        y_label: "ẋ0".into(),
        nx: w.nx,
        ny: w.nv,
        x_range: w.x,
        y_range: w.v,
        // Safe cells not (yet) on the main attractor get a category of their own.
        cells: basin
            .classes
            .iter()
            .zip(&basin.on_main_attractor)
            .map(|(&c, &m)| {
                if c == 0 && m == 0 && basin.attractor.is_some() {
                    3
                } else {
                    c
                }
            })
            .collect(),
        colors: crate::plot::BASIN_COLORS.to_vec(),
        labels: vec![
            "safe (settles to the main attractor)".into(),
            "capsized to x > 0".into(),
            "capsized to x < 0".into(),
            "safe (other attractor or transient)".into(),
        ],
        markers: basin
            .attractor
            .map(|p| vec![(p[0], p[1], "attractor".to_string())])
            .unwrap_or_default(),
    }
}

fn run_sweep(plan: &SweepPlan, out: &Path) -> CliResult {
    let (model, opts, omegas, forcings, map) = (
        &plan.model,
        &plan.options,
        &plan.omegas[..],
        &plan.forcings[..],
        plan.map,
    );
    let config = plan.config();
    let store_path = with_ext(out, "jsonl");
    let (mut store, mut points) = SweepStore::<IntegrityPoint>::open(&store_path, &config)?;
    let done: HashSet<(usize, usize)> = points.iter().map(|p| (p.i_omega, p.i_f)).collect();
    let is_done = |io: usize, i: usize| done.contains(&(io, i));
    let total_points = omegas.len() * forcings.len();
    if !done.is_empty() {
        eprintln!(
            "capsize: resuming {}: {} of {total_points} points done",
            store_path.display(),
            done.len()
        );
    }
    let cells = opts.window.len() as u64;
    let pb = progress_bar(
        pending_basins(omegas, forcings, &is_done) as u64 * cells,
        config.kind,
    );
    let inc = |n: u64| pb.inc(n);
    let mon = Monitor {
        cancel: cancel_flag(),
        progress: &inc,
    };
    let result = plan.run(mon, &is_done, &mut |p| {
        store.append(&p)?;
        pb.set_message(format!(
            "{} Ω={:.4} F={:.4} GIM={:.3}",
            config.kind, p.omega, p.f, p.gim
        ));
        points.push(p);
        Ok(())
    });
    pb.finish_and_clear();
    if let Err(e) = result {
        if matches!(e, CapsizeError::Roll(capsize_roll::RollError::Interrupted)) {
            return Err(format!(
                "interrupted: {} of {total_points} points saved in {}; run the same command again to resume",
                points.len(),
                store_path.display()
            )
            .into());
        }
        return Err(e.into());
    }
    points.sort_by_key(|p| (p.i_omega, p.i_f));
    let rows: Vec<_> = points.iter().map(IntegrityPoint::row).collect();
    write_atomic(&with_ext(out, "csv"), csv_rows(&rows)?.as_bytes())?;
    #[derive(Serialize)]
    struct Sweep<'a> {
        kind: &'static str,
        model: &'a Model,
        window: Window,
        cycles: u32,
        steps_per_cycle: usize,
        reference: &'static str,
        points: &'a [IntegrityPoint],
    }
    let sweep = Sweep {
        kind: config.kind,
        model,
        window: opts.window,
        cycles: opts.cycles,
        steps_per_cycle: opts.steps_per_cycle,
        reference: "GIM = safe area / safe area of the same model with F = 0 on the same grid, cycles and \
                    integrator (per Omega); LIM = radius of the largest capsize-free disk about the main \
                    attractor's Poincare point, lim_normalized = LIM / (the same about the equilibrium at F = 0)",
        points: &points,
    };
    write_atomic(
        &with_ext(out, "json"),
        serde_json::to_string_pretty(&sweep)?.as_bytes(),
    )?;
    if map {
        map_raster(&points, omegas, forcings, model).save(&with_ext(out, "png"))?;
    } else {
        curve_chart(&points, model, opts).save(&with_ext(out, "png"))?;
    }
    eprintln!(
        "capsize: wrote {}.{{jsonl,csv,json,png}} ({} points)",
        out.display(),
        points.len()
    );
    Ok(())
}

fn curve_chart(points: &[IntegrityPoint], model: &Model, opts: &BasinOptions) -> LineChart {
    LineChart {
        title: format!(
            "Integrity curves: Ω = {}, 2ζ = {}, ψ0 = {}°, {} cycles, {}×{} grid",
            model.forcing.omega,
            model.damping.linear,
            model.forcing.psi0.to_degrees(),
            opts.cycles,
            opts.window.nx,
            opts.window.nv
        ),
        x_label: "forcing amplitude F".into(),
        y_label: "integrity (normalised to F = 0)".into(),
        series: vec![
            Series::line(
                "GIM (safe area / unforced)",
                points.iter().map(|p| (p.f, p.gim)).collect(),
                0,
            ),
            Series::dashed(
                "LIM / LIM(F=0)",
                points.iter().map(|p| (p.f, p.lim_normalized)).collect(),
                1,
            ),
        ],
        y_range: Some((
            0.0,
            points
                .iter()
                .map(|p| p.gim.max(p.lim_normalized))
                .fold(1.0, f64::max)
                + 0.1,
        )),
        ..LineChart::default()
    }
}

/// GIM in ten bands, from dark (0) to pale (≥ 0.9).
fn map_raster(
    points: &[IntegrityPoint],
    omegas: &[f64],
    forcings: &[f64],
    model: &Model,
) -> Raster {
    let (nx, ny) = (omegas.len(), forcings.len());
    let bands = 10usize;
    let mut cells = vec![bands as u8; nx * ny];
    for p in points {
        let band = ((p.gim * bands as f64).floor() as usize).min(bands - 1);
        cells[p.i_f * nx + p.i_omega] = band as u8;
    }
    let mut colors: Vec<RGBColor> = (0..bands)
        .map(|b| {
            // Dark blue (GIM near 0) to pale yellow (GIM near 1).
            let t = (b as f64 + 0.5) / bands as f64;
            let lerp = |a: f64, b: f64| (a + (b - a) * t).round() as u8;
            RGBColor(lerp(20.0, 250.0), lerp(30.0, 236.0), lerp(110.0, 170.0))
        })
        .collect();
    colors.push(RGBColor(200, 200, 200));
    let mut labels: Vec<String> = (0..bands)
        .map(|b| {
            let lo = b as f64 / bands as f64;
            // The top band holds GIM ≥ 0.9: a forced basin may exceed the
            // unforced one inside a clipped window.
            if b + 1 == bands {
                format!("GIM ≥ {lo:.1}")
            } else {
                format!("GIM {lo:.1}–{:.1}", (b + 1) as f64 / bands as f64)
            }
        })
        .collect();
    labels.push("not computed".into());
    let half = |v: &[f64]| {
        if v.len() > 1 {
            0.5 * (v[1] - v[0])
        } else {
            0.005
        }
    };
    Raster {
        legend: crate::plot::Legend::UpperRight,
        title: format!(
            "Integrity map: GIM over (Ω, F), 2ζ = {}",
            model.damping.linear
        ),
        x_label: "frequency ratio Ω".into(),
        y_label: "forcing amplitude F".into(),
        nx,
        ny,
        x_range: (omegas[0] - half(omegas), omegas[nx - 1] + half(omegas)),
        y_range: (
            forcings[0] - half(forcings),
            forcings[ny - 1] + half(forcings),
        ),
        cells,
        colors,
        labels,
        markers: vec![],
    }
}
