//! Hydrostatics.
