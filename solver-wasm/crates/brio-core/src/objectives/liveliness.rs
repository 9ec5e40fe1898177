//! The four Liveliness properties: smooth, seeded noise motion (see [`crate::noise`]).
//!
//! Each asks the frame being solved to move, relative to the previous solved frame, by the change
//! of the noise since then: `target = previous + amplitude · (n(t) − n(t − Δt))`. Followed exactly,
//! the quantity traces `start + amplitude · n(t)`: a smooth wander of about ±amplitude with most
//! of its power near `frequency` cycles per second. Other objectives (a Position Match, say) pull
//! it back, so liveliness reads as motion around whatever else the robot is doing. Note that with a
//! zero amplitude the target is the previous frame, i.e. a mild damping. Without a previous frame
//! the cost is 0. The noise seed is `SolveOptions.seed` mixed with the objective's name.

use nalgebra::Vector3;

use super::rotation::{from_rotation_vector, rotation_error};
use super::{joint_target_cost, link_distance_cost, EvalContext, Objective};
use crate::goals::{Goal, GoalType};
use crate::loss::spatial_groove;
use crate::noise::TimeNoise;
use crate::robot::{add_point_gradient, add_rotation_gradient};

fn increment3(noise: &[TimeNoise; 3], ctx: &EvalContext<'_>) -> Vector3<f64> {
    let dt = ctx.history.step(0);
    Vector3::new(noise[0].increment(ctx.time, dt), noise[1].increment(ctx.time, dt), noise[2].increment(ctx.time, dt))
}

/// Size goal (per-axis amplitude, m): `cost = groove_spatial(‖p − (p⁻ + a ⊙ Δn)‖²)` for the link origin.
#[derive(Debug)]
pub struct PositionLiveliness {
    link: usize,
    noise: [TimeNoise; 3],
    amplitude: Vector3<f64>,
}

impl PositionLiveliness {
    pub fn new(link: usize, frequency: f64, seed: u64) -> Self {
        PositionLiveliness { link, noise: TimeNoise::channels(seed, frequency), amplitude: Vector3::zeros() }
    }
}

impl Objective for PositionLiveliness {
    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        let Some(prev) = ctx.history.previous_link_position(0, self.link) else { return 0.0 };
        let target = prev.coords + self.amplitude.component_mul(&increment3(&self.noise, ctx));
        let p = ctx.kin.link_position(self.link);
        let e = p.coords - target;
        let (cost, slope) = spatial_groove(e.norm_squared());
        add_point_gradient(ctx.model, ctx.kin, self.link, &p, &(e * (2.0 * slope)), scale, grad);
        cost
    }

    fn goal_type(&self) -> Option<GoalType> {
        Some(GoalType::Size)
    }

    fn set_goal(&mut self, goal: &Goal) {
        if let Goal::Size { value } = goal {
            self.amplitude = Vector3::from(*value);
        }
    }
}

/// Size goal (per-axis amplitude, rad, world axes): the target orientation is the previous one
/// turned by the rotation vector `a ⊙ Δn`; `cost = groove_spatial(θ²)` of the angle to it.
#[derive(Debug)]
pub struct OrientationLiveliness {
    link: usize,
    noise: [TimeNoise; 3],
    amplitude: Vector3<f64>,
}

impl OrientationLiveliness {
    pub fn new(link: usize, frequency: f64, seed: u64) -> Self {
        OrientationLiveliness { link, noise: TimeNoise::channels(seed, frequency), amplitude: Vector3::zeros() }
    }
}

impl Objective for OrientationLiveliness {
    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        let Some(prev) = ctx.history.previous_links(0).and_then(|l| l.get(self.link)) else { return 0.0 };
        let target = from_rotation_vector(&self.amplitude.component_mul(&increment3(&self.noise, ctx))) * prev.rotation;
        let r = rotation_error(&ctx.kin.link_world[self.link].rotation, &target);
        let (cost, slope) = spatial_groove(r.norm_squared());
        add_rotation_gradient(ctx.model, ctx.kin, self.link, &(r * (2.0 * slope)), scale, grad);
        cost
    }

    fn goal_type(&self) -> Option<GoalType> {
        Some(GoalType::Size)
    }

    fn set_goal(&mut self, goal: &Goal) {
        if let Goal::Size { value } = goal {
            self.amplitude = Vector3::from(*value);
        }
    }
}

/// Scalar goal (amplitude, rad or m): `cost = groove_joint((q − (q⁻ + a · Δn))²)`.
#[derive(Debug)]
pub struct JointLiveliness {
    joint: usize,
    noise: TimeNoise,
    amplitude: f64,
}

impl JointLiveliness {
    pub fn new(joint: usize, frequency: f64, seed: u64) -> Self {
        JointLiveliness { joint, noise: TimeNoise::channels::<1>(seed, frequency)[0], amplitude: 0.0 }
    }
}

impl Objective for JointLiveliness {
    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        let Some(prev) = ctx.history.previous(0) else { return 0.0 };
        let target = ctx.model.joint_value(self.joint, prev) + self.amplitude * self.noise.increment(ctx.time, ctx.history.step(0));
        joint_target_cost(ctx, self.joint, target, scale, grad)
    }

    fn goal_type(&self) -> Option<GoalType> {
        Some(GoalType::Scalar)
    }

    fn set_goal(&mut self, goal: &Goal) {
        if let Goal::Scalar { value } = goal {
            self.amplitude = *value;
        }
    }
}

/// Scalar goal (amplitude, m): the distance `d = ‖p₁ − p₂‖` between two link origins wanders:
/// `cost = groove_spatial((d − (d⁻ + a · Δn))²)`.
#[derive(Debug)]
pub struct RelativeMotionLiveliness {
    link1: usize,
    link2: usize,
    noise: TimeNoise,
    amplitude: f64,
}

impl RelativeMotionLiveliness {
    pub fn new(link1: usize, link2: usize, frequency: f64, seed: u64) -> Self {
        RelativeMotionLiveliness { link1, link2, noise: TimeNoise::channels::<1>(seed, frequency)[0], amplitude: 0.0 }
    }
}

impl Objective for RelativeMotionLiveliness {
    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        let h = ctx.history;
        let (Some(a), Some(b)) = (h.previous_link_position(0, self.link1), h.previous_link_position(0, self.link2)) else {
            return 0.0;
        };
        let target = (a - b).norm() + self.amplitude * self.noise.increment(ctx.time, h.step(0));
        link_distance_cost(ctx, self.link1, self.link2, target, scale, grad)
    }

    fn goal_type(&self) -> Option<GoalType> {
        Some(GoalType::Scalar)
    }

    fn set_goal(&mut self, goal: &Goal) {
        if let Goal::Scalar { value } = goal {
            self.amplitude = *value;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objectives::testing::{assert_gradient_matches_random, cost_with_history, test_arm};

    fn objectives(model: &crate::robot::RobotModel) -> Vec<Box<dyn Objective>> {
        let (hand, upper) = (model.link_index("hand").unwrap(), model.link_index("upper").unwrap());
        let elbow = model.movable_joint_index("elbow").unwrap();
        let mut p = PositionLiveliness::new(hand, 1.3, 11);
        p.set_goal(&Goal::Size { value: [0.05, 0.02, 0.03] });
        let mut o = OrientationLiveliness::new(hand, 0.8, 12);
        o.set_goal(&Goal::Size { value: [0.2, 0.1, 0.3] });
        let mut j = JointLiveliness::new(elbow, 2.0, 13);
        j.set_goal(&Goal::Scalar { value: 0.3 });
        let mut r = RelativeMotionLiveliness::new(hand, upper, 1.0, 14);
        r.set_goal(&Goal::Scalar { value: 0.05 });
        vec![Box::new(p), Box::new(o), Box::new(j), Box::new(r)]
    }

    #[test]
    fn analytic_gradients_match_finite_differences() {
        let model = test_arm();
        for obj in objectives(&model) {
            assert_gradient_matches_random(&model, obj.as_ref());
        }
    }

    #[test]
    fn zero_with_no_amplitude_at_the_previous_frame_and_growing_away() {
        let model = test_arm();
        let (hand, elbow) = (model.link_index("hand").unwrap(), model.movable_joint_index("elbow").unwrap());
        let still = vec![0.1; model.variable_count()];
        let frames = vec![still.clone()];
        let zero: Vec<Box<dyn Objective>> = vec![
            Box::new(PositionLiveliness::new(hand, 1.0, 1)),
            Box::new(OrientationLiveliness::new(hand, 1.0, 1)),
            Box::new(JointLiveliness::new(elbow, 1.0, 1)),
        ];
        for obj in &zero {
            assert!(cost_with_history(&model, obj.as_ref(), &still, &frames, 1.0 / 60.0) < 1e-20);
            let mut moved = still.clone();
            moved[crate::robot::ROOT_VARS + 1] += 0.05;
            let c1 = cost_with_history(&model, obj.as_ref(), &moved, &frames, 1.0 / 60.0);
            moved[crate::robot::ROOT_VARS + 1] += 0.05;
            assert!(c1 > 0.0 && cost_with_history(&model, obj.as_ref(), &moved, &frames, 1.0 / 60.0) > c1);
        }
    }
}
