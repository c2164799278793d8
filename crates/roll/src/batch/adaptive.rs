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
//! - The state is a structure of arrays `[f64; L]`. A pass is straight
//!   vector code over all L lanes: the step's clipping to the cycle end, the
//!   seven stages, the error norm, and accept or reject by per-lane selects
//!   with the PI update (branch-free coarse log2/exp2). A rejected lane
//!   simply tries again at the next pass with its smaller step: no lane
//!   waits on another for more than one trial.
//! - Scalar work is left to rare lanes, found by one mask test per pass: a
//!   lane to (re)fill with the next pending trajectory (its initial step), a
//!   forcing phase to evaluate afresh by libm (every [`PHASE_REFRESH`]
//!   steps and after each cycle end), a finished trajectory to hand over, a
//!   step-size underflow or the attempt limit.

use super::{Class, LaneRestoring, PolyLanes, TableLanes, TrajectoryEnd, accel};
use crate::error::{Result, RollError};
use crate::integrate::Tolerances;
use crate::integrate::dopri5::*;
use crate::integrate::small_sin_cos_lanes;
use crate::integrate::stepper::{
    LOG_FACOLD_MIN, PHASE_REFRESH, PHASE_STALE, accepted_step, initial_step, rejected_step,
};
use crate::model::{Damping, Model, Restoring};

/// The per-step attempt limit of [`crate::basin::adaptive_outcome`].
const MAX_STEPS: u32 = 1_000_000;

/// The lane width of the adaptive basins: two AVX2 registers (one AVX-512
/// register) per quantity.
pub const ADAPTIVE_LANES: usize = 8;

/// The job of a lane holding no trajectory.
const IDLE: usize = usize::MAX;

/// Adaptive batched integration of one model, with capsize bounds.
#[derive(Debug, Clone)]
pub struct AdaptiveBatch<'m> {
    model: &'m Model,
    bounds: (f64, f64),
    tol: Tolerances,
}

/// The lanes' integrator state (structure of arrays). The derivative at
/// (t, x, v) is (v, a) (first same as last).
struct State<const L: usize> {
    job: [usize; L],
    t: [f64; L],
    x: [f64; L],
    v: [f64; L],
    a: [f64; L],
    /// The proposed step (> 0).
    h: [f64; L],
    log_facold: [f64; L],
    /// (cos θ, sin θ) of the forcing phase at t.
    pc: [f64; L],
    ps: [f64; L],
    phase_age: [u32; L],
    /// The forcing cycle being integrated (0-based) and its end.
    cycle: [u32; L],
    t_limit: [f64; L],
    last_rejected: [bool; L],
    /// Attempts in the current `step_toward` call, this one included.
    attempts: [u32; L],
    /// This pass's trial step and whether it lands on `t_limit`.
    h_try: [f64; L],
    last: [bool; L],
}

impl<const L: usize> State<L> {
    fn new() -> Self {
        let mut s = Self {
            job: [IDLE; L],
            t: [0.0; L],
            x: [0.0; L],
            v: [0.0; L],
            a: [0.0; L],
            h: [0.0; L],
            log_facold: [0.0; L],
            pc: [0.0; L],
            ps: [0.0; L],
            phase_age: [0; L],
            cycle: [0; L],
            t_limit: [0.0; L],
            last_rejected: [false; L],
            attempts: [0; L],
            h_try: [0.0; L],
            last: [false; L],
        };
        for l in 0..L {
            s.idle(l);
        }
        s
    }

    /// Empties lane `l`, leaving a harmless state for the vector passes.
    fn idle(&mut self, l: usize) {
        self.job[l] = IDLE;
        (self.t[l], self.t_limit[l], self.h[l]) = (0.0, 1.0, 0.5);
        (self.x[l], self.v[l], self.a[l]) = (0.0, 0.0, 0.0);
        (self.pc[l], self.ps[l], self.phase_age[l]) = (1.0, 0.0, 0);
        (self.attempts[l], self.last_rejected[l]) = (0, false);
        self.log_facold[l] = LOG_FACOLD_MIN;
    }

    fn y(&self, l: usize) -> [f64; 2] {
        [self.x[l], self.v[l]]
    }
}

/// Loop-invariant settings of a run.
struct Setup<'a> {
    initial: &'a dyn Fn(usize) -> [f64; 2],
    count: usize,
    cycles: u32,
    period: f64,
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
        let setup = Setup {
            initial: &initial,
            count,
            cycles,
            period: self.model.forcing.period(),
        };
        match &self.model.restoring {
            Restoring::Polynomial(p) => {
                self.dispatch::<_, L>(&PolyLanes(&p.coeffs), &setup, &mut sink)
            }
            Restoring::Tabulated(t) => {
                self.dispatch::<_, L>(&TableLanes::new(t), &setup, &mut sink)
            }
        }
    }

    fn dispatch<R: LaneRestoring, const L: usize>(
        &self,
        r: &R,
        setup: &Setup<'_>,
        sink: &mut dyn FnMut(usize, Result<TrajectoryEnd>),
    ) {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx512f") {
                // SAFETY: the CPU supports AVX-512F (checked just above).
                unsafe { self.lanes_avx512::<R, L>(r, setup, sink) };
                return;
            }
            if std::arch::is_x86_feature_detected!("avx2") {
                // SAFETY: the CPU supports AVX2 (checked just above).
                unsafe { self.lanes_avx2::<R, L>(r, setup, sink) };
                return;
            }
        }
        self.lanes::<R, L>(r, setup, sink);
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f")]
    fn lanes_avx512<R: LaneRestoring, const L: usize>(
        &self,
        r: &R,
        setup: &Setup<'_>,
        sink: &mut dyn FnMut(usize, Result<TrajectoryEnd>),
    ) {
        self.lanes::<R, L>(r, setup, sink);
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn lanes_avx2<R: LaneRestoring, const L: usize>(
        &self,
        r: &R,
        setup: &Setup<'_>,
        sink: &mut dyn FnMut(usize, Result<TrajectoryEnd>),
    ) {
        self.lanes::<R, L>(r, setup, sink);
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

    /// A capsize at the lane's current state, in its current cycle.
    fn capsized<const L: usize>(&self, s: &State<L>, l: usize) -> TrajectoryEnd {
        TrajectoryEnd {
            class: self.side(s.x[l]),
            cycle: s.cycle[l] + 1,
            end: s.y(l),
        }
    }

    /// Takes the next pending trajectory into lane `l`, finishing at once
    /// those that start outside the bounds or cannot start. The lane's
    /// first attempt is counted. `false` when no trajectory is left.
    fn start<const L: usize>(
        &self,
        s: &mut State<L>,
        l: usize,
        next: &mut usize,
        setup: &Setup<'_>,
        sink: &mut dyn FnMut(usize, Result<TrajectoryEnd>),
    ) -> bool {
        while *next < setup.count {
            let job = *next;
            *next += 1;
            let y = (setup.initial)(job);
            if self.out(y) {
                let end = TrajectoryEnd {
                    class: self.side(y[0]),
                    cycle: 1,
                    end: y,
                };
                sink(job, Ok(end));
                continue;
            }
            let f = self.model.rhs(0.0, y);
            if !f.iter().all(|v| v.is_finite()) {
                sink(job, Err(RollError::NonFinite { tau: 0.0 }));
                continue;
            }
            let h0 = initial_step(self.model, 0.0, &y, &f, &self.tol, f64::INFINITY, 1.0);
            s.job[l] = job;
            (s.t[l], s.x[l], s.v[l], s.a[l], s.h[l]) = (0.0, y[0], y[1], f[1], h0);
            s.log_facold[l] = LOG_FACOLD_MIN;
            (s.pc[l], s.ps[l], s.phase_age[l]) = (1.0, 0.0, PHASE_STALE);
            (s.cycle[l], s.t_limit[l]) = (0, setup.period);
            (s.last_rejected[l], s.attempts[l]) = (false, 1);
            return true;
        }
        false
    }

    /// The scalar start of lane `l`'s attempt, for the lanes the vector pass
    /// flagged (the head of `Stepper::step_toward` and its DOPRI5 loop):
    /// refill, cycle ends reached without a step, the attempt limit, a
    /// step-size underflow, a fresh forcing phase. `Ok(Some)` when the
    /// trajectory ends here; `Ok(None)` with the lane ready (or idle, when
    /// no trajectory is left).
    fn prepare<const L: usize>(
        &self,
        s: &mut State<L>,
        l: usize,
        next: &mut usize,
        setup: &Setup<'_>,
        sink: &mut dyn FnMut(usize, Result<TrajectoryEnd>),
    ) -> Result<Option<TrajectoryEnd>> {
        if s.job[l] == IDLE && !self.start(s, l, next, setup, sink) {
            return Ok(None);
        }
        // A limit reached without a step (t lands on it only by a step
        // flagged `last`, which moves the limit on; so this is a non-last
        // step rounding onto it): the scalar `step_toward` returns at once.
        while {
            let span = s.t_limit[l] - s.t[l];
            span.is_nan() || span <= 0.0
        } {
            s.cycle[l] += 1;
            if s.cycle[l] == setup.cycles {
                return Ok(Some(TrajectoryEnd {
                    class: Class::Safe,
                    cycle: 0,
                    end: s.y(l),
                }));
            }
            s.t_limit[l] = f64::from(s.cycle[l] + 1) * setup.period;
            (s.last_rejected[l], s.attempts[l]) = (false, 1);
        }
        if s.attempts[l] > MAX_STEPS {
            return Err(RollError::TooManySteps {
                steps: (s.attempts[l] - 1) as usize,
                tau: s.t[l],
            });
        }
        let span = s.t_limit[l] - s.t[l];
        let mut h = s.h[l];
        let last = h * 1.01 >= span;
        if last {
            h = span;
        }
        if h < 1e-14 * s.t[l].abs().max(1.0) {
            // A step-size underflow counts as capsize from the last state.
            return Ok(Some(self.capsized(s, l)));
        }
        if s.phase_age[l] >= PHASE_REFRESH {
            let m = &self.model.forcing;
            let (sn, cs) = (m.omega * s.t[l] + m.psi0).sin_cos();
            (s.pc[l], s.ps[l], s.phase_age[l]) = (cs, sn, 0);
        }
        (s.h_try[l], s.last[l]) = (h, last);
        Ok(None)
    }

    /// The lane loop.
    // Each lane loop reads and writes many arrays at the same index.
    #[allow(clippy::needless_range_loop)]
    #[inline(always)]
    fn lanes<R: LaneRestoring, const L: usize>(
        &self,
        r: &R,
        setup: &Setup<'_>,
        sink: &mut dyn FnMut(usize, Result<TrajectoryEnd>),
    ) {
        if setup.cycles == 0 {
            for k in 0..setup.count {
                let y = (setup.initial)(k);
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
        if setup.count == 0 {
            return;
        }
        let m = self.model;
        let forcing = Forcing {
            bias: m.bias,
            f: m.forcing.f,
            omega: m.forcing.omega,
        };
        let (lo, hi) = self.bounds;
        let period = setup.period;
        let mut s = State::<L>::new();
        let mut next = 0usize;
        let mut live = 0usize;
        loop {
            // The step clipped to the cycle end, and the lanes needing scalar
            // work.
            let pending = next < setup.count;
            let mut flagged = [false; L];
            let mut any = false;
            for l in 0..L {
                s.attempts[l] = s.attempts[l].wrapping_add(1);
                let span = s.t_limit[l] - s.t[l];
                let h = s.h[l];
                let last = h * 1.01 >= span;
                let h_try = if last { span } else { h };
                (s.h_try[l], s.last[l]) = (h_try, last);
                let busy = (span.is_nan() || span <= 0.0)
                    | (h_try < 1e-14 * s.t[l].abs().max(1.0))
                    | (s.attempts[l] > MAX_STEPS)
                    | (s.phase_age[l] >= PHASE_REFRESH);
                let f = if s.job[l] == IDLE { pending } else { busy };
                flagged[l] = f;
                any |= f;
            }
            if any {
                for l in 0..L {
                    if !flagged[l] {
                        continue;
                    }
                    live -= usize::from(s.job[l] != IDLE);
                    loop {
                        let outcome = self.prepare(&mut s, l, &mut next, setup, sink);
                        if s.job[l] == IDLE {
                            break;
                        }
                        match outcome {
                            Ok(None) => {
                                live += 1;
                                break;
                            }
                            Ok(Some(end)) => sink(s.job[l], Ok(end)),
                            Err(e) => sink(s.job[l], Err(e)),
                        }
                        s.idle(l);
                    }
                }
                if live == 0 {
                    return;
                }
            }
            let tr = trial_lanes(r, &m.damping, &forcing, &s, &self.tol);
            // Accept or reject, lane by lane by selects: the controller's
            // arithmetic first (straight float code for every lane).
            let mut h_rej = [0.0; L];
            let mut h_acc = [0.0; L];
            let mut log_facold = [0.0; L];
            for l in 0..L {
                let h = s.h_try[l];
                let err2 = tr.err2[l];
                let log_err = 0.5 * log2_coarse(err2);
                h_rej[l] = if err2.is_finite() {
                    rejected_step(h, log_err)
                } else {
                    h * 0.1
                };
                let (ha, lf) = accepted_step(h, log_err, s.log_facold[l], s.last_rejected[l], 1.0);
                h_acc[l] = if s.last[l] { ha.max(s.h[l]) } else { ha };
                log_facold[l] = lf;
            }
            let mut take = [false; L];
            let mut blown = [false; L];
            for l in 0..L {
                let accept = tr.err2[l] <= 1.0;
                let f_ok = tr.v[l].is_finite() & tr.a[l].is_finite();
                // An idle lane keeps its harmless state.
                let busy = s.job[l] != IDLE;
                take[l] = accept & f_ok & busy;
                blown[l] = accept & !f_ok & busy;
                let rej = if busy { h_rej[l] } else { s.h[l] };
                s.h[l] = if take[l] { h_acc[l] } else { rej };
                s.last_rejected[l] = !take[l];
            }
            for l in 0..L {
                let t_new = if s.last[l] {
                    s.t_limit[l]
                } else {
                    s.t[l] + s.h_try[l]
                };
                let tk = take[l];
                s.t[l] = if tk { t_new } else { s.t[l] };
                s.x[l] = if tk { tr.x[l] } else { s.x[l] };
                s.v[l] = if tk { tr.v[l] } else { s.v[l] };
                s.a[l] = if tk { tr.a[l] } else { s.a[l] };
                s.log_facold[l] = if tk { log_facold[l] } else { s.log_facold[l] };
                s.pc[l] = if tk { tr.pc[l] } else { s.pc[l] };
                s.ps[l] = if tk { tr.ps[l] } else { s.ps[l] };
            }
            let mut fate = [Fate::Going; L];
            let mut ended = false;
            for l in 0..L {
                let (tk, last) = (take[l], s.last[l]);
                let age = if last {
                    PHASE_STALE
                } else {
                    s.phase_age[l].saturating_add(1)
                };
                s.phase_age[l] = if tk { age } else { s.phase_age[l] };
                s.attempts[l] = if tk { 0 } else { s.attempts[l] };
                let out = !(s.x[l] < hi && s.x[l] > lo);
                let landed = tk & last & !out;
                let cycle = s.cycle[l] + u32::from(landed);
                s.cycle[l] = cycle;
                s.t_limit[l] = if landed {
                    f64::from(cycle + 1) * period
                } else {
                    s.t_limit[l]
                };
                let capsized = blown[l] | (tk & out);
                let safe = landed & (cycle == setup.cycles);
                fate[l] = if capsized {
                    Fate::Capsized
                } else if safe {
                    Fate::Safe
                } else {
                    Fate::Going
                };
                ended |= capsized | safe;
            }
            if ended {
                for (l, &f) in fate.iter().enumerate() {
                    if s.job[l] == IDLE || f == Fate::Going {
                        continue;
                    }
                    let end = if f == Fate::Safe {
                        TrajectoryEnd {
                            class: Class::Safe,
                            cycle: 0,
                            end: s.y(l),
                        }
                    } else {
                        self.capsized(&s, l)
                    };
                    sink(s.job[l], Ok(end));
                    s.idle(l);
                    live -= 1;
                }
                if live == 0 && next >= setup.count {
                    return;
                }
            }
        }
    }
}

/// How a lane's trajectory stands after a pass.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Fate {
    Going,
    /// Capsized at the lane's state (or from it, when the step blew up).
    Capsized,
    Safe,
}

/// The harmonic excitation B + F cos θ, θ = Ωτ + ψ0.
struct Forcing {
    bias: f64,
    f: f64,
    omega: f64,
}

/// The trial step of every lane: the new state (x, v), its acceleration a
/// (the FSAL stage), the squared error norm and the forcing phase at t + h.
struct TrialLanes<const L: usize> {
    x: [f64; L],
    v: [f64; L],
    a: [f64; L],
    err2: [f64; L],
    pc: [f64; L],
    ps: [f64; L],
}

/// One Dormand–Prince trial per lane, in the arithmetic of the scalar
/// `dopri_trial` for [`Model`]'s harmonic right-hand side.
#[inline(always)]
fn trial_lanes<R: LaneRestoring, const L: usize>(
    r: &R,
    d: &Damping,
    fo: &Forcing,
    s: &State<L>,
    tol: &Tolerances,
) -> TrialLanes<L> {
    let h = &s.h_try;
    let (x, v) = (&s.x, &s.v);
    let k1 = [*v, s.a];
    let (f2, ..) = rotate(fo, C2, h, &s.pc, &s.ps);
    let (xs, vs) = combine(x, v, h, &[(A21, &k1)]);
    let k2 = [vs, accel(r, d, f2, &xs, &vs)];
    let (f3, ..) = rotate(fo, C3, h, &s.pc, &s.ps);
    let (xs, vs) = combine(x, v, h, &[(A31, &k1), (A32, &k2)]);
    let k3 = [vs, accel(r, d, f3, &xs, &vs)];
    let (f4, ..) = rotate(fo, C4, h, &s.pc, &s.ps);
    let (xs, vs) = combine(x, v, h, &[(A41, &k1), (A42, &k2), (A43, &k3)]);
    let k4 = [vs, accel(r, d, f4, &xs, &vs)];
    let (f5, ..) = rotate(fo, C5, h, &s.pc, &s.ps);
    let (xs, vs) = combine(x, v, h, &[(A51, &k1), (A52, &k2), (A53, &k3), (A54, &k4)]);
    let k5 = [vs, accel(r, d, f5, &xs, &vs)];
    let (f6, pc, ps) = rotate(fo, 1.0, h, &s.pc, &s.ps);
    let (xs, vs) = combine(
        x,
        v,
        h,
        &[(A61, &k1), (A62, &k2), (A63, &k3), (A64, &k4), (A65, &k5)],
    );
    let k6 = [vs, accel(r, d, f6, &xs, &vs)];
    let (xn, vn) = combine(
        x,
        v,
        h,
        &[(A71, &k1), (A73, &k3), (A74, &k4), (A75, &k5), (A76, &k6)],
    );
    let k7 = [vn, accel(r, d, f6, &xn, &vn)];
    let y = [x, v];
    let y_new = [&xn, &vn];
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
    TrialLanes {
        x: xn,
        v: vn,
        a: k7[1],
        err2,
        pc,
        ps,
    }
}

/// The forcing B + F cos θ at the stage c of every lane, and (cos θ, sin θ)
/// there: the lane's phase rotated by Ω·c·h.
#[inline(always)]
fn rotate<const L: usize>(
    fo: &Forcing,
    c: f64,
    h: &[f64; L],
    pc: &[f64; L],
    ps: &[f64; L],
) -> ([f64; L], [f64; L], [f64; L]) {
    let mut dd = [0.0; L];
    for l in 0..L {
        dd[l] = fo.omega * c * h[l];
    }
    let (sd, cd) = small_sin_cos_lanes(&dd);
    let mut fb = [0.0; L];
    let mut cr = [0.0; L];
    let mut sr = [0.0; L];
    for l in 0..L {
        cr[l] = pc[l] * cd[l] - ps[l] * sd[l];
        sr[l] = ps[l] * cd[l] + pc[l] * sd[l];
        fb[l] = fo.bias + fo.f * cr[l];
    }
    (fb, cr, sr)
}

/// y + Σ (h·a_j)·k_j per lane, oldest term first, as the scalar `lin`.
#[inline(always)]
fn combine<const L: usize>(
    x: &[f64; L],
    v: &[f64; L],
    h: &[f64; L],
    terms: &[(f64, &[[f64; L]; 2])],
) -> ([f64; L], [f64; L]) {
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
}
