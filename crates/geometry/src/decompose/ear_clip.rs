//! Convex pieces by ear clipping: holes bridged to their loop, the weakly simple ring
//! triangulated, the triangles merged by parry's Hertel–Mehlhorn; the diagonals that remain
//! are the seams.

use std::collections::HashMap;

use super::convex::{convex_pieces, covers};
use super::loops::in_ring;
use crate::polygon::{cross, dedup_ring, edges_meet, ring_area};
use crate::Point;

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

/// Convex pieces and seams of one polygon's filled loops by bridging and ear clipping, or
/// `None` where that fails or does not cover the polygon's area exactly.
#[allow(clippy::type_complexity)]
pub(super) fn ear_clip_pieces(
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
