//! Events located on the dense output: capsize, zero crossings, thresholds.
//!
//! An event is a zero of a scalar function g(y) of the state. After every
//! accepted step g is evaluated at the step's start, middle (dense output)
//! and end; on a sign change in the requested direction the root is
//! bracketed and found on the dense output by the Illinois (modified regula
//! falsi) method, then polished by Newton steps on *genuine* Runge–Kutta
//! sub-steps from the step's start (dg/dτ = ∇g·f), so the event time is as
//! accurate as the integration itself rather than its interpolant.
//!
//! Capsize is the event "x leaves (x_min, x_max)". By default the bounds are
//! the hilltops (saddles) of the potential next to the upright equilibrium,
//! see [`hilltops`]: |x| = 1 for the cubic and the seventh-order family
//! (the angle of vanishing stability), x = 1 for the escape equation (escape
//! over the hilltop; no bound for x < 0, where the potential rises forever).

use crate::error::{Result, RollError, finite};
use crate::model::Model;

/// The direction of a crossing that counts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Direction {
    /// g goes from negative to positive (the component rises through the value).
    Rising,
    /// g goes from positive to negative.
    Falling,
    /// Either way.
    Either,
}

/// What an event watches.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum EventKind {
    /// Component 0 (x) leaves the open interval (x_min, x_max); either bound
    /// may be infinite. Fires when x reaches a bound from inside.
    Capsize {
        /// Lower bound of the safe interval.
        x_min: f64,
        /// Upper bound of the safe interval.
        x_max: f64,
    },
    /// State component `component` crosses `value` (a zero crossing when
    /// `value` is 0; a user threshold otherwise).
    Crossing {
        /// Index into the state (0 = x, 1 = ẋ for the roll model).
        component: usize,
        /// The threshold.
        value: f64,
        /// Which crossings count.
        direction: Direction,
    },
}

/// An event: what to watch and whether to stop there.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Event {
    /// The event function.
    pub kind: EventKind,
    /// Stop the integration at the first occurrence.
    pub terminal: bool,
}

impl Event {
    /// Terminal capsize when x leaves (x_min, x_max).
    pub fn capsize(x_min: f64, x_max: f64) -> Result<Self> {
        if x_min.is_nan() || x_max.is_nan() || x_min >= x_max {
            return Err(RollError::InvalidParameter {
                name: "capsize bounds",
                reason: format!("need x_min < x_max, got ({x_min}, {x_max})"),
            });
        }
        Ok(Self {
            kind: EventKind::Capsize { x_min, x_max },
            terminal: true,
        })
    }

    /// Terminal capsize at the model's default bounds ([`hilltops`]).
    pub fn default_capsize(model: &Model) -> Result<Self> {
        let (lo, hi) = hilltops(model);
        Self::capsize(lo.unwrap_or(f64::NEG_INFINITY), hi.unwrap_or(f64::INFINITY))
    }

    /// A non-terminal crossing of `value` by state component `component`.
    pub fn crossing(component: usize, value: f64, direction: Direction) -> Result<Self> {
        finite("event threshold", value)?;
        Ok(Self {
            kind: EventKind::Crossing {
                component,
                value,
                direction,
            },
            terminal: false,
        })
    }

    /// The same event, terminal or not.
    pub fn with_terminal(mut self, terminal: bool) -> Self {
        self.terminal = terminal;
        self
    }

    /// Checks the event against a state of dimension `n`.
    pub fn validate(&self, n: usize) -> Result<()> {
        match self.kind {
            EventKind::Capsize { x_min, x_max } => {
                Self::capsize(x_min, x_max)?;
                if n == 0 {
                    return Err(RollError::InvalidParameter {
                        name: "event component",
                        reason: "empty state".into(),
                    });
                }
            }
            EventKind::Crossing {
                component, value, ..
            } => {
                finite("event threshold", value)?;
                if component >= n {
                    return Err(RollError::InvalidParameter {
                        name: "event component",
                        reason: format!("must be < {n}, got {component}"),
                    });
                }
            }
        }
        Ok(())
    }

    /// The event function g(y) (positive inside the safe interval for
    /// capsize; y[c] − value for a crossing).
    #[inline]
    pub fn g<const N: usize>(&self, y: &[f64; N]) -> f64 {
        match self.kind {
            EventKind::Capsize { x_min, x_max } => (x_max - y[0]).min(y[0] - x_min),
            EventKind::Crossing {
                component, value, ..
            } => y[component] - value,
        }
    }

    /// dg/dτ = ∇g·f for the state y with derivative f.
    #[inline]
    fn dg<const N: usize>(&self, y: &[f64; N], f: &[f64; N]) -> f64 {
        match self.kind {
            EventKind::Capsize { x_min, x_max } => {
                if x_max - y[0] < y[0] - x_min {
                    -f[0]
                } else {
                    f[0]
                }
            }
            EventKind::Crossing { component, .. } => f[component],
        }
    }

    /// Whether a change of g from `g0` to `g1` is a counted crossing.
    #[inline]
    pub fn triggers(&self, g0: f64, g1: f64) -> bool {
        let dir = match self.kind {
            EventKind::Capsize { .. } => Direction::Falling,
            EventKind::Crossing { direction, .. } => direction,
        };
        let rising = g0 < 0.0 && g1 >= 0.0;
        let falling = g0 > 0.0 && g1 <= 0.0;
        match dir {
            Direction::Rising => rising,
            Direction::Falling => falling,
            Direction::Either => rising || falling,
        }
    }
}

/// The hilltops (saddles of the potential) next to the upright equilibrium
/// x_e, R(x_e) = B: the nearest x > x_e and x < x_e where R(x) − B changes
/// sign back (searched out to 20 on each side). `None` on a side without one.
pub fn hilltops(model: &Model) -> (Option<f64>, Option<f64>) {
    let b = model.bias;
    let r = |x: f64| model.restoring.eval(x) - b;
    // The equilibrium by Newton from 0 (R'(0) = 1 for a proper model).
    let mut xe = 0.0f64;
    for _ in 0..50 {
        let d = model.restoring.derivative(xe);
        if d.abs() < 1e-12 {
            break;
        }
        let step = r(xe) / d;
        xe -= step;
        if !xe.is_finite() {
            xe = 0.0;
            break;
        }
        if step.abs() < 1e-15 {
            break;
        }
    }
    let search = |dir: f64| -> Option<f64> {
        let dx = 1e-3;
        let mut prev = xe + dir * dx;
        let inside = |x: f64| dir * r(x) > 0.0;
        if !inside(prev) {
            return None;
        }
        let mut k = 2;
        while (k as f64) * dx <= 20.0 {
            let x = xe + dir * dx * k as f64;
            if !inside(x) {
                // Bisect between prev (inside) and x (outside).
                let (a, c) = crate::numerics::bisect(inside, prev, x, 200);
                return Some(if r(c) == 0.0 { c } else { 0.5 * (a + c) });
            }
            prev = x;
            k += 1;
        }
        None
    };
    (search(-1.0), search(1.0))
}

/// One located event.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct EventRecord<const N: usize> {
    /// Index of the event in the list given to the solver.
    pub index: usize,
    /// The time of the event.
    pub t: f64,
    /// The state at the event.
    #[serde(with = "serde_arrays")]
    pub y: [f64; N],
}

mod serde_arrays {
    use serde::Serializer;
    use serde::ser::SerializeSeq;
    pub fn serialize<S: Serializer, const N: usize>(a: &[f64; N], s: S) -> Result<S::Ok, S::Error> {
        let mut seq = s.serialize_seq(Some(N))?;
        for v in a {
            seq.serialize_element(v)?;
        }
        seq.end()
    }
}

/// Locates the root of `ev` in the last step of the stepper, given g at its
/// ends is bracketing on [ta, tb] ⊂ [t_prev, t]. Returns (t*, y*).
pub(crate) fn locate<const N: usize, S: crate::integrate::System<N> + ?Sized>(
    st: &crate::integrate::Stepper<'_, N, S>,
    ev: &Event,
    (ta, ga): (f64, f64),
    (tb, gb): (f64, f64),
) -> (f64, [f64; N]) {
    // Illinois on the dense output, to a few ulps of τ; the end with the
    // smaller |g|.
    let tol = 4.0 * f64::EPSILON * ta.abs().max(tb.abs()).max(1.0);
    let mut t = match crate::numerics::illinois(
        |tm| Ok(Some((ev.g(&st.dense(tm)), ()))),
        (ta, ga),
        (tb, gb),
        (),
        tol,
        100,
    ) {
        Ok(r) => r.best_end(),
        Err(_) => tb,
    };
    // Newton polish on genuine sub-steps from the step's start.
    let (t0, t1) = (st.t_prev(), st.t());
    let (lo, hi) = (t0.min(t1), t0.max(t1));
    let sys = st.system();
    let mut y = st.restep_from_prev(t - t0);
    for _ in 0..3 {
        let f = sys.rhs(t, &y);
        let g = ev.g(&y);
        let d = ev.dg(&y, &f);
        if d == 0.0 || !d.is_finite() {
            break;
        }
        let tn = t - g / d;
        if !(lo..=hi).contains(&tn) {
            break;
        }
        let moved = (tn - t).abs();
        t = tn;
        y = st.restep_from_prev(t - t0);
        if moved <= 1e-15 * t.abs().max(1.0) {
            break;
        }
    }
    (t, y)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hilltops_of_the_named_families() {
        let e = Model::escape(0.05, 0.0, 1.0).unwrap();
        let (lo, hi) = hilltops(&e);
        assert!(lo.is_none());
        assert!((hi.unwrap() - 1.0).abs() < 1e-12);
        let s = Model::seventh_order(1.5, 1.0, 0.05, 0.0, 1.0).unwrap();
        let (lo, hi) = hilltops(&s);
        assert!((lo.unwrap() + 1.0).abs() < 1e-12 && (hi.unwrap() - 1.0).abs() < 1e-12);
        // With a bias B the saddles of x − x³ = B move: check R(x_s) = B.
        let mut c = Model::symmetric_cubic(0.05, 0.0, 1.0).unwrap();
        c.bias = 0.1;
        let (lo, hi) = hilltops(&c);
        for x in [lo.unwrap(), hi.unwrap()] {
            assert!((x - x * x * x - 0.1).abs() < 1e-12);
            assert!(1.0 - 3.0 * x * x < 0.0, "a saddle has R' < 0");
        }
    }

    #[test]
    fn bad_events_are_errors() {
        assert!(Event::capsize(1.0, -1.0).is_err());
        assert!(Event::crossing(0, f64::NAN, Direction::Either).is_err());
        assert!(
            Event::crossing(5, 0.0, Direction::Either)
                .unwrap()
                .validate(2)
                .is_err()
        );
    }
}
