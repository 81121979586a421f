//! Cost maps in Nav2's convention (ARCHITECTURE.md, "Cost maps"): an 8-bit cost per cell of
//! the map's own grid, 0 free, 1–252 graded, 253 inscribed, 254 lethal, 255 unknown. Cells
//! of 253 and above are not traversable ([`CostMap::obstacle_mask`] makes them obstacles).
//!
//! A cost map is loaded from an 8-bit grey image whose pixel value is the cost, or from a
//! ROS map_server YAML file in `raw` mode that names such an image and places it
//! ([`CostMap::load`]), or derived from an occupancy grid as Nav2's inflation layer does
//! ([`Inflation`]). The `cost` of a route is the exact line integral of the cell cost along
//! it ([`CostMap::segment_integral`]): per segment, the sum over the cells it crosses of the
//! length inside the cell times the cell's cost; a piece along a cell edge takes the mean
//! of the two cells beside it (on the map's edge, the one cell inside).

use std::path::Path;

use crate::distance::squared_edt;
use crate::error::MapError;
use crate::grid::{check_origin, check_resolution, OccupancyGrid};
use crate::load::{decode_image, map_kind, read_file, MapKind};
use crate::ros::{pnm_maxval, read_ros_image, read_ros_yaml, RosMode};
use crate::Point;

/// Nav2's lethal cost: an obstacle cell.
pub const LETHAL: u8 = 254;
/// Nav2's inscribed cost: the robot's centre here puts its body into an obstacle.
pub const INSCRIBED: u8 = 253;
/// Nav2's unknown cost.
pub const UNKNOWN: u8 = 255;
/// The largest graded cost (`INSCRIBED − 1`).
pub const MAX_GRADED: u8 = 252;

/// Nav2's inflation layer: a cell's cost from its distance `d` (world units, cell centre to
/// the nearest obstacle cell's centre): [`LETHAL`] at 0, [`INSCRIBED`] up to the robot's
/// radius, `⌊252·e^(−k·(d − robot_radius))⌋` up to the inflation radius, 0 beyond.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inflation {
    /// The robot's radius (world units). Nav2's default 0.1.
    pub robot_radius: f64,
    /// How far from obstacles cost is added (world units). Nav2's default 0.55.
    pub inflation_radius: f64,
    /// How fast the cost falls off with distance (`k`, per world unit). Nav2's default 10.
    pub cost_scaling_factor: f64,
}

impl Default for Inflation {
    fn default() -> Self {
        Self {
            robot_radius: 0.1,
            inflation_radius: 0.55,
            cost_scaling_factor: 10.0,
        }
    }
}

impl Inflation {
    /// Checks the parameters: finite, non-negative, and an inflation radius no smaller
    /// than the robot's.
    pub fn check(&self) -> Result<(), MapError> {
        let bad = |name: &'static str, value: f64, expected: &'static str| {
            Err(MapError::BadInflation {
                name,
                value,
                expected,
            })
        };
        for (name, v) in [
            ("robot_radius", self.robot_radius),
            ("inflation_radius", self.inflation_radius),
            ("cost_scaling_factor", self.cost_scaling_factor),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return bad(name, v, "it must be a finite number of at least 0");
            }
        }
        if self.inflation_radius < self.robot_radius {
            return bad(
                "inflation_radius",
                self.inflation_radius,
                "it must be at least robot_radius",
            );
        }
        Ok(())
    }

    /// The cost of a cell whose centre is `d` (world units) from the nearest obstacle
    /// cell's centre.
    pub fn cost(&self, d: f64) -> u8 {
        if d == 0.0 {
            LETHAL
        } else if d <= self.robot_radius {
            INSCRIBED
        } else if d <= self.inflation_radius {
            let c =
                f64::from(MAX_GRADED) * (-self.cost_scaling_factor * (d - self.robot_radius)).exp();
            c.floor().clamp(0.0, f64::from(MAX_GRADED)) as u8
        } else {
            0
        }
    }
}

/// An 8-bit cost per cell, row-major with row 0 the top row, placed in the world like an
/// [`OccupancyGrid`] (cell `(col, row)` covers `[col, col+1] × [H−1−row, H−row]` times the
/// resolution, plus the origin).
#[derive(Clone, Debug, PartialEq)]
pub struct CostMap {
    width: usize,
    height: usize,
    cells: Vec<u8>,
    resolution: f64,
    origin: [f64; 2],
}

impl CostMap {
    /// A cost map from its cells (row-major, row 0 the top row).
    pub fn new(
        width: usize,
        height: usize,
        cells: Vec<u8>,
        resolution: f64,
        origin: [f64; 2],
    ) -> Result<Self, MapError> {
        // The occupancy grid's checks: sizes, cell limit, resolution, origin.
        OccupancyGrid::new(width, height, vec![false; cells.len()], resolution, origin)?;
        Ok(Self {
            width,
            height,
            cells,
            resolution,
            origin,
        })
    }

    /// Loads a cost map file: an 8-bit grey PGM or PNG whose pixel value is the cost
    /// (resolution 1, origin `[0, 0]`; [`with_placement`](Self::with_placement) moves it),
    /// or a ROS map_server YAML file (`.yaml`, `.yml`) with `mode: raw` that names such an
    /// image (relative to the YAML file's folder) and places it: its `resolution`, and its
    /// `origin` `[x, y, yaw]` with yaw 0. `negate` and the thresholds play no part, as in
    /// map_server's raw mode.
    ///
    /// Refused, each by name: an image that is not 8-bit grey (colour, 16-bit, grey with
    /// alpha, a PGM of maxval other than 255: [`MapError::BadCostMap`]); a YAML whose mode is
    /// not `raw`, or that has none (trinary: [`MapError::CostMapMode`]); and whatever an
    /// occupancy map's YAML is refused for (an unknown key or a missing field,
    /// [`MapError::Yaml`]; a missing image, [`MapError::MissingRosImage`]; a bad resolution
    /// or origin, [`MapError::BadResolution`], [`MapError::BadOrigin`]; a yaw other than 0,
    /// [`MapError::UnsupportedRos`]).
    pub fn load(path: impl AsRef<Path>) -> Result<Self, MapError> {
        let path = path.as_ref();
        if map_kind(path).is_ok_and(|k| k == MapKind::RosYaml) {
            return Self::load_ros_yaml(path);
        }
        let bytes = read_file(path)?;
        let (w, h, cells) = grey_cells(&bytes, path, None)?;
        Self::new(w, h, cells, 1.0, [0.0, 0.0])
    }

    /// Loads a ROS map_server YAML file of `mode: raw` and its 8-bit grey image.
    fn load_ros_yaml(path: &Path) -> Result<Self, MapError> {
        let meta = read_ros_yaml(path)?;
        if meta.mode != RosMode::Raw {
            return Err(MapError::CostMapMode {
                path: path.to_path_buf(),
                mode: meta.mode,
            });
        }
        let bytes = read_ros_image(path, &meta)?;
        let (w, h, cells) = grey_cells(&bytes, &meta.image, Some(path))?;
        Self::new(
            w,
            h,
            cells,
            meta.resolution,
            [meta.origin[0], meta.origin[1]],
        )
    }

    /// The same cells at another resolution and origin.
    pub fn with_placement(self, resolution: f64, origin: [f64; 2]) -> Result<Self, MapError> {
        check_resolution(resolution)?;
        check_origin(origin)?;
        Self::new(self.width, self.height, self.cells, resolution, origin)
    }

    /// Nav2's inflation of an occupancy grid: every obstacle cell [`LETHAL`], the others by
    /// [`Inflation::cost`] of their distance to the nearest obstacle cell.
    pub fn inflate(grid: &OccupancyGrid, inflation: &Inflation) -> Result<Self, MapError> {
        inflation.check()?;
        let (w, h) = (grid.width(), grid.height());
        let d2 = squared_edt(w, h, grid.cells());
        let res = grid.resolution();
        let cells = d2
            .iter()
            .map(|&d| {
                if d == f64::INFINITY {
                    0
                } else {
                    inflation.cost(d.sqrt() * res)
                }
            })
            .collect();
        Self::new(w, h, cells, res, grid.origin())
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

    /// World position of the bottom-left corner.
    pub fn origin(&self) -> [f64; 2] {
        self.origin
    }

    /// The cells, row-major, row 0 the top row.
    pub fn cells(&self) -> &[u8] {
        &self.cells
    }

    /// The cost of bottom-up cell `(cx, cy)` (`cy = 0` the bottom row), `None` outside.
    pub fn cost(&self, cx: i64, cy: i64) -> Option<u8> {
        if cx < 0 || cy < 0 || cx >= self.width as i64 || cy >= self.height as i64 {
            return None;
        }
        Some(self.cells[(self.height - 1 - cy as usize) * self.width + cx as usize])
    }

    /// The cost of the cell holding world point `p` (a point on a cell edge belongs to the
    /// cell above or to the right), `None` outside the map.
    pub fn cost_at(&self, p: Point) -> Option<u8> {
        let u = (p.x - self.origin[0]) / self.resolution;
        let v = (p.y - self.origin[1]) / self.resolution;
        let (cx, cy) = (u.floor() as i64, v.floor() as i64);
        // The top and right edges of the map belong to its last cells.
        let cx = if u == self.width as f64 { cx - 1 } else { cx };
        let cy = if v == self.height as f64 { cy - 1 } else { cy };
        self.cost(cx, cy)
    }

    /// The moves of the 8-connected grid out of bottom-up cell `k` (`k = cy·width + cx`):
    /// `f(neighbour, length, cost)` for each neighbour of cost below [`INSCRIBED`] (from a
    /// cell of cost below it), a diagonal only when both orthogonal neighbours are
    /// traversable too. A move's length is 1 or √2 cells (times the resolution), its cost
    /// the exact line integral between the two cell centres, `½·length·(c_a + c_b)` (half
    /// of the move lies in each cell; a diagonal crosses the shared corner only).
    pub fn grid_moves(&self, k: usize, mut f: impl FnMut(usize, f64, f64)) {
        const MOVES: [(i64, i64, bool); 8] = [
            (1, 0, false),
            (-1, 0, false),
            (0, 1, false),
            (0, -1, false),
            (1, 1, true),
            (1, -1, true),
            (-1, 1, true),
            (-1, -1, true),
        ];
        let w = self.width as i64;
        let (x, y) = (k as i64 % w, k as i64 / w);
        let traversable =
            |x: i64, y: i64| self.cost(x, y).filter(|&c| c < INSCRIBED).map(f64::from);
        let Some(ck) = traversable(x, y) else { return };
        for (dx, dy, diagonal) in MOVES {
            let Some(cn) = traversable(x + dx, y + dy) else {
                continue;
            };
            if diagonal && (traversable(x + dx, y).is_none() || traversable(x, y + dy).is_none()) {
                continue;
            }
            let len = if diagonal {
                std::f64::consts::SQRT_2
            } else {
                1.0
            } * self.resolution;
            f(((y + dy) * w + x + dx) as usize, len, 0.5 * len * (ck + cn));
        }
    }

    /// The world centre of bottom-up cell `k` (`k = cy·width + cx`).
    pub fn grid_centre(&self, k: usize) -> Point {
        let (x, y) = (k % self.width, k / self.width);
        Point::new(
            self.origin[0] + (x as f64 + 0.5) * self.resolution,
            self.origin[1] + (y as f64 + 0.5) * self.resolution,
        )
    }

    /// The bottom-up index of the cell holding `p` (see [`cost_at`](Self::cost_at)), `None`
    /// outside the map.
    pub fn grid_cell(&self, p: Point) -> Option<usize> {
        let u = (p.x - self.origin[0]) / self.resolution;
        let v = (p.y - self.origin[1]) / self.resolution;
        let cx = if u == self.width as f64 { u - 1.0 } else { u }.floor();
        let cy = if v == self.height as f64 { v - 1.0 } else { v }.floor();
        (cx >= 0.0 && cy >= 0.0 && cx < self.width as f64 && cy < self.height as f64)
            .then(|| cy as usize * self.width + cx as usize)
    }

    /// The cells of [`INSCRIBED`] cost and above: not traversable, obstacles for collision
    /// (row-major, row 0 the top row, like [`OccupancyGrid::cells`]).
    pub fn obstacle_mask(&self) -> Vec<bool> {
        self.cells.iter().map(|&c| c >= INSCRIBED).collect()
    }

    /// The occupancy grid of the cells that are not traversable ([`INSCRIBED`] and above, as
    /// [`obstacle_mask`](Self::obstacle_mask)), at this cost map's resolution and origin.
    pub fn obstacle_grid(&self) -> OccupancyGrid {
        OccupancyGrid::from_checked_parts(
            self.width,
            self.height,
            self.obstacle_mask(),
            self.resolution,
            self.origin,
        )
    }

    /// Checks that this cost map has as many columns and rows as `grid`, the map it goes
    /// with; `path` names the cost map in the error, [`MapError::CostMapSize`]. The
    /// placement (resolution, origin) is not compared.
    pub fn check_same_size(
        &self,
        grid: &OccupancyGrid,
        path: impl AsRef<Path>,
    ) -> Result<(), MapError> {
        if (self.width, self.height) == (grid.width(), grid.height()) {
            return Ok(());
        }
        Err(MapError::CostMapSize {
            path: path.as_ref().to_path_buf(),
            width: self.width,
            height: self.height,
            map_width: grid.width(),
            map_height: grid.height(),
        })
    }

    /// The exact line integral of the cell cost along segment `ab` (cost × world length):
    /// per cell crossed, the length inside it times its cost; a piece along a cell edge
    /// takes the mean of the two cells beside it (on the map's edge the one inside). The
    /// part outside the map counts nothing.
    pub fn segment_integral(&self, a: Point, b: Point) -> f64 {
        let len = (b - a).norm();
        if len == 0.0 || !len.is_finite() {
            return 0.0;
        }
        let res = self.resolution;
        let (au, av) = ((a.x - self.origin[0]) / res, (a.y - self.origin[1]) / res);
        let (bu, bv) = ((b.x - self.origin[0]) / res, (b.y - self.origin[1]) / res);
        let (du, dv) = (bu - au, bv - av);
        // The parameters where the segment crosses a grid line, from both families of
        // lines merged in increasing order; one piece per gap between them.
        let mut columns = LineCrossings::new(au, du, self.width);
        let mut rows = LineCrossings::new(av, dv, self.height);
        let mut sum = 0.0;
        let mut t0 = 0.0;
        loop {
            let t1 = columns.next.min(rows.next).min(1.0);
            if t1 > t0 {
                let t = 0.5 * (t0 + t1);
                let (u, v) = (au + t * du, av + t * dv);
                sum += (t1 - t0) * self.piece_cost(u, v, du == 0.0, dv == 0.0);
            }
            if t1 >= 1.0 {
                break;
            }
            columns.pass(t1);
            rows.pass(t1);
            t0 = t1;
        }
        sum * len
    }

    /// The cost of the piece whose midpoint is `(u, v)` (cell units): its cell's, or on a
    /// grid line it runs along, the mean of the cells on both sides (the inside one alone
    /// on the map's edge); 0 outside the map.
    fn piece_cost(&self, u: f64, v: f64, vertical: bool, horizontal: bool) -> f64 {
        let (cx, cy) = (floor(u), floor(v));
        let get = |x: i64, y: i64| self.cost(x, y).map(f64::from);
        let mean = |a: Option<f64>, b: Option<f64>| match (a, b) {
            (Some(a), Some(b)) => 0.5 * (a + b),
            (Some(a), None) | (None, Some(a)) => a,
            (None, None) => 0.0,
        };
        if vertical && u == cx as f64 {
            return mean(get(cx - 1, cy), get(cx, cy));
        }
        if horizontal && v == cy as f64 {
            return mean(get(cx, cy - 1), get(cx, cy));
        }
        get(cx, cy).unwrap_or(0.0)
    }

    /// [`segment_integral`](Self::segment_integral) summed over a polyline's segments.
    pub fn polyline_integral(&self, points: &[Point]) -> f64 {
        points
            .windows(2)
            .map(|w| self.segment_integral(w[0], w[1]))
            .sum()
    }
}

/// `x.floor()` as an integer, for finite `x` within `i64`'s range (saturating beyond it),
/// without the library call `floor` is on targets without SSE4.1.
#[inline]
fn floor(x: f64) -> i64 {
    let k = x as i64;
    if (k as f64) > x {
        k - 1
    } else {
        k
    }
}

/// The crossings of a segment `o + t·d` (`t` in `[0, 1]`, cell units along one axis) with
/// the grid lines `0..=n` of that axis, strictly inside `(0, 1)`, in increasing `t`.
struct LineCrossings {
    /// The next crossing's parameter (infinite past the last).
    next: f64,
    o: f64,
    d: f64,
    /// The grid line of `next`, and the last to visit, stepping by `step`.
    k: i64,
    end: i64,
    step: i64,
}

impl LineCrossings {
    /// The crossings of `o + t·d` with the lines `0..=n` (none when `d == 0` or the
    /// segment's span along the axis meets none of them).
    fn new(o: f64, d: f64, n: usize) -> Self {
        let (lo, hi) = (o.min(o + d), o.max(o + d));
        // `lo.floor().max(0)` and `hi.ceil().min(n)`, clamped first so that the casts
        // are exact.
        let first = floor(lo.max(0.0));
        let last = -floor(-hi.min(n as f64));
        let (k, end, step) = if d > 0.0 {
            (first, last, 1)
        } else {
            (last, first, -1)
        };
        let mut c = LineCrossings {
            next: f64::INFINITY,
            o,
            d,
            k: k - step,
            end,
            step,
        };
        if d != 0.0 && first <= last {
            c.advance();
        }
        c
    }

    /// Moves `next` to the following line whose parameter is inside `(0, 1)`.
    fn advance(&mut self) {
        while self.k != self.end {
            self.k += self.step;
            let t = (self.k as f64 - self.o) / self.d;
            if t > 0.0 && t < 1.0 {
                self.next = t;
                return;
            }
        }
        self.next = f64::INFINITY;
    }

    /// Moves past the crossings at parameter `t` or before.
    fn pass(&mut self, t: f64) {
        while self.next <= t {
            self.advance();
        }
    }
}

/// The size and cells of an 8-bit grey image (pixel value = cost) from its bytes; any other
/// image is [`MapError::BadCostMap`] naming the file `path` (and `yaml`, the cost map YAML
/// file that names it, if any).
fn grey_cells(
    bytes: &[u8],
    path: &Path,
    yaml: Option<&Path>,
) -> Result<(usize, usize, Vec<u8>), MapError> {
    let bad = |this_one: String| MapError::BadCostMap {
        path: path.to_path_buf(),
        reason: format!(
            "a cost map is an 8-bit grey image (pixel value = cost), this one is {this_one}{}",
            yaml.map_or_else(String::new, |y| format!(
                " (the image of cost map YAML {})",
                y.display()
            ))
        ),
    };
    // The decoder would rescale the values of a PGM of another maxval.
    if let Some(maxval) = pnm_maxval(bytes).filter(|&m| m != 255) {
        return Err(bad(format!(
            "a PGM of maxval {maxval} (8-bit is maxval 255)"
        )));
    }
    let img = decode_image(bytes, path)?;
    if img.color() != image::ColorType::L8 {
        return Err(bad(colour_name(img.color())));
    }
    let (w, h) = (img.width() as usize, img.height() as usize);
    Ok((w, h, img.into_luma8().into_raw()))
}

/// An image's pixel type in words, e.g. `16-bit grey (L16)`.
fn colour_name(c: image::ColorType) -> String {
    use image::ColorType as C;
    let words = match c {
        C::L8 => "8-bit grey",
        C::L16 => "16-bit grey",
        C::La8 => "8-bit grey with alpha",
        C::La16 => "16-bit grey with alpha",
        C::Rgb8 => "8-bit colour",
        C::Rgba8 => "8-bit colour with alpha",
        C::Rgb16 => "16-bit colour",
        C::Rgba16 => "16-bit colour with alpha",
        C::Rgb32F => "32-bit float colour",
        C::Rgba32F => "32-bit float colour with alpha",
        _ => "an unusual pixel type",
    };
    format!("{words} ({c:?})")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 3 x 3 cost map, rows top first.
    fn three(rows: [[u8; 3]; 3]) -> CostMap {
        CostMap::new(3, 3, rows.concat(), 1.0, [0.0, 0.0]).unwrap()
    }

    #[test]
    fn integrals_by_hand_on_three_by_three() {
        // Bottom row (y in [0, 1]) 10 20 30, middle 40 50 60, top 70 80 90.
        let m = three([[70, 80, 90], [40, 50, 60], [10, 20, 30]]);
        let p = Point::new;
        // Across the middle row: 40 + 50 + 60.
        assert_eq!(m.segment_integral(p(0.0, 1.5), p(3.0, 1.5)), 150.0);
        // Half of the bottom-left cell and all of the next: 0.5·10 + 20.
        assert_eq!(m.segment_integral(p(0.5, 0.5), p(2.0, 0.5)), 25.0);
        // Along the line y = 1 between the bottom and middle rows: means 25, 35, 45.
        assert_eq!(m.segment_integral(p(0.0, 1.0), p(3.0, 1.0)), 105.0);
        // Along the map's bottom edge: the inside cells alone.
        assert_eq!(m.segment_integral(p(0.0, 0.0), p(3.0, 0.0)), 60.0);
        // Along x = 2, the middle of cells' shared edges: means of 20|30, 50|60, 80|90.
        assert_eq!(
            m.segment_integral(p(2.0, 0.0), p(2.0, 3.0)),
            25.0 + 55.0 + 85.0
        );
        // The diagonal through the vertices: √2 in each of 10, 50, 90.
        let d = m.segment_integral(p(0.0, 0.0), p(3.0, 3.0));
        assert!((d - 150.0 * 2f64.sqrt()).abs() < 1e-12, "{d}");
        // Reversed, the same; outside the map, nothing.
        assert_eq!(m.segment_integral(p(3.0, 1.5), p(0.0, 1.5)), 150.0);
        assert_eq!(m.segment_integral(p(-2.0, 1.5), p(0.0, 1.5)), 0.0);
        assert_eq!(m.segment_integral(p(-1.0, 1.5), p(1.0, 1.5)), 40.0);
        // A slope: from (0, 0.5) to (3, 2): in cell (0,0) for x < 1 (y 0.5..1), ...
        // y = 0.5 + x/2: cells (0,0) x 0..1, (1,1) x 1..2... crosses y = 1 at x = 1,
        // y = 1.5 at x = 2, so (0,0) [0,1], (1,1) [1,2], (2,1) [2,3]; each √1.25 long.
        let s = m.segment_integral(p(0.0, 0.5), p(3.0, 2.0));
        assert!(
            (s - (10.0 + 50.0 + 60.0) * 1.25f64.sqrt()).abs() < 1e-12,
            "{s}"
        );
        assert_eq!(
            m.polyline_integral(&[p(0.0, 1.5), p(3.0, 1.5), p(3.0, 1.5)]),
            150.0
        );
    }

    #[test]
    fn nav2_inflation_by_its_formula() {
        let i = Inflation {
            robot_radius: 1.0,
            inflation_radius: 3.0,
            cost_scaling_factor: 0.5,
        };
        assert_eq!(i.cost(0.0), LETHAL);
        assert_eq!(i.cost(0.5), INSCRIBED);
        assert_eq!(i.cost(1.0), INSCRIBED);
        // 252·e^(−0.5·1) = 152.84 -> 152; at 3: 252·e^(−1) = 92.7 -> 92.
        assert_eq!(i.cost(2.0), 152);
        assert_eq!(i.cost(3.0), 92);
        assert_eq!(i.cost(3.0001), 0);
        assert!(i.check().is_ok());
        let bad = |f: fn(&mut Inflation)| {
            let mut j = i;
            f(&mut j);
            j.check().unwrap_err().to_string()
        };
        assert!(bad(|j| j.robot_radius = -1.0).contains("robot_radius"));
        assert!(bad(|j| j.cost_scaling_factor = f64::NAN).contains("cost_scaling_factor"));
        assert!(bad(|j| j.inflation_radius = 0.5).contains("at least robot_radius"));
    }

    #[test]
    fn costs_at_points_and_the_obstacle_mask() {
        let m = three([[70, 80, 255], [40, 253, 60], [10, 20, 254]]);
        assert_eq!(m.cost_at(Point::new(0.5, 0.5)), Some(10));
        assert_eq!(m.cost_at(Point::new(3.0, 3.0)), Some(255));
        assert_eq!(m.cost_at(Point::new(1.0, 1.0)), Some(253));
        assert_eq!(m.cost_at(Point::new(-0.1, 1.0)), None);
        assert_eq!(
            m.obstacle_mask(),
            vec![false, false, true, false, true, false, false, false, true]
        );
    }
}
