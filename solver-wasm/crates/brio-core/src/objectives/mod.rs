//! Behavior Properties as objectives.
//!
//! Each objective lives in its own file, implements [`Objective`] (a cost **and its analytic
//! gradient**), and has one variant in [`ObjectiveKind`] (`spec.rs`) that builds it from names.
//! See ARCHITECTURE.md, "Adding an objective", for the step-by-step recipe.

mod bounding;
pub(crate) mod center_of_mass;
mod collision_avoidance;
mod gravity;
mod joint_limits;
mod liveliness;
mod matching;
mod mirroring;
mod motion_minimization;
mod position_match;
mod rotation;
mod smoothness_macro;
mod spec;
mod stencil;

pub(crate) mod test_arm_urdf;
#[cfg(test)]
pub(crate) mod testing;

pub use spec::{ObjectiveKind, ObjectiveSpec};

use crate::collision::CollisionWorld;
use crate::goals::{Goal, GoalType};
use crate::robot::{Kinematics, RobotModel};
use crate::state::History;
use crate::SolverError;

/// Everything an objective may read during one evaluation. Forward kinematics is computed once
/// per evaluation, before any objective runs.
#[derive(Debug, Clone, Copy)]
pub struct EvalContext<'a> {
    pub model: &'a RobotModel,
    pub kin: &'a Kinematics,
    /// The variable vector being evaluated: `[x, y, z, roll, pitch, yaw, joints…]`.
    pub x: &'a [f64],
    /// Previously solved frames, newest first, with the real time steps between them.
    pub history: &'a History,
    /// Time of the frame being solved, seconds.
    pub time: f64,
    /// Collision bodies and checked pairs (read by Collision Avoidance).
    pub collision: &'a CollisionWorld,
}

/// `groove_joint(e²)` with `e = q_joint − target` (the target held fixed), adding
/// `scale · ∂cost/∂x` through the joint's drive. Shared by Joint Match and Joint Liveliness.
pub(crate) fn joint_target_cost(ctx: &EvalContext<'_>, joint: usize, target: f64, scale: f64, grad: &mut [f64]) -> f64 {
    let e = ctx.kin.joint_values[joint] - target;
    let (cost, slope) = crate::loss::joint_groove(e * e);
    crate::robot::add_joint_gradient(ctx.model, joint, 2.0 * e * slope, scale, grad);
    cost
}

/// `groove_spatial((d − target)²)` with `d = ‖p₁ − p₂‖` the distance between two link origins
/// (the target held fixed), adding its gradient through both links. Shared by Distance Match and
/// Relative Motion Liveliness.
pub(crate) fn link_distance_cost(ctx: &EvalContext<'_>, link1: usize, link2: usize, target: f64, scale: f64, grad: &mut [f64]) -> f64 {
    let (p1, p2) = (ctx.kin.link_position(link1), ctx.kin.link_position(link2));
    let diff = p1 - p2;
    let d = diff.norm();
    let e = d - target;
    let (cost, slope) = crate::loss::spatial_groove(e * e);
    if d > 1e-12 {
        let f = diff * (2.0 * e * slope / d);
        crate::robot::add_point_gradient(ctx.model, ctx.kin, link1, &p1, &f, scale, grad);
        crate::robot::add_point_gradient(ctx.model, ctx.kin, link2, &p2, &-f, scale, grad);
    }
    cost
}

/// One Behavior Property's cost function.
pub trait Objective: std::fmt::Debug + Send {
    /// Returns the unweighted cost at `ctx` and adds `scale · ∂cost/∂x` into `grad`.
    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64;

    /// The goal type this objective takes, or `None` if it takes no goal.
    fn goal_type(&self) -> Option<GoalType> {
        None
    }

    /// Replaces the goal. Called only with a validated goal of type [`Objective::goal_type`].
    fn set_goal(&mut self, _goal: &Goal) {}

    /// Called once per solve before optimisation, with the frame's time and the solved frames
    /// before it (for time-driven goals and state kept from frame to frame).
    fn advance(&mut self, _time: f64, _model: &RobotModel, _history: &History) {}
}

/// An objective with its name and weight, as the solver holds it.
#[derive(Debug)]
pub struct WeightedObjective {
    pub name: String,
    pub weight: f64,
    pub objective: Box<dyn Objective>,
}

impl WeightedObjective {
    /// Validates `goal` (numbers, quaternion normalisation) and checks its type for this objective,
    /// without applying it.
    pub fn check_goal(&self, goal: &Goal) -> Result<Goal, SolverError> {
        let goal = goal.validated(&format!("goal of '{}'", self.name))?;
        match self.objective.goal_type() {
            Some(t) if t == goal.goal_type() => Ok(goal),
            expected => Err(SolverError::WrongGoalType {
                objective: self.name.clone(),
                expected: expected.map_or("no", GoalType::name).to_string(),
                got: goal.goal_type().name().to_string(),
            }),
        }
    }

    /// Validates `goal` for this objective and applies it.
    pub fn try_set_goal(&mut self, goal: &Goal) -> Result<(), SolverError> {
        let goal = self.check_goal(goal)?;
        self.objective.set_goal(&goal);
        Ok(())
    }
}
