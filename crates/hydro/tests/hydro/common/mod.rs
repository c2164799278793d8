//! Fixtures shared by hydro's integration tests: the box barge and the
//! Wigley hull as checked hulls, a relative difference, and a scratch file.
#![allow(dead_code)]

use capsize_hydro::{Hull, builtin};
use std::path::PathBuf;

/// A closed box barge l × b × d, keel on z = 0, centred on x = y = 0,
/// `n` = [nx, ny, nz] faces a side.
pub fn box_hull(l: f64, b: f64, d: f64, n: [usize; 3]) -> Hull {
    Hull::from_mesh(builtin::box_hull(l, b, d, n).unwrap()).unwrap()
}

/// The Wigley hull L 100, B 10, T 6, D 9 at resolution [nx, nz_below, nz_above].
pub fn wigley(n: [usize; 3]) -> Hull {
    Hull::from_mesh(builtin::wigley(100.0, 10.0, 6.0, 9.0, n[0], n[1], n[2]).unwrap()).unwrap()
}

/// |a − b| / |b|.
pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

/// A path `name` in a scratch folder of this test process.
pub fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("capsize-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}
