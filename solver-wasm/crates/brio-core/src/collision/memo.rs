//! What the last exact query of a self pair found, so that the next evaluations can skip it while
//! it cannot have come within the self margin; likewise, per link body, its gap to the nearest
//! world body (they never move, so the body's own motion bounds the change; a shape update
//! rebuilds the world and forgets every memo). Body `b` seen from body `a`: its bounding-sphere
//! centre and rotation in `a`'s frame. Since that query, no point of `b` has moved, relative to
//! `a`, by more than `|Δcentre| + 2·r_b·sin(θ/2)` (θ the relative rotation's angle; `sin(θ/2)` is
//! the length of its quaternion's vector part), so the pair is still at least `gap − that` apart.
//! A skipped pair is one the exact query would have found beyond the margin: results are the same
//! to the bit. Within one frame's iterations, and from frame to frame, the fingers of one hand or
//! an arm resting beside the torso barely move relative to each other, so most close-but-clear
//! pairs skip the query.

use nalgebra::{Point3, UnitQuaternion};

use super::body::Placed;

/// How far beyond the self margin the exact query keeps measuring, so the gap it finds leaves room
/// to skip the next evaluations.
pub(crate) const LOOKAHEAD: f64 = 0.02;

/// `b` seen from `a`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Relative {
    centre: Point3<f64>,
    rotation: UnitQuaternion<f64>,
}

impl Relative {
    #[inline]
    pub fn of(pa: &Placed, pb: &Placed) -> Relative {
        Relative { centre: pa.pose.inverse_transform_point(&pb.center), rotation: pa.pose.rotation.inverse() * pb.pose.rotation }
    }

    /// The body seen from the world (for its gap to the world bodies, which never move).
    #[inline]
    pub fn absolute(p: &Placed) -> Relative {
        Relative { centre: p.center, rotation: p.pose.rotation }
    }
}

/// A pair's last measured gap (a lower bound on its distance) and where `b` was then.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PairMemo {
    gap: f64,
    at: Relative,
}

impl Default for PairMemo {
    /// Nothing known: never skips.
    fn default() -> Self {
        PairMemo { gap: f64::NEG_INFINITY, at: Relative { centre: Point3::origin(), rotation: UnitQuaternion::identity() } }
    }
}

impl PairMemo {
    pub fn new(gap: f64, at: Relative) -> PairMemo {
        PairMemo { gap, at }
    }

    /// Whether the pair is certainly still at least `within` apart with `b` now at `now`
    /// (`radius_b`: `b`'s bounding-sphere radius).
    #[inline]
    pub fn rules_out(&self, now: &Relative, radius_b: f64, within: f64) -> bool {
        if self.gap < within {
            return false;
        }
        let turned = (self.at.rotation.inverse() * now.rotation).imag().norm();
        self.gap - (now.centre - self.at.centre).norm() - 2.0 * radius_b * turned >= within
    }
}
