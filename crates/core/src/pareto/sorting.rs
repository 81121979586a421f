//! Fast non-dominated sorting (Deb, Pratap, Agarwal & Meyarivan 2002).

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
        fn two_objective_fast_path_equals_general(points in prop::collection::vec((0u8..10, 0u8..10), 0..120)) {
            let set = set_from(&points.iter().map(|&(a, b)| (a as f64, b as f64, 0.0)).collect::<Vec<_>>());
            prop_assert_eq!(sort_two_objectives(&set), general_sort(&set));
            prop_assert_eq!(fast_non_dominated_sort(&set), brute_force_fronts(&set));
        }
    }
}
