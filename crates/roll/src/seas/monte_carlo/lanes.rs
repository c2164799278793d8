//! The lanes: realisations advanced together by RK4, with their running
//! statistics, on the thread pool.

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

/// The per-lane running statistics.
#[derive(Clone)]
pub(super) struct LaneStats {
    pub(super) rec: RealisationRecord,
    pub(super) prev: f64,
    pub(super) running_max: f64,
    pub(super) seen_up: bool,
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

    pub(super) fn new_stats(&self, index: u64, y: [f64; 2]) -> LaneStats {
        LaneStats {
            rec: RealisationRecord {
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
            },
            prev: y[0],
            running_max: f64::NEG_INFINITY,
            seen_up: false,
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

    /// Records the state after step `s` (1-based) of a lane.
    #[inline]
    pub(super) fn sample(&self, st: &mut LaneStats, s: u64, x: f64) {
        if s > self.transient {
            let r = &mut st.rec;
            r.samples += 1;
            r.sum_x += x;
            r.sum_x2 += x * x;
            r.max_abs = r.max_abs.max((x - self.x_e).abs());
            for (c, &a) in r.upcrossings.iter_mut().zip(&self.opts.levels) {
                if st.prev < a && x >= a {
                    *c += 1;
                }
            }
            if st.prev < self.x_e && x >= self.x_e {
                if st.seen_up {
                    let b = self.bin(st.running_max);
                    st.rec.maxima[b] += 1;
                }
                st.seen_up = true;
                st.running_max = x;
            } else {
                st.running_max = st.running_max.max(x);
            }
        }
        st.prev = x;
    }

    /// Runs realisations `range` in lanes of width L, their excitation
    /// from `ph`.
    #[inline(always)]
    pub(super) fn run_lanes<R: LaneRestoring, E: LaneExcitation<L>, const L: usize>(
        &self,
        r: &R,
        mut ph: E,
        range: std::ops::Range<u64>,
    ) -> Result<Vec<RealisationRecord>> {
        let d = self.model.damping;
        let bias = self.model.bias;
        let h = self.h;
        let (lo, hi) = self.bounds;
        let mut x = [self.x_e; L];
        let mut v = [0.0; L];
        let mut f_cur = [0.0; L];
        let mut step = [0u64; L];
        let mut stats: Vec<Option<LaneStats>> = vec![None; L];
        let mut out = Vec::with_capacity((range.end - range.start) as usize);
        let mut next = range.start;
        loop {
            if self.cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                return Ok(out);
            }
            let mut active = 0;
            for l in 0..L {
                if stats[l].is_none() && next < range.end {
                    let real = Realisation::draw(self.spectrum, &self.opts.realisation, next)?;
                    let y = self.start_state(&real);
                    f_cur[l] = ph.load(l, Some(&real))?;
                    x[l] = y[0];
                    v[l] = y[1];
                    step[l] = 0;
                    stats[l] = Some(self.new_stats(next, y));
                    next += 1;
                } else if stats[l].is_some() {
                    f_cur[l] = ph.recompute(l, 2 * step[l]);
                }
                active += usize::from(stats[l].is_some());
            }
            if active == 0 {
                return Ok(out);
            }
            for _ in 0..CHUNK_STEPS {
                let f0 = f_cur;
                let fh = ph.rotate();
                let f1 = ph.rotate();
                let mut s0 = [0.0; L];
                let mut sh = [0.0; L];
                let mut s1 = [0.0; L];
                for l in 0..L {
                    s0[l] = bias + f0[l];
                    sh[l] = bias + fh[l];
                    s1[l] = bias + f1[l];
                }
                rk4_step(r, &d, h, [s0, sh, s1], &mut x, &mut v);
                f_cur = f1;
                for l in 0..L {
                    let Some(st) = stats[l].as_mut() else {
                        continue;
                    };
                    step[l] += 1;
                    let s = step[l];
                    let xl = x[l];
                    let escaped = !(xl < hi && xl > lo);
                    if !escaped {
                        self.sample(st, s, xl);
                    }
                    if escaped || s == self.total {
                        let mut st = stats[l].take().expect("active lane");
                        st.rec.end = [xl, v[l]];
                        st.rec.exposure = s.saturating_sub(self.transient) as f64 * h;
                        if escaped {
                            let side = if xl <= lo {
                                Side::Negative
                            } else {
                                Side::Positive
                            };
                            if s > self.transient {
                                st.rec.capsize = Some(((s - self.transient) as f64 * h, side));
                            } else {
                                st.rec.capsized_in_transient = true;
                            }
                        }
                        out.push(st.rec);
                        ph.load(l, None)?;
                        x[l] = self.x_e;
                        v[l] = 0.0;
                        f_cur[l] = 0.0;
                    }
                }
            }
        }
    }

    pub(super) fn dispatch<R: LaneRestoring, E: LaneExcitation<MC_LANES>>(
        &self,
        r: &R,
        ph: E,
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
    pub(super) fn run_avx512<R: LaneRestoring, E: LaneExcitation<MC_LANES>>(
        &self,
        r: &R,
        ph: E,
        range: std::ops::Range<u64>,
    ) -> Result<Vec<RealisationRecord>> {
        self.run_lanes::<R, E, MC_LANES>(r, ph, range)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    pub(super) fn run_avx2<R: LaneRestoring, E: LaneExcitation<MC_LANES>>(
        &self,
        r: &R,
        ph: E,
        range: std::ops::Range<u64>,
    ) -> Result<Vec<RealisationRecord>> {
        self.run_lanes::<R, E, MC_LANES>(r, ph, range)
    }

    fn with_excitation<R: LaneRestoring>(
        &self,
        r: &R,
        range: std::ops::Range<u64>,
    ) -> Result<Vec<RealisationRecord>> {
        match &self.plan {
            None => {
                let n = self.opts.realisation.components;
                self.dispatch(r, PhasorLanes::<MC_LANES>::new(n, 0.5 * self.h), range)
            }
            Some(p) => self.dispatch(r, RecordLanes::<MC_LANES>::new(p.clone()), range),
        }
    }

    pub(super) fn run(&self, range: std::ops::Range<u64>) -> Result<Vec<RealisationRecord>> {
        match &self.model.restoring {
            Restoring::Polynomial(p) => self.with_excitation(&PolyLanes(&p.coeffs), range),
            Restoring::Tabulated(t) => self.with_excitation(&TableLanes::new(t), range),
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
    /// sorted by index.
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
            .map(|range| {
                if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                    return Ok(Vec::new());
                }
                let len = (range.end - range.start) as usize;
                let out = self.run(range)?;
                let d = done.fetch_add(len, Ordering::Relaxed) + len;
                if let Some(p) = progress {
                    p(d.min(opts.realisations), opts.realisations);
                }
                Ok(out)
            })
            .collect();
        let mut records = Vec::with_capacity(opts.realisations);
        for p in parts {
            records.extend(p?);
        }
        records.sort_by_key(|r| r.index);
        Ok(records)
    }
}
