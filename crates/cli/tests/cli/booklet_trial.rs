//! `capsize booklet` on the trial-size ship (`examples/trial/ship.toml`,
//! coarse): every condition has its page and verdict line, PASS and FAIL
//! both, the FAIL pages say why in words, and the GZ table carries the
//! freeboard at every heel (negative past the deck edge's immersion), and
//! the second-generation page of every condition is in the booklet.

use crate::common::run;

#[test]
fn the_trial_ship_booklet_has_every_page_pass_and_fail() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/trial/ship.toml"
    ))
    .unwrap();
    let full = r#"source = "trial:L=120,B=20,D=12,R=2""#;
    assert!(
        text.contains(full) && text.contains("limiting_kg = true") && text.contains("[sgisc]\n")
    );
    let text = text
        .replace(
            full,
            r#"source = "trial:L=120,B=20,D=12,R=2,nx=30,n_bottom=3,n_bilge=6,n_side=5""#,
        )
        .replace("heel_step_deg = 1.0", "heel_step_deg = 2.0")
        .replace("limiting_kg = true", "limiting_kg = false")
        // Dead ship's direct assessment at test size (its own tests check it).
        .replace(
            "[sgisc]\n",
            "[sgisc]\ndirect_dead_ship = { cells = 2, hours = 50.0 }\n",
        );
    let dir = std::env::temp_dir().join(format!("cli_booklet_trial_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("trial.toml");
    std::fs::write(&file, text).unwrap();
    let out = dir.join("b");
    let o = run(&[
        "booklet",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let verdicts: Vec<&str> = stdout
        .lines()
        .filter(|l| l.ends_with("PASS") || l.ends_with("FAIL"))
        .collect();
    assert_eq!(verdicts.len(), 4, "{stdout}");
    assert!(verdicts.iter().any(|l| l.ends_with("PASS")));
    assert!(verdicts.iter().any(|l| l.ends_with("FAIL")));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("booklet.json")).unwrap()).unwrap();
    let md = std::fs::read_to_string(out.join("booklet.md")).unwrap();
    // The second-generation criteria of every condition, in the JSON and
    // the markdown, five modes at two levels each.
    let sgisc = json["sgisc"]["conditions"].as_array().unwrap();
    assert_eq!(sgisc.len(), 4);
    assert!(md.contains("## Second-generation intact stability criteria"));
    for c in sgisc {
        match c["page"].as_object() {
            Some(page) => assert_eq!(page["modes"].as_array().unwrap().len(), 5),
            None => assert!(c["error"].is_string()),
        }
    }
    for p in json["pages"].as_array().unwrap() {
        let name = p["condition"]["name"].as_str().unwrap();
        assert!(md.contains(&format!(". {name}: ")), "{name}");
        if p["pass"] == false {
            let why = p["failures"].as_array().unwrap();
            assert!(!why.is_empty(), "{name}");
        }
        // The second-generation page of the condition.
        assert!(md.contains(&format!("### {name}: ")), "{name}");
        let fb = p["gz"]["freeboard_m"].as_array().unwrap();
        assert_eq!(fb.len(), p["gz"]["heels_deg"].as_array().unwrap().len());
    }
    let why = json["pages"].to_string();
    assert!(why.contains("lolls to"), "the slack double bottom's loll");
    assert!(why.contains("the deck edge is under water at equilibrium"));
    assert!(md.contains("| freeboard (m) |"));
}
