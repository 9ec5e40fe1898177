//! A warm-up at load time, so a fresh worker or process is fast from its first real frame.
//!
//! V8 (Chrome and Node) compiles a wasm function on its first call with its baseline compiler
//! (Liftoff) and recompiles it with the optimising one (TurboFan) only once it has run enough
//! (its "tiering budget"), on background threads. Measured on a fresh Node process, the Panda's
//! frames ran 2–2.5× slower for their first ~900 frames (15 s at 60 Hz) while ~60 functions
//! tiered up one by one (see docs/benchmarks.md). `warmUp` runs every code path of a frame —
//! the JS → Rust input conversion, every objective kind, collision with every shape type, shape
//! updates, weight changes, stuck frames (escape), the State conversion — on the test arm, through
//! this facade's own `Solver`, long enough that the hot functions reach their budget here.

use brio_core::TEST_ARM_URDF;
use wasm_bindgen::prelude::*;

use crate::Solver;

/// Frames of the default warm-up (see docs/benchmarks.md for how it was chosen).
pub const DEFAULT_FRAMES: u32 = 1500;

const OBJECTIVES: &str = r#"[
  { "name": "avoid", "weight": 20, "kind": "CollisionAvoidance" },
  { "name": "limits", "weight": 10, "kind": "JointLimits" },
  { "name": "jv", "weight": 1, "kind": "JointVelocityMinimization" },
  { "name": "ja", "weight": 1, "kind": "JointAccelerationMinimization" },
  { "name": "jj", "weight": 1, "kind": "JointJerkMinimization" },
  { "name": "ov", "weight": 1, "kind": "OriginVelocityMinimization" },
  { "name": "oa", "weight": 1, "kind": "OriginAccelerationMinimization" },
  { "name": "oj", "weight": 1, "kind": "OriginJerkMinimization" },
  { "name": "smooth", "weight": 10, "kind": "SmoothnessMacro" },
  { "name": "pbound", "weight": 5, "kind": "PositionBounding", "link": "hand",
    "goal": { "type": "Ellipse", "translation": [0.2, 0, 0.4], "rotation": [0, 0, 0, 1], "size": [0.3, 0.3, 0.3] } },
  { "name": "obound", "weight": 5, "kind": "OrientationBounding", "link": "hand",
    "goal": { "type": "RotationRange", "rotation": [0, 0, 0, 1], "delta": 1.0 } },
  { "name": "jbound", "weight": 5, "kind": "JointBounding", "joint": "elbow", "goal": { "type": "ScalarRange", "value": 0.2, "delta": 0.8 } },
  { "name": "reach", "weight": 50, "kind": "PositionMatch", "link": "tip", "goal": { "type": "Translation", "value": [0.2, 0, 0.4] } },
  { "name": "turn", "weight": 20, "kind": "OrientationMatch", "link": "hand", "goal": { "type": "Rotation", "value": [0, 0.38, 0, 0.92] } },
  { "name": "slide", "weight": 5, "kind": "JointMatch", "joint": "slide", "goal": { "type": "Scalar", "value": 0.1 } },
  { "name": "apart", "weight": 5, "kind": "DistanceMatch", "link1": "hand", "link2": "upper", "goal": { "type": "Scalar", "value": 0.3 } },
  { "name": "pmirror", "weight": 2, "kind": "PositionMirroring", "link1": "fore", "link2": "hand", "goal": { "type": "Translation", "value": [0.1, 0, 0] } },
  { "name": "omirror", "weight": 2, "kind": "OrientationMirroring", "link1": "fore", "link2": "hand", "goal": { "type": "Rotation", "value": [0, 0, 0, 1] } },
  { "name": "jmirror", "weight": 2, "kind": "JointMirroring", "joint1": "shoulder", "joint2": "elbow", "goal": { "type": "Scalar", "value": 0.1 } },
  { "name": "wander", "weight": 10, "kind": "PositionLiveliness", "link": "tip", "frequency": 1, "goal": { "type": "Size", "value": [0.02, 0.02, 0.02] } },
  { "name": "nod", "weight": 5, "kind": "OrientationLiveliness", "link": "hand", "frequency": 0.5, "goal": { "type": "Size", "value": [0.1, 0.1, 0.1] } },
  { "name": "sway", "weight": 5, "kind": "JointLiveliness", "joint": "wrist", "frequency": 0.5, "goal": { "type": "Scalar", "value": 0.1 } },
  { "name": "breathe", "weight": 5, "kind": "RelativeMotionLiveliness", "link1": "hand", "link2": "base", "frequency": 0.3, "goal": { "type": "Scalar", "value": 0.01 } },
  { "name": "sag", "weight": 1, "kind": "Gravity", "link": "fore" },
  { "name": "balance", "weight": 1, "kind": "CenterOfMass", "goal": { "type": "Translation", "value": [0, 0, 0.2] } }
]"#;

const SHAPES: &str = r#"[
  { "name": "box", "frame": "world", "pose": { "translation": [0.3, 0.15, 0.3], "rotation": [0, 0, 0, 1] }, "type": "Box", "size": [0.05, 0.05, 0.05] },
  { "name": "ball", "frame": "world", "pose": { "translation": [0.3, -0.15, 0.3], "rotation": [0, 0, 0, 1] }, "type": "Sphere", "radius": 0.03 },
  { "name": "post", "frame": "world", "pose": { "translation": [-0.3, 0, 0.3], "rotation": [0, 0, 0, 1] }, "type": "Cylinder", "radius": 0.03, "length": 0.3 },
  { "name": "bar", "frame": "world", "pose": { "translation": [0, 0.3, 0.3], "rotation": [0.7071, 0, 0, 0.7071] }, "type": "Capsule", "radius": 0.02, "length": 0.2 },
  { "name": "rock", "frame": "world", "pose": { "translation": [0, -0.3, 0.3], "rotation": [0, 0, 0, 1] }, "type": "ConvexHull",
    "points": [[0, 0, 0], [0.05, 0, 0], [0, 0.05, 0], [0, 0, 0.05], [0.04, 0.04, 0.04]] },
  { "name": "tool", "frame": "hand", "pose": { "translation": [0, 0, 0.03], "rotation": [0, 0, 0, 1] }, "type": "Sphere", "radius": 0.02 }
]"#;

fn json(text: &str) -> JsValue {
    js_sys::JSON::parse(text).expect("the warm-up's own JSON parses")
}

fn config() -> JsValue {
    let bounds = r#"[{ "value": 0, "delta": 0.05 }, { "value": 0, "delta": 0.05 }, { "value": 0, "delta": 0 },
      { "value": 0, "delta": 0 }, { "value": 0, "delta": 0 }, { "value": 0, "delta": 0.2 }]"#;
    let c = json(&format!(r#"{{ "objectives": {OBJECTIVES}, "shapes": {SHAPES}, "rootBounds": {bounds}, "options": {{ "seed": 7 }} }}"#));
    js_sys::Reflect::set(&c, &"urdf".into(), &TEST_ARM_URDF.into()).expect("an object takes a field");
    c
}

/// Frame `i`'s request: a target on a circle (held still for 20 of every 100 frames, so frames get
/// stuck and escape), a weight change every 30 frames, a shape update every 45.
fn input(i: u32) -> JsValue {
    let t = f64::from(i) / 60.0;
    let phase = if i % 100 >= 80 { f64::from(i - i % 100 + 80) / 60.0 } else { t };
    let (s, c) = (phase * std::f64::consts::PI).sin_cos();
    let target = format!("[{}, {}, {}]", 0.2 + 0.05 * c, 0.1 * s, 0.4 + 0.05 * s);
    let weights = if i.is_multiple_of(30) { format!(r#", "weights": {{ "wander": {} }}"#, 5 + i % 7) } else { String::new() };
    let updates = match i % 450 {
        45 => r#"{ "op": "add", "shape": { "name": "extra", "frame": "world", "pose": { "translation": [0.4, 0, 0.1], "rotation": [0, 0, 0, 1] }, "type": "Box", "size": [0.02, 0.02, 0.02] } }"#.to_string(),
        90 => r#"{ "op": "delete", "name": "extra" }"#.to_string(),
        k if k % 45 == 0 => format!(r#"{{ "op": "move", "name": "box", "pose": {{ "translation": [0.3, {}, 0.3], "rotation": [0, 0, 0, 1] }} }}"#, 0.1 + 0.01 * f64::from(i % 9)),
        _ => String::new(),
    };
    let updates = if updates.is_empty() { updates } else { format!(r#", "shapeUpdates": [{updates}]"#) };
    json(&format!(r#"{{ "time": {t}, "goals": {{ "reach": {{ "type": "Translation", "value": {target} }} }}{weights}{updates} }}"#))
}

/// Solves `frames` frames (default 1500) of the warm-up scenario and returns the last State's
/// total cost (so the work cannot be skipped). Throws only on a bug of the warm-up itself.
#[wasm_bindgen(js_name = warmUp)]
pub fn warm_up(frames: Option<u32>) -> Result<f64, JsValue> {
    let mut solver = Solver::new(config())?;
    let mut cost = 0.0;
    for i in 0..frames.unwrap_or(DEFAULT_FRAMES) {
        let state = solver.solve(input(i))?;
        cost = js_sys::Reflect::get(&state, &"totalCost".into())?.as_f64().unwrap_or(f64::NAN);
    }
    Ok(cost)
}

#[cfg(test)]
mod tests {
    /// "Every objective kind": a kind added to the solver is added to the warm-up too.
    #[test]
    fn the_warm_up_runs_every_objective_kind() {
        let specs: Vec<serde_json::Value> = serde_json::from_str(super::OBJECTIVES).expect("the warm-up's objectives parse");
        let mut warmed: Vec<&str> = specs.iter().filter_map(|s| s["kind"].as_str()).collect();
        let mut kinds = brio_core::ObjectiveKind::names().to_vec();
        warmed.sort_unstable();
        kinds.sort_unstable();
        assert_eq!(warmed, kinds);
    }
}
