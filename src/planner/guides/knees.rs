//! The front's knees: guides that are the safest of their corridor, where the next safer
//! guide takes a much longer one, and the tops of their corridors.

use rayon::prelude::*;

use imoabc_geometry::ObstacleMap;

use super::corridor::inflate_to_top_near;
use super::guide::Guide;
use crate::planner::polyline;

/// A guide is the top of its corridor when the next safer guide is this much longer
/// (relative): the front's knee, where routes switch to a longer corridor.
const KNEE_LENGTH_JUMP: f64 = 0.01;

/// At most this many corridor tops are inflated (those with the largest length jumps).
const MAX_KNEES: usize = 4;

/// The tops of the corridors at the guides' knees ([`knees`]), each by
/// [`inflate_to_top_near`] above the knee guide, bounded by the next safer guide's clearance plus `cell` (the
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
        .map(|&(_, i, next)| inflate_to_top_near(map, &guides[i], next + cell, end_clearance, 2))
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
}
