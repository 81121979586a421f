//! The free regions of a raster map: free cells joined over shared edges (a route between
//! free cells that only touch at a corner needs one of the other two cells free, else the
//! corner is a pinch, and then the cells are joined through it). The box's edge joins
//! nothing: it is a wall. A leaf module over the grid; `world/endpoints.rs` uses it for
//! the checks of start and goal.

use crate::grid::OccupancyGrid;
use crate::Point;

/// The free regions of a raster map: a label per cell (bottom-up rows, `u32::MAX` for
/// obstacle cells) and the size of each region.
#[derive(Clone, Debug)]
pub struct FreeRegions {
    width: usize,
    height: usize,
    pub(crate) labels: Vec<u32>,
    sizes: Vec<usize>,
}

impl FreeRegions {
    /// Labels the free cells of `grid` by flood fill over shared edges.
    pub fn new(grid: &OccupancyGrid) -> Self {
        let (w, h) = (grid.width(), grid.height());
        let mut labels = vec![u32::MAX; w * h];
        let mut sizes = Vec::new();
        let mut stack = Vec::new();
        for start in 0..w * h {
            let (sx, sy) = (start % w, start / w);
            if labels[start] != u32::MAX || grid.occ(sx as i64, sy as i64) {
                continue;
            }
            let label = sizes.len() as u32;
            let mut size = 0usize;
            labels[start] = label;
            stack.push(start);
            while let Some(k) = stack.pop() {
                size += 1;
                let (x, y) = (k % w, k / w);
                let mut visit = |nx: usize, ny: usize| {
                    let n = ny * w + nx;
                    if labels[n] == u32::MAX && !grid.occ(nx as i64, ny as i64) {
                        labels[n] = label;
                        stack.push(n);
                    }
                };
                if x > 0 {
                    visit(x - 1, y);
                }
                if x + 1 < w {
                    visit(x + 1, y);
                }
                if y > 0 {
                    visit(x, y - 1);
                }
                if y + 1 < h {
                    visit(x, y + 1);
                }
            }
            sizes.push(size);
        }
        Self {
            width: w,
            height: h,
            labels,
            sizes,
        }
    }

    /// The number of regions.
    pub fn count(&self) -> usize {
        self.sizes.len()
    }

    /// The free cells in region `label`.
    pub fn size(&self, label: u32) -> usize {
        self.sizes.get(label as usize).copied().unwrap_or(0)
    }

    /// The region of bottom-up cell `(cx, cy)`, `None` for an obstacle or outside the grid.
    pub fn label(&self, cx: i64, cy: i64) -> Option<u32> {
        if cx < 0 || cy < 0 || cx >= self.width as i64 || cy >= self.height as i64 {
            return None;
        }
        let l = self.labels[cy as usize * self.width + cx as usize];
        (l != u32::MAX).then_some(l)
    }

    /// The largest region (the first of equal ones in bottom-up row order).
    pub fn largest(&self) -> Option<u32> {
        let mut best: Option<u32> = None;
        for (l, &s) in self.sizes.iter().enumerate() {
            if best.is_none_or(|b| s > self.sizes[b as usize]) {
                best = Some(l as u32);
            }
        }
        best
    }

    /// The region of a free point of the map: that of a free cell whose closed square holds
    /// it (all such cells are in one region unless the point is a pinch, which is not free).
    pub fn label_of(&self, grid: &OccupancyGrid, p: Point) -> Option<u32> {
        let res = grid.resolution();
        let cx = ((p.x - grid.origin()[0]) / res).floor() as i64;
        let cy = ((p.y - grid.origin()[1]) / res).floor() as i64;
        (cx - 1..=cx + 1)
            .flat_map(|x| (cy - 1..=cy + 1).map(move |y| (x, y)))
            .filter(|&(x, y)| {
                let (min, max) = grid.cell_box(x, y);
                min.x <= p.x && p.x <= max.x && min.y <= p.y && p.y <= max.y
            })
            .find_map(|(x, y)| self.label(x, y))
    }

    /// The cell of region `label` whose centre is nearest to `target` among those that
    /// `eligible` accepts (the first in bottom-up row order on a tie).
    pub(crate) fn nearest_cell(
        &self,
        grid: &OccupancyGrid,
        label: u32,
        target: Point,
        eligible: impl Fn(usize) -> bool,
    ) -> Option<(i64, i64)> {
        let mut best: Option<((i64, i64), f64)> = None;
        for (k, &l) in self.labels.iter().enumerate() {
            if l != label || !eligible(k) {
                continue;
            }
            let (x, y) = ((k % self.width) as i64, (k / self.width) as i64);
            let d = (cell_centre(grid, x, y) - target).norm_squared();
            if best.is_none_or(|(_, b)| d < b) {
                best = Some(((x, y), d));
            }
        }
        best.map(|(c, _)| c)
    }
}

/// The world centre of bottom-up cell `(x, y)`.
pub(crate) fn cell_centre(grid: &OccupancyGrid, x: i64, y: i64) -> Point {
    let (min, max) = grid.cell_box(x, y);
    Point::new(0.5 * (min.x + max.x), 0.5 * (min.y + max.y))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A grid from rows (top first, `#` an obstacle) at resolution 0.5 from (-2, 3).
    fn grid(rows: &[&str]) -> OccupancyGrid {
        let (h, w) = (rows.len(), rows[0].len());
        let cells = rows
            .iter()
            .flat_map(|r| r.chars().map(|c| c == '#'))
            .collect();
        OccupancyGrid::new(w, h, cells, 0.5, [-2.0, 3.0]).unwrap()
    }

    #[test]
    fn labels_outside_the_grid_are_none_on_every_side() {
        let g = grid(&["..", ".."]);
        let r = FreeRegions::new(&g);
        assert_eq!(r.count(), 1);
        for (x, y) in [(-1, 0), (0, -1), (2, 0), (0, 2), (-1, -1), (2, 2)] {
            assert_eq!(r.label(x, y), None, "({x}, {y})");
        }
        assert_eq!(r.size(7), 0);
    }

    #[test]
    fn a_point_belongs_to_a_free_cell_whose_square_holds_it_in_world_units() {
        // Bottom-up, y = 0 is "..#" and y = 1 is "#..": the free cells (0, 0), (1, 0),
        // (1, 1), (2, 1) join over shared edges into one region.
        let g = grid(&["#..", "..#"]);
        let r = FreeRegions::new(&g);
        assert_eq!(r.count(), 1);
        let w = |u: f64, v: f64| Point::new(-2.0 + 0.5 * u, 3.0 + 0.5 * v);
        // Cell centres, the box's corners and edges, a point between two free cells.
        assert_eq!(r.label_of(&g, w(0.5, 0.5)), Some(0));
        assert_eq!(r.label_of(&g, w(0.0, 0.0)), Some(0), "bottom-left corner");
        assert_eq!(r.label_of(&g, w(3.0, 2.0)), Some(0), "top-right corner");
        assert_eq!(
            r.label_of(&g, w(1.0, 0.5)),
            Some(0),
            "between two free cells"
        );
        // In the obstacle cell (2, 0) and its far corner: no free cell holds them.
        assert_eq!(r.label_of(&g, w(2.5, 0.5)), None);
        assert_eq!(r.label_of(&g, w(3.0, 0.0)), None);
        // Outside the box.
        assert_eq!(r.label_of(&g, w(-0.5, 0.5)), None);
        assert_eq!(r.label_of(&g, w(0.5, 2.5)), None);
    }

    #[test]
    fn points_far_from_the_origin_find_their_cells() {
        // One row of 8 free cells at resolution 0.5 from (-2, 3): every cell centre and
        // every grid vertex on the row lies in region 0.
        let g = grid(&["........"]);
        let r = FreeRegions::new(&g);
        for k in 0..=16 {
            let u = 0.5 * k as f64;
            let p = Point::new(-2.0 + 0.5 * u, 3.25);
            assert_eq!(r.label_of(&g, p), Some(0), "u = {u}");
        }
    }

    #[test]
    fn a_point_on_a_grid_line_that_rounding_puts_in_the_cell_below_still_finds_its_cell() {
        // At resolution 0.1, 43 × 0.1 / 0.1 rounds to just below 43: the vertex (43, 43)
        // computes as cell (42, 42), an obstacle here (column 42 and row 42 are walls);
        // the free cell (43, 43) that holds it is one further on each axis.
        let (w, h) = (50usize, 50usize);
        let cells = (0..w * h)
            .map(|k| {
                let (x, y) = (k % w, h - 1 - k / w);
                x == 42 || y == 42
            })
            .collect();
        let g = OccupancyGrid::new(w, h, cells, 0.1, [0.0, 0.0]).unwrap();
        let r = FreeRegions::new(&g);
        let p = g.world(43, 43);
        assert!(
            ((p.x - 0.0) / 0.1).floor() < 43.0,
            "the rounding this test is about"
        );
        assert_eq!(r.label_of(&g, p), r.label(43, 43));
        assert!(r.label(43, 43).is_some());
    }

    #[test]
    fn ties_go_to_the_first_region_and_the_first_cell() {
        // Two regions of 2 cells each, split by a wall column.
        let g = grid(&[".#.", ".#."]);
        let r = FreeRegions::new(&g);
        assert_eq!((r.count(), r.size(0), r.size(1)), (2, 2, 2));
        assert_eq!(r.largest(), Some(0));
        assert_eq!(r.label(0, 0), Some(0));
        // The cells of region 0 are (0, 0) and (0, 1), equally near (-1.75, 3.5) between
        // their centres: the first in bottom-up order wins.
        let c = r.nearest_cell(&g, 0, Point::new(-1.75, 3.5), |_| true);
        assert_eq!(c, Some((0, 0)));
        // With (0, 0) ineligible, the other; none eligible, none.
        assert_eq!(
            r.nearest_cell(&g, 0, Point::new(-1.75, 3.5), |k| k != 0),
            Some((0, 1))
        );
        assert_eq!(
            r.nearest_cell(&g, 0, Point::new(-1.75, 3.5), |_| false),
            None
        );
        // A larger second region wins.
        let g = grid(&[".#.", ".#.", "##."]);
        let r = FreeRegions::new(&g);
        assert_eq!(r.size(r.largest().unwrap()), 3);
    }
}
