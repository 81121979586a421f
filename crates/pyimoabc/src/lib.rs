//! Python bindings of imoabc (pyo3 + maturin): the planner, the optimizers, the test
//! problems and the indicators, numpy in and out. The Python package `pyimoabc` wraps
//! this extension module (`pyimoabc._pyimoabc`); its stub is `_pyimoabc.pyi`.
//!
//! The bindings hold no algorithm of their own (ARCHITECTURE.md, "Layout"): each module converts
//! arguments, calls the facade or core with the GIL released, and converts results and
//! errors back.

use pyo3::prelude::*;

mod arrays;
mod costmap;
mod errors;
mod indicators;
mod limits;
mod map;
mod minimize;
mod objective;
mod plan;
mod problems;
mod reference;
mod run;

/// The seed used when `seed=None`: the Rust `Planner`'s default (the `imoabc plan` CLI's
/// default is 1).
pub const DEFAULT_SEED: u64 = 0;

/// The extension module `pyimoabc._pyimoabc`.
#[pymodule]
fn _pyimoabc(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("DEFAULT_SEED", DEFAULT_SEED)?;
    m.add("DEFAULT_WAYPOINTS", imoabc::planner::DEFAULT_WAYPOINTS)?;
    m.add("DEFAULT_CYCLES", minimize::DEFAULT_CYCLES)?;
    // The names `plan(algorithm=...)` and `minimize(algorithm=...)` accept, from the same
    // list as the CLI's `--algorithm` (`AlgorithmKind::EVERY`).
    let names: Vec<&str> = imoabc::algorithm::AlgorithmKind::EVERY
        .iter()
        .map(|k| k.name())
        .collect();
    m.add("ALGORITHMS", pyo3::types::PyTuple::new(m.py(), names)?)?;
    m.add_class::<map::Map>()?;
    m.add_class::<costmap::CostMap>()?;
    m.add_function(wrap_pyfunction!(costmap::grid_front, m)?)?;
    m.add_class::<objective::RouteObjective>()?;
    m.add_class::<plan::Route>()?;
    m.add_class::<plan::PlanResult>()?;
    m.add_class::<plan::Progress>()?;
    m.add_function(wrap_pyfunction!(plan::plan, m)?)?;
    m.add_function(wrap_pyfunction!(reference::reference, m)?)?;
    m.add_class::<minimize::MinimizeResult>()?;
    m.add_class::<minimize::MinimizeProgress>()?;
    m.add_function(wrap_pyfunction!(minimize::minimize, m)?)?;
    m.add_class::<problems::PyTestProblem>()?;
    m.add_function(wrap_pyfunction!(problems::uf, m)?)?;
    m.add_function(wrap_pyfunction!(problems::zdt, m)?)?;
    m.add_function(wrap_pyfunction!(problems::sphere, m)?)?;
    m.add_function(wrap_pyfunction!(problems::rastrigin, m)?)?;
    m.add_function(wrap_pyfunction!(problems::rosenbrock, m)?)?;
    m.add_function(wrap_pyfunction!(problems::problem, m)?)?;
    m.add_function(wrap_pyfunction!(indicators::igd, m)?)?;
    m.add_function(wrap_pyfunction!(indicators::gd, m)?)?;
    m.add_function(wrap_pyfunction!(indicators::hypervolume, m)?)?;
    m.add_function(wrap_pyfunction!(indicators::spacing, m)?)?;
    m.add_function(wrap_pyfunction!(limits::limits, m)?)?;
    m.add_function(wrap_pyfunction!(limits::set_limits, m)?)?;
    Ok(())
}
