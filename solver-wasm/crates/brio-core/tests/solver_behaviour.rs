//! Solver-level behaviour on real robots: determinism, velocity limits, continuous joints, root
//! bounds, liveliness, the returned state, and every error case of the issue.

mod common;

use brio_core::{Goal, RootBound, SolveInput, Solver, SolverConfig};
use common::*;

fn lively_config(seed: u64) -> SolverConfig {
    let mut objectives = core_objectives("panda_hand");
    objectives.push(objective(
        r#"{"name":"wander","weight":15,"kind":"PositionLiveliness","link":"panda_hand","frequency":0.5,"goal":{"type":"Size","value":[0.05,0.05,0.05]}}"#,
    ));
    objectives
        .push(objective(r#"{"name":"nod","weight":10,"kind":"JointLiveliness","joint":"panda_joint7","frequency":1,"goal":{"type":"Scalar","value":0.3}}"#));
    let mut config = panda_config(panda_urdf(), objectives);
    config.options.seed = seed;
    config
}

fn run(config: &SolverConfig, frames: usize) -> Vec<Vec<f64>> {
    let mut s = solver(config);
    (0..frames)
        .map(|f| {
            let t = f as f64 / 60.0;
            let goals = [("position", Goal::Translation { value: circle([0.4, 0.0, 0.5], 0.05, 0.5, t) })];
            s.solve(&input(t, &goals)).unwrap().joint_values
        })
        .collect()
}

#[test]
fn same_seed_gives_bit_identical_trajectories_and_another_seed_differs() {
    let (a, b, c) = (run(&lively_config(7), 120), run(&lively_config(7), 120), run(&lively_config(8), 120));
    assert!(a.iter().flatten().zip(b.iter().flatten()).all(|(x, y)| x.to_bits() == y.to_bits()));
    assert!(a.iter().flatten().zip(c.iter().flatten()).any(|(x, y)| (x - y).abs() > 1e-4));
}

#[test]
fn joint_liveliness_moves_the_joint_by_about_its_amplitude() {
    let traj = run(&lively_config(3), 600);
    let j7: Vec<f64> = traj.iter().map(|q| q[6]).collect();
    let (lo, hi) = j7.iter().fold((f64::MAX, f64::MIN), |(l, h), v| (l.min(*v), h.max(*v)));
    assert!(hi - lo > 0.1 && hi - lo < 1.2, "joint 7 range {lo}..{hi}");
}

#[test]
fn velocity_limits_hold_between_frames_with_real_time_steps() {
    let model = brio_core::RobotModel::from_urdf_str(&panda_urdf()).unwrap();
    let limits: Vec<f64> = model.actuated.iter().map(|&j| model.joints[j].max_velocity).collect();
    let mut s = solver(&panda_config(panda_urdf(), core_objectives("panda_hand")));
    let far = [("position", Goal::Translation { value: [-0.3, 0.4, 0.3] })];
    let mut last = s.solve(&input(0.0, &far)).unwrap();
    let mut t = 0.0;
    for k in 0..40 {
        let dt = if k % 2 == 0 { 1.0 / 60.0 } else { 1.0 / 240.0 };
        t += dt;
        let state = s.solve(&input(t, &[])).unwrap();
        for (i, (a, b)) in state.joint_values.iter().zip(&last.joint_values).enumerate() {
            assert!((a - b).abs() <= limits[i] * dt + 1e-9, "joint {i} moved {} in {dt} s (limit {})", (a - b).abs(), limits[i]);
        }
        last = state;
    }
}

const WHEEL: &str = r#"<robot name="wheel"><link name="base"/><link name="wheel"/><link name="marker"/>
  <joint name="spin" type="continuous"><parent link="base"/><child link="wheel"/><axis xyz="0 0 1"/></joint>
  <joint name="fixed" type="fixed"><parent link="wheel"/><child link="marker"/><origin xyz="1 0 0"/></joint></robot>"#;

#[test]
fn continuous_joints_are_never_frozen() {
    let config = SolverConfig {
        urdf: WHEEL.into(),
        objectives: vec![objective(r#"{"name":"p","weight":1,"kind":"PositionMatch","link":"marker","goal":{"type":"Translation","value":[-1,0.001,0]}}"#)],
        ..SolverConfig::default()
    };
    let mut s = solver(&config);
    let mut state = s.solve(&input(0.0, &[])).unwrap();
    for f in 1..10 {
        state = s.solve(&input(f as f64 / 60.0, &[])).unwrap();
    }
    assert!((state.joint_values[0].abs() - std::f64::consts::PI).abs() < 0.01, "turned to ±π: {}", state.joint_values[0]);
}

#[test]
fn the_root_moves_within_its_bounds_only() {
    let mut config = panda_config(panda_urdf(), core_objectives("panda_hand"));
    let mut bounds = [RootBound::default(); 6];
    bounds[0] = RootBound { value: 0.0, delta: 0.1 };
    bounds[5] = RootBound { value: 0.2, delta: 0.05 };
    config.root_bounds = Some(bounds);
    let mut s = solver(&config);
    let far = [("position", Goal::Translation { value: [1.5, 0.0, 0.5] })];
    let mut state = s.solve(&input(0.0, &far)).unwrap();
    for f in 1..30 {
        state = s.solve(&input(f as f64 / 60.0, &[])).unwrap();
    }
    let o = state.origin;
    assert!((o.translation[0] - 0.1).abs() < 1e-6, "x pushed to its bound: {:?}", o.translation);
    assert_eq!(o.translation[1], 0.0);
    let yaw = 2.0 * o.rotation[2].atan2(o.rotation[3]);
    assert!((0.15 - 1e-9..=0.25 + 1e-9).contains(&yaw), "yaw {yaw}");
}

#[test]
fn the_state_has_frames_joints_origin_center_of_mass_costs_and_a_report() {
    let mut s = solver(&panda_config(panda_urdf(), core_objectives("panda_hand")));
    let state = s.solve(&input(0.0, &[("position", Goal::Translation { value: [0.4, 0.1, 0.5] })])).unwrap();
    assert_eq!(state.frames.len(), s.model().links.len());
    assert!(state.joints.iter().any(|j| j.name == "panda_finger_joint2"), "mimic joints are listed");
    assert_eq!(state.costs.len(), 4);
    assert!(state.iterations > 0 && state.center_of_mass[2] > 0.1);
    let hand = link_pose(&state, "panda_hand");
    assert!(distance(hand.translation, [0.4, 0.1, 0.5]) < 0.2);
}

fn err(config: &SolverConfig) -> brio_core::SolverError {
    Solver::new(config).expect_err("must fail")
}

#[test]
fn every_error_case_is_typed_and_specific() {
    let base = panda_config(panda_urdf(), core_objectives("panda_hand"));
    let mut c = base.clone();
    c.urdf = "<robot name='x'><link name='a'/><joint name='j' type='revolute'><parent link='a'/><child link='zz'/></joint></robot>".into();
    assert_eq!(err(&c).kind(), "invalidUrdf");
    c.urdf = "not xml".into();
    assert_eq!(err(&c).kind(), "invalidUrdf");
    c.urdf = "<robot name='empty'></robot>".into();
    assert_eq!(err(&c).kind(), "emptyRobot");
    let mut c = base.clone();
    c.objectives.push(objective(r#"{"name":"x","kind":"PositionMatch","link":"panda_hnd"}"#));
    let e = err(&c);
    assert_eq!(e.kind(), "unknownLink");
    assert!(e.to_string().contains("panda_hand"), "{e}");
    let mut c = base.clone();
    c.objectives.push(objective(r#"{"name":"x","kind":"JointMatch","joint":"panda_joint9"}"#));
    assert!(err(&c).to_string().contains("panda_joint"));
    let mut c = base.clone();
    c.objectives.push(objective(r#"{"name":"x","kind":"JointMatch","joint":"panda_joint1","goal":{"type":"Translation","value":[0,0,0]}}"#));
    assert_eq!(err(&c).kind(), "wrongGoalType");
    let mut c = base.clone();
    c.objectives[0].weight = f64::NAN;
    assert_eq!(err(&c).kind(), "invalidNumber");
    let mut c = base.clone();
    c.objectives.push(objective(r#"{"name":"x","kind":"JointLiveliness","joint":"panda_joint1","frequency":-1}"#));
    assert_eq!(err(&c).kind(), "invalidNumber");

    // Per-frame errors leave everything as it was.
    let mut s = solver(&base);
    let good = s.solve(&input(0.0, &[("position", Goal::Translation { value: [0.4, 0.0, 0.5] })])).unwrap();
    let bad_inputs = [
        input(f64::NAN, &[]),
        input(-1.0, &[]),
        input(0.1, &[("position", Goal::Translation { value: [f64::INFINITY, 0.0, 0.0] })]),
        input(0.1, &[("orientation", Goal::Rotation { value: [0.0; 4] })]),
        input(0.1, &[("position", Goal::Scalar { value: 1.0 })]),
        input(0.1, &[("positon", Goal::Translation { value: [0.0; 3] })]),
        SolveInput { time: 0.1, weights: [("smooth".to_string(), f64::NAN)].into(), ..SolveInput::default() },
    ];
    let kinds: Vec<&str> = bad_inputs.iter().map(|i| s.solve(i).unwrap_err().kind()).collect();
    assert_eq!(kinds, ["invalidNumber", "invalidNumber", "invalidNumber", "invalidNumber", "wrongGoalType", "unknownObjective", "invalidNumber"]);
    let next = s.solve(&input(1.0 / 60.0, &[])).unwrap();
    assert!(distance(link_pose(&next, "panda_hand").translation, link_pose(&good, "panda_hand").translation) < 0.05);
}

#[test]
fn copies_of_a_goal_less_objective_solve_as_one_at_their_summed_weight_and_report_their_own_costs() {
    let one = panda_config(panda_urdf(), core_objectives("panda_hand"));
    let mut split = core_objectives("panda_hand");
    split[2] = objective(r#"{"name":"smooth","weight":6,"kind":"SmoothnessMacro"}"#);
    split.push(objective(r#"{"name":"smooth again","weight":4,"kind":"SmoothnessMacro"}"#));
    split.push(objective(r#"{"name":"smooth unweighted","weight":0,"kind":"SmoothnessMacro"}"#));
    let split = panda_config(panda_urdf(), split);
    let (a, b) = (run(&one, 90), run(&split, 90));
    assert!(a.iter().flatten().zip(b.iter().flatten()).all(|(x, y)| x.to_bits() == y.to_bits()), "6 + 4 solves as 10");
    let mut s = solver(&split);
    let state = s.solve(&input(0.0, &[])).unwrap();
    let cost = |name: &str| state.costs.iter().find(|c| c.name == name).unwrap();
    assert_eq!((cost("smooth").weight, cost("smooth again").weight, cost("smooth unweighted").weight), (6.0, 4.0, 0.0));
    assert_eq!(cost("smooth").cost.to_bits(), cost("smooth again").cost.to_bits());
}
