//! The escape from local minima at 60 Hz: a hand pose whose warm solve from the ready pose ends
//! against a joint limit (target 186 of the accuracy test's sequence: the wrist needs to turn
//! ~5 rad the other way) is reached by a search over the full limits and a travel that never
//! exceeds the URDF velocity limits; without restarts the solver stays stuck.

mod common;

use brio_core::{Goal, Kinematics, RobotModel, SplitMix64, ROOT_VARS};
use common::*;

/// The 186th random hand pose of the accuracy test (seed 2024).
fn stuck_target(model: &RobotModel) -> ([f64; 3], [f64; 4]) {
    let hand = model.link_index("panda_hand").unwrap();
    let mut kin = Kinematics::new(model);
    let mut rng = SplitMix64::new(2024);
    let mut x = vec![0.0; model.variable_count()];
    for _ in 0..186 {
        for (v, value) in x.iter_mut().enumerate().skip(ROOT_VARS) {
            let (lo, hi) = model.variable_limits(v);
            *value = rng.range(lo, hi);
        }
    }
    kin.update(model, &x);
    let pose = kin.link_world[hand];
    let q = pose.rotation;
    (pose.translation.vector.into(), [q.i, q.j, q.k, q.w])
}

/// Solves 8 s at 60 Hz with the goals set once; returns the final hand error (m, rad) and the
/// largest joint step relative to its velocity limit × Δt.
fn track(retries: usize) -> (f64, f64, f64) {
    let urdf = panda_urdf();
    let model = RobotModel::from_urdf_str(&urdf).unwrap();
    let (target, rotation) = stuck_target(&model);
    let objectives = vec![
        objective(r#"{"name":"position","weight":50,"kind":"PositionMatch","link":"panda_hand"}"#),
        objective(r#"{"name":"orientation","weight":30,"kind":"OrientationMatch","link":"panda_hand"}"#),
    ];
    let mut config = panda_config(urdf, objectives);
    config.options.max_retries = retries;
    let mut s = solver(&config);
    let goals = [("position", Goal::Translation { value: target }), ("orientation", Goal::Rotation { value: rotation })];
    let dt = 1.0 / 60.0;
    let (mut last, mut worst_speed) = (None::<Vec<f64>>, 0.0f64);
    let mut state = None;
    for frame in 0..480 {
        let st = s.solve(&input(frame as f64 * dt, if frame == 0 { &goals } else { &[] })).unwrap();
        if let Some(prev) = &last {
            for (i, (a, b)) in st.joint_values.iter().zip(prev).enumerate() {
                let limit = model.joints[model.actuated[i]].max_velocity;
                worst_speed = worst_speed.max((a - b).abs() / (limit * dt));
            }
        }
        last = Some(st.joint_values.clone());
        state = Some(st);
    }
    let got = link_pose(&state.unwrap(), "panda_hand");
    (distance(got.translation, target), angle(got.rotation, rotation), worst_speed)
}

#[test]
fn a_stuck_hand_escapes_within_the_velocity_limits() {
    let (d, a, speed) = track(5);
    assert!(d < 1e-3 && a < 0.01, "escaped to {d} m, {a} rad");
    assert!(speed <= 1.0 + 1e-9, "a joint moved at {speed} × its velocity limit");
}

#[test]
fn without_restarts_the_same_hand_stays_in_its_local_minimum() {
    let (d, a, _) = track(0);
    assert!(d > 1e-3 || a > 0.01, "reached {d} m, {a} rad without any restart: the target is not a stuck one");
}
