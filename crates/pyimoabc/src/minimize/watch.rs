//! Watching a `minimize` run: the history kept every cycle and the `MinimizeProgress`
//! shown to the user's callback.

use crate::arrays::{fs, xs};
use crate::run::{callback_flow, goes_on};
use imoabc_core::driver::ranked_feasible_front;
use imoabc_core::indicators;
use imoabc_core::pareto::dominance::pareto_dominates;
use imoabc_core::{CycleReport, Solution};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray2};
use pyo3::prelude::*;
use std::ops::ControlFlow;

/// One cycle of a run, as kept in `MinimizeResult.history`.
#[derive(Clone, Copy, Debug)]
pub(super) struct Record {
    pub(super) cycle: usize,
    pub(super) evaluations: u64,
    pub(super) front_size: usize,
    pub(super) hypervolume: Option<f64>,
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
pub(super) struct Watch<'a> {
    reference: Option<&'a [f64]>,
    callback: Option<&'a Py<PyAny>>,
    dimension: usize,
    n_objectives: usize,
    pub(super) history: Vec<Record>,
    /// The exception the callback raised (it stopped the run).
    pub(super) failure: Option<PyErr>,
}

impl<'a> Watch<'a> {
    pub(super) fn new(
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
    pub(super) fn observe(&mut self, report: &CycleReport<'_>) -> ControlFlow<()> {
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
        let outcome = Python::attach(|py| goes_on(&callback.bind(py).call1((progress,))?));
        callback_flow(outcome, &mut self.failure)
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
