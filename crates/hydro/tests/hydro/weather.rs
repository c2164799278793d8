//! Wind levers and the 2008 IS Code weather criterion (Part A 2.3), checked
//! against hand calculations, closed forms and brute-force quadrature of
//! the analytic curves and hulls (never the project's own interpolant).

use capsize_hydro::equilibrium::Loading;
use capsize_hydro::math::Vec3;
use capsize_hydro::weather::{
    Bilge, K_TABLE, S_TABLE, S_TABLE_CIRC1200, Theta2Limit, WeatherInputs, X1_TABLE, X2_TABLE,
    interpolate, k_keels, s_code, weather_criterion, weather_criterion_with_theta1, x1, x2,
};
use capsize_hydro::wind::{Wind, WindLever, WindProfile, lw1};
use capsize_hydro::{Hull, Waterplane};

/// Composite Simpson over [a, b] with n (even) intervals.
fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let mut s = f(a) + f(b);
    for i in 1..n {
        s += if i % 2 == 1 { 4.0 } else { 2.0 } * f(a + i as f64 * h);
    }
    s * h / 3.0
}

/// The root of f on [a, b] (f(a), f(b) of opposite signs) by bisection.
fn bisect(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let fa = f(a);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if (f(m) > 0.0) == (fa > 0.0) {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

fn inputs(heels: Vec<f64>, gz: Vec<f64>, lw1_m: f64) -> WeatherInputs {
    WeatherInputs {
        heels_deg: heels,
        gz_m: gz,
        lw1_m,
        flooding_angle_deg: None,
        deck_immersion_deg: None,
        breadth_m: 10.0,
        draught_m: 5.0,
        block_coefficient: 1.0,
        length_wl_m: 40.0,
        kg_m: 3.6,
        gm_m: 2.5 + 100.0 / 60.0 - 3.6,
        bilge: Bilge::Round,
    }
}

// ---------------------------------------------------------------- box barge

/// Box barge 40 × 10 × 12 m at draught 5 m, KG 3.6 m: KB = 2.5, BM =
/// B²/(12T) = 5/3, GM = 0.5667 m. Wall-sided to the bilge emergence at 45°.
const L: f64 = 40.0;
const B: f64 = 10.0;
const D: f64 = 12.0;
const T: f64 = 5.0;
const KG: f64 = 3.6;

fn bm() -> f64 {
    B * B / (12.0 * T)
}
fn gm() -> f64 {
    T / 2.0 + bm() - KG
}
fn wall_sided(phi: f64) -> f64 {
    phi.sin() * (gm() + 0.5 * bm() * phi.tan().powi(2))
}

#[test]
fn box_barge_weather_criterion_by_hand() {
    // Wind: the box's side above the waterline, 40 × 7 m, centre at
    // z = 8.5; Z to half the draught: 8.5 − 2.5 = 6 m. Δ = 2050 t.
    let hull = Hull::from_spec_or_path("box:L=40,B=10,D=12,nx=8,ny=4,nz=12").unwrap();
    let plane = Waterplane::from_draft_heel_trim(T, 0.0, 0.0).unwrap();
    let mass = L * B * T * 1.025;
    let wind = Wind {
        pressure_pa: 504.0,
        profile: WindProfile::Polygon {
            points: vec![[-20.0, 0.0], [20.0, 0.0], [20.0, D], [-20.0, D]],
        },
        lever: WindLever::HalfDraught,
    };
    let lev = wind.levers(&hull, &plane, mass).unwrap();
    assert!((lev.area_m2 - 280.0).abs() < 1e-9 && (lev.centroid_z_m - 8.5).abs() < 1e-12);
    assert!((lev.mean_draught_m - T).abs() < 1e-12 && (lev.lever_z_m - 6.0).abs() < 1e-12);
    let lw1_hand = 504.0 * 280.0 * 6.0 / (1000.0 * 9.81 * 2050.0);
    assert!((lev.lw1_m - lw1_hand).abs() < 1e-15, "{}", lev.lw1_m);
    assert!((lev.lw2_m - 1.5 * lw1_hand).abs() < 1e-15);
    // The lateral centre of the box is at T/2 for the same wind: Z agrees.
    let lat = Wind {
        lever: WindLever::LateralCentre,
        ..wind.clone()
    }
    .levers(&hull, &plane, mass)
    .unwrap();
    assert!((lat.lever_z_m - 6.0).abs() < 1e-9 && (lat.lateral_area_m2 - 200.0).abs() < 1e-9);

    // The hull's own GZ is the wall-sided formula (up to 45°).
    let heels: Vec<f64> = (0..=45).map(f64::from).collect();
    let load = Loading::from_volume(L * B * T, Vec3::new(0.0, 0.0, KG)).unwrap();
    let curve = hull.gz_fixed_trim(&load, &heels, 0.0).unwrap();
    for p in &curve.points {
        let w = wall_sided(p.heel_deg.to_radians());
        assert!(
            (p.gz_m - w).abs() < 1e-9,
            "{}: {} vs {w}",
            p.heel_deg,
            p.gz_m
        );
    }
    let gz: Vec<f64> = curve.points.iter().map(|p| p.gz_m).collect();
    let mut inp = inputs(heels, gz, lev.lw1_m);
    inp.flooding_angle_deg = Some(40.0);
    inp.deck_immersion_deg = Some((7f64 / 5.0).atan().to_degrees());
    let rep = weather_criterion(&inp).unwrap();

    // θ1 by hand: B/d = 2 → X1 = 1; C_B = 1 → X2 = 1; k = 1;
    // OG = −1.4, r = 0.73 − 0.6·0.28 = 0.562; C = 0.373 + 0.046 − 0.0172;
    // T = 2·C·B/√GM; s between 8 s (0.093) and 12 s (0.065).
    let c = 0.373 + 0.023 * 2.0 - 0.043 * 0.4;
    let period = 2.0 * c * B / gm().sqrt();
    let s = 0.093 + (0.065 - 0.093) * (period - 8.0) / 4.0;
    let r = 0.73 + 0.6 * (KG - T) / T;
    let theta1 = 109.0 * (r * s).sqrt();
    assert!((rep.c - c).abs() < 1e-15 && (rep.roll_period_s - period).abs() < 1e-12);
    assert!((rep.s - s).abs() < 1e-14 && (rep.r - r).abs() < 1e-14);
    assert_eq!((rep.x1, rep.x2, rep.k), (1.0, 1.0, 1.0));
    assert!((rep.theta1_formula_deg - theta1).abs() < 1e-12);
    assert!(rep.curve_mirrored && rep.outside_tables.is_empty());

    // Angles and areas from the analytic curve: bisection and Simpson.
    let lw1_v = lev.lw1_m;
    let lw2_v = 1.5 * lw1_v;
    let theta0 = bisect(|p| wall_sided(p) - lw1_v, 0.0, 0.5);
    let theta_x = bisect(|p| wall_sided(p) - lw2_v, 0.0, 0.5);
    let start = theta0 - theta1.to_radians();
    let theta2 = 40f64.to_radians();
    let a = simpson(|p| lw2_v - wall_sided(p), start, theta_x, 20_000);
    let b = simpson(|p| wall_sided(p) - lw2_v, theta_x, theta2, 20_000);
    let deg = |v: f64| v.to_degrees();
    assert!((rep.theta0_deg.unwrap() - deg(theta0)).abs() < 1e-4);
    assert!((rep.theta_lw2_deg.unwrap() - deg(theta_x)).abs() < 1e-4);
    assert!((rep.roll_start_deg.unwrap() - deg(start)).abs() < 1e-4);
    assert!(rep.theta_c_deg.is_none());
    assert_eq!(rep.theta2_governed_by, Some(Theta2Limit::Flooding));
    assert_eq!(rep.theta2_deg, Some(40.0));
    let (ra, rb) = (rep.area_a_mrad.unwrap(), rep.area_b_mrad.unwrap());
    eprintln!(
        "box barge: {rep:#?}\nhand: θ0 {} θx {} start {} a {a} b {b}",
        deg(theta0),
        deg(theta_x),
        deg(start)
    );
    assert!((ra - a).abs() < 2e-6, "a = {ra} vs {a}");
    assert!((rb - b).abs() < 2e-6, "b = {rb} vs {b}");
    assert!((rep.area_margin_mrad.unwrap() - (b - a)).abs() < 4e-6);
    assert!((rep.area_ratio.unwrap() - b / a).abs() < 1e-3);
    assert_eq!(rep.areas_pass, b >= a);
    // θ0 limit: min(16°, 0.8·54.46°) = 16°.
    assert_eq!(rep.theta0_limit_deg, 16.0);
    assert!(rep.theta0_pass && rep.pass == (b >= a));
}

#[test]
fn a_sine_curve_sets_the_second_intercept_in_closed_form() {
    // GZ = A sin 3φ (vanishing at 60°), lw2 = 0.6·A: sin 3φ = 0.6 at
    // φx = asin(0.6)/3 and φc = (π − asin 0.6)/3 = 47.7° < 50°.
    let amp = 0.3;
    let (lw1_v, lw2_v) = (0.4 * amp, 0.6 * amp);
    let heels: Vec<f64> = (0..=60).map(f64::from).collect();
    let gz: Vec<f64> = heels
        .iter()
        .map(|h| amp * (3.0 * h.to_radians()).sin())
        .collect();
    let inp = inputs(heels, gz, lw1_v);
    let theta1 = 15.0;
    let rep = weather_criterion_with_theta1(&inp, theta1).unwrap();
    assert!(rep.theta1_given && rep.theta1_deg == theta1);
    let q = 0.6f64.asin();
    let (px, pc) = (q / 3.0, (std::f64::consts::PI - q) / 3.0);
    let p0 = 0.4f64.asin() / 3.0;
    let ps = p0 - theta1.to_radians();
    let prim = |p: f64| -amp * (3.0 * p).cos() / 3.0;
    let a = lw2_v * (px - ps) - (prim(px) - prim(ps));
    let b = (prim(pc) - prim(px)) - lw2_v * (pc - px);
    assert!((rep.theta0_deg.unwrap() - p0.to_degrees()).abs() < 2e-3);
    assert!((rep.theta_lw2_deg.unwrap() - px.to_degrees()).abs() < 2e-3);
    assert!((rep.theta_c_deg.unwrap() - pc.to_degrees()).abs() < 2e-3);
    assert_eq!(rep.theta2_governed_by, Some(Theta2Limit::SecondIntercept));
    assert!(
        (rep.area_a_mrad.unwrap() - a).abs() < 2e-5,
        "{:?} {a}",
        rep.area_a_mrad
    );
    assert!(
        (rep.area_b_mrad.unwrap() - b).abs() < 2e-5,
        "{:?} {b}",
        rep.area_b_mrad
    );
    // The same curve given over negative heels too is not mirrored and
    // gives the same answer.
    let heels2: Vec<f64> = (-60..=60).map(f64::from).collect();
    let gz2: Vec<f64> = heels2
        .iter()
        .map(|h| amp * (3.0 * h.to_radians()).sin())
        .collect();
    let rep2 = weather_criterion_with_theta1(&inputs(heels2, gz2, lw1_v), theta1).unwrap();
    assert!(!rep2.curve_mirrored);
    assert!((rep2.area_a_mrad.unwrap() - a).abs() < 2e-5);
    assert!((rep2.area_b_mrad.unwrap() - b).abs() < 2e-5);
}

#[test]
fn missing_intercepts_fail_with_a_reason() {
    let heels: Vec<f64> = (0..=60).map(f64::from).collect();
    let gz: Vec<f64> = heels
        .iter()
        .map(|h| 0.3 * (3.0 * h.to_radians()).sin())
        .collect();
    // lw1 above GZ_max: no θ0.
    let r = weather_criterion(&inputs(heels.clone(), gz.clone(), 0.35)).unwrap();
    assert!(!r.pass && r.theta0_deg.is_none() && r.area_a_mrad.is_none());
    assert!(r.reasons[0].contains("never meets"), "{:?}", r.reasons);
    // lw1 below GZ_max, lw2 = 1.5 lw1 above it.
    let r = weather_criterion(&inputs(heels, gz, 0.25)).unwrap();
    assert!(!r.pass && r.theta0_deg.is_some() && r.theta_lw2_deg.is_none());
    assert!(
        r.reasons.iter().any(|s| s.contains("gust")),
        "{:?}",
        r.reasons
    );
    assert!(r.area_a_mrad.unwrap_or(f64::NAN).is_nan() && !r.areas_pass);
}

// ------------------------------------------------------------------ tables

#[test]
fn every_table_interpolates_at_nodes_between_and_beyond() {
    for table in [
        &X1_TABLE[..],
        &X2_TABLE[..],
        &K_TABLE[..],
        &S_TABLE[..],
        &S_TABLE_CIRC1200[..],
    ] {
        for &(x, y) in table {
            assert_eq!(interpolate(table, x), y);
        }
        for w in table.windows(2) {
            let mid = interpolate(table, 0.5 * (w[0].0 + w[1].0));
            assert!((mid - 0.5 * (w[0].1 + w[1].1)).abs() < 1e-15);
            let q = interpolate(table, 0.75 * w[0].0 + 0.25 * w[1].0);
            assert!((q - (0.75 * w[0].1 + 0.25 * w[1].1)).abs() < 1e-15);
        }
        let (first, last) = (table[0], table[table.len() - 1]);
        assert_eq!(interpolate(table, first.0 - 10.0), first.1);
        assert_eq!(interpolate(table, last.0 + 10.0), last.1);
    }
    // The Code's figures at a few points, typed from the Code.
    assert_eq!(x1(2.0), 1.0);
    assert!((x1(3.3) - 0.84).abs() < 1e-15);
    assert_eq!(x1(4.0), 0.80);
    assert_eq!(x2(0.3), 0.75);
    assert!((x2(0.625) - 0.96).abs() < 1e-15);
    assert_eq!(x2(0.8), 1.0);
    assert!((k_keels(1.25) - 0.965).abs() < 1e-15);
    assert_eq!(k_keels(5.0), 0.70);
    assert!((s_code(10.0) - 0.079).abs() < 1e-15);
    assert_eq!(s_code(5.0), 0.100);
    assert_eq!(s_code(30.0), 0.035);
}

#[test]
fn bilge_keels_take_k_from_the_table() {
    let heels: Vec<f64> = (0..=60).map(f64::from).collect();
    let gz: Vec<f64> = heels
        .iter()
        .map(|h| 0.3 * (3.0 * h.to_radians()).sin())
        .collect();
    let mut inp = inputs(heels, gz, 0.05);
    // A_k·100/(L·B) = 10·100/400 = 2.5 → k = 0.79.
    inp.bilge = Bilge::Keels { area_m2: 10.0 };
    let r = weather_criterion(&inp).unwrap();
    assert!((r.keel_ratio.unwrap() - 2.5).abs() < 1e-15 && r.k == 0.79);
    inp.bilge = Bilge::Sharp;
    assert_eq!(weather_criterion(&inp).unwrap().k, 0.7);
}

#[test]
fn a_ship_outside_the_ranges_of_the_tables_is_reported() {
    let heels: Vec<f64> = (0..=60).map(f64::from).collect();
    let gz: Vec<f64> = heels
        .iter()
        .map(|h| 0.3 * (3.0 * h.to_radians()).sin())
        .collect();
    let mut inp = inputs(heels, gz, 0.05);
    // B/d = 4, KG/d − 1 = 0.6, GM = 0.05 m → T ≈ 33 s.
    inp.breadth_m = 20.0;
    inp.draught_m = 5.0;
    inp.kg_m = 8.0;
    inp.gm_m = 0.05;
    let r = weather_criterion(&inp).unwrap();
    assert_eq!(r.outside_tables.len(), 3, "{:?}", r.outside_tables);
    assert!(r.outside_tables[0].contains("B/d"));
    assert!(r.outside_tables[1].contains("KG/d"));
    assert!(r.outside_tables[2].contains("T ="));
    assert!(r.roll_period_s > 20.0);
}

#[test]
fn bad_inputs_are_errors() {
    let heels: Vec<f64> = (0..=60).map(f64::from).collect();
    let gz: Vec<f64> = heels
        .iter()
        .map(|h| 0.3 * (3.0 * h.to_radians()).sin())
        .collect();
    let ok = inputs(heels.clone(), gz.clone(), 0.05);
    weather_criterion(&ok).unwrap();
    let mut bad = ok.clone();
    bad.gz_m[3] = f64::NAN;
    assert!(weather_criterion(&bad).is_err());
    let mut bad = ok.clone();
    bad.gz_m.pop();
    assert!(weather_criterion(&bad).is_err());
    let mut bad = ok.clone();
    bad.lw1_m = -0.1;
    assert!(weather_criterion(&bad).is_err());
    let mut bad = ok.clone();
    bad.gm_m = 0.0;
    assert!(weather_criterion(&bad).is_err());
    let mut bad = ok.clone();
    bad.breadth_m = f64::INFINITY;
    assert!(weather_criterion(&bad).is_err());
    let mut bad = ok.clone();
    bad.bilge = Bilge::Keels { area_m2: -1.0 };
    assert!(weather_criterion(&bad).is_err());
    let mut bad = ok.clone();
    bad.flooding_angle_deg = Some(-5.0);
    assert!(weather_criterion(&bad).is_err());
    // A curve starting above 0°, or at 0° with GZ(0) ≠ 0.
    let mut bad = ok.clone();
    bad.heels_deg = heels.iter().map(|h| h + 1.0).collect();
    assert!(weather_criterion(&bad).is_err());
    let mut bad = ok.clone();
    bad.gz_m[0] = 0.01;
    assert!(weather_criterion(&bad).is_err());
    // A curve too short to reach θ2 (no θc, ends at 30°).
    let mut bad = ok.clone();
    bad.heels_deg.truncate(31);
    bad.gz_m.truncate(31);
    let e = weather_criterion(&bad).unwrap_err();
    assert!(e.to_string().contains("θ2"), "{e}");
    assert!(weather_criterion_with_theta1(&ok, -1.0).is_err());
    // Wind levers: negative pressure or area, non-finite displacement.
    assert!(lw1(-504.0, 100.0, 5.0, 1000.0).is_err());
    assert!(lw1(504.0, -100.0, 5.0, 1000.0).is_err());
    assert!(lw1(504.0, 100.0, 5.0, f64::NAN).is_err());
}

// ----------------------------------------------------------- lateral centre

#[test]
fn box_lateral_area_upright_through_vertices_and_heeled() {
    // nz = 12 over D = 12: the plane z = 5 runs through a row of vertices.
    let hull = Hull::from_spec_or_path("box:L=40,B=10,D=12,nx=8,ny=4,nz=12").unwrap();
    let up = Waterplane::from_draft_heel_trim(5.0, 0.0, 0.0).unwrap();
    let (a, z) = hull.lateral_centre(&up).unwrap();
    assert!(
        (a - 200.0).abs() < 1e-9 && (z - 2.5).abs() < 1e-12,
        "{a} {z}"
    );
    // Heeled 10° to port: the profile runs up to the port waterline
    // 5 + 5·tan 10° all along.
    let heeled = Waterplane::from_draft_heel_trim(5.0, 10.0, 0.0).unwrap();
    let top = 5.0 + 5.0 * 10f64.to_radians().tan();
    let (a, z) = hull.lateral_centre(&heeled).unwrap();
    assert!((a - 40.0 * top).abs() < 1e-9, "{a} vs {}", 40.0 * top);
    assert!((z - top / 2.0).abs() < 1e-12);
    // Trimmed 2° by the bow: a trapezoid, T(x) = 5 + x·tan 2°.
    let trim = Waterplane::from_draft_heel_trim(5.0, 0.0, 2.0).unwrap();
    let t2 = 2f64.to_radians().tan();
    let area = simpson(|x| 5.0 + x * t2, -20.0, 20.0, 100);
    let mom = simpson(|x| 0.5 * (5.0 + x * t2).powi(2), -20.0, 20.0, 100);
    let (a, z) = hull.lateral_centre(&trim).unwrap();
    assert!((a - area).abs() < 1e-9 && (z - mom / area).abs() < 1e-12);
    let dry = Waterplane::from_draft_heel_trim(-1.0, 0.0, 0.0).unwrap();
    assert!(hull.lateral_centre(&dry).is_err());
}

/// The analytic Wigley hull's profile below a heeled, trimmed plane by
/// brute-force quadrature: a point (x, z) is wet when some y in [−h, h]
/// is under z = T0 + x·tanθ + y·tanφ, i.e. z < T0 + x·tanθ + h·tanφ.
fn wigley_profile(l: f64, b: f64, t: f64, t0: f64, heel: f64, trim: f64) -> (f64, f64) {
    let h = |x: f64, z: f64| {
        let xi = 2.0 * x / l;
        let zeta = if z < t { (t - z) / t } else { 0.0 };
        0.5 * b * (1.0 - xi * xi) * (1.0 - zeta * zeta)
    };
    let (tp, tt) = (heel.to_radians().tan(), trim.to_radians().tan());
    let top = |x: f64| bisect(|z| t0 + x * tt + h(x, z) * tp - z, 0.0, 10.0);
    let area = simpson(top, -l / 2.0, l / 2.0, 4000);
    let mom = simpson(|x| 0.5 * top(x).powi(2), -l / 2.0, l / 2.0, 4000);
    (area, mom / area)
}

#[test]
fn wigley_lateral_area_matches_quadrature_of_the_analytic_hull() {
    let (t0, heel, trim) = (5.0, 12.0, 0.5);
    let (area, z) = wigley_profile(100.0, 10.0, 6.25, t0, heel, trim);
    let plane = Waterplane::from_draft_heel_trim(t0, heel, trim).unwrap();
    let mut errors = Vec::new();
    for (nx, nb) in [(40, 12), (160, 48)] {
        let hull = Hull::from_spec_or_path(&format!(
            "wigley:L=100,B=10,T=6.25,D=10,nx={nx},nz_below={nb},nz_above=4"
        ))
        .unwrap();
        let (a, zl) = hull.lateral_centre(&plane).unwrap();
        errors.push(((a - area).abs() / area, (zl - z).abs()));
    }
    eprintln!(
        "wigley lateral: quadrature A = {area} z = {z}; (rel. area error, z error) {errors:?}"
    );
    // The mesh converges to the analytic hull, at second order (×16 for
    // 4× the panels; measured 2.3e-4 → 1.3e-5 in area).
    assert!(errors[1].0 < 3e-5 && errors[1].1 < 1e-4, "{errors:?}");
    assert!(errors[0].0 > 10.0 * errors[1].0, "{errors:?}");
    assert!(errors[0].1 > 10.0 * errors[1].1, "{errors:?}");
    // Upright, the Wigley's profile is the rectangle L × T0.
    let hull =
        Hull::from_spec_or_path("wigley:L=100,B=10,T=6.25,D=10,nx=40,nz_below=12,nz_above=4")
            .unwrap();
    let (a, zl) = hull
        .lateral_centre(&Waterplane::from_draft_heel_trim(6.25, 0.0, 0.0).unwrap())
        .unwrap();
    assert!(
        (a - 625.0).abs() < 1e-9 && (zl - 3.125).abs() < 1e-12,
        "{a} {zl}"
    );
}

#[test]
fn the_wind_reads_from_json_with_its_defaults() {
    let w: Wind = serde_json::from_str(
        r#"{"profile": {"kind": "polygon", "points": [[0, 0], [10, 0], [10, 5]]}}"#,
    )
    .unwrap();
    assert_eq!(w.pressure_pa, 504.0);
    assert_eq!(w.lever, WindLever::HalfDraught);
    let w: Wind = serde_json::from_str(
        r#"{"pressure_pa": 350, "lever": "lateral_centre",
            "profile": {"kind": "area", "area_m2": 120, "centroid_z_m": 7.5}}"#,
    )
    .unwrap();
    assert_eq!(w.lever, WindLever::LateralCentre);
    assert_eq!(w.profile.above_waterline(3.0).unwrap(), (120.0, 7.5));
    assert!(
        serde_json::from_str::<WindProfile>(
            r#"{"kind": "area", "area_m2": 1, "centroid_z_m": 1, "x": 2}"#
        )
        .is_err()
    );
    let bilge: Bilge = serde_json::from_str(r#"{"kind": "keels", "area_m2": 12.5}"#).unwrap();
    assert_eq!(bilge, Bilge::Keels { area_m2: 12.5 });
}
