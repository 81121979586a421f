//! The largest clearance any route can have (by trisection on the shortest-path search)
//! and the reference Pareto front over evenly spaced clearance levels.

use imoabc_geometry::Point;
use rayon::prelude::*;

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
        let waypoints = self.route(c)?;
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

    fn feasible(&self, c: f64) -> bool {
        self.solve(c).is_some()
    }

    /// The largest clearance with a route (see [`super::max_clearance`]); NaN without any.
    pub(crate) fn max_clearance(&self) -> f64 {
        if !self.feasible(0.0) {
            return f64::NAN;
        }
        let endpoint_clearance = |p: Point| self.map.segment_clearance(p, p).distance;
        let hi0 = endpoint_clearance(self.start)
            .min(endpoint_clearance(self.goal))
            .min(self.diagonal);
        if hi0 <= 0.0 {
            return 0.0;
        }
        if self.feasible(hi0) {
            return hi0;
        }
        // Often the start or goal itself is the bottleneck: try just below its clearance,
        // where the circles round the nearest corners (a hair bigger than c) still leave
        // it outside.
        let just_below = hi0 * (1.0 - 1e-8) - 1e-8;
        if just_below > 0.0 && self.feasible(just_below) {
            return just_below;
        }
        // Trisection: two probes per round, run in parallel; the probes are fixed by the
        // bracket alone, so the result does not depend on the number of threads.
        let (mut lo, mut hi) = (0.0f64, hi0);
        let tol = BRACKET_TOL * hi0;
        while hi - lo > tol {
            let a = lo + (hi - lo) / 3.0;
            let b = lo + 2.0 * (hi - lo) / 3.0;
            let (fa, fb) = rayon::join(|| self.feasible(a), || self.feasible(b));
            if fb {
                lo = b;
            } else if fa {
                lo = a;
                hi = b;
            } else {
                hi = a;
            }
        }
        lo
    }

    /// The reference front over `levels` clearance levels (see [`super::reference_front`]).
    pub(crate) fn front(&self, levels: usize) -> Result<Vec<ReferencePoint>, ReferenceError> {
        let top = self.max_clearance();
        if top.is_nan() {
            return Err(ReferenceError::NoRoute);
        }
        let cs: Vec<f64> = (0..levels)
            .map(|k| {
                if k + 1 == levels && levels > 1 {
                    top
                } else if levels > 1 {
                    top * k as f64 / (levels - 1) as f64
                } else {
                    0.0
                }
            })
            .collect();
        let found: Vec<ReferencePoint> = cs
            .par_iter()
            .map(|&c| self.solve(c))
            .collect::<Vec<_>>()
            .into_iter()
            .flatten()
            .collect();
        Ok(non_dominated(found))
    }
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
