//! Draughts read off a waterplane: at the perpendiculars, midships and the
//! draught marks, and the trim in metres.
//!
//! The waterplane n·p = c meets the centreline (y = 0) at the station x at
//! height z(x) = (c − n_x·x)/n_z in ship axes. The draught at x is
//! z(x) − z_keel, z_keel the hull's lowest point, measured along the ship's
//! own z axis (as draught marks are painted). The trim is T_aft − T_forward
//! (m, positive by the stern) and the mean draught (T_aft + T_forward)/2.

use super::*;
use crate::spec::booklet::DraughtMark;

/// The draughts of one waterplane.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Draughts {
    /// The aft and forward perpendiculars, x (m).
    pub perpendiculars_m: [f64; 2],
    /// Whether the perpendiculars were given (`[booklet] perpendiculars_m`)
    /// or are the hull's ends.
    pub perpendiculars_given: bool,
    /// The draught at the aft perpendicular T_A (m).
    pub aft_m: f64,
    /// The draught midway between the perpendiculars (m).
    pub midships_m: f64,
    /// The draught at the forward perpendicular T_F (m).
    pub forward_m: f64,
    /// The mean draught (T_A + T_F)/2 (m).
    pub mean_m: f64,
    /// The trim T_A − T_F (m, positive by the stern).
    pub trim_m: f64,
    /// The draught at each mark (m), in the order given.
    pub marks: Vec<MarkDraught>,
}

/// The draught at one mark.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MarkDraught {
    /// The mark's name.
    pub name: String,
    /// Its station x (m).
    pub x_m: f64,
    /// The draught there (m).
    pub draught_m: f64,
}

/// The draughts of `plane` on `hull` at the options' perpendiculars and
/// marks; none when the waterplane is vertical in the ship's frame (the
/// ship on her beam ends or capsized past it: no draught to read).
pub fn draughts(
    hull: &Hull,
    plane: &capsize_hydro::Waterplane,
    perpendiculars: Option<[f64; 2]>,
    marks: &[DraughtMark],
) -> Option<Draughts> {
    let (lo, hi) = hull.bounds();
    let n = plane.n;
    if n.z.abs() < 1e-9 {
        return None;
    }
    let at = |x: f64| (plane.c - n.x * x) / n.z - lo.z;
    let [a, f] = perpendiculars.unwrap_or([lo.x, hi.x]);
    let (aft_m, forward_m) = (at(a), at(f));
    Some(Draughts {
        perpendiculars_m: [a, f],
        perpendiculars_given: perpendiculars.is_some(),
        aft_m,
        midships_m: at(0.5 * (a + f)),
        forward_m,
        mean_m: 0.5 * (aft_m + forward_m),
        trim_m: aft_m - forward_m,
        marks: marks
            .iter()
            .map(|m| MarkDraught {
                name: m.name.clone(),
                x_m: m.x_m,
                draught_m: at(m.x_m),
            })
            .collect(),
    })
}
