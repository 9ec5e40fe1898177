//! Size and magnitude checks of what a caller hands the solver, done before any work: counts
//! against `crate::limits`, names non-empty and short, shape numbers in range. The value checks of
//! each part (goal types, finite numbers, shape geometry) stay with that part.

use crate::collision::{ShapeGeometry, ShapeSpec, ShapeUpdate};
use crate::error::Num;
use crate::limits::{
    at_most, MAX_COORDINATE, MAX_HULL_POINTS, MAX_JOINTS, MAX_NAME_CHARS, MAX_OBJECTIVES, MAX_SHAPES, MAX_SHAPE_UPDATES, MAX_TIME, MAX_WEIGHT,
};
use crate::solver::{SolveInput, SolverConfig};
use crate::SolverError;

/// A name of 1 to `MAX_NAME_CHARS` characters; `what` says whose (e.g. "objectives[3].name").
pub(crate) fn name(what: &str, name: &str) -> Result<(), SolverError> {
    if name.trim().is_empty() {
        return Err(SolverError::invalid_input(format!("{what} is empty")));
    }
    at_most(&format!("{what} (characters)"), name.chars().count(), MAX_NAME_CHARS)
}

/// A magnitude check: `|v| ≤ max`, NaN refused.
pub(crate) fn within(field: &str, v: f64, max: f64) -> Result<f64, SolverError> {
    if v.is_nan() || v.abs() > max {
        return Err(SolverError::InvalidNumber { field: field.to_string(), reason: format!("{} is outside ±{}", Num(v), Num(max)) });
    }
    Ok(v)
}

fn shape(at: &str, s: &ShapeSpec) -> Result<(), SolverError> {
    name(&format!("{at}.name"), &s.name)?;
    name(&format!("{at}.frame"), &s.frame)?;
    let field = |f: &str| format!("{f} of shape '{}'", s.name);
    for v in s.pose.translation {
        within(&field("pose.translation"), v, MAX_COORDINATE)?;
    }
    let sizes: Vec<f64> = match &s.geometry {
        ShapeGeometry::Box { size } => size.to_vec(),
        ShapeGeometry::Sphere { radius } => vec![*radius],
        ShapeGeometry::Cylinder { radius, length } | ShapeGeometry::Capsule { radius, length } => vec![*radius, *length],
        ShapeGeometry::ConvexHull { points } => {
            at_most(&field("points"), points.len(), MAX_HULL_POINTS)?;
            points.iter().flatten().copied().collect()
        }
    };
    for v in sizes {
        within(&field("size"), v, MAX_COORDINATE)?;
    }
    Ok(())
}

/// A weight above `MAX_WEIGHT` (negative and non-finite weights are refused where weights are read).
fn weight(name: &str, w: f64) -> Result<(), SolverError> {
    if w > MAX_WEIGHT {
        return Err(SolverError::InvalidNumber { field: format!("weight of '{name}'"), reason: format!("{} is above {}", Num(w), Num(MAX_WEIGHT)) });
    }
    Ok(())
}

/// Checks a construction config's counts, names and shape magnitudes.
pub(crate) fn check_config(config: &SolverConfig) -> Result<(), SolverError> {
    at_most("objectives", config.objectives.len(), MAX_OBJECTIVES)?;
    at_most("shapes", config.shapes.len(), MAX_SHAPES)?;
    at_most("initialJoints", config.initial_joints.len(), MAX_JOINTS)?;
    for (i, o) in config.objectives.iter().enumerate() {
        name(&format!("objectives[{i}].name"), &o.name)?;
        weight(&o.name, o.weight)?;
    }
    for (i, s) in config.shapes.iter().enumerate() {
        shape(&format!("shapes[{i}]"), s)?;
    }
    Ok(())
}

/// Checks a frame's time, weight magnitudes and shape updates.
pub(crate) fn check_input(input: &SolveInput) -> Result<(), SolverError> {
    within("time", input.time, MAX_TIME)?;
    for (name, &w) in &input.weights {
        weight(name, w)?;
    }
    at_most("shapeUpdates", input.shape_updates.len(), MAX_SHAPE_UPDATES)?;
    for (i, u) in input.shape_updates.iter().enumerate() {
        match u {
            ShapeUpdate::Add { shape: s } => shape(&format!("shapeUpdates[{i}].shape"), s)?,
            ShapeUpdate::Move { name: n, pose } => {
                for v in pose.translation {
                    within(&format!("pose.translation of shape '{n}'"), v, MAX_COORDINATE)?;
                }
            }
            ShapeUpdate::Delete { .. } => {}
        }
    }
    Ok(())
}

/// The user shape count after `updates` (applied successfully), refused beyond `MAX_SHAPES`.
pub(crate) fn shapes_after(count: usize, updates: &[ShapeUpdate]) -> Result<usize, SolverError> {
    let mut n = count;
    for u in updates {
        match u {
            ShapeUpdate::Add { .. } => n += 1,
            ShapeUpdate::Delete { .. } => n = n.saturating_sub(1),
            ShapeUpdate::Move { .. } => {}
        }
        at_most("shapes", n, MAX_SHAPES)?;
    }
    Ok(n)
}
