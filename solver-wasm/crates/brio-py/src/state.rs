//! The solved `State` and its parts as Python classes.
//!
//! A solve wraps the Rust `State` as it is; each attribute builds its Python objects when it is
//! read (a new object per read). Building every frame's transforms eagerly would cost a Panda
//! ~10 µs per solve, Romeo ~60 µs, whether the loop reads them or not; lazily, a solve pays for
//! what it reads (`state.frames["panda_hand"].world.translation`: one dict of frames, one tuple).

use brio_core::{LinkFrame as CoreFrame, ObjectiveCost as CoreCost, Proximity as CoreProximity, State as CoreState, Transform as CoreTransform};
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use crate::convert::to_python;

/// A rigid transform: `translation` in metres, `rotation` an `(x, y, z, w)` unit quaternion.
#[pyclass(module = "brio", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct Transform(pub CoreTransform);

#[pymethods]
impl Transform {
    #[new]
    #[pyo3(signature = (translation = (0.0, 0.0, 0.0), rotation = (0.0, 0.0, 0.0, 1.0)))]
    fn new(translation: (f64, f64, f64), rotation: (f64, f64, f64, f64)) -> Transform {
        let (x, y, z) = translation;
        let (qx, qy, qz, qw) = rotation;
        Transform(CoreTransform { translation: [x, y, z], rotation: [qx, qy, qz, qw] })
    }

    #[getter]
    fn translation<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        PyTuple::new(py, self.0.translation)
    }

    #[getter]
    fn rotation<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        PyTuple::new(py, self.0.rotation)
    }

    /// The 4×4 homogeneous matrix (numpy), rotation from the normalised quaternion.
    fn matrix<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let [x, y, z, w] = self.0.rotation;
        let n = (x * x + y * y + z * z + w * w).sqrt();
        let (x, y, z, w) = (x / n, y / n, z / n, w / n);
        let [tx, ty, tz] = self.0.translation;
        #[rustfmt::skip]
        let m = [
            1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - z * w), 2.0 * (x * z + y * w), tx,
            2.0 * (x * y + z * w), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - x * w), ty,
            2.0 * (x * z - y * w), 2.0 * (y * z + x * w), 1.0 - 2.0 * (x * x + y * y), tz,
            0.0, 0.0, 0.0, 1.0,
        ];
        PyArray1::from_slice(py, &m).reshape([4, 4])
    }

    /// `{"translation": [...], "rotation": [...]}`, the JS shape (also how a Transform is read as input).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_python(py, &self.0)
    }

    fn __repr__(&self) -> String {
        format!("Transform(translation={:?}, rotation={:?})", tuple3(self.0.translation), tuple4(self.0.rotation))
    }
}

fn tuple3(v: [f64; 3]) -> (f64, f64, f64) {
    (v[0], v[1], v[2])
}

fn tuple4(v: [f64; 4]) -> (f64, f64, f64, f64) {
    (v[0], v[1], v[2], v[3])
}

/// One link's pose in the world (`world`) and relative to its parent link (`local`).
#[pyclass(module = "brio", frozen, get_all)]
pub struct LinkFrame {
    pub link: String,
    pub world: Transform,
    pub local: Transform,
}

#[pymethods]
impl LinkFrame {
    fn __repr__(&self) -> String {
        format!("LinkFrame(link={:?}, world={}, local={})", self.link, self.world.__repr__(), self.local.__repr__())
    }
}

impl From<&CoreFrame> for LinkFrame {
    fn from(f: &CoreFrame) -> Self {
        LinkFrame { link: f.link.clone(), world: Transform(f.world), local: Transform(f.local) }
    }
}

/// The closest approach of two collision bodies (links or shapes): signed `distance` in metres
/// (negative when they overlap) and the closest `points` on each, world frame.
#[pyclass(module = "brio", frozen, get_all)]
pub struct Proximity {
    pub shape1: String,
    pub shape2: String,
    pub distance: f64,
    pub points: ((f64, f64, f64), (f64, f64, f64)),
}

#[pymethods]
impl Proximity {
    fn __repr__(&self) -> String {
        format!("Proximity(shape1={:?}, shape2={:?}, distance={})", self.shape1, self.shape2, self.distance)
    }
}

impl From<&CoreProximity> for Proximity {
    fn from(p: &CoreProximity) -> Self {
        Proximity { shape1: p.shape1.clone(), shape2: p.shape2.clone(), distance: p.distance, points: (tuple3(p.points[0]), tuple3(p.points[1])) }
    }
}

/// One objective's part in the last solve: its unweighted `cost` (0 = satisfied) and `weight`.
#[pyclass(module = "brio", frozen, get_all)]
pub struct ObjectiveCost {
    pub name: String,
    pub cost: f64,
    pub weight: f64,
}

#[pymethods]
impl ObjectiveCost {
    fn __repr__(&self) -> String {
        format!("ObjectiveCost(name={:?}, cost={}, weight={})", self.name, self.cost, self.weight)
    }
}

impl From<&CoreCost> for ObjectiveCost {
    fn from(c: &CoreCost) -> Self {
        ObjectiveCost { name: c.name.clone(), cost: c.cost, weight: c.weight }
    }
}

/// The result of one solve. Attributes are built when read: keep one in a variable if you read
/// it many times.
#[pyclass(module = "brio", frozen)]
pub struct State(pub CoreState);

#[pymethods]
impl State {
    /// Seconds, as given to `solve`.
    #[getter]
    fn time(&self) -> f64 {
        self.0.time
    }

    /// Actuated joint values (float64 numpy array) in `Solver.joint_names()` order.
    #[getter]
    fn joint_values<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.0.joint_values)
    }

    /// Every movable joint's value by name, mimic joints included.
    #[getter]
    fn joints<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for j in &self.0.joints {
            d.set_item(&j.name, j.value)?;
        }
        Ok(d)
    }

    /// The root (base) pose.
    #[getter]
    fn origin(&self) -> Transform {
        Transform(self.0.origin)
    }

    /// Every link's `LinkFrame` by link name, in the robot's link order.
    #[getter]
    fn frames<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for f in &self.0.frames {
            d.set_item(&f.link, LinkFrame::from(f))?;
        }
        Ok(d)
    }

    /// Pairs within `options.collision.reportDistance`, on solves with `proximity=True` only.
    #[getter]
    fn proximity(&self) -> Vec<Proximity> {
        self.0.proximity.iter().map(Proximity::from).collect()
    }

    /// The mass-weighted centre of the links, world frame.
    #[getter]
    fn center_of_mass(&self) -> (f64, f64, f64) {
        tuple3(self.0.center_of_mass)
    }

    /// Every objective's `ObjectiveCost` by objective name, in the solver's objective order.
    #[getter]
    fn costs<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for c in &self.0.costs {
            d.set_item(&c.name, ObjectiveCost::from(c))?;
        }
        Ok(d)
    }

    /// Σ weight × cost.
    #[getter]
    fn total_cost(&self) -> f64 {
        self.0.total_cost
    }

    /// Quasi-Newton iterations this solve took.
    #[getter]
    fn iterations(&self) -> usize {
        self.0.iterations
    }

    /// Whether the solve met its tolerance (rather than its iteration cap).
    #[getter]
    fn converged(&self) -> bool {
        self.0.converged
    }

    /// The State exactly as the JS `solve` returns it: camelCase keys, lists (`jointValues`,
    /// `joints: [{name, value}]`, `frames: [{link, world, local}]`, …), floats unchanged.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_python(py, &self.0)
    }

    fn __repr__(&self) -> String {
        let s = &self.0;
        format!("State(time={}, iterations={}, converged={}, total_cost={})", s.time, s.iterations, if s.converged { "True" } else { "False" }, s.total_cost)
    }
}
