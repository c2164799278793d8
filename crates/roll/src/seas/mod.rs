//! Capsize in irregular beam seas: the random Melnikov flux, extreme-value fits and the split-time method.
pub mod evt;
pub mod flux;
pub mod split_time;
