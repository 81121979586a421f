//! Bad input, one test per row of `docs/bad-input.md`: every way a map can be wrong gets
//! its own typed error and a message that names the culprit, and no obstacle is ever
//! dropped silently.

mod common;

use common::{mask_map, Scratch};
use imoabc_geometry::{
    LoadOptions, MapError, ObstacleMap, Point, Polygon, MAX_CELLS, MAX_POLYGONS,
    MAX_POLYGON_VERTICES,
};

/// The scratch folder of these tests.
const SCRATCH: Scratch = Scratch("bad-input");

fn json_err(obstacles: &str) -> MapError {
    let text = format!(r#"{{"width": 10, "height": 10, "obstacles": [{obstacles}]}}"#);
    ObstacleMap::from_json_str(&text).expect_err("the map must be refused")
}

fn poly(points: &[(f64, f64)]) -> Polygon {
    Polygon {
        exterior: points.iter().map(|&(x, y)| Point::new(x, y)).collect(),
        holes: vec![],
    }
}

fn assert_bad_polygon(e: &MapError, index: usize, words: &str) {
    assert!(
        matches!(e, MapError::BadPolygon { index: i, .. } if *i == index),
        "{e}"
    );
    let msg = e.to_string();
    assert!(
        msg.starts_with(&format!("obstacle polygon {index} is invalid: ")),
        "{msg}"
    );
    assert!(msg.contains(words), "{msg}");
}

// ---- Polygon JSON ---------------------------------------------------------------------

#[test]
fn bow_tie_polygon_is_refused() {
    // Asymmetric (non-zero area) and symmetric (zero net area) bow-ties.
    let e = json_err(r#"{"exterior": [[1,1],[5,5],[5,1],[1,6]]}"#);
    assert_bad_polygon(&e, 0, "exterior crosses or touches itself at");
    assert!(e.to_string().contains("bow-tie"), "{e}");
    let e = json_err(
        r#"{"exterior": [[0,0],[1,0],[1,1],[0,1]]}, {"exterior": [[1,1],[5,5],[5,1],[1,5]]}"#,
    );
    assert_bad_polygon(&e, 1, "(3, 3)");
}

#[test]
fn degenerate_polygons_are_refused() {
    let e = json_err(r#"{"exterior": [[1,1],[5,5],[1,1]]}"#);
    assert_bad_polygon(&e, 0, "has 2 distinct vertices; a ring needs at least 3");
    let e = json_err(r#"{"exterior": [[1,1],[5,5],[1,1],[5,5]]}"#);
    assert_bad_polygon(&e, 0, "has 2 distinct vertices");
    let e = json_err(r#"{"exterior": []}"#);
    assert_bad_polygon(&e, 0, "has 0 distinct vertices");
    let e = json_err(r#"{"exterior": [[1,1],[2,2],[3,3]]}"#);
    assert_bad_polygon(&e, 0, "lie on one line: it has zero area");
    let e = json_err(r#"{"exterior": [[0,0],[4,0],[4,4],[0,4]], "holes": [[[1,1],[2,1],[3,1]]]}"#);
    assert_bad_polygon(&e, 0, "all vertices of its hole 0 lie on one line");
}

#[test]
fn spikes_and_repeated_edges_are_refused() {
    // The ring runs back along itself.
    let e = json_err(r#"{"exterior": [[0,0],[4,0],[4,4],[4,6],[4,2],[0,4]]}"#);
    assert_bad_polygon(&e, 0, "crosses or touches itself");
    // A vertex on another edge of the same ring.
    let e = json_err(r#"{"exterior": [[0,0],[4,0],[4,4],[2,0],[0,4]]}"#);
    assert_bad_polygon(&e, 0, "(2, 0)");
}

#[test]
fn huge_and_non_finite_coordinates_are_refused() {
    let e = json_err(r#"{"exterior": [[1e308,1e308],[-1e308,1e308],[-1e308,-1e308]]}"#);
    assert_bad_polygon(&e, 0, "beyond ±1e15");
    let e = json_err(
        r#"{"exterior": [[1,1],[2,1],[1,2]]}, {"exterior": [[1e200,0],[2e200,0],[2e200,1e200]]}"#,
    );
    assert_bad_polygon(&e, 1, "vertex 0 of its exterior");
    // Within ±1e15 but absurdly far from a 10 x 10 map.
    let e = json_err(r#"{"exterior": [[1,1],[1e9,1],[1,3]]}"#);
    assert_bad_polygon(&e, 0, "lies more than 10 map sizes outside the map box");
    // Just inside the margin is fine: obstacles may stick out of the map.
    assert!(ObstacleMap::from_json_str(
        r#"{"width": 10, "height": 10, "obstacles": [{"exterior": [[-99,1],[109,1],[5,3]]}]}"#
    )
    .is_ok());
    // JSON has no NaN; the Rust API does.
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let e = ObstacleMap::from_polygons(
            10.0,
            10.0,
            vec![poly(&[(1.0, 1.0), (bad, 1.0), (1.0, 3.0)])],
        )
        .unwrap_err();
        assert_bad_polygon(&e, 0, "is not a finite point");
    }
    // JSON numbers beyond f64 are a parse error.
    assert!(matches!(
        json_err(r#"{"exterior": [[1e400,1],[2,1],[1,2]]}"#),
        MapError::Json { .. }
    ));
}

#[test]
fn holes_must_lie_inside_the_exterior() {
    let e = json_err(r#"{"exterior": [[1,1],[3,1],[3,3],[1,3]], "holes": [[[5,5],[6,5],[6,6]]]}"#);
    assert_bad_polygon(&e, 0, "its hole 0 is not inside its exterior");
    let e = json_err(
        r#"{"exterior": [[1,1],[3,1],[3,3],[1,3]], "holes": [[[0,0],[6,0],[6,6],[0,6]]]}"#,
    );
    assert_bad_polygon(&e, 0, "hole 0 is not inside its exterior");
    let e = json_err(
        r#"{"exterior": [[1,1],[5,1],[5,5],[1,5]], "holes": [[[2,2],[6,2],[6,3],[2,3]]]}"#,
    );
    assert_bad_polygon(&e, 0, "its exterior and its hole 0 cross or touch at");
}

/// `e` is the overlap of polygons `first` and `second`.
fn assert_overlap(e: &MapError, first: usize, second: usize) {
    assert!(
        matches!(e, MapError::PolygonsOverlap { first: f, second: s, .. } if (*f, *s) == (first, second)),
        "{e}"
    );
}

#[test]
fn overlapping_polygons_are_refused() {
    let e = json_err(
        r#"{"exterior": [[1,1],[3,1],[3,3],[1,3]]}, {"exterior": [[2,2],[4,2],[4,4],[2,4]]}"#,
    );
    assert_overlap(&e, 0, 1);
    assert!(
        e.to_string()
            .starts_with("obstacle polygons 0 and 1 overlap: their boundaries cross"),
        "{e}"
    );
    // Sharing an edge: a route along it would pass between them unnoticed.
    let e = json_err(
        r#"{"exterior": [[1,1],[3,1],[3,3],[1,3]]}, {"exterior": [[3,1],[5,1],[5,3],[3,3]]}"#,
    );
    assert!(matches!(e, MapError::PolygonsOverlap { .. }), "{e}");
    // One inside the other.
    let e =
        json_err(r#"{"exterior": [[2,2],[3,2],[3,3]]}, {"exterior": [[1,1],[8,1],[8,8],[1,8]]}"#);
    assert_overlap(&e, 0, 1);
    assert!(
        e.to_string().contains("polygon 0 lies inside polygon 1"),
        "{e}"
    );
    // Touching at a shared vertex is fine (a pinch point), and so is an island in a hole.
    let map = ObstacleMap::from_json_str(
        r#"{"width": 10, "height": 10, "obstacles": [
            {"exterior": [[1,1],[3,1],[3,3],[1,3]]}, {"exterior": [[3,3],[5,3],[5,5],[3,5]]},
            {"exterior": [[6,0],[10,0],[10,4],[6,4]], "holes": [[[7,1],[9,1],[9,3],[7,3]]]},
            {"exterior": [[7.5,1.5],[8.5,1.5],[8.5,2.5],[7.5,2.5]]}]}"#,
    )
    .unwrap();
    assert_eq!(map.pinch_points(), &[Point::new(3.0, 3.0)]);
    assert!(map.point_in_obstacle(Point::new(8.0, 2.0)));
    assert!(!map.point_in_obstacle(Point::new(7.2, 2.0)));
}

#[test]
fn self_touching_rings_follow_the_even_odd_rule() {
    // A figure-eight through a repeated vertex: both loops are filled, whatever their
    // orientation.
    let map = ObstacleMap::from_json_str(
        r#"{"width": 10, "height": 10, "obstacles": [
            {"exterior": [[0,0],[2,2],[4,4],[4,0],[2,2],[0,4]]}]}"#,
    )
    .unwrap();
    assert!(map.point_in_obstacle(Point::new(0.5, 2.0)));
    assert!(map.point_in_obstacle(Point::new(3.5, 2.0)));
    assert!(!map.point_in_obstacle(Point::new(2.0, 3.5)));
    assert!(map.segment_collides(Point::new(2.0, 4.0), Point::new(2.0, 0.0)));
    // An exterior whose inner loop (touching it at a vertex) is a hole.
    let map = ObstacleMap::from_json_str(
        r#"{"width": 10, "height": 10, "obstacles": [
            {"exterior": [[0,0],[4,0],[4,4],[0,4],[0,0],[1,3],[3,3],[1,1]]}]}"#,
    )
    .unwrap();
    assert!(map.point_in_obstacle(Point::new(3.5, 1.0)));
    assert!(!map.point_in_obstacle(Point::new(1.5, 2.5)));
    let area: f64 = map
        .pieces()
        .iter()
        .map(|p| imoabc_geometry::ring_area(p.points()))
        .sum();
    assert!((area - 13.0).abs() < 1e-12, "{area}");
}

/// Found while writing the checks: a traced hole whose ring runs round an island that
/// touches the hole's outline at a pinch lost the island in the JSON round trip.
#[test]
fn island_touching_a_hole_survives_the_json_round_trip() {
    let raster = mask_map(&["######", "##...#", "#.#..#", "#....#", "######"]);
    let back = ObstacleMap::from_json_str(&raster.to_json_string()).unwrap();
    assert!(
        back.point_in_obstacle(Point::new(2.5, 2.5)),
        "the island is lost"
    );
    let area: f64 = back
        .pieces()
        .iter()
        .map(|p| imoabc_geometry::ring_area(p.points()))
        .sum();
    assert_eq!(area, raster.stats().obstacle_cells as f64);
}

#[test]
fn polygon_map_size_limits() {
    let many = vec![Polygon::default(); MAX_POLYGONS + 1];
    let e = ObstacleMap::from_polygons(10.0, 10.0, many).unwrap_err();
    assert!(
        matches!(
            e,
            MapError::TooLarge {
                unit: "polygons",
                ..
            }
        ),
        "{e}"
    );
    assert_eq!(
        e.to_string(),
        format!(
            "polygon map has {} polygons, more than the limit of {MAX_POLYGONS} (raise it with \
             imoabc_geometry::limits::set, pyimoabc.set_limits or, on the command line, \
             IMOABC_MAX_POLYGONS)",
            MAX_POLYGONS + 1
        )
    );
    // Zeroed memory: counted, never touched.
    let json = imoabc_geometry::MapJson {
        width: 10.0,
        height: 10.0,
        resolution: 1.0,
        origin: [0.0, 0.0],
        obstacles: vec![imoabc_geometry::PolygonJson {
            exterior: vec![[0.0; 2]; MAX_POLYGON_VERTICES + 1],
            holes: vec![],
        }],
    };
    let e = ObstacleMap::from_map_json(&json).unwrap_err();
    assert!(
        matches!(
            e,
            MapError::TooLarge {
                unit: "vertices",
                ..
            }
        ),
        "{e}"
    );
    // The map box itself.
    let e = ObstacleMap::from_polygons(1e300, 10.0, vec![]).unwrap_err();
    assert!(matches!(e, MapError::BadSize { .. }), "{e}");
    assert!(e.to_string().contains("±1e15"), "{e}");
}

// ---- Images and masks -----------------------------------------------------------------

#[test]
fn image_dimensions_are_checked_before_decoding() {
    // A 20000 x 20000 PGM header with no pixels: refused from the header alone.
    let e = ObstacleMap::from_image_bytes(b"P5\n20000 20000\n255\n", &LoadOptions::default())
        .unwrap_err();
    assert!(
        matches!(e, MapError::TooLarge { unit: "pixels", .. }),
        "{e}"
    );
    assert_eq!(
        e.to_string(),
        format!("image <memory> (20000 x 20000) has 400000000 pixels, more than the limit of {MAX_CELLS} (raise it with imoabc_geometry::limits::set, pyimoabc.set_limits or, on the command line, IMOABC_MAX_CELLS)")
    );
    let e = ObstacleMap::from_image_bytes(b"P5\n0 0\n255\n", &LoadOptions::default()).unwrap_err();
    assert!(
        matches!(e, MapError::EmptyImage { .. } | MapError::Image { .. }),
        "{e}"
    );
    let e = ObstacleMap::from_image_bytes(b"", &LoadOptions::default()).unwrap_err();
    assert!(matches!(e, MapError::Image { .. }), "{e}");
    // Truncated pixel data.
    let e = ObstacleMap::from_image_bytes(b"P5\n4 4\n255\n\x00\x00", &LoadOptions::default())
        .unwrap_err();
    assert!(matches!(e, MapError::Image { .. }), "{e}");
    assert!(
        e.to_string().starts_with("cannot decode image <memory>"),
        "{e}"
    );
}

#[test]
fn mask_size_limit() {
    let e = ObstacleMap::from_mask(1 << 15, (1 << 13) + 1, &[], 1.0, [0.0, 0.0]).unwrap_err();
    assert!(matches!(e, MapError::TooLarge { unit: "cells", .. }), "{e}");
    assert!(
        e.to_string()
            .starts_with("map (32768 x 8193) has 268468224 cells"),
        "{e}"
    );
    let e = ObstacleMap::from_mask(usize::MAX, 2, &[], 1.0, [0.0, 0.0]).unwrap_err();
    assert!(matches!(e, MapError::TooLarge { .. }), "{e}");
    let e = ObstacleMap::from_mask(3, 3, &[true; 3], 1.0, [1e300, 0.0]).unwrap_err();
    assert!(
        matches!(e, MapError::BadOrigin { .. } | MapError::MaskSize { .. }),
        "{e}"
    );
    let e = ObstacleMap::from_mask(3, 1, &[true; 3], 1.0, [1e300, 0.0]).unwrap_err();
    assert!(matches!(e, MapError::BadOrigin { .. }), "{e}");
}

// ---- ROS map YAML ---------------------------------------------------------------------

const PGM: &[u8] = b"P5\n2 1\n255\n\x00\xff";

fn ros(yaml: &str) -> Result<ObstacleMap, MapError> {
    ObstacleMap::from_ros_yaml_bytes(yaml, PGM)
}

#[test]
fn ros_yaml_in_memory() {
    let map = ros("image: m.pgm\nresolution: 0.5\norigin: [1, 2, 0]\n").unwrap();
    assert_eq!(map.bounds().min, Point::new(1.0, 2.0));
    assert_eq!(map.occupancy().unwrap().cells(), &[true, false]);
}

#[test]
fn ros_bad_resolution() {
    for res in ["0", "-0.05", ".nan", "-.inf", "1e300", "1e-12"] {
        let e = ros(&format!(
            "image: m.pgm\nresolution: {res}\norigin: [0, 0, 0]\n"
        ))
        .unwrap_err();
        assert!(matches!(e, MapError::BadResolution { .. }), "{res}: {e}");
        assert!(e.to_string().starts_with("absurd map resolution"), "{e}");
    }
    let e = ros("image: m.pgm\nresolution: fine\norigin: [0, 0, 0]\n").unwrap_err();
    assert!(
        e.to_string().contains("`resolution` must be a number"),
        "{e}"
    );
}

#[test]
fn ros_bad_thresholds() {
    for (field, value) in [
        ("occupied_thresh", "1.5"),
        ("occupied_thresh", "-0.1"),
        ("free_thresh", ".nan"),
        ("free_thresh", "2"),
    ] {
        let e = ros(&format!(
            "image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\n{field}: {value}\n"
        ))
        .unwrap_err();
        assert!(
            matches!(e, MapError::BadThreshold { name, .. } if name == field),
            "{field}: {e}"
        );
        assert!(e.to_string().contains("it must lie in [0, 1]"), "{e}");
    }
    for (free, occ) in [("0.7", "0.6"), ("0.5", "0.5")] {
        let e = ros(&format!(
            "image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\nfree_thresh: {free}\noccupied_thresh: {occ}\n"
        ))
        .unwrap_err();
        assert!(
            matches!(
                e,
                MapError::BadThreshold {
                    name: "free_thresh",
                    ..
                }
            ),
            "{e}"
        );
        assert!(e.to_string().contains("less than occupied_thresh"), "{e}");
    }
}

#[test]
fn ros_bad_origin() {
    for origin in ["[.nan, 0, 0]", "[0, .inf, 0]", "[1e300, 0, 0]"] {
        let e = ros(&format!("image: m.pgm\nresolution: 1\norigin: {origin}\n")).unwrap_err();
        assert!(matches!(e, MapError::BadOrigin { .. }), "{origin}: {e}");
        assert!(
            e.to_string().contains("is not a finite point within ±1e15"),
            "{e}"
        );
    }
    for origin in ["5", "[1]", "[1, 2, 3, 4]", "[a, b, 0]"] {
        let e = ros(&format!("image: m.pgm\nresolution: 1\norigin: {origin}\n")).unwrap_err();
        assert!(matches!(e, MapError::Yaml { .. }), "{origin}: {e}");
        assert!(e.to_string().contains("`origin`"), "{e}");
    }
    let e = ros("image: m.pgm\nresolution: 1\norigin: [0, 0, .nan]\n").unwrap_err();
    assert!(
        e.to_string().contains("yaw NaN is not a finite number"),
        "{e}"
    );
    let e = ros("image: m.pgm\nresolution: 1\norigin: [0, 0, 0.5]\n").unwrap_err();
    assert!(matches!(e, MapError::UnsupportedRos { .. }), "{e}");
}

#[test]
fn ros_image_that_is_not_an_image() {
    let e = SCRATCH.load_error(
        "self.yaml",
        "image: self.yaml\nresolution: 1\norigin: [0, 0, 0]\n",
    );
    assert!(matches!(e, MapError::Yaml { .. }), "{e}");
    assert!(e.to_string().contains("names this YAML file itself"), "{e}");

    // (file, its text, words of the error)
    for (name, yaml, words) in [
        (
            "other.yaml",
            "image: self.yaml\nresolution: 1\norigin: [0, 0, 0]\n",
            "names a YAML file",
        ),
        (
            "dot.yaml",
            "image: ./dot.yaml\nresolution: 1\norigin: [0, 0, 0]\n",
            "YAML file",
        ),
        (
            "folder.yaml",
            "image: .\nresolution: 1\norigin: [0, 0, 0]\n",
            "is a folder",
        ),
        (
            "empty_image.yaml",
            "image: ''\nresolution: 1\norigin: [0, 0, 0]\n",
            "`image` is empty",
        ),
    ] {
        let e = SCRATCH.load_error(name, yaml);
        assert!(e.to_string().contains(words), "{name}: {e}");
    }

    let e = SCRATCH.load_error(
        "missing.yaml",
        "image: gone.pgm\nresolution: 1\norigin: [0, 0, 0]\n",
    );
    assert!(matches!(e, MapError::MissingRosImage { .. }), "{e}");
    assert!(
        e.to_string().contains("gone.pgm, which does not exist"),
        "{e}"
    );

    let no_image = ros("resolution: 1\norigin: [0, 0, 0]\n").unwrap_err();
    assert!(
        no_image.to_string().contains("missing `image`"),
        "{no_image}"
    );
}

// ---- unknown keys: nothing under a misspelt key is lost --------------------------------

#[test]
fn polygon_json_with_an_unknown_key_is_refused_by_name() {
    // The obstacle list under a misspelt key would otherwise load as an empty map.
    let text = r#"{"width": 100, "height": 100, "polygons": [{"exterior": [[40, 0], [60, 0], [60, 100], [40, 100]]}]}"#;
    let e = ObstacleMap::from_json_str(text).unwrap_err().to_string();
    assert!(e.contains("unknown field `polygons`"), "{e}");
    assert!(e.contains("`obstacles`") && e.contains("`origin`"), "{e}");
    // Inside a polygon too.
    let text = r#"{"width": 10, "height": 10, "obstacles": [{"exterior": [[1, 1], [2, 1], [2, 2]], "hole": []}]}"#;
    let e = ObstacleMap::from_json_str(text).unwrap_err().to_string();
    assert!(
        e.contains("unknown field `hole`") && e.contains("`holes`"),
        "{e}"
    );
    // No obstacle list: refused; an empty list: a map with no obstacles.
    let e = ObstacleMap::from_json_str(r#"{"width": 10, "height": 10}"#)
        .unwrap_err()
        .to_string();
    assert!(e.contains("missing field `obstacles`"), "{e}");
    let empty = ObstacleMap::from_json_str(r#"{"width": 10, "height": 10, "obstacles": []}"#);
    assert_eq!(empty.unwrap().stats().regions, 0);
}

#[test]
fn ros_yaml_with_an_unknown_key_is_refused_by_name() {
    let e = ros("image: m.pgm\nresolution: 0.5\norigin: [1, 2, 0]\nfree_tresh: 0.3\n")
        .unwrap_err()
        .to_string();
    assert!(e.contains("unknown key `free_tresh`"), "{e}");
    assert!(e.contains("`free_thresh`") && e.contains("`mode`"), "{e}");
    // Every known key is accepted.
    let all = "image: m.pgm\nresolution: 0.5\norigin: [1, 2, 0]\nnegate: 0\n\
               occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n";
    assert!(ros(all).is_ok());
}

// ---- ROS trinary rule ------------------------------------------------------------------

/// The cells (row 0 = top) of a one-row ROS map of `values`, with the given YAML tail.
fn ros_cells(
    name: &str,
    values: &[u8],
    yaml_tail: &str,
    unknown: imoabc_geometry::Unknown,
) -> Vec<bool> {
    let dir = SCRATCH.path(name);
    std::fs::create_dir_all(&dir).unwrap();
    let mut pgm = format!("P5\n{} 1\n255\n", values.len()).into_bytes();
    pgm.extend_from_slice(values);
    std::fs::write(dir.join("m.pgm"), pgm).unwrap();
    let yaml = format!("image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\n{yaml_tail}");
    std::fs::write(dir.join("m.yaml"), yaml).unwrap();
    let options = LoadOptions {
        unknown,
        ..LoadOptions::default()
    };
    let map = ObstacleMap::load_with(dir.join("m.yaml"), &options).unwrap();
    map.occupancy().unwrap().cells().to_vec()
}

#[test]
fn ros_maps_follow_map_servers_trinary_rule_at_every_threshold_edge() {
    use imoabc_geometry::Unknown;
    // occ = (255 - v) / 255 against free_thresh 0.2 and occupied_thresh 0.6: 255 and 205
    // free (occ 0, 0.196); 204 exactly 0.2, unknown; 103 (0.596) unknown; 102 exactly 0.6,
    // unknown; 101 (0.604) and 0 occupied.
    let values = [255, 205, 204, 103, 102, 101, 0];
    let tail = "occupied_thresh: 0.6\nfree_thresh: 0.2\n";
    let as_obstacle = ros_cells("trinary-o", &values, tail, Unknown::Obstacle);
    assert_eq!(as_obstacle, [false, false, true, true, true, true, true]);
    let as_free = ros_cells("trinary-f", &values, tail, Unknown::Free);
    assert_eq!(as_free, [false, false, false, false, false, true, true]);
    // negate: 1 reads v as 255 - v (white occupied).
    let negated = ros_cells(
        "trinary-n",
        &values,
        &format!("{tail}negate: 1\n"),
        Unknown::Free,
    );
    assert_eq!(negated, [true, true, true, false, false, false, false]);
    let negated = ros_cells(
        "trinary-no",
        &values,
        &format!("{tail}negate: 1\n"),
        Unknown::Obstacle,
    );
    assert_eq!(negated, [true, true, true, true, true, true, false]);
}

#[test]
fn ros_images_that_are_not_8_bit_are_refused_by_name() {
    let dir = SCRATCH.path("ros-16bit");
    std::fs::create_dir_all(&dir).unwrap();
    let mut pgm = b"P5\n2 1\n65535\n".to_vec();
    pgm.extend_from_slice(&[0, 0, 255, 255]);
    std::fs::write(dir.join("m.pgm"), pgm).unwrap();
    std::fs::write(
        dir.join("m.yaml"),
        "image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\n",
    )
    .unwrap();
    let e = ObstacleMap::load(dir.join("m.yaml"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("maxval 65535") && e.contains("8-bit"), "{e}");
    let mut pgm = b"P5\n# a comment\n2 1\n100\n".to_vec();
    pgm.extend_from_slice(&[0, 100]);
    std::fs::write(dir.join("m.pgm"), pgm).unwrap();
    let e = ObstacleMap::load(dir.join("m.yaml"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("maxval 100"), "{e}");
}
