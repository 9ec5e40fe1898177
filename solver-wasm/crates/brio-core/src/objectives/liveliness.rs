//! The four Liveliness properties: smooth, seeded noise motion (see [`crate::noise`]).
//!
//! **What the goal means.** The quantity (a link's position per world axis, its orientation per
//! world axis, a joint value, or the distance between two links) wanders over `anchor ± amplitude`:
//! `target(t) = anchor + amplitude · n(t)`, with `n` the normalised noise (peaks of 0.8–1 on
//! alternating sides every half cycle, so over 10 s the target spans 1.6–2 × amplitude), mostly at
//! `frequency` cycles per second.
//!
//! **The anchor** is where the quantity would rest without liveliness. It is not the previous frame
//! (then whatever Smoothness Macro held back each frame would be lost for good, and the motion
//! would reach a fraction of its amplitude): it follows the realised motion with the noise taken
//! out: with the lag `e = value⁻ − target⁻`, the part of it beyond the amplitude (per axis) moves
//! the anchor at once (liveliness never lags by more than its amplitude, so that part is another
//! goal moving the quantity), and the rest slowly, `β = 1 − exp(−Δt · frequency / ANCHOR_CYCLES)`
//! (a time constant of [`ANCHOR_CYCLES`] cycles). So a lag behind the noise is made up on the next
//! frames, while a higher-priority goal that holds or moves the quantity elsewhere carries the
//! anchor with it, and liveliness reads as motion around whatever else the robot does. With a zero
//! amplitude the target is the previous frame (a mild damping).
//! The first frame anchors at the previous solved value (no jump). The cost is the groove of the
//! distance to the target; the noise seed is `SolveOptions.seed` mixed with the objective's name.

use nalgebra::{UnitQuaternion, Vector3};

use super::goal::{Scalar, Size};
use super::rotation::{from_rotation_vector, rotation_error};
use super::targets::{joint_target_cost, link_distance_cost, link_target_cost};
use super::Objective;
use crate::eval::EvalContext;
use crate::loss::spatial_groove;
use crate::noise::TimeNoise;
use crate::robot::{add_rotation_gradient, RobotModel};
use crate::state::History;

/// The anchor's time constant, in cycles of the noise.
pub const ANCHOR_CYCLES: f64 = 1.0;

fn follow_rate(frequency: f64, dt: f64) -> f64 {
    1.0 - (-dt * frequency / ANCHOR_CYCLES).exp()
}

fn noise3(noise: &[TimeNoise; 3], time: f64) -> Vector3<f64> {
    Vector3::new(noise[0].at(time), noise[1].at(time), noise[2].at(time))
}

/// The anchor of a quantity that adds like a vector (a position, a joint value, a distance) and
/// this frame's target.
#[derive(Debug, Clone, Copy, Default)]
struct Anchor<T> {
    anchor: Option<T>,
    target: Option<T>,
}

/// The part of a lag `e` beyond the amplitude `a` (per axis).
trait Excess: Sized {
    fn excess(self, amplitude: Self) -> Self;
}

impl Excess for f64 {
    fn excess(self, a: f64) -> f64 {
        self - self.clamp(-a.abs(), a.abs())
    }
}

impl Excess for Vector3<f64> {
    fn excess(self, a: Vector3<f64>) -> Vector3<f64> {
        Vector3::from_fn(|k, _| self[k].excess(a[k]))
    }
}

/// The anchor's step for the lag `e`: its excess over the amplitude at once, the rest at `rate`.
fn anchor_step<T>(e: T, amplitude: T, rate: f64) -> T
where
    T: Copy + Excess + std::ops::Add<Output = T> + std::ops::Sub<Output = T> + std::ops::Mul<f64, Output = T>,
{
    let jump = e.excess(amplitude);
    jump + (e - jump) * rate
}

impl<T> Anchor<T>
where
    T: Copy + Excess + std::ops::Add<Output = T> + std::ops::Sub<Output = T> + std::ops::Mul<f64, Output = T>,
{
    /// `realised`: the previous frame's value; `then`/`now`: the noise offset at the previous and this frame.
    fn advance(&mut self, realised: Option<T>, then: T, now: T, amplitude: T, rate: f64) {
        self.anchor = realised.map(|y| match self.anchor {
            None => y - then,
            Some(a) => a + anchor_step(y - (a + then), amplitude, rate),
        });
        self.target = self.anchor.map(|a| a + now);
    }
}

/// Size goal (per-axis amplitude, m): `cost = groove_spatial(‖p − target‖²)` for the link origin.
#[derive(Debug)]
pub struct PositionLiveliness {
    link: usize,
    noise: [TimeNoise; 3],
    amplitude: Vector3<f64>,
    anchor: Anchor<Vector3<f64>>,
}

impl PositionLiveliness {
    pub fn new(link: usize, frequency: f64, seed: u64) -> Self {
        PositionLiveliness { link, noise: TimeNoise::channels(seed, frequency), amplitude: Vector3::zeros(), anchor: Anchor::default() }
    }
}

impl Objective for PositionLiveliness {
    type Goal = Size;

    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        let Some(target) = self.anchor.target else { return 0.0 };
        link_target_cost(ctx, self.link, &target, scale, grad)
    }

    fn set_goal(&mut self, Size(amplitude): Size) {
        self.amplitude = amplitude;
    }

    fn advance(&mut self, time: f64, _model: &RobotModel, history: &History) {
        let dt = history.step(0);
        let (then, now) = (self.amplitude.component_mul(&noise3(&self.noise, time - dt)), self.amplitude.component_mul(&noise3(&self.noise, time)));
        let realised = history.previous_link_position(0, self.link).map(|p| p.coords);
        self.anchor.advance(realised, then, now, self.amplitude, follow_rate(self.noise[0].frequency, dt));
    }
}

/// Size goal (per-axis amplitude, rad, world axes): the target orientation is the anchor turned by
/// the rotation vector `a ⊙ n(t)`; `cost = groove_spatial(θ²)` of the angle to it.
#[derive(Debug)]
pub struct OrientationLiveliness {
    link: usize,
    noise: [TimeNoise; 3],
    amplitude: Vector3<f64>,
    anchor: Option<UnitQuaternion<f64>>,
    target: Option<UnitQuaternion<f64>>,
}

impl OrientationLiveliness {
    pub fn new(link: usize, frequency: f64, seed: u64) -> Self {
        OrientationLiveliness { link, noise: TimeNoise::channels(seed, frequency), amplitude: Vector3::zeros(), anchor: None, target: None }
    }
}

impl Objective for OrientationLiveliness {
    type Goal = Size;

    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        let Some(target) = self.target else { return 0.0 };
        let r = rotation_error(&ctx.kin.link_world[self.link].rotation, &target);
        let (cost, slope) = spatial_groove(r.norm_squared());
        add_rotation_gradient(ctx.model, ctx.kin, self.link, &(r * (2.0 * slope)), scale, grad);
        cost
    }

    fn set_goal(&mut self, Size(amplitude): Size) {
        self.amplitude = amplitude;
    }

    /// As [`Anchor::advance`], on rotations: the previous target turned a fraction β of the way to
    /// the realised orientation, with the noise taken out (`anchor = N⁻¹ · exp(β e) · N · anchor`).
    fn advance(&mut self, time: f64, _model: &RobotModel, history: &History) {
        let dt = history.step(0);
        let then = from_rotation_vector(&self.amplitude.component_mul(&noise3(&self.noise, time - dt)));
        let now = from_rotation_vector(&self.amplitude.component_mul(&noise3(&self.noise, time)));
        let realised = history.previous_links(0).and_then(|l| l.get(self.link)).map(|p| p.rotation);
        self.anchor = realised.map(|y| match self.anchor {
            None => then.inverse() * y,
            Some(a) => {
                let e = rotation_error(&y, &(then * a));
                then.inverse() * from_rotation_vector(&anchor_step(e, self.amplitude, follow_rate(self.noise[0].frequency, dt))) * then * a
            }
        });
        self.target = self.anchor.map(|a| now * a);
    }
}

/// Scalar goal (amplitude, rad or m): `cost = groove_joint((q − target)²)`.
#[derive(Debug)]
pub struct JointLiveliness {
    joint: usize,
    noise: TimeNoise,
    amplitude: f64,
    anchor: Anchor<f64>,
}

impl JointLiveliness {
    pub fn new(joint: usize, frequency: f64, seed: u64) -> Self {
        JointLiveliness { joint, noise: TimeNoise::channels::<1>(seed, frequency)[0], amplitude: 0.0, anchor: Anchor::default() }
    }
}

impl Objective for JointLiveliness {
    type Goal = Scalar;

    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        let Some(target) = self.anchor.target else { return 0.0 };
        joint_target_cost(ctx, self.joint, target, scale, grad)
    }

    fn set_goal(&mut self, Scalar(amplitude): Scalar) {
        self.amplitude = amplitude;
    }

    fn advance(&mut self, time: f64, model: &RobotModel, history: &History) {
        let dt = history.step(0);
        let realised = history.previous(0).map(|x| model.joint_value(self.joint, x));
        let (then, now) = (self.amplitude * self.noise.at(time - dt), self.amplitude * self.noise.at(time));
        self.anchor.advance(realised, then, now, self.amplitude, follow_rate(self.noise.frequency, dt));
    }
}

/// Scalar goal (amplitude, m): the distance `d = ‖p₁ − p₂‖` between two link origins wanders:
/// `cost = groove_spatial((d − target)²)`.
#[derive(Debug)]
pub struct RelativeMotionLiveliness {
    link1: usize,
    link2: usize,
    noise: TimeNoise,
    amplitude: f64,
    anchor: Anchor<f64>,
}

impl RelativeMotionLiveliness {
    pub fn new(link1: usize, link2: usize, frequency: f64, seed: u64) -> Self {
        RelativeMotionLiveliness { link1, link2, noise: TimeNoise::channels::<1>(seed, frequency)[0], amplitude: 0.0, anchor: Anchor::default() }
    }
}

impl Objective for RelativeMotionLiveliness {
    type Goal = Scalar;

    fn evaluate(&self, ctx: &EvalContext<'_>, scale: f64, grad: &mut [f64]) -> f64 {
        let Some(target) = self.anchor.target else { return 0.0 };
        link_distance_cost(ctx, self.link1, self.link2, target, scale, grad)
    }

    fn set_goal(&mut self, Scalar(amplitude): Scalar) {
        self.amplitude = amplitude;
    }

    fn advance(&mut self, time: f64, _model: &RobotModel, history: &History) {
        let dt = history.step(0);
        let realised = match (history.previous_link_position(0, self.link1), history.previous_link_position(0, self.link2)) {
            (Some(a), Some(b)) => Some((a - b).norm()),
            _ => None,
        };
        let (then, now) = (self.amplitude * self.noise.at(time - dt), self.amplitude * self.noise.at(time));
        self.anchor.advance(realised, then, now, self.amplitude, follow_rate(self.noise.frequency, dt));
    }
}

#[cfg(test)]
#[path = "liveliness_tests.rs"]
mod tests;
