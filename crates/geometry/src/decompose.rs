//! Convex decomposition of obstacles into pieces with disjoint interiors, plus the *seams*
//! (the open edges shared by two pieces, which lie inside the obstacles though inside no
//! piece's interior).
//!
//! * Rasters: maximal horizontal runs of obstacle cells, merged vertically while identical,
//!   give axis-aligned rectangles. Seams are the horizontal lines between two stacked
//!   rectangles where both sides are obstacle.
//! * Polygons: ear-clipping triangulation (holes bridged to the exterior), merged into convex
//!   pieces with parry's Hertel–Mehlhorn; seams are the diagonals that remain.

use std::collections::HashMap;

use crate::error::MapError;
use crate::grid::OccupancyGrid;
use crate::polygon::{ring_area, Polygon};
use crate::Point;

/// An axis-aligned rectangle of grid cells `[x0, x1) × [y0, y1)`, bottom-up cell units.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct CellRect {
    pub x0: i64,
    pub x1: i64,
    pub y0: i64,
    pub y1: i64,
}

/// Decomposes a grid's obstacles into maximal-run rectangles; also returns the seams as
/// open horizontal segments `(y, x0, x1)` in grid units.
pub(crate) fn raster_rects(g: &OccupancyGrid) -> (Vec<CellRect>, Vec<(i64, i64, i64)>) {
    let (w, h) = (g.width() as i64, g.height() as i64);
    let mut rects = Vec::new();
    let mut seams = Vec::new();
    // Active rectangles: (x0, x1, y0), sorted by x0.
    let mut active: Vec<(i64, i64, i64)> = Vec::new();
    let mut next: Vec<(i64, i64, i64)> = Vec::new();
    let mut runs: Vec<(i64, i64)> = Vec::new();
    let mut close = |x0: i64, x1: i64, y0: i64, y1: i64, rects: &mut Vec<CellRect>| {
        rects.push(CellRect { x0, x1, y0, y1 });
        if y1 < h {
            // Seams on the top line: columns where the row above is obstacle too.
            let mut c = x0;
            while c < x1 {
                if g.occ(c, y1) {
                    let s = c;
                    while c < x1 && g.occ(c, y1) {
                        c += 1;
                    }
                    seams.push((y1, s, c));
                } else {
                    c += 1;
                }
            }
        }
    };
    for cy in 0..=h {
        runs.clear();
        if cy < h {
            let mut c = 0;
            while c < w {
                if g.occ(c, cy) {
                    let s = c;
                    while c < w && g.occ(c, cy) {
                        c += 1;
                    }
                    runs.push((s, c));
                } else {
                    c += 1;
                }
            }
        }
        next.clear();
        let (mut i, mut j) = (0, 0);
        while i < active.len() || j < runs.len() {
            if i < active.len() && j < runs.len() {
                let (a0, a1, ay) = active[i];
                let (r0, r1) = runs[j];
                if (a0, a1) == (r0, r1) {
                    next.push((a0, a1, ay));
                    i += 1;
                    j += 1;
                } else if a0 < r0 || (a0 == r0 && a1 < r1) {
                    close(a0, a1, ay, cy, &mut rects);
                    i += 1;
                } else {
                    next.push((r0, r1, cy));
                    j += 1;
                }
            } else if i < active.len() {
                let (a0, a1, ay) = active[i];
                close(a0, a1, ay, cy, &mut rects);
                i += 1;
            } else {
                let (r0, r1) = runs[j];
                next.push((r0, r1, cy));
                j += 1;
            }
        }
        std::mem::swap(&mut active, &mut next);
    }
    (rects, seams)
}

/// Convex pieces (counter-clockwise vertex lists) and seams of a set of polygons.
pub(crate) struct PolygonPieces {
    /// Convex pieces, counter-clockwise, without repeated or collinear vertices.
    pub pieces: Vec<Vec<Point>>,
    /// Open segments shared by two pieces.
    pub seams: Vec<[Point; 2]>,
}

fn cross(o: Point, a: Point, b: Point) -> f64 {
    (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x)
}

/// Removes repeated consecutive vertices (including a closing repeat of the first).
fn dedup_ring(r: &[Point]) -> Vec<Point> {
    let mut out: Vec<Point> = Vec::with_capacity(r.len());
    for &p in r {
        if out.last() != Some(&p) {
            out.push(p);
        }
    }
    while out.len() > 1 && out.first() == out.last() {
        out.pop();
    }
    out
}

/// Whether segments `p1p2` and `q1q2` intersect anywhere other than at shared endpoints.
fn segments_conflict(p1: Point, p2: Point, q1: Point, q2: Point) -> bool {
    let shared = |a: Point| a == q1 || a == q2;
    let d1 = cross(q1, q2, p1);
    let d2 = cross(q1, q2, p2);
    let d3 = cross(p1, p2, q1);
    let d4 = cross(p1, p2, q2);
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    let on = |a: Point, b: Point, p: Point| {
        cross(a, b, p) == 0.0
            && p.x >= a.x.min(b.x)
            && p.x <= a.x.max(b.x)
            && p.y >= a.y.min(b.y)
            && p.y <= a.y.max(b.y)
    };
    (on(q1, q2, p1) && !shared(p1))
        || (on(q1, q2, p2) && !shared(p2))
        || (on(p1, p2, q1) && q1 != p1 && q1 != p2)
        || (on(p1, p2, q2) && q2 != p1 && q2 != p2)
}

/// Even-odd point-in-ring test (boundary points may go either way).
fn in_ring(ring: &[Point], p: Point) -> bool {
    let mut inside = false;
    let n = ring.len();
    for i in 0..n {
        let (a, b) = (ring[i], ring[(i + 1) % n]);
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y) {
            inside = !inside;
        }
    }
    inside
}

/// Splits a ring that touches itself at repeated vertices into simple loops.
fn split_at_repeats(ring: Vec<Point>) -> Vec<Vec<Point>> {
    let mut out = Vec::new();
    let mut stack: Vec<Point> = Vec::with_capacity(ring.len());
    for p in ring {
        if let Some(j) = stack.iter().position(|&q| q == p) {
            // Close the loop stack[j..] (it starts and ends at p).
            let lobe: Vec<Point> = stack.drain(j..).collect();
            if lobe.len() >= 3 {
                out.push(lobe);
            }
        }
        stack.push(p);
    }
    if stack.len() >= 3 {
        out.push(stack);
    }
    out
}

/// Joins the holes to the exterior with bridges, giving one weakly simple CCW ring.
fn bridge_holes(ext: Vec<Point>, mut holes: Vec<Vec<Point>>) -> Option<Vec<Point>> {
    holes.sort_by(|a, b| {
        let ma = a.iter().map(|p| p.x).fold(f64::MIN, f64::max);
        let mb = b.iter().map(|p| p.x).fold(f64::MIN, f64::max);
        mb.total_cmp(&ma)
    });
    let mut merged = ext;
    for (k, hole) in holes.iter().enumerate() {
        let m = (0..hole.len()).max_by(|&i, &j| {
            hole[i]
                .x
                .total_cmp(&hole[j].x)
                .then(hole[j].y.total_cmp(&hole[i].y))
        })?;
        let mp = hole[m];
        let mut cands: Vec<usize> = (0..merged.len()).collect();
        cands.sort_by(|&i, &j| {
            (merged[i] - mp)
                .norm_squared()
                .total_cmp(&(merged[j] - mp).norm_squared())
        });
        let rest = &holes[k..];
        let ok = |p: Point| {
            let edges_ok = |r: &[Point]| {
                (0..r.len()).all(|i| !segments_conflict(mp, p, r[i], r[(i + 1) % r.len()]))
            };
            if !edges_ok(&merged) || !rest.iter().all(|h| edges_ok(h)) {
                return false;
            }
            let mid = Point::new(0.5 * (mp.x + p.x), 0.5 * (mp.y + p.y));
            in_ring(&merged, mid) && !rest.iter().any(|h| in_ring(h, mid))
        };
        let pi = *cands.iter().find(|&&i| ok(merged[i]))?;
        let mut out = Vec::with_capacity(merged.len() + hole.len() + 2);
        out.extend_from_slice(&merged[..=pi]);
        out.extend((0..=hole.len()).map(|t| hole[(m + t) % hole.len()]));
        out.extend_from_slice(&merged[pi..]);
        merged = out;
    }
    Some(merged)
}

/// Whether the direction from `v` to `p` lies inside (or along the sides of) the interior angle at `v`
/// of a CCW ring `prev → v → next` (O'Rourke's in-cone test).
fn in_cone(prev: Point, v: Point, next: Point, p: Point) -> bool {
    if cross(v, next, prev) >= 0.0 {
        // Convex vertex.
        cross(v, p, prev) >= 0.0 && cross(p, v, next) >= 0.0
    } else {
        !(cross(v, p, next) > 0.0 && cross(p, v, prev) > 0.0)
    }
}

/// Ear-clipping triangulation of a weakly simple CCW ring; triangles as vertex indices.
fn ear_clip(ring: &[Point]) -> Option<Vec<[usize; 3]>> {
    let mut idx: Vec<usize> = (0..ring.len()).collect();
    let mut tris = Vec::with_capacity(ring.len());
    while idx.len() > 3 {
        let n = idx.len();
        let mut clipped = false;
        for k in 0..n {
            let (ia, ib, ic) = (idx[(k + n - 1) % n], idx[k], idx[(k + 1) % n]);
            let (a, b, c) = (ring[ia], ring[ib], ring[ic]);
            if cross(a, b, c) <= 0.0 {
                continue;
            }
            // The diagonal a–c must leave a and c into the polygon (matters where the ring
            // touches itself, e.g. at pinch vertices and bridges).
            let a0 = ring[idx[(k + n - 2) % n]];
            let c1 = ring[idx[(k + 2) % n]];
            if !in_cone(a0, a, b, c) || !in_cone(b, c, c1, a) {
                continue;
            }
            let blocked = idx.iter().any(|&j| {
                let p = ring[j];
                if p == a || p == b || p == c {
                    return false;
                }
                cross(a, b, p) >= 0.0 && cross(b, c, p) >= 0.0 && cross(c, a, p) >= 0.0
            });
            if !blocked {
                tris.push([ia, ib, ic]);
                idx.remove(k);
                clipped = true;
                break;
            }
        }
        if !clipped {
            // Drop one degenerate (collinear) vertex if there is one, else give up.
            let k = (0..n).find(|&k| {
                let (a, b, c) = (
                    ring[idx[(k + n - 1) % n]],
                    ring[idx[k]],
                    ring[idx[(k + 1) % n]],
                );
                cross(a, b, c) == 0.0
            })?;
            idx.remove(k);
        }
    }
    if idx.len() == 3 && cross(ring[idx[0]], ring[idx[1]], ring[idx[2]]) > 0.0 {
        tris.push([idx[0], idx[1], idx[2]]);
    }
    Some(tris)
}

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

/// Validates polygons and decomposes them into convex pieces and seams.
pub(crate) fn polygon_pieces(polys: &[Polygon]) -> Result<PolygonPieces, MapError> {
    let mut pieces = Vec::new();
    let mut seams = Vec::new();
    for (index, poly) in polys.iter().enumerate() {
        let bad = |reason: &str| MapError::BadPolygon {
            index,
            reason: reason.to_string(),
        };
        let rings = std::iter::once(&poly.exterior).chain(poly.holes.iter());
        for r in rings {
            if r.iter().any(|p| !p.x.is_finite() || !p.y.is_finite()) {
                return Err(bad("a coordinate is not a finite number"));
            }
            if dedup_ring(r).len() < 3 {
                return Err(bad("a ring needs at least 3 distinct vertices"));
            }
            if ring_area(r) == 0.0 {
                return Err(bad("a ring has zero area"));
            }
        }
        let mut ext = dedup_ring(&poly.exterior);
        if ring_area(&ext) < 0.0 {
            ext.reverse();
        }
        let holes: Vec<Vec<Point>> = poly
            .holes
            .iter()
            .map(|h| {
                let mut h = dedup_ring(h);
                if ring_area(&h) > 0.0 {
                    h.reverse();
                }
                h
            })
            .collect();
        // Split self-touching rings into simple loops; give each hole loop to the exterior
        // loop that contains it.
        let exts: Vec<Vec<Point>> = split_at_repeats(ext)
            .into_iter()
            .filter(|r| ring_area(r) > 0.0)
            .collect();
        let hole_loops: Vec<Vec<Point>> = holes
            .into_iter()
            .flat_map(split_at_repeats)
            .filter(|r| ring_area(r) < 0.0)
            .collect();
        let mut owned: Vec<Vec<Vec<Point>>> = vec![Vec::new(); exts.len()];
        for h in hole_loops {
            let probe = Point::new(
                h.iter().map(|p| p.x).sum::<f64>() / h.len() as f64,
                h.iter().map(|p| p.y).sum::<f64>() / h.len() as f64,
            );
            let inside_hole = in_ring(&h, probe);
            let owner = exts.iter().position(|e| {
                h.iter().any(|&p| !e.contains(&p) && in_ring(e, p))
                    || (inside_hole && in_ring(e, probe))
            });
            if let Some(o) = owner {
                owned[o].push(h);
            }
        }
        for (ext, holes) in exts.into_iter().zip(owned) {
            let ring = bridge_holes(ext, holes).ok_or(MapError::Decomposition { index })?;
            let tris = ear_clip(&ring).ok_or(MapError::Decomposition { index })?;
            // Share indices between vertices with equal coordinates (bridge duplicates).
            let mut ids: HashMap<(u64, u64), u32> = HashMap::new();
            let mut verts: Vec<Point> = Vec::new();
            let mut id_of = |p: Point| {
                *ids.entry((p.x.to_bits(), p.y.to_bits()))
                    .or_insert_with(|| {
                        verts.push(p);
                        (verts.len() - 1) as u32
                    })
            };
            let tri_ids: Vec<[u32; 3]> = tris
                .iter()
                .map(|t| [id_of(ring[t[0]]), id_of(ring[t[1]]), id_of(ring[t[2]])])
                .collect();
            let merged = parry2d_f64::transformation::hertel_mehlhorn_idx(&verts, &tri_ids);
            // Edges used by two pieces (in opposite directions) are seams.
            let mut edges: HashMap<(u32, u32), usize> = HashMap::new();
            for piece in &merged {
                for i in 0..piece.len() {
                    let (u, v) = (piece[i], piece[(i + 1) % piece.len()]);
                    *edges.entry((u.min(v), u.max(v))).or_default() += 1;
                }
            }
            for (&(u, v), &count) in &edges {
                if count >= 2 {
                    seams.push([verts[u as usize], verts[v as usize]]);
                }
            }
            for piece in merged {
                let pts: Vec<Point> = piece.iter().map(|&i| verts[i as usize]).collect();
                let pts = clean_convex(pts);
                let n = pts.len();
                let convex = n >= 3
                    && (0..n).all(|k| cross(pts[k], pts[(k + 1) % n], pts[(k + 2) % n]) > 0.0);
                if !convex {
                    return Err(MapError::Decomposition { index });
                }
                pieces.push(pts);
            }
        }
    }
    seams.sort_by(|a, b| {
        (a[0].x, a[0].y, a[1].x, a[1].y)
            .partial_cmp(&(b[0].x, b[0].y, b[1].x, b[1].y))
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    Ok(PolygonPieces { pieces, seams })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn self_touching_ring_is_split() {
        // Two unit squares touching at (1, 1), traced as one ring.
        let r: Vec<Point> = [
            (0.0, 0.0),
            (1.0, 0.0),
            (1.0, 1.0),
            (2.0, 1.0),
            (2.0, 2.0),
            (1.0, 2.0),
            (1.0, 1.0),
            (0.0, 1.0),
        ]
        .iter()
        .map(|&(x, y)| Point::new(x, y))
        .collect();
        let loops = split_at_repeats(r);
        assert_eq!(loops.len(), 2);
        assert!(loops.iter().all(|l| ring_area(l) == 1.0));
    }
}
