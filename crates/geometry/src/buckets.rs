//! The rectangles of a raster map bucketed by square blocks of cells: where a query about
//! a short segment near the obstacles finds its few candidate pieces without descending
//! the BVH from its root.
//!
//! A segment of a cell or two at a clearance of a cell or less (what tightening and the
//! pushes ask a million times in a maze plan) meets a handful of buckets and a few
//! rectangles each; the BVH's root-to-leaf descent costs several times that.

use crate::prim::{cell_index, clip_box, segment_box, segment_box_within, Vector};
use crate::query::BoxBound;
use crate::Point;

/// Side of a bucket, in cells.
const BUCKET_CELLS: f64 = 4.0;

/// The most buckets a query may span before [`RectBuckets::near`] declines it (the BVH
/// then answers).
const MAX_BUCKETS: usize = 16;

/// The most rectangles (with repeats) a query may meet in its buckets before
/// [`RectBuckets::near`] declines it: on a noisy SLAM map a bucket holds many small
/// rectangles, and the BVH prunes them by the dozen.
const MAX_RECTS: u32 = 32;

/// Per bucket of `BUCKET_CELLS × BUCKET_CELLS` cells, the rectangles whose closed box meets
/// it (compressed rows: `starts[k]..starts[k + 1]` indexes `rects` for bucket `k`).
#[derive(Clone, Debug)]
pub(crate) struct RectBuckets {
    origin: Point,
    /// A bucket's side in world units.
    side: f64,
    columns: usize,
    /// `columns − 1` and `rows − 1` as floats, for [`cell_index`].
    last_column: f64,
    last_row: f64,
    starts: Vec<u32>,
    rects: Vec<u32>,
}

impl RectBuckets {
    /// The buckets of `rects` on a map box from `origin` of `width × height` cells of side
    /// `resolution`. `None` when there are too many rectangles to index with `u32`.
    pub(crate) fn new(
        rects: &[(Point, Point)],
        origin: Point,
        width: f64,
        height: f64,
        resolution: f64,
    ) -> Option<Self> {
        u32::try_from(rects.len()).ok()?;
        let side = BUCKET_CELLS * resolution;
        let columns = ((width / BUCKET_CELLS).ceil() as usize).max(1);
        let rows = ((height / BUCKET_CELLS).ceil() as usize).max(1);
        let mut buckets = RectBuckets {
            origin,
            side,
            columns,
            last_column: (columns - 1) as f64,
            last_row: (rows - 1) as f64,
            starts: Vec::new(),
            rects: Vec::new(),
        };
        // Two passes: count per bucket, then fill.
        let mut starts = vec![0u32; columns * rows + 1];
        for &(min, max) in rects {
            for k in buckets.covering(min, max) {
                starts[k + 1] += 1;
            }
        }
        buckets.starts = starts;
        for k in 0..columns * rows {
            buckets.starts[k + 1] += buckets.starts[k];
        }
        let mut next: Vec<u32> = buckets.starts[..columns * rows].to_vec();
        let mut filled = vec![0u32; buckets.starts[columns * rows] as usize];
        for (i, &(min, max)) in rects.iter().enumerate() {
            for k in buckets.covering(min, max) {
                filled[next[k] as usize] = i as u32;
                next[k] += 1;
            }
        }
        buckets.rects = filled;
        Some(buckets)
    }

    /// The bucket range `(x0..=x1, y0..=y1)` a closed box `[min, max]` meets, clamped to
    /// the map.
    fn range(&self, min: Point, max: Point) -> (usize, usize, usize, usize) {
        let lo = (min - self.origin) / self.side;
        let hi = (max - self.origin) / self.side;
        let (last_x, last_y) = (self.last_column, self.last_row);
        (
            cell_index(lo.x, last_x),
            cell_index(hi.x, last_x),
            cell_index(lo.y, last_y),
            cell_index(hi.y, last_y),
        )
    }

    /// The buckets a closed box `[min, max]` meets.
    fn covering(&self, min: Point, max: Point) -> impl Iterator<Item = usize> + '_ {
        let (x0, x1, y0, y1) = self.range(min, max);
        (y0..=y1).flat_map(move |y| (x0..=x1).map(move |x| y * self.columns + x))
    }

    /// The rectangles (with repeats) of the buckets that the segment `a + t·d`,
    /// `t ∈ [0, 1]`, grown by `reach` on every side, meets: every rectangle within `reach`
    /// of the segment is among them. `None` when that spans more than [`MAX_BUCKETS`]
    /// buckets or [`MAX_RECTS`] rectangles, or a point is not finite.
    pub(crate) fn near(
        &self,
        a: Point,
        d: Vector,
        reach: f64,
    ) -> Option<impl Iterator<Item = usize> + '_> {
        let b = a + d;
        let grow = Vector::new(reach, reach);
        let (min, max) = (a.inf(&b) - grow, a.sup(&b) + grow);
        if !(min.x.is_finite() && min.y.is_finite() && max.x.is_finite() && max.y.is_finite()) {
            return None;
        }
        let (x0, x1, y0, y1) = self.range(min, max);
        if (x1 - x0 + 1) * (y1 - y0 + 1) > MAX_BUCKETS {
            return None;
        }
        // Per row of buckets, its rectangles lie side by side.
        let row = move |y: usize| {
            let (s, e) = (y * self.columns + x0, y * self.columns + x1 + 1);
            self.starts[s]..self.starts[e]
        };
        if (y0..=y1).map(|y| row(y).len() as u32).sum::<u32>() > MAX_RECTS {
            return None;
        }
        let rows = (y0..=y1).flat_map(move |y| {
            let r = row(y);
            self.rects[r.start as usize..r.end as usize].iter()
        });
        Some(rows.map(|&i| i as usize))
    }
}

/// The reach of a query at squared clearance `c2`: `c`, raised against rounding, so that
/// a rectangle whose computed squared distance is below `c2` lies within it.
pub(crate) fn reach(c2: f64) -> f64 {
    c2.sqrt() * (1.0 + 1e-6) + 1e-9
}

/// Whether no rectangle among `candidates` is closer than `√c2` to the segment `a + t·d`,
/// by the test the BVH applies at its leaves (the box bound, then the exact distance).
pub(crate) fn clear_of(
    rects: &[(Point, Point)],
    candidates: impl Iterator<Item = usize>,
    a: Point,
    d: Vector,
    c2: f64,
) -> bool {
    let ends = BoxBound::new(a, d);
    for i in candidates {
        let (min, max) = rects[i];
        if ends.dist2(min, max) >= c2 {
            continue;
        }
        if segment_box_within(a, d, min, max, c2) {
            return false;
        }
    }
    true
}

/// The least squared distance below `max_d2` from the segment `a + t·d` to the rectangles
/// among `candidates` (`None` when none is closer), by the test the BVH's search applies
/// at its leaves: the same value as its search over all rectangles, when every rectangle
/// closer than `√max_d2` is a candidate.
pub(crate) fn distance_in(
    rects: &[(Point, Point)],
    candidates: impl Iterator<Item = usize>,
    a: Point,
    d: Vector,
    max_d2: f64,
) -> Option<f64> {
    let ends = BoxBound::new(a, d);
    let mut best = max_d2;
    for i in candidates {
        let (min, max) = rects[i];
        if ends.dist2(min, max) >= best {
            continue;
        }
        let d2 = segment_box(a, d, min, max).0;
        if d2 < best {
            best = d2;
            if best == 0.0 {
                break;
            }
        }
    }
    (best < max_d2).then_some(best)
}

/// Whether the segment `a + t·d`, `t ∈ [0, 1]`, enters the open interior of a rectangle
/// among `candidates`, by the test the BVH applies at its leaves (the open box's clip): the
/// same answer as its search over all rectangles, when every rectangle whose closed box
/// meets the segment is a candidate.
pub(crate) fn enters_any(
    rects: &[(Point, Point)],
    mut candidates: impl Iterator<Item = usize>,
    a: Point,
    d: Vector,
) -> bool {
    candidates.any(|i| {
        let (min, max) = rects[i];
        clip_box(a, d, min, max, true).is_some()
    })
}

/// Two rectangles among a query's candidates tie for the nearest with different nearest
/// points ([`nearest_in`]): which of them the BVH's search reports depends on its order,
/// so it must answer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Tied;

/// The nearest rectangle among `candidates` closer than `√max_d2` to the segment `a + t·d`,
/// as the squared distance with the nearest points on the segment and on the rectangle
/// (`Ok(None)` when none is closer), by the distance the BVH's search computes at its
/// leaves: the same answer as its search over all rectangles, when every rectangle closer
/// than `√max_d2` is a candidate, unless the least distance is shared by rectangles with
/// other nearest points (`Err(Tied)`: the BVH reports the first it meets).
pub(crate) fn nearest_in(
    rects: &[(Point, Point)],
    candidates: impl Iterator<Item = usize>,
    a: Point,
    d: Vector,
    max_d2: f64,
) -> Result<Option<(f64, Point, Point)>, Tied> {
    let ends = BoxBound::new(a, d);
    let mut best: Option<(f64, Point, Point)> = None;
    let mut tied = false;
    for i in candidates {
        let (min, max) = rects[i];
        let bound = ends.dist2(min, max);
        // A rectangle that cannot come closer than the best so far (nor tie with it).
        if bound >= max_d2 || best.is_some_and(|b| bound > b.0) {
            continue;
        }
        let found = segment_box(a, d, min, max);
        if found.0 >= max_d2 {
            continue;
        }
        match best {
            Some(b) if found.0 > b.0 => {}
            Some(b) if found.0 == b.0 => tied |= (found.1, found.2) != (b.1, b.2),
            _ => {
                best = Some(found);
                tied = false;
            }
        }
    }
    if tied {
        Err(Tied)
    } else {
        Ok(best)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pieces::Pieces;
    use crate::query::{clearance_at_least_with, clearance_with, collides_with, distance_with};
    use crate::{Clearance, ObstacleMap};

    /// A small xorshift generator, so the cases are the same on every run.
    struct Rng(u64);

    impl Rng {
        fn unit(&mut self) -> f64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// On random raster maps (two resolutions and origins), for short and long segments at
    /// clearances from a hair to several cells: the buckets' answers equal the BVH's
    /// exactly, and short segments near the obstacles are answered by the buckets.
    #[test]
    fn the_buckets_answer_as_the_bvh_does() {
        let (mut by_buckets, mut ties, mut entered) = (0, 0, 0);
        for seed in 1..=4u64 {
            let mut rng = Rng(0x9E37_79B9_7F4A_7C15 ^ seed);
            let (w, h) = (30 + 7 * seed as usize, 40);
            let mask: Vec<bool> = (0..w * h).map(|_| rng.unit() < 0.25).collect();
            for (res, origin) in [(1.0, [0.0, 0.0]), (0.05, [-3.1, 1.7])] {
                let map = ObstacleMap::from_mask(w, h, &mask, res, origin).unwrap();
                let Pieces::Rects(rects) = &map.pieces else {
                    panic!("a raster map has rectangles");
                };
                let b = map.bounds;
                let buckets =
                    RectBuckets::new(rects, b.min, w as f64, h as f64, res).expect("buckets");
                for _ in 0..3000 {
                    let a = Point::new(
                        b.min.x + rng.unit() * (b.max.x - b.min.x),
                        b.min.y + rng.unit() * (b.max.y - b.min.y),
                    );
                    let reach_cells = if rng.unit() < 0.8 { 2.0 } else { 20.0 };
                    let end =
                        a + Vector::new(rng.unit() - 0.5, rng.unit() - 0.5) * reach_cells * res;
                    let d = end - a;
                    let c = res * [1e-6, 0.1, 0.5, 1.0, 3.0][(rng.unit() * 5.0) as usize];
                    let c2 = c * c;
                    let bvh_clear =
                        clearance_at_least_with(&map.piece_bvh, rects.as_slice(), a, d, c2);
                    let bvh_distance = distance_with(&map.piece_bvh, rects.as_slice(), a, d, c2);
                    // The public queries, which take the buckets where they can.
                    assert_eq!(map.segment_clearance_at_least(a, end, c), bvh_clear);
                    let within = map.segment_clearance_within(a, end, c);
                    let bvh_within = clearance_with(&map.piece_bvh, rects.as_slice(), a, d, c2);
                    let points = |w: Clearance| (w.distance, w.on_segment, w.on_obstacle);
                    let bvh_points = |(d2, s, o): (f64, Point, Point)| (d2.sqrt(), s, o);
                    assert_eq!(within.map(points), bvh_within.map(bvh_points));
                    // The interior test, which looks within a hair of the segment.
                    if let Some(near) = buckets.near(a, d, reach(0.0)) {
                        let bvh = collides_with(&map.piece_bvh, rects.as_slice(), a, d);
                        assert_eq!(enters_any(rects, near, a, d), bvh, "{a} {d}");
                        entered += usize::from(bvh);
                    }
                    if let Some(near) = buckets.near(a, d, reach(c2)) {
                        assert_eq!(clear_of(rects, near, a, d, c2), bvh_clear, "{a} {d} {c}");
                        let near = buckets.near(a, d, reach(c2)).unwrap();
                        assert_eq!(distance_in(rects, near, a, d, c2), bvh_distance);
                        let near = buckets.near(a, d, reach(c2)).unwrap();
                        match nearest_in(rects, near, a, d, c2) {
                            Ok(found) => assert_eq!(found, bvh_within, "{a} {d} {c}"),
                            Err(Tied) => ties += 1,
                        }
                        by_buckets += 1;
                    }
                }
            }
        }
        assert!(
            by_buckets > 10_000,
            "only {by_buckets} queries by the buckets"
        );
        // Ties (mostly a segment crossing two rectangles) leave most queries to the buckets.
        assert!(ties * 5 < by_buckets, "{ties} ties in {by_buckets} queries");
        assert!(
            entered * 4 > by_buckets,
            "{entered} segments entering of {by_buckets}"
        );
    }

    /// The two ends of a query: a segment touching a rectangle is not clear of it at any
    /// positive clearance, and one exactly `c` from it is (the leaves' strict test); a
    /// segment along its edge or through its corner does not enter it, one across does.
    #[test]
    fn a_segment_touching_a_rectangle_or_exactly_c_from_it() {
        let mask: Vec<bool> = (0..64).map(|i| i == 27).collect(); // cell (3, 4) of 8 x 8
        let map = ObstacleMap::from_mask(8, 8, &mask, 1.0, [0.0, 0.0]).unwrap();
        let Pieces::Rects(rects) = &map.pieces else {
            panic!("a raster map has rectangles");
        };
        let buckets = RectBuckets::new(rects, map.bounds.min, 8.0, 8.0, 1.0).unwrap();
        let (lo, _) = rects[0];
        let query = |a: Point, d: Vector, c: f64| {
            let near = buckets.near(a, d, reach(c * c)).expect("a short query");
            clear_of(rects, near, a, d, c * c)
        };
        let touching = Point::new(lo.x - 1.0, lo.y);
        assert!(!query(touching, Vector::new(1.0, 0.0), 1e-9));
        let below = Point::new(lo.x, lo.y - 0.5);
        assert!(query(below, Vector::new(1.0, 0.0), 0.5));
        assert!(!query(below, Vector::new(1.0, 0.0), 0.5 + 1e-12));
        // The interior test: along an edge or through a corner is not entering, across is.
        let enters = |a: Point, d: Vector| {
            let near = buckets.near(a, d, reach(0.0)).expect("a short query");
            enters_any(rects, near, a, d)
        };
        assert!(!enters(touching, Vector::new(3.0, 0.0)));
        assert!(!enters(
            Point::new(lo.x - 1.0, lo.y + 1.0),
            Vector::new(2.0, -2.0)
        ));
        assert!(enters(
            Point::new(lo.x - 1.0, lo.y + 0.5),
            Vector::new(2.0, 0.0)
        ));
    }
}
