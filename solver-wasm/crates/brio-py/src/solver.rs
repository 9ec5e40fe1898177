//! `brio.Solver`: one robot, one set of objectives, solved per frame (see `brio_core::Solver`).

use std::sync::{Mutex, MutexGuard};

use brio_bindings::from_json;
use brio_core::{RobotInfo, SolveInput, SolverConfig};
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyFloat};

use crate::convert::to_python;
use crate::errors::{solver_error, to_py};
use crate::state::{LinkFrame, State};
use crate::walk::Walk;

/// A solver for one robot and one set of objectives.
///
/// Safe to share between threads: calls on one solver take turns, and `solve` releases the GIL
/// while it solves, so solvers in different threads solve in parallel.
#[pyclass(module = "brio", frozen)]
pub struct Solver {
    inner: Mutex<brio_core::Solver>,
}

/// The JS names of the solver config's keyword arguments, in the order of `Solver.__new__`'s.
const CONFIG_FIELDS: [&str; 5] = ["objectives", "initialJoints", "shapes", "rootBounds", "options"];

impl Solver {
    fn build(json: &str) -> PyResult<Solver> {
        let config: SolverConfig = from_json("solver config", json).map_err(to_py)?;
        let inner = brio_core::Solver::new(&config).map_err(solver_error)?;
        Ok(Solver { inner: Mutex::new(inner) })
    }

    fn lock(&self) -> PyResult<MutexGuard<'_, brio_core::Solver>> {
        // Only a panic inside the solver poisons the lock; its state may then be half-updated.
        self.inner.lock().map_err(|_| PyRuntimeError::new_err("this solver failed inside an earlier call (a bug in brio); build a new one"))
    }
}

#[pymethods]
impl Solver {
    /// Builds a solver from URDF text and the same objective, shape, root-bound and option dicts
    /// (or brio's typed classes) as the JS `new Solver({...})`.
    #[new]
    #[pyo3(signature = (urdf, *, objectives = None, initial_joints = None, shapes = None, root_bounds = None, options = None))]
    fn new(
        urdf: &Bound<'_, PyAny>,
        objectives: Option<&Bound<'_, PyAny>>,
        initial_joints: Option<&Bound<'_, PyAny>>,
        shapes: Option<&Bound<'_, PyAny>>,
        root_bounds: Option<&Bound<'_, PyAny>>,
        options: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Solver> {
        let mut walk = Walk::object("solver config");
        walk.field("urdf", urdf).map_err(to_py)?;
        for (js_name, value) in CONFIG_FIELDS.iter().zip([objectives, initial_joints, shapes, root_bounds, options]) {
            if let Some(value) = value.filter(|v| !v.is_none()) {
                walk.field(js_name, value).map_err(to_py)?;
            }
        }
        Solver::build(&walk.finish())
    }

    /// Builds a solver from one JS-shaped config dict (`urdf`, `objectives`, `initialJoints`,
    /// `shapes`, `rootBounds`, `options`): the object a JS program passes to `new Solver`, e.g.
    /// read from a JSON file that serves both.
    #[staticmethod]
    fn from_config(config: &Bound<'_, PyAny>) -> PyResult<Solver> {
        Solver::build(&Walk::whole("solver config", config).map_err(to_py)?)
    }

    /// Solves the frame at `time` (seconds, never decreasing), after applying goal and weight
    /// changes by objective name (they persist) and shape updates. `proximity=True` lists the
    /// near pairs in `State.proximity`. On any error nothing changes. The GIL is released while
    /// the solver works.
    #[pyo3(signature = (time, *, goals = None, weights = None, shape_updates = None, proximity = false))]
    fn solve(
        &self,
        py: Python<'_>,
        time: &Bound<'_, PyAny>,
        goals: Option<&Bound<'_, PyAny>>,
        weights: Option<&Bound<'_, PyAny>>,
        shape_updates: Option<&Bound<'_, PyAny>>,
        proximity: bool,
    ) -> PyResult<State> {
        let mut walk = Walk::object("solve input");
        match time.cast::<PyFloat>() {
            Ok(t) => walk.number_field("time", t.value()),
            Err(_) => walk.field("time", time),
        }
        .map_err(to_py)?;
        for (key, value) in [("goals", goals), ("weights", weights), ("shapeUpdates", shape_updates)] {
            if let Some(value) = value.filter(|v| !v.is_none()) {
                walk.field(key, value).map_err(to_py)?;
            }
        }
        if proximity {
            walk.field("proximity", pyo3::types::PyBool::new(py, true).as_any()).map_err(to_py)?;
        }
        let input: SolveInput = from_json("solve input", &walk.finish()).map_err(to_py)?;
        let solved = py.detach(|| self.lock().map(|mut solver| solver.solve(&input)))?;
        solved.map(State).map_err(solver_error)
    }

    /// Actuated joint names, in the order of `State.joint_values`.
    fn joint_names(&self) -> PyResult<Vec<String>> {
        Ok(self.lock()?.joint_names())
    }

    /// Objective names, in the order they were given.
    fn objective_names(&self) -> PyResult<Vec<String>> {
        Ok(self.lock()?.objective_names())
    }

    /// The robot's name, root link, links and joints (with limits), as the JS `robotInfo()`.
    fn robot_info<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_python(py, &RobotInfo::from(self.lock()?.model()))
    }

    /// Link poses for the actuated joint values `joints` (`joint_names()` order), without solving
    /// and without changing anything: `State.frames` for those joints.
    fn forward<'py>(&self, py: Python<'py>, joints: Vec<f64>) -> PyResult<Bound<'py, PyDict>> {
        let frames = self.lock()?.forward(&joints).map_err(solver_error)?;
        let d = PyDict::new(py);
        for f in &frames {
            d.set_item(&f.link, LinkFrame::from(f))?;
        }
        Ok(d)
    }

    /// Every pair of links that both have collision bodies: `{link1, link2, checked, excluded}`,
    /// `excluded` saying why an unchecked pair is not checked.
    fn collision_pairs<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_python(py, &self.lock()?.collision_pairs())
    }
}
