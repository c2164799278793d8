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
/// the Illinois iteration, to [`HEEL_TOL_DEG`], and maxima by Brent's
/// method of [`capsize_roll::numerics`]; each trial of a search balanced
/// from the one before ([`Hull::gz_free_trim_point`]).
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

impl FreeTrimGz<'_> {
    /// G(φ) balanced from `start` (a nearby trial's balance, or the upright
    /// when `None`), and the start it leaves for the next trial.
    fn gz_from(
        &self,
        phi: f64,
        start: Option<BalanceStart>,
    ) -> capsize_hydro::Result<(f64, Option<BalanceStart>)> {
        let heel = (self.side * phi).to_degrees();
        let (p, next) = self
            .hull
            .gz_free_trim_point(self.load, heel, &self.orientation, start)?;
        match (p.on_curve(self.orientation.axis), p.gz_m) {
            (true, Some(g)) => Ok((self.side * g, next)),
            _ => Err(capsize_hydro::HydroError::Unbalanced {
                from_deg: heel,
                to_deg: heel,
            }),
        }
    }

    /// G along one search: each trial balanced from the last balanced one,
    /// as the table's heels were from their neighbours.
    fn walker(&self) -> impl FnMut(f64) -> capsize_hydro::Result<f64> + '_ {
        let mut start = None;
        move |phi| {
            let (g, next) = self.gz_from(phi, start)?;
            start = next;
            Ok(g)
        }
    }
}

impl ExactCurve for FreeTrimGz<'_> {
    fn gz(&self, phi: f64) -> capsize_hydro::Result<f64> {
        Ok(self.gz_from(phi, None)?.0)
    }

    fn root(&self, lever: f64, a: (f64, f64), b: (f64, f64)) -> capsize_hydro::Result<f64> {
        let mut failure = None;
        let mut gz = self.walker();
        let r = illinois(
            |p| match gz(p) {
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

    /// Brent's method: the maximum's heel to √ε relative (GZ is flat there
    /// to round-off below it), its GZ exact.
    fn maximum(&self, a: f64, b: f64) -> capsize_hydro::Result<(f64, f64)> {
        let mut gz = self.walker();
        let (x, v) = brent_minimise(|p| gz(p).map(|g| -g), a, b, 200, HEEL_TOL_DEG.to_radians())?;
        Ok((x, -v))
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
