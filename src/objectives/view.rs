//! What an objective sees of a route: its waypoints, the path the robot drives (the
//! filleted path with a minimum turn radius) and the map, with the costly measures
//! computed once and shared by every objective of the route.

use crate::planner::polyline;
use crate::planner::segment_cache::SegmentCache;
use crate::planner::smooth::FilletedPath;
use imoabc_geometry::{ObstacleMap, Point};
use std::cell::OnceCell;

/// A route as the objectives see it.
pub struct RouteView<'a> {
    map: &'a ObstacleMap,
    points: &'a [Point],
    fillet: Option<&'a FilletedPath>,
    driven: OnceCell<Vec<Point>>,
    safety_cap: f64,
    clearance: OnceCell<f64>,
    cache: Option<&'a SegmentCache>,
}

impl<'a> RouteView<'a> {
    /// The route through `points` (start, waypoints, goal) on `map`, its clearance capped
    /// at `safety_cap` (the planner's safe distance, else the map box's diagonal).
    pub fn new(map: &'a ObstacleMap, points: &'a [Point], safety_cap: f64) -> Self {
        Self {
            map,
            points,
            fillet: None,
            driven: OnceCell::new(),
            safety_cap,
            clearance: OnceCell::new(),
            cache: None,
        }
    }

    /// The same route, its clearance computed with what `cache` knows of its segments
    /// (the same value: see `crate::planner::segment_cache`).
    pub(crate) fn with_cache(mut self, cache: &'a SegmentCache) -> Self {
        self.cache = Some(cache);
        self
    }

    /// The same route driven along `fillet` (its curvature-bounded path).
    pub fn with_fillet(mut self, fillet: &'a FilletedPath) -> Self {
        self.fillet = Some(fillet);
        self
    }

    /// The same route whose clearance (capped) is already known to be `clearance`.
    pub(crate) fn with_clearance(self, clearance: f64) -> Self {
        let _ = self.clearance.set(clearance);
        self
    }

    /// The map.
    pub fn map(&self) -> &'a ObstacleMap {
        self.map
    }

    /// The waypoints: start, the intermediate waypoints, goal.
    pub fn points(&self) -> &'a [Point] {
        self.points
    }

    /// The filleted path, when the plan has a minimum turn radius.
    pub fn fillet(&self) -> Option<&'a FilletedPath> {
        self.fillet
    }

    /// The path the robot drives as a polyline: the filleted path's samples, or the
    /// waypoints.
    pub fn driven(&self) -> &[Point] {
        match self.fillet {
            None => self.points,
            Some(f) => self.driven.get_or_init(|| f.points()),
        }
    }

    /// The length of the driven path (eq. 8; arcs exactly with fillets).
    pub fn length(&self) -> f64 {
        match self.fillet {
            Some(f) => f.length,
            None => polyline::length(self.points),
        }
    }

    /// The cap of [`clearance`](Self::clearance).
    pub fn safety_cap(&self) -> f64 {
        self.safety_cap
    }

    /// The clearance of the driven path (eq. 6–7: the least distance from any of its
    /// segments to the obstacles), capped at [`safety_cap`](Self::safety_cap); computed
    /// once per view.
    pub fn clearance(&self) -> f64 {
        *self.clearance.get_or_init(|| {
            polyline::clearance_cached(self.map, self.driven(), self.safety_cap, self.cache)
        })
    }

    /// The clearance when something has computed it already.
    pub fn known_clearance(&self) -> Option<f64> {
        self.clearance.get().copied()
    }
}
