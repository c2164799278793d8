//! Python bindings of [`capsize::Ship`]: a hull with its loading and roll
//! particulars, its restoring curve, roll model and capsize diagram.

use crate::convert::{Count, to_py};
use crate::errors::capsize_err;
use crate::hydro::{HullState, PyHull};
use crate::roll::PyModel;
use crate::ship_state::{ShipState, TankState};
use capsize::hydro::Axis;
use capsize::ship_file::DiagramRequest;
use capsize::spec::WavesSpec;
use capsize::{DiagramOptions, RollDamping, RollInertia, Ship, ShipFile};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple, PyType};

/// A Python dict through serde: the same tagged forms as the ship file,
/// e.g. `{"kind": "gyradius", "kxx_m": 4.0, "added_fraction": 0.15}`
/// (numpy numbers accepted; an error names the key).
fn from_dict<T: serde::de::DeserializeOwned>(what: &str, d: &Bound<'_, PyAny>) -> PyResult<T> {
    crate::convert::from_py(d, what)
}

fn parse_axis(axis: &str) -> PyResult<Axis> {
    axis.parse()
        .map_err(|e: capsize::hydro::HydroError| crate::errors::InputError::new_err(e.to_string()))
}

/// A ship: a hull at a loading, with its roll inertia and damping.
///
/// `inertia` is one of `{"kind": "gyradius", "kxx_m": k, "added_fraction": a}`,
/// `{"kind": "gyradius_added", "kxx_m": k, "added_t_m2": dI}` or
/// `{"kind": "period", "t_phi_s": T}`; `damping` is
/// `{"kind": "zeta", "zeta": z}` (with optional `d2`, `d3`).
#[pyclass(name = "Ship", module = "capsize", frozen)]
pub struct PyShip {
    inner: Ship,
    /// What `diagram()` and the curve methods default to: the ship file's
    /// `[roll]` axis, r and `[diagram]` options, else the library's defaults.
    request: DiagramRequest,
    /// The ship file's name ("" for a ship built here).
    name: String,
    /// The loading condition it is in, if from a file's `[[conditions]]`.
    condition: Option<String>,
    /// The free-floating equilibrium, once computed.
    equilibrium: std::sync::OnceLock<capsize::hydro::Equilibrium>,
    /// What `seas()` defaults to: the name, the ship file's `[seas]`.
    seas: crate::seas_defaults::SeasDefaults,
    /// What `in_wave` defaults to: the ship file's `[waves]`, else
    /// `WavesSpec`'s defaults.
    waves: Option<WavesSpec>,
}

/// The keywords of `in_wave` and `parametric_amplitude` (None keeps the
/// base request's value).
#[derive(Default)]
struct WavesKw {
    steepness: Option<f64>,
    wavelength: Option<f64>,
    heading: Option<f64>,
    speeds: Option<Vec<f64>>,
    headings: Option<Vec<f64>>,
    axis: Option<String>,
    crests: Option<usize>,
    heel_step: Option<f64>,
    max_heel: Option<f64>,
    chart_heights: Option<usize>,
    chart_periods: Option<usize>,
    amplitude_heights: Option<usize>,
    transient_periods: Option<usize>,
    measure_periods: Option<usize>,
    panels: Option<usize>,
    smith: Option<bool>,
}

impl WavesKw {
    /// `base` with the keywords given put over it.
    fn over(self, base: Option<WavesSpec>) -> PyResult<WavesSpec> {
        let mut s = base.unwrap_or_default();
        s.steepness = self.steepness.unwrap_or(s.steepness);
        s.wavelength_m = self.wavelength.or(s.wavelength_m);
        s.heading_deg = self.heading.unwrap_or(s.heading_deg);
        s.speeds_kn = self.speeds.unwrap_or(s.speeds_kn);
        s.headings_deg = self.headings.unwrap_or(s.headings_deg);
        if let Some(a) = &self.axis {
            s.axis = parse_axis(a)?;
        }
        s.crests = self.crests.unwrap_or(s.crests);
        s.heel_step_deg = self.heel_step.unwrap_or(s.heel_step_deg);
        s.max_heel_deg = self.max_heel.unwrap_or(s.max_heel_deg);
        s.chart_heights = self.chart_heights.unwrap_or(s.chart_heights);
        s.chart_periods = self.chart_periods.unwrap_or(s.chart_periods);
        s.amplitude_heights = self.amplitude_heights.unwrap_or(s.amplitude_heights);
        s.transient_periods = self.transient_periods.unwrap_or(s.transient_periods);
        s.measure_periods = self.measure_periods.unwrap_or(s.measure_periods);
        s.panels_per_wavelength = self.panels.or(s.panels_per_wavelength);
        s.smith = self.smith.unwrap_or(s.smith);
        Ok(s)
    }
}

impl PyShip {
    fn new(
        inner: Ship,
        request: DiagramRequest,
        name: String,
        condition: Option<String>,
        seas: crate::seas_defaults::SeasDefaults,
        waves: Option<WavesSpec>,
    ) -> Self {
        Self {
            inner,
            request,
            name,
            condition,
            equilibrium: std::sync::OnceLock::new(),
            seas,
            waves,
        }
    }

    /// The ship.
    pub(crate) fn ship(&self) -> &Ship {
        &self.inner
    }

    /// The axis and r its diagrams (and seas) default to.
    pub(crate) fn request(&self) -> &DiagramRequest {
        &self.request
    }

    /// What `seas()` defaults to.
    pub(crate) fn seas_defaults(&self) -> &crate::seas_defaults::SeasDefaults {
        &self.seas
    }

    /// What a seas request runs on: this ship, about `axis` (else its own
    /// restoring request's), with its r and `[seas]` defaults.
    pub(crate) fn seas_subject(&self, axis: Option<&str>) -> PyResult<crate::seas::Subject> {
        let axis = match axis {
            Some(a) => a.parse().map_err(|e: capsize::hydro::HydroError| {
                crate::errors::InputError::new_err(e.to_string())
            })?,
            None => self.request().axis,
        };
        Ok(crate::seas::Subject::Ship {
            ship: Box::new(self.ship().clone()),
            axis,
            r: self.request().r,
            defaults: Box::new(self.seas_defaults().clone()),
        })
    }

    /// The free-floating equilibrium (computed once).
    fn equilibrium(&self, py: Python<'_>) -> PyResult<&capsize::hydro::Equilibrium> {
        if let Some(e) = self.equilibrium.get() {
            return Ok(e);
        }
        let e = py
            .detach(|| self.inner.equilibrium())
            .map_err(capsize_err)?;
        Ok(self.equilibrium.get_or_init(|| e))
    }

    /// The axis asked for, else the ship's default.
    fn axis(&self, axis: Option<&str>) -> PyResult<Axis> {
        axis.map_or(Ok(self.request.axis), parse_axis)
    }
}

#[pymethods]
impl PyShip {
    #[new]
    #[pyo3(signature = (hull, *, kg, volume=None, displacement=None, lcg=capsize::ShipLoading::DEFAULT_LCG_M, rho=capsize::spec::HullSpec::default().rho, inertia=None, damping=None))]
    #[allow(clippy::too_many_arguments)]
    fn py_new(
        hull: PyRef<'_, PyHull>,
        kg: f64,
        volume: Option<f64>,
        displacement: Option<f64>,
        lcg: f64,
        rho: f64,
        inertia: Option<Bound<'_, PyAny>>,
        damping: Option<Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let ship = hull.ship(kg, volume, displacement, lcg, rho)?;
        let inner = match (inertia, damping) {
            (Some(i), Some(d)) => {
                let i: RollInertia = from_dict("inertia", &i)?;
                let d: RollDamping = from_dict("damping", &d)?;
                ship.with_roll(i, d).map_err(capsize_err)?
            }
            (None, None) => ship,
            _ => {
                return Err(crate::errors::InputError::new_err(
                    "give both inertia and damping, or neither",
                ));
            }
        };
        let seas = crate::seas_defaults::SeasDefaults::of_ship(&inner);
        Ok(Self::new(
            inner,
            DiagramRequest::default(),
            String::new(),
            None,
            seas,
            None,
        ))
    }

    /// A ship from its description file (TOML), as for `capsize diagram`:
    /// in its `[loading]`, or in the loading condition named `condition`
    /// (by default the first), the liquids in its tanks moving as it heels.
    #[staticmethod]
    #[pyo3(signature = (path, condition=None))]
    fn from_file(path: std::path::PathBuf, condition: Option<&str>) -> PyResult<Self> {
        let file = ShipFile::read(&path).map_err(capsize_err)?;
        let base = path.parent().unwrap_or(std::path::Path::new("."));
        let inner = file.ship_in(base, condition).map_err(capsize_err)?;
        // The condition the ship is in: the one named, or the first when
        // the file has no [loading].
        let condition = match (condition, &file.loading) {
            (Some(c), _) => Some(c.to_string()),
            (None, None) => file.conditions.first().map(|c| c.name.clone()),
            (None, Some(_)) => None,
        };
        Ok(Self::new(
            inner,
            file.diagram_request(),
            file.name.clone(),
            condition,
            crate::seas_defaults::SeasDefaults::of_file(&file, &path),
            file.waves.clone(),
        ))
    }

    /// The names of the loading conditions of the ship file at `path`, in
    /// its order (empty when it has only a `[loading]`).
    #[staticmethod]
    fn conditions(path: std::path::PathBuf) -> PyResult<Vec<String>> {
        let file = ShipFile::read(&path).map_err(capsize_err)?;
        Ok(file.conditions.iter().map(|c| c.name.clone()).collect())
    }

    /// Displacement Δ (t).
    #[getter]
    fn displacement(&self) -> PyResult<f64> {
        self.inner.displacement_t().map_err(capsize_err)
    }

    /// Displacement Δ (t), as `displacement`.
    #[getter]
    fn displacement_t(&self) -> PyResult<f64> {
        self.inner.displacement_t().map_err(capsize_err)
    }

    /// Displacement volume ∇ = Δ/ρ (m³).
    #[getter]
    fn volume_m3(&self) -> PyResult<f64> {
        Ok(self.inner.hydro_loading().map_err(capsize_err)?.volume)
    }

    /// The ship file's name ("" for a ship built here).
    #[getter]
    fn name(&self) -> &str {
        &self.name
    }

    /// The loading condition the ship is in (None for a `[loading]` or a
    /// ship built here).
    #[getter]
    fn condition(&self) -> Option<&str> {
        self.condition.as_deref()
    }

    /// What the hull was made from (a spec or a mesh file).
    #[getter]
    fn hull_source(&self) -> &str {
        &self.inner.hull_source
    }

    /// Water density ρ (t/m³).
    #[getter]
    fn rho(&self) -> f64 {
        self.inner.rho
    }

    /// KG: G above z = 0 (m), with the liquids at level trim.
    #[getter]
    fn kg_m(&self) -> f64 {
        self.inner.loading.kg_m
    }

    /// LCG: G forward of x = 0 (m).
    #[getter]
    fn lcg_m(&self) -> f64 {
        self.inner.loading.lcg_m
    }

    /// TCG: G to port of the centreplane (m).
    #[getter]
    fn tcg_m(&self) -> f64 {
        self.inner.loading.tcg_m
    }

    /// GM_T (m) at the free-floating equilibrium, from the waterplane
    /// (its liquids' free surfaces included); None where the equilibrium
    /// gives none.
    #[getter]
    fn gm_m(&self, py: Python<'_>) -> PyResult<Option<f64>> {
        Ok(self.equilibrium(py)?.hydrostatics.gmt_m)
    }

    /// The heel of the free-floating equilibrium (deg, to port): the list.
    #[getter]
    fn heel_deg(&self, py: Python<'_>) -> PyResult<f64> {
        Ok(self.equilibrium(py)?.heel_deg)
    }

    /// The trim of the free-floating equilibrium (deg, by the bow).
    #[getter]
    fn trim_deg(&self, py: Python<'_>) -> PyResult<f64> {
        Ok(self.equilibrium(py)?.trim_deg)
    }

    /// The draught at the origin of the free-floating equilibrium (m).
    #[getter]
    fn draft_m(&self, py: Python<'_>) -> PyResult<Option<f64>> {
        Ok(self.equilibrium(py)?.draft_m)
    }

    /// The free-floating equilibrium as a dict (heel, trim, draught,
    /// hydrostatics), as `capsize equilibrium --json` gives it.
    fn equilibrium_state<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, self.equilibrium(py)?)
    }

    /// Whether the ship carries liquids in tanks, which move as it heels.
    #[getter]
    fn has_liquids(&self) -> bool {
        self.inner.has_liquids()
    }

    /// The roll inertia and damping (dicts in the ship file's forms), or
    /// None.
    #[getter]
    fn roll_particulars<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.inner.roll)
    }

    /// The restoring curve about `axis` ("fixed", "x", "y", "z"; by
    /// default the ship file's `[roll] axis`, else "fixed"): GZ every
    /// degree over 0–180° from the upright equilibrium (numpy arrays), GM_T
    /// there, the curve's own slope at 0 and φ_v. Computed once per axis.
    #[pyo3(signature = (axis=None))]
    fn restoring<'py>(&self, py: Python<'py>, axis: Option<&str>) -> PyResult<Bound<'py, PyDict>> {
        let axis = self.axis(axis)?;
        let r = py
            .detach(|| self.inner.restoring(axis))
            .map_err(capsize_err)?;
        let d = PyDict::new(py);
        d.set_item("heel_deg", PyArray1::from_slice(py, &r.table.heel_deg))?;
        d.set_item("gz_m", PyArray1::from_slice(py, &r.table.gz_m))?;
        d.set_item("gm_m", r.gm_m)?;
        d.set_item("slope_gm_m", r.slope_gm_m)?;
        d.set_item("phi_v_deg", r.phi_v_deg())?;
        d.set_item("gm_mismatch", &r.gm_mismatch)?;
        d.set_item("equilibrium", to_py(py, &r.table.equilibrium)?)?;
        Ok(d)
    }

    /// The scaled roll model of the ship (its damping from the ship's), with
    /// forcing F at Ω, on the curve about `axis` (default as for `restoring`).
    #[pyo3(signature = (axis=None, forcing=capsize::spec::model::UNFORCED_FORCING, omega=capsize::spec::model::UNFORCED_OMEGA))]
    fn model(
        &self,
        py: Python<'_>,
        axis: Option<&str>,
        forcing: f64,
        omega: f64,
    ) -> PyResult<PyModel> {
        let axis = self.axis(axis)?;
        py.detach(|| {
            let r = self.inner.restoring(axis)?;
            self.inner.model(&r, forcing, omega)
        })
        .map(PyModel::from_model)
        .map_err(capsize_err)
    }

    /// The natural roll period T_φ (s) on the curve about `axis` (default
    /// as for `restoring`).
    #[pyo3(signature = (axis=None))]
    fn natural_period(&self, py: Python<'_>, axis: Option<&str>) -> PyResult<f64> {
        let axis = self.axis(axis)?;
        py.detach(|| {
            let r = self.inner.restoring(axis)?;
            r.natural_period_s(&self.inner)
        })
        .map_err(capsize_err)
    }

    /// The capsize diagram, scaled and in waves (a dict, the JSON of
    /// `capsize diagram`): `options` as in the ship file's `[diagram]`
    /// table (e.g. `{"methods": ["hb-7"], "points": 21}`), `r` the
    /// effective wave-slope coefficient. `axis`, `options` and `r` default
    /// to the ship file's (`[roll] axis`, `[diagram]`,
    /// `[roll] wave_slope_coefficient`), so that `Ship.from_file(p).diagram()`
    /// is `capsize diagram p`; for a ship built here, to "fixed", the
    /// default options and r = 1.
    #[pyo3(signature = (axis=None, options=None, r=None))]
    fn diagram<'py>(
        &self,
        py: Python<'py>,
        axis: Option<&str>,
        options: Option<Bound<'_, PyAny>>,
        r: Option<f64>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let axis = self.axis(axis)?;
        let opts: DiagramOptions = match options {
            Some(o) => from_dict("options", &o)?,
            None => self.request.options.clone(),
        };
        let r = r.unwrap_or(self.request.r);
        let d = py
            .detach(|| capsize::report::diagram_of(&self.inner, "", axis, &opts, r))
            .map_err(capsize_err)?;
        to_py(py, &d)
    }

    /// The ship in regular waves (`capsize waves`): GZ in calm water, on the
    /// crest and in the trough, GM over a wave passage, the GZ surface, the
    /// Ince–Strutt chart with the operating points and the parametric roll
    /// amplitude, for each heading. The keywords are `capsize.spec`'s
    /// `WavesSpec` (None keeps the ship file's `[waves]` value, else its
    /// default): H/λ `steepness` (1/20), λ `wavelength` in m (the waterline
    /// length), `heading` of the curves (deg, 180 head sea), `speeds` in
    /// knots, `headings` in deg, the free-trim `axis` ("y"), the grids,
    /// `panels` per wavelength of the mean-matched wave surface (None: the
    /// least within 1e-6 of the volume) and `smith` (the Smith correction,
    /// False). A
    /// dict as `waves.json`, with numpy arrays for the heels, the curves' GZ
    /// (NaN where a heel does not balance), the passage and the surface
    /// (crests × heels).
    #[pyo3(signature = (*, steepness=None, wavelength=None, heading=None, speeds=None, headings=None, axis=None, crests=None, heel_step=None, max_heel=None, chart_heights=None, chart_periods=None, amplitude_heights=None, transient_periods=None, measure_periods=None, panels=None, smith=None))]
    #[allow(clippy::too_many_arguments)]
    fn in_wave<'py>(
        &self,
        py: Python<'py>,
        steepness: Option<f64>,
        wavelength: Option<f64>,
        heading: Option<f64>,
        speeds: Option<Vec<f64>>,
        headings: Option<Vec<f64>>,
        axis: Option<String>,
        crests: Option<Count>,
        heel_step: Option<f64>,
        max_heel: Option<f64>,
        chart_heights: Option<Count>,
        chart_periods: Option<Count>,
        amplitude_heights: Option<Count>,
        transient_periods: Option<Count>,
        measure_periods: Option<Count>,
        panels: Option<Count>,
        smith: Option<bool>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let count = |c: Option<Count>| c.map(|c| c.0);
        let s = WavesKw {
            steepness,
            wavelength,
            heading,
            speeds,
            headings,
            axis,
            crests: count(crests),
            heel_step,
            max_heel,
            chart_heights: count(chart_heights),
            chart_periods: count(chart_periods),
            amplitude_heights: count(amplitude_heights),
            transient_periods: count(transient_periods),
            measure_periods: count(measure_periods),
            panels: count(panels),
            smith,
        }
        .over(self.waves.clone())?;
        let r = py.detach(|| s.run(&self.inner)).map_err(capsize_err)?;
        let d = to_py(py, &r)?;
        let arr = |v: &[f64]| PyArray1::from_slice(py, v);
        d.set_item("heel_deg", arr(&r.heel_deg))?;
        let curves = d.get_item("curves")?;
        for (k, c) in r.curves.iter().enumerate() {
            let g: Vec<f64> = c.gz_m.iter().map(|g| g.unwrap_or(f64::NAN)).collect();
            curves.get_item(k)?.set_item("gz_m", arr(&g))?;
        }
        let p = d.get_item("passage")?;
        p.set_item("crest_m", arr(&r.passage.crest_m))?;
        p.set_item("gm_m", arr(&r.passage.gm_m))?;
        let sf = d.get_item("surface")?;
        let shape = (r.surface.crest_m.len(), r.surface.heel_deg.len());
        sf.set_item(
            "gz_m",
            arr(&r.surface.gz_m).call_method1("reshape", (shape,))?,
        )?;
        sf.set_item("heel_deg", arr(&r.surface.heel_deg))?;
        sf.set_item("crest_m", arr(&r.surface.crest_m))?;
        Ok(d)
    }

    /// Capsize in irregular beam seas (`capsize seas`): brute-force Monte
    /// Carlo, split-time and the random-Melnikov flux for one sea state, a
    /// grid (`hs_m` × `tz_s`, or `tp_s` with `spectrum="jonswap"`) or every
    /// cell of a `scatter` table. The keywords are the fields of
    /// `capsize.spec`'s `SeasSpec` as in the ship file's `[seas]` table;
    /// each given replaces the ship file's (else the default's). `axis` as
    /// for `restoring`; `store`: a resumable JSON-lines file of the finished
    /// sea states. A mean wind: `wind` ("none", "from_hs" or U10 in m/s)
    /// heels the ship by its `[wind]` windage, `gusts=True` adds Davenport's
    /// gusts (`gust_kappa`). A dict as `seas.json`, with numpy arrays (see
    /// the stub).
    #[pyo3(signature = (*, axis=None, store=None, **request))]
    fn seas<'py>(
        slf: &Bound<'py, Self>,
        axis: Option<&str>,
        store: Option<std::path::PathBuf>,
        request: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let subject = slf.get().seas_subject(axis)?;
        crate::seas::run(slf.py(), subject, store, request)
    }

    /// The steady parametric roll over `speeds` (knots) × `heights` (m) in the
    /// regular wave of length `wavelength` (m) at `heading` (deg): one slice
    /// of a map over (speed, H, λ), as `in_wave` computes its amplitude (the
    /// other keywords as there). A dict with numpy arrays `amplitude_deg`,
    /// `capsized`, `upright_unstable`, `max_modulus` (heights × speeds; NaN
    /// and False where the crest stands still, |Ω_e| too small),
    /// `speed_ms`, `omega_e_rad_s`, `height_m`, and `wavelength_m`,
    /// `heading_deg`.
    #[pyo3(signature = (wavelength, heights, *, heading=None, speeds=None, axis=None, crests=None, heel_step=None, max_heel=None, transient_periods=None, measure_periods=None, panels=None, smith=None))]
    #[allow(clippy::too_many_arguments)]
    fn parametric_amplitude<'py>(
        &self,
        py: Python<'py>,
        wavelength: f64,
        heights: Vec<f64>,
        heading: Option<f64>,
        speeds: Option<Vec<f64>>,
        axis: Option<String>,
        crests: Option<Count>,
        heel_step: Option<f64>,
        max_heel: Option<f64>,
        transient_periods: Option<Count>,
        measure_periods: Option<Count>,
        panels: Option<Count>,
        smith: Option<bool>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let s = WavesKw {
            heading,
            speeds,
            axis,
            crests: crests.map(|c| c.0),
            heel_step,
            max_heel,
            transient_periods: transient_periods.map(|c| c.0),
            measure_periods: measure_periods.map(|c| c.0),
            panels: panels.map(|c| c.0),
            smith,
            ..WavesKw::default()
        }
        .over(self.waves.clone())?;
        let beta = s.heading_deg;
        let m = py
            .detach(|| {
                capsize::in_wave::amplitude_slice(&self.inner, &s, wavelength, &heights, beta)
            })
            .map_err(capsize_err)?;
        let d = PyDict::new(py);
        let arr = |v: &[f64]| PyArray1::from_slice(py, v);
        let shape = (m.height_m.len(), m.speed_ms.len());
        let col = |f: &dyn Fn(&capsize::roll::parametric::response::ShipSteadyRoll) -> f64| {
            m.roll
                .iter()
                .map(|r| r.as_ref().map_or(f64::NAN, f))
                .collect::<Vec<f64>>()
        };
        let flag = |f: &dyn Fn(&capsize::roll::parametric::response::ShipSteadyRoll) -> bool| {
            m.roll
                .iter()
                .map(|r| r.as_ref().is_some_and(f))
                .collect::<Vec<bool>>()
        };
        d.set_item(
            "amplitude_deg",
            arr(&col(&|r| r.amplitude_deg)).call_method1("reshape", (shape,))?,
        )?;
        d.set_item(
            "max_modulus",
            arr(&col(&|r| r.max_modulus)).call_method1("reshape", (shape,))?,
        )?;
        d.set_item(
            "capsized",
            PyArray1::from_slice(py, &flag(&|r| r.capsized)).call_method1("reshape", (shape,))?,
        )?;
        d.set_item(
            "upright_unstable",
            PyArray1::from_slice(py, &flag(&|r| r.upright_unstable))
                .call_method1("reshape", (shape,))?,
        )?;
        d.set_item("speed_ms", arr(&m.speed_ms))?;
        d.set_item("omega_e_rad_s", arr(&m.omega_e_rad_s))?;
        d.set_item("height_m", arr(&m.height_m))?;
        d.set_item("wavelength_m", m.wavelength_m)?;
        d.set_item("heading_deg", m.heading_deg)?;
        Ok(d.into_any())
    }

    /// The safe basin under parametric excitation (`capsize waves --basin`):
    /// the ship in the regular wave of length `wavelength` (m; default the
    /// waterline length), height `height` (m; default `steepness` times λ)
    /// at `heading` (deg), met at `speed` (kn), its initial states over
    /// `roll` (deg, `[min, max]`, default ±φ_v) × `roll_rate` (deg/s,
    /// default ±φ_v·ω0) on `nx` × `nv` cells, started at the crest phase
    /// `crest_phase` (deg) and followed for `cycles` encounter periods
    /// (`steps` RK4 steps each). The other keywords set the GZ surface as
    /// for `in_wave`; None keeps the ship file's `[waves]` / `[waves.basin]`
    /// value, else the default. The dict of param_basin.json with numpy
    /// arrays `classes` (0 safe, 1 capsized to port, 2 to starboard),
    /// `capsize_cycle`, `upright` (nv × nx), `roll_deg`, `roll_rate_deg_s`.
    #[pyo3(signature = (*, height=None, speed=None, crest_phase=None, roll=None, roll_rate=None, nx=None, nv=None, cycles=None, steps=None, steepness=None, wavelength=None, heading=None, axis=None, crests=None, heel_step=None, max_heel=None, panels=None, smith=None))]
    #[allow(clippy::too_many_arguments)]
    fn parametric_basin<'py>(
        &self,
        py: Python<'py>,
        height: Option<f64>,
        speed: Option<f64>,
        crest_phase: Option<f64>,
        roll: Option<[f64; 2]>,
        roll_rate: Option<[f64; 2]>,
        nx: Option<Count>,
        nv: Option<Count>,
        cycles: Option<Count>,
        steps: Option<Count>,
        steepness: Option<f64>,
        wavelength: Option<f64>,
        heading: Option<f64>,
        axis: Option<String>,
        crests: Option<Count>,
        heel_step: Option<f64>,
        max_heel: Option<f64>,
        panels: Option<Count>,
        smith: Option<bool>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let count = |c: Option<Count>| c.map(|c| c.0);
        let waves = WavesKw {
            steepness,
            wavelength,
            heading,
            axis,
            crests: count(crests),
            heel_step,
            max_heel,
            panels: count(panels),
            smith,
            ..WavesKw::default()
        }
        .over(self.waves.clone())?;
        let kw = crate::param_basin::BasinKw {
            height,
            speed,
            crest_phase,
            roll,
            roll_rate,
            nx: count(nx),
            nv: count(nv),
            cycles: count(cycles),
            steps: count(steps),
        };
        crate::param_basin::parametric_basin(py, &self.inner, waves, kw)
    }

    /// Warnings on particulars that are implausible together (on the curve
    /// about `axis`, default as for `restoring`).
    #[pyo3(signature = (axis=None))]
    fn warnings(&self, py: Python<'_>, axis: Option<&str>) -> PyResult<Vec<String>> {
        let axis = self.axis(axis)?;
        py.detach(|| {
            let r = self.inner.restoring(axis)?;
            self.inner.warnings(&r)
        })
        .map_err(capsize_err)
    }

    /// Rebuilds a pickled ship (the state of `__reduce__`).
    #[classmethod]
    fn _from_state(_cls: &Bound<'_, PyType>, state: &[u8]) -> PyResult<Self> {
        let st: ShipState = crate::convert::from_state(state)?;
        let hull = st.hull.build().map_err(crate::errors::hydro_err)?;
        let mut ship = Ship::new(hull, st.hull_source, st.rho, st.loading).map_err(capsize_err)?;
        if !st.tanks.is_empty() {
            let filled = st
                .tanks
                .into_iter()
                .map(TankState::build)
                .collect::<capsize::hydro::Result<Vec<_>>>()
                .map_err(crate::errors::hydro_err)?;
            let mass = ship.displacement_t().map_err(capsize_err)?;
            let liquids = capsize::hydro::Liquids::new(&filled, st.loading.mass_t.unwrap_or(mass))
                .map_err(crate::errors::hydro_err)?;
            ship = ship.with_liquids(liquids);
        }
        let inner = match st.roll {
            Some(r) => ship.with_roll(r.inertia, r.damping).map_err(capsize_err)?,
            None => ship,
        };
        let seas = if st.seas == crate::seas_defaults::SeasDefaults::default() {
            crate::seas_defaults::SeasDefaults::of_ship(&inner)
        } else {
            st.seas
        };
        Ok(Self::new(
            inner,
            st.request,
            st.name,
            st.condition,
            seas,
            st.waves,
        ))
    }

    /// Pickles the ship as its hull's mesh and its description.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let me = slf.get();
        let s = &me.inner;
        let state = ShipState {
            hull: HullState::of(s.hull()),
            hull_source: s.hull_source.clone(),
            rho: s.rho,
            loading: s.loading,
            roll: s.roll,
            request: me.request.clone(),
            name: me.name.clone(),
            condition: me.condition.clone(),
            tanks: s.liquids().tanks().map(|(t, _)| TankState::of(t)).collect(),
            seas: me.seas.clone(),
            waves: me.waves.clone(),
        };
        crate::convert::reduce(slf.as_any(), &state)
    }

    fn __repr__(&self) -> String {
        let l = &self.inner.loading;
        let mut parts = Vec::new();
        if !self.name.is_empty() {
            parts.push(format!("name={:?}", self.name));
        }
        if let Some(c) = &self.condition {
            parts.push(format!("condition={c:?}"));
        }
        parts.push(format!("hull={:?}", self.inner.hull_source));
        // Floats as Python writes them (4.0, not 4).
        match (l.mass_t, l.volume_m3) {
            (Some(m), _) => parts.push(format!("displacement_t={m:?}")),
            (None, Some(v)) => parts.push(format!("volume_m3={v:?}")),
            (None, None) => {}
        }
        parts.push(format!(
            "kg_m={:?}, lcg_m={:?}, tcg_m={:?}",
            l.kg_m, l.lcg_m, l.tcg_m
        ));
        if self.inner.has_liquids() {
            parts.push(format!("tanks={}", self.inner.liquids().tanks().count()));
        }
        format!("Ship({})", parts.join(", "))
    }
}

/// The stability booklet of the ship file at `path` (as `capsize
/// booklet`), as nested dicts and lists; `capsize.booklet` turns its curves
/// into numpy arrays.
#[pyfunction]
fn _booklet<'py>(py: Python<'py>, path: std::path::PathBuf) -> PyResult<Bound<'py, PyAny>> {
    let b = py
        .detach(|| {
            let file = ShipFile::read(&path)?;
            let base = path.parent().unwrap_or(std::path::Path::new("."));
            capsize::booklet::booklet(&file, base)
        })
        .map_err(capsize_err)?;
    to_py(py, &b)
}

/// Registers the class and the booklet.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyShip>()?;
    m.add_function(wrap_pyfunction!(_booklet, m)?)
}
