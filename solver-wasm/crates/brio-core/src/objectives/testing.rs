//! Test helpers: a small arm with every joint type, and the finite-difference gradient checker.
//! Finite differences are used only here, never by the solver.

use super::{EvalContext, Objective};
use crate::robot::{Kinematics, RobotModel};
use crate::state::History;

/// Central-difference step for gradient checks.
const FD_STEP: f64 = 1e-6;

/// An arm with revolute, prismatic, continuous, fixed and chained mimic joints.
pub(crate) const TEST_ARM_URDF: &str = r#"<?xml version="1.0"?>
<robot name="test_arm">
  <link name="base"><inertial><origin xyz="0 0 0.05"/><mass value="2"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <collision><geometry><cylinder radius="0.08" length="0.1"/></geometry></collision></link>
  <link name="upper"><inertial><origin xyz="0 0 0.15"/><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <collision><origin xyz="0 0 0.15"/><geometry><capsule radius="0.04" length="0.2"/></geometry></collision></link>
  <link name="fore"><collision><origin xyz="0.1 0 0"/><geometry><box size="0.2 0.05 0.05"/></geometry></collision></link>
  <link name="carriage"/>
  <link name="hand"><collision><geometry><sphere radius="0.03"/></geometry></collision></link>
  <link name="knuckle"/>
  <link name="finger"/>
  <link name="tip"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-1.57" upper="1.57" velocity="2" effort="1"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/>
    <origin xyz="0 0 0.3" rpy="0.1 0.2 0.3"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" velocity="2" effort="1"/></joint>
  <joint name="slide" type="prismatic"><parent link="fore"/><child link="carriage"/>
    <origin xyz="0.2 0 0"/><axis xyz="1 0 0"/><limit lower="0" upper="0.2" velocity="0.5" effort="1"/></joint>
  <joint name="wrist" type="continuous"><parent link="carriage"/><child link="hand"/>
    <origin xyz="0.05 0 0" rpy="0 1.0 0"/><axis xyz="0 0 1"/></joint>
  <joint name="knuckle_joint" type="revolute"><parent link="hand"/><child link="knuckle"/>
    <origin xyz="0 0 0.05"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" velocity="1" effort="1"/>
    <mimic joint="shoulder" multiplier="0.5" offset="0.1"/></joint>
  <joint name="finger_joint" type="revolute"><parent link="knuckle"/><child link="finger"/>
    <origin xyz="0 0 0.03"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" velocity="1" effort="1"/>
    <mimic joint="knuckle_joint" multiplier="2"/></joint>
  <joint name="tip_joint" type="fixed"><parent link="finger"/><child link="tip"/><origin xyz="0 0 0.04"/></joint>
</robot>"#;

pub(crate) fn test_arm() -> RobotModel {
    RobotModel::from_urdf_str(TEST_ARM_URDF).expect("the test arm parses")
}

/// A variable vector that exercises every joint and every root variable.
pub(crate) fn sample_x(model: &RobotModel) -> Vec<f64> {
    (0..model.variable_count()).map(|i| 0.05 + 0.13 * ((i * 7 % 5) as f64) - 0.2 * ((i % 2) as f64)).collect()
}

pub(crate) fn cost_with_history(model: &RobotModel, obj: &dyn Objective, x: &[f64], prev: &[f64], dt: f64) -> f64 {
    let history = History::with_previous(prev.to_vec(), dt);
    eval(model, obj, x, &history, &mut vec![0.0; x.len()])
}

pub(crate) fn cost_at(model: &RobotModel, obj: &dyn Objective, x: &[f64]) -> f64 {
    eval(model, obj, x, &History::default(), &mut vec![0.0; x.len()])
}

fn eval(model: &RobotModel, obj: &dyn Objective, x: &[f64], history: &History, grad: &mut [f64]) -> f64 {
    let mut kin = Kinematics::new(model);
    kin.update(model, x);
    let ctx = EvalContext { model, kin: &kin, x, history, time: 0.7 };
    obj.evaluate(&ctx, 1.0, grad)
}

fn check(model: &RobotModel, obj: &dyn Objective, x: &[f64], history: &History) {
    let mut analytic = vec![0.0; x.len()];
    eval(model, obj, x, history, &mut analytic);
    for i in 0..x.len() {
        let (mut hi, mut lo) = (x.to_vec(), x.to_vec());
        hi[i] += FD_STEP;
        lo[i] -= FD_STEP;
        let mut scratch = vec![0.0; x.len()];
        let fd = (eval(model, obj, &hi, history, &mut scratch) - eval(model, obj, &lo, history, &mut scratch)) / (2.0 * FD_STEP);
        let tol = 1e-5 * (1.0 + fd.abs());
        assert!((fd - analytic[i]).abs() < tol, "variable {i}: analytic {} vs finite difference {fd}", analytic[i]);
    }
}

/// Asserts the analytic gradient equals central finite differences at [`sample_x`].
pub(crate) fn assert_gradient_matches(model: &RobotModel, obj: &dyn Objective) {
    check(model, obj, &sample_x(model), &History::default());
}

pub(crate) fn assert_gradient_matches_at(model: &RobotModel, obj: &dyn Objective, x: &[f64]) {
    check(model, obj, x, &History::default());
}

/// As [`assert_gradient_matches`], with three previous frames in the history.
pub(crate) fn assert_gradient_matches_with_history(model: &RobotModel, obj: &dyn Objective) {
    let x = sample_x(model);
    let mut history = History::default();
    for k in 1..=3 {
        let prev: Vec<f64> = x.iter().enumerate().map(|(i, v)| v - 0.01 * (k as f64) * (1.0 + (i % 3) as f64)).collect();
        history.push_oldest(prev, 1.0 / 60.0 + 0.002 * k as f64);
    }
    check(model, obj, &x, &history);
}
