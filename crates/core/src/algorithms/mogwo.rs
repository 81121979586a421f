//! MOGWO (Mirjalili, Saremi, Mirjalili & Coelho 2016, "Multi-objective grey wolf
//! optimizer: a novel algorithm for multi-criterion optimization", Expert Systems with
//! Applications 47), as in the authors' MATLAB code: an archive of non-dominated wolves
//! with an adaptive hypercube grid ([`GridArchive`]), from which the alpha, beta and
//! delta leaders are drawn by the grid roulette.
//!
//! One cycle, for every wolf (random numbers drawn first, on the driver's thread, then
//! one parallel evaluation):
//! - alpha, beta and delta are drawn from the archive by the grid roulette, each one
//!   excluding the leaders already drawn when the archive holds enough members (the
//!   reference code's rule, by archive index rather than by position);
//! - for each leader `L`: `D = |C ∘ L − X|`, `X_L = L − A ∘ D`, with
//!   `A = 2a r1 − a`, `C = 2 r2`, `r1, r2 ~ U(0, 1)` per coordinate (the GWO equations
//!   3.3–3.6; the reference code draws a scalar `A` for beta and delta, we draw per
//!   coordinate for all three);
//! - `X = clamp((X_alpha + X_beta + X_delta) / 3)`.
//!
//! `a` decreases linearly from 2 to 0 over the run: `a = 2 (1 − t)` with `t` the run
//! progress before the cycle ([`run_progress`]: `max_cycles_hint` if given, else the
//! evaluation budget). The wolves are then offered to the archive.

use super::grid::{annealed_start, no_horizon, run_progress, GridArchive, GridArchiveConfig};
use crate::driver::{Algorithm, Context};
use crate::error::{Error, Result};
use crate::problem::Problem;
use crate::solution::Solution;
use rand::RngExt;
use serde::{Deserialize, Serialize};

/// Configuration of [`Mogwo`]. `Default`: 100 wolves, archive 100, alpha = 0.1, beta = 4,
/// gamma = 2 (paper Table 1) and nGrid = 10 (the authors' code).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MogwoConfig {
    /// Number of grey wolves.
    pub pack: usize,
    /// The archive and its grid (capacity, nGrid, alpha, beta, gamma).
    pub archive: GridArchiveConfig,
    /// Number of cycles the run will last, for the schedule of `a`. Without it the
    /// schedule follows the evaluation budget; with neither, the run is refused.
    pub max_cycles_hint: Option<usize>,
}

impl Default for MogwoConfig {
    fn default() -> Self {
        Self {
            pack: 100,
            archive: GridArchiveConfig::paper(100, 10),
            max_cycles_hint: None,
        }
    }
}

impl MogwoConfig {
    /// Checks the pack (positive), the archive and the hint (`> 0`).
    pub fn validate(&self) -> Result<()> {
        if self.pack == 0 {
            return Err(Error::InvalidConfig("MOGWO pack must be positive".into()));
        }
        if self.max_cycles_hint == Some(0) {
            return Err(Error::InvalidConfig(
                "MOGWO max_cycles_hint must be positive".into(),
            ));
        }
        self.archive.validate()
    }
}

/// Multi-objective grey wolf optimizer (Mirjalili et al. 2016).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Mogwo {
    /// The configuration.
    pub config: MogwoConfig,
}

impl Mogwo {
    /// A MOGWO with the given configuration.
    pub fn new(config: MogwoConfig) -> Self {
        Self { config }
    }
}

/// The pack of [`Mogwo`] and its archive.
#[derive(Clone, Debug)]
pub struct MogwoState {
    wolves: Vec<Solution>,
    archive: GridArchive,
    cycles: usize,
}

impl MogwoState {
    /// The archive.
    pub fn archive(&self) -> &GridArchive {
        &self.archive
    }

    /// The current wolves.
    pub fn wolves(&self) -> &[Solution] {
        &self.wolves
    }
}

impl Algorithm for Mogwo {
    type State = MogwoState;

    fn name(&self) -> &'static str {
        "mogwo"
    }

    fn population(&self) -> usize {
        self.config.pack
    }

    fn validate(&self) -> Result<()> {
        self.config.validate()
    }

    fn initialize<P: Problem + ?Sized>(&self, ctx: &mut Context<'_, P>) -> Result<MogwoState> {
        let c = &self.config;
        let (wolves, archive) = annealed_start("MOGWO", c.max_cycles_hint, c.pack, c.archive, ctx)?;
        Ok(MogwoState {
            wolves,
            archive,
            cycles: 0,
        })
    }

    fn cycle<P: Problem + ?Sized>(
        &self,
        state: &mut MogwoState,
        ctx: &mut Context<'_, P>,
    ) -> Result<()> {
        let progress = run_progress(state.cycles, self.config.max_cycles_hint, ctx)
            .ok_or_else(|| no_horizon("MOGWO"))?;
        let a = 2.0 * (1.0 - progress);
        let n_objectives = ctx.n_objectives();
        let bounds = ctx.bounds().to_vec();
        let archive = &state.archive;
        let mut batch: Vec<Solution> = Vec::with_capacity(state.wolves.len());
        for wolf in &state.wolves {
            let leaders = select_leaders(archive, &mut ctx.rng);
            let x = &wolf.x;
            let mut y = vec![0.0; x.len()];
            for leader in leaders {
                let l = leader.map_or(x, |k| &archive.members()[k].x);
                for j in 0..x.len() {
                    let (r1, r2): (f64, f64) = (ctx.rng.random(), ctx.rng.random());
                    let big_a = 2.0 * a * r1 - a;
                    let c = 2.0 * r2;
                    let d = (c * l[j] - x[j]).abs();
                    y[j] += (l[j] - big_a * d) / 3.0;
                }
            }
            for (v, &(lo, hi)) in y.iter_mut().zip(&bounds) {
                *v = v.clamp(lo, hi);
            }
            batch.push(Solution::unevaluated(y, n_objectives));
        }
        let n = ctx.evaluate(&mut batch)?;
        for (w, s) in state.wolves.iter_mut().zip(batch.into_iter().take(n)) {
            *w = s;
        }
        state.archive.update(state.wolves[..n].iter(), &mut ctx.rng);
        state.cycles += 1;
        Ok(())
    }

    fn front<'s>(&self, state: &'s MogwoState) -> &'s [Solution] {
        state.archive.members()
    }
}

/// Alpha, beta and delta: archive indices drawn by the grid roulette, distinct while the
/// archive has enough members (with one member, all three are it). `None` only for an
/// empty archive (the wolf then follows itself).
fn select_leaders(archive: &GridArchive, rng: &mut crate::driver::Rng) -> [Option<usize>; 3] {
    let alpha = archive.select_leader(&[], rng);
    let mut taken: Vec<usize> = alpha.into_iter().collect();
    let beta = archive.select_leader(&taken, rng).or(alpha);
    if let Some(b) = beta.filter(|b| Some(*b) != alpha) {
        taken.push(b);
    }
    let delta = archive.select_leader(&taken, rng).or(beta);
    [alpha, beta, delta]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::driver::Rng;
    use rand::SeedableRng;

    fn archive_of(points: &[[f64; 2]], rng: &mut Rng) -> GridArchive {
        let mut a = GridArchive::new(GridArchiveConfig::paper(100, 10));
        let sols: Vec<Solution> = points
            .iter()
            .map(|p| Solution {
                x: p.to_vec(),
                objectives: p.to_vec(),
                violation: 0.0,
            })
            .collect();
        a.update(sols.iter(), rng);
        a
    }

    #[test]
    fn leaders_are_distinct_when_possible() {
        let mut rng = Rng::seed_from_u64(9);
        let a = archive_of(&[[0.0, 1.0], [0.5, 0.5], [1.0, 0.0], [0.2, 0.7]], &mut rng);
        for _ in 0..200 {
            let [x, y, z] = select_leaders(&a, &mut rng).map(Option::unwrap);
            assert!(x != y && y != z && x != z);
        }
        let two = archive_of(&[[0.0, 1.0], [1.0, 0.0]], &mut rng);
        let [x, y, _] = select_leaders(&two, &mut rng).map(Option::unwrap);
        assert_ne!(x, y);
        let one = archive_of(&[[0.0, 1.0]], &mut rng);
        assert_eq!(select_leaders(&one, &mut rng), [Some(0); 3]);
    }
}
