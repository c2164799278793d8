//! Irregular beam seas: sea spectra, the forcing spectrum of the scaled
//! roll equation, random realisations of it, Monte Carlo capsize rates, the
//! split-time method for rare capsizes and the random Melnikov flux.
//!
//! # The convention (one-sided spectra, per unit frequency)
//!
//! Every spectrum here is **one-sided**: a variance density over positive
//! frequencies only, with the variance its integral.
//!
//! - A sea spectrum S(ω) ([`spectrum`]) is per unit circular frequency ω
//!   (rad/s), in m²·s/rad: the elevation variance is m0 = ∫₀^∞ S dω =
//!   Hs²/16.
//! - The wave-slope spectrum ([`forcing::slope_density`]) is
//!   S_α(ω) = r(ω)²·(ω²/g)²·S(ω) in rad²·s/rad: the effective slope of a
//!   component of amplitude a is Ak = r·k·a with k = ω²/g (beam seas, deep
//!   water), r the effective wave-slope coefficient (1 by default).
//! - The forcing spectrum S_F(Ω) of the scaled equation
//!   ẍ + D(ẋ) + R(x) = B + F(τ) ([`forcing::ForcingSpectrum`]) is per unit
//!   Ω = ω/ω0, dimensionless: Var F = ∫₀^∞ S_F dΩ. Derived from a sea, each
//!   component is scaled exactly as the regular wave
//!   ([`crate::ship::forcing`]): F_j = Ak_j·Ω_j²/φ_v, so with
//!   a_j = √(2·S(ω_j)·Δω) and Δω = ω0·ΔΩ,
//!
//!   ```text
//!   S_F(Ω) = ω0 · (Ω²/φ_v)² · S_α(ω0·Ω)
//!   ```
//!
//!   It may also be given directly as a table or a flat band.
//! - A realisation ([`realisation`]) is F(τ) = Σ_j A_j cos(Ω_j τ + ψ_j) with
//!   A_j = √(2·S_F(Ω_j)·ΔΩ), so that Var F = Σ A_j²/2 ≈ ∫ S_F dΩ over the
//!   band.
//!
//! The forcing spectrum derived from a sea grows as Ω³ at high frequency
//! (Ω⁸·ω⁻⁵): the small-ship excitation F = Ak·Ω²/φ_v of [SCT] is a model of
//! the resonant band, and every realisation and every spectral integral is
//! taken over a finite band [Ω_lo, Ω_hi], reported with the result.
//!
//! The modules: [`spectrum`] (sea spectra and their moments), [`forcing`]
//! (slope and forcing spectra), [`realisation`] (random phases, jittered
//! frequencies, rotating phasors), [`synthesis`] (the excitation as an FFT
//! record on the half-step grid, also an [`split_time::Excitation`]),
//! [`monte_carlo`] (many realisations in
//! SIMD lanes, capsize and upcrossing statistics), [`stats`] (Poisson
//! intervals, Rice's formula, the linear response), [`flux`] (the random
//! Melnikov function and its phase-space flux, a screening estimate),
//! [`evt`] (generalised Pareto tails) and [`split_time`] (rare capsizes from
//! upcrossings of an intermediate angle) and [`wind`] (the wind tied to
//! Hs, the Davenport gust spectrum and its forcing, added to the wave's by
//! [`ForcingSpectrum::with_gusts`]; the mean heel is the model's bias B).

//! # For a front end
//!
//! 1. A sea: [`SeaSpectrum::bretschneider_tz`] / [`SeaSpectrum::bretschneider_t1`] /
//!    [`SeaSpectrum::pierson_moskowitz_hs`] / [`SeaSpectrum::pierson_moskowitz_wind`] /
//!    [`SeaSpectrum::jonswap`] / [`SeaSpectrum::tabulated`] (the CSV is
//!    read by the caller); [`SeaSpectrum::moments`] for m0…m4, Tz, T1, Tp.
//! 2. The forcing: [`ForcingSpectrum::from_sea`] (with ω0, φ_v and
//!    [`SlopeCoefficient::constant`] or [`SlopeCoefficient::table`]), or
//!    [`ForcingSpectrum::table`] / [`ForcingSpectrum::band`];
//!    [`ForcingSpectrum::default_band`] for the realisations' band.
//! 3. [`RealisationOptions::new`] (N, band; then `amplitudes`, `seed`),
//!    [`MonteCarloOptions::new`] (realisations, exposure per realisation in
//!    natural periods; then `levels`, `start`, `bounds`, `omega0_rad_s`,
//!    `transient_periods`, `steps_per_period`, `first`, `batch`,
//!    `synthesis`: [`Synthesis::Fft`] (the default: one FFT record per
//!    realisation on the half-step grid, the frequencies rounded to the
//!    record's grid, several times faster; [`synthesis`]) or
//!    [`Synthesis::Phasors`] (exact)).
//! 4. [`monte_carlo::run`] with the model (its own F = 0), an optional
//!    cancel flag and progress callback; the [`MonteCarloResult`] is serde
//!    (`capsize`, `capsize_per_hour`, `variance`, `upcrossings`, maxima,
//!    `times_to_capsize`, `records`); [`MonteCarloResult::capsize_probability`]
//!    or [`RateEstimate::probability_within`] for P(capsize in T).
//! 5. A sample time history: [`Realisation::draw`] then
//!    [`monte_carlo::trajectory`] (bitwise the lane's own trajectory).
//! 6. Linear references: [`forcing::ForcingSpectrum::integrate`] with
//!    [`stats::linear_gain_squared`], and [`stats::rice_rate`].

pub mod evt;
pub mod flux;
pub mod forcing;
pub mod monte_carlo;
pub mod realisation;
pub mod spectrum;
pub mod split_time;
pub mod stats;
pub mod synthesis;
pub mod trajectory;
pub mod wind;

pub use forcing::{ForcingSpectrum, SlopeCoefficient};
pub use monte_carlo::{MonteCarloOptions, MonteCarloResult, Start};
pub use realisation::{Amplitudes, Realisation, RealisationOptions};
pub use spectrum::{SeaSpectrum, SpectralMoments};
pub use stats::{Estimate, RateEstimate};
pub use synthesis::{SampledRecord, Synthesis};
