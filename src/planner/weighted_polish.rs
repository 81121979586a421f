//! Polishing a front of routes whose two objectives are sums over segments
//! ([`sums_over_segments`](crate::objectives::RouteObjective::sums_over_segments):
//! length, a cost map's integral, a user's own such objective): each route of the front
//! is moved, waypoint by waypoint, to lower the weighted sum of its objectives whose
//! weights are the front's local trade-off at that route (the normal of the chord between
//! its two neighbours on the front), which only the waypoint's two segments decide. The
//! polished route is offered beside the original; the front keeps whichever is not
//! dominated.

use super::polish;
use super::problem::PathProblem;
use imoabc_geometry::Point;
use rayon::prelude::*;

/// The first step of every waypoint: this share of the route's mean segment length
/// (after the midpoints are inserted).
const FIRST_STEP: f64 = 0.125;

/// A waypoint's step grows by this factor after a move (up to `GROW⁴` times the first)
/// and shrinks by `SHRINK` after none.
const GROW: f64 = 2.0;

/// See [`GROW`].
const SHRINK: f64 = 0.5;

/// A waypoint whose step shrank below `SHRINK^STEPS` times the first is done, until a
/// neighbour moves. On the bundled cost-map cases (seed 1) 3 gave the hypervolume of 4
/// within 6·10⁻⁴ at 15 % fewer instructions on map 4 (2.77 against 3.24 G for the plan);
/// 2 missed the refracted optimum of the unit test by more than 10⁻³.
const STEPS: usize = 3;

/// The most sweeps over the waypoints.
const MAX_SWEEPS: usize = 200;

/// The moves tried at each waypoint in turn until one lowers the weighted sum, as (along,
/// across) the chord between its neighbours: across it bends the route, along it spreads
/// the waypoints where the route curves (without those, the bundled cases' hypervolume
/// was 0.1–0.5 % lower).
const DIRECTIONS: [(f64, f64); 4] = [(0.0, 1.0), (0.0, -1.0), (1.0, 0.0), (-1.0, 0.0)];

/// Whether the front of `problem`'s routes can be polished by [`polish_front`]: two
/// objectives, each a sum over the route's segments and cheap to call (not
/// [`batched`](crate::objectives::RouteObjective::batched)), and no minimum turn radius.
pub(super) fn applies(problem: &PathProblem<'_>) -> bool {
    problem.objectives().len() == 2
        && problem.min_turn_radius() == 0.0
        && problem
            .objectives()
            .iter()
            .all(|o| o.sums_over_segments() && !o.batched())
}

/// The polished forms of the routes on the front of `routes` (each its points and its
/// objective values, in their own directions; see the module docs), in the front's order
/// by its first objective; a route that no move improves gives none.
pub(super) fn polish_front(
    problem: &PathProblem<'_>,
    routes: &[(&[Point], &[f64])],
) -> Vec<Vec<Point>> {
    let values: Vec<Vec<f64>> = routes.iter().map(|(_, v)| minimised(problem, v)).collect();
    let mut front: Vec<usize> = (0..routes.len())
        .filter(|&i| {
            !(0..routes.len())
                .any(|j| imoabc_core::pareto::pareto_dominates(&values[j], &values[i]))
        })
        .collect();
    front.sort_by(|&a, &b| values[a][0].total_cmp(&values[b][0]));
    front.dedup_by(|a, b| values[*a] == values[*b]);
    if front.len() < 2 || values[front[0]].len() != 2 {
        return Vec::new();
    }
    let weights: Vec<[f64; 2]> = (0..front.len())
        .map(|k| {
            let lo = &values[front[k.saturating_sub(1)]];
            let hi = &values[front[(k + 1).min(front.len() - 1)]];
            [lo[1] - hi[1], hi[0] - lo[0]]
        })
        .collect();
    front
        .par_iter()
        .zip(&weights)
        .filter_map(|(&i, w)| polished(problem, routes[i].0, w))
        .collect()
}

/// The objective values as minimised.
fn minimised(problem: &PathProblem<'_>, values: &[f64]) -> Vec<f64> {
    problem
        .objectives()
        .iter()
        .zip(values)
        .map(|(o, &v)| o.direction().minimised(v))
        .collect()
}

/// `route` moved waypoint by waypoint to lower `w · objectives`; `None` when nothing
/// moved.
fn polished(problem: &PathProblem<'_>, route: &[Point], w: &[f64; 2]) -> Option<Vec<Point>> {
    if !(w[0] > 0.0 && w[1] > 0.0) {
        return None;
    }
    let map = problem.map();
    let mut p = polish::subdivide(route);
    let n = p.len();
    let length: f64 = p.windows(2).map(|s| (s[1] - s[0]).norm()).sum();
    let first = FIRST_STEP * length / (n - 1) as f64;
    let (least_step, largest_step) = (first * SHRINK.powi(STEPS as i32), first * GROW.powi(4));
    // The weighted sum of one segment alone; the route's is the sum over its segments.
    let weighted = |a: Point, b: Point| -> f64 {
        let pts = [a, b];
        let view = problem.view(&pts);
        problem
            .objectives()
            .iter()
            .zip(w)
            .map(|(o, &wk)| wk * o.direction().minimised(o.evaluate(&view)))
            .sum()
    };
    let mut segment: Vec<f64> = p.windows(2).map(|s| weighted(s[0], s[1])).collect();
    let mut moved = false;
    // Each waypoint's own step: larger after a move, smaller after none; a waypoint is
    // done when its step falls below the least, until a neighbour moves.
    let mut step = vec![first; n];
    for _ in 0..MAX_SWEEPS {
        let mut any = false;
        for j in 1..n - 1 {
            if step[j] < least_step {
                continue;
            }
            let (a, c) = (p[j - 1], p[j + 1]);
            let d = c - a;
            let len = d.norm();
            if len == 0.0 {
                step[j] = 0.0;
                continue;
            }
            any = true;
            let tangent = d / len;
            let mut normal = tangent;
            (normal.x, normal.y) = (-tangent.y, tangent.x);
            let base = segment[j - 1] + segment[j];
            // The first move that lowers the waypoint's two segments' sum.
            let mut found: Option<(f64, f64, Point)> = None;
            let least = base - 1e-12 * base.abs().max(1.0);
            for dir in DIRECTIONS.map(|(t, n)| tangent * t + normal * n) {
                let q = p[j] + dir * step[j];
                let (before, after) = (weighted(a, q), weighted(q, c));
                if before + after < least
                    && polish::keeps(map, a, q, 0.0)
                    && polish::keeps(map, q, c, 0.0)
                {
                    found = Some((before, after, q));
                    break;
                }
            }
            match found {
                Some((before, after, q)) => {
                    p[j] = q;
                    (segment[j - 1], segment[j]) = (before, after);
                    step[j] = (step[j] * GROW).min(largest_step);
                    for k in [j - 1, j + 1] {
                        step[k] = step[k].max(least_step);
                    }
                    moved = true;
                }
                None => step[j] *= SHRINK,
            }
        }
        if !any {
            break;
        }
    }
    moved.then_some(p)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::dev::raster_reference::cost_integral;
    use crate::objectives::{Builtins, ObjectiveSet};
    use crate::planner::Planner;
    use imoabc_geometry::{CostMap, ObstacleMap};
    use std::sync::Arc;

    /// A 20 × 10 cost map of two regions, `x < 10` of cost `left` and the rest of cost
    /// `right`, and its obstacle-free map.
    fn two_regions(left: u8, right: u8) -> (ObstacleMap, Arc<CostMap>) {
        let (w, h) = (20, 10);
        let cells = (0..w * h)
            .map(|i| if i % w < 10 { left } else { right })
            .collect();
        let costs = CostMap::new(w, h, cells, 1.0, [0.0, 0.0]).unwrap();
        (ObstacleMap::from_cost_map(&costs).unwrap(), Arc::new(costs))
    }

    fn objectives(costs: &Arc<CostMap>, names: &str) -> ObjectiveSet {
        let builtins = Builtins {
            cost_map: Some(costs.clone()),
        };
        ObjectiveSet::parse(names, &builtins).unwrap()
    }

    /// `w_l · length + w_c · cost` of `route`, the cost by the clipping integral.
    fn weighted_sum(costs: &CostMap, route: &[Point], w: [f64; 2]) -> f64 {
        route
            .windows(2)
            .map(|s| w[0] * (s[1] - s[0]).norm() + w[1] * cost_integral(costs, s[0], s[1]))
            .sum()
    }

    #[test]
    fn a_route_across_two_regions_is_polished_to_the_refracted_one() {
        // The least `w_l · length + w_c · cost` from a to b bends at the boundary x = 10
        // by Snell's law; its value, found here by golden-section search over the
        // crossing point, bounds every route's from below.
        let (map, costs) = two_regions(20, 200);
        let (a, b) = (Point::new(1.5, 1.5), Point::new(18.5, 8.5));
        let w = [1.0, 0.05];
        let (n1, n2) = (w[0] + w[1] * 20.0, w[0] + w[1] * 200.0);
        let through = |y: f64| {
            let m = Point::new(10.0, y);
            n1 * (m - a).norm() + n2 * (b - m).norm()
        };
        let (mut lo, mut hi) = (a.y, b.y);
        let g = 0.5 * (5f64.sqrt() - 1.0);
        for _ in 0..200 {
            let (x1, x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
            if through(x1) < through(x2) {
                hi = x2;
            } else {
                lo = x1;
            }
        }
        let best = through(0.5 * (lo + hi));
        let problem = Planner::new(&map)
            .objectives(objectives(&costs, "length,cost"))
            .start([a.x, a.y])
            .goal([b.x, b.y])
            .problem()
            .unwrap();
        assert!(applies(&problem));
        let route: Vec<Point> = (0..=8).map(|k| a + (b - a) * (k as f64 / 8.0)).collect();
        let before = weighted_sum(&costs, &route, w);
        assert!(
            before > 1.02 * best,
            "the straight route is already good: {before} vs {best}"
        );
        let polished = polished(&problem, &route, &w).expect("moved");
        assert_eq!((polished[0], *polished.last().unwrap()), (a, b));
        let after = weighted_sum(&costs, &polished, w);
        assert!(
            after >= best * (1.0 - 1e-12),
            "{after} below the optimum {best}"
        );
        assert!(
            after <= best * (1.0 + 1e-3),
            "{after} vs the optimum {best}"
        );
    }

    #[test]
    fn polishing_never_raises_the_weighted_sum_and_keeps_clear_of_obstacles() {
        let bytes = std::fs::read(concat!(env!("CARGO_MANIFEST_DIR"), "/maps/map4.bmp")).unwrap();
        let map = ObstacleMap::from_image_bytes(&bytes, &Default::default()).unwrap();
        let costs = Arc::new(
            CostMap::inflate(
                map.occupancy().unwrap(),
                &crate::dev::experiments::costmap::INFLATION,
            )
            .unwrap(),
        );
        let map = ObstacleMap::from_cost_map(&costs).unwrap();
        let problem = Planner::new(&map)
            .objectives(objectives(&costs, "length,cost"))
            .problem()
            .unwrap();
        let pixels =
            crate::geometry::dev::raster_reference::PixelReference::new(&costs.obstacle_grid());
        let route = crate::roadmap::VisibilityGraph::new(&map)
            .shortest_path(Point::new(0.0, 0.0), Point::new(100.0, 100.0))
            .unwrap();
        for w in [[1.0, 1e-4], [1.0, 0.01], [1e-3, 1.0]] {
            let polished = polished(&problem, &route, &w).expect("moved");
            assert!(!pixels.polyline_meets_interior(&polished), "{w:?}");
            assert!(!map.polyline_collides(&polished), "{w:?}");
            let (before, after) = (
                weighted_sum(&costs, &route, w),
                weighted_sum(&costs, &polished, w),
            );
            assert!(after < before, "{w:?}: {after} vs {before}");
        }
    }

    #[test]
    fn only_two_objectives_that_sum_over_segments_are_polished() {
        let (map, costs) = two_regions(20, 200);
        let problem = |names: &str| {
            Planner::new(&map)
                .objectives(objectives(&costs, names))
                .problem()
                .unwrap()
        };
        assert!(applies(&problem("length,cost")));
        assert!(applies(&problem("cost,length")));
        assert!(!applies(&problem("length,safety")));
        assert!(!applies(&problem("length,cost,smoothness")));
        let turning = Planner::new(&map)
            .objectives(objectives(&costs, "length,cost"))
            .min_turn_radius(1.0)
            .problem()
            .unwrap();
        assert!(!applies(&turning));
    }
}
