//! Smoothness Macro: velocity, acceleration and jerk of the joints, the origin and the links,
//! in one objective (the one the studio runs in every state).

use std::cell::RefCell;

use nalgebra::Vector3;

use super::goal::NoGoal;
use super::motion_minimization::variable_motion_cost;
use super::stencil::Stencil;
use super::Objective;
use crate::eval::EvalContext;
use crate::loss::spatial_groove;
use crate::robot::{add_point_gradients, RobotModel, ROOT_VARS};

/// Which parts the macro smooths (all by default).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SmoothnessParts {
    pub joints: bool,
    pub origin: bool,
    pub links: bool,
}

/// With the [`Stencil`] derivatives `D` of order k = 1, 2, 3 (velocity, acceleration, jerk over the
/// real time steps, scaled to "change per nominal frame"):
/// `cost = Σₖ [ groove_joint(Σ_joints D²) + groove_joint(Σ_root vars D²) + groove_spatial(Σ_links ‖D p_link‖²) ]`
/// where `p_link` are the world positions of every link but the root (they come from the history's
/// stored link positions). Orders missing from a short history contribute 0.
#[derive(Debug)]
pub struct SmoothnessMacro {
    parts: SmoothnessParts,
    joint_vars: std::ops::Range<usize>,
    links: Vec<usize>,
    scratch: RefCell<Scratch>,
}

/// Reused per evaluation: each smoothed link's derivatives, the past part of each (the same in
/// every evaluation of a frame: recomputed when the history's version changes), and the per-link
/// force totals of [`add_point_gradients`].
#[derive(Debug, Default)]
struct Scratch {
    derivatives: Vec<[Vector3<f64>; 3]>,
    past: Vec<[Vector3<f64>; 3]>,
    history_version: Option<u64>,
    forces: Vec<(Vector3<f64>, Vector3<f64>)>,
}

impl SmoothnessMacro {
    pub fn new(model: &RobotModel, parts: SmoothnessParts) -> Self {
        let links: Vec<usize> = (0..model.links.len()).filter(|&l| l != model.root_link).collect();
        let scratch = Scratch {
            derivatives: vec![[Vector3::zeros(); 3]; links.len()],
            past: vec![[Vector3::zeros(); 3]; links.len()],
            history_version: None,
            forces: vec![(Vector3::zeros(), Vector3::zeros()); model.links.len()],
        };
        SmoothnessMacro { parts, joint_vars: ROOT_VARS..model.variable_count(), links, scratch: RefCell::new(scratch) }
    }

    /// The past part of `D p_link` for one stencil: `Σ w_{k+1} p_link(frame k)`.
    fn past_part(ctx: &EvalContext<'_>, stencil: &Stencil, link: usize) -> Vector3<f64> {
        let mut d = Vector3::zeros();
        for k in 0..3 {
            if stencil.w[k + 1] != 0.0 {
                if let Some(q) = ctx.history.previous_link_position(k, link) {
                    d += q.coords * stencil.w[k + 1];
                }
            }
        }
        d
    }

    /// The links part: its cost, and its gradient in one sweep up the tree.
    fn links_cost(&self, ctx: &EvalContext<'_>, stencils: &[Option<Stencil>; 3], scale: f64, grad: &mut [f64]) -> f64 {
        let mut scratch = self.scratch.borrow_mut();
        let Scratch { derivatives, past, history_version, forces } = &mut *scratch;
        if *history_version != Some(ctx.history.version()) {
            for (i, &l) in self.links.iter().enumerate() {
                for (k, stencil) in stencils.iter().enumerate() {
                    past[i][k] = stencil.as_ref().map_or(Vector3::zeros(), |s| Self::past_part(ctx, s, l));
                }
            }
            *history_version = Some(ctx.history.version());
        }
        let mut sums = [0.0; 3];
        for (i, &l) in self.links.iter().enumerate() {
            let p = ctx.kin.link_position(l);
            for (k, stencil) in stencils.iter().enumerate() {
                if let Some(stencil) = stencil {
                    let d = p.coords * stencil.w[0] + past[i][k];
                    sums[k] += d.norm_squared();
                    derivatives[i][k] = d;
                }
            }
        }
        let mut cost = 0.0;
        let mut force_per_d = [0.0; 3];
        for (k, stencil) in stencils.iter().enumerate() {
            if let Some(stencil) = stencil {
                let (c, slope) = spatial_groove(sums[k]);
                cost += c;
                force_per_d[k] = 2.0 * slope * stencil.w[0];
            }
        }
        if scale != 0.0 {
            forces.iter_mut().for_each(|f| *f = (Vector3::zeros(), Vector3::zeros()));
            for (i, &l) in self.links.iter().enumerate() {
                let f = (0..3).filter(|&k| stencils[k].is_some()).fold(Vector3::zeros(), |f, k| f + derivatives[i][k] * force_per_d[k]);
                forces[l] = (f, ctx.kin.link_position(l).coords.cross(&f));
            }
            add_point_gradients(ctx.model, ctx.kin, forces, scale, grad);
        }
        cost
    }
}

impl Objective for SmoothnessMacro {
    type Goal = NoGoal;

    fn set_goal(&mut self, goal: NoGoal) {
        match goal {}
    }

    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        let stencils = Stencil::all(ctx.history);
        let mut cost = 0.0;
        for stencil in stencils.iter().flatten() {
            if self.parts.joints {
                cost += variable_motion_cost(ctx, self.joint_vars.clone(), stencil, scale, grad);
            }
            if self.parts.origin {
                cost += variable_motion_cost(ctx, 0..ROOT_VARS, stencil, scale, grad);
            }
        }
        if self.parts.links {
            cost += self.links_cost(ctx, &stencils, scale, grad);
        }
        cost
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objectives::testing::{assert_gradient_matches_random, cost_with_history, test_arm};

    fn all_combinations() -> Vec<SmoothnessParts> {
        (1..8).map(|m| SmoothnessParts { joints: m & 1 != 0, origin: m & 2 != 0, links: m & 4 != 0 }).collect()
    }

    #[test]
    fn analytic_gradient_matches_finite_differences_for_every_part() {
        let model = test_arm();
        for parts in all_combinations() {
            assert_gradient_matches_random(&model, &SmoothnessMacro::new(&model, parts));
        }
    }

    #[test]
    fn zero_when_still_and_growing_with_motion() {
        let model = test_arm();
        let still = vec![0.1; model.variable_count()];
        let frames = vec![still.clone(); 3];
        for parts in all_combinations() {
            let obj = SmoothnessMacro::new(&model, parts);
            assert!(cost_with_history(&model, &obj, &still, &frames, 1.0 / 60.0) < 1e-15);
            let mut moved = still.clone();
            moved[0] += 0.01;
            moved[ROOT_VARS] += 0.01;
            let c1 = cost_with_history(&model, &obj, &moved, &frames, 1.0 / 60.0);
            moved[0] += 0.01;
            moved[ROOT_VARS] += 0.01;
            assert!(c1 > 0.0 && cost_with_history(&model, &obj, &moved, &frames, 1.0 / 60.0) > c1, "{parts:?}");
        }
    }
}
