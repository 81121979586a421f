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
        let n = self.clear.len();
        let mut dist = vec![f64::INFINITY; n];
        let mut parent = vec![usize::MAX; n];
        let (gx, gy) = ((g % self.w) as f64, (g / self.w) as f64);
        // The octile distance to the goal from the cell at column `x`, row `y`.
        let h = |x: usize, y: usize| {
            let dx = (x as f64 - gx).abs();
            let dy = (y as f64 - gy).abs();
            dx.max(dy) + (std::f64::consts::SQRT_2 - 1.0) * dx.min(dy)
        };
        let mut heap = BinaryHeap::new();
        dist[s] = 0.0;
        heap.push(AStarKey::new(h(s % self.w, s / self.w), 0.0, s));
        // The cells a route may enter (start and goal at any clearance), looked up once
        // per step of the search.
        let mut pass: Vec<bool> = self.clear.iter().map(|&v| v >= c).collect();
        pass[s] = true;
        pass[g] = true;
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
                    if d < dist[m] {
                        dist[m] = d;
                        parent[m] = k;
                        heap.push(AStarKey::new(d + h(m % w, m / w), d, m));
                    }
                },
            );
        }
        None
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
