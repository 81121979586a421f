//! The multi-objective bee colony engine shared by MOABC and IMOABC: a colony of food
//! sources, an external archive, and the employed / onlooker / scout phases. The two
//! algorithms differ only in the [`ColonySettings`] they run it with.

use super::colony::{FoodSources, IncomparableRule};
use super::operators::{
    abc_move, abc_move_rate, abc_run_move, clamp_to_bounds, draw_run, index_other_than, roulette,
    simplex3,
};
use crate::driver::Context;
use crate::error::Result;
use crate::pareto::archive::Archive;
use crate::pareto::crowding::{crowding_distance, crowding_distance_sorted2};
use crate::pareto::dominance::domination_counts;
use crate::pareto::sorting::RankCrowding;
use crate::problem::Problem;
use crate::solution::Solution;
use rand::RngExt;

mod settings;

pub use settings::{
    ColonySettings, EmployedMove, GlobalForm, GuideSelection, OnlookerBase, OnlookerNeighbour,
    OnlookerSelection, RateSchedule, RunMoves,
};

/// The state of a multi-objective bee colony run.
#[derive(Clone, Debug)]
pub struct ColonyState {
    food: FoodSources,
    archive: Archive,
    candidates: Vec<Solution>,
    chosen: Vec<usize>,
    weights: Vec<f64>,
    guide_crowding: Vec<f64>,
    /// The colony's ranks and crowding distances (onlookers' rank-crowding tournament).
    ranking: RankCrowding,
    /// Domination counts of the colony (eq. 3's roulette).
    counts: Vec<usize>,
}

impl ColonyState {
    /// The external archive.
    pub fn archive(&self) -> &Archive {
        &self.archive
    }

    /// The current food sources.
    pub fn sources(&self) -> &[Solution] {
        &self.food.sources
    }
}

/// Implements [`Algorithm`](crate::Algorithm) for a bee colony run by this module: `$ty`
/// has a `config.colony` (the number of food sources) and a `settings()` that gives its
/// [`ColonySettings`]; a run is [`initialize`] then [`cycle`]s, its front the archive.
macro_rules! colony_algorithm {
    ($ty:ty, $name:literal) => {
        impl $crate::driver::Algorithm for $ty {
            type State = $crate::algorithms::mo_colony::ColonyState;

            fn name(&self) -> &'static str {
                $name
            }

            fn population(&self) -> usize {
                self.config.colony
            }

            fn validate(&self) -> $crate::error::Result<()> {
                self.settings().validate()
            }

            fn initialize<P: $crate::problem::Problem + ?Sized>(
                &self,
                ctx: &mut $crate::driver::Context<'_, P>,
            ) -> $crate::error::Result<Self::State> {
                $crate::algorithms::mo_colony::initialize(&self.settings(), ctx)
            }

            fn cycle<P: $crate::problem::Problem + ?Sized>(
                &self,
                state: &mut Self::State,
                ctx: &mut $crate::driver::Context<'_, P>,
            ) -> $crate::error::Result<()> {
                $crate::algorithms::mo_colony::cycle(&self.settings(), state, ctx)
            }

            fn front<'s>(&self, state: &'s Self::State) -> &'s [$crate::solution::Solution] {
                state.archive().members()
            }
        }
    };
}
pub(crate) use colony_algorithm;

/// Creates the colony (eq. 1), evaluates it and fills the archive (steps 1–2).
pub fn initialize<P: Problem + ?Sized>(
    s: &ColonySettings,
    ctx: &mut Context<'_, P>,
) -> Result<ColonyState> {
    let food = FoodSources::random(s.colony, ctx)?;
    let mut archive = Archive::new(s.archive);
    archive.update(food.sources.iter());
    Ok(ColonyState {
        candidates: food.sources.clone(),
        food,
        archive,
        chosen: Vec::with_capacity(s.colony),
        weights: Vec::with_capacity(s.colony),
        guide_crowding: Vec::new(),
        ranking: RankCrowding::new(),
        counts: Vec::with_capacity(s.colony),
    })
}

/// One cycle: employed phase, onlooker phase (eq. 3), scouts, archive update and pruning
/// (steps 3–7).
pub fn cycle<P: Problem + ?Sized>(
    s: &ColonySettings,
    st: &mut ColonyState,
    ctx: &mut Context<'_, P>,
) -> Result<()> {
    let sn = st.food.len();
    if sn < 4 || st.archive.is_empty() {
        return Ok(());
    }
    let bounds = ctx.bounds().to_vec();
    let (progress, spent, dimension) = (ctx.progress(), ctx.evaluations(), ctx.dimension());
    refresh_guide_crowding(s, st);

    let near_p = s
        .employed_near_schedule
        .map_or(s.employed_near, |r| r.rate(progress, spent, dimension));
    // Employed bees (step 3).
    st.chosen.clear();
    st.chosen.extend(0..sn);
    prepare_candidates(st);
    for c in 0..sn {
        let i = c;
        let mut g = pick_guide(s.guide, &st.guide_crowding, &mut ctx.rng);
        if near_p > 0.0 && ctx.rng.random::<f64>() < near_p {
            g = nearest_to(&st.archive, &st.food.sources[i].objectives).unwrap_or(g);
        }
        let guide = &st.archive.members()[g].x;
        let x = &st.food.sources[i].x;
        let v = &mut st.candidates[c].x;
        v.copy_from_slice(x);
        let taper = s.run_moves.map(|r| r.taper).unwrap_or_default();
        match s.employed {
            EmployedMove::ArchiveGuided => {
                match maybe_run(s.run_moves, |r| r.employed, v.len(), &mut ctx.rng) {
                    Some(run) => abc_run_move(v, x, guide, run, taper, &bounds, &mut ctx.rng),
                    None => abc_move(v, x, guide, s.dims_per_move, &bounds, &mut ctx.rng),
                }
            }
            EmployedMove::GlobalNeighbourhood { form, rate } => {
                let rate = s
                    .employed_schedule
                    .map_or(rate, |r| r.rate(progress, spent, dimension));
                let a = index_other_than(sn, i, &mut ctx.rng);
                let mut b = index_other_than(sn, i, &mut ctx.rng);
                while b == a {
                    b = index_other_than(sn, i, &mut ctx.rng);
                }
                let [r1, r2, r3] = simplex3(&mut ctx.rng);
                let (xa, xb) = (&st.food.sources[a].x, &st.food.sources[b].x);
                let moved = |j: usize| eq13(form, [r1, r2, r3], x[j], guide[j], xa[j], xb[j]);
                if let Some(run) = maybe_run(s.run_moves, |r| r.employed, v.len(), &mut ctx.rng) {
                    let len = run.len();
                    for (i, j) in run.enumerate() {
                        v[j] = x[j] + taper.weight(i, len) * (moved(j) - x[j]);
                    }
                    clamp_to_bounds(v, &bounds);
                    continue;
                }
                let forced = ctx.rng.random_range(0..v.len());
                if rate <= 0.0 {
                    // Only the forced coordinate changes, and no draw is made per coordinate.
                    v[forced] = moved(forced);
                } else {
                    for (j, vj) in v.iter_mut().enumerate() {
                        if j != forced && rate < 1.0 && ctx.rng.random::<f64>() >= rate {
                            continue;
                        }
                        *vj = moved(j);
                    }
                }
                clamp_to_bounds(v, &bounds);
            }
        }
    }
    evaluate_and_select(s, st, ctx)?;

    // Onlooker bees (step 4): sources drawn by eq. 3 (or by rank and crowding), moved
    // by eq. 2 with a colony (or archive) neighbour.
    st.chosen.clear();
    match s.onlooker_selection {
        OnlookerSelection::DominanceCount => {
            weights_from_counts(&st.food.sources, &mut st.counts, &mut st.weights);
            let total: f64 = st.weights.iter().sum();
            for _ in 0..sn {
                let i = roulette(&st.weights, total, &mut ctx.rng);
                st.chosen.push(i);
            }
        }
        OnlookerSelection::RankCrowding => {
            st.ranking.compute(&st.food.sources);
            let (rank, crowding) = (st.ranking.rank(), st.ranking.crowding());
            for _ in 0..sn {
                let a = ctx.rng.random_range(0..sn);
                let b = ctx.rng.random_range(0..sn);
                let better = rank[b] < rank[a] || (rank[b] == rank[a] && crowding[b] > crowding[a]);
                st.chosen.push(if better { b } else { a });
            }
        }
    }
    if s.onlooker_neighbour == OnlookerNeighbour::Archive
        || s.onlooker_base == OnlookerBase::Archive
    {
        refresh_guide_crowding(s, st);
    }
    let onlooker_rate = s
        .onlooker_schedule
        .map(|r| r.rate(progress, spent, dimension));
    prepare_candidates(st);
    for c in 0..sn {
        let i = st.chosen[c];
        let v = &mut st.candidates[c].x;
        let x = match s.onlooker_base {
            OnlookerBase::Source => &st.food.sources[i].x,
            OnlookerBase::Archive => {
                &st.archive.members()[pick_guide(s.guide, &st.guide_crowding, &mut ctx.rng)].x
            }
        };
        v.copy_from_slice(x);
        let neighbour = match s.onlooker_neighbour {
            OnlookerNeighbour::Colony => &st.food.sources[index_other_than(sn, i, &mut ctx.rng)].x,
            OnlookerNeighbour::Archive => {
                &st.archive.members()[pick_guide(s.guide, &st.guide_crowding, &mut ctx.rng)].x
            }
        };
        if let Some(run) = maybe_run(s.run_moves, |r| r.onlooker, v.len(), &mut ctx.rng) {
            let taper = s.run_moves.map(|r| r.taper).unwrap_or_default();
            abc_run_move(v, x, neighbour, run, taper, &bounds, &mut ctx.rng);
            continue;
        }
        match onlooker_rate {
            None => abc_move(v, x, neighbour, s.dims_per_move, &bounds, &mut ctx.rng),
            Some(rate) => {
                abc_move_rate(v, x, neighbour, rate, &bounds, &mut ctx.rng);
            }
        }
    }
    evaluate_and_select(s, st, ctx)?;

    // Scouts (step 6), then the archive is pruned (steps 5 and 7).
    let fresh = if s.scout_line > 0.0 {
        line_scouts(s, st, ctx, &bounds)?
    } else {
        st.food.scouts(s.limit, false, ctx)?
    };
    for i in fresh {
        st.archive.offer(&st.food.sources[i]);
    }
    st.archive.prune();
    Ok(())
}

/// The run of a coupled move ([`RunMoves`]) with the probability `share(r)`, for a
/// vector of `d` coordinates; `None` without a draw when there are no run moves (or the
/// probability is 0), so a colony without them draws only what its other moves draw.
fn maybe_run(
    runs: Option<RunMoves>,
    share: impl Fn(&RunMoves) -> f64,
    d: usize,
    rng: &mut crate::driver::Rng,
) -> Option<std::ops::Range<usize>> {
    let r = runs?;
    let p = share(&r);
    if p <= 0.0 || rng.random::<f64>() >= p {
        return None;
    }
    draw_run(r.first, d, r.longest, rng)
}

/// Scouts (step 6) that restart with probability `s.scout_line` on a line through two
/// neighbouring archive members and by eq. 1 otherwise. Returns the restarted sources.
fn line_scouts<P: Problem + ?Sized>(
    s: &ColonySettings,
    st: &mut ColonyState,
    ctx: &mut Context<'_, P>,
    bounds: &[(f64, f64)],
) -> Result<Vec<usize>> {
    let mut abandoned: Vec<usize> = (0..st.food.len())
        .filter(|&i| st.food.trials[i] > s.limit)
        .collect();
    if abandoned.is_empty() {
        return Ok(abandoned);
    }
    refresh_guide_crowding(s, st);
    let mut fresh = Vec::with_capacity(abandoned.len());
    for _ in 0..abandoned.len() {
        if st.archive.len() > 1 && ctx.rng.random::<f64>() < s.scout_line {
            let g = pick_guide(s.guide, &st.guide_crowding, &mut ctx.rng);
            let h = nearest_member(&st.archive, g, &mut ctx.rng);
            let (xg, xh) = (&st.archive.members()[g].x, &st.archive.members()[h].x);
            let phi: f64 = ctx.rng.random_range(-1.0..=1.0);
            let mut x: Vec<f64> = xg.iter().zip(xh).map(|(a, b)| a + phi * (a - b)).collect();
            clamp_to_bounds(&mut x, bounds);
            fresh.push(Solution::unevaluated(x, ctx.n_objectives()));
        } else {
            fresh.push(ctx.random_solution());
        }
    }
    let evaluated = ctx.evaluate(&mut fresh)?;
    abandoned.truncate(evaluated);
    for (&i, sol) in abandoned.iter().zip(fresh) {
        st.food.sources[i] = sol;
        st.food.trials[i] = 0;
    }
    Ok(abandoned)
}

fn prepare_candidates(st: &mut ColonyState) {
    let n = st.chosen.len();
    let template = &st.food.sources[0];
    st.candidates.resize_with(n, || template.clone());
}

/// Evaluates the candidates of `st.chosen`, applies greedy selection in order and offers
/// every evaluated candidate to the archive (pruning waits for the end of the cycle).
fn evaluate_and_select<P: Problem + ?Sized>(
    s: &ColonySettings,
    st: &mut ColonyState,
    ctx: &mut Context<'_, P>,
) -> Result<()> {
    let count = st.chosen.len();
    let n = ctx.evaluate(&mut st.candidates[..count])?;
    for c in 0..n {
        if s.incomparable == IncomparableRule::AcceptIfArchived {
            let entered = st.archive.offer(&st.candidates[c]);
            let rule = if entered {
                IncomparableRule::AcceptCandidate
            } else {
                IncomparableRule::KeepSource
            };
            st.food
                .greedy(st.chosen[c], &st.candidates[c], rule, &mut ctx.rng);
            continue;
        }
        st.food.greedy(
            st.chosen[c],
            &st.candidates[c],
            s.incomparable,
            &mut ctx.rng,
        );
        st.archive.offer(&st.candidates[c]);
    }
    Ok(())
}

/// Eq. 3 as ARCHITECTURE.md reads it ("Reading the paper"): fit_i = (dom(i) + 1) / SN, where dom(i) counts the colony
/// members i constrained-dominates; the `+1` makes an all-non-dominated colony uniform.
/// Probabilities are `fit_i / Σ fit`; `roulette` normalises, so the weights are dom(i)+1.
/// The counts come from [`domination_counts`] (O(n log n) for two feasible objectives).
pub fn onlooker_weights(sources: &[Solution], weights: &mut Vec<f64>) {
    weights_from_counts(sources, &mut Vec::with_capacity(sources.len()), weights);
}

/// [`onlooker_weights`] with the counts' buffer supplied (kept across cycles).
fn weights_from_counts(sources: &[Solution], counts: &mut Vec<usize>, weights: &mut Vec<f64>) {
    domination_counts(sources, counts);
    weights.clear();
    weights.extend(counts.iter().map(|&c| 1.0 + c as f64));
}

fn refresh_guide_crowding(s: &ColonySettings, st: &mut ColonyState) {
    st.guide_crowding.clear();
    match s.guide {
        GuideSelection::Uniform => st.guide_crowding.resize(st.archive.len(), 0.0),
        GuideSelection::CrowdingTournament if st.archive.is_sorted_two_objective() => {
            let points = st.archive.sorted_objectives().unwrap_or(&[]);
            crowding_distance_sorted2(
                |i| (points[i][0], points[i][1]),
                points.len(),
                &mut st.guide_crowding,
            );
        }
        GuideSelection::CrowdingTournament => {
            let points: Vec<&[f64]> = st
                .archive
                .members()
                .iter()
                .map(|m| m.objectives.as_slice())
                .collect();
            st.guide_crowding = crowding_distance(&points);
        }
    }
}

/// Eq. 13, the global neighbourhood search, on one coordinate: the source's value `x`, the
/// guide's `gbest` and two other sources' `xa`, `xb`, with weights `r` (uniform on the
/// simplex). As printed, `r1 x + r2 x_gbest + r3 (x_a − x_b)`; shift-invariant,
/// `x + r2 (x_gbest − x) + r3 (x_a − x_b)`.
#[inline]
fn eq13(form: GlobalForm, r: [f64; 3], x: f64, gbest: f64, xa: f64, xb: f64) -> f64 {
    let [r1, r2, r3] = r;
    match form {
        GlobalForm::AsPrinted => r1 * x + r2 * gbest + r3 * (xa - xb),
        GlobalForm::ShiftInvariant => x + r2 * (gbest - x) + r3 * (xa - xb),
    }
}

/// The archive member nearest to member `g` in objective space (other than `g`; the
/// archive holds at least two). On the sorted two-objective archive, a neighbour along
/// the front (either side at random when both exist).
fn nearest_member(archive: &Archive, g: usize, rng: &mut crate::driver::Rng) -> usize {
    let n = archive.len();
    if archive.is_sorted_two_objective() {
        return if g == 0 {
            1
        } else if g + 1 == n || rng.random::<bool>() {
            g - 1
        } else {
            g + 1
        };
    }
    let members = archive.members();
    let fg = &members[g].objectives;
    let mut best = (f64::INFINITY, if g == 0 { 1 } else { 0 });
    for (h, m) in members.iter().enumerate() {
        if h == g {
            continue;
        }
        let d = squared_distance(&m.objectives, fg);
        if d < best.0 {
            best = (d, h);
        }
    }
    best.1
}

/// The squared Euclidean distance of two objective vectors.
fn squared_distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum()
}

/// The archive member nearest to the objective vector `f` (Euclidean), ignoring members
/// with exactly these objectives; `None` if there is none.
fn nearest_to(archive: &Archive, f: &[f64]) -> Option<usize> {
    if let (Some(keys), [f0, f1]) = (archive.sorted_objectives(), f) {
        return nearest_in_sorted(keys, [*f0, *f1]);
    }
    let mut best: Option<(f64, usize)> = None;
    for (h, m) in archive.members().iter().enumerate() {
        let d = squared_distance(&m.objectives, f);
        if d > 0.0 && best.is_none_or(|(bd, _)| d < bd) {
            best = Some((d, h));
        }
    }
    best.map(|(_, h)| h)
}

/// [`nearest_to`] on a two-objective archive sorted by the first objective: a binary
/// search for `f`'s place, then outwards on both sides until the first objective alone is
/// farther than the best so far — O(log n) for a front, where the scan is O(n). Same
/// answer, ties included (the lowest index among equally near members).
fn nearest_in_sorted(keys: &[[f64; 2]], f: [f64; 2]) -> Option<usize> {
    let consider = |h: usize, best: &mut Option<(f64, usize)>| {
        let k = keys[h];
        let d = 0.0 + (k[0] - f[0]) * (k[0] - f[0]) + (k[1] - f[1]) * (k[1] - f[1]);
        if d > 0.0 && best.is_none_or(|(bd, bh)| d < bd || (d == bd && h < bh)) {
            *best = Some((d, h));
        }
    };
    let far = |h: usize, best: &Option<(f64, usize)>| {
        let gap = keys[h][0] - f[0];
        best.is_some_and(|(bd, _)| gap * gap > bd)
    };
    let mut best: Option<(f64, usize)> = None;
    let start = keys.partition_point(|k| k[0] < f[0]);
    for h in start..keys.len() {
        if far(h, &best) {
            break;
        }
        consider(h, &mut best);
    }
    for h in (0..start).rev() {
        if far(h, &best) {
            break;
        }
        consider(h, &mut best);
    }
    best.map(|(_, h)| h)
}

fn pick_guide(rule: GuideSelection, crowding: &[f64], rng: &mut crate::driver::Rng) -> usize {
    let n = crowding.len();
    let a = rng.random_range(0..n);
    match rule {
        GuideSelection::Uniform => a,
        GuideSelection::CrowdingTournament => {
            let b = rng.random_range(0..n);
            if crowding[b] > crowding[a] {
                b
            } else {
                a
            }
        }
    }
}

#[cfg(test)]
mod tests;

#[cfg(test)]
mod run_tests;
