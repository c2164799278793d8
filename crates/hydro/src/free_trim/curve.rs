//! The free-trim GZ curve over a list of heels, and the upright state.

use super::*;
use balance::{Balanced, Corrector};

impl Hull {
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
        self.gz_free_trim_with(load, heels_deg, o, BalanceSolver::Newton)
    }

    /// [`Hull::gz_free_trim`] with a chosen [`Solver`].
    pub fn gz_free_trim_with(
        &self,
        load: &Loading,
        heels_deg: &[f64],
        o: &Orientation,
        solver: BalanceSolver,
    ) -> Result<FreeTrimCurve> {
        self.gz_free_trim_in(&Calm, load, heels_deg, o, solver)
    }

    /// One heel (deg) of [`Hull::gz_free_trim`] alone: its point, and the
    /// start it leaves for a heel nearby. From `start` = `None` the balance
    /// starts at the upright's trim, as the curve's first heel does (the
    /// same point as a one-heel curve); from the start a nearby heel left,
    /// Newton begins at that heel's trim and waterplane, as the curve steps
    /// from heel to heel, so that a search along the curve (a root, a
    /// maximum, an immersion angle) balances each trial in a few surfaces
    /// and stays on the branch it started on. The start is `None` where the
    /// heel does not balance.
    pub fn gz_free_trim_point(
        &self,
        load: &Loading,
        heel_deg: f64,
        o: &Orientation,
        start: Option<BalanceStart>,
    ) -> Result<(FreeTrimPoint, Option<BalanceStart>)> {
        check_heels(&[heel_deg])?;
        check_orientation(o)?;
        self.check_load(load)?;
        let (tau0, c_guess) = start.map_or((0.0, None), |s| (s.tau, Some(s.c)));
        let eta = heel_deg.to_radians();
        let (mut p, next, _) = self.balance_point_in(&Calm, load, o, eta, tau0, c_guess)?;
        p.heel_deg = heel_deg;
        let next = next.filter(|_| p.on_curve(o.axis));
        Ok((p, next.map(|(tau, c)| BalanceStart { tau, c })))
    }

    /// [`Hull::gz_free_trim_with`] in any water.
    pub(crate) fn gz_free_trim_in(
        &self,
        water: &dyn Water,
        load: &Loading,
        heels_deg: &[f64],
        o: &Orientation,
        solver: BalanceSolver,
    ) -> Result<FreeTrimCurve> {
        check_heels(heels_deg)?;
        check_orientation(o)?;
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
        let krylov = solver == BalanceSolver::Krylov && o.axis != Axis::Fixed;
        // The start heel's balance, from which the run below it steps too.
        let mut start_state: Option<(Trail, Balanced)> = None;
        for (k, run) in order.into_iter().enumerate() {
            let mut tau = tau_start;
            let mut c_guess = None;
            let mut prev: Option<(f64, Balanced)> = None;
            // The run's last balanced heels, for the stepper's predictor.
            let mut trail: Vec<Trail> = vec![];
            // What the corrector carries from heel to heel.
            let mut memo = Corrector::default();
            if k == 1
                && let Some((t, s)) = start_state
            {
                (tau, c_guess) = (t.tau, Some(t.c));
                trail.push(t);
                prev = Some((t.eta, s));
            }
            for i in run {
                let eta = heels_deg[i].to_radians();
                if krylov
                    && let Some((s, tangent)) =
                        self.krylov_heel(water, load, o, prev.as_ref(), &trail, eta, &mut memo)?
                {
                    let hl = Self::longitudinal_metacentric_height(&s);
                    if hl.is_none_or(|h| h > -NEUTRAL_HL) {
                        points[i] = Some(self.point(heels_deg[i], &s, true, hl));
                        tau = s.tau;
                        c_guess = Some(s.sub.plane.c);
                        trail.push(Trail {
                            eta,
                            tau: s.tau,
                            c: s.sub.plane.c,
                            tangent,
                        });
                        if i == start {
                            start_state = Some((trail[0], s));
                        }
                        prev = Some((eta, s));
                        continue;
                    }
                }
                let (p, next, state) = self.balance_point_in(water, load, o, eta, tau, c_guess)?;
                prev = None;
                trail.clear();
                memo = Corrector::default();
                if krylov
                    && p.balanced
                    && let Some(s) = state
                {
                    let t = Trail {
                        eta,
                        tau: s.tau,
                        c: s.sub.plane.c,
                        tangent: None,
                    };
                    trail.push(t);
                    if i == start {
                        start_state = Some((t, s));
                    }
                    prev = Some((eta, s));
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
        let defined = |p: &FreeTrimPoint| p.on_curve(o.axis);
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

    /// One heel by the Krylov–Dargnies stepper: from the last balanced
    /// heel `prev`, predicted by [`predict`] over the run's `trail` (else by
    /// the tangent of [`Hull::krylov_tangent`]) and corrected; at a run's
    /// first heel in a wave, corrected from the calm water's balance at
    /// that heel (its trim and mean level, cheap beside the wave's
    /// surfaces), up to [`START_ITERATIONS`] surfaces, accepted if
    /// [`stable`]. The state and its tangent; `None` to fall back on
    /// [`Hull::balance_point_in`].
    #[allow(clippy::too_many_arguments)]
    fn krylov_heel(
        &self,
        water: &dyn Water,
        load: &Loading,
        o: &Orientation,
        prev: Option<&(f64, Balanced)>,
        trail: &[Trail],
        eta: f64,
        memo: &mut Corrector,
    ) -> Result<Option<(Balanced, Option<[f64; 2]>)>> {
        if let Some((eta0, b)) = prev {
            if b.dle == 0.0 {
                return Ok(None);
            }
            let guess = match predict(trail, eta) {
                Some(g) => g,
                None => match self.krylov_tangent(load, o, *eta0, b, eta)? {
                    Some(g) => g,
                    None => return Ok(None),
                },
            };
            return self.krylov_correct(water, load, o, eta, guess, memo, STEP_ITERATIONS);
        }
        if water.is_calm() || (o.axis == Axis::Z && eta.sin().abs() < 1e-12) {
            return Ok(None);
        }
        let (_, Some(guess), _) = self.balance_point_in(&Calm, load, o, eta, 0.0, None)? else {
            return Ok(None);
        };
        Ok(self
            .krylov_correct(water, load, o, eta, guess, memo, START_ITERATIONS)?
            .filter(|(s, _)| stable(o, s)))
    }

    /// One heel: the point, the (τ, c) to warm-start the next heel, and
    /// the balanced state when it balances.
    #[allow(clippy::type_complexity)]
    fn balance_point_in(
        &self,
        water: &dyn Water,
        load: &Loading,
        o: &Orientation,
        eta: f64,
        tau0: f64,
        c_guess: Option<f64>,
    ) -> Result<(FreeTrimPoint, Option<(f64, f64)>, Option<Balanced>)> {
        let heel_deg = eta.to_degrees();
        if o.axis == Axis::Fixed {
            let s = self.state_in(water, load, o, eta, 0.0, c_guess)?;
            let p = self.point(heel_deg, &s, s.le.abs() <= 1e-9, None);
            let c = s.sub.plane.c;
            return Ok((p, Some((0.0, c)), None));
        }
        // For z' at zero heel (or 180°) the waterplane is the initial one
        // whatever the twist: this is the reference position, at twist 0,
        // balanced only if the initial waterplane is. Its GZ is then zero
        // for G in the plane of symmetry, by construction.
        if o.axis == Axis::Z && eta.sin().abs() < 1e-12 {
            let s = self.state_in(water, load, o, eta, 0.0, c_guess)?;
            let c = s.sub.plane.c;
            if s.le.abs() <= BALANCE_TOL {
                return Ok((
                    self.point(heel_deg, &s, true, None),
                    Some((0.0, c)),
                    Some(s),
                ));
            }
            return Ok((unbalanced(heel_deg, s.le), Some((0.0, c)), None));
        }
        // The twist stays on its side for z' ([`same_side`]).
        let same_side = |tau: f64| same_side(o, tau);
        if let Some(s) = self.newton_balance_in(water, load, o, eta, tau0, c_guess)?
            && stable(o, &s)
        {
            let hl = Self::longitudinal_metacentric_height(&s);
            let c = s.sub.plane.c;
            return Ok((
                self.point(heel_deg, &s, true, hl),
                Some((s.tau, c)),
                Some(s),
            ));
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
                Ok((
                    self.point(heel_deg, &s, true, hl),
                    Some((s.tau, c)),
                    Some(s),
                ))
            }
            None => {
                // Unbalanced: report the smallest |l_e| seen at tau0.
                let s = self.state_in(water, load, o, eta, tau0, c_guess)?;
                let le = roots
                    .iter()
                    .map(|r| r.2)
                    .fold(s.le, |a, b| if b.abs() < a.abs() { b } else { a });
                Ok((unbalanced(heel_deg, le), None, None))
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

/// Where a balance at one heel starts ([`Hull::gz_free_trim_point`]): the
/// trim (or twist) τ (rad) and the waterplane's offset c (m) that a nearby
/// heel balanced at.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BalanceStart {
    tau: f64,
    c: f64,
}

/// The orientation's initial trim and azimuth are finite, the trim within
/// ±90°.
fn check_orientation(o: &Orientation) -> Result<()> {
    finite("initial trim", o.theta0)?;
    finite("azimuth", o.psi)?;
    if o.theta0.abs() >= std::f64::consts::FRAC_PI_2 {
        return Err(HydroError::InvalidParameter {
            name: "initial trim",
            reason: "must be within ±90 deg".into(),
        });
    }
    Ok(())
}

/// The stepper's predictor (τ, c) at heel η. When the run's last heels
/// carry their tangents (the corrector's exact Jacobian, in a wave), the
/// Hermite polynomial through the last [`HERMITE`] of them within
/// [`TRAIL_SPAN`] of η, values and slopes ([`hermite`]; the last two,
/// a cubic, over coarser steps; the last one alone, the tangent line, at
/// a run's second heel): through three at 1° steps it errs by
/// f⁽⁶⁾·Δη⁶·(1·2·3)²/6! = 0.05·f⁽⁶⁾·Δη⁶, twenty times less than the
/// quintic Lagrange polynomial through six heels (f⁽⁶⁾·Δη⁶), which took
/// the heels past about 70° (the trim turning ever faster as the side
/// lies in the water) to three surfaces. Else the Lagrange polynomial
/// through the last [`TRAIL`] balanced (η, τ, c) (the cubic, which errs by
/// O(Δη⁴) where the tangent errs by O(Δη²)), and through up to
/// [`TRAIL_FINE`] of them while they lie within [`TRAIL_SPAN`] of η (the
/// quintic at 1° steps; over coarser steps the cubic, as a wide
/// extrapolation of high degree would swing); `None` with fewer than
/// three or a repeated heel.
fn predict(trail: &[Trail], eta: f64) -> Option<(f64, f64)> {
    let tangents = trail
        .iter()
        .rev()
        .take(HERMITE)
        .take_while(|p| p.tangent.is_some())
        .count();
    if tangents > 0 {
        let mut pts = &trail[trail.len() - tangents..];
        while pts.len() > 2 && (eta - pts[0].eta).abs() > TRAIL_SPAN {
            pts = &pts[1..];
        }
        let (tau, c) = hermite(pts, eta);
        if tau.is_finite() && c.is_finite() {
            return Some((tau, c));
        }
    }
    let mut pts = &trail[trail.len().saturating_sub(TRAIL_FINE)..];
    while pts.len() > TRAIL && (eta - pts[0].eta).abs() > TRAIL_SPAN {
        pts = &pts[1..];
    }
    if pts.len() < 3 {
        return None;
    }
    let (mut tau, mut c) = (0.0, 0.0);
    for (i, p) in pts.iter().enumerate() {
        let l: f64 = pts
            .iter()
            .enumerate()
            .filter(|&(j, _)| j != i)
            .map(|(_, q)| (eta - q.eta) / (p.eta - q.eta))
            .product();
        tau += l * p.tau;
        c += l * p.c;
    }
    (tau.is_finite() && c.is_finite()).then_some((tau, c))
}

/// The Hermite polynomial through (η_i, τ_i, c_i) with the slopes
/// (τ'_i, c'_i) of at most [`HERMITE`] heels (each with its tangent), at
/// η: Newton's divided differences over the doubled nodes
/// z = (η_0, η_0, η_1, η_1, …), the first difference at a doubled node its
/// slope. Non-finite with a repeated heel.
fn hermite(pts: &[Trail], eta: f64) -> (f64, f64) {
    const N: usize = 2 * HERMITE;
    let n = 2 * pts.len().min(HERMITE);
    let z: [f64; N] = std::array::from_fn(|j| pts.get(j / 2).map_or(0.0, |p| p.eta));
    let mut out = [0.0; 2];
    for (k, out) in out.iter_mut().enumerate() {
        let value = |p: &Trail| if k == 0 { p.tau } else { p.c };
        let slope = |p: &Trail| p.tangent.map_or(f64::NAN, |t| t[k]);
        // q[j] holds the divided difference f[z_{j−m}, …, z_j] at order m.
        let mut q: [f64; N] = std::array::from_fn(|j| pts.get(j / 2).map_or(0.0, value));
        let mut coef = [0.0; N];
        coef[0] = q[0];
        for m in 1..n {
            for j in (m..n).rev() {
                q[j] = if m == 1 && j % 2 == 1 {
                    slope(&pts[j / 2])
                } else {
                    (q[j] - q[j - 1]) / (z[j] - z[j - m])
                };
            }
            coef[m] = q[m];
        }
        let mut v = coef[n - 1];
        for j in (0..n - 1).rev() {
            v = v * (eta - z[j]) + coef[j];
        }
        *out = v;
    }
    (out[0], out[1])
}

/// The most heels the Hermite predictor goes through.
const HERMITE: usize = 3;

/// The balanced heels the stepper's predictor extrapolates from.
const TRAIL: usize = 4;

/// The most balanced heels it extrapolates from over fine steps.
const TRAIL_FINE: usize = 6;

/// The span (rad, about 8.6°) from the heel within which it takes more
/// than [`TRAIL`] of them.
const TRAIL_SPAN: f64 = 0.15;

/// The corrector's surfaces at most per stepped heel.
const STEP_ITERATIONS: usize = 8;

/// The corrector's surfaces at most from the calm balance at a run's first
/// heel in a wave.
const START_ITERATIONS: usize = 12;

/// For z' a twist beyond ±90° turns the heel to the other side: such a
/// root is not a balance of this heel (Pawłowski: the rig "turns by 180°
/// around Oz'"), so the twist stays within (−90°, 90°), with the margin of
/// the bracket: at ±90° the inclination is a pure trim, balanced
/// trivially, not a heel.
fn same_side(o: &Orientation, tau: f64) -> bool {
    use std::f64::consts::{PI, TAU};
    o.axis != Axis::Z || ((tau + PI).rem_euclid(TAU) - PI).abs() <= 89.5f64.to_radians()
}

/// A balance accepted for a heel: on its side ([`same_side`]) and stable in
/// pitch (H_L > −[`NEUTRAL_HL`]).
fn stable(o: &Orientation, s: &Balanced) -> bool {
    same_side(o, s.tau) && Hull::longitudinal_metacentric_height(s).is_none_or(|h| h > -NEUTRAL_HL)
}

/// A balanced heel of a run: (η, τ, c) and, when the corrector's Jacobian
/// was exact, the tangent (dτ/dη, dc/dη).
#[derive(Debug, Clone, Copy)]
struct Trail {
    eta: f64,
    tau: f64,
    c: f64,
    tangent: Option<[f64; 2]>,
}

/// A point where the hull does not balance, with the smallest |l_e| seen.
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The Hermite predictor reproduces the polynomials of its degree
    /// (5 through three heels with slopes, 3 through two, 1 through one),
    /// extrapolated a step beyond the last heel, and misses the next degree.
    #[test]
    fn hermite_predictor_is_exact_to_its_degree() {
        let f = |x: f64, deg: i32| {
            (0..=deg)
                .map(|k| (0.3 + 0.1 * k as f64) * x.powi(k))
                .sum::<f64>()
        };
        let df = |x: f64, deg: i32| {
            (1..=deg)
                .map(|k| (0.3 + 0.1 * k as f64) * k as f64 * x.powi(k - 1))
                .sum::<f64>()
        };
        for (n, deg) in [(3usize, 5), (2, 3), (1, 1)] {
            for (d, exact) in [(deg, true), (deg + 1, false)] {
                let pts: Vec<Trail> = (0..n)
                    .map(|i| {
                        let eta = 0.2 + 0.05 * i as f64;
                        Trail {
                            eta,
                            tau: f(eta, d),
                            c: -2.0 * f(eta, d),
                            tangent: Some([df(eta, d), -2.0 * df(eta, d)]),
                        }
                    })
                    .collect();
                let x = 0.2 + 0.05 * n as f64;
                let (tau, c) = hermite(&pts, x);
                let err = (tau - f(x, d)).abs().max((c + 2.0 * f(x, d)).abs());
                if exact {
                    assert!(err < 1e-12, "{n} heels, degree {d}: {err}");
                } else {
                    assert!(err > 1e-9, "{n} heels, degree {d} should miss: {err}");
                }
            }
        }
        // The predictor takes the Hermite form when the last heels carry
        // tangents, and falls back on Lagrange's (exact for a cubic
        // through four heels) without them.
        let cubic = |x: f64| 1.0 + x - 2.0 * x * x + 0.5 * x * x * x;
        let plain: Vec<Trail> = (0..4)
            .map(|i| {
                let eta = 0.1 * i as f64;
                Trail {
                    eta,
                    tau: cubic(eta),
                    c: cubic(eta),
                    tangent: None,
                }
            })
            .collect();
        let (tau, _) = predict(&plain, 0.4).unwrap();
        assert!((tau - cubic(0.4)).abs() < 1e-12);
        assert!(predict(&plain[..2], 0.2).is_none());
    }
}
