//! Joint Limits: keep actuated joints out of the last part of their range.

use super::goal::NoGoal;
use super::Objective;
use crate::eval::EvalContext;
use crate::loss::outside;
use crate::robot::{JointKind, RobotModel, ROOT_VARS};

/// Fraction of each half-range, from the middle, where the penalty starts.
const FREE_FRACTION: f64 = 0.85;

/// For each actuated joint with finite limits, with `u = (q − mid)/half_range ∈ [−1, 1]`:
/// `cost = Σ ((|u| − 0.85)₊ / 0.15)²`, which is 0 in the middle 85 % and 1 at a limit.
/// Mimic joints are not penalised (their master's limits and the solver's bounds cover them);
/// continuous joints have no limits and never appear. The solver also hard-bounds every joint.
#[derive(Debug)]
pub struct JointLimits {
    /// (variable, middle, half range)
    limited: Vec<(usize, f64, f64)>,
}

impl JointLimits {
    pub fn new(model: &RobotModel) -> Self {
        let limited = model
            .actuated
            .iter()
            .enumerate()
            .filter_map(|(i, &j)| {
                let joint = &model.joints[j];
                let finite = joint.lower.is_finite() && joint.upper.is_finite() && joint.upper > joint.lower;
                (joint.kind != JointKind::Continuous && finite).then(|| (ROOT_VARS + i, 0.5 * (joint.lower + joint.upper), 0.5 * (joint.upper - joint.lower)))
            })
            .collect();
        JointLimits { limited }
    }
}

impl Objective for JointLimits {
    type Goal = NoGoal;

    fn set_goal(&mut self, goal: NoGoal) {
        match goal {}
    }

    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        let mut cost = 0.0;
        for &(var, mid, half) in &self.limited {
            let u = (ctx.x[var] - mid) / half;
            let (c, d) = outside(u.abs() - FREE_FRACTION, 1.0 - FREE_FRACTION);
            cost += c;
            grad[var] += scale * d * u.signum() / half;
        }
        cost
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objectives::testing::{assert_gradient_matches_at, cost_at, test_arm};

    #[test]
    fn free_in_the_middle_and_costly_at_the_limit() {
        let model = test_arm();
        let obj = JointLimits::new(&model);
        let mut x = vec![0.0; model.variable_count()];
        let slide = model.movable_joint_index("slide").unwrap();
        let slide_var = ROOT_VARS + model.actuated.iter().position(|&j| j == slide).unwrap();
        x[slide_var] = 0.1; // the middle of its 0..0.2 range
        assert_eq!(cost_at(&model, &obj, &x), 0.0);
        x[ROOT_VARS] = 1.5; // shoulder limit is ±1.57
        assert!(cost_at(&model, &obj, &x) > 0.4);
    }

    #[test]
    fn continuous_joints_are_not_limited() {
        let model = test_arm();
        let obj = JointLimits::new(&model);
        let wrist = model.movable_joint_index("wrist").unwrap();
        assert!(obj.limited.iter().all(|&(v, _, _)| model.actuated[v - ROOT_VARS] != wrist));
    }

    #[test]
    fn analytic_gradient_matches_finite_differences() {
        let model = test_arm();
        let mut x = vec![0.0; model.variable_count()];
        x[ROOT_VARS] = 1.45;
        x[ROOT_VARS + 1] = -1.5;
        assert_gradient_matches_at(&model, &JointLimits::new(&model), &x);
    }
}
