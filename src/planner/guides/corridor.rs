//! Guides in a corridor above a guide's clearance: the guide pushed away from the
//! obstacles (`polish::inflate`) and string-pulled, at rising clearances up to the
//! corridor's top.

use imoabc_geometry::{ObstacleMap, Point};

use super::guide::Guide;
use super::pull::pull;
use crate::planner::polish::{inflate, inflates};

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
///
/// The bisection only asks whether the guide inflates
/// ([`polish::inflates`](crate::planner::polish::inflates)); the route is made (inflated,
/// tightened and string-pulled) for the top it ends at and for the levels.
pub(super) fn inflate_to_top(
    map: &ObstacleMap,
    guide: &Guide,
    hi: f64,
    levels: usize,
) -> Vec<Guide> {
    let (mut lo, mut hi) = (guide.clearance, hi);
    let mut top: Option<f64> = None;
    for _ in 0..INFLATE_BISECTIONS {
        if hi <= lo * 1.01 {
            break;
        }
        let mid = 0.5 * (lo + hi);
        if inflates(map, &guide.points, mid) {
            lo = mid;
            top = Some(mid);
        } else {
            hi = mid;
        }
    }
    let Some(cmax) = top else {
        return Vec::new();
    };
    let raise = |c: f64| {
        let points = inflate(map, &guide.points, c).map(|p| pull(map, &p, c))?;
        Some(Guide {
            points,
            clearance: c,
        })
    };
    (1..levels)
        .map(|j| guide.clearance + (cmax - guide.clearance) * j as f64 / levels as f64)
        .chain([cmax])
        .filter_map(raise)
        .collect()
}

/// The top of `guide`'s corridor where it is expected near the guide: [`inflate_to_top`]
/// up to `bound` (capped at `end_clearance`, the endpoints' clearance, above which no
/// route holds) with `levels` guides, and when the top reaches 95 % of that bound, on up
/// to `end_clearance` with `levels` more (the top lies further above than expected). A
/// bisection over the narrow bracket first finds a top just above the guide that one over
/// the whole bracket up to `end_clearance` steps over.
pub(super) fn inflate_to_top_near(
    map: &ObstacleMap,
    guide: &Guide,
    bound: f64,
    end_clearance: f64,
    levels: usize,
) -> Vec<Guide> {
    let bound = end_clearance.min(bound);
    let mut tops = inflate_to_top(map, guide, bound, levels);
    if let Some(reached) = tops.last().filter(|t| t.clearance > 0.95 * bound).cloned() {
        tops.extend(inflate_to_top(map, &reached, end_clearance, levels));
    }
    tops
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::guides::tests::assert_keep_their_clearances;
    use crate::planner::test_maps::{map_where, s_bend_ends, s_bend_map, s_bend_touching};
    use crate::roadmap::VisibilityGraph;

    /// [`inflate_to_top`] as its docs read without the shortcut: every step of the
    /// bisection makes the route (inflated, tightened, string-pulled), and the top's route
    /// is the last one made that held.
    fn inflate_to_top_every_step(
        map: &ObstacleMap,
        guide: &Guide,
        hi: f64,
        levels: usize,
    ) -> Vec<Guide> {
        let (mut lo, mut hi) = (guide.clearance, hi);
        let raise = |c: f64| inflate(map, &guide.points, c).map(|p| pull(map, &p, c));
        let mut best: Option<(f64, Vec<Point>)> = None;
        for _ in 0..INFLATE_BISECTIONS {
            if hi <= lo * 1.01 {
                break;
            }
            let mid = 0.5 * (lo + hi);
            match raise(mid) {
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
                Some(Guide {
                    points: raise(c)?,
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

    /// The bisection that only asks whether a guide inflates finds the tops, and makes the
    /// routes, that one making the route at every step does: on cluttered random maps, from
    /// the shortest route between far apart free cells, at several ceilings and levels.
    /// Enough of the cases raise the guide over several steps that hold for a wrong top
    /// (or a route made at another step) to show.
    #[test]
    fn the_bisection_asks_only_whether_the_guide_inflates() {
        use crate::planner::guides::tests::free_centres;
        use crate::planner::test_maps::random_map_of;
        let mut raised = 0;
        for seed in 0..24u64 {
            let map = random_map_of(seed, 6, 1);
            let free = free_centres(&map);
            let graph = VisibilityGraph::new(&map);
            let ends = [
                (free[0], free[free.len() - 1]),
                (free[free.len() / 4], free[3 * free.len() / 4]),
            ];
            for (start, goal) in ends {
                let Some(points) = graph.shortest_path(start, goal) else {
                    continue;
                };
                for (clearance, hi, levels) in [(0.0, 2.0, 2), (0.0, 0.6, 3), (0.05, 1.0, 1)] {
                    let guide = Guide {
                        points: points.clone(),
                        clearance,
                    };
                    let tops = inflate_to_top(&map, &guide, hi, levels);
                    assert_eq!(
                        tops,
                        inflate_to_top_every_step(&map, &guide, hi, levels),
                        "seed {seed}, {start} to {goal}, from {clearance} up to {hi}"
                    );
                    raised += usize::from(!tops.is_empty());
                }
            }
        }
        assert!(raised >= 100, "only {raised} guides raised");
    }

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

    /// A knee's corridor top by hand: two open rooms joined by a corridor 4 wide
    /// (y ∈ [13, 17), x ∈ [20, 40), half-width 2) on a 60 × 30 map; start and goal in the
    /// rooms, √229 from the corridor's mouth. The knee guide hugs the corridor's lower wall at 0.5.
    #[test]
    fn a_top_near_the_guide_is_sought_past_its_bound_only_when_it_reaches_it() {
        let (w, h) = (60usize, 30usize);
        let map = map_where(w, h, 1.0, [0.0, 0.0], |x, y| {
            (20..40).contains(&x) && !(13..17).contains(&y)
        });
        let (start, goal) = (Point::new(5.0, 15.0), Point::new(55.0, 15.0));
        let knee = Guide {
            points: vec![start, Point::new(20.0, 13.5), Point::new(40.0, 13.5), goal],
            clearance: 0.5,
        };
        assert_eq!(map.polyline_clearance(&knee.points).distance, 0.5);
        // The ends' clearance: to the corridor's mouth corners (20, 13) and (20, 17).
        let end = map.segment_clearance(start, start).distance;
        assert!((end - 229f64.sqrt()).abs() < 1e-12, "{end}");
        let top = |tops: &[Guide]| tops.last().map_or(0.0, |t| t.clearance);
        for t in [1.5, 2.5] {
            let tops = inflate_to_top_near(&map, &knee, t, end, 2);
            assert_keep_their_clearances(&map, &tops);
            assert!(tops
                .iter()
                .all(|g| g.points[0] == start && g.points[g.points.len() - 1] == goal));
        }
        // Above the top (bound 2.5) the first stage nears the corridor's top, 2: its six
        // bisections over [0.5, 2.5] give 1.5, then 2 fails (the exact middle does not
        // hold), then 1.75, 1.875, 1.9375, 1.96875 hold. Below it (1.5) the second stage
        // goes past the bound towards the top: six bisections over [1.48, 15.13] end at 1.91.
        let t25 = inflate_to_top_near(&map, &knee, 2.5, end, 2);
        assert!((0.98 * 2.0..=2.0).contains(&top(&t25)), "{t25:?}");
        assert!((1.9..=2.0).contains(&top(&inflate_to_top_near(&map, &knee, 1.5, end, 2))));
        // Below the top (bound 1.5), every bisection of the first stage holds: it ends at
        // 0.5 + 63/64, above 95 % of the bound, and the second stage goes on. Above it
        // (2.5), the first stage stops below the top and is all there is.
        let first = inflate_to_top(&map, &knee, 1.5, 2);
        assert_eq!(top(&first), 0.5 + 63.0 / 64.0);
        assert!(inflate_to_top_near(&map, &knee, 1.5, end, 2).len() > first.len());
        assert_eq!(
            inflate_to_top_near(&map, &knee, 2.5, end, 2),
            inflate_to_top(&map, &knee, 2.5, 2)
        );
        // The bound is capped at the endpoints' clearance: with ends at 1.5, a bound of 2.5
        // is one of 1.5, and nothing goes above it.
        let capped = inflate_to_top_near(&map, &knee, 2.5, 1.5, 2);
        assert_eq!(capped, inflate_to_top_near(&map, &knee, 1.5, 1.5, 2));
        assert!(capped.iter().all(|g| g.clearance <= 1.5), "{capped:?}");
        // A first stage that ends below 95 % of its bound is final: capped at 2.1, it ends
        // at 1.975 (2 fails, as above), under 0.95 · 2.1 = 1.995; a second stage over
        // [1.975, 2.1] would add 1.98 and 1.99.
        assert_eq!(
            inflate_to_top_near(&map, &knee, 2.5, 2.1, 2),
            inflate_to_top(&map, &knee, 2.1, 2)
        );
    }
}
