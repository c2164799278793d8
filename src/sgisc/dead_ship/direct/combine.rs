//! The long-term index of the direct assessment from its sea states
//! ([`combine`]), and the levels compared with it in words
//! ([`comparison`], [`conservatism`]).

use super::super::level2::{R_DS0, T_EXP_S};
use super::{DirectCell, DirectPlan, FLOOR, MIN_EVENTS, invalid};
use crate::error::Result;
use crate::seas::SeasMethod;
use crate::sgisc::{DirectAssessment, Intermediate};
use serde::Serialize;

/// Whether a level's index is conservative against a direct interval.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Conservatism {
    /// The level's index lies at or above the direct upper bound.
    Conservative,
    /// At or below the direct lower bound.
    NotConservative,
    /// Inside the interval.
    Undecided,
}

/// C_level against the direct interval [lower, upper]: ≥ upper
/// conservative, ≤ lower not conservative, otherwise undecided (a point
/// interval equal to C_level counts as conservative).
pub fn conservatism(c_level: f64, lower: f64, upper: f64) -> Conservatism {
    if c_level >= upper {
        Conservatism::Conservative
    } else if c_level <= lower {
        Conservatism::NotConservative
    } else {
        Conservatism::Undecided
    }
}

fn times(a: f64, b: f64) -> String {
    if a > 0.0 && b > 0.0 {
        let r = a / b;
        if r >= 1.0 {
            format!("{r:.3} times")
        } else {
            format!("1/{:.3} of", 1.0 / r)
        }
    } else {
        "not comparable with (one is 0)".into()
    }
}

/// The comparison of the levels with the direct result, in words: Level
/// 2's C against the direct interval [lower, upper] (central `central`),
/// and Level 1's verdict (its index is an area ratio, not a probability)
/// against the direct verdict on R_DS0.
pub fn comparison(
    level1_pass: Option<bool>,
    level2_index: Option<f64>,
    lower: f64,
    central: f64,
    upper: f64,
) -> Vec<String> {
    let mut out = vec![];
    match level2_index {
        None => out.push("Level 2 was not assessed: nothing to compare".into()),
        Some(c) => out.push(match conservatism(c, lower, upper) {
            Conservatism::Conservative => format!(
                "Level 2 is conservative: its C = {c:.4e} ≥ the direct upper bound {upper:.4e} \
                 ({} the direct C = {central:.4e})",
                times(c, central)
            ),
            Conservatism::NotConservative => format!(
                "Level 2 is not conservative: its C = {c:.4e} ≤ the direct lower bound {lower:.4e} \
                 ({} the direct C = {central:.4e})",
                times(c, central)
            ),
            Conservatism::Undecided => format!(
                "undecided for Level 2: its C = {c:.4e} lies inside the direct interval \
                 [{lower:.4e}, {upper:.4e}] (direct C = {central:.4e}); more simulated hours \
                 would narrow it"
            ),
        }),
    }
    let direct = if upper <= R_DS0 {
        Some(true)
    } else if lower > R_DS0 {
        Some(false)
    } else {
        None
    };
    let word = |p: bool| if p { "passes" } else { "fails" };
    out.push(match (level1_pass, direct) {
        (None, _) => "Level 1 was not assessed: nothing to compare".into(),
        (Some(l1), None) => format!(
            "undecided for Level 1 (which {}): the direct interval [{lower:.4e}, {upper:.4e}] \
             straddles R_DS0 = {R_DS0}",
            word(l1)
        ),
        (Some(true), Some(false)) => format!(
            "Level 1 is not conservative: it passes, but the direct C ≥ {lower:.4e} > R_DS0 = \
             {R_DS0} fails (compared by verdict: Level 1's index is an area ratio)"
        ),
        (Some(false), Some(true)) => format!(
            "Level 1 is conservative: it fails, but the direct C ≤ {upper:.4e} ≤ R_DS0 = {R_DS0} \
             passes (compared by verdict: Level 1's index is an area ratio)"
        ),
        // The same verdict both ways.
        (Some(l1), Some(_)) => format!(
            "Level 1 {} and so does the direct assessment (C in [{lower:.4e}, {upper:.4e}] against \
             R_DS0 = {R_DS0}): consistent (compared by verdict)",
            word(l1)
        ),
    });
    out
}

/// The direct assessment from the plan and its simulated cells (in the
/// plan's order): C_direct, its interval and the comparison.
pub fn combine(plan: &DirectPlan, cells: &[DirectCell]) -> Result<DirectAssessment> {
    if cells.len() != plan.jobs.len() || cells.iter().zip(&plan.jobs).any(|(c, j)| c.cell != j.cell)
    {
        return Err(invalid(
            "dead ship direct cells",
            format!(
                "expected the plan's {} cells in order ({:?}), got {:?}",
                plan.jobs.len(),
                plan.jobs.iter().map(|j| j.cell).collect::<Vec<_>>(),
                cells.iter().map(|c| c.cell).collect::<Vec<_>>()
            ),
        ));
    }
    let exact: f64 = plan.exact_weights.iter().fold(0.0, |a, w| a + w);
    let (mut central, mut lower, mut upper) = (0.0, 0.0, 0.0);
    for c in cells {
        central += c.weight * c.c_s.unwrap_or(0.0);
        lower += c.weight * c.c_s_lower;
        upper += c.weight * c.c_s_upper;
    }
    let simulated = central;
    central += exact + plan.not_run.level2_sum;
    lower += exact;
    upper += exact + plan.not_run.level2_sum;
    let st = &plan.settings;
    let split = cells
        .iter()
        .filter(|c| c.method == SeasMethod::SplitTime)
        .count();
    let bounded = cells.iter().filter(|c| c.rate_per_h.is_none()).count();
    let method = format!(
        "Monte Carlo of the nonlinear roll equation of Level 2 (its curve as the wind sees it, its \
         damping ζ per sea state ({}), its wave-slope and gust spectra and its steady wind heel), \
         capsize on leaving (φ_c−, φ_c+); {} of the {} sea states simulated (the cells carrying {}% \
         of Level 2's C, at most {}), {} h each, seed {}, {} components (Rayleigh amplitudes, one FFT \
         record per realisation), {} steps per natural \
         period; split-time (leeward only) where brute force saw fewer than {MIN_EVENTS} capsizes \
         ({split} cells){}; {} cells whose wind alone capsizes the ship at C_S = 1; the {} cells \
         not simulated ({} of them with Level 2's C_S < {FLOOR:e}) taken at their Level 2 value \
         {:.4e} in C_direct and its upper bound, at 0 in its lower bound",
        plan.damping,
        cells.len(),
        plan.table_cells,
        100.0 * st.coverage,
        st.cells,
        st.hours,
        st.seed,
        st.components,
        st.steps_per_period,
        if bounded > 0 {
            format!(", {bounded} cells only bounded (counted at 0 in C_direct)")
        } else {
            String::new()
        },
        plan.exact_weights.len(),
        plan.not_run.cells,
        plan.not_run.below_floor,
        plan.not_run.level2_sum
    );
    let mut intermediates = vec![
        Intermediate::new(
            "C_direct,lower",
            lower,
            "",
            "Σ W·C_S at the lower ends of the 95% intervals",
        ),
        Intermediate::new(
            "C_direct,upper",
            upper,
            "",
            "Σ W·C_S at the upper ends (the cells not simulated at Level 2)",
        ),
        Intermediate::new(
            "C_sim",
            simulated,
            "",
            "Σ W·C_S,direct over the simulated cells",
        ),
        Intermediate::new(
            "cells simulated",
            cells.len() as f64,
            "",
            "sea states simulated",
        ),
        Intermediate::new(
            "cells exact",
            plan.exact_weights.len() as f64,
            "",
            "sea states whose wind alone capsizes the ship (C_S = 1)",
        ),
        Intermediate::new(
            "cells not simulated",
            plan.not_run.cells as f64,
            "",
            "sea states beyond the coverage or the cell limit, or below the floor",
        ),
        Intermediate::new(
            "C_2,not simulated",
            plan.not_run.level2_sum,
            "",
            "Level 2's Σ W·C_S over the cells not simulated",
        ),
        Intermediate::new("hours", st.hours, "h", "simulated per sea state"),
        Intermediate::new("T_exp", T_EXP_S, "s", "exposure time of each sea state"),
    ];
    for (n, c) in cells.iter().enumerate() {
        let n = n + 1;
        let from_rest = if c.transient_periods == 0.0 {
            ", from rest with no transient"
        } else {
            ""
        };
        let how = match (c.method, c.rate_per_h) {
            (SeasMethod::SplitTime, _) => "split-time".to_string(),
            (_, None) => format!(
                "brute force, no capsize in {:.0} h: an upper bound",
                c.brute_force.exposure_h
            ),
            _ => format!(
                "brute force, {} capsizes in {:.0} h{from_rest}",
                c.brute_force.capsizes, c.brute_force.exposure_h
            ),
        };
        let tag = format!("cell {n} (Hs {} m, Tz {} s)", c.hs_m, c.tz_s);
        intermediates.push(Intermediate::new(&format!("W[{n}]"), c.weight, "", &tag));
        intermediates.push(Intermediate::new(
            &format!("C_S,2[{n}]"),
            c.c_s_level2,
            "",
            "Level 2's short-term probability",
        ));
        if let Some(v) = c.c_s {
            intermediates.push(Intermediate::new(
                &format!("C_S,direct[{n}]"),
                v,
                "",
                &format!("the simulated short-term probability ({how})"),
            ));
        }
        intermediates.push(Intermediate::new(
            &format!("C_S,direct,lower[{n}]"),
            c.c_s_lower,
            "",
            "its 95% interval, lower end",
        ));
        intermediates.push(Intermediate::new(
            &format!("C_S,direct,upper[{n}]"),
            c.c_s_upper,
            "",
            &format!("its 95% interval, upper end ({how})"),
        ));
    }
    let mut comparison = comparison(plan.level1_pass, plan.level2_index, lower, central, upper);
    // Which cells carry each sum.
    if central > 0.0 {
        let mut order: Vec<&DirectCell> = cells.iter().collect();
        order.sort_by(|a, b| {
            (b.weight * b.c_s.unwrap_or(0.0)).total_cmp(&(a.weight * a.c_s.unwrap_or(0.0)))
        });
        let top: Vec<String> = order
            .iter()
            .take(3)
            .filter(|c| c.c_s.is_some_and(|v| v > 0.0))
            .map(|c| {
                format!(
                    "Hs {} m, Tz {} s ({:.1}%)",
                    c.hs_m,
                    c.tz_s,
                    100.0 * c.weight * c.c_s.unwrap_or(0.0) / central
                )
            })
            .collect();
        if !top.is_empty() {
            comparison.push(format!("the direct C is dominated by {}", top.join(", ")));
        }
    }
    if let (Some(c2), Some(first)) = (plan.level2_index, plan.jobs.first())
        && c2 > 0.0
    {
        comparison.push(format!(
            "Level 2's largest cell is Hs {} m, Tz {} s ({:.1}% of its C){}",
            first.hs_m,
            first.tz_s,
            100.0 * first.weight * first.c_s_level2 / c2,
            if plan.exact_weights.is_empty() {
                String::new()
            } else {
                format!("; the cells whose wind alone capsizes the ship carry {exact:.4e} in both")
            }
        ));
    }
    Ok(DirectAssessment {
        method,
        index: central,
        index_name: "C_direct".into(),
        intermediates,
        comparison,
    })
}
