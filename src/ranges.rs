//! Lists of numbers as people type them: `start:stop:step` (inclusive of
//! stop within round-off, values rounded to the decimals written) or
//! `v1,v2,...`. The CLI and the Python command line read ranges here, so the
//! same text gives the same values bit for bit (they key resumable stores).

use crate::error::{CapsizeError, Result};

/// Parses a list of numbers: `a:b:step` (inclusive of b within round-off)
/// or `v1,v2,...`; every value finite.
pub fn parse_range(s: &str) -> Result<Vec<f64>> {
    parse(s).map_err(|reason| CapsizeError::InvalidParameter {
        name: "list of numbers",
        reason,
    })
}

fn parse(s: &str) -> std::result::Result<Vec<f64>, String> {
    let num = |t: &str| {
        t.trim()
            .parse::<f64>()
            .map_err(|_| format!("not a number: {t:?} in {s:?}"))
            .and_then(|v| {
                if v.is_finite() {
                    Ok(v)
                } else {
                    Err(format!("not finite: {t:?} in {s:?}"))
                }
            })
    };
    if s.contains(':') {
        let parts: Vec<&str> = s.split(':').collect();
        if parts.len() != 3 {
            return Err(format!("expected start:stop:step, got {s:?}"));
        }
        let (a, b, h) = (num(parts[0])?, num(parts[1])?, num(parts[2])?);
        if h <= 0.0 || (b - a) / h > 1e6 || b < a {
            return Err(format!(
                "range {s:?} needs start <= stop and a positive step (at most 1e6 points)"
            ));
        }
        let n = ((b - a) / h + 1e-9).floor() as usize;
        // Values as written: a + i·h rounded to the inputs' decimals, so
        // 0:1:0.1 gives 0.3, not 0.30000000000000004.
        let decimals = |t: &str| {
            let t = t.trim();
            if t.contains(['e', 'E']) {
                None
            } else {
                Some(t.split_once('.').map_or(0, |(_, f)| f.len()))
            }
        };
        let d = decimals(parts[0])
            .zip(decimals(parts[2]))
            .map(|(x, y)| x.max(y))
            .filter(|&d| d <= 15);
        Ok((0..=n)
            .map(|i| {
                let v = a + h * i as f64;
                d.and_then(|d| format!("{v:.d$}").parse().ok()).unwrap_or(v)
            })
            .collect())
    } else {
        if s.trim().is_empty() {
            return Err(format!("empty list of numbers: {s:?}"));
        }
        if s.split(',').any(|t| t.trim().is_empty()) {
            return Err(format!("empty item in the list of numbers {s:?}"));
        }
        s.split(',').map(num).collect()
    }
}
