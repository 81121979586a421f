//! Unit tests of the planner's cycle bookkeeping: the stagnation rule behind
//! [`Planner::patience`](super::Planner::patience) and the history points, on fronts
//! written by hand.

use super::finish::{fill_front, measure, routes_of, tighten_front, Measured};
use super::stall::{history_point, Stall};
use super::{
    polish, HistoryPoint, PathProblem, Planner, Preset, DEFAULT_PATIENCE, FILL_ROUTES,
    PATIENCE_GAIN,
};
use crate::objectives::ObjectiveSet;
use crate::planner::test_maps::map_where;
use crate::planner::Encoding;
use imoabc_core::pareto::pareto_dominates;
use imoabc_core::{CycleReport, Solution};
use imoabc_geometry::{ObstacleMap, Point};

fn member(objectives: &[f64], violation: f64) -> Solution {
    Solution {
        x: vec![0.0],
        objectives: objectives.to_vec(),
        violation,
    }
}

fn feasible(objectives: &[f64]) -> Solution {
    member(objectives, 0.0)
}

/// Feeds one front to the rule as the report of `cycle`.
fn stagnant_after(stall: &mut Stall, cycle: usize, front: &[Solution]) -> bool {
    stall.stagnant(&CycleReport {
        cycle,
        evaluations: 10 * cycle as u64,
        front,
    })
}

/// Feeds each front in turn and returns the rule's answer after each.
fn answers(stall: &mut Stall, fronts: &[Vec<Solution>]) -> Vec<bool> {
    fronts
        .iter()
        .enumerate()
        .map(|(cycle, f)| stagnant_after(stall, cycle, f))
        .collect()
}

/// A cost (the default reference rule): one span beyond the worst value of the first
/// front, or one |worst| when the span is smaller.
#[test]
fn other_objectives_take_their_reference_one_span_beyond_the_first_front() {
    use crate::objectives::{Length, RouteObjective, Smoothness};
    struct Energy;
    impl RouteObjective for Energy {
        fn name(&self) -> &str {
            "energy"
        }
        fn evaluate(&self, _: &crate::objectives::RouteView<'_>) -> f64 {
            0.0
        }
    }
    assert_eq!(Energy.patience_reference(2.0, 5.0, 6), 10.0);
    assert_eq!(Energy.patience_reference(0.0, 10.0, 6), 20.0);
    assert_eq!(Energy.patience_reference(-4.0, -1.0, 6), 2.0);
    assert_eq!(Energy.patience_reference(0.0, 0.0, 6), 1e-9);
    assert_eq!(Length.patience_reference(7.0, 30.0, 6), 14.0);
    assert_eq!(
        Smoothness.patience_reference(0.0, 1.0, 3),
        3.0 * std::f64::consts::PI
    );
    // A front of zero cost still has a hypervolume: its routes' costs are below 1e-9.
    let set = ObjectiveSet::new(vec![
        std::sync::Arc::new(Length),
        std::sync::Arc::new(Energy),
    ])
    .unwrap();
    let mut stall = Stall::new(Some(1), &set, 6);
    assert!(!stagnant_after(&mut stall, 0, &[feasible(&[10.0, 0.0])]));
    assert!(stagnant_after(&mut stall, 1, &[feasible(&[10.0, 0.0])]));
    assert!(!stagnant_after(&mut stall, 2, &[feasible(&[9.0, 0.0])]));
}

#[test]
fn without_patience_a_run_never_stagnates() {
    let mut stall = Stall::new(None, &ObjectiveSet::length_safety(), 6);
    let front = vec![feasible(&[10.0, -1.0])];
    assert_eq!(answers(&mut stall, &vec![front; 30]), vec![false; 30]);
}

#[test]
fn an_unchanged_front_stops_the_run_after_patience_reports() {
    // Reference (2 · 10, 0): the first front's hypervolume is 10 · 1 = 10 > 0, progress;
    // every repeat of it counts one cycle without progress, the third ends the run.
    let mut stall = Stall::new(Some(3), &ObjectiveSet::length_safety(), 6);
    let front = vec![feasible(&[10.0, -1.0])];
    assert_eq!(
        answers(&mut stall, &vec![front; 5]),
        [false, false, false, true, true]
    );
}

#[test]
fn a_front_of_routes_with_zero_safety_stagnates_too() {
    // Routes that touch an obstacle are feasible with safety 0: the hypervolume stays 0,
    // which is no gain over 0, from the first report on.
    let mut stall = Stall::new(Some(2), &ObjectiveSet::length_safety(), 6);
    let touching = vec![feasible(&[10.0, 0.0])];
    assert_eq!(answers(&mut stall, &vec![touching; 3]), [false, true, true]);
}

#[test]
fn fronts_without_a_feasible_member_neither_count_nor_reset() {
    let mut stall = Stall::new(Some(2), &ObjectiveSet::length_safety(), 6);
    let good = vec![feasible(&[10.0, -1.0])];
    // A better member that violates a constraint is not progress.
    let tempting = vec![feasible(&[10.0, -1.0]), member(&[5.0, -9.0], 0.5)];
    let nothing = vec![member(&[5.0, -9.0], 0.5)];
    let fronts = [good.clone(), nothing.clone(), tempting, nothing, good];
    // Progress, no count, flat (1), no count, flat (2) → stagnant.
    assert_eq!(
        answers(&mut stall, &fronts),
        [false, false, false, false, true]
    );
}

#[test]
fn progress_is_a_relative_gain_above_patience_gain() {
    // hv(10, -s) = 10 s against the reference (20, 0). A gain of half PATIENCE_GAIN is
    // flat, one of twice PATIENCE_GAIN resets the count.
    let front = |s: f64| vec![feasible(&[10.0, -s])];
    let small = 1.0 + 0.5 * PATIENCE_GAIN;
    let large = 1.0 + 2.0 * PATIENCE_GAIN;
    let mut stall = Stall::new(Some(2), &ObjectiveSet::length_safety(), 6);
    let fronts = [
        front(1.0),
        front(small),
        front(small * large),
        front(small * large),
    ];
    assert_eq!(answers(&mut stall, &fronts), [false, false, false, false]);
    assert!(stagnant_after(&mut stall, 4, &front(small * large)));
}

#[test]
fn the_reference_length_is_twice_the_first_shortest_length_and_stays() {
    // First front: lengths 10 and 14 → reference length 20, hv = 10·1 + 6·1 = 16.
    // Shortening the best route to 9.9994 adds 0.0006: a relative gain of 3.75e-5, flat.
    // (A reference of 12 would make it 0.0006 / 2 = 3e-4, progress.)
    let mut stall = Stall::new(Some(1), &ObjectiveSet::length_safety(), 6);
    let first = vec![feasible(&[10.0, -1.0]), feasible(&[14.0, -2.0])];
    let shorter = vec![feasible(&[9.9994, -1.0]), feasible(&[14.0, -2.0])];
    assert!(!stagnant_after(&mut stall, 0, &first));
    assert!(stagnant_after(&mut stall, 1, &shorter));
    // A much shorter route later is progress measured against the same reference.
    let mut stall = Stall::new(Some(1), &ObjectiveSet::length_safety(), 6);
    assert!(!stagnant_after(&mut stall, 0, &first));
    let much_shorter = [feasible(&[5.0, -1.0]), feasible(&[14.0, -2.0])];
    // hv 15 + 12 - 6 = 21 against the first reference; against a new one (10) it is 5.
    assert!(!stagnant_after(&mut stall, 1, &much_shorter));
}

#[test]
fn three_objective_fronts_use_pi_per_waypoint_as_the_reference_turning() {
    // Two waypoints: reference (20, 0, 2π). hv(10, -1, t) = 10 · 1 · (2π - t).
    let mut stall = Stall::new(Some(1), &ObjectiveSet::length_safety_smoothness(), 2);
    let at = |t: f64| feasible(&[10.0, -1.0, t]);
    assert!(!stagnant_after(&mut stall, 0, &[at(1.0)]));
    assert!(!stagnant_after(&mut stall, 1, &[at(0.5)]));
    assert!(stagnant_after(&mut stall, 2, &[at(0.5)]));
    // A shorter route that turns 5.5 adds 1 · 1 · (2π - 5.5) = 0.78 to 52.8: progress
    // below 2π, nothing below π + 2 or π / 2.
    let mut stall = Stall::new(Some(1), &ObjectiveSet::length_safety_smoothness(), 2);
    assert!(!stagnant_after(&mut stall, 0, &[at(1.0)]));
    let turning_more = [at(1.0), feasible(&[9.0, -1.0, 5.5])];
    assert!(!stagnant_after(&mut stall, 1, &turning_more));
    // Turning beyond the reference adds nothing.
    let mut stall = Stall::new(Some(1), &ObjectiveSet::length_safety_smoothness(), 2);
    assert!(!stagnant_after(&mut stall, 0, &[at(1.0)]));
    let beyond = [at(1.0), feasible(&[9.0, -1.0, 6.5])];
    assert!(stagnant_after(&mut stall, 1, &beyond));
}

#[test]
fn history_points_report_each_objectives_feasible_best_in_its_direction() {
    // The safest member first: the first value seen must be read as it is, too.
    let front = [
        feasible(&[15.0, -3.0]),
        feasible(&[12.0, -1.0]),
        feasible(&[10.0, -0.5]),
        // Infeasible members are better in both and must not be reported.
        member(&[4.0, -9.0], 1e-3),
    ];
    let report = CycleReport {
        cycle: 7,
        evaluations: 700,
        front: &front,
    };
    let best = |pairs: &[(&str, f64)]| -> std::collections::BTreeMap<String, f64> {
        pairs.iter().map(|&(n, v)| (n.to_string(), v)).collect()
    };
    assert_eq!(
        history_point(&report, &ObjectiveSet::length_safety()),
        HistoryPoint {
            cycle: 7,
            evaluations: 700,
            best: best(&[("length", 10.0), ("safety", 3.0)]),
        }
    );
    // Objectives by their names and directions, in any order: (safety, length).
    let swapped = ObjectiveSet::from_names(&["safety", "length"], &Default::default()).unwrap();
    let front_swapped = [feasible(&[-3.0, 15.0]), feasible(&[-0.5, 10.0])];
    let point = |front: &[Solution], objectives: &ObjectiveSet| {
        history_point(
            &CycleReport {
                cycle: 1,
                evaluations: 1,
                front,
            },
            objectives,
        )
        .best
    };
    assert_eq!(
        point(&front_swapped, &swapped),
        best(&[("length", 10.0), ("safety", 3.0)])
    );
    // Length alone (ABC); nothing feasible: nothing reported.
    let single = [feasible(&[11.0]), feasible(&[9.0])];
    assert_eq!(
        point(&single, &ObjectiveSet::length_only()),
        best(&[("length", 9.0)])
    );
    let nothing = [member(&[4.0, -9.0], 1.0)];
    assert!(point(&nothing, &ObjectiveSet::length_safety()).is_empty());
}

#[test]
fn presets_name_their_encoding_and_patience() {
    assert_eq!(Preset::Guided.encoding(), Encoding::Guided);
    assert_eq!(Preset::Paper.encoding(), Encoding::Line);
    assert_eq!(Preset::Guided.patience(), Some(DEFAULT_PATIENCE));
    assert_eq!(Preset::Paper.patience(), None);
    for p in Preset::ALL {
        assert_eq!(p.to_string(), p.name());
        assert_eq!(p.name().to_uppercase().parse::<Preset>(), Ok(p));
    }
    assert_eq!(
        (Preset::Guided.name(), Preset::Paper.name()),
        ("guided", "paper")
    );
    assert_eq!(
        "line".parse::<Preset>(),
        Err("unknown preset 'line' (expected guided or paper)".to_string())
    );
}

/// A planner from (5, 20) to (95, 20) on [`pillar_map`], past the pillar.
fn pillar_planner(map: &ObstacleMap) -> Planner<'_, '_> {
    Planner::new(map).start([5.0, 20.0]).goal([95.0, 20.0])
}

/// The guided problem of [`pillar_planner`] and two routes below the pillar: one grazing
/// it (safety 0.198), one wide (safety 12, longer).
fn pillar_routes(map: &ObstacleMap) -> (PathProblem<'_>, Vec<Measured>) {
    let problem = pillar_planner(map).problem().unwrap();
    let route = |points: &[[f64; 2]]| {
        let points: Vec<Point> = points.iter().map(|q| Point::new(q[0], q[1])).collect();
        let safety = problem.safety_of(&points);
        measure(&problem, points, safety).unwrap()
    };
    let grazing = route(&[[5.0, 20.0], [40.0, 14.8], [60.0, 14.8], [95.0, 20.0]]);
    let wide = route(&[[5.0, 20.0], [30.0, 3.0], [70.0, 3.0], [95.0, 20.0]]);
    (problem, vec![grazing, wide])
}

/// A 100 × 40 map with a pillar x in [40, 60], y in [15, 25].
fn pillar_map() -> ObstacleMap {
    map_where(100, 40, 1.0, [0.0, 0.0], |x, y| {
        (40..60).contains(&x) && (15..25).contains(&y)
    })
}

/// The (length, −safety) non-dominated routes, distinct by objectives.
fn distinct_front(routes: &[Measured]) -> Vec<[f64; 2]> {
    let v: Vec<[f64; 2]> = routes.iter().map(|m| [m.length, -m.safety]).collect();
    let mut front: Vec<[f64; 2]> = v
        .iter()
        .filter(|a| !v.iter().any(|b| pareto_dominates(b, *a)))
        .copied()
        .collect();
    front.sort_by(|a, b| a[0].total_cmp(&b[0]));
    front.dedup();
    front
}

#[test]
fn fill_front_inflates_into_the_widest_gaps_up_to_fill_routes() {
    let map = pillar_map();
    let (problem, mut routes) = pillar_routes(&map);
    let (grazing, wide) = (
        (routes[0].length, routes[0].safety),
        (routes[1].length, routes[1].safety),
    );
    assert!(grazing.1 < 0.2 && wide.1 == 12.0 && grazing.0 < wide.0);
    // A duplicate of the grazing route is one front member, not two.
    routes.push(Measured {
        points: routes[0].points.clone(),
        values: routes[0].values.clone(),
        fillet: None,
        ..routes[0]
    });
    fill_front(&problem, &mut routes);
    let front = distinct_front(&routes);
    assert_eq!(front.len(), FILL_ROUTES, "{front:?}");
    let added = &routes[3..];
    for m in added {
        assert!(!map.polyline_collides(&m.points));
        assert!((problem.safety_of(&m.points) - m.safety).abs() < 1e-12);
        assert!(m.safety > grazing.1 && m.safety < wide.1 && m.length < wide.0);
        assert_eq!(
            (m.points[0], *m.points.last().unwrap()),
            (routes[0].points[0], routes[0].points[3])
        );
    }
    // Every added route lies in the widest untried gap (failed gaps: the next test).
    replay_gap_choice(grazing, wide, added);
}

/// Replays [`fill_front`]'s gap choice from a front of two routes, `lo` and `hi` (length,
/// safety): each added route must lie at or above the middle of the widest gap of the
/// current front (its non-dominated routes by safety: a pulled route may dominate earlier
/// ones) not yet tried, and the wider gaps it skipped were tried and failed. Returns
/// those failed gaps (as safety pairs).
fn replay_gap_choice(lo: (f64, f64), hi: (f64, f64), added: &[Measured]) -> Vec<(f64, f64)> {
    let mut routes = vec![lo, hi];
    let mut failed: Vec<(f64, f64)> = Vec::new();
    let objective = |r: &(f64, f64)| [r.0, -r.1];
    for m in added {
        let mut front: Vec<(f64, f64)> = routes
            .iter()
            .filter(|a| {
                !routes
                    .iter()
                    .any(|b| pareto_dominates(&objective(b), &objective(a)))
            })
            .copied()
            .collect();
        front.sort_by(|a, b| a.1.total_cmp(&b.1));
        front.dedup();
        let mut gaps: Vec<(f64, f64)> = front
            .windows(2)
            .map(|w| (w[0].1, w[1].1))
            .filter(|g| !failed.contains(g))
            .collect();
        gaps.sort_by(|a, b| (b.1 - b.0).total_cmp(&(a.1 - a.0)));
        let k = gaps
            .iter()
            .position(|&(lo, hi)| m.safety > lo && m.safety < hi)
            .unwrap_or_else(|| panic!("{} is in no untried gap of {front:?}", m.safety));
        failed.extend(&gaps[..k]);
        let (lo, hi) = gaps[k];
        assert!(
            m.safety >= 0.5 * (lo + hi),
            "{} below the middle of ({lo}, {hi})",
            m.safety
        );
        routes.push((m.length, m.safety));
    }
    failed
}

/// A pillar (x in [40, 60), y in [18, 28)) over a floor (x in [30, 70), y < 14) that
/// leaves a corridor 4 wide below it; the safe route goes above the pillar. Gaps from a
/// route below to one above whose middle is above 2 fail, and filled routes (string-pulled)
/// may dominate earlier ones, so filling needs more tries than the cap `2 + FILL_ROUTES`
/// would allow: 32 (measured), within the cap of twice FILL_ROUTES.
#[test]
fn fill_front_keeps_trying_after_failed_gaps() {
    let map = map_where(100, 40, 1.0, [0.0, 0.0], |x, y| {
        ((40..60).contains(&x) && (18..28).contains(&y)) || ((30..70).contains(&x) && y < 14)
    });
    let problem = pillar_planner(&map).problem().unwrap();
    let route = |points: &[[f64; 2]]| {
        let points: Vec<Point> = points.iter().map(|q| Point::new(q[0], q[1])).collect();
        assert!(!map.polyline_collides(&points));
        let safety = problem.safety_of(&points);
        measure(&problem, points, safety).unwrap()
    };
    let grazing = route(&[[5.0, 20.0], [40.0, 17.8], [60.0, 17.8], [95.0, 20.0]]);
    let above = route(&[[5.0, 20.0], [30.0, 36.0], [70.0, 36.0], [95.0, 20.0]]);
    let (lo, hi) = (
        (grazing.length, grazing.safety),
        (above.length, above.safety),
    );
    let mut routes = vec![grazing, above];
    let tries = fill_front(&problem, &mut routes);
    assert_eq!(distinct_front(&routes).len(), FILL_ROUTES);
    let added = &routes[2..];
    let failed = replay_gap_choice(lo, hi, added);
    assert!(!failed.is_empty(), "no gap failed");
    assert!(tries >= added.len() + failed.len());
    assert!(tries > 2 + FILL_ROUTES, "{tries} tries");
    for m in added {
        assert!(!map.polyline_collides(&m.points));
        // String-pulled: a route round the pillar needs a handful of bends (inflation
        // alone gives 13 points from 4, and four times more per fill from a fill).
        assert!(m.points.len() <= 12, "{} points", m.points.len());
    }
}

#[test]
fn a_front_of_fill_routes_is_left_alone() {
    let map = pillar_map();
    let (problem, mut full) = pillar_routes(&map);
    fill_front(&problem, &mut full);
    let before: Vec<[f64; 2]> = full.iter().map(|m| [m.length, m.safety]).collect();
    fill_front(&problem, &mut full);
    let after: Vec<[f64; 2]> = full.iter().map(|m| [m.length, m.safety]).collect();
    assert_eq!(before, after);
}

/// With a minimum turn radius a tightened route may lose its fillets (tightening pulls it
/// into corners where every arc of the radius meets the pillar); the untightened route
/// is offered too and is what the plan reports.
#[test]
fn with_a_turn_radius_the_untightened_route_is_offered_too() {
    let map = pillar_map();
    let problem = pillar_planner(&map).min_turn_radius(8.0).problem().unwrap();
    let d = problem.decoder();
    let offsets = d.dimension() - 2 * d.waypoints()..d.dimension();
    // The first guide, moved by a part of its offset range, whose route stays in the map
    // and can be filleted only as it is.
    let x = (0..d.guides())
        .flat_map(|g| (-10..=10).map(move |f| (g, f as f64 / 20.0)))
        .map(|(g, f)| {
            let mut x = d.guide_vector(g).unwrap();
            for k in offsets.clone() {
                x[k] = f * d.bounds()[k].1;
            }
            x
        })
        .find(|x| {
            let raw = problem.route(x);
            let mut tight = polish::subdivide(&raw);
            polish::tighten(&map, &mut tight, problem.safety_of(&raw));
            !map.polyline_collides(&raw)
                && measure(&problem, raw.clone(), problem.safety_of(&raw))
                    .is_some_and(|m| m.fillet.is_some())
                && matches!(problem.fillet(&tight), Some(Err(_)))
        })
        .expect("a guide whose tightened route cannot be filleted");
    let raw: Vec<[f64; 2]> = problem.route(&x).iter().map(|p| [p.x, p.y]).collect();
    let solution = Solution {
        x,
        objectives: vec![0.0; 2],
        violation: 0.0,
    };
    let routes = routes_of(&problem, &[solution], true);
    assert_eq!(routes.len(), 1);
    assert_eq!(routes[0].waypoints, raw);
    assert!(routes[0].fillet.is_some());
}

/// A route along a staircase of obstacle corners on the line y = x + 54, with waypoints a
/// third of the way along its segment: they lie an ulp off the line, inside the obstacle,
/// so the route collides by rounding. `touching_free` drops them and keeps the exact
/// segment; a route that truly enters the obstacle stays refused.
#[test]
fn a_route_that_only_touches_by_rounding_is_cleaned_not_dropped() {
    let map = map_where(60, 120, 1.0, [0.0, 0.0], |x, y| y <= x + 53);
    let (a, b) = (Point::new(44.0, 98.0), Point::new(37.0, 91.0));
    assert!(
        !map.segment_collides(a, b),
        "the exact segment touches corners only"
    );
    let third = |t: f64| a + (b - a) * t;
    let route = vec![
        Point::new(50.0, 110.0),
        a,
        third(1.0 / 3.0),
        third(2.0 / 3.0),
        b,
    ];
    assert!(
        map.polyline_collides(&route),
        "rounding puts a waypoint inside"
    );
    let cleaned = super::finish::touching_free(&map, route).expect("cleaned");
    assert_eq!(cleaned, vec![Point::new(50.0, 110.0), a, b]);
    // Into the obstacle for real: refused.
    let deep = vec![a, Point::new(44.0, 90.0), b];
    assert!(super::finish::touching_free(&map, deep).is_none());
    // A free route is returned as it is.
    let free = vec![Point::new(10.0, 100.0), Point::new(20.0, 110.0)];
    assert_eq!(super::finish::touching_free(&map, free.clone()), Some(free));
}

/// The same on a staircase of slope −2 (steps one cell wide and two high), where the
/// segment between two waypoints a third of the way along grazes the corners too: the
/// waypoints cannot go one at a time, only the whole run at once, which gives back the
/// segment between the staircase's own corners.
#[test]
fn a_run_of_waypoints_that_grazes_corners_goes_at_once() {
    let map = map_where(400, 400, 1.0, [0.0, 0.0], |x, y| y + 2 * x <= 97);
    let (a, b) = (Point::new(20.0, 60.0), Point::new(6.0, 88.0));
    assert!(
        !map.segment_collides(a, b),
        "the segment touches corners only"
    );
    let third = |t: f64| a + (b - a) * t;
    let (p, q) = (third(1.0 / 3.0), third(2.0 / 3.0));
    let start = Point::new(30.0, 90.0);
    let route = vec![start, a, p, q, b];
    assert!(
        map.polyline_collides(&route),
        "rounding puts a piece inside"
    );
    assert!(
        map.segment_collides(a, q) && map.segment_collides(p, b),
        "dropping either waypoint alone leaves a grazing segment"
    );
    let cleaned = super::finish::touching_free(&map, route).expect("cleaned");
    assert_eq!(cleaned, vec![start, a, b]);
}

/// A route that touches an obstacle's corner keeps its points when the midpoints that
/// would give it the encoding's waypoints cut into the obstacle (a rounding off the
/// segment), and gets them otherwise.
#[test]
fn midpoints_are_added_only_where_they_stay_collision_free() {
    let mut mask = vec![false; 16];
    mask[2 * 4 + 1] = true; // the cell [1, 2] x [1, 2]
    let map = ObstacleMap::from_mask(4, 4, &mask, 1.0, [0.0, 0.0]).unwrap();
    // Through the corner (1, 1), up to rounding: found by a search over such segments.
    let a = Point::new(1.4877196137987199, 0.905528895065606);
    let b = Point::new(0.2684724785796688, 1.1416966045310983);
    assert!(!map.segment_collides(a, b));
    assert!(map.polyline_collides(&super::polish::subdivide(&[a, b])));
    assert_eq!(
        super::finish::with_least_points(&map, vec![a, b], 5),
        vec![a, b]
    );
    let (c, d) = (Point::new(0.5, 0.5), Point::new(3.5, 0.5));
    let more = super::finish::with_least_points(&map, vec![c, d], 5);
    assert_eq!(more.len(), 5);
    assert_eq!((more[0], more[2], more[4]), (c, Point::new(2.0, 0.5), d));
}

/// The shortest route below the pillar of [`pillar_map`] from (5, 20) to (95, 20) at
/// clearance `s`: tangent to the circle of radius `s` round the corner (40, 15), its arc
/// to (40, 15 − s), along to (60, 15 − s), and the mirror image.
fn below_the_pillar(s: f64) -> f64 {
    let (dx, dy) = (-35.0f64, 5.0f64);
    let d = dx.hypot(dy);
    // The tangent point's angle at the corner (the route turns left round it) and the
    // arc from there to the corner's lowest point.
    let at = dy.atan2(dx) - 2.0 * std::f64::consts::PI + (s / d).acos();
    let arc = -std::f64::consts::FRAC_PI_2 - at;
    2.0 * ((d * d - s * s).sqrt() + s * arc) + 20.0
}

#[test]
fn the_front_is_tightened_in_rounds_to_within_a_hair_of_the_shortest_at_each_safety() {
    let map = pillar_map();
    let (problem, mut routes) = pillar_routes(&map);
    fill_front(&problem, &mut routes);
    let excess = |m: &Measured| m.length / below_the_pillar(m.safety) - 1.0;
    let before: Vec<(f64, f64, f64)> = routes
        .iter()
        .map(|m| (m.length, m.safety, excess(m)))
        .collect();
    tighten_front(&problem, &mut routes);
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    for (m, &(length, safety, _)) in routes.iter().zip(&before) {
        assert!(!map.polyline_collides(&m.points));
        assert!((problem.safety_of(&m.points) - m.safety).abs() < 1e-12);
        assert!(m.length <= length && m.safety >= safety * (1.0 - 1e-12));
        // Never shorter than the shortest route at its clearance.
        assert!(excess(m) > -1e-9, "{} at safety {}", m.length, m.safety);
    }
    // The routes, tightened once: a median of 0.13 % above the shortest at
    // their safety; after the rounds, 0.02 %.
    let (was, now) = (
        median(before.iter().map(|b| b.2).collect()),
        median(routes.iter().map(excess).collect()),
    );
    assert!(was > 1e-3 && now < 3e-4, "{was} -> {now}");
}
