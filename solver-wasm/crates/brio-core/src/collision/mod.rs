//! Collision: URDF primitives and user shapes (parry3d-f64, used only inside this module), the
//! self-collision pairs worth checking, the Collision Avoidance barrier and proximity reports.
//! Axis convention everywhere: cylinders and capsules along local Z, as in URDF.

mod barrier;
mod body;
mod capsule;
mod hull;
mod memo;
mod pairs;
mod proximity;
mod settings;
mod shape;
mod world;

#[cfg(test)]
mod tests;

pub use pairs::{CollisionPair, PairExclusion};
pub use settings::CollisionSettings;
pub use shape::{ShapeGeometry, ShapeSpec, ShapeUpdate};
pub use world::CollisionWorld;
