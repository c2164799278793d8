//! The 120 m trial ship of the seas benches as the roll crate's scaled
//! model: `examples/trial/ship.toml`'s hull (`trial:L=120,B=20,D=12,R=2`)
//! at 12 000 t and KG 8.0 m, its GZ curve from `capsize gz
//! trial:L=120,B=20,D=12,R=2 --mass 12000 --kg 8.0 --heels 0:90:5 --csv`
//! (free trim; GM 0.47 m from the curve's slope, φ_v = 60.7°) as a
//! tabulated restoring, ζ = 0.05, and its roll inertia from k_xx = 8 m with
//! 15% added, so ω0 = √(g·GM/(1.15·k_xx²)) ≈ 0.25 rad/s (T_φ ≈ 25 s).
//! Included by path (`#[path = "common/trial_ship.rs"] mod trial_ship;`).

use capsize::roll::Model;
use capsize::roll::model::{Damping, Restoring, TabulatedGz};

/// The trial ship's GZ (m) at 0, 5, …, 90°.
const TRIAL_GZ_M: [f64; 19] = [
    0.0, 0.040993, 0.091833, 0.162443, 0.262821, 0.402228, 0.577999, 0.718013, 0.748096, 0.669158,
    0.508731, 0.292021, 0.036604, -0.244858, -0.542731, -0.849285, -1.158004, -1.463147, -1.759538,
];

/// The ship's scaled roll model, its natural frequency ω0 (rad/s) and
/// φ_v (rad).
pub fn trial_ship() -> (Model, f64, f64) {
    let heel: Vec<f64> = (0..19).map(|k| 5.0 * k as f64).collect();
    let gm = TRIAL_GZ_M[1] / 5f64.to_radians();
    let gz = TabulatedGz::from_gz(&heel, &TRIAL_GZ_M, gm).expect("valid GZ");
    let phi_v = gz.phi_v;
    let model = Model::unforced(
        Restoring::Tabulated(gz),
        Damping::from_ratio(0.05, 0.0, 0.0),
    )
    .expect("valid ship model");
    let omega0 = (9.80665 * gm / (1.15 * 8.0 * 8.0)).sqrt();
    (model, omega0, phi_v)
}
