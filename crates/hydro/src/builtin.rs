//! Built-in parametric hulls for tests, demos and users, at a chosen
//! resolution.
//!
//! Every hull has its keel on z = 0, its centreline on y = 0 and midships on
//! x = 0, so x runs from −L/2 (aft) to +L/2 (forward).
//!
//! Each generator counts its triangles before building them and refuses a
//! mesh over the triangle budget ([`crate::limits`]).

use crate::error::check_triangles;
use crate::error::{Result, positive};
use crate::limits::max_triangles;
use crate::mesh::RawMesh;

/// The default panels (nx, ny, nz) of a box built by the Python
/// `Hull.box` (the spec `box:` scales its default with the size).
pub const BOX_PANELS: [usize; 3] = [4, 4, 4];
/// The default panels (nx, ny, nz) of a pontoon built by `Hull.pontoon`.
pub const PONTOON_PANELS: [usize; 3] = [8, 8, 4];
/// The default panels (nx, nz_below, nz_above) of a Wigley hull, by
/// `Hull.wigley` and the spec `wigley:`.
pub const WIGLEY_PANELS: [usize; 3] = [80, 16, 4];
/// The default panels around a cylinder (`hcyl:`, `vcyl:` and Python's).
pub const CYLINDER_PANELS_AROUND: usize = 64;
/// The default panels along a cylinder's axis.
pub const CYLINDER_PANELS_ALONG: usize = 1;

/// The built-in specs and their parameters, for messages.
pub const SPEC_SUMMARY: &str = "box:L=,B=,D=[,nx=,ny=,nz=], pontoon:L=,B_aft=,B_fwd=,H=[,nx=,ny=,nz=], wigley:L=,B=,T=,D=[,nx=,nz_below=,nz_above=], hcyl:R=,L=[,n=,nx=], vcyl:R=,H=[,n=,nz=], trial:L=,B=,D=[,R=,nx=,n_bottom=,n_bilge=,n_side=]";

/// Maps the unit cube through `map` (which must preserve orientation) and
/// meshes its six faces with `n[k]` divisions along axis k, outward normals.
fn mapped_cube(n: [usize; 3], map: impl Fn([f64; 3]) -> [f64; 3]) -> RawMesh {
    let mut soup = Vec::new();
    for k in 0..3 {
        let (a, b) = ((k + 1) % 3, (k + 2) % 3);
        for side in [0usize, 1] {
            for i in 0..n[a] {
                for j in 0..n[b] {
                    let corner = |di: usize, dj: usize| {
                        let mut u = [0.0; 3];
                        u[k] = side as f64;
                        u[a] = (i + di) as f64 / n[a] as f64;
                        u[b] = (j + dj) as f64 / n[b] as f64;
                        map(u)
                    };
                    let (p00, p10, p11, p01) =
                        (corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1));
                    if side == 1 {
                        soup.push([p00, p10, p11]);
                        soup.push([p00, p11, p01]);
                    } else {
                        soup.push([p00, p11, p10]);
                        soup.push([p00, p01, p11]);
                    }
                }
            }
        }
    }
    let raw = RawMesh::from_soup(&soup);
    let tol = 1e-10 * raw.extent();
    raw.weld(tol)
}

fn divisions(name: &'static str, n: usize) -> Result<usize> {
    if n == 0 || n > 100_000 {
        return Err(crate::HydroError::InvalidParameter {
            name,
            reason: format!("must be in 1..=100000, got {n}"),
        });
    }
    Ok(n)
}

/// A rectangular box L × B × D with `n = [nx, ny, nz]` panels along each edge.
pub fn box_hull(l: f64, b: f64, d: f64, n: [usize; 3]) -> Result<RawMesh> {
    pontoon(l, b, b, d, n)
}

/// A pontoon with a trapezoidal plan: length L, breadth B_aft at x = −L/2
/// and B_fwd at x = +L/2, vertical sides, depth H.
pub fn pontoon(l: f64, b_aft: f64, b_fwd: f64, h: f64, n: [usize; 3]) -> Result<RawMesh> {
    pontoon_within(l, b_aft, b_fwd, h, n, max_triangles())
}

/// [`pontoon`] refused above `budget` triangles.
pub(crate) fn pontoon_within(
    l: f64,
    b_aft: f64,
    b_fwd: f64,
    h: f64,
    n: [usize; 3],
    budget: u64,
) -> Result<RawMesh> {
    positive("L", l)?;
    positive("B_aft", b_aft)?;
    positive("B_fwd", b_fwd)?;
    positive("H", h)?;
    for (k, name) in ["nx", "ny", "nz"].into_iter().enumerate() {
        divisions(name, n[k])?;
    }
    let [nx, ny, nz] = n.map(|k| k as f64);
    check_triangles(
        format!("a box or pontoon of {}×{}×{} panels", n[0], n[1], n[2]),
        4.0 * (nx * ny + ny * nz + nz * nx),
        budget,
    )?;
    Ok(mapped_cube(n, |u| {
        let breadth = b_aft + (b_fwd - b_aft) * u[0];
        [-0.5 * l + l * u[0], (u[1] - 0.5) * breadth, h * u[2]]
    }))
}

/// The Wigley hull y = ±(B/2)(1 − ξ²)(1 − ζ²), ξ = 2x/L, ζ = (T − z)/T below
/// the waterline z = T, wall-sided y = ±(B/2)(1 − ξ²) from T up to the deck
/// at z = D. `nx` panels along the length, `nz_below` and `nz_above` rows
/// below and above the waterline (so a row of vertices lies exactly on it).
pub fn wigley(
    l: f64,
    b: f64,
    t: f64,
    d: f64,
    nx: usize,
    nz_below: usize,
    nz_above: usize,
) -> Result<RawMesh> {
    wigley_within(l, b, t, d, [nx, nz_below, nz_above], max_triangles())
}

/// [`wigley`] refused above `budget` triangles; `n` = [nx, nz_below, nz_above].
pub(crate) fn wigley_within(
    l: f64,
    b: f64,
    t: f64,
    d: f64,
    n: [usize; 3],
    budget: u64,
) -> Result<RawMesh> {
    let [nx, nz_below, nz_above] = n;
    positive("L", l)?;
    positive("B", b)?;
    positive("T", t)?;
    positive("D", d)?;
    if d <= t {
        return Err(crate::HydroError::InvalidParameter {
            name: "D",
            reason: format!("depth {d} must exceed draught T = {t}"),
        });
    }
    divisions("nx", nx)?;
    divisions("nz_below", nz_below)?;
    divisions("nz_above", nz_above)?;
    check_triangles(
        format!("a Wigley hull of {nx}×({nz_below}+{nz_above}) panels"),
        nx as f64 * (4.0 * (nz_below + nz_above) as f64 + 2.0),
        budget,
    )?;
    let nz = nz_below + nz_above;
    let z_of = |j: usize| {
        if j <= nz_below {
            t * j as f64 / nz_below as f64
        } else {
            t + (d - t) * (j - nz_below) as f64 / nz_above as f64
        }
    };
    let half = |i: usize, z: f64| {
        let xi = 2.0 * i as f64 / nx as f64 - 1.0;
        let zeta = if z < t { (t - z) / t } else { 0.0 };
        0.5 * b * (1.0 - xi * xi) * (1.0 - zeta * zeta)
    };
    let x_of = |i: usize| -0.5 * l + l * i as f64 / nx as f64;
    let p = |i: usize, j: usize, side: f64| {
        let z = z_of(j);
        [x_of(i), side * half(i, z), z]
    };
    let mut soup = Vec::new();
    for i in 0..nx {
        for j in 0..nz {
            // Port side (y > 0): outward normal +y.
            // A triangle lying wholly on the centreplane (at the keel-stem
            // corners, where the half-breadth vanishes) would be matched by
            // its mirror image: a fin of no thickness. It is left out.
            let on_centre = |t: &[[f64; 3]; 3]| t.iter().all(|q| q[1] == 0.0);
            let (a, bq, c, dq) = (
                p(i, j, 1.0),
                p(i + 1, j, 1.0),
                p(i + 1, j + 1, 1.0),
                p(i, j + 1, 1.0),
            );
            let (a2, b2, c2, d2) = (
                p(i, j, -1.0),
                p(i + 1, j, -1.0),
                p(i + 1, j + 1, -1.0),
                p(i, j + 1, -1.0),
            );
            // Starboard side: mirrored, reversed.
            // The diagonals mirror about midships, so the mesh is symmetric
            // fore and aft as well as port and starboard.
            let tris = if 2 * i < nx {
                [[a, c, bq], [a, dq, c], [a2, b2, c2], [a2, c2, d2]]
            } else {
                [[a, dq, bq], [bq, dq, c], [a2, b2, d2], [b2, c2, d2]]
            };
            for t in tris {
                if !on_centre(&t) {
                    soup.push(t);
                }
            }
        }
        // Deck at z = D: outward normal +z.
        let (sp, sp1, ss, ss1) = (
            p(i, nz, 1.0),
            p(i + 1, nz, 1.0),
            p(i, nz, -1.0),
            p(i + 1, nz, -1.0),
        );
        soup.push([ss, ss1, sp1]);
        soup.push([ss, sp1, sp]);
    }
    let raw = RawMesh::from_soup(&soup);
    let tol = 1e-10 * raw.extent();
    Ok(raw.weld(tol))
}

/// A horizontal circular cylinder of radius R and length L, axis along x at
/// z = R, with `n` facets around and `nx` panels along, flat ends.
pub fn horizontal_cylinder(r: f64, l: f64, n: usize, nx: usize) -> Result<RawMesh> {
    horizontal_cylinder_within(r, l, n, nx, max_triangles())
}

/// [`horizontal_cylinder`] refused above `budget` triangles.
pub(crate) fn horizontal_cylinder_within(
    r: f64,
    l: f64,
    n: usize,
    nx: usize,
    budget: u64,
) -> Result<RawMesh> {
    positive("R", r)?;
    positive("L", l)?;
    if n < 3 {
        return Err(crate::HydroError::InvalidParameter {
            name: "n",
            reason: format!("need at least 3 facets, got {n}"),
        });
    }
    divisions("n", n)?;
    divisions("nx", nx)?;
    check_cylinder(n, nx, budget)?;
    Ok(mapped_cylinder(
        n,
        nx,
        |ang, s| [(-0.5 + s) * l, r * ang.sin(), r - r * ang.cos()],
        |s| [(-0.5 + s) * l, 0.0, r],
    ))
}

/// A vertical circular cylinder of radius R and height H, axis along z,
/// with `n` facets around and `nz` panels up.
pub fn vertical_cylinder(r: f64, h: f64, n: usize, nz: usize) -> Result<RawMesh> {
    vertical_cylinder_within(r, h, n, nz, max_triangles())
}

/// [`vertical_cylinder`] refused above `budget` triangles.
pub(crate) fn vertical_cylinder_within(
    r: f64,
    h: f64,
    n: usize,
    nz: usize,
    budget: u64,
) -> Result<RawMesh> {
    positive("R", r)?;
    positive("H", h)?;
    if n < 3 {
        return Err(crate::HydroError::InvalidParameter {
            name: "n",
            reason: format!("need at least 3 facets, got {n}"),
        });
    }
    divisions("n", n)?;
    divisions("nz", nz)?;
    check_cylinder(n, nz, budget)?;
    Ok(mapped_cylinder(
        n,
        nz,
        |ang, s| [r * ang.cos(), r * ang.sin(), s * h],
        |s| [0.0, 0.0, s * h],
    ))
}

fn check_cylinder(n: usize, m: usize, budget: u64) -> Result<()> {
    check_triangles(
        format!("a cylinder of {n}×{m} panels"),
        2.0 * n as f64 * (m as f64 + 1.0),
        budget,
    )
}

/// A closed cylinder from `surface(angle, s)` (s ∈ [0, 1] along the axis)
/// and `axis(s)`, with fan end caps; orientation is fixed by validation.
fn mapped_cylinder(
    n: usize,
    m: usize,
    surface: impl Fn(f64, f64) -> [f64; 3],
    axis: impl Fn(f64) -> [f64; 3],
) -> RawMesh {
    let ang = |k: usize| std::f64::consts::TAU * (k % n) as f64 / n as f64;
    let mut soup = Vec::new();
    for k in 0..n {
        for j in 0..m {
            let (s0, s1) = (j as f64 / m as f64, (j + 1) as f64 / m as f64);
            let (a, b, c, d) = (
                surface(ang(k), s0),
                surface(ang(k + 1), s0),
                surface(ang(k + 1), s1),
                surface(ang(k), s1),
            );
            soup.push([a, c, b]);
            soup.push([a, d, c]);
        }
        soup.push([axis(0.0), surface(ang(k), 0.0), surface(ang(k + 1), 0.0)]);
        soup.push([axis(1.0), surface(ang(k + 1), 1.0), surface(ang(k), 1.0)]);
    }
    let raw = RawMesh::from_soup(&soup);
    let tol = 1e-10 * raw.extent();
    let mut raw = raw.weld(tol);
    if raw.signed_volume() < 0.0 {
        for t in &mut raw.triangles {
            t.swap(1, 2);
        }
    }
    raw
}

/// The resolution of [`trial_ship`]: stations along the length and
/// segments across each half section.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TrialResolution {
    /// Station intervals along the length (split between the aft body,
    /// the parallel midbody and the fore body in proportion to their
    /// lengths, at least one each).
    pub nx: usize,
    /// Segments of the flat bottom, keel to bilge, on each side.
    pub n_bottom: usize,
    /// Segments of each bilge arc (a quarter circle).
    pub n_bilge: usize,
    /// Segments of each vertical side, bilge to deck.
    pub n_side: usize,
}

impl Default for TrialResolution {
    /// About 17 000 triangles.
    fn default() -> Self {
        Self {
            nx: 114,
            n_bottom: 8,
            n_bilge: 12,
            n_side: 16,
        }
    }
}

/// Which surface [`trial_ship_variant`] builds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TrialVariant {
    /// The closed hull.
    Closed,
    /// The hull without its deck faces (open along the deck edge, a planar
    /// loop at z = D that `close_deck` caps).
    OpenDeck,
    /// The port half (y ≥ 0), open on the centreplane, for `mirror`.
    PortHalf,
}

/// The parallel midbody of [`trial_ship`] runs from `TRIAL_PARALLEL[0]·L`
/// to `TRIAL_PARALLEL[1]·L` (x from midships).
pub const TRIAL_PARALLEL: [f64; 2] = [-0.2, 0.15];
/// The half-breadth at the stem and at the transom, as fractions of B/2.
pub const TRIAL_END_BREADTH: [f64; 2] = [0.02, 0.75];
/// The rise of the bottom at the stem (forefoot) and at the transom, as
/// fractions of D.
pub const TRIAL_END_RISE: [f64; 2] = [0.15, 0.3];

/// The half-breadth factor w(x) (of the midship half section) and the rise
/// h(x) of the bottom of [`trial_ship`]: 1 and 0 in the parallel midbody,
/// parabolic (w = 1 − (1 − w_end)s², h = h_end·s², s from 0 at the end of
/// the midbody to 1 at the stem or transom) in the ends.
pub fn trial_station(l: f64, d: f64, x: f64) -> (f64, f64) {
    let (xa, xf) = (TRIAL_PARALLEL[0] * l, TRIAL_PARALLEL[1] * l);
    let (s, k) = if x > xf {
        (((x - xf) / (0.5 * l - xf)).min(1.0), 0)
    } else if x < xa {
        (((xa - x) / (xa + 0.5 * l)).min(1.0), 1)
    } else {
        return (1.0, 0.0);
    };
    let w = 1.0 - (1.0 - TRIAL_END_BREADTH[k]) * s * s;
    (w, TRIAL_END_RISE[k] * d * s * s)
}

/// A trial-size ship (closed): length L, breadth B, depth D, bilge radius
/// R. Midship section: a flat bottom, a quarter-circle bilge of radius R, a
/// vertical side to a flat deck at z = D; parallel midbody over
/// [`TRIAL_PARALLEL`]; a fine bow and a transom stern, every section the
/// midship one with y scaled by w(x) and z mapped to h + z·(D − h)/D
/// ([`trial_station`]), so the side stays vertical above the bilge; a flat
/// transom at x = −L/2 and a narrow flat stem at x = +L/2. The midship
/// section area to a draught T ≥ R is B·T − (4 − π)/2·R² for the circle,
/// B·T − 2R² + n·R²·sin(π/2n) for its n-segment polygon.
pub fn trial_ship(l: f64, b: f64, d: f64, r: f64, n: TrialResolution) -> Result<RawMesh> {
    trial_ship_variant(l, b, d, r, n, TrialVariant::Closed, max_triangles())
}

/// [`trial_ship`] as a CAD tool might export it ([`TrialVariant`]),
/// refused above `budget` triangles.
pub fn trial_ship_variant(
    l: f64,
    b: f64,
    d: f64,
    r: f64,
    n: TrialResolution,
    variant: TrialVariant,
    budget: u64,
) -> Result<RawMesh> {
    positive("L", l)?;
    positive("B", b)?;
    positive("D", d)?;
    positive("R", r)?;
    if !(r < 0.5 * b && r < d) {
        return Err(crate::HydroError::InvalidParameter {
            name: "R",
            reason: format!(
                "the bilge radius {r} must be below B/2 = {} and D = {d}",
                0.5 * b
            ),
        });
    }
    divisions("nx", n.nx)?;
    divisions("n_bottom", n.n_bottom)?;
    divisions("n_bilge", n.n_bilge)?;
    divisions("n_side", n.n_side)?;
    if n.nx < 3 {
        return Err(crate::HydroError::InvalidParameter {
            name: "nx",
            reason: format!(
                "the trial ship needs at least 3 station intervals, got {}",
                n.nx
            ),
        });
    }
    // The half section, keel centre to deck centre, in (y, z).
    let mut half: Vec<[f64; 2]> = vec![[0.0, 0.0]];
    for k in 1..=n.n_bottom {
        half.push([(0.5 * b - r) * k as f64 / n.n_bottom as f64, 0.0]);
    }
    for k in 1..=n.n_bilge {
        let a = -std::f64::consts::FRAC_PI_2 * (1.0 - k as f64 / n.n_bilge as f64);
        half.push([0.5 * b - r + r * a.cos(), r + r * a.sin()]);
    }
    for k in 1..=n.n_side {
        half.push([0.5 * b, r + (d - r) * k as f64 / n.n_side as f64]);
    }
    half.push([0.0, d]);
    let mh = half.len();
    // The section loop, anticlockwise about +x: port half, then starboard
    // from the deck edge down (both centre points once). Deck faces are the
    // segments from the port deck edge to the starboard one.
    let (section, deck_from, deck_to) = match variant {
        TrialVariant::PortHalf => (half.clone(), mh - 2, mh - 1),
        _ => {
            let mut s = half.clone();
            s.extend(half[1..mh - 1].iter().rev().map(|p| [-p[0], p[1]]));
            (s, mh - 2, mh)
        }
    };
    let m = section.len();
    let segments = if variant == TrialVariant::PortHalf {
        m - 1
    } else {
        m
    };
    check_triangles(
        format!("a trial ship of {} stations × {m} section points", n.nx + 1),
        2.0 * (n.nx * segments + m) as f64,
        budget,
    )?;
    // Stations: at least one interval in each part, the rest by length.
    let (xa, xf) = (TRIAL_PARALLEL[0] * l, TRIAL_PARALLEL[1] * l);
    let parts = [(-0.5 * l, xa), (xa, xf), (xf, 0.5 * l)];
    let mut counts = parts.map(|(a, z)| (((z - a) / l) * (n.nx - 3) as f64).floor() as usize + 1);
    counts[2] += n.nx - counts.iter().sum::<usize>();
    let mut xs = vec![-0.5 * l];
    for ((a, z), c) in parts.into_iter().zip(counts) {
        for k in 1..=c {
            xs.push(if k == c {
                z
            } else {
                a + (z - a) * k as f64 / c as f64
            });
        }
    }
    let point = |x: f64, p: [f64; 2]| {
        let (w, h) = trial_station(l, d, x);
        [x, w * p[0], h + p[1] * (d - h) / d]
    };
    let mut soup = Vec::with_capacity(2 * (n.nx * segments + m));
    for i in 0..xs.len() - 1 {
        for k in 0..segments {
            let is_deck = k >= deck_from && k < deck_to;
            if is_deck && variant == TrialVariant::OpenDeck {
                continue;
            }
            let (p, q) = (section[k], section[(k + 1) % m]);
            let (a, bq, c, dq) = (
                point(xs[i], p),
                point(xs[i], q),
                point(xs[i + 1], q),
                point(xs[i + 1], p),
            );
            // The starboard quads split along the mirror image of the port
            // quads' diagonal, so the hull is symmetric (and its port half,
            // mirrored, is the same surface).
            if k + 1 >= mh {
                soup.push([a, bq, dq]);
                soup.push([bq, c, dq]);
            } else {
                soup.push([a, bq, c]);
                soup.push([a, c, dq]);
            }
        }
    }
    // The transom and the stem: fans from the section's vertex average.
    let centre = |x: f64| {
        let s = section
            .iter()
            .fold([0.0, 0.0], |acc, p| [acc[0] + p[0], acc[1] + p[1]]);
        point(x, [s[0] / m as f64, s[1] / m as f64])
    };
    let (x0, x1) = (xs[0], xs[xs.len() - 1]);
    let (c0, c1) = (centre(x0), centre(x1));
    for k in 0..m {
        let (p, q) = (section[k], section[(k + 1) % m]);
        soup.push([c0, point(x0, q), point(x0, p)]);
        soup.push([c1, point(x1, p), point(x1, q)]);
    }
    let raw = RawMesh::from_soup(&soup);
    let tol = 1e-10 * raw.extent();
    Ok(raw.weld(tol))
}

/// The trial ship ([`trial_ship`]) with three appendages, each a separate
/// closed shell clear of the hull, as published combatant and container
/// hull meshes have them: a bulb (a horizontal cylinder of radius D/10,
/// length L/25, axis at z = 0.3·D) just forward of the stem, a sonar dome
/// (a vertical cylinder of radius 0.03·L, height 0.12·D, top 0.02·D below
/// the keel, at x = L/4), and a stern shelf (a box 0.03·L × 0.4·B from
/// z = 0.2·D to 0.35·D) just aft of the transom. Each has upward-facing
/// faces low on the hull; none is weather deck.
pub fn trial_ship_with_appendages(
    l: f64,
    b: f64,
    d: f64,
    r: f64,
    n: TrialResolution,
) -> Result<RawMesh> {
    let mut out = trial_ship(l, b, d, r, n)?;
    let gap = 0.005 * l;
    let (rb, lb) = (0.1 * d, 0.04 * l);
    let bulb = horizontal_cylinder(rb, lb, 16, 2)?;
    let dome = vertical_cylinder(0.03 * l, 0.12 * d, 16, 1)?;
    let shelf = box_hull(0.03 * l, 0.4 * b, 0.15 * d, [2, 2, 1])?;
    let parts = [
        (bulb, [0.5 * l + gap + 0.5 * lb, 0.0, 0.3 * d - rb]),
        (dome, [0.25 * l, 0.0, -0.14 * d]),
        (shelf, [-0.5 * l - gap - 0.015 * l, 0.0, 0.2 * d]),
    ];
    for (part, at) in parts {
        let base = out.vertices.len() as u32;
        out.vertices.extend(
            part.vertices
                .iter()
                .map(|v| [v[0] + at[0], v[1] + at[1], v[2] + at[2]]),
        );
        out.triangles
            .extend(part.triangles.iter().map(|t| t.map(|i| i + base)));
    }
    Ok(out)
}
