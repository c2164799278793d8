//! Adaptive lanes: many trajectories advanced together by Dormand–Prince
//! 5(4) with PI step control, each lane with its own time, step size, error
//! control and forcing phase.
//!
//! - Every lane runs exactly the scalar algorithm of
//!   [`crate::basin::adaptive_outcome`] (the [`crate::Stepper`]'s
//!   `step_toward` to each forcing cycle's end, capsize tested after every
//!   accepted step): the same initial step, the same trial arithmetic, the
//!   same PI controller (shared functions), the same carried forcing phase.
//!   So each lane's trajectory is bitwise the scalar one (tested).
//! - A lane whose trial was rejected simply tries again at the next pass
//!   with its smaller step, and a finished lane is refilled at once with the
//!   next pending trajectory: no lane waits on another for more than one
//!   trial step.
//! - The trial (seven stages of the right-hand side and the error norm) runs
//!   in `[f64; L]` arrays that LLVM vectorises; the per-lane control between
//!   trials is scalar.

use super::{Class, LaneRestoring, PolyLanes, TableLanes, TrajectoryEnd, accel};
use crate::error::{Result, RollError};
use crate::integrate::Tolerances;
use crate::integrate::dopri5::*;
use crate::integrate::small_sin_cos_lanes;
use crate::integrate::stepper::{
    LOG_FACOLD_MIN, PHASE_REFRESH, PHASE_STALE, accepted_step, initial_step, rejected_step,
};
use crate::model::{Model, Restoring};

/// The per-step attempt limit of [`crate::basin::adaptive_outcome`].
const MAX_STEPS: usize = 1_000_000;

/// Adaptive batched integration of one model, with capsize bounds.
#[derive(Debug, Clone)]
pub struct AdaptiveBatch<'m> {
    model: &'m Model,
    bounds: (f64, f64),
    tol: Tolerances,
}

/// One lane's integrator state.
#[derive(Clone, Copy)]
struct Lane {
    job: usize,
    t: f64,
    y: [f64; 2],
    /// f(t, y) (first same as last).
    f: [f64; 2],
    /// The proposed step (0 = choose one).
    h: f64,
    log_facold: f64,
    phase: (f64, f64),
    phase_age: u32,
    /// The forcing cycle being integrated (0-based).
    cycle: u32,
    /// The end of that cycle, the target of the current `step_toward`.
    t_limit: f64,
    /// Whether the next attempt starts a new `step_toward` call.
    new_call: bool,
    last_rejected: bool,
    attempts: usize,
    /// This pass's trial step and whether it lands on `t_limit`.
    h_try: f64,
    last: bool,
}

impl<'m> AdaptiveBatch<'m> {
    /// An integrator of `model` at tolerances `tol`, capsize declared when x
    /// leaves (x_cap−, x_cap+) = `bounds`.
    pub fn new(model: &'m Model, bounds: (f64, f64), tol: Tolerances) -> Result<Self> {
        tol.validate()?;
        if bounds.0.is_nan() || bounds.1.is_nan() || bounds.0 >= bounds.1 {
            return Err(RollError::InvalidParameter {
                name: "capsize bounds",
                reason: format!("need x_cap- < x_cap+, got ({}, {})", bounds.0, bounds.1),
            });
        }
        Ok(Self { model, bounds, tol })
    }

    /// Integrates `count` trajectories, the k-th from `initial(k)` at τ = 0,
    /// for `cycles` forcing cycles in lanes of width `L`, and hands each
    /// result to `sink(k, result)` in completion order: the outcome of
    /// [`crate::basin::adaptive_outcome`], bit for bit, or its error.
    pub fn run<const L: usize>(
        &self,
        count: usize,
        cycles: u32,
        initial: impl Fn(usize) -> [f64; 2],
        mut sink: impl FnMut(usize, Result<TrajectoryEnd>),
    ) {
        match &self.model.restoring {
            Restoring::Polynomial(p) => {
                self.dispatch::<_, L>(&PolyLanes(&p.coeffs), count, cycles, &initial, &mut sink)
            }
            Restoring::Tabulated(t) => {
                self.dispatch::<_, L>(&TableLanes::new(t), count, cycles, &initial, &mut sink)
            }
        }
    }

    fn dispatch<R: LaneRestoring, const L: usize>(
        &self,
        r: &R,
        count: usize,
        cycles: u32,
        initial: &dyn Fn(usize) -> [f64; 2],
        sink: &mut dyn FnMut(usize, Result<TrajectoryEnd>),
    ) {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx512f") {
                // SAFETY: the CPU supports AVX-512F (checked just above).
                unsafe { self.lanes_avx512::<R, L>(r, count, cycles, initial, sink) };
                return;
            }
            if std::arch::is_x86_feature_detected!("avx2") {
                // SAFETY: the CPU supports AVX2 (checked just above).
                unsafe { self.lanes_avx2::<R, L>(r, count, cycles, initial, sink) };
                return;
            }
        }
        self.lanes::<R, L>(r, count, cycles, initial, sink);
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f")]
    fn lanes_avx512<R: LaneRestoring, const L: usize>(
        &self,
        r: &R,
        count: usize,
        cycles: u32,
        initial: &dyn Fn(usize) -> [f64; 2],
        sink: &mut dyn FnMut(usize, Result<TrajectoryEnd>),
    ) {
        self.lanes::<R, L>(r, count, cycles, initial, sink);
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn lanes_avx2<R: LaneRestoring, const L: usize>(
        &self,
        r: &R,
        count: usize,
        cycles: u32,
        initial: &dyn Fn(usize) -> [f64; 2],
        sink: &mut dyn FnMut(usize, Result<TrajectoryEnd>),
    ) {
        self.lanes::<R, L>(r, count, cycles, initial, sink);
    }

    /// Which side a state beyond the bounds capsized to.
    fn side(&self, x: f64) -> Class {
        if x <= self.bounds.0 {
            Class::CapsizedNegative
        } else {
            Class::CapsizedPositive
        }
    }

    fn out(&self, y: [f64; 2]) -> bool {
        !(y[0] < self.bounds.1 && y[0] > self.bounds.0)
    }

    /// Takes the next pending trajectory into a lane, finishing at once
    /// those that start outside the bounds or cannot start.
    fn start(
        &self,
        next: &mut usize,
        count: usize,
        initial: &dyn Fn(usize) -> [f64; 2],
        sink: &mut dyn FnMut(usize, Result<TrajectoryEnd>),
    ) -> Option<Lane> {
        while *next < count {
            let job = *next;
            *next += 1;
            let y = initial(job);
            if self.out(y) {
                sink(
                    job,
                    Ok(TrajectoryEnd {
                        class: self.side(y[0]),
                        cycle: 1,
                        end: y,
                    }),
                );
                continue;
            }
            let f = self.model.rhs(0.0, y);
            if !f.iter().all(|v| v.is_finite()) {
                sink(job, Err(RollError::NonFinite { tau: 0.0 }));
                continue;
            }
            return Some(Lane {
                job,
                t: 0.0,
                y,
                f,
                h: 0.0,
                log_facold: LOG_FACOLD_MIN,
                phase: (1.0, 0.0),
                phase_age: PHASE_STALE,
                cycle: 0,
                t_limit: 0.0,
                new_call: true,
                last_rejected: false,
                attempts: 0,
                h_try: 0.0,
                last: false,
            });
        }
        None
    }

    /// The lane loop.
    #[inline(always)]
    fn lanes<R: LaneRestoring, const L: usize>(
        &self,
        r: &R,
        count: usize,
        cycles: u32,
        initial: &dyn Fn(usize) -> [f64; 2],
        sink: &mut dyn FnMut(usize, Result<TrajectoryEnd>),
    ) {
        if cycles == 0 {
            for k in 0..count {
                let y = initial(k);
                let class = if self.out(y) {
                    self.side(y[0])
                } else {
                    Class::Safe
                };
                let cycle = u32::from(class != Class::Safe);
                sink(
                    k,
                    Ok(TrajectoryEnd {
                        class,
                        cycle,
                        end: y,
                    }),
                );
            }
            return;
        }
        let m = self.model;
        let (om, psi) = (m.forcing.omega, m.forcing.psi0);
        let period = m.forcing.period();
        let d = m.damping;
        let mut next = 0usize;
        let mut lanes: [Option<Lane>; L] = [None; L];
        loop {
            // Fill idle lanes and prepare every lane's attempt.
            let mut active = 0;
            for slot in lanes.iter_mut() {
                loop {
                    if slot.is_none() {
                        *slot = self.start(&mut next, count, initial, sink);
                    }
                    let Some(lane) = slot.as_mut() else { break };
                    match self.prepare(lane, cycles, period, om, psi) {
                        Ok(None) => {
                            active += 1;
                            break;
                        }
                        Ok(Some(outcome)) => sink(lane.job, Ok(outcome)),
                        Err(e) => sink(lane.job, Err(e)),
                    }
                    *slot = None;
                }
            }
            if active == 0 {
                return;
            }
            // The trial step of every lane, in lock step.
            let mut h = [0.0; L];
            let mut x = [0.0; L];
            let mut v = [0.0; L];
            let mut k1 = [[0.0; L]; 2];
            let mut cs = [(1.0, 0.0); L];
            for (l, lane) in lanes.iter().enumerate() {
                if let Some(s) = lane {
                    h[l] = s.h_try;
                    x[l] = s.y[0];
                    v[l] = s.y[1];
                    k1[0][l] = s.f[0];
                    k1[1][l] = s.f[1];
                    cs[l] = s.phase;
                }
            }
            let trial = trial_lanes(
                r,
                &d,
                m.bias,
                m.forcing.f,
                om,
                &h,
                &x,
                &v,
                &k1,
                &cs,
                &self.tol,
            );
            // Accept or reject, lane by lane.
            for (l, slot) in lanes.iter_mut().enumerate() {
                let Some(lane) = slot.as_mut() else { continue };
                if let Some(outcome) = self.conclude(lane, &trial, l, cycles) {
                    sink(lane.job, Ok(outcome));
                    *slot = None;
                }
            }
        }
    }

    /// The start of one step attempt (the head of `Stepper::step_toward` and
    /// its DOPRI5 loop). `Ok(Some)` when the trajectory ends here.
    fn prepare(
        &self,
        s: &mut Lane,
        cycles: u32,
        period: f64,
        om: f64,
        psi: f64,
    ) -> Result<Option<TrajectoryEnd>> {
        loop {
            if s.new_call {
                s.t_limit = f64::from(s.cycle + 1) * period;
                let span = s.t_limit - s.t;
                if span == 0.0 {
                    // The limit is reached without a step.
                    s.cycle += 1;
                    if s.cycle == cycles {
                        return Ok(Some(TrajectoryEnd {
                            class: Class::Safe,
                            cycle: 0,
                            end: s.y,
                        }));
                    }
                    continue;
                }
                let dir = span.signum();
                if s.h == 0.0 || s.h.signum() != dir {
                    s.h = dir
                        * initial_step(self.model, s.t, &s.y, &s.f, &self.tol, f64::INFINITY, dir);
                }
                s.last_rejected = false;
                s.attempts = 0;
                s.new_call = false;
            }
            break;
        }
        s.attempts += 1;
        if s.attempts > MAX_STEPS {
            return Err(RollError::TooManySteps {
                steps: s.attempts - 1,
                tau: s.t,
            });
        }
        let span = s.t_limit - s.t;
        let dir = span.signum();
        let mut h = dir * s.h.abs().min(f64::INFINITY);
        let last = (h * 1.01).abs() >= span.abs();
        if last {
            h = span;
        }
        let min_h = 1e-14 * s.t.abs().max(1.0);
        if h.abs() < min_h {
            // A step-size underflow counts as capsize from the last state.
            return Ok(Some(TrajectoryEnd {
                class: self.side(s.y[0]),
                cycle: s.cycle + 1,
                end: s.y,
            }));
        }
        if s.phase_age >= PHASE_REFRESH {
            let (sn, cs) = (om * s.t + psi).sin_cos();
            s.phase = (cs, sn);
            s.phase_age = 0;
        }
        s.h_try = h;
        s.last = last;
        Ok(None)
    }

    /// The end of one attempt (the tail of the DOPRI5 loop and the capsize
    /// test of `adaptive_outcome`). `Some` when the trajectory ends.
    fn conclude<const L: usize>(
        &self,
        s: &mut Lane,
        tr: &TrialLanes<L>,
        l: usize,
        cycles: u32,
    ) -> Option<TrajectoryEnd> {
        let h = s.h_try;
        let dir = (s.t_limit - s.t).signum();
        let err2 = tr.err2[l];
        if !err2.is_finite() {
            s.h = h * 0.1;
            s.last_rejected = true;
            return None;
        }
        let log_err = 0.5 * log2_coarse(err2);
        if err2 > 1.0 {
            s.h = rejected_step(h, log_err);
            s.last_rejected = true;
            return None;
        }
        let (h_new, log_facold) = accepted_step(h, log_err, s.log_facold, s.last_rejected, dir);
        s.log_facold = log_facold;
        s.phase = tr.end_phase[l];
        s.phase_age = if s.last {
            PHASE_STALE
        } else {
            s.phase_age.saturating_add(1)
        };
        let f_new = [tr.k7[0][l], tr.k7[1][l]];
        if !f_new.iter().all(|v| v.is_finite()) {
            return Some(TrajectoryEnd {
                class: self.side(s.y[0]),
                cycle: s.cycle + 1,
                end: s.y,
            });
        }
        s.t = if s.last { s.t_limit } else { s.t + h };
        s.y = [tr.y_new[0][l], tr.y_new[1][l]];
        s.f = f_new;
        s.h = if s.last {
            dir * h_new.abs().max(s.h.abs().min(f64::INFINITY))
        } else {
            h_new
        };
        s.new_call = true;
        if self.out(s.y) {
            return Some(TrajectoryEnd {
                class: self.side(s.y[0]),
                cycle: s.cycle + 1,
                end: s.y,
            });
        }
        if s.last {
            s.cycle += 1;
            if s.cycle == cycles {
                return Some(TrajectoryEnd {
                    class: Class::Safe,
                    cycle: 0,
                    end: s.y,
                });
            }
        }
        None
    }
}

/// The trial step of every lane.
struct TrialLanes<const L: usize> {
    y_new: [[f64; L]; 2],
    k7: [[f64; L]; 2],
    err2: [f64; L],
    end_phase: [(f64, f64); L],
}

/// One Dormand–Prince trial per lane, in the arithmetic of the scalar
/// `dopri_trial` for [`Model`]'s harmonic right-hand side.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn trial_lanes<R: LaneRestoring, const L: usize>(
    r: &R,
    d: &crate::model::Damping,
    bias: f64,
    f_amp: f64,
    om: f64,
    h: &[f64; L],
    x: &[f64; L],
    v: &[f64; L],
    k1: &[[f64; L]; 2],
    phase: &[(f64, f64); L],
    tol: &Tolerances,
) -> TrialLanes<L> {
    // The forcing phase at each stage, rotated from the lane's own phase.
    let (c0, s0): ([f64; L], [f64; L]) = (phase.map(|p| p.0), phase.map(|p| p.1));
    let rot = |c: f64| -> ([f64; L], [f64; L], [f64; L]) {
        let mut d = [0.0; L];
        for l in 0..L {
            d[l] = om * c * h[l];
        }
        let (sd, cd) = small_sin_cos_lanes(&d);
        let mut fb = [0.0; L];
        let mut cr = [0.0; L];
        let mut sr = [0.0; L];
        for l in 0..L {
            cr[l] = c0[l] * cd[l] - s0[l] * sd[l];
            sr[l] = s0[l] * cd[l] + c0[l] * sd[l];
            fb[l] = bias + f_amp * cr[l];
        }
        (fb, cr, sr)
    };
    let stage = |fb: &[f64; L], xs: &[f64; L], vs: &[f64; L]| -> [[f64; L]; 2] {
        [*vs, accel(r, d, *fb, xs, vs)]
    };
    // y + Σ (h·a_j)·k_j, oldest term first, as the scalar `lin`.
    let lin = |terms: &[(f64, &[[f64; L]; 2])]| -> ([f64; L], [f64; L]) {
        let mut xs = *x;
        let mut vs = *v;
        for &(a, k) in terms {
            for l in 0..L {
                let al = h[l] * a;
                xs[l] += al * k[0][l];
                vs[l] += al * k[1][l];
            }
        }
        (xs, vs)
    };
    let (f2, ..) = rot(C2);
    let (xs, vs) = lin(&[(A21, k1)]);
    let k2 = stage(&f2, &xs, &vs);
    let (f3, ..) = rot(C3);
    let (xs, vs) = lin(&[(A31, k1), (A32, &k2)]);
    let k3 = stage(&f3, &xs, &vs);
    let (f4, ..) = rot(C4);
    let (xs, vs) = lin(&[(A41, k1), (A42, &k2), (A43, &k3)]);
    let k4 = stage(&f4, &xs, &vs);
    let (f5, ..) = rot(C5);
    let (xs, vs) = lin(&[(A51, k1), (A52, &k2), (A53, &k3), (A54, &k4)]);
    let k5 = stage(&f5, &xs, &vs);
    let (f6, c_end, s_end) = rot(1.0);
    let (xs, vs) = lin(&[(A61, k1), (A62, &k2), (A63, &k3), (A64, &k4), (A65, &k5)]);
    let k6 = stage(&f6, &xs, &vs);
    let (xn, vn) = lin(&[(A71, k1), (A73, &k3), (A74, &k4), (A75, &k5), (A76, &k6)]);
    let k7 = stage(&f6, &xn, &vn);
    let y_new = [xn, vn];
    let y = [*x, *v];
    let mut err2 = [0.0; L];
    for (l, e2) in err2.iter_mut().enumerate() {
        let hl = h[l];
        let mut acc = 0.0;
        for i in 0..2 {
            let e = (hl * E1) * k1[i][l]
                + (hl * E3) * k3[i][l]
                + (hl * E4) * k4[i][l]
                + (hl * E5) * k5[i][l]
                + (hl * E6) * k6[i][l]
                + (hl * E7) * k7[i][l];
            let sk = tol.atol + tol.rtol * y[i][l].abs().max(y_new[i][l].abs());
            acc += (e * e) / (sk * sk);
        }
        *e2 = acc / 2.0;
    }
    let mut end_phase = [(0.0, 0.0); L];
    for l in 0..L {
        end_phase[l] = (c_end[l], s_end[l]);
    }
    TrialLanes {
        y_new,
        k7,
        err2,
        end_phase,
    }
}
