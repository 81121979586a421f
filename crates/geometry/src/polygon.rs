//! Obstacle polygons (exterior plus holes) and the JSON map format.

use serde::{Deserialize, Serialize};

use crate::Point;

/// One obstacle: an exterior ring and any number of hole rings, in world coordinates.
///
/// Rings are implicitly closed (the last vertex connects to the first). Polygons made by
/// this crate have the exterior counter-clockwise and holes clockwise (y up).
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
/// `resolution` defaults to 1 and `origin` to `[0, 0]`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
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
    /// The obstacles.
    #[serde(default)]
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
