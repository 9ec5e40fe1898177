//! Liveliness: gradients, the first frame, and the anchor following a held quantity.

use super::*;
use crate::objectives::testing::{check, cost_with_history, history_of, random_x, test_arm, trailing_history};
use crate::random::SplitMix64;

fn objectives(model: &RobotModel) -> Vec<Box<dyn crate::objectives::AnyObjective>> {
    let (hand, upper) = (model.link_index("hand").unwrap(), model.link_index("upper").unwrap());
    let elbow = model.movable_joint_index("elbow").unwrap();
    let mut p = PositionLiveliness::new(hand, 1.3, 11);
    p.set_goal(Size(Vector3::new(0.05, 0.02, 0.03)));
    let mut o = OrientationLiveliness::new(hand, 0.8, 12);
    o.set_goal(Size(Vector3::new(0.2, 0.1, 0.3)));
    let mut j = JointLiveliness::new(elbow, 2.0, 13);
    j.set_goal(Scalar(0.3));
    let mut r = RelativeMotionLiveliness::new(hand, upper, 1.0, 14);
    r.set_goal(Scalar(0.05));
    vec![Box::new(p), Box::new(o), Box::new(j), Box::new(r)]
}

#[test]
fn analytic_gradients_match_finite_differences() {
    let model = test_arm();
    let mut rng = SplitMix64::new(42);
    for mut obj in objectives(&model) {
        for _ in 0..5 {
            let x = random_x(&model, &mut rng);
            let history = trailing_history(&model, &x);
            obj.advance(0.7, &model, &history);
            check(&model, obj.as_ref(), &x, &history);
        }
    }
}

#[test]
fn zero_at_the_previous_frame_on_the_first_frame_and_growing_away() {
    let model = test_arm();
    let still = vec![0.1; model.variable_count()];
    let frames = vec![still.clone()];
    let history = history_of(&model, &frames, 1.0 / 60.0);
    for mut obj in objectives(&model) {
        // Without a solved frame there is nothing to anchor to.
        assert_eq!(cost_with_history(&model, obj.as_ref(), &still, &[], 1.0 / 60.0), 0.0);
        // The first frame anchors at the previous value: its target is one noise step away.
        obj.advance(0.7, &model, &history);
        let c0 = cost_with_history(&model, obj.as_ref(), &still, &frames, 1.0 / 60.0);
        assert!(c0 < 0.01, "{obj:?}: {c0}");
        let mut moved = still.clone();
        moved[crate::robot::ROOT_VARS + 1] += 0.2;
        let c1 = cost_with_history(&model, obj.as_ref(), &moved, &frames, 1.0 / 60.0);
        moved[crate::robot::ROOT_VARS + 1] += 0.2;
        let c2 = cost_with_history(&model, obj.as_ref(), &moved, &frames, 1.0 / 60.0);
        assert!(c1 > c0 && c2 > c1, "{obj:?}: {c0} {c1} {c2}");
    }
}

/// A joint held elsewhere (by a stronger goal) carries the anchor with it within a few cycles:
/// liveliness then asks for motion around where the joint is held, not back to where it started.
#[test]
fn the_anchor_follows_a_held_value() {
    let model = test_arm();
    let elbow = model.movable_joint_index("elbow").unwrap();
    let mut obj = JointLiveliness::new(elbow, 1.0, 3);
    obj.set_goal(Scalar(0.1));
    let mut x = vec![0.0; model.variable_count()];
    let dt = 1.0 / 60.0;
    let mut frames = vec![x.clone()];
    let slot = crate::robot::ROOT_VARS + model.actuated.iter().position(|&a| a == elbow).unwrap();
    x[slot] = 0.5; // held at 0.5 from now on
    for k in 1..=300 {
        obj.advance(k as f64 * dt, &model, &history_of(&model, &frames, dt));
        frames.insert(0, x.clone());
        frames.truncate(3);
    }
    let anchor = obj.anchor.anchor.unwrap();
    assert!((anchor - 0.5).abs() < 0.02, "anchor {anchor}");
}
