//! `capsize booklet` never loses a condition: the example ship with a
//! transverse G in its lightship (the before-stop hook's case), with a
//! condition of negative GM and one with the deck edge under water, writes
//! every page and exits 0; the FAIL pages say why in words.

use crate::common::run;

fn example() -> String {
    std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/wigley_booklet.toml"
    ))
    .unwrap()
}

/// The example with the lightship's `tcg_m` (as the hook's sed does) and
/// extra conditions.
fn ship(tcg: f64, extra: &str) -> String {
    let text = example().replace("lcg_m = -2.0\n", &format!("lcg_m = -2.0\ntcg_m = {tcg}\n"));
    assert!(text.contains("tcg_m"));
    format!("{text}\n{extra}")
}

const LOLL: &str = r#"
[[conditions]]
name = "Deck cargo high"
items = [{ name = "deck cargo", mass_t = 80.0, x_m = 0.0, z_m = 10.0 }]
"#;

const AWASH: &str = r#"
[[conditions]]
name = "Stern awash"
items = [{ name = "aft block", mass_t = 600.0, x_m = -42.0, z_m = 4.0 }]
"#;

#[test]
fn a_transverse_g_a_negative_gm_and_a_deck_under_water_all_get_their_pages() {
    let dir = std::env::temp_dir().join(format!("cli_booklet_conditions_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("x.toml");
    std::fs::write(&file, ship(0.05, &format!("{LOLL}{AWASH}"))).unwrap();
    let out = dir.join("d");
    let o = run(&[
        "booklet",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    let text = String::from_utf8_lossy(&o.stdout);
    assert_eq!(o.status.code(), Some(0), "{err}");
    // Six conditions, one summary line each with its verdict.
    let verdicts: Vec<&str> = text
        .lines()
        .filter(|l| l.ends_with("PASS") || l.ends_with("FAIL"))
        .collect();
    assert_eq!(verdicts.len(), 6, "{text}");
    let md = std::fs::read_to_string(out.join("booklet.md")).unwrap();
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("booklet.json")).unwrap()).unwrap();
    let pages = json["pages"].as_array().unwrap();
    assert_eq!(pages.len(), 6);
    // The lightship's TCG lists every condition to port, judged from there.
    for p in pages {
        let name = p["condition"]["name"].as_str().unwrap();
        assert!(md.contains(&format!(". {name}: ")), "{name}");
        assert!(p["list_deg"].as_f64().unwrap() > 0.0, "{name}");
    }
    assert!(md.contains("List (G off the centreline)"));
    assert!(md.contains("the wind is taken from either side"));
    // Negative GM: the angle of loll, 2.3 not assessed, in words.
    let loll = &pages[4];
    assert_eq!(loll["pass"], false);
    assert!(loll["gm_m"].as_f64().unwrap() < 0.0);
    assert!(loll["angle_of_loll_deg"].as_f64().unwrap() > 0.0);
    let why = loll["failures"].to_string();
    assert!(
        why.contains("lolls to") && why.contains("not assessed"),
        "{why}"
    );
    // The stern under water: the negative freeboard, in words.
    let awash = &pages[5];
    assert_eq!(awash["pass"], false);
    let fb = awash["freeboard_m"].as_f64().unwrap();
    assert!(fb < 0.0, "{fb}");
    let why = awash["failures"].to_string();
    assert!(why.contains(&format!("{fb:.4} m")), "{why}");
    assert!(md.contains("Why it fails"));
    for k in 1..=6 {
        assert!(out.join(format!("gz_{k}.png")).exists(), "gz_{k}.png");
    }
}
