//! The measures of a polyline (a route's start, waypoints and goal, or the samples of the
//! path it drives) that the planner, the objectives and the reference front share.

use super::segment_cache::{Known, SegmentCache};
use imoabc_geometry::{ObstacleMap, Point};

/// The length of the polyline through `points` (eq. 8): the sum of its segments' lengths,
/// first to last; 0 for fewer than two points.
pub fn length(points: &[Point]) -> f64 {
    points.windows(2).map(|w| (w[1] - w[0]).norm()).sum()
}

/// The clearance of the polyline through `points` (eq. 6–7: the least distance from any
/// of its segments to the obstacles), capped at `cap`: the safety of a route. (The
/// uncapped clearance with its nearest points is [`ObstacleMap::polyline_clearance`].)
///
/// On raster maps the first limit is the least [`ObstacleMap::clearance_upper_bound`] of
/// the route's points (a little raised against rounding): a segment through that point is
/// closer than it, so the minimum is found below it, and no search looks farther. The
/// segments are searched from the two beside that point on (the least is a minimum, the
/// same in any order): the nearest obstacle is usually there, so the searches after it
/// look less far, and a route that collides is found to at once.
pub fn clearance(map: &ObstacleMap, points: &[Point], cap: f64) -> f64 {
    clearance_cached(map, points, cap, None)
}

/// [`clearance`], asking `cache` first about each segment and telling it what each query
/// proved (the same value to the bit: see `super::segment_cache`).
pub(crate) fn clearance_cached(
    map: &ObstacleMap,
    points: &[Point],
    cap: f64,
    cache: Option<&SegmentCache>,
) -> f64 {
    let (least, at) = points
        .iter()
        .enumerate()
        .map(|(i, &p)| (map.clearance_upper_bound(p), i))
        .fold((f64::INFINITY, 0), |a, b| if b.0 < a.0 { b } else { a });
    let first = at.saturating_sub(1);
    let limit = least * (1.0 + 1e-9) + 1e-12;
    if limit < cap {
        if let Some(d) = clearance_below(map, points, limit, first, cache) {
            return d;
        }
    }
    clearance_below(map, points, cap, first, cache).unwrap_or(cap)
}

/// The clearance of the route through `points` when it is below `limit`, else `None`.
/// The segments are searched from segment `first` to the last, then from the first on;
/// each only searches for obstacles closer than the best so far, unless `cache` already
/// knows its distance, or that it is no less than that.
fn clearance_below(
    map: &ObstacleMap,
    points: &[Point],
    limit: f64,
    first: usize,
    cache: Option<&SegmentCache>,
) -> Option<f64> {
    let segments = points.len().saturating_sub(1);
    let mut best: Option<f64> = None;
    for i in (first..segments).chain(0..first.min(segments)) {
        let (a, b) = (points[i], points[i + 1]);
        let below = best.unwrap_or(limit);
        let found = match cache.and_then(|c| c.clearance(a, b)) {
            Some(Known::Exactly(d)) => (d < below).then_some(d),
            Some(Known::AtLeast(lo)) if lo >= below => None,
            _ => {
                let found = map.segment_distance_below(a, b, below);
                if let Some(cache) = cache {
                    match found {
                        Some(d) => cache.put_clearance(a, b, Known::Exactly(d)),
                        None if below > 0.0 => cache.put_clearance(a, b, Known::AtLeast(below)),
                        None => {}
                    }
                }
                found
            }
        };
        if let Some(d) = found {
            best = Some(d);
            if d == 0.0 {
                break;
            }
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The clearance as its docs define it: the least distance of any segment, capped.
    fn clearance_of_every_segment(map: &ObstacleMap, points: &[Point], cap: f64) -> f64 {
        points
            .windows(2)
            .map(|w| map.segment_clearance(w[0], w[1]).distance)
            .fold(cap, f64::min)
    }

    /// Searching the segments from the point of least upper bound on gives the least
    /// distance of them all: on cluttered random maps, for random routes (most collide,
    /// some keep a clearance), one-point and two-point routes, under caps above and below
    /// the clearance. Enough routes collide, and enough keep a clearance, for a segment
    /// left out to show.
    #[test]
    fn the_clearance_is_the_least_of_every_segment_in_any_order() {
        use crate::planner::test_maps::{random_map_of, Lcg};
        let mut rng = Lcg(0x2545_f491_4f6c_dd1du64);
        let mut next = |n: u64| rng.below(n);
        let (mut free, mut colliding) = (0, 0);
        for seed in 0..12u64 {
            let map = random_map_of(seed, 8, 1);
            for _ in 0..200 {
                // Points in the box [1, 16] × [−2, 8], near each other (a route along a
                // corridor) or anywhere.
                let n = 1 + next(12) as usize;
                let step = if next(2) == 0 { 0.4 } else { 4.0 };
                let mut p = Point::new(
                    1.0 + 15.0 * next(1000) as f64 / 1000.0,
                    -2.0 + 0.01 * next(1000) as f64,
                );
                let mut points = vec![p];
                for _ in 1..n {
                    let d = |k: u64| step * (k as f64 / 500.0 - 1.0);
                    p = Point::new(
                        (p.x + d(next(1001))).clamp(1.0, 16.0),
                        (p.y + d(next(1001))).clamp(-2.0, 8.0),
                    );
                    points.push(p);
                }
                for cap in [0.2, 100.0] {
                    // (A single point has no segment: the cap.)
                    let expected = clearance_of_every_segment(&map, &points, cap);
                    let got = clearance(&map, &points, cap);
                    assert_eq!(got, expected, "{points:?} under {cap}");
                    free += usize::from(got > 0.0 && points.len() > 2);
                    colliding += usize::from(got == 0.0 && points.len() > 2);
                }
            }
        }
        assert!(
            free >= 200 && colliding >= 200,
            "{free} free, {colliding} colliding"
        );
    }

    /// A cache shared by many routes changes no clearance: routes that share most of their
    /// segments (a route and variants of it with a run of up to three points moved, as
    /// colony moves make them), measured in turn under caps below, near and above their
    /// clearance, give the least distance of every segment to the bit (also after a cap just
    /// below it has bounded every segment), and the cache both answers with distances and
    /// lets segments be skipped by its bounds.
    #[test]
    fn a_shared_cache_changes_no_clearance() {
        use crate::planner::test_maps::{random_map_of, Lcg};
        let mut rng = Lcg(0x9e37_79b9_7f4a_7c15u64);
        let mut next = |n: u64| rng.below(n);
        let (mut exact, mut bounds, mut free) = (0, 0, 0);
        for seed in 0..6u64 {
            let map = random_map_of(seed, 60, 1);
            let cache = SegmentCache::for_routes_of(16);
            let base: Vec<Point> = (0..14)
                .map(|i| {
                    Point::new(
                        1.0 + i as f64 * 15.0 / 13.0,
                        3.0 + 0.002 * next(1000) as f64,
                    )
                })
                .collect();
            for _ in 0..150 {
                let mut points = base.clone();
                let at = 1 + next(11) as usize;
                for p in &mut points[at..(at + 1 + next(3) as usize).min(13)] {
                    p.y = (p.y + 0.004 * next(1001) as f64 - 2.0).clamp(-2.0, 8.0);
                }
                let cap = [0.05, 0.3, 100.0][next(3) as usize];
                let expected = clearance_of_every_segment(&map, &points, cap);
                assert_eq!(
                    clearance_cached(&map, &points, cap, Some(&cache)),
                    expected,
                    "{points:?} under {cap}"
                );
                if expected > 0.0 && expected < cap {
                    // Under a cap a little below its clearance every segment is bounded;
                    // then the bounds must not hide the nearest segment.
                    free += 1;
                    let fresh = SegmentCache::for_routes_of(16);
                    let below = 0.9 * expected;
                    assert_eq!(clearance_cached(&map, &points, below, Some(&fresh)), below);
                    assert_eq!(
                        clearance_cached(&map, &points, 100.0, Some(&fresh)),
                        expected,
                        "{points:?} after the cap {below}"
                    );
                }
            }
            for known in cache.all_known() {
                exact += usize::from(matches!(known, Known::Exactly(_)));
                bounds += usize::from(matches!(known, Known::AtLeast(_)));
            }
        }
        assert!(
            exact >= 100 && bounds >= 100 && free >= 100,
            "{exact} distances, {bounds} bounds kept; {free} routes free"
        );
    }

    #[test]
    fn the_length_adds_the_segments() {
        let pts = [
            Point::new(1.0, -1.0),
            Point::new(4.0, 3.0),
            Point::new(4.0, 9.0),
        ];
        assert_eq!(length(&pts), 11.0);
        assert_eq!(length(&pts[..1]), 0.0);
    }
}
