//! The request of `capsize waves` and `Ship.in_wave`: a ship in regular
//! waves (GZ on the crest and in the trough, GM over a wave passage, the GZ
//! surface, the Ince–Strutt chart and the parametric roll amplitude).

use crate::error::{CapsizeError, Result};
use capsize_hydro::Axis;
use serde::{Deserialize, Serialize};

/// One knot in m/s (1852 m per hour).
pub const KNOT_MS: f64 = 1852.0 / 3600.0;

/// What [`crate::in_wave::in_wave`] computes, with every default.
///
/// The defaults are sized for a run of seconds to tens of seconds on a
/// hull of tens of thousands of triangles (every GZ surface is 8 crest
/// positions × the heels 0–90° in steps of 5°, each point balanced in
/// heave and pitch; 2 headings × 5 wave heights of surfaces in all): the
/// 8 crests resolve GM(x_c) of a wave of the ship's length to its second
/// harmonic, and the amplitude's transient of 100 encounter periods is
/// about 30 e-foldings of a roll with ζ = 0.05 at T_e = T_φ/2. Finer grids
/// (`crests = 16`, `heel_step_deg = 2`, `chart_periods = 61`, …) take
/// minutes.
///
/// Speeds are in **knots** (converted with [`KNOT_MS`]); headings β in
/// degrees in [0°, 360°), the direction the waves travel relative to the
/// bow, toward port: 0° a following sea, 180° a head sea.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WavesSpec {
    /// Wave steepness H/λ (default 1/20; at most 1/7, where waves break).
    pub steepness: f64,
    /// Wave length λ (m); `None` for the waterline length L of the calm
    /// upright ship.
    pub wavelength_m: Option<f64>,
    /// The heading of the GZ curves, the GM passage and the GZ surface
    /// (deg; default 180°, a head sea).
    pub heading_deg: f64,
    /// Ship speeds for the operating points and the amplitude (kn).
    pub speeds_kn: Vec<f64>,
    /// Headings of the operating points, the charts and the amplitude (deg).
    pub headings_deg: Vec<f64>,
    /// The free-trim reference axis of the balance in heave and pitch
    /// (default y, the plane of symmetry).
    pub axis: Axis,
    /// The last heel of the GZ curves and surfaces (deg).
    pub max_heel_deg: f64,
    /// The heel step (deg).
    pub heel_step_deg: f64,
    /// Crest positions per wavelength (evenly spaced, from x_c = 0).
    pub crests: usize,
    /// Wave heights of the Ince–Strutt chart: H·i/n for i = 0..=n.
    pub chart_heights: usize,
    /// Encounter periods of the chart: this many from `te_range_s`.
    pub chart_periods: usize,
    /// The chart's encounter period range (s); `None` for 0.2 to 1.5 of the
    /// calm natural roll period T_φ.
    pub te_range_s: Option<[f64; 2]>,
    /// Wave heights of the amplitude: H·i/n for i = 1..=n.
    pub amplitude_heights: usize,
    /// Encounter periods discarded before the amplitude is measured.
    pub transient_periods: usize,
    /// Encounter periods the amplitude is measured over (even).
    pub measure_periods: usize,
    /// Panels per wavelength of the piecewise surface (`None`: the engine's
    /// default, volume error below 1e-6).
    pub panels_per_wavelength: Option<usize>,
    /// The Smith correction of the wave pressure with depth (default
    /// false: hydrostatic below the local surface; see
    /// [`capsize_hydro::wave::WaveOptions::smith`]).
    pub smith: bool,
    /// The safe basin under parametric excitation (`[waves.basin]`; see
    /// [`super::ParamBasinSpec`]): the defaults of `capsize waves --basin`
    /// and `Ship.parametric_basin`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub basin: Option<super::ParamBasinSpec>,
}

impl Default for WavesSpec {
    fn default() -> Self {
        Self {
            steepness: 1.0 / 20.0,
            wavelength_m: None,
            heading_deg: 180.0,
            speeds_kn: vec![0.0, 4.0, 8.0, 12.0, 16.0, 20.0],
            headings_deg: vec![180.0, 0.0],
            axis: Axis::Y,
            max_heel_deg: 90.0,
            heel_step_deg: 5.0,
            crests: 8,
            chart_heights: 4,
            chart_periods: 41,
            te_range_s: None,
            amplitude_heights: 2,
            transient_periods: 100,
            measure_periods: 20,
            panels_per_wavelength: None,
            smith: false,
            basin: None,
        }
    }
}

fn bad(name: &'static str, reason: String) -> CapsizeError {
    CapsizeError::InvalidParameter { name, reason }
}

fn in_range(name: &'static str, v: usize, lo: usize, hi: usize) -> Result<()> {
    if (lo..=hi).contains(&v) {
        Ok(())
    } else {
        Err(bad(name, format!("must be in {lo}..={hi}, got {v}")))
    }
}

impl WavesSpec {
    /// Checks every field that does not need the ship: H/λ in [0, 1/7],
    /// λ > 0, headings in [0°, 360°), speeds ≥ 0, the grids' sizes.
    pub fn check(&self) -> Result<()> {
        let s = self.steepness;
        if !s.is_finite() || s < 0.0 {
            return Err(bad(
                "wave steepness H/lambda",
                format!("must be finite and ≥ 0 (the height H ≥ 0), got {s}"),
            ));
        }
        if s > capsize_hydro::wave::surface::BREAKING_STEEPNESS * (1.0 + 1e-12) {
            return Err(bad(
                "wave steepness H/lambda",
                format!("{s} exceeds 1/7: the wave breaks"),
            ));
        }
        if let Some(l) = self.wavelength_m
            && !(l.is_finite() && l > 0.0)
        {
            return Err(bad(
                "wave length lambda (m)",
                format!("must be finite and > 0, got {l}"),
            ));
        }
        for &b in std::iter::once(&self.heading_deg).chain(&self.headings_deg) {
            if !(b.is_finite() && (0.0..360.0).contains(&b)) {
                return Err(bad(
                    "heading (deg)",
                    format!("must be in [0, 360), got {b}"),
                ));
            }
        }
        if self.headings_deg.is_empty() {
            return Err(bad("headings", "give at least one".into()));
        }
        if self.speeds_kn.is_empty() {
            return Err(bad("speeds", "give at least one".into()));
        }
        for &u in &self.speeds_kn {
            if !(u.is_finite() && u >= 0.0) {
                return Err(bad(
                    "ship speed (kn)",
                    format!("must be finite and ≥ 0, got {u}"),
                ));
            }
        }
        let (m, d) = (self.max_heel_deg, self.heel_step_deg);
        if !(m.is_finite() && m > 0.0 && m <= 180.0) {
            return Err(bad(
                "max heel (deg)",
                format!("must be in (0, 180], got {m}"),
            ));
        }
        if !(d.is_finite() && d > 0.0 && m / d >= 2.0 && m / d <= 3600.0) {
            return Err(bad(
                "heel step (deg)",
                format!("must give 2 to 3600 steps up to {m} deg, got {d}"),
            ));
        }
        if let Some(b) = &self.basin {
            b.check()?;
        }
        in_range("crest positions", self.crests, 4, 1024)?;
        in_range("chart heights", self.chart_heights, 1, 200)?;
        in_range("chart periods", self.chart_periods, 2, 2000)?;
        in_range("amplitude heights", self.amplitude_heights, 1, 100)?;
        in_range("transient periods", self.transient_periods, 0, 100_000)?;
        if self.measure_periods < 2 || !self.measure_periods.is_multiple_of(2) {
            return Err(bad(
                "measure periods",
                format!("must be even and ≥ 2, got {}", self.measure_periods),
            ));
        }
        in_range("measure periods", self.measure_periods, 2, 100_000)?;
        if let Some([a, b]) = self.te_range_s
            && !(a.is_finite() && b.is_finite() && a > 0.0 && b > a)
        {
            return Err(bad(
                "encounter period range (s)",
                format!("must be 0 < from < to, got [{a}, {b}]"),
            ));
        }
        Ok(())
    }
}
