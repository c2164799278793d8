//! The scaled roll equation ẍ + D(ẋ) + R(x) = B + F cos(Ωτ + ψ0).
//!
//! - x = φ/φ_v: roll angle over the angle of vanishing stability φ_v.
//! - τ = ω0·t: time scaled by the natural roll frequency ω0.
//! - D(ẋ) = 2ζ·ẋ + d2·|ẋ|ẋ + d3·ẋ³: damping ([`Damping`]).
//! - R(x): restoring, R(0) = 0 and R'(0) = 1 ([`Restoring`]).
//! - B: constant bias, e.g. a steady wind heeling moment.
//! - F cos(Ωτ + ψ0): the wave forcing, Ω = ω/ω0 ([`Forcing`]).

use crate::error::{Result, RollError, finite, non_negative};
use serde::{Deserialize, Serialize};

/// A polynomial restoring term R(x) = Σ c_k x^k.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Polynomial {
    /// Coefficients c_0, c_1, ... in increasing powers of x.
    pub coeffs: Vec<f64>,
}

impl Polynomial {
    /// A polynomial from its coefficients in increasing powers; trailing
    /// zeros are dropped. Errors on a non-finite coefficient.
    pub fn new(mut coeffs: Vec<f64>) -> Result<Self> {
        for &c in &coeffs {
            finite("polynomial coefficient", c)?;
        }
        while coeffs.len() > 1 && coeffs.last() == Some(&0.0) {
            coeffs.pop();
        }
        if coeffs.is_empty() {
            coeffs.push(0.0);
        }
        Ok(Self { coeffs })
    }

    /// A restoring term of the scaled equation: R(0) = 0 and R'(0) = 1
    /// (the scaling x = φ/φ_v, τ = ω0·t makes the linear stiffness 1), so
    /// `coeffs` must start 0, 1. A constant is a bias B, not restoring.
    pub fn scaled(coeffs: Vec<f64>) -> Result<Self> {
        let p = Self::new(coeffs)?;
        let c = |k: usize| p.coeffs.get(k).copied().unwrap_or(0.0);
        if c(0) != 0.0 {
            return Err(RollError::InvalidParameter {
                name: "polynomial coefficients",
                reason: format!(
                    "R(0) must be 0 in the scaled equation, got c0 = {} (a constant moment is the bias B)",
                    c(0)
                ),
            });
        }
        if (c(1) - 1.0).abs() > 1e-12 {
            return Err(RollError::InvalidParameter {
                name: "polynomial coefficients",
                reason: format!(
                    "R'(0) = c1 must be 1 in the scaled equation (x = φ/φ_v, τ = ω0·t), got c1 = {}",
                    c(1)
                ),
            });
        }
        Ok(p)
    }

    /// The escape equation's restoring x − x² (saddle at x = 1).
    pub fn escape() -> Self {
        Self {
            coeffs: vec![0.0, 1.0, -1.0],
        }
    }

    /// The symmetric (softening) cubic x − x³ (saddles at ±1).
    pub fn symmetric_cubic() -> Self {
        Self {
            coeffs: vec![0.0, 1.0, 0.0, -1.0],
        }
    }

    /// The seventh-order family of [SCT] x + a1·x³ − a2·x⁵ + (−1 − a1 + a2)·x⁷,
    /// refused unless it is a capsize model ([`crate::seventh::admissible`]).
    ///
    /// The last coefficient makes R(±1) = 0, so the saddles sit at ±1 (the
    /// angle of vanishing stability). At a1 = −1, a2 = 0 it is the cubic.
    pub fn seventh_order(a1: f64, a2: f64) -> Result<Self> {
        crate::seventh::admissible(a1, a2)?;
        Ok(Self::seventh_order_unchecked(a1, a2))
    }

    /// The seventh-order curve for any (a1, a2), e.g. a least-squares fit,
    /// which need not be a capsize model: [`crate::seventh::admissible`]
    /// says whether it is.
    pub fn seventh_order_unchecked(a1: f64, a2: f64) -> Self {
        Self {
            coeffs: vec![0.0, 1.0, 0.0, a1, 0.0, -a2, 0.0, -1.0 - a1 + a2],
        }
    }

    /// R(x) by Horner's rule (inlined: it is the integrators' inner loop).
    #[inline(always)]
    pub fn eval(&self, x: f64) -> f64 {
        match self.coeffs.split_last() {
            Some((&top, rest)) => rest.iter().rev().fold(top, |acc, &c| acc * x + c),
            None => 0.0,
        }
    }

    /// R'(x).
    #[inline]
    pub fn derivative(&self, x: f64) -> f64 {
        let mut acc = 0.0;
        for (k, &c) in self.coeffs.iter().enumerate().skip(1).rev() {
            acc = acc * x + k as f64 * c;
        }
        acc
    }

    /// The potential V(x) = ∫0^x R(s) ds.
    pub fn potential(&self, x: f64) -> f64 {
        let mut acc = 0.0;
        for (k, &c) in self.coeffs.iter().enumerate().rev() {
            acc = acc * x + c / (k + 1) as f64;
        }
        acc * x
    }

    /// The degree (0 for a constant).
    pub fn degree(&self) -> usize {
        self.coeffs.len() - 1
    }

    /// Whether R(−x) = −R(x) (only odd powers).
    pub fn is_odd(&self) -> bool {
        self.coeffs
            .iter()
            .enumerate()
            .all(|(k, &c)| k % 2 == 1 || c == 0.0)
    }
}

/// A restoring curve tabulated from a GZ curve, interpolated by the C2 cubic
/// spline (not-a-knot ends) and scaled as R(x) = GZ(x·φ_v) / (GM·φ_v), so
/// that R'(0) = 1 when GM = GZ'(0).
///
/// The spline, not a shape-preserving C1 cubic, because the integrators are
/// of order 5: every node where R'' jumps costs a cluster of rejected steps
/// and leaves an error the step control does not see. With a C1 cubic the
/// shooting wedge of a 1° table of sin(πx)/π was off by up to 1.3e-2 in F;
/// with the spline by 4e-8 (`crates/roll/tests/roll/tabulated_gz.rs`).
///
/// The table covers heel to both sides: a curve given for φ ≥ 0 only is
/// extended as an odd function.
///
/// Each interval holds its cubic in power form, so R costs one lookup and
/// three multiply-adds; on evenly spaced nodes (every table from a hull) the
/// lookup is one multiply, not a binary search ([`Self::locate`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(from = "GzTable")]
pub struct TabulatedGz {
    /// Scaled abscissae x_i = φ_i/φ_v, strictly increasing.
    x: Vec<f64>,
    /// Scaled ordinates R_i.
    r: Vec<f64>,
    /// Hermite slopes dR/dx at the nodes.
    m: Vec<f64>,
    /// Angle of vanishing stability φ_v (rad).
    pub phi_v: f64,
    /// Metacentric height GM (m).
    pub gm: f64,
    /// Per interval i, R = c0 + t·(c1 + t·(c2 + t·c3)) with t = x − x_i.
    #[serde(skip_serializing)]
    pieces: Vec<[f64; 4]>,
    /// ∫ from x_0 to x_i of R, per node.
    #[serde(skip_serializing)]
    prefix: Vec<f64>,
    /// 1/h when the nodes are evenly spaced (to 1e-9·h), else 0.
    #[serde(skip_serializing)]
    inv_h: f64,
    /// The mean spacing h = (x_(n−1) − x_0)/(n − 1).
    #[serde(skip_serializing)]
    h: f64,
}

/// An evenly spaced table as the batched integrator's SIMD lanes read it.
#[derive(Debug, Clone, Copy)]
pub(crate) struct EvenTable<'a> {
    /// x_0.
    pub x0: f64,
    /// x_(n−1).
    pub xn: f64,
    /// 1/h.
    pub inv_h: f64,
    /// h.
    pub h: f64,
    /// The last interval, n − 2.
    pub last: i32,
    /// The pieces, four coefficients each, interval after interval.
    pub coeffs: &'a [f64],
    /// r_0 and m_0 of the extension r_0 + m_0·(x − x_0) below the table.
    pub r0: f64,
    /// See `r0`.
    pub m0: f64,
    /// r_(n−1) and m_(n−1) of the extension above the table.
    pub rn: f64,
    /// See `rn`.
    pub mn: f64,
}

/// The stored form of a [`TabulatedGz`]: the nodes, values and slopes, from
/// which the pieces are rebuilt.
#[derive(Deserialize)]
struct GzTable {
    x: Vec<f64>,
    r: Vec<f64>,
    m: Vec<f64>,
    phi_v: f64,
    gm: f64,
}

impl From<GzTable> for TabulatedGz {
    fn from(t: GzTable) -> Self {
        Self::with_slopes(t.x, t.r, t.m, t.phi_v, t.gm)
    }
}

impl TabulatedGz {
    /// Builds the curve from heel angles in degrees and GZ in metres.
    ///
    /// `gm` is the metacentric height in metres. φ_v is found as the first
    /// sign change of GZ from positive to negative for φ > 0; a curve with
    /// none is an error.
    pub fn from_gz(heel_deg: &[f64], gz_m: &[f64], gm: f64) -> Result<Self> {
        if heel_deg.len() != gz_m.len() {
            return Err(RollError::InvalidCurve(format!(
                "{} angles but {} GZ values",
                heel_deg.len(),
                gz_m.len()
            )));
        }
        if heel_deg.len() < 3 {
            return Err(RollError::InvalidCurve(format!(
                "need at least 3 points, got {}",
                heel_deg.len()
            )));
        }
        crate::error::positive("GM", gm)?;
        for (&p, &g) in heel_deg.iter().zip(gz_m) {
            finite("heel angle", p)?;
            finite("GZ", g)?;
        }
        if heel_deg.windows(2).any(|w| w[1] <= w[0]) {
            return Err(RollError::InvalidCurve(
                "heel angles must be strictly increasing".into(),
            ));
        }
        let mut phi: Vec<f64> = heel_deg.iter().map(|d| d.to_radians()).collect();
        let mut gz = gz_m.to_vec();
        if phi[0] >= 0.0 {
            // Extend as an odd function to negative heel.
            let start = usize::from(phi[0] == 0.0);
            let mut nphi: Vec<f64> = phi[start..].iter().rev().map(|p| -p).collect();
            let mut ngz: Vec<f64> = gz[start..].iter().rev().map(|g| -g).collect();
            if phi[0] == 0.0 {
                nphi.push(0.0);
                ngz.push(gz[0]);
            }
            nphi.extend_from_slice(&phi[start..]);
            ngz.extend_from_slice(&gz[start..]);
            phi = nphi;
            gz = ngz;
        }
        if phi.len() < 4 {
            return Err(RollError::InvalidCurve(format!(
                "need at least 4 points across both sides of zero heel, got {}",
                phi.len()
            )));
        }
        // Values within round-off of zero count as zero (sin 180° is 1e-16).
        let tol = 1e-9 * gz.iter().fold(0.0f64, |a, g| a.max(g.abs()));
        let phi_v = phi
            .windows(2)
            .zip(gz.windows(2))
            .find(|(p, g)| p[1] > 0.0 && g[0] > tol && g[1] <= tol)
            .map(|(p, g)| {
                let g1 = if g[1].abs() <= tol { 0.0 } else { g[1] };
                p[0] + (p[1] - p[0]) * g[0] / (g[0] - g1)
            })
            .ok_or_else(|| {
                RollError::InvalidCurve(
                    "GZ never falls to zero: no angle of vanishing stability".into(),
                )
            })?;
        let x: Vec<f64> = phi.iter().map(|p| p / phi_v).collect();
        let r: Vec<f64> = gz.iter().map(|g| g / (gm * phi_v)).collect();
        let m = spline_slopes(&x, &r);
        Self::with_slopes(x, r, m, phi_v, gm).finite()
    }

    /// The curve, if its scaled nodes, slopes, pieces and running integral
    /// are all finite (finite GZ values can still overflow them).
    fn finite(self) -> Result<Self> {
        let all = self
            .x
            .iter()
            .chain(&self.r)
            .chain(&self.m)
            .chain(self.pieces.iter().flatten())
            .chain(&self.prefix);
        if all.clone().all(|v| v.is_finite()) && self.phi_v.is_finite() {
            return Ok(self);
        }
        Err(RollError::InvalidCurve(format!(
            "the spline through these heels and GZ values (scaled by GM = {} m and phi_v = {} rad) overflows: the values are out of the range of numbers",
            self.gm, self.phi_v
        )))
    }

    /// The C2 spline (not-a-knot ends) through scaled nodes x_i (strictly
    /// increasing, at least 4) and values R_i, with the given φ_v and GM (the
    /// scaling is the caller's: used by the GZ surface in waves, whose
    /// columns share one φ_v).
    pub(crate) fn from_scaled(x: Vec<f64>, r: Vec<f64>, phi_v: f64, gm: f64) -> Self {
        let m = spline_slopes(&x, &r);
        Self::with_slopes(x, r, m, phi_v, gm)
    }

    /// The Hermite cubics through (x_i, r_i) with slopes m_i, in power form,
    /// with the running integral at the nodes.
    fn with_slopes(x: Vec<f64>, r: Vec<f64>, m: Vec<f64>, phi_v: f64, gm: f64) -> Self {
        let n = x.len();
        let pieces: Vec<[f64; 4]> = (0..n - 1)
            .map(|i| {
                let h = x[i + 1] - x[i];
                let d = (r[i + 1] - r[i]) / h;
                [
                    r[i],
                    m[i],
                    (3.0 * d - 2.0 * m[i] - m[i + 1]) / h,
                    (m[i] + m[i + 1] - 2.0 * d) / (h * h),
                ]
            })
            .collect();
        let mut prefix = vec![0.0; n];
        for i in 0..n - 1 {
            prefix[i + 1] = prefix[i] + piece_integral(&pieces[i], x[i + 1] - x[i]);
        }
        let h = (x[n - 1] - x[0]) / (n - 1) as f64;
        let even = x
            .iter()
            .enumerate()
            .all(|(i, &xi)| (xi - (x[0] + h * i as f64)).abs() <= 1e-9 * h);
        Self {
            x,
            r,
            m,
            phi_v,
            gm,
            pieces,
            prefix,
            // Evenly spaced tables are read by index (below 2³¹ nodes).
            inv_h: if even && n < i32::MAX as usize {
                1.0 / h
            } else {
                0.0
            },
            h,
        }
    }

    /// The nodes x_i (both sides of zero heel) and the values R_i there.
    pub fn nodes(&self) -> (&[f64], &[f64]) {
        (&self.x, &self.r)
    }

    /// The table for the SIMD lanes, if its nodes are evenly spaced.
    pub(crate) fn even(&self) -> Option<EvenTable<'_>> {
        let n = self.x.len();
        (self.inv_h > 0.0).then(|| EvenTable {
            x0: self.x[0],
            xn: self.x[n - 1],
            inv_h: self.inv_h,
            h: self.h,
            last: (n - 2) as i32,
            coeffs: self.pieces.as_flattened(),
            r0: self.r[0],
            m0: self.m[0],
            rn: self.r[n - 1],
            mn: self.m[n - 1],
        })
    }

    /// The interval i and the local t = x − x_i, for x_0 < x < x_(n−1).
    ///
    /// Evenly spaced nodes: i = ⌊(x − x_0)/h⌋ and t = (x − x_0) − i·h, with
    /// no look at the nodes (within 1e-9·h of x_0 + i·h; beside a node the
    /// neighbouring cubic is used, equal there to C2). The SIMD lanes of
    /// [`EvenTable`] repeat these operations in this order, bit for bit.
    #[inline(always)]
    fn locate(&self, x: f64) -> (usize, f64) {
        if self.inv_h > 0.0 {
            let d = x - self.x[0];
            let i = ((d * self.inv_h) as i32).clamp(0, (self.x.len() - 2) as i32);
            return (i as usize, d - f64::from(i) * self.h);
        }
        let i = self.interval(x);
        (i, x - self.x[i])
    }

    /// Index i of the interval with x_i ≤ x < x_(i+1), for x_0 < x < x_(n−1),
    /// by binary search (clamped to the table otherwise; a NaN gives 0).
    #[inline]
    fn interval(&self, x: f64) -> usize {
        let n = self.x.len();
        match self.x.partition_point(|&xi| xi <= x) {
            0 => 0,
            i if i >= n => n - 2,
            i => i - 1,
        }
    }

    /// R(x); beyond the table the end cubic is extrapolated linearly.
    #[inline]
    pub fn eval(&self, x: f64) -> f64 {
        let n = self.x.len();
        if x <= self.x[0] {
            return self.r[0] + self.m[0] * (x - self.x[0]);
        }
        if x >= self.x[n - 1] {
            return self.r[n - 1] + self.m[n - 1] * (x - self.x[n - 1]);
        }
        let (i, t) = self.locate(x);
        let c = &self.pieces[i];
        c[0] + t * (c[1] + t * (c[2] + t * c[3]))
    }

    /// R'(x).
    #[inline]
    pub fn derivative(&self, x: f64) -> f64 {
        let n = self.x.len();
        if x <= self.x[0] {
            return self.m[0];
        }
        if x >= self.x[n - 1] {
            return self.m[n - 1];
        }
        let (i, t) = self.locate(x);
        let c = &self.pieces[i];
        c[1] + t * (2.0 * c[2] + t * 3.0 * c[3])
    }

    /// The potential V(x) = ∫0^x R(s) ds, exact for the cubic pieces.
    pub fn potential(&self, x: f64) -> f64 {
        self.integral_from_start(x) - self.integral_from_start(0.0)
    }

    /// ∫ from the first node to x: the running sum at the nodes plus the
    /// part of x's piece (the linear extensions beyond the ends integrate
    /// exactly too).
    fn integral_from_start(&self, x: f64) -> f64 {
        let n = self.x.len();
        if x <= self.x[0] {
            let d = x - self.x[0];
            return self.r[0] * d + 0.5 * self.m[0] * d * d;
        }
        if x >= self.x[n - 1] {
            let d = x - self.x[n - 1];
            return self.prefix[n - 1] + self.r[n - 1] * d + 0.5 * self.m[n - 1] * d * d;
        }
        let (i, t) = self.locate(x);
        self.prefix[i] + piece_integral(&self.pieces[i], t)
    }
}

/// ∫0^t of c0 + c1·s + c2·s² + c3·s³ ds.
#[inline]
fn piece_integral(c: &[f64; 4], t: f64) -> f64 {
    t * (c[0] + t * (c[1] / 2.0 + t * (c[2] / 3.0 + t * c[3] / 4.0)))
}

/// The node slopes of the C2 cubic spline through (x_i, y_i) with
/// not-a-knot ends (the third derivative continuous at x_1 and x_(n−2)),
/// which reproduces any cubic exactly. Needs n ≥ 4.
///
/// Interior rows are the C2 conditions in Hermite form,
/// h_i·m_(i−1) + 2(h_(i−1) + h_i)·m_i + h_(i−1)·m_(i+1) = 3(h_i·δ_(i−1) + h_(i−1)·δ_i),
/// with h_i = x_(i+1) − x_i and δ_i the slope of interval i; the tridiagonal
/// system is solved by elimination without pivoting (every pivot is a
/// positive sum of interval lengths).
fn spline_slopes(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    debug_assert!(n >= 4);
    let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    let d: Vec<f64> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
    // Rows a_i·m_(i−1) + b_i·m_i + c_i·m_(i+1) = r_i.
    let (mut a, mut b, mut c, mut r) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let (h0, h1) = (h[0], h[1]);
    b[0] = h1;
    c[0] = h0 + h1;
    r[0] = ((h0 + 2.0 * (h0 + h1)) * h1 * d[0] + h0 * h0 * d[1]) / (h0 + h1);
    for i in 1..n - 1 {
        a[i] = h[i];
        b[i] = 2.0 * (h[i - 1] + h[i]);
        c[i] = h[i - 1];
        r[i] = 3.0 * (h[i] * d[i - 1] + h[i - 1] * d[i]);
    }
    let (ha, hb) = (h[n - 2], h[n - 3]);
    a[n - 1] = ha + hb;
    b[n - 1] = hb;
    r[n - 1] = ((ha + 2.0 * (ha + hb)) * hb * d[n - 2] + ha * ha * d[n - 3]) / (ha + hb);
    for i in 1..n {
        let w = a[i] / b[i - 1];
        b[i] -= w * c[i - 1];
        r[i] -= w * r[i - 1];
    }
    let mut m = vec![0.0; n];
    m[n - 1] = r[n - 1] / b[n - 1];
    for i in (0..n - 1).rev() {
        m[i] = (r[i] - c[i] * m[i + 1]) / b[i];
    }
    m
}

/// The restoring term R(x).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Restoring {
    /// A polynomial in x.
    Polynomial(Polynomial),
    /// A tabulated GZ curve.
    Tabulated(TabulatedGz),
}

impl Restoring {
    /// R(x).
    #[inline(always)]
    pub fn eval(&self, x: f64) -> f64 {
        match self {
            Self::Polynomial(p) => p.eval(x),
            Self::Tabulated(t) => t.eval(x),
        }
    }

    /// R'(x), the linearised stiffness.
    #[inline]
    pub fn derivative(&self, x: f64) -> f64 {
        match self {
            Self::Polynomial(p) => p.derivative(x),
            Self::Tabulated(t) => t.derivative(x),
        }
    }

    /// The potential V(x) = ∫0^x R.
    pub fn potential(&self, x: f64) -> f64 {
        match self {
            Self::Polynomial(p) => p.potential(x),
            Self::Tabulated(t) => t.potential(x),
        }
    }
}

/// The damping D(ẋ) = 2ζ·ẋ + d2·|ẋ|ẋ + d3·ẋ³ in scaled form.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Damping {
    /// The linear coefficient 2ζ (ζ is the damping ratio).
    pub linear: f64,
    /// The quadratic coefficient d2 of |ẋ|ẋ.
    pub quadratic: f64,
    /// The cubic coefficient d3 of ẋ³.
    pub cubic: f64,
}

impl Damping {
    /// Whether D is linear (d2 = d3 = 0), so D' is the constant 2ζ.
    #[inline]
    pub fn is_linear(&self) -> bool {
        self.quadratic == 0.0 && self.cubic == 0.0
    }

    /// Linear damping with ratio ζ, i.e. D = 2ζ·ẋ.
    pub fn linear_ratio(zeta: f64) -> Self {
        Self::from_ratio(zeta, 0.0, 0.0)
    }

    /// D(ẋ) = 2ζ·ẋ + d2·|ẋ|ẋ + d3·ẋ³ from the damping ratio ζ and the
    /// scaled quadratic and cubic coefficients.
    pub fn from_ratio(zeta: f64, d2: f64, d3: f64) -> Self {
        Self {
            linear: 2.0 * zeta,
            quadratic: d2,
            cubic: d3,
        }
    }

    /// D(ẋ).
    #[inline]
    pub fn eval(&self, v: f64) -> f64 {
        v * (self.linear + self.quadratic * v.abs() + self.cubic * v * v)
    }

    /// dD/dẋ.
    #[inline]
    pub fn derivative(&self, v: f64) -> f64 {
        self.linear + 2.0 * self.quadratic * v.abs() + 3.0 * self.cubic * v * v
    }
}

/// The wave forcing F cos(Ωτ + ψ0).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Forcing {
    /// The scaled amplitude F = Ak·Ω²/φ_v.
    pub f: f64,
    /// The frequency ratio Ω = ω/ω0.
    pub omega: f64,
    /// The phase ψ0 (rad).
    pub psi0: f64,
}

impl Forcing {
    /// The forcing period T = 2π/Ω.
    pub fn period(&self) -> f64 {
        std::f64::consts::TAU / self.omega
    }

    /// F cos(Ωτ + ψ0).
    #[inline]
    pub fn eval(&self, tau: f64) -> f64 {
        self.f * (self.omega * tau + self.psi0).cos()
    }
}

/// The whole roll equation ẍ + D(ẋ) + R(x) = B + F cos(Ωτ + ψ0).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Model {
    /// R(x).
    pub restoring: Restoring,
    /// D(ẋ).
    pub damping: Damping,
    /// The constant bias B.
    pub bias: f64,
    /// The forcing.
    pub forcing: Forcing,
}

/// The frequency ratios Ω = ω/ω0 a model accepts: beyond them one forcing
/// period spans more than ~6000 natural periods, or less than 1/1000 of one,
/// and every integration over a period is hopeless or meaningless.
pub const OMEGA_RANGE: (f64, f64) = (1e-3, 1e3);

impl Model {
    /// A checked model: every coefficient finite, damping ≥ 0, Ω within
    /// [`OMEGA_RANGE`].
    pub fn new(
        restoring: Restoring,
        damping: Damping,
        bias: f64,
        forcing: Forcing,
    ) -> Result<Self> {
        non_negative("2zeta (linear damping)", damping.linear)?;
        non_negative("quadratic damping", damping.quadratic)?;
        non_negative("cubic damping", damping.cubic)?;
        finite("bias B", bias)?;
        finite("forcing F", forcing.f)?;
        finite("phase psi0", forcing.psi0)?;
        crate::error::positive("frequency Omega", forcing.omega)?;
        if !(OMEGA_RANGE.0..=OMEGA_RANGE.1).contains(&forcing.omega) {
            return Err(RollError::InvalidParameter {
                name: "frequency Omega",
                reason: format!(
                    "Omega = omega/omega0 must be within [{}, {}], got {:?}",
                    OMEGA_RANGE.0, OMEGA_RANGE.1, forcing.omega
                ),
            });
        }
        Ok(Self {
            restoring,
            damping,
            bias,
            forcing,
        })
    }

    /// A model with no regular forcing (F = 0, no bias; Ω = 1 stands in):
    /// for decays and for irregular seas, where the sea is the forcing.
    pub fn unforced(restoring: Restoring, damping: Damping) -> Result<Self> {
        Self::new(
            restoring,
            damping,
            0.0,
            Forcing {
                f: 0.0,
                omega: 1.0,
                psi0: 0.0,
            },
        )
    }

    /// The escape equation ẍ + 2ζẋ + x − x² = F cos Ωτ.
    pub fn escape(zeta: f64, f: f64, omega: f64) -> Result<Self> {
        Self::new(
            Restoring::Polynomial(Polynomial::escape()),
            Damping::linear_ratio(zeta),
            0.0,
            Forcing {
                f,
                omega,
                psi0: 0.0,
            },
        )
    }

    /// The symmetric cubic ẍ + 2ζẋ + x − x³ = F cos Ωτ.
    pub fn symmetric_cubic(zeta: f64, f: f64, omega: f64) -> Result<Self> {
        Self::new(
            Restoring::Polynomial(Polynomial::symmetric_cubic()),
            Damping::linear_ratio(zeta),
            0.0,
            Forcing {
                f,
                omega,
                psi0: 0.0,
            },
        )
    }

    /// The seventh-order family of [SCT] with linear damping ratio ζ.
    pub fn seventh_order(a1: f64, a2: f64, zeta: f64, f: f64, omega: f64) -> Result<Self> {
        finite("a1", a1)?;
        finite("a2", a2)?;
        Self::new(
            Restoring::Polynomial(Polynomial::seventh_order(a1, a2)?),
            Damping::linear_ratio(zeta),
            0.0,
            Forcing {
                f,
                omega,
                psi0: 0.0,
            },
        )
    }

    /// The right-hand side of the first-order system y = (x, ẋ).
    #[inline]
    pub fn rhs(&self, tau: f64, y: [f64; 2]) -> [f64; 2] {
        let [x, v] = y;
        [
            v,
            self.bias + self.forcing.eval(tau) - self.damping.eval(v) - self.restoring.eval(x),
        ]
    }

    /// The Jacobian ∂f/∂y of [`Model::rhs`] at (τ, y), row-major.
    #[inline]
    pub fn jacobian(&self, y: [f64; 2]) -> [[f64; 2]; 2] {
        [
            [0.0, 1.0],
            [
                -self.restoring.derivative(y[0]),
                -self.damping.derivative(y[1]),
            ],
        ]
    }

    /// The unforced energy E = ẋ²/2 + V(x).
    pub fn energy(&self, y: [f64; 2]) -> f64 {
        0.5 * y[1] * y[1] + self.restoring.potential(y[0])
    }

    /// The same model with another forcing amplitude F.
    pub fn with_forcing_amplitude(&self, f: f64) -> Self {
        let mut m = self.clone();
        m.forcing.f = f;
        m
    }

    /// The angle of vanishing stability φ_v (rad) that turns F into the wave
    /// slope Ak = F·φ_v/Ω², checked to lie in (0°, 180°]: `deg` if given,
    /// else a GZ table's own, else 50° (the scaled polynomial models carry
    /// none).
    pub fn phi_v_for_ak(&self, deg: Option<f64>) -> Result<f64> {
        let deg = match (deg, &self.restoring) {
            (Some(d), _) => d,
            (None, Restoring::Tabulated(t)) => t.phi_v.to_degrees(),
            (None, Restoring::Polynomial(_)) => 50.0,
        };
        if deg > 0.0 && deg <= 180.0 {
            Ok(deg.to_radians())
        } else {
            Err(RollError::InvalidParameter {
                name: "phi_v",
                reason: format!("must be in (0, 180] degrees, got {deg}"),
            })
        }
    }

    /// The same model with another frequency ratio Ω.
    pub fn with_omega(&self, omega: f64) -> Self {
        let mut m = self.clone();
        m.forcing.omega = omega;
        m
    }
}

#[cfg(test)]
mod tests;
