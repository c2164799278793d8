//! The linear roll response of a ship lying beam-on to irregular seas (and
//! wind gusts): the one piece that Level 2 of the dead ship condition and
//! Level 2 of excessive acceleration share.
//!
//! The roll equation, linearised about the mean heel φ_S, in radians:
//!
//! ```text
//! φ̈ + 2ζω0·φ̇ + ω0²·φ = ω0²·(α(t) + δl(t)/GM)
//! ```
//!
//! with ω0 = 2π/T_φ, α(t) the effective wave slope (the wave slope k·ζ_w
//! times the Froude–Krylov coefficient r(ω) of the hull itself,
//! [`capsize_hydro::froude_krylov::effective_wave_slope`]) and δl(t) the
//! fluctuation of the wind heeling lever under the gusts, linearised as
//! δl = 2·l_w·u/U (the lever goes as U²; [`capsize_roll::seas::wind`]). The
//! forcing's one-sided spectrum is
//!
//! ```text
//! S_F(ω) = ω0⁴·[ r(ω)²·(ω²/g)²·S_ζζ(ω) + (2·l_w/(U·GM))²·S_u(ω) ]
//! ```
//!
//! (S_ζζ the Bretschneider spectrum of the cell, S_u Davenport's gusts), and
//! the roll's S_φφ(ω) = |H(ω)|²·S_F(ω), |H|² = 1/((ω0² − ω²)² + (2ζω0ω)²)
//! ([`capsize_roll::seas::stats::linear_gain_squared`]). Spectra are
//! one-sided, per rad/s. The damping ζ is the
//! simplified Ikeda equivalent linear damping ([`capsize_roll::ikeda`]) at
//! the roll frequency ω0 and the amplitude φ_a = 2σ_φ (the significant
//! amplitude of a narrow-band response), iterated to a fixed point
//! ([`equivalent_response`]). Where the simplified Ikeda method refuses the
//! hull (an input outside its regression, or a damping that is not
//! positive, as on a box's C_B = 1), the ship file's own `[roll] damping`
//! is used as the equivalent linear damping instead, and the level says so
//! ([`LinearDamping`]).
//!
//! Sources: the structure (effective wave slope spectrum, Davenport gusts,
//! equivalent linear Ikeda damping, spectral moments) follows Level 2 of
//! the dead ship condition of MSC.1/Circ.1627 as recalled; the amplitude at
//! which the damping is linearised (2σ_φ) is this module's choice, not
//! checked against the Circular's text.
//!
//! The spectra are sampled on one fixed frequency grid ([`Grid`]) and
//! integrated by the trapezoidal rule; r(ω) is computed from the mesh at
//! [`R_NODES`] frequencies and interpolated by piecewise-cubic Hermite
//! polynomials in between (it is smooth in ω; on the trial ship 40 nodes
//! give excessive acceleration's Level 2 index within 0.1% of 120 nodes').
//! What lies outside [`OMEGA_MIN`, `OMEGA_MAX`] is not counted: for the
//! roll it is negligible (the gain falls as ω⁻⁴ above ω0), for the lateral
//! acceleration, weighted by (g + h_r·ω²)², the sea's ω⁻¹ tail of the
//! slope beyond 4 rad/s (waves shorter than 4 m, r(ω) small) is left out.

use super::{Context, G};
use crate::error::Result;
use capsize_hydro::math::Vec3;
use rayon::prelude::*;

/// The lowest frequency of the grid (rad/s).
pub const OMEGA_MIN: f64 = 0.05;
/// The highest frequency of the grid (rad/s).
pub const OMEGA_MAX: f64 = 4.0;
/// The grid's intervals.
pub const STEPS: usize = 8000;
/// The frequencies at which r(ω) is computed from the mesh.
pub const R_NODES: usize = 40;

/// The amplitude-dependent damping's fixed-point iteration: at most this
/// many steps, to a relative change of ζ below [`ZETA_TOL`].
pub const MAX_ITERATIONS: usize = 60;
/// The iteration's tolerance on ζ (relative).
pub const ZETA_TOL: f64 = 1e-9;

/// A uniform frequency grid with the effective wave slope coefficient r(ω)
/// on it.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    /// ω (rad/s), increasing, uniform.
    pub omega: Vec<f64>,
    /// r(ω) at each ω.
    pub r: Vec<f64>,
}

impl Grid {
    /// The grid of [`OMEGA_MIN`]..[`OMEGA_MAX`] in [`STEPS`] intervals with
    /// r(ω) given by `r`.
    pub fn new(r: impl Fn(f64) -> f64) -> Self {
        let omega: Vec<f64> = (0..=STEPS)
            .map(|i| OMEGA_MIN + (OMEGA_MAX - OMEGA_MIN) * i as f64 / STEPS as f64)
            .collect();
        let r = omega.iter().map(|&w| r(w)).collect();
        Self { omega, r }
    }

    /// The grid of the ship of `ctx` at its upright equilibrium: r(ω) from
    /// the Froude–Krylov moment over its wetted mesh.
    pub fn of_ship(ctx: &Context) -> Result<Self> {
        let hull = ctx.hull();
        let load = ctx.ship.hydro_loading()?;
        let up = hull.upright(&load, ctx.ship.rho)?;
        let n = Vec3::from(up.normal);
        let plane = capsize_hydro::Waterplane::new(n, Vec3::from(up.cof_m).dot(&n))?;
        let nodes: Vec<f64> = (0..R_NODES)
            .map(|i| OMEGA_MIN + (OMEGA_MAX - OMEGA_MIN) * i as f64 / (R_NODES - 1) as f64)
            .collect();
        // One frequency per task (each clips the whole mesh), collected in
        // order.
        let r: Vec<f64> = nodes
            .par_iter()
            .map(|&w| {
                capsize_hydro::froude_krylov::effective_wave_slope(
                    hull,
                    &plane,
                    &load.g,
                    ctx.particulars.gm_m,
                    &[w],
                )
                .map(|c| c[0].r)
            })
            .collect::<capsize_hydro::Result<Vec<f64>>>()?;
        // r(ω) is smooth: the piecewise-cubic Hermite interpolant of the
        // GZ curves ([`capsize_hydro::gz::hermite_at`]) through the nodes.
        let m = capsize_hydro::gz::hermite_slopes(&nodes, &r);
        Ok(Self::new(|w| {
            capsize_hydro::gz::hermite_at(&nodes, &r, &m, w.clamp(OMEGA_MIN, OMEGA_MAX)).max(0.0)
        }))
    }

    /// ∫ f dω over the grid by the trapezoidal rule, f sampled at the grid's
    /// ω.
    pub fn integrate(&self, f: &[f64]) -> f64 {
        let h = (OMEGA_MAX - OMEGA_MIN) / STEPS as f64;
        let n = f.len();
        let inner: f64 = f[1..n - 1].iter().sum();
        h * (inner + 0.5 * (f[0] + f[n - 1]))
    }

    /// S_αα(ω) = r(ω)²·(ω²/g)²·S_ζζ(ω), the effective wave slope spectrum
    /// of the Bretschneider sea (Hs, Tz) (rad²·s).
    pub fn wave_slope_spectrum(&self, hs_m: f64, tz_s: f64) -> Result<Vec<f64>> {
        let sea = capsize_roll::seas::SeaSpectrum::bretschneider_tz(hs_m, tz_s)?;
        Ok(self
            .omega
            .iter()
            .zip(&self.r)
            .map(|(&w, &r)| {
                let k = w * w / G;
                r * r * k * k * sea.density(w)
            })
            .collect())
    }

    /// The spectrum of δl/GM (rad²·s) under Davenport's gusts of a mean
    /// wind U (m/s, at 10 m) with drag coefficient κ, for a mean wind lever
    /// l_w (m): (2·l_w/(U·GM))²·S_u(ω).
    pub fn gust_spectrum(&self, u_m_s: f64, kappa: f64, lw_m: f64, gm_m: f64) -> Result<Vec<f64>> {
        let d = capsize_roll::seas::wind::Davenport::new(u_m_s, kappa)?;
        let k = 2.0 * lw_m / (u_m_s * gm_m);
        Ok(self.omega.iter().map(|&w| k * k * d.density(w)).collect())
    }
}

/// The spectral moments of a roll response.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Moments {
    /// m0 = σ_φ² (rad²).
    pub m0: f64,
    /// m2 (rad²/s²).
    pub m2: f64,
}

impl Moments {
    /// σ_φ (rad).
    pub fn sigma(&self) -> f64 {
        self.m0.sqrt()
    }

    /// The mean zero-upcrossing period T_z,φ = 2π·√(m0/m2) (s).
    pub fn tz(&self) -> f64 {
        std::f64::consts::TAU * (self.m0 / self.m2).sqrt()
    }
}

/// S_φφ(ω) = |H(ω)|²·ω0⁴·S(ω) for the excitation spectrum `s` (of the
/// equivalent slope α + δl/GM, rad²·s) on `grid`.
pub fn response_spectrum(grid: &Grid, s: &[f64], omega0: f64, zeta: f64) -> Vec<f64> {
    let w4 = omega0.powi(4);
    grid.omega
        .iter()
        .zip(s)
        .map(|(&w, &s)| {
            w4 * s
                * capsize_roll::seas::stats::linear_gain_squared(
                    w,
                    2.0 * zeta * omega0,
                    omega0 * omega0,
                )
        })
        .collect()
}

/// The moments m0, m2 of the response to `s` (see [`response_spectrum`]).
pub fn response_moments(grid: &Grid, s: &[f64], omega0: f64, zeta: f64) -> Moments {
    let phi = response_spectrum(grid, s, omega0, zeta);
    let w2: Vec<f64> = phi
        .iter()
        .zip(&grid.omega)
        .map(|(p, w)| p * w * w)
        .collect();
    Moments {
        m0: grid.integrate(&phi),
        m2: grid.integrate(&w2),
    }
}

/// The response with the amplitude-dependent damping ζ(φ_a) (φ_a in deg)
/// at its fixed point φ_a = 2σ_φ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Response {
    /// The moments.
    pub moments: Moments,
    /// The equivalent linear ζ at the fixed point.
    pub zeta: f64,
    /// The amplitude φ_a = 2σ_φ (deg) it was linearised at.
    pub amplitude_deg: f64,
    /// The iterations taken.
    pub iterations: usize,
}

/// The least amplitude the damping is linearised at (deg): Ikeda's
/// formulas need φ_a > 0.
pub const MIN_AMPLITUDE_DEG: f64 = 0.01;

/// Iterates ζ = damping(φ_a), φ_a = 2σ_φ(ζ) from φ_a = 10° to a fixed
/// point; the reason in words when the damping cannot be computed (an
/// input outside what the method takes), is not positive or does not
/// settle.
pub fn equivalent_response(
    grid: &Grid,
    s: &[f64],
    omega0: f64,
    damping: impl Fn(f64) -> std::result::Result<f64, String>,
) -> std::result::Result<Response, String> {
    let mut amplitude = 10.0;
    let mut zeta = damping(amplitude)?;
    for it in 1..=MAX_ITERATIONS {
        if let Some(r) = not_positive(zeta, amplitude) {
            return Err(r);
        }
        let m = response_moments(grid, s, omega0, zeta);
        amplitude = (2.0 * m.sigma().to_degrees()).max(MIN_AMPLITUDE_DEG);
        // Damped: the eddy terms grow with φ_a and ζ with them, which can
        // overshoot; the average of old and new settles.
        let new = damping(amplitude)?;
        if let Some(r) = not_positive(new, amplitude) {
            return Err(r);
        }
        let next = 0.5 * (zeta + new);
        if (next - zeta).abs() <= ZETA_TOL * zeta {
            let moments = response_moments(grid, s, omega0, next);
            return Ok(Response {
                moments,
                zeta: next,
                amplitude_deg: (2.0 * moments.sigma().to_degrees()).max(MIN_AMPLITUDE_DEG),
                iterations: it,
            });
        }
        zeta = next;
    }
    Err(format!(
        "the equivalent linear damping did not settle in {MAX_ITERATIONS} iterations (ζ = {zeta:.6}, φ_a = {amplitude:.3}°)"
    ))
}

fn not_positive(zeta: f64, amplitude_deg: f64) -> Option<String> {
    (!(zeta.is_finite() && zeta > 0.0)).then(|| {
        format!(
            "the simplified Ikeda damping is not positive (ζ = {zeta:.5} at φ_a = {amplitude_deg:.2}°): the ship lies outside the method's range"
        )
    })
}

/// The simplified Ikeda equivalent linear damping ratio ζ of the ship of
/// `ctx` at roll amplitude φ_a (deg) and frequency ω0 (rad/s):
/// ζ = B44·ω0/(2·Δ·g·GM) (the inertia I = Δ·g·GM/ω0², added inertia
/// included, from the ship's T_φ). The method's refusal of an input (C_B
/// above 1 with the deck edge under water, …) is returned in words.
pub fn ikeda_zeta(
    ctx: &Context,
    amplitude_deg: f64,
    omega0: f64,
) -> std::result::Result<f64, String> {
    let p = &ctx.particulars;
    let inputs = p.ikeda_inputs(
        ctx.file.bilge_keels.as_ref(),
        amplitude_deg,
        omega0,
        ctx.ship.rho,
    );
    let d = capsize_roll::ikeda::simplified_ikeda(&inputs)
        .map_err(|e| format!("the simplified Ikeda damping cannot be computed: {e}"))?;
    let b44 = d.total * d.scale_n_m_s;
    Ok(b44 * omega0 / (2.0 * p.displacement_t * 1e3 * G * p.gm_m))
}

/// Where a Level 2 roll spectrum's equivalent linear damping comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LinearDamping {
    /// The simplified Ikeda method, linearised at each amplitude
    /// ([`ikeda_zeta`]).
    Ikeda,
    /// The ship file's own `[roll] damping` ([`given_zeta`]), because the
    /// simplified Ikeda method refused the hull.
    File(capsize_roll::ship::RollDamping),
}

impl LinearDamping {
    /// `run` with the simplified Ikeda method's damping; where it cannot
    /// be assessed with it (the method refuses an input, its damping is not
    /// positive or does not settle at some amplitude: the reason `r`),
    /// `run` again with the ship file's own `[roll] damping` (a ζ, an
    /// extinction curve or b1, b2; not `kind = "ikeda"`), with the note
    /// "damping: the file's …, because Ikeda refused: r". The reason in
    /// words when the file has no damping of its own either.
    #[allow(clippy::type_complexity)]
    pub fn with_fallback<T>(
        ctx: &Context,
        run: impl Fn(&Self) -> Result<std::result::Result<T, String>>,
    ) -> Result<std::result::Result<(T, Self, Option<String>), String>> {
        let refusal = match run(&Self::Ikeda)? {
            Ok(t) => return Ok(Ok((t, Self::Ikeda, None))),
            Err(r) => r,
        };
        let given = matches!(
            ctx.file.roll.as_ref().map(|r| &r.damping),
            Some(crate::ship_file::DampingSpec::Given(_))
        );
        let Some(roll) = ctx.ship.roll.filter(|_| given) else {
            return Ok(Err(format!(
                "{refusal}; the ship file gives no damping of its own ([roll] damping as a zeta, an extinction curve or b1, b2) to fall back on"
            )));
        };
        let d = Self::File(roll.damping);
        let note = format!(
            "damping: the file's {}, because Ikeda refused: {refusal}",
            damping_words(&roll.damping)
        );
        Ok(run(&d)?.map(|t| (t, d, Some(note))))
    }

    /// The equivalent linear ζ at roll amplitude φ_a (deg) and ω0 (rad/s).
    pub fn zeta(
        &self,
        ctx: &Context,
        amplitude_deg: f64,
        omega0: f64,
    ) -> std::result::Result<f64, String> {
        match self {
            Self::Ikeda => ikeda_zeta(ctx, amplitude_deg, omega0),
            Self::File(d) => given_zeta(ctx, d, amplitude_deg, omega0),
        }
    }

    /// Whose damping, in a word or two, for the intermediates.
    pub fn words(&self) -> &'static str {
        match self {
            Self::Ikeda => "Ikeda",
            Self::File(_) => "the ship file's",
        }
    }
}

/// A given damping in words: "ζ = 0.05", "b1 = …, b2 = …".
fn damping_words(d: &capsize_roll::ship::RollDamping) -> String {
    match *d {
        capsize_roll::ship::RollDamping::Zeta { zeta, d2, d3 } if d2 == 0.0 && d3 == 0.0 => {
            format!("ζ = {zeta}")
        }
        capsize_roll::ship::RollDamping::Zeta { zeta, d2, d3 } => {
            format!("ζ = {zeta}, d2 = {d2}, d3 = {d3}")
        }
        capsize_roll::ship::RollDamping::Extinction { a, b_per_deg } => {
            format!("extinction curve a = {a}, b = {b_per_deg} 1/deg")
        }
        capsize_roll::ship::RollDamping::Dimensional { b1, b2 } => {
            format!("b1 = {b1} N·m·s/rad, b2 = {b2} N·m·s²/rad²")
        }
    }
}

/// The equivalent linear damping ratio ζ of a given roll damping `d` of the
/// ship of `ctx` at roll amplitude φ_a (deg) and frequency ω0 (rad/s), by
/// equal energy dissipated per cycle of φ = φ_a·cos ω0t (∫|sin|³ = 8/3 and
/// ∫sin⁴ = 3π/4 over a period, against π for the linear term):
///
/// - `zeta` (scaled, x = φ/φ_v, τ = ω0·t): 2ζ_eq = 2ζ + (8/3π)·d2·a + (3/4)·d3·a²,
///   a = φ_a/φ_v (φ_v of the ship's restoring curve, only when d2 or d3 ≠ 0);
/// - `dimensional`: B_eq = b1 + (8/3π)·ω0·φ_a·b2 and ζ = B_eq·ω0/(2·Δ·g·GM)
///   (as [`ikeda_zeta`]);
/// - `extinction` Δφ = a·φ_m + b·φ_m² (deg): a linear damping has
///   Δφ = π·ζ·φ_m per half swing, so ζ_eq = (a + b·φ_a)/π.
pub fn given_zeta(
    ctx: &Context,
    d: &capsize_roll::ship::RollDamping,
    amplitude_deg: f64,
    omega0: f64,
) -> std::result::Result<f64, String> {
    use capsize_roll::ship::RollDamping as D;
    use std::f64::consts::PI;
    let p = &ctx.particulars;
    let phi_a = amplitude_deg.to_radians();
    let z = match *d {
        D::Zeta { zeta, d2, d3 } if d2 == 0.0 && d3 == 0.0 => zeta,
        D::Zeta { zeta, d2, d3 } => {
            let phi_v = ctx
                .ship
                .restoring(crate::ship::DEFAULT_AXIS)
                .map_err(|e| {
                    format!("the file's damping d2, d3 need the restoring curve's φ_v: {e}")
                })?
                .curve
                .phi_v;
            let a = phi_a / phi_v;
            zeta + 0.5 * (8.0 / (3.0 * PI) * d2 * a + 0.75 * d3 * a * a)
        }
        D::Dimensional { b1, b2 } => {
            let b_eq = b1 + 8.0 / (3.0 * PI) * omega0 * phi_a * b2;
            b_eq * omega0 / (2.0 * p.displacement_t * 1e3 * G * p.gm_m)
        }
        D::Extinction { a, b_per_deg } => (a + b_per_deg * amplitude_deg) / PI,
    };
    Ok(z)
}

/// Rice's rate of the roll, Gaussian about φ_S with moments `m`, leaving
/// the band (φ_S − a_minus, φ_S + a_plus) (a± ≥ 0, rad): the upcrossings of
/// the upper level plus the downcrossings of the lower,
/// ν = (1/T_z,φ)·(exp(−a+²/(2m0)) + exp(−a−²/(2m0))).
pub fn exit_rate(m: &Moments, a_plus: f64, a_minus: f64) -> f64 {
    let f = |a: f64| (-a * a / (2.0 * m.m0)).exp();
    (f(a_plus) + f(a_minus)) / m.tz()
}

/// The probability of at least one exit within `t_exp` (s) of a Poisson
/// stream of rate ν: 1 − exp(−ν·T_exp).
pub fn probability_within(rate: f64, t_exp: f64) -> f64 {
    -(-rate * t_exp).exp_m1()
}

/// The natural roll period T_φ (s) of the ship of `ctx`, or why it has
/// none (no `[roll]` inertia, or GM ≤ 0).
pub fn roll_period(ctx: &Context) -> std::result::Result<f64, String> {
    match (ctx.particulars.roll_period_s, &ctx.ship.roll) {
        (Some(t), _) => Ok(t),
        (None, Some(_)) => Err(format!(
            "GM = {:.4} m ≤ 0: the ship has no natural roll period (no linear roll)",
            ctx.particulars.gm_m
        )),
        (None, None) => Err(
            "the ship has no roll particulars ([roll] inertia) for its natural roll period T_φ"
                .into(),
        ),
    }
}

/// The simplified Ikeda method's warnings (inputs outside its regression's
/// ranges) for the ship of `ctx` at φ_a (deg) and ω0 (rad/s).
pub fn ikeda_warnings(ctx: &Context, amplitude_deg: f64, omega0: f64) -> Vec<String> {
    let inputs = ctx.particulars.ikeda_inputs(
        ctx.file.bilge_keels.as_ref(),
        amplitude_deg,
        omega0,
        ctx.ship.rho,
    );
    capsize_roll::ikeda::simplified_ikeda(&inputs)
        .map_or_else(|e| vec![e.to_string()], |d| d.warnings)
}
