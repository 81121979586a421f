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

//!
//! The rooms: [`adapter`] (the Python objective as a core `Problem`), [`args`] (the
//! arguments, checked), [`watch`] (the history and the callback), [`result`] (what
//! Python gets back); this file runs the colony.

mod adapter;
mod args;
mod result;
mod watch;

pub use result::MinimizeResult;
pub use watch::MinimizeProgress;

use crate::arrays::{self, count};
use crate::errors::{core_error, no_panic, value_error};
use crate::problems::PyTestProblem;
use crate::run::{cancelled, interruptible};
use adapter::PyProblem;
use args::{bounds_of, is_pymoo_problem, reference_of};
use imoabc::algorithm::{AlgorithmKind, AlgorithmSettings};
use imoabc::core::algorithms::ImoabcReading;
use imoabc_core::{CycleReport, OptimizationResult, RunOptions, Termination};
use numpy::IntoPyArray;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use result::Pymoo;
use std::ops::ControlFlow;
use std::time::Instant;
use watch::Watch;

/// The cycles of a run when neither `cycles` nor `evaluations` is given: the paper's
/// maxCycle, the default of `imoabc uf`.
pub const DEFAULT_CYCLES: usize = 5000;

/// The multi-objective test problems' reference point of the hypervolume: 1.1 in every
/// objective (the convention of `imoabc uf`; their true fronts lie in [0, 1]^M).
pub const TEST_PROBLEM_REFERENCE: f64 = 1.1;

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
    let run = Run {
        settings,
        options: RunOptions::new(seed, termination),
        callback,
        reference_point: reference_point.filter(|r| !r.is_none()),
        started,
    };
    let bounds = bounds.filter(|b| !b.is_none());
    match fun.cast::<PyTestProblem>() {
        Ok(tp) => run.test_problem(py, tp.get(), bounds, m, threads),
        Err(_) => run.objective(py, fun, bounds, m, vectorized),
    }
}

/// A run's settings, checked, whatever `fun` is.
struct Run<'py> {
    settings: AlgorithmSettings,
    options: RunOptions,
    callback: Option<Py<PyAny>>,
    reference_point: Option<&'py Bound<'py, PyAny>>,
    started: Instant,
}

impl Run<'_> {
    /// What Python gets back from a finished run on `(dimension, n_objectives)`.
    fn finish(
        &self,
        inner: OptimizationResult,
        (dimension, n_objectives): (usize, usize),
        history: Vec<watch::Record>,
        reference_point: Option<Vec<f64>>,
        pymoo: Option<Pymoo>,
    ) -> MinimizeResult {
        MinimizeResult {
            inner,
            n_objectives,
            dimension,
            history,
            reference_point,
            pymoo,
            exec_time: self.started.elapsed().as_secs_f64(),
        }
    }

    /// A `TestProblem`: entirely in Rust, on a worker thread without the GIL, in parallel
    /// on `threads` threads (None: rayon's pool).
    fn test_problem(
        self,
        py: Python<'_>,
        tp: &PyTestProblem,
        bounds: Option<&Bound<'_, PyAny>>,
        m: Option<usize>,
        threads: Option<usize>,
    ) -> PyResult<MinimizeResult> {
        let problem = tp.inner.clone();
        if let Some(b) = bounds {
            if bounds_of(b)? != problem.bounds() {
                return Err(value_error(format!(
                    "bounds differ from the bounds of {}; omit them for a TestProblem",
                    problem.name()
                )));
            }
        }
        if let Some(m) = m.filter(|&m| m != problem.n_objectives()) {
            return Err(value_error(format!(
                "{} has {} objectives, n_objectives = {m} given",
                problem.name(),
                problem.n_objectives(),
            )));
        }
        let (d, m) = (problem.dimension(), problem.n_objectives());
        let reference = match self.reference_point {
            Some(r) => Some(reference_of(r, m)?),
            None if m >= 2 => Some(vec![TEST_PROBLEM_REFERENCE; m]),
            None => None,
        };
        let (settings, options) = (&self.settings, &self.options);
        let mut watch = Watch::new(reference.as_deref(), self.callback.as_ref(), d, m);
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
                        .run(&*problem, options, Some(&mut observe))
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
        Ok(self.finish(result, (d, m), watch.history, reference, None))
    }

    /// A Python callable or a pymoo `Problem` (made a vectorised objective returning
    /// (F, CV) by `pyimoabc._pymoo`): on this thread, not in parallel, the GIL attached for
    /// each batch.
    fn objective(
        self,
        py: Python<'_>,
        fun: &Bound<'_, PyAny>,
        bounds: Option<&Bound<'_, PyAny>>,
        m: Option<usize>,
        vectorized: bool,
    ) -> PyResult<MinimizeResult> {
        let mut pymoo_problem: Option<Bound<'_, PyAny>> = None;
        let mut default_reference: Option<Bound<'_, PyAny>> = None;
        let (fun, bounds, m, vectorized) = if is_pymoo_problem(fun)? {
            if bounds.is_some() {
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
            if let Some(m) = m.filter(|&m| m != n_obj) {
                return Err(value_error(format!(
                    "the pymoo problem has n_obj = {n_obj}, n_objectives = {m} given"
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
            let bounds = match bounds {
                Some(b) => bounds_of(b)?,
                None => {
                    return Err(value_error(
                        "bounds are required for a Python objective".into(),
                    ))
                }
            };
            let m = m.ok_or_else(|| {
                value_error("n_objectives is required for a Python objective".into())
            })?;
            (fun.clone(), bounds, m, vectorized)
        };
        if m == 0 {
            return Err(value_error("n_objectives must be at least 1".into()));
        }
        let reference = match self.reference_point.or(default_reference.as_ref()) {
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
            ..self.options
        };
        let settings = &self.settings;
        let mut interrupt: Option<PyErr> = None;
        let mut watch = Watch::new(reference.as_deref(), self.callback.as_ref(), d, m);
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
                let x = arrays::xs(&result.solutions, d).into_pyarray(py);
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
        Ok(self.finish(result, (d, m), watch.history, reference, pymoo))
    }
}
