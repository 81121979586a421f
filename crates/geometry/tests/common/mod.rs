//! Shared helpers for the integration tests.
#![allow(dead_code)]

use std::path::PathBuf;

use imoabc_geometry::{MapError, ObstacleMap, Point};

/// A map from rows of text, top row first: `#` an obstacle cell, any other character a
/// free one; unit cells from the origin.
pub fn mask_map(rows: &[&str]) -> ObstacleMap {
    let h = rows.len();
    let w = rows[0].len();
    let mask: Vec<bool> = rows
        .iter()
        .flat_map(|r| r.chars().map(|c| c == '#'))
        .collect();
    ObstacleMap::from_mask(w, h, &mask, 1.0, [0.0, 0.0]).unwrap()
}

/// The bundled maps folder.
pub fn maps_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../maps")
}

/// A scratch folder of the target's temporary directory, one per test file.
pub struct Scratch(pub &'static str);

impl Scratch {
    /// The path of the scratch file `name` (the folder is made if needed).
    pub fn path(&self, name: &str) -> PathBuf {
        let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(self.0);
        std::fs::create_dir_all(&dir).unwrap();
        dir.join(name)
    }

    /// Writes `contents` to the scratch file `name` and loads it as a map.
    pub fn load(&self, name: &str, contents: impl AsRef<[u8]>) -> Result<ObstacleMap, MapError> {
        let path = self.path(name);
        std::fs::write(&path, contents).unwrap();
        ObstacleMap::load(&path)
    }

    /// The error of [`load`](Self::load), which must refuse the map.
    pub fn load_error(&self, name: &str, contents: impl AsRef<[u8]>) -> MapError {
        self.load(name, contents)
            .expect_err("the map must be refused")
    }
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

#[path = "../../examples/support/mod.rs"]
mod support;
/// The examples' octile Dijkstra.
#[allow(unused_imports)] // not every test file runs a Dijkstra
pub use support::octile_distance;
/// A tiny deterministic PRNG (SplitMix64), the examples' generator.
pub use support::Rng;

impl Rng {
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
