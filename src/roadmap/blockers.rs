//! The obstacle blocks found blocking segments from one point, by direction: what lets a
//! scan of the corners skip those certainly hidden behind an obstacle.

use imoabc_geometry::Point;

use super::inflate::Vec2;
use super::raster::{Block, Raster, WALK_GAP, WALK_MARGIN};

/// Angular bins of [`Blockers`].
const BINS: usize = 512;

/// How far inside a block's angular span (in pseudo-angle, about radians) a bin must lie
/// for [`Blockers::hide`] to count it hidden behind the block: far above rounding, so a
/// direction in it crosses the block by a chord far longer than [`WALK_GAP`].
const HIDE_MARGIN: f64 = 1e-3;

/// How far inside a corner's wedge (relative to the 1-norm) both ends of a bin must lie for
/// [`Blockers::hide_wedge`] to hide the bin.
const WEDGE_MARGIN: f64 = 1e-6;

/// The pseudo-angle of `(dx, dy)` in `[0, 4]`, increasing with the angle from the +x axis.
#[inline]
fn pseudo_angle(dx: f64, dy: f64) -> f64 {
    let p = dx / (dx.abs() + dy.abs());
    if dy >= 0.0 {
        1.0 - p
    } else {
        3.0 + p
    }
}

/// A direction whose pseudo-angle is `a` (`0 ≤ a ≤ 4`), of 1-norm 1.
#[inline]
fn direction(a: f64) -> Vec2 {
    if a <= 2.0 {
        let p = 1.0 - a;
        Vec2::new(p, 1.0 - p.abs())
    } else {
        let p = a - 3.0;
        Vec2::new(p, p.abs() - 1.0)
    }
}

/// The pseudo-angle interval `[lo, hi]` the directions `angles` span, the shorter way
/// round: when they straddle the +x axis (a spread of more than a half turn), the angles
/// below 2 are moved up by a full turn, so `hi` may exceed 4 (bins are taken modulo).
fn pseudo_span(angles: &mut [f64]) -> (f64, f64) {
    let span = |a: &[f64]| {
        a.iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &x| {
                (lo.min(x), hi.max(x))
            })
    };
    let (lo, hi) = span(angles);
    if hi - lo <= 2.0 {
        return (lo, hi);
    }
    for a in angles.iter_mut() {
        if *a < 2.0 {
            *a += 4.0;
        }
    }
    span(angles)
}

#[inline]
fn bin_of(a: f64) -> usize {
    ((a * (BINS as f64 / 4.0)) as usize).min(BINS - 1)
}

/// The obstacle blocks found blocking segments from one point, by direction: per angular
/// bin, the nearest block known to span (part of) it. A segment from the point that
/// crosses its bin's block is blocked without a walk.
pub(super) struct Blockers {
    /// The point, cell units.
    pub(super) o: (f64, f64),
    /// Per bin: the block and its farthest corner's squared distance from `o`.
    bins: Vec<Option<(Block, f64)>>,
    /// Per bin: a squared distance from `o` beyond which every point whose direction lies
    /// in the bin is certainly hidden (a known block spans the whole bin, and such a point
    /// lies behind it); infinity where no block is known to.
    hidden_beyond: Vec<f64>,
    /// The number of bins still at infinity in `hidden_beyond`.
    open: usize,
    /// The largest of `hidden_beyond` once no bin is at infinity, unless `stale`.
    largest: f64,
    /// Whether `largest` must be recomputed: a bin that may have been the largest was
    /// lowered, or the last infinite one was.
    stale: bool,
}

impl Blockers {
    pub(super) fn new(raster: &Raster<'_>, p: Point) -> Self {
        Blockers {
            o: raster.cell(p),
            bins: vec![None; BINS],
            hidden_beyond: vec![f64::INFINITY; BINS],
            open: BINS,
            largest: 0.0,
            stale: true,
        }
    }

    /// Whether the segment from the point to the cell-unit point `q` certainly crosses the
    /// block filed under its direction's bin (cheap; `false` proves nothing).
    #[inline]
    pub(super) fn blocked_by_known(&self, (qu, qv): (f64, f64)) -> bool {
        let (du, dv) = (qu - self.o.0, qv - self.o.1);
        match self.bins[bin_of(pseudo_angle(du, dv))] {
            Some((block, _)) => crosses_block(self.o, (du, dv), &block),
            None => false,
        }
    }

    /// Whether a pixel walk proves that the segment from the point to the cell-unit point
    /// `q` crosses the open interior of obstacle pixels; the blocking pixel's block is
    /// remembered.
    pub(super) fn walk_blocked(&mut self, raster: &Raster<'_>, q: (f64, f64)) -> bool {
        match raster.first_blocker(self.o, q) {
            Some((x, y)) => {
                self.remember(raster.block(x, y));
                true
            }
            None => false,
        }
    }

    /// Files `block` under every bin its directions span, where it is nearer than the
    /// block there.
    pub(super) fn remember(&mut self, block: Block) {
        let (ou, ov) = self.o;
        let mut angles = [0.0f64; 4];
        let mut n = 0;
        let mut far = 0.0f64;
        for (x, y) in [
            (block.x0, block.y0),
            (block.x1, block.y0),
            (block.x0, block.y1),
            (block.x1, block.y1),
        ] {
            let (dx, dy) = (x - ou, y - ov);
            far = far.max(dx * dx + dy * dy);
            if dx != 0.0 || dy != 0.0 {
                angles[n] = pseudo_angle(dx, dy);
                n += 1;
            }
        }
        let angles = &mut angles[..n];
        // (When the point is on the block's boundary the span is at most a half turn and
        // still a superset.)
        let (lo, hi) = pseudo_span(angles);
        self.hide(&block);
        let (b0, b1) = (bin_of(lo), (hi * (BINS as f64 / 4.0)) as usize);
        for b in b0..=b1.max(b0).min(b0 + BINS - 1) {
            let slot = &mut self.bins[b % BINS];
            if slot.is_none_or(|(_, f)| f > far) {
                *slot = Some((block, far));
            }
        }
    }

    /// Marks the bins that `block`, shrunk by [`WALK_MARGIN`] (as [`crosses_block`]
    /// shrinks it), spans with [`HIDE_MARGIN`] to spare on both sides: beyond the shrunk
    /// block's farthest corner every direction in such a bin crosses it.
    pub(super) fn hide(&mut self, block: &Block) {
        let (ou, ov) = self.o;
        let m = WALK_MARGIN;
        let (x0, y0, x1, y1) = (block.x0 + m, block.y0 + m, block.x1 - m, block.y1 - m);
        if ou > x0 && ou < x1 && ov > y0 && ov < y1 {
            return;
        }
        let mut angles = [0.0f64; 4];
        let mut far = 0.0f64;
        for (k, (x, y)) in [(x0, y0), (x1, y0), (x0, y1), (x1, y1)]
            .into_iter()
            .enumerate()
        {
            let (dx, dy) = (x - ou, y - ov);
            if dx == 0.0 && dy == 0.0 {
                return;
            }
            far = far.max(dx * dx + dy * dy);
            angles[k] = pseudo_angle(dx, dy);
        }
        let (lo, hi) = pseudo_span(&mut angles);
        if hi - lo >= 2.0 {
            return;
        }
        let per = BINS as f64 / 4.0;
        let first = ((lo + HIDE_MARGIN) * per).ceil() as usize;
        let end = ((hi - HIDE_MARGIN) * per).floor() as usize;
        for b in first..end {
            self.lower(b % BINS, far);
        }
    }

    /// Marks as hidden at every distance the bins whose directions all start into the
    /// obstacle at a corner with outward edge normals `n0` and `n1` (the point being that
    /// corner): both ends of such a bin satisfy [`Corner::enters`](super::inflate::Corner::enters)
    /// with a margin of [`WEDGE_MARGIN`] (relative to the direction's 1-norm), so every
    /// direction between them does, far beyond that test's slack and rounding.
    pub(super) fn hide_wedge(&mut self, n0: Vec2, n1: Vec2) {
        self.hide_cone(|d| {
            let m = -WEDGE_MARGIN * (d.x.abs() + d.y.abs());
            n0.dot(&d) < m && n1.dot(&d) < m
        });
    }

    /// Marks as hidden at every distance the bins whose directions all lie outside the
    /// wedge from `from` counter-clockwise to `to` (less than a half turn), by a margin
    /// of [`WEDGE_MARGIN`]: a bin whose two ends both lie on the far side of one of the
    /// wedge's edges, `cross(from, d) < 0` or `cross(d, to) < 0`.
    pub(super) fn hide_outside(&mut self, from: Vec2, to: Vec2) {
        self.hide_cone(|d| past_first_edge(from, d));
        self.hide_cone(|d| past_second_edge(to, d));
    }

    /// Marks as hidden at every distance the bins both of whose ends satisfy `inside`, a
    /// test for directions in a convex cone of at most a half turn (open or closed): every
    /// direction between two of its directions less than a half turn apart lies in it.
    fn hide_cone(&mut self, inside: impl Fn(Vec2) -> bool) {
        let mut lo_in = inside(direction(0.0));
        for b in 0..BINS {
            let hi_in = inside(direction((b + 1) as f64 * (4.0 / BINS as f64)));
            if lo_in && hi_in {
                self.lower(b, 0.0);
            }
            lo_in = hi_in;
        }
    }

    /// Whether every point of the cell-unit box `[min, max]` is certainly hidden: the box
    /// is farther than each bin it spans is hidden beyond. `false` when the box holds or
    /// touches the point.
    pub(super) fn hides_box(&self, (u0, v0): (f64, f64), (u1, v1): (f64, f64)) -> bool {
        let (ou, ov) = self.o;
        if ou >= u0 && ou <= u1 && ov >= v0 && ov <= v1 {
            return false;
        }
        let gx = (u0 - ou).max(ou - u1).max(0.0);
        let gy = (v0 - ov).max(ov - v1).max(0.0);
        let near2 = gx * gx + gy * gy;
        let mut angles = [0.0f64; 4];
        for (k, (x, y)) in [(u0, v0), (u1, v0), (u0, v1), (u1, v1)]
            .into_iter()
            .enumerate()
        {
            angles[k] = pseudo_angle(x - ou, y - ov);
        }
        let (lo, hi) = pseudo_span(&mut angles);
        let per = BINS as f64 / 4.0;
        let (b0, b1) = ((lo * per).floor() as usize, (hi * per).floor() as usize);
        (b0..=b1).all(|b| self.hidden_beyond[b % BINS] < near2)
    }

    /// Whether the cell-unit point `(u, v)` is certainly hidden: farther than its
    /// direction's bin is hidden beyond.
    #[inline]
    pub(super) fn hides(&self, (u, v): (f64, f64)) -> bool {
        let (du, dv) = (u - self.o.0, v - self.o.1);
        if du == 0.0 && dv == 0.0 {
            return false;
        }
        self.hidden_beyond[bin_of(pseudo_angle(du, dv))] < du * du + dv * dv
    }

    /// Lowers bin `b`'s distance hidden beyond to `d` where that is less.
    #[inline]
    fn lower(&mut self, b: usize, d: f64) {
        let slot = &mut self.hidden_beyond[b];
        if d < *slot {
            if *slot == f64::INFINITY {
                self.open -= 1;
                self.stale |= self.open == 0;
            } else {
                self.stale |= *slot >= self.largest;
            }
            *slot = d;
        }
    }

    /// The largest squared distance any bin is hidden beyond.
    pub(super) fn hidden_everywhere_beyond(&mut self) -> f64 {
        if self.open > 0 {
            return f64::INFINITY;
        }
        if self.stale {
            self.largest = self.hidden_beyond.iter().copied().fold(0.0, f64::max);
            self.stale = false;
        }
        self.largest
    }
}

/// Whether the segment `o + t·d`, `t ∈ [0, 1]` (cell units) certainly crosses the open
/// interior of `block`: it meets the block shrunk by [`WALK_MARGIN`] in a piece of
/// positive length (so at least `2·WALK_MARGIN` long inside the block).
#[inline]
fn crosses_block((ou, ov): (f64, f64), (du, dv): (f64, f64), block: &Block) -> bool {
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    for (o, d, a, b) in [(ou, du, block.x0, block.x1), (ov, dv, block.y0, block.y1)] {
        let (min, max) = (a + WALK_MARGIN, b - WALK_MARGIN);
        if d == 0.0 {
            if !(min < o && o < max) {
                return false;
            }
        } else {
            let (t0, t1) = ((min - o) / d, (max - o) / d);
            let (t0, t1) = if t0 < t1 { (t0, t1) } else { (t1, t0) };
            lo = lo.max(t0);
            hi = hi.min(t1);
        }
    }
    hi - lo > WALK_GAP
}

/// Whether direction `d` lies beyond the first edge `from` of a wedge (clockwise of it) by
/// a margin of [`WEDGE_MARGIN`] relative to its 1-norm.
fn past_first_edge(from: Vec2, d: Vec2) -> bool {
    from.x * d.y - from.y * d.x < -WEDGE_MARGIN * (d.x.abs() + d.y.abs())
}

/// Whether direction `d` lies beyond the second edge `to` of a wedge (counter-clockwise of
/// it) by a margin of [`WEDGE_MARGIN`] relative to its 1-norm.
fn past_second_edge(to: Vec2, d: Vec2) -> bool {
    d.x * to.y - d.y * to.x < -WEDGE_MARGIN * (d.x.abs() + d.y.abs())
}

/// Whether the box with corner offsets `corners` (from the scan's point) lies wholly
/// outside the wedge from `from` counter-clockwise to `to`: all four beyond one edge, by
/// the margin of [`Blockers::hide_outside`].
pub(super) fn box_outside_wedge((from, to): (Vec2, Vec2), corners: &[Vec2; 4]) -> bool {
    corners.iter().all(|&d| past_first_edge(from, d))
        || corners.iter().all(|&d| past_second_edge(to, d))
}
