//! Summaries that say what they found: a curve with no positive stability
//! says so instead of a GZ_max of 0; an inverted equilibrium prints no
//! half-empty draught; G below the keel is refused; the free-trim GM0 is
//! the upright GM_T, not the sampled slope.

use crate::common::run;

/// A 40 × 10 × 10 m box; volume 2000 m³ floats it at 5 m (KB 2.5, BM 5/3).
const BOX: &str = "box:L=40,B=10,D=10";

fn ok(args: &[&str]) -> String {
    let o = run(args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{args:?}: {err}");
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn json(args: &[&str]) -> serde_json::Value {
    serde_json::from_str(&ok(args)).expect("one JSON document")
}

/// GM0 = KB + B²/(12T) − KG = 2.5 + 100/60 − 56.1667 = −52 m on a
/// 100 × 10 × 10 box at T = 5 m: GZ ≤ 0 from 0° to 180°. The summary says
/// so in words in the table and in the JSON, and names no GZ_max.
#[test]
fn no_positive_stability_is_said_in_words() {
    let load = [
        "gz",
        "box:L=100,B=10,D=10",
        "--volume",
        "5000",
        "--kg",
        "56.1667",
        "--heels",
        "0:180:5",
    ];
    let text = ok(&load);
    assert!(text.contains("no positive stability"), "{text}");
    assert!(!text.contains("GZ_max"), "{text}");
    let mut with_json = load.to_vec();
    with_json.push("--json");
    let j = json(&with_json);
    // The property the words claim, read from the points themselves.
    let gz: Vec<f64> = j["points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["gz_m"].as_f64().unwrap())
        .collect();
    assert!(gz.iter().all(|&g| g <= 1e-9), "{gz:?}");
    let s = &j["summary"];
    assert_eq!(s["positive_stability"], false, "{s}");
    assert!(
        s["note"]
            .as_str()
            .unwrap()
            .contains("no positive stability"),
        "{s}"
    );
    // A stable loading of the same box has positive stability and no note.
    let j = json(&[
        "gz",
        "box:L=100,B=10,D=10",
        "--volume",
        "5000",
        "--kg",
        "3",
        "--heels",
        "0:180:5",
        "--json",
    ]);
    assert_eq!(j["summary"]["positive_stability"], true);
    assert!(j["summary"]["note"].is_null());
}

/// A 10 m cube half full with G at 9.5 m floats inverted: the water stands
/// at z = 5 m on the ship's z axis by symmetry, which is not a draught;
/// nothing is printed as "- m".
#[test]
fn inverted_equilibrium_prints_no_half_empty_draught() {
    let text = ok(&[
        "equilibrium",
        "box:L=10,B=10,D=10",
        "--volume",
        "500",
        "--kg",
        "9.5",
    ]);
    let first = text.lines().next().unwrap();
    assert!(first.contains("heel 180.00000"), "{text}");
    assert!(first.contains("water at z = 5.0000"), "{text}");
    assert!(first.contains("inverted"), "{text}");
    assert!(!text.contains("- m"), "{text}");
    assert!(!text.contains("draft T0            -"), "{text}");
    // Upright, the draught is the draught: V/(L·B) = 5 m.
    let text = ok(&["equilibrium", BOX, "--volume", "2000", "--kg", "3"]);
    assert!(text.starts_with("draft T0 5.00000 m"), "{text}");
}

/// KG is measured from z = 0, the built-in box's keel: G below it is
/// refused (CLI exit 1, one line naming the keel); G on the keel is not.
#[test]
fn g_below_the_keel_is_refused() {
    for cmd in ["gz", "equilibrium"] {
        let o = run(&[cmd, BOX, "--volume", "2000", "--kg", "-6"]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{cmd}: {err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains("below the keel"), "{err}");
        assert!(err.contains("6 m below"), "{err}");
    }
    ok(&[
        "gz", BOX, "--volume", "2000", "--kg", "0", "--heels", "0:30:10",
    ]);
}

/// The free-trim summary's GM0 is GM_T of the upright waterplane,
/// KB + B²/(12T) − KG = 2.5 + 100/60 − 4, exactly, at 5° steps; the
/// sampled curve's slope at 0 differs (GZ = sinφ·(GM + BM/2·tan²φ)).
#[test]
fn free_trim_gm0_is_the_upright_gm() {
    let exact = 2.5 + 100.0 / 60.0 - 4.0;
    for axis in ["x", "z"] {
        let j = json(&[
            "gz", BOX, "--volume", "2000", "--kg", "4", "--heels", "0:60:5", "--axis", axis,
            "--json",
        ]);
        let gm0 = j["summary"]["gm0_m"].as_f64().unwrap();
        assert!((gm0 - exact).abs() < 1e-9, "{axis}: {gm0} vs {exact}");
        // The one-sided sampled slope GZ(5°)/5° is not GM0 here.
        let gz5 = j["points"][1]["gz_m"].as_f64().unwrap();
        let slope = gz5 / 5f64.to_radians();
        assert!((slope - exact).abs() > 1e-4, "{slope} vs {exact}");
    }
}
