//! Forward kinematics of the real Panda URDF against transforms composed by hand from the joint
//! origins in that file, with plain 4×4 matrices (no nalgebra), for several joint vectors.

use brio_core::{Kinematics, RobotModel, ROOT_VARS};

type M4 = [[f64; 4]; 4];

fn mul(a: &M4, b: &M4) -> M4 {
    let mut c = [[0.0; 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            c[i][j] = (0..4).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

fn translate(x: f64, y: f64, z: f64) -> M4 {
    [[1.0, 0.0, 0.0, x], [0.0, 1.0, 0.0, y], [0.0, 0.0, 1.0, z], [0.0, 0.0, 0.0, 1.0]]
}

fn rot_x(a: f64) -> M4 {
    let (s, c) = a.sin_cos();
    [[1.0, 0.0, 0.0, 0.0], [0.0, c, -s, 0.0], [0.0, s, c, 0.0], [0.0, 0.0, 0.0, 1.0]]
}

fn rot_z(a: f64) -> M4 {
    let (s, c) = a.sin_cos();
    [[c, -s, 0.0, 0.0], [s, c, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
}

const HALF_PI: f64 = std::f64::consts::FRAC_PI_2;

/// panda.urdf joint origins (xyz, roll); every Panda joint axis is z and no origin has pitch/yaw.
const JOINTS: [([f64; 3], f64); 7] = [
    ([0.0, 0.0, 0.333], 0.0),
    ([0.0, 0.0, 0.0], -HALF_PI),
    ([0.0, -0.316, 0.0], HALF_PI),
    ([0.0825, 0.0, 0.0], HALF_PI),
    ([-0.0825, 0.384, 0.0], -HALF_PI),
    ([0.0, 0.0, 0.0], HALF_PI),
    ([0.088, 0.0, 0.0], HALF_PI),
];

/// World transforms of panda_link1..7 and panda_hand (link8 at +0.107 z, then yaw −π/4).
fn by_hand(q: &[f64; 7]) -> Vec<M4> {
    let mut t = translate(0.0, 0.0, 0.0);
    let mut out = Vec::new();
    for (i, (xyz, roll)) in JOINTS.iter().enumerate() {
        t = mul(&mul(&mul(&t, &translate(xyz[0], xyz[1], xyz[2])), &rot_x(*roll)), &rot_z(q[i]));
        out.push(t);
    }
    let hand = mul(&mul(&t, &translate(0.0, 0.0, 0.107)), &rot_z(-std::f64::consts::FRAC_PI_4));
    out.push(hand);
    out
}

fn panda() -> RobotModel {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../../robots/panda/urdf/panda.urdf");
    let text = std::fs::read_to_string(path).expect("robot data is installed (run `npm run setup`)");
    RobotModel::from_urdf_str(&text).expect("panda parses")
}

#[test]
fn panda_fk_matches_hand_composed_transforms() {
    let model = panda();
    let names = ["panda_link1", "panda_link2", "panda_link3", "panda_link4", "panda_link5", "panda_link6", "panda_link7", "panda_hand"];
    let links: Vec<usize> = names.iter().map(|n| model.link_index(n).unwrap()).collect();
    let vectors: [[f64; 7]; 5] = [
        [0.0; 7],
        [0.3, -0.5, 0.2, -1.8, 0.4, 1.6, -0.7],
        [-2.5, 1.2, -2.0, -0.3, 2.2, 3.0, 2.5],
        [1.0, 1.0, 1.0, -1.0, 1.0, 1.0, 1.0],
        [0.123, -1.7, 2.8, -3.0, -2.8, 0.1, -2.8],
    ];
    let mut kin = Kinematics::new(&model);
    for q in &vectors {
        let mut x = vec![0.0; model.variable_count()];
        x[ROOT_VARS..ROOT_VARS + 7].copy_from_slice(q);
        kin.update(&model, &x);
        for (expected, &link) in by_hand(q).iter().zip(&links) {
            let got = kin.link_world[link].to_homogeneous();
            for i in 0..3 {
                for j in 0..4 {
                    assert!(
                        (got[(i, j)] - expected[i][j]).abs() < 1e-12,
                        "{} at q={q:?}: ({i},{j}) {} vs {}",
                        model.links[link].name,
                        got[(i, j)],
                        expected[i][j]
                    );
                }
            }
        }
    }
}

#[test]
fn panda_model_has_seven_arm_joints_and_a_mimic_finger() {
    let model = panda();
    let names = model.joint_names();
    assert_eq!(&names[..7], &["panda_joint1", "panda_joint2", "panda_joint3", "panda_joint4", "panda_joint5", "panda_joint6", "panda_joint7"]);
    let finger2 = model.movable_joint_index("panda_finger_joint2").unwrap();
    assert!(matches!(model.joints[finger2].drive, brio_core::JointDrive::Mimic { .. }));
    assert!(model.joints.iter().all(|j| j.max_velocity.is_finite() || !j.kind.is_movable()));
}
