//! `pyimoabc.minimize`: a bee colony on the user's own Python objective, or on a Rust
//! `TestProblem`.
//!
//! A Python objective is called with the GIL attached, on the calling thread only: the
//! problem overrides `evaluate_batch` so that a whole colony phase is evaluated there (one
//! call of a vectorised objective per phase) and the run is not parallel, so no rayon
//! worker ever touches Python. An exception raised by the objective is kept as the
//! `ProblemError` that stops the run and re-raised unchanged. A Rust problem runs on a
//! worker thread without the GIL, in parallel.
//!
//! Every run keeps a history (one record per cycle: evaluations, size of the feasible
//! non-dominated front and, when a reference point is known, its hypervolume) and may
//! show each cycle's front to a Python `callback`, which stops the run by returning
//! `False`. A pymoo `Problem` is accepted as `fun`: the pure-Python adapter
//! `pyimoabc._pymoo` turns it into a vectorised objective with a violation (pymoo's CV).

use crate::arrays::{self, count};
use crate::errors::{core_error, no_panic};
use crate::plan::stop_reason;
use crate::problems::PyTestProblem;
use crate::run::{cancelled, interruptible};
use imoabc::algorithm::{AlgorithmKind, AlgorithmSettings};
use imoabc::core::algorithms::ImoabcReading;
use imoabc_core::driver::ranked_feasible_front;
use imoabc_core::indicators;
use imoabc_core::pareto::dominance::pareto_dominates;
use imoabc_core::{
    CycleReport, OptimizationResult, Problem, ProblemError, RunOptions, Solution, Termination,
};
use numpy::ndarray::{Array1, Array2};
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyTuple};
use std::ops::ControlFlow;
use std::time::Instant;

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

/// The multi-objective test problems' reference point of the hypervolume: 1.1 in every
/// objective (the convention of `imoabc uf`; their true fronts lie in [0, 1]^M).
pub const TEST_PROBLEM_REFERENCE: f64 = 1.1;

/// One cycle of a run, as kept in `MinimizeResult.history`.
#[derive(Clone, Copy, Debug)]
struct Record {
    cycle: usize,
    evaluations: u64,
    front_size: usize,
    hypervolume: Option<f64>,
}

/// The feasible, non-dominated, objective-deduplicated members of `set`, in set order:
/// the same members as [`ranked_feasible_front`] (which also ranks them), without copies.
fn feasible_front(set: &[Solution]) -> Vec<&[f64]> {
    let feasible: Vec<&Solution> = set.iter().filter(|s| s.is_feasible()).collect();
    if feasible.iter().all(|s| s.objectives.len() == 2) {
        return feasible_front_2d(feasible);
    }
    let mut front: Vec<&[f64]> = Vec::with_capacity(feasible.len());
    for (i, s) in feasible.iter().enumerate() {
        let dominated = feasible
            .iter()
            .any(|o| pareto_dominates(&o.objectives, &s.objectives));
        let duplicate = feasible[..i].iter().any(|o| o.objectives == s.objectives);
        if !dominated && !duplicate {
            front.push(&s.objectives);
        }
    }
    front
}

/// [`feasible_front`] of two objectives in `O(n log n)` (the history is kept every cycle):
/// sorted by (f1, f2), a point is non-dominated and new exactly when its f2 is below
/// every f2 before it (`+ 0.0` makes -0 and +0 one key, as `==` and dominance see them).
fn feasible_front_2d(mut feasible: Vec<&Solution>) -> Vec<&[f64]> {
    let k = |s: &Solution| (s.objectives[0] + 0.0, s.objectives[1] + 0.0);
    feasible.sort_by(|a, b| {
        let (a, b) = (k(a), k(b));
        a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1))
    });
    let mut best: Option<f64> = None;
    let mut front = Vec::with_capacity(feasible.len());
    for s in feasible {
        if best.is_none_or(|b| s.objectives[1] < b) {
            best = Some(s.objectives[1]);
            front.push(s.objectives.as_slice());
        }
    }
    front
}

/// The hypervolume of `front` up to `reference` (validated: finite, of the right length).
fn hypervolume_of(front: &[&[f64]], reference: &[f64]) -> f64 {
    indicators::hypervolume(front, reference).unwrap_or(f64::NAN)
}

/// Watches a run: records the history, shows each cycle to the user's callback.
struct Watch<'a> {
    reference: Option<&'a [f64]>,
    callback: Option<&'a Py<PyAny>>,
    dimension: usize,
    n_objectives: usize,
    history: Vec<Record>,
    /// The exception the callback raised (it stopped the run).
    failure: Option<PyErr>,
}

impl<'a> Watch<'a> {
    fn new(
        reference: Option<&'a [f64]>,
        callback: Option<&'a Py<PyAny>>,
        dimension: usize,
        n_objectives: usize,
    ) -> Self {
        Self {
            reference,
            callback,
            dimension,
            n_objectives,
            history: Vec::new(),
            failure: None,
        }
    }

    /// Records one cycle and calls the callback (attaching the GIL); Break when the
    /// callback returned False or raised.
    fn observe(&mut self, report: &CycleReport<'_>) -> ControlFlow<()> {
        let front = feasible_front(report.front);
        let hypervolume = self.reference.map(|r| hypervolume_of(&front, r));
        self.history.push(Record {
            cycle: report.cycle,
            evaluations: report.evaluations,
            front_size: front.len(),
            hypervolume,
        });
        let Some(callback) = self.callback else {
            return ControlFlow::Continue(());
        };
        let (ranked, _) = ranked_feasible_front(report.front);
        let progress = MinimizeProgress {
            cycle: report.cycle,
            evaluations: report.evaluations,
            x: xs(&ranked, self.dimension),
            f: fs(&ranked, self.n_objectives),
            hypervolume,
        };
        let outcome = Python::attach(|py| -> PyResult<bool> {
            let r = callback.bind(py).call1((progress,))?;
            // Returning False (a bool, not None) stops the run.
            Ok(!r.is_instance_of::<PyBool>() || r.extract::<bool>()?)
        });
        match outcome {
            Ok(true) => ControlFlow::Continue(()),
            Ok(false) => ControlFlow::Break(()),
            Err(e) => {
                self.failure = Some(e);
                ControlFlow::Break(())
            }
        }
    }
}

/// What a `minimize` callback is shown after every cycle (and once after initialisation,
/// as cycle 0): the current feasible non-dominated front, best compromise first.
#[pyclass(module = "pyimoabc._pyimoabc", name = "MinimizeProgress", frozen)]
pub struct MinimizeProgress {
    cycle: usize,
    evaluations: u64,
    x: Array2<f64>,
    f: Array2<f64>,
    hypervolume: Option<f64>,
}

#[pymethods]
impl MinimizeProgress {
    /// Cycles done (0 = after initialisation).
    #[getter]
    fn cycle(&self) -> usize {
        self.cycle
    }

    /// Objective evaluations spent so far.
    #[getter]
    fn evaluations(&self) -> u64 {
        self.evaluations
    }

    /// Decision vectors of the current feasible non-dominated front, an (n, D) array.
    #[getter(X)]
    fn x<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.x.clone().into_pyarray(py)
    }

    /// Objective values of the current front, an (n, M) array.
    #[getter(F)]
    fn f<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.f.clone().into_pyarray(py)
    }

    /// The hypervolume of `F` up to the run's reference point, or None without one.
    #[getter]
    fn hypervolume(&self) -> Option<f64> {
        self.hypervolume
    }

    fn __len__(&self) -> usize {
        self.f.nrows()
    }

    fn __repr__(&self) -> String {
        format!(
            "MinimizeProgress(cycle={}, evaluations={}, front={}, hypervolume={:?})",
            self.cycle,
            self.evaluations,
            self.f.nrows(),
            self.hypervolume
        )
    }
}

/// The outcome of `minimize`, after pymoo's convention: `X`, `F`, `CV` hold the feasible
/// non-dominated solutions found, best compromise (highest fuzzy membership) first.
#[pyclass(module = "pyimoabc._pyimoabc", name = "MinimizeResult", frozen)]
pub struct MinimizeResult {
    inner: OptimizationResult,
    dimension: usize,
    n_objectives: usize,
    history: Vec<Record>,
    reference_point: Option<Vec<f64>>,
    /// The pymoo problem that was solved, with its constraint values at `X`.
    pymoo: Option<Pymoo>,
    exec_time: f64,
}

/// What a run on a pymoo `Problem` keeps of it.
struct Pymoo {
    problem: Py<PyAny>,
    g: Py<PyAny>,
    h: Py<PyAny>,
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
        let d = PyDict::new(py);
        let ints = |f: fn(&Record) -> i64| Array1::from_iter(h.iter().map(f)).into_pyarray(py);
        d.set_item("cycle", ints(|r| r.cycle as i64))?;
        d.set_item("evaluations", ints(|r| r.evaluations as i64))?;
        d.set_item("front_size", ints(|r| r.front_size as i64))?;
        if self.reference_point.is_some() {
            d.set_item(
                "hypervolume",
                Array1::from_iter(h.iter().map(|r| r.hypervolume.unwrap_or(f64::NAN)))
                    .into_pyarray(py),
            )?;
        }
        Ok(d)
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

/// The reference point given, checked against `m` objectives.
fn reference_of(obj: &Bound<'_, PyAny>, m: usize) -> PyResult<Vec<f64>> {
    let r = arrays::f64_vector(obj, "reference_point", m == 1)?.to_vec();
    if r.len() != m {
        return Err(value_error(format!(
            "reference_point has {} coordinates, the problem has {m} objectives",
            r.len()
        )));
    }
    if let Some(v) = r.iter().find(|v| !v.is_finite()) {
        return Err(value_error(format!(
            "reference_point must be finite, got {v}"
        )));
    }
    Ok(r)
}

/// Whether `obj` looks like a pymoo `Problem` (duck typing: pymoo is not imported).
fn is_pymoo_problem(obj: &Bound<'_, PyAny>) -> PyResult<bool> {
    for attr in ["n_var", "n_obj", "xl", "xu", "evaluate"] {
        if !obj.hasattr(attr)? {
            return Ok(false);
        }
    }
    Ok(true)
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
/// `fun` may also be a pymoo `Problem` (anything with `n_var`, `n_obj`, `xl`, `xu` and
/// `evaluate`; pymoo itself is not required by pyimoabc): bounds come from `xl`, `xu`,
/// the objectives from `evaluate(X)` (vectorised or elementwise, as the problem says) and
/// the violation is pymoo's CV (the sum of max(0, G) and of max(0, |H| - 1e-4)). The
/// result then also has pymoo's `G` and `H` at `X`, and `to_pymoo()` gives a pymoo
/// `Result`, so `res = pyimoabc.minimize(problem, evaluations=20000, seed=1)` replaces
/// `res = pymoo.optimize.minimize(problem, NSGA2(), ("n_eval", 20000), seed=1)`.
///
/// `bounds` is a (D, 2) array of [low, high] rows. The run stops after `cycles` cycles or
/// before exceeding `evaluations` evaluations, whichever comes first; with neither, after
/// 5000 cycles (the paper's maxCycle, `imoabc uf`'s default); `evaluations` alone
/// replaces the cycle limit. `seed=None` means seed 0 (not random); the same seed gives
/// the same result. `algorithm` is one of `pyimoabc.ALGORITHMS`: "imoabc", "moabc", "abc"
/// (single-objective), "nsga2", "mopso", "mogwo" or "mofa". Ctrl-C stops the run and
/// raises KeyboardInterrupt.
///
/// `reading` picks IMOABC's reading by name: "anytime" (the default: 20 food sources and a
/// modification rate that decays over the budget, good at every budget), "one-coordinate"
/// (the previous default, one coordinate per move, colony 100), "paper" (the paper read
/// literally) or "coupled" (the anytime reading whose eq.-13 moves change many coordinates
/// early and whose sources follow incomparable candidates that enter the archive, the path
/// planner's for three objectives) or "coupled-archive" (coupled, with onlookers at
/// archive members: the planner's for objectives beyond length and safety); see
/// docs/uf-results.md. `colony=None` means the reading's colony for IMOABC
/// and 100 for the other algorithms.
///
/// `callback`, when given, is called after initialisation (cycle 0) and after every cycle
/// with a `MinimizeProgress` (cycle, evaluations, the current feasible non-dominated `X`
/// and `F`, best compromise first, and their hypervolume); returning False (not None)
/// stops the run (`stop_reason == "observer"`, `cycles` = the last cycle shown), and an
/// exception it raises stops the run and propagates unchanged. It runs with the GIL held,
/// from a worker thread for a `TestProblem`. The callback does not change the search:
/// the same seed gives the same result with or without it.
///
/// `result.history` has one record per cycle (evaluations, front size and, with a
/// reference point, hypervolume). `reference_point` (an (M,) array) is that of the
/// hypervolume; None means 1.1 in every objective for a multi-objective `TestProblem`
/// (the convention of `imoabc uf`), for a pymoo problem with a known `pareto_front()`
/// its nadir plus 10 % of the front's range, and no hypervolume otherwise.
///
/// Raises ValueError for bad bounds, shapes or settings.
#[pyfunction]
#[pyo3(signature = (
    fun, bounds = None, n_objectives = None, algorithm = "imoabc", colony = None, cycles = None,
    evaluations = None, seed = None, vectorized = false, threads = None, archive_capacity = 100,
    callback = None, reference_point = None, reading = "anytime"
))]
#[allow(clippy::too_many_arguments)]
pub fn minimize(
    py: Python<'_>,
    fun: &Bound<'_, PyAny>,
    bounds: Option<&Bound<'_, PyAny>>,
    n_objectives: Option<i64>,
    algorithm: &str,
    colony: Option<i64>,
    cycles: Option<i64>,
    evaluations: Option<i64>,
    seed: Option<&Bound<'_, PyAny>>,
    vectorized: bool,
    threads: Option<i64>,
    archive_capacity: i64,
    callback: Option<&Bound<'_, PyAny>>,
    reference_point: Option<&Bound<'_, PyAny>>,
    reading: &str,
) -> PyResult<MinimizeResult> {
    let started = Instant::now();
    let kind: AlgorithmKind = algorithm.parse().map_err(PyValueError::new_err)?;
    let reading: ImoabcReading = reading.parse().map_err(PyValueError::new_err)?;
    // IMOABC's colony defaults to its reading's (20 for "anytime"), the others' to 100.
    let colony = match (colony, kind) {
        (Some(c), _) => count("colony", c)?,
        (None, AlgorithmKind::Imoabc) => reading.config().colony,
        (None, _) => AlgorithmSettings::new(kind).colony,
    };
    let settings = AlgorithmSettings {
        colony,
        archive_capacity: count("archive_capacity", archive_capacity)?,
        imoabc_reading: reading,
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
    let callback: Option<Py<PyAny>> = match callback.filter(|c| !c.is_none()) {
        Some(c) if c.is_callable() => Some(c.clone().unbind()),
        Some(c) => {
            return Err(value_error(format!(
                "callback must be a callable taking a MinimizeProgress, got {c}"
            )))
        }
        None => None,
    };
    let reference_point = reference_point.filter(|r| !r.is_none());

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
        let reference = match reference_point {
            Some(r) => Some(reference_of(r, m)?),
            None if m >= 2 => Some(vec![TEST_PROBLEM_REFERENCE; m]),
            None => None,
        };
        let options = RunOptions::new(seed, termination);
        let mut watch = Watch::new(reference.as_deref(), callback.as_ref(), d, m);
        let result = interruptible(py, |cancel| {
            no_panic(|| {
                let watch = &mut watch;
                let mut observe = |report: &CycleReport<'_>| {
                    if cancelled(cancel) {
                        return ControlFlow::Break(());
                    }
                    watch.observe(report)
                };
                let mut run = || {
                    settings
                        .run(&*problem, &options, Some(&mut observe))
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
        if let Some(e) = watch.failure {
            return Err(e);
        }
        return Ok(MinimizeResult {
            inner: result,
            dimension: d,
            n_objectives: m,
            history: watch.history,
            reference_point: reference,
            pymoo: None,
            exec_time: started.elapsed().as_secs_f64(),
        });
    }

    // A pymoo Problem becomes a vectorised objective returning (F, CV).
    let mut pymoo_problem: Option<Bound<'_, PyAny>> = None;
    let mut default_reference: Option<Bound<'_, PyAny>> = None;
    let (fun, bounds, m, vectorized) = if is_pymoo_problem(fun)? {
        if bounds.is_some_and(|b| !b.is_none()) {
            return Err(value_error(
                "bounds come from the pymoo problem's xl and xu; omit them".into(),
            ));
        }
        let adapted = py
            .import("pyimoabc._pymoo")?
            .call_method1("adapt", (fun,))?;
        let objective = adapted.get_item(0)?;
        let b = adapted.get_item(1)?;
        let n_obj: usize = adapted.get_item(2)?.extract()?;
        if m.is_some_and(|m| m != n_obj) {
            return Err(value_error(format!(
                "the pymoo problem has n_obj = {n_obj}, n_objectives = {} given",
                m.unwrap_or(0)
            )));
        }
        let r = adapted.get_item(3)?;
        if !r.is_none() {
            default_reference = Some(r);
        }
        pymoo_problem = Some(fun.clone());
        (objective, bounds_of(&b)?, n_obj, true)
    } else {
        if !fun.is_callable() {
            return Err(value_error(format!(
                "fun must be a callable, a TestProblem or a pymoo Problem, got {fun}"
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
        (fun.clone(), bounds, m, vectorized)
    };
    if m == 0 {
        return Err(value_error("n_objectives must be at least 1".into()));
    }
    let reference = match reference_point.or(default_reference.as_ref()) {
        Some(r) => Some(reference_of(r, m)?),
        None => None,
    };
    let d = bounds.len();
    let problem = PyProblem {
        fun: fun.unbind(),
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
    let mut watch = Watch::new(reference.as_deref(), callback.as_ref(), d, m);
    let result = py.detach(|| {
        no_panic(|| {
            let mut observe = |report: &CycleReport<'_>| {
                let signals = Python::attach(|py| py.check_signals());
                if let Err(e) = signals {
                    interrupt = Some(e);
                    return ControlFlow::Break(());
                }
                watch.observe(report)
            };
            settings
                .run(&problem, &options, Some(&mut observe))
                .map_err(core_error)
        })
    });
    if let Some(e) = interrupt {
        return Err(e);
    }
    if let Some(e) = watch.failure {
        return Err(e);
    }
    let result = result?;
    let pymoo = match pymoo_problem {
        Some(p) => {
            let x = xs(&result.solutions, d).into_pyarray(py);
            let gh = py
                .import("pyimoabc._pymoo")?
                .call_method1("constraints", (&p, x))?;
            Some(Pymoo {
                g: gh.get_item(0)?.unbind(),
                h: gh.get_item(1)?.unbind(),
                problem: p.unbind(),
            })
        }
        None => None,
    };
    Ok(MinimizeResult {
        inner: result,
        dimension: d,
        n_objectives: m,
        history: watch.history,
        reference_point: reference,
        pymoo,
        exec_time: started.elapsed().as_secs_f64(),
    })
}
