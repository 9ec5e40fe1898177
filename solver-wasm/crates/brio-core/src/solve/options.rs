//! Solver options and root (base) bounds.

use serde::{Deserialize, Serialize};

use crate::collision::CollisionSettings;
use crate::error::finite;
use crate::limits::{MAX_COORDINATE, MAX_ITERATIONS, MAX_RETRIES};
use crate::SolverError;

/// Options of the per-frame optimisation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "typescript", derive(tsify::Tsify))]
#[serde(rename_all = "camelCase", default)]
pub struct SolveOptions {
    /// Most quasi-Newton iterations per solve.
    pub max_iterations: usize,
    /// Converged when the projected gradient's largest component is below this.
    pub tolerance: f64,
    /// Seed of every random or noise source; same inputs and seed give bit-identical output.
    pub seed: u64,
    /// Seeded restarts per escape search: a frame that is stuck (converged on an unchanged request,
    /// pressed on a joint limit or stalled) searches on its 1st, 2nd, 4th, 8th, … consecutive stuck
    /// frame, over the full joint limits; a result at under half the cost is travelled to within
    /// the velocity limits (see `solve/escape.rs`). 0 disables them.
    pub max_retries: usize,
    /// Collision margins and the proximity report distance.
    pub collision: CollisionSettings,
}

impl Default for SolveOptions {
    fn default() -> Self {
        SolveOptions { max_iterations: 100, tolerance: 1e-6, seed: 0, max_retries: 1, collision: CollisionSettings::default() }
    }
}

impl SolveOptions {
    pub(crate) fn validated(&self) -> Result<SolveOptions, SolverError> {
        let tolerance = finite("options.tolerance", self.tolerance)?;
        if tolerance <= 0.0 {
            return Err(SolverError::InvalidNumber { field: "options.tolerance".into(), reason: "must be > 0".into() });
        }
        if self.max_iterations == 0 || self.max_iterations > MAX_ITERATIONS {
            return Err(SolverError::InvalidNumber { field: "options.maxIterations".into(), reason: format!("must be 1 to {MAX_ITERATIONS}") });
        }
        if self.max_retries > MAX_RETRIES {
            return Err(SolverError::InvalidNumber { field: "options.maxRetries".into(), reason: format!("must be 0 to {MAX_RETRIES}") });
        }
        Ok(SolveOptions { collision: self.collision.validated()?, ..self.clone() })
    }
}

/// One root degree of freedom: it may move within `value ± delta` (metres or radians).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[cfg_attr(feature = "typescript", derive(tsify::Tsify))]
pub struct RootBound {
    pub value: f64,
    pub delta: f64,
}

/// The six root bounds, in order x, y, z, roll, pitch, yaw. All-zero (the default) fixes the base.
#[cfg_attr(feature = "typescript", tsify::declare)]
pub type RootBounds = [RootBound; 6];

pub(crate) fn validate_root_bounds(bounds: &RootBounds) -> Result<RootBounds, SolverError> {
    const AXES: [&str; 6] = ["x", "y", "z", "roll", "pitch", "yaw"];
    for (b, axis) in bounds.iter().zip(AXES) {
        crate::boundary::within(&format!("root bound {axis} value"), finite(&format!("root bound {axis} value"), b.value)?, MAX_COORDINATE)?;
        let d = finite(&format!("root bound {axis} delta"), b.delta)?;
        crate::boundary::within(&format!("root bound {axis} delta"), d, MAX_COORDINATE)?;
        if d < 0.0 {
            return Err(SolverError::InvalidNumber { field: format!("root bound {axis} delta"), reason: "is negative".into() });
        }
    }
    Ok(*bounds)
}
