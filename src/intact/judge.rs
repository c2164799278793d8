//! One condition judged: its equilibrium, GZ curves, θf, deck immersion
//! and the IS Code 2.2 criteria, with every failure in words.

use super::*;

/// Everything on a condition's page, the failures in words and the notes.
#[allow(clippy::too_many_arguments)]
pub(crate) fn judge(
    file: &ShipFile,
    hull: &Hull,
    geometry: &Geometry,
    condition: &LoadingCondition,
    load: &Loading,
    opts: &BookletOptions,
    kn_masses: &[f64],
) -> Result<(JudgedPage, Vec<String>, Vec<String>)> {
    let rho = file.hull.rho;
    let mut notes = ikeda_notes(file, hull, condition);
    let mut failures = vec![];
    let equilibrium = hull.equilibrium(load, rho)?;
    let upright = hull.upright(load, rho)?;
    let gm = upright.gmt_m.ok_or(CapsizeError::InvalidParameter {
        name: "loading",
        reason: "no centre of gravity".into(),
    })?;
    let o = Orientation {
        axis: opts.axis,
        theta0: upright.trim_deg.to_radians(),
        psi: 0.0,
    };
    let heels = opts.heels();
    let edge = &geometry.deck_edge;
    let gz = GzLine::of(hull.gz_free_trim(load, &heels, &o)?, hull, load, &o, edge)?;
    let g = Vec3::from(condition.g_m);
    let frozen = Loading::from_mass(
        condition.displacement_t,
        rho,
        Vec3::new(g.x, g.y, condition.kg_fluid_m),
    )?;
    // GM_T by the conventional correction: BM_T − (G_fluid − B)·n at the
    // upright waterplane, G_fluid = (x_G, y_G, KG_fluid) with the liquids
    // frozen (the slope of the conventional curve at its start); KM − KG_fluid
    // only at level trim (it is GM·cos θ at a trim θ).
    let gm_conventional = {
        let n = Vec3::from(upright.normal);
        let plane = capsize_hydro::Waterplane::new(n, Vec3::from(upright.cof_m).dot(&n))?;
        hull.hydrostatics(&plane, rho, Some(frozen.g))?
            .gmt_m
            .ok_or(CapsizeError::InvalidParameter {
                name: "loading",
                reason: "no centre of gravity".into(),
            })?
    };
    let gz_conventional = GzLine::of(
        hull.gz_free_trim(&frozen, &heels, &o)?,
        hull,
        &frozen,
        &o,
        edge,
    )?;
    // A list (GZ(0) ≠ 0) or an unstable upright: the curve to starboard too.
    let scale = gz.gz_m.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
    let gz0 = gz.gz_m[0].unwrap_or(0.0);
    let listed = gz0.abs() > 1e-9 * scale.max(1e-3);
    let gz_starboard = if listed || gm <= 0.0 {
        let neg: Vec<f64> = heels.iter().rev().map(|h| -h).collect();
        Some(GzLine::of(
            hull.gz_free_trim(load, &neg, &o)?,
            hull,
            load,
            &o,
            edge,
        )?)
    } else {
        None
    };
    // The judged side: that of the list (GZ(0) < 0 heels the ship to
    // port), port when upright or lolling either way.
    let side = if listed && gz0 > 0.0 { -1.0 } else { 1.0 };
    let exact_side = FreeTrimGz {
        hull,
        load,
        orientation: o,
        side,
    };
    let side_line = if side > 0.0 {
        &gz
    } else {
        gz_starboard.as_ref().unwrap_or(&gz)
    };
    let (sh, sg) = side_table(side_line, side);
    let list = equilibrium_heel(&sh, &sg, &exact_side, scale)?;
    let list_deg = list.map(|l| side * l);
    let angle_of_loll_deg = (gm <= 0.0).then_some(list).flatten().map(|l| side * l);
    let port = |p: f64| if p > 0.0 { "port" } else { "starboard" };
    if gm <= 0.0 {
        failures.push(match list {
            Some(l) => format!(
                "GM_T = {gm:.4} m is not positive: the upright is unstable and the ship lolls to {l:.3}° to {}",
                port(side)
            ),
            None => format!(
                "GM_T = {gm:.4} m is not positive and the ship finds no stable heel within {}°: it capsizes",
                opts.max_heel_deg
            ),
        });
    } else if listed {
        match list {
            Some(l) => notes.push(format!(
                "G lies {:.4} m off the centreline: the ship lists {l:.4}° to {}; the criteria are judged on that side from the listed equilibrium",
                condition.g_m[1],
                port(side)
            )),
            None => failures.push(format!(
                "G lies {:.4} m off the centreline and the ship finds no stable heel within {}° to {}: it capsizes",
                condition.g_m[1],
                opts.max_heel_deg,
                port(side)
            )),
        }
    }
    // θf and the deck immersion on the judged side's own waterplanes.
    let side_curve = |s: f64| -> Option<FreeTrimCurve> {
        if s > 0.0 {
            Some(gz.curve.clone())
        } else {
            gz_starboard.as_ref().map(|l| {
                let mut c = l.curve.clone();
                c.points.reverse();
                c
            })
        }
    };
    let immersion = |s: f64, points: &[Vec3]| -> Result<Option<(f64, usize)>> {
        match side_curve(s) {
            Some(c) => Ok(hull
                .immersion_on_curve(load, &o, &c, points)?
                .map(|(a, k)| (a.abs(), k))),
            None => Ok(None),
        }
    };
    let flooding_on = |s: f64| -> Result<Option<Flooding>> {
        Ok(
            immersion(s, &geometry.openings)?.map(|(angle_deg, k)| Flooding {
                angle_deg,
                opening: file.openings[k].name.clone(),
            }),
        )
    };
    let deck_on =
        |s: f64| -> Result<Option<f64>> { Ok(immersion(s, &geometry.deck_edge)?.map(|(a, _)| a)) };
    let flooding = flooding_on(side)?;
    let deck_immersion_deg = deck_on(side)?;
    let plane = equilibrium_plane(&equilibrium)?;
    let freeboard_m = least_height(&geometry.deck_edge, &plane);
    let draughts = draughts(hull, &plane, opts.perpendiculars_m, &opts.draught_marks);
    if let Some(f) = freeboard_m
        && f < 0.0
    {
        failures.push(format!(
            "the deck edge is under water at equilibrium: the least freeboard is {f:.4} m"
        ));
    }
    if let Some(f) = &flooding
        && f.angle_deg == 0.0
    {
        failures.push(format!(
            "the opening \"{}\" is under water at equilibrium (θf = 0°)",
            f.opening
        ));
    }
    let theta_f = flooding.as_ref().map(|f| f.angle_deg);
    let stability = stability_range(&sh, &sg, list.unwrap_or(0.0), &exact_side)?;
    if stability.is_none() {
        failures.push(format!(
            "no positive stability: GZ is nowhere positive to {} within {}°",
            port(side),
            opts.max_heel_deg
        ));
    }
    let criteria = {
        let from = list.unwrap_or(0.0);
        if sh.len() < 2 || sh.last().is_none_or(|l| *l <= from) {
            vec![]
        } else {
            imo_general_from(&sh, &sg, gm, theta_f, from, Some(&exact_side))?
        }
    };
    let criteria_conventional = {
        let (h, z) = gz_conventional.balanced_run();
        let exact = FreeTrimGz {
            hull,
            load: &frozen,
            orientation: o,
            side: 1.0,
        };
        // From its own equilibrium heel to port when the list is to port.
        let from = if side > 0.0 {
            equilibrium_heel(&h, &z, &exact, scale)?.unwrap_or(0.0)
        } else {
            0.0
        };
        if h.len() < 2 || h.last().is_none_or(|l| *l <= from) {
            vec![]
        } else {
            imo_general_from(&h, &z, gm_conventional, theta_f, from, Some(&exact))?
        }
    };
    if criteria.is_empty() {
        failures.push("2.2 not assessed: the hull does not balance beyond the equilibrium".into());
    }
    for c in criteria.iter().filter(|c| !c.pass) {
        failures.push(match c.actual {
            Some(a) => format!(
                "2.2 {}: {a:.4} {} is below the required {} {}",
                c.name, c.unit, c.required, c.unit
            ),
            None => format!("2.2 {}: not reached on the curve", c.name),
        });
    }
    if !gz.curve.unbalanced_intervals_deg.is_empty() {
        notes.push(format!(
            "the hull does not balance about the {:?} axis over {:?} deg (fading stability); the criteria judge the balanced run from 0",
            opts.axis, gz.curve.unbalanced_intervals_deg
        ));
    }
    let weather = match (&file.wind, &file.weather) {
        (Some(wind), Some(w)) if gm > 0.0 => {
            let sides = Sides {
                port: &gz,
                starboard: gz_starboard.as_ref(),
                load,
                o,
            };
            let starboard_angles = if gz_starboard.is_some() {
                (flooding_on(-1.0)?.map(|f| f.angle_deg), deck_on(-1.0)?)
            } else {
                (None, None)
            };
            let port_angles = if side > 0.0 {
                (theta_f, deck_immersion_deg)
            } else {
                (flooding_on(1.0)?.map(|f| f.angle_deg), deck_on(1.0)?)
            };
            match weather_page(
                file,
                hull,
                condition,
                &upright,
                wind,
                w,
                &sides,
                gm,
                [port_angles, starboard_angles],
                &mut notes,
            ) {
                Ok(page) => {
                    if !page.code.pass {
                        let why = if page.code.reasons.is_empty() {
                            String::new()
                        } else {
                            format!(": {}", page.code.reasons.join("; "))
                        };
                        failures.push(format!("2.3 weather criterion not met{why}"));
                    }
                    Some(page)
                }
                Err(e) => {
                    failures.push(format!("2.3 weather criterion not assessed: {e}"));
                    None
                }
            }
        }
        (Some(_), Some(_)) => {
            failures.push(format!(
                "2.3 weather criterion not assessed: GM_T = {gm:.4} m is not positive, so the Code's roll period T = 2·C·B/√GM and its θ1 do not exist"
            ));
            None
        }
        _ => {
            notes.push(
                "no [wind] and [weather] tables: the weather criterion (2.3) is not judged".into(),
            );
            None
        }
    };
    let kn = kn_table(hull, rho, g.x, kn_masses, opts)?;
    Ok((
        JudgedPage {
            equilibrium,
            upright_trim_deg: upright.trim_deg,
            draughts,
            gm_m: gm,
            gm_conventional_m: gm_conventional,
            freeboard_m,
            list_deg,
            angle_of_loll_deg,
            judged_side: side,
            gz,
            gz_starboard,
            gz_conventional,
            flooding,
            deck_immersion_deg,
            stability,
            criteria,
            criteria_conventional,
            weather,
            kn,
        },
        failures,
        notes,
    ))
}

/// The notes of a `[roll] damping = { kind = "ikeda", … }` estimate for
/// the ship in `condition` (none for a given damping), a failure in words.
pub(super) fn ikeda_notes(
    file: &ShipFile,
    hull: &Hull,
    condition: &LoadingCondition,
) -> Vec<String> {
    let Some(crate::ship_file::RollSection {
        damping: crate::ship_file::DampingSpec::Hull(_),
        ..
    }) = &file.roll
    else {
        return vec![];
    };
    match Ship::in_condition(
        hull.clone(),
        file.hull.source.clone(),
        file.hull.rho,
        condition,
    )
    .and_then(|s| file.ikeda(&s))
    {
        Ok(Some(e)) => e.notes(),
        Ok(None) => vec![],
        Err(e) => vec![format!(
            "roll damping by the simplified Ikeda method not computed: {e}"
        )],
    }
}

pub(super) fn equilibrium_plane(eq: &Equilibrium) -> Result<capsize_hydro::Waterplane> {
    let n = Vec3::from(eq.hydrostatics.normal);
    let c = Vec3::from(eq.hydrostatics.cof_m).dot(&n);
    Ok(capsize_hydro::Waterplane::new(n, c)?)
}
