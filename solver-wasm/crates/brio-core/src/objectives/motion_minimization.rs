//! Joint and Origin Velocity / Acceleration / Jerk Minimization: six Basic Behavior Properties
//! that prefer calm motion between frames, sharing one implementation.

use std::ops::Range;

use super::goal::NoGoal;
use super::stencil::Stencil;
use super::Objective;
use crate::eval::EvalContext;
use crate::loss::joint_groove;
use crate::robot::{RobotModel, ROOT_VARS};

/// Which derivative is minimised.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Order {
    Velocity = 1,
    Acceleration = 2,
    Jerk = 3,
}

/// With `D_i` the [`Stencil`] derivative of variable `i` of the given order over the real time
/// steps of the history (scaled to "change per nominal frame"):
/// `cost = groove_joint(Σᵢ D_i²)` over the actuated joints (Joint…) or the six root variables
/// x, y, z, roll, pitch, yaw (Origin…). Zero while the history is shorter than the order.
#[derive(Debug)]
pub struct MotionMinimization {
    vars: Range<usize>,
    order: Order,
}

impl MotionMinimization {
    pub fn joints(model: &RobotModel, order: Order) -> Self {
        MotionMinimization { vars: ROOT_VARS..model.variable_count(), order }
    }

    pub fn origin(order: Order) -> Self {
        MotionMinimization { vars: 0..ROOT_VARS, order }
    }
}

/// `Σ D_i²` over `vars` and its gradient factor, shared with the Smoothness Macro.
/// Adds `scale · slope(s) · ∂s/∂x` when `slope_of` maps `s` to `(cost, dcost/ds)`.
pub(crate) fn variable_motion_cost(ctx: &EvalContext<'_>, vars: Range<usize>, stencil: &Stencil, scale: f64, grad: &mut [f64]) -> f64 {
    let h = ctx.history;
    let d = |v: usize| stencil.apply(ctx.x[v], |k| h.previous(k).map_or(0.0, |p| p[v]));
    let s: f64 = vars.clone().map(|v| d(v).powi(2)).sum();
    let (cost, slope) = joint_groove(s);
    if scale != 0.0 {
        for v in vars {
            grad[v] += scale * slope * 2.0 * d(v) * stencil.w[0];
        }
    }
    cost
}

impl Objective for MotionMinimization {
    type Goal = NoGoal;

    fn set_goal(&mut self, goal: NoGoal) {
        match goal {}
    }

    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        match Stencil::new(self.order as usize, ctx.history) {
            Some(stencil) => variable_motion_cost(ctx, self.vars.clone(), &stencil, scale, grad),
            None => 0.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objectives::testing::{assert_gradient_matches_random, cost_with_history, test_arm};

    const ORDERS: [Order; 3] = [Order::Velocity, Order::Acceleration, Order::Jerk];

    #[test]
    fn analytic_gradients_match_finite_differences() {
        let model = test_arm();
        for order in ORDERS {
            assert_gradient_matches_random(&model, &MotionMinimization::joints(&model, order));
            assert_gradient_matches_random(&model, &MotionMinimization::origin(order));
        }
    }

    #[test]
    fn zero_when_still_and_growing_with_motion() {
        let model = test_arm();
        let n = model.variable_count();
        for order in ORDERS {
            for obj in [MotionMinimization::joints(&model, order), MotionMinimization::origin(order)] {
                let still = vec![0.1; n];
                let history = vec![still.clone(); 3];
                assert!(cost_with_history(&model, &obj, &still, &history, 1.0 / 60.0) < 1e-15);
                let var = obj.vars.start;
                let mut moved = still.clone();
                moved[var] += 0.01;
                let c1 = cost_with_history(&model, &obj, &moved, &history, 1.0 / 60.0);
                moved[var] += 0.01;
                let c2 = cost_with_history(&model, &obj, &moved, &history, 1.0 / 60.0);
                assert!(0.0 < c1 && c1 < c2, "{order:?}: {c1} {c2}");
            }
        }
    }

    #[test]
    fn the_cost_uses_the_real_time_step() {
        let model = test_arm();
        let obj = MotionMinimization::joints(&model, Order::Velocity);
        let n = model.variable_count();
        let prev = vec![vec![0.0; n]];
        let mut x = vec![0.0; n];
        x[ROOT_VARS] = 0.01;
        // The same displacement over twice the time is half the velocity: less cost.
        let fast = cost_with_history(&model, &obj, &x, &prev, 1.0 / 60.0);
        let slow = cost_with_history(&model, &obj, &x, &prev, 2.0 / 60.0);
        assert!(slow < fast * 0.3, "fast {fast} slow {slow}");
    }
}
