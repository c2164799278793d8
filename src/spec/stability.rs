//! The hull commands' requests, as `capsize hydrostatics`, `gz`, `kn`,
//! `scan` and `criteria` and Python's `Hull` methods spell them:
//! [`HydrostaticsSpec`] (one waterplane or a table over drafts, with the
//! sectional area curve), [`GzSpec`] (the GZ curve, trim held or free about
//! a reference axis), [`ScanSpec`] (the azimuth scan at one heel),
//! [`KnSpec`] (the KN cross curves) and [`CriteriaSpec`] (IS Code 2.2).
//! The hull and ρ come from a [`super::HullSpec`], the loading from a
//! [`crate::ShipLoading`].

use super::trim::initial_trim_deg;
use crate::error::{CapsizeError, Result};
use crate::ranges::parse_range;
use capsize_hydro::criteria::CriteriaReport;
use capsize_hydro::form::{DEFAULT_STATIONS, SectionalAreaCurve};
use capsize_hydro::free_trim::{AzimuthScan, BalanceSolver};
use capsize_hydro::math::Vec3;
use capsize_hydro::{Axis, FreeTrimCurve, GzCurve, Hull, Hydrostatics, Loading, Orientation};
use capsize_hydro::{RHO_SEA, Waterplane};
use serde::{Deserialize, Serialize};

/// The default heels of a GZ curve (deg): every degree to 90°.
pub const DEFAULT_GZ_HEELS: &str = "0:90:1";
/// The default heels of the KN cross curves (deg): every 10° to 90°.
pub const DEFAULT_KN_HEELS: &str = "0:90:10";
/// The default number of trims of an azimuth scan over its range.
pub const DEFAULT_SCAN_STEPS: usize = 360;
/// The default reference axis of a free-trim request (a free-trim GZ
/// curve in Python, an azimuth scan): z', the initial waterplane, whose
/// curve is the curve of minimum stability.
pub const FREE_TRIM_AXIS: Axis = Axis::Z;
/// The default reference axis of `capsize gz` and the criteria: the trim
/// held ([`crate::ship::DEFAULT_AXIS`]).
pub const HELD_AXIS: Axis = crate::ship::DEFAULT_AXIS;

impl crate::ShipLoading {
    /// The default LCG (m): G at x = 0, as the ship file's `lcg_m`
    /// defaults.
    pub const DEFAULT_LCG_M: f64 = 0.0;
    /// The default TCG (m): G on the centreplane.
    pub const DEFAULT_TCG_M: f64 = 0.0;
}

/// The axis as the CLI, Python and the ship file spell it (its serde
/// name): `fixed`, `x`, `y` or `z`.
pub const fn axis_key(a: Axis) -> &'static str {
    match a {
        Axis::Fixed => "fixed",
        Axis::X => "x",
        Axis::Y => "y",
        Axis::Z => "z",
    }
}

/// The free-trim solver as the CLI and Python spell it: `newton` or
/// `krylov`.
pub const fn solver_key(s: BalanceSolver) -> &'static str {
    match s {
        BalanceSolver::Newton => "newton",
        BalanceSolver::Krylov => "krylov",
    }
}

/// The axes of `--axis`: one axis, or `all` (the trim held, then x', y
/// and z').
pub fn axes(s: &str) -> Result<Vec<Axis>> {
    if s == "all" {
        Ok(vec![Axis::Fixed, Axis::X, Axis::Y, Axis::Z])
    } else {
        Ok(vec![s.parse()?])
    }
}

/// `s` parsed as a range, or empty if it does not parse (for the
/// defaults, which do).
fn default_range(s: &str) -> Vec<f64> {
    parse_range(s).unwrap_or_default()
}

fn bad(name: &'static str, reason: impl Into<String>) -> CapsizeError {
    CapsizeError::InvalidParameter {
        name,
        reason: reason.into(),
    }
}

/// Hydrostatics at one waterplane (by its draught T0 at the origin, heel
/// and trim, or by the draughts T_A, T_F at the perpendiculars) with its
/// sectional area curve, or a table over drafts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct HydrostaticsSpec {
    /// The draught at the origin T0 (m).
    pub draft_m: Option<f64>,
    /// A table over these drafts T0 (m), in place of one waterplane.
    pub drafts_m: Option<Vec<f64>>,
    /// The draught at the aft perpendicular T_A (m, up from the hull's
    /// lowest point), with `draft_fwd_m`; the trim follows from them.
    pub draft_aft_m: Option<f64>,
    /// The draught at the forward perpendicular T_F (m).
    pub draft_fwd_m: Option<f64>,
    /// The perpendiculars [aft, forward] (x, m) of the draughts; `None`
    /// for the hull's ends.
    pub perpendiculars_m: Option<[f64; 2]>,
    /// Heel φ (deg, positive to port).
    pub heel_deg: f64,
    /// Trim θ (deg, positive by the bow); not with draughts.
    pub trim_deg: f64,
    /// KG (m), for GM_T, GM_L, MCT 1 cm and the stiffness.
    pub kg_m: Option<f64>,
    /// Stations of the sectional area curve at one waterplane.
    pub stations: usize,
    /// Water density ρ (t/m³).
    pub rho: f64,
}

impl Default for HydrostaticsSpec {
    /// No waterplane (give one), upright and level, no KG,
    /// [`DEFAULT_STATIONS`] stations, sea water.
    fn default() -> Self {
        Self {
            draft_m: None,
            drafts_m: None,
            draft_aft_m: None,
            draft_fwd_m: None,
            perpendiculars_m: None,
            heel_deg: 0.0,
            trim_deg: 0.0,
            kg_m: None,
            stations: DEFAULT_STATIONS,
            rho: RHO_SEA,
        }
    }
}

/// A waterplane of a [`HydrostaticsSpec`] and how it was given, for
/// messages (`at draft 5 m`).
#[derive(Debug, Clone)]
pub struct LabeledPlane {
    /// The waterplane.
    pub plane: Waterplane,
    /// `at draft T m` or `at draughts T_A …, T_F …`.
    pub label: String,
}

/// The hydrostatics of a [`HydrostaticsSpec`].
#[derive(Debug, Clone, Serialize)]
pub struct HydrostaticsTable {
    /// One row per waterplane (one unless a table over drafts).
    pub table: Vec<Hydrostatics>,
    /// The sectional area curve at the one waterplane (none for a table).
    pub sections: Option<SectionalAreaCurve>,
}

impl HydrostaticsSpec {
    /// Whether this is a table over drafts.
    pub fn is_table(&self) -> bool {
        self.drafts_m.is_some()
    }

    /// The waterplanes asked for: exactly one of a draught T0, a list of
    /// drafts or both draughts T_A and T_F (then with no trim).
    pub fn planes(&self, hull: &Hull) -> Result<Vec<LabeledPlane>> {
        let one = |t: f64| -> Result<LabeledPlane> {
            Ok(LabeledPlane {
                plane: Waterplane::from_draft_heel_trim(t, self.heel_deg, self.trim_deg)?,
                label: format!("at draft {t} m"),
            })
        };
        match (
            &self.drafts_m,
            self.draft_m,
            self.draft_aft_m,
            self.draft_fwd_m,
        ) {
            (Some(ts), None, None, None) => ts.iter().map(|&t| one(t)).collect(),
            (None, Some(t), None, None) => Ok(vec![one(t)?]),
            (None, None, Some(ta), Some(tf)) if self.trim_deg == 0.0 => Ok(vec![LabeledPlane {
                plane: hull.plane_from_draughts(self.perpendiculars_m, ta, tf, self.heel_deg)?,
                label: format!("at draughts T_A {ta} m, T_F {tf} m"),
            }]),
            _ => Err(bad(
                "waterplane",
                "give draft (with heel, trim) or both draft_aft and draft_fwd (with heel; the trim follows from them)",
            )),
        }
    }

    /// The hydrostatics at one of its planes.
    pub fn at(&self, hull: &Hull, plane: &Waterplane) -> Result<Hydrostatics> {
        let g = self.kg_m.map(|kg| Vec3::new(0.0, 0.0, kg));
        Ok(hull.hydrostatics(plane, self.rho, g)?)
    }

    /// The sectional area curve at `plane` at [`HydrostaticsSpec::stations`].
    pub fn sections(&self, hull: &Hull, plane: &Waterplane) -> Result<SectionalAreaCurve> {
        Ok(hull.sectional_area_curve(plane, self.stations)?)
    }

    /// The hydrostatics of every plane and, at one plane, its sectional
    /// area curve.
    pub fn run(&self, hull: &Hull) -> Result<HydrostaticsTable> {
        let planes = self.planes(hull)?;
        let table = planes
            .iter()
            .map(|p| self.at(hull, &p.plane))
            .collect::<Result<Vec<_>>>()?;
        let sections = match (self.is_table(), planes.first()) {
            (false, Some(p)) => Some(self.sections(hull, &p.plane)?),
            _ => None,
        };
        Ok(HydrostaticsTable { table, sections })
    }
}

/// The righting-arm curve GZ(φ) of a loading: trim held (at the initial
/// trim θ0) or balanced about a free-trim reference axis.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GzSpec {
    /// Heel angles φ (deg).
    pub heels_deg: Vec<f64>,
    /// The reference axis (the trim held by default).
    pub axis: Axis,
    /// The initial trim θ0 (deg, within ±45°); `None` for the trim of the
    /// upright waterplane ([`initial_trim_deg`]). With the trim held, the
    /// trim held.
    pub initial_trim_deg: Option<f64>,
    /// Azimuth ψ of the wind screen (deg).
    pub azimuth_deg: f64,
    /// The free-trim solver.
    pub solver: BalanceSolver,
}

impl Default for GzSpec {
    /// [`DEFAULT_GZ_HEELS`], the trim held at the upright trim, ψ = 0,
    /// Newton.
    fn default() -> Self {
        Self {
            heels_deg: default_range(DEFAULT_GZ_HEELS),
            axis: HELD_AXIS,
            initial_trim_deg: None,
            azimuth_deg: 0.0,
            solver: BalanceSolver::default(),
        }
    }
}

impl GzSpec {
    /// The initial trim θ0 (deg) of `load` in water of density `rho`.
    pub fn theta0_deg(&self, hull: &Hull, load: &Loading, rho: f64) -> Result<f64> {
        initial_trim_deg(self.initial_trim_deg, hull, load, rho)
    }

    /// The orientation of the free-trim balance about `axis` at θ0 (deg).
    pub fn orientation(&self, axis: Axis, theta0_deg: f64) -> Result<Orientation> {
        if !self.azimuth_deg.is_finite() {
            return Err(bad(
                "azimuth (deg)",
                format!("must be finite, got {}", self.azimuth_deg),
            ));
        }
        Ok(Orientation {
            axis,
            theta0: theta0_deg.to_radians(),
            psi: self.azimuth_deg.to_radians(),
        })
    }

    /// The curve with the trim held at θ0 (deg).
    pub fn fixed(&self, hull: &Hull, load: &Loading, theta0_deg: f64) -> Result<GzCurve> {
        Ok(hull.gz_fixed_trim(load, &self.heels_deg, theta0_deg)?)
    }

    /// The free-trim curve about `axis` from θ0 (deg).
    pub fn free(
        &self,
        hull: &Hull,
        load: &Loading,
        axis: Axis,
        theta0_deg: f64,
    ) -> Result<FreeTrimCurve> {
        let o = self.orientation(axis, theta0_deg)?;
        Ok(hull.gz_free_trim_with(load, &self.heels_deg, &o, self.solver)?)
    }

    /// The free-trim curve about [`GzSpec::axis`] (which may be
    /// [`Axis::Fixed`]: the balanced curve with the trim held), θ0 from
    /// [`GzSpec::theta0_deg`].
    pub fn run(&self, hull: &Hull, load: &Loading, rho: f64) -> Result<FreeTrimCurve> {
        let theta0 = self.theta0_deg(hull, load, rho)?;
        self.free(hull, load, self.axis, theta0)
    }
}

/// The azimuth scan at one heel: l_e, GZ and l_d against the trim (or
/// twist) over its range, and every balance root classified.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ScanSpec {
    /// The heel φ (deg).
    pub heel_deg: f64,
    /// The reference axis ([`FREE_TRIM_AXIS`] by default).
    pub axis: Axis,
    /// The initial trim θ0 (deg); `None` for the upright trim.
    pub initial_trim_deg: Option<f64>,
    /// Azimuth ψ (deg).
    pub azimuth_deg: f64,
    /// Trims over the range.
    pub steps: usize,
}

impl Default for ScanSpec {
    /// Upright, about z', θ0 the upright trim, ψ = 0,
    /// [`DEFAULT_SCAN_STEPS`] steps.
    fn default() -> Self {
        Self {
            heel_deg: 0.0,
            axis: FREE_TRIM_AXIS,
            initial_trim_deg: None,
            azimuth_deg: 0.0,
            steps: DEFAULT_SCAN_STEPS,
        }
    }
}

impl ScanSpec {
    /// The orientation of the scan (θ0 from [`initial_trim_deg`]).
    pub fn orientation(&self, hull: &Hull, load: &Loading, rho: f64) -> Result<Orientation> {
        let gz = GzSpec {
            initial_trim_deg: self.initial_trim_deg,
            azimuth_deg: self.azimuth_deg,
            ..GzSpec::default()
        };
        let theta0 = gz.theta0_deg(hull, load, rho)?;
        gz.orientation(self.axis, theta0)
    }

    /// The scan of `load` in the orientation `o` ([`ScanSpec::orientation`]).
    pub fn scan(&self, hull: &Hull, load: &Loading, o: &Orientation) -> Result<AzimuthScan> {
        Ok(hull.azimuth_scan(load, self.heel_deg, o, self.steps)?)
    }

    /// The scan of `load` in water of density `rho`.
    pub fn run(&self, hull: &Hull, load: &Loading, rho: f64) -> Result<AzimuthScan> {
        let o = self.orientation(hull, load, rho)?;
        self.scan(hull, load, &o)
    }
}

/// The KN cross curves at level keel: KN(V, φ) for displacement volumes
/// (or masses, in water of density ρ) and heels.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct KnSpec {
    /// The displacement volumes (m³); or give `masses_t`.
    pub volumes_m3: Option<Vec<f64>>,
    /// The displacement masses (t), V = m/ρ.
    pub masses_t: Option<Vec<f64>>,
    /// The heels (deg).
    pub heels_deg: Vec<f64>,
    /// Water density ρ (t/m³).
    pub rho: f64,
}

impl Default for KnSpec {
    /// No displacements (give them), [`DEFAULT_KN_HEELS`], sea water.
    fn default() -> Self {
        Self {
            volumes_m3: None,
            masses_t: None,
            heels_deg: default_range(DEFAULT_KN_HEELS),
            rho: RHO_SEA,
        }
    }
}

/// One displacement's KN row.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct KnRow {
    /// V (m³).
    pub volume_m3: f64,
    /// Δ = ρ·V (t).
    pub displacement_t: f64,
    /// KN at each heel (m).
    pub kn_m: Vec<f64>,
}

/// The KN cross curves ([`KnSpec::run`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct KnTable {
    /// The heels (deg).
    pub heels_deg: Vec<f64>,
    /// A row per displacement.
    pub curves: Vec<KnRow>,
}

/// One displacement of the KN table as a row: V, then KN (m) at each heel
/// h as `kn_<h>_deg_m` (h as given).
#[derive(Debug, Clone, PartialEq)]
pub struct KnTableRow {
    /// V (m³).
    pub volume_m3: f64,
    /// (heel (deg), KN (m)) at each heel.
    pub kn_m: Vec<(f64, f64)>,
}

impl Serialize for KnTableRow {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut m = s.serialize_map(Some(1 + self.kn_m.len()))?;
        m.serialize_entry("volume_m3", &self.volume_m3)?;
        for (h, kn) in &self.kn_m {
            m.serialize_entry(&format!("kn_{h}_deg_m"), kn)?;
        }
        m.end()
    }
}

impl KnTable {
    /// The table as rows, one per displacement.
    pub fn rows(&self) -> Vec<KnTableRow> {
        self.curves
            .iter()
            .map(|r| KnTableRow {
                volume_m3: r.volume_m3,
                kn_m: self
                    .heels_deg
                    .iter()
                    .copied()
                    .zip(r.kn_m.iter().copied())
                    .collect(),
            })
            .collect()
    }
}

impl KnSpec {
    /// The displacement volumes (m³): as given, or the masses over ρ.
    pub fn volumes(&self) -> Result<Vec<f64>> {
        match (&self.volumes_m3, &self.masses_t) {
            (Some(v), None) => Ok(v.clone()),
            (None, Some(m)) => {
                crate::error::positive("water density rho (t/m^3)", self.rho)?;
                Ok(m.iter().map(|m| m / self.rho).collect())
            }
            _ => Err(bad(
                "displacements",
                "give the volumes (m³) or the masses (t), one of them",
            )),
        }
    }

    /// The cross curves.
    pub fn run(&self, hull: &Hull) -> Result<KnTable> {
        let volumes = self.volumes()?;
        let kn = hull.kn_curves(&volumes, &self.heels_deg)?;
        Ok(KnTable {
            heels_deg: self.heels_deg.clone(),
            curves: volumes
                .iter()
                .zip(kn)
                .map(|(&v, kn_m)| KnRow {
                    volume_m3: v,
                    displacement_t: v * self.rho,
                    kn_m,
                })
                .collect(),
        })
    }
}

/// The IMO 2008 IS Code general criteria (Part A 2.2) of a loading.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CriteriaSpec {
    /// The GZ curve's reference axis (the trim held by default).
    pub axis: Axis,
    /// The downflooding angle θf (deg), if any.
    pub flooding_angle_deg: Option<f64>,
}

impl Default for CriteriaSpec {
    /// The trim held, no downflooding angle.
    fn default() -> Self {
        Self {
            axis: HELD_AXIS,
            flooding_angle_deg: None,
        }
    }
}

impl CriteriaSpec {
    /// The criteria of `load` in water of density `rho`.
    pub fn run(&self, hull: &Hull, load: &Loading, rho: f64) -> Result<CriteriaReport> {
        Ok(hull.imo_criteria(load, rho, self.axis, self.flooding_angle_deg)?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn boxed() -> Hull {
        Hull::from_spec_or_path("box:L=10,B=4,D=3").unwrap()
    }

    #[test]
    fn defaults_agree_between_serde_and_default() {
        assert_eq!(
            serde_json::from_str::<GzSpec>("{}").unwrap(),
            GzSpec::default()
        );
        assert_eq!(
            serde_json::from_str::<ScanSpec>("{}").unwrap(),
            ScanSpec::default()
        );
        assert_eq!(
            serde_json::from_str::<KnSpec>("{}").unwrap(),
            KnSpec::default()
        );
        assert_eq!(
            serde_json::from_str::<HydrostaticsSpec>("{}").unwrap(),
            HydrostaticsSpec::default()
        );
        // The default ranges are the strings' values: 91 heels 0, 1, …, 90
        // and 10 heels 0, 10, …, 90.
        let h = GzSpec::default().heels_deg;
        assert_eq!(h.len(), 91);
        assert!(h.iter().enumerate().all(|(k, &v)| v == k as f64));
        let k = KnSpec::default().heels_deg;
        assert_eq!(k, (0..10).map(|i| 10.0 * f64::from(i)).collect::<Vec<_>>());
        // The loading's defaults are the ship file's.
        let l: crate::ShipLoading = toml::from_str("kg_m = 1.0\nvolume_m3 = 5.0").unwrap();
        assert_eq!(
            (l.lcg_m, l.tcg_m),
            (
                crate::ShipLoading::DEFAULT_LCG_M,
                crate::ShipLoading::DEFAULT_TCG_M
            )
        );
        // The keys round-trip through the axis's and the solver's parsers.
        for a in [Axis::Fixed, Axis::X, Axis::Y, Axis::Z] {
            assert_eq!(axis_key(a).parse::<Axis>().unwrap(), a);
            assert_eq!(
                serde_json::to_string(&a).unwrap(),
                format!("\"{}\"", axis_key(a))
            );
        }
        for s in [BalanceSolver::Newton, BalanceSolver::Krylov] {
            assert_eq!(solver_key(s).parse::<BalanceSolver>().unwrap(), s);
        }
        assert_eq!(axes("all").unwrap().len(), 4);
        assert!(axes("w").is_err());
    }

    #[test]
    fn one_waterplane_is_asked_for_exactly() {
        let hull = boxed();
        let none = HydrostaticsSpec::default();
        assert!(matches!(
            none.planes(&hull),
            Err(CapsizeError::InvalidParameter { .. })
        ));
        let both = HydrostaticsSpec {
            draft_m: Some(1.0),
            drafts_m: Some(vec![1.0, 2.0]),
            ..HydrostaticsSpec::default()
        };
        assert!(both.planes(&hull).is_err());
        let trimmed_draughts = HydrostaticsSpec {
            draft_aft_m: Some(1.0),
            draft_fwd_m: Some(1.2),
            trim_deg: 1.0,
            ..HydrostaticsSpec::default()
        };
        assert!(trimmed_draughts.planes(&hull).is_err());
        let only_aft = HydrostaticsSpec {
            draft_aft_m: Some(1.0),
            ..HydrostaticsSpec::default()
        };
        assert!(only_aft.planes(&hull).is_err());
    }

    #[test]
    fn the_box_at_level_draughts_is_the_box_at_its_draft() {
        // 10 × 4 × 3 box, keel at z = 0: T_A = T_F = 1.5 m is the plane
        // z = 1.5, volume L·B·T = 60 m³, the same bits as draft 1.5 m.
        let hull = boxed();
        let by_draft = HydrostaticsSpec {
            draft_m: Some(1.5),
            kg_m: Some(1.0),
            ..HydrostaticsSpec::default()
        }
        .run(&hull)
        .unwrap();
        let by_draughts = HydrostaticsSpec {
            draft_aft_m: Some(1.5),
            draft_fwd_m: Some(1.5),
            kg_m: Some(1.0),
            ..HydrostaticsSpec::default()
        }
        .run(&hull)
        .unwrap();
        let v = by_draft.table[0].volume_m3;
        assert!((v - 60.0).abs() < 1e-9, "{v}");
        assert!((by_draughts.table[0].volume_m3 - v).abs() < 1e-9);
        // The sectional area curve of the box is B·T at every station.
        let s = by_draft.sections.unwrap();
        assert_eq!(s.area_m2.len(), DEFAULT_STATIONS);
        assert!(s.area_m2.iter().all(|a| (a - 6.0).abs() < 1e-9), "{s:?}");
        // A table has no sections.
        let t = HydrostaticsSpec {
            drafts_m: Some(vec![1.0, 2.0]),
            ..HydrostaticsSpec::default()
        }
        .run(&hull)
        .unwrap();
        assert_eq!(t.table.len(), 2);
        assert!(t.sections.is_none());
    }

    #[test]
    fn kn_by_mass_is_kn_by_volume() {
        let hull = boxed();
        let by_v = KnSpec {
            volumes_m3: Some(vec![40.0, 60.0]),
            heels_deg: vec![0.0, 20.0],
            rho: 1.0,
            ..KnSpec::default()
        };
        let by_m = KnSpec {
            volumes_m3: None,
            masses_t: Some(vec![41.0, 61.5]),
            rho: 1.025,
            ..by_v.clone()
        };
        let (a, b) = (by_v.run(&hull).unwrap(), by_m.run(&hull).unwrap());
        for (ra, rb) in a.curves.iter().zip(&b.curves) {
            assert!((ra.volume_m3 - rb.volume_m3).abs() < 1e-12);
            assert!((rb.displacement_t - 1.025 * rb.volume_m3).abs() < 1e-12);
            // KN at 0° is 0 for a hull symmetric about y = 0.
            assert!(ra.kn_m[0].abs() < 1e-12, "{:?}", ra.kn_m);
            for (x, y) in ra.kn_m.iter().zip(&rb.kn_m) {
                assert!((x - y).abs() < 1e-9, "{x} {y}");
            }
        }
        assert!(
            KnSpec {
                volumes_m3: Some(vec![40.0]),
                masses_t: Some(vec![40.0]),
                ..KnSpec::default()
            }
            .run(&hull)
            .is_err()
        );
        assert!(KnSpec::default().run(&hull).is_err());
    }

    #[test]
    fn the_gz_and_scan_specs_check_the_trim_and_azimuth() {
        let hull = boxed();
        let load = Loading::from_volume(60.0, Vec3::new(0.0, 0.0, 1.0)).unwrap();
        let far = GzSpec {
            initial_trim_deg: Some(50.0),
            ..GzSpec::default()
        };
        assert!(far.run(&hull, &load, 1.025).is_err());
        let nan = GzSpec {
            azimuth_deg: f64::NAN,
            heels_deg: vec![0.0, 10.0],
            axis: Axis::Z,
            ..GzSpec::default()
        };
        assert!(nan.run(&hull, &load, 1.025).is_err());
        // A free-trim curve of the symmetric box about y: GZ(0) = 0 and the
        // balanced curve agrees with the trim held at level keel (the box
        // does not trim as it heels).
        let y = GzSpec {
            heels_deg: vec![0.0, 10.0, 20.0],
            axis: Axis::Y,
            ..GzSpec::default()
        };
        let free = y.run(&hull, &load, 1.025).unwrap();
        let held = y.fixed(&hull, &load, 0.0).unwrap();
        assert!(free.points[0].gz_m.unwrap().abs() < 1e-9);
        for (f, h) in free.points.iter().zip(&held.points) {
            assert!((f.gz_m.unwrap() - h.gz_m).abs() < 1e-6, "{f:?} {h:?}");
        }
        let scan = ScanSpec {
            heel_deg: 10.0,
            steps: 2,
            initial_trim_deg: Some(-46.0),
            ..ScanSpec::default()
        };
        assert!(scan.run(&hull, &load, 1.025).is_err());
    }
}
