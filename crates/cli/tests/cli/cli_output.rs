//! The CLI's output and argument checks: a closed pipe is a normal exit,
//! conflicting and malformed arguments are refused with one line, and the
//! readable output is tables people can read (JSON and CSV keep full
//! precision).

use crate::common::{BIN, run, stderr, stdout};

use std::io::{BufRead, BufReader};
use std::process::{Command, Output, Stdio};

/// A 40 × 10 × 10 m box; volume 2000 m³ floats it at 5 m (KB 2.5, BM 5/3).
const BOX: &str = "box:L=40,B=10,D=10";

/// Asserts a refusal: exit 1 and one line `capsize: error: ...` holding `what`.
fn refused(args: &[&str], what: &str) {
    let o = run(args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{args:?}: {err}");
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines.len(), 1, "{args:?}: {err}");
    assert!(lines[0].starts_with("capsize: error: "), "{err}");
    assert!(lines[0].contains(what), "{args:?}: {err} lacks {what:?}");
}

/// Runs with stdout read for `lines` lines, then closed (as `| head`).
fn closed_pipe(args: &[&str], lines: usize) -> Output {
    let mut child = Command::new(BIN)
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let out = child.stdout.take().unwrap();
    let mut reader = BufReader::new(out);
    for _ in 0..lines {
        let mut s = String::new();
        reader.read_line(&mut s).unwrap();
    }
    drop(reader);
    child.wait_with_output().unwrap()
}

#[test]
fn a_closed_pipe_is_a_normal_exit() {
    // ~9800 rows: far more than a pipe's buffer, so the write meets EPIPE.
    for (args, n) in [
        (
            vec!["hydrostatics", BOX, "--drafts", "0.1:9.9:0.001"],
            1usize,
        ),
        (
            vec!["hydrostatics", BOX, "--drafts", "0.1:9.9:0.001", "--csv"],
            1,
        ),
        (vec!["equilibrium", BOX, "--volume", "2000", "--kg", "3"], 2),
        (vec!["equilibrium", BOX, "--volume", "2000", "--kg", "3"], 0),
        (
            vec![
                "gz",
                BOX,
                "--volume",
                "2000",
                "--kg",
                "3",
                "--heels",
                "0:90:0.01",
            ],
            1,
        ),
    ] {
        let o = closed_pipe(&args, n);
        assert_eq!(o.status.code(), Some(0), "{args:?}: {}", stderr(&o));
        assert!(!stderr(&o).contains("panicked"), "{}", stderr(&o));
    }
}

#[test]
fn conflicting_and_malformed_arguments_are_refused() {
    refused(
        &["hydrostatics", BOX, "--draft", "2", "--drafts", "2,3"],
        "cannot be used with",
    );
    refused(&["hydrostatics", BOX, "--drafts", "0,,10"], "empty item");
    refused(
        &["roll", "simulate", "--model", "poly", "--coeffs", "0"],
        "R'(0)",
    );
    refused(
        &["roll", "simulate", "--model", "poly", "--coeffs", "0,2,-1"],
        "R'(0)",
    );
    refused(
        &[
            "roll", "simulate", "--model", "poly", "--coeffs", "0.1,1,-1",
        ],
        "bias",
    );
    refused(
        &[
            "scan", BOX, "--volume", "2000", "--kg", "3", "--heel", "200",
        ],
        "(-180, 180]",
    );
    refused(
        &[
            "scan", BOX, "--volume", "2000", "--kg", "3", "--heel", "-180",
        ],
        "(-180, 180]",
    );
    refused(
        &[
            "gz",
            BOX,
            "--volume",
            "2000",
            "--kg",
            "3",
            "--initial-trim",
            "89",
        ],
        "--initial-trim",
    );
    refused(&["roll", "poincare", "--omega", "1e-300"], "Omega");
    // Usage errors are one line too (clap's own would be several, exit 2).
    refused(&["melnikov", "--points", "1e9"], "--points");
    refused(&["hydrostatics", BOX], "--draft");
    // A valid polynomial still runs.
    let o = run(&[
        "roll",
        "simulate",
        "--model",
        "poly",
        "--coeffs",
        "0,1,-1",
        "--periods",
        "1",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
}

/// GZ of the wall-sided 10 m wide box at draft 5 m, KG 4 m (GM 1/6 m),
/// every 5° to 30°, then a tail to φ_v.
fn box_gz_table(name: &str) -> std::path::PathBuf {
    let path = std::env::temp_dir().join(format!("{name}_{}.csv", std::process::id()));
    crate::common::wall_sided_gz_table(&path, 2.5 + 5.0 / 3.0 - 4.0, 5.0 / 3.0, 30);
    path
}

#[test]
fn gm_is_checked_against_the_tables_slope() {
    let t = box_gz_table("cli_output_gm");
    let t = t.to_str().unwrap();
    let sim = [
        "roll",
        "simulate",
        "--model",
        "gz",
        "--gz-file",
        t,
        "--periods",
        "1",
    ];
    // GM 10 against a slope of 1/6: refused, naming the slope.
    let mut a = sim.to_vec();
    a.extend(["--gm", "10"]);
    refused(&a, "0.166");
    // 20% off is within the 25% allowed; the exact GM runs.
    for gm in ["0.166667", "0.2"] {
        let mut a = sim.to_vec();
        a.extend(["--gm", gm]);
        let o = run(&a);
        assert!(o.status.success(), "--gm {gm}: {}", stderr(&o));
    }
    // 30% off is refused.
    let mut a = sim.to_vec();
    a.extend(["--gm", "0.2167"]);
    refused(&a, "25%");
}

#[test]
fn hydrostatics_over_drafts_is_one_row_per_draft() {
    let o = run(&["hydrostatics", BOX, "--drafts", "2:9:0.5", "--kg", "3"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    let lines: Vec<&str> = out.lines().collect();
    // A heading, names, units, then 15 rows.
    assert_eq!(lines.len(), 3 + 15, "{out}");
    assert!(lines[1].contains("KM_T") && lines[1].contains("TPC") && lines[1].contains("MCT"));
    assert!(lines[2].contains("t/cm") && lines[2].contains("m3"));
    // Aligned: every row as wide as the header.
    let w = lines[1].chars().count();
    assert!(lines[3..].iter().all(|l| l.chars().count() == w), "{out}");
    // Row T = 5: KM_T = 2.5 + 100/60, GM_T = KM_T − 3, as the block shows.
    let row: Vec<&str> = lines[3 + 6].split_whitespace().collect();
    assert_eq!(row[0], "5.000");
    assert_eq!(row[8], format!("{:.3}", 2.5 + 100.0 / 60.0));
    // The heading gives heel and trim as written.
    let o = run(&["hydrostatics", BOX, "--drafts", "2,3", "--heel", "5"]);
    assert_eq!(stdout(&o).lines().next(), Some("heel 5 deg, trim 0 deg"));
    // One --draft keeps the block.
    let o = run(&["hydrostatics", BOX, "--draft", "5"]);
    assert!(stdout(&o).contains("centre of buoyancy"), "{}", stdout(&o));
    // CSV keeps full precision.
    let o = run(&["hydrostatics", BOX, "--drafts", "5", "--csv"]);
    assert!(stdout(&o).contains("4.166666666666"), "{}", stdout(&o));
}

#[test]
fn kn_readable_output_is_an_aligned_table() {
    let o = run(&["kn", BOX, "--volumes", "1000,2000", "--heels", "0:60:15"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 4, "{out}");
    assert!(lines[0].contains("KN 30°"), "{out}");
    let w = lines[0].chars().count();
    assert!(lines.iter().all(|l| l.chars().count() == w), "{out}");
    // No 17-digit numbers: at most 4 decimals.
    for tok in lines[2..].iter().flat_map(|l| l.split_whitespace()) {
        let decimals = tok.split_once('.').map_or(0, |(_, f)| f.len());
        assert!(decimals <= 4, "{tok} in {out}");
    }
    // The table shows the CSV's full value rounded.
    let csv = stdout(&run(&[
        "kn",
        BOX,
        "--volumes",
        "1000,2000",
        "--heels",
        "0:60:15",
        "--csv",
    ]));
    let full: f64 = csv
        .lines()
        .nth(2)
        .unwrap()
        .split(',')
        .nth(4)
        .unwrap()
        .parse()
        .unwrap();
    let shown: f64 = lines[3].split_whitespace().nth(5).unwrap().parse().unwrap();
    assert!((full - shown).abs() <= 5e-5, "{full} vs {shown}");
}

#[test]
fn gz_all_axes_csv_is_one_table_with_an_axis_column() {
    let o = run(&[
        "gz", BOX, "--volume", "2000", "--kg", "3", "--heels", "0:30:10", "--axis", "all", "--csv",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    let lines: Vec<&str> = out.lines().collect();
    assert!(lines[0].starts_with("axis,heel_deg,gz_m"), "{out}");
    assert_eq!(lines.len(), 1 + 4 * 4, "{out}");
    assert_eq!(lines.iter().filter(|l| l.contains("heel_deg")).count(), 1);
    let axes: Vec<&str> = lines[1..]
        .iter()
        .map(|l| l.split(',').next().unwrap())
        .collect();
    for a in ["fixed", "x", "y", "z"] {
        assert_eq!(axes.iter().filter(|&&x| x == a).count(), 4, "{out}");
    }
    // Heels as given, not 29.999999999999996.
    assert!(lines.iter().any(|l| l.starts_with("z,30,")), "{out}");
}

#[test]
fn gz_summary_gm0_is_the_upright_gm_not_the_sampled_slope() {
    // 10° steps: the sampled slope is far off; GM0 is KB + BM − KG = 1/6.
    let o = run(&[
        "gz", BOX, "--volume", "2000", "--kg", "4", "--heels", "0:90:10",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    let gm0 = out
        .split("GM0 ")
        .nth(1)
        .and_then(|s| s.split_whitespace().next())
        .unwrap();
    assert_eq!(gm0, format!("{:.4}", 2.5 + 5.0 / 3.0 - 4.0), "{out}");
    // JSON keeps full precision.
    let j = stdout(&run(&[
        "gz", BOX, "--volume", "2000", "--kg", "4", "--heels", "0:90:10", "--json",
    ]));
    let v: serde_json::Value = serde_json::from_str(&j).unwrap();
    let g = v["summary"]["gm0_m"].as_f64().unwrap();
    assert!((g - (2.5 + 5.0 / 3.0 - 4.0)).abs() < 1e-9, "{g}");
}

#[test]
fn basin_prints_a_short_summary() {
    let dir = std::env::temp_dir().join(format!("cli_output_basin_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let json = dir.join("b.json");
    let o = run(&[
        "basin",
        "--nx",
        "6",
        "--nv",
        "6",
        "--cycles",
        "2",
        "--steps",
        "16",
        "--attractor-cycles",
        "4",
        "--json",
        json.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(out.lines().count() <= 8, "{out}");
    for what in ["GIM", "safe fraction", "attractor", "6×6"] {
        assert!(out.contains(what), "{what} in {out}");
    }
    assert!(!out.contains("restoring") && !out.contains('{'), "{out}");
    // The full summary, with the model, goes to the file.
    let full: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert!(full["model"]["restoring"].is_object());
    let sf = full["safe_fraction"].as_f64().unwrap();
    assert!(out.contains(&format!("safe fraction {sf:.4}")), "{out}");
}

#[test]
fn plots_are_written() {
    let dir = std::env::temp_dir().join(format!("cli_output_plots_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let hc = dir.join("hc.png");
    let kn = dir.join("kn.svg");
    let o = run(&[
        "hydrostatics",
        BOX,
        "--drafts",
        "1:9:1",
        "--kg",
        "3",
        "--plot",
        hc.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(std::fs::metadata(&hc).unwrap().len() > 10_000);
    let o = run(&[
        "kn",
        BOX,
        "--volumes",
        "1000:3000:1000",
        "--heels",
        "0:90:5",
        "--plot",
        kn.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    // 19 heels: the ninth and later reuse colours, so dashes and dots appear.
    let svg = std::fs::read_to_string(&kn).unwrap();
    assert!(svg.contains("90°") && svg.contains("5°"));
}

#[test]
fn the_example_booklet_is_written_and_bad_ship_files_are_refused() {
    let dir = std::env::temp_dir().join(format!("cli_output_booklet_{}", std::process::id()));
    let example = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/wigley_booklet.toml"
    );
    let o = run(&["booklet", example, "--out", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    // One line per condition in the summary, with its verdict.
    let out = stdout(&o);
    assert_eq!(
        out.lines()
            .filter(|l| l.contains("PASS") || l.contains("FAIL"))
            .count(),
        4,
        "{out}"
    );
    let md = std::fs::read_to_string(dir.join("booklet.md")).unwrap();
    for want in [
        "Part A 2.2",
        "Part A 2.3",
        "KN cross curves",
        "θf",
        "gz_4.png",
    ] {
        assert!(md.contains(want), "{want}");
    }
    for k in 1..=4 {
        assert!(
            std::fs::metadata(dir.join(format!("gz_{k}.png")))
                .unwrap()
                .len()
                > 10_000
        );
        assert!(
            std::fs::metadata(dir.join(format!("kn_{k}.png")))
                .unwrap()
                .len()
                > 10_000
        );
    }
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("booklet.json")).unwrap()).unwrap();
    assert_eq!(json["pages"].as_array().unwrap().len(), 4);
    // A bad file: one line, exit 1, nothing written.
    let text = std::fs::read_to_string(example).unwrap();
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, text.replace("percent = 98.0", "percent = 120.0")).unwrap();
    let out2 = dir.join("bad_out");
    refused(
        &[
            "booklet",
            bad.to_str().unwrap(),
            "--out",
            out2.to_str().unwrap(),
        ],
        "120",
    );
    assert!(!out2.exists());
    refused(&["booklet", "/nonexistent/ship.toml"], "cannot read");
}

#[test]
fn design_writes_its_report_and_maps_and_refuses_bad_input() {
    let dir = std::env::temp_dir().join(format!("capsize_design_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let out = dir.to_str().unwrap();
    // A tiny map: 3 × 3 designs, 5 Ω points, the one-harmonic comparison on.
    let small = [
        "--grid",
        "3",
        "--omega-points",
        "5",
        "--max-iters",
        "2",
        "--a1",
        "0",
        "1.5",
        "--a2",
        "-1",
        "2",
    ];
    // The map with slices in ζ (each slice's heat maps, the optima marked),
    // its summary on stdout.
    let mut args = vec!["design", "--out", out, "--json"];
    args.extend(small);
    args.extend(["--slice-zetas", "0.2", "--slice-grid", "3"]);
    let o = run(&args);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let summary: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("JSON summary");
    assert!(
        summary["map"]["constraint"]
            .as_str()
            .unwrap()
            .contains("no constraint")
    );
    assert_eq!(summary["optima"].as_array().unwrap().len(), 4);
    for z in ["0.1", "0.2"] {
        for c in ["melnikov_min", "melnikov_area", "wedge_min", "wedge_area"] {
            let png = dir.join(format!("slice_zeta_{z}_{c}.png"));
            assert!(
                std::fs::metadata(&png)
                    .map(|m| m.len() > 5_000)
                    .unwrap_or(false),
                "{png:?}"
            );
        }
    }
    let report = std::fs::read_to_string(dir.join("design.md")).unwrap();
    assert!(
        report.contains("Command: `capsize design --out"),
        "{report}"
    );
    assert!(report.contains("Do the optima coincide?"), "{report}");
    for c in ["melnikov_min", "melnikov_area", "wedge_min", "wedge_area"] {
        let png = std::fs::read(dir.join(format!("{c}.png"))).unwrap();
        assert!(png.starts_with(b"\x89PNG"), "{c}.png");
        assert!(report.contains(&format!("![{c}]({c}.png)")), "{report}");
    }
    let csv = std::fs::read_to_string(dir.join("design_map.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 9, "{csv}");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("design.json")).unwrap()).unwrap();
    assert_eq!(json["map"]["points"].as_array().unwrap().len(), 9);

    // The breaking band: the report says where the areas' [Ω1, Ω2] come from.
    let mut args = vec!["design", "--out", out, "--omega-band", "breaking"];
    args.extend(small);
    let o = run(&args);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let report = std::fs::read_to_string(dir.join("design.md")).unwrap();
    assert!(report.contains("breaking-wave line"), "{report}");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("design.json")).unwrap()).unwrap();
    let scored: Vec<&serde_json::Value> = json["map"]["scores"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|s| !s.is_null())
        .collect();
    assert!(!scored.is_empty());
    for s in scored {
        assert!(s["melnikov_band"]["omega1"].is_number(), "{s}");
        assert!(s["wedge_band"]["omega2_breaking"].is_boolean(), "{s}");
    }

    // Bad input: one line naming why, exit 1, before any work.
    let bad: [(&[&str], &str); 8] = [
        (&["--omega-band", "steep"], "omega_band"),
        // a2_max(−1) = 1 < 2: the box holds no admissible curve.
        (
            &["--a1", "-2", "-1", "--a2", "2", "3"],
            "exclude the whole admissible region",
        ),
        (&["--energy", "0.05"], "no admissible curve"),
        (&["--a1", "1", "1"], "a1 bounds"),
        (&["--grid", "1"], "grid"),
        (&["--zeta", "-0.1"], "zeta"),
        (&["--method", "hb-0"], "method"),
        (&["--omega-min", "1.5"], "Omega range"),
    ];
    for (extra, what) in bad {
        let mut args = vec!["design", "--out", out];
        args.extend(extra);
        refused(&args, what);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn version_names_the_release_and_the_commit() {
    let out = Command::new(BIN).arg("--version").output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let expected = format!("capsize {} (commit ", env!("CARGO_PKG_VERSION"));
    assert!(text.starts_with(&expected), "{text}");
    let commit = text
        .trim_end()
        .trim_end_matches(')')
        .rsplit(' ')
        .next()
        .unwrap();
    assert!(
        commit == "unknown"
            || (commit.len() == 12 && commit.chars().all(|c| c.is_ascii_hexdigit())),
        "{text}"
    );
}
