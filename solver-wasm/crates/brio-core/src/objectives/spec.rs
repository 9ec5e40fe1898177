//! The serialisable description of an objective (what JS sends) and how it is built against a
//! robot model: names resolved to indices once, here, so the per-frame loop never looks up a name.

use serde::{Deserialize, Serialize};

use super::joint_limits::JointLimits;
use super::joint_velocity::JointVelocityMinimization;
use super::position_match::PositionMatch;
use super::{Objective, WeightedObjective};
use crate::error::finite;
use crate::goals::Goal;
use crate::robot::RobotModel;
use crate::SolverError;

fn default_weight() -> f64 {
    1.0
}

/// An objective as callers describe it: `{ "name": "reach", "weight": 50, "kind": "PositionMatch",
/// "link": "panda_hand", "goal": { "type": "Translation", "value": [0.4, 0, 0.5] } }`.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct ObjectiveSpec {
    /// Unique name; goals and weights are keyed by it.
    pub name: String,
    #[serde(default = "default_weight")]
    pub weight: f64,
    #[serde(flatten)]
    pub kind: ObjectiveKind,
    /// Optional initial goal.
    #[serde(default)]
    pub goal: Option<Goal>,
}

/// Which objective, with its link and joint parameters.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(tag = "kind")]
pub enum ObjectiveKind {
    /// Keeps actuated joints away from their position limits.
    JointLimits,
    /// Penalises joint velocity between frames.
    JointVelocityMinimization,
    /// Moves a link's origin onto a Translation goal.
    PositionMatch { link: String },
}

impl ObjectiveKind {
    fn build(&self, model: &RobotModel) -> Result<Box<dyn Objective>, SolverError> {
        Ok(match self {
            ObjectiveKind::JointLimits => Box::new(JointLimits::new(model)),
            ObjectiveKind::JointVelocityMinimization => Box::new(JointVelocityMinimization::new(model)),
            ObjectiveKind::PositionMatch { link } => Box::new(PositionMatch::new(model.link_index(link)?)),
        })
    }
}

impl ObjectiveSpec {
    /// Resolves names against `model`, checks the weight and applies the initial goal.
    pub fn build(&self, model: &RobotModel) -> Result<WeightedObjective, SolverError> {
        if self.name.trim().is_empty() {
            return Err(SolverError::invalid_input("an objective has an empty name"));
        }
        let weight = finite(&format!("weight of '{}'", self.name), self.weight)?;
        if weight < 0.0 {
            return Err(SolverError::InvalidNumber {
                field: format!("weight of '{}'", self.name),
                reason: format!("{weight} is negative"),
            });
        }
        let mut built = WeightedObjective { name: self.name.clone(), weight, objective: self.kind.build(model)? };
        if let Some(goal) = &self.goal {
            built.try_set_goal(goal)?;
        }
        Ok(built)
    }
}
