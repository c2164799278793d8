//! A ship's parametric roll in dimensional terms: the scaling by hand
//! (ω0 = √(W·GM0/I), 2ζ = b/√(W·GM0·I), Ω_e = ω_e/ω0, φ = φ_v·x) against
//! the library's, and the amplitude map against the Floquet test.

use capsize_roll::Damping;
use capsize_roll::parametric::chart::RollParticulars;
use capsize_roll::parametric::response::{amplitude_map, ship_steady_roll};
use capsize_roll::parametric::varying::{
    ParametricRoll, SteadyOptions, SurfaceRestoring, encounter_for_wavelength, steady_amplitude,
    synthetic_surface,
};

const GM0: f64 = 1.5;
const ZETA: f64 = 0.03;

fn ship() -> (RollParticulars, f64) {
    let (w, inertia): (f64, f64) = (1.0e7 * 9.80665, 1.0e7 * 64.0);
    let b = 2.0 * ZETA * (w * GM0 * inertia).sqrt();
    (
        RollParticulars {
            weight_n: w,
            inertia_kgm2: inertia,
            damping_nms: b,
        },
        (w * GM0 / inertia).sqrt(),
    )
}

fn surface(h: f64) -> capsize_roll::Result<capsize_roll::parametric::GzSurface> {
    synthetic_surface(GM0, 0.05 * h, 70.0, 150.0, 1.0, 16)
}

#[test]
fn dimensional_roll_is_the_scaled_roll_rescaled_by_hand() {
    let (ship, omega0) = ship();
    let we = 1.95 * omega0;
    let opts = SteadyOptions::default();
    let r = ship_steady_roll(&ship, &surface(6.0).unwrap(), we, 0.0, &opts).unwrap();
    let scaled = ParametricRoll::new(
        SurfaceRestoring::new(&surface(6.0).unwrap()).unwrap(),
        Damping::linear_ratio(ZETA),
        1.95,
        0.0,
    )
    .unwrap();
    let s = steady_amplitude(&scaled, &opts).unwrap();
    assert!((r.omega_e_ratio - 1.95).abs() < 1e-6);
    let expect = (s.amplitude * 70f64.to_radians()).to_degrees();
    assert!(r.amplitude_deg > 1.0 && r.upright_unstable);
    assert!(
        (r.amplitude_deg - expect).abs() < 1e-4 * expect,
        "{} vs {expect}",
        r.amplitude_deg
    );
}

#[test]
fn amplitude_map_agrees_with_the_floquet_test() {
    let (ship, omega0) = ship();
    let lambda = 150.0;
    let e0 = encounter_for_wavelength(lambda, 0.0, 180.0).unwrap();
    // Head seas: ω_e = ω + k·U; the speed that makes Ω_e = 2.
    let u2 = (2.0 * omega0 - e0.omega_wave) / e0.wavenumber;
    let speeds = [0.0, u2, 2.0 * u2];
    let heights = [2.0, 6.0];
    let opts = SteadyOptions::default();
    let map = amplitude_map(&ship, lambda, 180.0, &speeds, &heights, surface, 0.0, &opts).unwrap();
    let x0_deg = (opts.x0 * 70f64.to_radians()).to_degrees();
    let mut unstable = 0;
    for (k, r) in map.roll.iter().enumerate() {
        let r = r.unwrap();
        if r.upright_unstable {
            unstable += 1;
            assert!(r.amplitude_deg > 10.0 * x0_deg, "{k}: {r:?}");
        } else {
            assert!(r.amplitude_deg < x0_deg, "{k}: {r:?}");
        }
    }
    // Only H = 6 m at Ω_e = 2 (ΔGM/GM0 = 0.2 > 4ζ = 0.12) is unstable.
    assert_eq!(unstable, 1);
    assert!(map.roll[4].unwrap().upright_unstable);
    assert!((map.roll[1].unwrap().omega_e_ratio - 2.0).abs() < 1e-6);
    assert!(amplitude_map(&ship, lambda, 360.0, &speeds, &heights, surface, 0.0, &opts).is_err());
    assert!(amplitude_map(&ship, lambda, 180.0, &[-1.0], &heights, surface, 0.0, &opts).is_err());
}
