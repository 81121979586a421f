//! Where a route may start and end: the checks of a start or goal (in the box, not on a
//! wall, not in an obstacle, connected to the other end) and the default endpoints, shared
//! by the planner, the exact reference front and the Python bindings. Connection is by the
//! raster map's free regions (`regions.rs`).

use std::fmt::Write as _;

use super::ObstacleMap;
use crate::regions::{cell_centre, FreeRegions};
use crate::Point;

/// A default endpoint's cell needs at least this fraction of the largest clearance in its
/// free region ([`ObstacleMap::default_endpoints`]).
const DEFAULT_ENDPOINT_CLEARANCE: f64 = 0.25;

/// Why a start or goal cannot be used. The messages name the point, where it is and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EndpointError {
    /// The point is not finite or lies outside the map box.
    #[error("the {which} ({x}, {y}) is outside the map [{min_x}, {max_x}] x [{min_y}, {max_y}]")]
    OutsideMap {
        /// "start" or "goal".
        which: &'static str,
        /// Its x.
        x: f64,
        /// Its y.
        y: f64,
        /// The map box.
        min_x: f64,
        /// The map box.
        max_x: f64,
        /// The map box.
        min_y: f64,
        /// The map box.
        max_y: f64,
    },
    /// The point lies on the box's edge beside an obstacle, where the edge is a wall.
    #[error(
        "the {which} ({x}, {y}) lies on the map's edge beside an obstacle; the edge is a wall \
         there (outside the map counts as obstacle), so no route can start or end on it"
    )]
    OnWall {
        /// "start" or "goal".
        which: &'static str,
        /// Its x.
        x: f64,
        /// Its y.
        y: f64,
    },
    /// The point lies inside an obstacle (or at a pinch point).
    #[error("the {which} ({x}, {y}) is inside an obstacle")]
    InsideObstacle {
        /// "start" or "goal".
        which: &'static str,
        /// Its x.
        x: f64,
        /// Its y.
        y: f64,
    },
    /// Start and goal lie in free regions that no route joins.
    #[error(
        "the start ({}, {}) and the goal ({}, {}) are not connected: the start's free region \
         has {start_cells} cells and the goal's {goal_cells}, and no route joins them without \
         crossing an obstacle or running along the map's edge beside one",
        start[0], start[1], goal[0], goal[1]
    )]
    NotConnected {
        /// The start.
        start: [f64; 2],
        /// The goal.
        goal: [f64; 2],
        /// Free cells in the start's region.
        start_cells: usize,
        /// Free cells in the goal's region.
        goal_cells: usize,
    },
}

impl ObstacleMap {
    /// The free regions of a raster map (`None` for polygon maps), made on the first call.
    pub fn free_regions(&self) -> Option<&FreeRegions> {
        self.free_regions
            .get_or_init(|| self.grid.as_ref().map(FreeRegions::new))
            .as_ref()
    }

    /// Checks one endpoint (`which` is "start" or "goal"): a finite point of the closed map
    /// box, not on a wall of its edge, not inside an obstacle.
    pub fn check_endpoint(&self, which: &'static str, p: [f64; 2]) -> Result<Point, EndpointError> {
        let [x, y] = p;
        let point = Point::new(x, y);
        if !(x.is_finite() && y.is_finite() && self.point_in_box(point)) {
            let b = self.bounds();
            return Err(EndpointError::OutsideMap {
                which,
                x,
                y,
                min_x: b.min.x,
                max_x: b.max.x,
                min_y: b.min.y,
                max_y: b.max.y,
            });
        }
        if self.point_on_wall(point) {
            return Err(EndpointError::OnWall { which, x, y });
        }
        if self.point_in_obstacle(point) {
            return Err(EndpointError::InsideObstacle { which, x, y });
        }
        Ok(point)
    }

    /// Checks a start and a goal: each by [`check_endpoint`](Self::check_endpoint), and on
    /// raster maps that they lie in one free region (on polygon maps, where a route exists
    /// is left to the search).
    pub fn check_endpoints(
        &self,
        start: [f64; 2],
        goal: [f64; 2],
    ) -> Result<(Point, Point), EndpointError> {
        let s = self.check_endpoint("start", start)?;
        let g = self.check_endpoint("goal", goal)?;
        if let (Some(regions), Some(grid)) = (self.free_regions(), self.grid.as_ref()) {
            let (ls, lg) = (regions.label_of(grid, s), regions.label_of(grid, g));
            if ls != lg {
                return Err(EndpointError::NotConnected {
                    start,
                    goal,
                    start_cells: ls.map_or(0, |l| regions.size(l)),
                    goal_cells: lg.map_or(0, |l| regions.size(l)),
                });
            }
        }
        Ok((s, g))
    }

    /// The default start and goal. On a raster map: in its largest free region, among the
    /// cells whose clearance (by the distance transform) is at least a quarter of the
    /// region's largest, the cells nearest the box's bottom-left and top-right corners (the
    /// corner itself when that cell is the corner cell, else the cell's centre). So the two
    /// always reach each other, and never lie in an unknown or walled-off border nor in a
    /// sliver of free cells along it. On a polygon map (or one with no free cell): the two
    /// corners of the box.
    pub fn default_endpoints(&self) -> ([f64; 2], [f64; 2]) {
        let b = self.bounds();
        let corners = ([b.min.x, b.min.y], [b.max.x, b.max.y]);
        let (Some(regions), Some(grid)) = (self.free_regions(), self.grid.as_ref()) else {
            return corners;
        };
        let Some(label) = regions.largest() else {
            return corners;
        };
        let w = grid.width();
        let clearance: Vec<f64> = regions
            .labels
            .iter()
            .enumerate()
            .map(|(k, &l)| {
                if l == label {
                    let (x, y) = ((k % w) as i64, (k / w) as i64);
                    self.clearance_upper_bound(cell_centre(grid, x, y))
                } else {
                    0.0
                }
            })
            .collect();
        let widest = clearance.iter().copied().fold(0.0, f64::max);
        let eligible = |k: usize| clearance[k] >= DEFAULT_ENDPOINT_CLEARANCE * widest;
        let (w, h) = (w as i64, grid.height() as i64);
        let pick = |corner: [f64; 2], corner_cell: (i64, i64)| -> [f64; 2] {
            let target = Point::new(corner[0], corner[1]);
            match regions.nearest_cell(grid, label, target, eligible) {
                Some(c) if c == corner_cell => corner,
                Some((x, y)) => {
                    let p = cell_centre(grid, x, y);
                    [p.x, p.y]
                }
                None => corner,
            }
        };
        (pick(corners.0, (0, 0)), pick(corners.1, (w - 1, h - 1)))
    }

    /// A one-line description of the free regions for messages: how many, and the largest.
    pub fn describe_free_regions(&self) -> Option<String> {
        let regions = self.free_regions()?;
        let mut s = String::new();
        let _ = write!(s, "{} free regions", regions.count());
        if let Some(l) = regions.largest() {
            let _ = write!(s, ", the largest of {} cells", regions.size(l));
        }
        Some(s)
    }
}
