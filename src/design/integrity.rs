//! The transient criterion from the basins themselves (issue #14, item 3):
//! at a frequency ratio Ω, the forcing F_I(Ω) at which the global integrity
//! measure GIM = A(F)/A0 of the safe basin falls through a threshold
//! (default 0.9, Thompson's "Dover cliff"), and its minimum over Ω as a wave
//! slope Ak_I = F_I·φ_v/Ω² (larger is safer).
//!
//! Every GIM is computed by the route of `capsize integrity` (the roll
//! crate's [`reference_task`] and [`points_task`], the units of
//! [`capsize_roll::integrity::integrity_sweep`]): A0 is the safe area of the
//! same model with F = 0 on the same grid, cycles and steps, so a GIM here
//! is bit for bit the one the single-point command prints for the same
//! model, Ω, F and grid.
//!
//! The search at one Ω (deterministic, documented so it can be replayed):
//! 1. Start at the Melnikov threshold F_M(Ω) (below it the stable and
//!    unstable manifolds do not intersect and the basin is not eroded, so
//!    the cliff lies above it). Evaluate GIM(F_M).
//! 2. If GIM ≥ g (the threshold), step up F ← F·`growth` until GIM < g;
//!    otherwise step down F ← F/`growth` until GIM ≥ g (at most
//!    `max_steps` steps each way; F = 0 has GIM = 1 exactly). Give up
//!    (no value) when F passes `f_max` upward.
//! 3. Bisect the bracket [F_lo, F_hi] (GIM(F_lo) ≥ g > GIM(F_hi))
//!    `bisections` times, keeping that property.
//! 4. F_I = F_lo + (F_hi − F_lo)·(GIM_lo − g)/(GIM_lo − GIM_hi), the linear
//!    interpolation of GIM through g in the final bracket.
//!
//! Cost: one reference basin plus (1 + steps + bisections) basins per Ω,
//! about 8 with the defaults. Over Ω the criterion is taken either at the Ω
//! of the design's own Melnikov minimum only ([`IntegrityOmegas::MelnikovMin`],
//! the default, which a 41 × 41 map affords), at every Ω of the design's
//! grid, or at a given list.

use crate::error::{CapsizeError, Result, positive};
use capsize_roll::Model;
use capsize_roll::basin::{BasinOptions, Monitor, Window};
use capsize_roll::integrity::{
    IntegrityPoint, Reference, SweepConfig, points_task, reference_task,
};
use capsize_roll::melnikov::Melnikov;
use capsize_roll::ship::wave_slope;
use serde::{Deserialize, Serialize};

/// Where along Ω the integrity criterion is evaluated.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", content = "omegas", rename_all = "snake_case")]
pub enum IntegrityOmegas {
    /// Only at the Ω of the design's Melnikov minimum (one Ω per design).
    MelnikovMin,
    /// At every Ω of the design's grid (`omega_points` of them).
    Grid,
    /// At these Ω.
    List(Vec<f64>),
}

/// Settings of the integrity criterion.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct IntegrityOptions {
    /// The GIM threshold g in (0, 1] (0.9: the Dover cliff).
    pub threshold: f64,
    /// Cells per side of the basin grid (101: 101² trajectories a basin).
    pub grid: usize,
    /// The x window (x = φ/φ_v).
    pub x_range: (f64, f64),
    /// The ẋ window.
    pub v_range: (f64, f64),
    /// Forcing cycles N per trajectory.
    pub cycles: u32,
    /// Fixed RK4 steps per forcing cycle.
    pub steps_per_cycle: usize,
    /// Transient cycles before the main attractor's Poincaré point.
    pub attractor_cycles: u32,
    /// Where along Ω.
    pub omegas: IntegrityOmegas,
    /// The factor F is stepped by while bracketing (> 1).
    pub growth: f64,
    /// The most bracketing steps each way.
    pub max_steps: u32,
    /// Bisections of the bracket.
    pub bisections: u32,
    /// The largest F searched.
    pub f_max: f64,
}

impl Default for IntegrityOptions {
    fn default() -> Self {
        Self {
            threshold: 0.9,
            grid: 101,
            x_range: (-1.2, 1.2),
            v_range: (-1.2, 1.2),
            cycles: 16,
            steps_per_cycle: 64,
            attractor_cycles: 200,
            omegas: IntegrityOmegas::MelnikovMin,
            growth: 1.5,
            max_steps: 12,
            bisections: 4,
            f_max: 2.0,
        }
    }
}

fn bad(name: &'static str, reason: String) -> CapsizeError {
    CapsizeError::InvalidParameter { name, reason }
}

impl IntegrityOptions {
    /// The basin options: the grid × grid window, cycles and steps (the
    /// `capsize integrity` flags `--x-range --v-range --nx --nv --cycles
    /// --steps --attractor-cycles`).
    pub fn basin_options(&self) -> Result<BasinOptions> {
        let w = Window::new(self.x_range, self.v_range, self.grid, self.grid)?;
        let mut o = BasinOptions::new(w);
        o.cycles = self.cycles;
        o.steps_per_cycle = self.steps_per_cycle;
        o.attractor_cycles = self.attractor_cycles;
        o.validate()?;
        Ok(o)
    }

    /// Checks the options: the threshold in (0, 1], the grid, the search.
    pub fn check(&self) -> Result<()> {
        let g = self.threshold;
        if !(g > 0.0 && g <= 1.0) {
            return Err(bad(
                "integrity threshold",
                format!("the GIM threshold must lie in (0, 1], got {g}"),
            ));
        }
        if !(2..=2001).contains(&self.grid) {
            return Err(bad(
                "integrity grid",
                format!("must be 2..=2001 cells per side, got {}", self.grid),
            ));
        }
        self.basin_options()?;
        if !(self.growth.is_finite() && self.growth > 1.0) {
            return Err(bad(
                "integrity growth",
                format!("must be finite and > 1, got {}", self.growth),
            ));
        }
        if self.max_steps == 0 || self.max_steps > 100 || self.bisections > 60 {
            return Err(bad(
                "integrity search",
                format!(
                    "need 1..=100 bracketing steps and at most 60 bisections, got {} and {}",
                    self.max_steps, self.bisections
                ),
            ));
        }
        positive("integrity f_max", self.f_max)?;
        if let IntegrityOmegas::List(ws) = &self.omegas {
            if ws.is_empty() {
                return Err(bad("integrity omegas", "empty list".into()));
            }
            for &w in ws {
                positive("integrity omega", w)?;
            }
        }
        Ok(())
    }
}

/// The threshold forcing at one Ω.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IntegrityThreshold {
    /// Ω.
    pub omega: f64,
    /// The Melnikov threshold F_M(Ω) the search starts from.
    pub f_melnikov: f64,
    /// F_I, where GIM falls through the threshold (None: not below f_max).
    pub f: Option<f64>,
    /// Ak_I = F_I·φ_v/Ω².
    pub ak: Option<f64>,
    /// The final bracket (F_lo, F_hi): GIM(F_lo) ≥ g > GIM(F_hi).
    pub bracket: Option<(f64, f64)>,
    /// GIM at F_lo and F_hi.
    pub gim_bracket: Option<(f64, f64)>,
    /// The unforced safe area A0.
    pub reference_area: f64,
    /// Every (F, GIM) evaluated, in order (F = 0 not included).
    pub evaluated: Vec<(f64, f64)>,
    /// Basins computed (the reference included).
    pub basins: usize,
}

/// The forcing at which the GIM of `model` at `omega` falls through
/// `opts.threshold`, searched from `f_start` (the Melnikov threshold in
/// [`integrity_threshold`]) as the module doc says.
pub fn integrity_threshold_from(
    model: &Model,
    omega: f64,
    f_start: f64,
    phi_v: f64,
    opts: &IntegrityOptions,
) -> Result<IntegrityThreshold> {
    opts.check()?;
    positive("integrity start F", f_start)?;
    let bopts = opts.basin_options()?;
    let omegas = [omega];
    let config = SweepConfig {
        kind: SweepConfig::kind_of(false),
        model,
        options: &bopts,
        omegas: &omegas,
        forcings: &[],
    };
    config.options.validate()?;
    let (reference, _) = reference_task(&config, 0, &[], Monitor::none())?;
    let mut evaluated = Vec::new();
    let mut gim = |f: f64, reference: &Reference| -> Result<f64> {
        let fs = [f];
        let c = SweepConfig {
            forcings: &fs,
            ..config
        };
        let mut out: Option<IntegrityPoint> = None;
        points_task(&c, 0, &[0], reference, Monitor::none(), &mut |p| {
            out = Some(p);
            Ok(())
        })?;
        let g = out.map(|p| p.gim).unwrap_or(1.0);
        evaluated.push((f, g));
        Ok(g)
    };
    let g = opts.threshold;
    let (mut lo, mut hi) = (f_start, f_start);
    let first = gim(f_start, &reference)?;
    let (mut g_lo, mut g_hi) = (first, first);
    let mut found = true;
    if first >= g {
        // Step up until GIM < g.
        let mut steps = 0;
        loop {
            hi = lo * opts.growth;
            if hi > opts.f_max || steps == opts.max_steps {
                found = false;
                break;
            }
            g_hi = gim(hi, &reference)?;
            steps += 1;
            if g_hi < g {
                break;
            }
            lo = hi;
            g_lo = g_hi;
        }
    } else {
        // Step down until GIM ≥ g; F = 0 has GIM = 1 ≥ g.
        let mut steps = 0;
        loop {
            if steps == opts.max_steps {
                lo = 0.0;
                g_lo = 1.0;
                break;
            }
            lo = hi / opts.growth;
            g_lo = gim(lo, &reference)?;
            steps += 1;
            if g_lo >= g {
                break;
            }
            hi = lo;
            g_hi = g_lo;
        }
    }
    let basins = |ev: &Vec<(f64, f64)>| 1 + ev.len();
    if !found {
        let n = basins(&evaluated);
        return Ok(IntegrityThreshold {
            omega,
            f_melnikov: f_start,
            f: None,
            ak: None,
            bracket: None,
            gim_bracket: None,
            reference_area: reference.safe_area,
            evaluated,
            basins: n,
        });
    }
    for _ in 0..opts.bisections {
        let mid = 0.5 * (lo + hi);
        let gm = gim(mid, &reference)?;
        if gm >= g {
            lo = mid;
            g_lo = gm;
        } else {
            hi = mid;
            g_hi = gm;
        }
    }
    let f = interpolate(lo, hi, g_lo, g_hi, g);
    let n = basins(&evaluated);
    Ok(IntegrityThreshold {
        omega,
        f_melnikov: f_start,
        f: Some(f),
        ak: Some(wave_slope(f, omega, phi_v)),
        bracket: Some((lo, hi)),
        gim_bracket: Some((g_lo, g_hi)),
        reference_area: reference.safe_area,
        evaluated,
        basins: n,
    })
}

/// F where the line through (F_lo, GIM_lo), (F_hi, GIM_hi) crosses g.
pub fn interpolate(lo: f64, hi: f64, g_lo: f64, g_hi: f64, g: f64) -> f64 {
    if g_lo > g_hi {
        lo + (hi - lo) * (g_lo - g) / (g_lo - g_hi)
    } else {
        hi
    }
}

/// [`integrity_threshold_from`] started at the Melnikov threshold F_M(Ω)
/// of `model` (φ_v in radians for Ak).
pub fn integrity_threshold(
    model: &Model,
    omega: f64,
    phi_v: f64,
    opts: &IntegrityOptions,
) -> Result<IntegrityThreshold> {
    let f_m = Melnikov::new(model)?.threshold(omega)?;
    integrity_threshold_from(model, omega, f_m, phi_v, opts)
}

/// The integrity criterion of a design: the threshold at each Ω and the
/// minimum Ak_I over them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IntegrityCriterion {
    /// The threshold at each Ω evaluated.
    pub thresholds: Vec<IntegrityThreshold>,
    /// min Ak_I over them (None: no Ω found a cliff below f_max).
    pub ak_min: Option<f64>,
    /// Ω there.
    pub omega: Option<f64>,
    /// F_I there.
    pub f: Option<f64>,
}

/// The integrity criterion of `model` (the design's) over `omegas`, each
/// search started at the Melnikov threshold there.
pub fn integrity_criterion(
    model: &Model,
    omegas: &[f64],
    phi_v: f64,
    opts: &IntegrityOptions,
) -> Result<IntegrityCriterion> {
    let mel = Melnikov::new(model)?;
    let thresholds = omegas
        .iter()
        .map(|&w| integrity_threshold_from(model, w, mel.threshold(w)?, phi_v, opts))
        .collect::<Result<Vec<_>>>()?;
    let best = thresholds
        .iter()
        .filter_map(|t| t.ak.map(|a| (a, t)))
        .min_by(|a, b| a.0.total_cmp(&b.0));
    Ok(IntegrityCriterion {
        ak_min: best.map(|b| b.0),
        omega: best.map(|b| b.1.omega),
        f: best.and_then(|b| b.1.f),
        thresholds,
    })
}

/// The Ω at which `opts` evaluates the criterion for a design whose
/// Melnikov minimum lies at `melnikov_omega`, on the design's grid
/// `grid_omegas`.
pub fn criterion_omegas(
    opts: &IntegrityOptions,
    melnikov_omega: f64,
    grid_omegas: &[f64],
) -> Vec<f64> {
    match &opts.omegas {
        IntegrityOmegas::MelnikovMin => vec![melnikov_omega],
        IntegrityOmegas::Grid => grid_omegas.to_vec(),
        IntegrityOmegas::List(ws) => ws.clone(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thresholds_outside_zero_one_are_refused() {
        for g in [0.0, -0.1, 1.0 + 1e-12, 2.0, f64::NAN, f64::INFINITY] {
            let o = IntegrityOptions {
                threshold: g,
                ..IntegrityOptions::default()
            };
            let e = o.check().unwrap_err().to_string();
            assert!(e.contains("(0, 1]"), "{g}: {e}");
        }
        for g in [1.0, 0.9, 1e-9] {
            let o = IntegrityOptions {
                threshold: g,
                ..IntegrityOptions::default()
            };
            assert!(o.check().is_ok(), "{g}");
        }
    }

    #[test]
    fn interpolation_crosses_the_threshold() {
        let f = interpolate(0.2, 0.3, 0.95, 0.85, 0.9);
        assert!((f - 0.25).abs() < 1e-15);
        assert_eq!(interpolate(0.2, 0.3, 0.9, 0.9, 0.9), 0.3);
    }
}
