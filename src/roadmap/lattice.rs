//! The exact test of a segment between two grid vertices of a raster map: whether it has
//! positive length inside the obstacle pixels, in integer arithmetic.

use imoabc_geometry::Point;

use super::raster::Raster;

/// The largest width or height (cells) up to which [`Raster::lattice`] gives grid vertices:
/// a segment between grid vertices that enters the obstacles then does so by at least
/// `res / 500 000` (see [`VisibilityGraph::visible_from`](super::VisibilityGraph::visible_from)),
/// far above the lists' tolerance on the inside length on every map the raster tests are
/// trusted on.
const LATTICE_CELLS: i64 = 500_000;

impl Raster<'_> {
    /// The grid vertex (column and row of the vertex, from the bottom-left) that is exactly
    /// the world point `p`, if any (and the map is at most [`LATTICE_CELLS`] a side).
    pub(super) fn lattice(&self, p: Point) -> Option<(i64, i64)> {
        if self.width.max(self.height) > LATTICE_CELLS {
            return None;
        }
        let (u, v) = self.cell(p);
        if !(u.is_finite() && v.is_finite()) {
            return None;
        }
        let (x, y) = (u.round() as i64, v.round() as i64);
        let inside = (0..=self.width).contains(&x) && (0..=self.height).contains(&y);
        (inside && self.grid.world(x, y) == p).then_some((x, y))
    }

    /// The first obstacle pixel, walking from grid vertex `a` to grid vertex `b`, in which
    /// the segment `ab` has positive length, or `None` when its length inside the obstacle
    /// pixels is zero. Along a grid line that is a unit edge with an obstacle pixel on both
    /// sides, where outside the box counts as one (as the geometry crate's inside length
    /// counts it: the box's edge is a wall); elsewhere a pixel whose open interior the
    /// segment meets. Exact: the pixels are found with integer arithmetic.
    pub(super) fn lattice_blocker(&self, a: (i64, i64), b: (i64, i64)) -> Option<(i64, i64)> {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        // The unit steps from `from` towards `to`: the cells (or edges) between them, each
        // by its lower coordinate, nearest `from` first.
        let steps = |from: i64, to: i64| {
            let (n, back) = ((to - from).abs(), to < from);
            (0..n).map(move |k| if back { from - 1 - k } else { from + k })
        };
        // Along a grid line: a unit edge between two pixels that are each an obstacle or
        // outside the box (the box's edge is a wall); the obstacle pixel is reported.
        let wall = |x: i64, y: i64| {
            !(0..self.width).contains(&x) || !(0..self.height).contains(&y) || self.occ(x, y)
        };
        let pick = |p: (i64, i64), q: (i64, i64)| if self.occ(p.0, p.1) { p } else { q };
        if dx == 0 {
            let x = a.0;
            return steps(a.1, b.1)
                .find_map(|y| (wall(x - 1, y) && wall(x, y)).then(|| pick((x - 1, y), (x, y))));
        }
        if dy == 0 {
            let y = a.1;
            return steps(a.0, b.0)
                .find_map(|x| (wall(x, y - 1) && wall(x, y)).then(|| pick((x, y - 1), (x, y))));
        }
        // Column by column: in the strip [x, x + 1] the segment spans the open interval of
        // y between its values at the strip's sides, num / dx with dx > 0 after the swap of
        // signs below; a row k meets it when k < hi and k + 1 > lo.
        let (sx, den) = if dx > 0 { (1, dx) } else { (-1, -dx) };
        let num_at = |x: i64| a.1 * den + (x - a.0) * sx * dy;
        for x in steps(a.0, b.0) {
            let (n0, n1) = (num_at(x), num_at(x + 1));
            let (lo, hi) = (n0.min(n1), n0.max(n1));
            let first = lo.div_euclid(den);
            let last = -((-hi).div_euclid(den)) - 1;
            let found = if dy > 0 {
                (first..=last).find(|&k| self.occ(x, k))
            } else {
                (first..=last).rev().find(|&k| self.occ(x, k))
            };
            if let Some(k) = found {
                return Some((x, k));
            }
        }
        None
    }
}
