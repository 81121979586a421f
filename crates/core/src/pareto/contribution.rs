//! Hypervolume-contribution truncation of an archive, the selection of SMS-EMOA (Beume,
//! Naujoks & Emmerich 2007) and of Knowles & Corne's hypervolume archivers: while the set
//! is over capacity, the member whose removal loses the least hypervolume leaves.
//!
//! Crowding distance (§3.1.2) measures a member's gap to its neighbours one objective at a
//! time, which spreads two-objective fronts well and three-objective fronts poorly (it
//! may drop a member that is alone in the plane of two objectives because its neighbours
//! along each single axis are close). The exclusive hypervolume of a member is the volume
//! of objective space that only it dominates, so keeping the members with the largest
//! contributions keeps the subset with the largest hypervolume that a greedy choice finds.
//!
//! **Normalisation and extremes.** Objectives are scaled by the set's extremes at the
//! start of the truncation, `(f − min) / (max − min)`, and the reference point is
//! `1 + REFERENCE_MARGIN` in every scaled objective. A member that holds the smallest value
//! of some objective is never removed (as crowding keeps the extremes). The scaling is
//! fixed for the whole truncation so that removing a member can only raise the others'
//! contributions: the exclusive region of `q` in `S ∖ {p}` contains the one in `S`.
//!
//! **Lazy greedy.** Because contributions only grow as members leave, a contribution
//! computed before the latest removal is a lower bound of the current one. Each step
//! takes the member with the smallest bound; if its value is out of date it is
//! recomputed and the choice made again, otherwise it is the true minimum and leaves. The
//! result is the same as recomputing every contribution after every removal (tested
//! below), for a few recomputations per removal instead of all of them.

use crate::indicators::hypervolume;
use crate::indicators::hypervolume::{insert_staircase, staircase_area};
use crate::solution::Solution;

/// The reference point's distance beyond the set's worst value, in scaled objectives.
pub const REFERENCE_MARGIN: f64 = 1.0;

/// Removes members one at a time, always the one with the smallest exclusive hypervolume
/// contribution (ties: the later member), until `capacity` remain. The members that hold
/// an objective's minimum are kept.
///
/// Returns `false`, leaving `members` untouched, when the contributions are not defined:
/// a member is infeasible, an objective is not finite, or the members' objective counts
/// differ; the caller then truncates by another rule.
pub fn truncate_by_hypervolume(members: &mut Vec<Solution>, capacity: usize) -> bool {
    if members.len() <= capacity {
        return true;
    }
    let Some(scaled) = scaled_objectives(members) else {
        return false;
    };
    let m = members[0].objectives.len();
    let protected = extremes(&scaled, m);
    let n = members.len();
    let mut alive = vec![true; n];
    let mut by_z: Vec<usize> = (0..n).collect();
    if m == 3 {
        by_z.sort_by(|&a, &b| scaled[a][2].total_cmp(&scaled[b][2]));
    }
    let mut stair = Vec::with_capacity(n);
    let mut exclusive = |alive: &[bool], i: usize| {
        if m == 3 {
            contribution_3d(&scaled, alive, &by_z, i, &mut stair)
        } else {
            contribution(&scaled, alive, i, m)
        }
    };
    let mut bound: Vec<f64> = (0..n)
        .map(|i| {
            if protected[i] {
                f64::INFINITY
            } else {
                exclusive(&alive, i)
            }
        })
        .collect();
    let mut fresh = vec![true; n];
    let mut remaining = n;
    while remaining > capacity {
        let Some(i) = smallest(&bound, &alive) else {
            break;
        };
        if !fresh[i] {
            bound[i] = exclusive(&alive, i);
            fresh[i] = true;
            continue;
        }
        alive[i] = false;
        remaining -= 1;
        for (f, b) in fresh.iter_mut().zip(&bound) {
            *f = b.is_infinite();
        }
    }
    let mut idx = 0;
    members.retain(|_| {
        idx += 1;
        alive[idx - 1]
    });
    true
}

/// The members' objectives scaled by their extremes (a constant objective scales to 0);
/// `None` when a member is infeasible or non-finite, or the objective counts differ.
fn scaled_objectives(members: &[Solution]) -> Option<Vec<Vec<f64>>> {
    let m = members.first()?.objectives.len();
    let valid = |s: &Solution| {
        s.is_feasible() && s.objectives.len() == m && s.objectives.iter().all(|v| v.is_finite())
    };
    if m == 0 || !members.iter().all(valid) {
        return None;
    }
    let mut lo = vec![f64::INFINITY; m];
    let mut hi = vec![f64::NEG_INFINITY; m];
    for s in members {
        for (k, &v) in s.objectives.iter().enumerate() {
            lo[k] = lo[k].min(v);
            hi[k] = hi[k].max(v);
        }
    }
    Some(
        members
            .iter()
            .map(|s| {
                s.objectives
                    .iter()
                    .enumerate()
                    .map(|(k, &v)| {
                        let span = hi[k] - lo[k];
                        if span > 0.0 {
                            (v - lo[k]) / span
                        } else {
                            0.0
                        }
                    })
                    .collect()
            })
            .collect(),
    )
}

/// `true` for the first member holding each objective's smallest scaled value (0).
fn extremes(scaled: &[Vec<f64>], m: usize) -> Vec<bool> {
    let mut keep = vec![false; scaled.len()];
    for k in 0..m {
        let mut best = 0;
        for (i, p) in scaled.iter().enumerate() {
            if p[k] < scaled[best][k] {
                best = i;
            }
        }
        keep[best] = true;
    }
    keep
}

/// The exclusive hypervolume of member `i` among the living members: the volume of its
/// box up to the reference point minus the part of it the others also dominate (the
/// hypervolume of the points `max(p_i, p_q)`). Three objectives take
/// [`contribution_3d`]; other counts the general hypervolume.
fn contribution(scaled: &[Vec<f64>], alive: &[bool], i: usize, m: usize) -> f64 {
    let reference = vec![1.0 + REFERENCE_MARGIN; m];
    let p = &scaled[i];
    let own: f64 = p.iter().map(|v| 1.0 + REFERENCE_MARGIN - v).product();
    let shared: Vec<Vec<f64>> = scaled
        .iter()
        .enumerate()
        .filter(|&(q, _)| q != i && alive[q])
        .map(|(_, q)| q.iter().zip(p).map(|(a, b)| a.max(*b)).collect())
        .collect();
    // The reference is finite and every point has m coordinates: no error can occur.
    let covered = hypervolume(&shared, &reference).unwrap_or(0.0);
    (own - covered).max(0.0)
}

/// [`contribution`] for three objectives, without allocating: a sweep along the third
/// objective over `by_z` (every member's index, sorted by its third objective) keeps the
/// 2-D staircase of the others' `max(p_i, p_q)` in `stair`; each slab adds the part of
/// `p_i`'s rectangle the staircase leaves uncovered. The sweep stops once the rectangle is
/// covered.
fn contribution_3d(
    scaled: &[Vec<f64>],
    alive: &[bool],
    by_z: &[usize],
    i: usize,
    stair: &mut Vec<(f64, f64)>,
) -> f64 {
    let r = [1.0 + REFERENCE_MARGIN; 3];
    let p = &scaled[i];
    let rectangle = (r[0] - p[0]) * (r[1] - p[1]);
    stair.clear();
    let mut covered = 0.0;
    let mut z = p[2];
    let mut volume = 0.0;
    for &q in by_z {
        if q == i || !alive[q] {
            continue;
        }
        let o = &scaled[q];
        if o[2] > z {
            volume += (rectangle - covered) * (o[2] - z);
            z = o[2];
        }
        if insert_staircase(stair, o[0].max(p[0]), o[1].max(p[1])) {
            covered = staircase_area(stair, &r);
            if covered >= rectangle {
                return volume.max(0.0);
            }
        }
    }
    (volume + (rectangle - covered) * (r[2] - z)).max(0.0)
}

/// The living member with the smallest value (ties: the later member).
fn smallest(values: &[f64], alive: &[bool]) -> Option<usize> {
    let mut best: Option<usize> = None;
    for (i, v) in values.iter().enumerate() {
        if alive[i] && best.is_none_or(|b| *v <= values[b]) {
            best = Some(i);
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn sol(f: Vec<f64>) -> Solution {
        Solution {
            x: vec![],
            objectives: f,
            violation: 0.0,
        }
    }

    /// Points `(a, b, c) / (a + b + c)`: mutually non-dominated, ties included.
    fn on_the_simplex(raw: &[(u32, u32, u32)]) -> Vec<Solution> {
        raw.iter()
            .map(|&(a, b, c)| {
                let s = (a + b + c) as f64;
                sol(vec![a as f64 / s, b as f64 / s, c as f64 / s])
            })
            .collect()
    }

    /// Greedy truncation recomputing every contribution after every removal.
    fn eager(members: &[Solution], capacity: usize) -> Vec<Vec<f64>> {
        let scaled = scaled_objectives(members).unwrap();
        let m = scaled[0].len();
        let protected = extremes(&scaled, m);
        let mut alive = vec![true; members.len()];
        while alive.iter().filter(|a| **a).count() > capacity {
            let values: Vec<f64> = (0..members.len())
                .map(|i| {
                    if protected[i] {
                        f64::INFINITY
                    } else {
                        contribution(&scaled, &alive, i, m)
                    }
                })
                .collect();
            let i = smallest(&values, &alive).unwrap();
            alive[i] = false;
        }
        members
            .iter()
            .zip(&alive)
            .filter(|(_, a)| **a)
            .map(|(s, _)| s.objectives.clone())
            .collect()
    }

    #[test]
    fn contributions_by_hand() {
        // Scaled: (0,1), (0.5,0.5), (1,0) with reference 2: the middle point's exclusive
        // box is [0.5,1] × [0.5,1] = 0.25.
        let set = [
            sol(vec![0.0, 2.0]),
            sol(vec![1.0, 1.0]),
            sol(vec![2.0, 0.0]),
        ];
        let scaled = scaled_objectives(&set).unwrap();
        let alive = [true; 3];
        assert!((contribution(&scaled, &alive, 1, 2) - 0.25).abs() < 1e-12);
        // The first: [0, 0.5] × [1, 2] = 0.5.
        assert!((contribution(&scaled, &alive, 0, 2) - 0.5).abs() < 1e-12);
        // Without the middle one, the first's region grows to [0, 1] × [1, 2].
        let alive = [true, false, true];
        assert!((contribution(&scaled, &alive, 0, 2) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn extremes_are_the_first_holders_of_each_objectives_minimum() {
        // Member 0 holds objective 0's minimum alone, 1 and 3 tie on objective 1's (the
        // first, 1, is taken), 2 holds objective 2's; 4 holds every maximum.
        let scaled = [
            vec![0.0, 0.4, 0.5],
            vec![0.2, 0.0, 0.3],
            vec![0.3, 0.2, 0.0],
            vec![0.1, 0.0, 0.9],
            vec![1.0, 1.0, 1.0],
        ];
        assert_eq!(extremes(&scaled, 3), [true, true, true, false, false]);
        // Two objectives: the two ends of the front.
        let front = [vec![0.5, 0.5], vec![1.0, 0.0], vec![0.0, 1.0]];
        assert_eq!(extremes(&front, 2), [false, true, true]);
    }

    /// A constant objective (routes all at a capped safety, say) scales to 0, so every
    /// contribution is the other two objectives' times the reference's depth, 2: the
    /// truncation keeps what it keeps without that objective. Member 0 (protected as the
    /// first holder of the constant objective's minimum) is the first objective's
    /// minimum too.
    #[test]
    fn a_constant_objective_truncates_as_the_other_two() {
        let points = [
            (0.0, 1.0),
            (0.1, 0.62),
            (0.15, 0.6),
            (0.4, 0.35),
            (0.7, 0.2),
            (0.72, 0.19),
            (1.0, 0.0),
        ];
        let flat: Vec<Solution> = points.iter().map(|&(a, b)| sol(vec![a, b, 3.0])).collect();
        let plane: Vec<Solution> = points.iter().map(|&(a, b)| sol(vec![a, b])).collect();
        for capacity in 2..points.len() {
            let (mut f, mut p) = (flat.clone(), plane.clone());
            assert!(truncate_by_hypervolume(&mut f, capacity));
            assert!(truncate_by_hypervolume(&mut p, capacity));
            let kept: Vec<&[f64]> = f.iter().map(|s| &s.objectives[..2]).collect();
            let want: Vec<&[f64]> = p.iter().map(|s| &s.objectives[..]).collect();
            assert_eq!(kept, want, "capacity {capacity}");
            assert!(f.iter().all(|s| s.objectives[2] == 3.0));
        }
    }

    #[test]
    fn an_extreme_with_the_smallest_contribution_is_kept() {
        // Scaled, reference 2: (0, 1)'s exclusive box is [0, 0.01] x [1, 2] = 0.01, the
        // smallest of all (the middle points': 0.49 x 0.7 and 0.5 x 0.1); the truncation
        // to 3 still keeps it, and drops (0.5, 0.2), whose box is 0.5 x 0.1 = 0.05.
        let mut set = vec![
            sol(vec![0.0, 1.0]),
            sol(vec![0.01, 0.3]),
            sol(vec![0.5, 0.2]),
            sol(vec![1.0, 0.0]),
        ];
        let scaled = scaled_objectives(&set).unwrap();
        let alive = [true; 4];
        let c: Vec<f64> = (0..4)
            .map(|i| contribution(&scaled, &alive, i, 2))
            .collect();
        assert!((c[0] - 0.01).abs() < 1e-12, "{c:?}");
        assert!((c[2] - 0.05).abs() < 1e-12, "{c:?}");
        assert!(c[0] < c[1] && c[0] < c[2] && c[0] < c[3], "{c:?}");
        assert!(truncate_by_hypervolume(&mut set, 3));
        let kept: Vec<Vec<f64>> = set.iter().map(|s| s.objectives.clone()).collect();
        assert_eq!(kept, [vec![0.0, 1.0], vec![0.01, 0.3], vec![1.0, 0.0]]);
    }

    #[test]
    fn drops_one_of_two_near_twins_and_keeps_extremes() {
        // (0.45, 0.55, 0) and (0.5, 0.5, 0) each add only a sliver next to the other; the
        // extremes and the lone (0.6, 0.6, -1) stay.
        let mut set = vec![
            sol(vec![0.0, 1.0, 0.0]),
            sol(vec![0.5, 0.5, 0.0]),
            sol(vec![0.45, 0.55, 0.0]),
            sol(vec![1.0, 0.0, 0.0]),
            sol(vec![0.6, 0.6, -1.0]),
        ];
        assert!(truncate_by_hypervolume(&mut set, 4));
        let kept: Vec<Vec<f64>> = set.iter().map(|s| s.objectives.clone()).collect();
        assert_eq!(kept.len(), 4);
        let twins = [vec![0.5, 0.5, 0.0], vec![0.45, 0.55, 0.0]];
        assert_eq!(
            twins.iter().filter(|t| kept.contains(t)).count(),
            1,
            "{kept:?}"
        );
        for must in [
            vec![0.0, 1.0, 0.0],
            vec![1.0, 0.0, 0.0],
            vec![0.6, 0.6, -1.0],
        ] {
            assert!(kept.contains(&must), "{kept:?}");
        }
    }

    #[test]
    fn undefined_contributions_leave_the_set_alone() {
        let mut infeasible = vec![
            sol(vec![0.0, 1.0]),
            Solution {
                x: vec![],
                objectives: vec![1.0, 0.0],
                violation: 1.0,
            },
            sol(vec![0.5, 0.5]),
        ];
        assert!(!truncate_by_hypervolume(&mut infeasible, 1));
        assert_eq!(infeasible.len(), 3);
        let mut nan = vec![sol(vec![0.0, f64::NAN]), sol(vec![1.0, 0.0])];
        assert!(!truncate_by_hypervolume(&mut nan, 1));
        assert_eq!(nan.len(), 2);
        let mut small = vec![sol(vec![0.0, f64::NAN])];
        assert!(truncate_by_hypervolume(&mut small, 1));
    }

    /// Two and four objectives take the general contributions (the sweep is 3-D only).
    #[test]
    fn other_objective_counts_match_the_eager_greedy() {
        for m in [2usize, 4] {
            // Points on the simplex (mutually non-dominated), from a fixed sequence.
            let mut state = 12345u64;
            let mut next = || {
                state = state
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                1.0 + (state >> 40) as f64 / (1u64 << 24) as f64
            };
            let members: Vec<Solution> = (0..25)
                .map(|_| {
                    let raw: Vec<f64> = (0..m).map(|_| next()).collect();
                    let total: f64 = raw.iter().sum();
                    sol(raw.iter().map(|v| v / total).collect())
                })
                .collect();
            let mut lazy = members.clone();
            assert!(truncate_by_hypervolume(&mut lazy, 12));
            let lazy: Vec<Vec<f64>> = lazy.iter().map(|s| s.objectives.clone()).collect();
            assert_eq!(lazy, eager(&members, 12), "{m} objectives");
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        #[test]
        fn the_3d_sweep_matches_the_general_contribution(
            raw in prop::collection::vec((0u32..20, 0u32..20, 0u32..20), 2..40),
            dead in prop::collection::vec(any::<bool>(), 40),
        ) {
            // Any points (dominated ones and duplicates included), some of them removed.
            let members: Vec<Solution> = raw
                .iter()
                .map(|&(a, b, c)| sol(vec![a as f64, b as f64, c as f64]))
                .collect();
            let scaled = scaled_objectives(&members).unwrap();
            let alive: Vec<bool> = (0..members.len()).map(|i| !dead[i] || i == 0).collect();
            let mut by_z: Vec<usize> = (0..members.len()).collect();
            by_z.sort_by(|&a, &b| scaled[a][2].total_cmp(&scaled[b][2]));
            let mut stair = Vec::new();
            for i in 0..members.len() {
                let general = contribution(&scaled, &alive, i, 3);
                let sweep = contribution_3d(&scaled, &alive, &by_z, i, &mut stair);
                prop_assert!((general - sweep).abs() <= 1e-12, "{i}: {general} vs {sweep}");
            }
        }

        #[test]
        fn lazy_greedy_matches_the_eager_greedy(
            raw in prop::collection::vec((1u32..50, 1u32..50, 1u32..50), 4..40),
            cut in 1usize..20,
        ) {
            // Points on the plane x + y + z = 100 (mutually non-dominated, with ties).
            let members = on_the_simplex(&raw);
            let capacity = members.len().saturating_sub(cut).max(3);
            let mut lazy = members.clone();
            prop_assert!(truncate_by_hypervolume(&mut lazy, capacity));
            let lazy: Vec<Vec<f64>> = lazy.iter().map(|s| s.objectives.clone()).collect();
            prop_assert_eq!(lazy, eager(&members, capacity));
        }

        #[test]
        fn one_removal_keeps_the_best_subset(
            raw in prop::collection::vec((1u32..50, 1u32..50, 1u32..50), 5..30),
        ) {
            // Dropping one member greedily is optimal: the kept set has the largest
            // hypervolume of every subset that keeps the extremes and drops one member.
            let members = on_the_simplex(&raw);
            let n = members.len();
            let scaled = scaled_objectives(&members).unwrap();
            let protected = extremes(&scaled, 3);
            let reference = [1.0 + REFERENCE_MARGIN; 3];
            let without = |drop: usize| {
                let rest: Vec<&Vec<f64>> = scaled
                    .iter()
                    .enumerate()
                    .filter(|&(i, _)| i != drop)
                    .map(|(_, p)| p)
                    .collect();
                hypervolume(&rest, &reference).unwrap()
            };
            let best = (0..n)
                .filter(|&i| !protected[i])
                .map(without)
                .fold(f64::NEG_INFINITY, f64::max);
            let mut kept = members.clone();
            prop_assert!(truncate_by_hypervolume(&mut kept, n - 1));
            prop_assert_eq!(kept.len(), n - 1);
            let dropped = (0..n)
                .find(|&i| kept.get(i).is_none_or(|k| k.objectives != members[i].objectives))
                .unwrap();
            prop_assert!(!protected[dropped]);
            prop_assert!((without(dropped) - best).abs() <= 1e-12, "{} vs {best}", without(dropped));
        }
    }
}
