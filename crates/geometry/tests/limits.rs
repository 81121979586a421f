//! The size limits are overridable. One test in its own binary, because the
//! limits are process-wide.

use imoabc_geometry::{limits, Limits, MapError, ObstacleMap, MAX_CELLS};

fn too_large(result: Result<ObstacleMap, MapError>) -> (u64, u64) {
    match result {
        Err(MapError::TooLarge { got, limit, .. }) => (got, limit),
        Err(MapError::MovingAi { reason, .. }) if reason.contains("more than the limit") => (0, 0),
        other => panic!("expected TooLarge, got {:?}", other.err()),
    }
}

#[test]
fn lowered_and_raised_limits_apply_to_every_loader() {
    let defaults = limits();
    assert_eq!(defaults, Limits::default());
    assert_eq!(defaults.max_cells, MAX_CELLS);

    limits::set(Limits {
        max_cells: 99,
        max_polygons: 1,
        max_polygon_vertices: 7,
    });
    // Masks, images, Moving AI text and polygon JSON all see the lowered limits.
    assert_eq!(
        too_large(ObstacleMap::from_mask(10, 10, &[false; 100], 1.0, [0.0; 2])),
        (100, 99)
    );
    let pgm = [b"P5\n10 10\n255\n".as_slice(), &[255u8; 100]].concat();
    let options = imoabc_geometry::LoadOptions::default();
    assert_eq!(
        too_large(ObstacleMap::from_image_bytes(&pgm, &options)),
        (100, 99)
    );
    let octile = format!(
        "type octile\nheight 10\nwidth 10\nmap\n{}",
        "..........\n".repeat(10)
    );
    too_large(ObstacleMap::from_movingai_str(&octile));
    let square = |x: f64| {
        format!(
            "{{\"exterior\": [[{x},1],[{},1],[{},2],[{x},2]]}}",
            x + 1.0,
            x + 1.0
        )
    };
    let two = format!(
        "{{\"width\": 10, \"height\": 10, \"obstacles\": [{}, {}]}}",
        square(1.0),
        square(5.0)
    );
    assert_eq!(too_large(ObstacleMap::from_json_str(&two)), (2, 1));
    let one = format!(
        "{{\"width\": 10, \"height\": 10, \"obstacles\": [{}]}}",
        square(1.0)
    );
    assert!(ObstacleMap::from_json_str(&one).is_ok());
    // Just at the cell limit loads.
    assert!(ObstacleMap::from_mask(11, 9, &[false; 99], 1.0, [0.0; 2]).is_ok());

    // Raised above the default: a map over MAX_CELLS passes the size check (checked on a
    // Moving AI header, so that nothing of that size is allocated).
    limits::set(Limits {
        max_cells: MAX_CELLS * 4,
        ..defaults
    });
    let huge = format!(
        "type octile\nheight {}\nwidth {}\nmap\n",
        1 << 14,
        (1 << 14) + 1
    );
    // Over the default, under the raised limit: the header passes, the missing rows fail.
    match ObstacleMap::from_movingai_str(&huge) {
        Err(MapError::MovingAi { reason, .. }) => {
            assert!(!reason.contains("limit"), "{reason}")
        }
        other => panic!("expected a Moving AI error, got {:?}", other.err()),
    }
    limits::set(defaults);
    match ObstacleMap::from_movingai_str(&huge) {
        Err(MapError::MovingAi { reason, .. }) => {
            assert!(
                reason.contains(&format!("more than the limit of {MAX_CELLS} cells")),
                "{reason}"
            )
        }
        other => panic!("expected a Moving AI error, got {:?}", other.err()),
    }
}
