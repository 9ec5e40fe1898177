//! Goal values that objectives chase. JSON shape: `{ "type": "Translation", "value": [x, y, z] }`.
//! Quaternions are `[x, y, z, w]` and are normalised on input; a zero quaternion is an error.

use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

use crate::boundary::within;
use crate::error::{finite, non_negative};
use crate::limits::MAX_COORDINATE;
use crate::SolverError;

/// A goal, as sent by callers. Call [`Goal::validated`] before use. Read by the hand-written
/// `Deserialize` of `goal_input.rs` (errors with the path into the goal; unknown fields refused);
/// the serde attributes here give the JSON it writes and its TypeScript declaration.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "typescript", derive(tsify::Tsify))]
#[serde(tag = "type")]
pub enum Goal {
    /// A point in metres, robot base frame.
    Translation { value: [f64; 3] },
    /// An orientation `[x, y, z, w]`.
    Rotation { value: [f64; 4] },
    /// A number (radians, metres, or a unitless amplitude depending on the objective).
    Scalar { value: f64 },
    /// Per-axis extents, each ≥ 0.
    Size { value: [f64; 3] },
    /// An ellipsoid region: centre, orientation and per-axis semi-axes (metres, ≥ 0).
    Ellipse { translation: [f64; 3], rotation: [f64; 4], size: [f64; 3] },
    /// Orientations within `delta` radians of `rotation`.
    RotationRange { rotation: [f64; 4], delta: f64 },
    /// Values within `delta` of `value`.
    ScalarRange { value: f64, delta: f64 },
}

/// The closed set of goal kinds, for "expected X, got Y" messages (and a goal's "type").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
pub enum GoalType {
    Translation,
    Rotation,
    Scalar,
    Size,
    Ellipse,
    RotationRange,
    ScalarRange,
}

impl GoalType {
    pub fn name(self) -> &'static str {
        match self {
            GoalType::Translation => "Translation",
            GoalType::Rotation => "Rotation",
            GoalType::Scalar => "Scalar",
            GoalType::Size => "Size",
            GoalType::Ellipse => "Ellipse",
            GoalType::RotationRange => "RotationRange",
            GoalType::ScalarRange => "ScalarRange",
        }
    }
}

/// Normalises an `[x, y, z, w]` quaternion, rejecting zero and non-finite ones.
pub fn unit_quaternion(field: &str, q: [f64; 4]) -> Result<UnitQuaternion<f64>, SolverError> {
    for v in q {
        finite(field, v)?;
    }
    let raw = Quaternion::new(q[3], q[0], q[1], q[2]);
    // Huge components overflow the norm: those are scaled by the largest first (only those, so
    // that ordinary quaternions normalise exactly as before).
    let scale = q.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let raw = if raw.norm().is_finite() { raw } else { raw / scale };
    if raw.norm() < 1e-9 {
        return Err(SolverError::InvalidNumber { field: field.to_string(), reason: "the quaternion is zero".into() });
    }
    Ok(UnitQuaternion::from_quaternion(raw))
}

/// The unit quaternion of an already validated `[x, y, z, w]` goal value.
pub(crate) fn unit_quaternion_unchecked(q: [f64; 4]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(Quaternion::new(q[3], q[0], q[1], q[2]))
}

/// `[x, y, z, w]` of a unit quaternion.
pub fn quaternion_xyzw(q: &UnitQuaternion<f64>) -> [f64; 4] {
    [q.i, q.j, q.k, q.w]
}

fn finite3(field: &str, v: [f64; 3]) -> Result<Vector3<f64>, SolverError> {
    for c in v {
        bounded(field, c)?;
    }
    Ok(Vector3::from(v))
}

/// Finite and within ±`MAX_COORDINATE` (positions, distances, joint values of goals).
fn bounded(field: &str, v: f64) -> Result<f64, SolverError> {
    finite(field, v)?;
    within(field, v, MAX_COORDINATE)
}

fn magnitude(field: &str, v: f64) -> Result<f64, SolverError> {
    non_negative(field, v)?;
    within(field, v, MAX_COORDINATE)
}

impl Goal {
    pub fn goal_type(&self) -> GoalType {
        match self {
            Goal::Translation { .. } => GoalType::Translation,
            Goal::Rotation { .. } => GoalType::Rotation,
            Goal::Scalar { .. } => GoalType::Scalar,
            Goal::Size { .. } => GoalType::Size,
            Goal::Ellipse { .. } => GoalType::Ellipse,
            Goal::RotationRange { .. } => GoalType::RotationRange,
            Goal::ScalarRange { .. } => GoalType::ScalarRange,
        }
    }

    /// Checks every number (finite; sizes and deltas ≥ 0) and normalises quaternions.
    /// `field` names the goal in error messages.
    pub fn validated(&self, field: &str) -> Result<Goal, SolverError> {
        Ok(match *self {
            Goal::Translation { value } => Goal::Translation { value: finite3(field, value)?.into() },
            Goal::Rotation { value } => Goal::Rotation { value: quaternion_xyzw(&unit_quaternion(field, value)?) },
            Goal::Scalar { value } => Goal::Scalar { value: bounded(field, value)? },
            Goal::Size { value } => {
                for v in value {
                    magnitude(field, v)?;
                }
                Goal::Size { value }
            }
            Goal::Ellipse { translation, rotation, size } => {
                for v in size {
                    magnitude(field, v)?;
                }
                Goal::Ellipse { translation: finite3(field, translation)?.into(), rotation: quaternion_xyzw(&unit_quaternion(field, rotation)?), size }
            }
            Goal::RotationRange { rotation, delta } => {
                Goal::RotationRange { rotation: quaternion_xyzw(&unit_quaternion(field, rotation)?), delta: magnitude(field, delta)? }
            }
            Goal::ScalarRange { value, delta } => Goal::ScalarRange { value: bounded(field, value)?, delta: magnitude(field, delta)? },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotation_goals_are_normalised() {
        let g = Goal::Rotation { value: [0.0, 0.0, 0.0, 2.0] }.validated("g").unwrap();
        assert_eq!(g, Goal::Rotation { value: [0.0, 0.0, 0.0, 1.0] });
    }

    #[test]
    fn huge_quaternions_normalise_without_overflow() {
        let g = Goal::Rotation { value: [1e200, 0.0, 0.0, 0.0] }.validated("g").unwrap();
        assert_eq!(g, Goal::Rotation { value: [1.0, 0.0, 0.0, 0.0] });
    }

    #[test]
    fn absurd_positions_are_errors() {
        let e = Goal::Translation { value: [1e300, 0.0, 0.0] }.validated("goal of 'reach'").unwrap_err();
        assert_eq!(e.kind(), "invalidNumber");
        assert!(e.to_string().contains("goal of 'reach'"));
    }

    #[test]
    fn zero_quaternion_is_an_error() {
        let e = Goal::Rotation { value: [0.0; 4] }.validated("g").unwrap_err();
        assert_eq!(e.kind(), "invalidNumber");
        assert!(e.to_string().contains("zero"));
    }

    #[test]
    fn nan_translation_is_an_error() {
        assert!(Goal::Translation { value: [0.0, f64::NAN, 0.0] }.validated("g").is_err());
    }

    #[test]
    fn negative_size_is_an_error() {
        assert!(Goal::Size { value: [0.1, -0.1, 0.0] }.validated("g").is_err());
    }

    #[test]
    fn goals_parse_from_tagged_json() {
        let g: Goal = serde_json::from_str(r#"{"type":"ScalarRange","value":0.5,"delta":0.1}"#).unwrap();
        assert_eq!(g, Goal::ScalarRange { value: 0.5, delta: 0.1 });
        // The type after the fields reads the same.
        let g: Goal = serde_json::from_str(r#"{"delta":0.1,"value":0.5,"type":"ScalarRange"}"#).unwrap();
        assert_eq!(g, Goal::ScalarRange { value: 0.5, delta: 0.1 });
        // Every goal reads back what it writes.
        for g in [
            Goal::Translation { value: [1.0, 2.0, 3.0] },
            Goal::Rotation { value: [0.0, 0.0, 0.0, 1.0] },
            Goal::Scalar { value: 0.5 },
            Goal::Size { value: [0.1, 0.2, 0.3] },
            Goal::Ellipse { translation: [0.0; 3], rotation: [0.0, 0.0, 0.0, 1.0], size: [0.1; 3] },
            Goal::RotationRange { rotation: [0.0, 0.0, 0.0, 1.0], delta: 0.2 },
            Goal::ScalarRange { value: 0.5, delta: 0.1 },
        ] {
            assert_eq!(serde_json::from_str::<Goal>(&serde_json::to_string(&g).unwrap()).unwrap(), g);
        }
    }

    /// The error names the field inside the goal, and a field the type does not have is refused.
    #[test]
    fn goal_errors_point_into_the_goal() {
        let at = |json: &str| {
            let mut de = serde_json::Deserializer::from_str(json);
            let e = serde_path_to_error::deserialize::<_, std::collections::BTreeMap<String, Goal>>(&mut de).unwrap_err();
            format!("{}: {}", e.path(), e.inner())
        };
        assert!(at(r#"{"reach":{"type":"Translation","value":[0,"x",0]}}"#).starts_with("reach.value[1]: invalid type: string \"x\""));
        assert!(at(r#"{"reach":{"type":"Translation","value":[0,0,0],"extra":1}}"#).starts_with("reach.extra: unknown field `extra`"));
        assert!(at(r#"{"reach":{"type":"Nope","value":1}}"#).starts_with("reach.type: unknown variant `Nope`"));
        assert!(at(r#"{"reach":{"type":"Ellipse","translation":[0,0,0],"rotation":[0,0,0,1]}}"#).contains("missing field `size`"));
        assert!(at(r#"{"reach":{"value":[0,0,0]}}"#).starts_with("reach: missing field `type`"));
        assert!(at(r#"{"reach":{"value":[0,"x",0],"type":"Translation"}}"#).contains("invalid type: string \"x\""));
    }
}
