//! The booklet's hydrostatic and sounding tables, loading by draughts and
//! the weather criterion's drawn areas, on a box barge (L 60, B 10, D 10 m)
//! with a box tank (10 × 6 × 4 m, bottom at z = 1): every row against the
//! box's closed forms, level and trimmed.

use capsize::ShipFile;
use capsize::booklet::{Booklet, ConditionPage, booklet, draughts};
use capsize::hydro::math::Vec3;
use capsize::hydro::{Fill, Hull, Tank};
use std::path::Path;

const L: f64 = 60.0;
const B: f64 = 10.0;
const RHO: f64 = 1.025;

fn barge(conditions: &str) -> String {
    format!(
        r#"
name = "box barge"
[hull]
source = "box:L={L},B={B},D=10,nx=6,ny=4,nz=5"
rho = {RHO}

[lightship]
mass_t = 2000.0
kg_m = 4.0

[[tanks]]
name = "WB"
shape = "box:L=10,B=6,D=4@at=0,0,1"
density_t_m3 = 1.0

[wind]
profile = {{ kind = "area", area_m2 = 600.0, centroid_z_m = 9.0 }}

[weather]
bilge = {{ kind = "round" }}

[booklet]
max_heel_deg = 60.0
kn_heels_deg = [10.0, 20.0]
kn_displacements_t = [2000.0, 2400.0]
limiting_kg = false
hydrostatic_draughts_m = [1.0, 2.5, 3.3, 4.0, 6.0]
sounding_steps = 8
{conditions}
"#
    )
}

const CONDITIONS: &str = r#"
[[conditions]]
name = "level"
items = [{ name = "stores", mass_t = 100.0, x_m = 0.0, z_m = 6.0 }]
tanks = [{ tank = "WB", level_m = 3.0 }]

[[conditions]]
name = "trimmed"
items = [{ name = "cargo", mass_t = 300.0, x_m = 15.0, z_m = 2.0 }]
tanks = [{ tank = "WB", percent = 40.0 }]
"#;

fn run() -> Booklet {
    let file = ShipFile::parse(&barge(CONDITIONS), Path::new("barge.toml")).unwrap();
    booklet(&file, Path::new(".")).unwrap()
}

fn close(a: f64, b: f64, tol: f64, what: &str) {
    assert!(
        (a - b).abs() <= tol * b.abs().max(1.0),
        "{what}: {a} vs {b}"
    );
}

/// Each row of the page's hydrostatic table against the trimmed box: depth
/// d(x) = T_m + x·t (t = tanθ) over the length, so ∇ = L·B·T_m,
/// x_B = t·L²/(12·T_m), z_B = (T_m² + t²L²/12)/(2·T_m), the waterplane an
/// L/cosθ × B rectangle centred on x = 0.
fn check_hydrostatic_rows(p: &ConditionPage) {
    let t = p.hydrostatic_table.as_ref().unwrap();
    let eq = &p.judged.as_ref().unwrap().equilibrium;
    assert_eq!(t.trim_deg, eq.trim_deg);
    assert_eq!(t.rows.len(), 5, "{:?}", t.skipped);
    let th = t.trim_deg.to_radians();
    let (tan, cos) = (th.tan(), th.cos());
    let g = Vec3::from(p.condition.g_m);
    for r in &t.rows {
        let tm = r.draught_m;
        let v = L * B * tm;
        close(r.volume_m3, v, 1e-12, "volume");
        close(r.displacement_t, RHO * v, 1e-12, "Δ");
        close(r.aft_m - r.forward_m, -L * tan, 1e-12, "trim (m)");
        let (xb, zb) = (
            tan * L * L / (12.0 * tm),
            (tm * tm + tan * tan * L * L / 12.0) / (2.0 * tm),
        );
        close(r.lcb_m, xb, 1e-10, "LCB");
        close(r.vcb_m, zb, 1e-10, "VCB");
        close(r.lcf_m, 0.0, 1e-10, "LCF");
        let awp = L * B / cos;
        close(r.waterplane_area_m2, awp, 1e-12, "A_WP");
        close(r.tpc_t_per_cm, RHO * awp / 100.0, 1e-12, "TPC");
        let n = Vec3::new(-th.sin(), 0.0, cos);
        let cob = Vec3::new(xb, 0.0, zb);
        let (lwl, j_l, j_t) = (
            L / cos,
            B * (L / cos).powi(3) / 12.0,
            (L / cos) * B.powi(3) / 12.0,
        );
        let gml = j_l / v - (g - cob).dot(&n);
        close(
            r.mct1cm_tm_per_cm.unwrap(),
            RHO * v * gml / (100.0 * lwl),
            1e-10,
            "MCT 1 cm",
        );
        close(r.km_t_m, (cob + n * (j_t / v)).z, 1e-10, "KM_T");
        close(r.km_l_m, (cob + n * (j_l / v)).z, 1e-10, "KM_L");
        let f = r.form.unwrap();
        close(f.c_b, 1.0, 1e-12, "C_B");
        close(f.c_wp, 1.0, 1e-12, "C_WP");
        close(f.c_m, 1.0 / cos, 1e-12, "C_M");
    }
}

#[test]
fn hydrostatic_tables_match_the_box_level_and_trimmed() {
    let b = run();
    let level = &b.pages[0];
    assert!(level.judged.as_ref().unwrap().equilibrium.trim_deg.abs() < 1e-9);
    check_hydrostatic_rows(level);
    let trimmed = &b.pages[1];
    let theta = trimmed.judged.as_ref().unwrap().equilibrium.trim_deg;
    assert!(theta > 0.1, "the forward cargo trims by the bow: {theta}");
    check_hydrostatic_rows(trimmed);
}

/// The tank's volume below a free surface of sounding s (at its centre
/// station, from its bottom) at trim t = tanθ, l × b × h: a prism where the
/// surface spans the length, else the triangular wedge (or the full tank
/// less one).
fn tank_volume(s: f64, t: f64, (l, b, h): (f64, f64, f64)) -> f64 {
    let e = 0.5 * l * t.abs();
    if t == 0.0 || (s >= e && s <= h - e) {
        l * b * s.clamp(0.0, h)
    } else if s < e {
        let d = (s + e).max(0.0);
        b * d * d / (2.0 * t.abs())
    } else {
        let d = (h - s + e).max(0.0);
        l * b * h - b * d * d / (2.0 * t.abs())
    }
}

#[test]
fn sounding_tables_match_the_box_tank_level_and_trimmed() {
    let b = run();
    let dims = (10.0, 6.0, 4.0);
    for p in &b.pages {
        let t = &p.soundings[0];
        assert_eq!(t.tank, "WB");
        let theta = p.judged.as_ref().unwrap().equilibrium.trim_deg;
        close(t.trim_deg, theta, 1e-9, "trim");
        assert_eq!(t.rows.len(), 9);
        let (tan, cos) = (theta.to_radians().tan(), theta.to_radians().cos());
        // Empty to rounding (the equilibrium's trim may be 1e-16 from 0).
        assert!(
            t.rows[0].volume_m3.abs() <= 1e-12 * 240.0,
            "{}",
            t.rows[0].volume_m3
        );
        close(t.rows[8].volume_m3, 240.0, 1e-12, "full");
        for r in &t.rows {
            close(
                r.volume_m3,
                tank_volume(r.sounding_m, tan, dims),
                1e-9,
                "volume",
            );
            close(r.mass_t, r.volume_m3, 1e-12, "mass (ρ_f 1)");
            let e = 5.0 * tan.abs();
            let spans = r.sounding_m >= e && r.sounding_m <= 4.0 - e;
            if spans && r.volume_m3 > 0.0 && r.percent < 100.0 {
                // FSM = ρ_f·μ·i_t, i_t = (l/cosθ)·b³/12 on the inclined surface.
                close(r.fsm_t_m, 10.0 / cos * 216.0 / 12.0, 1e-9, "FSM");
                close(r.free_surface_m2, 60.0 / cos, 1e-9, "free surface");
                if theta.abs() < 1e-9 {
                    close(r.centre_m[2], 1.0 + 0.5 * r.sounding_m, 1e-12, "VCG");
                }
            }
        }
        // Empty and full have no free surface.
        assert_eq!(t.rows[0].fsm_t_m, 0.0);
        assert_eq!(t.rows[8].fsm_t_m, 0.0);
    }
}

#[test]
fn tank_sounding_table_at_a_steep_trim_has_the_wedge_closed_form() {
    let hull = Hull::from_spec_or_path("box:L=10,B=6,D=4").unwrap();
    let tank = Tank::new("T", hull, 0.9).unwrap();
    let n = capsize::hydro::Waterplane::from_draft_heel_trim(0.0, 0.0, -12.0)
        .unwrap()
        .n;
    let t = tank.sounding_table(&n, 1.025, 40).unwrap();
    let tan = (-12f64).to_radians().tan();
    for r in &t.rows {
        let vg = tank_volume(r.sounding_m, tan, (10.0, 6.0, 4.0));
        close(r.volume_m3, 0.9 * vg, 1e-9, "volume");
        close(r.mass_t, 1.025 * 0.9 * vg, 1e-9, "mass");
    }
    // A level fill of the tank agrees with its level-trim table.
    let level = tank.sounding_table(&Vec3::z(), 1.025, 4).unwrap();
    let fill = tank.fill(Fill::Level(2.0), 1.025).unwrap();
    close(level.rows[2].volume_m3, fill.volume_m3, 1e-12, "level 2 m");
    close(
        level.rows[2].fsm_t_m,
        fill.fsm_t_m().unwrap(),
        1e-12,
        "FSM at 2 m",
    );
    assert!(tank.sounding_table(&Vec3::z(), 1.025, 0).is_err());
    assert!(tank.sounding_table(&Vec3::x(), 1.025, 4).is_err());
}

#[test]
fn loading_by_draughts_round_trips_the_equilibrium() {
    let b = run();
    let hull = Hull::from_spec_or_path("box:L=60,B=10,D=10,nx=6,ny=4,nz=5").unwrap();
    for p in &b.pages {
        let j = p.judged.as_ref().unwrap();
        let d = j.draughts.as_ref().unwrap();
        let plane = hull
            .plane_from_draughts(Some(d.perpendiculars_m), d.aft_m, d.forward_m, 0.0)
            .unwrap();
        let h = hull.hydrostatics(&plane, RHO, None).unwrap();
        let e = &j.equilibrium.hydrostatics;
        close(h.volume_m3, e.volume_m3, 1e-10, "volume");
        close(h.cob_m[0], e.cob_m[0], 1e-9, "LCB");
        close(h.trim_deg, e.trim_deg, 1e-9, "trim");
        // ... and the draughts read off that plane are the ones given.
        let back = draughts(&hull, &plane, Some(d.perpendiculars_m), &[]).unwrap();
        close(back.aft_m, d.aft_m, 1e-12, "T_A");
        close(back.forward_m, d.forward_m, 1e-12, "T_F");
    }
}

#[test]
fn drawn_weather_areas_enclose_the_criterions_areas() {
    let b = run();
    for p in &b.pages {
        let w = p
            .judged
            .as_ref()
            .unwrap()
            .weather
            .as_ref()
            .unwrap_or_else(|| panic!("{}: {:?} {:?}", p.condition.name, p.notes, p.failures));
        let areas = capsize::booklet::weather_areas(&w.inputs, &w.code);
        let shoelace = |pts: &[(f64, f64)]| {
            0.5 * pts
                .windows(2)
                .map(|q| q[0].0 * q[1].1 - q[1].0 * q[0].1)
                .sum::<f64>()
                .abs()
                * std::f64::consts::PI
                / 180.0
        };
        let (a, bb) = (w.code.area_a_mrad.unwrap(), w.code.area_b_mrad.unwrap());
        assert!(!areas.a.is_empty() && !areas.b.is_empty());
        // The outline samples the Hermite interpolant 64 times a degree:
        // its area is the integral to the trapezoid rule's h²·f''/12.
        close(shoelace(&areas.a), a, 1e-6, "area a");
        close(shoelace(&areas.b), bb, 1e-6, "area b");
        // The roll to windward starts at θ0 − θ1, on the curve.
        close(
            areas.a[0].0,
            w.code.roll_start_deg.unwrap(),
            1e-12,
            "roll start",
        );
    }
}
