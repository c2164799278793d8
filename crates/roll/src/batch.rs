//! The batched lock-step integrator: many trajectories of one [`Model`]
//! advanced together in structure-of-arrays lanes by a fixed-step classical
//! Runge–Kutta 4 scheme.
//!
//! - The step is h = T/n with T = 2π/Ω the forcing period and n the steps per
//!   cycle, so the RK4 stage times τ_k, τ_k + h/2 and τ_k + h fall on the 2n
//!   half-step phases ψ0 + jπ/n, j = 0..2n, of every cycle. The forcing
//!   B + F cos(ψ0 + jπ/n) is tabulated once per run ([`StageForcing`]); the hot
//!   loop calls no cos/sin.
//! - The state lives in `[f64; L]` arrays (x and ẋ per lane); every operation
//!   is a plain loop over the lanes that LLVM turns into SIMD. On x86-64 the
//!   kernel is compiled a second time with AVX-512 (or AVX2) and picked at run
//!   time. Rust never fuses a·b + c into an FMA on its own, so both builds
//!   give bitwise identical results.
//! - After every step each lane is tested against the capsize bounds
//!   x_cap− < x < x_cap+. A lane that leaves them (or becomes non-finite) is
//!   retired at once and, at the next cycle boundary, refilled with the next
//!   pending trajectory, so the lanes stay busy until the work runs out.
//! - A trajectory's arithmetic does not depend on its lane, on its
//!   neighbours or on the thread, so results are reproducible bit for bit.
//! - A time-varying restoring R(x, θ) with θ = Ωτ + θ0 (parametric
//!   excitation at the forcing frequency, [`BatchIntegrator::with_stages`])
//!   is tabulated the same way: one restoring term per half-step phase
//!   θ0 + jπ/n, each evaluated as a fixed one would be.

use crate::error::{Result, RollError};
#[cfg(target_arch = "x86_64")]
use crate::model::EvenTable;
use crate::model::{Damping, Model, Restoring, TabulatedGz};
use std::f64::consts::PI;

/// The default lane count of the basin kernels: several SIMD registers in
/// flight per operation hide the latency of the dependent RK4 chain.
pub const LANES: usize = 16;

/// How a trajectory ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[repr(u8)]
pub enum Class {
    /// Still within the capsize bounds after all the cycles.
    Safe = 0,
    /// Crossed x_cap+ (capsized to the positive side, x > 0).
    CapsizedPositive = 1,
    /// Crossed x_cap− (capsized to the negative side, x < 0).
    CapsizedNegative = 2,
}

impl Class {
    /// The class from its `u8` code (0 safe, 1 positive, 2 negative).
    pub fn from_code(code: u8) -> Option<Self> {
        match code {
            0 => Some(Self::Safe),
            1 => Some(Self::CapsizedPositive),
            2 => Some(Self::CapsizedNegative),
            _ => None,
        }
    }

    /// Whether the trajectory capsized (to either side).
    pub fn is_capsized(self) -> bool {
        self != Self::Safe
    }
}

/// The end of one trajectory of a batch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrajectoryEnd {
    /// Safe or capsized to which side.
    pub class: Class,
    /// The forcing cycle (1-based) during which it capsized; 0 when safe.
    pub cycle: u32,
    /// The state (x, ẋ) at the end: after the last cycle when safe, just past
    /// the bound when capsized.
    pub end: [f64; 2],
}

/// The forcing plus bias, B + F cos(ψ0 + jπ/n) for j = 0..=2n: the values at
/// every RK4 stage of a cycle of n fixed steps.
#[derive(Debug, Clone, PartialEq)]
pub struct StageForcing {
    values: Vec<f64>,
    n: usize,
    h: f64,
}

impl StageForcing {
    /// The table for `model` with `n` steps per forcing cycle.
    pub fn new(model: &Model, n: usize) -> Result<Self> {
        if n < 4 {
            return Err(RollError::InvalidParameter {
                name: "steps per cycle",
                reason: format!("must be >= 4, got {n}"),
            });
        }
        let fo = model.forcing;
        let values = (0..=2 * n)
            .map(|j| model.bias + fo.f * (fo.psi0 + j as f64 * PI / n as f64).cos())
            .collect();
        Ok(Self {
            values,
            n,
            h: fo.period() / n as f64,
        })
    }

    /// The fixed step h = T/n.
    pub fn step(&self) -> f64 {
        self.h
    }

    /// The steps per cycle n.
    pub fn steps_per_cycle(&self) -> usize {
        self.n
    }

    /// The tabulated values (length 2n + 1).
    pub fn values(&self) -> &[f64] {
        &self.values
    }
}

/// R(x) evaluated lane by lane.
pub(crate) trait LaneRestoring: Sync {
    fn eval<const L: usize>(&self, x: &[f64; L]) -> [f64; L];
}

/// The restoring term at each half-step phase j of a cycle: the same one
/// at every phase, or one per phase (time-varying restoring).
pub(crate) trait StageSet: Sync {
    type R: LaneRestoring;
    fn at(&self, j: usize) -> &Self::R;
}

/// One restoring at every phase.
struct Same<'a, R>(&'a R);

impl<R: LaneRestoring> StageSet for Same<'_, R> {
    type R = R;
    #[inline(always)]
    fn at(&self, _j: usize) -> &R {
        self.0
    }
}

/// One restoring per phase j = 0..=2n.
struct Each<R>(Vec<R>);

impl<R: LaneRestoring> StageSet for Each<R> {
    type R = R;
    #[inline(always)]
    fn at(&self, j: usize) -> &R {
        &self.0[j]
    }
}

/// A polynomial by Horner's rule, the same fold as [`crate::Polynomial::eval`].
pub(crate) struct PolyLanes<'a>(pub(crate) &'a [f64]);

impl LaneRestoring for PolyLanes<'_> {
    /// Horner's rule from the top coefficient, as [`crate::model::Polynomial::eval`]
    /// (the same bits), straight-line for two to four coefficients.
    #[inline(always)]
    fn eval<const L: usize>(&self, x: &[f64; L]) -> [f64; L] {
        #[inline(always)]
        fn horner<const L: usize, const N: usize>(c: [f64; N], x: &[f64; L]) -> [f64; L] {
            let mut acc = [c[N - 1]; L];
            for k in (0..N - 1).rev() {
                for l in 0..L {
                    acc[l] = acc[l] * x[l] + c[k];
                }
            }
            acc
        }
        match *self.0 {
            [] => [0.0; L],
            [a, b] => horner([a, b], x),
            [a, b, c] => horner([a, b, c], x),
            [a, b, c, d] => horner([a, b, c, d], x),
            [ref rest @ .., top] => {
                let mut acc = [top; L];
                for &c in rest.iter().rev() {
                    for l in 0..L {
                        acc[l] = acc[l] * x[l] + c;
                    }
                }
                acc
            }
        }
    }
}

/// A tabulated GZ curve. An evenly spaced table (every table from a hull)
/// runs eight lanes at a time with AVX-512 gathers, or four with AVX2, where
/// the CPU has them, bit for bit as [`TabulatedGz::eval`]; otherwise one
/// lane at a time.
pub(crate) struct TableLanes<'a> {
    table: &'a TabulatedGz,
    /// The evenly spaced form and the gather width the CPU offers.
    #[cfg(target_arch = "x86_64")]
    simd: Option<(EvenTable<'a>, Gather)>,
}

/// The SIMD gathers available for an evenly spaced table.
#[cfg(target_arch = "x86_64")]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Gather {
    /// 8 lanes (AVX-512F).
    Avx512,
    /// 4 lanes (AVX2).
    Avx2,
}

impl<'a> TableLanes<'a> {
    pub(crate) fn new(table: &'a TabulatedGz) -> Self {
        #[cfg(target_arch = "x86_64")]
        let gather = if std::arch::is_x86_feature_detected!("avx512f") {
            Some(Gather::Avx512)
        } else if std::arch::is_x86_feature_detected!("avx2") {
            Some(Gather::Avx2)
        } else {
            None
        };
        Self {
            table,
            #[cfg(target_arch = "x86_64")]
            simd: table.even().zip(gather),
        }
    }
}

impl LaneRestoring for TableLanes<'_> {
    #[inline(always)]
    fn eval<const L: usize>(&self, x: &[f64; L]) -> [f64; L] {
        #[cfg(target_arch = "x86_64")]
        match self.simd {
            Some((e, Gather::Avx512)) if L.is_multiple_of(8) => {
                let mut out = [0.0; L];
                for (xs, os) in x.chunks_exact(8).zip(out.chunks_exact_mut(8)) {
                    // SAFETY: AVX-512F was detected in `new`; both chunks
                    // hold 8 values.
                    unsafe { even_lanes8(&e, xs, os) };
                }
                return out;
            }
            Some((e, Gather::Avx2)) if L.is_multiple_of(4) => {
                let mut out = [0.0; L];
                for (xs, os) in x.chunks_exact(4).zip(out.chunks_exact_mut(4)) {
                    // SAFETY: AVX2 was detected in `new`; both chunks hold 4
                    // values.
                    unsafe { even_lanes4(&e, xs, os) };
                }
                return out;
            }
            _ => {}
        }
        std::array::from_fn(|l| self.table.eval(x[l]))
    }
}

/// [`even_lanes8`] on 4 lanes with AVX2 gathers.
///
/// # Safety
/// The CPU must have AVX2; `x` and `out` must hold 4 values.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn even_lanes4(e: &EvenTable<'_>, x: &[f64], out: &mut [f64]) {
    use std::arch::x86_64::*;
    debug_assert!(x.len() == 4 && out.len() == 4);
    // SAFETY (whole body): as in `even_lanes8`, with 4 values.
    unsafe {
        let xv = _mm256_loadu_pd(x.as_ptr());
        let x0 = _mm256_set1_pd(e.x0);
        let xn = _mm256_set1_pd(e.xn);
        let d = _mm256_sub_pd(xv, x0);
        let u = _mm256_mul_pd(d, _mm256_set1_pd(e.inv_h));
        let i = _mm256_cvttpd_epi32(u);
        let i = _mm_min_epi32(
            _mm_max_epi32(i, _mm_setzero_si128()),
            _mm_set1_epi32(e.last),
        );
        let t = _mm256_sub_pd(d, _mm256_mul_pd(_mm256_cvtepi32_pd(i), _mm256_set1_pd(e.h)));
        let base = e.coeffs.as_ptr();
        let i4 = _mm_slli_epi32::<2>(i);
        let c0 = _mm256_i32gather_pd::<8>(base, i4);
        let c1 = _mm256_i32gather_pd::<8>(base.add(1), i4);
        let c2 = _mm256_i32gather_pd::<8>(base.add(2), i4);
        let c3 = _mm256_i32gather_pd::<8>(base.add(3), i4);
        let inner = _mm256_add_pd(c2, _mm256_mul_pd(t, c3));
        let mid = _mm256_add_pd(c1, _mm256_mul_pd(t, inner));
        let inside = _mm256_add_pd(c0, _mm256_mul_pd(t, mid));
        let left = _mm256_add_pd(_mm256_set1_pd(e.r0), _mm256_mul_pd(_mm256_set1_pd(e.m0), d));
        let right = _mm256_add_pd(
            _mm256_set1_pd(e.rn),
            _mm256_mul_pd(_mm256_set1_pd(e.mn), _mm256_sub_pd(xv, xn)),
        );
        let below = _mm256_cmp_pd::<_CMP_LE_OQ>(xv, x0);
        let above = _mm256_cmp_pd::<_CMP_GE_OQ>(xv, xn);
        let r = _mm256_blendv_pd(inside, right, above);
        let r = _mm256_blendv_pd(r, left, below);
        _mm256_storeu_pd(out.as_mut_ptr(), r);
    }
}

/// R at 8 lanes of an evenly spaced table, the operations of
/// [`TabulatedGz::eval`] in its order (no fused multiply-adds).
///
/// # Safety
/// The CPU must have AVX-512F; `x` and `out` must hold 8 values.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
#[inline]
unsafe fn even_lanes8(e: &EvenTable<'_>, x: &[f64], out: &mut [f64]) {
    use std::arch::x86_64::*;
    debug_assert!(x.len() == 8 && out.len() == 8);
    // SAFETY (whole body): 8 values are read from x and written to out; the
    // gathered offsets 4i + k, k < 4, with i clamped to [0, n − 2], stay
    // inside the 4(n − 1) coefficients.
    unsafe {
        let xv = _mm512_loadu_pd(x.as_ptr());
        let x0 = _mm512_set1_pd(e.x0);
        let xn = _mm512_set1_pd(e.xn);
        let d = _mm512_sub_pd(xv, x0);
        let u = _mm512_mul_pd(d, _mm512_set1_pd(e.inv_h));
        // Truncation, as `as i32` inside the table; lanes outside it (NaN
        // and overflow give i32::MIN) are clamped, then replaced below.
        let i = _mm512_cvttpd_epi32(u);
        let i = _mm256_min_epi32(
            _mm256_max_epi32(i, _mm256_setzero_si256()),
            _mm256_set1_epi32(e.last),
        );
        let t = _mm512_sub_pd(d, _mm512_mul_pd(_mm512_cvtepi32_pd(i), _mm512_set1_pd(e.h)));
        let base = e.coeffs.as_ptr();
        let i4 = _mm256_slli_epi32::<2>(i);
        let c0 = _mm512_i32gather_pd::<8>(i4, base);
        let c1 = _mm512_i32gather_pd::<8>(i4, base.add(1));
        let c2 = _mm512_i32gather_pd::<8>(i4, base.add(2));
        let c3 = _mm512_i32gather_pd::<8>(i4, base.add(3));
        let inner = _mm512_add_pd(c2, _mm512_mul_pd(t, c3));
        let mid = _mm512_add_pd(c1, _mm512_mul_pd(t, inner));
        let inside = _mm512_add_pd(c0, _mm512_mul_pd(t, mid));
        let left = _mm512_add_pd(_mm512_set1_pd(e.r0), _mm512_mul_pd(_mm512_set1_pd(e.m0), d));
        let right = _mm512_add_pd(
            _mm512_set1_pd(e.rn),
            _mm512_mul_pd(_mm512_set1_pd(e.mn), _mm512_sub_pd(xv, xn)),
        );
        let below = _mm512_cmp_pd_mask::<_CMP_LE_OQ>(xv, x0);
        let above = _mm512_cmp_pd_mask::<_CMP_GE_OQ>(xv, xn);
        let r = _mm512_mask_blend_pd(above, inside, right);
        let r = _mm512_mask_blend_pd(below, r, left);
        _mm512_storeu_pd(out.as_mut_ptr(), r);
    }
}

/// The forcing plus bias B + F at a stage: one value for every lane (a
/// regular wave) or one per lane (irregular seas, [`crate::seas`]).
pub(crate) trait StageValue<const L: usize>: Copy {
    /// The value of lane `l`.
    fn lane(&self, l: usize) -> f64;
}

impl<const L: usize> StageValue<L> for f64 {
    #[inline(always)]
    fn lane(&self, _l: usize) -> f64 {
        *self
    }
}

impl<const L: usize> StageValue<L> for [f64; L] {
    #[inline(always)]
    fn lane(&self, l: usize) -> f64 {
        self[l]
    }
}

/// The acceleration ẍ = (B + F cos) − D(ẋ) − R(x), in the order of
/// [`Model::rhs`].
#[inline(always)]
fn accel<R: LaneRestoring, F: StageValue<L>, const L: usize>(
    r: &R,
    d: &Damping,
    fb: F,
    x: &[f64; L],
    v: &[f64; L],
) -> [f64; L] {
    let rx = r.eval(x);
    let mut a = [0.0; L];
    if d.is_linear() {
        // The zero terms would add exact zeros (v is finite).
        for l in 0..L {
            a[l] = fb.lane(l) - v[l] * d.linear - rx[l];
        }
        return a;
    }
    for l in 0..L {
        let vl = v[l];
        let dv = vl * (d.linear + d.quadratic * vl.abs() + d.cubic * vl * vl);
        a[l] = fb.lane(l) - dv - rx[l];
    }
    a
}

/// One classical RK4 step of the lanes, with the stage forcings f0, f½, f1.
#[inline(always)]
pub(crate) fn rk4_step<R: LaneRestoring, F: StageValue<L>, const L: usize>(
    r: &R,
    d: &Damping,
    h: f64,
    f: [F; 3],
    x: &mut [f64; L],
    v: &mut [f64; L],
) {
    rk4_step_staged([r, r, r], d, h, f, x, v);
}

/// [`rk4_step`] with the restoring terms r0, r½, r1 of the step's start,
/// middle and end (the same arithmetic).
#[inline(always)]
fn rk4_step_staged<R: LaneRestoring, F: StageValue<L>, const L: usize>(
    r: [&R; 3],
    d: &Damping,
    h: f64,
    f: [F; 3],
    x: &mut [f64; L],
    v: &mut [f64; L],
) {
    let hh = 0.5 * h;
    let h6 = h / 6.0;
    let a1 = accel(r[0], d, f[0], x, v);
    let mut xs = [0.0; L];
    let mut vs = [0.0; L];
    for l in 0..L {
        xs[l] = x[l] + hh * v[l];
        vs[l] = v[l] + hh * a1[l];
    }
    let v2 = vs;
    let a2 = accel(r[1], d, f[1], &xs, &vs);
    for l in 0..L {
        xs[l] = x[l] + hh * v2[l];
        vs[l] = v[l] + hh * a2[l];
    }
    let v3 = vs;
    let a3 = accel(r[1], d, f[1], &xs, &vs);
    for l in 0..L {
        xs[l] = x[l] + h * v3[l];
        vs[l] = v[l] + h * a3[l];
    }
    let v4 = vs;
    let a4 = accel(r[2], d, f[2], &xs, &vs);
    for l in 0..L {
        x[l] += h6 * (v[l] + 2.0 * v2[l] + 2.0 * v3[l] + v4[l]);
        v[l] += h6 * (a1[l] + 2.0 * a2[l] + 2.0 * a3[l] + a4[l]);
    }
}

/// Fixed-step batched integration of one model, with capsize bounds.
#[derive(Debug, Clone)]
pub struct BatchIntegrator<'m> {
    model: &'m Model,
    table: StageForcing,
    bounds: (f64, f64),
    rest: [f64; 2],
    /// The restoring at each half-step phase, in place of the model's.
    stages: Option<Vec<Restoring>>,
}

impl<'m> BatchIntegrator<'m> {
    /// An integrator of `model` with `steps_per_cycle` RK4 steps per forcing
    /// cycle, capsize declared when x leaves (x_cap−, x_cap+) = `bounds`.
    /// Retired lanes idle at `rest` (an equilibrium).
    pub fn new(
        model: &'m Model,
        steps_per_cycle: usize,
        bounds: (f64, f64),
        rest: [f64; 2],
    ) -> Result<Self> {
        if bounds.0.is_nan() || bounds.1.is_nan() || bounds.0 >= bounds.1 {
            return Err(RollError::InvalidParameter {
                name: "capsize bounds",
                reason: format!("need x_cap- < x_cap+, got ({}, {})", bounds.0, bounds.1),
            });
        }
        Ok(Self {
            model,
            table: StageForcing::new(model, steps_per_cycle)?,
            bounds,
            rest,
            stages: None,
        })
    }

    /// A time-varying restoring R(x, θ), θ = Ωτ + θ0 at the forcing
    /// frequency Ω: `stages[j]` is R(·, θ0 + jπ/n) for j = 0..=2n (n the
    /// steps per cycle), used at the RK4 stage of that phase in place of
    /// the model's restoring. All of one kind (polynomials or tables).
    pub fn with_stages(mut self, stages: Vec<Restoring>) -> Result<Self> {
        let n = self.table.n;
        if stages.len() != 2 * n + 1 {
            return Err(RollError::InvalidParameter {
                name: "stage restoring",
                reason: format!(
                    "need 2n + 1 = {} restoring terms for n = {n} steps per cycle, got {}",
                    2 * n + 1,
                    stages.len()
                ),
            });
        }
        let poly = stages
            .iter()
            .filter(|r| matches!(r, Restoring::Polynomial(_)))
            .count();
        if poly != 0 && poly != stages.len() {
            return Err(RollError::InvalidParameter {
                name: "stage restoring",
                reason: "mixes polynomials and tables".into(),
            });
        }
        self.stages = Some(stages);
        Ok(self)
    }

    /// The forcing table (and thereby the step).
    pub fn stage_forcing(&self) -> &StageForcing {
        &self.table
    }

    /// The capsize bounds (x_cap−, x_cap+).
    pub fn bounds(&self) -> (f64, f64) {
        self.bounds
    }

    /// Integrates `count` trajectories, the k-th starting at `initial(k)` at
    /// the forcing phase ψ0, for `cycles` forcing cycles in lanes of width
    /// `L`, and hands each result to `sink(k, outcome)` (in completion order).
    pub fn run<const L: usize>(
        &self,
        count: usize,
        cycles: u32,
        initial: impl Fn(usize) -> [f64; 2],
        sink: impl FnMut(usize, TrajectoryEnd),
    ) {
        if let Some(st) = &self.stages {
            let polys: Option<Vec<PolyLanes<'_>>> = st
                .iter()
                .map(|r| match r {
                    Restoring::Polynomial(p) => Some(PolyLanes(&p.coeffs)),
                    Restoring::Tabulated(_) => None,
                })
                .collect();
            if let Some(p) = polys {
                return self.dispatch::<_, L>(&Each(p), count, cycles, &initial, sink);
            }
            let tables: Vec<TableLanes<'_>> = st
                .iter()
                .filter_map(|r| match r {
                    Restoring::Tabulated(t) => Some(TableLanes::new(t)),
                    Restoring::Polynomial(_) => None,
                })
                .collect();
            return self.dispatch::<_, L>(&Each(tables), count, cycles, &initial, sink);
        }
        match &self.model.restoring {
            Restoring::Polynomial(p) => {
                self.dispatch::<_, L>(&Same(&PolyLanes(&p.coeffs)), count, cycles, &initial, sink)
            }
            Restoring::Tabulated(t) => {
                self.dispatch::<_, L>(&Same(&TableLanes::new(t)), count, cycles, &initial, sink)
            }
        }
    }

    fn dispatch<R: StageSet, const L: usize>(
        &self,
        r: &R,
        count: usize,
        cycles: u32,
        initial: &dyn Fn(usize) -> [f64; 2],
        mut sink: impl FnMut(usize, TrajectoryEnd),
    ) {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx512f") {
                // SAFETY: the CPU supports AVX-512F (checked just above).
                unsafe { self.run_avx512::<R, L>(r, count, cycles, initial, &mut sink) };
                return;
            }
            if std::arch::is_x86_feature_detected!("avx2") {
                // SAFETY: the CPU supports AVX2 (checked just above).
                unsafe { self.run_avx2::<R, L>(r, count, cycles, initial, &mut sink) };
                return;
            }
        }
        self.run_lanes::<R, L>(r, count, cycles, initial, &mut sink);
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f")]
    fn run_avx512<R: StageSet, const L: usize>(
        &self,
        r: &R,
        count: usize,
        cycles: u32,
        initial: &dyn Fn(usize) -> [f64; 2],
        sink: &mut dyn FnMut(usize, TrajectoryEnd),
    ) {
        self.run_lanes::<R, L>(r, count, cycles, initial, sink);
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn run_avx2<R: StageSet, const L: usize>(
        &self,
        r: &R,
        count: usize,
        cycles: u32,
        initial: &dyn Fn(usize) -> [f64; 2],
        sink: &mut dyn FnMut(usize, TrajectoryEnd),
    ) {
        self.run_lanes::<R, L>(r, count, cycles, initial, sink);
    }

    /// The lane loop: refill at cycle boundaries, retire on capsize.
    #[inline(always)]
    fn run_lanes<R: StageSet, const L: usize>(
        &self,
        r: &R,
        count: usize,
        cycles: u32,
        initial: &dyn Fn(usize) -> [f64; 2],
        sink: &mut dyn FnMut(usize, TrajectoryEnd),
    ) {
        const IDLE: usize = usize::MAX;
        let d = self.model.damping;
        let h = self.table.h;
        let n = self.table.n;
        let tab = &self.table.values[..];
        let (lo, hi) = self.bounds;
        let mut x = [self.rest[0]; L];
        let mut v = [self.rest[1]; L];
        let mut slot = [IDLE; L];
        let mut cyc = [0u32; L];
        let mut next = 0usize;
        if cycles == 0 {
            for k in 0..count {
                let y = initial(k);
                let class = if y[0] >= hi {
                    Class::CapsizedPositive
                } else if y[0] <= lo {
                    Class::CapsizedNegative
                } else {
                    Class::Safe
                };
                sink(
                    k,
                    TrajectoryEnd {
                        class,
                        cycle: 0,
                        end: y,
                    },
                );
            }
            return;
        }
        loop {
            // Refill idle lanes at the cycle boundary.
            let mut active = 0;
            for l in 0..L {
                if slot[l] == IDLE && next < count {
                    let y = initial(next);
                    x[l] = y[0];
                    v[l] = y[1];
                    slot[l] = next;
                    cyc[l] = 0;
                    next += 1;
                }
                active += usize::from(slot[l] != IDLE);
            }
            if active == 0 {
                return;
            }
            // Lanes that start outside the bounds capsize at once.
            self.retire_escaped(&mut x, &mut v, &mut slot, &cyc, sink);
            for k in 0..n {
                let f = [tab[2 * k], tab[2 * k + 1], tab[2 * k + 2]];
                let rs = [r.at(2 * k), r.at(2 * k + 1), r.at(2 * k + 2)];
                rk4_step_staged(rs, &d, h, f, &mut x, &mut v);
                let mut out = false;
                for &xl in x.iter() {
                    out |= !(xl < hi && xl > lo);
                }
                if out {
                    self.retire_escaped(&mut x, &mut v, &mut slot, &cyc, sink);
                }
            }
            for l in 0..L {
                if slot[l] != IDLE {
                    cyc[l] += 1;
                    if cyc[l] == cycles {
                        let end = [x[l], v[l]];
                        sink(
                            slot[l],
                            TrajectoryEnd {
                                class: Class::Safe,
                                cycle: 0,
                                end,
                            },
                        );
                        slot[l] = IDLE;
                    }
                }
            }
        }
    }

    /// Records and idles every lane outside the bounds (or non-finite).
    #[inline(never)]
    fn retire_escaped<const L: usize>(
        &self,
        x: &mut [f64; L],
        v: &mut [f64; L],
        slot: &mut [usize; L],
        cyc: &[u32; L],
        sink: &mut dyn FnMut(usize, TrajectoryEnd),
    ) {
        let (lo, hi) = self.bounds;
        for l in 0..L {
            if !(x[l] < hi && x[l] > lo) {
                if slot[l] != usize::MAX {
                    // A NaN state counts as capsized to the positive side.
                    let class = if x[l] <= lo {
                        Class::CapsizedNegative
                    } else {
                        Class::CapsizedPositive
                    };
                    sink(
                        slot[l],
                        TrajectoryEnd {
                            class,
                            cycle: cyc[l] + 1,
                            end: [x[l], v[l]],
                        },
                    );
                    slot[l] = usize::MAX;
                }
                x[l] = self.rest[0];
                v[l] = self.rest[1];
            }
        }
    }
}

/// The same fixed-step RK4 for one trajectory through [`Model::rhs`]
/// (forcing evaluated by `cos` at each stage, no table, no lanes): the
/// scalar reference of the batched kernel. Returns the state after `cycles`
/// cycles, or the class and cycle of capsize.
pub fn scalar_fixed_step(
    model: &Model,
    y0: [f64; 2],
    cycles: u32,
    steps_per_cycle: usize,
    bounds: (f64, f64),
) -> TrajectoryEnd {
    let h = model.forcing.period() / steps_per_cycle as f64;
    let mut y = y0;
    let add = |y: [f64; 2], k: [f64; 2], s: f64| [y[0] + s * k[0], y[1] + s * k[1]];
    for c in 0..cycles {
        for k in 0..steps_per_cycle {
            let t = (c as usize * steps_per_cycle + k) as f64 * h;
            let k1 = model.rhs(t, y);
            let k2 = model.rhs(t + 0.5 * h, add(y, k1, 0.5 * h));
            let k3 = model.rhs(t + 0.5 * h, add(y, k2, 0.5 * h));
            let k4 = model.rhs(t + h, add(y, k3, h));
            for i in 0..2 {
                y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
            if !(y[0] < bounds.1 && y[0] > bounds.0) {
                let class = if y[0] <= bounds.0 {
                    Class::CapsizedNegative
                } else {
                    Class::CapsizedPositive
                };
                return TrajectoryEnd {
                    class,
                    cycle: c + 1,
                    end: y,
                };
            }
        }
    }
    TrajectoryEnd {
        class: Class::Safe,
        cycle: 0,
        end: y,
    }
}

pub mod adaptive;

#[cfg(test)]
mod tests;
