//! Shared helpers for the integration tests.
#![allow(dead_code)]

use std::path::PathBuf;

use imoabc_geometry::{ObstacleMap, Point};

/// The bundled maps folder.
pub fn maps_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../maps")
}

/// The four bundled maps.
pub fn bundled() -> Vec<(String, ObstacleMap)> {
    (1..=4)
        .map(|i| {
            let name = format!("map{i}.bmp");
            let map = ObstacleMap::load(maps_dir().join(&name)).expect("bundled map loads");
            (name, map)
        })
        .collect()
}

/// A tiny deterministic PRNG (SplitMix64).
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    /// A random point in the box, sometimes snapped to the grid (integers or halves) to hit
    /// the degenerate cases: along grid lines, through corners and pinch points.
    pub fn point(&mut self, w: f64, h: f64) -> Point {
        let p = Point::new(self.range(-1.0, w + 1.0), self.range(-1.0, h + 1.0));
        match self.next_u64() % 4 {
            0 => Point::new(p.x.round(), p.y.round()),
            1 => Point::new((p.x * 2.0).round() / 2.0, p.y),
            _ => p,
        }
    }
}

/// The point `[x, y]`.
pub fn pt(p: [f64; 2]) -> Point {
    Point::new(p[0], p[1])
}

/// Asserts that the map's segment queries on `a → b` give an oracle's answers
/// `(collides, inside length, clearance)` (lengths within 1e-9).
pub fn assert_segment_matches(
    map: &ObstacleMap,
    a: [f64; 2],
    b: [f64; 2],
    oracle: (bool, f64, f64),
    what: &str,
) {
    let (collides, inside, clearance) = oracle;
    assert_eq!(map.segment_collides(pt(a), pt(b)), collides, "{what}");
    let len = map.segment_inside_length(pt(a), pt(b));
    assert!(
        (len - inside).abs() <= 1e-9,
        "{what}: inside {len} vs {inside}"
    );
    let c = map.segment_clearance(pt(a), pt(b)).distance;
    assert!(
        (c - clearance).abs() <= 1e-9,
        "{what}: clearance {c} vs {clearance}"
    );
}
