//! The headline of a capsize diagram: each curve's lowest point in F and in
//! Ak, and what the boundary is there (transient, simulated, a wedge that
//! agrees with the simulation, or not a capsize boundary).

use super::*;
use capsize_roll::escape::SimulatedEscape;
use capsize_roll::ship::wave_slope;
use capsize_roll::wedge::LowestPoint;
use serde::{Deserialize, Serialize};

/// What a headline row's boundary is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BoundaryStatus {
    /// The Melnikov threshold: the onset of transient capsize (the safe
    /// basin's erosion), not a steady-state boundary.
    Transient,
    /// The simulated escape: the steady-state capsize boundary.
    Simulated,
    /// A wedge that agrees with the simulated escape there (within
    /// `disagreement_tolerance`): a capsize boundary.
    Agrees,
    /// A wedge below the simulated escape there: its loss of stability
    /// leads to another bounded attractor, not to capsize.
    NotCapsize,
    /// A wedge above the simulated escape there: the motion from rest
    /// escapes lower, so the wedge is not the lowest capsize boundary.
    EscapesBelow,
    /// A wedge with no simulation asked for: its loss of stability is taken
    /// as capsize without a check.
    Unchecked,
    /// The simulated escape was computed and the motion from rest escapes
    /// nowhere on the grid up to `f_max`: the capsize boundary lies above.
    NoEscape,
}

/// Which criterion-1 measure a headline row minimises.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Measure {
    /// The lowest F.
    F,
    /// The lowest Ak.
    Ak,
}

/// A row of the headline: a curve's lowest point in one measure.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HeadlineRow {
    /// The measure minimised.
    pub measure: Measure,
    /// The curve, named as in [`WaveCurve::name`]: `melnikov`, `simulated
    /// escape`, or `METHOD: wedge`.
    pub source: String,
    /// What the curve is there.
    pub status: BoundaryStatus,
    /// Ω at the lowest point (`None` for [`BoundaryStatus::NoEscape`]).
    pub omega: Option<f64>,
    /// F at the lowest point (`None` for [`BoundaryStatus::NoEscape`]).
    pub f: Option<f64>,
    /// What the row means, in words.
    pub note: String,
}

/// The simulated escape's lowest grid points in F and in Ak.
pub(super) fn simulated_lowest(sim: &SimulatedEscape, phi_v: f64) -> Option<LowestPoint> {
    let pts: Vec<(f64, f64)> = sim
        .points
        .iter()
        .filter_map(|p| p.f_escape.map(|f| (p.omega, f)))
        .collect();
    let by_f = pts.iter().copied().min_by(|a, b| a.1.total_cmp(&b.1))?;
    let by_ak = pts
        .iter()
        .map(|&(o, f)| (o, wave_slope(f, o, phi_v)))
        .min_by(|a, b| a.1.total_cmp(&b.1))?;
    Some(LowestPoint {
        omega_f: by_f.0,
        f0: by_f.1,
        omega_ak: by_ak.0,
        ak0: by_ak.1,
    })
}

/// The simulated escape F at `omega`, linear between the grid points; `None`
/// where a neighbouring grid point did not escape up to `f_max` (or outside
/// the grid).
pub fn simulated_f_at(sim: &SimulatedEscape, omega: f64) -> Option<f64> {
    let p = &sim.points;
    let i = p.iter().position(|q| q.omega >= omega)?;
    if p[i].omega == omega || i == 0 {
        return (p[i].omega == omega).then_some(p[i].f_escape).flatten();
    }
    let (a, b) = (&p[i - 1], &p[i]);
    let (fa, fb) = (a.f_escape?, b.f_escape?);
    Some(fa + (fb - fa) * (omega - a.omega) / (b.omega - a.omega))
}

/// The headline rows of a diagram (see [`CapsizeDiagram::headline`]).
pub(super) fn headline(d: &CapsizeDiagram, phi_v: f64) -> Vec<HeadlineRow> {
    let tol = d.options.disagreement_tolerance;
    let f_max = d.options.f_max;
    let mut rows = Vec::new();
    for measure in [Measure::F, Measure::Ak] {
        let pick = |omega_f: f64, f0: f64, omega_ak: f64, ak0: f64| match measure {
            Measure::F => (omega_f, f0),
            Measure::Ak => (omega_ak, capsize_roll::ship::forcing(ak0, omega_ak, phi_v)),
        };
        if let Some(m) = &d.melnikov {
            let c = &m.criterion1;
            let (omega, f) = pick(c.omega_f, c.f_min, c.omega_ak, c.ak_min);
            rows.push(HeadlineRow {
                measure,
                source: "melnikov".into(),
                status: BoundaryStatus::Transient,
                omega: Some(omega),
                f: Some(f),
                note: "the Melnikov threshold, where the safe basin begins to erode; not a steady-state boundary".into(),
            });
        }
        match (&d.simulated, &d.simulated_lowest_point) {
            (Some(_), Some(l)) => {
                let (omega, f) = pick(l.omega_f, l.f0, l.omega_ak, l.ak0);
                rows.push(HeadlineRow {
                    measure,
                    source: "simulated escape".into(),
                    status: BoundaryStatus::Simulated,
                    omega: Some(omega),
                    f: Some(f),
                    note: "the lowest steady-state capsize boundary, where the motion followed from rest escapes (lowest grid point)".into(),
                });
            }
            (Some(_), None) => rows.push(HeadlineRow {
                measure,
                source: "simulated escape".into(),
                status: BoundaryStatus::NoEscape,
                omega: None,
                f: None,
                note: format!("the motion followed from rest escapes nowhere on the grid up to F = {f_max}: the steady-state capsize boundary lies above (raise f_max to find it)"),
            }),
            (None, _) => {}
        }
        for w in &d.wedges {
            let Some(l) = &w.lowest_point else { continue };
            let (omega, f) = pick(l.omega_f, l.f0, l.omega_ak, l.ak0);
            let (status, note) = match &d.simulated {
                None => (
                    BoundaryStatus::Unchecked,
                    "the wedge's loss of stability, taken as capsize unchecked: no simulation was asked for (add \"simulation\" to methods)".to_string(),
                ),
                Some(sim) => match simulated_f_at(sim, omega) {
                    None => (
                        BoundaryStatus::NotCapsize,
                        format!("not a capsize boundary: the motion followed from rest does not escape there up to F = {f_max}"),
                    ),
                    Some(fs) if fs > f * (1.0 + tol) => (
                        BoundaryStatus::NotCapsize,
                        format!(
                            "not a capsize boundary: the motion followed from rest escapes there only at F = {fs:.4} ({:.0}% higher)",
                            100.0 * (fs / f - 1.0)
                        ),
                    ),
                    Some(fs) if fs < f * (1.0 - tol) => (
                        BoundaryStatus::EscapesBelow,
                        format!(
                            "not the lowest capsize boundary: the motion followed from rest escapes there already at F = {fs:.4} ({:.0}% lower)",
                            100.0 * (1.0 - fs / f)
                        ),
                    ),
                    Some(fs) => (
                        BoundaryStatus::Agrees,
                        format!(
                            "a capsize boundary: the simulated escape there is at F = {fs:.4}, within {:.0}%",
                            100.0 * tol
                        ),
                    ),
                },
            };
            rows.push(HeadlineRow {
                measure,
                source: format!("{}: wedge", w.method),
                status,
                omega: Some(omega),
                f: Some(f),
                note,
            });
        }
    }
    rows
}
