//! The balance in heave and pitch in a wave at each heel and crest
//! position: the free-trim machinery of [`crate::free_trim`] (the reference
//! axes, Newton on l_e with the draught solved for V0 at every trim, the
//! bracketing fallback, H_L, and the Krylov–Dargnies stepper as an option)
//! run with the wave as the water.
//!
//! At each orientation the mean level c is found for V0 by the same
//! safeguarded Newton as in calm water ([`Hull::float_at`]), with
//! dV/dc = A_WL the horizontal projection of the cap (exact: raising the
//! surface by dc adds the layer A_WL·dc). Newton's trim derivative
//! dl_e/dτ = (de/dτ)·r − e·(I_F/V)·(dn/dτ) uses the projected cap's second
//! moments: exact in calm water, a close approximation in a wave (it leaves
//! out the wave slope's part), which costs Newton iterations, not accuracy:
//! the balance is converged on the exact residual l_e. The Krylov–Dargnies
//! corrector gets that part too (`Water::at_plane_slope`, from the cap's
//! slope sums of [`super::fast`]), which makes its Jacobian exact and its
//! convergence quadratic.

use super::WaveError;
use super::submerged::s_range;
use super::surface::{RegularWave, SurfaceFit, default_panels, default_panels_mean};
use crate::equilibrium::Loading;
use crate::error::Result;
use crate::free_trim::{BalanceSolver, FreeTrimCurve, Orientation, Slope, Water};
use crate::hull::Hull;
use crate::hydrostatics::Submerged;
use crate::math::Vec3;
use crate::waterplane::Waterplane;
use serde::{Deserialize, Serialize};

/// How finely the wave is resolved, and how each heel is balanced.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct WaveOptions {
    /// Panels per wavelength M of the piecewise-linear surface; `None` for
    /// the fit's default, volume error below 1e-6 of the volume:
    /// [`default_panels_mean`] for [`SurfaceFit::Mean`] (the default fit),
    /// [`default_panels`] for [`SurfaceFit::Nodes`].
    pub panels_per_wavelength: Option<usize>,
    /// The balance's solver (as in calm water; Newton by default).
    #[serde(default)]
    pub solver: BalanceSolver,
    /// The Smith correction of the pressure with depth (default false: the
    /// pressure is hydrostatic below the local surface). With it the
    /// buoyancy is the vertical Froude–Krylov force of the pressure
    /// ρg·(d − η·(1 − e^{−kd})) at the depth d below the local surface
    /// ([`crate::Hull::submerged_under_smith`]); GM_T is then the balanced
    /// GZ curve's slope at upright (a central difference over ±0.5°), not
    /// the waterplane's J/V, which leaves out the effective density's
    /// variation as the ship heels.
    #[serde(default)]
    pub smith: bool,
    /// How the surface's nodes are set (default [`SurfaceFit::Mean`], each
    /// strip with the sinusoid's mean elevation: third order, its default M
    /// [`default_panels_mean`]; [`SurfaceFit::Nodes`] is the interpolant,
    /// second order, about eight times more panels for the same bound).
    #[serde(default)]
    pub fit: SurfaceFit,
}

/// A regular wave with its crest at `crest_m`, resolved by `panels`.
pub(crate) struct InWave {
    pub(crate) wave: RegularWave,
    pub(crate) crest_m: f64,
    pub(crate) panels: usize,
    /// Whether the Smith correction is applied.
    pub(crate) smith: bool,
    /// How the nodes are set.
    pub(crate) fit: SurfaceFit,
    /// Whether the balance may end on a bounded Newton step
    /// ([`Water::bounded_steps`], [`Hull::gz_in_wave_with`]).
    pub(crate) bounded_steps: bool,
    /// The wave surfaces evaluated so far (a count for the tests).
    pub(crate) surfaces: std::sync::atomic::AtomicUsize,
}

impl InWave {
    fn count(&self) {
        self.surfaces
            .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    }

    fn surface_at(&self, hull: &Hull, plane: &Waterplane) -> super::PiecewiseSurface {
        let w = self.wave.direction(&plane.n);
        self.wave.surface_fitted(
            plane,
            self.crest_m,
            self.panels,
            s_range(hull, &w),
            self.fit,
        )
    }

    fn under(&self, hull: &Hull, plane: &Waterplane) -> Submerged {
        self.count();
        let surface = self.surface_at(hull, plane);
        let k = if self.smith {
            self.wave.wavenumber()
        } else {
            0.0
        };
        hull.submerged_under_unchecked(&surface, k)
    }
}

impl Water for InWave {
    fn float(&self, hull: &Hull, n: &Vec3, v0: f64, guess: Option<f64>) -> Result<Submerged> {
        let (lo, hi) = hull.offset_range(n);
        let a = self.wave.amplitude();
        hull.float_by(n, v0, guess, (lo - a, hi + a), |plane| {
            Ok(self.under(hull, plane))
        })
    }
    fn at_plane(&self, hull: &Hull, plane: &Waterplane) -> Result<Submerged> {
        Ok(self.under(hull, plane))
    }

    /// The state with the wave slope's part of the derivatives in τ and η
    /// ([`super::fast::SlopeSums`]; none under the Smith correction), and
    /// of d·∂B/∂τ along the righting arm's direction d = n × e. The
    /// direction's derivative w_q = (∂w/∂n)·n_q by a central difference of
    /// [`RegularWave::direction`] over n ± h·n_q (renormalised), h = 1e-6:
    /// its error, O(h²) and round-off over h, is far below what a Newton
    /// step needs of a derivative.
    fn at_plane_slope(
        &self,
        hull: &Hull,
        plane: &Waterplane,
        e: &Vec3,
        dn: [Vec3; 2],
    ) -> Result<(Submerged, Option<Slope>)> {
        if self.smith {
            return Ok((self.under(hull, plane), None));
        }
        self.count();
        let (sub, slope) = hull.submerged_under_slope(&self.surface_at(hull, plane));
        let w_q = |dn: Vec3| {
            let h = 1e-6;
            let dir = |d: f64| self.wave.direction(&(plane.n + dn * d).normalize());
            (dir(h) - dir(-h)) / (2.0 * h)
        };
        let parts = slope.map(|s| {
            let w_tau = w_q(dn[0]);
            let arm = plane.n.cross(e);
            Slope {
                jac: [
                    s.terms(e, &w_tau, &sub.cob, sub.volume),
                    s.terms(e, &w_q(dn[1]), &sub.cob, sub.volume),
                ],
                arm_tau: s.terms(&arm, &w_tau, &sub.cob, sub.volume)[1],
            }
        });
        Ok((sub, parts))
    }

    fn bounded_steps(&self) -> bool {
        self.bounded_steps
    }
}

/// The heel (deg) of the central difference that gives GM_T under the
/// Smith correction.
pub const SMITH_GM_HEEL_DEG: f64 = 0.5;

/// The most surface nodes over a hull (the hull's extent over λ/M).
pub const MAX_NODES: usize = 10_000_000;

pub(crate) fn check_crest(crest_m: f64) -> Result<()> {
    if !crest_m.is_finite() {
        return Err(WaveError::Crests(format!("must be finite, got {crest_m}")).into());
    }
    Ok(())
}

impl Hull {
    /// The panels per wavelength for `wave` and loading `load`: the
    /// option's, checked, or by default for [`SurfaceFit::Nodes`]
    /// [`default_panels`] with the mean draught T_e = V0/A_WL of the calm
    /// upright waterplane at V0, for [`SurfaceFit::Mean`]
    /// [`default_panels_mean`] with V0 and [`Hull::wave_width`].
    pub fn wave_panels(
        &self,
        load: &Loading,
        wave: &RegularWave,
        opts: &WaveOptions,
    ) -> Result<usize> {
        wave.check()?;
        let m = match opts.panels_per_wavelength {
            Some(m) if !(4..=1_000_000).contains(&m) => return Err(WaveError::Panels(m).into()),
            Some(m) => m,
            None if opts.fit == SurfaceFit::Mean => default_panels_mean(
                wave.amplitude(),
                wave.length_m,
                self.wave_width(wave),
                load.volume,
            ),
            None => {
                let calm = self.float_at(&Vec3::z(), load.volume, None)?;
                let te = if calm.area > 0.0 {
                    load.volume / calm.area
                } else {
                    0.0
                };
                default_panels(wave.amplitude(), te)
            }
        };
        self.check_nodes(wave, m)?;
        Ok(m)
    }

    /// The hull's width W across the wave (m), over every heel and trim:
    /// |sin β|·L + |cos β|·√(B² + D²) with L, B, D the extents of its
    /// bounding box along x, y, z (a heeled section is at most its
    /// diagonal wide). The width in [`default_panels_mean`]'s bound.
    pub fn wave_width(&self, wave: &RegularWave) -> f64 {
        let e = {
            let (lo, hi) = self.bounds();
            hi - lo
        };
        let (sb, cb) = wave.heading_deg.to_radians().sin_cos();
        sb.abs() * e.x + cb.abs() * e.y.hypot(e.z)
    }

    /// Refuses a surface of more than [`MAX_NODES`] nodes over the hull.
    fn check_nodes(&self, wave: &RegularWave, panels: usize) -> Result<()> {
        let (lo, hi) = self.bounds();
        let nodes = (hi - lo).norm() / (wave.length_m / panels as f64) + 3.0;
        if nodes.is_nan() || nodes > MAX_NODES as f64 {
            return Err(WaveError::TooManyNodes {
                nodes,
                limit: MAX_NODES,
            }
            .into());
        }
        Ok(())
    }

    /// The submerged state under `wave` (crest at `crest_m`) about the mean
    /// plane `mean`: exact for the piecewise-linear surface of `opts`'
    /// resolution (default: [`default_panels_mean`] for the volume at this
    /// plane, or [`default_panels`] for its mean draught with
    /// [`SurfaceFit::Nodes`]). H = 0 is the calm plane's [`Hull::submerged`], bit for
    /// bit. Errors when the hull is entirely dry or submerged.
    pub fn submerged_in_wave(
        &self,
        mean: &Waterplane,
        wave: &RegularWave,
        crest_m: f64,
        opts: &WaveOptions,
    ) -> Result<Submerged> {
        wave.check()?;
        check_crest(crest_m)?;
        let calm = self.submerged(mean);
        if wave.height_m == 0.0 {
            if calm.volume <= 0.0 {
                return Err(WaveError::Dry.into());
            }
            if calm.area <= 0.0 {
                return Err(WaveError::Submerged.into());
            }
            return Ok(calm);
        }
        let panels = match opts.panels_per_wavelength {
            Some(m) if !(4..=1_000_000).contains(&m) => return Err(WaveError::Panels(m).into()),
            Some(m) => m,
            None if opts.fit == SurfaceFit::Mean => default_panels_mean(
                wave.amplitude(),
                wave.length_m,
                self.wave_width(wave),
                calm.volume,
            ),
            None => {
                let te = if calm.area > 0.0 && calm.volume > 0.0 {
                    calm.volume / calm.area
                } else {
                    0.0
                };
                default_panels(wave.amplitude(), te)
            }
        };
        self.check_nodes(wave, panels)?;
        let w = wave.direction(&mean.n);
        let surface = wave.surface_fitted(mean, crest_m, panels, s_range(self, &w), opts.fit);
        if opts.smith {
            self.submerged_under_smith(&surface, wave.wavenumber())
        } else {
            self.submerged_under(&surface)
        }
    }

    /// The free-trim GZ curve in `wave` with the crest at `crest_m` (m along
    /// the wave's direction of travel, 0 amidships): at every heel the hull
    /// is balanced in heave and pitch about the reference axis of `o` (the
    /// mean level and the trim). The points are calm water's
    /// [`crate::FreeTrimPoint`]s: `draft_m` is the mean level's draught at
    /// the origin, `bmt_m` from the projected waterplane; the summary's GM0
    /// is GM_T at the upright balance from the waterplane in the wave, and
    /// its angle of vanishing stability is the curve's. H = 0 is
    /// [`Hull::gz_free_trim_with`] with the options' solver, bit for bit.
    pub fn gz_in_wave(
        &self,
        load: &Loading,
        heels_deg: &[f64],
        o: &Orientation,
        wave: &RegularWave,
        crest_m: f64,
        opts: &WaveOptions,
    ) -> Result<FreeTrimCurve> {
        self.gz_in_wave_with(load, heels_deg, o, wave, crest_m, opts, false)
    }

    /// [`Hull::gz_in_wave`], where with `bounded_steps` the Krylov–Dargnies
    /// corrector may end on a Newton step whose remainder is bounded below
    /// the tolerances ([`Water::bounded_steps`]): the points' GZ, trim and
    /// draught are then the balance's to the tolerances, but their BZ and
    /// waterplane (BM_T, χ) are the last surface's, O(|Δ|) ≈ 1e-6 m off,
    /// so only a caller that keeps GZ alone asks for it
    /// ([`Hull::gz_surface`]).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn gz_in_wave_with(
        &self,
        load: &Loading,
        heels_deg: &[f64],
        o: &Orientation,
        wave: &RegularWave,
        crest_m: f64,
        opts: &WaveOptions,
        bounded_steps: bool,
    ) -> Result<FreeTrimCurve> {
        wave.check()?;
        check_crest(crest_m)?;
        if wave.height_m == 0.0 {
            return self.gz_free_trim_with(load, heels_deg, o, opts.solver);
        }
        self.check_load(load)?;
        let panels = self.wave_panels(load, wave, opts)?;
        let water = InWave {
            wave: *wave,
            crest_m,
            panels,
            smith: opts.smith,
            fit: opts.fit,
            bounded_steps,
            surfaces: Default::default(),
        };
        let mut curve = self.gz_free_trim_in(&water, load, heels_deg, o, opts.solver)?;
        if opts.smith && curve.summary.gm0_m.is_some() {
            curve.summary.gm0_m = self.smith_gm(&water, load, o, opts)?;
        }
        Ok(curve)
    }

    /// GM_T under the Smith-corrected pressure: the slope of the balanced
    /// GZ curve at upright by the central difference
    /// (GZ(δ) − GZ(−δ))/(2·sin δ), δ = [`SMITH_GM_HEEL_DEG`]. The
    /// waterplane's J/V does not hold there (the effective density varies
    /// through the volume as the ship heels); the difference errs by
    /// O(δ²) of GM (GZ = GM·sin φ + O(φ³)), about 1e-5 of it here.
    fn smith_gm(
        &self,
        water: &InWave,
        load: &Loading,
        o: &Orientation,
        opts: &WaveOptions,
    ) -> Result<Option<f64>> {
        let d = SMITH_GM_HEEL_DEG;
        let c = self.gz_free_trim_in(water, load, &[-d, 0.0, d], o, opts.solver)?;
        Ok(match (c.points[0].gz_m, c.points[2].gz_m) {
            (Some(a), Some(b)) => Some((b - a) / (2.0 * d.to_radians().sin())),
            _ => None,
        })
    }

    /// [`Hull::gz_in_wave`] with the crest amidships (x_c = 0).
    pub fn gz_on_crest(
        &self,
        load: &Loading,
        heels_deg: &[f64],
        o: &Orientation,
        wave: &RegularWave,
        opts: &WaveOptions,
    ) -> Result<FreeTrimCurve> {
        self.gz_in_wave(load, heels_deg, o, wave, 0.0, opts)
    }

    /// [`Hull::gz_in_wave`] with the trough amidships (x_c = λ/2).
    pub fn gz_in_trough(
        &self,
        load: &Loading,
        heels_deg: &[f64],
        o: &Orientation,
        wave: &RegularWave,
        opts: &WaveOptions,
    ) -> Result<FreeTrimCurve> {
        wave.check()?;
        self.gz_in_wave(load, heels_deg, o, wave, 0.5 * wave.length_m, opts)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::free_trim::Axis;

    /// The derivatives of V and l_e at a fixed mean level in a wave in the
    /// trim τ and the heel η ([`crate::free_trim::residual_jacobian`]:
    /// calm water's analytic part plus the slope's,
    /// [`super::super::fast::SlopeSums`]), against central differences of
    /// the fast kernel's V and l_e over τ ± 1e-5 and η ± 1e-5 rad, at heels
    /// where the crest's asymmetry and the heel make every term count (the
    /// wave part alone is checked to be large).
    #[test]
    fn slope_terms_complete_the_trim_and_heel_jacobian() {
        let hull =
            Hull::from_mesh(crate::builtin::wigley(100.0, 10.0, 6.25, 10.0, 60, 12, 6).unwrap())
                .unwrap();
        let load = Loading::from_volume(1000.0, Vec3::new(1.0, 0.3, 4.0)).unwrap();
        let g = load.g;
        for (heading, crest, heel_deg, fit) in [
            (180.0, 20.0, 0.0, SurfaceFit::Mean),
            (180.0, 20.0, 35.0, SurfaceFit::Nodes),
            (180.0, 70.0, 70.0, SurfaceFit::Mean),
            (150.0, 33.0, 55.0, SurfaceFit::Mean),
            (30.0, 5.0, 20.0, SurfaceFit::Nodes),
        ] {
            let water = InWave {
                wave: RegularWave::new(100.0, 5.0, heading).unwrap(),
                crest_m: crest,
                panels: 64,
                smith: false,
                fit,
                bounded_steps: true,
                surfaces: Default::default(),
            };
            let o = Orientation {
                axis: Axis::Y,
                theta0: 0.0,
                psi: 0.0,
            };
            let (eta, tau, c) = (f64::to_radians(heel_deg), 0.01, 4.2);
            let at = |eta: f64, tau: f64| {
                let f = o.frame(eta, tau);
                let sub = water.at_plane(&hull, &Waterplane { n: f.n, c }).unwrap();
                (sub.volume, f.e.dot(&(sub.cob - g)))
            };
            let h = 1e-5;
            let fd = |(p, m): ((f64, f64), (f64, f64))| {
                [(p.0 - m.0) / (2.0 * h), (p.1 - m.1) / (2.0 * h)]
            };
            let fd_tau = fd((at(eta, tau + h), at(eta, tau - h)));
            let fd_eta = fd((at(eta + h, tau), at(eta - h, tau)));
            let f = o.frame(eta, tau);
            let f_eta = o.frame_eta(eta, tau);
            let (sub, slope) = water
                .at_plane_slope(&hull, &Waterplane { n: f.n, c }, &f.e, [f.dn, f_eta.0])
                .unwrap();
            let slope = slope.unwrap().jac;
            let (_, t) = load.gravity(&f.n).unwrap();
            let jac = crate::free_trim::residual_jacobian(
                &sub,
                &(sub.cob - g),
                &t,
                &f,
                f_eta,
                Some(slope),
            );
            let a = sub.area;
            let at = format!("β {heading} x_c {crest} heel {heel_deg}");
            for (col, fd, name) in [(1, fd_tau, "τ"), (2, fd_eta, "η")] {
                let (v_q, le_q) = (jac[0][col], jac[1][col]);
                assert!(
                    (v_q - fd[0]).abs() < 1e-6 * fd[0].abs().max(a),
                    "{at}: dV/d{name} {v_q} against {}",
                    fd[0]
                );
                assert!(
                    (le_q - fd[1]).abs() < 1e-6 * fd[1].abs().max(1.0),
                    "{at}: dl_e/d{name} {le_q} against {}",
                    fd[1]
                );
            }
            let [[dv, dle], [dv_e, dle_e]] = slope;
            assert!(dv.abs() > 1e-3 * a || dle.abs() > 1e-3, "{at}: {dv} {dle}");
            if heel_deg > 0.0 {
                assert!(
                    dv_e.abs() > 1e-3 * a || dle_e.abs() > 1e-3,
                    "{at}: {dv_e} {dle_e}"
                );
            }
        }
    }

    /// A Newton step whose remainder is bounded below the tolerances ends
    /// the Krylov–Dargnies corrector without a surface to verify it: on a
    /// Wigley hull with G off the centreline, the crest off amidships, each
    /// heel 0–90° is re-evaluated by a fresh surface at the reported
    /// plane, where V and l_e are within the balance's tolerances and GZ is
    /// the reported one; the curve is the every-step-verified one to the
    /// balance's accuracy, with far fewer surfaces, and is the GZ surface's
    /// row.
    #[test]
    fn bounded_steps_end_balanced() {
        let hull =
            Hull::from_mesh(crate::builtin::wigley(100.0, 10.0, 6.25, 10.0, 120, 24, 12).unwrap())
                .unwrap();
        let load = Loading::from_volume(0.45 * hull.volume(), Vec3::new(1.5, 0.2, 4.5)).unwrap();
        let wave = RegularWave::new(100.0, 5.0, 180.0).unwrap();
        let o = Orientation {
            axis: Axis::Y,
            theta0: 0.0,
            psi: 0.0,
        };
        let heels: Vec<f64> = (0..=90).map(f64::from).collect();
        let opts = WaveOptions::default();
        let panels = hull.wave_panels(&load, &wave, &opts).unwrap();
        let water = |bounded_steps| InWave {
            wave,
            crest_m: 20.0,
            panels,
            smith: false,
            fit: opts.fit,
            bounded_steps,
            surfaces: Default::default(),
        };
        let run = |w: &InWave| {
            hull.gz_free_trim_in(w, &load, &heels, &o, BalanceSolver::Krylov)
                .unwrap()
        };
        let (wb, wv) = (water(true), water(false));
        let (bounded, verified) = (run(&wb), run(&wv));
        let count = |w: &InWave| w.surfaces.load(std::sync::atomic::Ordering::Relaxed);
        let (nb, nv) = (count(&wb), count(&wv));
        assert!(
            (nb as f64) < 0.75 * nv as f64,
            "surfaces: bounded {nb}, verified {nv}"
        );
        // The GZ surface is the bounded curve, bit for bit.
        let krylov = WaveOptions {
            solver: BalanceSolver::Krylov,
            ..opts
        };
        let table = hull
            .gz_surface(&load, &heels, &[20.0], &o, &wave, &krylov)
            .unwrap();
        let gz: Vec<f64> = bounded.points.iter().map(|p| p.gz_m.unwrap()).collect();
        assert_eq!(table.gz_m, gz);
        let vtol = crate::displacement::VOLUME_RTOL * hull.volume();
        for (p, q) in bounded.points.iter().zip(&verified.points) {
            let h = p.heel_deg;
            assert!(p.balanced && q.balanced, "heel {h}");
            let (gz, gz_v) = (p.gz_m.unwrap(), q.gz_m.unwrap());
            assert!(
                (gz - gz_v).abs() < 1e-10,
                "heel {h}: GZ {gz} against {gz_v}"
            );
            let (t, t_v) = (p.trim_deg.unwrap(), q.trim_deg.unwrap());
            assert!((t - t_v).abs() < 1e-8, "heel {h}: trim {t} against {t_v}");
            // A fresh surface at the reported plane (its offset from the
            // draught at the origin, which 90° has not).
            let f = o.frame(h.to_radians(), t.to_radians());
            let Some(draft) = p.draft_m else {
                assert_eq!(h, 90.0);
                continue;
            };
            let plane = Waterplane {
                n: f.n,
                c: draft * f.n.z,
            };
            let sub = wb.at_plane(&hull, &plane).unwrap();
            let (g, _) = load.gravity(&plane.n).unwrap();
            let r = sub.cob - g;
            let dv = sub.volume - load.volume;
            assert!(
                dv.abs() <= vtol,
                "heel {h}: V − V0 = {dv:e}, tolerance {vtol:e}"
            );
            let le = f.e.dot(&r);
            assert!(
                le.abs() <= crate::free_trim::BALANCE_TOL,
                "heel {h}: l_e = {le:e}"
            );
            let gz_fresh = crate::gz::righting_arm(&f.e, &r, &plane.n);
            assert!(
                (gz_fresh - gz).abs() < 1e-11,
                "heel {h}: GZ {gz} against the fresh surface's {gz_fresh}"
            );
        }
    }
}
