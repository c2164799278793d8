//! Built-in hull specs: `kind:key=value,...`, e.g. `box:L=10,B=10,D=10` or
//! `wigley:L=100,B=10,T=6.25,D=10,nx=80`.
//!
//! | kind | required | optional (resolution) |
//! |---|---|---|
//! | `box` | L, B, D | nx, ny, nz (default: 1 m panels, at most 64) |
//! | `pontoon` | L, B_aft, B_fwd, H | nx, ny, nz |
//! | `wigley` | L, B, T, D | nx (80), nz_below (16), nz_above (4) |
//! | `hcyl` | R, L | n (64 around), nx (1) |
//! | `vcyl` | R, H | n (64 around), nz (1) |
//! | `trial` | L, B, D | R (bilge radius, B/10), nx (114), n_bottom (8), n_bilge (12), n_side (16) |

use crate::builtin;
use crate::error::{HydroError, Result};
use crate::hull::Hull;
use crate::io::MeshOptions;
use crate::mesh::RawMesh;
use std::collections::BTreeMap;

const KINDS: [&str; 6] = ["box", "pontoon", "wigley", "hcyl", "vcyl", "trial"];

pub use crate::builtin::SPEC_SUMMARY;

/// Whether `s` names a built-in hull rather than a file.
pub fn looks_like_spec(s: &str) -> bool {
    let kind = s.split(':').next().unwrap_or("");
    KINDS.contains(&kind) && s.contains(':') || KINDS.contains(&s)
}

/// Whether `s` has the form of a spec, `name:key=value...`, whatever the
/// name (so that an unknown kind is reported as such, not as a file).
pub fn has_spec_form(s: &str) -> bool {
    match s.split_once(':') {
        Some((kind, rest)) => {
            !kind.is_empty()
                && kind.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
                && kind.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
                && (rest.is_empty() || rest.contains('='))
                && !rest.starts_with(['/', '\\'])
        }
        None => false,
    }
}

struct Params {
    spec: String,
    map: BTreeMap<String, f64>,
}

impl Params {
    fn err(&self, reason: impl Into<String>) -> HydroError {
        HydroError::InvalidSpec {
            spec: self.spec.clone(),
            reason: reason.into(),
        }
    }
    fn req(&mut self, key: &str) -> Result<f64> {
        self.map
            .remove(key)
            .ok_or_else(|| self.err(format!("missing {key}")))
    }
    fn count(&mut self, key: &str, default: usize) -> Result<usize> {
        match self.map.remove(key) {
            None => Ok(default),
            Some(v) if v >= 1.0 && v.fract() == 0.0 && v <= 100_000.0 => Ok(v as usize),
            Some(v) => Err(self.err(format!(
                "{key} must be a whole number of panels in 1..=100000, got {v}"
            ))),
        }
    }
    fn done(self) -> Result<()> {
        match self.map.keys().next() {
            Some(k) => Err(self.err(format!("unknown parameter {k}"))),
            None => Ok(()),
        }
    }
}

/// Panels along a length: about 1 m each, between 1 and 64.
fn default_panels(len: f64) -> usize {
    len.round().clamp(1.0, 64.0) as usize
}

/// Parses a spec and builds its mesh, within the triangle budget
/// ([`crate::limits::max_triangles`]).
pub fn parse(spec: &str) -> Result<RawMesh> {
    parse_within(spec, crate::limits::max_triangles())
}

/// Parses a spec and builds its mesh, refusing more than `budget`
/// triangles before building any.
pub fn parse_within(spec: &str, budget: u64) -> Result<RawMesh> {
    let (kind, rest) = spec.split_once(':').unwrap_or((spec, ""));
    let mut p = Params {
        spec: spec.to_string(),
        map: BTreeMap::new(),
    };
    for item in rest.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let (k, v) = item
            .split_once('=')
            .ok_or_else(|| p.err(format!("expected key=value, got {item:?}")))?;
        let v: f64 = v
            .trim()
            .parse()
            .map_err(|_| p.err(format!("{k}: not a number: {v:?}")))?;
        if !v.is_finite() {
            return Err(p.err(format!("{k} must be finite")));
        }
        if p.map.insert(k.trim().to_string(), v).is_some() {
            return Err(p.err(format!("{k} given twice")));
        }
    }
    let mesh = match kind {
        "box" => {
            let (l, b, d) = (p.req("L")?, p.req("B")?, p.req("D")?);
            let n = [
                p.count("nx", default_panels(l))?,
                p.count("ny", default_panels(b))?,
                p.count("nz", default_panels(d))?,
            ];
            p.done()?;
            builtin::pontoon_within(l, b, b, d, n, budget)?
        }
        "pontoon" => {
            let (l, ba, bf, h) = (p.req("L")?, p.req("B_aft")?, p.req("B_fwd")?, p.req("H")?);
            let n = [
                p.count("nx", default_panels(l))?,
                p.count("ny", default_panels(ba.max(bf)))?,
                p.count("nz", default_panels(h))?,
            ];
            p.done()?;
            builtin::pontoon_within(l, ba, bf, h, n, budget)?
        }
        "wigley" => {
            let (l, b, t, d) = (p.req("L")?, p.req("B")?, p.req("T")?, p.req("D")?);
            let [nx0, nb0, na0] = builtin::WIGLEY_PANELS;
            let (nx, nb, na) = (
                p.count("nx", nx0)?,
                p.count("nz_below", nb0)?,
                p.count("nz_above", na0)?,
            );
            p.done()?;
            builtin::wigley_within(l, b, t, d, [nx, nb, na], budget)?
        }
        "hcyl" => {
            let (r, l) = (p.req("R")?, p.req("L")?);
            let (n, nx) = (
                p.count("n", builtin::CYLINDER_PANELS_AROUND)?,
                p.count("nx", builtin::CYLINDER_PANELS_ALONG)?,
            );
            p.done()?;
            builtin::horizontal_cylinder_within(r, l, n, nx, budget)?
        }
        "vcyl" => {
            let (r, h) = (p.req("R")?, p.req("H")?);
            let (n, nz) = (
                p.count("n", builtin::CYLINDER_PANELS_AROUND)?,
                p.count("nz", builtin::CYLINDER_PANELS_ALONG)?,
            );
            p.done()?;
            builtin::vertical_cylinder_within(r, h, n, nz, budget)?
        }
        "trial" => {
            let (l, b, d) = (p.req("L")?, p.req("B")?, p.req("D")?);
            let r = p.map.remove("R").unwrap_or(0.1 * b);
            let def = builtin::TrialResolution::default();
            let n = builtin::TrialResolution {
                nx: p.count("nx", def.nx)?,
                n_bottom: p.count("n_bottom", def.n_bottom)?,
                n_bilge: p.count("n_bilge", def.n_bilge)?,
                n_side: p.count("n_side", def.n_side)?,
            };
            p.done()?;
            builtin::trial_ship_variant(l, b, d, r, n, builtin::TrialVariant::Closed, budget)?
        }
        other => {
            return Err(p.err(format!(
                "unknown hull kind {other:?}; the built-in specs are {SPEC_SUMMARY}"
            )));
        }
    };
    Ok(mesh)
}

/// Parses a lost-buoyancy compartment `SPEC_OR_PATH[@mu=μ][@at=x,y,z]`: a
/// built-in spec or mesh file, moved by (x, y, z) m, with permeability μ
/// (default 1). Returns the compartment as a hull and μ.
pub fn parse_compartment(s: &str) -> Result<(Hull, f64)> {
    let mut parts = s.split('@');
    let base = parts.next().unwrap_or("");
    let err = |reason: String| HydroError::InvalidSpec {
        spec: s.to_string(),
        reason,
    };
    let mut mu = 1.0;
    let mut at = [0.0; 3];
    for p in parts {
        if let Some(v) = p.strip_prefix("mu=") {
            mu = v
                .parse()
                .map_err(|_| err(format!("permeability not a number: {v:?}")))?;
        } else if let Some(v) = p.strip_prefix("at=") {
            let xs: Vec<f64> = v
                .split(',')
                .map(|t| t.trim().parse::<f64>())
                .collect::<std::result::Result<_, _>>()
                .map_err(|_| err(format!("offset not numbers: {v:?}")))?;
            if xs.len() != 3 || xs.iter().any(|x| !x.is_finite()) {
                return Err(err(format!(
                    "offset needs three finite numbers x,y,z, got {v:?}"
                )));
            }
            at = [xs[0], xs[1], xs[2]];
        } else {
            return Err(err(format!(
                "unknown compartment option {p:?}; expected mu=… or at=x,y,z"
            )));
        }
    }
    let mut raw = if looks_like_spec(base) {
        parse(base)?
    } else {
        crate::io::read_mesh(std::path::Path::new(base))?
    };
    for v in &mut raw.vertices {
        for k in 0..3 {
            v[k] += at[k];
        }
    }
    Ok((Hull::from_mesh(raw)?, mu))
}

/// Hulls from built-in specs, or from files when the string is a path.
impl Hull {
    /// A hull from a file path or a built-in spec such as
    /// `box:L=10,B=10,D=10` (see [`parse`]).
    pub fn from_spec_or_path(s: &str) -> Result<Self> {
        Self::from_spec_or_path_with(s, &MeshOptions::default())
    }

    /// [`Hull::from_spec_or_path`] with mesh options (a spec is scaled too).
    /// A string of the form `name:key=value` that is not an existing file
    /// is read as a spec, so that an unknown name is reported as such.
    pub fn from_spec_or_path_with(s: &str, opts: &MeshOptions) -> Result<Self> {
        let is_file = std::path::Path::new(s).exists();
        if looks_like_spec(s) || (!is_file && has_spec_form(s)) {
            Self::from_prepared(opts.prepare(parse(s)?, false)?)
        } else {
            Self::from_file_with(s, opts)
        }
    }
}
