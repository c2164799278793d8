//! KN cross curves with free trim at the condition's LCG.

use super::*;

/// KN with free trim about `opts.axis`, G at (LCG, 0, 0): the righting arm
/// of G on the keel plane.
pub(super) fn kn_table(
    hull: &Hull,
    rho: f64,
    lcg: f64,
    masses: &[f64],
    opts: &BookletOptions,
) -> Result<KnTable> {
    let mut heels = vec![0.0];
    heels.extend(opts.kn_heels_deg.iter().copied().filter(|h| *h > 0.0));
    let rows = masses
        .iter()
        .map(|&m| {
            let load = Loading::from_mass(m, rho, Vec3::new(lcg, 0.0, 0.0))?;
            let up = hull.upright(&load, rho)?;
            let o = Orientation {
                axis: opts.axis,
                theta0: up.trim_deg.to_radians(),
                psi: 0.0,
            };
            let c = hull.gz_free_trim(&load, &heels, &o)?;
            Ok(c.points[1..].iter().map(|p| p.gz_m).collect())
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(KnTable {
        heels_deg: heels[1..].to_vec(),
        displacements_t: masses.to_vec(),
        kn_m: rows,
    })
}
