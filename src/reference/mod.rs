//! The exact reference Pareto front of a planning problem: for each clearance `c`, the
//! shortest route whose clearance is at least `c`.
//!
//! This is the physical limit a planner is measured against. At `c = 0` the shortest route
//! is the shortest path in the visibility graph of the obstacle polygons' convex vertices
//! (T. Lozano-Pérez and M. A. Wesley, "An algorithm for planning collision-free paths among
//! polyhedral obstacles", *Communications of the ACM* 22(10), 560–570, 1979); touching an
//! edge or a corner is allowed, squeezing through a pinch point is not. For `c > 0` the
//! obstacles are grown by a disc of radius `c`, and the shortest route is made of common
//! tangents of the circles of radius `c` round the convex corners and arcs of those circles
//! (L. P. Chew, "Planning the shortest path for a disc in O(n² log n) time", *Proc. ACM
//! Symposium on Computational Geometry*, 1985). The search is A* over this tangent graph
//! with lazily checked edges (`src/roadmap/tangent_graph.rs`). Its candidate edges come
//! from the map's [`VisibilityGraph`] (corner `i`'s circle only has tangents to the corners
//! `i` sees), built once per [`reference_front`] call and shared by all levels and the
//! search for the largest clearance; the `*_with` functions take a graph, to share it
//! across queries.
//!
//! ## What a reference route is
//! * A polyline (`waypoints`) from start to goal whose every segment the geometry crate
//!   finds collision-free (`c = 0`) or with clearance at least `c`, inside the map box.
//! * Arcs are replaced by circumscribed polylines of pieces spanning at most 0.05 rad
//!   round circles of radius `c·(1 + 10⁻⁹) + 10⁻⁹`, so each polyline stays outside the
//!   circle; it is at most 0.03 % longer than the exact route with arcs. `length` is the
//!   length of `waypoints`.
//! * `clearance` is the route's measured clearance (the geometry crate's polyline
//!   clearance), at least the level `c` it was searched for, capped at the diagonal of the
//!   map box. The cap only matters on a map without obstacles, whose clearance is infinite:
//!   there the front is the single point (straight-line length, diagonal).
//!
//! ## The front
//! [`reference_front`] searches levels `c_k = k·c_max/(levels − 1)`, `k = 0..levels`
//! (just `c = 0` for one level), where `c_max` = [`max_clearance`], in parallel, and keeps
//! the non-dominated (length, clearance) pairs, by increasing length. The levels come in
//! blocks of eight: a block's first level is searched plainly, the others with that
//! search's distances as a lower bound in their heuristic (`src/roadmap/hint.rs`), which
//! keeps them to the corridor round its route; each level's route is still a shortest
//! one (where several tie, it may be another of them than [`shortest_path`]'s). The
//! result is deterministic and independent of the number of threads.
//!
//! ```
//! use imoabc::geometry::ObstacleMap;
//! use imoabc::reference::reference_front;
//! // 20 x 20 map, one 4 x 4 block in the middle.
//! let mask: Vec<bool> = (0..400).map(|i| (8..12).contains(&(i % 20)) && (8..12).contains(&(i / 20))).collect();
//! let map = ObstacleMap::from_mask(20, 20, &mask, 1.0, [0.0, 0.0]).unwrap();
//! let front = reference_front(&map, [0.0, 0.0], [20.0, 20.0], 5).unwrap();
//! let shortest = &front.points[0];
//! assert!((shortest.length - 2.0 * (8f64.powi(2) + 12f64.powi(2)).sqrt()).abs() < 1e-9);
//! assert!(front.points.windows(2).all(|w| w[0].length < w[1].length && w[0].clearance < w[1].clearance));
//! ```

use imoabc_geometry::{EndpointError, ObstacleMap};

pub use grid_front::{
    grid_front, grid_front_with, grid_hypervolume_ratio, grid_reference_point, GridFrontPoint,
};
use serde::{Deserialize, Serialize};

use crate::roadmap::VisibilityGraph;

mod front;
mod grid_front;
mod report;
#[cfg(test)]
mod tests;
mod yardstick;

pub use report::{gap_summary, hypervolume_ratio, length_gap, path_hypervolume, GapSummary};
pub use yardstick::Yardstick;

/// One point of the reference front: the shortest route found with at least some
/// clearance, with its measured clearance and length.
///
/// JSON: `{"clearance": c, "length": l, "waypoints": [[x, y], ...]}`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ReferencePoint {
    /// The route's clearance (minimum distance of the whole polyline to the obstacles),
    /// capped at the map box's diagonal.
    pub clearance: f64,
    /// The route's length (the length of `waypoints`).
    pub length: f64,
    /// The route from start to goal, world coordinates.
    pub waypoints: Vec<[f64; 2]>,
}

/// The reference Pareto front of one start–goal pair on a map.
///
/// JSON: `{"start": [x, y], "goal": [x, y], "points": [ReferencePoint, ...]}`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ReferenceFront {
    /// The start point.
    pub start: [f64; 2],
    /// The goal point.
    pub goal: [f64; 2],
    /// The non-dominated points, by increasing length (and so increasing clearance).
    pub points: Vec<ReferencePoint>,
}

/// Why a reference front could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ReferenceError {
    /// The start or goal cannot be used: outside the map, on a wall of its edge, inside an
    /// obstacle, or not connected to the other.
    #[error(transparent)]
    Endpoint(#[from] EndpointError),
    /// Start and goal coincide.
    #[error("start and goal are the same point ({0}, {1})")]
    StartEqualsGoal(f64, f64),
    /// Zero clearance levels were asked for.
    #[error("the number of clearance levels must be at least 1")]
    NoLevels,
    /// No collision-free route joins start and goal, even touching the obstacles.
    #[error("no collision-free route joins start and goal")]
    NoRoute,
}

/// The shortest route from `start` to `goal` whose clearance is at least `clearance`
/// (`0`: collision-free, touching allowed), inside the map box.
///
/// Returns `None` when there is no such route, and also for an invalid start or goal (see
/// [`ReferenceError`]) or a negative or NaN clearance. The route is feasible by the
/// geometry crate's own tests and at most 0.03 % longer than the exact shortest route (see
/// the module notes). Builds a fresh [`VisibilityGraph`]; for many queries on one map, use
/// [`shortest_path_with`].
pub fn shortest_path(
    map: &ObstacleMap,
    start: [f64; 2],
    goal: [f64; 2],
    clearance: f64,
) -> Option<ReferencePoint> {
    shortest_path_with(&VisibilityGraph::new(map), start, goal, clearance)
}

/// [`shortest_path`] on the map of `graph`, reusing (and filling) its cached visibility.
pub fn shortest_path_with(
    graph: &VisibilityGraph<'_>,
    start: [f64; 2],
    goal: [f64; 2],
    clearance: f64,
) -> Option<ReferencePoint> {
    if clearance.is_nan() || clearance < 0.0 {
        return None;
    }
    front::context(graph, start, goal).ok()?.solve(clearance)
}

/// The largest clearance `c` for which [`shortest_path`] finds a route, capped at the map
/// box's diagonal.
///
/// It is at most the clearance of the start and of the goal themselves, `b`. Found by
/// trisection (two searches per round, run in parallel) to within `10⁻⁴·b`; the value
/// returned is the largest level proved feasible, so a route with this clearance exists
/// and the true maximum is at most `10⁻⁴·b` higher. Returns NaN when there is
/// no route at all or start or goal is invalid; [`reference_front`] reports these as typed
/// errors.
pub fn max_clearance(map: &ObstacleMap, start: [f64; 2], goal: [f64; 2]) -> f64 {
    max_clearance_with(&VisibilityGraph::new(map), start, goal)
}

/// [`max_clearance`] on the map of `graph`, reusing (and filling) its cached visibility.
pub fn max_clearance_with(graph: &VisibilityGraph<'_>, start: [f64; 2], goal: [f64; 2]) -> f64 {
    match front::context(graph, start, goal) {
        Ok(ctx) => ctx.max_clearance(),
        Err(_) => f64::NAN,
    }
}

/// The reference Pareto front: shortest routes at `levels` clearance levels evenly spaced
/// from 0 to [`max_clearance`], reduced to the non-dominated (length, clearance) pairs.
///
/// Builds one [`VisibilityGraph`] of the map, shared by all levels and the search for the
/// largest clearance; for several start–goal pairs on one map, use [`reference_front_with`].
///
/// # Errors
/// [`ReferenceError::Endpoint`] for a bad start or goal (outside the map, on a wall,
/// inside an obstacle, or in another free region than the other), [`ReferenceError::StartEqualsGoal`], [`ReferenceError::NoLevels`] for
/// `levels == 0`, and [`ReferenceError::NoRoute`] when start and goal are not connected
/// (rather than an empty front).
pub fn reference_front(
    map: &ObstacleMap,
    start: [f64; 2],
    goal: [f64; 2],
    levels: usize,
) -> Result<ReferenceFront, ReferenceError> {
    reference_front_with(&VisibilityGraph::new(map), start, goal, levels)
}

/// [`reference_front`] on the map of `graph`, reusing (and filling) its cached visibility:
/// the same result as a fresh graph gives, whatever the graph has cached already.
///
/// # Errors
/// As [`reference_front`].
pub fn reference_front_with(
    graph: &VisibilityGraph<'_>,
    start: [f64; 2],
    goal: [f64; 2],
    levels: usize,
) -> Result<ReferenceFront, ReferenceError> {
    let ctx = front::context(graph, start, goal)?;
    if levels == 0 {
        return Err(ReferenceError::NoLevels);
    }
    let points = ctx.front(levels)?;
    Ok(ReferenceFront {
        start,
        goal,
        points,
    })
}
