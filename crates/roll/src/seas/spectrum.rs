//! Sea spectra S(ω): one-sided wave-elevation spectral densities in m²·s/rad
//! per unit circular frequency ω (rad/s), so that the variance of the
//! surface elevation is m0 = ∫ S dω = Hs²/16.
//!
//! - **ITTC two-parameter / Bretschneider**: S = A·ω⁻⁵·exp(−B·ω⁻⁴). Its
//!   moments are m_n = (A/4)·B^((n−4)/4)·Γ(1 − n/4) (substitute u = B·ω⁻⁴),
//!   so m0 = A/(4B), Tz = 2π√(m0/m2) = 2π(πB)^(−1/4),
//!   T1 = 2π·m0/m1 = 2π·B^(−1/4)/Γ(3/4) and ω_p = (4B/5)^(1/4). Hence, with
//!   A = B·Hs²/4: from Tz, B = 16π³/Tz⁴ (the ITTC form 4π³Hs²/Tz⁴·ω⁻⁵·
//!   exp(−16π³/(Tz⁴ω⁴))); from T1, B = (2π/(Γ(3/4)·T1))⁴ (the ITTC 1978
//!   form 173·Hs²/T1⁴·ω⁻⁵·exp(−691/(T1⁴ω⁴)) with its constants rounded:
//!   4·(2π/Γ(3/4))⁴/16 = 172.75 and (2π/Γ(3/4))⁴ = 691.0). The exact
//!   constants are used here, not the rounded ones. T1/Tz = π^(1/4)/Γ(3/4)
//!   ≈ 1.0864 and Tp/Tz = (5π/4)^(1/4) ≈ 1.4079.
//! - **Pierson–Moskowitz** (Pierson & Moskowitz 1964, J. Geophys. Res.
//!   69(24)): S = α·g²·ω⁻⁵·exp(−β·(g/U)⁴·ω⁻⁴) with α = 8.1e-3, β = 0.74 and
//!   U the wind speed at 19.5 m above the sea; Hs = 2√(α/β)·U²/g ≈ 0.209
//!   U²/g. In Hs (the ITTC one-parameter form): A = α·g², B = 4A/Hs²
//!   (= 3.11/Hs² with g = 9.81), so that m0 = Hs²/16 exactly.
//! - **JONSWAP** (Hasselmann et al. 1973): S = C·ω⁻⁵·exp(−(5/4)(ω_p/ω)⁴)·
//!   γ^exp(−(ω − ω_p)²/(2σ²ω_p²)), σ = 0.07 for ω ≤ ω_p and 0.09 above,
//!   ω_p = 2π/Tp. C is set so that m0 = Hs²/16 exactly: the integral of the
//!   shape with C = 1 is computed by the quadrature below when the spectrum
//!   is built (not the approximate 1 − 0.287·ln γ of DNV-RP-C205, which the
//!   tests compare it with).
//! - **Tabulated**: (ω_i, S_i) with ω increasing and positive, S ≥ 0,
//!   linear between the nodes and zero outside them.
//!
//! Moments. m0, m1, m2 of the parametric spectra are integrals over
//! (0, ∞), computed in t = ω_p/ω, where the n-th moment's integrand is
//! t^(3−n)·exp(−5t⁴/4)·(peak factor): smooth, exponentially small beyond
//! t = 5, with the JONSWAP kink of σ at t = 1 on a panel edge; composite
//! 8-point Gauss–Legendre on panels of 0.02 gives them to round-off. m4 of
//! an ω⁻⁵ tail diverges (logarithmically), so m4 is the moment up to a
//! cut-off ω_c, reported with it: 5·ω_p for the parametric spectra, the last
//! node of a table. A table's moments are exact (Gauss–Legendre on each
//! linear piece).

use crate::error::{Result, RollError, finite, positive};
use crate::quadrature::gauss_legendre_unit;
use serde::{Deserialize, Serialize};
use std::f64::consts::{PI, TAU};

/// Standard gravity g (m/s²), as everywhere in the project.
pub const G: f64 = 9.80665;

/// The m4 cut-off of the parametric spectra, in units of ω_p.
pub const M4_CUTOFF_OVER_PEAK: f64 = 5.0;

/// The Pierson–Moskowitz α.
pub const PM_ALPHA: f64 = 8.1e-3;

/// The Pierson–Moskowitz β.
pub const PM_BETA: f64 = 0.74;

/// The quadrature panel width in t = ω_p/ω.
const PANEL_T: f64 = 0.02;
/// The end of the t range: exp(−5t⁴/4) < 1e-300 beyond it.
const T_MAX: f64 = 5.0;
/// Gauss–Legendre points per panel.
const GL_POINTS: usize = 8;

/// A validated piecewise-linear table (x_i, y_i): x finite, positive and
/// strictly increasing, y finite and ≥ 0; linear between the nodes and 0
/// outside them (or clamped to the end values, see [`Table::eval_clamped`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RawTable")]
pub struct Table {
    x: Vec<f64>,
    y: Vec<f64>,
}

/// A table as read, checked into a [`Table`].
#[derive(Deserialize)]
struct RawTable {
    x: Vec<f64>,
    y: Vec<f64>,
}

impl TryFrom<RawTable> for Table {
    type Error = RollError;
    fn try_from(t: RawTable) -> Result<Self> {
        Self::new("table", t.x, t.y)
    }
}

impl Table {
    /// A checked table; `what` names it in errors.
    pub fn new(what: &'static str, x: Vec<f64>, y: Vec<f64>) -> Result<Self> {
        if x.len() != y.len() {
            return Err(RollError::InvalidParameter {
                name: what,
                reason: format!("{} frequencies but {} values", x.len(), y.len()),
            });
        }
        if x.len() < 2 {
            return Err(RollError::InvalidParameter {
                name: what,
                reason: format!("need at least 2 rows, got {}", x.len()),
            });
        }
        for (i, (&xi, &yi)) in x.iter().zip(&y).enumerate() {
            if !xi.is_finite() || xi <= 0.0 {
                return Err(RollError::InvalidParameter {
                    name: what,
                    reason: format!("row {i}: frequency must be finite and > 0, got {xi}"),
                });
            }
            if !yi.is_finite() || yi < 0.0 {
                return Err(RollError::InvalidParameter {
                    name: what,
                    reason: format!("row {i}: value must be finite and >= 0, got {yi}"),
                });
            }
        }
        if let Some(i) = x.windows(2).position(|w| w[1] <= w[0]) {
            return Err(RollError::InvalidParameter {
                name: what,
                reason: format!(
                    "frequencies must be strictly increasing: row {} ({}) follows {}",
                    i + 1,
                    x[i + 1],
                    x[i]
                ),
            });
        }
        Ok(Self { x, y })
    }

    /// The nodes x_i.
    pub fn x(&self) -> &[f64] {
        &self.x
    }

    /// The values y_i.
    pub fn y(&self) -> &[f64] {
        &self.y
    }

    /// The linear interpolant at `x`, 0 outside [x_0, x_(n−1)].
    pub fn eval(&self, x: f64) -> f64 {
        let n = self.x.len();
        if !(x >= self.x[0] && x <= self.x[n - 1]) {
            return 0.0;
        }
        self.interpolate(x)
    }

    /// The linear interpolant at `x`, held at the end values outside.
    pub fn eval_clamped(&self, x: f64) -> f64 {
        let n = self.x.len();
        if x <= self.x[0] {
            return self.y[0];
        }
        if x >= self.x[n - 1] {
            return self.y[n - 1];
        }
        self.interpolate(x)
    }

    /// The number of nodes x_i ≤ x, for x in [x_0, x_(n−1)]: the node the
    /// spacing predicts were the nodes even, corrected by a few steps (the
    /// tables sampled on a grid are even), else by bisection. The same
    /// count as a bisection of the nodes; a record's draw asks it at every
    /// component.
    fn nodes_below(&self, x: f64) -> usize {
        let n = self.x.len();
        let (a, b) = (self.x[0], self.x[n - 1]);
        let guess = ((x - a) / (b - a) * (n - 1) as f64) as usize;
        let mut p = (guess + 1).min(n);
        for _ in 0..8 {
            if p > 1 && self.x[p - 1] > x {
                p -= 1;
            } else if p < n && self.x[p] <= x {
                p += 1;
            } else {
                return p;
            }
        }
        self.x.partition_point(|&xi| xi <= x)
    }

    fn interpolate(&self, x: f64) -> f64 {
        let n = self.x.len();
        let i = self.nodes_below(x).clamp(1, n - 1) - 1;
        let (x0, x1) = (self.x[i], self.x[i + 1]);
        let s = (x - x0) / (x1 - x0);
        self.y[i] + s * (self.y[i + 1] - self.y[i])
    }

    /// ∫ x^n·y(x)·w(x) dx over the table, exact for a polynomial w of degree
    /// ≤ 6 − n (4-point Gauss–Legendre on each linear piece).
    pub(crate) fn moment_weighted(&self, n: i32, w: impl Fn(f64) -> f64) -> f64 {
        let (gx, gw) = gauss_legendre_unit(4);
        let mut s = 0.0;
        for i in 0..self.x.len() - 1 {
            let (a, b) = (self.x[i], self.x[i + 1]);
            let h = b - a;
            for (u, wt) in gx.iter().zip(&gw) {
                let x = a + u * h;
                let y = self.y[i] + u * (self.y[i + 1] - self.y[i]);
                s += wt * h * x.powi(n) * y * w(x);
            }
        }
        s
    }
}

/// Which spectrum, with the parameters it was built from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum SpectrumKind {
    /// ITTC two-parameter (Bretschneider) from Hs and Tz.
    BretschneiderTz {
        /// Significant wave height (m).
        hs_m: f64,
        /// Mean zero-upcrossing period (s).
        tz_s: f64,
    },
    /// ITTC two-parameter (Bretschneider) from Hs and T1.
    BretschneiderT1 {
        /// Significant wave height (m).
        hs_m: f64,
        /// Mean (centroid) period T1 = 2π·m0/m1 (s).
        t1_s: f64,
    },
    /// Pierson–Moskowitz from Hs.
    PiersonMoskowitzHs {
        /// Significant wave height (m).
        hs_m: f64,
    },
    /// Pierson–Moskowitz from the wind speed at 19.5 m.
    PiersonMoskowitzWind {
        /// Wind speed at 19.5 m above the sea (m/s).
        wind_m_s: f64,
    },
    /// JONSWAP.
    Jonswap {
        /// Significant wave height (m).
        hs_m: f64,
        /// Peak period (s).
        tp_s: f64,
        /// Peak enhancement factor γ ≥ 1.
        gamma: f64,
        /// Peak width σ below the peak (0.07).
        sigma_a: f64,
        /// Peak width σ above the peak (0.09).
        sigma_b: f64,
    },
    /// A table (ω, S).
    Tabulated,
}

/// The evaluated form.
#[derive(Debug, Clone, PartialEq)]
enum Shape {
    /// S = A·ω⁻⁵·exp(−B·ω⁻⁴).
    TwoParameter {
        a: f64,
        b: f64,
    },
    /// S = C·ω⁻⁵·exp(−(5/4)(ω_p/ω)⁴)·γ^r(ω).
    Jonswap {
        c: f64,
        omega_p: f64,
        gamma: f64,
        sigma_a: f64,
        sigma_b: f64,
    },
    Table(Table),
}

/// A one-sided wave-elevation spectrum S(ω) (m²·s/rad).
#[derive(Debug, Clone, PartialEq)]
pub struct SeaSpectrum {
    kind: SpectrumKind,
    shape: Shape,
}

/// The spectral moments and periods of a spectrum.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SpectralMoments {
    /// m0 = ∫ S dω (m²).
    pub m0: f64,
    /// m1 = ∫ ω·S dω.
    pub m1: f64,
    /// m2 = ∫ ω²·S dω.
    pub m2: f64,
    /// m4 = ∫ ω⁴·S dω up to the cut-off `m4_cutoff_rad_s`.
    pub m4: f64,
    /// The upper limit of the m4 integral (rad/s).
    pub m4_cutoff_rad_s: f64,
    /// Significant wave height 4√m0 (m).
    pub hs_m: f64,
    /// Mean zero-upcrossing period Tz = 2π√(m0/m2) (s).
    pub tz_s: f64,
    /// Mean period T1 = 2π·m0/m1 (s).
    pub t1_s: f64,
    /// Peak period Tp = 2π/ω_p (s).
    pub tp_s: f64,
}

fn check_hs(hs: f64) -> Result<f64> {
    positive("Hs (m)", hs)
}

/// Γ(3/4).
fn gamma_3_4() -> f64 {
    statrs::function::gamma::gamma(0.75)
}

/// Composite Gauss–Legendre of `f` over [a, b] on panels no wider than `w`.
fn integrate(f: &dyn Fn(f64) -> f64, a: f64, b: f64, w: f64, gl: (&[f64], &[f64])) -> f64 {
    if b <= a {
        return 0.0;
    }
    let panels = ((b - a) / w).ceil().max(1.0) as usize;
    let h = (b - a) / panels as f64;
    let mut s = 0.0;
    for p in 0..panels {
        let lo = a + p as f64 * h;
        let mut ps = 0.0;
        for (u, wt) in gl.0.iter().zip(gl.1) {
            ps += wt * f(lo + u * h);
        }
        s += ps * h;
    }
    s
}

impl SeaSpectrum {
    /// ITTC two-parameter (Bretschneider) spectrum from Hs (m) and the mean
    /// zero-upcrossing period Tz (s).
    pub fn bretschneider_tz(hs_m: f64, tz_s: f64) -> Result<Self> {
        check_hs(hs_m)?;
        positive("Tz (s)", tz_s)?;
        let b = 16.0 * PI.powi(3) / tz_s.powi(4);
        Self::two_parameter(
            SpectrumKind::BretschneiderTz { hs_m, tz_s },
            b * hs_m * hs_m / 4.0,
            b,
        )
    }

    /// ITTC two-parameter (Bretschneider) spectrum from Hs (m) and the mean
    /// period T1 = 2π·m0/m1 (s).
    pub fn bretschneider_t1(hs_m: f64, t1_s: f64) -> Result<Self> {
        check_hs(hs_m)?;
        positive("T1 (s)", t1_s)?;
        let b = (TAU / (gamma_3_4() * t1_s)).powi(4);
        Self::two_parameter(
            SpectrumKind::BretschneiderT1 { hs_m, t1_s },
            b * hs_m * hs_m / 4.0,
            b,
        )
    }

    /// Pierson–Moskowitz spectrum of significant wave height Hs (m).
    pub fn pierson_moskowitz_hs(hs_m: f64) -> Result<Self> {
        check_hs(hs_m)?;
        let a = PM_ALPHA * G * G;
        Self::two_parameter(
            SpectrumKind::PiersonMoskowitzHs { hs_m },
            a,
            4.0 * a / (hs_m * hs_m),
        )
    }

    /// Pierson–Moskowitz spectrum of the fully developed sea under a wind of
    /// `wind_m_s` (m/s) at 19.5 m above the sea.
    pub fn pierson_moskowitz_wind(wind_m_s: f64) -> Result<Self> {
        positive("wind speed at 19.5 m (m/s)", wind_m_s)?;
        Self::two_parameter(
            SpectrumKind::PiersonMoskowitzWind { wind_m_s },
            PM_ALPHA * G * G,
            PM_BETA * (G / wind_m_s).powi(4),
        )
    }

    /// JONSWAP with σ = 0.07 below and 0.09 above the peak.
    pub fn jonswap(hs_m: f64, tp_s: f64, gamma: f64) -> Result<Self> {
        Self::jonswap_with_sigma(hs_m, tp_s, gamma, 0.07, 0.09)
    }

    /// JONSWAP with the peak widths σ_a (ω ≤ ω_p) and σ_b (ω > ω_p).
    pub fn jonswap_with_sigma(
        hs_m: f64,
        tp_s: f64,
        gamma: f64,
        sigma_a: f64,
        sigma_b: f64,
    ) -> Result<Self> {
        check_hs(hs_m)?;
        positive("Tp (s)", tp_s)?;
        finite("JONSWAP gamma", gamma)?;
        if gamma < 1.0 {
            return Err(RollError::InvalidParameter {
                name: "JONSWAP gamma",
                reason: format!("must be >= 1 (1 is Pierson-Moskowitz), got {gamma}"),
            });
        }
        positive("JONSWAP sigma_a", sigma_a)?;
        positive("JONSWAP sigma_b", sigma_b)?;
        let omega_p = TAU / tp_s;
        let mut s = Self {
            kind: SpectrumKind::Jonswap {
                hs_m,
                tp_s,
                gamma,
                sigma_a,
                sigma_b,
            },
            shape: Shape::Jonswap {
                c: 1.0,
                omega_p,
                gamma,
                sigma_a,
                sigma_b,
            },
        };
        let unit = s.moment_t(0, 0.0, PANEL_T);
        if let Shape::Jonswap { c, .. } = &mut s.shape {
            *c = hs_m * hs_m / 16.0 / unit;
        }
        s.finite()
    }

    /// A tabulated spectrum: ω (rad/s) finite, > 0 and strictly increasing;
    /// S (m²·s/rad) finite and ≥ 0, not all zero. Linear between the nodes,
    /// zero outside.
    pub fn tabulated(omega: Vec<f64>, s: Vec<f64>) -> Result<Self> {
        let t = Table::new("sea spectrum table", omega, s)?;
        if t.y.iter().all(|&v| v == 0.0) {
            return Err(RollError::InvalidParameter {
                name: "sea spectrum table",
                reason: "every S value is 0".into(),
            });
        }
        Self {
            kind: SpectrumKind::Tabulated,
            shape: Shape::Table(t),
        }
        .finite()
    }

    fn two_parameter(kind: SpectrumKind, a: f64, b: f64) -> Result<Self> {
        Self {
            kind,
            shape: Shape::TwoParameter { a, b },
        }
        .finite()
    }

    /// The spectrum, if its moments and periods are finite and m0 > 0:
    /// finite, positive parameters can still overflow or underflow them
    /// (Hs = 1e-308 m, Tz = 1e300 s).
    fn finite(self) -> Result<Self> {
        let m = self.moments();
        let all = [
            m.m0,
            m.m1,
            m.m2,
            m.m4,
            m.m4_cutoff_rad_s,
            m.hs_m,
            m.tz_s,
            m.t1_s,
            m.tp_s,
        ];
        if m.m0 > 0.0 && all.iter().all(|v| v.is_finite()) {
            return Ok(self);
        }
        Err(RollError::InvalidParameter {
            name: "sea spectrum",
            reason: format!(
                "{:?} has moments or periods out of the range of numbers ({m:?})",
                self.kind
            ),
        })
    }

    /// What the spectrum is, with its parameters.
    pub fn kind(&self) -> &SpectrumKind {
        &self.kind
    }

    /// S(ω) in m²·s/rad (0 for ω ≤ 0 or NaN).
    pub fn density(&self, omega: f64) -> f64 {
        if omega.is_nan() || omega <= 0.0 {
            return 0.0;
        }
        match &self.shape {
            Shape::TwoParameter { a, b } => {
                let w4 = omega.powi(4);
                let e = (-b / w4).exp();
                if e == 0.0 {
                    // Far below the peak, where ω⁻⁵ may overflow.
                    return 0.0;
                }
                a / (w4 * omega) * e
            }
            Shape::Jonswap {
                c,
                omega_p,
                gamma,
                sigma_a,
                sigma_b,
            } => {
                let t = omega_p / omega;
                let sigma = if omega <= *omega_p { sigma_a } else { sigma_b };
                let d = (omega - omega_p) / (sigma * omega_p);
                let e = (-1.25 * t.powi(4)).exp();
                if e == 0.0 {
                    // Far below the peak, where ω⁻⁵ may overflow.
                    return 0.0;
                }
                c / omega.powi(5) * e * gamma.powf((-0.5 * d * d).exp())
            }
            Shape::Table(t) => t.eval(omega),
        }
    }

    /// The peak frequency ω_p (rad/s): in closed form for the parametric
    /// spectra, the node of largest S for a table (the first if tied).
    pub fn peak_frequency(&self) -> f64 {
        match &self.shape {
            Shape::TwoParameter { b, .. } => (0.8 * b).powf(0.25),
            Shape::Jonswap { omega_p, .. } => *omega_p,
            Shape::Table(t) => {
                let mut best = 0;
                for (i, &v) in t.y.iter().enumerate() {
                    if v > t.y[best] {
                        best = i;
                    }
                }
                t.x[best]
            }
        }
    }

    /// ∫ ω^n·S dω over ω ≤ ω_p/t_lo, computed in t = ω_p/ω on panels of
    /// width `panel` (parametric spectra only; see the module doc).
    fn moment_t(&self, n: i32, t_lo: f64, panel: f64) -> f64 {
        let wp = self.peak_frequency();
        let (gx, gw) = gauss_legendre_unit(GL_POINTS);
        // S(ω)·ω^n·dω with ω = ω_p/t, dω = ω_p/t²·dt.
        let f = |t: f64| {
            if t <= 0.0 {
                return 0.0;
            }
            let w = wp / t;
            self.density(w) * w.powi(n) * wp / (t * t)
        };
        if t_lo < 1.0 {
            integrate(&f, t_lo, 1.0, panel, (&gx, &gw))
                + integrate(&f, 1.0, T_MAX, panel, (&gx, &gw))
        } else {
            integrate(&f, t_lo, T_MAX, panel, (&gx, &gw))
        }
    }

    /// The m4 cut-off ω_c (rad/s): 5·ω_p, or a table's last node.
    pub fn m4_cutoff(&self) -> f64 {
        match &self.shape {
            Shape::Table(t) => *t.x.last().unwrap_or(&0.0),
            _ => M4_CUTOFF_OVER_PEAK * self.peak_frequency(),
        }
    }

    /// ∫ ω^n·S(ω) dω over (0, ∞) for n ≤ 3 (finite for every spectrum here).
    pub fn moment(&self, n: i32) -> f64 {
        match &self.shape {
            Shape::Table(t) => t.moment_weighted(n, |_| 1.0),
            _ => self.moment_t(n, 0.0, PANEL_T),
        }
    }

    fn moments_with(&self, panel: f64) -> SpectralMoments {
        let (m0, m1, m2, m4) = match &self.shape {
            Shape::Table(t) => (
                t.moment_weighted(0, |_| 1.0),
                t.moment_weighted(1, |_| 1.0),
                t.moment_weighted(2, |_| 1.0),
                t.moment_weighted(4, |_| 1.0),
            ),
            _ => (
                self.moment_t(0, 0.0, panel),
                self.moment_t(1, 0.0, panel),
                self.moment_t(2, 0.0, panel),
                self.moment_t(4, 1.0 / M4_CUTOFF_OVER_PEAK, panel),
            ),
        };
        SpectralMoments {
            m0,
            m1,
            m2,
            m4,
            m4_cutoff_rad_s: self.m4_cutoff(),
            hs_m: 4.0 * m0.sqrt(),
            tz_s: TAU * (m0 / m2).sqrt(),
            t1_s: TAU * m0 / m1,
            tp_s: TAU / self.peak_frequency(),
        }
    }

    /// m0, m1, m2, m4 and the periods Tz, T1, Tp.
    pub fn moments(&self) -> SpectralMoments {
        self.moments_with(PANEL_T)
    }

    /// The band [ω_lo, ω_hi] (rad/s) on either side of the peak outside
    /// which S < `fraction`·S(ω_p), found by bisection (a table's own range
    /// bounds it). The default band of the realisations is `band(0.01)`.
    pub fn band(&self, fraction: f64) -> Result<(f64, f64)> {
        positive("band fraction", fraction)?;
        if fraction >= 1.0 {
            return Err(RollError::InvalidParameter {
                name: "band fraction",
                reason: format!("must be < 1, got {fraction}"),
            });
        }
        let wp = self.peak_frequency();
        let level = fraction * self.density(wp);
        let (lo_lim, hi_lim) = match &self.shape {
            Shape::Table(t) => (t.x[0], *t.x.last().unwrap_or(&wp)),
            _ => (wp / T_MAX, wp * 1e3),
        };
        // S − level changes sign once on each side for the parametric
        // spectra; on a table this finds the outermost crossing nearest the
        // peak, or the table's end.
        let edge = |a: f64, b: f64| -> f64 {
            let g = |w: f64| self.density(w) - level;
            if g(b) >= 0.0 {
                return b;
            }
            let (mut inside, mut out) = (a, b);
            for _ in 0..200 {
                let m = 0.5 * (inside + out);
                if g(m) >= 0.0 {
                    inside = m;
                } else {
                    out = m;
                }
            }
            0.5 * (inside + out)
        };
        Ok((edge(wp, lo_lim), edge(wp, hi_lim)))
    }
}

#[cfg(test)]
mod tests;
