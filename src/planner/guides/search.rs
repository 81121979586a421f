//! Searches on a [`ClearanceLattice`]: the widest (maximin) route, which gives the
//! bottleneck clearance, and the shortest route through the cells of a clearance threshold
//! (8-connected A*), with the lattice clearance of a route.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use imoabc_geometry::Point;

use super::lattice::ClearanceLattice;

impl ClearanceLattice {
    /// Visits the 8-connected steps from cell `k` whose cells all pass `ok` (the neighbour,
    /// and for a diagonal step both orthogonal cells too), as (neighbour, step length,
    /// least clearance of the cells the step passes): east, west, north, south, then the
    /// diagonals north-east, south-east, north-west, south-west.
    #[inline]
    fn neighbours(
        &self,
        k: usize,
        ok: impl Fn(usize) -> bool,
        mut visit: impl FnMut(usize, f64, f64),
    ) {
        let (w, clear) = (self.w, &self.clear);
        let (x, y) = (k % w, k / w);
        let east = x + 1 < w && ok(k + 1);
        let west = x > 0 && ok(k - 1);
        let north = y + 1 < self.h && ok(k + w);
        let south = y > 0 && ok(k - w);
        for (open, n) in [(east, k + 1), (west, k.wrapping_sub(1))] {
            if open {
                visit(n, 1.0, clear[n]);
            }
        }
        for (open, n) in [(north, k + w), (south, k.wrapping_sub(w))] {
            if open {
                visit(n, 1.0, clear[n]);
            }
        }
        let diagonal = std::f64::consts::SQRT_2;
        for (open, a, b) in [
            (east && north, k + 1, k + w),
            (east && south, k + 1, k.wrapping_sub(w)),
            (west && north, k.wrapping_sub(1), k + w),
            (west && south, k.wrapping_sub(1), k.wrapping_sub(w)),
        ] {
            if !open {
                continue;
            }
            // The diagonal neighbour is the orthogonal ones' other common neighbour.
            let n = a + b - k;
            if ok(n) {
                visit(n, diagonal, clear[n].min(clear[a]).min(clear[b]));
            }
        }
    }

    /// The lattice clearance of a route of [`route`](Self::route): the least clearance of
    /// its cells and of the orthogonal cells its diagonal steps pass, not counting its
    /// first and last cells (which `route` admits at any clearance).
    pub(super) fn route_clearance(&self, cells: &[usize]) -> f64 {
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
    pub(super) fn bottleneck(&self, s: usize, g: usize) -> Option<f64> {
        self.widest_route(s, g).map(|(b, _)| b)
    }

    /// The widest route of [`bottleneck`](Self::bottleneck): its bottleneck and its cells
    /// from `s` to `g`.
    pub(super) fn widest_route(&self, s: usize, g: usize) -> Option<(f64, Vec<usize>)> {
        let mut best = vec![-1.0f64; self.clear.len()];
        let mut parent = vec![usize::MAX; self.clear.len()];
        let mut heap = BinaryHeap::new();
        best[s] = self.clear[s];
        heap.push(Key(self.clear[s], s));
        let clear = &self.clear;
        while let Some(Key(b, k)) = heap.pop() {
            if b < best[k] {
                continue;
            }
            if k == g {
                if b <= 0.0 {
                    return None;
                }
                let mut cells = vec![g];
                while let Some(&at) = cells.last().filter(|&&at| at != s) {
                    cells.push(parent[at]);
                }
                cells.reverse();
                return Some((b, cells));
            }
            self.neighbours(
                k,
                |n| clear[n] > 0.0,
                |n, _, gate| {
                    let nb = b.min(gate);
                    if nb > best[n] {
                        best[n] = nb;
                        parent[n] = k;
                        heap.push(Key(nb, n));
                    }
                },
            );
        }
        None
    }

    /// [`bottleneck`](Self::bottleneck) between the cells of two world points, 0 when
    /// they are not connected.
    pub(super) fn bottleneck_between(&self, start: Point, goal: Point) -> f64 {
        self.bottleneck(self.cell_of(start), self.cell_of(goal))
            .unwrap_or(0.0)
    }

    /// The shortest 8-connected lattice route from `s` to `g` through cells of clearance at
    /// least `c` (A* with the octile distance, exact for 8-connected steps, as heuristic;
    /// ties go to the deeper node), as cell indices.
    pub(super) fn route(&self, s: usize, g: usize, c: f64) -> Option<Vec<usize>> {
        self.a_star(s, g, c, |_, _| true)
    }

    /// [`route`](Self::route), the same route, with a [`RouteBound`] of the same `s` and
    /// `g` valid at `c`, which keeps the search off the cells no shortest route can pass.
    pub(super) fn route_within(
        &self,
        s: usize,
        g: usize,
        c: f64,
        bound: &RouteBound,
    ) -> Option<Vec<usize>> {
        self.a_star(s, g, c, |m, d| bound.may_pass(m, d))
    }

    /// The A* of [`route`](Self::route), pushing a cell `m` reached at cost `d` only when
    /// `may_pass(m, d)` (generic, so that `route`'s search has no test at all).
    fn a_star(
        &self,
        s: usize,
        g: usize,
        c: f64,
        may_pass: impl Fn(usize, f64) -> bool,
    ) -> Option<Vec<usize>> {
        let n = self.clear.len();
        let mut dist = vec![f64::INFINITY; n];
        let mut parent = vec![usize::MAX; n];
        let (gx, gy) = ((g % self.w) as f64, (g / self.w) as f64);
        // The octile distance to the goal from the cell at column `x`, row `y`.
        let h = |x: usize, y: usize| octile(x as f64 - gx, y as f64 - gy);
        let mut heap = BinaryHeap::new();
        dist[s] = 0.0;
        heap.push(AStarKey::new(h(s % self.w, s / self.w), 0.0, s));
        let pass = self.passable(s, g, c);
        let w = self.w;
        while let Some(key) = heap.pop() {
            let (f, k) = (f64::from_bits(key.f_bits), key.cell);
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
            let (x, y) = (k % w, k / w);
            if f > dk + h(x, y) + 1e-9 {
                continue;
            }
            self.neighbours(
                k,
                |m| pass[m],
                |m, step, _| {
                    let d = dk + step;
                    if d < dist[m] && may_pass(m, d) {
                        dist[m] = d;
                        parent[m] = k;
                        heap.push(AStarKey::new(d + h(m % w, m / w), d, m));
                    }
                },
            );
        }
        None
    }

    /// Per cell, whether a route of [`route`](Self::route) at clearance `c` may enter it:
    /// a clearance of at least `c`, or the start or the goal (at any clearance). Looked up
    /// once per step of a search.
    fn passable(&self, s: usize, g: usize, c: f64) -> Vec<bool> {
        let mut pass: Vec<bool> = self.clear.iter().map(|&v| v >= c).collect();
        pass[s] = true;
        pass[g] = true;
        pass
    }

    /// The length of a lattice route: 1 per orthogonal step, √2 per diagonal one.
    pub(super) fn route_length(&self, cells: &[usize]) -> f64 {
        let w = self.w;
        cells
            .windows(2)
            .map(|p| {
                if p[0] % w != p[1] % w && p[0] / w != p[1] / w {
                    std::f64::consts::SQRT_2
                } else {
                    1.0
                }
            })
            .sum()
    }

    /// Dijkstra from `g`: each cell's lattice distance to `g` through cells of clearance at
    /// least `c` (`s` and `g` at any clearance, as in [`route`](Self::route)), for the
    /// cells whose octile distance from `s` plus that distance is at most `longest`;
    /// infinity for the others and where there is no such route. (A cell's shortest route
    /// to `g` stays within that set when the cell is in it: the octile distance from `s`
    /// grows by at most each step.)
    fn distances_to(&self, s: usize, g: usize, c: f64, longest: f64) -> Vec<f64> {
        let (sx, sy) = ((s % self.w) as f64, (s / self.w) as f64);
        let from_start = |m: usize| octile((m % self.w) as f64 - sx, (m / self.w) as f64 - sy);
        let mut dist = vec![f64::INFINITY; self.clear.len()];
        let pass = self.passable(s, g, c);
        let mut heap = BinaryHeap::new();
        dist[g] = 0.0;
        heap.push(std::cmp::Reverse((0u64, g)));
        while let Some(std::cmp::Reverse((bits, k))) = heap.pop() {
            let dk = f64::from_bits(bits);
            if dk > dist[k] {
                continue;
            }
            self.neighbours(
                k,
                |m| pass[m],
                |m, step, _| {
                    let d = dk + step;
                    if d < dist[m] && d + from_start(m) <= longest {
                        dist[m] = d;
                        // Non-negative: the bits order as the numbers do.
                        heap.push(std::cmp::Reverse((d.to_bits(), m)));
                    }
                },
            );
        }
        dist
    }
}

/// The octile distance of a lattice offset `(dx, dy)`: the length of the shortest
/// 8-connected path across an open lattice.
#[inline]
fn octile(dx: f64, dy: f64) -> f64 {
    let (dx, dy) = (dx.abs(), dy.abs());
    dx.max(dy) + (std::f64::consts::SQRT_2 - 1.0) * dx.min(dy)
}

/// What bounds every [`route`](ClearanceLattice::route) of one start and goal at the
/// clearances from `c_low` to `c_high`: per cell, its lattice distance to the goal at
/// `c_low` (the feasible cells only shrink as the clearance grows, so no route at a higher
/// clearance is shorter), and the length of a route at `c_high` (feasible at every lower
/// clearance, so the shortest route there is no longer).
///
/// A cell reached at cost `d` with `d + distance > longest` is on no shortest route
/// through that arrival, and [`route_within`](ClearanceLattice::route_within) does not push
/// it. That changes nothing it returns: the cells of shortest routes are pushed and popped
/// as before, in the same order (the heap's order is that of their keys, whatever else is
/// on it), each at its least cost, and each takes its parent from the first of them that
/// reaches it at that cost, as before. On a map of rooms and doors the distance to the goal
/// is far above the octile distance A* orders by, and this leaves most of the map alone.
pub(super) struct RouteBound {
    distance: Vec<f64>,
    /// The length of the route at `c_high`, raised by a relative 10⁻⁹ against rounding
    /// (the distances sum their steps in another order than the search).
    longest: f64,
}

impl RouteBound {
    /// The bound of the routes from `s` to `g` at `c_low ≤ c ≤ c_high`, from `route`, a
    /// lattice route from `s` to `g` at `c_high`.
    pub(super) fn new(
        lattice: &ClearanceLattice,
        s: usize,
        g: usize,
        c_low: f64,
        route: &[usize],
    ) -> Self {
        let longest = lattice.route_length(route) * (1.0 + 1e-9) + 1e-9;
        RouteBound {
            distance: lattice.distances_to(s, g, c_low, longest),
            longest,
        }
    }

    /// Whether a shortest route may reach cell `m` at cost `d`.
    #[inline]
    fn may_pass(&self, m: usize, d: f64) -> bool {
        d + self.distance[m] <= self.longest
    }
}

/// An A* open-list entry: the smallest `f` first, then the largest `g` (the deeper node),
/// then the smaller cell index, so the search is deterministic.
///
/// `f` and `g` are finite and not negative, so their bit patterns order as the numbers
/// do, and the heap compares integers.
#[derive(PartialEq, Eq)]
struct AStarKey {
    f_bits: u64,
    g_bits: u64,
    cell: usize,
}
impl AStarKey {
    fn new(f: f64, g: f64, cell: usize) -> Self {
        debug_assert!(f >= 0.0 && g >= 0.0 && f.is_finite() && g.is_finite());
        AStarKey {
            f_bits: f.to_bits(),
            g_bits: g.to_bits(),
            cell,
        }
    }
}
impl Ord for AStarKey {
    fn cmp(&self, o: &Self) -> Ordering {
        o.f_bits
            .cmp(&self.f_bits)
            .then_with(|| self.g_bits.cmp(&o.g_bits))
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::test_maps::{door_map, map_where, random_map, random_map_of};
    use imoabc_geometry::ObstacleMap;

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

    /// The bounded searches return the very routes of the plain ones at every threshold
    /// between the two the bound was made for, and the bound holds each cell's lattice
    /// distance to the goal at the lower (a plain Dijkstra's from the goal; the steps are
    /// symmetric) wherever that can matter; it keeps hundreds of the cells the plain search
    /// may reach off the search.
    #[test]
    fn bounded_lattice_routes_are_the_plain_routes() {
        let mut maps = vec![serpentine_map(), door_map(true), random_map()];
        for seed in [3u64, 8] {
            maps.push(random_map_of(
                seed.wrapping_mul(0x9e37_79b9_7f4a_7c15),
                4,
                1,
            ));
        }
        let octile_from = |s: usize, k: usize| {
            let dx = (k % 30).abs_diff(s % 30) as f64;
            let dy = (k / 30).abs_diff(s / 30) as f64;
            dx.max(dy) + (std::f64::consts::SQRT_2 - 1.0) * dx.min(dy)
        };
        let (mut pruned, mut compared) = (0, 0);
        for map in &maps {
            let lattice = ClearanceLattice::new(map);
            for (s, g) in [(0, 599), (599, 0), (124, 61), (436, 312), (31, 568)] {
                let Some(b) = lattice.bottleneck(s, g).filter(|&b| b > 0.0) else {
                    continue;
                };
                let levels = 6;
                let level = |k: usize| b * k as f64 / levels as f64;
                let top = lattice
                    .route(s, g, level(levels))
                    .expect("a route at the bottleneck");
                let bound = RouteBound::new(&lattice, s, g, level(1), &top);
                let ok = |k: usize| lattice.clear[k] >= level(1) || k == s || k == g;
                let exact = dijkstra_from(30, 20, g, ok);
                for (k, (&d, &e)) in bound.distance.iter().zip(&exact).enumerate() {
                    if d.is_finite() {
                        assert!((d - e).abs() < 1e-9, "{k}: {d} vs {e}");
                        // Only where it can matter: the Dijkstra stops at the ellipse.
                        assert!(
                            octile_from(s, k) + e <= bound.longest + 1e-9,
                            "{k}: kept at {} + {e}",
                            octile_from(s, k)
                        );
                    } else {
                        assert!(
                            e.is_infinite() || octile_from(s, k) + e > bound.longest - 1e-9,
                            "{k}: left out at {} + {e}",
                            octile_from(s, k)
                        );
                    }
                    pruned += usize::from(e.is_finite() && !bound.may_pass(k, octile_from(s, k)));
                }
                for k in 1..=levels {
                    let plain = lattice.route(s, g, level(k));
                    assert_eq!(
                        lattice.route_within(s, g, level(k), &bound),
                        plain,
                        "{s} -> {g} at {k}"
                    );
                    compared += usize::from(plain.is_some());
                }
            }
        }
        assert!(
            compared > 100 && pruned > 3000,
            "{compared} routes, {pruned} cells left out"
        );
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

    /// A 30 × 20 serpentine: walls at every fourth column with a gap at alternate ends,
    /// so that a route between the ends winds back and forth (a heuristic that
    /// overestimates walks into the dead ends first and settles for longer routes).
    fn serpentine_map() -> ObstacleMap {
        map_where(30, 20, 0.5, [1.0, -2.0], |x, y| {
            x % 4 == 2 && if (x / 4) % 2 == 0 { y >= 3 } else { y < 20 - 3 }
        })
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
}
