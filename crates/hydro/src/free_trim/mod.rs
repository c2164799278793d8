//! GZ curves of a freely floating hull, balanced longitudinally at every
//! heel about a chosen reference axis [P §4].
//!
//! The ship frame of the initial waterplane has i' = (cos θ0, 0, sin θ0),
//! j' = (0, 1, 0), k' = (−sin θ0, 0, cos θ0) for an initial trim θ0, and the
//! wind screen turns it by the azimuth ψ about k': i'' = i' cos ψ + j' sin ψ,
//! j'' = −i' sin ψ + j' cos ψ. Each reference axis gives the waterplane
//! normal n and the rotation axis e from the heel η (the angle of rotation)
//! and a trim angle τ found by balancing:
//!
//! | axis | heel η, trim τ | n | e |
//! |---|---|---|---|
//! | x' | φ', Θ' | k₁ cos Θ' − i'' sin Θ', k₁ = k' cos φ' − j'' sin φ' | e₂ × n, e₂ = j'' cos φ' + k' sin φ' |
//! | y | ϕ', θ' | k₂ cos ϕ' − j'' sin ϕ', k₂ = k' cos θ' − i'' sin θ' | e₁ = i'' cos θ' + k' sin θ' |
//! | z' | α', ϑ' (Ψ = ψ + ϑ') | i' sin α' sin Ψ − j' sin α' cos Ψ + k' cos α' | w = i' cos Ψ + j' sin Ψ |
//!
//! With r = B − G, the balance is l_e = e·r = 0 at V = V0; then
//! GZ = e·(r × n) and BZ = −r·n. At constant volume dB = −I_F·dn/V, so
//! dl_e/dτ = (de/dτ)·r − e·I_F·(dn/dτ)/V: Newton's derivative, analytic.
//! Since dBZ/dτ = −r·dn/dτ and dn/dτ ∥ e, the balance is a minimum of the
//! potential energy (stable) when H_L = −(e·dn/dτ)·(dl_e/dτ)/|dn/dτ|² > 0;
//! H_L is the longitudinal metacentric height for the reference axis. A heel
//! with no stable root of l_e is reported as unbalanced (fading stability).

use crate::equilibrium::Loading;
use crate::error::{HydroError, Result, finite};
use crate::gz::{GzSummary, check_heels, dynamic_arm, summarise};
use crate::hull::Hull;
use crate::hydrostatics::Submerged;
use crate::math::Vec3;
use crate::waterplane::Waterplane;
use serde::{Deserialize, Serialize};

mod azimuth;
mod balance;
mod curve;

pub use azimuth::{AzimuthScan, RootKind, ScanRoot};
#[cfg(test)]
pub(crate) use balance::residual_jacobian;
pub(crate) use balance::{Calm, Slope, Water};
pub use curve::BalanceStart;

/// The reference axis about which the hull is balanced.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Axis {
    /// Fixed trim θ0 (level keel when θ0 = 0): no balancing.
    Fixed,
    /// x': the vertical frame station ("engineering" vertical trimming).
    X,
    /// y: the trace of water in the plane of symmetry (or wind screen).
    Y,
    /// z': the trace of water in the initial waterplane; its curve is the
    /// GZ curve of minimum stability.
    Z,
}

impl std::str::FromStr for Axis {
    type Err = HydroError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "fixed" => Ok(Self::Fixed),
            "x" | "x'" => Ok(Self::X),
            "y" => Ok(Self::Y),
            "z" | "z'" => Ok(Self::Z),
            _ => Err(HydroError::InvalidParameter {
                name: "axis",
                reason: format!("expected fixed, x, y or z, got {s:?}"),
            }),
        }
    }
}

/// The orientation algebra of one reference axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Orientation {
    /// The reference axis.
    pub axis: Axis,
    /// Initial trim θ0 (rad, positive by the bow).
    pub theta0: f64,
    /// Azimuth ψ of the wind screen (rad, anticlockwise).
    pub psi: f64,
}

/// n, e and their derivatives with respect to the trim angle τ.
#[derive(Debug, Clone, Copy)]
pub struct AxisFrame {
    /// Waterplane normal (unit, out of the water).
    pub n: Vec3,
    /// Rotation axis (unit).
    pub e: Vec3,
    /// ∂n/∂τ.
    pub dn: Vec3,
    /// ∂e/∂τ.
    pub de: Vec3,
}

impl Orientation {
    /// The initial frame (i'', j'', k').
    fn base(&self) -> (Vec3, Vec3, Vec3) {
        let (s0, c0) = self.theta0.sin_cos();
        let i1 = Vec3::new(c0, 0.0, s0);
        let j1 = Vec3::y();
        let k1 = Vec3::new(-s0, 0.0, c0);
        let (sp, cp) = self.psi.sin_cos();
        (i1 * cp + j1 * sp, -i1 * sp + j1 * cp, k1)
    }

    /// (∂n/∂η, ∂e/∂η) at heel η and trim τ (rad), by central differences
    /// of [`Orientation::frame`] over η ± 1e-6 (the closed form's error,
    /// O(1e-12) and round-off over 1e-6, is far below what a Newton step or
    /// a predictor's tangent needs).
    pub fn frame_eta(&self, eta: f64, tau: f64) -> (Vec3, Vec3) {
        let h = 1e-6;
        let (fp, fm) = (self.frame(eta + h, tau), self.frame(eta - h, tau));
        ((fp.n - fm.n) / (2.0 * h), (fp.e - fm.e) / (2.0 * h))
    }

    /// n and e at heel η and trim τ (rad), with their τ-derivatives.
    pub fn frame(&self, eta: f64, tau: f64) -> AxisFrame {
        let (i2, j2, k1) = self.base();
        let (se, ce) = eta.sin_cos();
        let (st, ct) = tau.sin_cos();
        match self.axis {
            Axis::X => {
                let e2 = j2 * ce + k1 * se;
                let kk = k1 * ce - j2 * se;
                let n = kk * ct - i2 * st;
                let dn = -kk * st - i2 * ct;
                AxisFrame {
                    n,
                    e: e2.cross(&n),
                    dn,
                    de: e2.cross(&dn),
                }
            }
            Axis::Y => {
                let e1 = i2 * ct + k1 * st;
                let kk = k1 * ct - i2 * st;
                let dkk = -k1 * st - i2 * ct;
                AxisFrame {
                    n: kk * ce - j2 * se,
                    e: e1,
                    dn: dkk * ce,
                    de: -i2 * st + k1 * ct,
                }
            }
            Axis::Z => {
                // Ψ = ψ + τ measured from i' (not i''): rebuild from i', j'.
                let (s0, c0) = self.theta0.sin_cos();
                let i1 = Vec3::new(c0, 0.0, s0);
                let j1 = Vec3::y();
                let (sp, cp) = (self.psi + tau).sin_cos();
                let w = i1 * cp + j1 * sp;
                let dw = -i1 * sp + j1 * cp;
                let n = i1 * (se * sp) - j1 * (se * cp) + k1 * ce;
                let dn = i1 * (se * cp) + j1 * (se * sp);
                AxisFrame {
                    n,
                    e: w,
                    dn,
                    de: dw,
                }
            }
            Axis::Fixed => {
                // Heel about the trace of water in the plane of symmetry at
                // the fixed trim θ0; τ plays no part.
                let n = Waterplane::normal_at(eta, self.theta0);
                let plane = Waterplane { n, c: 0.0 };
                let (xi, _) = plane.frame();
                AxisFrame {
                    n,
                    e: xi,
                    dn: Vec3::zeros(),
                    de: Vec3::zeros(),
                }
            }
        }
    }
}

/// One point of a free-trim GZ curve. Quantities that exist only where the
/// hull balances are `None` at unbalanced points.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct FreeTrimPoint {
    /// Heel η (deg): the angle of rotation about the reference axis.
    pub heel_deg: f64,
    /// Whether the hull balances longitudinally here (|l_e| ≤ 1e-10 m with H_L > 0).
    pub balanced: bool,
    /// Righting arm GZ = e·(r × n) (m).
    pub gz_m: Option<f64>,
    /// l_e = e·r at the reported trim (m); at an unbalanced point, the
    /// smallest |l_e| found.
    pub le_m: f64,
    /// The trim (or twist) angle τ of the reference axis (deg).
    pub trim_deg: Option<f64>,
    /// Dynamic arm l_d (m·rad), integrated over the balanced run from 0.
    pub ld_mrad: Option<f64>,
    /// BZ = −r·n (m).
    pub bz_m: Option<f64>,
    /// The analytical heel φ (deg) of the waterplane.
    pub analytic_heel_deg: Option<f64>,
    /// The analytical trim θ (deg).
    pub analytic_trim_deg: Option<f64>,
    /// The angle χ between the axis of floatation f and e (deg):
    /// tan χ = D''/J_η'' in the frame (e, n × e).
    pub chi_deg: Option<f64>,
    /// The transverse metacentric radius J_T/V, J_T = J_ξ'' − D''²/J_η'' (m).
    pub bmt_m: Option<f64>,
    /// The longitudinal metacentric height H_L for the reference axis (m).
    pub hl_m: Option<f64>,
    /// Draught at the origin (m), while |φ| < 90°.
    pub draft_m: Option<f64>,
}

impl FreeTrimPoint {
    /// Whether the point lies on the curve about `axis`: it balances, or
    /// the trim is fixed (a fixed-trim curve is defined at every heel).
    pub fn on_curve(&self, axis: Axis) -> bool {
        self.balanced || axis == Axis::Fixed
    }
}

/// A free-trim GZ curve.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct FreeTrimCurve {
    /// The reference axis.
    pub axis: Axis,
    /// Initial trim θ0 (deg).
    pub initial_trim_deg: f64,
    /// Azimuth ψ (deg).
    pub azimuth_deg: f64,
    /// The points in the order of the heels asked for.
    pub points: Vec<FreeTrimPoint>,
    /// Summary over the balanced run through zero heel.
    pub summary: GzSummary,
    /// The heel intervals (deg) where no balance exists.
    pub unbalanced_intervals_deg: Vec<[f64; 2]>,
}

/// A free-trim point as a row of a table of curves (`capsize gz --axis
/// ... --csv`): the axis leads when several curves share the table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FreeTrimRow {
    /// The reference axis, in a table of several axes.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub axis: Option<Axis>,
    /// Heel η (deg).
    pub heel_deg: f64,
    /// GZ (m).
    pub gz_m: Option<f64>,
    /// The trim τ of the reference axis (deg).
    pub trim_deg: Option<f64>,
    /// l_d (m·rad).
    pub ld_mrad: Option<f64>,
    /// l_e (m).
    pub le_m: f64,
    /// BZ (m).
    pub bz_m: Option<f64>,
    /// H_L (m).
    pub hl_m: Option<f64>,
    /// χ (deg).
    pub chi_deg: Option<f64>,
    /// 1 when the hull balances, else 0.
    pub balanced: u8,
}

impl FreeTrimCurve {
    /// The points as rows, each naming the axis when `with_axis`.
    pub fn rows(&self, with_axis: bool) -> Vec<FreeTrimRow> {
        self.points
            .iter()
            .map(|p| FreeTrimRow {
                axis: with_axis.then_some(self.axis),
                heel_deg: p.heel_deg,
                gz_m: p.gz_m,
                trim_deg: p.trim_deg,
                ld_mrad: p.ld_mrad,
                le_m: p.le_m,
                bz_m: p.bz_m,
                hl_m: p.hl_m,
                chi_deg: p.chi_deg,
                balanced: u8::from(p.balanced),
            })
            .collect()
    }
}

/// How each heel is balanced.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum BalanceSolver {
    /// Newton on l_e(τ), with the draught solved for V0 at every trim.
    #[default]
    Newton,
    /// Krylov–Dargnies stepping: predict the next waterplane by an
    /// equivolume inclination about the axis of floatation (through F, with
    /// the trim rate that keeps l_e = 0 to first order), then correct the
    /// residuals (V − V0, l_e) jointly in (c, τ) with the analytic Jacobian.
    Krylov,
}

impl std::str::FromStr for BalanceSolver {
    type Err = HydroError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "newton" => Ok(Self::Newton),
            "krylov" => Ok(Self::Krylov),
            _ => Err(HydroError::InvalidParameter {
                name: "solver",
                reason: format!("expected newton or krylov, got {s:?}"),
            }),
        }
    }
}

/// |H_L| (m) below which a balance is neutral (an axisymmetric hull twists
/// freely) and accepted as balanced.
pub const NEUTRAL_HL: f64 = 1e-9;

/// |l_e| accepted as balanced (m).
pub const BALANCE_TOL: f64 = 1e-10;
