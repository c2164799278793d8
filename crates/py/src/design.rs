//! Python bindings: designing against capsize (`capsize::design`): the
//! admissible seventh-order curves R(x) = x + a1·x³ − a2·x⁵ + (−1 − a1 + a2)·x⁷,
//! the four criteria of [SCT] at one design and over a map of (a1, a2), and
//! the units and resumable store of a distributed map
//! (`capsize.distributed.design_map`).
//!
//! A distributed map is cut into *rows*: under constraint (c) (free) a row
//! is one a2 of the map with all its a1; under (a) (fixed energy) the map is
//! one point per a1 and each point is a row. A unit scores a list of rows by
//! [`DesignMap::score`], the route of the in-process [`design_map`], so the
//! numbers are the same bits whatever the split. The store is a JSON-lines
//! file ([`SweepStore`]): a header of the map's configuration (the options
//! without `max_iters`, which only the optimiser reads) and one line per
//! finished row.

use crate::convert::to_py;
use crate::errors::capsize_err;
use crate::sweep_units::on_pool;
use capsize::design::DesignSpec;
use capsize::design::{
    Constraint, DesignMap, DesignMapOptions, DesignOptions, DesignScores, admissible as adm,
};
use capsize_roll::sweep_store::SweepStore;
use numpy::PyArray1;
use numpy::prelude::*;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::collections::{BTreeSet, HashSet};
use std::path::PathBuf;

/// The keywords of a design map, each None for the default of
/// [`DesignOptions`]; `energy` None is constraint (c), a value constraint
/// (a); `integrity` a GIM threshold adds the fifth criterion; `omega_band`
/// "given" or "breaking" sets criterion 2's [Ω1, Ω2].
const MAP_KEYS: &[&str] = &[
    "zeta",
    "phi_v_deg",
    "omega_min",
    "omega_max",
    "omega_points",
    "method",
    "one_harmonic",
    "f_max",
    "a1_range",
    "a2_range",
    "grid",
    "energy",
    "integrity",
    "omega_band",
];

/// The design run's keywords beyond the map's: `imo_gm_m` (constraint (b))
/// and `max_iters` (each Nelder–Mead run).
const RUN_KEYS: &[&str] = &["imo_gm_m", "max_iters"];

/// The design request of the Python keywords `kw`, which may only be
/// among `allowed` (else TypeError, as for any unknown keyword); every key
/// not given keeps [`DesignSpec`]'s default.
fn design_spec(kw: Option<&Bound<'_, PyDict>>, allowed: &[&[&str]]) -> PyResult<DesignSpec> {
    if let Some(kw) = kw {
        for k in kw.keys() {
            let k: String = k.extract()?;
            if !allowed.iter().any(|set| set.contains(&k.as_str())) {
                return Err(pyo3::exceptions::PyTypeError::new_err(format!(
                    "unexpected keyword argument {k:?}"
                )));
            }
        }
    }
    fn get<'py, T: pyo3::conversion::FromPyObjectOwned<'py>>(
        kw: Option<&Bound<'py, PyDict>>,
        key: &str,
    ) -> PyResult<Option<T>> {
        match kw.map(|d| d.get_item(key)).transpose()?.flatten() {
            Some(v) if !v.is_none() => Ok(Some(v.extract::<T>().map_err(Into::into)?)),
            _ => Ok(None),
        }
    }
    /// An integer option: an int, a numpy integer or a whole float (5.0).
    fn count(kw: Option<&Bound<'_, PyDict>>, key: &str) -> PyResult<Option<usize>> {
        match kw.map(|d| d.get_item(key)).transpose()?.flatten() {
            Some(v) if !v.is_none() => v
                .extract::<crate::convert::Count>()
                .map(|c| Some(c.0))
                .map_err(|e| {
                    pyo3::exceptions::PyTypeError::new_err(format!("{key}: {}", e.value(v.py())))
                }),
            _ => Ok(None),
        }
    }
    let d = DesignSpec::default();
    let m = d.map.clone();
    Ok(DesignSpec {
        map: DesignMapOptions {
            zeta: get(kw, "zeta")?.unwrap_or(m.zeta),
            phi_v_deg: get(kw, "phi_v_deg")?.unwrap_or(m.phi_v_deg),
            omega_min: get(kw, "omega_min")?.unwrap_or(m.omega_min),
            omega_max: get(kw, "omega_max")?.unwrap_or(m.omega_max),
            omega_points: count(kw, "omega_points")?.unwrap_or(m.omega_points),
            method: get(kw, "method")?.unwrap_or(m.method),
            one_harmonic: get(kw, "one_harmonic")?.unwrap_or(m.one_harmonic),
            f_max: get(kw, "f_max")?.unwrap_or(m.f_max),
            a1_range: get(kw, "a1_range")?.unwrap_or(m.a1_range),
            a2_range: get(kw, "a2_range")?.unwrap_or(m.a2_range),
            grid: count(kw, "grid")?.unwrap_or(m.grid),
            max_iters: count(kw, "max_iters")?.map_or(m.max_iters, |n| n as u64),
            omega_band: match get::<String>(kw, "omega_band")? {
                Some(b) => b.parse().map_err(capsize_err)?,
                None => m.omega_band,
            },
        },
        energy: get(kw, "energy")?,
        imo_gm_m: get(kw, "imo_gm_m")?,
        integrity: get(kw, "integrity")?,
        ..d
    })
}

/// The checked options of a design map from the Python keywords
/// ([`design_spec`], [`DesignSpec::options`]).
fn design_options(kw: Option<&Bound<'_, PyDict>>, allowed: &[&[&str]]) -> PyResult<DesignOptions> {
    design_spec(kw, allowed)?.options().map_err(capsize_err)
}

/// The configuration a map's store is keyed by: its kind and its options
/// without `max_iters` (the optimiser's, not the map's).
fn map_config(o: &DesignOptions) -> PyResult<Value> {
    let mut v = serde_json::to_value(o).map_err(json_err)?;
    if let Value::Object(m) = &mut v {
        m.remove("max_iters");
        // The default band leaves the keys of stores made before it unchanged.
        if o.map.omega_band == capsize::design::band::OmegaBand::Given {
            m.remove("omega_band");
        }
    }
    Ok(serde_json::json!({ "kind": "design_map", "options": v }))
}

/// The options of a map's spec ([`map_config`]'s JSON), checked.
fn parse_spec(spec: &str) -> PyResult<DesignOptions> {
    #[derive(Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Spec {
        kind: String,
        options: DesignOptions,
    }
    let s: Spec = serde_json::from_str(spec)
        .map_err(|e| crate::errors::InputError::new_err(format!("invalid design map spec: {e}")))?;
    if s.kind != "design_map" {
        return Err(crate::errors::InputError::new_err(format!(
            "invalid design map spec: kind {:?}, expected \"design_map\"",
            s.kind
        )));
    }
    s.options.check().map_err(capsize_err)?;
    Ok(s.options)
}

fn json_err(e: serde_json::Error) -> PyErr {
    crate::errors::InputError::new_err(e.to_string())
}

/// The map's rows: (number of rows, designs per row).
fn rows(map: &DesignMap) -> (usize, usize) {
    match map.options.constraint {
        Constraint::Free | Constraint::ImoAreas { .. } => (map.a2s.len(), map.a1s.len()),
        Constraint::FixedEnergy { .. } => (map.points.len(), 1),
    }
}

/// One finished row of a map: a store line.
#[derive(Serialize, Deserialize)]
struct DesignRow {
    row: usize,
    scores: Vec<Option<DesignScores>>,
}

/// The map as Python sees it: a dict of numpy arrays (see the stubs).
fn map_dict<'py>(py: Python<'py>, map: &DesignMap) -> PyResult<Bound<'py, PyDict>> {
    let shape: Vec<usize> = match map.options.constraint {
        Constraint::Free | Constraint::ImoAreas { .. } => vec![map.a2s.len(), map.a1s.len()],
        Constraint::FixedEnergy { .. } => vec![map.points.len()],
    };
    let d = PyDict::new(py);
    d.set_item("a1", PyArray1::from_slice(py, &map.a1s))?;
    d.set_item("a2", PyArray1::from_slice(py, &map.a2s))?;
    d.set_item("constraint", &map.constraint)?;
    d.set_item("options", to_py(py, &map_config(&map.options)?["options"])?)?;
    let adm: Vec<bool> = map
        .points
        .iter()
        .map(|&(a1, a2)| adm(a1, a2).is_ok())
        .collect();
    d.set_item(
        "admissible",
        PyArray1::from_vec(py, adm).reshape(shape.clone())?,
    )?;
    let scored: Vec<bool> = map.scores.iter().map(Option::is_some).collect();
    d.set_item(
        "scored",
        PyArray1::from_vec(py, scored).reshape(shape.clone())?,
    )?;
    type Field = fn(&DesignScores) -> Option<f64>;
    let fields: [(&str, Field); 11] = [
        ("energy", |s| Some(s.energy)),
        ("melnikov_ak_min", |s| Some(s.melnikov_ak_min)),
        ("melnikov_omega", |s| Some(s.melnikov_omega)),
        ("melnikov_area", |s| Some(s.melnikov_area)),
        ("wedge_ak0", |s| s.wedge_ak0),
        ("wedge_omega", |s| s.wedge_omega),
        ("wedge_area", |s| Some(s.wedge_area)),
        ("one_harmonic_ak0", |s| s.one_harmonic_ak0),
        ("one_harmonic_area", |s| s.one_harmonic_area),
        ("integrity_ak_min", |s| s.integrity_ak_min),
        ("integrity_omega", |s| s.integrity_omega),
    ];
    for (name, f) in fields {
        let v: Vec<f64> = map
            .scores
            .iter()
            .map(|s| s.as_ref().and_then(f).unwrap_or(f64::NAN))
            .collect();
        d.set_item(name, PyArray1::from_vec(py, v).reshape(shape.clone())?)?;
    }
    Ok(d)
}

/// None if R(x) = x + a1·x³ − a2·x⁵ + (−1 − a1 + a2)·x⁷ is a capsize model
/// (R > 0 on (0, 1), saddles exactly at ±1); else ValueError saying why.
#[pyfunction]
fn admissible(a1: f64, a2: f64) -> PyResult<()> {
    adm(a1, a2).map_err(|e| crate::errors::InputError::new_err(e.to_string()))
}

/// The criteria of [SCT] of the design (a1, a2): a dict of floats (None
/// where a value does not exist: no wedge lowest point, or the one-harmonic
/// balance not asked for).
#[pyfunction]
#[pyo3(signature = (a1, a2, **options))]
fn design_scores<'py>(
    py: Python<'py>,
    a1: f64,
    a2: f64,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let o = design_options(options, &[MAP_KEYS])?;
    let s = py
        .detach(|| capsize::design::design_scores(a1, a2, &o))
        .map_err(capsize_err)?;
    to_py(py, &s)
}

/// The whole design run of `capsize design`: the map, every criterion's
/// optimum (refined by Nelder–Mead from the map's best, checked against a
/// finer local grid) and the report answering [SCT] section 5, as a
/// dict: `optima` (one per criterion, None where none exists), `criteria`
/// (their names), `constraint` and `report` (markdown). `max_iters` bounds
/// each Nelder–Mead run; `imo_gm_m` is constraint (b). `ship` (a ship
/// description file, TOML) places that ship on the maps, as `capsize design
/// --ship` does: its seventh-order fit (a1, a2) in its loading condition
/// `condition`, the bounds widened to hold it, its scores in `ship`.
#[pyfunction]
#[pyo3(signature = (*, ship=None, condition=None, **options))]
fn design<'py>(
    py: Python<'py>,
    ship: Option<std::path::PathBuf>,
    condition: Option<String>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let spec = DesignSpec {
        ship,
        condition,
        ..design_spec(options, &[MAP_KEYS, RUN_KEYS])?
    };
    let d = py
        .detach(|| spec.run().map(|r| r.design))
        .map_err(capsize_err)?;
    let o = d.map.options.clone();
    let out = PyDict::new(py);
    out.set_item("ship", to_py(py, &d.ship)?)?;
    out.set_item("a1_range", o.map.a1_range)?;
    out.set_item("a2_range", o.map.a2_range)?;
    out.set_item("optima", to_py(py, &d.optima)?)?;
    let names: Vec<&str> = capsize::design::DesignCriterion::enabled(&o)
        .iter()
        .map(|c| c.name())
        .collect();
    out.set_item("criteria", names)?;
    out.set_item("constraint", o.constraint.describe())?;
    out.set_item("report", d.report("capsize.design(...)"))?;
    Ok(out)
}

/// The criteria of [SCT] over the map of designs (in parallel): a dict of
/// numpy arrays (see the stubs).
#[pyfunction]
#[pyo3(signature = (**options))]
fn design_map<'py>(
    py: Python<'py>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let o = design_options(options, &[MAP_KEYS])?;
    let map = py
        .detach(|| capsize::design::design_map(&o))
        .map_err(capsize_err)?;
    map_dict(py, &map)
}

/// The store lines of the rows `rows` of the design map `spec` (a
/// `DesignStore.spec`), in that order, on `threads` rayon threads (default:
/// all cores).
#[pyfunction]
#[pyo3(signature = (spec, rows, threads=None))]
fn _design_unit(
    py: Python<'_>,
    spec: &str,
    rows: Vec<usize>,
    threads: Option<usize>,
) -> PyResult<Vec<String>> {
    let o = parse_spec(spec)?;
    let map = DesignMap::unscored(&o).map_err(capsize_err)?;
    let (n, w) = self::rows(&map);
    if let Some(r) = rows.iter().find(|&&r| r >= n) {
        return Err(crate::errors::InputError::new_err(format!(
            "row {r} is not below the map's {n} rows"
        )));
    }
    let indices: Vec<usize> = rows.iter().flat_map(|&r| r * w..(r + 1) * w).collect();
    let scores = py
        .detach(|| on_pool(threads, || map.score(&indices)))?
        .map_err(capsize_err)?;
    rows.iter()
        .zip(scores.chunks(w))
        .map(|(&row, s)| {
            SweepStore::<DesignRow>::line(&DesignRow {
                row,
                scores: s.to_vec(),
            })
            .map_err(crate::errors::roll_err)
        })
        .collect()
}

/// The resumable results file of a design map: a JSON-lines file whose
/// header is the map's configuration (its options, without `max_iters`) and
/// each further line one finished row. Opening an existing file of the same
/// map returns its rows; one of another configuration is refused (OSError).
///
/// `DesignStore(path, **options)` takes the options of `design_map`.
#[pyclass(name = "DesignStore", module = "capsize")]
pub struct PyDesignStore {
    store: SweepStore<DesignRow>,
    spec: String,
    map: DesignMap,
    done: BTreeSet<usize>,
}

#[pymethods]
impl PyDesignStore {
    #[new]
    #[pyo3(signature = (path, **options))]
    fn py_new(
        py: Python<'_>,
        path: PathBuf,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let o = design_options(options, &[MAP_KEYS])?;
        let config = map_config(&o)?;
        let spec = serde_json::to_string(&config).map_err(json_err)?;
        let map = DesignMap::unscored(&o).map_err(capsize_err)?;
        let (store, stored) = py
            .detach(|| SweepStore::<DesignRow>::open(&path, &config))
            .map_err(crate::errors::roll_err)?;
        let mut s = Self {
            store,
            spec,
            map,
            done: BTreeSet::new(),
        };
        for r in stored {
            s.check(&r)?;
            s.fill(r);
        }
        Ok(s)
    }

    /// The map's spec: the JSON configuration of the store's header line
    /// (what the units read).
    #[getter]
    fn spec(&self) -> &str {
        &self.spec
    }

    /// The file's path.
    #[getter]
    fn path(&self) -> PathBuf {
        self.store.path().to_path_buf()
    }

    /// The number of rows of the map: under (c) one per a2, under (a) one
    /// per design.
    #[getter]
    fn rows(&self) -> usize {
        rows(&self.map).0
    }

    /// Designs per row: len(a1) under (c), 1 under (a).
    #[getter]
    fn row_len(&self) -> usize {
        rows(&self.map).1
    }

    /// The rows already stored, in increasing order.
    #[getter]
    fn done(&self) -> Vec<usize> {
        self.done.iter().copied().collect()
    }

    /// Appends store lines (from the units), each checked against the map
    /// (a row in range, not yet stored, its designs' a1 and a2 the map's)
    /// and flushed to disk.
    fn append(&mut self, py: Python<'_>, lines: Vec<String>) -> PyResult<()> {
        let mut new: Vec<DesignRow> = Vec::with_capacity(lines.len());
        let mut seen = HashSet::new();
        for line in &lines {
            let r: DesignRow = serde_json::from_str(line).map_err(|e| {
                crate::errors::InputError::new_err(format!("not a store line ({e}): {line}"))
            })?;
            self.check(&r)?;
            if self.done.contains(&r.row) || !seen.insert(r.row) {
                return Err(crate::errors::InputError::new_err(format!(
                    "the row {} is already stored",
                    r.row
                )));
            }
            new.push(r);
        }
        let store = &mut self.store;
        py.detach(|| new.iter().try_for_each(|r| store.append(r)))
            .map_err(crate::errors::roll_err)?;
        for r in new {
            self.fill(r);
        }
        Ok(())
    }

    /// The finished map as `capsize.design_map` returns it, bit for bit.
    /// ValueError while rows are missing.
    fn result<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        if self.done.len() != self.rows() {
            return Err(crate::errors::InputError::new_err(format!(
                "the map is not finished: {} of {} rows stored",
                self.done.len(),
                self.rows()
            )));
        }
        map_dict(py, &self.map)
    }

    fn __len__(&self) -> usize {
        self.done.len()
    }

    fn __repr__(&self) -> String {
        format!(
            "DesignStore({:?}, {} of {} rows)",
            self.store.path().display(),
            self.done.len(),
            self.rows()
        )
    }
}

impl PyDesignStore {
    /// Puts the checked row `r` into the map.
    fn fill(&mut self, r: DesignRow) {
        let w = rows(&self.map).1;
        self.map.scores[r.row * w..(r.row + 1) * w].clone_from_slice(&r.scores);
        self.done.insert(r.row);
    }

    /// Whether `r` is one of this map's rows: in range, of the row's length,
    /// each score (if any) at its design's a1 and a2, bit for bit.
    fn check(&self, r: &DesignRow) -> PyResult<()> {
        let (n, w) = rows(&self.map);
        let ok = r.row < n
            && r.scores.len() == w
            && r.scores.iter().enumerate().all(|(k, s)| {
                let (a1, a2) = self.map.points[r.row * w + k];
                s.as_ref().is_none_or(|s| {
                    s.a1.to_bits() == a1.to_bits() && s.a2.to_bits() == a2.to_bits()
                })
            });
        if ok {
            Ok(())
        } else {
            Err(crate::errors::InputError::new_err(format!(
                "the row {} ({} designs) is not one of this map's {n} rows of {w}",
                r.row,
                r.scores.len()
            )))
        }
    }
}

/// Adds this area's classes and functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyDesignStore>()?;
    m.add_function(wrap_pyfunction!(admissible, m)?)?;
    m.add_function(wrap_pyfunction!(design_scores, m)?)?;
    m.add_function(wrap_pyfunction!(design_map, m)?)?;
    m.add_function(wrap_pyfunction!(design, m)?)?;
    m.add_function(wrap_pyfunction!(_design_unit, m)?)?;
    m.add_function(wrap_pyfunction!(design_imo_criteria, m)?)?;
    m.add_function(wrap_pyfunction!(design_slices, m)?)?;
    m.add_function(wrap_pyfunction!(hull_family, m)?)?;
    Ok(())
}

/// The IS Code 2.2 criteria of the design (a1, a2) at GM (m) and φ_v (deg),
/// on GZ(φ) = GM·φ_v·R(φ/φ_v) from 0 to φ_v: a list of dicts (name,
/// required, actual, unit, pass, margin).
#[pyfunction]
fn design_imo_criteria<'py>(
    py: Python<'py>,
    a1: f64,
    a2: f64,
    gm_m: f64,
    phi_v_deg: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let c = capsize::design::imo_criteria(a1, a2, gm_m, phi_v_deg).map_err(capsize_err)?;
    to_py(py, &c)
}

/// The optima of each criterion at each ζ in `zetas` and each φ_v (deg) in
/// `phi_vs_deg` (the base values added), each on a `grid`² map: a dict
/// (`grid`, `slices`: a list of dicts with `parameter`, `value`, `options`,
/// `scored`, `optima`) and `report`, the markdown section.
#[pyfunction]
#[pyo3(signature = (zetas, phi_vs_deg, *, grid=None, **options))]
fn design_slices<'py>(
    py: Python<'py>,
    zetas: Vec<f64>,
    phi_vs_deg: Vec<f64>,
    grid: Option<crate::convert::Count>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    const KEYS: &[&str] = &[
        "zeta",
        "phi_v_deg",
        "omega_points",
        "a1_range",
        "a2_range",
        "energy",
    ];
    let spec = design_spec(options, &[KEYS, RUN_KEYS])?;
    let grid = grid.map_or(spec.slice_grid, |g| g.0);
    let mut o = spec.options().map_err(capsize_err)?;
    o.map.grid = grid;
    o.check().map_err(capsize_err)?;
    let s = py
        .detach(|| capsize::design::design_slices(&o, &zetas, &phi_vs_deg, grid))
        .map_err(capsize_err)?;
    let d = to_py(py, &s)?;
    d.set_item("report", s.report())?;
    Ok(d)
}

/// The Wigley family (L = 100, B = 10, T = 6.25 m) at each KG (m) and depth
/// D (m; default 7.5 and 8), each hull's GM, φ_v, seventh-order fit (a1, a2),
/// IS Code 2.2 verdicts and the four criteria on the fit (`fitted`, at its
/// φ_v; `on_map`, at `phi_v_deg`) and, if `tabulated`, on its own curve: a
/// dict (`options`, `members`).
#[pyfunction]
#[pyo3(signature = (kgs_m, depths_m=None, *, tabulated=true, **options))]
fn hull_family<'py>(
    py: Python<'py>,
    kgs_m: Vec<f64>,
    depths_m: Option<Vec<f64>>,
    tabulated: bool,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let o = design_options(options, &[&["zeta", "phi_v_deg", "omega_points"]])?;
    let d = capsize::design::HullFamilyOptions::default();
    let fam = capsize::design::HullFamilyOptions {
        kgs_m,
        depths_m: depths_m.unwrap_or(d.depths_m.clone()),
        tabulated,
        ..d
    };
    let f = py
        .detach(|| capsize::design::hull_family(&o, &fam))
        .map_err(capsize_err)?;
    to_py(py, &f)
}
