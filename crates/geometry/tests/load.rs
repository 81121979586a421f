//! Loading: formats, ROS YAML placement, and every error path (never a panic).

mod common;

use common::{maps_dir, Scratch};
use imoabc_geometry::{LoadOptions, MapError, ObstacleMap, Point};

/// The obstacle cells of the map file at `path`.
fn cells_of(path: &std::path::Path) -> Vec<bool> {
    let map = ObstacleMap::load(path).unwrap();
    map.occupancy().unwrap().cells().to_vec()
}

/// The scratch folder of these tests.
const SCRATCH: Scratch = Scratch("geometry-load");

#[test]
fn bundled_files_load_with_every_reader() {
    for name in [
        "map1.bmp",
        "map2.bmp",
        "map3.bmp",
        "map4.bmp",
        "empty.bmp",
        "map1.yaml",
        "polygons.json",
    ] {
        let map =
            ObstacleMap::load(maps_dir().join(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!((map.width(), map.height()), (100.0, 100.0), "{name}");
    }
    let bmp = ObstacleMap::load(maps_dir().join("map1.bmp")).unwrap();
    let yaml = ObstacleMap::load(maps_dir().join("map1.yaml")).unwrap();
    assert_eq!(bmp.occupancy(), yaml.occupancy());
    let bytes = std::fs::read(maps_dir().join("map1.bmp")).unwrap();
    let mem = ObstacleMap::from_image_bytes(&bytes, &LoadOptions::default()).unwrap();
    assert_eq!(mem.occupancy(), bmp.occupancy());
}

#[test]
fn ros_yaml_places_the_map_like_map_server() {
    let img = SCRATCH.path("ros.pgm");
    // 3 x 2 PGM: top row black, white, mid-grey (unknown); bottom row all white.
    let mut pgm = b"P5\n3 2\n255\n".to_vec();
    pgm.extend_from_slice(&[0, 255, 128, 255, 255, 255]);
    std::fs::write(&img, &pgm).unwrap();
    let yaml = SCRATCH.path("ros.yaml");
    std::fs::write(
        &yaml,
        "image: ros.pgm\nresolution: 0.05\norigin: [-10.0, -5.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
    )
    .unwrap();
    let map = ObstacleMap::load(&yaml).unwrap();
    assert_eq!(map.origin(), [-10.0, -5.0]);
    assert_eq!(map.resolution(), 0.05);
    let b = map.bounds();
    assert_eq!(b.min, Point::new(-10.0, -5.0));
    assert!((b.max.x - (-10.0 + 0.15)).abs() < 1e-12 && (b.max.y - (-5.0 + 0.1)).abs() < 1e-12);
    // Pixel (0, 0) (top-left, black) covers x in [-10, -9.95], y in [-4.95, -4.9]: occupied.
    assert!(map.point_in_obstacle(Point::new(-9.975, -4.925)));
    // Pixel (1, 0) is free; pixel (2, 0) is unknown, counted as an obstacle.
    assert!(!map.point_in_obstacle(Point::new(-9.925, -4.925)));
    assert!(map.point_in_obstacle(Point::new(-9.875, -4.925)));
    assert!(!map.point_in_obstacle(Point::new(-9.975, -4.975)));
    let g = map.occupancy().unwrap();
    assert_eq!(g.cells(), &[true, false, true, false, false, false]);
    // negate: white is occupied.
    std::fs::write(&yaml, "image: ros.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 1\noccupied_thresh: 0.65\nfree_thresh: 0.196\n").unwrap();
    let neg = ObstacleMap::load(&yaml).unwrap();
    assert_eq!(
        neg.occupancy().unwrap().cells(),
        &[false, true, true, true, true, true]
    );
}

#[test]
fn image_formats_and_threshold() {
    // RGBA PNG: black opaque, black transparent, dark grey, light grey.
    let img = image::RgbaImage::from_fn(4, 1, |x, _| match x {
        0 => image::Rgba([0, 0, 0, 255]),
        1 => image::Rgba([0, 0, 0, 0]),
        2 => image::Rgba([100, 100, 100, 255]),
        _ => image::Rgba([200, 200, 200, 255]),
    });
    let path = SCRATCH.path("rgba.png");
    img.save(&path).unwrap();
    assert_eq!(cells_of(&path), [true, false, true, false]);
    let strict = ObstacleMap::load_with(
        &path,
        &LoadOptions {
            threshold: 50,
            ..LoadOptions::default()
        },
    )
    .unwrap();
    assert_eq!(
        strict.occupancy().unwrap().cells(),
        &[true, false, false, false]
    );
    // RGB BMP.
    let rgb = image::RgbImage::from_fn(2, 2, |x, y| {
        if x == y {
            image::Rgb([0, 0, 0])
        } else {
            image::Rgb([255, 255, 255])
        }
    });
    let path = SCRATCH.path("rgb.bmp");
    rgb.save(&path).unwrap();
    assert_eq!(cells_of(&path), [true, false, false, true]);
    assert_eq!(ObstacleMap::load(&path).unwrap().stats().regions, 1);
    // A 1-bit BMP (palette black/white), 2 x 2: top row "#.", bottom row ".#".
    let mut bmp = Vec::new();
    let row_bytes = 4u32; // padded
    let data_off = 14 + 40 + 8;
    let size = data_off + row_bytes * 2;
    bmp.extend_from_slice(b"BM");
    bmp.extend_from_slice(&size.to_le_bytes());
    bmp.extend_from_slice(&[0, 0, 0, 0]);
    bmp.extend_from_slice(&data_off.to_le_bytes());
    bmp.extend_from_slice(&40u32.to_le_bytes());
    bmp.extend_from_slice(&2i32.to_le_bytes());
    bmp.extend_from_slice(&2i32.to_le_bytes()); // bottom-up
    bmp.extend_from_slice(&1u16.to_le_bytes());
    bmp.extend_from_slice(&1u16.to_le_bytes());
    bmp.extend_from_slice(&[0; 4]);
    bmp.extend_from_slice(&(row_bytes * 2).to_le_bytes());
    bmp.extend_from_slice(&[0; 8]);
    bmp.extend_from_slice(&2u32.to_le_bytes());
    bmp.extend_from_slice(&[0; 4]);
    bmp.extend_from_slice(&[0, 0, 0, 0, 255, 255, 255, 0]); // palette: 0 black, 1 white
    bmp.extend_from_slice(&[0b1000_0000, 0, 0, 0]); // bottom row: white, black
    bmp.extend_from_slice(&[0b0100_0000, 0, 0, 0]); // top row: black, white
    let map = ObstacleMap::from_image_bytes(&bmp, &LoadOptions::default()).unwrap();
    assert_eq!(
        map.occupancy().unwrap().cells(),
        &[true, false, false, true]
    );
    // 8-bit PGM.
    let mut pgm = b"P5\n2 1\n255\n".to_vec();
    pgm.extend_from_slice(&[10, 250]);
    let map = ObstacleMap::from_image_bytes(&pgm, &LoadOptions::default()).unwrap();
    assert_eq!(map.occupancy().unwrap().cells(), &[true, false]);
}

#[test]
fn errors_are_typed_with_clear_messages() {
    let missing = ObstacleMap::load("no/such/map.png").unwrap_err();
    assert!(matches!(missing, MapError::NotFound { .. }));
    assert!(missing.to_string().contains("no/such/map.png"));

    let unsupported = ObstacleMap::load("map.gif").unwrap_err();
    assert!(
        matches!(unsupported, MapError::UnsupportedFormat { .. }),
        "{unsupported}"
    );

    let e = SCRATCH
        .load("corrupt.png", b"\x89PNG\r\n\x1a\nthis is not a png")
        .unwrap_err();
    assert!(matches!(e, MapError::Image { .. }), "{e}");
    assert!(e.to_string().contains("corrupt.png"));

    let garbage = ObstacleMap::from_image_bytes(b"hello", &LoadOptions::default()).unwrap_err();
    assert!(matches!(garbage, MapError::Image { .. }), "{garbage}");

    let zero = ObstacleMap::from_image_bytes(b"P5\n0 0\n255\n", &LoadOptions::default());
    assert!(
        matches!(
            zero,
            Err(MapError::EmptyImage { .. } | MapError::Image { .. })
        ),
        "{zero:?}"
    );

    let e = SCRATCH.load_error("bad.yaml", "image: [unclosed\nresolution: : :\n");
    assert!(matches!(e, MapError::Yaml { .. }), "{e}");

    let e = SCRATCH.load_error("nores.yaml", "image: x.pgm\norigin: [0, 0, 0]\n");
    assert!(e.to_string().contains("resolution"), "{e}");

    let e = SCRATCH.load_error(
        "missing_img.yaml",
        "image: nowhere.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n",
    );
    assert!(matches!(e, MapError::MissingRosImage { .. }), "{e}");
    assert!(e.to_string().contains("nowhere.pgm"));

    for res in ["0", "-1", ".nan", "1e300"] {
        let y = SCRATCH.path("badres.yaml");
        std::fs::write(
            &y,
            format!("image: nowhere.pgm\nresolution: {res}\norigin: [0, 0, 0]\n"),
        )
        .unwrap();
        let e = ObstacleMap::load(&y).unwrap_err();
        assert!(matches!(e, MapError::BadResolution { .. }), "{res}: {e}");
    }
    assert!(matches!(
        ObstacleMap::from_mask(2, 2, &[false; 4], f64::NAN, [0.0, 0.0]),
        Err(MapError::BadResolution { .. })
    ));

    let rotated = SCRATCH.path("rot.yaml");
    std::fs::write(
        &rotated,
        "image: ros.pgm\nresolution: 0.05\norigin: [0, 0, 0.5]\n",
    )
    .unwrap();
    assert!(matches!(
        ObstacleMap::load(&rotated),
        Err(MapError::UnsupportedRos { .. })
    ));

    assert!(matches!(
        ObstacleMap::from_mask(0, 3, &[], 1.0, [0.0, 0.0]),
        Err(MapError::BadSize { .. })
    ));
    assert!(matches!(
        ObstacleMap::from_mask(2, 2, &[true; 3], 1.0, [0.0, 0.0]),
        Err(MapError::MaskSize { .. })
    ));

    let e = ObstacleMap::from_json_str("{\"width\": 10").unwrap_err();
    assert!(matches!(e, MapError::Json { .. }));
    let e = ObstacleMap::from_json_str(
        r#"{"width": 10, "height": 10, "obstacles": [{"exterior": [[0,0],[1,1]]}]}"#,
    )
    .unwrap_err();
    assert!(matches!(e, MapError::BadPolygon { index: 0, .. }), "{e}");
    let e =
        ObstacleMap::from_json_str(r#"{"width": 0, "height": 10, "obstacles": []}"#).unwrap_err();
    assert!(matches!(e, MapError::BadSize { .. }), "{e}");
}

#[test]
fn polygon_maps_with_holes_answer_queries() {
    let text = r#"{"width": 10, "height": 10, "obstacles": [
        {"exterior": [[2,2],[8,2],[8,8],[2,8]], "holes": [[[4,4],[4,6],[6,6],[6,4]]]},
        {"exterior": [[0,9],[1,9.5],[0,10]]}
    ]}"#;
    let map = ObstacleMap::from_json_str(text).unwrap();
    assert!(map.occupancy().is_none());
    assert!(map.point_in_obstacle(Point::new(3.0, 3.0)));
    assert!(!map.point_in_obstacle(Point::new(5.0, 5.0)));
    assert!(!map.point_in_obstacle(Point::new(2.0, 5.0)));
    // Through the ring: walls 2 + 2 long.
    assert!(
        (map.segment_inside_length(Point::new(0.0, 5.0), Point::new(10.0, 5.0)) - 4.0).abs()
            < 1e-12
    );
    assert!(map.segment_collides(Point::new(0.0, 5.0), Point::new(10.0, 5.0)));
    assert!(!map.segment_collides(Point::new(2.0, 0.0), Point::new(2.0, 10.0)));
    let c = map.segment_clearance(Point::new(4.5, 5.0), Point::new(5.5, 5.0));
    assert!((c.distance - 0.5).abs() < 1e-12);
    let c = map.segment_clearance(Point::new(9.0, 0.0), Point::new(9.0, 1.0));
    assert!((c.distance - (1.0f64 + 1.0).sqrt()).abs() < 1e-12);
}
