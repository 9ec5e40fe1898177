//! Per-frame box bounds: joint limits, velocity limits over the real time step, root bounds.

use super::options::RootBounds;
use crate::robot::{RobotModel, ROOT_VARS};

/// Fills `lo` / `hi` for the frame about to be solved. With a previous frame `prev` and time step
/// `dt`, each joint may move at most `max_velocity · dt` from where it was, so the robot never
/// exceeds its URDF velocity limits between frames.
pub(crate) fn frame_bounds(model: &RobotModel, root: &RootBounds, prev: Option<&[f64]>, dt: f64, lo: &mut [f64], hi: &mut [f64]) {
    for (v, b) in root.iter().enumerate() {
        lo[v] = b.value - b.delta;
        hi[v] = b.value + b.delta;
    }
    for v in ROOT_VARS..model.variable_count() {
        let (mut l, mut h) = model.variable_limits(v);
        if let Some(prev) = prev {
            let reach = model.variable_max_velocity(v) * dt;
            if reach.is_finite() {
                // Where the joint was, clamped into its limits (an initial state may lie outside).
                let from = prev[v].clamp(l, h);
                l = l.max(from - reach);
                h = h.min(from + reach);
            }
        }
        lo[v] = l;
        hi[v] = h;
    }
}
