//! The initial trim θ0 of a free-trim GZ curve or an azimuth scan: as
//! given, within ±[`MAX_INITIAL_TRIM_DEG`], or by default the trim of the
//! upright waterplane (heel 0, trim balanced).

use crate::error::{CapsizeError, Result};
use capsize_hydro::{Hull, Loading};

/// The most initial trim θ0 accepted (deg): beyond it the hull stands on
/// its end, and no ship's stability is asked there.
pub const MAX_INITIAL_TRIM_DEG: f64 = 45.0;

/// The initial trim θ0 (deg): `given` (finite and within
/// ±[`MAX_INITIAL_TRIM_DEG`]), else the upright trim of `load` in water of
/// density `rho` ([`Hull::upright`]).
pub fn initial_trim_deg(given: Option<f64>, hull: &Hull, load: &Loading, rho: f64) -> Result<f64> {
    match given {
        Some(t) if t.is_finite() && t.abs() <= MAX_INITIAL_TRIM_DEG => Ok(t),
        Some(t) => Err(CapsizeError::InvalidParameter {
            name: "initial trim",
            reason: format!(
                "must be within ±{MAX_INITIAL_TRIM_DEG} deg, got {t}: a hull trimmed so far stands on its end"
            ),
        }),
        None => Ok(hull.upright(load, rho)?.trim_deg),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use capsize_hydro::math::Vec3;

    #[test]
    fn given_trims_are_checked_and_the_default_is_the_upright_trim() {
        let hull = Hull::from_spec_or_path("box:L=10,B=4,D=3").unwrap();
        // G forward of the box's centre: the upright waterplane trims by the bow.
        let load = Loading::from_volume(60.0, Vec3::new(0.5, 0.0, 1.0)).unwrap();
        for t in [-45.0, 0.0, 12.5, 45.0] {
            assert_eq!(initial_trim_deg(Some(t), &hull, &load, 1.025).unwrap(), t);
        }
        for t in [45.000001, -60.0, f64::NAN, f64::INFINITY] {
            assert!(
                initial_trim_deg(Some(t), &hull, &load, 1.025).is_err(),
                "{t}"
            );
        }
        let upright = hull.upright(&load, 1.025).unwrap().trim_deg;
        assert!(upright > 0.0, "{upright}");
        assert_eq!(
            initial_trim_deg(None, &hull, &load, 1.025).unwrap(),
            upright
        );
    }
}
