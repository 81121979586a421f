//! Tests of ABC, MOABC and IMOABC that can fail: determinism across thread counts,
//! evaluation budgets, archive invariants, configuration errors and convergence.

use imoabc_core::algorithms::{Abc, AbcConfig, Imoabc, ImoabcConfig, Moabc, MoabcConfig};
use imoabc_core::indicators::igd;
use imoabc_core::pareto::dominance::pareto_dominates;
use imoabc_core::problems::{Rastrigin, Sphere, TestProblem, Zdt};
use imoabc_core::{
    optimize, Algorithm, Error, OptimizationResult, Problem, RunOptions, Termination,
};
use std::ops::ControlFlow;

mod common;
use common::in_pool;

fn run<A: Algorithm + Sync, P: Problem>(
    a: &A,
    p: &P,
    seed: u64,
    term: Termination,
) -> OptimizationResult {
    optimize(a, p, &RunOptions::new(seed, term), None).expect("run succeeds")
}

fn assert_same_on_one_and_two_threads<A: Algorithm + Sync>(a: &A) {
    let p = Zdt::standard(1).unwrap();
    let term = Termination::cycles(30);
    let one = in_pool(1, || run(a, &p, 42, term));
    let two = in_pool(2, || run(a, &p, 42, term));
    assert_eq!(one, two, "{} differs between 1 and 2 threads", a.name());
    let other_seed = in_pool(2, || run(a, &p, 43, term));
    assert_ne!(one.solutions, other_seed.solutions, "the seed must matter");
}

#[test]
fn imoabc_is_bit_identical_on_one_and_two_threads() {
    assert_same_on_one_and_two_threads(&Imoabc::default());
}

#[test]
fn imoabc_variants_are_bit_identical_on_one_and_two_threads() {
    use imoabc_core::algorithms::mo_colony::{OnlookerNeighbour, OnlookerSelection};
    use imoabc_core::algorithms::IncomparableRule;
    let c = ImoabcConfig {
        onlooker_selection: OnlookerSelection::DominanceCount,
        onlooker_neighbour: OnlookerNeighbour::Archive,
        incomparable: IncomparableRule::Random,
        global_rate: 0.5,
        ..Default::default()
    };
    assert_same_on_one_and_two_threads(&Imoabc::new(c));
}

#[test]
fn moabc_is_bit_identical_on_one_and_two_threads() {
    assert_same_on_one_and_two_threads(&Moabc::default());
}

#[test]
fn abc_is_bit_identical_on_one_and_two_threads() {
    let p = Sphere::new(10).unwrap();
    let a = Abc::default();
    let one = in_pool(1, || run(&a, &p, 5, Termination::cycles(50)));
    let two = in_pool(2, || run(&a, &p, 5, Termination::cycles(50)));
    assert_eq!(one, two);
}

#[test]
fn evaluation_budget_is_never_exceeded() {
    let p = Zdt::standard(1).unwrap();
    for budget in [1u64, 99, 100, 101, 1234, 5000] {
        let r = run(&Imoabc::default(), &p, 1, Termination::evaluations(budget));
        assert!(
            r.evaluations <= budget,
            "imoabc spent {} of {budget}",
            r.evaluations
        );
        let r = run(&Moabc::default(), &p, 1, Termination::evaluations(budget));
        assert!(
            r.evaluations <= budget,
            "moabc spent {} of {budget}",
            r.evaluations
        );
        let r = run(
            &Abc::default(),
            &Sphere::new(5).unwrap(),
            1,
            Termination::evaluations(budget),
        );
        assert!(
            r.evaluations <= budget,
            "abc spent {} of {budget}",
            r.evaluations
        );
    }
    // A budget that the cycles exhaust exactly is spent to the last evaluation.
    let r = run(&Imoabc::default(), &p, 1, Termination::evaluations(5000));
    assert_eq!(r.evaluations, 5000);
}

#[test]
fn cycle_termination_counts_cycles_and_evaluations() {
    let r = run(
        &Moabc::default(),
        &Zdt::standard(1).unwrap(),
        3,
        Termination::cycles(10),
    );
    assert_eq!(r.cycles, 10);
    // 100 initial + 10 cycles x (100 employed + 100 onlookers) + scouts (none this early).
    assert_eq!(r.evaluations, 100 + 10 * 200);
}

#[test]
fn final_set_is_non_dominated_feasible_and_ranked() {
    for r in [
        run(
            &Imoabc::default(),
            &Zdt::standard(2).unwrap(),
            9,
            Termination::cycles(40),
        ),
        run(
            &Moabc::default(),
            &Zdt::standard(2).unwrap(),
            9,
            Termination::cycles(40),
        ),
    ] {
        assert!(!r.solutions.is_empty());
        assert!(r.solutions.len() <= 100);
        for a in &r.solutions {
            assert!(a.is_feasible());
            for b in &r.solutions {
                assert!(!pareto_dominates(&a.objectives, &b.objectives));
            }
        }
        assert!((r.memberships.iter().sum::<f64>() - 1.0).abs() < 1e-9);
        assert!(
            r.memberships.windows(2).all(|w| w[0] >= w[1]),
            "ordered by membership"
        );
    }
}

#[test]
fn observer_sees_every_cycle_and_can_stop_the_run() {
    let mut seen = Vec::new();
    let mut obs = |rep: &imoabc_core::CycleReport<'_>| {
        seen.push((rep.cycle, rep.evaluations, rep.front.len()));
        if rep.cycle == 5 {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    };
    let r = optimize(
        &Imoabc::default(),
        &Zdt::standard(1).unwrap(),
        &RunOptions::new(1, Termination::cycles(100)),
        Some(&mut obs),
    )
    .unwrap();
    assert_eq!(r.cycles, 5);
    assert_eq!(r.stop_reason, imoabc_core::StopReason::Observer);
    assert_eq!(
        seen.iter().map(|s| s.0).collect::<Vec<_>>(),
        vec![0, 1, 2, 3, 4, 5]
    );
    assert!(seen.windows(2).all(|w| w[0].1 < w[1].1));
}

#[test]
fn bad_configurations_are_errors_not_panics() {
    let p = Zdt::standard(1).unwrap();
    let zero = Imoabc::new(ImoabcConfig {
        colony: 0,
        ..Default::default()
    });
    assert!(matches!(
        optimize(&zero, &p, &RunOptions::new(1, Termination::cycles(1)), None),
        Err(Error::InvalidConfig(_))
    ));
    let mut nan = ImoabcConfig::default();
    nan.archive.neighbourhood_radius = f64::NAN;
    assert!(matches!(
        optimize(
            &Imoabc::new(nan),
            &p,
            &RunOptions::new(1, Termination::cycles(1)),
            None
        ),
        Err(Error::InvalidConfig(_))
    ));
    let no_archive = Moabc::new(MoabcConfig {
        archive_capacity: 0,
        ..Default::default()
    });
    assert!(optimize(
        &no_archive,
        &p,
        &RunOptions::new(1, Termination::cycles(1)),
        None
    )
    .is_err());
    let abc = Abc::new(AbcConfig {
        colony: 1,
        ..Default::default()
    });
    assert!(optimize(
        &abc,
        &Sphere::new(3).unwrap(),
        &RunOptions::new(1, Termination::cycles(1)),
        None
    )
    .is_err());
    let no_termination = Termination {
        max_cycles: None,
        max_evaluations: None,
    };
    assert!(optimize(
        &Imoabc::default(),
        &p,
        &RunOptions::new(1, no_termination),
        None
    )
    .is_err());
}

struct NanBounds;
impl Problem for NanBounds {
    fn dimension(&self) -> usize {
        2
    }
    fn n_objectives(&self) -> usize {
        2
    }
    fn bounds(&self) -> Vec<(f64, f64)> {
        vec![(0.0, 1.0), (f64::NAN, 1.0)]
    }
    fn evaluate(&self, x: &[f64], f: &mut [f64]) -> f64 {
        f[0] = x[0];
        f[1] = x[1];
        0.0
    }
}

#[test]
fn nan_bounds_are_an_error() {
    let r = optimize(
        &Imoabc::default(),
        &NanBounds,
        &RunOptions::new(1, Termination::cycles(1)),
        None,
    );
    assert!(matches!(r, Err(Error::InvalidProblem(_))), "{r:?}");
}

/// A constrained bi-objective problem: minimise (x, y) on [0,1]^2 subject to x + y >= 1;
/// the true front is the segment x + y = 1.
struct Halfplane;
impl Problem for Halfplane {
    fn dimension(&self) -> usize {
        2
    }
    fn n_objectives(&self) -> usize {
        2
    }
    fn bounds(&self) -> Vec<(f64, f64)> {
        vec![(0.0, 1.0); 2]
    }
    fn evaluate(&self, x: &[f64], f: &mut [f64]) -> f64 {
        f[0] = x[0];
        f[1] = x[1];
        (1.0 - x[0] - x[1]).max(0.0)
    }
}

#[test]
fn constrained_front_is_found_feasible() {
    // Equal budgets: 20,000 evaluations (100 cycles of a colony of 100).
    for r in [
        run(
            &Imoabc::default(),
            &Halfplane,
            2,
            Termination::evaluations(20_000),
        ),
        run(
            &Moabc::default(),
            &Halfplane,
            2,
            Termination::evaluations(20_000),
        ),
    ] {
        assert!(r.solutions.len() > 20);
        for s in &r.solutions {
            assert!(s.objectives[0] + s.objectives[1] >= 1.0 - 1e-12);
            assert!(
                s.objectives[0] + s.objectives[1] < 1.05,
                "{:?}",
                s.objectives
            );
        }
    }
}

#[test]
fn abc_minimises_sphere_and_rastrigin() {
    let r = run(
        &Abc::default(),
        &Sphere::new(10).unwrap(),
        1,
        Termination::evaluations(60_000),
    );
    assert_eq!(r.solutions.len(), 1);
    assert!(
        r.solutions[0].objectives[0] < 1e-6,
        "sphere: {}",
        r.solutions[0].objectives[0]
    );
    let r = run(
        &Abc::default(),
        &Rastrigin::new(5).unwrap(),
        1,
        Termination::evaluations(60_000),
    );
    assert!(
        r.solutions[0].objectives[0] < 1.0,
        "rastrigin: {}",
        r.solutions[0].objectives[0]
    );
}

fn zdt1_igd<A: Algorithm>(a: &A, seed: u64) -> f64 {
    let p = Zdt::standard(1).unwrap();
    let r = optimize(
        a,
        &p,
        &RunOptions::new(seed, Termination::evaluations(50_000)),
        None,
    )
    .unwrap();
    igd(&p.pareto_front(1000), &r.objectives())
}

#[test]
fn imoabc_converges_on_zdt1() {
    let v = zdt1_igd(&Imoabc::default(), 11);
    assert!(v < IMOABC_ZDT1_IGD, "IMOABC ZDT1 IGD {v}");
}

#[test]
fn moabc_converges_on_zdt1() {
    let v = zdt1_igd(&Moabc::default(), 11);
    assert!(v < MOABC_ZDT1_IGD, "MOABC ZDT1 IGD {v}");
}

/// Thresholds set from measurement with margin: over seeds 11..15 at 50,000 evaluations
/// IMOABC (default readings: keep-source greedy, rank/crowding onlookers) measured
/// 8.3e-3..1.14e-2 and MOABC 1.15e-2..1.60e-2 (`imoabc uf --problem zdt1 --runs 5
/// --seed 11 --evaluations 50000`).
const IMOABC_ZDT1_IGD: f64 = 0.02;
const MOABC_ZDT1_IGD: f64 = 0.025;

#[test]
fn imoabc_readings_are_selectable_by_name_and_the_paper_one_runs() {
    use imoabc_core::algorithms::ImoabcReading;
    for r in ImoabcReading::ALL {
        assert_eq!(r.name().parse::<ImoabcReading>().unwrap(), r);
        let a = Imoabc::new(r.config());
        let p = Zdt::standard(1).unwrap();
        let out = run(&a, &p, 3, Termination::evaluations(3000));
        assert!(out.evaluations <= 3000 && !out.solutions.is_empty(), "{r}");
    }
    assert_eq!(ImoabcConfig::default(), ImoabcReading::Anytime.config());
    assert_eq!(ImoabcReading::OneCoordinate.config().colony, 100);
    assert!("nonsense".parse::<ImoabcReading>().is_err());
}

#[test]
fn the_anytime_default_beats_the_one_coordinate_reading_on_a_small_budget() {
    use imoabc_core::algorithms::ImoabcReading;
    let p = Zdt::standard(1).unwrap();
    let front = p.pareto_front(500);
    let score = |r: ImoabcReading| {
        (0..3)
            .map(|s| {
                let out = run(
                    &Imoabc::new(r.config()),
                    &p,
                    21 + s,
                    Termination::evaluations(30_000),
                );
                igd(&front, &out.objectives())
            })
            .sum::<f64>()
            / 3.0
    };
    let (anytime, one) = (
        score(ImoabcReading::Anytime),
        score(ImoabcReading::OneCoordinate),
    );
    assert!(
        anytime < 0.5 * one,
        "anytime {anytime} vs one-coordinate {one}"
    );
}
