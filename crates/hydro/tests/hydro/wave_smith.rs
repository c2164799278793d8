//! The Smith correction: a box barge's effective volume and KB on the crest
//! and in the trough against the closed-form section integrals of the
//! corrected pressure, the limit H → 0, and a smaller GM variation over a
//! wave passage than without it.

use crate::common::{box_hull, rel};
use capsize_hydro::math::Vec3;
use capsize_hydro::wave::{RegularWave, WaveOptions};
use capsize_hydro::{Axis, Hull, Loading, Orientation, Waterplane, builtin};

const L: f64 = 40.0;
const B: f64 = 10.0;
const D: f64 = 10.0;
const T0: f64 = 4.0;

fn smith() -> WaveOptions {
    WaveOptions {
        smith: true,
        ..Default::default()
    }
}

/// A section of the upright box at x, draught T (m) at the mean level, the
/// local elevation η: the pressure P = d − η·(1 − e^{−kd}) at the depth d
/// below the local surface acts on the bottom only (the walls are
/// vertical), at d = T + η, so the section's effective area is
/// B·(T + η·e^{−k(T+η)}): the box under the Smith-reduced wave. Its height
/// moment B·∫₀^{T+η} z·(1 − kη·e^{−k(T+η−z)}) dz, integrated by hand:
/// B·((T + η)²/2 − η·(T + η) + η·(1 − e^{−k(T+η)})/k).
fn section(t: f64, eta: f64, k: f64) -> (f64, f64) {
    let h = t + eta;
    let e = (-k * h).exp();
    (
        B * (t + eta * e),
        B * (h * h / 2.0 - eta * h + eta * (1.0 - e) / k),
    )
}

/// (V, KB) of the box at mean draught T by composite Simpson over x with
/// the exact sinusoid.
fn box_closed_form(wave: &RegularWave, xc: f64, n: usize) -> (f64, f64) {
    let k = wave.wavenumber();
    let h = L / n as f64;
    let (mut v, mut m) = (0.0, 0.0);
    for i in 0..=n {
        let x = -L / 2.0 + i as f64 * h;
        let w = if i == 0 || i == n {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        };
        // A following sea (β = 0): s = x.
        let (a, mz) = section(T0, wave.elevation(x, xc), k);
        v += w * a;
        m += w * mz;
    }
    (v * h / 3.0, m / v)
}

#[test]
fn box_volume_and_kb_under_the_smith_reduced_wave() {
    let hull = box_hull(L, B, D, [4, 3, 3]);
    let wave = RegularWave::new(L, L / 20.0, 0.0).unwrap();
    let mean = Waterplane::from_draft_heel_trim(T0, 0.0, 0.0).unwrap();
    for xc in [0.0, L / 2.0, 7.0] {
        let s = hull.submerged_in_wave(&mean, &wave, xc, &smith()).unwrap();
        let (v, kb) = box_closed_form(&wave, xc, 20_000);
        assert!(rel(s.volume, v) < 2e-6, "x_c {xc}: V {} vs {v}", s.volume);
        assert!(rel(s.cob.z, kb) < 2e-6, "x_c {xc}: KB {} vs {kb}", s.cob.z);
        // Symmetric across: no transverse shift.
        assert!(s.cob.y.abs() < 1e-9);
        // Without Smith the volume is L·B·T0 (∫cos = 0): the correction is
        // a clear loss (the reduced crest over the whole wavelength).
        let plain = hull
            .submerged_in_wave(&mean, &wave, xc, &WaveOptions::default())
            .unwrap();
        assert!(rel(plain.volume, L * B * T0) < 1e-12);
        assert!(s.volume < plain.volume * (1.0 - 1e-3), "{}", s.volume);
    }
    // The corrected centre along the box follows the crest: with the crest
    // a quarter wavelength forward the bow sections are the deeper ones
    // (even reduced, the crest adds), so B moves forward of amidships, by
    // the closed form's first moment.
    let k = wave.wavenumber();
    let xc = L / 4.0;
    let s = hull.submerged_in_wave(&mean, &wave, xc, &smith()).unwrap();
    let n = 20_000;
    let h = L / n as f64;
    let (mut v, mut mx) = (0.0, 0.0);
    for i in 0..=n {
        let x = -L / 2.0 + i as f64 * h;
        let w = [1.0, 4.0, 2.0][if i == 0 || i == n { 0 } else { 2 - i % 2 }];
        let (a, _) = section(T0, wave.elevation(x, xc), k);
        v += w * a;
        mx += w * a * x;
    }
    let xb = mx / v;
    assert!(xb > 0.1, "{xb}");
    assert!((s.cob.x - xb).abs() < 1e-5, "{} vs {xb}", s.cob.x);
}

#[test]
fn small_waves_tend_to_calm_water() {
    let hull = box_hull(L, B, D, [4, 3, 3]);
    let mean = Waterplane::from_draft_heel_trim(T0, 10.0, 0.5).unwrap();
    let calm = hull.submerged(&mean);
    let zero = RegularWave::new(L, 0.0, 30.0).unwrap();
    let z = hull.submerged_in_wave(&mean, &zero, 3.0, &smith()).unwrap();
    assert_eq!(z.volume.to_bits(), calm.volume.to_bits());
    assert_eq!(z.cob, calm.cob);
    // The correction is first order in H: it shrinks with H, linearly.
    let dv = |h: f64| {
        let w = RegularWave::new(L, h, 30.0).unwrap();
        let s = hull.submerged_in_wave(&mean, &w, 3.0, &smith()).unwrap();
        let p = hull
            .submerged_in_wave(&mean, &w, 3.0, &WaveOptions::default())
            .unwrap();
        (
            (s.volume - p.volume) / calm.volume,
            (s.cob - calm.cob).norm(),
        )
    };
    let (a, ca) = dv(1e-2);
    let (b, cb) = dv(1e-3);
    assert!(a.abs() > 1e-7 && (a / b - 10.0).abs() < 0.1, "{a} {b}");
    assert!(cb < ca && cb < 1e-3, "{ca} {cb}");
}

/// GZ(2°)/sin 2°, the GM of the balanced curve itself, at 8 crest positions
/// over a passage: its range with Smith is smaller than without, though
/// not by much here. The corrected pressure vanishes on the true surface,
/// so the waterline (which sets most of the BM variation) is the wave's
/// own; only the effective density at the waterline, 1 − kη, and the
/// decayed pressure at depth differ (for this Wigley hull, λ = L,
/// H/λ = 1/20, the range falls by about 1.5% and the whole passage's GM by
/// about 0.017 m).
#[test]
fn smith_reduces_the_gm_variation() {
    let hull =
        Hull::from_mesh(builtin::wigley(100.0, 10.0, 6.25, 10.0, 40, 10, 6).unwrap()).unwrap();
    let load = Loading::from_volume(0.45 * hull.volume(), Vec3::new(0.0, 0.0, 4.5)).unwrap();
    let wave = RegularWave::new(100.0, 5.0, 180.0).unwrap();
    let o = Orientation {
        axis: Axis::Y,
        theta0: 0.0,
        psi: 0.0,
    };
    let crests: Vec<f64> = (0..8).map(|i| 12.5 * i as f64).collect();
    let range = |opts: &WaveOptions| {
        let s = hull
            .gz_surface(&load, &[0.0, 2.0], &crests, &o, &wave, opts)
            .unwrap();
        let gm: Vec<f64> = (0..8)
            .map(|i| s.gz(i, 1).unwrap() / 2f64.to_radians().sin())
            .collect();
        let (lo, hi) = gm
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &g| {
                (a.min(g), b.max(g))
            });
        (hi - lo, gm)
    };
    // Both at the same resolution, coarser than the default's 1e-6.
    let m = Some(240);
    let (plain, gp) = range(&WaveOptions {
        panels_per_wavelength: m,
        ..Default::default()
    });
    let (corrected, gs) = range(&WaveOptions {
        panels_per_wavelength: m,
        smith: true,
        ..Default::default()
    });
    eprintln!("GM range without Smith {plain} m {gp:?}, with {corrected} m {gs:?}");
    assert!(plain > 0.05, "{plain}");
    assert!(
        corrected < plain - 1e-3 && corrected > 0.5 * plain,
        "{corrected} vs {plain}"
    );
    // And each GM is lower: the decayed pressure at the keel under the
    // crest lifts B less.
    for (p, s) in gp.iter().zip(&gs) {
        assert!(s < p, "{s} {p}");
    }
    // GM_T under Smith is the curve's own slope at upright (central
    // difference over ±0.5°): GZ(2°)/sin 2° agrees with it to the cubic
    // term, O(φ²) of GM, here under 1%.
    let s = hull
        .gz_surface(
            &load,
            &[0.0, 2.0],
            &crests,
            &o,
            &wave,
            &WaveOptions {
                panels_per_wavelength: m,
                smith: true,
                ..Default::default()
            },
        )
        .unwrap();
    assert_eq!(s.gm_m.len(), 8);
    for (g, slope) in s.gm_m.iter().zip(&gs) {
        assert!((g - slope).abs() < 1e-2 * slope, "{g} {slope}");
    }
}
