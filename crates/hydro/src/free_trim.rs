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

/// How each heel is balanced.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Solver {
    /// Newton on l_e(τ), with the draught solved for V0 at every trim.
    #[default]
    Newton,
    /// Krylov–Dargnies stepping: predict the next waterplane by an
    /// equivolume inclination about the axis of floatation (through F, with
    /// the trim rate that keeps l_e = 0 to first order), then correct the
    /// residuals (V − V0, l_e) jointly in (c, τ) with the analytic Jacobian.
    Krylov,
}

impl std::str::FromStr for Solver {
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

/// The water a hull is balanced in: calm (the plane, [`Calm`]) or a wave
/// ([`crate::wave`]). `float` is the state displacing V0 whose vertical is
/// `n`, warm-started from the mean-plane offset `guess`; `at_plane` the state
/// at a given mean plane. The balance itself (Newton on l_e, the bracketing
/// fallback, H_L, the curve's summary) is the same in both.
pub(crate) trait Water: Sync {
    fn float(&self, hull: &Hull, n: &Vec3, v0: f64, guess: Option<f64>) -> Result<Submerged>;
    fn at_plane(&self, hull: &Hull, plane: &Waterplane) -> Result<Submerged>;
}

/// Calm water: the plane, through [`Hull::float_at`] and [`Hull::submerged`].
pub(crate) struct Calm;

impl Water for Calm {
    fn float(&self, hull: &Hull, n: &Vec3, v0: f64, guess: Option<f64>) -> Result<Submerged> {
        hull.float_at(n, v0, guess)
    }
    fn at_plane(&self, hull: &Hull, plane: &Waterplane) -> Result<Submerged> {
        Ok(hull.submerged(plane))
    }
}

struct Balanced {
    tau: f64,
    sub: Submerged,
    /// G at this orientation (the liquids moved).
    g: Vec3,
    frame: AxisFrame,
    le: f64,
    dle: f64,
}

impl Hull {
    fn state(
        &self,
        load: &Loading,
        o: &Orientation,
        eta: f64,
        tau: f64,
        guess: Option<f64>,
    ) -> Result<Balanced> {
        self.state_in(&Calm, load, o, eta, tau, guess)
    }

    fn state_in(
        &self,
        water: &dyn Water,
        load: &Loading,
        o: &Orientation,
        eta: f64,
        tau: f64,
        guess: Option<f64>,
    ) -> Result<Balanced> {
        let frame = o.frame(eta, tau);
        let sub = water.float(self, &frame.n, load.volume, guess)?;
        let (g, t) = load.gravity(&frame.n)?;
        let r = sub.cob - g;
        let le = frame.e.dot(&r);
        // d(B − G)/dτ = −(I_F/V − T)·dn/dτ at constant volume.
        let eff = sub.inertia_tensor() / sub.volume - t;
        let dle = frame.de.dot(&r) - frame.e.dot(&(eff * frame.dn));
        Ok(Balanced {
            tau,
            sub,
            g,
            frame,
            le,
            dle,
        })
    }

    /// Newton on l_e(τ) from τ0; the converged state, or `None`.
    fn newton_balance(
        &self,
        load: &Loading,
        o: &Orientation,
        eta: f64,
        tau0: f64,
        guess: Option<f64>,
    ) -> Result<Option<Balanced>> {
        self.newton_balance_in(&Calm, load, o, eta, tau0, guess)
    }

    /// [`Hull::newton_balance`] in any water.
    fn newton_balance_in(
        &self,
        water: &dyn Water,
        load: &Loading,
        o: &Orientation,
        eta: f64,
        tau0: f64,
        guess: Option<f64>,
    ) -> Result<Option<Balanced>> {
        let mut s = self.state_in(water, load, o, eta, tau0, guess)?;
        for _ in 0..40 {
            if s.le.abs() <= BALANCE_TOL {
                return Ok(Some(s));
            }
            if s.dle == 0.0 || !s.dle.is_finite() {
                return Ok(None);
            }
            let step = (-s.le / s.dle).clamp(-0.2, 0.2);
            let mut lambda = 1.0;
            let mut next = None;
            for _ in 0..10 {
                if let Ok(t) = self.state_in(
                    water,
                    load,
                    o,
                    eta,
                    s.tau + lambda * step,
                    Some(s.sub.plane.c),
                ) && t.le.abs() < s.le.abs()
                {
                    next = Some(t);
                    break;
                }
                lambda *= 0.5;
            }
            match next {
                Some(t) => s = t,
                None => return Ok(None),
            }
        }
        Ok(None)
    }

    /// One Krylov–Dargnies step from the balanced state `b` at heel η0 to η1,
    /// predicted at `guess` (τ, c) when given, else by the tangent: `None`
    /// when the corrector does not converge (the caller falls back).
    ///
    /// The corrector's Jacobian is the analytic one plus `learned`, a
    /// secant correction carried from step to step: in a wave the analytic
    /// Jacobian leaves out the wave slope's part (dV/dτ and dl_e/dτ see the
    /// surface turn with n), which makes the corrector converge only
    /// linearly. Each corrector step whose residuals stand well above the
    /// tolerances updates it by Broyden's rule, J·Δx = ΔF after the update,
    /// in the variables (c, τ·√A_WL) (both lengths). In calm water the
    /// analytic Jacobian is exact and the correction stays second order.
    #[allow(clippy::too_many_arguments)]
    fn krylov_step(
        &self,
        water: &dyn Water,
        load: &Loading,
        o: &Orientation,
        eta0: f64,
        b: &Balanced,
        eta1: f64,
        guess: Option<(f64, f64)>,
        learned: &mut [[f64; 2]; 2],
    ) -> Result<Option<Balanced>> {
        // ∂n/∂η and ∂e/∂η of the closed-form frame, by central differences.
        let h = 1e-6;
        let (fp, fm) = (o.frame(eta0 + h, b.tau), o.frame(eta0 - h, b.tau));
        let dn_eta = (fp.n - fm.n) / (2.0 * h);
        let de_eta = (fp.e - fm.e) / (2.0 * h);
        let r = b.sub.cob - b.g;
        let (_, t0) = load.gravity(&b.frame.n)?;
        let eff = b.sub.inertia_tensor() / b.sub.volume - t0;
        let dle_eta = de_eta.dot(&r) - b.frame.e.dot(&(eff * dn_eta));
        if b.dle == 0.0 {
            return Ok(None);
        }
        // Predictor: the trim rate keeping l_e = 0, and the plane through F.
        let (mut tau, mut c) = guess.unwrap_or_else(|| {
            let tau = b.tau - dle_eta / b.dle * (eta1 - eta0);
            (tau, b.sub.cof.dot(&o.frame(eta1, tau).n))
        });
        let vtol = crate::displacement::VOLUME_RTOL * self.volume();
        // (c, τ) and the residuals (V − V0, l_e) of the last step to learn from.
        let mut last: Option<([f64; 2], [f64; 2])> = None;
        for _ in 0..8 {
            let f = o.frame(eta1, tau);
            let sub = water.at_plane(self, &Waterplane { n: f.n, c })?;
            if sub.volume <= 0.0 || sub.area <= 0.0 {
                return Ok(None);
            }
            let (g, t) = load.gravity(&f.n)?;
            let r = sub.cob - g;
            let le = f.e.dot(&r);
            let dv = sub.volume - load.volume;
            let inertia = sub.inertia_tensor();
            let dle_tau_v = f.de.dot(&r) - f.e.dot(&((inertia / sub.volume - t) * f.dn));
            if dv.abs() <= vtol && le.abs() <= BALANCE_TOL {
                return Ok(Some(Balanced {
                    tau,
                    sub,
                    g,
                    frame: f,
                    le,
                    dle: dle_tau_v,
                }));
            }
            // Jacobian of (V, l_e) in (c, τ) at this plane.
            let a = sub.area;
            let fdn = sub.cof.dot(&f.dn);
            let (v_c, v_t) = (a, -a * fdn);
            let le_c = f.e.dot(&((sub.cof - sub.cob) * (a / sub.volume)));
            let db_t =
                (-(inertia * f.dn) - (sub.cof - sub.cob) * (a * fdn)) / sub.volume + t * f.dn;
            let le_t = f.de.dot(&r) + f.e.dot(&db_t);
            let (x, fx) = ([c, tau], [dv, le]);
            let mut jac = [[v_c, v_t], [le_c, le_t]];
            for i in 0..2 {
                for j in 0..2 {
                    jac[i][j] += learned[i][j];
                }
            }
            if let Some((x0, f0)) = last {
                // Broyden: J += (ΔF − J·Δx)·(S²Δx)ᵀ / (Δxᵀ·S²·Δx), S = diag(1, √A_WL).
                let dx = [x[0] - x0[0], x[1] - x0[1]];
                let w = [dx[0], dx[1] * a];
                let den = dx[0] * w[0] + dx[1] * w[1];
                if den > 0.0 && den.is_finite() {
                    for i in 0..2 {
                        let res = (fx[i] - f0[i]) - (jac[i][0] * dx[0] + jac[i][1] * dx[1]);
                        for j in 0..2 {
                            learned[i][j] += res * w[j] / den;
                            jac[i][j] += res * w[j] / den;
                        }
                    }
                }
            }
            // Learn only from residuals well above round-off.
            last = (dv.abs() > 1e3 * vtol || le.abs() > 1e3 * BALANCE_TOL).then_some((x, fx));
            let [[v_c, v_t], [le_c, le_t]] = jac;
            let det = v_c * le_t - v_t * le_c;
            if det == 0.0 || !det.is_finite() {
                return Ok(None);
            }
            c -= (dv * le_t - v_t * le) / det;
            tau -= (v_c * le - le_c * dv) / det;
        }
        Ok(None)
    }

    /// H_L for a balanced state (None when n does not depend on τ).
    fn longitudinal_metacentric_height(s: &Balanced) -> Option<f64> {
        let d2 = s.frame.dn.norm_squared();
        (d2 > 1e-20).then(|| -(s.frame.e.dot(&s.frame.dn)) * s.dle / d2)
    }

    /// Every root of l_e(τ) by bracketing over `range` (rad) in `steps`,
    /// each refined by Newton; returns (τ, H_L) of each root found.
    pub(crate) fn balance_roots(
        &self,
        load: &Loading,
        o: &Orientation,
        eta: f64,
        range: (f64, f64),
        steps: usize,
    ) -> Result<Vec<(f64, Option<f64>, f64)>> {
        self.balance_roots_in(&Calm, load, o, eta, range, steps)
    }

    /// [`Hull::balance_roots`] in any water.
    fn balance_roots_in(
        &self,
        water: &dyn Water,
        load: &Loading,
        o: &Orientation,
        eta: f64,
        range: (f64, f64),
        steps: usize,
    ) -> Result<Vec<(f64, Option<f64>, f64)>> {
        let taus: Vec<f64> = (0..=steps)
            .map(|k| range.0 + (range.1 - range.0) * k as f64 / steps as f64)
            .collect();
        let mut les = Vec::with_capacity(taus.len());
        let mut guess = None;
        for &t in &taus {
            let s = self.state_in(water, load, o, eta, t, guess)?;
            guess = Some(s.sub.plane.c);
            les.push(s.le);
        }
        let mut roots = vec![];
        for k in 0..steps {
            if les[k] == 0.0 || les[k].signum() != les[k + 1].signum() {
                // Bisect to a tight bracket, then polish with Newton.
                let (mut a, mut b, mut fa) = (taus[k], taus[k + 1], les[k]);
                for _ in 0..30 {
                    let m = 0.5 * (a + b);
                    let fm = self.state_in(water, load, o, eta, m, None)?.le;
                    if fm.signum() == fa.signum() {
                        a = m;
                        fa = fm;
                    } else {
                        b = m;
                    }
                }
                if let Some(s) = self.newton_balance_in(water, load, o, eta, 0.5 * (a + b), None)? {
                    roots.push((s.tau, Self::longitudinal_metacentric_height(&s), s.le));
                }
            }
        }
        Ok(roots)
    }

    /// The upright waterplane of a loading: heel 0, the trim balanced (B on
    /// the vertical through G in the plane of symmetry), and its
    /// hydrostatics with G, so that GM_T = KM − KG there. This is the
    /// reference for GM0 whether or not the upright is stable in heel.
    pub fn upright(&self, load: &Loading, rho: f64) -> Result<crate::Hydrostatics> {
        crate::error::positive("density", rho)?;
        self.check_load(load)?;
        let o = Orientation {
            axis: Axis::Y,
            theta0: 0.0,
            psi: 0.0,
        };
        let stable =
            |s: &Balanced| Self::longitudinal_metacentric_height(s).is_none_or(|h| h > -NEUTRAL_HL);
        let s = match self.newton_balance(load, &o, 0.0, 0.0, None)? {
            Some(s) if stable(&s) => s,
            _ => {
                let range = (-80f64.to_radians(), 80f64.to_radians());
                let roots = self.balance_roots(load, &o, 0.0, range, 48)?;
                let best = roots
                    .iter()
                    .filter(|r| r.1.is_none_or(|h| h > -NEUTRAL_HL))
                    .min_by(|a, b| a.0.abs().total_cmp(&b.0.abs()))
                    .ok_or_else(|| match roots.iter().filter_map(|r| r.1).reduce(f64::max) {
                        Some(hl_m) => HydroError::UnstableInPitch {
                            roots: roots.len(),
                            hl_m,
                        },
                        None => HydroError::Unbalanced {
                            from_deg: 0.0,
                            to_deg: 0.0,
                        },
                    })?;
                self.newton_balance(load, &o, 0.0, best.0, None)?
                    .ok_or(HydroError::Unbalanced {
                        from_deg: 0.0,
                        to_deg: 0.0,
                    })?
            }
        };
        load.hydrostatics(&s.sub, rho)
    }

    /// The balanced (free-trim) GZ curve about the reference axis of `o`.
    ///
    /// Heels are in degrees, strictly increasing. Each heel is balanced by
    /// Newton warm-started from its neighbour (marching out from zero heel);
    /// where Newton fails or lands on an unstable balance, the trim range is
    /// bracketed for a stable root; a heel with none is unbalanced.
    pub fn gz_free_trim(
        &self,
        load: &Loading,
        heels_deg: &[f64],
        o: &Orientation,
    ) -> Result<FreeTrimCurve> {
        self.gz_free_trim_with(load, heels_deg, o, Solver::Newton)
    }

    /// [`Hull::gz_free_trim`] with a chosen [`Solver`].
    pub fn gz_free_trim_with(
        &self,
        load: &Loading,
        heels_deg: &[f64],
        o: &Orientation,
        solver: Solver,
    ) -> Result<FreeTrimCurve> {
        self.gz_free_trim_in(&Calm, load, heels_deg, o, solver)
    }

    /// [`Hull::gz_free_trim_with`] in any water.
    pub(crate) fn gz_free_trim_in(
        &self,
        water: &dyn Water,
        load: &Loading,
        heels_deg: &[f64],
        o: &Orientation,
        solver: Solver,
    ) -> Result<FreeTrimCurve> {
        check_heels(heels_deg)?;
        finite("initial trim", o.theta0)?;
        finite("azimuth", o.psi)?;
        if o.theta0.abs() >= std::f64::consts::FRAC_PI_2 {
            return Err(HydroError::InvalidParameter {
                name: "initial trim",
                reason: "must be within ±90 deg".into(),
            });
        }
        self.check_load(load)?;
        let start = heels_deg
            .iter()
            .enumerate()
            .min_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
            .map(|(i, _)| i)
            .unwrap_or(0);
        let mut points: Vec<Option<FreeTrimPoint>> = vec![None; heels_deg.len()];
        let tau_start = 0.0;
        let order: Vec<Vec<usize>> = vec![
            (start..heels_deg.len()).collect(),
            (0..start).rev().collect(),
        ];
        for run in order {
            let mut tau = tau_start;
            let mut c_guess = None;
            let mut prev: Option<(f64, Balanced)> = None;
            // The run's last balanced (η, τ, c), for the stepper's predictor.
            let mut trail: Vec<(f64, f64, f64)> = vec![];
            // The corrector's learned Jacobian correction (see krylov_step).
            let mut learned = [[0.0; 2]; 2];
            for i in run {
                let eta = heels_deg[i].to_radians();
                if let (Solver::Krylov, Some((eta0, b))) = (solver, prev.as_ref())
                    && let Some(s) = self.krylov_step(
                        water,
                        load,
                        o,
                        *eta0,
                        b,
                        eta,
                        extrapolate(&trail, eta),
                        &mut learned,
                    )?
                {
                    let hl = Self::longitudinal_metacentric_height(&s);
                    if hl.is_none_or(|h| h > -NEUTRAL_HL) {
                        points[i] = Some(self.point(heels_deg[i], &s, true, hl));
                        tau = s.tau;
                        c_guess = Some(s.sub.plane.c);
                        trail.push((eta, s.tau, s.sub.plane.c));
                        prev = Some((eta, s));
                        continue;
                    }
                }
                let (p, next) = self.balance_point_in(water, load, o, eta, tau, c_guess)?;
                prev = None;
                trail.clear();
                learned = [[0.0; 2]; 2];
                if solver == Solver::Krylov
                    && p.balanced
                    && o.axis != Axis::Fixed
                    && let Some((t, c)) = next
                {
                    prev = Some((eta, self.state_in(water, load, o, eta, t, Some(c))?));
                    trail.push((eta, t, c));
                }
                if let Some((t, c)) = next {
                    tau = t;
                    c_guess = Some(c);
                }
                points[i] = Some(p);
            }
        }
        let mut points: Vec<FreeTrimPoint> = points
            .into_iter()
            .map(|p| p.expect("every heel visited"))
            .collect();
        // Heels as given (30, not 29.999999999999996 from the radians).
        for (p, &h) in points.iter_mut().zip(heels_deg) {
            p.heel_deg = h;
        }
        // l_d and the summary over the balanced run containing the start.
        // A fixed-trim curve is defined everywhere, balanced or not.
        let defined = |p: &FreeTrimPoint| p.balanced || o.axis == Axis::Fixed;
        let (mut a, mut b) = (start, start);
        while a > 0 && defined(&points[a - 1]) {
            a -= 1;
        }
        while b + 1 < points.len() && defined(&points[b + 1]) {
            b += 1;
        }
        let mut summary = GzSummary::default();
        if defined(&points[start]) {
            let heels: Vec<f64> = points[a..=b]
                .iter()
                .map(|p| p.heel_deg.to_radians())
                .collect();
            let gz: Vec<f64> = points[a..=b]
                .iter()
                .map(|p| p.gz_m.unwrap_or(0.0))
                .collect();
            let ld = dynamic_arm(&heels, &gz, 0.0);
            for (p, l) in points[a..=b].iter_mut().zip(ld) {
                p.ld_mrad = Some(l);
            }
            summary = summarise(&heels, &gz);
            // GM0 is GM_T of the upright (heel 0) waterplane, not the
            // sampled curve's slope at 0.
            summary.gm0_m = None;
            if let Some(p) = points[a..=b].iter().find(|p| p.heel_deg == 0.0)
                && let (Some(t), Some(phi), Some(theta)) =
                    (p.draft_m, p.analytic_heel_deg, p.analytic_trim_deg)
            {
                let plane = Waterplane::from_draft_heel_trim(t, phi, theta)?;
                summary.gm0_m = load
                    .hydrostatics(&water.at_plane(self, &plane)?, 1.0)?
                    .gmt_m;
            }
        }
        let mut gaps = vec![];
        let mut k = 0;
        while k < points.len() {
            if !points[k].balanced {
                let s = k;
                while k + 1 < points.len() && !points[k + 1].balanced {
                    k += 1;
                }
                gaps.push([points[s].heel_deg, points[k].heel_deg]);
            }
            k += 1;
        }
        Ok(FreeTrimCurve {
            axis: o.axis,
            initial_trim_deg: o.theta0.to_degrees(),
            azimuth_deg: o.psi.to_degrees(),
            points,
            summary,
            unbalanced_intervals_deg: gaps,
        })
    }

    /// One heel: the point, and the (τ, c) to warm-start the next heel.
    #[allow(clippy::type_complexity)]
    fn balance_point_in(
        &self,
        water: &dyn Water,
        load: &Loading,
        o: &Orientation,
        eta: f64,
        tau0: f64,
        c_guess: Option<f64>,
    ) -> Result<(FreeTrimPoint, Option<(f64, f64)>)> {
        let heel_deg = eta.to_degrees();
        if o.axis == Axis::Fixed {
            let s = self.state_in(water, load, o, eta, 0.0, c_guess)?;
            let p = self.point(heel_deg, &s, s.le.abs() <= 1e-9, None);
            let c = s.sub.plane.c;
            return Ok((p, Some((0.0, c))));
        }
        // For z' at zero heel (or 180°) the waterplane is the initial one
        // whatever the twist: this is the reference position, at twist 0,
        // balanced only if the initial waterplane is. Its GZ is then zero
        // for G in the plane of symmetry, by construction.
        if o.axis == Axis::Z && eta.sin().abs() < 1e-12 {
            let s = self.state_in(water, load, o, eta, 0.0, c_guess)?;
            let c = s.sub.plane.c;
            if s.le.abs() <= BALANCE_TOL {
                return Ok((self.point(heel_deg, &s, true, None), Some((0.0, c))));
            }
            return Ok((unbalanced(heel_deg, s.le), Some((0.0, c))));
        }
        // For z' a twist beyond ±90° turns the heel to the other side: such
        // a root is not a balance of this heel (Pawłowski: the rig "turns by
        // 180° around Oz'"), so the twist stays within (−90°, 90°), with the
        // margin of the bracket below: at ±90° the inclination is a pure
        // trim, balanced trivially, not a heel.
        use std::f64::consts::{PI, TAU};
        let limit = 89.5f64.to_radians();
        let same_side =
            |tau: f64| o.axis != Axis::Z || ((tau + PI).rem_euclid(TAU) - PI).abs() <= limit;
        let stable = |s: &Balanced| {
            same_side(s.tau)
                && Self::longitudinal_metacentric_height(s).is_none_or(|h| h > -NEUTRAL_HL)
        };
        if let Some(s) = self.newton_balance_in(water, load, o, eta, tau0, c_guess)?
            && stable(&s)
        {
            let hl = Self::longitudinal_metacentric_height(&s);
            let c = s.sub.plane.c;
            return Ok((self.point(heel_deg, &s, true, hl), Some((s.tau, c))));
        }
        // Bracket: the twist within ±90° for z', the trim within ±80° otherwise.
        let range = match o.axis {
            Axis::Z => (-89.5f64.to_radians(), 89.5f64.to_radians()),
            _ => (-80f64.to_radians(), 80f64.to_radians()),
        };
        let roots = self.balance_roots_in(water, load, o, eta, range, 48)?;
        let best = roots
            .iter()
            .filter(|r| same_side(r.0) && r.1.is_none_or(|h| h > -NEUTRAL_HL))
            .min_by(|a, b| (a.0 - tau0).abs().total_cmp(&(b.0 - tau0).abs()));
        match best {
            Some(&(tau, _, _)) => {
                let s = self
                    .newton_balance_in(water, load, o, eta, tau, None)?
                    .ok_or(HydroError::NoConvergence {
                        method: "free-trim balance",
                        reason: format!("root at heel {heel_deg} deg lost on refinement"),
                    })?;
                let hl = Self::longitudinal_metacentric_height(&s);
                let c = s.sub.plane.c;
                Ok((self.point(heel_deg, &s, true, hl), Some((s.tau, c))))
            }
            None => {
                // Unbalanced: report the smallest |l_e| seen at tau0.
                let s = self.state_in(water, load, o, eta, tau0, c_guess)?;
                let le = roots
                    .iter()
                    .map(|r| r.2)
                    .fold(s.le, |a, b| if b.abs() < a.abs() { b } else { a });
                Ok((unbalanced(heel_deg, le), None))
            }
        }
    }

    fn point(&self, heel_deg: f64, s: &Balanced, balanced: bool, hl: Option<f64>) -> FreeTrimPoint {
        let n = s.frame.n;
        let e = s.frame.e;
        let r = s.sub.cob - s.g;
        let (phi, theta) = Waterplane::angles_of(&n);
        let eta2 = n.cross(&e);
        let inertia = s.sub.inertia_tensor();
        let j_eta = e.dot(&(inertia * e));
        let j_xi = eta2.dot(&(inertia * eta2));
        let d = e.dot(&(inertia * eta2));
        let (chi, jt) = if j_eta > 0.0 {
            ((d / j_eta).atan(), j_xi - d * d / j_eta)
        } else {
            (0.0, j_xi)
        };
        FreeTrimPoint {
            heel_deg,
            balanced,
            gz_m: Some(crate::gz::righting_arm(&e, &r, &n)),
            le_m: s.le,
            trim_deg: Some(s.tau.to_degrees()),
            ld_mrad: None,
            bz_m: Some(-r.dot(&n)),
            analytic_heel_deg: Some(phi.to_degrees()),
            analytic_trim_deg: Some(theta.to_degrees()),
            chi_deg: Some(chi.to_degrees()),
            bmt_m: Some(jt / s.sub.volume),
            hl_m: hl,
            draft_m: s.sub.plane.draft_at_origin(),
        }
    }
}

/// A point where the hull does not balance, with the smallest |l_e| seen.
/// The stepper's predictor (τ, c) at heel η: the Lagrange polynomial
/// through the run's last [`TRAIL`] balanced (η, τ, c) (the cubic, which
/// errs by O(Δη⁴) where the tangent errs by O(Δη²)); `None` with fewer
/// than three or a repeated heel.
fn extrapolate(trail: &[(f64, f64, f64)], eta: f64) -> Option<(f64, f64)> {
    let pts = &trail[trail.len().saturating_sub(TRAIL)..];
    if pts.len() < 3 {
        return None;
    }
    let (mut tau, mut c) = (0.0, 0.0);
    for (i, p) in pts.iter().enumerate() {
        let l: f64 = pts
            .iter()
            .enumerate()
            .filter(|&(j, _)| j != i)
            .map(|(_, q)| (eta - q.0) / (p.0 - q.0))
            .product();
        tau += l * p.1;
        c += l * p.2;
    }
    (tau.is_finite() && c.is_finite()).then_some((tau, c))
}

/// The balanced heels the stepper's predictor extrapolates from.
const TRAIL: usize = 4;

fn unbalanced(heel_deg: f64, le: f64) -> FreeTrimPoint {
    FreeTrimPoint {
        heel_deg,
        balanced: false,
        gz_m: None,
        le_m: le,
        trim_deg: None,
        ld_mrad: None,
        bz_m: None,
        analytic_heel_deg: None,
        analytic_trim_deg: None,
        chi_deg: None,
        bmt_m: None,
        hl_m: None,
        draft_m: None,
    }
}

/// Whether a balance root is a minimum or a maximum of the dynamic arm.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RootKind {
    /// A minimum of l_d over the trim (H_L > 0): a stable balance, the
    /// GZ curve of minimum stability when it is the absolute minimum.
    Minimum,
    /// A maximum of l_d (H_L < 0): an unstable balance.
    Maximum,
    /// H_L is undefined (the trim does not move the waterplane).
    Degenerate,
}

/// One balance root found by an azimuth scan.
#[derive(Debug, Clone, Serialize)]
pub struct ScanRoot {
    /// The trim or twist τ (deg).
    pub trim_deg: f64,
    /// GZ there (m).
    pub gz_m: f64,
    /// l_d = BZ − a there (m·rad).
    pub ld_mrad: f64,
    /// H_L (m).
    pub hl_m: Option<f64>,
    /// Minimum or maximum of l_d.
    pub kind: RootKind,
    /// Whether this root has the absolute minimum l_d of all roots.
    pub minimum_stability: bool,
}

/// l_e, GZ and l_d against the trim (or twist) at one heel.
#[derive(Debug, Clone, Serialize)]
pub struct AzimuthScan {
    /// The heel η (deg).
    pub heel_deg: f64,
    /// The trim angles scanned (deg).
    pub trim_deg: Vec<f64>,
    /// l_e at each (m).
    pub le_m: Vec<f64>,
    /// GZ at each (m).
    pub gz_m: Vec<f64>,
    /// l_d = BZ − a at each (m·rad), a = BZ upright.
    pub ld_mrad: Vec<f64>,
    /// Every root of l_e, classified.
    pub roots: Vec<ScanRoot>,
}

impl Hull {
    /// Scans the trim (the twist Ψ − ψ for the z' axis) over the full
    /// circle at heel `heel_deg` in `steps` steps, and finds and classifies
    /// every balance root. l_d is taken as BZ − a (the classic identity).
    pub fn azimuth_scan(
        &self,
        load: &Loading,
        heel_deg: f64,
        o: &Orientation,
        steps: usize,
    ) -> Result<AzimuthScan> {
        finite("heel", heel_deg)?;
        if !(heel_deg > -180.0 && heel_deg <= 180.0) {
            return Err(HydroError::InvalidParameter {
                name: "heel",
                reason: format!("must be within (-180, 180] deg, got {heel_deg}"),
            });
        }
        if !(8..=100_000).contains(&steps) {
            return Err(HydroError::InvalidParameter {
                name: "steps",
                reason: format!("must be in 8..=100000, got {steps}"),
            });
        }
        if o.axis == Axis::Fixed {
            return Err(HydroError::InvalidParameter {
                name: "axis",
                reason: "a scan needs a reference axis x, y or z".into(),
            });
        }
        self.check_load(load)?;
        let eta = heel_deg.to_radians();
        let upright = self.state(load, o, 0.0, 0.0, None)?;
        let a = -(upright.sub.cob - upright.g).dot(&upright.frame.n);
        let pi = std::f64::consts::PI;
        let (lo, hi) = match o.axis {
            Axis::Z => (-pi, pi),
            _ => (-85f64.to_radians(), 85f64.to_radians()),
        };
        let mut scan = AzimuthScan {
            heel_deg,
            trim_deg: vec![],
            le_m: vec![],
            gz_m: vec![],
            ld_mrad: vec![],
            roots: vec![],
        };
        let mut guess = None;
        for k in 0..=steps {
            let tau = lo + (hi - lo) * k as f64 / steps as f64;
            let s = self.state(load, o, eta, tau, guess)?;
            guess = Some(s.sub.plane.c);
            let r = s.sub.cob - s.g;
            scan.trim_deg.push(tau.to_degrees());
            scan.le_m.push(s.le);
            scan.gz_m
                .push(crate::gz::righting_arm(&s.frame.e, &r, &s.frame.n));
            scan.ld_mrad.push(-r.dot(&s.frame.n) - a);
        }
        for (tau, hl, _) in self.balance_roots(load, o, eta, (lo, hi), steps)? {
            let s = self.state(load, o, eta, tau, None)?;
            let r = s.sub.cob - s.g;
            let kind = match hl {
                Some(h) if h > 0.0 => RootKind::Minimum,
                Some(_) => RootKind::Maximum,
                None => RootKind::Degenerate,
            };
            scan.roots.push(ScanRoot {
                trim_deg: tau.to_degrees(),
                gz_m: crate::gz::righting_arm(&s.frame.e, &r, &s.frame.n),
                ld_mrad: -r.dot(&s.frame.n) - a,
                hl_m: hl,
                kind,
                minimum_stability: false,
            });
        }
        if let Some(i) = (0..scan.roots.len())
            .min_by(|&i, &j| scan.roots[i].ld_mrad.total_cmp(&scan.roots[j].ld_mrad))
        {
            scan.roots[i].minimum_stability = true;
        }
        Ok(scan)
    }
}
