//! The capsize wedge of a hull's own GZ curve (the Wigley hull of the demo,
//! tabulated): the boundary continued from rest stays in [0, f_max] even
//! where the branch folds back through F = 0 or leaves the range in one
//! long step with an event beyond it.

use capsize::hydro::math::Vec3;
use capsize::hydro::{Hull, Loading, RHO_SEA, Waterplane};
use capsize::roll::wedge::{LociOptions, Method, response_branch, wedge_point};
use capsize::roll::{Damping, Forcing, Model, Restoring, TabulatedGz};

fn wigley_model() -> Model {
    let hull =
        Hull::from_spec_or_path("wigley:L=100,B=10,T=6.25,D=10,nx=120,nz_below=24,nz_above=8")
            .unwrap();
    let g = Vec3::new(0.0, 0.0, 4.5);
    let design = hull
        .hydrostatics(
            &Waterplane::from_draft_heel_trim(6.25, 0.0, 0.0).unwrap(),
            RHO_SEA,
            Some(g),
        )
        .unwrap();
    let load = Loading::from_volume(design.volume_m3, g).unwrap();
    let heels: Vec<f64> = (0..=180).map(f64::from).collect();
    let curve = hull.gz_fixed_trim(&load, &heels, 0.0).unwrap();
    let h: Vec<f64> = curve.points.iter().map(|p| p.heel_deg).collect();
    let gz: Vec<f64> = curve.points.iter().map(|p| p.gz_m).collect();
    // GM as the slope of the GZ curve at upright (the curve's own GM).
    let table = TabulatedGz::from_gz(&h, &gz, curve.summary.gm0_m.unwrap()).unwrap();
    Model::new(
        Restoring::Tabulated(table),
        Damping::linear_ratio(0.05),
        0.0,
        Forcing {
            f: 0.0,
            omega: 1.0,
            psi0: 0.0,
        },
    )
    .unwrap()
}

#[test]
fn hull_wedge_boundaries_stay_in_the_forcing_range() {
    let m = wigley_model();
    let f_max = 0.4;
    let opts = LociOptions {
        f_max,
        ..LociOptions::default()
    };
    // Ω = 1.1: the resonant branch's instability lies past f_max; Ω = 1.26:
    // the branch folds back to F < 0.
    for omega in [0.5 + 30.0 * 0.02, 0.5 + 38.0 * 0.02] {
        let b = response_branch(&m, Method::Shooting, omega, &opts).unwrap();
        for e in &b.events {
            assert!(
                (0.0..=f_max).contains(&e.p),
                "Ω={omega}: event at F={}",
                e.p
            );
        }
        let wp = wedge_point(&m, Method::Shooting, omega, &opts).unwrap();
        for f in [wp.f, wp.f_fold, wp.f_instability].into_iter().flatten() {
            assert!((0.0..=f_max).contains(&f), "Ω={omega}: boundary F={f}");
        }
    }
}
