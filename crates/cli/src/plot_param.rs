//! The plot of `capsize waves --basin`: the safe basin under parametric
//! excitation over (φ0 in deg, φ̇0 in deg/s).

use crate::plot::Raster;
use capsize::in_wave::basin::ShipParametricBasin;

/// The basin as a raster: safe and upright, safe (parametric roll or
/// transient), capsized to either side.
pub fn basin_raster(r: &ShipParametricBasin, name: &str) -> Raster {
    let b = &r.basin;
    Raster {
        title: format!(
            "Parametric roll basin of {name}: H = {:.2} m, λ = {:.1} m, {} kn, T_e = {:.2} s (T_e/T_φ = {:.3}), {} cycles, safe {:.1}%",
            r.height_m,
            r.wavelength_m,
            crate::output::format_number(r.speed_kn),
            r.encounter_period_s,
            r.te_over_t_phi,
            b.basin.cycles,
            100.0 * r.safe_fraction
        ),
        x_label: "initial roll φ0 (deg)".into(),
        y_label: "initial roll rate φ̇0 (deg/s)".into(),
        nx: r.roll_deg.len(),
        ny: r.roll_rate_deg_s.len(),
        x_range: (r.roll_window_deg[0], r.roll_window_deg[1]),
        y_range: (r.roll_rate_window_deg_s[0], r.roll_rate_window_deg_s[1]),
        cells: b
            .basin
            .classes
            .iter()
            .zip(&b.upright)
            .map(|(&c, &u)| if c == 0 && u == 0 { 3 } else { c })
            .collect(),
        colors: crate::plot::BASIN_COLORS.to_vec(),
        labels: vec![
            "safe, ends upright".into(),
            "capsized to port".into(),
            "capsized to starboard".into(),
            "safe, still rolling (parametric roll or transient)".into(),
        ],
        markers: vec![],
        // Under the plot: a basin has data in every corner.
        legend: crate::plot::Legend::Outside,
    }
}
