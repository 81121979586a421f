//! The clearance lattice: cells over the map box with an estimate of each centre's
//! clearance (an exact Euclidean distance transform of the occupancy grid, or samples of
//! the exact clearance on polygon maps), the ground on which clearance guides are searched.

use imoabc_geometry::distance::squared_edt;
use imoabc_geometry::{ObstacleMap, Point};

/// Largest lattice side (cells). Up to it the lattice is the map's own cells; larger
/// grids are min-pooled into square blocks, which closes every corridor narrower than a
/// block (pooled to 256 cells a side, a 512-cell map loses all its one-cell doors).
const MAX_LATTICE_SIDE: usize = 4096;

/// Grids larger than this a side are searched on min-pooled blocks of about this side
/// when those keep [`POOL_KEEPS`] of the fine lattice's bottleneck
/// ([`ClearanceLattice::for_search`]).
const POOLED_SIDE: usize = 256;

/// The share of the fine lattice's bottleneck a pooled lattice must keep to be searched.
const POOL_KEEPS: f64 = 0.75;

/// Side of the lattice sampled on polygon maps (which have no occupancy grid).
const POLYGON_LATTICE_SIDE: usize = 160;

/// A lattice of cells over the map box, each with an estimate of the clearance of its
/// centre (0 for cells that hold an obstacle): on raster maps the distance to the nearest
/// obstacle cell's centre less half a cell, which is never below the exact clearance and
/// at most 0.21 cells above it.
#[derive(Clone)]
pub(crate) struct ClearanceLattice {
    pub(super) w: usize,
    pub(super) h: usize,
    /// World size of one lattice cell.
    pub(super) cell: f64,
    pub(super) origin: Point,
    /// Clearance lower bound per cell, bottom-up rows (`cy * w + cx`).
    pub(super) clear: Vec<f64>,
}

impl ClearanceLattice {
    /// The lattice of a map: its own cells for raster maps up to [`MAX_LATTICE_SIDE`],
    /// min-pooled blocks of them above (see there), a sampled lattice for polygon maps.
    pub fn new(map: &ObstacleMap) -> Self {
        let b = map.bounds();
        let diagonal = (b.max - b.min).norm();
        if let Some(g) = map.occupancy() {
            let (w, h) = (g.width(), g.height());
            // Bottom-up blocked mask.
            let blocked: Vec<bool> = (0..h)
                .flat_map(|cy| (0..w).map(move |cx| (cx, cy)))
                .map(|(cx, cy)| g.occ(cx as i64, cy as i64))
                .collect();
            let d2 = squared_edt(w, h, &blocked);
            let res = g.resolution();
            let half_diag = 0.5;
            let fine: Vec<f64> = d2
                .iter()
                .map(|&d| {
                    if d == f64::INFINITY {
                        diagonal
                    } else {
                        ((d.sqrt() - half_diag).max(0.0) * res).min(diagonal)
                    }
                })
                .collect();
            let fine = Self {
                w,
                h,
                cell: res,
                origin: b.min,
                clear: fine,
            };
            let block = w.max(h).div_ceil(MAX_LATTICE_SIDE).max(1);
            return if block == 1 { fine } else { fine.pooled(block) };
        }
        let side = POLYGON_LATTICE_SIDE;
        let cell = (b.max.x - b.min.x).max(b.max.y - b.min.y) / side as f64;
        let w = ((b.max.x - b.min.x) / cell).ceil().max(1.0) as usize;
        let h = ((b.max.y - b.min.y) / cell).ceil().max(1.0) as usize;
        let clear = (0..h)
            .flat_map(|cy| (0..w).map(move |cx| (cx, cy)))
            .map(|(cx, cy)| {
                let p = Point::new(
                    b.min.x + (cx as f64 + 0.5) * cell,
                    b.min.y + (cy as f64 + 0.5) * cell,
                );
                if map.point_in_obstacle(p) {
                    0.0
                } else {
                    map.segment_clearance(p, p).distance.min(diagonal)
                }
            })
            .collect();
        Self {
            w,
            h,
            cell,
            origin: b.min,
            clear,
        }
    }

    /// This lattice min-pooled into square blocks of `block` cells: a block's clearance is
    /// that of its worst cell less the farthest that cell can be from the block centre (so,
    /// like the cells', at most 0.21 cells above exact). Closes every corridor narrower
    /// than a block.
    pub(super) fn pooled(&self, block: usize) -> Self {
        let (w, h) = (self.w, self.h);
        let (cw, ch) = (w.div_ceil(block), h.div_ceil(block));
        let mut clear = vec![f64::INFINITY; cw * ch];
        for cy in 0..h {
            for cx in 0..w {
                let k = (cy / block) * cw + cx / block;
                clear[k] = clear[k].min(self.clear[cy * w + cx]);
            }
        }
        let shrink = block as f64 * self.cell * std::f64::consts::FRAC_1_SQRT_2;
        for c in &mut clear {
            *c = (*c - shrink).max(0.0);
        }
        Self {
            w: cw,
            h: ch,
            cell: block as f64 * self.cell,
            origin: self.origin,
            clear,
        }
    }

    /// The lattice to search between `start` and `goal`: this one, or on a grid more than
    /// [`POOLED_SIDE`] cells a side its min-pooled blocks of about that side when they keep
    /// at least [`POOL_KEEPS`] of this lattice's bottleneck between the two (far fewer
    /// cells to search where corridors are wide; never where pooling closes them).
    /// Returns the lattice and its bottleneck between the two.
    pub(super) fn for_search(self, start: Point, goal: Point) -> (Self, f64) {
        let block = self.w.max(self.h).div_ceil(POOLED_SIDE);
        let fine = self.bottleneck_between(start, goal);
        if block <= 1 || fine <= 0.0 {
            return (self, fine);
        }
        let pooled = self.pooled(block);
        let coarse = pooled.bottleneck_between(start, goal);
        if coarse >= POOL_KEEPS * fine {
            (pooled, coarse)
        } else {
            (self, fine)
        }
    }

    /// The lattice of a raster map's cell *corners* (`(w + 1) × (h + 1)` points, one cell
    /// apart): a corridor an even number of cells wide has its middle on a corner, not on
    /// a cell centre, so this lattice sees the clearance of such doors that the cell
    /// lattice underestimates by half a cell. A corner's clearance is exact: the nearest
    /// point of an obstacle cell to a corner is a corner of that cell, so it is the
    /// distance to the nearest corner of an obstacle cell. `None` for polygon maps.
    pub fn corners(map: &ObstacleMap) -> Option<Self> {
        let g = map.occupancy()?;
        let (w, h) = (g.width() + 1, g.height() + 1);
        let blocked: Vec<bool> = (0..h)
            .flat_map(|y| (0..w).map(move |x| (x as i64, y as i64)))
            .map(|(x, y)| g.occ(x - 1, y - 1) || g.occ(x, y - 1) || g.occ(x - 1, y) || g.occ(x, y))
            .collect();
        let b = map.bounds();
        let diagonal = (b.max - b.min).norm();
        let res = g.resolution();
        let clear = squared_edt(w, h, &blocked)
            .into_iter()
            .map(|d| (d.sqrt() * res).min(diagonal))
            .collect();
        Some(Self {
            w,
            h,
            cell: res,
            origin: Point::new(b.min.x - 0.5 * res, b.min.y - 0.5 * res),
            clear,
        })
    }

    pub(super) fn cell_of(&self, p: Point) -> usize {
        let cx = (((p.x - self.origin.x) / self.cell).floor().max(0.0) as usize).min(self.w - 1);
        let cy = (((p.y - self.origin.y) / self.cell).floor().max(0.0) as usize).min(self.h - 1);
        cy * self.w + cx
    }

    pub(super) fn centre(&self, k: usize) -> Point {
        let (cx, cy) = (k % self.w, k / self.w);
        Point::new(
            self.origin.x + (cx as f64 + 0.5) * self.cell,
            self.origin.y + (cy as f64 + 0.5) * self.cell,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::test_maps::{door_map, map_where};

    #[test]
    fn corner_lattice_clearance_is_exact() {
        let mask: Vec<bool> = (0..19 * 13).map(|i| (i * 7919) % 13 == 0).collect();
        let map = ObstacleMap::from_mask(19, 13, &mask, 0.5, [1.0, -2.0]).unwrap();
        let lattice = ClearanceLattice::corners(&map).unwrap();
        assert_eq!((lattice.w, lattice.h), (20, 14));
        for k in 0..lattice.clear.len() {
            let p = lattice.centre(k);
            let exact = map.segment_clearance(p, p).distance;
            assert!(
                (lattice.clear[k] - exact).abs() < 1e-12,
                "corner {p}: {} vs {exact}",
                lattice.clear[k]
            );
        }
    }

    #[test]
    fn lattice_clearance_is_within_a_fifth_of_a_cell_above_the_exact_one() {
        let mask: Vec<bool> = (0..400)
            .map(|i| (i % 20 == 7 && i / 20 < 14) || i == 255)
            .collect();
        let map = ObstacleMap::from_mask(20, 20, &mask, 0.5, [1.0, -2.0]).unwrap();
        let lattice = ClearanceLattice::new(&map);
        for k in 0..lattice.clear.len() {
            let p = lattice.centre(k);
            let exact = map.segment_clearance(p, p).distance;
            let est = lattice.clear[k];
            assert!(est >= exact - 1e-12, "cell {k}: {est} < {exact}");
            assert!(
                est <= exact + 0.21 * 0.5,
                "cell {k}: {est} > {exact} + 0.21 cells"
            );
        }
    }

    /// A 600 x 300 map (pooled blocks of 3 cells) split by a wall at x = 300 with a door
    /// `door` cells wide in the middle.
    fn wide_map(door: usize) -> ObstacleMap {
        let lo = 150 - door / 2;
        map_where(600, 300, 1.0, [0.0, 0.0], |x, y| {
            (300..303).contains(&x) && !(lo..lo + door).contains(&y)
        })
    }

    #[test]
    fn a_large_map_is_searched_on_pooled_blocks_only_where_they_keep_its_doors() {
        let (s, g) = (Point::new(100.5, 150.5), Point::new(500.5, 150.5));
        // A one-cell door: pooling would close it; the map's own cells are searched, with
        // the door's bottleneck (its cell's centre is a cell from the jambs' centres, less
        // half a cell: 0.5).
        let (narrow, b) = ClearanceLattice::new(&wide_map(1)).for_search(s, g);
        assert_eq!((narrow.w, narrow.cell, b), (600, 1.0, 0.5));
        // Three cells: pooled blocks of 3 keep nothing of its bottleneck of 2 - 0.5.
        let (three, b) = ClearanceLattice::new(&wide_map(3)).for_search(s, g);
        assert_eq!((three.cell, b), (1.0, 1.5));
        // Sixty cells: the pooled blocks keep most of the bottleneck (29.5 less at most a
        // block's 2.1 half-diagonal and its worst cell), and are searched.
        let (wide, b) = ClearanceLattice::new(&wide_map(60)).for_search(s, g);
        assert_eq!((wide.w, wide.h, wide.cell), (200, 100, 3.0));
        assert!((POOL_KEEPS * 29.5..=29.5).contains(&b), "{b}");
    }

    #[test]
    fn cells_and_their_centres_map_onto_each_other() {
        let lattice = ClearanceLattice::new(&door_map(true));
        assert_eq!((lattice.w, lattice.h, lattice.cell), (30, 20, 0.5));
        for k in [0, 1, 29, 30, 31, 599] {
            assert_eq!(lattice.cell_of(lattice.centre(k)), k);
        }
        assert_eq!(lattice.centre(31), Point::new(1.75, -1.25));
        // Points outside the box clamp to the border cells.
        assert_eq!(lattice.cell_of(Point::new(-50.0, -50.0)), 0);
        assert_eq!(lattice.cell_of(Point::new(50.0, 50.0)), 599);
        assert_eq!(lattice.cell_of(Point::new(50.0, -50.0)), 29);
    }
}
