//! The IS Code 2.3 weather criterion of a condition, from the side the
//! wind heels it to, with θ1 by the Code and by the simulated roll.

use super::*;

/// The curve on both sides, for the weather criterion.
pub(super) struct Sides<'a> {
    pub(super) port: &'a GzLine,
    pub(super) starboard: Option<&'a GzLine>,
    pub(super) load: &'a Loading,
    pub(super) o: Orientation,
}

impl Sides<'_> {
    /// The balanced curve over both sides as the wind heeling the ship to
    /// `side` sees it (that side positive): from the starboard line's
    /// balanced run through 0 to the port line's.
    pub(super) fn table(&self, side: f64) -> (Vec<f64>, Vec<f64>) {
        let (mut h, mut g) = self.port.balanced_run();
        if let Some(s) = self.starboard {
            let (nh, ng): (Vec<f64>, Vec<f64>) = s
                .heels_deg
                .iter()
                .zip(&s.gz_m)
                .rev()
                .skip(1)
                .map_while(|(h, g)| g.map(|g| (*h, g)))
                .unzip();
            let mut hh: Vec<f64> = nh.into_iter().rev().collect();
            let mut gg: Vec<f64> = ng.into_iter().rev().collect();
            hh.append(&mut h);
            gg.append(&mut g);
            (h, g) = (hh, gg);
        }
        if side < 0.0 {
            h = h.into_iter().rev().map(|v| -v).collect();
            g = g.into_iter().rev().map(|v| -v).collect();
        }
        (h, g)
    }
}

/// The weather criterion with the wind heeling the ship to each side the
/// curve is known on, and the worse of the two (see [`WeatherPage`]).
#[allow(clippy::too_many_arguments)]
pub(super) fn weather_page(
    file: &ShipFile,
    hull: &Hull,
    condition: &LoadingCondition,
    upright: &capsize_hydro::Hydrostatics,
    wind: &Wind,
    w: &WeatherSection,
    sides: &Sides,
    gm: f64,
    angles: [(Option<f64>, Option<f64>); 2],
    notes: &mut Vec<String>,
) -> Result<WeatherPage> {
    let n = Vec3::from(upright.normal);
    let plane = capsize_hydro::Waterplane::new(n, Vec3::from(upright.cof_m).dot(&n))?;
    let levers = wind.levers(hull, &plane, condition.displacement_t)?;
    let d = levers.mean_draught_m;
    let (b, l) = (upright.breadth_wl_m, upright.length_wl_m);
    // C_B = ∇/(L_wl·B·d) exceeds 1 when the waterline does not span the
    // immersed hull (a deck edge under water): X2 holds its end value from
    // C_B = 0.70, so 1 stands for it without changing θ1.
    let mut cb = upright.volume_m3 / (l * b * d);
    if cb > 1.0 {
        notes.push(format!(
            "C_B = ∇/(L_wl·B·d) = {cb:.4} exceeds 1 (the waterline does not span the immersed hull); taken as 1 for X2, which is 1.00 either way"
        ));
        cb = 1.0;
    }
    let inputs_to = |side: f64, (theta_f, deck): (Option<f64>, Option<f64>)| {
        let (heels_deg, gz_m) = sides.table(side);
        WeatherInputs {
            heels_deg,
            gz_m,
            lw1_m: levers.lw1_m,
            flooding_angle_deg: theta_f,
            deck_immersion_deg: deck,
            breadth_m: b,
            draught_m: d,
            block_coefficient: cb,
            length_wl_m: l,
            kg_m: condition.g_m[2] - hull.bounds().0.z,
            gm_m: gm,
            bilge: w.bilge,
        }
    };
    let exact = |side: f64| FreeTrimGz {
        hull,
        load: sides.load,
        orientation: sides.o,
        side,
    };
    let port_inputs = inputs_to(1.0, angles[0]);
    let port = weather_criterion_exact(&port_inputs, None, &exact(1.0))?;
    let (inputs, code, other_side, wind_heels_to) = match sides.starboard {
        Some(_) => {
            let stbd_inputs = inputs_to(-1.0, angles[1]);
            let stbd = weather_criterion_exact(&stbd_inputs, None, &exact(-1.0))?;
            // The worse side governs: a failure, else the smaller b − a.
            let key = |r: &WeatherReport| (r.pass, r.area_margin_mrad.unwrap_or(f64::NEG_INFINITY));
            let (kp, ks) = (key(&port), key(&stbd));
            if (ks.0, ks.1) < (kp.0, kp.1) {
                (stbd_inputs, stbd, Some(port), -1.0)
            } else {
                (port_inputs, port, Some(stbd), 1.0)
            }
        }
        None => (port_inputs, port, None, 1.0),
    };
    let (simulated_roll, simulated) = match &file.roll {
        Some(roll) => match simulated_theta1(
            file,
            hull,
            condition,
            roll,
            &inputs,
            code.r,
            &exact(wind_heels_to),
        ) {
            Ok(x) => x,
            Err(e) => {
                notes.push(format!("θ1 by simulation not computed: {e}"));
                (None, None)
            }
        },
        None => (None, None),
    };
    Ok(WeatherPage {
        wind: levers,
        inputs,
        code,
        wind_heels_to,
        other_side,
        simulated_roll,
        simulated,
    })
}

/// The roll of the ship in the Code's wave (the ship in `condition` with
/// the file's roll particulars, its restoring curve about the `[roll]`
/// axis), and the criterion with that θ1.
pub(super) fn simulated_theta1(
    file: &ShipFile,
    hull: &Hull,
    condition: &LoadingCondition,
    roll: &crate::ship_file::RollSection,
    inputs: &WeatherInputs,
    r: f64,
    exact: &dyn ExactCurve,
) -> Result<(Option<SimulatedRoll>, Option<WeatherReport>)> {
    let ship = file.with_roll(Ship::in_condition(
        hull.clone(),
        file.hull.source.clone(),
        file.hull.rho,
        condition,
    )?)?;
    let restoring = ship.restoring(roll.axis)?;
    let sim = theta1_simulated_code_wave(&ship, &restoring, r)?;
    let with = match sim.theta1_deg {
        Some(t1) => Some(weather_criterion_exact(inputs, Some(t1), exact)?),
        None => None,
    };
    Ok((Some(sim), with))
}
