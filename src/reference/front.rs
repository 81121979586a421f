//! The largest clearance any route can have (by trisection on the shortest-path search)
//! and the reference Pareto front over evenly spaced clearance levels.

use imoabc_geometry::Point;

use super::{ReferenceError, ReferencePoint};
use crate::planner::polyline;
use crate::roadmap::hint::{Hint, Reached};
use crate::roadmap::tangent_graph::Context;
use crate::roadmap::VisibilityGraph;
use rayon::prelude::*;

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
        self.point(self.route(c)?, false)
    }

    /// The front point of a route, given from start to goal or (`reversed`) from goal to
    /// start.
    fn point(&self, mut waypoints: Vec<Point>, reversed: bool) -> Option<ReferencePoint> {
        if reversed {
            waypoints.reverse();
        }
        let length = polyline::length(&waypoints);
        // The capped distance alone, searched from the route's least-bounded point on
        // (routes here have thousands of points, their arcs' pieces).
        let clearance = polyline::clearance(self.map, &waypoints, self.diagonal);
        Some(ReferencePoint {
            clearance,
            length,
            waypoints: waypoints.iter().map(|p| [p.x, p.y]).collect(),
        })
    }

    /// The largest clearance with a route (see [`super::max_clearance`]); NaN without any.
    pub(crate) fn max_clearance(&self) -> f64 {
        self.max_clearance_solved(&self.reversed())
            .map_or(f64::NAN, |m| m.top)
    }

    /// This context with start and goal exchanged.
    fn reversed(&self) -> Context<'_, '_> {
        Context::new(self.graph, self.goal, self.start)
    }

    /// The largest clearance with a route, with the front's first level: a shortest route
    /// at clearance 0, searched from the goal on `back` (this context reversed); `None`
    /// without any route.
    fn max_clearance_solved(&self, back: &Context<'_, '_>) -> Option<MaxClearance> {
        let zero = Level::anchor(self, back, 0.0)?;
        let found = |top: f64| {
            Some(MaxClearance {
                top,
                zero: zero.clone(),
            })
        };
        let endpoint_clearance = |p: Point| self.map.segment_clearance(p, p).distance;
        let hi0 = endpoint_clearance(self.start)
            .min(endpoint_clearance(self.goal))
            .min(self.diagonal);
        if hi0 <= 0.0 {
            return found(0.0);
        }
        if self.reachable(hi0) {
            return found(hi0);
        }
        // Often the start or goal itself is the bottleneck: try just below its clearance,
        // where the circles round the nearest corners (a hair bigger than c) still leave
        // it outside.
        let just_below = hi0 * (1.0 - 1e-8) - 1e-8;
        if just_below > 0.0 && self.reachable(just_below) {
            return found(just_below);
        }
        // Trisection: two probes per round, run in parallel; the probes are fixed by the
        // bracket alone, so the result does not depend on the number of threads. A probe
        // only asks whether a route exists (`reachable`, which answers as `solve` would).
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
        found(lo)
    }

    /// The reference front over `levels` clearance levels (see [`super::reference_front`]).
    ///
    /// The levels come in blocks of [`ANCHOR_EVERY`], searched in parallel. A block's
    /// first level (its anchor) is searched plainly from the goal; the block's other
    /// levels are searched from the start with the anchor's distances in their heuristic
    /// (`roadmap::hint`), which keeps each search to the corridor round the anchor's route
    /// instead of every node whose straight detour is within the route's excess length.
    /// Each level's route is a shortest one, as [`solve`](Self::solve)'s (where several
    /// tie, possibly another of them), whatever the number of threads. Level 0 is the
    /// first anchor, from the search for the largest clearance.
    pub(crate) fn front(&self, levels: usize) -> Result<Vec<ReferencePoint>, ReferenceError> {
        let back = self.reversed();
        let Some(MaxClearance { top, zero }) = self.max_clearance_solved(&back) else {
            return Err(ReferenceError::NoRoute);
        };
        let cs = clearance_levels(top, levels);
        let block = |first: usize| -> Vec<Option<ReferencePoint>> {
            let anchor = if first == 0 {
                Some(zero.clone())
            } else {
                Level::anchor(self, &back, cs[first])
            };
            let mut out = vec![anchor.as_ref().map(|a| a.point.clone())];
            for &c in &cs[first + 1..levels.min(first + ANCHOR_EVERY)] {
                let point = match &anchor {
                    Some(a) if c > a.reached.c => {
                        let hint = Hint::after(self.graph, &a.reached, c);
                        self.route_hinted(c, &hint)
                            .and_then(|route| self.point(route, false))
                    }
                    _ => self.solve(c),
                };
                out.push(point);
            }
            out
        };
        let firsts: Vec<usize> = (0..levels).step_by(ANCHOR_EVERY).collect();
        let found: Vec<Option<ReferencePoint>> = firsts
            .into_par_iter()
            .map(block)
            .collect::<Vec<_>>()
            .into_iter()
            .flatten()
            .collect();
        Ok(non_dominated(found.into_iter().flatten().collect()))
    }
}

/// The levels per block of [`Context::front`]: one searched plainly, the others with its
/// distances as their heuristic.
const ANCHOR_EVERY: usize = 8;

/// A level searched plainly from the goal: its front point and what its search reached
/// (for the hints of the levels above).
#[derive(Clone)]
struct Level {
    point: ReferencePoint,
    reached: Reached,
}

impl Level {
    /// The level at clearance `c`, searched on `back` (`ctx` reversed); `None` without a
    /// route.
    fn anchor(ctx: &Context<'_, '_>, back: &Context<'_, '_>, c: f64) -> Option<Level> {
        let (route, reached) = back.route_reaching(c)?;
        Some(Level {
            point: ctx.point(route, true)?,
            reached,
        })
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

/// What the search for the largest clearance found.
struct MaxClearance {
    /// The largest clearance proved feasible.
    top: f64,
    /// The front's level 0, searched from the goal.
    zero: Level,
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
