//! Guide paths: cheap start→goal routes in distinct corridors, which the colony then bends.
//!
//! A straight start→goal line cut by perpendiculars cannot express a route that winds
//! through doors or round a city block. The guided encoding therefore starts from
//! *guides*, found by two cheap searches that never call the exact front solver:
//!
//! * the **shortest guide**: the shortest collision-free route at clearance 0, from the
//!   reduced visibility graph of the obstacles' convex corners ([`VisibilityGraph`]); it
//!   touches the obstacles, so its safety is 0;
//! * **clearance guides**: on a lattice of clearances (an exact Euclidean distance
//!   transform of the occupancy grid, min-pooled into blocks only beyond 4,096 cells a side), the widest
//!   (maximin) route gives the largest clearance `B` any lattice route has; then for
//!   clearance thresholds `c_k = B·k/K` an 8-connected A* over the cells with clearance at
//!   least `c_k` gives one route per threshold, string-pulled with exact segment tests
//!   while keeping clearance `c_k`. Thresholds separate corridors by width, so the guides
//!   lie in distinct homotopy classes where the map has them (a narrow short-cut, a wide
//!   avenue).
//!
//! Guides that run within a few cells of an earlier one are dropped. The colony then does
//! the multi-objective work: the guides are its starting points, not its answer.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use rayon::prelude::*;

use imoabc_geometry::distance::squared_edt;
use imoabc_geometry::{ObstacleMap, Point};

use crate::roadmap::VisibilityGraph;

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

/// Largest raster side that also gets the lattice of cell corners.
const MAX_CORNER_LATTICE_SIDE: usize = 256;

/// Clearance levels at which the shortest guide's corridor is inflated.
const INFLATE_LEVELS: usize = 12;

/// Bisection steps for the largest inflation of the widest guide.
const INFLATE_BISECTIONS: usize = 6;

/// Most points a guide may have, or twice the shortest guide's when that is more (a
/// perfect maze's routes turn hundreds of times, a point per turn); a longer one is
/// string-pulled at a slightly lower clearance, and dropped if it stays too long (every
/// guide sets the encoding's dimension). On `maps/real/narrow-maze.png` (1-wide
/// corridors) the shortest guide has 330 points and the only safe one, through the
/// corridors' middles, 374: a fixed 256 left the front at safety 0.
const MAX_GUIDE_POINTS: usize = 256;

/// A guide is the top of its corridor when the next safer guide is this much longer
/// (relative): the front's knee, where routes switch to a longer corridor.
const KNEE_LENGTH_JUMP: f64 = 0.01;

/// At most this many corridor tops are inflated (those with the largest length jumps).
const MAX_KNEES: usize = 4;

/// Side of the lattice sampled on polygon maps (which have no occupancy grid).
const POLYGON_LATTICE_SIDE: usize = 160;

/// A lattice of cells over the map box, each with an estimate of the clearance of its
/// centre (0 for cells that hold an obstacle): on raster maps the distance to the nearest
/// obstacle cell's centre less half a cell, which is never below the exact clearance and
/// at most 0.21 cells above it.
pub(crate) struct ClearanceLattice {
    w: usize,
    h: usize,
    /// World size of one lattice cell.
    cell: f64,
    origin: Point,
    /// Clearance lower bound per cell, bottom-up rows (`cy * w + cx`).
    clear: Vec<f64>,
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
    fn pooled(&self, block: usize) -> Self {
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
    fn for_search(self, start: Point, goal: Point) -> (Self, f64) {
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

    fn cell_of(&self, p: Point) -> usize {
        let cx = (((p.x - self.origin.x) / self.cell).floor().max(0.0) as usize).min(self.w - 1);
        let cy = (((p.y - self.origin.y) / self.cell).floor().max(0.0) as usize).min(self.h - 1);
        cy * self.w + cx
    }

    fn centre(&self, k: usize) -> Point {
        let (cx, cy) = (k % self.w, k / self.w);
        Point::new(
            self.origin.x + (cx as f64 + 0.5) * self.cell,
            self.origin.y + (cy as f64 + 0.5) * self.cell,
        )
    }

    /// The 8 neighbours of cell `k` with their step lengths (in cells) and the smallest
    /// clearance of the cells the step passes (the neighbour, and for a diagonal step both
    /// orthogonal cells too); `ok` must hold for all of them.
    fn neighbours(
        &self,
        k: usize,
        ok: impl Fn(usize) -> bool,
        mut visit: impl FnMut(usize, f64, f64),
    ) {
        let (cx, cy) = ((k % self.w) as i64, (k / self.w) as i64);
        let at = |x: i64, y: i64| -> Option<usize> {
            (x >= 0 && y >= 0 && x < self.w as i64 && y < self.h as i64)
                .then(|| y as usize * self.w + x as usize)
        };
        for (dx, dy) in [(1, 0), (-1, 0), (0, 1), (0, -1)] {
            if let Some(n) = at(cx + dx, cy + dy) {
                if ok(n) {
                    visit(n, 1.0, self.clear[n]);
                }
            }
        }
        for (dx, dy) in [(1, 1), (1, -1), (-1, 1), (-1, -1)] {
            let (Some(n), Some(a), Some(b)) =
                (at(cx + dx, cy + dy), at(cx + dx, cy), at(cx, cy + dy))
            else {
                continue;
            };
            if ok(n) && ok(a) && ok(b) {
                let gate = self.clear[n].min(self.clear[a]).min(self.clear[b]);
                visit(n, std::f64::consts::SQRT_2, gate);
            }
        }
    }

    /// The lattice clearance of a route of [`route`](Self::route): the least clearance of
    /// its cells and of the orthogonal cells its diagonal steps pass, not counting its
    /// first and last cells (which `route` admits at any clearance).
    fn route_clearance(&self, cells: &[usize]) -> f64 {
        let inner = cells.len().saturating_sub(1);
        let mut least = f64::INFINITY;
        for (i, w) in cells.windows(2).enumerate() {
            let (a, b) = (w[0], w[1]);
            if i + 1 < inner {
                least = least.min(self.clear[b]);
            }
            let (ax, ay, bx, by) = (a % self.w, a / self.w, b % self.w, b / self.w);
            if ax != bx && ay != by {
                least = least
                    .min(self.clear[ay * self.w + bx])
                    .min(self.clear[by * self.w + ax]);
            }
        }
        least
    }

    /// The largest `c` such that some 8-connected lattice route from `s` to `g` keeps every
    /// cell's clearance at least `c` (maximin Dijkstra); `None` when `s` and `g` are not
    /// connected through cells of positive clearance.
    fn bottleneck(&self, s: usize, g: usize) -> Option<f64> {
        let mut best = vec![-1.0f64; self.clear.len()];
        let mut heap = BinaryHeap::new();
        best[s] = self.clear[s];
        heap.push(Key(self.clear[s], s));
        let clear = &self.clear;
        while let Some(Key(b, k)) = heap.pop() {
            if b < best[k] {
                continue;
            }
            if k == g {
                return (b > 0.0).then_some(b);
            }
            self.neighbours(
                k,
                |n| clear[n] > 0.0,
                |n, _, gate| {
                    let nb = b.min(gate);
                    if nb > best[n] {
                        best[n] = nb;
                        heap.push(Key(nb, n));
                    }
                },
            );
        }
        None
    }

    /// [`bottleneck`](Self::bottleneck) between the cells of two world points, 0 when
    /// they are not connected.
    fn bottleneck_between(&self, start: Point, goal: Point) -> f64 {
        self.bottleneck(self.cell_of(start), self.cell_of(goal))
            .unwrap_or(0.0)
    }

    /// The shortest 8-connected lattice route from `s` to `g` through cells of clearance at
    /// least `c` (A* with the octile distance, exact for 8-connected steps, as heuristic;
    /// ties go to the deeper node), as cell indices.
    fn route(&self, s: usize, g: usize, c: f64) -> Option<Vec<usize>> {
        let n = self.clear.len();
        let mut dist = vec![f64::INFINITY; n];
        let mut parent = vec![usize::MAX; n];
        let (gx, gy) = ((g % self.w) as f64, (g / self.w) as f64);
        let h = |k: usize| {
            let dx = ((k % self.w) as f64 - gx).abs();
            let dy = ((k / self.w) as f64 - gy).abs();
            dx.max(dy) + (std::f64::consts::SQRT_2 - 1.0) * dx.min(dy)
        };
        let mut heap = BinaryHeap::new();
        dist[s] = 0.0;
        heap.push(AStarKey {
            f: h(s),
            g: 0.0,
            cell: s,
        });
        let ok = |k: usize| self.clear[k] >= c || k == s || k == g;
        while let Some(AStarKey { f, cell: k, .. }) = heap.pop() {
            if k == g {
                let mut path = vec![g];
                let mut at = g;
                while at != s {
                    at = parent[at];
                    path.push(at);
                }
                path.reverse();
                return Some(path);
            }
            let dk = dist[k];
            if f > dk + h(k) + 1e-9 {
                continue;
            }
            self.neighbours(k, ok, |m, step, _| {
                let d = dk + step;
                if d < dist[m] {
                    dist[m] = d;
                    parent[m] = k;
                    heap.push(AStarKey {
                        f: d + h(m),
                        g: d,
                        cell: m,
                    });
                }
            });
        }
        None
    }
}

/// An A* open-list entry: the smallest `f` first, then the largest `g` (the deeper node),
/// then the smaller cell index, so the search is deterministic.
#[derive(PartialEq)]
struct AStarKey {
    f: f64,
    g: f64,
    cell: usize,
}
impl Eq for AStarKey {}
impl Ord for AStarKey {
    fn cmp(&self, o: &Self) -> Ordering {
        o.f.total_cmp(&self.f)
            .then_with(|| self.g.total_cmp(&o.g))
            .then_with(|| o.cell.cmp(&self.cell))
    }
}
impl PartialOrd for AStarKey {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

/// A max-heap key on an `f64` (total order) with a cell index as tie-break.
#[derive(PartialEq)]
struct Key(f64, usize);
impl Eq for Key {}
impl Ord for Key {
    fn cmp(&self, o: &Self) -> Ordering {
        self.0.total_cmp(&o.0).then_with(|| o.1.cmp(&self.1))
    }
}
impl PartialOrd for Key {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

/// Greedy string pulling: from each kept point, jump to the farthest later point the
/// segment to which is usable at clearance `c` (found by doubling, then bisection), so
/// the route keeps its corridor but loses the lattice's staircase.
pub(crate) fn pull(map: &ObstacleMap, pts: &[Point], c: f64) -> Vec<Point> {
    let mut out = vec![pts[0]];
    let mut i = 0;
    let last = pts.len() - 1;
    while i < last {
        // Doubling: the farthest j = i + 2^m with a usable segment.
        let mut good = i + 1;
        let mut step = 1;
        while good < last {
            let j = (i + 2 * step).min(last);
            if super::polish::keeps(map, pts[i], pts[j], c) {
                good = j;
                step *= 2;
            } else {
                break;
            }
        }
        // Bisection between the last usable and the first unusable jump (the doubling
        // stopped at it, or reached the last point).
        let mut bad = (i + 2 * step).min(last);
        while bad > good + 1 {
            let mid = (good + bad) / 2;
            if super::polish::keeps(map, pts[i], pts[mid], c) {
                good = mid;
            } else {
                bad = mid;
            }
        }
        out.push(pts[good]);
        i = good;
    }
    out
}

/// The largest distance from any vertex of `a` to the polyline `b` (one side of the
/// Hausdorff distance, on vertices).
fn vertex_distance(a: &[Point], b: &[Point]) -> f64 {
    a.iter()
        .map(|p| {
            b.windows(2)
                .map(|w| {
                    let d = w[1] - w[0];
                    let dd = d.norm_squared();
                    let t = if dd > 0.0 {
                        ((p - w[0]).dot(&d) / dd).clamp(0.0, 1.0)
                    } else {
                        0.0
                    };
                    (w[0] + d * t - p).norm()
                })
                .fold(f64::INFINITY, f64::min)
        })
        .fold(0.0, f64::max)
}

/// One guide: a polyline from start to goal and the clearance it was built for.
#[derive(Clone, Debug, PartialEq)]
pub struct Guide {
    /// Start, bends, goal (world coordinates).
    pub points: Vec<Point>,
    /// The clearance the guide keeps (0 for the shortest guide).
    pub clearance: f64,
}

/// The guides of a start–goal pair, and the largest clearance a lattice route has.
#[derive(Clone, Debug, PartialEq)]
pub struct Guides {
    /// The guides, shortest first; empty when no collision-free route was found.
    pub guides: Vec<Guide>,
    /// The lattice bottleneck clearance `B` (0 when only clearance-0 routes exist).
    pub bottleneck: f64,
}

/// Finds up to `1 + levels` guides from `start` to `goal` (both checked by the caller):
/// the shortest guide, then clearance guides at `levels` thresholds (see the module docs).
pub fn find_guides(
    graph: &VisibilityGraph<'_>,
    start: Point,
    goal: Point,
    levels: usize,
) -> Guides {
    let map = graph.map();
    let mut guides: Vec<Guide> = Vec::new();
    if let Some(points) = graph.shortest_path(start, goal) {
        guides.push(Guide {
            points,
            clearance: 0.0,
        });
    }
    // The map's own cells, and on raster maps up to `MAX_LATTICE_SIDE` cells a side also
    // their corners: a corridor an odd number of cells wide has its middle on a cell
    // centre, one an even number wide on a corner. (A lattice of half cells resolves both
    // too, at four times the cells; measured on the bundled maps, the corners give the
    // better fronts as well: hypervolume 0.956-0.985 -> 0.987-0.9995 of the exact front.)
    let side = map
        .occupancy()
        .map_or(usize::MAX, |g| g.width().max(g.height()));
    let (cells, cells_bottleneck) = ClearanceLattice::new(map).for_search(start, goal);
    let mut lattices = vec![cells];
    let mut bottlenecks = vec![cells_bottleneck];
    if side <= MAX_CORNER_LATTICE_SIDE {
        if let Some(corners) = ClearanceLattice::corners(map) {
            bottlenecks.push(corners.bottleneck_between(start, goal));
            lattices.push(corners);
        }
    }
    let bottleneck = bottlenecks.iter().copied().fold(0.0, f64::max);
    let end_clearance = end_clearance(map, start, goal);
    // The shortest guide's corridor and each lattice's candidates are independent work
    // (only the dropping of near-duplicates below depends on the guides before), so they
    // run in parallel and are then taken in the fixed order: the same guides on any
    // number of threads.
    let shortest = guides.first().map(|g| g.points.clone());
    let (corridor, per_lattice) = rayon::join(
        || {
            shortest.map_or_else(Vec::new, |s| {
                shortest_corridor(map, &s, end_clearance.min(bottleneck), end_clearance)
            })
        },
        || {
            lattices
                .par_iter()
                .zip(&bottlenecks)
                .map(|(lattice, &b)| lattice_candidates(map, lattice, b, start, goal, levels))
                .collect::<Vec<_>>()
        },
    );
    guides.extend(corridor);
    for (lattice, candidates) in lattices.iter().zip(per_lattice) {
        // A candidate near an earlier guide adds little, unless it is safer than every
        // guide so far: in 1-wide corridors the inflated guides stop short of the middle,
        // 0.5, which only the lattice route reaches.
        let tol = 0.5 * lattice.cell;
        let mut safest = guides.iter().map(|g| g.clearance).fold(0.0, f64::max);
        for candidate in candidates {
            if candidate.clearance <= safest
                && guides.iter().any(|o| {
                    vertex_distance(&candidate.points, &o.points)
                        .max(vertex_distance(&o.points, &candidate.points))
                        < tol
                })
            {
                continue;
            }
            safest = safest.max(candidate.clearance);
            guides.push(candidate);
        }
    }
    // Above the lattice's bottleneck (which diagonal streets and pooled blocks cost up to a
    // cell): inflate the widest guide's corridor as far as it goes (at most to the
    // endpoints' clearance), with guides evenly up to there.
    if let Some(top) = guides
        .iter()
        .max_by(|a, b| a.clearance.total_cmp(&b.clearance))
        .filter(|g| g.clearance > 0.0)
        .cloned()
    {
        guides.extend(inflate_to_top(map, &top, end_clearance, INFLATE_LEVELS / 2));
    }
    // The same for the top of every other corridor: sorted by clearance, a guide whose
    // next safer guide is much longer is the safest of its corridor that the lattice
    // found; the corridor's own widest route usually lies a little above it (the front's
    // knees, where a route leaves one corridor for a longer one).
    let mut by_clearance: Vec<(f64, f64, usize)> = guides
        .iter()
        .enumerate()
        .map(|(i, g)| (g.clearance, polyline_length(&g.points), i))
        .collect();
    by_clearance.sort_by(|a, b| a.0.total_cmp(&b.0).then(b.1.total_cmp(&a.1)));
    // Only the guides' own non-dominated set: from the safest down, each shorter than
    // every safer one.
    let mut front: Vec<(f64, f64, usize)> = Vec::new();
    for &(c, len, i) in by_clearance.iter().rev() {
        if front.last().is_none_or(|&(_, shortest, _)| len < shortest) {
            front.push((c, len, i));
        }
    }
    front.reverse();
    let mut knees: Vec<(f64, usize, f64)> = front
        .windows(2)
        .filter(|w| w[0].0 > 0.0 && w[1].1 > w[0].1 * (1.0 + KNEE_LENGTH_JUMP))
        .map(|w| (w[1].1 / w[0].1, w[0].2, w[1].0))
        .collect();
    // The largest jumps first, at most MAX_KNEES of them.
    knees.sort_by(|a, b| b.0.total_cmp(&a.0));
    knees.truncate(MAX_KNEES);
    // The bisection first looks below the next guide's clearance plus a lattice cell (the
    // top is usually there: else the lattice search at that threshold, whose cells are
    // less than a cell off, would have taken the shorter corridor); when the top reaches
    // that bound (pooled lattices are further off), it goes on up to the endpoints'.
    let coarsest = lattices.iter().map(|l| l.cell).fold(0.0, f64::max);
    let tops: Vec<Vec<Guide>> = knees
        .par_iter()
        .map(|&(_, i, next)| knee_tops(map, &guides[i], next + coarsest, end_clearance))
        .collect();
    guides.extend(tops.into_iter().flatten());
    let limit = MAX_GUIDE_POINTS.max(2 * guides.first().map_or(0, |g| g.points.len()));
    let mut guides = short_enough(map, guides, limit);
    // Shortest first, then by clearance.
    guides.sort_by(|a, b| a.clearance.total_cmp(&b.clearance));
    Guides { guides, bottleneck }
}

/// The top of a knee's corridor (see [`find_guides`]): `knee` inflated by bisection up to
/// `bound` (capped at `end_clearance`, the endpoints' clearance, above which no route
/// holds), and when it reaches 95 % of that bound, on up to `end_clearance` (the top lies
/// further above than the bound expected). Two levels per stage.
fn knee_tops(map: &ObstacleMap, knee: &Guide, bound: f64, end_clearance: f64) -> Vec<Guide> {
    let bound = end_clearance.min(bound);
    let mut tops = inflate_to_top(map, knee, bound, 2);
    if let Some(reached) = tops.last().filter(|t| t.clearance > 0.95 * bound).cloned() {
        tops.extend(inflate_to_top(map, &reached, end_clearance, 2));
    }
    tops
}

/// The guides with at most `max_points` points each (every guide sets the encoding's
/// dimension): a longer one is string-pulled at 0.97, else 0.9 of its clearance, and
/// dropped if it is still too long. The first guide, the shortest, is kept as it is.
fn short_enough(map: &ObstacleMap, guides: Vec<Guide>, max_points: usize) -> Vec<Guide> {
    let mut kept = Vec::with_capacity(guides.len());
    for (i, g) in guides.into_iter().enumerate() {
        if i == 0 || g.points.len() <= max_points {
            kept.push(g);
            continue;
        }
        let relaxed = [0.97, 0.9]
            .into_iter()
            .map(|f| (f * g.clearance, pull(map, &g.points, f * g.clearance)))
            .find(|(_, p)| p.len() <= max_points);
        if let Some((c, points)) = relaxed {
            kept.push(Guide {
                points,
                clearance: c,
            });
        }
    }
    kept
}

/// The shortest guide's own corridor at rising clearances (see `polish::inflate`), spaced
/// quadratically up to `top` (dense near 0, where corridors are narrow): the shortest routes
/// at small clearances, which the lattice's coarse thresholds miss. A level the shortest
/// route cannot be pushed to starts from the level below instead; the first level neither
/// reaches ends the list. When the corridor holds
/// at `top` (the lattice's bottleneck, a lower bound: pooled blocks lose up to a block's
/// half-diagonal), its own top may lie above, up to `end_clearance`, the endpoints'.
fn shortest_corridor(
    map: &ObstacleMap,
    shortest: &[Point],
    top: f64,
    end_clearance: f64,
) -> Vec<Guide> {
    let mut out: Vec<Guide> = Vec::new();
    for k in 1..=INFLATE_LEVELS {
        let c = top * (k as f64 / INFLATE_LEVELS as f64).powi(2);
        // From the shortest route, else (a long winding route the pushes do not settle)
        // from the level below, which is already most of the way there.
        let raise =
            |route: &[Point]| super::polish::inflate(map, route, c).map(|p| pull(map, &p, c));
        let Some(points) = raise(shortest).or_else(|| out.last().and_then(|g| raise(&g.points)))
        else {
            return out;
        };
        out.push(Guide {
            points,
            clearance: c,
        });
    }
    if top < end_clearance {
        if let Some(last) = out.last().filter(|g| g.clearance > 0.0).cloned() {
            out.extend(inflate_to_top(map, &last, end_clearance, 4));
        }
    }
    out
}

/// One lattice's candidate guides, from its highest threshold down (before near-duplicates
/// of other guides are dropped): the lattice route of each threshold `c_k = B·k/K`,
/// string-pulled at its threshold (or a little less, see below).
fn lattice_candidates(
    map: &ObstacleMap,
    lattice: &ClearanceLattice,
    bottleneck: f64,
    start: Point,
    goal: Point,
    levels: usize,
) -> Vec<Guide> {
    let mut out = Vec::new();
    if bottleneck <= 0.0 {
        return out;
    }
    let (s, g) = (lattice.cell_of(start), lattice.cell_of(goal));
    // The lattice route of each threshold, searched from the lowest up: the shortest
    // route at threshold `c` is also the shortest at every threshold up to its own
    // lattice clearance (the feasible sets only shrink, and it stays feasible), so those
    // levels share it without a search of their own.
    let mut routes: Vec<Option<std::rc::Rc<Vec<usize>>>> = Vec::with_capacity(levels);
    let mut covered = f64::NEG_INFINITY;
    for k in 1..=levels {
        let c = bottleneck * k as f64 / levels as f64;
        let shared = routes.last().cloned().flatten().filter(|_| c <= covered);
        let route = shared.or_else(|| {
            let cells = lattice.route(s, g, c)?;
            covered = lattice.route_clearance(&cells);
            Some(std::rc::Rc::new(cells))
        });
        routes.push(route);
    }
    // Then the guides from the highest threshold down (each is string-pulled at its own
    // clearance, so levels that share a lattice route still give distinct guides).
    for k in (1..=levels).rev() {
        let c = bottleneck * k as f64 / levels as f64;
        let Some(cells) = routes[k - 1].as_deref() else {
            continue;
        };
        let mut pts: Vec<Point> = Vec::with_capacity(cells.len() + 2);
        pts.push(start);
        pts.extend(
            cells
                .iter()
                .skip(1)
                .take(cells.len().saturating_sub(2))
                .map(|&k| lattice.centre(k)),
        );
        pts.push(goal);
        // The lattice's cell clearances are lower bounds; ask a little less of the
        // exact segments, and fall back to plain collision-freedom near start and goal.
        let keep = [c, 0.9 * c, 0.5 * c, 0.0]
            .into_iter()
            .map(|cc| (cc, pull(map, &pts, cc)))
            .find(|(cc, p)| {
                p.windows(2)
                    .all(|w| super::polish::keeps(map, w[0], w[1], *cc))
            });
        let Some((mut cc, mut points)) = keep else {
            continue;
        };
        // A lattice route that only holds a lower clearance exactly is pushed back up
        // to its threshold where its corridor allows.
        if cc < c {
            if let Some(p) = super::polish::inflate(map, &points, c) {
                points = pull(map, &p, c);
                cc = c;
            }
        }
        out.push(Guide {
            points,
            clearance: cc,
        });
    }
    out
}

/// The clearance of the nearer of `start` and `goal` to an obstacle: no route between
/// them keeps more.
fn end_clearance(map: &ObstacleMap, start: Point, goal: Point) -> f64 {
    map.segment_clearance(start, start)
        .distance
        .min(map.segment_clearance(goal, goal).distance)
}

/// The length of a polyline.
pub(crate) fn polyline_length(points: &[Point]) -> f64 {
    points.windows(2).map(|w| (w[1] - w[0]).norm()).sum()
}

/// Guides in `guide`'s corridor above its clearance: the largest clearance (at most `hi`)
/// to which [`polish::inflate`](super::polish::inflate) can push it, found by bisection,
/// and `levels − 1` more evenly between; empty when it cannot be raised at all.
fn inflate_to_top(map: &ObstacleMap, guide: &Guide, hi: f64, levels: usize) -> Vec<Guide> {
    let (mut lo, mut hi) = (guide.clearance, hi);
    let mut best: Option<(f64, Vec<Point>)> = None;
    for _ in 0..INFLATE_BISECTIONS {
        if hi <= lo * 1.01 {
            break;
        }
        let mid = 0.5 * (lo + hi);
        match super::polish::inflate(map, &guide.points, mid).map(|p| pull(map, &p, mid)) {
            Some(points) => {
                lo = mid;
                best = Some((mid, points));
            }
            None => hi = mid,
        }
    }
    let Some((cmax, points)) = best else {
        return Vec::new();
    };
    let mut out: Vec<Guide> = (1..levels)
        .filter_map(|j| {
            let c = guide.clearance + (cmax - guide.clearance) * j as f64 / levels as f64;
            let points = super::polish::inflate(map, &guide.points, c).map(|p| pull(map, &p, c))?;
            Some(Guide {
                points,
                clearance: c,
            })
        })
        .collect();
    out.push(Guide {
        points,
        clearance: cmax,
    });
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::polish::keeps;
    use crate::planner::test_maps::{perfect_maze, s_bend_ends, s_bend_map, s_bend_touching};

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

    /// A 30 × 20 map with a wall at column 10 and a door in rows 8..13 (5 cells, bottom-up),
    /// at resolution 0.5 from (1, -2).
    fn door_map(door: bool) -> ObstacleMap {
        let (w, h) = (30usize, 20usize);
        let mask: Vec<bool> = (0..w * h)
            .map(|i| {
                let (x, y) = (i % w, h - 1 - i / w);
                x == 10 && !(door && (8..13).contains(&y))
            })
            .collect();
        ObstacleMap::from_mask(w, h, &mask, 0.5, [1.0, -2.0]).unwrap()
    }

    /// A 600 x 300 map (pooled blocks of 3 cells) split by a wall at x = 300 with a door
    /// `door` cells wide in the middle.
    fn wide_map(door: usize) -> ObstacleMap {
        let (w, h) = (600usize, 300usize);
        let lo = 150 - door / 2;
        let mask: Vec<bool> = (0..w * h)
            .map(|i| {
                let (x, y) = (i % w, h - 1 - i / w);
                (300..303).contains(&x) && !(lo..lo + door).contains(&y)
            })
            .collect();
        ObstacleMap::from_mask(w, h, &mask, 1.0, [0.0, 0.0]).unwrap()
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

    #[test]
    fn the_bottleneck_is_the_clearance_of_the_door_and_none_without_one() {
        // The door's middle cell (row 10) is 3 cells from the wall cells of rows 7 and 13:
        // its lattice clearance is (3 - 0.5) cells = 1.25.
        let map = door_map(true);
        let lattice = ClearanceLattice::new(&map);
        let (s, g) = (
            lattice.cell_of(Point::new(2.0, 3.0)),
            lattice.cell_of(Point::new(15.0, 3.0)),
        );
        assert_eq!(lattice.clear[10 * 30 + 10], 1.25);
        assert_eq!(lattice.bottleneck(s, g), Some(1.25));
        // Between two cells on one side the whole box is open: the bottleneck is the
        // smaller clearance of the two ends' neighbourhoods, not the door's.
        let t = lattice.cell_of(Point::new(3.5, 3.0));
        assert!(lattice.bottleneck(s, t).unwrap() > 1.25);
        // From a cell of clearance 0 (a wall cell) no route has a positive clearance.
        let wall = 7 * 30 + 10;
        assert_eq!(lattice.clear[wall], 0.0);
        assert_eq!(lattice.bottleneck(wall, g), None);
        let closed = ClearanceLattice::new(&door_map(false));
        assert_eq!(closed.bottleneck(s, g), None);
    }

    /// The length in cells of a route of 8-connected steps on a lattice 30 cells wide.
    fn route_length(cells: &[usize]) -> f64 {
        let step = |a: usize, b: usize| {
            let (dx, dy) = ((a % 30).abs_diff(b % 30), (a / 30).abs_diff(b / 30));
            assert!(dx <= 1 && dy <= 1 && dx + dy > 0, "{a} -> {b} is no step");
            if dx + dy == 2 {
                std::f64::consts::SQRT_2
            } else {
                1.0
            }
        };
        cells.windows(2).map(|w| step(w[0], w[1])).sum()
    }

    #[test]
    fn lattice_routes_are_shortest_through_cells_of_the_threshold() {
        let map = door_map(true);
        let lattice = ClearanceLattice::new(&map);
        // On one side of the wall at threshold 0: the octile distance, 7 + 3(√2 - 1).
        let (a, b) = (2 * 30 + 1, 5 * 30 + 8);
        let r = lattice.route(a, b, 0.0).unwrap();
        assert_eq!((r[0], *r.last().unwrap()), (a, b));
        assert!((route_length(&r) - (7.0 + 3.0 * (std::f64::consts::SQRT_2 - 1.0))).abs() < 1e-12);
        // Through the door at its clearance: only its middle row is open at 1.25.
        let (s, g) = (10 * 30 + 2, 10 * 30 + 20);
        let through = lattice.route(s, g, 1.25).unwrap();
        assert_eq!(through, (2..=20).map(|x| 10 * 30 + x).collect::<Vec<_>>());
        assert_eq!(lattice.route_clearance(&through), 1.25);
        assert!(through[1..through.len() - 1]
            .iter()
            .all(|&k| lattice.clear[k] >= 1.25));
        // Above it there is no route; the ends themselves may be at any clearance.
        assert_eq!(lattice.route(s, g, 1.3), None);
        let blocked_end = 7 * 30 + 10; // a wall cell, row 7
        assert_eq!(lattice.clear[blocked_end], 0.0);
        // Its neighbours (beside the wall, 0.5 cells = 0.25) must still meet the threshold.
        assert!(lattice.route(s, blocked_end, 0.25).is_some());
        assert_eq!(lattice.route(s, blocked_end, 0.3), None);
    }

    /// Shortest 8-connected length from `s` to `g` through cells that `ok` admits (a
    /// diagonal step needs both orthogonal cells too), by a plain O(n²) Dijkstra.
    fn dijkstra(w: usize, h: usize, s: usize, g: usize, ok: impl Fn(usize) -> bool) -> f64 {
        dijkstra_from(w, h, s, ok)[g]
    }

    /// [`dijkstra`]'s lengths from `s` to every cell.
    fn dijkstra_from(w: usize, h: usize, s: usize, ok: impl Fn(usize) -> bool) -> Vec<f64> {
        let mut dist = vec![f64::INFINITY; w * h];
        let mut done = vec![false; w * h];
        dist[s] = 0.0;
        while let Some(k) = (0..w * h)
            .filter(|&k| !done[k] && dist[k].is_finite())
            .min_by(|&a, &b| dist[a].total_cmp(&dist[b]))
        {
            done[k] = true;
            let (x, y) = ((k % w) as i64, (k / w) as i64);
            for dx in -1i64..=1 {
                for dy in -1i64..=1 {
                    let (nx, ny) = (x + dx, y + dy);
                    if (dx, dy) == (0, 0) || nx < 0 || ny < 0 || nx >= w as i64 || ny >= h as i64 {
                        continue;
                    }
                    let cell = |x: i64, y: i64| y as usize * w + x as usize;
                    let n = cell(nx, ny);
                    let diagonal = dx != 0 && dy != 0;
                    if !ok(n) || (diagonal && !(ok(cell(nx, y)) && ok(cell(x, ny)))) {
                        continue;
                    }
                    let step = if diagonal {
                        std::f64::consts::SQRT_2
                    } else {
                        1.0
                    };
                    dist[n] = dist[n].min(dist[k] + step);
                }
            }
        }
        dist
    }

    #[test]
    fn lattice_routes_in_every_direction_match_a_plain_dijkstra() {
        // The door map, and a 30 × 20 map with a quarter of its cells blocked at random.
        for map in [door_map(true), random_map()] {
            routes_match_dijkstra(&ClearanceLattice::new(&map));
        }
    }

    /// Every route between 8 cells of a 30 × 20 lattice at 4 thresholds has the length
    /// of [`dijkstra`] (or none where it finds none) and the lattice clearance its cells
    /// give.
    fn routes_match_dijkstra(lattice: &ClearanceLattice) {
        let cells = [61, 158, 513, 567, 55, 312, 599, 0];
        for c in [0.0, 0.3, 0.75, 1.25] {
            for &s in &cells {
                for &g in &cells {
                    let ok = |k: usize| lattice.clear[k] >= c || k == s || k == g;
                    let expected = dijkstra(30, 20, s, g, ok);
                    let route = lattice.route(s, g, c);
                    let Some(route) = route else {
                        assert!(
                            expected.is_infinite(),
                            "{s} -> {g} at {c}: none, {expected}"
                        );
                        continue;
                    };
                    let length = route_length(&route);
                    assert!(
                        (length - expected).abs() < 1e-9,
                        "{s} -> {g} at {c}: {length} vs {expected}"
                    );
                    // Its lattice clearance: the inner cells and the corners its diagonal
                    // steps cut.
                    let mut least = f64::INFINITY;
                    for (i, w) in route.windows(2).enumerate() {
                        if i + 2 < route.len() {
                            least = least.min(lattice.clear[w[1]]);
                        }
                        let (a, b) = (w[0], w[1]);
                        if a % 30 != b % 30 && a / 30 != b / 30 {
                            least = least
                                .min(lattice.clear[(a / 30) * 30 + b % 30])
                                .min(lattice.clear[(b / 30) * 30 + a % 30]);
                        }
                    }
                    assert_eq!(lattice.route_clearance(&route), least);
                    if route.len() > 2 {
                        assert!(least >= c);
                    }
                }
            }
        }
    }

    /// A 30 × 20 map at resolution 0.5 from (1, −2) with a quarter of its cells blocked at
    /// random (a fixed generator).
    fn random_map() -> ObstacleMap {
        random_map_of(0x2545_f491_4f6c_dd1d, 4, 1)
    }

    /// A 30 × 20 map at resolution 0.5 from (1, −2) with about `blocked / out_of` of its
    /// cells blocked, drawn from `seed`.
    fn random_map_of(seed: u64, out_of: u64, blocked: u64) -> ObstacleMap {
        let mut state = seed;
        let mask: Vec<bool> = (0..600)
            .map(|_| {
                state = state
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                (state >> 33) % out_of < blocked
            })
            .collect();
        ObstacleMap::from_mask(30, 20, &mask, 0.5, [1.0, -2.0]).unwrap()
    }

    /// A 30 × 20 serpentine: walls at every fourth column with a gap at alternate ends,
    /// so that a route between the ends winds back and forth (a heuristic that
    /// overestimates walks into the dead ends first and settles for longer routes).
    fn serpentine_map() -> ObstacleMap {
        let (w, h) = (30usize, 20usize);
        let mask: Vec<bool> = (0..w * h)
            .map(|i| {
                let (x, y) = (i % w, h - 1 - i / w);
                x % 4 == 2 && if (x / 4) % 2 == 0 { y >= 3 } else { y < h - 3 }
            })
            .collect();
        ObstacleMap::from_mask(w, h, &mask, 0.5, [1.0, -2.0]).unwrap()
    }

    #[test]
    fn lattice_routes_to_every_cell_are_as_short_as_a_plain_dijkstra_finds() {
        // A serpentine and denser random maps, from 5 cells to every cell that meets the
        // threshold (0.1: the free cells; then cells 1 and 2 from the obstacles). The A*
        // heuristic must not overestimate: on random maps 1 (30 % blocked; 436 -> 57),
        // 2 and 3 (25 %; 536 -> 31, 124 -> 596), heuristics that overestimate by a little
        // (the octile diagonal factor √2 instead of √2 − 1, + instead of ·, or a
        // coordinate taken as index / w or % w) found routes longer by 0.59–2.6 cells.
        let mut maps = vec![serpentine_map()];
        for (seed, out_of, blocked) in [(1u64, 10, 3), (1, 4, 1), (6, 4, 1), (2, 20, 7)] {
            let seed = seed.wrapping_mul(0x9e37_79b9_7f4a_7c15);
            maps.push(random_map_of(seed, out_of, blocked));
        }
        let mut compared = 0;
        for map in &maps {
            let lattice = ClearanceLattice::new(map);
            for &s in &[0, 124, 436, 536, 599] {
                for c in [0.1, 0.3, 0.75] {
                    let ok = |k: usize| lattice.clear[k] >= c || k == s;
                    let expected = dijkstra_from(30, 20, s, ok);
                    for g in (0..600).filter(|&g| g != s && ok(g)) {
                        let found = lattice.route(s, g, c).map(|r| route_length(&r));
                        match found {
                            Some(length) => assert!(
                                (length - expected[g]).abs() < 1e-9,
                                "{s} -> {g} at {c}: {length} vs {}",
                                expected[g]
                            ),
                            None => assert!(expected[g].is_infinite(), "{s} -> {g} at {c}"),
                        }
                        compared += usize::from(expected[g].is_finite());
                    }
                }
            }
        }
        assert!(compared > 10_000, "only {compared} routes compared");
    }

    #[test]
    fn polyline_length_adds_the_segments() {
        let pts = [
            Point::new(1.0, -1.0),
            Point::new(4.0, 3.0),
            Point::new(4.0, 9.0),
        ];
        assert_eq!(polyline_length(&pts), 11.0);
        assert_eq!(polyline_length(&pts[..1]), 0.0);
    }

    #[test]
    fn vertex_distance_is_the_farthest_vertex_from_the_polyline() {
        let p = Point::new;
        let b = [p(-1.0, 1.0), p(1.0, 1.0), p(1.0, 6.0)];
        let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
        // (2, 3): 1 from the second segment (foot (1, 3), 2/5 along it), √5 from the
        // first one's end (1, 1).
        assert!(close(vertex_distance(&[p(2.0, 3.0)], &b), 1.0));
        // (0, 1.5): 0.5 from the first segment (foot (0, 1)), 1 from the second.
        assert!(close(vertex_distance(&[p(0.0, 1.5)], &b), 0.5));
        // (0, −2): 3 from the first segment (foot (0, 1)), √10 from the second's start.
        let a = [p(2.0, 3.0), p(0.0, 1.5), p(0.0, -2.0)];
        assert!(close(vertex_distance(&a, &b), 3.0));
        // A segment of length 0 is its point; no vertices are at distance 0.
        assert!(close(
            vertex_distance(&[p(8.0, 9.0)], &[p(5.0, 5.0), p(5.0, 5.0)]),
            5.0
        ));
        assert_eq!(vertex_distance(&[], &b), 0.0);
    }

    #[test]
    fn usable_segments_are_inside_the_box_free_and_keep_the_clearance() {
        // The door map's box is [1, 16] × [−2, 8]; its wall fills x ∈ [6, 6.5].
        let map = door_map(true);
        let (a, b) = (Point::new(2.0, 0.0), Point::new(4.0, 0.0));
        assert!(keeps(&map, a, b, 0.0) && keeps(&map, a, b, -1.0));
        // (2, 0) to (4, 0) is 2 from the wall and 2 from the box's bottom (not an
        // obstacle), but 1 from the box's left edge — which is no obstacle either.
        let exact = map.segment_clearance(a, b).distance;
        assert!(keeps(&map, a, b, exact) && !keeps(&map, a, b, exact + 1e-6));
        assert!(
            !keeps(&map, Point::new(0.5, 0.0), b, 0.0),
            "a start outside the box"
        );
        assert!(
            !keeps(&map, a, Point::new(4.0, 8.5), 0.0),
            "an end outside the box"
        );
        assert!(
            !keeps(&map, a, Point::new(10.0, 0.0), 0.0),
            "through the wall"
        );
    }

    /// What [`pull`] promises for `pts` (whose consecutive segments keep `c`): the ends
    /// are kept, the result is a subsequence whose segments keep `c`, and every jump is
    /// as far as the search can see: the point after the one it reaches is not usable
    /// from where it starts. Returns the number of points kept.
    fn assert_pulled(map: &ObstacleMap, pts: &[Point], c: f64) -> usize {
        let out = pull(map, pts, c);
        assert_eq!((out[0], out[out.len() - 1]), (pts[0], pts[pts.len() - 1]));
        let mut at = vec![0];
        for q in &out[1..] {
            let from = at[at.len() - 1] + 1;
            let k = (from..pts.len())
                .find(|&k| pts[k] == *q)
                .unwrap_or_else(|| panic!("{q} is not a later point of the route"));
            at.push(k);
        }
        let last = pts.len() - 1;
        for w in at.windows(2) {
            assert!(keeps(map, pts[w[0]], pts[w[1]], c), "{} -> {}", w[0], w[1]);
            if w[1] < last {
                assert!(
                    !keeps(map, pts[w[0]], pts[w[1] + 1], c),
                    "{} -> {} + 1",
                    w[0],
                    w[1]
                );
            }
        }
        out.len()
    }

    #[test]
    fn pulled_routes_keep_their_ends_their_clearance_and_jump_as_far_as_they_can() {
        // Collinear points in free space pull to their two ends.
        let map = door_map(true);
        let line: Vec<Point> = (0..13)
            .map(|k| Point::new(2.0 + 0.25 * k as f64, 0.0))
            .collect();
        assert_eq!(pull(&map, &line, 0.5), vec![line[0], line[12]]);
        // Points whose own segments do not keep the clearance (lattice centres may come a
        // little closer than their cells' estimate): the pull still ends, keeping each
        // next point, here through the wall at x ∈ [6, 6.5]: 4 reaches 6 (touching the
        // wall), 6 only its next point 7, across the wall.
        let through: Vec<Point> = (0..5).map(|k| Point::new(4.0 + k as f64, 0.0)).collect();
        assert_eq!(
            pull(&map, &through, 0.0),
            [through[0], through[2], through[3], through[4]]
        );
        // The bisection may end one short of the last point: from 0 the jumps to 2 and 4
        // are usable, the last point (8, 0) is behind the wall, and 6 is the farthest.
        let mut short: Vec<Point> = (0..7)
            .map(|k| Point::new(2.0 + 0.5 * k as f64, 0.0))
            .collect();
        short.push(Point::new(8.0, 0.0));
        assert_eq!(pull(&map, &short, 0.0), [short[0], short[6], short[7]]);
        // Lattice routes on the door map and a random map, at clearance 0 and at half
        // their threshold (where consecutive cells keep it).
        let mut checked = 0;
        for map in [door_map(true), random_map()] {
            let lattice = ClearanceLattice::new(&map);
            for (s, g) in [(61, 567), (158, 513), (0, 599), (55, 312), (29, 570)] {
                for t in [0.0, 0.3, 0.75] {
                    let Some(cells) = lattice.route(s, g, t) else {
                        continue;
                    };
                    let pts: Vec<Point> = cells.iter().map(|&k| lattice.centre(k)).collect();
                    for c in [0.0, 0.5 * t] {
                        if pts.windows(2).all(|w| keeps(&map, w[0], w[1], c)) {
                            let kept = assert_pulled(&map, &pts, c);
                            assert!(kept < pts.len() || pts.len() <= 2);
                            checked += 1;
                        }
                    }
                }
            }
        }
        assert!(checked >= 20, "only {checked} routes checked");
    }

    #[test]
    fn inflating_to_the_top_bisects_the_corridor_width() {
        // The S-bend is 4 wide: every clearance below 2 fits, none above (start and goal
        // are 2 from the walls). From clearance 0 and a ceiling of 10 the bisection tries
        // 5, 2.5 (too wide), 1.25, 1.875 (fit), 2.1875, 2.03125 (too wide): top 1.875, and
        // the levels below it at 1.875·j/3.
        let map = s_bend_map();
        let (start, goal) = s_bend_ends();
        let touching = Guide {
            points: s_bend_touching().to_vec(),
            clearance: 0.0,
        };
        let clearances = |guides: &[Guide]| guides.iter().map(|g| g.clearance).collect::<Vec<_>>();
        let tops = inflate_to_top(&map, &touching, 10.0, 3);
        assert_eq!(clearances(&tops), [0.625, 1.25, 1.875]);
        for g in &tops {
            assert_eq!((g.points[0], g.points[g.points.len() - 1]), (start, goal));
            assert!(map.polyline_clearance(&g.points).distance >= g.clearance);
        }
        // Below a ceiling of 1.5 everything fits: six halvings from (0, 1.5).
        let tops = inflate_to_top(&map, &touching, 1.5, 1);
        assert_eq!(clearances(&tops), [1.5 * (1.0 - 1.0 / 64.0)]);
        // From 1: 5.5, 3.25, 2.125 (too wide), 1.5625, 1.84375, 1.984375 (fit).
        let from_one = Guide {
            points: tops[0].points.clone(),
            clearance: 1.0,
        };
        let tops = inflate_to_top(&map, &from_one, 10.0, 4);
        let top = 1.984375;
        let expected: Vec<f64> = (1..=4)
            .map(|j| 1.0 + (top - 1.0) * j as f64 / 4.0)
            .collect();
        assert_eq!(clearances(&tops), expected);
        // Nothing above a guide already within 1 % of the ceiling, or at the top.
        let at_top = Guide {
            points: tops[3].points.clone(),
            clearance: top,
        };
        assert!(inflate_to_top(&map, &at_top, 1.99, 3).is_empty());
        let too_wide = Guide {
            clearance: 2.5,
            ..at_top
        };
        assert!(inflate_to_top(&map, &too_wide, 10.0, 3).is_empty());
    }

    /// On Moving AI's random-32-32-20 map, corner to corner, the shortest route cannot be
    /// pushed to the corridor's fifth level (0.087; its winding, cornered route makes the
    /// pushes stall), but each level's guide can be pushed to the next: the corridor goes
    /// on from the level below, up to the tenth (0.347), where the old rule stopped at the
    /// fourth (measured).
    #[test]
    fn the_shortest_corridor_goes_on_from_the_level_below() {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/maps/movingai/random-32-32-20.map"
        );
        let map = ObstacleMap::load(path).unwrap();
        let (start, goal) = (Point::new(2.5, 1.5), Point::new(31.5, 31.5));
        let graph = VisibilityGraph::new(&map);
        let shortest = graph.shortest_path(start, goal).unwrap();
        let top = 0.5;
        let level = |k: usize| top * (k as f64 / INFLATE_LEVELS as f64).powi(2);
        let direct = (1..=INFLATE_LEVELS)
            .take_while(|&k| super::super::polish::inflate(&map, &shortest, level(k)).is_some())
            .count();
        assert_eq!(direct, 4);
        let corridor = shortest_corridor(&map, &shortest, top, top);
        let c: Vec<f64> = corridor.iter().map(|g| g.clearance).collect();
        assert_eq!(c, (1..=10).map(level).collect::<Vec<_>>());
        assert_keep_their_clearances(&map, &corridor);
        // Each level from the shortest route where it can, else from the level below.
        for (k, g) in corridor.iter().enumerate() {
            let from = |r: &[Point]| {
                super::super::polish::inflate(&map, r, g.clearance)
                    .map(|p| pull(&map, &p, g.clearance))
            };
            let expected = from(&shortest).or_else(|| from(&corridor[k - 1].points));
            assert_eq!(expected.as_ref(), Some(&g.points), "level {}", k + 1);
        }
    }

    /// A perfect maze of 1-wide corridors, 60 × 30 cells (121 × 61): the shortest route
    /// turns at hundreds of corners, and the safe guide through the corridors' middles
    /// (clearance 0.5, the largest any route has) has more than `MAX_GUIDE_POINTS`
    /// points. It is kept (the limit is twice the shortest guide's points); with the fixed
    /// limit no guide above clearance 0 was left, and the front stopped at safety 0.
    #[test]
    fn a_mazes_safe_guide_is_kept_however_many_turns_it_has() {
        let map = perfect_maze(60, 30, 14);
        let (start, goal) = (Point::new(1.5, 1.5), Point::new(119.5, 59.5));
        let graph = VisibilityGraph::new(&map);
        let guides = find_guides(&graph, start, goal, 8).guides;
        let (shortest, safest) = (&guides[0], &guides[guides.len() - 1]);
        assert!(
            shortest.points.len() > MAX_GUIDE_POINTS / 2,
            "{}",
            shortest.points.len()
        );
        assert_eq!(safest.clearance, 0.5);
        assert!(
            safest.points.len() > MAX_GUIDE_POINTS,
            "{}",
            safest.points.len()
        );
        assert!(guides
            .iter()
            .all(|g| g.points.len() <= 2 * shortest.points.len()));
        assert_keep_their_clearances(&map, &guides);
    }

    #[test]
    fn the_shortest_corridor_is_inflated_at_quadratically_spaced_clearances() {
        let map = s_bend_map();
        let (start, goal) = s_bend_ends();
        let shortest = s_bend_touching();
        let clearances = |top: f64, end: f64| -> Vec<f64> {
            shortest_corridor(&map, &shortest, top, end)
                .iter()
                .map(|g| g.clearance)
                .collect()
        };
        let levels = |top: f64, n: usize| -> Vec<f64> {
            (1..=n)
                .map(|k| top * (k as f64 / INFLATE_LEVELS as f64).powi(2))
                .collect()
        };
        // Up to the lattice's 1.5, then up from there to the endpoints' 2: from (1.5, 2)
        // the bisection fits 1.75, 1.875, 1.9375, 1.96875, 1.984375 and stops within 1 %.
        let mut expected = levels(1.5, INFLATE_LEVELS);
        expected.extend((1..=4).map(|j| 1.5 + (1.984375 - 1.5) * j as f64 / 4.0));
        assert_eq!(clearances(1.5, 2.0), expected);
        // Without room above the top, the levels alone.
        assert_eq!(clearances(1.5, 1.5), levels(1.5, INFLATE_LEVELS));
        // A top above the corridor's width: the levels stop at the first that does not
        // fit (3·(10/12)² > 2), and there is nothing to go up to.
        assert_eq!(clearances(3.0, 2.0), levels(3.0, 9));
        for g in shortest_corridor(&map, &shortest, 1.5, 2.0) {
            assert_eq!((g.points[0], g.points[g.points.len() - 1]), (start, goal));
            assert!(map.polyline_clearance(&g.points).distance >= g.clearance);
        }
    }

    #[test]
    fn lattice_candidates_are_one_per_threshold_from_the_highest_down() {
        let map = s_bend_map();
        let (start, goal) = s_bend_ends();
        let lattice = ClearanceLattice::new(&map);
        // Cell centres in the 4-wide bands are at best 1.5 cells from a wall cell's centre
        // less half a cell: the lattice's bottleneck is 1.5.
        let b = lattice
            .bottleneck(lattice.cell_of(start), lattice.cell_of(goal))
            .unwrap();
        assert_eq!(b, 1.5);
        assert!(lattice_candidates(&map, &lattice, 0.0, start, goal, 3).is_empty());
        let candidates = lattice_candidates(&map, &lattice, b, start, goal, 3);
        let clearances: Vec<f64> = candidates.iter().map(|g| g.clearance).collect();
        assert_eq!(clearances, [1.5, 1.0, 0.5]);
        for g in &candidates {
            assert_eq!((g.points[0], g.points[g.points.len() - 1]), (start, goal));
            assert!(map.polyline_clearance(&g.points).distance >= g.clearance);
            // String-pulled: a handful of bends, not the lattice's staircase.
            assert!(g.points.len() <= 8, "{} points", g.points.len());
        }
    }

    /// An open 30 × 12 map at resolution 1 with one obstacle cell, `[x, x + 1] × [y, y + 1]`.
    fn pillar_map(x: usize, y: usize) -> ObstacleMap {
        let (w, h) = (30usize, 12usize);
        let mask: Vec<bool> = (0..w * h).map(|i| i == (h - 1 - y) * w + x).collect();
        ObstacleMap::from_mask(w, h, &mask, 1.0, [0.0, 0.0]).unwrap()
    }

    /// A lattice over the pillar map whose every cell claims a clearance of 100: it
    /// overstates what the map holds, the way pooled or sampled lattices may, so that
    /// only the exact segment test decides a candidate's clearance. Its cell centres lie
    /// on y = 5.5, the row the tests' starts and goals share.
    fn overstating_lattice() -> ClearanceLattice {
        let (w, h) = (30, 7);
        ClearanceLattice {
            w,
            h,
            cell: 1.0,
            origin: Point::new(0.0, 2.0),
            clear: vec![100.0; w * h],
        }
    }

    /// The fallbacks of a lattice candidate: when the exact segments do not keep the
    /// threshold `c`, the candidate keeps 0.9 c, else 0.5 c, and is pushed back up to `c`
    /// where its corridor allows. One level (`c` = the bottleneck = 2, or 1.6), by hand.
    #[test]
    fn lattice_candidates_fall_back_to_the_clearance_their_segments_keep() {
        let lattice = overstating_lattice();
        let only = |map: &ObstacleMap, start: Point, goal: Point, c: f64| {
            let mut candidates = lattice_candidates(map, &lattice, c, start, goal, 1);
            assert_eq!(candidates.len(), 1);
            let g = candidates.pop().unwrap();
            assert_eq!((g.points[0], g.points[g.points.len() - 1]), (start, goal));
            assert!(map.polyline_clearance(&g.points).distance >= g.clearance);
            g
        };
        // The pillar [2, 3] × [5, 6] is 1.9 from a start at (4.9, 5.5): no route from
        // there keeps 2, so there is nothing to push back up; 0.9 · 2 = 1.8 holds.
        let near_start = pillar_map(2, 5);
        let goal = Point::new(28.0, 5.5);
        let g = only(&near_start, Point::new(4.9, 5.5), goal, 2.0);
        assert_eq!(g.clearance, 0.9 * 2.0);
        // At 1.5 from the pillar, 1.8 fails too and 0.5 · 2 = 1 holds.
        let g = only(&near_start, Point::new(4.5, 5.5), goal, 2.0);
        assert_eq!(g.clearance, 0.5 * 2.0);
        // At 0.5, nothing but plain collision-freedom holds.
        let g = only(&near_start, Point::new(3.5, 5.5), goal, 2.0);
        assert_eq!(g.clearance, 0.0);
        // The pillar [14, 15] × [7, 8] is 1.5 from the straight route along y = 5.5 and the
        // ends are far from it: the route keeps 0.9 · 1.6 = 1.44, not 1.6, and open space
        // lets it be pushed round the pillar to 1.6.
        let mid_route = pillar_map(14, 7);
        let (start, goal) = (Point::new(2.0, 5.5), Point::new(28.0, 5.5));
        assert_eq!(mid_route.polyline_clearance(&[start, goal]).distance, 1.5);
        let g = only(&mid_route, start, goal, 1.6);
        assert_eq!(g.clearance, 1.6);
        assert!(g.points.len() > 2, "{:?}", g.points);
    }

    #[test]
    fn guides_start_with_the_shortest_route_and_keep_their_clearances() {
        let s_bend = s_bend_map();
        let (start, goal) = s_bend_ends();
        let random = random_map();
        // On the random map: the free cell centres nearest two opposite corners, and two
        // in the middle rows, each pair joined through the free cells.
        let free = free_centres(&random);
        let (first, last) = (free[0], free[free.len() - 1]);
        let (low, high) = (free[free.len() / 3], free[2 * free.len() / 3]);
        let cases = [
            (&s_bend, start, goal),
            (&random, first, last),
            (&random, high, low),
        ];
        for (map, start, goal) in cases {
            assert!(!map.point_in_obstacle(start) && !map.point_in_obstacle(goal));
            let graph = VisibilityGraph::new(map);
            let guides = find_guides(&graph, start, goal, 8);
            let shortest = graph.shortest_path(start, goal).unwrap();
            assert_eq!(guides.guides[0].points, shortest);
            assert_eq!(guides.guides[0].clearance, 0.0);
            assert!(guides.guides.len() > 3, "{} guides", guides.guides.len());
            let lattices = [
                ClearanceLattice::new(map),
                ClearanceLattice::corners(map).unwrap(),
            ];
            let bottleneck = lattices
                .iter()
                .map(|l| l.bottleneck_between(start, goal))
                .fold(0.0, f64::max);
            assert_eq!(guides.bottleneck, bottleneck);
            // No guide twice (a copy only adds a dimension to the encoding).
            for (i, g) in guides.guides.iter().enumerate() {
                assert!(!guides.guides[..i].contains(g), "{g:?} twice");
            }
            let mut previous = 0.0;
            for g in &guides.guides {
                assert!(g.clearance >= previous, "not sorted by clearance");
                previous = g.clearance;
                assert_eq!((g.points[0], g.points[g.points.len() - 1]), (start, goal));
                assert!(g.points.len() <= MAX_GUIDE_POINTS);
                assert!(map.polyline_clearance(&g.points).distance >= g.clearance);
            }
        }
        // The S-bend's guides reach its half-width, 2, the most any route has (the corner
        // lattice's bottleneck, exact there: its middle line).
        let graph = VisibilityGraph::new(&s_bend);
        let guides = find_guides(&graph, start, goal, 8);
        assert_eq!(guides.bottleneck, 2.0);
        let top = guides.guides.last().unwrap().clearance;
        assert_eq!(top, 2.0);
    }

    /// A 60 × 60 map whose free cells are a diagonal band (|x − y| ≤ 5 cells): its middle
    /// line keeps clearance 5/√2 from the staircase walls, more than the lattice resolves.
    fn diagonal_band_map() -> ObstacleMap {
        let (w, h) = (60usize, 60usize);
        let mask: Vec<bool> = (0..w * h)
            .map(|i| ((i % w) as i64 - (h - 1 - i / w) as i64).abs() > 5)
            .collect();
        ObstacleMap::from_mask(w, h, &mask, 1.0, [0.0, 0.0]).unwrap()
    }

    #[test]
    fn the_widest_guide_is_inflated_to_its_corridors_top_in_even_steps() {
        let map = diagonal_band_map();
        let (start, goal) = (Point::new(3.0, 3.0), Point::new(57.0, 57.0));
        let graph = VisibilityGraph::new(&map);
        let guides = find_guides(&graph, start, goal, 8).guides;
        let c: Vec<f64> = guides.iter().map(|g| g.clearance).collect();
        let top = 2.5 * std::f64::consts::SQRT_2;
        // Measured: 3.5350 of 3.5355; without the top's inflation the widest is 3.512.
        assert!(
            c[c.len() - 1] > 0.9995 * top && c[c.len() - 1] <= top,
            "{c:?}"
        );
        // The last INFLATE_LEVELS / 2 are evenly spaced up to the top; the guide before
        // them is the widest one they started from (one step below the first of them).
        let n = INFLATE_LEVELS / 2;
        let tail = &c[c.len() - n - 1..];
        let step = tail[1] - tail[0];
        assert!(step > 0.0);
        for w in tail.windows(2) {
            assert!(((w[1] - w[0]) - step).abs() < 1e-9, "{tail:?}");
        }
        let before = c[c.len() - n - 2];
        assert!(
            ((tail[0] - before) - step).abs() > 1e-6,
            "more than {n} even steps: {c:?}"
        );
        assert_keep_their_clearances(&map, &guides);
    }

    /// Replays the dropping of near-duplicates: a lattice candidate within half a lattice
    /// cell (vertex distance, both ways) of an earlier guide (the shortest guide, its
    /// corridor's guides or an earlier kept candidate) is not among the guides unless it
    /// is safer than all of them; every other one is.
    #[test]
    fn lattice_candidates_near_an_earlier_guide_are_dropped() {
        let random = random_map();
        let free = free_centres(&random);
        let door = door_map(true);
        let (s_bend, (s0, g0)) = (s_bend_map(), s_bend_ends());
        let cases = [
            (&random, free[0], free[free.len() - 1]),
            (&door, Point::new(2.0, 3.0), Point::new(15.0, 0.5)),
            (&s_bend, s0, g0),
        ];
        let (mut kept, mut dropped, mut safer) = (0, 0, 0);
        for (map, start, goal) in cases {
            let graph = VisibilityGraph::new(map);
            let guides = find_guides(&graph, start, goal, 8);
            let shortest = graph.shortest_path(start, goal).unwrap();
            let lattices = [
                ClearanceLattice::new(map),
                ClearanceLattice::corners(map).unwrap(),
            ];
            let b: Vec<f64> = lattices
                .iter()
                .map(|l| l.bottleneck_between(start, goal))
                .collect();
            let end = end_clearance(map, start, goal);
            let mut earlier = shortest_corridor(map, &shortest, end.min(b[0].max(b[1])), end);
            earlier.push(Guide {
                points: shortest,
                clearance: 0.0,
            });
            for (l, &bl) in lattices.iter().zip(&b) {
                for candidate in lattice_candidates(map, l, bl, start, goal, 8) {
                    let close = |o: &Guide| {
                        vertex_distance(&candidate.points, &o.points)
                            .max(vertex_distance(&o.points, &candidate.points))
                            < 0.5 * l.cell
                    };
                    let safest = earlier.iter().map(|g| g.clearance).fold(0.0, f64::max);
                    let near = candidate.clearance <= safest && earlier.iter().any(close);
                    safer += usize::from(!near && earlier.iter().any(close));
                    let listed = guides.guides.iter().any(|g| g.points == candidate.points);
                    // (A dropped candidate may have the very points of an earlier guide.)
                    let copy = earlier.iter().any(|o| o.points == candidate.points);
                    assert_eq!(listed, !near || copy, "{:?}", candidate.points);
                    if near {
                        dropped += 1;
                    } else {
                        kept += 1;
                        earlier.push(candidate);
                    }
                }
            }
        }
        assert!(
            kept >= 3 && dropped >= 3 && safer >= 1,
            "{kept} kept ({safer} near an earlier guide but the safest), {dropped} dropped"
        );
    }

    /// A wall across a 60 × 40 map with three gaps: 2 wide on the start–goal line, 5 wide
    /// just below it and 7 wide at the top. The lattice's thresholds (multiples of an eighth
    /// of the top gap's clearance) put one guide through the middle gap below its top of
    /// 2.5; the next safer guide takes the long top gap. That knee's corridor must be
    /// inflated to its top.
    #[test]
    fn a_corridor_between_two_others_is_inflated_to_its_top_at_the_knee() {
        let (w, h) = (60usize, 40usize);
        let gap = |y: usize| (19..21).contains(&y) || (12..17).contains(&y) || y >= 33;
        let mask: Vec<bool> = (0..w * h)
            .map(|i| {
                let (x, y) = (i % w, h - 1 - i / w);
                (28..32).contains(&x) && !gap(y)
            })
            .collect();
        // At resolution 1 and 0.5 (the same map at half the size: the inflation's bound,
        // the next guide's clearance plus a cell, is in world units).
        for r in [1.0, 0.5] {
            let map = ObstacleMap::from_mask(w, h, &mask, r, [0.0, 0.0]).unwrap();
            let (start, goal) = (
                Point::new(5.0 * r, 20.0 * r),
                Point::new(55.0 * r, 20.0 * r),
            );
            let graph = VisibilityGraph::new(&map);
            let guides = find_guides(&graph, start, goal, 8).guides;
            // The middle gap's guides: through the wall below y = 17.
            let below = |g: &Guide| {
                g.points.windows(2).any(|s| {
                    s[0].x <= 30.0 * r && s[1].x >= 30.0 * r && s[0].y.max(s[1].y) < 17.0 * r
                })
            };
            let middle: Vec<f64> = guides
                .iter()
                .filter(|g| below(g))
                .map(|g| g.clearance)
                .collect();
            let best = middle.iter().copied().fold(0.0, f64::max);
            assert!(
                (0.98 * 2.5 * r..=2.5 * r).contains(&best),
                "resolution {r}: middle gap's guides at {middle:?}"
            );
            assert_keep_their_clearances(&map, &guides);
        }
    }

    /// A knee's corridor top by hand: two open rooms joined by a corridor 4 wide
    /// (y ∈ [13, 17), x ∈ [20, 40), half-width 2) on a 60 × 30 map; start and goal in the
    /// rooms, √229 from the corridor's mouth. The knee guide hugs the corridor's lower wall at 0.5.
    #[test]
    fn a_knee_is_inflated_past_its_bound_only_when_it_reaches_it() {
        let (w, h) = (60usize, 30usize);
        let mask: Vec<bool> = (0..w * h)
            .map(|i| {
                let (x, y) = (i % w, h - 1 - i / w);
                (20..40).contains(&x) && !(13..17).contains(&y)
            })
            .collect();
        let map = ObstacleMap::from_mask(w, h, &mask, 1.0, [0.0, 0.0]).unwrap();
        let (start, goal) = (Point::new(5.0, 15.0), Point::new(55.0, 15.0));
        let knee = Guide {
            points: vec![start, Point::new(20.0, 13.5), Point::new(40.0, 13.5), goal],
            clearance: 0.5,
        };
        assert_eq!(map.polyline_clearance(&knee.points).distance, 0.5);
        // The ends' clearance: to the corridor's mouth corners (20, 13) and (20, 17).
        let end = map.segment_clearance(start, start).distance;
        assert!((end - 229f64.sqrt()).abs() < 1e-12, "{end}");
        let top = |tops: &[Guide]| tops.last().map_or(0.0, |t| t.clearance);
        for t in [1.5, 2.5] {
            let tops = knee_tops(&map, &knee, t, end);
            assert_keep_their_clearances(&map, &tops);
            assert!(tops
                .iter()
                .all(|g| g.points[0] == start && g.points[g.points.len() - 1] == goal));
        }
        // Above the top (bound 2.5) the first stage nears the corridor's top, 2: its six
        // bisections over [0.5, 2.5] give 1.5, then 2 fails (the exact middle does not
        // hold), then 1.75, 1.875, 1.9375, 1.96875 hold. Below it (1.5) the second stage
        // goes past the bound towards the top: six bisections over [1.48, 15.13] end at 1.91.
        let t25 = knee_tops(&map, &knee, 2.5, end);
        assert!((0.98 * 2.0..=2.0).contains(&top(&t25)), "{t25:?}");
        assert!((1.9..=2.0).contains(&top(&knee_tops(&map, &knee, 1.5, end))));
        // Below the top (bound 1.5), every bisection of the first stage holds: it ends at
        // 0.5 + 63/64, above 95 % of the bound, and the second stage goes on. Above it
        // (2.5), the first stage stops below the top and is all there is.
        let first = inflate_to_top(&map, &knee, 1.5, 2);
        assert_eq!(top(&first), 0.5 + 63.0 / 64.0);
        assert!(knee_tops(&map, &knee, 1.5, end).len() > first.len());
        assert_eq!(
            knee_tops(&map, &knee, 2.5, end),
            inflate_to_top(&map, &knee, 2.5, 2)
        );
        // The bound is capped at the endpoints' clearance: with ends at 1.5, a bound of 2.5
        // is one of 1.5, and nothing goes above it.
        let capped = knee_tops(&map, &knee, 2.5, 1.5);
        assert_eq!(capped, knee_tops(&map, &knee, 1.5, 1.5));
        assert!(capped.iter().all(|g| g.clearance <= 1.5), "{capped:?}");
        // A first stage that ends below 95 % of its bound is final: capped at 2.1, it ends
        // at 1.975 (2 fails, as above), under 0.95 · 2.1 = 1.995; a second stage over
        // [1.975, 2.1] would add 1.98 and 1.99.
        assert_eq!(
            knee_tops(&map, &knee, 2.5, 2.1),
            inflate_to_top(&map, &knee, 2.1, 2)
        );
    }

    #[test]
    fn guides_too_long_for_the_encoding_are_pulled_at_less_clearance_or_dropped() {
        // The S-bend's corner-lattice route at clearance 1.9 has 53 cells; string-pulled at
        // 1.9, 0.97 · 1.9 or 0.9 · 1.9 it has 4 points (measured).
        let map = s_bend_map();
        let lattice = ClearanceLattice::corners(&map).unwrap();
        let (start, goal) = s_bend_ends();
        let cells = lattice
            .route(lattice.cell_of(start), lattice.cell_of(goal), 1.9)
            .unwrap();
        let mut staircase: Vec<Point> = cells.iter().map(|&k| lattice.centre(k)).collect();
        (staircase[0], *staircase.last_mut().unwrap()) = (start, goal);
        let guide = |points: Vec<Point>, clearance: f64| Guide { points, clearance };
        let shortest = guide(s_bend_touching().to_vec(), 0.0);
        let long = guide(staircase.clone(), 1.9);
        let n = long.points.len();
        // Within the limit nothing changes.
        let all = vec![shortest.clone(), long.clone()];
        assert_eq!(short_enough(&map, all.clone(), n), all);
        // Below it the long guide is pulled at 0.97 of its clearance, to at most the limit.
        let pulled = short_enough(&map, all.clone(), 8);
        assert_eq!(pulled[0], shortest);
        assert_eq!(pulled[1].clearance, 0.97 * 1.9);
        assert_eq!(pulled[1].points, pull(&map, &staircase, 0.97 * 1.9));
        assert!(pulled[1].points.len() <= 8);
        assert!(map.polyline_clearance(&pulled[1].points).distance >= pulled[1].clearance);
        // Below what any pull reaches it is dropped; the shortest guide never is.
        let dropped = short_enough(&map, all.clone(), 2);
        assert_eq!(dropped, vec![shortest.clone()]);
        let first_long = short_enough(&map, vec![long.clone(), shortest.clone()], 2);
        assert_eq!(first_long, vec![long]);
    }

    /// The centres of the lattice cells of `map` (30 × 20) that are free.
    fn free_centres(map: &ObstacleMap) -> Vec<Point> {
        let lattice = ClearanceLattice::new(map);
        (0..600)
            .filter(|&k| lattice.clear[k] > 0.0)
            .map(|k| lattice.centre(k))
            .collect()
    }

    /// Every guide keeps the clearance it claims (the exact polyline clearance).
    fn assert_keep_their_clearances(map: &ObstacleMap, guides: &[Guide]) {
        for g in guides {
            assert!(map.polyline_clearance(&g.points).distance >= g.clearance);
        }
    }
}
