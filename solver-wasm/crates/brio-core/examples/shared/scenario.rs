//! The bench's scenario file (written by scripts/bench/ into `$TMPDIR/brio-bench/`), read by the
//! `bench` and `replay` examples: the solver's config and, per frame, its time and either the
//! circle's target (for the `position` objective) or the whole recorded solve input (example rows).

use brio_core::{Goal, SolveInput, SolverConfig};
use serde::Deserialize;

#[derive(Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct Frame {
    pub time: f64,
    #[serde(default)]
    pub target: [f64; 3],
    #[serde(default)]
    pub input: Option<SolveInput>,
}

#[derive(Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct Scenario {
    pub config: SolverConfig,
    #[serde(default)]
    pub end_effector: String,
    pub frames: Vec<Frame>,
}

impl Frame {
    /// What the frame asks the solver.
    pub fn solve_input(&self) -> SolveInput {
        self.input.clone().unwrap_or_else(|| {
            let mut input = SolveInput { time: self.time, ..SolveInput::default() };
            input.goals.insert("position".into(), Goal::Translation { value: self.target });
            input
        })
    }
}

/// The scenario at `path`, or a message saying why it could not be read.
pub fn read(path: &str) -> Result<Scenario, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
    serde_json::from_str(&text).map_err(|e| format!("{path}: {e}"))
}
