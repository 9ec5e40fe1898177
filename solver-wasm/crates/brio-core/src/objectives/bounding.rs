//! The three Bounding properties: keep a link inside an ellipsoid, an orientation within a cone of
//! rotations, a joint within a range. Each is 0 inside its region (and until a goal is set) and
//! grows quadratically outside it: `outside(e, s) = (max(e, 0) / s)²`, see [`crate::loss::outside`].

use nalgebra::{UnitQuaternion, Vector3};

use super::goal::{Ellipse, RotationRange, ScalarRange};
use super::rotation::rotation_error;
use super::Objective;
use crate::eval::EvalContext;
use crate::loss::outside;
use crate::robot::{add_joint_gradient, add_point_gradient, add_rotation_gradient};

/// Smallest semi-axis (m) of a bounding ellipsoid; a zero size in the goal means "1 mm".
const MIN_SEMI_AXIS: f64 = 1e-3;
/// Excess (fraction of the ellipsoid radius, or radians, or joint units) at which the cost is 1.
const OUTSIDE_SCALE: f64 = 0.1;

/// Ellipse goal `{translation c, rotation R, size s}` (semi-axes, m). With `u = diag(1/s) Rᵀ (p − c)`
/// for the link origin `p`: `cost = outside(‖u‖ − 1, 0.1)`, i.e. 0 inside the ellipsoid.
#[derive(Debug)]
pub struct PositionBounding {
    link: usize,
    region: Option<(Vector3<f64>, UnitQuaternion<f64>, Vector3<f64>)>,
}

impl PositionBounding {
    pub fn new(link: usize) -> Self {
        PositionBounding { link, region: None }
    }
}

impl Objective for PositionBounding {
    type Goal = Ellipse;

    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        let Some((center, rot, size)) = &self.region else { return 0.0 };
        let p = ctx.kin.link_position(self.link);
        let local = rot.inverse() * (p.coords - center);
        let u = local.component_div(size);
        let r = u.norm();
        let (cost, slope) = outside(r - 1.0, OUTSIDE_SCALE);
        if slope != 0.0 {
            let f = rot * (u.component_div(size) * (slope / r));
            add_point_gradient(ctx.model, ctx.kin, self.link, &p, &f, scale, grad);
        }
        cost
    }

    fn set_goal(&mut self, Ellipse { center, rotation, size }: Ellipse) {
        self.region = Some((center, rotation, size.map(|s| s.max(MIN_SEMI_AXIS))));
    }
}

/// RotationRange goal `{rotation, delta}`: with `θ` the angle between the link's orientation and
/// `rotation`, `cost = outside(θ − delta, 0.1)`.
#[derive(Debug)]
pub struct OrientationBounding {
    link: usize,
    range: Option<(UnitQuaternion<f64>, f64)>,
}

impl OrientationBounding {
    pub fn new(link: usize) -> Self {
        OrientationBounding { link, range: None }
    }
}

impl Objective for OrientationBounding {
    type Goal = RotationRange;

    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        let Some((center, delta)) = &self.range else { return 0.0 };
        let r = rotation_error(&ctx.kin.link_world[self.link].rotation, center);
        let theta = r.norm();
        let (cost, slope) = outside(theta - delta, OUTSIDE_SCALE);
        if slope != 0.0 {
            add_rotation_gradient(ctx.model, ctx.kin, self.link, &(r * (slope / theta)), scale, grad);
        }
        cost
    }

    fn set_goal(&mut self, RotationRange { rotation, delta }: RotationRange) {
        self.range = Some((rotation, delta));
    }
}

/// ScalarRange goal `{value, delta}`: `cost = outside(|q − value| − delta, 0.1)` for the joint value `q`.
#[derive(Debug)]
pub struct JointBounding {
    joint: usize,
    range: Option<(f64, f64)>,
}

impl JointBounding {
    pub fn new(joint: usize) -> Self {
        JointBounding { joint, range: None }
    }
}

impl Objective for JointBounding {
    type Goal = ScalarRange;

    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        let Some((value, delta)) = self.range else { return 0.0 };
        let e = ctx.kin.joint_values[self.joint] - value;
        let (cost, slope) = outside(e.abs() - delta, OUTSIDE_SCALE);
        add_joint_gradient(ctx.model, self.joint, slope * e.signum(), scale, grad);
        cost
    }

    fn set_goal(&mut self, ScalarRange { value, delta }: ScalarRange) {
        self.range = Some((value, delta));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::goals::{quaternion_xyzw, Goal};
    use crate::objectives::testing::{assert_gradient_matches_random, cost_at, give_goal, test_arm};
    use crate::robot::Kinematics;

    fn growing(costs: &[f64]) {
        assert_eq!(costs[0], 0.0, "zero inside: {costs:?}");
        assert!(costs.windows(2).all(|w| w[1] > w[0] || (w[0] == 0.0 && w[1] == 0.0)) && costs[costs.len() - 1] > 0.0, "{costs:?}");
    }

    #[test]
    fn position_bounding() {
        let model = test_arm();
        let tip = model.link_index("tip").unwrap();
        let p = Kinematics::new(&model).link_position(tip).coords;
        let x = vec![0.0; model.variable_count()];
        let mut obj = PositionBounding::new(tip);
        assert_eq!(cost_at(&model, &obj, &x), 0.0, "no goal: no bound");
        let rot = quaternion_xyzw(&UnitQuaternion::from_euler_angles(0.2, 0.1, 0.5));
        let costs: Vec<f64> = [0.0, 0.12, 0.2, 0.3]
            .iter()
            .map(|off| {
                give_goal(&mut obj, Goal::Ellipse { translation: (p + Vector3::new(*off, 0.0, 0.0)).into(), rotation: rot, size: [0.1, 0.05, 0.2] });
                cost_at(&model, &obj, &x)
            })
            .collect();
        growing(&costs);
        give_goal(&mut obj, Goal::Ellipse { translation: [0.1, 0.0, 0.3], rotation: rot, size: [0.1, 0.05, 0.0] });
        assert_gradient_matches_random(&model, &obj);
    }

    #[test]
    fn orientation_bounding() {
        let model = test_arm();
        let hand = model.link_index("hand").unwrap();
        let at = Kinematics::new(&model).link_world[hand].rotation;
        let x = vec![0.0; model.variable_count()];
        let mut obj = OrientationBounding::new(hand);
        let costs: Vec<f64> = [0.0, 0.35, 0.6, 1.0]
            .iter()
            .map(|a| {
                let c = UnitQuaternion::from_euler_angles(0.0, *a, 0.0) * at;
                give_goal(&mut obj, Goal::RotationRange { rotation: quaternion_xyzw(&c), delta: 0.3 });
                cost_at(&model, &obj, &x)
            })
            .collect();
        growing(&costs);
        give_goal(&mut obj, Goal::RotationRange { rotation: [0.3, 0.2, 0.1, 0.9], delta: 0.1 });
        assert_gradient_matches_random(&model, &obj);
    }

    #[test]
    fn joint_bounding() {
        let model = test_arm();
        let elbow = model.movable_joint_index("elbow").unwrap();
        let x = vec![0.0; model.variable_count()];
        let mut obj = JointBounding::new(elbow);
        let costs: Vec<f64> = [0.0, 0.25, 0.5, 0.9]
            .iter()
            .map(|v| {
                give_goal(&mut obj, Goal::ScalarRange { value: *v, delta: 0.2 });
                cost_at(&model, &obj, &x)
            })
            .collect();
        growing(&costs);
        give_goal(&mut obj, Goal::ScalarRange { value: 1.0, delta: 0.05 });
        assert_gradient_matches_random(&model, &obj);
    }
}
