//! A last tightening of the front's routes, in rounds: an elastic band given the waypoints
//! a corner at clearance `c > 0` needs.

use imoabc_geometry::{ObstacleMap, Point};

use super::guides::pull;
use super::polish::{subdivide, tighten};
use super::polyline;

/// Most rounds of [`tighten_in_rounds`].
const MAX_ROUNDS: usize = 3;
/// [`tighten_in_rounds`] stops when a round shortens the route by less than this fraction
/// of its length.
const ROUND_GAIN: f64 = 1e-4;
/// [`tighten_in_rounds`] subdivides no further than this many points.
const MAX_ROUND_POINTS: usize = 4096;

/// `route` (already [`tighten`]ed at `clearance`, 0: collision-free) tightened further in
/// rounds. A round string-pulls the route at `clearance` (which drops the waypoints its
/// straight stretches do not need), [`subdivide`]s it and [`tighten`]s it; the rounds end
/// when one shortens the route by less than 10⁻⁴ of its length, after three rounds, or
/// before the route would exceed 4,096 points. The result is string-pulled once more.
///
/// A sweep of [`tighten`] moves a waypoint at most to its neighbours' midpoint, so a route
/// drawn round a far corner needs many sweeps, and a corner at clearance `c > 0` is wrapped
/// by an arc, which needs more waypoints near it than elsewhere: the pulls take the
/// waypoints off the straight stretches, and the subdivisions give the bends new ones.
/// Every step keeps `clearance` and none lengthens the route, so the result dominates (or
/// equals) `route`, up to a subdivided midpoint that rounding puts inside an obstacle a
/// route touches (the caller checks the result).
pub fn tighten_in_rounds(map: &ObstacleMap, route: &[Point], clearance: f64) -> Vec<Point> {
    let mut points = route.to_vec();
    let mut length = polyline::length(&points);
    for _ in 0..MAX_ROUNDS {
        if 2 * points.len() > MAX_ROUND_POINTS {
            break;
        }
        let mut next = subdivide(&pull(map, &points, clearance));
        tighten(map, &mut next, clearance);
        let shorter = polyline::length(&next);
        let gain = length - shorter;
        points = next;
        length = shorter;
        if gain < ROUND_GAIN * length {
            break;
        }
    }
    pull(map, &points, clearance)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::polish::keeps;
    use crate::planner::polyline::length;
    use crate::planner::test_maps::bar_map;

    /// The shortest route at clearance `c` from (5, 2) to (5, 18) on [`bar_map`]: tangent
    /// to the circle of radius `c` round the corner (10, 8), its arc to (10 + c, 8), up to
    /// (10 + c, 12), and the mirror image round (10, 12).
    fn round_the_bar(c: f64) -> f64 {
        let (dx, dy) = (-5.0f64, -6.0f64);
        let d = dx.hypot(dy);
        let tangent = (d * d - c * c).sqrt();
        // The tangent point's angle at the corner, and the arc from there to angle 0.
        let at = dy.atan2(dx) + (c / d).acos();
        2.0 * (tangent + c * -at) + 4.0
    }

    #[test]
    fn rounds_of_tightening_come_close_to_the_shortest_route_round_a_corner_and_never_below() {
        let map = bar_map();
        let coarse = [
            Point::new(5.0, 2.0),
            Point::new(13.0, 6.0),
            Point::new(13.0, 14.0),
            Point::new(5.0, 18.0),
        ];
        for c in [0.5, 1.0, 2.0] {
            let exact = round_the_bar(c);
            // A route of 25 points, tightened until it stops changing.
            let mut once = subdivide(&subdivide(&subdivide(&coarse)));
            while tighten(&map, &mut once, c) > 0 {}
            let rounds = tighten_in_rounds(&map, &once, c);
            let (l1, lr) = (length(&once), length(&rounds));
            assert!(map.polyline_clearance(&rounds).distance >= c);
            assert!(!map.polyline_collides(&rounds));
            assert_eq!(
                (rounds[0], rounds[rounds.len() - 1]),
                (coarse[0], coarse[3])
            );
            assert!(
                lr >= exact * (1.0 - 1e-12),
                "{lr} below the shortest {exact}"
            );
            // The band alone stops 0.3–0.4 % above the shortest; the rounds close most of
            // that (0.03–0.08 % above, on 9–29 points).
            assert!(l1 > exact * 1.002, "{l1} against {exact}");
            assert!(lr < exact * 1.001, "{lr} against {exact}");
            assert!(
                lr - exact < 0.35 * (l1 - exact),
                "{lr}, {l1} against {exact}"
            );
            // The last pull leaves no waypoint its neighbours could do without.
            assert!(
                rounds.windows(3).all(|w| !keeps(&map, w[0], w[2], c)),
                "{rounds:?}"
            );
        }
        // From a band tightened by one call only (24.25, 15–19 % above): the pulls let
        // the rounds come within 2 % at clearance 0.5 and 1 (subdividing alone, 7–10 %).
        for c in [0.5, 1.0] {
            let exact = round_the_bar(c);
            let mut once = subdivide(&subdivide(&subdivide(&coarse)));
            tighten(&map, &mut once, c);
            let rounds = tighten_in_rounds(&map, &once, c);
            assert!(map.polyline_clearance(&rounds).distance >= c);
            let lr = length(&rounds);
            assert!(
                exact * (1.0 - 1e-12) <= lr && lr < exact * 1.02,
                "{lr} against {exact}"
            );
        }
    }
}
