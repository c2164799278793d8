//! The ship-file front ends: `diagram --condition`, `--json` and `--csv` on
//! `booklet`, `diagram`, `fit` and `design` (a readable table by default),
//! `fit SHIP.toml` against `fit --model hull`, and `design --ship` with the
//! bounds widened to hold the ship.

use crate::common::{ok, run, scratch, stderr};
use std::path::Path;

fn json_of(text: &str) -> serde_json::Value {
    serde_json::from_str(text).expect("JSON")
}

fn file_json(path: &Path) -> serde_json::Value {
    json_of(&std::fs::read_to_string(path).unwrap())
}

/// One error line naming `what`, exit status 1.
fn refused(args: &[&str], what: &str) {
    let o = run(args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{args:?}: {err}");
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines.len(), 1, "{args:?}: {err}");
    assert!(lines[0].starts_with("capsize: error: "), "{err}");
    assert!(lines[0].contains(what), "{args:?}: {err} lacks {what:?}");
}

/// A 40 × 10 × 6 m box barge with two loading conditions over a lightship
/// of 1000 t at KG 3.5 m, its roll particulars and a small diagram.
const CONDITIONS: &str = r#"name = "Barge"
[hull]
source = "box:L=40,B=10,D=6"
[lightship]
mass_t = 1000.0
kg_m = 3.5
lcg_m = 0.0
[[conditions]]
name = "Light"
[[conditions]]
name = "Loaded"
items = [{ name = "cargo", mass_t = 200.0, x_m = 0.0, z_m = 4.1 }]
[roll]
inertia = { kind = "period", t_phi_s = 9.0 }
damping = { kind = "zeta", zeta = 0.05 }
[diagram]
methods = ["hb-3"]
points = 9
f_max = 0.3
"#;

/// The same barge in one `[loading]` (V = 1200 m³, KG 4 m).
const LOADING: &str = r#"name = "Barge at KG 4"
[hull]
source = "box:L=40,B=10,D=6"
[loading]
volume_m3 = 1200.0
kg_m = 4.0
[roll]
inertia = { kind = "period", t_phi_s = 9.0 }
damping = { kind = "zeta", zeta = 0.05 }
"#;

#[test]
fn diagram_takes_a_condition_and_prints_json_csv_or_a_table() {
    let dir = scratch("ship_frontends", "diagram");
    let ship = dir.join("ship.toml");
    std::fs::write(&ship, CONDITIONS).unwrap();
    let (s, out) = (ship.to_str().unwrap(), dir.join("d"));
    let o = out.to_str().unwrap();
    let printed = json_of(&ok(&[
        "diagram",
        s,
        "--condition",
        "Loaded",
        "--out",
        o,
        "--json",
    ]));
    assert_eq!(printed, file_json(&out.join("diagram.json")));
    // The condition chosen: Δ = 1000 + 200 t, named in the result.
    let delta = printed["displacement_t"].as_f64().unwrap();
    assert!((delta - 1200.0).abs() < 1e-9, "{delta}");
    assert_eq!(printed["name"], "Barge, Loaded");
    // Without --condition: the first condition, the lightship alone.
    let first = json_of(&ok(&["diagram", s, "--out", o, "--json", "-q"]));
    assert!((first["displacement_t"].as_f64().unwrap() - 1000.0).abs() < 1e-9);
    // CSV: the written diagram.csv, a header and a row per curve point.
    let csv = ok(&["diagram", s, "--condition", "Loaded", "--out", o, "--csv"]);
    assert_eq!(
        csv,
        std::fs::read_to_string(out.join("diagram.csv")).unwrap()
    );
    let lines: Vec<&str> = csv.lines().collect();
    assert!(lines[0].starts_with("method_id,omega,"), "{}", lines[0]);
    assert!(lines.len() > 9, "{csv}");
    let width = lines[0].split(',').count();
    assert!(lines.iter().all(|l| l.split(',').count() == width));
    // The default: a readable table of the headline.
    let table = ok(&["diagram", s, "--condition", "Loaded", "--out", o]);
    assert!(
        table.contains("criterion") && table.contains("lowest f"),
        "{table}"
    );
    assert!(table.contains("hb-3: wedge"), "{table}");
    // A condition the file does not have: one line naming it and the others.
    refused(
        &["diagram", s, "--condition", "Heavy", "--out", o],
        "\"Heavy\"",
    );
    refused(
        &["diagram", s, "--condition", "Heavy", "--out", o],
        "Light, Loaded",
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn fit_of_a_ship_file_is_fit_of_the_hull_model_bit_for_bit() {
    let dir = scratch("ship_frontends", "fit");
    let ship = dir.join("ship.toml");
    std::fs::write(&ship, LOADING).unwrap();
    let s = ship.to_str().unwrap();
    let hull = [
        "--model",
        "hull",
        "--hull",
        "box:L=40,B=10,D=6",
        "--kg",
        "4",
        "--volume",
        "1200",
    ];
    for degree in [None, Some("9")] {
        let mut a = vec!["fit", s, "--json"];
        let mut b = vec!["fit"];
        b.extend(hull);
        b.push("--json");
        if let Some(d) = degree {
            a.extend(["--degree", d]);
            b.extend(["--degree", d]);
        }
        let (fa, fb) = (json_of(&ok(&a)), json_of(&ok(&b)));
        assert_eq!(fa, fb, "degree {degree:?}");
        assert!(fa["seventh"]["a1"].is_number());
        assert_eq!(fa["odd"].is_null(), degree.is_none());
    }
    // A condition of a ship file with conditions, and a bad one.
    let cond = dir.join("cond.toml");
    std::fs::write(&cond, CONDITIONS).unwrap();
    let c = cond.to_str().unwrap();
    let light = json_of(&ok(&["fit", c, "--condition", "Light", "--json"]));
    let loaded = json_of(&ok(&["fit", c, "--condition", "Loaded", "--json"]));
    assert_ne!(light["gm_m"], loaded["gm_m"]);
    refused(&["fit", c, "--condition", "Heavy"], "\"Heavy\"");
    // A ship file and a model at once are refused.
    refused(&["fit", s, "--model", "escape"], "--model");
    // CSV: the fitted heels first, a row each; the columns are the fit's
    // parallel arrays.
    let fit = json_of(&ok(&["fit", s, "--json"]));
    let csv = ok(&["fit", s, "--csv"]);
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], "heel_deg,gz_m,gz_seventh_m");
    assert_eq!(lines.len(), 1 + fit["heel_deg"].as_array().unwrap().len());
    let last: Vec<f64> = lines[lines.len() - 1]
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    let heels = fit["heel_deg"].as_array().unwrap();
    assert_eq!(last[0], heels[heels.len() - 1].as_f64().unwrap());
    assert!(last[0] <= fit["phi_v_deg"].as_f64().unwrap());
    // The readable default names a1 and a2 as the JSON gives them.
    let table = ok(&["fit", s]);
    let a1 = fit["seventh"]["a1"].as_f64().unwrap();
    assert!(table.contains(&format!("a1 = {a1:.6}")), "{table}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn design_places_the_ship_inside_widened_bounds() {
    let dir = scratch("ship_frontends", "design");
    let ship = dir.join("ship.toml");
    std::fs::write(&ship, LOADING).unwrap();
    let s = ship.to_str().unwrap();
    let out = dir.join("d");
    let o = out.to_str().unwrap();
    let small = [
        "--grid",
        "3",
        "--omega-points",
        "5",
        "--max-iters",
        "2",
        "--method",
        "hb-3",
    ];
    let fit = json_of(&ok(&["fit", s, "--json"]));
    let (a1, a2) = (
        fit["seventh"]["a1"].as_f64().unwrap(),
        fit["seventh"]["a2"].as_f64().unwrap(),
    );
    // The wall-sided barge stiffens: its point lies outside the default map.
    let dflt = capsize::design::DesignOptions::default();
    assert!(
        a1 > dflt.map.a1_range.1 && a2 > dflt.map.a2_range.1,
        "({a1}, {a2})"
    );
    let mut args = vec!["design", "--out", o, "--ship", s, "--json", "--quiet"];
    args.extend(small);
    let d = json_of(&ok(&args));
    assert_eq!(d, file_json(&out.join("design.json")));
    assert_eq!(d["ship"]["a1"].as_f64().unwrap(), a1);
    assert_eq!(d["ship"]["a2"].as_f64().unwrap(), a2);
    let range = |k: &str| {
        let r = d["map"]["options"][k].as_array().unwrap();
        (r[0].as_f64().unwrap(), r[1].as_f64().unwrap())
    };
    let ((l1, h1), (l2, h2)) = (range("a1_range"), range("a2_range"));
    assert!(l1 < a1 && a1 < h1 && l2 < a2 && a2 < h2, "{d}");
    // The lower bounds, which held the ship, stay the defaults'.
    assert_eq!((l1, l2), (dflt.map.a1_range.0, dflt.map.a2_range.0));
    // Every map is drawn; the report has the ship's section.
    for c in ["melnikov_min", "melnikov_area", "wedge_min", "wedge_area"] {
        let png = std::fs::read(out.join(format!("{c}.png"))).unwrap();
        assert!(png.starts_with(b"\x89PNG"), "{c}.png");
    }
    let md = std::fs::read_to_string(out.join("design.md")).unwrap();
    assert!(md.contains("## The ship on the maps"), "{md}");
    // CSV: the written map, a row per design, the map's leading columns.
    let mut args = vec!["design", "--out", o, "--ship", s, "--csv"];
    args.extend(small);
    let csv = ok(&args);
    assert_eq!(
        csv,
        std::fs::read_to_string(out.join("design_map.csv")).unwrap()
    );
    let lines: Vec<&str> = csv.lines().collect();
    assert!(lines[0].starts_with("a1,a2,admissible,"), "{}", lines[0]);
    assert_eq!(lines.len(), 1 + 9);
    // The default table names the ship.
    let mut args = vec!["design", "--out", o, "--ship", s];
    args.extend(small);
    assert!(ok(&args).contains("ship: Barge at KG 4"));
    refused(&["design", "--out", o, "--condition", "x"], "--ship");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn booklet_prints_its_json_or_its_criteria_as_csv() {
    let dir = scratch("ship_frontends", "booklet");
    let example = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/wigley_booklet.toml"
    );
    let out = dir.join("b");
    let o = out.to_str().unwrap();
    let b = json_of(&ok(&["booklet", example, "--out", o, "--json"]));
    assert_eq!(b, file_json(&out.join("booklet.json")));
    // The pages do not depend on the limiting KG curve: the CSV run skips it.
    let text = std::fs::read_to_string(example).unwrap();
    assert!(text.contains("[booklet]\n"));
    let quick = dir.join("quick.toml");
    std::fs::write(
        &quick,
        text.replace("[booklet]\n", "[booklet]\nlimiting_kg = false\n"),
    )
    .unwrap();
    let csv = ok(&[
        "booklet",
        quick.to_str().unwrap(),
        "--out",
        o,
        "--csv",
        "--quiet",
    ]);
    let lines: Vec<&str> = csv.lines().collect();
    let header: Vec<&str> = lines[0].split(',').collect();
    assert_eq!(&header[..3], ["condition", "condition_pass", "name"]);
    for col in ["required", "actual", "margin", "pass", "unit"] {
        assert!(header.contains(&col), "{}", lines[0]);
    }
    // One row per 2.2 criterion of each condition, in the booklet's order.
    let pages = b["pages"].as_array().unwrap();
    let n: usize = pages
        .iter()
        .map(|p| p["criteria"].as_array().map_or(1, Vec::len))
        .sum();
    assert_eq!(lines.len(), 1 + n);
    let first = pages[0]["condition"]["name"].as_str().unwrap();
    assert!(lines[1].starts_with(&format!("{first},")), "{}", lines[1]);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn conditions_export_as_csv_and_json_and_import_back() {
    let dir = scratch("ship_frontends", "conditions");
    let example = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/wigley_booklet.toml"
    );
    let text = std::fs::read_to_string(example).unwrap();
    let n = text.matches("[[conditions]]").count();
    let json = ok(&["conditions", example, "--json"]);
    let exported = json_of(&json);
    assert_eq!(exported["conditions"].as_array().unwrap().len(), n);
    let csv = ok(&["conditions", example, "--csv"]);
    assert!(csv.starts_with("condition,item,tank,mass_t,"), "{csv}");
    std::fs::write(dir.join("c.csv"), &csv).unwrap();
    std::fs::write(dir.join("c.json"), &json).unwrap();
    // The ship without its [[conditions]] (they come last), importing them.
    let head = &text[..text.find("[[conditions]]").unwrap()];
    let summed = ok(&["conditions", example]);
    assert_eq!(summed.lines().count(), 2 + n, "{summed}");
    for f in ["c.csv", "c.json"] {
        let ship = dir.join(format!("ship_{f}.toml"));
        std::fs::write(&ship, format!("conditions_files = [\"{f}\"]\n{head}")).unwrap();
        let s = ship.to_str().unwrap();
        assert_eq!(json_of(&ok(&["conditions", s, "--json"])), exported, "{f}");
        assert_eq!(ok(&["conditions", s, "--csv"]), csv, "{f}");
        // Summed over the lightship and tanks: the same Δ, G and FSM.
        assert_eq!(ok(&["conditions", s]), summed, "{f}");
    }
    let ship = dir.join("missing.toml");
    std::fs::write(&ship, format!("conditions_files = [\"none.csv\"]\n{head}")).unwrap();
    refused(&["conditions", ship.to_str().unwrap()], "none.csv");
    let _ = std::fs::remove_dir_all(&dir);
}
