//! Orientation Match, Joint Match and Distance Match (Position Match has its own file).

use nalgebra::UnitQuaternion;

use super::goal::{Rotation, Scalar};
use super::rotation::rotation_error;
use super::targets::{joint_target_cost, link_distance_cost};
use super::Objective;
use crate::eval::EvalContext;
use crate::loss::spatial_groove;
use crate::robot::add_rotation_gradient;

/// `cost = groove_spatial(θ²)` where `θ` is the angle (rad) between the link's world orientation
/// and the Rotation goal `[x, y, z, w]` (identity until a goal is set).
#[derive(Debug)]
pub struct OrientationMatch {
    link: usize,
    goal: UnitQuaternion<f64>,
}

impl OrientationMatch {
    pub fn new(link: usize) -> Self {
        OrientationMatch { link, goal: UnitQuaternion::identity() }
    }
}

impl Objective for OrientationMatch {
    type Goal = Rotation;

    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        let r = rotation_error(&ctx.kin.link_world[self.link].rotation, &self.goal);
        let (cost, slope) = spatial_groove(r.norm_squared());
        add_rotation_gradient(ctx.model, ctx.kin, self.link, &(r * (2.0 * slope)), scale, grad);
        cost
    }

    fn set_goal(&mut self, Rotation(goal): Rotation) {
        self.goal = goal;
    }
}

/// `cost = groove_joint((q − goal)²)` for the joint's value `q` (a mimic joint's value follows its
/// master, so matching a mimic moves the master). Scalar goal, radians or metres; 0 by default.
#[derive(Debug)]
pub struct JointMatch {
    joint: usize,
    goal: f64,
}

impl JointMatch {
    pub fn new(joint: usize) -> Self {
        JointMatch { joint, goal: 0.0 }
    }
}

impl Objective for JointMatch {
    type Goal = Scalar;

    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        joint_target_cost(ctx, self.joint, self.goal, scale, grad)
    }

    fn set_goal(&mut self, Scalar(goal): Scalar) {
        self.goal = goal;
    }
}

/// `cost = groove_spatial((‖p₁ − p₂‖ − goal)²)`: keeps two link origins `goal` metres apart
/// (Scalar goal, 0 by default).
#[derive(Debug)]
pub struct DistanceMatch {
    link1: usize,
    link2: usize,
    goal: f64,
}

impl DistanceMatch {
    pub fn new(link1: usize, link2: usize) -> Self {
        DistanceMatch { link1, link2, goal: 0.0 }
    }
}

impl Objective for DistanceMatch {
    type Goal = Scalar;

    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        link_distance_cost(ctx, self.link1, self.link2, self.goal, scale, grad)
    }

    fn set_goal(&mut self, Scalar(goal): Scalar) {
        self.goal = goal;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objectives::testing::{assert_gradient_matches_random, cost_at, test_arm};
    use crate::robot::Kinematics;

    #[test]
    fn orientation_match_is_zero_at_goal_and_grows_away() {
        let model = test_arm();
        let hand = model.link_index("hand").unwrap();
        let x = vec![0.0; model.variable_count()];
        let at = Kinematics::new(&model).link_world[hand].rotation;
        let mut obj = OrientationMatch::new(hand);
        obj.goal = at;
        assert!(cost_at(&model, &obj, &x) < 1e-15);
        let mut last = 0.0;
        for angle in [0.1, 0.3, 0.9] {
            obj.goal = UnitQuaternion::from_euler_angles(angle, 0.0, 0.0) * at;
            let c = cost_at(&model, &obj, &x);
            assert!(c > last, "{angle}: {c}");
            last = c;
        }
        obj.set_goal(Rotation(crate::goals::unit_quaternion_unchecked([0.1, 0.7, -0.2, 0.5])));
        assert_gradient_matches_random(&model, &obj);
    }

    #[test]
    fn joint_match_is_zero_at_goal_grows_away_and_moves_mimic_masters() {
        let model = test_arm();
        let knuckle = model.movable_joint_index("finger_joint").unwrap();
        let mut obj = JointMatch::new(knuckle);
        let x = vec![0.0; model.variable_count()];
        let q = Kinematics::new(&model).joint_values[knuckle];
        obj.set_goal(Scalar(q));
        assert!(cost_at(&model, &obj, &x) < 1e-15);
        obj.set_goal(Scalar(q + 0.2));
        let c1 = cost_at(&model, &obj, &x);
        obj.set_goal(Scalar(q + 0.4));
        assert!(cost_at(&model, &obj, &x) > c1 && c1 > 0.0);
        assert_gradient_matches_random(&model, &obj);
    }

    #[test]
    fn distance_match_is_zero_at_goal_and_grows_away() {
        let model = test_arm();
        let (a, b) = (model.link_index("upper").unwrap(), model.link_index("tip").unwrap());
        let kin = Kinematics::new(&model);
        let d = (kin.link_position(a) - kin.link_position(b)).norm();
        let x = vec![0.0; model.variable_count()];
        let mut obj = DistanceMatch::new(a, b);
        obj.set_goal(Scalar(d));
        assert!(cost_at(&model, &obj, &x) < 1e-15);
        obj.set_goal(Scalar(d + 0.05));
        let c1 = cost_at(&model, &obj, &x);
        obj.set_goal(Scalar(d - 0.1));
        assert!(cost_at(&model, &obj, &x) > c1 && c1 > 0.0);
        obj.set_goal(Scalar(0.2));
        assert_gradient_matches_random(&model, &obj);
    }
}
