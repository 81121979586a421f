//! `progress=` of `plan`: a line on stderr or the user's callback, shown a `Progress`
//! after every cycle.

use crate::run::{callback_flow, goes_on};
use imoabc::planner;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use std::collections::BTreeMap;
use std::ops::ControlFlow;

/// The progress of a plan, shown to a `progress` callback after every cycle.
#[pyclass(module = "pyimoabc._pyimoabc", name = "Progress", frozen)]
pub struct Progress {
    /// Cycles done (0 = after initialisation).
    #[pyo3(get)]
    cycle: usize,
    /// Cycles requested.
    #[pyo3(get)]
    cycles: usize,
    /// Evaluations spent so far.
    #[pyo3(get)]
    evaluations: u64,
    /// Per objective, by name, the best value among the archive's feasible members in
    /// the objective's own direction (empty while nothing feasible is known).
    #[pyo3(get)]
    best: BTreeMap<String, f64>,
}

#[pymethods]
impl Progress {
    fn __repr__(&self) -> String {
        format!(
            "Progress(cycle={}/{}, evaluations={}, best={:?})",
            self.cycle, self.cycles, self.evaluations, self.best
        )
    }
}

/// What `progress=` asks for.
pub(super) enum Report {
    None,
    Bar,
    Callback(Py<PyAny>),
}

/// `progress=`: None or False for nothing, True for the stderr line, a callable for a
/// callback.
pub(super) fn report_of(progress: &Bound<'_, PyAny>) -> PyResult<Report> {
    if progress.is_none() {
        return Ok(Report::None);
    }
    if progress.is_callable() {
        return Ok(Report::Callback(progress.clone().unbind()));
    }
    match progress.extract::<bool>() {
        Ok(true) => Ok(Report::Bar),
        Ok(false) => Ok(Report::None),
        Err(_) => Err(PyValueError::new_err(format!(
            "progress must be a bool or a callable taking a Progress, got {progress}"
        ))),
    }
}

/// Shows one cycle: a stderr bar line or the user's callback. Returns Break when the
/// callback returned False or raised (the exception is kept in `failure`).
pub(super) fn show(
    py: Python<'_>,
    report: &Report,
    p: &planner::Progress,
    failure: &mut Option<PyErr>,
) -> ControlFlow<()> {
    let outcome: PyResult<bool> = (|| match report {
        Report::None => Ok(true),
        Report::Bar => {
            let best: Vec<String> = p
                .history
                .best
                .iter()
                .map(|(name, v)| format!("{name} {v:.3}"))
                .collect();
            let best = if best.is_empty() {
                "-".to_string()
            } else {
                best.join(", ")
            };
            let end = if p.cycle >= p.cycles { "\n" } else { "" };
            let line = format!("\rimoabc: cycle {}/{}  best {best}{end}", p.cycle, p.cycles);
            let stderr = py.import("sys")?.getattr("stderr")?;
            stderr.call_method1("write", (line,))?;
            stderr.call_method0("flush")?;
            Ok(true)
        }
        Report::Callback(f) => {
            let arg = Progress {
                cycle: p.cycle,
                cycles: p.cycles,
                evaluations: p.history.evaluations,
                best: p.history.best.clone(),
            };
            goes_on(&f.bind(py).call1((arg,))?)
        }
    })();
    callback_flow(outcome, failure)
}
