//! The colony's run moves ([`RunMoves`]), observed through the points it evaluates.

use crate::algorithms::operators::RunTaper;
use crate::algorithms::{Imoabc, ImoabcConfig, RunMoves};
use crate::{optimize, Problem, RunOptions, Termination};
use std::sync::Mutex;

const D: usize = 21;

/// Records every point it evaluates, in order (runs are sequential); objectives
/// `(m, 1 − m)` for the mean `m` of the coordinates, so no point dominates another.
#[derive(Default)]
struct Recording {
    seen: Mutex<Vec<Vec<f64>>>,
}

impl Problem for Recording {
    fn dimension(&self) -> usize {
        D
    }
    fn n_objectives(&self) -> usize {
        2
    }
    fn bounds(&self) -> Vec<(f64, f64)> {
        vec![(0.0, 1.0); D]
    }
    fn evaluate(&self, x: &[f64], objectives: &mut [f64]) -> f64 {
        self.seen.lock().unwrap().push(x.to_vec());
        let m = x.iter().sum::<f64>() / x.len() as f64;
        objectives[0] = m;
        objectives[1] = 1.0 - m;
        0.0
    }
}

/// The points evaluated by `cycles` sequential cycles of IMOABC with `config`.
fn evaluated(config: ImoabcConfig, seed: u64, cycles: usize) -> Vec<Vec<f64>> {
    let problem = Recording::default();
    let options = RunOptions {
        seed,
        termination: Termination::cycles(cycles),
        parallel: false,
    };
    optimize(&Imoabc::new(config), &problem, &options, None).unwrap();
    problem.seen.into_inner().unwrap()
}

fn runs(employed: f64, onlooker: f64, taper: RunTaper) -> RunMoves {
    RunMoves {
        employed,
        onlooker,
        longest: 0.5,
        first: 1,
        taper,
    }
}

/// The coordinates where `a` and `b` differ.
fn differing(a: &[f64], b: &[f64]) -> Vec<usize> {
    (0..a.len()).filter(|&j| a[j] != b[j]).collect()
}

/// `true` when the differing coordinates lie in one stretch of at most 10 (half of the 20
/// ordered coordinates) that leaves coordinate 0 alone.
fn one_short_run(changed: &[usize]) -> bool {
    match (changed.first(), changed.last()) {
        (Some(&lo), Some(&hi)) => lo >= 1 && hi - lo < 10,
        _ => true,
    }
}

#[test]
fn every_move_on_a_run_changes_one_stretch_after_the_first_coordinate() {
    for taper in [RunTaper::Flat, RunTaper::Cosine] {
        for config in [ImoabcConfig::anytime(), ImoabcConfig::coupled_archive()] {
            let config = ImoabcConfig {
                run_moves: Some(runs(1.0, 1.0, taper)),
                ..config
            };
            let sn = config.colony;
            let seen = evaluated(config.clone(), 4, 1);
            let (initial, rest) = seen.split_at(sn);
            let (employed, onlookers) = rest.split_at(sn);
            let mut lengths = std::collections::BTreeSet::new();
            for (c, v) in employed.iter().enumerate() {
                let changed = differing(v, &initial[c]);
                assert!(one_short_run(&changed), "employed {c}: {changed:?}");
                lengths.insert(changed.len());
            }
            assert!(lengths.len() > 3, "run lengths vary: {lengths:?}");
            // An onlooker starts from a source or an archive member: one of the points
            // evaluated before it.
            for (c, v) in onlookers.iter().enumerate() {
                let base = initial.iter().chain(employed).any(|b| {
                    let changed = differing(v, b);
                    !changed.is_empty() && one_short_run(&changed)
                });
                assert!(base, "onlooker {c} changes more than one run");
            }
        }
    }
}

#[test]
fn run_moves_that_never_happen_draw_nothing() {
    for config in [
        ImoabcConfig::anytime(),
        ImoabcConfig::one_coordinate(),
        ImoabcConfig::coupled_archive(),
    ] {
        let off = evaluated(config.clone(), 2, 5);
        let never = ImoabcConfig {
            run_moves: Some(runs(0.0, 0.0, RunTaper::Flat)),
            ..config.clone()
        };
        assert_eq!(evaluated(never, 2, 5), off);
        let on = ImoabcConfig {
            run_moves: Some(runs(0.5, 0.5, RunTaper::Flat)),
            ..config
        };
        assert_ne!(evaluated(on, 2, 5), off);
    }
}

#[test]
fn run_moves_are_validated() {
    let bad = |r: RunMoves| {
        Imoabc::new(ImoabcConfig {
            run_moves: Some(r),
            ..ImoabcConfig::default()
        })
    };
    let options = RunOptions::new(1, Termination::cycles(1));
    let ok = runs(0.5, 0.5, RunTaper::Flat);
    assert!(optimize(&bad(ok), &Recording::default(), &options, None).is_ok());
    for r in [
        RunMoves {
            employed: 1.5,
            ..ok
        },
        RunMoves {
            onlooker: -0.1,
            ..ok
        },
        RunMoves { longest: 0.0, ..ok },
        RunMoves { longest: 1.5, ..ok },
    ] {
        let err = optimize(&bad(r), &Recording::default(), &options, None).unwrap_err();
        assert!(err.to_string().contains("run moves"), "{err}");
    }
}
