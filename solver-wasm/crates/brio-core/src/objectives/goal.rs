//! The typed goal of each objective. An objective names its goal once (`type Goal = Translation;`)
//! and receives it as that type; the conversion from the [`Goal`] callers send happens here, in
//! one place, and a goal of another type is an error ([`WrongGoal`]), never ignored.

use nalgebra::{UnitQuaternion, Vector3};

use crate::goals::{unit_quaternion_unchecked, Goal, GoalType};

/// A goal type an objective can take: which [`GoalType`] it is and how it is read from a
/// validated [`Goal`] (`None` when the goal is of another type).
pub trait GoalValue: Sized {
    /// `None` for [`NoGoal`].
    const TYPE: Option<GoalType>;
    fn from_goal(goal: &Goal) -> Option<Self>;
}

/// A goal of the wrong type for an objective: what it takes (`None`: no goal) and what it got.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct WrongGoal {
    pub expected: Option<GoalType>,
    pub got: GoalType,
}

/// Reads `goal` as the objective's goal type `G`.
pub fn typed_goal<G: GoalValue>(goal: &Goal) -> Result<G, WrongGoal> {
    G::from_goal(goal).ok_or(WrongGoal { expected: G::TYPE, got: goal.goal_type() })
}

/// The goal of an objective that takes none: no value exists, so `set_goal` is never called.
#[derive(Debug)]
pub enum NoGoal {}

/// A point (m, base frame), or an offset between two points.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Translation(pub Vector3<f64>);

/// An orientation, or an orientation offset.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rotation(pub UnitQuaternion<f64>);

/// A number: radians, metres or an amplitude, depending on the objective.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scalar(pub f64);

/// Per-axis extents (amplitudes), each ≥ 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Size(pub Vector3<f64>);

/// An ellipsoid: centre, orientation and semi-axes (m, ≥ 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ellipse {
    pub center: Vector3<f64>,
    pub rotation: UnitQuaternion<f64>,
    pub size: Vector3<f64>,
}

/// Orientations within `delta` radians of `rotation`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotationRange {
    pub rotation: UnitQuaternion<f64>,
    pub delta: f64,
}

/// Values within `delta` of `value`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScalarRange {
    pub value: f64,
    pub delta: f64,
}

impl GoalValue for NoGoal {
    const TYPE: Option<GoalType> = None;
    fn from_goal(_: &Goal) -> Option<Self> {
        None
    }
}

impl GoalValue for Translation {
    const TYPE: Option<GoalType> = Some(GoalType::Translation);
    fn from_goal(goal: &Goal) -> Option<Self> {
        match goal {
            Goal::Translation { value } => Some(Translation(Vector3::from(*value))),
            _ => None,
        }
    }
}

impl GoalValue for Rotation {
    const TYPE: Option<GoalType> = Some(GoalType::Rotation);
    fn from_goal(goal: &Goal) -> Option<Self> {
        match goal {
            Goal::Rotation { value } => Some(Rotation(unit_quaternion_unchecked(*value))),
            _ => None,
        }
    }
}

impl GoalValue for Scalar {
    const TYPE: Option<GoalType> = Some(GoalType::Scalar);
    fn from_goal(goal: &Goal) -> Option<Self> {
        match goal {
            Goal::Scalar { value } => Some(Scalar(*value)),
            _ => None,
        }
    }
}

impl GoalValue for Size {
    const TYPE: Option<GoalType> = Some(GoalType::Size);
    fn from_goal(goal: &Goal) -> Option<Self> {
        match goal {
            Goal::Size { value } => Some(Size(Vector3::from(*value))),
            _ => None,
        }
    }
}

impl GoalValue for Ellipse {
    const TYPE: Option<GoalType> = Some(GoalType::Ellipse);
    fn from_goal(goal: &Goal) -> Option<Self> {
        match goal {
            Goal::Ellipse { translation, rotation, size } => {
                Some(Ellipse { center: Vector3::from(*translation), rotation: unit_quaternion_unchecked(*rotation), size: Vector3::from(*size) })
            }
            _ => None,
        }
    }
}

impl GoalValue for RotationRange {
    const TYPE: Option<GoalType> = Some(GoalType::RotationRange);
    fn from_goal(goal: &Goal) -> Option<Self> {
        match goal {
            Goal::RotationRange { rotation, delta } => Some(RotationRange { rotation: unit_quaternion_unchecked(*rotation), delta: *delta }),
            _ => None,
        }
    }
}

impl GoalValue for ScalarRange {
    const TYPE: Option<GoalType> = Some(GoalType::ScalarRange);
    fn from_goal(goal: &Goal) -> Option<Self> {
        match goal {
            Goal::ScalarRange { value, delta } => Some(ScalarRange { value: *value, delta: *delta }),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One goal of every type.
    fn every_goal() -> Vec<Goal> {
        let q = [0.0, 0.0, 0.0, 1.0];
        vec![
            Goal::Translation { value: [0.1, 0.2, 0.3] },
            Goal::Rotation { value: q },
            Goal::Scalar { value: 0.5 },
            Goal::Size { value: [0.1, 0.1, 0.1] },
            Goal::Ellipse { translation: [0.0; 3], rotation: q, size: [0.2; 3] },
            Goal::RotationRange { rotation: q, delta: 0.3 },
            Goal::ScalarRange { value: 0.1, delta: 0.2 },
        ]
    }

    /// `G` reads exactly the goals of its `TYPE` and refuses every other, naming both types.
    fn reads_only_its_type<G: GoalValue>() {
        for goal in every_goal() {
            let read = typed_goal::<G>(&goal);
            if G::TYPE == Some(goal.goal_type()) {
                assert!(read.is_ok(), "{:?} refused {goal:?}", G::TYPE);
            } else {
                assert_eq!(read.err(), Some(WrongGoal { expected: G::TYPE, got: goal.goal_type() }));
            }
        }
    }

    #[test]
    fn every_goal_value_reads_only_its_own_type() {
        reads_only_its_type::<NoGoal>();
        reads_only_its_type::<Translation>();
        reads_only_its_type::<Rotation>();
        reads_only_its_type::<Scalar>();
        reads_only_its_type::<Size>();
        reads_only_its_type::<Ellipse>();
        reads_only_its_type::<RotationRange>();
        reads_only_its_type::<ScalarRange>();
    }
}
