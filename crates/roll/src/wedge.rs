//! The steady-state capsize wedge on the (Ω, F) plane: for each Ω the
//! periodic response is continued in F from rest (F = 0) until it first loses
//! stability — at the fold of the non-resonant branch (the left side of the
//! wedge, where the response jumps) or at the flip / symmetry-breaking
//! pitchfork (the right side). The lowest point (Ω0, F0) is where the two
//! meet; the same boundary in wave slope is Ak = F·φ_v/Ω².
//!
//! Three methods share this driver: one-harmonic balance (N = 1), N-harmonic
//! balance, and shooting with the variational equation.

use crate::continuation::{Branch, BranchEventKind, ContinuationOptions, Problem, continue_branch};
use crate::error::{Result, RollError, positive};
use crate::harmonic_balance::{HarmonicBalance, Instability};
use crate::integrate::Tolerances;
use crate::model::Model;
use crate::numerics::check_range;
use crate::ship::wave_slope;
use crate::shooting::Shooting;
use faer::Mat;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// How the periodic response is computed.
///
/// Serialised as its name, as displayed and parsed: `"hb"`, `"hb-7"`,
/// `"shooting"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(into = "String", try_from = "String")]
pub enum ResponseMethod {
    /// Harmonic balance with N harmonics (N = 1: the one-harmonic balance,
    /// with a bias term for an asymmetric system).
    HarmonicBalance(usize),
    /// Shooting (exact up to the integration tolerance).
    Shooting,
}

impl std::fmt::Display for ResponseMethod {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::HarmonicBalance(1) => write!(f, "hb"),
            Self::HarmonicBalance(n) => write!(f, "hb-{n}"),
            Self::Shooting => write!(f, "shooting"),
        }
    }
}

impl std::str::FromStr for ResponseMethod {
    type Err = RollError;
    fn from_str(s: &str) -> Result<Self> {
        let bad = || RollError::InvalidParameter {
            name: "method",
            reason: format!("expected hb, hb-N or shooting, got {s:?}"),
        };
        match s {
            "hb" => Ok(Self::HarmonicBalance(1)),
            "shooting" => Ok(Self::Shooting),
            _ => {
                let n: usize = s
                    .strip_prefix("hb-")
                    .ok_or_else(bad)?
                    .parse()
                    .map_err(|_| bad())?;
                if n == 0 || n > 40 {
                    return Err(bad());
                }
                Ok(Self::HarmonicBalance(n))
            }
        }
    }
}

impl From<ResponseMethod> for String {
    fn from(m: ResponseMethod) -> Self {
        m.to_string()
    }
}

impl TryFrom<String> for ResponseMethod {
    type Error = RollError;
    fn try_from(s: String) -> Result<Self> {
        s.parse()
    }
}

/// Harmonic balance as a continuation problem in F (fixed Ω) or Ω (fixed F).
pub struct HbProblem<'a> {
    /// The discretisation.
    pub hb: &'a HarmonicBalance,
    /// The fixed parameter's value.
    pub fixed: f64,
    /// Whether the continuation parameter is Ω (else F).
    pub in_omega: bool,
}

impl Problem for HbProblem<'_> {
    fn dim(&self) -> usize {
        self.hb.dim()
    }
    fn eval(&self, z: &[f64], p: f64, r: &mut [f64], jac: Option<&mut Mat<f64>>) -> Result<()> {
        let (omega, f) = if self.in_omega {
            (p, self.fixed)
        } else {
            (self.fixed, p)
        };
        if omega.is_nan() || omega <= 0.0 {
            return Err(RollError::InvalidParameter {
                name: "frequency Omega",
                reason: format!("must be > 0, got {omega}"),
            });
        }
        let n = self.hb.dim();
        let (f_col, omega_col) = if self.in_omega {
            (None, Some(n))
        } else {
            (Some(n), None)
        };
        self.hb.residual_cols(z, omega, f, r, jac, f_col, omega_col);
        Ok(())
    }
    fn test(&self, z: &[f64], p: f64) -> Result<f64> {
        let omega = if self.in_omega { p } else { self.fixed };
        Ok(self.hb.hill_determinant(z, omega))
    }
    fn amplitude(&self, z: &[f64], _p: f64) -> f64 {
        self.hb.amplitude(z)
    }
    fn amplitude_bound(&self, z: &[f64], _p: f64) -> f64 {
        self.hb.amplitude_bound(z)
    }
}

/// Options of a loci computation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WedgeOptions {
    /// The largest F followed.
    pub f_max: f64,
    /// The response counts as escaped beyond this max |x|.
    pub max_amplitude: f64,
    /// The largest continuation step.
    pub h_max: f64,
    /// Shooting tolerances (relative, absolute).
    pub rtol: f64,
    /// See `rtol`.
    pub atol: f64,
}

impl Default for WedgeOptions {
    fn default() -> Self {
        Self {
            f_max: 1.0,
            max_amplitude: 1.2,
            h_max: 0.02,
            rtol: 1e-9,
            atol: 1e-11,
        }
    }
}

/// The first loss of stability at one Ω.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WedgePoint {
    /// Ω.
    pub omega: f64,
    /// F_A, the first fold (the non-resonant branch's jump), if any.
    pub f_fold: Option<f64>,
    /// F_I, the first flip/pitchfork on the non-resonant branch (before the
    /// fold) or on the resonant branch (after the second fold), if any.
    pub f_instability: Option<f64>,
    /// The fold ending the resonant branch (the third fold from rest), if any
    /// before its instability.
    pub f_upper_fold: Option<f64>,
    /// The boundary F_w(Ω): F_I if it precedes the fold; else the end of the
    /// resonant branch reached by the jump at F_A (its flip/pitchfork, its
    /// own fold, or its escape), if above F_A, else F_A.
    pub f: Option<f64>,
    /// The response amplitude max |x| there.
    pub amplitude: Option<f64>,
}

/// The wedge of one method.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Wedge {
    /// The method.
    pub method: ResponseMethod,
    /// The right side's kind.
    pub instability: Instability,
    /// The boundary along the Ω grid.
    pub points: Vec<WedgePoint>,
}

/// The lowest point of a wedge.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LowestPoint {
    /// Ω0 (lowest in F).
    pub omega_f: f64,
    /// F0.
    pub f0: f64,
    /// Ω at the lowest point in Ak.
    pub omega_ak: f64,
    /// Ak0 = min Ak_w(Ω).
    pub ak0: f64,
}

fn problem_at(
    model: &Model,
    method: ResponseMethod,
    omega: f64,
    opts: &WedgeOptions,
) -> Result<Box<dyn ProblemStart>> {
    let m = model.with_omega(omega);
    Ok(match method {
        ResponseMethod::HarmonicBalance(n) => Box::new(HbStart {
            hb: HarmonicBalance::new(&m, n)?,
            omega,
        }),
        ResponseMethod::Shooting => Box::new(Shooting::new(
            &m,
            Tolerances {
                rtol: opts.rtol,
                atol: opts.atol,
            },
        )?),
    })
}

/// A problem with its rest state at F = 0.
trait ProblemStart: Sync + Send {
    fn run(&self, copts: &ContinuationOptions) -> Result<Branch>;
    fn amplitude_of(&self, z: &[f64], p: f64) -> f64;
}

struct HbStart {
    hb: HarmonicBalance,
    omega: f64,
}

impl ProblemStart for HbStart {
    fn run(&self, copts: &ContinuationOptions) -> Result<Branch> {
        let pb = HbProblem {
            hb: &self.hb,
            fixed: self.omega,
            in_omega: false,
        };
        let z0 = self.hb.rest()?;
        continue_branch(&pb, &z0, 0.0, 1.0, copts, &stop_rule)
    }
    fn amplitude_of(&self, z: &[f64], _p: f64) -> f64 {
        self.hb.amplitude(z)
    }
}

impl ProblemStart for Shooting {
    fn run(&self, copts: &ContinuationOptions) -> Result<Branch> {
        let hb = HarmonicBalance::new(&self.model, 1)?;
        let z0 = hb.rest()?;
        let (y, _) = self.solve([z0[0], 0.0], 0.0)?;
        continue_branch(self, &y, 0.0, 1.0, copts, &stop_rule)
    }
    fn amplitude_of(&self, z: &[f64], p: f64) -> f64 {
        self.amplitude(z, p)
    }
}

/// Ends the branch at the first instability on a stable-candidate segment
/// (an even number of folds passed: the non-resonant or the resonant
/// branch), or at the third fold.
fn stop_rule(events: &[crate::continuation::BranchEvent]) -> bool {
    let mut folds = 0;
    for e in events {
        match e.kind {
            BranchEventKind::Fold => folds += 1,
            BranchEventKind::Instability if folds % 2 == 0 => return true,
            BranchEventKind::Instability => {}
        }
    }
    folds >= 3
}

fn branch_from_rest(
    model: &Model,
    method: ResponseMethod,
    omega: f64,
    opts: &WedgeOptions,
) -> Result<(Box<dyn ProblemStart>, Branch)> {
    positive("frequency Omega", omega)?;
    positive("f_max", opts.f_max)?;
    positive("max_amplitude", opts.max_amplitude)?;
    positive("h_max", opts.h_max)?;
    let pb = problem_at(model, method, omega, opts)?;
    let copts = ContinuationOptions {
        h0: 1e-3,
        h_max: opts.h_max,
        // A branch that folds back through F = 0 has left the response
        // from rest: F < 0 is the same forcing half a period later.
        p_min: 0.0,
        p_max: opts.f_max,
        max_amplitude: opts.max_amplitude,
        ..ContinuationOptions::default()
    };
    let branch = pb.run(&copts)?;
    Ok((pb, branch))
}

/// The response at Ω continued from rest in F, up to the wedge's boundary
/// (its first instability on a stable-candidate segment, or its third
/// fold): the branch whose events [`wedge_point`] classifies.
pub fn response_branch(
    model: &Model,
    method: ResponseMethod,
    omega: f64,
    opts: &WedgeOptions,
) -> Result<Branch> {
    Ok(branch_from_rest(model, method, omega, opts)?.1)
}

/// The wedge's boundary at one Ω, continuing the response from rest in F:
/// the first fold F_A (the jump from the non-resonant branch), and the first
/// flip/pitchfork F_I on the non-resonant branch before the fold or on the
/// resonant branch after the second fold. Capsize (loss of every nearby
/// stable periodic response) happens at F_I if it precedes F_A on the
/// non-resonant branch, else at max(F_A, F_I): the jump at F_A lands on the
/// resonant branch, which is safe only until its own instability.
pub fn wedge_point(
    model: &Model,
    method: ResponseMethod,
    omega: f64,
    opts: &WedgeOptions,
) -> Result<WedgePoint> {
    let (pb, branch) = branch_from_rest(model, method, omega, opts)?;
    let mut wp = WedgePoint {
        omega,
        f_fold: None,
        f_instability: None,
        f_upper_fold: None,
        f: None,
        amplitude: None,
    };
    let mut folds = 0;
    let mut fold_a = None;
    let mut inst = None;
    let mut upper_end = None;
    for e in &branch.events {
        match e.kind {
            BranchEventKind::Fold => {
                folds += 1;
                if folds == 1 {
                    fold_a = Some(e);
                }
                if folds == 3 {
                    wp.f_upper_fold = Some(e.p);
                    upper_end = upper_end.or(Some(e));
                    break;
                }
            }
            BranchEventKind::Instability if folds % 2 == 0 => {
                inst = Some((e, folds));
                upper_end = upper_end.or(Some(e));
                break;
            }
            BranchEventKind::Instability => {}
        }
    }
    wp.f_fold = fold_a.map(|e| e.p);
    wp.f_instability = inst.map(|(e, _)| e.p);
    let last = branch.points.last();
    let escaped = last.is_some_and(|p| pb.amplitude_of(&p.z, p.p) > opts.max_amplitude);
    // (F, amplitude) of the boundary.
    let boundary: Option<(f64, f64)> = match (fold_a, inst) {
        (_, Some((i, 0))) => Some((i.p, i.amplitude)),
        (Some(a), _) => match upper_end {
            // The jump at A lands on the resonant branch, safe until its end.
            Some(u) if u.p > a.p => Some((u.p, u.amplitude)),
            Some(_) => Some((a.p, a.amplitude)),
            // No resonant branch reached: the jump at A escapes.
            None if folds < 2 => Some((a.p, a.amplitude)),
            None if escaped => last.map(|p| (p.p.max(a.p), opts.max_amplitude)),
            None => None,
        },
        (None, None) if escaped => last.map(|p| (p.p, opts.max_amplitude)),
        (None, _) => None,
    };
    if let Some((f, amp)) = boundary.filter(|b| b.0 <= opts.f_max) {
        wp.f = Some(f);
        wp.amplitude = Some(amp);
    }
    Ok(wp)
}

/// The wedge along `omegas` (in parallel; order kept). A failed continuation
/// at one Ω leaves that point empty rather than failing the whole locus.
pub fn wedge(
    model: &Model,
    method: ResponseMethod,
    omegas: &[f64],
    opts: &WedgeOptions,
) -> Result<Wedge> {
    for &w in omegas {
        positive("frequency Omega", w)?;
    }
    // Validate the options and method once, up front.
    let hb = HarmonicBalance::new(
        model,
        match method {
            ResponseMethod::HarmonicBalance(n) => n,
            ResponseMethod::Shooting => 1,
        },
    )?;
    let points = omegas
        .par_iter()
        .map(|&w| match wedge_point(model, method, w, opts) {
            Ok(p) => Ok(p),
            Err(RollError::InvalidParameter { name, reason }) => {
                Err(RollError::InvalidParameter { name, reason })
            }
            Err(_) => Ok(WedgePoint {
                omega: w,
                f_fold: None,
                f_instability: None,
                f_upper_fold: None,
                f: None,
                amplitude: None,
            }),
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(Wedge {
        method,
        instability: hb.instability(),
        points,
    })
}

impl Wedge {
    /// The lowest point in F and in Ak = F·φ_v/Ω² (φ_v in radians) over the
    /// grid, refined by golden-section search on the bracket around the
    /// grid minimum with `model` and `opts`.
    pub fn lowest_point(
        &self,
        model: &Model,
        phi_v: f64,
        opts: &WedgeOptions,
    ) -> Result<Option<LowestPoint>> {
        positive("phi_v", phi_v)?;
        let pts: Vec<(f64, f64)> = self
            .points
            .iter()
            .filter_map(|p| p.f.map(|f| (p.omega, f)))
            .collect();
        if pts.len() < 3 {
            return Ok(None);
        }
        let refine = |ak: bool| -> Result<(f64, f64)> {
            let key = |(w, f): (f64, f64)| if ak { wave_slope(f, w, phi_v) } else { f };
            let i = (0..pts.len())
                .min_by(|&a, &b| key(pts[a]).total_cmp(&key(pts[b])))
                .unwrap_or(0);
            if i == 0 || i + 1 == pts.len() {
                return Ok((pts[i].0, key(pts[i])));
            }
            let eval = |w: f64| -> Result<f64> {
                match wedge_point(model, self.method, w, opts) {
                    Ok(p) => Ok(p.f.map_or(f64::INFINITY, |f| key((w, f)))),
                    Err(RollError::InvalidParameter { name, reason }) => {
                        Err(RollError::InvalidParameter { name, reason })
                    }
                    Err(_) => Ok(f64::INFINITY),
                }
            };
            golden(eval, pts[i - 1].0, pts[i + 1].0, (pts[i].0, key(pts[i])))
        };
        let (omega_f, f0) = refine(false)?;
        let (omega_ak, ak0) = refine(true)?;
        Ok(Some(LowestPoint {
            omega_f,
            f0,
            omega_ak,
            ak0,
        }))
    }

    /// The area criterion ∫_{Ω1}^{Ω2} Ak_w(Ω) dΩ by the trapezoidal rule over
    /// the grid points inside [Ω1, Ω2] (gaps are skipped).
    pub fn area(&self, omega1: f64, omega2: f64, phi_v: f64) -> Result<f64> {
        check_range(omega1, omega2)?;
        positive("phi_v", phi_v)?;
        let pts: Vec<(f64, f64)> = self
            .points
            .iter()
            .filter(|p| p.omega >= omega1 && p.omega <= omega2)
            .filter_map(|p| p.f.map(|f| (p.omega, wave_slope(f, p.omega, phi_v))))
            .collect();
        Ok(pts
            .windows(2)
            .map(|w| 0.5 * (w[1].0 - w[0].0) * (w[0].1 + w[1].1))
            .sum())
    }
}

/// Golden-section minimum on [a, b] keeping the best value seen (the wedge's
/// corner is not smooth, but F_w is unimodal around it).
fn golden(f: impl Fn(f64) -> Result<f64>, a: f64, b: f64, best: (f64, f64)) -> Result<(f64, f64)> {
    let r = crate::numerics::golden_section(&f, a, b, 16, 1e-6)?;
    Ok(if r.1 < best.1 { r } else { best })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::one_harmonic::OneHarmonic;

    #[test]
    fn events_beyond_the_forcing_range_are_not_reported() {
        // With long steps allowed, the step that leaves [0, f_max] may hold
        // the branch's next event: it lies outside the range and must not be
        // reported as a boundary (nor may F < 0 after a branch folds back).
        let m = Model::escape(0.05, 0.0, 1.0).unwrap();
        for (method, omega) in [
            (ResponseMethod::HarmonicBalance(1), 0.776),
            (ResponseMethod::HarmonicBalance(3), 0.82),
            (ResponseMethod::Shooting, 0.82),
        ] {
            for f_max in [0.05, 0.08, 0.12, 0.15] {
                let opts = WedgeOptions {
                    f_max,
                    h_max: 1.0,
                    ..WedgeOptions::default()
                };
                let b = response_branch(&m, method, omega, &opts).unwrap();
                for e in &b.events {
                    assert!(
                        (0.0..=f_max).contains(&e.p),
                        "{method} Ω={omega} f_max={f_max}: event at F={}",
                        e.p
                    );
                }
                let wp = wedge_point(&m, method, omega, &opts).unwrap();
                for f in [wp.f, wp.f_fold, wp.f_instability].into_iter().flatten() {
                    assert!((0.0..=f_max).contains(&f), "{method}: {f}");
                }
            }
        }
    }

    #[test]
    fn methods_parse_and_print() {
        for (s, m) in [
            ("hb", ResponseMethod::HarmonicBalance(1)),
            ("hb-7", ResponseMethod::HarmonicBalance(7)),
            ("shooting", ResponseMethod::Shooting),
        ] {
            let parsed: ResponseMethod = s.parse().unwrap();
            assert_eq!(parsed, m);
            assert_eq!(parsed.to_string(), s);
        }
        for bad in ["hb-0", "hb-x", "foo", "hb-41"] {
            assert!(bad.parse::<ResponseMethod>().is_err(), "{bad}");
        }
    }

    #[test]
    fn continuation_pitchfork_lies_on_the_one_harmonic_locus() {
        // Seventh order, Ω = 1.04: the one-harmonic response continued from
        // rest meets the symmetry-breaking pitchfork; its amplitude x0 and Ω
        // must satisfy the amplitude equation F = x0·√((M − Ω²)² + 4ζ²Ω²).
        let m = Model::seventh_order(1.5, 1.0, 0.05, 0.0, 1.0).unwrap();
        let omega = 1.04;
        let p = wedge_point(
            &m,
            ResponseMethod::HarmonicBalance(1),
            omega,
            &WedgeOptions::default(),
        )
        .unwrap();
        let fi = p.f_instability.expect("pitchfork found");
        let oh = OneHarmonic::new(&m).unwrap();
        let x0 = p.amplitude.unwrap();
        assert!(
            (oh.forcing(x0, omega) - fi).abs() < 1e-8,
            "{} vs {fi}",
            oh.forcing(x0, omega)
        );
        // And the x0-parametrised locus has a point at this (x0, Ω).
        let locus = oh.symmetry_breaking_locus(0.99, 400, 0.5, 1.5).unwrap();
        let near = locus
            .iter()
            .filter(|q| (q.x0 - x0).abs() < 0.003)
            .any(|q| (q.omega - omega).abs() < 0.01);
        assert!(near, "x0 = {x0}");
    }

    #[test]
    fn shooting_finds_the_pitchforks_of_hb7_below_omega_093() {
        // Seventh order: symmetric orbits lose symmetry by pitchfork, here on
        // the resonant branch. On the half-period map the shooting
        // continuation stays regular there and its test sees the pitchfork
        // hb-7 sees (on P(y) − y it was missed below Ω ≈ 0.93).
        let m = Model::seventh_order(1.5, 1.0, 0.05, 0.0, 1.0).unwrap();
        let o = WedgeOptions {
            f_max: 0.4,
            ..WedgeOptions::default()
        };
        for omega in [0.88, 0.9, 0.92] {
            let s = wedge_point(&m, ResponseMethod::Shooting, omega, &o).unwrap();
            let h = wedge_point(&m, ResponseMethod::HarmonicBalance(7), omega, &o).unwrap();
            let (fs, fh) = (s.f_instability, h.f_instability);
            assert!(
                fh.is_some() && fs.is_some(),
                "Omega={omega}: {fs:?} vs {fh:?}"
            );
            let (fs, fh) = (fs.unwrap(), fh.unwrap());
            assert!((fs - fh).abs() < 1e-4 * fh, "Omega={omega}: {fs} vs {fh}");
            assert_eq!(s.f.is_some(), h.f.is_some());
        }
    }

    #[test]
    fn bad_input_is_an_error() {
        let m = Model::escape(0.05, 0.0, 1.0).unwrap();
        let o = WedgeOptions::default();
        assert!(wedge_point(&m, ResponseMethod::HarmonicBalance(1), 0.0, &o).is_err());
        assert!(
            wedge_point(
                &m,
                ResponseMethod::HarmonicBalance(1),
                0.8,
                &WedgeOptions { f_max: -1.0, ..o }
            )
            .is_err()
        );
        assert!(wedge(&m, ResponseMethod::HarmonicBalance(0), &[0.8], &o).is_err());
        assert!(wedge(&m, ResponseMethod::Shooting, &[f64::NAN], &o).is_err());
    }
}
