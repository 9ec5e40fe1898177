//! Behavior Properties as objectives.
//!
//! Each objective lives in its own file, implements [`Objective`] (a cost **and its analytic
//! gradient**), and has one variant in [`ObjectiveKind`] (`spec.rs`) that builds it from names.
//! See ARCHITECTURE.md, "Adding an objective", for the step-by-step recipe.

mod bounding;
pub(crate) mod center_of_mass;
mod collision_avoidance;
pub mod goal;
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
mod targets;

pub(crate) mod test_arm_urdf;
#[cfg(test)]
pub(crate) mod testing;

pub use spec::{ObjectiveKind, ObjectiveSpec};

use crate::eval::EvalContext;
use crate::goals::{Goal, GoalType};
use crate::robot::RobotModel;
use crate::state::History;
use crate::SolverError;
use goal::{typed_goal, GoalValue, WrongGoal};

/// One Behavior Property's cost function, as each objective file writes it.
pub trait Objective: std::fmt::Debug + Send {
    /// The goal it takes: one of the types in [`goal`] (e.g. [`goal::Translation`]), or
    /// [`goal::NoGoal`].
    type Goal: GoalValue;

    /// Returns the unweighted cost at `ctx` and adds `scale · ∂cost/∂x` into `grad`.
    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64;

    /// Replaces the goal with a validated one.
    fn set_goal(&mut self, goal: Self::Goal);

    /// Called once per solve before optimisation, with the frame's time and the solved frames
    /// before it (for time-driven goals and state kept from frame to frame).
    fn advance(&mut self, _time: f64, _model: &RobotModel, _history: &History) {}
}

/// An [`Objective`] whatever its goal type, as the solver holds it: goals arrive as [`Goal`]s and
/// are read as the objective's own type by [`typed_goal`].
pub trait AnyObjective: std::fmt::Debug + Send {
    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64;

    /// The goal type the objective takes, or `None` if it takes no goal.
    fn goal_type(&self) -> Option<GoalType>;

    /// Replaces the goal; a goal of another type is refused and changes nothing.
    fn apply_goal(&mut self, goal: &Goal) -> Result<(), WrongGoal>;

    fn advance(&mut self, time: f64, model: &RobotModel, history: &History);
}

impl<O: Objective> AnyObjective for O {
    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        Objective::evaluate(self, ctx, scale, grad)
    }

    fn goal_type(&self) -> Option<GoalType> {
        O::Goal::TYPE
    }

    fn apply_goal(&mut self, goal: &Goal) -> Result<(), WrongGoal> {
        self.set_goal(typed_goal(goal)?);
        Ok(())
    }

    fn advance(&mut self, time: f64, model: &RobotModel, history: &History) {
        Objective::advance(self, time, model, history)
    }
}

/// An objective with its name and weight, as the solver holds it.
#[derive(Debug)]
pub struct WeightedObjective {
    pub name: String,
    pub weight: f64,
    pub objective: Box<dyn AnyObjective>,
}

impl WeightedObjective {
    /// Validates `goal` (numbers, quaternion normalisation) and checks its type for this objective,
    /// without applying it.
    pub fn check_goal(&self, goal: &Goal) -> Result<Goal, SolverError> {
        let goal = goal.validated(&format!("goal of '{}'", self.name))?;
        match self.objective.goal_type() {
            Some(t) if t == goal.goal_type() => Ok(goal),
            expected => Err(self.wrong_goal(WrongGoal { expected, got: goal.goal_type() })),
        }
    }

    /// Validates `goal` for this objective and applies it; on error nothing changes.
    pub fn try_set_goal(&mut self, goal: &Goal) -> Result<(), SolverError> {
        let goal = self.check_goal(goal)?;
        self.apply_checked_goal(&goal)
    }

    /// Applies a goal that [`WeightedObjective::check_goal`] returned. (Its type was checked, so
    /// the error cannot happen; it is still reported, never ignored.)
    pub fn apply_checked_goal(&mut self, goal: &Goal) -> Result<(), SolverError> {
        self.objective.apply_goal(goal).map_err(|wrong| self.wrong_goal(wrong))
    }

    fn wrong_goal(&self, wrong: WrongGoal) -> SolverError {
        SolverError::WrongGoalType {
            objective: self.name.clone(),
            expected: wrong.expected.map_or("no", GoalType::name).to_string(),
            got: wrong.got.name().to_string(),
        }
    }
}
