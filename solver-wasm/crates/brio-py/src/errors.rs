//! One Python exception class per error kind, all under `brio.BrioError` (itself a `ValueError`:
//! every kind is a problem with the caller's input). The messages are the JS errors' messages.

use brio_bindings::BindingError;
use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

create_exception!(brio, BrioError, PyValueError, "Base class of every error the solver raises; `kind` names the error kind as the JS errors' `name` does.");
create_exception!(brio, InvalidUrdf, BrioError, "The URDF text could not be parsed, or describes a robot that cannot be modelled.");
create_exception!(brio, UnsupportedJoint, BrioError, "The robot uses a joint type the solver does not support (planar, floating).");
create_exception!(brio, EmptyRobot, BrioError, "The robot has no links.");
create_exception!(brio, UnknownLink, BrioError, "A link name the robot does not have (the message lists the closest ones).");
create_exception!(brio, UnknownJoint, BrioError, "A joint name the robot does not have, or a fixed joint where a movable one is needed.");
create_exception!(brio, UnknownObjective, BrioError, "A goal or weight names an objective the solver was not built with.");
create_exception!(brio, DuplicateObjective, BrioError, "Two objectives share a name.");
create_exception!(brio, WrongGoalType, BrioError, "A goal of the wrong type for its objective.");
create_exception!(brio, InvalidNumber, BrioError, "A number that is not finite, or out of its range.");
create_exception!(brio, InvalidInput, BrioError, "Any other malformed input (wrong field, type or shape).");
create_exception!(brio, TooLarge, BrioError, "An input beyond one of the solver's limits (`brio.limits()`).");

/// Every kind (`SolverError::kind`, the JS error names) with its class's name.
const KINDS: [(&str, &str); 11] = [
    ("invalidUrdf", "InvalidUrdf"),
    ("unsupportedJoint", "UnsupportedJoint"),
    ("emptyRobot", "EmptyRobot"),
    ("unknownLink", "UnknownLink"),
    ("unknownJoint", "UnknownJoint"),
    ("unknownObjective", "UnknownObjective"),
    ("duplicateObjective", "DuplicateObjective"),
    ("wrongGoalType", "WrongGoalType"),
    ("invalidNumber", "InvalidNumber"),
    ("invalidInput", "InvalidInput"),
    ("tooLarge", "TooLarge"),
];

/// The exception of a binding error: the class of its kind, its message.
pub(crate) fn to_py(e: BindingError) -> PyErr {
    let message = e.message;
    match e.kind {
        "invalidUrdf" => InvalidUrdf::new_err(message),
        "unsupportedJoint" => UnsupportedJoint::new_err(message),
        "emptyRobot" => EmptyRobot::new_err(message),
        "unknownLink" => UnknownLink::new_err(message),
        "unknownJoint" => UnknownJoint::new_err(message),
        "unknownObjective" => UnknownObjective::new_err(message),
        "duplicateObjective" => DuplicateObjective::new_err(message),
        "wrongGoalType" => WrongGoalType::new_err(message),
        "invalidNumber" => InvalidNumber::new_err(message),
        "tooLarge" => TooLarge::new_err(message),
        // `invalidInput`, and any kind a newer brio-core adds before this list knows it.
        _ => InvalidInput::new_err(message),
    }
}

pub(crate) fn solver_error(e: brio_core::SolverError) -> PyErr {
    to_py(e.into())
}

/// Adds the classes to the module, each with its `kind` as a class attribute.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("BrioError", py.get_type::<BrioError>())?;
    for (kind, class) in KINDS {
        let err = to_py(BindingError { kind, message: String::new() });
        let ty = err.get_type(py);
        debug_assert_eq!(ty.name()?.to_string(), class);
        ty.setattr("kind", kind)?;
        m.add(class, ty)?;
    }
    Ok(())
}
