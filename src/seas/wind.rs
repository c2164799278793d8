//! Wind in the seas requests: the mean wind speed of each sea state, the
//! steady heeling it puts on the roll equation (a bias B), the capsize
//! angles under it and the gusts' forcing.
//!
//! Where each formula comes from:
//!
//! - **The mean wind speed** U10 (m/s, at 10 m): given, or tied to Hs by
//!   the fully developed sea of Pierson & Moskowitz (1964):
//!   Hs = 2·√(α/β)·U19.5²/g (α = 8.1e-3, β = 0.74, U at 19.5 m), brought to
//!   10 m by the 1/7 power law ([`capsize_roll::seas::wind::pm_wind_speed_19_5`],
//!   [`capsize_roll::seas::wind::u10_of_u19_5`]).
//! - **The mean heeling lever** l_w (m) of a ship: the steady wind lever of
//!   the IS Code 2008, Part A 2.3.2, lw1 = P·A·Z/(1000·g·Δ), from the ship
//!   file's `[wind]` windage at the upright waterplane
//!   ([`capsize_hydro::wind::Wind::levers`]), at the pressure of the wind
//!   U10: P = c_a·U10², c_a = 504/26² Pa/(m/s)² (the Code's 504 Pa is its
//!   26 m/s wind, ½·ρ_air·C·U² with ½·ρ_air·C ≈ 0.746;
//!   [`capsize_hydro::wind::PRESSURE_PER_U2`]). As in the Code, l_w is taken
//!   constant over the heel.
//! - **The bias**: the roll equation I·φ̈ + … + Δ·g·GZ(φ) = Δ·g·l_w, scaled
//!   by x = φ/φ_v, τ = ω0·t and ω0² = Δ·g·GM/I, is ẍ + … + R(x) = B with
//!   R(x) = GZ(φ_v·x)/(GM·φ_v) and **B = l_w/(GM·φ_v)**. The wind heels the
//!   ship to port (φ > 0): port is the lee side.
//! - **The static heel** φ_S: the stable root of GZ(φ) = l_w nearest the
//!   upright (R(x_e) = B, [`capsize_roll::basin::Well`]). **The capsize
//!   angles**: on the lee side the angle past φ_S where GZ − l_w vanishes
//!   (the saddle of R − B), on the windward side the one below φ_S where
//!   GZ − l_w turns positive again (beyond −φ_v). A capsize is counted when
//!   the roll leaves the interval between them (unless the request gives
//!   its own angle, then ±that angle).
//! - **The gusts**: Davenport's spectrum of the along-wind speed (Davenport
//!   1961, Q. J. R. Meteorol. Soc. 87, 194–211) with surface drag
//!   coefficient κ, the lever linearised in the gust u, δB = 2·B·u/U
//!   ([`capsize_roll::seas::wind::GustForcing`]), added to the wave's S_F
//!   ([`capsize_roll::seas::ForcingSpectrum::with_gusts`]).
//!
//! The scaled model has no windage: its mean wind moment is its own bias B
//! (the model's `bias`), and the wind's speed only scales its gusts.

use crate::error::{CapsizeError, Result};
use crate::restoring::ShipRestoring;
use crate::ship::Ship;
use capsize_hydro::math::Vec3;
use capsize_hydro::wind::{PRESSURE_PER_U2, Wind, WindLevers};
use capsize_roll::seas::wind::{pm_wind_speed_19_5, u10_of_u19_5};
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::str::FromStr;

/// Davenport's surface drag coefficient κ by default (over the open sea,
/// the value the dead ship condition's Level 2 takes).
pub const DEFAULT_GUST_KAPPA: f64 = 0.003;

/// The wind of a request: none, tied to Hs, or a mean speed U10.
///
/// Spelled `"none"`, `"from_hs"` or a number (m/s) in the ship file's
/// `[seas]` table, in Python and on the command line (`--wind`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum WindChoice {
    /// No wind.
    #[default]
    None,
    /// U10 of the fully developed Pierson–Moskowitz sea of each sea
    /// state's Hs.
    FromHs,
    /// The same mean speed U10 (m/s, > 0) in every sea state.
    Speed(f64),
}

impl WindChoice {
    /// Whether there is a wind.
    pub fn is_some(&self) -> bool {
        !matches!(self, Self::None)
    }

    /// Checks a given speed (finite, > 0).
    pub fn validate(&self) -> Result<()> {
        if let Self::Speed(u) = *self
            && !(u.is_finite() && u > 0.0)
        {
            return Err(CapsizeError::InvalidParameter {
                name: "wind speed (m/s)",
                reason: format!("must be a finite speed > 0 (or \"none\" for no wind), got {u}"),
            });
        }
        Ok(())
    }

    /// (U10, U19.5 if tied to Hs) of a sea state of significant height
    /// `hs_m` (m/s); `None` without wind.
    pub fn speeds(&self, hs_m: Option<f64>) -> Result<Option<(f64, Option<f64>)>> {
        match *self {
            Self::None => Ok(None),
            Self::Speed(u) => Ok(Some((u, None))),
            Self::FromHs => {
                let hs = hs_m.ok_or_else(|| CapsizeError::InvalidParameter {
                    name: "wind",
                    reason: "\"from_hs\" needs a sea state with Hs (not a forcing band)".into(),
                })?;
                let u19 = pm_wind_speed_19_5(hs)?;
                Ok(Some((u10_of_u19_5(u19), Some(u19))))
            }
        }
    }
}

impl FromStr for WindChoice {
    type Err = CapsizeError;

    /// `none`, `from_hs` or a speed in m/s.
    fn from_str(s: &str) -> Result<Self> {
        let t = s.trim();
        match t {
            "none" => Ok(Self::None),
            "from_hs" | "from-hs" => Ok(Self::FromHs),
            _ => t
                .parse::<f64>()
                .map(Self::Speed)
                .map_err(|_| CapsizeError::InvalidParameter {
                    name: "wind",
                    reason: format!("expected \"none\", \"from_hs\" or a speed in m/s, got {s:?}"),
                }),
        }
    }
}

impl Serialize for WindChoice {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        match self {
            Self::None => s.serialize_str("none"),
            Self::FromHs => s.serialize_str("from_hs"),
            Self::Speed(u) => s.serialize_f64(*u),
        }
    }
}

struct WindVisitor;

impl serde::de::Visitor<'_> for WindVisitor {
    type Value = WindChoice;

    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("\"none\", \"from_hs\" or a wind speed in m/s")
    }
    fn visit_f64<E: serde::de::Error>(self, v: f64) -> std::result::Result<WindChoice, E> {
        Ok(WindChoice::Speed(v))
    }
    fn visit_i64<E: serde::de::Error>(self, v: i64) -> std::result::Result<WindChoice, E> {
        Ok(WindChoice::Speed(v as f64))
    }
    fn visit_u64<E: serde::de::Error>(self, v: u64) -> std::result::Result<WindChoice, E> {
        Ok(WindChoice::Speed(v as f64))
    }
    fn visit_str<E: serde::de::Error>(self, v: &str) -> std::result::Result<WindChoice, E> {
        match v {
            "none" => Ok(WindChoice::None),
            "from_hs" => Ok(WindChoice::FromHs),
            _ => Err(E::invalid_value(serde::de::Unexpected::Str(v), &self)),
        }
    }
}

impl<'de> Deserialize<'de> for WindChoice {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        d.deserialize_any(WindVisitor)
    }
}

/// A ship's windage made ready for any wind speed: its levers at the
/// upright waterplane of the loading.
#[derive(Debug, Clone, PartialEq)]
pub struct ShipWindage {
    /// The levers at the file's pressure (A, Z, Δ are what matter here).
    pub levers: WindLevers,
}

impl ShipWindage {
    /// The windage `wind` of `ship` at the upright waterplane of its
    /// restoring curve's equilibrium.
    pub fn of(ship: &Ship, restoring: &ShipRestoring, wind: &Wind) -> Result<Self> {
        let h = &restoring.table.equilibrium.hydrostatics;
        let n = Vec3::from(h.normal);
        let plane = capsize_hydro::Waterplane::new(n, Vec3::from(h.cof_m).dot(&n))?;
        let levers = wind.levers(ship.hull(), &plane, ship.displacement_t()?)?;
        Ok(Self { levers })
    }

    /// The wind pressure P = c_a·U10² (Pa) of a mean wind U10 (m/s).
    pub fn pressure_pa(u10_m_s: f64) -> f64 {
        PRESSURE_PER_U2 * u10_m_s * u10_m_s
    }

    /// The mean heeling lever l_w = P·A·Z/(1000·g·Δ) (m) at P = c_a·U10².
    pub fn lever_m(&self, u10_m_s: f64) -> Result<f64> {
        Ok(self.levers.lw1_at(Self::pressure_pa(u10_m_s))?)
    }
}

/// The wind of one sea state as the answers report it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CellWind {
    /// The mean wind speed U10 at 10 m (m/s).
    pub speed_m_s: f64,
    /// U19.5 (m/s) when tied to Hs (Pierson–Moskowitz).
    pub speed_19_5_m_s: Option<f64>,
    /// The wind pressure P = c_a·U10² (Pa), for a ship.
    pub pressure_pa: Option<f64>,
    /// The mean heeling lever l_w (m), for a ship.
    pub lever_m: Option<f64>,
    /// The scaled mean heeling B = l_w/(GM·φ_v) (the scaled model's own).
    pub bias: f64,
    /// The static heel φ_S under the mean wind (deg, or x without φ_v).
    pub static_heel_deg: f64,
    /// The capsize angle on the lee side (deg, or x).
    pub capsize_lee_deg: f64,
    /// The capsize angle on the windward side (deg, or x; negative).
    pub capsize_windward_deg: f64,
    /// Whether the gusts force the roll.
    pub gusts: bool,
    /// Davenport's κ of the gusts.
    pub gust_kappa: Option<f64>,
    /// The gusts' standard deviation σ_u = √(6κ)·U10 (m/s).
    pub gust_std_m_s: Option<f64>,
}

/// Where each wind formula comes from, one line each, for the reports.
pub const SOURCES: [&str; 5] = [
    "U10 tied to Hs: the fully developed sea of Pierson & Moskowitz (1964), Hs = 2·√(α/β)·U19.5²/g (α = 8.1e-3, β = 0.74), U10 = U19.5·(10/19.5)^(1/7) (the 1/7 power law)",
    "the mean heeling lever: the IS Code 2008, Part A 2.3.2, lw1 = P·A·Z/(1000·g·Δ) from the ship's [wind] windage at the upright waterplane, at the pressure P = c_a·U10² with c_a = 504/26² Pa/(m/s)² (the Code's 504 Pa at 26 m/s), constant over the heel",
    "the bias of the scaled roll equation: B = l_w/(GM·φ_v), from I·φ̈ + … + Δ·g·GZ(φ) = Δ·g·l_w with x = φ/φ_v, τ = ω0·t",
    "the static heel φ_S: GZ(φ_S) = l_w; the capsize angles: the lee angle past φ_S and the windward angle below it where GZ − l_w vanishes (the saddles of R − B)",
    "the gusts: Davenport (1961), Q. J. R. Meteorol. Soc. 87, 194–211, f·S_u(f)/(κ·U10²) = 4x²/(1 + x²)^(4/3), x = 1200·f/U10, the lever linearised δB = 2·B·u/U10",
];

/// A sea state's mean wind: what is reported, and the capsize bounds and
/// split-time angle under it (scaled).
#[derive(Debug, Clone)]
pub(crate) struct JobWind {
    pub(crate) report: CellWind,
    pub(crate) bounds: (f64, f64),
    pub(crate) x_s: f64,
}
