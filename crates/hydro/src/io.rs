//! Reading and writing hull meshes: STL (binary and ASCII) and OBJ.
//!
//! Coincident vertices are welded (STL stores each triangle's corners
//! separately) with a tolerance of 1e-9 of the mesh's extent.

use crate::error::{HydroError, Result};
use crate::mesh::RawMesh;
use std::path::Path;

/// The relative welding tolerance used for files.
pub const WELD_RELATIVE_TOL: f64 = 1e-9;

/// Reads a mesh file by its extension (`.stl` or `.obj`, any case), welded.
pub fn read_mesh(path: &Path) -> Result<RawMesh> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    let raw = match ext.as_str() {
        "stl" => read_stl(path)?,
        "obj" => read_obj(path)?,
        _ => {
            return Err(HydroError::Parse {
                path: path.display().to_string(),
                reason: format!("unknown mesh format {ext:?}: expected .stl or .obj"),
            });
        }
    };
    let tol = WELD_RELATIVE_TOL * raw.extent();
    Ok(raw.weld(tol))
}

fn io_err(path: &Path, e: impl std::fmt::Display) -> HydroError {
    HydroError::Io {
        path: path.display().to_string(),
        reason: e.to_string(),
    }
}

fn parse_err(path: &Path, e: impl std::fmt::Display) -> HydroError {
    HydroError::Parse {
        path: path.display().to_string(),
        reason: e.to_string(),
    }
}

/// Reads binary or ASCII STL as a triangle soup (not yet welded).
pub fn read_stl(path: &Path) -> Result<RawMesh> {
    let file = std::fs::File::open(path).map_err(|e| io_err(path, e))?;
    let len = file.metadata().map_err(|e| io_err(path, e))?.len();
    if len == 0 {
        return Err(parse_err(path, "empty file"));
    }
    let mut reader = std::io::BufReader::new(file);
    let iter = stl_io::create_stl_reader(&mut reader).map_err(|e| parse_err(path, e))?;
    let mut soup = Vec::new();
    for t in iter {
        let t = t.map_err(|e| parse_err(path, e))?;
        let corner = |k: usize| {
            let v: [f32; 3] = t.vertices[k].into();
            [v[0] as f64, v[1] as f64, v[2] as f64]
        };
        soup.push([corner(0), corner(1), corner(2)]);
    }
    if soup.is_empty() {
        return Err(parse_err(path, "no triangles"));
    }
    Ok(RawMesh::from_soup(&soup))
}

/// Reads OBJ (polygons are triangulated; every object in the file is used).
pub fn read_obj(path: &Path) -> Result<RawMesh> {
    if !path.exists() {
        return Err(io_err(path, "no such file"));
    }
    let opts = tobj::LoadOptions {
        triangulate: true,
        single_index: true,
        ..Default::default()
    };
    let (models, _) = tobj::load_obj(path, &opts).map_err(|e| parse_err(path, e))?;
    let mut raw = RawMesh::default();
    for m in models {
        let base = raw.vertices.len() as u32;
        let pos = &m.mesh.positions;
        raw.vertices
            .extend(pos.chunks_exact(3).map(|c| [c[0], c[1], c[2]]));
        for t in m.mesh.indices.chunks_exact(3) {
            raw.triangles.push([base + t[0], base + t[1], base + t[2]]);
        }
    }
    if raw.triangles.is_empty() {
        return Err(parse_err(path, "no faces"));
    }
    Ok(raw)
}

/// Writes a mesh as binary STL.
pub fn write_stl(path: &Path, mesh: &RawMesh) -> Result<()> {
    let tris: Vec<stl_io::Triangle> = mesh
        .triangles
        .iter()
        .map(|t| {
            let p = |i: u32| {
                let v = mesh.vertices[i as usize];
                stl_io::Vector::new([v[0] as f32, v[1] as f32, v[2] as f32])
            };
            let (a, b, c) = (
                mesh.vertices[t[0] as usize],
                mesh.vertices[t[1] as usize],
                mesh.vertices[t[2] as usize],
            );
            let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
            let w = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
            let n = [
                u[1] * w[2] - u[2] * w[1],
                u[2] * w[0] - u[0] * w[2],
                u[0] * w[1] - u[1] * w[0],
            ];
            let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2])
                .sqrt()
                .max(f64::MIN_POSITIVE);
            stl_io::Triangle {
                normal: stl_io::Vector::new([
                    (n[0] / l) as f32,
                    (n[1] / l) as f32,
                    (n[2] / l) as f32,
                ]),
                vertices: [p(t[0]), p(t[1]), p(t[2])],
            }
        })
        .collect();
    let mut f = std::fs::File::create(path).map_err(|e| io_err(path, e))?;
    stl_io::write_stl(&mut f, tris.iter()).map_err(|e| io_err(path, e))
}
