//! Center of Mass: move the robot's mass-weighted centre onto a point. The Extend-level worked
//! example of ARCHITECTURE.md ("Adding an objective").

use nalgebra::{Point3, Vector3};

use super::goal::Translation;
use super::targets::point_target_cost;
use super::Objective;
use crate::eval::EvalContext;
use crate::robot::{Kinematics, RobotModel};

/// With `c = Σ mᵢ pᵢ / Σ mᵢ` over the links' world centres of mass `pᵢ` (from URDF `<inertial>`;
/// when no link has a mass, every link origin counts equally):
/// `cost = groove_spatial(‖c − goal‖²)`, Translation goal (m), (0, 0, 0) until set.
/// Gradient: `∂c/∂x = Σ (mᵢ/M) ∂pᵢ/∂x`, through each massive link ([`point_target_cost`]).
#[derive(Debug)]
pub struct CenterOfMass {
    /// (link, weight mᵢ/M, centre of mass in the link frame)
    parts: Vec<(usize, f64, Point3<f64>)>,
    goal: Vector3<f64>,
}

impl CenterOfMass {
    pub fn new(model: &RobotModel) -> Self {
        CenterOfMass { parts: mass_parts(model), goal: Vector3::zeros() }
    }
}

/// The links that carry mass, with their share of the total and local centre of mass. Without any
/// mass every link origin gets an equal share.
pub(crate) fn mass_parts(model: &RobotModel) -> Vec<(usize, f64, Point3<f64>)> {
    let total: f64 = model.links.iter().map(|l| l.mass).sum();
    if total <= 0.0 {
        let share = 1.0 / model.links.len() as f64;
        return (0..model.links.len()).map(|i| (i, share, Point3::origin())).collect();
    }
    model.links.iter().enumerate().filter(|(_, l)| l.mass > 0.0).map(|(i, l)| (i, l.mass / total, l.center_of_mass)).collect()
}

/// The world centre of mass for the current kinematics.
pub(crate) fn center_of_mass(parts: &[(usize, f64, Point3<f64>)], kin: &Kinematics) -> Vector3<f64> {
    parts.iter().fold(Vector3::zeros(), |acc, (link, share, local)| acc + (kin.link_world[*link] * local).coords * *share)
}

impl Objective for CenterOfMass {
    type Goal = Translation;

    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        let points = self.parts.iter().map(|&(link, share, local)| (link, ctx.kin.link_world[link] * local, share));
        point_target_cost(ctx, points, &self.goal, scale, grad)
    }

    fn set_goal(&mut self, Translation(goal): Translation) {
        self.goal = goal;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objectives::testing::{assert_gradient_matches_random, cost_at, test_arm};

    #[test]
    fn zero_at_the_current_centre_and_growing_away() {
        let model = test_arm();
        let mut obj = CenterOfMass::new(&model);
        let x = vec![0.0; model.variable_count()];
        let c = center_of_mass(&obj.parts, &Kinematics::new(&model));
        // base (2 kg at z 0.05) and upper (1 kg at 0.1 + 0.15): (2·0.05 + 1·0.25) / 3
        assert!((c.z - (2.0 * 0.05 + 0.25) / 3.0).abs() < 1e-12, "{c}");
        obj.set_goal(Translation(c));
        assert!(cost_at(&model, &obj, &x) < 1e-15);
        obj.set_goal(Translation(c + Vector3::new(0.05, 0.0, 0.0)));
        let c1 = cost_at(&model, &obj, &x);
        obj.set_goal(Translation(c + Vector3::new(0.1, 0.0, 0.0)));
        assert!(cost_at(&model, &obj, &x) > c1 && c1 > 0.0);
        assert_gradient_matches_random(&model, &obj);
    }

    #[test]
    fn without_masses_every_link_counts_equally() {
        let model = crate::robot::RobotModel::from_urdf_str(
            r#"<robot name="r"><link name="a"/><link name="b"/><joint name="j" type="fixed"><parent link="a"/><child link="b"/><origin xyz="0 0 1"/></joint></robot>"#,
        )
        .unwrap();
        let parts = mass_parts(&model);
        assert!((center_of_mass(&parts, &Kinematics::new(&model)).z - 0.5).abs() < 1e-12);
    }
}
