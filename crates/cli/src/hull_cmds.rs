//! `capsize hydrostatics`, `equilibrium`, `gz`, `kn`, `criteria` and `scan`.

use crate::CliResult;
use crate::args::{FormatArgs, HullArgs, LoadArgs};
use crate::outln;
use crate::output::{aligned_table, csv, csv_row, fixed, opt, parse_range, print_json, print_text};
use crate::plot::{Legend, LineChart, Panels, Series};
use capsize_hydro::math::Vec3;
use capsize_hydro::{Axis, GzCurve, Orientation, Waterplane};
use clap::{Args, Subcommand};
use std::path::PathBuf;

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
        }
    }
}

/// `capsize hydrostatics`.
#[derive(Args)]
pub struct HydrostaticsArgs {
    #[command(flatten)]
    hull: HullArgs,
    /// Draught at the origin T0 (m).
    #[arg(long, required_unless_present = "drafts", conflicts_with = "drafts")]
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

pub const HYDRO_COLUMNS: [&str; 14] = [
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

pub fn hydro_row(h: &capsize_hydro::Hydrostatics) -> Vec<f64> {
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
                    .and_then(|plane| hull.hydrostatics(&plane, self.hull.rho(), g))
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
        } else if self.drafts.is_some() {
            print_text(&hydrostatics_table(&table, self.heel, self.trim))
        } else {
            print_text(&hydrostatics_block(&table[0]))
        }
    }
}

/// The readable table over drafts at one heel and trim (deg, as given):
/// one row per draft.
fn hydrostatics_table(table: &[capsize_hydro::Hydrostatics], heel: f64, trim: f64) -> String {
    let mut out = String::new();
    outln!(out, "heel {heel} deg, trim {trim} deg");
    // GM_T and MCT need KG: their columns only with --kg.
    let with_g = table.iter().any(|h| h.gmt_m.is_some());
    let rows: Vec<Vec<String>> = table
        .iter()
        .map(|h| {
            let mut r = vec![
                opt(h.draft_m, 3),
                fixed(h.volume_m3, 2),
                fixed(h.displacement_t, 2),
                fixed(h.cob_m[0], 3),
                fixed(h.cob_m[2], 3),
                fixed(h.waterplane_area_m2, 2),
                fixed(h.cof_m[0], 3),
                fixed(h.bmt_m, 3),
                fixed(h.km_m, 3),
                fixed(h.kml_m, 2),
                fixed(h.tpc_t_per_cm, 3),
                fixed(h.wetted_surface_m2, 2),
            ];
            if with_g {
                r.extend([opt(h.gmt_m, 3), opt(h.mct1cm_tm_per_cm, 3)]);
            }
            r
        })
        .collect();
    let mut names = vec![
        "T", "V", "Δ", "LCB", "KB", "A_WP", "LCF", "BM_T", "KM_T", "KM_L", "TPC", "S",
    ];
    let mut units = vec![
        "m", "m3", "t", "m", "m", "m2", "m", "m", "m", "m", "t/cm", "m2",
    ];
    if with_g {
        names.extend(["GM_T", "MCT 1cm"]);
        units.extend(["m", "t.m/cm"]);
    }
    out.push_str(&aligned_table(&names, &units, &rows));
    out
}

/// The readable block of one waterplane's hydrostatics.
fn hydrostatics_block(h: &capsize_hydro::Hydrostatics) -> String {
    let opt = |v: Option<f64>| opt(v, 4);
    let mut out = String::new();
    // The draught at the origin exists while |heel|, |trim| < 90°.
    let draft = h.draft_m.map_or_else(
        || "none (the waterplane is at 90° or more to the keel)".to_string(),
        |t| format!("{t:.4} m"),
    );
    outln!(
        out,
        "draft T0            {draft}   heel {:.3} deg   trim {:.3} deg",
        h.heel_deg,
        h.trim_deg
    );
    outln!(
        out,
        "volume V            {:.4} m3   displacement {:.4} t",
        h.volume_m3,
        h.displacement_t
    );
    outln!(
        out,
        "centre of buoyancy  ({:.4}, {:.4}, {:.4}) m",
        h.cob_m[0],
        h.cob_m[1],
        h.cob_m[2]
    );
    outln!(out, "wetted surface      {:.4} m2", h.wetted_surface_m2);
    outln!(
        out,
        "waterplane area     {:.4} m2   L_WL {:.4} m   B_WL {:.4} m",
        h.waterplane_area_m2,
        h.length_wl_m,
        h.breadth_wl_m
    );
    outln!(
        out,
        "centre of flotation ({:.4}, {:.4}, {:.4}) m",
        h.cof_m[0],
        h.cof_m[1],
        h.cof_m[2]
    );
    outln!(
        out,
        "J_xi, J_eta, D      {:.4}, {:.4}, {:.4} m4",
        h.j_xi_m4,
        h.j_eta_m4,
        h.d_m4
    );
    outln!(
        out,
        "principal J1, J2    {:.4}, {:.4} m4 at {:.3} deg",
        h.j_principal_m4[0],
        h.j_principal_m4[1],
        h.principal_angle_deg
    );
    outln!(out, "BM_T, BM_L          {:.4}, {:.4} m", h.bmt_m, h.bml_m);
    outln!(out, "KM_T, KM_L          {:.4}, {:.4} m", h.km_m, h.kml_m);
    outln!(
        out,
        "GM_T, GM_L          {}, {} m",
        opt(h.gmt_m),
        opt(h.gml_m)
    );
    outln!(
        out,
        "TPC                 {:.4} t/cm   MCT 1 cm {} t.m/cm",
        h.tpc_t_per_cm,
        opt(h.mct1cm_tm_per_cm)
    );
    out
}

/// The hydrostatic curves as naval architects draw them: the draught T
/// up the side, each quantity in its own panel with its unit. MCT 1 cm
/// needs KG; without it the panel shows KM_L.
pub fn hydrostatic_curves(table: &[capsize_hydro::Hydrostatics], name: &str) -> Panels {
    let col = |f: &dyn Fn(&capsize_hydro::Hydrostatics) -> Option<f64>| -> Vec<(f64, f64)> {
        table
            .iter()
            .map(|h| (f(h).unwrap_or(f64::NAN), h.draft_m.unwrap_or(f64::NAN)))
            .collect()
    };
    let drafts = table.iter().filter_map(|h| h.draft_m);
    let (lo, hi) = drafts.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), t| {
        (a.min(t), b.max(t))
    });
    let y_range = (lo < hi).then(|| {
        let pad = 0.04 * (hi - lo);
        (lo - pad, hi + pad)
    });
    let panel = |title: &str, unit: &str, series: Vec<Series>| LineChart {
        title: title.into(),
        x_label: unit.into(),
        y_label: "draught T (m)".into(),
        series,
        y_range,
        legend: Legend::LowerRight,
        ..Default::default()
    };
    let with_mct = table.iter().any(|h| h.mct1cm_tm_per_cm.is_some());
    let last = if with_mct {
        panel(
            "MCT 1 cm",
            "MCT 1 cm (t·m/cm)",
            vec![Series::line("", col(&|h| h.mct1cm_tm_per_cm), 7)],
        )
    } else {
        panel(
            "KM_L (MCT needs --kg)",
            "KM_L (m)",
            vec![Series::line("", col(&|h| Some(h.kml_m)), 7)],
        )
    };
    Panels {
        title: format!("Hydrostatic curves: {name}"),
        cols: 3,
        charts: vec![
            panel(
                "Displacement Δ",
                "Δ (t)",
                vec![Series::line("", col(&|h| Some(h.displacement_t)), 0)],
            ),
            panel(
                "Vertical centres",
                "height above base (m)",
                vec![
                    Series::line("KB", col(&|h| Some(h.cob_m[2])), 1),
                    Series::dashed("KM_T", col(&|h| Some(h.km_m)), 2),
                ],
            ),
            panel(
                "Longitudinal centres",
                "forward of x = 0 (m)",
                vec![
                    Series::line("LCB", col(&|h| Some(h.cob_m[0])), 3),
                    Series::dashed("LCF", col(&|h| Some(h.cof_m[0])), 4),
                ],
            ),
            panel(
                "Waterplane area",
                "A_WP (m²)",
                vec![Series::line("", col(&|h| Some(h.waterplane_area_m2)), 5)],
            ),
            panel(
                "Tonnes per cm immersion",
                "TPC (t/cm)",
                vec![Series::line("", col(&|h| Some(h.tpc_t_per_cm)), 6)],
            ),
            last,
        ],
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
        let load = self.load.loading(self.hull.rho())?;
        let e = hull.equilibrium(&load, self.hull.rho())?;
        if self.json {
            return print_json(&e);
        }
        // Equilibrium::draft_m is the water's height on the z axis: the
        // draught only while |heel| < 90°.
        let draft = match e.draft_m {
            Some(t) if e.heel_deg.abs() < 90.0 => format!("draft T0 {t:.5} m"),
            Some(t) => format!("water at z = {t:.5} m on the ship's z axis (inverted: no draught)"),
            None => "no draft T0: the waterplane is parallel to the z axis".to_string(),
        };
        let mut out = String::new();
        outln!(
            out,
            "{draft}   heel {:.5} deg   trim {:.5} deg   ({} iterations, residual arm {:.2e} m, {})",
            e.heel_deg,
            e.trim_deg,
            e.iterations,
            e.residual_arm_m,
            if e.stable { "stable" } else { "UNSTABLE" }
        );
        outln!(out, "{}", e.note);
        out.push_str(&hydrostatics_block(&e.hydrostatics));
        print_text(&out)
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

/// The initial trim θ0 (deg) of `--initial-trim` ([`capsize::spec::initial_trim_deg`]).
fn initial_trim(
    given: Option<f64>,
    hull: &capsize_hydro::Hull,
    load: &capsize_hydro::Loading,
    rho: f64,
) -> Result<f64, Box<dyn std::error::Error + Send + Sync>> {
    capsize::spec::initial_trim_deg(given, hull, load, rho).map_err(|e| match given {
        Some(_) => format!("--initial-trim: {e}").into(),
        None => e.into(),
    })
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
        let load = self.load.loading(self.hull.rho())?;
        let heels = parse_range(&self.heels)?;
        let axes = axes(&self.axis)?;
        let solver: capsize_hydro::free_trim::Solver = self.solver.parse()?;
        let theta0 = initial_trim(self.initial_trim, &hull, &load, self.hull.rho())?;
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
        let header = [
            "heel_deg", "gz_m", "trim_deg", "ld_mrad", "le_m", "bz_m", "hl_m", "chi_deg",
            "balanced",
        ];
        let values = |p: &capsize_hydro::FreeTrimPoint| {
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
        };
        let mut out = String::new();
        if self.format.csv {
            // One table; with several axes the first column names the axis.
            let several = curves.len() > 1;
            if several {
                out.push_str("axis,");
            }
            out.push_str(&header.join(","));
            out.push('\n');
            for c in &curves {
                for p in &c.points {
                    if several {
                        out.push_str(axis_key(c.axis));
                        out.push(',');
                    }
                    out.push_str(&csv_row(&values(p)));
                    out.push('\n');
                }
            }
            return print_text(&out);
        }
        for (k, c) in curves.iter().enumerate() {
            if k > 0 {
                out.push('\n');
            }
            let gaps: Vec<String> = c
                .unbalanced_intervals_deg
                .iter()
                .map(|g| format!("{}–{}°", g[0], g[1]))
                .collect();
            outln!(
                out,
                "{} (θ0 = {theta0:.4}°, ψ = {}°){}",
                axis_name(c.axis),
                self.azimuth,
                if gaps.is_empty() {
                    String::new()
                } else {
                    format!("; unbalanced: {}", gaps.join(", "))
                }
            );
            let rows: Vec<Vec<String>> = c
                .points
                .iter()
                .map(|p| {
                    vec![
                        format!("{}", p.heel_deg),
                        opt(p.gz_m, 5),
                        opt(p.trim_deg, 4),
                        opt(p.ld_mrad, 5),
                        format!("{:.2e}", p.le_m),
                        opt(p.hl_m, 4),
                        opt(p.chi_deg, 3),
                        if p.balanced { "yes" } else { "no" }.to_string(),
                    ]
                })
                .collect();
            out.push_str(&aligned_table(
                &["heel", "GZ", "trim", "l_d", "l_e", "H_L", "χ", "balanced"],
                &["deg", "m", "deg", "m.rad", "m", "m", "deg", ""],
                &rows,
            ));
        }
        print_text(&out)
    }
}

/// The axis as a CSV key: fixed, x, y or z.
fn axis_key(a: Axis) -> &'static str {
    match a {
        Axis::Fixed => "fixed",
        Axis::X => "x",
        Axis::Y => "y",
        Axis::Z => "z",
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
        let load = self.load.loading(self.hull.rho())?;
        let theta0 = initial_trim(self.initial_trim, &hull, &load, self.hull.rho())?;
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
        let mut out = String::new();
        outln!(
            out,
            "balance roots at heel {}° ({}):",
            self.heel,
            axis_name(o.axis)
        );
        let rows: Vec<Vec<String>> = scan
            .roots
            .iter()
            .map(|r| {
                vec![
                    fixed(r.trim_deg, 4),
                    fixed(r.gz_m, 5),
                    fixed(r.ld_mrad, 5),
                    opt(r.hl_m, 4),
                    format!(
                        "{:?}{}",
                        r.kind,
                        if r.minimum_stability {
                            " (minimum stability)"
                        } else {
                            ""
                        }
                    ),
                ]
            })
            .collect();
        out.push_str(&aligned_table(
            &["trim", "GZ", "l_d", "H_L", "kind"],
            &["deg", "m", "m.rad", "m", ""],
            &rows,
        ));
        print_text(&out)
    }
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
        let load = self.load.loading(self.hull.rho())?;
        let axis: Axis = self.axis.parse()?;
        let report = hull
            .imo_criteria(&load, self.hull.rho(), axis, self.flooding_angle)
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
        let mut out = String::new();
        outln!(out, "IMO 2008 IS Code, Part A 2.2 ({}):", axis_name(axis));
        if let Some(loll) = report.angle_of_loll_deg {
            outln!(
                out,
                "  angle of loll {loll:.3} deg: the upright is unstable (GM0 = {:.4} m)",
                report.gm0_m
            );
        }
        for c in result {
            let actual = opt(c.actual, 4);
            outln!(
                out,
                "  {:<32} required >= {:<6} {:<6} found {:>9}  {}",
                c.name,
                c.required,
                c.unit,
                actual,
                if c.pass { "PASS" } else { "FAIL" }
            );
        }
        outln!(
            out,
            "overall: {}",
            if result.iter().all(|c| c.pass) {
                "PASS"
            } else {
                "FAIL"
            }
        );
        print_text(&out)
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
        let rows: Vec<Vec<String>> = curve
            .points
            .iter()
            .map(|p| {
                vec![
                    format!("{}", p.heel_deg),
                    fixed(p.gz_m, 5),
                    fixed(p.trim_deg, 4),
                    fixed(p.ld_mrad, 5),
                    format!("{:.2e}", p.le_m),
                ]
            })
            .collect();
        let mut out = aligned_table(
            &["heel", "GZ", "trim", "l_d", "l_e"],
            &["deg", "m", "deg", "m.rad", "m"],
            &rows,
        );
        let s = &curve.summary;
        let opt = |v: Option<f64>| opt(v, 4);
        match &s.note {
            Some(note) if !s.positive_stability => outln!(out, "{note}"),
            _ => outln!(
                out,
                "GZ_max {:.4} m at {:.2}°; vanishing angle {}",
                s.gz_max_m,
                s.angle_gz_max_deg,
                s.angle_vanishing_deg
                    .map_or("beyond the curve".to_string(), |v| format!("{v:.2}°"))
            ),
        }
        outln!(
            out,
            "areas 0–30° {}, 0–40° {}, 30–40° {} m.rad; GM0 {} m (upright)",
            opt(s.area_0_30_mrad),
            opt(s.area_0_40_mrad),
            opt(s.area_30_40_mrad),
            opt(s.gm0_m)
        );
        print_text(&out)?;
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
    let mut markers = vec![];
    if s.positive_stability {
        markers.push((
            s.angle_gz_max_deg,
            s.gz_max_m,
            format!("GZ_max {:.3} m at {:.1}°", s.gz_max_m, s.angle_gz_max_deg),
        ));
    }
    if let Some(v) = s.angle_vanishing_deg {
        markers.push((v, 0.0, format!("vanishing {v:.1}°")));
    }
    let area_label = |a: Option<f64>, name: &str| {
        a.map_or(name.to_string(), |a| format!("{name}: {a:.4} m·rad"))
    };
    let title = match &s.note {
        Some(note) if !s.positive_stability => format!("{title} ({note})"),
        _ => title.to_string(),
    };
    LineChart {
        title,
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
                .map(|m| m / self.hull.rho())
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
                    Series::nth(
                        format!("{h}°"),
                        volumes
                            .iter()
                            .zip(&kn)
                            .map(|(v, row)| (v * self.hull.rho(), row[j]))
                            .collect(),
                        j,
                    )
                })
                .collect();
            // Room on the right for the legend, clear of the curves.
            let (d0, d1) = volumes
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                    (a.min(v * self.hull.rho()), b.max(v * self.hull.rho()))
                });
            let span = if d1 > d0 { d1 - d0 } else { d0.abs().max(1.0) };
            LineChart {
                title: format!("KN cross curves: {}", self.hull.hull),
                x_label: "displacement (t)".into(),
                y_label: "KN (m)".into(),
                series,
                x_range: Some((d0 - 0.02 * span, d1 + 0.3 * span)),
                legend: Legend::UpperRight,
                ..Default::default()
            }
            .save(path)?;
        }
        if self.format.json {
            let rows: Vec<_> = volumes
                .iter()
                .zip(&kn)
                .map(|(v, row)| serde_json::json!({"volume_m3": v, "displacement_t": v * self.hull.rho(), "kn_m": row}))
                .collect();
            return print_json(&serde_json::json!({"heels_deg": heels, "curves": rows}));
        }
        if self.format.csv {
            let mut header = vec!["volume_m3".to_string()];
            header.extend(heels.iter().map(|h| format!("kn_{h}_deg_m")));
            let header: Vec<&str> = header.iter().map(String::as_str).collect();
            let rows = volumes
                .iter()
                .zip(&kn)
                .map(|(v, row)| std::iter::once(*v).chain(row.iter().copied()).collect());
            return print_text(&csv(&header, rows));
        }
        // Readable: one row per displacement, KN (m) at each heel.
        let mut names = vec!["Δ".to_string(), "V".to_string()];
        names.extend(heels.iter().map(|h| format!("KN {h}°")));
        let mut units = vec!["t", "m3"];
        units.extend(heels.iter().map(|_| "m"));
        let rows: Vec<Vec<String>> = volumes
            .iter()
            .zip(&kn)
            .map(|(v, row)| {
                [fixed(v * self.hull.rho(), 2), fixed(*v, 2)]
                    .into_iter()
                    .chain(row.iter().map(|k| fixed(*k, 4)))
                    .collect()
            })
            .collect();
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        print_text(&aligned_table(&names, &units, &rows))
    }
}

/// A ship's restoring curve: GZ from the upright equilibrium, the GM_T
/// tangent GZ = GM·φ, and φ_v.
pub fn gz_table_chart(r: &capsize::ShipRestoring, name: &str) -> LineChart {
    let t = &r.table;
    let pts: Vec<(f64, f64)> = t
        .heel_deg
        .iter()
        .copied()
        .zip(t.gz_m.iter().copied())
        .collect();
    let gz_max = t.gz_m.iter().copied().fold(0.0, f64::max);
    let tangent_end = (gz_max / r.gm_m).to_degrees().min(90.0);
    let phi_v = r.phi_v_deg();
    LineChart {
        title: format!("GZ of {name} ({:?} trim axis)", t.axis)
            .replace("Fixed trim axis", "trim held"),
        x_label: "heel φ (deg)".into(),
        y_label: "GZ (m)".into(),
        series: vec![
            Series::line("GZ", pts, 0),
            Series::dashed(
                format!("GM_T = {:.3} m (tangent)", r.gm_m),
                vec![(0.0, 0.0), (tangent_end, r.gm_m * tangent_end.to_radians())],
                6,
            ),
        ],
        markers: vec![(phi_v, 0.0, format!("φ_v {phi_v:.1}°"))],
        legend: Legend::UpperRight,
        ..Default::default()
    }
}
