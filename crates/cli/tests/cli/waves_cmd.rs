//! `capsize waves SHIP.toml --out DIR`: every file written, the CSV at full
//! precision agreeing with the JSON, and bad input refused in one line with
//! exit code 1.

use crate::common::{run, stderr};
use std::path::PathBuf;

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("capsize-waves-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A small Wigley ship (the demo's hull, coarser).
fn ship_file(dir: &std::path::Path) -> PathBuf {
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
"#,
    )
    .unwrap();
    p
}

const SMALL: [&str; 16] = [
    "--speeds",
    "0,10",
    "--headings",
    "180",
    "--heel-step",
    "5",
    "--max-heel",
    "80",
    "--crests",
    "8",
    "--chart-heights",
    "2",
    "--chart-periods",
    "5",
    "--transient-periods",
    "40",
];

#[test]
fn every_file_is_written_and_the_csv_is_the_json() {
    let dir = scratch("files");
    let ship = ship_file(&dir);
    let out = dir.join("out");
    let mut args = vec![
        "waves",
        ship.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend(SMALL);
    args.extend(["--amplitude-heights", "1"]);
    let o = run(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    for f in [
        "waves.json",
        "waves.csv",
        "waves.md",
        "waves_passage.csv",
        "waves_amplitude.csv",
        "gz_waves.png",
        "gm_passage.png",
        "gz_surface.png",
        "ince_strutt_180deg.png",
        "amplitude.png",
    ] {
        let m = std::fs::metadata(out.join(f)).unwrap_or_else(|e| panic!("{f}: {e}"));
        assert!(m.len() > 100, "{f} is {} bytes", m.len());
    }
    let j: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("waves.json")).unwrap()).unwrap();
    let csv = std::fs::read_to_string(out.join("waves.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "heel_deg,gz_calm_m,gz_crest_m,gz_trough_m"
    );
    let heels = j["heel_deg"].as_array().unwrap();
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), heels.len());
    for (k, name) in ["calm", "crest", "trough"].iter().enumerate() {
        let c = &j["curves"][k];
        assert_eq!(c["name"], *name);
        for (i, r) in rows.iter().enumerate() {
            assert_eq!(r[k + 1].to_bits(), c["gz_m"][i].as_f64().unwrap().to_bits());
        }
    }
    let md = std::fs::read_to_string(out.join("waves.md")).unwrap();
    assert!(md.contains("GM_T varies from"), "{md}");
    assert!(md.contains("frozen"), "{md}");
}

#[test]
fn bad_input_is_one_line_and_exit_1() {
    let dir = scratch("bad");
    let ship = ship_file(&dir);
    let s = ship.to_str().unwrap();
    for (flag, value) in [
        ("--wavelength", "0"),
        ("--wavelength", "-10"),
        ("--steepness", "-0.01"),
        ("--steepness", "0.2"),
        ("--headings", "360"),
        ("--heading", "-5"),
        ("--speeds", "-1"),
    ] {
        let out = dir.join("never");
        let o = run(&["waves", s, "--out", out.to_str().unwrap(), flag, value]);
        assert_eq!(o.status.code(), Some(1), "{flag} {value}");
        let e = stderr(&o);
        assert_eq!(e.trim_end().lines().count(), 1, "{flag} {value}: {e}");
        assert!(e.starts_with("capsize: error: "), "{e}");
        assert!(!out.exists(), "{flag} {value} wrote files");
    }
}

/// `[waves]` in the ship file is the request the flags make, and a flag
/// overrides the file: the same waves.json, byte for byte, from the flags
/// alone and from a file holding some values (one of them, `crests`,
/// different and overridden by `--crests`).
#[test]
fn the_ship_files_waves_table_is_the_flags() {
    let dir = scratch("table");
    let plain = ship_file(&dir);
    let mut text = std::fs::read_to_string(&plain).unwrap();
    text.push_str(
        "[waves]\nspeeds_kn = [0.0, 10.0]\nheadings_deg = [180.0]\nheel_step_deg = 5.0\n\
         max_heel_deg = 80.0\ncrests = 4\nchart_heights = 2\nchart_periods = 5\n\
         transient_periods = 40\namplitude_heights = 1\n",
    );
    let tabled = dir.join("tabled.toml");
    std::fs::write(&tabled, text).unwrap();
    let (a, b) = (dir.join("flags"), dir.join("file"));
    let mut args = vec![
        "waves",
        plain.to_str().unwrap(),
        "--out",
        a.to_str().unwrap(),
    ];
    args.extend(SMALL);
    args.extend(["--amplitude-heights", "1"]);
    let o = run(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = run(&[
        "waves",
        tabled.to_str().unwrap(),
        "--out",
        b.to_str().unwrap(),
        "--crests",
        "8",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (ja, jb) = (
        std::fs::read(a.join("waves.json")).unwrap(),
        std::fs::read(b.join("waves.json")).unwrap(),
    );
    assert!(
        ja == jb,
        "waves.json differs between the flags and the file"
    );
    let j: serde_json::Value = serde_json::from_slice(&jb).unwrap();
    assert_eq!(j["request"]["crests"], 8, "the flag overrides the file");
    assert_eq!(j["request"]["transient_periods"], 40);
    // An unknown key of the table is refused with its name.
    let bad = dir.join("bad.toml");
    let mut t = std::fs::read_to_string(&plain).unwrap();
    t.push_str("[waves]\ncrest_count = 8\n");
    std::fs::write(&bad, t).unwrap();
    let o = run(&[
        "waves",
        bad.to_str().unwrap(),
        "--out",
        dir.join("x").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("crest_count"), "{}", stderr(&o));
}
