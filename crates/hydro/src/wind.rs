//! Wind heeling levers of the 2008 IS Code, Part A 2.3.2:
//!
//! ```text
//! lw1 = P·A·Z / (1000·g·Δ)   (m)     steady wind
//! lw2 = 1.5·lw1              (m)     gust
//! ```
//!
//! with P the wind pressure (504 Pa unrestricted), A the projected lateral
//! area above the waterline (m²), Z the height of its centre above the
//! centre of the underwater lateral area, or approximately above half the
//! mean draught (m), Δ the displacement (t) and g = 9.81 m/s² as the Code
//! prints it (not the project's standard g = 9.80665 m/s²).
//!
//! The windage is a [`WindProfile`]: a polygon of (x, z) points in the
//! centreplane, clipped exactly at the waterline, or an area with its
//! centroid height as given. The underwater lateral area and its centre
//! come from the hull mesh ([`Hull::lateral_centre`]).

use crate::error::{HydroError, Result, finite, positive};
use crate::hull::Hull;
use crate::waterplane::Waterplane;
use serde::{Deserialize, Serialize};

/// The wind pressure of the Code for unrestricted service, P = 504 Pa.
pub const P_UNRESTRICTED_PA: f64 = 504.0;

/// c_a (Pa per (m/s)²): the wind pressure P = c_a·U² of a mean wind U,
/// the Code's 504 Pa at its 26 m/s wind (½·ρ_air·C·U² with ½·ρ_air·C ≈
/// 0.746).
pub const PRESSURE_PER_U2: f64 = P_UNRESTRICTED_PA / (26.0 * 26.0);

/// The gravity of the Code's lever formula, g = 9.81 m/s² (as printed in
/// 2.3.2; elsewhere the project uses 9.80665).
pub const G_CODE: f64 = 9.81;

/// The windage: the projected lateral area of the ship and its deck cargo.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum WindProfile {
    /// A closed polygon of (x, z) points (m) in the centreplane, in either
    /// orientation, not closed explicitly (the last point joins the first).
    /// It may reach below the waterline: only the part above is counted.
    Polygon {
        /// The corners (x, z), m.
        points: Vec<[f64; 2]>,
    },
    /// The area above the waterline and its centroid height, as given.
    Area {
        /// A (m²), > 0.
        area_m2: f64,
        /// The centroid's height z_A in ship axes (m).
        centroid_z_m: f64,
    },
}

fn invalid(reason: String) -> HydroError {
    HydroError::InvalidParameter {
        name: "wind profile",
        reason,
    }
}

/// Orientation of (a, b, c): > 0 counter-clockwise.
fn orient(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

/// Whether p, known collinear with segment ab, lies on it (ends included).
fn on_segment(a: [f64; 2], b: [f64; 2], p: [f64; 2]) -> bool {
    p[0] >= a[0].min(b[0])
        && p[0] <= a[0].max(b[0])
        && p[1] >= a[1].min(b[1])
        && p[1] <= a[1].max(b[1])
}

/// Whether the closed segments ab and cd meet (touching counts).
fn segments_meet(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> bool {
    let (o1, o2, o3, o4) = (
        orient(a, b, c),
        orient(a, b, d),
        orient(c, d, a),
        orient(c, d, b),
    );
    if o1 * o2 < 0.0 && o3 * o4 < 0.0 {
        return true;
    }
    (o1 == 0.0 && on_segment(a, b, c))
        || (o2 == 0.0 && on_segment(a, b, d))
        || (o3 == 0.0 && on_segment(c, d, a))
        || (o4 == 0.0 && on_segment(c, d, b))
}

/// Signed area and first moments (∫x dA, ∫z dA) of a polygon by the
/// shoelace formulas.
fn shoelace(p: &[[f64; 2]]) -> (f64, f64, f64) {
    let (mut a2, mut mx6, mut mz6) = (0.0, 0.0, 0.0);
    for i in 0..p.len() {
        let (u, v) = (p[i], p[(i + 1) % p.len()]);
        let cross = u[0] * v[1] - v[0] * u[1];
        a2 += cross;
        mx6 += (u[0] + v[0]) * cross;
        mz6 += (u[1] + v[1]) * cross;
    }
    (a2 / 2.0, mx6 / 6.0, mz6 / 6.0)
}

/// The polygon clipped to the half-plane a·x + b·z ≥ c (Sutherland–Hodgman
/// against one line: exact for any simple polygon; a non-convex one may
/// come out with zero-width bridges along the line, which add no area).
fn clip_half_plane(p: &[[f64; 2]], a: f64, b: f64, c: f64) -> Vec<[f64; 2]> {
    let h = |q: [f64; 2]| a * q[0] + b * q[1] - c;
    let mut out = Vec::with_capacity(p.len() + 2);
    for i in 0..p.len() {
        let (s, e) = (p[i], p[(i + 1) % p.len()]);
        let (hs, he) = (h(s), h(e));
        if hs >= 0.0 {
            out.push(s);
        }
        if (hs >= 0.0) != (he >= 0.0) {
            let t = hs / (hs - he);
            out.push([s[0] + t * (e[0] - s[0]), s[1] + t * (e[1] - s[1])]);
        }
    }
    out
}

impl WindProfile {
    /// Checks the profile: a polygon has at least 3 finite points, no two
    /// consecutive points equal, a non-zero area and no crossing of its own
    /// edges (an O(n²) segment test; adjacent edges share their vertex and
    /// may not fold back along each other); an area is finite and > 0 with
    /// a finite centroid height.
    pub fn validate(&self) -> Result<()> {
        match self {
            Self::Area {
                area_m2,
                centroid_z_m,
            } => {
                positive("wind area A (m^2)", *area_m2)?;
                finite("wind area centroid z (m)", *centroid_z_m)?;
            }
            Self::Polygon { points } => {
                let n = points.len();
                if n < 3 {
                    return Err(invalid(format!(
                        "a windage polygon needs at least 3 points, got {n}"
                    )));
                }
                if let Some(i) = points
                    .iter()
                    .position(|p| !(p[0].is_finite() && p[1].is_finite()))
                {
                    return Err(invalid(format!("point {i} is not finite: {:?}", points[i])));
                }
                for i in 0..n {
                    if points[i] == points[(i + 1) % n] {
                        return Err(invalid(format!(
                            "points {i} and {} coincide at {:?}",
                            (i + 1) % n,
                            points[i]
                        )));
                    }
                }
                for i in 0..n {
                    let (a, b) = (points[i], points[(i + 1) % n]);
                    for j in i + 1..n {
                        let (c, d) = (points[j], points[(j + 1) % n]);
                        let adjacent = j == i + 1 || (i == 0 && j == n - 1);
                        let bad = if adjacent {
                            // Shared vertex: refuse only a fold back along the
                            // same line (the far end of one on the other).
                            let (shared, p, q) = if j == i + 1 { (b, a, d) } else { (a, b, c) };
                            orient(shared, p, q) == 0.0
                                && ((p[0] - shared[0]) * (q[0] - shared[0])
                                    + (p[1] - shared[1]) * (q[1] - shared[1]))
                                    > 0.0
                        } else {
                            segments_meet(a, b, c, d)
                        };
                        if bad {
                            return Err(invalid(format!(
                                "the windage polygon crosses itself: edge {i}–{} meets edge {j}–{}",
                                (i + 1) % n,
                                (j + 1) % n
                            )));
                        }
                    }
                }
                let (area, _, _) = shoelace(points);
                let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
                for p in points {
                    for k in 0..2 {
                        lo[k] = lo[k].min(p[k]);
                        hi[k] = hi[k].max(p[k]);
                    }
                }
                let scale = (hi[0] - lo[0]) * (hi[1] - lo[1]);
                if area.abs() <= 1e-12 * scale || area == 0.0 {
                    return Err(invalid("the windage polygon has no area".into()));
                }
            }
        }
        Ok(())
    }

    /// The windage above the horizontal waterline z = z_wl: (A in m²,
    /// centroid height z_A in m). A polygon is clipped exactly to z ≥ z_wl;
    /// an [`WindProfile::Area`] is returned as given. An error when no part
    /// of a polygon lies above.
    pub fn above_waterline(&self, z_wl: f64) -> Result<(f64, f64)> {
        finite("waterline z (m)", z_wl)?;
        self.above_line(0.0, 1.0, z_wl)
    }

    /// The windage on the dry side of a waterplane, clipped by the plane's
    /// trace in the centreplane y = 0: n_x·x + n_z·z ≥ c (exact for a
    /// trimmed waterline). The plane must not be heeled to 90° or beyond
    /// (n_z > 0).
    pub fn above_plane(&self, plane: &Waterplane) -> Result<(f64, f64)> {
        if plane.n.z <= 1e-9 {
            return Err(HydroError::InvalidParameter {
                name: "waterplane",
                reason: "the windage is clipped by an upright-ish waterplane (n_z > 0)".into(),
            });
        }
        self.above_line(plane.n.x, plane.n.z, plane.c)
    }

    fn above_line(&self, a: f64, b: f64, c: f64) -> Result<(f64, f64)> {
        self.validate()?;
        match self {
            Self::Area {
                area_m2,
                centroid_z_m,
            } => Ok((*area_m2, *centroid_z_m)),
            Self::Polygon { points } => {
                let clipped = clip_half_plane(points, a, b, c);
                let (area, _, mz) = if clipped.len() >= 3 {
                    shoelace(&clipped)
                } else {
                    (0.0, 0.0, 0.0)
                };
                let (whole, _, _) = shoelace(points);
                if area.abs() <= 1e-12 * whole.abs() {
                    return Err(invalid(
                        "no part of the windage polygon lies above the waterline".into(),
                    ));
                }
                Ok((area.abs(), mz / area))
            }
        }
    }
}

impl Hull {
    /// The underwater lateral area and the height of its centre: (area in
    /// m², z in ship axes, m), the projection on the xz plane of the hull
    /// below `plane`.
    ///
    /// Each triangle is clipped to the water side (a vertex on the plane
    /// counts as dry, as in the hydrostatics) and its projection on the xz
    /// plane is summed: ½·Σ|A_xz| and its first moment in z. For a hull
    /// whose every line along y crosses its surface twice (a lateral
    /// profile), the projection of the closed submerged surface covers the
    /// profile exactly twice; the waterplane cap, which projects to nothing
    /// when the plane is not heeled (n_y = 0), is added from the identity
    /// that the signed projection of a closed surface vanishes (cap = −Σ
    /// signed pieces). Exact for such hulls at any plane. For twin hulls the
    /// area is the sum of the hulls' profiles and the centre is still right.
    pub fn lateral_centre(&self, plane: &Waterplane) -> Result<(f64, f64)> {
        let mesh = self.mesh();
        let (n, c) = (plane.n, plane.c);
        // Σ|A|, Σ sign(A)·M, Σ A, Σ M over the wet pieces (x, z projected).
        let (mut s_abs, mut m_abs, mut s_sig, mut m_sig) = (0.0, 0.0, 0.0, 0.0);
        let mut poly: Vec<[f64; 3]> = Vec::with_capacity(4);
        for t in &mesh.triangles {
            let p = t.map(|i| mesh.vertices[i as usize]);
            let h = p.map(|q| n.x * q[0] + n.y * q[1] + n.z * q[2] - c);
            if h.iter().all(|&v| v >= 0.0) {
                continue;
            }
            poly.clear();
            for k in 0..3 {
                let (a, b) = (k, (k + 1) % 3);
                if h[a] < 0.0 {
                    poly.push(p[a]);
                }
                if (h[a] < 0.0) != (h[b] < 0.0) {
                    // From the wet end, as the kernel does.
                    let (wi, di) = if h[a] < 0.0 { (a, b) } else { (b, a) };
                    let s = h[wi] / (h[wi] - h[di]);
                    poly.push([
                        p[wi][0] + s * (p[di][0] - p[wi][0]),
                        p[wi][1] + s * (p[di][1] - p[wi][1]),
                        p[wi][2] + s * (p[di][2] - p[wi][2]),
                    ]);
                }
            }
            let xz: Vec<[f64; 2]> = poly.iter().map(|q| [q[0], q[2]]).collect();
            let (a, _, mz) = shoelace(&xz);
            s_abs += a.abs();
            m_abs += a.signum() * mz;
            s_sig += a;
            m_sig += mz;
        }
        let area = 0.5 * (s_abs + s_sig.abs());
        let moment = 0.5 * (m_abs + s_sig.signum() * m_sig);
        let (lo, hi) = self.bounds();
        if area <= 1e-12 * (hi.x - lo.x) * (hi.z - lo.z) {
            return Err(HydroError::OutOfWater);
        }
        Ok((area, moment / area))
    }
}

/// The steady wind heeling lever lw1 = P·A·Z/(1000·g·Δ) (m), with
/// g = [`G_CODE`] = 9.81 m/s² as the Code prints it: P (Pa, ≥ 0), A (m²,
/// > 0), Z (m, > 0), Δ (t, > 0).
pub fn lw1(pressure_pa: f64, area_m2: f64, lever_z_m: f64, displacement_t: f64) -> Result<f64> {
    finite("wind pressure P (Pa)", pressure_pa)?;
    if pressure_pa < 0.0 {
        return Err(HydroError::InvalidParameter {
            name: "wind pressure P (Pa)",
            reason: format!("must be >= 0, got {pressure_pa}"),
        });
    }
    positive("wind area A (m^2)", area_m2)?;
    positive("wind lever Z (m)", lever_z_m)?;
    positive("displacement (t)", displacement_t)?;
    Ok(pressure_pa * area_m2 * lever_z_m / (1000.0 * G_CODE * displacement_t))
}

/// The gust lever lw2 = 1.5·lw1 (m).
pub fn lw2(lw1_m: f64) -> f64 {
    1.5 * lw1_m
}

/// Where the wind lever Z is measured down to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WindLever {
    /// To half the mean draught above the keel: Z = z_A − (z_keel + d/2),
    /// the Code's approximation.
    #[default]
    HalfDraught,
    /// To the centre of the underwater lateral area: Z = z_A − z_lat
    /// ([`Hull::lateral_centre`]).
    LateralCentre,
}

fn default_pressure() -> f64 {
    P_UNRESTRICTED_PA
}

/// The wind of the weather criterion: pressure, windage and lever choice.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Wind {
    /// P (Pa); 504 by default, lower for restricted service.
    #[serde(default = "default_pressure")]
    pub pressure_pa: f64,
    /// The windage.
    pub profile: WindProfile,
    /// Where Z is measured down to (half the mean draught by default).
    #[serde(default)]
    pub lever: WindLever,
}

/// The wind levers of a loading, with what they came from.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WindLevers {
    /// P (Pa).
    pub pressure_pa: f64,
    /// A, the windage above the waterline (m²).
    pub area_m2: f64,
    /// z_A, the height of its centre (m, ship axes).
    pub centroid_z_m: f64,
    /// The choice of the lower point.
    pub lever: WindLever,
    /// The height of the lower point (z_keel + d/2, or z_lat) (m).
    pub reference_z_m: f64,
    /// The mean draught d used (m): the waterline above the keel at the
    /// middle of the hull's length.
    pub mean_draught_m: f64,
    /// The underwater lateral area (m²) and its centre height (m).
    pub lateral_area_m2: f64,
    /// The centre of the underwater lateral area z_lat (m).
    pub lateral_centre_z_m: f64,
    /// Z = z_A − reference (m).
    pub lever_z_m: f64,
    /// Δ (t).
    pub displacement_t: f64,
    /// lw1 (m).
    pub lw1_m: f64,
    /// lw2 = 1.5·lw1 (m).
    pub lw2_m: f64,
}

impl WindLevers {
    /// lw1 (m) of this windage, lever and displacement at another pressure
    /// P (Pa, ≥ 0), e.g. c_a·U² of a wind U ([`PRESSURE_PER_U2`]).
    pub fn lw1_at(&self, pressure_pa: f64) -> Result<f64> {
        lw1(
            pressure_pa,
            self.area_m2,
            self.lever_z_m,
            self.displacement_t,
        )
    }
}

impl Wind {
    /// The levers at the waterplane `plane` (upright, possibly trimmed) of a
    /// loading of displacement Δ (t). The keel is the hull's lowest point,
    /// the mean draught d is the waterline's height above it at the middle
    /// of the hull's length, the windage polygon is clipped by the plane's
    /// trace in the centreplane.
    pub fn levers(
        &self,
        hull: &Hull,
        plane: &Waterplane,
        displacement_t: f64,
    ) -> Result<WindLevers> {
        positive("displacement (t)", displacement_t)?;
        let (area, z_a) = self.profile.above_plane(plane)?;
        let (lo, hi) = hull.bounds();
        let x_mid = 0.5 * (lo.x + hi.x);
        let z_wl_mid = (plane.c - plane.n.x * x_mid) / plane.n.z;
        let d = z_wl_mid - lo.z;
        positive("mean draught d (m)", d)?;
        let (lat_area, z_lat) = hull.lateral_centre(plane)?;
        let reference = match self.lever {
            WindLever::HalfDraught => lo.z + 0.5 * d,
            WindLever::LateralCentre => z_lat,
        };
        let z = z_a - reference;
        let l1 = lw1(self.pressure_pa, area, z, displacement_t)?;
        Ok(WindLevers {
            pressure_pa: self.pressure_pa,
            area_m2: area,
            centroid_z_m: z_a,
            lever: self.lever,
            reference_z_m: reference,
            mean_draught_m: d,
            lateral_area_m2: lat_area,
            lateral_centre_z_m: z_lat,
            lever_z_m: z,
            displacement_t,
            lw1_m: l1,
            lw2_m: lw2(l1),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn poly(p: &[[f64; 2]]) -> WindProfile {
        WindProfile::Polygon { points: p.to_vec() }
    }

    #[test]
    fn rectangle_clipped_at_the_waterline() {
        // 40 m × 10 m from z = 2 to 12, waterline z = 4: 40 × 8 above, centre 8.
        let p = poly(&[[-20.0, 2.0], [20.0, 2.0], [20.0, 12.0], [-20.0, 12.0]]);
        let (a, z) = p.above_waterline(4.0).unwrap();
        assert!(
            (a - 320.0).abs() < 1e-12 && (z - 8.0).abs() < 1e-12,
            "{a} {z}"
        );
        // Clockwise gives the same.
        let q = poly(&[[-20.0, 2.0], [-20.0, 12.0], [20.0, 12.0], [20.0, 2.0]]);
        assert_eq!(q.above_waterline(4.0).unwrap(), (a, z));
        assert!(p.above_waterline(12.0).is_err());
    }

    #[test]
    fn triangle_clipped_has_its_closed_form() {
        // Triangle apex up: base 2b at z = 0, apex at z = h. Above z = w:
        // a similar triangle of height h − w, centroid w + (h − w)/3.
        let (b, h, w) = (3.0, 9.0, 3.0);
        let p = poly(&[[-b, 0.0], [b, 0.0], [0.0, h]]);
        let (a, z) = p.above_waterline(w).unwrap();
        let k = (h - w) / h;
        assert!((a - b * h * k * k).abs() < 1e-12);
        assert!((z - (w + (h - w) / 3.0)).abs() < 1e-12);
    }

    #[test]
    fn bad_polygons_are_refused() {
        let bowtie = poly(&[[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]]);
        let e = bowtie.validate().unwrap_err();
        assert!(e.to_string().contains("crosses itself"), "{e}");
        assert!(poly(&[[0.0, 0.0], [1.0, 0.0]]).validate().is_err());
        assert!(
            poly(&[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]])
                .validate()
                .is_err()
        );
        assert!(
            poly(&[[0.0, 0.0], [f64::NAN, 0.0], [0.0, 1.0]])
                .validate()
                .is_err()
        );
        // A spike folding back along itself.
        let spike = poly(&[[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [2.0, 1.0], [0.0, 1.0]]);
        assert!(spike.validate().is_err());
        // A concave L-shape is fine.
        let l = poly(&[
            [0.0, 0.0],
            [2.0, 0.0],
            [2.0, 1.0],
            [1.0, 1.0],
            [1.0, 2.0],
            [0.0, 2.0],
        ]);
        l.validate().unwrap();
        let (a, _) = l.above_waterline(-1.0).unwrap();
        assert!((a - 3.0).abs() < 1e-12);
        assert!(
            WindProfile::Area {
                area_m2: -1.0,
                centroid_z_m: 3.0
            }
            .validate()
            .is_err()
        );
    }

    #[test]
    fn levers_follow_the_formula() {
        let l = lw1(504.0, 500.0, 6.0, 3000.0).unwrap();
        assert!((l - 504.0 * 500.0 * 6.0 / (1000.0 * 9.81 * 3000.0)).abs() < 1e-15);
        assert_eq!(lw2(l), 1.5 * l);
        assert!(lw1(-1.0, 500.0, 6.0, 3000.0).is_err());
        assert!(lw1(504.0, -500.0, 6.0, 3000.0).is_err());
        assert!(lw1(504.0, 500.0, 6.0, f64::NAN).is_err());
    }

    #[test]
    fn pressure_per_u2_gives_the_codes_504_pa_at_26_m_s() {
        // ½·ρ_air·C with ρ_air = 1.222 kg/m³, C = 1.22 is 0.7454, near c_a.
        assert!((PRESSURE_PER_U2 * 26.0 * 26.0 - 504.0).abs() < 1e-12);
        assert!((PRESSURE_PER_U2 - 0.5 * 1.222 * 1.22).abs() < 2e-3);
    }
}
