//! Tests of [`find_guides`](super::find_guides) as a whole, and the helpers the guides'
//! tests share.

use super::lattice::ClearanceLattice;
use super::*;
use crate::planner::test_maps::{map_where, perfect_maze, random_map, s_bend_ends, s_bend_map};

#[test]
fn guides_start_with_the_shortest_route_and_keep_their_clearances() {
    let s_bend = s_bend_map();
    let (start, goal) = s_bend_ends();
    let random = random_map();
    // On the random map: the free cell centres nearest two opposite corners, and two
    // in the middle rows, each pair joined through the free cells.
    let free = free_centres(&random);
    let (first, last) = (free[0], free[free.len() - 1]);
    let (low, high) = (free[free.len() / 3], free[2 * free.len() / 3]);
    let cases = [
        (&s_bend, start, goal),
        (&random, first, last),
        (&random, high, low),
    ];
    for (map, start, goal) in cases {
        assert!(!map.point_in_obstacle(start) && !map.point_in_obstacle(goal));
        let graph = VisibilityGraph::new(map);
        let guides = find_guides(&graph, start, goal, 8);
        let shortest = graph.shortest_path(start, goal).unwrap();
        assert_eq!(guides.guides[0].points, shortest);
        assert_eq!(guides.guides[0].clearance, 0.0);
        assert!(guides.guides.len() > 3, "{} guides", guides.guides.len());
        let lattices = [
            ClearanceLattice::new(map),
            ClearanceLattice::corners(map).unwrap(),
        ];
        let bottleneck = lattices
            .iter()
            .map(|l| l.bottleneck_between(start, goal))
            .fold(0.0, f64::max);
        assert_eq!(guides.bottleneck, bottleneck);
        // No guide twice (a copy only adds a dimension to the encoding).
        for (i, g) in guides.guides.iter().enumerate() {
            assert!(!guides.guides[..i].contains(g), "{g:?} twice");
        }
        let mut previous = 0.0;
        for g in &guides.guides {
            assert!(g.clearance >= previous, "not sorted by clearance");
            previous = g.clearance;
            assert_eq!((g.points[0], g.points[g.points.len() - 1]), (start, goal));
            assert!(g.points.len() <= MAX_GUIDE_POINTS);
            assert!(map.polyline_clearance(&g.points).distance >= g.clearance);
        }
    }
    // The S-bend's guides reach its half-width, 2, the most any route has (the corner
    // lattice's bottleneck, exact there: its middle line).
    let graph = VisibilityGraph::new(&s_bend);
    let guides = find_guides(&graph, start, goal, 8);
    assert_eq!(guides.bottleneck, 2.0);
    let top = guides.guides.last().unwrap().clearance;
    assert_eq!(top, 2.0);
}

/// A perfect maze of 1-wide corridors, 60 × 30 cells (121 × 61): the shortest route
/// turns at hundreds of corners, and the safe guide through the corridors' middles
/// (clearance 0.5, the largest any route has) has more than `MAX_GUIDE_POINTS`
/// points. It is kept (the limit is twice the shortest guide's points); with the fixed
/// limit no guide above clearance 0 was left, and the front stopped at safety 0.
#[test]
fn a_mazes_safe_guide_is_kept_however_many_turns_it_has() {
    let map = perfect_maze(60, 30, 14);
    let (start, goal) = (Point::new(1.5, 1.5), Point::new(119.5, 59.5));
    let graph = VisibilityGraph::new(&map);
    let guides = find_guides(&graph, start, goal, 8).guides;
    let (shortest, safest) = (&guides[0], &guides[guides.len() - 1]);
    assert!(
        shortest.points.len() > MAX_GUIDE_POINTS / 2,
        "{}",
        shortest.points.len()
    );
    assert_eq!(safest.clearance, 0.5);
    assert!(
        safest.points.len() > MAX_GUIDE_POINTS,
        "{}",
        safest.points.len()
    );
    assert!(guides
        .iter()
        .all(|g| g.points.len() <= 2 * shortest.points.len()));
    assert_keep_their_clearances(&map, &guides);
}

/// A 60 × 60 map whose free cells are a diagonal band (|x − y| ≤ 5 cells): its middle
/// line keeps clearance 5/√2 from the staircase walls, more than the lattice resolves.
fn diagonal_band_map() -> ObstacleMap {
    map_where(60, 60, 1.0, [0.0, 0.0], |x, y| x.abs_diff(y) > 5)
}

#[test]
fn the_widest_guide_is_inflated_to_its_corridors_top_in_even_steps() {
    let map = diagonal_band_map();
    let (start, goal) = (Point::new(3.0, 3.0), Point::new(57.0, 57.0));
    let graph = VisibilityGraph::new(&map);
    let guides = find_guides(&graph, start, goal, 8).guides;
    let c: Vec<f64> = guides.iter().map(|g| g.clearance).collect();
    let top = 2.5 * std::f64::consts::SQRT_2;
    // Measured: 3.5350 of 3.5355; without the top's inflation the widest is 3.512.
    assert!(
        c[c.len() - 1] > 0.9995 * top && c[c.len() - 1] <= top,
        "{c:?}"
    );
    // The last INFLATE_LEVELS / 2 are evenly spaced up to the top; the guide before
    // them is the widest one they started from (one step below the first of them).
    let n = INFLATE_LEVELS / 2;
    let tail = &c[c.len() - n - 1..];
    let step = tail[1] - tail[0];
    assert!(step > 0.0);
    for w in tail.windows(2) {
        assert!(((w[1] - w[0]) - step).abs() < 1e-9, "{tail:?}");
    }
    let before = c[c.len() - n - 2];
    assert!(
        ((tail[0] - before) - step).abs() > 1e-6,
        "more than {n} even steps: {c:?}"
    );
    assert_keep_their_clearances(&map, &guides);
}

/// The centres of the lattice cells of `map` (30 × 20) that are free.
pub(super) fn free_centres(map: &ObstacleMap) -> Vec<Point> {
    let lattice = ClearanceLattice::new(map);
    (0..600)
        .filter(|&k| lattice.clear[k] > 0.0)
        .map(|k| lattice.centre(k))
        .collect()
}

/// Every guide keeps the clearance it claims (the exact polyline clearance).
pub(super) fn assert_keep_their_clearances(map: &ObstacleMap, guides: &[Guide]) {
    for g in guides {
        assert!(map.polyline_clearance(&g.points).distance >= g.clearance);
    }
}
