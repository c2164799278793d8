//! [`DesignSpec`]: the request of `capsize design` and Python's
//! `capsize.design`/`design_map`/`design_scores`/`design_slices`/
//! `hull_family`: the map of [SCT]'s criteria over the seventh-order
//! curves (a1, a2) under a constraint, their optima, and optionally the
//! integrity criterion, slices in ζ and φ_v, a family of Wigley hulls and
//! a ship placed on the maps.

use super::integrity::{IntegrityOmegas, IntegrityOptions};
use super::{
    Constraint, DEFAULT_SLICE_GRID, Design, DesignMapOptions, DesignOptions, DesignSlices,
    HullFamily, HullFamilyOptions, ShipOnMap, band::OmegaBand, design_slices, design_with,
    design_with_ship, hull_family,
};
use crate::error::{CapsizeError, Result};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// The spelling of [`IntegrityOmegas`] in the CLI (`--integrity-omegas`):
/// `melnikov` (the Ω of each design's Melnikov minimum) or `grid`.
impl std::str::FromStr for IntegrityOmegas {
    type Err = CapsizeError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "melnikov" => Ok(Self::MelnikovMin),
            "grid" => Ok(Self::Grid),
            _ => Err(CapsizeError::InvalidParameter {
                name: "integrity omegas",
                reason: format!("expected melnikov or grid, got {s:?}"),
            }),
        }
    }
}

impl IntegrityOmegas {
    /// The CLI's name of the choice (`melnikov`, `grid`; `list` for the Ω
    /// given).
    pub fn key(&self) -> &'static str {
        match self {
            Self::MelnikovMin => "melnikov",
            Self::Grid => "grid",
            Self::List(_) => "list",
        }
    }
}

impl OmegaBand {
    /// The CLI's name of the band (`given`, `breaking`).
    pub fn key(&self) -> &'static str {
        match self {
            Self::Given => "given",
            Self::Breaking => "breaking",
        }
    }
}

/// A design study: the map's settings ([`DesignMapOptions`], flattened:
/// its keys are this request's), the constraint spelled as `energy` (a) or
/// `imo_gm_m` (b), neither for (c), the integrity criterion, slices, a hull
/// family and a ship, each field with its default. Unknown keys are
/// refused (serde's check of the keys the flattened settings left).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DesignSpec {
    /// The map's settings (ζ, φ_v, the Ω axis, the method, the bounds and
    /// grid, the optimiser's iterations, the area band).
    #[serde(flatten)]
    pub map: DesignMapOptions,
    /// Constraint (a): the energy to the vanishing angle (9 + 3·a1 − a2)/24.
    pub energy: Option<f64>,
    /// Constraint (b): GM (m) at `phi_v_deg`, the designs meeting IS Code
    /// 2.2 on GZ = GM·φ_v·R(φ/φ_v).
    pub imo_gm_m: Option<f64>,
    /// The integrity criterion at this GIM threshold in (0, 1], if any.
    pub integrity: Option<f64>,
    /// Cells per side of the integrity criterion's basins.
    pub integrity_grid: usize,
    /// Where along Ω the integrity criterion is taken.
    pub integrity_omegas: IntegrityOmegas,
    /// Slices: the optima at each of these ζ.
    pub slice_zetas: Vec<f64>,
    /// Slices: the optima at each of these φ_v (deg).
    pub slice_phi_v_deg: Vec<f64>,
    /// Map points per axis of each slice.
    pub slice_grid: usize,
    /// A family of Wigley hulls on the maps: these KGs (m) …
    pub family_kg_m: Vec<f64>,
    /// … at these depths (m; empty for [`HullFamilyOptions`]' default).
    pub family_depth_m: Vec<f64>,
    /// Skip the criteria on each family hull's own tabulated curve.
    pub family_fit_only: bool,
    /// A ship description file (TOML) whose fit (a1, a2) is placed on the
    /// maps.
    pub ship: Option<PathBuf>,
    /// The ship file's loading condition (by default its `[loading]`, else
    /// its first condition).
    pub condition: Option<String>,
}

impl Default for DesignSpec {
    /// [`DesignMapOptions::default`]'s map under constraint (c), no
    /// integrity criterion, slices, family or ship;
    /// [`IntegrityOptions::default`]'s basins, [`DEFAULT_SLICE_GRID`].
    fn default() -> Self {
        let i = IntegrityOptions::default();
        Self {
            map: DesignMapOptions::default(),
            energy: None,
            imo_gm_m: None,
            integrity: None,
            integrity_grid: i.grid,
            integrity_omegas: i.omegas,
            slice_zetas: Vec::new(),
            slice_phi_v_deg: Vec::new(),
            slice_grid: DEFAULT_SLICE_GRID,
            family_kg_m: Vec::new(),
            family_depth_m: Vec::new(),
            family_fit_only: false,
            ship: None,
            condition: None,
        }
    }
}

/// A design study's results ([`DesignSpec::run_with`]) and the seconds
/// each part took.
#[derive(Debug, Clone)]
pub struct DesignRun {
    /// The map and its optima (and the ship).
    pub design: Design,
    /// The slices, if asked for.
    pub slices: Option<DesignSlices>,
    /// The hull family, if asked for.
    pub family: Option<HullFamily>,
    /// Seconds of the map and optima, the slices and the family.
    pub seconds: [f64; 3],
}

impl DesignSpec {
    /// The map's options, checked: the constraint from `energy` (a) or
    /// `imo_gm_m` (b) (not both), the integrity criterion's settings.
    pub fn options(&self) -> Result<DesignOptions> {
        let constraint = match (self.energy, self.imo_gm_m) {
            (Some(_), Some(_)) => {
                return Err(CapsizeError::InvalidParameter {
                    name: "constraint",
                    reason: "give energy (constraint (a)) or imo_gm_m (constraint (b)), not both"
                        .into(),
                });
            }
            (Some(energy), None) => Constraint::FixedEnergy { energy },
            (None, Some(gm_m)) => Constraint::ImoAreas {
                gm_m,
                phi_v_deg: self.map.phi_v_deg,
            },
            (None, None) => Constraint::Free,
        };
        let o = DesignOptions {
            map: self.map.clone(),
            constraint,
            integrity: self.integrity.map(|threshold| IntegrityOptions {
                threshold,
                grid: self.integrity_grid,
                omegas: self.integrity_omegas.clone(),
                ..IntegrityOptions::default()
            }),
        };
        o.check()?;
        Ok(o)
    }

    /// The family's options, if KGs are given (the depths by default
    /// [`HullFamilyOptions`]').
    pub fn family_options(&self) -> Option<HullFamilyOptions> {
        if self.family_kg_m.is_empty() {
            return None;
        }
        let d = HullFamilyOptions::default();
        Some(HullFamilyOptions {
            kgs_m: self.family_kg_m.clone(),
            depths_m: if self.family_depth_m.is_empty() {
                d.depths_m.clone()
            } else {
                self.family_depth_m.clone()
            },
            tabulated: !self.family_fit_only,
            ..d
        })
    }

    /// The ship placed on the maps, read from its file.
    pub fn ship_on_map(&self) -> Result<Option<ShipOnMap>> {
        match (&self.ship, &self.condition) {
            (Some(path), c) => Ok(Some(ShipOnMap::from_file(path, c.as_deref())?)),
            (None, Some(_)) => Err(CapsizeError::InvalidParameter {
                name: "condition",
                reason: "condition needs ship (a ship file)".into(),
            }),
            (None, None) => Ok(None),
        }
    }

    /// The slices at the map's options as computed `base` (the bounds
    /// widened to a ship), if any ζ or φ_v is given.
    pub fn slices(&self, base: &DesignOptions) -> Result<Option<DesignSlices>> {
        if self.slice_zetas.is_empty() && self.slice_phi_v_deg.is_empty() {
            return Ok(None);
        }
        Ok(Some(design_slices(
            base,
            &self.slice_zetas,
            &self.slice_phi_v_deg,
            self.slice_grid,
        )?))
    }

    /// The whole study: the map and its optima (with the ship), then the
    /// slices and the family on the map's options as computed; the map's
    /// designs scored are reported to `progress`.
    pub fn run_with(&self, progress: crate::progress::Progress<'_>) -> Result<DesignRun> {
        let opts = self.options()?;
        let ship = self.ship_on_map()?;
        let family_opts = self.family_options();
        let t = std::time::Instant::now();
        let design = match ship {
            Some(s) => design_with_ship(&opts, s, progress)?,
            None => design_with(&opts, progress)?,
        };
        let map_s = t.elapsed().as_secs_f64();
        let base = design.map.options.clone();
        let t = std::time::Instant::now();
        let slices = self.slices(&base)?;
        let slice_s = t.elapsed().as_secs_f64();
        let t = std::time::Instant::now();
        let family = family_opts.map(|f| hull_family(&base, &f)).transpose()?;
        Ok(DesignRun {
            design,
            slices,
            family,
            seconds: [map_s, slice_s, t.elapsed().as_secs_f64()],
        })
    }

    /// [`DesignSpec::run_with`] without progress.
    pub fn run(&self) -> Result<DesignRun> {
        self.run_with(crate::progress::NO_PROGRESS)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_the_design_options_and_serde_agrees() {
        let s: DesignSpec = serde_json::from_str("{}").unwrap();
        assert_eq!(s, DesignSpec::default());
        assert_eq!(s.options().unwrap(), DesignOptions::default());
        assert!(serde_json::from_str::<DesignSpec>(r#"{"zetta": 0.1}"#).is_err());
    }

    #[test]
    fn the_constraint_and_integrity_are_spelled_by_the_fields() {
        let a = DesignSpec {
            energy: Some(0.4),
            ..DesignSpec::default()
        };
        assert_eq!(
            a.options().unwrap().constraint,
            Constraint::FixedEnergy { energy: 0.4 }
        );
        let b = DesignSpec {
            imo_gm_m: Some(1.0),
            map: DesignMapOptions {
                phi_v_deg: 60.0,
                ..DesignMapOptions::default()
            },
            ..DesignSpec::default()
        };
        assert_eq!(
            b.options().unwrap().constraint,
            Constraint::ImoAreas {
                gm_m: 1.0,
                phi_v_deg: 60.0
            }
        );
        let both = DesignSpec {
            energy: Some(0.4),
            imo_gm_m: Some(1.0),
            ..DesignSpec::default()
        };
        assert!(matches!(
            both.options(),
            Err(CapsizeError::InvalidParameter { .. })
        ));
        let i = DesignSpec {
            integrity: Some(0.8),
            integrity_grid: 31,
            integrity_omegas: "grid".parse().unwrap(),
            ..DesignSpec::default()
        };
        let io = i.options().unwrap().integrity.unwrap();
        assert_eq!(
            (io.threshold, io.grid, io.omegas),
            (0.8, 31, IntegrityOmegas::Grid)
        );
        assert!("dover".parse::<IntegrityOmegas>().is_err());
        for o in [IntegrityOmegas::MelnikovMin, IntegrityOmegas::Grid] {
            assert_eq!(o.key().parse::<IntegrityOmegas>().unwrap(), o);
        }
        for b in [OmegaBand::Given, OmegaBand::Breaking] {
            assert_eq!(b.key().parse::<OmegaBand>().unwrap(), b);
        }
    }

    #[test]
    fn bad_fields_are_refused() {
        for s in [
            DesignSpec {
                map: DesignMapOptions {
                    zeta: -0.1,
                    ..DesignMapOptions::default()
                },
                ..DesignSpec::default()
            },
            DesignSpec {
                map: DesignMapOptions {
                    a1_range: (1.0, -1.0),
                    ..DesignMapOptions::default()
                },
                ..DesignSpec::default()
            },
            DesignSpec {
                map: DesignMapOptions {
                    grid: 1,
                    ..DesignMapOptions::default()
                },
                ..DesignSpec::default()
            },
            DesignSpec {
                condition: Some("Ballast".into()),
                ..DesignSpec::default()
            },
        ] {
            assert!(s.run().is_err(), "{s:?}");
        }
        assert!(DesignSpec::default().family_options().is_none());
        let f = DesignSpec {
            family_kg_m: vec![4.9],
            ..DesignSpec::default()
        }
        .family_options()
        .unwrap();
        assert_eq!(f.depths_m, HullFamilyOptions::default().depths_m);
        assert!(f.tabulated);
    }
}
