//! Smoothness as a third objective, and curvature-bounded (filleted) routes,
//! checked against independent references: the raw pixels for collisions and clearance,
//! hand-computed turning, Pareto dominance by brute force.

use imoabc::algorithm::AlgorithmKind;
use imoabc::core::Problem;
use imoabc::geometry::dev::raster_reference::PixelReference;
use imoabc::geometry::{ObstacleMap, Point};
use imoabc::objectives::{Builtins, ObjectiveError, ObjectiveSet};
use imoabc::planner::{turning, Decoder, Encoding, PathProblem, PlanResult, Planner, Route};

mod common;
use common::{bundled, one_corner_cell, plan_error, points, same_on_one_and_two_threads, XorShift};

fn planner(map: &ObstacleMap, objectives: ObjectiveSet, radius: f64) -> Planner<'_, '_> {
    Planner::new(map)
        .start([0.0, 0.0])
        .goal([100.0, 100.0])
        .objectives(objectives)
        .min_turn_radius(radius)
        .iterations(40)
        .colony(30)
        .seed(3)
}

fn plan(map: &ObstacleMap, objectives: ObjectiveSet, radius: f64, threads: usize) -> PlanResult {
    planner(map, objectives, radius)
        .threads(Some(threads))
        .plan()
        .unwrap()
}

/// The least distance from the polyline to an obstacle pixel, by the pixel reference.
fn pixel_clearance(pixels: &PixelReference, line: &[Point]) -> f64 {
    line.windows(2)
        .map(|w| pixels.segment_distance(w[0], w[1]))
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn objectives_are_named_as_the_cli_takes_them() {
    let b = Builtins::default();
    for set in [
        ObjectiveSet::length_safety(),
        ObjectiveSet::length_safety_smoothness(),
        ObjectiveSet::length_only(),
    ] {
        assert_eq!(ObjectiveSet::parse(&set.name(), &b), Ok(set.clone()));
        assert_eq!(set.len(), set.names().len());
    }
    assert_eq!(
        ObjectiveSet::parse("Length, Safety ,smoothness", &b),
        Ok(ObjectiveSet::length_safety_smoothness())
    );
    let err = ObjectiveSet::parse("length,speed", &b).unwrap_err();
    assert_eq!(
        err,
        ObjectiveError::Unknown {
            name: "speed".into()
        }
    );
    assert!(
        err.to_string()
            .contains("length, safety, smoothness and cost"),
        "{err}"
    );
    assert_eq!(
        ObjectiveSet::parse("length,smoothness", &b).map(|s| s.names()),
        Ok(vec!["length".to_string(), "smoothness".to_string()])
    );
}

#[test]
fn a_zero_turn_radius_gives_back_the_polyline_routes() {
    let map = bundled(2);
    let plain = Planner::new(&map).iterations(30).seed(5).plan().unwrap();
    let zero = Planner::new(&map)
        .iterations(30)
        .seed(5)
        .min_turn_radius(0.0)
        .plan()
        .unwrap();
    assert_eq!(plain, zero);
    assert!(!plain.routes.is_empty());
    assert!(plain.routes.iter().all(|r| r.fillet.is_none()));
    // Smoothness is reported for every route, and is its waypoints' total turning.
    for r in &plain.routes {
        assert!((r.smoothness - turning(&points(&r.waypoints))).abs() < 1e-12);
    }
}

/// Every filleted route: arcs of radius ≥ R, a collision-free sampled path on the raw
/// pixels, the route's length and safety those of the path.
fn assert_drivable(map: &ObstacleMap, routes: &[Route], radius: f64) {
    let pixels = PixelReference::new(map.occupancy().unwrap());
    assert!(!routes.is_empty(), "no route to check");
    for r in routes {
        let path = r.fillet.as_ref().expect("every route is filleted");
        assert!(path.arcs.iter().all(|a| a.radius >= radius));
        let line = points(&path.polyline);
        assert_eq!(line.first(), points(&r.waypoints).first());
        assert_eq!(line.last(), points(&r.waypoints).last());
        assert!(
            !pixels.polyline_meets_interior(&line),
            "{line:?} meets an obstacle pixel"
        );
        let clearance = pixel_clearance(&pixels, &line);
        assert!(
            clearance > path.tolerance,
            "clearance {clearance} within the tolerance"
        );
        assert!(
            (clearance - r.safety).abs() < 1e-6,
            "safety {} is not the path's clearance {clearance}",
            r.safety
        );
        assert_eq!(r.length, path.length);
        // The exact path is longer than its chords and no longer than the waypoints.
        let chords: f64 = line.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
        let polyline: f64 = points(&r.waypoints)
            .windows(2)
            .map(|w| (w[1] - w[0]).norm())
            .sum();
        assert!(chords <= path.length + 1e-9 && path.length <= polyline + 1e-9);
    }
}

#[test]
fn filleted_routes_are_drivable_on_the_raw_pixels() {
    for (m, radius) in [(1, 3.0), (3, 1.5)] {
        let map = bundled(m);
        let result = plan(&map, ObjectiveSet::length_safety(), radius, 2);
        assert_eq!(result.min_turn_radius, radius);
        assert_drivable(&map, &result.routes, radius);
    }
}

#[test]
fn the_optimizers_constraint_sees_fillets_that_fail() {
    // On map 1 with the free encoding: random routes, evaluated with and without a turn
    // radius. A route feasible with fillets is feasible without, and its filleted path is
    // collision-free on the pixels; a collision-free route whose fillet fails is
    // infeasible with the radius.
    let map = bundled(1);
    let pixels = PixelReference::new(map.occupancy().unwrap());
    let (start, goal) = (Point::new(0.0, 0.0), Point::new(100.0, 100.0));
    let decoder = || Decoder::new(Encoding::Free, start, goal, 3, map.bounds());
    let plain = PathProblem::new(&map, decoder(), None, ObjectiveSet::length_safety());
    let radius = 4.0;
    let filleted = PathProblem::new(&map, decoder(), None, ObjectiveSet::length_safety())
        .with_min_turn_radius(radius);
    let mut rng = XorShift(0x2545F4914F6CDD1D);
    let (mut feasible, mut refused) = (0, 0);
    for _ in 0..3000 {
        let x: Vec<f64> = (0..6).map(|_| 100.0 * rng.unit()).collect();
        let (mut a, mut b) = ([0.0; 2], [0.0; 2]);
        let v_plain = plain.evaluate(&x, &mut a);
        let v_fillet = filleted.evaluate(&x, &mut b);
        let route = plain.route(&x);
        match filleted.fillet(&route).unwrap() {
            Ok(path) if v_plain == 0.0 => {
                let line = path.points();
                let free = !pixels.polyline_meets_interior(&line);
                let clear = free && pixel_clearance(&pixels, &line) > path.tolerance;
                assert_eq!(v_fillet == 0.0, clear, "route {x:?}");
                if clear {
                    feasible += 1;
                    assert_eq!(b[0], path.length);
                    assert!(b[0] <= a[0] + 1e-9);
                }
            }
            Ok(_) => assert!(v_fillet > 0.0),
            Err(failure) => {
                assert!(v_fillet > 0.0, "route {x:?}: {failure:?}");
                if v_plain == 0.0 {
                    refused += 1;
                    assert_eq!(v_fillet, failure.violation());
                }
            }
        }
    }
    assert!(
        feasible > 20 && refused > 20,
        "feasible {feasible}, refused {refused}"
    );
}

/// With a minimum turn radius the objectives are the filleted path's: its length, and its
/// clearance as safety (negated, capped).
#[test]
fn filleted_routes_are_scored_by_their_filleted_path() {
    let (map, decoder) = one_corner_cell();
    let x = [3.0, 3.0];
    for cap in [None, Some(2.0)] {
        let problem = PathProblem::new(&map, decoder.clone(), cap, ObjectiveSet::length_safety())
            .with_min_turn_radius(1.0);
        let route = problem.route(&x);
        let path = problem
            .fillet(&route)
            .expect("a radius")
            .expect("room for it");
        let polyline = imoabc::planner::polyline::length(&route);
        assert!(
            path.length < polyline - 1e-3,
            "{} vs {polyline}",
            path.length
        );
        let mut f = [0.0; 2];
        assert_eq!(problem.evaluate(&x, &mut f), 0.0);
        assert!((f[0] - path.length).abs() < 1e-12, "{f:?}");
        let clearance = map.polyline_clearance(&path.points()).distance;
        assert!(clearance > 10.0, "{clearance}");
        let expected = cap.map_or(clearance, |c| clearance.min(c));
        assert!((f[1] + expected).abs() < 1e-9, "cap {cap:?}: {f:?}");
    }
}

fn dominates(a: &[f64], b: &[f64]) -> bool {
    a.iter().zip(b).all(|(x, y)| x <= y) && a.iter().zip(b).any(|(x, y)| x < y)
}

#[test]
fn three_objective_fronts_are_non_dominated_and_ranked() {
    let map = bundled(1);
    for algorithm in AlgorithmKind::MULTI_OBJECTIVE {
        let result = Planner::new(&map)
            .algorithm(algorithm)
            .objectives(ObjectiveSet::length_safety_smoothness())
            .iterations(30)
            .colony(30)
            .seed(2)
            .plan()
            .unwrap();
        assert_eq!(
            result.objectives,
            ObjectiveSet::length_safety_smoothness().names()
        );
        let v: Vec<[f64; 3]> = result
            .routes
            .iter()
            .map(|r| [r.length, -r.safety, r.smoothness])
            .collect();
        assert!(v.len() >= 5, "{algorithm}: {} routes", v.len());
        for (i, a) in v.iter().enumerate() {
            for b in &v {
                assert!(!dominates(b, a), "{algorithm}: route {i} is dominated");
            }
        }
        for r in &result.routes {
            assert!((r.smoothness - turning(&points(&r.waypoints))).abs() < 1e-12);
        }
        let total: f64 = result.routes.iter().map(|r| r.membership).sum();
        assert!((total - 1.0).abs() < 1e-9);
        assert!(result
            .routes
            .windows(2)
            .all(|w| w[0].membership >= w[1].membership));
        // A third objective keeps routes the (length, safety) front would drop.
        let dominated_in_2d = v
            .iter()
            .filter(|a| v.iter().any(|b| dominates(&b[..2], &a[..2])))
            .count();
        assert!(
            dominated_in_2d > 0,
            "{algorithm}: no route trades smoothness"
        );
    }
}

#[test]
fn smooth_plans_are_the_same_on_one_and_two_threads() {
    let map = bundled(4);
    let a = same_on_one_and_two_threads(|| {
        planner(&map, ObjectiveSet::length_safety_smoothness(), 2.0)
    });
    assert!(!a.routes.is_empty());
    assert_drivable(&map, &a.routes, 2.0);
}

#[test]
fn bad_smoothness_settings_are_clear_errors() {
    let map = bundled(1);
    let abc = plan_error(
        Planner::new(&map)
            .algorithm(AlgorithmKind::Abc)
            .objectives(ObjectiveSet::length_safety_smoothness()),
    );
    assert!(abc.contains("abc optimises one objective"), "{abc}");
    for r in [-1.0, f64::NAN, f64::INFINITY] {
        let msg = plan_error(Planner::new(&map).min_turn_radius(r));
        assert!(msg.contains("minimum turn radius"), "{msg}");
    }
    // A radius no corner of the map can take leaves no route, which is not an error.
    let none = Planner::new(&map)
        .min_turn_radius(1e6)
        .iterations(5)
        .plan()
        .unwrap();
    assert!(none.routes.is_empty());
}

#[test]
fn three_objective_plans_use_the_coupled_reading() {
    use imoabc::core::algorithms::{ImoabcConfig, ImoabcReading, IncomparableRule};
    use imoabc::core::pareto::archive::Truncation;
    let map = bundled(2);
    let run = |reading: Option<ImoabcReading>| {
        let mut p = Planner::new(&map)
            .objectives(ObjectiveSet::length_safety_smoothness())
            .iterations(20)
            .colony(20)
            .seed(4);
        if let Some(r) = reading {
            p = p.imoabc_reading(r);
        }
        p.plan().unwrap()
    };
    let default = run(None);
    assert_eq!(default, run(Some(ImoabcReading::Coupled)));
    assert_ne!(default, run(Some(ImoabcReading::Anytime)));
    // Two objectives keep the one-coordinate reading (the pinned path tables).
    let two = |reading: Option<ImoabcReading>| {
        let mut p = Planner::new(&map).iterations(20).colony(20).seed(4);
        if let Some(r) = reading {
            p = p.imoabc_reading(r);
        }
        p.plan().unwrap()
    };
    assert_eq!(two(None), two(Some(ImoabcReading::OneCoordinate)));
    // The coupled reading is the anytime reading with a decaying eq.-13 rate, an archive
    // truncated by hypervolume contributions and sources that follow a candidate into it.
    let (coupled, anytime) = (ImoabcConfig::coupled(), ImoabcConfig::anytime());
    let schedule = coupled.employed_schedule.expect("a schedule");
    assert_eq!((schedule.start, schedule.end), (0.8, 0.0));
    assert_eq!(coupled.archive.truncation, Truncation::Hypervolume);
    assert_eq!(anytime.archive.truncation, Truncation::Crowding);
    assert_eq!(coupled.incomparable, IncomparableRule::AcceptIfArchived);
    assert_eq!(anytime.incomparable, IncomparableRule::KeepSource);
    assert_eq!(
        ImoabcConfig {
            employed_schedule: None,
            archive: anytime.archive,
            incomparable: anytime.incomparable,
            ..coupled
        },
        anytime
    );
}
