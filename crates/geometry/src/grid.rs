//! The raw occupancy grid: which pixels are obstacles, and where they are in the world.

use crate::error::MapError;
use crate::Point;

/// A boolean occupancy grid with its placement in the world.
///
/// Cells are stored row-major with row 0 the **top** image row. Cell `(col, row)` covers
/// `[col, col+1] × [H−1−row, H−row]` in pixel units, i.e.
/// `origin + resolution · that` in world units (origin bottom-left, y up).
#[derive(Clone, Debug, PartialEq)]
pub struct OccupancyGrid {
    width: usize,
    height: usize,
    cells: Vec<bool>,
    resolution: f64,
    origin: [f64; 2],
}

impl OccupancyGrid {
    /// Builds a grid from a row-major mask (row 0 = top), checking sizes, resolution and origin.
    pub fn new(
        width: usize,
        height: usize,
        cells: Vec<bool>,
        resolution: f64,
        origin: [f64; 2],
    ) -> Result<Self, MapError> {
        if width == 0 || height == 0 {
            return Err(MapError::BadSize {
                width: width as f64,
                height: height as f64,
                reason: "a map needs at least one cell",
            });
        }
        check_cells(width as u64, height as u64, || {
            format!("map ({width} x {height})")
        })?;
        if cells.len() != width * height {
            return Err(MapError::MaskSize {
                width,
                height,
                got: cells.len(),
            });
        }
        check_resolution(resolution)?;
        check_origin(origin)?;
        let far =
            |o: f64, n: usize| (o + n as f64 * resolution).abs() > crate::polygon::MAX_COORDINATE;
        if far(origin[0], width) || far(origin[1], height) {
            return Err(MapError::BadSize {
                width: width as f64,
                height: height as f64,
                reason: "the map box must lie within ±1e15 world units",
            });
        }
        Ok(Self {
            width,
            height,
            cells,
            resolution,
            origin,
        })
    }

    /// A grid from parts that [`OccupancyGrid::new`] accepted before (those of a cost map,
    /// checked the same way), without checking them again: the cell limit may have been
    /// lowered since, and the grid is no larger than what is already in memory.
    pub(crate) fn from_checked_parts(
        width: usize,
        height: usize,
        cells: Vec<bool>,
        resolution: f64,
        origin: [f64; 2],
    ) -> Self {
        debug_assert_eq!(cells.len(), width * height);
        Self {
            width,
            height,
            cells,
            resolution,
            origin,
        }
    }

    /// Width in cells.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Height in cells.
    pub fn height(&self) -> usize {
        self.height
    }

    /// World units per cell.
    pub fn resolution(&self) -> f64 {
        self.resolution
    }

    /// World position of the bottom-left corner of the grid.
    pub fn origin(&self) -> [f64; 2] {
        self.origin
    }

    /// The cells, row-major, row 0 = top.
    pub fn cells(&self) -> &[bool] {
        &self.cells
    }

    /// Whether image cell `(col, row)` (row 0 = top) is an obstacle; `false` outside the grid.
    pub fn is_obstacle(&self, col: usize, row: usize) -> bool {
        col < self.width && row < self.height && self.cells[row * self.width + col]
    }

    /// Whether the cell at `(cx, cy)` counted **bottom-up** (cy = 0 is the bottom row) is an
    /// obstacle; `false` outside the grid (these are the pixels; the box's edge as a wall for
    /// collision is the map's business, not the grid's).
    #[inline]
    pub fn occ(&self, cx: i64, cy: i64) -> bool {
        if cx < 0 || cy < 0 || cx >= self.width as i64 || cy >= self.height as i64 {
            return false;
        }
        let row = self.height - 1 - cy as usize;
        self.cells[row * self.width + cx as usize]
    }

    /// Number of obstacle cells.
    pub fn obstacle_count(&self) -> usize {
        self.cells.iter().filter(|&&c| c).count()
    }

    /// World x of grid line `x` (in cells from the left).
    #[inline]
    pub fn world_x(&self, x: i64) -> f64 {
        self.origin[0] + x as f64 * self.resolution
    }

    /// World y of grid line `y` (in cells from the bottom).
    #[inline]
    pub fn world_y(&self, y: i64) -> f64 {
        self.origin[1] + y as f64 * self.resolution
    }

    /// World point of grid vertex `(x, y)` (cells from the bottom-left).
    #[inline]
    pub fn world(&self, x: i64, y: i64) -> Point {
        Point::new(self.world_x(x), self.world_y(y))
    }

    /// World rectangle `(min, max)` covered by bottom-up cell `(cx, cy)`.
    pub fn cell_box(&self, cx: i64, cy: i64) -> (Point, Point) {
        (self.world(cx, cy), self.world(cx + 1, cy + 1))
    }

    /// Whether bottom-up grid vertex `(x, y)` is a *pinch*: exactly two diagonally opposite
    /// cells around it are obstacles. Pinch points count as obstacle interior (see the crate docs).
    #[inline]
    pub fn is_pinch(&self, x: i64, y: i64) -> bool {
        let ne = self.occ(x, y);
        let nw = self.occ(x - 1, y);
        let sw = self.occ(x - 1, y - 1);
        let se = self.occ(x, y - 1);
        (ne && sw && !nw && !se) || (nw && se && !ne && !sw)
    }
}

/// Checks that a resolution is finite, positive and not absurdly large.
pub(crate) fn check_resolution(resolution: f64) -> Result<(), MapError> {
    if (1e-9..=1e6).contains(&resolution) {
        Ok(())
    } else {
        Err(MapError::BadResolution { value: resolution })
    }
}

/// Checks that `width × height` cells are within the cell limit
/// ([`MAX_CELLS`](crate::MAX_CELLS) unless [raised](crate::limits)); `subject` names the
/// map in the error (made only on failure).
pub(crate) fn check_cells(
    width: u64,
    height: u64,
    subject: impl FnOnce() -> String,
) -> Result<(), MapError> {
    let cells = width.saturating_mul(height);
    let limit = crate::limits::current().max_cells as u64;
    if cells > limit {
        return Err(MapError::TooLarge {
            subject: subject(),
            got: cells,
            unit: "cells",
            limit,
        });
    }
    Ok(())
}

/// Checks that an origin is finite and within [`MAX_COORDINATE`](crate::MAX_COORDINATE).
pub(crate) fn check_origin(origin: [f64; 2]) -> Result<(), MapError> {
    let ok = |v: f64| v.is_finite() && v.abs() <= crate::polygon::MAX_COORDINATE;
    if ok(origin[0]) && ok(origin[1]) {
        Ok(())
    } else {
        Err(MapError::BadOrigin {
            x: origin[0],
            y: origin[1],
        })
    }
}
