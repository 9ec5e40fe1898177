//! Analytic gradients by the chain rule through the kinematic tree.
//!
//! An objective that depends on a world point `p` fixed to a link computes `f = ∂cost/∂p` and hands
//! it to [`add_point_gradient`]; one that depends on a link's orientation computes the world-frame
//! `τ = ∂cost/∂ω` (the derivative along an infinitesimal world rotation) and calls
//! [`add_rotation_gradient`]. Both walk only the joints on the link's chain: no maps, no allocation.
//! An objective with a force on (nearly) every link uses [`add_point_gradients`] instead: one sweep
//! from the leaves to the root, whatever the number of links.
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
pub fn add_point_gradient(model: &RobotModel, kin: &Kinematics, link: usize, p: &Point3<f64>, f: &Vector3<f64>, scale: f64, grad: &mut [f64]) {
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
pub fn add_rotation_gradient(model: &RobotModel, kin: &Kinematics, link: usize, tau: &Vector3<f64>, scale: f64, grad: &mut [f64]) {
    for k in 0..3 {
        grad[3 + k] += scale * tau.dot(&kin.root_rotation_axes[k]);
    }
    for &j in &model.links[link].chain {
        if matches!(model.joints[j].kind, JointKind::Revolute | JointKind::Continuous) {
            add_joint_gradient(model, j, tau.dot(&kin.joint_axis_world[j]), scale, grad);
        }
    }
}

/// Adds `scale · Σₗ fₗᵀ ∂pₗ/∂x` for forces `fₗ` at world points `pₗ` on many links at once.
///
/// On entry `acc[l]` holds `(Σ fₗ, Σ pₗ × fₗ)` over the forces on link `l` (zeros where there are
/// none); the sweep overwrites it. Joints are visited children-first, each adding its child link's
/// totals into its parent link, so when joint `j` is reached `(F, M)` of its child are the totals
/// over the whole subtree it moves, and its derivative is `a · (M − o × F)` (revolute, axis `a`
/// through `o`: `Σ fₗ · (a × (pₗ − o))`) or `a · F` (prismatic). The root's totals give its six
/// variables. O(links + joints), where [`add_point_gradient`] per link walks every link's chain.
pub fn add_point_gradients(model: &RobotModel, kin: &Kinematics, acc: &mut [(Vector3<f64>, Vector3<f64>)], scale: f64, grad: &mut [f64]) {
    for (i, joint) in model.joints.iter().enumerate().rev() {
        let (f, m) = acc[joint.child_link];
        if f == Vector3::zeros() && m == Vector3::zeros() {
            continue;
        }
        let a = &kin.joint_axis_world[i];
        let d = match joint.kind {
            JointKind::Revolute | JointKind::Continuous => {
                let o = kin.joint_frame_world[i].translation.vector;
                a.dot(&(m - o.cross(&f)))
            }
            JointKind::Prismatic => a.dot(&f),
            JointKind::Fixed => 0.0,
        };
        if d != 0.0 {
            add_joint_gradient(model, i, d, scale, grad);
        }
        let parent = &mut acc[joint.parent_link];
        parent.0 += f;
        parent.1 += m;
    }
    let (f, m) = acc[model.root_link];
    grad[0] += scale * f.x;
    grad[1] += scale * f.y;
    grad[2] += scale * f.z;
    let r0 = kin.root.translation.vector;
    let about_root = m - r0.cross(&f);
    for k in 0..3 {
        grad[3 + k] += scale * kin.root_rotation_axes[k].dot(&about_root);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objectives::testing::{sample_x, test_arm};

    #[test]
    fn one_sweep_equals_one_chain_walk_per_link() {
        let model = test_arm();
        let mut kin = Kinematics::new(&model);
        let x = sample_x(&model);
        kin.update(&model, &x);
        let n = model.variable_count();
        let (mut walked, mut swept) = (vec![0.0; n], vec![0.0; n]);
        let mut acc = vec![(Vector3::zeros(), Vector3::zeros()); model.links.len()];
        for (l, link_acc) in acc.iter_mut().enumerate() {
            let p = Point3::from(kin.link_world[l].translation.vector + Vector3::new(0.01 * l as f64, -0.02, 0.03));
            let f = Vector3::new(0.3 - 0.1 * l as f64, 0.2, -0.5 + 0.05 * l as f64);
            add_point_gradient(&model, &kin, l, &p, &f, 1.7, &mut walked);
            *link_acc = (f, p.coords.cross(&f));
        }
        add_point_gradients(&model, &kin, &mut acc, 1.7, &mut swept);
        for v in 0..n {
            assert!((walked[v] - swept[v]).abs() < 1e-12 * (1.0 + walked[v].abs()), "variable {v}: {walked:?} vs {swept:?}");
        }
    }
}
