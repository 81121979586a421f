//! The cost objective and objectives of one's own (ARCHITECTURE.md, "Objectives"): every
//! route of a (length, cost) plan avoids the cost map's untraversable cells by an
//! independent raster test, each reported cost is the exact line integral computed by
//! independent clipping code, a run is the same on 1 and 2 threads, and a user objective
//! that computes the integral gives the built-in's front.

use imoabc::geometry::dev::raster_reference::{cost_integral, PixelReference};
use imoabc::geometry::{CostMap, Inflation, ObstacleMap, Point};
use imoabc::objectives::{
    Builtins, Cost, Length, ObjectiveError, ObjectiveSet, RouteObjective, RouteView,
};
use imoabc::planner::{PlanError, PlanResult, Planner};
use std::sync::Arc;

mod common;
use common::{bundled, plan_error, same_on_one_and_two_threads};

/// Bundled map `n` with its inflated cost map (robot radius 1, inflation radius 8, cost
/// scaling 0.5) and the map to plan on (its cells of cost 253 or more as obstacles).
fn costed(n: usize) -> (Arc<CostMap>, ObstacleMap) {
    let map = bundled(n);
    let inflation = Inflation {
        robot_radius: 1.0,
        inflation_radius: 8.0,
        cost_scaling_factor: 0.5,
    };
    let costs = CostMap::inflate(map.occupancy().unwrap(), &inflation).unwrap();
    let planning = ObstacleMap::from_cost_map(&costs).unwrap();
    (Arc::new(costs), planning)
}

fn length_cost(costs: &Arc<CostMap>) -> ObjectiveSet {
    let builtins = Builtins {
        cost_map: Some(costs.clone()),
    };
    ObjectiveSet::parse("length,cost", &builtins).unwrap()
}

fn planner(map: &ObstacleMap, objectives: ObjectiveSet) -> Planner<'_, '_> {
    Planner::new(map)
        .objectives(objectives)
        .colony(30)
        .iterations(30)
        .seed(5)
}

fn plan(map: &ObstacleMap, objectives: ObjectiveSet, threads: usize) -> PlanResult {
    planner(map, objectives)
        .threads(Some(threads))
        .plan()
        .unwrap()
}

fn points(r: &imoabc::planner::Route) -> Vec<Point> {
    r.waypoints.iter().map(|p| Point::new(p[0], p[1])).collect()
}

#[test]
fn cost_routes_avoid_untraversable_cells_and_report_the_exact_integral() {
    for n in 1..=4 {
        let (costs, map) = costed(n);
        let result = plan(&map, length_cost(&costs), 2);
        assert_eq!(result.objectives, ["length", "cost"]);
        assert!(
            result.routes.len() >= 10,
            "map {n}: {} routes",
            result.routes.len()
        );
        let pixels = PixelReference::new(&costs.obstacle_grid());
        for r in &result.routes {
            let p = points(r);
            assert!(
                !pixels.polyline_meets_interior(&p),
                "map {n}: {p:?} touches a cell of cost 253 or more"
            );
            let exact: f64 = p
                .windows(2)
                .map(|w| cost_integral(&costs, w[0], w[1]))
                .sum();
            let cost = r.objectives["cost"];
            assert!(
                (cost - exact).abs() <= 1e-6 * exact.max(1.0),
                "map {n}: cost {cost} against {exact}"
            );
            let length: f64 = p.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
            assert!((r.objectives["length"] - length).abs() <= 1e-9 * length);
        }
        // The routes are mutually non-dominated.
        let v = result.values();
        for a in &v {
            assert!(
                !v.iter().any(|b| b[0] <= a[0] && b[1] <= a[1] && b != a),
                "{a:?}"
            );
        }
    }
}

#[test]
fn a_cost_plan_is_the_same_on_one_and_two_threads() {
    let (costs, map) = costed(2);
    same_on_one_and_two_threads(|| planner(&map, length_cost(&costs)));
}

/// The integral of a cost map as a user would write it: another name, the same sum, and
/// the cost map offered to the guides; said to be additive (a sum over segments, so that
/// the front is polished as the built-in's is) when `.1` is set.
struct MyCost(Arc<CostMap>, bool);

impl RouteObjective for MyCost {
    fn name(&self) -> &str {
        "my_cost"
    }
    fn evaluate(&self, route: &RouteView<'_>) -> f64 {
        self.0.polyline_integral(route.driven())
    }
    fn cost_map(&self) -> Option<&CostMap> {
        Some(&self.0)
    }
    fn additive(&self) -> bool {
        self.1
    }
}

#[test]
fn a_user_objective_that_computes_the_integral_gives_the_built_in_front() {
    let (costs, map) = costed(3);
    let builtin = plan(&map, length_cost(&costs), 2);
    let mine = ObjectiveSet::new(vec![
        Arc::new(Length),
        Arc::new(MyCost(costs.clone(), true)),
    ])
    .unwrap();
    let user = plan(&map, mine, 2);
    assert_eq!(user.objectives, ["length", "my_cost"]);
    let strip = |r: &PlanResult| -> Vec<(Vec<[f64; 2]>, f64, f64)> {
        r.routes
            .iter()
            .map(|x| (x.waypoints.clone(), x.length, x.membership))
            .collect()
    };
    assert_eq!(strip(&builtin), strip(&user));
    for (a, b) in builtin.routes.iter().zip(&user.routes) {
        assert_eq!(a.objectives["cost"], b.objectives["my_cost"]);
    }
}

/// [`MyCost`] scored a batch at a time, as a Python objective is; counts its batches. (A
/// batched objective's front is not polished: the polish asks for two segments at a time.)
struct BatchedCost(Arc<CostMap>, std::sync::atomic::AtomicUsize);

impl RouteObjective for BatchedCost {
    fn name(&self) -> &str {
        "my_cost"
    }
    fn evaluate(&self, route: &RouteView<'_>) -> f64 {
        self.0.polyline_integral(route.driven())
    }
    fn evaluate_batch(&self, routes: &[RouteView<'_>], out: &mut [f64]) {
        self.1.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        for (r, v) in routes.iter().zip(out.iter_mut()) {
            *v = self.0.polyline_integral(r.driven());
        }
    }
    fn batched(&self) -> bool {
        true
    }
    fn cost_map(&self) -> Option<&CostMap> {
        Some(&self.0)
    }
}

#[test]
fn a_batched_objective_gives_the_same_front_as_one_scored_route_by_route() {
    let (costs, map) = costed(2);
    let one = plan(
        &map,
        ObjectiveSet::new(vec![
            Arc::new(Length),
            Arc::new(MyCost(costs.clone(), false)),
        ])
        .unwrap(),
        2,
    );
    for threads in [1, 2] {
        let batched = Arc::new(BatchedCost(costs.clone(), Default::default()));
        let set = ObjectiveSet::new(vec![Arc::new(Length), batched.clone()]).unwrap();
        assert_eq!(plan(&map, set, threads), one, "{threads} threads");
        // One call a colony phase: far fewer than the evaluations.
        let calls = batched.1.load(std::sync::atomic::Ordering::Relaxed);
        assert!(
            calls > 10 && (calls as u64) < one.evaluations / 10,
            "{calls} batches"
        );
    }
}

#[test]
fn a_batched_objective_of_a_filleted_plan_gives_the_same_front_as_one_route_by_route() {
    let (costs, map) = costed(1);
    let plan_with = |set: ObjectiveSet, threads: usize| {
        planner(&map, set)
            .min_turn_radius(2.0)
            .iterations(10)
            .threads(Some(threads))
            .plan()
            .unwrap()
    };
    let one = plan_with(
        ObjectiveSet::new(vec![
            Arc::new(Length),
            Arc::new(MyCost(costs.clone(), false)),
        ])
        .unwrap(),
        2,
    );
    assert!(!one.routes.is_empty());
    for threads in [1, 2] {
        let batched = Arc::new(BatchedCost(costs.clone(), Default::default()));
        let set = ObjectiveSet::new(vec![Arc::new(Length), batched.clone()]).unwrap();
        assert_eq!(plan_with(set, threads), one, "{threads} threads");
        let calls = batched.1.load(std::sync::atomic::Ordering::Relaxed);
        assert!(
            calls > 5 && (calls as u64) < one.evaluations / 10,
            "{calls} batches"
        );
    }
}

/// Returns NaN for routes longer than 150.
struct Broken;

impl RouteObjective for Broken {
    fn name(&self) -> &str {
        "broken"
    }
    fn evaluate(&self, route: &RouteView<'_>) -> f64 {
        if route.length() > 150.0 {
            f64::NAN
        } else {
            route.length()
        }
    }
}

#[test]
fn bad_objectives_are_clear_errors() {
    let (costs, map) = costed(1);
    let broken = ObjectiveSet::new(vec![Arc::new(Length), Arc::new(Broken)]).unwrap();
    let err = Planner::new(&map)
        .objectives(broken)
        .iterations(5)
        .plan()
        .unwrap_err();
    assert!(
        matches!(&err, PlanError::Objective { name, .. } if name == "broken"),
        "{err}"
    );
    assert!(err.to_string().contains("gave NaN for a route"), "{err}");
    // A cost map of another size than the map.
    let small = Arc::new(CostMap::new(10, 10, vec![0; 100], 1.0, [0.0, 0.0]).unwrap());
    let set = ObjectiveSet::new(vec![Arc::new(Length), Arc::new(Cost::new(small))]).unwrap();
    let err = plan_error(Planner::new(&map).objectives(set));
    assert!(
        err.contains("the cost map is 10 x 10 cells, the map 100 x 100"),
        "{err}"
    );
    // The same cells at another resolution, or another origin.
    let cells = costs.cells().to_vec();
    for (resolution, origin) in [(0.5, [0.0, 0.0]), (1.0, [0.0, 1.0])] {
        let moved = CostMap::new(100, 100, cells.clone(), resolution, origin).unwrap();
        let set = ObjectiveSet::new(vec![Arc::new(Length), Arc::new(Cost::new(Arc::new(moved)))])
            .unwrap();
        let err = plan_error(Planner::new(&map).objectives(set));
        assert!(err.contains("they must match"), "{err}");
    }
    // Planning on the map without the cost map's obstacles: refused by name.
    let plain = bundled(1);
    let err = plan_error(Planner::new(&plain).objectives(length_cost(&costs)));
    assert!(
        err.contains("not traversable") && err.contains("free in the map"),
        "{err}"
    );
    // A start in an inscribed cell (an obstacle of the planning map).
    let inscribed = (0..costs.height())
        .flat_map(|row| (0..costs.width()).map(move |col| (col, row)))
        .find(|&(c, r)| costs.cells()[r * costs.width() + c] == imoabc::geometry::INSCRIBED)
        .unwrap();
    let start = [
        inscribed.0 as f64 + 0.5,
        (costs.height() - 1 - inscribed.1) as f64 + 0.5,
    ];
    let err = Planner::new(&map)
        .objectives(length_cost(&costs))
        .start(start)
        .plan()
        .unwrap_err();
    assert!(matches!(err, PlanError::Endpoint(_)), "{err}");
    // Cost with no cost map.
    assert_eq!(
        ObjectiveSet::parse("length,cost", &Builtins::default()).unwrap_err(),
        ObjectiveError::NoCostMap
    );
}
