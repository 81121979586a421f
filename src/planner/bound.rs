//! Upper bounds of a point's clearance, from the occupancy grid's Euclidean distance
//! transform, so that the exact clearance search of a route starts with a tight limit:
//! [`ObstacleMap::segment_distance_below`] never visits pieces farther than its limit, and
//! the answer is the same.

use imoabc_geometry::{ObstacleMap, Point};

/// Grids larger than this many cells a side are pooled into square blocks.
const MAX_SIDE: usize = 1024;

/// Per-cell clearance upper bounds of a raster map.
///
/// For a point `p` in bound cell `k` with centre `c_k`,
/// `clearance(p) ≤ upper[k] + |p − c_k|`, where
/// `upper[k] = min over grid cells q of block k of (d_q + |c_q − c_k|)` and `d_q` is the
/// distance from cell `q`'s centre to the nearest obstacle cell's centre (the distance
/// transform), which is at least the distance to that obstacle cell itself. By the
/// triangle inequality the bound holds for every point, inside the map box or not; on
/// unpooled grids it is at most three half cell diagonals above the exact clearance
/// inside the box.
#[derive(Clone, Debug)]
pub struct ClearanceBound {
    w: usize,
    h: usize,
    cell: f64,
    origin: Point,
    upper: Vec<f64>,
}

impl ClearanceBound {
    /// The bounds of a raster map; `None` for polygon maps and maps without obstacles.
    pub fn new(map: &ObstacleMap) -> Option<Self> {
        let g = map.occupancy()?;
        let (gw, gh) = (g.width(), g.height());
        let blocked: Vec<bool> = (0..gh)
            .flat_map(|y| (0..gw).map(move |x| (x, y)))
            .map(|(x, y)| g.occ(x as i64, y as i64))
            .collect();
        if !blocked.contains(&true) {
            return None;
        }
        let d2 = super::guides::edt_2d(gw, gh, &blocked);
        let res = g.resolution();
        let block = gw.max(gh).div_ceil(MAX_SIDE).max(1);
        let (w, h) = (gw.div_ceil(block), gh.div_ceil(block));
        let mut bound = Self {
            w,
            h,
            cell: block as f64 * res,
            origin: map.bounds().min,
            upper: vec![f64::INFINITY; w * h],
        };
        for cy in 0..gh {
            for cx in 0..gw {
                let k = (cy / block) * w + cx / block;
                let centre = Point::new(
                    bound.origin.x + (cx as f64 + 0.5) * res,
                    bound.origin.y + (cy as f64 + 0.5) * res,
                );
                let v = d2[cy * gw + cx].sqrt() * res + (centre - bound.centre(k)).norm();
                bound.upper[k] = bound.upper[k].min(v);
            }
        }
        Some(bound)
    }

    fn centre(&self, k: usize) -> Point {
        let (cx, cy) = (k % self.w, k / self.w);
        Point::new(
            self.origin.x + (cx as f64 + 0.5) * self.cell,
            self.origin.y + (cy as f64 + 0.5) * self.cell,
        )
    }

    /// An upper bound of the clearance of `p` (its distance to the nearest obstacle).
    pub fn at(&self, p: Point) -> f64 {
        let index = |v: f64, n: usize| ((v / self.cell).floor().max(0.0) as usize).min(n - 1);
        let k = index(p.y - self.origin.y, self.h) * self.w + index(p.x - self.origin.x, self.w);
        self.upper[k] + (p - self.centre(k)).norm()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// SplitMix64 in [0, 1).
    fn unit(state: &mut u64) -> f64 {
        *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = *state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    #[test]
    fn the_bound_is_above_the_exact_clearance_and_within_three_half_diagonals_of_it() {
        let mut s = 7;
        for (w, h, res, origin) in [(23, 17, 1.0, [0.0, 0.0]), (40, 31, 0.05, [-3.0, 2.5])] {
            let mask: Vec<bool> = (0..w * h).map(|_| unit(&mut s) < 0.08).collect();
            let map = ObstacleMap::from_mask(w, h, &mask, res, origin).unwrap();
            let bound = ClearanceBound::new(&map).unwrap();
            let b = map.bounds();
            for _ in 0..2000 {
                // Points inside the box and up to a quarter of its size outside.
                let p = Point::new(
                    b.min.x + (1.5 * unit(&mut s) - 0.25) * (b.max.x - b.min.x),
                    b.min.y + (1.5 * unit(&mut s) - 0.25) * (b.max.y - b.min.y),
                );
                let exact = map.segment_clearance(p, p).distance;
                let upper = bound.at(p);
                assert!(upper >= exact - 1e-12, "{p}: bound {upper} below {exact}");
                // d_c exceeds the centre's clearance by at most half a cell diagonal, which
                // |p - c| and the centre's distance to p add twice more.
                if map.point_in_box(p) {
                    let slack = 1.5 * std::f64::consts::SQRT_2 * res + 1e-9;
                    assert!(
                        upper <= exact + slack,
                        "{p}: bound {upper} far above {exact}"
                    );
                }
            }
        }
    }

    #[test]
    fn pooled_bounds_hold_too() {
        let (w, h) = (2100, 3);
        let mask: Vec<bool> = (0..w * h).map(|i| i % w == 1500 && i / w == 1).collect();
        let map = ObstacleMap::from_mask(w, h, &mask, 1.0, [0.0, 0.0]).unwrap();
        let bound = ClearanceBound::new(&map).unwrap();
        assert_eq!(bound.w, 700);
        for x in [0.0, 700.3, 1499.0, 1500.5, 1503.9, 2099.0] {
            let p = Point::new(x, 1.7);
            let exact = map.segment_clearance(p, p).distance;
            assert!(bound.at(p) >= exact, "{x}: {} < {exact}", bound.at(p));
            assert!(
                bound.at(p) <= exact + 3.0 * 1.5,
                "{x}: {} far above {exact}",
                bound.at(p)
            );
        }
    }

    #[test]
    fn maps_without_raster_obstacles_have_no_bound() {
        let map = ObstacleMap::from_mask(5, 5, &[false; 25], 1.0, [0.0, 0.0]).unwrap();
        assert!(ClearanceBound::new(&map).is_none());
    }
}
