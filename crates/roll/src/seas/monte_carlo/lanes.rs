//! The lanes: realisations advanced together by RK4, with their running
//! statistics, on the thread pool.
//!
//! The per-step statistics are lane arrays updated under a lane mask (the
//! lanes past their transient), with no branch per lane; what is rare (a
//! capsize, the end of a realisation, an upcrossing of x_e closing a roll
//! cycle) is found by one test over the lanes and handled apart. A chunk
//! runs in segments in which no lane reaches the end of its transient or
//! of its realisation, so the mask only changes at a capsize.

use super::super::forcing::ForcingSpectrum;
use super::super::realisation::{PhasorLanes, Realisation};
use super::super::synthesis::{LaneExcitation, RecordLanes, RecordPlan, Synthesis};
use super::{
    CHUNK_STEPS, MC_LANES, MonteCarloOptions, Progress, RealisationRecord, Side, Start,
    check_unforced,
};
use crate::basin::Well;
use crate::batch::{LaneRestoring, PolyLanes, TableLanes, rk4_step};
use crate::error::Result;
use crate::model::{Model, Restoring};
use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

/// What the lanes need to know.
pub(super) struct Ctx<'a> {
    pub(super) model: &'a Model,
    pub(super) spectrum: &'a ForcingSpectrum,
    pub(super) opts: &'a MonteCarloOptions,
    pub(super) h: f64,
    pub(super) transient: u64,
    pub(super) total: u64,
    pub(super) bounds: (f64, f64),
    pub(super) x_e: f64,
    pub(super) stiffness: f64,
    pub(super) cancel: Option<&'a AtomicBool>,
    /// The FFT plan of the records ([`Synthesis::Fft`]).
    pub(super) plan: Option<RecordPlan>,
}

/// The excitation of one worker's lanes, reused from batch to batch.
enum Source {
    Phasors(PhasorLanes<MC_LANES>),
    Records(RecordLanes<MC_LANES>),
}

/// The running statistics of the lanes, one entry per lane in each array.
struct LaneSums<const L: usize> {
    sum_x: [f64; L],
    sum_x2: [f64; L],
    max_abs: [f64; L],
    running_max: [f64; L],
    prev: [f64; L],
    seen_up: [bool; L],
    /// Upcrossings per level, level-major.
    ups: Vec<[u64; L]>,
}

impl<const L: usize> LaneSums<L> {
    fn new(levels: usize) -> Self {
        Self {
            sum_x: [0.0; L],
            sum_x2: [0.0; L],
            max_abs: [0.0; L],
            running_max: [f64::NEG_INFINITY; L],
            prev: [0.0; L],
            seen_up: [false; L],
            ups: vec![[0; L]; levels],
        }
    }

    /// Lane `l` starts afresh at x.
    fn reset(&mut self, l: usize, x: f64) {
        self.restart(l);
        self.prev[l] = x;
    }

    /// Lane `l`'s statistics start afresh (its last x kept): at the end of
    /// its transient, as they run over every step of the lane.
    fn restart(&mut self, l: usize) {
        self.sum_x[l] = 0.0;
        self.sum_x2[l] = 0.0;
        self.max_abs[l] = 0.0;
        self.running_max[l] = f64::NEG_INFINITY;
        self.seen_up[l] = false;
        for u in &mut self.ups {
            u[l] = 0;
        }
    }
}

/// The state of L lanes.
struct Lanes<const L: usize> {
    x: [f64; L],
    v: [f64; L],
    /// F at the start of the next step.
    f: [f64; L],
    /// Steps taken by each lane's realisation.
    step: [u64; L],
    /// Whether a lane holds a realisation.
    active: [bool; L],
    /// Whether a lane's next step is counted (active and past the
    /// transient): constant over a segment but for capsizes.
    counting: [bool; L],
    sums: LaneSums<L>,
    /// Each active lane's record (its index, and its maxima histogram,
    /// filled as the cycles close).
    recs: Vec<Option<RealisationRecord>>,
}

impl Ctx<'_> {
    pub(super) fn start_state(&self, r: &Realisation) -> [f64; 2] {
        match self.opts.start {
            Start::Rest => [self.x_e, 0.0],
            Start::LinearStationary => {
                let y = r.linear_state(self.model.damping.linear, self.stiffness);
                [self.x_e + y[0], y[1]]
            }
        }
    }

    fn new_record(&self, index: u64, y: [f64; 2]) -> RealisationRecord {
        RealisationRecord {
            index,
            capsize: None,
            capsized_in_transient: false,
            exposure: 0.0,
            samples: 0,
            sum_x: 0.0,
            sum_x2: 0.0,
            upcrossings: vec![0; self.opts.levels.len()],
            maxima: vec![0; self.opts.maxima_bins],
            max_abs: 0.0,
            end: y,
        }
    }

    pub(super) fn bin(&self, x: f64) -> usize {
        let (lo, hi) = self.opts.maxima_range;
        let n = self.opts.maxima_bins;
        let b = ((x - lo) / (hi - lo) * n as f64).floor();
        if b.is_nan() || b < 0.0 {
            0
        } else {
            (b as usize).min(n - 1)
        }
    }

    /// Records the state x after a step of every lane: the sums, the
    /// largest |x − x_e|, the upcrossings (x_prev < a ≤ x) and the roll
    /// maxima (the largest x between successive upcrossings of x_e), the
    /// maxima counted only for the counting lanes. The statistics run over
    /// every step, with no mask: a lane's transient is wiped at its end
    /// ([`LaneSums::restart`], at a segment's start), an idle lane's at
    /// its refill, and a lane that ends within its transient reports none
    /// ([`Ctx::finish`]). x is finite here (a lane past a bound or not
    /// finite has ended).
    // Each lane loop reads and writes several arrays at the same index.
    #[allow(clippy::needless_range_loop)]
    #[inline(always)]
    fn sample<const L: usize>(&self, lanes: &mut Lanes<L>) {
        let x = &lanes.x;
        let s = &mut lanes.sums;
        let x_e = self.x_e;
        for l in 0..L {
            let xl = x[l];
            s.sum_x[l] += xl;
            s.sum_x2[l] += xl * xl;
            s.max_abs[l] = s.max_abs[l].max((xl - x_e).abs());
        }
        for (u, &a) in s.ups.iter_mut().zip(&self.opts.levels) {
            for l in 0..L {
                u[l] += u64::from((s.prev[l] < a) & (x[l] >= a));
            }
        }
        let mut cycle = false;
        for l in 0..L {
            cycle |= (s.prev[l] < x_e) & (x[l] >= x_e);
        }
        if cycle {
            for l in 0..L {
                if s.prev[l] < x_e && x[l] >= x_e {
                    if s.seen_up[l]
                        && lanes.counting[l]
                        && let Some(rec) = lanes.recs[l].as_mut()
                    {
                        rec.maxima[self.bin(s.running_max[l])] += 1;
                    }
                    s.seen_up[l] = true;
                    s.running_max[l] = x[l];
                }
            }
        }
        for l in 0..L {
            s.running_max[l] = s.running_max[l].max(x[l]);
        }
        s.prev = *x;
    }

    /// Ends lane `l` after step `s` of its realisation (escaped: past a
    /// bound at that step, not sampled there), into `out`; the lane idles
    /// at rest with F = 0 until it is refilled.
    fn finish<E: LaneExcitation<L>, const L: usize>(
        &self,
        lanes: &mut Lanes<L>,
        ph: &mut E,
        l: usize,
        s: u64,
        escaped: bool,
        out: &mut Vec<RealisationRecord>,
    ) -> Result<()> {
        let (xl, vl) = (lanes.x[l], lanes.v[l]);
        if let Some(mut rec) = lanes.recs[l].take() {
            // The steps sampled: those after the transient, but the escape.
            let sampled = if escaped { s - 1 } else { s };
            rec.samples = sampled.saturating_sub(self.transient);
            // Within the transient the sums are the transient's: none
            // sampled (the record's own are zero).
            if rec.samples > 0 {
                let sums = &lanes.sums;
                rec.sum_x = sums.sum_x[l];
                rec.sum_x2 = sums.sum_x2[l];
                rec.max_abs = sums.max_abs[l];
                for (c, u) in rec.upcrossings.iter_mut().zip(&sums.ups) {
                    *c = u[l];
                }
            }
            rec.end = [xl, vl];
            rec.exposure = s.saturating_sub(self.transient) as f64 * self.h;
            if escaped {
                let side = if xl <= self.bounds.0 {
                    Side::Negative
                } else {
                    Side::Positive
                };
                if s > self.transient {
                    rec.capsize = Some(((s - self.transient) as f64 * self.h, side));
                } else {
                    rec.capsized_in_transient = true;
                }
            }
            out.push(rec);
        }
        ph.load(l, None)?;
        lanes.active[l] = false;
        lanes.counting[l] = false;
        lanes.x[l] = self.x_e;
        lanes.v[l] = 0.0;
        lanes.f[l] = 0.0;
        Ok(())
    }

    /// Runs realisations `range` in lanes of width L, their excitation
    /// from `ph`.
    #[inline(always)]
    pub(super) fn run_lanes<R: LaneRestoring, E: LaneExcitation<L>, const L: usize>(
        &self,
        r: &R,
        ph: &mut E,
        range: std::ops::Range<u64>,
    ) -> Result<Vec<RealisationRecord>> {
        let d = self.model.damping;
        let bias = self.model.bias;
        let h = self.h;
        let (lo, hi) = self.bounds;
        let mut lanes = Lanes::<L> {
            x: [self.x_e; L],
            v: [0.0; L],
            f: [0.0; L],
            step: [0; L],
            active: [false; L],
            counting: [false; L],
            sums: LaneSums::new(self.opts.levels.len()),
            recs: vec![None; L],
        };
        for l in 0..L {
            ph.load(l, None)?;
        }
        let mut out = Vec::with_capacity((range.end - range.start) as usize);
        let mut next = range.start;
        loop {
            if self.cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                return Ok(out);
            }
            for l in 0..L {
                if !lanes.active[l] && next < range.end {
                    let real = Realisation::draw(self.spectrum, &self.opts.realisation, next)?;
                    let y = self.start_state(&real);
                    lanes.f[l] = ph.load(l, Some(&real))?;
                    lanes.x[l] = y[0];
                    lanes.v[l] = y[1];
                    lanes.step[l] = 0;
                    lanes.active[l] = true;
                    lanes.recs[l] = Some(self.new_record(next, y));
                    lanes.sums.reset(l, y[0]);
                    next += 1;
                } else if lanes.active[l] {
                    lanes.f[l] = ph.recompute(l, 2 * lanes.step[l]);
                }
            }
            if !lanes.active.contains(&true) {
                return Ok(out);
            }
            let mut done = 0;
            while done < CHUNK_STEPS {
                // A segment: no lane ends its transient or its realisation
                // before the segment's last step.
                let mut seg = CHUNK_STEPS - done;
                for l in 0..L {
                    lanes.counting[l] = false;
                    if lanes.active[l] {
                        let s = lanes.step[l];
                        if s < self.transient {
                            seg = seg.min(self.transient - s);
                        }
                        seg = seg.min(self.total - s);
                        lanes.counting[l] = s >= self.transient;
                        if s == self.transient {
                            lanes.sums.restart(l);
                        }
                    }
                }
                for i in 0..seg {
                    let f0 = lanes.f;
                    let (fh, f1) = ph.advance();
                    let mut s0 = [0.0; L];
                    let mut sh = [0.0; L];
                    let mut s1 = [0.0; L];
                    for l in 0..L {
                        s0[l] = bias + f0[l];
                        sh[l] = bias + fh[l];
                        s1[l] = bias + f1[l];
                    }
                    rk4_step(r, &d, h, [s0, sh, s1], &mut lanes.x, &mut lanes.v);
                    lanes.f = f1;
                    let mut escaped = false;
                    for l in 0..L {
                        let xl = lanes.x[l];
                        escaped |= lanes.active[l] & !(xl < hi && xl > lo);
                    }
                    if escaped {
                        for l in 0..L {
                            let xl = lanes.x[l];
                            if lanes.active[l] && !(xl < hi && xl > lo) {
                                let s = lanes.step[l] + i + 1;
                                self.finish(&mut lanes, ph, l, s, true, &mut out)?;
                            }
                        }
                    }
                    self.sample(&mut lanes);
                }
                for l in 0..L {
                    if lanes.active[l] {
                        lanes.step[l] += seg;
                        if lanes.step[l] == self.total {
                            self.finish(&mut lanes, ph, l, self.total, false, &mut out)?;
                        }
                    }
                }
                done += seg;
            }
        }
    }

    fn dispatch<R: LaneRestoring, E: LaneExcitation<MC_LANES>>(
        &self,
        r: &R,
        ph: &mut E,
        range: std::ops::Range<u64>,
    ) -> Result<Vec<RealisationRecord>> {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx512f") {
                // SAFETY: the CPU supports AVX-512F (checked just above).
                return unsafe { self.run_avx512(r, ph, range) };
            }
            if std::arch::is_x86_feature_detected!("avx2") {
                // SAFETY: the CPU supports AVX2 (checked just above).
                return unsafe { self.run_avx2(r, ph, range) };
            }
        }
        self.run_lanes::<R, E, MC_LANES>(r, ph, range)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f")]
    fn run_avx512<R: LaneRestoring, E: LaneExcitation<MC_LANES>>(
        &self,
        r: &R,
        ph: &mut E,
        range: std::ops::Range<u64>,
    ) -> Result<Vec<RealisationRecord>> {
        self.run_lanes::<R, E, MC_LANES>(r, ph, range)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn run_avx2<R: LaneRestoring, E: LaneExcitation<MC_LANES>>(
        &self,
        r: &R,
        ph: &mut E,
        range: std::ops::Range<u64>,
    ) -> Result<Vec<RealisationRecord>> {
        self.run_lanes::<R, E, MC_LANES>(r, ph, range)
    }

    /// A worker's excitation lanes.
    fn source(&self) -> Source {
        match &self.plan {
            None => Source::Phasors(PhasorLanes::new(
                self.opts.realisation.components,
                0.5 * self.h,
            )),
            Some(p) => Source::Records(RecordLanes::new(p.clone())),
        }
    }

    fn with_excitation<R: LaneRestoring>(
        &self,
        r: &R,
        src: &mut Source,
        range: std::ops::Range<u64>,
    ) -> Result<Vec<RealisationRecord>> {
        match src {
            Source::Phasors(p) => self.dispatch(r, p, range),
            Source::Records(p) => self.dispatch(r, p, range),
        }
    }

    fn run(&self, src: &mut Source, range: std::ops::Range<u64>) -> Result<Vec<RealisationRecord>> {
        match &self.model.restoring {
            Restoring::Polynomial(p) => self.with_excitation(&PolyLanes(&p.coeffs), src, range),
            Restoring::Tabulated(t) => self.with_excitation(&TableLanes::new(t), src, range),
        }
    }
}

impl<'a> Ctx<'a> {
    pub(super) fn new(
        model: &'a Model,
        spectrum: &'a ForcingSpectrum,
        opts: &'a MonteCarloOptions,
        cancel: Option<&'a AtomicBool>,
    ) -> Result<Self> {
        check_unforced(model)?;
        let well = Well::of(model)?;
        let bounds = opts.bounds.unwrap_or_else(|| well.capsize_bounds());
        let transient = opts.transient_steps();
        let total = transient + opts.exposure_steps();
        let h = opts.step();
        let plan = match opts.synthesis {
            Synthesis::Phasors => None,
            Synthesis::Fft => {
                let samples = usize::try_from(2 * total + 1).unwrap_or(usize::MAX);
                Some(RecordPlan::new(0.5 * h, samples)?)
            }
        };
        Ok(Ctx {
            model,
            spectrum,
            opts,
            h,
            transient,
            total,
            bounds,
            x_e: well.x_e,
            stiffness: model.restoring.derivative(well.x_e),
            cancel,
            plan,
        })
    }

    /// Every realisation of the options, in batches on the thread pool,
    /// sorted by index; each worker keeps its excitation lanes (and their
    /// record buffers) from batch to batch.
    pub(super) fn records(&self, progress: Option<Progress<'_>>) -> Result<Vec<RealisationRecord>> {
        let opts = self.opts;
        let cancel = self.cancel;
        let n = opts.realisations as u64;
        let b = opts.batch as u64;
        let batches: Vec<std::ops::Range<u64>> = (0..n.div_ceil(b))
            .map(|k| opts.first + k * b..opts.first + ((k + 1) * b).min(n))
            .collect();
        let done = AtomicUsize::new(0);
        let parts: Vec<Result<Vec<RealisationRecord>>> = batches
            .into_par_iter()
            .map_init(
                || self.source(),
                |src, range| {
                    if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                        return Ok(Vec::new());
                    }
                    let len = (range.end - range.start) as usize;
                    let out = self.run(src, range)?;
                    let d = done.fetch_add(len, Ordering::Relaxed) + len;
                    if let Some(p) = progress {
                        p(d.min(opts.realisations), opts.realisations);
                    }
                    Ok(out)
                },
            )
            .collect();
        let mut records = Vec::with_capacity(opts.realisations);
        for p in parts {
            records.extend(p?);
        }
        records.sort_by_key(|r| r.index);
        Ok(records)
    }
}
