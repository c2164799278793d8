//! The methods of `capsize.Hull`: hydrostatics, equilibrium, GZ and KN.

use super::*;
use crate::convert::to_py;
use crate::errors::{capsize_err, hydro_err};
use capsize::ShipLoading;
use capsize::spec::stability::{FREE_TRIM_AXIS, HELD_AXIS, axis_key, solver_key};
use capsize::spec::{CriteriaSpec, GzSpec, HydrostaticsSpec, KnSpec, ScanSpec};
use capsize_hydro::builtin;
use capsize_hydro::mesh::RawMesh;
use numpy::{PyArray1, PyArray2};
use pyo3::types::{PyTuple, PyType};

#[pymethods]
impl PyHull {
    /// Reads a hull from an STL (binary or ASCII) or OBJ file: coordinates
    /// in `units` ("mm", "cm", "m", "in", "ft") times `scale`; a half hull
    /// open on y = 0 completed by its mirror image (`mirror`); planar open
    /// loops such as a deck or transom capped (`close_deck`); vertices
    /// closer than `weld_tol` (m) welded (default 1e-9 of the extent).
    /// What was done is in `notes`.
    #[staticmethod]
    #[pyo3(signature = (path, *, scale=capsize::spec::HullSpec::default().scale, units="m", close_deck=false, mirror=false, weld_tol=None))]
    fn from_file(
        path: std::path::PathBuf,
        scale: f64,
        units: &str,
        close_deck: bool,
        mirror: bool,
        weld_tol: Option<f64>,
    ) -> PyResult<Self> {
        let spec = hull_spec(
            path.to_string_lossy().into_owned(),
            scale,
            units,
            close_deck,
            mirror,
            weld_tol,
        );
        Ok(Self {
            inner: spec.build().map_err(capsize_err)?,
        })
    }

    /// A built-in hull from a spec such as "box:L=10,B=10,D=10", or a file
    /// path, with the options of `from_file`.
    #[staticmethod]
    #[pyo3(signature = (spec, *, scale=capsize::spec::HullSpec::default().scale, units="m", close_deck=false, mirror=false, weld_tol=None))]
    fn from_spec(
        spec: &str,
        scale: f64,
        units: &str,
        close_deck: bool,
        mirror: bool,
        weld_tol: Option<f64>,
    ) -> PyResult<Self> {
        let spec = hull_spec(spec.to_string(), scale, units, close_deck, mirror, weld_tol);
        Ok(Self {
            inner: spec.build().map_err(capsize_err)?,
        })
    }

    /// A hull from vertices (N×3, m) and triangles (M×3 indices,
    /// counter-clockwise from outside): numpy arrays of any integer or
    /// floating dtype, or nested sequences.
    #[staticmethod]
    fn from_arrays(
        py: Python<'_>,
        vertices: &Bound<'_, PyAny>,
        triangles: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        let v = n_by_3(py, vertices, "vertices")?;
        let t = n_by_3(py, triangles, "triangles")?;
        let vertices = v.iter().map(|r| [r[0], r[1], r[2]]).collect();
        let mut tris = Vec::with_capacity(t.len());
        for r in &t {
            let mut tri = [0u32; 3];
            for k in 0..3 {
                let x = r[k];
                if !(x.fract() == 0.0 && (0.0..4_294_967_296.0).contains(&x)) {
                    return Err(crate::errors::InputError::new_err(format!(
                        "triangle index {x} is not a vertex index (a whole number in 0..2^32)"
                    )));
                }
                tri[k] = x as u32;
            }
            tris.push(tri);
        }
        wrap(Ok(RawMesh {
            vertices,
            triangles: tris,
        }))
    }

    /// A box L × B × D (m) with (nx, ny, nz) panels; keel at z = 0, midships at x = 0.
    #[staticmethod]
    #[pyo3(name = "box", signature = (
        L, B, D,
        nx = builtin::BOX_PANELS[0],
        ny = builtin::BOX_PANELS[1],
        nz = builtin::BOX_PANELS[2],
    ))]
    #[allow(non_snake_case)]
    fn box_(L: f64, B: f64, D: f64, nx: usize, ny: usize, nz: usize) -> PyResult<Self> {
        wrap(builtin::box_hull(L, B, D, [nx, ny, nz]))
    }

    /// A pontoon with a trapezoidal plan: length L, breadths B_aft and B_fwd, depth H (m).
    #[staticmethod]
    #[pyo3(signature = (
        L, B_aft, B_fwd, H,
        nx = builtin::PONTOON_PANELS[0],
        ny = builtin::PONTOON_PANELS[1],
        nz = builtin::PONTOON_PANELS[2],
    ))]
    #[allow(non_snake_case)]
    fn pontoon(
        L: f64,
        B_aft: f64,
        B_fwd: f64,
        H: f64,
        nx: usize,
        ny: usize,
        nz: usize,
    ) -> PyResult<Self> {
        wrap(builtin::pontoon(L, B_aft, B_fwd, H, [nx, ny, nz]))
    }

    /// The Wigley hull (L, B, T, D in m), wall-sided above the waterline T up to the deck D.
    #[staticmethod]
    #[pyo3(signature = (
        L, B, T, D,
        nx = builtin::WIGLEY_PANELS[0],
        nz_below = builtin::WIGLEY_PANELS[1],
        nz_above = builtin::WIGLEY_PANELS[2],
    ))]
    #[allow(non_snake_case)]
    fn wigley(
        L: f64,
        B: f64,
        T: f64,
        D: f64,
        nx: usize,
        nz_below: usize,
        nz_above: usize,
    ) -> PyResult<Self> {
        wrap(builtin::wigley(L, B, T, D, nx, nz_below, nz_above))
    }

    /// A horizontal circular cylinder, radius R and length L (m), axis along x at z = R.
    #[staticmethod]
    #[pyo3(signature = (
        R, L,
        n = builtin::CYLINDER_PANELS_AROUND,
        nx = builtin::CYLINDER_PANELS_ALONG,
    ))]
    #[allow(non_snake_case)]
    fn horizontal_cylinder(R: f64, L: f64, n: usize, nx: usize) -> PyResult<Self> {
        wrap(builtin::horizontal_cylinder(R, L, n, nx))
    }

    /// A vertical circular cylinder, radius R and height H (m).
    #[staticmethod]
    #[pyo3(signature = (
        R, H,
        n = builtin::CYLINDER_PANELS_AROUND,
        nz = builtin::CYLINDER_PANELS_ALONG,
    ))]
    #[allow(non_snake_case)]
    fn vertical_cylinder(R: f64, H: f64, n: usize, nz: usize) -> PyResult<Self> {
        wrap(builtin::vertical_cylinder(R, H, n, nz))
    }

    /// This hull damaged by lost buoyancy: `compartments` is a list of
    /// (Hull, permeability μ) pairs, each compartment inside the hull.
    fn with_lost_buoyancy(&self, compartments: Vec<(PyRef<'_, PyHull>, f64)>) -> PyResult<Self> {
        let comps = compartments
            .iter()
            .map(|(h, mu)| (h.inner.clone(), *mu))
            .collect();
        Ok(Self {
            inner: self
                .inner
                .clone()
                .with_lost_buoyancy(comps)
                .map_err(hydro_err)?,
        })
    }

    /// Total enclosed volume (m³).
    #[getter]
    fn volume(&self) -> f64 {
        self.inner.volume()
    }

    /// Centroid of the enclosed volume (m), as a numpy array.
    #[getter]
    fn centroid<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.inner.centroid().as_slice())
    }

    /// Number of triangles.
    #[getter]
    fn triangle_count(&self) -> usize {
        self.inner.triangle_count()
    }

    /// Warnings raised while checking the mesh.
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.inner.warnings().to_vec()
    }

    /// What the loading options did (scaling, welding, mirroring, caps).
    #[getter]
    fn notes(&self) -> Vec<String> {
        self.inner.notes().to_vec()
    }

    /// Bounding box as a 2×3 array [[xmin, ymin, zmin], [xmax, ymax, zmax]] (m).
    #[getter]
    fn bounds<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let (lo, hi) = self.inner.bounds();
        PyArray2::from_vec2(py, &[lo.as_slice().to_vec(), hi.as_slice().to_vec()]).expect("2×3")
    }

    /// Hydrostatics at the plane z = draft + x·tan(trim) + y·tan(heel) (m,
    /// degrees), or at the draughts `draft_aft`, `draft_fwd` at the
    /// perpendiculars (by default the hull's ends), as a dict, with the
    /// sectional area curve there at `stations` stations (by default
    /// [`capsize_hydro::form::DEFAULT_STATIONS`], as the CLI's `--stations`).
    #[pyo3(signature = (
        draft = None,
        heel = HydrostaticsSpec::default().heel_deg,
        trim = HydrostaticsSpec::default().trim_deg,
        kg = None,
        rho = HydrostaticsSpec::default().rho,
        *,
        draft_aft = None,
        draft_fwd = None,
        perpendiculars = None,
        stations = None,
    ))]
    #[allow(clippy::too_many_arguments)]
    fn hydrostatics<'py>(
        &self,
        py: Python<'py>,
        draft: Option<f64>,
        heel: f64,
        trim: f64,
        kg: Option<f64>,
        rho: f64,
        draft_aft: Option<f64>,
        draft_fwd: Option<f64>,
        perpendiculars: Option<[f64; 2]>,
        stations: Option<usize>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let spec = HydrostaticsSpec {
            draft_m: draft,
            drafts_m: None,
            draft_aft_m: draft_aft,
            draft_fwd_m: draft_fwd,
            perpendiculars_m: perpendiculars,
            heel_deg: heel,
            trim_deg: trim,
            kg_m: kg,
            stations: stations.unwrap_or(HydrostaticsSpec::default().stations),
            rho,
        };
        let r = py.detach(|| spec.run(&self.inner)).map_err(capsize_err)?;
        let (Some(h), curve) = (r.table.first(), r.sections) else {
            return Err(crate::errors::InputError::new_err("no waterplane"));
        };
        let d = to_py(py, h)?;
        if let Some(c) = curve {
            d.set_item("sectional_area_curve", to_py(py, &c)?)?;
        }
        Ok(d)
    }

    /// The free-floating equilibrium for a volume (m³) or displacement (t) and G, as a dict.
    #[pyo3(signature = (*, kg, volume=None, displacement=None, lcg=ShipLoading::DEFAULT_LCG_M, tcg=ShipLoading::DEFAULT_TCG_M, rho=HullSpec::default().rho))]
    #[allow(clippy::too_many_arguments)]
    fn equilibrium<'py>(
        &self,
        py: Python<'py>,
        kg: f64,
        volume: Option<f64>,
        displacement: Option<f64>,
        lcg: f64,
        tcg: f64,
        rho: f64,
    ) -> PyResult<Bound<'py, PyAny>> {
        let load = loading(volume, displacement, rho, kg, lcg, tcg)?;
        let e = py
            .detach(|| self.inner.equilibrium(&load, rho))
            .map_err(hydro_err)?;
        to_py(py, &e)
    }

    /// The table a roll model is built on: GZ every degree over 0–180° from
    /// the upright equilibrium, trim held (`axis="fixed"`) or free about
    /// `"x"`, `"y"`, `"z"`, as a dict: heel_deg and gz_m (numpy arrays),
    /// gm_m (GM_T there), axis and equilibrium. ValueError unless the loading
    /// floats upright and stable.
    #[pyo3(signature = (*, kg, volume=None, displacement=None, lcg=ShipLoading::DEFAULT_LCG_M, axis=axis_key(HELD_AXIS), rho=HullSpec::default().rho))]
    #[allow(clippy::too_many_arguments)]
    fn roll_table<'py>(
        &self,
        py: Python<'py>,
        kg: f64,
        volume: Option<f64>,
        displacement: Option<f64>,
        lcg: f64,
        axis: &str,
        rho: f64,
    ) -> PyResult<Bound<'py, PyAny>> {
        let r = self.ship_restoring(py, kg, volume, displacement, lcg, axis, rho)?;
        let t = &r.table;
        let d = pyo3::types::PyDict::new(py);
        d.set_item("heel_deg", PyArray1::from_slice(py, &t.heel_deg))?;
        d.set_item("gz_m", PyArray1::from_slice(py, &t.gz_m))?;
        d.set_item("gm_m", r.gm_m)?;
        d.set_item("slope_gm_m", r.slope_gm_m)?;
        d.set_item("phi_v_deg", r.phi_v_deg())?;
        d.set_item("gm_mismatch", &r.gm_mismatch)?;
        d.set_item("axis", to_py(py, &t.axis)?)?;
        d.set_item("equilibrium", to_py(py, &t.equilibrium)?)?;
        Ok(d.into_any())
    }

    /// The fixed-trim GZ curve over `heels` (deg, increasing) for a volume (m³) or
    /// displacement (t) and G; `trim` (deg) is held fixed (0 = level keel).
    #[pyo3(signature = (heels, *, kg, volume=None, displacement=None, lcg=ShipLoading::DEFAULT_LCG_M, tcg=ShipLoading::DEFAULT_TCG_M, trim=HydrostaticsSpec::default().trim_deg, rho=HullSpec::default().rho))]
    #[allow(clippy::too_many_arguments)]
    fn gz_curve(
        &self,
        py: Python<'_>,
        heels: Vec<f64>,
        kg: f64,
        volume: Option<f64>,
        displacement: Option<f64>,
        lcg: f64,
        tcg: f64,
        trim: f64,
        rho: f64,
    ) -> PyResult<PyGzCurve> {
        let load = loading(volume, displacement, rho, kg, lcg, tcg)?;
        let curve = py
            .detach(|| self.inner.gz_fixed_trim(&load, &heels, trim))
            .map_err(hydro_err)?;
        Ok(PyGzCurve { inner: curve })
    }

    /// The free-trim GZ curve balanced about `axis` ("fixed", "x", "y" or "z")
    /// over `heels` (deg); `initial_trim` θ0 (by default the trim of the
    /// upright waterplane, heel 0 and trim balanced; a given one within
    /// ±45°) and `azimuth` ψ in degrees.
    /// Unbalanced points have NaN in the arrays and False in `balanced`.
    #[pyo3(signature = (
        heels, *, kg,
        axis = axis_key(FREE_TRIM_AXIS),
        volume = None,
        displacement = None,
        lcg = ShipLoading::DEFAULT_LCG_M,
        tcg = ShipLoading::DEFAULT_TCG_M,
        initial_trim = None,
        azimuth = GzSpec::default().azimuth_deg,
        solver = solver_key(GzSpec::default().solver),
        rho = HullSpec::default().rho,
    ))]
    #[allow(clippy::too_many_arguments)]
    fn gz_free_trim(
        &self,
        py: Python<'_>,
        heels: Vec<f64>,
        kg: f64,
        axis: &str,
        volume: Option<f64>,
        displacement: Option<f64>,
        lcg: f64,
        tcg: f64,
        initial_trim: Option<f64>,
        azimuth: f64,
        solver: &str,
        rho: f64,
    ) -> PyResult<PyFreeTrimCurve> {
        let load = loading(volume, displacement, rho, kg, lcg, tcg)?;
        let spec = GzSpec {
            heels_deg: heels,
            axis: axis.parse().map_err(hydro_err)?,
            initial_trim_deg: initial_trim,
            azimuth_deg: azimuth,
            solver: solver.parse().map_err(hydro_err)?,
        };
        let curve = py
            .detach(|| spec.run(&self.inner, &load, rho))
            .map_err(capsize_err)?;
        Ok(PyFreeTrimCurve { inner: curve })
    }

    /// Azimuth scan at one heel (deg): l_e, GZ and l_d against the trim or
    /// twist (deg) over its range, and every balance root classified. A dict
    /// of numpy arrays plus `roots` (a list of dicts).
    #[pyo3(signature = (
        heel, *, kg,
        axis = axis_key(ScanSpec::default().axis),
        volume = None,
        displacement = None,
        lcg = ShipLoading::DEFAULT_LCG_M,
        tcg = ShipLoading::DEFAULT_TCG_M,
        initial_trim = None,
        azimuth = ScanSpec::default().azimuth_deg,
        steps = ScanSpec::default().steps,
        rho = HullSpec::default().rho,
    ))]
    #[allow(clippy::too_many_arguments)]
    fn azimuth_scan<'py>(
        &self,
        py: Python<'py>,
        heel: f64,
        kg: f64,
        axis: &str,
        volume: Option<f64>,
        displacement: Option<f64>,
        lcg: f64,
        tcg: f64,
        initial_trim: Option<f64>,
        azimuth: f64,
        steps: usize,
        rho: f64,
    ) -> PyResult<Bound<'py, PyAny>> {
        let load = loading(volume, displacement, rho, kg, lcg, tcg)?;
        let spec = ScanSpec {
            heel_deg: heel,
            axis: axis.parse().map_err(hydro_err)?,
            initial_trim_deg: initial_trim,
            azimuth_deg: azimuth,
            steps,
        };
        let scan = py
            .detach(|| spec.run(&self.inner, &load, rho))
            .map_err(capsize_err)?;
        let d = pyo3::types::PyDict::new(py);
        d.set_item("heel_deg", scan.heel_deg)?;
        d.set_item("trim_deg", PyArray1::from_slice(py, &scan.trim_deg))?;
        d.set_item("le_m", PyArray1::from_slice(py, &scan.le_m))?;
        d.set_item("gz_m", PyArray1::from_slice(py, &scan.gz_m))?;
        d.set_item("ld_mrad", PyArray1::from_slice(py, &scan.ld_mrad))?;
        d.set_item("roots", to_py(py, &scan.roots)?)?;
        Ok(d.into_any())
    }

    /// GM0 and the rest of the hydrostatics at the upright waterplane of a
    /// loading (heel 0, trim balanced), as a dict: GM_T there is KM − KG.
    #[pyo3(signature = (*, kg, volume=None, displacement=None, lcg=ShipLoading::DEFAULT_LCG_M, tcg=ShipLoading::DEFAULT_TCG_M, rho=HullSpec::default().rho))]
    #[allow(clippy::too_many_arguments)]
    fn upright<'py>(
        &self,
        py: Python<'py>,
        kg: f64,
        volume: Option<f64>,
        displacement: Option<f64>,
        lcg: f64,
        tcg: f64,
        rho: f64,
    ) -> PyResult<Bound<'py, PyAny>> {
        let load = loading(volume, displacement, rho, kg, lcg, tcg)?;
        let h = py
            .detach(|| self.inner.upright(&load, rho))
            .map_err(hydro_err)?;
        to_py(py, &h)
    }

    /// The IMO 2008 IS Code general criteria for a loading, judged on the
    /// GZ curve from the upright waterplane with GM0 taken upright; a dict
    /// with `criteria`, `pass`, `gm0_m`, `angle_of_loll_deg`, the curve.
    #[pyo3(signature = (*, kg, volume=None, displacement=None, lcg=ShipLoading::DEFAULT_LCG_M, axis=axis_key(CriteriaSpec::default().axis), flooding_angle=None, rho=HullSpec::default().rho))]
    #[allow(clippy::too_many_arguments)]
    fn criteria<'py>(
        &self,
        py: Python<'py>,
        kg: f64,
        volume: Option<f64>,
        displacement: Option<f64>,
        lcg: f64,
        axis: &str,
        flooding_angle: Option<f64>,
        rho: f64,
    ) -> PyResult<Bound<'py, PyAny>> {
        let load = loading(
            volume,
            displacement,
            rho,
            kg,
            lcg,
            ShipLoading::DEFAULT_TCG_M,
        )?;
        let spec = CriteriaSpec {
            axis: axis.parse().map_err(hydro_err)?,
            flooding_angle_deg: flooding_angle,
        };
        let r = py
            .detach(|| spec.run(&self.inner, &load, rho))
            .map_err(capsize_err)?;
        to_py(py, &r)
    }

    /// KN cross curves: a (len(volumes) × len(heels)) array of KN (m) at level keel.
    fn kn<'py>(
        &self,
        py: Python<'py>,
        volumes: Vec<f64>,
        heels: Vec<f64>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let spec = KnSpec {
            volumes_m3: Some(volumes),
            heels_deg: heels,
            ..KnSpec::default()
        };
        let kn: Vec<Vec<f64>> = py
            .detach(|| spec.run(&self.inner))
            .map_err(capsize_err)?
            .curves
            .into_iter()
            .map(|r| r.kn_m)
            .collect();
        PyArray2::from_vec2(py, &kn).map_err(|e| crate::errors::InputError::new_err(e.to_string()))
    }

    /// Rebuilds a pickled hull (the state of `__reduce__`).
    #[classmethod]
    fn _from_state(_cls: &Bound<'_, PyType>, state: &[u8]) -> PyResult<Self> {
        let st: HullState = crate::convert::from_state(state)?;
        Ok(Self {
            inner: st.build().map_err(hydro_err)?,
        })
    }

    /// Pickles the hull as its mesh and compartments (rebuilt bit for bit).
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        crate::convert::reduce(slf.as_any(), &HullState::of(&slf.get().inner))
    }

    fn __repr__(&self) -> String {
        format!(
            "Hull(triangles={}, volume={:.6} m³)",
            self.inner.triangle_count(),
            self.inner.volume()
        )
    }
}
