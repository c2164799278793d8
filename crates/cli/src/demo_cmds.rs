//! `capsize demo`: the built-in demo ([`capsize::demo`]) written as a small
//! report with plots.

use crate::CliResult;
use crate::basin_cmds::basin_raster;
use crate::diagram_cmds::{DiagramAxis, write_diagram};
use crate::hull_cmds::{gz_chart, hydro_csv, hydrostatic_curves};
use crate::output::{csv_columns, write_atomic};
use crate::plot::{LineChart, Series};
use capsize::demo::{self, Demo};
use capsize::hydro::{GzCurve, RHO_SEA};
use clap::Args;
use std::path::{Path, PathBuf};

/// `capsize demo`.
#[derive(Args)]
pub struct DemoArgs {
    /// The folder to write the report into.
    #[arg(long, default_value = "report")]
    out: PathBuf,
}

impl DemoArgs {
    /// Runs the demo and writes the report.
    pub fn run(self) -> CliResult {
        std::fs::create_dir_all(&self.out).map_err(|e| format!("{}: {e}", self.out.display()))?;
        let d = demo::run()?;
        let out = &self.out;
        write_atomic(
            &out.join("hydrostatics.csv"),
            hydro_csv(&d.hydrostatics)?.as_bytes(),
        )?;
        hydrostatic_curves(&d.hydrostatics, "Wigley hull")
            .save(&out.join("hydrostatic_curves.png"))?;
        write_atomic(
            &out.join("gz.json"),
            serde_json::to_string_pretty(&d.gz)?.as_bytes(),
        )?;
        gz_chart(
            &d.gz,
            &format!(
                "GZ curve of the Wigley hull, level keel, KG = {} m",
                demo::KG_M
            ),
        )
        .save(&out.join("gz.png"))?;
        let mut report = demo_report(
            demo::HULL_SPEC,
            &d.design,
            &d.equilibrium,
            &d.gz,
            demo::KG_M,
        );
        report.push_str(&demo_roll(out, &d)?);
        write_atomic(&out.join("report.md"), report.as_bytes())?;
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
        let listed: Vec<String> = files
            .iter()
            .map(|n| out.join(n).display().to_string())
            .collect();
        crate::output::print_text(&format!("{report}\nwrote {}\n", listed.join(", ")))
    }
}

/// The roll half of the report: the Melnikov curve, the capsize diagram
/// and the basin, with the commands that reproduce them.
fn demo_roll(out: &Path, d: &Demo) -> Result<String, Box<dyn std::error::Error + Send + Sync>> {
    let t = &d.restoring.table;
    let gm = d.restoring.gm_m;
    let phi_v = d.restoring.curve.phi_v;
    let zeta = demo::ZETA;
    let omega = demo::OMEGA;
    LineChart {
        title: format!("Melnikov threshold of transient capsize, Wigley hull, ζ = {zeta}"),
        x_label: "frequency ratio Ω = ω/ω0".into(),
        y_label: "wave slope Ak".into(),
        series: vec![Series::line(
            "Ak_min(Ω) = F_M·φ_v/Ω²",
            d.melnikov.iter().map(|p| (p.omega, p.ak)).collect(),
            1,
        )],
        ..Default::default()
    }
    .save(&out.join("melnikov.png"))?;
    let gz_csv = out.join("gz.csv");
    write_atomic(&gz_csv, csv_columns(t, "heel_deg")?.as_bytes())?;
    write_diagram(
        &out.join("capsize_diagram"),
        &d.diagram,
        DiagramAxis::F,
        None,
    )?;
    let mut wedge_rows = String::new();
    let num = |v: Option<f64>| v.map_or("-".into(), |v| format!("{v:.4}"));
    for w in &d.diagram.wedges {
        let low = w.lowest_point;
        wedge_rows.push_str(&format!(
            "| {} | {} | {} | {} |\n",
            w.method,
            num(low.map(|l| l.f0)),
            num(low.map(|l| l.omega_f)),
            num(low.map(|l| l.ak0)),
        ));
    }
    let o = demo::diagram_options();
    let diagram_opts = format!(
        "--method {} --f-max {} --points {}",
        o.methods.join(","),
        o.f_max,
        o.points
    );
    let command = format!(
        "capsize loci --model gz --gz-file {} --gm {gm} --zeta {zeta} {diagram_opts} --out {}",
        gz_csv.display(),
        out.join("capsize_diagram").display()
    );
    let hull_args = format!(
        "--model hull --hull {} --kg {} --volume {}",
        demo::HULL_SPEC,
        demo::KG_M,
        d.loading.volume
    );
    basin_raster(&d.basin, &d.basin_model, d.gim).save(&out.join("basin.png"))?;
    let best = &d.criterion1;
    Ok(format!(
        "\n## From the hull to capsize\n\n\
The GZ curve above becomes the restoring term of the scaled roll equation \
ẍ + 2ζẋ + R(x) = F cos Ωτ with R(x) = GZ(φ_v x)/(GM·φ_v), φ_v = {:.1}°, GM = {gm:.4} m, ζ = {zeta}.\n\n\
- Melnikov criterion 1 over Ω ∈ [0.4, 1.6]: min F_M = {:.5} at Ω = {:.3}; min Ak = {:.5} at Ω = {:.3}.\n\
- At Ω = {omega}: F_M = {:.5}. With F = 1.25·F_M = {:.5} the safe basin after 16 cycles keeps \
{:.1}% of the window (GIM = {:.3} against the unforced basin).\n\n\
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
        d.f_m,
        1.25 * d.f_m,
        100.0 * d.basin.safe_fraction(),
        d.gim,
    ))
}

fn demo_report(
    spec: &str,
    h: &capsize::hydro::Hydrostatics,
    e: &capsize::hydro::Equilibrium,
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
