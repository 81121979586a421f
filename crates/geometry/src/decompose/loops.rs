//! The even-odd loops of a polygon: its rings split at repeated vertices into simple
//! loops, each filled loop with the holes inside it.

use parry2d_f64::bounding_volume::Aabb;
use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy};

use crate::error::MapError;
use crate::polygon::{dedup_ring, ring_area, ring_name, Polygon};
use crate::Point;

/// Even-odd point-in-ring test (boundary points may go either way).
pub(super) fn in_ring(ring: &[Point], p: Point) -> bool {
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
pub(super) fn even_odd_loops(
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
