//! Gravity (Force): a link sags as if it fell freely for one frame.

use nalgebra::Vector3;

use super::goal::NoGoal;
use super::Objective;
use crate::eval::EvalContext;
use crate::loss::spatial_groove;
use crate::robot::add_point_gradient;

/// Standard gravity, m/s².
pub const GRAVITY: f64 = 9.81;

/// With `z⁻` the link origin's height in the previous frame and `Δt` the real time step, the link
/// is pulled to where it would be after falling from rest for one step:
/// `cost = groove_spatial((z − (z⁻ − ½ g Δt²))²)`. Only the height is affected (x and y are free),
/// so with a weight comparable to other objectives the link droops a little each frame until they
/// balance it. No goal; zero without a previous frame.
#[derive(Debug)]
pub struct Gravity {
    link: usize,
}

impl Gravity {
    pub fn new(link: usize) -> Self {
        Gravity { link }
    }
}

impl Objective for Gravity {
    type Goal = NoGoal;

    fn set_goal(&mut self, goal: NoGoal) {
        match goal {}
    }

    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        let Some(prev) = ctx.history.previous_link_position(0, self.link) else { return 0.0 };
        let dt = ctx.history.step(0);
        let p = ctx.kin.link_position(self.link);
        let e = p.z - (prev.z - 0.5 * GRAVITY * dt * dt);
        let (cost, slope) = spatial_groove(e * e);
        add_point_gradient(ctx.model, ctx.kin, self.link, &p, &Vector3::new(0.0, 0.0, 2.0 * e * slope), scale, grad);
        cost
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objectives::testing::{assert_gradient_matches_random, cost_with_history, test_arm};

    #[test]
    fn lowest_cost_below_the_previous_height() {
        let model = test_arm();
        let obj = Gravity::new(model.link_index("hand").unwrap());
        let prev = vec![0.0; model.variable_count()];
        let dt = 0.1;
        let cost_at_z = |z: f64| {
            let mut x = prev.clone();
            x[2] = z; // root z lifts every link
            cost_with_history(&model, &obj, &x, std::slice::from_ref(&prev), dt)
        };
        let drop = 0.5 * GRAVITY * dt * dt;
        assert!(cost_at_z(-drop) < 1e-15);
        assert!(cost_at_z(0.0) > 0.0 && cost_at_z(0.05) > cost_at_z(0.0));
        assert_gradient_matches_random(&model, &obj);
    }
}
