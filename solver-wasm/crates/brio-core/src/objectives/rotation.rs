//! Orientation errors as world-frame rotation vectors, shared by every orientation objective.

use nalgebra::{UnitQuaternion, Vector3};

/// The rotation vector `r` (axis × angle, world frame, angle in [0, π]) with
/// `current = exp(r) · target`. For any orientation cost `c(θ)` with `θ = ‖r‖`, the derivative
/// along an infinitesimal world rotation `ω` of `current` is exactly `∂θ/∂ω = r / θ`, and of
/// `θ²` it is `2r` (smooth everywhere, also at θ = 0).
pub(crate) fn rotation_error(current: &UnitQuaternion<f64>, target: &UnitQuaternion<f64>) -> Vector3<f64> {
    let q = current * target.inverse();
    let (mut v, mut w) = (q.imag(), q.scalar());
    if w < 0.0 {
        v = -v;
        w = -w;
    }
    let s = v.norm();
    if s < 1e-12 {
        return v * 2.0;
    }
    v * (2.0 * s.atan2(w) / s)
}

/// `exp(r)` of a rotation vector.
pub(crate) fn from_rotation_vector(r: &Vector3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::from_scaled_axis(*r)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_error_rotates_the_target_onto_the_current_orientation() {
        let target = UnitQuaternion::from_euler_angles(0.3, -0.2, 1.0);
        let r = Vector3::new(0.1, -0.4, 0.25);
        let current = from_rotation_vector(&r) * target;
        assert!((rotation_error(&current, &target) - r).norm() < 1e-12);
        assert!(rotation_error(&target, &target).norm() < 1e-12);
    }

    #[test]
    fn the_double_cover_gives_the_short_way_round() {
        let target = UnitQuaternion::identity();
        let current = UnitQuaternion::from_scaled_axis(Vector3::new(0.0, 0.0, 3.0));
        let flipped = UnitQuaternion::new_unchecked(-current.into_inner());
        assert!((rotation_error(&flipped, &target).norm() - 3.0).abs() < 1e-12);
    }
}
