//! A booklet never loses a condition: a list from a transverse G, a negative
//! GM and a deck edge under water each give a FAIL (or judged) page with the
//! reason in words, the other conditions unaffected; and the weather
//! criterion's intercepts, the list and the angle of loll on a box barge
//! match the closed-form wall-sided GZ to 1e-8°.
//!
//! The box (L 60, B 10, D 10 m) floats at T = Δ/(ρ·L·B); while the deck edge
//! and the bilge stay clear and the tank's surface clear of its top and
//! bottom (|φ| < 33°), GZ with the moving liquid and G at y_G is
//! sin φ·(GM + ½·BM·tan²φ) − (FSM/Δ)·sin φ·(1 + ½·tan²φ) − y_G·cos φ, for
//! either sign of φ. Its roots are found here by bisection to adjacent
//! floats, not by the code under test.

use capsize::ShipFile;
use capsize::booklet::{Booklet, ConditionPage, JudgedPage, booklet};
use std::path::Path;

const L: f64 = 60.0;
const B: f64 = 10.0;
const D: f64 = 10.0;
const RHO: f64 = 1.025;
/// The tank: 10 × 6 × 4 m, bottom at z = 1, filled to z = 3 (120 t).
const WATER_T: f64 = 120.0;
const FSM: f64 = 10.0 * 6.0 * 6.0 * 6.0 / 12.0;
const Z_VENT: f64 = 6.886751345948129;

/// The barge with a lightship of 2000 t at KG 4 and `tcg` m, and the given
/// conditions (TOML).
fn barge(tcg: f64, conditions: &str) -> String {
    format!(
        r#"
name = "box barge"
[hull]
source = "box:L={L},B={B},D={D},nx=6,ny=4,nz=5"
rho = {RHO}

[lightship]
mass_t = 2000.0
kg_m = 4.0
tcg_m = {tcg}

[[tanks]]
name = "WB"
shape = "box:L=10,B=6,D=4@at=0,0,1"
density_t_m3 = 1.0

[[openings]]
name = "side vent"
x = 0.0
y = 5.0
z = {Z_VENT}

[wind]
profile = {{ kind = "area", area_m2 = 600.0, centroid_z_m = 9.0 }}

[weather]
bilge = {{ kind = "round" }}

[booklet]
axis = "x"
max_heel_deg = 60.0
heel_step_deg = 1.0
kn_heels_deg = [10.0, 20.0]
kn_displacements_t = [2000.0, 2400.0]
{conditions}
"#
    )
}

const BALLAST: &str = r#"
[[conditions]]
name = "ballast"
items = [{ name = "stores", mass_t = 100.0, x_m = 0.0, z_m = 6.0 }]
tanks = [{ tank = "WB", level_m = 3.0 }]
"#;

fn run(text: &str) -> Booklet {
    let file = ShipFile::parse(text, Path::new("barge.toml")).unwrap();
    booklet(&file, Path::new(".")).unwrap()
}

fn judged(p: &ConditionPage) -> &JudgedPage {
    p.judged
        .as_ref()
        .unwrap_or_else(|| panic!("not judged: {:?}", p.failures))
}

/// A root of f in [a, b] (f(a), f(b) of opposite signs) to adjacent floats.
fn bisect(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let fa = f(a);
    assert!(fa * f(b) < 0.0, "no bracket");
    loop {
        let m = 0.5 * (a + b);
        if m == a || m == b {
            return m;
        }
        if (f(m) > 0.0) == (fa > 0.0) {
            a = m;
        } else {
            b = m;
        }
    }
}

/// The closed-form GZ of the barge with `extra` t at height `z_extra`
/// besides the lightship and the water, G at y_G.
struct Barge {
    delta: f64,
    gm_solid: f64,
    bm: f64,
    gg: f64,
    y_g: f64,
    t: f64,
}

impl Barge {
    fn new(extra: f64, z_extra: f64, tcg: f64) -> Self {
        let delta = 2000.0 + extra + WATER_T;
        let kg = (2000.0 * 4.0 + extra * z_extra + WATER_T * 2.0) / delta;
        let t = delta / (RHO * L * B);
        let bm = B * B / (12.0 * t);
        Self {
            delta,
            gm_solid: t / 2.0 + bm - kg,
            bm,
            gg: FSM / delta,
            y_g: 2000.0 * tcg / delta,
            t,
        }
    }
    fn gz(&self, phi: f64) -> f64 {
        let t2 = phi.tan().powi(2);
        phi.sin() * (self.gm_solid + 0.5 * self.bm * t2)
            - self.gg * phi.sin() * (1.0 + 0.5 * t2)
            - self.y_g * phi.cos()
    }
    fn lw1(&self) -> f64 {
        504.0 * 600.0 * (9.0 - self.t / 2.0) / (1000.0 * 9.81 * self.delta)
    }
}

#[test]
fn the_weather_intercepts_of_an_upright_box_are_exact_to_1e_8_deg() {
    let b = run(&barge(0.0, BALLAST));
    let p = judged(&b.pages[0]);
    let x = Barge::new(100.0, 6.0, 0.0);
    let w = p.weather.as_ref().unwrap();
    let r = &w.code;
    assert!(r.intercepts_exact && w.other_side.is_none());
    assert!((w.wind.lw1_m - x.lw1()).abs() < 1e-12);
    let theta0 = bisect(|v| x.gz(v) - x.lw1(), 0.0, 0.5).to_degrees();
    let theta_x = bisect(|v| x.gz(v) - 1.5 * x.lw1(), 0.0, 0.5).to_degrees();
    assert!(theta_x < 33.0);
    let (t0, tx) = (r.theta0_deg.unwrap(), r.theta_lw2_deg.unwrap());
    assert!((t0 - theta0).abs() < 1e-8, "θ0 {t0} against {theta0}");
    assert!((tx - theta_x).abs() < 1e-8, "θ(lw2) {tx} against {theta_x}");
    assert_eq!(p.list_deg, Some(0.0));
    assert!(p.gz_starboard.is_none() && b.pages[0].failures.is_empty() == b.pages[0].pass);
}

#[test]
fn a_transverse_g_lists_the_ship_and_the_criteria_are_judged_from_the_list() {
    let tcg = 0.05;
    let b = run(&barge(tcg, BALLAST));
    let page = &b.pages[0];
    let p = judged(page);
    let x = Barge::new(100.0, 6.0, tcg);
    // G to port: GZ(0) = −y_G, the ship lists to port where GZ = 0.
    let list = bisect(|v| x.gz(v), 0.0, 0.3).to_degrees();
    let got = p.list_deg.unwrap();
    assert!(got > 0.0 && (got - list).abs() < 1e-8, "{got} {list}");
    assert_eq!(p.judged_side, 1.0);
    assert!(
        page.notes.iter().any(|n| n.contains("lists")),
        "{:?}",
        page.notes
    );
    // The curve over negative heels is computed, and it is not odd.
    let st = p.gz_starboard.as_ref().unwrap();
    assert_eq!(st.heels_deg[0], -60.0);
    for (h, g) in st.heels_deg.iter().zip(&st.gz_m) {
        if h.abs() <= 33.0 {
            assert!((g.unwrap() - x.gz(h.to_radians())).abs() < 1e-9, "{h}");
        }
    }
    let odd_defect = st.gz_m[50].unwrap() + p.gz.gz_m[10].unwrap();
    assert!((odd_defect + 2.0 * x.y_g * 10f64.to_radians().cos()).abs() < 1e-9);
    // The 2.2 areas run from the list: 0–30° becomes φ_e–30°.
    assert!(
        p.criteria[0].name.contains("equilibrium"),
        "{}",
        p.criteria[0].name
    );
    // The weather criterion with the wind from either side, intercepts on
    // the exact curve: heeling to port (towards the list) and to starboard
    // (G(φ) = −GZ(−φ)).
    let w = p.weather.as_ref().unwrap();
    let other = w.other_side.as_ref().unwrap();
    let (to_port, to_stbd) = if w.wind_heels_to > 0.0 {
        (&w.code, other)
    } else {
        (other, &w.code)
    };
    assert!(!to_port.curve_mirrored && w.inputs.heels_deg[0] == -60.0);
    let lw1 = x.lw1();
    let stbd = |v: f64| -x.gz(-v);
    for (r, f, name) in [
        (to_port, &(|v: f64| x.gz(v)) as &dyn Fn(f64) -> f64, "port"),
        (to_stbd, &stbd as &dyn Fn(f64) -> f64, "starboard"),
    ] {
        assert!(r.intercepts_exact, "{name}");
        let t0 = bisect(|v| f(v) - lw1, -0.2, 0.5).to_degrees();
        let tx = bisect(|v| f(v) - 1.5 * lw1, t0.to_radians(), 0.55).to_degrees();
        assert!(tx < 33.0);
        assert!((r.theta0_deg.unwrap() - t0).abs() < 1e-8, "{name} θ0");
        assert!(
            (r.theta_lw2_deg.unwrap() - tx).abs() < 1e-8,
            "{name} θ(lw2)"
        );
    }
    // The list to leeward heels the ship further: θ0 is larger to port.
    assert!(to_port.theta0_deg.unwrap() > to_stbd.theta0_deg.unwrap());
    // The governing side is the worse one.
    let key = |r: &capsize::hydro::WeatherReport| (r.pass, r.area_margin_mrad.unwrap());
    assert!(key(&w.code) <= key(other));
}

#[test]
fn a_negative_gm_gives_a_fail_page_with_the_angle_of_loll_and_leaves_the_others_alone() {
    let loll = r#"
[[conditions]]
name = "stores high"
items = [{ name = "stores", mass_t = 100.0, x_m = 0.0, z_m = 9.0 }]
tanks = [{ tank = "WB", level_m = 3.0 }]
"#;
    let alone = run(&barge(0.0, BALLAST));
    let b = run(&barge(0.0, &format!("{BALLAST}{loll}")));
    assert_eq!(b.pages.len(), 2);
    // The ballast page is the same as on its own.
    let (a, p0) = (judged(&alone.pages[0]), judged(&b.pages[0]));
    assert_eq!(alone.pages[0].pass, b.pages[0].pass);
    for (c, d) in a.criteria.iter().zip(&p0.criteria) {
        assert_eq!(c.actual, d.actual);
    }
    let page = &b.pages[1];
    assert!(!page.pass);
    let p = judged(page);
    let x = Barge::new(100.0, 9.0, 0.0);
    let gm = x.gm_solid - x.gg;
    assert!(gm < 0.0 && (p.gm_m - gm).abs() < 1e-10);
    // GZ = sin φ·((GM_s − gg) + ½·tan²φ·(BM − gg)) vanishes at
    // tan²φ = −2·(GM_s − gg)/(BM − gg).
    let phi = (-2.0 * gm / (x.bm - x.gg)).sqrt().atan().to_degrees();
    assert!(phi < 33.0);
    let got = p.angle_of_loll_deg.unwrap();
    assert!((got - phi).abs() < 1e-8, "loll {got} against {phi}");
    assert_eq!(p.list_deg, Some(got));
    let why = page.failures.join(" | ");
    assert!(why.contains("GM_T") && why.contains("lolls to"), "{why}");
    assert!(why.contains("2.3 weather criterion not assessed"), "{why}");
    assert!(p.weather.is_none());
    // 2.2 is evaluated where it can be: from the loll, GM0 failing.
    assert!(!p.criteria.is_empty() && p.criteria[0].name.contains("equilibrium"));
    let gm0 = p.criteria.iter().find(|c| c.name == "GM0").unwrap();
    assert!(!gm0.pass && gm0.actual == Some(p.gm_m));
}

#[test]
fn a_deck_edge_under_water_gives_a_fail_page_with_the_negative_freeboard() {
    // A heavy item right aft trims the barge until its stern deck edge is
    // under water.
    let aft = r#"
[[conditions]]
name = "heavy aft"
items = [{ name = "block", mass_t = 1100.0, x_m = -28.0, z_m = 5.0 }]
tanks = [{ tank = "WB", level_m = 3.0 }]
"#;
    let b = run(&barge(0.0, &format!("{BALLAST}{aft}")));
    let page = &b.pages[1];
    let p = judged(page);
    assert!(!page.pass);
    let fb = p.freeboard_m.unwrap();
    assert!(fb < 0.0, "{fb}");
    // The stern deck edge is the lowest: its height above the equilibrium
    // waterplane, from the plane's own normal and offset.
    let h = &p.equilibrium.hydrostatics;
    let n = h.normal;
    let c: f64 = (0..3).map(|k| h.cof_m[k] * n[k]).sum();
    let lowest = [-5.0, 5.0]
        .iter()
        .map(|y| -30.0 * n[0] + y * n[1] + D * n[2] - c)
        .fold(f64::INFINITY, f64::min);
    assert!((fb - lowest).abs() < 1e-9, "{fb} {lowest}");
    let why = page.failures.join(" | ");
    assert!(
        why.contains("deck edge is under water") && why.contains(&format!("{fb:.4}")),
        "{why}"
    );
    assert_eq!(p.deck_immersion_deg, Some(0.0));
    // The weather criterion is assessed: θ0 may not exceed 0.8·0°.
    let w = p.weather.as_ref().unwrap_or_else(|| panic!("{why}"));
    assert_eq!(w.code.theta0_limit_deg, 0.0);
    assert!(!w.code.theta0_pass && !w.code.pass);
    assert!(
        w.code
            .reasons
            .iter()
            .any(|r| r.contains("deck edge is under water"))
    );
    // The ballast page is judged as usual.
    assert!(b.pages[0].judged.is_some());
}

#[test]
fn draughts_read_the_waterplane_and_the_mesh_repairs_are_listed() {
    // Level box: T = Δ/(ρ·L·B) at every station, no trim.
    let text = barge(0.0, BALLAST).replace(
        "[booklet]\n",
        "[booklet]\nperpendiculars_m = [-28.0, 28.0]\ndraught_marks = [{ name = \"fwd\", x_m = 25.0 }]\n",
    );
    let b = run(&text);
    let p = &b.pages[0];
    let t = p.condition.displacement_t / (RHO * L * B);
    let d = judged(p).draughts.as_ref().unwrap();
    assert!(d.perpendiculars_given);
    for v in [
        d.aft_m,
        d.midships_m,
        d.forward_m,
        d.mean_m,
        d.marks[0].draught_m,
    ] {
        assert!((v - t).abs() < 1e-9 * t, "{v} against {t}");
    }
    assert!(d.trim_m.abs() < 1e-9);
    assert!(b.mesh_repairs.is_empty(), "{:?}", b.mesh_repairs);
    // The same barge drawn in millimetres: the repair is listed and the
    // draughts are the metre barge's.
    let mm = text.replace(
        "source = \"box:L=60,B=10,D=10,nx=6,ny=4,nz=5\"",
        "source = \"box:L=60000,B=10000,D=10000,nx=6,ny=4,nz=5\"\nunits = \"mm\"",
    );
    assert_ne!(mm, text);
    let b_mm = run(&mm);
    assert!(
        b_mm.mesh_repairs
            .iter()
            .any(|n| n.contains("mm") || n.contains("0.001")),
        "{:?}",
        b_mm.mesh_repairs
    );
    let d_mm = judged(&b_mm.pages[0]).draughts.as_ref().unwrap();
    assert!((d_mm.aft_m - d.aft_m).abs() < 1e-9 * t);
    // A trimmed waterplane: G moved aft trims the barge by the stern, the
    // trim in metres is T_A − T_F, and the draught is linear along x.
    let aft = barge(0.0, BALLAST).replace("kg_m = 4.0\n", "kg_m = 4.0\nlcg_m = -1.0\n");
    let b = run(&aft);
    let d = judged(&b.pages[0]).draughts.as_ref().unwrap().clone();
    assert!(d.trim_m > 0.0, "{d:?}");
    assert!((d.trim_m - (d.aft_m - d.forward_m)).abs() < 1e-12);
    assert!((d.midships_m - 0.5 * (d.aft_m + d.forward_m)).abs() < 1e-9);
    let theta = judged(&b.pages[0]).equilibrium.trim_deg.to_radians();
    let [xa, xf] = d.perpendiculars_m;
    assert!(
        (d.trim_m - (xf - xa) * theta.tan().abs()).abs() < 1e-9,
        "{d:?} θ {theta}"
    );
}
