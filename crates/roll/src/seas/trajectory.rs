//! One realisation's time history on the Monte Carlo lane kernel's
//! arithmetic (bitwise the trajectory its lane follows).

use super::realisation::{PhasorLanes, Realisation};
use super::synthesis::{LaneExcitation, RecordLanes, RecordPlan, Synthesis};
use crate::batch::{LaneRestoring, PolyLanes, TableLanes, rk4_step};
use crate::error::{Result, RollError, finite, positive};
use crate::model::{Model, Restoring};
use serde::{Deserialize, Serialize};

/// Lanes per kernel.
use super::monte_carlo::{CHUNK_STEPS, check_unforced};

/// A time history of one realisation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Trajectory {
    /// τ at each sample (every step, from 0).
    pub tau: Vec<f64>,
    /// x.
    pub x: Vec<f64>,
    /// ẋ.
    pub v: Vec<f64>,
    /// F(τ) as the phasors (or the FFT record) give it.
    pub forcing: Vec<f64>,
}

/// The time history of `model` (own forcing 0) driven by `realisation`
/// from `y0` at τ = 0, `steps` RK4 steps of `h`: the lane kernel's
/// arithmetic on one lane (bitwise the trajectory a Monte Carlo lane
/// follows), stopping early if x leaves `bounds`.
pub fn trajectory(
    model: &Model,
    realisation: &Realisation,
    h: f64,
    steps: usize,
    y0: [f64; 2],
    bounds: (f64, f64),
) -> Result<Trajectory> {
    trajectory_synthesised(model, realisation, Synthesis::Phasors, h, steps, y0, bounds)
}

/// [`trajectory`] with the excitation evaluated by `synthesis`: with
/// [`Synthesis::Fft`] the record is the one a Monte Carlo lane uses for a
/// run of `steps` steps in all (transient + exposure), so the trajectory
/// is bitwise that lane's.
pub fn trajectory_synthesised(
    model: &Model,
    realisation: &Realisation,
    synthesis: Synthesis,
    h: f64,
    steps: usize,
    y0: [f64; 2],
    bounds: (f64, f64),
) -> Result<Trajectory> {
    check_unforced(model)?;
    positive("step h", h)?;
    finite("initial x", y0[0])?;
    finite("initial xdot", y0[1])?;
    if steps > 10_000_000 {
        return Err(RollError::InvalidParameter {
            name: "steps",
            reason: format!("at most 1e7 samples (320 MB), got {steps}"),
        });
    }
    match synthesis {
        Synthesis::Phasors => with_restoring(
            PhasorLanes::<1>::new(realisation.len(), 0.5 * h),
            model,
            realisation,
            h,
            steps,
            y0,
            bounds,
        ),
        Synthesis::Fft => with_restoring(
            RecordLanes::<1>::new(RecordPlan::new(0.5 * h, 2 * steps + 1)?),
            model,
            realisation,
            h,
            steps,
            y0,
            bounds,
        ),
    }
}

fn with_restoring<E: LaneExcitation<1>>(
    ph: E,
    model: &Model,
    realisation: &Realisation,
    h: f64,
    steps: usize,
    y0: [f64; 2],
    bounds: (f64, f64),
) -> Result<Trajectory> {
    match &model.restoring {
        Restoring::Polynomial(p) => trajectory_with(
            &PolyLanes(&p.coeffs),
            ph,
            model,
            realisation,
            h,
            steps,
            y0,
            bounds,
        ),
        Restoring::Tabulated(t) => trajectory_with(
            &TableLanes::new(t),
            ph,
            model,
            realisation,
            h,
            steps,
            y0,
            bounds,
        ),
    }
}

#[allow(clippy::too_many_arguments)]
fn trajectory_with<R: LaneRestoring, E: LaneExcitation<1>>(
    r: &R,
    mut ph: E,
    model: &Model,
    realisation: &Realisation,
    h: f64,
    steps: usize,
    y0: [f64; 2],
    bounds: (f64, f64),
) -> Result<Trajectory> {
    let mut f = ph.load(0, Some(realisation))?;
    let (mut x, mut v) = ([y0[0]], [y0[1]]);
    let mut t = Trajectory {
        tau: vec![0.0],
        x: vec![y0[0]],
        v: vec![y0[1]],
        forcing: vec![f],
    };
    let b = model.bias;
    for s in 0..steps as u64 {
        if s > 0 && s % CHUNK_STEPS == 0 {
            f = ph.recompute(0, 2 * s);
        }
        let fh = ph.rotate()[0];
        let f1 = ph.rotate()[0];
        rk4_step(
            r,
            &model.damping,
            h,
            [[b + f], [b + fh], [b + f1]],
            &mut x,
            &mut v,
        );
        f = f1;
        t.tau.push((s + 1) as f64 * h);
        t.x.push(x[0]);
        t.v.push(v[0]);
        t.forcing.push(f);
        if !(x[0] < bounds.1 && x[0] > bounds.0) {
            break;
        }
    }
    Ok(t)
}
