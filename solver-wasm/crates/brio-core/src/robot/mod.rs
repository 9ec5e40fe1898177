//! The robot: URDF parsing, the flat kinematic model, forward kinematics and its Jacobians.

mod fk;
mod info;
mod jacobian;
mod model;
mod urdf;
mod urdf_errors;
mod xml_scan;

pub use fk::Kinematics;
pub use info::{JointInfo, RobotInfo};
pub use jacobian::{add_joint_gradient, add_point_gradient, add_point_gradients, add_rotation_gradient};
pub use model::{CollisionGeometry, JointDrive, JointKind, RobotModel, ROOT_VARS};
