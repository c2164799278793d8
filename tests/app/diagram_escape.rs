//! The capsize diagram with the simulated escape boundary beside the wedge,
//! and the report's words where they disagree.

use capsize::diagram::BranchKind;
use capsize::hydro::{Axis, Hull};
use capsize::roll::Model;
use capsize::{DiagramOptions, Ship, ShipLoading, capsize_diagram};

#[test]
fn escape_equation_simulated_escape_lies_at_the_final_crisis_above_the_flip() {
    let model = Model::escape(0.05, 0.0, 0.85).unwrap();
    let opts = DiagramOptions {
        omega_min: 0.8,
        omega_max: 0.9,
        points: 3,
        methods: vec!["shooting".into(), "simulation".into()],
        f_max: 0.2,
        ..DiagramOptions::default()
    };
    let d = capsize_diagram(&model, &opts).unwrap();
    let w = &d.wedges[0];
    let sim = d.simulated.as_ref().unwrap();
    let (p, s) = (&w.points[1], &sim.points[1]);
    assert!((p.omega - 0.85).abs() < 1e-12);
    let f_flip = p.f.unwrap();
    assert_eq!(w.boundary[1], Some(BranchKind::Flip));
    assert!((f_flip - 0.1005).abs() < 2e-3, "flip at {f_flip}");
    let f_sim = s.f_escape.unwrap();
    assert!((f_sim - 0.109).abs() < 2e-3, "escape at {f_sim}");
    // The simulated boundary never lies below the wedge on this grid (to
    // the bisection's tolerance: at Ω = 0.8 both are the fold).
    let tol = sim.options.refine_tol;
    for (p, s) in w.points.iter().zip(&sim.points) {
        if let (Some(fw), Some(fs)) = (p.f, s.f_escape) {
            assert!(
                fs >= fw - tol,
                "Ω = {}: simulated {fs} below the wedge {fw}",
                p.omega
            );
        }
    }
    // 9% apart at Ω = 0.85: the report says the flip is not yet capsize.
    assert!(
        d.findings
            .iter()
            .any(|f| f.contains("not the capsize boundary") && f.contains("section period 1 → 2")),
        "{:?}",
        d.findings
    );
}

#[test]
fn a_stiffening_then_softening_hull_is_reported_as_not_capsizing_at_the_wedge() {
    // A wide barge 120 × 20 × 10 m at T = 6 m, GM_T = 1.31 m: GZ/φ rises up
    // to deck-edge immersion at 21.8°, then falls. Its wedge's lowest point
    // sits near Ω = 1.1, where the motion from rest stays bounded.
    let hull = Hull::from_spec_or_path("box:L=120,B=20,D=10").unwrap();
    let loading = ShipLoading {
        mass_t: None,
        volume_m3: Some(14400.0),
        kg_m: 7.25,
        lcg_m: 0.0,
        tcg_m: 0.0,
    };
    let ship = Ship::new(hull, "barge", 1.025, loading).unwrap();
    let r = ship.restoring(Axis::Fixed).unwrap();
    assert!((r.gm_m - (3.0 + 400.0 / 72.0 - 7.25)).abs() < 1e-9);
    let model = Model::new(
        capsize::roll::Restoring::Tabulated(r.curve.clone()),
        capsize::roll::Damping::linear_ratio(0.05),
        0.0,
        capsize::roll::Forcing {
            f: 0.0,
            omega: 1.0,
            psi0: 0.0,
        },
    )
    .unwrap();
    let opts = DiagramOptions {
        omega_min: 1.05,
        omega_max: 1.15,
        points: 3,
        methods: vec!["hb-7".into(), "simulation".into()],
        f_max: 0.3,
        ..DiagramOptions::default()
    };
    let d = capsize_diagram(&model, &opts).unwrap();
    let w = &d.wedges[0];
    let sim = d.simulated.as_ref().unwrap();
    let fw = w.points[1].f.expect("a wedge at Ω = 1.1");
    assert!(fw < 0.1, "{fw}");
    let fs = sim.points[1].f_escape.unwrap_or(f64::INFINITY);
    assert!(
        fs > 2.0 * fw,
        "from rest it escapes at {fs}, the wedge says {fw}"
    );
    assert!(
        d.findings
            .iter()
            .any(|f| f.contains("hb-7 wedge is not the capsize boundary")),
        "{:?}",
        d.findings
    );
}
