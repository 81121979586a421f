//! The bounded external archive (paper §3.1.1 and §3.1.2).
//!
//! The archive holds mutually non-dominated solutions under Deb's constrained dominance.
//! After each update it is pruned in two steps:
//! 1. **Neighbourhood-radius pruning** (§3.1.1, Figure 1): in objective space normalised
//!    by the archive's own extremes, a member closer than `neighbourhood_radius` to a
//!    member already kept (scanning in lexicographic objective order, the extremes of
//!    every objective kept first) is dropped.
//! 2. **Iterative crowding truncation** (§3.1.2): while the archive holds more than
//!    `capacity` members, the member with the smallest crowding distance is removed and
//!    the crowding distances of the rest are brought up to date.

use super::crowding::crowding_distance;
use super::dominance::{constrained_dominance, Dominance};
use crate::error::{Error, Result};
use crate::solution::Solution;
use serde::{Deserialize, Serialize};

/// Size and pruning of an [`Archive`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ArchiveConfig {
    /// Maximum number of members kept after pruning.
    pub capacity: usize,
    /// Neighbourhood radius R_n in normalised objective space (§3.1.1); `0` disables
    /// radius pruning.
    pub neighbourhood_radius: f64,
}

impl ArchiveConfig {
    /// An archive of `capacity` members without radius pruning.
    pub fn with_capacity(capacity: usize) -> Self {
        Self { capacity, neighbourhood_radius: 0.0 }
    }

    /// Checks that the capacity is positive and the radius finite and non-negative.
    pub fn validate(&self) -> Result<()> {
        if self.capacity == 0 {
            return Err(Error::InvalidConfig("archive capacity must be positive".into()));
        }
        if !(self.neighbourhood_radius >= 0.0) || !self.neighbourhood_radius.is_finite() {
            return Err(Error::InvalidConfig(format!(
                "neighbourhood radius must be finite and >= 0, got {}",
                self.neighbourhood_radius
            )));
        }
        Ok(())
    }
}

/// A bounded set of mutually non-dominated solutions.
#[derive(Clone, Debug)]
pub struct Archive {
    config: ArchiveConfig,
    members: Vec<Solution>,
}

impl Archive {
    /// An empty archive.
    pub fn new(config: ArchiveConfig) -> Self {
        Self { config, members: Vec::with_capacity(config.capacity + 1) }
    }

    /// The configuration.
    pub fn config(&self) -> &ArchiveConfig {
        &self.config
    }

    /// The members, in no particular order.
    pub fn members(&self) -> &[Solution] {
        &self.members
    }

    /// Number of members.
    pub fn len(&self) -> usize {
        self.members.len()
    }

    /// `true` when the archive holds nothing.
    pub fn is_empty(&self) -> bool {
        self.members.is_empty()
    }

    /// Offers one candidate without pruning: it enters when no member dominates it and no
    /// member has the same objective vector and violation; the members it dominates leave.
    /// Returns whether it entered.
    pub fn offer(&mut self, candidate: &Solution) -> bool {
        for m in &self.members {
            match constrained_dominance(m, candidate) {
                Dominance::First => return false,
                Dominance::Neither
                    if m.violation == candidate.violation
                        && m.objectives == candidate.objectives =>
                {
                    return false
                }
                _ => {}
            }
        }
        self.members.retain(|m| constrained_dominance(candidate, m) != Dominance::First);
        self.members.push(candidate.clone());
        true
    }

    /// Offers every candidate, then prunes (radius, then crowding truncation). Returns
    /// how many candidates entered (some may have been pruned again).
    pub fn update<'a>(&mut self, candidates: impl IntoIterator<Item = &'a Solution>) -> usize {
        let entered = candidates.into_iter().filter(|c| self.offer(c)).count();
        if entered > 0 {
            self.prune();
        }
        entered
    }

    /// Applies radius pruning and then crowding truncation down to the capacity.
    pub fn prune(&mut self) {
        if self.config.neighbourhood_radius > 0.0 && self.members.len() > 2 {
            self.prune_by_radius();
        }
        if self.members.len() > self.config.capacity {
            truncate_by_crowding(&mut self.members, self.config.capacity);
        }
    }

    fn prune_by_radius(&mut self) {
        let n = self.members.len();
        let m = self.members[0].objectives.len();
        let (lo, hi) = extremes(&self.members, m);
        let normalised = |s: &Solution, k: usize| {
            let span = hi[k] - lo[k];
            if span > 0.0 {
                (s.objectives[k] - lo[k]) / span
            } else {
                0.0
            }
        };
        let mut order: Vec<usize> = (0..n).collect();
        // Extremes first, so that the span of the front survives pruning.
        let is_extreme = |i: usize| {
            (0..m).any(|k| {
                let v = self.members[i].objectives[k];
                v == lo[k] || v == hi[k]
            })
        };
        order.sort_by(|&a, &b| {
            is_extreme(b)
                .cmp(&is_extreme(a))
                .then_with(|| lexicographic(&self.members[a], &self.members[b]))
        });
        let r2 = self.config.neighbourhood_radius * self.config.neighbourhood_radius;
        let mut kept: Vec<usize> = Vec::with_capacity(n);
        for &i in &order {
            let close = kept.iter().any(|&j| {
                let d2: f64 = (0..m)
                    .map(|k| {
                        let d = normalised(&self.members[i], k) - normalised(&self.members[j], k);
                        d * d
                    })
                    .sum();
                d2 < r2
            });
            if !close || is_extreme(i) {
                kept.push(i);
            }
        }
        if kept.len() < n {
            kept.sort_unstable();
            let mut keep = vec![false; n];
            kept.iter().for_each(|&i| keep[i] = true);
            let mut idx = 0;
            self.members.retain(|_| {
                idx += 1;
                keep[idx - 1]
            });
        }
    }
}

fn lexicographic(a: &Solution, b: &Solution) -> std::cmp::Ordering {
    for (x, y) in a.objectives.iter().zip(&b.objectives) {
        match x.total_cmp(y) {
            std::cmp::Ordering::Equal => continue,
            other => return other,
        }
    }
    std::cmp::Ordering::Equal
}

fn extremes(set: &[Solution], m: usize) -> (Vec<f64>, Vec<f64>) {
    let mut lo = vec![f64::INFINITY; m];
    let mut hi = vec![f64::NEG_INFINITY; m];
    for s in set {
        for k in 0..m {
            lo[k] = lo[k].min(s.objectives[k]);
            hi[k] = hi[k].max(s.objectives[k]);
        }
    }
    (lo, hi)
}

/// Removes members one at a time, always the one with the smallest crowding distance
/// (ties: the later member), recomputing distances after every removal, until `capacity`
/// remain (paper §3.1.2). Two objectives (capacity >= 2) use an exact O(n) update of the two neighbours
/// per removal; more objectives recompute all distances.
pub fn truncate_by_crowding(members: &mut Vec<Solution>, capacity: usize) {
    if members.len() <= capacity {
        return;
    }
    if members[0].objectives.len() == 2 && capacity >= 2 {
        truncate_two_objectives(members, capacity);
        return;
    }
    while members.len() > capacity {
        let points: Vec<&[f64]> = members.iter().map(|s| s.objectives.as_slice()).collect();
        let d = crowding_distance(&points);
        let worst = argmin_last(&d);
        members.swap_remove(worst);
    }
}

fn argmin_last(d: &[f64]) -> usize {
    let mut best = 0;
    for (i, v) in d.iter().enumerate() {
        if *v <= d[best] {
            best = i;
        }
    }
    best
}

/// Iterative crowding truncation for two objectives: along the front sorted by the first
/// objective, removing a member only changes the distances of its two neighbours.
fn truncate_two_objectives(members: &mut Vec<Solution>, capacity: usize) {
    let n = members.len();
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| lexicographic(&members[a], &members[b]).then(a.cmp(&b)));
    let f = |i: usize, k: usize| members[order[i]].objectives[k];
    let (lo0, hi0) = (f(0, 0), f(n - 1, 0));
    let (mut lo1, mut hi1) = (f64::INFINITY, f64::NEG_INFINITY);
    for i in 0..n {
        lo1 = lo1.min(f(i, 1));
        hi1 = hi1.max(f(i, 1));
    }
    let (span0, span1) = (hi0 - lo0, hi1 - lo1);
    let gap = |a: f64, b: f64, span: f64| if span > 0.0 { (b - a).abs() / span } else { 0.0 };
    // Doubly linked list over sorted positions.
    let mut prev: Vec<usize> = (0..n).map(|i| i.wrapping_sub(1)).collect();
    let mut next: Vec<usize> = (1..=n).collect();
    let mut alive = vec![true; n];
    let distance = |i: usize, prev: &[usize], next: &[usize]| -> f64 {
        if i == 0 || i == n - 1 {
            return f64::INFINITY;
        }
        let (p, q) = (prev[i], next[i]);
        gap(f(p, 0), f(q, 0), span0) + gap(f(p, 1), f(q, 1), span1)
    };
    let mut d: Vec<f64> = (0..n).map(|i| distance(i, &prev, &next)).collect();
    let mut count = n;
    while count > capacity {
        let mut worst = usize::MAX;
        for i in 0..n {
            if alive[i] && (worst == usize::MAX || d[i] < d[worst] || (d[i] == d[worst] && order[i] > order[worst])) {
                worst = i;
            }
        }
        alive[worst] = false;
        count -= 1;
        let (p, q) = (prev[worst], next[worst]);
        if p != usize::MAX {
            next[p] = q;
        }
        if q < n {
            prev[q] = p;
        }
        for i in [p, q] {
            if i < n && alive[i] {
                d[i] = distance(i, &prev, &next);
            }
        }
    }
    let mut keep = vec![false; n];
    for i in 0..n {
        if alive[i] {
            keep[order[i]] = true;
        }
    }
    let mut idx = 0;
    members.retain(|_| {
        idx += 1;
        keep[idx - 1]
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pareto::dominance::constrained_dominates;
    use proptest::prelude::*;

    fn sol(f: Vec<f64>, cv: f64) -> Solution {
        Solution { x: vec![], objectives: f, violation: cv }
    }

    fn reference_truncation(mut members: Vec<Solution>, capacity: usize) -> Vec<Solution> {
        while members.len() > capacity {
            let points: Vec<&[f64]> = members.iter().map(|s| s.objectives.as_slice()).collect();
            let d = crowding_distance(&points);
            // Same tie rule as the fast path: the later member in sorted order ... use
            // smallest distance, ties by larger original index.
            let mut worst = 0;
            for i in 0..d.len() {
                if d[i] < d[worst] || (d[i] == d[worst] && i > worst) {
                    worst = i;
                }
            }
            members.remove(worst);
        }
        members
    }

    #[test]
    fn keeps_extremes_and_drops_crowded() {
        let mut a = Archive::new(ArchiveConfig::with_capacity(3));
        let pts = [[0.0, 1.0], [0.5, 0.5], [0.51, 0.49], [1.0, 0.0]];
        for p in pts {
            a.offer(&sol(p.to_vec(), 0.0));
        }
        a.prune();
        let mut got: Vec<Vec<f64>> = a.members().iter().map(|s| s.objectives.clone()).collect();
        got.sort_by(|x, y| x[0].total_cmp(&y[0]));
        assert_eq!(got.len(), 3);
        assert_eq!(got[0], vec![0.0, 1.0]);
        assert_eq!(got[2], vec![1.0, 0.0]);
    }

    #[test]
    fn radius_pruning_removes_near_duplicates() {
        let mut a = Archive::new(ArchiveConfig { capacity: 10, neighbourhood_radius: 0.05 });
        for p in [[0.0, 1.0], [0.5, 0.5], [0.501, 0.499], [1.0, 0.0]] {
            a.offer(&sol(p.to_vec(), 0.0));
        }
        a.prune();
        assert_eq!(a.len(), 3);
    }

    #[test]
    fn feasible_evicts_infeasible() {
        let mut a = Archive::new(ArchiveConfig::with_capacity(5));
        assert!(a.offer(&sol(vec![0.0, 0.0], 2.0)));
        assert!(a.offer(&sol(vec![0.0, 0.0], 1.0)));
        assert_eq!(a.len(), 1);
        assert!(a.offer(&sol(vec![9.0, 9.0], 0.0)));
        assert_eq!(a.len(), 1);
        assert!(a.members()[0].is_feasible());
        assert!(!a.offer(&sol(vec![9.0, 9.0], 0.0)), "duplicates are refused");
    }

    proptest! {
        #[test]
        fn archive_invariants(points in prop::collection::vec(
            (0.0f64..1.0, 0.0f64..1.0, prop_oneof![3 => Just(0.0), 1 => 0.0f64..1.0]), 1..120),
            capacity in 1usize..30, radius in prop_oneof![Just(0.0), 0.0f64..0.2]) {
            let mut a = Archive::new(ArchiveConfig { capacity, neighbourhood_radius: radius });
            for chunk in points.chunks(17) {
                let batch: Vec<Solution> = chunk.iter().map(|&(x, y, cv)| sol(vec![x, y], cv)).collect();
                a.update(batch.iter());
                prop_assert!(a.len() <= capacity);
                for p in a.members() {
                    for q in a.members() {
                        prop_assert!(!constrained_dominates(p, q));
                    }
                }
            }
        }

        #[test]
        fn two_objective_truncation_matches_recomputation(
            xs in prop::collection::btree_set(0u32..10_000, 3..60), capacity in 2usize..20) {
            // A strictly decreasing front: y = 1 - x^2 style, distinct coordinates.
            let members: Vec<Solution> = xs.iter().map(|&x| {
                let x = x as f64 / 10_000.0;
                sol(vec![x, (1.0 - x).powi(2)], 0.0)
            }).collect();
            let mut fast = members.clone();
            truncate_by_crowding(&mut fast, capacity);
            let slow = reference_truncation(members, capacity);
            let key = |v: &Vec<Solution>| { let mut k: Vec<Vec<f64>> = v.iter().map(|s| s.objectives.clone()).collect(); k.sort_by(|a, b| a[0].total_cmp(&b[0])); k };
            prop_assert_eq!(key(&fast), key(&slow));
        }
    }
}
