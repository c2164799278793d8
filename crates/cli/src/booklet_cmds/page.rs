//! One condition's page of the booklet in markdown: its tables, draughts,
//! GZ table and criteria, and the booklet's criteria summary and limiting KG.

use super::*;

pub(super) fn criteria_table(s: &mut String, exact: &[Criterion], conventional: &[Criterion]) {
    s.push_str("| criterion | required | actual | margin | conventional FSM | verdict |\n|---|---|---|---|---|---|\n");
    for (k, c) in exact.iter().enumerate() {
        let conv = conventional.get(k).and_then(|c| c.actual);
        let _ = writeln!(
            s,
            "| {} | {} {} | {} | {} | {} | {} |",
            c.name,
            c.required,
            c.unit,
            opt(c.actual, 4),
            opt(c.margin, 4),
            opt(conv, 4),
            pass(c.pass)
        );
    }
}

pub(super) fn page_markdown(s: &mut String, k: usize, p: &ConditionPage) {
    let c = &p.condition;
    let _ = writeln!(s, "\n## {}. {}: {}\n", k + 1, c.name, pass(p.pass));
    if !p.failures.is_empty() {
        s.push_str("**Why it fails.**\n\n");
        for why in &p.failures {
            let _ = writeln!(s, "- {}", capitalised(why));
        }
        s.push('\n');
    }
    s.push_str("### Loading\n\n| item | mass (t) | x (m) | y (m) | z (m) | FSM (t·m) |\n|---|---|---|---|---|---|\n");
    for it in &c.items {
        let _ = writeln!(
            s,
            "| {} | {:.3} | {:.3} | {:.3} | {:.3} | |",
            it.name, it.mass_t, it.x_m, it.y_m, it.z_m
        );
    }
    for t in &c.tanks {
        let _ = writeln!(
            s,
            "| tank {} ({:.1}%, ρ_f {} t/m³) | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} |",
            t.name,
            t.percent,
            t.density_t_m3,
            t.mass_t,
            t.centre_m[0],
            t.centre_m[1],
            t.centre_m[2],
            t.fsm_t_m
        );
    }
    let _ = writeln!(
        s,
        "| **total Δ** | **{:.3}** | **{:.4}** | **{:.4}** | **{:.4}** | **{:.3}** |\n",
        c.displacement_t, c.g_m[0], c.g_m[1], c.g_m[2], c.fsm_t_m
    );
    let _ = writeln!(
        s,
        "Deadweight {:.3} t. KG_fluid = KG + ΣFSM/Δ = {:.4} m.\n",
        c.deadweight_t, c.kg_fluid_m
    );
    let Some(j) = &p.judged else {
        s.push_str("The condition could not be judged beyond its loading (see above).\n");
        for n in &p.notes {
            let _ = writeln!(s, "\n**Note.** {n}");
        }
        return;
    };
    let eq = &j.equilibrium;
    let h = &eq.hydrostatics;
    s.push_str("### Equilibrium and hydrostatics\n\n");
    let _ = writeln!(
        s,
        "{}. Heel {:.4}°, trim {:.4}°, draught at the origin {} m, freeboard to the deck edge {} m.\n",
        capitalised(&eq.note),
        eq.heel_deg,
        eq.trim_deg,
        opt(eq.draft_m, 4),
        opt(j.freeboard_m, 4)
    );
    if let Some(list) = j.list_deg
        && list != 0.0
    {
        let side = if list > 0.0 { "port" } else { "starboard" };
        let _ = writeln!(
            s,
            "{} on the free-trim GZ curve: {:.4}° to {side}; the criteria are judged on that side from there.\n",
            if j.angle_of_loll_deg.is_some() {
                "Angle of loll (GM_T ≤ 0)"
            } else {
                "List (G off the centreline)"
            },
            list.abs()
        );
    }
    if let Some(d) = &j.draughts {
        draughts_markdown(s, d);
    }
    s.push_str("| quantity | value |\n|---|---|\n");
    let rows: [(&str, String); 12] = [
        ("volume ∇ (m³)", format!("{:.3}", h.volume_m3)),
        (
            "LCB, TCB, VCB (m)",
            format!("{:.4}, {:.4}, {:.4}", h.cob_m[0], h.cob_m[1], h.cob_m[2]),
        ),
        (
            "waterplane area (m²)",
            format!("{:.3}", h.waterplane_area_m2),
        ),
        ("LCF (m)", format!("{:.4}", h.cof_m[0])),
        (
            "L_wl × B_wl (m)",
            format!("{:.3} × {:.3}", h.length_wl_m, h.breadth_wl_m),
        ),
        ("KM_T (m)", format!("{:.4}", h.km_m)),
        ("BM_T, BM_L (m)", format!("{:.4}, {:.3}", h.bmt_m, h.bml_m)),
        ("GM_T, liquids moving (m)", format!("{:.4}", j.gm_m)),
        (
            "GM_T, conventional KM − KG_fluid (m)",
            format!("{:.4}", j.gm_conventional_m),
        ),
        (
            "free-surface reduction of GM_T (m)",
            format!("{:.4}", h.free_surface_t_m),
        ),
        ("GM_L (m)", opt(h.gml_m, 3)),
        (
            "TPC (t/cm), MCT 1 cm (t·m/cm)",
            format!("{:.3}, {}", h.tpc_t_per_cm, opt(h.mct1cm_tm_per_cm, 3)),
        ),
    ];
    for (q, v) in rows {
        let _ = writeln!(s, "| {q} | {v} |");
    }
    s.push_str("\n### GZ curve\n\n");
    let _ = writeln!(
        s,
        "Free trim about the {:?} axis from the upright trim {:.4}°; the liquids move with the waterplane. \
θf = {}°{}, deck-edge immersion {}°.\n",
        j.gz.curve.axis,
        j.upright_trim_deg,
        opt(j.flooding.as_ref().map(|f| f.angle_deg), 2),
        j.flooding
            .as_ref()
            .map_or(String::new(), |f| format!(" ({})", f.opening)),
        opt(j.deck_immersion_deg, 2)
    );
    match &j.stability {
        Some(r) => {
            let _ = writeln!(
                s,
                "GZ_max {:.4} m at {:.4}°, angle of vanishing stability {}° (refined on the exact curve).\n",
                r.gz_max_m,
                r.angle_gz_max_deg,
                opt(r.angle_vanishing_deg, 4)
            );
        }
        None => s.push_str("No positive stability: GZ is nowhere positive on the judged side.\n\n"),
    }
    let _ = writeln!(s, "![GZ](gz_{}.png)\n", k + 1);
    gz_table(s, j);
    s.push_str("### IS Code 2008, Part A 2.2\n\n");
    criteria_table(s, &j.criteria, &j.criteria_conventional);
    s.push_str("\n### IS Code 2008, Part A 2.3 (weather criterion)\n\n");
    match &j.weather {
        None => s.push_str("Not judged (no `[wind]` and `[weather]` tables).\n"),
        Some(w) => {
            let r = &w.code;
            let l = &w.wind;
            let _ = writeln!(
                s,
                "Wind P = {} Pa on A = {:.3} m² at z = {:.3} m; Z = {:.3} m down to {} (z = {:.3} m); \
lw1 = {:.5} m, lw2 = {:.5} m.\n",
                l.pressure_pa,
                l.area_m2,
                l.centroid_z_m,
                l.lever_z_m,
                match l.lever {
                    capsize::hydro::wind::WindLever::HalfDraught => "half the mean draught",
                    capsize::hydro::wind::WindLever::LateralCentre =>
                        "the centre of the underwater lateral area",
                },
                l.reference_z_m,
                l.lw1_m,
                l.lw2_m
            );
            let to = |side: f64| if side > 0.0 { "port" } else { "starboard" };
            match &w.other_side {
                Some(o) => {
                    let _ = writeln!(
                        s,
                        "The ship lists, so the wind is taken from either side: heeling it to {} (the worse side, below) and to {} ({}, b − a = {} m·rad).\n",
                        to(w.wind_heels_to),
                        to(-w.wind_heels_to),
                        pass(o.pass),
                        opt(o.area_margin_mrad, 5)
                    );
                }
                None => {
                    let _ = writeln!(s, "The wind heels the ship to {}.\n", to(w.wind_heels_to));
                }
            }
            s.push_str("| quantity | Code's θ1 | simulated θ1 |\n|---|---|---|\n");
            let sim = w.simulated.as_ref();
            let mut row = |q: &str, a: String, b: Option<String>| {
                let _ = writeln!(s, "| {q} | {a} | {} |", b.unwrap_or("–".into()));
            };
            row(
                "B/d, C_B",
                format!("{:.3}, {:.4}", r.b_over_d, w.inputs.block_coefficient),
                None,
            );
            row("OG (m), r", format!("{:.3}, {:.4}", r.og_m, r.r), None);
            row(
                "C, T (s), s",
                format!("{:.4}, {:.3}, {:.4}", r.c, r.roll_period_s, r.s),
                None,
            );
            row(
                "X1, X2, k",
                format!("{:.3}, {:.3}, {:.3}", r.x1, r.x2, r.k),
                None,
            );
            row(
                "θ0 (deg)",
                opt(r.theta0_deg, 3),
                sim.map(|x| opt(x.theta0_deg, 3)),
            );
            row(
                "θ1 (deg)",
                format!("{:.3}", r.theta1_deg),
                sim.map(|x| format!("{:.3}", x.theta1_deg)),
            );
            row(
                "θ2 (deg)",
                format!(
                    "{}{}",
                    opt(r.theta2_deg, 3),
                    r.theta2_governed_by
                        .map_or(String::new(), |g| format!(" ({})", governs(g)))
                ),
                sim.map(|x| opt(x.theta2_deg, 3)),
            );
            row(
                "area a (m·rad)",
                opt(r.area_a_mrad, 5),
                sim.map(|x| opt(x.area_a_mrad, 5)),
            );
            row(
                "area b (m·rad)",
                opt(r.area_b_mrad, 5),
                sim.map(|x| opt(x.area_b_mrad, 5)),
            );
            row(
                "b ≥ a",
                pass(r.areas_pass).into(),
                sim.map(|x| pass(x.areas_pass).into()),
            );
            row(
                "θ0 ≤ min(16°, 0.8·deck immersion)",
                format!("{} (limit {:.2}°)", pass(r.theta0_pass), r.theta0_limit_deg),
                sim.map(|x| pass(x.theta0_pass).into()),
            );
            if let Some(roll) = &w.simulated_roll {
                let _ = writeln!(
                    s,
                    "\nSimulated roll in the Code's wave (T_w = T_φ = {:.3} s, s = {:.4}, H = {:.3} m, effective slope r·π·s = {:.5} rad): {}.",
                    roll.natural_period_s,
                    roll.s,
                    roll.wave_height_m,
                    roll.slope_rad,
                    match (roll.capsized, roll.amplitude_deg) {
                        (true, _) => "the ship capsizes".to_string(),
                        (false, Some(a)) => format!(
                            "steady amplitude θ1r = {a:.3}°, θ1 = 0.7·θ1r = {}°",
                            opt(roll.theta1_deg, 3)
                        ),
                        _ => "no steady state".to_string(),
                    }
                );
            }
            let _ = writeln!(s, "\n![Weather criterion](weather_{}.png)", k + 1);
            for why in &r.reasons {
                let _ = writeln!(s, "\n**Why.** {why}");
            }
            for o in &r.outside_tables {
                let _ = writeln!(s, "\n**Outside the tables.** {o}");
            }
        }
    }
    s.push_str("\n### KN cross curves\n\n");
    let _ = writeln!(
        s,
        "Free trim about the {:?} axis with G at (LCG, 0, 0), LCG = {:.4} m.\n",
        j.gz.curve.axis, c.g_m[0]
    );
    s.push_str("| Δ (t) |");
    for hd in &j.kn.heels_deg {
        let _ = write!(s, " {hd}° |");
    }
    s.push_str("\n|---|");
    s.push_str(&"---|".repeat(j.kn.heels_deg.len()));
    s.push('\n');
    for (m, row) in j.kn.displacements_t.iter().zip(&j.kn.kn_m) {
        let _ = write!(s, "| {m:.1} |");
        for v in row {
            let _ = write!(s, " {} |", opt(*v, 3));
        }
        s.push('\n');
    }
    let _ = writeln!(s, "\n![KN](kn_{}.png)", k + 1);
    tables_markdown(s, p);
    for n in &p.notes {
        let _ = writeln!(s, "\n**Note.** {n}");
    }
}

/// The hydrostatic table and the tanks' sounding tables at the condition's
/// trim.
pub(super) fn tables_markdown(s: &mut String, p: &ConditionPage) {
    if let Some(t) = &p.hydrostatic_table {
        let _ = writeln!(
            s,
            "\n### Hydrostatic table at trim {:.4}°\n\nNo heel; mean draught T_m at midships between the perpendiculars (x = {:.3}, {:.3} m), up from the keel; MCT 1 cm = Δ·GM_L/(100·L_WL) with G at ({:.3}, {:.3}, {:.3}) m; TPC = ρ·A_WP/100; C_B, C_M, C_P, C_WP on L_WL, B_WL and T at midships.\n",
            t.trim_deg, t.perpendiculars_m[0], t.perpendiculars_m[1], t.g_m[0], t.g_m[1], t.g_m[2]
        );
        s.push_str("| T_m (m) | T_A (m) | T_F (m) | Δ (t) | LCB (m) | VCB (m) | LCF (m) | KM_T (m) | KM_L (m) | TPC (t/cm) | MCT 1 cm (t·m/cm) | C_B | C_M | C_P | C_WP |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
        for r in &t.rows {
            let f =
                |g: fn(&capsize::hydro::FormCoefficients) -> f64| opt(r.form.as_ref().map(g), 4);
            let _ = writeln!(
                s,
                "| {:.3} | {:.3} | {:.3} | {:.2} | {:.3} | {:.3} | {:.3} | {:.3} | {:.2} | {:.3} | {} | {} | {} | {} | {} |",
                r.draught_m,
                r.aft_m,
                r.forward_m,
                r.displacement_t,
                r.lcb_m,
                r.vcb_m,
                r.lcf_m,
                r.km_t_m,
                r.km_l_m,
                r.tpc_t_per_cm,
                opt(r.mct1cm_tm_per_cm, 3),
                f(|c| c.c_b),
                f(|c| c.c_m),
                f(|c| c.c_p),
                f(|c| c.c_wp)
            );
        }
        for k in &t.skipped {
            let _ = writeln!(s, "\nLeft out: {k}.");
        }
    }
    if p.soundings.is_empty() {
        return;
    }
    s.push_str("\n### Tank sounding tables\n");
    for t in &p.soundings {
        let _ = writeln!(
            s,
            "\n**{}** at trim {:.4}° (ρ_f {} t/m³, μ {}, capacity {:.3} m³); sounding on the vertical x = {:.3}, y = {:.3} m from z = {:.3} m.\n",
            t.tank,
            t.trim_deg,
            t.density_t_m3,
            t.permeability,
            t.capacity_m3,
            t.reference_m[0],
            t.reference_m[1],
            t.reference_m[2]
        );
        s.push_str("| sounding (m) | volume (m³) | % | mass (t) | x (m) | y (m) | z (m) | FSM (t·m) |\n|---|---|---|---|---|---|---|---|\n");
        for r in &t.rows {
            let _ = writeln!(
                s,
                "| {:.3} | {:.3} | {:.1} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} |",
                r.sounding_m,
                r.volume_m3,
                r.percent,
                r.mass_t,
                r.centre_m[0],
                r.centre_m[1],
                r.centre_m[2],
                r.fsm_t_m
            );
        }
    }
}

pub(super) fn draughts_markdown(s: &mut String, d: &capsize::booklet::Draughts) {
    let [a, f] = d.perpendiculars_m;
    let _ = writeln!(
        s,
        "Draughts above the keel: aft {:.4} m (AP, x = {a:.3} m), midships {:.4} m, forward {:.4} m (FP, x = {f:.3} m); mean {:.4} m; trim {:.4} m by the {}{}.\n",
        d.aft_m,
        d.midships_m,
        d.forward_m,
        d.mean_m,
        d.trim_m.abs(),
        if d.trim_m >= 0.0 { "stern" } else { "head" },
        if d.perpendiculars_given {
            ""
        } else {
            " (no perpendiculars given: the hull's ends are taken)"
        }
    );
    if !d.marks.is_empty() {
        s.push_str("| draught mark | x (m) | draught (m) |\n|---|---|---|\n");
        for m in &d.marks {
            let _ = writeln!(s, "| {} | {:.3} | {:.4} |", m.name, m.x_m, m.draught_m);
        }
        s.push('\n');
    }
}

/// The GZ curve as a table at every 5° of its heels (liquids moving, and
/// the conventional correction beside).
pub(super) fn gz_table(s: &mut String, j: &JudgedPage) {
    s.push_str("| heel (°) | GZ (m) | GZ, conventional FSM (m) | waterplane trim θ (°) | freeboard (m) |\n|---|---|---|---|---|\n");
    for (i, p) in j.gz.curve.points.iter().enumerate() {
        if (p.heel_deg / 5.0).fract().abs() > 1e-9 {
            continue;
        }
        let conv = j.gz_conventional.gz_m.get(i).copied().flatten();
        let freeboard = j.gz.freeboard_m.get(i).copied().flatten();
        let _ = writeln!(
            s,
            "| {:.0} | {} | {} | {} | {} |",
            p.heel_deg,
            opt(p.gz_m, 4),
            opt(conv, 4),
            if p.balanced {
                opt(p.analytic_trim_deg, 3)
            } else {
                "unbalanced".into()
            },
            opt(freeboard, 3)
        );
    }
    s.push('\n');
}

/// Every criterion of every condition: actual (margin) and verdict.
pub(super) fn criteria_summary(s: &mut String, b: &Booklet) {
    let Some(first) = b.pages.iter().find_map(|p| p.judged.as_ref()) else {
        return;
    };
    s.push_str("\n### Every criterion, every condition\n\nEach cell: the value found (its margin over the requirement) and the verdict.\n\n| criterion | required |");
    for p in &b.pages {
        let _ = write!(s, " {} |", p.condition.name);
    }
    s.push_str("\n|---|---|");
    s.push_str(&"---|".repeat(b.pages.len()));
    s.push('\n');
    for (k, c0) in first.criteria.iter().enumerate() {
        let _ = write!(s, "| 2.2 {} | {} {} |", c0.name, c0.required, c0.unit);
        for p in &b.pages {
            let cell = p.judged.as_ref().and_then(|j| j.criteria.get(k)).map_or(
                "not judged".to_string(),
                |c| {
                    format!(
                        "{} ({}) {}",
                        opt(c.actual, 4),
                        opt(c.margin, 4),
                        pass(c.pass)
                    )
                },
            );
            let _ = write!(s, " {cell} |");
        }
        s.push('\n');
    }
    s.push_str("| 2.3 weather, b − a (m·rad) | ≥ 0 |");
    for p in &b.pages {
        let cell = match p.judged.as_ref().and_then(|j| j.weather.as_ref()) {
            Some(w) => format!("{} {}", opt(w.code.area_margin_mrad, 5), pass(w.code.pass)),
            None => "not judged".into(),
        };
        let _ = write!(s, " {cell} |");
    }
    s.push('\n');
}

/// The limiting KG curve and each condition's KG_fluid against it.
pub(super) fn limiting_kg_markdown(s: &mut String, b: &Booklet) {
    s.push_str("\n## Limiting KG\n\n");
    let Some(l) = &b.limiting_kg else {
        let _ = writeln!(
            s,
            "{}",
            b.limiting_kg_note.as_deref().map_or(
                "Not asked for (`[booklet] limiting_kg = false`).".to_string(),
                capitalised
            )
        );
        return;
    };
    let _ = writeln!(
        s,
        "{} (free trim about the {:?} axis).\n",
        capitalised(&l.basis),
        l.axis
    );
    s.push_str("| Δ (t) | LCG (m) | KG_max (m) | GM_min (m) | governs |\n|---|---|---|---|---|\n");
    for p in &l.points {
        let _ = writeln!(
            s,
            "| {:.1} | {:.3} | {} | {} | {} |",
            p.displacement_t,
            p.lcg_m,
            opt(p.kg_max_m, 4),
            opt(p.gm_min_m, 4),
            p.note.clone().or(p.governing.clone()).unwrap_or_default()
        );
    }
    s.push_str(
        "\n| condition | Δ (t) | KG_fluid (m) | KG_max at Δ (m) | |\n|---|---|---|---|---|\n",
    );
    for p in &b.pages {
        let c = &p.condition;
        let at = l.kg_max_at(c.displacement_t);
        let _ = writeln!(
            s,
            "| {} | {:.2} | {:.4} | {} | {} |",
            c.name,
            c.displacement_t,
            c.kg_fluid_m,
            opt(at, 4),
            match at {
                Some(k) if c.kg_fluid_m <= k => "below the limit",
                Some(_) => "above the limit",
                None => "outside the curve",
            }
        );
    }
}
