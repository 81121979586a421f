//! String pulling: a lattice staircase (or an inflated route) made into a few long
//! segments that keep a clearance, and guides pulled until they fit the encoding.

use imoabc_geometry::{ObstacleMap, Point};

use super::guide::Guide;
use crate::planner::polish::keeps;

/// Greedy string pulling: from each kept point, jump to the farthest later point the
/// segment to which is usable at clearance `c` (found by doubling, then bisection), so
/// the route keeps its corridor but loses the lattice's staircase.
pub(crate) fn pull(map: &ObstacleMap, pts: &[Point], c: f64) -> Vec<Point> {
    let mut out = vec![pts[0]];
    let mut i = 0;
    let last = pts.len() - 1;
    while i < last {
        // Doubling: the farthest j = i + 2^m with a usable segment.
        let mut good = i + 1;
        let mut step = 1;
        while good < last {
            let j = (i + 2 * step).min(last);
            if keeps(map, pts[i], pts[j], c) {
                good = j;
                step *= 2;
            } else {
                break;
            }
        }
        // Bisection between the last usable and the first unusable jump (the doubling
        // stopped at it, or reached the last point).
        let mut bad = (i + 2 * step).min(last);
        while bad > good + 1 {
            let mid = (good + bad) / 2;
            if keeps(map, pts[i], pts[mid], c) {
                good = mid;
            } else {
                bad = mid;
            }
        }
        out.push(pts[good]);
        i = good;
    }
    out
}

/// The guides with at most `max_points` points each (every guide sets the encoding's
/// dimension): a longer one is string-pulled at 0.97, else 0.9 of its clearance, and
/// dropped if it is still too long. The first guide, the shortest, is kept as it is.
pub(super) fn short_enough(map: &ObstacleMap, guides: Vec<Guide>, max_points: usize) -> Vec<Guide> {
    let mut kept = Vec::with_capacity(guides.len());
    for (i, g) in guides.into_iter().enumerate() {
        if i == 0 || g.points.len() <= max_points {
            kept.push(g);
            continue;
        }
        let relaxed = [0.97, 0.9]
            .into_iter()
            .map(|f| (f * g.clearance, pull(map, &g.points, f * g.clearance)))
            .find(|(_, p)| p.len() <= max_points);
        if let Some((c, points)) = relaxed {
            kept.push(Guide {
                points,
                clearance: c,
            });
        }
    }
    kept
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::guides::lattice::ClearanceLattice;
    use crate::planner::test_maps::{
        door_map, random_map, s_bend_ends, s_bend_map, s_bend_touching,
    };

    /// What [`pull`] promises for `pts` (whose consecutive segments keep `c`): the ends
    /// are kept, the result is a subsequence whose segments keep `c`, and every jump is
    /// as far as the search can see: the point after the one it reaches is not usable
    /// from where it starts. Returns the number of points kept.
    fn assert_pulled(map: &ObstacleMap, pts: &[Point], c: f64) -> usize {
        let out = pull(map, pts, c);
        assert_eq!((out[0], out[out.len() - 1]), (pts[0], pts[pts.len() - 1]));
        let mut at = vec![0];
        for q in &out[1..] {
            let from = at[at.len() - 1] + 1;
            let k = (from..pts.len())
                .find(|&k| pts[k] == *q)
                .unwrap_or_else(|| panic!("{q} is not a later point of the route"));
            at.push(k);
        }
        let last = pts.len() - 1;
        for w in at.windows(2) {
            assert!(keeps(map, pts[w[0]], pts[w[1]], c), "{} -> {}", w[0], w[1]);
            if w[1] < last {
                assert!(
                    !keeps(map, pts[w[0]], pts[w[1] + 1], c),
                    "{} -> {} + 1",
                    w[0],
                    w[1]
                );
            }
        }
        out.len()
    }

    #[test]
    fn pulled_routes_keep_their_ends_their_clearance_and_jump_as_far_as_they_can() {
        // Collinear points in free space pull to their two ends.
        let map = door_map(true);
        let line: Vec<Point> = (0..13)
            .map(|k| Point::new(2.0 + 0.25 * k as f64, 0.0))
            .collect();
        assert_eq!(pull(&map, &line, 0.5), vec![line[0], line[12]]);
        // Points whose own segments do not keep the clearance (lattice centres may come a
        // little closer than their cells' estimate): the pull still ends, keeping each
        // next point, here through the wall at x ∈ [6, 6.5]: 4 reaches 6 (touching the
        // wall), 6 only its next point 7, across the wall.
        let through: Vec<Point> = (0..5).map(|k| Point::new(4.0 + k as f64, 0.0)).collect();
        assert_eq!(
            pull(&map, &through, 0.0),
            [through[0], through[2], through[3], through[4]]
        );
        // The bisection may end one short of the last point: from 0 the jumps to 2 and 4
        // are usable, the last point (8, 0) is behind the wall, and 6 is the farthest.
        let mut short: Vec<Point> = (0..7)
            .map(|k| Point::new(2.0 + 0.5 * k as f64, 0.0))
            .collect();
        short.push(Point::new(8.0, 0.0));
        assert_eq!(pull(&map, &short, 0.0), [short[0], short[6], short[7]]);
        // Lattice routes on the door map and a random map, at clearance 0 and at half
        // their threshold (where consecutive cells keep it).
        let mut checked = 0;
        for map in [door_map(true), random_map()] {
            let lattice = ClearanceLattice::new(&map);
            for (s, g) in [(61, 567), (158, 513), (0, 599), (55, 312), (29, 570)] {
                for t in [0.0, 0.3, 0.75] {
                    let Some(cells) = lattice.route(s, g, t) else {
                        continue;
                    };
                    let pts: Vec<Point> = cells.iter().map(|&k| lattice.centre(k)).collect();
                    for c in [0.0, 0.5 * t] {
                        if pts.windows(2).all(|w| keeps(&map, w[0], w[1], c)) {
                            let kept = assert_pulled(&map, &pts, c);
                            assert!(kept < pts.len() || pts.len() <= 2);
                            checked += 1;
                        }
                    }
                }
            }
        }
        assert!(checked >= 20, "only {checked} routes checked");
    }

    #[test]
    fn guides_too_long_for_the_encoding_are_pulled_at_less_clearance_or_dropped() {
        // The S-bend's corner-lattice route at clearance 1.9 has 53 cells; string-pulled at
        // 1.9, 0.97 · 1.9 or 0.9 · 1.9 it has 4 points (measured).
        let map = s_bend_map();
        let lattice = ClearanceLattice::corners(&map).unwrap();
        let (start, goal) = s_bend_ends();
        let cells = lattice
            .route(lattice.cell_of(start), lattice.cell_of(goal), 1.9)
            .unwrap();
        let mut staircase: Vec<Point> = cells.iter().map(|&k| lattice.centre(k)).collect();
        (staircase[0], *staircase.last_mut().unwrap()) = (start, goal);
        let guide = |points: Vec<Point>, clearance: f64| Guide { points, clearance };
        let shortest = guide(s_bend_touching().to_vec(), 0.0);
        let long = guide(staircase.clone(), 1.9);
        let n = long.points.len();
        // Within the limit nothing changes.
        let all = vec![shortest.clone(), long.clone()];
        assert_eq!(short_enough(&map, all.clone(), n), all);
        // Below it the long guide is pulled at 0.97 of its clearance, to at most the limit.
        let pulled = short_enough(&map, all.clone(), 8);
        assert_eq!(pulled[0], shortest);
        assert_eq!(pulled[1].clearance, 0.97 * 1.9);
        assert_eq!(pulled[1].points, pull(&map, &staircase, 0.97 * 1.9));
        assert!(pulled[1].points.len() <= 8);
        assert!(map.polyline_clearance(&pulled[1].points).distance >= pulled[1].clearance);
        // Below what any pull reaches it is dropped; the shortest guide never is.
        let dropped = short_enough(&map, all.clone(), 2);
        assert_eq!(dropped, vec![shortest.clone()]);
        let first_long = short_enough(&map, vec![long.clone(), shortest.clone()], 2);
        assert_eq!(first_long, vec![long]);
    }
}
