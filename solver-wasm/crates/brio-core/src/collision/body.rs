//! A collision body: one convex shape attached to a link or to the world, with a bounding sphere
//! for the cheap broad phase, and its placement for one evaluation.

use nalgebra::{Isometry3, Point3};
use parry3d_f64::shape::SharedShape;

use std::sync::Arc;

use parry3d_f64::query::details::contact_support_map_support_map;
use parry3d_f64::shape::SupportMap;

use super::capsule::{segment_distance_squared, Capsule};
use super::hull::HillHull;
use crate::robot::Kinematics;

/// What a body moves with.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Owner {
    Link(usize),
    World(usize),
}

#[derive(Clone)]
pub(crate) struct Body {
    pub owner: Owner,
    /// The shape's placement in its owner's frame (shape pose × axis-convention offset).
    pub local: Isometry3<f64>,
    pub shape: SharedShape,
    /// Bounding sphere in the owner's frame.
    pub center: Point3<f64>,
    pub radius: f64,
    /// Bounding capsule in the owner's frame (the tighter second test).
    pub capsule: Capsule,
    /// A convex hull's hill-climbing support map (see `hull.rs`).
    hull: Option<Arc<HillHull>>,
}

impl std::fmt::Debug for Body {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Body").field("owner", &self.owner).field("local", &self.local).field("radius", &self.radius).finish()
    }
}

impl Body {
    pub fn new(owner: Owner, local: Isometry3<f64>, shape: SharedShape) -> Body {
        let sphere = shape.compute_bounding_sphere(&local);
        let capsule = Capsule::around(shape.as_ref(), &local);
        let hull = shape.as_convex_polyhedron().map(|h| Arc::new(HillHull::new(h)));
        Body { owner, local, shape, center: sphere.center, radius: sphere.radius, capsule, hull }
    }

    /// Where the body is for kinematics `kin` (world bodies: where they always are).
    #[inline]
    pub fn place(&self, kin: &Kinematics) -> Placed {
        match self.owner {
            Owner::Link(l) => {
                let owner = &kin.link_world[l];
                let (a, b) = self.capsule.placed(owner);
                Placed { pose: owner * self.local, center: owner * self.center, segment: [a, b] }
            }
            Owner::World(_) => Placed { pose: self.local, center: self.center, segment: [self.capsule.a, self.capsule.b] },
        }
    }

    fn support_map(&self) -> Option<&dyn SupportMap> {
        match &self.hull {
            Some(h) => Some(h.as_ref()),
            None => self.shape.as_support_map(),
        }
    }

    pub fn link(&self) -> Option<usize> {
        match self.owner {
            Owner::Link(l) => Some(l),
            Owner::World(_) => None,
        }
    }
}

/// A body's world pose and bounding-sphere centre for one evaluation.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Placed {
    pub pose: Isometry3<f64>,
    pub center: Point3<f64>,
    /// The bounding capsule's segment, world frame.
    pub segment: [Point3<f64>; 2],
}

/// Signed distance and world closest points of two placed bodies if they are closer than `within`
/// (bounding spheres, then bounding capsules first). `normal` is the unit normal on `a` pointing toward `b`.
pub(crate) struct Closest {
    pub distance: f64,
    pub point_a: Point3<f64>,
    pub point_b: Point3<f64>,
    pub normal: nalgebra::Vector3<f64>,
}

/// How close two bodies came, as far as it was worth finding out.
pub(crate) enum Approach {
    /// Closer than the distance asked about.
    Close(Closest),
    /// At least this far apart (never less than the distance asked about).
    Apart(f64),
}

#[inline]
pub(crate) fn closest(a: &Body, pa: &Placed, b: &Body, pb: &Placed, within: f64) -> Option<Closest> {
    if !spheres_within(a, pa, b, pb, within) {
        return None;
    }
    match approach(a, pa, b, pb, within, 0.0) {
        Approach::Close(c) => Some(c),
        Approach::Apart(_) => None,
    }
}

/// Whether the bounding spheres are closer than `within` (the cheapest test, first on every pair).
#[inline]
pub(crate) fn spheres_within(a: &Body, pa: &Placed, b: &Body, pb: &Placed, within: f64) -> bool {
    let reach = within + a.radius + b.radius;
    (pa.center - pb.center).norm_squared() < reach * reach
}

/// The bounding capsules, then the exact query, for bodies whose spheres are within reach. Up to
/// `within + lookahead` apart the exact query runs to the end and tells how far apart the bodies
/// are (the same answer, to the bit, for those closer than `within`: GJK only stops early beyond
/// its prediction distance); beyond, `Apart` carries the bound that decided it.
pub(crate) fn approach(a: &Body, pa: &Placed, b: &Body, pb: &Placed, within: f64, lookahead: f64) -> Approach {
    let reach = within + a.capsule.radius + b.capsule.radius;
    let axes = segment_distance_squared(&pa.segment[0], &pa.segment[1], &pb.segment[0], &pb.segment[1]);
    if axes >= reach * reach {
        return Approach::Apart(axes.sqrt() - a.capsule.radius - b.capsule.radius);
    }
    let prediction = within + lookahead;
    let contact = if a.hull.is_none() && b.hull.is_none() {
        parry3d_f64::query::contact(&pa.pose, a.shape.as_ref(), &pb.pose, b.shape.as_ref(), prediction).ok().flatten()
    } else {
        // A hull on either side: GJK/EPA with the hill-climbing support map.
        match (a.support_map(), b.support_map()) {
            (Some(sa), Some(sb)) => contact_support_map_support_map(&pa.pose.inv_mul(&pb.pose), sa, sb, prediction).map(|mut c| {
                c.transform_by_mut(&pa.pose, &pb.pose);
                c
            }),
            _ => None,
        }
    };
    match contact {
        Some(c) if c.dist < within => Approach::Close(Closest { distance: c.dist, point_a: c.point1, point_b: c.point2, normal: c.normal1.into_inner() }),
        Some(c) => Approach::Apart(c.dist),
        None => Approach::Apart(prediction),
    }
}
