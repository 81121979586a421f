//! A consistent lower bound on the zero-clearance distance from every convex corner of a
//! raster map to a goal, from the 8-connected grid of the map's cell corners: the
//! heuristic that keeps the shortest route's search to the corridor round that route on
//! maps whose routes wind (a maze's is 12 times its straight distance, and the straight
//! heuristic lets A* expand every corner within that length).
//!
//! # The grid
//! Its vertices are the `(W + 1) × (H + 1)` cell corners. A diagonal move crosses one cell
//! and is allowed when that cell is free; an axis move runs along a cell edge and is
//! allowed when a cell of the map on either side of it is free. Axis moves cost one cell,
//! diagonal ones `√2`.
//!
//! # Why a free segment has a grid path at most `κ = √(4 − 2√2) ≈ 1.0824` times as long
//! Take a segment from vertex `(0, 0)` to vertex `(a, b)` with `0 ≤ b ≤ a` (the other
//! octants are mirror images, and the moves' rules are symmetric) that meets no obstacle
//! cell's interior. Let `y_i = i·b/a` be its height at column line `x = i` and
//! `f_i = ⌊y_i⌋`; then `f_0 = 0`, `f_a = b` and `f_{i+1} − f_i ∈ {0, 1}`. The path through
//! the vertices `(i, f_i)` moves along the edge under cell `(i, f_i)` where `f_{i+1} = f_i`
//! and across that cell's diagonal where `f_{i+1} = f_i + 1`. For `b > 0` the segment's
//! piece over `i < x < i + 1` starts inside the open cell `(i, f_i)`, so that cell is free
//! and both moves are allowed; for `b = 0` the segment runs along the edges, each with a
//! free cell beside it (else its length would be inside the obstacles). The path has
//! `a − b` axis and `b` diagonal moves: `a + (√2 − 1)·b ≤ κ·√(a² + b²)`.
//!
//! # The bound
//! A shortest zero-clearance route from corner `v` is straight between the convex corners
//! it bends round, and its last piece runs from a corner `w` that sees the goal. So with
//! `D` the grid distance from the vertices, each seeded with `κ·|w − goal|` at every such
//! `w`, `D(v)/κ` is at most the route's length. It is consistent too: along a free segment
//! `uv`, `D(u) ≤ D(v) + κ·|uv|`. The bound is scaled down by a hair for rounding.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use imoabc_geometry::Point;

use super::raster::Raster;

/// `√(4 − 2√2)`, rounded up: the most an 8-connected grid path is longer than a straight
/// segment between grid vertices.
const KAPPA: f64 = 1.082_392_200_292_394;

/// The relative margin taken off the bound for rounding.
const MARGIN: f64 = 1e-9;

/// Per convex corner, a lower bound on the length of every zero-clearance route from the
/// corner to the goal (see the module's documentation).
#[derive(Clone, Debug)]
pub(crate) struct GridBound {
    bound: Vec<f64>,
}

impl GridBound {
    /// The bound for the corners `corners` (each a grid vertex of `raster`, else `None` is
    /// returned), of which those with `sees_goal` see `goal`.
    pub(super) fn new(
        raster: &Raster<'_>,
        corners: &[Point],
        sees_goal: &[bool],
        goal: Point,
    ) -> Option<GridBound> {
        let vertices: Vec<(i64, i64)> = corners
            .iter()
            .map(|&p| raster.lattice(p))
            .collect::<Option<_>>()?;
        let grid = VertexGrid::new(raster);
        let seeds = vertices
            .iter()
            .zip(corners)
            .zip(sees_goal)
            .filter(|&(_, &sees)| sees)
            .map(|((&v, &p), _)| (v, KAPPA * (p - goal).norm() / raster.resolution));
        let dist = grid.distances(seeds);
        let scale = raster.resolution * (1.0 - MARGIN) / KAPPA;
        let bound = vertices
            .iter()
            .map(|&v| grid.index(v).map_or(f64::INFINITY, |i| dist[i] * scale))
            .collect();
        Some(GridBound { bound })
    }

    /// The bound at corner `w` (infinity where the grid reaches no corner that sees the
    /// goal: no route reaches the goal from `w` either).
    #[inline]
    pub(super) fn at(&self, w: usize) -> f64 {
        self.bound[w]
    }
}

/// The 8-connected grid of a raster map's cell corners (see the module's documentation).
struct VertexGrid<'r, 'm> {
    raster: &'r Raster<'m>,
    /// Vertices per row: the map's width plus one.
    stride: i64,
}

impl<'r, 'm> VertexGrid<'r, 'm> {
    fn new(raster: &'r Raster<'m>) -> Self {
        VertexGrid {
            raster,
            stride: raster.width + 1,
        }
    }

    /// The index of vertex `(x, y)`, if it is one of the map's.
    fn index(&self, (x, y): (i64, i64)) -> Option<usize> {
        ((0..=self.raster.width).contains(&x) && (0..=self.raster.height).contains(&y))
            .then(|| (y * self.stride + x) as usize)
    }

    /// Whether cell `(x, y)` is a free cell of the map.
    fn free(&self, x: i64, y: i64) -> bool {
        (0..self.raster.width).contains(&x)
            && (0..self.raster.height).contains(&y)
            && !self.raster.occ(x, y)
    }

    /// The allowed moves from vertex `(x, y)`: the neighbour and the move's length in
    /// cells.
    fn moves(&self, x: i64, y: i64) -> impl Iterator<Item = ((i64, i64), f64)> + '_ {
        const D: f64 = std::f64::consts::SQRT_2;
        // (dx, dy, allowed): an axis move by the cells beside its edge, a diagonal one by
        // the cell it crosses.
        let f = |x: i64, y: i64| self.free(x, y);
        [
            (1, 0, f(x, y) || f(x, y - 1)),
            (-1, 0, f(x - 1, y) || f(x - 1, y - 1)),
            (0, 1, f(x, y) || f(x - 1, y)),
            (0, -1, f(x, y - 1) || f(x - 1, y - 1)),
            (1, 1, f(x, y)),
            (-1, 1, f(x - 1, y)),
            (1, -1, f(x, y - 1)),
            (-1, -1, f(x - 1, y - 1)),
        ]
        .into_iter()
        .filter(|&(_, _, allowed)| allowed)
        .map(move |(dx, dy, _)| {
            let len = if dx != 0 && dy != 0 { D } else { 1.0 };
            ((x + dx, y + dy), len)
        })
    }

    /// Dijkstra from `seeds` (vertex, starting distance in cells): per vertex, the least
    /// distance (infinity where none reaches).
    fn distances(&self, seeds: impl Iterator<Item = ((i64, i64), f64)>) -> Vec<f64> {
        let n = (self.stride * (self.raster.height + 1)) as usize;
        let mut dist = vec![f64::INFINITY; n];
        // Non-negative floats order as their bits.
        let mut heap = BinaryHeap::new();
        for (v, d) in seeds {
            if let Some(i) = self.index(v) {
                if d < dist[i] {
                    dist[i] = d;
                    heap.push(Reverse((d.to_bits(), i as u32)));
                }
            }
        }
        while let Some(Reverse((bits, i))) = heap.pop() {
            let d = f64::from_bits(bits);
            let i = i as usize;
            if d > dist[i] {
                continue;
            }
            let (x, y) = (i as i64 % self.stride, i as i64 / self.stride);
            for (w, len) in self.moves(x, y) {
                let j = self.index(w).expect("a move stays on the grid");
                let dw = d + len;
                if dw < dist[j] {
                    dist[j] = dw;
                    heap.push(Reverse((dw.to_bits(), j as u32)));
                }
            }
        }
        dist
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::roadmap::tests::Rng;
    use crate::roadmap::VisibilityGraph;
    use imoabc_geometry::ObstacleMap;

    /// The bound of every corner of `map` for `goal`, with which corners see the goal.
    fn bounds(map: &ObstacleMap, goal: Point) -> (VisibilityGraph<'_>, Vec<bool>, GridBound) {
        let graph = VisibilityGraph::new(map);
        let mut sees = vec![false; graph.corners().len()];
        for j in graph.visible_from_point(goal) {
            sees[j as usize] = true;
        }
        let raster = graph.raster.as_ref().expect("a raster map");
        let bound = GridBound::new(raster, graph.corners(), &sees, goal).expect("grid corners");
        (graph, sees, bound)
    }

    fn corner_at(graph: &VisibilityGraph<'_>, x: f64, y: f64) -> usize {
        let p = Point::new(x, y);
        graph
            .corners()
            .iter()
            .position(|&q| q == p)
            .expect("a corner")
    }

    /// A 3 × 3 map with its middle cell blocked and the goal at the centre of the
    /// bottom-left cell: the block's corners (1, 1), (2, 1) and (1, 2) see the goal; (2, 2)
    /// reaches (2, 1) along the block's right edge.
    #[test]
    fn the_bound_on_a_three_by_three_map_is_the_hand_computed_one() {
        let mask: Vec<bool> = (0..9).map(|i| i == 4).collect();
        let map = ObstacleMap::from_mask(3, 3, &mask, 2.0, [10.0, -4.0]).unwrap();
        // World = origin + 2 · cell units.
        let goal = Point::new(11.0, -3.0);
        let (graph, sees, bound) = bounds(&map, goal);
        let at = |x: f64, y: f64| bound.at(corner_at(&graph, 10.0 + 2.0 * x, -4.0 + 2.0 * y));
        let kept = 1.0 - MARGIN;
        let seeded = |d: f64| 2.0 * d * kept;
        assert!((at(1.0, 1.0) - seeded(0.5f64.hypot(0.5))).abs() < 1e-12);
        assert!((at(2.0, 1.0) - seeded(1.5f64.hypot(0.5))).abs() < 1e-12);
        assert!((at(1.0, 2.0) - seeded(1.5f64.hypot(0.5))).abs() < 1e-12);
        let far = corner_at(&graph, 14.0, 0.0);
        assert!(!sees[far]);
        let expected = 2.0 * (1.0 / KAPPA + 1.5f64.hypot(0.5)) * kept;
        assert!(
            (bound.at(far) - expected).abs() < 1e-12,
            "{}",
            bound.at(far)
        );
        // Below the true distance, 2 · (1 + √2.5).
        assert!(bound.at(far) < 2.0 * (1.0 + 2.5f64.sqrt()));
    }

    /// On random raster maps the bound is at most the straight distance where a corner sees
    /// the goal, and at most a visible neighbour's bound plus the distance to it: so along
    /// any route it is at most the rest of the route's length (admissible) and the search
    /// need not reopen (consistent).
    #[test]
    fn the_bound_is_consistent_and_below_the_straight_distance_to_the_goal() {
        let mut checked = 0;
        for seed in 1..=4u64 {
            let mut rng = Rng(0x8BB8_4B93_962E_ACC9 ^ seed);
            let (w, h) = (40, 30 + 4 * seed as usize);
            let mask: Vec<bool> = (0..w * h).map(|_| rng.next() % 4 == 0).collect();
            for res in [1.0, 0.05] {
                let map = ObstacleMap::from_mask(w, h, &mask, res, [0.3, -2.0]).unwrap();
                let goal = Point::new(0.3 + 0.5 * res, -2.0 + 0.5 * res);
                if map.point_in_obstacle(goal) {
                    continue;
                }
                let (graph, sees, bound) = bounds(&map, goal);
                let corners = graph.corners();
                for (u, &pu) in corners.iter().enumerate() {
                    if sees[u] {
                        assert!(bound.at(u) <= (pu - goal).norm(), "corner {u}");
                    }
                    for &v in graph.visible_from(u) {
                        let v = v as usize;
                        let step = (corners[v] - pu).norm();
                        let slack = 1e-12 * (1.0 + bound.at(v));
                        assert!(bound.at(u) <= step + bound.at(v) + slack, "{u} -> {v}");
                        checked += 1;
                    }
                }
            }
        }
        assert!(checked > 10_000, "only {checked} pairs");
    }
}
