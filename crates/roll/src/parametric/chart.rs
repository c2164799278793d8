//! Floquet stability of the upright ship under its own GM variation: the
//! Ince–Strutt chart of the ship over (T_e, H).
//!
//! Linearised about φ = 0 the roll equation of [`super::varying`] is
//! ẍ + 2ζẋ + g(θ)·x = 0 with θ = Ω_e·τ + θ0 and g(θ) = GM(x_c)/GM̄ (the
//! slope of the GZ surface at φ = 0 over its mean over the passage). Its
//! monodromy over one encounter period 2π/|Ω_e| gives the multipliers
//! ([`super::mathieu::hill_floquet`]); θ0 shifts the section and not the
//! multipliers.
//!
//! **The Mathieu mapping.** For g(θ) = 1 + a·cos θ put s = Ω_e·τ: then
//! d/dτ = Ω_e·d/ds and ẍ + 2ζẋ + (1 + a·cos Ω_eτ)·x = 0 becomes
//! x'' + 2(ζ/Ω_e)·x' + (1/Ω_e² + (a/Ω_e²)·cos s)·x = 0, the damped Mathieu
//! equation with δ = 1/Ω_e², ε = a/Ω_e² and damping ratio ζ_M = ζ/Ω_e
//! (the damping rescales too). The principal resonance δ = 1/4 is
//! Ω_e = 2 (T_e = T_φ/2), where the threshold ε = 2ζ_M reads a = 4ζ.
//!
//! **Dimensional chart.** At wave height H the surface gives GM̄(H) and
//! g_H(θ); the ship's W, I and linear damping b give ω0(H) = √(W·GM̄/I)
//! and 2ζ(H) = b/√(W·GM̄·I) ([`crate::ship`]), and an encounter period
//! T_e (s) is Ω_e = 2π/(T_e·ω0(H)).

use super::GzSurface;
use super::mathieu::{LinearFloquet, first_crossing, hill_floquet};
use super::varying::{SurfaceRestoring, TrigSeries};
use crate::error::{Result, RollError, non_negative, positive};
use crate::integrate::Tolerances;
use crate::ship::{omega0, two_zeta};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// The Floquet data of the upright state of ẍ + 2ζẋ + g(Ω_e·τ)·x = 0 over
/// one encounter period, g a series in θ.
pub fn upright_floquet(
    g: &TrigSeries,
    two_zeta: f64,
    omega_e: f64,
    tol: &Tolerances,
) -> Result<LinearFloquet> {
    positive("Omega_e", omega_e.abs())?;
    hill_floquet(|t| g.eval(omega_e * t), two_zeta, TAU / omega_e.abs(), tol)
}

/// A scaled chart: max |μ| of the upright state over Ω_e (columns) and a
/// list of stiffness variations g (rows), each with its own 2ζ.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HillChart {
    /// Ω_e (columns).
    pub omega_e: Vec<f64>,
    /// 2ζ per row.
    pub two_zeta: Vec<f64>,
    /// max |μ|, row-major: `[i * omega_e.len() + j]`.
    pub max_modulus: Vec<f64>,
    /// Whether unstable, same layout.
    pub unstable: Vec<bool>,
}

/// The scaled chart over `omega_e` × `rows` (g, 2ζ), in parallel
/// (deterministic).
pub fn hill_chart(
    omega_e: &[f64],
    rows: &[(TrigSeries, f64)],
    tol: &Tolerances,
) -> Result<HillChart> {
    if omega_e.is_empty() || rows.is_empty() {
        return Err(RollError::InvalidParameter {
            name: "chart grid",
            reason: "needs at least one Omega_e and one row".into(),
        });
    }
    for &(_, tz) in rows {
        non_negative("2zeta (linear damping)", tz)?;
    }
    tol.validate()?;
    let n = omega_e.len();
    let pts: Vec<LinearFloquet> = (0..n * rows.len())
        .into_par_iter()
        .map(|k| {
            let (g, tz) = &rows[k / n];
            upright_floquet(g, *tz, omega_e[k % n], tol)
        })
        .collect::<Result<_>>()?;
    Ok(HillChart {
        omega_e: omega_e.to_vec(),
        two_zeta: rows.iter().map(|r| r.1).collect(),
        max_modulus: pts.iter().map(|p| p.max_modulus).collect(),
        unstable: pts.iter().map(LinearFloquet::is_unstable).collect(),
    })
}

/// The roll particulars the dimensional chart needs besides the GZ surface.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RollParticulars {
    /// The displacement weight W = Δ·g (N).
    pub weight_n: f64,
    /// The roll inertia I including added inertia (kg·m²).
    pub inertia_kgm2: f64,
    /// The linear roll damping b (N·m·s/rad).
    pub damping_nms: f64,
}

impl RollParticulars {
    /// Checks W, I > 0 and b ≥ 0.
    pub fn validate(&self) -> Result<()> {
        positive("displacement weight W (N)", self.weight_n)?;
        positive("roll inertia I (kg m^2)", self.inertia_kgm2)?;
        non_negative("damping b (N m s/rad)", self.damping_nms)?;
        Ok(())
    }
}

/// The linearised upright roll at one wave height.
#[derive(Debug, Clone, PartialEq)]
pub struct UprightLevel {
    /// H (m).
    pub height_m: f64,
    /// GM̄ (m).
    pub gm_mean_m: f64,
    /// ω0 = √(W·GM̄/I) (rad/s).
    pub omega0: f64,
    /// 2ζ = b/√(W·GM̄·I).
    pub two_zeta: f64,
    /// g(θ) = GM(x_c)/GM̄.
    pub stiffness: TrigSeries,
}

impl UprightLevel {
    /// The level of a surface at height H.
    pub fn new(ship: &RollParticulars, height_m: f64, surface: &GzSurface) -> Result<Self> {
        ship.validate()?;
        let r = SurfaceRestoring::new(surface)?;
        let gm = r.gm_mean;
        Ok(Self {
            height_m,
            gm_mean_m: gm,
            omega0: omega0(ship.weight_n, gm, ship.inertia_kgm2),
            two_zeta: two_zeta(ship.damping_nms, ship.weight_n, gm, ship.inertia_kgm2),
            stiffness: r.stiffness_series().0.clone(),
        })
    }

    /// Ω_e = 2π/(T_e·ω0) for an encounter period T_e (s).
    pub fn omega_e(&self, te_s: f64) -> f64 {
        TAU / (te_s * self.omega0)
    }

    /// The Floquet data at encounter period T_e (s).
    pub fn floquet(&self, te_s: f64, tol: &Tolerances) -> Result<LinearFloquet> {
        positive("encounter period T_e (s)", te_s)?;
        upright_floquet(&self.stiffness, self.two_zeta, self.omega_e(te_s), tol)
    }
}

/// The Ince–Strutt chart of a ship in (T_e, H).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GmChart {
    /// Encounter periods T_e (s), the columns.
    pub te_s: Vec<f64>,
    /// Wave heights H (m), the rows.
    pub height_m: Vec<f64>,
    /// GM̄ per row (m).
    pub gm_mean_m: Vec<f64>,
    /// The natural roll period 2π/ω0 per row (s).
    pub roll_period_s: Vec<f64>,
    /// ζ per row.
    pub zeta: Vec<f64>,
    /// max |μ|, row-major by H: `[i * te_s.len() + j]`.
    pub max_modulus: Vec<f64>,
    /// Whether the upright state is unstable (parametric roll), same layout.
    pub unstable: Vec<bool>,
}

/// The chart over `te_s` × `heights_m`, the surface at each H from
/// `surface_for` (called once per height, in parallel), every point in
/// parallel (deterministic).
pub fn gm_chart(
    ship: &RollParticulars,
    te_s: &[f64],
    heights_m: &[f64],
    surface_for: impl Fn(f64) -> Result<GzSurface> + Sync,
    tol: &Tolerances,
) -> Result<GmChart> {
    ship.validate()?;
    let levels: Vec<UprightLevel> = heights_m
        .par_iter()
        .map(|&h| UprightLevel::new(ship, h, &surface_for(h)?))
        .collect::<Result<_>>()?;
    gm_chart_of_levels(te_s, &levels, tol)
}

/// The chart of precomputed levels (e.g. a slice of surfaces turned into
/// [`UprightLevel`]s).
pub fn gm_chart_of_levels(
    te_s: &[f64],
    levels: &[UprightLevel],
    tol: &Tolerances,
) -> Result<GmChart> {
    if te_s.is_empty() || levels.is_empty() {
        return Err(RollError::InvalidParameter {
            name: "chart grid",
            reason: "needs at least one encounter period and one wave height".into(),
        });
    }
    for &t in te_s {
        positive("encounter period T_e (s)", t)?;
    }
    tol.validate()?;
    let n = te_s.len();
    let pts: Vec<LinearFloquet> = (0..n * levels.len())
        .into_par_iter()
        .map(|k| levels[k / n].floquet(te_s[k % n], tol))
        .collect::<Result<_>>()?;
    Ok(GmChart {
        te_s: te_s.to_vec(),
        height_m: levels.iter().map(|l| l.height_m).collect(),
        gm_mean_m: levels.iter().map(|l| l.gm_mean_m).collect(),
        roll_period_s: levels.iter().map(|l| TAU / l.omega0).collect(),
        zeta: levels.iter().map(|l| 0.5 * l.two_zeta).collect(),
        max_modulus: pts.iter().map(|p| p.max_modulus).collect(),
        unstable: pts.iter().map(LinearFloquet::is_unstable).collect(),
    })
}

/// The onset of parametric roll at encounter period T_e (s): the smallest
/// H ∈ (0, h_max] at which the upright state is unstable, by a scan of
/// `n_scan` heights and the Illinois method; `None` if stable up to h_max.
pub fn onset_height(
    ship: &RollParticulars,
    te_s: f64,
    h_max: f64,
    n_scan: usize,
    surface_for: impl Fn(f64) -> Result<GzSurface>,
    tol: &Tolerances,
) -> Result<Option<f64>> {
    ship.validate()?;
    positive("encounter period T_e (s)", te_s)?;
    positive("h_max (m)", h_max)?;
    if !(1..=100_000).contains(&n_scan) {
        return Err(RollError::InvalidParameter {
            name: "n_scan",
            reason: format!("must be in 1..=100000, got {n_scan}"),
        });
    }
    let s = |h: f64| -> Result<f64> {
        Ok(UprightLevel::new(ship, h, &surface_for(h)?)?
            .floquet(te_s, tol)?
            .instability())
    };
    first_crossing(s, 0.0, h_max, n_scan)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_inputs_are_typed_errors() {
        let tol = Tolerances::default();
        let g = TrigSeries {
            cos: vec![1.0, 0.2],
            sin: vec![0.0, 0.0],
        };
        assert!(upright_floquet(&g, 0.02, 0.0, &tol).is_err());
        assert!(hill_chart(&[], &[(g.clone(), 0.02)], &tol).is_err());
        assert!(hill_chart(&[2.0], &[(g, -0.1)], &tol).is_err());
        let bad = RollParticulars {
            weight_n: -1.0,
            inertia_kgm2: 1.0,
            damping_nms: 0.0,
        };
        assert!(bad.validate().is_err());
    }
}
