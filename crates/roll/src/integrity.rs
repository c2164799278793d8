//! Integrity measures of the safe basin and their sweeps: integrity curves
//! against F at fixed Ω (Thompson's "Dover cliff") and integrity maps over
//! (Ω, F).
//!
//! Definitions (all on the same grid, cycles, steps and capsize bounds):
//! - The reference ("unforced safe area") A0(Ω) is the safe area of the same
//!   model with F = 0 (same damping, restoring and bias), computed by the same
//!   integrator over the same N cycles of period T = 2π/Ω. Because the horizon
//!   N·T and the step T/n depend on Ω, A0 is computed per Ω. Then GIM(F = 0)
//!   is exactly 1. Undamped, A0 is the energy region of the well (tested);
//!   damped it is larger, since trajectories above the saddle energy heading
//!   inward are captured.
//! - GIM = A(F)/A0: the safe area over the unforced safe area. It may
//!   exceed 1 at small F, and that is not a normalisation error: the basin
//!   is the Poincaré section at the forcing phase ψ0, whose boundary (the
//!   stable manifold of the hilltop orbit) forcing moves by O(F), outward
//!   or inward depending on the phase, so A(F) = A0 + F·A1(ψ0) + O(F²) with
//!   A1(ψ0 + π) = −A1(ψ0) (ψ0 → ψ0 + π is F → −F). On the escape equation
//!   at ζ = 0.05, Ω = 0.85, GIM is 1.020 at F = 0.01 with ψ0 = 0 and 0.981
//!   with ψ0 = π, their mean 1.0005 (`crates/roll/tests/roll/integrity_gim.rs`). Erosion
//!   (the fall of the "Dover cliff") is what drives GIM far below 1.
//! - LIM = the radius of the largest disk centred on the main attractor's
//!   Poincaré point that holds no capsized cell ([`Basin::lim`]), in the
//!   units of the (x, ẋ) plane; `lim_normalized` = LIM/LIM0 with LIM0 the
//!   radius about the equilibrium (x_e, 0) in the unforced basin.
//!
//! Sweeps stream: each result is handed to a callback as soon as it is
//! finished and no basin is kept, so memory stays that of one grid.

use crate::basin::{Basin, BasinOptions, Monitor, compute_basin};
use crate::error::{Result, RollError};
use crate::model::Model;
use serde::{Deserialize, Serialize};

/// The unforced reference of one Ω.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Reference {
    /// The frequency ratio Ω.
    pub omega: f64,
    /// The unforced safe area A0.
    pub safe_area: f64,
    /// The unforced safe fraction of the window.
    pub safe_fraction: f64,
    /// LIM0: the safe radius about the equilibrium in the unforced basin.
    pub lim: f64,
}

/// The integrity of one basin.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct IntegrityPoint {
    /// Index of Ω in the sweep's list.
    pub i_omega: usize,
    /// Index of F in the sweep's list.
    pub i_f: usize,
    /// The frequency ratio Ω.
    pub omega: f64,
    /// The forcing amplitude F.
    pub f: f64,
    /// The safe fraction of the window.
    pub safe_fraction: f64,
    /// GIM = A/A0.
    pub gim: f64,
    /// LIM (radius in the (x, ẋ) plane; 0 without an attractor).
    pub lim: f64,
    /// LIM/LIM0.
    pub lim_normalized: f64,
    /// The main attractor's Poincaré point (x, ẋ), if it does not capsize.
    pub attractor: Option<[f64; 2]>,
    /// Cells (safe, capsized to x > 0, capsized to x < 0).
    pub counts: [usize; 3],
}

/// One basin's integrity as a row of the integrity sweep's table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct IntegrityRow {
    /// Ω.
    pub omega: f64,
    /// F.
    #[serde(rename = "F")]
    pub f: f64,
    /// The safe fraction of the window.
    pub safe_fraction: f64,
    /// GIM = A/A0.
    pub gim: f64,
    /// LIM.
    pub lim: f64,
    /// LIM/LIM0.
    pub lim_normalized: f64,
    /// The main attractor's x, if it does not capsize.
    pub attractor_x: Option<f64>,
    /// The main attractor's ẋ, if it does not capsize.
    pub attractor_xdot: Option<f64>,
}

impl IntegrityPoint {
    /// The point as a row of the sweep's table.
    pub fn row(&self) -> IntegrityRow {
        IntegrityRow {
            omega: self.omega,
            f: self.f,
            safe_fraction: self.safe_fraction,
            gim: self.gim,
            lim: self.lim,
            lim_normalized: self.lim_normalized,
            attractor_x: self.attractor.map(|a| a[0]),
            attractor_xdot: self.attractor.map(|a| a[1]),
        }
    }
}

/// The unforced reference of `model` at its Ω.
pub fn unforced_reference(
    model: &Model,
    opts: &BasinOptions,
    monitor: Monitor<'_>,
) -> Result<(Reference, Basin)> {
    let m0 = model.with_forcing_amplitude(0.0);
    let b = compute_basin(&m0, opts, monitor)?;
    let well = crate::basin::Well::of(&m0)?;
    let lim = b.safe_radius_around([well.x_e, 0.0]);
    let r = Reference {
        omega: model.forcing.omega,
        safe_area: b.safe_area(),
        safe_fraction: b.safe_fraction(),
        lim,
    };
    if r.safe_area == 0.0 || r.lim == 0.0 {
        return Err(RollError::InvalidParameter {
            name: "window",
            reason: "the unforced safe basin is empty around the equilibrium in this window; \
                     widen or move the window"
                .into(),
        });
    }
    Ok((r, b))
}

/// GIM, LIM and the rest for `basin` against `reference`.
pub fn measure(basin: &Basin, reference: &Reference, omega: f64, f: f64) -> IntegrityPoint {
    let lim = basin.lim();
    IntegrityPoint {
        i_omega: 0,
        i_f: 0,
        omega,
        f,
        safe_fraction: basin.safe_fraction(),
        gim: basin.safe_area() / reference.safe_area,
        lim,
        lim_normalized: lim / reference.lim,
        attractor: basin.attractor,
        counts: basin.counts(),
    }
}

/// The number of basins a sweep still has to compute (references included),
/// given which (i_omega, i_f) are `done`: for a progress total.
pub fn pending_basins(
    omegas: &[f64],
    forcings: &[f64],
    done: &dyn Fn(usize, usize) -> bool,
) -> usize {
    omegas
        .iter()
        .enumerate()
        .map(|(io, _)| {
            let pending = (0..forcings.len()).filter(|&i| !done(io, i)).count();
            let nonzero = (0..forcings.len())
                .filter(|&i| !done(io, i) && forcings[i] != 0.0)
                .count();
            if pending == 0 { 0 } else { 1 + nonzero }
        })
        .sum()
}

/// The configuration a sweep's results file is keyed by (its header line,
/// see [`crate::sweep_store`]): the CLI and the Python bindings write the
/// same header, so a sweep started by one is resumed by the other.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct SweepConfig<'a> {
    /// `"integrity"` (a curve: one Ω) or `"integrity-map"`.
    pub kind: &'static str,
    /// The model (its own F and Ω are replaced per point).
    pub model: &'a Model,
    /// Grid, cycles, integrator and bounds.
    pub options: &'a BasinOptions,
    /// The Ω values of the sweep.
    pub omegas: &'a [f64],
    /// The F values of the sweep.
    pub forcings: &'a [f64],
}

impl SweepConfig<'_> {
    /// The store kind of a curve (`map = false`) or a map.
    pub fn kind_of(map: bool) -> &'static str {
        if map { "integrity-map" } else { "integrity" }
    }

    /// Checks the options and the lists: F finite, Ω positive, neither empty.
    pub fn validate(&self) -> Result<()> {
        self.options.validate()?;
        if self.omegas.is_empty() || self.forcings.is_empty() {
            return Err(RollError::InvalidParameter {
                name: "omegas/forcings",
                reason: "empty list of Omega or F values".into(),
            });
        }
        for &f in self.forcings {
            crate::error::finite("forcing F", f)?;
        }
        for &w in self.omegas {
            crate::error::positive("frequency Omega", w)?;
        }
        Ok(())
    }
}

/// The unforced reference of Ω = `omegas[i_omega]` and the points of the
/// forcings `i_fs` that are exactly 0 (which reuse the reference basin).
/// One unit of a sweep; its results are those of [`integrity_sweep`].
pub fn reference_task(
    config: &SweepConfig<'_>,
    i_omega: usize,
    i_fs: &[usize],
    monitor: Monitor<'_>,
) -> Result<(Reference, Vec<IntegrityPoint>)> {
    let omega = sweep_value(config.omegas, i_omega, "i_omega")?;
    let mw = config.model.with_omega(omega);
    let (reference, ref_basin) = unforced_reference(&mw, config.options, monitor)?;
    let mut points = Vec::new();
    for &i_f in i_fs {
        let f = sweep_value(config.forcings, i_f, "i_f")?;
        if f == 0.0 {
            let mut p = measure(&ref_basin, &reference, omega, f);
            p.i_omega = i_omega;
            p.i_f = i_f;
            points.push(p);
        }
    }
    Ok((reference, points))
}

/// The points (i_omega, i_f) of the forcings `i_fs` that are not 0, against
/// the `reference` of their Ω (from [`reference_task`]), each handed to
/// `on_point` as soon as it is computed. One unit of a sweep.
pub fn points_task(
    config: &SweepConfig<'_>,
    i_omega: usize,
    i_fs: &[usize],
    reference: &Reference,
    monitor: Monitor<'_>,
    on_point: &mut dyn FnMut(IntegrityPoint) -> Result<()>,
) -> Result<()> {
    let omega = sweep_value(config.omegas, i_omega, "i_omega")?;
    if reference.omega.to_bits() != omega.to_bits() {
        return Err(RollError::InvalidParameter {
            name: "reference",
            reason: format!(
                "it is the reference of Omega = {}, not of {omega}",
                reference.omega
            ),
        });
    }
    let mw = config.model.with_omega(omega);
    for &i_f in i_fs {
        let f = sweep_value(config.forcings, i_f, "i_f")?;
        if f == 0.0 {
            continue;
        }
        monitor.check()?;
        let b = compute_basin(&mw.with_forcing_amplitude(f), config.options, monitor)?;
        let mut p = measure(&b, reference, omega, f);
        p.i_omega = i_omega;
        p.i_f = i_f;
        on_point(p)?;
    }
    Ok(())
}

fn sweep_value(values: &[f64], i: usize, name: &'static str) -> Result<f64> {
    values
        .get(i)
        .copied()
        .ok_or_else(|| RollError::InvalidParameter {
            name,
            reason: format!("index {i} is out of range (0..{})", values.len()),
        })
}

/// Sweeps the integrity over `omegas` × `forcings` (F varies fastest),
/// skipping the pairs for which `done(i_omega, i_f)`, and hands every new
/// result to `on_point` as soon as it is computed. An F of exactly 0 reuses
/// the reference basin. A curve is a sweep with one Ω. Built of
/// [`reference_task`] and [`points_task`], the units a distributed run
/// computes apart.
pub fn integrity_sweep(
    model: &Model,
    omegas: &[f64],
    forcings: &[f64],
    opts: &BasinOptions,
    monitor: Monitor<'_>,
    done: &dyn Fn(usize, usize) -> bool,
    on_point: &mut dyn FnMut(IntegrityPoint) -> Result<()>,
) -> Result<()> {
    let config = SweepConfig {
        // The kind names a store only; the units do not read it.
        kind: SweepConfig::kind_of(true),
        model,
        options: opts,
        omegas,
        forcings,
    };
    for &f in forcings {
        crate::error::finite("forcing F", f)?;
    }
    for &w in omegas {
        crate::error::positive("frequency Omega", w)?;
    }
    for io in 0..omegas.len() {
        let pending: Vec<usize> = (0..forcings.len()).filter(|&i| !done(io, i)).collect();
        if pending.is_empty() {
            continue;
        }
        let (reference, zeros) = reference_task(&config, io, &pending, monitor)?;
        let mut zeros = zeros.into_iter().peekable();
        // In F order: the F = 0 points slot in where they fall.
        for &i_f in &pending {
            if forcings[i_f] == 0.0 {
                if let Some(p) = zeros.next() {
                    on_point(p)?;
                }
                continue;
            }
            points_task(&config, io, &[i_f], &reference, monitor, on_point)?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The units, in any grouping and order, give the sweep's points bit for
    /// bit; a reference of another Ω and indices out of range are refused.
    #[test]
    fn units_in_any_grouping_give_the_sweep() {
        let model = Model::escape(0.05, 0.06, 0.85).unwrap();
        let mut opts =
            BasinOptions::new(crate::basin::Window::new((-1.0, 1.2), (-1.0, 1.0), 17, 15).unwrap());
        opts.cycles = 6;
        opts.attractor_cycles = 40;
        let (omegas, forcings) = ([0.8, 0.95], [0.0, 0.03, 0.06, 0.09]);
        let mut whole = Vec::new();
        integrity_sweep(
            &model,
            &omegas,
            &forcings,
            &opts,
            Monitor::none(),
            &|_, _| false,
            &mut |p| {
                whole.push(p);
                Ok(())
            },
        )
        .unwrap();
        assert_eq!(whole.len(), 8);
        let config = SweepConfig {
            kind: SweepConfig::kind_of(true),
            model: &model,
            options: &opts,
            omegas: &omegas,
            forcings: &forcings,
        };
        config.validate().unwrap();
        let mut parts = Vec::new();
        // Ω backwards, the points one by one, F backwards.
        for io in [1, 0] {
            let (r, zeros) = reference_task(&config, io, &[3, 2, 1, 0], Monitor::none()).unwrap();
            assert_eq!(zeros.len(), 1);
            parts.extend(zeros);
            for i in [3, 1, 2] {
                points_task(&config, io, &[i], &r, Monitor::none(), &mut |p| {
                    parts.push(p);
                    Ok(())
                })
                .unwrap();
            }
        }
        parts.sort_by_key(|p| (p.i_omega, p.i_f));
        let bits = |v: &[IntegrityPoint]| serde_json::to_string(v).unwrap();
        assert_eq!(bits(&parts), bits(&whole));
        let (r0, _) = reference_task(&config, 0, &[], Monitor::none()).unwrap();
        let mut sink = |_| Ok(());
        assert!(points_task(&config, 1, &[1], &r0, Monitor::none(), &mut sink).is_err());
        assert!(reference_task(&config, 2, &[0], Monitor::none()).is_err());
        assert!(points_task(&config, 0, &[4], &r0, Monitor::none(), &mut sink).is_err());
        let empty = SweepConfig {
            omegas: &[],
            ..config
        };
        assert!(empty.validate().is_err());
    }

    #[test]
    fn pending_counts_references() {
        let f = [0.0, 0.05, 0.1];
        assert_eq!(pending_basins(&[0.8, 0.9], &f, &|_, _| false), 2 * 3);
        assert_eq!(pending_basins(&[0.8, 0.9], &f, &|io, _| io == 0), 3);
        assert_eq!(pending_basins(&[0.8], &f, &|_, i| i == 1), 2);
    }
}
