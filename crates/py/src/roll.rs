//! Python bindings: roll (the model, simulation, Poincaré maps, sweeps).

use crate::errors::roll_err;
use capsize_roll::{Damping, Forcing, Model, Polynomial, Restoring, TabulatedGz};
use pyo3::prelude::*;

/// The scaled roll model ẍ + 2ζẋ + d2|ẋ|ẋ + d3ẋ³ + R(x) = B + F cos(Ωτ + ψ0).
///
/// `Model(coeffs, zeta=0.05, forcing=0.0, omega=1.0, psi0_deg=0.0, bias=0.0,
/// d2=0.0, d3=0.0)` builds a polynomial restoring R(x) = Σ c_k x^k; the static
/// constructors build the named families. ψ0 is in degrees.
#[pyclass(name = "Model", module = "capsize.roll", frozen)]
#[derive(Clone)]
pub struct PyModel {
    inner: Model,
}

impl PyModel {
    /// The wrapped model (for other binding areas taking a `Model` argument).
    pub fn model(&self) -> &Model {
        &self.inner
    }

    /// Wraps a model.
    pub fn from_model(inner: Model) -> Self {
        Self { inner }
    }
}

#[allow(clippy::too_many_arguments)]
fn build(
    restoring: Restoring,
    zeta: f64,
    forcing: f64,
    omega: f64,
    psi0_deg: f64,
    bias: f64,
    d2: f64,
    d3: f64,
) -> PyResult<PyModel> {
    let damping = Damping {
        linear: 2.0 * zeta,
        quadratic: d2,
        cubic: d3,
    };
    let f = Forcing {
        f: forcing,
        omega,
        psi0: psi0_deg.to_radians(),
    };
    Model::new(restoring, damping, bias, f)
        .map(PyModel::from_model)
        .map_err(roll_err)
}

#[pymethods]
impl PyModel {
    #[new]
    #[pyo3(signature = (coeffs, zeta=0.05, forcing=0.0, omega=1.0, psi0_deg=0.0, bias=0.0, d2=0.0, d3=0.0))]
    #[allow(clippy::too_many_arguments)]
    fn py_new(
        coeffs: Vec<f64>,
        zeta: f64,
        forcing: f64,
        omega: f64,
        psi0_deg: f64,
        bias: f64,
        d2: f64,
        d3: f64,
    ) -> PyResult<Self> {
        let p = Polynomial::new(coeffs).map_err(roll_err)?;
        build(Restoring::Polynomial(p), zeta, forcing, omega, psi0_deg, bias, d2, d3)
    }

    /// The escape equation R(x) = x − x².
    #[staticmethod]
    #[pyo3(signature = (zeta=0.05, forcing=0.06, omega=0.85, psi0_deg=0.0, bias=0.0, d2=0.0, d3=0.0))]
    #[allow(clippy::too_many_arguments)]
    fn escape(zeta: f64, forcing: f64, omega: f64, psi0_deg: f64, bias: f64, d2: f64, d3: f64) -> PyResult<Self> {
        build(
            Restoring::Polynomial(Polynomial::escape()),
            zeta,
            forcing,
            omega,
            psi0_deg,
            bias,
            d2,
            d3,
        )
    }

    /// The symmetric cubic R(x) = x − x³.
    #[staticmethod]
    #[pyo3(signature = (zeta=0.05, forcing=0.0, omega=1.0, psi0_deg=0.0, bias=0.0, d2=0.0, d3=0.0))]
    #[allow(clippy::too_many_arguments)]
    fn cubic(zeta: f64, forcing: f64, omega: f64, psi0_deg: f64, bias: f64, d2: f64, d3: f64) -> PyResult<Self> {
        build(
            Restoring::Polynomial(Polynomial::symmetric_cubic()),
            zeta,
            forcing,
            omega,
            psi0_deg,
            bias,
            d2,
            d3,
        )
    }

    /// The seed's seventh-order family x + a1x³ − a2x⁵ + (−1−a1+a2)x⁷.
    #[staticmethod]
    #[pyo3(signature = (a1=1.5, a2=1.0, zeta=0.05, forcing=0.0, omega=1.0, psi0_deg=0.0, bias=0.0, d2=0.0, d3=0.0))]
    #[allow(clippy::too_many_arguments)]
    fn seventh_order(
        a1: f64,
        a2: f64,
        zeta: f64,
        forcing: f64,
        omega: f64,
        psi0_deg: f64,
        bias: f64,
        d2: f64,
        d3: f64,
    ) -> PyResult<Self> {
        if !a1.is_finite() || !a2.is_finite() {
            return Err(pyo3::exceptions::PyValueError::new_err("a1 and a2 must be finite"));
        }
        build(
            Restoring::Polynomial(Polynomial::seventh_order(a1, a2)),
            zeta,
            forcing,
            omega,
            psi0_deg,
            bias,
            d2,
            d3,
        )
    }

    /// A general polynomial R(x) = Σ coeffs[k]·x^k.
    #[staticmethod]
    #[pyo3(signature = (coeffs, zeta=0.05, forcing=0.0, omega=1.0, psi0_deg=0.0, bias=0.0, d2=0.0, d3=0.0))]
    #[allow(clippy::too_many_arguments)]
    fn polynomial(
        coeffs: Vec<f64>,
        zeta: f64,
        forcing: f64,
        omega: f64,
        psi0_deg: f64,
        bias: f64,
        d2: f64,
        d3: f64,
    ) -> PyResult<Self> {
        Self::py_new(coeffs, zeta, forcing, omega, psi0_deg, bias, d2, d3)
    }

    /// A tabulated GZ curve (heel in degrees, GZ in metres, GM in metres),
    /// scaled as R(x) = GZ(x·φ_v)/(GM·φ_v).
    #[staticmethod]
    #[pyo3(signature = (heel_deg, gz_m, gm, zeta=0.05, forcing=0.0, omega=1.0, psi0_deg=0.0, bias=0.0, d2=0.0, d3=0.0))]
    #[allow(clippy::too_many_arguments)]
    fn from_gz(
        heel_deg: Vec<f64>,
        gz_m: Vec<f64>,
        gm: f64,
        zeta: f64,
        forcing: f64,
        omega: f64,
        psi0_deg: f64,
        bias: f64,
        d2: f64,
        d3: f64,
    ) -> PyResult<Self> {
        let t = TabulatedGz::from_gz(&heel_deg, &gz_m, gm).map_err(roll_err)?;
        build(Restoring::Tabulated(t), zeta, forcing, omega, psi0_deg, bias, d2, d3)
    }

    /// Linear damping ratio ζ.
    #[getter]
    fn zeta(&self) -> f64 {
        0.5 * self.inner.damping.linear
    }

    /// Forcing amplitude F.
    #[getter]
    fn forcing(&self) -> f64 {
        self.inner.forcing.f
    }

    /// Frequency ratio Ω.
    #[getter]
    fn omega(&self) -> f64 {
        self.inner.forcing.omega
    }

    /// Forcing phase ψ0 in degrees.
    #[getter]
    fn psi0_deg(&self) -> f64 {
        self.inner.forcing.psi0.to_degrees()
    }

    /// Constant bias B.
    #[getter]
    fn bias(&self) -> f64 {
        self.inner.bias
    }

    /// Forcing period T = 2π/Ω.
    #[getter]
    fn period(&self) -> f64 {
        self.inner.forcing.period()
    }

    /// A copy with another forcing amplitude F.
    fn with_forcing(&self, forcing: f64) -> PyResult<Self> {
        let m = self.inner.with_forcing_amplitude(forcing);
        Model::new(m.restoring, m.damping, m.bias, m.forcing)
            .map(Self::from_model)
            .map_err(roll_err)
    }

    /// A copy with another frequency ratio Ω.
    fn with_omega(&self, omega: f64) -> PyResult<Self> {
        let m = self.inner.with_omega(omega);
        Model::new(m.restoring, m.damping, m.bias, m.forcing)
            .map(Self::from_model)
            .map_err(roll_err)
    }

    /// R(x).
    fn restoring(&self, x: f64) -> f64 {
        self.inner.restoring.eval(x)
    }

    /// The right-hand side (ẋ, ẍ) at time τ and state (x, ẋ).
    fn rhs(&self, tau: f64, x: f64, v: f64) -> (f64, f64) {
        let f = self.inner.rhs(tau, [x, v]);
        (f[0], f[1])
    }

    /// The unforced energy ẋ²/2 + V(x).
    fn energy(&self, x: f64, v: f64) -> f64 {
        self.inner.energy([x, v])
    }

    fn __repr__(&self) -> String {
        format!(
            "Model(zeta={}, forcing={}, omega={}, bias={})",
            self.zeta(),
            self.forcing(),
            self.omega(),
            self.bias()
        )
    }
}

/// Adds this area's classes and functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyModel>()?;
    Ok(())
}
