//! A bounding capsule per body (a segment and a radius in the owner's frame): the second, tighter
//! broad phase after the bounding spheres. Limbs are long: a thigh's hull has a bounding sphere
//! several times wider than the thigh, and the spheres of neighbouring limbs overlap most of the
//! time, so without this test most pairs would reach parry's exact (GJK) query, which walks every
//! hull vertex per iteration. Two capsules' distance is closed-form (segment–segment).

use nalgebra::{Isometry3, Point3, Vector3};
use parry3d_f64::shape::{Shape, ShapeType};

/// A segment `a`–`b` and a radius such that every point of the shape is within `radius` of it.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Capsule {
    pub a: Point3<f64>,
    pub b: Point3<f64>,
    pub radius: f64,
}

/// The points that bound a shape (in the frame `local` maps the shape into): its vertices for a
/// hull, the corners of its own AABB otherwise (conservative).
fn bounding_points(shape: &dyn Shape, local: &Isometry3<f64>) -> Vec<Point3<f64>> {
    if let Some(hull) = shape.as_convex_polyhedron() {
        return hull.points().iter().map(|p| local * p).collect();
    }
    let aabb = shape.compute_local_aabb();
    (0..8)
        .map(|k| {
            let pick = |bit: usize, i: usize| if k & bit == 0 { aabb.mins[i] } else { aabb.maxs[i] };
            local * Point3::new(pick(1, 0), pick(2, 1), pick(4, 2))
        })
        .collect()
}

/// Distance from `p` to the segment `a`–`b`.
fn to_segment(p: &Point3<f64>, a: &Point3<f64>, b: &Point3<f64>) -> f64 {
    let ab = b - a;
    let len2 = ab.norm_squared();
    let t = if len2 > 0.0 { ((p - a).dot(&ab) / len2).clamp(0.0, 1.0) } else { 0.0 };
    (p - (a + ab * t)).norm()
}

impl Capsule {
    /// A tight capsule around the shape placed by `local`.
    pub fn around(shape: &dyn Shape, local: &Isometry3<f64>) -> Capsule {
        match shape.shape_type() {
            ShapeType::Ball => {
                let c = local * Point3::origin();
                return Capsule { a: c, b: c, radius: shape.as_ball().map_or(0.0, |b| b.radius) };
            }
            ShapeType::Capsule => {
                if let Some(c) = shape.as_capsule() {
                    return Capsule { a: local * c.segment.a, b: local * c.segment.b, radius: c.radius };
                }
            }
            _ => {}
        }
        let points = bounding_points(shape, local);
        let centre = Point3::from(points.iter().fold(Vector3::zeros(), |s, p| s + p.coords) / points.len().max(1) as f64);
        let far = |from: &Point3<f64>| *points.iter().max_by(|p, q| (*p - from).norm_squared().total_cmp(&(*q - from).norm_squared())).unwrap_or(from);
        let p0 = far(&centre);
        let p1 = far(&p0);
        let axis = (p1 - p0).try_normalize(1e-12).unwrap_or_else(Vector3::z);
        let (lo, hi) = points.iter().fold((f64::MAX, f64::MIN), |(lo, hi), p| {
            let t = (p - p0).dot(&axis);
            (lo.min(t), hi.max(t))
        });
        let perpendicular = points.iter().map(|p| ((p - p0) - axis * (p - p0).dot(&axis)).norm()).fold(0.0, f64::max);
        // Pull the ends in by a share of the radius (a capsule's caps reach past its segment) and
        // keep the smallest capsule by volume.
        let mut best: Option<(f64, Capsule)> = None;
        for share in [0.0, 0.5, 1.0] {
            let pull = (share * perpendicular).min(0.5 * (hi - lo));
            let (a, b) = (p0 + axis * (lo + pull), p0 + axis * (hi - pull));
            let radius = points.iter().map(|p| to_segment(p, &a, &b)).fold(0.0, f64::max);
            let volume = radius * radius * ((b - a).norm() + 4.0 / 3.0 * radius);
            if best.is_none_or(|(v, _)| volume < v) {
                best = Some((volume, Capsule { a, b, radius }));
            }
        }
        best.map_or(Capsule { a: centre, b: centre, radius: 0.0 }, |(_, c)| c)
    }

    pub fn placed(&self, pose: &Isometry3<f64>) -> (Point3<f64>, Point3<f64>) {
        (pose * self.a, pose * self.b)
    }
}

/// Squared distance between segments `p1`–`q1` and `p2`–`q2` (Ericson, Real-Time Collision Detection, 5.1.9).
pub(crate) fn segment_distance_squared(p1: &Point3<f64>, q1: &Point3<f64>, p2: &Point3<f64>, q2: &Point3<f64>) -> f64 {
    let (d1, d2, r) = (q1 - p1, q2 - p2, p1 - p2);
    let (a, e, f) = (d1.norm_squared(), d2.norm_squared(), d2.dot(&r));
    const EPS: f64 = 1e-18;
    let (s, t) = if a <= EPS && e <= EPS {
        (0.0, 0.0)
    } else if a <= EPS {
        (0.0, (f / e).clamp(0.0, 1.0))
    } else {
        let c = d1.dot(&r);
        if e <= EPS {
            ((-c / a).clamp(0.0, 1.0), 0.0)
        } else {
            let b = d1.dot(&d2);
            let denom = a * e - b * b;
            let mut s = if denom > EPS { ((b * f - c * e) / denom).clamp(0.0, 1.0) } else { 0.0 };
            let mut t = (b * s + f) / e;
            if t < 0.0 {
                t = 0.0;
                s = (-c / a).clamp(0.0, 1.0);
            } else if t > 1.0 {
                t = 1.0;
                s = ((b - c) / a).clamp(0.0, 1.0);
            }
            (s, t)
        }
    };
    ((p1 + d1 * s) - (p2 + d2 * t)).norm_squared()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::random::SplitMix64;
    use parry3d_f64::shape::SharedShape;

    /// Every hull vertex is inside its capsule, and the segment distance matches dense sampling.
    #[test]
    fn capsules_contain_their_shapes_and_segment_distances_are_exact() {
        let mut rng = SplitMix64::new(3);
        let points: Vec<Point3<f64>> = (0..60).map(|_| Point3::new(rng.range(-0.3, 0.3), rng.range(-0.05, 0.05), rng.range(-0.04, 0.04))).collect();
        let hull = SharedShape::convex_hull(&points).unwrap();
        let local = Isometry3::translation(0.1, 0.2, 0.0) * nalgebra::UnitQuaternion::from_euler_angles(0.3, 0.2, 0.1);
        let c = Capsule::around(hull.as_ref(), &local);
        for p in hull.as_convex_polyhedron().unwrap().points() {
            assert!(to_segment(&(local * p), &c.a, &c.b) <= c.radius + 1e-12);
        }
        let sphere = hull.compute_bounding_sphere(&local).radius;
        assert!(c.radius < 0.5 * sphere, "capsule radius {} vs sphere {sphere}", c.radius);
        for _ in 0..200 {
            let mut p = || Point3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0));
            let (p1, q1, p2, q2) = (p(), p(), p(), p());
            let mut best = f64::MAX;
            for i in 0..=200 {
                let x = p1 + (q1 - p1) * (i as f64 / 200.0);
                best = best.min(to_segment(&x, &p2, &q2));
            }
            let exact = segment_distance_squared(&p1, &q1, &p2, &q2).sqrt();
            assert!(exact <= best + 1e-12 && best - exact < 0.01, "{exact} vs sampled {best}");
        }
    }
}
