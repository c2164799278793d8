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
    /// [`Water::at_plane`] with what the analytic Jacobian below leaves out
    /// of (∂V/∂τ, ∂l_e/∂τ) at a fixed mean level for the frame `frame`
    /// (the wave slope's part, [`crate::wave`]); `None` when nothing
    /// (calm water).
    fn at_plane_slope(
        &self,
        hull: &Hull,
        plane: &Waterplane,
        _frame: &AxisFrame,
    ) -> Result<(Submerged, Option<[f64; 2]>)> {
        Ok((self.at_plane(hull, plane)?, None))
    }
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

pub(super) struct Balanced {
    pub(super) tau: f64,
    pub(super) sub: Submerged,
    /// G at this orientation (the liquids moved).
    pub(super) g: Vec3,
    pub(super) frame: AxisFrame,
    pub(super) le: f64,
    pub(super) dle: f64,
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

    /// One Krylov–Dargnies step from the balanced state `b` at heel η0 to η1,
    /// predicted at `guess` (τ, c) when given, else by the tangent: `None`
    /// when the corrector does not converge (the caller falls back).
    ///
    /// The corrector's Jacobian is the analytic one plus the water's own
    /// part when it gives one ([`Water::at_plane_slope`]: in a wave the
    /// wave slope's part of dV/dτ and dl_e/dτ, the surface turning with n,
    /// which makes it exact). Without it, `learned`, a secant correction
    /// carried from step to step, is added: the analytic Jacobian alone
    /// would make the corrector converge only linearly in a wave. Each
    /// corrector step whose residuals stand well above the tolerances
    /// updates it by Broyden's rule, J·Δx = ΔF after the update, in the
    /// variables (c, τ·√A_WL) (both lengths). In calm water the analytic
    /// Jacobian is exact and the correction stays second order.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn krylov_step(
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
            let (sub, slope) = water.at_plane_slope(self, &Waterplane { n: f.n, c }, &f)?;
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
            let (v_c, mut v_t) = (a, -a * fdn);
            let le_c = f.e.dot(&((sub.cof - sub.cob) * (a / sub.volume)));
            let db_t =
                (-(inertia * f.dn) - (sub.cof - sub.cob) * (a * fdn)) / sub.volume + t * f.dn;
            let mut le_t = f.de.dot(&r) + f.e.dot(&db_t);
            // With the slope's part the Jacobian is exact: no secant
            // correction is learned or applied (it would only add the
            // steps' second-order terms).
            let exact = slope.is_some();
            if let Some([dv, dle]) = slope {
                v_t += dv;
                le_t += dle;
            }
            let (x, fx) = ([c, tau], [dv, le]);
            let mut jac = [[v_c, v_t], [le_c, le_t]];
            if !exact {
                for i in 0..2 {
                    for j in 0..2 {
                        jac[i][j] += learned[i][j];
                    }
                }
            }
            if let Some((x0, f0)) = last.filter(|_| !exact) {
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
