//! `capsize hydrostatics`: one waterplane or a table over drafts, and the
//! hydrostatic curves.

use crate::CliResult;
use crate::args::{FormatArgs, HullArgs};
use crate::outln;
use crate::output::{aligned_table, csv_rows, fixed, opt, parse_range, print_json, print_text};
use crate::plot::{Legend, LineChart, Panels, Series};
use capsize::spec::HydrostaticsSpec;
use clap::Args;

/// `capsize hydrostatics`.
#[derive(Args)]
pub struct HydrostaticsArgs {
    #[command(flatten)]
    hull: HullArgs,
    /// Draught at the origin T0 (m).
    #[arg(
        long,
        required_unless_present_any = ["drafts", "draft_aft"],
        conflicts_with_all = ["drafts", "draft_aft"]
    )]
    draft: Option<f64>,
    /// Load by draughts: the draught at the aft perpendicular T_A (m, up
    /// the ship's z from the hull's lowest point), with --draft-fwd; the
    /// trim follows from them (--trim is not taken).
    #[arg(long, requires = "draft_fwd", conflicts_with_all = ["drafts", "trim"], allow_hyphen_values = true)]
    draft_aft: Option<f64>,
    /// The draught at the forward perpendicular T_F (m), with --draft-aft.
    #[arg(long, requires = "draft_aft", allow_hyphen_values = true)]
    draft_fwd: Option<f64>,
    /// The perpendiculars `AFT,FWD` (x, m) for --draft-aft/--draft-fwd; by
    /// default the hull's ends.
    #[arg(long, value_name = "AFT,FWD", allow_hyphen_values = true)]
    perpendiculars: Option<String>,
    /// Stations of the sectional area curve A(x) at one waterplane (spread
    /// over the waterline's length; in --json and the readable output).
    #[arg(long, default_value_t = HydrostaticsSpec::default().stations)]
    stations: usize,
    /// A table over drafts: `start:stop:step` or `t1,t2,...` (m).
    #[arg(long)]
    drafts: Option<String>,
    /// Heel φ (deg, positive to port).
    #[arg(long, default_value_t = HydrostaticsSpec::default().heel_deg, allow_hyphen_values = true)]
    heel: f64,
    /// Trim θ (deg, positive by the bow).
    #[arg(long, default_value_t = HydrostaticsSpec::default().trim_deg, allow_hyphen_values = true)]
    trim: f64,
    /// KG (m), for GM_T, GM_L and MCT 1 cm.
    #[arg(long)]
    kg: Option<f64>,
    #[command(flatten)]
    format: FormatArgs,
}

/// The table over drafts as CSV: a [`capsize_hydro::HydrostaticsRow`]
/// per waterplane.
pub fn hydro_csv(table: &[capsize_hydro::Hydrostatics]) -> Result<String, crate::output::CsvError> {
    let rows: Vec<_> = table.iter().map(capsize_hydro::Hydrostatics::row).collect();
    csv_rows(&rows)
}

/// One waterplane's hydrostatics with its sectional area curve, as
/// `--json` prints it.
#[derive(serde::Serialize)]
struct WithSections<'a> {
    #[serde(flatten)]
    hydrostatics: &'a capsize_hydro::Hydrostatics,
    sectional_area_curve: Option<capsize_hydro::form::SectionalAreaCurve>,
}

impl HydrostaticsArgs {
    /// The request: these options mapped onto a [`HydrostaticsSpec`].
    fn spec(&self) -> Result<HydrostaticsSpec, Box<dyn std::error::Error + Send + Sync>> {
        let perpendiculars_m = match &self.perpendiculars {
            Some(s) => match parse_range(s)?[..] {
                [a, f] => Some([a, f]),
                _ => {
                    return Err(format!(
                        "--perpendiculars takes AFT,FWD (two stations, m), got {s:?}"
                    )
                    .into());
                }
            },
            None => None,
        };
        Ok(HydrostaticsSpec {
            draft_m: self.draft,
            drafts_m: self.drafts.as_deref().map(parse_range).transpose()?,
            draft_aft_m: self.draft_aft,
            draft_fwd_m: self.draft_fwd,
            perpendiculars_m,
            heel_deg: self.heel,
            trim_deg: self.trim,
            kg_m: self.kg,
            stations: self.stations,
            rho: self.hull.rho(),
        })
    }

    pub fn run(self) -> CliResult {
        let hull = self.hull.load()?;
        let spec = self.spec()?;
        let planes = spec.planes(&hull)?;
        let table: Vec<_> = planes
            .iter()
            .map(|p| {
                spec.at(&hull, &p.plane)
                    .map_err(|e| format!("{}: {e}", p.label))
            })
            .collect::<Result<_, String>>()?;
        let sections = match (spec.is_table(), planes.first()) {
            (false, Some(p)) => Some(
                spec.sections(&hull, &p.plane)
                    .map_err(|e| format!("{}: {e}", p.label))?,
            ),
            _ => None,
        };
        if let Some(path) = &self.format.plot {
            hydrostatic_curves(&table, &self.hull.hull).save(path)?;
        }
        if self.format.json {
            if self.drafts.is_some() {
                print_json(&table)
            } else {
                print_json(&WithSections {
                    hydrostatics: &table[0],
                    sectional_area_curve: sections,
                })
            }
        } else if self.format.csv {
            print_text(&hydro_csv(&table)?)?;
            Ok(())
        } else if self.drafts.is_some() {
            print_text(&hydrostatics_table(&table, self.heel, self.trim))
        } else {
            let mut out = hydrostatics_block(&table[0]);
            if let Some(c) = &sections {
                out.push_str(&sections_block(c));
            }
            print_text(&out)
        }
    }
}

/// The sectional area curve as a readable table.
fn sections_block(c: &capsize_hydro::form::SectionalAreaCurve) -> String {
    let rows: Vec<Vec<String>> = c
        .x_m
        .iter()
        .zip(&c.area_m2)
        .map(|(x, a)| vec![fixed(*x, 3), fixed(*a, 4)])
        .collect();
    let mut out = String::from("sectional area curve\n");
    out.push_str(&aligned_table(&["x", "A(x)"], &["m", "m2"], &rows));
    out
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
pub(super) fn hydrostatics_block(h: &capsize_hydro::Hydrostatics) -> String {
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
    if let Some(f) = &h.form {
        outln!(
            out,
            "C_B, C_M, C_P, C_WP {:.4}, {:.4}, {:.4}, {:.4}   (on L_WL, B_WL, T {:.4} m; A_M {:.4} m2 at x {:.3} m)",
            f.c_b,
            f.c_m,
            f.c_p,
            f.c_wp,
            f.depth_m,
            f.midship_area_m2,
            f.midship_x_m
        );
    }
    if let Some(k) = &h.stiffness {
        let r = k.reference_m;
        outln!(
            out,
            "stiffness C (heave, roll, pitch; kN/m, kN, kN.m/rad) about ({:.3}, {:.3}, {:.3}) m",
            r[0],
            r[1],
            r[2]
        );
        for row in &k.matrix {
            outln!(
                out,
                "  {:>16.6e} {:>16.6e} {:>16.6e}",
                row[0],
                row[1],
                row[2]
            );
        }
    }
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
