//! A part of a hull cut by planes: the closed solid
//! {p in the hull : n_k·p ≤ c_k for every plane k}, e.g. a tank between two
//! bulkheads, above a tank top and below a deck.
//!
//! Each plane in turn:
//! - every triangle is clipped to the side n·p ≤ c (Sutherland–Hodgman) and
//!   its convex remainder re-triangulated as a fan; the point where an edge
//!   crosses the plane is made once per edge, from its lower-numbered end,
//!   so that both triangles of the edge share it and the surface stays
//!   watertight without welding;
//! - the open edges this leaves all lie in the plane; they are chained into
//!   closed loops and each loop is capped by ear clipping in its plane
//!   ([`crate::repair`]'s loop chaining and capping), the cap's outward
//!   normal being +n. Loops that meet at a vertex are split there; a hole
//!   in the section (a loop turning clockwise about n) is capped with the
//!   outer loop around it (earcut with holes), so that no cap overlaps
//!   another and the piece's surface area is right too.
//!
//! Degenerate cases: a vertex within 1e-10 of the model's size of the plane
//! counts as on it (neither kept side nor cut side). A face lying in the
//! plane is part of the piece's boundary when its outward normal is +n
//! (kept, and no cap is made over it) and is dropped when it is −n (the
//! hull lies beyond it). A plane that misses the hull on the kept side
//! changes nothing.

use crate::error::{HydroError, Result};
use crate::hull::Hull;
use crate::math::Vec3;
use crate::mesh::{KeyMap, RawMesh};
use crate::repair::{LoopError, Touching, boundary_loops, cap_loop};
use crate::waterplane::Waterplane;

/// Which side of a plane a vertex is on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Side {
    /// n·p < c − tol: kept.
    In,
    /// Within tol of the plane.
    On,
    /// n·p > c + tol: cut away.
    Out,
}

impl Hull {
    /// The part of the hull on the side n_k·p ≤ c_k of every plane k, as a
    /// new closed hull (m, ship axes). The planes' normals need not be unit:
    /// n and c are divided by |n|, which leaves the half-space as it is. No
    /// planes return a copy.
    ///
    /// The piece is cut from the intact mesh: lost-buoyancy compartments of
    /// a damaged hull are not carried over. Errors:
    /// [`HydroError::InvalidParameter`] for a non-finite or zero normal or a
    /// non-finite offset, and when the planes leave nothing of the hull;
    /// [`HydroError::InvalidMesh`] if the piece is not a valid solid (a
    /// sliver thinner than round-off).
    pub fn cut(&self, planes: &[Waterplane]) -> Result<Hull> {
        let planes = planes
            .iter()
            .enumerate()
            .map(|(k, p)| {
                // {n·p ≤ c} = {n̂·p ≤ c/|n|}; a zero or non-finite |n| is
                // refused by Waterplane::new.
                let len = p.n.norm();
                let c = if len > 0.0 && len.is_finite() {
                    p.c / len
                } else {
                    p.c
                };
                Waterplane::new(p.n, c).map_err(|e| match e {
                    HydroError::InvalidParameter { name, reason } => HydroError::InvalidParameter {
                        name,
                        reason: format!("cutting plane {k}: {reason}"),
                    },
                    e => e,
                })
            })
            .collect::<Result<Vec<_>>>()?;
        let (lo, hi) = self.bounds();
        let big = lo.abs().max().max(hi.abs().max());
        let tol = 1e-10 * ((hi - lo).norm() + big);
        let mut mesh = self.mesh().clone();
        for (k, p) in planes.iter().enumerate() {
            mesh = clip_and_cap(&mesh, p, tol).map_err(|reason| {
                HydroError::InvalidMesh(format!(
                    "cutting plane {k} ({:.4}, {:.4}, {:.4})·p = {:.4}: {reason}",
                    p.n.x, p.n.y, p.n.z, p.c
                ))
            })?;
            if mesh.triangles.is_empty() {
                return Err(nothing_left());
            }
        }
        Hull::from_mesh(mesh.compacted()).map_err(|e| match e {
            HydroError::InvalidMesh(m) => {
                HydroError::InvalidMesh(format!("the cut piece is not a valid solid: {m}"))
            }
            e => e,
        })
    }

    /// The part of the hull inside the axis-aligned box `lo` ≤ p ≤ `hi`
    /// (m). An infinite bound (−∞ in `lo`, +∞ in `hi`) sets no limit and
    /// adds no plane. Errors ([`HydroError::InvalidParameter`]) for NaN, a
    /// lower bound of +∞ or an upper bound of −∞, `lo` > `hi` on some axis,
    /// and as [`Hull::cut`].
    pub fn cut_box(&self, lo: Vec3, hi: Vec3) -> Result<Hull> {
        let axis = ["x", "y", "z"];
        let mut planes = vec![];
        for k in 0..3 {
            let (a, b) = (lo[k], hi[k]);
            if a.is_nan() || b.is_nan() || a == f64::INFINITY || b == f64::NEG_INFINITY {
                return Err(HydroError::InvalidParameter {
                    name: "box",
                    reason: format!(
                        "bounds on {} must be numbers, −∞ below or +∞ above, got {a} to {b}",
                        axis[k]
                    ),
                });
            }
            if a > b {
                return Err(HydroError::InvalidParameter {
                    name: "box",
                    reason: format!("lower bound {a} on {} exceeds upper bound {b}", axis[k]),
                });
            }
            let mut e = Vec3::zeros();
            e[k] = 1.0;
            if a.is_finite() {
                planes.push(Waterplane { n: -e, c: -a });
            }
            if b.is_finite() {
                planes.push(Waterplane { n: e, c: b });
            }
        }
        self.cut(&planes)
    }
}

/// The error for planes that leave nothing.
fn nothing_left() -> HydroError {
    HydroError::InvalidParameter {
        name: "planes",
        reason: "the planes leave nothing of the hull".into(),
    }
}

/// `mesh` (closed) clipped to n·p ≤ c and closed again by caps in the plane
/// (unit n). Vertices within `tol` of the plane count as on it. An empty
/// mesh when nothing is left.
fn clip_and_cap(
    mesh: &RawMesh,
    plane: &Waterplane,
    tol: f64,
) -> std::result::Result<RawMesh, String> {
    let n = plane.n;
    let height = |p: &[f64; 3]| n.x * p[0] + n.y * p[1] + n.z * p[2] - plane.c;
    let heights: Vec<f64> = mesh.vertices.iter().map(height).collect();
    let side: Vec<Side> = heights
        .iter()
        .map(|&h| {
            if h < -tol {
                Side::In
            } else if h > tol {
                Side::Out
            } else {
                Side::On
            }
        })
        .collect();
    if side.iter().all(|&s| s == Side::In) {
        return Ok(mesh.clone());
    }
    let mut vertices = mesh.vertices.clone();
    // Whether each vertex lies in the plane (on it, or made on an edge).
    let mut in_plane: Vec<bool> = side.iter().map(|&s| s == Side::On).collect();
    let mut crossing: KeyMap<(u32, u32), u32> = KeyMap::default();
    let mut triangles = Vec::with_capacity(mesh.triangles.len());
    let mut poly: Vec<u32> = Vec::with_capacity(4);
    for t in &mesh.triangles {
        let s = t.map(|i| side[i as usize]);
        if s.iter().all(|&x| x == Side::On) {
            // A face in the plane: boundary of the piece iff its outward
            // normal is +n.
            let p = t.map(|i| Vec3::from(mesh.vertices[i as usize]));
            if (p[1] - p[0]).cross(&(p[2] - p[0])).dot(&n) > 0.0 {
                triangles.push(*t);
            }
            continue;
        }
        if !s.contains(&Side::Out) {
            triangles.push(*t);
            continue;
        }
        if !s.contains(&Side::In) {
            continue;
        }
        poly.clear();
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            let (sa, sb) = (s[k], s[(k + 1) % 3]);
            if sa != Side::Out {
                poly.push(a);
            }
            if matches!((sa, sb), (Side::In, Side::Out) | (Side::Out, Side::In)) {
                let key = (a.min(b), a.max(b));
                let x = *crossing.entry(key).or_insert_with(|| {
                    let (p, q) = (mesh.vertices[key.0 as usize], mesh.vertices[key.1 as usize]);
                    let (hp, hq) = (heights[key.0 as usize], heights[key.1 as usize]);
                    let u = hp / (hp - hq);
                    vertices.push([
                        p[0] + u * (q[0] - p[0]),
                        p[1] + u * (q[1] - p[1]),
                        p[2] + u * (q[2] - p[2]),
                    ]);
                    in_plane.push(true);
                    (vertices.len() - 1) as u32
                });
                poly.push(x);
            }
        }
        for k in 1..poly.len().saturating_sub(1) {
            triangles.push([poly[0], poly[k], poly[k + 1]]);
        }
    }
    let mut out = RawMesh {
        vertices,
        triangles,
    };
    if out.triangles.is_empty() {
        return Ok(out);
    }
    let edges = out.boundary_edges();
    if let Some(&(a, b)) = edges
        .iter()
        .find(|(a, b)| !(in_plane[*a as usize] && in_plane[*b as usize]))
    {
        let p = out.vertices[a as usize];
        let q = out.vertices[b as usize];
        return Err(format!(
            "the mesh has an open edge off the plane, ({:.4}, {:.4}, {:.4})–({:.4}, {:.4}, {:.4})",
            p[0], p[1], p[2], q[0], q[1], q[2]
        ));
    }
    let near = |v: &[[f64; 3]], i: u32| {
        let p = v[i as usize];
        format!("({:.4}, {:.4}, {:.4})", p[0], p[1], p[2])
    };
    let loops = boundary_loops(&edges, Touching::Split).map_err(|e| match e {
        LoopError::NotClosed(v) | LoopError::NotSimple(v) | LoopError::Touch(v) => format!(
            "the section's boundary does not close near {}",
            near(&out.vertices, v)
        ),
    })?;
    // The caps run against the open edges, so that their edges pair.
    let loops = loops
        .into_iter()
        .map(|mut lp| {
            lp.reverse();
            lp
        })
        .collect();
    // The mesh's edges, which no cap diagonal may repeat.
    let taken: rustc_hash::FxHashSet<(u32, u32)> = out
        .triangles
        .iter()
        .flat_map(|t| (0..3).map(move |k| (t[k].min(t[(k + 1) % 3]), t[k].max(t[(k + 1) % 3]))))
        .collect();
    let taken = |a: u32, b: u32| taken.contains(&(a.min(b), a.max(b)));
    let mut caps = vec![];
    for (lp, holes) in nest_holes(&out.vertices, loops, plane) {
        let (tris, _) = cap_loop(&out.vertices, &lp, &holes, &taken).map_err(|reason| {
            format!(
                "the section loop of {} edges near {} {reason}",
                lp.len(),
                near(&out.vertices, lp[0])
            )
        })?;
        caps.extend(tris);
    }
    out.triangles.extend(caps);
    Ok(out)
}

/// A loop of vertices with its signed area about n (m²).
type Ring = (Vec<u32>, f64);

/// Sorts the loops of a section into caps: each outer loop (turning
/// anticlockwise about n) with the holes (loops turning clockwise) whose
/// vertices off it lie inside it, each hole going to the smallest such outer
/// loop. A hole with no outer loop around it is a cap of its own (it then
/// cancels the outer cap over it in every integral).
fn nest_holes(
    vertices: &[[f64; 3]],
    loops: Vec<Vec<u32>>,
    plane: &Waterplane,
) -> Vec<(Vec<u32>, Vec<Vec<u32>>)> {
    let (eu, ev) = plane.frame();
    let uv = |i: u32| {
        let p = Vec3::from(vertices[i as usize]);
        [eu.dot(&p), ev.dot(&p)]
    };
    let area = |lp: &[u32]| {
        (0..lp.len())
            .map(|k| {
                let (a, b) = (uv(lp[k]), uv(lp[(k + 1) % lp.len()]));
                a[0] * b[1] - a[1] * b[0]
            })
            .sum::<f64>()
            / 2.0
    };
    let (outers, holes): (Vec<Ring>, Vec<Ring>) = loops
        .into_iter()
        .map(|lp| {
            let a = area(&lp);
            (lp, a)
        })
        .partition(|(_, a)| *a >= 0.0);
    let inside = |lp: &[u32], p: [f64; 2]| {
        let mut odd = false;
        for k in 0..lp.len() {
            let (a, b) = (uv(lp[k]), uv(lp[(k + 1) % lp.len()]));
            if (a[1] > p[1]) != (b[1] > p[1])
                && p[0] < a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0])
            {
                odd = !odd;
            }
        }
        odd
    };
    let mut caps: Vec<(Vec<u32>, Vec<Vec<u32>>)> =
        outers.iter().map(|(lp, _)| (lp.clone(), vec![])).collect();
    for (hole, _) in holes {
        let around = |o: &Ring| {
            let mut off = hole.iter().filter(|v| !o.0.contains(v)).peekable();
            off.peek().is_some() && off.all(|&v| inside(&o.0, uv(v)))
        };
        match (0..outers.len())
            .filter(|&o| around(&outers[o]))
            .min_by(|&a, &b| outers[a].1.total_cmp(&outers[b].1))
        {
            Some(o) => caps[o].1.push(hole),
            None => caps.push((hole, vec![])),
        }
    }
    caps
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::builtin;

    #[test]
    fn loops_meeting_at_a_vertex_are_split_into_simple_loops() {
        // Two triangles 0-1-2 and 0-3-4 sharing vertex 0, walked as one.
        let edges = [(0, 1), (1, 2), (2, 0), (0, 3), (3, 4), (4, 0)];
        let loops = boundary_loops(&edges, Touching::Split).unwrap();
        assert_eq!(loops, vec![vec![0, 1, 2], vec![0, 3, 4]]);
        // A walk through the shared vertex mid-way: 1-0-3-4-0-2-1.
        let edges = [(1, 0), (0, 3), (3, 4), (4, 0), (0, 2), (2, 1)];
        let mut loops = boundary_loops(&edges, Touching::Split).unwrap();
        loops.sort();
        assert_eq!(loops, vec![vec![0, 3, 4], vec![1, 0, 2]]);
        assert_eq!(
            boundary_loops(&edges, Touching::Refuse),
            Err(LoopError::Touch(0))
        );
        assert_eq!(
            boundary_loops(&[(0, 1), (1, 2)], Touching::Split),
            Err(LoopError::NotClosed(2))
        );
    }

    #[test]
    fn a_cut_box_is_closed_and_shares_its_crossings() {
        let hull = Hull::from_mesh(builtin::box_hull(4.0, 2.0, 2.0, [4, 2, 2]).unwrap()).unwrap();
        let piece = hull
            .cut(&[Waterplane {
                n: Vec3::new(1.0, 0.3, 0.2),
                c: 0.4,
            }])
            .unwrap();
        assert!(piece.warnings().is_empty(), "{:?}", piece.warnings());
        let s = hull
            .submerged(&Waterplane::new(Vec3::new(1.0, 0.3, 0.2), 0.4 / 1.13f64.sqrt()).unwrap());
        assert!((piece.volume() - s.volume).abs() < 1e-12 * s.volume);
    }
}
