//! The checked hull: a closed, 2-manifold, outward-oriented triangle mesh
//! over a parry3d-f64 `TriMesh`, with its triangles also laid out flat for
//! the clipping kernel.

use crate::clip::{Cutter, Sums};
use crate::error::{HydroError, Result};
use crate::math::Vec3;
use crate::mesh::RawMesh;
use crate::waterplane::Waterplane;
use parry3d_f64::shape::{TriMesh, TriMeshFlags};
use rayon::prelude::*;
use std::path::Path;

/// Triangles per parallel work item: fixed, so that sums are reduced in the
/// same order whatever the number of threads (bitwise-identical results).
const CHUNK: usize = 16 * 1024;

/// A hull: a closed triangle mesh bounding a solid, in ship axes (m).
#[derive(Clone)]
pub struct Hull {
    raw: RawMesh,
    trimesh: TriMesh,
    /// The local origin (bounding-box centre): the kernel works relative to
    /// it, so that rigid moves of the mesh cost no accuracy.
    origin: Vec3,
    /// Corners of each triangle relative to `origin`, flat and contiguous.
    tris: Vec<[f64; 9]>,
    lo: Vec3,
    hi: Vec3,
    volume: f64,
    centroid: Vec3,
    warnings: Vec<String>,
}

impl std::fmt::Debug for Hull {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Hull")
            .field("triangles", &self.tris.len())
            .field("volume", &self.volume)
            .field("lo", &self.lo)
            .field("hi", &self.hi)
            .finish()
    }
}

impl Hull {
    /// Checks `raw` (closed, manifold, oriented, positive volume; a mesh
    /// with all faces inverted is flipped with a warning) and builds the hull.
    pub fn from_mesh(raw: RawMesh) -> Result<Self> {
        let (raw, warnings) = raw.validated()?;
        let vertices: Vec<parry3d_f64::math::Vector> =
            raw.vertices.iter().map(|p| parry3d_f64::math::Vector::new(p[0], p[1], p[2])).collect();
        let trimesh = TriMesh::with_flags(vertices, raw.triangles.clone(), TriMeshFlags::ORIENTED)
            .map_err(|e| HydroError::InvalidMesh(format!("parry rejected the mesh: {e:?}")))?;
        let mut lo = Vec3::repeat(f64::INFINITY);
        let mut hi = Vec3::repeat(f64::NEG_INFINITY);
        for p in &raw.vertices {
            let p = Vec3::new(p[0], p[1], p[2]);
            lo = lo.inf(&p);
            hi = hi.sup(&p);
        }
        let origin = (lo + hi) / 2.0;
        let tris: Vec<[f64; 9]> = raw
            .triangles
            .iter()
            .map(|t| {
                let mut out = [0.0; 9];
                for (k, &i) in t.iter().enumerate() {
                    let p = raw.vertices[i as usize];
                    out[3 * k] = p[0] - origin.x;
                    out[3 * k + 1] = p[1] - origin.y;
                    out[3 * k + 2] = p[2] - origin.z;
                }
                out
            })
            .collect();
        let mut hull = Self { raw, trimesh, origin, tris, lo, hi, volume: 0.0, centroid: Vec3::zeros(), warnings };
        // Everything is under a plane above the top.
        let top = Waterplane { n: Vec3::z(), c: hi.z + 1.0 + (hi - lo).norm() };
        let s = hull.sums(&top);
        hull.volume = s.vol6 / 6.0;
        hull.centroid = Vec3::from(s.mom24) / s.vol6 * (6.0 / 24.0) + origin;
        Ok(hull)
    }

    /// Reads a hull from an STL (binary or ASCII) or OBJ file.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Self> {
        Self::from_mesh(crate::io::read_mesh(path.as_ref())?)
    }

    /// A hull from a file path or a built-in spec such as
    /// `box:L=10,B=10,D=10` (see [`crate::spec`]).
    pub fn from_spec_or_path(s: &str) -> Result<Self> {
        if crate::spec::looks_like_spec(s) { Self::from_mesh(crate::spec::parse(s)?) } else { Self::from_file(s) }
    }

    /// The checked mesh as parry's `TriMesh`.
    pub fn trimesh(&self) -> &TriMesh {
        &self.trimesh
    }

    /// The checked indexed mesh.
    pub fn mesh(&self) -> &RawMesh {
        &self.raw
    }

    /// Warnings raised while checking the mesh (e.g. re-orientation).
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// The number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.tris.len()
    }

    /// The total enclosed volume (m³).
    pub fn volume(&self) -> f64 {
        self.volume
    }

    /// The centroid of the enclosed volume (m).
    pub fn centroid(&self) -> Vec3 {
        self.centroid
    }

    /// The bounding box (lowest and highest corners, m).
    pub fn bounds(&self) -> (Vec3, Vec3) {
        (self.lo, self.hi)
    }

    /// The hull-local origin used by the kernel.
    pub(crate) fn origin(&self) -> Vec3 {
        self.origin
    }

    /// The flat triangles, relative to the local origin.
    pub(crate) fn triangles(&self) -> &[[f64; 9]] {
        &self.tris
    }

    /// The kernel's view of a plane given in ship coordinates.
    pub fn cutter(&self, plane: &Waterplane) -> Cutter {
        let (eu, ev) = plane.frame();
        Cutter { n: plane.n, c: plane.c - plane.n.dot(&self.origin), eu, ev }
    }

    /// The range of n·p over the vertices, in ship coordinates: the plane
    /// offsets at which the hull just touches and just leaves the water.
    pub fn offset_range(&self, n: &Vec3) -> (f64, f64) {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for p in &self.raw.vertices {
            let h = n.x * p[0] + n.y * p[1] + n.z * p[2];
            lo = lo.min(h);
            hi = hi.max(h);
        }
        (lo, hi)
    }

    /// Sums over all triangles for a plane in ship coordinates.
    pub fn sums(&self, plane: &Waterplane) -> Sums {
        let cut = self.cutter(plane);
        sum_triangles(&cut, &self.tris)
    }
}

/// Sums the kernel over `tris` in fixed-size chunks, reduced in order.
pub(crate) fn sum_triangles(cut: &Cutter, tris: &[[f64; 9]]) -> Sums {
    let chunk = |ch: &[[f64; 9]]| {
        let mut s = Sums::zero();
        for t in ch {
            cut.triangle(t, &mut s);
        }
        s
    };
    if tris.len() <= CHUNK {
        return chunk(tris);
    }
    let parts: Vec<Sums> = tris.par_chunks(CHUNK).map(chunk).collect();
    let mut total = Sums::zero();
    for p in &parts {
        total.add(p);
    }
    total
}

/// Sums the kernel over the triangles `band` (indices into `tris`), in
/// fixed-size chunks reduced in order, starting from `base`.
pub(crate) fn sum_band(cut: &Cutter, tris: &[[f64; 9]], band: &[u32], base: &Sums) -> Sums {
    let chunk = |ch: &[u32]| {
        let mut s = Sums::zero();
        for &i in ch {
            cut.triangle(&tris[i as usize], &mut s);
        }
        s
    };
    let mut total = *base;
    if band.len() <= CHUNK {
        total.add(&chunk(band));
        return total;
    }
    let parts: Vec<Sums> = band.par_chunks(CHUNK).map(chunk).collect();
    for p in &parts {
        total.add(p);
    }
    total
}
