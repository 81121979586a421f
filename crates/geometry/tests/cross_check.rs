//! Every query against the brute-force pixel reference (which never looks at the polygons).

mod common;

use common::{bundled, Rng};
use imoabc_geometry::dev::raster_reference::PixelReference;
use imoabc_geometry::{ObstacleMap, Point};
use proptest::prelude::*;

/// Compares the map with the reference on one segment; returns a description of any mismatch.
fn compare(
    map: &ObstacleMap,
    reference: &PixelReference,
    a: Point,
    b: Point,
) -> Result<(), String> {
    let collides = map.segment_collides(a, b);
    let ref_collides = reference.segment_meets_interior(a, b);
    if collides != ref_collides {
        return Err(format!(
            "collides {collides} vs reference {ref_collides} for {a} -> {b}"
        ));
    }
    let c = map.segment_clearance(a, b);
    let ref_d = reference.segment_distance(a, b);
    // A pinch point is an obstacle point: a segment through one collides and has clearance 0.
    if map.segment_touches_pinch(a, b) && !(ref_collides && ref_d == 0.0) {
        return Err(format!(
            "touches a pinch point but the reference says collides {ref_collides}, distance {ref_d}: {a} -> {b}"
        ));
    }
    let same =
        (c.distance.is_infinite() && ref_d.is_infinite()) || (c.distance - ref_d).abs() <= 1e-9;
    if !same {
        return Err(format!(
            "distance {} vs reference {ref_d} for {a} -> {b}",
            c.distance
        ));
    }
    // The threshold query agrees with the distance just below and above it (its
    // distance-transform shortcut must never refuse a segment that keeps the clearance).
    if ref_d.is_finite() && ref_d > 1e-6 {
        for (c_asked, want) in [(ref_d * (1.0 - 1e-6), true), (ref_d * (1.0 + 1e-6), false)] {
            if map.segment_clearance_at_least(a, b, c_asked) != want {
                return Err(format!(
                    "clearance_at_least({c_asked}) is {} for distance {ref_d}, {a} -> {b}",
                    !want
                ));
            }
        }
    }
    if c.distance.is_finite() {
        // The reported points realise the distance and lie on the segment.
        let realised = (c.on_segment - c.on_obstacle).norm();
        if (realised - c.distance).abs() > 1e-9 {
            return Err(format!(
                "nearest points {realised} apart, distance {}",
                c.distance
            ));
        }
        let ab = b - a;
        let w = c.on_segment - a;
        if (ab.x * w.y - ab.y * w.x).abs() > 1e-9 * (1.0 + ab.norm_squared()) {
            return Err(format!(
                "nearest point {} not on segment {a} -> {b}",
                c.on_segment
            ));
        }
        if reference.segment_distance(c.on_obstacle, c.on_obstacle) > 1e-9 {
            return Err(format!(
                "nearest obstacle point {} is not on an obstacle",
                c.on_obstacle
            ));
        }
    }
    // The closed box is convex: a segment leaves it exactly when an end lies outside.
    let bb = map.bounds();
    let out = |p: Point| p.x < bb.min.x || p.x > bb.max.x || p.y < bb.min.y || p.y > bb.max.y;
    if map.segment_leaves_box(a, b) != (out(a) || out(b)) {
        return Err(format!(
            "segment_leaves_box is {} for {a} -> {b}",
            !(out(a) || out(b))
        ));
    }
    let at_least = map.segment_clearance_at_least(a, b, 2.0);
    if at_least != (ref_d >= 2.0) {
        return Err(format!(
            "clearance_at_least(2) {at_least} but reference distance {ref_d}"
        ));
    }
    let len = map.segment_inside_length(a, b);
    let ref_len = reference.segment_inside_length(a, b);
    if (len - ref_len).abs() > 1e-9 {
        return Err(format!(
            "inside length {len} vs reference {ref_len} for {a} -> {b}"
        ));
    }
    Ok(())
}

#[test]
fn bundled_maps_match_reference_on_random_segments() {
    let mut rng = Rng(20240611);
    for (name, map) in bundled() {
        let reference = PixelReference::new(map.occupancy().unwrap());
        for _ in 0..150 {
            let a = rng.point(100.0, 100.0);
            // Mix long segments with short ones (the planner's typical step).
            let b = if rng.unit() < 0.5 {
                rng.point(100.0, 100.0)
            } else {
                Point::new(a.x + rng.range(-8.0, 8.0), a.y + rng.range(-8.0, 8.0))
            };
            if let Err(e) = compare(&map, &reference, a, b) {
                panic!("{name}: {e}");
            }
        }
    }
}

#[test]
fn bundled_maps_points_match_reference() {
    let mut rng = Rng(7);
    for (name, map) in bundled() {
        let reference = PixelReference::new(map.occupancy().unwrap());
        for _ in 0..300 {
            let p = rng.point(100.0, 100.0);
            assert_eq!(
                map.point_in_obstacle(p),
                reference.point_in_interior(p),
                "{name}: point {p}"
            );
            // The distance transform's bound: never below the exact clearance, and within
            // about two cells of it (three half diagonals, `distance.rs`).
            let (bound, exact) = (
                map.clearance_upper_bound(p),
                reference.segment_distance(p, p),
            );
            assert!(
                bound >= exact - 1e-9 && bound <= exact + 1.5 * std::f64::consts::SQRT_2 + 1e-9,
                "{name}: point {p}: bound {bound}, clearance {exact}"
            );
        }
    }
}

#[test]
fn polyline_clearance_is_min_over_segments() {
    let mut rng = Rng(99);
    for (name, map) in bundled() {
        for _ in 0..15 {
            let pts: Vec<Point> = (0..6).map(|_| rng.point(100.0, 100.0)).collect();
            let c = map.polyline_clearance(&pts);
            let reference = PixelReference::new(map.occupancy().unwrap());
            let want = pts
                .windows(2)
                .map(|w| reference.segment_distance(w[0], w[1]))
                .fold(f64::INFINITY, f64::min);
            assert!(
                (c.distance - want).abs() <= 1e-9,
                "{name}: {} vs {want}",
                c.distance
            );
            let collides = reference.polyline_meets_interior(&pts);
            let inside: f64 = pts
                .windows(2)
                .map(|w| reference.segment_inside_length(w[0], w[1]))
                .sum();
            assert_eq!(map.polyline_collides(&pts), collides, "{name}");
            assert!(
                (map.polyline_inside_length(&pts) - inside).abs() <= 1e-9,
                "{name}"
            );
        }
    }
}

/// Free polylines too: random walks of short steps that meet no obstacle, so that the
/// minimum is over positive distances and a later segment must beat an earlier one (the
/// search of each segment is limited by the best distance so far).
#[test]
fn free_polyline_clearance_is_min_over_segments() {
    let mut rng = Rng(314);
    let mut later_wins = 0;
    for (name, map) in bundled() {
        let reference = PixelReference::new(map.occupancy().unwrap());
        let mut walks = 0;
        while walks < 25 {
            // A free walk starts in the map box (outside it counts as obstacle).
            let start = rng.point(100.0, 100.0);
            let mut pts = vec![Point::new(
                start.x.clamp(0.0, 100.0),
                start.y.clamp(0.0, 100.0),
            )];
            while pts.len() < 7 {
                let p = *pts.last().unwrap();
                let q = Point::new(
                    (p.x + rng.range(-6.0, 6.0)).clamp(0.0, 100.0),
                    (p.y + rng.range(-6.0, 6.0)).clamp(0.0, 100.0),
                );
                if reference.segment_distance(p, q) > 0.0 && !reference.segment_meets_interior(p, q)
                {
                    pts.push(q);
                } else if rng.unit() < 0.1 {
                    break;
                }
            }
            if pts.len() < 7 {
                continue;
            }
            walks += 1;
            let d: Vec<f64> = pts
                .windows(2)
                .map(|w| reference.segment_distance(w[0], w[1]))
                .collect();
            let want = d.iter().copied().fold(f64::INFINITY, f64::min);
            later_wins += usize::from(d[0] > want);
            for route in [pts.clone(), pts.iter().rev().copied().collect()] {
                assert!(!map.polyline_collides(&route), "{name}: {route:?}");
                assert_eq!(map.polyline_inside_length(&route), 0.0, "{name}: {route:?}");
                let c = map.polyline_clearance(&route);
                assert!(
                    (c.distance - want).abs() <= 1e-9,
                    "{name}: {} vs {want} for {route:?}",
                    c.distance
                );
            }
        }
    }
    assert!(
        later_wins > 20,
        "{later_wins} walks whose nearest segment is not the first"
    );
}

/// An empty polyline collides with nothing; a single point collides where it is inside.
#[test]
fn polylines_of_no_segment() {
    let map = pinch_at_10_1_map();
    assert!(!map.polyline_collides(&[]));
    assert_eq!(map.polyline_inside_length(&[]), 0.0);
    let (inside, free) = (Point::new(7.5, 1.5), Point::new(2.5, 1.5));
    assert!(map.point_in_obstacle(inside) && !map.point_in_obstacle(free));
    assert!(map.polyline_collides(&[inside]));
    assert!(!map.polyline_collides(&[free]));
}

/// A random small map: cells obstacle with the given density.
fn random_mask() -> impl Strategy<Value = (usize, usize, Vec<bool>)> {
    (1usize..12, 1usize..12, 0.0f64..0.8).prop_flat_map(|(w, h, p)| {
        let cells = proptest::collection::vec(proptest::bool::weighted(p.max(0.01)), w * h);
        (Just(w), Just(h), cells)
    })
}

fn coord(extent: usize) -> impl Strategy<Value = f64> {
    let e = extent as f64;
    prop_oneof![
        (-1.0..e + 1.0),
        (-1i32..=(extent as i32 + 1)).prop_map(f64::from),
        (-2i32..=(2 * extent as i32 + 2)).prop_map(|v| f64::from(v) / 2.0),
    ]
}

/// 300 cases unless `PROPTEST_CASES` asks for more (the long campaign, `scripts/proptest-long.sh`).
fn config() -> ProptestConfig {
    let mut c = ProptestConfig::default();
    if std::env::var_os("PROPTEST_CASES").is_none() {
        c.cases = 300;
    }
    c
}

/// An 11 x 2 mask (row 0 first) whose corner (10, 1) is a pinch between the
/// obstacle cells (9, row 0) and (10, row 1).
fn pinch_at_10_1_map() -> ObstacleMap {
    let t = true;
    let f = false;
    #[rustfmt::skip]
    let mask = [f, f, f, f, f, f, t, t, t, t, f,
                f, t, t, f, f, f, t, t, f, f, t];
    ObstacleMap::from_mask(11, 2, &mask, 1.0, [0.0, 0.0]).unwrap()
}

/// Segments longer than the grid walk takes (96 cells) go to the rectangles, and on a
/// raster the seams are horizontal: the rows where two rectangles of one obstacle meet.
/// Long horizontal segments on every row of a block made of rectangles of different
/// widths run along those seams, inside the obstacle, and must count them.
#[test]
fn long_segments_along_raster_seams_match_reference() {
    let (w, h) = (240, 12);
    // Rows 2..10 are obstacle over columns that change from row to row, so the block is
    // cut into rectangles stacked on top of each other.
    let mask: Vec<bool> = (0..h)
        .flat_map(|row| {
            (0..w).map(move |col| (2..10).contains(&row) && col >= 5 + 3 * row && col < 230 - row)
        })
        .collect();
    let map = ObstacleMap::from_mask(w, h, &mask, 1.0, [0.0, 0.0]).unwrap();
    let reference = PixelReference::new(map.occupancy().unwrap());
    let mut inside = 0.0;
    for y in 0..=h {
        for (x0, x1) in [(0.0, 240.0), (20.5, 200.25), (35.0, 227.0)] {
            let (a, b) = (Point::new(x0, y as f64), Point::new(x1, y as f64));
            compare(&map, &reference, a, b).unwrap_or_else(|e| panic!("row {y}: {e}"));
            inside += map.segment_inside_length(a, b);
        }
    }
    assert!(
        inside > 1000.0,
        "the segments run inside the block: {inside}"
    );
}

/// A limit at or below zero, or NaN, asks for nothing: no clearance is below it, and
/// every segment's clearance is at least it, even a segment through an obstacle.
#[test]
fn limits_at_or_below_zero_and_nan_ask_for_nothing() {
    let map = pinch_at_10_1_map();
    let reference = PixelReference::new(map.occupancy().unwrap());
    let (a, b) = (Point::new(0.5, 1.5), Point::new(10.5, 1.5));
    assert!(reference.segment_meets_interior(a, b));
    for limit in [0.0, -1.0, -0.25, f64::NAN, f64::NEG_INFINITY] {
        assert_eq!(
            map.segment_clearance_within(a, b, limit),
            None,
            "limit {limit}"
        );
        assert_eq!(
            map.segment_distance_below(a, b, limit),
            None,
            "limit {limit}"
        );
        assert!(map.segment_clearance_at_least(a, b, limit), "limit {limit}");
    }
    // The same segment against positive limits: it collides, so its clearance is 0.
    assert_eq!(map.segment_distance_below(a, b, 0.5), Some(0.0));
    assert!(!map.segment_clearance_at_least(a, b, 0.5));
}

/// Regression (found by `random_maps_match_reference`): a segment that ends exactly on a
/// pinch corner collides, even when rebuilding its end as `a + (b − a)` rounds off it.
#[test]
fn segment_ending_exactly_on_a_pinch_corner_collides() {
    let map = pinch_at_10_1_map();
    let reference = PixelReference::new(map.occupancy().unwrap());
    let a = Point::new(7.0, -0.6561993166647443);
    let b = Point::new(10.0, 1.0);
    assert!(reference.segment_meets_interior(a, b));
    assert!(map.segment_collides(a, b));
    assert!(map.segment_collides(b, a));
    assert!(map.segment_touches_pinch(a, b));
    compare(&map, &reference, a, b).unwrap();
}

/// Two segments that each only touch the pinch corner squeeze through it together: the
/// polyline collides, has no inside length, and each half collides too.
#[test]
fn polyline_through_a_pinch_corner_collides() {
    let map = pinch_at_10_1_map();
    let reference = PixelReference::new(map.occupancy().unwrap());
    let route = [
        Point::new(9.5, 0.2),
        Point::new(10.0, 1.0),
        Point::new(10.6, 1.7),
    ];
    for w in route.windows(2) {
        assert!(reference.segment_meets_interior(w[0], w[1]));
        assert!(map.segment_collides(w[0], w[1]));
        assert_eq!(map.segment_inside_length(w[0], w[1]), 0.0);
    }
    assert!(map.polyline_collides(&route));
    assert_eq!(map.polyline_inside_length(&route), 0.0);
    assert!(map.point_in_obstacle(Point::new(10.0, 1.0)));
    // Ending one ulp above the corner, on the free cell's edge, agrees with the reference too.
    let off = Point::new(10.0, f64::from_bits(1.0f64.to_bits() + 1));
    compare(&map, &reference, route[0], off).unwrap();
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn random_maps_match_reference((w, h, mask, segs) in random_mask().prop_flat_map(|(w, h, mask)| {
        let seg = ((coord(w), coord(h)), (coord(w), coord(h)));
        (Just(w), Just(h), Just(mask), proptest::collection::vec(seg, 20))
    })) {
        let map = ObstacleMap::from_mask(w, h, &mask, 1.0, [0.0, 0.0]).unwrap();
        let reference = PixelReference::new(map.occupancy().unwrap());
        for ((ax, ay), (bx, by)) in segs {
            let (a, b) = (Point::new(ax, ay), Point::new(bx, by));
            if let Err(e) = compare(&map, &reference, a, b) {
                prop_assert!(false, "{}x{} map {:?}: {}", w, h, mask, e);
            }
            prop_assert_eq!(map.point_in_obstacle(a), reference.point_in_interior(a), "point {}", a);
        }
    }

    #[test]
    fn bounded_clearance_is_the_clearance_below_its_limit((w, h, mask, segs) in random_mask().prop_flat_map(|(w, h, mask)| {
        let seg = ((coord(w), coord(h)), (coord(w), coord(h)), 0.0f64..6.0);
        (Just(w), Just(h), Just(mask), proptest::collection::vec(seg, 20))
    })) {
        let map = ObstacleMap::from_mask(w, h, &mask, 1.0, [0.0, 0.0]).unwrap();
        for ((ax, ay), (bx, by), limit) in segs {
            let (a, b) = (Point::new(ax, ay), Point::new(bx, by));
            let full = map.segment_clearance(a, b);
            prop_assert_eq!(
                map.segment_distance_below(a, b, limit),
                map.segment_clearance_within(a, b, limit).map(|c| c.distance)
            );
            match map.segment_clearance_within(a, b, limit) {
                Some(c) => {
                    prop_assert!(c.distance < limit, "{} not below {}", c.distance, limit);
                    prop_assert!((c.distance - full.distance).abs() <= 1e-12 * (1.0 + full.distance));
                    prop_assert!(((c.on_segment - c.on_obstacle).norm() - c.distance).abs() <= 1e-9);
                }
                None => prop_assert!(full.distance >= limit * (1.0 - 1e-12), "{} below {}", full.distance, limit),
            }
        }
    }

    #[test]
    fn scaled_and_shifted_maps_match_reference(
        (w, h, mask) in random_mask(),
        res in prop_oneof![Just(0.05), Just(0.5), Just(2.0), 0.01f64..3.0],
        ox in -20.0f64..20.0,
        oy in -20.0f64..20.0,
        t in proptest::collection::vec((0.0f64..1.0, 0.0f64..1.0, 0.0f64..1.0, 0.0f64..1.0), 10),
    ) {
        let map = ObstacleMap::from_mask(w, h, &mask, res, [ox, oy]).unwrap();
        let reference = PixelReference::new(map.occupancy().unwrap());
        let bb = map.bounds();
        for (u0, v0, u1, v1) in t {
            let at = |u: f64, v: f64| Point::new(
                bb.min.x - res + u * (map.width() + 2.0 * res),
                bb.min.y - res + v * (map.height() + 2.0 * res),
            );
            if let Err(e) = compare(&map, &reference, at(u0, v0), at(u1, v1)) {
                prop_assert!(false, "res {} origin [{}, {}]: {}", res, ox, oy, e);
            }
        }
    }
}
