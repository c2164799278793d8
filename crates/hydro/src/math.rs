//! Short names for the nalgebra types used throughout, f64 everywhere.

/// A 3-vector (m).
pub type Vec3 = nalgebra::Vector3<f64>;
/// A 3×3 matrix.
pub type Mat3 = nalgebra::Matrix3<f64>;

/// The unit vector along `v`, or `None` for a zero or non-finite vector.
pub fn unit(v: Vec3) -> Option<Vec3> {
    let n = v.norm();
    (n.is_finite() && n > 0.0).then(|| v / n)
}
