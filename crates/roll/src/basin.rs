//! The safe basin: which initial conditions (x0, ẋ0), started at the forcing
//! phase ψ0, survive N forcing cycles without capsize.
//!
//! - The grid ([`Window`]) holds nx × nv cells; each is represented by its
//!   centre. The classification is row-major from the lowest ẋ:
//!   `classes[j * nx + i]` for x index i and ẋ index j.
//! - Capsize ([`Well`]) is declared when x leaves (x_cap−, x_cap+), with
//!   x_cap± = x_s± + ½(x_s± − x_e) by default: half as far again beyond the
//!   saddles (hilltops of the potential) x_s± as they lie from the
//!   equilibrium x_e. On a side without a saddle (the escape equation for
//!   x < 0) the bound is ±1e6, a guard against non-finite states only.
//! - The grid is cut into tiles of [`TILE`] cells, integrated in parallel by
//!   rayon with the batched kernel of [`crate::batch`]. Each cell's result is
//!   independent of the tiling and of the thread count.
//! - LIM ([`Basin::lim`]) is the radius of the largest disk centred on the
//!   Poincaré point of the main attractor that holds no capsized cell
//!   centre and stays inside the window (the basin outside it is unknown).

use crate::batch::adaptive::{ADAPTIVE_LANES, AdaptiveBatch};
use crate::batch::{BatchIntegrator, Class, LANES, TrajectoryEnd};
use crate::error::{Result, RollError, finite};
use crate::integrate::{Stepper, StepperOptions, Tolerances};
use crate::model::{Model, Restoring};
use crate::numerics::bisect_root;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::sync::atomic::{AtomicBool, Ordering};

/// The distance in the (x, ẋ) plane within which a cell's end state counts
/// as on the main attractor.
pub const ATTRACTOR_TOL: f64 = 0.02;

/// The default cells along each axis of a basin grid (nx, nv), in every
/// front end.
pub const DEFAULT_GRID: usize = 201;

/// The Poincaré points of the main attractor's orbit a cell may match (so
/// that a period-k orbit, k <= 8, is recognised at any of its points).
pub const ORBIT_POINTS: usize = 8;

/// Cells per parallel work item.
pub const TILE: usize = 1024;

/// The bound used on a side of the well that has no saddle.
pub const NO_SADDLE_BOUND: f64 = 1e6;

/// A rectangular window of initial conditions cut into nx × nv cells.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Window {
    /// The x range (x_min, x_max).
    pub x: (f64, f64),
    /// The ẋ range (ẋ_min, ẋ_max).
    pub v: (f64, f64),
    /// Cells along x.
    pub nx: usize,
    /// Cells along ẋ.
    pub nv: usize,
}

impl Window {
    /// A checked window: finite increasing ranges, 1..=20000 cells per side,
    /// at most 25e6 cells in all.
    pub fn new(x: (f64, f64), v: (f64, f64), nx: usize, nv: usize) -> Result<Self> {
        for (name, r) in [("x range", x), ("xdot range", v)] {
            finite(name, r.0)?;
            finite(name, r.1)?;
            if r.1 <= r.0 {
                return Err(RollError::InvalidParameter {
                    name,
                    reason: format!("need min < max, got {} .. {}", r.0, r.1),
                });
            }
        }
        for (name, n) in [("nx", nx), ("nv", nv)] {
            if n == 0 || n > 20_000 {
                return Err(RollError::InvalidParameter {
                    name,
                    reason: format!("must be in 1..=20000, got {n}"),
                });
            }
        }
        if nx * nv > 25_000_000 {
            return Err(RollError::InvalidParameter {
                name: "nx*nv",
                reason: format!("at most 25e6 cells (5000 x 5000), got {nx} x {nv}"),
            });
        }
        Ok(Self { x, v, nx, nv })
    }

    /// The cell widths (Δx, Δẋ).
    pub fn cell_size(&self) -> (f64, f64) {
        (
            (self.x.1 - self.x.0) / self.nx as f64,
            (self.v.1 - self.v.0) / self.nv as f64,
        )
    }

    /// The area Δx·Δẋ of one cell.
    pub fn cell_area(&self) -> f64 {
        let (dx, dv) = self.cell_size();
        dx * dv
    }

    /// The number of cells.
    pub fn len(&self) -> usize {
        self.nx * self.nv
    }

    /// Whether the window has no cells (never, for a checked window).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The centre (x, ẋ) of cell (i, j), computed from the window's middle so
    /// that a window symmetric about 0 has exactly mirrored centres.
    #[inline]
    pub fn centre(&self, i: usize, j: usize) -> [f64; 2] {
        let (dx, dv) = self.cell_size();
        let cx = 0.5 * (self.x.0 + self.x.1);
        let cv = 0.5 * (self.v.0 + self.v.1);
        [
            cx + (i as f64 + 0.5 - 0.5 * self.nx as f64) * dx,
            cv + (j as f64 + 0.5 - 0.5 * self.nv as f64) * dv,
        ]
    }

    /// The centre of the cell with row-major index `k`.
    #[inline]
    pub fn centre_of(&self, k: usize) -> [f64; 2] {
        self.centre(k % self.nx, k / self.nx)
    }
}

/// The potential well of a model: its equilibrium and saddles.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Well {
    /// The stable equilibrium x_e (R(x_e) = B, R'(x_e) > 0) nearest 0.
    pub x_e: f64,
    /// The saddle (hilltop) on the negative side, if any within 20 of x_e.
    pub x_s_neg: Option<f64>,
    /// The saddle on the positive side, if any within 20 of x_e.
    pub x_s_pos: Option<f64>,
}

impl Well {
    /// Finds the well of `model`: x_e by bisection near 0, then the first
    /// sign changes of R(x) − B on either side.
    pub fn of(model: &Model) -> Result<Self> {
        let g = |x: f64| model.restoring.eval(x) - model.bias;
        let x_e = find_equilibrium(&g)?;
        let scan = |dir: f64| -> Option<f64> {
            let step = 0.005;
            let mut a = x_e;
            // Leave the equilibrium's own root first.
            let mut ga = g(a + dir * step);
            a += dir * step;
            for _ in 0..4000 {
                let b = a + dir * step;
                let gb = g(b);
                // Going outward, R − B changes from restoring (sign −dir·...)
                // to overturning: dir·g goes from > 0 to <= 0.
                if dir * ga > 0.0 && dir * gb <= 0.0 {
                    return Some(bisect_root(g, a, b));
                }
                a = b;
                ga = gb;
            }
            None
        };
        Ok(Self {
            x_e,
            x_s_neg: scan(-1.0),
            x_s_pos: scan(1.0),
        })
    }

    /// The default capsize bounds x_cap± = x_s± + ½(x_s± − x_e), or ±1e6 on
    /// a side without a saddle.
    pub fn capsize_bounds(&self) -> (f64, f64) {
        let lo = self
            .x_s_neg
            .map_or(-NO_SADDLE_BOUND, |s| s + 0.5 * (s - self.x_e));
        let hi = self
            .x_s_pos
            .map_or(NO_SADDLE_BOUND, |s| s + 0.5 * (s - self.x_e));
        (lo, hi)
    }

    /// The potential including the bias, V_B(x) = V(x) − B·x.
    pub fn potential(model: &Model, x: f64) -> f64 {
        model.restoring.potential(x) - model.bias * x
    }

    /// The energy of the lowest saddle, E_s = min V_B(x_s±): above it an
    /// unforced trajectory may leave the well.
    pub fn escape_energy(&self, model: &Model) -> f64 {
        [self.x_s_neg, self.x_s_pos]
            .into_iter()
            .flatten()
            .map(|s| Self::potential(model, s))
            .fold(f64::INFINITY, f64::min)
    }

    /// Whether (x, ẋ) lies in the energy region of the well: between the
    /// saddles and with ẋ²/2 + V_B(x) < E_s.
    pub fn in_energy_region(&self, model: &Model, y: [f64; 2]) -> bool {
        let lo = self.x_s_neg.unwrap_or(f64::NEG_INFINITY);
        let hi = self.x_s_pos.unwrap_or(f64::INFINITY);
        y[0] > lo
            && y[0] < hi
            && 0.5 * y[1] * y[1] + Self::potential(model, y[0]) < self.escape_energy(model)
    }
}

/// x_e: a root of g = R − B with g' > 0, searched outward from 0.
fn find_equilibrium(g: &dyn Fn(f64) -> f64) -> Result<f64> {
    if g(0.0) == 0.0 {
        return Ok(0.0);
    }
    let step = 0.001;
    for k in 0..5000 {
        for dir in [1.0, -1.0] {
            let a = dir * k as f64 * step;
            let b = dir * (k + 1) as f64 * step;
            let (lo, hi) = if a < b { (a, b) } else { (b, a) };
            if g(lo) < 0.0 && g(hi) >= 0.0 {
                return Ok(bisect_root(g, lo, hi));
            }
        }
    }
    Err(RollError::NoConvergence {
        method: "equilibrium search",
        reason: "no stable equilibrium R(x) = B within |x| < 5 (bias too large?)".into(),
    })
}

/// Settings of a basin computation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BasinOptions {
    /// The grid of initial conditions.
    pub window: Window,
    /// The forcing cycles N each point is integrated for.
    pub cycles: u32,
    /// The fixed RK4 steps per forcing cycle n (h = T/n); see
    /// [`crate::batch`]. 64 agrees with the adaptive reference except at
    /// boundary cells (tested).
    pub steps_per_cycle: usize,
    /// Capsize bounds (x_cap−, x_cap+); `None` takes [`Well::capsize_bounds`].
    pub bounds: Option<(f64, f64)>,
    /// Cycles of transient before the main attractor's Poincaré point is
    /// taken (from the equilibrium at phase ψ0).
    pub attractor_cycles: u32,
    /// `Some((rtol, atol))` integrates every cell with the adaptive
    /// Dormand–Prince 5(4) of [`crate::integrate`] instead (the reference
    /// the fixed step is checked against), in the adaptive lanes of
    /// [`crate::batch::adaptive`], each cell bitwise
    /// [`adaptive_outcome`]; `None` uses the batched fixed-step kernel.
    pub tolerance: Option<(f64, f64)>,
}

impl BasinOptions {
    /// Default options on `window`: 16 cycles, 64 steps per cycle, default
    /// bounds, 200 attractor cycles.
    pub fn new(window: Window) -> Self {
        Self {
            window,
            cycles: 16,
            steps_per_cycle: 64,
            bounds: None,
            attractor_cycles: 200,
            tolerance: None,
        }
    }

    /// Checks the grid, cycles, steps and tolerances.
    pub fn validate(&self) -> Result<()> {
        Window::new(self.window.x, self.window.v, self.window.nx, self.window.nv)?;
        if self.cycles == 0 || self.cycles > 100_000 {
            return Err(RollError::InvalidParameter {
                name: "cycles",
                reason: format!("must be in 1..=100000, got {}", self.cycles),
            });
        }
        if !(4..=100_000).contains(&self.steps_per_cycle) {
            return Err(RollError::InvalidParameter {
                name: "steps per cycle",
                reason: format!("must be in 4..=100000, got {}", self.steps_per_cycle),
            });
        }
        if let Some((rtol, atol)) = self.tolerance {
            Tolerances::new(rtol, atol)?;
        }
        Ok(())
    }
}

/// One trajectory by the adaptive integrator, tested against the bounds after
/// every accepted step. A step failure (the solution blowing up past the
/// bound within a step) counts as capsize.
pub fn adaptive_outcome(
    model: &Model,
    y0: [f64; 2],
    cycles: u32,
    bounds: (f64, f64),
    tol: &Tolerances,
) -> Result<TrajectoryEnd> {
    let out = |y: [f64; 2]| !(y[0] < bounds.1 && y[0] > bounds.0);
    let side = |x: f64| {
        if x <= bounds.0 {
            Class::CapsizedNegative
        } else {
            Class::CapsizedPositive
        }
    };
    if out(y0) {
        return Ok(TrajectoryEnd {
            class: side(y0[0]),
            cycle: 1,
            end: y0,
        });
    }
    let opts = StepperOptions {
        max_steps: 1_000_000,
        ..StepperOptions::default()
    };
    let mut st = Stepper::new(model, 0.0, y0, *tol, opts)?;
    let period = model.forcing.period();
    for c in 0..cycles {
        let t1 = f64::from(c + 1) * period;
        loop {
            let last = st.y();
            match st.step_toward(t1) {
                Ok(reached) => {
                    let y = st.y();
                    if out(y) {
                        return Ok(TrajectoryEnd {
                            class: side(y[0]),
                            cycle: c + 1,
                            end: y,
                        });
                    }
                    if reached {
                        break;
                    }
                }
                Err(RollError::StepSizeUnderflow { .. } | RollError::NonFinite { .. }) => {
                    return Ok(TrajectoryEnd {
                        class: side(last[0]),
                        cycle: c + 1,
                        end: last,
                    });
                }
                Err(e) => return Err(e),
            }
        }
    }
    Ok(TrajectoryEnd {
        class: Class::Safe,
        cycle: 0,
        end: st.y(),
    })
}

/// Cancellation and progress hooks of a long computation.
#[derive(Clone, Copy)]
pub struct Monitor<'a> {
    /// Set to true (e.g. by a Ctrl-C handler) to stop: the computation
    /// returns [`RollError::Interrupted`] after the tiles in flight.
    pub cancel: &'a AtomicBool,
    /// Called with the number of grid cells just finished (from any thread).
    pub progress: &'a (dyn Fn(u64) + Sync),
}

static NEVER: AtomicBool = AtomicBool::new(false);

fn no_progress(_: u64) {}

impl Monitor<'static> {
    /// No cancellation, no progress reports.
    pub fn none() -> Self {
        Self {
            cancel: &NEVER,
            progress: &no_progress,
        }
    }
}

impl Monitor<'_> {
    /// Whether cancellation was requested.
    pub fn cancelled(&self) -> bool {
        self.cancel.load(Ordering::Relaxed)
    }

    /// Errors with [`RollError::Interrupted`] when cancelled.
    pub fn check(&self) -> Result<()> {
        if self.cancelled() {
            Err(RollError::Interrupted)
        } else {
            Ok(())
        }
    }
}

/// A computed safe basin.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Basin {
    /// The grid.
    pub window: Window,
    /// The cycles N integrated.
    pub cycles: u32,
    /// The forcing phase ψ0 (rad) at which the points start.
    pub psi0: f64,
    /// The capsize bounds used (x_cap−, x_cap+).
    pub bounds: (f64, f64),
    /// [`Class`] code per cell (0 safe, 1 capsized to x > 0, 2 to x < 0),
    /// row-major from the lowest ẋ.
    pub classes: Vec<u8>,
    /// The cycle (1-based) of capsize per cell, 0 when safe.
    pub capsize_cycle: Vec<u32>,
    /// The Poincaré point of the main attractor at phase ψ0, or `None` when
    /// the trajectory from the equilibrium capsizes.
    pub attractor: Option<[f64; 2]>,
    /// Per cell: 1 when the cell is safe and its state after the N cycles
    /// lies within [`ATTRACTOR_TOL`] of one of the main attractor's next
    /// [`ORBIT_POINTS`] Poincaré points (it settles to the main attractor),
    /// 0 otherwise (capsized, another attractor, or not settled yet).
    pub on_main_attractor: Vec<u8>,
}

/// One cell of a basin: a row of `capsize basin --grid-csv`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BasinCell {
    /// x at the cell's centre.
    pub x: f64,
    /// ẋ at the cell's centre.
    pub xdot: f64,
    /// The [`Class`] code (0 safe, 1 capsized to x > 0, 2 to x < 0).
    pub class: u8,
    /// The cycle (1-based) of capsize, 0 when safe.
    pub capsize_cycle: u32,
}

impl Basin {
    /// The grid as cells, row-major from the lowest ẋ.
    pub fn cells(&self) -> Vec<BasinCell> {
        self.classes
            .iter()
            .zip(&self.capsize_cycle)
            .enumerate()
            .map(|(k, (&class, &capsize_cycle))| {
                let c = self.window.centre_of(k);
                BasinCell {
                    x: c[0],
                    xdot: c[1],
                    class,
                    capsize_cycle,
                }
            })
            .collect()
    }

    /// The number of safe cells.
    pub fn safe_cells(&self) -> usize {
        self.classes
            .iter()
            .filter(|&&c| c == Class::Safe as u8)
            .count()
    }

    /// The fraction of the window's cells that are safe.
    pub fn safe_fraction(&self) -> f64 {
        self.safe_cells() as f64 / self.classes.len() as f64
    }

    /// The safe area (cells × cell area) in the (x, ẋ) plane.
    pub fn safe_area(&self) -> f64 {
        self.safe_cells() as f64 * self.window.cell_area()
    }

    /// The radius of the largest disk centred on `p` holding no capsized
    /// cell centre and lying inside the window; 0 if `p` is outside it.
    pub fn safe_radius_around(&self, p: [f64; 2]) -> f64 {
        let w = &self.window;
        if !(p[0] > w.x.0 && p[0] < w.x.1 && p[1] > w.v.0 && p[1] < w.v.1) {
            return 0.0;
        }
        let edge = (p[0] - w.x.0)
            .min(w.x.1 - p[0])
            .min(p[1] - w.v.0)
            .min(w.v.1 - p[1]);
        let mut r2 = edge * edge;
        for (k, &c) in self.classes.iter().enumerate() {
            if c != Class::Safe as u8 {
                let q = w.centre_of(k);
                let d2 = (q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2);
                r2 = r2.min(d2);
            }
        }
        r2.sqrt()
    }

    /// LIM: [`Basin::safe_radius_around`] the main attractor's Poincaré
    /// point (0 when there is no attractor).
    pub fn lim(&self) -> f64 {
        self.attractor.map_or(0.0, |p| self.safe_radius_around(p))
    }

    /// The fraction of the window's cells that settle to the main attractor.
    pub fn main_attractor_fraction(&self) -> f64 {
        self.on_main_attractor
            .iter()
            .map(|&b| usize::from(b))
            .sum::<usize>() as f64
            / self.classes.len() as f64
    }

    /// The cell counts (safe, capsized to x > 0, capsized to x < 0).
    pub fn counts(&self) -> [usize; 3] {
        let mut n = [0; 3];
        for &c in &self.classes {
            n[c as usize] += 1;
        }
        n
    }
}

/// The bounds an options set resolves to for `model`.
pub fn resolve_bounds(model: &Model, opts: &BasinOptions) -> Result<((f64, f64), Well)> {
    let well = Well::of(model)?;
    Ok((opts.bounds.unwrap_or_else(|| well.capsize_bounds()), well))
}

/// The Poincaré point (phase ψ0) after `opts.attractor_cycles` cycles from the
/// equilibrium (x_e, 0), or `None` if that trajectory capsizes.
pub fn main_attractor(model: &Model, opts: &BasinOptions) -> Result<Option<[f64; 2]>> {
    main_attractor_in(model, None, opts)
}

/// The batched integrator of `model`, with the restoring of each
/// half-step phase `stages` in place of the model's if given.
fn integrator<'m>(
    model: &'m Model,
    stages: Option<&[Restoring]>,
    steps_per_cycle: usize,
    bounds: (f64, f64),
    rest: [f64; 2],
) -> Result<BatchIntegrator<'m>> {
    let b = BatchIntegrator::new(model, steps_per_cycle, bounds, rest)?;
    match stages {
        Some(st) => b.with_stages(st.to_vec()),
        None => Ok(b),
    }
}

fn main_attractor_in(
    model: &Model,
    stages: Option<&[Restoring]>,
    opts: &BasinOptions,
) -> Result<Option<[f64; 2]>> {
    opts.validate()?;
    let (bounds, well) = resolve_bounds(model, opts)?;
    let rest = [well.x_e, 0.0];
    let b = integrator(model, stages, opts.steps_per_cycle, bounds, rest)?;
    let mut out = None;
    b.run::<1>(1, opts.attractor_cycles, |_| rest, |_, o| out = Some(o));
    Ok(out.filter(|o| o.class == Class::Safe).map(|o| o.end))
}

/// The main attractor's first [`ORBIT_POINTS`] Poincaré points after
/// `opts.attractor_cycles` cycles of transient (empty if it capsizes).
pub fn main_attractor_orbit(model: &Model, opts: &BasinOptions) -> Result<Vec<[f64; 2]>> {
    main_attractor_orbit_in(model, None, opts)
}

fn main_attractor_orbit_in(
    model: &Model,
    stages: Option<&[Restoring]>,
    opts: &BasinOptions,
) -> Result<Vec<[f64; 2]>> {
    let Some(mut y) = main_attractor_in(model, stages, opts)? else {
        return Ok(vec![]);
    };
    let (bounds, well) = resolve_bounds(model, opts)?;
    let b = integrator(model, stages, opts.steps_per_cycle, bounds, [well.x_e, 0.0])?;
    let mut orbit = vec![y];
    while orbit.len() < ORBIT_POINTS {
        let mut next = None;
        b.run::<1>(1, 1, |_| y, |_, o| next = Some(o));
        match next {
            Some(o) if o.class == Class::Safe => {
                y = o.end;
                orbit.push(y);
            }
            _ => break,
        }
    }
    Ok(orbit)
}

/// Computes the safe basin of `model` (its forcing phase ψ0 is the start
/// phase) on `opts.window`, in parallel over tiles.
pub fn compute_basin(model: &Model, opts: &BasinOptions, monitor: Monitor<'_>) -> Result<Basin> {
    compute_basin_in(model, None, opts, monitor).map(|(b, _)| b)
}

/// [`compute_basin`] with a time-varying restoring: `stages[j]` is the
/// restoring at the half-step phase j of a cycle (see
/// [`BatchIntegrator::with_stages`]); the well and the capsize bounds are
/// the model's own restoring's. The fixed-step kernel only. With each
/// cell's end state (x, ẋ).
pub(crate) fn compute_basin_in(
    model: &Model,
    stages: Option<&[Restoring]>,
    opts: &BasinOptions,
    monitor: Monitor<'_>,
) -> Result<(Basin, Vec<[f64; 2]>)> {
    opts.validate()?;
    if stages.is_some() && opts.tolerance.is_some() {
        return Err(RollError::InvalidParameter {
            name: "tolerance",
            reason: "a time-varying restoring runs on the fixed-step kernel only".into(),
        });
    }
    let (bounds, well) = resolve_bounds(model, opts)?;
    let rest = [well.x_e, 0.0];
    let integ = integrator(model, stages, opts.steps_per_cycle, bounds, rest)?;
    let w = opts.window;
    let n = w.len();
    let mut classes = vec![0u8; n];
    let mut capsize_cycle = vec![0u32; n];
    let mut ends = vec![[0.0f64; 2]; n];
    classes
        .par_chunks_mut(TILE)
        .zip(capsize_cycle.par_chunks_mut(TILE))
        .zip(ends.par_chunks_mut(TILE))
        .enumerate()
        // One tile per task: capsized lanes retire early, so tiles differ in
        // cost and rayon's default halving leaves a core idle (71% vs 95%
        // parallel efficiency on 2 cores).
        .with_max_len(1)
        .try_for_each(|(t, ((cls, cyc), end))| {
            monitor.check()?;
            let base = t * TILE;
            if let Some((rtol, atol)) = opts.tolerance {
                let tol = Tolerances::new(rtol, atol)?;
                let lanes = AdaptiveBatch::new(model, bounds, tol)?;
                // The error of the tile's first failing cell, whatever the
                // completion order.
                let mut failed: Option<(usize, RollError)> = None;
                lanes.run::<ADAPTIVE_LANES>(
                    cls.len(),
                    opts.cycles,
                    |k| w.centre_of(base + k),
                    |k, r| match r {
                        Ok(o) => {
                            cls[k] = o.class as u8;
                            cyc[k] = o.cycle;
                            end[k] = o.end;
                        }
                        Err(e) => {
                            if failed.as_ref().is_none_or(|(j, _)| k < *j) {
                                failed = Some((k, e));
                            }
                        }
                    },
                );
                if let Some((_, e)) = failed {
                    return Err(e);
                }
                (monitor.progress)(cls.len() as u64);
                return Ok(());
            }
            integ.run::<LANES>(
                cls.len(),
                opts.cycles,
                |k| w.centre_of(base + k),
                |k, o| {
                    cls[k] = o.class as u8;
                    cyc[k] = o.cycle;
                    end[k] = o.end;
                },
            );
            (monitor.progress)(cls.len() as u64);
            Ok::<(), RollError>(())
        })?;
    let orbit = main_attractor_orbit_in(model, stages, opts)?;
    let on_main_attractor = classes
        .iter()
        .zip(&ends)
        .map(|(&c, e)| {
            let near = orbit.iter().any(|p| {
                (e[0] - p[0]).powi(2) + (e[1] - p[1]).powi(2) < ATTRACTOR_TOL * ATTRACTOR_TOL
            });
            u8::from(c == Class::Safe as u8 && near)
        })
        .collect();
    let attractor = orbit.first().copied();
    let basin = Basin {
        window: w,
        cycles: opts.cycles,
        psi0: model.forcing.psi0,
        bounds,
        classes,
        capsize_cycle,
        attractor,
        on_main_attractor,
    };
    Ok((basin, ends))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_are_the_window_centres_row_major_from_the_lowest_xdot() {
        let window = Window::new((-1.0, 1.0), (0.0, 3.0), 2, 3).unwrap();
        let b = Basin {
            window,
            cycles: 1,
            psi0: 0.0,
            bounds: (-1.0, 1.0),
            classes: vec![0, 1, 2, 0, 0, 1],
            capsize_cycle: vec![0, 4, 5, 0, 0, 6],
            attractor: None,
            on_main_attractor: vec![0; 6],
        };
        let cells = b.cells();
        assert_eq!(cells.len(), 6);
        // Centres: x at ±0.5, ẋ at 0.5, 1.5, 2.5.
        let at: Vec<(f64, f64)> = cells.iter().map(|c| (c.x, c.xdot)).collect();
        assert_eq!(
            at,
            [
                (-0.5, 0.5),
                (0.5, 0.5),
                (-0.5, 1.5),
                (0.5, 1.5),
                (-0.5, 2.5),
                (0.5, 2.5)
            ]
        );
        assert_eq!((cells[2].class, cells[2].capsize_cycle), (2, 5));
    }

    #[test]
    fn wells_of_the_standard_models() {
        let w = Well::of(&Model::escape(0.05, 0.0, 1.0).unwrap()).unwrap();
        assert_eq!(w.x_e, 0.0);
        assert!(w.x_s_neg.is_none());
        assert!((w.x_s_pos.unwrap() - 1.0).abs() < 1e-12);
        assert_eq!(w.capsize_bounds().0, -NO_SADDLE_BOUND);
        assert!((w.capsize_bounds().1 - 1.5).abs() < 1e-12);
        let c = Well::of(&Model::symmetric_cubic(0.05, 0.0, 1.0).unwrap()).unwrap();
        assert!(
            (c.x_s_neg.unwrap() + 1.0).abs() < 1e-12 && (c.x_s_pos.unwrap() - 1.0).abs() < 1e-12
        );
        // Escape energy of x − x²: V(1) = 1/2 − 1/3 = 1/6.
        let m = Model::escape(0.0, 0.0, 1.0).unwrap();
        assert!((w.escape_energy(&m) - 1.0 / 6.0).abs() < 1e-12);
        // With a bias B = 0.1 the cubic's equilibrium solves x − x³ = 0.1.
        let mut b = Model::symmetric_cubic(0.05, 0.0, 1.0).unwrap();
        b.bias = 0.1;
        let wb = Well::of(&b).unwrap();
        assert!((wb.x_e - wb.x_e.powi(3) - 0.1).abs() < 1e-12 && wb.x_e > 0.0 && wb.x_e < 0.2);
        assert!(wb.x_s_pos.unwrap() < 1.0 && wb.x_s_neg.unwrap() < -1.0);
    }

    #[test]
    fn window_centres_are_mirrored_and_inputs_checked() {
        let w = Window::new((-1.3, 1.3), (-0.7, 0.7), 37, 12).unwrap();
        for i in 0..37 {
            for j in 0..12 {
                let a = w.centre(i, j);
                let b = w.centre(36 - i, 11 - j);
                assert_eq!(a[0], -b[0]);
                assert_eq!(a[1], -b[1]);
            }
        }
        assert!(Window::new((1.0, -1.0), (-1.0, 1.0), 10, 10).is_err());
        assert!(Window::new((0.0, f64::NAN), (-1.0, 1.0), 10, 10).is_err());
        assert!(Window::new((0.0, 1.0), (-1.0, 1.0), 0, 10).is_err());
        let mut o = BasinOptions::new(w);
        o.cycles = 0;
        assert!(
            compute_basin(&Model::escape(0.05, 0.0, 1.0).unwrap(), &o, Monitor::none()).is_err()
        );
    }
}
