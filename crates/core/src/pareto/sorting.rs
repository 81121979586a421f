//! Fast non-dominated sorting (Deb, Pratap, Agarwal & Meyarivan 2002).

use super::dominance::{constrained_dominance, Dominance};
use crate::solution::Solution;

/// Sorts `set` into fronts under constrained dominance: front 0 holds the members no
/// other member dominates, front 1 those dominated only by front 0, and so on. Returns
/// the indices of each front in increasing index order. O(M N²).
pub fn fast_non_dominated_sort(set: &[Solution]) -> Vec<Vec<usize>> {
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
            .map(|&(a, b, cv)| Solution { x: vec![], objectives: vec![a, b], violation: cv })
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
                .filter(|&i| !remaining.iter().any(|&j| constrained_dominates(&set[j], &set[i])))
                .collect();
            remaining.retain(|i| !front.contains(i));
            fronts.push(front);
        }
        fronts
    }

    #[test]
    fn hand_made_fronts() {
        let set = set_from(&[(1.0, 4.0, 0.0), (2.0, 2.0, 0.0), (3.0, 3.0, 0.0), (0.0, 0.0, 1.0)]);
        assert_eq!(fast_non_dominated_sort(&set), vec![vec![0, 1], vec![2], vec![3]]);
    }

    proptest! {
        #[test]
        fn equals_brute_force(points in prop::collection::vec(
            (0u8..6, 0u8..6, prop_oneof![Just(0.0), 0.0f64..2.0]), 0..40)) {
            let set = set_from(&points.iter().map(|&(a, b, cv)| (a as f64, b as f64, cv)).collect::<Vec<_>>());
            prop_assert_eq!(fast_non_dominated_sort(&set), brute_force_fronts(&set));
        }
    }
}
