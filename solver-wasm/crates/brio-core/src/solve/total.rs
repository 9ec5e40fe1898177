//! The cost the minimiser sees, and the test for a solve pressed on a joint limit.

use crate::collision::CollisionWorld;
use crate::eval::EvalContext;
use crate::objectives::{ObjectiveKind, WeightedObjective};
use crate::robot::{Kinematics, RobotModel, ROOT_VARS};
use crate::state::History;

/// True when some joint sits on one of its position limits with the gradient pushing outward.
pub(crate) fn at_joint_limit(model: &RobotModel, x: &[f64], grad: &[f64]) -> bool {
    (ROOT_VARS..x.len()).any(|v| {
        let (lo, hi) = model.variable_limits(v);
        (x[v] <= lo + 1e-9 && grad[v] > 0.0) || (x[v] >= hi - 1e-9 && grad[v] < 0.0)
    })
}

/// For each objective, the first one that is the same function of the pose (itself if none): a
/// goal-less objective of the same kind and parameters as an earlier one (the studio runs a
/// baseline Smoothness Macro and Collision Avoidance besides each state's own). Only the goal-less
/// ones qualify: they hold no goal and no state of their own.
pub(crate) fn copies_of(kinds: &[ObjectiveKind], objectives: &[WeightedObjective]) -> Vec<usize> {
    (0..kinds.len())
        .map(|i| {
            let goal_less = |j: usize| objectives[j].objective.goal_type().is_none();
            (0..i).find(|&j| goal_less(i) && goal_less(j) && kinds[j] == kinds[i]).unwrap_or(i)
        })
        .collect()
}

/// The terms the minimiser evaluates, into `terms`: each distinct objective (`copy_of[i] == i`)
/// once, weighted by the sum of its copies' weights, when that is positive.
pub(crate) fn frame_terms(objectives: &[WeightedObjective], copy_of: &[usize], terms: &mut Vec<(usize, f64)>) {
    terms.clear();
    for (i, &first) in copy_of.iter().enumerate() {
        if first == i {
            let w: f64 = objectives.iter().zip(copy_of).filter(|&(o, &c)| c == i && o.weight > 0.0).map(|(o, _)| o.weight).sum();
            if w > 0.0 {
                terms.push((i, w));
            }
        }
    }
}

/// The frame's cost as the minimiser sees it: everything it reads but the point being evaluated.
#[derive(Clone, Copy)]
pub(crate) struct FrameCost<'a> {
    pub model: &'a RobotModel,
    pub objectives: &'a [WeightedObjective],
    /// What to evaluate: (objective, weight), from [`frame_terms`].
    pub terms: &'a [(usize, f64)],
    pub history: &'a History,
    pub collision: &'a CollisionWorld,
    /// Time of the frame being solved, seconds.
    pub time: f64,
}

impl FrameCost<'_> {
    /// `Σ wᵢ · costᵢ(x)` and its gradient, with forward kinematics computed once (into `kin`) for
    /// all objectives, and copies of one objective evaluated once at their summed weight.
    pub fn total(&self, kin: &mut Kinematics, x: &[f64], grad: &mut [f64]) -> f64 {
        kin.update(self.model, x);
        grad.iter_mut().for_each(|g| *g = 0.0);
        let ctx = EvalContext { model: self.model, kin, x, history: self.history, time: self.time, collision: self.collision };
        self.terms.iter().map(|&(i, w)| w * self.objectives[i].objective.evaluate(&ctx, w, grad)).sum()
    }
}
