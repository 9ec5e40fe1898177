//! The wasm-bindgen facade over `brio-core`: conversion and error mapping only.
//!
//! Errors are thrown as JS `Error`s whose `name` is the error kind (`invalidUrdf`, `unknownLink`, …,
//! see `SolverError::kind`) and whose `message` is the human-readable text. Malformed input that
//! cannot even be converted is thrown with kind `invalidInput`.

use brio_bindings::BindingError;
use brio_core::{RobotInfo, RobotModel, SolveInput, SolverConfig, SolverError};
use serde::Serialize;
use wasm_bindgen::prelude::*;

mod input;
mod state_js;
mod warm_up;
use state_js::StateWriter;

#[wasm_bindgen(start)]
fn start() {
    console_error_panic_hook::set_once();
}

/// The crate version, for the worker's `ready` message.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

/// A JS `Error` named by the kind; the message is clipped (`brio_bindings::clip`): a caller's
/// long text is never echoed whole.
pub(crate) fn js_error(kind: &str, message: &str) -> JsValue {
    let e = js_sys::Error::new(&brio_bindings::clip(message));
    e.set_name(kind);
    e.into()
}

pub(crate) fn binding_error(e: BindingError) -> JsValue {
    js_error(e.kind, &e.message)
}

fn solver_error(e: SolverError) -> JsValue {
    binding_error(e.into())
}

fn to_js<T: Serialize>(v: &T) -> Result<JsValue, JsValue> {
    v.serialize(&serde_wasm_bindgen::Serializer::new().serialize_missing_as_null(true))
        .map_err(|e| js_error("invalidInput", &format!("could not convert the result: {e}")))
}

/// The solver's input limits (`brio_core::limits`), for the app's schema and messages.
#[wasm_bindgen(unchecked_return_type = "Limits")]
pub fn limits() -> Result<JsValue, JsValue> {
    to_js(&brio_core::limits::LIMITS)
}

/// The name of every objective kind the solver builds (`"kind"` of an objective spec), for the
/// check that the app's behaviour catalog has exactly these.
#[wasm_bindgen(js_name = objectiveKinds, unchecked_return_type = "string[]")]
pub fn objective_kinds() -> Result<JsValue, JsValue> {
    to_js(&brio_core::ObjectiveKind::names())
}

/// Parses URDF text and describes the robot (links, joints, limits), or throws a typed error.
#[wasm_bindgen(js_name = inspectUrdf, unchecked_return_type = "RobotInfo")]
pub fn inspect_urdf(urdf: &str) -> Result<JsValue, JsValue> {
    let model = RobotModel::from_urdf_str(urdf).map_err(solver_error)?;
    to_js(&RobotInfo::from(&model))
}

/// A solver for one robot and one set of objectives (see `brio_core::Solver`).
#[wasm_bindgen]
pub struct Solver {
    inner: brio_core::Solver,
    state: StateWriter,
}

#[wasm_bindgen]
impl Solver {
    /// `config`: `{ urdf, objectives, rootBounds?, initialJoints?, shapes?, options? }`.
    #[wasm_bindgen(constructor)]
    pub fn new(#[wasm_bindgen(unchecked_param_type = "SolverConfig")] config: JsValue) -> Result<Solver, JsValue> {
        let config: SolverConfig = input::read("solver config", &config)?;
        Ok(Solver { inner: brio_core::Solver::new(&config).map_err(solver_error)?, state: StateWriter::default() })
    }

    /// Actuated joint names, in the order of `State.jointValues`.
    #[wasm_bindgen(js_name = jointNames)]
    pub fn joint_names(&self) -> Vec<String> {
        self.inner.joint_names()
    }

    /// The robot's links and joints.
    #[wasm_bindgen(js_name = robotInfo, unchecked_return_type = "RobotInfo")]
    pub fn robot_info(&self) -> Result<JsValue, JsValue> {
        to_js(&RobotInfo::from(self.inner.model()))
    }

    #[wasm_bindgen(js_name = objectiveNames)]
    pub fn objective_names(&self) -> Vec<String> {
        self.inner.objective_names()
    }

    /// `input`: `{ time, goals?, weights?, shapeUpdates? }`. Returns the solved State.
    #[wasm_bindgen(unchecked_return_type = "State")]
    pub fn solve(&mut self, #[wasm_bindgen(unchecked_param_type = "SolveInput")] input: JsValue) -> Result<JsValue, JsValue> {
        self.solve_into(input, JsValue::NULL)
    }

    /// `solve`, but the State is written into `state` — a State this solver returned before — in
    /// place and returned: no new object tree per frame, so no garbage collection in the frame loop
    /// (the worker's path; its frames are copied by `postMessage`). A missing or foreign `state`
    /// gives a new object, as `solve` does. Same values as `solve`.
    #[wasm_bindgen(js_name = solveInto, unchecked_return_type = "State")]
    pub fn solve_into(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "SolveInput")] input: JsValue,
        #[wasm_bindgen(unchecked_param_type = "State | null")] state: JsValue,
    ) -> Result<JsValue, JsValue> {
        let input: SolveInput = input::read("solve input", &input)?;
        let solved = self.inner.solve(&input).map_err(solver_error)?;
        Ok(self.state.write(&solved, &state))
    }
}

#[wasm_bindgen]
impl Solver {
    /// Link poses for the actuated joint values `joints` (`Float64Array`, `jointNames()` order):
    /// the State's `frames`, without solving and without changing the solver.
    #[wasm_bindgen(unchecked_return_type = "LinkFrame[]")]
    pub fn forward(&self, joints: &[f64]) -> Result<JsValue, JsValue> {
        to_js(&self.inner.forward(joints).map_err(solver_error)?)
    }

    /// Every pair of links that both have collision bodies: `{ link1, link2, checked, excluded }`,
    /// `excluded` saying why an unchecked pair is not checked.
    #[wasm_bindgen(js_name = collisionPairs, unchecked_return_type = "CollisionPair[]")]
    pub fn collision_pairs(&self) -> Result<JsValue, JsValue> {
        to_js(&self.inner.collision_pairs())
    }
}
