//! The balance in trim at one heel: Newton on l_e with its analytic
//! derivative, the Krylov step, the bracketing of every root, and H_L.

use super::*;

/// The water a hull is balanced in: calm (the plane, [`Calm`]) or a wave
/// ([`crate::wave`]). `float` is the state displacing V0 whose vertical is
/// `n`, warm-started from the mean-plane offset `guess`; `at_plane` the state
/// at a given mean plane. The balance itself (Newton on l_e, the bracketing
/// fallback, H_L, the curve's summary) is the same in both.
pub(crate) trait Water: Sync {
    fn float(&self, hull: &Hull, n: &Vec3, v0: f64, guess: Option<f64>) -> Result<Submerged>;
    fn at_plane(&self, hull: &Hull, plane: &Waterplane) -> Result<Submerged>;
    /// [`Water::at_plane`] with what the analytic Jacobian
    /// ([`residual_jacobian`]) leaves out of the derivatives at a fixed
    /// mean level for the axis `e` and the normal's derivatives
    /// `dn` = [∂n/∂τ, ∂n/∂η] (the wave slope's part, [`crate::wave`]):
    /// [`Slope`]; `None` when nothing (calm water).
    fn at_plane_slope(
        &self,
        hull: &Hull,
        plane: &Waterplane,
        _e: &Vec3,
        _dn: [Vec3; 2],
    ) -> Result<(Submerged, Option<Slope>)> {
        Ok((self.at_plane(hull, plane)?, None))
    }
    /// Whether the Krylov–Dargnies corrector may end on a Newton step
    /// whose remainder is bounded below the tolerances, without a surface
    /// to verify it ([`Hull::krylov_correct`]).
    fn bounded_steps(&self) -> bool {
        false
    }
    /// Whether this is calm water (where the balance starts from level
    /// trim; a wave's starts from the calm balance).
    fn is_calm(&self) -> bool {
        false
    }
}

/// The water's own parts of the derivatives at a fixed mean level that
/// the plane's analytic ones leave out ([`Water::at_plane_slope`]).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Slope {
    /// (∂V/∂q, ∂l_e/∂q) for q = τ (first) and η.
    pub(crate) jac: [[f64; 2]; 2],
    /// d·∂B/∂τ, d = n × e the righting arm's direction (GZ = d·(B − G)).
    pub(crate) arm_tau: f64,
}

/// The partial derivatives of the residuals (V − V0, l_e) at the mean
/// plane of `sub` in the mean level c, the trim τ and the heel η: rows V
/// and l_e, columns (c, τ, η). `f` is the frame, r = B − G, `t` the
/// liquids' tensor (G moves by −T·dn as n turns, [`Loading::gravity`]),
/// `f_eta` = (∂n/∂η, ∂e/∂η), and `slope` the water's own parts of the τ
/// and η columns ([`Water::at_plane_slope`]). Raising c adds the layer
/// A·dc at F: V_c = A, l_e_c = e·(F − B)·A/V. Turning n by dn at a fixed c
/// (the plane turns about the origin) adds the wedges: V_q = −A·(F·dn_q)
/// and V·dB = −I_F·dn_q − (F − B)·A·(F·dn_q), so
/// l_e_q = de_q·r + e·(dB + T·dn_q). Exact in calm water, and in a wave
/// with the slope's parts.
pub(crate) fn residual_jacobian(
    sub: &Submerged,
    r: &Vec3,
    t: &crate::math::Mat3,
    f: &AxisFrame,
    f_eta: (Vec3, Vec3),
    slope: Option<[[f64; 2]; 2]>,
) -> [[f64; 3]; 2] {
    let a = sub.area;
    let inertia = sub.inertia_tensor();
    let col = |dn: &Vec3, de: &Vec3| {
        let fdn = sub.cof.dot(dn);
        let db = (-(inertia * dn) - (sub.cof - sub.cob) * (a * fdn)) / sub.volume + t * dn;
        (-a * fdn, de.dot(r) + f.e.dot(&db))
    };
    let (mut v_t, mut le_t) = col(&f.dn, &f.de);
    let (mut v_e, mut le_e) = col(&f_eta.0, &f_eta.1);
    if let Some([[sv_t, sle_t], [sv_e, sle_e]]) = slope {
        v_t += sv_t;
        le_t += sle_t;
        v_e += sv_e;
        le_e += sle_e;
    }
    let le_c = f.e.dot(&((sub.cof - sub.cob) * (a / sub.volume)));
    [[a, v_t, v_e], [le_c, le_t, le_e]]
}

/// What the Krylov–Dargnies corrector carries from heel to heel of a run
/// ([`Hull::krylov_correct`]).
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Corrector {
    /// The secant correction of an inexact Jacobian (Broyden's).
    learned: [[f64; 2]; 2],
    /// The last surface's (c, τ, η) and its exact Jacobian (rows V and
    /// l_e, columns c, τ, η).
    last: Option<([f64; 3], [[f64; 3]; 2])>,
    /// The heel η of the last corrector step that was verified by a
    /// surface, and each row's [`curvature`] along that step: along the
    /// direction in which the predictor errs.
    along_step: Option<(f64, [f64; 2])>,
}

/// The factor on the estimated curvature in [`Hull::krylov_correct`]'s
/// bound of a Newton step's remainder.
pub(super) const REMAINDER_SAFETY: f64 = 10.0;

/// The span of heel (rad, about 11.5°) over which a curvature measured
/// along a corrector step is used to bound the remainder of another.
pub(super) const CURVATURE_SPAN: f64 = 0.2;

/// Each residual row's gradient change per unit distance between two
/// surfaces at x0 and x1 = (c, τ, η) with the exact Jacobians J0 and J1,
/// |∇F_i(x1) − ∇F_i(x0)| / |x1 − x0| in the lengths (c, L·τ, L·η),
/// L = √A_WL: an estimate of the Lipschitz constant K_i of ∇F_i, whose
/// Taylor remainder after a step Δ is at most ½·K_i·|Δ|². `None` when the
/// surfaces coincide or anything is not finite.
fn curvature(
    (x0, j0): ([f64; 3], &[[f64; 3]; 2]),
    (x1, j1): ([f64; 3], &[[f64; 3]; 2]),
    l: f64,
) -> Option<[f64; 2]> {
    let norm = |a: [f64; 3]| (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    let dist = norm([x1[0] - x0[0], l * (x1[1] - x0[1]), l * (x1[2] - x0[2])]);
    let k = [0, 1].map(|i| {
        let d = |c: usize| (j1[i][c] - j0[i][c]) / if c == 0 { 1.0 } else { l };
        norm([d(0), d(1), d(2)]) / dist
    });
    (dist > 0.0 && k.iter().all(|k| k.is_finite())).then_some(k)
}

/// The state one Newton step (Δc, Δτ) = `step` from the surface's `sub`
/// at the frame `f`, to first order, at the step's plane `plane`:
/// V + V_c·Δc + V_τ·Δτ and B + B_c·Δc + B_τ·Δτ, with V_c = A,
/// B_c = A·(F − B)/V (the layer at F), V_τ = −A·(F·n_τ) + V_τ^w and
/// B_τ = (−I_F·n_τ − A·(F·n_τ)·(F − B))/V plus the water's parts along e
/// and d = n × e ([`Slope`]). B's components in the plane (which make l_e
/// and GZ) err by O(Δ²); its component along n (BZ) lacks the wave's part
/// of its first-order term. The waterplane's area, F and moments stay the
/// surface's (they err by O(Δ)).
fn stepped(
    sub: &Submerged,
    f: &AxisFrame,
    slope: &Slope,
    step: [f64; 2],
    plane: Waterplane,
) -> Submerged {
    let (a, v) = (sub.area, sub.volume);
    let fdn = sub.cof.dot(&f.dn);
    let v_tau = -a * fdn + slope.jac[0][0];
    let b_c = (sub.cof - sub.cob) * (a / v);
    let b_tau = (-(sub.inertia_tensor() * f.dn) - (sub.cof - sub.cob) * (a * fdn)) / v
        + f.e * slope.jac[0][1]
        + f.n.cross(&f.e) * slope.arm_tau;
    Submerged {
        plane,
        volume: v + a * step[0] + v_tau * step[1],
        cob: sub.cob + b_c * step[0] + b_tau * step[1],
        ..*sub
    }
}

/// Calm water: the plane, through [`Hull::float_at`] and [`Hull::submerged`].
pub(crate) struct Calm;

impl Water for Calm {
    fn is_calm(&self) -> bool {
        true
    }
    fn float(&self, hull: &Hull, n: &Vec3, v0: f64, guess: Option<f64>) -> Result<Submerged> {
        hull.float_at(n, v0, guess)
    }
    fn at_plane(&self, hull: &Hull, plane: &Waterplane) -> Result<Submerged> {
        Ok(hull.submerged(plane))
    }
}

#[derive(Clone, Copy)]
pub(super) struct Balanced {
    pub(super) tau: f64,
    pub(super) sub: Submerged,
    /// G at this orientation (the liquids moved).
    pub(super) g: Vec3,
    pub(super) frame: AxisFrame,
    pub(super) le: f64,
    pub(super) dle: f64,
}

impl Balanced {
    /// The state at trim τ with the frame `frame`, the submerged state
    /// `sub`, G at this orientation `g` and the liquids' tensor `t`:
    /// l_e = e·r, r = B − G, and its derivative at constant volume
    /// dl_e/dτ = (de/dτ)·r − e·(I_F/V − T)·(dn/dτ) (B moves by
    /// −I_F·dn/V, G by −T·dn).
    fn new(tau: f64, sub: Submerged, g: Vec3, t: &crate::math::Mat3, frame: AxisFrame) -> Self {
        let r = sub.cob - g;
        let eff = sub.inertia_tensor() / sub.volume - t;
        Self {
            tau,
            sub,
            g,
            frame,
            le: frame.e.dot(&r),
            dle: frame.de.dot(&r) - frame.e.dot(&(eff * frame.dn)),
        }
    }
}

impl Hull {
    pub(super) fn state(
        &self,
        load: &Loading,
        o: &Orientation,
        eta: f64,
        tau: f64,
        guess: Option<f64>,
    ) -> Result<Balanced> {
        self.state_in(&Calm, load, o, eta, tau, guess)
    }

    pub(super) fn state_in(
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
        Ok(Balanced::new(tau, sub, g, &t, frame))
    }

    /// Newton on l_e(τ) from τ0; the converged state, or `None`.
    pub(super) fn newton_balance(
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
    pub(super) fn newton_balance_in(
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

    /// The tangent predictor of a Krylov–Dargnies step from the balanced
    /// state `b` at heel η0 to η1: the trim rate that keeps l_e = 0 to
    /// first order by the calm Jacobian, and the plane through F. `None`
    /// when dl_e/dτ vanishes.
    pub(super) fn krylov_tangent(
        &self,
        load: &Loading,
        o: &Orientation,
        eta0: f64,
        b: &Balanced,
        eta1: f64,
    ) -> Result<Option<(f64, f64)>> {
        if b.dle == 0.0 {
            return Ok(None);
        }
        let (dn_eta, de_eta) = o.frame_eta(eta0, b.tau);
        let r = b.sub.cob - b.g;
        let (_, t0) = load.gravity(&b.frame.n)?;
        let eff = b.sub.inertia_tensor() / b.sub.volume - t0;
        let dle_eta = de_eta.dot(&r) - b.frame.e.dot(&(eff * dn_eta));
        let tau = b.tau - dle_eta / b.dle * (eta1 - eta0);
        Ok(Some((tau, b.sub.cof.dot(&o.frame(eta1, tau).n))))
    }

    /// The Krylov–Dargnies corrector at heel η from the predicted `guess`
    /// (τ, c): Newton on the residuals (V − V0, l_e) jointly in (c, τ), at
    /// most `iterations` surfaces; the balanced state with, when the
    /// Jacobian is exact, the tangent (dτ/dη, dc/dη) of the balance there
    /// ([`residual_jacobian`]: J·(c', τ')ᵀ = −(∂V/∂η, ∂l_e/∂η)ᵀ, for the
    /// next heel's predictor); `None` when it does not converge (the caller
    /// falls back).
    ///
    /// The Jacobian is the analytic one plus the water's own part when it
    /// gives one ([`Water::at_plane_slope`]: in a wave the wave slope's
    /// part, the surface turning with n, which makes it exact). Without
    /// it, the corrector's `learned` secant correction, carried from step
    /// to step, is added: the analytic Jacobian alone would make the
    /// corrector converge only linearly in a wave. Each corrector step
    /// whose residuals stand well above the tolerances updates it by
    /// Broyden's rule, J·Δx = ΔF after the update, in the variables
    /// (c, τ·√A_WL) (both lengths). In calm water the analytic Jacobian is
    /// exact and the correction stays second order.
    ///
    /// With an exact Jacobian, where the water allows it
    /// ([`Water::bounded_steps`]), a Newton step Δ whose Taylor remainder
    /// ½·K_i·|Δ|² is below the tolerances ends the corrector without a
    /// surface to verify it. K_i, the curvature of row i ([`curvature`]),
    /// is the larger of two estimates, taken [`REMAINDER_SAFETY`] times
    /// over: from the surface before to this one, and along the last step
    /// that a surface verified within [`CURVATURE_SPAN`] of heel (the
    /// direction in which the predictor errs; the heel's path alone
    /// underestimates it about fivefold). The state is carried to the
    /// step's end to first order ([`stepped`]), which errs by the same
    /// second-order remainder.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn krylov_correct(
        &self,
        water: &dyn Water,
        load: &Loading,
        o: &Orientation,
        eta: f64,
        guess: (f64, f64),
        memo: &mut Corrector,
        iterations: usize,
    ) -> Result<Option<(Balanced, Option<[f64; 2]>)>> {
        let (mut tau, mut c) = guess;
        let vtol = crate::displacement::VOLUME_RTOL * self.volume();
        // (c, τ) and the residuals (V − V0, l_e) of the last step to learn from.
        let mut last: Option<([f64; 2], [f64; 2])> = None;
        for _ in 0..iterations {
            if !(tau.is_finite() && c.is_finite()) {
                return Ok(None);
            }
            let f = o.frame(eta, tau);
            let f_eta = o.frame_eta(eta, tau);
            let (sub, slope) =
                water.at_plane_slope(self, &Waterplane { n: f.n, c }, &f.e, [f.dn, f_eta.0])?;
            if sub.volume <= 0.0 || sub.area <= 0.0 {
                return Ok(None);
            }
            let (g, t) = load.gravity(&f.n)?;
            let r = sub.cob - g;
            let le = f.e.dot(&r);
            let dv = sub.volume - load.volume;
            let jac = residual_jacobian(&sub, &r, &t, &f, f_eta, slope.map(|s| s.jac));
            // The tangent: J·(c', τ')ᵀ = −(V_η, l_e_η)ᵀ.
            let tangent = || {
                let [[v_c, v_t, v_e], [le_c, le_t, le_e]] = jac;
                let det = v_c * le_t - v_t * le_c;
                (slope.is_some() && det != 0.0)
                    .then(|| {
                        [
                            -(v_c * le_e - le_c * v_e) / det,
                            -(v_e * le_t - v_t * le_e) / det,
                        ]
                    })
                    .filter(|d| d.iter().all(|x| x.is_finite()))
            };
            let here = [c, tau, eta];
            let prior = std::mem::replace(&mut memo.last, slope.map(|_| (here, jac)));
            let l = sub.area.sqrt();
            // From the surface before: along this heel's last step, or
            // from the last heel's last surface to this one.
            let k_prior = prior.and_then(|(x0, j0)| {
                let k = curvature((x0, &j0), (here, &jac), l)?;
                if x0[2] == eta {
                    memo.along_step = Some((eta, k));
                }
                Some(k)
            });
            if dv.abs() <= vtol && le.abs() <= BALANCE_TOL {
                return Ok(Some((Balanced::new(tau, sub, g, &t, f), tangent())));
            }
            // With the slope's part the Jacobian is exact: no secant
            // correction is learned or applied (it would only add the
            // steps' second-order terms).
            let exact = slope.is_some();
            let (x, fx) = ([c, tau], [dv, le]);
            let mut jac2 = [[jac[0][0], jac[0][1]], [jac[1][0], jac[1][1]]];
            if !exact {
                for (row, learned) in jac2.iter_mut().zip(&memo.learned) {
                    for (j, l) in row.iter_mut().zip(learned) {
                        *j += l;
                    }
                }
            }
            let a = sub.area;
            if let Some((x0, f0)) = last.filter(|_| !exact) {
                // Broyden: J += (ΔF − J·Δx)·(S²Δx)ᵀ / (Δxᵀ·S²·Δx), S = diag(1, √A_WL).
                let dx = [x[0] - x0[0], x[1] - x0[1]];
                let w = [dx[0], dx[1] * a];
                let den = dx[0] * w[0] + dx[1] * w[1];
                if den > 0.0 && den.is_finite() {
                    for i in 0..2 {
                        let res = (fx[i] - f0[i]) - (jac2[i][0] * dx[0] + jac2[i][1] * dx[1]);
                        for j in 0..2 {
                            memo.learned[i][j] += res * w[j] / den;
                            jac2[i][j] += res * w[j] / den;
                        }
                    }
                }
            }
            // Learn only from residuals well above round-off.
            last = (dv.abs() > 1e3 * vtol || le.abs() > 1e3 * BALANCE_TOL).then_some((x, fx));
            let [[v_c, v_t], [le_c, le_t]] = jac2;
            let det = v_c * le_t - v_t * le_c;
            if det == 0.0 || !det.is_finite() {
                return Ok(None);
            }
            let step = [-(dv * le_t - v_t * le) / det, -(v_c * le - le_c * dv) / det];
            // The bound of the step's remainder: each row's curvature the
            // larger of the two estimates, REMAINDER_SAFETY times over.
            let s2 = step[0] * step[0] + (l * step[1]).powi(2);
            let within = |k_step: [f64; 2], k: [f64; 2]| {
                (0..2).all(|i| {
                    REMAINDER_SAFETY * 0.5 * k_step[i].max(k[i]) * s2 <= [vtol, BALANCE_TOL][i]
                })
            };
            if let (Some(sl), Some(k), Some((eta_k, k_step)), true) =
                (slope, k_prior, memo.along_step, water.bounded_steps())
                && (eta - eta_k).abs() <= CURVATURE_SPAN
                && within(k_step, k)
            {
                let f2 = o.frame(eta, tau + step[1]);
                let sub2 = stepped(
                    &sub,
                    &f,
                    &sl,
                    step,
                    Waterplane {
                        n: f2.n,
                        c: c + step[0],
                    },
                );
                let (g2, t2) = load.gravity(&f2.n)?;
                let s = Balanced::new(tau + step[1], sub2, g2, &t2, f2);
                return Ok(Some((s, tangent())));
            }
            c += step[0];
            tau += step[1];
        }
        Ok(None)
    }

    /// H_L for a balanced state (None when n does not depend on τ).
    pub(super) fn longitudinal_metacentric_height(s: &Balanced) -> Option<f64> {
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
    pub(super) fn balance_roots_in(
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
}
