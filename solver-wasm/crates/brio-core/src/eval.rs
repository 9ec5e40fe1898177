//! What one evaluation of the cost reads. Shared by the objectives and the collision world (whose
//! Collision Avoidance cost the objectives call), so it lives above both.

use crate::collision::CollisionWorld;
use crate::robot::{Kinematics, RobotModel};
use crate::state::History;

/// Everything an objective may read during one evaluation. Forward kinematics is computed once
/// per evaluation, before any objective runs.
#[derive(Debug, Clone, Copy)]
pub struct EvalContext<'a> {
    pub model: &'a RobotModel,
    pub kin: &'a Kinematics,
    /// The variable vector being evaluated: `[x, y, z, roll, pitch, yaw, joints…]`.
    pub x: &'a [f64],
    /// Previously solved frames, newest first, with the real time steps between them.
    pub history: &'a History,
    /// Time of the frame being solved, seconds.
    pub time: f64,
    /// Collision bodies and checked pairs (read by Collision Avoidance).
    pub collision: &'a CollisionWorld,
}
