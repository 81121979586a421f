//! The last step of either decomposition: pieces cleaned of repeated and collinear
//! vertices, checked strictly convex, and checked to cover the polygon's area.

use crate::polygon::{cross, dedup_ring, ring_area};
use crate::Point;

/// Removes collinear and repeated vertices from a convex CCW ring.
fn clean_convex(mut r: Vec<Point>) -> Vec<Point> {
    r = dedup_ring(&r);
    let mut changed = true;
    while changed && r.len() > 3 {
        changed = false;
        let n = r.len();
        for k in 0..n {
            if cross(r[(k + n - 1) % n], r[k], r[(k + 1) % n]) == 0.0 {
                r.remove(k);
                changed = true;
                break;
            }
        }
    }
    r
}

/// The pieces without repeated or collinear vertices, if each is strictly convex.
pub(super) fn convex_pieces(pieces: Vec<Vec<Point>>) -> Option<Vec<Vec<Point>>> {
    pieces
        .into_iter()
        .map(|p| {
            let pts = clean_convex(p);
            let n = pts.len();
            let convex =
                n >= 3 && (0..n).all(|k| cross(pts[k], pts[(k + 1) % n], pts[(k + 2) % n]) > 0.0);
            convex.then_some(pts)
        })
        .collect()
}

/// Whether the pieces' total area is the polygon's (even-odd) area.
pub(super) fn covers(pieces: &[Vec<Point>], expected: f64) -> bool {
    let got: f64 = pieces.iter().map(|p| ring_area(p)).sum();
    !pieces.is_empty() && got.is_finite() && (got - expected).abs() <= 1e-9 * expected.abs()
}
