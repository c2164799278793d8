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

/// Triangles per block: the unit of the coarse test against the plane.
pub const BLOCK: usize = 128;

/// Blocks per parallel work item: fixed, so that sums are reduced in the
/// same order whatever the number of threads (bitwise-identical results).
const BLOCKS_PER_TASK: usize = 64;

/// A run of consecutive triangles: its bounding box (centre and half
/// extents, padded so that the coarse test never decides a triangle with a
/// corner within round-off of the plane) and its sums when wholly wet.
#[derive(Debug, Clone, Copy)]
struct Block {
    start: u32,
    end: u32,
    centre: Vec3,
    half: Vec3,
    wet: Sums,
}

/// The Morton (Z-order) key of a point quantised to 21 bits per axis.
fn morton(q: [u64; 3]) -> u64 {
    let spread = |mut v: u64| {
        v &= 0x1f_ffff;
        v = (v | v << 32) & 0x1f00000000ffff;
        v = (v | v << 16) & 0x1f0000ff0000ff;
        v = (v | v << 8) & 0x100f00f00f00f00f;
        v = (v | v << 4) & 0x10c30c30c30c30c3;
        (v | v << 2) & 0x1249249249249249
    };
    spread(q[0]) | spread(q[1]) << 1 | spread(q[2]) << 2
}

/// A hull: a closed triangle mesh bounding a solid, in ship axes (m).
#[derive(Clone)]
pub struct Hull {
    raw: RawMesh,
    trimesh: TriMesh,
    /// The local origin (bounding-box centre): the kernel works relative to
    /// it, so that rigid moves of the mesh cost no accuracy.
    origin: Vec3,
    /// Corners of each triangle relative to `origin`, flat and contiguous,
    /// sorted along a Morton curve so that neighbours in memory are
    /// neighbours in space.
    tris: Vec<[f64; 9]>,
    /// Runs of [`BLOCK`] consecutive triangles with their bounding boxes and
    /// the sums they contribute when wholly submerged.
    blocks: Vec<Block>,
    lo: Vec3,
    hi: Vec3,
    volume: f64,
    centroid: Vec3,
    warnings: Vec<String>,
    /// What the loading options did to the mesh (scaling, caps, mirroring).
    notes: Vec<String>,
    /// Compartments whose buoyancy is lost (damage), with permeability μ.
    lost: Vec<(Hull, f64)>,
    /// The blocks' surface moments for the wave kernel, built on first use.
    wave_moments: std::sync::OnceLock<crate::moments::WaveBlocks>,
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
        let vertices: Vec<parry3d_f64::math::Vector> = raw
            .vertices
            .iter()
            .map(|p| parry3d_f64::math::Vector::new(p[0], p[1], p[2]))
            .collect();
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
        let mut tris: Vec<[f64; 9]> = raw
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
        let span = (hi - lo).map(|v| v.max(f64::MIN_POSITIVE));
        let key = |t: &[f64; 9]| {
            let q = |k: usize| {
                let c = (t[k] + t[k + 3] + t[k + 6]) / 3.0 + origin[k] - lo[k];
                ((c / span[k]).clamp(0.0, 1.0) * 2_097_151.0) as u64
            };
            morton([q(0), q(1), q(2)])
        };
        tris.sort_by_cached_key(key);
        let pad = 1e-9 * (hi - lo).norm();
        let blocks = tris
            .chunks(BLOCK)
            .enumerate()
            .map(|(k, ch)| {
                let (mut blo, mut bhi) =
                    (Vec3::repeat(f64::INFINITY), Vec3::repeat(f64::NEG_INFINITY));
                let mut wet = Sums::zero();
                let all_wet = Cutter {
                    n: Vec3::z(),
                    c: f64::INFINITY,
                    eu: Vec3::x(),
                    ev: Vec3::y(),
                };
                for t in ch {
                    for j in 0..3 {
                        let p = Vec3::new(t[3 * j], t[3 * j + 1], t[3 * j + 2]);
                        blo = blo.inf(&p);
                        bhi = bhi.sup(&p);
                    }
                    all_wet.triangle(t, &mut wet);
                }
                let start = (k * BLOCK) as u32;
                Block {
                    start,
                    end: start + ch.len() as u32,
                    centre: (blo + bhi) / 2.0,
                    half: (bhi - blo) / 2.0 + Vec3::repeat(pad),
                    wet,
                }
            })
            .collect();
        let mut hull = Self {
            raw,
            trimesh,
            origin,
            tris,
            blocks,
            lo,
            hi,
            volume: 0.0,
            centroid: Vec3::zeros(),
            warnings,
            notes: vec![],
            lost: vec![],
            wave_moments: std::sync::OnceLock::new(),
        };
        // Everything is under a plane above the top.
        let top = Waterplane {
            n: Vec3::z(),
            c: hi.z + 1.0 + (hi - lo).norm(),
        };
        let s = hull.sums(&top);
        hull.volume = s.vol6 / 6.0;
        hull.centroid = Vec3::from(s.mom24) / s.vol6 * (6.0 / 24.0) + origin;
        Ok(hull)
    }

    /// The hull of a prepared mesh, with the preparation's warnings first
    /// and its notes (see [`crate::io`]).
    pub(crate) fn with_preparation(mut self, warnings: Vec<String>, notes: Vec<String>) -> Self {
        self.warnings.splice(0..0, warnings);
        self.notes = notes;
        self
    }

    /// What the mesh options did (scaling, welding, mirroring, caps added).
    pub fn notes(&self) -> &[String] {
        &self.notes
    }

    /// The hull damaged by lost buoyancy: each compartment (a closed mesh
    /// inside the hull) loses the fraction μ (its permeability, 0..=1) of the
    /// water it would displace, at every waterplane. Volume, centre of
    /// buoyancy and the waterplane's area and moments are all reduced; the
    /// wetted surface stays the intact hull's.
    pub fn with_lost_buoyancy(mut self, compartments: Vec<(Hull, f64)>) -> Result<Self> {
        let pad = 1e-6 * (self.hi - self.lo).norm();
        for (k, (c, mu)) in compartments.iter().enumerate() {
            if !(mu.is_finite() && (0.0..=1.0).contains(mu)) {
                return Err(HydroError::InvalidParameter {
                    name: "permeability",
                    reason: format!("compartment {k}: μ must be in [0, 1], got {mu}"),
                });
            }
            let (lo, hi) = c.bounds();
            if (0..3).any(|i| lo[i] < self.lo[i] - pad || hi[i] > self.hi[i] + pad) {
                return Err(HydroError::InvalidMesh(format!(
                    "compartment {k} reaches outside the hull: its box ({:.3}, {:.3}, {:.3})–({:.3}, {:.3}, {:.3}) is not inside the hull's",
                    lo.x, lo.y, lo.z, hi.x, hi.y, hi.z
                )));
            }
            if !c.lost.is_empty() {
                return Err(HydroError::InvalidMesh(format!(
                    "compartment {k} is itself damaged"
                )));
            }
        }
        let mut volume = self.volume;
        let mut moment = self.centroid * self.volume;
        for (c, mu) in &compartments {
            volume -= mu * c.volume();
            moment -= c.centroid() * (mu * c.volume());
        }
        if volume <= 1e-9 * self.volume {
            return Err(HydroError::InvalidMesh(format!(
                "the compartments leave no buoyant volume ({volume:e} m³)"
            )));
        }
        self.lost.extend(compartments);
        self.volume = volume;
        self.centroid = moment / volume;
        Ok(self)
    }

    /// The lost-buoyancy compartments and their permeabilities.
    pub fn lost_compartments(&self) -> &[(Hull, f64)] {
        &self.lost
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

    /// The kernel's view of a plane given in ship coordinates.
    pub fn cutter(&self, plane: &Waterplane) -> Cutter {
        let (eu, ev) = plane.frame();
        Cutter {
            n: plane.n,
            c: plane.c - plane.n.dot(&self.origin),
            eu,
            ev,
        }
    }

    /// An enclosing range of n·p over the hull, in ship coordinates: below
    /// its lower end the hull is dry, above its upper end wholly submerged.
    /// Taken from the blocks' boxes, so it may be a little wider than the
    /// vertices' own range.
    pub fn offset_range(&self, n: &Vec3) -> (f64, f64) {
        let an = n.abs();
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for b in &self.blocks {
            let (mid, reach) = (n.dot(&b.centre), an.dot(&b.half));
            lo = lo.min(mid - reach);
            hi = hi.max(mid + reach);
        }
        let o = n.dot(&self.origin);
        (lo + o, hi + o)
    }

    /// Sums over all triangles for a plane in ship coordinates.
    ///
    /// Blocks wholly under the plane add their precomputed sums, blocks
    /// wholly above it are skipped, and only the triangles of the blocks
    /// that straddle it are clipped.
    pub fn sums(&self, plane: &Waterplane) -> Sums {
        let cut = self.cutter(plane);
        self.sum_blocks(&cut)
    }

    /// Sums for a plane already prepared for the kernel (hull-local).
    pub(crate) fn sum_blocks(&self, cut: &Cutter) -> Sums {
        let an = cut.n.abs();
        let task = |blocks: &[Block]| {
            let mut s = Sums::zero();
            for b in blocks {
                let mid = cut.n.dot(&b.centre) - cut.c;
                let reach = an.dot(&b.half);
                if mid + reach < 0.0 {
                    s.add(&b.wet);
                } else if mid - reach >= 0.0 {
                    s.dry_triangles += b.end - b.start;
                } else {
                    for t in &self.tris[b.start as usize..b.end as usize] {
                        cut.triangle(t, &mut s);
                    }
                }
            }
            s
        };
        if self.blocks.len() <= BLOCKS_PER_TASK {
            return task(&self.blocks);
        }
        let parts: Vec<Sums> = self.blocks.par_chunks(BLOCKS_PER_TASK).map(task).collect();
        let mut total = Sums::zero();
        for p in &parts {
            total.add(p);
        }
        total
    }

    /// Folds `visit` over the blocks of hull-local triangles (each with its
    /// box's centre and padded half extents), in parallel tasks of a fixed
    /// number of blocks reduced in a fixed order: the same bits whatever the
    /// number of threads. Kernels other than the plane's (the wave's) use it.
    pub(crate) fn fold_blocks<S: Send>(
        &self,
        zero: impl Fn() -> S + Sync,
        visit: impl Fn(&mut S, usize, &[[f64; 9]], &Vec3, &Vec3) + Sync,
        add: impl Fn(&mut S, &S),
    ) -> S {
        let task = |blocks: &[Block]| {
            let mut s = zero();
            for b in blocks {
                visit(
                    &mut s,
                    b.start as usize / BLOCK,
                    &self.tris[b.start as usize..b.end as usize],
                    &b.centre,
                    &b.half,
                );
            }
            s
        };
        if self.blocks.len() <= BLOCKS_PER_TASK {
            return task(&self.blocks);
        }
        let parts: Vec<S> = self.blocks.par_chunks(BLOCKS_PER_TASK).map(task).collect();
        let mut total = zero();
        for p in &parts {
            add(&mut total, p);
        }
        total
    }

    /// The blocks', their sub-blocks' and leaves' surface moments for the
    /// wave kernel (in block order), their boxes padded as the blocks'.
    pub(crate) fn wave_moments(&self) -> &crate::moments::WaveBlocks {
        self.wave_moments.get_or_init(|| {
            let pad = 1e-9 * (self.hi - self.lo).norm();
            crate::moments::WaveBlocks::of(
                self.blocks
                    .iter()
                    .map(|b| &self.tris[b.start as usize..b.end as usize]),
                pad,
            )
        })
    }

    /// Sums by clipping every triangle (no block test): the reference the
    /// blocked sum is checked against.
    pub fn sums_brute_force(&self, plane: &Waterplane) -> Sums {
        let cut = self.cutter(plane);
        let mut s = Sums::zero();
        for t in &self.tris {
            cut.triangle(t, &mut s);
        }
        s
    }
}
