//! MOPSO (Coello Coello, Toscano Pulido & Salazar Lechuga 2004, "Handling multiple
//! objectives with particle swarm optimization", IEEE TEC 8(3)), as in the reference
//! MATLAB implementation (Yarpiz, YPEA121): a repository of non-dominated particles with
//! an adaptive hypercube grid ([`GridArchive`]), leaders drawn by a roulette that favours
//! sparse cells, inertia damping and a shrinking one-coordinate mutation.
//!
//! One cycle, for every particle `i` (all random numbers drawn first, on the driver's
//! thread; then one parallel evaluation):
//! 1. `v = w v + c1 r1 ∘ (pbest − x) + c2 r2 ∘ (leader − x)`, `x = clamp(x + v)`;
//! 2. with probability `pm = (1 − t)^(1/mu)` (`t` = run progress, see
//!    [`run_progress`]) a mutant of the moved `x` is made: one random coordinate redrawn
//!    uniformly in `x_j ± pm (hi_j − lo_j)` (clipped to the box);
//! 3. after evaluation the mutant replaces `x` if it dominates it, or with probability
//!    0.5 if neither dominates the other;
//! 4. the personal best is replaced if `x` dominates it, or with probability 0.5 if
//!    neither dominates the other.
//!
//! Then the particles are offered to the repository and `w` is damped. Dominance is
//! Deb's constrained dominance throughout.

use super::checks::{check_non_negative, check_probability};
use super::grid::{annealed_start, no_horizon, run_progress, GridArchive, GridArchiveConfig};
use crate::driver::{Algorithm, Context};
use crate::error::{Error, Result};
use crate::pareto::dominance::{constrained_dominance, Dominance};
use crate::problem::Problem;
use crate::solution::Solution;
use rand::RngExt;
use serde::{Deserialize, Serialize};

/// Configuration of [`Mopso`]. `Default`: swarm 100, repository 100, nGrid = 7, alpha =
/// 0.1, beta = 4, gamma = 2 (paper Table 1), w = 0.5 damped by 0.99, c1 = 1, c2 = 2 and
/// mutation rate mu = 0.1 (Yarpiz reference code).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MopsoConfig {
    /// Number of particles.
    pub swarm: usize,
    /// The repository and its grid (capacity, nGrid, alpha, beta, gamma).
    pub archive: GridArchiveConfig,
    /// Initial inertia weight w.
    pub inertia: f64,
    /// Factor applied to w after every cycle.
    pub inertia_damping: f64,
    /// Personal learning coefficient c1.
    pub c1: f64,
    /// Global learning coefficient c2.
    pub c2: f64,
    /// Mutation rate mu: the mutation probability and width `pm = (1 − t)^(1/mu)`.
    pub mutation_rate: f64,
    /// Number of cycles the run will last, for the mutation schedule. Without it the
    /// schedule follows the evaluation budget; with neither, the run is refused.
    pub max_cycles_hint: Option<usize>,
}

impl Default for MopsoConfig {
    fn default() -> Self {
        Self {
            swarm: 100,
            archive: GridArchiveConfig::paper(100, 7),
            inertia: 0.5,
            inertia_damping: 0.99,
            c1: 1.0,
            c2: 2.0,
            mutation_rate: 0.1,
            max_cycles_hint: None,
        }
    }
}

impl MopsoConfig {
    /// Checks the swarm (positive), the repository, the coefficients (finite, `>= 0`),
    /// the damping (in `[0, 1]`), the mutation rate (in `(0, 1]`) and the hint (`> 0`).
    pub fn validate(&self) -> Result<()> {
        if self.swarm == 0 {
            return Err(Error::InvalidConfig("MOPSO swarm must be positive".into()));
        }
        self.archive.validate()?;
        check_non_negative("MOPSO inertia w", self.inertia)?;
        check_non_negative("MOPSO c1", self.c1)?;
        check_non_negative("MOPSO c2", self.c2)?;
        check_probability("MOPSO inertia damping", self.inertia_damping)?;
        if !(self.mutation_rate > 0.0 && self.mutation_rate <= 1.0) {
            return Err(Error::InvalidConfig(format!(
                "MOPSO mutation rate mu must be in (0, 1], got {}",
                self.mutation_rate
            )));
        }
        if self.max_cycles_hint == Some(0) {
            return Err(Error::InvalidConfig(
                "MOPSO max_cycles_hint must be positive".into(),
            ));
        }
        Ok(())
    }
}

/// Multi-objective particle swarm optimisation (Coello, Pulido & Lechuga 2004).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Mopso {
    /// The configuration.
    pub config: MopsoConfig,
}

impl Mopso {
    /// A MOPSO with the given configuration.
    pub fn new(config: MopsoConfig) -> Self {
        Self { config }
    }
}

/// The swarm of [`Mopso`]: particles, velocities, personal bests and the repository.
#[derive(Clone, Debug)]
pub struct MopsoState {
    particles: Vec<Solution>,
    velocities: Vec<Vec<f64>>,
    personal_best: Vec<Solution>,
    repository: GridArchive,
    inertia: f64,
    cycles: usize,
}

impl MopsoState {
    /// The repository (external archive).
    pub fn repository(&self) -> &GridArchive {
        &self.repository
    }

    /// The current particles.
    pub fn particles(&self) -> &[Solution] {
        &self.particles
    }
}

/// Yarpiz's rule, with Deb's constrained dominance: `true` when `candidate` should
/// replace `incumbent` (it dominates it, or neither dominates and a fair coin says so).
pub(crate) fn replaces(
    candidate: &Solution,
    incumbent: &Solution,
    rng: &mut crate::driver::Rng,
) -> bool {
    match constrained_dominance(candidate, incumbent) {
        Dominance::First => true,
        Dominance::Second => false,
        Dominance::Neither => rng.random::<f64>() < 0.5,
    }
}

impl Algorithm for Mopso {
    type State = MopsoState;

    fn name(&self) -> &'static str {
        "mopso"
    }

    fn population(&self) -> usize {
        self.config.swarm
    }

    fn validate(&self) -> Result<()> {
        self.config.validate()
    }

    fn initialize<P: Problem + ?Sized>(&self, ctx: &mut Context<'_, P>) -> Result<MopsoState> {
        let c = &self.config;
        let (particles, repository) =
            annealed_start("MOPSO", c.max_cycles_hint, c.swarm, c.archive, ctx)?;
        let n = particles.len();
        Ok(MopsoState {
            velocities: vec![vec![0.0; ctx.dimension()]; n],
            personal_best: particles.clone(),
            particles,
            repository,
            inertia: self.config.inertia,
            cycles: 0,
        })
    }

    fn cycle<P: Problem + ?Sized>(
        &self,
        state: &mut MopsoState,
        ctx: &mut Context<'_, P>,
    ) -> Result<()> {
        let c = &self.config;
        let progress = run_progress(state.cycles, c.max_cycles_hint, ctx)
            .ok_or_else(|| no_horizon("MOPSO"))?;
        let pm = (1.0 - progress).powf(1.0 / c.mutation_rate);
        let n_particles = state.particles.len();
        let n_objectives = ctx.n_objectives();
        let bounds = ctx.bounds().to_vec();

        // Moves (batch[0..n]) then mutants (batch[n..]), drawn in particle order.
        let mut batch: Vec<Solution> = Vec::with_capacity(2 * n_particles);
        for i in 0..n_particles {
            let g = match state.repository.select_leader(&[], &mut ctx.rng) {
                Some(leader) => &state.repository.members()[leader].x,
                None => &state.personal_best[i].x,
            };
            let (x, v, p) = (
                &state.particles[i].x,
                &mut state.velocities[i],
                &state.personal_best[i].x,
            );
            let mut moved = x.clone();
            for j in 0..moved.len() {
                let (r1, r2): (f64, f64) = (ctx.rng.random(), ctx.rng.random());
                v[j] = state.inertia * v[j] + c.c1 * r1 * (p[j] - x[j]) + c.c2 * r2 * (g[j] - x[j]);
                moved[j] = (x[j] + v[j]).clamp(bounds[j].0, bounds[j].1);
            }
            batch.push(Solution::unevaluated(moved, n_objectives));
        }
        let mut mutant_of: Vec<usize> = Vec::new();
        for i in 0..n_particles {
            if ctx.rng.random::<f64>() < pm {
                let mut y = batch[i].x.clone();
                let j = ctx.rng.random_range(0..y.len());
                let (lo, hi) = bounds[j];
                let dx = pm * (hi - lo);
                let (a, b) = ((y[j] - dx).max(lo), (y[j] + dx).min(hi));
                y[j] = a + ctx.rng.random::<f64>() * (b - a);
                batch.push(Solution::unevaluated(y, n_objectives));
                mutant_of.push(i);
            }
        }
        let n = ctx.evaluate(&mut batch)?;
        let moved = n.min(n_particles);
        let mut batch = batch.into_iter();
        for (i, s) in batch.by_ref().take(moved).enumerate() {
            state.particles[i] = s;
        }
        for (k, mutant) in batch.take(n.saturating_sub(n_particles)).enumerate() {
            let i = mutant_of[k];
            if replaces(&mutant, &state.particles[i], &mut ctx.rng) {
                state.particles[i] = mutant;
            }
        }
        for i in 0..moved {
            if replaces(&state.particles[i], &state.personal_best[i], &mut ctx.rng) {
                state.personal_best[i].copy_from(&state.particles[i]);
            }
        }
        state
            .repository
            .update(state.particles[..moved].iter(), &mut ctx.rng);
        state.inertia *= c.inertia_damping;
        state.cycles += 1;
        Ok(())
    }

    fn front<'s>(&self, state: &'s MopsoState) -> &'s [Solution] {
        state.repository.members()
    }
}
