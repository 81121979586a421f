//! The adaptive hypercube grid repository shared by MOPSO (Coello, Pulido & Lechuga
//! 2004) and MOGWO (Mirjalili, Saremi, Mirjalili & Coelho 2016), following their
//! reference MATLAB implementations (Yarpiz `CreateGrid` / `FindGridIndex` /
//! `SelectLeader` / `DeleteOneRepMemebr`; Mirjalili's `CreateHypercubes` /
//! `GetGridIndex` / `SelectLeader` / `DeleteFromRep`), plus the run-progress helper their
//! annealing schedules use.
//!
//! The objective space spanned by the repository, inflated by `inflation` (alpha) times
//! its extent on every side, is cut into `divisions` (nGrid) equal slices per objective,
//! with one open cell below and one above (nGrid + 2 cells per objective). Leaders are
//! drawn by a roulette over the occupied cells with weights `exp(−beta · count)` (sparse
//! cells preferred), then uniformly inside the chosen cell; when the repository overflows,
//! members are deleted one at a time by a roulette with weights `exp(gamma · count)`
//! (crowded cells first).

use super::checks::check_non_negative;
use crate::driver::{Context, Rng};
use crate::error::{Error, Result};
use crate::pareto::dominance::{constrained_dominance, may_join, Dominance};
use crate::problem::Problem;
use crate::solution::Solution;
use rand::RngExt;
use serde::{Deserialize, Serialize};

use super::operators::roulette;

/// Size, grid and selection pressures of a [`GridArchive`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GridArchiveConfig {
    /// Maximum number of members kept (nRep).
    pub capacity: usize,
    /// Grid divisions per objective (nGrid).
    pub divisions: usize,
    /// Grid inflation rate alpha: the grid spans the repository's extremes widened by
    /// `inflation` times their extent on every side.
    pub inflation: f64,
    /// Leader selection pressure beta: a cell holding `n` members is chosen with weight
    /// `exp(−beta · n)`.
    pub leader_pressure: f64,
    /// Deletion selection pressure gamma: a cell holding `n` members loses a member with
    /// weight `exp(gamma · n)`.
    pub deletion_pressure: f64,
}

impl GridArchiveConfig {
    /// The paper's Table 1 values (alpha = 0.1, beta = 4, gamma = 2) with a repository of
    /// `capacity` members and `divisions` grid divisions.
    pub fn paper(capacity: usize, divisions: usize) -> Self {
        Self {
            capacity,
            divisions,
            inflation: 0.1,
            leader_pressure: 4.0,
            deletion_pressure: 2.0,
        }
    }

    /// Checks that capacity and divisions are positive and the rates finite and `>= 0`.
    pub fn validate(&self) -> Result<()> {
        if self.capacity == 0 {
            return Err(Error::InvalidConfig(
                "repository capacity must be positive".into(),
            ));
        }
        if self.divisions == 0 {
            return Err(Error::InvalidConfig(
                "grid divisions must be positive".into(),
            ));
        }
        check_non_negative("grid inflation alpha", self.inflation)?;
        check_non_negative("leader selection pressure beta", self.leader_pressure)?;
        check_non_negative("deletion selection pressure gamma", self.deletion_pressure)?;
        Ok(())
    }
}

/// A bounded repository of mutually non-dominated solutions (Deb's constrained
/// dominance) with an adaptive hypercube grid over their objectives.
#[derive(Clone, Debug)]
pub struct GridArchive {
    config: GridArchiveConfig,
    members: Vec<Solution>,
    /// Dense cell id of every member (ids ordered lexicographically by grid sub-index).
    cells: Vec<usize>,
    n_cells: usize,
}

impl GridArchive {
    /// An empty repository.
    pub fn new(config: GridArchiveConfig) -> Self {
        Self {
            config,
            members: Vec::with_capacity(config.capacity + 1),
            cells: Vec::new(),
            n_cells: 0,
        }
    }

    /// The configuration.
    pub fn config(&self) -> &GridArchiveConfig {
        &self.config
    }

    /// The members, in insertion order.
    pub fn members(&self) -> &[Solution] {
        &self.members
    }

    /// Number of members.
    pub fn len(&self) -> usize {
        self.members.len()
    }

    /// `true` when the repository holds nothing.
    pub fn is_empty(&self) -> bool {
        self.members.is_empty()
    }

    /// The grid cell id of every member (equal ids = same hypercube).
    pub fn cells(&self) -> &[usize] {
        &self.cells
    }

    /// Offers the candidates (a candidate enters when no member constrained-dominates it
    /// and no member has the same objectives and violation; members it dominates leave),
    /// rebuilds the grid, deletes members from crowded cells down to the capacity and
    /// rebuilds the grid again. Returns how many candidates entered.
    pub fn update<'a>(
        &mut self,
        candidates: impl IntoIterator<Item = &'a Solution>,
        rng: &mut Rng,
    ) -> usize {
        let entered = candidates.into_iter().filter(|c| self.offer(c)).count();
        if entered > 0 {
            self.regrid();
            if self.members.len() > self.config.capacity {
                self.delete_extra(rng);
                self.regrid();
            }
        }
        entered
    }

    fn offer(&mut self, candidate: &Solution) -> bool {
        if !may_join(&self.members, candidate) {
            return false;
        }
        self.members
            .retain(|m| constrained_dominance(candidate, m) != Dominance::First);
        self.members.push(candidate.clone());
        true
    }

    /// Rebuilds the grid over the current members and assigns every member its cell.
    fn regrid(&mut self) {
        let n = self.members.len();
        self.cells.clear();
        self.n_cells = 0;
        if n == 0 {
            return;
        }
        let m = self.members[0].objectives.len();
        let divisions = self.config.divisions;
        let mut sub = vec![0usize; n * m];
        for k in 0..m {
            let (lo, hi) = self
                .members
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), s| {
                    (lo.min(s.objectives[k]), hi.max(s.objectives[k]))
                });
            let extent = hi - lo;
            let (a, b) = (
                lo - self.config.inflation * extent,
                hi + self.config.inflation * extent,
            );
            let boundary = |j: usize| {
                if j == divisions {
                    b
                } else {
                    a + j as f64 * (b - a) / divisions as f64
                }
            };
            for (i, s) in self.members.iter().enumerate() {
                let f = s.objectives[k];
                // The first upper boundary above f; f at or above the last is cell nGrid + 1.
                sub[i * m + k] = (0..=divisions)
                    .find(|&j| f < boundary(j))
                    .unwrap_or(divisions + 1);
            }
        }
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by(|&x, &y| {
            sub[x * m..(x + 1) * m]
                .cmp(&sub[y * m..(y + 1) * m])
                .then(x.cmp(&y))
        });
        self.cells.resize(n, 0);
        let mut id = 0;
        for (w, &i) in order.iter().enumerate() {
            if w > 0 && sub[i * m..(i + 1) * m] != sub[order[w - 1] * m..order[w - 1] * m + m] {
                id += 1;
            }
            self.cells[i] = id;
        }
        self.n_cells = id + 1;
    }

    /// Member counts per cell, leaving out the members listed in `exclude`.
    fn counts(&self, exclude: &[usize]) -> Vec<usize> {
        let mut counts = vec![0usize; self.n_cells];
        for (i, &c) in self.cells.iter().enumerate() {
            if !exclude.contains(&i) {
                counts[c] += 1;
            }
        }
        counts
    }

    /// Draws a leader: a cell by roulette with weights `exp(−beta · count)` over the
    /// occupied cells, then a member of that cell uniformly. Members listed in `exclude`
    /// are left out (counts included). `None` when no member is left to choose.
    pub fn select_leader(&self, exclude: &[usize], rng: &mut Rng) -> Option<usize> {
        let counts = self.counts(exclude);
        let beta = self.config.leader_pressure;
        let cell = pick_cell(
            &counts,
            |n, n_min, _| (-beta * (n - n_min) as f64).exp(),
            rng,
        )?;
        let k = rng.random_range(0..counts[cell]);
        (0..self.members.len())
            .filter(|i| self.cells[*i] == cell && !exclude.contains(i))
            .nth(k)
    }

    /// Deletes members from crowded cells (roulette with weights `exp(gamma · count)`, a
    /// member of the chosen cell uniformly) until the capacity is met. The grid is not
    /// rebuilt between deletions (as in the reference code); counts are.
    fn delete_extra(&mut self, rng: &mut Rng) {
        let mut counts = self.counts(&[]);
        let gamma = self.config.deletion_pressure;
        while self.members.len() > self.config.capacity {
            let Some(cell) = pick_cell(
                &counts,
                |n, _, n_max| (gamma * (n as f64 - n_max as f64)).exp(),
                rng,
            ) else {
                return;
            };
            let k = rng.random_range(0..counts[cell]);
            let Some(victim) = (0..self.members.len())
                .filter(|&i| self.cells[i] == cell)
                .nth(k)
            else {
                return;
            };
            self.members.remove(victim);
            self.cells.remove(victim);
            counts[cell] -= 1;
        }
    }
}

/// Roulette over the occupied cells (in id order) with weight `weight(count, min, max)`;
/// the weights are shifted by the extreme count so that they neither overflow nor vanish.
fn pick_cell(
    counts: &[usize],
    weight: impl Fn(usize, usize, usize) -> f64,
    rng: &mut Rng,
) -> Option<usize> {
    let occupied: Vec<usize> = (0..counts.len()).filter(|&c| counts[c] > 0).collect();
    let n_min = occupied.iter().map(|&c| counts[c]).min()?;
    let n_max = occupied.iter().map(|&c| counts[c]).max()?;
    let weights: Vec<f64> = occupied
        .iter()
        .map(|&c| weight(counts[c], n_min, n_max))
        .collect();
    let total = weights.iter().sum();
    Some(occupied[roulette(&weights, total, rng)])
}

/// The fraction of the run completed before the cycle about to start (`cycles_done`
/// cycles completed so far), for the annealing schedules of MOPSO's mutation and MOGWO's
/// `a`. The driver's cycle budget is not visible to an algorithm, so the horizon is the
/// configuration's `max_cycles_hint` and/or the context's evaluation budget
/// (`evaluations / (evaluations + remaining)`); with both, the one further along wins
/// (the run stops at whichever comes first). `None` without either. Clamped to `[0, 1]`.
pub fn run_progress<P: Problem + ?Sized>(
    cycles_done: usize,
    max_cycles_hint: Option<usize>,
    ctx: &Context<'_, P>,
) -> Option<f64> {
    let by_cycles = max_cycles_hint.map(|t| cycles_done as f64 / t.max(1) as f64);
    let by_evaluations = (ctx.remaining() != u64::MAX).then(|| {
        let spent = ctx.evaluations() as f64;
        spent / (spent + ctx.remaining() as f64)
    });
    let p = match (by_cycles, by_evaluations) {
        (Some(a), Some(b)) => a.max(b),
        (a, b) => a.or(b)?,
    };
    Some(p.clamp(0.0, 1.0))
}

/// The error an annealed algorithm gives when it has no horizon for its schedule.
pub(crate) fn no_horizon(name: &str) -> Error {
    Error::InvalidConfig(format!(
        "{name} anneals over the run: set max_cycles_hint or give an evaluation budget"
    ))
}

/// The start of an annealed grid-archive algorithm (MOPSO, MOGWO) named `name`: its
/// horizon checked ([`no_horizon`] without one), `n` evaluated random solutions, and the
/// grid archive of them.
pub(crate) fn annealed_start<P: Problem + ?Sized>(
    name: &str,
    max_cycles_hint: Option<usize>,
    n: usize,
    archive: GridArchiveConfig,
    ctx: &mut Context<'_, P>,
) -> Result<(Vec<Solution>, GridArchive)> {
    if run_progress(0, max_cycles_hint, ctx).is_none() {
        return Err(no_horizon(name));
    }
    let population = ctx.random_evaluated(n)?;
    let mut grid = GridArchive::new(archive);
    grid.update(population.iter(), &mut ctx.rng);
    Ok((population, grid))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pareto::dominance::constrained_dominates;
    use rand::SeedableRng;

    fn sol(f: [f64; 2]) -> Solution {
        Solution {
            x: f.to_vec(),
            objectives: f.to_vec(),
            violation: 0.0,
        }
    }

    #[test]
    fn keeps_capacity_and_non_dominance() {
        let mut rng = Rng::seed_from_u64(5);
        let mut a = GridArchive::new(GridArchiveConfig::paper(10, 7));
        for round in 0..20 {
            let batch: Vec<Solution> = (0..15)
                .map(|_| {
                    let x: f64 = rng.random();
                    let noise: f64 = rng.random::<f64>() * 0.3 / (1.0 + round as f64);
                    sol([x, 1.0 - x.sqrt() + noise])
                })
                .collect();
            a.update(batch.iter(), &mut rng);
            assert!(a.len() <= 10);
            assert_eq!(a.cells().len(), a.len());
            for p in a.members() {
                for q in a.members() {
                    assert!(!constrained_dominates(p, q));
                }
            }
        }
    }

    #[test]
    fn leader_prefers_sparse_cells() {
        let mut rng = Rng::seed_from_u64(1);
        let mut a = GridArchive::new(GridArchiveConfig::paper(100, 7));
        // One isolated point and a tight cluster of ten.
        let mut pts = vec![sol([0.0, 1.0])];
        pts.extend((0..10).map(|i| sol([0.9 + 0.001 * i as f64, 0.1 - 0.001 * i as f64])));
        a.update(pts.iter(), &mut rng);
        let isolated = a
            .members()
            .iter()
            .position(|s| s.objectives[0] == 0.0)
            .unwrap();
        let hits = (0..1000)
            .filter(|_| a.select_leader(&[], &mut rng) == Some(isolated))
            .count();
        assert!(hits > 900, "isolated member chosen {hits} times of 1000");
        assert_eq!(
            a.select_leader(&(0..11).collect::<Vec<_>>(), &mut rng),
            None
        );
    }

    struct Two;
    impl Problem for Two {
        fn dimension(&self) -> usize {
            1
        }
        fn n_objectives(&self) -> usize {
            2
        }
        fn bounds(&self) -> Vec<(f64, f64)> {
            vec![(0.0, 1.0)]
        }
        fn evaluate(&self, x: &[f64], f: &mut [f64]) -> f64 {
            f[0] = x[0];
            f[1] = 1.0 - x[0];
            0.0
        }
    }

    #[test]
    fn progress_follows_the_nearer_horizon() {
        use crate::driver::{RunOptions, Termination};
        let mut ctx =
            Context::new(&Two, &RunOptions::new(0, Termination::evaluations(100))).unwrap();
        let mut batch = vec![ctx.random_solution(); 25];
        ctx.evaluate(&mut batch).unwrap();
        assert_eq!(run_progress(0, None, &ctx), Some(0.25));
        assert_eq!(run_progress(5, Some(10), &ctx), Some(0.5));
        assert_eq!(run_progress(1, Some(10), &ctx), Some(0.25));
        assert_eq!(run_progress(20, Some(10), &ctx), Some(1.0));
        let ctx = Context::new(&Two, &RunOptions::new(0, Termination::cycles(3))).unwrap();
        assert_eq!(run_progress(0, None, &ctx), None);
        assert_eq!(run_progress(3, Some(4), &ctx), Some(0.75));
    }

    #[test]
    fn invalid_configs() {
        assert!(GridArchiveConfig {
            capacity: 0,
            ..GridArchiveConfig::paper(1, 7)
        }
        .validate()
        .is_err());
        assert!(GridArchiveConfig {
            divisions: 0,
            ..GridArchiveConfig::paper(1, 7)
        }
        .validate()
        .is_err());
        assert!(GridArchiveConfig {
            inflation: f64::NAN,
            ..GridArchiveConfig::paper(1, 7)
        }
        .validate()
        .is_err());
        assert!(GridArchiveConfig {
            leader_pressure: -1.0,
            ..GridArchiveConfig::paper(1, 7)
        }
        .validate()
        .is_err());
        assert!(GridArchiveConfig::paper(100, 7).validate().is_ok());
    }
}
