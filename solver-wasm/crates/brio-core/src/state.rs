//! What a solve returns, and the short history of solved frames that smoothness terms read.

use serde::Serialize;

/// The nominal frame period (s) used to express velocities as "displacement per frame".
pub const NOMINAL_STEP: f64 = 1.0 / 60.0;
/// Smallest time step (s) the solver divides by; guards repeated timestamps.
pub const MIN_STEP: f64 = 1.0e-3;
/// Frames kept for velocity (1), acceleration (2) and jerk (3) terms.
pub const HISTORY_LEN: usize = 3;

/// Previously solved variable vectors, newest first, and the time steps between them:
/// `step(0)` is from the newest previous frame to the frame being solved.
#[derive(Debug, Clone, Default)]
pub struct History {
    frames: Vec<Vec<f64>>,
    steps: Vec<f64>,
}

impl History {
    #[cfg(test)]
    pub(crate) fn with_previous(prev: Vec<f64>, dt: f64) -> History {
        History { frames: vec![prev], steps: vec![dt.max(MIN_STEP)] }
    }

    /// The `k`-th previous frame (0 = newest), if there is one.
    pub fn previous(&self, k: usize) -> Option<&[f64]> {
        self.frames.get(k).map(Vec::as_slice)
    }

    /// The time step ending at frame `k - 1` (0 = ending at the frame being solved), seconds.
    pub fn step(&self, k: usize) -> f64 {
        self.steps.get(k).copied().unwrap_or(NOMINAL_STEP)
    }

    pub fn len(&self) -> usize {
        self.frames.len()
    }

    pub fn is_empty(&self) -> bool {
        self.frames.is_empty()
    }

    /// Sets the step from the newest frame to the one about to be solved.
    pub(crate) fn set_current_step(&mut self, dt: f64) {
        if let Some(s) = self.steps.first_mut() {
            *s = dt.max(MIN_STEP);
        }
    }

    /// Records a solved frame as the newest; the step to the next frame is set later.
    pub(crate) fn push_newest(&mut self, x: Vec<f64>) {
        self.frames.insert(0, x);
        self.steps.insert(0, NOMINAL_STEP);
        self.frames.truncate(HISTORY_LEN);
        self.steps.truncate(HISTORY_LEN);
    }

    #[cfg(test)]
    pub(crate) fn push_oldest(&mut self, x: Vec<f64>, dt: f64) {
        self.frames.push(x);
        self.steps.push(dt.max(MIN_STEP));
    }
}

/// A rigid transform at the boundary: metres and an `[x, y, z, w]` unit quaternion.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Transform {
    pub translation: [f64; 3],
    pub rotation: [f64; 4],
}

impl From<&nalgebra::Isometry3<f64>> for Transform {
    fn from(iso: &nalgebra::Isometry3<f64>) -> Self {
        Transform { translation: iso.translation.vector.into(), rotation: crate::goals::quaternion_xyzw(&iso.rotation) }
    }
}

/// One link's pose in the world and relative to its parent link.
#[derive(Debug, Clone, Serialize)]
pub struct LinkFrame {
    pub link: String,
    pub world: Transform,
    pub local: Transform,
}

/// A named value (joint positions including mimics).
#[derive(Debug, Clone, Serialize)]
pub struct NamedValue {
    pub name: String,
    pub value: f64,
}

/// The closest approach of two collision bodies (links or environment shapes).
#[derive(Debug, Clone, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Proximity {
    pub shape1: String,
    pub shape2: String,
    /// Signed distance, metres (negative when penetrating).
    pub distance: f64,
    /// Closest points on each body, world frame.
    pub points: [[f64; 3]; 2],
}

/// One objective's contribution to the last solve.
#[derive(Debug, Clone, Serialize)]
pub struct ObjectiveCost {
    pub name: String,
    /// Unweighted cost (0 = satisfied).
    pub cost: f64,
    pub weight: f64,
}

/// The result of a solve (paper Table 2, plus a solve report).
#[derive(Debug, Clone, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct State {
    pub time: f64,
    /// Actuated joint values in the announced order (`Solver::joint_names`).
    pub joint_values: Vec<f64>,
    /// Every movable joint, mimics included.
    pub joints: Vec<NamedValue>,
    /// Root (base) pose.
    pub origin: Transform,
    pub frames: Vec<LinkFrame>,
    pub proximity: Vec<Proximity>,
    /// Mass-weighted centre of the links' inertial origins, world frame. When the URDF gives no
    /// masses at all, the plain average of the link origins.
    pub center_of_mass: [f64; 3],
    pub costs: Vec<ObjectiveCost>,
    pub total_cost: f64,
    pub iterations: usize,
    pub converged: bool,
}
