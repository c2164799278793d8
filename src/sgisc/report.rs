//! The second-generation assessment of a ship file: every loading
//! condition's page (each computed on its own: one that cannot be assessed
//! says why, the others are unaffected) and the limiting KG curves.

use super::dead_ship::{DirectCell, DirectPlan};
use super::inputs::{LIMITING_POINTS, LIMITING_TOLERANCE_M};
use super::{Context, SgiscLimiting, SgiscPage, limiting};
use crate::error::Result;
use crate::progress::{Counter, NO_PROGRESS, Progress};
use crate::ship_file::ShipFile;
use rayon::prelude::*;
use serde::Serialize;
use std::path::Path;

/// One condition's second-generation page, or why it could not be
/// assessed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SgiscCondition {
    /// The condition's name.
    pub name: String,
    /// The assessment; none when the condition could not be assessed.
    pub page: Option<SgiscPage>,
    /// Why it could not be assessed.
    pub error: Option<String>,
}

/// The second-generation assessment of a ship.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SgiscReport {
    /// The ship's name.
    pub name: String,
    /// The hull's source.
    pub hull_source: String,
    /// One entry per loading condition (the file's `[loading]` alone when it
    /// has no conditions).
    pub conditions: Vec<SgiscCondition>,
    /// The limiting KG curves, unless `[sgisc] limiting_kg = false` or they
    /// could not be computed (then `limiting_note` says why).
    pub limiting: Option<SgiscLimiting>,
    /// Why the limiting curves are absent, when they were asked for.
    pub limiting_note: Option<String>,
    /// Every line, over all conditions and levels, on what could not be
    /// checked against the Circular's own text (each once).
    pub unverified: Vec<String>,
}

impl SgiscReport {
    /// Whether every condition was assessed and passes every mode.
    pub fn all_pass(&self) -> bool {
        self.conditions
            .iter()
            .all(|c| c.page.as_ref().is_some_and(SgiscPage::pass))
    }
}

/// The assessment of every condition of `file` (files relative to
/// `base`), or of `condition` alone.
pub fn sgisc(file: &ShipFile, base: &Path, condition: Option<&str>) -> Result<SgiscReport> {
    sgisc_with(file, base, condition, NO_PROGRESS)
}

/// The conditions [`sgisc`] assesses, in order: `condition` alone (an
/// error naming the others when the file has no such condition), else
/// every `[[conditions]]`, else the file's `[loading]` (`None`). The bad
/// inputs or scatter table of `[sgisc]` are the file's error here.
pub fn condition_names(
    file: &ShipFile,
    base: &Path,
    condition: Option<&str>,
) -> Result<Vec<Option<String>>> {
    super::inputs_of(file, base)?;
    let hull = file.hull(base)?;
    let all = file.conditions(&hull, base)?;
    Ok(match condition {
        Some(n) => {
            // Names the conditions when `n` is not one of them.
            file.ship_in(base, Some(n))?;
            vec![Some(n.to_owned())]
        }
        None if all.is_empty() => vec![None],
        None => all.iter().map(|c| Some(c.name.clone())).collect(),
    })
}

/// One condition's page (`None`: the file's `[loading]`), or why it could
/// not be assessed: one entry of [`SgiscReport::conditions`].
pub fn assess_condition(file: &ShipFile, base: &Path, name: Option<&str>) -> SgiscCondition {
    let page = Context::new(file, base, name).and_then(|c| super::assess(&c));
    let name = name.map_or_else(|| file.name.clone(), str::to_owned);
    match page {
        Ok(p) => SgiscCondition {
            name,
            page: Some(p),
            error: None,
        },
        Err(e) => SgiscCondition {
            name,
            page: None,
            error: Some(e.to_string()),
        },
    }
}

/// [`assess_condition`] with dead ship's direct assessment still to run:
/// the entry (its dead ship `direct` none) and the plan, if any, whose
/// cells ([`super::dead_ship::direct::run_cell`]) a front end runs apart
/// and puts back with [`finish_condition_value`].
pub fn condition_parts(
    file: &ShipFile,
    base: &Path,
    name: Option<&str>,
) -> (SgiscCondition, Option<DirectPlan>) {
    let parts = Context::new(file, base, name).and_then(|c| super::assess_planned(&c));
    let name = name.map_or_else(|| file.name.clone(), str::to_owned);
    match parts {
        Ok((p, plan)) => (
            SgiscCondition {
                name,
                page: Some(p),
                error: None,
            },
            plan,
        ),
        Err(e) => (
            SgiscCondition {
                name,
                page: None,
                error: Some(e.to_string()),
            },
            None,
        ),
    }
}

/// The entry of [`condition_parts`], serialised (`condition`), with the
/// direct assessment of `plan` and its `cells` (in the plan's order) put
/// in: the value of [`assess_condition`]'s entry, to the bit.
pub fn finish_condition_value(
    condition: &mut serde_json::Value,
    plan: &DirectPlan,
    cells: &[DirectCell],
) -> Result<()> {
    match condition.get_mut("page") {
        Some(page) if !page.is_null() => super::dead_ship::direct::fill_value(page, plan, cells),
        _ => Err(crate::error::CapsizeError::InvalidParameter {
            name: "sgisc condition",
            reason: "it has no page to put the direct assessment in".into(),
        }),
    }
}

/// The limiting KG curves of [`sgisc`] over every condition, or the note
/// saying why they could not be computed; `None` when `[sgisc]
/// limiting_kg = false`.
#[allow(clippy::type_complexity)]
pub fn limiting_part(
    file: &ShipFile,
    base: &Path,
) -> Result<Option<(Option<SgiscLimiting>, Option<String>)>> {
    let (inputs, _) = super::inputs_of(file, base)?;
    if !inputs.limiting_kg.unwrap_or(true) {
        return Ok(None);
    }
    let hull = file.hull(base)?;
    let all = file.conditions(&hull, base)?;
    let masses = match &inputs.limiting_displacements_t {
        Some(m) => m.clone(),
        None if all.is_empty() => {
            let m = file.ship(base)?.displacement_t()?;
            vec![
                0.8 * m,
                m,
                (1.2 * m).min(0.98 * file.hull.rho * hull.volume()),
            ]
        }
        None => crate::intact::displacement_span(&all, &hull, file.hull.rho, LIMITING_POINTS),
    };
    let tol = inputs.limiting_tolerance_m.unwrap_or(LIMITING_TOLERANCE_M);
    let levels = inputs.levels_of_limiting()?;
    Ok(Some(
        match limiting::limiting_kg(file, base, &masses, &levels, tol) {
            Ok(l) => (Some(l), None),
            Err(e) => (
                None,
                Some(format!("the limiting KG curves could not be computed: {e}")),
            ),
        },
    ))
}

/// [`sgisc`] reporting its progress (one part per condition and one for the
/// limiting curves).
pub fn sgisc_with(
    file: &ShipFile,
    base: &Path,
    condition: Option<&str>,
    progress: Progress<'_>,
) -> Result<SgiscReport> {
    let names = condition_names(file, base, condition)?;
    let (inputs, _) = super::inputs_of(file, base)?;
    let want_limiting = inputs.limiting_kg.unwrap_or(true) && condition.is_none();
    let parts = Counter::new(names.len() + usize::from(want_limiting), progress);
    let conditions: Vec<SgiscCondition> = names
        .par_iter()
        .map(|n| {
            let c = assess_condition(file, base, n.as_deref());
            parts.add(1);
            c
        })
        .collect();
    let (limiting, limiting_note) = if want_limiting {
        let r = limiting_part(file, base)?.unwrap_or((None, None));
        parts.add(1);
        r
    } else {
        (None, None)
    };
    let mut unverified: Vec<String> = vec![];
    for p in conditions.iter().filter_map(|c| c.page.as_ref()) {
        for m in &p.modes {
            for l in [&m.level1, &m.level2] {
                for u in &l.unverified {
                    if !unverified.contains(u) {
                        unverified.push(u.clone());
                    }
                }
            }
        }
    }
    Ok(SgiscReport {
        name: file.name.clone(),
        hull_source: file.hull.source.clone(),
        conditions,
        limiting,
        limiting_note,
        unverified,
    })
}
