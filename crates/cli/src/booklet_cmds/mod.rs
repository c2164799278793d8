//! `capsize booklet`: a ship's stability booklet, one page per loading
//! condition, as markdown with PNG plots and the whole as JSON.

use crate::CliResult;
use crate::args::PrintArgs;
use crate::output::{bar, capitalised, reporter, write_atomic};
use crate::plot::{Legend, LineChart, Series};
use capsize::ShipFile;
use capsize::booklet::{Booklet, ConditionPage, JudgedPage};
use capsize::hydro::criteria::Criterion;
use clap::Args;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

mod charts;
mod page;

use charts::{gz_chart, kn_chart, weather_chart};
use page::{criteria_summary, limiting_kg_markdown, page_markdown};

/// The arguments of `capsize booklet`.
#[derive(Args, Debug)]
pub struct BookletArgs {
    /// The ship description (TOML): hull, lightship, tanks, loading
    /// conditions, openings, wind.
    ship: PathBuf,
    /// The folder to write into: booklet.md, booklet.html (self-contained,
    /// plots inline as SVG, for printing), booklet.json and the plots.
    #[arg(long, default_value = "booklet")]
    out: PathBuf,
    #[command(flatten)]
    print: PrintArgs,
}

impl BookletArgs {
    /// Runs the command.
    pub fn run(self) -> CliResult {
        let file = ShipFile::read(&self.ship)?;
        let base = self.ship.parent().unwrap_or(Path::new("."));
        let pb = bar("booklet", self.print.quiet);
        let b = capsize::booklet::booklet_with(&file, base, &reporter(&pb))?;
        pb.finish_and_clear();
        std::fs::create_dir_all(&self.out).map_err(|e| format!("{}: {e}", self.out.display()))?;
        for (k, p) in b.pages.iter().enumerate() {
            if let Some(j) = &p.judged {
                for ext in ["png", "svg"] {
                    gz_chart(p, j).save(&self.out.join(format!("gz_{}.{ext}", k + 1)))?;
                    kn_chart(p, j).save(&self.out.join(format!("kn_{}.{ext}", k + 1)))?;
                    if let Some(w) = weather_chart(p, j) {
                        w.save(&self.out.join(format!("weather_{}.{ext}", k + 1)))?;
                    }
                }
            }
        }
        let sgisc_plotted = match b
            .sgisc
            .as_ref()
            .and_then(|r| crate::sgisc_cmds::limiting_chart(r, b.limiting_kg.as_ref()))
        {
            Some(chart) => {
                for ext in ["png", "svg"] {
                    chart.save(&self.out.join(format!("sgisc_limiting.{ext}")))?;
                }
                true
            }
            None => false,
        };
        write_atomic(
            &self.out.join("booklet.json"),
            serde_json::to_string_pretty(&b)?.as_bytes(),
        )?;
        let md = markdown(&b, &self.ship, sgisc_plotted);
        write_atomic(&self.out.join("booklet.md"), md.as_bytes())?;
        let html = crate::html::page(title(&b), &md, &self.out)?;
        write_atomic(&self.out.join("booklet.html"), html.as_bytes())?;
        self.print
            .print(&b, || criteria_csv(&b), || summary(&b, &self.out))
    }
}

/// Every 2.2 criterion of every condition as CSV, one row each (the fields
/// of the criterion's type after the condition's name and verdict); a
/// condition that could not be judged is one row with its verdict.
fn criteria_csv(b: &Booklet) -> Result<String, crate::output::CsvError> {
    #[derive(serde::Serialize)]
    struct Row<'a> {
        condition: &'a str,
        condition_pass: bool,
        #[serde(flatten)]
        criterion: Option<&'a Criterion>,
    }
    let mut rows = Vec::new();
    for p in &b.pages {
        let row = |criterion| Row {
            condition: &p.condition.name,
            condition_pass: p.pass,
            criterion,
        };
        match &p.judged {
            Some(j) if !j.criteria.is_empty() => {
                rows.extend(j.criteria.iter().map(|c| row(Some(c))))
            }
            _ => rows.push(row(None)),
        }
    }
    crate::output::csv_records(&rows, &["condition", "condition_pass", "name"])
}

fn governs(g: capsize::hydro::weather::Theta2Limit) -> &'static str {
    use capsize::hydro::weather::Theta2Limit::*;
    match g {
        Flooding => "θf",
        Fifty => "50°",
        SecondIntercept => "θc",
    }
}

fn pass(p: bool) -> &'static str {
    if p { "PASS" } else { "FAIL" }
}

fn opt(v: Option<f64>, digits: usize) -> String {
    v.map_or("–".into(), |x| format!("{x:.digits$}"))
}

fn summary(b: &Booklet, out: &Path) -> String {
    let mut s = format!("Stability booklet of {} in {}\n", title(b), out.display());
    for p in &b.pages {
        let c = &p.condition;
        let _ = writeln!(
            s,
            "  {:<28} Δ {:>10.2} t  KG {:>7.3} m  GM {:>7} m  θf {:>6} °  {}",
            c.name,
            c.displacement_t,
            c.g_m[2],
            opt(p.judged.as_ref().map(|j| j.gm_m), 3),
            opt(
                p.judged
                    .as_ref()
                    .and_then(|j| j.flooding.as_ref())
                    .map(|f| f.angle_deg),
                1
            ),
            pass(p.pass)
        );
        for why in &p.failures {
            let _ = writeln!(s, "      {why}");
        }
    }
    s
}

fn title(b: &Booklet) -> &str {
    if b.name.is_empty() {
        &b.hull_source
    } else {
        &b.name
    }
}

fn markdown(b: &Booklet, ship: &Path, sgisc_plotted: bool) -> String {
    let mut s = format!(
        "# Stability booklet: {}\n\nShip file `{}`; hull `{}` ({} triangles), water ρ = {} t/m³. \
Every GZ curve has free trim; the liquids in the tanks move with the waterplane at every heel \
(the conventional ΣFSM/Δ correction is shown beside). Verdicts judge the moving liquids.\n\n",
        title(b),
        ship.display(),
        b.hull_source,
        b.triangles,
        b.rho
    );
    s.push_str("| condition | Δ (t) | KG (m) | KG_fluid (m) | GM (m) | θf (°) | verdict |\n|---|---|---|---|---|---|---|\n");
    for p in &b.pages {
        let c = &p.condition;
        let _ = writeln!(
            s,
            "| {} | {:.2} | {:.4} | {:.4} | {} | {} | {} |",
            c.name,
            c.displacement_t,
            c.g_m[2],
            c.kg_fluid_m,
            opt(p.judged.as_ref().map(|j| j.gm_m), 4),
            opt(
                p.judged
                    .as_ref()
                    .and_then(|j| j.flooding.as_ref())
                    .map(|f| f.angle_deg),
                2
            ),
            pass(p.pass)
        );
    }
    if b.mesh_repairs.is_empty() && b.mesh_warnings.is_empty() {
        s.push_str("\nThe hull's mesh was used as read: nothing repaired.\n");
    } else {
        s.push_str("\n**The hull's mesh.**\n\n");
        for n in &b.mesh_repairs {
            let _ = writeln!(s, "- {}", capitalised(n));
        }
        for w in &b.mesh_warnings {
            let _ = writeln!(s, "- Warning: {w}");
        }
    }
    criteria_summary(&mut s, b);
    for (k, p) in b.pages.iter().enumerate() {
        page_markdown(&mut s, k, p);
    }
    limiting_kg_markdown(&mut s, b);
    match (&b.sgisc, &b.sgisc_note) {
        (Some(r), _) => crate::sgisc_cmds::markdown(&mut s, r, "##", sgisc_plotted),
        (None, Some(n)) => {
            let _ = writeln!(
                s,
                "\n## Second-generation intact stability criteria\n\n{}",
                capitalised(n)
            );
        }
        (None, None) => {}
    }
    s
}
