//! A collision body: one convex shape attached to a link or to the world, with a bounding sphere
//! for the cheap broad phase.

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

    /// The owner's world pose (identity for world bodies, whose `local` is already the world pose).
    #[inline]
    pub fn owner_pose<'k>(&self, kin: &'k Kinematics) -> Option<&'k Isometry3<f64>> {
        match self.owner {
            Owner::Link(l) => Some(&kin.link_world[l]),
            Owner::World(_) => None,
        }
    }

    #[inline]
    pub fn world_center(&self, kin: &Kinematics) -> Point3<f64> {
        match self.owner_pose(kin) {
            Some(p) => p * self.center,
            None => self.center,
        }
    }

    #[inline]
    pub fn world_pose(&self, kin: &Kinematics) -> Isometry3<f64> {
        match self.owner_pose(kin) {
            Some(p) => p * self.local,
            None => self.local,
        }
    }

    pub fn link(&self) -> Option<usize> {
        match self.owner {
            Owner::Link(l) => Some(l),
            Owner::World(_) => None,
        }
    }
}

/// Signed distance and world closest points of two bodies if they are closer than `within`
/// (bounding spheres first). `normal` is the unit normal on `a` pointing toward `b`.
pub(crate) struct Closest {
    pub distance: f64,
    pub point_a: Point3<f64>,
    pub point_b: Point3<f64>,
    pub normal: nalgebra::Vector3<f64>,
}

#[inline]
pub(crate) fn closest(a: &Body, b: &Body, kin: &Kinematics, within: f64) -> Option<Closest> {
    let gap = (a.world_center(kin) - b.world_center(kin)).norm() - a.radius - b.radius;
    if gap >= within {
        return None;
    }
    let (pa, pb) = (a.world_pose(kin), b.world_pose(kin));
    let c = parry3d_f64::query::contact(&pa, a.shape.as_ref(), &pb, b.shape.as_ref(), within).ok()??;
    (c.dist < within).then(|| Closest { distance: c.dist, point_a: c.point1, point_b: c.point2, normal: c.normal1.into_inner() })
}
