//! The weather criterion's tables 2.3.4-1 to 2.3.4-4 of the 2008 IS Code,
//! Part A, and the coefficients read from them.

/// Table 2.3.4-1: B/d (nodes) against the factor X1. Source: 2008 IS Code,
/// Part A, 2.3.4 (resolution MSC.267(85)).
pub const X1_TABLE: [(f64, f64); 11] = [
    (2.4, 1.00),
    (2.5, 0.98),
    (2.6, 0.96),
    (2.7, 0.95),
    (2.8, 0.93),
    (2.9, 0.91),
    (3.0, 0.90),
    (3.1, 0.88),
    (3.2, 0.86),
    (3.4, 0.82),
    (3.5, 0.80),
];

/// Table 2.3.4-2: the block coefficient C_B against the factor X2. Source:
/// 2008 IS Code, Part A, 2.3.4.
pub const X2_TABLE: [(f64, f64); 6] = [
    (0.45, 0.75),
    (0.50, 0.82),
    (0.55, 0.89),
    (0.60, 0.95),
    (0.65, 0.97),
    (0.70, 1.00),
];

/// Table 2.3.4-3: A_k·100/(L·B) against the factor k, for a ship with bilge
/// keels, a bar keel or both (A_k their total overall area, m²). Source:
/// 2008 IS Code, Part A, 2.3.4.
pub const K_TABLE: [(f64, f64); 8] = [
    (0.0, 1.00),
    (1.0, 0.98),
    (1.5, 0.95),
    (2.0, 0.88),
    (2.5, 0.79),
    (3.0, 0.74),
    (3.5, 0.72),
    (4.0, 0.70),
];

/// Table 2.3.4-4: the roll period T (s) against the wave steepness s.
/// Source: 2008 IS Code, Part A, 2.3.4.
pub const S_TABLE: [(f64, f64); 8] = [
    (6.0, 0.100),
    (7.0, 0.098),
    (8.0, 0.093),
    (12.0, 0.065),
    (14.0, 0.053),
    (16.0, 0.044),
    (18.0, 0.038),
    (20.0, 0.035),
];

/// Table 4.5.1 of MSC.1/Circ.1200 (interim guidelines for the alternative
/// assessment of the weather criterion): the natural roll period T_φ (s)
/// against the steepness s = H/λ of the regular waves of a roll test. It
/// agrees with [`S_TABLE`] to 18 s and goes on beyond 20 s (0.032 at 20 s,
/// where the Code holds 0.035).
pub const S_TABLE_CIRC1200: [(f64, f64); 14] = [
    (6.0, 0.100),
    (7.0, 0.098),
    (8.0, 0.093),
    (12.0, 0.065),
    (14.0, 0.053),
    (16.0, 0.044),
    (18.0, 0.038),
    (20.0, 0.032),
    (22.0, 0.028),
    (24.0, 0.025),
    (26.0, 0.023),
    (28.0, 0.021),
    (30.0, 0.020),
    (31.0, 0.020),
];

/// Linear interpolation in a table of increasing nodes, the end values held
/// beyond the ends.
pub fn interpolate(table: &[(f64, f64)], v: f64) -> f64 {
    let (first, last) = (table[0], table[table.len() - 1]);
    if v <= first.0 {
        return first.1;
    }
    if v >= last.0 {
        return last.1;
    }
    let i = table.partition_point(|&(x, _)| x <= v) - 1;
    let ((x0, y0), (x1, y1)) = (table[i], table[i + 1]);
    y0 + (y1 - y0) * (v - x0) / (x1 - x0)
}

/// X1 of B/d (table 2.3.4-1).
pub fn x1(b_over_d: f64) -> f64 {
    interpolate(&X1_TABLE, b_over_d)
}

/// X2 of C_B (table 2.3.4-2).
pub fn x2(block_coefficient: f64) -> f64 {
    interpolate(&X2_TABLE, block_coefficient)
}

/// k of A_k·100/(L·B) (table 2.3.4-3).
pub fn k_keels(ratio: f64) -> f64 {
    interpolate(&K_TABLE, ratio)
}

/// s of the roll period T (s) (table 2.3.4-4).
pub fn s_code(period_s: f64) -> f64 {
    interpolate(&S_TABLE, period_s)
}

/// s of the natural roll period (s) for a roll test in regular waves
/// (MSC.1/Circ.1200, table 4.5.1).
pub fn s_circ1200(period_s: f64) -> f64 {
    interpolate(&S_TABLE_CIRC1200, period_s)
}

/// C = 0.373 + 0.023·(B/d) − 0.043·(L_wl/100).
pub fn c_coefficient(breadth_m: f64, draught_m: f64, length_wl_m: f64) -> f64 {
    0.373 + 0.023 * (breadth_m / draught_m) - 0.043 * (length_wl_m / 100.0)
}

/// The Code's roll period T = 2·C·B/√GM (s).
pub fn roll_period_s(c: f64, breadth_m: f64, gm_m: f64) -> f64 {
    2.0 * c * breadth_m / gm_m.sqrt()
}

/// r = 0.73 + 0.6·OG/d, OG = KG − d (m).
pub fn r_factor(og_m: f64, draught_m: f64) -> f64 {
    0.73 + 0.6 * og_m / draught_m
}

/// θ1 = 109·k·X1·X2·√(r·s) (deg).
pub fn theta1_formula_deg(k: f64, x1: f64, x2: f64, r: f64, s: f64) -> f64 {
    109.0 * k * x1 * x2 * (r * s).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_hold_their_ends() {
        assert_eq!(x1(1.0), 1.0);
        assert_eq!(x1(9.0), 0.80);
        assert_eq!(s_code(3.0), 0.100);
        assert_eq!(s_code(25.0), 0.035);
        assert!((s_code(10.0) - 0.079).abs() < 1e-15);
        assert!((s_circ1200(25.0) - 0.024).abs() < 1e-15);
    }
}
