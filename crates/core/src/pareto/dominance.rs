//! Pareto dominance and Deb's constrained dominance.

use crate::solution::Solution;
use std::cmp::Ordering;

/// How two solutions compare under (constrained) dominance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dominance {
    /// The first dominates the second.
    First,
    /// The second dominates the first.
    Second,
    /// Neither dominates the other (mutually non-dominated, or equal).
    Neither,
}

/// Pareto dominance of objective vectors (minimised): `a` is no worse than `b` in every
/// objective and strictly better in at least one.
#[inline]
pub fn pareto_dominates(a: &[f64], b: &[f64]) -> bool {
    let mut strictly = false;
    for (x, y) in a.iter().zip(b) {
        if x > y {
            return false;
        }
        if x < y {
            strictly = true;
        }
    }
    strictly
}

/// Compares two objective vectors under Pareto dominance.
#[inline]
pub fn compare_objectives(a: &[f64], b: &[f64]) -> Dominance {
    let (mut a_better, mut b_better) = (false, false);
    for (x, y) in a.iter().zip(b) {
        match x.partial_cmp(y) {
            Some(Ordering::Less) => a_better = true,
            Some(Ordering::Greater) => b_better = true,
            _ => {}
        }
        if a_better && b_better {
            return Dominance::Neither;
        }
    }
    match (a_better, b_better) {
        (true, false) => Dominance::First,
        (false, true) => Dominance::Second,
        _ => Dominance::Neither,
    }
}

/// Deb's constrained dominance (ARCHITECTURE.md, "Core"): a feasible solution beats an infeasible
/// one; of two infeasible ones the smaller violation wins; of two feasible ones, Pareto
/// dominance decides.
#[inline]
pub fn constrained_dominance(a: &Solution, b: &Solution) -> Dominance {
    match (a.is_feasible(), b.is_feasible()) {
        (true, false) => Dominance::First,
        (false, true) => Dominance::Second,
        (false, false) => match a.violation.partial_cmp(&b.violation) {
            Some(Ordering::Less) => Dominance::First,
            Some(Ordering::Greater) => Dominance::Second,
            _ => Dominance::Neither,
        },
        (true, true) => compare_objectives(&a.objectives, &b.objectives),
    }
}

/// `true` when `a` constrained-dominates `b`.
#[inline]
pub fn constrained_dominates(a: &Solution, b: &Solution) -> bool {
    constrained_dominance(a, b) == Dominance::First
}

/// Whether `candidate` may join `members`, a set of mutually non-dominated solutions
/// under [`constrained_dominance`]: no member dominates it, and none has the same
/// objective vector and violation.
pub(crate) fn may_join(members: &[Solution], candidate: &Solution) -> bool {
    members
        .iter()
        .all(|m| match constrained_dominance(m, candidate) {
            Dominance::First => false,
            Dominance::Neither => {
                !(m.violation == candidate.violation && m.objectives == candidate.objectives)
            }
            Dominance::Second => true,
        })
}

/// For every member of `set`, how many members of `set` it constrained-dominates
/// (`dom(i)` of paper eq. 3), written to `counts`.
///
/// When every member is feasible with two finite objectives this takes O(n log n): a
/// sweep in decreasing first objective with a Fenwick tree over the ranks of the second
/// counts the members weakly worse in both objectives, minus the exact duplicates (which
/// neither dominates). Otherwise it is the plain O(n²) count. Both give the same counts.
pub fn domination_counts(set: &[Solution], counts: &mut Vec<usize>) {
    counts.clear();
    let two_d = set.iter().all(|s| {
        s.is_feasible() && s.objectives.len() == 2 && s.objectives.iter().all(|v| v.is_finite())
    });
    if two_d && set.len() > 8 {
        domination_counts_2d(set, counts);
    } else {
        counts.extend(
            set.iter()
                .map(|a| set.iter().filter(|b| constrained_dominates(a, b)).count()),
        );
    }
}

fn domination_counts_2d(set: &[Solution], counts: &mut Vec<usize>) {
    let n = set.len();
    let f = |i: usize, k: usize| set[i].objectives[k];
    let cmp = |a: f64, b: f64| a.partial_cmp(&b).unwrap_or(Ordering::Equal);
    // Ranks of the second objective (equal values share a rank).
    let mut values: Vec<f64> = (0..n).map(|i| f(i, 1)).collect();
    values.sort_by(|a, b| cmp(*a, *b));
    values.dedup_by(|a, b| a == b);
    let rank = |v: f64| values.partition_point(|&u| u < v);
    let m = values.len();
    // Sweep in decreasing (f1, f2): runs of equal (f1, f2) are contiguous.
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| cmp(f(b, 0), f(a, 0)).then(cmp(f(b, 1), f(a, 1))));
    let mut tree = vec![0usize; m + 1];
    let mut inserted = 0usize;
    counts.resize(n, 0);
    let mut g = 0;
    while g < n {
        // The group of equal f1 [g, h).
        let mut h = g;
        while h < n && f(order[h], 0) == f(order[g], 0) {
            let mut pos = rank(f(order[h], 1)) + 1;
            while pos <= m {
                tree[pos] += 1;
                pos += pos & pos.wrapping_neg();
            }
            inserted += 1;
            h += 1;
        }
        // Within the group, duplicates of (f1, f2) are runs.
        let mut a = g;
        while a < h {
            let mut b = a;
            while b < h && f(order[b], 1) == f(order[a], 1) {
                b += 1;
            }
            // Members with f2 < this f2 among those inserted (f1 >= this f1).
            let mut below = 0;
            let mut pos = rank(f(order[a], 1));
            while pos > 0 {
                below += tree[pos];
                pos -= pos & pos.wrapping_neg();
            }
            let weakly_worse = inserted - below;
            for &i in &order[a..b] {
                counts[i] = weakly_worse - (b - a);
            }
            a = b;
        }
        g = h;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sol(f: &[f64], cv: f64) -> Solution {
        Solution {
            x: vec![],
            objectives: f.to_vec(),
            violation: cv,
        }
    }

    #[test]
    fn pareto_dominance_known_cases() {
        assert!(pareto_dominates(&[1.0, 2.0], &[1.0, 3.0]));
        assert!(!pareto_dominates(&[1.0, 2.0], &[1.0, 2.0]));
        assert!(!pareto_dominates(&[1.0, 4.0], &[2.0, 3.0]));
        assert_eq!(
            compare_objectives(&[2.0, 3.0], &[1.0, 3.0]),
            Dominance::Second
        );
        assert_eq!(
            compare_objectives(&[1.0, 4.0], &[2.0, 3.0]),
            Dominance::Neither
        );
    }

    proptest::proptest! {
        #[test]
        fn fast_domination_counts_match_brute_force(points in proptest::collection::vec(
            (0u8..8, 0u8..8, proptest::prop_oneof![8 => proptest::strategy::Just(0.0), 1 => 0.0f64..1.0]), 0..80)) {
            let set: Vec<Solution> = points.iter().map(|&(a, b, cv)| sol(&[a as f64, b as f64], cv)).collect();
            let mut fast = Vec::new();
            domination_counts(&set, &mut fast);
            let slow: Vec<usize> = set.iter().map(|a| set.iter().filter(|b| constrained_dominates(a, b)).count()).collect();
            proptest::prop_assert_eq!(&fast, &slow);
            let feasible: Vec<Solution> = set.iter().map(|s| sol(&s.objectives, 0.0)).collect();
            domination_counts(&feasible, &mut fast);
            let slow: Vec<usize> = feasible.iter().map(|a| feasible.iter().filter(|b| constrained_dominates(a, b)).count()).collect();
            proptest::prop_assert_eq!(fast, slow);
        }

        /// Three objectives never take the two-objective sweep (which would ignore the
        /// third): counts equal the brute force on sets large enough for the fast path.
        #[test]
        fn three_objective_domination_counts_match_brute_force(points in proptest::collection::vec(
            (0u8..4, 0u8..4, 0u8..4), 9..40)) {
            let set: Vec<Solution> = points.iter().map(|&(a, b, c)| sol(&[a as f64, b as f64, c as f64], 0.0)).collect();
            let mut fast = Vec::new();
            domination_counts(&set, &mut fast);
            let slow: Vec<usize> = set.iter().map(|a| set.iter().filter(|b| constrained_dominates(a, b)).count()).collect();
            proptest::prop_assert_eq!(fast, slow);
        }
    }

    #[test]
    fn deb_rules() {
        let feasible_bad = sol(&[9.0, 9.0], 0.0);
        let infeasible_good = sol(&[0.0, 0.0], 0.5);
        let infeasible_worse = sol(&[0.0, 0.0], 1.5);
        assert_eq!(
            constrained_dominance(&feasible_bad, &infeasible_good),
            Dominance::First
        );
        assert_eq!(
            constrained_dominance(&infeasible_worse, &infeasible_good),
            Dominance::Second
        );
        assert_eq!(
            constrained_dominance(&infeasible_good, &infeasible_good),
            Dominance::Neither
        );
    }
}
