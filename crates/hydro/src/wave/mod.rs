//! The hull in a regular wave: the submerged part under a wave surface, the
//! balance in heave and pitch at each heel and crest position, GZ on the
//! crest and in the trough, GM over a wave passage, the GZ surface
//! GZ(φ, x_c) and the Grim effective wave of an irregular sea.
//!
//! # Conventions
//!
//! - **Earth frame at the ship.** At an orientation whose vertical (the calm
//!   waterplane normal, out of the water) is `n` in ship axes, the
//!   horizontal axes are X̂ = ship x projected on the horizontal (the ship's
//!   course) and Ŷ = n × X̂ (to port when upright): the frame
//!   (ξ, η) of [`crate::Waterplane::frame`]. A point p of the ship has
//!   X = X̂·p, Y = Ŷ·p, Z = n·p; the ship origin is at X = Y = 0.
//! - **Heading β** (deg at the interface, in [0°, 360°)) is the direction in
//!   which the wave *travels*, measured from the ship's course X̂ toward
//!   port (anticlockwise seen from above): w = X̂·cos β + Ŷ·sin β.
//!   β = 0° is a following sea (the waves travel the way the ship heads),
//!   β = 180° a head sea, β = 90° a beam sea travelling to port (coming from
//!   starboard).
//! - **Surface.** With s = w·p the along-wave coordinate, k = 2π/λ and the
//!   amplitude A = H/2, the surface is Z = c + η(s),
//!   η = A·cos(k·(X·cos β + Y·sin β) − k·x_c) = A·cos(k·(s − x_c)):
//!   c is the mean level (the plane n·p = c is the calm-water plane of the
//!   same orientation) and x_c the position of a crest along the wave's
//!   direction of travel, from the ship origin: x_c = 0 is the crest
//!   amidships, x_c = λ/2 the trough amidships (for β = 180° a crest at
//!   x_c lies at ship x = −x_c).
//! - **Pressure.** Quasi-static Froude–Krylov: by default the pressure is
//!   hydrostatic below the local surface, p = ρg·(c + η(s) − Z), with no
//!   Smith correction. The buoyancy is then taken as ρg·V upward through
//!   the centre B of the volume V under the surface; the horizontal
//!   Froude–Krylov force ρg·∫∇η dV and its moment are neglected, as in the
//!   static-wave ("hydrostatic") approach of the IMO second-generation
//!   criteria. [`WaveOptions::smith`] applies the Smith correction: the
//!   linear wave's pressure ρg·(d − η·(1 − e^{−kd})) at the depth d below
//!   the local surface (its dynamic part decays as e^{−kd}; the buoyancy
//!   is the vertical force ρg·∫(1 − kη·e^{−kd}) dV through its weighted
//!   centre, exact up to a degree-5 quadrature on each wet piece: see
//!   [`crate::Hull::submerged_under_smith`]).
//! - **Resolution.** η is replaced by a piecewise-linear surface on the
//!   phase grid s_j = x_c + j·λ/M (M panels per wavelength, node values
//!   γ·A·cos(2πj/M)), a continuous ruled surface of planar strips, under
//!   which volume and centre are exact ([`submerged`], the fast kernel in
//!   [`fast`]). By default ([`SurfaceFit::Mean`], [`WaveOptions::fit`]) the
//!   nodes are scaled (γ = tan(h)/h, h = π/M) so that each strip's mean
//!   elevation is the sinusoid's: volume and centre converge to the
//!   sinusoid's at third order in 1/M (fourth on smooth waterplanes), and
//!   the default M ([`surface::default_panels_mean`]) bounds the volume
//!   error by 1e-6 of the volume. [`SurfaceFit::Nodes`] is the
//!   interpolant (γ = 1): second order, its default M
//!   ([`surface::default_panels`]) about eight times larger for the same
//!   bound, with more strip pieces.
//! - **Calm limit.** H = 0 dispatches to the calm-water code path: the
//!   results are the calm ones bit for bit.
//! - Tanks' liquids stay as in calm water (their free surfaces stay normal to
//!   `n`; they do not see the wave).

//!
//! # Entry points
//!
//! - [`RegularWave::new`]`(λ, H, β)`, checked ([`WaveError`]); [`WaveOptions`]
//!   (the fit, default [`SurfaceFit::Mean`]; panels per wavelength, default
//!   [`surface::default_panels_mean`]; the
//!   balance's solver, Newton by default, Krylov–Dargnies about 5× faster).
//! - [`crate::Hull::submerged_in_wave`]: V, B and the projected waterplane
//!   under the wave about a mean plane; [`crate::Hull::submerged_under`] for
//!   any [`PiecewiseSurface`].
//! - [`crate::Hull::gz_in_wave`] (any x_c), [`crate::Hull::gz_on_crest`],
//!   [`crate::Hull::gz_in_trough`]: free-trim GZ curves
//!   ([`crate::FreeTrimCurve`]; the angle of vanishing stability in its
//!   summary).
//! - [`crate::Hull::gm_in_wave`]: GM_T over a wave passage ([`WaveGm`]).
//! - [`crate::Hull::gz_surface`]: GZ(φ, x_c) as plain arrays ([`GzSurface`]).
//! - [`grim_effective_wave`], [`grim_effective_wave_fn`], [`grim_transfer`]:
//!   Grim's effective wave of an irregular sea ([`GrimWave`]).

pub mod balance;
pub mod fast;
pub mod grim;
pub mod gz_surface;
pub mod submerged;
pub mod surface;
#[cfg(test)]
mod tests;

pub use balance::WaveOptions;
pub use grim::{GrimWave, grim_effective_wave, grim_effective_wave_fn, grim_transfer};
pub use gz_surface::{GzSurface, WaveGm};
pub use submerged::PiecewiseSurface;
pub use surface::{RegularWave, SurfaceFit};

pub use crate::error::WaveError;
