//! The serialisable description of an objective (what JS sends) and how it is built against a
//! robot model: names resolved to indices once, here, so the per-frame loop never looks up a name.

use serde::{Deserialize, Serialize};

use super::center_of_mass::CenterOfMass;
use super::collision_avoidance::CollisionAvoidance;
use super::gravity::Gravity;
use super::joint_limits::JointLimits;
use super::position_match::PositionMatch;
use super::smoothness_macro::{SmoothnessMacro, SmoothnessParts};
use super::{AnyObjective, WeightedObjective};
use crate::error::{finite, non_negative, Num};
use crate::goals::Goal;
use crate::limits::MAX_FREQUENCY;
use crate::random::{hash_str, mix};
use crate::robot::RobotModel;
use crate::SolverError;

fn default_weight() -> f64 {
    1.0
}

/// An objective as callers describe it: `{ "name": "reach", "weight": 50, "kind": "PositionMatch",
/// "link": "panda_hand", "goal": { "type": "Translation", "value": [0.4, 0, 0.5] } }`.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[cfg_attr(feature = "typescript", derive(tsify::Tsify))]
#[serde(rename_all = "camelCase")]
pub struct ObjectiveSpec {
    /// Unique name; goals and weights are keyed by it.
    pub name: String,
    #[serde(default = "default_weight")]
    pub weight: f64,
    #[serde(flatten)]
    #[cfg_attr(feature = "typescript", tsify(type = "ObjectiveKind"))]
    pub kind: ObjectiveKind,
    /// Optional initial goal.
    #[serde(default)]
    #[cfg_attr(feature = "typescript", tsify(optional))]
    pub goal: Option<Goal>,
}

fn yes() -> bool {
    true
}

/// Which objective, with its link and joint parameters (JSON: `"kind": "<variant>"` plus the fields).
/// The goal type of each is in its doc and in its record of the app's catalog (`src/program/behaviors.ts`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "typescript", derive(tsify::Tsify))]
#[serde(tag = "kind")]
pub enum ObjectiveKind {
    /// Basic. Keeps links apart from each other and from environment shapes. No goal.
    CollisionAvoidance,
    /// Basic. Keeps actuated joints away from their position limits. No goal.
    JointLimits,
    /// Basic. Penalises joint velocity between frames. No goal.
    JointVelocityMinimization,
    /// Basic. Penalises joint acceleration. No goal.
    JointAccelerationMinimization,
    /// Basic. Penalises joint jerk. No goal.
    JointJerkMinimization,
    /// Basic. Penalises root (origin) velocity. No goal.
    OriginVelocityMinimization,
    /// Basic. Penalises root acceleration. No goal.
    OriginAccelerationMinimization,
    /// Basic. Penalises root jerk. No goal.
    OriginJerkMinimization,
    /// Basic. Velocity + acceleration + jerk of the chosen parts (all by default). No goal.
    SmoothnessMacro {
        #[serde(default = "yes")]
        joints: bool,
        #[serde(default = "yes")]
        origin: bool,
        #[serde(default = "yes")]
        links: bool,
    },
    /// Bounding. Ellipse goal.
    PositionBounding { link: String },
    /// Bounding. RotationRange goal.
    OrientationBounding { link: String },
    /// Bounding. ScalarRange goal.
    JointBounding { joint: String },
    /// Matching. Translation goal.
    PositionMatch { link: String },
    /// Matching. Rotation goal.
    OrientationMatch { link: String },
    /// Matching. Scalar goal (radians or metres).
    JointMatch { joint: String },
    /// Matching. Scalar goal (metres between the two link origins).
    DistanceMatch { link1: String, link2: String },
    /// Mirroring. Translation goal (offset).
    PositionMirroring { link1: String, link2: String },
    /// Mirroring. Rotation goal (offset in link2's frame).
    OrientationMirroring { link1: String, link2: String },
    /// Mirroring. Scalar goal (offset).
    JointMirroring { joint1: String, joint2: String },
    /// Liveliness. Size goal (per-axis amplitude, m); `frequency` in cycles per second.
    PositionLiveliness { link: String, frequency: f64 },
    /// Liveliness. Size goal (per-axis amplitude, rad).
    OrientationLiveliness { link: String, frequency: f64 },
    /// Liveliness. Scalar goal (amplitude).
    JointLiveliness { joint: String, frequency: f64 },
    /// Liveliness. Scalar goal (amplitude of the distance change, m).
    RelativeMotionLiveliness { link1: String, link2: String, frequency: f64 },
    /// Force. The link sags under gravity. No goal.
    Gravity { link: String },
    /// Extend-level example. Translation goal for the robot's centre of mass.
    CenterOfMass,
}

fn frequency(name: &str, f: f64) -> Result<f64, SolverError> {
    let field = format!("frequency of '{name}'");
    let f = finite(&field, f)?;
    if f <= 0.0 || f > MAX_FREQUENCY {
        return Err(SolverError::InvalidNumber { field, reason: format!("{} must be > 0 and at most {} (cycles per second)", Num(f), Num(MAX_FREQUENCY)) });
    }
    Ok(f)
}

impl ObjectiveKind {
    /// Builds the objective; `name` names it in errors, `seed` seeds its noise (if any).
    fn build(&self, model: &RobotModel, name: &str, seed: u64) -> Result<Box<dyn AnyObjective>, SolverError> {
        use super::bounding::*;
        use super::liveliness::*;
        use super::matching::*;
        use super::mirroring::*;
        use super::motion_minimization::{MotionMinimization as Motion, Order};
        use ObjectiveKind as K;
        let link = |n: &str| model.link_index(n);
        let joint = |n: &str| model.movable_joint_index(n);
        Ok(match self {
            K::CollisionAvoidance => Box::new(CollisionAvoidance),
            K::JointLimits => Box::new(JointLimits::new(model)),
            K::JointVelocityMinimization => Box::new(Motion::joints(model, Order::Velocity)),
            K::JointAccelerationMinimization => Box::new(Motion::joints(model, Order::Acceleration)),
            K::JointJerkMinimization => Box::new(Motion::joints(model, Order::Jerk)),
            K::OriginVelocityMinimization => Box::new(Motion::origin(Order::Velocity)),
            K::OriginAccelerationMinimization => Box::new(Motion::origin(Order::Acceleration)),
            K::OriginJerkMinimization => Box::new(Motion::origin(Order::Jerk)),
            K::SmoothnessMacro { joints, origin, links } => {
                Box::new(SmoothnessMacro::new(model, SmoothnessParts { joints: *joints, origin: *origin, links: *links }))
            }
            K::PositionBounding { link: l } => Box::new(PositionBounding::new(link(l)?)),
            K::OrientationBounding { link: l } => Box::new(OrientationBounding::new(link(l)?)),
            K::JointBounding { joint: j } => Box::new(JointBounding::new(joint(j)?)),
            K::PositionMatch { link: l } => Box::new(PositionMatch::new(link(l)?)),
            K::OrientationMatch { link: l } => Box::new(OrientationMatch::new(link(l)?)),
            K::JointMatch { joint: j } => Box::new(JointMatch::new(joint(j)?)),
            K::DistanceMatch { link1, link2 } => Box::new(DistanceMatch::new(link(link1)?, link(link2)?)),
            K::PositionMirroring { link1, link2 } => Box::new(PositionMirroring::new(link(link1)?, link(link2)?)),
            K::OrientationMirroring { link1, link2 } => Box::new(OrientationMirroring::new(link(link1)?, link(link2)?)),
            K::JointMirroring { joint1, joint2 } => Box::new(JointMirroring::new(joint(joint1)?, joint(joint2)?)),
            K::PositionLiveliness { link: l, frequency: f } => Box::new(PositionLiveliness::new(link(l)?, frequency(name, *f)?, seed)),
            K::OrientationLiveliness { link: l, frequency: f } => Box::new(OrientationLiveliness::new(link(l)?, frequency(name, *f)?, seed)),
            K::JointLiveliness { joint: j, frequency: f } => Box::new(JointLiveliness::new(joint(j)?, frequency(name, *f)?, seed)),
            K::RelativeMotionLiveliness { link1, link2, frequency: f } => {
                Box::new(RelativeMotionLiveliness::new(link(link1)?, link(link2)?, frequency(name, *f)?, seed))
            }
            K::Gravity { link: l } => Box::new(Gravity::new(link(l)?)),
            K::CenterOfMass => Box::new(CenterOfMass::new(model)),
        })
    }
}

impl ObjectiveKind {
    /// Every kind's name as JSON spells it (`"kind": "<name>"`), read from the deserializer itself
    /// so that the list cannot drift from the enum: it asks for a kind nobody has, and serde's
    /// "unknown variant" report carries every accepted name. The app's behaviour catalog is
    /// checked against this list (`objectiveKinds()` in wasm).
    pub fn names() -> &'static [&'static str] {
        let ask = serde::de::value::MapDeserializer::<_, VariantNames>::new(std::iter::once(("kind", "")));
        match ObjectiveKind::deserialize(ask) {
            Err(VariantNames(Some(names))) => names,
            _ => &[],
        }
    }
}

/// The error type of [`ObjectiveKind::names`]'s question: keeps the list of accepted variants.
#[derive(Debug)]
struct VariantNames(Option<&'static [&'static str]>);

impl std::fmt::Display for VariantNames {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "objective kinds: {:?}", self.0)
    }
}

impl std::error::Error for VariantNames {}

impl serde::de::Error for VariantNames {
    fn custom<T: std::fmt::Display>(_: T) -> Self {
        VariantNames(None)
    }

    fn unknown_variant(_: &str, expected: &'static [&'static str]) -> Self {
        VariantNames(Some(expected))
    }
}

impl ObjectiveSpec {
    /// Resolves names against `model`, checks the weight and applies the initial goal. `seed` is
    /// the solver seed; each objective's noise seed mixes it with the objective's name.
    pub fn build(&self, model: &RobotModel, seed: u64) -> Result<WeightedObjective, SolverError> {
        if self.name.trim().is_empty() {
            return Err(SolverError::invalid_input("an objective has an empty name"));
        }
        let weight = non_negative(&format!("weight of '{}'", self.name), self.weight)?;
        let mut built = WeightedObjective { name: self.name.clone(), weight, objective: self.kind.build(model, &self.name, mix(seed ^ hash_str(&self.name)))? };
        if let Some(goal) = &self.goal {
            built.try_set_goal(goal)?;
        }
        Ok(built)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_lists_every_kind_the_deserializer_accepts() {
        let names = ObjectiveKind::names();
        assert!(names.contains(&"CenterOfMass") && names.contains(&"PositionMatch") && names.contains(&"SmoothnessMacro"), "{names:?}");
        for name in names {
            // Each is a known variant: parsing fails, if at all, on a missing parameter.
            let parsed = serde_json::from_str::<ObjectiveKind>(&format!(r#"{{"kind":"{name}"}}"#));
            if let Err(e) = parsed {
                assert!(e.to_string().starts_with("missing field"), "{name}: {e}");
            }
        }
    }
}
