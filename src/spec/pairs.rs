//! Tables of two numbers a row (`heel_deg,gz_m`, `omega,value`), as the
//! CLI's `--gz-file` and a spec's `file` give them.

use crate::error::{CapsizeError, Result};
use std::path::Path;

/// Reads a table of two numbers a row: cells split at commas, semicolons,
/// tabs or spaces; blank lines and `#` comments skipped; lines that do not
/// parse at the top (a header) are skipped, elsewhere they are an error
/// naming the line and `what`. Non-finite numbers are refused.
pub fn read_pairs(path: &Path, what: &str) -> Result<(Vec<f64>, Vec<f64>)> {
    let text = std::fs::read_to_string(path).map_err(|reason| CapsizeError::Io {
        path: path.to_path_buf(),
        reason,
    })?;
    parse_pairs(&text, &path.display().to_string(), what)
}

/// [`read_pairs`] of a text; `name` names it in errors.
pub fn parse_pairs(text: &str, name: &str, what: &str) -> Result<(Vec<f64>, Vec<f64>)> {
    let bad = |reason: String| CapsizeError::InvalidParameter {
        name: "table",
        reason,
    };
    let (mut a_col, mut b_col) = (Vec::new(), Vec::new());
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let cells: Vec<&str> = line
            .split([',', ';', '\t', ' '])
            .filter(|c| !c.is_empty())
            .collect();
        let parsed: Option<(f64, f64)> = match cells.as_slice() {
            [a, b, ..] => a.parse().ok().zip(b.parse().ok()),
            _ => None,
        };
        match parsed {
            Some((a, b)) if a.is_finite() && b.is_finite() => {
                a_col.push(a);
                b_col.push(b);
            }
            None if a_col.is_empty() => continue,
            _ => return Err(bad(format!("{name}:{}: expected `{what}`", i + 1))),
        }
    }
    if a_col.is_empty() {
        return Err(bad(format!("{name}: no `{what}` rows")));
    }
    Ok((a_col, b_col))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn headers_comments_and_separators() {
        let t = "heel_deg,gz_m\n# c\n\n0, 0\n10;0.1\n20\t0.2 extra\n30 0.25\n";
        let (a, b) = parse_pairs(t, "t", "heel_deg,gz_m").unwrap();
        assert_eq!(a, [0.0, 10.0, 20.0, 30.0]);
        assert_eq!(b, [0.0, 0.1, 0.2, 0.25]);
    }

    #[test]
    fn bad_rows_name_their_line() {
        let e = parse_pairs("0,0\n10,x\n", "t", "heel_deg,gz_m").unwrap_err();
        assert!(e.to_string().contains("t:2"), "{e}");
        assert!(parse_pairs("0,0\n10,inf\n", "t", "w").is_err());
        assert!(parse_pairs("header only\n", "t", "w").is_err());
        assert!(read_pairs(Path::new("/nonexistent/capsize.csv"), "w").is_err());
    }
}
