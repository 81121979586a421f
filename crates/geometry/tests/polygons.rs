//! Polygonization: coverage, exact areas, degenerate maps, and the JSON round trip.

mod common;

use common::{bundled, maps_dir, mask_map, Rng};
use imoabc_geometry::dev::raster_reference::PixelReference;
use imoabc_geometry::{ring_area, ObstacleMap, Point, Polygon};

/// Even-odd point-in-polygon over all rings (independent of the pieces).
fn in_polygons(polys: &[Polygon], p: Point) -> bool {
    let mut inside = false;
    for poly in polys {
        for ring in std::iter::once(&poly.exterior).chain(poly.holes.iter()) {
            for i in 0..ring.len() {
                let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
                if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)
                {
                    inside = !inside;
                }
            }
        }
    }
    inside
}

fn check_coverage(map: &ObstacleMap) {
    let g = map.occupancy().unwrap();
    let (w, h) = (g.width(), g.height());
    for row in 0..h {
        for col in 0..w {
            let (min, max) = g.cell_box(col as i64, (h - 1 - row) as i64);
            let centre = Point::new(0.5 * (min.x + max.x), 0.5 * (min.y + max.y));
            let obstacle = g.is_obstacle(col, row);
            assert_eq!(
                in_polygons(map.polygons(), centre),
                obstacle,
                "polygons at pixel ({col}, {row})"
            );
            assert_eq!(
                map.point_in_obstacle(centre),
                obstacle,
                "pieces at pixel ({col}, {row})"
            );
        }
    }
    // Exact areas: polygons and pieces both cover exactly the obstacle pixels.
    let cell = g.resolution() * g.resolution();
    let want = g.obstacle_count() as f64 * cell;
    let poly_area: f64 = map.polygons().iter().map(Polygon::area).sum();
    assert!(
        (poly_area - want).abs() < 1e-6 * (1.0 + want),
        "polygon area {poly_area} vs {want}"
    );
    let piece_area: f64 = map.pieces().iter().map(|p| ring_area(p.points())).sum();
    assert!(
        (piece_area - want).abs() < 1e-6 * (1.0 + want),
        "piece area {piece_area} vs {want}"
    );
    // Orientation: exteriors counter-clockwise, holes clockwise.
    for poly in map.polygons() {
        assert!(ring_area(&poly.exterior) > 0.0);
        assert!(poly.holes.iter().all(|h| ring_area(h) < 0.0));
    }
}

#[test]
fn bundled_maps_are_covered_exactly() {
    for (_, map) in bundled() {
        check_coverage(&map);
    }
}

#[test]
fn all_free() {
    let map = mask_map(&["....", "....", "...."]);
    assert_eq!(map.stats().regions, 0);
    assert_eq!(map.stats().pieces, 0);
    let c = map.segment_clearance(Point::new(0.0, 0.0), Point::new(4.0, 3.0));
    assert!(c.distance.is_infinite());
    assert!(!map.segment_collides(Point::new(0.0, 0.0), Point::new(4.0, 3.0)));
    assert_eq!(
        map.segment_inside_length(Point::new(0.0, 0.0), Point::new(4.0, 3.0)),
        0.0
    );
    assert!(map.segment_clearance_at_least(Point::new(0.0, 0.0), Point::new(4.0, 3.0), 1e9));
    assert!(map.polyline_clearance(&[]).distance.is_infinite());
}

#[test]
fn all_obstacle() {
    let map = mask_map(&["####", "####", "####"]);
    let s = map.stats();
    assert_eq!((s.regions, s.holes, s.vertices, s.pieces), (1, 0, 4, 1));
    check_coverage(&map);
    // Along the box's edge beside obstacles: the edge is a wall, its whole length inside.
    assert!(map.segment_collides(Point::new(0.0, 0.0), Point::new(4.0, 0.0)));
    assert_eq!(
        map.segment_inside_length(Point::new(0.0, 0.0), Point::new(4.0, 0.0)),
        4.0
    );
    assert!(
        map.point_in_obstacle(Point::new(0.0, 0.0)),
        "a covered box corner"
    );
    assert!(map.point_on_wall(Point::new(2.0, 3.0)));
    assert!(map.segment_collides(Point::new(0.0, 0.0), Point::new(4.0, 3.0)));
    assert!(
        (map.segment_inside_length(Point::new(0.0, 0.0), Point::new(4.0, 3.0)) - 5.0).abs() < 1e-12
    );
    // A horizontal line through the middle rows lies inside.
    assert_eq!(
        map.segment_inside_length(Point::new(-1.0, 1.0), Point::new(5.0, 1.0)),
        4.0
    );
    assert!(map.point_in_obstacle(Point::new(2.0, 1.0)));
    // On the box's edge beside obstacles: inside (the wall), though it is no pixel's interior.
    assert!(map.point_in_obstacle(Point::new(0.0, 1.0)));
    assert!(
        !map.point_in_obstacle(Point::new(0.0, 1.0)) || map.point_on_wall(Point::new(0.0, 1.0))
    );
}

#[test]
fn single_pixel() {
    let map = mask_map(&["...", ".#.", "..."]);
    let s = map.stats();
    assert_eq!((s.regions, s.vertices, s.pieces), (1, 4, 1));
    check_coverage(&map);
    let p = &map.polygons()[0].exterior;
    assert_eq!(p.len(), 4);
    assert!(p.contains(&Point::new(1.0, 1.0)) && p.contains(&Point::new(2.0, 2.0)));
    // Touching the corner is allowed; the diagonal through the pixel is not.
    assert!(!map.segment_collides(Point::new(0.0, 0.0), Point::new(1.0, 1.0)));
    assert!(map.segment_collides(Point::new(0.0, 0.0), Point::new(3.0, 3.0)));
    assert!(
        (map.segment_inside_length(Point::new(0.0, 0.0), Point::new(3.0, 3.0)) - 2f64.sqrt()).abs()
            < 1e-12
    );
    let c = map.segment_clearance(Point::new(0.0, 0.0), Point::new(0.0, 3.0));
    assert_eq!(c.distance, 1.0);
    assert_eq!(c.on_obstacle.x, 1.0);
}

#[test]
fn diagonal_line_is_one_region_and_blocks_the_gaps() {
    let map = mask_map(&["#....", ".#...", "..#..", "...#.", "....#"]);
    let s = map.stats();
    assert_eq!(s.regions, 1, "diagonal pixels form one region");
    assert_eq!(s.pinches, 4);
    assert_eq!(s.pieces, 5);
    check_coverage(&map);
    // Crossing the line through a pinch point, perpendicular to it: collides, length 0.
    let (a, b) = (Point::new(1.0, 2.0), Point::new(3.0, 4.0)); // passes (2, 3)
    assert!(map.segment_collides(a, b));
    assert_eq!(map.segment_inside_length(a, b), 0.0);
    // Ending at a pinch point also collides (no squeezing over two polyline segments).
    assert!(map.segment_collides(Point::new(1.0, 2.0), Point::new(2.0, 3.0)));
    assert!(map.point_in_obstacle(Point::new(2.0, 3.0)));
    let reference = PixelReference::new(map.occupancy().unwrap());
    assert!(reference.segment_meets_interior(a, b));
    // Parallel to the line, off it: free, at distance sqrt(2).
    assert!(!map.segment_collides(Point::new(0.0, 2.0), Point::new(2.0, 0.0)));
    let c = map.segment_clearance(Point::new(0.0, 2.0), Point::new(2.0, 0.0));
    assert!((c.distance - 2f64.sqrt()).abs() < 1e-12);
}

#[test]
fn obstacle_with_hole() {
    let map = mask_map(&[".....", ".###.", ".#.#.", ".###.", "....."]);
    let s = map.stats();
    assert_eq!((s.regions, s.holes, s.vertices), (1, 1, 8));
    check_coverage(&map);
    // The hole is free space: a segment inside it is free, and its clearance is the gap.
    let c = map.segment_clearance(Point::new(2.5, 2.5), Point::new(2.5, 2.5));
    assert!((c.distance - 0.5).abs() < 1e-12);
    assert!(!map.point_in_obstacle(Point::new(2.5, 2.5)));
    assert!(!map.segment_collides(Point::new(2.0, 2.0), Point::new(3.0, 3.0)));
    // Seams between stacked rectangles are inside: a segment along one collides.
    // y = 3 is between the ring's top row and its middle row.
    assert!(map.segment_collides(Point::new(1.2, 3.0), Point::new(3.8, 3.0)));
    assert!(
        (map.segment_inside_length(Point::new(1.2, 3.0), Point::new(3.8, 3.0)) - 1.6).abs() < 1e-12
    );
    // Its top edge is the outer boundary: touching only.
    assert!(!map.segment_collides(Point::new(1.0, 4.0), Point::new(4.0, 4.0)));
}

#[test]
fn pinch_ring_hole_and_exterior() {
    // A ring closed through a diagonal contact: one region, one hole.
    let map = mask_map(&["##..", "#.#.", ".##.", "...."]);
    let s = map.stats();
    assert_eq!(s.regions, 1);
    assert_eq!(s.holes, 1);
    check_coverage(&map);
}

#[test]
fn obstacles_touching_the_border() {
    let map = mask_map(&["#..#", "....", "##..", "##.#"]);
    let s = map.stats();
    assert_eq!(s.regions, 4);
    check_coverage(&map);
    // Along the box's left edge: a wall beside column 0's obstacles (y in [0, 2] and
    // [3, 4]), free beside its free cell (y in [2, 3]), touching the walls' ends allowed.
    assert!(map.segment_collides(Point::new(0.0, 0.0), Point::new(0.0, 4.0)));
    assert_eq!(
        map.segment_inside_length(Point::new(0.0, 0.0), Point::new(0.0, 4.0)),
        3.0
    );
    assert!(!map.segment_collides(Point::new(0.0, 2.0), Point::new(0.0, 3.0)));
    assert!(map.segment_collides(Point::new(0.0, 1.9), Point::new(0.0, 3.0)));
    assert!(!map.point_in_obstacle(Point::new(0.0, 2.5)));
    assert!(map.point_in_obstacle(Point::new(0.0, 1.5)));
    assert!(map.point_on_wall(Point::new(0.0, 1.5)));
    assert!(!map.point_on_wall(Point::new(0.0, 2.0)));
    // The corners (4, 0) and (4, 4) belong to obstacle cells: inside.
    assert!(map.point_in_obstacle(Point::new(4.0, 0.0)));
    assert!(map.point_in_obstacle(Point::new(4.0, 4.0)));
    // The top-left corner cell (y in [3, 4]) is an obstacle, the next one free.
    assert!(!map.segment_collides(Point::new(1.0, 4.0), Point::new(3.0, 4.0)));
    assert!(map.segment_collides(Point::new(0.5, 4.0), Point::new(3.0, 4.0)));
    assert!(map.segment_collides(Point::new(0.5, -1.0), Point::new(0.5, 5.0)));
    assert!(map.point_in_box(Point::new(4.0, 4.0)));
    assert!(!map.point_in_box(Point::new(4.0001, 4.0)));
    assert!(
        (map.segment_outside_box_length(Point::new(-1.0, 1.0), Point::new(5.0, 1.0)) - 2.0).abs()
            < 1e-12
    );
    assert!(map.segment_leaves_box(Point::new(-1.0, 1.0), Point::new(3.0, 1.0)));
    assert_eq!(
        map.segment_outside_box_length(Point::new(1.0, 1.0), Point::new(3.0, 2.0)),
        0.0
    );
}

#[test]
fn json_round_trip_gives_same_answers() {
    let mut rng = Rng(5);
    for (name, map) in bundled() {
        let text = map.to_json_string();
        let back = ObstacleMap::from_json_str(&text).unwrap();
        let area: f64 = back.pieces().iter().map(|p| ring_area(p.points())).sum();
        assert!(
            (area - map.stats().obstacle_cells as f64).abs() < 1e-9,
            "{name}: piece area {area}"
        );
        assert_eq!(back.stats().regions, map.stats().regions);
        assert_eq!(back.stats().vertices, map.stats().vertices);
        assert_eq!(back.bounds(), map.bounds());
        for _ in 0..300 {
            let (a, b) = (rng.point(100.0, 100.0), rng.point(100.0, 100.0));
            assert_eq!(
                back.segment_collides(a, b),
                map.segment_collides(a, b),
                "{name}: {a} -> {b}"
            );
            let (l0, l1) = (
                back.segment_inside_length(a, b),
                map.segment_inside_length(a, b),
            );
            assert!(
                (l0 - l1).abs() < 1e-9,
                "{name}: inside {l0} vs {l1} for {a} -> {b}"
            );
            let (d0, d1) = (
                back.segment_clearance(a, b).distance,
                map.segment_clearance(a, b).distance,
            );
            assert!((d0 - d1).abs() < 1e-9, "{name}: clearance {d0} vs {d1}");
            assert_eq!(
                back.point_in_obstacle(a),
                map.point_in_obstacle(a),
                "{name}: point {a}"
            );
        }
    }
}

#[test]
fn polygon_json_example_loads() {
    let map = ObstacleMap::load(maps_dir().join("polygons.json")).unwrap();
    let s = map.stats();
    assert_eq!(s.holes, 1);
    assert!(s.pieces >= s.regions);
    // The ring's hole (centre (50, 50)) is free; its wall is not.
    assert!(!map.point_in_obstacle(Point::new(50.0, 50.0)));
    assert!(map.point_in_obstacle(Point::new(41.0, 50.0)));
    let area: f64 = map.pieces().iter().map(|p| ring_area(p.points())).sum();
    let want: f64 = map.polygons().iter().map(Polygon::area).sum();
    assert!((area - want).abs() < 1e-9);
}

#[test]
fn svg_and_summary() {
    let (_, map) = bundled().remove(0);
    let svg = map.render_svg();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    assert_eq!(svg.matches("<path").count(), map.stats().regions);
    let text = map.summary();
    assert!(text.contains("regions") && text.contains("convex pieces"));
}

/// 256 cases unless `PROPTEST_CASES` asks for more (the long campaign).
fn round_trip_config() -> proptest::test_runner::Config {
    let mut c = proptest::test_runner::Config::default();
    if std::env::var_os("PROPTEST_CASES").is_none() {
        c.cases = 256;
    }
    c
}

proptest::proptest! {
    #![proptest_config(round_trip_config())]

    /// Random masks survive the JSON round trip with every obstacle (an island
    /// touching its hole's outline at a pinch used to be dropped).
    #[test]
    fn random_masks_survive_the_json_round_trip(
        w in 1usize..9,
        h in 1usize..9,
        bits in proptest::collection::vec(proptest::bool::ANY, 64),
    ) {
        let mask: Vec<bool> = bits[..w * h].to_vec();
        let raster = ObstacleMap::from_mask(w, h, &mask, 1.0, [0.0, 0.0]).unwrap();
        let back = ObstacleMap::from_json_str(&raster.to_json_string()).unwrap();
        let area: f64 = back.pieces().iter().map(|p| ring_area(p.points())).sum();
        proptest::prop_assert!((area - raster.stats().obstacle_cells as f64).abs() < 1e-9);
        for row in 0..h {
            for col in 0..w {
                let c = Point::new(col as f64 + 0.5, (h - 1 - row) as f64 + 0.5);
                proptest::prop_assert_eq!(back.point_in_obstacle(c), mask[row * w + col]);
            }
        }
    }
}

/// The box's edge on a polygon map: an obstacle that touches a side at one corner makes
/// that point an edge pinch (on the wall: a route along the edge may not pass it), a
/// polygon edge along a side makes a wall, and a pinch between two polygons inside the
/// box is a pinch but not on the wall.
#[test]
fn polygon_maps_wall_the_box_edge_where_obstacles_touch_it() {
    let json = r#"{"width": 10, "height": 10, "obstacles": [
        {"exterior": [[0, 5], [2, 4], [2, 6]]},
        {"exterior": [[4, 0], [6, 0], [5, 2]]},
        {"exterior": [[4, 4], [5, 5], [4, 5]]},
        {"exterior": [[5, 5], [6, 5], [6, 6]]},
        {"exterior": [[10, 2], [8, 3], [8, 1]]},
        {"exterior": [[8, 10], [7, 8], [9, 8]]}
    ]}"#;
    let map = ObstacleMap::from_json_str(json).unwrap();
    let p = |x: f64, y: f64| Point::new(x, y);
    // The edge pinch at (0, 5): on the wall, inside for collision, and in the way.
    assert!(map.point_on_wall(p(0.0, 5.0)));
    assert!(map.point_in_obstacle(p(0.0, 5.0)));
    assert!(map.segment_collides(p(0.0, 3.0), p(0.0, 7.0)));
    assert!(!map.segment_collides(p(0.0, 3.0), p(0.0, 4.9)));
    // The wall along the bottom side, x in (4, 6).
    assert!(map.point_on_wall(p(5.0, 0.0)));
    assert!(!map.point_on_wall(p(3.0, 0.0)));
    assert!(map.segment_collides(p(3.0, 0.0), p(7.0, 0.0)));
    assert!((map.segment_inside_length(p(3.0, 0.0), p(7.0, 0.0)) - 2.0).abs() < 1e-12);
    // Edge pinches on the right side and the top.
    assert!(map.point_on_wall(p(10.0, 2.0)));
    assert!(map.point_on_wall(p(8.0, 10.0)));
    assert!(map.segment_collides(p(10.0, 1.0), p(10.0, 3.0)));
    assert!(map.segment_collides(p(7.0, 10.0), p(9.0, 10.0)));
    // Two triangles touching at (5, 5) inside the box: a pinch, not a wall.
    assert!(map.point_in_obstacle(p(5.0, 5.0)));
    assert!(!map.point_on_wall(p(5.0, 5.0)));
    // Clearance ignores the edge: the corner (0, 0) is 4 from the triangle at (4, 0).
    let c = map.segment_clearance(p(0.0, 0.0), p(0.0, 0.0)).distance;
    assert!((c - 4.0).abs() < 1e-12, "{c}");
}
