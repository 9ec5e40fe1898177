//! Escaping local minima without paying for it every frame.
//!
//! A warm-started solve can settle in a local minimum, typically with a joint pressed on its limit
//! while a better configuration exists on the other side of the range (a wrist turned the wrong
//! way). Such a frame is *stuck*: converged, the request unchanged since the previous frame, and
//! either pressed on a joint limit or stalled far from satisfied. Only stuck frames search, and
//! only on the 1st, 2nd, 4th, 8th, … consecutive stuck frame, so a robot held against a limit on
//! purpose pays for a handful of searches, not one per frame; any change of goals, weights or
//! shapes resets the count. A search runs `max_retries` seeded restarts, uniform over the *full*
//! joint limits and root bounds (a configuration one frame's velocity limits cannot reach is often
//! the one that is needed), each a fresh minimisation of the same cost capped at
//! `max_iterations`. A result costing less than [`BETTER`] × the current cost, and lower by at
//! least [`MIN_GAIN`] × the sum of the weights (so a nearly satisfied robot never wanders off for a
//! negligible gain), becomes the escape target.
//!
//! The robot then travels there along a straight line in joint space, every joint arriving
//! together and none faster than its velocity limit ([`Escape::travel`]). A travel step that would
//! raise the collision cost ends the escape, and so does any change of the request; on arrival the
//! regular solve continues from the target.

use super::lbfgsb::Lbfgsb;
use super::options::SolveOptions;
use crate::random::SplitMix64;

/// A restart result must cost less than this fraction of the current cost to be travelled to.
pub(crate) const BETTER: f64 = 0.5;
/// ... and be lower by at least this fraction of the sum of the weights.
pub(crate) const MIN_GAIN: f64 = 1e-5;

/// How a frame's regular solve ended, which decides whether it searches.
#[derive(Debug, Clone, Copy)]
pub(crate) struct SolveOutcome<'a> {
    /// Converged on an unchanged request, and pressed on a joint limit or stalled.
    pub stuck: bool,
    /// Where the solve ended.
    pub x: &'a [f64],
    pub cost: f64,
    /// The sum of the objectives' weights.
    pub weights: f64,
}

/// The state of the escape strategy, owned by the solver.
#[derive(Debug, Clone)]
pub(crate) struct Escape {
    /// Consecutive stuck frames.
    streak: u64,
    /// The configuration being travelled to.
    target: Option<Vec<f64>>,
    /// Full limits: root bounds and joint limits (continuous joints: infinite).
    lo: Vec<f64>,
    hi: Vec<f64>,
    lbfgs: Lbfgsb,
    trial: Vec<f64>,
    /// Draws the restarts.
    rng: SplitMix64,
}

impl Escape {
    pub fn new(lo: Vec<f64>, hi: Vec<f64>, rng: SplitMix64) -> Escape {
        let n = lo.len();
        let movable = lo.iter().zip(&hi).filter(|(l, h)| h > l).count();
        Escape { streak: 0, target: None, lo, hi, lbfgs: Lbfgsb::new(n, movable), trial: vec![0.0; n], rng }
    }

    /// The request changed: forget the streak and any escape under way.
    pub fn reset(&mut self) {
        self.streak = 0;
        self.target = None;
    }

    pub fn is_travelling(&self) -> bool {
        self.target.is_some()
    }

    /// Ends an escape under way (e.g. a travel step would come closer to an obstacle).
    pub fn abandon(&mut self) {
        self.target = None;
    }

    /// The next point on the way to the target within the frame's bounds `[lo, hi]` (which hold
    /// the velocity limits), written to `next`. Returns `true` when that point is the target.
    pub fn travel(&self, x: &[f64], lo: &[f64], hi: &[f64], next: &mut [f64]) -> bool {
        let Some(target) = &self.target else { return true };
        // The largest fraction of the way every joint can go this frame.
        let mut fraction: f64 = 1.0;
        for v in 0..x.len() {
            let d = target[v] - x[v];
            let room = if d > 0.0 { hi[v] - x[v] } else { x[v] - lo[v] };
            if d.abs() > 1e-12 {
                fraction = fraction.min((room / d.abs()).max(0.0));
            }
        }
        for v in 0..x.len() {
            next[v] = (x[v] + fraction * (target[v] - x[v])).clamp(lo[v], hi[v]);
        }
        fraction >= 1.0
    }

    /// Records the outcome of a frame's regular solve; when it is stuck and the backoff allows,
    /// runs `options.max_retries` seeded restarts (each at most `options.max_iterations`) and, if
    /// one is clearly better, starts an escape to it. `f(x, grad)` is the frame's cost.
    pub fn after_solve(&mut self, outcome: SolveOutcome<'_>, options: &SolveOptions, mut f: impl FnMut(&[f64], &mut [f64]) -> f64) -> usize {
        let SolveOutcome { stuck, x, cost, weights } = outcome;
        if !stuck {
            self.streak = 0;
            return 0;
        }
        self.streak += 1;
        if options.max_retries == 0 || !self.streak.is_power_of_two() {
            return 0;
        }
        let mut iterations = 0;
        let mut best: Option<(f64, Vec<f64>)> = None;
        for _ in 0..options.max_retries {
            for (v, trial) in self.trial.iter_mut().enumerate() {
                let (lo, hi) = (self.lo[v], self.hi[v]);
                *trial =
                    if lo.is_finite() && hi.is_finite() { self.rng.range(lo, hi) } else { x[v] + self.rng.range(-std::f64::consts::PI, std::f64::consts::PI) };
            }
            self.lbfgs.forget();
            let report = self.lbfgs.minimize(&mut self.trial, &self.lo, &self.hi, options.max_iterations, options.tolerance, &mut f);
            iterations += report.iterations;
            let clearly_better = report.cost < BETTER * cost && cost - report.cost >= MIN_GAIN * weights;
            if clearly_better && best.as_ref().is_none_or(|(c, _)| report.cost < *c) {
                best = Some((report.cost, self.trial.clone()));
            }
        }
        if let Some((_, target)) = best {
            self.target = Some(target);
            self.streak = 0;
        }
        iterations
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn options(max_retries: usize, max_iterations: usize) -> SolveOptions {
        SolveOptions { max_retries, max_iterations, tolerance: 1e-9, ..SolveOptions::default() }
    }

    fn stuck_at(x: &[f64], cost: f64) -> SolveOutcome<'_> {
        SolveOutcome { stuck: true, x, cost, weights: 1.0 }
    }

    #[test]
    fn travel_moves_every_joint_in_step_and_within_the_bounds() {
        let mut e = Escape::new(vec![-10.0; 2], vec![10.0; 2], SplitMix64::new(0));
        e.target = Some(vec![2.0, -1.0]);
        let mut next = [0.0; 2];
        // Joint 0 may move 0.5 this frame, joint 1 may move 1: both go a quarter of the way.
        let arrived = e.travel(&[0.0, 0.0], &[-0.5, -1.0], &[0.5, 1.0], &mut next);
        assert!(!arrived);
        assert!((next[0] - 0.5).abs() < 1e-12 && (next[1] + 0.25).abs() < 1e-12, "{next:?}");
        assert!(e.travel(&[1.9, -0.9], &[1.0, -2.0], &[3.0, 0.0], &mut next));
        assert_eq!(next, [2.0, -1.0]);
    }

    #[test]
    fn searches_back_off_while_stuck() {
        let mut e = Escape::new(vec![-1.0], vec![1.0], SplitMix64::new(1));
        let mut searched = Vec::new();
        for frame in 1..=20 {
            // A cost whose minimum is already where we are: no search finds anything better.
            let it = e.after_solve(stuck_at(&[0.0], 0.0), &options(1, 10), |x, g| {
                g[0] = 2.0 * x[0];
                x[0] * x[0]
            });
            if it > 0 {
                searched.push(frame);
            }
        }
        assert_eq!(searched, vec![1, 2, 4, 8, 16]);
        assert!(!e.is_travelling());
    }

    #[test]
    fn a_clearly_better_restart_becomes_the_target() {
        let mut e = Escape::new(vec![-3.0], vec![3.0], SplitMix64::new(7));
        // Two wells: a shallow one at −1 (cost 1) where we are, a deep one at +2 (cost 0).
        let f = |x: &[f64], g: &mut [f64]| {
            let (a, b) = ((x[0] + 1.0).powi(2) + 1.0, (x[0] - 2.0).powi(2));
            if a < b {
                g[0] = 2.0 * (x[0] + 1.0);
                a
            } else {
                g[0] = 2.0 * (x[0] - 2.0);
                b
            }
        };
        e.after_solve(stuck_at(&[-1.0], 1.0), &options(8, 50), f);
        let target = e.target.clone().expect("a target");
        assert!((target[0] - 2.0).abs() < 1e-4, "{target:?}");
    }
}
