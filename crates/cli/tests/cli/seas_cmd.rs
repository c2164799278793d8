//! `capsize seas`: the command writes every file for a ship and for the
//! scaled model, and bad input is one line on stderr with exit code 1.

use crate::common::{run, stderr};

fn ship() -> String {
    concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/wigley.toml").to_string()
}

#[test]
fn writes_every_file_for_a_ship_grid_and_for_the_model() {
    let dir = std::env::temp_dir().join(format!("cli_seas_{}", std::process::id()));
    let out = dir.join("ship");
    let o = run(&[
        "seas",
        &ship(),
        "--out",
        out.to_str().unwrap(),
        "--hs",
        "7,8",
        "--tz",
        "9,10",
        "--realisations",
        "8",
        "--record-periods",
        "150",
        "--methods",
        "brute-force,flux",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    for f in [
        "seas.json",
        "seas.csv",
        "seas.md",
        "rate_map.png",
        "upcrossings.png",
        "sample.png",
    ] {
        assert!(out.join(f).is_file(), "{f}");
    }
    let csv = std::fs::read_to_string(out.join("seas.csv")).unwrap();
    assert_eq!(csv.lines().count(), 5, "{csv}");
    let md = std::fs::read_to_string(out.join("seas.md")).unwrap();
    assert!(md.contains("capsize within 3 h"), "{md}");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("seas.json")).unwrap()).unwrap();
    assert_eq!(json["cells"].as_array().unwrap().len(), 4);

    let out = dir.join("model");
    let o = run(&[
        "seas",
        "--model",
        "escape",
        "--band",
        "0.6,1.5,0.004",
        "--omega0",
        "0.5",
        "--realisations",
        "8",
        "--record-periods",
        "100",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    for f in [
        "seas.json",
        "seas.csv",
        "seas.md",
        "upcrossings.png",
        "sample.png",
    ] {
        assert!(out.join(f).is_file(), "{f}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_input_is_one_line_and_exit_1() {
    let dir = std::env::temp_dir().join(format!("cli_seas_bad_{}", std::process::id()));
    let out = dir.to_str().unwrap();
    for args in [
        vec!["seas", ship().leak() as &str, "--hs", "-2", "--out", out],
        vec!["seas", ship().leak(), "--components", "0", "--out", out],
        vec!["seas", ship().leak(), "--exposure", "0", "--out", out],
        vec![
            "seas",
            ship().leak(),
            "--scatter",
            "/no/such.csv",
            "--out",
            out,
        ],
        vec!["seas", "--model", "escape", "--out", out],
        // The automatic split metric chooses its own tail.
        vec![
            "seas",
            ship().leak(),
            "--split-tail",
            "exponential",
            "--out",
            out,
        ],
        vec!["seas", "/no/such/ship.toml", "--out", out],
    ] {
        let o = run(&args);
        assert_eq!(o.status.code(), Some(1), "{args:?}");
        let e = stderr(&o);
        assert_eq!(e.trim().lines().count(), 1, "{args:?}: {e}");
        assert!(e.starts_with("capsize: error: "), "{e}");
    }
}

#[test]
fn a_store_resumes_to_the_same_seas_json_and_the_grid_has_its_rate_map() {
    let dir = std::env::temp_dir().join(format!("cli_seas_store_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let store = dir.join("seas.jsonl");
    let args = |out: &str| -> Vec<String> {
        [
            "seas",
            "--model",
            "escape",
            "--omega0",
            "0.6",
            "--phi-v",
            "35",
            "--hs",
            "5,6",
            "--tz",
            "8,10",
            "--realisations",
            "6",
            "--components",
            "40",
            "--record-periods",
            "60",
            "--transient-periods",
            "5",
            "--methods",
            "brute-force,flux",
            "--store",
            store.to_str().unwrap(),
            "--out",
            out,
        ]
        .map(String::from)
        .to_vec()
    };
    let a = dir.join("a");
    let b = dir.join("b");
    let run_in = |out: &std::path::Path| {
        let v = args(out.to_str().unwrap());
        let o = run(&v.iter().map(String::as_str).collect::<Vec<_>>());
        assert!(o.status.success(), "{}", stderr(&o));
        std::fs::read_to_string(out.join("seas.json")).unwrap()
    };
    let first = run_in(&a);
    assert_eq!(
        std::fs::read_to_string(&store).unwrap().lines().count(),
        1 + 4
    );
    // Cut back to two finished sea states, as an interrupted run leaves it.
    let text = std::fs::read_to_string(&store).unwrap();
    let kept: Vec<&str> = text.lines().take(3).collect();
    std::fs::write(&store, format!("{}\n", kept.join("\n"))).unwrap();
    let second = run_in(&b);
    assert_eq!(first, second);
    assert!(a.join("rate_map.png").is_file());
    let _ = std::fs::remove_dir_all(&dir);
}

/// The example Wigley with a windage of 700 m² centred 10 m above the keel.
fn windy_ship(dir: &std::path::Path) -> String {
    std::fs::create_dir_all(dir).unwrap();
    let text = std::fs::read_to_string(ship()).unwrap();
    let p = dir.join("windy.toml");
    std::fs::write(
        &p,
        format!(
            "{text}\n[wind]\nprofile = {{ kind = \"area\", area_m2 = 700.0, centroid_z_m = 10.0 }}\n"
        ),
    )
    .unwrap();
    p.to_str().unwrap().to_string()
}

#[test]
fn a_mean_wind_is_in_every_output_and_bad_wind_is_one_line() {
    let dir = std::env::temp_dir().join(format!("cli_seas_wind_{}", std::process::id()));
    let windy = windy_ship(&dir);
    let out = dir.join("out");
    let o = run(&[
        "seas",
        &windy,
        "--out",
        out.to_str().unwrap(),
        "--hs",
        "4",
        "--tz",
        "9",
        "--realisations",
        "4",
        "--record-periods",
        "60",
        "--methods",
        "brute-force,flux",
        "--wind",
        "15",
        "--gusts",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("seas.json")).unwrap()).unwrap();
    assert_eq!(json["spec"]["wind"], 15.0);
    assert_eq!(json["spec"]["gusts"], true);
    let w = &json["cells"][0]["wind"];
    assert_eq!(w["speed_m_s"], 15.0);
    // l_w = P·A·Z/(1000·g·Δ) with P = (504/26²)·U², Z = 10 − d/2, d = 6.25 m.
    let delta = 2776.741017366469 * 1.025;
    let lw = 504.0 / 676.0 * 225.0 * 700.0 * (10.0 - 3.125) / (1000.0 * 9.81 * delta);
    let got = w["lever_m"].as_f64().unwrap();
    assert!((got - lw).abs() < 1e-6 * lw, "{got} {lw}");
    let heel = w["static_heel_deg"].as_f64().unwrap();
    assert!(heel > 0.5 && heel < w["capsize_lee_deg"].as_f64().unwrap());
    // The CSV carries the wind's columns.
    let csv = std::fs::read_to_string(out.join("seas.csv")).unwrap();
    let mut lines = csv.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let row: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| row[head.iter().position(|h| *h == name).unwrap()];
    assert_eq!(col("wind_m_s").parse::<f64>().unwrap(), 15.0);
    assert_eq!(col("static_heel_deg").parse::<f64>().unwrap(), heel);
    // The report says the wind per sea state and where each formula comes from.
    let md = std::fs::read_to_string(out.join("seas.md")).unwrap();
    for s in [
        "Pierson & Moskowitz",
        "Davenport (1961)",
        "IS Code 2008",
        "static heel",
        "(lee)",
    ] {
        assert!(md.contains(s), "{s}: {md}");
    }
    let o = dir.to_str().unwrap();
    for args in [
        vec!["seas", windy.as_str(), "--wind", "-5", "--out", o],
        vec!["seas", windy.as_str(), "--wind", "breeze", "--out", o],
        vec!["seas", windy.as_str(), "--gusts", "--out", o],
        vec!["seas", ship().leak(), "--wind", "15", "--out", o],
        vec![
            "seas", "--model", "escape", "--omega0", "0.6", "--phi-v", "35", "--wind", "15",
            "--out", o,
        ],
    ] {
        let r = run(&args);
        assert_eq!(r.status.code(), Some(1), "{args:?}");
        let e = stderr(&r);
        assert_eq!(e.trim().lines().count(), 1, "{args:?}: {e}");
        assert!(e.starts_with("capsize: error: "), "{e}");
        assert!(e.contains("wind") || e.contains("gusts"), "{e}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
