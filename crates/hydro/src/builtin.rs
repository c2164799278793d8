//! Built-in parametric hulls for tests, demos and users, at a chosen
//! resolution.
//!
//! Every hull has its keel on z = 0, its centreline on y = 0 and midships on
//! x = 0, so x runs from −L/2 (aft) to +L/2 (forward).
//!
//! Each generator counts its triangles before building them and refuses a
//! mesh over the triangle budget ([`crate::limits`]).

use crate::error::{Result, positive};
use crate::limits::{check_triangles, max_triangles};
use crate::mesh::RawMesh;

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
