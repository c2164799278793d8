//! Pseudo-arclength continuation of a one-parameter family r(z, p) = 0, with
//! detection of folds (the parameter turns back) and of a stability test
//! function's sign change (flip or pitchfork), each located by bisection of
//! the last arclength step.
//!
//! The corrector solves the bordered system [r_z r_p; tᵀ]·δ = −[r; tᵀ(u − u0) − h]
//! with faer's LU; the new tangent solves [r_z r_p; tᵀ]·t' = [0; 1].

use crate::error::{Result, RollError};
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

/// What was found along a branch.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum EventKind {
    /// A fold (saddle-node): the parameter reaches an extremum.
    Fold,
    /// The test function changed sign (flip or pitchfork).
    Instability,
}

/// A located event.
#[derive(Debug, Clone, PartialEq)]
pub struct Event {
    /// Fold or instability.
    pub kind: EventKind,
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
    pub events: Vec<Event>,
}

/// The bordered matrix [[r_z r_p]; tᵀ] and a solve with it.
fn bordered_solve(jac: &Mat<f64>, t: &[f64], rhs: &[f64]) -> Option<Vec<f64>> {
    let n = jac.nrows();
    let a = Mat::<f64>::from_fn(n + 1, n + 1, |i, j| if i < n { jac[(i, j)] } else { t[j] });
    let b = Mat::<f64>::from_fn(n + 1, 1, |i, _| rhs[i]);
    let x = a.partial_piv_lu().solve(&b);
    let v: Vec<f64> = (0..=n).map(|i| x[(i, 0)]).collect();
    v.iter().all(|x| x.is_finite()).then_some(v)
}

/// One corrected step of length h from u0 along t; returns the new point and
/// its unit tangent (oriented like t).
fn step<P: Problem + ?Sized>(
    pb: &P,
    u0: &[f64],
    t: &[f64],
    h: f64,
    tol: f64,
) -> Result<Option<(Vec<f64>, Vec<f64>)>> {
    let n = pb.dim();
    let mut u: Vec<f64> = u0.iter().zip(t).map(|(a, b)| a + h * b).collect();
    let mut r = vec![0.0; n];
    let mut jac = Mat::<f64>::zeros(n, n + 1);
    for _ in 0..12 {
        // An integration failure (the orbit escaped) is a failed step.
        match pb.eval(&u[..n], u[n], &mut r, Some(&mut jac)) {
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
        let mut rhs: Vec<f64> = r.iter().map(|v| -v).collect();
        rhs.push(-arc);
        let Some(d) = bordered_solve(&jac, t, &rhs) else {
            return Ok(None);
        };
        let norm = d.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        u.iter_mut().zip(&d).for_each(|(a, b)| *a += b);
        if norm < tol {
            if pb.eval(&u[..n], u[n], &mut r, Some(&mut jac)).is_err() {
                return Ok(None);
            }
            let mut rhs = vec![0.0; n];
            rhs.push(1.0);
            let Some(tn) = bordered_solve(&jac, t, &rhs) else {
                return Ok(None);
            };
            let s = tn.iter().map(|v| v * v).sum::<f64>().sqrt();
            return Ok(Some((u, tn.iter().map(|v| v / s).collect())));
        }
        if !norm.is_finite() || norm > 1.0 {
            return Ok(None);
        }
    }
    Ok(None)
}

/// The initial tangent at a regular point, oriented so that p increases
/// (`direction` > 0) or decreases.
pub fn initial_tangent<P: Problem + ?Sized>(
    pb: &P,
    z: &[f64],
    p: f64,
    direction: f64,
) -> Result<Vec<f64>> {
    let n = pb.dim();
    let mut r = vec![0.0; n];
    let mut jac = Mat::<f64>::zeros(n, n + 1);
    pb.eval(z, p, &mut r, Some(&mut jac))?;
    let mut e = vec![0.0; n + 1];
    e[n] = 1.0;
    let mut rhs = vec![0.0; n];
    rhs.push(1.0);
    let t = bordered_solve(&jac, &e, &rhs).ok_or_else(|| RollError::NoConvergence {
        method: "continuation",
        reason: "singular Jacobian at the starting point".into(),
    })?;
    let s = t.iter().map(|v| v * v).sum::<f64>().sqrt() * direction.signum();
    Ok(t.iter().map(|v| v / s).collect())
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
    stop: &dyn Fn(&[Event]) -> bool,
) -> Result<Branch> {
    let n = pb.dim();
    let mut u: Vec<f64> = z0.to_vec();
    u.push(p0);
    let mut t = initial_tangent(pb, z0, p0, direction)?;
    let mut test = pb.test(z0, p0)?;
    let mut branch = Branch::default();
    branch.points.push(BranchPoint {
        z: z0.to_vec(),
        p: p0,
        test,
        p_increasing: t[n] > 0.0,
    });
    let mut h = opts.h0;
    for _ in 0..opts.max_steps {
        let Some((un, tn)) = step(pb, &u, &t, h, opts.tol)? else {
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
            // Bisect the step length for the first of the two events.
            let (mut lo, mut hi) = (0.0, h);
            let mut kind = if fold {
                EventKind::Fold
            } else {
                EventKind::Instability
            };
            let mut found = (un.clone(), tn.clone());
            for _ in 0..50 {
                let mid = 0.5 * (lo + hi);
                let Some((um, tm)) = step(pb, &u, &t, mid, opts.tol)? else {
                    break;
                };
                let f_mid = (tm[n] > 0.0) != (t[n] > 0.0);
                let Ok(t_mid) = pb.test(&um[..n], um[n]) else {
                    break;
                };
                let c_mid = test.signum() != t_mid.signum();
                if f_mid || c_mid {
                    hi = mid;
                    kind = if f_mid && !c_mid {
                        EventKind::Fold
                    } else if c_mid && !f_mid {
                        EventKind::Instability
                    } else {
                        kind
                    };
                    found = (um, tm);
                } else {
                    lo = mid;
                }
                // p is quadratic in s at a fold, linear at a crossing.
                let tol_s = if kind == EventKind::Fold { 1e-8 } else { 1e-12 };
                if hi - lo < tol_s * (1.0 + h) {
                    break;
                }
            }
            let zf = found.0[..n].to_vec();
            branch.events.push(Event {
                kind,
                p: found.0[n],
                amplitude: pb.amplitude(&zf, found.0[n]),
                z: zf,
            });
            if stop(&branch.events) {
                return Ok(branch);
            }
        }
        u = un;
        t = tn;
        test = test_n;
        let amp = pb.amplitude(&u[..n], u[n]);
        branch.points.push(BranchPoint {
            z: u[..n].to_vec(),
            p: u[n],
            test,
            p_increasing: t[n] > 0.0,
        });
        if u[n] < opts.p_min || u[n] > opts.p_max || amp > opts.max_amplitude {
            break;
        }
        h = (h * 1.3).min(opts.h_max);
    }
    Ok(branch)
}
