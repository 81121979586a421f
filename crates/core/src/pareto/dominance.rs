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

/// Deb's constrained dominance (DESIGN "Core"): a feasible solution beats an infeasible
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

#[cfg(test)]
mod tests {
    use super::*;

    fn sol(f: &[f64], cv: f64) -> Solution {
        Solution { x: vec![], objectives: f.to_vec(), violation: cv }
    }

    #[test]
    fn pareto_dominance_known_cases() {
        assert!(pareto_dominates(&[1.0, 2.0], &[1.0, 3.0]));
        assert!(!pareto_dominates(&[1.0, 2.0], &[1.0, 2.0]));
        assert!(!pareto_dominates(&[1.0, 4.0], &[2.0, 3.0]));
        assert_eq!(compare_objectives(&[2.0, 3.0], &[1.0, 3.0]), Dominance::Second);
        assert_eq!(compare_objectives(&[1.0, 4.0], &[2.0, 3.0]), Dominance::Neither);
    }

    #[test]
    fn deb_rules() {
        let feasible_bad = sol(&[9.0, 9.0], 0.0);
        let infeasible_good = sol(&[0.0, 0.0], 0.5);
        let infeasible_worse = sol(&[0.0, 0.0], 1.5);
        assert_eq!(constrained_dominance(&feasible_bad, &infeasible_good), Dominance::First);
        assert_eq!(constrained_dominance(&infeasible_worse, &infeasible_good), Dominance::Second);
        assert_eq!(constrained_dominance(&infeasible_good, &infeasible_good), Dominance::Neither);
    }
}
