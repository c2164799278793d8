//! Random realisations F(τ) = Σ_j A_j cos(Ω_j τ + ψ_j) of a forcing
//! spectrum, and their evaluation without a trigonometric call per step.
//!
//! - **Frequencies**: the band [Ω_lo, Ω_hi] is cut into N equal bins of
//!   width ΔΩ = (Ω_hi − Ω_lo)/N and Ω_j is drawn uniformly inside bin j.
//! - **Amplitudes**: A_j = √(2·S_F(Ω_j)·ΔΩ) ([`Amplitudes::Deterministic`]),
//!   or A_j = √(2·S_F(Ω_j)·ΔΩ)·√(−ln U_j) ([`Amplitudes::Rayleigh`]:
//!   Rayleigh with the same E(A_j²) = 2·S_F·ΔΩ, which makes each component,
//!   and so F, exactly Gaussian over the ensemble).
//! - **Phases**: ψ_j uniform on [0, 2π).
//! - **Repeat period**: without the jitter the record would repeat exactly
//!   after T_r = 2π/ΔΩ = 2πN/(Ω_hi − Ω_lo); the jittered frequencies are
//!   incommensurate and never repeat exactly, but T_r is the time over which
//!   the record explores its spectral resolution, and the reported repeat
//!   period ([`Realisation::repeat_period`]); a run whose exposure per
//!   realisation exceeds it gains little from the extra length.
//! - **Random numbers**: ChaCha12 (`rand_chacha`), seeded from the user's
//!   seed by `seed_from_u64`, on stream i for realisation i
//!   (`set_stream(i)`), read in the order (jitter U_j, phase V_j[, Rayleigh
//!   W_j]) for j = 0..N; a uniform is the top 53 bits of a u64 over 2⁵³.
//!   Realisation i is thus a function of (seed, i, N, band, spectrum) only:
//!   the same whatever the thread count, the batch size, the machine or how
//!   a run is split or extended.
//! - **Rotating phasors**: z_j = A_j·e^(i(Ω_j τ + ψ_j)) is advanced by
//!   z_j ← z_j·w_j with w_j = e^(iΩ_j h/2) at every half step of the RK4
//!   (whose stages fall on τ, τ + h/2, τ + h), and F = Σ Re z_j; every
//!   [`RECOMPUTE_HALF_STEPS`] half steps z_j is recomputed exactly from
//!   cos/sin at τ_m = m·(h/2). The drift bound: each rotation adds at most
//!   (|ŵ_j − w_j| + the complex product's rounding)·|z_j| ≤ (√2 + √5)·ε·A_j
//!   plus the modulus drift ≤ √2·ε·A_j (Brent, Percival & Zimmermann 2007
//!   for the product), so after m ≤ K rotations |ẑ_j − z_j| ≤ 5·K·ε·A_j, and
//!   |F̂ − F| ≤ 5·K·ε·Σ A_j (≈ 5.7e-13·Σ A_j at K = 512), besides the
//!   rounding a direct cos(Ω_j τ + ψ_j) itself makes at large arguments
//!   (≈ 2ε·|Ω_j τ + ψ_j|·A_j).

use super::forcing::ForcingSpectrum;
use crate::error::{Result, RollError, finite, positive};
use rand_chacha::ChaCha12Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// The half steps between exact recomputations of the phasors.
pub const RECOMPUTE_HALF_STEPS: u64 = 512;

/// The largest number of components a realisation may have.
pub const MAX_COMPONENTS: usize = 100_000;

/// How the component amplitudes are drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Amplitudes {
    /// A_j = √(2·S_F(Ω_j)·ΔΩ).
    #[default]
    Deterministic,
    /// Rayleigh-distributed with E(A_j²) = 2·S_F(Ω_j)·ΔΩ.
    Rayleigh,
}

/// How realisations are drawn from a forcing spectrum.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RealisationOptions {
    /// The number of components N ≥ 1.
    pub components: usize,
    /// The band [Ω_lo, Ω_hi], 0 < Ω_lo < Ω_hi.
    pub band: (f64, f64),
    /// Deterministic or Rayleigh amplitudes.
    pub amplitudes: Amplitudes,
    /// The user's seed.
    pub seed: u64,
}

impl RealisationOptions {
    /// N components over `band`, deterministic amplitudes, seed 0; checked.
    pub fn new(components: usize, band: (f64, f64)) -> Result<Self> {
        let o = Self {
            components,
            band,
            amplitudes: Amplitudes::Deterministic,
            seed: 0,
        };
        o.validate()?;
        Ok(o)
    }

    /// Checks N in 1..=[`MAX_COMPONENTS`] and the band.
    pub fn validate(&self) -> Result<()> {
        if self.components == 0 || self.components > MAX_COMPONENTS {
            return Err(RollError::InvalidParameter {
                name: "components N",
                reason: format!("must be in 1..={MAX_COMPONENTS}, got {}", self.components),
            });
        }
        positive("band Omega_lo", self.band.0)?;
        finite("band Omega_hi", self.band.1)?;
        if self.band.1 <= self.band.0 {
            return Err(RollError::InvalidParameter {
                name: "band Omega_hi",
                reason: format!(
                    "need Omega_lo < Omega_hi, got [{}, {}]",
                    self.band.0, self.band.1
                ),
            });
        }
        Ok(())
    }

    /// The bin width ΔΩ.
    pub fn d_omega(&self) -> f64 {
        (self.band.1 - self.band.0) / self.components as f64
    }

    /// The repeat period T_r = 2π/ΔΩ (see the module doc).
    pub fn repeat_period(&self) -> f64 {
        TAU / self.d_omega()
    }
}

/// One realisation F(τ) = Σ_j A_j cos(Ω_j τ + ψ_j).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Realisation {
    /// The frequencies Ω_j.
    pub omega: Vec<f64>,
    /// The amplitudes A_j.
    pub amplitude: Vec<f64>,
    /// The phases ψ_j (rad).
    pub phase: Vec<f64>,
    /// The repeat period (τ).
    pub repeat_period: f64,
}

/// A uniform on [0, 1) from the top 53 bits of a u64.
#[inline]
fn uniform(rng: &mut ChaCha12Rng) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

impl Realisation {
    /// Realisation `index` of `spectrum` under `opts` (see the module doc).
    pub fn draw(spectrum: &ForcingSpectrum, opts: &RealisationOptions, index: u64) -> Result<Self> {
        opts.validate()?;
        let mut rng = ChaCha12Rng::seed_from_u64(opts.seed);
        rng.set_stream(index);
        let n = opts.components;
        let dw = opts.d_omega();
        let mut omega = Vec::with_capacity(n);
        let mut amplitude = Vec::with_capacity(n);
        let mut phase = Vec::with_capacity(n);
        for j in 0..n {
            let u = uniform(&mut rng);
            let v = uniform(&mut rng);
            let w = opts.band.0 + (j as f64 + u) * dw;
            let mut a = (2.0 * spectrum.density(w) * dw).sqrt();
            if opts.amplitudes == Amplitudes::Rayleigh {
                a *= (-(1.0 - uniform(&mut rng)).ln()).sqrt();
            }
            omega.push(w);
            amplitude.push(a);
            phase.push(TAU * v);
        }
        if amplitude.iter().any(|a| !a.is_finite()) {
            return Err(RollError::InvalidParameter {
                name: "forcing spectrum",
                reason: "a component amplitude is not finite".into(),
            });
        }
        Ok(Self {
            omega,
            amplitude,
            phase,
            repeat_period: opts.repeat_period(),
        })
    }

    /// A realisation from given components (Ω_j > 0, A_j ≥ 0, ψ_j finite);
    /// its repeat period is 2π over the smallest gap between sorted
    /// frequencies, or 2π/Ω for one component.
    pub fn from_components(omega: Vec<f64>, amplitude: Vec<f64>, phase: Vec<f64>) -> Result<Self> {
        if omega.is_empty() || omega.len() != amplitude.len() || omega.len() != phase.len() {
            return Err(RollError::InvalidParameter {
                name: "components",
                reason: format!(
                    "need equal non-empty lengths, got {} frequencies, {} amplitudes, {} phases",
                    omega.len(),
                    amplitude.len(),
                    phase.len()
                ),
            });
        }
        for ((&w, &a), &p) in omega.iter().zip(&amplitude).zip(&phase) {
            positive("component frequency Omega_j", w)?;
            crate::error::non_negative("component amplitude A_j", a)?;
            finite("component phase psi_j", p)?;
        }
        let mut sorted = omega.clone();
        sorted.sort_by(f64::total_cmp);
        let gap = sorted
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(f64::INFINITY, f64::min);
        let repeat_period = if omega.len() == 1 {
            TAU / omega[0]
        } else {
            TAU / gap
        };
        Ok(Self {
            omega,
            amplitude,
            phase,
            repeat_period,
        })
    }

    /// The number of components.
    pub fn len(&self) -> usize {
        self.omega.len()
    }

    /// Whether there are no components (never for a checked realisation).
    pub fn is_empty(&self) -> bool {
        self.omega.is_empty()
    }

    /// F(τ) by direct summation of the cosines (the reference of the
    /// phasors).
    pub fn eval(&self, tau: f64) -> f64 {
        let mut s = 0.0;
        for j in 0..self.len() {
            s += self.amplitude[j] * (self.omega[j] * tau + self.phase[j]).cos();
        }
        s
    }

    /// The variance of F over a long time, Σ A_j²/2.
    pub fn variance(&self) -> f64 {
        self.amplitude.iter().map(|a| 0.5 * a * a).sum()
    }

    /// The linear stationary state (x, ẋ) at τ = 0 of ẍ + c·ẋ + k·x = F(τ):
    /// x = Re Σ A_j·H_j·e^(iψ_j), ẋ = Re Σ iΩ_j·A_j·H_j·e^(iψ_j) with
    /// H_j = 1/(k − Ω_j² + i·c·Ω_j).
    pub fn linear_state(&self, c: f64, k: f64) -> [f64; 2] {
        let (mut x, mut v) = (0.0, 0.0);
        for j in 0..self.len() {
            let w = self.omega[j];
            let (re, im) = (k - w * w, c * w);
            let d = re * re + im * im;
            let (hr, hi) = (re / d, -im / d);
            let (c0, s0) = (self.phase[j].cos(), self.phase[j].sin());
            let a = self.amplitude[j];
            // A·H·e^(iψ) = A·(hr·c0 − hi·s0) + i·A·(hr·s0 + hi·c0).
            let zr = a * (hr * c0 - hi * s0);
            let zi = a * (hr * s0 + hi * c0);
            x += zr;
            v -= w * zi;
        }
        [x, v]
    }
}

/// The phasors of L realisations, component-major: `zr[j][l]` is the real
/// part of z_j of lane l. A lane with fewer components than the longest is
/// padded with zero amplitudes (which add exactly 0).
#[derive(Debug, Clone)]
pub(crate) struct PhasorLanes<const L: usize> {
    zr: Vec<[f64; L]>,
    zi: Vec<[f64; L]>,
    wr: Vec<[f64; L]>,
    wi: Vec<[f64; L]>,
    amp: Vec<[f64; L]>,
    om: Vec<[f64; L]>,
    ph: Vec<[f64; L]>,
    hh: f64,
}

impl<const L: usize> PhasorLanes<L> {
    /// Empty lanes of `n` components for the half step `hh` = h/2.
    /// The count is rounded up to a multiple of 4 with zero amplitudes.
    pub(crate) fn new(n: usize, hh: f64) -> Self {
        let n = n.div_ceil(4) * 4;
        let z = vec![[0.0; L]; n];
        Self {
            zr: z.clone(),
            zi: z.clone(),
            wr: vec![[1.0; L]; n],
            wi: z.clone(),
            amp: z.clone(),
            om: z.clone(),
            ph: z,
            hh,
        }
    }

    /// Loads realisation `r` into lane `l` (zero amplitudes if `None`), at
    /// half step 0, and returns F there.
    pub(crate) fn load(&mut self, l: usize, r: Option<&Realisation>) -> f64 {
        for j in 0..self.zr.len() {
            let (w, a, p) = match r {
                Some(r) if j < r.len() => (r.omega[j], r.amplitude[j], r.phase[j]),
                _ => (0.0, 0.0, 0.0),
            };
            self.om[j][l] = w;
            self.amp[j][l] = a;
            self.ph[j][l] = p;
            let (s, c) = (w * self.hh).sin_cos();
            self.wr[j][l] = c;
            self.wi[j][l] = s;
        }
        self.recompute(l, 0)
    }

    /// Sets lane l's phasors exactly at half step m (τ = m·h/2); returns F.
    pub(crate) fn recompute(&mut self, l: usize, m: u64) -> f64 {
        let tau = m as f64 * self.hh;
        let mut f = 0.0;
        for j in 0..self.zr.len() {
            let (s, c) = (self.om[j][l] * tau + self.ph[j][l]).sin_cos();
            let a = self.amp[j][l];
            self.zr[j][l] = a * c;
            self.zi[j][l] = a * s;
            f += self.zr[j][l];
        }
        f
    }

    /// Rotates every lane by one half step; returns F per lane. The sum
    /// runs in four partial sums (components j mod 4), added as
    /// (s0 + s1) + (s2 + s3): four independent addition chains instead of
    /// one; the order is the same for every lane and lane width.
    #[inline(always)]
    pub(crate) fn rotate(&mut self) -> [f64; L] {
        #[inline(always)]
        fn rot<const L: usize>(
            zr: &mut [f64; L],
            zi: &mut [f64; L],
            wr: &[f64; L],
            wi: &[f64; L],
            acc: &mut [f64; L],
        ) {
            for l in 0..L {
                let (a, b) = (zr[l], zi[l]);
                let re = a * wr[l] - b * wi[l];
                let im = a * wi[l] + b * wr[l];
                zr[l] = re;
                zi[l] = im;
                acc[l] += re;
            }
        }
        let (mut s0, mut s1, mut s2, mut s3) = ([0.0; L], [0.0; L], [0.0; L], [0.0; L]);
        let zr = self.zr.as_chunks_mut::<4>().0;
        let zi = self.zi.as_chunks_mut::<4>().0;
        let wr = self.wr.as_chunks::<4>().0;
        let wi = self.wi.as_chunks::<4>().0;
        for (((zr, zi), wr), wi) in zr.iter_mut().zip(zi.iter_mut()).zip(wr).zip(wi) {
            rot(&mut zr[0], &mut zi[0], &wr[0], &wi[0], &mut s0);
            rot(&mut zr[1], &mut zi[1], &wr[1], &wi[1], &mut s1);
            rot(&mut zr[2], &mut zi[2], &wr[2], &wi[2], &mut s2);
            rot(&mut zr[3], &mut zi[3], &wr[3], &wi[3], &mut s3);
        }
        let mut f = [0.0; L];
        for l in 0..L {
            f[l] = (s0[l] + s1[l]) + (s2[l] + s3[l]);
        }
        f
    }

    /// Two [`Self::rotate`]s in one pass over the phasors (each z_j is
    /// loaded and stored once per RK4 step): the same products and partial
    /// sums, bit for bit.
    #[inline(always)]
    pub(crate) fn rotate_twice(&mut self) -> ([f64; L], [f64; L]) {
        #[inline(always)]
        fn rot2<const L: usize>(
            zr: &mut [f64; L],
            zi: &mut [f64; L],
            wr: &[f64; L],
            wi: &[f64; L],
            acc: &mut [f64; L],
            acc2: &mut [f64; L],
        ) {
            for l in 0..L {
                let (a, b) = (zr[l], zi[l]);
                let re = a * wr[l] - b * wi[l];
                let im = a * wi[l] + b * wr[l];
                acc[l] += re;
                let re2 = re * wr[l] - im * wi[l];
                let im2 = re * wi[l] + im * wr[l];
                acc2[l] += re2;
                zr[l] = re2;
                zi[l] = im2;
            }
        }
        let mut s = [[0.0; L]; 4];
        let mut t = [[0.0; L]; 4];
        let zr = self.zr.as_chunks_mut::<4>().0;
        let zi = self.zi.as_chunks_mut::<4>().0;
        let wr = self.wr.as_chunks::<4>().0;
        let wi = self.wi.as_chunks::<4>().0;
        for (((zr, zi), wr), wi) in zr.iter_mut().zip(zi.iter_mut()).zip(wr).zip(wi) {
            for k in 0..4 {
                rot2(&mut zr[k], &mut zi[k], &wr[k], &wi[k], &mut s[k], &mut t[k]);
            }
        }
        let mut f = [0.0; L];
        let mut g = [0.0; L];
        for l in 0..L {
            f[l] = (s[0][l] + s[1][l]) + (s[2][l] + s[3][l]);
            g[l] = (t[0][l] + t[1][l]) + (t[2][l] + t[3][l]);
        }
        (f, g)
    }
}

impl<const L: usize> super::synthesis::LaneExcitation<L> for PhasorLanes<L> {
    #[inline]
    fn load(&mut self, l: usize, r: Option<&Realisation>) -> Result<f64> {
        Ok(PhasorLanes::load(self, l, r))
    }

    #[inline]
    fn recompute(&mut self, l: usize, m: u64) -> f64 {
        PhasorLanes::recompute(self, l, m)
    }

    #[inline(always)]
    fn rotate(&mut self) -> [f64; L] {
        PhasorLanes::rotate(self)
    }

    #[inline(always)]
    fn advance(&mut self) -> ([f64; L], [f64; L]) {
        PhasorLanes::rotate_twice(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn band() -> ForcingSpectrum {
        ForcingSpectrum::band(0.6, 1.6, 0.01).unwrap()
    }

    #[test]
    fn a_realisation_depends_only_on_seed_and_index() {
        let mut o = RealisationOptions::new(50, (0.6, 1.6)).unwrap();
        o.seed = 7;
        let a = Realisation::draw(&band(), &o, 3).unwrap();
        let b = Realisation::draw(&band(), &o, 3).unwrap();
        let c = Realisation::draw(&band(), &o, 4).unwrap();
        assert_eq!(a, b);
        assert_ne!(a.phase, c.phase);
        o.seed = 8;
        assert_ne!(Realisation::draw(&band(), &o, 3).unwrap().phase, a.phase);
        // Each frequency inside its own bin, amplitudes √(2 S ΔΩ).
        let dw = o.d_omega();
        for (j, (&w, &amp)) in a.omega.iter().zip(&a.amplitude).enumerate() {
            assert!(w >= 0.6 + j as f64 * dw && w < 0.6 + (j + 1) as f64 * dw);
            assert!((amp - (2.0 * 0.01 * dw).sqrt()).abs() < 1e-15);
        }
        assert!((a.repeat_period - TAU / dw).abs() < 1e-9);
        assert!((a.variance() - 0.01).abs() < 1e-14);
    }

    #[test]
    fn phases_and_rayleigh_amplitudes_have_their_distributions() {
        // Over 200 realisations of 50 components: the phases' mean of cos
        // and sin near 0, and the Rayleigh amplitudes' mean square 2SΔΩ and
        // mean √(π/4·2SΔΩ).
        let mut o = RealisationOptions::new(50, (0.6, 1.6)).unwrap();
        o.amplitudes = Amplitudes::Rayleigh;
        let (mut c, mut s, mut a2, mut a1, mut n) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for i in 0..200 {
            let r = Realisation::draw(&band(), &o, i).unwrap();
            for j in 0..r.len() {
                c += r.phase[j].cos();
                s += r.phase[j].sin();
                a2 += r.amplitude[j].powi(2);
                a1 += r.amplitude[j];
                n += 1.0;
            }
        }
        let ms = 2.0 * 0.01 * o.d_omega();
        // Standard errors: 1/√(2n) for cos and sin, ms/√n for A², 0.52·√ms/√n for A.
        assert!((c / n).abs() < 4.0 / (2.0 * n).sqrt());
        assert!((s / n).abs() < 4.0 / (2.0 * n).sqrt());
        assert!((a2 / n - ms).abs() < 4.0 * ms / n.sqrt());
        let mean = (std::f64::consts::PI / 4.0 * ms).sqrt();
        assert!((a1 / n - mean).abs() < 4.0 * 0.53 * ms.sqrt() / n.sqrt());
    }

    #[test]
    fn phasors_stay_within_the_drift_bound_of_direct_evaluation() {
        let o = RealisationOptions::new(200, (0.3, 3.0)).unwrap();
        let wide = ForcingSpectrum::band(0.3, 3.0, 0.01).unwrap();
        let r = Realisation::draw(&wide, &o, 11).unwrap();
        let hh = 0.5 * TAU / 40.0;
        let mut p = PhasorLanes::<1>::new(r.len(), hh);
        p.load(0, Some(&r));
        let sum_a: f64 = r.amplitude.iter().sum();
        let eps = f64::EPSILON;
        let mut worst_ratio: f64 = 0.0;
        // 40 000 half steps: τ up to 3142, 156 recomputations.
        for m in 1..40_000u64 {
            let f = if m % RECOMPUTE_HALF_STEPS == 0 {
                p.recompute(0, m)
            } else {
                p.rotate()[0]
            };
            let tau = m as f64 * hh;
            let direct = r.eval(tau);
            let k = (m % RECOMPUTE_HALF_STEPS) as f64;
            let arg: f64 = r
                .omega
                .iter()
                .zip(&r.amplitude)
                .map(|(w, a)| a * (w * tau + TAU))
                .sum();
            let bound = 5.0 * k * eps * sum_a + 4.0 * eps * arg + 4.0 * eps * sum_a;
            assert!(
                (f - direct).abs() <= bound,
                "m={m}: {} > {bound}",
                (f - direct).abs()
            );
            worst_ratio = worst_ratio.max((f - direct).abs() / bound);
        }
        // The bound is not vacuous: without recomputation the drift grows
        // past the same bound.
        let mut q = PhasorLanes::<1>::new(r.len(), hh);
        q.load(0, Some(&r));
        let mut f = 0.0;
        for _ in 1..200_000u64 {
            f = q.rotate()[0];
        }
        let tau = 199_999.0 * hh;
        let drift = (f - r.eval(tau)).abs();
        assert!(drift > 10.0 * eps * sum_a, "drift {drift:e}");
        assert!(worst_ratio > 0.0);
    }

    #[test]
    fn linear_state_is_the_steady_response() {
        // One component: x = A|H|cos(ψ − arg), against the closed form.
        let (w, a, p, c) = (0.8, 0.05, 0.7, 0.1);
        let r = Realisation::from_components(vec![w], vec![a], vec![p]).unwrap();
        let y = r.linear_state(c, 1.0);
        let g = 1.0 / ((1.0 - w * w).powi(2) + (c * w).powi(2)).sqrt();
        let lag = (c * w).atan2(1.0 - w * w);
        assert!((y[0] - a * g * (p - lag).cos()).abs() < 1e-15);
        assert!((y[1] + a * g * w * (p - lag).sin()).abs() < 1e-15);
        assert!((r.repeat_period - TAU / w).abs() < 1e-15);
    }

    #[test]
    fn bad_inputs_are_errors() {
        assert!(RealisationOptions::new(0, (0.5, 1.5)).is_err());
        assert!(RealisationOptions::new(10, (0.0, 1.5)).is_err());
        assert!(RealisationOptions::new(10, (1.5, 1.5)).is_err());
        assert!(RealisationOptions::new(10, (0.5, f64::NAN)).is_err());
        assert!(RealisationOptions::new(MAX_COMPONENTS + 1, (0.5, 1.5)).is_err());
        assert!(Realisation::from_components(vec![], vec![], vec![]).is_err());
        assert!(Realisation::from_components(vec![1.0], vec![1.0, 2.0], vec![0.0]).is_err());
        assert!(Realisation::from_components(vec![0.0], vec![1.0], vec![0.0]).is_err());
        assert!(Realisation::from_components(vec![1.0], vec![-1.0], vec![0.0]).is_err());
        assert!(Realisation::from_components(vec![1.0], vec![1.0], vec![f64::NAN]).is_err());
    }
}
