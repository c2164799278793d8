//! The capsize diagram in metres and seconds: each curve as wave period and
//! height, and the headline's waves.

use super::*;
use crate::waves::{Wave, WaveScale};
use capsize_roll::ship::wave_slope;
use serde::{Deserialize, Serialize};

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
