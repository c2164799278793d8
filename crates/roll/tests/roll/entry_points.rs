//! The public entry points of `capsize-roll` that take numbers from users,
//! called with arbitrary finite, non-finite, negative, tiny and huge values:
//! each returns `Ok` or a typed `Err`, never panics, and an `Ok` result has
//! no NaN (nor infinity) where the docs promise a number.

use capsize_roll::ikeda::{IkedaInputs, simplified_ikeda};
use capsize_roll::parametric::varying::{encounter, encounter_for_wavelength};
use capsize_roll::seas::forcing::{ForcingSpectrum, SlopeCoefficient};
use capsize_roll::seas::spectrum::SeaSpectrum;
use capsize_roll::solve::{SimulateOptions, simulate};
use capsize_roll::{Damping, Forcing, Model, Polynomial, Restoring, RollError, TabulatedGz};
use proptest::prelude::*;

use crate::wild::mostly;

/// An end time that is bounded when finite (so that a run stays short) but
/// may be negative, zero or not finite.
fn tau_end() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => 0.0..40.0f64,
        1 => Just(-3.0),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
    ]
}

fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// A short simulation of `m` from `y0`: its samples and final state are
/// finite whenever it returns `Ok`.
fn check_simulation(m: &Model, y0: [f64; 2], t_end: f64) -> Result<(), TestCaseError> {
    if let Ok(s) = simulate(m, 0.0, y0, t_end, &SimulateOptions::default()) {
        prop_assert!(
            s.t_final.is_finite() && all_finite(&s.y_final),
            "{:?}",
            s.y_final
        );
        prop_assert!(all_finite(&s.t));
        prop_assert!(s.y.iter().all(|y| all_finite(y)));
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    /// The simplified Ikeda method with any particulars.
    #[test]
    fn ikeda(l in mostly(20.0, 200.0), b in mostly(5.0, 30.0), d in mostly(1.0, 10.0),
             cb in mostly(0.4, 0.9), cm in mostly(0.8, 1.0), og in mostly(-5.0, 5.0),
             bkl in mostly(0.0, 40.0), bkb in mostly(0.0, 0.6), amp in mostly(1.0, 30.0),
             omega in mostly(0.2, 1.5), rho in mostly(1.0, 1.03)) {
        let inputs = IkedaInputs {
            length_m: l, breadth_m: b, draught_m: d, cb, cm, og_m: og,
            bilge_keel_length_m: bkl, bilge_keel_breadth_m: bkb,
            roll_amplitude_deg: amp, omega_rad_s: omega, rho,
        };
        if let Ok(r) = simplified_ikeda(&inputs) {
            let all = [r.omega_hat, r.friction, r.wave, r.eddy, r.bilge_keel, r.total, r.scale_n_m_s];
            prop_assert!(all_finite(&all), "{inputs:?} -> {r:?}");
        }
    }

    /// The encounter frequency with any wave, speed and heading.
    #[test]
    fn encounters(om in mostly(0.1, 2.0), lambda in mostly(10.0, 400.0), u in mostly(0.0, 15.0),
                  heading in mostly(0.0, 360.0)) {
        for e in [encounter(om, u, heading), encounter_for_wavelength(lambda, u, heading)]
            .into_iter()
            .flatten()
        {
            let all = [e.omega_wave, e.wavenumber, e.wavelength_m, e.omega_e];
            prop_assert!(all_finite(&all), "{e:?}");
        }
    }

    /// The sea spectra's constructors with any Hs, period, γ and σ; an `Ok`
    /// spectrum has finite moments, peak and density.
    #[test]
    fn sea_spectra(hs in mostly(0.5, 15.0), t in mostly(3.0, 20.0), gamma in mostly(1.0, 7.0),
                   sa in mostly(0.05, 0.1), sb in mostly(0.05, 0.1), wind in mostly(1.0, 30.0),
                   om in mostly(0.1, 3.0)) {
        let seas = [
            SeaSpectrum::bretschneider_tz(hs, t),
            SeaSpectrum::bretschneider_t1(hs, t),
            SeaSpectrum::pierson_moskowitz_hs(hs),
            SeaSpectrum::pierson_moskowitz_wind(wind),
            SeaSpectrum::jonswap(hs, t, gamma),
            SeaSpectrum::jonswap_with_sigma(hs, t, gamma, sa, sb),
        ];
        for s in seas.into_iter().flatten() {
            let m = s.moments();
            prop_assert!(all_finite(&[m.m0, m.m1, m.m2, m.m4, m.m4_cutoff_rad_s, m.hs_m]), "{m:?}");
            prop_assert!(s.peak_frequency().is_finite());
            let rho = s.density(om);
            prop_assert!(rho.is_finite() || !om.is_finite(), "S({om}) = {rho}");
        }
    }

    /// The forcing spectra's constructors with any frequencies, levels,
    /// ω0, φ_v and wave slope coefficient.
    #[test]
    fn forcing_spectra(om in proptest::collection::vec(mostly(0.1, 3.0), 0..5),
                       s in proptest::collection::vec(mostly(0.0, 2.0), 0..5),
                       lo in mostly(0.2, 1.0), hi in mostly(1.0, 3.0), level in mostly(0.0, 1.0),
                       omega0 in mostly(0.2, 1.0), phi_v in mostly(0.3, 3.0), r in mostly(0.5, 1.2),
                       big in mostly(0.1, 3.0)) {
        let mut f = vec![
            ForcingSpectrum::table(om.clone(), s.clone()),
            ForcingSpectrum::band(lo, hi, level),
        ];
        for slope in [SlopeCoefficient::constant(r), SlopeCoefficient::table(om.clone(), s.clone())]
            .into_iter()
            .flatten()
        {
            if let Ok(sea) = SeaSpectrum::bretschneider_tz(4.0, 9.0) {
                f.push(ForcingSpectrum::from_sea(sea, omega0, phi_v, slope));
            }
        }
        for spec in f.into_iter().flatten() {
            let d = spec.density(big);
            prop_assert!(d.is_finite() || !big.is_finite(), "S_F({big}) = {d}");
            if let Ok((a, b)) = spec.default_band() {
                prop_assert!(a.is_finite() && b.is_finite() && a < b, "{a} {b}");
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 192, ..ProptestConfig::default() })]

    /// The named models' constructors, then a short simulation.
    #[test]
    fn named_models(zeta in mostly(0.0, 0.3), f in mostly(0.0, 0.3), omega in mostly(0.5, 1.5),
                    a1 in mostly(-1.0, 1.0), a2 in mostly(-1.0, 1.0),
                    x0 in mostly(-0.5, 0.5), v0 in mostly(-0.5, 0.5), t in tau_end()) {
        let models = [
            Model::escape(zeta, f, omega),
            Model::symmetric_cubic(zeta, f, omega),
            Model::seventh_order(a1, a2, zeta, f, omega),
        ];
        for m in models.into_iter().flatten() {
            check_simulation(&m, [x0, v0], t)?;
        }
    }

    /// `Model::new` with any polynomial, damping, bias and forcing.
    #[test]
    fn general_models(coeffs in proptest::collection::vec(mostly(-2.0, 2.0), 0..5),
                      zeta in mostly(0.0, 0.3), d2 in mostly(0.0, 0.5), d3 in mostly(0.0, 0.5),
                      bias in mostly(-0.1, 0.1), f in mostly(0.0, 0.3), omega in mostly(0.5, 1.5),
                      psi0 in mostly(-3.0, 3.0), t in tau_end()) {
        if let Ok(p) = Polynomial::new(coeffs)
            && let Ok(m) = Model::new(
                Restoring::Polynomial(p),
                Damping::from_ratio(zeta, d2, d3),
                bias,
                Forcing { f, omega, psi0 },
            )
        {
            check_simulation(&m, [0.0, 0.0], t)?;
        }
    }

    /// A tabulated GZ curve from any heels, arms and GM; an `Ok` curve
    /// evaluates to finite restoring on and between its nodes.
    #[test]
    fn tabulated_gz(heels in proptest::collection::vec(mostly(0.0, 90.0), 0..7), sorted in any::<bool>(),
                    gz in proptest::collection::vec(mostly(-0.5, 1.5), 0..7), gm in mostly(0.1, 3.0),
                    t in tau_end()) {
        let mut heels = heels;
        if sorted {
            heels.sort_by(f64::total_cmp);
        }
        if let Ok(tab) = TabulatedGz::from_gz(&heels, &gz, gm) {
            let (x, _) = tab.nodes();
            let x = x.to_vec();
            for w in x.windows(2) {
                for s in [w[0], 0.5 * (w[0] + w[1])] {
                    let all = [tab.eval(s), tab.derivative(s), tab.potential(s)];
                    prop_assert!(all_finite(&all), "at {s}: {all:?}");
                }
            }
            if let Ok(m) = Model::new(
                Restoring::Tabulated(tab),
                Damping::linear_ratio(0.05),
                0.0,
                Forcing { f: 0.1, omega: 1.0, psi0: 0.0 },
            ) {
                check_simulation(&m, [0.0, 0.0], t)?;
            }
        }
    }
}

/// Found by the proptests: ω = 1e-308 underflowed k = ω²/g to 0 (λ = ∞),
/// ω = 1e200 overflowed it.
#[test]
fn encounter_out_of_range_is_a_typed_error() {
    for om in [f64::MIN_POSITIVE, 1e-160, 1e200] {
        assert!(
            matches!(
                encounter(om, 1.0, 0.0),
                Err(RollError::InvalidParameter { .. })
            ),
            "{om}"
        );
    }
    let e = encounter(0.6, 5.0, 180.0).unwrap();
    assert!(all_finite(&[
        e.wavenumber,
        e.wavelength_m,
        e.omega_e,
        e.period_e_s
    ]));
}

/// Found by the proptests: Hs = 1e-308 m gave NaN moments; S(1e-308) was
/// NaN (∞·0). Far below and above the peak S is 0 (its limits).
#[test]
fn spectra_out_of_range_are_typed_errors_and_tails_are_zero() {
    for s in [
        SeaSpectrum::bretschneider_tz(f64::MIN_POSITIVE, 3.0),
        SeaSpectrum::pierson_moskowitz_hs(1e-200),
        SeaSpectrum::jonswap(f64::MIN_POSITIVE, 8.0, 3.3),
    ] {
        assert!(
            matches!(s, Err(RollError::InvalidParameter { .. })),
            "{s:?}"
        );
    }
    let seas = [
        SeaSpectrum::bretschneider_tz(0.5, 3.0).unwrap(),
        SeaSpectrum::jonswap(4.0, 10.0, 3.3).unwrap(),
    ];
    for s in &seas {
        assert_eq!(s.density(f64::MIN_POSITIVE), 0.0);
        assert_eq!(s.density(1e-100), 0.0);
        assert_eq!(s.density(f64::MAX), 0.0);
        assert!(s.density(s.peak_frequency()) > 0.0);
    }
}

/// Found by the proptests: ω0 = 1e300 rad/s gave S_F = NaN (∞·0) where the
/// sea vanishes, and φ_v = 1e-308 rad an infinite S_F.
#[test]
fn forcing_out_of_range_is_a_typed_error_and_tails_are_zero() {
    let sea = || SeaSpectrum::bretschneider_tz(4.0, 9.0).unwrap();
    let r = || SlopeCoefficient::constant(0.5).unwrap();
    let tiny_phi = ForcingSpectrum::from_sea(sea(), 0.2, f64::MIN_POSITIVE, r());
    assert!(
        matches!(tiny_phi, Err(RollError::InvalidParameter { .. })),
        "{tiny_phi:?}"
    );
    let fast = ForcingSpectrum::from_sea(sea(), 1e300, 0.3, r()).unwrap();
    assert_eq!(fast.density(0.1), 0.0);
    let f = ForcingSpectrum::from_sea(sea(), 0.5, 0.9, r()).unwrap();
    assert_eq!(f.density(f64::MAX), 0.0);
    assert!(f.density(sea().peak_frequency() / 0.5) > 0.0);
}

/// Found by the proptests: GZ = f64::MAX, or a heel of 1e300 deg, built a
/// spline whose pieces or integral overflowed (R = NaN).
#[test]
fn overflowing_gz_tables_are_typed_errors() {
    let huge_gz = TabulatedGz::from_gz(&[0.0, 37.0, 69.6, 70.4], &[0.0, f64::MAX, 0.0, 0.0], 0.1);
    assert!(
        matches!(huge_gz, Err(RollError::InvalidCurve(_))),
        "{huge_gz:?}"
    );
    let huge_heel = TabulatedGz::from_gz(&[0.0, 11.2, 74.75, 1e300], &[0.0, 1.05, 0.0, 0.0], 0.1);
    assert!(
        matches!(huge_heel, Err(RollError::InvalidCurve(_))),
        "{huge_heel:?}"
    );
    let ok = TabulatedGz::from_gz(&[0.0, 37.0, 69.6, 70.4], &[0.0, 1.0, 0.0, -0.1], 0.1).unwrap();
    assert!(all_finite(&[
        ok.eval(0.5),
        ok.potential(0.5),
        ok.derivative(0.5)
    ]));
}

/// Found by the proptests: ρ = 1e300 t/m³ gave an infinite dimensional
/// scale; the same ship at sea-water density is finite.
#[test]
fn ikeda_overflow_is_a_typed_error() {
    let mut i = IkedaInputs {
        length_m: 142.1,
        breadth_m: 18.8,
        draught_m: 1.0,
        cb: 0.4,
        cm: 0.8,
        og_m: 0.0,
        bilge_keel_length_m: 0.0,
        bilge_keel_breadth_m: 0.0,
        roll_amplitude_deg: 1.0,
        omega_rad_s: 0.2,
        rho: 1e300,
    };
    assert!(matches!(
        simplified_ikeda(&i),
        Err(RollError::InvalidParameter { .. })
    ));
    i.rho = 1.025;
    let r = simplified_ikeda(&i).unwrap();
    assert!(r.scale_n_m_s.is_finite() && r.scale_n_m_s > 0.0, "{r:?}");
}
