//! Convex pieces by slabs: the trapezoidal decomposition of a polygon's rings under the
//! even-odd rule, for rings that touch at shared vertices.

use crate::Point;

/// Trapezoidal decomposition of a polygon's rings under the even-odd rule: the plane is cut
/// into vertical slabs at every vertex's x; in a slab the edges that span it are ordered by
/// height and paired, bottom to top, each pair bounding one trapezoid (a triangle where the
/// two edges meet at the slab's side). Rings may touch at shared vertices: no ear clipping,
/// no bridges, nothing to get wrong at a pinch. Also returns the seams: the parts of the
/// slab lines with obstacle on both sides. `None` if some slab has an odd number of edges
/// (rings that are not closed polygons).
#[allow(clippy::type_complexity)]
pub(super) fn slab_pieces(rings: &[Vec<Point>]) -> Option<(Vec<Vec<Point>>, Vec<[Point; 2]>)> {
    let mut edges: Vec<(Point, Point)> = Vec::new();
    let mut xs: Vec<f64> = Vec::new();
    for r in rings {
        for i in 0..r.len() {
            let (a, b) = (r[i], r[(i + 1) % r.len()]);
            xs.push(a.x);
            if a.x < b.x {
                edges.push((a, b));
            } else if b.x < a.x {
                edges.push((b, a));
            }
        }
    }
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    edges.sort_by(|e, f| e.0.x.total_cmp(&f.0.x));
    // y of edge `e` at `x` (exact at its ends).
    let at = |e: (Point, Point), x: f64| {
        let (a, b) = e;
        if x == a.x {
            a.y
        } else if x == b.x {
            b.y
        } else {
            a.y + (b.y - a.y) * ((x - a.x) / (b.x - a.x))
        }
    };
    let mut pieces = Vec::new();
    let mut seams = Vec::new();
    let mut active: Vec<usize> = Vec::new();
    let mut next = 0;
    let mut prev_right: Vec<(f64, f64)> = Vec::new();
    let mut prev_x = f64::NAN;
    for k in 0..xs.len().saturating_sub(1) {
        let (x0, x1) = (xs[k], xs[k + 1]);
        active.retain(|&e| edges[e].1.x > x0);
        while next < edges.len() && edges[next].0.x <= x0 {
            if edges[next].1.x > x0 {
                active.push(next);
            }
            next += 1;
        }
        if active.len() % 2 != 0 {
            return None;
        }
        let xm = 0.5 * (x0 + x1);
        let mut order: Vec<(f64, usize)> = active.iter().map(|&e| (at(edges[e], xm), e)).collect();
        order.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut left = Vec::with_capacity(order.len() / 2);
        let mut right = Vec::with_capacity(order.len() / 2);
        for pair in order.chunks_exact(2) {
            let (lo, hi) = (edges[pair[0].1], edges[pair[1].1]);
            let (l0, l1, h0, h1) = (at(lo, x0), at(lo, x1), at(hi, x0), at(hi, x1));
            pieces.push(vec![
                Point::new(x0, l0),
                Point::new(x1, l1),
                Point::new(x1, h1),
                Point::new(x0, h0),
            ]);
            left.push((l0, h0));
            right.push((l1, h1));
        }
        // Seams on the line x0: obstacle on its left (previous slab) and on its right.
        if prev_x == x0 {
            let (mut i, mut j) = (0, 0);
            while i < prev_right.len() && j < left.len() {
                let (a0, a1) = prev_right[i];
                let (b0, b1) = left[j];
                let (lo, hi) = (a0.max(b0), a1.min(b1));
                if hi > lo {
                    seams.push([Point::new(x0, lo), Point::new(x0, hi)]);
                }
                if a1 < b1 {
                    i += 1;
                } else {
                    j += 1;
                }
            }
        }
        prev_right = right;
        prev_x = x1;
    }
    Some((pieces, seams))
}
