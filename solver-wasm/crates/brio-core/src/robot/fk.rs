//! Forward kinematics on flat arrays, computed once per evaluation and shared by every objective.

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};

use super::model::{JointKind, RobotModel, ROOT_VARS};

/// The pose of every link for one variable vector, plus what gradients need: each movable joint's
/// world axis and origin, and the world axes of the root's roll, pitch and yaw variables.
#[derive(Debug, Clone)]
pub struct Kinematics {
    /// Value of every joint (mimics included, fixed joints 0), indexed like `RobotModel::joints`.
    pub joint_values: Vec<f64>,
    /// World pose of every link, indexed like `RobotModel::links`.
    pub link_world: Vec<Isometry3<f64>>,
    /// World pose of every joint's frame before its own motion (parent pose × origin).
    pub joint_frame_world: Vec<Isometry3<f64>>,
    /// World unit axis of every joint.
    pub joint_axis_world: Vec<Vector3<f64>>,
    /// Root pose from the six root variables.
    pub root: Isometry3<f64>,
    /// World axes about which roll, pitch and yaw turn the root (URDF order: R = Rz·Ry·Rx).
    pub root_rotation_axes: [Vector3<f64>; 3],
}

impl Kinematics {
    /// Kinematics at the zero vector.
    pub fn new(model: &RobotModel) -> Kinematics {
        let mut k = Kinematics {
            joint_values: vec![0.0; model.joints.len()],
            link_world: vec![Isometry3::identity(); model.links.len()],
            joint_frame_world: vec![Isometry3::identity(); model.joints.len()],
            joint_axis_world: vec![Vector3::x(); model.joints.len()],
            root: Isometry3::identity(),
            root_rotation_axes: [Vector3::x(), Vector3::y(), Vector3::z()],
        };
        k.update(model, &vec![0.0; model.variable_count()]);
        k
    }

    /// Recomputes every pose for variable vector `x` (length `model.variable_count()`).
    pub fn update(&mut self, model: &RobotModel, x: &[f64]) {
        let (roll, pitch, yaw) = (x[3], x[4], x[5]);
        let rz = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw);
        let ry = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), pitch);
        self.root = Isometry3::from_parts(Translation3::new(x[0], x[1], x[2]), UnitQuaternion::from_euler_angles(roll, pitch, yaw));
        self.root_rotation_axes = [(rz * ry) * Vector3::x(), rz * Vector3::y(), Vector3::z()];
        self.link_world[model.root_link] = self.root;
        for (i, j) in model.joints.iter().enumerate() {
            let q = model.joint_value(i, x);
            self.joint_values[i] = q;
            let frame = self.link_world[j.parent_link] * j.origin;
            self.joint_frame_world[i] = frame;
            self.joint_axis_world[i] = frame.rotation * j.axis.into_inner();
            self.link_world[j.child_link] = match j.kind {
                JointKind::Revolute | JointKind::Continuous => {
                    let turn = UnitQuaternion::from_axis_angle(&j.axis, q);
                    Isometry3::from_parts(frame.translation, frame.rotation * turn)
                }
                JointKind::Prismatic => {
                    Isometry3::from_parts(Translation3::from(frame.translation.vector + frame.rotation * (j.axis.into_inner() * q)), frame.rotation)
                }
                JointKind::Fixed => frame,
            };
        }
    }

    /// World position of `link`'s origin.
    pub fn link_position(&self, link: usize) -> Point3<f64> {
        Point3::from(self.link_world[link].translation.vector)
    }

    /// Value of every actuated joint, in `RobotModel::joint_names` order.
    pub fn actuated_values(&self, model: &RobotModel, x: &[f64]) -> Vec<f64> {
        x[ROOT_VARS..ROOT_VARS + model.actuated.len()].to_vec()
    }
}
