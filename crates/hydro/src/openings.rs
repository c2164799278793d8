//! Downflooding openings, the deck edge, and the angles at which they reach
//! the water: θf (the flooding angle of the IS Code, 2008, Part A 2.2–2.3)
//! and the deck-immersion angle, with the hull balanced in free trim
//! (Pawłowski) at every heel.
//!
//! A point p is under water when its height above the waterplane n·p = c,
//! h = n·p − c, is ≤ 0 ([`Waterplane::height`]). The heel is searched on a
//! coarse grid of [`COARSE_STEP_DEG`] along the free-trim curve
//! ([`Hull::gz_free_trim`]); the first step at which some point is wet is
//! refined by the Illinois iteration (regula falsi, bracketing) on the least
//! height, re-balancing the hull at every trial heel, until the height is
//! within 1e-12 m of zero or the bracket narrower than [`HEEL_TOL_DEG`]; the
//! root is then read off the final bracket by the secant of h.
//!
//! Inside or outside the hull is decided by the generalised winding number
//! w(p) = Σ Ω_t / 4π over the triangles, each solid angle Ω_t by Van
//! Oosterom and Strackee (1983):
//! tan(Ω/2) = a·(b × c) / (|a||b||c| + (a·b)|c| + (a·c)|b| + (b·c)|a|),
//! with a, b, c the corners relative to p. It is exact (1 inside, 0 outside,
//! whatever the mesh's convexity) up to rounding; the rounding grows as the
//! point nears the surface, as ε·ℓ/d at a distance d from triangles of
//! size ℓ (one triangle's Ω is ill-conditioned there, the sum is not, but
//! the rounding of each term adds up), so w = 1 ± 1e-6 at d = 1e-9·ℓ.

use crate::equilibrium::Loading;
use crate::error::{HydroError, Result};
use crate::free_trim::Orientation;
use crate::hull::Hull;
use crate::math::Vec3;
use crate::waterplane::Waterplane;
use serde::{Deserialize, Serialize};
use std::collections::{BTreeSet, HashMap, HashSet};

/// The coarse heel step (deg) of the flooding and deck-immersion searches.
/// A point that dips under and comes back out within one step is missed.
pub const COARSE_STEP_DEG: f64 = 1.0;

/// The width of the heel bracket (deg) at which the refinement stops.
pub const HEEL_TOL_DEG: f64 = 1e-10;

/// |a·(b × c)| ≤ `COPLANAR_RTOL`·|a||b||c|: the point is taken to lie in the
/// triangle's plane, and the triangle contributes no solid angle.
pub const COPLANAR_RTOL: f64 = 1e-13;

/// A point whose winding number is below 1 − `INSIDE_MARGIN` is not inside.
/// Far above the rounding of w (about 1e-16·ℓ/d for a point at a distance d
/// from triangles of size ℓ), and below the fraction of the sphere that the
/// solid fills at any surface point but a slit of dihedral angle > 359.6°.
pub const INSIDE_MARGIN: f64 = 1e-3;

/// The outward normal's z-component above which a triangle is deck.
pub const DECK_NORMAL_Z: f64 = 0.5;

/// A downflooding opening: a point in ship axes (m) through which water
/// enters the hull once it reaches the waterplane (an air pipe, a vent, a
/// door sill).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Opening {
    /// Its name, unique among the openings of a ship.
    pub name: String,
    /// x (m, forward).
    pub x: f64,
    /// y (m, to port).
    pub y: f64,
    /// z (m, up).
    pub z: f64,
}

impl Opening {
    /// An opening at (x, y, z) (m); checked by [`check_openings`].
    pub fn new(name: impl Into<String>, x: f64, y: f64, z: f64) -> Self {
        Self {
            name: name.into(),
            x,
            y,
            z,
        }
    }

    /// The position p (m).
    pub fn point(&self) -> Vec3 {
        Vec3::new(self.x, self.y, self.z)
    }
}

pub use crate::error::OpeningError;

/// The flooding angle θf and the opening that sets it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Flooding {
    /// θf (deg): the heel η about the reference axis (positive to port).
    pub angle_deg: f64,
    /// The name of the first opening to reach the waterplane.
    pub opening: String,
}

/// Whether the vertical ray up from `p` crosses the triangle `t` (strictly
/// above p, its (x, y) strictly inside the triangle's plan).
fn above(p: Vec3, t: &[Vec3; 3]) -> bool {
    let [a, b, c] = t;
    let cross2 =
        |u: &Vec3, v: &Vec3, w: &Vec3| (v.x - u.x) * (w.y - u.y) - (v.y - u.y) * (w.x - u.x);
    let area = cross2(a, b, c);
    if area == 0.0 {
        return false;
    }
    let (l0, l1, l2) = (
        cross2(b, c, &p) / area,
        cross2(c, a, &p) / area,
        cross2(a, b, &p) / area,
    );
    if !(l0 > 0.0 && l1 > 0.0 && l2 > 0.0) {
        return false;
    }
    l0 * a.z + l1 * b.z + l2 * c.z > p.z
}

/// The least height n·p − c of `points` above `plane` (m); `None` when
/// there are none.
pub fn least_height(points: &[Vec3], plane: &Waterplane) -> Option<f64> {
    points
        .iter()
        .map(|p| plane.height(p))
        .min_by(f64::total_cmp)
}

/// Checks a set of openings against a hull: every name non-blank and
/// unique, every coordinate finite, and no opening strictly inside the hull
/// ([`Hull::contains_point`]). The first fault found is returned.
pub fn check_openings(hull: &Hull, openings: &[Opening]) -> Result<()> {
    let mut seen = HashSet::new();
    for (index, o) in openings.iter().enumerate() {
        if o.name.trim().is_empty() {
            return Err(OpeningError::EmptyName { index }.into());
        }
        let fault = |make: fn(String, f64, f64, f64) -> OpeningError| -> HydroError {
            make(o.name.clone(), o.x, o.y, o.z).into()
        };
        if !(o.x.is_finite() && o.y.is_finite() && o.z.is_finite()) {
            return Err(fault(|name, x, y, z| OpeningError::NonFinite {
                name,
                x,
                y,
                z,
            }));
        }
        if !seen.insert(o.name.as_str()) {
            return Err(OpeningError::Duplicate {
                name: o.name.clone(),
            }
            .into());
        }
        if hull.contains_point(&o.point()) {
            return Err(fault(|name, x, y, z| OpeningError::InsideHull {
                name,
                x,
                y,
                z,
            }));
        }
    }
    Ok(())
}

/// The solid angle Ω (sr) of the triangle (a, b, c), corners relative to
/// the viewpoint, by Van Oosterom–Strackee; positive when the viewpoint is
/// behind the triangle's outward (counter-clockwise) normal, so that a
/// closed outward mesh sums to 4π inside. Zero when the viewpoint is in the
/// triangle's plane (to [`COPLANAR_RTOL`]) or on a corner.
fn solid_angle(a: &Vec3, b: &Vec3, c: &Vec3) -> f64 {
    let (la, lb, lc) = (a.norm(), b.norm(), c.norm());
    let scale = la * lb * lc;
    if scale == 0.0 {
        return 0.0;
    }
    let det = a.dot(&b.cross(c));
    if det.abs() <= COPLANAR_RTOL * scale {
        return 0.0;
    }
    let den = scale + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    2.0 * det.atan2(den)
}

impl Hull {
    /// The generalised winding number w(p) = Σ Ω_t / 4π of the mesh about
    /// `p` (m): 1 inside, 0 outside. On the surface (to within about
    /// [`COPLANAR_RTOL`] of the triangles' size) a triangle through p adds
    /// nothing, so w is the fraction of the sphere about p filled by the
    /// solid: 1/2 on a face, α/2π on an edge of interior dihedral angle α,
    /// the interior solid angle over 4π at a vertex.
    pub fn winding_number(&self, p: &Vec3) -> f64 {
        let m = self.mesh();
        let v: Vec<Vec3> = m
            .vertices
            .iter()
            .map(|q| Vec3::new(q[0], q[1], q[2]) - p)
            .collect();
        let total: f64 = m
            .triangles
            .iter()
            .map(|t| solid_angle(&v[t[0] as usize], &v[t[1] as usize], &v[t[2] as usize]))
            .sum();
        total / (4.0 * std::f64::consts::PI)
    }

    /// Whether `p` (m) lies strictly inside the hull: w(p) > 1 − 1e-3
    /// ([`Hull::winding_number`], [`INSIDE_MARGIN`]). A point on the
    /// surface (w = 1/2 on a face, fractional on an edge or vertex, convex
    /// or re-entrant, up to a slit of 359.6°), or within about 1e-13 of the
    /// triangles' size of it, is not inside; nor is a non-finite point.
    pub fn contains_point(&self, p: &Vec3) -> bool {
        p.iter().all(|c| c.is_finite()) && self.winding_number(p) > 1.0 - INSIDE_MARGIN
    }

    /// The deck edge, the sheer line of the weather deck: the vertices of
    /// the edges shared by a weather-deck triangle and a non-deck one, each
    /// once, in the mesh's vertex order. Deck triangles face up (outward
    /// unit normal with n_z > [`DECK_NORMAL_Z`] = 0.5, within 60° of up)
    /// and are joined into regions along shared edges; the weather deck is
    /// the regions that reach above the hull's mid-height (the mean of its
    /// lowest and highest z) and are open to the sky (the vertical ray up
    /// from the centroid of the region's highest triangle meets no other
    /// triangle), or, when no region is both, the region with the highest
    /// vertex. So the top of a sonar dome, a bulb or a stern shelf, under
    /// water and low on the hull (or under it), is not deck edge. Empty when
    /// the hull has no deck triangle, or nothing else (all deck). Since the
    /// height above a plane is linear along an edge, its least value on the
    /// deck-edge polyline is at one of these vertices.
    pub fn deck_edge(&self) -> Vec<Vec3> {
        let m = self.mesh();
        let vert = |i: u32| Vec3::from(m.vertices[i as usize]);
        let corners = |t: &[u32; 3]| [vert(t[0]), vert(t[1]), vert(t[2])];
        let deck: Vec<bool> = m
            .triangles
            .iter()
            .map(|t| {
                let [a, b, c] = corners(t);
                let n = (b - a).cross(&(c - a));
                let len = n.norm();
                len > 0.0 && n.z / len > DECK_NORMAL_Z
            })
            .collect();
        let mut edges: HashMap<(u32, u32), Vec<usize>> = HashMap::new();
        for (k, t) in m.triangles.iter().enumerate() {
            for j in 0..3 {
                let (a, b) = (t[j], t[(j + 1) % 3]);
                edges.entry((a.min(b), a.max(b))).or_default().push(k);
            }
        }
        // The deck regions: deck triangles joined along shared edges.
        let mut region = vec![usize::MAX; m.triangles.len()];
        let mut regions: Vec<Vec<usize>> = vec![];
        for start in 0..m.triangles.len() {
            if !deck[start] || region[start] != usize::MAX {
                continue;
            }
            let id = regions.len();
            let mut members = vec![start];
            region[start] = id;
            let mut k = 0;
            while k < members.len() {
                let t = m.triangles[members[k]];
                k += 1;
                for j in 0..3 {
                    let (a, b) = (t[j], t[(j + 1) % 3]);
                    for &o in &edges[&(a.min(b), a.max(b))] {
                        if deck[o] && region[o] == usize::MAX {
                            region[o] = id;
                            members.push(o);
                        }
                    }
                }
            }
            regions.push(members);
        }
        let (lo, hi) = self.bounds();
        let mid = 0.5 * (lo.z + hi.z);
        let top = |r: &[usize]| {
            r.iter()
                .flat_map(|&k| m.triangles[k])
                .map(|i| m.vertices[i as usize][2])
                .fold(f64::NEG_INFINITY, f64::max)
        };
        let open_to_sky = |r: &[usize]| {
            let centroid = |k: usize| {
                let [a, b, c] = corners(&m.triangles[k]);
                (a + b + c) / 3.0
            };
            let Some(&k) = r
                .iter()
                .max_by(|&&a, &&b| centroid(a).z.total_cmp(&centroid(b).z))
            else {
                return false;
            };
            let p = centroid(k);
            !m.triangles
                .iter()
                .enumerate()
                .any(|(j, t)| j != k && above(p, &corners(t)))
        };
        let mut weather: Vec<bool> = regions
            .iter()
            .map(|r| top(r) > mid && open_to_sky(r))
            .collect();
        if !weather.iter().any(|&w| w)
            && let Some(best) =
                (0..regions.len()).max_by(|&a, &b| top(&regions[a]).total_cmp(&top(&regions[b])))
        {
            weather[best] = true;
        }
        let on_weather = |k: usize| region[k] != usize::MAX && weather[region[k]];
        let mut on_edge = BTreeSet::new();
        for ((a, b), tris) in &edges {
            if tris.iter().any(|&k| on_weather(k)) && tris.iter().any(|&k| !deck[k]) {
                on_edge.insert(*a);
                on_edge.insert(*b);
            }
        }
        on_edge.into_iter().map(vert).collect()
    }

    /// The waterplane of one point of a free-trim curve of `load` about
    /// `o`: n from the axis' frame at the point's heel and trim, c from its
    /// draught at the origin (or floated to V0 near 90°); `None` where the
    /// hull does not balance about a free axis.
    pub fn curve_point_plane(
        &self,
        load: &Loading,
        o: &Orientation,
        p: &crate::FreeTrimPoint,
    ) -> Result<Option<Waterplane>> {
        let (Some(trim), true) = (p.trim_deg, p.on_curve(o.axis)) else {
            return Ok(None);
        };
        let n = o.frame(p.heel_deg.to_radians(), trim.to_radians()).n;
        Ok(Some(match p.draft_m {
            Some(d) if n.z.abs() > 1e-6 => Waterplane { n, c: d * n.z },
            _ => self.float_at(&n, load.volume, None)?.plane,
        }))
    }

    /// The freeboard at every point of a free-trim curve of `load` about
    /// `o`: the least height n·p − c of the deck edge `edge` above the
    /// point's waterplane ([`Hull::curve_point_plane`]), measured normal to
    /// it (m), negative once the deck edge is under water; `None` where the
    /// hull does not balance, or `edge` is empty. For a wall-sided box at
    /// level trim heeled by φ about its centreline it is
    /// (D − T − (B/2)·tan φ)·cos φ.
    pub fn freeboards_on_curve(
        &self,
        load: &Loading,
        o: &Orientation,
        curve: &crate::FreeTrimCurve,
        edge: &[Vec3],
    ) -> Result<Vec<Option<f64>>> {
        curve
            .points
            .iter()
            .map(|p| {
                Ok(self
                    .curve_point_plane(load, o, p)?
                    .and_then(|plane| least_height(edge, &plane)))
            })
            .collect()
    }

    /// The freeboard to `plane`: the least height n·p − c of the deck edge
    /// ([`Hull::deck_edge`]) above it (m), negative when the deck edge is
    /// immersed; `None` when the hull has no deck edge.
    pub fn freeboard(&self, plane: &Waterplane) -> Option<f64> {
        least_height(&self.deck_edge(), plane)
    }

    /// θf: the first heel η (deg) from 0 towards `max_heel_deg` at which one
    /// of `openings` reaches the waterplane, the hull balanced in free trim
    /// about the axis of `o` at every heel ([`Hull::gz_free_trim`]). Heel to
    /// port is positive; a negative `max_heel_deg` searches to starboard.
    /// 0 when an opening is already wet upright; `None` when none is wet
    /// by `max_heel_deg`, or when there are no openings.
    ///
    /// Errors: the openings' faults ([`check_openings`]), a `max_heel_deg`
    /// that is not finite and non-zero within ±180, a loading that does not
    /// float, and [`HydroError::Unbalanced`] when the hull does not balance
    /// at zero heel. Where the hull stops balancing further out (fading
    /// stability), the search ends there: `None` if no opening is wet by
    /// then. About z' the
    /// initial trim θ0 of `o` must be the loading's equilibrium trim, or the
    /// hull does not balance at zero heel.
    pub fn flooding_angle(
        &self,
        load: &Loading,
        openings: &[Opening],
        o: &Orientation,
        max_heel_deg: f64,
    ) -> Result<Option<Flooding>> {
        check_openings(self, openings)?;
        let points: Vec<Vec3> = openings.iter().map(Opening::point).collect();
        Ok(self
            .first_immersion(load, &points, o, max_heel_deg)?
            .map(|(angle_deg, k)| Flooding {
                angle_deg,
                opening: openings[k].name.clone(),
            }))
    }

    /// The deck-immersion angle (deg): the first heel η from 0 towards
    /// `max_heel_deg` at which a deck-edge vertex ([`Hull::deck_edge`])
    /// reaches the waterplane, with free trim as in
    /// [`Hull::flooding_angle`]; `None` when the hull has no deck edge or
    /// it stays dry.
    pub fn deck_immersion_angle(
        &self,
        load: &Loading,
        o: &Orientation,
        max_heel_deg: f64,
    ) -> Result<Option<f64>> {
        let edge = self.deck_edge();
        Ok(self
            .first_immersion(load, &edge, o, max_heel_deg)?
            .map(|(a, _)| a))
    }

    /// The waterplane of the free-trim balance at heel η and trim τ (deg)
    /// about the axis of `o`: n from the axis' frame, c floated to V0.
    pub fn balanced_plane(
        &self,
        load: &Loading,
        o: &Orientation,
        heel_deg: f64,
        trim_deg: f64,
    ) -> Result<Waterplane> {
        let n = o.frame(heel_deg.to_radians(), trim_deg.to_radians()).n;
        Ok(self.float_at(&n, load.volume, None)?.plane)
    }

    /// The balanced waterplane at each heel (deg), given in the order of
    /// the search (away from zero, either way), up to the first heel where
    /// the hull does not balance about a free axis; an error if that is the
    /// first heel.
    fn planes_at(&self, load: &Loading, o: &Orientation, heels: &[f64]) -> Result<Vec<Waterplane>> {
        // gz_free_trim wants increasing heels, and marches out from the
        // heel nearest zero either way.
        let descending = heels.len() > 1 && heels[1] < heels[0];
        let mut asc = heels.to_vec();
        if descending {
            asc.reverse();
        }
        let mut points = self.gz_free_trim(load, &asc, o)?.points;
        if descending {
            points.reverse();
        }
        let mut out = Vec::with_capacity(heels.len());
        for (k, p) in points.iter().enumerate() {
            let trim = match p.trim_deg {
                Some(t) if p.on_curve(o.axis) => t,
                _ if k > 0 => break,
                _ => {
                    return Err(HydroError::Unbalanced {
                        from_deg: p.heel_deg,
                        to_deg: p.heel_deg,
                    });
                }
            };
            out.push(self.balanced_plane(load, o, p.heel_deg, trim)?);
        }
        Ok(out)
    }

    /// The first heel (deg) towards `max_heel_deg` at which one of `points`
    /// has h ≤ 0, and which point; see the module notes.
    fn first_immersion(
        &self,
        load: &Loading,
        points: &[Vec3],
        o: &Orientation,
        max_heel_deg: f64,
    ) -> Result<Option<(f64, usize)>> {
        if !(max_heel_deg.is_finite() && max_heel_deg != 0.0 && max_heel_deg.abs() <= 180.0) {
            return Err(HydroError::InvalidParameter {
                name: "max heel",
                reason: format!("must be finite, non-zero and within ±180 deg, got {max_heel_deg}"),
            });
        }
        self.check_load(load)?;
        if points.is_empty() {
            return Ok(None);
        }
        let steps = (max_heel_deg.abs() / COARSE_STEP_DEG).ceil() as usize;
        let heels: Vec<f64> = (0..=steps)
            .map(|k| (k as f64 * COARSE_STEP_DEG).min(max_heel_deg.abs()) * max_heel_deg.signum())
            .collect();
        let planes = self.planes_at(load, o, &heels)?;
        self.refine_immersion(load, o, &heels, &planes, points)
    }

    /// As [`Hull::flooding_angle`] and [`Hull::deck_immersion_angle`] for
    /// any `points` (e.g. openings' points, or the deck edge computed once),
    /// on a free-trim curve of `load` about `o` already computed from heel 0
    /// upwards (its balanced run from 0 is the coarse grid, its waterplanes
    /// rebuilt from the draught at the origin): the first heel at which one
    /// of them reaches the waterplane, and which.
    pub fn immersion_on_curve(
        &self,
        load: &Loading,
        o: &Orientation,
        curve: &crate::FreeTrimCurve,
        points: &[Vec3],
    ) -> Result<Option<(f64, usize)>> {
        self.check_load(load)?;
        if points.is_empty() || curve.points.first().is_none_or(|p| p.heel_deg != 0.0) {
            return Ok(None);
        }
        let mut heels = vec![];
        let mut planes = vec![];
        for p in &curve.points {
            let Some(plane) = self.curve_point_plane(load, o, p)? else {
                break;
            };
            heels.push(p.heel_deg);
            planes.push(plane);
        }
        if heels.is_empty() {
            return Ok(None);
        }
        self.refine_immersion(load, o, &heels, &planes, points)
    }

    /// The first grid interval where the lowest of `points` reaches the
    /// waterplane, refined by the Illinois (regula falsi) iteration on the
    /// lowest height g(η) = min_k h_k(η), re-balancing the hull at every
    /// trial heel, to 1e-9° or |g| ≤ 1e-12 m.
    fn refine_immersion(
        &self,
        load: &Loading,
        o: &Orientation,
        heels: &[f64],
        planes: &[Waterplane],
        points: &[Vec3],
    ) -> Result<Option<(f64, usize)>> {
        // The lowest point and its height (points is not empty here).
        let lowest = |plane: &Waterplane| {
            points
                .iter()
                .enumerate()
                .map(|(k, p)| (k, plane.height(p)))
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .unwrap_or((0, f64::INFINITY))
        };
        let Some(i) = planes.iter().position(|pl| lowest(pl).1 <= 0.0) else {
            return Ok(None);
        };
        if i == 0 {
            return Ok(Some((0.0, lowest(&planes[0]).0)));
        }
        // g(a) > 0 ≥ g(b): Illinois, re-balancing from a at every trial.
        let (mut a, mut b) = (heels[i - 1], heels[i]);
        let (mut ga, mut gb) = (lowest(&planes[i - 1]).1, lowest(&planes[i]).1);
        // The Illinois weights on the ends' values, for the next trial only.
        let (mut wa, mut wb) = (ga, gb);
        let mut kb = lowest(&planes[i]).0;
        let mut pa = planes[i - 1];
        let mut side = 0i8;
        // Each trial balances from a's balance (the curve's own step).
        let (_, mut start_a) = self.gz_free_trim_point(load, a, o, None)?;
        for _ in 0..100 {
            if (b - a).abs() <= HEEL_TOL_DEG || gb.abs() <= 1e-12 {
                break;
            }
            let m = b - wb * (b - a) / (wb - wa);
            let m = if (m - a) * (m - b) < 0.0 {
                m
            } else {
                0.5 * (a + b)
            };
            let (p, start_m) = self.gz_free_trim_point(load, m, o, start_a)?;
            let trim = match p.trim_deg {
                Some(t) if p.on_curve(o.axis) => t,
                _ => {
                    return Err(HydroError::Unbalanced {
                        from_deg: a,
                        to_deg: m,
                    });
                }
            };
            let pm = self.balanced_plane(load, o, m, trim)?;
            let (km, gm) = lowest(&pm);
            if gm <= 0.0 {
                (b, gb, kb, wb) = (m, gm, km, gm);
                wa = if side == -1 { 0.5 * wa } else { ga };
                side = -1;
            } else {
                (a, ga, pa, wa, start_a) = (m, gm, pm, gm, start_m);
                wb = if side == 1 { 0.5 * wb } else { gb };
                side = 1;
            }
        }
        // The secant root of the wet point's height in the final bracket.
        let ha = pa.height(&points[kb]);
        let root = if ha > gb && gb < 0.0 {
            a + (b - a) * ha / (ha - gb)
        } else {
            b
        };
        Ok(Some((root, kb)))
    }
}
