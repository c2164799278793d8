//! `capsize hydrostatics`, `equilibrium`, `gz`, `kn` and `demo`.

use crate::CliResult;
use crate::output::{csv, parse_range, print_json, print_text, write_atomic};
use crate::plot::{Legend, LineChart, Series};
use capsize_hydro::math::Vec3;
use capsize_hydro::{Axis, GzCurve, Hull, Loading, Orientation, RHO_SEA, Waterplane};
use clap::{Args, Subcommand};
use std::ffi::OsString;
use std::path::{Path, PathBuf};

/// Hull commands.
#[derive(Subcommand)]
pub enum HullCommand {
    /// Hydrostatics at one waterplane, or a table over drafts.
    Hydrostatics(HydrostaticsArgs),
    /// The free-floating equilibrium: draft, heel and trim.
    Equilibrium(EquilibriumArgs),
    /// The righting-arm (GZ) curve.
    Gz(GzArgs),
    /// KN cross curves for a list of displacements.
    Kn(KnArgs),
    /// The IMO 2008 IS Code general stability criteria.
    Criteria(CriteriaArgs),
    /// Azimuth scan: l_e, GZ and l_d against the trim (twist) at one heel.
    Scan(ScanArgs),
    /// Run the built-in demo and write a small report with plots.
    Demo(DemoArgs),
}

impl HullCommand {
    /// Runs the command.
    pub fn run(self) -> CliResult {
        match self {
            Self::Hydrostatics(a) => a.run(),
            Self::Equilibrium(a) => a.run(),
            Self::Gz(a) => a.run(),
            Self::Kn(a) => a.run(),
            Self::Criteria(a) => a.run(),
            Self::Scan(a) => a.run(),
            Self::Demo(a) => a.run(),
        }
    }
}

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
    pub fn loading(&self, rho: f64) -> Result<Loading, capsize_hydro::HydroError> {
        let g = Vec3::new(self.lcg, self.tcg, self.kg);
        match (self.volume, self.mass) {
            (Some(v), _) => Loading::from_volume(v, g),
            (None, Some(m)) => Loading::from_mass(m, rho, g),
            (None, None) => Err(capsize_hydro::HydroError::InvalidParameter {
                name: "displacement",
                reason: "give --volume (m³) or --mass (t)".into(),
            }),
        }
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

/// `capsize hydrostatics`.
#[derive(Args)]
pub struct HydrostaticsArgs {
    #[command(flatten)]
    hull: HullArgs,
    /// Draught at the origin T0 (m).
    #[arg(long, required_unless_present = "drafts")]
    draft: Option<f64>,
    /// A table over drafts: `start:stop:step` or `t1,t2,...` (m).
    #[arg(long)]
    drafts: Option<String>,
    /// Heel φ (deg, positive to port).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    heel: f64,
    /// Trim θ (deg, positive by the bow).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    trim: f64,
    /// KG (m), for GM_T, GM_L and MCT 1 cm.
    #[arg(long)]
    kg: Option<f64>,
    #[command(flatten)]
    format: FormatArgs,
}

const HYDRO_COLUMNS: [&str; 14] = [
    "draft_m",
    "volume_m3",
    "displacement_t",
    "lcb_m",
    "kb_m",
    "waterplane_area_m2",
    "lcf_m",
    "bmt_m",
    "bml_m",
    "km_m",
    "tpc_t_per_cm",
    "wetted_surface_m2",
    "gmt_m",
    "mct1cm_tm_per_cm",
];

fn hydro_row(h: &capsize_hydro::Hydrostatics) -> Vec<f64> {
    vec![
        h.draft_m.unwrap_or(f64::NAN),
        h.volume_m3,
        h.displacement_t,
        h.cob_m[0],
        h.cob_m[2],
        h.waterplane_area_m2,
        h.cof_m[0],
        h.bmt_m,
        h.bml_m,
        h.km_m,
        h.tpc_t_per_cm,
        h.wetted_surface_m2,
        h.gmt_m.unwrap_or(f64::NAN),
        h.mct1cm_tm_per_cm.unwrap_or(f64::NAN),
    ]
}

impl HydrostaticsArgs {
    fn run(self) -> CliResult {
        let hull = self.hull.load()?;
        let g = self.kg.map(|kg| Vec3::new(0.0, 0.0, kg));
        let drafts = match (&self.drafts, self.draft) {
            (Some(s), _) => parse_range(s)?,
            (None, Some(t)) => vec![t],
            (None, None) => unreachable!("clap requires one of --draft, --drafts"),
        };
        let table: Vec<_> = drafts
            .iter()
            .map(|&t| {
                Waterplane::from_draft_heel_trim(t, self.heel, self.trim)
                    .and_then(|plane| hull.hydrostatics(&plane, self.hull.rho, g))
                    .map_err(|e| format!("at draft {t} m: {e}"))
            })
            .collect::<Result<_, String>>()?;
        if let Some(path) = &self.format.plot {
            hydrostatic_curves(&table, &self.hull.hull).save(path)?;
        }
        if self.format.json {
            if self.drafts.is_some() {
                print_json(&table)
            } else {
                print_json(&table[0])
            }
        } else if self.format.csv {
            print_text(&csv(&HYDRO_COLUMNS, table.iter().map(hydro_row)))?;
            Ok(())
        } else {
            for h in &table {
                print_hydrostatics(h);
            }
            Ok(())
        }
    }
}

fn print_hydrostatics(h: &capsize_hydro::Hydrostatics) {
    let opt = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.4}"));
    println!(
        "draft T0            {} m   heel {:.3} deg   trim {:.3} deg",
        opt(h.draft_m),
        h.heel_deg,
        h.trim_deg
    );
    println!(
        "volume V            {:.4} m3   displacement {:.4} t",
        h.volume_m3, h.displacement_t
    );
    println!(
        "centre of buoyancy  ({:.4}, {:.4}, {:.4}) m",
        h.cob_m[0], h.cob_m[1], h.cob_m[2]
    );
    println!("wetted surface      {:.4} m2", h.wetted_surface_m2);
    println!(
        "waterplane area     {:.4} m2   L_WL {:.4} m   B_WL {:.4} m",
        h.waterplane_area_m2, h.length_wl_m, h.breadth_wl_m
    );
    println!(
        "centre of flotation ({:.4}, {:.4}, {:.4}) m",
        h.cof_m[0], h.cof_m[1], h.cof_m[2]
    );
    println!(
        "J_xi, J_eta, D      {:.4}, {:.4}, {:.4} m4",
        h.j_xi_m4, h.j_eta_m4, h.d_m4
    );
    println!(
        "principal J1, J2    {:.4}, {:.4} m4 at {:.3} deg",
        h.j_principal_m4[0], h.j_principal_m4[1], h.principal_angle_deg
    );
    println!("BM_T, BM_L          {:.4}, {:.4} m", h.bmt_m, h.bml_m);
    println!("KM_T, KM_L          {:.4}, {:.4} m", h.km_m, h.kml_m);
    println!("GM_T, GM_L          {}, {} m", opt(h.gmt_m), opt(h.gml_m));
    println!(
        "TPC                 {:.4} t/cm   MCT 1 cm {} t.m/cm",
        h.tpc_t_per_cm,
        opt(h.mct1cm_tm_per_cm)
    );
    println!();
}

fn hydrostatic_curves(table: &[capsize_hydro::Hydrostatics], name: &str) -> LineChart {
    let col = |f: &dyn Fn(&capsize_hydro::Hydrostatics) -> f64| -> Vec<(f64, f64)> {
        table
            .iter()
            .map(|h| (f(h), h.draft_m.unwrap_or(f64::NAN)))
            .collect()
    };
    LineChart {
        title: format!("Hydrostatic curves: {name}"),
        x_label: "length (m)".into(),
        y_label: "draught T (m)".into(),
        series: vec![
            Series::line("KB", col(&|h| h.cob_m[2]), 0),
            Series::line("BM_T", col(&|h| h.bmt_m), 1),
            Series::line("KM_T", col(&|h| h.km_m), 2),
            Series::line("LCB", col(&|h| h.cob_m[0]), 3),
            Series::line("LCF", col(&|h| h.cof_m[0]), 4),
            Series::dashed("TPC (t/cm)", col(&|h| h.tpc_t_per_cm), 5),
        ],
        legend: Legend::LowerRight,
        ..Default::default()
    }
}

/// `capsize equilibrium`.
#[derive(Args)]
pub struct EquilibriumArgs {
    #[command(flatten)]
    hull: HullArgs,
    #[command(flatten)]
    load: LoadArgs,
    /// Print one JSON document.
    #[arg(long)]
    json: bool,
}

impl EquilibriumArgs {
    fn run(self) -> CliResult {
        let hull = self.hull.load()?;
        let load = self.load.loading(self.hull.rho)?;
        let e = hull.equilibrium(&load, self.hull.rho)?;
        if self.json {
            return print_json(&e);
        }
        let draft = e.draft_m.map_or("-".into(), |d| format!("{d:.5}"));
        println!(
            "draft T0 {draft} m   heel {:.5} deg   trim {:.5} deg   ({} iterations, residual arm {:.2e} m, {})",
            e.heel_deg,
            e.trim_deg,
            e.iterations,
            e.residual_arm_m,
            if e.stable { "stable" } else { "UNSTABLE" }
        );
        println!("{}", e.note);
        print_hydrostatics(&e.hydrostatics);
        Ok(())
    }
}

/// `capsize gz`.
#[derive(Args)]
pub struct GzArgs {
    #[command(flatten)]
    hull: HullArgs,
    #[command(flatten)]
    load: LoadArgs,
    /// Heel angles (deg): `start:stop:step` or a list.
    #[arg(long, default_value = "0:90:1", allow_hyphen_values = true)]
    heels: String,
    /// Reference axis: `fixed` (fixed trim), `x` (x', vertical frame
    /// station), `y` (plane of symmetry), `z` (z', initial waterplane: the
    /// curve of minimum stability), or `all`.
    #[arg(long, default_value = "fixed")]
    axis: String,
    /// Initial trim θ0 (deg); by default the trim of the upright waterplane (heel 0, trim balanced).
    /// With `--axis fixed` this is the trim held.
    #[arg(long, alias = "trim", allow_hyphen_values = true)]
    initial_trim: Option<f64>,
    /// Azimuth ψ of the wind screen (deg).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    azimuth: f64,
    /// Free-trim solver: `newton` (iterative) or `krylov` (Krylov–Dargnies
    /// stepping about the axis of floatation).
    #[arg(long, default_value = "newton")]
    solver: String,
    /// Also plot the trim angle against heel to FILE.png|svg.
    #[arg(long, value_name = "FILE")]
    plot_trim: Option<PathBuf>,
    #[command(flatten)]
    format: FormatArgs,
}

/// The axes asked for.
fn axes(s: &str) -> Result<Vec<Axis>, capsize_hydro::HydroError> {
    if s == "all" {
        Ok(vec![Axis::Fixed, Axis::X, Axis::Y, Axis::Z])
    } else {
        Ok(vec![s.parse()?])
    }
}

fn axis_name(a: Axis) -> &'static str {
    match a {
        Axis::Fixed => "fixed trim",
        Axis::X => "x' axis",
        Axis::Y => "y axis",
        Axis::Z => "z' axis (minimum stability)",
    }
}

impl GzArgs {
    fn run(self) -> CliResult {
        let hull = self.hull.load()?;
        let load = self.load.loading(self.hull.rho)?;
        let heels = parse_range(&self.heels)?;
        let axes = axes(&self.axis)?;
        let solver: capsize_hydro::free_trim::Solver = self.solver.parse()?;
        let theta0 = match self.initial_trim {
            Some(t) => t,
            None => hull.upright(&load, self.hull.rho)?.trim_deg,
        };
        if axes == [Axis::Fixed] && self.plot_trim.is_none() {
            let curve = hull.gz_fixed_trim(&load, &heels, theta0)?;
            if let Some(path) = &self.format.plot {
                gz_chart(
                    &curve,
                    &format!("GZ curve, fixed trim {theta0:.3} deg: {}", self.hull.hull),
                )
                .save(path)?;
            }
            return print_curve(&curve, &self.format);
        }
        let curves = axes
            .iter()
            .map(|&axis| {
                hull.gz_free_trim_with(
                    &load,
                    &heels,
                    &Orientation {
                        axis,
                        theta0: theta0.to_radians(),
                        psi: self.azimuth.to_radians(),
                    },
                    solver,
                )
            })
            .collect::<Result<Vec<_>, _>>()?;
        let series = |f: &dyn Fn(&capsize_hydro::FreeTrimPoint) -> Option<f64>| -> Vec<Series> {
            curves
                .iter()
                .enumerate()
                .map(|(k, c)| {
                    Series::line(
                        axis_name(c.axis),
                        c.points
                            .iter()
                            .map(|p| (p.heel_deg, f(p).unwrap_or(f64::NAN)))
                            .collect(),
                        k,
                    )
                })
                .collect()
        };
        let bands: Vec<(f64, f64, String)> = curves
            .iter()
            .filter(|c| c.axis != Axis::Fixed)
            .flat_map(|c| {
                c.unbalanced_intervals_deg
                    .iter()
                    .map(move |g| (g[0], g[1], format!("unbalanced ({})", axis_name(c.axis))))
            })
            .collect();
        let title = |what: &str| {
            format!(
                "{what}: {} (θ0 = {theta0:.3}°, ψ = {}°)",
                self.hull.hull, self.azimuth
            )
        };
        if let Some(path) = &self.format.plot {
            LineChart {
                title: title("Free-trim GZ"),
                x_label: "heel η (deg)".into(),
                y_label: "GZ (m)".into(),
                series: series(&|p| p.gz_m),
                bands: bands.clone(),
                ..Default::default()
            }
            .save(path)?;
        }
        if let Some(path) = &self.plot_trim {
            LineChart {
                title: title("Trim against heel"),
                x_label: "heel η (deg)".into(),
                y_label: "trim or twist τ (deg)".into(),
                series: series(&|p| p.trim_deg),
                bands,
                ..Default::default()
            }
            .save(path)?;
        }
        if self.format.json {
            return if curves.len() == 1 {
                print_json(&curves[0])
            } else {
                print_json(&curves)
            };
        }
        for c in &curves {
            let rows = c.points.iter().map(|p| {
                let o = |v: Option<f64>| v.unwrap_or(f64::NAN);
                vec![
                    p.heel_deg,
                    o(p.gz_m),
                    o(p.trim_deg),
                    o(p.ld_mrad),
                    p.le_m,
                    o(p.bz_m),
                    o(p.hl_m),
                    o(p.chi_deg),
                    f64::from(u8::from(p.balanced)),
                ]
            });
            let table = csv(
                &[
                    "heel_deg", "gz_m", "trim_deg", "ld_mrad", "le_m", "bz_m", "hl_m", "chi_deg",
                    "balanced",
                ],
                rows,
            );
            if !self.format.csv {
                println!(
                    "# {} (θ0 = {theta0:.4}°, ψ = {}°); unbalanced: {:?}",
                    axis_name(c.axis),
                    self.azimuth,
                    c.unbalanced_intervals_deg
                );
            }
            print_text(&table)?;
        }
        Ok(())
    }
}

/// `capsize scan`.
#[derive(Args)]
pub struct ScanArgs {
    #[command(flatten)]
    hull: HullArgs,
    #[command(flatten)]
    load: LoadArgs,
    /// The heel η (deg).
    #[arg(long, allow_hyphen_values = true)]
    heel: f64,
    /// Reference axis: x, y or z (z' scans the twist Ψ over the full circle).
    #[arg(long, default_value = "z")]
    axis: String,
    /// Initial trim θ0 (deg); by default the upright trim (heel 0, trim balanced).
    #[arg(long, allow_hyphen_values = true)]
    initial_trim: Option<f64>,
    /// Azimuth ψ (deg).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    azimuth: f64,
    /// Scan steps over the range.
    #[arg(long, default_value_t = 360)]
    steps: usize,
    #[command(flatten)]
    format: FormatArgs,
}

impl ScanArgs {
    fn run(self) -> CliResult {
        let hull = self.hull.load()?;
        let load = self.load.loading(self.hull.rho)?;
        let theta0 = match self.initial_trim {
            Some(t) => t,
            None => hull.upright(&load, self.hull.rho)?.trim_deg,
        };
        let o = Orientation {
            axis: self.axis.parse()?,
            theta0: theta0.to_radians(),
            psi: self.azimuth.to_radians(),
        };
        let scan = hull.azimuth_scan(&load, self.heel, &o, self.steps)?;
        if let Some(path) = &self.format.plot {
            let pts = |v: &[f64]| {
                scan.trim_deg
                    .iter()
                    .copied()
                    .zip(v.iter().copied())
                    .collect::<Vec<_>>()
            };
            LineChart {
                title: format!(
                    "Scan at heel {}° ({}): {}",
                    self.heel,
                    axis_name(o.axis),
                    self.hull.hull
                ),
                x_label: "trim or twist τ (deg)".into(),
                y_label: "m, m·rad".into(),
                series: vec![
                    Series::line("l_e (m)", pts(&scan.le_m), 0),
                    Series::line("GZ (m)", pts(&scan.gz_m), 1),
                    Series::line("l_d (m·rad)", pts(&scan.ld_mrad), 2),
                ],
                markers: scan
                    .roots
                    .iter()
                    .map(|r| {
                        (
                            r.trim_deg,
                            0.0,
                            format!(
                                "{:?}{}",
                                r.kind,
                                if r.minimum_stability {
                                    " (min. stability)"
                                } else {
                                    ""
                                }
                            ),
                        )
                    })
                    .collect(),
                ..Default::default()
            }
            .save(path)?;
        }
        if self.format.json {
            return print_json(&scan);
        }
        if self.format.csv {
            let rows = (0..scan.trim_deg.len()).map(|k| {
                vec![
                    scan.trim_deg[k],
                    scan.le_m[k],
                    scan.gz_m[k],
                    scan.ld_mrad[k],
                ]
            });
            print_text(&csv(&["trim_deg", "le_m", "gz_m", "ld_mrad"], rows))?;
            return Ok(());
        }
        println!(
            "balance roots at heel {}° ({}):",
            self.heel,
            axis_name(o.axis)
        );
        for r in &scan.roots {
            let hl = r.hl_m.map_or("-".into(), |h| format!("{h:.4}"));
            println!(
                "  trim {:>9.4}°  GZ {:>9.5} m  l_d {:>9.5} m.rad  H_L {hl} m  {:?}{}",
                r.trim_deg,
                r.gz_m,
                r.ld_mrad,
                r.kind,
                if r.minimum_stability {
                    "  <- minimum stability"
                } else {
                    ""
                }
            );
        }
        Ok(())
    }
}

/// The roll model's restoring term from a [`Hull::roll_table`] (GZ over
/// 0–180° from a stable upright equilibrium), scaled by its GM_T.
pub fn restoring_of(
    table: &capsize_hydro::RightingTable,
) -> Result<capsize_roll::TabulatedGz, capsize_roll::RollError> {
    let gm = table.gm_m().unwrap_or(f64::NAN);
    capsize_roll::TabulatedGz::from_gz(&table.heel_deg, &table.gz_m, gm)
}

/// `capsize criteria`.
#[derive(Args)]
pub struct CriteriaArgs {
    #[command(flatten)]
    hull: HullArgs,
    #[command(flatten)]
    load: LoadArgs,
    /// Reference axis of the GZ curve: fixed, x, y or z.
    #[arg(long, default_value = "fixed")]
    axis: String,
    /// Downflooding angle θf (deg).
    #[arg(long)]
    flooding_angle: Option<f64>,
    /// Print one JSON document.
    #[arg(long)]
    json: bool,
}

impl CriteriaArgs {
    fn run(self) -> CliResult {
        let hull = self.hull.load()?;
        let load = self.load.loading(self.hull.rho)?;
        let axis: Axis = self.axis.parse()?;
        let report = hull
            .imo_criteria(&load, self.hull.rho, axis, self.flooding_angle)
            .map_err(|e| match e {
                capsize_hydro::HydroError::Unbalanced { .. } => {
                    format!("{e}: criteria need a whole curve")
                }
                e => e.to_string(),
            })?;
        let result = &report.criteria;
        if self.json {
            return print_json(&report);
        }
        println!("IMO 2008 IS Code, Part A 2.2 ({}):", axis_name(axis));
        if let Some(loll) = report.angle_of_loll_deg {
            println!(
                "  angle of loll {loll:.3} deg: the upright is unstable (GM0 = {:.4} m)",
                report.gm0_m
            );
        }
        for c in result {
            let actual = c.actual.map_or("-".to_string(), |a| format!("{a:.4}"));
            println!(
                "  {:<32} required >= {:<6} {:<6} found {:>9}  {}",
                c.name,
                c.required,
                c.unit,
                actual,
                if c.pass { "PASS" } else { "FAIL" }
            );
        }
        println!(
            "overall: {}",
            if result.iter().all(|c| c.pass) {
                "PASS"
            } else {
                "FAIL"
            }
        );
        Ok(())
    }
}

fn print_curve(curve: &GzCurve, format: &FormatArgs) -> CliResult {
    if format.json {
        return print_json(curve);
    }
    let rows = curve
        .points
        .iter()
        .map(|p| vec![p.heel_deg, p.gz_m, p.trim_deg, p.ld_mrad, p.le_m, p.bz_m]);
    let table = csv(
        &["heel_deg", "gz_m", "trim_deg", "ld_mrad", "le_m", "bz_m"],
        rows,
    );
    if format.csv {
        print_text(&table)?;
    } else {
        println!(
            "{:>9} {:>10} {:>9} {:>10} {:>10}",
            "heel deg", "GZ m", "trim deg", "l_d m.rad", "l_e m"
        );
        for p in &curve.points {
            println!(
                "{:>9.2} {:>10.5} {:>9.4} {:>10.5} {:>10.2e}",
                p.heel_deg, p.gz_m, p.trim_deg, p.ld_mrad, p.le_m
            );
        }
        let s = &curve.summary;
        let opt = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.4}"));
        println!(
            "GZ_max {:.4} m at {:.2} deg; vanishing angle {} deg; areas 0-30 {} , 0-40 {} , 30-40 {} m.rad; GM0 {} m",
            s.gz_max_m,
            s.angle_gz_max_deg,
            opt(s.angle_vanishing_deg),
            opt(s.area_0_30_mrad),
            opt(s.area_0_40_mrad),
            opt(s.area_30_40_mrad),
            opt(s.gm0_m)
        );
    }
    Ok(())
}

/// The GZ chart: the curve, its areas to 30° and 30–40° shaded, GZ_max marked.
pub fn gz_chart(curve: &GzCurve, title: &str) -> LineChart {
    let pts: Vec<(f64, f64)> = curve.points.iter().map(|p| (p.heel_deg, p.gz_m)).collect();
    let within = |a: f64, b: f64| {
        pts.iter()
            .copied()
            .filter(|p| p.0 >= a && p.0 <= b)
            .collect::<Vec<_>>()
    };
    let s = &curve.summary;
    let mut markers = vec![(
        s.angle_gz_max_deg,
        s.gz_max_m,
        format!("GZ_max {:.3} m at {:.1}°", s.gz_max_m, s.angle_gz_max_deg),
    )];
    if let Some(v) = s.angle_vanishing_deg {
        markers.push((v, 0.0, format!("vanishing {v:.1}°")));
    }
    let area_label = |a: Option<f64>, name: &str| {
        a.map_or(name.to_string(), |a| format!("{name}: {a:.4} m·rad"))
    };
    LineChart {
        title: title.into(),
        x_label: "heel φ (deg)".into(),
        y_label: "GZ (m)".into(),
        series: vec![Series::line("GZ", pts.clone(), 0)],
        areas: vec![
            (
                within(0.0, 30.0),
                2,
                area_label(s.area_0_30_mrad, "area 0-30°"),
            ),
            (
                within(30.0, 40.0),
                3,
                area_label(s.area_30_40_mrad, "area 30-40°"),
            ),
        ],
        markers,
        // The legend on the side away from GZ_max, clear of its label.
        legend: match pts.first().zip(pts.last()) {
            Some((a, b)) if s.angle_gz_max_deg < 0.5 * (a.0 + b.0) => Legend::UpperRight,
            _ => Legend::UpperLeft,
        },
        ..Default::default()
    }
}

/// `capsize kn`.
#[derive(Args)]
pub struct KnArgs {
    #[command(flatten)]
    hull: HullArgs,
    /// Displacement volumes (m³): `start:stop:step` or a list.
    #[arg(long, conflicts_with = "masses")]
    volumes: Option<String>,
    /// Displacement masses (t): `start:stop:step` or a list.
    #[arg(long)]
    masses: Option<String>,
    /// Heel angles (deg).
    #[arg(long, default_value = "0:90:10")]
    heels: String,
    #[command(flatten)]
    format: FormatArgs,
}

impl KnArgs {
    fn run(self) -> CliResult {
        let hull = self.hull.load()?;
        let volumes: Vec<f64> = match (&self.volumes, &self.masses) {
            (Some(v), _) => parse_range(v)?,
            (None, Some(m)) => parse_range(m)?
                .into_iter()
                .map(|m| m / self.hull.rho)
                .collect(),
            (None, None) => return Err("give --volumes (m³) or --masses (t)".into()),
        };
        let heels = parse_range(&self.heels)?;
        let kn = hull.kn_curves(&volumes, &heels)?;
        if let Some(path) = &self.format.plot {
            let series = heels
                .iter()
                .enumerate()
                .map(|(j, h)| {
                    Series::line(
                        format!("{h}°"),
                        volumes
                            .iter()
                            .zip(&kn)
                            .map(|(v, row)| (v * self.hull.rho, row[j]))
                            .collect(),
                        j,
                    )
                })
                .collect();
            LineChart {
                title: format!("KN cross curves: {}", self.hull.hull),
                x_label: "displacement (t)".into(),
                y_label: "KN (m)".into(),
                series,
                ..Default::default()
            }
            .save(path)?;
        }
        if self.format.json {
            let rows: Vec<_> = volumes
                .iter()
                .zip(&kn)
                .map(|(v, row)| serde_json::json!({"volume_m3": v, "displacement_t": v * self.hull.rho, "kn_m": row}))
                .collect();
            return print_json(&serde_json::json!({"heels_deg": heels, "curves": rows}));
        }
        let mut header = vec!["volume_m3".to_string()];
        header.extend(heels.iter().map(|h| format!("kn_{h}_deg_m")));
        let header: Vec<&str> = header.iter().map(String::as_str).collect();
        let rows = volumes
            .iter()
            .zip(&kn)
            .map(|(v, row)| std::iter::once(*v).chain(row.iter().copied()).collect());
        print_text(&csv(&header, rows))?;
        Ok(())
    }
}

/// `capsize demo`.
#[derive(Args)]
pub struct DemoArgs {
    /// The folder to write the report into.
    #[arg(long, default_value = "report")]
    out: PathBuf,
}

impl DemoArgs {
    fn run(self) -> CliResult {
        std::fs::create_dir_all(&self.out).map_err(|e| format!("{}: {e}", self.out.display()))?;
        // Freeboard 1.75 m and KG 4.9 m: GM ≈ 0.38 m, GZ_max ≈ 0.18 m near
        // 30° and vanishing near 62°, the shape of a real ship's curve.
        let spec = "wigley:L=100,B=10,T=6.25,D=8,nx=120,nz_below=24,nz_above=8";
        let hull = Hull::from_spec_or_path(spec)?;
        let rho = RHO_SEA;
        let kg = 4.9;
        let g = Vec3::new(0.0, 0.0, kg);
        let drafts: Vec<f64> = (1..=16).map(|i| 0.5 * i as f64).collect();
        let table = drafts
            .iter()
            .map(|&t| {
                hull.hydrostatics(
                    &Waterplane::from_draft_heel_trim(t, 0.0, 0.0)?,
                    rho,
                    Some(g),
                )
            })
            .collect::<Result<Vec<_>, _>>()?;
        write_atomic(
            &self.out.join("hydrostatics.csv"),
            csv(&HYDRO_COLUMNS, table.iter().map(hydro_row)).as_bytes(),
        )?;
        hydrostatic_curves(&table, "Wigley hull").save(&self.out.join("hydrostatic_curves.png"))?;
        let design = hull.hydrostatics(
            &Waterplane::from_draft_heel_trim(6.25, 0.0, 0.0)?,
            rho,
            Some(g),
        )?;
        let load = Loading::from_volume(design.volume_m3, g)?;
        let eq = hull.equilibrium(&load, rho)?;
        let heels: Vec<f64> = (0..=180).map(|i| i as f64).collect();
        let curve = hull.gz_fixed_trim(&load, &heels, 0.0)?;
        write_atomic(
            &self.out.join("gz.json"),
            serde_json::to_string_pretty(&curve)?.as_bytes(),
        )?;
        gz_chart(
            &curve,
            &format!("GZ curve of the Wigley hull, level keel, KG = {kg} m"),
        )
        .save(&self.out.join("gz.png"))?;
        let mut report = demo_report(spec, &design, &eq, &curve, kg);
        let hull_args = format!(
            "--model hull --hull {spec} --kg {kg} --volume {}",
            load.volume
        );
        report.push_str(&demo_roll(
            &self.out,
            &hull.roll_table(&load, rho, Axis::Fixed)?,
            &hull_args,
        )?);
        write_atomic(&self.out.join("report.md"), report.as_bytes())?;
        println!("{report}");
        let files = [
            "report.md",
            "hydrostatics.csv",
            "hydrostatic_curves.png",
            "gz.json",
            "gz.png",
            "gz.csv",
            "melnikov.png",
            "capsize_diagram.png",
            "capsize_diagram.csv",
            "capsize_diagram.json",
            "basin.png",
        ];
        println!("wrote {}", display_files(&self.out, &files));
        Ok(())
    }
}

/// The demo's capsize diagram: its methods, forcing range and Ω points.
const DIAGRAM_OPTIONS: [&str; 6] = [
    "--method",
    "hb,hb-7,shooting",
    "--f-max",
    "0.4",
    "--points",
    "41",
];

/// From the hull to capsize: the GZ curve becomes the restoring term of the
/// roll equation, R(x) = GZ(φ_v x)/(GM·φ_v); then the Melnikov threshold of
/// transient capsize and the safe basin just above it.
fn demo_roll(
    out: &Path,
    righting: &capsize_hydro::RightingTable,
    hull_args: &str,
) -> Result<String, Box<dyn std::error::Error + Send + Sync>> {
    use capsize_roll::basin::{BasinOptions, Monitor, Window, compute_basin};
    use capsize_roll::melnikov::Melnikov;
    use capsize_roll::{Damping, Forcing, Model, Restoring};
    let (heels, gz) = (&righting.heel_deg, &righting.gz_m);
    let gm = righting.gm_m().unwrap_or(f64::NAN);
    let table = restoring_of(righting)?;
    let phi_v = table.phi_v;
    let zeta = 0.05;
    let omega = 0.9;
    let model = Model::new(
        Restoring::Tabulated(table),
        Damping::linear_ratio(zeta),
        0.0,
        Forcing {
            f: 0.0,
            omega,
            psi0: 0.0,
        },
    )?;
    let mel = Melnikov::new(&model)?;
    let omegas: Vec<f64> = (0..=100).map(|i| 0.4 + 0.012 * i as f64).collect();
    let points = mel.curve(&omegas, phi_v)?;
    LineChart {
        title: format!("Melnikov threshold of transient capsize, Wigley hull, ζ = {zeta}"),
        x_label: "frequency ratio Ω = ω/ω0".into(),
        y_label: "wave slope Ak".into(),
        series: vec![Series::line(
            "Ak_min(Ω) = F_M·φ_v/Ω²",
            points.iter().map(|p| (p.omega, p.ak)).collect(),
            1,
        )],
        ..Default::default()
    }
    .save(&out.join("melnikov.png"))?;
    let best = mel.criterion1(0.4, 1.6, phi_v)?;
    // The capsize diagram, by the same code as `capsize loci` on the table.
    let gz_csv = out.join("gz.csv");
    write_atomic(
        &gz_csv,
        csv(
            &["heel_deg", "gz_m"],
            heels.iter().zip(gz).map(|(&h, &g)| vec![h, g]),
        )
        .as_bytes(),
    )?;
    let (gm_arg, zeta_arg) = (format!("{gm}"), format!("{zeta}"));
    let mut diagram_args: Vec<OsString> = ["--model", "gz", "--gz-file"].map(OsString::from).into();
    diagram_args.push(gz_csv.clone().into());
    diagram_args.extend(["--gm", &gm_arg, "--zeta", &zeta_arg].map(OsString::from));
    diagram_args.extend(DIAGRAM_OPTIONS.map(OsString::from));
    diagram_args.push("--out".into());
    diagram_args.push(out.join("capsize_diagram").into());
    let diagram =
        crate::loci_cmds::capsize_diagram(crate::loci_cmds::loci_args(diagram_args.clone())?)?;
    let mut wedge_rows = String::new();
    for m in diagram["methods"].as_array().into_iter().flatten() {
        let low = &m["lowest_point"];
        let num = |v: &serde_json::Value| v.as_f64().map_or("-".into(), |v| format!("{v:.4}"));
        wedge_rows.push_str(&format!(
            "| {} | {} | {} | {} |\n",
            m["method"].as_str().unwrap_or("?"),
            num(&low["f0"]),
            num(&low["omega_f"]),
            num(&low["ak0"]),
        ));
    }
    let command = std::iter::once("capsize loci".to_string())
        .chain(
            diagram_args
                .iter()
                .map(|a| a.to_string_lossy().into_owned()),
        )
        .collect::<Vec<_>>()
        .join(" ");
    let diagram_opts = DIAGRAM_OPTIONS.join(" ");
    let f_m = mel.threshold(omega)?;
    let forced = model.with_forcing_amplitude(1.25 * f_m);
    let mut opts = BasinOptions::new(Window::new((-1.2, 1.2), (-1.0, 1.0), 201, 201)?);
    opts.cycles = 16;
    let basin = compute_basin(&forced, &opts, Monitor::none())?;
    let unforced = compute_basin(&model, &opts, Monitor::none())?;
    let gim = basin.safe_area() / unforced.safe_area();
    crate::basin_cmds::basin_raster(&basin, &forced, gim).save(&out.join("basin.png"))?;
    Ok(format!(
        "\n## From the hull to capsize\n\n\
The GZ curve above becomes the restoring term of the scaled roll equation \
ẍ + 2ζẋ + R(x) = F cos Ωτ with R(x) = GZ(φ_v x)/(GM·φ_v), φ_v = {:.1}°, GM = {gm:.4} m, ζ = {zeta}.\n\n\
- Melnikov criterion 1 over Ω ∈ [0.4, 1.6]: min F_M = {:.5} at Ω = {:.3}; min Ak = {:.5} at Ω = {:.3}.\n\
- At Ω = {omega}: F_M = {f_m:.5}. With F = 1.25·F_M = {:.5} the safe basin after 16 cycles keeps \
{:.1}% of the window (GIM = {gim:.3} against the unforced basin).\n\n\
![Melnikov](melnikov.png)\n\n\
### Capsize diagram\n\n\
The steady-state wedge: the fold of the non-resonant response and the symmetry-breaking \
(pitchfork) instability of the resonant one, by one-harmonic and seven-harmonic balance and by \
shooting, under the Melnikov curve of transient capsize. Its lowest point (F0 at Ω0, and Ak0 = min F·φ_v/Ω²):\n\n\
| method | F0 | Ω0 | Ak0 |\n|---|---|---|---|\n{wedge_rows}\n\
Reproduce with `{command}`, or straight from the hull with \
`capsize loci {hull_args} {diagram_opts}`.\n\n\
![capsize diagram](capsize_diagram.png)\n\n![basin](basin.png)\n",
        phi_v.to_degrees(),
        best.f_min,
        best.omega_f,
        best.ak_min,
        best.omega_ak,
        1.25 * f_m,
        100.0 * basin.safe_fraction(),
    ))
}

fn display_files(dir: &Path, names: &[&str]) -> String {
    names
        .iter()
        .map(|n| dir.join(n).display().to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

fn demo_report(
    spec: &str,
    h: &capsize_hydro::Hydrostatics,
    e: &capsize_hydro::Equilibrium,
    c: &GzCurve,
    kg: f64,
) -> String {
    let s = &c.summary;
    let opt = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.4}"));
    format!(
        "# capsize demo report\n\nHull: `{spec}` (keel at z = 0, midships at x = 0), sea water ρ = {RHO_SEA} t/m³, KG = {kg} m.\n\n\
## Hydrostatics at the design draught T = 6.25 m\n\n\
| quantity | value |\n|---|---|\n| volume V | {:.3} m³ |\n| displacement Δ | {:.3} t |\n| KB | {:.4} m |\n| waterplane area | {:.3} m² |\n| BM_T | {:.4} m |\n| BM_L | {:.3} m |\n| KM_T | {:.4} m |\n| GM_T | {} m |\n| GM_L | {} m |\n| TPC | {:.4} t/cm |\n| MCT 1 cm | {} t·m/cm |\n| wetted surface | {:.3} m² |\n\n\
## Equilibrium\n\ndraught {} m, heel {:.6}°, trim {:.6}° ({}).\n\n\
## GZ curve (level keel)\n\n\
| GZ_max | angle of GZ_max | vanishing angle | area 0–30° | area 0–40° | area 30–40° | GM0 |\n|---|---|---|---|---|---|---|\n\
| {:.4} m | {:.2}° | {}° | {} m·rad | {} m·rad | {} m·rad | {} m |\n\n\
![GZ](gz.png)\n\n![hydrostatic curves](hydrostatic_curves.png)\n",
        h.volume_m3,
        h.displacement_t,
        h.cob_m[2],
        h.waterplane_area_m2,
        h.bmt_m,
        h.bml_m,
        h.km_m,
        opt(h.gmt_m),
        opt(h.gml_m),
        h.tpc_t_per_cm,
        opt(h.mct1cm_tm_per_cm),
        h.wetted_surface_m2,
        opt(e.draft_m),
        e.heel_deg,
        e.trim_deg,
        if e.stable { "stable" } else { "unstable" },
        s.gz_max_m,
        s.angle_gz_max_deg,
        opt(s.angle_vanishing_deg),
        opt(s.area_0_30_mrad),
        opt(s.area_0_40_mrad),
        opt(s.area_30_40_mrad),
        opt(s.gm0_m),
    )
}
