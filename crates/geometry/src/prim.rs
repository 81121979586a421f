//! Exact little geometric primitives shared by the queries (segments against boxes and
//! convex polygons). All take the segment as `a + t·d`, `t ∈ [0, 1]`.

use nalgebra::Vector2;

use crate::Point;

/// A 2-D vector.
pub(crate) type Vector = Vector2<f64>;

/// The cell index `⌊v⌋` of a coordinate `v` in cells, clamped to `0..=last` (`last` a
/// whole number below 2³²; NaN gives 0).
///
/// Clamped as a float first, the value converts in one instruction, where `as usize`
/// alone (saturating at 0 and 2⁶⁴) takes about fifteen: this runs for every point of every
/// route evaluated. Truncation is the floor for the non-negative.
#[inline(always)]
pub(crate) fn cell_index(v: f64, last: f64) -> usize {
    v.max(0.0).min(last) as u32 as usize
}

/// Clips the parameter range `[lo, hi]` by the slab `min ≤ a + t·d ≤ max` (open when
/// `strict`). Returns `false` once the range is known to be empty.
#[inline(always)]
fn slab(a: f64, d: f64, min: f64, max: f64, strict: bool, lo: &mut f64, hi: &mut f64) -> bool {
    if d == 0.0 {
        return if strict {
            min < a && a < max
        } else {
            min <= a && a <= max
        };
    }
    let (mut t0, mut t1) = ((min - a) / d, (max - a) / d);
    if t0 > t1 {
        std::mem::swap(&mut t0, &mut t1);
    }
    if t0 > *lo {
        *lo = t0;
    }
    if t1 < *hi {
        *hi = t1;
    }
    true
}

/// Parameter interval of the segment inside the box: the open box when `strict` (then the
/// interval is non-empty only with positive length), else the closed box.
#[inline]
pub(crate) fn clip_box(
    a: Point,
    d: Vector,
    min: Point,
    max: Point,
    strict: bool,
) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    if !slab(a.x, d.x, min.x, max.x, strict, &mut lo, &mut hi)
        || !slab(a.y, d.y, min.y, max.y, strict, &mut lo, &mut hi)
    {
        return None;
    }
    let ok = if strict { lo < hi } else { lo <= hi };
    ok.then_some((lo, hi))
}

/// Parameter interval of the segment inside a convex CCW polygon (open when `strict`).
#[inline]
pub(crate) fn clip_convex(
    a: Point,
    d: Vector,
    verts: &[Point],
    strict: bool,
) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    let n = verts.len();
    for i in 0..n {
        let p = verts[i];
        let q = verts[if i + 1 == n { 0 } else { i + 1 }];
        // Outward normal of a CCW edge; inside is n·(x − p) < 0.
        let nx = q.y - p.y;
        let ny = p.x - q.x;
        let num = nx * (a.x - p.x) + ny * (a.y - p.y);
        let den = nx * d.x + ny * d.y;
        if den == 0.0 {
            let inside = if strict { num < 0.0 } else { num <= 0.0 };
            if !inside {
                return None;
            }
        } else {
            let t = -num / den;
            if den < 0.0 {
                if t > lo {
                    lo = t;
                }
            } else if t < hi {
                hi = t;
            }
        }
    }
    let ok = if strict { lo < hi } else { lo <= hi };
    ok.then_some((lo, hi))
}

/// Squared distance from `p` to segment `a + t·d`, and the nearest point on the segment.
#[inline(always)]
pub(crate) fn point_segment(p: Point, a: Point, d: Vector) -> (f64, Point) {
    let dd = d.norm_squared();
    let t = if dd > 0.0 {
        ((p - a).dot(&d) / dd).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let q = a + d * t;
    ((p - q).norm_squared(), q)
}

/// Squared distance from `p` to the closed box, and the nearest point of the box.
#[inline(always)]
pub(crate) fn point_box(p: Point, min: Point, max: Point) -> (f64, Point) {
    let q = Point::new(p.x.clamp(min.x, max.x), p.y.clamp(min.y, max.y));
    ((p - q).norm_squared(), q)
}

/// Squared distance between the segment and the closed box, with the nearest points
/// (on the segment, on the box).
#[inline]
pub(crate) fn segment_box(a: Point, d: Vector, min: Point, max: Point) -> (f64, Point, Point) {
    if let Some((lo, _)) = clip_box(a, d, min, max, false) {
        let p = a + d * lo;
        return (0.0, p, p);
    }
    let b = a + d;
    let (da, qa) = point_box(a, min, max);
    let mut best = (da, a, qa);
    let (db, qb) = point_box(b, min, max);
    if db < best.0 {
        best = (db, b, qb);
    }
    for c in [min, Point::new(max.x, min.y), max, Point::new(min.x, max.y)] {
        let (dc, q) = point_segment(c, a, d);
        if dc < best.0 {
            best = (dc, q, c);
        }
    }
    best
}

/// Whether the segment comes closer to the closed box than `√c2`: `segment_box(a, d, min,
/// max).0 < c2`, the same verdict from the same terms, but returning at the first term
/// below `c2` (the ends' distances first, the cheapest), so that a segment that passes
/// near a box's end costs a few of the seven terms.
#[inline]
pub(crate) fn segment_box_within(a: Point, d: Vector, min: Point, max: Point, c2: f64) -> bool {
    if c2.is_nan() || c2 <= 0.0 {
        return false;
    }
    if point_box(a, min, max).0 < c2 || point_box(a + d, min, max).0 < c2 {
        return true;
    }
    for c in [min, Point::new(max.x, min.y), max, Point::new(min.x, max.y)] {
        if point_segment(c, a, d).0 < c2 {
            return true;
        }
    }
    clip_box(a, d, min, max, false).is_some()
}

/// Squared distance only (a lower bound used to cull BVH nodes).
#[inline]
pub(crate) fn segment_box_dist2(a: Point, d: Vector, min: Point, max: Point) -> f64 {
    if clip_box(a, d, min, max, false).is_some() {
        return 0.0;
    }
    let b = a + d;
    let mut best = point_box(a, min, max).0.min(point_box(b, min, max).0);
    for c in [min, Point::new(max.x, min.y), max, Point::new(min.x, max.y)] {
        best = best.min(point_segment(c, a, d).0);
    }
    best
}

/// Squared distance from a point outside (or on) a convex polygon to it, and the nearest point.
#[inline]
fn point_convex_boundary(p: Point, verts: &[Point]) -> (f64, Point) {
    let n = verts.len();
    let mut best = (f64::INFINITY, p);
    for i in 0..n {
        let s = verts[i];
        let e = verts[if i + 1 == n { 0 } else { i + 1 }];
        let (dd, q) = point_segment(p, s, e - s);
        if dd < best.0 {
            best = (dd, q);
        }
    }
    best
}

/// Squared distance between the segment and a closed convex CCW polygon, with the nearest
/// points (on the segment, on the polygon).
#[inline]
pub(crate) fn segment_convex(a: Point, d: Vector, verts: &[Point]) -> (f64, Point, Point) {
    if let Some((lo, _)) = clip_convex(a, d, verts, false) {
        let p = a + d * lo;
        return (0.0, p, p);
    }
    let b = a + d;
    let (da, qa) = point_convex_boundary(a, verts);
    let mut best = (da, a, qa);
    let (db, qb) = point_convex_boundary(b, verts);
    if db < best.0 {
        best = (db, b, qb);
    }
    for &c in verts {
        let (dc, q) = point_segment(c, a, d);
        if dc < best.0 {
            best = (dc, q, c);
        }
    }
    best
}

/// Whether `p` lies on the closed segment `[a, b]` (exact orientation test on the true
/// endpoints: `b` is never rebuilt as `a + (b − a)`, which rounding can move off a corner).
#[inline]
pub(crate) fn point_on_segment(p: Point, a: Point, b: Point) -> bool {
    if p == a || p == b {
        return true;
    }
    let d = b - a;
    let w = p - a;
    d.x * w.y - d.y * w.x == 0.0
        && p.x >= a.x.min(b.x)
        && p.x <= a.x.max(b.x)
        && p.y >= a.y.min(b.y)
        && p.y <= a.y.max(b.y)
}

/// Length of the overlap of segment `[a, a + d]` with the segment `[s0, s1]` when the two
/// are collinear (exact test); 0 otherwise.
#[inline]
pub(crate) fn collinear_overlap(a: Point, d: Vector, s0: Point, s1: Point) -> f64 {
    let w0 = s0 - a;
    let w1 = s1 - a;
    if d.x * w0.y - d.y * w0.x != 0.0 || d.x * w1.y - d.y * w1.x != 0.0 {
        return 0.0;
    }
    let e = s1 - s0;
    let ee = e.norm_squared();
    if ee == 0.0 {
        return 0.0;
    }
    let ua = (a - s0).dot(&e) / ee;
    let ub = (a + d - s0).dot(&e) / ee;
    let lo = ua.min(ub).max(0.0);
    let hi = ua.max(ub).min(1.0);
    if hi > lo {
        (hi - lo) * ee.sqrt()
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// On random segments and boxes, many on whole and half coordinates (so that segments
    /// touch, graze and cross boxes, and distances tie with the limit exactly), and limits
    /// from 0 to several sides: [`segment_box_within`] is `segment_box`'s distance below
    /// the limit, every time.
    #[test]
    fn segment_box_within_is_the_distance_below_the_limit() {
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = |n: u64| {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1);
            (state >> 33) % n
        };
        let (mut near, mut far, mut crossing) = (0, 0, 0);
        for i in 0..20_000 {
            let coordinate = |n: &mut dyn FnMut(u64) -> u64| {
                if i % 2 == 0 {
                    n(13) as f64 * 0.5
                } else {
                    n(6_000) as f64 / 1_000.0
                }
            };
            let a = Point::new(coordinate(&mut next), coordinate(&mut next));
            let b = Point::new(coordinate(&mut next), coordinate(&mut next));
            let (x0, y0) = (coordinate(&mut next), coordinate(&mut next));
            let min = Point::new(x0, y0);
            let max = Point::new(x0 + next(3) as f64 * 0.5, y0 + next(3) as f64 * 0.5);
            let c = [0.0, 0.5, 1.0, 1.5, 3.0][next(5) as usize] + (i % 3) as f64 * 0.001;
            let c2 = c * c;
            let (d2, _, _) = segment_box(a, b - a, min, max);
            assert_eq!(
                segment_box_within(a, b - a, min, max, c2),
                d2 < c2,
                "{a} {b} {min} {max} {c2}"
            );
            near += usize::from(0.0 < d2 && d2 < c2);
            far += usize::from(d2 >= c2);
            crossing += usize::from(d2 == 0.0 && c2 > 0.0);
        }
        assert!(
            near > 1000 && far > 1000 && crossing > 1000,
            "{near} {far} {crossing}"
        );
        assert!(!segment_box_within(
            Point::new(0.0, 0.0),
            Vector::new(1.0, 0.0),
            Point::new(0.0, 0.0),
            Point::new(1.0, 1.0),
            f64::NAN
        ));
    }

    #[test]
    fn cell_index_is_the_floor_clamped_to_the_grid() {
        for (v, cell) in [
            (0.0, 0),
            (0.999_999, 0),
            (1.0, 1),
            (2.5, 2),
            (9.999, 9),
            (10.0, 10),
            (10.5, 10),
            (11.0, 10),
            (1e300, 10),
            (f64::INFINITY, 10),
            (f64::NAN, 0),
            (-0.5, 0),
            (-3.5, 0),
            (f64::NEG_INFINITY, 0),
        ] {
            assert_eq!(cell_index(v, 10.0), cell, "{v}");
        }
        assert_eq!(cell_index(5e9, 4_294_967_295.0), u32::MAX as usize);
    }
}
