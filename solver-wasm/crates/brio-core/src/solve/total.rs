//! The cost the minimiser sees, and the test for a solve pressed on a joint limit.

use crate::collision::CollisionWorld;
use crate::eval::EvalContext;
use crate::objectives::WeightedObjective;
use crate::robot::{Kinematics, RobotModel, ROOT_VARS};
use crate::state::History;

/// True when some joint sits on one of its position limits with the gradient pushing outward.
pub(crate) fn at_joint_limit(model: &RobotModel, x: &[f64], grad: &[f64]) -> bool {
    (ROOT_VARS..x.len()).any(|v| {
        let (lo, hi) = model.variable_limits(v);
        (x[v] <= lo + 1e-9 && grad[v] > 0.0) || (x[v] >= hi - 1e-9 && grad[v] < 0.0)
    })
}

/// The frame's cost as the minimiser sees it: everything it reads but the point being evaluated.
#[derive(Clone, Copy)]
pub(crate) struct FrameCost<'a> {
    pub model: &'a RobotModel,
    pub objectives: &'a [WeightedObjective],
    pub history: &'a History,
    pub collision: &'a CollisionWorld,
    /// Time of the frame being solved, seconds.
    pub time: f64,
}

impl FrameCost<'_> {
    /// `Σ wᵢ · costᵢ(x)` and its gradient, with forward kinematics computed once (into `kin`) for
    /// all objectives.
    pub fn total(&self, kin: &mut Kinematics, x: &[f64], grad: &mut [f64]) -> f64 {
        kin.update(self.model, x);
        grad.iter_mut().for_each(|g| *g = 0.0);
        let ctx = EvalContext { model: self.model, kin, x, history: self.history, time: self.time, collision: self.collision };
        self.objectives.iter().filter(|o| o.weight > 0.0).map(|o| o.weight * o.objective.evaluate(&ctx, o.weight, grad)).sum()
    }
}
