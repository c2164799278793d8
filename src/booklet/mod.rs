//! The stability booklet of a ship: for each loading condition, the
//! equilibrium and hydrostatics, the GZ curve with free trim (the liquids
//! moving), θf and the deck-immersion angle, the IS Code 2008 criteria of
//! Part A 2.2 and 2.3, and KN cross curves with free trim at the
//! condition's LCG.
//!
//! Free surfaces are taken two ways, both reported:
//! - exactly: every liquid moves with the waterplane at every heel and trim
//!   ([`capsize_hydro::tank`]), the "actual moment of fluid transfer for each
//!   angle of heel" that the Code (Part B, 3.1) allows; the verdicts use it;
//! - conventionally: G raised by ΣFSM/Δ, FSM = ρ_f·μ·i_t, the liquids frozen.

use crate::error::Result;
use crate::loading::LoadingCondition;
use crate::ship_file::ShipFile;
use capsize_hydro::Hull;
use capsize_hydro::math::Vec3;
use capsize_hydro::openings::Opening;
use rayon::prelude::*;
use serde::Serialize;
use std::path::Path;

mod hydrostatic_table;

pub use crate::intact::{
    BookletOptions, Draughts, FreeTrimGz, GzLine, HEEL_TOL_DEG, JudgedPage, KG_TOL_M, KnTable,
    LimitingKg, LimitingKgPoint, MarkDraught, WeatherAreas, WeatherPage, WeatherSection,
    displacement_span, draughts, limiting_kg, weather_areas,
};
use crate::intact::{Judging, judge};
pub use hydrostatic_table::{HydrostaticRow, HydrostaticTable, hydrostatic_table, sounding_tables};

/// One loading condition's page of the booklet. A condition that cannot be
/// judged (no equilibrium, a solver failure) still has its page: the
/// loading, `judged` absent, FAIL, and the reason in `failures`.
#[derive(Debug, Clone, Serialize)]
pub struct ConditionPage {
    /// The condition: items, tanks, Δ, G, FSM, KG_fluid.
    pub condition: LoadingCondition,
    /// What was computed (its fields sit beside `condition` in the JSON);
    /// absent when the condition could not be judged.
    #[serde(flatten)]
    pub judged: Option<JudgedPage>,
    /// Whether every criterion judged passes (false when any is not
    /// assessed).
    pub pass: bool,
    /// Why the condition fails or could not be judged, in words: GM ≤ 0 and
    /// the angle of loll, the deck edge under water and the freeboard, a
    /// criterion not met or not assessed.
    pub failures: Vec<String>,
    /// Notes on what was or could not be judged.
    pub notes: Vec<String>,
    /// The hydrostatic table against draught at the condition's trim (level
    /// trim when it has no equilibrium), G at the condition's.
    pub hydrostatic_table: Option<HydrostaticTable>,
    /// Every tank's sounding table at the condition's trim.
    pub soundings: Vec<capsize_hydro::SoundingTable>,
}

/// A ship's stability booklet.
#[derive(Debug, Clone, Serialize)]
pub struct Booklet {
    /// The ship's name.
    pub name: String,
    /// The hull's source.
    pub hull_source: String,
    /// The hull's triangles.
    pub triangles: usize,
    /// What was done to the hull's mesh as it was read (units, scaling,
    /// welding, mirroring, the deck closed), in words.
    pub mesh_repairs: Vec<String>,
    /// Doubts about the mesh (e.g. an implausible size), in words.
    pub mesh_warnings: Vec<String>,
    /// Water density ρ (t/m³).
    pub rho: f64,
    /// The options.
    pub options: BookletOptions,
    /// The openings.
    pub openings: Vec<Opening>,
    /// One page per loading condition, every condition given.
    pub pages: Vec<ConditionPage>,
    /// The limiting KG curve over the KN displacements (`[booklet]
    /// limiting_kg`, on by default); none when not asked or it could not be
    /// computed (then `limiting_kg_note` says why).
    pub limiting_kg: Option<LimitingKg>,
    /// Why the limiting KG curve is absent, when it was asked for.
    pub limiting_kg_note: Option<String>,
    /// The second-generation criteria of every condition and their limiting
    /// KG curves, when the file has an `[sgisc]` table.
    pub sgisc: Option<crate::sgisc::SgiscReport>,
    /// Why the second-generation criteria are absent though asked for.
    pub sgisc_note: Option<String>,
}

impl Booklet {
    /// Whether every condition passes.
    pub fn all_pass(&self) -> bool {
        self.pages.iter().all(|p| p.pass)
    }
}

/// The booklet of the ship in `file` (files relative to `base`).
///
/// Each condition is computed on its own: a condition that cannot be judged
/// gets a FAIL page saying why, and the others are unaffected. The file
/// itself (hull, tanks, openings, wind, a loading heavier than the hull can
/// float) is checked first, and an error there is returned.
pub fn booklet(file: &ShipFile, base: &Path) -> Result<Booklet> {
    booklet_with(file, base, crate::progress::NO_PROGRESS)
}

/// [`booklet`], reporting to `progress` as each condition's page and the
/// limiting KG curve finish.
pub fn booklet_with(
    file: &ShipFile,
    base: &Path,
    progress: crate::progress::Progress<'_>,
) -> Result<Booklet> {
    let Judging {
        opts,
        hull,
        conditions,
        loads,
        kn_masses,
        geometry,
    } = Judging::of(file, base)?;
    let parts =
        crate::progress::Counter::new(conditions.len() + usize::from(opts.limiting_kg), progress);
    let pages = conditions
        .into_par_iter()
        .zip(loads)
        .map(|(c, load)| {
            let page = judge(file, &hull, &geometry, &c, &load, &opts, &kn_masses);
            parts.add(1);
            (c, page)
        })
        .map(|(c, page)| match page {
            Ok((judged, failures, notes)) => ConditionPage {
                condition: c,
                judged: Some(judged),
                pass: failures.is_empty(),
                failures,
                notes,
                hydrostatic_table: None,
                soundings: vec![],
            },
            Err(e) => ConditionPage {
                failures: vec![format!("the condition could not be judged: {e}")],
                condition: c,
                judged: None,
                pass: false,
                notes: vec![],
                hydrostatic_table: None,
                soundings: vec![],
            },
        })
        .collect();
    let mut pages: Vec<ConditionPage> = pages;
    let table_draughts = opts
        .hydrostatic_draughts_m
        .clone()
        .unwrap_or_else(|| hydrostatic_table::default_draughts(&pages, &hull));
    let tanks = file.tanks(&hull, base)?;
    pages.par_iter_mut().for_each(|p| {
        let trim = p.judged.as_ref().map_or(0.0, |j| j.equilibrium.trim_deg);
        match hydrostatic_table(
            &hull,
            file.hull.rho,
            opts.perpendiculars_m,
            trim,
            Vec3::from(p.condition.g_m),
            &table_draughts,
        ) {
            Ok(t) => p.hydrostatic_table = Some(t),
            Err(e) => p
                .notes
                .push(format!("the hydrostatic table could not be computed: {e}")),
        }
        match sounding_tables(&tanks, trim, opts.sounding_steps) {
            Ok(t) => p.soundings = t,
            Err(e) => p
                .notes
                .push(format!("the sounding tables could not be computed: {e}")),
        }
    });
    let (limiting, limiting_kg_note) = if opts.limiting_kg {
        match limiting_kg(&hull, &geometry.openings, &kn_masses, file.hull.rho, &opts) {
            Ok(l) => (Some(l), None),
            Err(e) => (
                None,
                Some(format!("the limiting KG curve could not be computed: {e}")),
            ),
        }
    } else {
        (None, None)
    };
    if opts.limiting_kg {
        parts.add(1);
    }
    // The second-generation criteria, when the file has an `[sgisc]` table;
    // their failure is a note, never a lost booklet.
    let (sgisc, sgisc_note) = match &file.sgisc {
        None => (None, None),
        Some(_) => match crate::sgisc::sgisc(file, base, None) {
            Ok(r) => (Some(r), None),
            Err(e) => (
                None,
                Some(format!(
                    "the second-generation criteria could not be assessed: {e}"
                )),
            ),
        },
    };
    Ok(Booklet {
        name: file.name.clone(),
        hull_source: file.hull.source.clone(),
        triangles: hull.triangle_count(),
        mesh_repairs: hull.notes().to_vec(),
        mesh_warnings: hull.warnings().to_vec(),
        rho: file.hull.rho,
        options: opts,
        openings: file.openings.clone(),
        pages,
        limiting_kg: limiting,
        limiting_kg_note,
        sgisc,
        sgisc_note,
    })
}
