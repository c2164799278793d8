//! The figures of the design report at a coarse scale: the free map, the
//! slices in ζ and φ_v, the Wigley hull family, and constraint (b) (the IS
//! Code 2.2 criteria met at GM 0.5 m, φ_v 50°) with its slices, printed as
//! markdown. Run by hand: `cargo run --release --example design_figures`.

use capsize::design::{Constraint, DesignMapOptions, DesignOptions, design};
use capsize::design::{HullFamilyOptions, design_slices, hull_family};

fn main() -> capsize::Result<()> {
    let t = std::time::Instant::now();
    let free = DesignOptions {
        map: DesignMapOptions {
            grid: 9,
            ..DesignMapOptions::default()
        },
        ..DesignOptions::default()
    };
    let d = design(&free)?;
    println!("{}", d.report("design_figures"));
    println!(
        "{}",
        design_slices(&free, &[0.05, 0.2], &[40.0, 60.0], 5)?.report()
    );
    println!(
        "{}",
        hull_family(&free, &HullFamilyOptions::default())?.report(&d)
    );
    let (gm_m, phi_v_deg) = (0.5, 50.0);
    let imo = DesignOptions {
        map: DesignMapOptions {
            grid: 9,
            phi_v_deg,
            ..DesignMapOptions::default()
        },
        constraint: Constraint::ImoAreas { gm_m, phi_v_deg },
        ..DesignOptions::default()
    };
    println!("{}", design(&imo)?.report("design_figures (b)"));
    println!("{}", design_slices(&imo, &[], &[45.0, 60.0], 5)?.report());
    eprintln!("{:.1} s", t.elapsed().as_secs_f64());
    Ok(())
}
