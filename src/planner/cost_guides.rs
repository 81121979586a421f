//! Guides that see a cost map (ARCHITECTURE.md, "Objectives"): the supported points of
//! the (length, cost) front of the 16-connected grid, found as weighted-sum shortest paths
//! by dichotomic search over the weights (Aneja and Nair, "Bicriteria transportation
//! problem", Management Science 1979), then paths round the other side of them and
//! via paths through the cells between them (the best path through a cell for a weighted
//! sum, from the shortest-path trees of start and goal; the alternative-route method of
//! road networks), which reach the front's unsupported points; each made any-angle by
//! shortcuts that never raise its own weighted sum (the cost of a shortcut is its exact
//! line integral).
//!
//! This is the planner's own search; the exact grid front (`reference::grid_front`, BOA*)
//! stays an independent yardstick that the planner never calls.

use crate::objectives::{RouteObjective, RouteView};
use imoabc_geometry::{CostMap, Neighbourhood, ObstacleMap, Point, LETHAL, MAX_GRADED};
use rayon::prelude::*;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// The most weighted-sum searches a plan spends on guides.
pub const MAX_SEARCHES: usize = 24;

/// The weighted sums whose shortest-path trees give the via paths ([`via_paths`]): two
/// full searches each.
const VIA_WEIGHTS: usize = 3;

/// The most via paths a plan's guides take.
const VIA_PATHS: usize = 16;

/// A shortcut search from one waypoint gives up after this many grid steps that do not
/// give a valid shortcut in a row.
const PATIENCE: usize = 12;

/// The grid the guides search: 16-connected (the 8 neighbours and the knight moves), whose
/// routes come within 2.8 % of any-angle lengths where the 8-connected grid's are up to
/// 8.2 % longer. Its weighted-sum routes keep to the middle of a corridor at a length the
/// 8-connected grid reaches only along a wall, so the guides start nearer the any-angle
/// front (the book's "Cost maps" page has the measurements; 32 neighbours gained no more
/// on most maps at twice the time).
const GUIDE_NEIGHBOURHOOD: Neighbourhood = Neighbourhood::Sixteen;

/// A weighted-sum shortest path of the grid: its cells and its (length, cost).
#[derive(Clone, Debug)]
struct GridPath {
    cells: Vec<usize>,
    length: f64,
    cost: f64,
    /// The weights it is shortest for: (length weight, cost weight).
    weights: (f64, f64),
}

/// A min-heap entry: smallest key first, then index.
#[derive(PartialEq)]
struct MinKey(f64, usize);
impl Eq for MinKey {}
impl Ord for MinKey {
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.total_cmp(&self.0).then(o.1.cmp(&self.1))
    }
}
impl PartialOrd for MinKey {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

/// The shortest path of `wl·length + wc·cost` from cell `from` to cell `to` (ties broken
/// by the smaller cell index, so the path is a function of its inputs), `None` when `to`
/// cannot be reached.
fn weighted_path(costs: &CostMap, from: usize, to: usize, wl: f64, wc: f64) -> Option<GridPath> {
    weighted_path_avoiding(costs, from, to, wl, wc, None)
}

/// [`weighted_path`] where entering a cell marked in `avoid.0` costs `avoid.1` times the
/// move's length more (the path's reported length and cost are the true ones).
fn weighted_path_avoiding(
    costs: &CostMap,
    from: usize,
    to: usize,
    wl: f64,
    wc: f64,
    avoid: Option<(&[bool], f64)>,
) -> Option<GridPath> {
    let n = costs.width() * costs.height();
    let mut dist = vec![f64::INFINITY; n];
    let mut parent = vec![usize::MAX; n];
    let mut heap = BinaryHeap::new();
    // A*: `wl` times the straight distance to `to` never exceeds the rest of the weighted
    // sum (costs and penalties are not negative), and a move lowers it by no more than
    // the move's own weighted length, so the first time `to` is taken its path is
    // shortest.
    let target = costs.grid_centre(to);
    let h = |m: usize| wl * (costs.grid_centre(m) - target).norm();
    dist[from] = 0.0;
    heap.push(MinKey(h(from), from));
    while let Some(MinKey(f, k)) = heap.pop() {
        let d = dist[k];
        if f > d + h(k) {
            continue;
        }
        if k == to {
            break;
        }
        costs.neighbourhood_moves(k, GUIDE_NEIGHBOURHOOD, |m, len, cost| {
            let penalty = avoid.map_or(0.0, |(cells, p)| if cells[m] { p * len } else { 0.0 });
            let nd = d + wl * len + wc * cost + penalty;
            if nd < dist[m] {
                dist[m] = nd;
                parent[m] = k;
                heap.push(MinKey(nd + h(m), m));
            }
        });
    }
    if dist[to] == f64::INFINITY {
        return None;
    }
    let mut cells = vec![to];
    while let Some(&k) = cells.last() {
        if k == from {
            break;
        }
        cells.push(parent[k]);
    }
    cells.reverse();
    let (mut length, mut cost) = (0.0, 0.0);
    for w in cells.windows(2) {
        costs.neighbourhood_moves(w[0], GUIDE_NEIGHBOURHOOD, |m, len, c| {
            if m == w[1] {
                length += len;
                cost += c;
            }
        });
    }
    Some(GridPath {
        cells,
        length,
        cost,
        weights: (wl, wc),
    })
}

/// The supported points of the grid's (length, cost) front between cells `from` and `to`,
/// by increasing length: the two lexicographic extremes, then, between each pair of
/// neighbours `a`, `b`, the shortest path for the weights `(c_a − c_b, l_b − l_a)` that
/// make both equally good, kept when it is better than both (a new supported point).
/// At most [`MAX_SEARCHES`] searches, run a level at a time in parallel.
fn supported_paths(costs: &CostMap, from: usize, to: usize) -> Vec<GridPath> {
    // A tiny weight on the other objective picks the best of the ties.
    let tie = 1e-6;
    let extremes: Vec<Option<GridPath>> = [(1.0, tie), (tie, 1.0)]
        .par_iter()
        .map(|&(wl, wc)| weighted_path(costs, from, to, wl, wc))
        .collect();
    let [Some(shortest), Some(cheapest)] = [extremes[0].clone(), extremes[1].clone()] else {
        return Vec::new();
    };
    let mut found = vec![shortest.clone()];
    if cheapest.cost < shortest.cost && cheapest.length > shortest.length {
        found.push(cheapest);
    }
    let mut searches = 2;
    let mut pending: Vec<(usize, usize)> = if found.len() == 2 {
        vec![(0, 1)]
    } else {
        vec![]
    };
    while !pending.is_empty() && searches < MAX_SEARCHES {
        pending.truncate(MAX_SEARCHES - searches);
        searches += pending.len();
        let results: Vec<Option<GridPath>> = pending
            .par_iter()
            .map(|&(a, b)| {
                let (pa, pb) = (&found[a], &found[b]);
                weighted_path(costs, from, to, pa.cost - pb.cost, pb.length - pa.length)
            })
            .collect();
        let mut next = Vec::new();
        for (&(a, b), result) in pending.iter().zip(results) {
            let Some(p) = result else { continue };
            let (pa, pb) = (&found[a], &found[b]);
            let (wl, wc) = (pa.cost - pb.cost, pb.length - pa.length);
            let value = wl * p.length + wc * p.cost;
            let edge = wl * pa.length + wc * pa.cost;
            if value < edge * (1.0 - 1e-9) {
                let k = found.len();
                found.push(p);
                next.push((a, k));
                next.push((k, b));
            }
        }
        pending = next;
    }
    found.sort_by(|a, b| a.length.total_cmp(&b.length));
    found
}

/// A weighted-sum shortest-path tree from one cell (the moves are symmetric, so it serves
/// paths to the cell too): per cell its weighted distance, the length and cost of its tree
/// path, and its parent.
struct Tree {
    dist: Vec<f64>,
    length: Vec<f64>,
    cost: Vec<f64>,
    parent: Vec<u32>,
}

impl Tree {
    /// The tree of `wl·length + wc·cost` from `root` over the whole grid.
    fn new(costs: &CostMap, root: usize, wl: f64, wc: f64) -> Self {
        let n = costs.width() * costs.height();
        let mut t = Tree {
            dist: vec![f64::INFINITY; n],
            length: vec![0.0; n],
            cost: vec![0.0; n],
            parent: vec![u32::MAX; n],
        };
        let mut heap = BinaryHeap::new();
        t.dist[root] = 0.0;
        heap.push(MinKey(0.0, root));
        while let Some(MinKey(d, k)) = heap.pop() {
            if d > t.dist[k] {
                continue;
            }
            let (lk, ck) = (t.length[k], t.cost[k]);
            costs.neighbourhood_moves(k, GUIDE_NEIGHBOURHOOD, |m, len, cost| {
                let nd = d + wl * len + wc * cost;
                if nd < t.dist[m] {
                    t.dist[m] = nd;
                    t.length[m] = lk + len;
                    t.cost[m] = ck + cost;
                    t.parent[m] = k as u32;
                    heap.push(MinKey(nd, m));
                }
            });
        }
        t
    }

    /// The cells from `v` up the tree to its root.
    fn path_up(&self, v: usize) -> Vec<usize> {
        let mut cells = vec![v];
        let mut k = v;
        while self.parent[k] != u32::MAX {
            k = self.parent[k] as usize;
            cells.push(k);
        }
        cells
    }
}

/// The non-dominated `(length, cost, ...)` entries of `entries`, one per (length, cost)
/// up to rounding, by increasing length; `keep` drops those some other path dominates.
fn non_dominated<T: Copy>(
    mut entries: Vec<(f64, f64, T)>,
    keep: impl Fn(f64, f64) -> bool,
    tie: impl Fn(&T, &T) -> Ordering,
) -> Vec<(f64, f64, T)> {
    entries.sort_by(|x, y| {
        x.0.total_cmp(&y.0)
            .then(x.1.total_cmp(&y.1))
            .then_with(|| tie(&x.2, &y.2))
    });
    let mut out: Vec<(f64, f64, T)> = Vec::new();
    for x in entries {
        let clearer = out
            .last()
            .is_none_or(|f| x.1 < f.1 - 1e-9 * (1.0 + f.1.abs()));
        if clearer && keep(x.0, x.1) {
            out.push(x);
        }
    }
    out
}

/// `n` entries spread evenly over `entries` (all of them when there are no more).
fn spread<T: Clone>(entries: &[T], n: usize) -> Vec<T> {
    if entries.len() <= n {
        return entries.to_vec();
    }
    (0..n)
        .map(|i| entries[i * entries.len() / n].clone())
        .collect()
}

/// Up to `budget` via-cell paths: for a weighted sum, the best path from `from` through a
/// cell `v` to `to`, joined from the two shortest-path trees at `v` (how alternative
/// routes are found on road networks). Those whose (length, cost) no path of `found` and
/// no other via path dominates are routes along other streets where the front is not
/// convex, between the supported points that weighted sums alone find. The weights are
/// those of `VIA_WEIGHTS` of `found`'s paths spread along it, one at a time (two trees in
/// memory).
fn via_paths(
    costs: &CostMap,
    from: usize,
    to: usize,
    found: &[GridPath],
    budget: usize,
) -> Vec<GridPath> {
    let weights: Vec<(f64, f64)> = spread(found, VIA_WEIGHTS)
        .iter()
        .map(|p| p.weights)
        .collect();
    let beaten = |l: f64, c: f64| found.iter().any(|p| p.length <= l && p.cost <= c);
    let mut candidates: Vec<(f64, f64, usize)> = Vec::new();
    let mut paths: Vec<GridPath> = Vec::new();
    for &(wl, wc) in &weights {
        let (a, b) = rayon::join(
            || Tree::new(costs, from, wl, wc),
            || Tree::new(costs, to, wl, wc),
        );
        let via: Vec<(f64, f64, usize)> = (0..a.dist.len())
            .filter(|&v| a.dist[v].is_finite() && b.dist[v].is_finite())
            .map(|v| (a.length[v] + b.length[v], a.cost[v] + b.cost[v], v))
            .collect();
        for (length, cost, v) in spread(
            &non_dominated(via, |l, c| !beaten(l, c), usize::cmp),
            budget,
        ) {
            let mut cells = a.path_up(v);
            cells.reverse();
            cells.extend(b.path_up(v).into_iter().skip(1));
            candidates.push((length, cost, paths.len()));
            paths.push(GridPath {
                cells,
                length,
                cost,
                weights: (wl, wc),
            });
        }
    }
    spread(&non_dominated(candidates, |_, _| true, usize::cmp), budget)
        .into_iter()
        .map(|(_, _, i)| paths[i].clone())
        .collect()
}

/// Up to `budget` paths that avoid the cells of the supported ones: between each pair of
/// neighbouring supported paths (and at either end) the same weighted sum with every cell
/// of the two paths made dearer by half the pair's mean weighted cost per unit length, so
/// the search goes round the other side of an obstacle (another homotopy class, where the
/// front's unsupported points lie). Kept when no supported path dominates it.
fn alternative_paths(
    costs: &CostMap,
    from: usize,
    to: usize,
    supported: &[GridPath],
    budget: usize,
) -> Vec<GridPath> {
    let n = costs.width() * costs.height();
    let pairs: Vec<(usize, usize)> = (0..supported.len())
        .map(|i| (i, (i + 1).min(supported.len() - 1)))
        .take(budget)
        .collect();
    pairs
        .par_iter()
        .filter_map(|&(a, b)| {
            let (pa, pb) = (&supported[a], &supported[b]);
            let (wl, wc) = if a == b {
                pa.weights
            } else {
                (pa.cost - pb.cost, pb.length - pa.length)
            };
            let mut avoid = vec![false; n];
            for &k in pa.cells.iter().chain(&pb.cells) {
                avoid[k] = true;
            }
            avoid[from] = false;
            avoid[to] = false;
            let per_length = 0.5 * (wl * (pa.length + pb.length) + wc * (pa.cost + pb.cost))
                / (pa.length + pb.length).max(1e-12);
            let p = weighted_path_avoiding(costs, from, to, wl, wc, Some((&avoid, per_length)))?;
            let dominated = supported
                .iter()
                .any(|s| s.length <= p.length && s.cost <= p.cost);
            (!dominated).then_some(GridPath {
                weights: (wl, wc),
                ..p
            })
        })
        .collect()
}

/// The any-angle route of grid path `path` from `start` to `goal`: from each waypoint, the
/// farthest later cell centre reachable by a collision-free segment whose weighted sum
/// (the path's own weights; the segment's exact cost integral) is no more than the grid
/// path's between the two.
fn shortcut(
    map: &ObstacleMap,
    costs: &CostMap,
    path: &GridPath,
    start: Point,
    goal: Point,
) -> Vec<Point> {
    let (wl, wc) = path.weights;
    let mut points: Vec<Point> = Vec::with_capacity(path.cells.len() + 2);
    points.push(start);
    points.extend(path.cells.iter().map(|&k| costs.grid_centre(k)));
    points.push(goal);
    points.dedup();
    // The weighted sum along the polyline, prefix by prefix.
    let weighted = |a: Point, b: Point| wl * (b - a).norm() + wc * costs.segment_integral(a, b);
    let mut prefix = vec![0.0; points.len()];
    for i in 1..points.len() {
        prefix[i] = prefix[i - 1] + weighted(points[i - 1], points[i]);
    }
    let tolerance = 1e-9 * prefix[points.len() - 1].abs().max(1e-12);
    let mut out = vec![points[0]];
    let mut i = 0;
    while i + 1 < points.len() {
        let mut best = i + 1;
        let mut misses = 0;
        for j in i + 2..points.len() {
            let ok = !map.segment_collides(points[i], points[j])
                && weighted(points[i], points[j]) <= prefix[j] - prefix[i] + tolerance;
            if ok {
                best = j;
                misses = 0;
            } else {
                misses += 1;
                if misses > PATIENCE {
                    break;
                }
            }
        }
        out.push(points[best]);
        i = best;
    }
    out
}

/// The cost map that guides see for an [`additive`](RouteObjective::additive) objective
/// without one of its own: in every free cell of `map`'s raster, the objective of a
/// segment a quarter cell either side of the centre, per unit length (its density there),
/// scaled so that the largest density is 252; obstacle cells [`LETHAL`]. `None` for
/// polygon maps or a field without positive finite densities. The guides only search it:
/// routes are scored by the objective itself.
pub fn probed_cost_map(
    map: &ObstacleMap,
    objective: &dyn RouteObjective,
    safety_cap: f64,
) -> Option<CostMap> {
    let grid = map.occupancy()?;
    let (w, h, res, o) = (
        grid.width(),
        grid.height(),
        grid.resolution(),
        grid.origin(),
    );
    let densities: Vec<f64> = (0..w * h)
        .into_par_iter()
        .map(|i| {
            if grid.cells()[i] {
                return f64::NAN;
            }
            let (col, row) = (i % w, i / w);
            let y = o[1] + ((h - 1 - row) as f64 + 0.5) * res;
            let x = o[0] + (col as f64 + 0.5) * res;
            let probe = [Point::new(x - 0.25 * res, y), Point::new(x + 0.25 * res, y)];
            objective.evaluate(&RouteView::new(map, &probe, safety_cap)) / (0.5 * res)
        })
        .collect();
    let top = densities
        .iter()
        .copied()
        .filter(|d| d.is_finite())
        .fold(0.0, f64::max);
    if top <= 0.0 || densities.iter().any(|d| d.is_infinite()) {
        return None;
    }
    let cells = densities
        .iter()
        .map(|&d| {
            if d.is_nan() {
                LETHAL
            } else {
                (d.max(0.0) / top * f64::from(MAX_GRADED)).round() as u8
            }
        })
        .collect();
    CostMap::new(w, h, cells, res, o).ok()
}

/// Guides for plans with a cost objective: the any-angle forms of the supported points of
/// the grid's (length, cost) front from `start` to `goal` (see the module docs), by
/// increasing length, then of the paths that avoid them ([`alternative_paths`]), each
/// collision-free on `map`; empty when start or goal lies in no traversable cell or none
/// joins them.
pub fn cost_guides(
    map: &ObstacleMap,
    costs: &CostMap,
    start: Point,
    goal: Point,
) -> Vec<Vec<Point>> {
    let (Some(from), Some(to)) = (costs.grid_cell(start), costs.grid_cell(goal)) else {
        return Vec::new();
    };
    let mut paths = supported_paths(costs, from, to);
    if paths.is_empty() {
        return Vec::new();
    }
    let alternatives = alternative_paths(costs, from, to, &paths, MAX_SEARCHES);
    paths.extend(alternatives);
    let vias = via_paths(costs, from, to, &paths, VIA_PATHS);
    paths.extend(vias);
    paths
        .par_iter()
        .map(|p| shortcut(map, costs, p, start, goal))
        .filter(|route| !map.polyline_collides(route))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::polyline;

    /// A 9 × 5 corridor whose middle row is expensive: the shortest route crosses it, the
    /// cheapest goes round by the cheap rows.
    fn striped() -> (CostMap, ObstacleMap) {
        let (w, h) = (9, 5);
        let mut cells = vec![0u8; w * h];
        for col in 1..w - 1 {
            cells[2 * w + col] = 200; // the middle row (row 2 from the top)
        }
        let costs = CostMap::new(w, h, cells, 1.0, [0.0, 0.0]).unwrap();
        let map = ObstacleMap::from_cost_map(&costs).unwrap();
        (costs, map)
    }

    /// The centres of the striped map's opposite corner cells, (0.5, 0.5) and (8.5, 4.5),
    /// and those cells.
    fn corners(costs: &CostMap) -> ((Point, Point), (usize, usize)) {
        let (start, goal) = (Point::new(0.5, 0.5), Point::new(8.5, 4.5));
        let cells = (
            costs.grid_cell(start).unwrap(),
            costs.grid_cell(goal).unwrap(),
        );
        ((start, goal), cells)
    }

    #[test]
    fn weighted_paths_trade_length_for_cost() {
        let (costs, _) = striped();
        let (from, to) = (costs.grid_cell(Point::new(4.5, 2.5)).unwrap(), 0);
        let short = weighted_path(&costs, from, to, 1.0, 1e-6).unwrap();
        let cheap = weighted_path(&costs, from, to, 1e-6, 1.0).unwrap();
        assert!(short.length <= cheap.length && short.cost >= cheap.cost);
        // From the centre of the expensive row (4.5, 2.5) to the corner cell (0, 0): two
        // knight moves (−2, −1), the first with half its length in the dear row (cells
        // (4, 2) and (3, 2), a quarter each): length 2√5, cost 200 · √5 / 2.
        let r5 = 5f64.sqrt();
        assert_eq!(short.cells, vec![from, 11, 0]);
        assert!((short.length - 2.0 * r5).abs() < 1e-12, "{short:?}");
        assert!((short.cost - 100.0 * r5).abs() < 1e-9, "{short:?}");
        // The cheapest leaves the row straight down: half of one cell at 200.
        assert!((cheap.cost - 100.0).abs() < 1e-9, "{cheap:?}");
    }

    /// Three streets from the left column to the right one, walled apart: the middle row
    /// (length 14, cost 200 a cell), row 6 (two cells up and back: longer, 120 a cell) and
    /// row 8 (longer still, free). Row 6's route lies above the line through the other two
    /// in the (length, cost) plane, so no weighted sum finds it; a via path does.
    fn three_streets() -> (CostMap, usize, usize) {
        let (w, h) = (15usize, 9usize);
        let mut cells = vec![254u8; w * h];
        for y in 4..h {
            for x in 0..w {
                let c = match y {
                    4 => 200,
                    6 => 120,
                    8 => 0,
                    _ if x == 0 || x == w - 1 => 0,
                    _ => 254,
                };
                cells[(h - 1 - y) * w + x] = c;
            }
        }
        let cost = CostMap::new(w, h, cells, 1.0, [0.0, 0.0]).unwrap();
        (cost, 4 * w, 4 * w + w - 1)
    }

    /// The street a path runs along: the row of its middle cell.
    fn street(costs: &CostMap, p: &GridPath) -> usize {
        p.cells[p.cells.len() / 2] / costs.width()
    }

    #[test]
    fn non_dominated_keeps_one_entry_per_pair_up_to_rounding() {
        let entries = vec![
            (4.0, 1.0, 'f'),
            (1.0, 5.0, 'b'),
            (1.0, 5.0, 'a'),
            (2.0, 4.0, 'd'),
            (2.0, 3.0, 'c'),
            (3.0, 3.0, 'e'),
            (5.0, 1.0 - 1e-9, 'g'),
            (6.0, 0.5, 'h'),
        ];
        let got = non_dominated(entries.clone(), |_, _| true, char::cmp);
        // 'b' ties 'a' (the tie-break keeps 'a'), 'd' and 'e' are dominated, 'g' is below
        // 'f' by less than the rounding tolerance 1e-9 × (1 + 1).
        assert_eq!(
            got,
            vec![
                (1.0, 5.0, 'a'),
                (2.0, 3.0, 'c'),
                (4.0, 1.0, 'f'),
                (6.0, 0.5, 'h')
            ]
        );
        // `keep` drops entries; what follows is measured against what was kept ('e' is
        // kept once 'c' is not).
        let kept = non_dominated(entries, |l, _| l != 2.0, char::cmp);
        assert_eq!(kept.iter().map(|e| e.2).collect::<String>(), "aefh");
        // The tolerance is relative to 1 + |cost|: at cost 0.5 it is 1.5e-9.
        let small = vec![
            (1.0, 0.5, 'x'),
            (2.0, 0.5 - 1e-9, 'y'),
            (3.0, 0.5 - 2e-9, 'z'),
        ];
        let got = non_dominated(small, |_, _| true, char::cmp);
        assert_eq!(got.iter().map(|e| e.2).collect::<String>(), "xz");
        // At cost 0 it is 1e-9, and an entry exactly that much lower is within it.
        let zero = vec![(1.0, 0.0, 'x'), (2.0, -1e-9, 'y')];
        assert_eq!(non_dominated(zero, |_, _| true, char::cmp).len(), 1);
    }

    #[test]
    fn spread_takes_evenly_spaced_entries() {
        let ten: Vec<usize> = (0..10).collect();
        assert_eq!(spread(&ten, 4), vec![0, 2, 5, 7]);
        assert_eq!(spread(&ten, 10), ten);
        assert_eq!(spread(&[1, 2], 4), vec![1, 2]);
        assert_eq!(spread(&ten, 1), vec![0]);
    }

    #[test]
    fn via_paths_find_the_street_no_weighted_sum_finds() {
        let (costs, from, to) = three_streets();
        let supported = supported_paths(&costs, from, to);
        let streets: Vec<usize> = supported.iter().map(|p| street(&costs, p)).collect();
        assert_eq!(streets, vec![4, 8], "{supported:?}");
        let vias = via_paths(&costs, from, to, &supported, VIA_PATHS);
        assert!(vias.iter().any(|p| street(&costs, p) == 6), "{vias:?}");
        for p in &vias {
            // A chain of moves from `from` to `to` whose sums are the reported values, that
            // no supported path and no other via path dominates.
            assert_eq!((p.cells[0], *p.cells.last().unwrap()), (from, to));
            let (mut length, mut cost) = (0.0, 0.0);
            for w in p.cells.windows(2) {
                let mut step = None;
                costs.neighbourhood_moves(w[0], GUIDE_NEIGHBOURHOOD, |m, l, c| {
                    if m == w[1] {
                        step = Some((l, c));
                    }
                });
                let (l, c) = step.expect("consecutive cells are a move");
                length += l;
                cost += c;
            }
            assert!((length - p.length).abs() < 1e-9 && (cost - p.cost).abs() < 1e-6);
            let beats =
                |q: &GridPath| q.length <= p.length && q.cost <= p.cost && !std::ptr::eq(q, p);
            assert!(!supported.iter().chain(&vias).any(beats), "{p:?}");
        }
    }

    #[test]
    fn supported_paths_are_mutually_non_dominated_and_sorted() {
        let (costs, _) = striped();
        let (_, (from, to)) = corners(&costs);
        let paths = supported_paths(&costs, from, to);
        assert!(paths.len() >= 2, "{paths:?}");
        for w in paths.windows(2) {
            assert!(w[0].length < w[1].length && w[0].cost > w[1].cost, "{w:?}");
        }
    }

    #[test]
    fn alternatives_are_new_routes_no_supported_one_dominates() {
        // A 9 × 9 open map with a 3 × 3 block in the middle and costs rising to the left:
        // routes pass the block on either side or squeeze along the cheap right edge.
        let (w, h) = (9, 9);
        let mut cells = vec![0u8; w * h];
        for row in 0..h {
            for col in 0..w {
                cells[row * w + col] = if (3..6).contains(&row) && (3..6).contains(&col) {
                    254
                } else {
                    (10 * (8 - col)) as u8
                };
            }
        }
        let costs = CostMap::new(w, h, cells, 1.0, [0.0, 0.0]).unwrap();
        let from = costs.grid_cell(Point::new(4.5, 0.5)).unwrap();
        let to = costs.grid_cell(Point::new(4.5, 8.5)).unwrap();
        let supported = supported_paths(&costs, from, to);
        let alternatives = alternative_paths(&costs, from, to, &supported, 8);
        assert!(!alternatives.is_empty());
        for a in &alternatives {
            assert!(!supported
                .iter()
                .any(|s| s.length <= a.length && s.cost <= a.cost));
            assert!(supported.iter().all(|s| s.cells != a.cells));
            assert_eq!((a.cells[0], *a.cells.last().unwrap()), (from, to));
        }
    }

    /// A field of density x + 1 (at a cell's centre), as an additive objective.
    struct Ramp;
    impl RouteObjective for Ramp {
        fn name(&self) -> &str {
            "ramp"
        }
        fn evaluate(&self, route: &RouteView<'_>) -> f64 {
            route
                .points()
                .windows(2)
                .map(|w| (w[1] - w[0]).norm() * (0.5 * (w[0].x + w[1].x) + 1.0))
                .sum()
        }
        fn additive(&self) -> bool {
            true
        }
    }

    #[test]
    fn probed_fields_scale_the_densities_to_252_and_mark_obstacles_lethal() {
        let mut mask = vec![false; 4 * 2];
        mask[0] = true; // top-left cell
        let map = ObstacleMap::from_mask(4, 2, &mask, 1.0, [0.0, 0.0]).unwrap();
        let probed = probed_cost_map(&map, &Ramp, 10.0).unwrap();
        // Densities 1.5, 2.5, 3.5, 4.5 by column; 4.5 is 252.
        let scaled = |d: f64| (d / 4.5 * 252.0).round() as u8;
        assert_eq!(
            probed.cells(),
            &[
                LETHAL,
                scaled(2.5),
                scaled(3.5),
                252,
                scaled(1.5),
                scaled(2.5),
                scaled(3.5),
                252
            ]
        );
    }

    #[test]
    fn shortcuts_join_start_and_goal_straight_when_that_is_cheaper() {
        let (costs, map) = striped();
        let ((start, goal), (from, to)) = corners(&costs);
        // For length (cost a tie-break) the straight segment is the route.
        let short = weighted_path(&costs, from, to, 1.0, 1e-6).unwrap();
        assert_eq!(
            shortcut(&map, &costs, &short, start, goal),
            vec![start, goal]
        );
        // For cost the route keeps off the dear row: cost 0, as the grid path's. The grid
        // path climbs column 0 to the free end of the dear row, steps diagonally onto the
        // row above, runs along it and ends with a knight move: 2 + √2 + 5 + √5. The
        // shortcuts join the diagonal's end to the goal straight: 2 + √2 + √50.
        let cheap = weighted_path(&costs, from, to, 1e-6, 1.0).unwrap();
        assert_eq!(cheap.cost, 0.0);
        let (r2, r5) = (2f64.sqrt(), 5f64.sqrt());
        assert!((cheap.length - (7.0 + r2 + r5)).abs() < 1e-12, "{cheap:?}");
        let route = shortcut(&map, &costs, &cheap, start, goal);
        let expected =
            [(0.5, 0.5), (0.5, 2.5), (1.5, 3.5), (8.5, 4.5)].map(|(x, y)| Point::new(x, y));
        assert_eq!(route, expected);
        assert_eq!(costs.polyline_integral(&route), 0.0);
        let length = polyline::length(&route);
        assert!(
            (length - (2.0 + r2 + 50f64.sqrt())).abs() < 1e-12,
            "{length}"
        );
    }

    #[test]
    fn shortcuts_never_raise_the_weighted_sum_and_stay_collision_free() {
        let (costs, map) = striped();
        let ((start, goal), (from, to)) = corners(&costs);
        for p in supported_paths(&costs, from, to) {
            let route = shortcut(&map, &costs, &p, start, goal);
            assert!(!map.polyline_collides(&route));
            let (wl, wc) = p.weights;
            let length = polyline::length(&route);
            let value = wl * length + wc * costs.polyline_integral(&route);
            assert!(value <= wl * p.length + wc * p.cost + 1e-9, "{route:?}");
            assert!(route.len() < p.cells.len() + 2);
        }
    }
}
