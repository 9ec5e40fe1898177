//! Position Match: move a link's origin onto a point.

use nalgebra::Vector3;

use super::{EvalContext, Objective};
use crate::goals::{Goal, GoalType};
use crate::loss::spatial_groove;
use crate::robot::add_point_gradient;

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
    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        let p = ctx.kin.link_position(self.link);
        let diff = p.coords - self.goal;
        let (cost, slope) = spatial_groove(diff.norm_squared());
        add_point_gradient(ctx.model, ctx.kin, self.link, &p, &(diff * (2.0 * slope)), scale, grad);
        cost
    }

    fn goal_type(&self) -> Option<GoalType> {
        Some(GoalType::Translation)
    }

    fn set_goal(&mut self, goal: &Goal) {
        if let Goal::Translation { value } = goal {
            self.goal = Vector3::from(*value);
        }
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
        obj.set_goal(&Goal::Translation { value: kin.link_position(tip).coords.into() });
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
        obj.set_goal(&Goal::Translation { value: [0.3, -0.2, 0.4] });
        assert_gradient_matches(&model, &obj);
    }
}
