//! `capsize diagram SHIP.toml`: a ship's capsize diagram in scaled units and
//! in waves (period in s, height in m); and the formatting of a
//! [`CapsizeDiagram`] (chart, CSV, JSON) shared with `capsize loci` and the
//! demo.

use crate::CliResult;
use crate::args::PrintArgs;
use crate::output::{aligned_table, bar, csv_rows, fixed, reporter, with_ext, write_atomic};
use crate::plot::{Legend, LineChart, Series};
use capsize::diagram::{BoundaryStatus, DimensionalDiagram, Measure};
use capsize::roll::ship::wave_slope;
use capsize::waves::{WAVE_PERIOD_RANGE_S, WaveScale};
use capsize::{CapsizeDiagram, ShipFile};
use clap::{Args, ValueEnum};
use serde_json::json;
use std::path::{Path, PathBuf};

/// Which quantity the capsize diagram plots.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum DiagramAxis {
    /// The scaled forcing F.
    F,
    /// The wave slope Ak = F·φ_v/Ω².
    Ak,
}

/// The colours of the methods, in order (6 is the Melnikov curve's).
const METHOD_COLORS: [usize; 7] = [0, 1, 2, 3, 4, 5, 7];

/// The chart of a capsize diagram, with an optional overlay curve.
pub fn diagram_chart(
    d: &CapsizeDiagram,
    axis: DiagramAxis,
    overlay: Option<Vec<(f64, f64)>>,
) -> LineChart {
    let phi_v = d.phi_v_deg.to_radians();
    let to_y = |w: f64, f: f64| match axis {
        DiagramAxis::F => f,
        DiagramAxis::Ak => wave_slope(f, w, phi_v),
    };
    let opt_y = |w: f64, f: Option<f64>| f.map_or(f64::NAN, |f| to_y(w, f));
    let mut series = Vec::new();
    let mut markers = Vec::new();
    let mut y_max: f64 = 0.0;
    if let Some(m) = &d.melnikov {
        series.push(Series::dashed(
            "Melnikov",
            m.curve
                .iter()
                .map(|p| (p.omega, to_y(p.omega, p.f)))
                .collect(),
            6,
        ));
    }
    let measure = match axis {
        DiagramAxis::F => Measure::F,
        DiagramAxis::Ak => Measure::Ak,
    };
    for (k, w) in d.wedges.iter().enumerate() {
        let color = METHOD_COLORS[k % METHOD_COLORS.len()];
        // Where the headline finds the wedge is not the capsize boundary
        // (below or above the simulated escape), its fold lines say so.
        let source = format!("{}: wedge", w.method);
        let not_capsize = d.headline.iter().any(|r| {
            r.measure == measure
                && r.source == source
                && matches!(
                    r.status,
                    BoundaryStatus::NotCapsize | BoundaryStatus::EscapesBelow
                )
        });
        let caveat = if not_capsize {
            " (not the capsize boundary here)"
        } else {
            ""
        };
        let fold = w.points.iter().map(|p| (p.omega, opt_y(p.omega, p.f_fold)));
        let inst = w
            .points
            .iter()
            .map(|p| (p.omega, opt_y(p.omega, p.f_instability)));
        let bound: Vec<(f64, f64)> = w
            .points
            .iter()
            .map(|p| (p.omega, opt_y(p.omega, p.f)))
            .collect();
        y_max = bound
            .iter()
            .map(|p| p.1)
            .filter(|v| v.is_finite())
            .fold(y_max, f64::max);
        let low = w.lowest_point.map(|l| match axis {
            DiagramAxis::F => (l.omega_f, l.f0),
            DiagramAxis::Ak => (l.omega_ak, l.ak0),
        });
        let low_txt = low.map_or(String::new(), |(x, y)| format!(", lowest ({x:.3}, {y:.4})"));
        series.push(Series::line(
            format!("{}: fold{caveat}", w.method),
            fold.collect(),
            color,
        ));
        series.push(Series::dashed(
            format!("{}: {:?}{caveat}", w.method, w.instability).to_lowercase(),
            inst.collect(),
            color,
        ));
        series.push(Series::points(
            format!("{}: wedge{low_txt}{caveat}", w.method),
            bound,
            color,
        ));
        if let Some((x, y)) = low {
            markers.push((x, y, String::new()));
        }
        if let Some(two) = &w.two_parameter {
            let corner_txt = two.lowest_point.map_or(String::new(), |c| {
                format!(", lowest ({:.4}, {:.5})", c.omega, to_y(c.omega, c.f))
            });
            for (i, l) in two.loci.iter().enumerate() {
                let label = if i == 0 {
                    format!("{}: two-parameter loci{corner_txt}", w.method)
                } else {
                    String::new()
                };
                let pts = l.omega.iter().zip(&l.f).map(|(&o, &f)| (o, to_y(o, f)));
                series.push(Series::dashed(label, pts.collect(), color));
            }
            if let Some(c) = two.lowest_point {
                markers.push((c.omega, to_y(c.omega, c.f), String::new()));
            }
        }
    }
    if let Some(sim) = &d.simulated {
        let pts = sim
            .points
            .iter()
            .map(|p| (p.omega, opt_y(p.omega, p.f_escape)));
        series.push(Series::line(
            "simulated escape (the capsize boundary)",
            pts.collect(),
            4,
        ));
    }
    if let Some(points) = overlay {
        series.push(Series::line("overlay", points, 4));
    }
    let y_label = match axis {
        DiagramAxis::F => "F (scaled forcing)".to_string(),
        DiagramAxis::Ak => format!("Ak (wave slope, φ_v = {:.1}°)", d.phi_v_deg),
    };
    let n_labels = series.iter().filter(|s| !s.name.is_empty()).count() as f64;
    // The title names only what is drawn.
    let mut drawn = Vec::new();
    if d.melnikov.is_some() {
        drawn.push("Melnikov curve");
    }
    if !d.wedges.is_empty() {
        drawn.push("steady-state wedge");
    }
    if d.simulated.is_some() {
        drawn.push("simulated escape");
    }
    let title = match drawn.split_last() {
        None => "Capsize diagram".to_string(),
        Some((last, [])) => format!("Capsize diagram: {last}"),
        Some((last, rest)) => format!("Capsize diagram: {} and {last}", rest.join(", ")),
    };
    LineChart {
        title,
        x_label: "Ω = ω/ω0".into(),
        y_label,
        series,
        markers,
        // Head room above the curves for the legend, a line per series.
        y_range: (y_max > 0.0).then_some((0.0, (1.25 + 0.05 * n_labels) * y_max)),
        x_range: Some((d.options.omega_min, d.options.omega_max)),
        ..Default::default()
    }
}

/// The diagram as CSV: its rows ([`CapsizeDiagram::rows`]), with each
/// row's wave when a wave scale is given.
pub fn diagram_csv(
    d: &CapsizeDiagram,
    scale: Option<&WaveScale>,
) -> Result<String, crate::output::CsvError> {
    csv_rows(&d.rows(scale))
}

/// The diagram's criteria in one small document (printed by `capsize loci`).
pub fn diagram_summary(d: &CapsizeDiagram) -> serde_json::Value {
    let melnikov = d.melnikov.as_ref().map(|m| {
        json!({
            "separatrix": m.separatrix,
            "criterion1": m.criterion1,
            "criterion2_area_S": m.criterion2_area_ak,
        })
    });
    let methods: Vec<_> = d
        .wedges
        .iter()
        .map(|w| {
            let mut j =
                json!({"method": w.method, "lowest_point": w.lowest_point, "area_Ak": w.area_ak});
            if let Some(two) = &w.two_parameter {
                j["two_parameter_lowest_point"] = json!(two.lowest_point.map(|c| json!({
                    "omega": c.omega, "F": c.f, "Ak": c.ak, "amplitude": c.amplitude
                })));
            }
            j
        })
        .collect();
    let simulated = d.simulated.as_ref().map(|s| {
        s.points
            .iter()
            .map(|p| json!({"omega": p.omega, "F_escape": p.f_escape}))
            .collect::<Vec<_>>()
    });
    json!({"phi_v_deg": d.phi_v_deg, "melnikov": melnikov, "methods": methods,
           "simulated_escape": simulated, "findings": d.findings,
           "simulated_lowest_point": d.simulated_lowest_point,
           "headline": d.headline, "omitted": d.omitted})
}

/// Writes PREFIX.csv, PREFIX.json (the whole diagram) and PREFIX.png.
pub fn write_diagram(
    prefix: &Path,
    d: &CapsizeDiagram,
    axis: DiagramAxis,
    overlay: Option<Vec<(f64, f64)>>,
) -> CliResult {
    write_atomic(&with_ext(prefix, "csv"), diagram_csv(d, None)?.as_bytes())?;
    write_atomic(
        &with_ext(prefix, "json"),
        serde_json::to_string_pretty(d)?.as_bytes(),
    )?;
    diagram_chart(d, axis, overlay).save(&with_ext(prefix, "png"))?;
    Ok(())
}

/// The diagram in waves: wave height H (m) against wave period T_w (s),
/// with the breaking limit and the natural roll period.
pub fn waves_chart(w: &DimensionalDiagram, title: &str) -> LineChart {
    let mut series = Vec::new();
    for (k, c) in w.curves.iter().enumerate() {
        let pts = c.waves.iter().map(|v| (v.t_w_s, v.h_m)).collect();
        if c.name == "melnikov" {
            series.push(Series::dashed("Melnikov (transient)", pts, 6));
        } else if c.name == "simulated escape" {
            series.push(Series::line(c.name.clone(), pts, 4));
        } else {
            let color = METHOD_COLORS[(k.saturating_sub(1)) % METHOD_COLORS.len()];
            series.push(Series::line(c.name.clone(), pts, color));
        }
    }
    series.push(Series::dashed(
        "breaking H/λ = 1/7",
        w.breaking.iter().map(|v| (v.t_w_s, v.h_m)).collect(),
        3,
    ));
    // Up to a little above the breaking limit: higher waves do not exist.
    let h_max = w
        .breaking
        .iter()
        .map(|v| v.h_m)
        .filter(|h| h.is_finite())
        .fold(0.0, f64::max);
    let t = w.natural_period_s;
    LineChart {
        title: title.into(),
        x_label: "wave period T_w (s)".into(),
        y_label: "wave height H (m)".into(),
        series,
        bands: vec![(t * 0.995, t * 1.005, format!("T_φ = {t:.2} s"))],
        y_range: (h_max > 0.0).then_some((0.0, 1.3 * h_max)),
        legend: Legend::UpperRight,
        ..Default::default()
    }
}

/// `capsize diagram`: the capsize diagram of a ship described in a TOML
/// file, scaled and in waves.
#[derive(Args)]
pub struct DiagramArgs {
    /// The ship description (TOML): hull, loading, roll particulars.
    ship: PathBuf,
    /// The ship file's loading condition (by default its `[loading]`, else
    /// its first condition).
    #[arg(long)]
    condition: Option<String>,
    /// The folder to write into: diagram.{json,csv}, capsize_diagram.png,
    /// waves.png, gz.png and report.md.
    #[arg(long, default_value = "diagram")]
    out: PathBuf,
    #[command(flatten)]
    print: PrintArgs,
}

impl DiagramArgs {
    /// Runs the command.
    pub fn run(self) -> CliResult {
        let file = ShipFile::read(&self.ship)?;
        let base = self.ship.parent().unwrap_or(Path::new("."));
        let pb = bar("diagram", self.print.quiet);
        let report = capsize::report::ship_diagram_in(
            &file,
            base,
            self.condition.as_deref(),
            &reporter(&pb),
        )?;
        pb.finish_and_clear();
        std::fs::create_dir_all(&self.out).map_err(|e| format!("{}: {e}", self.out.display()))?;
        let out = &self.out;
        let d = &report.diagram;
        let csv_text = diagram_csv(d, Some(&report.waves.scale))?;
        write_atomic(&out.join("diagram.csv"), csv_text.as_bytes())?;
        write_atomic(
            &out.join("diagram.json"),
            serde_json::to_string_pretty(&report)?.as_bytes(),
        )?;
        diagram_chart(d, DiagramAxis::Ak, None).save(&out.join("capsize_diagram.png"))?;
        let name = if report.name.is_empty() {
            &file.hull.source
        } else {
            &report.name
        };
        waves_chart(&report.waves, &format!("Capsize diagram in waves: {name}"))
            .save(&out.join("waves.png"))?;
        crate::hull_cmds::gz_table_chart(&report.restoring, name).save(&out.join("gz.png"))?;
        let md = report_markdown(&report, name, &self.ship);
        write_atomic(&out.join("report.md"), md.as_bytes())?;
        for w in &report.warnings {
            eprintln!("capsize: warning: {w}");
        }
        self.print.print(
            &report,
            || Ok(csv_text.clone()),
            || headline_table(&report, name, out),
        )
    }
}

/// The headline of a ship's diagram as a readable table: each criterion's
/// lowest points as waves, what each is, and what was not computed.
fn headline_table(r: &capsize::report::ShipDiagram, name: &str, out: &Path) -> String {
    let w = &r.waves;
    let mut s = format!(
        "Capsize diagram of {name} in {}: GM {} m, φ_v {}°, Δ {} t, T_φ {} s\n\n",
        out.display(),
        fixed(r.restoring.gm_m, 4),
        fixed(r.restoring.phi_v_deg(), 2),
        fixed(r.displacement_t, 2),
        fixed(w.natural_period_s, 3)
    );
    let rows: Vec<Vec<String>> = w
        .headline
        .iter()
        .map(|h| {
            let name_of = |v: serde_json::Value| v.as_str().unwrap_or("").replace('_', " ");
            let measure = name_of(serde_json::to_value(h.row.measure).unwrap_or_default());
            let status = name_of(serde_json::to_value(h.row.status).unwrap_or_default());
            let capsize = r
                .diagram
                .capsize_boundary(h.row.measure)
                .is_some_and(|c| c == &h.row);
            let mut row = vec![
                format!("lowest {measure}"),
                h.row.source.clone(),
                if capsize {
                    format!("{status} (capsize)")
                } else {
                    status
                },
            ];
            match &h.wave {
                Some(v) => row.extend([
                    fixed(v.omega, 4),
                    fixed(v.f, 5),
                    fixed(v.ak, 5),
                    fixed(v.t_w_s, 2),
                    fixed(v.h_m, 2),
                    fixed(v.steepness, 4),
                    v.unrealisable_words()
                        .map_or("yes".to_string(), |why| format!("no: {why}")),
                ]),
                None => row.extend(std::iter::repeat_n("-".to_string(), 7)),
            }
            row
        })
        .collect();
    s.push_str(&aligned_table(
        &[
            "criterion",
            "curve",
            "what it is",
            "Ω",
            "F",
            "Ak",
            "T_w",
            "H",
            "H/λ",
            "realisable",
        ],
        &["", "", "", "", "", "", "s", "m", "", ""],
        &rows,
    ));
    for o in &r.diagram.omitted {
        s.push_str(&format!("not computed: {}: {}\n", o.part, o.reason));
    }
    for n in &r.damping_notes {
        s.push_str(&format!("damping: {n}\n"));
    }
    s.push_str("\nThe report, with what each row means: report.md.\n");
    s
}

fn report_markdown(r: &capsize::report::ShipDiagram, name: &str, ship: &Path) -> String {
    let w = &r.waves;
    let mut s = format!(
        "# Capsize diagram: {name}\n\n\
Ship file `{}`. GM_T = {:.4} m upright (the GZ curve's slope at 0: {:.4} m), φ_v = {:.2}°, \
Δ = {:.2} t, natural roll period T_φ = {:.3} s (ω0 = {:.5} rad/s), effective wave slope coefficient r = {}.\n\n\
Scaled roll equation ẍ + D(ẋ) + R(x) = F cos Ωτ with R(x) = GZ(φ_v x)/(GM·φ_v), \
D(ẋ) = {:.5}ẋ + {:.5}|ẋ|ẋ + {:.5}ẋ³.\n\n",
        ship.display(),
        r.restoring.gm_m,
        r.restoring.slope_gm_m,
        r.restoring.phi_v_deg(),
        r.displacement_t,
        w.natural_period_s,
        w.scale.omega0,
        w.scale.r,
        r.model.damping.linear,
        r.model.damping.quadratic,
        r.model.damping.cubic,
    );
    let (t_lo, t_hi) = WAVE_PERIOD_RANGE_S;
    s.push_str(&format!(
        "Criterion 1, the lowest points. **Capsize** marks the lowest capsize boundary of each measure \
(the simulated escape where it was computed; otherwise the wedge's loss of stability, unchecked). \
A wave is realisable when H/λ ≤ 1/7 (not breaking) and {t_lo} s ≤ T_w ≤ {t_hi} s (ocean wind waves and swell, Munk 1950); \
where the lowest point is not, the lowest realisable point of the same curve follows it.\n\n"
    ));
    s.push_str(
        "| criterion | curve | what it is | Ω | F | Ak | T_w (s) | H (m) | H/λ | realisable |\n|---|---|---|---|---|---|---|---|---|---|\n",
    );
    let d = &r.diagram;
    let row = |s: &mut String, label: &str, curve: &str, what: &str, v: &capsize::waves::Wave| {
        let real = v
            .unrealisable_words()
            .map_or("yes".to_string(), |why| format!("**no**: {why}"));
        s.push_str(&format!(
            "| {label} | {curve} | {what} | {:.4} | {:.5} | {:.5} | {:.3} | {:.3} | {:.5} | {real} |\n",
            v.omega, v.f, v.ak, v.t_w_s, v.h_m, v.steepness
        ));
    };
    for h in &w.headline {
        let label = match h.row.measure {
            Measure::F => "lowest F",
            Measure::Ak => "lowest Ak",
        };
        let capsize = d
            .capsize_boundary(h.row.measure)
            .is_some_and(|c| c == &h.row);
        // The note says what the row is; the capsize boundary and a wedge
        // that is not one are set in bold.
        let note = h
            .row
            .note
            .replacen("not a capsize boundary", "**not a capsize boundary**", 1);
        let what = match (capsize, h.row.status) {
            (true, _) => format!("**Capsize.** {note}"),
            (false, BoundaryStatus::Transient) => format!("transient capsize: {note}"),
            _ => note,
        };
        let Some(wave) = &h.wave else {
            s.push_str(&format!(
                "| {label} | {} | {what} | | | | | | | |\n",
                h.row.source
            ));
            continue;
        };
        row(&mut s, label, &h.row.source, &what, wave);
        if !wave.realisable {
            match &h.realisable_lowest {
                Some(v) => row(
                    &mut s,
                    &format!("{label}, realisable"),
                    &h.row.source,
                    "the lowest realisable grid point of the same curve",
                    v,
                ),
                None => s.push_str(&format!(
                    "| {label}, realisable | {} | no point of this curve is a realisable wave | | | | | | | |\n",
                    h.row.source
                )),
            }
        }
    }
    for o in &d.omitted {
        s.push_str(&format!(
            "| — | {} | **not computed**: {} | | | | | | | |\n",
            o.part, o.reason
        ));
    }
    s.push_str("\nAreas under the curves in Ak over Ω (criterion 2):\n\n");
    if let Some(m) = &r.diagram.melnikov {
        s.push_str(&format!("- Melnikov: {:.5}\n", m.criterion2_area_ak));
    }
    for wg in &r.diagram.wedges {
        s.push_str(&format!("- {} wedge: {:.5}\n", wg.method, wg.area_ak));
    }
    if !w.breaking_crossings.is_empty() {
        s.push_str(
            "\nWhere the curves meet the breaking limit H/λ = 1/7 (candidates for Ω1, Ω2):\n\n",
        );
        for (n, om) in &w.breaking_crossings {
            s.push_str(&format!(
                "- {n}: Ω = {om:.4}, T_w = {:.3} s\n",
                w.scale.wave(*om, 0.0).t_w_s
            ));
        }
    }
    for o in &r.diagram.omitted {
        s.push_str(&format!("\n**Not computed: {}.** {}\n", o.part, o.reason));
    }
    if let Some(t) = &r.restoring.table.truncated {
        s.push_str(&format!("\n**Note.** The GZ table: {t}.\n"));
    }
    for f in &r.diagram.findings {
        s.push_str(&format!("\n**Note.** {f}\n"));
    }
    for warn in &r.warnings {
        s.push_str(&format!("\n**Warning.** {warn}\n"));
    }
    for n in &r.damping_notes {
        s.push_str(&format!("\n**Damping.** {n}\n"));
    }
    s.push_str(
        "\n![capsize diagram](capsize_diagram.png)\n\n![in waves](waves.png)\n\n![GZ](gz.png)\n",
    );
    s
}

#[cfg(test)]
mod legend_tests {
    use super::*;
    use capsize::hydro::{Axis, Hull};
    use capsize::roll::{Damping, Forcing, Model, Restoring};
    use capsize::{DiagramOptions, Ship, ShipLoading, capsize_diagram};

    /// The wide barge of `tests/app/diagram_headline.rs` (stiffening, then
    /// softening): its hb-7 wedge lies below the simulated escape.
    fn barge_model() -> Model {
        let hull = Hull::from_spec_or_path("box:L=120,B=20,D=10").unwrap();
        let loading = ShipLoading {
            mass_t: None,
            volume_m3: Some(14400.0),
            kg_m: 7.25,
            lcg_m: 0.0,
            tcg_m: 0.0,
        };
        let ship = Ship::new(hull, "barge", 1.025, loading).unwrap();
        let r = ship.restoring(Axis::Fixed).unwrap();
        Model::new(
            Restoring::Tabulated(r.curve.clone()),
            Damping::linear_ratio(0.05),
            0.0,
            Forcing {
                f: 0.0,
                omega: 1.0,
                psi0: 0.0,
            },
        )
        .unwrap()
    }

    fn opts(methods: &[&str]) -> DiagramOptions {
        DiagramOptions {
            omega_min: 1.05,
            omega_max: 1.15,
            points: 3,
            methods: methods.iter().map(|s| s.to_string()).collect(),
            f_max: 0.6,
            ..DiagramOptions::default()
        }
    }

    const CAVEAT: &str = "(not the capsize boundary here)";

    #[test]
    fn a_wedge_that_is_not_the_capsize_boundary_says_so_in_the_legend() {
        let model = barge_model();
        let d = capsize_diagram(&model, &opts(&["hb-7", "simulation"])).unwrap();
        for (axis, measure) in [(DiagramAxis::F, Measure::F), (DiagramAxis::Ak, Measure::Ak)] {
            let row = d
                .headline
                .iter()
                .find(|r| r.measure == measure && r.source == "hb-7: wedge")
                .unwrap();
            assert!(
                matches!(
                    row.status,
                    BoundaryStatus::NotCapsize | BoundaryStatus::EscapesBelow
                ),
                "{:?}",
                row.status
            );
            let chart = diagram_chart(&d, axis, None);
            let names: Vec<&str> = chart.series.iter().map(|s| s.name.as_str()).collect();
            let wedge: Vec<&&str> = names.iter().filter(|n| n.starts_with("hb-7")).collect();
            // The fold, the instability and the wedge: each says it.
            assert!(wedge.len() >= 3, "{names:?}");
            assert!(wedge.iter().all(|n| n.contains(CAVEAT)), "{names:?}");
            // The boundary a reader takes for capsize is labelled so.
            assert!(names.contains(&"simulated escape (the capsize boundary)"));
        }
        // Without the simulation the wedge is the (unchecked) boundary: no
        // caveat.
        let d = capsize_diagram(&model, &opts(&["hb-7"])).unwrap();
        let chart = diagram_chart(&d, DiagramAxis::Ak, None);
        assert!(chart.series.iter().any(|s| s.name.starts_with("hb-7")));
        assert!(chart.series.iter().all(|s| !s.name.contains(CAVEAT)));
    }
}
