//! The short history of solved frames that smoothness and liveliness terms read: the variable
//! vectors, every link's world position, and the real time steps between frames.

use nalgebra::{Isometry3, Point3};

/// The nominal frame period (s) used to express velocities as "displacement per frame".
pub const NOMINAL_STEP: f64 = 1.0 / 60.0;
/// Smallest time step (s) the solver divides by; guards repeated timestamps.
pub const MIN_STEP: f64 = 1.0e-3;
/// Frames kept for velocity (1), acceleration (2) and jerk (3) terms.
pub const HISTORY_LEN: usize = 3;

/// One solved frame.
#[derive(Debug, Clone, Default)]
struct Frame {
    x: Vec<f64>,
    links: Vec<Isometry3<f64>>,
}

/// Previously solved frames, newest first, and the time steps between them: `step(0)` is from the
/// newest previous frame to the frame being solved, `step(k)` from frame `k` to frame `k − 1`.
#[derive(Debug, Clone, Default)]
pub struct History {
    frames: Vec<Frame>,
    steps: Vec<f64>,
    /// Changes with every change of the contents (unique across all histories; 0 = empty).
    version: u64,
}

/// Source of history versions, so that no two contents ever share one.
static NEXT_VERSION: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);

impl History {
    /// The `k`-th previous variable vector (0 = newest), if there is one.
    pub fn previous(&self, k: usize) -> Option<&[f64]> {
        self.frames.get(k).map(|f| f.x.as_slice())
    }

    /// World poses of every link in the `k`-th previous frame.
    pub fn previous_links(&self, k: usize) -> Option<&[Isometry3<f64>]> {
        self.frames.get(k).map(|f| f.links.as_slice())
    }

    /// World position of `link`'s origin in the `k`-th previous frame.
    pub fn previous_link_position(&self, k: usize, link: usize) -> Option<Point3<f64>> {
        self.frames.get(k).and_then(|f| f.links.get(link)).map(|t| Point3::from(t.translation.vector))
    }

    /// The time step ending at frame `k - 1` (0 = ending at the frame being solved), seconds.
    pub fn step(&self, k: usize) -> f64 {
        self.steps.get(k).copied().unwrap_or(NOMINAL_STEP)
    }

    pub fn len(&self) -> usize {
        self.frames.len()
    }

    pub fn is_empty(&self) -> bool {
        self.frames.is_empty()
    }

    /// Identifies the contents: objectives may cache what they derive from the history (e.g. the
    /// past part of a stencil) and recompute only when this changes.
    pub fn version(&self) -> u64 {
        self.version
    }

    fn changed(&mut self) {
        self.version = NEXT_VERSION.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    }

    /// Sets the step from the newest frame to the one about to be solved.
    pub(crate) fn set_current_step(&mut self, dt: f64) {
        if let Some(s) = self.steps.first_mut() {
            *s = dt.max(MIN_STEP);
        }
        self.changed();
    }

    /// Records a solved frame (its variables and link positions) as the newest; the step to the
    /// next frame is set later with [`History::set_current_step`]. Reuses the oldest frame's memory.
    pub(crate) fn push_newest(&mut self, x: &[f64], links: &[Isometry3<f64>]) {
        let mut frame = if self.frames.len() == HISTORY_LEN { self.frames.pop().unwrap_or_default() } else { Frame::default() };
        self.steps.truncate(HISTORY_LEN - 1);
        frame.x.clear();
        frame.x.extend_from_slice(x);
        frame.links.clear();
        frame.links.extend_from_slice(links);
        self.frames.insert(0, frame);
        self.steps.insert(0, NOMINAL_STEP);
        self.changed();
    }

    /// Appends an older frame (tests build histories oldest-last).
    #[cfg(test)]
    pub(crate) fn push_oldest(&mut self, x: Vec<f64>, links: Vec<Isometry3<f64>>, dt: f64) {
        self.frames.push(Frame { x, links });
        self.steps.push(dt.max(MIN_STEP));
        self.changed();
    }
}
