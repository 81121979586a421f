//! Tests of the reference front: known answers on hand-made maps, feasibility by the
//! geometry crate and by the independent raster reference, monotonicity, an upper bound
//! from a brute-force grid search on the bundled maps, errors, JSON and the report helpers.

use std::collections::BinaryHeap;
use std::f64::consts::PI;

use imoabc::geometry::dev::raster_reference::{segment_distance, segment_meets_interior};
use imoabc::geometry::{EndpointError, ObstacleMap, Point, Polygon};
use imoabc::reference::{
    gap_summary, hypervolume_ratio, length_gap, max_clearance, reference_front, shortest_path,
    ReferenceError, ReferenceFront, ReferencePoint,
};

mod common;
use common::{bundled, length, mask_map, on_one_thread, points, pt, MinItem};

const CASES: [([f64; 2], [f64; 2]); 2] =
    [([0.0, 0.0], [100.0, 100.0]), ([0.0, 100.0], [100.0, 0.0])];

/// 100 x 100 with the square [40, 60]² blocked.
fn square_map() -> ObstacleMap {
    mask_map(100, 100, |c, r| {
        (40..60).contains(&c) && (40..60).contains(&r)
    })
}

fn polyline_length(w: &[[f64; 2]]) -> f64 {
    length(&points(w))
}

/// `length` is `exact` or up to 0.03 % longer (the circumscribed polylines of the arcs;
/// see `imoabc::reference`), at clearance `c`.
fn assert_within_arc_error(length: f64, exact: f64, c: f64) {
    let rel = (length - exact) / exact;
    assert!(
        (-1e-9..3e-4).contains(&rel),
        "c = {c}: {length} vs exact {exact} ({rel:e})"
    );
}

/// The route joins start and goal, stays in the box, has the stated length, and is free
/// with clearance >= c: by the geometry crate and, on raster maps, by the raw pixels.
fn assert_route_ok(
    map: &ObstacleMap,
    p: &ReferencePoint,
    start: [f64; 2],
    goal: [f64; 2],
    c: f64,
    what: &str,
) {
    let w = &p.waypoints;
    assert_eq!(w.first(), Some(&start), "{what}: starts at the start");
    assert_eq!(w.last(), Some(&goal), "{what}: ends at the goal");
    assert!(
        (polyline_length(w) - p.length).abs() <= 1e-9 * p.length,
        "{what}: length"
    );
    assert!(
        p.clearance >= c,
        "{what}: reported clearance {} < {c}",
        p.clearance
    );
    let pts: Vec<Point> = w.iter().map(|&q| pt(q)).collect();
    for q in &pts {
        assert!(map.point_in_box(*q), "{what}: {q} outside the box");
    }
    assert!(!map.polyline_collides(&pts), "{what}: collides");
    let clear = map.polyline_clearance(&pts).distance;
    assert!(clear >= c, "{what}: clearance {clear} < {c}");
    for s in pts.windows(2) {
        assert!(
            map.segment_clearance_at_least(s[0], s[1], c),
            "{what}: segment {} -> {} closer than {c}",
            s[0],
            s[1]
        );
    }
    if let Some(grid) = map.occupancy() {
        for s in pts.windows(2) {
            assert!(
                !segment_meets_interior(grid, s[0], s[1]),
                "{what}: {} -> {} meets a pixel",
                s[0],
                s[1]
            );
            if c > 0.0 {
                let d = segment_distance(grid, s[0], s[1]);
                assert!(d >= c * (1.0 - 1e-12), "{what}: raster distance {d} < {c}");
            }
        }
    }
}

#[test]
fn empty_map_gives_the_straight_line_with_the_clearance_capped_at_the_diagonal() {
    let map = mask_map(100, 80, |_, _| false);
    let diagonal = 100f64.hypot(80.0);
    let (s, g) = ([10.0, 5.0], [90.0, 70.0]);
    let straight = 80f64.hypot(65.0);
    assert_eq!(max_clearance(&map, s, g), diagonal);
    let front = reference_front(&map, s, g, 40).unwrap();
    assert_eq!(front.points.len(), 1);
    let p = &front.points[0];
    assert_eq!(p.waypoints, vec![s, g]);
    assert!((p.length - straight).abs() < 1e-12);
    assert_eq!(p.clearance, diagonal);
    // The bundled empty map too.
    let empty = ObstacleMap::load(concat!(env!("CARGO_MANIFEST_DIR"), "/maps/empty.bmp")).unwrap();
    let front = reference_front(&empty, [0.0, 0.0], [100.0, 100.0], 10).unwrap();
    assert_eq!(front.points.len(), 1);
    assert!((front.points[0].length - 200f64.sqrt() * 10.0).abs() < 1e-9);
}

#[test]
fn square_on_the_diagonal_at_zero_clearance() {
    let map = square_map();
    let p = shortest_path(&map, [0.0, 0.0], [100.0, 100.0], 0.0).unwrap();
    let exact = 2.0 * 5200f64.sqrt();
    assert!((p.length - exact).abs() < 1e-9, "{} vs {exact}", p.length);
    assert_eq!(p.waypoints.len(), 3);
    let corner = p.waypoints[1];
    assert!(
        corner == [40.0, 60.0] || corner == [60.0, 40.0],
        "{corner:?}"
    );
    assert_eq!(p.clearance, 0.0);
    assert_route_ok(&map, &p, [0.0, 0.0], [100.0, 100.0], 0.0, "square c=0");
}

/// Shortest length round the square's corner (40, 60) with clearance c: two tangents from
/// the start and goal (each at distance D from the corner) and the arc between them.
fn square_length(c: f64) -> f64 {
    let d = 5200f64.sqrt();
    let angle_sag = (-12.0f64 / 13.0).acos();
    let arc = 2.0 * PI - angle_sag - 2.0 * (c / d).acos();
    2.0 * (d * d - c * c).sqrt() + c * arc
}

#[test]
fn square_on_the_diagonal_at_positive_clearance_matches_the_tangent_and_arc_length() {
    let map = square_map();
    let (s, g) = ([0.0, 0.0], [100.0, 100.0]);
    for c in [0.5, 2.0, 5.0, 10.0, 20.0, 30.0, 39.0] {
        let p = shortest_path(&map, s, g, c).unwrap();
        let exact = square_length(c);
        assert_within_arc_error(p.length, exact, c);
        assert_route_ok(&map, &p, s, g, c, &format!("square c={c}"));
    }
    // The top: the gaps between the square and the left/top (or bottom/right) walls are 40.
    let top = max_clearance(&map, s, g);
    assert!(
        (40.0 * (1.0 - 2e-4)..=40.0).contains(&top),
        "max clearance {top}"
    );
    assert!(shortest_path(&map, s, g, top).is_some());
    assert!(shortest_path(&map, s, g, 40.01).is_none());
}

#[test]
fn diamond_polygon_known_lengths() {
    // |x - 50| + |y - 50| <= 20, given clockwise to check that orientation does not matter.
    let ring = vec![
        Point::new(30.0, 50.0),
        Point::new(50.0, 70.0),
        Point::new(70.0, 50.0),
        Point::new(50.0, 30.0),
    ];
    let map = ObstacleMap::from_polygons(
        100.0,
        100.0,
        vec![Polygon {
            exterior: ring,
            holes: vec![],
        }],
    )
    .unwrap();
    let (s, g) = ([0.0, 0.0], [100.0, 100.0]);
    let sa = 3400f64.sqrt();
    let ab = 800f64.sqrt();
    let p = shortest_path(&map, s, g, 0.0).unwrap();
    assert!((p.length - (2.0 * sa + ab)).abs() < 1e-9, "{}", p.length);
    assert_route_ok(&map, &p, s, g, 0.0, "diamond c=0");
    let theta0 = 50f64.atan2(30.0) - PI / 4.0;
    for c in [1.0, 5.0, 10.0] {
        let exact = 2.0 * (sa * sa - c * c).sqrt() + ab + 2.0 * c * (theta0 + (c / sa).asin());
        let p = shortest_path(&map, s, g, c).unwrap();
        assert_within_arc_error(p.length, exact, c);
        assert_route_ok(&map, &p, s, g, c, &format!("diamond c={c}"));
    }
}

#[test]
fn bundled_fronts_are_feasible_monotone_and_non_dominated() {
    for n in 1..=4 {
        let map = bundled(n);
        for (s, g) in CASES {
            let what = format!("map{n} {s:?}->{g:?}");
            let front = reference_front(&map, s, g, 12).unwrap();
            assert!(
                front.points.len() >= 2,
                "{what}: {} points",
                front.points.len()
            );
            assert_eq!(
                front.points[0].clearance, 0.0,
                "{what}: the shortest route touches"
            );
            for w in front.points.windows(2) {
                assert!(
                    w[0].length < w[1].length && w[0].clearance < w[1].clearance,
                    "{what}: not a front"
                );
            }
            for p in &front.points {
                // The reported clearance is the measured one: allow its last bit.
                assert_route_ok(&map, p, s, g, p.clearance * (1.0 - 1e-12), &what);
            }
            // Raw levels: lengths never decrease as c rises (beyond the arc approximation).
            let top = max_clearance(&map, s, g);
            let mut last = 0.0;
            for k in 0..=10 {
                let c = top * k as f64 / 10.0;
                let p = shortest_path(&map, s, g, c)
                    .unwrap_or_else(|| panic!("{what}: no route at {c}"));
                assert_route_ok(&map, &p, s, g, c, &format!("{what} c={c}"));
                assert!(
                    p.length >= last * (1.0 - 3e-4),
                    "{what}: length fell at c = {c}"
                );
                last = p.length;
            }
            assert!(
                shortest_path(&map, s, g, top * 1.01 + 1e-3).is_none(),
                "{what}: route above the top"
            );
        }
    }
}

/// Dijkstra over the pixel corners of a W x H raster map, 16-connected (king and knight
/// moves), edges that pass the given test: an upper bound on the shortest route.
fn grid_shortest(
    map: &ObstacleMap,
    s: [usize; 2],
    g: [usize; 2],
    free: impl Fn(Point, Point) -> bool,
) -> Option<f64> {
    let (w, h) = (map.width() as i64, map.height() as i64);
    let id = |x: i64, y: i64| (y * (w + 1) + x) as usize;
    let mut dist = vec![f64::INFINITY; ((w + 1) * (h + 1)) as usize];
    let (si, gi) = (id(s[0] as i64, s[1] as i64), id(g[0] as i64, g[1] as i64));
    dist[si] = 0.0;
    let mut heap = BinaryHeap::from([MinItem(0.0, si)]);
    let moves = [
        (1, 0),
        (0, 1),
        (-1, 0),
        (0, -1),
        (1, 1),
        (1, -1),
        (-1, 1),
        (-1, -1),
        (1, 2),
        (2, 1),
        (-1, 2),
        (-2, 1),
        (1, -2),
        (2, -1),
        (-1, -2),
        (-2, -1),
    ];
    while let Some(MinItem(d, i)) = heap.pop() {
        if i == gi {
            return Some(d);
        }
        if d > dist[i] {
            continue;
        }
        let (x, y) = ((i as i64) % (w + 1), (i as i64) / (w + 1));
        for (dx, dy) in moves {
            let (nx, ny) = (x + dx, y + dy);
            if nx < 0 || ny < 0 || nx > w || ny > h {
                continue;
            }
            let j = id(nx, ny);
            let nd = d + ((dx * dx + dy * dy) as f64).sqrt();
            if nd < dist[j]
                && free(
                    Point::new(x as f64, y as f64),
                    Point::new(nx as f64, ny as f64),
                )
            {
                dist[j] = nd;
                heap.push(MinItem(nd, j));
            }
        }
    }
    None
}

#[test]
fn bundled_reference_is_no_longer_than_a_grid_search() {
    for n in 1..=4 {
        let map = bundled(n);
        for (s, g) in CASES {
            let (su, gu) = (
                [s[0] as usize, s[1] as usize],
                [g[0] as usize, g[1] as usize],
            );
            let straight = (pt(g) - pt(s)).norm();
            let p = shortest_path(&map, s, g, 0.0).unwrap();
            let grid = grid_shortest(&map, su, gu, |a, b| !map.segment_collides(a, b)).unwrap();
            assert!(
                p.length <= grid + 1e-9,
                "map{n}: reference {} > grid {grid}",
                p.length
            );
            assert!(
                p.length >= straight,
                "map{n}: shorter than the straight line"
            );
            // And with clearance 2 (grid nodes and edges with clearance >= 2).
            let c = 2.0;
            let p = shortest_path(&map, s, g, c).unwrap();
            let grid = grid_shortest(&map, su, gu, |a, b| map.segment_clearance_at_least(a, b, c))
                .unwrap();
            assert!(
                p.length <= grid + 1e-9,
                "map{n} c=2: reference {} > grid {grid}",
                p.length
            );
        }
    }
}

#[test]
fn bad_input_is_a_typed_error() {
    let map = square_map();
    let ok = [0.0, 0.0];
    assert!(matches!(
        reference_front(&map, [-1.0, 0.0], ok, 5),
        Err(ReferenceError::Endpoint(EndpointError::OutsideMap {
            which: "start",
            ..
        }))
    ));
    assert!(matches!(
        reference_front(&map, ok, [0.0, f64::NAN], 5),
        Err(ReferenceError::Endpoint(EndpointError::OutsideMap {
            which: "goal",
            ..
        }))
    ));
    assert!(matches!(
        reference_front(&map, [50.0, 50.0], ok, 5),
        Err(ReferenceError::Endpoint(EndpointError::InsideObstacle {
            which: "start",
            ..
        }))
    ));
    assert_eq!(
        reference_front(&map, ok, ok, 5),
        Err(ReferenceError::StartEqualsGoal(0.0, 0.0))
    );
    assert_eq!(
        reference_front(&map, ok, [100.0, 100.0], 0),
        Err(ReferenceError::NoLevels)
    );
    // The start walled in: another free region than the goal's.
    let walled = mask_map(50, 50, |c, r| {
        (10..=20).contains(&c)
            && (10..=20).contains(&r)
            && (c == 10 || c == 20 || r == 10 || r == 20)
    });
    let (inside, outside) = ([15.0, 35.0], [45.0, 5.0]);
    assert!(matches!(
        reference_front(&walled, inside, outside, 5),
        Err(ReferenceError::Endpoint(EndpointError::NotConnected {
            start_cells: 81,
            ..
        }))
    ));
    assert!(shortest_path(&walled, inside, outside, 0.0).is_none());
    assert!(max_clearance(&walled, inside, outside).is_nan());
    assert!(shortest_path(&map, ok, [100.0, 100.0], -1.0).is_none());
}

/// The search itself, not only the endpoint check, finds no route past the walls of the
/// map box's edge.
fn search_finds_no_route(map: &ObstacleMap, start: [f64; 2], goal: [f64; 2]) {
    let graph = imoabc::roadmap::VisibilityGraph::new(map);
    let route = graph.shortest_path(Point::new(start[0], start[1]), Point::new(goal[0], goal[1]));
    assert!(route.is_none(), "{route:?}");
    assert!(matches!(
        reference_front(map, start, goal, 5),
        Err(ReferenceError::Endpoint(EndpointError::NotConnected { .. }))
    ));
}

#[test]
fn the_map_edge_is_a_wall() {
    // A wall from the top edge to the bottom edge: no route slides along the edge past it.
    let wall = mask_map(50, 50, |c, _| c == 25);
    search_finds_no_route(&wall, [0.0, 30.0], [50.0, 30.0]);
    // Two pixels touching diagonally, from edge to edge (a staircase of pinches whose
    // ends touch the box's corners): blocked too.
    let stairs = mask_map(20, 20, |c, r| c == r);
    search_finds_no_route(&stairs, [2.5, 10.5], [17.5, 10.5]);
    // Diagonal blocks whose pinch is the only contact, each touching two edges.
    let pinch = mask_map(20, 20, |c, r| (c < 10 && r < 10) || (c >= 10 && r >= 10));
    search_finds_no_route(&pinch, [5.0, 5.0], [15.0, 15.0]);
    // A one-pixel gap between the wall and the top edge: the only route bends round the
    // wall's two top corners (25, 49) and (26, 49), by hand
    // sqrt(25² + 19²) + 1 + sqrt(24² + 19²).
    let gap = mask_map(50, 50, |c, r| c == 25 && r >= 1);
    let p = shortest_path(&gap, [0.0, 30.0], [50.0, 30.0], 0.0).unwrap();
    let want = 986f64.sqrt() + 1.0 + 937f64.sqrt();
    assert!((p.length - want).abs() < 1e-9, "{} vs {want}", p.length);
    assert_eq!(
        p.waypoints,
        vec![[0.0, 30.0], [25.0, 49.0], [26.0, 49.0], [50.0, 30.0]]
    );
    // Along the top edge through the gap: free (the edge beside free cells is no wall).
    let grid = gap.occupancy().unwrap();
    assert!(!segment_meets_interior(
        grid,
        Point::new(24.0, 50.0),
        Point::new(27.0, 50.0)
    ));
    assert!(segment_meets_interior(
        grid,
        Point::new(0.0, 0.0),
        Point::new(50.0, 0.0)
    ));
}

#[test]
fn one_level_is_the_zero_clearance_route_and_levels_are_deterministic() {
    let map = bundled(2);
    let (s, g) = CASES[0];
    let one = reference_front(&map, s, g, 1).unwrap();
    assert_eq!(one.points.len(), 1);
    assert_eq!(one.points[0], shortest_path(&map, s, g, 0.0).unwrap());
    let a = reference_front(&map, s, g, 20).unwrap();
    let b = on_one_thread(|| reference_front(&map, s, g, 20).unwrap());
    assert_eq!(a, b);
}

#[test]
fn json_has_the_documented_shape_and_round_trips() {
    let map = square_map();
    let front = reference_front(&map, [0.0, 0.0], [100.0, 100.0], 4).unwrap();
    let text = serde_json::to_string(&front).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["start"], serde_json::json!([0.0, 0.0]));
    assert_eq!(v["goal"], serde_json::json!([100.0, 100.0]));
    let p0 = &v["points"][0];
    assert!(p0["clearance"].is_f64() && p0["length"].is_f64());
    assert_eq!(p0["waypoints"][0], serde_json::json!([0.0, 0.0]));
    let back: ReferenceFront = serde_json::from_str(&text).unwrap();
    assert_eq!(
        (back.start, back.goal, back.points.len()),
        (front.start, front.goal, front.points.len())
    );
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * a.abs().max(1.0);
    for (a, b) in back.points.iter().zip(&front.points) {
        assert!(close(a.clearance, b.clearance) && close(a.length, b.length));
        assert_eq!(a.waypoints.len(), b.waypoints.len());
        assert!(a
            .waypoints
            .iter()
            .zip(&b.waypoints)
            .all(|(p, q)| close(p[0], q[0]) && close(p[1], q[1])));
    }
}

#[test]
fn report_helpers_against_the_reference_itself_and_a_worse_run() {
    let map = bundled(1);
    let (s, g) = CASES[0];
    let front = reference_front(&map, s, g, 20).unwrap();
    let itself: Vec<[f64; 2]> = front
        .points
        .iter()
        .map(|p| [p.length, p.clearance])
        .collect();
    assert!((hypervolume_ratio(&itself, &front) - 1.0).abs() < 1e-12);
    let gaps = length_gap(&itself, &front);
    assert!(gaps.iter().all(|&(_, x)| x == 0.0), "{gaps:?}");
    // 5 % longer and 20 % less safe: every gap at least 5 %.
    let worse: Vec<[f64; 2]> = itself.iter().map(|&[l, c]| [l * 1.05, c * 0.8]).collect();
    let ratio = hypervolume_ratio(&worse, &front);
    assert!(ratio > 0.0 && ratio < 1.0, "{ratio}");
    let summary = gap_summary(&length_gap(&worse, &front));
    assert_eq!(summary.routes, worse.len());
    assert_eq!(summary.undefined, 0);
    assert!(
        summary.median >= 0.05 - 1e-12 && summary.max >= summary.median,
        "{summary:?}"
    );
    assert!(length_gap(&worse, &front)
        .iter()
        .all(|&(_, x)| x >= 0.05 - 1e-12));
    // A route claiming more clearance than possible has no defined gap.
    let top = front.points.last().unwrap();
    let gaps = length_gap(&[[top.length, top.clearance * 2.0]], &front);
    assert!(gaps[0].1.is_nan());
    assert!(hypervolume_ratio(&[], &front) == 0.0);
}

/// Best of `reps` wall times of `f`.
fn best_time<T>(reps: usize, mut f: impl FnMut() -> T) -> (std::time::Duration, T) {
    let mut best = std::time::Duration::MAX;
    let mut out = None;
    for _ in 0..reps {
        let t = std::time::Instant::now();
        let v = f();
        best = best.min(t.elapsed());
        out = Some(v);
    }
    (best, out.unwrap())
}

/// Timing, not asserted (best of 5, on the default pool and on one thread):
/// `cargo test --release --test reference -- --ignored --nocapture`.
#[test]
#[ignore]
fn timing_of_40_level_fronts_on_the_bundled_maps() {
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    for n in 1..=4 {
        let map = bundled(n);
        for (s, g) in CASES {
            let (t0, p0) = best_time(5, || shortest_path(&map, s, g, 0.0).unwrap());
            let (t_top, top) = best_time(5, || max_clearance(&map, s, g));
            let (t_front, front) = best_time(5, || reference_front(&map, s, g, 40).unwrap());
            let (t_one, _) = best_time(5, || {
                one.install(|| reference_front(&map, s, g, 40).unwrap())
            });
            let last = front.points.last().unwrap();
            println!(
                "map{n} {s:?}->{g:?}: c=0 length {:.4} ({t0:.2?}); max clearance {top:.4} ({t_top:.2?}), its length {:.4}; {} points; 40-level front {t_front:.2?}, on one thread {t_one:.2?}",
                p0.length,
                last.length,
                front.points.len()
            );
        }
    }
}
