//! Collision on the Panda with primitive collisions (panda_collision.urdf): a static box across
//! the target's path is never penetrated, and a shape added at run time behaves exactly like the
//! same shape given at construction.

mod common;

use brio_core::{Goal, ShapeSpec, ShapeUpdate, SolveInput, Solver, State};
use common::*;

fn avoiding_config(shapes: Vec<ShapeSpec>) -> brio_core::SolverConfig {
    let mut objectives = core_objectives("panda_hand");
    objectives.push(objective(r#"{"name":"avoid","weight":20,"kind":"CollisionAvoidance"}"#));
    let mut config = panda_config(panda_collision_urdf(), objectives);
    config.shapes = shapes;
    config
}

fn wall() -> ShapeSpec {
    // A 10 cm plate standing across the path of a target that sweeps through y = 0.
    serde_json::from_str(r#"{"name":"wall","frame":"world","pose":{"translation":[0.5,0,0.45],"rotation":[0,0,0,1]},"type":"Box","size":[0.1,0.02,0.1]}"#)
        .unwrap()
}

/// The target sweeps from y = −0.3 to y = 0.3 (over 2.5 s) through the plate at x 0.5, z 0.45.
fn sweep_input(frame: usize) -> SolveInput {
    let t = frame as f64 / 60.0;
    let y = -0.3 * (2.0 * std::f64::consts::PI * t / 5.0).cos();
    let mut goals = vec![("position", Goal::Translation { value: [0.5, y, 0.45] })];
    if frame == 0 {
        goals.push(("orientation", Goal::Rotation { value: [1.0, 0.0, 0.0, 0.0] }));
    }
    // These tests read the robot–wall distance from the State: ask for proximity reports.
    SolveInput { proximity: true, ..input(t, &goals) }
}

fn min_wall_distance(state: &State) -> f64 {
    state.proximity.iter().filter(|p| p.shape2 == "wall").map(|p| p.distance).fold(f64::INFINITY, f64::min)
}

#[test]
fn no_penetration_of_a_static_box_across_the_targets_path_over_300_frames() {
    let mut solver = solver(&avoiding_config(vec![wall()]));
    let mut min_clearance = f64::INFINITY;
    let mut reported = 0;
    for frame in 0..300 {
        let state = solver.solve(&sweep_input(frame)).unwrap();
        let d = min_wall_distance(&state);
        if d.is_finite() {
            reported += 1;
        }
        min_clearance = min_clearance.min(d);
        assert!(d > 0.0, "frame {frame}: the robot penetrates the wall by {:.4} m", -d);
    }
    assert!(reported > 50, "the hand came near the wall in only {reported} frames: the test did not test anything");
    println!("minimum clearance {min_clearance:.4} m");
}

#[test]
fn a_shape_added_at_run_time_equals_the_same_shape_at_construction() {
    let mut built = solver(&avoiding_config(vec![wall()]));
    let mut added = solver(&avoiding_config(vec![]));
    let mut first = sweep_input(0);
    first.shape_updates = vec![ShapeUpdate::Add { shape: wall() }];
    let (a, b) = (built.solve(&sweep_input(0)).unwrap(), added.solve(&first).unwrap());
    assert_eq!(a.joint_values, b.joint_values);
    for frame in 1..120 {
        let (a, b) = (built.solve(&sweep_input(frame)).unwrap(), added.solve(&sweep_input(frame)).unwrap());
        assert_eq!(a.joint_values, b.joint_values, "frame {frame}");
        assert_eq!(a.proximity.len(), b.proximity.len());
    }
    // A link-attached shape too (it changes the self-collision pairs).
    let pad: ShapeSpec =
        serde_json::from_str(r#"{"name":"pad","frame":"panda_hand","pose":{"translation":[0,0,0.1],"rotation":[0,0,0,1]},"type":"Sphere","radius":0.04}"#)
            .unwrap();
    let mut c1 = avoiding_config(vec![wall()]);
    c1.shapes.push(pad.clone());
    let mut with_pad = solver(&c1);
    let mut later = solver(&avoiding_config(vec![wall()]));
    let mut add_pad = sweep_input(0);
    add_pad.shape_updates = vec![ShapeUpdate::Add { shape: pad }];
    assert_eq!(with_pad.solve(&sweep_input(0)).unwrap().joint_values, later.solve(&add_pad).unwrap().joint_values);
    assert_eq!(with_pad.collision().self_pair_count(), later.collision().self_pair_count());
}

#[test]
fn moving_and_deleting_shapes_take_effect() {
    let mut s: Solver = solver(&avoiding_config(vec![wall()]));
    let state = s.solve(&sweep_input(0)).unwrap();
    let mut moved = sweep_input(1);
    let near_hand = link_pose(&state, "panda_hand").translation;
    let pose = brio_core::Transform { translation: [near_hand[0], near_hand[1], near_hand[2] - 0.2], rotation: [0.0, 0.0, 0.0, 1.0] };
    moved.shape_updates = vec![ShapeUpdate::Move { name: "wall".into(), pose }];
    let state = s.solve(&moved).unwrap();
    assert!(min_wall_distance(&state) < 0.1, "the moved wall is near the hand");
    let mut deleted = sweep_input(2);
    deleted.shape_updates = vec![ShapeUpdate::Delete { name: "wall".into() }];
    let state = s.solve(&deleted).unwrap();
    assert!(state.proximity.iter().all(|p| p.shape2 != "wall"));
}
