//! The trial-size ship of issue 20 end to end (`examples/trial/ship.toml`,
//! at a coarse resolution so that it runs in seconds): a lightship with a
//! TCG, unequal wing tanks, a slack full-breadth double bottom (negative
//! GM) and heavy cargo aft (the deck edge under water) give a complete
//! booklet with PASS and FAIL pages, each FAIL saying why; the hull read as
//! three CAD variants (closed; open deck, closed by `close_deck`; a port
//! half in mm, mirrored) gives the same booklet; and a hull with a bulb, a
//! sonar dome and a stern shelf has the sheer line's freeboard and
//! deck-immersion angle and its weather criterion judged.
//!
//! Independent values: on a hull wall-sided across the waterline at every
//! station, level, heeling about the centreline keeps each station's
//! volume, so the waterline pivots about (y = 0, z = T): the freeboard is
//! D − T upright and the deck edge at B/2 immerses at atan((D − T)/(B/2)).

use capsize::ShipFile;
use capsize::booklet::{Booklet, booklet};
use capsize_hydro::builtin::{
    TrialResolution, TrialVariant, trial_ship_variant, trial_ship_with_appendages,
};
use capsize_hydro::io::write_stl;
use capsize_hydro::mesh::RawMesh;
use capsize_hydro::{Hull, Waterplane};
use std::path::{Path, PathBuf};

const FULL: &str = r#"source = "trial:L=120,B=20,D=12,R=2""#;
const COARSE: &str = "nx=30,n_bottom=3,n_bilge=6,n_side=5";

fn coarse() -> TrialResolution {
    TrialResolution {
        nx: 30,
        n_bottom: 3,
        n_bilge: 6,
        n_side: 5,
    }
}

/// The example at the coarse resolution, 2° heel steps and no limiting KG
/// curve, with its `[hull]` source line replaced by `hull`.
fn trial(hull: &str) -> String {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/trial/ship.toml"
    ))
    .unwrap();
    for key in [FULL, "heel_step_deg = 1.0", "limiting_kg = true"] {
        assert!(text.contains(key), "the example lost {key:?}");
    }
    // The second-generation criteria have their own tests (sgisc*.rs, and
    // the CLI's booklet test of this ship).
    let (head, sgisc) = text.split_once("[sgisc]").expect("the example has [sgisc]");
    let rest = &sgisc[sgisc.find("\n[").expect("a table after [sgisc]")..];
    format!("{head}{rest}")
        .replace(FULL, hull)
        .replace("heel_step_deg = 1.0", "heel_step_deg = 2.0")
        .replace("limiting_kg = true", "limiting_kg = false")
}

fn coarse_spec() -> String {
    format!(r#"source = "trial:L=120,B=20,D=12,R=2,{COARSE}""#)
}

fn run(text: &str, base: &Path) -> Booklet {
    let file = ShipFile::parse(text, Path::new("trial.toml")).unwrap();
    booklet(&file, base).unwrap()
}

fn tmp() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("capsize-booklet-trial-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Coordinates on a grid of 2⁻¹¹ m, exact in float32 in m and (times
/// `factor` = 1000) in mm.
fn snapped(mut m: RawMesh, factor: f64) -> RawMesh {
    for v in &mut m.vertices {
        for c in v.iter_mut() {
            *c = (*c * 2048.0).round() / 2048.0 * factor;
        }
    }
    m
}

#[test]
fn the_trial_ship_booklet_is_complete_with_pass_and_fail_pages() {
    let b = run(&trial(&coarse_spec()), Path::new("."));
    let names: Vec<&str> = b.pages.iter().map(|p| p.condition.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "Ballast, wing tanks unequal",
            "Full load departure",
            "Slack double bottom",
            "Heavy cargo aft"
        ]
    );
    assert!(
        b.pages.iter().all(|p| p.judged.is_some()),
        "every page judged"
    );
    assert!(b.pages.iter().any(|p| p.pass), "a PASS page");
    assert!(b.pages.iter().any(|p| !p.pass), "a FAIL page");
    for p in &b.pages {
        // A FAIL says why, in words; a PASS has nothing to say.
        assert_eq!(
            p.pass,
            p.failures.is_empty(),
            "{}: {:?}",
            p.condition.name,
            p.failures
        );
        assert!(p.failures.iter().all(|f| f.split_whitespace().count() >= 4));
        let j = p.judged.as_ref().unwrap();
        // The freeboard at every GZ point changes sign where the deck edge
        // immerses (to port, the judged side of these conditions).
        assert_eq!(j.gz.freeboard_m.len(), j.gz.heels_deg.len());
        if let (Some(a), true) = (j.deck_immersion_deg, j.judged_side > 0.0) {
            let k = j.gz.heels_deg.iter().position(|h| *h >= a).unwrap();
            if k > 0 && a > 0.0 {
                assert!(
                    j.gz.freeboard_m[k - 1].unwrap() > 0.0,
                    "{}",
                    p.condition.name
                );
                assert!(j.gz.freeboard_m[k].unwrap() <= 1e-9, "{}", p.condition.name);
            }
        }
    }
    let page = |n: &str| b.pages.iter().find(|p| p.condition.name == n).unwrap();
    // The lightship's TCG and the unequal wing tanks: a list to port.
    let ballast = page("Ballast, wing tanks unequal");
    assert!(ballast.condition.g_m[1] > 0.1);
    let list = ballast.judged.as_ref().unwrap().list_deg.unwrap();
    assert!(list > 1.0, "list {list}");
    assert!(
        ballast.notes.iter().any(|n| n.contains("lists")),
        "{:?}",
        ballast.notes
    );
    // The slack double bottom: GM negative, corrected or with the liquid
    // moving, and the angle of loll in words.
    let slack = page("Slack double bottom");
    let j = slack.judged.as_ref().unwrap();
    assert!(
        j.gm_m < 0.0 && j.gm_conventional_m < 0.0,
        "{} {}",
        j.gm_m,
        j.gm_conventional_m
    );
    assert!(j.angle_of_loll_deg.is_some());
    assert!(
        slack
            .failures
            .iter()
            .any(|f| f.contains("not positive") && f.contains("lolls"))
    );
    // Heavy cargo aft: the deck edge under water at equilibrium.
    let aft = page("Heavy cargo aft");
    let j = aft.judged.as_ref().unwrap();
    let fb = j.freeboard_m.unwrap();
    assert!(fb < 0.0, "{fb}");
    assert!(
        j.equilibrium.hydrostatics.trim_deg < -1.0,
        "trimmed by the stern"
    );
    assert!(
        aft.failures
            .iter()
            .any(|f| f.contains("deck edge is under water"))
    );
    // The weather criterion was judged wherever GM > 0.
    for p in &b.pages {
        let j = p.judged.as_ref().unwrap();
        assert_eq!(j.weather.is_some(), j.gm_m > 0.0, "{}", p.condition.name);
    }
}

#[test]
fn the_three_mesh_variants_give_the_same_booklet() {
    let dir = tmp();
    let write = |name: &str, v: TrialVariant, factor: f64| {
        let mesh = trial_ship_variant(120.0, 20.0, 12.0, 2.0, coarse(), v, u64::MAX).unwrap();
        let path = dir.join(name);
        write_stl(&path, &snapped(mesh, factor)).unwrap();
        path
    };
    let closed = write("closed.stl", TrialVariant::Closed, 1.0);
    let open = write("open.stl", TrialVariant::OpenDeck, 1.0);
    let half = write("half_mm.stl", TrialVariant::PortHalf, 1000.0);
    let hull_line =
        |p: &Path, extra: &str| format!("source = {:?}\n{extra}", p.display().to_string());
    let books = [
        run(&trial(&hull_line(&closed, "")), &dir),
        run(&trial(&hull_line(&open, "close_deck = true")), &dir),
        run(
            &trial(&hull_line(
                &half,
                "units = \"mm\"\nmirror = true\nclose_deck = true",
            )),
            &dir,
        ),
    ];
    assert!(
        books[1]
            .mesh_repairs
            .iter()
            .any(|r| r.contains("closed an open boundary loop"))
    );
    assert!(books[2].mesh_repairs.iter().any(|r| r.contains("mirrored")));
    let close = |a: f64, b: f64, what: &str| {
        assert!(
            (a - b).abs() <= 1e-7 * b.abs().max(1.0),
            "{what}: {a} vs {b}"
        );
    };
    for other in &books[1..] {
        for (p, q) in books[0].pages.iter().zip(&other.pages) {
            assert_eq!(p.pass, q.pass, "{}", p.condition.name);
            assert_eq!(p.failures.len(), q.failures.len(), "{}", p.condition.name);
            let (a, b) = (p.judged.as_ref().unwrap(), q.judged.as_ref().unwrap());
            close(a.gm_m, b.gm_m, "GM");
            close(a.gm_conventional_m, b.gm_conventional_m, "GM conventional");
            close(a.freeboard_m.unwrap(), b.freeboard_m.unwrap(), "freeboard");
            close(a.list_deg.unwrap_or(0.0), b.list_deg.unwrap_or(0.0), "list");
            for (x, y) in a.gz.gz_m.iter().zip(&b.gz.gz_m) {
                if let (Some(x), Some(y)) = (x, y) {
                    close(*x, *y, "GZ");
                }
            }
        }
    }
}

#[test]
fn a_hull_with_a_bulb_a_sonar_dome_and_a_stern_shelf_has_its_sheer_line() {
    let (l, b, d, t) = (120.0, 20.0, 12.0, 8.5);
    let dir = tmp();
    let path = dir.join("appended.stl");
    write_stl(
        &path,
        &snapped(
            trial_ship_with_appendages(l, b, d, 2.0, coarse()).unwrap(),
            1.0,
        ),
    )
    .unwrap();
    let hull = Hull::from_file(&path).unwrap();
    let level = Waterplane::from_draft_heel_trim(t, 0.0, 0.0).unwrap();
    let hs = hull.hydrostatics(&level, 1.025, None).unwrap();
    let ship = |deck: &str| {
        format!(
            r#"
name = "appended"
[hull]
source = "appended.stl"
[lightship]
mass_t = {mass}
kg_m = 6.0
lcg_m = {lcg}
[wind]
profile = {{ kind = "area", area_m2 = 1800.0, centroid_z_m = 11.0 }}
[weather]
bilge = {{ kind = "round" }}
[booklet]
axis = "x"
max_heel_deg = 60.0
heel_step_deg = 2.0
kn_heels_deg = [20.0]
kn_displacements_t = [{mass}]
limiting_kg = false
{deck}
[[conditions]]
name = "level at T"
"#,
            mass = hs.displacement_t,
            lcg = hs.cob_m[0],
        )
    };
    let expected = ((d - t) / (0.5 * b)).atan().to_degrees();
    // The sheer line found on the hull, and given as a polyline (port only,
    // mirrored to starboard).
    let polyline = "[deck]\nedge = [[-60.0, 7.5, 12.0], [-24.0, 10.0, 12.0], [18.0, 10.0, 12.0], [60.0, 0.2, 12.0]]\n";
    for deck in ["", polyline] {
        let bk = run(&ship(deck), &dir);
        let p = &bk.pages[0];
        let j = p.judged.as_ref().unwrap();
        let fb = j.freeboard_m.unwrap();
        assert!((fb - (d - t)).abs() < 1e-6, "freeboard {fb} with {deck:?}");
        let a = j.deck_immersion_deg.unwrap();
        assert!(
            (a - expected).abs() < 1e-6,
            "deck immersion {a} vs {expected} with {deck:?}"
        );
        let w = j.weather.as_ref().expect("the weather criterion is judged");
        let used = w.inputs.deck_immersion_deg.unwrap();
        assert!((used - expected).abs() < 1e-6, "{used}");
        assert!(
            !p.failures.iter().any(|f| f.contains("deck edge")),
            "{:?}",
            p.failures
        );
    }
}

#[test]
fn a_deck_polyline_is_checked_and_mirrored() {
    let sec = capsize::ship_file::DeckSection {
        edge: vec![[-10.0, 4.0, 8.0], [0.0, 0.0, 8.5], [10.0, 5.0, 8.0]],
    };
    let pts = sec.points().unwrap();
    assert_eq!(pts.len(), 5, "two mirrored, the centreline point once");
    assert!(pts.iter().any(|p| p.y == -4.0) && pts.iter().any(|p| p.y == -5.0));
    let both = capsize::ship_file::DeckSection {
        edge: vec![[-10.0, 4.0, 8.0], [10.0, -5.0, 8.0]],
    };
    assert_eq!(
        both.points().unwrap().len(),
        2,
        "both sides given: not mirrored"
    );
    for bad in [
        vec![[0.0, 1.0, 2.0]],
        vec![[0.0, 1.0, 2.0], [f64::NAN, 0.0, 0.0]],
    ] {
        let e = capsize::ship_file::DeckSection { edge: bad }
            .points()
            .unwrap_err();
        assert!(e.to_string().contains("deck edge"), "{e}");
    }
}

/// The conventional GM at a large trim: with no liquids it is the GM itself
/// (G_fluid = G), where KM − KG is only GM·cos θ.
#[test]
fn the_conventional_gm_is_right_at_a_large_trim() {
    let text = r#"
name = "trimmed box"
[hull]
source = "box:L=60,B=10,D=10,nx=6,ny=4,nz=5"
[lightship]
mass_t = 2000.0
kg_m = 4.0
lcg_m = -20.0
[booklet]
axis = "x"
max_heel_deg = 30.0
heel_step_deg = 5.0
kn_heels_deg = [10.0]
kn_displacements_t = [2000.0]
limiting_kg = false
[[conditions]]
name = "by the stern"
"#;
    let b = run(text, Path::new("."));
    let j = b.pages[0].judged.as_ref().unwrap();
    let trim = j.upright_trim_deg;
    assert!(trim < -5.0, "trim {trim}");
    assert!(
        (j.gm_conventional_m - j.gm_m).abs() < 1e-9 * j.gm_m.abs().max(1.0),
        "{} vs {}",
        j.gm_conventional_m,
        j.gm_m
    );
}
