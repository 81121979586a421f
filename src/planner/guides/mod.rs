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
//!
//! The parts: `lattice` builds the clearance lattice and `search` finds its widest and
//! shortest routes; `candidates` makes one guide per threshold and drops near-duplicates;
//! `pull` string-pulls routes; `corridor` raises a guide within its corridor and `knees`
//! finds the corridors whose tops are worth raising to.

mod beside;
mod candidates;
mod corridor;
mod guide;
mod knees;
mod lattice;
mod pull;
mod search;

use rayon::prelude::*;

use imoabc_geometry::{ObstacleMap, Point};

use crate::roadmap::VisibilityGraph;
use beside::corridors_beside_widest;
use candidates::{add_distinct, lattice_candidates};
use corridor::{inflate_to_top_near, shortest_corridor, INFLATE_LEVELS};
pub use guide::{Guide, Guides};
use knees::corridor_tops;
use lattice::ClearanceLattice;
pub(crate) use pull::pull;
use pull::short_enough;

/// Largest raster side that also gets the lattice of cell corners.
const MAX_CORNER_LATTICE_SIDE: usize = 256;

/// Most points a guide may have, or twice the shortest guide's when that is more (a
/// perfect maze's routes turn hundreds of times, a point per turn); a longer one is
/// string-pulled at a slightly lower clearance, and dropped if it stays too long (every
/// guide sets the encoding's dimension). On `maps/real/narrow-maze.png` (1-wide
/// corridors) the shortest guide has 330 points and the only safe one, through the
/// corridors' middles, 374: a fixed 256 left the front at safety 0.
const MAX_GUIDE_POINTS: usize = 256;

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
        add_distinct(&mut guides, candidates, 0.5 * lattice.cell);
    }
    // Above the lattice's bottleneck (which diagonal streets and pooled blocks cost up to a
    // cell): inflate the widest guide's corridor as far as it goes (at most to the
    // endpoints' clearance), with guides evenly up to there.
    let coarsest = lattices.iter().map(|l| l.cell).fold(0.0, f64::max);
    let safest = |guides: &[Guide]| {
        guides
            .iter()
            .max_by(|a, b| a.clearance.total_cmp(&b.clearance))
            .filter(|g| g.clearance > 0.0)
            .cloned()
    };
    if let Some(top) = safest(&guides) {
        let bound = top.clearance + coarsest;
        let levels = INFLATE_LEVELS / 2;
        guides.extend(inflate_to_top_near(map, &top, bound, end_clearance, levels));
    }
    // A corridor the lattice takes for no wider than the widest may be wider in truth:
    // those beside it (see `beside`), raised to their own tops, give the guides above the
    // safest so far (the rest are longer and no safer than guides there are).
    let top = safest(&guides).map_or(0.0, |g| g.clearance);
    if top < end_clearance {
        let (widest, _) = lattices
            .iter()
            .zip(&bottlenecks)
            .max_by(|a, b| a.1.total_cmp(b.1))
            .expect("the cell lattice");
        for beside in corridors_beside_widest(map, widest, start, goal, top) {
            let bound = beside.clearance + coarsest;
            let tops = inflate_to_top_near(map, &beside, bound, end_clearance, 2);
            guides.extend(tops.into_iter().filter(|g| g.clearance > top));
        }
    }
    // The same for the top of every other corridor (see `knees`).
    let tops = corridor_tops(map, &guides, coarsest, end_clearance);
    guides.extend(tops);
    let limit = MAX_GUIDE_POINTS.max(2 * guides.first().map_or(0, |g| g.points.len()));
    let mut guides = short_enough(map, guides, limit);
    // Shortest first, then by clearance.
    guides.sort_by(|a, b| a.clearance.total_cmp(&b.clearance));
    Guides { guides, bottleneck }
}

/// The clearance of the nearer of `start` and `goal` to an obstacle: no route between
/// them keeps more.
fn end_clearance(map: &ObstacleMap, start: Point, goal: Point) -> f64 {
    map.segment_clearance(start, start)
        .distance
        .min(map.segment_clearance(goal, goal).distance)
}

#[cfg(test)]
mod tests;
