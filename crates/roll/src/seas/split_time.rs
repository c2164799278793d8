//! The split-time method.
