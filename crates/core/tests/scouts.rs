//! Scouts fire: the limit/abandonment rule (paper step 6, Karaboga 2005) of
//! `FoodSources::scouts` and of every bee colony that calls it (ABC, MOABC, IMOABC).
//!
//! The colonies run on an "ageing" problem whose objectives are the evaluation's serial
//! number: every candidate is strictly worse (dominated) than the source it was made
//! from, which was evaluated earlier. No source can improve, so greedy selection never
//! moves one, every employed and onlooker move adds one trial to exactly one source, and
//! a source changes only when a scout re-initialises it (eq. 1). Runs are sequential
//! (`parallel: false`) so the serial numbers, hence the runs, are reproducible.

use imoabc_core::algorithms::colony::FoodSources;
use imoabc_core::algorithms::{Abc, AbcConfig, Imoabc, ImoabcConfig, Moabc, MoabcConfig};
use imoabc_core::{optimize, Algorithm, Context, Problem, RunOptions, Solution, Termination};
use std::sync::atomic::{AtomicU64, Ordering};

/// Objectives = how many evaluations came before this one (in every objective).
struct Ageing {
    dimension: usize,
    objectives: usize,
    serial: AtomicU64,
}

impl Ageing {
    fn new(dimension: usize, objectives: usize) -> Self {
        Self {
            dimension,
            objectives,
            serial: AtomicU64::new(0),
        }
    }
}

impl Problem for Ageing {
    fn dimension(&self) -> usize {
        self.dimension
    }
    fn n_objectives(&self) -> usize {
        self.objectives
    }
    fn bounds(&self) -> Vec<(f64, f64)> {
        vec![(-1.0, 1.0); self.dimension]
    }
    fn evaluate(&self, _x: &[f64], objectives: &mut [f64]) -> f64 {
        let k = self.serial.fetch_add(1, Ordering::Relaxed) as f64;
        objectives.fill(k);
        0.0
    }
}

fn sequential(cycles: usize) -> RunOptions {
    RunOptions {
        seed: 7,
        termination: Termination::cycles(cycles),
        parallel: false,
    }
}

/// The rule itself: exactly the sources whose counter exceeds the limit are abandoned
/// (a counter equal to the limit is not), each replaced by a fresh, evaluated random point
/// with its counter reset; the others are left alone. With `only_worst`, only the
/// source with the largest counter (the first of equals).
#[test]
fn scouts_abandon_exactly_the_sources_past_the_limit() {
    let p = Ageing::new(3, 2);
    let opts = sequential(1);
    let limit = 5;
    let make = |trials: Vec<usize>| FoodSources {
        sources: (0..trials.len())
            .map(|i| Solution {
                x: vec![0.1 * i as f64; 3],
                objectives: vec![-1.0, -1.0],
                violation: 0.0,
            })
            .collect(),
        trials,
    };
    let trials = vec![0, limit, limit + 1, 5 * limit, limit - 1, limit + 1];

    let mut ctx = Context::new(&p, &opts).unwrap();
    let mut food = make(trials.clone());
    let fresh = food.scouts(limit, false, &mut ctx).unwrap();
    assert_eq!(fresh, vec![2, 3, 5]);
    assert_eq!(ctx.evaluations(), 3, "one evaluation per scout");
    for (i, &before) in trials.iter().enumerate() {
        let scouted = fresh.contains(&i);
        let s = &food.sources[i];
        assert_eq!(food.trials[i], if scouted { 0 } else { before }, "{i}");
        assert_eq!(s.x == vec![0.1 * i as f64; 3], !scouted, "{i}: {:?}", s.x);
        assert_eq!(
            s.objectives[0] >= 0.0,
            scouted,
            "{i}: evaluated iff scouted"
        );
        assert!(s.x.iter().all(|v| (-1.0..=1.0).contains(v)), "{:?}", s.x);
    }

    let mut ctx = Context::new(&p, &opts).unwrap();
    let mut food = make(trials.clone());
    assert_eq!(food.scouts(limit, true, &mut ctx).unwrap(), vec![3]);
    let mut food = make(vec![limit + 2, 1, limit + 2]);
    assert_eq!(food.scouts(limit, true, &mut ctx).unwrap(), vec![0]);
    let mut food = make(vec![limit; 4]);
    assert!(food.scouts(limit, false, &mut ctx).unwrap().is_empty());
    assert_eq!(ctx.evaluations(), 2);
}

/// Drives a multi-objective colony cycle by cycle on the ageing problem and returns, per
/// cycle, the indices of the sources that changed.
fn replaced_per_cycle<A>(alg: &A, colony: usize, cycles: usize) -> Vec<Vec<usize>>
where
    A: Algorithm<State = imoabc_core::algorithms::mo_colony::ColonyState>,
{
    let p = Ageing::new(4, 2);
    let opts = sequential(cycles);
    let mut ctx = Context::new(&p, &opts).unwrap();
    let mut st = alg.initialize(&mut ctx).unwrap();
    assert_eq!(st.sources().len(), colony);
    let mut out = Vec::new();
    for _ in 0..cycles {
        let before: Vec<Vec<f64>> = st.sources().iter().map(|s| s.x.clone()).collect();
        alg.cycle(&mut st, &mut ctx).unwrap();
        let changed: Vec<usize> = (0..colony)
            .filter(|&i| st.sources()[i].x != before[i])
            .collect();
        out.push(changed);
    }
    // Every evaluation beyond initialisation and the 2 SN moves per cycle is a scout's,
    // and each scout changed one source: nothing else moves a source here.
    let scouts: usize = out.iter().map(Vec::len).sum();
    assert_eq!(
        ctx.evaluations() as usize,
        colony + 2 * colony * cycles + scouts,
        "{}",
        alg.name()
    );
    out
}

/// Checks that every source is re-initialised within `limit + 1` cycles of its last
/// start (each cycle gives it at least its employed bee's trial) and returns how many
/// scouts fired.
fn assert_every_source_restarts_in_time(
    name: &str,
    replaced: &[Vec<usize>],
    colony: usize,
    limit: usize,
) -> usize {
    let mut started = vec![0usize; colony];
    for (c, changed) in replaced.iter().enumerate() {
        let cycle = c + 1;
        for &i in changed {
            started[i] = cycle;
        }
        for (i, &s) in started.iter().enumerate() {
            assert!(
                cycle - s <= limit,
                "{name}: source {i} unchanged for {} cycles with limit {limit}",
                cycle - s
            );
        }
    }
    replaced.iter().map(Vec::len).sum()
}

#[test]
fn moabc_and_imoabc_scouts_restart_exhausted_sources() {
    let (colony, limit, cycles) = (8, 3, 24);
    let moabc = Moabc::new(MoabcConfig {
        colony,
        limit,
        ..MoabcConfig::default()
    });
    let imoabc = |c: ImoabcConfig| Imoabc::new(ImoabcConfig { colony, limit, ..c });
    let runs = [
        ("moabc", replaced_per_cycle(&moabc, colony, cycles)),
        (
            "imoabc",
            replaced_per_cycle(&imoabc(ImoabcConfig::default()), colony, cycles),
        ),
        (
            "imoabc paper",
            replaced_per_cycle(&imoabc(ImoabcConfig::paper()), colony, cycles),
        ),
    ];
    for (name, replaced) in &runs {
        let scouts = assert_every_source_restarts_in_time(name, replaced, colony, limit);
        // At least one restart per source per limit + 1 cycles.
        assert!(
            scouts >= colony * (cycles / (limit + 1)),
            "{name}: {scouts}"
        );
    }
}

#[test]
fn no_scout_fires_below_the_limit() {
    // A limit no counter can reach in 10 cycles (at most 2 SN trials a cycle): the
    // sources never change, and the run spends exactly SN + 2 SN per cycle.
    let (colony, cycles) = (8, 10);
    let limit = 2 * colony * cycles;
    let moabc = Moabc::new(MoabcConfig {
        colony,
        limit,
        ..MoabcConfig::default()
    });
    let imoabc = Imoabc::new(ImoabcConfig {
        colony,
        limit,
        ..ImoabcConfig::default()
    });
    for replaced in [
        replaced_per_cycle(&moabc, colony, cycles),
        replaced_per_cycle(&imoabc, colony, cycles),
    ] {
        assert!(replaced.iter().all(Vec::is_empty), "{replaced:?}");
    }
}

/// Single-objective ABC abandons only the most exhausted source, once a cycle. From cycle
/// `limit + 1` on some source is always past the limit (at most one restarts per cycle
/// and `colony > limit`), so scouts fire in every one of those cycles; the evaluations
/// beyond SN + 2 SN per cycle are exactly the scouts'.
#[test]
fn abc_scouts_fire_once_a_cycle_past_the_limit() {
    let (colony, cycles) = (10, 20);
    let scouts = |limit: usize| {
        let abc = Abc::new(AbcConfig {
            colony,
            limit,
            dims_per_move: 1,
        });
        let p = Ageing::new(3, 1);
        let r = optimize(&abc, &p, &sequential(cycles), None).unwrap();
        assert_eq!(r.cycles, cycles);
        r.evaluations as usize - colony - 2 * colony * cycles
    };
    let limit = 3;
    let n = scouts(limit);
    assert!((cycles - limit..=cycles).contains(&n), "{n} scouts");
    assert_eq!(scouts(2 * colony * cycles), 0);
}
