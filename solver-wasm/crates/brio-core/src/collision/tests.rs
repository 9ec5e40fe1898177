//! Collision world tests on the test arm: gradients, monotonicity, pairs, updates and errors.

use super::shape::WORLD_FRAME;
use super::*;
use crate::objectives::testing::{check_in, eval_in, random_x, test_arm};
use crate::objectives::AnyObjective;
use crate::random::SplitMix64;
use crate::robot::{Kinematics, RobotModel};
use crate::state::{History, Transform};

fn at(x: f64, y: f64, z: f64) -> Transform {
    Transform { translation: [x, y, z], rotation: [0.0, 0.0, 0.0, 1.0] }
}

fn world_shape(name: &str, pose: Transform, geometry: ShapeGeometry) -> ShapeSpec {
    ShapeSpec { name: name.into(), frame: WORLD_FRAME.into(), pose, geometry }
}

fn avoidance() -> Box<dyn AnyObjective> {
    let spec: crate::ObjectiveSpec = serde_json::from_str(r#"{"name":"c","kind":"CollisionAvoidance"}"#).unwrap();
    spec.build(&test_arm(), 0).unwrap().objective
}

/// The hand's world position at the zero pose.
fn hand_position(model: &RobotModel) -> nalgebra::Point3<f64> {
    Kinematics::new(model).link_position(model.link_index("hand").unwrap())
}

#[test]
fn the_cost_is_zero_far_away_and_rises_monotonically_toward_contact() {
    let model = test_arm();
    let p = hand_position(&model);
    let x = vec![0.0; model.variable_count()];
    let obj = avoidance();
    let mut last = -1.0;
    // A ball approaching the hand (radius 0.03) from +z: clearance from 0.2 m down to penetration.
    for gap in [0.2, 0.08, 0.04, 0.02, 0.01, 0.0, -0.01] {
        let ball = world_shape("ball", at(p.x, p.y, p.z + 0.03 + 0.05 + gap), ShapeGeometry::Sphere { radius: 0.05 });
        let world = CollisionWorld::new(&model, &[ball], CollisionSettings::default(), 0).unwrap();
        let base = CollisionWorld::new(&model, &[], CollisionSettings::default(), 0).unwrap();
        let c = eval_in(&model, &world, obj.as_ref(), &x, &History::default(), 0.0, &mut vec![0.0; x.len()])
            - eval_in(&model, &base, obj.as_ref(), &x, &History::default(), 0.0, &mut vec![0.0; x.len()]);
        if gap >= 0.05 {
            assert!(c.abs() < 1e-12, "gap {gap}: {c}");
        } else {
            assert!(c > last, "gap {gap}: {c} after {last}");
        }
        last = c;
    }
}

/// The test arm with only spheres, whose parry distances to spheres and capsules are closed-form
/// (other pairs go through GJK/EPA, accurate to ~1e-6 m, too coarse for a 1e-5 finite-difference
/// check; they get the looser check below).
fn smooth_arm() -> RobotModel {
    let urdf = crate::objectives::testing::TEST_ARM_URDF
        .replace(r#"<cylinder radius="0.08" length="0.1"/>"#, r#"<sphere radius="0.08"/>"#)
        .replace(r#"<box size="0.2 0.05 0.05"/>"#, r#"<sphere radius="0.04"/>"#)
        .replace(r#"<capsule radius="0.04" length="0.2"/>"#, r#"<sphere radius="0.06"/>"#);
    RobotModel::from_urdf_str(&urdf).unwrap()
}

#[test]
fn analytic_gradient_matches_finite_differences_near_obstacles() {
    gradient_check(&smooth_arm());
}

/// Boxes and cylinders too, with a tolerance that allows for GJK's own accuracy.
#[test]
fn gradient_is_right_for_boxes_and_cylinders_too() {
    let model = test_arm();
    let p = hand_position(&model);
    let shapes = vec![
        world_shape("crate", at(p.x + 0.06, p.y, p.z), ShapeGeometry::Box { size: [0.04, 0.2, 0.2] }),
        world_shape("post", at(p.x - 0.03, p.y + 0.09, p.z), ShapeGeometry::Capsule { radius: 0.04, length: 0.3 }),
        world_shape("drum", at(p.x, p.y - 0.2, p.z + 0.1), ShapeGeometry::Cylinder { radius: 0.1, length: 0.3 }),
    ];
    let world = CollisionWorld::new(&model, &shapes, CollisionSettings { margin: 0.1, self_margin: 1e-6, ..Default::default() }, 0).unwrap();
    let obj = avoidance();
    let x = vec![0.0; model.variable_count()];
    let mut g = vec![0.0; x.len()];
    assert!(eval_in(&model, &world, obj.as_ref(), &x, &History::default(), 0.0, &mut g) > 0.0);
    for i in 0..x.len() {
        let (mut hi, mut lo) = (x.clone(), x.clone());
        hi[i] += 1e-6;
        lo[i] -= 1e-6;
        let s = &mut vec![0.0; x.len()];
        let fd = (eval_in(&model, &world, obj.as_ref(), &hi, &History::default(), 0.0, s)
            - eval_in(&model, &world, obj.as_ref(), &lo, &History::default(), 0.0, s))
            / 2e-6;
        assert!((fd - g[i]).abs() < 1e-3 * (1.0 + fd.abs()), "variable {i}: {} vs {fd}", g[i]);
    }
}

fn gradient_check(model: &RobotModel) {
    let model = model.clone();
    let p = hand_position(&model);
    let shapes = vec![
        world_shape("ball", at(p.x + 0.07, p.y, p.z + 0.02), ShapeGeometry::Sphere { radius: 0.03 }),
        world_shape("post", at(p.x - 0.03, p.y + 0.09, p.z), ShapeGeometry::Capsule { radius: 0.04, length: 0.3 }),
    ];
    let world = CollisionWorld::new(&model, &shapes, CollisionSettings { margin: 0.1, ..Default::default() }, 0).unwrap();
    let obj = avoidance();
    assert!(world.self_pair_count() > 0, "self pairs are part of the check");
    let mut rng = SplitMix64::new(3);
    let mut checked = 0;
    for _ in 0..20 {
        let mut x: Vec<f64> = random_x(&model, &mut rng).iter().map(|v| v * 0.2).collect();
        x[..6].iter_mut().for_each(|v| *v *= 0.1);
        let mut g = vec![0.0; x.len()];
        if eval_in(&model, &world, obj.as_ref(), &x, &History::default(), 0.0, &mut g) > 0.0 {
            check_in(&model, &world, obj.as_ref(), &x, &History::default());
            checked += 1;
        }
    }
    assert!(checked >= 3, "only {checked} states near an obstacle");
}

#[test]
fn adjacent_links_are_never_checked_and_separated_links_are() {
    let model = test_arm();
    let world = CollisionWorld::new(&model, &[], CollisionSettings::default(), 0).unwrap();
    // base–upper and upper–fore are adjacent; base–fore and base–hand, upper–hand are not.
    let pairs: Vec<(usize, usize)> = world_pairs(&world);
    let (base, upper, fore) = (model.link_index("base").unwrap(), model.link_index("upper").unwrap(), model.link_index("fore").unwrap());
    assert!(!pairs.contains(&(base, upper)) && !pairs.contains(&(upper, fore)));
    assert!(!pairs.is_empty(), "some non-adjacent pairs are checked");
}

fn world_pairs(world: &CollisionWorld) -> Vec<(usize, usize)> {
    world.link_pairs()
}

#[test]
fn proximity_reports_close_pairs_by_name() {
    let model = test_arm();
    let p = hand_position(&model);
    let ball = world_shape("ball", at(p.x, p.y, p.z + 0.03 + 0.05 + 0.02), ShapeGeometry::Sphere { radius: 0.05 });
    let world = CollisionWorld::new(&model, &[ball], CollisionSettings::default(), 0).unwrap();
    let prox = world.proximity(&model, &Kinematics::new(&model));
    let hit = prox.iter().find(|e| e.shape1 == "hand" && e.shape2 == "ball").expect("hand–ball is reported");
    assert!((hit.distance - 0.02).abs() < 1e-6, "{hit:?}");
    assert!((hit.points[1][2] - hit.points[0][2] - 0.02).abs() < 1e-6);
}

#[test]
fn shape_errors_are_specific_and_change_nothing() {
    let model = test_arm();
    let ball = world_shape("ball", at(0.5, 0.0, 0.0), ShapeGeometry::Sphere { radius: 0.05 });
    let mut world = CollisionWorld::new(&model, std::slice::from_ref(&ball), CollisionSettings::default(), 0).unwrap();
    let mut on_link = ball.clone();
    on_link.name = "pad".into();
    on_link.frame = "hnd".into();
    let e = world.apply(&model, &[ShapeUpdate::Add { shape: on_link }]).unwrap_err();
    assert_eq!(e.kind(), "unknownLink");
    assert!(e.to_string().contains("hand") && e.to_string().contains("world"), "{e}");
    let e = world.apply(&model, &[ShapeUpdate::Add { shape: ball.clone() }]).unwrap_err();
    assert!(e.to_string().contains("two shapes are named 'ball'"), "{e}");
    let e = world.apply(&model, &[ShapeUpdate::Delete { name: "bal".into() }]).unwrap_err();
    assert!(e.to_string().contains("unknown shape 'bal'") && e.to_string().contains("ball"), "{e}");
    let mut named_like_link = ball.clone();
    named_like_link.name = "hand".into();
    assert!(world.apply(&model, &[ShapeUpdate::Add { shape: named_like_link }]).is_err());
    let bad_size = world_shape("b2", at(0.0, 0.0, 0.0), ShapeGeometry::Box { size: [0.1, -0.1, 0.1] });
    assert_eq!(world.apply(&model, &[ShapeUpdate::Add { shape: bad_size }]).unwrap_err().kind(), "invalidNumber");
    let zero_quat = Transform { translation: [0.0; 3], rotation: [0.0; 4] };
    assert_eq!(world.apply(&model, &[ShapeUpdate::Move { name: "ball".into(), pose: zero_quat }]).unwrap_err().kind(), "invalidNumber");
    // A valid delete followed by an invalid add: neither happens.
    let bad_hull = world_shape("hull", at(0.0, 0.0, 0.0), ShapeGeometry::ConvexHull { points: vec![[0.0; 3]; 5] });
    assert!(world.apply(&model, &[ShapeUpdate::Delete { name: "ball".into() }, ShapeUpdate::Add { shape: bad_hull }]).is_err());
    assert_eq!(world.world_shape_names(), vec!["ball".to_string()]);
}

#[test]
fn pairs_overlapping_or_within_the_self_margin_at_the_home_pose_are_not_checked() {
    let model = test_arm();
    let on = |link: &str, name: &str, radius: f64| ShapeSpec {
        name: name.into(),
        frame: link.into(),
        pose: at(0.0, 0.0, 0.0),
        geometry: ShapeGeometry::Sphere { radius },
    };
    let base_pairs = CollisionWorld::new(&model, &[], CollisionSettings::default(), 0).unwrap().self_pairs.checked.len();
    // "upper" and "hand" are not adjacent; at the home pose these two spheres overlap, so the pair
    // (a coarse model's overlap by design) is excluded rather than pushed apart from the first frame.
    let reach = (hand_position(&model) - Kinematics::new(&model).link_position(model.link_index("upper").unwrap())).norm();
    let overlapping = [on("upper", "u", reach * 0.5 + 0.01), on("hand", "h", reach * 0.5 + 0.01)];
    let world = CollisionWorld::new(&model, &overlapping, CollisionSettings::default(), 0).unwrap();
    let pair_names: Vec<(usize, usize)> = world.self_pairs.checked.clone();
    let u = world.link_bodies.len() - 2;
    assert!(!pair_names.contains(&(u, u + 1)), "the overlapping pair is checked: {pair_names:?}");
    // Small spheres on the same links do not overlap at home: that pair is checked.
    let apart = [on("upper", "u", 0.01), on("hand", "h", 0.01)];
    let world = CollisionWorld::new(&model, &apart, CollisionSettings::default(), 0).unwrap();
    let u = world.link_bodies.len() - 2;
    assert!(world.self_pairs.checked.contains(&(u, u + 1)));
    assert!(world.self_pairs.checked.len() > base_pairs);
    // 5 mm apart at home (hulls fitted to neighbouring fingers): inside the default 1 cm self margin,
    // so excluded as close at home; with a 1 mm self margin the same pair is checked.
    let gap = 0.005;
    let near = [on("upper", "u", reach * 0.5 - gap / 2.0), on("hand", "h", reach * 0.5 - gap / 2.0)];
    let verdict = |self_margin: f64| {
        let settings = CollisionSettings { self_margin, ..CollisionSettings::default() };
        let world = CollisionWorld::new(&model, &near, settings, 0).unwrap();
        let pair = world.pairs(&model).into_iter().find(|p| (p.link1.as_str(), p.link2.as_str()) == ("upper", "hand"));
        pair.map(|p| p.excluded)
    };
    assert_eq!(verdict(0.01), Some(Some(PairExclusion::CloseAtHome)));
    assert_eq!(verdict(0.001), Some(None));
}

/// Pair set-up scales with the robot: a chain at the link limit (1000 links, 999 with a sphere)
/// builds (the old set-up searched a list per body pair and never finished). Prints the time; no
/// timing assertion.
#[test]
fn a_thousand_link_chain_builds_its_pairs() {
    let mut urdf = String::from(r#"<robot name="chain"><link name="l0"/>"#);
    for i in 1..=999 {
        urdf += &format!(
            r#"<link name="l{i}"><collision><geometry><sphere radius="0.03"/></geometry></collision></link>
<joint name="j{i}" type="revolute"><parent link="l{}"/><child link="l{i}"/><origin xyz="0 0 0.1"/><axis xyz="{}"/><limit lower="-0.3" upper="0.3" effort="1" velocity="1"/></joint>"#,
            i - 1,
            if i % 2 == 0 { "1 0 0" } else { "0 1 0" }
        );
    }
    urdf += "</robot>";
    let model = RobotModel::from_urdf_str(&urdf).unwrap();
    let start = std::time::Instant::now();
    let world = CollisionWorld::new(&model, &[], CollisionSettings::default(), 0).unwrap();
    eprintln!("1000-link chain: {} checked body pairs in {:?}", world.self_pair_count(), start.elapsed());
    let verdicts = world.pairs(&model);
    assert_eq!(verdicts.len(), 999 * 998 / 2);
    assert_eq!(verdicts.iter().filter(|p| p.excluded == Some(PairExclusion::Adjacent)).count(), 998);
    assert!(world.self_pair_count() > 400_000);
}

/// The memos (`memo.rs`: self pairs, and each link body's gap to the world bodies) skip exact
/// queries but change nothing: along a path of small steps with jumps, cost and gradient are the
/// same to the bit as a world that forgets its memos before every evaluation, and queries were skipped.
#[test]
fn memos_skip_queries_and_change_nothing() {
    let model = test_arm();
    let cube = |s: f64| -> Vec<[f64; 3]> {
        let mut p = Vec::new();
        for x in [-s, s] {
            for y in [-s, s] {
                for z in [-s * 1.5, s * 1.5] {
                    p.push([x, y, z]);
                }
            }
        }
        p
    };
    let hull = |link: &str, name: &str, pose: Transform| ShapeSpec {
        name: name.into(),
        frame: link.into(),
        pose,
        geometry: ShapeGeometry::ConvexHull { points: cube(0.03) },
    };
    // Hulls on two links that are not adjacent, a few centimetres apart around the zero pose.
    let reach = (hand_position(&model) - Kinematics::new(&model).link_position(model.link_index("upper").unwrap())).norm();
    let p = hand_position(&model);
    let shapes = [
        hull("upper", "u", at(0.0, 0.0, 0.0)),
        hull("hand", "h", at(-reach + 0.09, 0.0, 0.0)),
        hull("hand", "h2", at(-reach + 0.11, 0.03, 0.0)),
        world_shape("crate", at(p.x + 0.08, p.y, p.z), ShapeGeometry::Box { size: [0.04, 0.2, 0.2] }),
        world_shape("post", at(p.x - 0.05, p.y + 0.12, p.z), ShapeGeometry::Capsule { radius: 0.04, length: 0.3 }),
    ];
    let settings = CollisionSettings { self_margin: 0.01, ..CollisionSettings::default() };
    let world = CollisionWorld::new(&model, &shapes, settings, 0).unwrap();
    let fresh = world.clone();
    let obj = avoidance();
    let mut rng = SplitMix64::new(11);
    let mut x = vec![0.0; model.variable_count()];
    let mut active = 0;
    for step in 0..400 {
        let size = if step % 50 == 49 { 0.5 } else { 0.004 };
        for v in x.iter_mut().skip(crate::robot::ROOT_VARS) {
            *v = (*v + rng.range(-size, size)).clamp(-1.0, 1.0);
        }
        let (mut g1, mut g2) = (vec![0.0; x.len()], vec![0.0; x.len()]);
        let c1 = eval_in(&model, &world, obj.as_ref(), &x, &History::default(), 0.0, &mut g1);
        fresh.forget_memos();
        let c2 = eval_in(&model, &fresh, obj.as_ref(), &x, &History::default(), 0.0, &mut g2);
        assert_eq!(c1.to_bits(), c2.to_bits(), "step {step}");
        assert!(g1.iter().zip(&g2).all(|(a, b)| a.to_bits() == b.to_bits()), "step {step}");
        active += usize::from(c1 > 0.0);
    }
    assert!(world.self_pair_count() > 0);
    assert!(world.memo_skips.get() > 0, "no query skipped");
    assert!(active > 0, "no step came within the self margin");
}
