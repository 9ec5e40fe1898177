//! The three Mirroring properties: one link or joint follows another, with an offset goal.

use nalgebra::{UnitQuaternion, Vector3};

use super::goal::{Rotation, Scalar, Translation};
use super::rotation::rotation_error;
use super::targets::point_target_cost;
use super::Objective;
use crate::eval::EvalContext;
use crate::loss::{joint_groove, spatial_groove};
use crate::robot::{add_joint_gradient, add_rotation_gradient};

/// `cost = groove_spatial(‖p₁ − (p₂ + offset)‖²)`: link1's origin stays at `offset` (Translation
/// goal, world axes, metres; 0 by default) from link2's.
#[derive(Debug)]
pub struct PositionMirroring {
    link1: usize,
    link2: usize,
    offset: Vector3<f64>,
}

impl PositionMirroring {
    pub fn new(link1: usize, link2: usize) -> Self {
        PositionMirroring { link1, link2, offset: Vector3::zeros() }
    }
}

impl Objective for PositionMirroring {
    type Goal = Translation;

    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        let (p1, p2) = (ctx.kin.link_position(self.link1), ctx.kin.link_position(self.link2));
        point_target_cost(ctx, [(self.link1, p1, 1.0), (self.link2, p2, -1.0)].into_iter(), &self.offset, scale, grad)
    }

    fn set_goal(&mut self, Translation(offset): Translation) {
        self.offset = offset;
    }
}

/// With `θ` the angle between link1's orientation `R₁` and `R₂ · offset` (link2's orientation
/// turned by the Rotation goal in link2's frame; identity by default): `cost = groove_spatial(θ²)`.
#[derive(Debug)]
pub struct OrientationMirroring {
    link1: usize,
    link2: usize,
    offset: UnitQuaternion<f64>,
}

impl OrientationMirroring {
    pub fn new(link1: usize, link2: usize) -> Self {
        OrientationMirroring { link1, link2, offset: UnitQuaternion::identity() }
    }
}

impl Objective for OrientationMirroring {
    type Goal = Rotation;

    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        let w = &ctx.kin.link_world;
        let r = rotation_error(&w[self.link1].rotation, &(w[self.link2].rotation * self.offset));
        let (cost, slope) = spatial_groove(r.norm_squared());
        // Turning link2 by ω turns the error by −R_err·ω, and R_err leaves r unchanged: ∂θ²/∂ω₂ = −2r.
        let tau = r * (2.0 * slope);
        add_rotation_gradient(ctx.model, ctx.kin, self.link1, &tau, scale, grad);
        add_rotation_gradient(ctx.model, ctx.kin, self.link2, &-tau, scale, grad);
        cost
    }

    fn set_goal(&mut self, Rotation(offset): Rotation) {
        self.offset = offset;
    }
}

/// `cost = groove_joint((q₁ − q₂ − offset)²)` (Scalar goal, 0 by default).
#[derive(Debug)]
pub struct JointMirroring {
    joint1: usize,
    joint2: usize,
    offset: f64,
}

impl JointMirroring {
    pub fn new(joint1: usize, joint2: usize) -> Self {
        JointMirroring { joint1, joint2, offset: 0.0 }
    }
}

impl Objective for JointMirroring {
    type Goal = Scalar;

    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        let q = &ctx.kin.joint_values;
        let e = q[self.joint1] - q[self.joint2] - self.offset;
        let (cost, slope) = joint_groove(e * e);
        add_joint_gradient(ctx.model, self.joint1, 2.0 * e * slope, scale, grad);
        add_joint_gradient(ctx.model, self.joint2, -2.0 * e * slope, scale, grad);
        cost
    }

    fn set_goal(&mut self, Scalar(offset): Scalar) {
        self.offset = offset;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objectives::testing::{assert_gradient_matches_random, cost_at, test_arm};
    use crate::robot::Kinematics;

    fn zero_then_growing(mut cost: impl FnMut(f64) -> f64) {
        assert!(cost(0.0) < 1e-15, "{}", cost(0.0));
        let (c1, c2) = (cost(0.1), cost(0.3));
        assert!(0.0 < c1 && c1 < c2, "{c1} {c2}");
    }

    #[test]
    fn position_mirroring() {
        let model = test_arm();
        let (a, b) = (model.link_index("hand").unwrap(), model.link_index("upper").unwrap());
        let kin = Kinematics::new(&model);
        let offset = kin.link_position(a) - kin.link_position(b);
        let x = vec![0.0; model.variable_count()];
        let mut obj = PositionMirroring::new(a, b);
        zero_then_growing(|d| {
            obj.set_goal(Translation(offset + Vector3::new(0.0, d, 0.0)));
            cost_at(&model, &obj, &x)
        });
        assert_gradient_matches_random(&model, &obj);
    }

    #[test]
    fn orientation_mirroring() {
        let model = test_arm();
        let (a, b) = (model.link_index("hand").unwrap(), model.link_index("upper").unwrap());
        let w = &Kinematics::new(&model).link_world;
        let offset = w[b].rotation.inverse() * w[a].rotation;
        let x = vec![0.0; model.variable_count()];
        let mut obj = OrientationMirroring::new(a, b);
        zero_then_growing(|d| {
            let q = offset * UnitQuaternion::from_euler_angles(d, 0.0, 0.0);
            obj.set_goal(Rotation(q));
            cost_at(&model, &obj, &x)
        });
        obj.set_goal(Rotation(crate::goals::unit_quaternion_unchecked([0.2, -0.3, 0.4, 0.8])));
        assert_gradient_matches_random(&model, &obj);
    }

    #[test]
    fn joint_mirroring() {
        let model = test_arm();
        let (a, b) = (model.movable_joint_index("elbow").unwrap(), model.movable_joint_index("knuckle_joint").unwrap());
        let q = Kinematics::new(&model).joint_values.clone();
        let x = vec![0.0; model.variable_count()];
        let mut obj = JointMirroring::new(a, b);
        zero_then_growing(|d| {
            obj.set_goal(Scalar(q[a] - q[b] + d));
            cost_at(&model, &obj, &x)
        });
        assert_gradient_matches_random(&model, &obj);
    }
}
