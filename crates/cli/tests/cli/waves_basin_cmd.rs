//! `capsize waves SHIP.toml --basin`: the JSON is the library's result bit
//! for bit, the CSV is the JSON's grid, every file is written, the report
//! says the encounter period, H, the speed and the safe fraction, and bad
//! input is refused in one line with exit code 1.

use crate::common::{run, stderr};
use std::path::{Path, PathBuf};

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("capsize-pbasin-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A small Wigley ship (the demo's hull, coarser) with `[waves]` settings.
fn ship_file(dir: &Path) -> PathBuf {
    let p = dir.join("ship.toml");
    std::fs::write(
        &p,
        r#"name = "small Wigley"
[hull]
source = "wigley:L=100,B=10,T=6.25,D=8,nx=40,nz_below=10,nz_above=4"
[loading]
volume_m3 = 2776.741017366469
kg_m = 4.9
[roll]
inertia = { kind = "gyradius", kxx_m = 4.0, added_fraction = 0.15 }
damping = { kind = "zeta", zeta = 0.05 }
[waves]
crests = 8
heel_step_deg = 5.0
[waves.basin]
nx = 31
nv = 25
cycles = 6
"#,
    )
    .unwrap();
    p
}

const ARGS: [&str; 8] = [
    "--basin",
    "--height",
    "5",
    "--speed",
    "4",
    "--wavelength",
    "100",
    "--crest-phase",
];

#[test]
fn the_json_is_the_librarys_and_the_csv_its_grid() {
    let dir = scratch("files");
    let ship = ship_file(&dir);
    let out = dir.join("out");
    let mut args = vec![
        "waves",
        ship.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend(ARGS);
    args.push("30");
    let o = run(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    for f in [
        "param_basin.json",
        "param_basin.csv",
        "param_basin.md",
        "param_basin.png",
    ] {
        let m = std::fs::metadata(out.join(f)).unwrap_or_else(|_| panic!("{f} missing"));
        assert!(m.len() > 100, "{f} is nearly empty");
    }
    let text = std::fs::read_to_string(out.join("param_basin.json")).unwrap();
    let cli: serde_json::Value = serde_json::from_str(&text).unwrap();

    // The library, with the same file's requests and the flags put over them.
    let file = capsize::ShipFile::read(&ship).unwrap();
    let s = file.ship(&dir).unwrap();
    let mut waves = file.waves.clone().unwrap();
    waves.wavelength_m = Some(100.0);
    let mut b = waves.basin.clone().unwrap();
    b.height_m = Some(5.0);
    b.speed_kn = 4.0;
    b.crest_phase_deg = 30.0;
    let r = capsize::in_wave::basin::parametric_basin(
        &s,
        &waves,
        &b,
        capsize::roll::basin::Monitor::none(),
    )
    .unwrap();
    let lib = serde_json::to_value(&r).unwrap();
    assert_eq!(cli, lib, "the CLI's JSON is the library's, bit for bit");
    assert_eq!(r.roll_deg.len(), 31);
    assert_eq!(r.roll_rate_deg_s.len(), 25);

    // The CSV: one row per cell at full precision, as the JSON.
    let csv = std::fs::read_to_string(out.join("param_basin.csv")).unwrap();
    let rows: Vec<Vec<f64>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 31 * 25);
    for (k, row) in rows.iter().enumerate() {
        assert_eq!(row[0], r.roll_deg[k % 31]);
        assert_eq!(row[1], r.roll_rate_deg_s[k / 31]);
        assert_eq!(row[2], f64::from(r.basin.basin.classes[k]));
        assert_eq!(row[3], f64::from(r.basin.basin.capsize_cycle[k]));
        assert_eq!(row[4], f64::from(r.basin.upright[k]));
    }
    // The report says T_e, H, the speed and the safe fraction in words.
    let md = std::fs::read_to_string(out.join("param_basin.md")).unwrap();
    for want in [
        format!("T_e = {:.3} s", r.encounter_period_s),
        format!("H = {:.4} m", r.height_m),
        "Ship speed 4 kn".to_string(),
        format!("{:.1}% of them stay safe", 100.0 * r.safe_fraction),
    ] {
        assert!(md.contains(&want), "{want} missing from:\n{md}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_input_is_one_line_and_exit_1() {
    let dir = scratch("bad");
    let ship = ship_file(&dir);
    let out = dir.join("out");
    let base = [
        "waves",
        ship.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    let cases: [(&[&str], &str); 7] = [
        (&["--basin", "--height", "-1"], "height"),
        (&["--basin", "--wavelength", "0"], "lambda"),
        (&["--basin", "--wavelength", "-3"], "lambda"),
        (
            &["--basin", "--height", "30", "--wavelength", "100"],
            "breaks",
        ),
        (&["--basin", "--speed", "-2"], "speed"),
        (&["--basin", "--cycles", "0"], "cycles"),
        (&["--basin", "--roll", "1,2,3"], "--roll"),
    ];
    for (extra, want) in cases {
        let mut args = base.to_vec();
        args.extend_from_slice(extra);
        let o = run(&args);
        assert_eq!(o.status.code(), Some(1), "{extra:?}: {}", stderr(&o));
        let e = stderr(&o);
        assert_eq!(e.lines().count(), 1, "{extra:?}: one line, got {e}");
        assert!(e.starts_with("capsize: error: "), "{e}");
        assert!(e.contains(want), "{extra:?}: {e}");
    }
    // A basin option without --basin is a usage error.
    let mut args = base.to_vec();
    args.extend(["--speed", "3"]);
    let o = run(&args);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert_eq!(stderr(&o).lines().count(), 1);
    std::fs::remove_dir_all(&dir).ok();
}
