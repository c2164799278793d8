//! Extreme-value statistics.
