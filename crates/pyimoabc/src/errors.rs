//! Rust errors as Python exceptions (ARCHITECTURE.md, "Errors"): FileNotFoundError for missing
//! files, ValueError for bad input, RuntimeError for everything else; a Python
//! exception raised inside a user's objective comes back unchanged.

use imoabc::planner::PlanError;
use imoabc_geometry::MapError;
use pyo3::exceptions::{PyFileNotFoundError, PyOSError, PyRuntimeError, PyValueError};
use pyo3::PyErr;

/// A map that could not be loaded or built.
pub fn map_error(e: MapError) -> PyErr {
    let msg = e.to_string();
    match e {
        MapError::NotFound { .. } | MapError::MissingRosImage { .. } => {
            PyFileNotFoundError::new_err(msg)
        }
        MapError::Io { .. } => PyOSError::new_err(msg),
        _ => PyValueError::new_err(msg),
    }
}

/// An optimizer error: a kept Python exception is re-raised as it was; bad settings or
/// problems are ValueError; anything else RuntimeError.
pub fn core_error(e: imoabc_core::Error) -> PyErr {
    match e {
        imoabc_core::Error::Evaluation(source) => match source.downcast::<PyErr>() {
            Ok(original) => *original,
            Err(other) => PyRuntimeError::new_err(format!("evaluation failed: {other}")),
        },
        imoabc_core::Error::InvalidConfig(_) | imoabc_core::Error::InvalidProblem(_) => {
            PyValueError::new_err(e.to_string())
        }
    }
}

/// A planner error: bad endpoints and settings are ValueError.
pub fn plan_error(e: PlanError) -> PyErr {
    match e {
        PlanError::Optimizer(inner) => core_error(inner),
        other => PyValueError::new_err(other.to_string()),
    }
}

/// A panic caught at the boundary, as a RuntimeError (no panic reaches Python).
pub fn panic_error(payload: Box<dyn std::any::Any + Send>) -> PyErr {
    let what = payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".to_string());
    PyRuntimeError::new_err(format!("internal error in imoabc (please report): {what}"))
}

/// Runs `f`, turning a panic into a RuntimeError.
pub fn no_panic<T>(f: impl FnOnce() -> Result<T, PyErr>) -> Result<T, PyErr> {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(f))
        .unwrap_or_else(|p| Err(panic_error(p)))
}

/// A ValueError with `msg`.
pub fn value_error(msg: String) -> PyErr {
    PyValueError::new_err(msg)
}
