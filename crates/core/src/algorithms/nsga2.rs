//! NSGA-II (Deb, Pratap, Agarwal & Meyarivan 2002, "A fast and elitist multiobjective
//! genetic algorithm: NSGA-II", IEEE TEC 6(2)): binary crowded tournament, simulated
//! binary crossover (SBX), polynomial mutation and (mu + lambda) survival by fast
//! non-dominated sorting and crowding distance, under Deb's constrained dominance.
//!
//! The operators follow Deb's reference C implementation (`realcross`, `realmut`).

use super::checks::{check_non_negative, check_probability};
use crate::driver::{Algorithm, Context, Rng};
use crate::error::{Error, Result};
use crate::pareto::{crowding_distance, fast_non_dominated_sort};
use crate::problem::Problem;
use crate::solution::Solution;
use rand::RngExt;
use serde::{Deserialize, Serialize};

/// Configuration of [`Nsga2`]. `Default`: population 100 (as the paper's colonies),
/// SBX with `eta_c = 20`, `p_c = 0.9`, polynomial mutation with `eta_m = 20` and
/// `p_m = 1/D` (Deb et al. 2002).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Nsga2Config {
    /// Population size N (also the number of offspring per generation).
    pub population: usize,
    /// Probability that a pair of parents is recombined by SBX.
    pub crossover_probability: f64,
    /// SBX distribution index eta_c.
    pub crossover_eta: f64,
    /// Per-variable probability of polynomial mutation; `None` = `1 / D`.
    pub mutation_probability: Option<f64>,
    /// Polynomial mutation distribution index eta_m.
    pub mutation_eta: f64,
}

impl Default for Nsga2Config {
    fn default() -> Self {
        Self {
            population: 100,
            crossover_probability: 0.9,
            crossover_eta: 20.0,
            mutation_probability: None,
            mutation_eta: 20.0,
        }
    }
}

impl Nsga2Config {
    /// Checks the population (positive), probabilities (in `[0, 1]`) and distribution
    /// indices (finite, `>= 0`).
    pub fn validate(&self) -> Result<()> {
        if self.population == 0 {
            return Err(Error::InvalidConfig(
                "NSGA-II population must be positive".into(),
            ));
        }
        check_probability("NSGA-II crossover probability", self.crossover_probability)?;
        if let Some(p) = self.mutation_probability {
            check_probability("NSGA-II mutation probability", p)?;
        }
        check_non_negative("NSGA-II SBX eta_c", self.crossover_eta)?;
        check_non_negative("NSGA-II mutation eta_m", self.mutation_eta)?;
        Ok(())
    }
}

/// NSGA-II (Deb et al. 2002). Its [`Algorithm::front`] is the population's first front:
/// the feasible non-dominated members (or, while nothing is feasible, the members of
/// least violation).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Nsga2 {
    /// The configuration.
    pub config: Nsga2Config,
}

impl Nsga2 {
    /// An NSGA-II with the given configuration.
    pub fn new(config: Nsga2Config) -> Self {
        Self { config }
    }
}

/// The population of [`Nsga2`] with its ranks, crowding distances and first front.
#[derive(Clone, Debug)]
pub struct Nsga2State {
    population: Vec<Solution>,
    rank: Vec<usize>,
    crowding: Vec<f64>,
    first_front: Vec<Solution>,
}

impl Nsga2State {
    /// The current population.
    pub fn population(&self) -> &[Solution] {
        &self.population
    }

    /// Sorts `combined` into fronts and keeps the best `n` (whole fronts, the last one by
    /// descending crowding distance), recording ranks, crowding distances (computed over
    /// each whole front of `combined`, as in Deb's code) and the first front.
    fn survive(combined: Vec<Solution>, n: usize) -> Self {
        let fronts = fast_non_dominated_sort(&combined);
        let mut chosen: Vec<(usize, usize, f64)> = Vec::with_capacity(n);
        for (r, front) in fronts.iter().enumerate() {
            if chosen.len() >= n {
                break;
            }
            let points: Vec<&[f64]> = front
                .iter()
                .map(|&i| combined[i].objectives.as_slice())
                .collect();
            let d = crowding_distance(&points);
            let mut members: Vec<(usize, usize, f64)> =
                front.iter().zip(&d).map(|(&i, &di)| (i, r, di)).collect();
            if chosen.len() + members.len() > n {
                // Stable: equal distances keep index order.
                members.sort_by(|a, b| b.2.total_cmp(&a.2));
                members.truncate(n - chosen.len());
            }
            chosen.extend(members);
        }
        let mut slots: Vec<Option<Solution>> = combined.into_iter().map(Some).collect();
        let mut population = Vec::with_capacity(n);
        let (mut rank, mut crowding) = (Vec::with_capacity(n), Vec::with_capacity(n));
        for (i, r, d) in chosen {
            population.push(slots[i].take().expect("each member is chosen once"));
            rank.push(r);
            crowding.push(d);
        }
        let first_front = population
            .iter()
            .zip(&rank)
            .filter(|(_, &r)| r == 0)
            .map(|(s, _)| s.clone())
            .collect();
        Self {
            population,
            rank,
            crowding,
            first_front,
        }
    }

    /// Binary crowded tournament: of two uniformly drawn members, the lower rank wins,
    /// then the larger crowding distance, then a fair coin.
    fn tournament(&self, rng: &mut Rng) -> usize {
        let n = self.population.len();
        let (a, b) = (rng.random_range(0..n), rng.random_range(0..n));
        match self.rank[a].cmp(&self.rank[b]) {
            std::cmp::Ordering::Less => a,
            std::cmp::Ordering::Greater => b,
            std::cmp::Ordering::Equal => {
                if self.crowding[a] > self.crowding[b] {
                    a
                } else if self.crowding[b] > self.crowding[a] {
                    b
                } else if rng.random::<bool>() {
                    a
                } else {
                    b
                }
            }
        }
    }
}

impl Algorithm for Nsga2 {
    type State = Nsga2State;

    fn name(&self) -> &'static str {
        "nsga2"
    }

    fn population(&self) -> usize {
        self.config.population
    }

    fn validate(&self) -> Result<()> {
        self.config.validate()
    }

    fn initialize<P: Problem + ?Sized>(&self, ctx: &mut Context<'_, P>) -> Result<Nsga2State> {
        let population = ctx.random_evaluated(self.config.population)?;
        let n = population.len();
        Ok(Nsga2State::survive(population, n))
    }

    fn cycle<P: Problem + ?Sized>(
        &self,
        state: &mut Nsga2State,
        ctx: &mut Context<'_, P>,
    ) -> Result<()> {
        let c = &self.config;
        let d = ctx.dimension();
        let p_m = c.mutation_probability.unwrap_or(1.0 / d as f64);
        let n_objectives = ctx.n_objectives();
        let bounds = ctx.bounds().to_vec();
        let mut offspring: Vec<Solution> = Vec::with_capacity(c.population + 1);
        while offspring.len() < c.population {
            let (p1, p2) = (
                state.tournament(&mut ctx.rng),
                state.tournament(&mut ctx.rng),
            );
            let mut y1 = state.population[p1].x.clone();
            let mut y2 = state.population[p2].x.clone();
            if ctx.rng.random::<f64>() < c.crossover_probability {
                sbx_crossover(&mut y1, &mut y2, &bounds, c.crossover_eta, &mut ctx.rng);
            }
            polynomial_mutation(&mut y1, &bounds, p_m, c.mutation_eta, &mut ctx.rng);
            polynomial_mutation(&mut y2, &bounds, p_m, c.mutation_eta, &mut ctx.rng);
            offspring.push(Solution::unevaluated(y1, n_objectives));
            offspring.push(Solution::unevaluated(y2, n_objectives));
        }
        offspring.truncate(c.population);
        let n = ctx.evaluate(&mut offspring)?;
        offspring.truncate(n);
        let mut combined = std::mem::take(&mut state.population);
        combined.append(&mut offspring);
        let size = c.population.min(combined.len());
        *state = Nsga2State::survive(combined, size);
        Ok(())
    }

    fn front<'s>(&self, state: &'s Nsga2State) -> &'s [Solution] {
        &state.first_front
    }
}

/// Simulated binary crossover (Deb & Agrawal 1995) with bounds, as in Deb's NSGA-II code:
/// each variable is recombined with probability 0.5 (when the parents differ), the
/// spread factor accounts for the distance to the bounds, and the two children are
/// swapped with probability 0.5. `y1`, `y2` are the parents in, the children out.
pub fn sbx_crossover(
    y1: &mut [f64],
    y2: &mut [f64],
    bounds: &[(f64, f64)],
    eta: f64,
    rng: &mut Rng,
) {
    const EPS: f64 = 1e-14;
    for j in 0..y1.len() {
        if rng.random::<f64>() > 0.5 || (y1[j] - y2[j]).abs() <= EPS {
            continue;
        }
        let (lo, hi) = bounds[j];
        let (a, b) = if y1[j] < y2[j] {
            (y1[j], y2[j])
        } else {
            (y2[j], y1[j])
        };
        let u: f64 = rng.random();
        let betaq = |beta: f64| {
            let alpha = 2.0 - beta.powf(-(eta + 1.0));
            if u <= 1.0 / alpha {
                (u * alpha).powf(1.0 / (eta + 1.0))
            } else {
                (1.0 / (2.0 - u * alpha)).powf(1.0 / (eta + 1.0))
            }
        };
        let c1 = 0.5 * ((a + b) - betaq(1.0 + 2.0 * (a - lo) / (b - a)) * (b - a));
        let c2 = 0.5 * ((a + b) + betaq(1.0 + 2.0 * (hi - b) / (b - a)) * (b - a));
        let (c1, c2) = (c1.clamp(lo, hi), c2.clamp(lo, hi));
        if rng.random::<f64>() <= 0.5 {
            (y1[j], y2[j]) = (c2, c1);
        } else {
            (y1[j], y2[j]) = (c1, c2);
        }
    }
}

/// Polynomial mutation (Deb & Goyal 1996) with bounds, as in Deb's NSGA-II code: each
/// variable is mutated with probability `p`, by a perturbation whose distribution index
/// is `eta` and which never leaves the box. Variables with an empty range are left alone.
pub fn polynomial_mutation(y: &mut [f64], bounds: &[(f64, f64)], p: f64, eta: f64, rng: &mut Rng) {
    for (v, &(lo, hi)) in y.iter_mut().zip(bounds) {
        if rng.random::<f64>() >= p || hi <= lo {
            continue;
        }
        let (delta1, delta2) = ((*v - lo) / (hi - lo), (hi - *v) / (hi - lo));
        let u: f64 = rng.random();
        let power = 1.0 / (eta + 1.0);
        let deltaq = if u <= 0.5 {
            let val = 2.0 * u + (1.0 - 2.0 * u) * (1.0 - delta1).powf(eta + 1.0);
            val.powf(power) - 1.0
        } else {
            let val = 2.0 * (1.0 - u) + 2.0 * (u - 0.5) * (1.0 - delta2).powf(eta + 1.0);
            1.0 - val.powf(power)
        };
        *v = (*v + deltaq * (hi - lo)).clamp(lo, hi);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn operators_stay_in_the_box() {
        let mut rng = Rng::seed_from_u64(11);
        let bounds = vec![(0.0, 1.0), (-5.0, 5.0), (2.0, 2.0)];
        for _ in 0..2000 {
            let mut a = vec![rng.random::<f64>(), rng.random_range(-5.0..5.0), 2.0];
            let mut b = vec![rng.random::<f64>(), rng.random_range(-5.0..5.0), 2.0];
            sbx_crossover(&mut a, &mut b, &bounds, 20.0, &mut rng);
            polynomial_mutation(&mut a, &bounds, 1.0, 20.0, &mut rng);
            for x in [&a, &b] {
                for (v, &(lo, hi)) in x.iter().zip(&bounds) {
                    assert!((lo..=hi).contains(v), "{v} outside [{lo}, {hi}]");
                }
            }
        }
    }

    #[test]
    fn sbx_children_keep_the_parents_mean_without_bounds_effect() {
        // Far from the bounds, SBX is symmetric about the parents' mean.
        let mut rng = Rng::seed_from_u64(2);
        let bounds = vec![(-1e6, 1e6)];
        for _ in 0..100 {
            let (mut a, mut b) = (vec![0.3], vec![0.7]);
            sbx_crossover(&mut a, &mut b, &bounds, 20.0, &mut rng);
            assert!((a[0] + b[0] - 1.0).abs() < 1e-9);
        }
    }

    #[test]
    fn survival_keeps_the_best_fronts() {
        let s = |f: [f64; 2]| Solution {
            x: vec![],
            objectives: f.to_vec(),
            violation: 0.0,
        };
        let set = vec![
            s([3.0, 3.0]),
            s([0.0, 1.0]),
            s([1.0, 0.0]),
            s([0.5, 0.5]),
            s([2.0, 2.0]),
        ];
        let st = Nsga2State::survive(set, 3);
        assert_eq!(st.first_front.len(), 3);
        assert!(st.rank.iter().all(|&r| r == 0));
        let st = Nsga2State::survive(st.population.clone(), 2);
        // Extremes have infinite crowding and survive.
        let mut f: Vec<f64> = st.population.iter().map(|p| p.objectives[0]).collect();
        f.sort_by(f64::total_cmp);
        assert_eq!(f, vec![0.0, 1.0]);
    }

    #[test]
    fn invalid_configs_are_errors() {
        let bad = [
            Nsga2Config {
                population: 0,
                ..Default::default()
            },
            Nsga2Config {
                crossover_probability: f64::NAN,
                ..Default::default()
            },
            Nsga2Config {
                crossover_probability: 1.5,
                ..Default::default()
            },
            Nsga2Config {
                mutation_probability: Some(-0.1),
                ..Default::default()
            },
            Nsga2Config {
                crossover_eta: f64::INFINITY,
                ..Default::default()
            },
            Nsga2Config {
                mutation_eta: -1.0,
                ..Default::default()
            },
        ];
        for c in bad {
            assert!(
                matches!(c.validate(), Err(Error::InvalidConfig(_))),
                "{c:?}"
            );
        }
        assert!(Nsga2Config::default().validate().is_ok());
    }
}
