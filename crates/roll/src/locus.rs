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
    Branch, ContinuationOptions, EventKind, Problem, continue_branch, solve_dense_small,
};
use crate::error::{Result, RollError, positive};
use crate::harmonic_balance::{HarmonicBalance, Instability};
use crate::integrate::Tolerances;
use crate::model::Model;
use crate::shooting::Shooting;
use crate::variational::monodromy;
use crate::wedge::{LociOptions, Method, response_branch};
use faer::Mat;
use serde::{Deserialize, Serialize};

/// Which bifurcation a locus follows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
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

/// A family of periodic responses in two parameters (Ω, F).
pub trait Family: Sync {
    /// The number of unknowns n.
    fn dim(&self) -> usize;
    /// The residual r and, if asked, [r_z | r_F | r_Ω] (n × (n + 2)).
    fn eval(
        &self,
        z: &[f64],
        omega: f64,
        f: f64,
        r: &mut [f64],
        jac: Option<&mut Mat<f64>>,
    ) -> Result<()>;
    /// The test function of `kind` at a solution.
    fn singularity(&self, kind: LocusKind, z: &[f64], omega: f64, f: f64) -> Result<f64>;
    /// max |x| of the response.
    fn amplitude(&self, z: &[f64], omega: f64, f: f64) -> f64;
    /// The relative step of the central differences of the test function.
    fn fd_step(&self) -> f64;
}

/// The determinant of r_z, the first n columns of an n × (n + 2) Jacobian.
fn det_rz(j: &Mat<f64>) -> f64 {
    let n = j.nrows();
    if n <= 24 {
        // det by elimination: solve_dense_small destroys `a`; do it here.
        let mut a: Vec<f64> = (0..n * n).map(|k| j[(k / n, k % n)]).collect();
        let mut det = 1.0;
        for k in 0..n {
            let p = (k..n)
                .max_by(|&x, &y| a[x * n + k].abs().total_cmp(&a[y * n + k].abs()))
                .unwrap_or(k);
            let piv = a[p * n + k];
            if piv == 0.0 {
                return 0.0;
            }
            if p != k {
                for c in 0..n {
                    a.swap(p * n + c, k * n + c);
                }
                det = -det;
            }
            det *= piv;
            for i in k + 1..n {
                let f = a[i * n + k] / piv;
                for c in k..n {
                    a[i * n + c] -= f * a[k * n + c];
                }
            }
        }
        det
    } else {
        j.subcols(0, n).to_owned().determinant()
    }
}

impl Family for HarmonicBalance {
    fn dim(&self) -> usize {
        HarmonicBalance::dim(self)
    }
    fn eval(
        &self,
        z: &[f64],
        omega: f64,
        f: f64,
        r: &mut [f64],
        jac: Option<&mut Mat<f64>>,
    ) -> Result<()> {
        positive("frequency Omega", omega)?;
        self.residual(z, omega, f, r, jac);
        Ok(())
    }
    fn singularity(&self, kind: LocusKind, z: &[f64], omega: f64, f: f64) -> Result<f64> {
        match kind {
            LocusKind::Fold => {
                let n = HarmonicBalance::dim(self);
                let mut r = vec![0.0; n];
                let mut j = Mat::<f64>::zeros(n, n + 2);
                self.residual(z, omega, f, &mut r, Some(&mut j));
                Ok(det_rz(&j))
            }
            k if k == LocusKind::from(self.instability()) => Ok(self.hill_determinant(z, omega)),
            k => Err(RollError::InvalidParameter {
                name: "locus kind",
                reason: format!("{k} does not apply to this model's symmetry"),
            }),
        }
    }
    fn amplitude(&self, z: &[f64], _omega: f64, _f: f64) -> f64 {
        HarmonicBalance::amplitude(self, z)
    }
    fn fd_step(&self) -> f64 {
        1e-6
    }
}

/// Shooting with both Ω and F free.
pub struct ShootingFamily {
    /// The model (its Ω and F are overridden).
    pub model: Model,
    /// Integration tolerances.
    pub tol: Tolerances,
    symmetric: bool,
}

impl ShootingFamily {
    /// Shooting on `model` with tolerances `tol`.
    pub fn new(model: &Model, tol: Tolerances) -> Result<Self> {
        let s = Shooting::new(model, tol)?;
        Ok(Self {
            symmetric: s.symmetric,
            model: s.model,
            tol,
        })
    }

    fn at(&self, omega: f64, f: f64) -> Model {
        let mut m = self.model.with_omega(omega);
        m.forcing.f = f;
        m
    }
}

impl Family for ShootingFamily {
    fn dim(&self) -> usize {
        2
    }
    fn eval(
        &self,
        z: &[f64],
        omega: f64,
        f: f64,
        r: &mut [f64],
        jac: Option<&mut Mat<f64>>,
    ) -> Result<()> {
        positive("frequency Omega", omega)?;
        let y = [z[0], z[1]];
        let m = self.at(omega, f);
        let (py, phi) = monodromy(&m, 0.0, y, m.forcing.period(), &self.tol)?;
        r[0] = py[0] - y[0];
        r[1] = py[1] - y[1];
        if let Some(j) = jac {
            for i in 0..2 {
                for k in 0..2 {
                    j[(i, k)] = phi[i][k] - if i == k { 1.0 } else { 0.0 };
                }
            }
            // ∂P/∂F and ∂P/∂Ω by central differences.
            for (col, (df, dw)) in [(2, (1.0, 0.0)), (3, (0.0, 1.0))] {
                let h = 1e-6 * (1.0 + if df > 0.0 { f.abs() } else { omega });
                let mp = self.at(omega + h * dw, f + h * df);
                let mm = self.at(omega - h * dw, f - h * df);
                let pp = crate::integrate::advance(&mp, 0.0, y, mp.forcing.period(), &self.tol)?;
                let pm = crate::integrate::advance(&mm, 0.0, y, mm.forcing.period(), &self.tol)?;
                for i in 0..2 {
                    j[(i, col)] = (pp[i] - pm[i]) / (2.0 * h);
                }
            }
        }
        Ok(())
    }
    fn singularity(&self, kind: LocusKind, z: &[f64], omega: f64, f: f64) -> Result<f64> {
        let m = self.at(omega, f);
        let y = [z[0], z[1]];
        let half = self.symmetric && kind != LocusKind::Flip;
        let span = if half { 0.5 } else { 1.0 } * m.forcing.period();
        let (_, ph) = monodromy(&m, 0.0, y, span, &self.tol)?;
        let tr = ph[0][0] + ph[1][1];
        let det = ph[0][0] * ph[1][1] - ph[0][1] * ph[1][0];
        // det(Φ − σI) = σ² − σ·tr + det.
        let sigma = match (kind, self.symmetric) {
            // Symmetric: the half-period map −Φ(T/2) has +1 at a fold, −1 at
            // the pitchfork.
            (LocusKind::Fold, true) => -1.0,
            (LocusKind::Pitchfork, true) => 1.0,
            (LocusKind::Fold, false) => 1.0,
            (LocusKind::Flip, false) => -1.0,
            (k, _) => {
                return Err(RollError::InvalidParameter {
                    name: "locus kind",
                    reason: format!("{k} does not apply to this model's symmetry"),
                });
            }
        };
        Ok(sigma * sigma - sigma * tr + det)
    }
    fn amplitude(&self, z: &[f64], omega: f64, f: f64) -> f64 {
        let s = Shooting {
            model: self.at(omega, f),
            tol: self.tol,
            symmetric: self.symmetric,
        };
        Problem::amplitude(&s, z, f)
    }
    fn fd_step(&self) -> f64 {
        1e-5
    }
}

/// The extended system of one locus as a continuation problem in Ω.
struct Extended<'a> {
    fam: &'a dyn Family,
    kinds: &'a [LocusKind],
    f_max: f64,
}

impl Extended<'_> {
    /// The n + k residuals [r; g_1..g_k] at (z, F, Ω) and, if asked, their
    /// Jacobian in (z, F, Ω) ((n + k) × (n + 2)).
    fn full(&self, v: &[f64], r: &mut [f64], jac: Option<&mut Mat<f64>>) -> Result<()> {
        let n = self.fam.dim();
        let (z, f, omega) = (&v[..n], v[n], v[n + 1]);
        match jac {
            None => self.fam.eval(z, omega, f, &mut r[..n], None)?,
            Some(j) => {
                let mut jr = Mat::<f64>::zeros(n, n + 2);
                self.fam.eval(z, omega, f, &mut r[..n], Some(&mut jr))?;
                for i in 0..n {
                    for c in 0..n + 2 {
                        j[(i, c)] = jr[(i, c)];
                    }
                }
                let mut w = v.to_vec();
                for (k, &kind) in self.kinds.iter().enumerate() {
                    for c in 0..n + 2 {
                        let h = self.fam.fd_step() * (1.0 + v[c].abs());
                        w[c] = v[c] + h;
                        let gp = self.fam.singularity(kind, &w[..n], w[n + 1], w[n])?;
                        w[c] = v[c] - h;
                        let gm = self.fam.singularity(kind, &w[..n], w[n + 1], w[n])?;
                        w[c] = v[c];
                        j[(n + k, c)] = (gp - gm) / (2.0 * h);
                    }
                }
            }
        }
        for (k, &kind) in self.kinds.iter().enumerate() {
            r[n + k] = self.fam.singularity(kind, z, omega, f)?;
        }
        Ok(())
    }
}

impl Problem for Extended<'_> {
    fn dim(&self) -> usize {
        self.fam.dim() + 1
    }
    fn eval(&self, u: &[f64], p: f64, r: &mut [f64], jac: Option<&mut Mat<f64>>) -> Result<()> {
        let mut v = u.to_vec();
        v.push(p);
        self.full(&v, r, jac)
    }
    fn test(&self, _u: &[f64], _p: f64) -> Result<f64> {
        Ok(1.0)
    }
    fn amplitude(&self, u: &[f64], p: f64) -> f64 {
        let n = self.fam.dim();
        let f = u[n];
        if !(0.0..=self.f_max).contains(&f) {
            return f64::INFINITY;
        }
        self.fam.amplitude(&u[..n], p, f)
    }
}

/// Newton's method on the square system `ext.full` = 0 in the unknowns
/// selected by `free` (indices into v = (z, F, Ω)); the others stay fixed.
fn newton(ext: &Extended, v: &mut [f64], free: &[usize]) -> Result<()> {
    let n = ext.fam.dim();
    let m = n + ext.kinds.len();
    if free.len() != m {
        return Err(RollError::InvalidParameter {
            name: "locus Newton",
            reason: format!("{} unknowns for {m} equations", free.len()),
        });
    }
    let mut r = vec![0.0; m];
    let mut j = Mat::<f64>::zeros(m, n + 2);
    for _ in 0..30 {
        ext.full(v, &mut r, Some(&mut j))?;
        let mut a: Vec<f64> = (0..m * m).map(|k| j[(k / m, free[k % m])]).collect();
        let mut d: Vec<f64> = r.iter().map(|x| -x).collect();
        if !solve_dense_small(&mut a, &mut d) {
            break;
        }
        let step = d.iter().fold(0.0f64, |s, x| s.max(x.abs()));
        for (&i, dx) in free.iter().zip(&d) {
            v[i] += dx;
        }
        if step < 1e-11 * (1.0 + v.iter().fold(0.0f64, |s, x| s.max(x.abs()))) {
            ext.full(v, &mut r, None)?;
            if r.iter().all(|x| x.is_finite()) {
                return Ok(());
            }
        }
        if !step.is_finite() || step > 10.0 {
            break;
        }
    }
    Err(RollError::NoConvergence {
        method: "locus Newton",
        reason: format!("no {:?} point found near Omega = {}", ext.kinds, v[n + 1]),
    })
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
}

impl Locus {
    /// The distance on the (Ω, F) plane from a point to the polyline.
    pub fn distance(&self, omega: f64, f: f64) -> f64 {
        let pts: Vec<(f64, f64)> = self.omega.iter().copied().zip(self.f.iter().copied()).collect();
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

/// Continues the locus of `kind` through the point (z, F) at Ω (corrected
/// first at fixed Ω) in both directions of Ω, within [Ω_min, Ω_max],
/// 0 ≤ F ≤ `f_max` and max |x| ≤ `max_amplitude`.
#[allow(clippy::too_many_arguments)]
pub fn continue_locus(
    fam: &dyn Family,
    kind: LocusKind,
    z: &[f64],
    omega: f64,
    f: f64,
    f_max: f64,
    max_amplitude: f64,
    opts: &LocusOptions,
) -> Result<Locus> {
    positive("frequency Omega", omega)?;
    positive("h_max", opts.h_max)?;
    crate::melnikov::check_range(opts.omega_min, opts.omega_max)?;
    let n = fam.dim();
    let ext = Extended {
        fam,
        kinds: &[kind],
        f_max,
    };
    let mut v: Vec<f64> = z.to_vec();
    v.extend([f, omega]);
    let free: Vec<usize> = (0..=n).collect();
    newton(&ext, &mut v, &free)?;
    let copts = ContinuationOptions {
        h0: 0.25 * opts.h_max,
        h_max: opts.h_max,
        max_steps: opts.max_steps,
        p_min: opts.omega_min,
        p_max: opts.omega_max,
        max_amplitude,
        ..ContinuationOptions::default()
    };
    let never = |_: &[crate::continuation::Event]| false;
    let run = |dir: f64| -> Result<Branch> {
        match continue_branch(&ext, &v[..=n], v[n + 1], dir, &copts, &never) {
            Err(RollError::InvalidParameter { name, reason }) => {
                Err(RollError::InvalidParameter { name, reason })
            }
            Err(_) => Ok(Branch::default()),
            Ok(b) => Ok(b),
        }
    };
    let back = run(-1.0)?;
    let fwd = run(1.0)?;
    let inside = |u: &[f64], p: f64| {
        (opts.omega_min..=opts.omega_max).contains(&p)
            && ext.amplitude(u, p) <= max_amplitude
    };
    let mut locus = Locus {
        kind,
        omega: Vec::new(),
        f: Vec::new(),
        amplitude: Vec::new(),
        z: Vec::new(),
    };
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
    pub method: Method,
    /// The loci found from the seeds (fold first).
    pub loci: Vec<Locus>,
    /// The lowest crossing of a fold and an instability locus, refined.
    pub corner: Option<Corner>,
}

fn family(model: &Model, method: Method, opts: &LociOptions) -> Result<Box<dyn Family>> {
    Ok(match method {
        Method::HarmonicBalance(n) => Box::new(HarmonicBalance::new(model, n)?),
        Method::Shooting => Box::new(ShootingFamily::new(
            model,
            Tolerances::new(opts.rtol, opts.atol)?,
        )?),
    })
}

/// The two-parameter fold and flip/pitchfork loci of `method` on
/// [Ω_min, Ω_max], seeded by the events of the one-parameter continuations
/// in F at `seeds` (each locus once), and their lowest crossing.
pub fn two_parameter_loci(
    model: &Model,
    method: Method,
    seeds: &[f64],
    opts: &LociOptions,
    lopts: &LocusOptions,
) -> Result<Loci> {
    let fam = family(model, method, opts)?;
    let inst: LocusKind = HarmonicBalance::new(model, 1)?.instability().into();
    let mut loci: Vec<Locus> = Vec::new();
    for &w in seeds {
        let branch = response_branch(model, method, w, opts)?;
        for e in &branch.events {
            let kind = match e.kind {
                EventKind::Fold => LocusKind::Fold,
                EventKind::Instability => inst,
            };
            let known = loci
                .iter()
                .any(|l| l.kind == kind && l.distance(w, e.p) < 2e-3);
            if known || e.amplitude > opts.max_amplitude {
                continue;
            }
            match continue_locus(
                fam.as_ref(),
                kind,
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
    let corner = lowest_crossing(fam.as_ref(), &loci, inst, opts.f_max)?;
    Ok(Loci {
        method,
        loci,
        corner,
    })
}

/// The lowest crossing of a fold locus with an instability locus: the
/// polylines' segment intersections, each refined by Newton on
/// [r; g_fold; g_inst] = 0 in (z, F, Ω).
fn lowest_crossing(
    fam: &dyn Family,
    loci: &[Locus],
    inst: LocusKind,
    f_max: f64,
) -> Result<Option<Corner>> {
    let n = fam.dim();
    let ext = Extended {
        fam,
        kinds: &[LocusKind::Fold, inst],
        f_max,
    };
    let mut best: Option<Corner> = None;
    for a in loci.iter().filter(|l| l.kind == LocusKind::Fold) {
        for b in loci.iter().filter(|l| l.kind == inst) {
            for i in 1..a.omega.len() {
                for k in 1..b.omega.len() {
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
                    let mut v: Vec<f64> = a.z[i - 1]
                        .iter()
                        .zip(&a.z[i])
                        .map(|(x, y)| x + s * (y - x))
                        .collect();
                    v.extend([p.1 + s * d1.1, p.0 + s * d1.0]);
                    let free: Vec<usize> = (0..n + 2).collect();
                    if newton(&ext, &mut v, &free).is_err() {
                        continue;
                    }
                    let c = Corner {
                        omega: v[n + 1],
                        f: v[n],
                        amplitude: fam.amplitude(&v[..n], v[n + 1], v[n]),
                    };
                    if best.is_none_or(|b| c.f < b.f) {
                        best = Some(c);
                    }
                }
            }
        }
    }
    Ok(best)
}

/// The point of `locus` at Ω = `omega` nearest (in F) to `f_guess`, solved
/// from the polyline's interpolation by Newton at fixed Ω; None if the locus
/// does not reach that Ω.
pub fn locus_at(
    model: &Model,
    method: Method,
    locus: &Locus,
    omega: f64,
    f_guess: f64,
    opts: &LociOptions,
) -> Result<Option<f64>> {
    let fam = family(model, method, opts)?;
    let n = fam.dim();
    let ext = Extended {
        fam: fam.as_ref(),
        kinds: &[locus.kind],
        f_max: opts.f_max,
    };
    let mut best: Option<Vec<f64>> = None;
    for i in 1..locus.omega.len() {
        let (a, b) = (locus.omega[i - 1], locus.omega[i]);
        if (omega - a) * (omega - b) > 0.0 || a == b {
            continue;
        }
        let s = (omega - a) / (b - a);
        let f = locus.f[i - 1] + s * (locus.f[i] - locus.f[i - 1]);
        if best.as_ref().is_some_and(|v| (v[n] - f_guess).abs() < (f - f_guess).abs()) {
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

    #[test]
    #[ignore]
    fn print_corners() {
        let opts = LociOptions {
            f_max: 0.4,
            ..LociOptions::default()
        };
        for (name, model, lo, hi) in [
            ("escape", Model::escape(0.05, 0.0, 1.0).unwrap(), 0.5, 1.2),
            (
                "seventh",
                Model::seventh_order(1.5, 1.0, 0.05, 0.0, 1.0).unwrap(),
                0.6,
                1.5,
            ),
        ] {
            let lopts = LocusOptions {
                omega_min: lo,
                omega_max: hi,
                h_max: 0.02,
                max_steps: 2000,
            };
            for method in [
                Method::HarmonicBalance(1),
                Method::HarmonicBalance(7),
                Method::Shooting,
            ] {
                let t = std::time::Instant::now();
                let l = two_parameter_loci(&model, method, &[0.8, 1.0, 1.1], &opts, &lopts).unwrap();
                println!("{name} {method}: corner {:?} ({:?})", l.corner, t.elapsed());
                for c in &l.loci {
                    println!(
                        "  {} {} pts, Omega {:.3}..{:.3}, F {:.4}..{:.4}",
                        c.kind,
                        c.omega.len(),
                        c.omega.iter().cloned().fold(f64::INFINITY, f64::min),
                        c.omega.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
                        c.f.iter().cloned().fold(f64::INFINITY, f64::min),
                        c.f.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
                    );
                }
                let w = crate::wedge::wedge(&model, method, &(0..41).map(|i| lo + (hi - lo) * i as f64 / 40.0).collect::<Vec<_>>(), &opts).unwrap();
                println!("  grid lowest {:?}", w.lowest_point(&model, 0.8, &opts).unwrap());
            }
        }
    }
}
