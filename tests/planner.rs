//! Integration tests of the planner: every reported route is collision-free by an
//! independent raster test, known answers on hand-made maps, determinism, errors.

use imoabc::algorithm::AlgorithmKind;
use imoabc::geometry::dev::raster_reference::segment_meets_interior;
use imoabc::geometry::{EndpointError, ObstacleMap, Point};
use imoabc::planner::{Encoding, PlanError, Planner};

mod common;
use common::{bundled, mask_map, plan_error, same_on_one_and_two_threads};

/// The independent check: every segment against the raw pixel squares, and inside the box.
fn assert_route_free(map: &ObstacleMap, waypoints: &[[f64; 2]], what: &str) {
    let grid = map.occupancy().expect("raster map");
    let b = map.bounds();
    for w in waypoints {
        assert!(
            w[0] >= b.min.x && w[0] <= b.max.x && w[1] >= b.min.y && w[1] <= b.max.y,
            "{what}: {w:?} outside the box"
        );
    }
    for s in waypoints.windows(2) {
        let (a, c) = (Point::new(s[0][0], s[0][1]), Point::new(s[1][0], s[1][1]));
        assert!(
            !segment_meets_interior(grid, a, c),
            "{what}: segment {a} -> {c} meets an obstacle pixel"
        );
    }
}

#[test]
fn every_reported_route_is_collision_free_on_the_bundled_maps() {
    let (mut runs, mut with_routes) = (0, 0);
    for n in 1..=4 {
        let map = bundled(n);
        for (start, goal) in [([0.0, 0.0], [100.0, 100.0]), ([0.0, 100.0], [100.0, 0.0])] {
            for algorithm in AlgorithmKind::ALL {
                for encoding in Encoding::ALL {
                    let result = Planner::new(&map)
                        .start(start)
                        .goal(goal)
                        .algorithm(algorithm)
                        .encoding(encoding)
                        .colony(40)
                        .iterations(40)
                        .seed(3)
                        .plan()
                        .unwrap();
                    let what = format!("map {n} {start:?}->{goal:?} {algorithm} {encoding}");
                    for r in &result.routes {
                        assert_eq!(r.waypoints.first(), Some(&start), "{what}");
                        assert_eq!(r.waypoints.last(), Some(&goal), "{what}");
                        assert_route_free(&map, &r.waypoints, &what);
                    }
                    if algorithm == AlgorithmKind::Abc {
                        assert!(result.routes.len() <= 1, "{what}: ABC returns one route");
                    }
                    // The guided encoding starts from the shortest guide, a feasible route:
                    // it always reports one. The others must report routes on most runs.
                    if encoding == Encoding::Guided {
                        assert!(!result.routes.is_empty(), "{what}: no route");
                    }
                    runs += 1;
                    with_routes += usize::from(!result.routes.is_empty());
                }
            }
        }
    }
    eprintln!("{with_routes} of {runs} runs reported routes");
    assert!(
        with_routes * 10 >= runs * 9,
        "{with_routes} of {runs} runs reported routes"
    );
}

#[test]
fn empty_map_shortest_route_is_the_straight_line() {
    let map = mask_map(100, 100, |_, _| false);
    let result = Planner::new(&map).seed(1).plan().unwrap();
    let shortest = result
        .routes
        .iter()
        .map(|r| r.length)
        .fold(f64::INFINITY, f64::min);
    let straight = 100.0 * 2f64.sqrt();
    assert!(
        shortest <= straight * 1.005,
        "shortest {shortest} vs straight {straight}"
    );
    assert!(shortest >= straight - 1e-9);
}

/// Without a start or goal, routes run from the box's bottom-left corner to its top-right
/// corner (on a map whose origin is not (0, 0)).
#[test]
fn the_default_endpoints_are_the_bottom_left_and_top_right_corners() {
    let map = ObstacleMap::from_mask(20, 10, &[false; 200], 0.5, [3.0, -2.0]).unwrap();
    let result = Planner::new(&map).iterations(5).seed(1).plan().unwrap();
    assert!(!result.routes.is_empty());
    for r in &result.routes {
        assert_eq!(r.waypoints.first(), Some(&[3.0, -2.0]));
        assert_eq!(r.waypoints.last(), Some(&[13.0, 3.0]));
    }
}

#[test]
fn safety_is_the_clearance_of_the_whole_polyline() {
    // One 20 x 20 obstacle covering [40, 60] x [40, 60] (rows 40..60 from the top).
    let map = mask_map(100, 100, |c, r| {
        (40..60).contains(&c) && (40..60).contains(&r)
    });
    let planner = Planner::new(&map)
        .start([0.0, 90.0])
        .goal([100.0, 90.0])
        .encoding(Encoding::Line)
        .waypoints(3);
    let problem = planner.problem().unwrap();
    // Straight along y = 90: 30 above the obstacle's top edge.
    assert!((problem.safety(&[0.0, 0.0, 0.0]) - 30.0).abs() < 1e-9);
    // Push the middle waypoint (x = 50) down to y = 70: the segments' nearest approach
    // is that waypoint, 10 above the top edge y = 60 (line encoding: the left normal of
    // +x is +y, so the offset is -20).
    assert!((problem.safety(&[0.0, -20.0, 0.0]) - 10.0).abs() < 1e-9);
    // A segment passing a corner diagonally: clearance is measured along the segment,
    // not at the nodes. Route (0,90) -> (50, 65) -> (100, 90): the node (50, 65) is 5
    // above the edge.
    assert!((problem.safety(&[0.0, -25.0, 0.0]) - 5.0).abs() < 1e-9);
}

#[test]
fn same_seed_same_routes_on_one_and_two_threads() {
    let map = bundled(2);
    let one = same_on_one_and_two_threads(|| Planner::new(&map).seed(7).iterations(30));
    assert!(!one.routes.is_empty());
}

#[test]
fn bad_endpoints_are_typed_errors() {
    let map = mask_map(100, 100, |c, r| {
        (40..60).contains(&c) && (40..60).contains(&r)
    });
    let err = |p: Planner<'_, '_>| p.plan().unwrap_err();
    assert!(matches!(
        err(Planner::new(&map).start([50.0, 50.0])),
        PlanError::Endpoint(EndpointError::InsideObstacle { which: "start", .. })
    ));
    assert!(matches!(
        err(Planner::new(&map).goal([45.0, 55.0])),
        PlanError::Endpoint(EndpointError::InsideObstacle { which: "goal", .. })
    ));
    assert!(matches!(
        err(Planner::new(&map).start([-1.0, 0.0])),
        PlanError::Endpoint(EndpointError::OutsideMap { which: "start", .. })
    ));
    assert!(matches!(
        err(Planner::new(&map).goal([0.0, f64::NAN])),
        PlanError::Endpoint(EndpointError::OutsideMap { which: "goal", .. })
    ));
    assert!(matches!(
        err(Planner::new(&map).start([5.0, 5.0]).goal([5.0, 5.0])),
        PlanError::StartEqualsGoal(..)
    ));
    assert!(matches!(
        err(Planner::new(&map).waypoints(0)),
        PlanError::InvalidSetting(_)
    ));
    assert!(matches!(
        err(Planner::new(&map).colony(0)),
        PlanError::Optimizer(_)
    ));
    let message = err(Planner::new(&map).start([50.0, 50.0])).to_string();
    assert!(
        message.contains("start") && message.contains("obstacle"),
        "{message}"
    );
}

#[test]
fn a_goal_walled_off_is_an_error_naming_both_regions() {
    // A closed ring (cells 80..96 x rows 4..20, two thick) round the goal.
    let map = mask_map(100, 100, |c, r| {
        let in_box = (80..96).contains(&c) && (4..20).contains(&r);
        in_box && (!(82..94).contains(&c) || !(6..18).contains(&r))
    });
    assert!(imoabc::reference::shortest_path(&map, [0.0, 0.0], [88.0, 88.0], 0.0).is_none());
    let e = Planner::new(&map).goal([88.0, 88.0]).plan().unwrap_err();
    assert!(
        matches!(
            e,
            PlanError::Endpoint(EndpointError::NotConnected {
                start_cells: 9_744,
                goal_cells: 144,
                ..
            })
        ),
        "{e:?}"
    );
    assert!(e.to_string().contains("not connected"), "{e}");
    // A wall from the top edge to the bottom edge: the edge is no way round it.
    let wall = mask_map(100, 100, |c, _| c == 50);
    let refusal = |start, goal| match Planner::new(&wall).start(start).goal(goal).plan() {
        Err(PlanError::Endpoint(e)) => e,
        other => panic!("{start:?} -> {goal:?}: {other:?}"),
    };
    let e = refusal([10.0, 50.0], [90.0, 50.0]);
    assert!(matches!(e, EndpointError::NotConnected { .. }), "{e:?}");
    // A start on the edge beside that wall: on the wall itself.
    let e = refusal([50.5, 100.0], [90.0, 50.0]);
    assert!(
        matches!(e, EndpointError::OnWall { which: "start", .. }),
        "{e:?}"
    );
}

#[test]
fn a_map_with_no_feasible_route_says_so_without_error() {
    // A polygon map (no cells, so no region check) whose goal a closed ring surrounds.
    let json = r#"{"width": 100, "height": 100, "obstacles": [{"exterior": [[70, 70], [95, 70], [95, 95], [70, 95]], "holes": [[[75, 75], [90, 75], [90, 90], [75, 90]]]}]}"#;
    let map = ObstacleMap::from_json_str(json).unwrap();
    assert!(imoabc::reference::shortest_path(&map, [5.0, 5.0], [80.0, 80.0], 0.0).is_none());
    let result = Planner::new(&map)
        .start([5.0, 5.0])
        .goal([80.0, 80.0])
        .iterations(20)
        .colony(20)
        .seed(1)
        .plan()
        .unwrap();
    assert!(result.routes.is_empty());
    assert!(result.best().is_none());
    assert!(result.evaluations > 0);
}

#[test]
fn routes_are_ranked_non_dominated_and_memberships_sum_to_one() {
    let map = bundled(1);
    let result = Planner::new(&map).seed(2).iterations(60).plan().unwrap();
    assert!(result.routes.len() > 1);
    let sum: f64 = result.routes.iter().map(|r| r.membership).sum();
    assert!((sum - 1.0).abs() < 1e-9);
    for (i, r) in result.routes.iter().enumerate() {
        assert_eq!(r.rank, i + 1);
        for o in &result.routes {
            let dominates = o.length <= r.length
                && o.safety >= r.safety
                && (o.length < r.length || o.safety > r.safety);
            assert!(!dominates, "route {} is dominated", r.rank);
        }
    }
    assert!(result
        .routes
        .windows(2)
        .all(|w| w[0].membership >= w[1].membership));
    assert_eq!(result.history.len(), result.cycles + 1);
    // The accessors read the same routes.
    assert_eq!(result.best(), result.routes.first());
    let pairs: Vec<[f64; 2]> = result.routes.iter().map(|r| [r.length, r.safety]).collect();
    assert_eq!(result.front(), pairs);
    let triples: Vec<[f64; 3]> = result
        .routes
        .iter()
        .map(|r| [r.length, r.safety, r.smoothness])
        .collect();
    assert_eq!(result.front3(), triples);
    assert!(triples.iter().all(|t| t[2] > 0.0), "every route bends");
}

/// A route whose two segments each end on a pinch corner squeezes through the
/// diagonal gap. The optimizer's own constraint must see it (violation > 0), not only the
/// final collision filter.
#[test]
fn a_route_through_a_pinch_corner_is_infeasible_to_the_optimizer() {
    use imoabc::core::Problem;
    use imoabc::objectives::ObjectiveSet;
    use imoabc::planner::{Decoder, PathProblem, PINCH_VIOLATION};
    // 11 x 2: the corner (10, 1) is a pinch between cells (9, row 0) and (10, row 1).
    let map = mask_map(11, 2, |c, r| {
        (r == 0 && (6..=9).contains(&c)) || (r == 1 && [1, 2, 6, 7, 10].contains(&c))
    });
    let (start, goal) = (Point::new(9.5, 0.2), Point::new(10.6, 1.7));
    let decoder = Decoder::new(Encoding::Free, start, goal, 1, map.bounds());
    let problem = PathProblem::new(&map, decoder, None, ObjectiveSet::length_safety());
    let mut f = [0.0; 2];
    let through = problem.evaluate(&[10.0, 1.0], &mut f);
    assert_eq!(through, PINCH_VIOLATION);
    assert!(problem.collides(&[10.0, 1.0]));
    // The two free cells meet only at the pinch: any other waypoint crosses an obstacle
    // cell, by its inside length.
    let beside = problem.evaluate(&[10.0, 0.4], &mut f);
    assert!(
        beside > 0.1,
        "(10, 0.4) -> (10.6, 1.7) crosses cell (10, row 1): {beside}"
    );
}

/// Sizes that cannot fit in memory are refused up front, not aborted on.
#[test]
fn huge_sizes_are_errors_not_aborts() {
    let map = bundled(1);
    let msg = plan_error(Planner::new(&map).colony(1_000_000_000));
    assert!(msg.contains("colony 1000000000 is too large"), "{msg}");
    let msg = plan_error(Planner::new(&map).waypoints(1 << 40));
    assert!(msg.contains("waypoints must be at most"), "{msg}");
    // A huge iteration count reserves nothing up front (the guided plan stops by patience).
    let long = Planner::new(&map)
        .colony(10)
        .iterations(1 << 40)
        .seed(1)
        .plan();
    assert!(long.is_ok_and(|r| r.cycles < 1000));
    // Just below the limits is accepted (and the limit is on values, not on the colony).
    let ok = Planner::new(&map)
        .colony(4)
        .iterations(1)
        .waypoints(imoabc::planner::MAX_WAYPOINTS)
        .preset(imoabc::planner::Preset::Paper)
        .waypoints(imoabc::planner::MAX_WAYPOINTS)
        .plan();
    assert!(ok.is_ok(), "{:?}", ok.err());
}

/// The guided encoding stops after `DEFAULT_PATIENCE` cycles without progress; the paper's
/// line encoding always runs every iteration (its table must stay reproducible), whether
/// chosen by preset or by encoding.
#[test]
fn patience_applies_to_the_guided_encoding_only() {
    use imoabc::planner::{Preset, DEFAULT_PATIENCE};
    let map = bundled(2);
    let run = |p: Planner<'_, '_>| p.colony(20).iterations(80).seed(3).plan().unwrap();
    let line = run(Planner::new(&map).encoding(Encoding::Line));
    assert_eq!(line.cycles, 80);
    // The line encoding reports its decoded routes as they are (it does not tighten).
    assert!(!line.routes.is_empty());
    let paper = run(Planner::new(&map).preset(Preset::Paper));
    assert_eq!(paper, line);
    let guided = Planner::new(&map)
        .colony(20)
        .iterations(400)
        .seed(3)
        .plan()
        .unwrap();
    assert!(guided.cycles < 400, "{} cycles", guided.cycles);
    assert!(guided.cycles >= DEFAULT_PATIENCE);
    let forced = Planner::new(&map)
        .colony(20)
        .iterations(60)
        .patience(None)
        .seed(3)
        .plan()
        .unwrap();
    assert_eq!(forced.cycles, 60);
}

/// A map with two corridors from (5, 20) to (55, 20) through two walls: a short one
/// through two offset 6-wide gaps, and a long one over the top of the first wall and under
/// the second. The guides must reach the top of the short corridor (its safest route, by
/// the exact reference front), not only the threshold the lattice search found there.
#[test]
fn guides_reach_the_top_of_a_narrow_corridor_before_the_front_switches_corridor() {
    let (w, h) = (60usize, 40usize);
    let wall_a = |x: usize, y: usize| (20..24).contains(&x) && !(8..14).contains(&y) && y < 30;
    let wall_b = |x: usize, y: usize| (36..40).contains(&x) && !(26..32).contains(&y) && y >= 10;
    // Row 0 is the top row: cell (x, row) covers y in [h-1-row, h-row].
    let mask: Vec<bool> = (0..w * h)
        .map(|i| {
            let (x, y) = (i % w, h - 1 - i / w);
            wall_a(x, y) || wall_b(x, y)
        })
        .collect();
    let map = ObstacleMap::from_mask(w, h, &mask, 1.0, [0.0, 0.0]).unwrap();
    let (start, goal) = ([5.0, 20.0], [55.0, 20.0]);
    let front = imoabc::reference::reference_front(&map, start, goal, 40).unwrap();
    // The two corridors: lengths split where the front jumps.
    let lengths: Vec<f64> = front.points.iter().map(|p| p.length).collect();
    let split = lengths
        .windows(2)
        .find(|w| w[1] > w[0] * 1.05)
        .map(|w| 0.5 * (w[0] + w[1]))
        .expect("the front switches corridor");
    let top = front
        .points
        .iter()
        .filter(|p| p.length < split)
        .map(|p| p.clearance)
        .fold(0.0, f64::max);
    let guides = guides_between(&map, start, goal);
    let best = guides
        .guides
        .iter()
        .filter(|g| {
            g.points
                .windows(2)
                .map(|s| (s[1] - s[0]).norm())
                .sum::<f64>()
                < split
        })
        .map(|g| map.polyline_clearance(&g.points).distance)
        .fold(0.0, f64::max);
    assert!(
        best >= 0.98 * top,
        "safest guide of the short corridor has clearance {best}, the corridor's top is {top}"
    );
}

/// The planner's guides from `start` to `goal` on `map`, at its default levels.
fn guides_between(map: &ObstacleMap, start: [f64; 2], goal: [f64; 2]) -> imoabc::planner::Guides {
    let graph = imoabc::roadmap::VisibilityGraph::new(map);
    imoabc::planner::find_guides(
        &graph,
        Point::new(start[0], start[1]),
        Point::new(goal[0], goal[1]),
        imoabc::planner::GUIDE_LEVELS,
    )
}

/// The guided encoding's offsets reach twice the guides' bottleneck clearance, at least
/// 2 % of the map's diagonal: a wide-open map takes the first, a wall with a narrow door the
/// second.
#[test]
fn guided_offsets_reach_twice_the_bottleneck_or_two_percent_of_the_diagonal() {
    let open = mask_map(40, 40, |c, r| {
        (18..22).contains(&c) && (18..22).contains(&r)
    });
    let door = mask_map(100, 60, |c, r| c == 50 && r != 30);
    for (map, start, goal, bottleneck_sets_it) in [
        (&open, [2.0, 20.0], [38.0, 20.0], true),
        (&door, [10.0, 30.5], [90.0, 30.5], false),
    ] {
        let b = guides_between(map, start, goal).bottleneck;
        let bounds = map.bounds();
        let diagonal = (bounds.max - bounds.min).norm();
        assert_eq!(
            2.0 * b > 0.02 * diagonal,
            bottleneck_sets_it,
            "bottleneck {b}"
        );
        let problem = Planner::new(map).start(start).goal(goal).problem().unwrap();
        let decoder = problem.decoder();
        let n = decoder.waypoints();
        let offsets = &decoder.bounds()[decoder.dimension() - 2 * n..];
        let expected = (2.0 * b).max(0.02 * diagonal);
        assert!(
            offsets.iter().all(|&o| o == (-expected, expected)),
            "{offsets:?} vs ±{expected}"
        );
    }
}

/// A 140 × 140 map (too big for the half-cell lattice) split by a wall with two doors: a
/// near one 3 cells wide (clearance 1.5) and a far one 4 cells wide (clearance 2). The cell
/// lattice rates both doors 1.5 (a 4-wide door's middle is on a cell corner), so without
/// the corner lattice no guide uses the far door and the front's top (the exact front's
/// largest clearance) is missed.
#[test]
fn guides_find_the_widest_door_when_its_width_is_even() {
    let n = 140usize;
    let wall = |x: usize, y: usize| {
        (68..72).contains(&x) && !(60..63).contains(&y) && !(120..124).contains(&y)
    };
    let mask: Vec<bool> = (0..n * n).map(|i| wall(i % n, n - 1 - i / n)).collect();
    let map = ObstacleMap::from_mask(n, n, &mask, 1.0, [0.0, 0.0]).unwrap();
    let (start, goal) = ([30.0, 61.5], [110.0, 61.5]);
    let front = imoabc::reference::reference_front(&map, start, goal, 40).unwrap();
    let top = front.points.iter().map(|p| p.clearance).fold(0.0, f64::max);
    assert!((top - 2.0).abs() < 1e-2, "the far door's clearance: {top}");
    let guides = guides_between(&map, start, goal);
    let best = guides
        .guides
        .iter()
        .map(|g| map.polyline_clearance(&g.points).distance)
        .fold(0.0, f64::max);
    assert!(best >= 0.98 * top, "safest guide {best}, exact top {top}");
}

/// The optimizer's own view of a route, against the brute-force pixel reference on random
/// maps and random decision vectors: its safety objective is the route's clearance (the
/// bounded searches of `PathProblem::safety` find the same minimum), a route that meets an
/// obstacle's interior has violation > 0 (and `PathProblem::collides` says it meets one), and a
/// violation-free route inside the box meets none.
#[test]
fn the_path_problem_agrees_with_the_pixel_reference_on_random_maps() {
    use imoabc::core::Problem;
    use imoabc::geometry::dev::raster_reference::PixelReference;
    use imoabc::objectives::ObjectiveSet;
    use imoabc::planner::{Decoder, PathProblem};
    let mut state = 11u64;
    let mut unit = || {
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    };
    let (mut feasible, mut colliding, mut safe, mut outside) = (0, 0, 0, 0);
    for _ in 0..12 {
        let (w, h) = (24, 18);
        let cover = 0.01 + 0.04 * unit();
        let cells: Vec<bool> = (0..w * h).map(|_| unit() < cover).collect();
        let map = mask_map(w, h, |c, r| cells[r * w + c]);
        let reference = PixelReference::new(map.occupancy().unwrap());
        let (start, goal) = (Point::new(0.0, 0.0), Point::new(w as f64, h as f64));
        for encoding in [Encoding::Free, Encoding::Line] {
            let decoder = Decoder::new(encoding, start, goal, 2, map.bounds());
            let problem = PathProblem::new(&map, decoder, None, ObjectiveSet::length_safety());
            let bounds = problem.bounds();
            for sample in 0..60 {
                let mut x: Vec<f64> = bounds
                    .iter()
                    .map(|&(lo, hi)| lo + (hi - lo) * unit())
                    .collect();
                // Every fourth free route has a waypoint moved out of the box.
                if encoding == Encoding::Free && sample % 4 == 0 {
                    x[0] = if unit() < 0.5 {
                        -1.0 - 3.0 * unit()
                    } else {
                        w as f64 + 1.0 + 3.0 * unit()
                    };
                }
                let mut f = [0.0; 2];
                let violation = problem.evaluate(&x, &mut f);
                let route = problem.route(&x);
                let meets = reference.polyline_meets_interior(&route);
                let clearance = route
                    .windows(2)
                    .map(|s| reference.segment_distance(s[0], s[1]))
                    .fold(f64::INFINITY, f64::min);
                let inside_box = route.iter().all(|&p| map.point_in_box(p));
                assert_eq!(problem.collides(&x), meets, "{route:?}: collides");
                if meets {
                    colliding += 1;
                    assert!(violation > 0.0, "{route:?} meets an obstacle, violation 0");
                } else if inside_box {
                    assert_eq!(violation, 0.0, "{route:?} is free, violation {violation}");
                }
                if !inside_box {
                    outside += 1;
                    assert!(violation > 0.0, "{route:?} leaves the box, violation 0");
                }
                // Feasible or not, the safety objective is the route's clearance.
                assert!(
                    (-f[1] - clearance).abs() <= 1e-9,
                    "{route:?}: safety {} against the pixels' {clearance}",
                    -f[1]
                );
                assert!((problem.safety(&x) - clearance).abs() <= 1e-9);
                if violation == 0.0 {
                    feasible += 1;
                    safe += usize::from(clearance > 0.0);
                }
                let length: f64 = route.windows(2).map(|s| (s[1] - s[0]).norm()).sum();
                assert!((f[0] - length).abs() <= 1e-9 * length);
            }
        }
    }
    // The sample must exercise every branch.
    assert!(
        feasible > 20 && colliding > 20 && safe > 10 && outside > 10,
        "{feasible} {colliding} {safe} {outside}"
    );
}
