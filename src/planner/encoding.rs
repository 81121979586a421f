//! How a decision vector becomes a route: the two encodings of n intermediate waypoints.

use imoabc_geometry::{Bounds, Point};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// The encoding of the n intermediate waypoints P1..Pn of a route Start, P1..Pn, Goal.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Encoding {
    /// Rotate so that start→goal is the x-axis and cut it with n evenly spaced
    /// perpendicular lines; the decision is each waypoint's signed lateral offset on its
    /// line (n numbers). Every vector decodes to a route that advances monotonically from
    /// start to goal.
    #[default]
    Line,
    /// Each waypoint's (x, y) inside the map box (2n numbers), for maps where a route
    /// must double back.
    Free,
}

impl Encoding {
    /// Both encodings.
    pub const ALL: [Encoding; 2] = [Encoding::Line, Encoding::Free];

    /// The lowercase name.
    pub fn name(self) -> &'static str {
        match self {
            Encoding::Line => "line",
            Encoding::Free => "free",
        }
    }
}

impl fmt::Display for Encoding {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Encoding {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|e| e.name().eq_ignore_ascii_case(s))
            .ok_or_else(|| format!("unknown encoding '{s}' (expected line or free)"))
    }
}

/// A decoder from decision vectors to waypoints for one start, goal, map box and
/// encoding. Decoding allocates nothing: waypoints are produced one at a time.
#[derive(Clone, Debug)]
pub struct Decoder {
    encoding: Encoding,
    start: Point,
    goal: Point,
    waypoints: usize,
    /// Unit vector along start→goal and its left normal (line encoding).
    along: [f64; 2],
    normal: [f64; 2],
    bounds: Vec<(f64, f64)>,
}

impl Decoder {
    /// A decoder for `waypoints` intermediate points between `start` and `goal` in `map_box`.
    /// `start != goal` is the caller's to check.
    pub fn new(
        encoding: Encoding,
        start: Point,
        goal: Point,
        waypoints: usize,
        map_box: Bounds,
    ) -> Self {
        let d = goal - start;
        let len = d.norm();
        let along = [d.x / len, d.y / len];
        let normal = [-along[1], along[0]];
        let bounds = match encoding {
            Encoding::Free => (0..waypoints)
                .flat_map(|_| {
                    [
                        (map_box.min.x, map_box.max.x),
                        (map_box.min.y, map_box.max.y),
                    ]
                })
                .collect(),
            Encoding::Line => (1..=waypoints)
                .map(|k| {
                    let t = k as f64 / (waypoints + 1) as f64;
                    let base = start + d * t;
                    offset_range(base, normal, map_box)
                })
                .collect(),
        };
        Self {
            encoding,
            start,
            goal,
            waypoints,
            along,
            normal,
            bounds,
        }
    }

    /// The encoding.
    pub fn encoding(&self) -> Encoding {
        self.encoding
    }

    /// Number of intermediate waypoints n.
    pub fn waypoints(&self) -> usize {
        self.waypoints
    }

    /// The decision vector's box bounds (n offsets, or 2n coordinates).
    pub fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }

    /// Number of decision variables.
    pub fn dimension(&self) -> usize {
        self.bounds.len()
    }

    /// The route's `k`-th point, `0 <= k <= n + 1` (0 = start, n + 1 = goal).
    #[inline]
    pub fn point(&self, x: &[f64], k: usize) -> Point {
        if k == 0 {
            return self.start;
        }
        if k > self.waypoints {
            return self.goal;
        }
        match self.encoding {
            Encoding::Free => Point::new(x[2 * (k - 1)], x[2 * (k - 1) + 1]),
            Encoding::Line => {
                let t = k as f64 / (self.waypoints + 1) as f64;
                let base = self.start + (self.goal - self.start) * t;
                let o = x[k - 1];
                Point::new(base.x + o * self.normal[0], base.y + o * self.normal[1])
            }
        }
    }

    /// All n + 2 points of the route (allocates; for results, not for the hot path).
    pub fn route(&self, x: &[f64]) -> Vec<Point> {
        (0..self.waypoints + 2).map(|k| self.point(x, k)).collect()
    }

    /// The decision vector that decodes to the straight segment start→goal.
    pub fn straight_line(&self) -> Vec<f64> {
        match self.encoding {
            Encoding::Line => vec![0.0; self.waypoints],
            Encoding::Free => (1..=self.waypoints)
                .flat_map(|k| {
                    let p = self.start
                        + (self.goal - self.start) * (k as f64 / (self.waypoints + 1) as f64);
                    [p.x, p.y]
                })
                .collect(),
        }
    }

    /// Unit vector along start→goal.
    pub fn along(&self) -> [f64; 2] {
        self.along
    }
}

/// The range of signed offsets `o` such that `base + o * normal` lies in the box.
fn offset_range(base: Point, normal: [f64; 2], b: Bounds) -> (f64, f64) {
    let mut lo = f64::NEG_INFINITY;
    let mut hi = f64::INFINITY;
    for (p, n, min, max) in [
        (base.x, normal[0], b.min.x, b.max.x),
        (base.y, normal[1], b.min.y, b.max.y),
    ] {
        if n.abs() < 1e-15 {
            continue;
        }
        let (a, c) = ((min - p) / n, (max - p) / n);
        lo = lo.max(a.min(c));
        hi = hi.min(a.max(c));
    }
    if lo > hi {
        (0.0, 0.0)
    } else {
        (lo, hi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_box() -> Bounds {
        Bounds {
            min: Point::new(0.0, 0.0),
            max: Point::new(100.0, 100.0),
        }
    }

    #[test]
    fn line_encoding_points_lie_on_their_perpendiculars() {
        let d = Decoder::new(
            Encoding::Line,
            Point::new(0.0, 0.0),
            Point::new(100.0, 100.0),
            3,
            unit_box(),
        );
        let x = [1.0, -2.0, 0.5];
        let route = d.route(&x);
        assert_eq!(route.len(), 5);
        assert_eq!(route[0], Point::new(0.0, 0.0));
        assert_eq!(route[4], Point::new(100.0, 100.0));
        // Waypoint 2 is the midpoint shifted by -2 along the left normal (-1, 1)/√2.
        let s = 2f64.sqrt();
        assert!((route[2].x - (50.0 + 2.0 / s)).abs() < 1e-12);
        assert!((route[2].y - (50.0 - 2.0 / s)).abs() < 1e-12);
        // The bounds keep the middle waypoint in the box: |o| <= 50√2.
        let (lo, hi) = d.bounds()[1];
        assert!((lo + 50.0 * s).abs() < 1e-9 && (hi - 50.0 * s).abs() < 1e-9);
    }

    #[test]
    fn free_encoding_is_coordinates() {
        let d = Decoder::new(
            Encoding::Free,
            Point::new(0.0, 0.0),
            Point::new(10.0, 0.0),
            2,
            unit_box(),
        );
        assert_eq!(d.dimension(), 4);
        let route = d.route(&[1.0, 2.0, 3.0, 4.0]);
        assert_eq!(route[1], Point::new(1.0, 2.0));
        assert_eq!(route[2], Point::new(3.0, 4.0));
        let straight = d.route(&d.straight_line());
        assert!((straight[1].x - 10.0 / 3.0).abs() < 1e-12 && straight[1].y == 0.0);
    }
}
