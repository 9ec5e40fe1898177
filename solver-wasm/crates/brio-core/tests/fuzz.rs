//! Property tests of the solver's contract on generated bad input: every call either fails with a
//! typed error whose message says what and where, or succeeds with a finite State; a failed call
//! changes nothing (the next valid frame is bit-identical to a solver that never saw it).
//! 1 000 cases per target by default; `PROPTEST_CASES=10000` (or `npm run fuzz`) for long runs.

#[path = "../src/objectives/test_arm_urdf.rs"]
#[allow(dead_code)]
mod test_arm_urdf;

use brio_core::{Goal, ObjectiveKind, ObjectiveSpec, RobotModel, SolveInput, Solver, SolverConfig, SolverError, State};
use proptest::prelude::*;
use test_arm_urdf::TEST_ARM_URDF;

const KINDS: [&str; 12] = [
    "invalidUrdf",
    "unsupportedJoint",
    "emptyRobot",
    "unknownLink",
    "unknownJoint",
    "unknownObjective",
    "duplicateObjective",
    "wrongGoalType",
    "invalidNumber",
    "invalidInput",
    "tooLarge",
    "",
];

fn config() -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(1000);
    ProptestConfig { cases, failure_persistence: None, ..ProptestConfig::default() }
}

fn assert_typed(e: &SolverError) {
    assert!(KINDS[..KINDS.len() - 1].contains(&e.kind()), "untyped error {e:?}");
    assert!(!e.to_string().is_empty() && e.to_string().len() < 2000, "message: {e}");
}

fn assert_finite(s: &State) {
    let mut all: Vec<f64> = s.joint_values.clone();
    all.extend(s.frames.iter().flat_map(|f| f.world.translation.into_iter().chain(f.world.rotation)));
    all.extend(s.costs.iter().flat_map(|c| [c.cost, c.weight]));
    all.extend(s.center_of_mass);
    all.push(s.total_cost);
    assert!(all.iter().all(|v| v.is_finite()), "non-finite State");
}

fn number() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -3.0..3.0f64,
        1 => any::<f64>(),
        1 => prop::sample::select(vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e308, -1e308, 1e200, 0.0, -0.0, 5e-324, 1e9, -1.0]),
    ]
}

fn name() -> impl Strategy<Value = String> {
    prop_oneof![
        4 => prop::sample::select(vec!["base", "upper", "fore", "hand", "tip", "shoulder", "elbow", "slide", "wrist", "knuckle_joint", "reach", "turn", "smooth"]).prop_map(String::from),
        1 => "[a-z_ ]{0,12}",
    ]
}

fn goal() -> impl Strategy<Value = Goal> {
    prop_oneof![
        prop::array::uniform3(number()).prop_map(|value| Goal::Translation { value }),
        prop::array::uniform4(number()).prop_map(|value| Goal::Rotation { value }),
        number().prop_map(|value| Goal::Scalar { value }),
        prop::array::uniform3(number()).prop_map(|value| Goal::Size { value }),
        (prop::array::uniform4(number()), number()).prop_map(|(rotation, delta)| Goal::RotationRange { rotation, delta }),
        (number(), number()).prop_map(|(value, delta)| Goal::ScalarRange { value, delta }),
    ]
}

fn kind() -> impl Strategy<Value = ObjectiveKind> {
    prop_oneof![
        name().prop_map(|link| ObjectiveKind::PositionMatch { link }),
        name().prop_map(|link| ObjectiveKind::OrientationMatch { link }),
        name().prop_map(|joint| ObjectiveKind::JointMatch { joint }),
        (name(), number()).prop_map(|(link, frequency)| ObjectiveKind::PositionLiveliness { link, frequency }),
        (name(), number()).prop_map(|(joint, frequency)| ObjectiveKind::JointLiveliness { joint, frequency }),
        (name(), name()).prop_map(|(link1, link2)| ObjectiveKind::DistanceMatch { link1, link2 }),
        Just(ObjectiveKind::CollisionAvoidance),
        Just(ObjectiveKind::CenterOfMass),
        Just(ObjectiveKind::JointLimits),
    ]
}

fn spec() -> impl Strategy<Value = ObjectiveSpec> {
    (name(), number(), kind(), prop::option::of(goal())).prop_map(|(name, weight, kind, goal)| ObjectiveSpec { name, weight, kind, goal })
}

fn valid_config() -> SolverConfig {
    let o = |json: &str| serde_json::from_str::<ObjectiveSpec>(json).unwrap();
    SolverConfig {
        urdf: TEST_ARM_URDF.to_string(),
        objectives: vec![
            o(r#"{"name":"reach","weight":50,"kind":"PositionMatch","link":"hand","goal":{"type":"Translation","value":[0.2,0.1,0.4]}}"#),
            o(r#"{"name":"turn","weight":5,"kind":"JointLiveliness","joint":"wrist","frequency":0.5,"goal":{"type":"Scalar","value":0.2}}"#),
            o(r#"{"name":"smooth","weight":10,"kind":"SmoothnessMacro"}"#),
        ],
        ..SolverConfig::default()
    }
}

/// A few edits of the test arm's text: values replaced by bad numbers, pieces cut, copied or inserted.
fn mutated_urdf() -> impl Strategy<Value = String> {
    let piece = prop::sample::select(vec![
        "1e308",
        "-1e309",
        "nan",
        "inf",
        "",
        "1 2",
        "abc",
        "0",
        "-0",
        "1e-320",
        "5e9",
        "<",
        ">",
        "\"",
        "<joint>",
        "</link>",
        "<limit/>",
        "type=\"spinny\"",
        "<mimic joint=\"elbow\" multiplier=\"1e200\"/>",
        "<!--",
        "&amp;",
        "<link name=\"hand\"/>",
    ]);
    prop::collection::vec((0u8..4, any::<prop::sample::Index>(), 0usize..40, piece), 1..4).prop_map(|edits| {
        let mut text = TEST_ARM_URDF.to_string();
        for (op, at, len, piece) in edits {
            let i = at.index(text.len());
            let j = (i + len).min(text.len());
            match op {
                0 => text.replace_range(i..j, piece),
                1 => text.replace_range(i..j, ""),
                2 => {
                    let copy = text[i..j].to_string();
                    text.insert_str(j, &copy)
                }
                _ => text.insert_str(i, piece),
            }
        }
        text
    })
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn urdf_parsing_gives_a_typed_error_or_a_finite_robot(text in mutated_urdf()) {
        match RobotModel::from_urdf_str(&text) {
            Err(e) => assert_typed(&e),
            Ok(_) => {
                let mut solver = match Solver::new(&SolverConfig { urdf: text, ..SolverConfig::default() }) {
                    Ok(s) => s,
                    Err(e) => return { assert_typed(&e); Ok(()) },
                };
                assert_finite(&solver.solve(&SolveInput { time: 0.0, ..SolveInput::default() }).unwrap());
            }
        }
    }

    #[test]
    fn construction_gives_a_typed_error_or_a_working_solver(objectives in prop::collection::vec(spec(), 0..5), seed in any::<u64>(), iterations in 0usize..20_000) {
        let mut config = SolverConfig { urdf: TEST_ARM_URDF.to_string(), objectives, ..SolverConfig::default() };
        config.options.seed = seed;
        config.options.max_iterations = iterations.min(200).max(iterations / 100);
        match Solver::new(&config) {
            Err(e) => assert_typed(&e),
            Ok(mut solver) => assert_finite(&solver.solve(&SolveInput { time: 0.0, ..SolveInput::default() }).unwrap()),
        }
    }

    #[test]
    fn a_failed_solve_changes_nothing(time in number(), goals in prop::collection::vec((name(), goal()), 0..3), weights in prop::collection::vec((name(), number()), 0..3)) {
        let (mut probed, mut clean) = (Solver::new(&valid_config()).unwrap(), Solver::new(&valid_config()).unwrap());
        let first = SolveInput { time: 0.5, ..SolveInput::default() };
        probed.solve(&first).unwrap();
        clean.solve(&first).unwrap();
        let input = SolveInput { time, goals: goals.into_iter().collect(), weights: weights.into_iter().collect(), ..SolveInput::default() };
        match probed.solve(&input) {
            Ok(state) => assert_finite(&state),
            Err(e) => {
                assert_typed(&e);
                let next = SolveInput { time: 1.0, ..SolveInput::default() };
                let (a, b) = (probed.solve(&next).unwrap(), clean.solve(&next).unwrap());
                let bits = |s: &State| s.joint_values.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
                prop_assert_eq!(bits(&a), bits(&b));
            }
        }
    }
}
