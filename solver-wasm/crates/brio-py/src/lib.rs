//! The Python extension `brio._brio` over `brio-core`: conversion and error mapping only, as the
//! wasm facade is for JS. Input is read through `brio_bindings` exactly as the JS input is (same
//! dicts, same paths and messages); errors are raised as one exception class per kind under
//! `brio.BrioError`. The Python package around it (typed classes, stubs) is `python/brio`.

use brio_core::{RobotInfo, RobotModel};
use pyo3::prelude::*;

mod convert;
mod errors;
#[cfg(brio_wrapped_libm)]
mod math;
mod solver;
mod state;
mod walk;

/// Parses URDF text and describes the robot (name, root link, links, joints with limits), as the
/// JS `inspectUrdf`; raises the URDF's error (`InvalidUrdf`, with its line) otherwise.
#[pyfunction]
fn inspect_urdf<'py>(py: Python<'py>, urdf: &str) -> PyResult<Bound<'py, PyAny>> {
    let model = RobotModel::from_urdf_str(urdf).map_err(errors::solver_error)?;
    convert::to_python(py, &RobotInfo::from(&model))
}

/// The solver's input limits (text sizes, counts, magnitudes), as the JS `limits()`.
#[pyfunction]
fn limits(py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
    convert::to_python(py, &brio_core::limits::LIMITS)
}

#[pymodule]
fn _brio(m: &Bound<'_, PyModule>) -> PyResult<()> {
    errors::register(m)?;
    m.add_class::<solver::Solver>()?;
    m.add_class::<state::State>()?;
    m.add_class::<state::Transform>()?;
    m.add_class::<state::LinkFrame>()?;
    m.add_class::<state::Proximity>()?;
    m.add_class::<state::ObjectiveCost>()?;
    m.add_function(wrap_pyfunction!(inspect_urdf, m)?)?;
    m.add_function(wrap_pyfunction!(limits, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
