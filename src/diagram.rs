//! The capsize diagram of a roll model: the Melnikov curve of transient
//! capsize, the steady-state wedge by each method asked for (fold and
//! flip/pitchfork loci along Ω), optionally the two-parameter loci, and the
//! criteria of [SCT]: 1, the lowest point (transient: min Ak_M; steady:
//! (Ak0, Ω0)); 2, the area under the curve between Ω1 and Ω2.

use crate::error::{CapsizeError, Result};
use crate::waves::{Wave, WaveScale};
use capsize_roll::Model;
use capsize_roll::escape::{EscapeOptions, JumpKind, SimulatedEscape, simulated_escape};
use capsize_roll::harmonic_balance::Instability;
use capsize_roll::locus::{Corner, Locus, LocusOptions, two_parameter_loci};
use capsize_roll::melnikov::{Melnikov, MelnikovMinimum, MelnikovPoint};
use capsize_roll::separatrix::SeparatrixKind;
use capsize_roll::ship::wave_slope;
use capsize_roll::wedge::{LociOptions, LowestPoint, Method, WedgePoint, wedge};
use serde::{Deserialize, Serialize};

/// `n` values of Ω evenly spaced over [lo, hi], both ends included
/// (0 < lo < hi, 2 ≤ n ≤ 100000).
pub fn omega_grid(lo: f64, hi: f64, n: usize) -> Result<Vec<f64>> {
    if !(lo.is_finite() && hi.is_finite() && lo > 0.0 && hi > lo) {
        return Err(CapsizeError::InvalidParameter {
            name: "Omega range",
            reason: format!("need 0 < omega_min < omega_max, got [{lo}, {hi}]"),
        });
    }
    if !(2..=100_000).contains(&n) {
        return Err(CapsizeError::InvalidParameter {
            name: "points",
            reason: format!("must be 2..=100000, got {n}"),
        });
    }
    Ok((0..n)
        .map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
        .collect())
}

/// What to compute for a capsize diagram.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DiagramOptions {
    /// Lowest Ω.
    pub omega_min: f64,
    /// Highest Ω.
    pub omega_max: f64,
    /// Points along Ω (≥ 2).
    pub points: usize,
    /// Methods: `hb`, `hb-N`, `shooting`, and `simulation` (the escape
    /// boundary by simulation, [`capsize_roll::escape`]).
    pub methods: Vec<String>,
    /// The largest F followed along each response.
    pub f_max: f64,
    /// A response beyond this max |x| counts as escaped.
    pub max_amplitude: f64,
    /// Also continue the fold and flip/pitchfork loci in (Ω, F).
    pub two_parameter: bool,
    /// Evenly spaced seeds of the two-parameter loci (0..=100), besides the
    /// ones at and beside the grid's lowest point.
    pub seeds: usize,
    /// φ_v (deg) for Ak; by default the curve's own (50° for polynomials).
    pub phi_v_deg: Option<f64>,
    /// The simulation's options (its `f_max` is the diagram's).
    pub simulation: EscapeOptions,
    /// The relative difference between a wedge and the simulated escape
    /// beyond which the report says that they disagree.
    pub disagreement_tolerance: f64,
}

impl Default for DiagramOptions {
    fn default() -> Self {
        Self {
            omega_min: 0.5,
            omega_max: 1.3,
            points: 81,
            methods: vec!["hb".into(), "hb-7".into(), "shooting".into()],
            f_max: 0.6,
            max_amplitude: 1.2,
            two_parameter: false,
            seeds: 4,
            phi_v_deg: None,
            simulation: EscapeOptions::default(),
            disagreement_tolerance: 0.05,
        }
    }
}

impl DiagramOptions {
    /// The Ω grid: `points` evenly spaced over [Ω_min, Ω_max].
    pub fn omegas(&self) -> Result<Vec<f64>> {
        omega_grid(self.omega_min, self.omega_max, self.points)
    }

    /// The steady-state methods, and whether the simulation is asked for.
    fn methods(&self) -> Result<(Vec<Method>, bool)> {
        let mut simulation = false;
        let mut methods = Vec::new();
        for s in &self.methods {
            if s == "simulation" {
                simulation = true;
            } else {
                methods.push(s.parse().map_err(|e: capsize_roll::RollError| {
                    CapsizeError::InvalidParameter {
                        name: "method",
                        reason: format!("{e}, or simulation"),
                    }
                })?);
            }
        }
        Ok((methods, simulation))
    }

    fn loci_options(&self) -> LociOptions {
        LociOptions {
            f_max: self.f_max,
            max_amplitude: self.max_amplitude,
            ..LociOptions::default()
        }
    }

    /// The two-parameter seeds: `seeds` evenly inside (Ω_min, Ω_max), and at
    /// and beside the grid's lowest point (the boundary jumps there, and its
    /// events may sit at a turn of a locus).
    pub fn seeds_around(&self, low: Option<&LowestPoint>) -> Result<Vec<f64>> {
        if self.seeds > 100 {
            return Err(CapsizeError::InvalidParameter {
                name: "seeds",
                reason: format!("must be 0..=100, got {}", self.seeds),
            });
        }
        let (lo, hi) = (self.omega_min, self.omega_max);
        let mut seeds: Vec<f64> = (1..=self.seeds)
            .map(|i| lo + (hi - lo) * i as f64 / (self.seeds + 1) as f64)
            .collect();
        seeds.extend(low.iter().flat_map(|l| {
            let d = 0.005 * (hi - lo);
            [l.omega_f - d, l.omega_f, l.omega_f + d]
        }));
        Ok(seeds)
    }
}

/// The Melnikov part of the diagram.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MelnikovDiagram {
    /// The separatrix: homoclinic or heteroclinic, with its saddles.
    pub separatrix: SeparatrixKind,
    /// The saddle energy E_s.
    pub saddle_energy: f64,
    /// F_M(Ω) and Ak_M(Ω) along the grid.
    pub curve: Vec<MelnikovPoint>,
    /// Criterion 1 (transient): the lowest points in F and in Ak.
    pub criterion1: MelnikovMinimum,
    /// Criterion 2 (transient): ∫ Ak_M dΩ over [Ω_min, Ω_max].
    pub criterion2_area_ak: f64,
}

/// The wedge's lowest point on the two-parameter loci.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LociCorner {
    /// Ω there.
    pub omega: f64,
    /// F there.
    pub f: f64,
    /// Ak there.
    pub ak: f64,
    /// max |x| of the response there.
    pub amplitude: f64,
}

/// The two-parameter loci of a method.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TwoParameterLoci {
    /// The seeds used (Ω).
    pub seeds: Vec<f64>,
    /// The loci (fold first).
    pub loci: Vec<Locus>,
    /// The wedge's lowest point on them.
    pub lowest_point: Option<LociCorner>,
}

/// The kind of a branch of the diagram, named as the report names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Branch {
    /// A fold (saddle-node) of the periodic response.
    Fold,
    /// A flip (period doubling).
    Flip,
    /// A symmetry-breaking pitchfork.
    Pitchfork,
    /// The resonant response grows past the amplitude bound.
    AmplitudeBound,
    /// The escape found by simulation.
    SimulatedEscape,
    /// A jump of the simulated motion to another bounded attractor.
    Jump,
}

impl Branch {
    /// What sets the boundary F_w of a wedge point.
    fn of(p: &WedgePoint, instability: Instability) -> Option<Self> {
        let f = p.f?;
        Some(if p.f_instability == Some(f) {
            match instability {
                Instability::Flip => Self::Flip,
                Instability::Pitchfork => Self::Pitchfork,
            }
        } else if p.f_fold == Some(f) || p.f_upper_fold == Some(f) {
            Self::Fold
        } else {
            Self::AmplitudeBound
        })
    }
}

/// The steady-state wedge of one method.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WedgeDiagram {
    /// `hb`, `hb-N` or `shooting`.
    pub method: String,
    /// The kind of the right side: flip or pitchfork.
    pub instability: Instability,
    /// The boundary along the Ω grid (F_fold, F_instability, F_w).
    pub points: Vec<WedgePoint>,
    /// Ak_w = F_w·φ_v/Ω² along the grid (None in a gap).
    pub ak: Vec<Option<f64>>,
    /// What sets F_w at each Ω (None in a gap).
    pub boundary: Vec<Option<Branch>>,
    /// Criterion 1 (steady): the lowest points (F0, Ω0) and (Ak0, Ω).
    pub lowest_point: Option<LowestPoint>,
    /// Criterion 2 (steady): ∫ Ak_w dΩ over [Ω_min, Ω_max] (gaps skipped).
    pub area_ak: f64,
    /// The two-parameter loci, if asked for.
    pub two_parameter: Option<TwoParameterLoci>,
}

/// A capsize diagram.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CapsizeDiagram {
    /// φ_v used for Ak (deg).
    pub phi_v_deg: f64,
    /// The options it was computed with.
    pub options: DiagramOptions,
    /// The Ω grid.
    pub omegas: Vec<f64>,
    /// The Melnikov curve (None for a restoring curve without saddles).
    pub melnikov: Option<MelnikovDiagram>,
    /// The wedge by each method, in the order asked.
    pub wedges: Vec<WedgeDiagram>,
    /// The escape boundary by simulation, if asked for.
    pub simulated: Option<SimulatedEscape>,
    /// What the diagram means, in words: where a wedge and the simulated
    /// escape disagree.
    pub findings: Vec<String>,
    /// The simulated escape's lowest grid points in F and in Ak, if the
    /// simulation was asked for and escaped anywhere up to `f_max`.
    pub simulated_lowest_point: Option<LowestPoint>,
    /// What was asked for and is not in the diagram, and why.
    pub omitted: Vec<Omission>,
    /// The headline: for each criterion 1 (the lowest point in F and in
    /// Ak), the transient threshold, the lowest capsize boundary and each
    /// wedge's lowest point with what it is (see [`BoundaryStatus`]).
    pub headline: Vec<HeadlineRow>,
}

/// A part of the diagram that was asked for (or is always drawn) and could
/// not be computed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Omission {
    /// `melnikov`, or a method's name.
    pub part: String,
    /// Why, in words (the error).
    pub reason: String,
}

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

/// Computes the capsize diagram of `model` (its own F and Ω are ignored).
pub fn capsize_diagram(model: &Model, opts: &DiagramOptions) -> Result<CapsizeDiagram> {
    let omegas = opts.omegas()?;
    let (methods, simulation) = opts.methods()?;
    if !(opts.disagreement_tolerance > 0.0 && opts.disagreement_tolerance.is_finite()) {
        return Err(CapsizeError::InvalidParameter {
            name: "disagreement_tolerance",
            reason: format!("must be > 0, got {}", opts.disagreement_tolerance),
        });
    }
    let phi_v = model.phi_v_for_ak(opts.phi_v_deg)?;
    let (lo, hi) = (opts.omega_min, opts.omega_max);
    let lopts = opts.loci_options();
    let mut omitted = Vec::new();
    let melnikov = (|| -> capsize_roll::Result<MelnikovDiagram> {
        let mel = Melnikov::new(model)?;
        Ok(MelnikovDiagram {
            separatrix: mel.separatrix.kind,
            saddle_energy: mel.separatrix.energy,
            curve: mel.curve(&omegas, phi_v)?,
            criterion1: mel.criterion1(lo, hi, phi_v)?,
            criterion2_area_ak: mel.criterion2(lo, hi, phi_v)?,
        })
    })();
    let melnikov = match melnikov {
        Ok(m) => Some(m),
        Err(e) => {
            omitted.push(Omission {
                part: "melnikov".into(),
                reason: e.to_string(),
            });
            None
        }
    };
    let mut wedges = Vec::with_capacity(methods.len());
    for method in methods {
        let wg = wedge(model, method, &omegas, &lopts)?;
        let lowest_point = wg.lowest_point(model, phi_v, &lopts)?;
        if lowest_point.is_none() {
            let k = wg.points.iter().filter(|p| p.f.is_some()).count();
            omitted.push(Omission {
                part: format!("{method}: wedge, lowest point"),
                reason: format!(
                    "the wedge has a boundary at {k} of {} grid points, fewer than the 3 a lowest point needs (raise f_max, widen the Ω range or add points)",
                    wg.points.len()
                ),
            });
        }
        let two_parameter = if opts.two_parameter {
            let seeds = opts.seeds_around(lowest_point.as_ref())?;
            let locus_opts = LocusOptions {
                omega_min: lo,
                omega_max: hi,
                h_max: 0.02,
                max_steps: 400,
            };
            let l2 = two_parameter_loci(model, method, &seeds, &lopts, &locus_opts)?;
            Some(TwoParameterLoci {
                seeds,
                loci: l2.loci,
                lowest_point: l2.corner.map(|c: Corner| LociCorner {
                    omega: c.omega,
                    f: c.f,
                    ak: wave_slope(c.f, c.omega, phi_v),
                    amplitude: c.amplitude,
                }),
            })
        } else {
            None
        };
        wedges.push(WedgeDiagram {
            method: method.to_string(),
            instability: wg.instability,
            boundary: wg
                .points
                .iter()
                .map(|p| Branch::of(p, wg.instability))
                .collect(),
            ak: wg
                .points
                .iter()
                .map(|p| p.f.map(|f| wave_slope(f, p.omega, phi_v)))
                .collect(),
            area_ak: wg.area(lo, hi, phi_v)?,
            points: wg.points,
            lowest_point,
            two_parameter,
        });
    }
    let simulated = if simulation {
        let sopts = EscapeOptions {
            f_max: opts.f_max,
            ..opts.simulation
        };
        Some(simulated_escape(model, &omegas, &sopts)?)
    } else {
        None
    };
    let mut findings = gaps(&wedges, opts.f_max);
    if let Some(sim) = &simulated {
        findings.extend(compare(&wedges, sim, opts.disagreement_tolerance));
    }
    let simulated_lowest_point = simulated.as_ref().and_then(|s| simulated_lowest(s, phi_v));
    let mut d = CapsizeDiagram {
        phi_v_deg: phi_v.to_degrees(),
        options: opts.clone(),
        omegas,
        melnikov,
        wedges,
        simulated,
        findings,
        simulated_lowest_point,
        omitted,
        headline: Vec::new(),
    };
    d.headline = headline(&d, phi_v);
    Ok(d)
}

/// The simulated escape's lowest grid points in F and in Ak.
fn simulated_lowest(sim: &SimulatedEscape, phi_v: f64) -> Option<LowestPoint> {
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
fn headline(d: &CapsizeDiagram, phi_v: f64) -> Vec<HeadlineRow> {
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

/// A run of Ω grid points where a wedge and the simulation disagree the
/// same way.
struct Stretch {
    from: f64,
    to: f64,
    worst: f64,
}

fn stretches(points: impl Iterator<Item = (f64, Option<f64>)>) -> Vec<Stretch> {
    let mut out: Vec<Stretch> = Vec::new();
    let mut open = false;
    for (w, d) in points {
        match (d, open) {
            (Some(d), true) => {
                let s = out.last_mut().expect("an open stretch");
                s.to = w;
                s.worst = s.worst.max(d);
            }
            (Some(d), false) => {
                out.push(Stretch {
                    from: w,
                    to: w,
                    worst: d,
                });
                open = true;
            }
            (None, _) => open = false,
        }
    }
    out
}

/// Where a wedge has no boundary, in words: the loss of stability lies
/// above the largest F followed (or the response could not be followed).
fn gaps(wedges: &[WedgeDiagram], f_max: f64) -> Vec<String> {
    let mut out = Vec::new();
    for w in wedges {
        let none = stretches(
            w.points
                .iter()
                .map(|p| (p.omega, p.f.is_none().then_some(0.0))),
        );
        for s in &none {
            out.push(format!(
                "For Ω in [{:.3}, {:.3}] the {} wedge has no boundary up to F = {f_max}: no loss of stability was found along the response followed from rest below that forcing (raise f_max to look higher).",
                s.from, s.to, w.method
            ));
        }
    }
    out
}

/// Where each wedge and the simulated escape disagree beyond `tol`
/// (relative), in words.
fn compare(wedges: &[WedgeDiagram], sim: &SimulatedEscape, tol: f64) -> Vec<String> {
    let mut out = Vec::new();
    let f_max = sim.options.f_max;
    for w in wedges {
        let pairs: Vec<(f64, Option<f64>, Option<f64>)> = w
            .points
            .iter()
            .zip(&sim.points)
            .map(|(p, s)| (p.omega, p.f, s.f_escape))
            .collect();
        // The wedge below the simulated escape: its instability is not capsize.
        let above = stretches(pairs.iter().map(|&(om, fw, fs)| {
            let fs = fs.unwrap_or(f64::INFINITY);
            (
                om,
                fw.filter(|&fw| fs > fw * (1.0 + tol))
                    .map(|fw| fs / fw - 1.0),
            )
        }));
        for s in &above {
            let jumps: Vec<String> = w
                .points
                .iter()
                .zip(&sim.points)
                .filter(|(p, _)| p.omega >= s.from && p.omega <= s.to)
                .flat_map(|(p, sp)| {
                    let fw = p.f.unwrap_or(0.0);
                    sp.jumps
                        .iter()
                        .filter(move |j| j.f_after >= fw * (1.0 - tol))
                        .map(move |j| (sp.omega, j))
                })
                .take(4)
                .map(|(om, j)| match j.kind {
                    JumpKind::Attractor => format!(
                        "Ω = {om:.3}, F = {:.4}: amplitude {:.3} → {:.3}",
                        j.f_after, j.amplitude_before, j.amplitude_after
                    ),
                    JumpKind::Period => format!(
                        "Ω = {om:.3}, F = {:.4}: section period {} → {}",
                        j.f_after,
                        j.period_before.map_or("none".into(), |p| p.to_string()),
                        j.period_after
                            .map_or("none (chaos or long transient)".into(), |p| p.to_string())
                    ),
                })
                .collect();
            let worst = if s.worst.is_finite() {
                format!("up to {:.0}% higher", 100.0 * s.worst)
            } else {
                format!("or not at all up to F = {f_max}")
            };
            out.push(format!(
                "For Ω in [{:.3}, {:.3}] the {} wedge is not the capsize boundary: the motion followed from rest escapes only at a larger F ({worst}). There the wedge's instability leads to another bounded attractor{}.",
                s.from,
                s.to,
                w.method,
                if jumps.is_empty() {
                    String::new()
                } else {
                    format!(" ({})", jumps.join("; "))
                }
            ));
        }
        let below = stretches(pairs.iter().map(|&(om, fw, fs)| {
            let fw = fw.unwrap_or(f64::INFINITY);
            (
                om,
                fs.filter(|&fs| fs < fw * (1.0 - tol))
                    .map(|fs| 1.0 - fs / fw),
            )
        }));
        for s in &below {
            out.push(format!(
                "For Ω in [{:.3}, {:.3}] the motion followed from rest escapes below the {} wedge (by up to {:.0}%): the wedge misses a loss of stability there, or the attractor from rest is not the branch the wedge follows.",
                s.from,
                s.to,
                w.method,
                (100.0 * s.worst).min(100.0)
            ));
        }
    }
    out
}

/// A curve of the diagram in waves: (T_w, H) along Ω.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WaveCurve {
    /// What it is: `melnikov`, or `METHOD: wedge`.
    pub name: String,
    /// The waves along it (gaps left out).
    pub waves: Vec<Wave>,
}

/// The capsize diagram in metres and seconds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DimensionalDiagram {
    /// The scales used.
    pub scale: WaveScale,
    /// The natural roll period T_φ (s).
    pub natural_period_s: f64,
    /// The Melnikov curve and each wedge as waves.
    pub curves: Vec<WaveCurve>,
    /// The breaking limit H/λ = 1/7 along the grid.
    pub breaking: Vec<Wave>,
    /// Where each curve meets the breaking limit: (name, Ω) pairs, from
    /// which Ω1 and Ω2 of the area criteria may be taken.
    pub breaking_crossings: Vec<(String, f64)>,
    /// The headline ([`CapsizeDiagram::headline`]) as waves.
    pub headline: Vec<HeadlineWave>,
}

/// A headline row as a wave, with the lowest realisable point beside the
/// mathematical one.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HeadlineWave {
    /// The row.
    #[serde(flatten)]
    pub row: HeadlineRow,
    /// The wave at the row's lowest point (which may not be realisable;
    /// `None` where the row has no point).
    pub wave: Option<Wave>,
    /// The lowest realisable wave of the same curve in the same measure:
    /// the row's own wave if it is realisable, else the lowest grid point
    /// whose wave is (`None` if none is).
    pub realisable_lowest: Option<Wave>,
}

impl CapsizeDiagram {
    /// The lowest capsize boundary in `measure`: the simulated escape where
    /// it was computed, else the lowest of the unchecked wedges (the wedge's
    /// loss of stability taken as capsize); `None` if there is none.
    pub fn capsize_boundary(&self, measure: Measure) -> Option<&HeadlineRow> {
        let rows = self.headline.iter().filter(|r| r.measure == measure);
        if self.simulated.is_some() {
            return rows.into_iter().find(|r| r.source == "simulated escape");
        }
        rows.filter(|r| r.status == BoundaryStatus::Unchecked)
            .min_by(|a, b| {
                let k = |r: &HeadlineRow| match (r.omega, r.f, measure) {
                    (Some(_), Some(f), Measure::F) => f,
                    (Some(o), Some(f), Measure::Ak) => {
                        wave_slope(f, o, self.phi_v_deg.to_radians())
                    }
                    _ => f64::INFINITY,
                };
                k(a).total_cmp(&k(b))
            })
    }

    /// The diagram as waves: (Ω, F) → (T_w, H) by `scale`.
    pub fn dimensional(&self, scale: &WaveScale) -> DimensionalDiagram {
        let mut curves = Vec::new();
        if let Some(m) = &self.melnikov {
            curves.push(WaveCurve {
                name: "melnikov".into(),
                waves: m.curve.iter().map(|p| scale.wave(p.omega, p.f)).collect(),
            });
        }
        for w in &self.wedges {
            curves.push(WaveCurve {
                name: format!("{}: wedge", w.method),
                waves: w
                    .points
                    .iter()
                    .filter_map(|p| p.f.map(|f| scale.wave(p.omega, f)))
                    .collect(),
            });
        }
        if let Some(sim) = &self.simulated {
            curves.push(WaveCurve {
                name: "simulated escape".into(),
                waves: sim
                    .points
                    .iter()
                    .filter_map(|p| p.f_escape.map(|f| scale.wave(p.omega, f)))
                    .collect(),
            });
        }
        let breaking = self
            .omegas
            .iter()
            .map(|&o| scale.wave(o, scale.breaking_f(o)))
            .collect();
        let mut breaking_crossings = Vec::new();
        for c in &curves {
            for pair in c.waves.windows(2) {
                let g = |w: &Wave| w.f - scale.breaking_f(w.omega);
                let (g0, g1) = (g(&pair[0]), g(&pair[1]));
                if g0 == 0.0 || g0 * g1 < 0.0 {
                    let t = g0 / (g0 - g1);
                    let om = pair[0].omega + t * (pair[1].omega - pair[0].omega);
                    breaking_crossings.push((c.name.clone(), om));
                }
            }
        }
        let headline = self
            .headline
            .iter()
            .map(|row| {
                let wave = row.omega.zip(row.f).map(|(o, f)| scale.wave(o, f));
                let key = |w: &Wave| match row.measure {
                    Measure::F => w.f,
                    Measure::Ak => w.ak,
                };
                let realisable_lowest = if let Some(w) = wave.filter(|w| w.realisable) {
                    Some(w)
                } else if wave.is_none() {
                    None
                } else {
                    curves.iter().find(|c| c.name == row.source).and_then(|c| {
                        c.waves
                            .iter()
                            .filter(|w| w.realisable)
                            .min_by(|a, b| key(a).total_cmp(&key(b)))
                            .copied()
                    })
                };
                HeadlineWave {
                    row: row.clone(),
                    wave,
                    realisable_lowest,
                }
            })
            .collect();
        DimensionalDiagram {
            scale: *scale,
            natural_period_s: scale.natural_period_s(),
            curves,
            breaking,
            breaking_crossings,
            headline,
        }
    }
}
