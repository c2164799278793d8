//! Indexed triangle meshes: welding coincident vertices and checking that a
//! mesh bounds a solid (closed, 2-manifold, consistently oriented, positive
//! volume).

use crate::error::{HydroError, Result};
use std::collections::HashMap;

/// A raw indexed mesh as read from a file or built by a generator.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RawMesh {
    /// Vertex positions (m).
    pub vertices: Vec<[f64; 3]>,
    /// Triangles as indices into `vertices`, counter-clockwise seen from outside.
    pub triangles: Vec<[u32; 3]>,
}

impl RawMesh {
    /// A mesh from a triangle soup (three corners per triangle).
    pub fn from_soup(soup: &[[[f64; 3]; 3]]) -> Self {
        let mut vertices = Vec::with_capacity(soup.len() * 3);
        let mut triangles = Vec::with_capacity(soup.len());
        for t in soup {
            let i = vertices.len() as u32;
            vertices.extend_from_slice(t);
            triangles.push([i, i + 1, i + 2]);
        }
        Self {
            vertices,
            triangles,
        }
    }

    /// Merges vertices closer than `tol` (m) and drops triangles that become
    /// degenerate (two equal corners). Deterministic: the first vertex of a
    /// cluster is kept.
    pub fn weld(&self, tol: f64) -> Self {
        let cell = if tol > 0.0 { tol } else { f64::MIN_POSITIVE };
        let key = |p: &[f64; 3]| {
            [
                (p[0] / cell).floor() as i64,
                (p[1] / cell).floor() as i64,
                (p[2] / cell).floor() as i64,
            ]
        };
        let mut grid: HashMap<[i64; 3], Vec<u32>> = HashMap::new();
        let mut vertices: Vec<[f64; 3]> = Vec::new();
        let mut remap = Vec::with_capacity(self.vertices.len());
        for p in &self.vertices {
            let k = key(p);
            let mut found = None;
            'search: for dx in -1..=1 {
                for dy in -1..=1 {
                    for dz in -1..=1 {
                        if let Some(list) = grid.get(&[k[0] + dx, k[1] + dy, k[2] + dz]) {
                            for &j in list {
                                let q = vertices[j as usize];
                                let d2 = (p[0] - q[0]).powi(2)
                                    + (p[1] - q[1]).powi(2)
                                    + (p[2] - q[2]).powi(2);
                                if d2 <= tol * tol {
                                    found = Some(j);
                                    break 'search;
                                }
                            }
                        }
                    }
                }
            }
            let j = found.unwrap_or_else(|| {
                let j = vertices.len() as u32;
                vertices.push(*p);
                grid.entry(k).or_default().push(j);
                j
            });
            remap.push(j);
        }
        let triangles = self
            .triangles
            .iter()
            .map(|t| {
                [
                    remap[t[0] as usize],
                    remap[t[1] as usize],
                    remap[t[2] as usize],
                ]
            })
            .filter(|t| t[0] != t[1] && t[1] != t[2] && t[2] != t[0])
            .collect();
        Self {
            vertices,
            triangles,
        }
    }

    /// The signed volume enclosed (positive for outward normals), by signed
    /// tetrahedra about the first vertex.
    pub fn signed_volume(&self) -> f64 {
        let o = self.vertices.first().copied().unwrap_or_default();
        let rel = |i: u32| {
            let p = self.vertices[i as usize];
            [p[0] - o[0], p[1] - o[1], p[2] - o[2]]
        };
        self.triangles
            .iter()
            .map(|t| {
                let (a, b, c) = (rel(t[0]), rel(t[1]), rel(t[2]));
                a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                    + a[2] * (b[0] * c[1] - b[1] * c[0])
            })
            .sum::<f64>()
            / 6.0
    }

    /// Checks that the mesh bounds a solid and orients it outward.
    ///
    /// Returns the (possibly re-oriented) mesh and any warnings. A mesh whose
    /// faces are all inverted is flipped with a warning; anything else wrong
    /// is an [`HydroError::InvalidMesh`] naming the problem and where it is.
    pub fn validated(mut self) -> Result<(Self, Vec<String>)> {
        if self.triangles.is_empty() {
            return Err(HydroError::InvalidMesh("empty mesh: no triangles".into()));
        }
        let nv = self.vertices.len();
        for (k, t) in self.triangles.iter().enumerate() {
            if t.iter().any(|&i| i as usize >= nv) {
                return Err(HydroError::InvalidMesh(format!(
                    "triangle {k} refers to vertex {} but the mesh has {nv} vertices",
                    t.iter().max().copied().unwrap_or(0)
                )));
            }
        }
        if let Some(p) = self
            .vertices
            .iter()
            .find(|p| p.iter().any(|c| !c.is_finite()))
        {
            return Err(HydroError::InvalidMesh(format!(
                "non-finite vertex coordinate ({}, {}, {})",
                p[0], p[1], p[2]
            )));
        }
        // Directed edge counts.
        let mut directed: HashMap<(u32, u32), u32> =
            HashMap::with_capacity(self.triangles.len() * 3);
        for t in &self.triangles {
            for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
                *directed.entry((a, b)).or_insert(0) += 1;
            }
        }
        let (mut boundary, mut nonmanifold, mut misoriented) = (0usize, 0usize, 0usize);
        let (mut first_b, mut first_n, mut first_m) = (None, None, None);
        for t in &self.triangles {
            for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
                let fwd = directed[&(a, b)];
                let back = directed.get(&(b, a)).copied().unwrap_or(0);
                let mid = {
                    let (p, q) = (self.vertices[a as usize], self.vertices[b as usize]);
                    [
                        (p[0] + q[0]) / 2.0,
                        (p[1] + q[1]) / 2.0,
                        (p[2] + q[2]) / 2.0,
                    ]
                };
                if fwd + back == 1 {
                    boundary += 1;
                    first_b.get_or_insert(mid);
                } else if fwd + back > 2 {
                    nonmanifold += 1;
                    first_n.get_or_insert(mid);
                } else if fwd == 2 {
                    misoriented += 1;
                    first_m.get_or_insert(mid);
                }
            }
        }
        let near = |p: [f64; 3]| format!("({:.4}, {:.4}, {:.4})", p[0], p[1], p[2]);
        if let Some(p) = first_b {
            return Err(HydroError::InvalidMesh(format!(
                "open mesh: {boundary} boundary edges, first near {}",
                near(p)
            )));
        }
        if let Some(p) = first_n {
            return Err(HydroError::InvalidMesh(format!(
                "non-manifold mesh: {nonmanifold} edge uses shared by more than two triangles, first near {}",
                near(p)
            )));
        }
        if let Some(p) = first_m {
            return Err(HydroError::InvalidMesh(format!(
                "inconsistently oriented mesh: {} edges run the same way in both of their triangles, first near {}",
                misoriented / 2,
                near(p)
            )));
        }
        let mut warnings = vec![];
        let v = self.signed_volume();
        let scale = self.extent().max(f64::MIN_POSITIVE);
        if v.is_nan() || v.abs() <= 1e-12 * scale.powi(3) {
            return Err(HydroError::InvalidMesh(format!(
                "mesh encloses no volume (signed volume {v:e} m³)"
            )));
        }
        if v < 0.0 {
            for t in &mut self.triangles {
                t.swap(1, 2);
            }
            warnings.push(format!(
                "all faces were inverted (signed volume {v:.6} m³); the mesh was re-oriented outward"
            ));
        }
        Ok((self, warnings))
    }

    /// The largest extent of the bounding box (m).
    pub fn extent(&self) -> f64 {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for p in &self.vertices {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        (0..3).map(|k| hi[k] - lo[k]).fold(0.0, f64::max)
    }
}
