//! The kinematic model: flat arrays of links and joints, with every name resolved to an index.

use nalgebra::{Isometry3, Point3, Unit, Vector3};
use serde::Serialize;

/// How a joint moves. JSON: `"revolute"`, `"continuous"`, `"prismatic"`, `"fixed"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "typescript", derive(tsify::Tsify))]
#[serde(rename_all = "lowercase")]
pub enum JointKind {
    /// Rotates about its axis between finite limits.
    Revolute,
    /// Rotates about its axis without limits.
    Continuous,
    /// Slides along its axis between finite limits.
    Prismatic,
    /// Does not move.
    Fixed,
}

impl JointKind {
    pub fn is_movable(self) -> bool {
        self != JointKind::Fixed
    }
}

/// What sets a joint's value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum JointDrive {
    /// A fixed joint: always 0.
    None,
    /// An actuated joint: the value is optimisation variable `var`.
    Variable { var: usize },
    /// A mimic joint (chains resolved): `multiplier * x[var] + offset`.
    Mimic { var: usize, multiplier: f64, offset: f64 },
}

/// One URDF joint.
#[derive(Debug, Clone)]
pub struct Joint {
    pub name: String,
    pub kind: JointKind,
    pub parent_link: usize,
    pub child_link: usize,
    /// Transform from the parent link frame to the joint frame at value 0.
    pub origin: Isometry3<f64>,
    /// Unit axis in the joint frame.
    pub axis: Unit<Vector3<f64>>,
    /// Position limits (radians or metres); infinite for continuous joints.
    pub lower: f64,
    pub upper: f64,
    /// Velocity limit (rad/s or m/s); infinite when the URDF gives none (or 0).
    pub max_velocity: f64,
    pub drive: JointDrive,
}

/// A collision primitive attached to a link, in the link frame. Cylinders and capsules run along Z.
#[derive(Debug, Clone, PartialEq)]
pub enum CollisionGeometry {
    /// Full edge lengths.
    Box {
        size: [f64; 3],
    },
    Sphere {
        radius: f64,
    },
    /// `length` is the full height along Z.
    Cylinder {
        radius: f64,
        length: f64,
    },
    /// `length` is the height of the straight part along Z (URDF convention).
    Capsule {
        radius: f64,
        length: f64,
    },
    /// A mesh reference we cannot load in the solver; kept so callers can report it.
    Mesh {
        filename: String,
    },
}

/// One collision element of a link.
#[derive(Debug, Clone)]
pub struct LinkCollision {
    pub origin: Isometry3<f64>,
    pub geometry: CollisionGeometry,
}

/// One URDF link.
#[derive(Debug, Clone)]
pub struct Link {
    pub name: String,
    /// The joint whose child this link is; `None` for the root.
    pub parent_joint: Option<usize>,
    /// Movable joints from the root down to this link, in order. A link's pose depends on
    /// exactly these joints (and the root variables).
    pub chain: Vec<usize>,
    /// Mass (kg) and centre of mass in the link frame, from `<inertial>`; mass 0 if absent.
    pub mass: f64,
    pub center_of_mass: Point3<f64>,
    pub collisions: Vec<LinkCollision>,
}

/// Number of root (base) variables at the start of the variable vector: x, y, z, roll, pitch, yaw.
pub const ROOT_VARS: usize = 6;

/// A robot, as the solver sees it.
///
/// The optimisation vector is `[x, y, z, roll, pitch, yaw, q_0 … q_{n-1}]`, where the `q` are the
/// actuated (non-mimic, movable) joints in URDF order: [`RobotModel::joint_names`].
#[derive(Debug, Clone)]
pub struct RobotModel {
    pub name: String,
    pub links: Vec<Link>,
    /// Joints sorted so that a joint's parent link is placed before it is used.
    pub joints: Vec<Joint>,
    pub root_link: usize,
    /// For each actuated joint (variable `ROOT_VARS + i`), its index in `joints`.
    pub actuated: Vec<usize>,
}

impl RobotModel {
    /// Names of the actuated joints, in variable order.
    pub fn joint_names(&self) -> Vec<String> {
        self.actuated.iter().map(|&j| self.joints[j].name.clone()).collect()
    }

    pub fn link_names(&self) -> Vec<String> {
        self.links.iter().map(|l| l.name.clone()).collect()
    }

    /// Total number of optimisation variables (root + actuated joints).
    pub fn variable_count(&self) -> usize {
        ROOT_VARS + self.actuated.len()
    }

    /// Index of the link called `name`, or an error listing the closest names.
    pub fn link_index(&self, name: &str) -> Result<usize, crate::SolverError> {
        self.links.iter().position(|l| l.name == name).ok_or_else(|| crate::SolverError::UnknownLink {
            name: name.to_string(),
            closest: crate::error::closest_names(name, self.links.iter().map(|l| l.name.as_str()), 3),
        })
    }

    /// Index (into `joints`) of the movable joint called `name`, or an error listing the closest.
    pub fn movable_joint_index(&self, name: &str) -> Result<usize, crate::SolverError> {
        self.joints.iter().position(|j| j.name == name && j.kind.is_movable()).ok_or_else(|| crate::SolverError::UnknownJoint {
            name: name.to_string(),
            closest: crate::error::closest_names(name, self.joints.iter().filter(|j| j.kind.is_movable()).map(|j| j.name.as_str()), 3),
        })
    }

    /// Position limits of variable `var` (root variables are unbounded here; root bounds apply later).
    pub fn variable_limits(&self, var: usize) -> (f64, f64) {
        if var < ROOT_VARS {
            (f64::NEG_INFINITY, f64::INFINITY)
        } else {
            let j = &self.joints[self.actuated[var - ROOT_VARS]];
            (j.lower, j.upper)
        }
    }

    /// Velocity limit of variable `var` (infinite for the root).
    pub fn variable_max_velocity(&self, var: usize) -> f64 {
        if var < ROOT_VARS {
            f64::INFINITY
        } else {
            self.joints[self.actuated[var - ROOT_VARS]].max_velocity
        }
    }

    /// The value of joint `joint` (mimics and fixed joints included) for variable vector `x`.
    #[inline]
    pub fn joint_value(&self, joint: usize, x: &[f64]) -> f64 {
        match self.joints[joint].drive {
            JointDrive::None => 0.0,
            JointDrive::Variable { var } => x[var],
            JointDrive::Mimic { var, multiplier, offset } => multiplier * x[var] + offset,
        }
    }

    /// True if the link's pose depends on joint `joint`.
    pub fn link_depends_on(&self, link: usize, joint: usize) -> bool {
        self.links[link].chain.contains(&joint)
    }
}
