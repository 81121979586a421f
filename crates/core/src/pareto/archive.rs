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
//!    the crowding distances of the rest are brought up to date. With
//!    [`Truncation::Hypervolume`] the member with the smallest hypervolume contribution
//!    is removed instead ([`super::contribution`]), which spreads fronts of three or more
//!    objectives better than crowding does.

use super::contribution::truncate_by_hypervolume;
use super::crowding::crowding_distance;
use super::dominance::{constrained_dominance, may_join, Dominance};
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
    /// The rule that picks the member to drop when the archive is over capacity.
    #[serde(default)]
    pub truncation: Truncation,
}

/// How an over-full [`Archive`] chooses the members it drops.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Truncation {
    /// Iterative crowding truncation (§3.1.2): the smallest crowding distance leaves.
    #[default]
    Crowding,
    /// For three or more objectives, iterative hypervolume-contribution truncation
    /// ([`crate::pareto::contribution::truncate_by_hypervolume`]): the member whose removal
    /// loses the least hypervolume leaves. Falls back to crowding while a member is
    /// infeasible or not finite. Two-objective archives keep crowding truncation, whose
    /// exact neighbour update along the sorted front spreads them well already.
    Hypervolume,
}

impl ArchiveConfig {
    /// An archive of `capacity` members without radius pruning.
    pub fn with_capacity(capacity: usize) -> Self {
        Self {
            capacity,
            neighbourhood_radius: 0.0,
            truncation: Truncation::Crowding,
        }
    }

    /// Checks that the capacity is positive and the radius finite and non-negative.
    pub fn validate(&self) -> Result<()> {
        if self.capacity == 0 {
            return Err(Error::InvalidConfig(
                "archive capacity must be positive".into(),
            ));
        }
        if !self.neighbourhood_radius.is_finite() || self.neighbourhood_radius < 0.0 {
            return Err(Error::InvalidConfig(format!(
                "neighbourhood radius must be finite and >= 0, got {}",
                self.neighbourhood_radius
            )));
        }
        Ok(())
    }
}

/// A bounded set of mutually non-dominated solutions.
///
/// **Two-objective fast path.** While every member is feasible with two finite
/// objectives, the members are kept sorted by the first objective (the second is then
/// strictly decreasing), so [`Archive::offer`] finds whether a candidate is dominated with
/// one binary search and the members it dominates as one contiguous run, and radius
/// pruning only looks at neighbours within `R_n` along the first objective. The result is
/// the same set the general O(n) scans give (proptests below compare them).
#[derive(Clone, Debug)]
pub struct Archive {
    config: ArchiveConfig,
    members: Vec<Solution>,
    /// `true` when every member is feasible with exactly two finite objectives; the
    /// members are then sorted by the first objective, ascending.
    sorted2: bool,
    /// While `sorted2`: the members' two objectives, in the members' order (a flat copy,
    /// so the binary searches of [`Archive::offer`] read one contiguous array).
    keys: Vec<[f64; 2]>,
    /// Evicted members kept for their allocations.
    spare: Vec<Solution>,
    /// The buffers of crowding truncation.
    scratch: PruneScratch,
}

impl Archive {
    /// An empty archive.
    pub fn new(config: ArchiveConfig) -> Self {
        Self {
            config,
            members: Vec::with_capacity(config.capacity + 1),
            sorted2: true,
            keys: Vec::with_capacity(config.capacity + 1),
            spare: Vec::new(),
            scratch: PruneScratch::default(),
        }
    }

    /// The configuration.
    pub fn config(&self) -> &ArchiveConfig {
        &self.config
    }

    /// The members. While every member is feasible with two finite objectives they are
    /// sorted by the first objective (ascending); otherwise in no particular order.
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

    /// `true` when the members are sorted by the first objective and the two-objective
    /// fast path is in use.
    pub fn is_sorted_two_objective(&self) -> bool {
        self.sorted2
    }

    /// While the two-objective fast path is in use ([`Archive::is_sorted_two_objective`]),
    /// the members' objective pairs in the members' order, as one contiguous slice;
    /// `None` otherwise.
    pub fn sorted_objectives(&self) -> Option<&[[f64; 2]]> {
        self.sorted2.then_some(self.keys.as_slice())
    }

    /// Offers one candidate without pruning: it enters when no member dominates it and no
    /// member has the same objective vector and violation; the members it dominates leave.
    /// Returns whether it entered.
    pub fn offer(&mut self, candidate: &Solution) -> bool {
        if self.sorted2 && fast_eligible(candidate) {
            return self.offer_sorted2(candidate);
        }
        let entered = self.offer_general(candidate);
        if entered {
            self.restore_order();
        }
        entered
    }

    /// The general O(n) offer (any number of objectives, constraints).
    fn offer_general(&mut self, candidate: &Solution) -> bool {
        if !may_join(&self.members, candidate) {
            return false;
        }
        self.members
            .retain(|m| constrained_dominance(candidate, m) != Dominance::First);
        let entry = self.fresh(candidate);
        self.members.push(entry);
        true
    }

    /// The two-objective offer on the sorted archive: O(log n) to decide, plus the
    /// shift of the members behind the insertion point.
    fn offer_sorted2(&mut self, c: &Solution) -> bool {
        let (c1, c2) = (c.objectives[0], c.objectives[1]);
        let keys = &self.keys;
        debug_assert_eq!(keys.len(), self.members.len());
        // Members with f1 <= c1 form a prefix; its last member has the smallest f2 of it.
        let p = keys.partition_point(|m| m[0] <= c1);
        if p > 0 && keys[p - 1][1] <= c2 {
            return false; // dominated by, or equal to, members[p - 1]
        }
        // Members with f1 >= c1 form a suffix from q (q <= p); those of it with f2 >= c2
        // (all dominated by c, none equal to it) are a run at its start.
        let q = keys[..p].partition_point(|m| m[0] < c1);
        let r = q + keys[q..].partition_point(|m| m[1] >= c2);
        if r > q {
            self.members[q].copy_from(c);
            self.keys[q] = [c1, c2];
            let evicted = self.members.drain(q + 1..r);
            self.spare.extend(evicted);
            self.spare.truncate(self.config.capacity);
            self.keys.drain(q + 1..r);
        } else {
            let entry = self.fresh(c);
            self.members.insert(q, entry);
            self.keys.insert(q, [c1, c2]);
        }
        true
    }

    /// A copy of `c`, reusing an evicted member's allocations when one is available.
    fn fresh(&mut self, c: &Solution) -> Solution {
        match self.spare.pop() {
            Some(mut s) => {
                s.copy_from(c);
                s
            }
            None => c.clone(),
        }
    }

    /// Re-establishes the sorted order when every member is fast-path eligible.
    fn restore_order(&mut self) {
        self.sorted2 = self.members.iter().all(fast_eligible);
        if self.sorted2 {
            self.members
                .sort_by(|a, b| a.objectives[0].total_cmp(&b.objectives[0]));
        }
        self.sync_keys();
    }

    /// Rebuilds `keys` from the members (emptied when not `sorted2`).
    fn sync_keys(&mut self) {
        self.keys.clear();
        if self.sorted2 {
            self.keys.extend(
                self.members
                    .iter()
                    .map(|m| [m.objectives[0], m.objectives[1]]),
            );
        }
    }

    /// Offers every candidate, then prunes (radius, then truncation). Returns
    /// how many candidates entered (some may have been pruned again).
    pub fn update<'a>(&mut self, candidates: impl IntoIterator<Item = &'a Solution>) -> usize {
        let entered = candidates.into_iter().filter(|c| self.offer(c)).count();
        if entered > 0 {
            self.prune();
        }
        entered
    }

    /// Applies radius pruning and then truncation down to the capacity (crowding, or
    /// hypervolume contributions, as [`ArchiveConfig::truncation`] says).
    pub fn prune(&mut self) {
        let before = self.members.len();
        if self.config.neighbourhood_radius > 0.0 && self.members.len() > 2 {
            if self.is_sorted_two_objective() {
                prune_by_radius_sorted2_with(
                    &mut self.members,
                    &self.keys,
                    self.config.neighbourhood_radius,
                    &mut self.scratch,
                    &mut self.spare,
                    self.config.capacity,
                );
                if self.members.len() != self.keys.len() {
                    self.sync_keys();
                }
            } else {
                prune_by_radius(&mut self.members, self.config.neighbourhood_radius);
            }
        }
        let by_hypervolume = self.config.truncation == Truncation::Hypervolume
            && self.members.len() > self.config.capacity
            && self.members[0].objectives.len() >= 3
            && truncate_by_hypervolume(&mut self.members, self.config.capacity);
        if self.members.len() > self.config.capacity && !by_hypervolume {
            if self.is_sorted_two_objective() && self.config.capacity >= 2 {
                truncate_two_objectives(
                    &mut self.members,
                    self.config.capacity,
                    true,
                    &mut self.scratch,
                    &mut self.spare,
                    self.config.capacity,
                );
            } else {
                truncate_by_crowding(&mut self.members, self.config.capacity);
            }
        }
        if !self.sorted2 {
            self.restore_order();
        } else if self.members.len() != before {
            self.sync_keys();
        }
    }
}

#[cfg(test)]
impl Archive {
    /// `keys` mirrors the members' objectives while sorted, and is empty otherwise.
    fn keys_in_sync(&self) -> bool {
        if !self.sorted2 {
            return self.keys.is_empty();
        }
        self.keys.len() == self.members.len()
            && self
                .keys
                .iter()
                .zip(&self.members)
                .all(|(k, m)| k[..] == m.objectives[..])
    }
}

/// Feasible with exactly two finite objectives.
fn fast_eligible(s: &Solution) -> bool {
    s.is_feasible() && s.objectives.len() == 2 && s.objectives.iter().all(|v| v.is_finite())
}

/// Keeps the members flagged in `keep`, in order.
fn retain_flagged(members: &mut Vec<Solution>, keep: &[bool]) {
    let mut idx = 0;
    members.retain(|_| {
        idx += 1;
        keep[idx - 1]
    });
}

/// [`retain_flagged`], moving the removed members to `spare` (for their allocations;
/// `spare` holds at most `spare_cap`) instead of dropping them.
fn retain_flagged_into(
    members: &mut Vec<Solution>,
    keep: &[bool],
    spare: &mut Vec<Solution>,
    spare_cap: usize,
) {
    let mut kept = 0;
    for (i, &flag) in keep.iter().enumerate().take(members.len()) {
        if flag {
            if kept != i {
                members.swap(kept, i);
            }
            kept += 1;
        }
    }
    spare.extend(members.drain(kept..));
    spare.truncate(spare_cap);
}

/// Neighbourhood-radius pruning (§3.1.1), the general version: in objective space
/// normalised by the set's extremes, scanning the extremes first and then the rest in
/// lexicographic order, a member closer than `radius` to a member already kept is
/// dropped (extremes are always kept: the members with the least or the greatest value of
/// some objective; on an objective where all members agree, that is every member).
/// O(n · kept).
fn prune_by_radius(members: &mut Vec<Solution>, radius: f64) {
    let n = members.len();
    let m = members[0].objectives.len();
    let (lo, hi) = extremes(members, m);
    let normalised: Vec<f64> = members
        .iter()
        .flat_map(|s| {
            (0..m)
                .map(|k| normalise(s.objectives[k], lo[k], hi[k]))
                .collect::<Vec<_>>()
        })
        .collect();
    let extreme: Vec<bool> = members
        .iter()
        .map(|s| (0..m).any(|k| s.objectives[k] == lo[k] || s.objectives[k] == hi[k]))
        .collect();
    let mut order: Vec<usize> = (0..n).collect();
    // Extremes first, so that the span of the front survives pruning.
    order.sort_by(|&a, &b| {
        extreme[b]
            .cmp(&extreme[a])
            .then_with(|| lexicographic(&members[a], &members[b]))
    });
    let r2 = radius * radius;
    let mut kept: Vec<usize> = Vec::with_capacity(n);
    for &i in &order {
        let pi = &normalised[i * m..(i + 1) * m];
        let close = kept.iter().any(|&j| {
            let pj = &normalised[j * m..(j + 1) * m];
            squared_distance(pi, pj) < r2
        });
        if !close || extreme[i] {
            kept.push(i);
        }
    }
    if kept.len() < n {
        let mut keep = vec![false; n];
        kept.iter().for_each(|&i| keep[i] = true);
        retain_flagged(members, &keep);
    }
}

#[inline]
fn normalise(v: f64, lo: f64, hi: f64) -> f64 {
    let span = hi - lo;
    if span > 0.0 {
        (v - lo) / span
    } else {
        0.0
    }
}

#[inline]
fn squared_distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| {
            let d = x - y;
            d * d
        })
        .sum()
}

/// Radius pruning on a sorted two-objective front (feasible, finite, sorted by f1 with f2
/// strictly decreasing): the same members as [`prune_by_radius`], found in O(n · w) where
/// w is the number of kept members within `radius` along the normalised first objective.
/// The two extremes are the first and the last member; the others are scanned in f1
/// order, so the kept ones closer than `radius` in f1 are the most recent kept.
#[cfg(test)]
fn prune_by_radius_sorted2(members: &mut Vec<Solution>, radius: f64) {
    let keys: Vec<[f64; 2]> = members
        .iter()
        .map(|m| [m.objectives[0], m.objectives[1]])
        .collect();
    let mut scratch = PruneScratch::default();
    prune_by_radius_sorted2_with(members, &keys, radius, &mut scratch, &mut Vec::new(), 0);
}

/// Radius pruning of a sorted two-objective front, as `prune_by_radius_sorted2` describes,
/// on the members' objectives given flat in `keys` (in the members' order), with reused
/// buffers; removed members go to `spare` (at most `spare_cap` kept).
fn prune_by_radius_sorted2_with(
    members: &mut Vec<Solution>,
    keys: &[[f64; 2]],
    radius: f64,
    scratch: &mut PruneScratch,
    spare: &mut Vec<Solution>,
    spare_cap: usize,
) {
    let n = members.len();
    debug_assert_eq!(keys.len(), n);
    let (lo0, hi0) = (keys[0][0], keys[n - 1][0]);
    let (lo1, hi1) = (keys[n - 1][1], keys[0][1]);
    let point = |s: &[f64; 2]| [normalise(s[0], lo0, hi0), normalise(s[1], lo1, hi1)];
    let first = point(&keys[0]);
    let last = point(&keys[n - 1]);
    let r2 = radius * radius;
    let kept = &mut scratch.radius_kept;
    kept.clear();
    let keep = &mut scratch.keep;
    keep.clear();
    keep.resize(n, true);
    for i in 1..n - 1 {
        let p = point(&keys[i]);
        let mut close = squared_distance(&p, &first) < r2 || squared_distance(&p, &last) < r2;
        if !close {
            for q in kept.iter().rev() {
                // Earlier kept members are further along f1: once the f1 gap alone
                // reaches the radius, no earlier one can be closer.
                if p[0] - q[0] >= radius {
                    break;
                }
                if squared_distance(&p, q) < r2 {
                    close = true;
                    break;
                }
            }
        }
        if close {
            keep[i] = false;
        } else {
            kept.push(p);
        }
    }
    if kept.len() + 2 < n {
        retain_flagged_into(members, keep, spare, spare_cap);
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
        let mut spare = Vec::new();
        truncate_two_objectives(
            members,
            capacity,
            false,
            &mut PruneScratch::default(),
            &mut spare,
            0,
        );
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

/// Buffers of the two-objective pruning ([`prune_by_radius_sorted2_with`] and
/// [`truncate_two_objectives`]), kept by the archive across cycles.
#[derive(Clone, Debug, Default)]
struct PruneScratch {
    radius_kept: Vec<[f64; 2]>,
    order: Vec<usize>,
    points: Vec<[f64; 2]>,
    prev: Vec<usize>,
    next: Vec<usize>,
    alive: Vec<bool>,
    d: Vec<f64>,
    keep: Vec<bool>,
}

/// Iterative crowding truncation for two objectives: along the front sorted by the first
/// objective, removing a member only changes the distances of its two neighbours.
/// With `presorted`, the members are already in lexicographic order. The removed members
/// go to `spare` (for their allocations), at most `spare_cap` of them kept.
fn truncate_two_objectives(
    members: &mut Vec<Solution>,
    capacity: usize,
    presorted: bool,
    scratch: &mut PruneScratch,
    spare: &mut Vec<Solution>,
    spare_cap: usize,
) {
    let n = members.len();
    let PruneScratch {
        order,
        points,
        prev,
        next,
        alive,
        d,
        keep,
        ..
    } = scratch;
    order.clear();
    order.extend(0..n);
    if !presorted {
        order.sort_by(|&a, &b| lexicographic(&members[a], &members[b]).then(a.cmp(&b)));
    }
    // The objectives in sorted position order, in one flat array.
    points.clear();
    points.extend(
        order
            .iter()
            .map(|&i| [members[i].objectives[0], members[i].objectives[1]]),
    );
    let f = |i: usize, k: usize| points[i][k];
    let (lo0, hi0) = (f(0, 0), f(n - 1, 0));
    let (mut lo1, mut hi1) = (f64::INFINITY, f64::NEG_INFINITY);
    for i in 0..n {
        lo1 = lo1.min(f(i, 1));
        hi1 = hi1.max(f(i, 1));
    }
    let (span0, span1) = (hi0 - lo0, hi1 - lo1);
    let gap = |a: f64, b: f64, span: f64| {
        if span > 0.0 {
            (b - a).abs() / span
        } else {
            0.0
        }
    };
    // Doubly linked list over sorted positions.
    prev.clear();
    prev.extend((0..n).map(|i| i.wrapping_sub(1)));
    next.clear();
    next.extend(1..=n);
    alive.clear();
    alive.resize(n, true);
    let distance = |i: usize, prev: &[usize], next: &[usize]| -> f64 {
        if i == 0 || i == n - 1 {
            return f64::INFINITY;
        }
        let (p, q) = (prev[i], next[i]);
        gap(f(p, 0), f(q, 0), span0) + gap(f(p, 1), f(q, 1), span1)
    };
    d.clear();
    d.extend((0..n).map(|i| distance(i, prev, next)));
    let mut count = n;
    while count > capacity {
        let mut worst = usize::MAX;
        for i in 0..n {
            if alive[i]
                && (worst == usize::MAX
                    || d[i] < d[worst]
                    || (d[i] == d[worst] && order[i] > order[worst]))
            {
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
                d[i] = distance(i, prev, next);
            }
        }
    }
    keep.clear();
    keep.resize(n, false);
    for i in 0..n {
        if alive[i] {
            keep[order[i]] = true;
        }
    }
    retain_flagged_into(members, keep, spare, spare_cap);
}

#[cfg(test)]
mod tests;
