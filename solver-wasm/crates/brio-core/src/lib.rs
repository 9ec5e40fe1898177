//! # brio-core
//!
//! Brio's motion solver in pure Rust (no wasm-bindgen here; see the `brio-wasm` facade).
//! A [`Solver`] is built from URDF text and a list of named, weighted [`ObjectiveSpec`]s (the
//! paper's Behavior Properties), then [`Solver::solve`] is called once per frame with the frame's
//! time and any goal or weight changes. Every objective has an analytic gradient; the optimiser is
//! a bounded quasi-Newton method warm-started from the previous frame.
//!
//! Units: metres, radians, seconds. Quaternions `[x, y, z, w]`. Robot base frame, Z up.

mod boundary;
mod capture;
mod collision;
mod error;
mod eval;
mod goal_input;
mod goals;
mod history;
pub mod limits;
mod loss;
mod noise;
mod objectives;
mod random;
mod robot;
mod solve;
mod solver;
mod state;

// The solver, what it is built from and what it returns: the types of the wasm boundary (each
// with its TypeScript declaration under the `typescript` feature).
pub use collision::{CollisionPair, CollisionSettings, PairExclusion, ShapeGeometry, ShapeSpec, ShapeUpdate};
pub use error::SolverError;
pub use goals::Goal;
pub use objectives::{ObjectiveKind, ObjectiveSpec};
pub use robot::{JointInfo, JointKind, RobotInfo};
pub use solve::{RootBound, RootBounds, SolveOptions};
pub use solver::{SolveInput, Solver, SolverConfig};
pub use state::{LinkFrame, NamedValue, ObjectiveCost, Proximity, State, Transform};

// The kinematic model on its own (`inspectUrdf`; forward kinematics checked by the tests), the
// warm-up's robot and the seeded generator the tests draw poses from.
pub use objectives::test_arm_urdf::TEST_ARM_URDF;
pub use random::SplitMix64;
pub use robot::{JointDrive, Kinematics, RobotModel, ROOT_VARS};
