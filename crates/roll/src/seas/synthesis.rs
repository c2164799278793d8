//! How a realisation's excitation F(τ) is evaluated on the RK4 half-step
//! grid τ_m = m·h/2: by rotating phasors ([`Synthesis::Phasors`], the exact
//! reference) or as a record sampled once by an inverse real FFT
//! ([`Synthesis::Fft`], [`SampledRecord`]).
//!
//! **The FFT record.** A record of M samples (M even, a product of 2, 3
//! and 5, at least the samples the run needs) on the grid τ_m = m·Δτ,
//! Δτ = h/2, holds exactly the frequencies Ω̃_k = k·δΩ, δΩ = 2π/(M·Δτ):
//!
//! ```text
//! F̃(τ_m) = Σ_j A_j cos(Ω̃_j τ_m + ψ_j) = Re Σ_k X_k e^(2πi·k·m/M),
//! X_k = Σ_{j: k_j = k} A_j e^(iψ_j),   k_j = round(Ω_j/δΩ),
//! ```
//!
//! one inverse real FFT of the half spectrum X_k/2 (the FFT's Hermitian
//! extension supplies the other half: x_m = X_0 + 2·Re Σ_{0<k<M/2} (X_k/2)
//! e^(2πikm/M) with X_0 = X_{M/2} = 0). Each component keeps its amplitude
//! A_j = √(2·S_F(Ω_j)·ΔΩ) and phase ψ_j, drawn exactly as for the phasors
//! (the same random numbers), and only its frequency moves to the nearest
//! grid line, by at most δΩ/2.
//!
//! - **Repeat period**: the record is exactly periodic with period M·Δτ,
//!   at least the whole simulated time of a realisation (transient +
//!   exposure): it never repeats within a run.
//! - **The spectrum**: Var F = Σ A_j²/2 (and so m0 of the forcing) is
//!   unchanged, bit for bit; each component's frequency moves by
//!   |Ω̃_j − Ω_j| ≤ δΩ/2 = π/T_rec, so a spectral moment m_n = Σ A_j²Ω_j^n/2
//!   moves by at most n·π/(T_rec·Ω_lo) relative, and the linear roll
//!   variance Σ A_j²|H(Ω_j)|²/2 by at most max|d ln|H|²/dΩ|·π/T_rec
//!   relative (|H|² = 1/((1 − Ω²)² + (2ζΩ)²) has a slope up to about
//!   1/ζ at resonance: 1/(0.05·3267) ≈ 0.6% for T_rec = 520 natural
//!   periods, far inside a Monte Carlo interval, and it averages out over
//!   the uniform jitter). The jitter inside each equal bin stays, rounded
//!   to the grid: with T_rec ≫ T_r = 2π/ΔΩ there are T_rec/T_r grid lines
//!   per bin, so two components share a grid line only near a common bin
//!   edge (their complex amplitudes then add, exactly the sum of two
//!   cosines of one frequency).
//! - **Accuracy**: on grid frequencies the record equals the phasor sum to
//!   rounding (the FFT's error is of order ε·log₂M·Σ A_j; tested to 1e-12
//!   relative).
//! - **Memory**: 8·M bytes per record, one per SIMD lane while it runs;
//!   a realisation is refused beyond [`MAX_RECORD_SAMPLES`] samples
//!   (32 MiB per lane): longer exposures take more, shorter realisations
//!   (they are independent) or the phasors.

use super::realisation::Realisation;
use crate::error::{Result, RollError};
use num_complex::Complex64;
use realfft::{ComplexToReal, RealFftPlanner};
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;
use std::sync::Arc;

/// The most samples one FFT record may hold (2²², 32 MiB).
pub const MAX_RECORD_SAMPLES: usize = 1 << 22;

/// How the excitation is evaluated on the half-step grid.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Synthesis {
    /// Rotating phasors at the jittered frequencies (exact; the reference;
    /// the default).
    #[default]
    Phasors,
    /// One inverse real FFT per realisation, the frequencies rounded to the
    /// record's grid (see the module doc).
    Fft,
}

/// The FFT length for a record of at least `samples` samples: the smallest
/// even 2^a·3^b·5^c ≥ max(samples, 4).
pub fn fft_len(samples: usize) -> usize {
    let need = samples.max(4);
    let mut best = usize::MAX;
    let mut p2 = 2usize;
    while p2 < 2 * need {
        let mut p3 = p2;
        while p3 < 2 * need {
            let mut p5 = p3;
            while p5 < 2 * need {
                if p5 >= need && p5 < best {
                    best = p5;
                }
                p5 *= 5;
            }
            p3 *= 3;
        }
        p2 *= 2;
    }
    best
}

/// An inverse real FFT of length M, planned once and shared.
#[derive(Clone)]
pub struct RecordPlan {
    fft: Arc<dyn ComplexToReal<f64>>,
    /// The half step Δτ = h/2.
    pub hh: f64,
    /// The record length M (samples).
    pub len: usize,
}

impl std::fmt::Debug for RecordPlan {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RecordPlan")
            .field("hh", &self.hh)
            .field("len", &self.len)
            .finish()
    }
}

impl RecordPlan {
    /// A plan for records of at least `samples` samples spaced `hh`.
    pub fn new(hh: f64, samples: usize) -> Result<Self> {
        crate::error::positive("half step h/2", hh)?;
        let len = fft_len(samples);
        if len > MAX_RECORD_SAMPLES {
            return Err(RollError::InvalidParameter {
                name: "exposure (natural periods)",
                reason: format!(
                    "an FFT record of {samples} samples exceeds {MAX_RECORD_SAMPLES} (32 MiB per lane): take shorter realisations (more of them) or the phasor synthesis"
                ),
            });
        }
        let fft = RealFftPlanner::<f64>::new().plan_fft_inverse(len);
        Ok(Self { fft, hh, len })
    }

    /// The grid spacing δΩ = 2π/(M·Δτ).
    pub fn d_omega(&self) -> f64 {
        TAU / (self.len as f64 * self.hh)
    }

    /// The record's period M·Δτ (τ).
    pub fn period(&self) -> f64 {
        self.len as f64 * self.hh
    }

    /// The grid line k_j = round(Ω_j/δΩ) of a frequency; an error unless
    /// 0 < k_j < M/2 (below the record's Nyquist frequency π/Δτ).
    pub fn grid_line(&self, omega: f64) -> Result<usize> {
        let k = (omega / self.d_omega()).round();
        if k < 1.0 {
            return Err(RollError::InvalidParameter {
                name: "band Omega_lo",
                reason: format!(
                    "a component at Omega = {omega} rounds to 0 on the FFT record's grid (spacing {}): lengthen the realisations, raise the band's lower end or take the phasor synthesis",
                    self.d_omega()
                ),
            });
        }
        if k.is_nan() || k >= (self.len / 2) as f64 {
            return Err(RollError::InvalidParameter {
                name: "band Omega_hi",
                reason: format!(
                    "a component at Omega = {omega} is not below the half-step grid's Nyquist frequency {} (take more steps per period)",
                    std::f64::consts::PI / self.hh
                ),
            });
        }
        Ok(k as usize)
    }

    /// The realisation the record holds exactly: `r` with each frequency on
    /// its grid line.
    pub fn on_grid(&self, r: &Realisation) -> Result<Realisation> {
        let dw = self.d_omega();
        let omega = r
            .omega
            .iter()
            .map(|&w| Ok(self.grid_line(w)? as f64 * dw))
            .collect::<Result<Vec<_>>>()?;
        let mut g = r.clone();
        g.omega = omega;
        g.repeat_period = self.period();
        Ok(g)
    }

    /// Fills `out` (length M) with F̃(m·Δτ), m = 0..M, of realisation `r`;
    /// `spec` (length M/2 + 1) and `scratch` are work space.
    pub fn synthesise_into(
        &self,
        r: &Realisation,
        spec: &mut Vec<Complex64>,
        scratch: &mut Vec<Complex64>,
        out: &mut Vec<f64>,
    ) -> Result<()> {
        out.resize(self.len, 0.0);
        self.synthesise_slice(r, spec, scratch, &mut out[..self.len])
    }

    /// [`Self::synthesise_into`] into a slice of length M (every sample
    /// is overwritten).
    pub(crate) fn synthesise_slice(
        &self,
        r: &Realisation,
        spec: &mut Vec<Complex64>,
        scratch: &mut Vec<Complex64>,
        out: &mut [f64],
    ) -> Result<()> {
        spec.clear();
        spec.resize(self.len / 2 + 1, Complex64::new(0.0, 0.0));
        for j in 0..r.len() {
            let k = self.grid_line(r.omega[j])?;
            let (s, c) = r.phase[j].sin_cos();
            let a = 0.5 * r.amplitude[j];
            spec[k] += Complex64::new(a * c, a * s);
        }
        scratch.resize(self.fft.get_scratch_len(), Complex64::new(0.0, 0.0));
        self.fft
            .process_with_scratch(spec, out, scratch)
            .map_err(|e| RollError::InvalidParameter {
                name: "FFT record",
                reason: e.to_string(),
            })
    }

    /// The record of realisation `r`.
    pub fn record(&self, r: &Realisation) -> Result<SampledRecord> {
        let (mut spec, mut scratch, mut samples) = (Vec::new(), Vec::new(), Vec::new());
        self.synthesise_into(r, &mut spec, &mut scratch, &mut samples)?;
        Ok(SampledRecord {
            samples,
            grid: self.on_grid(r)?,
            hh: self.hh,
        })
    }
}

/// One realisation's excitation sampled on the half-step grid by the FFT
/// (see the module doc): F̃(m·Δτ) for m = 0..M.
#[derive(Debug, Clone, PartialEq)]
pub struct SampledRecord {
    /// F̃(m·Δτ), m = 0..M.
    pub samples: Vec<f64>,
    /// The realisation with its frequencies on the grid (what the record
    /// holds exactly).
    pub grid: Realisation,
    /// Δτ = h/2.
    pub hh: f64,
}

impl SampledRecord {
    /// F̃ at half step m (periodic in M).
    #[inline]
    pub fn at(&self, m: usize) -> f64 {
        self.samples[m % self.samples.len()]
    }
}

impl super::split_time::Excitation for SampledRecord {
    /// F̃(τ): the sample where τ is a multiple of Δτ (to 1e-9 of a half
    /// step), else the direct sum of the grid components (the same
    /// function, to rounding).
    fn eval(&self, tau: f64) -> f64 {
        let m = tau / self.hh;
        let r = m.round();
        if r >= 0.0 && (m - r).abs() <= 1e-9 * r.max(1.0) && r < 1e15 {
            self.at(r as usize)
        } else {
            self.grid.eval(tau)
        }
    }
}

/// The FFT records of L lanes, read one half step at a time (the same
/// calls as the phasor lanes): lane l's record lies at l·M in one buffer,
/// kept from realisation to realisation.
pub(crate) struct RecordLanes<const L: usize> {
    plan: RecordPlan,
    /// The lanes' records, M samples each, lane after lane.
    buf: Vec<f64>,
    /// The index in `buf` of each lane's current sample.
    pos: [usize; L],
    /// All bits set for a loaded lane, none for an idle one (F = 0).
    live: [u64; L],
    spec: Vec<Complex64>,
    scratch: Vec<Complex64>,
}

impl<const L: usize> RecordLanes<L> {
    pub(crate) fn new(plan: RecordPlan) -> Self {
        let buf = vec![0.0; L * plan.len];
        Self {
            pos: std::array::from_fn(|l| l * plan.len),
            plan,
            buf,
            live: [0; L],
            spec: Vec::new(),
            scratch: Vec::new(),
        }
    }
}

/// The excitation of L lanes on the half-step grid: loaded per lane, then
/// advanced one half step for all lanes at a time.
pub(crate) trait LaneExcitation<const L: usize> {
    /// Loads realisation `r` into lane `l` (0 if `None`) at half step 0;
    /// returns F there.
    fn load(&mut self, l: usize, r: Option<&Realisation>) -> Result<f64>;
    /// Sets lane `l` at half step m exactly; returns F there.
    fn recompute(&mut self, l: usize, m: u64) -> f64;
    /// Advances every lane one half step; returns F per lane.
    fn rotate(&mut self) -> [f64; L];
    /// Advances every lane two half steps (one RK4 step); returns F per
    /// lane after each: bitwise two [`Self::rotate`]s.
    #[inline(always)]
    fn advance(&mut self) -> ([f64; L], [f64; L]) {
        let a = self.rotate();
        (a, self.rotate())
    }
}

impl<const L: usize> LaneExcitation<L> for RecordLanes<L> {
    fn load(&mut self, l: usize, r: Option<&Realisation>) -> Result<f64> {
        let m = self.plan.len;
        self.pos[l] = l * m;
        match r {
            Some(r) => {
                self.plan.synthesise_slice(
                    r,
                    &mut self.spec,
                    &mut self.scratch,
                    &mut self.buf[l * m..(l + 1) * m],
                )?;
                self.live[l] = u64::MAX;
                Ok(self.buf[l * m])
            }
            None => {
                self.live[l] = 0;
                Ok(0.0)
            }
        }
    }

    #[inline]
    fn recompute(&mut self, l: usize, m: u64) -> f64 {
        if self.live[l] == 0 {
            return 0.0;
        }
        let n = self.plan.len;
        self.pos[l] = l * n + (m % n as u64) as usize;
        self.buf[self.pos[l]]
    }

    #[inline(always)]
    fn rotate(&mut self) -> [f64; L] {
        let n = self.plan.len;
        let mut f = [0.0; L];
        for (l, (fl, pos)) in f.iter_mut().zip(self.pos.iter_mut()).enumerate() {
            // The next sample, periodic in M.
            let p = *pos + 1;
            let p = if p == (l + 1) * n { p - n } else { p };
            *pos = p;
            *fl = f64::from_bits(self.buf[p].to_bits() & self.live[l]);
        }
        f
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::seas::realisation::{PhasorLanes, RECOMPUTE_HALF_STEPS};

    #[test]
    fn fft_lengths_are_smooth_even_and_minimal() {
        for n in [1usize, 4, 5, 7, 41_601, 100_000, 1 << 20] {
            let m = fft_len(n);
            assert!(m >= n && m.is_multiple_of(2), "{n} -> {m}");
            let mut r = m;
            for p in [2, 3, 5] {
                while r.is_multiple_of(p) {
                    r /= p;
                }
            }
            assert_eq!(r, 1, "{m} is not 5-smooth");
            // Minimal: no smooth even number in [n, m).
            for c in n.max(4)..m {
                let mut r = c;
                for p in [2, 3, 5] {
                    while r.is_multiple_of(p) {
                        r /= p;
                    }
                }
                assert!(r != 1 || !c.is_multiple_of(2), "{c} < {m} is smooth");
            }
        }
    }

    #[test]
    fn record_on_grid_frequencies_is_the_cosine_sum_and_the_phasor_sum() {
        // 200 components on grid lines, against the direct cosine sum
        // (an independent route) and the rotating phasors, over a whole
        // record of 40 steps per period.
        let hh = 0.5 * TAU / 40.0;
        let plan = RecordPlan::new(hh, 30_001).unwrap();
        let dw = plan.d_omega();
        let n = 200;
        let omega: Vec<f64> = (0..n)
            .map(|j| ((0.3 + 2.7 * (j as f64 + 0.37) / n as f64) / dw).round() * dw)
            .collect();
        let amplitude: Vec<f64> = (0..n).map(|j| 0.01 + 0.001 * (j % 7) as f64).collect();
        let phase: Vec<f64> = (0..n)
            .map(|j| (j as f64 * 2.399_963).rem_euclid(TAU))
            .collect();
        let r = Realisation::from_components(omega, amplitude, phase).unwrap();
        let rec = plan.record(&r).unwrap();
        assert_eq!(rec.grid.omega, r.omega);
        let sum_a: f64 = r.amplitude.iter().sum();
        let mut ph = PhasorLanes::<1>::new(r.len(), hh);
        let mut worst_direct: f64 = 0.0;
        let mut worst_phasor: f64 = 0.0;
        for m in 0..plan.len {
            let f_ph = if m == 0 {
                ph.load(0, Some(&r))
            } else if (m as u64).is_multiple_of(RECOMPUTE_HALF_STEPS) {
                ph.recompute(0, m as u64)
            } else {
                ph.rotate()[0]
            };
            let direct = r.eval(m as f64 * hh);
            worst_direct = worst_direct.max((rec.at(m) - direct).abs());
            worst_phasor = worst_phasor.max((rec.at(m) - f_ph).abs());
        }
        assert!(worst_direct < 1e-12 * sum_a, "{worst_direct:e}");
        assert!(worst_phasor < 1e-12 * sum_a, "{worst_phasor:e}");
        // The record's period: exactly periodic in M.
        assert_eq!(rec.at(plan.len + 17), rec.at(17));
    }

    #[test]
    fn off_grid_frequencies_move_by_at_most_half_a_grid_line() {
        let hh = 0.5 * TAU / 40.0;
        let plan = RecordPlan::new(hh, 20_001).unwrap();
        let o = crate::seas::RealisationOptions::new(200, (0.3, 3.0)).unwrap();
        let s = crate::seas::ForcingSpectrum::band(0.3, 3.0, 0.01).unwrap();
        let r = Realisation::draw(&s, &o, 5).unwrap();
        let g = plan.on_grid(&r).unwrap();
        assert_eq!(g.amplitude, r.amplitude);
        assert_eq!(g.phase, r.phase);
        assert_eq!(g.variance(), r.variance());
        for (a, b) in r.omega.iter().zip(&g.omega) {
            assert!((a - b).abs() <= 0.5 * plan.d_omega() * (1.0 + 1e-12));
        }
        assert!(plan.period() >= 20_000.0 * hh);
        // Excitation at grid points and between them is the same function.
        let rec = plan.record(&r).unwrap();
        use crate::seas::split_time::Excitation;
        let x = 123.0 * hh;
        assert_eq!(rec.eval(x), rec.at(123));
        let off = rec.eval(x + 0.3 * hh);
        assert!((off - g.eval(x + 0.3 * hh)).abs() < 1e-15);
    }

    #[test]
    fn bad_records_are_errors() {
        assert!(RecordPlan::new(0.0, 100).is_err());
        assert!(RecordPlan::new(0.1, MAX_RECORD_SAMPLES + 1).is_err());
        let plan = RecordPlan::new(0.5, 1000).unwrap();
        // Above the Nyquist frequency π/Δτ = 2π.
        let r = Realisation::from_components(vec![7.0], vec![1.0], vec![0.0]).unwrap();
        assert!(plan.record(&r).is_err());
        let low = Realisation::from_components(vec![1e-6], vec![1.0], vec![0.0]).unwrap();
        assert!(plan.record(&low).is_err());
    }
}
