//! Obstacle polygons (exterior plus holes), the JSON map format, and the validation that
//! refuses polygons which cannot be obstacles (the rules are on [`Polygon`]).

use parry2d_f64::bounding_volume::Aabb;
use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy};
use serde::{Deserialize, Serialize};

use crate::error::MapError;
use crate::Point;

/// The largest absolute world coordinate accepted for polygon vertices, map origins and
/// map box corners: 1e15. Beyond it neighbouring `f64` values are more than 0.125 apart and
/// exact geometric predicates lose their meaning.
pub const MAX_COORDINATE: f64 = 1e15;

/// How far outside the map box a polygon vertex may lie, in multiples of the box's larger
/// side: 10 (so a 100 × 50 map accepts vertices in `[-1000, 1100] × [-1000, 1050]`).
pub const EXTENT_MARGIN: f64 = 10.0;

/// One obstacle: an exterior ring and any number of hole rings, in world coordinates.
///
/// Rings are implicitly closed (the last vertex connects to the first). Polygons made by
/// this crate have the exterior counter-clockwise and holes clockwise (y up).
///
/// # What a valid polygon map is
/// * At most [`MAX_POLYGONS`](crate::MAX_POLYGONS) polygons and
///   [`MAX_POLYGON_VERTICES`](crate::MAX_POLYGON_VERTICES) vertices over all rings.
/// * Every coordinate is finite, within ±[`MAX_COORDINATE`], and within the map box grown by
///   [`EXTENT_MARGIN`] times its larger side on every side (obstacles may stick out of the
///   map, but not by absurd amounts).
/// * Every ring has at least 3 distinct vertices (consecutive repeats and a closing repeat of
///   the first vertex are dropped) that do not all lie on one line.
/// * No two edges (of any rings, of any polygons) meet except at a vertex they share: no
///   crossing (a bow-tie), no vertex on another edge, no overlapping collinear edges. Rings
///   may touch themselves and each other at shared vertices (as traced outlines do at pinch
///   points).
/// * Inside one polygon the rings are filled by the **even-odd rule**: a ring that touches
///   itself is split at its repeated vertices into loops, and a loop inside an odd number of
///   other loops is a hole. Every hole lies inside the exterior; ring orientation does not
///   matter.
/// * Polygons are disjoint: none lies inside another (one may lie in another's hole).
///
/// Anything else is an error naming the polygon ([`MapError::BadPolygon`],
/// [`MapError::PolygonsOverlap`], [`MapError::TooLarge`]): a map never silently has fewer
/// obstacles than it was given.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Polygon {
    /// The outer boundary.
    pub exterior: Vec<Point>,
    /// The boundaries of the holes.
    pub holes: Vec<Vec<Point>>,
}

impl Polygon {
    /// Number of vertices over all rings.
    pub fn vertex_count(&self) -> usize {
        self.exterior.len() + self.holes.iter().map(Vec::len).sum::<usize>()
    }

    /// Area of the polygon (exterior minus holes), whatever the ring orientations.
    pub fn area(&self) -> f64 {
        ring_area(&self.exterior).abs() - self.holes.iter().map(|h| ring_area(h).abs()).sum::<f64>()
    }
}

/// Signed area of a closed ring (positive when counter-clockwise, y up).
pub fn ring_area(ring: &[Point]) -> f64 {
    let n = ring.len();
    let mut s = 0.0;
    for i in 0..n {
        let p = ring[i];
        let q = ring[(i + 1) % n];
        s += p.x * q.y - q.x * p.y;
    }
    0.5 * s
}

/// One obstacle in the JSON format: `{"exterior": [[x, y], ...], "holes": [[[x, y], ...], ...]}`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PolygonJson {
    /// The outer ring.
    pub exterior: Vec<[f64; 2]>,
    /// The hole rings (may be omitted in input).
    #[serde(default)]
    pub holes: Vec<Vec<[f64; 2]>>,
}

/// The JSON map format, both what `imoabc map --json` writes and what polygon maps are read from:
/// `{"width", "height", "resolution", "origin", "obstacles": [...]}`.
///
/// `width` and `height` are in cells; the map box is `origin + [0, width·resolution] ×
/// [0, height·resolution]`. Obstacle coordinates are world coordinates. On input,
/// `resolution` defaults to 1 and `origin` to `[0, 0]`; `obstacles` is required (`[]` for
/// a map without any), and an unknown key is an error that names it and the keys allowed,
/// so that no obstacle list under a misspelt key is lost.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapJson {
    /// Width in cells.
    pub width: f64,
    /// Height in cells.
    pub height: f64,
    /// World units per cell.
    #[serde(default = "one")]
    pub resolution: f64,
    /// World position of the bottom-left corner.
    #[serde(default)]
    pub origin: [f64; 2],
    /// The obstacles. Required on input: a map without obstacles says so with an empty list.
    pub obstacles: Vec<PolygonJson>,
}

fn one() -> f64 {
    1.0
}

fn ring_to_json(r: &[Point]) -> Vec<[f64; 2]> {
    r.iter().map(|p| [p.x, p.y]).collect()
}

fn ring_from_json(r: &[[f64; 2]]) -> Vec<Point> {
    r.iter().map(|p| Point::new(p[0], p[1])).collect()
}

impl From<&Polygon> for PolygonJson {
    fn from(p: &Polygon) -> Self {
        Self {
            exterior: ring_to_json(&p.exterior),
            holes: p.holes.iter().map(|h| ring_to_json(h)).collect(),
        }
    }
}

impl From<&PolygonJson> for Polygon {
    fn from(p: &PolygonJson) -> Self {
        Self {
            exterior: ring_from_json(&p.exterior),
            holes: p.holes.iter().map(|h| ring_from_json(h)).collect(),
        }
    }
}

/// Checks the polygon and vertex counts against the [limits](crate::limits) in force
/// ([`MAX_POLYGONS`](crate::MAX_POLYGONS) and
/// [`MAX_POLYGON_VERTICES`](crate::MAX_POLYGON_VERTICES) by default); `vertices` is the
/// total over all rings.
pub(crate) fn check_counts(polygons: usize, vertices: usize) -> Result<(), MapError> {
    let limits = crate::limits::current();
    for (got, limit, unit) in [
        (polygons, limits.max_polygons, "polygons"),
        (vertices, limits.max_polygon_vertices, "vertices"),
    ] {
        if got > limit {
            return Err(MapError::TooLarge {
                subject: "polygon map".to_string(),
                got: got as u64,
                unit,
                limit: limit as u64,
            });
        }
    }
    Ok(())
}

/// A number for a message: plain, or in exponent form when very large or very small.
pub(crate) fn num(v: f64) -> String {
    if v.is_finite() && v != 0.0 && (v.abs() >= 1e15 || v.abs() < 1e-6) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// A point `(x, y)` for a message.
pub(crate) fn pt(x: f64, y: f64) -> String {
    format!("({}, {})", num(x), num(y))
}

/// The name of ring `k` of a polygon in messages: `exterior`, `hole 0`, `hole 1`, ...
pub(crate) fn ring_name(k: usize) -> String {
    if k == 0 {
        "exterior".to_string()
    } else {
        format!("hole {}", k - 1)
    }
}

/// Removes repeated consecutive vertices (including a closing repeat of the first).
pub(crate) fn dedup_ring(r: &[Point]) -> Vec<Point> {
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

/// The cross product `(a − o) × (b − o)`: positive when `o, a, b` turn counter-clockwise.
pub(crate) fn cross(o: Point, a: Point, b: Point) -> f64 {
    (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x)
}

/// Where segments `p1p2` and `q1q2` meet other than at an endpoint they share: a proper
/// crossing, an endpoint of one on the other, or overlapping collinear pieces (including
/// identical segments). `None` when they are disjoint or only share an endpoint.
pub(crate) fn edges_meet(p1: Point, p2: Point, q1: Point, q2: Point) -> Option<Point> {
    if (p1 == q1 && p2 == q2) || (p1 == q2 && p2 == q1) {
        return Some(Point::new(0.5 * (p1.x + p2.x), 0.5 * (p1.y + p2.y)));
    }
    let d1 = cross(q1, q2, p1);
    let d2 = cross(q1, q2, p2);
    let d3 = cross(p1, p2, q1);
    let d4 = cross(p1, p2, q2);
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        let t = d1 / (d1 - d2);
        return Some(p1 + (p2 - p1) * t);
    }
    let on = |a: Point, b: Point, p: Point| {
        cross(a, b, p) == 0.0
            && p.x >= a.x.min(b.x)
            && p.x <= a.x.max(b.x)
            && p.y >= a.y.min(b.y)
            && p.y <= a.y.max(b.y)
    };
    if on(q1, q2, p1) && p1 != q1 && p1 != q2 {
        return Some(p1);
    }
    if on(q1, q2, p2) && p2 != q1 && p2 != q2 {
        return Some(p2);
    }
    if on(p1, p2, q1) && q1 != p1 && q1 != p2 {
        return Some(q1);
    }
    if on(p1, p2, q2) && q2 != p1 && q2 != p2 {
        return Some(q2);
    }
    None
}

/// Checks every polygon of a map whose box is `[min, max]` against the rules of the module
/// docs (counts, coordinates, degenerate rings, edges that meet away from shared vertices).
/// The even-odd nesting and the disjointness of polygons are checked by the decomposition.
pub(crate) fn validate_polygons(
    polygons: &[Polygon],
    min: Point,
    max: Point,
) -> Result<(), MapError> {
    let vertices = polygons
        .iter()
        .fold(0usize, |n, p| n.saturating_add(p.vertex_count()));
    check_counts(polygons.len(), vertices)?;
    let size = (max.x - min.x).max(max.y - min.y);
    let (lo, hi) = (
        Point::new(min.x - EXTENT_MARGIN * size, min.y - EXTENT_MARGIN * size),
        Point::new(max.x + EXTENT_MARGIN * size, max.y + EXTENT_MARGIN * size),
    );
    let mut edges: Vec<(u32, u32, Point, Point)> = Vec::new();
    for (index, poly) in polygons.iter().enumerate() {
        let bad = |reason: String| MapError::BadPolygon { index, reason };
        for (k, ring) in std::iter::once(&poly.exterior)
            .chain(poly.holes.iter())
            .enumerate()
        {
            let name = ring_name(k);
            for (i, p) in ring.iter().enumerate() {
                if !p.x.is_finite() || !p.y.is_finite() {
                    return Err(bad(format!(
                        "vertex {i} of its {name}, {}, is not a finite point",
                        pt(p.x, p.y)
                    )));
                }
                if p.x.abs() > MAX_COORDINATE || p.y.abs() > MAX_COORDINATE {
                    return Err(bad(format!(
                        "vertex {i} of its {name}, {}, is beyond ±1e15, where coordinates lose their precision",
                        pt(p.x, p.y)
                    )));
                }
                if p.x < lo.x || p.x > hi.x || p.y < lo.y || p.y > hi.y {
                    return Err(bad(format!(
                        "vertex {i} of its {name}, {}, lies more than {EXTENT_MARGIN} map sizes outside the map box [{}, {}] x [{}, {}]",
                        pt(p.x, p.y), num(min.x), num(max.x), num(min.y), num(max.y)
                    )));
                }
            }
            let r = dedup_ring(ring);
            // Distinct vertices (-0.0 and 0.0 are the same point).
            let mut distinct: Vec<Point> =
                r.iter().map(|p| Point::new(p.x + 0.0, p.y + 0.0)).collect();
            distinct.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
            distinct.dedup();
            if distinct.len() < 3 {
                return Err(bad(format!(
                    "its {name} has {} distinct vertices; a ring needs at least 3 (a degenerate polygon)",
                    distinct.len()
                )));
            }
            let (a, b) = (distinct[0], distinct[distinct.len() - 1]);
            if distinct.iter().all(|&p| cross(a, b, p) == 0.0) {
                return Err(bad(format!(
                    "all vertices of its {name} lie on one line: it has zero area (a degenerate polygon)"
                )));
            }
            for i in 0..r.len() {
                edges.push((index as u32, k as u32, r[i], r[(i + 1) % r.len()]));
            }
        }
    }
    // Edges that meet away from a shared vertex, found through a BVH of the edges' boxes.
    let bvh = Bvh::from_iter(
        BvhBuildStrategy::Binned,
        edges
            .iter()
            .enumerate()
            .map(|(i, &(_, _, a, b))| (i, Aabb::new(a.inf(&b), a.sup(&b)))),
    );
    for (i, &(pi, ri, a, b)) in edges.iter().enumerate() {
        let aabb = Aabb::new(a.inf(&b), a.sup(&b));
        let mut found: Option<(usize, Point)> = None;
        for j in bvh.intersect_aabb(&aabb) {
            let j = j as usize;
            if j <= i {
                continue;
            }
            let (_, _, c, d) = edges[j];
            if let Some(p) = edges_meet(a, b, c, d) {
                // Report the first such edge in input order, for a stable message.
                if found.is_none_or(|(f, _)| j < f) {
                    found = Some((j, p));
                }
            }
        }
        if let Some((j, p)) = found {
            let (pj, rj, _, _) = edges[j];
            let (pi, pj) = (pi as usize, pj as usize);
            return Err(if pi == pj {
                let reason = if ri == rj {
                    format!(
                        "its {} crosses or touches itself at {}, not at a shared vertex: a self-intersecting ring (such as a bow-tie) is not a valid obstacle; split it into simple polygons",
                        ring_name(ri as usize),
                        pt(p.x, p.y)
                    )
                } else {
                    format!(
                        "its {} and its {} cross or touch at {}, not at a vertex they share",
                        ring_name(ri as usize),
                        ring_name(rj as usize),
                        pt(p.x, p.y)
                    )
                };
                MapError::BadPolygon { index: pi, reason }
            } else {
                MapError::PolygonsOverlap {
                    first: pi.min(pj),
                    second: pi.max(pj),
                    reason: format!(
                        "their boundaries cross or touch at {}, not at a vertex they share",
                        pt(p.x, p.y)
                    ),
                }
            });
        }
    }
    Ok(())
}
