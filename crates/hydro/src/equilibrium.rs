//! The free-floating equilibrium: the draught, heel and trim at which the
//! hull displaces a given volume with its centre of buoyancy B on the
//! vertical through the centre of gravity G.
//!
//! The plane offset c is solved for the volume at every orientation
//! ([`Hull::float_at`]), which leaves two unknowns (φ, θ) and the residual
//! arm vector ρ = (B − G) × n. At constant volume a plane rotation dn moves B
//! by dB = −I_F·dn/V (I_F the waterplane's second-moment tensor about F), so
//! dρ = (−I_F·dn/V) × n + (B − G) × dn: an analytic Jacobian, used in a
//! Gauss–Newton iteration with backtracking. A converged point that is not
//! stable (GM_T ≤ 0 or GM_L ≤ 0) is discarded and the search restarted from
//! heeled positions; if Newton fails from every start, a bracketed
//! alternating search (heel by bisection on the heeling arm, trim by
//! bisection on the trimming arm) is the fallback.

use crate::error::{HydroError, Result, finite, positive};
use crate::hull::Hull;
use crate::hydrostatics::{Hydrostatics, Submerged};
use crate::math::Vec3;
use crate::waterplane::Waterplane;
use nalgebra::{Matrix2, Vector2};
use serde::Serialize;

/// The loading condition: displaced volume and centre of gravity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Loading {
    /// Displacement volume V0 (m³).
    pub volume: f64,
    /// Centre of gravity G in ship axes (m).
    pub g: Vec3,
}

impl Loading {
    /// From a volume (m³) and G.
    pub fn from_volume(volume: f64, g: Vec3) -> Result<Self> {
        positive("displacement volume", volume)?;
        for k in 0..3 {
            finite("centre of gravity", g[k])?;
        }
        Ok(Self { volume, g })
    }

    /// From a mass (t) in water of density `rho` (t/m³) and G.
    pub fn from_mass(mass: f64, rho: f64, g: Vec3) -> Result<Self> {
        positive("displacement mass", mass)?;
        positive("density", rho)?;
        Self::from_volume(mass / rho, g)
    }
}

/// A converged equilibrium.
#[derive(Debug, Clone, Serialize)]
pub struct Equilibrium {
    /// Draught at the origin T0 (m), while |heel| < 90°.
    pub draft_m: Option<f64>,
    /// Heel φ (deg, positive to port).
    pub heel_deg: f64,
    /// Trim θ (deg, positive by the bow).
    pub trim_deg: f64,
    /// |(B − G) × n| at the solution (m): the residual arm.
    pub residual_arm_m: f64,
    /// Newton iterations used.
    pub iterations: usize,
    /// Whether GM_T > 0 and GM_L > 0 there.
    pub stable: bool,
    /// The hydrostatics at the equilibrium waterplane.
    pub hydrostatics: Hydrostatics,
}

/// The state at one orientation, floated to the volume.
struct Trial {
    phi: f64,
    theta: f64,
    sub: Submerged,
    rho: Vec3,
}

impl Hull {
    fn trial(&self, load: &Loading, phi: f64, theta: f64, guess: Option<f64>) -> Result<Trial> {
        let n = Waterplane::normal_at(phi, theta);
        let sub = self.float_at(&n, load.volume, guess)?;
        let rho = (sub.cob - load.g).cross(&n);
        Ok(Trial {
            phi,
            theta,
            sub,
            rho,
        })
    }

    /// Newton from (φ0, θ0); `Ok(None)` when it fails to converge.
    fn newton_equilibrium(
        &self,
        load: &Loading,
        phi0: f64,
        theta0: f64,
        tol: f64,
    ) -> Result<Option<(Trial, usize)>> {
        let mut t = self.trial(load, phi0, theta0, None)?;
        for it in 0..60 {
            let r = t.rho.norm();
            if r <= tol {
                return Ok(Some((t, it)));
            }
            let (dn_phi, dn_theta) = Waterplane::normal_derivatives(t.phi, t.theta);
            let n = t.sub.plane.n;
            let inertia = t.sub.inertia_tensor();
            let arm = t.sub.cob - load.g;
            let col = |dn: Vec3| (-(inertia * dn) / t.sub.volume).cross(&n) + arm.cross(&dn);
            let (j0, j1) = (col(dn_phi), col(dn_theta));
            let jtj = Matrix2::new(j0.dot(&j0), j0.dot(&j1), j1.dot(&j0), j1.dot(&j1));
            let jtr = Vector2::new(j0.dot(&t.rho), j1.dot(&t.rho));
            let Some(step) = jtj.lu().solve(&-jtr) else {
                return Ok(None);
            };
            // Limit the step to 15° and backtrack on the residual.
            let scale = (15f64.to_radians() / step.amax()).min(1.0);
            let mut lambda = scale;
            let mut accepted = None;
            for _ in 0..12 {
                let theta = (t.theta + lambda * step[1]).clamp(-1.4, 1.4);
                if let Ok(next) =
                    self.trial(load, t.phi + lambda * step[0], theta, Some(t.sub.plane.c))
                    && next.rho.norm() < r
                {
                    accepted = Some(next);
                    break;
                }
                lambda *= 0.5;
            }
            match accepted {
                Some(next) => t = next,
                None => return Ok(None),
            }
        }
        Ok(None)
    }

    /// Bisection on f over [a, b] where f changes sign; `None` otherwise.
    fn bisect(
        mut a: f64,
        mut b: f64,
        f: &mut impl FnMut(f64) -> Result<f64>,
    ) -> Result<Option<f64>> {
        let (mut fa, fb) = (f(a)?, f(b)?);
        if fa == 0.0 {
            return Ok(Some(a));
        }
        if fa.signum() == fb.signum() {
            return Ok(None);
        }
        for _ in 0..100 {
            let m = 0.5 * (a + b);
            let fm = f(m)?;
            if fm == 0.0 || (b - a).abs() < 1e-13 {
                return Ok(Some(m));
            }
            if fm.signum() == fa.signum() {
                a = m;
                fa = fm;
            } else {
                b = m;
            }
        }
        Ok(Some(0.5 * (a + b)))
    }

    /// The bracketed fallback: alternate a bisection in heel on the heeling
    /// arm r·η (trim fixed) and in trim on the trimming arm r·ξ (heel fixed).
    fn bracketed_equilibrium(&self, load: &Loading, tol: f64) -> Result<Option<(Trial, usize)>> {
        let (mut phi, mut theta) = (0.0f64, 0.0f64);
        for it in 0..100 {
            let t = self.trial(load, phi, theta, None)?;
            if t.rho.norm() <= tol {
                return Ok(Some((t, it)));
            }
            let heel_arm = |p: f64, th: f64| -> Result<f64> {
                let s = self.trial(load, p, th, None)?;
                Ok((s.sub.cob - load.g).dot(&s.sub.eta))
            };
            let trim_arm = |p: f64, th: f64| -> Result<f64> {
                let s = self.trial(load, p, th, None)?;
                Ok((s.sub.cob - load.g).dot(&s.sub.xi))
            };
            // Heel: the stable root has the arm falling through zero.
            let span = 10f64.to_radians();
            let mut found = None;
            for k in 0..18 {
                let (a, b) = (phi - span * (k + 1) as f64, phi + span * (k + 1) as f64);
                if let Some(x) = Self::bisect(a, b, &mut |p| heel_arm(p, theta).map(|v| -v))? {
                    found = Some(x);
                    break;
                }
            }
            phi = found.ok_or(HydroError::NoConvergence {
                method: "equilibrium (bracketed)",
                reason: "no heel balances the heeling arm".into(),
            })?;
            let tspan = 5f64.to_radians();
            let mut found = None;
            for k in 0..16 {
                let (a, b) = (
                    (theta - tspan * (k + 1) as f64).max(-1.4),
                    (theta + tspan * (k + 1) as f64).min(1.4),
                );
                if let Some(x) = Self::bisect(a, b, &mut |th| trim_arm(phi, th))? {
                    found = Some(x);
                    break;
                }
            }
            theta = found.ok_or(HydroError::NoConvergence {
                method: "equilibrium (bracketed)",
                reason: "no trim balances the trimming arm".into(),
            })?;
        }
        Ok(None)
    }

    /// The equilibrium by the bracketed fallback alone (no Newton): slower,
    /// but needs no derivatives; it finds a balance near upright.
    pub fn equilibrium_bracketed(&self, load: &Loading, rho: f64) -> Result<Equilibrium> {
        positive("density", rho)?;
        self.check_volume(load.volume)?;
        let (lo, hi) = self.bounds();
        let tol = 1e-9 * (hi - lo).norm();
        let (t, it) = self
            .bracketed_equilibrium(load, tol)?
            .ok_or(HydroError::NoConvergence {
                method: "equilibrium (bracketed)",
                reason: "no balance after 100 sweeps".into(),
            })?;
        let h = Hydrostatics::from_submerged(&t.sub, rho, Some(load.g))?;
        let stable = h.gmt_m.unwrap_or(0.0) > 0.0 && h.gml_m.unwrap_or(0.0) > 0.0;
        Ok(self.finish(t, it, stable, h))
    }

    /// The stable free-floating equilibrium for `load` in water of density
    /// `rho` (t/m³).
    pub fn equilibrium(&self, load: &Loading, rho: f64) -> Result<Equilibrium> {
        positive("density", rho)?;
        self.check_volume(load.volume)?;
        let (lo, hi) = self.bounds();
        let tol = 1e-12 * (hi - lo).norm();
        let starts = [
            0.0f64, 20.0, -20.0, 50.0, -50.0, 90.0, -90.0, 135.0, -135.0, 180.0,
        ];
        let mut unstable: Option<(Trial, usize)> = None;
        for s in starts {
            if let Some((t, it)) = self.newton_equilibrium(load, s.to_radians(), 0.0, tol)? {
                let h = Hydrostatics::from_submerged(&t.sub, rho, Some(load.g))?;
                if h.gmt_m.unwrap_or(0.0) > 0.0 && h.gml_m.unwrap_or(0.0) > 0.0 {
                    return Ok(self.finish(t, it, true, h));
                }
                unstable.get_or_insert((t, it));
            }
        }
        let found = match unstable {
            Some(u) => Some(u),
            None => self.bracketed_equilibrium(load, tol)?,
        };
        let (t, it) = found.ok_or(HydroError::NoConvergence {
            method: "equilibrium",
            reason: "Newton failed from every start and the bracketed search found no balance"
                .into(),
        })?;
        let h = Hydrostatics::from_submerged(&t.sub, rho, Some(load.g))?;
        let stable = h.gmt_m.unwrap_or(0.0) > 0.0 && h.gml_m.unwrap_or(0.0) > 0.0;
        Ok(self.finish(t, it, stable, h))
    }

    fn finish(
        &self,
        t: Trial,
        iterations: usize,
        stable: bool,
        hydrostatics: Hydrostatics,
    ) -> Equilibrium {
        Equilibrium {
            draft_m: t.sub.plane.draft_at_origin(),
            heel_deg: normalise_deg(t.phi.to_degrees()),
            trim_deg: t.theta.to_degrees(),
            residual_arm_m: t.rho.norm(),
            iterations,
            stable,
            hydrostatics,
        }
    }
}

/// An angle in degrees brought into (−180, 180].
pub fn normalise_deg(a: f64) -> f64 {
    let r = a.rem_euclid(360.0);
    if r > 180.0 { r - 360.0 } else { r }
}
