//! Scalar numerics shared by the crate: root finding by the Illinois
//! variant of regula falsi and by bisection, 1-D minimisation by golden
//! section (alone or after a scan) and by Brent's method, and range checks of parameter intervals.
//!
//! Each is written once here; the solvers (continuation, events, wells,
//! separatrices, wedges, Melnikov curves) call them.

use crate::error::{Result, RollError, finite, positive};

/// The outcome of [`illinois`].
#[derive(Debug, Clone, PartialEq)]
pub struct IllinoisRoot<T> {
    /// The last point evaluated on the far (b) side of the root, or an exact
    /// zero of g; `b` itself if no point was evaluated there.
    pub root: f64,
    /// The payload returned by g at `root` (`at_b` if none was evaluated).
    pub payload: T,
    /// The final near end (a, g(a)) of the bracket (g halved by the
    /// Illinois rule as it was last used). At an exact zero both ends are
    /// (root, 0).
    pub near: (f64, f64),
    /// The final far end (b, g(b)).
    pub far: (f64, f64),
}

impl<T> IllinoisRoot<T> {
    /// (root, payload).
    pub fn into_root(self) -> (f64, T) {
        (self.root, self.payload)
    }

    /// The end of the final bracket where |g| is smaller.
    pub fn best_end(&self) -> f64 {
        if self.near.1.abs() < self.far.1.abs() {
            self.near.0
        } else {
            self.far.0
        }
    }
}

/// The root of a scalar function g on [a, b] with g(a), g(b) of opposite
/// signs, by the Illinois variant of regula falsi.
///
/// Each step puts s = b − g_b·(b − a)/(g_b − g_a) (the midpoint when s is
/// not strictly inside the bracket) and keeps the sub-bracket with the sign
/// change; when the same end is replaced twice running, g at the other end
/// is halved, which gives superlinear convergence without regula falsi's
/// stagnation. It stops when |b − a| ≤ `tol`, after `max_iter` evaluations,
/// at an exact zero, or when `g` returns `None` (the evaluation failed; the
/// search stops with what it has). `g` returns the value and a payload.
pub fn illinois<T>(
    mut g: impl FnMut(f64) -> Result<Option<(f64, T)>>,
    (mut a, mut ga): (f64, f64),
    (mut b, mut gb): (f64, f64),
    at_b: T,
    tol: f64,
    max_iter: usize,
) -> Result<IllinoisRoot<T>> {
    let mut best = (b, at_b);
    let mut side = 0i8;
    for _ in 0..max_iter {
        if (b - a).abs() <= tol {
            break;
        }
        let mut s = b - gb * (b - a) / (gb - ga);
        if !s.is_finite() || s <= a.min(b) || s >= a.max(b) {
            s = 0.5 * (a + b);
        }
        let Some((gs, payload)) = g(s)? else {
            break;
        };
        if gs == 0.0 {
            return Ok(IllinoisRoot {
                root: s,
                payload,
                near: (s, 0.0),
                far: (s, 0.0),
            });
        }
        if gs.signum() == gb.signum() {
            (b, gb) = (s, gs);
            best = (s, payload);
            if side == 1 {
                ga *= 0.5;
            }
            side = 1;
        } else {
            (a, ga) = (s, gs);
            if side == -1 {
                gb *= 0.5;
            }
            side = -1;
        }
    }
    Ok(IllinoisRoot {
        root: best.0,
        payload: best.1,
        near: (a, ga),
        far: (b, gb),
    })
}

/// Bisection of [a, b] on a predicate: `inside(a)` is taken to hold and
/// `inside(b)` not; each step moves the end on the midpoint's side, until
/// the midpoint equals an end (the bracket is two adjacent floats) or after
/// `max_iter` halvings. Returns the final (a, b), a still the inside end.
pub fn bisect(
    mut inside: impl FnMut(f64) -> bool,
    mut a: f64,
    mut b: f64,
    max_iter: usize,
) -> (f64, f64) {
    for _ in 0..max_iter {
        let m = 0.5 * (a + b);
        if m == a || m == b {
            break;
        }
        if inside(m) {
            a = m;
        } else {
            b = m;
        }
    }
    (a, b)
}

/// The midpoint of the [`bisect`] bracket of a sign change of g on [a, b]
/// (to adjacent floats): the side of a is where g has the sign of g(a).
pub fn bisect_root(g: impl Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    let pos = g(a) > 0.0;
    let (a, b) = bisect(|m| (g(m) > 0.0) == pos, a, b, 200);
    0.5 * (a + b)
}

/// Golden-section search for a minimum of f on [lo, hi]: at most `iters`
/// reductions, stopping once the bracket is narrower than `tol`. Returns the
/// better of the two interior points and its value.
pub fn golden_section(
    f: &impl Fn(f64) -> Result<f64>,
    mut lo: f64,
    mut hi: f64,
    iters: usize,
    tol: f64,
) -> Result<(f64, f64)> {
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut c, mut d) = (hi - g * (hi - lo), lo + g * (hi - lo));
    let (mut fc, mut fd) = (f(c)?, f(d)?);
    for _ in 0..iters {
        if hi - lo < tol {
            break;
        }
        if fc < fd {
            hi = d;
            d = c;
            fd = fc;
            c = hi - g * (hi - lo);
            fc = f(c)?;
        } else {
            lo = c;
            c = d;
            fc = fd;
            d = lo + g * (hi - lo);
            fd = f(d)?;
        }
    }
    Ok(if fc < fd { (c, fc) } else { (d, fd) })
}

/// Brent's minimisation of f on [a, b] (Brent 1973, ch. 5, "localmin"):
/// parabolic interpolation through the three best points, a golden-section
/// step whenever the parabola's step leaves the bracket or fails to halve
/// the step before last. It converges superlinearly on a smooth minimum
/// where golden section gains a factor 0.618 per evaluation. It stops when
/// the bracket around the best point x is within 2·tol₁ of it, tol₁ =
/// √ε·|x| + `tol` (a minimum's abscissa is not resolved more finely than
/// √ε: the function is flat there to round-off), or after `iters`
/// evaluations. `f` may fail; the first failure is returned. The best point
/// and its value.
pub fn brent_minimise<E>(
    mut f: impl FnMut(f64) -> std::result::Result<f64, E>,
    mut a: f64,
    mut b: f64,
    iters: usize,
    tol: f64,
) -> std::result::Result<(f64, f64), E> {
    // The golden section's smaller fraction, (3 − √5)/2.
    let c = 0.5 * (3.0 - 5f64.sqrt());
    let eps = f64::EPSILON.sqrt();
    let mut x = a + c * (b - a);
    let (mut w, mut v) = (x, x);
    let mut fx = f(x)?;
    let (mut fw, mut fv) = (fx, fx);
    // d: the last step; e: the step before it.
    let (mut d, mut e) = (0.0f64, 0.0f64);
    for _ in 1..iters.max(1) {
        let m = 0.5 * (a + b);
        let tol1 = eps * x.abs() + tol;
        let tol2 = 2.0 * tol1;
        if (x - m).abs() <= tol2 - 0.5 * (b - a) {
            break;
        }
        let mut golden = true;
        if e.abs() > tol1 {
            // The parabola through (v, fv), (w, fw), (x, fx): its vertex at
            // x + p/q.
            let r = (x - w) * (fx - fv);
            let q0 = (x - v) * (fx - fw);
            let mut p = (x - v) * q0 - (x - w) * r;
            let mut q = 2.0 * (q0 - r);
            if q > 0.0 {
                p = -p;
            } else {
                q = -q;
            }
            let e_old = e;
            if p.abs() < (0.5 * q * e_old).abs() && p > q * (a - x) && p < q * (b - x) {
                e = d;
                d = p / q;
                let u = x + d;
                // Not closer than tol₂ to an end.
                if u - a < tol2 || b - u < tol2 {
                    d = if x < m { tol1 } else { -tol1 };
                }
                golden = false;
            }
        }
        if golden {
            e = if x < m { b - x } else { a - x };
            d = c * e;
        }
        // Never a step smaller than tol₁.
        let u = if d.abs() >= tol1 {
            x + d
        } else {
            x + tol1.copysign(d)
        };
        let fu = f(u)?;
        if fu <= fx {
            if u < x {
                b = x;
            } else {
                a = x;
            }
            (v, fv) = (w, fw);
            (w, fw) = (x, fx);
            (x, fx) = (u, fu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv) = (w, fw);
                (w, fw) = (u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    Ok((x, fx))
}

/// Minimum of `f` on [a, b]: a scan of `n` + 1 evenly spaced points, then
/// golden section (80 reductions, to 1e-12·(1 + |lo|)) in the bracket of
/// the scan's best point; the better of the two is returned.
pub fn minimise_scanned(
    f: impl Fn(f64) -> Result<f64>,
    a: f64,
    b: f64,
    n: usize,
) -> Result<(f64, f64)> {
    let n = n.max(2);
    let xs: Vec<f64> = (0..=n).map(|i| a + (b - a) * i as f64 / n as f64).collect();
    let mut best = (0, f64::INFINITY);
    for (i, &x) in xs.iter().enumerate() {
        let v = f(x)?;
        if v < best.1 {
            best = (i, v);
        }
    }
    let (lo, hi) = (xs[best.0.saturating_sub(1)], xs[(best.0 + 1).min(n)]);
    let (x, v) = golden_section(&f, lo, hi, 80, 1e-12 * (1.0 + lo.abs()))?;
    if v <= best.1 {
        Ok((x, v))
    } else {
        Ok((xs[best.0], best.1))
    }
}

/// Checks 0 < Ω1 < Ω2, both finite.
pub fn check_range(omega1: f64, omega2: f64) -> Result<()> {
    positive("Omega1", omega1)?;
    finite("Omega2", omega2)?;
    if omega2 <= omega1 {
        return Err(RollError::InvalidParameter {
            name: "Omega2",
            reason: format!("must exceed Omega1 = {omega1}, got {omega2}"),
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn illinois_finds_roots_superlinearly() {
        // cos x − x on [0, 1]: the Dottie number 0.7390851332151607.
        let mut calls = 0;
        let r = illinois(
            |x| {
                calls += 1;
                Ok(Some((x.cos() - x, x)))
            },
            (0.0, 1.0),
            (1.0, 1f64.cos() - 1.0),
            1.0,
            1e-14,
            60,
        )
        .unwrap();
        assert!((r.root - 0.739_085_133_215_160_7).abs() < 1e-14);
        assert_eq!(r.payload, r.root);
        assert!((r.best_end() - 0.739_085_133_215_160_7).abs() < 1e-14);
        // Plain bisection would need ~47 steps for 1e-14.
        assert!(calls < 15, "{calls} evaluations");
        // A failed evaluation stops the search with the far end.
        let r = illinois(
            |_| Ok(None::<(f64, ())>),
            (0.0, -1.0),
            (2.0, 1.0),
            (),
            1e-12,
            60,
        )
        .unwrap();
        assert_eq!(r.root, 2.0);
    }

    #[test]
    fn bisection_reaches_adjacent_floats() {
        let x = bisect_root(|x| x * x - 2.0, 0.0, 2.0);
        assert!((x - std::f64::consts::SQRT_2).abs() <= 2.0 * f64::EPSILON);
        let (a, b) = bisect(|x| x < 0.3, 0.0, 1.0, 200);
        assert!(a < 0.3 && b >= 0.3 && b - a <= 0.3 * f64::EPSILON);
    }

    #[test]
    fn golden_section_and_scan_find_minima() {
        let f = |x: f64| Ok((x - 0.3).powi(2));
        let (x, v) = golden_section(&f, 0.0, 1.0, 100, 1e-10).unwrap();
        assert!((x - 0.3).abs() < 1e-9 && v < 1e-18, "{x} {v}");
        // Two minima: the scan picks the global one.
        let g = |x: f64| Ok((3.0 * x).cos() + 0.1 * x);
        let (x, _) = minimise_scanned(g, 0.0, 7.0, 200).unwrap();
        let exact = (std::f64::consts::PI - (0.1f64 / 3.0).asin()) / 3.0;
        assert!((x - exact).abs() < 1e-6, "{x} vs {exact}");
        assert!(check_range(0.5, 0.4).is_err());
        assert!(check_range(0.0, 1.0).is_err());
        assert!(check_range(0.5, f64::NAN).is_err());
        assert!(check_range(0.5, 0.6).is_ok());
    }

    #[test]
    fn brent_finds_minima_in_fewer_evaluations_than_golden_section() {
        // A smooth, asymmetric minimum: f = −x·e^(−x²) has its minimum at
        // x = 1/√2, f'' = 4·e^(−1/2)/√2 > 0.
        let exact = std::f64::consts::FRAC_1_SQRT_2;
        let mut calls = 0;
        let (x, v) = brent_minimise(
            |x: f64| {
                calls += 1;
                Ok::<_, ()>(-x * (-x * x).exp())
            },
            0.1,
            2.0,
            200,
            1e-12,
        )
        .unwrap();
        // √ε·|x| is the resolution of a minimum's abscissa.
        assert!((x - exact).abs() < 3e-8, "{x} vs {exact}");
        assert!((v + exact * (-0.5f64).exp()).abs() < 1e-15, "{v}");
        let golden_calls = std::cell::Cell::new(0);
        let gf = |x: f64| {
            golden_calls.set(golden_calls.get() + 1);
            Ok(-x * (-x * x).exp())
        };
        let (xg, _) = golden_section(&gf, 0.1, 2.0, 200, 3e-8).unwrap();
        assert!((xg - exact).abs() < 3e-8);
        let golden_calls = golden_calls.get();
        assert!(
            calls * 2 < golden_calls,
            "Brent {calls}, golden {golden_calls}"
        );
        // A kink (no parabola fits): the golden steps still converge.
        let (x, _) =
            brent_minimise(|x: f64| Ok::<_, ()>((x - 0.3).abs()), 0.0, 1.0, 200, 1e-12).unwrap();
        assert!((x - 0.3).abs() < 1e-8, "{x}");
        // A minimum at the end of the bracket: the search ends beside it.
        let (x, _) = brent_minimise(|x: f64| Ok::<_, ()>(x), 0.0, 1.0, 200, 1e-12).unwrap();
        assert!(x < 1e-7, "{x}");
        // A failure is returned as it is.
        let r = brent_minimise(
            |x: f64| if x > 0.5 { Err("dry") } else { Ok(-x) },
            0.0,
            1.0,
            200,
            1e-12,
        );
        assert_eq!(r, Err("dry"));
    }
}
