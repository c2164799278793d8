//! Numbers a user might type, for the entry-point proptests of capsize-roll
//! and capsize-hydro (included by path in both).

use proptest::prelude::*;

/// Any number a user might type: ordinary, zero, negative, tiny, huge,
/// infinite or NaN.
pub fn wild() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -50.0..50.0f64,
        1 => Just(0.0),
        1 => Just(-0.0),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(1e300),
        1 => Just(-1e300),
        1 => Just(f64::MIN_POSITIVE),
        1 => Just(5e-324),
        1 => Just(f64::MAX),
        1 => any::<f64>(),
    ]
}

/// A plausible value most of the time, a wild one otherwise.
pub fn mostly(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    prop_oneof![3 => lo..hi, 1 => wild()]
}
