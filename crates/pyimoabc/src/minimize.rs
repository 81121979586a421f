//! `pyimoabc.minimize`: a bee colony on the user's own Python objective, or on a Rust
//! `TestProblem`.
//!
//! A Python objective is called with the GIL attached, on the calling thread only: the
//! problem overrides `evaluate_batch` so that a whole colony phase is evaluated there (one
//! call of a vectorised objective per phase) and the run is not parallel, so no rayon
//! worker ever touches Python. An exception raised by the objective is kept as the
//! `ProblemError` that stops the run and re-raised unchanged. A Rust problem runs on a
//! worker thread without the GIL, in parallel.

use crate::arrays::{self, count};
use crate::errors::{core_error, no_panic};
use crate::plan::stop_reason;
use crate::problems::PyTestProblem;
use crate::run::{cancelled, interruptible};
use imoabc::algorithm::{AlgorithmKind, AlgorithmSettings};
use imoabc_core::{
    CycleReport, OptimizationResult, Problem, ProblemError, RunOptions, Solution, Termination,
};
use numpy::ndarray::{Array1, Array2};
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use std::ops::ControlFlow;

/// The cycles of a run when neither `cycles` nor `evaluations` is given: the paper's
/// maxCycle, the default of `imoabc uf`.
pub const DEFAULT_CYCLES: usize = 5000;

/// A Python objective as a [`Problem`].
struct PyProblem {
    fun: Py<PyAny>,
    bounds: Vec<(f64, f64)>,
    m: usize,
    vectorized: bool,
}

fn value_error(msg: String) -> PyErr {
    PyValueError::new_err(msg)
}

/// A `(objectives, violation)` pair when `r` is a 2-tuple whose first element is an
/// array (ndim >= 1) or, with one objective, a number.
fn split_pair<'py>(
    r: &Bound<'py, PyAny>,
    m: usize,
    vectorized: bool,
) -> PyResult<(Bound<'py, PyAny>, Option<Bound<'py, PyAny>>)> {
    if let Ok(t) = r.cast::<PyTuple>() {
        if t.len() == 2 {
            let first = t.get_item(0)?;
            let np = r.py().import("numpy")?;
            let ndim: usize = np.call_method1("ndim", (&first,))?.extract()?;
            let is_pair = if vectorized {
                ndim == 2 || (m == 1 && ndim == 1)
            } else {
                ndim >= 1 || m == 1
            };
            if is_pair {
                return Ok((first, Some(t.get_item(1)?)));
            }
        }
    }
    Ok((r.clone(), None))
}

fn check_objectives(f: &[f64], x: &[f64]) -> PyResult<()> {
    if f.iter().any(|v| v.is_nan()) {
        return Err(value_error(format!(
            "the objective returned NaN at x = {x:?}"
        )));
    }
    Ok(())
}

fn check_violation(v: f64, x: &[f64]) -> PyResult<f64> {
    if v.is_nan() || v < 0.0 {
        return Err(value_error(format!(
            "the constraint violation must be >= 0 (0 = feasible), got {v} at x = {x:?}"
        )));
    }
    Ok(v)
}

impl PyProblem {
    fn one(&self, py: Python<'_>, s: &mut Solution) -> PyResult<()> {
        let x = PyArray1::from_slice(py, &s.x);
        let r = self.fun.bind(py).call1((x,))?;
        let (f, cv) = split_pair(&r, self.m, false)?;
        let f = arrays::f64_vector(&f, "the objective's return value", true)?;
        if f.len() != self.m {
            return Err(value_error(format!(
                "the objective returned {} values, expected n_objectives = {}",
                f.len(),
                self.m
            )));
        }
        check_objectives(f.as_slice().unwrap_or(&[]), &s.x)?;
        s.objectives
            .copy_from_slice(f.as_slice().expect("contiguous"));
        s.violation = match cv {
            Some(v) => check_violation(
                v.extract::<f64>()
                    .map_err(|_| value_error(format!("the violation must be a number, got {v}")))?,
                &s.x,
            )?,
            None => 0.0,
        };
        Ok(())
    }

    fn batch(&self, py: Python<'_>, batch: &mut [Solution]) -> PyResult<()> {
        if !self.vectorized {
            return batch.iter_mut().try_for_each(|s| self.one(py, s));
        }
        let n = batch.len();
        let d = self.bounds.len();
        let xs = arrays::matrix(batch.iter().map(|s| s.x.as_slice()), d);
        let r = self.fun.bind(py).call1((xs.into_pyarray(py),))?;
        let (f, cv) = split_pair(&r, self.m, true)?;
        let f = arrays::f64_array(&f, "the objective's return value")?;
        let ok = match f.ndim() {
            2 => f.shape() == [n, self.m],
            1 => self.m == 1 && f.len() == n,
            _ => false,
        };
        if !ok {
            return Err(value_error(format!(
                "a vectorized objective called with X of shape ({n}, {d}) must return shape ({n}, {}), got {:?}",
                self.m,
                f.shape()
            )));
        }
        let cv = match cv {
            Some(c) => {
                let c = arrays::f64_vector(&c, "the violations", self.m == 1 && n == 1)?;
                if c.len() != n {
                    return Err(value_error(format!(
                        "the violations must have shape ({n},), got ({},)",
                        c.len()
                    )));
                }
                Some(c)
            }
            None => None,
        };
        let flat: Vec<f64> = f.iter().copied().collect();
        for (i, s) in batch.iter_mut().enumerate() {
            let row = &flat[i * self.m..(i + 1) * self.m];
            check_objectives(row, &s.x)?;
            s.objectives.copy_from_slice(row);
            s.violation = match &cv {
                Some(c) => check_violation(c[i], &s.x)?,
                None => 0.0,
            };
        }
        Ok(())
    }
}

impl Problem for PyProblem {
    fn dimension(&self) -> usize {
        self.bounds.len()
    }

    fn n_objectives(&self) -> usize {
        self.m
    }

    fn bounds(&self) -> Vec<(f64, f64)> {
        self.bounds.clone()
    }

    /// One evaluation (the driver uses `evaluate_batch`); a failure reads as an
    /// infeasible point with NaN objectives.
    fn evaluate(&self, x: &[f64], objectives: &mut [f64]) -> f64 {
        let mut s = Solution::unevaluated(x.to_vec(), self.m);
        match Python::attach(|py| self.batch(py, std::slice::from_mut(&mut s))) {
            Ok(()) => {
                objectives.copy_from_slice(&s.objectives);
                s.violation
            }
            Err(_) => {
                objectives.fill(f64::NAN);
                f64::INFINITY
            }
        }
    }

    /// The whole batch on the calling thread with the GIL attached, whatever `parallel`.
    fn evaluate_batch(&self, batch: &mut [Solution], _parallel: bool) -> Result<(), ProblemError> {
        Python::attach(|py| self.batch(py, batch)).map_err(|e| Box::new(e) as ProblemError)
    }
}

/// The outcome of `minimize`, after pymoo's convention: `X`, `F`, `CV` hold the feasible
/// non-dominated solutions found, best compromise (highest fuzzy membership) first.
#[pyclass(module = "pyimoabc._pyimoabc", name = "MinimizeResult", frozen)]
pub struct MinimizeResult {
    inner: OptimizationResult,
    dimension: usize,
    n_objectives: usize,
}

fn xs(set: &[Solution], d: usize) -> Array2<f64> {
    arrays::matrix(set.iter().map(|s| s.x.as_slice()), d)
}

fn fs(set: &[Solution], m: usize) -> Array2<f64> {
    arrays::matrix(set.iter().map(|s| s.objectives.as_slice()), m)
}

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
    /// feasible solutions are reported).
    #[getter(CV)]
    fn cv<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        cvs(&self.inner.solutions).into_pyarray(py)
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

    /// Why the run stopped: "cycles" or "evaluations".
    #[getter]
    fn stop_reason(&self) -> String {
        stop_reason(self.inner.stop_reason)
    }

    /// Whether at least one feasible solution was found.
    #[getter]
    fn success(&self) -> bool {
        !self.inner.solutions.is_empty()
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

fn bounds_of(obj: &Bound<'_, PyAny>) -> PyResult<Vec<(f64, f64)>> {
    let b = arrays::f64_matrix(obj, "bounds", Some(2))?;
    if b.nrows() == 0 {
        return Err(value_error(
            "bounds must have at least one row [low, high]".into(),
        ));
    }
    let mut out = Vec::with_capacity(b.nrows());
    for (j, r) in b.rows().into_iter().enumerate() {
        let (lo, hi) = (r[0], r[1]);
        if !lo.is_finite() || !hi.is_finite() {
            return Err(value_error(format!(
                "bounds row {j} is not finite: [{lo}, {hi}]"
            )));
        }
        if lo > hi {
            return Err(value_error(format!(
                "bounds row {j} is inverted: low {lo} > high {hi}"
            )));
        }
        out.push((lo, hi));
    }
    Ok(out)
}

/// Minimises `fun` over the box `bounds` with a bee colony and returns the feasible Pareto
/// set (pymoo-style `X`, `F`, `CV`), best compromise first.
///
/// `fun` is a Python callable: `fun(x)` with x a (D,) float64 array returns the
/// `n_objectives` objective values (a number when there is one), or with `vectorized=True`
/// `fun(X)` with X an (N, D) array returns an (N, M) array, called once per colony phase.
/// For constraints, return a pair `(objectives, violation)` instead (violation >= 0, 0 =
/// feasible; with `vectorized=True` an (N,) array). `fun` is always called on the calling
/// thread with the GIL held; an exception it raises stops the run and propagates unchanged.
///
/// `fun` may instead be a `TestProblem` (`pyimoabc.problems.zdt(1)`, ...): `bounds` and
/// `n_objectives` may then be omitted, and the run is entirely in Rust, in parallel on
/// `threads` threads (None = all cores), with the GIL released.
///
/// `bounds` is a (D, 2) array of [low, high] rows. The run stops after `cycles` cycles or
/// before exceeding `evaluations` evaluations, whichever comes first; with neither, after
/// 5000 cycles (the paper's maxCycle, `imoabc uf`'s default); `evaluations` alone
/// replaces the cycle limit. `seed=None` means seed 0 (not random); the same seed gives
/// the same result. `algorithm` is "imoabc", "moabc" or "abc" (single-objective). Ctrl-C
/// stops the run and raises KeyboardInterrupt.
///
/// Raises ValueError for bad bounds, shapes or settings.
#[pyfunction]
#[pyo3(signature = (
    fun, bounds = None, n_objectives = None, algorithm = "imoabc", colony = 100, cycles = None,
    evaluations = None, seed = None, vectorized = false, threads = None, archive_capacity = 100
))]
#[allow(clippy::too_many_arguments)]
pub fn minimize(
    py: Python<'_>,
    fun: &Bound<'_, PyAny>,
    bounds: Option<&Bound<'_, PyAny>>,
    n_objectives: Option<i64>,
    algorithm: &str,
    colony: i64,
    cycles: Option<i64>,
    evaluations: Option<i64>,
    seed: Option<&Bound<'_, PyAny>>,
    vectorized: bool,
    threads: Option<i64>,
    archive_capacity: i64,
) -> PyResult<MinimizeResult> {
    let kind: AlgorithmKind = algorithm.parse().map_err(PyValueError::new_err)?;
    let settings = AlgorithmSettings {
        colony: count("colony", colony)?,
        archive_capacity: count("archive_capacity", archive_capacity)?,
        ..AlgorithmSettings::new(kind)
    };
    let cycles = cycles.map(|c| count("cycles", c)).transpose()?;
    let evaluations = evaluations
        .map(|e| count("evaluations", e).map(|e| e as u64))
        .transpose()?;
    let termination = match (cycles, evaluations) {
        (None, None) => Termination::cycles(DEFAULT_CYCLES),
        (c, e) => Termination {
            max_cycles: c,
            max_evaluations: e,
        },
    };
    let seed = arrays::seed(seed)?;
    let threads = threads.map(|t| count("threads", t)).transpose()?;
    if threads == Some(0) {
        return Err(value_error("threads must be at least 1".into()));
    }
    let m = n_objectives.map(|m| count("n_objectives", m)).transpose()?;

    if let Ok(tp) = fun.cast::<PyTestProblem>() {
        let problem = tp.get().inner.clone();
        if let Some(b) = bounds.filter(|b| !b.is_none()) {
            let b = bounds_of(b)?;
            if b != problem.bounds() {
                return Err(value_error(format!(
                    "bounds differ from the bounds of {}; omit them for a TestProblem",
                    problem.name()
                )));
            }
        }
        if m.is_some_and(|m| m != problem.n_objectives()) {
            return Err(value_error(format!(
                "{} has {} objectives, n_objectives = {} given",
                problem.name(),
                problem.n_objectives(),
                m.unwrap_or(0)
            )));
        }
        let (d, m) = (problem.dimension(), problem.n_objectives());
        let options = RunOptions::new(seed, termination);
        let result = interruptible(py, |cancel| {
            no_panic(|| {
                let mut watch = |_: &CycleReport<'_>| {
                    if cancelled(cancel) {
                        ControlFlow::Break(())
                    } else {
                        ControlFlow::Continue(())
                    }
                };
                let mut run = || {
                    settings
                        .run(&*problem, &options, Some(&mut watch))
                        .map_err(core_error)
                };
                match threads {
                    None => run(),
                    Some(n) => rayon::ThreadPoolBuilder::new()
                        .num_threads(n)
                        .build()
                        .map_err(|e| value_error(format!("cannot start {n} threads: {e}")))?
                        .install(run),
                }
            })
        })??;
        return Ok(MinimizeResult {
            inner: result,
            dimension: d,
            n_objectives: m,
        });
    }

    if !fun.is_callable() {
        return Err(value_error(format!(
            "fun must be a callable or a TestProblem, got {fun}"
        )));
    }
    let bounds = match bounds.filter(|b| !b.is_none()) {
        Some(b) => bounds_of(b)?,
        None => {
            return Err(value_error(
                "bounds are required for a Python objective".into(),
            ))
        }
    };
    let m =
        m.ok_or_else(|| value_error("n_objectives is required for a Python objective".into()))?;
    if m == 0 {
        return Err(value_error("n_objectives must be at least 1".into()));
    }
    let d = bounds.len();
    let problem = PyProblem {
        fun: fun.clone().unbind(),
        bounds,
        m,
        vectorized,
    };
    // Not parallel: batches are evaluated on this thread, which re-attaches the GIL.
    let options = RunOptions {
        parallel: false,
        ..RunOptions::new(seed, termination)
    };
    let mut interrupt: Option<PyErr> = None;
    let result = py.detach(|| {
        no_panic(|| {
            let mut watch = |_: &CycleReport<'_>| {
                Python::attach(|py| match py.check_signals() {
                    Ok(()) => ControlFlow::Continue(()),
                    Err(e) => {
                        interrupt = Some(e);
                        ControlFlow::Break(())
                    }
                })
            };
            settings
                .run(&problem, &options, Some(&mut watch))
                .map_err(core_error)
        })
    });
    if let Some(e) = interrupt {
        return Err(e);
    }
    Ok(MinimizeResult {
        inner: result?,
        dimension: d,
        n_objectives: m,
    })
}
