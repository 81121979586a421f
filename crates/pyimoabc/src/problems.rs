//! `pyimoabc.problems`: the Rust test problems (CEC 2009 UF1-UF10, ZDT, Sphere, Rastrigin,
//! Rosenbrock) with vectorised evaluation and their analytic Pareto fronts.

use crate::arrays::{self, count};
use crate::errors::core_error;
use imoabc_core::problems::{
    by_name, Rastrigin, Rosenbrock, Sphere, TestProblem, Uf, Zdt, DEFAULT_FRONT_POINTS,
};
use imoabc_core::{Problem, Solution};
use numpy::{IntoPyArray, PyArray2, PyArrayDyn};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use std::sync::Arc;

/// The shared Rust problem behind a Python `TestProblem`.
pub type Shared = Arc<dyn TestProblem + Send + Sync>;

/// A benchmark problem implemented in Rust, with box bounds, all objectives minimised and
/// a known Pareto front. Pass it to `minimize` as `fun` to optimise it entirely in Rust
/// (in parallel, without the GIL).
#[pyclass(module = "pyimoabc._pyimoabc", name = "TestProblem", frozen)]
pub struct PyTestProblem {
    pub(crate) inner: Shared,
}

#[pymethods]
impl PyTestProblem {
    /// Tells pytest that this class is not a test class (its name starts with "Test").
    #[classattr]
    fn __test__() -> bool {
        false
    }

    /// The short name ("uf1", "zdt1", "sphere", ...).
    #[getter]
    fn name(&self) -> String {
        self.inner.name()
    }

    /// Number of decision variables D.
    #[getter]
    fn dimension(&self) -> usize {
        self.inner.dimension()
    }

    /// Number of objectives M.
    #[getter]
    fn n_objectives(&self) -> usize {
        self.inner.n_objectives()
    }

    /// The box bounds as a (D, 2) float64 array of [low, high] rows.
    #[getter]
    fn bounds<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        arrays::matrix(self.inner.bounds().iter().map(|&(l, h)| [l, h]), 2).into_pyarray(py)
    }

    /// Evaluates decision vectors: X of shape (N, D) gives objectives of shape (N, M); a
    /// single x of shape (D,) gives shape (M,). Runs in parallel without the GIL.
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let a = arrays::f64_array(x, "X")?;
        let d = self.inner.dimension();
        let m = self.inner.n_objectives();
        let (lead, flat) = arrays::rows_of(&a, d, "X", &format!("(N, {d}) or ({d},)"))?;
        if lead.len() > 1 {
            return Err(PyValueError::new_err(format!(
                "X must have shape (N, {d}) or ({d},), got shape {:?}",
                a.shape()
            )));
        }
        let problem = &*self.inner;
        let values = py
            .detach(|| {
                let mut batch: Vec<Solution> = flat
                    .chunks_exact(d)
                    .map(|r| Solution::unevaluated(r.to_vec(), m))
                    .collect();
                problem.evaluate_batch(&mut batch, true).map(|_| batch)
            })
            .map_err(|e| core_error(imoabc_core::Error::Evaluation(e)))?;
        let mut shape = lead;
        shape.push(m);
        let flat: Vec<f64> = values.into_iter().flat_map(|s| s.objectives).collect();
        Ok(arrays::shaped(&shape, flat).into_pyarray(py))
    }

    /// About `n` objective vectors sampled evenly on the analytic Pareto front, as a
    /// (k, M) float64 array (the reference set of `igd`).
    #[pyo3(signature = (n = DEFAULT_FRONT_POINTS as i64))]
    fn pareto_front<'py>(&self, py: Python<'py>, n: i64) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let n = count("n", n)?;
        let front = py.detach(|| self.inner.pareto_front(n));
        Ok(arrays::matrix(front, self.inner.n_objectives()).into_pyarray(py))
    }

    fn __repr__(&self) -> String {
        format!(
            "TestProblem({:?}, dimension={}, n_objectives={})",
            self.inner.name(),
            self.inner.dimension(),
            self.inner.n_objectives()
        )
    }
}

fn wrap(
    p: Result<impl TestProblem + Send + Sync + 'static, imoabc_core::Error>,
) -> PyResult<PyTestProblem> {
    let p = p.map_err(core_error)?;
    Ok(PyTestProblem { inner: Arc::new(p) })
}

/// The CEC 2009 problem UF`k` (k in 1..10) with `dim` variables (UF1-UF7 are
/// bi-objective, UF8-UF10 tri-objective).
#[pyfunction]
#[pyo3(signature = (k, dim = 30))]
pub fn uf(k: i64, dim: i64) -> PyResult<PyTestProblem> {
    wrap(Uf::new(count("k", k)?, count("dim", dim)?))
}

/// The ZDT problem ZDT`k` (k in 1, 2, 3, 4, 6) with `dim` variables (None: the standard
/// 30 for ZDT1-3, 10 for ZDT4 and ZDT6).
#[pyfunction]
#[pyo3(signature = (k, dim = None))]
pub fn zdt(k: i64, dim: Option<i64>) -> PyResult<PyTestProblem> {
    let k = count("k", k)?;
    match dim {
        None => wrap(Zdt::standard(k)),
        Some(d) => wrap(Zdt::new(k, count("dim", d)?)),
    }
}

/// The single-objective Sphere function with `dim` variables.
#[pyfunction]
#[pyo3(signature = (dim = 30))]
pub fn sphere(dim: i64) -> PyResult<PyTestProblem> {
    wrap(Sphere::new(count("dim", dim)?))
}

/// The single-objective Rastrigin function with `dim` variables.
#[pyfunction]
#[pyo3(signature = (dim = 30))]
pub fn rastrigin(dim: i64) -> PyResult<PyTestProblem> {
    wrap(Rastrigin::new(count("dim", dim)?))
}

/// The single-objective Rosenbrock function with `dim` (>= 2) variables.
#[pyfunction]
#[pyo3(signature = (dim = 30))]
pub fn rosenbrock(dim: i64) -> PyResult<PyTestProblem> {
    wrap(Rosenbrock::new(count("dim", dim)?))
}

/// The test problem called `name` with its standard dimension: "uf1".."uf10", "zdt1",
/// "zdt2", "zdt3", "zdt4", "zdt6", "sphere", "rastrigin", "rosenbrock" (case-insensitive).
#[pyfunction]
pub fn problem(name: &str) -> PyResult<PyTestProblem> {
    let standard = by_name(name).map_err(core_error)?;
    let key = standard.name();
    let dim = standard.dimension();
    if let Some(k) = key.strip_prefix("uf") {
        return wrap(Uf::new(k.parse().unwrap_or(0), dim));
    }
    if let Some(k) = key.strip_prefix("zdt") {
        return wrap(Zdt::new(k.parse().unwrap_or(0), dim));
    }
    match key.as_str() {
        "sphere" => wrap(Sphere::new(dim)),
        "rastrigin" => wrap(Rastrigin::new(dim)),
        _ => wrap(Rosenbrock::new(dim)),
    }
}
