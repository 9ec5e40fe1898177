//! The cost the minimiser sees, and the test for a solve pressed on a joint limit.

use crate::collision::CollisionWorld;
use crate::objectives::{EvalContext, WeightedObjective};
use crate::robot::{Kinematics, RobotModel, ROOT_VARS};
use crate::state::History;

/// True when some joint sits on one of its position limits with the gradient pushing outward.
pub(crate) fn at_joint_limit(model: &RobotModel, x: &[f64], grad: &[f64]) -> bool {
    (ROOT_VARS..x.len()).any(|v| {
        let (lo, hi) = model.variable_limits(v);
        (x[v] <= lo + 1e-9 && grad[v] > 0.0) || (x[v] >= hi - 1e-9 && grad[v] < 0.0)
    })
}

/// `Σ wᵢ · costᵢ(x)` and its gradient, with forward kinematics computed once for all objectives.
#[allow(clippy::too_many_arguments)]
pub(crate) fn total_cost(
    model: &RobotModel,
    objectives: &[WeightedObjective],
    history: &History,
    collision: &CollisionWorld,
    kin: &mut Kinematics,
    time: f64,
    x: &[f64],
    grad: &mut [f64],
) -> f64 {
    kin.update(model, x);
    grad.iter_mut().for_each(|g| *g = 0.0);
    let ctx = EvalContext { model, kin, x, history, time, collision };
    objectives.iter().filter(|o| o.weight > 0.0).map(|o| o.weight * o.objective.evaluate(&ctx, o.weight, grad)).sum()
}
