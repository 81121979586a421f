//! A final tightening of each route at its own clearance (an "elastic band" step).
//!
//! The colony finds which corridor a route takes and how far from the obstacles it stays;
//! what it does slowly is the last per cent of length, where every waypoint must slide
//! round its corner at just the route's clearance. [`tighten`] does that part
//! deterministically: it moves each waypoint towards the midpoint of its neighbours as
//! far as both of its segments keep the route's clearance (bisection on the step), sweep
//! after sweep. A move only shortens the route and never lowers its clearance, so the
//! tightened route dominates (or equals) the one it came from; it stays collision-free.

use imoabc_geometry::{ObstacleMap, Point};

/// Sweeps over the waypoints.
const SWEEPS: usize = 3;
/// Bisection steps per move.
const STEPS: usize = 4;
/// Push rounds of [`inflate`].
const INFLATE_ROUNDS: usize = 40;
/// [`inflate`] gives up after this many rounds without progress (neither fewer segments
/// below the clearance nor a larger least distance than in any round before): a corridor
/// too narrow for the clearance makes the pushes oscillate or drift, not converge. On the
/// maze map this ends failed inflations after 23 rounds on average instead of 40; no
/// inflation that succeeds within 40 rounds stalled that long.
const INFLATE_STALL: usize = 6;
/// The pushes of [`inflate`] aim 5 % beyond the clearance at first, then less and less
/// (the overshoot shrinks by this factor every round): a fixed overshoot made a route in a
/// corridor just twice the clearance wide bounce between the walls, never settling in
/// the middle. On the office map (doors about 1 m wide, 0.05 m cells) the front's top went
/// from clearance 0.444 to 0.495 (the exact front's: 0.5), its hypervolume ratio from
/// 0.887 to 0.987.
const INFLATE_DECAY: f64 = 0.8;

/// Whether segment `ab` is inside the box, collision-free and (for `c > 0`) at least `c`
/// from the obstacles: the test every pushed, tightened or string-pulled segment passes.
///
/// A segment inside the box and at least `c > 0` from every obstacle does not collide:
/// every way to collide (an obstacle's interior, a pinch point, a wall or pinch of the
/// box's edge, a seam) lies on an obstacle, at distance 0 (ARCHITECTURE.md, "Maps and
/// geometry"; the evaluation's violation skips the collision test for a route of positive
/// clearance likewise). So the collision test is only asked when `c` is within rounding of
/// 0 ([`inside_tolerance`](crate::roadmap::inside_tolerance)).
pub(crate) fn keeps(map: &ObstacleMap, a: Point, b: Point, c: f64) -> bool {
    // The clearance test (true for `c <= 0`) first: the moves that fail, fail it more
    // often than the collision test, which it then spares.
    map.segment_clearance_at_least(a, b, c) && keeps_clear(map, a, b, c)
}

/// [`keeps`] for a segment known to be at least `c` from the obstacles: the tests other
/// than the clearance test.
fn keeps_clear(map: &ObstacleMap, a: Point, b: Point, c: f64) -> bool {
    map.point_in_box(a)
        && map.point_in_box(b)
        && (c > crate::roadmap::inside_tolerance(a, b) || !map.segment_collides(a, b))
}

/// Inserts the midpoint of every segment (the route itself does not change), so that
/// [`tighten`] has vertices to wrap round corners with.
pub fn subdivide(route: &[Point]) -> Vec<Point> {
    let mut out = Vec::with_capacity(2 * route.len());
    for w in route.windows(2) {
        out.push(w[0]);
        out.push(Point::new(0.5 * (w[0].x + w[1].x), 0.5 * (w[0].y + w[1].y)));
    }
    out.extend(route.last().copied());
    out
}

/// Tightens `route` (start, waypoints, goal; the ends never move) while keeping its
/// clearance at least `clearance` (0: collision-free). Returns the number of waypoint
/// moves that changed a waypoint.
///
/// A move depends only on the waypoint and its two neighbours, so a sweep skips the
/// waypoints none of whose three points changed since it last looked at them: the route
/// comes out as if every waypoint were moved in every sweep, and the sweeps end as soon as
/// one changes nothing.
pub fn tighten(map: &ObstacleMap, route: &mut [Point], clearance: f64) -> usize {
    let mut moves = 0;
    if route.len() < 3 {
        return 0;
    }
    let mut stale = vec![true; route.len()];
    for _ in 0..SWEEPS {
        let before = moves;
        for i in 1..route.len() - 1 {
            if !std::mem::take(&mut stale[i]) {
                continue;
            }
            let (prev, at, next) = (route[i - 1], route[i], route[i + 1]);
            let target = Point::new(0.5 * (prev.x + next.x), 0.5 * (prev.y + next.y));
            if target == at {
                // Every step of the move leaves the waypoint where it is (as the midpoints
                // `subdivide` inserts): no test can change that.
                continue;
            }
            // Both segments must keep the clearance; the one that failed the last step is
            // tested first (a failing test stops at the first obstacle it finds, a
            // passing one must rule them all out), which changes nothing but the time.
            let mut next_side_first = false;
            let mut ok = |t: f64| {
                let p = at + (target - at) * t;
                let (first, second) = if next_side_first {
                    ((p, next), (prev, p))
                } else {
                    ((prev, p), (p, next))
                };
                if !keeps(map, first.0, first.1, clearance) {
                    return false;
                }
                let kept = keeps(map, second.0, second.1, clearance);
                next_side_first ^= !kept;
                kept
            };
            let best = if ok(1.0) {
                1.0
            } else {
                let (mut lo, mut hi) = (0.0, 1.0);
                for _ in 0..STEPS {
                    let mid = 0.5 * (lo + hi);
                    if ok(mid) {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                lo
            };
            let moved = at + (target - at) * best;
            if best > 0.0 && moved != at {
                route[i] = moved;
                moves += 1;
                stale[i - 1..=i + 1].fill(true);
            }
        }
        if moves == before {
            break;
        }
    }
    moves
}

/// For a segment `ab` that touches an obstacle at `at`: the unit normal pointing to the
/// side where a point a little off `at` is farther from the obstacles.
fn free_side(
    map: &ObstacleMap,
    a: Point,
    b: Point,
    at: Point,
    scale: f64,
) -> Option<nalgebra_vec::V> {
    let d = (b - a).try_normalize(1e-12)?;
    let left = nalgebra_vec::V::new(-d.y, d.x);
    let eps = 1e-3 * scale + 1e-9;
    let side = |s: f64| {
        let p = at + left * (s * eps);
        if map.point_in_obstacle(p) {
            -1.0
        } else {
            map.segment_clearance(p, p).distance
        }
    };
    let (l, r) = (side(1.0), side(-1.0));
    if l <= 0.0 && r <= 0.0 {
        return None;
    }
    Some(if l >= r { left } else { -left })
}

mod nalgebra_vec {
    pub type V = imoabc_geometry::parry2d_f64::na::Vector2<f64>;
}

/// A route in the same corridor as `route` that keeps clearance at least `clearance`:
/// every segment (after subdividing twice) closer than that to an obstacle pushes its
/// ends away from its nearest obstacle point (to the free side when it touches one), for
/// up to `INFLATE_ROUNDS` rounds (fewer when it stalls, see `INFLATE_STALL`), then the
/// result is [`tighten`]ed at that clearance. `None` when the pushed route still comes
/// closer than `clearance`, collides or leaves the box (the corridor is too narrow, or
/// start or goal is too close to an obstacle), and for fewer than two points or a
/// clearance that is not positive (NaN included).
///
/// Tightening moves a waypoint only where both its segments pass `keeps`, so the
/// tightened route keeps `clearance` wherever the pushed one did: whether there is a
/// route is decided by the pushes alone ([`inflates`]).
pub fn inflate(map: &ObstacleMap, route: &[Point], clearance: f64) -> Option<Vec<Point>> {
    let mut r = pushed(map, route, clearance)?;
    tighten(map, &mut r, clearance);
    Some(r)
}

/// Whether [`inflate`] gives a route, without the tightening (which does not change the
/// answer, and costs more than the pushes on a long route): what a search for the largest
/// clearance a corridor holds asks.
pub fn inflates(map: &ObstacleMap, route: &[Point], clearance: f64) -> bool {
    pushed(map, route, clearance).is_some()
}

/// The pushes of [`inflate`]: the route subdivided twice and pushed until every segment
/// passes [`keeps`] at `clearance`, untightened; `None` as for [`inflate`].
fn pushed(map: &ObstacleMap, route: &[Point], clearance: f64) -> Option<Vec<Point>> {
    if route.len() < 2 || clearance.is_nan() || clearance <= 0.0 {
        return None;
    }
    let mut r = subdivide(&subdivide(route));
    let n = r.len();
    // What is known of each segment with its current ends: `clear`, that it was at least
    // a round's target from the obstacles (targets only fall, so it stays so until an end
    // moves); `keeps`, the result of `keeps` at `clearance`. Each known fact is what the
    // test would answer again, so skipping it changes nothing but the time.
    let mut clear = vec![false; n - 1];
    let mut kept: Vec<Option<bool>> = vec![None; n - 1];
    let mut done = false;
    // Progress: the fewest segments below `clearance` and the largest least distance seen.
    let (mut least_bad, mut most_worst, mut stalled) = (usize::MAX, f64::NEG_INFINITY, 0);
    for round in 0..INFLATE_ROUNDS {
        let target = clearance * (1.0 + 0.05 * INFLATE_DECAY.powi(round as i32));
        let mut worst = f64::INFINITY;
        let mut bad = 0;
        // Every segment closer than the target pushes its movable ends away from its
        // nearest obstacle point (along the outward bisector when it touches one).
        for i in 0..n - 1 {
            if clear[i] {
                continue;
            }
            let Some(c) = map.segment_clearance_within(r[i], r[i + 1], target) else {
                clear[i] = true;
                // At least the target from the obstacles, so at least `clearance`: `keeps`
                // needs only its other tests.
                kept[i].get_or_insert_with(|| keeps_clear(map, r[i], r[i + 1], clearance));
                continue;
            };
            worst = worst.min(c.distance);
            bad += usize::from(c.distance < clearance);
            let away = if c.distance > 1e-9 {
                Some((c.on_segment - c.on_obstacle) / c.distance)
            } else {
                free_side(map, r[i], r[i + 1], c.on_segment, target)
            };
            let Some(dir) = away else { continue };
            let push = dir * (target - c.distance);
            for j in [i, i + 1] {
                if j > 0 && j < n - 1 {
                    r[j] += push;
                    for k in [j - 1, j] {
                        clear[k] = false;
                        kept[k] = None;
                    }
                }
            }
        }
        if bad < least_bad || worst > most_worst {
            stalled = 0;
        } else {
            stalled += 1;
        }
        least_bad = least_bad.min(bad);
        most_worst = most_worst.max(worst);
        if (0..n - 1).all(|i| *kept[i].get_or_insert_with(|| keeps(map, r[i], r[i + 1], clearance)))
        {
            done = true;
            break;
        }
        if stalled >= INFLATE_STALL {
            break;
        }
    }
    done.then_some(r)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::polyline::length;
    use crate::planner::test_maps::{bar_map, door_map, s_bend_ends, s_bend_map, s_bend_touching};

    /// Inflation answers for routes inside the box only: a route that leaves the box, far
    /// from every obstacle (the box's edge is none), does not inflate, and the same route
    /// inside the box does.
    #[test]
    fn a_route_outside_the_box_does_not_inflate() {
        use crate::planner::test_maps::map_where;
        let map = map_where(20, 8, 1.0, [0.0, 0.0], |x, y| x == 10 && y == 6);
        let dip = |y: f64| {
            [
                Point::new(1.0, 2.0),
                Point::new(10.0, y),
                Point::new(19.0, 2.0),
            ]
        };
        assert_eq!(pushed(&map, &dip(-1.0), 0.5), None);
        assert!(!inflates(&map, &dip(-1.0), 0.5));
        let inside = pushed(&map, &dip(1.0), 0.5).expect("far from the one obstacle");
        assert!(inside.iter().all(|&p| map.point_in_box(p)), "{inside:?}");
    }

    #[test]
    fn a_bent_route_in_free_space_becomes_nearly_straight() {
        let map = ObstacleMap::from_mask(10, 10, &[false; 100], 1.0, [0.0, 0.0]).unwrap();
        let mut r = [
            Point::new(0.0, 0.0),
            Point::new(1.0, 8.0),
            Point::new(9.0, 1.0),
            Point::new(10.0, 10.0),
        ];
        let before = length(&r);
        assert!(tighten(&map, &mut r, 0.0) > 0);
        assert!(length(&r) < before);
        assert!(length(&r) < 200f64.sqrt() * 1.05, "{}", length(&r));
    }

    #[test]
    fn inflation_keeps_its_corridor_up_to_its_half_width_and_fails_above() {
        // A corridor 4 cells wide (rows 3..7 free) between two walls, with a bend: the
        // route enters at the left, runs along the lower wall and leaves at the right.
        let (w, h) = (30, 10);
        let mask: Vec<bool> = (0..w * h).map(|i| !(3..7).contains(&(i / w))).collect();
        let map = ObstacleMap::from_mask(w, h, &mask, 1.0, [0.0, 0.0]).unwrap();
        let route = [
            Point::new(0.0, 5.0),
            Point::new(10.0, 3.2),
            Point::new(20.0, 3.2),
            Point::new(30.0, 5.0),
        ];
        let inflated = inflate(&map, &route, 1.5).expect("1.5 fits a corridor of half-width 2");
        assert!(map.polyline_clearance(&inflated).distance >= 1.5);
        assert!(!map.polyline_collides(&inflated));
        assert_eq!(
            (inflated[0], *inflated.last().unwrap()),
            (route[0], route[3])
        );
        assert!(
            inflate(&map, &route, 2.2).is_none(),
            "2.2 is wider than the corridor allows"
        );
    }

    #[test]
    fn tightening_keeps_clearance_and_freedom() {
        // A wall in the middle with a gap at the top.
        let mask: Vec<bool> = (0..400).map(|i| i % 20 == 10 && i / 20 >= 4).collect();
        let map = ObstacleMap::from_mask(20, 20, &mask, 1.0, [0.0, 0.0]).unwrap();
        let mut r = vec![
            Point::new(2.0, 2.0),
            Point::new(2.0, 10.0),
            Point::new(4.0, 19.0),
            Point::new(10.0, 19.5),
            Point::new(16.0, 19.0),
            Point::new(18.0, 10.0),
            Point::new(18.0, 2.0),
        ];
        let c = map.polyline_clearance(&r).distance;
        assert!(c > 2.0, "{c}");
        let before = length(&r);
        tighten(&map, &mut r, c);
        let after = length(&r);
        assert!(after < before);
        assert!(!map.polyline_collides(&r));
        assert!(map.polyline_clearance(&r).distance >= c);
        assert_eq!(r[0], Point::new(2.0, 2.0));
        assert_eq!(r[6], Point::new(18.0, 2.0));
    }

    /// Tightening as its docs define it: every waypoint moved in every sweep.
    fn tighten_every_waypoint(map: &ObstacleMap, route: &mut [Point], clearance: f64) {
        for _ in 0..SWEEPS {
            for i in 1..route.len().saturating_sub(1) {
                let (prev, at, next) = (route[i - 1], route[i], route[i + 1]);
                let target = Point::new(0.5 * (prev.x + next.x), 0.5 * (prev.y + next.y));
                let ok = |t: f64| {
                    let p = at + (target - at) * t;
                    keeps(map, prev, p, clearance) && keeps(map, p, next, clearance)
                };
                let (mut lo, mut hi) = (0.0, 1.0);
                if ok(1.0) {
                    lo = 1.0;
                } else {
                    for _ in 0..STEPS {
                        let mid = 0.5 * (lo + hi);
                        *(if ok(mid) { &mut lo } else { &mut hi }) = mid;
                    }
                }
                route[i] = at + (target - at) * lo;
            }
        }
    }

    proptest::proptest! {
        /// Skipping the waypoints whose neighbourhood did not change gives the route that
        /// moving every waypoint in every sweep gives, on cluttered maps at several
        /// clearances.
        #[test]
        fn tightening_skips_only_what_would_not_change(
            seed in 0u64..1000,
            points in proptest::collection::vec((1.0f64..16.0, -2.0f64..8.0), 3..12),
            clearance in proptest::sample::select(vec![0.0, 0.1, 0.3]),
        ) {
            let map = crate::planner::test_maps::random_map_of(seed, 8, 1);
            let route: Vec<Point> = points.iter().map(|&(x, y)| Point::new(x, y)).collect();
            let (mut fast, mut every) = (route.clone(), route);
            tighten(&map, &mut fast, clearance);
            tighten_every_waypoint(&map, &mut every, clearance);
            proptest::prop_assert_eq!(fast, every);
        }
    }

    /// What lets [`inflates`] skip the tightening, and [`inflate`] the test after it:
    /// every route `inflate` gives passes [`keeps`] on every segment, and there is one
    /// exactly when `inflates` says so, on cluttered random maps from the shortest route
    /// between far apart free cells at several clearances.
    #[test]
    fn inflated_routes_keep_their_clearance_without_a_test_after_tightening() {
        use crate::planner::test_maps::random_map_of;
        use crate::roadmap::VisibilityGraph;
        let mut inflated = 0;
        for seed in 0..24u64 {
            let map = random_map_of(seed, 6, 1);
            // The free cell centres (the map is 30 × 20 cells of 0.5 from (1, −2)).
            let free: Vec<Point> = (0..600)
                .map(|k| Point::new(1.25 + 0.5 * (k % 30) as f64, -1.75 + 0.5 * (k / 30) as f64))
                .filter(|&p| map.segment_clearance(p, p).distance > 0.0)
                .collect();
            let graph = VisibilityGraph::new(&map);
            let (start, goal) = (free[0], free[free.len() - 1]);
            let Some(route) = graph.shortest_path(start, goal) else {
                continue;
            };
            for c in [0.05, 0.1, 0.2, 0.3, 0.45] {
                let r = inflate(&map, &route, c);
                assert_eq!(r.is_some(), inflates(&map, &route, c), "seed {seed} at {c}");
                let Some(r) = r else { continue };
                inflated += 1;
                assert_eq!((r[0], r[r.len() - 1]), (start, goal));
                for w in r.windows(2) {
                    assert!(keeps(&map, w[0], w[1], c), "seed {seed} at {c}: {w:?}");
                }
            }
        }
        assert!(inflated >= 40, "only {inflated} routes inflated");
    }

    #[test]
    fn routes_without_waypoints_are_left_alone_and_one_waypoint_is_tightened() {
        let map = ObstacleMap::from_mask(10, 10, &[false; 100], 1.0, [0.0, 0.0]).unwrap();
        for n in 0..3 {
            let mut r: Vec<Point> = (0..n).map(|k| Point::new(k as f64, 1.0)).collect();
            assert_eq!(tighten(&map, &mut r, 0.0), 0, "{n} points");
        }
        let mut r = [
            Point::new(0.0, 0.0),
            Point::new(5.0, 8.0),
            Point::new(10.0, 0.0),
        ];
        assert!(tighten(&map, &mut r, 0.0) > 0);
        assert_eq!(r[1], Point::new(5.0, 0.0));
    }

    #[test]
    fn a_move_is_the_largest_bisection_step_that_keeps_the_route_free() {
        let map = bar_map();
        // The midpoint of start and goal, (5, 10), is inside the bar. From x = 14 the steps
        // 1/2, 1/4, 3/8, 5/16 of the way to it are tried: only 1/4 keeps both segments
        // right of the bar's corners (they cross y = 8 at x > 10 while the waypoint's x is
        // above 11 2/3), so the waypoint lands at 14 − 9 / 4 = 11.75; from there even 1/16
        // of the way is too far. At x = 12 no step of 1/16 or more keeps the route free:
        // no move.
        for (from, moves, to) in [(14.0, 1, 11.75), (12.0, 0, 12.0)] {
            let mut r = [
                Point::new(5.0, 2.0),
                Point::new(from, 10.0),
                Point::new(5.0, 18.0),
            ];
            assert!(!map.polyline_collides(&r));
            assert_eq!(tighten(&map, &mut r, 0.0), moves, "from x = {from}");
            assert_eq!(r[1], Point::new(to, 10.0));
            assert!(!map.polyline_collides(&r));
        }
    }

    #[test]
    fn the_free_side_of_a_touching_segment_points_away_from_the_obstacle() {
        // The upper right quadrant [10, 20]² is blocked (rows 0..10 are the top).
        let mask: Vec<bool> = (0..400).map(|i| i / 20 < 10 && i % 20 >= 10).collect();
        let map = ObstacleMap::from_mask(20, 20, &mask, 1.0, [0.0, 0.0]).unwrap();
        let r = 0.5f64.sqrt();
        // A diagonal touching the corner (10, 10): its left normal (1, 1)/√2 points into
        // the block, so the free side is the other one.
        let (a, b, at) = (
            Point::new(5.0, 15.0),
            Point::new(15.0, 5.0),
            Point::new(10.0, 10.0),
        );
        let side = free_side(&map, a, b, at, 1.0).expect("one side is free");
        assert!(
            (side.x + r).abs() < 1e-12 && (side.y + r).abs() < 1e-12,
            "{side:?}"
        );
        // Along the block's lower face, heading −x: the left normal (0, −1) is the free side.
        let (a, b) = (Point::new(18.0, 10.0), Point::new(2.0, 10.0));
        let side = free_side(&map, a, b, Point::new(14.0, 10.0), 1.0).expect("below is free");
        assert!(
            side.x.abs() < 1e-12 && (side.y + 1.0).abs() < 1e-12,
            "{side:?}"
        );
        // The probes stay close to the segment: with a second block [5, 7]² on the free
        // side, 4.2 away, a push scale of 5 still finds that side free.
        let mut mask = mask;
        for (i, blocked) in mask.iter_mut().enumerate() {
            *blocked |= (13..15).contains(&(i / 20)) && (5..7).contains(&(i % 20));
        }
        let crowded = ObstacleMap::from_mask(20, 20, &mask, 1.0, [0.0, 0.0]).unwrap();
        assert!(crowded.point_in_obstacle(Point::new(6.5, 6.5)));
        let (a, b) = (Point::new(5.0, 15.0), Point::new(15.0, 5.0));
        let side = free_side(&crowded, a, b, at, 5.0).expect("one side is free");
        assert!(
            (side.x + r).abs() < 1e-12 && (side.y + r).abs() < 1e-12,
            "{side:?}"
        );
        // Inside the block neither side is free; a point segment has no sides.
        let (a, b) = (Point::new(12.0, 15.0), Point::new(18.0, 15.0));
        assert_eq!(free_side(&map, a, b, Point::new(15.0, 15.0), 1.0), None);
        assert_eq!(free_side(&map, at, at, at, 1.0), None);
    }

    #[test]
    fn inflation_needs_a_route_and_a_positive_clearance() {
        let mask: Vec<bool> = (0..300).map(|i| !(3..7).contains(&(i / 30))).collect();
        let map = ObstacleMap::from_mask(30, 10, &mask, 1.0, [0.0, 0.0]).unwrap();
        let straight = [Point::new(0.0, 5.0), Point::new(30.0, 5.0)];
        let inflated = inflate(&map, &straight, 1.5).expect("a straight route down the middle");
        assert_eq!(
            (inflated[0], *inflated.last().unwrap()),
            (straight[0], straight[1])
        );
        assert!(map.polyline_clearance(&inflated).distance >= 1.5);
        for clearance in [0.0, -1.0, f64::NAN] {
            assert_eq!(
                inflate(&map, &straight, clearance),
                None,
                "clearance {clearance}"
            );
        }
        // The ends never move: a goal 0.2 from the wall cannot be pushed to 1.5.
        let low_goal = [
            Point::new(0.0, 5.0),
            Point::new(15.0, 5.0),
            Point::new(30.0, 3.2),
        ];
        assert_eq!(inflate(&map, &low_goal, 1.5), None);
        let low_start = [
            Point::new(0.0, 3.2),
            Point::new(15.0, 5.0),
            Point::new(30.0, 5.0),
        ];
        assert_eq!(inflate(&map, &low_start, 1.5), None);
        assert_eq!(inflate(&map, &straight[..1], 1.5), None);
        assert_eq!(inflate(&map, &[], 1.5), None);
    }

    #[test]
    fn inflation_follows_an_s_bend_up_to_nearly_its_half_width() {
        // An S-shaped corridor 4 cells wide: a lower band, a riser, an upper band. The
        // routes take the inner corners (through them, and 0.1 inside), and inflation must
        // reach every clearance up to 1.99 of the half-width 2 (measured: all do). The push
        // direction, its size, the overshoot schedule and giving up are all on this path.
        let map = s_bend_map();
        let (start, goal) = s_bend_ends();
        let near = [start, Point::new(26.1, 7.9), Point::new(29.9, 18.1), goal];
        let touching = s_bend_touching();
        for route in [near, touching] {
            assert!(!map.polyline_collides(&route));
            for c in [0.5, 1.0, 1.5, 1.8, 1.9, 1.95, 1.99] {
                let inflated = inflate(&map, &route, c)
                    .unwrap_or_else(|| panic!("{route:?} not inflated to {c}"));
                assert!(map.polyline_clearance(&inflated).distance >= c);
            }
        }
    }

    /// [`keeps`] as its first line reads, every test asked: the collision test at every
    /// clearance.
    fn keeps_every_test(map: &ObstacleMap, a: Point, b: Point, c: f64) -> bool {
        map.point_in_box(a)
            && map.point_in_box(b)
            && (c <= 0.0 || map.segment_clearance_at_least(a, b, c))
            && !map.segment_collides(a, b)
    }

    /// Sparing the collision test where the clearance test passed changes no answer: on
    /// cluttered random maps (pinch points between diagonal cells, obstacles on the box's
    /// edge), for segments between points of a quarter-cell grid (through cell corners,
    /// along cell edges and the box's edge, and a little outside the box) at clearances
    /// from 0 up, rounding-small ones included. Enough segments collide, and enough pass
    /// without the collision test, for a wrong spare to show.
    #[test]
    fn a_segment_that_keeps_a_positive_clearance_needs_no_collision_test() {
        use crate::planner::test_maps::{random_map_of, Lcg};
        let mut rng = Lcg(0x9e37_79b9_7f4a_7c15u64);
        let mut next = |n: u64| rng.below(n);
        let (mut colliding, mut spared) = (0, 0);
        for seed in 0..12u64 {
            // About a third blocked: many pinches and walls.
            let map = random_map_of(seed, 3, 1);
            for _ in 0..400 {
                // The box is [1, 16] × [−2, 8]; points from a quarter cell outside it.
                let point = |next: &mut dyn FnMut(u64) -> u64| {
                    Point::new(
                        0.875 + 0.125 * next(122) as f64,
                        -2.125 + 0.125 * next(82) as f64,
                    )
                };
                // Short segments (most cross a few cells), and some across the map.
                let a = point(&mut next);
                let b = if next(4) == 0 {
                    point(&mut next)
                } else {
                    a + nalgebra_vec::V::new(
                        0.125 * (next(33) as f64 - 16.0),
                        0.125 * (next(33) as f64 - 16.0),
                    )
                };
                for c in [0.0, 1e-13, 1e-6, 0.01, 0.1, 0.25, 0.5] {
                    let expected = keeps_every_test(&map, a, b, c);
                    assert_eq!(keeps(&map, a, b, c), expected, "{a} to {b} at {c}");
                    colliding += usize::from(c == 0.0 && !expected && map.point_in_box(a));
                    spared += usize::from(expected && c >= 0.01);
                }
            }
        }
        assert!(
            colliding >= 500 && spared >= 500,
            "{colliding} colliding, {spared} spared"
        );
    }

    #[test]
    fn usable_segments_are_inside_the_box_free_and_keep_the_clearance() {
        // The door map's box is [1, 16] × [−2, 8]; its wall fills x ∈ [6, 6.5].
        let map = door_map(true);
        let (a, b) = (Point::new(2.0, 0.0), Point::new(4.0, 0.0));
        assert!(keeps(&map, a, b, 0.0) && keeps(&map, a, b, -1.0));
        // (2, 0) to (4, 0) is 2 from the wall and 2 from the box's bottom (not an
        // obstacle), but 1 from the box's left edge — which is no obstacle either.
        let exact = map.segment_clearance(a, b).distance;
        assert!(keeps(&map, a, b, exact) && !keeps(&map, a, b, exact + 1e-6));
        assert!(
            !keeps(&map, Point::new(0.5, 0.0), b, 0.0),
            "a start outside the box"
        );
        assert!(
            !keeps(&map, a, Point::new(4.0, 8.5), 0.0),
            "an end outside the box"
        );
        assert!(
            !keeps(&map, a, Point::new(10.0, 0.0), 0.0),
            "through the wall"
        );
    }
}
