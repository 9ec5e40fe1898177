//! The cost the minimiser sees, and the test for a solve pressed on a joint limit.

use std::collections::HashMap;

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
    // Keyed by the kind's JSON (kind and parameters): one lookup per objective, not a scan of the
    // ones before (a program has one objective per property: thousands). At construction only.
    let mut firsts: HashMap<String, usize> = HashMap::new();
    (0..kinds.len())
        .map(|i| match objectives[i].objective.goal_type() {
            Some(_) => i,
            None => *firsts.entry(serde_json::to_string(&kinds[i]).unwrap_or_else(|_| format!("#{i}"))).or_insert(i),
        })
        .collect()
}

/// The terms the minimiser evaluates, into `terms`: each distinct objective (`copy_of[i] == i`)
/// once, weighted by the sum of its copies' positive weights, when that is positive. One pass over
/// the objectives (a program has one per property: thousands); `sums` is scratch space.
pub(crate) fn frame_terms(objectives: &[WeightedObjective], copy_of: &[usize], sums: &mut Vec<f64>, terms: &mut Vec<(usize, f64)>) {
    sums.clear();
    sums.resize(objectives.len(), 0.0);
    for (o, &first) in objectives.iter().zip(copy_of) {
        if o.weight > 0.0 {
            sums[first] += o.weight;
        }
    }
    terms.clear();
    terms.extend(sums.iter().enumerate().filter(|&(_, &w)| w > 0.0).map(|(i, &w)| (i, w)));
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
