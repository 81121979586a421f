//! What IMOABC's moves do, observed through the evaluations they ask for.
//!
//! A recording problem keeps every point it evaluates, in order (runs are sequential). Its
//! two objectives are both `x_0` (a chain), so a source's non-dominated rank is its place
//! in the order of `x_0` and a candidate dominates its source exactly when its `x_0` is
//! smaller; or `(m, 1 − m)` for the mean `m` of the coordinates (a trade-off line), where
//! no point dominates another.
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
    /// `true`: `(m, 1 − m)` for the mean `m` of the coordinates (one front: every source
    /// has rank 0, crowding decides, and every move changes the objectives).
    trade_off: bool,
    seen: Mutex<Vec<Vec<f64>>>,
}

impl Recording {
    /// The recording problem on the trade-off line.
    fn trade_off() -> Self {
        Self {
            trade_off: true,
            ..Default::default()
        }
    }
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
            let m = mean(x);
            objectives[0] = m;
            objectives[1] = 1.0 - m;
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

fn mean(x: &[f64]) -> f64 {
    x.iter().sum::<f64>() / x.len() as f64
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
    let mean = mean_over_seeds(|seed| {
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
        onlooker_source_orders(&seen, &sources, |i| {
            sources.iter().filter(|s| s[0] < sources[i][0]).count()
        })
    });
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

/// The mean of all `orders(seed)` for the seeds 0 to 5.
fn mean_over_seeds(orders: impl FnMut(u64) -> Vec<f64>) -> f64 {
    let all: Vec<f64> = (0..6).flat_map(orders).collect();
    all.iter().sum::<f64>() / all.len() as f64
}

/// For each onlooker candidate of a cycle's record `seen` (sources, employed candidates,
/// onlooker candidates), how many of the `sources` beat the source it was made from
/// (`beaten(i)` for source `i`), as a fraction of the other sources.
fn onlooker_source_orders(
    seen: &[Vec<f64>],
    sources: &[&Vec<f64>],
    beaten: impl Fn(usize) -> usize,
) -> Vec<f64> {
    let sn = sources.len();
    seen[2 * sn..3 * sn]
        .iter()
        .map(|onlooker| beaten(source_of(sources, onlooker)) as f64 / (sn - 1) as f64)
        .collect()
}

#[test]
fn onlookers_prefer_less_crowded_sources_of_equal_rank() {
    let config = ImoabcConfig::one_coordinate();
    let sn = config.colony;
    let mean = mean_over_seeds(|seed| {
        let problem = Recording::trade_off();
        let seen = cycle_on(problem, config.clone(), seed);
        // No candidate dominates a source on the line (m, 1 − m): the sources stay.
        let sources: Vec<&Vec<f64>> = seen[..sn].iter().collect();
        // Crowding distance along m (both objectives give the same gaps); the two ends
        // are infinite.
        let m: Vec<f64> = sources.iter().map(|s| mean(s)).collect();
        let mut by_m: Vec<usize> = (0..sn).collect();
        by_m.sort_by(|&a, &b| m[a].total_cmp(&m[b]));
        let mut crowding = vec![f64::INFINITY; sn];
        for w in by_m.windows(3) {
            crowding[w[1]] = m[w[2]] - m[w[0]];
        }
        onlooker_source_orders(&seen, &sources, |i| {
            crowding.iter().filter(|&&c| c > crowding[i]).count()
        })
    });
    // Tournament winners: about 1/3 (measured 0.355; uniform picks, 0.53): 600 picks, sd
    // about 0.012.
    assert!(
        (0.28..0.40).contains(&mean),
        "mean normalised crowding order of the onlookers' sources {mean}"
    );
}

/// Eq. 13's `r3 (x_a − x_b)` term draws two different sources. On the chain problem the
/// archive holds one member, the best source, so x_gbest is known; were a = b, every
/// moved coordinate would land between the source's value and the guide's (a convex
/// combination). With two different sources many land outside.
#[test]
fn eq13_differences_two_different_sources() {
    let config = ImoabcConfig {
        global_rate: 1.0,
        employed_schedule: None,
        ..ImoabcConfig::one_coordinate()
    };
    let sn = config.colony;
    let (mut outside, mut moved) = (0usize, 0usize);
    for seed in 0..3 {
        let seen = first_cycle(config.clone(), seed);
        let guide = (0..sn)
            .min_by(|&a, &b| seen[a][0].total_cmp(&seen[b][0]))
            .unwrap();
        for c in 0..sn {
            let (x, v, g) = (&seen[c], &seen[sn + c], &seen[guide]);
            for j in 0..D {
                if v[j] == x[j] || v[j] <= 0.0 || v[j] >= 1.0 {
                    continue; // unmoved or clamped
                }
                moved += 1;
                let (lo, hi) = (x[j].min(g[j]), x[j].max(g[j]));
                if v[j] < lo - 1e-12 || v[j] > hi + 1e-12 {
                    outside += 1;
                }
            }
        }
    }
    let share = outside as f64 / moved as f64;
    assert!(
        share > 0.3,
        "{outside} of {moved} moved coordinates outside [x, x_gbest]"
    );
}

/// `IncomparableRule::AcceptIfArchived`: a candidate that enters the archive replaces its
/// source even when neither dominates. On the trade-off line every candidate enters, so
/// every onlooker works on an employed bee's candidate; with `KeepSource` none does.
#[test]
fn accept_if_archived_replaces_sources_by_archived_candidates() {
    use imoabc_core::algorithms::IncomparableRule;
    for (rule, expected) in [
        (IncomparableRule::AcceptIfArchived, 1.0),
        (IncomparableRule::KeepSource, 0.0),
    ] {
        let config = ImoabcConfig {
            incomparable: rule,
            archive: imoabc_core::pareto::ArchiveConfig::with_capacity(1000),
            ..ImoabcConfig::one_coordinate()
        };
        let sn = config.colony;
        let problem = Recording::trade_off();
        let seen = cycle_on(problem, config, 3);
        let employed: Vec<&Vec<f64>> = seen[sn..2 * sn].iter().collect();
        let from_candidates = seen[2 * sn..3 * sn]
            .iter()
            .filter(|o| employed.iter().any(|e| differing(e, o) <= 1))
            .count();
        let share = from_candidates as f64 / sn as f64;
        assert!((share - expected).abs() < 0.05, "{rule:?}: {share}");
    }
}

/// Line scouts (`ImoabcConfig::scout_line`): an abandoned source restarts at
/// `x_g + φ (x_g − x_h)` for two archive members and `φ ∈ [−1, 1]` with that probability,
/// and at a uniform random point (eq. 1) otherwise. On the trade-off line no source ever
/// improves, so with limit 2 scouts fire every cycle; they are the evaluations of a
/// cycle after its 2·SN employed and onlooker moves. Until the first scout the runs draw
/// the same numbers whatever the probability, so the first scouting cycle abandons the
/// same number of sources with line scouts as with the tested eq.-1 rule
/// (`FoodSources::scouts`, `scouts.rs`): those past the limit.
#[test]
fn line_scouts_restart_on_lines_through_archive_members() {
    let mut first_scouting = Vec::new();
    for (p, lo, hi) in [(1.0, 1.0, 1.0), (0.0, 0.0, 0.0), (0.5, 0.3, 0.7)] {
        let config = ImoabcConfig {
            colony: 10,
            limit: 2,
            scout_line: p,
            ..ImoabcConfig::one_coordinate()
        };
        let sn = config.colony;
        let problem = Recording::trade_off();
        let mut ends = Vec::new();
        let mut watch = |r: &imoabc_core::CycleReport<'_>| {
            ends.push(r.evaluations as usize);
            std::ops::ControlFlow::Continue(())
        };
        let options = RunOptions {
            seed: 11,
            termination: Termination::cycles(12),
            parallel: false,
        };
        optimize(&Imoabc::new(config), &problem, &options, Some(&mut watch)).unwrap();
        let seen = problem.seen.into_inner().unwrap();
        let (mut on_line, mut scouts) = (0usize, 0usize);
        let per_cycle: Vec<usize> = ends.windows(2).map(|w| w[1] - w[0] - 2 * sn).collect();
        first_scouting.push(per_cycle.iter().copied().enumerate().find(|c| c.1 > 0));
        for w in ends.windows(2) {
            for s in (w[0] + 2 * sn)..w[1] {
                scouts += 1;
                if on_a_line(&seen[s], &seen[..w[0] + 2 * sn]) {
                    on_line += 1;
                }
            }
        }
        assert!(scouts >= 20, "only {scouts} scouts");
        let share = on_line as f64 / scouts as f64;
        assert!(
            (lo..=hi).contains(&share),
            "scout_line {p}: {on_line} of {scouts} scouts on a line"
        );
    }
    assert!(first_scouting[0].is_some());
    assert!(
        first_scouting.iter().all(|f| *f == first_scouting[0]),
        "{first_scouting:?}"
    );
}

/// Whether `x = a + φ (a − b)` for some `a ≠ b` of `earlier` and `φ ∈ [−1, 1]`, on
/// every coordinate strictly inside the bounds (the others may have been clamped).
fn on_a_line(x: &[f64], earlier: &[Vec<f64>]) -> bool {
    let inside: Vec<usize> = (0..D).filter(|&j| x[j] > 0.0 && x[j] < 1.0).collect();
    assert!(inside.len() >= 2, "too few coordinates inside the bounds");
    earlier.iter().any(|a| {
        earlier.iter().any(|b| {
            // φ from the coordinate where a and b differ most, checked on the others.
            let &j0 = inside
                .iter()
                .max_by(|&&i, &&j| (a[i] - b[i]).abs().total_cmp(&(a[j] - b[j]).abs()))
                .unwrap();
            let step = a[j0] - b[j0];
            if step.abs() < 1e-6 {
                return false;
            }
            let phi = (x[j0] - a[j0]) / step;
            (-1.0 - 1e-9..=1.0 + 1e-9).contains(&phi)
                && inside
                    .iter()
                    .all(|&j| (x[j] - (a[j] + phi * (a[j] - b[j]))).abs() < 1e-9)
        })
    })
}

/// The mean |m(v) − m(x)| of the first cycle's employed moves on the trade-off line, with
/// eq. 13 on every coordinate and the nearest-member guide taken with probability `near`.
/// Eq. 13's guide term r2 (x_gbest − x) moves m by r2 (m_g − m_x): little for the member
/// next to the source on the front, much for the crowding tournament's, which favours the
/// front's two ends (infinite crowding distance).
fn mean_employed_shift(near: f64) -> f64 {
    let config = ImoabcConfig {
        global_rate: 1.0,
        employed_schedule: None,
        employed_near: near,
        employed_near_schedule: None,
        ..ImoabcConfig::one_coordinate()
    };
    let sn = config.colony;
    let seeds = 5;
    let mut total = 0.0;
    for seed in 0..seeds {
        let seen = cycle_on(Recording::trade_off(), config.clone(), seed);
        for c in 0..sn {
            total += (mean(&seen[sn + c]) - mean(&seen[c])).abs();
        }
    }
    total / (seeds as usize * sn) as f64
}

/// `employed_near` is the probability of the nearest-member guide, not of its complement:
/// the mean shift falls linearly from the tournament's (p = 0) to the nearest guide's
/// (p = 1). Measured (500 moves each): 0.0405, 0.0407, 0.0341, 0.0270, 0.0252 at p = 0,
/// 0.1, 0.5, 0.9, 1; the interpolation gives 0.0390 and 0.0267 at 0.1 and 0.9, and the
/// standard error of each mean is about 0.0013. Drawing the guide with probability 1 − p
/// would put 0.027 at p = 0.1.
#[test]
fn the_nearest_guide_is_taken_with_its_probability() {
    let (never, always) = (mean_employed_shift(0.0), mean_employed_shift(1.0));
    assert!(
        never - always > 0.01,
        "the nearest guide moves no less than the tournament's: {never} at p = 0, {always} at p = 1"
    );
    for p in [0.1, 0.9] {
        let expected = never + p * (always - never);
        let shift = mean_employed_shift(p);
        assert!(
            (shift - expected).abs() < 0.004,
            "p = {p}: mean shift {shift}, expected {expected} between {never} (p = 0) and {always} (p = 1)"
        );
    }
}
