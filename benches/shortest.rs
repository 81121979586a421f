//! The shortest route, side by side with the grid A* a user would try first: the exact
//! any-angle shortest route (the reduced visibility graph, `VisibilityGraph::shortest_path`,
//! the planner's shortest guide), against `pathfinding::directed::astar` on the 8-connected
//! grid of cell centres (no corner cutting, octile heuristic), on the top-bucket scenario
//! of Boston_0_256 (`maps/movingai/`). Both from a fresh start each iteration: the graph is
//! built and its visibility lists filled by the query, as in a plan.
//!
//! `cargo bench --bench shortest`. Before timing, it checks both against the scenario: the
//! grid A* equals the scenario's octile optimum, and the any-angle route is no longer.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use imoabc::geometry::{load_scenarios, ObstacleMap, OccupancyGrid, Point};
use imoabc::planner::polyline::length;
use imoabc::roadmap::VisibilityGraph;
use pathfinding::directed::astar::astar;

const MAP: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/maps/movingai/Boston_0_256.map"
);

/// Octile costs in integer units of 1/1000 cell (A* wants an ordered cost).
const ORTHOGONAL: u64 = 1000;
const DIAGONAL: u64 = 1414;

fn grid_astar(g: &OccupancyGrid, start: (i64, i64), goal: (i64, i64)) -> Option<u64> {
    let free = |x: i64, y: i64| {
        x >= 0 && y >= 0 && x < g.width() as i64 && y < g.height() as i64 && !g.occ(x, y)
    };
    let heuristic = |&(x, y): &(i64, i64)| {
        let (dx, dy) = ((x - goal.0).unsigned_abs(), (y - goal.1).unsigned_abs());
        let (lo, hi) = (dx.min(dy), dx.max(dy));
        // 1414 / 1000 is below sqrt 2: the heuristic stays admissible.
        lo * DIAGONAL + (hi - lo) * ORTHOGONAL
    };
    let successors = |&(x, y): &(i64, i64)| {
        let mut out = Vec::with_capacity(8);
        for (dx, dy) in (-1i64..=1).flat_map(|dx| (-1i64..=1).map(move |dy| (dx, dy))) {
            let diagonal = dx != 0 && dy != 0;
            let open = free(x + dx, y + dy) && (!diagonal || (free(x + dx, y) && free(x, y + dy)));
            if (dx, dy) != (0, 0) && open {
                out.push((
                    (x + dx, y + dy),
                    if diagonal { DIAGONAL } else { ORTHOGONAL },
                ));
            }
        }
        out
    };
    astar(&start, successors, heuristic, |&p| p == goal).map(|(_, cost)| cost)
}

fn shortest_route(c: &mut Criterion) {
    let map = ObstacleMap::load(MAP).expect("Boston_0_256");
    let grid = map.occupancy().expect("a raster map").clone();
    let scen = load_scenarios(format!("{MAP}.scen")).expect("its scenarios");
    let top = scen.iter().map(|s| s.bucket).max().expect("scenarios");
    let s = scen
        .iter()
        .find(|s| s.bucket == top)
        .expect("a top-bucket scenario");
    let (start, goal) = (s.start_point(), s.goal_point());
    let cell = |p: Point| (p.x.floor() as i64, p.y.floor() as i64);
    // Checks, once: the grid A* is the scenario's optimum, the any-angle route no longer.
    let grid_cost = grid_astar(&grid, cell(start), cell(goal)).expect("a grid route");
    let octile = grid_cost as f64 / 1000.0;
    assert!((octile - s.optimal_length).abs() < 1e-3 * s.optimal_length);
    let route = VisibilityGraph::new(&map)
        .shortest_path(start, goal)
        .expect("a route");
    assert!(length(&route) <= s.optimal_length + 1e-6);

    let mut group = c.benchmark_group(format!("shortest route (Boston_0_256, bucket {top})"));
    group.sample_size(20);
    group.bench_function("any-angle exact (visibility graph, built each time)", |b| {
        b.iter(|| {
            let graph = VisibilityGraph::new(black_box(&map));
            black_box(graph.shortest_path(start, goal))
        })
    });
    group.bench_function(
        "grid A* (pathfinding, 8-connected, no corner cutting)",
        |b| b.iter(|| black_box(grid_astar(black_box(&grid), cell(start), cell(goal)))),
    );
    group.finish();
}

criterion_group!(benches, shortest_route);
criterion_main!(benches);
