//! How a decision vector becomes a route: the two encodings of n intermediate waypoints.

use imoabc_geometry::{Bounds, Point};
use serde::{Deserialize, Serialize};
use std::cmp::Ordering;
use std::collections::BinaryHeap;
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
    /// Offsets from guide paths (see `guides`): the first number picks a guide (its
    /// integer part), then each waypoint has two: its signed offset along the guide's
    /// normal at that waypoint (the bisector at a bend) and its shift along the guide
    /// (2n + 1 numbers). Offsets 0 give the guide itself, so the routes can wind wherever
    /// a guide does.
    Guided,
}

impl Encoding {
    /// Both encodings.
    pub const ALL: [Encoding; 3] = [Encoding::Line, Encoding::Free, Encoding::Guided];

    /// The lowercase name.
    pub fn name(self) -> &'static str {
        match self {
            Encoding::Line => "line",
            Encoding::Free => "free",
            Encoding::Guided => "guided",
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
        crate::named::parse(
            &Self::ALL,
            Self::name,
            s,
            "encoding",
            "line, free or guided",
        )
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
    /// Per guide, the n waypoint bases and unit normals (guided encoding).
    frames: Vec<Frame>,
}

/// One guide resampled to n waypoints: base points and the unit normals they move along.
#[derive(Clone, Debug)]
struct Frame {
    base: Vec<Point>,
    normal: Vec<[f64; 2]>,
}

/// A segment's piece length and index, ordered by length (`total_cmp`), then index.
struct Piece(f64, usize);

impl PartialEq for Piece {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Piece {}
impl PartialOrd for Piece {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Piece {
    fn cmp(&self, other: &Self) -> Ordering {
        self.0.total_cmp(&other.0).then(self.1.cmp(&other.1))
    }
}

impl Frame {
    /// Resamples `points` (start, bends, goal) to `n >= bends` waypoints: every bend is
    /// kept (with the bisector of its turn as normal) and the remaining waypoints split
    /// the longest segments evenly (with the segment's left normal).
    fn new(points: &[Point], n: usize) -> Self {
        let segs = points.len() - 1;
        let len: Vec<f64> = points.windows(2).map(|w| (w[1] - w[0]).norm()).collect();
        // Each extra waypoint goes to the segment with the longest pieces (the last of
        // equals), kept on a heap by piece length, then index.
        let mut extra = vec![0usize; segs];
        let piece = |i: usize, k: usize| Piece(len[i] / (k + 1) as f64, i);
        let mut longest: BinaryHeap<Piece> = (0..segs).map(|i| piece(i, 0)).collect();
        for _ in 0..n.saturating_sub(segs - 1) {
            let Some(Piece(_, i)) = longest.pop() else {
                break;
            };
            extra[i] += 1;
            longest.push(piece(i, extra[i]));
        }
        let unit = |a: Point, b: Point| {
            let d = b - a;
            let l = d.norm();
            if l > 0.0 {
                [d.x / l, d.y / l]
            } else {
                [1.0, 0.0]
            }
        };
        let left = |u: [f64; 2]| [-u[1], u[0]];
        let (mut base, mut normal) = (Vec::with_capacity(n), Vec::with_capacity(n));
        for i in 0..segs {
            let (a, b) = (points[i], points[i + 1]);
            let u = unit(a, b);
            if i > 0 {
                let v = unit(points[i - 1], a);
                let (lv, lu) = (left(v), left(u));
                let s = [lv[0] + lu[0], lv[1] + lu[1]];
                let sl = (s[0] * s[0] + s[1] * s[1]).sqrt();
                normal.push(if sl > 1e-9 { [s[0] / sl, s[1] / sl] } else { v });
                base.push(a);
            }
            for j in 1..=extra[i] {
                let t = j as f64 / (extra[i] + 1) as f64;
                base.push(a + (b - a) * t);
                normal.push(left(u));
            }
        }
        base.truncate(n);
        normal.truncate(n);
        Self { base, normal }
    }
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
        let (along, normal) = axes(start, goal);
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
            // Without guides, the guided encoding is the straight line with offsets.
            Encoding::Guided => {
                let guide = [start, goal];
                return Self::guided(start, goal, &[&guide[..]], waypoints, len / 2.0);
            }
        };
        Self {
            encoding,
            start,
            goal,
            waypoints,
            along,
            normal,
            bounds,
            frames: Vec::new(),
        }
    }

    /// The guided encoding over `guides` (each a polyline from `start` to `goal`; at least
    /// one), with `waypoints` per route (raised to the largest number of bends of any
    /// guide) and offsets in `[-max_offset, max_offset]`.
    pub fn guided(
        start: Point,
        goal: Point,
        guides: &[&[Point]],
        waypoints: usize,
        max_offset: f64,
    ) -> Self {
        let (along, normal) = axes(start, goal);
        let straight = [start, goal];
        let guides: Vec<&[Point]> = if guides.is_empty() {
            vec![&straight[..]]
        } else {
            guides.to_vec()
        };
        let n = guides
            .iter()
            .map(|g| g.len().saturating_sub(2))
            .max()
            .unwrap_or(0)
            .max(waypoints)
            .max(1);
        let frames: Vec<Frame> = guides.iter().map(|g| Frame::new(g, n)).collect();
        let mut bounds = vec![(0.0, frames.len() as f64)];
        bounds.extend((0..2 * n).map(|_| (-max_offset, max_offset)));
        Self {
            encoding: Encoding::Guided,
            start,
            goal,
            waypoints: n,
            along,
            normal,
            bounds,
            frames,
        }
    }

    /// Number of guides (0 for the line and free encodings).
    pub fn guides(&self) -> usize {
        self.frames.len()
    }

    /// The vector that decodes to guide `g` itself (all offsets 0); `None` for other
    /// encodings or an unknown guide.
    pub fn guide_vector(&self, g: usize) -> Option<Vec<f64>> {
        (g < self.frames.len()).then(|| {
            let mut x = vec![0.0; 2 * self.waypoints + 1];
            x[0] = g as f64 + 0.5;
            x
        })
    }

    /// The guide a guided vector picks.
    #[inline]
    pub fn guide_of(&self, x: &[f64]) -> usize {
        // ⌊x[0]⌋ clamped to the guides (NaN picks the first). Clamped as a float, the
        // value converts in one instruction, and truncation is the floor of the
        // non-negative: `floor` is a library call where the processor has no rounding
        // instruction, and this runs for every route decoded.
        let last = self.frames.len().saturating_sub(1) as u32;
        x[0].max(0.0).min(f64::from(last)) as u32 as usize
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
            Encoding::Guided => {
                let f = &self.frames[self.guide_of(x)];
                let (b, nrm) = (f.base[k - 1], f.normal[k - 1]);
                let (o, t) = (x[2 * k - 1], x[2 * k]);
                // Across the guide along the normal, and along it (the normal turned right).
                Point::new(b.x + o * nrm[0] + t * nrm[1], b.y + o * nrm[1] - t * nrm[0])
            }
        }
    }

    /// All n + 2 points of the route (allocates; for results, not for the hot path).
    pub fn route(&self, x: &[f64]) -> Vec<Point> {
        (0..self.waypoints + 2).map(|k| self.point(x, k)).collect()
    }

    /// The decision vector that decodes to the straight segment start→goal (line and free
    /// encodings), or to the first guide (guided).
    pub fn straight_line(&self) -> Vec<f64> {
        match self.encoding {
            Encoding::Guided => {
                let mut x = vec![0.0; 2 * self.waypoints + 1];
                x[0] = 0.5;
                x
            }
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

/// The unit vector along start→goal and its left normal.
fn axes(start: Point, goal: Point) -> ([f64; 2], [f64; 2]) {
    let d = goal - start;
    let len = d.norm();
    let along = [d.x / len, d.y / len];
    (along, [-along[1], along[0]])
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
        let (start, goal) = (Point::new(0.0, 0.0), Point::new(100.0, 100.0));
        let d = Decoder::new(Encoding::Line, start, goal, 3, unit_box());
        let x = [1.0, -2.0, 0.5];
        let route = d.route(&x);
        assert_eq!(route.len(), 5);
        assert_eq!((route[0], route[4]), (start, goal));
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
        let (start, goal) = (Point::new(0.0, 0.0), Point::new(10.0, 0.0));
        let d = Decoder::new(Encoding::Free, start, goal, 2, unit_box());
        assert_eq!(d.dimension(), 4);
        let route = d.route(&[1.0, 2.0, 3.0, 4.0]);
        assert_eq!(route[1], Point::new(1.0, 2.0));
        assert_eq!(route[2], Point::new(3.0, 4.0));
        let straight = d.route(&d.straight_line());
        assert!((straight[1].x - 10.0 / 3.0).abs() < 1e-12 && straight[1].y == 0.0);
    }

    /// The guided decoding of `x` with all offsets 0 but waypoint `k`'s (offset, shift).
    fn moved(d: &Decoder, guide: f64, k: usize, offset: f64, shift: f64) -> Point {
        let mut x = vec![0.0; d.dimension()];
        x[0] = guide;
        x[2 * k - 1] = offset;
        x[2 * k] = shift;
        d.point(&x, k)
    }

    fn close(a: Point, b: Point) -> bool {
        (a - b).norm() < 1e-12
    }

    #[test]
    fn guided_frames_keep_the_bends_and_split_the_longest_segments() {
        let (start, goal) = (Point::new(0.0, 0.0), Point::new(30.0, 10.0));
        let guide = [start, Point::new(30.0, 0.0), goal];
        let d = Decoder::guided(start, goal, &[&guide[..]], 4, 7.0);
        assert_eq!((d.waypoints(), d.dimension(), d.guides()), (4, 9, 1));
        assert_eq!(d.bounds()[0], (0.0, 1.0));
        assert!(d.bounds()[1..].iter().all(|&b| b == (-7.0, 7.0)));
        // The bend is kept and three waypoints are added, each to the leg with the longest
        // pieces: two to the long leg, then one to the short (at the tie 30/3 = 10/1 the
        // later leg wins).
        let expected = [(10.0, 0.0), (20.0, 0.0), (30.0, 0.0), (30.0, 5.0)];
        let on_guide = d.route(&d.straight_line());
        assert_eq!(on_guide.len(), 6);
        assert_eq!((on_guide[0], on_guide[5]), (start, goal));
        for (p, (x, y)) in on_guide[1..5].iter().zip(expected) {
            assert!(close(*p, Point::new(x, y)), "{on_guide:?}");
        }
        // Off the first leg: the offset along its left normal (0, 1), the shift along it.
        assert!(close(moved(&d, 0.5, 1, 2.0, 1.0), Point::new(11.0, 2.0)));
        // At the bend the offset follows the bisector (-1, 1)/√2, the shift (1, 1)/√2.
        let r = 2f64.sqrt();
        assert!(close(moved(&d, 0.5, 3, r, 0.0), Point::new(29.0, 1.0)));
        assert!(close(moved(&d, 0.5, 3, 0.0, r), Point::new(31.0, 1.0)));
        // On the second leg, heading +y: the left normal is (-1, 0).
        assert!(close(moved(&d, 0.5, 4, 1.0, -1.0), Point::new(29.0, 4.0)));
    }

    #[test]
    fn guided_waypoints_are_raised_to_the_most_bends() {
        let (start, goal) = (Point::new(0.0, 0.0), Point::new(20.0, 10.0));
        let stairs = [start, Point::new(10.0, 0.0), Point::new(10.0, 10.0), goal];
        let straight = [start, goal];
        let d = Decoder::guided(start, goal, &[&straight[..], &stairs[..]], 1, 3.0);
        assert_eq!((d.waypoints(), d.dimension(), d.guides()), (2, 5, 2));
        assert_eq!(d.bounds()[0], (0.0, 2.0));
        let r5 = 5f64.sqrt();
        assert!((d.along()[0] - 2.0 / r5).abs() < 1e-15 && (d.along()[1] - 1.0 / r5).abs() < 1e-15);
        let x = d.guide_vector(1).expect("guide 1");
        assert_eq!(x, vec![1.5, 0.0, 0.0, 0.0, 0.0]);
        assert_eq!(d.route(&x), stairs.to_vec());
        assert_eq!(d.guide_vector(2), None);
        let straight_route = d.route(&d.guide_vector(0).expect("guide 0"));
        assert!(close(straight_route[1], Point::new(20.0 / 3.0, 10.0 / 3.0)));
        // No guides at all: the straight line.
        let none = Decoder::guided(start, goal, &[], 2, 3.0);
        assert_eq!(none.guides(), 1);
        assert!(close(
            none.route(&none.straight_line())[2],
            straight_route[2]
        ));
    }

    #[test]
    fn a_guide_is_picked_by_the_integer_part_clamped_to_the_guides() {
        let (start, goal) = (Point::new(0.0, 0.0), Point::new(10.0, 0.0));
        let (a, b) = ([start, goal], [start, Point::new(5.0, 5.0), goal]);
        let d = Decoder::guided(start, goal, &[&a[..], &b[..]], 1, 1.0);
        let picks: Vec<usize> = [-0.5, 0.0, 0.99, 1.0, 1.7, 2.0, 7.0]
            .iter()
            .map(|&g| d.guide_of(&[g, 0.0, 0.0]))
            .collect();
        assert_eq!(picks, [0, 0, 0, 1, 1, 1, 1]);
        assert!(close(moved(&d, 1.2, 1, 0.0, 0.0), Point::new(5.0, 5.0)));
        assert!(close(moved(&d, 0.2, 1, 0.0, 0.0), Point::new(5.0, 0.0)));
    }

    #[test]
    fn degenerate_guides_decode_to_finite_points() {
        let (start, goal) = (Point::new(0.0, 0.0), Point::new(10.0, 0.0));
        // A repeated bend (a zero-length leg): its direction falls back to +x.
        let repeated = [start, Point::new(5.0, 0.0), Point::new(5.0, 0.0), goal];
        let d = Decoder::guided(start, goal, &[&repeated[..]], 2, 1.0);
        for k in 1..=2 {
            assert!(close(moved(&d, 0.5, k, 1.0, 0.0), Point::new(5.0, 1.0)));
        }
        // A guide that doubles back (a 180° turn, no bisector): the offset runs along the
        // incoming leg.
        let back = [start, Point::new(12.0, 0.0), goal];
        let d = Decoder::guided(start, goal, &[&back[..]], 1, 1.0);
        assert!(close(moved(&d, 0.5, 1, 1.0, 0.0), Point::new(13.0, 0.0)));
    }

    #[test]
    fn the_guided_encoding_without_guides_is_the_straight_line_with_offsets() {
        let (start, goal) = (Point::new(0.0, 10.0), Point::new(10.0, 10.0));
        let d = Decoder::new(Encoding::Guided, start, goal, 3, unit_box());
        assert_eq!(d.encoding(), Encoding::Guided);
        assert_eq!((d.guides(), d.dimension()), (1, 7));
        assert_eq!(d.bounds()[1], (-5.0, 5.0));
        let route = d.route(&d.straight_line());
        for (k, p) in route.iter().enumerate() {
            assert!(close(*p, Point::new(2.5 * k as f64, 10.0)), "{route:?}");
        }
        assert_eq!(d.along(), [1.0, 0.0]);
    }

    #[test]
    fn line_offsets_are_limited_to_the_box_or_pinned_when_the_line_is_outside() {
        // Horizontal: the normal is (0, 1), only y limits the offset.
        let (start, goal) = (Point::new(0.0, 20.0), Point::new(100.0, 20.0));
        let d = Decoder::new(Encoding::Line, start, goal, 2, unit_box());
        assert_eq!(d.bounds(), &[(-20.0, 80.0), (-20.0, 80.0)]);
        assert_eq!(d.encoding(), Encoding::Line);
        assert_eq!((d.guides(), d.guide_vector(0)), (0, None));
        // A line wholly outside the box: no offset puts it inside, the range is pinned.
        let (start, goal) = (Point::new(-100.0, -100.0), Point::new(-50.0, -50.0));
        let d = Decoder::new(Encoding::Line, start, goal, 1, unit_box());
        assert_eq!(d.bounds(), &[(0.0, 0.0)]);
        let s = 0.5f64.sqrt();
        assert!((d.along()[0] - s).abs() < 1e-15 && (d.along()[1] - s).abs() < 1e-15);
    }

    #[test]
    fn encodings_print_and_parse_by_name() {
        for (encoding, name) in Encoding::ALL.into_iter().zip(["line", "free", "guided"]) {
            assert_eq!(encoding.to_string(), name);
            assert_eq!(name.parse::<Encoding>(), Ok(encoding));
            assert_eq!(name.to_uppercase().parse::<Encoding>(), Ok(encoding));
        }
        let unknown = "spline".parse::<Encoding>().unwrap_err();
        assert!(unknown.contains("unknown encoding 'spline'"), "{unknown}");
    }
}
