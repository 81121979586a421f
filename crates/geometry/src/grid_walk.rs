//! Queries of a raster map answered by walking its grid cells instead of the BVH: the
//! inside length of a short segment and the interior test of a point.

use crate::grid::OccupancyGrid;
use crate::pieces::Bounds;
use crate::prim::clip_box;
use crate::Point;

/// Segments spanning at most this many cells (|dx| + |dy| in cells) get their inside length
/// from a walk over the grid's cells ([`grid_inside_length`]) rather than the BVH: the
/// planner's short segments cost a few cell steps instead of a tree traversal.
pub(crate) const GRID_WALK_MAX_CELLS: f64 = 96.0;

/// Inside length of `ab` on a raster grid, by walking the cells it crosses (Amanatides &
/// Woo, "A fast voxel traversal algorithm for ray tracing", 1987): the parameter intervals
/// between consecutive grid-line crossings each lie in one cell, which counts when it is an
/// obstacle. A segment lying on a grid line counts where both cells beside it are obstacles
/// (the open edge they share is interior). Agrees with the BVH query (tested against the
/// pixel reference).
pub(crate) fn grid_inside_length(g: &OccupancyGrid, bounds: Bounds, a: Point, b: Point) -> f64 {
    let d = b - a;
    let Some((t0, t1)) = clip_box(a, d, bounds.min, bounds.max, false) else {
        return 0.0;
    };
    let len = d.norm();
    let (ox, oy, res) = (g.origin()[0], g.origin()[1], g.resolution());
    let wx = |c: i64| g.world_x(c);
    let wy = |c: i64| g.world_y(c);
    // On a grid line: only shared edges count.
    if d.y == 0.0 {
        let (cy, on) = locate(a.y, oy, res, wy);
        if on {
            return along_grid_line(a.x, b.x, ox, res, wx, |c| g.occ(c, cy) && g.occ(c, cy - 1));
        }
    }
    if d.x == 0.0 {
        let (cx, on) = locate(a.x, ox, res, wx);
        if on {
            return along_grid_line(a.y, b.y, oy, res, wy, |c| g.occ(cx, c) && g.occ(cx - 1, c));
        }
    }
    // The next crossing parameter of the vertical (x) and horizontal (y) grid lines.
    let at = |t: f64| a + d * t;
    let p0 = at(t0);
    let (mut cx, _) = locate(p0.x, ox, res, wx);
    let (mut cy, _) = locate(p0.y, oy, res, wy);
    let step_x: i64 = if d.x > 0.0 { 1 } else { -1 };
    let step_y: i64 = if d.y > 0.0 { 1 } else { -1 };
    let next_x = |cx: i64| next_crossing(a.x, d.x, cx, wx);
    let next_y = |cy: i64| next_crossing(a.y, d.y, cy, wy);
    // A start exactly on a line the segment moves back across belongs to the cell behind it.
    if d.x < 0.0 && wx(cx) == p0.x {
        cx -= 1;
    }
    if d.y < 0.0 && wy(cy) == p0.y {
        cy -= 1;
    }
    let (mut tx, mut ty) = (next_x(cx), next_y(cy));
    let mut t = t0;
    let mut inside = 0.0;
    while t < t1 {
        let te = tx.min(ty).min(t1);
        if te > t && g.occ(cx, cy) {
            inside += te - t;
        }
        t = te;
        if t >= t1 {
            break;
        }
        // The lines crossed at `t` (both at a grid vertex: a diagonal step).
        let (sx, sy) = (tx <= t, ty <= t);
        if sx {
            cx += step_x;
            tx = next_x(cx);
        }
        if sy {
            cy += step_y;
            ty = next_y(cy);
        }
        if !(sx || sy) {
            break;
        }
    }
    inside * len
}

/// The length of the span from `from` to `to` on one axis (`origin`, `res` and `line` as
/// for [`locate`]) that lies on open edges shared by two obstacle cells: `shared(c)` says
/// whether the edge of cell `c` on the grid line the span runs along is one.
fn along_grid_line(
    from: f64,
    to: f64,
    origin: f64,
    res: f64,
    line: impl Fn(i64) -> f64,
    shared: impl Fn(i64) -> bool,
) -> f64 {
    let (lo, hi) = (from.min(to), from.max(to));
    let (mut c, _) = locate(lo, origin, res, &line);
    let mut sum = 0.0;
    while line(c) < hi {
        if shared(c) {
            sum += (hi.min(line(c + 1)) - lo.max(line(c))).max(0.0);
        }
        c += 1;
    }
    sum
}

/// The parameter `t` at which `a + d t` (one coordinate of the segment) leaves cell `c`
/// across the next grid line of that axis (`line` as for [`locate`]); infinity when `d`
/// is 0.
fn next_crossing(a: f64, d: f64, c: i64, line: impl Fn(i64) -> f64) -> f64 {
    if d == 0.0 {
        f64::INFINITY
    } else {
        let next = if d > 0.0 { line(c + 1) } else { line(c) };
        (next - a) / d
    }
}

/// Locates `v` between grid lines: returns the cell index `c` with `line(c) <= v < line(c+1)`
/// and whether `v == line(c)` exactly, using the same world coordinates as the pieces.
fn locate(v: f64, origin: f64, res: f64, line: impl Fn(i64) -> f64) -> (i64, bool) {
    // Truncation is within one of the cell (the floor would be too, after rounding, and
    // costs a library call where the processor has no rounding instruction): the loops
    // settle it against the lines themselves.
    let mut c = ((v - origin) / res) as i64;
    while line(c) > v {
        c -= 1;
    }
    while line(c + 1) <= v {
        c += 1;
    }
    (c, line(c) == v)
}

/// Interior test against a grid: open cells, open shared edges, interior vertices, pinches.
pub(crate) fn grid_point_interior(g: &OccupancyGrid, p: Point) -> bool {
    let b_max = g.world(g.width() as i64, g.height() as i64);
    let b_min = g.world(0, 0);
    if p.x < b_min.x || p.y < b_min.y || p.x > b_max.x || p.y > b_max.y {
        return false;
    }
    let (cx, on_x) = locate(p.x, g.origin()[0], g.resolution(), |c| g.world_x(c));
    let (cy, on_y) = locate(p.y, g.origin()[1], g.resolution(), |c| g.world_y(c));
    match (on_x, on_y) {
        (false, false) => g.occ(cx, cy),
        (true, false) => g.occ(cx - 1, cy) && g.occ(cx, cy),
        (false, true) => g.occ(cx, cy - 1) && g.occ(cx, cy),
        (true, true) => {
            (g.occ(cx, cy) && g.occ(cx - 1, cy) && g.occ(cx - 1, cy - 1) && g.occ(cx, cy - 1))
                || g.is_pinch(cx, cy)
        }
    }
}
