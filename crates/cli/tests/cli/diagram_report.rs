//! `capsize diagram` and `capsize melnikov` say what they found: a GZ table
//! whose upright value is rounding keeps its Melnikov curve, the report's
//! headline marks the capsize boundary and what is realisable, and a hull
//! that stops balancing at the end of a z' curve gets its diagram with the
//! cut said.

use std::path::PathBuf;
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_capsize");

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "capsize-diagram-report-{name}-{}",
        std::process::id()
    ));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn melnikov_accepts_a_gz_table_with_rounding_at_zero_heel() {
    let dir = scratch("mel");
    // A softening GZ every 5° to 90° (φ_v = 70°), GZ(0) = 1.8e-11 m as a
    // hull's exported table had it.
    let mut s = String::from("heel_deg,gz_m\n");
    for deg in (0..=90).step_by(5) {
        let p = f64::from(deg).to_radians();
        let gz = if deg == 0 {
            1.8e-11
        } else {
            0.9 * p.sin() * (1.0 - (p / 70f64.to_radians()).powi(2))
        };
        s.push_str(&format!("{deg},{gz}\n"));
    }
    let table = dir.join("gz.csv");
    std::fs::write(&table, s).unwrap();
    let o = Command::new(BIN)
        .args(["melnikov", "--model", "gz", "--gz-file"])
        .arg(&table)
        .args(["--gm", "0.9", "--zeta", "0.05"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(v["criterion1"]["f_min"].as_f64().unwrap() > 0.0, "{v}");
}

#[test]
fn the_diagram_report_marks_the_capsize_boundary_realisability_and_the_cut_table() {
    let dir = scratch("diag");
    // The Wigley hull with G 1 m forward, about z': it does not balance at
    // 179°–180°, so the table ends at 178° (past φ_v ≈ 62°).
    let ship = dir.join("ship.toml");
    std::fs::write(
        &ship,
        r#"name = "Wigley, G forward"
[hull]
source = "wigley:L=100,B=10,T=6.25,D=8"
[loading]
volume_m3 = 2776.7
kg_m = 4.9
lcg_m = 1.0
[roll]
inertia = { kind = "gyradius", kxx_m = 4.0, added_fraction = 0.15 }
damping = { kind = "zeta", zeta = 0.05 }
axis = "z"
[diagram]
methods = ["hb-7", "simulation"]
points = 3
omega_min = 0.9
omega_max = 1.1
f_max = 0.4
"#,
    )
    .unwrap();
    let out = dir.join("out");
    let o = Command::new(BIN)
        .arg("diagram")
        .arg(&ship)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(md.contains("| realisable |"), "{md}");
    assert!(
        md.lines()
            .any(|l| l.starts_with("| lowest F | simulated escape | **Capsize.**")),
        "{md}"
    );
    assert!(md.contains("the table ends at 178°"), "{md}");
    // The Melnikov rows are there: the hull's GZ(0) is exactly zero now.
    assert!(md.contains("| melnikov |"), "{md}");
    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("diagram.json")).unwrap()).unwrap();
    let omitted = j["diagram"]["omitted"].as_array().unwrap();
    assert!(
        omitted.iter().all(|o| o["part"] != "melnikov"),
        "{omitted:?}"
    );
    // Whatever is omitted is a row of the table with its reason.
    for o in omitted {
        let part = o["part"].as_str().unwrap();
        assert!(
            md.contains(&format!("| — | {part} | **not computed**: ")),
            "{md}"
        );
    }
    let head = j["waves"]["headline"].as_array().unwrap();
    assert!(!head.is_empty());
    for h in head {
        assert!(h["wave"]["realisable"].is_boolean(), "{h}");
        assert!(h["status"].is_string(), "{h}");
    }
    let csv = std::fs::read_to_string(out.join("diagram.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    assert!(
        header.ends_with("T_w_s,lambda_m,H_m,steepness,realisable,unrealisable_reason"),
        "{header}"
    );
    // Every row with a boundary says whether its wave is realisable.
    for line in csv.lines().skip(1) {
        let cols: Vec<&str> = line.split(',').collect();
        assert_eq!(cols.len(), 12, "{line}");
        if !cols[4].is_empty() {
            assert!(cols[10] == "true" || cols[10] == "false", "{line}");
            assert_eq!(cols[10] == "false", !cols[11].is_empty(), "{line}");
        }
    }
}
