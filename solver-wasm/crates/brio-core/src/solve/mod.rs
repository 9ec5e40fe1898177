//! The optimisation: options, per-frame bounds and the bounded quasi-Newton minimiser.

mod bounds;
mod escape;
mod lbfgsb;
mod options;
mod total;

pub(crate) use bounds::frame_bounds;
pub(crate) use escape::{Escape, SolveOutcome};
pub use lbfgsb::{Lbfgsb, MinimizeReport};
pub(crate) use options::validate_root_bounds;
pub use options::{RootBound, RootBounds, SolveOptions};
pub(crate) use total::{at_joint_limit, copies_of, frame_terms, FrameCost};
