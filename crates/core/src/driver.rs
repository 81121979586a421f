//! The driver shared by every optimizer: it owns the loop, termination, evaluation
//! counting and observers, while an [`Algorithm`] says only what one cycle does
//! (the argmin `Solver`/`Executor` split).

use crate::error::{Error, Result};
use crate::pareto::fuzzy::fuzzy_membership;
use crate::problem::{validated_bounds, Problem};
use crate::solution::Solution;
use rand::SeedableRng;
use serde::{Deserialize, Serialize};
use std::ops::ControlFlow;
use std::sync::atomic::{AtomicUsize, Ordering};

pub use crate::rng::Rng;

/// When a run stops: after `max_cycles` cycles, or before spending more than
/// `max_evaluations` objective evaluations, whichever comes first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Termination {
    /// Maximum number of cycles (iterations / generations).
    pub max_cycles: Option<usize>,
    /// Maximum number of objective evaluations; never exceeded.
    pub max_evaluations: Option<u64>,
}

impl Termination {
    /// Stop after `n` cycles.
    pub fn cycles(n: usize) -> Self {
        Self {
            max_cycles: Some(n),
            max_evaluations: None,
        }
    }
    /// Stop before spending more than `n` evaluations.
    pub fn evaluations(n: u64) -> Self {
        Self {
            max_cycles: None,
            max_evaluations: Some(n),
        }
    }
    fn validate(&self) -> Result<()> {
        match (self.max_cycles, self.max_evaluations) {
            (None, None) => Err(Error::InvalidConfig(
                "termination needs a cycle or an evaluation budget".into(),
            )),
            (Some(0), _) => Err(Error::InvalidConfig("max_cycles must be positive".into())),
            (_, Some(0)) => Err(Error::InvalidConfig(
                "max_evaluations must be positive".into(),
            )),
            _ => Ok(()),
        }
    }
}

/// How a run is executed: its seed, its termination and whether the colony is evaluated
/// in parallel. The result is a pure function of (problem, algorithm, seed, termination):
/// `parallel` changes only the speed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct RunOptions {
    /// The seed of the run's random number generator.
    pub seed: u64,
    /// When to stop.
    pub termination: Termination,
    /// Evaluate each batch in parallel with rayon (on the current rayon pool).
    pub parallel: bool,
}

impl RunOptions {
    /// Options with the given seed and termination, parallel evaluation on.
    pub fn new(seed: u64, termination: Termination) -> Self {
        Self {
            seed,
            termination,
            parallel: true,
        }
    }
}

/// What an observer is shown after each cycle (and once after initialisation, as cycle 0).
#[derive(Debug)]
pub struct CycleReport<'a> {
    /// Cycles completed so far (0 after initialisation).
    pub cycle: usize,
    /// Objective evaluations spent so far.
    pub evaluations: u64,
    /// The algorithm's current best set (the external archive, or the best-so-far
    /// solution for single-objective algorithms).
    pub front: &'a [Solution],
}

/// Watches a run cycle by cycle (progress bars, history, Ctrl-C). Returning
/// [`ControlFlow::Break`] stops the run after the current cycle.
pub trait Observer {
    /// Called after initialisation (cycle 0) and after every cycle.
    fn observe(&mut self, report: &CycleReport<'_>) -> ControlFlow<()>;
}

impl<F: FnMut(&CycleReport<'_>) -> ControlFlow<()>> Observer for F {
    fn observe(&mut self, report: &CycleReport<'_>) -> ControlFlow<()> {
        self(report)
    }
}

/// Why a run stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StopReason {
    /// `max_cycles` cycles were completed.
    Cycles,
    /// The evaluation budget was spent.
    Evaluations,
    /// An observer asked to stop.
    Observer,
}

/// The state every algorithm works against: the problem, its validated bounds, the run's
/// random number generator and the evaluation counter with its budget.
pub struct Context<'p, P: Problem + ?Sized> {
    problem: &'p P,
    bounds: Vec<(f64, f64)>,
    /// The run's random number generator: every random draw of a run is made from it, on
    /// the driver's thread, so results do not depend on the number of threads.
    pub rng: Rng,
    evaluations: u64,
    budget: Option<u64>,
    cycles: usize,
    max_cycles: Option<usize>,
    parallel: bool,
    /// The problem's initial solutions not handed out yet, last first.
    seeds: Vec<Vec<f64>>,
}

impl<'p, P: Problem + ?Sized> Context<'p, P> {
    /// A context for `problem` (validated) with the options' seed, budget and parallelism.
    pub fn new(problem: &'p P, options: &RunOptions) -> Result<Self> {
        let bounds = validated_bounds(problem)?;
        let mut seeds: Vec<Vec<f64>> = problem
            .initial_solutions()
            .into_iter()
            .filter(|x| x.len() == bounds.len() && x.iter().all(|v| !v.is_nan()))
            .map(|x| {
                x.iter()
                    .zip(&bounds)
                    .map(|(&v, &(lo, hi))| v.clamp(lo, hi))
                    .collect()
            })
            .collect();
        seeds.reverse();
        Ok(Self {
            seeds,
            problem,
            bounds,
            rng: Rng::seed_from_u64(options.seed),
            evaluations: 0,
            budget: options.termination.max_evaluations,
            cycles: 0,
            max_cycles: options.termination.max_cycles,
            parallel: options.parallel,
        })
    }

    /// The problem being solved.
    pub fn problem(&self) -> &'p P {
        self.problem
    }

    /// The problem's box bounds, validated.
    pub fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }

    /// Number of decision variables.
    pub fn dimension(&self) -> usize {
        self.bounds.len()
    }

    /// Number of objectives.
    pub fn n_objectives(&self) -> usize {
        self.problem.n_objectives()
    }

    /// Evaluations spent so far.
    pub fn evaluations(&self) -> u64 {
        self.evaluations
    }

    /// Evaluations still allowed (`u64::MAX` without an evaluation budget).
    pub fn remaining(&self) -> u64 {
        self.budget
            .map_or(u64::MAX, |b| b.saturating_sub(self.evaluations))
    }

    /// Cycles completed so far (counted by [`optimize`]).
    pub fn cycles(&self) -> usize {
        self.cycles
    }

    /// How far the run is through its budget, in `[0, 1]`: the larger of
    /// evaluations / `max_evaluations` and cycles / `max_cycles` (each when set). Budget
    /// dependent schedules (IMOABC's decaying modification rate) read it; a run stopped
    /// early by an observer simply ends before reaching 1.
    pub fn progress(&self) -> f64 {
        let by_evaluations = self
            .budget
            .map_or(0.0, |b| self.evaluations as f64 / b.max(1) as f64);
        let by_cycles = self
            .max_cycles
            .map_or(0.0, |m| self.cycles as f64 / m.max(1) as f64);
        by_evaluations.max(by_cycles).clamp(0.0, 1.0)
    }

    /// `true` when the evaluation budget is spent.
    pub fn exhausted(&self) -> bool {
        self.remaining() == 0
    }

    /// Evaluates as many leading members of `batch` as the budget allows (all of them
    /// without a budget), in parallel when the run is parallel, and returns how many were
    /// evaluated. Members past that count are left untouched: callers must use only the
    /// first `n` of the batch.
    pub fn evaluate(&mut self, batch: &mut [Solution]) -> Result<usize> {
        let n = usize::try_from(self.remaining())
            .unwrap_or(usize::MAX)
            .min(batch.len());
        if n == 0 {
            return Ok(0);
        }
        self.problem
            .evaluate_batch(&mut batch[..n], self.parallel)
            .map_err(Error::Evaluation)?;
        self.evaluations += n as u64;
        Ok(n)
    }

    /// The next of the problem's [`initial_solutions`](Problem::initial_solutions) while
    /// any is left, then a uniformly random point in the box (paper eq. 1); unevaluated.
    /// Handing out a seed draws no random number.
    pub fn random_solution(&mut self) -> Solution {
        if let Some(x) = self.seeds.pop() {
            return Solution::unevaluated(x, self.problem.n_objectives());
        }
        let x = crate::algorithms::operators::random_point(&self.bounds, &mut self.rng);
        Solution::unevaluated(x, self.problem.n_objectives())
    }

    /// `n` [`random_solution`](Self::random_solution)s, evaluated: an initial colony,
    /// swarm or population. Fewer than `n` when the budget runs out first (only the
    /// evaluated ones are kept).
    pub fn random_evaluated(&mut self, n: usize) -> Result<Vec<Solution>> {
        let mut batch: Vec<Solution> = (0..n).map(|_| self.random_solution()).collect();
        let evaluated = self.evaluate(&mut batch)?;
        batch.truncate(evaluated);
        Ok(batch)
    }
}

/// What one cycle of an optimizer does; the loop around it is [`optimize`]'s.
pub trait Algorithm {
    /// Everything the algorithm keeps between cycles (colony, archive, counters).
    type State;

    /// A short lowercase name ("imoabc", "nsga2", ...).
    fn name(&self) -> &'static str;

    /// The number of solutions it keeps (colony, swarm, population), for the size check
    /// of [`optimize`] ([`max_population_values`]).
    fn population(&self) -> usize;

    /// Checks the configuration (zero colony, NaN rates, ...) before any evaluation.
    fn validate(&self) -> Result<()>;

    /// Creates and evaluates the initial state.
    fn initialize<P: Problem + ?Sized>(&self, ctx: &mut Context<'_, P>) -> Result<Self::State>;

    /// Runs one cycle. It must stop evaluating once the budget is spent (see
    /// [`Context::evaluate`]).
    fn cycle<P: Problem + ?Sized>(
        &self,
        state: &mut Self::State,
        ctx: &mut Context<'_, P>,
    ) -> Result<()>;

    /// The current best set: the external archive (multi-objective algorithms) or the
    /// best-so-far solution (single-objective ones).
    fn front<'s>(&self, state: &'s Self::State) -> &'s [Solution];
}

/// The outcome of a run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OptimizationResult {
    /// The final set's feasible non-dominated members, ordered by fuzzy membership
    /// (paper eq. 11–12), best compromise first. Empty when nothing feasible was found.
    pub solutions: Vec<Solution>,
    /// The fuzzy membership of each member of `solutions` (sums to 1 when not empty).
    pub memberships: Vec<f64>,
    /// The algorithm's whole final set, feasible or not, as it was at the end.
    pub final_front: Vec<Solution>,
    /// Objective evaluations spent.
    pub evaluations: u64,
    /// Cycles completed.
    pub cycles: usize,
    /// Why the run stopped.
    pub stop_reason: StopReason,
}

impl OptimizationResult {
    /// The objective vectors of `solutions`, in their order.
    pub fn objectives(&self) -> Vec<Vec<f64>> {
        self.solutions
            .iter()
            .map(|s| s.objectives.clone())
            .collect()
    }
}

/// The default largest number of decision values (population × dimension) a run may hold
/// at once: 2²⁷ (one GiB of `f64`, and a run keeps a few copies). A larger run is refused
/// with [`Error::InvalidConfig`] before anything is allocated, instead of aborting the
/// process when the allocation fails. [`set_max_population_values`] raises it.
pub const MAX_POPULATION_VALUES: usize = 1 << 27;

static POPULATION_VALUES_LIMIT: AtomicUsize = AtomicUsize::new(MAX_POPULATION_VALUES);

/// The population × dimension limit in force ([`MAX_POPULATION_VALUES`] unless raised).
pub fn max_population_values() -> usize {
    POPULATION_VALUES_LIMIT.load(Ordering::Relaxed)
}

/// Sets the population × dimension limit for the whole process (for a machine with the
/// memory for a bigger run; the command line reads `IMOABC_MAX_POPULATION_VALUES`, Python
/// has `pyimoabc.set_limits`).
pub fn set_max_population_values(limit: usize) {
    POPULATION_VALUES_LIMIT.store(limit, Ordering::Relaxed);
}

/// Refuses a population × dimension above [`max_population_values`].
fn check_size<P: Problem + ?Sized>(population: usize, problem: &P) -> Result<()> {
    let values = population.checked_mul(problem.dimension().max(problem.n_objectives()));
    let limit = max_population_values();
    match values {
        Some(v) if v <= limit => Ok(()),
        _ => Err(Error::InvalidConfig(format!(
            "a population of {population} with {} variables needs more than {limit} values in memory; use a smaller population",
            problem.dimension()
        ))),
    }
}

/// Runs `algorithm` on `problem` until the termination of `options`, showing every cycle
/// to `observer`, and ranks the feasible non-dominated final set by fuzzy membership.
pub fn optimize<A: Algorithm, P: Problem + ?Sized>(
    algorithm: &A,
    problem: &P,
    options: &RunOptions,
    mut observer: Option<&mut dyn Observer>,
) -> Result<OptimizationResult> {
    algorithm.validate()?;
    options.termination.validate()?;
    check_size(algorithm.population(), problem)?;
    let mut ctx = Context::new(problem, options)?;
    let mut state = algorithm.initialize(&mut ctx)?;
    let mut cycles = 0usize;
    let mut notify = |cycle: usize, ctx: &Context<'_, P>, state: &A::State| -> bool {
        observer.as_mut().is_some_and(|o| {
            let report = CycleReport {
                cycle,
                evaluations: ctx.evaluations(),
                front: algorithm.front(state),
            };
            o.observe(&report).is_break()
        })
    };
    let stop_reason = if notify(0, &ctx, &state) {
        StopReason::Observer
    } else {
        loop {
            if ctx.exhausted() {
                break StopReason::Evaluations;
            }
            if options.termination.max_cycles.is_some_and(|m| cycles >= m) {
                break StopReason::Cycles;
            }
            algorithm.cycle(&mut state, &mut ctx)?;
            cycles += 1;
            ctx.cycles = cycles;
            if notify(cycles, &ctx, &state) {
                break StopReason::Observer;
            }
        }
    };
    let final_front = algorithm.front(&state).to_vec();
    let (solutions, memberships) = ranked_feasible_front(&final_front);
    Ok(OptimizationResult {
        solutions,
        memberships,
        final_front,
        evaluations: ctx.evaluations(),
        cycles,
        stop_reason,
    })
}

/// The feasible, non-dominated, objective-deduplicated members of `set`, ordered by fuzzy
/// membership (eq. 11–12, descending; ties keep the set's order), with their memberships.
pub fn ranked_feasible_front(set: &[Solution]) -> (Vec<Solution>, Vec<f64>) {
    let feasible: Vec<&Solution> = set.iter().filter(|s| s.is_feasible()).collect();
    let mut front: Vec<Solution> = Vec::with_capacity(feasible.len());
    for (i, s) in feasible.iter().enumerate() {
        let dominated = feasible
            .iter()
            .any(|o| crate::pareto::dominance::pareto_dominates(&o.objectives, &s.objectives));
        let duplicate = feasible[..i].iter().any(|o| o.objectives == s.objectives);
        if !dominated && !duplicate {
            front.push((*s).clone());
        }
    }
    let objectives: Vec<&[f64]> = front.iter().map(|s| s.objectives.as_slice()).collect();
    let memberships = fuzzy_membership(&objectives);
    let mut order: Vec<usize> = (0..front.len()).collect();
    order.sort_by(|&a, &b| memberships[b].total_cmp(&memberships[a]));
    let solutions = order.iter().map(|&i| front[i].clone()).collect();
    let memberships = order.iter().map(|&i| memberships[i]).collect();
    (solutions, memberships)
}
