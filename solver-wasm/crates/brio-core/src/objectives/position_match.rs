//! Position Match: move a link's origin onto a point.

use nalgebra::Vector3;

use super::goal::Translation;
use super::targets::link_target_cost;
use super::Objective;
use crate::eval::EvalContext;

/// `cost = groove(‖p_link − goal‖²)` with the spatial groove ([`crate::loss::spatial_groove`]).
/// Goal: Translation (metres, base frame). Without a goal it holds the origin at (0, 0, 0).
#[derive(Debug)]
pub struct PositionMatch {
    link: usize,
    goal: Vector3<f64>,
}

impl PositionMatch {
    pub fn new(link: usize) -> Self {
        PositionMatch { link, goal: Vector3::zeros() }
    }
}

impl Objective for PositionMatch {
    type Goal = Translation;

    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        link_target_cost(ctx, self.link, &self.goal, scale, grad)
    }

    fn set_goal(&mut self, Translation(goal): Translation) {
        self.goal = goal;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objectives::testing::{assert_gradient_matches, cost_at, test_arm};

    #[test]
    fn zero_at_goal_and_growing_away() {
        let model = test_arm();
        let tip = model.link_index("tip").unwrap();
        let x = vec![0.0; model.variable_count()];
        let kin = crate::robot::Kinematics::new(&model);
        let mut obj = PositionMatch::new(tip);
        obj.set_goal(Translation(kin.link_position(tip).coords));
        assert!(cost_at(&model, &obj, &x) < 1e-12);
        let mut far = obj;
        far.goal += Vector3::new(0.1, 0.0, 0.0);
        let c1 = cost_at(&model, &far, &x);
        far.goal += Vector3::new(0.1, 0.0, 0.0);
        assert!(cost_at(&model, &far, &x) > c1);
    }

    #[test]
    fn analytic_gradient_matches_finite_differences() {
        let model = test_arm();
        let mut obj = PositionMatch::new(model.link_index("tip").unwrap());
        obj.set_goal(Translation(Vector3::new(0.3, -0.2, 0.4)));
        assert_gradient_matches(&model, &obj);
    }
}
