//! `MinimizeResult`: a run's feasible Pareto set, archive, history and, for a pymoo
//! problem, its constraint values, as numpy arrays.

use super::watch::Record;
use crate::arrays::{self, fs, xs};
use crate::run::stop_reason;
use imoabc_core::{OptimizationResult, Solution};
use numpy::ndarray::Array1;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The outcome of `minimize`, after pymoo's convention: `X`, `F`, `CV` hold the feasible
/// non-dominated solutions found, best compromise (highest fuzzy membership) first.
#[pyclass(module = "pyimoabc._pyimoabc", name = "MinimizeResult", frozen)]
pub struct MinimizeResult {
    pub(super) inner: OptimizationResult,
    pub(super) dimension: usize,
    pub(super) n_objectives: usize,
    pub(super) history: Vec<Record>,
    pub(super) reference_point: Option<Vec<f64>>,
    /// The pymoo problem that was solved, with its constraint values at `X`.
    pub(super) pymoo: Option<Pymoo>,
    pub(super) exec_time: f64,
}

/// What a run on a pymoo `Problem` keeps of it.
pub(super) struct Pymoo {
    pub(super) problem: Py<PyAny>,
    pub(super) g: Py<PyAny>,
    pub(super) h: Py<PyAny>,
}

/// The violations of `set`, an (n,) array.
fn cvs(set: &[Solution]) -> Array1<f64> {
    set.iter().map(|s| s.violation).collect()
}

#[pymethods]
impl MinimizeResult {
    /// Decision vectors of the solutions, an (n, D) float64 array.
    #[getter(X)]
    fn x<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        xs(&self.inner.solutions, self.dimension).into_pyarray(py)
    }

    /// Objective values of the solutions, an (n, M) float64 array.
    #[getter(F)]
    fn f<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        fs(&self.inner.solutions, self.n_objectives).into_pyarray(py)
    }

    /// Constraint violations of the solutions, an (n,) float64 array (all 0: only
    /// feasible solutions are reported). `to_pymoo()` gives pymoo's (n, 1) shape.
    #[getter(CV)]
    fn cv<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        cvs(&self.inner.solutions).into_pyarray(py)
    }

    /// For a pymoo `Problem`: its inequality constraint values at `X`, an
    /// (n, n_ieq_constr) array (all <= 0); None for other objectives.
    #[getter(G)]
    fn g(&self, py: Python<'_>) -> Option<Py<PyAny>> {
        self.pymoo.as_ref().map(|p| p.g.clone_ref(py))
    }

    /// For a pymoo `Problem`: its equality constraint values at `X`, an (n, n_eq_constr)
    /// array; None for other objectives.
    #[getter(H)]
    fn h(&self, py: Python<'_>) -> Option<Py<PyAny>> {
        self.pymoo.as_ref().map(|p| p.h.clone_ref(py))
    }

    /// The pymoo `Problem` that was solved, or None.
    #[getter]
    fn problem(&self, py: Python<'_>) -> Option<Py<PyAny>> {
        self.pymoo.as_ref().map(|p| p.problem.clone_ref(py))
    }

    /// Fuzzy membership of each solution (eq. 11-12), an (n,) array summing to 1.
    #[getter]
    fn membership<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        Array1::from(self.inner.memberships.clone()).into_pyarray(py)
    }

    /// The algorithm's whole final set (archive), feasible or not: decision vectors (k, D).
    #[getter(archive_X)]
    fn archive_x<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        xs(&self.inner.final_front, self.dimension).into_pyarray(py)
    }

    /// Objective values of the final set, (k, M).
    #[getter(archive_F)]
    fn archive_f<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        fs(&self.inner.final_front, self.n_objectives).into_pyarray(py)
    }

    /// Constraint violations of the final set, (k,).
    #[getter(archive_CV)]
    fn archive_cv<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        cvs(&self.inner.final_front).into_pyarray(py)
    }

    /// Objective evaluations spent.
    #[getter]
    fn evaluations(&self) -> u64 {
        self.inner.evaluations
    }

    /// Cycles completed.
    #[getter]
    fn cycles(&self) -> usize {
        self.inner.cycles
    }

    /// Why the run stopped: "cycles", "evaluations" or "observer" (the callback returned
    /// False).
    #[getter]
    fn stop_reason(&self) -> String {
        stop_reason(self.inner.stop_reason)
    }

    /// Whether at least one feasible solution was found.
    #[getter]
    fn success(&self) -> bool {
        !self.inner.solutions.is_empty()
    }

    /// The reference point of the history's hypervolume as an (M,) array, or None.
    #[getter]
    fn reference_point<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.reference_point
            .as_ref()
            .map(|r| Array1::from(r.clone()).into_pyarray(py))
    }

    /// Wall-clock seconds of the run.
    #[getter]
    fn exec_time(&self) -> f64 {
        self.exec_time
    }

    /// One entry per cycle (0 = after initialisation, so `cycles + 1` entries) as a dict of
    /// 1-D arrays: "cycle", "evaluations" (evaluations spent so far), "front_size" (the
    /// size of the feasible non-dominated front, what `F` would hold had the run stopped
    /// there), all int64, and, when the run has a reference point, "hypervolume"
    /// (float64) of that front.
    #[getter]
    fn history<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let h = &self.history;
        let hypervolume: Vec<(&str, Vec<f64>)> = match self.reference_point {
            Some(_) => vec![(
                "hypervolume",
                h.iter()
                    .map(|r| r.hypervolume.unwrap_or(f64::NAN))
                    .collect(),
            )],
            None => Vec::new(),
        };
        arrays::columns(
            py,
            &[
                ("cycle", h.iter().map(|r| r.cycle as i64).collect()),
                (
                    "evaluations",
                    h.iter().map(|r| r.evaluations as i64).collect(),
                ),
                (
                    "front_size",
                    h.iter().map(|r| r.front_size as i64).collect(),
                ),
            ],
            &hypervolume,
        )
    }

    /// The result as a `pymoo.core.result.Result` (needs pymoo): `X`, `F`, `G`, `H`, `CV`
    /// in pymoo's shapes (`CV` is (n, 1); one single-objective solution gives 1-D rows),
    /// `opt` as a pymoo `Population`, `problem`, `exec_time`, `success`.
    fn to_pymoo<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        slf.py()
            .import("pyimoabc._pymoo")?
            .call_method1("to_pymoo", (slf,))
    }

    fn __len__(&self) -> usize {
        self.inner.solutions.len()
    }

    fn __repr__(&self) -> String {
        format!(
            "MinimizeResult({} solutions, {} evaluations, {} cycles)",
            self.inner.solutions.len(),
            self.inner.evaluations,
            self.inner.cycles
        )
    }
}
