//! Making meshes as CAD tools export them into closed hulls: scaling to
//! metres, mirroring a half hull about the centreplane y = 0, and capping
//! planar open boundary loops (an open deck, a transom).
//!
//! planar open boundary loops (an open deck, a transom), and repairing
//! slivers and cracks narrower than a tolerance.
//!
//! Each operation returns a sentence saying what it did, for the user.

use crate::error::{HydroError, Result};
use crate::mesh::RawMesh;
use std::collections::HashMap;

/// The length unit of a mesh file's coordinates.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Units {
    /// Millimetres.
    Millimetre,
    /// Centimetres.
    Centimetre,
    /// Metres (the default).
    #[default]
    Metre,
    /// Inches (25.4 mm).
    Inch,
    /// Feet (0.3048 m).
    Foot,
}

impl Units {
    /// One unit in metres.
    pub fn metres(self) -> f64 {
        match self {
            Self::Millimetre => 1e-3,
            Self::Centimetre => 1e-2,
            Self::Metre => 1.0,
            Self::Inch => 0.0254,
            Self::Foot => 0.3048,
        }
    }

    /// The unit's symbol.
    pub fn symbol(self) -> &'static str {
        match self {
            Self::Millimetre => "mm",
            Self::Centimetre => "cm",
            Self::Metre => "m",
            Self::Inch => "in",
            Self::Foot => "ft",
        }
    }
}

impl std::str::FromStr for Units {
    type Err = HydroError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "mm" => Ok(Self::Millimetre),
            "cm" => Ok(Self::Centimetre),
            "m" => Ok(Self::Metre),
            "in" => Ok(Self::Inch),
            "ft" => Ok(Self::Foot),
            _ => Err(HydroError::InvalidParameter {
                name: "units",
                reason: format!("expected mm, cm, m, in or ft, got {s:?}"),
            }),
        }
    }
}

/// The least tolerance of [`RawMesh::repaired_cracks`], relative to the
/// mesh's extent: sixteen float32 rounding units (STL stores float32), so
/// that a vertex written on an edge by a CAD tool is found on it.
pub const REPAIR_RELATIVE_TOL: f64 = 1e-6;

impl RawMesh {
    /// Repairs slivers and cracks narrower than `tol` (m) that leave the
    /// mesh open or non-manifold; a mesh without boundary or non-manifold
    /// edges is returned as it is, with no note.
    ///
    /// 1. A sliver (a triangle whose least altitude, twice its area over its
    ///    longest edge, is ≤ `tol`) with a non-manifold edge or two boundary
    ///    edges (a flap hanging on an edge, its apex within `tol` of it) is
    ///    removed.
    /// 2. A T-junction (a boundary vertex within `tol` of the inside of a
    ///    boundary edge, the crack between a split edge and an unsplit one)
    ///    is welded: the edge's triangle is split at the vertex.
    ///
    /// Neither moves a vertex, so a closed result encloses the volume of
    /// the intended surface to within `tol` times the slivers' and cracks'
    /// length. Returns the mesh (unused vertices dropped) and one sentence
    /// per kind of repair done.
    pub fn repaired_cracks(&self, tol: f64) -> (Self, Vec<String>) {
        let undirected = |m: &Self| {
            let mut count: HashMap<(u32, u32), u32> = HashMap::with_capacity(m.triangles.len() * 3);
            for t in &m.triangles {
                for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
                    *count.entry((a.min(b), a.max(b))).or_insert(0) += 1;
                }
            }
            count
        };
        let count = undirected(self);
        if count.values().all(|&c| c == 2) || tol.is_nan() || tol <= 0.0 {
            return (self.clone(), vec![]);
        }
        let p = |m: &Self, i: u32| m.vertices[i as usize];
        let near = |q: [f64; 3]| format!("({:.4}, {:.4}, {:.4})", q[0], q[1], q[2]);
        let mut notes = vec![];
        let mut out = self.clone();
        // 1. Slivers hanging on the surface.
        let mut first = None;
        let before = out.triangles.len();
        out.triangles.retain(|t| {
            let c = [p(self, t[0]), p(self, t[1]), p(self, t[2])];
            let longest = (0..3)
                .map(|k| dot(sub(c[(k + 1) % 3], c[k]), sub(c[(k + 1) % 3], c[k])).sqrt())
                .fold(0.0, f64::max);
            let n = cross(sub(c[1], c[0]), sub(c[2], c[0]));
            let altitude = if longest > 0.0 {
                dot(n, n).sqrt() / longest
            } else {
                0.0
            };
            if altitude > tol {
                return true;
            }
            let uses = [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])]
                .map(|(a, b)| count[&(a.min(b), a.max(b))]);
            let open = uses.iter().filter(|&&u| u == 1).count();
            let hanging = uses.iter().any(|&u| u > 2) || open >= 2;
            if hanging {
                first.get_or_insert(c[0]);
            }
            !hanging
        });
        if let Some(q) = first {
            notes.push(format!(
                "removed {} sliver triangles (altitude ≤ {tol:e} m) hanging on the surface, first near {}",
                before - out.triangles.len(),
                near(q)
            ));
        }
        // 2. T-junctions along the boundary.
        let mut splits = 0usize;
        let mut first = None;
        for _ in 0..out.triangles.len().max(1) {
            let edges = out.boundary_edges();
            if edges.is_empty() {
                break;
            }
            let mut verts: Vec<u32> = edges.iter().flat_map(|&(a, b)| [a, b]).collect();
            verts.sort_unstable();
            verts.dedup();
            let mut found = None;
            'edges: for &(a, b) in &edges {
                let (pa, pb) = (p(&out, a), p(&out, b));
                let ab = sub(pb, pa);
                let len2 = dot(ab, ab);
                if len2 <= tol * tol {
                    continue;
                }
                let mut best: Option<(f64, u32)> = None;
                for &c in &verts {
                    if c == a || c == b {
                        continue;
                    }
                    let ac = sub(p(&out, c), pa);
                    let t = dot(ac, ab) / len2;
                    let off = sub(ac, ab.map(|x| x * t));
                    let l = len2.sqrt();
                    if t * l > tol
                        && (1.0 - t) * l > tol
                        && dot(off, off) <= tol * tol
                        && best.is_none_or(|(bt, _)| t < bt)
                    {
                        best = Some((t, c));
                    }
                }
                if let Some((_, c)) = best {
                    found = Some((a, b, c));
                    break 'edges;
                }
            }
            let Some((a, b, c)) = found else {
                break;
            };
            let Some(k) = out
                .triangles
                .iter()
                .position(|t| (0..3).any(|j| t[j] == a && t[(j + 1) % 3] == b))
            else {
                break;
            };
            let t = out.triangles[k];
            let j = (0..3).find(|&j| t[j] == a).unwrap_or(0);
            let x = t[(j + 2) % 3];
            out.triangles[k] = [a, c, x];
            out.triangles.push([c, b, x]);
            splits += 1;
            first.get_or_insert(p(&out, c));
        }
        if let Some(q) = first {
            notes.push(format!(
                "welded {splits} T-junctions (a vertex within {tol:e} m of an open edge, the edge split there), first near {}",
                near(q)
            ));
        }
        if notes.is_empty() {
            return (self.clone(), vec![]);
        }
        (out.compacted(), notes)
    }

    /// Every vertex multiplied by `factor`.
    pub fn scaled(mut self, factor: f64) -> Self {
        for v in &mut self.vertices {
            for c in v.iter_mut() {
                *c *= factor;
            }
        }
        self
    }

    /// The mesh without the vertices no triangle uses (indices renumbered
    /// in order; out-of-range indices are left for validation to report).
    pub fn compacted(&self) -> Self {
        let mut used = vec![u32::MAX; self.vertices.len()];
        let mut vertices = vec![];
        let mut triangles = Vec::with_capacity(self.triangles.len());
        for t in &self.triangles {
            if t.iter().any(|&i| i as usize >= self.vertices.len()) {
                return self.clone();
            }
            triangles.push(t.map(|i| {
                let u = &mut used[i as usize];
                if *u == u32::MAX {
                    *u = vertices.len() as u32;
                    vertices.push(self.vertices[i as usize]);
                }
                *u
            }));
        }
        Self {
            vertices,
            triangles,
        }
    }

    /// The directed boundary edges (a → b used once, b → a never), in the
    /// order of the triangles.
    pub(crate) fn boundary_edges(&self) -> Vec<(u32, u32)> {
        let mut count: HashMap<(u32, u32), u32> = HashMap::with_capacity(self.triangles.len() * 3);
        for t in &self.triangles {
            for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
                *count.entry((a, b)).or_insert(0) += 1;
            }
        }
        let mut out = vec![];
        for t in &self.triangles {
            for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
                if count[&(a, b)] == 1 && !count.contains_key(&(b, a)) {
                    out.push((a, b));
                }
            }
        }
        out
    }

    /// The half hull on one side of y = 0, open there, completed by its
    /// mirror image. Vertices within `tol` (m) of the centreplane are put on
    /// it and shared by both halves; faces lying in the centreplane (a
    /// closed half hull's flat side) are dropped first.
    pub fn mirrored(&self, tol: f64) -> Result<(Self, String)> {
        let this = self.compacted();
        let (mut ylo, mut yhi) = (f64::INFINITY, f64::NEG_INFINITY);
        for v in &this.vertices {
            ylo = ylo.min(v[1]);
            yhi = yhi.max(v[1]);
        }
        if this.vertices.is_empty() || (ylo < -tol && yhi > tol) {
            return Err(HydroError::InvalidMesh(format!(
                "mirror: a half hull must lie on one side of the centreplane y = 0, but this mesh spans y from {ylo:.6} to {yhi:.6} m"
            )));
        }
        if yhi - ylo <= tol {
            return Err(HydroError::InvalidMesh(
                "mirror: the mesh is flat in y (it lies in the centreplane)".into(),
            ));
        }
        let mut half = this;
        let on: Vec<bool> = half.vertices.iter().map(|v| v[1].abs() <= tol).collect();
        for (v, &o) in half.vertices.iter_mut().zip(&on) {
            if o {
                v[1] = 0.0;
            }
        }
        let before = half.triangles.len();
        half.triangles
            .retain(|t| !t.iter().all(|&i| on[i as usize]));
        let dropped = before - half.triangles.len();
        let open_on_plane = half
            .boundary_edges()
            .iter()
            .filter(|(a, b)| on[*a as usize] && on[*b as usize])
            .count();
        if open_on_plane == 0 {
            return Err(HydroError::InvalidMesh(
                "mirror: the mesh has no open edges on the centreplane y = 0, so it is not a half hull".into(),
            ));
        }
        let n = half.vertices.len();
        let mut map = Vec::with_capacity(n);
        for (i, &o) in on.iter().enumerate() {
            if o {
                map.push(i as u32);
            } else {
                let v = half.vertices[i];
                map.push(half.vertices.len() as u32);
                half.vertices.push([v[0], -v[1], v[2]]);
            }
        }
        let added = half.triangles.len();
        for k in 0..added {
            let t = half.triangles[k];
            half.triangles
                .push([map[t[0] as usize], map[t[2] as usize], map[t[1] as usize]]);
        }
        let mut note = format!(
            "mirrored the half hull about y = 0: {added} triangles added, joined along {open_on_plane} open edges on the centreplane"
        );
        if dropped > 0 {
            note.push_str(&format!(
                " ({dropped} faces lying in the centreplane were removed)"
            ));
        }
        Ok((half, note))
    }

    /// Caps every open boundary loop with triangles in its plane (an open
    /// deck or transom). Each loop must be planar to within 1e-3 of its
    /// diameter; the cap uses the loop's own vertices only, so the mesh
    /// stays watertight. Returns the mesh and one sentence per loop (none
    /// when the mesh has no open boundary).
    pub fn closed_planar_loops(&self) -> Result<(Self, Vec<String>)> {
        let edges = self.boundary_edges();
        let mut out = self.clone();
        if edges.is_empty() {
            return Ok((
                out,
                vec!["close deck: the mesh has no open boundary".into()],
            ));
        }
        let near = |i: u32| {
            let p = self.vertices[i as usize];
            format!("({:.4}, {:.4}, {:.4})", p[0], p[1], p[2])
        };
        let loops = boundary_loops(&edges, Touching::Refuse).map_err(|e| {
            HydroError::InvalidMesh(match e {
                LoopError::Touch(v) => format!(
                    "close deck: open boundary loops touch at the vertex near {}; separate them in the CAD tool",
                    near(v)
                ),
                LoopError::NotSimple(v) => format!(
                    "close deck: the open boundary near {} does not form a simple loop",
                    near(v)
                ),
                LoopError::NotClosed(v) => format!(
                    "close deck: the open boundary near {} does not form a closed loop",
                    near(v)
                ),
            })
        })?;
        let mut notes = vec![];
        for mut lp in loops {
            // The cap runs the other way round, so that its edges pair with
            // the boundary's.
            lp.reverse();
            let (tris, plane) =
                cap_loop(&self.vertices, &lp, &[], &|_, _| false).map_err(|reason| {
                    HydroError::InvalidMesh(format!(
                        "close deck: the open boundary loop of {} edges near {} {reason}",
                        lp.len(),
                        near(lp[0])
                    ))
                })?;
            notes.push(format!(
                "closed an open boundary loop of {} edges {plane} with {} triangles",
                lp.len(),
                tris.len()
            ));
            out.triangles.extend(tris);
        }
        Ok((out, notes))
    }
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// What [`boundary_loops`] does where several boundary loops pass through
/// one vertex.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Touching {
    /// Report it ([`LoopError::Touch`]).
    Refuse,
    /// Split the closed walk there into simple loops.
    Split,
}

/// Why directed boundary edges do not chain into simple closed loops, with
/// the vertex where it shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum LoopError {
    /// Two loops pass through this vertex (with [`Touching::Refuse`]).
    Touch(u32),
    /// A loop comes back to this vertex before closing.
    NotSimple(u32),
    /// No edge leaves this vertex: the boundary is not closed.
    NotClosed(u32),
}

/// Chains directed edges a → b into closed loops, each the list of its
/// vertices in the edges' direction (the edge back to the first vertex is
/// implied). Every edge is used once. With [`Touching::Split`], loops that
/// meet at a vertex are walked as one closed walk and split there into
/// simple loops (any split pairs every edge, which is all the caps need).
pub(crate) fn boundary_loops(
    edges: &[(u32, u32)],
    touching: Touching,
) -> std::result::Result<Vec<Vec<u32>>, LoopError> {
    let mut next: HashMap<u32, Vec<u32>> = HashMap::with_capacity(edges.len());
    for &(a, b) in edges {
        let out = next.entry(a).or_default();
        out.push(b);
        if touching == Touching::Refuse && out.len() > 1 {
            return Err(LoopError::Touch(a));
        }
    }
    // The next unused edge out of each vertex.
    let mut cursor: HashMap<u32, usize> = HashMap::with_capacity(next.len());
    let mut take = |v: u32| -> Option<u32> {
        let out = next.get(&v)?;
        let k = cursor.entry(v).or_insert(0);
        let w = out.get(*k).copied()?;
        *k += 1;
        Some(w)
    };
    let mut loops = vec![];
    let mut on_walk: HashMap<u32, usize> = HashMap::new();
    for &(start, _) in edges {
        let Some(mut v) = take(start) else {
            continue;
        };
        // The closed walk start → … → start, split into simple loops at
        // repeated vertices: `stack` holds the walk since the last split,
        // `on_walk` the position of each of its vertices.
        let mut stack = vec![start];
        on_walk.clear();
        on_walk.insert(start, 0);
        loop {
            if let Some(&i) = on_walk.get(&v) {
                if v != start && touching == Touching::Refuse {
                    return Err(LoopError::NotSimple(v));
                }
                for u in &stack[i + 1..] {
                    on_walk.remove(u);
                }
                loops.push(stack.split_off(i));
                stack.push(v);
                if v == start {
                    break;
                }
            } else {
                on_walk.insert(v, stack.len());
                stack.push(v);
            }
            v = take(v).ok_or(LoopError::NotClosed(v))?;
        }
    }
    Ok(loops)
}

/// Triangulates the loop `lp` (vertex indices, in the cap's orientation)
/// with its `holes` (loops turning the other way, inside it) in its mean
/// plane, by ear clipping with holes (mapbox's earcut, the `earcutr`
/// crate). Every vertex of the loops is a corner of the cap, also where
/// earcut passes over a point on a straight run: such a point splits the
/// triangle edge it lies on, so that the cap's edges pair with the loops'.
/// A diagonal of the cap that is already an edge of the mesh (`taken`, as
/// where a cut passes along a concave corner's edge) is flipped, so that no
/// edge gets more than two triangles. The cap's area must equal the loops'
/// own (shoelace) area to 1e-9, else it is refused. Returns the triangles
/// and a description of the plane, or why it cannot.
pub(crate) fn cap_loop(
    vertices: &[[f64; 3]],
    lp: &[u32],
    holes: &[Vec<u32>],
    taken: &dyn Fn(u32, u32) -> bool,
) -> std::result::Result<(Vec<[u32; 3]>, String), String> {
    let pts: Vec<[f64; 3]> = lp.iter().map(|&i| vertices[i as usize]).collect();
    let n = pts.len();
    let mut centre = [0.0; 3];
    for p in &pts {
        for k in 0..3 {
            centre[k] += p[k] / n as f64;
        }
    }
    // Newell's normal: twice the vector area, along which the loop turns
    // anticlockwise.
    let mut area = [0.0; 3];
    for i in 0..n {
        let c = cross(sub(pts[i], centre), sub(pts[(i + 1) % n], centre));
        for k in 0..3 {
            area[k] += c[k];
        }
    }
    let norm = dot(area, area).sqrt();
    let diameter = pts
        .iter()
        .map(|p| dot(sub(*p, centre), sub(*p, centre)).sqrt())
        .fold(0.0, f64::max)
        * 2.0;
    if n < 3 || norm.is_nan() || norm <= 1e-12 * diameter * diameter {
        return Err("encloses no area".into());
    }
    let nrm = area.map(|a| a / norm);
    let offset = dot(nrm, centre);
    let off = pts
        .iter()
        .copied()
        .chain(holes.iter().flatten().map(|&i| vertices[i as usize]))
        .map(|p| (dot(nrm, p) - offset).abs())
        .fold(0.0, f64::max);
    if off > 1e-3 * diameter {
        return Err(format!(
            "is not planar: its points are up to {off:.4} m off their mean plane; only planar openings such as a flat deck or a transom can be closed (a half hull needs mirroring first)"
        ));
    }
    // An in-plane frame (u, v, n), right-handed.
    let helper = if nrm[0].abs() < 0.9 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let u = {
        let c = cross(helper, nrm);
        let l = dot(c, c).sqrt();
        c.map(|x| x / l)
    };
    let v = cross(nrm, u);
    // The loops' vertices in order (outer, then each hole) and their (u, v).
    let ids: Vec<u32> = lp.iter().chain(holes.iter().flatten()).copied().collect();
    let q: Vec<[f64; 2]> = ids
        .iter()
        .map(|&i| {
            let d = sub(vertices[i as usize], centre);
            [dot(d, u), dot(d, v)]
        })
        .collect();
    let eps = 1e-12 * diameter * diameter;
    let orient = |a: [f64; 2], b: [f64; 2], c: [f64; 2]| {
        (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    };
    let flat: Vec<f64> = q.iter().flatten().copied().collect();
    let mut starts = Vec::with_capacity(holes.len());
    let mut at = n;
    for h in holes {
        starts.push(at);
        at += h.len();
    }
    let corners = earcutr::earcut(&flat, &starts, 2)
        .map_err(|e| format!("cannot be triangulated ({e:?}): it crosses itself in its plane"))?;
    // Triangles as positions in `ids`, turning as the outer loop does.
    let mut tris: Vec<[usize; 3]> = corners
        .chunks_exact(3)
        .map(|t| {
            if orient(q[t[0]], q[t[1]], q[t[2]]) < 0.0 {
                [t[0], t[2], t[1]]
            } else {
                [t[0], t[1], t[2]]
            }
        })
        .collect();
    // Earcut leaves out a point on a straight run between its neighbours,
    // or takes it as the middle corner of a triangle of no area: such a
    // triangle is dropped, and each such point splits the triangle edges
    // through it, so that the cap's edges pair with the loops'.
    let flat_tri = |t: &[usize; 3]| orient(q[t[0]], q[t[1]], q[t[2]]).abs() <= eps;
    let between = |p: usize, a: usize, b: usize| {
        let (pa, pb, pp) = (q[a], q[b], q[p]);
        orient(pa, pb, pp).abs() <= eps
            && (pp[0] - pa[0]) * (pp[0] - pb[0]) + (pp[1] - pa[1]) * (pp[1] - pb[1]) < 0.0
    };
    let mut points: Vec<usize> = vec![];
    tris.retain(|t| {
        if !flat_tri(t) {
            return true;
        }
        points.extend(
            (0..3)
                .filter(|&k| between(t[k], t[(k + 1) % 3], t[(k + 2) % 3]))
                .map(|k| t[k]),
        );
        false
    });
    let mut used = vec![false; ids.len()];
    for t in &tris {
        for &c in t {
            used[c] = true;
        }
    }
    points.extend((0..ids.len()).filter(|&p| !used[p]));
    points.sort_unstable();
    points.dedup();
    for p in points {
        let mut k = 0;
        let mut split = used[p];
        while k < tris.len() {
            let t = tris[k];
            if let Some(e) = (0..3).find(|&e| between(p, t[e], t[(e + 1) % 3])) {
                let (a, b, c) = (t[e], t[(e + 1) % 3], t[(e + 2) % 3]);
                tris[k] = [a, p, c];
                tris.push([p, b, c]);
                split = true;
            }
            k += 1;
        }
        if !split {
            return Err("cannot be triangulated: a corner lies on no edge of the cap".into());
        }
    }
    // Diagonals that are already mesh edges are flipped (their two
    // triangles form a convex quadrilateral, else the cap is refused).
    let (mut k, mut flips) = (0, 0);
    while k < tris.len() {
        let t = tris[k];
        let Some(e) = (0..3).find(|&e| {
            let (a, b) = (t[e], t[(e + 1) % 3]);
            taken(ids[a], ids[b])
                && tris
                    .iter()
                    .any(|u| (0..3).any(|f| u[f] == b && u[(f + 1) % 3] == a))
        }) else {
            k += 1;
            continue;
        };
        let (a, b, c) = (t[e], t[(e + 1) % 3], t[(e + 2) % 3]);
        let Some(m) = tris
            .iter()
            .position(|u| (0..3).any(|f| u[f] == b && u[(f + 1) % 3] == a))
        else {
            k += 1;
            continue;
        };
        let u = tris[m];
        let Some(d) = u.iter().copied().find(|&x| x != a && x != b) else {
            k += 1;
            continue;
        };
        flips += 1;
        if flips > tris.len() || orient(q[c], q[a], q[d]) <= eps || orient(q[d], q[b], q[c]) <= eps
        {
            return Err(
                "cannot be triangulated: a diagonal of its cap is an edge of the mesh".into(),
            );
        }
        tris[k] = [c, a, d];
        tris[m] = [d, b, c];
    }
    // The cap's area against the loops' own.
    let ring_area = |r: &[usize]| {
        (0..r.len())
            .map(|k| {
                let (a, b) = (q[r[k]], q[r[(k + 1) % r.len()]]);
                a[0] * b[1] - a[1] * b[0]
            })
            .sum::<f64>()
            / 2.0
    };
    let mut loops_area = ring_area(&(0..n).collect::<Vec<_>>());
    for (h, &s0) in holes.iter().zip(&starts) {
        loops_area -= ring_area(&(s0..s0 + h.len()).collect::<Vec<_>>()).abs();
    }
    let cap_area: f64 = tris
        .iter()
        .map(|t| orient(q[t[0]], q[t[1]], q[t[2]]) / 2.0)
        .sum();
    if tris.is_empty() || (cap_area - loops_area).abs() > 1e-9 * loops_area.abs().max(eps) {
        return Err(format!(
            "cannot be triangulated: the cap's area {cap_area:.6e} m² is not the loop's {loops_area:.6e} m²"
        ));
    }
    let tris: Vec<[u32; 3]> = tris.iter().map(|t| t.map(|c| ids[c])).collect();
    let axis = ["x", "y", "z"];
    let plane = match (0..3).find(|&k| nrm[k].abs() > 1.0 - 1e-9) {
        Some(k) => format!("in the plane {} = {:.4}", axis[k], centre[k]),
        None => format!(
            "in the plane through ({:.4}, {:.4}, {:.4}) with normal ({:.4}, {:.4}, {:.4})",
            centre[0], centre[1], centre[2], nrm[0], nrm[1], nrm[2]
        ),
    };
    Ok((tris, format!("{plane} (area {:.4} m²)", norm / 2.0)))
}
