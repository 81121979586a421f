//! The front's knees: guides that are the safest of their corridor, where the next safer
//! guide takes a much longer one, and the tops of their corridors.

use rayon::prelude::*;

use imoabc_geometry::ObstacleMap;

use super::corridor::inflate_to_top;
use super::guide::Guide;
use crate::planner::polyline;

/// A guide is the top of its corridor when the next safer guide is this much longer
/// (relative): the front's knee, where routes switch to a longer corridor.
const KNEE_LENGTH_JUMP: f64 = 0.01;

/// At most this many corridor tops are inflated (those with the largest length jumps).
const MAX_KNEES: usize = 4;

/// The tops of the corridors at the guides' knees ([`knees`]), each by [`knee_tops`]
/// above the knee guide, bounded by the next safer guide's clearance plus `cell` (the
/// coarsest lattice cell) and then by `end_clearance`, the endpoints' clearance.
pub(super) fn corridor_tops(
    map: &ObstacleMap,
    guides: &[Guide],
    cell: f64,
    end_clearance: f64,
) -> Vec<Guide> {
    // The bisection first looks below the next guide's clearance plus a lattice cell (the
    // top is usually there: else the lattice search at that threshold, whose cells are
    // less than a cell off, would have taken the shorter corridor); when the top reaches
    // that bound (pooled lattices are further off), it goes on up to the endpoints'.
    let tops: Vec<Vec<Guide>> = knees(guides)
        .par_iter()
        .map(|&(_, i, next)| knee_tops(map, &guides[i], next + cell, end_clearance))
        .collect();
    tops.into_iter().flatten().collect()
}

/// The knees of `guides`, the largest length jumps first and at most [`MAX_KNEES`]: sorted
/// by clearance, a guide whose next safer guide is much longer is the safest of its
/// corridor that the lattice found; the corridor's own widest route usually lies a little
/// above it (the front's knees, where a route leaves one corridor for a longer one). Each
/// knee is (the jump's length ratio, the knee guide's index, the next guide's clearance).
fn knees(guides: &[Guide]) -> Vec<(f64, usize, f64)> {
    let mut by_clearance: Vec<(f64, f64, usize)> = guides
        .iter()
        .enumerate()
        .map(|(i, g)| (g.clearance, polyline::length(&g.points), i))
        .collect();
    by_clearance.sort_by(|a, b| a.0.total_cmp(&b.0).then(b.1.total_cmp(&a.1)));
    // Only the guides' own non-dominated set: from the safest down, each shorter than
    // every safer one.
    let mut front: Vec<(f64, f64, usize)> = Vec::new();
    for &(c, len, i) in by_clearance.iter().rev() {
        if front.last().is_none_or(|&(_, shortest, _)| len < shortest) {
            front.push((c, len, i));
        }
    }
    front.reverse();
    let mut knees: Vec<(f64, usize, f64)> = front
        .windows(2)
        .filter(|w| w[0].0 > 0.0 && w[1].1 > w[0].1 * (1.0 + KNEE_LENGTH_JUMP))
        .map(|w| (w[1].1 / w[0].1, w[0].2, w[1].0))
        .collect();
    // The largest jumps first, at most MAX_KNEES of them.
    knees.sort_by(|a, b| b.0.total_cmp(&a.0));
    knees.truncate(MAX_KNEES);
    knees
}

/// The top of a knee's corridor (see [`corridor_tops`]): `knee` inflated by bisection up to
/// `bound` (capped at `end_clearance`, the endpoints' clearance, above which no route
/// holds), and when it reaches 95 % of that bound, on up to `end_clearance` (the top lies
/// further above than the bound expected). Two levels per stage.
fn knee_tops(map: &ObstacleMap, knee: &Guide, bound: f64, end_clearance: f64) -> Vec<Guide> {
    let bound = end_clearance.min(bound);
    let mut tops = inflate_to_top(map, knee, bound, 2);
    if let Some(reached) = tops.last().filter(|t| t.clearance > 0.95 * bound).cloned() {
        tops.extend(inflate_to_top(map, &reached, end_clearance, 2));
    }
    tops
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::find_guides;
    use crate::planner::guides::tests::assert_keep_their_clearances;
    use crate::planner::test_maps::map_where;
    use crate::roadmap::VisibilityGraph;
    use imoabc_geometry::Point;

    /// A wall across a 60 × 40 map with three gaps: 2 wide on the start–goal line, 5 wide
    /// just below it and 7 wide at the top. The lattice's thresholds (multiples of an eighth
    /// of the top gap's clearance) put one guide through the middle gap below its top of
    /// 2.5; the next safer guide takes the long top gap. That knee's corridor must be
    /// inflated to its top.
    #[test]
    fn a_corridor_between_two_others_is_inflated_to_its_top_at_the_knee() {
        let (w, h) = (60usize, 40usize);
        let gap = |y: usize| (19..21).contains(&y) || (12..17).contains(&y) || y >= 33;
        // At resolution 1 and 0.5 (the same map at half the size: the inflation's bound,
        // the next guide's clearance plus a cell, is in world units).
        for r in [1.0, 0.5] {
            let map = map_where(w, h, r, [0.0, 0.0], |x, y| (28..32).contains(&x) && !gap(y));
            let (start, goal) = (
                Point::new(5.0 * r, 20.0 * r),
                Point::new(55.0 * r, 20.0 * r),
            );
            let graph = VisibilityGraph::new(&map);
            let guides = find_guides(&graph, start, goal, 8).guides;
            // The middle gap's guides: through the wall below y = 17.
            let below = |g: &Guide| {
                g.points.windows(2).any(|s| {
                    s[0].x <= 30.0 * r && s[1].x >= 30.0 * r && s[0].y.max(s[1].y) < 17.0 * r
                })
            };
            let middle: Vec<f64> = guides
                .iter()
                .filter(|g| below(g))
                .map(|g| g.clearance)
                .collect();
            let best = middle.iter().copied().fold(0.0, f64::max);
            assert!(
                (0.98 * 2.5 * r..=2.5 * r).contains(&best),
                "resolution {r}: middle gap's guides at {middle:?}"
            );
            assert_keep_their_clearances(&map, &guides);
        }
    }

    /// A knee's corridor top by hand: two open rooms joined by a corridor 4 wide
    /// (y ∈ [13, 17), x ∈ [20, 40), half-width 2) on a 60 × 30 map; start and goal in the
    /// rooms, √229 from the corridor's mouth. The knee guide hugs the corridor's lower wall at 0.5.
    #[test]
    fn a_knee_is_inflated_past_its_bound_only_when_it_reaches_it() {
        let (w, h) = (60usize, 30usize);
        let map = map_where(w, h, 1.0, [0.0, 0.0], |x, y| {
            (20..40).contains(&x) && !(13..17).contains(&y)
        });
        let (start, goal) = (Point::new(5.0, 15.0), Point::new(55.0, 15.0));
        let knee = Guide {
            points: vec![start, Point::new(20.0, 13.5), Point::new(40.0, 13.5), goal],
            clearance: 0.5,
        };
        assert_eq!(map.polyline_clearance(&knee.points).distance, 0.5);
        // The ends' clearance: to the corridor's mouth corners (20, 13) and (20, 17).
        let end = map.segment_clearance(start, start).distance;
        assert!((end - 229f64.sqrt()).abs() < 1e-12, "{end}");
        let top = |tops: &[Guide]| tops.last().map_or(0.0, |t| t.clearance);
        for t in [1.5, 2.5] {
            let tops = knee_tops(&map, &knee, t, end);
            assert_keep_their_clearances(&map, &tops);
            assert!(tops
                .iter()
                .all(|g| g.points[0] == start && g.points[g.points.len() - 1] == goal));
        }
        // Above the top (bound 2.5) the first stage nears the corridor's top, 2: its six
        // bisections over [0.5, 2.5] give 1.5, then 2 fails (the exact middle does not
        // hold), then 1.75, 1.875, 1.9375, 1.96875 hold. Below it (1.5) the second stage
        // goes past the bound towards the top: six bisections over [1.48, 15.13] end at 1.91.
        let t25 = knee_tops(&map, &knee, 2.5, end);
        assert!((0.98 * 2.0..=2.0).contains(&top(&t25)), "{t25:?}");
        assert!((1.9..=2.0).contains(&top(&knee_tops(&map, &knee, 1.5, end))));
        // Below the top (bound 1.5), every bisection of the first stage holds: it ends at
        // 0.5 + 63/64, above 95 % of the bound, and the second stage goes on. Above it
        // (2.5), the first stage stops below the top and is all there is.
        let first = inflate_to_top(&map, &knee, 1.5, 2);
        assert_eq!(top(&first), 0.5 + 63.0 / 64.0);
        assert!(knee_tops(&map, &knee, 1.5, end).len() > first.len());
        assert_eq!(
            knee_tops(&map, &knee, 2.5, end),
            inflate_to_top(&map, &knee, 2.5, 2)
        );
        // The bound is capped at the endpoints' clearance: with ends at 1.5, a bound of 2.5
        // is one of 1.5, and nothing goes above it.
        let capped = knee_tops(&map, &knee, 2.5, 1.5);
        assert_eq!(capped, knee_tops(&map, &knee, 1.5, 1.5));
        assert!(capped.iter().all(|g| g.clearance <= 1.5), "{capped:?}");
        // A first stage that ends below 95 % of its bound is final: capped at 2.1, it ends
        // at 1.975 (2 fails, as above), under 0.95 · 2.1 = 1.995; a second stage over
        // [1.975, 2.1] would add 1.98 and 1.99.
        assert_eq!(
            knee_tops(&map, &knee, 2.5, 2.1),
            inflate_to_top(&map, &knee, 2.1, 2)
        );
    }
}
