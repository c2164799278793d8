//! The second-generation criteria's framework: the particulars of a box
//! barge against closed form, the default scatter table, the `[sgisc]`
//! checks, and a mode that cannot be judged reported as not assessed.

use capsize::ShipFile;
use capsize::sgisc::{self, Context, FailureMode, Level, Verdict};
use std::path::Path;

/// The box barge at KG 6 m.
fn boxed() -> String {
    crate::common::barge(6.0, "")
}

#[test]
fn box_barge_particulars_are_the_closed_form() {
    let file = ShipFile::parse(&boxed(), Path::new("box.toml")).unwrap();
    let ctx = Context::new(&file, Path::new("."), None).unwrap();
    let p = &ctx.particulars;
    // d = ∇/(L·B) = 4 m; KB = 2; BM = B²/(12 d) = 400/48; GM = KB + BM − KG.
    let d = 8000.0 / 2000.0;
    assert!((p.draught_m - d).abs() < 1e-9, "{}", p.draught_m);
    assert!((p.length_m - 100.0).abs() < 1e-9);
    assert!((p.breadth_m - 20.0).abs() < 1e-9);
    assert!((p.depth_m - 10.0).abs() < 1e-9);
    assert!((p.c_b - 1.0).abs() < 1e-9 && (p.c_m - 1.0).abs() < 1e-9);
    let gm = d / 2.0 + 400.0 / (12.0 * d) - 6.0;
    assert!((p.gm_m - gm).abs() < 1e-9, "{} vs {gm}", p.gm_m);
    assert!((p.og_m - (d - 6.0)).abs() < 1e-9);
    assert!((p.waterplane_area_m2 - 2000.0).abs() < 1e-6);
    assert_eq!(p.froude_number, None);
    assert_eq!(ctx.scatter.total, 100_000.0);
    assert!(ctx.scatter.caveat.is_some());
}

#[test]
fn service_speed_gives_the_froude_number_and_bad_inputs_are_errors() {
    let text = format!("{}\n[sgisc]\nservice_speed_kn = 20.0\n", boxed());
    let file = ShipFile::parse(&text, Path::new("box.toml")).unwrap();
    let ctx = Context::new(&file, Path::new("."), None).unwrap();
    let v = 20.0 * 1852.0 / 3600.0;
    let fn_ = ctx.particulars.froude_number.unwrap();
    assert!((fn_ - v / (9.80665f64 * 100.0).sqrt()).abs() < 1e-12);
    for bad in [
        "service_speed_kn = -1.0",
        "[bilge_keels]\nlength_m = 10.0\nbreadth_m = -0.4",
        "length_m = 0.0",
        "resistance = [[2.0, 10.0], [1.0, 20.0]]",
        "resistance = [[1.0, -10.0]]",
        "propeller = { diameter_m = 4.0, kt = [], thrust_deduction = 0.2, wake_fraction = 0.2 }",
        "propeller = { diameter_m = 4.0, kt = [0.3], thrust_deduction = 1.2, wake_fraction = 0.2 }",
        "scatter = \"no/such/table.csv\"",
    ] {
        let text = if bad.starts_with('[') {
            format!("{}\n{bad}\n", boxed())
        } else {
            format!("{}\n[sgisc]\n{bad}\n", boxed())
        };
        let file = ShipFile::parse(&text, Path::new("box.toml")).unwrap();
        let e = Context::new(&file, Path::new("."), None).unwrap_err();
        assert!(!e.to_string().is_empty(), "{bad}");
    }
}

#[test]
fn every_mode_is_reported_and_none_passes_for_want_of_an_input() {
    let file = ShipFile::parse(&boxed(), Path::new("box.toml")).unwrap();
    let ctx = Context::new(&file, Path::new("."), None).unwrap();
    let page = sgisc::assess(&ctx).unwrap();
    let modes: Vec<FailureMode> = page.modes.iter().map(|m| m.mode).collect();
    assert_eq!(modes, FailureMode::ALL);
    for m in &page.modes {
        for l in [&m.level1, &m.level2] {
            if l.verdict == Verdict::NotAssessed {
                assert!(l.reason.is_some(), "{:?} {:?}", m.mode, l.level);
                assert!(l.index.is_none() && l.margin.is_none());
            }
        }
        if m.level1.verdict == Verdict::Pass {
            assert_eq!(m.deciding(), Some(Level::One));
        }
    }
    let json = serde_json::to_string(&page).unwrap();
    assert!(json.contains("\"dead_ship\""));
}

#[test]
fn the_trial_ship_has_every_input_and_its_particulars_are_plausible() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/trial/ship.toml");
    let file = ShipFile::read(&path).unwrap();
    let base = path.parent().unwrap();
    let ctx = Context::new(&file, base, Some("Full load departure")).unwrap();
    let p = &ctx.particulars;
    assert_eq!(p.length_m, 118.0);
    assert!(
        p.breadth_m > 19.9 && p.breadth_m <= 20.0 + 1e-9,
        "{}",
        p.breadth_m
    );
    assert!(
        p.c_b > 0.6 && p.c_b < 0.9 && p.c_m > 0.95 && p.c_m < 1.0,
        "{p:?}"
    );
    // T_φ = 2π·k/√(g·GM) with k² = k_xx²·(1 + added fraction).
    let k = 8.0 * 1.15f64.sqrt();
    let t = std::f64::consts::TAU * k / (9.80665 * p.gm_m).sqrt();
    assert!((p.roll_period_s.unwrap() - t).abs() < 1e-9 * t, "{p:?}");
    assert!(file.bilge_keels.is_some() && !ctx.inputs.resistance.is_empty());
}
