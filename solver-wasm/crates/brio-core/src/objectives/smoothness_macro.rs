//! Smoothness Macro: velocity, acceleration and jerk of the joints, the origin and the links,
//! in one objective (the one the studio runs in every state).

use nalgebra::{Point3, Vector3};

use super::motion_minimization::variable_motion_cost;
use super::stencil::Stencil;
use super::{EvalContext, Objective};
use crate::loss::spatial_groove;
use crate::robot::{add_point_gradient, RobotModel, ROOT_VARS};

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
}

impl SmoothnessMacro {
    pub fn new(model: &RobotModel, parts: SmoothnessParts) -> Self {
        let links = (0..model.links.len()).filter(|&l| l != model.root_link).collect();
        SmoothnessMacro { parts, joint_vars: ROOT_VARS..model.variable_count(), links }
    }

    fn link_derivative(&self, ctx: &EvalContext<'_>, stencil: &Stencil, link: usize) -> (Point3<f64>, Vector3<f64>) {
        let p = ctx.kin.link_position(link);
        let past = |k: usize| ctx.history.previous_link_position(k, link).map_or(Vector3::zeros(), |q| q.coords);
        let mut d = p.coords * stencil.w[0];
        for k in 0..3 {
            if stencil.w[k + 1] != 0.0 {
                d += past(k) * stencil.w[k + 1];
            }
        }
        (p, d)
    }
}

impl Objective for SmoothnessMacro {
    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        let stencils = Stencil::all(ctx.history);
        let mut cost = 0.0;
        let mut link_slopes = [0.0; 3];
        for (k, stencil) in stencils.iter().enumerate() {
            let Some(stencil) = stencil else { continue };
            if self.parts.joints {
                cost += variable_motion_cost(ctx, self.joint_vars.clone(), stencil, scale, grad);
            }
            if self.parts.origin {
                cost += variable_motion_cost(ctx, 0..ROOT_VARS, stencil, scale, grad);
            }
            if self.parts.links {
                let s: f64 = self.links.iter().map(|&l| self.link_derivative(ctx, stencil, l).1.norm_squared()).sum();
                let (c, slope) = spatial_groove(s);
                cost += c;
                link_slopes[k] = slope;
            }
        }
        if self.parts.links && scale != 0.0 {
            for &l in &self.links {
                let mut f = Vector3::zeros();
                let mut p = Point3::origin();
                for (k, stencil) in stencils.iter().enumerate() {
                    if let Some(stencil) = stencil {
                        let (at, d) = self.link_derivative(ctx, stencil, l);
                        p = at;
                        f += d * (2.0 * link_slopes[k] * stencil.w[0]);
                    }
                }
                add_point_gradient(ctx.model, ctx.kin, l, &p, &f, scale, grad);
            }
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
