//! A collision body: one convex shape attached to a link or to the world, with a bounding sphere
//! for the cheap broad phase, and its placement for one evaluation.

use nalgebra::{Isometry3, Point3};
use parry3d_f64::shape::SharedShape;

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
}

impl std::fmt::Debug for Body {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Body").field("owner", &self.owner).field("local", &self.local).field("radius", &self.radius).finish()
    }
}

impl Body {
    pub fn new(owner: Owner, local: Isometry3<f64>, shape: SharedShape) -> Body {
        let sphere = shape.compute_bounding_sphere(&local);
        Body { owner, local, shape, center: sphere.center, radius: sphere.radius }
    }

    /// Where the body is for kinematics `kin` (world bodies: where they always are).
    #[inline]
    pub fn place(&self, kin: &Kinematics) -> Placed {
        match self.owner {
            Owner::Link(l) => {
                let owner = &kin.link_world[l];
                Placed { pose: owner * self.local, center: owner * self.center }
            }
            Owner::World(_) => Placed { pose: self.local, center: self.center },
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
}

/// Signed distance and world closest points of two placed bodies if they are closer than `within`
/// (bounding spheres first). `normal` is the unit normal on `a` pointing toward `b`.
pub(crate) struct Closest {
    pub distance: f64,
    pub point_a: Point3<f64>,
    pub point_b: Point3<f64>,
    pub normal: nalgebra::Vector3<f64>,
}

#[inline]
pub(crate) fn closest(a: &Body, pa: &Placed, b: &Body, pb: &Placed, within: f64) -> Option<Closest> {
    let reach = within + a.radius + b.radius;
    if (pa.center - pb.center).norm_squared() >= reach * reach {
        return None;
    }
    let c = parry3d_f64::query::contact(&pa.pose, a.shape.as_ref(), &pb.pose, b.shape.as_ref(), within).ok()??;
    (c.dist < within).then(|| Closest { distance: c.dist, point_a: c.point1, point_b: c.point2, normal: c.normal1.into_inner() })
}
