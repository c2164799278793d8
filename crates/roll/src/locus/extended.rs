//! A locus's extended system R(z, F; Ω) = [r; g] as a continuation problem
//! in Ω, and Newton's method on it with some unknowns held.

use super::*;

/// The extended system of one locus as a continuation problem in Ω.
pub(super) struct Extended<'a> {
    pub(super) fam: &'a dyn Family,
    pub(super) kinds: &'a [LocusKind],
    pub(super) f_max: f64,
    /// A test function watched along the locus (its zeros: codimension-two
    /// points).
    pub(super) watch: Option<LocusKind>,
    /// The start (z, F, Ω) and a closing distance: a locus that has left
    /// the start by more than 4× and comes back within 1× is closed and
    /// ends there.
    pub(super) start: Option<(Vec<f64>, f64)>,
    pub(super) left: std::sync::atomic::AtomicBool,
}

impl Extended<'_> {
    /// The n + k residuals [r; g_1..g_k] at (z, F, Ω) and, if asked, their
    /// Jacobian in (z, F, Ω) ((n + k) × (n + 2)).
    pub(super) fn full(&self, v: &[f64], r: &mut [f64], jac: Option<&mut Mat<f64>>) -> Result<()> {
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
        // A corrector wandering to Ω ≤ 0 is a failed step, not bad input.
        if !(p > 0.0 && p.is_finite()) {
            return Err(RollError::NoConvergence {
                method: "locus continuation",
                reason: format!("left Omega > 0 (Omega = {p})"),
            });
        }
        let mut v = u.to_vec();
        v.push(p);
        self.full(&v, r, jac)
    }
    fn test(&self, u: &[f64], p: f64) -> Result<f64> {
        let n = self.fam.dim();
        match self.watch {
            Some(k) => self.fam.singularity(k, &u[..n], p, u[n]),
            None => Ok(1.0),
        }
    }
    fn amplitude(&self, u: &[f64], p: f64) -> f64 {
        use std::sync::atomic::Ordering::Relaxed;
        let n = self.fam.dim();
        let f = u[n];
        if !(0.0..=self.f_max).contains(&f) {
            return f64::INFINITY;
        }
        if let Some((s, h)) = &self.start {
            let d = u
                .iter()
                .chain(std::iter::once(&p))
                .zip(s)
                .map(|(a, b)| (a - b) * (a - b))
                .sum::<f64>()
                .sqrt();
            if d > 4.0 * h {
                self.left.store(true, Relaxed);
            } else if d < *h && self.left.load(Relaxed) {
                return f64::INFINITY;
            }
        }
        self.fam.amplitude(&u[..n], p, f)
    }
}

/// Newton's method on the square system `ext.full` = 0 in the unknowns
/// selected by `free` (indices into v = (z, F, Ω)); the others stay fixed.
pub(super) fn newton(ext: &Extended, v: &mut [f64], free: &[usize]) -> Result<()> {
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
