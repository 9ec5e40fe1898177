//! Collision settings (part of `SolveOptions`).

use serde::{Deserialize, Serialize};

use crate::error::{finite, Num};
use crate::SolverError;

/// Distances in metres.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "typescript", derive(tsify::Tsify))]
#[serde(rename_all = "camelCase", default)]
pub struct CollisionSettings {
    /// Link–environment pairs closer than this are pushed apart by Collision Avoidance.
    pub margin: f64,
    /// Link–link (self-collision) pairs closer than this are pushed apart.
    pub self_margin: f64,
    /// Pairs closer than this are listed in `State.proximity`.
    pub report_distance: f64,
}

impl Default for CollisionSettings {
    fn default() -> Self {
        CollisionSettings { margin: 0.05, self_margin: 0.01, report_distance: 0.1 }
    }
}

impl CollisionSettings {
    pub(crate) fn validated(&self) -> Result<CollisionSettings, SolverError> {
        for (field, v) in [
            ("options.collision.margin", self.margin),
            ("options.collision.selfMargin", self.self_margin),
            ("options.collision.reportDistance", self.report_distance),
        ] {
            finite(field, v)?;
            if v <= 0.0 {
                return Err(SolverError::InvalidNumber { field: field.into(), reason: format!("{} must be > 0", Num(v)) });
            }
        }
        Ok(*self)
    }
}
