//! Shared loss shapes. All are ≥ 0 with their minimum 0 at the goal, so per-objective costs read
//! as "how far from satisfied", and each has an exact derivative.

/// Spatial groove width (metres): the narrow well that pulls precisely onto the goal.
pub const SPATIAL_WIDTH: f64 = 0.1;
/// Spatial groove floor slope: the broad quadratic that pulls from far away.
pub const SPATIAL_FLOOR: f64 = 10.0;
/// Joint-space groove width (radians).
pub const JOINT_WIDTH: f64 = 0.3295;
/// Joint-space groove floor slope.
pub const JOINT_FLOOR: f64 = 0.1;

/// The groove loss of a squared distance `s = d²`:
/// `g(s) = 1 − exp(−s / 2c²) + f·s`. Returns `(g, dg/ds)`.
///
/// Taking `s` rather than `d` keeps the gradient smooth at the goal (no `1/d`).
#[inline]
pub fn groove(s: f64, width: f64, floor: f64) -> (f64, f64) {
    let two_c2 = 2.0 * width * width;
    let e = (-s / two_c2).exp();
    (1.0 - e + floor * s, e / two_c2 + floor)
}

/// Spatial groove of a squared distance in m².
#[inline]
pub fn spatial_groove(s: f64) -> (f64, f64) {
    groove(s, SPATIAL_WIDTH, SPATIAL_FLOOR)
}

/// Joint-space groove of a squared angle or displacement.
#[inline]
pub fn joint_groove(s: f64) -> (f64, f64) {
    groove(s, JOINT_WIDTH, JOINT_FLOOR)
}

/// A one-sided penalty that is 0 while `excess ≤ 0` and `(excess/scale)²` beyond it.
/// Returns `(cost, dcost/dexcess)`. Used by bounding objectives.
#[inline]
pub fn outside(excess: f64, scale: f64) -> (f64, f64) {
    if excess <= 0.0 {
        (0.0, 0.0)
    } else {
        let u = excess / scale;
        (u * u, 2.0 * u / scale)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn groove_is_zero_at_goal_and_grows() {
        assert_eq!(groove(0.0, 0.1, 10.0).0, 0.0);
        assert!(groove(0.01, 0.1, 10.0).0 < groove(0.04, 0.1, 10.0).0);
    }

    #[test]
    fn groove_derivative_matches_finite_difference() {
        for &s in &[0.0, 0.003, 0.02, 0.5, 3.0] {
            let h = 1e-7;
            let fd = (groove(s + h, 0.1, 10.0).0 - groove(s, 0.1, 10.0).0) / h;
            assert!((fd - groove(s, 0.1, 10.0).1).abs() < 1e-3, "s={s}");
        }
    }

    #[test]
    fn outside_is_flat_inside() {
        assert_eq!(outside(-1.0, 0.1), (0.0, 0.0));
        assert!(outside(0.05, 0.1).0 > 0.0);
    }
}
