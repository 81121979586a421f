//! Food sources and the phases every bee colony shares: greedy selection, trial
//! counters and scouts (Karaboga 2005; paper §2.1 and §3.1).

use crate::driver::Context;
use crate::error::Result;
use crate::pareto::dominance::{constrained_dominance, Dominance};
use crate::problem::Problem;
use crate::solution::Solution;
use rand::RngExt;
use serde::{Deserialize, Serialize};

/// What greedy selection does when neither the source nor the candidate dominates the
/// other (ARCHITECTURE.md, "Reading the paper": the rule is ours to choose; this is it).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum IncomparableRule {
    /// Keep the source (the candidate is still offered to the archive). IMOABC's
    /// default: a source moves only to a candidate that dominates it.
    KeepSource,
    /// Move to the candidate.
    AcceptCandidate,
    /// Move with probability 1/2 (drawn from the run's generator). MOABC's default.
    #[default]
    Random,
    /// Move when the candidate entered the external archive (no archive member dominates
    /// it), keep the source otherwise: a source follows its candidate to a new
    /// non-dominated point. Only the multi-objective colonies have an archive; without
    /// one (single-objective ABC) this is [`IncomparableRule::KeepSource`].
    AcceptIfArchived,
}

/// The food sources of a colony, one trial counter each.
#[derive(Clone, Debug)]
pub struct FoodSources {
    /// The current food sources (solutions).
    pub sources: Vec<Solution>,
    /// How many consecutive cycles each source has failed to improve.
    pub trials: Vec<usize>,
}

impl FoodSources {
    /// `n` random food sources (paper eq. 1), evaluated.
    pub fn random<P: Problem + ?Sized>(n: usize, ctx: &mut Context<'_, P>) -> Result<Self> {
        let sources = ctx.random_evaluated(n)?;
        let trials = vec![0; sources.len()];
        Ok(Self { sources, trials })
    }

    /// Number of sources.
    pub fn len(&self) -> usize {
        self.sources.len()
    }

    /// `true` when there is no source (only when the budget ran out at initialisation).
    pub fn is_empty(&self) -> bool {
        self.sources.is_empty()
    }

    /// Greedy selection between source `i` and `candidate` under constrained dominance:
    /// a dominating candidate replaces the source and resets its trial counter; a
    /// dominated one increments it; otherwise `rule` decides (the counter still grows,
    /// since the source did not improve). Returns whether the source moved.
    pub fn greedy<R: rand::Rng>(
        &mut self,
        i: usize,
        candidate: &Solution,
        rule: IncomparableRule,
        rng: &mut R,
    ) -> bool {
        match constrained_dominance(candidate, &self.sources[i]) {
            Dominance::First => {
                self.sources[i].copy_from(candidate);
                self.trials[i] = 0;
                true
            }
            Dominance::Second => {
                self.trials[i] += 1;
                false
            }
            Dominance::Neither => {
                self.trials[i] += 1;
                let accept = match rule {
                    IncomparableRule::KeepSource | IncomparableRule::AcceptIfArchived => false,
                    IncomparableRule::AcceptCandidate => true,
                    IncomparableRule::Random => rng.random::<bool>(),
                };
                if accept {
                    self.sources[i].copy_from(candidate);
                }
                accept
            }
        }
    }

    /// The scout phase: every source whose trial counter exceeds `limit` is abandoned and
    /// replaced by a random one (eq. 1), then evaluated. With `only_worst`, only the
    /// source with the largest counter is abandoned (classic single-objective ABC).
    /// Returns the indices of the new, evaluated sources.
    pub fn scouts<P: Problem + ?Sized>(
        &mut self,
        limit: usize,
        only_worst: bool,
        ctx: &mut Context<'_, P>,
    ) -> Result<Vec<usize>> {
        let mut abandoned: Vec<usize> = (0..self.len())
            .filter(|&i| self.trials[i] > limit)
            .collect();
        if only_worst && abandoned.len() > 1 {
            let worst = abandoned
                .iter()
                .copied()
                .max_by(|&a, &b| self.trials[a].cmp(&self.trials[b]).then(b.cmp(&a)))
                .unwrap_or(abandoned[0]);
            abandoned = vec![worst];
        }
        if abandoned.is_empty() {
            return Ok(abandoned);
        }
        let mut fresh: Vec<Solution> = abandoned.iter().map(|_| ctx.random_solution()).collect();
        let evaluated = ctx.evaluate(&mut fresh)?;
        abandoned.truncate(evaluated);
        for (&i, s) in abandoned.iter().zip(fresh) {
            self.sources[i] = s;
            self.trials[i] = 0;
        }
        Ok(abandoned)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    fn solution(f: [f64; 2], violation: f64) -> Solution {
        Solution {
            x: vec![f[0], f[1]],
            objectives: f.to_vec(),
            violation,
        }
    }

    fn one_source(f: [f64; 2]) -> FoodSources {
        FoodSources {
            sources: vec![solution(f, 0.0)],
            trials: vec![3],
        }
    }

    /// Each branch of greedy selection has its known consequence.
    #[test]
    fn greedy_selection_follows_dominance_then_the_rule() {
        let mut rng = crate::driver::Rng::seed_from_u64(1);
        let rules = [
            IncomparableRule::KeepSource,
            IncomparableRule::AcceptCandidate,
            IncomparableRule::Random,
            IncomparableRule::AcceptIfArchived,
        ];
        for rule in rules {
            // A dominating candidate replaces the source and resets its counter.
            let mut food = one_source([1.0, 1.0]);
            assert!(food.greedy(0, &solution([0.5, 1.0], 0.0), rule, &mut rng));
            assert_eq!(
                (food.sources[0].objectives.clone(), food.trials[0]),
                (vec![0.5, 1.0], 0)
            );
            // A dominated one (also: any infeasible one against a feasible source) does not,
            // and the counter grows.
            let mut food = one_source([1.0, 1.0]);
            assert!(!food.greedy(0, &solution([1.0, 2.0], 0.0), rule, &mut rng));
            assert!(!food.greedy(0, &solution([0.0, 0.0], 0.5), rule, &mut rng));
            assert_eq!(
                (food.sources[0].objectives.clone(), food.trials[0]),
                (vec![1.0, 1.0], 5)
            );
        }
        // Neither dominates: the rule decides, and the counter grows either way.
        let incomparable = solution([0.5, 2.0], 0.0);
        let mut keep = one_source([1.0, 1.0]);
        assert!(!keep.greedy(0, &incomparable, IncomparableRule::KeepSource, &mut rng));
        assert_eq!((keep.sources[0].objectives[0], keep.trials[0]), (1.0, 4));
        let mut archived = one_source([1.0, 1.0]);
        assert!(!archived.greedy(
            0,
            &incomparable,
            IncomparableRule::AcceptIfArchived,
            &mut rng
        ));
        let mut accept = one_source([1.0, 1.0]);
        assert!(accept.greedy(
            0,
            &incomparable,
            IncomparableRule::AcceptCandidate,
            &mut rng
        ));
        assert_eq!(
            (accept.sources[0].objectives[0], accept.trials[0]),
            (0.5, 4)
        );
        let moved = (0..4000)
            .filter(|_| {
                one_source([1.0, 1.0]).greedy(0, &incomparable, IncomparableRule::Random, &mut rng)
            })
            .count();
        assert!(
            (1800..=2200).contains(&moved),
            "a fair coin moved {moved} of 4000"
        );
    }
}
