//! Analytic gradients by the chain rule through the kinematic tree.
//!
//! An objective that depends on a world point `p` fixed to a link computes `f = ∂cost/∂p` and hands
//! it to [`add_point_gradient`]; one that depends on a link's orientation computes the world-frame
//! `τ = ∂cost/∂ω` (the derivative along an infinitesimal world rotation) and calls
//! [`add_rotation_gradient`]. Both walk only the joints on the link's chain: no maps, no allocation.
//!
//! For a revolute joint with world axis `a` through point `o`, `∂p/∂q = a × (p − o)` and `∂ω/∂q = a`;
//! for a prismatic joint `∂p/∂q = a`. A mimic joint adds `multiplier ×` its term to its master's
//! variable. The root's x, y, z move every point by unit vectors and its roll, pitch, yaw turn every
//! point about the root origin around `Kinematics::root_rotation_axes`.

use nalgebra::{Point3, Vector3};

use super::fk::Kinematics;
use super::model::{JointDrive, JointKind, RobotModel};

/// Adds `scale · d` to the gradient of the variable that drives joint `joint` (mimics included).
#[inline]
pub fn add_joint_gradient(model: &RobotModel, joint: usize, d: f64, scale: f64, grad: &mut [f64]) {
    match model.joints[joint].drive {
        JointDrive::None => {}
        JointDrive::Variable { var } => grad[var] += scale * d,
        JointDrive::Mimic { var, multiplier, .. } => grad[var] += scale * multiplier * d,
    }
}

/// Adds `scale · fᵀ ∂p/∂x` for a world point `p` attached to `link`.
pub fn add_point_gradient(
    model: &RobotModel,
    kin: &Kinematics,
    link: usize,
    p: &Point3<f64>,
    f: &Vector3<f64>,
    scale: f64,
    grad: &mut [f64],
) {
    grad[0] += scale * f.x;
    grad[1] += scale * f.y;
    grad[2] += scale * f.z;
    let r = p - Point3::from(kin.root.translation.vector);
    for k in 0..3 {
        grad[3 + k] += scale * f.dot(&kin.root_rotation_axes[k].cross(&r));
    }
    for &j in &model.links[link].chain {
        let a = &kin.joint_axis_world[j];
        let d = match model.joints[j].kind {
            JointKind::Revolute | JointKind::Continuous => {
                let o = Point3::from(kin.joint_frame_world[j].translation.vector);
                f.dot(&a.cross(&(p - o)))
            }
            JointKind::Prismatic => f.dot(a),
            JointKind::Fixed => 0.0,
        };
        add_joint_gradient(model, j, d, scale, grad);
    }
}

/// Adds `scale · τᵀ ∂ω/∂x` for the orientation of `link`, `τ` in world coordinates.
pub fn add_rotation_gradient(
    model: &RobotModel,
    kin: &Kinematics,
    link: usize,
    tau: &Vector3<f64>,
    scale: f64,
    grad: &mut [f64],
) {
    for k in 0..3 {
        grad[3 + k] += scale * tau.dot(&kin.root_rotation_axes[k]);
    }
    for &j in &model.links[link].chain {
        if matches!(model.joints[j].kind, JointKind::Revolute | JointKind::Continuous) {
            add_joint_gradient(model, j, tau.dot(&kin.joint_axis_world[j]), scale, grad);
        }
    }
}
