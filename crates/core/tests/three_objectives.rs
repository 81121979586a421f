//! Three-objective runs of every multi-objective optimizer (UF8, UF9, UF10 and
//! DTLZ2): fronts and archives mutually non-dominated in 3-D, within capacity, inside the
//! bounds, deterministic across thread counts, and converging on DTLZ2.

mod common;
use common::in_pool;

use imoabc_core::algorithms::{Imoabc, Moabc, Mofa, Mogwo, Mopso, Nsga2};
use imoabc_core::indicators::igd;
use imoabc_core::pareto::dominance::constrained_dominates;
use imoabc_core::problems::{Dtlz2, TestProblem, Uf};
use imoabc_core::{optimize, Algorithm, OptimizationResult, Problem, RunOptions, Termination};

fn run<A: Algorithm, P: Problem>(
    alg: &A,
    problem: &P,
    seed: u64,
    evals: u64,
) -> OptimizationResult {
    optimize(
        alg,
        problem,
        &RunOptions::new(seed, Termination::evaluations(evals)),
        None,
    )
    .expect("run succeeds")
}

/// Calls `$body` with every multi-objective optimizer (default configuration) bound to
/// `$alg`.
macro_rules! for_each_optimizer {
    ($alg:ident => $body:expr) => {
        for_each_default!($alg in [Imoabc, Moabc, Nsga2, Mopso, Mogwo, Mofa] => $body)
    };
}

fn check_front<P: Problem>(name: &str, problem: &P, result: &OptimizationResult) {
    let sols = &result.solutions;
    assert!(!sols.is_empty(), "{name}: empty front");
    let bounds = problem.bounds();
    for s in sols {
        assert_eq!(s.objectives.len(), 3, "{name}");
        assert!(
            s.objectives.iter().all(|v| v.is_finite()),
            "{name}: {:?}",
            s.objectives
        );
        assert!(
            s.x.iter()
                .zip(&bounds)
                .all(|(&x, &(lo, hi))| lo <= x && x <= hi),
            "{name}: outside the bounds"
        );
    }
    for (i, a) in sols.iter().enumerate() {
        for (j, b) in sols.iter().enumerate() {
            assert!(
                i == j || !constrained_dominates(a, b),
                "{name}: front member {i} dominates {j}"
            );
        }
    }
}

#[test]
fn every_optimizer_keeps_a_non_dominated_3d_front_on_uf8_to_uf10() {
    for k in [8, 9, 10] {
        let uf = Uf::new(k, 12).unwrap();
        for_each_optimizer!(alg => {
            let name = format!("{} on uf{k}", alg.name());
            let result = run(&alg, &uf, 3, 6_000);
            assert!(result.evaluations <= 6_000, "{name}: {}", result.evaluations);
            check_front(&name, &uf, &result);
            // Archives hold at most their capacity (100 by default).
            assert!(result.solutions.len() <= 100, "{name}: {}", result.solutions.len());
        });
    }
}

#[test]
fn three_objective_runs_are_the_same_on_one_and_two_threads() {
    let p = Dtlz2::standard();
    for_each_optimizer!(alg => {
        let one = in_pool(1, || run(&alg, &p, 7, 3_000));
        let two = in_pool(2, || run(&alg, &p, 7, 3_000));
        assert_eq!(one.objectives(), two.objectives(), "{}", alg.name());
    });
}

/// IGD on DTLZ2 (3 objectives, 12 variables) after 20,000 evaluations, median of 3 seeds,
/// against a bound: the measured median plus about a third (MOFA, which barely moves
/// with Table 1's damping, against its random start).
#[test]
fn every_optimizer_converges_on_dtlz2() {
    let p = Dtlz2::standard();
    let front = p.pareto_front(500);
    let median = |alg: &dyn Fn(u64) -> OptimizationResult| {
        let mut v: Vec<f64> = (0..3).map(|s| igd(&front, &alg(s).objectives())).collect();
        v.sort_by(f64::total_cmp);
        v[1]
    };
    for_each_optimizer!(alg => {
        let start = median(&|s| run(&alg, &p, s, 100));
        let end = median(&|s| run(&alg, &p, s, 20_000));
        eprintln!("{}: DTLZ2 IGD {start:.4} at 100 evaluations, {end:.4} at 20,000", alg.name());
        // Measured (seeds 0-2): IMOABC 0.0733, MOABC 0.0665, NSGA-II 0.0697, MOPSO 0.0894,
        // MOGWO 0.251, MOFA 0.141; a 100-point front cannot get far below 0.06 on the
        // sphere octant.
        let bound = match alg.name() {
            "imoabc" => 0.098,
            "moabc" => 0.089,
            "nsga2" => 0.093,
            "mopso" => 0.12,
            "mogwo" => 0.34,
            "mofa" => 0.19,
            other => panic!("no bound for {other}"),
        };
        assert!(end < bound, "{}: DTLZ2 IGD {end} above {bound}", alg.name());
        assert!(end < start, "{}: {end} not below its start {start}", alg.name());
    });
}
