//! The capsize diagram of a roll model: the Melnikov curve of transient
//! capsize, the steady-state wedge by each method asked for (fold and
//! flip/pitchfork loci along Ω), optionally the two-parameter loci, and the
//! criteria of [SCT]: 1, the lowest point (transient: min Ak_M; steady:
//! (Ak0, Ω0)); 2, the area under the curve between Ω1 and Ω2.

//!
//! The headline (each curve's lowest point and what it is) is in
//! [`headline`]; the wedges checked against the simulated escape in
//! [`compare`]; the diagram in metres and seconds in [`dimensional`].

use crate::error::{CapsizeError, Result};
use capsize_roll::Model;
use capsize_roll::escape::{EscapeOptions, SimulatedEscape, simulated_escape};
use capsize_roll::harmonic_balance::Instability;
use capsize_roll::locus::{Corner, Locus, LocusOptions, two_parameter_loci};
use capsize_roll::melnikov::{Melnikov, MelnikovMinimum, MelnikovPoint};
use capsize_roll::separatrix::SeparatrixKind;
use capsize_roll::ship::wave_slope;
use capsize_roll::wedge::{LowestPoint, ResponseMethod, WedgeOptions, WedgePoint, wedge};
use serde::{Deserialize, Serialize};

mod compare;
mod dimensional;
mod headline;

pub use dimensional::{DimensionalDiagram, HeadlineWave, WaveCurve};

pub use headline::{BoundaryStatus, HeadlineRow, Measure, simulated_f_at};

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

/// The default methods of the diagram's wedges, comma-separated as the
/// CLI's `--method` takes them: the one-harmonic balance, seven harmonics
/// and shooting.
pub const DEFAULT_METHODS: &str = "hb,hb-7,shooting";

impl Default for DiagramOptions {
    fn default() -> Self {
        Self {
            omega_min: 0.5,
            omega_max: 1.3,
            points: 81,
            methods: DEFAULT_METHODS.split(',').map(String::from).collect(),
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
    fn methods(&self) -> Result<(Vec<ResponseMethod>, bool)> {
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

    fn loci_options(&self) -> WedgeOptions {
        WedgeOptions {
            f_max: self.f_max,
            max_amplitude: self.max_amplitude,
            ..WedgeOptions::default()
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
pub enum BranchKind {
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

impl BranchKind {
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
    pub boundary: Vec<Option<BranchKind>>,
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

/// One point of a capsize diagram as a row of its table: `method_id` 0
/// is the Melnikov curve (its F_M in `F_boundary`), then the wedge
/// methods in order, then the simulated escape; with a wave scale, the
/// point's wave.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DiagramRow {
    /// 0 Melnikov, k the k-th wedge method, one past them the simulation.
    pub method_id: usize,
    /// Ω.
    pub omega: f64,
    /// F_A, the wedge's first fold.
    #[serde(rename = "F_fold")]
    pub f_fold: Option<f64>,
    /// F_I, the wedge's instability.
    #[serde(rename = "F_instability")]
    pub f_instability: Option<f64>,
    /// The boundary F (F_M, F_w or the escape F).
    #[serde(rename = "F_boundary")]
    pub f_boundary: Option<f64>,
    /// Its wave slope Ak = F·φ_v/Ω² ([SCT eq. 5]).
    #[serde(rename = "Ak_boundary")]
    pub ak_boundary: Option<f64>,
    /// The boundary's wave, with a wave scale (its cells empty without a
    /// boundary).
    #[serde(flatten)]
    pub wave: Option<DiagramWave>,
}

/// The wave of a diagram row ([`crate::waves::Wave`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DiagramWave {
    /// T_w (s).
    #[serde(rename = "T_w_s")]
    pub t_w_s: Option<f64>,
    /// λ (m).
    pub lambda_m: Option<f64>,
    /// H (m).
    #[serde(rename = "H_m")]
    pub h_m: Option<f64>,
    /// H/λ.
    pub steepness: Option<f64>,
    /// Whether the sea can hold it.
    pub realisable: Option<bool>,
    /// Why not.
    pub unrealisable_reason: Option<crate::waves::Unrealisable>,
}

impl CapsizeDiagram {
    /// The diagram as rows: the Melnikov curve, each wedge, the simulated
    /// escape; each with its wave when `scale` is given.
    pub fn rows(&self, scale: Option<&crate::waves::WaveScale>) -> Vec<DiagramRow> {
        let phi_v = self.phi_v_deg.to_radians();
        let mut rows = Vec::new();
        let mut push = |method_id, omega, f_fold, f_instability, f: Option<f64>, ak| {
            let wave = scale.map(|s| {
                let w = f.map(|f| s.wave(omega, f));
                DiagramWave {
                    t_w_s: w.map(|w| w.t_w_s),
                    lambda_m: w.map(|w| w.lambda_m),
                    h_m: w.map(|w| w.h_m),
                    steepness: w.map(|w| w.steepness),
                    realisable: w.map(|w| w.realisable),
                    unrealisable_reason: w.and_then(|w| w.unrealisable_reason),
                }
            });
            rows.push(DiagramRow {
                method_id,
                omega,
                f_fold,
                f_instability,
                f_boundary: f,
                ak_boundary: ak,
                wave,
            });
        };
        if let Some(m) = &self.melnikov {
            for p in &m.curve {
                push(0, p.omega, None, None, Some(p.f), Some(p.ak));
            }
        }
        for (k, w) in self.wedges.iter().enumerate() {
            for (i, p) in w.points.iter().enumerate() {
                let ak = w.ak.get(i).copied().flatten();
                push(k + 1, p.omega, p.f_fold, p.f_instability, p.f, ak);
            }
        }
        if let Some(sim) = &self.simulated {
            for p in &sim.points {
                let ak = p.f_escape.map(|f| wave_slope(f, p.omega, phi_v));
                push(self.wedges.len() + 1, p.omega, None, None, p.f_escape, ak);
            }
        }
        rows
    }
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

/// Computes the capsize diagram of `model` (its own F and Ω are ignored).
pub fn capsize_diagram(model: &Model, opts: &DiagramOptions) -> Result<CapsizeDiagram> {
    capsize_diagram_with(model, opts, crate::progress::NO_PROGRESS)
}

/// [`capsize_diagram`], reporting its parts to `progress` as they finish:
/// the Melnikov curve, each method's wedge (with its two-parameter loci)
/// and the simulated escape.
pub fn capsize_diagram_with(
    model: &Model,
    opts: &DiagramOptions,
    progress: crate::progress::Progress<'_>,
) -> Result<CapsizeDiagram> {
    let omegas = opts.omegas()?;
    let (methods, simulation) = opts.methods()?;
    let parts =
        crate::progress::Counter::new(1 + methods.len() + usize::from(simulation), progress);
    if !(opts.disagreement_tolerance > 0.0 && opts.disagreement_tolerance.is_finite()) {
        return Err(CapsizeError::InvalidParameter {
            name: "disagreement_tolerance",
            reason: format!("must be > 0, got {}", opts.disagreement_tolerance),
        });
    }
    // The simulation's options are checked whether or not it is asked for:
    // the diagram echoes them, so they must be valid (no NaN) either way.
    let sopts = EscapeOptions {
        f_max: opts.f_max,
        ..opts.simulation
    };
    sopts.validate()?;
    if !opts.simulation.f_max.is_finite() {
        return Err(CapsizeError::InvalidParameter {
            name: "simulation f_max",
            reason: format!(
                "must be finite (the diagram's f_max replaces it), got {}",
                opts.simulation.f_max
            ),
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
    parts.add(1);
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
            let locus_opts = LocusOptions::in_range(lo, hi);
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
                .map(|p| BranchKind::of(p, wg.instability))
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
        parts.add(1);
    }
    let simulated = if simulation {
        let sim = simulated_escape(model, &omegas, &sopts)?;
        parts.add(1);
        Some(sim)
    } else {
        None
    };
    let mut findings = compare::gaps(&wedges, opts.f_max);
    if let Some(sim) = &simulated {
        findings.extend(compare::compare(&wedges, sim, opts.disagreement_tolerance));
    }
    let simulated_lowest_point = simulated
        .as_ref()
        .and_then(|s| headline::simulated_lowest(s, phi_v));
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
    d.headline = headline::headline(&d, phi_v);
    Ok(d)
}
