//! The families of periodic responses a locus is continued in: harmonic
//! balance (r the balance residual) and shooting (r = P(y) − y), each with
//! its test functions of fold, flip and pitchfork.

use super::*;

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
pub(super) fn det_rz(j: &Mat<f64>) -> f64 {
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

/// Shooting with both Ω and F free (on the half-period map for a
/// symmetric model, see [`crate::shooting`]).
pub struct ShootingFamily {
    shooting: Shooting,
}

impl ShootingFamily {
    /// Shooting on `model` with tolerances `tol`.
    pub fn new(model: &Model, tol: Tolerances) -> Result<Self> {
        Ok(Self {
            shooting: Shooting::new(model, tol)?,
        })
    }

    fn at(&self, omega: f64, f: f64) -> Model {
        let mut m = self.shooting.model.with_omega(omega);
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
        let s = &self.shooting;
        let (py, d) = s.residual_map(&self.at(omega, f), y)?;
        r[0] = py[0] - y[0];
        r[1] = py[1] - y[1];
        if let Some(j) = jac {
            for i in 0..2 {
                for k in 0..2 {
                    j[(i, k)] = d[i][k] - if i == k { 1.0 } else { 0.0 };
                }
            }
            // ∂/∂F and ∂/∂Ω by central differences.
            for (col, df) in [(2, true), (3, false)] {
                let h = 1e-6 * (1.0 + if df { f.abs() } else { omega });
                let (mp, mm) = if df {
                    (self.at(omega, f + h), self.at(omega, f - h))
                } else {
                    (self.at(omega + h, f), self.at(omega - h, f))
                };
                let pp = s.residual_map_only(&mp, y)?;
                let pm = s.residual_map_only(&mm, y)?;
                for i in 0..2 {
                    j[(i, col)] = (pp[i] - pm[i]) / (2.0 * h);
                }
            }
        }
        Ok(())
    }
    fn singularity(&self, kind: LocusKind, z: &[f64], omega: f64, f: f64) -> Result<f64> {
        let s = &self.shooting;
        let inst = if s.symmetric {
            LocusKind::Pitchfork
        } else {
            LocusKind::Flip
        };
        if kind != LocusKind::Fold && kind != inst {
            return Err(RollError::InvalidParameter {
                name: "locus kind",
                reason: format!("{kind} does not apply to this model's symmetry"),
            });
        }
        // D = DG (symmetric) or M: a fold is D's multiplier +1, a flip of P
        // or the pitchfork (G's flip) its −1; det(D − σI) = σ² − σ·tr + det.
        let (_, d) = s.residual_map(&self.at(omega, f), [z[0], z[1]])?;
        let tr = d[0][0] + d[1][1];
        let det = d[0][0] * d[1][1] - d[0][1] * d[1][0];
        let sigma = if kind == LocusKind::Fold { 1.0 } else { -1.0 };
        Ok(sigma * sigma - sigma * tr + det)
    }
    fn amplitude(&self, z: &[f64], omega: f64, f: f64) -> f64 {
        let s = Shooting {
            model: self.at(omega, f),
            tol: self.shooting.tol,
            symmetric: self.shooting.symmetric,
        };
        Problem::amplitude(&s, z, f)
    }
    fn fd_step(&self) -> f64 {
        1e-5
    }
}
