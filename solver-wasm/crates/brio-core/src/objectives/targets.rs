//! The target costs several objectives share: a point on a target, a joint on a value, two links
//! at a distance. Each returns the unweighted cost and adds `scale · ∂cost/∂x` to `grad`.

use nalgebra::{Point3, Vector3};

use crate::eval::EvalContext;
use crate::loss::{joint_groove, spatial_groove};
use crate::robot::{add_joint_gradient, add_point_gradient};

/// A world point fixed to a link and its weight in a sum of such points: `(link, point, weight)`.
pub(crate) type WeightedPoint = (usize, Point3<f64>, f64);

/// `groove_spatial(‖c − target‖²)` for the weighted sum of link points `c = Σ wᵢ pᵢ`: one point of
/// weight 1 (Position Match, Position Liveliness), `p₁ − p₂` (Position Mirroring, the target being
/// the offset) or the links' centres of mass weighted by their share of the mass (Center of Mass).
/// The gradient pushes `wᵢ · 2 · slope · (c − target)` through each point's link. `points` is
/// walked twice (sum, then gradient), so it should be cheap to clone.
pub(crate) fn point_target_cost<P>(ctx: &EvalContext<'_>, points: P, target: &Vector3<f64>, scale: f64, grad: &mut [f64]) -> f64
where
    P: Iterator<Item = WeightedPoint> + Clone,
{
    let sum = points.clone().fold(Vector3::zeros(), |acc, (_, p, w)| acc + p.coords * w);
    let e = sum - target;
    let (cost, slope) = spatial_groove(e.norm_squared());
    if scale != 0.0 {
        let f = e * (2.0 * slope);
        for (link, p, w) in points {
            add_point_gradient(ctx.model, ctx.kin, link, &p, &(f * w), scale, grad);
        }
    }
    cost
}

/// [`point_target_cost`] for the origin of one link.
pub(crate) fn link_target_cost(ctx: &EvalContext<'_>, link: usize, target: &Vector3<f64>, scale: f64, grad: &mut [f64]) -> f64 {
    point_target_cost(ctx, std::iter::once((link, ctx.kin.link_position(link), 1.0)), target, scale, grad)
}

/// `groove_joint(e²)` with `e = q_joint − target` (the target held fixed), adding
/// `scale · ∂cost/∂x` through the joint's drive. Shared by Joint Match and Joint Liveliness.
pub(crate) fn joint_target_cost(ctx: &EvalContext<'_>, joint: usize, target: f64, scale: f64, grad: &mut [f64]) -> f64 {
    let e = ctx.kin.joint_values[joint] - target;
    let (cost, slope) = joint_groove(e * e);
    add_joint_gradient(ctx.model, joint, 2.0 * e * slope, scale, grad);
    cost
}

/// `groove_spatial((d − target)²)` with `d = ‖p₁ − p₂‖` the distance between two link origins
/// (the target held fixed), adding its gradient through both links. Shared by Distance Match and
/// Relative Motion Liveliness.
pub(crate) fn link_distance_cost(ctx: &EvalContext<'_>, link1: usize, link2: usize, target: f64, scale: f64, grad: &mut [f64]) -> f64 {
    let (p1, p2) = (ctx.kin.link_position(link1), ctx.kin.link_position(link2));
    let diff = p1 - p2;
    let d = diff.norm();
    let e = d - target;
    let (cost, slope) = spatial_groove(e * e);
    if d > 1e-12 {
        let f = diff * (2.0 * e * slope / d);
        add_point_gradient(ctx.model, ctx.kin, link1, &p1, &f, scale, grad);
        add_point_gradient(ctx.model, ctx.kin, link2, &p2, &-f, scale, grad);
    }
    cost
}
