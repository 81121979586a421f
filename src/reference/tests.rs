//! The front of `Context::front` (anchor levels searched from the goal, the levels
//! between with the anchors' distances in their heuristic) against the plain one: every
//! level searched on its own by the plain search, on random raster maps.

use imoabc_geometry::ObstacleMap;

use super::front::{clearance_levels, context, non_dominated};
use super::ReferencePoint;
use crate::roadmap::VisibilityGraph;

/// A small deterministic generator (SplitMix64).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

/// A `side × side` map with about `percent` % obstacle pixels and a start and goal at
/// free cell centres of one free region; `None` when the draw gave none.
fn random_problem(
    seed: u64,
    side: usize,
    percent: usize,
) -> Option<(ObstacleMap, [f64; 2], [f64; 2])> {
    let mut rng = Rng(seed);
    let mask: Vec<bool> = (0..side * side).map(|_| rng.below(100) < percent).collect();
    let map = ObstacleMap::from_mask(side, side, &mask, 1.0, [0.0, 0.0]).ok()?;
    let free_cell = |rng: &mut Rng| loop {
        let i = rng.below(side * side);
        if !mask[i] {
            let (col, row) = (i % side, i / side);
            return [col as f64 + 0.5, (side - 1 - row) as f64 + 0.5];
        }
    };
    for _ in 0..20 {
        let (s, g) = (free_cell(&mut rng), free_cell(&mut rng));
        if s != g && map.check_endpoints(s, g).is_ok() {
            return Some((map, s, g));
        }
    }
    None
}

/// The front with every level searched on its own, unbounded.
fn plain_front(
    graph: &VisibilityGraph<'_>,
    s: [f64; 2],
    g: [f64; 2],
    levels: usize,
) -> Vec<ReferencePoint> {
    let ctx = context(graph, s, g).unwrap();
    let top = ctx.max_clearance();
    let found = clearance_levels(top, levels)
        .into_iter()
        .filter_map(|c| ctx.solve(c))
        .collect();
    non_dominated(found)
}

fn assert_same_front(a: &[ReferencePoint], b: &[ReferencePoint], what: &str) {
    assert_eq!(
        a.len(),
        b.len(),
        "{what}: {} against {} points",
        a.len(),
        b.len()
    );
    for (p, q) in a.iter().zip(b) {
        assert!(
            (p.length - q.length).abs() <= 1e-9 && (p.clearance - q.clearance).abs() <= 1e-9,
            "{what}: ({}, {}) against ({}, {})",
            p.length,
            p.clearance,
            q.length,
            q.clearance
        );
        // Where shortest routes tie, the two searches may return different ones.
        assert_eq!(
            p.waypoints.first(),
            q.waypoints.first(),
            "{what}: the starts differ"
        );
        assert_eq!(
            p.waypoints.last(),
            q.waypoints.last(),
            "{what}: the goals differ"
        );
    }
}

#[test]
fn the_front_equals_independent_unbounded_levels_on_random_maps() {
    let mut compared = 0;
    for seed in 0..40u64 {
        let (side, percent) = (
            16 + (seed as usize % 3) * 8,
            [10, 20, 30][seed as usize % 3],
        );
        let Some((map, s, g)) = random_problem(seed, side, percent) else {
            continue;
        };
        let graph = VisibilityGraph::new(&map);
        let levels = 9 + (seed as usize % 4);
        let fast = context(&graph, s, g).unwrap().front(levels).unwrap();
        // A fresh graph, so the cached visibility of the first run plays no part.
        let plain = plain_front(&VisibilityGraph::new(&map), s, g, levels);
        assert_same_front(&fast, &plain, &format!("seed {seed}, {s:?} -> {g:?}"));
        compared += 1;
    }
    assert!(
        compared >= 30,
        "only {compared} random problems had a route"
    );
}

/// The search for the largest clearance, with every probe a full shortest-route search
/// (`solve`) instead of `reachable`: the same trisection written out on its own.
fn max_clearance_by_solving(ctx: &crate::roadmap::tangent_graph::Context<'_, '_>) -> f64 {
    let clear = |p: imoabc_geometry::Point| ctx.map.segment_clearance(p, p).distance;
    let hi0 = clear(ctx.start).min(clear(ctx.goal)).min(ctx.diagonal);
    if hi0 <= 0.0 || ctx.solve(hi0).is_some() {
        return hi0.max(0.0);
    }
    let just_below = hi0 * (1.0 - 1e-8) - 1e-8;
    if just_below > 0.0 && ctx.solve(just_below).is_some() {
        return just_below;
    }
    let (mut lo, mut hi) = (0.0f64, hi0);
    while hi - lo > 1e-4 * hi0 {
        let (a, b) = (lo + (hi - lo) / 3.0, lo + 2.0 * (hi - lo) / 3.0);
        if ctx.solve(b).is_some() {
            lo = b;
        } else if ctx.solve(a).is_some() {
            (lo, hi) = (a, b);
        } else {
            hi = a;
        }
    }
    lo
}

#[test]
fn reachable_answers_as_the_shortest_route_search_does() {
    let (mut yes, mut no) = (0, 0);
    for seed in 200..230u64 {
        let Some((map, s, g)) = random_problem(seed, 20 + (seed as usize % 2) * 8, 25) else {
            continue;
        };
        let graph = VisibilityGraph::new(&map);
        let ctx = context(&graph, s, g).unwrap();
        let top = max_clearance_by_solving(&ctx);
        assert_eq!(ctx.max_clearance(), top, "seed {seed}");
        let near_top = [0.999, 1.0, 1.0 + 1e-6, 1.001, 1.3].map(|f| top * f);
        for c in clearance_levels(top, 4).into_iter().chain(near_top) {
            let found = ctx.route(c).is_some();
            assert_eq!(ctx.reachable(c), found, "seed {seed}, c {c}");
            if found {
                yes += 1;
            } else {
                no += 1;
            }
        }
    }
    assert!(yes >= 60 && no >= 30, "{yes} reachable and {no} not");
}
