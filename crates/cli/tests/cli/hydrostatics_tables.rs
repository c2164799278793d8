//! `capsize hydrostatics` by draughts, with form coefficients, stiffness and
//! the sectional area curve; `capsize booklet` writes the weather
//! criterion's plot and the hydrostatic and sounding tables.

use crate::common::{run, stderr, stdout};

const BOX: &str = "box:L=40,B=10,D=8";

fn json(args: &[&str]) -> serde_json::Value {
    let o = run(args);
    assert_eq!(o.status.code(), Some(0), "{args:?}: {}", stderr(&o));
    serde_json::from_str(&stdout(&o)).unwrap()
}

#[test]
fn hydrostatics_by_draughts_is_the_trapezoid_with_its_coefficients() {
    let v = json(&[
        "hydrostatics",
        BOX,
        "--draft-aft",
        "3.4",
        "--draft-fwd",
        "2.6",
        "--kg",
        "2.5",
        "--stations",
        "5",
        "--json",
    ]);
    let f = |k: &str| v[k].as_f64().unwrap();
    assert!((f("volume_m3") - 1200.0).abs() < 1e-9);
    assert!((f("trim_deg") - (-0.8f64 / 40.0).atan().to_degrees()).abs() < 1e-12);
    assert!((v["cob_m"][0].as_f64().unwrap() + 0.8 * 40.0 / 36.0).abs() < 1e-9);
    let c = &v["form"];
    assert!((c["c_b"].as_f64().unwrap() - 1.0).abs() < 1e-12);
    assert!((c["c_wp"].as_f64().unwrap() - 1.0).abs() < 1e-12);
    let m = &v["stiffness"]["matrix"];
    // Heave stiffness ρg·A_WP on the inclined waterplane (A = L·B/cosθ).
    let cos = (-0.8f64 / 40.0).atan().cos();
    let c33 = m[0][0].as_f64().unwrap();
    assert!((c33 - 1.025 * 9.80665 * 400.0 / cos).abs() < 1e-9 * c33);
    let s = &v["sectional_area_curve"];
    assert_eq!(s["x_m"].as_array().unwrap().len(), 5);
    // At x the local draught is 3 − 0.02·x: A = B·(3 − 0.02·x).
    for (x, a) in s["x_m"]
        .as_array()
        .unwrap()
        .iter()
        .zip(s["area_m2"].as_array().unwrap())
    {
        let (x, a) = (x.as_f64().unwrap(), a.as_f64().unwrap());
        assert!((a - 10.0 * (3.0 - 0.02 * x)).abs() < 1e-9, "A({x}) = {a}");
    }
    // The readable output names them.
    let o = run(&[
        "hydrostatics",
        BOX,
        "--draft-aft",
        "3.4",
        "--draft-fwd",
        "2.6",
        "--kg",
        "2.5",
    ]);
    let text = stdout(&o);
    assert!(text.contains("C_B, C_M, C_P, C_WP"), "{text}");
    assert!(text.contains("stiffness C"), "{text}");
    assert!(text.contains("sectional area curve"), "{text}");
}

#[test]
fn draughts_are_refused_half_given_or_with_a_trim() {
    for args in [
        vec!["hydrostatics", BOX, "--draft-aft", "3"],
        vec![
            "hydrostatics",
            BOX,
            "--draft-aft",
            "3",
            "--draft-fwd",
            "3",
            "--trim",
            "1",
        ],
        vec![
            "hydrostatics",
            BOX,
            "--draft-aft",
            "3",
            "--draft-fwd",
            "3",
            "--perpendiculars",
            "5,5",
        ],
        vec![
            "hydrostatics",
            BOX,
            "--draft-aft",
            "3",
            "--draft-fwd",
            "3",
            "--perpendiculars",
            "1",
        ],
        vec!["hydrostatics", BOX, "--draft", "3", "--stations", "1"],
    ] {
        let o = run(&args);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {}", stdout(&o));
        let err = stderr(&o);
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.starts_with("capsize: error: "), "{err}");
    }
}

#[test]
fn csv_carries_the_form_coefficients() {
    let o = run(&["hydrostatics", BOX, "--drafts", "2,3", "--csv"]);
    let text = stdout(&o);
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let k = head.iter().position(|h| *h == "c_b").unwrap();
    for l in lines {
        let v: f64 = l.split(',').nth(k).unwrap().parse().unwrap();
        assert!((v - 1.0).abs() < 1e-12, "{l}");
    }
}

const SHIP: &str = r#"
name = "table barge"
[hull]
source = "box:L=60,B=10,D=10,nx=6,ny=4,nz=5"
[lightship]
mass_t = 2000.0
kg_m = 4.0
[[tanks]]
name = "WB"
shape = "box:L=10,B=6,D=4@at=0,0,1"
density_t_m3 = 1.0
[wind]
profile = { kind = "area", area_m2 = 600.0, centroid_z_m = 9.0 }
[weather]
bilge = { kind = "round" }
[booklet]
max_heel_deg = 60.0
kn_heels_deg = [10.0, 20.0]
kn_displacements_t = [2000.0, 2400.0]
limiting_kg = false
[[conditions]]
name = "ballast"
tanks = [{ tank = "WB", level_m = 3.0 }]
"#;

#[test]
fn booklet_writes_the_weather_plot_and_the_tables() {
    let dir = std::env::temp_dir().join(format!("cli_booklet_tables_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("barge.toml");
    std::fs::write(&file, SHIP).unwrap();
    let out = dir.join("out");
    let o = run(&[
        "booklet",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    for f in ["weather_1.png", "weather_1.svg"] {
        let len = std::fs::metadata(out.join(f)).unwrap().len();
        assert!(len > 1000, "{f}: {len} bytes");
    }
    let md = std::fs::read_to_string(out.join("booklet.md")).unwrap();
    assert!(md.contains("![Weather criterion](weather_1.png)"));
    assert!(md.contains("### Hydrostatic table at trim"));
    assert!(md.contains("**WB** at trim"));
    let html = std::fs::read_to_string(out.join("booklet.html")).unwrap();
    assert!(html.contains("data-plot=\"weather_1.svg\""));
    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("booklet.json")).unwrap()).unwrap();
    let page = &j["pages"][0];
    // Eleven default draughts, and the 10 steps of the tank's table.
    assert_eq!(
        page["hydrostatic_table"]["rows"].as_array().unwrap().len(),
        11
    );
    assert_eq!(page["soundings"][0]["rows"].as_array().unwrap().len(), 11);
    // TPC = ρ·L·B/100 on every row of the level box.
    for r in page["hydrostatic_table"]["rows"].as_array().unwrap() {
        assert!(
            (r["tpc_t_per_cm"].as_f64().unwrap() - 1.025 * 6.0).abs() < 1e-9,
            "{r}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
