//! The mean wind of a sea state of a seas request ([`crate::seas::wind`]).

use super::*;
use crate::seas::Target;

impl SeasSpec {
    /// The mean wind of a sea state of significant height `hs_m` on
    /// `target` (with the ship's windage and GM·φ_v), or `None` without
    /// wind (see [`crate::seas::wind`]).
    pub(crate) fn cell_wind(
        &self,
        t: &Target,
        windage: Option<&(ShipWindage, f64)>,
        hs_m: Option<f64>,
    ) -> Result<Option<JobWind>> {
        let Some((u10, u19)) = self.wind.speeds(hs_m)? else {
            return Ok(None);
        };
        let (pressure, lever, bias) = match windage {
            Some((w, gm_phi_v)) => {
                let l = w.lever_m(u10)?;
                (Some(ShipWindage::pressure_pa(u10)), Some(l), l / gm_phi_v)
            }
            None => (None, None, t.model.bias),
        };
        let mut model = t.model.clone();
        model.bias = bias;
        let no_heel = || {
            crate::seas::invalid(
                "wind",
                format!(
                    "the mean wind U10 = {u10} m/s{} leaves no stable heel below a capsize angle: \
                     the wind alone capsizes {}",
                    lever.map_or(String::new(), |l| format!(" (l_w = {l:.4} m)")),
                    t.name
                ),
            )
        };
        let well = capsize_roll::basin::Well::of(&model).map_err(|_| no_heel())?;
        let x_e = well.x_e;
        let (lo, hi) = match self.angle_deg {
            Some(a) => (-t.x_of_deg(a), t.x_of_deg(a)),
            None => {
                let hi = well.x_s_pos.ok_or_else(no_heel)?;
                (well.x_s_neg.unwrap_or(-hi), hi)
            }
        };
        if !(x_e >= 0.0 && x_e < hi && lo < 0.0) {
            return Err(no_heel());
        }
        let k = self.gust_kappa;
        Ok(Some(JobWind {
            report: CellWind {
                speed_m_s: u10,
                speed_19_5_m_s: u19,
                pressure_pa: pressure,
                lever_m: lever,
                bias,
                static_heel_deg: t.deg_of_x(x_e),
                capsize_lee_deg: t.deg_of_x(hi),
                capsize_windward_deg: t.deg_of_x(lo),
                gusts: self.gusts,
                gust_kappa: self.gusts.then_some(k),
                gust_std_m_s: self.gusts.then(|| (6.0 * k).sqrt() * u10),
            },
            bounds: (lo, hi),
            x_s: x_e + self.split_fraction * (hi - x_e),
        }))
    }
}
