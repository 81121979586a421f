//! MOFA, the multi-objective firefly algorithm (Yang 2013, "Multiobjective firefly
//! algorithm for continuous optimization", Engineering with Computers 29), with Deb's
//! constrained dominance and the shared crowding-truncated [`Archive`].
//!
//! One cycle is synchronous: every firefly moves with respect to the swarm as it was at
//! the start of the cycle (random numbers drawn in firefly order on the driver's thread,
//! then one parallel evaluation). Firefly `i`:
//! - moves in turn towards every firefly `j` that dominates it:
//!   `x_i += beta0 exp(−gamma r²) (x_j − x_i)`, with `r` the distance between the
//!   current `x_i` and `x_j` divided by the box diagonal (so that `gamma` is
//!   scale-free, as in Yarpiz's FA);
//! - when no firefly dominates it, moves the same way towards a uniformly drawn archive
//!   member (our documented reading of Yang's "move towards the current best");
//! - then takes one random step `alpha_t (U(0,1) − 0.5) (hi_j − lo_j)` per coordinate,
//!   with `alpha_t = alpha · alpha_damp^t` after `t` cycles, and is clamped to the box;
//! - with probability `mu`, one random coordinate is then redrawn uniformly in
//!   `x_j ± mu (hi_j − lo_j)` (clipped to the box) — our reading of Table 1's `mu`, the
//!   Yarpiz-style mutation of MOPSO.
//!
//! Moves are unconditional (no greedy selection), and every new firefly is offered to
//! the archive. Note that with Table 1's `alpha_damp = 0.9` the random walk has all but
//! vanished after ~50 cycles, after which only the mutation explores: MOFA then stalls
//! early (on ZDT1 a slower damping such as 0.995 converges much further).

use super::checks::{check_non_negative, check_probability};
use crate::driver::{Algorithm, Context};
use crate::error::{Error, Result};
use crate::pareto::archive::{Archive, ArchiveConfig};
use crate::pareto::dominance::constrained_dominates;
use crate::problem::Problem;
use crate::solution::Solution;
use rand::RngExt;
use serde::{Deserialize, Serialize};

/// Configuration of [`Mofa`]. `Default`: 100 fireflies, archive 100, gamma = 2,
/// beta0 = 1, alpha = 0.1, alpha_damp = 0.9, mu = 0.1 (paper Table 1).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MofaConfig {
    /// Number of fireflies.
    pub swarm: usize,
    /// Capacity of the archive (crowding truncation beyond it).
    pub archive_capacity: usize,
    /// Light absorption coefficient gamma.
    pub gamma: f64,
    /// Attractiveness at distance 0, beta0.
    pub beta0: f64,
    /// Initial random-walk step alpha (relative to each variable's range).
    pub alpha: f64,
    /// Factor applied to alpha after every cycle.
    pub alpha_damp: f64,
    /// Mutation probability (and relative width) mu.
    pub mutation_rate: f64,
}

impl Default for MofaConfig {
    fn default() -> Self {
        Self {
            swarm: 100,
            archive_capacity: 100,
            gamma: 2.0,
            beta0: 1.0,
            alpha: 0.1,
            alpha_damp: 0.9,
            mutation_rate: 0.1,
        }
    }
}

impl MofaConfig {
    /// Checks the swarm and archive (positive), gamma, beta0 and alpha (finite, `>= 0`),
    /// alpha_damp and mu (in `[0, 1]`).
    pub fn validate(&self) -> Result<()> {
        if self.swarm == 0 {
            return Err(Error::InvalidConfig("MOFA swarm must be positive".into()));
        }
        ArchiveConfig::with_capacity(self.archive_capacity).validate()?;
        check_non_negative("MOFA gamma", self.gamma)?;
        check_non_negative("MOFA beta0", self.beta0)?;
        check_non_negative("MOFA alpha", self.alpha)?;
        check_probability("MOFA alpha_damp", self.alpha_damp)?;
        check_probability("MOFA mutation rate mu", self.mutation_rate)
    }
}

/// Multi-objective firefly algorithm (Yang 2013).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Mofa {
    /// The configuration.
    pub config: MofaConfig,
}

impl Mofa {
    /// A MOFA with the given configuration.
    pub fn new(config: MofaConfig) -> Self {
        Self { config }
    }
}

/// The swarm of [`Mofa`] and its archive.
#[derive(Clone, Debug)]
pub struct MofaState {
    fireflies: Vec<Solution>,
    archive: Archive,
    alpha: f64,
}

impl MofaState {
    /// The archive.
    pub fn archive(&self) -> &Archive {
        &self.archive
    }

    /// The current fireflies.
    pub fn fireflies(&self) -> &[Solution] {
        &self.fireflies
    }
}

impl Algorithm for Mofa {
    type State = MofaState;

    fn name(&self) -> &'static str {
        "mofa"
    }

    fn population(&self) -> usize {
        self.config.swarm
    }

    fn validate(&self) -> Result<()> {
        self.config.validate()
    }

    fn initialize<P: Problem + ?Sized>(&self, ctx: &mut Context<'_, P>) -> Result<MofaState> {
        let fireflies = ctx.random_evaluated(self.config.swarm)?;
        let mut archive = Archive::new(ArchiveConfig::with_capacity(self.config.archive_capacity));
        archive.update(fireflies.iter());
        Ok(MofaState {
            fireflies,
            archive,
            alpha: self.config.alpha,
        })
    }

    fn cycle<P: Problem + ?Sized>(
        &self,
        state: &mut MofaState,
        ctx: &mut Context<'_, P>,
    ) -> Result<()> {
        let c = &self.config;
        let bounds = ctx.bounds().to_vec();
        let n_objectives = ctx.n_objectives();
        let diagonal2: f64 = bounds.iter().map(|(lo, hi)| (hi - lo) * (hi - lo)).sum();
        let scale2 = if diagonal2 > 0.0 { diagonal2 } else { 1.0 };
        let swarm = &state.fireflies;
        let members = state.archive.members();
        // Moves x towards target with attractiveness beta0 exp(-gamma r^2).
        let attract = |y: &mut [f64], target: &[f64]| {
            let r2: f64 = y
                .iter()
                .zip(target)
                .map(|(a, b)| (a - b) * (a - b))
                .sum::<f64>()
                / scale2;
            let beta = c.beta0 * (-c.gamma * r2).exp();
            for (v, t) in y.iter_mut().zip(target) {
                *v += beta * (t - *v);
            }
        };
        let mut batch: Vec<Solution> = Vec::with_capacity(swarm.len());
        for (i, fi) in swarm.iter().enumerate() {
            let mut y = fi.x.clone();
            let mut attracted = false;
            for (j, fj) in swarm.iter().enumerate() {
                if j != i && constrained_dominates(fj, fi) {
                    attract(&mut y, &fj.x);
                    attracted = true;
                }
            }
            if !attracted && !members.is_empty() {
                attract(&mut y, &members[ctx.rng.random_range(0..members.len())].x);
            }
            for (v, &(lo, hi)) in y.iter_mut().zip(&bounds) {
                *v = (*v + state.alpha * (ctx.rng.random::<f64>() - 0.5) * (hi - lo)).clamp(lo, hi);
            }
            if ctx.rng.random::<f64>() < c.mutation_rate {
                let j = ctx.rng.random_range(0..y.len());
                let (lo, hi) = bounds[j];
                let dx = c.mutation_rate * (hi - lo);
                let (a, b) = ((y[j] - dx).max(lo), (y[j] + dx).min(hi));
                y[j] = a + ctx.rng.random::<f64>() * (b - a);
            }
            batch.push(Solution::unevaluated(y, n_objectives));
        }
        let n = ctx.evaluate(&mut batch)?;
        batch.truncate(n);
        state.archive.update(batch.iter());
        for (f, s) in state.fireflies.iter_mut().zip(batch) {
            *f = s;
        }
        state.alpha *= c.alpha_damp;
        Ok(())
    }

    fn front<'s>(&self, state: &'s MofaState) -> &'s [Solution] {
        state.archive.members()
    }
}
