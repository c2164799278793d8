//! Python bindings: roll (the model, simulation, Poincaré maps, sweeps).

use crate::errors::{capsize_err, roll_err};
use capsize::spec::model::{ModelSpec, RestoringSpec};
use capsize::spec::run::{FloquetSpec, PoincareSpec, RunSpec, SimulateSpec, SweepSpec};
use capsize_roll::poincare::Outcome;
use capsize_roll::ship::ShipParticulars;
use capsize_roll::{Model, Restoring};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple, PyType};

/// The scaled roll model ẍ + 2ζẋ + d2|ẋ|ẋ + d3ẋ³ + R(x) = B + F cos(Ωτ + ψ0).
///
/// `Model(coeffs, zeta=0.05, forcing=0.0, omega=1.0, psi0_deg=0.0, bias=0.0,
/// d2=0.0, d3=0.0)` builds a polynomial restoring R(x) = Σ c_k x^k; the static
/// constructors build the named families. ψ0 is in degrees. Picklable
/// (bit for bit).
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

/// The model of a [`ModelSpec`].
fn build(spec: ModelSpec) -> PyResult<PyModel> {
    spec.build().map(PyModel::from_model).map_err(capsize_err)
}

/// The [`ModelSpec`] of Python's keywords, with `restoring`.
#[allow(clippy::too_many_arguments)]
fn spec(
    restoring: RestoringSpec,
    zeta: f64,
    forcing: f64,
    omega: f64,
    psi0_deg: f64,
    bias: f64,
    d2: f64,
    d3: f64,
) -> ModelSpec {
    ModelSpec {
        restoring,
        fit: None,
        zeta,
        d2,
        d3,
        bias,
        forcing,
        omega,
        psi0_deg,
    }
}

/// The [`RunSpec`] of Python's keywords.
fn run_spec(
    rtol: f64,
    atol: f64,
    rk4_steps: Option<usize>,
    capsize: bool,
    x_cap: Option<f64>,
) -> RunSpec {
    RunSpec {
        rtol,
        atol,
        rk4_steps,
        capsize,
        x_cap,
    }
}

fn points_array<'py>(py: Python<'py>, pts: &[[f64; 2]]) -> PyResult<Bound<'py, PyAny>> {
    let flat: Vec<f64> = pts.iter().flat_map(|p| [p[0], p[1]]).collect();
    let a = Array2::from_shape_vec((pts.len(), 2), flat)
        .map_err(|e| crate::errors::InputError::new_err(e.to_string()))?;
    Ok(a.into_pyarray(py).into_any())
}

#[pymethods]
impl PyModel {
    #[new]
    #[pyo3(signature = (coeffs, zeta=ModelSpec::default().zeta, forcing=capsize::spec::model::UNFORCED_FORCING, omega=capsize::spec::model::UNFORCED_OMEGA, psi0_deg=ModelSpec::default().psi0_deg, bias=ModelSpec::default().bias, d2=ModelSpec::default().d2, d3=ModelSpec::default().d3))]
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
        build(spec(
            RestoringSpec::Poly { coeffs },
            zeta,
            forcing,
            omega,
            psi0_deg,
            bias,
            d2,
            d3,
        ))
    }

    /// The escape equation R(x) = x − x².
    #[staticmethod]
    #[pyo3(signature = (zeta=ModelSpec::default().zeta, forcing=ModelSpec::default().forcing, omega=ModelSpec::default().omega, psi0_deg=ModelSpec::default().psi0_deg, bias=ModelSpec::default().bias, d2=ModelSpec::default().d2, d3=ModelSpec::default().d3))]
    #[allow(clippy::too_many_arguments)]
    fn escape(
        zeta: f64,
        forcing: f64,
        omega: f64,
        psi0_deg: f64,
        bias: f64,
        d2: f64,
        d3: f64,
    ) -> PyResult<Self> {
        build(spec(
            RestoringSpec::Escape,
            zeta,
            forcing,
            omega,
            psi0_deg,
            bias,
            d2,
            d3,
        ))
    }

    /// The symmetric cubic R(x) = x − x³.
    #[staticmethod]
    #[pyo3(signature = (zeta=ModelSpec::default().zeta, forcing=capsize::spec::model::UNFORCED_FORCING, omega=capsize::spec::model::UNFORCED_OMEGA, psi0_deg=ModelSpec::default().psi0_deg, bias=ModelSpec::default().bias, d2=ModelSpec::default().d2, d3=ModelSpec::default().d3))]
    #[allow(clippy::too_many_arguments)]
    fn cubic(
        zeta: f64,
        forcing: f64,
        omega: f64,
        psi0_deg: f64,
        bias: f64,
        d2: f64,
        d3: f64,
    ) -> PyResult<Self> {
        build(spec(
            RestoringSpec::Cubic,
            zeta,
            forcing,
            omega,
            psi0_deg,
            bias,
            d2,
            d3,
        ))
    }

    /// The seventh-order family of [SCT] x + a1x³ − a2x⁵ + (−1−a1+a2)x⁷.
    #[staticmethod]
    #[pyo3(signature = (a1=capsize::spec::model::DEFAULT_A1, a2=capsize::spec::model::DEFAULT_A2, zeta=ModelSpec::default().zeta, forcing=capsize::spec::model::UNFORCED_FORCING, omega=capsize::spec::model::UNFORCED_OMEGA, psi0_deg=ModelSpec::default().psi0_deg, bias=ModelSpec::default().bias, d2=ModelSpec::default().d2, d3=ModelSpec::default().d3))]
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
        build(spec(
            RestoringSpec::Seventh { a1, a2 },
            zeta,
            forcing,
            omega,
            psi0_deg,
            bias,
            d2,
            d3,
        ))
    }

    /// A general polynomial R(x) = Σ coeffs[k]·x^k.
    #[staticmethod]
    #[pyo3(signature = (coeffs, zeta=ModelSpec::default().zeta, forcing=capsize::spec::model::UNFORCED_FORCING, omega=capsize::spec::model::UNFORCED_OMEGA, psi0_deg=ModelSpec::default().psi0_deg, bias=ModelSpec::default().bias, d2=ModelSpec::default().d2, d3=ModelSpec::default().d3))]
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
    /// interpolated by the C2 cubic spline and scaled as
    /// R(x) = GZ(x·φ_v)/(GM·φ_v).
    #[staticmethod]
    #[pyo3(signature = (heel_deg, gz_m, gm, zeta=ModelSpec::default().zeta, forcing=capsize::spec::model::UNFORCED_FORCING, omega=capsize::spec::model::UNFORCED_OMEGA, psi0_deg=ModelSpec::default().psi0_deg, bias=ModelSpec::default().bias, d2=ModelSpec::default().d2, d3=ModelSpec::default().d3))]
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
        build(spec(
            RestoringSpec::Gz {
                file: None,
                heel_deg,
                gz_m,
                gm_m: gm,
            },
            zeta,
            forcing,
            omega,
            psi0_deg,
            bias,
            d2,
            d3,
        ))
    }

    /// The roll model of a hull at a loading: its GZ curve every degree over
    /// 0–180° from the equilibrium trim, held (`axis="fixed"`) or free about
    /// `"x"`, `"y"` or `"z"`, scaled by GM_T there. The loading must float
    /// upright and stable, and the hull be symmetric about its centreplane.
    #[staticmethod]
    #[pyo3(signature = (hull, *, kg, volume=None, displacement=None, lcg=capsize::ShipLoading::DEFAULT_LCG_M, axis="fixed", rho=capsize::spec::HullSpec::default().rho, zeta=ModelSpec::default().zeta, forcing=capsize::spec::model::UNFORCED_FORCING, omega=capsize::spec::model::UNFORCED_OMEGA, psi0_deg=ModelSpec::default().psi0_deg, bias=ModelSpec::default().bias, d2=ModelSpec::default().d2, d3=ModelSpec::default().d3))]
    #[allow(clippy::too_many_arguments)]
    fn from_hull(
        py: Python<'_>,
        hull: PyRef<'_, crate::hydro::PyHull>,
        kg: f64,
        volume: Option<f64>,
        displacement: Option<f64>,
        lcg: f64,
        axis: &str,
        rho: f64,
        zeta: f64,
        forcing: f64,
        omega: f64,
        psi0_deg: f64,
        bias: f64,
        d2: f64,
        d3: f64,
    ) -> PyResult<Self> {
        // The restoring term of `RestoringSpec::Hull`, on this hull.
        let r = hull.ship_restoring(py, kg, volume, displacement, lcg, axis, rho)?;
        spec(
            RestoringSpec::Escape,
            zeta,
            forcing,
            omega,
            psi0_deg,
            bias,
            d2,
            d3,
        )
        .build_with(Restoring::Tabulated(r.curve))
        .map(Self::from_model)
        .map_err(capsize_err)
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

    /// Integrates from y0 = (x0, ẋ0) at τ0 for `periods` forcing periods
    /// (or to `tau_end`). Returns a dict: `tau`, `x`, `xdot` (numpy), `events`
    /// (list of dicts: `kind`, `tau`, `x`, `xdot`), `stop` ("end_time" or
    /// the terminal event's name, "capsize"), `tau_final`, `y_final`,
    /// `steps`, `rejected`, `evaluations`. Sampling: `samples_per_period`
    /// interpolated samples per period (0: every step), or
    /// `stroboscopic=True` for the exact times τ0 + kT. Capsize (terminal)
    /// at the hilltops or |x| ≥ `x_cap`. The defaults are
    /// `capsize::spec::SimulateSpec`'s.
    #[pyo3(signature = (y0=SimulateSpec::default().y0.into(), tau0=SimulateSpec::default().tau0,
        periods=SimulateSpec::default().periods, tau_end=None,
        samples_per_period=SimulateSpec::default().samples_per_period,
        stroboscopic=SimulateSpec::default().stroboscopic, rtol=RunSpec::default().rtol,
        atol=RunSpec::default().atol, rk4_steps=None, capsize=RunSpec::default().capsize, x_cap=None,
        zero_crossings=SimulateSpec::default().zero_crossings, thresholds=Vec::new()))]
    #[allow(clippy::too_many_arguments)]
    fn simulate<'py>(
        &self,
        py: Python<'py>,
        y0: (f64, f64),
        tau0: f64,
        periods: f64,
        tau_end: Option<f64>,
        samples_per_period: usize,
        stroboscopic: bool,
        rtol: f64,
        atol: f64,
        rk4_steps: Option<usize>,
        capsize: bool,
        x_cap: Option<f64>,
        zero_crossings: bool,
        thresholds: Vec<f64>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let spec = SimulateSpec {
            run: run_spec(rtol, atol, rk4_steps, capsize, x_cap),
            y0: y0.into(),
            tau0,
            periods,
            tau_end,
            samples_per_period,
            stroboscopic,
            zero_crossings,
            thresholds,
        };
        let m = &self.inner;
        let run = py.detach(|| spec.run(m)).map_err(capsize_err)?;
        let sol = &run.solution;
        let d = PyDict::new(py);
        d.set_item("tau", PyArray1::from_vec(py, sol.t.clone()))?;
        d.set_item(
            "x",
            PyArray1::from_vec(py, sol.y.iter().map(|y| y[0]).collect()),
        )?;
        d.set_item(
            "xdot",
            PyArray1::from_vec(py, sol.y.iter().map(|y| y[1]).collect()),
        )?;
        let ev = pyo3::types::PyList::empty(py);
        for e in &sol.events {
            let ed = PyDict::new(py);
            ed.set_item("kind", &run.event_names[e.index])?;
            ed.set_item("tau", e.t)?;
            ed.set_item("x", e.y[0])?;
            ed.set_item("xdot", e.y[1])?;
            ev.append(ed)?;
        }
        d.set_item("events", ev)?;
        d.set_item("stop", run.stop_name())?;
        d.set_item("tau_final", sol.t_final)?;
        d.set_item("y_final", (sol.y_final[0], sol.y_final[1]))?;
        d.set_item("steps", sol.stats.accepted)?;
        d.set_item("rejected", sol.stats.rejected)?;
        d.set_item("evaluations", sol.stats.evaluations)?;
        Ok(d)
    }

    /// Iterates the stroboscopic map from y0 at phase τ0. Returns a dict:
    /// `points` (n×2 numpy, p_0 = y0 first), `outcome` ("periodic",
    /// "escaped", "not_converged"), `period`, `transient`, and for a refined
    /// periodic orbit `orbit_points` (period×2), `multipliers` (complex),
    /// `monodromy` (2×2), `stable`; for escape `escape_iteration`,
    /// `escape_tau`. `stop=False` iterates all `iterations`, looking for no
    /// period. The defaults are `capsize::spec::PoincareSpec`'s.
    #[pyo3(signature = (y0=PoincareSpec::default().y0.into(), tau0=PoincareSpec::default().tau0,
        iterations=PoincareSpec::default().iterations, max_period=PoincareSpec::default().max_period,
        convergence=PoincareSpec::default().convergence, refine=PoincareSpec::default().refine,
        rtol=RunSpec::default().rtol, atol=RunSpec::default().atol, capsize=RunSpec::default().capsize,
        x_cap=None, rk4_steps=None, stop=PoincareSpec::default().stop))]
    #[allow(clippy::too_many_arguments)]
    fn poincare<'py>(
        &self,
        py: Python<'py>,
        y0: (f64, f64),
        tau0: f64,
        iterations: usize,
        max_period: usize,
        convergence: f64,
        refine: bool,
        rtol: f64,
        atol: f64,
        capsize: bool,
        x_cap: Option<f64>,
        rk4_steps: Option<usize>,
        stop: bool,
    ) -> PyResult<Bound<'py, PyDict>> {
        let spec = PoincareSpec {
            run: run_spec(rtol, atol, rk4_steps, capsize, x_cap),
            y0: y0.into(),
            tau0,
            iterations,
            max_period,
            convergence,
            refine,
            stop,
        };
        let m = &self.inner;
        let r = py.detach(|| spec.run(m)).map_err(capsize_err)?;
        let d = PyDict::new(py);
        d.set_item("points", points_array(py, &r.points)?)?;
        d.set_item("forcing_period", r.period_t)?;
        match &r.outcome {
            Outcome::Periodic {
                period,
                transient,
                orbit,
            } => {
                d.set_item("outcome", "periodic")?;
                d.set_item("period", *period)?;
                d.set_item("transient", *transient)?;
                if let Some(o) = orbit {
                    d.set_item("orbit_points", points_array(py, &o.points)?)?;
                    d.set_item("multipliers", o.multipliers.to_vec())?;
                    d.set_item("monodromy", points_array(py, &o.monodromy)?)?;
                    d.set_item("stable", o.is_stable())?;
                }
            }
            Outcome::Escaped { iteration, tau } => {
                d.set_item("outcome", "escaped")?;
                d.set_item("escape_iteration", *iteration)?;
                d.set_item("escape_tau", *tau)?;
            }
            Outcome::NotConverged => d.set_item("outcome", "not_converged")?,
        }
        Ok(d)
    }

    /// The Floquet multipliers (complex) and monodromy matrix of the orbit
    /// through y0 at phase τ0 over n forcing periods (y0 not refined). The
    /// defaults are `capsize::spec::FloquetSpec`'s.
    #[pyo3(signature = (y0, tau0=FloquetSpec::default().tau0, n=FloquetSpec::default().n,
        rtol=FloquetSpec::default().rtol, atol=FloquetSpec::default().atol))]
    fn floquet<'py>(
        &self,
        py: Python<'py>,
        y0: (f64, f64),
        tau0: f64,
        n: usize,
        rtol: f64,
        atol: f64,
    ) -> PyResult<(Vec<capsize_roll::floquet::Complex>, Bound<'py, PyAny>)> {
        let spec = FloquetSpec {
            y0: y0.into(),
            tau0,
            n,
            rtol,
            atol,
        };
        let m = &self.inner;
        let (mu, mono) = py.detach(|| spec.run(m)).map_err(capsize_err)?;
        Ok((mu.to_vec(), points_array(py, &mono)?))
    }

    /// Sweeps `parameter` ("forcing" or "omega") over `values`, up, down or
    /// "both" (independently, in parallel), reusing the last state. Returns a
    /// dict of per-value numpy arrays `value`, `up`, `escaped`, `period`
    /// (0 = none found), `amplitude`, `x_max`, `x_min`, a list `points` of
    /// (k×2) section points, and the flattened `section_value`, `section_x`,
    /// `section_xdot` for drawing the bifurcation diagram. The defaults are
    /// `capsize::spec::SweepSpec`'s.
    #[pyo3(signature = (values, parameter=SweepSpec::default().parameter.to_string(),
        direction=SweepSpec::default().direction.to_string(), y0=SweepSpec::default().y0.into(),
        transient=SweepSpec::default().transient, record=SweepSpec::default().record,
        max_period=SweepSpec::default().max_period, convergence=SweepSpec::default().convergence,
        rtol=RunSpec::default().rtol, atol=RunSpec::default().atol, capsize=RunSpec::default().capsize,
        x_cap=None, rk4_steps=None))]
    #[allow(clippy::too_many_arguments)]
    fn sweep<'py>(
        &self,
        py: Python<'py>,
        values: Vec<f64>,
        parameter: String,
        direction: String,
        y0: (f64, f64),
        transient: usize,
        record: usize,
        max_period: usize,
        convergence: f64,
        rtol: f64,
        atol: f64,
        capsize: bool,
        x_cap: Option<f64>,
        rk4_steps: Option<usize>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let spec = SweepSpec {
            run: run_spec(rtol, atol, rk4_steps, capsize, x_cap),
            y0: y0.into(),
            parameter: parameter.parse().map_err(capsize_err)?,
            values,
            direction: direction.parse().map_err(capsize_err)?,
            transient,
            record,
            max_period,
            convergence,
        };
        let m = &self.inner;
        let r = py.detach(|| spec.run(m)).map_err(capsize_err)?;
        let d = PyDict::new(py);
        let col = |f: &dyn Fn(&capsize_roll::sweep::SweepPoint) -> f64| {
            r.points.iter().map(f).collect::<Vec<f64>>()
        };
        d.set_item("value", PyArray1::from_vec(py, col(&|p| p.value)))?;
        d.set_item(
            "up",
            PyArray1::from_vec(py, r.points.iter().map(|p| p.up).collect::<Vec<bool>>()),
        )?;
        d.set_item(
            "escaped",
            PyArray1::from_vec(
                py,
                r.points.iter().map(|p| p.escaped).collect::<Vec<bool>>(),
            ),
        )?;
        d.set_item(
            "period",
            PyArray1::from_vec(
                py,
                r.points
                    .iter()
                    .map(|p| p.period.unwrap_or(0) as i64)
                    .collect::<Vec<i64>>(),
            ),
        )?;
        d.set_item("amplitude", PyArray1::from_vec(py, col(&|p| p.amplitude)))?;
        d.set_item("x_max", PyArray1::from_vec(py, col(&|p| p.x_max)))?;
        d.set_item("x_min", PyArray1::from_vec(py, col(&|p| p.x_min)))?;
        let pts = pyo3::types::PyList::empty(py);
        let (mut sv, mut sx, mut sxd) = (Vec::new(), Vec::new(), Vec::new());
        for p in &r.points {
            pts.append(points_array(py, &p.points)?)?;
            for y in &p.points {
                sv.push(p.value);
                sx.push(y[0]);
                sxd.push(y[1]);
            }
        }
        d.set_item("points", pts)?;
        d.set_item("section_value", PyArray1::from_vec(py, sv))?;
        d.set_item("section_x", PyArray1::from_vec(py, sx))?;
        d.set_item("section_xdot", PyArray1::from_vec(py, sxd))?;
        Ok(d)
    }

    /// Rebuilds a pickled model (the state of `__reduce__`).
    #[classmethod]
    fn _from_state(_cls: &Bound<'_, PyType>, state: &[u8]) -> PyResult<Self> {
        let m: Model = crate::convert::from_state(state)?;
        Model::new(m.restoring, m.damping, m.bias, m.forcing)
            .map(Self::from_model)
            .map_err(roll_err)
    }

    /// Pickles the model through its serde state, bit for bit.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        crate::convert::reduce(slf.as_any(), &slf.get().inner)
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

/// Scales ship particulars to the roll model (SI units; φ_v in degrees).
///
/// Returns a dict with `omega0` (rad/s, √(W·GM/I)), `natural_period` (s),
/// `two_zeta` (b/√(W·GM·I)), `zeta`, and, when `wave_slope` (A·k, rad) and
/// `omega_wave` (rad/s) are given, `omega` (Ω = ω/ω0) and `forcing`
/// (F = A·k·Ω²/φ_v).
#[pyfunction]
#[pyo3(signature = (weight, gm, inertia, damping, phi_v_deg, wave_slope=None, omega_wave=None))]
#[allow(clippy::too_many_arguments)]
fn ship_scaling<'py>(
    py: Python<'py>,
    weight: f64,
    gm: f64,
    inertia: f64,
    damping: f64,
    phi_v_deg: f64,
    wave_slope: Option<f64>,
    omega_wave: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let s = ShipParticulars::new(weight, gm, inertia, damping, phi_v_deg.to_radians())
        .map_err(roll_err)?;
    let d = PyDict::new(py);
    d.set_item("omega0", s.omega0())?;
    d.set_item("natural_period", s.natural_period())?;
    d.set_item("two_zeta", s.two_zeta())?;
    d.set_item("zeta", s.zeta())?;
    if let (Some(a), Some(w)) = (wave_slope, omega_wave) {
        let (omega, forcing) = s.scaled_wave(a, w).map_err(roll_err)?;
        d.set_item("omega", omega)?;
        d.set_item("forcing", forcing)?;
    }
    Ok(d)
}

/// Adds this area's classes and functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyModel>()?;
    m.add_function(wrap_pyfunction!(ship_scaling, m)?)?;
    Ok(())
}
