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
/// closer than it, so the minimum is found below it, and no search looks farther.
pub fn clearance(map: &ObstacleMap, points: &[Point], cap: f64) -> f64 {
    let least = points
        .iter()
        .map(|&p| map.clearance_upper_bound(p))
        .fold(f64::INFINITY, f64::min);
    let limit = least * (1.0 + 1e-9) + 1e-12;
    if limit < cap {
        if let Some(d) = clearance_below(map, points, limit) {
            return d;
        }
    }
    clearance_below(map, points, cap).unwrap_or(cap)
}

/// The clearance of the route through `points` when it is below `limit`, else `None`.
/// Each segment only searches for obstacles closer than the best so far.
fn clearance_below(map: &ObstacleMap, points: &[Point], limit: f64) -> Option<f64> {
    let mut best: Option<f64> = None;
    for w in points.windows(2) {
        if let Some(d) = map.segment_distance_below(w[0], w[1], best.unwrap_or(limit)) {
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
