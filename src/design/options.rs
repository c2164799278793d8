//! The design study's request: the bounds, the constraint the designs are
//! compared under, the criteria, and the check of constraint (b).

use super::band::{Band, OmegaBand};
use super::family::{a2_max, admissible};
use super::imo::{check_scale, imo_criteria, meets_imo};
use super::integrity::IntegrityOptions;
use crate::diagram::DiagramOptions;
use crate::error::{CapsizeError, Result, positive};
use serde::{Deserialize, Serialize};

/// The constraint the designs are compared under.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Constraint {
    /// (c) None: every admissible design in the bounds.
    #[default]
    Free,
    /// (a) The energy to the vanishing angle (9 + 3a1 − a2)/24 held fixed:
    /// a2 = 9 + 3a1 − 24·energy, a one-parameter family in a1.
    FixedEnergy {
        /// ∫₀¹ R dx.
        energy: f64,
    },
    /// (b) Fixed GM and φ_v with the IS Code 2.2 criteria met on
    /// GZ(φ) = GM·φ_v·R(φ/φ_v) ([`crate::design::imo`]); ζ as given. The
    /// designs are those of (c) that meet them.
    ImoAreas {
        /// GM (m): the ship's scale.
        gm_m: f64,
        /// φ_v (deg): must equal [`DesignMapOptions::phi_v_deg`].
        phi_v_deg: f64,
    },
}

impl Constraint {
    /// The constraint in words.
    pub fn describe(&self) -> String {
        match self {
            Self::Free => "(c) no constraint: every admissible (a1, a2) in the bounds".into(),
            Self::FixedEnergy { energy } => format!(
                "(a) fixed energy to the vanishing angle: (9 + 3·a1 − a2)/24 = {energy} (a2 = 9 + 3·a1 − 24·{energy})"
            ),
            Self::ImoAreas { gm_m, phi_v_deg } => crate::design::describe_imo(*gm_m, *phi_v_deg),
        }
    }
}

/// The four criteria (each to be maximised).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DesignCriterion {
    /// 1, transient: min over Ω of the Melnikov Ak.
    MelnikovMin,
    /// 2, transient: ∫ Ak_M dΩ over [Ω1, Ω2].
    MelnikovArea,
    /// 1, steady: the wedge's lowest point Ak0 (HB-7).
    WedgeMin,
    /// 2, steady: the area ∫ Ak_w dΩ under the wedge (HB-7).
    WedgeArea,
    /// Transient, from the basins: min over Ω of Ak_I, where the GIM falls
    /// through its threshold ([`crate::design::integrity`]; only when
    /// [`DesignOptions::integrity`] is set).
    IntegrityMin,
}

impl DesignCriterion {
    /// All four, in the order of [SCT].
    pub const ALL: [DesignCriterion; 4] = [
        Self::MelnikovMin,
        Self::MelnikovArea,
        Self::WedgeMin,
        Self::WedgeArea,
    ];

    /// The criteria `opts` computes: [`Criterion::ALL`], then
    /// [`Criterion::IntegrityMin`] when [`DesignOptions::integrity`] is set.
    pub fn enabled(opts: &DesignOptions) -> Vec<DesignCriterion> {
        let mut v = Self::ALL.to_vec();
        if opts.integrity.is_some() {
            v.push(Self::IntegrityMin);
        }
        v
    }

    /// A short name (file names, tables).
    pub fn name(&self) -> &'static str {
        match self {
            Self::MelnikovMin => "melnikov_min",
            Self::MelnikovArea => "melnikov_area",
            Self::WedgeMin => "wedge_min",
            Self::WedgeArea => "wedge_area",
            Self::IntegrityMin => "integrity_min",
        }
    }

    /// The criterion's value in `s` (None: the wedge has no lowest point).
    pub fn value(&self, s: &DesignScores) -> Option<f64> {
        match self {
            Self::MelnikovMin => Some(s.melnikov_ak_min),
            Self::MelnikovArea => Some(s.melnikov_area),
            Self::WedgeMin => s.wedge_ak0,
            Self::WedgeArea => Some(s.wedge_area),
            Self::IntegrityMin => s.integrity_ak_min,
        }
    }
}

/// The criteria of one design (a1, a2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DesignScores {
    /// a1.
    pub a1: f64,
    /// a2.
    pub a2: f64,
    /// ∫₀¹ R dx.
    pub energy: f64,
    /// Melnikov criterion 1: min Ak_M over [Ω1, Ω2].
    pub melnikov_ak_min: f64,
    /// Ω there.
    pub melnikov_omega: f64,
    /// Melnikov criterion 2: ∫ Ak_M dΩ.
    pub melnikov_area: f64,
    /// The wedge's (HB-7) lowest Ak0 (None: no boundary on the grid).
    pub wedge_ak0: Option<f64>,
    /// Ω there.
    pub wedge_omega: Option<f64>,
    /// ∫ Ak_w dΩ under the wedge (HB-7; gaps skipped).
    pub wedge_area: f64,
    /// The one-harmonic balance's lowest Ak0 (comparison), if asked.
    pub one_harmonic_ak0: Option<f64>,
    /// The one-harmonic balance's wedge area, if asked.
    pub one_harmonic_area: Option<f64>,
    /// Under [`OmegaBand::Breaking`], the Melnikov area's [Ω1, Ω2] and
    /// which ends are breaking-line crossings (None: the given band).
    #[serde(default)]
    pub melnikov_band: Option<Band>,
    /// The same for the wedge's area.
    #[serde(default)]
    pub wedge_band: Option<Band>,
    /// The same for the one-harmonic wedge's area.
    #[serde(default)]
    pub one_harmonic_band: Option<Band>,
    /// The integrity criterion min Ak_I, if asked (None: not asked, or no
    /// cliff below its f_max).
    #[serde(default)]
    pub integrity_ak_min: Option<f64>,
    /// Ω there.
    #[serde(default)]
    pub integrity_omega: Option<f64>,
}

/// The settings of a design map that every spelling of a design request
/// shares ([`DesignOptions`], and [`crate::design::DesignSpec`] of the CLI
/// and Python): ζ and φ_v, the Ω axis and the wedge's methods, the bounds
/// and grid of (a1, a2), the optimiser's iterations and the area
/// criteria's band. Each field has its default ([`Default`]); flattened
/// into both, so that their keys are these fields' names.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct DesignMapOptions {
    /// The damping ratio ζ.
    pub zeta: f64,
    /// φ_v (deg) for Ak (and constraint (b)'s scale).
    pub phi_v_deg: f64,
    /// Ω1, the lowest Ω (and the area criteria's lower limit).
    pub omega_min: f64,
    /// Ω2.
    pub omega_max: f64,
    /// Points along Ω per design.
    pub omega_points: usize,
    /// The wedge's method (`hb-7` by default; `hb-N` or `shooting`).
    pub method: String,
    /// Also the one-harmonic balance (`hb`) for comparison.
    pub one_harmonic: bool,
    /// The largest F followed along each response.
    pub f_max: f64,
    /// The bounds of a1.
    pub a1_range: (f64, f64),
    /// The bounds of a2.
    pub a2_range: (f64, f64),
    /// Map points per axis (a1 and a2; along a1 under a fixed energy).
    pub grid: usize,
    /// Nelder–Mead iterations per optimum.
    pub max_iters: u64,
    /// Criterion 2's [Ω1, Ω2]: the given [Ω_min, Ω_max], or per design
    /// where each curve crosses the breaking-wave line
    /// ([`crate::design::band`]).
    pub omega_band: OmegaBand,
}

impl Default for DesignMapOptions {
    fn default() -> Self {
        Self {
            zeta: 0.1,
            phi_v_deg: 50.0,
            omega_min: 0.5,
            omega_max: 1.3,
            omega_points: 21,
            method: "hb-7".into(),
            one_harmonic: true,
            f_max: 1.0,
            a1_range: (-2.0, 2.0),
            a2_range: (-2.0, 4.0),
            grid: 21,
            max_iters: 25,
            omega_band: OmegaBand::Given,
        }
    }
}

/// What to map and optimise: the map's settings, the constraint and the
/// integrity criterion. Unknown keys are refused (serde's check of the
/// keys left over after the flattened [`DesignMapOptions`] took its own).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DesignOptions {
    /// The map's settings (their keys flattened into this struct's).
    #[serde(flatten)]
    pub map: DesignMapOptions,
    /// The constraint (by default (c), [`Constraint::Free`]).
    pub constraint: Constraint,
    /// The integrity criterion's settings (None, the default: not computed).
    pub integrity: Option<IntegrityOptions>,
}

fn range(name: &'static str, (lo, hi): (f64, f64)) -> Result<()> {
    if lo.is_finite() && hi.is_finite() && lo < hi {
        Ok(())
    } else {
        Err(CapsizeError::InvalidParameter {
            name,
            reason: format!("need finite lo < hi, got [{lo}, {hi}]"),
        })
    }
}

impl DesignOptions {
    /// The options of the single-point route ([`capsize_diagram`], as
    /// `capsize loci` builds them).
    pub fn diagram_options(&self) -> DiagramOptions {
        let mut methods = vec![self.map.method.clone()];
        if self.map.one_harmonic {
            methods.push("hb".into());
        }
        DiagramOptions {
            omega_min: self.map.omega_min,
            omega_max: self.map.omega_max,
            points: self.map.omega_points,
            methods,
            f_max: self.map.f_max,
            phi_v_deg: Some(self.map.phi_v_deg),
            ..DiagramOptions::default()
        }
    }

    /// Checks the bounds, and that the admissible region and the constraint
    /// leave some design inside them.
    pub fn check(&self) -> Result<()> {
        positive("zeta", self.map.zeta)?;
        range("a1 bounds", self.map.a1_range)?;
        range("a2 bounds", self.map.a2_range)?;
        if !(2..=401).contains(&self.map.grid) {
            return Err(CapsizeError::InvalidParameter {
                name: "grid",
                reason: format!("must be 2..=401, got {}", self.map.grid),
            });
        }
        let (l1, h1) = self.map.a1_range;
        let (l2, h2) = self.map.a2_range;
        // a2_max increases with a1: the box meets the region iff its
        // lowest a2 lies below the edge at its largest a1.
        if l2 >= a2_max(h1) {
            return Err(CapsizeError::InvalidParameter {
                name: "a1, a2 bounds",
                reason: format!(
                    "a1 in [{l1}, {h1}], a2 in [{l2}, {h2}] exclude the whole admissible region (a2 < a2_max(a1) = {} at a1 = {h1})",
                    a2_max(h1)
                ),
            });
        }
        if let Constraint::FixedEnergy { energy } = self.constraint {
            if !energy.is_finite() {
                return Err(CapsizeError::InvalidParameter {
                    name: "energy",
                    reason: format!("must be finite, got {energy}"),
                });
            }
            // The line a2 = 9 + 3a1 − 24E inside the box: an a1 interval.
            let line = |a1: f64| 9.0 + 3.0 * a1 - 24.0 * energy;
            let lo = l1.max((l2 - 9.0 + 24.0 * energy) / 3.0);
            let hi = h1.min((h2 - 9.0 + 24.0 * energy) / 3.0);
            // a2_max − line is concave with its maximum at a1 = −5.
            let feasible = lo <= hi && {
                let a = (-5.0f64).clamp(lo, hi);
                a2_max(a) > line(a)
            };
            if !feasible {
                return Err(CapsizeError::InvalidParameter {
                    name: "energy",
                    reason: format!(
                        "no admissible curve with a1 in [{l1}, {h1}], a2 in [{l2}, {h2}] has (9 + 3·a1 − a2)/24 = {energy}"
                    ),
                });
            }
        }
        self.diagram_options().omegas()?;
        self.map
            .method
            .parse::<capsize_roll::wedge::ResponseMethod>()
            .map_err(|e| CapsizeError::InvalidParameter {
                name: "method",
                reason: e.to_string(),
            })?;
        positive("f_max", self.map.f_max)?;
        positive("phi_v", self.map.phi_v_deg)?;
        if let Some(i) = &self.integrity {
            i.check()?;
        }
        crate::design::check_imo(self)
    }

    /// The design's point from the optimiser's parameters.
    pub(crate) fn point(&self, p: &[f64]) -> (f64, f64) {
        match self.constraint {
            Constraint::Free | Constraint::ImoAreas { .. } => (p[0], p[1]),
            Constraint::FixedEnergy { energy } => (p[0], 9.0 + 3.0 * p[0] - 24.0 * energy),
        }
    }

    pub(crate) fn in_bounds(&self, a1: f64, a2: f64) -> bool {
        let (l1, h1) = self.map.a1_range;
        let (l2, h2) = self.map.a2_range;
        a1 >= l1
            && a1 <= h1
            && a2 >= l2
            && a2 <= h2
            && match self.constraint {
                Constraint::ImoAreas { gm_m, phi_v_deg } => meets_imo(a1, a2, gm_m, phi_v_deg),
                _ => true,
            }
    }
}

/// The number of points per axis on which [`check_imo`] looks for a
/// feasible design (at least the map's).
pub const IMO_CHECK_GRID: usize = 101;

/// Checks constraint (b) of `opts`: GM and φ_v valid, φ_v the options' own,
/// and some admissible design on an [`IMO_CHECK_GRID`]² (or the map's, if
/// finer) grid of the bounds meeting IS Code 2.2; otherwise an error naming
/// the criteria that fail at the design closest to passing (the largest
/// least relative margin).
pub fn check_imo(opts: &DesignOptions) -> Result<()> {
    let Constraint::ImoAreas { gm_m, phi_v_deg } = opts.constraint else {
        return Ok(());
    };
    check_scale(gm_m, phi_v_deg)?;
    if phi_v_deg != opts.map.phi_v_deg {
        return Err(CapsizeError::InvalidParameter {
            name: "phi_v",
            reason: format!(
                "constraint (b) fixes φ_v = {phi_v_deg}° but the options' φ_v is {}°: give one",
                opts.map.phi_v_deg
            ),
        });
    }
    let n = IMO_CHECK_GRID.max(opts.map.grid);
    let ax = |(lo, hi): (f64, f64), i: usize| lo + (hi - lo) * i as f64 / (n - 1) as f64;
    // The design closest to passing: the largest worst relative margin.
    let mut best: Option<(f64, f64, f64, String)> = None;
    for j in 0..n {
        for i in 0..n {
            let (a1, a2) = (ax(opts.map.a1_range, i), ax(opts.map.a2_range, j));
            if admissible(a1, a2).is_err() {
                continue;
            }
            let c = imo_criteria(a1, a2, gm_m, phi_v_deg)?;
            if c.iter().all(|c| c.pass) {
                return Ok(());
            }
            let worst = c
                .iter()
                .map(|c| c.margin.map_or(f64::NEG_INFINITY, |m| m / c.required))
                .fold(f64::INFINITY, f64::min);
            let failing: Vec<String> = c
                .iter()
                .filter(|c| !c.pass)
                .map(|c| match c.actual {
                    Some(a) => format!("{} = {a:.4} {} < {}", c.name, c.unit, c.required),
                    None => format!("{} not reached (the curve ends at φ_v)", c.name),
                })
                .collect();
            let name = failing.join("; ");
            if best.as_ref().is_none_or(|b| worst > b.2) {
                best = Some((a1, a2, worst, name));
            }
        }
    }
    let (l1, h1) = opts.map.a1_range;
    let (l2, h2) = opts.map.a2_range;
    Err(CapsizeError::InvalidParameter {
        name: "constraint (b)",
        reason: match best {
            Some((a1, a2, _, why)) => format!(
                "no admissible curve with a1 in [{l1}, {h1}], a2 in [{l2}, {h2}] meets IS Code 2.2 at GM = {gm_m} m, φ_v = {phi_v_deg}° (searched a {n}×{n} grid); the closest, ({a1:.4}, {a2:.4}), fails {why}"
            ),
            None => format!(
                "no admissible curve with a1 in [{l1}, {h1}], a2 in [{l2}, {h2}] at all (searched a {n}×{n} grid)"
            ),
        },
    })
}

/// Under constraint (b), the IS Code criteria that fail half a map cell
/// away from `(a1, a2)` along a1 or a2 (the optimum lies on the boundary of
/// the feasible region), in words; None otherwise.
pub fn imo_edge(opts: &DesignOptions, (a1, a2): (f64, f64)) -> Option<String> {
    let Constraint::ImoAreas { gm_m, phi_v_deg } = opts.constraint else {
        return None;
    };
    let h1 = 0.5 * (opts.map.a1_range.1 - opts.map.a1_range.0) / (opts.map.grid - 1) as f64;
    let h2 = 0.5 * (opts.map.a2_range.1 - opts.map.a2_range.0) / (opts.map.grid - 1) as f64;
    let mut names: Vec<String> = Vec::new();
    for (d1, d2) in [(h1, 0.0), (-h1, 0.0), (0.0, h2), (0.0, -h2)] {
        let Ok(c) = imo_criteria(a1 + d1, a2 + d2, gm_m, phi_v_deg) else {
            continue;
        };
        for c in c.iter().filter(|c| !c.pass) {
            if !names.contains(&c.name) {
                names.push(c.name.clone());
            }
        }
    }
    (!names.is_empty()).then(|| {
        format!(
            "the IS Code 2.2 boundary ({} fails half a cell away)",
            names.join("; ")
        )
    })
}

/// The map's designs that meet the constraint (true for all under (a) and
/// (c)), in the order of `points`.
pub fn feasible(opts: &DesignOptions, points: &[(f64, f64)]) -> Vec<bool> {
    points
        .iter()
        .map(|&(a1, a2)| match opts.constraint {
            Constraint::ImoAreas { gm_m, phi_v_deg } => meets_imo(a1, a2, gm_m, phi_v_deg),
            _ => true,
        })
        .collect()
}
