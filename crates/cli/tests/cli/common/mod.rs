//! Fixtures shared by the CLI's integration tests: running the binary, its
//! output as text, and a wall-sided GZ table.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The `capsize` binary under test.
pub const BIN: &str = env!("CARGO_BIN_EXE_capsize");

/// Runs `capsize ARGS` in the temporary folder.
pub fn run(args: &[&str]) -> Output {
    Command::new(BIN)
        .args(args)
        .current_dir(std::env::temp_dir())
        .output()
        .expect("run capsize")
}

/// The standard output as text.
pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// The standard error as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Writes a `heel_deg,gz_m` table of a wall-sided box to `path`:
/// GZ = sin φ (GM + BM/2·tan² φ), every 5° from 0° to `last_deg`, then a
/// made-up tail past the deck edge (0.1 m at 40°, 0 at 45°, −0.1 m at 50°)
/// so that GZ vanishes at φ_v = 45°.
pub fn wall_sided_gz_table(path: &Path, gm: f64, bm: f64, last_deg: u32) {
    let mut s = String::from("heel_deg,gz_m\n");
    for deg in (0..=last_deg).step_by(5) {
        let p = f64::from(deg).to_radians();
        s.push_str(&format!(
            "{deg},{}\n",
            p.sin() * (gm + 0.5 * bm * p.tan().powi(2))
        ));
    }
    s.push_str("40,0.1\n45,0\n50,-0.1\n");
    std::fs::write(path, s).unwrap();
}

/// An empty scratch folder `cli_AREA_TAG_PID` in the temporary folder,
/// for one test (AREA names the test file, TAG the test).
pub fn scratch(area: &str, tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("cli_{area}_{tag}_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs `capsize ARGS`, asserts it exits 0, and returns its standard
/// output.
pub fn ok(args: &[&str]) -> String {
    let o = run(args);
    assert_eq!(o.status.code(), Some(0), "{args:?}: {}", stderr(&o));
    stdout(&o)
}
