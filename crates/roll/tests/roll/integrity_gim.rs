//! Why GIM exceeds 1 at small forcing: the safe basin is a Poincaré section
//! at the forcing phase ψ0, and forcing moves its boundary (the stable
//! manifold of the hilltop orbit) by O(F) one way or the other depending on
//! the phase. The area changes to first order, A(F) = A0 + F·A1(ψ0) + O(F²),
//! and since ψ0 → ψ0 + π is F → −F in ẍ + 2ζẋ + x − x² = F cos(Ωτ + ψ0),
//! A1(ψ0 + π) = −A1(ψ0). So GIM = A/A0 rises above 1 at one phase exactly as
//! much as it falls below 1 at the opposite phase, the mean of the two is 1
//! to second order, and the excess grows linearly in F: the forced basin
//! genuinely grows at that phase, and the unforced reference is not at fault.

use capsize_roll::Model;
use capsize_roll::basin::{BasinOptions, Monitor, Window, compute_basin};
use capsize_roll::integrity::{measure, unforced_reference};
use std::f64::consts::PI;

#[test]
fn gim_above_one_is_first_order_in_f_and_odd_in_the_phase() {
    let (zeta, omega) = (0.05, 0.85);
    let o = BasinOptions::new(Window::new((-1.0, 1.2), (-1.0, 1.0), 101, 101).unwrap());
    let m0 = Model::escape(zeta, 0.0, omega).unwrap();
    let (reference, _) = unforced_reference(&m0, &o, Monitor::none()).unwrap();
    let gim = |f: f64, psi0: f64| {
        let mut m = Model::escape(zeta, f, omega).unwrap();
        m.forcing.psi0 = psi0;
        let b = compute_basin(&m, &o, Monitor::none()).unwrap();
        measure(&b, &reference, omega, f).gim
    };
    // F = 0 against the reference itself: exactly 1.
    assert_eq!(gim(0.0, 0.0), 1.0);
    let (up1, down1) = (gim(0.01, 0.0), gim(0.01, PI));
    let up2 = gim(0.02, 0.0);
    // Above 1 at ψ0 = 0 by more than the grid's resolution (one cell of
    // the 101² window is 4.4e-4 of the area, the boundary has ~300 cells),
    // and below 1 by about as much at ψ0 = π.
    assert!(up1 > 1.01 && down1 < 0.99, "GIM {up1} and {down1}");
    let (e_up, e_down) = (up1 - 1.0, 1.0 - down1);
    // Odd in the phase: the mean of the two is 1 to second order, much
    // closer to 1 than either.
    assert!(
        (0.5 * (up1 + down1) - 1.0).abs() < 0.1 * e_up,
        "mean {} against the excess {e_up}",
        0.5 * (up1 + down1)
    );
    assert!((e_up / e_down - 1.0).abs() < 0.2, "{e_up} vs {e_down}");
    // First order in F: doubling F doubles the excess (to 20%).
    let ratio = (up2 - 1.0) / e_up;
    assert!((ratio - 2.0).abs() < 0.4, "excess ratio {ratio}");
}
