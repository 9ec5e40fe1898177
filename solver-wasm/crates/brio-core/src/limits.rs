//! The solver's input limits, in one place. Anything beyond them is refused with a typed error
//! (`tooLarge` for sizes, `invalidNumber` for magnitudes) before any work is done, so every call
//! finishes in bounded time and no accepted value can overflow to NaN or ∞. `limits()` in the wasm
//! facade hands this table to JS (`src/solver/limits.ts` mirrors it; a test keeps them equal).

use serde::Serialize;

/// URDF text, in bytes (the Panda's is 20 KB, Romeo's 90 KB).
pub const MAX_URDF_BYTES: usize = 4 << 20;
/// Element nesting depth of the URDF XML (a URDF needs 5).
pub const MAX_XML_DEPTH: usize = 32;
/// Links of a robot (Romeo has 82). Joints are at most one fewer.
pub const MAX_LINKS: usize = 1000;
pub const MAX_JOINTS: usize = 1000;
/// Objectives of one solver (a program has one per property: 200 states of 10 properties are 2 000).
pub const MAX_OBJECTIVES: usize = 10_000;
/// User shapes (environment and link shapes) at construction, and after any update.
pub const MAX_SHAPES: usize = 1000;
/// Shape updates in one frame.
pub const MAX_SHAPE_UPDATES: usize = 1000;
/// Points of one convex hull.
pub const MAX_HULL_POINTS: usize = 10_000;
/// Characters of a name (link, joint, objective, shape).
pub const MAX_NAME_CHARS: usize = 256;
/// Largest coordinate (metres) of a URDF origin, a goal position, a size or a root bound.
pub const MAX_COORDINATE: f64 = 1.0e4;
/// Largest joint limit magnitude (radians or metres).
pub const MAX_JOINT_LIMIT: f64 = 1.0e4;
/// Largest link mass, in kilograms.
pub const MAX_MASS: f64 = 1.0e6;
/// Largest mimic multiplier magnitude, chains of mimics included.
pub const MAX_MIMIC_MULTIPLIER: f64 = 1.0e3;
/// Largest frame time, in seconds (about 31 years).
pub const MAX_TIME: f64 = 1.0e9;
/// Largest objective weight.
pub const MAX_WEIGHT: f64 = 1.0e6;
/// Largest liveliness frequency, in cycles per second.
pub const MAX_FREQUENCY: f64 = 1.0e3;
/// Largest `options.maxIterations` and `options.maxRetries`.
pub const MAX_ITERATIONS: usize = 10_000;
pub const MAX_RETRIES: usize = 100;

/// The table above, for JS.
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(feature = "typescript", derive(tsify::Tsify))]
#[serde(rename_all = "camelCase")]
pub struct Limits {
    pub max_urdf_bytes: usize,
    pub max_xml_depth: usize,
    pub max_links: usize,
    pub max_joints: usize,
    pub max_objectives: usize,
    pub max_shapes: usize,
    pub max_shape_updates: usize,
    pub max_hull_points: usize,
    pub max_name_chars: usize,
    pub max_coordinate: f64,
    pub max_joint_limit: f64,
    pub max_mimic_multiplier: f64,
    pub max_mass: f64,
    pub max_time: f64,
    pub max_weight: f64,
    pub max_frequency: f64,
    pub max_iterations: usize,
    pub max_retries: usize,
}

pub const LIMITS: Limits = Limits {
    max_urdf_bytes: MAX_URDF_BYTES,
    max_xml_depth: MAX_XML_DEPTH,
    max_links: MAX_LINKS,
    max_joints: MAX_JOINTS,
    max_objectives: MAX_OBJECTIVES,
    max_shapes: MAX_SHAPES,
    max_shape_updates: MAX_SHAPE_UPDATES,
    max_hull_points: MAX_HULL_POINTS,
    max_name_chars: MAX_NAME_CHARS,
    max_coordinate: MAX_COORDINATE,
    max_joint_limit: MAX_JOINT_LIMIT,
    max_mimic_multiplier: MAX_MIMIC_MULTIPLIER,
    max_mass: MAX_MASS,
    max_time: MAX_TIME,
    max_weight: MAX_WEIGHT,
    max_frequency: MAX_FREQUENCY,
    max_iterations: MAX_ITERATIONS,
    max_retries: MAX_RETRIES,
};

/// Refuses a count above `limit` with a `tooLarge` error naming `what`.
pub(crate) fn at_most(what: &str, count: usize, limit: usize) -> Result<(), crate::SolverError> {
    if count > limit {
        return Err(crate::SolverError::TooLarge { what: what.to_string(), size: count, limit });
    }
    Ok(())
}
