//! Pseudo-arclength continuation of a one-parameter family r(z, p) = 0, with
//! detection of folds (the parameter turns back) and of a stability test
//! function's sign change (flip or pitchfork), each located by bisection of
//! the last arclength step.
//!
//! The corrector solves the bordered system [r_z r_p; tᵀ]·δ = −[r; tᵀ(u − u0) − h]
//! with faer's LU; the new tangent solves [r_z r_p; tᵀ]·t' = [0; 1].

use crate::error::{Result, RollError};
use crate::numerics::illinois;
use faer::Mat;
use faer::prelude::*;

/// A family r(z, p) = 0 of dimension n with a stability test function.
pub trait Problem: Sync {
    /// n, the number of unknowns z.
    fn dim(&self) -> usize;
    /// The residual r (length n) and, if asked, the Jacobian [r_z | r_p]
    /// (n × (n + 1)).
    fn eval(&self, z: &[f64], p: f64, r: &mut [f64], jac: Option<&mut Mat<f64>>) -> Result<()>;
    /// A function whose sign change marks a loss of stability other than a
    /// fold (a flip or a pitchfork).
    fn test(&self, z: &[f64], p: f64) -> Result<f64>;
    /// A size of the solution (e.g. max |x|); continuation stops beyond
    /// [`ContinuationOptions::max_amplitude`].
    fn amplitude(&self, z: &[f64], p: f64) -> f64;
    /// A cheap upper bound of [`Problem::amplitude`]; the exact amplitude is
    /// computed only when the bound exceeds the limit.
    fn amplitude_bound(&self, z: &[f64], p: f64) -> f64 {
        self.amplitude(z, p)
    }
}

/// Step control of the continuation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContinuationOptions {
    /// The first step length.
    pub h0: f64,
    /// The largest step length.
    pub h_max: f64,
    /// The smallest step length before giving up.
    pub h_min: f64,
    /// The most steps.
    pub max_steps: usize,
    /// Stop when the parameter leaves [p_min, p_max].
    pub p_min: f64,
    /// See `p_min`.
    pub p_max: f64,
    /// Stop when the solution's amplitude exceeds this (escape).
    pub max_amplitude: f64,
    /// Newton tolerance on the correction.
    pub tol: f64,
}

impl Default for ContinuationOptions {
    fn default() -> Self {
        Self {
            h0: 1e-3,
            h_max: 0.02,
            h_min: 1e-9,
            max_steps: 4000,
            p_min: f64::NEG_INFINITY,
            p_max: f64::INFINITY,
            max_amplitude: f64::INFINITY,
            tol: 1e-10,
        }
    }
}

/// What was found along a branch; serialised, and displayed, as `"fold"`
/// or `"instability"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BranchEventKind {
    /// A fold (saddle-node): the parameter reaches an extremum.
    Fold,
    /// The test function changed sign (flip or pitchfork).
    Instability,
}

impl std::fmt::Display for BranchEventKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Fold => "fold",
            Self::Instability => "instability",
        })
    }
}

/// A located event.
#[derive(Debug, Clone, PartialEq)]
pub struct BranchEvent {
    /// Fold or instability.
    pub kind: BranchEventKind,
    /// The parameter there.
    pub p: f64,
    /// The solution there.
    pub z: Vec<f64>,
    /// Its amplitude.
    pub amplitude: f64,
}

/// One point of a branch.
#[derive(Debug, Clone, PartialEq)]
pub struct BranchPoint {
    /// The solution.
    pub z: Vec<f64>,
    /// The parameter.
    pub p: f64,
    /// The test function's value.
    pub test: f64,
    /// Whether dp/ds > 0 along the branch's orientation.
    pub p_increasing: bool,
}

/// A computed branch and its events.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Branch {
    /// The points in order.
    pub points: Vec<BranchPoint>,
    /// Folds and instabilities in order.
    pub events: Vec<BranchEvent>,
}

/// Systems up to this size are solved by Gaussian elimination on a flat
/// buffer; larger ones by faer's LU.
const SMALL: usize = 24;

/// Solves the dense n × n system a·x = b in place (x overwrites b) by
/// Gaussian elimination with partial pivoting; `a` is row-major and is
/// destroyed. Returns false if singular or not finite.
pub(crate) fn solve_dense_small(a: &mut [f64], b: &mut [f64]) -> bool {
    let n = b.len();
    for k in 0..n {
        let mut p = k;
        for i in k + 1..n {
            if a[i * n + k].abs() > a[p * n + k].abs() {
                p = i;
            }
        }
        let piv = a[p * n + k];
        if piv == 0.0 || !piv.is_finite() {
            return false;
        }
        if p != k {
            for j in 0..n {
                a.swap(p * n + j, k * n + j);
            }
            b.swap(p, k);
        }
        for i in k + 1..n {
            let f = a[i * n + k] / piv;
            if f != 0.0 {
                for j in k..n {
                    a[i * n + j] -= f * a[k * n + j];
                }
                b[i] -= f * b[k];
            }
        }
    }
    for k in (0..n).rev() {
        let mut v = b[k];
        for j in k + 1..n {
            v -= a[k * n + j] * b[j];
        }
        b[k] = v / a[k * n + k];
    }
    b.iter().all(|v| v.is_finite())
}

/// Scratch space of a continuation: the residual, the Jacobian and the
/// bordered system, allocated once per branch.
struct Work {
    r: Vec<f64>,
    jac: Mat<f64>,
    a: Vec<f64>,
    x: Vec<f64>,
}

impl Work {
    fn new(n: usize) -> Self {
        Self {
            r: vec![0.0; n],
            jac: Mat::zeros(n, n + 1),
            a: vec![0.0; (n + 1) * (n + 1)],
            x: vec![0.0; n + 1],
        }
    }

    /// Solves [[r_z r_p]; tᵀ]·x = rhs with the Jacobian in `self.jac`; the
    /// solution is left in `self.x`.
    fn bordered_solve(&mut self, t: &[f64], rhs: &[f64]) -> bool {
        let n = self.jac.nrows();
        let m = n + 1;
        if m <= SMALL {
            for i in 0..n {
                for j in 0..m {
                    self.a[i * m + j] = self.jac[(i, j)];
                }
            }
            self.a[n * m..(n + 1) * m].copy_from_slice(&t[..m]);
            self.x.copy_from_slice(rhs);
            solve_dense_small(&mut self.a, &mut self.x)
        } else {
            let a = Mat::<f64>::from_fn(m, m, |i, j| if i < n { self.jac[(i, j)] } else { t[j] });
            let b = Mat::<f64>::from_fn(m, 1, |i, _| rhs[i]);
            let x = a.partial_piv_lu().solve(&b);
            for i in 0..m {
                self.x[i] = x[(i, 0)];
            }
            self.x.iter().all(|v| v.is_finite())
        }
    }
}

/// One corrected step of length h from u0 along t; returns the new point and
/// its unit tangent (oriented like t).
fn step<P: Problem + ?Sized>(
    pb: &P,
    w: &mut Work,
    u0: &[f64],
    t: &[f64],
    h: f64,
    tol: f64,
    strict: bool,
) -> Result<Option<(Vec<f64>, Vec<f64>)>> {
    let n = pb.dim();
    let mut u: Vec<f64> = u0.iter().zip(t).map(|(a, b)| a + h * b).collect();
    let mut rhs = vec![0.0; n + 1];
    let mut prev = f64::INFINITY;
    for _ in 0..12 {
        // An integration failure (the orbit escaped) is a failed step.
        match pb.eval(&u[..n], u[n], &mut w.r, Some(&mut w.jac)) {
            Err(RollError::InvalidParameter { name, reason }) => {
                return Err(RollError::InvalidParameter { name, reason });
            }
            Err(_) => return Ok(None),
            Ok(()) => {}
        }
        let arc: f64 = u
            .iter()
            .zip(u0)
            .zip(t)
            .map(|((a, b), c)| (a - b) * c)
            .sum::<f64>()
            - h;
        for (d, v) in rhs.iter_mut().zip(&w.r) {
            *d = -v;
        }
        rhs[n] = -arc;
        if !w.bordered_solve(t, &rhs) {
            return Ok(None);
        }
        let norm = w.x.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        u.iter_mut().zip(&w.x).for_each(|(a, b)| *a += b);
        // Converged when the correction is below tol, or (unless `strict`,
        // as for locating events) when the contraction θ = |δ_k|/|δ_{k−1}|
        // bounds the remaining error θ|δ_k|/(1 − θ) below tol.
        let theta = norm / prev;
        prev = norm;
        if norm < tol || (!strict && theta < 0.5 && theta * norm / (1.0 - theta) < tol) {
            // The tangent from the last Jacobian (at a point within tol).
            rhs.iter_mut().for_each(|v| *v = 0.0);
            rhs[n] = 1.0;
            if !w.bordered_solve(t, &rhs) {
                return Ok(None);
            }
            let s = w.x.iter().map(|v| v * v).sum::<f64>().sqrt();
            return Ok(Some((u, w.x.iter().map(|v| v / s).collect())));
        }
        if !norm.is_finite() || norm > 1.0 {
            return Ok(None);
        }
    }
    Ok(None)
}

/// The unit tangent at a regular point of the curve r(u) = 0 (u = (z, p)),
/// from [r_u; bᵀ]·t = [0; 1] with the border b, oriented so that t·b > 0.
pub fn tangent_with_border<P: Problem + ?Sized>(
    pb: &P,
    z: &[f64],
    p: f64,
    b: &[f64],
) -> Result<Vec<f64>> {
    let n = pb.dim();
    let mut w = Work::new(n);
    pb.eval(z, p, &mut w.r, Some(&mut w.jac))?;
    let mut e = vec![0.0; n + 1];
    e[n] = 1.0;
    if !w.bordered_solve(b, &e) {
        return Err(RollError::NoConvergence {
            method: "continuation",
            reason: "singular bordered Jacobian at the starting point".into(),
        });
    }
    let s = w.x.iter().map(|v| v * v).sum::<f64>().sqrt();
    Ok(w.x.iter().map(|v| v / s).collect())
}

/// The initial tangent at a regular point, oriented so that p increases
/// (`direction` > 0) or decreases.
pub fn initial_tangent<P: Problem + ?Sized>(
    pb: &P,
    z: &[f64],
    p: f64,
    direction: f64,
) -> Result<Vec<f64>> {
    // Bordered by e_p: the tangent whose p-component is positive.
    let mut e = vec![0.0; pb.dim() + 1];
    e[pb.dim()] = 1.0;
    let t = tangent_with_border(pb, z, p, &e)?;
    Ok(if direction.is_sign_negative() {
        t.iter().map(|v| -v).collect()
    } else {
        t
    })
}

/// Continues the branch from the solution (z0, p0) in the direction of
/// increasing (`direction` > 0) or decreasing p, recording points and events.
/// After each located event `stop(events)` decides whether to end there.
pub fn continue_branch<P: Problem + ?Sized>(
    pb: &P,
    z0: &[f64],
    p0: f64,
    direction: f64,
    opts: &ContinuationOptions,
    stop: &dyn Fn(&[BranchEvent]) -> bool,
) -> Result<Branch> {
    let t = initial_tangent(pb, z0, p0, direction)?;
    continue_branch_along(pb, z0, p0, t, opts, stop)
}

/// [`continue_branch`] from (z0, p0) along the given unit tangent t0
/// (length n + 1), e.g. at a point where the parameter turns.
pub fn continue_branch_along<P: Problem + ?Sized>(
    pb: &P,
    z0: &[f64],
    p0: f64,
    t0: Vec<f64>,
    opts: &ContinuationOptions,
    stop: &dyn Fn(&[BranchEvent]) -> bool,
) -> Result<Branch> {
    let n = pb.dim();
    let mut u: Vec<f64> = z0.to_vec();
    u.push(p0);
    let mut t = t0;
    let mut test = pb.test(z0, p0)?;
    let mut branch = Branch::default();
    branch.points.push(BranchPoint {
        z: z0.to_vec(),
        p: p0,
        test,
        p_increasing: t[n] > 0.0,
    });
    let mut h = opts.h0;
    let mut w = Work::new(n);
    for _ in 0..opts.max_steps {
        let Some((un, tn)) = step(pb, &mut w, &u, &t, h, opts.tol, false)? else {
            h *= 0.5;
            if h < opts.h_min {
                break;
            }
            continue;
        };
        let Ok(test_n) = pb.test(&un[..n], un[n]) else {
            h *= 0.5;
            if h < opts.h_min {
                break;
            }
            continue;
        };
        let fold = (tn[n] > 0.0) != (t[n] > 0.0);
        let crossed = test.signum() != test_n.signum() && test != 0.0;
        if fold || crossed {
            // Locate each event in the step by regula falsi on the arclength
            // (on dp/ds for a fold, on the test function for a crossing), and
            // keep the first.
            let tol_s = 1e-12 * (1.0 + h);
            let mut first: Option<(f64, BranchEventKind, Vec<f64>)> = None;
            if fold {
                let (s, uf) =
                    illinois(
                        |s| {
                            Ok(step(pb, &mut w, &u, &t, s, opts.tol, true)?
                                .map(|(um, tm)| (tm[n], um)))
                        },
                        (0.0, t[n]),
                        (h, tn[n]),
                        un.clone(),
                        tol_s,
                        60,
                    )?
                    .into_root();
                first = Some((s, BranchEventKind::Fold, uf));
            }
            if crossed {
                let (s, uc) = illinois(
                    |s| {
                        Ok(step(pb, &mut w, &u, &t, s, opts.tol, true)?
                            .and_then(|(um, _)| pb.test(&um[..n], um[n]).ok().map(|g| (g, um))))
                    },
                    (0.0, test),
                    (h, test_n),
                    un.clone(),
                    tol_s,
                    60,
                )?
                .into_root();
                // A crossing at the fold itself (to the location's accuracy)
                // counts as the fold.
                if first.as_ref().is_none_or(|f| s < f.0 - 1e-9 * h) {
                    first = Some((s, BranchEventKind::Instability, uc));
                }
            }
            if let Some((_, kind, found)) = first {
                if found[n] < opts.p_min || found[n] > opts.p_max {
                    // The event lies beyond the range: so does the branch.
                    break;
                }
                let zf = found[..n].to_vec();
                branch.events.push(BranchEvent {
                    kind,
                    p: found[n],
                    amplitude: pb.amplitude(&zf, found[n]),
                    z: zf,
                });
                if stop(&branch.events) {
                    return Ok(branch);
                }
            }
        }
        u = un;
        t = tn;
        test = test_n;
        let escaped = pb.amplitude_bound(&u[..n], u[n]) > opts.max_amplitude
            && pb.amplitude(&u[..n], u[n]) > opts.max_amplitude;
        branch.points.push(BranchPoint {
            z: u[..n].to_vec(),
            p: u[n],
            test,
            p_increasing: t[n] > 0.0,
        });
        if u[n] < opts.p_min || u[n] > opts.p_max || escaped {
            break;
        }
        h = (h * 1.3).min(opts.h_max);
    }
    Ok(branch)
}
