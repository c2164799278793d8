//! Two-parameter continuation of the fold, flip and symmetry-breaking
//! (pitchfork) loci on the (Ω, F) plane.
//!
//! A periodic response solves r(z; Ω, F) = 0 (harmonic balance: z the
//! Fourier coefficients; shooting: z = y(0), r = P(y) − y). A locus is the
//! curve where, besides r = 0, a scalar test function vanishes:
//!
//! - fold: det r_z = 0 (harmonic balance), det(M − I) = 0 (shooting, M the
//!   monodromy matrix), or, for a symmetric orbit, det(Φ(T/2) + I) = 0 (the
//!   half-period map's multiplier +1);
//! - flip: the subharmonic Hill determinant, or det(M + I) = 0;
//! - pitchfork: the even-harmonic Hill determinant, or det(Φ(T/2) − I) = 0
//!   (the half-period map's multiplier −1).
//!
//! The extended system R(z, F; Ω) = [r; g] (n + 1 equations in n + 1
//! unknowns, Ω the parameter) is regular at a generic fold, flip or
//! pitchfork and is continued by pseudo-arclength
//! ([`crate::continuation`]), so the locus may turn back in Ω (the cusp of
//! the fold locus). ∂r is analytic (harmonic balance) or from the
//! variational equation; the row ∂g by central differences.
//!
//! The lowest point of the wedge by this route is the lowest crossing of the
//! fold and instability loci: the codimension-two point where r = 0 and both
//! test functions vanish, refined by Newton's method on those n + 2
//! equations in (z, F, Ω).

use crate::continuation::{
    Branch, BranchEventKind, ContinuationOptions, Problem, continue_branch_along,
    solve_dense_small, tangent_with_border,
};
use crate::error::{Result, RollError, positive};
use crate::harmonic_balance::{HarmonicBalance, Instability};
use crate::integrate::Tolerances;
use crate::model::Model;
use crate::shooting::Shooting;
use crate::wedge::{ResponseMethod, WedgeOptions, response_branch};
use faer::Mat;
use serde::{Deserialize, Serialize};

mod extended;
mod family;

use extended::{Extended, newton};
pub use family::{Family, ShootingFamily};

/// Which bifurcation a locus follows; serialised, and displayed, as
/// `"fold"`, `"flip"` or `"pitchfork"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LocusKind {
    /// Saddle-node (the response jumps).
    Fold,
    /// Period doubling (asymmetric system).
    Flip,
    /// Symmetry-breaking pitchfork (symmetric system).
    Pitchfork,
}

impl std::fmt::Display for LocusKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Fold => "fold",
            Self::Flip => "flip",
            Self::Pitchfork => "pitchfork",
        })
    }
}

impl From<Instability> for LocusKind {
    fn from(i: Instability) -> Self {
        match i {
            Instability::Flip => Self::Flip,
            Instability::Pitchfork => Self::Pitchfork,
        }
    }
}

/// A computed locus: a polyline on the (Ω, F) plane.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Locus {
    /// Fold, flip or pitchfork.
    pub kind: LocusKind,
    /// Ω along the curve.
    pub omega: Vec<f64>,
    /// F along the curve.
    pub f: Vec<f64>,
    /// The response amplitude max |x| there.
    pub amplitude: Vec<f64>,
    /// The solutions z along the curve (Fourier coefficients or y(0)).
    #[serde(skip)]
    pub z: Vec<Vec<f64>>,
    /// The codimension-two points found along it (on a fold locus: where the
    /// same orbit also flips or breaks symmetry).
    pub codim2: Vec<Corner>,
    /// The points where the locus turns back in Ω (e.g. where a fold pair
    /// is born at a cusp).
    pub turns: Vec<Corner>,
}

impl Locus {
    /// The distance on the (Ω, F) plane from a point to the polyline.
    pub fn distance(&self, omega: f64, f: f64) -> f64 {
        let pts: Vec<(f64, f64)> = self
            .omega
            .iter()
            .copied()
            .zip(self.f.iter().copied())
            .collect();
        if pts.len() == 1 {
            return (pts[0].0 - omega).hypot(pts[0].1 - f);
        }
        pts.windows(2)
            .map(|s| {
                let (a, b) = (s[0], s[1]);
                let (dx, dy) = (b.0 - a.0, b.1 - a.1);
                let l2 = dx * dx + dy * dy;
                let t = if l2 > 0.0 {
                    (((omega - a.0) * dx + (f - a.1) * dy) / l2).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                (a.0 + t * dx - omega).hypot(a.1 + t * dy - f)
            })
            .fold(f64::INFINITY, f64::min)
    }
}

/// The options of the two-parameter continuation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LocusOptions {
    /// The Ω range followed.
    pub omega_min: f64,
    /// See `omega_min`.
    pub omega_max: f64,
    /// The largest arclength step.
    pub h_max: f64,
    /// The most steps in each direction.
    pub max_steps: usize,
}

impl LocusOptions {
    /// The default largest arclength step.
    pub const DEFAULT_H_MAX: f64 = 0.02;
    /// The default most steps in each direction.
    pub const DEFAULT_MAX_STEPS: usize = 400;

    /// Following over [Ω_min, Ω_max] with the default step and step count.
    pub fn in_range(omega_min: f64, omega_max: f64) -> Self {
        Self {
            omega_min,
            omega_max,
            h_max: Self::DEFAULT_H_MAX,
            max_steps: Self::DEFAULT_MAX_STEPS,
        }
    }
}

/// Continues the locus of `kind` through the point (z, F) at Ω (corrected
/// first at fixed Ω) in both directions of Ω, within [Ω_min, Ω_max],
/// 0 ≤ F ≤ `f_max` and max |x| ≤ `max_amplitude`, recording the zeros of
/// the `watch` test function along it.
#[allow(clippy::too_many_arguments)]
pub fn continue_locus(
    fam: &dyn Family,
    kind: LocusKind,
    watch: Option<LocusKind>,
    z: &[f64],
    omega: f64,
    f: f64,
    f_max: f64,
    max_amplitude: f64,
    opts: &LocusOptions,
) -> Result<Locus> {
    positive("frequency Omega", omega)?;
    positive("h_max", opts.h_max)?;
    crate::numerics::check_range(opts.omega_min, opts.omega_max)?;
    let n = fam.dim();
    let ext = Extended {
        fam,
        kinds: &[kind],
        f_max,
        watch,
        start: None,
        left: false.into(),
    };
    let mut v: Vec<f64> = z.to_vec();
    v.extend([f, omega]);
    let free: Vec<usize> = (0..=n).collect();
    newton(&ext, &mut v, &free)?;
    let ext = Extended {
        start: Some((v.clone(), opts.h_max)),
        ..ext
    };
    let copts = ContinuationOptions {
        h0: 0.25 * opts.h_max,
        h_max: opts.h_max,
        max_steps: opts.max_steps,
        p_min: opts.omega_min,
        p_max: opts.omega_max,
        max_amplitude,
        ..ContinuationOptions::default()
    };
    let never = |_: &[crate::continuation::BranchEvent]| false;
    // The tangent bordered by the F and Ω directions together (not by Ω
    // alone, singular where the locus turns in Ω): a start at a turn is
    // regular too. Each run goes one way along it.
    let mut b = vec![0.0; n + 2];
    b[n] = std::f64::consts::FRAC_1_SQRT_2;
    b[n + 1] = std::f64::consts::FRAC_1_SQRT_2;
    let t0 = match tangent_with_border(&ext, &v[..=n], v[n + 1], &b) {
        Ok(t) => t,
        Err(_) => {
            b[n] = -b[n];
            tangent_with_border(&ext, &v[..=n], v[n + 1], &b)?
        }
    };
    let run = |dir: f64| -> Result<Branch> {
        let t: Vec<f64> = t0.iter().map(|x| x * dir).collect();
        match continue_branch_along(&ext, &v[..=n], v[n + 1], t, &copts, &never) {
            Err(RollError::InvalidParameter { name, reason }) => {
                Err(RollError::InvalidParameter { name, reason })
            }
            Err(_) => Ok(Branch::default()),
            Ok(b) => Ok(b),
        }
    };
    let fwd = run(1.0)?;
    // A closed locus came back: no need to go the other way.
    let closed = ext.left.load(std::sync::atomic::Ordering::Relaxed)
        && fwd.points.last().is_some_and(|p| {
            p.z.iter()
                .chain(std::iter::once(&p.p))
                .zip(&v)
                .map(|(a, b)| (a - b) * (a - b))
                .sum::<f64>()
                .sqrt()
                < 2.0 * opts.h_max
        });
    ext.left.store(false, std::sync::atomic::Ordering::Relaxed);
    let back = if closed {
        Branch::default()
    } else {
        run(-1.0)?
    };
    let inside = |u: &[f64], p: f64| {
        (opts.omega_min..=opts.omega_max).contains(&p)
            && (0.0..=f_max).contains(&u[n])
            && fam.amplitude(&u[..n], p, u[n]) <= max_amplitude
    };
    let mut locus = Locus {
        kind,
        omega: Vec::new(),
        f: Vec::new(),
        amplitude: Vec::new(),
        z: Vec::new(),
        codim2: Vec::new(),
        turns: Vec::new(),
    };
    for e in back.events.iter().chain(&fwd.events) {
        if !inside(&e.z, e.p) {
            continue;
        }
        let c = Corner {
            omega: e.p,
            f: e.z[n],
            amplitude: fam.amplitude(&e.z[..n], e.p, e.z[n]),
        };
        match e.kind {
            BranchEventKind::Instability => locus.codim2.push(c),
            BranchEventKind::Fold => locus.turns.push(c),
        }
    }
    let pts = back
        .points
        .iter()
        .rev()
        .chain(fwd.points.iter().skip(usize::from(!back.points.is_empty())));
    for p in pts {
        if !inside(&p.z, p.p) {
            continue;
        }
        locus.omega.push(p.p);
        locus.f.push(p.z[n]);
        locus.amplitude.push(fam.amplitude(&p.z[..n], p.p, p.z[n]));
        locus.z.push(p.z[..n].to_vec());
    }
    if locus.omega.is_empty() {
        locus.omega.push(v[n + 1]);
        locus.f.push(v[n]);
        locus.amplitude.push(fam.amplitude(&v[..n], v[n + 1], v[n]));
        locus.z.push(v[..n].to_vec());
    }
    Ok(locus)
}

/// The lowest point of the wedge by the two-parameter route: the crossing
/// of a fold and an instability locus.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Corner {
    /// Ω there.
    pub omega: f64,
    /// F there.
    pub f: f64,
    /// The response amplitude max |x| there.
    pub amplitude: f64,
}

/// The fold and instability loci of a method, with the wedge's corner.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Loci {
    /// The method.
    pub method: ResponseMethod,
    /// The loci found from the seeds (fold first).
    pub loci: Vec<Locus>,
    /// The wedge's lowest point on the loci (see [`two_parameter_loci`]).
    pub corner: Option<Corner>,
}

fn family(model: &Model, method: ResponseMethod, opts: &WedgeOptions) -> Result<Box<dyn Family>> {
    Ok(match method {
        ResponseMethod::HarmonicBalance(n) => Box::new(HarmonicBalance::new(model, n)?),
        ResponseMethod::Shooting => Box::new(ShootingFamily::new(
            model,
            Tolerances::new(opts.rtol, opts.atol)?,
        )?),
    })
}

/// The two-parameter fold and flip/pitchfork loci of `method` on
/// [Ω_min, Ω_max], seeded by the events of the one-parameter continuations
/// in F at `seeds` (each locus once), and the wedge's lowest point on them:
/// a codimension-two point of a fold locus (where the same orbit folds and
/// loses stability), a minimum of F along a locus, or a crossing of two
/// loci, whichever is lowest on the wedge's boundary.
pub fn two_parameter_loci(
    model: &Model,
    method: ResponseMethod,
    seeds: &[f64],
    opts: &WedgeOptions,
    lopts: &LocusOptions,
) -> Result<Loci> {
    let fam = family(model, method, opts)?;
    let inst: LocusKind = HarmonicBalance::new(model, 1)?.instability().into();
    let mut loci: Vec<Locus> = Vec::new();
    for &w in seeds {
        let branch = response_branch(model, method, w, opts)?;
        for e in &branch.events {
            let kind = match e.kind {
                BranchEventKind::Fold => LocusKind::Fold,
                BranchEventKind::Instability => inst,
            };
            let known = loci
                .iter()
                .any(|l| l.kind == kind && l.distance(w, e.p) < 2e-4);
            if known || e.amplitude > opts.max_amplitude {
                continue;
            }
            let watch = (kind == LocusKind::Fold).then_some(inst);
            match continue_locus(
                fam.as_ref(),
                kind,
                watch,
                &e.z,
                w,
                e.p,
                opts.f_max,
                opts.max_amplitude,
                lopts,
            ) {
                Ok(l) => loci.push(l),
                Err(RollError::InvalidParameter { name, reason }) => {
                    return Err(RollError::InvalidParameter { name, reason });
                }
                Err(_) => {}
            }
        }
    }
    loci.sort_by_key(|l| l.kind != LocusKind::Fold);
    let corner = lowest_point(model, method, &loci, opts)?;
    Ok(Loci {
        method,
        loci,
        corner,
    })
}

/// The wedge's lowest point on the loci: among the codimension-two points of
/// the fold loci, the minima of F along the loci (refined by golden-section
/// search in Ω, each F solved at fixed Ω) and the crossings of the loci on
/// the (Ω, F) plane, the lowest that is
/// on the wedge's boundary — the first loss of stability from rest there,
/// as [`crate::wedge::wedge_point`] classifies it within ΔΩ = 1e-3 and
/// relative 2e-3 in F (the boundary jumps at corners and turns).
fn lowest_point(
    model: &Model,
    method: ResponseMethod,
    loci: &[Locus],
    opts: &WedgeOptions,
) -> Result<Option<Corner>> {
    let mut cands: Vec<Corner> = loci
        .iter()
        .flat_map(|l| l.codim2.iter().chain(&l.turns).copied())
        .collect();
    let f_on = |l: &Locus, w: f64, guess: f64| -> f64 {
        locus_at(model, method, l, w, guess, opts)
            .ok()
            .flatten()
            .unwrap_or(f64::NAN)
    };
    // Minima of F along every locus.
    for l in loci {
        for i in 1..l.f.len().saturating_sub(1) {
            if !(l.f[i] <= l.f[i - 1] && l.f[i] < l.f[i + 1]) {
                continue;
            }
            let (a, b) = (
                l.omega[i - 1].min(l.omega[i + 1]),
                l.omega[i - 1].max(l.omega[i + 1]),
            );
            if a >= b {
                continue;
            }
            let f_of = |w: f64| -> Result<f64> {
                let f = f_on(l, w, l.f[i]);
                Ok(if f.is_nan() { f64::INFINITY } else { f })
            };
            let (w, f) = crate::numerics::golden_section(&f_of, a, b, 60, 1e-9)?;
            if f.is_finite() {
                cands.push(Corner {
                    omega: w,
                    f,
                    amplitude: l.amplitude[i],
                });
            }
        }
    }
    // Crossings of two loci (or of one with itself) on the (Ω, F) plane
    // (different orbits: a boundary such as max(F_A, F_I) has a corner),
    // refined by regula falsi in Ω on F_fold(Ω) − F_inst(Ω), each F solved
    // at fixed Ω.
    for (ia, a) in loci.iter().enumerate() {
        for b in &loci[ia..] {
            let same = std::ptr::eq(a, b);
            for i in 1..a.omega.len() {
                for k in (if same { i + 2 } else { 1 })..b.omega.len() {
                    let p = (a.omega[i - 1], a.f[i - 1]);
                    let d1 = (a.omega[i] - p.0, a.f[i] - p.1);
                    let q = (b.omega[k - 1], b.f[k - 1]);
                    let d2 = (b.omega[k] - q.0, b.f[k] - q.1);
                    let den = d1.0 * d2.1 - d1.1 * d2.0;
                    if den == 0.0 {
                        continue;
                    }
                    let s = ((q.0 - p.0) * d2.1 - (q.1 - p.1) * d2.0) / den;
                    let t = ((q.0 - p.0) * d1.1 - (q.1 - p.1) * d1.0) / den;
                    if !(0.0..=1.0).contains(&s) || !(0.0..=1.0).contains(&t) {
                        continue;
                    }
                    let f_guess = p.1 + s * d1.1;
                    let gap = |w: f64| f_on(a, w, f_guess) - f_on(b, w, f_guess);
                    let (w0, w1) = (p.0.min(p.0 + d1.0), p.0.max(p.0 + d1.0));
                    let (w0, w1) = (w0.max(q.0.min(q.0 + d2.0)), w1.min(q.0.max(q.0 + d2.0)));
                    let (g0, g1) = (gap(w0), gap(w1));
                    if !(g0.is_finite() && g1.is_finite()) || g0.signum() == g1.signum() {
                        continue;
                    }
                    let w = crate::numerics::illinois(
                        |w| Ok(Some((gap(w), ()))).map(|o| o.filter(|v| v.0.is_finite())),
                        (w0, g0),
                        (w1, g1),
                        (),
                        1e-11,
                        60,
                    )?
                    .root;
                    let f = f_on(a, w, f_guess);
                    if f.is_finite() {
                        // The fold's amplitude, interpolated along its chord.
                        let amp = a.amplitude[i - 1] + s * (a.amplitude[i] - a.amplitude[i - 1]);
                        cands.push(Corner {
                            omega: w,
                            f,
                            amplitude: amp,
                        });
                    }
                }
            }
        }
    }
    cands.sort_by(|a, b| a.f.total_cmp(&b.f));
    for c in cands {
        // At a corner or a turn the boundary jumps, and next to a turn (a
        // cusp of two folds) the one-parameter continuation may step over
        // the fold pair: look on both sides, a little away.
        let on = [0.0, -1e-6, 1e-6, -1e-4, 1e-4, -1e-3, 1e-3]
            .iter()
            .any(|&d| {
                crate::wedge::wedge_point(model, method, c.omega + d, opts)
                    .is_ok_and(|p| p.f.is_some_and(|f| (f - c.f).abs() <= 2e-3 * c.f))
            });
        if on {
            return Ok(Some(c));
        }
    }
    Ok(None)
}

/// The point of `locus` at Ω = `omega` nearest (in F) to `f_guess`, solved
/// from the polyline's interpolation by Newton at fixed Ω; None if the locus
/// does not reach that Ω.
pub fn locus_at(
    model: &Model,
    method: ResponseMethod,
    locus: &Locus,
    omega: f64,
    f_guess: f64,
    opts: &WedgeOptions,
) -> Result<Option<f64>> {
    let fam = family(model, method, opts)?;
    let n = fam.dim();
    let ext = Extended {
        fam: fam.as_ref(),
        kinds: &[locus.kind],
        f_max: opts.f_max,
        watch: None,
        start: None,
        left: false.into(),
    };
    let mut best: Option<Vec<f64>> = None;
    for i in 1..locus.omega.len() {
        let (a, b) = (locus.omega[i - 1], locus.omega[i]);
        if (omega - a) * (omega - b) > 0.0 || a == b {
            continue;
        }
        let s = (omega - a) / (b - a);
        let f = locus.f[i - 1] + s * (locus.f[i] - locus.f[i - 1]);
        if best
            .as_ref()
            .is_some_and(|v| (v[n] - f_guess).abs() < (f - f_guess).abs())
        {
            continue;
        }
        let mut v: Vec<f64> = locus.z[i - 1]
            .iter()
            .zip(&locus.z[i])
            .map(|(x, y)| x + s * (y - x))
            .collect();
        v.extend([f, omega]);
        best = Some(v);
    }
    let Some(mut v) = best else {
        return Ok(None);
    };
    let free: Vec<usize> = (0..=n).collect();
    newton(&ext, &mut v, &free)?;
    Ok(Some(v[n]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wedge::wedge_point;

    fn opts() -> WedgeOptions {
        WedgeOptions {
            f_max: 0.4,
            ..WedgeOptions::default()
        }
    }

    fn lopts(lo: f64, hi: f64) -> LocusOptions {
        LocusOptions {
            omega_min: lo,
            omega_max: hi,
            h_max: 0.02,
            max_steps: 400,
        }
    }

    #[test]
    fn loci_pass_through_the_one_parameter_events() {
        // The two-parameter loci, continued in Ω from one seed, must hit the
        // folds and flips that the one-parameter continuations in F find
        // (by the tangent's and the test function's sign changes) elsewhere.
        let m = Model::escape(0.05, 0.0, 1.0).unwrap();
        for (method, tol) in [
            (ResponseMethod::HarmonicBalance(3), 1e-8),
            (ResponseMethod::Shooting, 1e-6),
        ] {
            let l = two_parameter_loci(&m, method, &[0.8], &opts(), &lopts(0.5, 1.2)).unwrap();
            let mut checked = 0;
            for w in [0.7, 0.75, 0.85, 0.95] {
                let p = wedge_point(&m, method, w, &opts()).unwrap();
                for (kind, f) in [
                    (LocusKind::Fold, p.f_fold),
                    (LocusKind::Flip, p.f_instability),
                ] {
                    let Some(f) = f else { continue };
                    let on = l
                        .loci
                        .iter()
                        .filter(|c| c.kind == kind)
                        .filter_map(|c| locus_at(&m, method, c, w, f, &opts()).ok().flatten())
                        .any(|g| (g - f).abs() <= tol * f);
                    assert!(on, "{method} {kind} at Omega={w}, F={f}");
                    checked += 1;
                }
            }
            assert!(checked >= 5, "{method}: {checked} events checked");
        }
    }

    #[test]
    fn lowest_points_converge_to_shooting_as_harmonics_are_added() {
        // Escape (flip) and seventh order (symmetric: pitchfork), each
        // against shooting, with the one-parameter grid's lowest point as
        // an independent check of the shooting value.
        for (model, lo, hi, seeds) in [
            (Model::escape(0.05, 0.0, 1.0).unwrap(), 0.7, 0.95, vec![0.8]),
            (
                Model::seventh_order(1.5, 1.0, 0.05, 0.0, 1.0).unwrap(),
                1.0,
                1.25,
                vec![1.1, 1.12],
            ),
        ] {
            let corner = |method| {
                two_parameter_loci(&model, method, &seeds, &opts(), &lopts(lo, hi))
                    .unwrap()
                    .corner
                    .expect("lowest point")
            };
            let exact = corner(ResponseMethod::Shooting);
            let grid: Vec<f64> = (0..26).map(|i| lo + (hi - lo) * i as f64 / 25.0).collect();
            let w = crate::wedge::wedge(&model, ResponseMethod::Shooting, &grid, &opts()).unwrap();
            let g = w.lowest_point(&model, 1.0, &opts()).unwrap().unwrap();
            // Shooting's ∂g are central differences of integrations at
            // rtol 1e-9: the turning points it locates are good to ~1e-4.
            assert!(
                (g.f0 - exact.f).abs() < 3e-4 * exact.f && (g.omega_f - exact.omega).abs() < 1e-3,
                "grid {g:?} vs two-parameter {exact:?}"
            );
            let mut last = f64::INFINITY;
            let mut first = 0.0;
            for n in [1, 3, 7] {
                let c = corner(ResponseMethod::HarmonicBalance(n));
                let err = (c.f - exact.f).abs();
                // Down to the shooting reference's own accuracy (~5e-4).
                assert!(
                    err <= last * 1.0001 + 5e-4 * exact.f,
                    "N={n}: {err} after {last}"
                );
                if n == 1 {
                    first = err;
                }
                last = err;
            }
            // Shooting's turning points (the seventh-order corner) come from
            // tangents of central-difference Jacobians: ~5e-4.
            assert!(last < 1e-3 * exact.f, "N=7 off by {last}");
            assert!(last < first, "no convergence: N=1 {first}, N=7 {last}");
        }
    }

    #[test]
    fn bad_input_is_an_error() {
        let m = Model::escape(0.05, 0.0, 1.0).unwrap();
        let o = opts();
        assert!(
            two_parameter_loci(
                &m,
                ResponseMethod::HarmonicBalance(1),
                &[0.8],
                &o,
                &lopts(1.0, 0.5)
            )
            .is_err()
        );
        assert!(
            two_parameter_loci(
                &m,
                ResponseMethod::HarmonicBalance(1),
                &[-0.8],
                &o,
                &lopts(0.5, 1.0)
            )
            .is_err()
        );
        let hb = HarmonicBalance::new(&m, 1).unwrap();
        let z = hb.rest().unwrap();
        assert!(hb.singularity(LocusKind::Pitchfork, &z, 0.8, 0.0).is_err());
    }
}
