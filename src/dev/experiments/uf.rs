//! IGD and hypervolume of an optimizer on the CEC 2009 UF problems (paper §3.2).

use crate::algorithm::AlgorithmSettings;
use imoabc_core::indicators::{hypervolume, igd};
use imoabc_core::problems::TestProblem;
use imoabc_core::{Result, RunOptions, Termination};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// Points sampled on the analytic true front for IGD (the 1,000-point fronts).
pub const FRONT_POINTS: usize = 1000;

/// One run's outcome.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct UfRun {
    /// The run's seed.
    pub seed: u64,
    /// IGD, paper eq. 14 (mean distance from the true front to the set).
    pub igd: f64,
    /// Hypervolume with the reference point 1.1 in every objective.
    pub hypervolume: f64,
    /// Objective evaluations spent.
    pub evaluations: u64,
    /// The set the IGD was computed on: the final archive's feasible non-dominated
    /// objective vectors.
    pub front: Vec<Vec<f64>>,
}

/// Mean, standard deviation (sample, n−1), minimum and maximum of a series.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Stats {
    /// Arithmetic mean.
    pub mean: f64,
    /// Sample standard deviation (0 for a single value).
    pub std: f64,
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
}

impl Stats {
    /// The statistics of `values` (NaN everywhere when empty).
    pub fn of(values: &[f64]) -> Self {
        let n = values.len() as f64;
        let mean = values.iter().sum::<f64>() / n;
        let var = if values.len() > 1 {
            values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)
        } else {
            0.0
        };
        let min = values.iter().copied().fold(f64::NAN, f64::min);
        let max = values.iter().copied().fold(f64::NAN, f64::max);
        Self {
            mean,
            std: var.sqrt(),
            min,
            max,
        }
    }
}

/// Summary over runs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct UfSummary {
    /// IGD statistics.
    pub igd: Stats,
    /// Hypervolume statistics.
    pub hypervolume: Stats,
    /// Evaluation statistics.
    pub evaluations: Stats,
}

/// Everything `imoabc uf --json` writes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct UfReport {
    /// Problem name ("uf1", ...).
    pub problem: String,
    /// Algorithm name.
    pub algorithm: String,
    /// One entry per run, in seed order.
    pub runs: Vec<UfRun>,
    /// Statistics over the runs.
    pub summary: UfSummary,
}

/// One run of `settings` on `problem` with `seed`, scored against `true_front`.
pub fn run_once(
    problem: &dyn TestProblem,
    true_front: &[Vec<f64>],
    settings: &AlgorithmSettings,
    termination: Termination,
    seed: u64,
    parallel: bool,
) -> Result<UfRun> {
    let options = RunOptions {
        seed,
        termination,
        parallel,
    };
    let result = settings.run(problem, &options, None)?;
    let front = result.objectives();
    let reference = vec![1.1; problem.n_objectives()];
    let hypervolume = hypervolume(&front, &reference)
        .map_err(|e| imoabc_core::Error::InvalidProblem(format!("hypervolume: {e}")))?;
    Ok(UfRun {
        seed,
        igd: igd(true_front, &front),
        hypervolume,
        evaluations: result.evaluations,
        front,
    })
}

/// `runs` independent runs with seeds `seed, seed+1, ...`, executed in parallel (one run
/// per rayon task, each run evaluating sequentially); `on_done` is called as each run
/// finishes (for a progress bar).
pub fn run_many(
    problem: &dyn TestProblem,
    settings: &AlgorithmSettings,
    termination: Termination,
    seed: u64,
    runs: usize,
    on_done: &(dyn Fn() + Sync),
) -> Result<UfReport> {
    let true_front = problem.pareto_front(FRONT_POINTS);
    let results: Vec<UfRun> = (0..runs as u64)
        .into_par_iter()
        .map(|r| {
            let run = run_once(problem, &true_front, settings, termination, seed + r, false);
            on_done();
            run
        })
        .collect::<Result<_>>()?;
    let pick = |f: fn(&UfRun) -> f64| results.iter().map(f).collect::<Vec<_>>();
    let summary = UfSummary {
        igd: Stats::of(&pick(|r| r.igd)),
        hypervolume: Stats::of(&pick(|r| r.hypervolume)),
        evaluations: Stats::of(&pick(|r| r.evaluations as f64)),
    };
    Ok(UfReport {
        problem: problem.name(),
        algorithm: settings.kind.name().to_string(),
        runs: results,
        summary,
    })
}
