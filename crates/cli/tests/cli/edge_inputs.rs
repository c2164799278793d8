//! The edge-input matrix: every subcommand on single values, empty,
//! reversed and zero-step ranges, NaN and ∞, negatives, huge sizes and
//! conflicting arguments. Each run must end with exit code 0 or 1 (never a
//! panic's 101 or a signal), a failure must print exactly one stderr line
//! `capsize: error: ...`, and stdout must hold no NaN or infinity.

use std::io::Read;
use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_capsize");
/// A small box, 10 × 4 × 3 m; at draft 1.5 m its volume is 60 m³.
const H: &str = "box:L=10,B=4,D=3";

/// The result of one run.
struct Run {
    code: Option<i32>,
    stdout: String,
    stderr: String,
}

/// A scratch directory for this test process.
fn scratch() -> PathBuf {
    let d = std::env::temp_dir().join(format!("capsize_edge_{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs the binary with a watchdog: a run over 20 s is killed and fails.
fn run(args: &[&str]) -> Run {
    let mut child = Command::new(BIN)
        .args(args)
        .current_dir(scratch())
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn capsize");
    let mut out = child.stdout.take().unwrap();
    let mut err = child.stderr.take().unwrap();
    let t_out = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = out.read_to_string(&mut s);
        s
    });
    let t_err = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = err.read_to_string(&mut s);
        s
    });
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        if start.elapsed() > Duration::from_secs(20) {
            let _ = child.kill();
            let _ = child.wait();
            panic!("capsize {args:?} ran over 20 s");
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    Run {
        code: status.code(),
        stdout: t_out.join().unwrap(),
        stderr: t_err.join().unwrap(),
    }
}

/// A token of the output that spells NaN or infinity.
fn non_finite_token(s: &str) -> Option<String> {
    s.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .find(|t| {
            let t = t.to_ascii_lowercase();
            t == "nan" || t == "inf" || t == "infinity"
        })
        .map(str::to_string)
}

/// The checks every run must pass; returns a description of a failure.
fn check(args: &[&str]) -> Result<Run, String> {
    let r = run(args);
    match r.code {
        Some(0) => {}
        Some(1) => {
            let lines: Vec<&str> = r.stderr.lines().filter(|l| !l.is_empty()).collect();
            let errors: Vec<&&str> = lines
                .iter()
                .filter(|l| !l.starts_with("capsize: warning:") && !l.starts_with("capsize: note:"))
                .collect();
            if errors.len() != 1 || !errors[0].starts_with("capsize: error: ") {
                return Err(format!(
                    "{args:?}: exit 1 without a single `capsize: error:` line:\n{}",
                    r.stderr
                ));
            }
        }
        c => {
            return Err(format!("{args:?}: exit {c:?}\nstderr: {}", r.stderr));
        }
    }
    if let Some(t) = non_finite_token(&r.stdout) {
        return Err(format!("{args:?}: {t:?} in stdout:\n{}", r.stdout));
    }
    Ok(r)
}

/// Runs a matrix: every case must pass [`check`]; all failures are listed.
fn matrix(cases: &[Vec<String>]) -> Vec<Run> {
    let mut failures = Vec::new();
    let mut runs = Vec::new();
    for c in cases {
        let a: Vec<&str> = c.iter().map(String::as_str).collect();
        match check(&a) {
            Ok(r) => runs.push(r),
            Err(e) => failures.push(e),
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
    runs
}

fn case(base: &[&str], extra: &[&str]) -> Vec<String> {
    base.iter().chain(extra).map(|s| s.to_string()).collect()
}

/// Numbers that a numeric option must survive.
const NUMBERS: [&str; 9] = [
    "nan", "inf", "-inf", "-1", "0", "1e300", "-1e300", "1e-300", "NaN",
];

/// Lists and ranges that a list option must survive.
const RANGES: [&str; 10] = [
    "5",
    "10:10:1",
    "",
    "10:0:1",
    "0:10:0",
    "0:10:-1",
    "nan",
    "0,,10",
    "0:1e12:1",
    "-30:30:15",
];

#[test]
fn hydrostatics_matrix() {
    let mut cases = vec![
        case(&["hydrostatics", H, "--draft", "1.5"], &[]),
        case(&["hydrostatics", H, "--draft", "1.5", "--json"], &[]),
        case(
            &["hydrostatics", H, "--drafts", "0.5:2.5:0.5", "--csv"],
            &[],
        ),
        case(&["hydrostatics", H, "--draft", "2", "--drafts", "2,3"], &[]),
        case(&["hydrostatics", H], &[]),
        case(
            &[
                "hydrostatics",
                "box:L=10,B=4,D=3,nx=1000000,ny=1000000,nz=1000000",
            ],
            &["--draft", "1"],
        ),
        case(&["hydrostatics", "sphere:R=3", "--draft", "1"], &[]),
        case(&["hydrostatics", "/nonexistent.stl", "--draft", "1"], &[]),
    ];
    for v in NUMBERS {
        for opt in ["--draft", "--heel", "--trim", "--kg", "--rho", "--scale"] {
            let mut c = case(&["hydrostatics", H], &[opt, v]);
            if opt != "--draft" {
                c.extend(["--draft".to_string(), "1.5".to_string()]);
            }
            cases.push(c);
        }
    }
    for r in RANGES {
        cases.push(case(&["hydrostatics", H, "--drafts", r], &[]));
    }
    matrix(&cases);
}

#[test]
fn equilibrium_gz_kn_matrix() {
    let load = ["--volume", "60", "--kg", "1"];
    let mut cases = vec![
        case(&["equilibrium", H], &load),
        case(&["equilibrium", H, "--kg", "1"], &[]),
        case(
            &[
                "equilibrium",
                H,
                "--volume",
                "60",
                "--mass",
                "61",
                "--kg",
                "1",
            ],
            &[],
        ),
        case(&["equilibrium", H, "--volume", "60", "--kg", "9"], &[]),
        case(&["equilibrium", H, "--volume", "1e12", "--kg", "1"], &[]),
        case(
            &["gz", H, "--axis", "all", "--csv", "--heels", "0:30:10"],
            &load,
        ),
        case(&["gz", H, "--axis", "bogus"], &load),
        case(&["gz", H, "--initial-trim", "89"], &load),
        case(
            &[
                "gz", H, "--axis", "z", "--kg", "9", "--volume", "60", "--heels", "0:60:30",
            ],
            &[],
        ),
        case(&["kn", H, "--heels", "5"], &[]),
        case(&["kn", H, "--volumes", "60", "--masses", "61"], &[]),
    ];
    for v in NUMBERS {
        for opt in ["--volume", "--kg", "--lcg", "--tcg"] {
            let mut l = vec!["--volume", "60", "--kg", "1"];
            if let Some(i) = l.iter().position(|a| *a == opt) {
                l[i + 1] = v;
            } else {
                l.extend([opt, v]);
            }
            cases.push(case(&["equilibrium", H], &l));
        }
        cases.push(case(
            &["gz", H, "--heels", "0:30:15", "--initial-trim", v],
            &load,
        ));
        cases.push(case(
            &["gz", H, "--heels", "0:30:15", "--azimuth", v, "--axis", "x"],
            &load,
        ));
    }
    for r in RANGES {
        cases.push(case(&["gz", H, "--heels", r], &load));
        cases.push(case(&["gz", H, "--heels", r, "--axis", "z"], &load));
        cases.push(case(&["kn", H, "--volumes", r, "--heels", "0:30:15"], &[]));
        cases.push(case(&["kn", H, "--volumes", "30,60", "--heels", r], &[]));
        cases.push(case(&["kn", H, "--masses", r, "--heels", "5"], &[]));
    }
    matrix(&cases);
}

#[test]
fn criteria_and_scan_matrix() {
    let load = ["--volume", "60", "--kg", "1"];
    let mut cases = vec![
        case(&["criteria", H], &load),
        case(&["criteria", H, "--axis", "z"], &load),
        case(&["criteria", H, "--volume", "60", "--kg", "9"], &[]),
        case(&["scan", H, "--heel", "30", "--steps", "36"], &load),
        case(&["scan", H, "--heel", "30", "--steps", "0"], &load),
        case(&["scan", H, "--heel", "30", "--steps", "1"], &load),
        case(
            &["scan", H, "--heel", "30", "--steps", "1000000000000"],
            &load,
        ),
        case(
            &[
                "scan",
                H,
                "--heel",
                "30",
                "--initial-trim",
                "89",
                "--steps",
                "36",
            ],
            &load,
        ),
        case(&["scan", H, "--heel", "200", "--steps", "36"], &load),
        case(&["scan", H, "--heel", "-180", "--steps", "36"], &load),
    ];
    for v in NUMBERS.iter().chain(&["200", "25", "-5", "180"]) {
        cases.push(case(&["criteria", H, "--flooding-angle", v], &load));
        cases.push(case(&["scan", H, "--steps", "36", "--heel", v], &load));
    }
    matrix(&cases);
}

/// A GZ table of the wall-sided box at draft 1.5 m and KG 1 m (GM 0.6389 m),
/// to 35°, then a tail to φ_v.
fn gz_table() -> PathBuf {
    let path = scratch().join("box_gz.csv");
    crate::common::wall_sided_gz_table(&path, 0.75 + 16.0 / 18.0 - 1.0, 16.0 / 18.0, 35);
    path
}

#[test]
fn roll_matrix() {
    let table = gz_table();
    let table = table.to_str().unwrap();
    let sim = ["roll", "simulate", "--periods", "2"];
    let mut cases = vec![
        case(&sim, &[]),
        case(&sim, &["--model", "poly", "--coeffs", "0"]),
        case(&sim, &["--model", "poly", "--coeffs", "0,2"]),
        case(&sim, &["--model", "poly", "--coeffs", "0,1,-1"]),
        case(&sim, &["--model", "poly"]),
        case(&sim, &["--model", "gz"]),
        case(
            &sim,
            &["--model", "gz", "--gz-file", table, "--gm", "0.6389"],
        ),
        case(&sim, &["--model", "gz", "--gz-file", table, "--gm", "10"]),
        case(
            &sim,
            &[
                "--model", "hull", "--hull", H, "--kg", "1", "--volume", "60",
            ],
        ),
        case(&sim, &["--periods", "0"]),
        case(&sim, &["--samples-per-period", "0"]),
        case(&sim, &["--rk4-steps", "0"]),
        case(&["roll", "poincare", "--iterations", "5"], &[]),
        case(&["roll", "poincare", "--iterations", "0"], &[]),
        case(
            &[
                "roll", "sweep", "--from", "0.8", "--to", "0.9", "--steps", "3",
            ],
            &["--transient", "5", "--record", "2"],
        ),
        case(
            &[
                "roll", "sweep", "--from", "0.9", "--to", "0.8", "--steps", "3",
            ],
            &["--transient", "5", "--record", "2"],
        ),
        case(
            &[
                "roll", "sweep", "--from", "0.8", "--to", "0.9", "--steps", "0",
            ],
            &[],
        ),
        case(
            &[
                "roll",
                "sweep",
                "--from",
                "0.8",
                "--to",
                "0.9",
                "--steps",
                "1000000000000",
            ],
            &[],
        ),
    ];
    for v in NUMBERS {
        for opt in [
            "--x0",
            "--v0",
            "--omega",
            "--zeta",
            "--forcing",
            "--bias",
            "--d2",
            "--psi0",
            "--a1",
        ] {
            let mut c = case(&sim, &[opt, v]);
            if opt == "--a1" {
                c.extend(["--model".to_string(), "seventh".to_string()]);
            }
            cases.push(c);
        }
        cases.push(case(&sim, &["--rtol", v]));
        cases.push(case(&sim, &["--tau0", v]));
        cases.push(case(
            &["roll", "poincare", "--iterations", "5", "--omega", v],
            &[],
        ));
        cases.push(case(
            &["roll", "sweep", "--from", v, "--to", "0.9", "--steps", "3"],
            &["--transient", "5", "--record", "2"],
        ));
    }
    matrix(&cases);
}

#[test]
fn basin_and_curves_matrix() {
    let dir = scratch();
    let out = |n: &str| dir.join(n).to_str().unwrap().to_string();
    let grid = [
        "--nx",
        "4",
        "--nv",
        "4",
        "--cycles",
        "2",
        "--steps",
        "16",
        "--attractor-cycles",
        "4",
    ];
    let (o_int, o_mel, o_hb, o_loci) = (out("int"), out("mel"), out("hb"), out("loci"));
    let mut cases = vec![
        case(&["basin"], &grid),
        case(&["basin", "--nx", "1000000", "--nv", "1000000"], &[]),
        case(&["basin", "--nx", "0", "--nv", "4"], &[]),
        case(&["basin", "--x-range", "1,-1"], &grid),
        case(&["basin", "--x-range", "1"], &grid),
        case(&["basin", "--x-range", "nan,1"], &grid),
        case(&["basin", "--x-cap", "inf,1"], &grid),
        case(
            &["integrity", "--forcing", "0:0.02:0.01", "--out", &o_int],
            &grid,
        ),
        case(&["integrity", "--forcing", "1:0:1", "--out", &o_int], &grid),
        case(
            &[
                "integrity-map",
                "--omega",
                "0.8,0.9",
                "--forcing",
                "0.01",
                "--out",
                &o_int,
            ],
            &grid,
        ),
        case(&["melnikov", "--points", "5", "--out", &o_mel], &[]),
        case(&["melnikov", "--points", "0", "--out", &o_mel], &[]),
        case(&["melnikov", "--points", "1", "--out", &o_mel], &[]),
        case(&["melnikov", "--points", "1e9", "--out", &o_mel], &[]),
        case(
            &["melnikov", "--points", "1000000000", "--out", &o_mel],
            &[],
        ),
        case(
            &[
                "melnikov",
                "--omega-min",
                "2",
                "--omega-max",
                "1",
                "--out",
                &o_mel,
            ],
            &[],
        ),
        case(
            &[
                "hb",
                "--omega-min",
                "0.8",
                "--omega-max",
                "0.9",
                "--out",
                &o_hb,
            ],
            &[],
        ),
        case(&["hb", "--harmonics", "0", "--out", &o_hb], &[]),
        case(&["hb", "--harmonics", "100000", "--out", &o_hb], &[]),
        case(
            &[
                "hb",
                "--omega-min",
                "0.9",
                "--omega-max",
                "0.8",
                "--out",
                &o_hb,
            ],
            &[],
        ),
        case(&["loci", "--points", "3", "--out", &o_loci], &[]),
        case(&["loci", "--points", "0", "--out", &o_loci], &[]),
        case(&["loci", "--points", "1000000000", "--out", &o_loci], &[]),
        case(
            &[
                "loci",
                "--omega-min",
                "2",
                "--omega-max",
                "1",
                "--out",
                &o_loci,
            ],
            &[],
        ),
    ];
    for v in NUMBERS {
        cases.push(case(&["basin", "--forcing", v], &grid));
        cases.push(case(
            &["melnikov", "--points", "5", "--phi-v", v, "--out", &o_mel],
            &[],
        ));
        cases.push(case(
            &[
                "melnikov",
                "--points",
                "5",
                "--omega-min",
                v,
                "--out",
                &o_mel,
            ],
            &[],
        ));
        cases.push(case(&["hb", "--max-amplitude", v, "--out", &o_hb], &[]));
        cases.push(case(&["hb", "--omega-max", v, "--out", &o_hb], &[]));
        cases.push(case(
            &["loci", "--points", "3", "--f-max", v, "--out", &o_loci],
            &[],
        ));
    }
    matrix(&cases);
}

#[test]
fn fit_and_diagram_matrix() {
    let dir = scratch();
    let table = gz_table();
    let table = table.to_str().unwrap();
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "name = 3\n[hull]\nsource = \"box:L=10\"\n[loading\n").unwrap();
    let wrong = dir.join("wrong.toml");
    std::fs::write(&wrong, "name = \"x\"\n[hull]\nsource = \"box:L=10,B=4,D=3\"\n[loading]\nvolume_m3 = -60\nkg_m = nan\n").unwrap();
    let empty = dir.join("empty.toml");
    std::fs::write(&empty, "").unwrap();
    let out = dir.join("diag").to_str().unwrap().to_string();
    let mut cases = vec![
        case(
            &["fit", "--model", "gz", "--gz-file", table, "--gm", "0.6389"],
            &[],
        ),
        case(
            &[
                "fit",
                "--model",
                "gz",
                "--gz-file",
                table,
                "--gm",
                "0.6389",
                "--degree",
                "0",
            ],
            &[],
        ),
        case(
            &[
                "fit",
                "--model",
                "gz",
                "--gz-file",
                table,
                "--gm",
                "0.6389",
                "--degree",
                "1000000",
            ],
            &[],
        ),
        case(&["fit", "--model", "escape"], &[]),
        case(
            &[
                "fit",
                "--model",
                "gz",
                "--gz-file",
                "/nonexistent.csv",
                "--gm",
                "1",
            ],
            &[],
        ),
        case(
            &[
                "fit", "--model", "hull", "--hull", H, "--kg", "1", "--volume", "60",
            ],
            &[],
        ),
        case(&["diagram", "/nonexistent.toml", "--out", &out], &[]),
    ];
    for f in [&bad, &wrong, &empty, &dir] {
        cases.push(case(&["diagram", f.to_str().unwrap(), "--out", &out], &[]));
    }
    for v in NUMBERS {
        cases.push(case(
            &["fit", "--model", "gz", "--gz-file", table, "--gm", v],
            &[],
        ));
    }
    matrix(&cases);
}

#[test]
fn an_inadmissible_seventh_order_curve_is_refused_saying_why() {
    // a2 ≥ 3 + 2·a1: x = 1 is no saddle; (−5, −7.5): R has a zero inside
    // (0, 1) (the admissible region of capsize::design, tested there).
    for (a1, a2, why) in [
        ("0", "3.5", "not a saddle"),
        ("-5", "-7.5", "zero at x ="),
        ("nan", "1", "must be finite"),
    ] {
        for cmd in [
            &["loci", "--points", "3"][..],
            &["melnikov"][..],
            &["roll", "simulate", "--periods", "1"][..],
        ] {
            let mut args = cmd.to_vec();
            args.extend(["--model", "seventh", "--a1", a1, "--a2", a2]);
            let r = run(&args);
            assert_eq!(r.code, Some(1), "{args:?}: {}", r.stderr);
            let lines: Vec<&str> = r.stderr.lines().filter(|l| !l.is_empty()).collect();
            assert_eq!(lines.len(), 1, "{args:?}: {}", r.stderr);
            assert!(
                lines[0].starts_with("capsize: error: ")
                    && lines[0].contains("not admissible")
                    && lines[0].contains(why),
                "{args:?}: {}",
                lines[0]
            );
        }
    }
    // Just inside the edge a2 < 3 + 2·a1 it runs.
    let r = run(&["melnikov", "--model", "seventh", "--a1", "0", "--a2", "2.9"]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
}
