//! The guided planner where routes must wind: known shortest lengths on
//! hand-made maps with doors and an S-shaped corridor, the octile oracle on Moving AI
//! scenarios, a property test against the exact reference on random maps, determinism,
//! and the paper preset still reproducing the bundled-map table.

use imoabc::geometry::dev::raster_reference::PixelReference;
use imoabc::geometry::{load_scenarios, EndpointError, ObstacleMap, Point};
use imoabc::planner::{PlanError, PlanResult, Planner, Preset};
use imoabc::reference::shortest_path;
use proptest::prelude::*;

mod common;
use common::{free_ends, same_on_one_and_two_threads};

fn repo(path: &str) -> String {
    format!("{}/{path}", env!("CARGO_MANIFEST_DIR"))
}

/// A map from a predicate on bottom-up cells `(cx, cy)`.
fn cells_map(w: usize, h: usize, obstacle: impl Fn(usize, usize) -> bool) -> ObstacleMap {
    let mask: Vec<bool> = (0..h)
        .flat_map(|row| (0..w).map(move |col| (col, h - 1 - row)))
        .map(|(cx, cy)| obstacle(cx, cy))
        .collect();
    ObstacleMap::from_mask(w, h, &mask, 1.0, [0.0, 0.0]).unwrap()
}

/// The independent check: inside the box and every segment free on the raw pixels.
fn assert_routes_free(map: &ObstacleMap, result: &PlanResult, what: &str) {
    let reference = PixelReference::new(map.occupancy().expect("raster map"));
    for r in &result.routes {
        for w in &r.waypoints {
            assert!(
                map.point_in_box(Point::new(w[0], w[1])),
                "{what}: {w:?} outside the box"
            );
        }
        for s in r.waypoints.windows(2) {
            let (a, b) = (Point::new(s[0][0], s[0][1]), Point::new(s[1][0], s[1][1]));
            assert!(
                !reference.segment_meets_interior(a, b),
                "{what}: segment {a} -> {b} meets an obstacle pixel"
            );
        }
        let len: f64 = r
            .waypoints
            .windows(2)
            .map(|w| ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt())
            .sum();
        assert!((len - r.length).abs() < 1e-9, "{what}: reported length");
    }
}

fn shortest(result: &PlanResult) -> f64 {
    result
        .routes
        .iter()
        .map(|r| r.length)
        .fold(f64::INFINITY, f64::min)
}

fn plan(map: &ObstacleMap, start: [f64; 2], goal: [f64; 2], seed: u64) -> PlanResult {
    Planner::new(map)
        .start(start)
        .goal(goal)
        .colony(40)
        .iterations(60)
        .seed(seed)
        .plan()
        .unwrap()
}

/// A start and a goal.
type Ends = ([f64; 2], [f64; 2]);

/// The reference's shortest route from `s` to `g` (`ends`) has the analytic length `want`, and the
/// shortest route of `result` is within a relative 10⁻⁶ of it.
fn assert_known_shortest(map: &ObstacleMap, result: &PlanResult, ends: Ends, want: f64) {
    let (s, g) = ends;
    let exact = shortest_path(map, s, g, 0.0).unwrap();
    assert!((exact.length - want).abs() < 1e-9, "the analytic answer");
    assert!(
        (shortest(result) - want).abs() < 1e-6 * want,
        "{} vs {want}",
        shortest(result)
    );
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}

/// A closed room (walls two cells thick, cells 5..=24, not touching the map border, which
/// a route may run along) with one door in its right wall (y 18..22). From (10, 10)
/// inside to (28, 10) outside, the shortest route bends round the door's lower corners
/// (23, 18) and (25, 18).
#[test]
fn a_room_with_a_door_known_shortest_length() {
    let map = cells_map(30, 30, |x, y| {
        let inside = (5..=24).contains(&x) && (5..=24).contains(&y);
        let ring = x <= 6 || x >= 23 || y <= 6 || y >= 23;
        let door = x >= 23 && (18..=21).contains(&y);
        inside && ring && !door
    });
    let (s, g) = ([10.0, 10.0], [28.0, 10.0]);
    let result = plan(&map, s, g, 1);
    assert_routes_free(&map, &result, "room");
    let want = dist(s, [23.0, 18.0]) + 2.0 + dist([25.0, 18.0], g);
    assert_known_shortest(&map, &result, (s, g), want);
    assert!(result.routes.len() >= 5, "{} routes", result.routes.len());
}

/// An S-shaped corridor in a closed box (ring at cells 2 and 27): wall A (x 9..=10) rises
/// from the bottom to y = 21, wall B (x 18..=19) hangs from the top down to y = 9. From
/// (5, 5) to (24, 24) the shortest route bends round (9, 21), (11, 21), (18, 9), (20, 9).
#[test]
fn an_s_shaped_corridor_known_shortest_length() {
    let map = cells_map(30, 30, |x, y| {
        let in_box = (2..=27).contains(&x) && (2..=27).contains(&y);
        let ring = x == 2 || x == 27 || y == 2 || y == 27;
        let a = (9..=10).contains(&x) && y <= 20;
        let b = (18..=19).contains(&x) && y >= 9;
        in_box && (ring || a || b)
    });
    let (s, g) = ([5.0, 5.0], [24.0, 24.0]);
    let result = plan(&map, s, g, 2);
    assert_routes_free(&map, &result, "s-corridor");
    let want =
        dist(s, [9.0, 21.0]) + 2.0 + dist([11.0, 21.0], [18.0, 9.0]) + 2.0 + dist([20.0, 9.0], g);
    assert_known_shortest(&map, &result, (s, g), want);
    // Safe routes too: some route keeps at least 1.5 from every wall.
    assert!(result.routes.iter().any(|r| r.safety >= 1.5));
}

/// The octile oracle: on Boston scenarios from high buckets the shortest route is never
/// longer than the scenario's 8-connected grid optimum.
#[test]
fn boston_scenarios_are_never_longer_than_the_octile_optimum() {
    let scen = load_scenarios(repo("maps/movingai/Boston_0_256.map.scen")).unwrap();
    let map = ObstacleMap::load(repo("maps/movingai/Boston_0_256.map")).unwrap();
    let top = scen.iter().map(|s| s.bucket).max().unwrap();
    for sc in scen
        .iter()
        .filter(|s| s.bucket + 20 >= top)
        .step_by(29)
        .take(3)
    {
        let (s, g) = (sc.start_point(), sc.goal_point());
        let result = plan(&map, [s.x, s.y], [g.x, g.y], 1);
        assert_routes_free(&map, &result, &format!("bucket {}", sc.bucket));
        let best = shortest(&result);
        // The scenario file prints 8 decimals.
        assert!(
            best <= sc.optimal_length + 1e-6,
            "bucket {}: {best} > octile {}",
            sc.bucket,
            sc.optimal_length
        );
        assert!(result.routes.len() >= 5, "bucket {}", sc.bucket);
    }
}

/// A front the colony leaves sparse (Boston bucket 90, start (0.5, 44.5), goal
/// (164.5, 241.5): 7 routes before filling with seed 3) is filled to `FILL_ROUTES`
/// non-dominated, collision-free routes in its safety gaps.
#[test]
fn a_sparse_front_is_filled_to_the_minimum_number_of_routes() {
    let map = ObstacleMap::load(repo("maps/movingai/Boston_0_256.map")).unwrap();
    let result = Planner::new(&map)
        .start([0.5, 44.5])
        .goal([164.5, 241.5])
        .seed(3)
        .plan()
        .unwrap();
    assert!(
        result.routes.len() >= imoabc::planner::FILL_ROUTES,
        "{} routes",
        result.routes.len()
    );
    assert_routes_free(&map, &result, "bucket 90");
    for a in &result.routes {
        for b in &result.routes {
            let dominates = b.length <= a.length
                && b.safety >= a.safety
                && (b.length < a.length || b.safety > a.safety);
            assert!(!dominates, "({}, {}) dominated", a.length, a.safety);
        }
    }
}

#[test]
fn guided_plans_are_the_same_on_one_and_two_threads() {
    let map = ObstacleMap::load(repo("maps/map3.bmp")).unwrap();
    let one = same_on_one_and_two_threads(|| {
        Planner::new(&map)
            .start([0.0, 100.0])
            .goal([100.0, 0.0])
            .colony(30)
            .iterations(30)
            .seed(5)
    });
    assert!(!one.routes.is_empty());
}

/// `Preset::Paper` is the configuration of the README's bundled-map table: the median
/// shortest route of IMOABC on map 4, case 1, over seeds 1..=20 is still 148.554 with a
/// median of 34.5 routes (docs/paths-results.csv).
#[test]
fn the_paper_preset_reproduces_the_bundled_map_table() {
    let map = ObstacleMap::load(repo("maps/map4.bmp")).unwrap();
    let mut lengths = Vec::new();
    let mut routes = Vec::new();
    for seed in 1..=20 {
        let r = Planner::new(&map)
            .start([0.0, 0.0])
            .goal([100.0, 100.0])
            .preset(Preset::Paper)
            .seed(seed)
            .plan()
            .unwrap();
        lengths.push(shortest(&r));
        routes.push(r.routes.len() as f64);
    }
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        0.5 * (v[9] + v[10])
    };
    assert!((median(lengths) - 148.5541507830833).abs() < 1e-9);
    assert_eq!(median(routes), 34.5);
}

/// A random map: blocks of cells, at most 20 x 20.
fn random_map() -> impl Strategy<Value = (usize, usize, Vec<bool>)> {
    (6usize..20, 6usize..20, 0.05f64..0.35).prop_flat_map(|(w, h, p)| {
        (
            Just(w),
            Just(h),
            proptest::collection::vec(proptest::bool::weighted(p), w * h),
        )
    })
}

/// 12 cases unless `PROPTEST_CASES` asks for more (`scripts/proptest-long.sh`).
fn config() -> ProptestConfig {
    let mut c = ProptestConfig::default();
    if std::env::var_os("PROPTEST_CASES").is_none() {
        c.cases = 12;
    }
    c.max_global_rejects = c.cases.max(1024);
    c
}

proptest! {
    #![proptest_config(config())]

    /// Whenever the exact reference finds a route, the planner finds at least one, and
    /// every route it reports is free on the raw pixels.
    #[test]
    fn random_maps_plan_whenever_a_route_exists(
        (w, h, mask) in random_map(),
        u in (0.0f64..1.0, 0.0f64..1.0, 0.0f64..1.0, 0.0f64..1.0),
        seed in 0u64..1000,
    ) {
        // Start and goal at cell centres whose cells are made free (no rejection).
        let (mask, start, goal) = free_ends(w, h, mask, u);
        prop_assume!(start != goal);
        let map = ObstacleMap::from_mask(w, h, &mask, 1.0, [0.0, 0.0]).unwrap();
        let exact = shortest_path(&map, start, goal, 0.0);
        let planned = Planner::new(&map)
            .start(start)
            .goal(goal)
            .colony(20)
            .iterations(10)
            .seed(seed)
            .plan();
        // Start and goal in different free regions: an error before any search, and then
        // the reference has no route either.
        if let Err(PlanError::Endpoint(EndpointError::NotConnected { .. })) = planned {
            prop_assert!(exact.is_none(), "connected by the reference: {exact:?}");
            return Ok(());
        }
        let result = planned.unwrap();
        assert_routes_free(&map, &result, "random map");
        match exact {
            Some(e) => {
                prop_assert!(!result.routes.is_empty(), "the reference has a route of length {}", e.length);
                prop_assert!(shortest(&result) >= e.length - 1e-9);
            }
            None => prop_assert!(result.routes.is_empty()),
        }
    }
}
