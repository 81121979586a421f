//! Fuzz bodies for the map loaders. Each takes arbitrary bytes, must never panic, and
//! checks what a loaded map promises (errors are fine). Only `imoabc_geometry` is used, so
//! the geometry crate's tests can include this file by path.

use imoabc_geometry::{movingai, ring_area, LoadOptions, ObstacleMap};

/// Largest map (in cells) whose invariants are checked in full; bigger ones are only loaded.
const CHECK_CELLS: usize = 1 << 16;

/// What every raster map promises: its convex pieces cover exactly its obstacle cells, and
/// its polygon JSON loads back as a map with the same obstacle area (no obstacle dropped).
fn check_raster(map: &ObstacleMap) {
    let g = map.occupancy().expect("a raster map has its grid");
    if g.width() * g.height() > CHECK_CELLS {
        return;
    }
    let cell = g.resolution() * g.resolution();
    let want = g.obstacle_count() as f64 * cell;
    let tol = 1e-9 * (1.0 + want);
    let area: f64 = map.pieces().iter().map(|p| ring_area(p.points())).sum();
    assert!(
        (area - want).abs() <= tol,
        "pieces cover {area}, cells {want}"
    );
    let text = map.to_json_string();
    let back = ObstacleMap::from_json_str(&text)
        .unwrap_or_else(|e| panic!("a traced map must load from its own JSON: {e}"));
    let area: f64 = back.pieces().iter().map(|p| ring_area(p.points())).sum();
    assert!(
        (area - want).abs() <= tol,
        "JSON pieces cover {area}, cells {want}"
    );
    assert_eq!(back.stats().regions, map.stats().regions);
}

/// Image bytes (BMP, PNG, PGM, ...) into a map, with a threshold taken from the last byte.
pub fn image_map(data: &[u8]) {
    let threshold = data.last().copied().unwrap_or(128);
    let options = LoadOptions {
        threshold,
        ..LoadOptions::default()
    };
    if let Ok(map) = ObstacleMap::from_image_bytes(data, &options) {
        check_raster(&map);
    }
}

/// Splits `data` into a text part and a bytes part: the first two bytes (little endian)
/// give the text's length.
pub fn split(data: &[u8]) -> (&[u8], &[u8]) {
    if data.len() < 2 {
        return (data, &[]);
    }
    let n = (usize::from(data[0]) | usize::from(data[1]) << 8).min(data.len() - 2);
    (&data[2..2 + n], &data[2 + n..])
}

/// ROS map YAML text and image bytes (see [`split`]) through
/// [`ObstacleMap::from_ros_yaml_bytes`].
pub fn ros_yaml(data: &[u8]) {
    let (yaml, image) = split(data);
    let Ok(yaml) = std::str::from_utf8(yaml) else {
        return;
    };
    let _ = imoabc_geometry::parse_ros_yaml(yaml, std::path::Path::new("fuzz.yaml"));
    if let Ok(map) = ObstacleMap::from_ros_yaml_bytes(yaml, image) {
        check_raster(&map);
    }
}

/// Polygon JSON text through [`ObstacleMap::from_json_str`]. A map that loads must cover
/// its polygons with pieces of positive area and load again from its own JSON.
pub fn polygon_json(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(map) = ObstacleMap::from_json_str(text) else {
        return;
    };
    let area: f64 = map.pieces().iter().map(|p| ring_area(p.points())).sum();
    assert!(area.is_finite(), "piece area {area}");
    if !map.polygons().is_empty() {
        assert!(area > 0.0, "{} polygons but no area", map.polygons().len());
    }
    let back = ObstacleMap::from_json_str(&map.to_json_string())
        .unwrap_or_else(|e| panic!("a loaded map must load from its own JSON: {e}"));
    let again: f64 = back.pieces().iter().map(|p| ring_area(p.points())).sum();
    assert!(
        (again - area).abs() <= 1e-9 * area.abs().max(1.0),
        "{again} vs {area}"
    );
}

/// Moving AI `.map` text (and the same text as a `.scen` file), and the first half as a map
/// with the second half as its scenarios.
pub fn movingai(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(map) = ObstacleMap::from_movingai_str(text) {
        check_raster(&map);
    }
    let _ = movingai::parse_scenarios(text);
    let (a, b) = split(data);
    if let (Ok(map_text), Ok(scen_text)) = (std::str::from_utf8(a), std::str::from_utf8(b)) {
        if let (Ok(map), Ok(scen)) = (
            ObstacleMap::from_movingai_str(map_text),
            movingai::parse_scenarios(scen_text),
        ) {
            for s in scen.iter().take(8) {
                let (p, q) = (s.start_point(), s.goal_point());
                let _ = map.segment_collides(p, q);
                let _ = map.segment_clearance(p, q);
            }
        }
    }
}
