//! What a solve returns.

use serde::{Deserialize, Serialize};

pub use crate::history::{History, NOMINAL_STEP};

/// A rigid transform at the boundary: metres and an `[x, y, z, w]` unit quaternion.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "typescript", derive(tsify::Tsify))]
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
#[cfg_attr(feature = "typescript", derive(tsify::Tsify))]
pub struct LinkFrame {
    pub link: String,
    pub world: Transform,
    pub local: Transform,
}

/// A named value (joint positions including mimics).
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(feature = "typescript", derive(tsify::Tsify))]
pub struct NamedValue {
    pub name: String,
    pub value: f64,
}

/// The closest approach of two collision bodies (links or environment shapes).
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(feature = "typescript", derive(tsify::Tsify))]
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
#[cfg_attr(feature = "typescript", derive(tsify::Tsify))]
pub struct ObjectiveCost {
    pub name: String,
    /// Unweighted cost (0 = satisfied).
    pub cost: f64,
    pub weight: f64,
}

/// The result of a solve (paper Table 2, plus a solve report).
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(feature = "typescript", derive(tsify::Tsify))]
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
