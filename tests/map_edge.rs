//! The map box's edge is a wall (ARCHITECTURE.md, "Maps and geometry"), checked with code
//! written here: a raster check of every reported route in the closed box, and grid
//! Dijkstras that bound the exact shortest route from both sides.
//!
//! * Upper bound: the 8-connected path over cell centres with no corner cutting (the Moving
//!   AI convention) is a collision-free route, so the exact shortest is no longer.
//! * Lower bound: the 8-connected path over cell *corners* (along an edge with a free cell
//!   beside it, diagonally across a free cell; outside the grid nothing is free) is at most
//!   8.24 % longer than any route that may touch obstacles (a taut route bends only at cell
//!   corners, and between two corners the octile length exceeds the straight one by at
//!   most √(4 − 2√2) = 1.0824, at 22.5°), so the exact shortest is at least that path's
//!   length / 1.0824, less what joining start and goal to the corners costs.
//!   (The Moving AI optimum divided by 1.0824 is no lower bound: a route may pass a corner
//!   diagonally where the grid may not cut it.)

use std::collections::BinaryHeap;
use std::path::PathBuf;

use imoabc::geometry::{load_scenarios, EndpointError, ObstacleMap, Point};
use imoabc::planner::{PlanError, Planner};
use imoabc::reference::shortest_path;
use proptest::prelude::*;

mod common;
use common::{free_ends, MinItem};

/// The octile length over the Euclidean one at its largest (at 22.5°): √(4 − 2√2) = 1.0824.
const OCTILE_EXCESS: f64 = 1.082_392_200_292_394;

/// Bottom-up free flags of a mask given top row first.
struct Cells {
    w: i64,
    h: i64,
    free: Vec<bool>,
}

impl Cells {
    fn new(w: usize, h: usize, obstacle_top_first: &[bool]) -> Self {
        let free = (0..h)
            .flat_map(|y| (0..w).map(move |x| !obstacle_top_first[(h - 1 - y) * w + x]))
            .collect();
        Self {
            w: w as i64,
            h: h as i64,
            free,
        }
    }

    fn free(&self, x: i64, y: i64) -> bool {
        x >= 0 && y >= 0 && x < self.w && y < self.h && self.free[(y * self.w + x) as usize]
    }

    /// Every route point in the closed box and in (or on the boundary of) a free cell, the
    /// route sampled 64 times per unit of length.
    fn route_is_free(&self, points: &[[f64; 2]]) -> bool {
        let ok = |x: f64, y: f64| {
            if x < 0.0 || y < 0.0 || x > self.w as f64 || y > self.h as f64 {
                return false;
            }
            let (fx, fy) = (x.floor() as i64, y.floor() as i64);
            let xs: &[i64] = if x == x.floor() { &[fx - 1, fx] } else { &[fx] };
            let ys: &[i64] = if y == y.floor() { &[fy - 1, fy] } else { &[fy] };
            xs.iter().any(|&cx| ys.iter().any(|&cy| self.free(cx, cy)))
        };
        points.windows(2).all(|s| {
            let (a, b) = (s[0], s[1]);
            let n = (((b[0] - a[0]).hypot(b[1] - a[1])) * 64.0).ceil().max(1.0) as usize;
            (0..=n).all(|k| {
                let t = k as f64 / n as f64;
                ok(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))
            })
        })
    }

    /// Dijkstra over a lattice; `moves(v)` lists `(next, cost)`.
    fn dijkstra(
        &self,
        n: usize,
        sources: &[(usize, f64)],
        targets: &[(usize, f64)],
        moves: impl Fn(usize, &mut Vec<(usize, f64)>),
    ) -> Option<f64> {
        let mut dist = vec![f64::INFINITY; n];
        let mut heap = BinaryHeap::new();
        for &(s, c) in sources {
            if c < dist[s] {
                dist[s] = c;
                heap.push(MinItem(c, s));
            }
        }
        let mut out = Vec::new();
        while let Some(MinItem(d, v)) = heap.pop() {
            if d > dist[v] {
                continue;
            }
            out.clear();
            moves(v, &mut out);
            for &(u, c) in &out {
                if d + c < dist[u] {
                    dist[u] = d + c;
                    heap.push(MinItem(d + c, u));
                }
            }
        }
        targets
            .iter()
            .map(|&(t, c)| dist[t] + c)
            .filter(|d| d.is_finite())
            .min_by(f64::total_cmp)
    }

    /// The Moving AI octile length between two free cells' centres (no corner cutting).
    fn centre_octile(&self, s: (i64, i64), g: (i64, i64)) -> Option<f64> {
        let w = self.w;
        let id = |x: i64, y: i64| (y * w + x) as usize;
        self.dijkstra(
            (self.w * self.h) as usize,
            &[(id(s.0, s.1), 0.0)],
            &[(id(g.0, g.1), 0.0)],
            |v, out| {
                let (x, y) = (v as i64 % w, v as i64 / w);
                for (dx, dy) in (-1i64..=1).flat_map(|dx| (-1i64..=1).map(move |dy| (dx, dy))) {
                    let (nx, ny) = (x + dx, y + dy);
                    let diagonal = dx != 0 && dy != 0;
                    let diagonal_ok = !diagonal || (self.free(x + dx, y) && self.free(x, y + dy));
                    if (dx, dy) != (0, 0) && self.free(nx, ny) && diagonal_ok {
                        let c = if diagonal { 2f64.sqrt() } else { 1.0 };
                        out.push((id(nx, ny), c));
                    }
                }
            },
        )
    }

    /// The octile length over cell corners between two points, each joined straight to the
    /// corners of a free cell that holds it.
    fn corner_octile(&self, s: [f64; 2], g: [f64; 2]) -> Option<f64> {
        let vw = self.w + 1;
        let id = |x: i64, y: i64| (y * vw + x) as usize;
        let ends = |p: [f64; 2]| -> Vec<(usize, f64)> {
            let (fx, fy) = (p[0].floor() as i64, p[1].floor() as i64);
            let mut out = Vec::new();
            for cx in [fx - 1, fx] {
                for cy in [fy - 1, fy] {
                    let holds = (cx as f64) <= p[0]
                        && p[0] <= (cx + 1) as f64
                        && (cy as f64) <= p[1]
                        && p[1] <= (cy + 1) as f64;
                    if holds && self.free(cx, cy) {
                        for (x, y) in [(cx, cy), (cx + 1, cy), (cx, cy + 1), (cx + 1, cy + 1)] {
                            out.push((id(x, y), (x as f64 - p[0]).hypot(y as f64 - p[1])));
                        }
                    }
                }
            }
            out
        };
        self.dijkstra(
            (vw * (self.h + 1)) as usize,
            &ends(s),
            &ends(g),
            |v, out| {
                let (x, y) = (v as i64 % vw, v as i64 / vw);
                let inside = |x: i64, y: i64| x >= 0 && y >= 0 && x <= self.w && y <= self.h;
                // Along an edge with a free cell on one side.
                for (dx, dy, a, b) in [
                    (1, 0, (x, y), (x, y - 1)),
                    (-1, 0, (x - 1, y), (x - 1, y - 1)),
                    (0, 1, (x, y), (x - 1, y)),
                    (0, -1, (x, y - 1), (x - 1, y - 1)),
                ] {
                    if inside(x + dx, y + dy) && (self.free(a.0, a.1) || self.free(b.0, b.1)) {
                        out.push((id(x + dx, y + dy), 1.0));
                    }
                }
                // Diagonally across a free cell.
                for (dx, dy) in [(1, 1), (1, -1), (-1, 1), (-1, -1)] {
                    let cell = (x.min(x + dx), y.min(y + dy));
                    if self.free(cell.0, cell.1) {
                        out.push((id(x + dx, y + dy), 2f64.sqrt()));
                    }
                }
            },
        )
    }
}

/// The distance from `p` to the nearest grid vertex.
fn nearest_corner(p: [f64; 2]) -> f64 {
    (p[0] - p[0].round()).hypot(p[1] - p[1].round())
}

fn check_bounds(cells: &Cells, map: &ObstacleMap, start: [f64; 2], goal: [f64; 2]) -> Option<f64> {
    let exact = shortest_path(map, start, goal, 0.0);
    let cell = |p: [f64; 2]| (p[0].floor() as i64, p[1].floor() as i64);
    let upper = cells.centre_octile(cell(start), cell(goal));
    let lower = cells.corner_octile(start, goal);
    // The corner lattice may pass a pinch (it is a relaxation) and the centre lattice may
    // miss a diagonal gap a route can touch through, so either can exist alone.
    match &exact {
        Some(e) => {
            let lo = lower.expect("the corner lattice connects whatever a route connects");
            // The lattice path between the corners nearest start and goal (D away in all)
            // is at most 1.0824 times the route's length plus D, and at least the lattice
            // length less D: so the route is at least lo / 1.0824 − D·(1 + 1 / 1.0824).
            let d = nearest_corner(start) + nearest_corner(goal);
            let bound = lo / OCTILE_EXCESS - d * (1.0 + 1.0 / OCTILE_EXCESS);
            assert!(
                e.length >= bound - 1e-9,
                "exact {} < {lo} / 1.0824 - {d} (1 + 1 / 1.0824)",
                e.length
            );
            if let Some(up) = upper {
                assert!(e.length <= up + 1e-9, "exact {} > octile {up}", e.length);
            }
            assert!(cells.route_is_free(&e.waypoints), "{:?}", e.waypoints);
        }
        None => assert!(
            upper.is_none(),
            "no exact route, but an octile one of {upper:?}"
        ),
    }
    exact.map(|e| e.length)
}

/// Random maps whose border pixels are as likely to be obstacles as any other.
fn random_map() -> impl Strategy<Value = (usize, usize, Vec<bool>)> {
    (6usize..20, 6usize..20).prop_flat_map(|(w, h)| {
        (
            Just(w),
            Just(h),
            proptest::collection::vec(proptest::bool::weighted(0.3), w * h),
        )
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    /// Between two free cell centres: the exact shortest route lies between the grid
    /// bounds, and every route the planner reports is free in the closed box.
    #[test]
    fn exact_and_planned_routes_respect_the_closed_box(
        (w, h, mask) in random_map(),
        u in (0.0f64..1.0, 0.0f64..1.0, 0.0f64..1.0, 0.0f64..1.0),
    ) {
        let (mask, start, goal) = free_ends(w, h, mask, u);
        prop_assume!(start != goal);
        let map = ObstacleMap::from_mask(w, h, &mask, 1.0, [0.0, 0.0]).unwrap();
        let cells = Cells::new(w, h, &mask);
        let exact = check_bounds(&cells, &map, start, goal);
        let planned = Planner::new(&map).start(start).goal(goal).colony(10).iterations(5).seed(1).plan();
        match (exact, planned) {
            (None, Err(PlanError::Endpoint(EndpointError::NotConnected { .. }))) => {}
            (Some(e), Ok(result)) => {
                prop_assert!(!result.routes.is_empty());
                for r in &result.routes {
                    prop_assert!(cells.route_is_free(&r.waypoints), "{:?}", r.waypoints);
                    prop_assert!(r.length >= e - 1e-9);
                }
            }
            (e, p) => prop_assert!(false, "exact {e:?}, plan {p:?}"),
        }
    }
}

/// The shared test data (`../shared/testdata` beside the repository, or
/// `IMOABC_TESTDATA`); `None` on a checkout without it.
fn testdata() -> Option<PathBuf> {
    let dir = std::env::var_os("IMOABC_TESTDATA")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/testdata"));
    dir.is_dir().then_some(dir)
}

/// Two scenarios per chosen bucket of a Moving AI map: the exact shortest route within
/// the grid bounds, no longer than the scenario's optimum, and free in the closed box.
fn scenarios_within_bounds(name: &str, buckets: &[u32]) {
    let Some(dir) = testdata() else {
        eprintln!("no shared test data: skipped");
        return;
    };
    let path = dir.join("movingai").join(name);
    let map = ObstacleMap::load(&path).unwrap();
    let g = map.occupancy().unwrap();
    let cells = Cells::new(g.width(), g.height(), g.cells());
    let scen = load_scenarios(path.with_extension("map.scen")).unwrap();
    let mut checked = 0;
    for &bucket in buckets {
        for s in scen.iter().filter(|s| s.bucket == bucket).take(2) {
            let (start, goal) = (s.start_point(), s.goal_point());
            let e = check_bounds(&cells, &map, [start.x, start.y], [goal.x, goal.y])
                .expect("a scenario has a route");
            assert!(
                e <= s.optimal_length + 1e-6,
                "{name} bucket {bucket}: {e} > {}",
                s.optimal_length
            );
            checked += 1;
        }
    }
    assert_eq!(checked, 2 * buckets.len());
}

#[test]
fn maze_scenarios_are_within_the_grid_bounds() {
    scenarios_within_bounds("maze512-2-0.map", &[5, 20, 60]);
}

#[test]
fn room_scenarios_are_within_the_grid_bounds() {
    scenarios_within_bounds("32room_000.map", &[10, 40, 90]);
}

#[test]
fn a_free_corner_keeps_its_clearance() {
    // One obstacle pixel away from the edge: a route from the corner (0, 0) has the
    // clearance of the pixel (distance from (0, 0) to the pixel (5, 5)-(6, 6) is 5·√2),
    // not 0 for touching the edge.
    let mut mask = vec![false; 100];
    mask[(9 - 5) * 10 + 5] = true;
    let map = ObstacleMap::from_mask(10, 10, &mask, 1.0, [0.0, 0.0]).unwrap();
    let c = map.segment_clearance(Point::new(0.0, 0.0), Point::new(0.0, 0.0));
    assert!((c.distance - 50f64.sqrt()).abs() < 1e-12, "{}", c.distance);
    let along = map.polyline_clearance(&[Point::new(0.0, 0.0), Point::new(10.0, 0.0)]);
    assert_eq!(along.distance, 5.0);
    assert!(!map.segment_collides(Point::new(0.0, 0.0), Point::new(10.0, 0.0)));
}
