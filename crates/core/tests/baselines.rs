//! The comparison algorithms (NSGA-II, MOPSO, MOGWO, MOFA): determinism across thread
//! counts, the evaluation budget, mutual non-dominance of the front, configuration
//! errors, constraint handling and convergence on ZDT1.

mod common;
use common::in_pool;

use imoabc_core::algorithms::{Mofa, MofaConfig, Mogwo, MogwoConfig, Mopso, MopsoConfig, Nsga2};
use imoabc_core::indicators::igd;
use imoabc_core::pareto::dominance::constrained_dominates;
use imoabc_core::problems::{TestProblem, Uf, Zdt};
use imoabc_core::{
    optimize, Algorithm, Error, OptimizationResult, Problem, RunOptions, Termination,
};

fn run<A: Algorithm, P: Problem>(
    alg: &A,
    problem: &P,
    seed: u64,
    termination: Termination,
) -> OptimizationResult {
    optimize(alg, problem, &RunOptions::new(seed, termination), None).expect("run succeeds")
}

fn front_igd<P: TestProblem>(problem: &P, result: &OptimizationResult) -> f64 {
    igd(&problem.pareto_front(500), &result.objectives())
}

/// Calls `$body` with every baseline algorithm bound to `$alg` (its default config).
macro_rules! for_each_baseline {
    ($alg:ident => $body:expr) => {
        for_each_default!($alg in [Nsga2, Mopso, Mogwo, Mofa] => $body)
    };
}

fn check_deterministic<A: Algorithm + Sync>(alg: &A) {
    let zdt1 = Zdt::standard(1).unwrap();
    let t = Termination::evaluations(2_500);
    let one = in_pool(1, || run(alg, &zdt1, 42, t));
    let two = in_pool(2, || run(alg, &zdt1, 42, t));
    let sequential = optimize(
        alg,
        &zdt1,
        &RunOptions {
            parallel: false,
            ..RunOptions::new(42, t)
        },
        None,
    )
    .unwrap();
    assert!(!one.final_front.is_empty(), "{}", alg.name());
    assert_eq!(one, two, "{}: 1 vs 2 threads", alg.name());
    assert_eq!(one, sequential, "{}: parallel vs sequential", alg.name());
    let other_seed = run(alg, &zdt1, 43, t);
    assert_ne!(
        one.final_front,
        other_seed.final_front,
        "{}: seeds differ",
        alg.name()
    );
}

#[test]
fn same_seed_gives_bit_identical_fronts_for_any_thread_count() {
    for_each_baseline!(alg => check_deterministic(&alg));
}

fn check_budget_and_front<A: Algorithm>(alg: &A) {
    let zdt1 = Zdt::standard(1).unwrap();
    for budget in [1, 99, 1234] {
        let r = run(alg, &zdt1, 7, Termination::evaluations(budget));
        assert!(
            r.evaluations <= budget,
            "{}: {} > {budget}",
            alg.name(),
            r.evaluations
        );
        assert_eq!(
            r.evaluations,
            budget,
            "{}: the whole budget is used",
            alg.name()
        );
        let front = &r.final_front;
        assert!(!front.is_empty());
        for p in front {
            for q in front {
                assert!(
                    !constrained_dominates(p, q),
                    "{}: front member dominates another",
                    alg.name()
                );
            }
            for (x, &(lo, hi)) in p.x.iter().zip(&zdt1.bounds()) {
                assert!((lo..=hi).contains(x), "{}: {x} outside the box", alg.name());
            }
        }
    }
    // A cycle budget (the annealed algorithms told the horizon through their hint where
    // needed) stops on cycles.
    let r = run(
        alg,
        &zdt1,
        7,
        Termination {
            max_cycles: Some(5),
            max_evaluations: Some(100_000),
        },
    );
    assert_eq!(r.cycles, 5, "{}", alg.name());
}

#[test]
fn budget_is_never_exceeded_and_fronts_are_non_dominated() {
    for_each_baseline!(alg => check_budget_and_front(&alg));
}

fn assert_invalid<A: Algorithm>(alg: &A, what: &str) {
    let zdt1 = Zdt::standard(1).unwrap();
    match optimize(
        alg,
        &zdt1,
        &RunOptions::new(1, Termination::evaluations(500)),
        None,
    ) {
        Err(Error::InvalidConfig(_)) => {}
        other => panic!(
            "{} with {what}: expected InvalidConfig, got {other:?}",
            alg.name()
        ),
    }
}

/// A name, and a change that makes a configuration `C` invalid.
type Spoil<C> = (&'static str, fn(&mut C));

/// Each of `spoils` (a name, and a change that makes the default configuration invalid)
/// makes `new` an algorithm that [`assert_invalid`] refuses.
fn assert_each_invalid<C: Default, A: Algorithm>(new: fn(C) -> A, spoils: &[Spoil<C>]) {
    for &(what, spoil) in spoils {
        let mut config = C::default();
        spoil(&mut config);
        assert_invalid(&new(config), what);
    }
}

#[test]
fn invalid_configurations_are_errors() {
    assert_each_invalid(
        Nsga2::new,
        &[
            ("population 0", |c| c.population = 0),
            ("NaN p_c", |c| c.crossover_probability = f64::NAN),
            ("p_m 2", |c| c.mutation_probability = Some(2.0)),
            ("eta_c < 0", |c| c.crossover_eta = -1.0),
        ],
    );
    assert_each_invalid(
        Mopso::new,
        &[
            ("swarm 0", |c| c.swarm = 0),
            ("NaN w", |c| c.inertia = f64::NAN),
            ("mu 0", |c| c.mutation_rate = 0.0),
            ("damping 1.5", |c| c.inertia_damping = 1.5),
            ("nGrid 0", |c| c.archive.divisions = 0),
            ("repository 0", |c| c.archive.capacity = 0),
            ("hint 0", |c| c.max_cycles_hint = Some(0)),
        ],
    );
    assert_each_invalid(
        Mogwo::new,
        &[
            ("pack 0", |c| c.pack = 0),
            ("NaN beta", |c| c.archive.leader_pressure = f64::NAN),
            ("infinite alpha", |c| c.archive.inflation = f64::INFINITY),
        ],
    );
    assert_each_invalid(
        Mofa::new,
        &[
            ("swarm 0", |c| c.swarm = 0),
            ("archive 0", |c| c.archive_capacity = 0),
            ("NaN gamma", |c| c.gamma = f64::NAN),
            ("alpha_damp 1.1", |c| c.alpha_damp = 1.1),
            ("mu < 0", |c| c.mutation_rate = -0.5),
        ],
    );
}

#[test]
fn annealed_algorithms_need_a_horizon() {
    let zdt1 = Zdt::standard(1).unwrap();
    let cycles_only = RunOptions::new(3, Termination::cycles(4));
    for result in [
        optimize(&Mopso::default(), &zdt1, &cycles_only, None).map(|_| ()),
        optimize(&Mogwo::default(), &zdt1, &cycles_only, None).map(|_| ()),
    ] {
        assert!(matches!(result, Err(Error::InvalidConfig(_))), "{result:?}");
    }
    let mopso = Mopso::new(MopsoConfig {
        max_cycles_hint: Some(4),
        ..Default::default()
    });
    let mogwo = Mogwo::new(MogwoConfig {
        max_cycles_hint: Some(4),
        ..Default::default()
    });
    assert_eq!(
        optimize(&mopso, &zdt1, &cycles_only, None).unwrap().cycles,
        4
    );
    assert_eq!(
        optimize(&mogwo, &zdt1, &cycles_only, None).unwrap().cycles,
        4
    );
}

/// Two objectives `(x0, 1 − x0 + g)` feasible only for `x0 + x1 >= 1.2` (violation
/// `1.2 − x0 − x1`): the constrained front is `x0 in [0.2, 1]`, `x1 = 1`.
struct Constrained;

impl Problem for Constrained {
    fn dimension(&self) -> usize {
        3
    }
    fn n_objectives(&self) -> usize {
        2
    }
    fn bounds(&self) -> Vec<(f64, f64)> {
        vec![(0.0, 1.0); 3]
    }
    fn evaluate(&self, x: &[f64], f: &mut [f64]) -> f64 {
        let g = (1.0 - x[1]) + x[2];
        f[0] = x[0];
        f[1] = 1.0 - x[0] + g;
        (1.2 - x[0] - x[1]).max(0.0)
    }
}

fn check_constrained<A: Algorithm>(alg: &A) {
    let r = run(alg, &Constrained, 5, Termination::evaluations(6_000));
    assert!(
        !r.solutions.is_empty(),
        "{}: no feasible solution",
        alg.name()
    );
    assert!(
        r.final_front.iter().all(|s| s.is_feasible()),
        "{}: infeasible member kept",
        alg.name()
    );
    // g = f0 + f1 - 1 >= 0, 0 on the constrained front.
    let g: Vec<f64> = r
        .solutions
        .iter()
        .map(|s| s.objectives[0] + s.objectives[1] - 1.0)
        .collect();
    let mean_g = g.iter().sum::<f64>() / g.len() as f64;
    let min_f0 = r
        .solutions
        .iter()
        .map(|s| s.objectives[0])
        .fold(f64::INFINITY, f64::min);
    eprintln!(
        "{}: constrained mean g {mean_g:.3e}, min f0 {min_f0:.3}",
        alg.name()
    );
    assert!(mean_g < CONSTRAINED_G, "{}: mean g {mean_g}", alg.name());
    assert!(
        min_f0 < 0.3,
        "{}: the front does not reach the constraint boundary (min f0 {min_f0})",
        alg.name()
    );
}

/// Measured mean g: 4.4e-4 (NSGA-II, MOPSO), 4.5e-3 (MOGWO), 9.4e-4 (MOFA).
const CONSTRAINED_G: f64 = 0.03;

#[test]
fn constraints_are_handled_by_constrained_dominance() {
    for_each_baseline!(alg => check_constrained(&alg));
}

/// Median IGD of three runs on ZDT1 (30 variables) at `budget` evaluations.
fn median_zdt1_igd<A: Algorithm>(alg: &A, budget: u64) -> f64 {
    let zdt1 = Zdt::standard(1).unwrap();
    let mut v: Vec<f64> = (0..3)
        .map(|seed| {
            front_igd(
                &zdt1,
                &run(alg, &zdt1, seed, Termination::evaluations(budget)),
            )
        })
        .collect();
    v.sort_by(f64::total_cmp);
    eprintln!("{}: ZDT1 IGD at {budget} evaluations {v:?}", alg.name());
    v[1]
}

/// The median ZDT1 IGD of `alg` at 20,000 evaluations is below `bound`.
fn assert_converges_on_zdt1<A: Algorithm>(alg: &A, bound: f64) {
    let igd = median_zdt1_igd(alg, 20_000);
    assert!(igd < bound, "{} IGD {igd}", alg.name());
}

#[test]
fn nsga2_converges_on_zdt1() {
    assert_converges_on_zdt1(&Nsga2::default(), NSGA2_ZDT1);
}

#[test]
fn mopso_converges_on_zdt1() {
    assert_converges_on_zdt1(&Mopso::default(), MOPSO_ZDT1);
}

#[test]
fn mogwo_converges_on_zdt1() {
    assert_converges_on_zdt1(&Mogwo::default(), MOGWO_ZDT1);
}

#[test]
fn mofa_converges_on_zdt1() {
    // With Table 1's alpha_damp = 0.9 the random walk dies out within a few dozen cycles
    // and MOFA stalls early: it must still clearly beat its random start.
    let start = median_zdt1_igd(&Mofa::default(), 100);
    let igd = median_zdt1_igd(&Mofa::default(), 20_000);
    assert!(
        igd < MOFA_ZDT1 && igd < 0.95 * start,
        "MOFA IGD {igd}, random start {start}"
    );
    // A slower damping lets the same moves converge much further.
    let slow = MofaConfig {
        alpha_damp: 0.995,
        ..Default::default()
    };
    let igd = median_zdt1_igd(&Mofa::new(slow), 20_000);
    assert!(igd < MOFA_SLOW_ZDT1, "MOFA (alpha_damp 0.995) IGD {igd}");
}

// Thresholds: the measured medians of 3 seeds (debug and release give the same numbers:
// runs are deterministic) plus about a third, so that a change that costs an algorithm a
// third of its quality fails. Measured
// (seeds 0-2, 20,000 evaluations): NSGA-II 5.52e-3, MOPSO 7.79e-3, MOGWO 2.04e-2, MOFA
// 1.95 (random start 2.08: with Table 1's damping MOFA barely moves, so its own test is
// the slow-damping run), MOFA with alpha_damp 0.995 0.333.
const NSGA2_ZDT1: f64 = 0.0075;
const MOPSO_ZDT1: f64 = 0.0105;
const MOGWO_ZDT1: f64 = 0.028;
const MOFA_ZDT1: f64 = 2.0;
const MOFA_SLOW_ZDT1: f64 = 0.44;

/// The paper's comparison setting on UF1: 500,000 evaluations, 3 seeds. Measured mean
/// IGD: NSGA-II 5.68e-2, MOPSO 5.92e-2, MOGWO 1.21e-1, MOFA 3.54e-1 (pygmo's NSGA-II:
/// about 8.0e-2). Release only:
/// `cargo test --release -p imoabc-core --test baselines -- --ignored --nocapture`.
#[test]
#[ignore = "long: 4 algorithms x 3 seeds x 500,000 evaluations on UF1"]
fn uf1_at_500k_evaluations() {
    let uf1 = Uf::standard(1).unwrap();
    let reference = uf1.pareto_front(1000);
    let t = Termination::evaluations(500_000);
    let report = |name: &str, igds: Vec<f64>| {
        let mean = igds.iter().sum::<f64>() / igds.len() as f64;
        let each: Vec<String> = igds.iter().map(|v| format!("{v:.4e}")).collect();
        eprintln!("{name}: UF1 IGD at 500,000 evaluations, mean {mean:.4e} over {each:?}");
    };
    let igds = |alg: &dyn Fn(u64) -> OptimizationResult| -> Vec<f64> {
        (0..3)
            .map(|seed| igd(&reference, &alg(seed).objectives()))
            .collect()
    };
    report("nsga2", igds(&|s| run(&Nsga2::default(), &uf1, s, t)));
    report("mopso", igds(&|s| run(&Mopso::default(), &uf1, s, t)));
    report("mogwo", igds(&|s| run(&Mogwo::default(), &uf1, s, t)));
    report("mofa", igds(&|s| run(&Mofa::default(), &uf1, s, t)));
}
