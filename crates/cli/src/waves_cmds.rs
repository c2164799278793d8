//! `capsize waves SHIP.toml --out DIR`: a ship in regular waves (GZ on the
//! crest and in the trough, GM over a passage, the GZ surface, the
//! Ince–Strutt chart with the operating points, the parametric roll
//! amplitude), written as JSON, CSV, plots and a report in words. The work
//! is `capsize::in_wave`; this only parses and formats.

use crate::CliResult;
use crate::output::{cancel_flag, progress_bar};
use crate::output::{
    csv_columns, csv_rows, format_number, heading_words, print_text, write_atomic,
};
use crate::plot::{LineChart, PALETTE, Raster, Series};
use capsize::ShipFile;
use capsize::in_wave::{ShipInWave, in_wave};
use capsize::spec::WavesSpec;
use clap::Args;
use plotters::style::RGBColor;
use std::path::{Path, PathBuf};

/// `capsize waves`: the ship of a description file (TOML) in regular waves.
#[derive(Args)]
pub struct WavesArgs {
    /// The ship description (TOML): hull, loading, roll particulars.
    ship: PathBuf,
    /// The folder to write into: waves.{json,csv,md} and the plots.
    #[arg(long, default_value = "waves")]
    out: PathBuf,
    /// Wave steepness H/λ (default 1/20).
    #[arg(long)]
    steepness: Option<f64>,
    /// Wave length λ (m); default the calm waterline length L.
    #[arg(long)]
    wavelength: Option<f64>,
    /// Heading of the GZ curves, GM passage and GZ surface (deg, 0 following
    /// sea, 180 head sea; default 180).
    #[arg(long)]
    heading: Option<f64>,
    /// Ship speeds in knots, `a:b:step` or `v1,v2,..` (default 0,4,..,20).
    #[arg(long)]
    speeds: Option<String>,
    /// Headings of the charts and the amplitude (deg), `v1,v2,..` (default 180,0).
    #[arg(long)]
    headings: Option<String>,
    /// The free-trim axis of the balance: x, y or z (default y).
    #[arg(long)]
    axis: Option<String>,
    /// Crest positions per wavelength (default 8).
    #[arg(long)]
    crests: Option<usize>,
    /// Heel step of the curves and surfaces (deg, default 5).
    #[arg(long)]
    heel_step: Option<f64>,
    /// Last heel of the curves and surfaces (deg, default 90).
    #[arg(long)]
    max_heel: Option<f64>,
    /// Encounter periods discarded before measuring the amplitude (default 100).
    #[arg(long)]
    transient_periods: Option<usize>,
    /// Wave heights of the amplitude: H·i/n, i = 1..n (default 2).
    #[arg(long)]
    amplitude_heights: Option<usize>,
    /// Wave heights of the chart: H·i/n, i = 0..n (default 4).
    #[arg(long)]
    chart_heights: Option<usize>,
    /// Encounter periods of the chart (default 41).
    #[arg(long)]
    chart_periods: Option<usize>,
    /// Panels per wavelength of the piecewise wave surface (default: volume
    /// error below 1e-6).
    #[arg(long)]
    panels: Option<usize>,
    /// Apply the Smith correction of the wave pressure with depth (default:
    /// none, hydrostatic below the local surface).
    #[arg(long)]
    smith: bool,
    #[command(flatten)]
    basin: crate::param_basin_cmds::ParamBasinArgs,
}

impl WavesArgs {
    /// The ship file's `[waves]` (else the defaults) with the options given
    /// here put over it.
    fn spec(&self, file: Option<WavesSpec>) -> Result<WavesSpec, String> {
        let mut s = file.unwrap_or_default();
        if let Some(v) = self.steepness {
            s.steepness = v;
        }
        s.wavelength_m = self.wavelength.or(s.wavelength_m);
        if let Some(v) = self.heading {
            s.heading_deg = v;
        }
        if let Some(v) = &self.speeds {
            s.speeds_kn = crate::output::parse_range(v).map_err(|e| format!("--speeds: {e}"))?;
        }
        if let Some(v) = &self.headings {
            s.headings_deg =
                crate::output::parse_range(v).map_err(|e| format!("--headings: {e}"))?;
        }
        if let Some(a) = &self.axis {
            s.axis = a
                .parse()
                .map_err(|e: capsize::hydro::HydroError| format!("--axis: {e}"))?;
        }
        macro_rules! set {
            ($($f:ident => $g:ident),*) => { $(if let Some(v) = self.$f { s.$g = v; })* };
        }
        set!(crests => crests, heel_step => heel_step_deg, max_heel => max_heel_deg,
             transient_periods => transient_periods, amplitude_heights => amplitude_heights,
             chart_heights => chart_heights, chart_periods => chart_periods);
        if let Some(m) = self.panels {
            s.panels_per_wavelength = Some(m);
        }
        if self.smith {
            s.smith = true;
        }
        Ok(s)
    }

    /// Runs the command.
    pub fn run(self) -> CliResult {
        let file = ShipFile::read(&self.ship)?;
        let spec = self.spec(file.waves.clone())?;
        spec.check()?;
        if self.basin.basin {
            return self.basin.run(&file, &self.ship, &spec, &self.out);
        }
        let base = self.ship.parent().unwrap_or(Path::new("."));
        let ship = file.ship(base)?;
        let cancel = cancel_flag();
        let pb = progress_bar(1, "waves");
        let progress = |done: usize, total: usize| {
            pb.set_length(total as u64);
            pb.set_position(done as u64);
        };
        let r = in_wave(&ship, &spec, &progress, cancel);
        pb.finish_and_clear();
        let r = r?;
        std::fs::create_dir_all(&self.out).map_err(|e| format!("{}: {e}", self.out.display()))?;
        let out = &self.out;
        let name = if file.name.is_empty() {
            file.hull.source.clone()
        } else {
            file.name.clone()
        };
        write_atomic(
            &out.join("waves.json"),
            serde_json::to_string_pretty(&r)?.as_bytes(),
        )?;
        write_atomic(&out.join("waves.csv"), csv_rows(&r.gz_rows())?.as_bytes())?;
        write_atomic(
            &out.join("waves_passage.csv"),
            csv_columns(&r.passage, "crest_m")?.as_bytes(),
        )?;
        write_atomic(
            &out.join("waves_amplitude.csv"),
            csv_rows(&r.amplitude_rows())?.as_bytes(),
        )?;
        curves_chart(&r, &name).save(&out.join("gz_waves.png"))?;
        passage_chart(&r, &name).save(&out.join("gm_passage.png"))?;
        surface_raster(&r, &name).save(&out.join("gz_surface.png"))?;
        for (i, h) in r.headings.iter().enumerate() {
            chart_raster(&r, i, &name).save(&out.join(chart_file(h.heading_deg)))?;
        }
        amplitude_chart(&r, &name).save(&out.join("amplitude.png"))?;
        let md = report(&r, &name, &self.ship);
        write_atomic(&out.join("waves.md"), md.as_bytes())?;
        print_text(&md)?;
        Ok(())
    }
}

fn chart_file(beta: f64) -> String {
    format!("ince_strutt_{}deg.png", format_number(beta))
}

fn nan(v: Option<f64>) -> f64 {
    v.unwrap_or(f64::NAN)
}

fn curves_chart(r: &ShipInWave, name: &str) -> LineChart {
    let series = r
        .curves
        .iter()
        .enumerate()
        .map(|(k, c)| {
            let pts = r
                .heel_deg
                .iter()
                .zip(&c.gz_m)
                .map(|(&h, g)| (h, nan(*g)))
                .collect();
            let label = match c.vanishing_deg {
                Some(v) => format!("{}: φ_v = {v:.1}°", c.name),
                None => c.name.clone(),
            };
            Series::line(label, pts, k)
        })
        .collect();
    LineChart {
        title: format!(
            "GZ in calm water, on the crest and in the trough: {name}, λ = {:.1} m, H = {:.2} m, {}",
            r.wavelength_m,
            r.height_m,
            heading_words(r.request.heading_deg)
        ),
        x_label: "heel φ (deg)".into(),
        y_label: "GZ (m)".into(),
        series,
        legend: crate::plot::Legend::UpperRight,
        ..LineChart::default()
    }
}

fn passage_chart(r: &ShipInWave, name: &str) -> LineChart {
    let p = &r.passage;
    let mut pts: Vec<(f64, f64)> = p
        .crest_m
        .iter()
        .copied()
        .zip(p.gm_m.iter().copied())
        .collect();
    if let Some(&(_, g)) = pts.first() {
        pts.push((r.wavelength_m, g));
    }
    let calm = vec![(0.0, r.gm_calm_m), (r.wavelength_m, r.gm_calm_m)];
    LineChart {
        title: format!(
            "GM over a wave passage: {name}, λ = {:.1} m, H = {:.2} m, {}",
            r.wavelength_m,
            r.height_m,
            heading_words(r.request.heading_deg)
        ),
        x_label: "crest position x_c (m; 0 crest amidships, λ/2 trough amidships)".into(),
        y_label: "GM_T (m)".into(),
        series: vec![
            Series::line("GM in the wave", pts, 0),
            Series::dashed("GM in calm water", calm, 6),
        ],
        ..LineChart::default()
    }
}

/// Ten colour bins from blue (low) to red (high), white in the middle.
fn ramp(n: usize) -> Vec<RGBColor> {
    (0..n)
        .map(|k| {
            let t = k as f64 / (n - 1).max(1) as f64;
            let (r, g, b) = if t < 0.5 {
                let u = t / 0.5;
                (40.0 + 215.0 * u, 80.0 + 175.0 * u, 200.0 + 55.0 * u)
            } else {
                let u = (t - 0.5) / 0.5;
                (255.0 - 35.0 * u, 255.0 - 200.0 * u, 255.0 - 225.0 * u)
            };
            RGBColor(r as u8, g as u8, b as u8)
        })
        .collect()
}

fn surface_raster(r: &ShipInWave, name: &str) -> Raster {
    let s = &r.surface;
    let (nh, nc) = (s.heel_deg.len(), s.crest_m.len());
    let (lo, hi) = s
        .gz_m
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &g| {
            (a.min(g), b.max(g))
        });
    let nb = 10usize;
    let span = (hi - lo).max(1e-12);
    let cells = (0..nc)
        .flat_map(|i| {
            (0..nh).map(move |j| {
                let t = (s.gz_m[i * nh + j] - lo) / span;
                ((t * nb as f64).floor() as usize).min(nb - 1) as u8
            })
        })
        .collect();
    let labels = (0..nb)
        .map(|k| {
            let a = lo + span * k as f64 / nb as f64;
            format!("{a:.3} to {:.3} m", a + span / nb as f64)
        })
        .collect();
    let dh = if nh > 1 {
        s.heel_deg[1] - s.heel_deg[0]
    } else {
        1.0
    };
    let dc = r.wavelength_m / nc as f64;
    Raster {
        legend: crate::plot::Legend::UpperRight,
        title: format!(
            "GZ(φ, x_c) in the wave: {name}, λ = {:.1} m, H = {:.2} m, {}",
            r.wavelength_m,
            r.height_m,
            heading_words(r.request.heading_deg)
        ),
        x_label: "heel φ (deg)".into(),
        y_label: "crest position x_c (m)".into(),
        nx: nh,
        ny: nc,
        x_range: (s.heel_deg[0] - dh / 2.0, s.heel_deg[nh - 1] + dh / 2.0),
        y_range: (s.crest_m[0] - dc / 2.0, s.crest_m[nc - 1] + dc / 2.0),
        cells,
        colors: ramp(nb),
        labels,
        markers: vec![],
    }
}

fn chart_raster(r: &ShipInWave, i: usize, name: &str) -> Raster {
    let h = &r.headings[i];
    let c = &h.chart;
    let (nt, nh) = (c.te_s.len(), c.height_m.len());
    let dt = if nt > 1 { c.te_s[1] - c.te_s[0] } else { 1.0 };
    let dh = if nh > 1 {
        c.height_m[1] - c.height_m[0]
    } else {
        1.0
    };
    let x_range = (c.te_s[0] - dt / 2.0, c.te_s[nt - 1] + dt / 2.0);
    let y_range = (c.height_m[0] - dh / 2.0, c.height_m[nh - 1] + dh / 2.0);
    let markers = h
        .operating_points
        .iter()
        .filter_map(|p| {
            let t = p.te_s?;
            (t >= x_range.0 && t <= x_range.1)
                .then(|| (t, r.height_m, format!("{} kn", format_number(p.speed_kn))))
        })
        .collect();
    Raster {
        legend: crate::plot::Legend::UpperRight,
        title: format!(
            "Ince–Strutt chart of {name}: {}, λ = {:.1} m, T_φ = {:.2} s",
            heading_words(h.heading_deg),
            r.wavelength_m,
            r.natural_period_s
        ),
        x_label: "encounter period T_e (s)".into(),
        y_label: "wave height H (m)".into(),
        nx: nt,
        ny: nh,
        x_range,
        y_range,
        cells: c.unstable.iter().map(|&u| u8::from(u)).collect(),
        colors: vec![RGBColor(235, 240, 250), PALETTE[1]],
        labels: vec![
            "upright stable".into(),
            "parametric roll (upright unstable)".into(),
        ],
        markers,
    }
}

fn amplitude_chart(r: &ShipInWave, name: &str) -> LineChart {
    let mut series = vec![];
    let mut k = 0;
    for h in &r.headings {
        let a = &h.amplitude;
        let n = a.speed_ms.len();
        for (i, &hh) in a.height_m.iter().enumerate() {
            let pts = (0..n)
                .map(|j| {
                    (
                        r.request.speeds_kn[j],
                        nan(a.roll[i * n + j].map(|x| x.amplitude_deg)),
                    )
                })
                .collect();
            let label = format!("{}, H = {hh:.2} m", heading_words(h.heading_deg));
            series.push(if h.heading_deg == r.headings[0].heading_deg {
                Series::line(label, pts, k % 8)
            } else {
                Series::dashed(label, pts, k % 8)
            });
            k += 1;
        }
    }
    LineChart {
        title: format!(
            "Steady parametric roll amplitude: {name}, λ = {:.1} m",
            r.wavelength_m
        ),
        x_label: "ship speed U (kn)".into(),
        y_label: "roll amplitude (deg)".into(),
        series,
        ..LineChart::default()
    }
}

fn report(r: &ShipInWave, name: &str, ship: &Path) -> String {
    let c = |n: &str| r.curves.iter().find(|c| c.name == n);
    let (calm, crest, trough) = (c("calm"), c("crest"), c("trough"));
    let v = |c: Option<&capsize::in_wave::WaveGzCurve>| {
        c.and_then(|c| c.vanishing_deg)
            .map_or("beyond the heels computed".to_string(), |v| {
                format!("{v:.2}°")
            })
    };
    let gm = |c: Option<&capsize::in_wave::WaveGzCurve>| {
        c.and_then(|c| c.gm_m)
            .map_or("-".to_string(), |g| format!("{g:.4} m"))
    };
    let p = &r.passage;
    let mut s = format!(
        "# {name} in regular waves\n\n\
Ship file `{}`. Waterline length L = {:.3} m; the wave: λ = {:.3} m, H = {:.4} m (H/λ = {}), \
period {:.3} s in deep water. The pressure: {}; {} panels per wavelength. \
The hull is balanced in heave and pitch (free trim about {:?}) at every heel and crest position. \
Tanks' liquids are frozen as in calm water (they do not see the wave){}.\n\n\
Calm upright GM_T = {:.4} m, natural roll period T_φ = {:.3} s.\n\n",
        ship.display(),
        r.length_wl_m,
        r.wavelength_m,
        r.height_m,
        format_number(r.request.steepness),
        r.wave_period_s,
        r.pressure,
        r.panels_per_wavelength,
        r.request.axis,
        if r.liquids_frozen {
            ""
        } else {
            "; this ship carries none"
        },
        r.gm_calm_m,
        r.natural_period_s,
    );
    s.push_str(&format!(
        "## Stability on the crest and in the trough ({})\n\n\
| water | GM_T | GZ_max (m) | φ_v |\n|---|---|---|---|\n",
        heading_words(r.request.heading_deg)
    ));
    for cv in [calm, crest, trough].into_iter().flatten() {
        s.push_str(&format!(
            "| {} | {} | {:.4} | {} |\n",
            cv.name,
            gm(Some(cv)),
            cv.gz_max_m,
            v(Some(cv))
        ));
    }
    if let (Some(a), Some(b)) = (calm, crest) {
        let words = match (a.vanishing_deg, b.vanishing_deg) {
            (Some(x), Some(y)) if y < x => format!(
                "On the crest amidships the ship loses stability: its range shrinks from {x:.1}° to {y:.1}° and GZ_max from {:.3} m to {:.3} m.",
                a.gz_max_m, b.gz_max_m
            ),
            (Some(x), Some(y)) => format!(
                "On the crest amidships the range of stability is {y:.1}° against {x:.1}° in calm water: no loss of range."
            ),
            _ => "The angle of vanishing stability lies beyond the heels computed in calm water or on the crest.".into(),
        };
        s.push_str(&format!("\n{words}\n\n"));
    }
    s.push_str(&format!(
        "## GM over a wave passage\n\nGM_T varies from {:.4} m to {:.4} m (mean {:.4} m, calm {:.4} m) as the wave passes: \
ΔGM = {:.4} m, {:.1}% of the mean.\n\n",
        p.gm_min_m,
        p.gm_max_m,
        p.gm_mean_m,
        r.gm_calm_m,
        p.gm_max_m - p.gm_min_m,
        100.0 * (p.gm_max_m - p.gm_min_m) / p.gm_mean_m
    ));
    s.push_str("## Parametric roll\n\nThe upright state's stability by Floquet theory from the ship's own GM variation (the Ince–Strutt chart), and the steady roll amplitude by simulation from a small disturbance (the transient discarded).\n\n");
    s.push_str("| heading | speed (kn) | T_e (s) | T_e/T_φ | upright at H | amplitude at H (deg) |\n|---|---|---|---|---|---|\n");
    for h in &r.headings {
        let a = &h.amplitude;
        let n = a.speed_ms.len();
        let last = a.height_m.len() - 1;
        for (j, o) in h.operating_points.iter().enumerate() {
            let roll = a.roll[last * n + j];
            let amp = roll.map_or("-".to_string(), |x| {
                if x.capsized {
                    "**capsize**".to_string()
                } else {
                    format!("{:.2}", x.amplitude_deg)
                }
            });
            s.push_str(&format!(
                "| {} | {} | {} | {} | {} | {amp} |\n",
                heading_words(h.heading_deg),
                format_number(o.speed_kn),
                o.te_s.map_or("∞".into(), |t| format!("{t:.3}")),
                o.te_over_t_phi.map_or("-".into(), |t| format!("{t:.3}")),
                match o.unstable {
                    Some(true) => "**unstable: parametric roll**",
                    Some(false) => "stable",
                    None => "crest at rest",
                }
            ));
        }
    }
    let risky: Vec<String> = r
        .headings
        .iter()
        .flat_map(|h| {
            h.operating_points
                .iter()
                .filter(|o| o.unstable == Some(true))
                .map(|o| {
                    format!(
                        "{} kn at {}",
                        format_number(o.speed_kn),
                        heading_words(o.heading_deg)
                    )
                })
        })
        .collect();
    s.push_str(&if risky.is_empty() {
        format!(
            "\nAt H = {:.3} m the upright state is stable at every speed and heading asked for: no parametric roll there.\n",
            r.height_m
        )
    } else {
        format!(
            "\nParametric roll is possible at H = {:.3} m at {}.\n",
            r.height_m,
            risky.join(", ")
        )
    });
    for n in &r.notes {
        s.push_str(&format!("\nNote: {n}.\n"));
    }
    s.push_str("\nFiles: waves.json (everything), waves.csv (the GZ curves), waves_passage.csv, waves_amplitude.csv, gz_waves.png, gm_passage.png, gz_surface.png, ince_strutt_*deg.png, amplitude.png.\n");
    s
}
