//! The unperturbed separatrix of ẍ + R(x) = 0: the homoclinic loop of the
//! lower saddle (asymmetric R) or the heteroclinic connection ±x_s (equal
//! saddle energies), computed numerically as quadrature nodes along the orbit.
//!
//! On the orbit ẋ = h2 with h2² = 2(E_s − V(x)). Instead of integrating in τ
//! (which the saddle makes slow and unstable) every integral is mapped to a
//! variable in which the integrand is smooth:
//!
//! - between x = 0 and a saddle x_s, put x = x_s + δ, δ = −sgn(x_s)·U·e^{−σ}
//!   (U = |x_s|). With E_s − V = δ²·Q(δ), Q(δ) = −∫0^1 (1−t) R'(x_s + tδ) dt > 0,
//!   we get |h2| = |δ|√(2Q) and dτ = dσ/√(2Q): regular, and σ → ∞ is the
//!   saddle (τ → ∞). Q is evaluated without cancellation, so the slow
//!   approach to the saddle costs no accuracy;
//! - between the turning point x_t (V(x_t) = E_s) and 0, put x = x_t + Δq²,
//!   Δ = −x_t, E_s − V = Δq²·K(x), K = −⟨R⟩ over [x_t, x]: then
//!   |h2| = q√(2ΔK) and dτ = 2|Δ|/√(2ΔK) dq, regular at the turning point.
//!
//! Gauss–Legendre panels in σ and q then give the Melnikov integrals
//! ∫|h2|^k dτ and ∫h2·e^{iΩτ} dτ = ∫e^{iΩτ(x)} dx to round-off.

use crate::error::{Result, RollError};
use crate::model::Restoring;
use crate::numerics::bisect;
use crate::quadrature::gauss_legendre_unit;
use serde::{Deserialize, Serialize};

/// Which kind of separatrix the restoring curve has.
///
/// Serialised with the kind as a tag:
/// `{"kind":"heteroclinic","lower":-1.0,"upper":1.0}`,
/// `{"kind":"homoclinic","saddle":1.0,"turning":-0.5}`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum SeparatrixKind {
    /// A loop from the saddle x_s back to itself, turning at x_t.
    Homoclinic {
        /// The saddle x_s.
        saddle: f64,
        /// The turning point x_t on the other side of x = 0.
        turning: f64,
    },
    /// The connection between two saddles of equal energy, x− < 0 < x+.
    Heteroclinic {
        /// The saddle at negative x.
        lower: f64,
        /// The saddle at positive x.
        upper: f64,
    },
}

/// One quadrature node along the separatrix.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeparatrixNode {
    /// The time τ on the orbit (τ = 0 at x = 0 for a heteroclinic orbit,
    /// at the turning point for a homoclinic one).
    pub tau: f64,
    /// The position x = h1(τ).
    pub x: f64,
    /// The velocity h2(τ) = ẋ.
    pub h2: f64,
    /// The weight of dτ at this node.
    pub dtau: f64,
}

/// The separatrix of the unperturbed (ζ = F = B = 0) roll equation.
#[derive(Debug, Clone, PartialEq)]
pub struct Separatrix {
    /// Homoclinic or heteroclinic, with its saddles.
    pub kind: SeparatrixKind,
    /// The saddle energy E_s = V(x_s).
    pub energy: f64,
    /// Nodes of the half orbit τ ≥ 0 (homoclinic) or the whole orbit
    /// (heteroclinic, h2 > 0).
    pub nodes: Vec<SeparatrixNode>,
    /// Whether the orbit is `nodes` plus their mirror image τ → −τ,
    /// h2 → −h2 (homoclinic: h1 even, h2 odd in τ).
    pub mirrored: bool,
    /// The nodes with σ < [`SIGMA_TAIL`] as (τ, h2·dτ), for the forcing
    /// integral, which takes the rest from [`SaddleTail`]s.
    forcing_nodes: Vec<(f64, f64)>,
    /// The linearised approaches to the saddles beyond σ = [`SIGMA_TAIL`].
    pub tails: Vec<SaddleTail>,
}

/// The orbit's approach to a saddle x_s beyond a point (τ_a, δ_a = x − x_s):
/// there x − x_s = δ_a·e^{∓λ(τ − τ_a)}, λ = √(−R'(x_s)), with a relative
/// error O(δ_a) (|δ_a| ≈ |x_s|·e^{−18}, so below round-off).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SaddleTail {
    /// τ_a.
    pub tau: f64,
    /// δ_a.
    pub delta: f64,
    /// λ, the saddle's unstable eigenvalue.
    pub lambda: f64,
    /// +1 if the orbit reaches the saddle as τ → +∞, −1 if it leaves it at
    /// τ → −∞.
    pub time_dir: f64,
}

impl SaddleTail {
    /// ∫h2·e^{iΩτ} dτ over the tail, as (re, im): with h2 = ∓λ·δ,
    /// −λδ_a·e^{iΩτ_a}/(λ − iΩ) for τ ≥ τ_a, λδ_a·e^{iΩτ_a}/(λ + iΩ) for
    /// τ ≤ τ_a.
    pub fn forcing_integral(&self, omega: f64) -> (f64, f64) {
        let (s, c) = (omega * self.tau).sin_cos();
        // 1/(λ − i·d·Ω) = (λ + i·d·Ω)/(λ² + Ω²), d = time_dir.
        let d = self.time_dir;
        let den = self.lambda * self.lambda + omega * omega;
        let (gr, gi) = (self.lambda / den, d * omega / den);
        let k = -d * self.lambda * self.delta;
        (k * (c * gr - s * gi), k * (c * gi + s * gr))
    }
}

/// Panels of Gauss–Legendre points per unit σ and points per panel.
const SIGMA_PANEL: f64 = 0.5;
const PANEL_POINTS: usize = 10;
/// σ_max: the node amplitude e^{−σ} is below round-off beyond it.
const SIGMA_MAX: f64 = 38.0;
/// Beyond σ_tail the approach to the saddle is linear to round-off
/// (|δ| ≈ U·1.5e-8, the neglected terms O(δ²)), and the forcing integral
/// takes it in closed form ([`SaddleTail`]).
pub const SIGMA_TAIL: f64 = 18.0;
/// Points of the inner rules (exact for polynomial R up to degree 31).
const INNER_POINTS: usize = 16;

/// The first root of R on the ray from 0 in direction `dir` (±1) where R
/// changes sign, searched up to |x| = 20, polished by bisection.
fn first_root(r: &Restoring, dir: f64) -> Option<f64> {
    let step = 1e-3;
    let mut a = 0.0;
    let s0 = r.eval(dir * step).signum();
    let mut k = 1;
    while (k as f64) * step <= 20.0 {
        let b = dir * (k as f64 + 1.0) * step;
        if r.eval(b) == 0.0 {
            return Some(b);
        }
        if r.eval(b).signum() != s0 {
            let (lo, hi) = bisect(|m| r.eval(m).signum() == s0, a, b, 200);
            return Some(0.5 * (lo + hi));
        }
        a = b;
        k += 1;
    }
    None
}

/// The relative tolerance on R(0) = 0 against the curve's scale: a GZ
/// table's upright value is the rounding of a hydrostatic sum (1e-11 m on a
/// hull of GZ_max 0.5 m, relative 2e-11), far below this; a real upright
/// heeling moment (a list) is far above it.
pub const R0_TOLERANCE: f64 = 1e-9;

/// The curve's scale: max |R(x)| over |x| ≤ 1 (sampled at 201 points, both
/// ends included), at least |R'(0)|·1 to keep a vanishing curve's scale
/// positive.
fn restoring_scale(r: &Restoring) -> f64 {
    (0..=200)
        .map(|i| r.eval(-1.0 + 0.01 * f64::from(i)).abs())
        .fold(r.derivative(0.0).abs(), |a, v| if v > a { v } else { a })
}

impl Separatrix {
    /// Finds the saddles nearest to x = 0 and the separatrix through them.
    ///
    /// Requires R(0) = 0 to within [`R0_TOLERANCE`] of the curve's scale
    /// (max |R| over |x| ≤ 1), R'(0) > 0 (a stable upright position) and at
    /// least one saddle within |x| ≤ 20. Two saddles of equal energy
    /// (relative 1e-9) give the heteroclinic orbit; otherwise the lower
    /// saddle's homoclinic loop.
    pub fn new(r: &Restoring) -> Result<Self> {
        let d0 = r.derivative(0.0);
        if d0.is_nan() || d0 <= 0.0 {
            return Err(RollError::InvalidParameter {
                name: "restoring",
                reason: format!("need R'(0) > 0 (a stable upright equilibrium), got R'(0) = {d0}"),
            });
        }
        let (r0, scale) = (r.eval(0.0), restoring_scale(r));
        if r0.is_nan() || r0.abs() > R0_TOLERANCE * scale {
            return Err(RollError::InvalidParameter {
                name: "restoring",
                reason: format!(
                    "need R(0) = 0: |R(0)| = {:e} exceeds {R0_TOLERANCE:e} of the curve's scale max|R| = {scale:e} over |x| <= 1 (an upright heeling moment is the bias, not the restoring term)",
                    r0.abs()
                ),
            });
        }
        let up = first_root(r, 1.0);
        let down = first_root(r, -1.0);
        let e = |x: f64| r.potential(x);
        let kind = match (down, up) {
            (None, None) => {
                return Err(RollError::InvalidParameter {
                    name: "restoring",
                    reason:
                        "R has no saddle within |x| <= 20: no separatrix, no Melnikov threshold"
                            .into(),
                });
            }
            (Some(lo), Some(hi))
                if (e(lo) - e(hi)).abs() <= 1e-9 * e(lo).abs().max(e(hi).abs()) =>
            {
                SeparatrixKind::Heteroclinic {
                    lower: lo,
                    upper: hi,
                }
            }
            (lo, hi) => {
                let (saddle, other) = match (lo, hi) {
                    (Some(l), Some(h)) if e(l) < e(h) => (l, Some(h)),
                    (Some(l), Some(h)) => (h, Some(l)),
                    (Some(l), None) => (l, None),
                    (None, Some(h)) => (h, None),
                    (None, None) => unreachable!(),
                };
                let es = e(saddle);
                let dir = -saddle.signum();
                let limit = other.map_or(1e3, f64::abs);
                // Walk outward on the other side until V exceeds E_s.
                let mut a = 0.0;
                let mut b = dir * 1e-2;
                while e(b) < es {
                    a = b;
                    b *= 1.5;
                    if b.abs() > limit {
                        return Err(RollError::InvalidParameter {
                            name: "restoring",
                            reason: format!(
                                "the potential never reaches the saddle energy {es} on the far side"
                            ),
                        });
                    }
                }
                let (a, b) = bisect(|m| e(m) < es, a, b, 200);
                SeparatrixKind::Homoclinic {
                    saddle,
                    turning: 0.5 * (a + b),
                }
            }
        };
        let (gx, gw) = gauss_legendre_unit(INNER_POINTS);
        let (px, pw) = gauss_legendre_unit(PANEL_POINTS);
        let mut nodes = Vec::new();
        let mut forcing_nodes = Vec::new();
        let mut tails = Vec::new();
        let (energy, mirrored) = match kind {
            SeparatrixKind::Homoclinic { saddle, turning } => {
                let t0 = turning_segment(r, turning, &gx, &gw, &px, &pw, &mut nodes);
                forcing_nodes.extend(nodes.iter().map(|n| (n.tau, n.h2 * n.dtau)));
                let seg = Segment {
                    gx: &gx,
                    gw: &gw,
                    px: &px,
                    pw: &pw,
                };
                tails.push(seg.saddle(r, saddle, t0, 1.0, &mut nodes, &mut forcing_nodes));
                (e(saddle), true)
            }
            SeparatrixKind::Heteroclinic { lower, upper } => {
                let seg = Segment {
                    gx: &gx,
                    gw: &gw,
                    px: &px,
                    pw: &pw,
                };
                tails.push(seg.saddle(r, upper, 0.0, 1.0, &mut nodes, &mut forcing_nodes));
                tails.push(seg.saddle(r, lower, 0.0, -1.0, &mut nodes, &mut forcing_nodes));
                (0.5 * (e(lower) + e(upper)), false)
            }
        };
        if tails.iter().any(|t| t.lambda.is_nan() || t.lambda <= 0.0) {
            return Err(RollError::InvalidParameter {
                name: "restoring",
                reason: "a degenerate saddle (R'(x_s) = 0): no exponential approach".into(),
            });
        }
        Ok(Self {
            kind,
            energy,
            nodes,
            mirrored,
            forcing_nodes,
            tails,
        })
    }

    /// The orbit's integral ∫|h2|^k dτ over −∞ < τ < ∞.
    pub fn moment(&self, k: i32) -> f64 {
        let s: f64 = self.nodes.iter().map(|n| n.h2.abs().powi(k) * n.dtau).sum();
        if self.mirrored { 2.0 * s } else { s }
    }

    /// |∫h2(τ)·e^{iΩτ} dτ|, the forcing's amplitude in the Melnikov function
    /// (its phase is absorbed by the free phase τ0).
    pub fn forcing_amplitude(&self, omega: f64) -> f64 {
        let (mut c, mut s) = (0.0, 0.0);
        for t in &self.tails {
            let (tc, ts) = t.forcing_integral(omega);
            c += tc;
            s += ts;
        }
        if self.mirrored {
            // h2 odd: ∫h2 e^{iΩτ} = 2i ∫0^∞ h2 sin Ωτ dτ.
            for &(tau, w) in &self.forcing_nodes {
                s += (omega * tau).sin() * w;
            }
            2.0 * s.abs()
        } else {
            for &(tau, w) in &self.forcing_nodes {
                let (sn, cs) = (omega * tau).sin_cos();
                c += cs * w;
                s += sn * w;
            }
            c.hypot(s)
        }
    }

    /// The net change of x along the orbit, ∫h2 dτ (0 for a homoclinic loop,
    /// x+ − x− for the heteroclinic orbit).
    pub fn displacement(&self) -> f64 {
        match self.kind {
            SeparatrixKind::Homoclinic { .. } => 0.0,
            SeparatrixKind::Heteroclinic { lower, upper } => upper - lower,
        }
    }
}

/// The integration matrix S of the rule's nodes on [0, 1]:
/// ∫0^{x_i} p(t) dt = Σ_j S_ij p(x_j) for polynomials p of degree < n.
fn integration_matrix(px: &[f64]) -> Vec<Vec<f64>> {
    let n = px.len();
    let (gx, gw) = gauss_legendre_unit(n);
    let lagrange = |j: usize, t: f64| {
        (0..n)
            .filter(|&k| k != j)
            .fold(1.0, |a, k| a * (t - px[k]) / (px[j] - px[k]))
    };
    (0..n)
        .map(|i| {
            (0..n)
                .map(|j| {
                    px[i]
                        * gx.iter()
                            .zip(&gw)
                            .map(|(&t, &w)| w * lagrange(j, px[i] * t))
                            .sum::<f64>()
                })
                .collect()
        })
        .collect()
}

/// Q(δ) = −∫0^1 (1−t)·R'(x_s + tδ) dt, so that E_s − V(x_s + δ) = δ²·Q(δ).
fn q_of(r: &Restoring, xs: f64, delta: f64, gx: &[f64], gw: &[f64]) -> f64 {
    -gx.iter()
        .zip(gw)
        .map(|(&t, &w)| w * (1.0 - t) * r.derivative(xs + t * delta))
        .sum::<f64>()
}

/// K(x) = −⟨R⟩ over [x_t, x], so that E_s − V(x) = (x − x_t)·K·sgn... (see module doc).
fn k_of(r: &Restoring, xt: f64, x: f64, gx: &[f64], gw: &[f64]) -> f64 {
    -gx.iter()
        .zip(gw)
        .map(|(&t, &w)| w * r.eval(xt + t * (x - xt)))
        .sum::<f64>()
}

/// Nodes from the turning point x_t (τ = 0) to x = 0; returns the time at 0.
fn turning_segment(
    r: &Restoring,
    xt: f64,
    gx: &[f64],
    gw: &[f64],
    px: &[f64],
    pw: &[f64],
    out: &mut Vec<SeparatrixNode>,
) -> f64 {
    let delta = -xt; // x = x_t + Δq², q ∈ [0, 1]
    let panels = 16;
    let h = 1.0 / panels as f64;
    // dτ/dq = 2|Δ| / √(2ΔK) with ΔK > 0.
    let dtau_dq = |q: f64| {
        let x = xt + delta * q * q;
        let kappa = (delta * k_of(r, xt, x, gx, gw)).max(1e-300);
        2.0 * delta.abs() / (2.0 * kappa).sqrt()
    };
    let sm = integration_matrix(px);
    let mut tau0 = 0.0;
    let mut g = vec![0.0; px.len()];
    for p in 0..panels {
        let a = p as f64 * h;
        for (gj, &sj) in g.iter_mut().zip(px) {
            *gj = dtau_dq(a + sj * h);
        }
        for (i, (&s, &w)) in px.iter().zip(pw).enumerate() {
            let q = a + s * h;
            // τ(q) = τ(a) + ∫_a^q dτ/dq, by the panel's integration matrix.
            let tau = tau0 + h * sm[i].iter().zip(&g).map(|(a, b)| a * b).sum::<f64>();
            let x = xt + delta * q * q;
            let kappa = (delta * k_of(r, xt, x, gx, gw)).max(0.0);
            let h2 = delta.signum() * q * (2.0 * kappa).sqrt();
            out.push(SeparatrixNode {
                tau,
                x,
                h2,
                dtau: w * h * g[i],
            });
        }
        tau0 += h * pw.iter().zip(&g).map(|(a, b)| a * b).sum::<f64>();
    }
    tau0
}

/// The quadrature rules of the segments: the inner rule (gx, gw) and the
/// panel rule (px, pw), on [0, 1].
struct Segment<'a> {
    gx: &'a [f64],
    gw: &'a [f64],
    px: &'a [f64],
    pw: &'a [f64],
}

impl Segment<'_> {
    /// Nodes from x = 0 (time τ0) to the saddle x_s; `time_dir` = +1 if the
    /// orbit runs from 0 to x_s as τ increases, −1 if it comes from x_s.
    /// Nodes with σ < [`SIGMA_TAIL`] also go to `near` as (τ, h2·dτ); the
    /// linearised tail from there on is returned.
    fn saddle(
        &self,
        r: &Restoring,
        xs: f64,
        tau0: f64,
        time_dir: f64,
        out: &mut Vec<SeparatrixNode>,
        near: &mut Vec<(f64, f64)>,
    ) -> SaddleTail {
        let (gx, gw, px, pw) = (self.gx, self.gw, self.px, self.pw);
        let u0 = xs.abs();
        let sgn = xs.signum();
        let delta_of = |sigma: f64| -sgn * u0 * (-sigma).exp();
        let panels = (SIGMA_MAX / SIGMA_PANEL).ceil() as usize;
        let tail_panel = (SIGMA_TAIL / SIGMA_PANEL).round() as usize;
        let sm = integration_matrix(px);
        let mut t = 0.0;
        let mut g = vec![0.0; px.len()];
        let mut qv = vec![0.0; px.len()];
        let mut tail = SaddleTail {
            tau: tau0,
            delta: 0.0,
            lambda: (-r.derivative(xs)).max(0.0).sqrt(),
            time_dir,
        };
        for p in 0..panels {
            let a = p as f64 * SIGMA_PANEL;
            if p == tail_panel {
                tail.tau = tau0 + time_dir * t;
                tail.delta = delta_of(a);
            }
            for ((gj, qj), &sj) in g.iter_mut().zip(qv.iter_mut()).zip(px) {
                *qj = q_of(r, xs, delta_of(a + sj * SIGMA_PANEL), gx, gw);
                *gj = 1.0 / (2.0 * qj.max(1e-300)).sqrt();
            }
            for (i, (&s, &w)) in px.iter().zip(pw).enumerate() {
                let sigma = a + s * SIGMA_PANEL;
                let ti = t + SIGMA_PANEL * sm[i].iter().zip(&g).map(|(a, b)| a * b).sum::<f64>();
                let delta = delta_of(sigma);
                // Moving towards x_s (forward time) means ẋ has the sign of x_s.
                let h2 = time_dir * sgn * delta.abs() * (2.0 * qv[i].max(0.0)).sqrt();
                let node = SeparatrixNode {
                    tau: tau0 + time_dir * ti,
                    x: xs + delta,
                    h2,
                    dtau: w * SIGMA_PANEL * g[i],
                };
                if p < tail_panel {
                    near.push((node.tau, node.h2 * node.dtau));
                }
                out.push(node);
            }
            t += SIGMA_PANEL * pw.iter().zip(&g).map(|(a, b)| a * b).sum::<f64>();
        }
        tail
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Polynomial;

    #[test]
    fn escape_separatrix_matches_the_sech_squared_orbit() {
        // x = 1 − (3/2) sech²(τ/2): derived by hand from ẍ = x² − x, E_s = 1/6.
        let s = Separatrix::new(&Restoring::Polynomial(Polynomial::escape())).unwrap();
        match s.kind {
            SeparatrixKind::Homoclinic { saddle, turning } => {
                assert!((saddle - 1.0).abs() < 1e-14);
                assert!((turning + 0.5).abs() < 1e-14);
            }
            _ => panic!("expected homoclinic"),
        }
        for n in &s.nodes {
            let c = 1.0 / (0.5 * n.tau).cosh();
            let x = 1.0 - 1.5 * c * c;
            let h2 = 1.5 * c * c * (0.5 * n.tau).tanh();
            // τ at the nodes comes from the panels' integration matrices
            // (~1e-10); the Melnikov integrals are checked to 1e-10 relative.
            assert!(
                (n.x - x).abs() < 1e-9,
                "tau={} x={} exact={}",
                n.tau,
                n.x,
                x
            );
            assert!((n.h2 - h2).abs() < 1e-9);
        }
        // ∫h2² dτ = 6/5 (by hand: (9/2)∫(w² − w⁴) dw over [−1, 1]).
        assert!((s.moment(2) - 1.2).abs() < 1e-13);
    }

    #[test]
    fn cubic_separatrix_is_tanh() {
        let s = Separatrix::new(&Restoring::Polynomial(Polynomial::symmetric_cubic())).unwrap();
        assert!(matches!(s.kind, SeparatrixKind::Heteroclinic { .. }));
        for n in &s.nodes {
            let x = (n.tau / 2f64.sqrt()).tanh();
            assert!((n.x - x).abs() < 1e-9);
        }
        assert!((s.moment(2) - 2.0 * 2f64.sqrt() / 3.0).abs() < 1e-13);
    }

    #[test]
    fn closed_form_tails_match_the_full_quadrature() {
        // The forcing integral with the linearised tails beyond σ = 18 must
        // equal the plain sum over every node out to σ = 38.
        for r in [
            Restoring::Polynomial(Polynomial::escape()),
            Restoring::Polynomial(Polynomial::symmetric_cubic()),
            Restoring::Polynomial(Polynomial::seventh_order(1.5, 1.0).unwrap()),
        ] {
            let s = Separatrix::new(&r).unwrap();
            for k in 1..=30 {
                let w = 0.1 * k as f64;
                let (mut c, mut si) = (0.0, 0.0);
                for n in &s.nodes {
                    c += (w * n.tau).cos() * n.h2 * n.dtau;
                    si += (w * n.tau).sin() * n.h2 * n.dtau;
                }
                let full = if s.mirrored {
                    2.0 * si.abs()
                } else {
                    c.hypot(si)
                };
                let fast = s.forcing_amplitude(w);
                assert!(
                    (fast - full).abs() <= 1e-13 * full,
                    "Omega={w}: {fast} vs {full}"
                );
            }
        }
    }

    #[test]
    fn kinds_serialise_as_tagged_json() {
        let c = Separatrix::new(&Restoring::Polynomial(Polynomial::symmetric_cubic())).unwrap();
        let v = serde_json::to_value(c.kind).unwrap();
        assert_eq!(v["kind"], "heteroclinic");
        assert!((v["lower"].as_f64().unwrap() + 1.0).abs() < 1e-12);
        assert!((v["upper"].as_f64().unwrap() - 1.0).abs() < 1e-12);
        let e = Separatrix::new(&Restoring::Polynomial(Polynomial::escape())).unwrap();
        let json = serde_json::to_string(&e.kind).unwrap();
        assert!(
            json.starts_with(r#"{"kind":"homoclinic","saddle":"#),
            "{json}"
        );
        assert_eq!(
            serde_json::from_str::<SeparatrixKind>(&json).unwrap(),
            e.kind
        );
        // The other kinds a report carries are plain names.
        use crate::wedge::ResponseMethod;
        for (m, name) in [
            (ResponseMethod::HarmonicBalance(1), "\"hb\""),
            (ResponseMethod::HarmonicBalance(7), "\"hb-7\""),
            (ResponseMethod::Shooting, "\"shooting\""),
        ] {
            assert_eq!(serde_json::to_string(&m).unwrap(), name);
            assert_eq!(serde_json::from_str::<ResponseMethod>(name).unwrap(), m);
        }
        assert!(serde_json::from_str::<ResponseMethod>("\"hb-0\"").is_err());
        let kinds = serde_json::to_string(&[
            crate::locus::LocusKind::Fold,
            crate::locus::LocusKind::Flip,
            crate::locus::LocusKind::Pitchfork,
        ])
        .unwrap();
        assert_eq!(kinds, r#"["fold","flip","pitchfork"]"#);
        let inst = crate::harmonic_balance::Instability::Flip;
        assert_eq!(serde_json::to_string(&inst).unwrap(), "\"flip\"");
        assert_eq!(inst.to_string(), "flip");
        let ev = crate::continuation::BranchEventKind::Instability;
        assert_eq!(serde_json::to_string(&ev).unwrap(), "\"instability\"");
        assert_eq!(ev.to_string(), "instability");
    }

    #[test]
    fn no_saddle_is_an_error() {
        let hard = Restoring::Polynomial(Polynomial::new(vec![0.0, 1.0, 0.0, 1.0]).unwrap());
        assert!(Separatrix::new(&hard).is_err());
    }
}
