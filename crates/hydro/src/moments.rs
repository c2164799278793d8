//! The surface moments of a block of hull triangles, cached by the hull
//! ([`crate::hull::Hull`]) and used by the wave kernel ([`crate::wave`]).

use crate::math::Vec3;

/// The index pairs (i, j), i ≤ j, of [`BlockMoments::t`].
pub(crate) const PAIRS: [(usize, usize); 6] = [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)];

/// A block's surface moments, hull-local: ∫N dS, ∫p_i·N_j dS, the part of
/// ∫p_k·p_i·N_j dS symmetric in (i, j) (all that its contraction with n·n
/// sees: `t[k][p]` for the pair p = (i, j) of [`PAIRS`] is the sum of the
/// (i, j) and (j, i) terms, the one term for i = j) and its wetted area.
#[derive(Debug, Clone)]
pub(crate) struct BlockMoments {
    pub(crate) a: [f64; 3],
    pub(crate) m: [[f64; 3]; 3],
    pub(crate) t: [[f64; 6]; 3],
    pub(crate) wet: f64,
    pub(crate) count: u64,
}

impl BlockMoments {
    /// The moments of a run of hull-local triangles (centroid and
    /// edge-midpoint rules: exact for the degrees 1 and 2 here).
    pub(crate) fn of(tris: &[[f64; 9]]) -> Self {
        let mut b = Self {
            a: [0.0; 3],
            m: [[0.0; 3]; 3],
            t: [[0.0; 6]; 3],
            wet: 0.0,
            count: tris.len() as u64,
        };
        let mut full = [[[0.0; 3]; 3]; 3];
        for t in tris {
            let p0 = Vec3::new(t[0], t[1], t[2]);
            let p1 = Vec3::new(t[3], t[4], t[5]);
            let p2 = Vec3::new(t[6], t[7], t[8]);
            let av = (p1 - p0).cross(&(p2 - p0)) * 0.5;
            b.wet += av.norm();
            let cen = (p0 + p1 + p2) / 3.0;
            let mids = [(p0 + p1) * 0.5, (p1 + p2) * 0.5, (p2 + p0) * 0.5];
            for j in 0..3 {
                b.a[j] += av[j];
                for i in 0..3 {
                    b.m[i][j] += cen[i] * av[j];
                    for k in 0..3 {
                        let pp: f64 = mids.iter().map(|q| q[k] * q[i]).sum::<f64>() / 3.0;
                        full[k][i][j] += pp * av[j];
                    }
                }
            }
        }
        for (tk, fk) in b.t.iter_mut().zip(&full) {
            for (t, &(i, j)) in tk.iter_mut().zip(&PAIRS) {
                *t = if i == j {
                    fk[i][i]
                } else {
                    fk[i][j] + fk[j][i]
                };
            }
        }
        b
    }
}

/// Triangles per sub-block: the wave kernel's second level, inside a hull
/// block ([`crate::hull::BLOCK`] triangles) that the local surface may cross.
pub(crate) const SUB_BLOCK: usize = 16;

/// Triangles per leaf: the third level, inside a sub-block that the local
/// surface may cross.
pub(crate) const LEAF: usize = 4;

/// A padded bounding box: centre and half extents.
#[derive(Debug, Clone, Copy)]
pub(crate) struct BoxBounds {
    pub(crate) centre: Vec3,
    pub(crate) half: Vec3,
}

impl BoxBounds {
    /// The box of a run of hull-local triangles, widened by `pad`.
    fn of(tris: &[[f64; 9]], pad: f64) -> Self {
        let (mut lo, mut hi) = (Vec3::repeat(f64::INFINITY), Vec3::repeat(f64::NEG_INFINITY));
        for t in tris {
            for j in 0..3 {
                let p = Vec3::new(t[3 * j], t[3 * j + 1], t[3 * j + 2]);
                lo = lo.inf(&p);
                hi = hi.sup(&p);
            }
        }
        Self {
            centre: (lo + hi) / 2.0,
            half: (hi - lo) / 2.0 + Vec3::repeat(pad),
        }
    }
}

/// A run of at most [`SUB_BLOCK`] consecutive triangles of one hull block:
/// its range within the block, its first leaf ([`WaveBlocks::leaf`]) and its
/// padded bounding box (its moments are kept apart,
/// [`WaveBlocks::sub_moments`], so that the kernel's test of a crossed
/// block's sub-blocks reads one cache line a sub-block, not six).
#[derive(Debug, Clone)]
pub(crate) struct SubBlock {
    pub(crate) start: u32,
    pub(crate) end: u32,
    pub(crate) leaves: u32,
    pub(crate) bounds: BoxBounds,
}

/// The wave kernel's three-level hierarchy: each hull block's moments, its
/// sub-blocks, and their leaves of [`LEAF`] triangles, so that a block the
/// surface may cross opens only the sub-blocks it may cross, and those only
/// the leaves it may cross (the triangles the surface passes near are a
/// thin band, a few per cent of an opened block's).
#[derive(Debug, Clone)]
pub(crate) struct WaveBlocks {
    /// One per hull block, in block order.
    pub(crate) top: Vec<BlockMoments>,
    /// The sub-blocks, block after block.
    pub(crate) sub: Vec<SubBlock>,
    /// Their moments, in the same order.
    pub(crate) sub_moments: Vec<BlockMoments>,
    /// The leaves' boxes, sub-block after sub-block: sub-block i's are
    /// `leaf[sub[i].leaves..]`, one per [`LEAF`] of its triangles.
    pub(crate) leaf: Vec<BoxBounds>,
    /// Their moments, in the same order.
    pub(crate) leaf_moments: Vec<BlockMoments>,
    /// Block k's sub-blocks are `sub[first[k]..first[k + 1]]`.
    pub(crate) first: Vec<usize>,
}

impl WaveBlocks {
    /// The hierarchy over the hull blocks' triangle runs; `pad` widens each
    /// sub-block's and leaf's box as the hull pads its blocks' boxes.
    pub(crate) fn of<'a>(blocks: impl Iterator<Item = &'a [[f64; 9]]>, pad: f64) -> Self {
        let mut w = Self {
            top: vec![],
            sub: vec![],
            sub_moments: vec![],
            leaf: vec![],
            leaf_moments: vec![],
            first: vec![0],
        };
        for tris in blocks {
            w.top.push(BlockMoments::of(tris));
            for (i, ch) in tris.chunks(SUB_BLOCK).enumerate() {
                let start = (i * SUB_BLOCK) as u32;
                w.sub.push(SubBlock {
                    start,
                    end: start + ch.len() as u32,
                    leaves: w.leaf.len() as u32,
                    bounds: BoxBounds::of(ch, pad),
                });
                w.sub_moments.push(BlockMoments::of(ch));
                for q in ch.chunks(LEAF) {
                    w.leaf.push(BoxBounds::of(q, pad));
                    w.leaf_moments.push(BlockMoments::of(q));
                }
            }
            w.first.push(w.sub.len());
        }
        w
    }
}
