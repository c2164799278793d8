//! Python bindings: capsize thresholds — Melnikov, harmonic balance, the
//! steady-state wedge (fold and flip/symmetry-breaking loci). Each function
//! spells a request of [`capsize::spec::loci`] (its keywords' defaults are
//! the spec's `Default`) and calls its `run()`.

use crate::convert::to_py;
use crate::errors::capsize_err;
use crate::roll::PyModel;
use capsize::spec::{HbSpec, MelnikovSpec, OneHarmonicSpec, TwoParameterSpec, WedgeSpec};
use capsize_roll::ship::wave_slope;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

fn arr<'py>(py: Python<'py>, v: Vec<f64>) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_vec(py, v)
}

/// The Melnikov curve F_M(Ω), Ak_min(Ω) = F_M·φ_v/Ω² at the given Ω.
#[pyfunction]
#[pyo3(signature = (model, omegas, phi_v_deg=None))]
fn melnikov<'py>(
    py: Python<'py>,
    model: &PyModel,
    omegas: Vec<f64>,
    phi_v_deg: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let spec = MelnikovSpec {
        omegas: Some(omegas),
        phi_v_deg,
        ..MelnikovSpec::default()
    };
    let m = model.model();
    let (mel, curve, _) = py.detach(|| spec.curve(m)).map_err(capsize_err)?;
    let d = PyDict::new(py);
    d.set_item("omega", arr(py, curve.iter().map(|p| p.omega).collect()))?;
    d.set_item("F", arr(py, curve.iter().map(|p| p.f).collect()))?;
    d.set_item("Ak", arr(py, curve.iter().map(|p| p.ak).collect()))?;
    d.set_item("separatrix", to_py(py, &mel.separatrix.kind)?)?;
    d.set_item("integral_h2_sq", mel.i2)?;
    d.set_item("integral_abs_h2_cubed", mel.i3)?;
    d.set_item("integral_h2_fourth", mel.i4)?;
    Ok(d)
}

/// Melnikov criteria on [Ω1, Ω2]: the minima of F_M and Ak_min (criterion
/// 1) and the area S = ∫Ak_min dΩ (criterion 2).
#[pyfunction]
#[pyo3(signature = (model, omega1, omega2, phi_v_deg=None))]
fn melnikov_criteria<'py>(
    py: Python<'py>,
    model: &PyModel,
    omega1: f64,
    omega2: f64,
    phi_v_deg: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let spec = MelnikovSpec {
        omega_min: omega1,
        omega_max: omega2,
        phi_v_deg,
        ..MelnikovSpec::default()
    };
    let m = model.model();
    let (c1, _, s) = py.detach(|| spec.criteria(m)).map_err(capsize_err)?;
    let d = PyDict::new(py);
    d.set_item("omega_f", c1.omega_f)?;
    d.set_item("f_min", c1.f_min)?;
    d.set_item("omega_ak", c1.omega_ak)?;
    d.set_item("ak_min", c1.ak_min)?;
    d.set_item("area_S", s)?;
    Ok(d)
}

/// The N-harmonic response curve at the model's F, continued in Ω.
#[pyfunction]
#[pyo3(signature = (
    model,
    harmonics = HbSpec::default().harmonics,
    omega_min = HbSpec::default().omega_min,
    omega_max = HbSpec::default().omega_max,
    max_amplitude = HbSpec::default().max_amplitude,
))]
fn hb_response<'py>(
    py: Python<'py>,
    model: &PyModel,
    harmonics: usize,
    omega_min: f64,
    omega_max: f64,
    max_amplitude: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let spec = HbSpec {
        harmonics,
        omega_min,
        omega_max,
        max_amplitude,
    };
    let m = model.model();
    let rc = py.detach(|| spec.run(m)).map_err(capsize_err)?;
    let d = PyDict::new(py);
    d.set_item(
        "omega",
        arr(py, rc.points.iter().map(|p| p.omega).collect()),
    )?;
    d.set_item(
        "amplitude",
        arr(py, rc.points.iter().map(|p| p.amplitude).collect()),
    )?;
    d.set_item(
        "half_range",
        arr(py, rc.points.iter().map(|p| p.half_range).collect()),
    )?;
    d.set_item("mean", arr(py, rc.points.iter().map(|p| p.mean).collect()))?;
    d.set_item(
        "stable",
        rc.points.iter().map(|p| p.stable).collect::<Vec<bool>>(),
    )?;
    let events: Vec<(String, f64, f64)> = rc
        .events
        .iter()
        .map(|e| (format!("{:?}", e.kind).to_lowercase(), e.omega, e.amplitude))
        .collect();
    d.set_item("events", events)?;
    Ok(d)
}

/// The steady-state wedge by `method` ("hb", "hb-N" or "shooting") along Ω.
#[pyfunction]
#[pyo3(signature = (
    model,
    omegas,
    method = capsize::spec::loci::DEFAULT_WEDGE_METHOD,
    f_max = WedgeSpec::default().f_max,
    max_amplitude = WedgeSpec::default().max_amplitude,
    phi_v_deg = None,
))]
fn loci<'py>(
    py: Python<'py>,
    model: &PyModel,
    omegas: Vec<f64>,
    method: &str,
    f_max: f64,
    max_amplitude: f64,
    phi_v_deg: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let spec = WedgeSpec {
        method: method.to_string(),
        f_max,
        max_amplitude,
        phi_v_deg,
    };
    let m = model.model();
    let r = py.detach(|| spec.run(m, &omegas)).map_err(capsize_err)?;
    let (wg, low, pv) = (r.wedge, r.lowest, r.phi_v);
    let nan = f64::NAN;
    let d = PyDict::new(py);
    d.set_item(
        "omega",
        arr(py, wg.points.iter().map(|p| p.omega).collect()),
    )?;
    d.set_item(
        "F_fold",
        arr(
            py,
            wg.points.iter().map(|p| p.f_fold.unwrap_or(nan)).collect(),
        ),
    )?;
    d.set_item(
        "F_instability",
        arr(
            py,
            wg.points
                .iter()
                .map(|p| p.f_instability.unwrap_or(nan))
                .collect(),
        ),
    )?;
    d.set_item(
        "F",
        arr(py, wg.points.iter().map(|p| p.f.unwrap_or(nan)).collect()),
    )?;
    d.set_item(
        "Ak",
        arr(
            py,
            wg.points
                .iter()
                .map(|p| p.f.map_or(nan, |f| wave_slope(f, p.omega, pv)))
                .collect(),
        ),
    )?;
    d.set_item(
        "instability",
        format!("{:?}", wg.instability).to_lowercase(),
    )?;
    match low {
        Some(l) => {
            let ld = PyDict::new(py);
            ld.set_item("omega_f", l.omega_f)?;
            ld.set_item("f0", l.f0)?;
            ld.set_item("omega_ak", l.omega_ak)?;
            ld.set_item("ak0", l.ak0)?;
            d.set_item("lowest", ld)?;
        }
        None => d.set_item("lowest", py.None())?,
    }
    Ok(d)
}

/// The fold and flip/pitchfork loci continued in two parameters (Ω, F) by
/// the extended system, seeded by the one-parameter events at `seeds`, and
/// the wedge's lowest point on them.
#[pyfunction]
#[pyo3(signature = (
    model,
    seeds,
    method = capsize::spec::loci::DEFAULT_WEDGE_METHOD,
    omega_min = TwoParameterSpec::default().omega_min,
    omega_max = TwoParameterSpec::default().omega_max,
    f_max = WedgeSpec::default().f_max,
    max_amplitude = WedgeSpec::default().max_amplitude,
    h_max = TwoParameterSpec::default().h_max,
    phi_v_deg = None,
))]
#[allow(clippy::too_many_arguments)]
fn loci_two_parameter<'py>(
    py: Python<'py>,
    model: &PyModel,
    seeds: Vec<f64>,
    method: &str,
    omega_min: f64,
    omega_max: f64,
    f_max: f64,
    max_amplitude: f64,
    h_max: f64,
    phi_v_deg: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let spec = TwoParameterSpec {
        wedge: WedgeSpec {
            method: method.to_string(),
            f_max,
            max_amplitude,
            phi_v_deg,
        },
        omega_min,
        omega_max,
        h_max,
    };
    let m = model.model();
    let r = py.detach(|| spec.run(m, &seeds)).map_err(capsize_err)?;
    let (l2, pv) = (r.loci, r.phi_v);
    let d = PyDict::new(py);
    let mut curves = Vec::new();
    for l in &l2.loci {
        let c = PyDict::new(py);
        c.set_item("kind", l.kind.to_string())?;
        c.set_item("omega", arr(py, l.omega.clone()))?;
        c.set_item("F", arr(py, l.f.clone()))?;
        c.set_item("amplitude", arr(py, l.amplitude.clone()))?;
        curves.push(c);
    }
    d.set_item("loci", curves)?;
    match l2.corner {
        Some(c) => {
            let cd = PyDict::new(py);
            cd.set_item("omega", c.omega)?;
            cd.set_item("F", c.f)?;
            cd.set_item("Ak", wave_slope(c.f, c.omega, pv))?;
            cd.set_item("amplitude", c.amplitude)?;
            d.set_item("lowest", cd)?;
        }
        None => d.set_item("lowest", py.None())?,
    }
    Ok(d)
}

/// The paper's one-harmonic loci x = x0 cos(Ωτ − θ) for a symmetric
/// polynomial model, parametrised by x0 ∈ (0, x0_max]: the two fold branches
/// and the symmetry-breaking locus, each as (x0, Omega, F) arrays.
#[pyfunction]
#[pyo3(signature = (
    model,
    x0_max = OneHarmonicSpec::default().x0_max,
    n = OneHarmonicSpec::default().n,
    omega_lo = OneHarmonicSpec::default().omega_lo,
    omega_hi = OneHarmonicSpec::default().omega_hi,
))]
fn one_harmonic_loci<'py>(
    py: Python<'py>,
    model: &PyModel,
    x0_max: f64,
    n: usize,
    omega_lo: f64,
    omega_hi: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let spec = OneHarmonicSpec {
        x0_max,
        n,
        omega_lo,
        omega_hi,
    };
    let m = model.model();
    let r = py.detach(|| spec.run(m)).map_err(capsize_err)?;
    let d = PyDict::new(py);
    let put = |name: &str, pts: &[capsize_roll::one_harmonic::LocusPoint]| -> PyResult<()> {
        let t = PyDict::new(py);
        t.set_item("x0", arr(py, pts.iter().map(|p| p.x0).collect()))?;
        t.set_item("omega", arr(py, pts.iter().map(|p| p.omega).collect()))?;
        t.set_item("F", arr(py, pts.iter().map(|p| p.f).collect()))?;
        d.set_item(name, t)
    };
    put("fold_low", &r.fold_low)?;
    put("fold_high", &r.fold_high)?;
    put("symmetry_breaking", &r.symmetry_breaking)?;
    d.set_item("M_coefficients", arr(py, r.m_coefficients))?;
    Ok(d)
}

/// Adds this area's classes and functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(melnikov, m)?)?;
    m.add_function(wrap_pyfunction!(melnikov_criteria, m)?)?;
    m.add_function(wrap_pyfunction!(hb_response, m)?)?;
    m.add_function(wrap_pyfunction!(loci, m)?)?;
    m.add_function(wrap_pyfunction!(loci_two_parameter, m)?)?;
    m.add_function(wrap_pyfunction!(one_harmonic_loci, m)?)?;
    Ok(())
}
