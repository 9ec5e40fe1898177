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

pub use collision::{barrier, CollisionPair, CollisionSettings, PairExclusion, CollisionWorld, ShapeGeometry, ShapeSpec, ShapeUpdate, WORLD_FRAME};
pub use error::SolverError;
pub use goals::{Goal, GoalType};
pub use objectives::test_arm_urdf::TEST_ARM_URDF;
pub use eval::EvalContext;
pub use objectives::{Objective, ObjectiveKind, ObjectiveSpec, WeightedObjective};
pub use robot::{
    add_joint_gradient, add_point_gradient, add_point_gradients, add_rotation_gradient, CollisionGeometry, Joint, JointDrive, JointKind,
    JointInfo, Kinematics, Link, LinkCollision, RobotInfo, RobotModel, ROOT_VARS,
};
pub use solve::{Lbfgsb, MinimizeReport, RootBound, RootBounds, SolveOptions};
pub use noise::{gradient_noise, TimeNoise};
pub use random::SplitMix64;
pub use solver::{SolveInput, Solver, SolverConfig};
pub use state::{History, LinkFrame, NamedValue, ObjectiveCost, Proximity, State, Transform, NOMINAL_STEP};
