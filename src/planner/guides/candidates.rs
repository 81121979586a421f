//! Clearance guides from a lattice: one candidate per clearance threshold, and the
//! dropping of candidates that run close to an earlier guide.

use std::rc::Rc;

use imoabc_geometry::{ObstacleMap, Point};

use super::guide::Guide;
use super::lattice::ClearanceLattice;
use super::pull::pull;
use super::search::RouteBound;
use crate::planner::polish::{inflate, keeps};
use crate::roadmap::inflate::point_segment_dist2;

/// The fewest cells of a lattice whose threshold routes [`lattice_candidates`] bounds with
/// a `RouteBound`. Its Dijkstra costs about one search; on the bundled 100 × 100 maps the
/// octile distance already keeps the searches small (the plans took 4–6 % more
/// instructions with the bound), on a 1200 × 1000 office map it does not.
const BOUNDED_CELLS: usize = 1 << 16;

/// One lattice's candidate guides, from its highest threshold down (before near-duplicates
/// of other guides are dropped): the lattice route of each threshold `c_k = B·k/K`,
/// string-pulled at its threshold (or a little less, see below).
pub(super) fn lattice_candidates(
    map: &ObstacleMap,
    lattice: &ClearanceLattice,
    bottleneck: f64,
    start: Point,
    goal: Point,
    levels: usize,
) -> Vec<Guide> {
    let mut out = Vec::new();
    if bottleneck <= 0.0 {
        return out;
    }
    let (s, g) = (lattice.cell_of(start), lattice.cell_of(goal));
    let bounded = lattice.clear.len() >= BOUNDED_CELLS;
    let routes = threshold_routes(lattice, s, g, bottleneck, levels, bounded);
    // The guides from the highest threshold down (each is string-pulled at its own
    // clearance, so levels that share a lattice route still give distinct guides).
    for k in (1..=levels).rev() {
        let c = bottleneck * k as f64 / levels as f64;
        let Some(cells) = routes[k - 1].as_deref() else {
            continue;
        };
        let mut pts: Vec<Point> = Vec::with_capacity(cells.len() + 2);
        pts.push(start);
        pts.extend(
            cells
                .iter()
                .skip(1)
                .take(cells.len().saturating_sub(2))
                .map(|&k| lattice.centre(k)),
        );
        pts.push(goal);
        // The lattice's cell clearances are lower bounds; ask a little less of the
        // exact segments, and fall back to plain collision-freedom near start and goal.
        let keep = [c, 0.9 * c, 0.5 * c, 0.0]
            .into_iter()
            .map(|cc| (cc, pull(map, &pts, cc)))
            .find(|(cc, p)| p.windows(2).all(|w| keeps(map, w[0], w[1], *cc)));
        let Some((mut cc, mut points)) = keep else {
            continue;
        };
        // A lattice route that only holds a lower clearance exactly is pushed back up
        // to its threshold where its corridor allows.
        if cc < c {
            if let Some(p) = inflate(map, &points, c) {
                points = pull(map, &p, c);
                cc = c;
            }
        }
        out.push(Guide {
            points,
            clearance: cc,
        });
    }
    out
}

/// The lattice route from cell `s` to cell `g` of each threshold `c_k = B·k/K`, `k = 1..=K`
/// (`None` where there is none), searched from the lowest up: the shortest route at
/// threshold `c` is also the shortest at every threshold up to its own lattice clearance
/// (the feasible sets only shrink, and it stays feasible), so those levels share it without
/// a search of their own. With `bounded`, the top threshold's route is searched first and,
/// with the distances to `g` at the lowest, bounds the other searches (`RouteBound`): the
/// same routes, fewer cells searched.
fn threshold_routes(
    lattice: &ClearanceLattice,
    s: usize,
    g: usize,
    bottleneck: f64,
    levels: usize,
    bounded: bool,
) -> Vec<Option<Rc<Vec<usize>>>> {
    let level = |k: usize| bottleneck * k as f64 / levels as f64;
    let top = (bounded && levels > 1)
        .then(|| lattice.route(s, g, level(levels)).map(Rc::new))
        .flatten();
    let bound = top
        .as_deref()
        .map(|cells| RouteBound::new(lattice, s, g, level(1), cells));
    let mut routes: Vec<Option<Rc<Vec<usize>>>> = Vec::with_capacity(levels);
    let mut covered = f64::NEG_INFINITY;
    for k in 1..=levels {
        let c = level(k);
        let shared = routes.last().cloned().flatten().filter(|_| c <= covered);
        let route = shared.or_else(|| {
            let cells = match (&top, &bound) {
                (Some(top), _) if k == levels => top.clone(),
                (_, Some(bound)) => Rc::new(lattice.route_within(s, g, c, bound)?),
                _ => Rc::new(lattice.route(s, g, c)?),
            };
            covered = lattice.route_clearance(&cells);
            Some(cells)
        });
        routes.push(route);
    }
    routes
}

/// Appends the `candidates` (one lattice's, in order) that do not run within `tol`
/// (vertex distance, both ways) of an earlier guide: such a candidate adds little, unless
/// it is safer than every guide so far (in 1-wide corridors the inflated guides stop short
/// of the middle, 0.5, which only the lattice route reaches).
pub(super) fn add_distinct(guides: &mut Vec<Guide>, candidates: Vec<Guide>, tol: f64) {
    let mut safest = guides.iter().map(|g| g.clearance).fold(0.0, f64::max);
    for candidate in candidates {
        if candidate.clearance <= safest
            && guides.iter().any(|o| {
                vertices_within(&candidate.points, &o.points, tol)
                    && vertices_within(&o.points, &candidate.points, tol)
            })
        {
            continue;
        }
        safest = safest.max(candidate.clearance);
        guides.push(candidate);
    }
}

/// Whether every vertex of `a` is closer than `tol` to the polyline `b` (one side of the
/// Hausdorff distance, on vertices, below `tol`).
///
/// Linear in practice: a vertex's search for a near segment starts at the segment the
/// vertex before found and widens both ways from there, stops at the first segment within
/// `tol`, and the first vertex that has none ends the whole test.
fn vertices_within(a: &[Point], b: &[Point], tol: f64) -> bool {
    let segments = b.len().saturating_sub(1);
    let near = |p: Point, i: usize| point_segment_distance(p, b[i], b[i + 1]) < tol;
    let mut hint = 0;
    for &p in a {
        // Segments hint, hint + 1, hint − 1, hint + 2, hint − 2, …: each index once.
        let found = (0..segments).find_map(|r| {
            let up = Some(hint + r).filter(|&i| i < segments && near(p, i));
            let down = || {
                (r > 0 && r <= hint)
                    .then(|| hint - r)
                    .filter(|&i| near(p, i))
            };
            up.or_else(down)
        });
        match found {
            Some(i) => hint = i,
            None => return false,
        }
    }
    true
}

/// The distance from `p` to the segment `ab` (to `a` when the segment is a point).
fn point_segment_distance(p: Point, a: Point, b: Point) -> f64 {
    point_segment_dist2(p, a, b).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::guides::corridor::shortest_corridor;
    use crate::planner::guides::tests::free_centres;
    use crate::planner::guides::{end_clearance, find_guides};
    use crate::planner::test_maps::{door_map, map_where, random_map, s_bend_ends, s_bend_map};
    use crate::roadmap::VisibilityGraph;

    /// With and without the bound, the same route at every threshold: on random maps, the
    /// S-bend and a wall with a narrow and a wide door (whose low thresholds take the narrow
    /// door, the high ones the wide), between opposite corners and cells inside, at 1, 2, 8
    /// and 40 levels.
    #[test]
    fn bounded_threshold_routes_are_the_plain_ones() {
        use crate::planner::test_maps::random_map_of;
        let two_doors = map_where(40, 30, 1.0, [0.0, 0.0], |x, y| {
            (14..16).contains(&y) && x != 18 && !(32..38).contains(&x)
        });
        let mut maps = vec![two_doors, s_bend_map(), random_map()];
        for seed in [5u64, 11, 12] {
            maps.push(random_map_of(
                seed.wrapping_mul(0x9e37_79b9_7f4a_7c15),
                5,
                1,
            ));
        }
        let (mut routes, mut changes) = (0, 0);
        for map in &maps {
            let lattice = ClearanceLattice::new(map);
            let n = lattice.clear.len();
            for (s, g) in [(0, n - 1), (n - 1, 0), (lattice.w + 3, n / 2 + 7)] {
                let Some(b) = lattice.bottleneck(s, g).filter(|&b| b > 0.0) else {
                    continue;
                };
                for levels in [1, 2, 8, 40] {
                    let plain = threshold_routes(&lattice, s, g, b, levels, false);
                    let bounded = threshold_routes(&lattice, s, g, b, levels, true);
                    assert_eq!(plain, bounded, "{s} -> {g}, {levels} levels");
                    assert_eq!(plain.len(), levels);
                    routes += plain.iter().flatten().count();
                    changes += plain.windows(2).filter(|w| w[0] != w[1]).count();
                }
            }
        }
        assert!(
            routes > 200 && changes > 20,
            "{routes} routes, {changes} changes"
        );
    }

    /// The largest distance from any vertex of `a` to the polyline `b`, over every
    /// vertex and segment (the oracle of [`vertices_within`]).
    fn vertex_distance(a: &[Point], b: &[Point]) -> f64 {
        a.iter()
            .map(|&p| {
                b.windows(2)
                    .map(|w| point_segment_distance(p, w[0], w[1]))
                    .fold(f64::INFINITY, f64::min)
            })
            .fold(0.0, f64::max)
    }

    proptest::proptest! {
        /// The widening search answers as the exhaustive one does, on polylines that
        /// wander, double back and repeat points (on a coarse grid, so that distances
        /// equal to the tolerance occur).
        #[test]
        fn vertices_within_agrees_with_the_farthest_vertex_distance(
            a in proptest::collection::vec((0i32..12, 0i32..12), 0..14),
            b in proptest::collection::vec((0i32..12, 0i32..12), 0..14),
            tol in 1u32..8,
        ) {
            let pts = |v: &[(i32, i32)]| -> Vec<Point> {
                v.iter().map(|&(x, y)| Point::new(0.5 * x as f64, 0.5 * y as f64)).collect()
            };
            let (a, b, tol) = (pts(&a), pts(&b), 0.5 * tol as f64);
            proptest::prop_assert_eq!(
                vertices_within(&a, &b, tol),
                vertex_distance(&a, &b) < tol
            );
        }
    }

    #[test]
    fn vertex_distance_is_the_farthest_vertex_from_the_polyline() {
        let p = Point::new;
        let b = [p(-1.0, 1.0), p(1.0, 1.0), p(1.0, 6.0)];
        let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
        // (2, 3): 1 from the second segment (foot (1, 3), 2/5 along it), √5 from the
        // first one's end (1, 1).
        assert!(close(vertex_distance(&[p(2.0, 3.0)], &b), 1.0));
        // (0, 1.5): 0.5 from the first segment (foot (0, 1)), 1 from the second.
        assert!(close(vertex_distance(&[p(0.0, 1.5)], &b), 0.5));
        // (0, −2): 3 from the first segment (foot (0, 1)), √10 from the second's start.
        let a = [p(2.0, 3.0), p(0.0, 1.5), p(0.0, -2.0)];
        assert!(close(vertex_distance(&a, &b), 3.0));
        // A segment of length 0 is its point; no vertices are at distance 0.
        assert!(close(
            vertex_distance(&[p(8.0, 9.0)], &[p(5.0, 5.0), p(5.0, 5.0)]),
            5.0
        ));
        assert_eq!(vertex_distance(&[], &b), 0.0);
    }

    #[test]
    fn lattice_candidates_are_one_per_threshold_from_the_highest_down() {
        let map = s_bend_map();
        let (start, goal) = s_bend_ends();
        let lattice = ClearanceLattice::new(&map);
        // Cell centres in the 4-wide bands are at best 1.5 cells from a wall cell's centre
        // less half a cell: the lattice's bottleneck is 1.5.
        let b = lattice
            .bottleneck(lattice.cell_of(start), lattice.cell_of(goal))
            .unwrap();
        assert_eq!(b, 1.5);
        assert!(lattice_candidates(&map, &lattice, 0.0, start, goal, 3).is_empty());
        let candidates = lattice_candidates(&map, &lattice, b, start, goal, 3);
        let clearances: Vec<f64> = candidates.iter().map(|g| g.clearance).collect();
        assert_eq!(clearances, [1.5, 1.0, 0.5]);
        for g in &candidates {
            assert_eq!((g.points[0], g.points[g.points.len() - 1]), (start, goal));
            assert!(map.polyline_clearance(&g.points).distance >= g.clearance);
            // String-pulled: a handful of bends, not the lattice's staircase.
            assert!(g.points.len() <= 8, "{} points", g.points.len());
        }
    }

    /// An open 30 × 12 map at resolution 1 with one obstacle cell, `[x, x + 1] × [y, y + 1]`.
    fn pillar_map(x: usize, y: usize) -> ObstacleMap {
        map_where(30, 12, 1.0, [0.0, 0.0], |cx, cy| (cx, cy) == (x, y))
    }

    /// A lattice over the pillar map whose every cell claims a clearance of 100: it
    /// overstates what the map holds, the way pooled or sampled lattices may, so that
    /// only the exact segment test decides a candidate's clearance. Its cell centres lie
    /// on y = 5.5, the row the tests' starts and goals share.
    fn overstating_lattice() -> ClearanceLattice {
        let (w, h) = (30, 7);
        ClearanceLattice {
            w,
            h,
            cell: 1.0,
            origin: Point::new(0.0, 2.0),
            clear: vec![100.0; w * h],
        }
    }

    /// The fallbacks of a lattice candidate: when the exact segments do not keep the
    /// threshold `c`, the candidate keeps 0.9 c, else 0.5 c, and is pushed back up to `c`
    /// where its corridor allows. One level (`c` = the bottleneck = 2, or 1.6), by hand.
    #[test]
    fn lattice_candidates_fall_back_to_the_clearance_their_segments_keep() {
        let lattice = overstating_lattice();
        let only = |map: &ObstacleMap, start: Point, goal: Point, c: f64| {
            let mut candidates = lattice_candidates(map, &lattice, c, start, goal, 1);
            assert_eq!(candidates.len(), 1);
            let g = candidates.pop().unwrap();
            assert_eq!((g.points[0], g.points[g.points.len() - 1]), (start, goal));
            assert!(map.polyline_clearance(&g.points).distance >= g.clearance);
            g
        };
        // The pillar [2, 3] × [5, 6] is 1.9 from a start at (4.9, 5.5): no route from
        // there keeps 2, so there is nothing to push back up; 0.9 · 2 = 1.8 holds.
        let near_start = pillar_map(2, 5);
        let goal = Point::new(28.0, 5.5);
        let g = only(&near_start, Point::new(4.9, 5.5), goal, 2.0);
        assert_eq!(g.clearance, 0.9 * 2.0);
        // At 1.5 from the pillar, 1.8 fails too and 0.5 · 2 = 1 holds.
        let g = only(&near_start, Point::new(4.5, 5.5), goal, 2.0);
        assert_eq!(g.clearance, 0.5 * 2.0);
        // At 0.5, nothing but plain collision-freedom holds.
        let g = only(&near_start, Point::new(3.5, 5.5), goal, 2.0);
        assert_eq!(g.clearance, 0.0);
        // The pillar [14, 15] × [7, 8] is 1.5 from the straight route along y = 5.5 and the
        // ends are far from it: the route keeps 0.9 · 1.6 = 1.44, not 1.6, and open space
        // lets it be pushed round the pillar to 1.6.
        let mid_route = pillar_map(14, 7);
        let (start, goal) = (Point::new(2.0, 5.5), Point::new(28.0, 5.5));
        assert_eq!(mid_route.polyline_clearance(&[start, goal]).distance, 1.5);
        let g = only(&mid_route, start, goal, 1.6);
        assert_eq!(g.clearance, 1.6);
        assert!(g.points.len() > 2, "{:?}", g.points);
    }

    /// Replays the dropping of near-duplicates: a lattice candidate within half a lattice
    /// cell (vertex distance, both ways) of an earlier guide (the shortest guide, its
    /// corridor's guides or an earlier kept candidate) is not among the guides unless it
    /// is safer than all of them; every other one is.
    #[test]
    fn lattice_candidates_near_an_earlier_guide_are_dropped() {
        let random = random_map();
        let free = free_centres(&random);
        let door = door_map(true);
        let (s_bend, (s0, g0)) = (s_bend_map(), s_bend_ends());
        let cases = [
            (&random, free[0], free[free.len() - 1]),
            (&door, Point::new(2.0, 3.0), Point::new(15.0, 0.5)),
            (&s_bend, s0, g0),
        ];
        let (mut kept, mut dropped, mut safer) = (0, 0, 0);
        for (map, start, goal) in cases {
            let graph = VisibilityGraph::new(map);
            let guides = find_guides(&graph, start, goal, 8);
            let shortest = graph.shortest_path(start, goal).unwrap();
            let lattices = [
                ClearanceLattice::new(map),
                ClearanceLattice::corners(map).unwrap(),
            ];
            let b: Vec<f64> = lattices
                .iter()
                .map(|l| l.bottleneck_between(start, goal))
                .collect();
            let end = end_clearance(map, start, goal);
            let mut earlier = shortest_corridor(map, &shortest, end.min(b[0].max(b[1])), end);
            earlier.push(Guide {
                points: shortest,
                clearance: 0.0,
            });
            for (l, &bl) in lattices.iter().zip(&b) {
                for candidate in lattice_candidates(map, l, bl, start, goal, 8) {
                    let close = |o: &Guide| {
                        vertex_distance(&candidate.points, &o.points)
                            .max(vertex_distance(&o.points, &candidate.points))
                            < 0.5 * l.cell
                    };
                    let safest = earlier.iter().map(|g| g.clearance).fold(0.0, f64::max);
                    let near = candidate.clearance <= safest && earlier.iter().any(close);
                    safer += usize::from(!near && earlier.iter().any(close));
                    let listed = guides.guides.iter().any(|g| g.points == candidate.points);
                    // (A dropped candidate may have the very points of an earlier guide.)
                    let copy = earlier.iter().any(|o| o.points == candidate.points);
                    assert_eq!(listed, !near || copy, "{:?}", candidate.points);
                    if near {
                        dropped += 1;
                    } else {
                        kept += 1;
                        earlier.push(candidate);
                    }
                }
            }
        }
        assert!(
            kept >= 3 && dropped >= 3 && safer >= 1,
            "{kept} kept ({safer} near an earlier guide but the safest), {dropped} dropped"
        );
    }
}
