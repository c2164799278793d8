//! The free-trim GZ curve evaluated exactly at any heel and from either
//! side, the pages' shared geometry, and the listed equilibrium.

use super::*;

/// What the pages share: the deck edge and the openings' points.
pub(crate) struct Geometry {
    pub(crate) deck_edge: Vec<Vec3>,
    pub(crate) openings: Vec<Vec3>,
}

/// The free-trim GZ curve of a loading evaluated at any heel, seen from one
/// side: G(φ) = s·GZ(s·φ), s = ±1 (s = −1 reads heels to starboard as
/// positive; it is the same curve, computed at the negative heel). Roots by
/// the Illinois iteration and maxima by golden section of
/// [`capsize_roll::numerics`], to [`HEEL_TOL_DEG`].
pub struct FreeTrimGz<'a> {
    /// The hull.
    pub hull: &'a Hull,
    /// The loading (liquids moving).
    pub load: &'a Loading,
    /// The reference axis and initial trim.
    pub orientation: Orientation,
    /// The side s = ±1.
    pub side: f64,
}

/// The tolerance of the refined angles (deg), as θf's.
pub const HEEL_TOL_DEG: f64 = capsize_hydro::openings::HEEL_TOL_DEG;

impl ExactCurve for FreeTrimGz<'_> {
    fn gz(&self, phi: f64) -> capsize_hydro::Result<f64> {
        let heel = (self.side * phi).to_degrees();
        let c = self
            .hull
            .gz_free_trim(self.load, &[heel], &self.orientation)?;
        let p = &c.points[0];
        match (p.balanced || self.orientation.axis == Axis::Fixed, p.gz_m) {
            (true, Some(g)) => Ok(self.side * g),
            _ => Err(capsize_hydro::HydroError::Unbalanced {
                from_deg: heel,
                to_deg: heel,
            }),
        }
    }

    fn root(&self, lever: f64, a: (f64, f64), b: (f64, f64)) -> capsize_hydro::Result<f64> {
        let mut failure = None;
        let r = illinois(
            |p| match self.gz(p) {
                Ok(v) => Ok(Some((v - lever, ()))),
                Err(e) => {
                    failure = Some(e);
                    Ok(None)
                }
            },
            a,
            b,
            (),
            HEEL_TOL_DEG.to_radians(),
            200,
        );
        if let Some(e) = failure {
            return Err(e);
        }
        r.map(|r| r.best_end())
            .map_err(|e| capsize_hydro::HydroError::NoConvergence {
                method: "GZ intercept (Illinois)",
                reason: e.to_string(),
            })
    }

    fn maximum(&self, a: f64, b: f64) -> capsize_hydro::Result<(f64, f64)> {
        let failure = std::sync::Mutex::new(None);
        let f = |p: f64| -> capsize_roll::Result<f64> {
            match self.gz(p) {
                Ok(v) => Ok(-v),
                Err(e) => {
                    if let Ok(mut slot) = failure.lock() {
                        *slot = Some(e);
                    }
                    Ok(f64::INFINITY)
                }
            }
        };
        let r = golden_section(&f, a, b, 200, HEEL_TOL_DEG.to_radians());
        if let Some(e) = failure.into_inner().ok().flatten() {
            return Err(e);
        }
        r.map(|(x, v)| (x, -v))
            .map_err(|e| capsize_hydro::HydroError::NoConvergence {
                method: "GZ maximum (golden section)",
                reason: e.to_string(),
            })
    }
}

/// A curve seen from side s: heels s·h ≥ 0 in increasing order, GZ s·g,
/// over its balanced run from 0.
pub(super) fn side_table(line: &GzLine, side: f64) -> (Vec<f64>, Vec<f64>) {
    if side > 0.0 {
        return line.balanced_run();
    }
    // The starboard line runs from −max to 0: walk it from 0 down.
    line.heels_deg
        .iter()
        .zip(&line.gz_m)
        .rev()
        .map_while(|(h, g)| g.map(|g| (-*h, -g)))
        .unzip()
}

/// The first root of a side's GZ (rising through zero, the stable one)
/// from 0, refined on the exact curve: the list or the angle of loll (deg,
/// ≥ 0); 0 when the curve is not negative at its start.
pub(super) fn equilibrium_heel(
    h: &[f64],
    g: &[f64],
    exact: &dyn ExactCurve,
    scale: f64,
) -> Result<Option<f64>> {
    let zero = 1e-9 * scale.max(1e-3);
    if g.first().is_none_or(|g0| *g0 >= -zero) && g.get(1).is_none_or(|g1| *g1 >= 0.0) {
        return Ok(Some(0.0));
    }
    let Some(i) = (0..g.len().saturating_sub(1)).find(|&i| g[i] < 0.0 && g[i + 1] >= 0.0) else {
        return Ok(None);
    };
    if g[i + 1] == 0.0 {
        return Ok(Some(h[i + 1]));
    }
    let (a, b) = (h[i].to_radians(), h[i + 1].to_radians());
    Ok(Some(
        exact.root(0.0, (a, g[i]), (b, g[i + 1]))?.to_degrees(),
    ))
}
