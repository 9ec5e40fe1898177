//! Accuracy: 500 random reachable hand poses (forward kinematics of random joint values within
//! the limits, fixed seed), each solved from the ready pose with Position + Orientation Match,
//! solves 1 s apart. The issue's bar: 99 % reach 1 mm and 0.01 rad within 30 solves. The URDF
//! velocity limits still bind (≈ 2.2–2.6 rad per solve against ranges of up to 5.8 rad), so a
//! target behind a joint limit is reached by the solver's escape (seeded restarts over the full
//! limits, then a velocity-limited travel: `solve/escape.rs`), 5 restarts per search here.

mod common;

use brio_core::{Goal, Kinematics, RobotModel, SplitMix64, ROOT_VARS};
use common::*;

#[test]
fn five_hundred_random_reachable_targets() {
    let urdf = panda_urdf();
    let model = RobotModel::from_urdf_str(&urdf).unwrap();
    let hand = model.link_index("panda_hand").unwrap();
    let mut kin = Kinematics::new(&model);
    let mut rng = SplitMix64::new(2024);
    let objectives = vec![
        objective(r#"{"name":"position","weight":50,"kind":"PositionMatch","link":"panda_hand"}"#),
        objective(r#"{"name":"orientation","weight":30,"kind":"OrientationMatch","link":"panda_hand"}"#),
    ];
    let mut config = panda_config(urdf, objectives);
    config.options.max_retries = 5;
    let (mut reached, mut frames_needed) = (0, Vec::new());
    const TARGETS: usize = 500;
    for _ in 0..TARGETS {
        let mut x = vec![0.0; model.variable_count()];
        for (v, value) in x.iter_mut().enumerate().skip(ROOT_VARS) {
            let (lo, hi) = model.variable_limits(v);
            *value = rng.range(lo, hi);
        }
        kin.update(&model, &x);
        let pose = kin.link_world[hand];
        let target = pose.translation.vector.into();
        let q = pose.rotation;
        let rotation = [q.i, q.j, q.k, q.w];
        let mut s = solver(&config);
        let goals = [("position", Goal::Translation { value: target }), ("orientation", Goal::Rotation { value: rotation })];
        for frame in 0..30 {
            let state = s.solve(&input(frame as f64, if frame == 0 { &goals } else { &[] })).unwrap();
            let got = link_pose(&state, "panda_hand");
            if distance(got.translation, target) < 1e-3 && angle(got.rotation, rotation) < 0.01 {
                reached += 1;
                frames_needed.push(frame + 1);
                break;
            }
        }
    }
    frames_needed.sort();
    let median = frames_needed.get(frames_needed.len() / 2).copied().unwrap_or(0);
    println!("reached {reached}/{TARGETS}, median frames {median}");
    assert!(reached * 100 >= TARGETS * 99, "only {reached} of {TARGETS} targets reached (median frames {median})");
}
