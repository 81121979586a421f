//! Euclidean distance transforms of occupancy grids, and the clearance upper bounds they
//! give: [`ObstacleMap::segment_clearance`](crate::ObstacleMap::segment_clearance) starts its
//! search at the bound of the segment's ends (the same answer; pieces farther than that are
//! never visited), and planners can bound a whole route's search the same way
//! ([`ObstacleMap::clearance_upper_bound`](crate::ObstacleMap::clearance_upper_bound)).

use crate::prim::cell_index;
use crate::{OccupancyGrid, Point};

/// Squared Euclidean distance transform in one dimension (Felzenszwalb & Huttenlocher,
/// "Distance transforms of sampled functions", 2012): `d[q] = min_p (q − p)² + f[p]`, and
/// `site[q]` the minimising `p`.
fn edt_1d(f: &[f64], d: &mut [f64], site: &mut [usize], v: &mut [usize], z: &mut [f64]) {
    let n = f.len();
    if n == 0 {
        return;
    }
    let mut k = 0usize;
    v[0] = 0;
    z[0] = f64::NEG_INFINITY;
    z[1] = f64::INFINITY;
    for q in 1..n {
        if f[q] == f64::INFINITY && f[v[k]] == f64::INFINITY {
            continue;
        }
        loop {
            let p = v[k];
            let s = if f[p] == f64::INFINITY {
                f64::NEG_INFINITY
            } else {
                ((f[q] + (q * q) as f64) - (f[p] + (p * p) as f64)) / (2.0 * (q as f64 - p as f64))
            };
            if s <= z[k] && k > 0 {
                k -= 1;
                continue;
            }
            if s <= z[k] {
                // k == 0 and the new parabola dominates the first one everywhere.
                v[0] = q;
                z[0] = f64::NEG_INFINITY;
                z[1] = f64::INFINITY;
                break;
            }
            k += 1;
            v[k] = q;
            z[k] = s;
            z[k + 1] = f64::INFINITY;
            break;
        }
    }
    let mut k = 0usize;
    for (q, dq) in d.iter_mut().enumerate().take(n) {
        while z[k + 1] < q as f64 {
            k += 1;
        }
        let p = v[k];
        site[q] = p;
        let dp = q as f64 - p as f64;
        *dq = if f[p] == f64::INFINITY {
            f64::INFINITY
        } else {
            dp * dp + f[p]
        };
    }
}

/// Squared distance (in cells) from every cell centre to the nearest blocked cell centre.
///
/// `blocked` holds `w × h` cells, row by row; the result has the same layout, `f64::INFINITY`
/// everywhere when no cell is blocked. Linear time (one pass per column, one per row).
pub fn squared_edt(w: usize, h: usize, blocked: &[bool]) -> Vec<f64> {
    nearest_blocked(w, h, blocked).0
}

/// [`squared_edt`], and for every cell the index (`y * w + x`) of a blocked cell whose
/// centre is that near (meaningless where the distance is infinite).
pub fn nearest_blocked(w: usize, h: usize, blocked: &[bool]) -> (Vec<f64>, Vec<usize>) {
    let mut grid: Vec<f64> = blocked
        .iter()
        .map(|&b| if b { 0.0 } else { f64::INFINITY })
        .collect();
    // The row of the nearest blocked cell in the same column, per cell.
    let mut column_site = vec![0usize; w * h];
    let mut nearest = vec![0usize; w * h];
    let n = w.max(h);
    let (mut f, mut d, mut site) = (vec![0.0; n], vec![0.0; n], vec![0usize; n]);
    let (mut v, mut z) = (vec![0usize; n], vec![0.0; n + 1]);
    for x in 0..w {
        for y in 0..h {
            f[y] = grid[y * w + x];
        }
        edt_1d(&f[..h], &mut d[..h], &mut site[..h], &mut v, &mut z);
        for y in 0..h {
            grid[y * w + x] = d[y];
            column_site[y * w + x] = site[y];
        }
    }
    for y in 0..h {
        let row = &mut grid[y * w..(y + 1) * w];
        f[..w].copy_from_slice(row);
        edt_1d(&f[..w], &mut d[..w], &mut site[..w], &mut v, &mut z);
        row.copy_from_slice(&d[..w]);
        for x in 0..w {
            let col = site[x];
            nearest[y * w + x] = column_site[y * w + col] * w + col;
        }
    }
    (grid, nearest)
}

/// Grids larger than this many cells a side are pooled into square blocks.
const MAX_SIDE: usize = 1024;

/// Per-cell clearance upper bounds of a raster map.
///
/// Up to 1,024 cells a side (`MAX_SIDE`), each cell keeps the obstacle cell nearest to its centre
/// (the distance transform's feature), and the bound of a point `p` is the exact distance
/// from `p` to that obstacle cell: a distance to one obstacle, so never below the
/// clearance, and at most three half cell diagonals above it (2.2 cells; usually far
/// less). Larger grids are pooled: for a point `p` in block `k`
/// with centre `c_k`, the bound is `upper[k] + |p − c_k|`, where
/// `upper[k] = min over cells q of block k of (d_q + |c_q − c_k|)` and `d_q` is the
/// distance from `q`'s centre to the nearest obstacle cell's centre. Both hold for every
/// point, inside the map box or not (triangle inequality).
#[derive(Clone, Debug)]
pub struct ClearanceBound {
    w: usize,
    /// `w − 1` and `h − 1`, the last column and row, as floats for [`cell_index`].
    last_x: f64,
    last_y: f64,
    cell: f64,
    /// `1 / cell`.
    inv_cell: f64,
    origin: Point,
    bounds: Bounds,
}

#[derive(Clone, Debug)]
enum Bounds {
    /// Per cell, the index of the obstacle cell nearest to its centre.
    Nearest {
        grid_w: u32,
        res: f64,
        nearest: Vec<u32>,
    },
    /// Per block, `upper[k]` (see [`ClearanceBound`]).
    Pooled(Vec<f64>),
}

impl ClearanceBound {
    /// The bounds of a raster map whose cell (0, 0) has its lower-left corner at
    /// `origin`; `None` when no cell is an obstacle.
    pub fn new(g: &OccupancyGrid, origin: Point) -> Option<Self> {
        let (gw, gh) = (g.width(), g.height());
        let blocked: Vec<bool> = (0..gh)
            .flat_map(|y| (0..gw).map(move |x| (x, y)))
            .map(|(x, y)| g.occ(x as i64, y as i64))
            .collect();
        if !blocked.contains(&true) {
            return None;
        }
        let (d2, nearest) = nearest_blocked(gw, gh, &blocked);
        let res = g.resolution();
        let block = gw.max(gh).div_ceil(MAX_SIDE).max(1);
        if block == 1 {
            return Some(Self {
                w: gw,
                last_x: (gw - 1) as f64,
                last_y: (gh - 1) as f64,
                cell: res,
                inv_cell: 1.0 / res,
                origin,
                bounds: Bounds::Nearest {
                    grid_w: gw as u32,
                    res,
                    nearest: nearest.into_iter().map(|k| k as u32).collect(),
                },
            });
        }
        let (w, h) = (gw.div_ceil(block), gh.div_ceil(block));
        let cell = block as f64 * res;
        let centre = |cx: usize, cy: usize, size: f64| {
            Point::new(
                origin.x + (cx as f64 + 0.5) * size,
                origin.y + (cy as f64 + 0.5) * size,
            )
        };
        let mut upper = vec![f64::INFINITY; w * h];
        for cy in 0..gh {
            for cx in 0..gw {
                let (bx, by) = (cx / block, cy / block);
                let v = d2[cy * gw + cx].sqrt() * res
                    + (centre(cx, cy, res) - centre(bx, by, cell)).norm();
                let k = by * w + bx;
                upper[k] = upper[k].min(v);
            }
        }
        Some(Self {
            w,
            last_x: (w - 1) as f64,
            last_y: (h - 1) as f64,
            cell,
            inv_cell: 1.0 / cell,
            origin,
            bounds: Bounds::Pooled(upper),
        })
    }

    /// An upper bound of the clearance of `p` (its distance to the nearest obstacle).
    #[inline]
    pub fn at(&self, p: Point) -> f64 {
        // The cell holding p, clamped to the grid (the bound holds from any cell).
        let cx = cell_index((p.x - self.origin.x) * self.inv_cell, self.last_x);
        let cy = cell_index((p.y - self.origin.y) * self.inv_cell, self.last_y);
        match &self.bounds {
            Bounds::Nearest {
                grid_w,
                res,
                nearest,
            } => {
                let n = nearest[cy * self.w + cx];
                let lo_x = self.origin.x + f64::from(n % grid_w) * res;
                let lo_y = self.origin.y + f64::from(n / grid_w) * res;
                let dx = (lo_x - p.x).max(p.x - (lo_x + res)).max(0.0);
                let dy = (lo_y - p.y).max(p.y - (lo_y + res)).max(0.0);
                (dx * dx + dy * dy).sqrt()
            }
            Bounds::Pooled(upper) => {
                let dx = p.x - (self.origin.x + (cx as f64 + 0.5) * self.cell);
                let dy = p.y - (self.origin.y + (cy as f64 + 0.5) * self.cell);
                upper[cy * self.w + cx] + (dx * dx + dy * dy).sqrt()
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ObstacleMap;

    impl ClearanceBound {
        fn of(map: &ObstacleMap) -> Option<Self> {
            Self::new(map.occupancy()?, map.bounds().min)
        }
    }
    #[test]
    fn edt_matches_brute_force() {
        let (w, h) = (13, 9);
        let blocked: Vec<bool> = (0..w * h).map(|i| (i * 7919) % 11 == 0).collect();
        let (d, nearest) = nearest_blocked(w, h, &blocked);
        assert_eq!(d, squared_edt(w, h, &blocked));
        let dist2 = |k: usize, x: usize, y: usize| {
            let (bx, by) = ((k % w) as f64, (k / w) as f64);
            (bx - x as f64).powi(2) + (by - y as f64).powi(2)
        };
        for y in 0..h {
            for x in 0..w {
                let want = (0..w * h)
                    .filter(|&k| blocked[k])
                    .map(|k| dist2(k, x, y))
                    .fold(f64::INFINITY, f64::min);
                assert_eq!(d[y * w + x], want, "cell ({x}, {y})");
                // The feature is a blocked cell at that distance.
                let n = nearest[y * w + x];
                assert!(blocked[n], "cell ({x}, {y}): feature {n} is free");
                assert_eq!(dist2(n, x, y), want, "cell ({x}, {y}): feature {n}");
            }
        }
        assert!(squared_edt(3, 2, &[false; 6])
            .iter()
            .all(|v| v.is_infinite()));
    }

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
            let bound = ClearanceBound::of(&map).unwrap();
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
                // dist(p, Q) <= dist(c, Q) + |p - c|, dist(c, Q) is at most half a cell
                // diagonal above c's clearance, which is at most |p - c| above p's: three
                // half diagonals in all.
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
        let bound = ClearanceBound::of(&map).unwrap();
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
        assert!(ClearanceBound::of(&map).is_none());
    }
}
