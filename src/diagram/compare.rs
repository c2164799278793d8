//! The wedges against the simulated escape: the gaps in each wedge and where
//! a wedge and the simulation disagree.

use super::*;
use capsize_roll::escape::{JumpKind, SimulatedEscape};

/// A run of Ω grid points where a wedge and the simulation disagree the
/// same way.
struct Stretch {
    from: f64,
    to: f64,
    worst: f64,
}

fn stretches(points: impl Iterator<Item = (f64, Option<f64>)>) -> Vec<Stretch> {
    let mut out: Vec<Stretch> = Vec::new();
    let mut open = false;
    for (w, d) in points {
        match (d, open) {
            (Some(d), true) => {
                let s = out.last_mut().expect("an open stretch");
                s.to = w;
                s.worst = s.worst.max(d);
            }
            (Some(d), false) => {
                out.push(Stretch {
                    from: w,
                    to: w,
                    worst: d,
                });
                open = true;
            }
            (None, _) => open = false,
        }
    }
    out
}

/// Where a wedge has no boundary, in words: the loss of stability lies
/// above the largest F followed (or the response could not be followed).
pub(super) fn gaps(wedges: &[WedgeDiagram], f_max: f64) -> Vec<String> {
    let mut out = Vec::new();
    for w in wedges {
        let none = stretches(
            w.points
                .iter()
                .map(|p| (p.omega, p.f.is_none().then_some(0.0))),
        );
        for s in &none {
            out.push(format!(
                "For Ω in [{:.3}, {:.3}] the {} wedge has no boundary up to F = {f_max}: no loss of stability was found along the response followed from rest below that forcing (raise f_max to look higher).",
                s.from, s.to, w.method
            ));
        }
    }
    out
}

/// Where each wedge and the simulated escape disagree beyond `tol`
/// (relative), in words.
pub(super) fn compare(wedges: &[WedgeDiagram], sim: &SimulatedEscape, tol: f64) -> Vec<String> {
    let mut out = Vec::new();
    let f_max = sim.options.f_max;
    for w in wedges {
        let pairs: Vec<(f64, Option<f64>, Option<f64>)> = w
            .points
            .iter()
            .zip(&sim.points)
            .map(|(p, s)| (p.omega, p.f, s.f_escape))
            .collect();
        // The wedge below the simulated escape: its instability is not capsize.
        let above = stretches(pairs.iter().map(|&(om, fw, fs)| {
            let fs = fs.unwrap_or(f64::INFINITY);
            (
                om,
                fw.filter(|&fw| fs > fw * (1.0 + tol))
                    .map(|fw| fs / fw - 1.0),
            )
        }));
        for s in &above {
            let jumps: Vec<String> = w
                .points
                .iter()
                .zip(&sim.points)
                .filter(|(p, _)| p.omega >= s.from && p.omega <= s.to)
                .flat_map(|(p, sp)| {
                    let fw = p.f.unwrap_or(0.0);
                    sp.jumps
                        .iter()
                        .filter(move |j| j.f_after >= fw * (1.0 - tol))
                        .map(move |j| (sp.omega, j))
                })
                .take(4)
                .map(|(om, j)| match j.kind {
                    JumpKind::Attractor => format!(
                        "Ω = {om:.3}, F = {:.4}: amplitude {:.3} → {:.3}",
                        j.f_after, j.amplitude_before, j.amplitude_after
                    ),
                    JumpKind::Period => format!(
                        "Ω = {om:.3}, F = {:.4}: section period {} → {}",
                        j.f_after,
                        j.period_before.map_or("none".into(), |p| p.to_string()),
                        j.period_after
                            .map_or("none (chaos or long transient)".into(), |p| p.to_string())
                    ),
                })
                .collect();
            let worst = if s.worst.is_finite() {
                format!("up to {:.0}% higher", 100.0 * s.worst)
            } else {
                format!("or not at all up to F = {f_max}")
            };
            out.push(format!(
                "For Ω in [{:.3}, {:.3}] the {} wedge is not the capsize boundary: the motion followed from rest escapes only at a larger F ({worst}). There the wedge's instability leads to another bounded attractor{}.",
                s.from,
                s.to,
                w.method,
                if jumps.is_empty() {
                    String::new()
                } else {
                    format!(" ({})", jumps.join("; "))
                }
            ));
        }
        let below = stretches(pairs.iter().map(|&(om, fw, fs)| {
            let fw = fw.unwrap_or(f64::INFINITY);
            (
                om,
                fs.filter(|&fs| fs < fw * (1.0 - tol))
                    .map(|fs| 1.0 - fs / fw),
            )
        }));
        for s in &below {
            out.push(format!(
                "For Ω in [{:.3}, {:.3}] the motion followed from rest escapes below the {} wedge (by up to {:.0}%): the wedge misses a loss of stability there, or the attractor from rest is not the branch the wedge follows.",
                s.from,
                s.to,
                w.method,
                (100.0 * s.worst).min(100.0)
            ));
        }
    }
    out
}
