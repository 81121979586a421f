//! The artificial bee colony (Karaboga 2005), single objective, with Deb's rules for
//! constraints (Karaboga & Akay 2011). It is the paper's single-objective baseline.

use super::colony::{FoodSources, IncomparableRule};
use super::operators::{abc_move, index_other_than, roulette};
use crate::driver::{Algorithm, Context};
use crate::error::{Error, Result};
use crate::pareto::dominance::constrained_dominates;
use crate::problem::Problem;
use crate::solution::Solution;
use serde::{Deserialize, Serialize};

/// Configuration of [`Abc`]. `Default` is the paper's (colony 100, limit 100; Table 1).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AbcConfig {
    /// Number of food sources SN (= employed bees = onlooker bees).
    pub colony: usize,
    /// Trials without improvement before a source is abandoned to a scout.
    pub limit: usize,
    /// Coordinates changed by one neighbourhood move (eq. 2; classic ABC: 1).
    pub dims_per_move: usize,
}

impl Default for AbcConfig {
    fn default() -> Self {
        Self {
            colony: 100,
            limit: 100,
            dims_per_move: 1,
        }
    }
}

/// The single-objective artificial bee colony. The problem's first objective is minimised.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Abc {
    /// The configuration.
    pub config: AbcConfig,
}

impl Abc {
    /// An ABC with the given configuration.
    pub fn new(config: AbcConfig) -> Self {
        Self { config }
    }
}

/// The state of an [`Abc`] run.
#[derive(Clone, Debug)]
pub struct AbcState {
    food: FoodSources,
    best: Vec<Solution>,
    candidates: Vec<Solution>,
    chosen: Vec<usize>,
    weights: Vec<f64>,
}

/// Keeps `best` (zero or one member) the best solution seen, under Deb's rules.
fn remember_best(best: &mut Vec<Solution>, s: &Solution) {
    if best.is_empty() {
        best.push(s.clone());
    } else if constrained_dominates(s, &best[0]) {
        best[0].copy_from(s);
    }
}

/// Onlooker weights of Karaboga & Akay (2011): feasible sources `0.5 + 0.5 fit/max fit`
/// with `fit = 1/(1+f)` (f >= 0) or `1+|f|`; infeasible ones `0.5 (1 − cv/Σcv)`.
fn onlooker_weights(sources: &[Solution], weights: &mut Vec<f64>) {
    let fit = |f: f64| {
        if f >= 0.0 {
            1.0 / (1.0 + f)
        } else {
            1.0 + f.abs()
        }
    };
    let max_fit = sources
        .iter()
        .filter(|s| s.is_feasible())
        .map(|s| fit(s.objectives[0]))
        .fold(0.0, f64::max);
    let total_cv: f64 = sources
        .iter()
        .filter(|s| !s.is_feasible())
        .map(|s| s.violation)
        .sum();
    weights.clear();
    weights.extend(sources.iter().map(|s| {
        if s.is_feasible() {
            if max_fit > 0.0 {
                0.5 + 0.5 * fit(s.objectives[0]) / max_fit
            } else {
                1.0
            }
        } else if total_cv > 0.0 && total_cv.is_finite() {
            0.5 * (1.0 - s.violation / total_cv)
        } else {
            0.0
        }
    }));
}

impl Algorithm for Abc {
    type State = AbcState;

    fn name(&self) -> &'static str {
        "abc"
    }

    fn population(&self) -> usize {
        self.config.colony
    }

    fn validate(&self) -> Result<()> {
        if self.config.colony < 2 {
            return Err(Error::InvalidConfig(format!(
                "colony must hold at least 2 food sources, got {}",
                self.config.colony
            )));
        }
        if self.config.dims_per_move == 0 {
            return Err(Error::InvalidConfig(
                "dims_per_move must be positive".into(),
            ));
        }
        Ok(())
    }

    fn initialize<P: Problem + ?Sized>(&self, ctx: &mut Context<'_, P>) -> Result<AbcState> {
        let food = FoodSources::random(self.config.colony, ctx)?;
        let mut state = AbcState {
            candidates: food.sources.clone(),
            food,
            best: Vec::with_capacity(1),
            chosen: Vec::with_capacity(self.config.colony),
            weights: Vec::with_capacity(self.config.colony),
        };
        for s in &state.food.sources {
            remember_best(&mut state.best, s);
        }
        Ok(state)
    }

    fn cycle<P: Problem + ?Sized>(
        &self,
        st: &mut AbcState,
        ctx: &mut Context<'_, P>,
    ) -> Result<()> {
        let sn = st.food.len();
        if sn < 2 {
            return Ok(());
        }
        let bounds = ctx.bounds().to_vec();
        let dims = self.config.dims_per_move;
        // Employed bees: one move per source (eq. 2).
        st.chosen.clear();
        st.chosen.extend(0..sn);
        self.neighbour_phase(st, ctx, &bounds, dims)?;
        // Onlooker bees: sources drawn by fitness.
        onlooker_weights(&st.food.sources, &mut st.weights);
        let total: f64 = st.weights.iter().sum();
        st.chosen.clear();
        for _ in 0..sn {
            let i = roulette(&st.weights, total, &mut ctx.rng);
            st.chosen.push(i);
        }
        self.neighbour_phase(st, ctx, &bounds, dims)?;
        // Scout: the most exhausted source beyond the limit.
        for i in st.food.scouts(self.config.limit, true, ctx)? {
            remember_best(&mut st.best, &st.food.sources[i]);
        }
        Ok(())
    }

    fn front<'s>(&self, state: &'s AbcState) -> &'s [Solution] {
        &state.best
    }
}

impl Abc {
    /// Generates one eq.-2 candidate per entry of `st.chosen`, evaluates the batch and
    /// applies greedy selection in order.
    fn neighbour_phase<P: Problem + ?Sized>(
        &self,
        st: &mut AbcState,
        ctx: &mut Context<'_, P>,
        bounds: &[(f64, f64)],
        dims: usize,
    ) -> Result<()> {
        let sn = st.food.len();
        let count = st.chosen.len();
        st.candidates
            .resize_with(count, || st.food.sources[0].clone());
        for (c, &i) in st.chosen.iter().enumerate() {
            let k = index_other_than(sn, i, &mut ctx.rng);
            let cand = &mut st.candidates[c];
            cand.copy_from(&st.food.sources[i]);
            abc_move(
                &mut cand.x,
                &st.food.sources[i].x,
                &st.food.sources[k].x,
                dims,
                bounds,
                &mut ctx.rng,
            );
        }
        let n = ctx.evaluate(&mut st.candidates[..count])?;
        for (c, &i) in st.chosen[..n].iter().enumerate() {
            // Single objective: incomparable means equal, so the source is kept.
            st.food.greedy(
                i,
                &st.candidates[c],
                IncomparableRule::KeepSource,
                &mut ctx.rng,
            );
            remember_best(&mut st.best, &st.candidates[c]);
        }
        Ok(())
    }
}
