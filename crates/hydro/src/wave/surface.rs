//! The regular wave: length λ, height H, heading β (see the conventions in
//! [`crate::wave`]), and the resolution of its piecewise-linear surface.

use super::WaveError;
use super::submerged::PiecewiseSurface;
use crate::math::Vec3;
use crate::waterplane::Waterplane;
use serde::{Deserialize, Serialize};

/// The steepest wave that does not break, H/λ = 1/7.
pub const BREAKING_STEEPNESS: f64 = 1.0 / 7.0;

/// The relative volume error the default resolution stays below.
pub const VOLUME_RTOL: f64 = 1e-6;

/// A regular wave in the ship's frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RegularWave {
    /// Wave length λ (m).
    pub length_m: f64,
    /// Wave height H, crest to trough (m).
    pub height_m: f64,
    /// Heading β (deg): the direction of travel from the ship's course,
    /// toward port; 0 following, 180 head.
    pub heading_deg: f64,
}

impl RegularWave {
    /// A checked wave: λ > 0, H ≥ 0, H/λ ≤ 1/7, β in [0, 360), all finite.
    pub fn new(length_m: f64, height_m: f64, heading_deg: f64) -> Result<Self, WaveError> {
        let w = Self {
            length_m,
            height_m,
            heading_deg,
        };
        w.check()?;
        Ok(w)
    }

    /// Checks a wave built field by field (see [`RegularWave::new`]).
    pub fn check(&self) -> Result<(), WaveError> {
        for (name, value) in [
            ("length", self.length_m),
            ("height", self.height_m),
            ("heading", self.heading_deg),
        ] {
            if !value.is_finite() {
                return Err(WaveError::NotFinite { name, value });
            }
        }
        if self.length_m <= 0.0 {
            return Err(WaveError::Length(self.length_m));
        }
        if self.height_m < 0.0 {
            return Err(WaveError::Height(self.height_m));
        }
        // H = λ/7 as computed (100.0 / 7.0) is the limit, not past it.
        if self.height_m / self.length_m > BREAKING_STEEPNESS * (1.0 + 1e-12) {
            return Err(WaveError::Breaking {
                height_m: self.height_m,
                length_m: self.length_m,
            });
        }
        if !(0.0..360.0).contains(&self.heading_deg) {
            return Err(WaveError::Heading(self.heading_deg));
        }
        Ok(())
    }

    /// The wave number k = 2π/λ (rad/m).
    pub fn wavenumber(&self) -> f64 {
        std::f64::consts::TAU / self.length_m
    }

    /// The amplitude A = H/2 (m).
    pub fn amplitude(&self) -> f64 {
        0.5 * self.height_m
    }

    /// The elevation η = A·cos(k·(s − x_c)) at the along-wave coordinate s
    /// (m) with the crest at x_c (m): the exact sinusoid.
    pub fn elevation(&self, s: f64, crest_m: f64) -> f64 {
        self.amplitude() * (self.wavenumber() * (s - crest_m)).cos()
    }

    /// The unit horizontal direction of travel w = X̂·cos β + Ŷ·sin β in ship
    /// axes for the vertical `n` (unit).
    pub fn direction(&self, n: &Vec3) -> Vec3 {
        let (xh, yh) = Waterplane { n: *n, c: 0.0 }.frame();
        let (sb, cb) = self.heading_deg.to_radians().sin_cos();
        xh * cb + yh * sb
    }

    /// The piecewise-linear surface of M panels per wavelength over the
    /// mean plane `mean` (ship axes), crest at `crest_m`, with nodes at
    /// s_j = x_c + j·λ/M covering s in [s_lo, s_hi] (m, along w); x_c is
    /// first reduced to [0, λ) (the same wave). The nodes sample the
    /// sinusoid ([`SurfaceFit::Nodes`], the interpolant; the default fit of
    /// [`super::WaveOptions`] is [`SurfaceFit::Mean`], see
    /// [`RegularWave::surface_fitted`]).
    pub fn surface(
        &self,
        mean: &Waterplane,
        crest_m: f64,
        panels: usize,
        s_range: (f64, f64),
    ) -> PiecewiseSurface {
        self.surface_fitted(mean, crest_m, panels, s_range, SurfaceFit::Nodes)
    }

    /// [`RegularWave::surface`] with the nodes set by `fit`: ζ_j = γ·η(s_j)
    /// with γ = [`SurfaceFit::gain`] (1 for the interpolant).
    pub fn surface_fitted(
        &self,
        mean: &Waterplane,
        crest_m: f64,
        panels: usize,
        s_range: (f64, f64),
        fit: SurfaceFit,
    ) -> PiecewiseSurface {
        let w = self.direction(&mean.n);
        // The same wave: a crest within one wavelength of the origin.
        let crest_m = crest_m.rem_euclid(self.length_m);
        let ds = self.length_m / panels as f64;
        let j0 = ((s_range.0 - crest_m) / ds).floor() as i64 - 1;
        let j1 = ((s_range.1 - crest_m) / ds).ceil() as i64 + 1;
        let a = self.amplitude() * fit.gain(panels);
        let m = panels as i64;
        let zeta = (j0..=j1)
            .map(|j| {
                let phase = std::f64::consts::TAU * j.rem_euclid(m) as f64 / panels as f64;
                a * phase.cos()
            })
            .collect();
        PiecewiseSurface {
            n: mean.n,
            w,
            c: mean.c,
            s0: crest_m + j0 as f64 * ds,
            ds,
            zeta,
        }
    }
}

/// How the nodes of the piecewise-linear surface are set.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SurfaceFit {
    /// ζ_j = η(s_j): the interpolant of the sinusoid at the nodes. Its
    /// integrals converge to the sinusoid's at second order in 1/M (it lies
    /// below the crests and above the troughs by up to A·(1 − cos(π/M))).
    Nodes,
    /// ζ_j = γ·η(s_j) with γ = tan(h)/h, h = π/M: each strip's mean
    /// elevation is the sinusoid's mean over the strip (see
    /// [`SurfaceFit::gain`]), so the elevation error e = ζ − η has zero
    /// mean on every strip and the integrals over the cap converge at third
    /// order in 1/M (fourth where the cap's chord across the wave is
    /// smooth): [`default_panels_mean`] gives about eight times fewer panels
    /// than [`default_panels`] for the same 1e-6 of the volume. The default.
    #[default]
    Mean,
}

impl SurfaceFit {
    /// The gain γ on the node values A·cos(2πj/M).
    ///
    /// On a strip of phases θ_m ± h (h = π/M) the chord of γ·A·cos has the
    /// mean γ·A·(cos(θ_m − h) + cos(θ_m + h))/2 = γ·A·cos θ_m·cos h, and the
    /// sinusoid the mean A·(sin(θ_m + h) − sin(θ_m − h))/(2h)
    /// = A·cos θ_m·sin h/h: they agree on every strip, wherever the crest,
    /// for γ = tan(h)/h (≈ 1 + h²/3).
    pub fn gain(self, panels: usize) -> f64 {
        match self {
            Self::Nodes => 1.0,
            Self::Mean => {
                let h = std::f64::consts::PI / panels.max(3) as f64;
                h.tan() / h
            }
        }
    }

    /// A bound on the elevation error |ζ − η| over the surface, over the
    /// amplitude A, with h = π/M. [`SurfaceFit::Nodes`]: 1 − cos h (the
    /// chord's error at a strip's middle). [`SurfaceFit::Mean`]: √(a² + b²)
    /// with a = max(1 − sin h/h, (γ − 1)·cos h) and
    /// b = max((γ − 1)·sin h, h²·sin h/8), about h²/3, from this: at the
    /// phase θ_m + φ (|φ| ≤ h) of a strip, with the chord
    /// L = cos θ_m·cos h − (φ/h)·sin θ_m·sin h,
    ///
    ///   e/A = γL − cos(θ_m + φ) = cos θ_m·(γ cos h − cos φ)
    ///         − sin θ_m·(γ·(φ/h)·sin h − sin φ),
    ///
    /// so |e|/A ≤ √(a² + b²) by Cauchy–Schwarz, a and b bounding the two
    /// brackets: the first is linear in cos φ ∈ [cos h, 1], so it is largest
    /// at an end, 1 − sin h/h or (γ − 1)·cos h; the second is odd in φ and,
    /// on [0, h], convex (−sin φ is), from 0 to (γ − 1)·sin h, and above the
    /// chord of sin less sin itself, ≥ −h²·sin h/8.
    pub fn max_error(self, panels: usize) -> f64 {
        let h = std::f64::consts::PI / panels.max(3) as f64;
        match self {
            Self::Nodes => 1.0 - h.cos(),
            Self::Mean => {
                let g = self.gain(panels);
                let (sh, ch) = h.sin_cos();
                let a = (1.0 - sh / h).max((g - 1.0) * ch);
                let b = ((g - 1.0) * sh).max(h * h * sh / 8.0);
                a.hypot(b)
            }
        }
    }
}

/// The default panels per wavelength M of [`SurfaceFit::Mean`]: a multiple
/// of 4, at least 16, the least with
///
///   A·ε(M)·(λ/M)·2W ≤ [`VOLUME_RTOL`]·V,  ε = [`SurfaceFit::max_error`],
///
/// from this bound. To first order in the elevation error e = ζ − η the
/// volume errs by ∬ e dA over the cap's horizontal projection, that is by
/// ∫ e(s)·b(s) ds with b(s) the projection's chord across the wave at s.
/// Each strip (width Δ = λ/M) has ∫ e = 0, so its share is
/// ∫ e·(b − b̄) ≤ max|e|·Δ·osc(b) with b̄ the strip's mean chord and osc(b)
/// its oscillation there; summed over the strips, at most
/// max|e|·Δ·TV(b), and a chord that rises and falls once (a waterplane
/// whose breadth across the wave has one maximum, even with a transom's
/// jump) has TV(b) = 2·max b ≤ 2W, W the hull's width across the wave
/// (`width_m`, see [`crate::Hull::wave_width`]). The bound is third order
/// in 1/M (an end's partial strip); where b is smooth the errors cancel
/// further and the actual error is smaller still.
pub fn default_panels_mean(amplitude_m: f64, length_m: f64, width_m: f64, volume_m3: f64) -> usize {
    if !(amplitude_m > 0.0 && length_m > 0.0 && width_m > 0.0 && volume_m3 > 0.0) {
        return 16;
    }
    let fit = SurfaceFit::Mean;
    let err = |m: usize| amplitude_m * fit.max_error(m) * length_m / m as f64 * 2.0 * width_m;
    // ε ≈ (π/M)²/3: the cube root as a start, then up by fours.
    let rough = (2.0 / 3.0 * std::f64::consts::PI.powi(2) * amplitude_m * length_m * width_m
        / (VOLUME_RTOL * volume_m3))
        .cbrt();
    let mut m = ((0.9 * rough) as usize).clamp(16, 1_000_000).div_ceil(4) * 4;
    while m < 1_000_000 && err(m) > VOLUME_RTOL * volume_m3 {
        m += 4;
    }
    m
}

/// The default number of panels per wavelength M: a multiple of 4 (so that
/// crests, troughs and the quarter points are nodes), at least 16, with
///
///   M ≥ π·√(A / (2·ε·T_e)),  ε = [`VOLUME_RTOL`], T_e = V/A_WL,
///
/// from this bound: the linear interpolant of A·cos at nodes 2π/M apart in
/// phase errs by at most A·(1 − cos(π/M)) ≤ A·π²/(2M²) anywhere, so the
/// volume under it errs by at most that times the waterplane's (horizontal)
/// area A_WL, that is by A·π²/(2M²)·A_WL/V of the volume V; with T_e the
/// mean draught V/A_WL, M as above keeps it below ε. (Over a whole
/// wavelength the errors partly cancel, so the actual error is smaller.)
pub fn default_panels(amplitude_m: f64, mean_draught_m: f64) -> usize {
    if !(amplitude_m > 0.0 && mean_draught_m > 0.0) {
        return 16;
    }
    let m = std::f64::consts::PI * (amplitude_m / (2.0 * VOLUME_RTOL * mean_draught_m)).sqrt();
    let m = (m.ceil() as usize).clamp(16, 1_000_000);
    m.div_ceil(4) * 4
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_waves_are_typed_errors() {
        assert_eq!(RegularWave::new(0.0, 1.0, 0.0), Err(WaveError::Length(0.0)));
        assert_eq!(
            RegularWave::new(-5.0, 1.0, 0.0),
            Err(WaveError::Length(-5.0))
        );
        assert_eq!(
            RegularWave::new(100.0, -1.0, 0.0),
            Err(WaveError::Height(-1.0))
        );
        assert!(matches!(
            RegularWave::new(70.0, 10.01, 0.0),
            Err(WaveError::Breaking { .. })
        ));
        assert!(
            RegularWave::new(70.0, 10.0, 0.0).is_ok(),
            "H/λ = 1/7 exactly"
        );
        assert_eq!(
            RegularWave::new(100.0, 1.0, 360.0),
            Err(WaveError::Heading(360.0))
        );
        assert_eq!(
            RegularWave::new(100.0, 1.0, -1.0),
            Err(WaveError::Heading(-1.0))
        );
        assert!(matches!(
            RegularWave::new(f64::NAN, 1.0, 0.0),
            Err(WaveError::NotFinite { name: "length", .. })
        ));
        assert!(matches!(
            RegularWave::new(100.0, f64::INFINITY, 0.0),
            Err(WaveError::NotFinite { name: "height", .. })
        ));
        assert!(matches!(
            RegularWave::new(100.0, 1.0, f64::NAN),
            Err(WaveError::NotFinite {
                name: "heading",
                ..
            })
        ));
    }

    #[test]
    fn heading_conventions() {
        let n = Vec3::z();
        let w = |b: f64| RegularWave::new(100.0, 1.0, b).unwrap().direction(&n);
        assert!((w(0.0) - Vec3::x()).norm() < 1e-15, "following: along +x");
        assert!((w(180.0) + Vec3::x()).norm() < 1e-15, "head: along −x");
        assert!((w(90.0) - Vec3::y()).norm() < 1e-15, "travelling to port");
    }

    #[test]
    fn nodes_sample_the_sinusoid_at_its_phases() {
        let wave = RegularWave::new(80.0, 4.0, 30.0).unwrap();
        let mean = Waterplane::from_draft_heel_trim(3.0, 10.0, 1.0).unwrap();
        let s = wave.surface(&mean, 7.5, 32, (-50.0, 50.0));
        assert!(s.s0 <= -50.0 && s.s0 + s.ds * (s.zeta.len() - 1) as f64 >= 50.0);
        for (j, z) in s.zeta.iter().enumerate() {
            let sj = s.s0 + s.ds * j as f64;
            assert!((z - wave.elevation(sj, 7.5)).abs() < 1e-12);
        }
        assert_eq!(default_panels(0.0, 1.0), 16);
        let m = default_panels(2.0, 5.0);
        assert_eq!(m % 4, 0);
        let bound = 2.0 * (1.0 - (std::f64::consts::PI / m as f64).cos()) / 5.0;
        assert!(bound <= VOLUME_RTOL, "{bound}");
    }
}
