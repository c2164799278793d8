//! The Dormand–Prince 5(4) pair: its coefficients (Hairer's `dopri5`), one
//! trial step with its error estimate, the order-4 dense output, and the
//! step-size factor's cheap log2 and exp2.

use super::{System, Tolerances, small_sin_cos};

pub(crate) const C2: f64 = 1.0 / 5.0;
pub(crate) const C3: f64 = 3.0 / 10.0;
pub(crate) const C4: f64 = 4.0 / 5.0;
pub(crate) const C5: f64 = 8.0 / 9.0;
pub(crate) const A21: f64 = 1.0 / 5.0;
pub(crate) const A31: f64 = 3.0 / 40.0;
pub(crate) const A32: f64 = 9.0 / 40.0;
pub(crate) const A41: f64 = 44.0 / 45.0;
pub(crate) const A42: f64 = -56.0 / 15.0;
pub(crate) const A43: f64 = 32.0 / 9.0;
pub(crate) const A51: f64 = 19372.0 / 6561.0;
pub(crate) const A52: f64 = -25360.0 / 2187.0;
pub(crate) const A53: f64 = 64448.0 / 6561.0;
pub(crate) const A54: f64 = -212.0 / 729.0;
pub(crate) const A61: f64 = 9017.0 / 3168.0;
pub(crate) const A62: f64 = -355.0 / 33.0;
pub(crate) const A63: f64 = 46732.0 / 5247.0;
pub(crate) const A64: f64 = 49.0 / 176.0;
pub(crate) const A65: f64 = -5103.0 / 18656.0;
pub(crate) const A71: f64 = 35.0 / 384.0;
pub(crate) const A73: f64 = 500.0 / 1113.0;
pub(crate) const A74: f64 = 125.0 / 192.0;
pub(crate) const A75: f64 = -2187.0 / 6784.0;
pub(crate) const A76: f64 = 11.0 / 84.0;
pub(crate) const E1: f64 = 71.0 / 57600.0;
pub(crate) const E3: f64 = -71.0 / 16695.0;
pub(crate) const E4: f64 = 71.0 / 1920.0;
pub(crate) const E5: f64 = -17253.0 / 339200.0;
pub(crate) const E6: f64 = 22.0 / 525.0;
pub(crate) const E7: f64 = -1.0 / 40.0;
pub(crate) const D1: f64 = -12715105075.0 / 11282082432.0;
pub(crate) const D3: f64 = 87487479700.0 / 32700410799.0;
pub(crate) const D4: f64 = -10690763975.0 / 1880347072.0;
pub(crate) const D5: f64 = 701980252875.0 / 199316789632.0;
pub(crate) const D6: f64 = -1453857185.0 / 822651844.0;
pub(crate) const D7: f64 = 69997945.0 / 29380423.0;

// PI controller constants (Hairer's dopri5 defaults).
pub(crate) const SAFE: f64 = 0.9;
pub(crate) const BETA: f64 = 0.04;
pub(crate) const EXPO1: f64 = 0.2 - BETA * 0.75;
pub(crate) const FAC_MIN: f64 = 0.2; // smallest step ratio h_new/h
pub(crate) const FAC_MAX: f64 = 10.0; // largest step ratio h_new/h

/// log2(x) for x > 0 to about 1e-4 absolute: enough for a step-size
/// factor (it enters as err^0.17) and far shorter a chain of operations than
/// `log2`. The exponent comes from the bits, log2 of the mantissa in [1, 2)
/// from a least-squares quartic. Deterministic; x ≤ 1e-300 (an exact step)
/// gives −1000. Branch-free and without integer–float conversions (the
/// exponent's float is built from its bits, exactly), so a loop of it over
/// lanes vectorises.
#[inline(always)]
pub(crate) fn log2_coarse(x: f64) -> f64 {
    const TWO52: f64 = 4_503_599_627_370_496.0;
    let special = x.is_nan() || x <= 1e-300 || !x.is_finite();
    let bits = x.to_bits();
    // The biased exponent as a float: 2^52 + e_bits, less 2^52 (exact).
    let e_biased = f64::from_bits(0x4330_0000_0000_0000 | ((bits >> 52) & 0x7ff)) - TWO52;
    let e = e_biased - 1023.0;
    let u = f64::from_bits((bits & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000) - 1.0;
    let u2 = u * u;
    let p = (9.998_270_605e-5 + u * 1.437_304_42)
        + u2 * ((-6.729_404_97e-1 + u * 3.154_736_14e-1) + u2 * -8.001_247_94e-2);
    let edge = if x > 1.0 { 1000.0 } else { -1000.0 };
    if special { edge } else { e + p }
}

/// 2^y for |y| ≤ 1000 to about 4e-6 relative (the inverse of
/// [`log2_coarse`] for step-size factors). The integer part n is split off
/// by rounding with the 1.5·2⁵² trick (no `floor` call): y + 1.5·2⁵² lies in
/// a binade of unit spacing, so its bits less those of 1.5·2⁵² are n as an
/// integer, and n + 1023 shifted into the exponent field is 2^n (no
/// float–integer conversion, so it vectorises). 2^f for |f| ≤ ½ by a
/// least-squares quartic.
#[inline(always)]
pub(crate) fn exp2_coarse(y: f64) -> f64 {
    const ROUND: f64 = 6_755_399_441_055_744.0; // 1.5·2^52
    let y = y.clamp(-1000.0, 1000.0);
    let big = y + ROUND;
    let n = big - ROUND;
    let f = y - n;
    let f2 = f * f;
    let p = (1.000_000_08 + f * 6.931_210_2e-1)
        + f2 * ((2.402_210_7e-1 + f * 5.592_212e-2) + f2 * 9.676_05e-3);
    let n_int = big.to_bits().wrapping_sub(ROUND.to_bits());
    p * f64::from_bits(n_int.wrapping_add(1023) << 52)
}

/// y + Σ a_j·k_j, summed oldest first so that the newest stage (the one on
/// the critical path) costs one multiply-add. The weights a_j carry the step.
#[inline(always)]
pub(super) fn lin<const N: usize>(y: &[f64; N], terms: &[(f64, &[f64; N])]) -> [f64; N] {
    let mut out = *y;
    for (i, o) in out.iter_mut().enumerate() {
        for (a, k) in terms {
            *o += a * k[i];
        }
    }
    out
}

#[inline]
pub(super) fn all_finite<const N: usize>(y: &[f64; N]) -> bool {
    y.iter().all(|v| v.is_finite())
}

/// The result of one Dormand–Prince step attempt.
pub(super) struct DopriTrial<const N: usize> {
    pub(super) y_new: [f64; N],
    pub(super) k: [[f64; N]; 7],
    /// The squared weighted RMS norm of the local error estimate.
    pub(super) err2: f64,
    /// (cos, sin) of the forcing phase at t + h, for a harmonic system.
    pub(super) end_phase: (f64, f64),
}

/// One Dormand–Prince 5(4) step from (t, y) with first stage `k1 = f(t, y)`.
/// For a harmonic system `phase` = (Ω, cos θ(t), sin θ(t)) with θ = Ωt + ψ:
/// the stage phases are rotated from it by angle addition.
#[inline(always)]
pub(super) fn dopri_trial<const N: usize, S: System<N> + ?Sized>(
    sys: &S,
    t: f64,
    y: &[f64; N],
    k1: &[f64; N],
    h: f64,
    tol: &Tolerances,
    phase: Option<(f64, f64, f64)>,
) -> DopriTrial<N> {
    let rot = |c: f64| -> (f64, f64) {
        match phase {
            None => (0.0, 0.0),
            Some((om, c0, s0)) => {
                let (sd, cd) = small_sin_cos(om * c * h);
                (c0 * cd - s0 * sd, s0 * cd + c0 * sd)
            }
        }
    };
    let eval = |tc: f64, cs: (f64, f64), y: &[f64; N]| -> [f64; N] {
        if phase.is_some() {
            sys.rhs_harmonic(tc, cs.0, cs.1, y)
        } else {
            sys.rhs(tc, y)
        }
    };
    let k2 = eval(t + C2 * h, rot(C2), &lin(y, &[(h * A21, k1)]));
    let k3 = eval(
        t + C3 * h,
        rot(C3),
        &lin(y, &[(h * A31, k1), (h * A32, &k2)]),
    );
    let k4 = eval(
        t + C4 * h,
        rot(C4),
        &lin(y, &[(h * A41, k1), (h * A42, &k2), (h * A43, &k3)]),
    );
    let k5 = eval(
        t + C5 * h,
        rot(C5),
        &lin(
            y,
            &[
                (h * A51, k1),
                (h * A52, &k2),
                (h * A53, &k3),
                (h * A54, &k4),
            ],
        ),
    );
    let end_phase = rot(1.0);
    let k6 = eval(
        t + h,
        end_phase,
        &lin(
            y,
            &[
                (h * A61, k1),
                (h * A62, &k2),
                (h * A63, &k3),
                (h * A64, &k4),
                (h * A65, &k5),
            ],
        ),
    );
    let y_new = lin(
        y,
        &[
            (h * A71, k1),
            (h * A73, &k3),
            (h * A74, &k4),
            (h * A75, &k5),
            (h * A76, &k6),
        ],
    );
    let k7 = eval(t + h, end_phase, &y_new);
    let mut acc = 0.0;
    for i in 0..N {
        let e = (h * E1) * k1[i]
            + (h * E3) * k3[i]
            + (h * E4) * k4[i]
            + (h * E5) * k5[i]
            + (h * E6) * k6[i]
            + (h * E7) * k7[i];
        let sk = tol.atol + tol.rtol * y[i].abs().max(y_new[i].abs());
        acc += (e * e) / (sk * sk);
    }
    let err2 = if N == 0 { 0.0 } else { acc / N as f64 };
    DopriTrial {
        y_new,
        k: [*k1, k2, k3, k4, k5, k6, k7],
        err2,
        end_phase,
    }
}

/// The dense output of the last accepted step.
#[derive(Clone, Copy, Debug)]
pub(super) struct Dense<const N: usize> {
    pub(super) t_old: f64,
    pub(super) h: f64,
    /// DOPRI5: rcont1..rcont5 of Hairer's `contd5`. RK4: y_old, y_new − y_old,
    /// h·f_old, h·f_new (cubic Hermite) and unused.
    pub(super) c: [[f64; N]; 5],
    pub(super) hermite: bool,
}

impl<const N: usize> Dense<N> {
    #[inline]
    pub(super) fn eval(&self, t: f64) -> [f64; N] {
        let th = if self.h == 0.0 {
            0.0
        } else {
            (t - self.t_old) / self.h
        };
        let th1 = 1.0 - th;
        let mut out = [0.0; N];
        if self.hermite {
            // y(θ) = y0 + θ·Δ + θ(1−θ)[(1−2θ)... ] written in Hermite basis.
            let h00 = 2.0 * th * th * th - 3.0 * th * th + 1.0;
            let h10 = th * th * th - 2.0 * th * th + th;
            let h01 = -2.0 * th * th * th + 3.0 * th * th;
            let h11 = th * th * th - th * th;
            for (i, o) in out.iter_mut().enumerate() {
                let y0 = self.c[0][i];
                let y1 = y0 + self.c[1][i];
                *o = h00 * y0 + h10 * self.c[2][i] + h01 * y1 + h11 * self.c[3][i];
            }
        } else {
            for (i, o) in out.iter_mut().enumerate() {
                *o = self.c[0][i]
                    + th * (self.c[1][i]
                        + th1 * (self.c[2][i] + th * (self.c[3][i] + th1 * self.c[4][i])));
            }
        }
        out
    }
}
