//! Python bindings of imoabc (pyo3 + maturin): the planner, the optimizers, the test
//! problems and the indicators, numpy in and out. The Python package `pyimoabc` wraps
//! this extension module (`pyimoabc._pyimoabc`).

use pyo3::prelude::*;

/// The extension module `pyimoabc._pyimoabc`.
#[pymodule]
fn _pyimoabc(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
