//! Fast non-dominated sorting (Deb, Pratap, Agarwal & Meyarivan 2002).

use super::crowding::{accumulate_crowding, crowding_distance};
use super::dominance::{constrained_dominance, Dominance};
use crate::solution::Solution;

/// Sorts `set` into fronts under constrained dominance: front 0 holds the members no
/// other member dominates, front 1 those dominated only by front 0, and so on. Returns
/// the indices of each front in increasing index order. O(M N²) in general; when every
/// member is feasible with two finite objectives, O(N log N) (Jensen 2003: in lexicographic
/// order, each point joins the first front whose latest member does not dominate it).
pub fn fast_non_dominated_sort(set: &[Solution]) -> Vec<Vec<usize>> {
    let eligible = |s: &Solution| {
        s.is_feasible() && s.objectives.len() == 2 && s.objectives.iter().all(|v| v.is_finite())
    };
    if set.len() > 8 && set.iter().all(eligible) {
        return sort_two_objectives(set);
    }
    general_sort(set)
}

/// Non-dominated sorting of feasible two-objective points (Jensen 2003): in
/// lexicographic order, each point joins the first front whose latest member does not
/// dominate it. A front's latest member has the front's smallest second objective among
/// the points seen so far, so it alone decides; the fronts' latest members dominate a
/// given point for a prefix of the fronts, found by binary search. Same fronts as the
/// general O(N²) sort (proptest below).
fn sort_two_objectives(set: &[Solution]) -> Vec<Vec<usize>> {
    let f = |i: usize| (set[i].objectives[0], set[i].objectives[1]);
    let cmp = |a: f64, b: f64| a.partial_cmp(&b).unwrap_or(std::cmp::Ordering::Equal);
    let mut order: Vec<usize> = (0..set.len()).collect();
    order.sort_by(|&a, &b| cmp(f(a).0, f(b).0).then(cmp(f(a).1, f(b).1)));
    let mut fronts: Vec<Vec<usize>> = Vec::new();
    let mut tails: Vec<(f64, f64)> = Vec::new();
    for &i in &order {
        let p = f(i);
        let dominates = |t: &(f64, f64)| t.0 <= p.0 && t.1 <= p.1 && (t.0 < p.0 || t.1 < p.1);
        let k = tails.partition_point(dominates);
        if k == fronts.len() {
            fronts.push(Vec::new());
            tails.push(p);
        }
        fronts[k].push(i);
        tails[k] = p;
    }
    for front in &mut fronts {
        front.sort_unstable();
    }
    fronts
}

fn general_sort(set: &[Solution]) -> Vec<Vec<usize>> {
    let n = set.len();
    let mut dominated_by_count = vec![0usize; n];
    let mut dominates: Vec<Vec<usize>> = vec![Vec::new(); n];
    for i in 0..n {
        for j in (i + 1)..n {
            match constrained_dominance(&set[i], &set[j]) {
                Dominance::First => {
                    dominates[i].push(j);
                    dominated_by_count[j] += 1;
                }
                Dominance::Second => {
                    dominates[j].push(i);
                    dominated_by_count[i] += 1;
                }
                Dominance::Neither => {}
            }
        }
    }
    let mut fronts = Vec::new();
    let mut current: Vec<usize> = (0..n).filter(|&i| dominated_by_count[i] == 0).collect();
    while !current.is_empty() {
        let mut next = Vec::new();
        for &i in &current {
            for &j in &dominates[i] {
                dominated_by_count[j] -= 1;
                if dominated_by_count[j] == 0 {
                    next.push(j);
                }
            }
        }
        next.sort_unstable();
        fronts.push(current);
        current = next;
    }
    fronts
}

/// The front index (rank, 0 = best) of every member of `set`.
pub fn ranks(set: &[Solution]) -> Vec<usize> {
    let mut rank = vec![0; set.len()];
    for (r, front) in fast_non_dominated_sort(set).iter().enumerate() {
        for &i in front {
            rank[i] = r;
        }
    }
    rank
}

/// Reusable buffers for the non-dominated rank and the crowding distance within its front
/// of every member of a set (NSGA-II's crowded comparison, paper §3.1.2), computed by
/// [`RankCrowding::compute`] once per cycle without allocating after the first call.
///
/// When every member is feasible with two finite objectives, `compute` takes
/// O(n log n): one lexicographic sort and Jensen's sweep give the ranks, and each front's
/// per-objective orders are its subsequences of that sort, so crowding needs no sort per
/// front. Otherwise it runs the general [`fast_non_dominated_sort`] and
/// [`crowding_distance`] per front. Both give the same ranks and the same distances, bit
/// for bit (proptest `rank_crowding_fast_path_equals_general`).
#[derive(Clone, Debug, Default)]
pub struct RankCrowding {
    rank: Vec<usize>,
    crowding: Vec<f64>,
    /// The members' two objectives.
    points: Vec<(f64, f64)>,
    /// The lexicographic sort keys (see `compute_two_objectives`).
    keys: Vec<(i64, i64, i64, usize)>,
    /// The members in lexicographic objective order.
    order: Vec<usize>,
    /// The latest member of every front so far (Jensen's sweep).
    tails: Vec<(f64, f64)>,
    /// Where each front starts in `by_front` (one more entry than there are fronts).
    starts: Vec<usize>,
    /// The next free position of every front in `by_front`.
    cursor: Vec<usize>,
    /// The members grouped by front, each front in lexicographic order.
    by_front: Vec<usize>,
    /// One front in increasing second objective.
    order1: Vec<usize>,
}

impl RankCrowding {
    /// Empty buffers.
    pub fn new() -> Self {
        Self::default()
    }

    /// The front index (0 = first front) of every member of the last computed set.
    pub fn rank(&self) -> &[usize] {
        &self.rank
    }

    /// The crowding distance of every member of the last computed set within its front,
    /// as [`crowding_distance`] gives it for the front's objective vectors in increasing
    /// member order.
    pub fn crowding(&self) -> &[f64] {
        &self.crowding
    }

    /// Computes the rank and the crowding distance of every member of `set` under
    /// constrained dominance.
    pub fn compute(&mut self, set: &[Solution]) {
        let eligible = |s: &Solution| {
            s.is_feasible() && s.objectives.len() == 2 && s.objectives.iter().all(|v| v.is_finite())
        };
        if set.iter().all(eligible) {
            self.compute_two_objectives(set);
        } else {
            self.compute_general(set);
        }
    }

    /// The general path: fronts by [`fast_non_dominated_sort`] (members in increasing order).
    fn compute_general(&mut self, set: &[Solution]) {
        self.assign_fronts(set, &fast_non_dominated_sort(set));
    }

    /// Ranks and crowding distances from the `fronts` of `set` (best first, together
    /// holding every member once): a member's rank is its front's index, its distance
    /// [`crowding_distance`]'s on that front's points in the front's member order.
    fn assign_fronts(&mut self, set: &[Solution], fronts: &[Vec<usize>]) {
        self.rank.clear();
        self.rank.resize(set.len(), 0);
        self.crowding.clear();
        self.crowding.resize(set.len(), 0.0);
        for (r, front) in fronts.iter().enumerate() {
            let points: Vec<&[f64]> = front
                .iter()
                .map(|&i| set[i].objectives.as_slice())
                .collect();
            for (&i, d) in front.iter().zip(crowding_distance(&points)) {
                self.rank[i] = r;
                self.crowding[i] = d;
            }
        }
    }

    /// The two-objective path (feasible, finite). The lexicographic order breaks ties of
    /// equal objective values by `total_cmp` of the first objective and then by index, so
    /// that within a front (where equal first objectives mean equal points) it is exactly
    /// the order [`crowding_distance`] sorts the front into for the first objective. For
    /// the second objective the front's reversed order is re-sorted with that function's
    /// comparator, which costs O(n) on the almost sorted input.
    fn compute_two_objectives(&mut self, set: &[Solution]) {
        let n = set.len();
        self.points.clear();
        self.points
            .extend(set.iter().map(|s| (s.objectives[0], s.objectives[1])));
        // Sort keys: both objectives with -0.0 made +0.0 (so the integer order is the
        // numeric one of finite values), then the first objective's `total_cmp` order,
        // then the index.
        self.keys.clear();
        self.keys.extend(
            self.points
                .iter()
                .enumerate()
                .map(|(i, &(a, b))| (total_key(a + 0.0), total_key(b + 0.0), total_key(a), i)),
        );
        self.keys.sort_unstable();
        self.order.clear();
        self.order.extend(self.keys.iter().map(|k| k.3));
        let points = &self.points;
        let f = |i: usize| points[i];
        // Jensen's sweep (as `sort_two_objectives`).
        self.rank.clear();
        self.rank.resize(n, 0);
        self.tails.clear();
        for &i in &self.order {
            let p = f(i);
            let dominates = |t: &(f64, f64)| t.0 <= p.0 && t.1 <= p.1 && (t.0 < p.0 || t.1 < p.1);
            let k = self.tails.partition_point(dominates);
            if k == self.tails.len() {
                self.tails.push(p);
            }
            self.tails[k] = p;
            self.rank[i] = k;
        }
        // Group by front, keeping the lexicographic order inside each (counting sort).
        let fronts = self.tails.len();
        self.starts.clear();
        self.starts.resize(fronts + 1, 0);
        for &r in &self.rank {
            self.starts[r + 1] += 1;
        }
        for r in 0..fronts {
            self.starts[r + 1] += self.starts[r];
        }
        self.by_front.clear();
        self.by_front.resize(n, 0);
        self.cursor.clear();
        self.cursor.extend_from_slice(&self.starts[..fronts]);
        for &i in &self.order {
            let r = self.rank[i];
            self.by_front[self.cursor[r]] = i;
            self.cursor[r] += 1;
        }
        self.crowding.clear();
        self.crowding.resize(n, 0.0);
        for r in 0..fronts {
            let front = &self.by_front[self.starts[r]..self.starts[r + 1]];
            let m = front.len();
            if m <= 2 {
                for &i in front {
                    self.crowding[i] = f64::INFINITY;
                }
                continue;
            }
            accumulate_crowding(&mut self.crowding, front, |i| f(i).0);
            self.order1.clear();
            self.order1.extend(front.iter().rev());
            self.order1
                .sort_by(|&a, &b| f(a).1.total_cmp(&f(b).1).then(a.cmp(&b)));
            accumulate_crowding(&mut self.crowding, &self.order1, |i| f(i).1);
        }
    }
}

/// An integer whose order is `f64::total_cmp`'s (the transformation `total_cmp` makes).
#[inline]
fn total_key(v: f64) -> i64 {
    let bits = v.to_bits() as i64;
    bits ^ ((((bits >> 63) as u64) >> 1) as i64)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pareto::dominance::constrained_dominates;
    use proptest::prelude::*;

    fn set_from(points: &[(f64, f64, f64)]) -> Vec<Solution> {
        points
            .iter()
            .map(|&(a, b, cv)| Solution {
                x: vec![],
                objectives: vec![a, b],
                violation: cv,
            })
            .collect()
    }

    /// Brute force: repeatedly peel off the members not dominated by any remaining one.
    fn brute_force_fronts(set: &[Solution]) -> Vec<Vec<usize>> {
        let mut remaining: Vec<usize> = (0..set.len()).collect();
        let mut fronts = Vec::new();
        while !remaining.is_empty() {
            let front: Vec<usize> = remaining
                .iter()
                .copied()
                .filter(|&i| {
                    !remaining
                        .iter()
                        .any(|&j| constrained_dominates(&set[j], &set[i]))
                })
                .collect();
            remaining.retain(|i| !front.contains(i));
            fronts.push(front);
        }
        fronts
    }

    /// `rc` holds the brute force's ranks of `set`, and in each front the crowding distances
    /// of that front alone, to the bit.
    fn rank_crowding_is_the_brute_force_one(
        rc: &RankCrowding,
        set: &[Solution],
    ) -> Result<(), TestCaseError> {
        let mut want = RankCrowding::new();
        want.assign_fronts(set, &brute_force_fronts(set));
        prop_assert_eq!(rc.rank(), want.rank());
        let bits = |d: &[f64]| d.iter().map(|d| d.to_bits()).collect::<Vec<_>>();
        prop_assert_eq!(bits(rc.crowding()), bits(want.crowding()));
        Ok(())
    }

    #[test]
    fn hand_made_fronts() {
        let set = set_from(&[
            (1.0, 4.0, 0.0),
            (2.0, 2.0, 0.0),
            (3.0, 3.0, 0.0),
            (0.0, 0.0, 1.0),
        ]);
        assert_eq!(
            fast_non_dominated_sort(&set),
            vec![vec![0, 1], vec![2], vec![3]]
        );
    }

    proptest! {
        #[test]
        fn equals_brute_force(points in prop::collection::vec(
            (0u8..6, 0u8..6, prop_oneof![Just(0.0), 0.0f64..2.0]), 0..40)) {
            let set = set_from(&points.iter().map(|&(a, b, cv)| (a as f64, b as f64, cv)).collect::<Vec<_>>());
            prop_assert_eq!(fast_non_dominated_sort(&set), brute_force_fronts(&set));
        }

        #[test]
        fn rank_crowding_fast_path_equals_general(
            points in prop::collection::vec((0u8..9, 0u8..9, any::<bool>(), any::<bool>()), 0..70),
            scale in prop_oneof![Just(1.0), 0.001f64..1000.0],
            shift in prop_oneof![Just(0.0), Just(-4.0)],
        ) {
            // A small grid gives ties in one objective, duplicates and many fronts; a
            // zero coordinate is sometimes -0.0 (equal to 0.0, ordered before it by
            // total_cmp); the shift makes values negative too (the planner's −safety).
            let value = |v: u8, negative_zero: bool| {
                let x = (v as f64 + shift) * scale * 0.37;
                if x == 0.0 && negative_zero { -0.0 } else { x }
            };
            let set = set_from(&points.iter()
                .map(|&(a, b, za, zb)| (value(a, za), value(b, zb), 0.0))
                .collect::<Vec<_>>());
            let mut fast = RankCrowding::new();
            fast.compute(&set);
            let mut general = RankCrowding::new();
            general.compute_general(&set);
            let bits = |v: &[f64]| v.iter().map(|d| d.to_bits()).collect::<Vec<_>>();
            prop_assert_eq!(fast.rank(), general.rank());
            prop_assert_eq!(bits(fast.crowding()), bits(general.crowding()));
            prop_assert_eq!(fast.rank().to_vec(), ranks(&set));
            // Reusing the buffers on another set gives the same as fresh ones.
            let half = &set[..set.len() / 2];
            fast.compute(half);
            general.compute_general(half);
            prop_assert_eq!(fast.rank(), general.rank());
            prop_assert_eq!(bits(fast.crowding()), bits(general.crowding()));
        }

        #[test]
        fn rank_crowding_with_infeasible_members_uses_the_general_path(points in prop::collection::vec(
            (0u8..6, 0u8..6, prop_oneof![3 => Just(0.0), 1 => 0.0f64..2.0]), 0..40)) {
            let set = set_from(&points.iter().map(|&(a, b, cv)| (a as f64, b as f64, cv)).collect::<Vec<_>>());
            let mut rc = RankCrowding::new();
            rc.compute(&set);
            prop_assert_eq!(rc.rank().to_vec(), ranks(&set));
            rank_crowding_is_the_brute_force_one(&rc, &set)?;
        }

        /// Three objectives take the general path (the two-objective sweep would ignore
        /// the third): ranks and crowding equal the brute force's.
        #[test]
        fn rank_crowding_of_three_objectives_is_the_general_one(points in prop::collection::vec(
            (0u8..4, 0u8..4, 0u8..4), 0..40)) {
            let set: Vec<Solution> = points.iter().map(|&(a, b, c)| Solution {
                x: vec![],
                objectives: vec![a as f64, b as f64, c as f64],
                violation: 0.0,
            }).collect();
            let mut rc = RankCrowding::new();
            rc.compute(&set);
            rank_crowding_is_the_brute_force_one(&rc, &set)?;
        }

        #[test]
        fn two_objective_fast_path_equals_general(points in prop::collection::vec((0u8..10, 0u8..10), 0..120)) {
            let set = set_from(&points.iter().map(|&(a, b)| (a as f64, b as f64, 0.0)).collect::<Vec<_>>());
            prop_assert_eq!(sort_two_objectives(&set), general_sort(&set));
            prop_assert_eq!(fast_non_dominated_sort(&set), brute_force_fronts(&set));
        }
    }
}
