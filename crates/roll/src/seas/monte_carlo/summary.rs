//! The statistics of a run, reduced from its records in index order.

use super::super::stats::{Estimate, RateEstimate};
use super::{LevelCrossings, MonteCarloResult, RealisationRecord, lanes::Ctx};
use crate::error::{Result, RollError};

/// The result from the records, reduced in index order.
pub(super) fn summarise(
    ctx: &Ctx<'_>,
    records: Vec<RealisationRecord>,
    cancelled: bool,
) -> Result<MonteCarloResult> {
    let opts = ctx.opts;
    let h = ctx.h;
    let exposure: f64 = records.iter().map(|r| r.exposure).sum();
    let counted: Vec<&RealisationRecord> = records
        .iter()
        .filter(|r| r.samples > 0 && r.exposure > 0.0)
        .collect();
    if counted.len() < 2 {
        return Err(RollError::InvalidParameter {
            name: "exposure",
            reason: if cancelled {
                "cancelled before two realisations finished".into()
            } else {
                "fewer than two realisations outlived the transient: no intervals (shorten the transient or start from the linear stationary state)".into()
            },
        });
    }
    let capsizes = records.iter().filter(|r| r.capsize.is_some()).count() as u64;
    let capsize = RateEstimate::poisson(capsizes, exposure)?;
    let per_hour = opts.omega0_rad_s.map(|w| capsize.scaled(3600.0 * w));
    let samples: f64 = counted.iter().map(|r| r.samples as f64).sum();
    let mean_all = counted.iter().map(|r| r.sum_x).sum::<f64>() / samples;
    let mean = Estimate::weighted(
        &counted
            .iter()
            .map(|r| (r.samples as f64, r.sum_x / r.samples as f64))
            .collect::<Vec<_>>(),
    );
    let variance = Estimate::weighted(
        &counted
            .iter()
            .map(|r| {
                let m = r.samples as f64;
                (
                    m,
                    r.sum_x2 / m - 2.0 * mean_all * r.sum_x / m + mean_all * mean_all,
                )
            })
            .collect::<Vec<_>>(),
    );
    let mut upcrossings = Vec::with_capacity(opts.levels.len());
    for (k, &a) in opts.levels.iter().enumerate() {
        let count: u64 = counted.iter().map(|r| r.upcrossings[k]).sum();
        let between = Estimate::weighted(
            &counted
                .iter()
                .map(|r| (r.exposure, r.upcrossings[k] as f64 / r.exposure))
                .collect::<Vec<_>>(),
        );
        upcrossings.push(LevelCrossings {
            level: a,
            rate: RateEstimate::poisson(count, exposure)?,
            rate_between: between,
        });
    }
    let nb = opts.maxima_bins;
    let (lo, hi) = opts.maxima_range;
    let maxima_edges = (0..=nb)
        .map(|i| lo + (hi - lo) * i as f64 / nb as f64)
        .collect();
    let mut maxima_counts = vec![0u64; nb];
    for r in &counted {
        for (c, m) in maxima_counts.iter_mut().zip(&r.maxima) {
            *c += m;
        }
    }
    let times_to_capsize = records
        .iter()
        .filter_map(|r| r.capsize.map(|(t, s)| (r.index, t, s)))
        .collect();
    Ok(MonteCarloResult {
        realisations: records.len(),
        cancelled,
        step: h,
        bounds: ctx.bounds,
        x_e: ctx.x_e,
        band: opts.realisation.band,
        components: opts.realisation.components,
        repeat_period: ctx
            .plan
            .as_ref()
            .map_or(opts.realisation.repeat_period(), |p| p.period()),
        transient: ctx.transient as f64 * h,
        capsize,
        capsize_per_hour: per_hour,
        transient_capsizes: records.iter().filter(|r| r.capsized_in_transient).count(),
        times_to_capsize,
        mean,
        variance,
        upcrossings,
        maxima_edges,
        maxima_counts,
        records,
    })
}
