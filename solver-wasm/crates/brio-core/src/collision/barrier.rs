//! The Collision Avoidance barrier on a signed distance.

/// Softening of the barrier as a fraction of the margin: the cost at contact is `1 / SOFTENING`.
const SOFTENING: f64 = 0.1;

/// A monotone barrier on signed distance `d` (m) with margin `m`, returning `(φ, dφ/dd)`:
///
/// - `d ≥ m`: `φ = 0` — distances beyond the margin are never rewarded or penalised;
/// - `0 ≤ d < m`: `φ = (m − d)² / (m (d + s))` with `s = 0.1 m` — rising steeply toward contact
///   (φ(0) = 10), C¹ at the margin;
/// - `d < 0` (penetration): the tangent line at 0, `φ(0) + φ'(0) · d`, so pushing out stays steep.
///
/// `dφ/dd < 0` for every `d < m`: the cost never pulls a link toward an obstacle.
#[inline]
pub fn barrier(d: f64, m: f64) -> (f64, f64) {
    if d >= m {
        return (0.0, 0.0);
    }
    let s = SOFTENING * m;
    let at = |d: f64| {
        let (a, b) = (m - d, d + s);
        (a * a / (m * b), (-2.0 * a * b - a * a) / (m * b * b))
    };
    if d >= 0.0 {
        at(d)
    } else {
        let (v0, s0) = at(0.0);
        (v0 + s0 * d, s0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_beyond_the_margin_and_monotone_inside() {
        let m = 0.05;
        assert_eq!(barrier(0.05, m), (0.0, 0.0));
        assert_eq!(barrier(1.0, m), (0.0, 0.0));
        let mut last = 0.0;
        for i in (0..200).rev() {
            let d = -0.05 + i as f64 * 0.0005;
            let (v, s) = barrier(d, m);
            assert!(v >= last && s <= 0.0, "d {d}: {v} {s}");
            last = v;
        }
        assert!((barrier(0.0, m).0 - 10.0).abs() < 1e-12);
    }

    #[test]
    fn derivative_matches_finite_differences() {
        for &d in &[-0.02, -1e-4, 1e-4, 0.01, 0.03, 0.0499] {
            let h = 1e-8;
            let fd = (barrier(d + h, 0.05).0 - barrier(d - h, 0.05).0) / (2.0 * h);
            assert!((fd - barrier(d, 0.05).1).abs() < 1e-4 * (1.0 + fd.abs()), "d {d}");
        }
    }
}
