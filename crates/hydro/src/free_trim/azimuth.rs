//! The scan of the balance roots over the wind screen's azimuth.

use super::*;

/// Whether a balance root is a minimum or a maximum of the dynamic arm.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RootKind {
    /// A minimum of l_d over the trim (H_L > 0): a stable balance, the
    /// GZ curve of minimum stability when it is the absolute minimum.
    Minimum,
    /// A maximum of l_d (H_L < 0): an unstable balance.
    Maximum,
    /// H_L is undefined (the trim does not move the waterplane).
    Degenerate,
}

/// One balance root found by an azimuth scan.
#[derive(Debug, Clone, Serialize)]
pub struct ScanRoot {
    /// The trim or twist τ (deg).
    pub trim_deg: f64,
    /// GZ there (m).
    pub gz_m: f64,
    /// l_d = BZ − a there (m·rad).
    pub ld_mrad: f64,
    /// H_L (m).
    pub hl_m: Option<f64>,
    /// Minimum or maximum of l_d.
    pub kind: RootKind,
    /// Whether this root has the absolute minimum l_d of all roots.
    pub minimum_stability: bool,
}

/// l_e, GZ and l_d against the trim (or twist) at one heel.
#[derive(Debug, Clone, Serialize)]
pub struct AzimuthScan {
    /// The heel η (deg).
    pub heel_deg: f64,
    /// The trim angles scanned (deg).
    pub trim_deg: Vec<f64>,
    /// l_e at each (m).
    pub le_m: Vec<f64>,
    /// GZ at each (m).
    pub gz_m: Vec<f64>,
    /// l_d = BZ − a at each (m·rad), a = BZ upright.
    pub ld_mrad: Vec<f64>,
    /// Every root of l_e, classified.
    pub roots: Vec<ScanRoot>,
}

impl Hull {
    /// Scans the trim (the twist Ψ − ψ for the z' axis) over the full
    /// circle at heel `heel_deg` in `steps` steps, and finds and classifies
    /// every balance root. l_d is taken as BZ − a (the classic identity).
    pub fn azimuth_scan(
        &self,
        load: &Loading,
        heel_deg: f64,
        o: &Orientation,
        steps: usize,
    ) -> Result<AzimuthScan> {
        finite("heel", heel_deg)?;
        if !(heel_deg > -180.0 && heel_deg <= 180.0) {
            return Err(HydroError::InvalidParameter {
                name: "heel",
                reason: format!("must be within (-180, 180] deg, got {heel_deg}"),
            });
        }
        if !(8..=100_000).contains(&steps) {
            return Err(HydroError::InvalidParameter {
                name: "steps",
                reason: format!("must be in 8..=100000, got {steps}"),
            });
        }
        if o.axis == Axis::Fixed {
            return Err(HydroError::InvalidParameter {
                name: "axis",
                reason: "a scan needs a reference axis x, y or z".into(),
            });
        }
        self.check_load(load)?;
        let eta = heel_deg.to_radians();
        let upright = self.state(load, o, 0.0, 0.0, None)?;
        let a = -(upright.sub.cob - upright.g).dot(&upright.frame.n);
        let pi = std::f64::consts::PI;
        let (lo, hi) = match o.axis {
            Axis::Z => (-pi, pi),
            _ => (-85f64.to_radians(), 85f64.to_radians()),
        };
        let mut scan = AzimuthScan {
            heel_deg,
            trim_deg: vec![],
            le_m: vec![],
            gz_m: vec![],
            ld_mrad: vec![],
            roots: vec![],
        };
        let mut guess = None;
        for k in 0..=steps {
            let tau = lo + (hi - lo) * k as f64 / steps as f64;
            let s = self.state(load, o, eta, tau, guess)?;
            guess = Some(s.sub.plane.c);
            let r = s.sub.cob - s.g;
            scan.trim_deg.push(tau.to_degrees());
            scan.le_m.push(s.le);
            scan.gz_m
                .push(crate::gz::righting_arm(&s.frame.e, &r, &s.frame.n));
            scan.ld_mrad.push(-r.dot(&s.frame.n) - a);
        }
        for (tau, hl, _) in self.balance_roots(load, o, eta, (lo, hi), steps)? {
            let s = self.state(load, o, eta, tau, None)?;
            let r = s.sub.cob - s.g;
            let kind = match hl {
                Some(h) if h > 0.0 => RootKind::Minimum,
                Some(_) => RootKind::Maximum,
                None => RootKind::Degenerate,
            };
            scan.roots.push(ScanRoot {
                trim_deg: tau.to_degrees(),
                gz_m: crate::gz::righting_arm(&s.frame.e, &r, &s.frame.n),
                ld_mrad: -r.dot(&s.frame.n) - a,
                hl_m: hl,
                kind,
                minimum_stability: false,
            });
        }
        if let Some(i) = (0..scan.roots.len())
            .min_by(|&i, &j| scan.roots[i].ld_mrad.total_cmp(&scan.roots[j].ld_mrad))
        {
            scan.roots[i].minimum_stability = true;
        }
        Ok(scan)
    }
}
