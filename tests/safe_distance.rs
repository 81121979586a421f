//! The planner's `safe_distance` cap (paper eq. 6's safe distance): every reported safety
//! is the route's true clearance capped at the safe distance, and the cap changes the
//! front (routes at or beyond it are equally safe, so only the shortest of them is kept).

use imoabc::geometry::ObstacleMap;
use imoabc::planner::{PlanResult, Planner};

mod common;
use common::{bundled, one_corner_cell, points};

fn plan(map: &ObstacleMap, cap: Option<f64>) -> PlanResult {
    Planner::new(map)
        .seed(2)
        .colony(30)
        .iterations(15)
        .safe_distance(cap)
        .plan()
        .unwrap()
}

/// The clearance of a route's polyline, measured by the map (not by the planner).
fn clearance(map: &ObstacleMap, waypoints: &[[f64; 2]]) -> f64 {
    map.polyline_clearance(&points(waypoints)).distance
}

#[test]
fn safety_is_the_clearance_capped_at_the_safe_distance() {
    let map = bundled(1);
    let free = plan(&map, None);
    // Uncapped, the safety is the clearance itself, and the front reaches well past 3.
    for r in &free.routes {
        assert!(
            (r.safety - clearance(&map, &r.waypoints)).abs() < 1e-9,
            "{r:?}"
        );
    }
    let widest = free.routes.iter().map(|r| r.safety).fold(0.0, f64::max);
    let cap = 3.0;
    assert!(widest > cap + 1.0, "uncapped front reaches only {widest}");

    let capped = plan(&map, Some(cap));
    assert!(!capped.routes.is_empty());
    let mut at_cap = 0;
    for r in &capped.routes {
        let c = clearance(&map, &r.waypoints);
        assert!(r.safety <= cap, "{r:?}: safety above the cap");
        assert!((r.safety - c.min(cap)).abs() < 1e-9, "{r:?}: clearance {c}");
        at_cap += usize::from(r.safety == cap);
    }
    // Routes at the cap are equally safe: only the shortest of them is non-dominated.
    assert_eq!(at_cap, 1, "{:?}", capped.front());
    // The cap changes the front: nothing beyond it, and not the uncapped front cut off.
    assert_ne!(capped.front(), free.front());
    let wider = free.routes.iter().filter(|r| r.safety > cap).count();
    assert!(
        wider > 1,
        "the uncapped front has {wider} routes beyond the cap"
    );
}

#[test]
fn a_cap_above_every_clearance_changes_nothing() {
    // Map 1's widest route keeps well under 60 from every obstacle: a cap of 60 never
    // binds, so the run is the uncapped one bit for bit.
    let map = bundled(1);
    let free = plan(&map, None);
    let loose = plan(&map, Some(60.0));
    assert_eq!(free.routes, loose.routes);
}

/// The optimizer's own view: `PathProblem::safety` and the safety objective of
/// `evaluate` are capped too, not only the reported routes (which are re-measured and
/// re-sorted, so an uncapped optimizer would still report a capped front).
#[test]
fn the_optimizers_safety_objective_is_capped() {
    use imoabc::core::Problem;
    use imoabc::objectives::ObjectiveSet;
    use imoabc::planner::PathProblem;
    let (map, decoder) = one_corner_cell();
    let x = decoder.straight_line();
    let clearance = map.polyline_clearance(&decoder.route(&x)).distance;
    assert!(clearance > 10.0, "{clearance}");
    for objectives in [
        ObjectiveSet::length_safety(),
        ObjectiveSet::length_safety_smoothness(),
    ] {
        for (cap, expected) in [(None, clearance), (Some(2.0), 2.0), (Some(60.0), clearance)] {
            let problem = PathProblem::new(&map, decoder.clone(), cap, objectives.clone());
            assert!((problem.safety(&x) - expected).abs() < 1e-9, "cap {cap:?}");
            let mut f = vec![0.0; objectives.len()];
            assert_eq!(problem.evaluate(&x, &mut f), 0.0);
            assert!((f[1] + expected).abs() < 1e-9, "cap {cap:?}: {f:?}");
            assert!((f[0] - 20.0).abs() < 1e-12);
        }
    }
}
