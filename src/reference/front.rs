//! The largest clearance any route can have (by trisection on the shortest-path search)
//! and the reference Pareto front over evenly spaced clearance levels.

use imoabc_geometry::Point;

use super::{ReferenceError, ReferencePoint};
use crate::planner::polyline;
use crate::roadmap::tangent_graph::Context;
use crate::roadmap::VisibilityGraph;

/// Stop the search for the largest clearance when the bracket is narrower than this
/// fraction of its upper bound.
const BRACKET_TOL: f64 = 1e-4;

/// Checks start and goal and builds the shared search context on `graph`.
pub(crate) fn context<'g, 'm>(
    graph: &'g VisibilityGraph<'m>,
    start: [f64; 2],
    goal: [f64; 2],
) -> Result<Context<'g, 'm>, ReferenceError> {
    let map = graph.map();
    let (s, g) = map.check_endpoints(start, goal)?;
    if s == g {
        return Err(ReferenceError::StartEqualsGoal(s.x, s.y));
    }
    Ok(Context::new(graph, s, g))
}

impl Context<'_, '_> {
    /// The shortest route with clearance at least `c` (see [`super::shortest_path`]), as a point of the
    /// reference front.
    pub(crate) fn solve(&self, c: f64) -> Option<ReferencePoint> {
        self.point(self.route(c)?)
    }

    /// [`solve`](Self::solve)`(c)` when the search finds its route at most `bound` long
    /// (see [`Context::route_within`]), else `None`.
    fn solve_within(&self, c: f64, bound: f64) -> Option<ReferencePoint> {
        self.point(self.route_within(c, bound)?)
    }

    /// The front point of a route.
    fn point(&self, waypoints: Vec<Point>) -> Option<ReferencePoint> {
        let length = polyline::length(&waypoints);
        let clearance = self
            .map
            .polyline_clearance(&waypoints)
            .distance
            .min(self.diagonal);
        Some(ReferencePoint {
            clearance,
            length,
            waypoints: waypoints.iter().map(|p| [p.x, p.y]).collect(),
        })
    }

    /// The largest clearance with a route (see [`super::max_clearance`]); NaN without any.
    pub(crate) fn max_clearance(&self) -> f64 {
        self.max_clearance_solved().map_or(f64::NAN, |m| m.top)
    }

    /// The largest clearance with a route, with the routes found on the way at clearance
    /// 0 and at that largest clearance (each exactly what [`solve`](Self::solve) gives
    /// there); `None` without any route.
    fn max_clearance_solved(&self) -> Option<MaxClearance> {
        let zero = self.solve(0.0)?;
        let found = |top: f64, at_top: ReferencePoint| MaxClearance {
            top,
            zero: zero.clone(),
            at_top,
        };
        let endpoint_clearance = |p: Point| self.map.segment_clearance(p, p).distance;
        let hi0 = endpoint_clearance(self.start)
            .min(endpoint_clearance(self.goal))
            .min(self.diagonal);
        if hi0 <= 0.0 {
            return Some(found(0.0, zero.clone()));
        }
        if let Some(p) = self.solve(hi0) {
            return Some(found(hi0, p));
        }
        // Often the start or goal itself is the bottleneck: try just below its clearance,
        // where the circles round the nearest corners (a hair bigger than c) still leave
        // it outside.
        let just_below = hi0 * (1.0 - 1e-8) - 1e-8;
        if just_below > 0.0 {
            if let Some(p) = self.solve(just_below) {
                return Some(found(just_below, p));
            }
        }
        // Trisection: two probes per round, run in parallel; the probes are fixed by the
        // bracket alone, so the result does not depend on the number of threads. A probe
        // only asks whether a route exists (`reachable`, which answers as `solve` would),
        // and the shortest route is searched once, at the end.
        let (mut lo, mut hi) = (0.0f64, hi0);
        let tol = BRACKET_TOL * hi0;
        while hi - lo > tol {
            let a = lo + (hi - lo) / 3.0;
            let b = lo + 2.0 * (hi - lo) / 3.0;
            let (fa, fb) = rayon::join(|| self.reachable(a), || self.reachable(b));
            if fb {
                lo = b;
            } else if fa {
                lo = a;
                hi = b;
            } else {
                hi = a;
            }
        }
        let at_lo = if lo == 0.0 {
            zero.clone()
        } else {
            self.solve(lo)?
        };
        Some(found(lo, at_lo))
    }

    /// The reference front over `levels` clearance levels (see [`super::reference_front`]).
    ///
    /// The routes at clearance 0 and at the largest clearance come from the search for the
    /// latter. The levels between are searched from the top down in two interleaved
    /// chains (run in parallel), each level bounded by the length of the route found two
    /// levels up: a route with clearance `c' > c` has clearance `c` too, so the shortest
    /// at `c` is almost always no longer, and the bounded search
    /// ([`Context::route_within`]) returns the same route while pushing far fewer
    /// candidates. When it gives up (a bound too tight), the level is searched unbounded.
    /// Each level's result is that of [`solve`](Self::solve), whatever the order or the
    /// number of threads.
    pub(crate) fn front(&self, levels: usize) -> Result<Vec<ReferencePoint>, ReferenceError> {
        let Some(MaxClearance { top, zero, at_top }) = self.max_clearance_solved() else {
            return Err(ReferenceError::NoRoute);
        };
        let cs = clearance_levels(top, levels);
        let solved = |k: usize| {
            if k == 0 && cs[0] == 0.0 {
                Some(zero.clone())
            } else if cs[k] == top {
                Some(at_top.clone())
            } else {
                None
            }
        };
        let slack = |length: f64| length * (1.0 + BOUND_SLACK) + BOUND_SLACK;
        // The chain of the levels `k ≡ parity (mod 2)`, from the top down.
        let chain = |parity: usize| -> Vec<(usize, Option<ReferencePoint>)> {
            let mut bound = at_top.length;
            let mut out = Vec::new();
            for k in (0..levels).rev().filter(|k| k % 2 == parity) {
                let p = solved(k).or_else(|| {
                    self.solve_within(cs[k], slack(bound))
                        .or_else(|| self.solve(cs[k]))
                });
                if let Some(q) = &p {
                    bound = q.length;
                }
                out.push((k, p));
            }
            out
        };
        let (even, odd) = rayon::join(|| chain(0), || chain(1));
        let mut found: Vec<Option<ReferencePoint>> = vec![None; levels];
        for (k, p) in even.into_iter().chain(odd) {
            found[k] = p;
        }
        Ok(non_dominated(found.into_iter().flatten().collect()))
    }
}

/// The clearance levels of a front of `levels` levels up to `top`: `k·top/(levels − 1)`,
/// the last exactly `top`; just 0 for one level.
pub(crate) fn clearance_levels(top: f64, levels: usize) -> Vec<f64> {
    (0..levels)
        .map(|k| {
            if k + 1 == levels && levels > 1 {
                top
            } else if levels > 1 {
                top * k as f64 / (levels - 1) as f64
            } else {
                0.0
            }
        })
        .collect()
}

/// The relative (and absolute) slack added to a route's length when it bounds a search:
/// far above the rounding by which the search's sum of a route's pieces and the route's
/// measured length may differ.
const BOUND_SLACK: f64 = 1e-9;

/// What the search for the largest clearance found.
struct MaxClearance {
    /// The largest clearance proved feasible.
    top: f64,
    /// The route at clearance 0.
    zero: ReferencePoint,
    /// The route at `top`.
    at_top: ReferencePoint,
}

/// The points no other point dominates (shorter or equal and at least as clear, one of
/// them strictly), one per (length, clearance) pair, by increasing length.
pub(crate) fn non_dominated(mut points: Vec<ReferencePoint>) -> Vec<ReferencePoint> {
    points.sort_by(|a, b| {
        a.length
            .total_cmp(&b.length)
            .then(b.clearance.total_cmp(&a.clearance))
    });
    let mut out: Vec<ReferencePoint> = Vec::with_capacity(points.len());
    for p in points {
        let clearer = match out.last() {
            None => true,
            Some(q) => p.clearance > q.clearance,
        };
        if clearer {
            out.push(p);
        }
    }
    out
}
