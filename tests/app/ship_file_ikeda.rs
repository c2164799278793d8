//! `[roll] damping = { kind = "ikeda", … }`: the simplified Ikeda damping of
//! the ship in its condition, against the method called by hand with the
//! particulars of a box barge in closed form.

use capsize::ShipFile;
use capsize::ship::RollDamping;
use capsize::ship_file::{DampingSpec, HullDamping};
use capsize_roll::ikeda::{IkedaInputs, simplified_ikeda};
use std::path::Path;

const G: f64 = 9.80665;

/// A box barge L × B × D at the volume ∇, with G at KG on the centreline.
fn barge(l: f64, b: f64, depth: f64, volume: f64, kg: f64, extra: &str) -> String {
    format!(
        r#"
[hull]
source = "box:L={l},B={b},D={depth}"

[loading]
volume_m3 = {volume}
kg_m = {kg}

[roll]
inertia = {{ kind = "gyradius", kxx_m = 4.0, added_fraction = 0.15 }}
damping = {{ kind = "ikeda", roll_amplitude_deg = 10.0 }}
{extra}
"#
    )
}

fn ship_file(text: &str) -> ShipFile {
    ShipFile::parse(text, Path::new("barge.toml")).unwrap()
}

/// b1, b2 of the ship built from the file.
fn file_b1_b2(file: &ShipFile) -> (f64, f64) {
    let ship = file.ship(Path::new(".")).unwrap();
    match ship.roll.unwrap().damping {
        RollDamping::Dimensional { b1, b2 } => (b1, b2),
        other => panic!("not dimensional: {other:?}"),
    }
}

/// The Ikeda inputs of the box barge in closed form: the waterline is the
/// box's L × B, d = ∇/(L·B), C_B = C_M = 1, OG = d − KG, GM = d/2 +
/// B²/(12·d) − KG, I = ρ∇·k²·(1 + a), ω0 = √(ρ∇·g·GM/I).
fn closed_form(
    (l, b, volume, kg): (f64, f64, f64, f64),
    keels: (f64, f64),
    rho: f64,
) -> IkedaInputs {
    let d = volume / (l * b);
    let gm = d / 2.0 + b * b / (12.0 * d) - kg;
    let mass_kg = rho * volume * 1e3;
    let inertia = mass_kg * 4.0f64.powi(2) * 1.15;
    IkedaInputs {
        length_m: l,
        breadth_m: b,
        draught_m: d,
        cb: 1.0,
        cm: 1.0,
        og_m: d - kg,
        bilge_keel_length_m: keels.0,
        bilge_keel_breadth_m: keels.1,
        roll_amplitude_deg: 10.0,
        omega_rad_s: (mass_kg * G * gm / inertia).sqrt(),
        rho,
    }
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-300)
}

#[test]
fn a_box_barge_with_bilge_keels_gets_the_ikeda_b1_b2_of_its_closed_form_particulars() {
    let (l, b, depth, volume, kg) = (40.0, 10.0, 6.0, 1200.0, 3.5);
    let file = ship_file(&barge(
        l,
        b,
        depth,
        volume,
        kg,
        "[bilge_keels]\nlength_m = 10.0\nbreadth_m = 0.3\n",
    ));
    assert_eq!(
        file.roll.as_ref().unwrap().damping,
        DampingSpec::Hull(HullDamping::Ikeda {
            roll_amplitude_deg: 10.0
        })
    );
    let (b1, b2) = file_b1_b2(&file);
    let inputs = closed_form((l, b, volume, kg), (10.0, 0.3), 1.025);
    let by_hand = simplified_ikeda(&inputs).unwrap();
    let (h1, h2) = by_hand.dimensional(&inputs);
    assert!(b1 > 0.0 && b2 > 0.0);
    assert!(close(b1, h1, 1e-9), "b1 {b1} vs {h1}");
    assert!(close(b2, h2, 1e-9), "b2 {b2} vs {h2}");
    // The components reported are the method's, with b1 and b2.
    let ship = file.ship(Path::new(".")).unwrap();
    let e = file.ikeda(&ship).unwrap().unwrap();
    assert!(close(e.damping.bilge_keel, by_hand.bilge_keel, 1e-9));
    assert!(close(e.damping.total, by_hand.total, 1e-9));
    // The ship carries them, for the diagram's report (CLI and Python).
    assert_eq!(ship.damping_notes(), e.notes().as_slice());
    let notes = e.notes().join("\n");
    for s in ["B̂_F", "B̂_W", "B̂_E", "B̂_BK", "b1 =", "b2 =", "10 m × 0.3 m"] {
        assert!(notes.contains(s), "{s} missing from {notes}");
    }
}

#[test]
fn without_bilge_keels_the_bilge_keel_part_is_zero_and_b2_is_the_eddy_part_alone() {
    let (l, b, depth, volume, kg) = (40.0, 12.0, 6.0, 1680.0, 3.0);
    let file = ship_file(&barge(l, b, depth, volume, kg, ""));
    let (b1, b2) = file_b1_b2(&file);
    let inputs = closed_form((l, b, volume, kg), (0.0, 0.0), 1.025);
    let by_hand = simplified_ikeda(&inputs).unwrap();
    assert_eq!(by_hand.bilge_keel, 0.0);
    let (h1, h2) = by_hand.dimensional(&inputs);
    assert!(close(b1, h1, 1e-9), "b1 {b1} vs {h1}");
    assert!(close(b2, h2, 1e-9), "b2 {b2} vs {h2}");
    // b2's equivalent linear coefficient at (φ_a, ω0) is the eddy part.
    let eq = 8.0 / (3.0 * std::f64::consts::PI)
        * inputs.omega_rad_s
        * inputs.roll_amplitude_deg.to_radians()
        * b2;
    assert!(close(eq, by_hand.eddy * by_hand.scale_n_m_s, 1e-12));
}

#[test]
fn the_ikeda_kind_says_why_it_cannot_be_computed() {
    // G above the metacentre: no natural roll frequency.
    let file = ship_file(&barge(40.0, 10.0, 6.0, 1200.0, 5.5, ""));
    let err = file.ship(Path::new(".")).unwrap_err().to_string();
    assert!(err.contains("GM > 0"), "{err}");
    // A roll amplitude that is not positive.
    let text = barge(40.0, 10.0, 6.0, 1200.0, 3.5, "")
        .replace("roll_amplitude_deg = 10.0", "roll_amplitude_deg = 0.0");
    let err = ship_file(&text)
        .ship(Path::new("."))
        .unwrap_err()
        .to_string();
    assert!(err.contains("roll_amplitude_deg"), "{err}");
    // An unknown field in the table is refused by name.
    let text = barge(40.0, 10.0, 6.0, 1200.0, 3.5, "")
        .replace("roll_amplitude_deg = 10.0", "roll_amplitude = 10.0");
    let err = ShipFile::parse(&text, Path::new("barge.toml"))
        .unwrap_err()
        .to_string();
    assert!(err.contains("roll_amplitude"), "{err}");
    // The given kinds still parse as before.
    let text = barge(40.0, 10.0, 6.0, 1200.0, 3.5, "").replace(
        "{ kind = \"ikeda\", roll_amplitude_deg = 10.0 }",
        "{ kind = \"zeta\", zeta = 0.05 }",
    );
    let file = ship_file(&text);
    assert!(
        file.ship(Path::new("."))
            .unwrap()
            .damping_notes()
            .is_empty()
    );
    assert!(
        file.ikeda(&file.ship(Path::new(".")).unwrap())
            .unwrap()
            .is_none()
    );
    assert!(matches!(
        file.ship(Path::new(".")).unwrap().roll.unwrap().damping,
        RollDamping::Zeta { zeta, .. } if zeta == 0.05
    ));
}

#[test]
fn the_booklet_notes_each_condition_s_ikeda_damping_or_why_it_has_none() {
    // A 60 × 10 × 10 m barge: lightship 2000 t at KG 4; "light" as it is
    // (T = 3.25 m, GM = 0.19 m); "top heavy" with 1000 t at z = 12 m
    // (GM < 0: no natural roll frequency).
    let text = r#"
name = "barge"
[hull]
source = "box:L=60,B=10,D=10,nx=6,ny=4,nz=5"

[lightship]
mass_t = 2000.0
kg_m = 4.0

[roll]
inertia = { kind = "gyradius", kxx_m = 4.0, added_fraction = 0.15 }
damping = { kind = "ikeda", roll_amplitude_deg = 10.0 }

[[conditions]]
name = "light"
items = []

[[conditions]]
name = "top heavy"
items = [{ name = "block", mass_t = 1000.0, x_m = 0.0, z_m = 12.0 }]
"#;
    let file = ship_file(text);
    let base = Path::new(".");
    let b = capsize::booklet::booklet(&file, base).unwrap();
    assert_eq!(b.pages.len(), 2);
    let light = b.pages[0].notes.join("\n");
    let ship = file.ship_in(base, Some("light")).unwrap();
    let e = file.ikeda(&ship).unwrap().unwrap();
    assert!(light.contains("simplified Ikeda"), "{light}");
    assert!(light.contains(&format!("b1 = {:.4e}", e.b1)), "{light}");
    let heavy = b.pages[1].notes.join("\n");
    assert!(
        heavy.contains("simplified Ikeda method not computed") && heavy.contains("GM > 0"),
        "{heavy}"
    );
}
