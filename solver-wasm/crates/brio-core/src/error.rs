//! The one error type of the solver. Every failure a caller can cause is a variant here, with the
//! context needed to fix it; nothing in the crate panics on user input.

use thiserror::Error;

/// Everything that can go wrong when building or driving a [`crate::Solver`].
///
/// [`SolverError::kind`] gives a stable, closed set of machine-readable names that the JS side
/// mirrors in `src/worker/protocol.ts`.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum SolverError {
    /// The URDF text could not be parsed, or describes a robot we cannot model.
    #[error("invalid URDF: {reason}")]
    InvalidUrdf { reason: String },
    /// The robot uses a joint type we do not support (planar, floating).
    #[error("joint '{joint}' has unsupported type '{joint_type}' (supported: revolute, continuous, prismatic, fixed)")]
    UnsupportedJoint { joint: String, joint_type: String },
    /// The robot has no links at all.
    #[error("the robot has no links")]
    EmptyRobot,
    /// A link name that the robot does not have.
    #[error("unknown link '{}'{}", Short(.name), suggest(.closest))]
    UnknownLink { name: String, closest: Vec<String> },
    /// A joint name that the robot does not have (or that is fixed where a movable joint is needed).
    #[error("unknown joint '{}'{}", Short(.name), suggest(.closest))]
    UnknownJoint { name: String, closest: Vec<String> },
    /// A goal or weight names an objective that the solver was not built with.
    #[error("unknown objective '{}'{}", Short(.name), suggest(.closest))]
    UnknownObjective { name: String, closest: Vec<String> },
    /// Two objectives share a name; goals and weights are keyed by name, so names must be unique.
    #[error("two objectives are named '{}'", Short(.name))]
    DuplicateObjective { name: String },
    /// A goal of the wrong type for its objective.
    #[error("objective '{}' takes a {expected} goal, got {got}", Short(.objective))]
    WrongGoalType { objective: String, expected: String, got: String },
    /// A number that must be finite (goal, weight, time, bound) was NaN or infinite, or out of range.
    #[error("invalid number for {field}: {reason}")]
    InvalidNumber { field: String, reason: String },
    /// An input beyond one of the limits of `crate::limits` (text size, nesting depth, counts).
    #[error("{what} is too large: {size}, the limit is {limit}")]
    TooLarge { what: String, size: usize, limit: usize },
    /// Any other malformed input, e.g. a zero quaternion or an unknown shape name.
    #[error("invalid input: {reason}")]
    InvalidInput { reason: String },
}

impl SolverError {
    /// The machine-readable kind, one per variant. Mirrored by `SolverErrorKind` in TypeScript.
    pub fn kind(&self) -> &'static str {
        match self {
            SolverError::InvalidUrdf { .. } => "invalidUrdf",
            SolverError::UnsupportedJoint { .. } => "unsupportedJoint",
            SolverError::EmptyRobot => "emptyRobot",
            SolverError::UnknownLink { .. } => "unknownLink",
            SolverError::UnknownJoint { .. } => "unknownJoint",
            SolverError::UnknownObjective { .. } => "unknownObjective",
            SolverError::DuplicateObjective { .. } => "duplicateObjective",
            SolverError::WrongGoalType { .. } => "wrongGoalType",
            SolverError::InvalidNumber { .. } => "invalidNumber",
            SolverError::InvalidInput { .. } => "invalidInput",
            SolverError::TooLarge { .. } => "tooLarge",
        }
    }

    pub(crate) fn invalid_input(reason: impl Into<String>) -> Self {
        SolverError::InvalidInput { reason: reason.into() }
    }
}

fn suggest(closest: &[String]) -> String {
    if closest.is_empty() {
        String::new()
    } else {
        format!("; closest valid names: {}", closest.join(", "))
    }
}

/// A name as error messages print it: whole up to 80 characters, cut with an ellipsis beyond.
pub(crate) struct Short<'a>(pub &'a str);

impl std::fmt::Display for Short<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.0.char_indices().nth(80) {
            Some((at, _)) => write!(f, "{}…", &self.0[..at]),
            None => f.write_str(self.0),
        }
    }
}

/// A number as error messages print it, the way JavaScript prints numbers: compact whatever its
/// size (`1e+300`, not 301 digits; `2.5e-9`, not `0.0000000025`), plainly in between (`0.25`,
/// `-3`, `12345.5`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Num(pub f64);

impl std::fmt::Display for Num {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let v = self.0;
        if v.is_finite() && v != 0.0 && !(1e-4..1e9).contains(&v.abs()) {
            let text = format!("{v:e}");
            match text.split_once('e') {
                Some((mantissa, exponent)) if !exponent.starts_with('-') => write!(f, "{mantissa}e+{exponent}"),
                _ => f.write_str(&text),
            }
        } else {
            write!(f, "{v}")
        }
    }
}

/// Checks that `value` is finite, naming `field` in the error otherwise.
pub(crate) fn finite(field: &str, value: f64) -> Result<f64, SolverError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(SolverError::InvalidNumber { field: field.to_string(), reason: format!("{} is not a finite number", Num(value)) })
    }
}

/// Checks that `value` is finite and ≥ 0 (weights, amplitudes), naming `field` otherwise.
pub(crate) fn non_negative(field: &str, value: f64) -> Result<f64, SolverError> {
    finite(field, value)?;
    if value < 0.0 {
        return Err(SolverError::InvalidNumber { field: field.to_string(), reason: format!("{} is negative", Num(value)) });
    }
    Ok(value)
}

/// The `count` names in `candidates` closest to `name` (edit distance, then case-insensitive
/// substring), for "did you mean" messages.
pub(crate) fn closest_names<'a>(name: &str, candidates: impl Iterator<Item = &'a str>, count: usize) -> Vec<String> {
    let lower = name.to_lowercase();
    let mut scored: Vec<(usize, &str)> = candidates
        .map(|c| {
            let d = edit_distance(&lower, &c.to_lowercase());
            let bonus = if c.to_lowercase().contains(&lower) || lower.contains(&c.to_lowercase()) { 0 } else { 1 };
            (d * 2 + bonus, c)
        })
        .collect();
    scored.sort();
    scored.into_iter().take(count).map(|(_, c)| c.to_string()).collect()
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != *cb)).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closest_names_ranks_near_misses_first() {
        let names = ["panda_link7", "panda_link8", "panda_hand", "world"];
        let got = closest_names("panda_lnk7", names.iter().copied(), 2);
        assert_eq!(got[0], "panda_link7");
    }

    #[test]
    fn unknown_link_message_lists_suggestions() {
        let e = SolverError::UnknownLink { name: "hnd".into(), closest: vec!["panda_hand".into()] };
        assert_eq!(e.to_string(), "unknown link 'hnd'; closest valid names: panda_hand");
        assert_eq!(e.kind(), "unknownLink");
    }

    #[test]
    fn numbers_in_messages_stay_short() {
        assert_eq!(Num(1e300).to_string(), "1e+300");
        assert_eq!(Num(-2.5e-9).to_string(), "-2.5e-9");
        assert_eq!(Num(0.25).to_string(), "0.25");
        assert_eq!(Num(-3.0).to_string(), "-3");
        assert_eq!(Num(0.0).to_string(), "0");
        assert_eq!(Num(f64::NEG_INFINITY).to_string(), "-inf");
        let e = non_negative("weight of 'reach'", -1e300).unwrap_err();
        assert_eq!(e.to_string(), "invalid number for weight of 'reach': -1e+300 is negative");
    }

    #[test]
    fn finite_rejects_nan_and_infinity() {
        assert!(finite("w", f64::NAN).is_err());
        assert!(finite("w", f64::INFINITY).is_err());
        assert_eq!(finite("w", 2.0), Ok(2.0));
    }
}
