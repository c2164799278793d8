//! The stability booklet on a box barge, against hand calculation: the
//! loading's sums, FSM, KG_fluid, GM, θf, deck immersion, and the weather
//! criterion's θ0 and areas on the closed-form wall-sided GZ with the moving
//! liquid; and every bad input of the loading description.

use capsize::ShipFile;
use capsize::booklet::booklet;
use std::path::Path;

const L: f64 = 60.0;
const B: f64 = 10.0;
const D: f64 = 10.0;
const RHO: f64 = 1.025;
/// The tank: 10 × 6 × 4 m, bottom at z = 1, filled to z = 3.
const TANK: (f64, f64, f64) = (10.0, 6.0, 4.0);

fn barge_file(extra: &str) -> String {
    format!(
        r#"
name = "box barge"
[hull]
source = "box:L={L},B={B},D={D},nx=6,ny=4,nz=5"
rho = {RHO}

[lightship]
mass_t = 2000.0
kg_m = 4.0

[[tanks]]
name = "WB"
shape = "box:L={},B={},D={}@at=0,0,1"
density_t_m3 = 1.0

[[openings]]
name = "side vent"
x = 0.0
y = 5.0
z = 6.886751345948129

[wind]
profile = {{ kind = "area", area_m2 = 600.0, centroid_z_m = 9.0 }}

[weather]
bilge = {{ kind = "round" }}

[booklet]
axis = "x"
max_heel_deg = 60.0
heel_step_deg = 0.25
kn_heels_deg = [10.0, 20.0]
kn_displacements_t = [2000.0, 2400.0]

[[conditions]]
name = "ballast"
items = [{{ name = "stores", mass_t = 100.0, x_m = 0.0, z_m = 6.0 }}]
tanks = [{{ tank = "WB", level_m = 3.0 }}]
{extra}
"#,
        TANK.0, TANK.1, TANK.2
    )
}

fn parse(text: &str) -> capsize::Result<ShipFile> {
    ShipFile::parse(text, Path::new("barge.toml"))
}

fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    let n = 20_000;
    let h = (b - a) / n as f64;
    let mut s = f(a) + f(b);
    for k in 1..n {
        s += f(a + k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
}

fn bisect(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if f(a).signum() == f(m).signum() {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

#[test]
fn a_box_barge_booklet_matches_hand_calculation() {
    let file = parse(&barge_file("")).unwrap();
    let b = booklet(&file, Path::new(".")).unwrap();
    let page = &b.pages[0];
    let c = &page.condition;
    let p = page.judged.as_ref().unwrap();
    // The loading: 2000 t at 4.0, 100 t at 6.0, 120 t of water at 2.0.
    let (tl, tb, _) = TANK;
    let water = 1.0 * tl * tb * 2.0;
    let delta = 2000.0 + 100.0 + water;
    let kg = (2000.0 * 4.0 + 100.0 * 6.0 + water * 2.0) / delta;
    assert!((c.displacement_t - delta).abs() < 1e-9);
    assert!((c.g_m[2] - kg).abs() < 1e-12);
    let fsm = 1.0 * tl * tb.powi(3) / 12.0;
    assert!((c.fsm_t_m - fsm).abs() < 1e-9);
    let gg = fsm / delta;
    assert!((c.kg_fluid_m - (kg + gg)).abs() < 1e-12);
    // The box floats level at T = Δ/(ρ·L·B): KM = T/2 + B²/(12T).
    let t = delta / (RHO * L * B);
    let bm = B * B / (12.0 * t);
    let gm_solid = t / 2.0 + bm - kg;
    assert!((p.gm_m - (gm_solid - gg)).abs() < 1e-10);
    assert!((p.gm_conventional_m - (gm_solid - gg)).abs() < 1e-10);
    assert!((p.freeboard_m.unwrap() - (D - t)).abs() < 1e-10);
    // θf: the side vent at (0, B/2, z0) meets the plane turning about the
    // centreline at z = T: tan θf = (z0 − T)/(B/2).
    let z0 = 6.886751345948129;
    let theta_f = ((z0 - t) / (B / 2.0)).atan().to_degrees();
    let f = p.flooding.as_ref().unwrap();
    assert!(
        (f.angle_deg - theta_f).abs() < 1e-8,
        "{} {theta_f}",
        f.angle_deg
    );
    assert_eq!(f.opening, "side vent");
    // The bilge emerges (tan φ = T/(B/2)) before the deck edge immerses:
    // the section is then a right triangle on the port side, with legs D up
    // the side and b = 2·B·T/D along the bottom, so tan φ_deck = D/b.
    assert!((t / (B / 2.0)).atan() < (D * D / (2.0 * B * t)).atan());
    let deck = (D * D / (2.0 * B * t)).atan().to_degrees();
    assert!((p.deck_immersion_deg.unwrap() - deck).abs() < 1e-8);
    // GZ with the moving liquid, wall-sided: the hull's sin φ (GM + ½ BM
    // tan²φ) less (FSM/Δ) sin φ (1 + ½ tan²φ), while the tank's surface
    // stays clear of its top and bottom (3·tan φ < 2) and the bilge wet.
    let gz = |phi: f64| {
        let t2 = phi.tan().powi(2);
        phi.sin() * (gm_solid + 0.5 * bm * t2) - gg * phi.sin() * (1.0 + 0.5 * t2)
    };
    for (h, g) in p.gz.heels_deg.iter().zip(&p.gz.gz_m) {
        if *h <= 33.0 {
            assert!((g.unwrap() - gz(h.to_radians())).abs() < 1e-9, "{h}");
        }
    }
    // The weather criterion: lw1 = P·A·Z/(1000·g·Δ), Z to half the draught.
    let w = p.weather.as_ref().unwrap();
    let lw1 = 504.0 * 600.0 * (9.0 - t / 2.0) / (1000.0 * 9.81 * delta);
    assert!((w.wind.lw1_m - lw1).abs() < 1e-12);
    let r = &w.code;
    let theta0 = bisect(|x| gz(x) - lw1, 0.0, 0.5);
    assert!((r.theta0_deg.unwrap() - theta0.to_degrees()).abs() < 1e-4);
    let lw2 = 1.5 * lw1;
    let start = theta0 - r.theta1_deg.to_radians();
    let cross = bisect(|x| gz(x) - lw2, 0.0, 0.5);
    let theta2 = theta_f.to_radians();
    assert_eq!(r.theta2_deg.unwrap(), f.angle_deg);
    let a = simpson(|x| lw2 - gz(x), start, cross);
    let b_area = simpson(|x| gz(x) - lw2, cross, theta2);
    assert!(
        (r.area_a_mrad.unwrap() - a).abs() < 1e-5 * a,
        "{:?} {a}",
        r.area_a_mrad
    );
    assert!((r.area_b_mrad.unwrap() - b_area).abs() < 1e-5 * b_area);
    assert_eq!(r.areas_pass, b_area >= a);
    // KN at the given displacements: the level box, G on the keel.
    for (m, row) in p.kn.displacements_t.iter().zip(&p.kn.kn_m) {
        let t = m / (RHO * L * B);
        let bm = B * B / (12.0 * t);
        for (h, kn) in p.kn.heels_deg.iter().zip(row) {
            let phi = h.to_radians();
            let expect = phi.sin() * (t / 2.0 + bm + 0.5 * bm * phi.tan().powi(2));
            assert!((kn.unwrap() - expect).abs() < 1e-9, "{m} {h}");
        }
    }
}

#[test]
fn every_bad_loading_input_is_a_clear_error() {
    let err = |extra: &str, edit: &dyn Fn(String) -> String| -> String {
        let text = edit(barge_file(extra));
        match parse(&text).and_then(|f| booklet(&f, Path::new(".")).map(|_| ())) {
            Ok(()) => panic!("accepted: {extra}"),
            Err(e) => e.to_string(),
        }
    };
    let same = |s: String| s;
    let cases: Vec<(String, &str)> = vec![
        // A tank outside the hull.
        (
            err("", &|s| s.replace("@at=0,0,1", "@at=0,4,1")),
            "outside the hull",
        ),
        // Filled beyond 100%.
        (
            err("", &|s| s.replace("level_m = 3.0", "percent = 100.5")),
            "0 to 100",
        ),
        (
            err("", &|s| s.replace("level_m = 3.0", "mass_t = 500.0")),
            "over 100%",
        ),
        // Negative masses and densities.
        (
            err("", &|s| s.replace("mass_t = 100.0", "mass_t = -100.0")),
            "negative mass",
        ),
        (
            err("", &|s| {
                s.replace("density_t_m3 = 1.0", "density_t_m3 = -1.0")
            }),
            "density",
        ),
        (
            err("", &|s| s.replace("mass_t = 2000.0", "mass_t = -5.0")),
            "lightship",
        ),
        // An opening inside the hull, and two with one name.
        (err("", &|s| s.replace("y = 5.0", "y = 2.0")), "inside"),
        (
            err(
                "[[openings]]\nname = \"side vent\"\nx = 1.0\ny = 5.0\nz = 9.0\n",
                &same,
            ),
            "side vent",
        ),
        // A windage polygon that crosses itself.
        (
            err("", &|s| {
                s.replace(
                        r#"{ kind = "area", area_m2 = 600.0, centroid_z_m = 9.0 }"#,
                        r#"{ kind = "polygon", points = [[0.0, 0.0], [10.0, 10.0], [10.0, 0.0], [0.0, 10.0]] }"#,
                    )
            }),
            "cross",
        ),
        // A loading that does not float.
        (
            err("", &|s| s.replace("mass_t = 2000.0", "mass_t = 7000.0")),
            "does not float",
        ),
        // A tank that does not exist, or a filling given twice over.
        (
            err("", &|s| s.replace("tank = \"WB\"", "tank = \"XX\"")),
            "no tank named",
        ),
        (
            err("", &|s| {
                s.replace("level_m = 3.0", "level_m = 3.0, percent = 50.0")
            }),
            "exactly one",
        ),
        // Conditions without a lightship.
        (
            err("", &|s| {
                s.replace("[lightship]\nmass_t = 2000.0\nkg_m = 4.0", "")
            }),
            "lightship",
        ),
        // A misspelt key names itself and its line.
        (
            err("", &|s| s.replace("density_t_m3 = 1.0", "densty = 1.0")),
            "densty",
        ),
    ];
    for (msg, want) in cases {
        assert!(msg.contains(want), "{want:?} not in {msg:?}");
        assert!(!msg.contains('\n'), "{msg:?}");
    }
}
