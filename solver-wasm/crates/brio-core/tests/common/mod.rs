//! Shared helpers of the integration tests: robot files and solver set-up.
#![allow(dead_code)]

use brio_core::{Goal, ObjectiveSpec, SolveInput, Solver, SolverConfig};

/// Text of a robot file under `robots/` (installed by `npm run setup`).
pub fn robot_file(path: &str) -> String {
    let full = format!("{}/../../../robots/{path}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&full).unwrap_or_else(|e| panic!("{full}: {e} (run `node scripts/setup.mjs` to install robot data)"))
}

pub fn panda_urdf() -> String {
    robot_file("panda/urdf/panda.urdf")
}

pub fn panda_collision_urdf() -> String {
    robot_file("panda/urdf/panda_collision.urdf")
}

/// The Panda's "ready" pose.
pub const PANDA_READY: [(&str, f64); 7] = [
    ("panda_joint1", 0.0),
    ("panda_joint2", -0.785),
    ("panda_joint3", 0.0),
    ("panda_joint4", -2.356),
    ("panda_joint5", 0.0),
    ("panda_joint6", 1.571),
    ("panda_joint7", 0.785),
];

pub fn objective(json: &str) -> ObjectiveSpec {
    serde_json::from_str(json).unwrap_or_else(|e| panic!("{json}: {e}"))
}

/// Position + orientation match on `link`, smoothness and joint limits.
pub fn core_objectives(link: &str) -> Vec<ObjectiveSpec> {
    vec![
        objective(&format!(r#"{{"name":"position","weight":50,"kind":"PositionMatch","link":"{link}"}}"#)),
        objective(&format!(r#"{{"name":"orientation","weight":30,"kind":"OrientationMatch","link":"{link}"}}"#)),
        objective(r#"{"name":"smooth","weight":10,"kind":"SmoothnessMacro"}"#),
        objective(r#"{"name":"limits","weight":10,"kind":"JointLimits"}"#),
    ]
}

pub fn panda_config(urdf: String, objectives: Vec<ObjectiveSpec>) -> SolverConfig {
    SolverConfig { urdf, objectives, initial_joints: PANDA_READY.iter().map(|(n, v)| (n.to_string(), *v)).collect(), ..SolverConfig::default() }
}

pub fn solver(config: &SolverConfig) -> Solver {
    Solver::new(config).unwrap_or_else(|e| panic!("solver: {e}"))
}

pub fn input(time: f64, goals: &[(&str, Goal)]) -> SolveInput {
    SolveInput { time, goals: goals.iter().map(|(n, g)| (n.to_string(), g.clone())).collect(), ..SolveInput::default() }
}

/// The world pose of `link` in a state.
pub fn link_pose(state: &brio_core::State, link: &str) -> brio_core::Transform {
    state.frames.iter().find(|f| f.link == link).unwrap_or_else(|| panic!("no frame {link}")).world
}

pub fn distance(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// Angle between two `[x, y, z, w]` unit quaternions, radians.
pub fn angle(a: [f64; 4], b: [f64; 4]) -> f64 {
    let dot = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]).abs().min(1.0);
    2.0 * dot.acos()
}

/// A point on a `radius` circle in the y–z plane around `center`, at `time` with `hz` turns per second.
pub fn circle(center: [f64; 3], radius: f64, hz: f64, time: f64) -> [f64; 3] {
    let a = 2.0 * std::f64::consts::PI * hz * time;
    [center[0], center[1] + radius * a.cos(), center[2] + radius * a.sin()]
}
