//! The requests of safe basins and their integrity sweeps, as data:
//! [`BasinSpec`] (the grid of initial conditions, cycles, integrator,
//! capsize bounds; `capsize basin`, `roll.basin`), [`IntegritySpec`] (GIM
//! and LIM against F at the model's Ω; `capsize integrity`,
//! `roll.integrity_curve`) and [`IntegrityMapSpec`] (over (Ω, F);
//! `capsize integrity-map`, `roll.integrity_map`), and the [`SweepPlan`]
//! both sweeps run (and their resumable store is keyed by).

use crate::error::{CapsizeError, Result};
use crate::ranges::parse_range;
use capsize_roll::Model;
use capsize_roll::basin::{Basin, BasinOptions, DEFAULT_GRID, Monitor, Window, compute_basin};
use capsize_roll::integrate::Tolerances;
use capsize_roll::integrity::{
    IntegrityPoint, Reference, SweepConfig, integrity_sweep, measure, unforced_reference,
};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// The x window of a basin by default (x = φ/φ_v): beyond the escape
/// equation's hilltop x = 1 on the capsizing side.
pub const DEFAULT_X_RANGE: [f64; 2] = [-1.0, 1.2];
/// The ẋ window of a basin by default.
pub const DEFAULT_V_RANGE: [f64; 2] = [-1.0, 1.0];
/// Cells along each axis of an integrity map's basins by default (a map
/// computes one basin per (Ω, F), so a coarser grid than a basin's
/// [`DEFAULT_GRID`]).
pub const DEFAULT_MAP_GRID: usize = 101;

fn bad(name: &'static str, reason: String) -> CapsizeError {
    CapsizeError::InvalidParameter { name, reason }
}

/// A list of numbers, as text `start:stop:step` or `a,b,c`
/// ([`parse_range`]) or as the numbers themselves.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum NumberList {
    /// `start:stop:step` (inclusive) or `a,b,c`.
    Text(String),
    /// The values.
    Values(Vec<f64>),
}

impl NumberList {
    /// The values (the text parsed; every value finite).
    pub fn values(&self) -> Result<Vec<f64>> {
        match self {
            Self::Text(s) => parse_range(s),
            Self::Values(v) => {
                if let Some(x) = v.iter().find(|x| !x.is_finite()) {
                    return Err(bad("list of numbers", format!("not finite: {x}")));
                }
                Ok(v.clone())
            }
        }
    }
}

impl FromStr for NumberList {
    type Err = CapsizeError;
    /// The text, checked by parsing it.
    fn from_str(s: &str) -> Result<Self> {
        parse_range(s)?;
        Ok(Self::Text(s.to_string()))
    }
}

impl fmt::Display for NumberList {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Text(s) => f.write_str(s),
            Self::Values(v) => {
                let s: Vec<String> = v.iter().map(f64::to_string).collect();
                f.write_str(&s.join(","))
            }
        }
    }
}

/// A safe basin, with every default: the grid of cell centres over
/// `x_range` × `v_range` (nx × nv cells), each followed for `cycles`
/// forcing cycles from the phase ψ0 with `steps_per_cycle` fixed RK4 steps
/// (or adaptively with `rtol`), capsized when x leaves the bounds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BasinSpec {
    /// The x window `[min, max]` (finite, min < max).
    pub x_range: [f64; 2],
    /// The ẋ window `[min, max]`.
    pub v_range: [f64; 2],
    /// Cells along x.
    pub nx: usize,
    /// Cells along ẋ.
    pub nv: usize,
    /// Forcing cycles N each cell is followed for (1..=100000).
    pub cycles: u32,
    /// Fixed RK4 steps per forcing cycle, h = T/n (4..=100000).
    pub steps_per_cycle: usize,
    /// The starting phase ψ0 (deg); `None` for the model's.
    pub psi0_deg: Option<f64>,
    /// The adaptive Dormand–Prince integrator with this relative tolerance
    /// instead of the fixed step (much slower).
    pub rtol: Option<f64>,
    /// Its absolute tolerance (read with `rtol`).
    pub atol: f64,
    /// The capsize bounds `[x_cap−, x_cap+]`; `None` for 1.5× the
    /// saddles' distance from the equilibrium.
    pub x_cap: Option<[f64; 2]>,
    /// Transient cycles before the main attractor's Poincaré point is
    /// taken.
    pub attractor_cycles: u32,
    /// Also compute the unforced basin on the same grid, for GIM and the
    /// normalised LIM.
    pub reference: bool,
}

impl Default for BasinSpec {
    fn default() -> Self {
        Self::with_grid(DEFAULT_GRID)
    }
}

/// A finished basin: the model it was computed for (at ψ0), the options,
/// the basin, its unforced reference (if asked for) and its measures.
#[derive(Debug, Clone)]
pub struct BasinRun {
    /// The model, with the spec's ψ0.
    pub model: Model,
    /// The options the basin was computed with.
    pub options: BasinOptions,
    /// The basin.
    pub basin: Basin,
    /// The unforced basin's measures.
    pub reference: Option<Reference>,
    /// GIM, LIM and the rest ([`measured`]).
    pub point: IntegrityPoint,
}

/// The measures of `basin` at (Ω, F) against `reference`; without one, GIM
/// and the normalised LIM are NaN (unknown) and the rest is the basin's.
pub fn measured(
    basin: &Basin,
    reference: Option<&Reference>,
    omega: f64,
    f: f64,
) -> IntegrityPoint {
    let none = Reference {
        omega,
        safe_area: f64::NAN,
        safe_fraction: f64::NAN,
        lim: f64::NAN,
    };
    measure(basin, reference.unwrap_or(&none), omega, f)
}

impl BasinSpec {
    /// The defaults on an n × n grid.
    pub fn with_grid(n: usize) -> Self {
        let o = BasinOptions::new(Window {
            x: (DEFAULT_X_RANGE[0], DEFAULT_X_RANGE[1]),
            v: (DEFAULT_V_RANGE[0], DEFAULT_V_RANGE[1]),
            nx: n,
            nv: n,
        });
        Self {
            x_range: DEFAULT_X_RANGE,
            v_range: DEFAULT_V_RANGE,
            nx: n,
            nv: n,
            cycles: o.cycles,
            steps_per_cycle: o.steps_per_cycle,
            psi0_deg: None,
            rtol: o.tolerance.map(|t| t.0),
            atol: Tolerances::default().atol,
            x_cap: o.bounds.map(|b| [b.0, b.1]),
            attractor_cycles: o.attractor_cycles,
            reference: true,
        }
    }

    /// The options of [`compute_basin`] (checked: the window and its area,
    /// cycles, steps and tolerances).
    pub fn options(&self) -> Result<BasinOptions> {
        let window = Window::new(
            (self.x_range[0], self.x_range[1]),
            (self.v_range[0], self.v_range[1]),
            self.nx,
            self.nv,
        )?;
        // The window's area (safe areas and GIM = A/A0 are measured in it)
        // must be finite too: finite ends as far apart as ±1e308 give
        // 0·∞ = NaN areas.
        let area = (self.x_range[1] - self.x_range[0]) * (self.v_range[1] - self.v_range[0]);
        if !area.is_finite() {
            return Err(bad(
                "basin window",
                format!(
                    "its area is not finite: x in [{}, {}], xdot in [{}, {}]",
                    self.x_range[0], self.x_range[1], self.v_range[0], self.v_range[1]
                ),
            ));
        }
        let mut o = BasinOptions::new(window);
        o.cycles = self.cycles;
        o.steps_per_cycle = self.steps_per_cycle;
        o.attractor_cycles = self.attractor_cycles;
        o.bounds = self.x_cap.map(|b| (b[0], b[1]));
        o.tolerance = self.rtol.map(|r| (r, self.atol));
        o.validate()?;
        if let Some([a, b]) = self.x_cap
            && !(a.is_finite() && b.is_finite() && a < b)
        {
            return Err(bad(
                "capsize bounds x_cap",
                format!("must be finite with x_cap- < x_cap+, got [{a}, {b}]"),
            ));
        }
        Ok(o)
    }

    /// `model` started at the spec's phase ψ0 (finite), or as it is.
    pub fn model(&self, model: &Model) -> Result<Model> {
        let mut m = model.clone();
        if let Some(p) = self.psi0_deg {
            if !p.is_finite() {
                return Err(bad("psi0_deg", format!("must be finite, got {p}")));
            }
            m.forcing.psi0 = p.to_radians();
        }
        Ok(m)
    }

    /// The basin of `model`, and with `reference` the unforced one on the
    /// same grid, both reported to `monitor` (2 × the cells with the
    /// reference).
    pub fn run(&self, model: &Model, monitor: Monitor<'_>) -> Result<BasinRun> {
        let model = self.model(model)?;
        let options = self.options()?;
        let basin = compute_basin(&model, &options, monitor)?;
        let reference = if self.reference {
            Some(unforced_reference(&model, &options, monitor)?.0)
        } else {
            None
        };
        let point = measured(
            &basin,
            reference.as_ref(),
            model.forcing.omega,
            model.forcing.f,
        );
        Ok(BasinRun {
            model,
            options,
            basin,
            reference,
            point,
        })
    }
}

/// What an integrity sweep runs: the model at ψ0, the basin options and
/// the Ω and F lists (F varies fastest); its [`SweepConfig`] keys the
/// resumable store.
#[derive(Debug, Clone)]
pub struct SweepPlan {
    /// A map (`integrity-map`) or a curve (`integrity`).
    pub map: bool,
    /// The model (its F and Ω are replaced per point).
    pub model: Model,
    /// Grid, cycles, integrator and bounds.
    pub options: BasinOptions,
    /// The Ω values.
    pub omegas: Vec<f64>,
    /// The F values.
    pub forcings: Vec<f64>,
}

impl SweepPlan {
    /// A checked plan of `model` on `grid` (its `reference` is not read: a
    /// sweep always has one per Ω): the lists not empty, F finite, Ω > 0.
    pub fn new(
        map: bool,
        model: &Model,
        grid: &BasinSpec,
        omegas: Vec<f64>,
        forcings: Vec<f64>,
    ) -> Result<Self> {
        let plan = Self {
            map,
            model: grid.model(model)?,
            options: grid.options()?,
            omegas,
            forcings,
        };
        plan.config().validate()?;
        Ok(plan)
    }

    /// The configuration the store is keyed by.
    pub fn config(&self) -> SweepConfig<'_> {
        SweepConfig {
            kind: SweepConfig::kind_of(self.map),
            model: &self.model,
            options: &self.options,
            omegas: &self.omegas,
            forcings: &self.forcings,
        }
    }

    /// Runs the points not `done(i_omega, i_f)`, handing each to
    /// `on_point` as it is computed ([`integrity_sweep`]).
    pub fn run(
        &self,
        monitor: Monitor<'_>,
        done: &dyn Fn(usize, usize) -> bool,
        on_point: &mut dyn FnMut(IntegrityPoint) -> capsize_roll::Result<()>,
    ) -> Result<()> {
        Ok(integrity_sweep(
            &self.model,
            &self.omegas,
            &self.forcings,
            &self.options,
            monitor,
            done,
            on_point,
        )?)
    }

    /// Runs every point, in (i_omega, i_f) order.
    pub fn points(&self, monitor: Monitor<'_>) -> Result<Vec<IntegrityPoint>> {
        let mut pts = Vec::with_capacity(self.omegas.len() * self.forcings.len());
        self.run(monitor, &|_, _| false, &mut |p| {
            pts.push(p);
            Ok(())
        })?;
        pts.sort_by_key(|p| (p.i_omega, p.i_f));
        Ok(pts)
    }
}

/// The integrity curve: GIM and LIM against F at the model's Ω (the Dover
/// cliff), with every default.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct IntegritySpec {
    /// The basins' grid and integrator.
    pub grid: BasinSpec,
    /// The forcing amplitudes F.
    pub forcings: NumberList,
}

impl Default for IntegritySpec {
    fn default() -> Self {
        Self {
            grid: BasinSpec::default(),
            forcings: NumberList::Text("0:0.1:0.0025".into()),
        }
    }
}

impl IntegritySpec {
    /// The plan of `model`'s curve at its Ω.
    pub fn plan(&self, model: &Model) -> Result<SweepPlan> {
        SweepPlan::new(
            false,
            model,
            &self.grid,
            vec![model.forcing.omega],
            self.forcings.values()?,
        )
    }
}

/// The integrity map: GIM over (Ω, F), with every default (a coarser grid
/// than a basin's, [`DEFAULT_MAP_GRID`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct IntegrityMapSpec {
    /// The basins' grid and integrator.
    pub grid: BasinSpec,
    /// The frequency ratios Ω.
    pub omegas: NumberList,
    /// The forcing amplitudes F.
    pub forcings: NumberList,
}

impl Default for IntegrityMapSpec {
    fn default() -> Self {
        Self {
            grid: BasinSpec::with_grid(DEFAULT_MAP_GRID),
            omegas: NumberList::Text("0.6:1.2:0.05".into()),
            forcings: NumberList::Text("0:0.12:0.01".into()),
        }
    }
}

impl IntegrityMapSpec {
    /// The plan of `model`'s map.
    pub fn plan(&self, model: &Model) -> Result<SweepPlan> {
        SweepPlan::new(
            true,
            model,
            &self.grid,
            self.omegas.values()?,
            self.forcings.values()?,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spec::ModelSpec;

    fn small() -> BasinSpec {
        BasinSpec {
            nx: 6,
            nv: 5,
            cycles: 2,
            steps_per_cycle: 16,
            attractor_cycles: 4,
            ..BasinSpec::default()
        }
    }

    #[test]
    fn the_defaults_are_the_librarys() {
        let d = BasinSpec::default();
        let o = d.options().unwrap();
        let lib = BasinOptions::new(o.window);
        assert_eq!(o, lib);
        assert_eq!((d.nx, d.nv), (DEFAULT_GRID, DEFAULT_GRID));
        assert_eq!(IntegrityMapSpec::default().grid.nx, DEFAULT_MAP_GRID);
        // The default lists parse: 41 F values 0, 0.0025, …, 0.1.
        let f = IntegritySpec::default().forcings.values().unwrap();
        assert_eq!(f.len(), 41);
        assert_eq!((f[0], f[40]), (0.0, 0.1));
        let m = IntegrityMapSpec::default();
        assert_eq!(m.omegas.values().unwrap().len(), 13);
        assert_eq!(m.forcings.values().unwrap().len(), 13);
    }

    #[test]
    fn number_lists_print_as_they_parse() {
        let t: NumberList = "0:0.1:0.0025".parse().unwrap();
        assert_eq!(t.to_string(), "0:0.1:0.0025");
        let v = NumberList::Values(vec![0.1, -2.5, 3.0]);
        let back: NumberList = v.to_string().parse().unwrap();
        assert_eq!(back.values().unwrap(), v.values().unwrap());
        assert!("1:0:1".parse::<NumberList>().is_err());
        assert!(NumberList::Values(vec![f64::NAN]).values().is_err());
        // Both spellings read from JSON.
        let j: NumberList = serde_json::from_str("[0.5, 1]").unwrap();
        assert_eq!(j.values().unwrap(), [0.5, 1.0]);
        let j: NumberList = serde_json::from_str("\"0.5,1\"").unwrap();
        assert_eq!(j.values().unwrap(), [0.5, 1.0]);
    }

    #[test]
    fn bad_values_are_typed_errors() {
        let m = ModelSpec::default().build().unwrap();
        let with = |f: &dyn Fn(&mut BasinSpec)| {
            let mut s = small();
            f(&mut s);
            s
        };
        for s in [
            with(&|s| s.x_range = [1.0, -1.0]),
            with(&|s| s.v_range = [f64::NAN, 1.0]),
            with(&|s| s.nx = 0),
            with(&|s| s.cycles = 0),
            with(&|s| s.steps_per_cycle = 2),
            with(&|s| s.rtol = Some(0.0)),
            with(&|s| s.x_cap = Some([1.0, -1.0])),
            with(&|s| s.x_cap = Some([f64::NEG_INFINITY, 1.0])),
            with(&|s| s.psi0_deg = Some(f64::NAN)),
        ] {
            assert!(
                matches!(
                    s.run(&m, Monitor::none()),
                    Err(CapsizeError::InvalidParameter { .. } | CapsizeError::Roll(_))
                ),
                "{s:?}"
            );
        }
        let empty = IntegrityMapSpec {
            grid: small(),
            omegas: NumberList::Values(vec![]),
            ..IntegrityMapSpec::default()
        };
        assert!(empty.plan(&m).is_err());
        let negative = IntegrityMapSpec {
            grid: small(),
            omegas: NumberList::Values(vec![-0.8]),
            ..IntegrityMapSpec::default()
        };
        assert!(negative.plan(&m).is_err());
    }

    #[test]
    fn a_curve_is_a_map_of_one_omega_and_f0_is_the_reference() {
        // The curve at the model's Ω and the map over [Ω] are one sweep;
        // at F = 0 the basin is its own reference, so GIM = 1 exactly, and
        // a basin at F run alone measures what the sweep does.
        let m = ModelSpec::default().build().unwrap();
        let f = vec![0.0, 0.06];
        let curve = IntegritySpec {
            grid: small(),
            forcings: NumberList::Values(f.clone()),
        }
        .plan(&m)
        .unwrap()
        .points(Monitor::none())
        .unwrap();
        let map = IntegrityMapSpec {
            grid: small(),
            omegas: NumberList::Values(vec![m.forcing.omega]),
            forcings: NumberList::Values(f),
        }
        .plan(&m)
        .unwrap()
        .points(Monitor::none())
        .unwrap();
        assert_eq!(curve, map);
        assert_eq!(curve[0].gim, 1.0);
        let alone = small().run(&m, Monitor::none()).unwrap();
        assert_eq!(alone.point.gim, curve[1].gim);
        assert_eq!(alone.point.safe_fraction, curve[1].safe_fraction);
        // Without the reference, GIM is unknown (NaN), the rest measured.
        let bare = BasinSpec {
            reference: false,
            ..small()
        }
        .run(&m, Monitor::none())
        .unwrap();
        assert!(bare.reference.is_none() && bare.point.gim.is_nan());
        assert_eq!(bare.point.safe_fraction, alone.point.safe_fraction);
    }
}
