//! Test helpers: a small arm with every joint type, histories with link positions, and the
//! finite-difference gradient checker. Finite differences are used only here, never by the solver.

use super::AnyObjective;
use crate::collision::CollisionWorld;
use crate::eval::EvalContext;
use crate::goals::Goal;
use crate::random::SplitMix64;
use crate::robot::{Kinematics, RobotModel};
use crate::state::History;

/// Central-difference step for gradient checks.
const FD_STEP: f64 = 1e-6;

pub(crate) use super::test_arm_urdf::TEST_ARM_URDF;

pub(crate) fn test_arm() -> RobotModel {
    RobotModel::from_urdf_str(TEST_ARM_URDF).expect("the test arm parses")
}

/// A variable vector that exercises every joint and every root variable.
pub(crate) fn sample_x(model: &RobotModel) -> Vec<f64> {
    (0..model.variable_count()).map(|i| 0.05 + 0.13 * ((i * 7 % 5) as f64) - 0.2 * ((i % 2) as f64)).collect()
}

/// A seeded random variable vector inside the joint limits (root variables in ±0.3).
pub(crate) fn random_x(model: &RobotModel, rng: &mut SplitMix64) -> Vec<f64> {
    (0..model.variable_count())
        .map(|v| {
            let (lo, hi) = model.variable_limits(v);
            rng.range(lo.max(-0.3).max(lo * 0.9), hi.min(0.3).min(hi * 0.9).max(lo.max(-0.3) + 1e-3))
        })
        .collect()
}

/// A history from frames given newest first, each `dt` apart (plus a little unevenness).
pub(crate) fn history_of(model: &RobotModel, frames: &[Vec<f64>], dt: f64) -> History {
    let mut history = History::default();
    let mut kin = Kinematics::new(model);
    for (k, x) in frames.iter().enumerate() {
        kin.update(model, x);
        history.push_oldest(x.clone(), kin.link_world.clone(), dt * (1.0 + 0.1 * k as f64));
    }
    history
}

/// Three previous frames trailing `x`, as a smooth-ish past motion.
pub(crate) fn trailing_history(model: &RobotModel, x: &[f64]) -> History {
    let frames: Vec<Vec<f64>> = (1..=3).map(|k| x.iter().enumerate().map(|(i, v)| v - 0.01 * (k * k) as f64 * (1.0 + (i % 3) as f64)).collect()).collect();
    history_of(model, &frames, 1.0 / 60.0)
}

pub(crate) fn cost_with_history(model: &RobotModel, obj: &dyn AnyObjective, x: &[f64], frames: &[Vec<f64>], dt: f64) -> f64 {
    eval(model, obj, x, &history_of(model, frames, dt), &mut vec![0.0; x.len()])
}

pub(crate) fn cost_at(model: &RobotModel, obj: &dyn AnyObjective, x: &[f64]) -> f64 {
    eval(model, obj, x, &History::default(), &mut vec![0.0; x.len()])
}

pub(crate) fn eval_in(model: &RobotModel, world: &CollisionWorld, obj: &dyn AnyObjective, x: &[f64], history: &History, time: f64, grad: &mut [f64]) -> f64 {
    let mut kin = Kinematics::new(model);
    kin.update(model, x);
    let ctx = EvalContext { model, kin: &kin, x, history, time, collision: world };
    obj.evaluate(&ctx, 1.0, grad)
}

pub(crate) fn eval(model: &RobotModel, obj: &dyn AnyObjective, x: &[f64], history: &History, grad: &mut [f64]) -> f64 {
    eval_in(model, &CollisionWorld::empty(), obj, x, history, 0.7, grad)
}

/// Asserts the analytic gradient equals central finite differences (relative error < 1e-5).
pub(crate) fn check_in(model: &RobotModel, world: &CollisionWorld, obj: &dyn AnyObjective, x: &[f64], history: &History) {
    let mut analytic = vec![0.0; x.len()];
    eval_in(model, world, obj, x, history, 0.7, &mut analytic);
    for i in 0..x.len() {
        let (mut hi, mut lo) = (x.to_vec(), x.to_vec());
        hi[i] += FD_STEP;
        lo[i] -= FD_STEP;
        let mut scratch = vec![0.0; x.len()];
        let fd = (eval_in(model, world, obj, &hi, history, 0.7, &mut scratch) - eval_in(model, world, obj, &lo, history, 0.7, &mut scratch)) / (2.0 * FD_STEP);
        let tol = 1e-5 * (1.0 + fd.abs().max(analytic[i].abs()));
        assert!((fd - analytic[i]).abs() < tol, "variable {i}: analytic {} vs finite difference {fd}", analytic[i]);
    }
}

pub(crate) fn check(model: &RobotModel, obj: &dyn AnyObjective, x: &[f64], history: &History) {
    check_in(model, &CollisionWorld::empty(), obj, x, history)
}

/// Asserts the analytic gradient equals central finite differences at [`sample_x`].
pub(crate) fn assert_gradient_matches(model: &RobotModel, obj: &dyn AnyObjective) {
    check(model, obj, &sample_x(model), &History::default());
}

pub(crate) fn assert_gradient_matches_at(model: &RobotModel, obj: &dyn AnyObjective, x: &[f64]) {
    check(model, obj, x, &History::default());
}

/// As [`assert_gradient_matches`] at five seeded random states, each with three previous frames.
pub(crate) fn assert_gradient_matches_random(model: &RobotModel, obj: &dyn AnyObjective) {
    let mut rng = SplitMix64::new(42);
    for _ in 0..5 {
        let x = random_x(model, &mut rng);
        check(model, obj, &x, &trailing_history(model, &x));
    }
}

/// Gives `obj` a goal as callers send it, through the solver's own conversion.
pub(crate) fn give_goal(obj: &mut dyn AnyObjective, goal: Goal) {
    obj.apply_goal(&goal).expect("a goal of the objective's type");
}
