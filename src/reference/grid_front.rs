//! The exact Pareto front of (length, cost) over the 8-connected grid of a cost map: the
//! yardstick for routes on cost maps (ARCHITECTURE.md, "Cost maps"). The planner never
//! calls it.
//!
//! Moves join the centres of neighbouring cells whose cost is below
//! [`INSCRIBED`](imoabc_geometry::costmap::INSCRIBED); a diagonal move only when both
//! orthogonal neighbours are traversable too. A move's length is 1 or √2 cells (times the
//! resolution) and its cost the exact line integral of the cell cost along it,
//! `½·length·(c_a + c_b)` (half of the move lies in each cell; a diagonal crosses the
//! shared corner only).
//!
//! The search is BOA* (Hernández, Yeoh, Baier, Zhang, Salzman, Koenig, "Simple and
//! efficient bi-objective search algorithms via fast dominance checks", Artificial
//! Intelligence 2023): labels in lexicographic order of (f₁, f₂) with perfect heuristics (a
//! Dijkstra from the goal per objective), and a label pruned when its f₂ is no better than
//! the least g₂ that its cell, or the goal, has already been reached with. Every label it
//! keeps at the goal is one point of the front, by increasing length (less those that a
//! route of the same length up to rounding dominates).

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use imoabc_geometry::costmap::INSCRIBED;
use imoabc_geometry::{CostMap, Neighbourhood};

use super::ReferenceError;

/// One point of the grid front.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GridFrontPoint {
    /// Length (world units).
    pub length: f64,
    /// The cost integral (cost × world units).
    pub cost: f64,
    /// The route: cell centres from start to goal (world coordinates).
    pub waypoints: Vec<[f64; 2]>,
}

/// The traversable grid of a cost map, bottom-up, with its moves' costs
/// ([`CostMap::grid_moves`]).
struct Grid<'c> {
    map: &'c CostMap,
    w: i64,
    h: i64,
    neighbourhood: Neighbourhood,
}

impl Grid<'_> {
    fn cost(&self, x: i64, y: i64) -> Option<f64> {
        self.map
            .cost(x, y)
            .filter(|&c| c < INSCRIBED)
            .map(f64::from)
    }

    /// The moves out of cell `k` (bottom-up index): (neighbour, length, cost).
    fn moves(&self, k: usize, f: impl FnMut(usize, f64, f64)) {
        self.map.neighbourhood_moves(k, self.neighbourhood, f);
    }

    /// Single-objective Dijkstra from `goal` on objective `which` (0 length, 1 cost): the
    /// perfect heuristic (the moves are symmetric).
    fn distances_to(&self, goal: usize, which: usize) -> Vec<f64> {
        let n = (self.w * self.h) as usize;
        let mut dist = vec![f64::INFINITY; n];
        let mut heap = BinaryHeap::new();
        dist[goal] = 0.0;
        heap.push(MinKey(0.0, 0.0, goal));
        while let Some(MinKey(d, _, k)) = heap.pop() {
            if d > dist[k] {
                continue;
            }
            self.moves(k, |m, len, cost| {
                let nd = d + if which == 0 { len } else { cost };
                if nd < dist[m] {
                    dist[m] = nd;
                    heap.push(MinKey(nd, 0.0, m));
                }
            });
        }
        dist
    }

    fn centre(&self, k: usize) -> [f64; 2] {
        let c = self.map.grid_centre(k);
        [c.x, c.y]
    }
}

/// A min-heap entry: smallest first key, then second, then index.
#[derive(PartialEq)]
struct MinKey(f64, f64, usize);
impl Eq for MinKey {}
impl Ord for MinKey {
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.total_cmp(&self.0)
            .then(o.1.total_cmp(&self.1))
            .then(o.2.cmp(&self.2))
    }
}
impl PartialOrd for MinKey {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

/// One search label: its cell, costs so far and parent label.
struct Label {
    cell: usize,
    g1: f64,
    g2: f64,
    parent: usize,
}

/// The exact (length, cost) Pareto front of the 8-connected grid between the cells that
/// hold `start` and `goal` (see the module docs), by increasing length.
///
/// # Errors
/// [`ReferenceError::Endpoint`]-like failures are reported as [`ReferenceError::NoRoute`]
/// when start or goal is outside the map or in a cell that is not traversable, or no route
/// joins them.
pub fn grid_front(
    map: &CostMap,
    start: [f64; 2],
    goal: [f64; 2],
) -> Result<Vec<GridFrontPoint>, ReferenceError> {
    grid_front_with(map, start, goal, Neighbourhood::Eight)
}

/// [`grid_front`] over the grid of `neighbourhood`: the 8 nearest cells, or also those 2
/// or 3 cells away ([`Neighbourhood`]), whose routes come within 2.8 % or 1.4 % of
/// any-angle lengths. A longer move is allowed when every cell its segment touches is
/// traversable, and costs the exact line integral along it.
///
/// # Errors
/// As [`grid_front`].
pub fn grid_front_with(
    map: &CostMap,
    start: [f64; 2],
    goal: [f64; 2],
    neighbourhood: Neighbourhood,
) -> Result<Vec<GridFrontPoint>, ReferenceError> {
    let grid = Grid {
        map,
        w: map.width() as i64,
        h: map.height() as i64,
        neighbourhood,
    };
    let cell_of = |p: [f64; 2]| -> Option<usize> {
        let (res, o) = (map.resolution(), map.origin());
        let (u, v) = ((p[0] - o[0]) / res, (p[1] - o[1]) / res);
        if !(u.is_finite() && v.is_finite()) {
            return None;
        }
        let (x, y) = (
            (u.floor() as i64).min(grid.w - 1),
            (v.floor() as i64).min(grid.h - 1),
        );
        grid.cost(x, y).map(|_| (y * grid.w + x) as usize)
    };
    let (Some(s), Some(g)) = (cell_of(start), cell_of(goal)) else {
        return Err(ReferenceError::NoRoute);
    };
    let h1 = grid.distances_to(g, 0);
    let h2 = grid.distances_to(g, 1);
    if !h1[s].is_finite() {
        return Err(ReferenceError::NoRoute);
    }
    let n = (grid.w * grid.h) as usize;
    let mut g2_min = vec![f64::INFINITY; n];
    let mut labels: Vec<Label> = vec![Label {
        cell: s,
        g1: 0.0,
        g2: 0.0,
        parent: usize::MAX,
    }];
    let mut open = BinaryHeap::new();
    open.push(MinKey(h1[s], h2[s], 0));
    let mut found: Vec<usize> = Vec::new();
    while let Some(MinKey(_, f2, li)) = open.pop() {
        let (cell, g1, g2) = (labels[li].cell, labels[li].g1, labels[li].g2);
        if g2 >= g2_min[cell] || f2 >= g2_min[g] {
            continue;
        }
        g2_min[cell] = g2;
        if cell == g {
            found.push(li);
            continue;
        }
        let mut next: Vec<(usize, f64, f64)> = Vec::with_capacity(neighbourhood.moves());
        grid.moves(cell, |m, len, cost| next.push((m, len, cost)));
        for (m, len, cost) in next {
            let (ng1, ng2) = (g1 + len, g2 + cost);
            let nf2 = ng2 + h2[m];
            if ng2 >= g2_min[m] || nf2 >= g2_min[g] {
                continue;
            }
            labels.push(Label {
                cell: m,
                g1: ng1,
                g2: ng2,
                parent: li,
            });
            open.push(MinKey(ng1 + h1[m], nf2, labels.len() - 1));
        }
    }
    // Labels reach the goal by increasing f1 and decreasing cost, but two routes of the
    // same length (diagonal and straight moves in another order) can differ in f1 by a
    // rounding: the costlier one, popped first, is dominated up to that rounding.
    let tol = |len: f64| 1e-9 * (1.0 + len);
    let found: Vec<usize> = (0..found.len())
        .filter(|&i| {
            found
                .get(i + 1)
                .is_none_or(|&n| labels[n].g1 > labels[found[i]].g1 + tol(labels[found[i]].g1))
        })
        .map(|i| found[i])
        .collect();
    Ok(found
        .into_iter()
        .map(|li| {
            let mut cells = vec![];
            let mut at = li;
            while at != usize::MAX {
                cells.push(labels[at].cell);
                at = labels[at].parent;
            }
            cells.reverse();
            GridFrontPoint {
                length: labels[li].g1,
                cost: labels[li].g2,
                waypoints: cells.into_iter().map(|k| grid.centre(k)).collect(),
            }
        })
        .collect())
}

/// The hypervolume of (length, cost) `points` over that of the grid front `front`, both
/// against the reference point 1.1 × the front's largest length and largest cost (the
/// yardstick of cost-map plans); NaN when the front is empty.
pub fn grid_hypervolume_ratio(points: &[[f64; 2]], front: &[GridFrontPoint]) -> f64 {
    let Some(reference) = grid_reference_point(front) else {
        return f64::NAN;
    };
    let exact: Vec<[f64; 2]> = front.iter().map(|p| [p.length, p.cost]).collect();
    let hv = |p: &[[f64; 2]]| imoabc_core::indicators::hypervolume(p, &reference).unwrap_or(0.0);
    hv(points) / hv(&exact)
}

/// 1.1 × the grid front's largest length and largest cost; `None` for an empty front.
pub fn grid_reference_point(front: &[GridFrontPoint]) -> Option<[f64; 2]> {
    if front.is_empty() {
        return None;
    }
    let max = |f: fn(&GridFrontPoint) -> f64| front.iter().map(f).fold(f64::MIN, f64::max);
    Some([1.1 * max(|p| p.length), 1.1 * max(|p| p.cost)])
}
