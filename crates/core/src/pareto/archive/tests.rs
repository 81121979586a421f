use super::*;
use crate::pareto::dominance::constrained_dominates;
use proptest::prelude::*;

fn sol(f: Vec<f64>, cv: f64) -> Solution {
    Solution {
        x: vec![],
        objectives: f,
        violation: cv,
    }
}

/// The accessors the colonies read: emptiness, the fast path's flag and its flat
/// objectives, which mirror the members in order (cargo mutants found these
/// unguarded: `mo_colony`'s nearest-member search reads the flat objectives).
#[test]
fn accessors_report_the_members_and_the_fast_path() {
    let mut a = Archive::new(ArchiveConfig::with_capacity(10));
    assert!(a.is_empty());
    for f in [[3.0, 1.0], [1.0, 3.0], [2.0, 2.0]] {
        assert!(a.offer(&sol(f.to_vec(), 0.0)));
    }
    assert!(!a.is_empty() && a.len() == 3);
    assert!(a.is_sorted_two_objective());
    let flat = a.sorted_objectives().expect("two feasible objectives");
    assert_eq!(flat, &[[1.0, 3.0], [2.0, 2.0], [3.0, 1.0]]);
    let members: Vec<[f64; 2]> = a
        .members()
        .iter()
        .map(|m| [m.objectives[0], m.objectives[1]])
        .collect();
    assert_eq!(flat, members.as_slice());
    // Three objectives leave the fast path.
    let mut b = Archive::new(ArchiveConfig::with_capacity(10));
    assert!(b.offer(&sol(vec![1.0, 2.0, 3.0], 0.0)));
    assert!(!b.is_sorted_two_objective() && b.sorted_objectives().is_none());
}

/// An exact duplicate (same objectives and violation) never enters the general
/// archive (three objectives, or an infeasible member), as in the fast path.
#[test]
fn duplicates_do_not_enter_the_general_archive() {
    for (f, cv) in [(vec![1.0, 2.0, 3.0], 0.0), (vec![1.0, 2.0], 0.5)] {
        let mut a = Archive::new(ArchiveConfig::with_capacity(10));
        assert!(a.offer(&sol(f.clone(), cv)));
        assert!(!a.offer(&sol(f.clone(), cv)), "{f:?} {cv}");
        assert_eq!(a.len(), 1);
    }
}

/// Infeasible members have no hypervolume contribution: the hypervolume rule falls
/// back to crowding truncation and still meets the capacity.
#[test]
fn hypervolume_truncation_falls_back_to_crowding_when_infeasible() {
    let config = ArchiveConfig {
        capacity: 2,
        neighbourhood_radius: 0.0,
        truncation: Truncation::Hypervolume,
    };
    let pts = [
        [0.0, 1.0, 0.5],
        [0.5, 0.5, 0.5],
        [0.51, 0.49, 0.5],
        [1.0, 0.0, 0.5],
    ];
    let batch: Vec<Solution> = pts.iter().map(|p| sol(p.to_vec(), 1.0)).collect();
    let mut hv = Archive::new(config);
    hv.update(batch.iter());
    let mut crowding = batch.clone();
    truncate_by_crowding(&mut crowding, 2);
    assert_eq!(key(hv.members()), key(&crowding));
}

/// The plain O(n) offer, for comparison with the fast path.
fn reference_offer(members: &mut Vec<Solution>, c: &Solution) -> bool {
    for m in members.iter() {
        if constrained_dominates(m, c)
            || (m.violation == c.violation && m.objectives == c.objectives)
        {
            return false;
        }
    }
    members.retain(|m| !constrained_dominates(c, m));
    members.push(c.clone());
    true
}

fn key(v: &[Solution]) -> Vec<(Vec<u64>, u64)> {
    let mut k: Vec<(Vec<u64>, u64)> = v
        .iter()
        .map(|s| {
            (
                s.objectives.iter().map(|f| f.to_bits()).collect(),
                s.violation.to_bits(),
            )
        })
        .collect();
    k.sort();
    k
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
    let mut a = Archive::new(ArchiveConfig {
        capacity: 10,
        neighbourhood_radius: 0.05,
        truncation: Default::default(),
    });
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
    assert!(
        !a.offer(&sol(vec![9.0, 9.0], 0.0)),
        "duplicates are refused"
    );
}

/// The objectives of `members`, sorted lexicographically.
fn sorted_objectives_of(members: &[Solution]) -> Vec<Vec<f64>> {
    let mut k: Vec<Vec<f64>> = members.iter().map(|s| s.objectives.clone()).collect();
    k.sort_by(|a, b| {
        a.iter()
            .zip(b)
            .map(|(x, y)| x.total_cmp(y))
            .find(|o| o.is_ne())
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    k
}

/// Infeasible two-objective sets may be flat in one objective (the planner's colliding
/// routes all have safety 0): that objective adds nothing to the crowding distance.
/// By hand, along 0.5, 1, 2, 3, 4, 6.5, 7, 9 (span 8.5), the members go in the order
/// 1, 3, 7, 2, 6.5, 4 (gaps 1.5, 2, 2.5, 3.5, 5, 6 between their neighbours then).
#[test]
fn two_objective_truncation_of_a_flat_set_by_hand() {
    let members: Vec<Solution> = [3.0, 0.5, 7.0, 1.0, 6.5, 2.0, 9.0, 4.0]
        .iter()
        .map(|&x| sol(vec![x, 0.0], 1.0))
        .collect();
    let mut left = vec![0.5, 1.0, 2.0, 3.0, 4.0, 6.5, 7.0, 9.0];
    for gone in [1.0, 3.0, 7.0, 2.0, 6.5, 4.0] {
        left.retain(|&x| x != gone);
        let mut kept = members.clone();
        truncate_by_crowding(&mut kept, left.len());
        let xs: Vec<f64> = sorted_objectives_of(&kept).iter().map(|f| f[0]).collect();
        assert_eq!(xs, left);
    }
}

#[test]
fn the_last_smallest_distance_is_the_one_removed() {
    assert_eq!(argmin_last(&[3.0, 1.0, 2.0, 1.0, 5.0]), 3);
    assert_eq!(argmin_last(&[0.5, 1.0, 2.0]), 0);
    assert_eq!(argmin_last(&[f64::INFINITY, f64::INFINITY]), 1);
}

/// Five extremes spanning [0, 10] in each objective (before [`shifted`]) and three
/// inner points, none dominating another. Normalised to [0, 1]: A (4, 4, 6) is 0.458 from the nearest
/// extreme, (5, 2, 10); B (4.5, 3.8, 6) is 0.054 from A and 0.442 from (5, 2, 10);
/// C (6, 3, 4.5) is 0.269 from A, 0.228 from B and 0.5025 from the nearest extremes.
fn three_objective_radius_set() -> Vec<Solution> {
    [
        [6.0, 3.0, 4.5],
        [0.0, 10.0, 5.0],
        [4.5, 3.8, 6.0],
        [10.0, 0.0, 5.0],
        [5.0, 5.0, 0.0],
        [4.0, 4.0, 6.0],
        [5.0, 2.0, 10.0],
        // An extreme 0.007 from another extreme: extremes are always kept.
        [0.0, 9.95, 5.05],
    ]
    .iter()
    .map(|p| sol(shifted(p), 0.0))
    .collect()
}

/// The radius set's objectives moved off 0 (normalising must subtract the least value).
fn shifted(p: &[f64; 3]) -> Vec<f64> {
    vec![p[0] + 100.0, p[1] - 50.0, p[2] + 3.0]
}

#[test]
fn radius_pruning_in_three_objectives_by_hand() {
    let extremes = [
        [0.0, 9.95, 5.05],
        [0.0, 10.0, 5.0],
        [5.0, 2.0, 10.0],
        [5.0, 5.0, 0.0],
        [10.0, 0.0, 5.0],
    ];
    let (a, b, c) = ([4.0, 4.0, 6.0], [4.5, 3.8, 6.0], [6.0, 3.0, 4.5]);
    let with = |inner: &[[f64; 3]]| {
        let all: Vec<Solution> = extremes
            .iter()
            .chain(inner)
            .map(|p| sol(shifted(p), 0.0))
            .collect();
        sorted_objectives_of(&all)
    };
    let cases = [
        (0.05, with(&[a, b, c])),
        (0.1, with(&[a, c])),
        // C is 0.228 from B, but B was dropped: only kept members count.
        (0.25, with(&[a, c])),
        (0.3, with(&[a])),
        (0.5, with(&[c])),
        (0.6, with(&[])),
    ];
    for (radius, expected) in cases {
        let mut members = three_objective_radius_set();
        prune_by_radius(&mut members, radius);
        assert_eq!(sorted_objectives_of(&members), expected, "radius {radius}");
        // The archive prunes the same way.
        let mut archive = Archive::new(ArchiveConfig {
            capacity: 20,
            neighbourhood_radius: radius,
            truncation: Truncation::Crowding,
        });
        assert_eq!(archive.update(three_objective_radius_set().iter()), 8);
        archive.prune();
        assert_eq!(
            sorted_objectives_of(archive.members()),
            expected,
            "archive, radius {radius}"
        );
    }
    // On an objective on which all members agree, every member has its least and its
    // greatest value, so every member is an extreme and nothing is pruned. (Left so:
    // the planner's infeasible archives, all of safety 0, take this path, and pruning
    // them changes the paper preset's reproduced table.)
    let flat = [
        [0.0, 1.0, 7.0],
        [0.5, 0.5, 7.0],
        [0.52, 0.48, 7.0],
        [1.0, 0.0, 7.0],
    ];
    let mut members: Vec<Solution> = flat.iter().map(|p| sol(p.to_vec(), 0.0)).collect();
    prune_by_radius(&mut members, 0.05);
    assert_eq!(members.len(), 4);
}

/// Radius pruning written plainly: normalise by the extremes, extremes first, then the
/// rest in lexicographic order, keep a member unless it is within `radius` of one kept.
fn reference_radius_pruning(members: &[Solution], radius: f64) -> Vec<Vec<f64>> {
    let m = members[0].objectives.len();
    let objective = |k: usize| members.iter().map(move |s| s.objectives[k]);
    let lo: Vec<f64> = (0..m)
        .map(|k| objective(k).fold(f64::INFINITY, f64::min))
        .collect();
    let hi: Vec<f64> = (0..m)
        .map(|k| objective(k).fold(f64::NEG_INFINITY, f64::max))
        .collect();
    let unit = |s: &Solution| -> Vec<f64> {
        (0..m)
            .map(|k| {
                if hi[k] > lo[k] {
                    (s.objectives[k] - lo[k]) / (hi[k] - lo[k])
                } else {
                    0.0
                }
            })
            .collect()
    };
    let is_extreme =
        |s: &Solution| (0..m).any(|k| s.objectives[k] == lo[k] || s.objectives[k] == hi[k]);
    let mut order: Vec<&Solution> = members.iter().collect();
    order.sort_by(|a, b| {
        is_extreme(b)
            .cmp(&is_extreme(a))
            .then_with(|| lexicographic(a, b))
    });
    let mut kept: Vec<&Solution> = Vec::new();
    for s in order {
        let p = unit(s);
        let near = kept.iter().any(|q| {
            let q = unit(q);
            p.iter()
                .zip(&q)
                .map(|(a, b)| (a - b).powi(2))
                .sum::<f64>()
                .sqrt()
                < radius
        });
        if is_extreme(s) || !near {
            kept.push(s);
        }
    }
    let kept: Vec<Solution> = kept.into_iter().cloned().collect();
    sorted_objectives_of(&kept)
}

proptest! {
    /// With [`Truncation::Hypervolume`], an update keeps what the general offer keeps,
    /// truncated by hypervolume contributions.
    #[test]
    fn hypervolume_truncation_is_what_the_archive_keeps(
        points in prop::collection::vec((1u32..40, 1u32..40, 1u32..40, 0u8..8), 5..80),
        capacity in 2usize..20,
    ) {
        let batch: Vec<Solution> = points
            .iter()
            .map(|&(a, b, c, k)| {
                let s = (a + b + c) as f64;
                let cv = if k == 0 { f64::from(a) } else { 0.0 };
                sol(vec![a as f64 / s, b as f64 / s, c as f64 / s], cv)
            })
            .collect();
        let config = ArchiveConfig {
            capacity,
            neighbourhood_radius: 0.0,
            truncation: Truncation::Hypervolume,
        };
        let mut archive = Archive::new(config);
        archive.update(batch.iter());
        let mut expected: Vec<Solution> = Vec::new();
        for c in &batch {
            reference_offer(&mut expected, c);
        }
        // Feasible members dominate infeasible ones: none is left to block the rule.
        prop_assert!(truncate_by_hypervolume(&mut expected, capacity));
        prop_assert_eq!(key(archive.members()), key(&expected));
    }

    /// Two objectives keep crowding truncation under either rule.
    #[test]
    fn two_objective_archives_truncate_by_crowding_under_either_rule(
        points in prop::collection::vec((0u32..1000, 0u32..1000), 5..80),
        capacity in 2usize..20,
    ) {
        let batch: Vec<Solution> = points
            .iter()
            .map(|&(a, b)| sol(vec![a as f64, b as f64], 0.0))
            .collect();
        let mut by_rule = [Truncation::Crowding, Truncation::Hypervolume].map(|truncation| {
            Archive::new(ArchiveConfig { capacity, neighbourhood_radius: 0.0, truncation })
        });
        for a in &mut by_rule {
            a.update(batch.iter());
        }
        prop_assert_eq!(key(by_rule[0].members()), key(by_rule[1].members()));
    }

    #[test]
    fn archive_invariants(points in prop::collection::vec(
        (0.0f64..1.0, 0.0f64..1.0, prop_oneof![3 => Just(0.0), 1 => 0.0f64..1.0]), 1..120),
        capacity in 1usize..30, radius in prop_oneof![Just(0.0), 0.0f64..0.2]) {
        let mut a = Archive::new(ArchiveConfig { capacity, neighbourhood_radius: radius, truncation: Truncation::Crowding });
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
    fn fast_offer_matches_general_offer(points in prop::collection::vec(
        (0u8..12, 0u8..12, prop_oneof![6 => Just(0.0), 1 => 0.0f64..1.0]), 1..150),
        capacity in 2usize..40, radius in prop_oneof![Just(0.0), 0.0f64..0.2]) {
        // Integer grid points give many ties and duplicates; a few are infeasible, so
        // the archive moves between the fast path and the general one.
        let mut fast = Archive::new(ArchiveConfig { capacity, neighbourhood_radius: radius, truncation: Truncation::Crowding });
        let mut slow: Vec<Solution> = Vec::new();
        for chunk in points.chunks(13) {
            for &(a, b, cv) in chunk {
                let s = sol(vec![a as f64, b as f64], cv);
                let entered = fast.offer(&s);
                prop_assert_eq!(entered, reference_offer(&mut slow, &s));
                prop_assert_eq!(key(fast.members()), key(&slow));
                if fast.is_sorted_two_objective() {
                    prop_assert!(fast.members().windows(2).all(|w| w[0].objectives[0] < w[1].objectives[0]
                        && w[0].objectives[1] > w[1].objectives[1]));
                }
                prop_assert!(fast.keys_in_sync());
            }
            fast.prune();
            prop_assert!(fast.keys_in_sync());
            slow = fast.members().to_vec();
        }
    }

    /// General radius pruning against the plain version, in three objectives.
    #[test]
    fn radius_pruning_matches_a_plain_version(
        points in prop::collection::vec((0u32..1000, 0u32..1000, 0u32..1000), 3..60),
        radius in 0.0f64..0.5,
    ) {
        let members: Vec<Solution> = points.iter().map(|&(a, b, c)| sol(vec![a as f64, b as f64, c as f64 * 0.01], 0.0)).collect();
        let expected = reference_radius_pruning(&members, radius);
        let mut pruned = members;
        prune_by_radius(&mut pruned, radius);
        prop_assert_eq!(sorted_objectives_of(&pruned), expected);
    }

    /// Crowding truncation of three-objective sets against recomputation from scratch
    /// (continuous points: no ties between finite distances).
    #[test]
    fn three_objective_truncation_matches_recomputation(
        points in prop::collection::vec((0.0f64..1.0, 0.0f64..1.0, 0.0f64..1.0), 3..50),
        capacity in 1usize..20,
    ) {
        let members: Vec<Solution> = points.iter().map(|&(a, b, c)| sol(vec![a, b, c], 0.0)).collect();
        let mut fast = members.clone();
        truncate_by_crowding(&mut fast, capacity);
        // Recomputed from scratch; ties (the infinite distances of the extremes) go to
        // the last member in the current order, which `swap_remove` then replaces.
        let mut slow = members;
        while slow.len() > capacity {
            let points: Vec<&[f64]> = slow.iter().map(|s| s.objectives.as_slice()).collect();
            let d = crowding_distance(&points);
            let least = d.iter().copied().fold(f64::INFINITY, f64::min);
            let worst = d.iter().rposition(|&v| v == least).unwrap();
            slow.swap_remove(worst);
        }
        prop_assert_eq!(fast.len(), capacity.min(points.len()));
        prop_assert_eq!(sorted_objectives_of(&fast), sorted_objectives_of(&slow));
    }

    /// Equally spaced fronts tie every inner distance: the later member (in the
    /// members' own order) goes first, in both objectives' paths.
    #[test]
    fn ties_remove_the_later_member(
        n in 3usize..30, capacity in 2usize..20, seed in any::<u64>(),
    ) {
        let mut members: Vec<Solution> = (0..n).map(|k| {
            let x = k as f64 / (n - 1) as f64;
            sol(vec![x, 1.0 - x], 0.0)
        }).collect();
        // Shuffle the members' order (Fisher–Yates with a fixed generator).
        let mut state = seed | 1;
        for i in (1..n).rev() {
            state ^= state << 13; state ^= state >> 7; state ^= state << 17;
            members.swap(i, (state % (i as u64 + 1)) as usize);
        }
        let slow = reference_truncation(members.clone(), capacity);
        let mut fast = members;
        truncate_by_crowding(&mut fast, capacity);
        prop_assert_eq!(sorted_objectives_of(&fast), sorted_objectives_of(&slow));
    }

    #[test]
    fn sorted_radius_pruning_matches_general(xs in prop::collection::btree_set(0u32..2_000, 3..120),
        radius in 0.0f64..0.3, curve in 0.3f64..3.0) {
        // A sorted, strictly decreasing front.
        let members: Vec<Solution> = xs.iter().map(|&x| {
            let x = x as f64 / 2_000.0;
            sol(vec![x, 1.0 - x.powf(curve)], 0.0)
        }).collect();
        let mut fast = members.clone();
        prune_by_radius_sorted2(&mut fast, radius);
        let mut slow = members;
        prune_by_radius(&mut slow, radius);
        prop_assert_eq!(fast, slow);
    }

    #[test]
    fn two_objective_truncation_matches_recomputation(
        xs in prop::collection::btree_set(0u32..10_000, 3..60), capacity in 2usize..20) {
        // A strictly decreasing front: y = 1 - x^2 style, distinct coordinates, moved
        // off 0 (the spans must subtract the least values).
        let members: Vec<Solution> = xs.iter().map(|&x| {
            let x = x as f64 / 10_000.0;
            sol(vec![x + 5.0, (1.0 - x).powi(2) - 2.0], 0.0)
        }).collect();
        let mut fast = members.clone();
        truncate_by_crowding(&mut fast, capacity);
        let slow = reference_truncation(members, capacity);
        let key = |v: &Vec<Solution>| { let mut k: Vec<Vec<f64>> = v.iter().map(|s| s.objectives.clone()).collect(); k.sort_by(|a, b| a[0].total_cmp(&b[0])); k };
        prop_assert_eq!(key(&fast), key(&slow));
    }
}
