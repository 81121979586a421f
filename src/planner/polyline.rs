//! The measures of a polyline (a route's start, waypoints and goal, or the samples of the
//! path it drives) that the planner, the objectives and the reference front share.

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
    let (least, at) = points
        .iter()
        .enumerate()
        .map(|(i, &p)| (map.clearance_upper_bound(p), i))
        .fold((f64::INFINITY, 0), |a, b| if b.0 < a.0 { b } else { a });
    let first = at.saturating_sub(1);
    let limit = least * (1.0 + 1e-9) + 1e-12;
    if limit < cap {
        if let Some(d) = clearance_below(map, points, limit, first) {
            return d;
        }
    }
    clearance_below(map, points, cap, first).unwrap_or(cap)
}

/// The clearance of the route through `points` when it is below `limit`, else `None`.
/// The segments are searched from segment `first` to the last, then from the first on;
/// each only searches for obstacles closer than the best so far.
fn clearance_below(map: &ObstacleMap, points: &[Point], limit: f64, first: usize) -> Option<f64> {
    let segments = points.len().saturating_sub(1);
    let mut best: Option<f64> = None;
    for i in (first..segments).chain(0..first.min(segments)) {
        let (a, b) = (points[i], points[i + 1]);
        if let Some(d) = map.segment_distance_below(a, b, best.unwrap_or(limit)) {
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
