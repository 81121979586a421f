//! Guides in a corridor above a guide's clearance: the guide pushed away from the
//! obstacles (`polish::inflate`) and string-pulled, at rising clearances up to the
//! corridor's top.

use imoabc_geometry::{ObstacleMap, Point};

use super::guide::Guide;
use super::pull::pull;
use crate::planner::polish::inflate;

/// Clearance levels at which the shortest guide's corridor is inflated.
pub(super) const INFLATE_LEVELS: usize = 12;

/// Bisection steps for the largest inflation of the widest guide.
const INFLATE_BISECTIONS: usize = 6;

/// The shortest guide's own corridor at rising clearances (see `polish::inflate`), spaced
/// quadratically up to `top` (dense near 0, where corridors are narrow): the shortest routes
/// at small clearances, which the lattice's coarse thresholds miss. A level the shortest
/// route cannot be pushed to starts from the level below instead; the first level neither
/// reaches ends the list. When the corridor holds
/// at `top` (the lattice's bottleneck, a lower bound: pooled blocks lose up to a block's
/// half-diagonal), its own top may lie above, up to `end_clearance`, the endpoints'.
pub(super) fn shortest_corridor(
    map: &ObstacleMap,
    shortest: &[Point],
    top: f64,
    end_clearance: f64,
) -> Vec<Guide> {
    let mut out: Vec<Guide> = Vec::new();
    for k in 1..=INFLATE_LEVELS {
        let c = top * (k as f64 / INFLATE_LEVELS as f64).powi(2);
        // From the shortest route, else (a long winding route the pushes do not settle)
        // from the level below, which is already most of the way there.
        let raise = |route: &[Point]| inflate(map, route, c).map(|p| pull(map, &p, c));
        let Some(points) = raise(shortest).or_else(|| out.last().and_then(|g| raise(&g.points)))
        else {
            return out;
        };
        out.push(Guide {
            points,
            clearance: c,
        });
    }
    if top < end_clearance {
        if let Some(last) = out.last().filter(|g| g.clearance > 0.0).cloned() {
            out.extend(inflate_to_top(map, &last, end_clearance, 4));
        }
    }
    out
}

/// Guides in `guide`'s corridor above its clearance: the largest clearance (at most `hi`)
/// to which [`polish::inflate`](crate::planner::polish::inflate) can push it, found by bisection,
/// and `levels − 1` more evenly between; empty when it cannot be raised at all.
pub(super) fn inflate_to_top(
    map: &ObstacleMap,
    guide: &Guide,
    hi: f64,
    levels: usize,
) -> Vec<Guide> {
    let (mut lo, mut hi) = (guide.clearance, hi);
    let mut best: Option<(f64, Vec<Point>)> = None;
    for _ in 0..INFLATE_BISECTIONS {
        if hi <= lo * 1.01 {
            break;
        }
        let mid = 0.5 * (lo + hi);
        match inflate(map, &guide.points, mid).map(|p| pull(map, &p, mid)) {
            Some(points) => {
                lo = mid;
                best = Some((mid, points));
            }
            None => hi = mid,
        }
    }
    let Some((cmax, points)) = best else {
        return Vec::new();
    };
    let mut out: Vec<Guide> = (1..levels)
        .filter_map(|j| {
            let c = guide.clearance + (cmax - guide.clearance) * j as f64 / levels as f64;
            let points = inflate(map, &guide.points, c).map(|p| pull(map, &p, c))?;
            Some(Guide {
                points,
                clearance: c,
            })
        })
        .collect();
    out.push(Guide {
        points,
        clearance: cmax,
    });
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::guides::tests::assert_keep_their_clearances;
    use crate::planner::test_maps::{s_bend_ends, s_bend_map, s_bend_touching};
    use crate::roadmap::VisibilityGraph;

    #[test]
    fn inflating_to_the_top_bisects_the_corridor_width() {
        // The S-bend is 4 wide: every clearance below 2 fits, none above (start and goal
        // are 2 from the walls). From clearance 0 and a ceiling of 10 the bisection tries
        // 5, 2.5 (too wide), 1.25, 1.875 (fit), 2.1875, 2.03125 (too wide): top 1.875, and
        // the levels below it at 1.875·j/3.
        let map = s_bend_map();
        let (start, goal) = s_bend_ends();
        let touching = Guide {
            points: s_bend_touching().to_vec(),
            clearance: 0.0,
        };
        let clearances = |guides: &[Guide]| guides.iter().map(|g| g.clearance).collect::<Vec<_>>();
        let tops = inflate_to_top(&map, &touching, 10.0, 3);
        assert_eq!(clearances(&tops), [0.625, 1.25, 1.875]);
        for g in &tops {
            assert_eq!((g.points[0], g.points[g.points.len() - 1]), (start, goal));
            assert!(map.polyline_clearance(&g.points).distance >= g.clearance);
        }
        // Below a ceiling of 1.5 everything fits: six halvings from (0, 1.5).
        let tops = inflate_to_top(&map, &touching, 1.5, 1);
        assert_eq!(clearances(&tops), [1.5 * (1.0 - 1.0 / 64.0)]);
        // From 1: 5.5, 3.25, 2.125 (too wide), 1.5625, 1.84375, 1.984375 (fit).
        let from_one = Guide {
            points: tops[0].points.clone(),
            clearance: 1.0,
        };
        let tops = inflate_to_top(&map, &from_one, 10.0, 4);
        let top = 1.984375;
        let expected: Vec<f64> = (1..=4)
            .map(|j| 1.0 + (top - 1.0) * j as f64 / 4.0)
            .collect();
        assert_eq!(clearances(&tops), expected);
        // Nothing above a guide already within 1 % of the ceiling, or at the top.
        let at_top = Guide {
            points: tops[3].points.clone(),
            clearance: top,
        };
        assert!(inflate_to_top(&map, &at_top, 1.99, 3).is_empty());
        let too_wide = Guide {
            clearance: 2.5,
            ..at_top
        };
        assert!(inflate_to_top(&map, &too_wide, 10.0, 3).is_empty());
    }

    /// On Moving AI's random-32-32-20 map, corner to corner, the shortest route cannot be
    /// pushed to the corridor's fifth level (0.087; its winding, cornered route makes the
    /// pushes stall), but each level's guide can be pushed to the next: the corridor goes
    /// on from the level below, up to the tenth (0.347), where the old rule stopped at the
    /// fourth (measured).
    #[test]
    fn the_shortest_corridor_goes_on_from_the_level_below() {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/maps/movingai/random-32-32-20.map"
        );
        let map = ObstacleMap::load(path).unwrap();
        let (start, goal) = (Point::new(2.5, 1.5), Point::new(31.5, 31.5));
        let graph = VisibilityGraph::new(&map);
        let shortest = graph.shortest_path(start, goal).unwrap();
        let top = 0.5;
        let level = |k: usize| top * (k as f64 / INFLATE_LEVELS as f64).powi(2);
        let direct = (1..=INFLATE_LEVELS)
            .take_while(|&k| inflate(&map, &shortest, level(k)).is_some())
            .count();
        assert_eq!(direct, 4);
        let corridor = shortest_corridor(&map, &shortest, top, top);
        let c: Vec<f64> = corridor.iter().map(|g| g.clearance).collect();
        assert_eq!(c, (1..=10).map(level).collect::<Vec<_>>());
        assert_keep_their_clearances(&map, &corridor);
        // Each level from the shortest route where it can, else from the level below.
        for (k, g) in corridor.iter().enumerate() {
            let from =
                |r: &[Point]| inflate(&map, r, g.clearance).map(|p| pull(&map, &p, g.clearance));
            let expected = from(&shortest).or_else(|| from(&corridor[k - 1].points));
            assert_eq!(expected.as_ref(), Some(&g.points), "level {}", k + 1);
        }
    }

    #[test]
    fn the_shortest_corridor_is_inflated_at_quadratically_spaced_clearances() {
        let map = s_bend_map();
        let (start, goal) = s_bend_ends();
        let shortest = s_bend_touching();
        let clearances = |top: f64, end: f64| -> Vec<f64> {
            shortest_corridor(&map, &shortest, top, end)
                .iter()
                .map(|g| g.clearance)
                .collect()
        };
        let levels = |top: f64, n: usize| -> Vec<f64> {
            (1..=n)
                .map(|k| top * (k as f64 / INFLATE_LEVELS as f64).powi(2))
                .collect()
        };
        // Up to the lattice's 1.5, then up from there to the endpoints' 2: from (1.5, 2)
        // the bisection fits 1.75, 1.875, 1.9375, 1.96875, 1.984375 and stops within 1 %.
        let mut expected = levels(1.5, INFLATE_LEVELS);
        expected.extend((1..=4).map(|j| 1.5 + (1.984375 - 1.5) * j as f64 / 4.0));
        assert_eq!(clearances(1.5, 2.0), expected);
        // Without room above the top, the levels alone.
        assert_eq!(clearances(1.5, 1.5), levels(1.5, INFLATE_LEVELS));
        // A top above the corridor's width: the levels stop at the first that does not
        // fit (3·(10/12)² > 2), and there is nothing to go up to.
        assert_eq!(clearances(3.0, 2.0), levels(3.0, 9));
        for g in shortest_corridor(&map, &shortest, 1.5, 2.0) {
            assert_eq!((g.points[0], g.points[g.points.len() - 1]), (start, goal));
            assert!(map.polyline_clearance(&g.points).distance >= g.clearance);
        }
    }
}
