//! Ω1 and Ω2 of the area criteria taken where a capsize curve crosses the
//! breaking-wave line, as [SCT] suggests.
//!
//! Waves break at H/λ = 1/7, i.e. at F_b(Ω) = (π·r/7)·Ω²/φ_v
//! ([`WaveScale::breaking_f`], r = 1, the assumption of [SCT]): in wave
//! slope the line Ak_b = π/7 for every Ω. A curve F(Ω) below F_b is a
//! capsize in waves that exist; the band is the stretch around the curve's
//! lowest point where it lies below the line:
//!
//! - Ω1 is the crossing F(Ω) = F_b(Ω) nearest below the curve's lowest
//!   point Ω*, Ω2 the one nearest above it, searched within the given
//!   [Ω_min, Ω_max];
//! - a side with no crossing there (the curve stays below the line up to
//!   the end, or, with the lowest point itself above the line, no band at
//!   all) keeps the given limit, and the [`Band`] says so.
//!
//! The Melnikov crossings are solved on the Melnikov threshold itself
//! (bisection to 1e-13 in Ω, bracketed by the design's Ω grid); the
//! wedge's, on the piecewise-linear interpolant of Ak_w along the grid
//! (its boundary points, gaps left out), and its area is that
//! interpolant's integral over [Ω1, Ω2].

use crate::error::{CapsizeError, Result};
use crate::waves::WaveScale;
use capsize_roll::melnikov::Melnikov;
use capsize_roll::ship::wave_slope;
use serde::{Deserialize, Serialize};

/// Where the area criteria's [Ω1, Ω2] come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OmegaBand {
    /// The given [Ω_min, Ω_max].
    #[default]
    Given,
    /// Per design and per curve, where the curve crosses the breaking-wave
    /// line (falling back to the given limit on a side with no crossing).
    Breaking,
}

impl std::str::FromStr for OmegaBand {
    type Err = CapsizeError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "given" => Ok(Self::Given),
            "breaking" => Ok(Self::Breaking),
            _ => Err(CapsizeError::InvalidParameter {
                name: "omega_band",
                reason: format!("expected given or breaking, got {s:?}"),
            }),
        }
    }
}

/// The band [Ω1, Ω2] of one curve's area.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Band {
    /// Ω1.
    pub omega1: f64,
    /// Ω2.
    pub omega2: f64,
    /// Whether Ω1 is a breaking-line crossing (else the given Ω_min).
    pub omega1_breaking: bool,
    /// Whether Ω2 is a breaking-line crossing (else the given Ω_max).
    pub omega2_breaking: bool,
}

impl Band {
    /// The band in words, naming any side that fell back to the given band.
    pub fn describe(&self) -> String {
        let side = |b: bool| {
            if b {
                "breaking crossing"
            } else {
                "given, no crossing"
            }
        };
        format!(
            "[{:.5} ({}), {:.5} ({})]",
            self.omega1,
            side(self.omega1_breaking),
            self.omega2,
            side(self.omega2_breaking)
        )
    }
}

/// The breaking line of the scaled model of [SCT] (r = 1) at φ_v (rad).
fn scale(phi_v: f64) -> Result<WaveScale> {
    WaveScale::new(1.0, phi_v, 1.0)
}

/// Bisection of a sign change of `g` on [a, b] (g(a)·g(b) ≤ 0).
fn bisect(g: impl Fn(f64) -> Result<f64>, mut a: f64, mut b: f64) -> Result<f64> {
    let mut ga = g(a)?;
    if ga == 0.0 {
        return Ok(a);
    }
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if m <= a || m >= b || b - a <= 1e-13 {
            break;
        }
        let gm = g(m)?;
        if gm == 0.0 {
            return Ok(m);
        }
        if (gm < 0.0) == (ga < 0.0) {
            (a, ga) = (m, gm);
        } else {
            b = m;
        }
    }
    Ok(0.5 * (a + b))
}

/// The crossings of g = F − F_b nearest below and above `i_low` along the
/// grid values `g` (the bracketing grid intervals), refined by `refine`.
fn nearest_crossings(
    omegas: &[f64],
    g: &[f64],
    i_low: usize,
    refine: impl Fn(f64, f64) -> Result<f64>,
) -> Result<(Option<f64>, Option<f64>)> {
    // Below the line at the lowest point, else no band at all.
    if g[i_low] >= 0.0 {
        return Ok((None, None));
    }
    let below = (0..i_low)
        .rev()
        .find(|&k| g[k] >= 0.0)
        .map(|k| refine(omegas[k], omegas[k + 1]))
        .transpose()?;
    let above = (i_low + 1..omegas.len())
        .find(|&k| g[k] >= 0.0)
        .map(|k| refine(omegas[k - 1], omegas[k]))
        .transpose()?;
    Ok((below, above))
}

fn band(lo: f64, hi: f64, (b, a): (Option<f64>, Option<f64>)) -> Band {
    Band {
        omega1: b.unwrap_or(lo),
        omega2: a.unwrap_or(hi),
        omega1_breaking: b.is_some(),
        omega2_breaking: a.is_some(),
    }
}

/// The Melnikov curve's band on the grid `omegas` (ascending, from the
/// given Ω_min to Ω_max) and its area ∫Ak_M dΩ over it
/// ([`Melnikov::criterion2`]): the crossings of F_M(Ω) = F_b(Ω) nearest the
/// lowest grid point of Ak_M, each refined by bisection on F_M − F_b.
pub fn melnikov_band(mel: &Melnikov, omegas: &[f64], phi_v: f64) -> Result<(Band, f64)> {
    let sc = scale(phi_v)?;
    let g = |w: f64| -> Result<f64> { Ok(mel.threshold(w)? - sc.breaking_f(w)) };
    let gs = omegas.iter().map(|&w| g(w)).collect::<Result<Vec<_>>>()?;
    let aks = omegas
        .iter()
        .zip(&gs)
        .map(|(&w, &gv)| wave_slope(gv + sc.breaking_f(w), w, phi_v));
    let i_low = argmin(aks);
    let (lo, hi) = ends(omegas)?;
    let b = band(
        lo,
        hi,
        nearest_crossings(omegas, &gs, i_low, |a, b| bisect(g, a, b))?,
    );
    let area = mel.criterion2(b.omega1, b.omega2, phi_v)?;
    Ok((b, area))
}

/// A wedge's band, from its grid points (Ω, F_w) (gaps left out, as
/// [`capsize_roll::wedge::Wedge::area`] leaves them), and the area under
/// the piecewise-linear Ak_w over it; None without two points.
pub fn wedge_band(
    points: &[(f64, f64)],
    lo: f64,
    hi: f64,
    phi_v: f64,
) -> Result<Option<(Band, f64)>> {
    if points.len() < 2 {
        return Ok(None);
    }
    let sc = scale(phi_v)?;
    let omegas: Vec<f64> = points.iter().map(|p| p.0).collect();
    let aks: Vec<f64> = points
        .iter()
        .map(|&(w, f)| wave_slope(f, w, phi_v))
        .collect();
    // In Ak the line is flat: the crossings of the interpolant of Ak_w.
    let gs: Vec<f64> = points
        .iter()
        .zip(&aks)
        .map(|(&(w, _), ak)| ak - wave_slope(sc.breaking_f(w), w, phi_v))
        .collect();
    let i_low = argmin(aks.iter().copied());
    // The linear interpolant's zero in a bracketing interval.
    let at = |a: f64, b: f64| -> Result<f64> {
        let k = omegas.iter().position(|&w| w == a).unwrap_or(0);
        let (g0, g1) = (gs[k], gs[k + 1]);
        Ok(if g0 == g1 {
            a
        } else {
            a + g0 / (g0 - g1) * (b - a)
        })
    };
    let b = band(lo, hi, nearest_crossings(&omegas, &gs, i_low, at)?);
    Ok(Some((b, linear_area(&omegas, &aks, b.omega1, b.omega2))))
}

/// ∫ over [w1, w2] of the piecewise-linear interpolant of (xs, ys).
pub fn linear_area(xs: &[f64], ys: &[f64], w1: f64, w2: f64) -> f64 {
    let mut s = 0.0;
    for k in 0..xs.len().saturating_sub(1) {
        let (x0, x1) = (xs[k], xs[k + 1]);
        let (a, b) = (x0.max(w1), x1.min(w2));
        if b <= a || x1 <= x0 {
            continue;
        }
        let y = |x: f64| ys[k] + (ys[k + 1] - ys[k]) * (x - x0) / (x1 - x0);
        s += 0.5 * (b - a) * (y(a) + y(b));
    }
    s
}

fn argmin(v: impl Iterator<Item = f64>) -> usize {
    v.enumerate()
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map_or(0, |p| p.0)
}

fn ends(omegas: &[f64]) -> Result<(f64, f64)> {
    match (omegas.first(), omegas.last()) {
        (Some(&a), Some(&b)) if a < b => Ok((a, b)),
        _ => Err(CapsizeError::InvalidParameter {
            name: "Omega grid",
            reason: "needs at least two ascending points".into(),
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_area_is_exact_on_a_line_and_clips() {
        let xs = [0.0, 1.0, 2.0, 3.0];
        let ys = [1.0, 2.0, 3.0, 4.0];
        // ∫_{0.5}^{2.25} (1 + x) dx = [x + x²/2].
        let f = |x: f64| x + 0.5 * x * x;
        assert!((linear_area(&xs, &ys, 0.5, 2.25) - (f(2.25) - f(0.5))).abs() < 1e-14);
        assert!((linear_area(&xs, &ys, -1.0, 9.0) - (f(3.0) - f(0.0))).abs() < 1e-14);
    }

    #[test]
    fn omega_band_parses() {
        assert_eq!("given".parse::<OmegaBand>().unwrap(), OmegaBand::Given);
        assert_eq!(
            "breaking".parse::<OmegaBand>().unwrap(),
            OmegaBand::Breaking
        );
        assert!("x".parse::<OmegaBand>().is_err());
    }
}
