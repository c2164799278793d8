//! Hydrostatic properties at one waterplane: the submerged volume and its
//! centre, the wetted surface, and the waterplane's area, centre of
//! floatation and second moments, with the derived metacentric quantities.

use crate::error::{HydroError, Result};
use crate::hull::Hull;
use crate::math::{Mat3, Vec3};
use crate::waterplane::Waterplane;
use serde::Serialize;

pub use crate::submerged::Submerged;

impl Hull {
    /// The submerged state at `plane` (ship axes). Zero volume or zero
    /// waterplane are returned as they are; see [`Hull::hydrostatics`] for
    /// the checked version.
    pub fn submerged(&self, plane: &Waterplane) -> Submerged {
        let cut = self.cutter(plane);
        let intact = Submerged::from_sums(&self.sum_blocks(&cut), &cut, &self.origin(), plane);
        self.lost_compartments()
            .iter()
            .fold(intact, |s, (c, mu)| s.minus(&c.submerged(plane), *mu))
    }

    /// Hydrostatics at `plane` for water of density `rho` (t/m³), with the
    /// centre of gravity `g` if known (for GM, GM_L and MCT).
    ///
    /// Errors with [`HydroError::OutOfWater`] or
    /// [`HydroError::FullySubmerged`] when there is no waterplane.
    pub fn hydrostatics(
        &self,
        plane: &Waterplane,
        rho: f64,
        g: Option<Vec3>,
    ) -> Result<Hydrostatics> {
        crate::error::positive("density", rho)?;
        crate::error::finite("plane offset", plane.c)?;
        if !(plane.n.iter().all(|c| c.is_finite()) && (plane.n.norm() - 1.0).abs() < 1e-9) {
            return Err(HydroError::InvalidParameter {
                name: "plane normal",
                reason: format!("must be a finite unit vector, got {:?}", plane.n),
            });
        }
        if let Some(g) = g {
            self.check_g_near(&g)?;
            self.check_g_above_keel(&g)?;
        }
        let s = self.submerged(plane);
        // A density so large that ρ·∇ overflows is refused, not passed on as ∞.
        crate::error::finite("displacement ρ·∇ (t)", rho * s.volume)?;
        let mut h = Hydrostatics::from_submerged(&s, rho, g)?;
        h.form = self.form_coefficients(&s).ok();
        Ok(h)
    }
}

/// Hydrostatic particulars at one waterplane (SI units, ship axes).
#[derive(Debug, Clone, Serialize)]
pub struct Hydrostatics {
    /// Draught at the origin T0 (m), while |heel| < 90°.
    pub draft_m: Option<f64>,
    /// Heel φ (deg), the analytical angle.
    pub heel_deg: f64,
    /// Trim θ (deg), the analytical angle (positive by the bow).
    pub trim_deg: f64,
    /// Unit normal of the waterplane.
    pub normal: [f64; 3],
    /// Submerged volume V (m³).
    pub volume_m3: f64,
    /// Displacement Δ = ρV (t).
    pub displacement_t: f64,
    /// Centre of buoyancy B (m).
    pub cob_m: [f64; 3],
    /// Wetted surface (m²).
    pub wetted_surface_m2: f64,
    /// Waterplane area A_WL (m²).
    pub waterplane_area_m2: f64,
    /// Centre of floatation F (m).
    pub cof_m: [f64; 3],
    /// Waterline length along ξ (m).
    pub length_wl_m: f64,
    /// Waterline breadth along η (m).
    pub breadth_wl_m: f64,
    /// J_ξ = ∫η² dA about F (m⁴): transverse second moment.
    pub j_xi_m4: f64,
    /// J_η = ∫ξ² dA about F (m⁴): longitudinal second moment.
    pub j_eta_m4: f64,
    /// Product of inertia D = ∫ξη dA about F (m⁴).
    pub d_m4: f64,
    /// Principal second moments J_1 ≥ J_2 about F (m⁴).
    pub j_principal_m4: [f64; 2],
    /// Angle from ξ to the principal axis of J_1 (deg).
    pub principal_angle_deg: f64,
    /// Transverse metacentric radius BM_T = J_ξ/V (m).
    pub bmt_m: f64,
    /// Longitudinal metacentric radius BM_L = J_η/V (m).
    pub bml_m: f64,
    /// Height of the transverse metacentre above the keel plane z = 0,
    /// KM = z of (B + BM_T·n) (m).
    pub km_m: f64,
    /// Height of the longitudinal metacentre above z = 0 (m).
    pub kml_m: f64,
    /// GM_T = BM_T − (G − B)·n (m), when G is given.
    pub gmt_m: Option<f64>,
    /// GM_L = BM_L − (G − B)·n (m), when G is given.
    pub gml_m: Option<f64>,
    /// The free-surface reduction of GM_T, η·T·η = ΣFSM/Δ at small heel
    /// (m; zero without liquids), already taken off `gmt_m`.
    pub free_surface_t_m: f64,
    /// The free-surface reduction of GM_L, ξ·T·ξ (m), taken off `gml_m`.
    pub free_surface_l_m: f64,
    /// Tonnes per centimetre immersion ρ·A_WL/100 (t/cm).
    pub tpc_t_per_cm: f64,
    /// Moment to change trim 1 cm, Δ·GM_L/(100·L_WL) (t·m/cm), when G is given.
    pub mct1cm_tm_per_cm: Option<f64>,
    /// The form coefficients C_B, C_M, C_P, C_WP on L_WL, B_WL and the
    /// depth T ([`crate::form`]); from [`Hull::hydrostatics`], none where
    /// they do not exist or only the submerged state was known.
    pub form: Option<crate::form::FormCoefficients>,
    /// The hydrostatic stiffness matrix (heave, roll, pitch) about the foot
    /// of the ship's origin on the waterplane ([`crate::form`]), when G is
    /// given.
    pub stiffness: Option<crate::form::Stiffness>,
}

/// The particulars of one waterplane as a row of a table over draughts
/// (`capsize hydrostatics --csv`): `None` is an empty cell.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HydrostaticsRow {
    /// Draught at the origin T0 (m).
    pub draft_m: Option<f64>,
    /// Submerged volume V (m³).
    pub volume_m3: f64,
    /// Displacement Δ (t).
    pub displacement_t: f64,
    /// LCB: x of the centre of buoyancy (m).
    pub lcb_m: f64,
    /// KB: z of the centre of buoyancy (m).
    pub kb_m: f64,
    /// Waterplane area A_WL (m²).
    pub waterplane_area_m2: f64,
    /// LCF: x of the centre of floatation (m).
    pub lcf_m: f64,
    /// BM_T (m).
    pub bmt_m: f64,
    /// BM_L (m).
    pub bml_m: f64,
    /// KM_T (m).
    pub km_m: f64,
    /// TPC (t/cm).
    pub tpc_t_per_cm: f64,
    /// Wetted surface (m²).
    pub wetted_surface_m2: f64,
    /// GM_T (m), when G is given.
    pub gmt_m: Option<f64>,
    /// MCT 1 cm (t·m/cm), when G is given.
    pub mct1cm_tm_per_cm: Option<f64>,
    /// Block coefficient C_B.
    pub c_b: Option<f64>,
    /// Midship coefficient C_M.
    pub c_m: Option<f64>,
    /// Prismatic coefficient C_P.
    pub c_p: Option<f64>,
    /// Waterplane coefficient C_WP.
    pub c_wp: Option<f64>,
}

impl Hydrostatics {
    /// The particulars as a row of a table over draughts.
    pub fn row(&self) -> HydrostaticsRow {
        HydrostaticsRow {
            draft_m: self.draft_m,
            volume_m3: self.volume_m3,
            displacement_t: self.displacement_t,
            lcb_m: self.cob_m[0],
            kb_m: self.cob_m[2],
            waterplane_area_m2: self.waterplane_area_m2,
            lcf_m: self.cof_m[0],
            bmt_m: self.bmt_m,
            bml_m: self.bml_m,
            km_m: self.km_m,
            tpc_t_per_cm: self.tpc_t_per_cm,
            wetted_surface_m2: self.wetted_surface_m2,
            gmt_m: self.gmt_m,
            mct1cm_tm_per_cm: self.mct1cm_tm_per_cm,
            c_b: self.form.map(|f| f.c_b),
            c_m: self.form.map(|f| f.c_m),
            c_p: self.form.map(|f| f.c_p),
            c_wp: self.form.map(|f| f.c_wp),
        }
    }

    /// Derives the particulars from a submerged state.
    pub fn from_submerged(s: &Submerged, rho: f64, g: Option<Vec3>) -> Result<Self> {
        Self::from_submerged_with(s, rho, g, &Mat3::zeros())
    }

    /// As [`Hydrostatics::from_submerged`], with liquids whose free surfaces
    /// move G by dG = −T·dn (see [`crate::tank`]): GM_T and GM_L lose
    /// η·T·η and ξ·T·ξ.
    pub fn from_submerged_with(s: &Submerged, rho: f64, g: Option<Vec3>, t: &Mat3) -> Result<Self> {
        if s.volume <= 0.0 {
            return Err(HydroError::OutOfWater);
        }
        // A plane on the deck is the limit from below (its faces count as
        // dry), with the deck as waterplane; only a plane clear above the
        // hull leaves none.
        if s.area <= 0.0 {
            return Err(HydroError::FullySubmerged);
        }
        let n = s.plane.n;
        let (phi, theta) = Waterplane::angles_of(&n);
        // Inverted is 180°, not −180°.
        let phi = if phi <= -std::f64::consts::PI + 1e-12 {
            std::f64::consts::PI
        } else {
            phi
        };
        let bmt = s.j_xi / s.volume;
        let bml = s.j_eta / s.volume;
        let bg_n = g.map(|g| (g - s.cob).dot(&n));
        let (fs_t, fs_l) = (s.eta.dot(&(t * s.eta)), s.xi.dot(&(t * s.xi)));
        let gml = bg_n.map(|bg| bml - bg - fs_l);
        let (j1, j2, gamma) = s.principal();
        let displacement = rho * s.volume;
        Ok(Self {
            draft_m: s.plane.draft_at_origin(),
            heel_deg: phi.to_degrees(),
            trim_deg: theta.to_degrees(),
            normal: n.into(),
            volume_m3: s.volume,
            displacement_t: displacement,
            cob_m: s.cob.into(),
            wetted_surface_m2: s.wetted,
            waterplane_area_m2: s.area,
            cof_m: s.cof.into(),
            length_wl_m: s.length_wl,
            breadth_wl_m: s.breadth_wl,
            j_xi_m4: s.j_xi,
            j_eta_m4: s.j_eta,
            d_m4: s.d,
            j_principal_m4: [j1, j2],
            principal_angle_deg: gamma.to_degrees(),
            bmt_m: bmt,
            bml_m: bml,
            km_m: (s.cob + n * bmt).z,
            kml_m: (s.cob + n * bml).z,
            gmt_m: bg_n.map(|bg| bmt - bg - fs_t),
            gml_m: gml,
            free_surface_t_m: fs_t,
            free_surface_l_m: fs_l,
            tpc_t_per_cm: rho * s.area / 100.0,
            mct1cm_tm_per_cm: gml.map(|gml| displacement * gml / (100.0 * s.length_wl)),
            form: None,
            stiffness: g.map(|g| crate::form::Stiffness::of(s, rho, &g, t, &Vec3::zeros())),
        })
    }
}
