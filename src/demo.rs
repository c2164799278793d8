//! The built-in demo, from a hull to a capsize diagram: the hydrostatics
//! and GZ curve of a Wigley hull, its roll model, the Melnikov curve, the
//! steady-state wedge by three methods and a safe basin.

use crate::diagram::{CapsizeDiagram, DiagramOptions, capsize_diagram};
use crate::error::Result;
use crate::restoring::ShipRestoring;
use crate::ship::{Ship, ShipLoading};
use capsize_hydro::math::Vec3;
use capsize_hydro::{Axis, Equilibrium, GzCurve, Hydrostatics, Loading, RHO_SEA, Waterplane};
use capsize_roll::basin::{Basin, BasinOptions, Monitor, Window, compute_basin};
use capsize_roll::melnikov::{Melnikov, MelnikovMinimum, MelnikovPoint};
use capsize_roll::{Damping, Forcing, Model, Restoring};

/// The demo hull: freeboard 1.75 m.
pub const HULL_SPEC: &str = "wigley:L=100,B=10,T=6.25,D=8,nx=120,nz_below=24,nz_above=8";
/// KG (m): GM ≈ 0.38 m, GZ_max ≈ 0.18 m near 30°, vanishing near 62°.
pub const KG_M: f64 = 4.9;
/// The design draught (m).
pub const DESIGN_DRAFT_M: f64 = 6.25;
/// The damping ratio of the roll model.
pub const ZETA: f64 = 0.05;
/// Ω of the Melnikov threshold and the basin.
pub const OMEGA: f64 = 0.9;

/// The demo's capsize diagram: methods, forcing range and Ω points.
pub fn diagram_options() -> DiagramOptions {
    DiagramOptions {
        points: 41,
        f_max: 0.4,
        ..DiagramOptions::default()
    }
}

/// Everything the demo computes.
#[derive(Debug, Clone)]
pub struct Demo {
    /// Hydrostatics over drafts 0.5–8 m, level keel.
    pub hydrostatics: Vec<Hydrostatics>,
    /// Hydrostatics at the design draught.
    pub design: Hydrostatics,
    /// The loading: the design displacement at KG.
    pub loading: Loading,
    /// Its equilibrium.
    pub equilibrium: Equilibrium,
    /// GZ at level keel, 0–180°.
    pub gz: GzCurve,
    /// The restoring curve of the roll model (trim held).
    pub restoring: ShipRestoring,
    /// The roll model (ζ, F = 0, Ω).
    pub model: Model,
    /// The Melnikov curve over Ω ∈ [0.4, 1.6].
    pub melnikov: Vec<MelnikovPoint>,
    /// Criterion 1 over the same range.
    pub criterion1: MelnikovMinimum,
    /// F_M at [`OMEGA`].
    pub f_m: f64,
    /// The capsize diagram.
    pub diagram: CapsizeDiagram,
    /// The basin at F = 1.25·F_M, Ω (201², 16 cycles).
    pub basin: Basin,
    /// The model of the basin.
    pub basin_model: Model,
    /// GIM: the basin's safe area over the unforced one's.
    pub gim: f64,
}

/// Runs the demo.
pub fn run() -> Result<Demo> {
    let hull = capsize_hydro::Hull::from_spec_or_path(HULL_SPEC)?;
    let rho = RHO_SEA;
    let g = Vec3::new(0.0, 0.0, KG_M);
    let level = |t: f64| -> Result<Hydrostatics> {
        Ok(hull.hydrostatics(
            &Waterplane::from_draft_heel_trim(t, 0.0, 0.0)?,
            rho,
            Some(g),
        )?)
    };
    let hydrostatics = (1..=16)
        .map(|i| level(0.5 * i as f64))
        .collect::<Result<Vec<_>>>()?;
    let design = level(DESIGN_DRAFT_M)?;
    let loading = Loading::from_volume(design.volume_m3, g)?;
    let equilibrium = hull.equilibrium(&loading, rho)?;
    let heels: Vec<f64> = (0..=180).map(f64::from).collect();
    let gz = hull.gz_fixed_trim(&loading, &heels, 0.0)?;
    let ship = Ship::new(
        hull,
        HULL_SPEC,
        rho,
        ShipLoading {
            mass_t: None,
            volume_m3: Some(loading.volume),
            kg_m: KG_M,
            lcg_m: 0.0,
            tcg_m: 0.0,
        },
    )?;
    let restoring = ship.restoring(Axis::Fixed)?;
    let model = Model::new(
        Restoring::Tabulated(restoring.curve.clone()),
        Damping::linear_ratio(ZETA),
        0.0,
        Forcing {
            f: 0.0,
            omega: OMEGA,
            psi0: 0.0,
        },
    )?;
    let phi_v = restoring.curve.phi_v;
    let mel = Melnikov::new(&model)?;
    let omegas: Vec<f64> = (0..=100).map(|i| 0.4 + 0.012 * i as f64).collect();
    let melnikov = mel.curve(&omegas, phi_v)?;
    let criterion1 = mel.criterion1(0.4, 1.6, phi_v)?;
    let diagram = capsize_diagram(&model, &diagram_options())?;
    let f_m = mel.threshold(OMEGA)?;
    let basin_model = model.with_forcing_amplitude(1.25 * f_m);
    let mut opts = BasinOptions::new(Window::new((-1.2, 1.2), (-1.0, 1.0), 201, 201)?);
    opts.cycles = 16;
    let basin = compute_basin(&basin_model, &opts, Monitor::none())?;
    let unforced = compute_basin(&model, &opts, Monitor::none())?;
    let gim = basin.safe_area() / unforced.safe_area();
    Ok(Demo {
        hydrostatics,
        design,
        loading,
        equilibrium,
        gz,
        restoring,
        model,
        melnikov,
        criterion1,
        f_m,
        diagram,
        basin,
        basin_model,
        gim,
    })
}
