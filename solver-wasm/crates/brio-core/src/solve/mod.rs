//! The optimisation: options, per-frame bounds and the bounded quasi-Newton minimiser.

mod bounds;
mod lbfgsb;
mod options;

pub(crate) use bounds::frame_bounds;
pub use lbfgsb::{Lbfgsb, MinimizeReport};
pub(crate) use options::validate_root_bounds;
pub use options::{RootBound, RootBounds, SolveOptions};
