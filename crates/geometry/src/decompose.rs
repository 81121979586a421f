//! Convex decomposition of obstacles into pieces with disjoint interiors, plus the *seams*
//! (the open edges shared by two pieces, which lie inside the obstacles though inside no
//! piece's interior).
//!
//! * Rasters: maximal horizontal runs of obstacle cells, merged vertically while identical,
//!   give axis-aligned rectangles. Seams are the horizontal lines between two stacked
//!   rectangles where both sides are obstacle.
//! * Polygons: validated (see [`crate::polygon`]), split into loops filled by the even-odd
//!   rule, ear-clipping triangulation (holes bridged to their loop), merged into convex
//!   pieces with parry's Hertel–Mehlhorn; seams are the diagonals that remain. The pieces
//!   of each polygon must add up to its area, and no polygon may lie inside another, or the
//!   map is refused: no obstacle is ever dropped silently.

use std::collections::HashMap;

use crate::error::MapError;
use crate::grid::OccupancyGrid;
use crate::polygon::{dedup_ring, edges_meet, ring_area, ring_name, validate_polygons, Polygon};
use crate::Point;
use parry2d_f64::bounding_volume::Aabb;
use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy};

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
        let (hn, len) = (hole.len(), merged.len());
        // A hole that touches its loop at a shared vertex is spliced in there (a zero-length
        // bridge), at the visit of that vertex whose interior angle holds the hole's edges.
        let shared = (0..hn).find_map(|t| {
            (0..len)
                .find(|&i| {
                    let (prev, v, next) = (
                        merged[(i + len - 1) % len],
                        merged[i],
                        merged[(i + 1) % len],
                    );
                    v == hole[t]
                        && in_cone(prev, v, next, hole[(t + 1) % hn])
                        && in_cone(prev, v, next, hole[(t + hn - 1) % hn])
                })
                .map(|i| (i, t))
        });
        let (pi, m) = match shared {
            Some(found) => found,
            None => {
                let m = (0..hn).max_by(|&i, &j| {
                    hole[i]
                        .x
                        .total_cmp(&hole[j].x)
                        .then(hole[j].y.total_cmp(&hole[i].y))
                })?;
                let mp = hole[m];
                let mut cands: Vec<usize> = (0..len).filter(|&i| merged[i] != mp).collect();
                cands.sort_by(|&i, &j| {
                    (merged[i] - mp)
                        .norm_squared()
                        .total_cmp(&(merged[j] - mp).norm_squared())
                });
                let rest = &holes[k..];
                let ok = |p: Point| {
                    let edges_ok = |r: &[Point]| {
                        (0..r.len())
                            .all(|i| edges_meet(mp, p, r[i], r[(i + 1) % r.len()]).is_none())
                    };
                    if !edges_ok(&merged) || !rest.iter().all(|h| edges_ok(h)) {
                        return false;
                    }
                    let mid = Point::new(0.5 * (mp.x + p.x), 0.5 * (mp.y + p.y));
                    in_ring(&merged, mid) && !rest.iter().any(|h| in_ring(h, mid))
                };
                (*cands.iter().find(|&&i| ok(merged[i]))?, m)
            }
        };
        let mut out = Vec::with_capacity(merged.len() + hole.len() + 2);
        out.extend_from_slice(&merged[..=pi]);
        out.extend((0..=hole.len()).map(|t| hole[(m + t) % hole.len()]));
        out.extend_from_slice(&merged[pi..]);
        merged = dedup_ring(&out);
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
    // The area still to cover. Where a hole touches its loop at several vertices, what is
    // left at the end can be a ring whose edges cancel in pairs (zero area): it is done then,
    // and no ear may take more than what is left.
    let total = ring_area(ring);
    let done = |left: f64| left <= 1e-12 * total;
    let mut left = total;
    while idx.len() > 3 && !done(left) {
        let n = idx.len();
        let mut clipped = false;
        for k in 0..n {
            let (ia, ib, ic) = (idx[(k + n - 1) % n], idx[k], idx[(k + 1) % n]);
            let (a, b, c) = (ring[ia], ring[ib], ring[ic]);
            let ear = cross(a, b, c);
            if ear <= 0.0 || 0.5 * ear > left + 1e-12 * total {
                continue;
            }
            // The diagonal a–c must leave a and c into the polygon (matters where the ring
            // touches itself, e.g. at pinch vertices and bridges).
            let a0 = ring[idx[(k + n - 2) % n]];
            let c1 = ring[idx[(k + 2) % n]];
            if !in_cone(a0, a, b, c) || !in_cone(b, c, c1, a) {
                continue;
            }
            let blocked = idx.iter().enumerate().any(|(t, &j)| {
                let p = ring[j];
                if j == ia || j == ib || j == ic {
                    return false;
                }
                if p == a || p == b || p == c {
                    // Another visit of a corner (a weakly simple ring touches itself
                    // there): it blocks the ear if one of its edges runs into the triangle.
                    let (u, v) = if p == a {
                        (b, c)
                    } else if p == b {
                        (c, a)
                    } else {
                        (a, b)
                    };
                    let into = |q: Point| cross(p, u, q) > 0.0 && cross(p, q, v) > 0.0;
                    return into(ring[idx[(t + n - 1) % n]]) || into(ring[idx[(t + 1) % n]]);
                }
                cross(a, b, p) >= 0.0 && cross(b, c, p) >= 0.0 && cross(c, a, p) >= 0.0
            });
            if !blocked {
                tris.push([ia, ib, ic]);
                left -= 0.5 * ear;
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
    if idx.len() == 3 && !done(left) && cross(ring[idx[0]], ring[idx[1]], ring[idx[2]]) > 0.0 {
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

/// One loop of a polygon's rings (a ring split at its repeated vertices), counter-clockwise.
struct Lobe {
    /// The loop, counter-clockwise.
    ring: Vec<Point>,
    /// Which ring of the polygon it comes from (0 = exterior, k = hole k − 1).
    source: usize,
    /// Its (positive) area.
    area: f64,
    /// Its bounding box.
    min: Point,
    max: Point,
}

/// The even-odd loops of one polygon: `(filled loops with their holes, expected area)`.
#[allow(clippy::type_complexity)]
fn even_odd_loops(
    index: usize,
    poly: &Polygon,
) -> Result<(Vec<(Vec<Point>, Vec<Vec<Point>>)>, f64), MapError> {
    let bad = |reason: String| MapError::BadPolygon { index, reason };
    let mut lobes: Vec<Lobe> = Vec::new();
    for (k, ring) in std::iter::once(&poly.exterior)
        .chain(poly.holes.iter())
        .enumerate()
    {
        for mut r in split_at_repeats(dedup_ring(ring)) {
            let a = ring_area(&r);
            if a == 0.0 || !a.is_finite() {
                return Err(bad(format!(
                    "a loop of its {} has zero area (a degenerate polygon)",
                    ring_name(k)
                )));
            }
            if a < 0.0 {
                r.reverse();
            }
            let (mut min, mut max) = (r[0], r[0]);
            for p in &r {
                min = min.inf(p);
                max = max.sup(p);
            }
            lobes.push(Lobe {
                ring: r,
                source: k,
                area: a.abs(),
                min,
                max,
            });
        }
    }
    // Depth of each loop: how many other loops contain it. Loops meet only at shared
    // vertices (validated), so the midpoint of any edge of a loop is strictly inside or
    // strictly outside every other loop.
    let bvh = Bvh::from_iter(
        BvhBuildStrategy::Binned,
        lobes
            .iter()
            .enumerate()
            .map(|(i, l)| (i, Aabb::new(l.min, l.max))),
    );
    let probe = |l: &Lobe| {
        Point::new(
            0.5 * (l.ring[0].x + l.ring[1].x),
            0.5 * (l.ring[0].y + l.ring[1].y),
        )
    };
    let containers: Vec<Vec<usize>> = lobes
        .iter()
        .enumerate()
        .map(|(i, l)| {
            let p = probe(l);
            let point_box = Aabb::new(p, p);
            let mut c: Vec<usize> = bvh
                .intersect_aabb(&point_box)
                .map(|j| j as usize)
                .filter(|&j| j != i && in_ring(&lobes[j].ring, p))
                .collect();
            c.sort_unstable();
            c
        })
        .collect();
    let depth: Vec<usize> = containers.iter().map(Vec::len).collect();
    for (i, l) in lobes.iter().enumerate() {
        if l.source > 0 && !containers[i].iter().any(|&j| lobes[j].source == 0) {
            return Err(bad(format!(
                "its {} is not inside its exterior",
                ring_name(l.source)
            )));
        }
    }
    let mut expected = 0.0;
    let mut holes_of: Vec<Vec<Vec<Point>>> = vec![Vec::new(); lobes.len()];
    for (i, l) in lobes.iter().enumerate() {
        if depth[i] % 2 == 0 {
            expected += l.area;
        } else {
            expected -= l.area;
            // The parent: the container one level up.
            let parent = containers[i]
                .iter()
                .copied()
                .find(|&j| depth[j] + 1 == depth[i])
                .ok_or(MapError::Decomposition { index })?;
            let mut h = l.ring.clone();
            h.reverse();
            holes_of[parent].push(h);
        }
    }
    let filled = lobes
        .into_iter()
        .zip(holes_of)
        .enumerate()
        .filter(|(i, _)| depth[*i] % 2 == 0)
        .map(|(_, (l, h))| (l.ring, h))
        .collect();
    Ok((filled, expected))
}

/// Trapezoidal decomposition of a polygon's rings under the even-odd rule: the plane is cut
/// into vertical slabs at every vertex's x; in a slab the edges that span it are ordered by
/// height and paired, bottom to top, each pair bounding one trapezoid (a triangle where the
/// two edges meet at the slab's side). Rings may touch at shared vertices: no ear clipping,
/// no bridges, nothing to get wrong at a pinch. Also returns the seams: the parts of the
/// slab lines with obstacle on both sides. `None` if some slab has an odd number of edges
/// (rings that are not closed polygons).
#[allow(clippy::type_complexity)]
fn slab_pieces(rings: &[Vec<Point>]) -> Option<(Vec<Vec<Point>>, Vec<[Point; 2]>)> {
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

/// Whether point `p` lies in the closed convex CCW polygon `piece`.
fn in_convex(piece: &[Point], p: Point) -> bool {
    let n = piece.len();
    (0..n).all(|k| cross(piece[k], piece[(k + 1) % n], p) >= 0.0)
}

/// Convex pieces and seams of one polygon's filled loops by bridging and ear clipping, or
/// `None` where that fails or does not cover the polygon's area exactly.
#[allow(clippy::type_complexity)]
fn ear_clip_pieces(
    filled: Vec<(Vec<Point>, Vec<Vec<Point>>)>,
    expected: f64,
) -> Option<(Vec<Vec<Point>>, Vec<[Point; 2]>)> {
    let mut pieces = Vec::new();
    let mut edges: HashMap<((u64, u64), (u64, u64)), (Point, Point, usize)> = HashMap::new();
    for (ext, holes) in filled {
        let ring = bridge_holes(ext, holes)?;
        let tris = ear_clip(&ring)?;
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
        for piece in &merged {
            for i in 0..piece.len() {
                let (p, q) = (
                    verts[piece[i] as usize],
                    verts[piece[(i + 1) % piece.len()] as usize],
                );
                let (kp, kq) = (
                    (p.x.to_bits(), p.y.to_bits()),
                    (q.x.to_bits(), q.y.to_bits()),
                );
                let key = if kp < kq { (kp, kq) } else { (kq, kp) };
                edges.entry(key).or_insert((p, q, 0)).2 += 1;
            }
        }
        for piece in merged {
            pieces.push(piece.iter().map(|&i| verts[i as usize]).collect());
        }
    }
    let seams = edges
        .into_values()
        .filter(|&(_, _, count)| count >= 2)
        .map(|(p, q, _)| [p, q])
        .collect();
    let pieces = convex_pieces(pieces)?;
    covers(&pieces, expected).then_some((pieces, seams))
}

/// The pieces without repeated or collinear vertices, if each is strictly convex.
fn convex_pieces(pieces: Vec<Vec<Point>>) -> Option<Vec<Vec<Point>>> {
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
fn covers(pieces: &[Vec<Point>], expected: f64) -> bool {
    let got: f64 = pieces.iter().map(|p| ring_area(p)).sum();
    !pieces.is_empty() && got.is_finite() && (got - expected).abs() <= 1e-9 * expected.abs()
}

/// Validates polygons (in a map whose box is `[min, max]`) and decomposes them into convex
/// pieces and seams.
///
/// A polygon whose rings touch themselves or each other at shared vertices (pinch points,
/// as traced outlines have) is cut into slabs ([`slab_pieces`]); any other is ear-clipped
/// (holes bridged, pieces merged by Hertel–Mehlhorn), falling back to slabs should that
/// fail. Either way the pieces must add up to the polygon's area, or the map is refused.
pub(crate) fn polygon_pieces(
    polys: &[Polygon],
    min: Point,
    max: Point,
) -> Result<PolygonPieces, MapError> {
    validate_polygons(polys, min, max)?;
    let mut pieces = Vec::new();
    let mut owner: Vec<usize> = Vec::new();
    let mut seams = Vec::new();
    for (index, poly) in polys.iter().enumerate() {
        let (filled, expected) = even_odd_loops(index, poly)?;
        let mut seen: std::collections::HashSet<(u64, u64)> = std::collections::HashSet::new();
        let touching = std::iter::once(&poly.exterior)
            .chain(poly.holes.iter())
            .flat_map(|r| dedup_ring(r))
            .any(|p| !seen.insert(((p.x + 0.0).to_bits(), (p.y + 0.0).to_bits())));
        let clipped = if touching {
            None
        } else {
            ear_clip_pieces(filled, expected)
        };
        let (poly_pieces, poly_seams) = match clipped {
            Some(found) => found,
            None => {
                let rings: Vec<Vec<Point>> = std::iter::once(&poly.exterior)
                    .chain(poly.holes.iter())
                    .map(|r| dedup_ring(r))
                    .collect();
                let (slab, slab_seams) =
                    slab_pieces(&rings).ok_or(MapError::Decomposition { index })?;
                let slab = convex_pieces(slab).ok_or(MapError::Decomposition { index })?;
                if !covers(&slab, expected) {
                    return Err(MapError::Decomposition { index });
                }
                (slab, slab_seams)
            }
        };
        owner.extend(std::iter::repeat_n(index, poly_pieces.len()));
        pieces.extend(poly_pieces);
        seams.extend(poly_seams);
    }
    check_disjoint(&pieces, &owner)?;
    seams.sort_by(|a, b| {
        (a[0].x, a[0].y, a[1].x, a[1].y)
            .partial_cmp(&(b[0].x, b[0].y, b[1].x, b[1].y))
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    Ok(PolygonPieces { pieces, seams })
}

/// No polygon lies inside another: the boundaries do not cross (validated), so a polygon
/// overlaps another exactly when a point inside one of its pieces lies in the other's pieces.
fn check_disjoint(pieces: &[Vec<Point>], owner: &[usize]) -> Result<(), MapError> {
    let bvh = Bvh::from_iter(
        BvhBuildStrategy::Binned,
        pieces.iter().enumerate().map(|(i, p)| {
            let (mut min, mut max) = (p[0], p[0]);
            for q in p {
                min = min.inf(q);
                max = max.sup(q);
            }
            (i, Aabb::new(min, max))
        }),
    );
    for (i, piece) in pieces.iter().enumerate() {
        if i > 0 && owner[i - 1] == owner[i] {
            continue; // one probe per polygon: its first piece's centroid
        }
        let n = piece.len() as f64;
        let c = Point::new(
            piece.iter().map(|p| p.x).sum::<f64>() / n,
            piece.iter().map(|p| p.y).sum::<f64>() / n,
        );
        let point_box = Aabb::new(c, c);
        if let Some(j) = bvh
            .intersect_aabb(&point_box)
            .map(|j| j as usize)
            .filter(|&j| owner[j] != owner[i] && in_convex(&pieces[j], c))
            .min()
        {
            let (a, b) = (owner[i].min(owner[j]), owner[i].max(owner[j]));
            return Err(MapError::PolygonsOverlap {
                first: a,
                second: b,
                reason: format!(
                    "polygon {} lies inside polygon {} (around {}); obstacles must be disjoint",
                    owner[i],
                    owner[j],
                    crate::polygon::pt(c.x, c.y)
                ),
            });
        }
    }
    Ok(())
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
