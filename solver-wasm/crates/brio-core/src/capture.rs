//! Turning the solved pose into the [`State`] callers receive.

use crate::eval::EvalContext;
use crate::objectives::center_of_mass::{center_of_mass, mass_parts};
use crate::objectives::WeightedObjective;
use crate::robot::{Kinematics, RobotModel, ROOT_VARS};
use crate::state::{LinkFrame, NamedValue, ObjectiveCost, State, Transform};

/// Every link's world pose and pose relative to its parent link, at kinematics `kin`.
pub(crate) fn link_frames(model: &RobotModel, kin: &Kinematics) -> Vec<LinkFrame> {
    model
        .links
        .iter()
        .enumerate()
        .map(|(i, l)| {
            let world = kin.link_world[i];
            let local = match l.parent_joint {
                Some(j) => kin.link_world[model.joints[j].parent_link].inverse() * world,
                None => world,
            };
            LinkFrame { link: l.name.clone(), world: (&world).into(), local: (&local).into() }
        })
        .collect()
}

/// The state at `ctx` (kinematics already updated): frames, joints, origin, proximity, centre of
/// mass, and each objective's unweighted cost.
pub(crate) fn capture_state(ctx: &EvalContext<'_>, objectives: &[WeightedObjective], iterations: usize, converged: bool, proximity: bool) -> State {
    let (model, kin) = (ctx.model, ctx.kin);
    let mut scratch = vec![0.0; ctx.x.len()];
    let costs: Vec<ObjectiveCost> =
        objectives.iter().map(|o| ObjectiveCost { name: o.name.clone(), cost: o.objective.evaluate(ctx, 0.0, &mut scratch), weight: o.weight }).collect();
    let frames = link_frames(model, kin);
    let joints = model
        .joints
        .iter()
        .enumerate()
        .filter(|(_, j)| j.kind.is_movable())
        .map(|(i, j)| NamedValue { name: j.name.clone(), value: kin.joint_values[i] })
        .collect();
    State {
        time: ctx.time,
        joint_values: ctx.x[ROOT_VARS..].to_vec(),
        joints,
        origin: Transform::from(&kin.root),
        frames,
        proximity: if proximity { ctx.collision.proximity(model, kin) } else { Vec::new() },
        center_of_mass: center_of_mass(&mass_parts(model), kin).into(),
        total_cost: costs.iter().map(|c| c.cost * c.weight).sum(),
        costs,
        iterations,
        converged,
    }
}
