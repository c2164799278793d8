//! The Froude–Krylov load of a regular beam wave on the hull, and the
//! effective wave slope coefficient r(ω) from the hull itself.
//!
//! Deep water, a linear (Airy) incident wave crossing the ship along the
//! waterplane's transverse axis η (its crests parallel to the waterplane's
//! longitudinal axis ξ): elevation A·cos(kη − ωt), k = ω²/g, and dynamic
//! pressure p = ρgA·e^{kζ}·cos(kη − ωt), with ζ the height above the calm
//! waterplane (ζ ≤ 0 on the wetted surface). In complex form
//! p = Re{ρgA·P·e^{−iωt}} with P(p) = exp(k·(ζ + iη)).
//!
//! The force and the moment about G are integrated over the wetted surface
//! below the calm waterplane, per unit ρgA (linear theory: the strip between
//! the calm and the disturbed surface carries a load of second order in A):
//!
//!   F = −∫ P·n dS,   M = −∫ P·(p − G) × n dS,
//!
//! n the hull's outward normal. On a planar triangle P = exp(a·p) with the
//! constant complex vector a = k·(n_w + i·e_η), so by the Hermite–Genocchi
//! formula, with s_j = a·p_j at the corners and λ_j the barycentric weights,
//!
//!   ∫_T P dS = 2|T|·exp[s0, s1, s2],   ∫_T λ_j·P dS = 2|T|·exp[s0, s1, s2, s_j],
//!
//! where exp[…] are the divided differences of the exponential. The load is
//! therefore exact per triangle, for any mesh and any wave number, the
//! waterplane cutting the triangles exactly as the hydrostatics do
//! ([`crate::clip::Cutter::clip`]).
//!
//! **Effective wave slope coefficient** r = |M_ξ| / (∇·GM·k): the wave's roll
//! moment as a fraction of that of a wave slope kA acting on the ship as a
//! tilt of the water surface (the IS Code's r in θ1 = 109·k·X1·X2·√(r·s)).
//! As k → 0 the pressure ρg·kA·η is that of the waterplane tilted by kA,
//! whose moment about G over the wetted surface is ρg·kA·∇·(z_B − z_G + BM)
//! = ρg·kA·∇·GM (the lid's −ρg·kA·I_T removed from the closed body's
//! ρg·kA·∇·(z_B − z_G)), so r → 1: the small-ship limit.

use crate::clip::{Clip, Cutter};
use crate::error::{HydroError, Result, finite, positive};
use crate::hull::Hull;
use crate::math::Vec3;
use crate::waterplane::Waterplane;
use num_complex::Complex64;
use rayon::prelude::*;
use serde::Serialize;

/// The Froude–Krylov load of a unit beam wave (per unit ρgA), as complex
/// amplitudes of e^{−iωt}, the phase relative to the crest passing η = 0
/// (η = e_η·p, zero at the ship's origin).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamWaveLoad {
    /// The wave number k (rad/m).
    pub k: f64,
    /// Force along the waterplane's transverse axis η (m²).
    pub sway: Complex64,
    /// Force along the waterplane's normal (m²).
    pub heave: Complex64,
    /// Moment about the axis ξ through G (m³), positive heeling to port.
    pub roll: Complex64,
}

/// The effective wave slope coefficient at one wave frequency.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WaveSlopeCoefficient {
    /// Wave frequency ω (rad/s).
    pub omega_rad_s: f64,
    /// Wave period 2π/ω (s).
    pub period_s: f64,
    /// Wave length 2π/k in deep water (m).
    pub wavelength_m: f64,
    /// r = |M_ξ| / (∇·GM·k).
    pub r: f64,
    /// The roll moment's amplitude per unit ρgA, |M_ξ| (m³).
    pub roll_moment_m3: f64,
    /// The roll moment's phase against the crest on the centreline (deg).
    pub phase_deg: f64,
}

/// The Froude–Krylov load of a beam wave of wave number `k` (rad/m) on the
/// hull floating at `plane`, the moment taken about `g` (ship axes, m).
pub fn beam_wave_load(hull: &Hull, plane: &Waterplane, g: &Vec3, k: f64) -> Result<BeamWaveLoad> {
    positive("wave number k", k)?;
    finite("plane offset", plane.c)?;
    if !g.iter().all(|c| c.is_finite()) {
        return Err(HydroError::InvalidParameter {
            name: "centre of gravity",
            reason: format!("must be finite, got {g:?}"),
        });
    }
    let (e_xi, e_eta) = wave_frame(&plane.n);
    let cut = Cutter {
        n: plane.n,
        c: plane.c,
        eu: e_xi,
        ev: e_eta,
    };
    let a = [
        Complex64::new(k * plane.n.x, k * e_eta.x),
        Complex64::new(k * plane.n.y, k * e_eta.y),
        Complex64::new(k * plane.n.z, k * e_eta.z),
    ];
    // The exponent a·p − k·c: zero phase and unit pressure on the calm
    // waterplane's centreline.
    let shift = Complex64::new(k * plane.c, 0.0);
    let mesh = hull.mesh();
    let parts: Vec<[Complex64; 6]> = mesh
        .triangles
        .par_chunks(4096)
        .map(|chunk| {
            let mut acc = [Complex64::new(0.0, 0.0); 6];
            for t in chunk {
                let v = |i: u32| mesh.vertices[i as usize];
                let (p0, p1, p2) = (v(t[0]), v(t[1]), v(t[2]));
                let tri = [
                    p0[0], p0[1], p0[2], p1[0], p1[1], p1[2], p2[0], p2[1], p2[2],
                ];
                let _: Clip =
                    cut.clip(&tri, |p, q, r| add_piece(&a, shift, g, [p, q, r], &mut acc));
            }
            acc
        })
        .collect();
    let mut f = [Complex64::new(0.0, 0.0); 3];
    let mut m = [Complex64::new(0.0, 0.0); 3];
    for p in &parts {
        for i in 0..3 {
            f[i] += p[i];
            m[i] += p[3 + i];
        }
    }
    let along = |v: &[Complex64; 3], e: &Vec3| v[0] * e.x + v[1] * e.y + v[2] * e.z;
    let load = BeamWaveLoad {
        k,
        sway: along(&f, &e_eta),
        heave: along(&f, &plane.n),
        roll: along(&m, &e_xi),
    };
    if !(load.roll.re.is_finite() && load.roll.im.is_finite()) {
        return Err(HydroError::InvalidParameter {
            name: "wave number k",
            reason: format!("the Froude–Krylov moment is not finite at k = {k} rad/m"),
        });
    }
    Ok(load)
}

/// The effective wave slope coefficient r at each wave frequency `omegas`
/// (rad/s) for the hull floating at `plane` with its centre of gravity at
/// `g` and metacentric height `gm_m` (m, from the same G), deep water.
pub fn effective_wave_slope(
    hull: &Hull,
    plane: &Waterplane,
    g: &Vec3,
    gm_m: f64,
    omegas: &[f64],
) -> Result<Vec<WaveSlopeCoefficient>> {
    positive("GM (m)", gm_m)?;
    hull.check_g_near(g)?;
    let volume = hull.submerged(plane).volume;
    positive("submerged volume (m³)", volume)?;
    omegas
        .iter()
        .map(|&omega| {
            positive("wave frequency ω (rad/s)", omega)?;
            let k = omega * omega / crate::G;
            let load = beam_wave_load(hull, plane, g, k)?;
            let moment = load.roll.norm();
            let r = moment / (volume * gm_m * k);
            let (period_s, wavelength_m) = (std::f64::consts::TAU / omega, std::f64::consts::TAU / k);
            if !(r.is_finite() && period_s.is_finite() && wavelength_m.is_finite()) {
                return Err(HydroError::InvalidParameter {
                    name: "effective wave slope r",
                    reason: format!(
                        "r = M/(V·GM·k) or the wave's period or length is not finite at ω = {omega} rad/s (k = {k} rad/m), GM = {gm_m} m, V = {volume} m³ (roll moment {moment} m³)"
                    ),
                });
            }
            Ok(WaveSlopeCoefficient {
                omega_rad_s: omega,
                period_s,
                wavelength_m,
                r,
                roll_moment_m3: moment,
                phase_deg: load.roll.arg().to_degrees(),
            })
        })
        .collect()
}

/// The waterplane's frame for a beam wave: ξ the horizontal-most in-plane
/// axis along the ship's x, η = n × ξ (to port when upright).
fn wave_frame(n: &Vec3) -> (Vec3, Vec3) {
    let x = Vec3::new(1.0, 0.0, 0.0);
    let xi = (x - n * n.dot(&x)).normalize();
    (xi, n.cross(&xi))
}

/// Adds one submerged triangle's force and moment (per unit ρgA) to `acc`
/// (force in 0..3, moment in 3..6).
#[inline]
fn add_piece(
    a: &[Complex64; 3],
    shift: Complex64,
    g: &Vec3,
    p: [&Vec3; 3],
    acc: &mut [Complex64; 6],
) {
    // 2|T|·n, the outward normal scaled by twice the area.
    let n2 = (p[1] - p[0]).cross(&(p[2] - p[0]));
    let s = p.map(|q| a[0] * q.x + a[1] * q.y + a[2] * q.z - shift);
    let mu = (s[0] + s[1] + s[2]) / 3.0;
    let w = s.map(|z| z - mu);
    let scale = mu.exp();
    let (e, ej) = match corner_series(&w) {
        Some((e, ej)) => (e, ej),
        None => (
            exp_divided_difference(&w),
            [0, 1, 2].map(|j| exp_divided_difference(&[w[0], w[1], w[2], w[j]])),
        ),
    };
    let e = scale * e;
    for k in 0..3 {
        acc[k] -= e * n2[k];
    }
    for (j, q) in p.iter().enumerate() {
        let ej = scale * ej[j];
        let lever = (*q - g).cross(&n2);
        for k in 0..3 {
            acc[3 + k] -= ej * lever[k];
        }
    }
}

/// exp[w0, w1, w2] and exp[w0, w1, w2, w_j] (j = 0, 1, 2) together by the
/// series of [`dd_series`], for |w_j| ≤ 1 (else `None`): the four share the
/// complete homogeneous sums h_m(w0, w1, w2), and h_m(w0, w1, w2, w_j) =
/// h_m(w0, w1, w2) + w_j·h_{m−1}(w0, w1, w2, w_j) adds the repeated point.
#[inline]
fn corner_series(w: &[Complex64; 3]) -> Option<(Complex64, [Complex64; 3])> {
    let reach = w.iter().map(|v| v.norm()).fold(0.0, f64::max);
    if reach > 1.0 {
        return None;
    }
    let terms = series_terms(reach);
    let mut h3 = [Complex64::new(0.0, 0.0); TERMS];
    h3[0] = Complex64::new(1.0, 0.0);
    for m in 1..terms {
        h3[m] = h3[m - 1] * w[0];
    }
    for wj in &w[1..] {
        for m in 1..terms {
            let prev = h3[m - 1];
            h3[m] += wj * prev;
        }
    }
    let sum = |h: &[Complex64; TERMS], n: usize| {
        let mut acc = Complex64::new(0.0, 0.0);
        for m in (0..terms).rev() {
            acc += h[m] * INV_FACTORIAL[m + n];
        }
        acc
    };
    let e = sum(&h3, 2);
    let ej = [0, 1, 2].map(|j| {
        let mut h4 = h3;
        for m in 1..terms {
            let prev = h4[m - 1];
            h4[m] += w[j] * prev;
        }
        sum(&h4, 3)
    });
    Some((e, ej))
}

/// The divided difference exp[z0, …, zn] (n ≤ 3), repeated points allowed.
///
/// Near the origin (every |z_j| ≤ 1) by its series Σ_m h_m(z)/(m + n)!, h_m
/// the complete homogeneous symmetric polynomials; otherwise as the corner
/// of the exponential of the bidiagonal matrix with the z_j on its diagonal
/// and ones above it (Opitz), by scaling and squaring.
pub fn exp_divided_difference(z: &[Complex64]) -> Complex64 {
    debug_assert!(!z.is_empty() && z.len() <= 4);
    let reach = z.iter().map(|v| v.norm()).fold(0.0, f64::max);
    if reach <= 1.0 {
        return dd_series(z, 1.0);
    }
    // exp(Z) = exp(Z/2^s)^(2^s); exp(Z/2^s) has entries 2^{−s(j−i)}·exp[w_i..w_j]
    // with w = z/2^s, each by the series.
    let s = reach.log2().ceil().max(0.0) as i32 + 1;
    let h = 0.5f64.powi(s);
    let n = z.len();
    let mut e = [[Complex64::new(0.0, 0.0); 4]; 4];
    for i in 0..n {
        for j in i..n {
            let w: Vec<Complex64> = z[i..=j].iter().map(|v| v * h).collect();
            e[i][j] = dd_series(&w, h.powi((j - i) as i32));
        }
    }
    for _ in 0..s {
        let mut sq = [[Complex64::new(0.0, 0.0); 4]; 4];
        for i in 0..n {
            for j in i..n {
                sq[i][j] = (i..=j).map(|l| e[i][l] * e[l][j]).sum();
            }
        }
        e = sq;
    }
    e[0][n - 1]
}

/// The most terms of the series ([`series_terms`] at |z| = 1).
const TERMS: usize = 24;

/// 1/k! for k < TERMS + 3.
const INV_FACTORIAL: [f64; TERMS + 3] = {
    let mut t = [1.0; TERMS + 3];
    let mut k = 1;
    while k < TERMS + 3 {
        t[k] = t[k - 1] / k as f64;
        k += 1;
    }
    t
};

/// The terms m < M of the series Σ_m h_m(z)/(m + n)! that count for
/// max|z_j| = `reach` ≤ 1: |h_m| ≤ C(m + n, n)·reach^m, so the m-th term is
/// at most reach^m/(m!·n!) while the sum is at least e^{−1}·cos(1)/n!
/// (the mean of exp over the simplex, whose exponent has real part ≥ −1
/// and argument within ±1): the first m with reach^m/m! ≤ 2^−60 bounds
/// the tail by about 5e-18 of the sum. At most [`TERMS`] (reach = 1 needs
/// 21).
fn series_terms(reach: f64) -> usize {
    let mut t = 1.0;
    let mut m = 0;
    while t > f64::EPSILON / 256.0 && m + 1 < TERMS {
        m += 1;
        t *= reach / m as f64;
    }
    m + 1
}

/// `factor`·exp[z0..zn] by its series, for |z_j| ≤ 1 (the terms that count
/// by [`series_terms`], at most [`TERMS`]).
fn dd_series(z: &[Complex64], factor: f64) -> Complex64 {
    let n = z.len() - 1;
    let reach = z.iter().map(|v| v.norm()).fold(0.0, f64::max);
    let terms = series_terms(reach.min(1.0));
    // h[m] = h_m(z0..zj), built one point at a time: multiplying the
    // generating function by 1/(1 − z_j t) gives h'_m = h_m + z_j·h'_{m−1}.
    let mut hm = [Complex64::new(0.0, 0.0); TERMS];
    hm[0] = Complex64::new(1.0, 0.0);
    for m in 1..terms {
        hm[m] = hm[m - 1] * z[0];
    }
    for zj in &z[1..] {
        for m in 1..terms {
            let prev = hm[m - 1];
            hm[m] += zj * prev;
        }
    }
    // Σ_m h_m/(m + n)!, summed from the smallest term.
    let mut acc = Complex64::new(0.0, 0.0);
    for m in (0..terms).rev() {
        acc += hm[m] * INV_FACTORIAL[m + n];
    }
    acc * factor
}

#[cfg(test)]
mod tests;
