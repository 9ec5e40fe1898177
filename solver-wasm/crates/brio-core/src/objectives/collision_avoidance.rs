//! Collision Avoidance: keep links away from each other and from environment shapes.

use super::goal::NoGoal;
use super::Objective;
use crate::eval::EvalContext;

/// `cost = Σ_pairs barrier(d_pair, margin)` over the checked link–link pairs (with the self
/// margin) and every link–environment pair (with the margin), where `d` is the parry signed
/// distance and [`crate::collision::barrier`] is 0 beyond the margin, strictly decreasing in `d`
/// below it (it never pulls links toward anything), 10 at contact and steep in penetration.
/// The gradient goes through the closest points and normal ([`crate::robot::add_point_gradient`]).
/// The bodies and pairs live in the solver's collision world (`EvalContext::collision`).
#[derive(Debug, Default)]
pub struct CollisionAvoidance;

impl Objective for CollisionAvoidance {
    type Goal = NoGoal;

    fn set_goal(&mut self, goal: NoGoal) {
        match goal {}
    }

    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        ctx.collision.avoidance_cost(ctx, scale, grad)
    }
}
