//! What IMOABC's moves do, observed through the evaluations they ask for.
//!
//! A recording problem keeps every point it evaluates, in order (runs are sequential). Its
//! two objectives are both `x_0`, so a source's non-dominated rank is its place in the
//! order of `x_0` and a candidate dominates its source exactly when its `x_0` is smaller.
//! The first cycle's evaluations are then: the SN initial sources, the SN employed
//! candidates (candidate c made from source c), the SN onlooker candidates.
//! - **Eq. 13's modification rate**: an employed candidate differs from its source in
//!   the forced coordinate plus each other with probability `rate`, so on average in
//!   `1 + rate (D − 1)` coordinates.
//! - **The onlookers' tournament on (rank, crowding)** (§3.1.2): an onlooker's eq.-2
//!   move changes one coordinate, which identifies its source; the winners of binary
//!   tournaments on rank have a mean normalised rank near 1/3, uniform picks near 1/2.
//!   On a problem whose sources are all mutually non-dominated (one rank), the same holds
//!   for the order of crowding distance, largest first.

use imoabc_core::algorithms::{Imoabc, ImoabcConfig};
use imoabc_core::{optimize, Problem, RunOptions, Termination};
use std::sync::Mutex;

const D: usize = 20;

#[derive(Default)]
struct Recording {
    /// `false`: both objectives are `x_0` (a chain: every source has its own rank);
    /// `true`: `(x_0, 1 − x_0)` (one front: every source has rank 0, crowding decides).
    trade_off: bool,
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
        objectives.fill(x[0]);
        if self.trade_off {
            objectives[1] = 1.0 - x[0];
        }
        0.0
    }
}

/// The points evaluated by one sequential cycle of IMOABC with `config`.
fn first_cycle(config: ImoabcConfig, seed: u64) -> Vec<Vec<f64>> {
    cycle_on(Recording::default(), config, seed)
}

fn cycle_on(problem: Recording, config: ImoabcConfig, seed: u64) -> Vec<Vec<f64>> {
    let options = RunOptions {
        seed,
        termination: Termination::cycles(1),
        parallel: false,
    };
    optimize(&Imoabc::new(config), &problem, &options, None).unwrap();
    problem.seen.into_inner().unwrap()
}

fn differing(a: &[f64], b: &[f64]) -> usize {
    a.iter().zip(b).filter(|(x, y)| x != y).count()
}

fn mean_changed_coordinates(rate: f64) -> f64 {
    let config = ImoabcConfig {
        global_rate: rate,
        employed_schedule: None,
        ..ImoabcConfig::one_coordinate()
    };
    let sn = config.colony;
    let mut total = 0;
    let seeds = 5;
    for seed in 0..seeds {
        let seen = first_cycle(config.clone(), seed);
        for c in 0..sn {
            total += differing(&seen[c], &seen[sn + c]);
        }
    }
    total as f64 / (seeds as usize * sn) as f64
}

#[test]
fn eq13_changes_the_forced_coordinate_and_each_other_with_the_rate() {
    // 500 moves per rate; the standard deviation of the mean is below 0.2 coordinates
    // (measured: 1, 2.79, 10.50, 18.16, 20).
    for rate in [0.0, 0.1, 0.5, 0.9, 1.0] {
        let expected = 1.0 + rate * (D - 1) as f64;
        let mean = mean_changed_coordinates(rate);
        assert!(
            (mean - expected).abs() < 0.8,
            "rate {rate}: {mean} coordinates changed on average, expected {expected}"
        );
    }
}

#[test]
fn onlookers_prefer_sources_of_low_rank() {
    let config = ImoabcConfig::one_coordinate();
    let sn = config.colony;
    let (mut rank_sum, mut picks) = (0.0, 0usize);
    for seed in 0..6 {
        let seen = first_cycle(config.clone(), seed);
        // The sources after the employed phase's greedy selection.
        let sources: Vec<&Vec<f64>> = (0..sn)
            .map(|c| {
                let (old, new) = (&seen[c], &seen[sn + c]);
                if new[0] < old[0] {
                    new
                } else {
                    old
                }
            })
            .collect();
        for onlooker in &seen[2 * sn..3 * sn] {
            let source = source_of(&sources, onlooker);
            let rank = sources.iter().filter(|s| s[0] < sources[source][0]).count();
            rank_sum += rank as f64 / (sn - 1) as f64;
            picks += 1;
        }
    }
    let mean = rank_sum / picks as f64;
    // Tournament winners: about 1/3 (measured 0.336; uniform picks, 0.493). 600 picks give a
    // standard deviation of about 0.012.
    assert!(
        (0.28..0.40).contains(&mean),
        "mean normalised rank of the onlookers' sources {mean}"
    );
}

/// The index of the source an onlooker's candidate was made from (it differs from it in
/// one coordinate).
fn source_of(sources: &[&Vec<f64>], onlooker: &[f64]) -> usize {
    sources
        .iter()
        .position(|s| differing(s, onlooker) <= 1)
        .expect("an onlooker's candidate differs from its source in one coordinate")
}

#[test]
fn onlookers_prefer_less_crowded_sources_of_equal_rank() {
    let config = ImoabcConfig::one_coordinate();
    let sn = config.colony;
    let (mut order_sum, mut picks) = (0.0, 0usize);
    for seed in 0..6 {
        let problem = Recording {
            trade_off: true,
            ..Default::default()
        };
        let seen = cycle_on(problem, config.clone(), seed);
        // No candidate dominates a source on the line (x, 1 − x): the sources stay.
        let sources: Vec<&Vec<f64>> = seen[..sn].iter().collect();
        // Crowding distance along x_0 (both objectives give the same gaps); the two ends
        // are infinite.
        let mut by_x: Vec<usize> = (0..sn).collect();
        by_x.sort_by(|&a, &b| sources[a][0].total_cmp(&sources[b][0]));
        let mut crowding = vec![f64::INFINITY; sn];
        for w in by_x.windows(3) {
            crowding[w[1]] = sources[w[2]][0] - sources[w[0]][0];
        }
        for onlooker in &seen[2 * sn..3 * sn] {
            let i = source_of(&sources, onlooker);
            let larger = crowding.iter().filter(|&&c| c > crowding[i]).count();
            order_sum += larger as f64 / (sn - 1) as f64;
            picks += 1;
        }
    }
    let mean = order_sum / picks as f64;
    // Tournament winners: about 1/3 (measured 0.355; uniform picks, 0.53): 600 picks, sd
    // about 0.012.
    assert!(
        (0.28..0.40).contains(&mean),
        "mean normalised crowding order of the onlookers' sources {mean}"
    );
}
