//! Tests of the shared roadmap (`imoabc::roadmap::VisibilityGraph`): its shortest path
//! against the reference search and against a brute-force visibility graph, its visible
//! lists against brute force (symmetric, exact, complete), reuse across levels and queries,
//! and bad input.

use imoabc::geometry::{ObstacleMap, Point};
use imoabc::reference::{
    max_clearance, max_clearance_with, reference_front, reference_front_with, shortest_path,
    shortest_path_with,
};
use imoabc::roadmap::VisibilityGraph;
use proptest::prelude::*;

mod common;
use common::{bundled, length, on_one_thread, pt, XorShift};

const CASES: [([f64; 2], [f64; 2]); 2] =
    [([0.0, 0.0], [100.0, 100.0]), ([0.0, 100.0], [100.0, 0.0])];

/// A raster map from a row-major mask (row 0 the top row).
fn mask_map(w: usize, h: usize, mask: &[bool], resolution: f64, origin: [f64; 2]) -> ObstacleMap {
    ObstacleMap::from_mask(w, h, mask, resolution, origin).unwrap()
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0)
}

/// The shortest route over the full visibility graph of the corners (every pair whose
/// segment does not collide, by the geometry crate), by Dijkstra: an independent check of
/// the bitangent search.
fn brute_shortest(map: &ObstacleMap, corners: &[Point], s: Point, g: Point) -> Option<f64> {
    let mut nodes = vec![s, g];
    nodes.extend(corners.iter().copied().filter(|&c| c != s && c != g));
    let n = nodes.len();
    let mut dist = vec![f64::INFINITY; n];
    let mut done = vec![false; n];
    dist[0] = 0.0;
    loop {
        let u = (0..n)
            .filter(|&i| !done[i] && dist[i].is_finite())
            .min_by(|&a, &b| dist[a].total_cmp(&dist[b]))?;
        if u == 1 {
            return Some(dist[1]);
        }
        done[u] = true;
        for v in 0..n {
            if done[v] || map.segment_collides(nodes[u], nodes[v]) {
                continue;
            }
            let d = dist[u] + (nodes[v] - nodes[u]).norm();
            if d < dist[v] {
                dist[v] = d;
            }
        }
    }
}

/// The brute-force check of the visible lists: symmetric, every listed segment with zero
/// inside length up to rounding, and every pair with zero inside length listed.
fn check_lists(map: &ObstacleMap, graph: &VisibilityGraph<'_>, what: &str) {
    let corners = graph.corners();
    let n = corners.len();
    for i in 0..n {
        let list = graph.visible_from(i);
        assert!(
            list.windows(2).all(|w| w[0] < w[1]),
            "{what}: {i} not sorted"
        );
        for j in 0..n {
            let (a, b) = if i < j {
                (corners[i], corners[j])
            } else {
                (corners[j], corners[i])
            };
            let listed = list.binary_search(&(j as u32)).is_ok();
            if i == j || a == b {
                assert!(!listed, "{what}: {i} lists itself or its twin {j}");
                continue;
            }
            assert_eq!(
                listed,
                graph.visible_from(j).binary_search(&(i as u32)).is_ok(),
                "{what}: {i} - {j} not symmetric"
            );
            // The documented test, by brute force.
            let inside = map.segment_inside_length(a, b);
            let clear = !map.segment_collides(a, b) || inside <= tolerance(a, b);
            assert_eq!(listed, clear, "{what}: {a} -> {b} (inside length {inside})");
            if inside == 0.0 {
                assert!(
                    listed,
                    "{what}: {a} -> {b} has zero inside length, not listed"
                );
            }
        }
    }
}

/// The documented tolerance of the visible lists on the inside length.
fn tolerance(a: Point, b: Point) -> f64 {
    1e-12 * ((b - a).norm() + a.coords.amax() + b.coords.amax())
}

#[test]
fn graph_is_send_and_sync() {
    fn assert_send_sync<T: Send + Sync>() {}
    assert_send_sync::<VisibilityGraph<'static>>();
}

#[test]
fn shortest_path_matches_the_reference_and_brute_force_on_the_bundled_maps() {
    for n in 1..=4 {
        let map = bundled(n);
        let graph = VisibilityGraph::new(&map);
        for (s, g) in CASES {
            let what = format!("map{n} {s:?}->{g:?}");
            let route = graph.shortest_path(pt(s), pt(g)).expect("a route");
            assert_eq!(route.first(), Some(&pt(s)), "{what}");
            assert_eq!(route.last(), Some(&pt(g)), "{what}");
            assert!(!map.polyline_collides(&route), "{what}: collides");
            let len = length(&route);
            let reference = shortest_path(&map, s, g, 0.0).expect("a reference route");
            assert!(
                close(len, reference.length),
                "{what}: {len} vs reference {}",
                reference.length
            );
            let brute = brute_shortest(&map, graph.corners(), pt(s), pt(g)).unwrap();
            assert!(close(len, brute), "{what}: {len} vs brute force {brute}");
        }
    }
}

#[test]
fn visible_lists_are_symmetric_exact_and_complete_on_the_bundled_maps() {
    for n in 1..=4 {
        let map = bundled(n);
        let graph = VisibilityGraph::new(&map);
        check_lists(&map, &graph, &format!("map{n}"));
        // The lists from a point agree with brute force as well.
        for (s, _) in CASES {
            let from = graph.visible_from_point(pt(s));
            for (j, &q) in graph.corners().iter().enumerate() {
                let p = pt(s);
                let clear = q != p
                    && (!map.segment_collides(p, q)
                        || map.segment_inside_length(p, q) <= tolerance(p, q));
                assert_eq!(
                    from.binary_search(&(j as u32)).is_ok(),
                    clear,
                    "map{n}: {s:?} -> {q}"
                );
            }
        }
    }
}

#[test]
fn a_graph_reused_across_queries_gives_the_fronts_of_fresh_ones() {
    let map = bundled(3);
    let graph = VisibilityGraph::new(&map);
    // Warm the cache with other queries first (and some lists out of order).
    for i in (0..graph.corners().len()).rev().step_by(7) {
        graph.visible_from(i);
    }
    let other = reference_front_with(&graph, [10.0, 50.0], [90.0, 50.0], 5);
    assert_eq!(other, reference_front(&map, [10.0, 50.0], [90.0, 50.0], 5));
    for (s, g) in CASES {
        let fresh = reference_front(&map, s, g, 12).unwrap();
        let reused = reference_front_with(&graph, s, g, 12).unwrap();
        assert_eq!(fresh, reused, "{s:?}->{g:?}");
        // And on one thread, with the cache now full.
        let one = on_one_thread(|| reference_front_with(&graph, s, g, 12).unwrap());
        assert_eq!(fresh, one);
        assert_eq!(max_clearance(&map, s, g), max_clearance_with(&graph, s, g));
        assert_eq!(
            shortest_path(&map, s, g, 1.5),
            shortest_path_with(&graph, s, g, 1.5)
        );
    }
}

/// Map `n` rebuilt from its pixels with `resolution` and `origin`.
fn rescaled(n: usize, resolution: f64, origin: [f64; 2]) -> ObstacleMap {
    let map = bundled(n);
    let grid = map.occupancy().unwrap();
    ObstacleMap::from_mask(
        grid.width(),
        grid.height(),
        grid.cells(),
        resolution,
        origin,
    )
    .unwrap()
}

#[test]
fn fronts_scale_with_the_map_and_stay_feasible() {
    // The same pixels as 5 cm cells off the origin: the front is the unit map's, scaled
    // (up to the absolute hairs of the searches), and every route is feasible.
    let (res, origin) = (0.05, [-3.7, 12.1]);
    for n in [2, 4] {
        let unit = bundled(n);
        let scaled = rescaled(n, res, origin);
        for (s, g) in CASES {
            let at = |p: [f64; 2]| [origin[0] + p[0] * res, origin[1] + p[1] * res];
            let a = reference_front(&unit, s, g, 12).unwrap();
            let b = reference_front(&scaled, at(s), at(g), 12).unwrap();
            assert_eq!(a.points.len(), b.points.len(), "map{n} {s:?}");
            for (p, q) in a.points.iter().zip(&b.points) {
                let rel = |x: f64, y: f64| (x * res - y).abs() <= 1e-6 * y.max(1e-9);
                assert!(
                    rel(p.length, q.length),
                    "map{n}: {} vs {}",
                    p.length,
                    q.length
                );
                assert!(
                    rel(p.clearance, q.clearance),
                    "map{n}: {} vs {}",
                    p.clearance,
                    q.clearance
                );
                let pts: Vec<Point> = q.waypoints.iter().map(|&w| pt(w)).collect();
                assert!(!scaled.polyline_collides(&pts), "map{n}: collides");
                for w in pts.windows(2) {
                    assert!(scaled.segment_clearance_at_least(
                        w[0],
                        w[1],
                        q.clearance * (1.0 - 1e-12)
                    ));
                }
            }
        }
    }
}

#[test]
fn bad_input_is_no_route_and_out_of_range_lists_are_empty() {
    let map = bundled(1);
    let graph = VisibilityGraph::new(&map);
    assert!(std::ptr::eq(graph.map(), &map));
    assert!(graph.visible_from(usize::MAX).is_empty());
    assert!(graph.visible_from(graph.corners().len()).is_empty());
    assert!(graph
        .visible_from_point(Point::new(f64::NAN, 1.0))
        .is_empty());
    let ok = Point::new(0.0, 0.0);
    for bad in [
        Point::new(f64::NAN, 0.0),
        Point::new(-1.0, 0.0),
        Point::new(0.0, 100.5),
        Point::new(f64::INFINITY, 3.0),
    ] {
        assert_eq!(graph.shortest_path(bad, ok), None);
        assert_eq!(graph.shortest_path(ok, bad), None);
    }
    // Inside an obstacle: the centre of one (an obstacle pixel's centre).
    let grid = map.occupancy().unwrap();
    let (col, row) = (0..100)
        .flat_map(|r| (0..100).map(move |c| (c, r)))
        .find(|&(c, r)| grid.is_obstacle(c, r))
        .unwrap();
    let inside = Point::new(col as f64 + 0.5, 99.0 - row as f64 + 0.5);
    assert!(map.point_in_obstacle(inside));
    assert_eq!(graph.shortest_path(inside, ok), None);
    assert_eq!(graph.shortest_path(ok, ok), Some(vec![ok]));
    // A walled-in start has no route.
    let mut mask = vec![false; 30 * 30];
    for r in 10..=20 {
        for c in 10..=20 {
            mask[r * 30 + c] = r == 10 || r == 20 || c == 10 || c == 20;
        }
    }
    let walled = mask_map(30, 30, &mask, 1.0, [0.0, 0.0]);
    let g = VisibilityGraph::new(&walled);
    assert_eq!(g.shortest_path(Point::new(15.0, 15.0), ok), None);
    assert!(shortest_path(&walled, [15.0, 15.0], [0.0, 0.0], 0.0).is_none());
}

/// A random mask, start and goal, and a map scale (resolution, origin).
fn random_case() -> impl Strategy<Value = (usize, usize, Vec<bool>, [f64; 4], bool)> {
    (2usize..=12, 2usize..=12).prop_flat_map(|(w, h)| {
        (
            Just(w),
            Just(h),
            proptest::collection::vec(proptest::bool::weighted(0.35), w * h),
            [0.0f64..1.0, 0.0..1.0, 0.0..1.0, 0.0..1.0],
            proptest::bool::weighted(0.3),
        )
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// On random masks up to 12 x 12 (unit pixels, or 0.05 m pixels shifted off the
    /// origin), with random free start and goal (grid vertices or arbitrary points):
    /// the graph's shortest path and the reference's are both absent or equally long, and
    /// equal to the brute-force visibility graph's; the lists pass the brute-force check.
    #[test]
    fn random_maps_agree_with_the_reference((w, h, mut mask, u, scaled) in random_case()) {
        let (res, origin) = if scaled { (0.05, [-1.3, 2.7]) } else { (1.0, [0.0, 0.0]) };
        // Start and goal in cell units (grid vertices or arbitrary points), made free by
        // clearing the pixels they touch.
        let lattice = u[0] < 0.5;
        let at = |fx: f64, fy: f64| {
            let (x, y) = (fx * w as f64, fy * h as f64);
            if lattice { (x.round(), y.round()) } else { (x, y) }
        };
        let (su, mut gu) = (at(u[0], u[1]), at(u[2], u[3]));
        if su == gu {
            gu = if su == (0.0, 0.0) { (w as f64, h as f64) } else { (0.0, 0.0) };
        }
        for (x, y) in [su, gu] {
            for row in 0..h {
                for col in 0..w {
                    // Pixel (col, row) covers [col, col + 1] x [h - 1 - row, h - row].
                    let (x0, y0) = (col as f64, (h - 1 - row) as f64);
                    if (x0..=x0 + 1.0).contains(&x) && (y0..=y0 + 1.0).contains(&y) {
                        mask[row * w + col] = false;
                    }
                }
            }
        }
        let map = mask_map(w, h, &mask, res, origin);
        let graph = VisibilityGraph::new(&map);
        check_lists(&map, &graph, "random map");
        let world = |(x, y): (f64, f64)| Point::new(origin[0] + x * res, origin[1] + y * res);
        let (s, g) = (world(su), world(gu));
        prop_assert!(!map.point_in_obstacle(s) && !map.point_in_obstacle(g));
        let route = graph.shortest_path(s, g);
        let reference = shortest_path(&map, [s.x, s.y], [g.x, g.y], 0.0);
        let brute = brute_shortest(&map, graph.corners(), s, g);
        match (&route, &reference, brute) {
            (None, None, None) => {}
            (Some(r), Some(p), Some(b)) => {
                let len = length(r);
                prop_assert!(close(len, p.length), "{} vs reference {}", len, p.length);
                prop_assert!(close(len, b), "{} vs brute force {}", len, b);
                prop_assert!(!map.polyline_collides(r));
            }
            _ => prop_assert!(false, "route {:?}, reference {:?}, brute force {:?}", route, reference, brute),
        }
    }
}

/// Maps large enough that the scans skip tiles hidden behind known blocks (tiles of 16
/// cells; a corner's third ring of tiles and beyond): the lists of sampled corners, and of
/// sampled free points, equal the documented test by brute force over every corner.
#[test]
fn hidden_tiles_skip_no_visible_corner_on_large_maps() {
    for (seed, density, res, origin) in [
        (1u64, 0.30, 1.0, [0.0, 0.0]),
        (2, 0.12, 1.0, [0.0, 0.0]),
        (3, 0.45, 0.05, [-3.3, 1.7]),
    ] {
        let (w, h) = (112usize, 96usize);
        let mut rng = XorShift(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15));
        let mask: Vec<bool> = (0..w * h)
            .map(|_| (rng.next_u64() % 1000) as f64 / 1000.0 < density)
            .collect();
        let map = mask_map(w, h, &mask, res, origin);
        let graph = VisibilityGraph::new(&map);
        let corners = graph.corners();
        let n = corners.len();
        let listed_exactly = |from: Point, list: &[u32], skip: Option<usize>| {
            for (j, &q) in corners.iter().enumerate() {
                if Some(j) == skip || q == from {
                    assert!(list.binary_search(&(j as u32)).is_err());
                    continue;
                }
                let (a, b) = match skip {
                    Some(i) if i > j => (q, from),
                    _ => (from, q),
                };
                let inside = map.segment_inside_length(a, b);
                let clear = !map.segment_collides(a, b) || inside <= tolerance(a, b);
                assert_eq!(
                    list.binary_search(&(j as u32)).is_ok(),
                    clear,
                    "seed {seed}: {a} -> {b} (inside length {inside})"
                );
            }
        };
        let mut far_visible = 0;
        for k in 0..24 {
            let i = (rng.next_u64() as usize) % n;
            let list = graph.visible_from(i);
            far_visible += list
                .iter()
                .filter(|&&j| (corners[j as usize] - corners[i]).norm() > 48.0 * res)
                .count();
            listed_exactly(corners[i], list, Some(i));
            if k % 3 == 0 {
                let p = Point::new(
                    origin[0] + (rng.next_u64() % (w as u64 * 100)) as f64 / 100.0 * res,
                    origin[1] + (rng.next_u64() % (h as u64 * 100)) as f64 / 100.0 * res,
                );
                if !map.point_in_obstacle(p) {
                    let list = graph.visible_from_point(p);
                    assert!(list.windows(2).all(|w| w[0] < w[1]));
                    listed_exactly(p, &list, None);
                }
            }
        }
        if density < 0.2 {
            assert!(
                far_visible > 0,
                "seed {seed}: no corner sees past three tiles"
            );
        }
    }
}
