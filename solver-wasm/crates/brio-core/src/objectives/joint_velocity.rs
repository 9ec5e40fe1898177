//! Joint Velocity Minimization: prefer small joint motion between frames.

use super::{EvalContext, Objective};
use crate::loss::joint_groove;
use crate::robot::{RobotModel, ROOT_VARS};
use crate::state::NOMINAL_STEP;

/// With `v_i = (q_i − q_i⁻¹) / Δt` the joint velocity over the real time step `Δt` since the last
/// frame, `cost = groove_joint(Σ (v_i · τ)²)` where `τ` = 1/60 s ([`NOMINAL_STEP`]) turns a velocity
/// into "displacement per nominal frame". The cost therefore means the same at any solve rate.
/// Zero on the first frame (no history).
#[derive(Debug)]
pub struct JointVelocityMinimization {
    vars: std::ops::Range<usize>,
}

impl JointVelocityMinimization {
    pub fn new(model: &RobotModel) -> Self {
        JointVelocityMinimization { vars: ROOT_VARS..model.variable_count() }
    }
}

impl Objective for JointVelocityMinimization {
    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        let Some(prev) = ctx.history.previous(0) else { return 0.0 };
        let k = NOMINAL_STEP / ctx.history.step(0);
        let s: f64 = self.vars.clone().map(|v| ((ctx.x[v] - prev[v]) * k).powi(2)).sum();
        let (cost, slope) = joint_groove(s);
        for v in self.vars.clone() {
            grad[v] += scale * slope * 2.0 * (ctx.x[v] - prev[v]) * k * k;
        }
        cost
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objectives::testing::{assert_gradient_matches_with_history, test_arm};

    #[test]
    fn analytic_gradient_matches_finite_differences() {
        let model = test_arm();
        assert_gradient_matches_with_history(&model, &JointVelocityMinimization::new(&model));
    }

    #[test]
    fn the_cost_uses_the_real_time_step() {
        use crate::objectives::testing::cost_with_history;
        let model = test_arm();
        let obj = JointVelocityMinimization::new(&model);
        let n = model.variable_count();
        let prev = vec![0.0; n];
        let mut x = vec![0.0; n];
        x[ROOT_VARS] = 0.01;
        // The same displacement over twice the time is half the velocity: less cost.
        let fast = cost_with_history(&model, &obj, &x, &prev, 1.0 / 60.0);
        let slow = cost_with_history(&model, &obj, &x, &prev, 2.0 / 60.0);
        assert!(slow < fast * 0.3, "fast {fast} slow {slow}");
    }
}
