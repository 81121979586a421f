//! A scaled and shifted ROS map (resolution 0.05, origin (-10, -5)), written as YAML + PGM
//! into a temporary folder, against the pixel grid it was made from: world coordinates of
//! the cells, the bounds, and point, segment, inside-length and clearance queries at known
//! world points. The oracle here works from the test's own pixel array and the ROS
//! convention (pixel (col, row), row 0 at the top, covers
//! [ox + col r, ox + (col + 1) r] x [oy + (H - 1 - row) r, oy + (H - row) r]); it never
//! calls the library's grid helpers.

mod common;

use common::{pt, Rng};
use imoabc_geometry::{ObstacleMap, Point};
use std::path::PathBuf;

const W: usize = 40;
const H: usize = 30;
const RES: f64 = 0.05;
const ORIGIN: [f64; 2] = [-10.0, -5.0];

/// The test's pixel grid: `mask[row * W + col]`, row 0 the top row of the image.
fn mask(seed: u64) -> Vec<bool> {
    let mut rng = Rng(seed);
    let mut m: Vec<bool> = (0..W * H).map(|_| rng.unit() < 0.12).collect();
    // A solid block and a one-pixel wall, so that long segments meet real obstacles.
    for row in 5..12 {
        for col in 8..15 {
            m[row * W + col] = true;
        }
    }
    for row in 15..28 {
        m[row * W + 30] = true;
    }
    m
}

/// A folder of `seed` in cargo's scratch folder for tests (tests run in parallel; each
/// writes its own files).
fn tempdir(seed: u64) -> PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("ros-scaled-{seed}"));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Writes `scaled.pgm` (occupied 0, free 254) and `scaled.yaml` and loads the YAML.
fn load(mask: &[bool], seed: u64) -> ObstacleMap {
    let dir = tempdir(seed);
    let mut pgm = format!("P5\n{W} {H}\n255\n").into_bytes();
    pgm.extend(mask.iter().map(|&o| if o { 0u8 } else { 254 }));
    std::fs::write(dir.join("scaled.pgm"), pgm).unwrap();
    let yaml = dir.join("scaled.yaml");
    std::fs::write(
        &yaml,
        format!(
            "image: scaled.pgm\nresolution: {RES}\norigin: [{}, {}, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
            ORIGIN[0], ORIGIN[1]
        ),
    )
    .unwrap();
    ObstacleMap::load(&yaml).unwrap()
}

/// The world box `(min, max)` of pixel (col, row).
fn cell_box(col: usize, row: usize) -> ([f64; 2], [f64; 2]) {
    let x0 = ORIGIN[0] + col as f64 * RES;
    let y0 = ORIGIN[1] + (H - 1 - row) as f64 * RES;
    ([x0, y0], [x0 + RES, y0 + RES])
}

fn obstacle_boxes(mask: &[bool]) -> Vec<([f64; 2], [f64; 2])> {
    (0..H)
        .flat_map(|row| (0..W).map(move |col| (col, row)))
        .filter(|&(col, row)| mask[row * W + col])
        .map(|(col, row)| cell_box(col, row))
        .collect()
}

/// Liang–Barsky: the parameter interval of `a + t (b - a)`, t in [0, 1], inside the
/// closed box, if any.
fn clip(a: [f64; 2], b: [f64; 2], lo: [f64; 2], hi: [f64; 2]) -> Option<(f64, f64)> {
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for k in 0..2 {
        let d = b[k] - a[k];
        if d == 0.0 {
            if a[k] < lo[k] || a[k] > hi[k] {
                return None;
            }
            continue;
        }
        let (mut u, mut v) = ((lo[k] - a[k]) / d, (hi[k] - a[k]) / d);
        if u > v {
            std::mem::swap(&mut u, &mut v);
        }
        t0 = t0.max(u);
        t1 = t1.min(v);
    }
    (t0 <= t1).then_some((t0, t1))
}

fn point_box_distance(p: [f64; 2], lo: [f64; 2], hi: [f64; 2]) -> f64 {
    let dx = (lo[0] - p[0]).max(0.0).max(p[0] - hi[0]);
    let dy = (lo[1] - p[1]).max(0.0).max(p[1] - hi[1]);
    (dx * dx + dy * dy).sqrt()
}

fn point_segment_distance(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let d = [b[0] - a[0], b[1] - a[1]];
    let len2 = d[0] * d[0] + d[1] * d[1];
    let t = if len2 == 0.0 {
        0.0
    } else {
        (((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / len2).clamp(0.0, 1.0)
    };
    ((p[0] - a[0] - t * d[0]).powi(2) + (p[1] - a[1] - t * d[1]).powi(2)).sqrt()
}

/// (collides, inside length, clearance) of segment `ab` over the obstacle pixels. With
/// generic endpoints a segment meets a pixel's interior iff its clipped piece has positive
/// length (it never runs exactly along a grid line or through a corner).
fn oracle_segment(boxes: &[([f64; 2], [f64; 2])], a: [f64; 2], b: [f64; 2]) -> (bool, f64, f64) {
    let len = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
    let mut inside = 0.0;
    let mut clearance = f64::INFINITY;
    for &(lo, hi) in boxes {
        if let Some((t0, t1)) = clip(a, b, lo, hi) {
            inside += (t1 - t0) * len;
            clearance = 0.0;
            continue;
        }
        let corners = [lo, [hi[0], lo[1]], hi, [lo[0], hi[1]]];
        let d = corners
            .iter()
            .map(|&c| point_segment_distance(c, a, b))
            .fold(
                point_box_distance(a, lo, hi).min(point_box_distance(b, lo, hi)),
                f64::min,
            );
        clearance = clearance.min(d);
    }
    // Outside the map box [-10, -8] x [-5, -3.5] counts as obstacle for collision.
    let in_box = |p: [f64; 2]| (-10.0..=-8.0).contains(&p[0]) && (-5.0..=-3.5).contains(&p[1]);
    (
        inside > 1e-12 || !(in_box(a) && in_box(b)),
        inside,
        clearance,
    )
}

#[test]
fn cells_sit_at_their_world_coordinates() {
    let m = mask(5);
    let map = load(&m, 5);
    assert_eq!(map.resolution(), RES);
    assert_eq!(map.origin(), ORIGIN);
    assert!(
        (map.width() - W as f64 * RES).abs() < 1e-12,
        "{}",
        map.width()
    );
    assert!(
        (map.height() - H as f64 * RES).abs() < 1e-12,
        "{}",
        map.height()
    );
    let b = map.bounds();
    assert_eq!(b.min, Point::new(-10.0, -5.0));
    assert!(
        (b.max.x - -8.0).abs() < 1e-12 && (b.max.y - -3.5).abs() < 1e-12,
        "{b:?}"
    );
    let g = map.occupancy().expect("a ROS map keeps its pixels");
    assert_eq!((g.width(), g.height()), (W, H));
    assert_eq!(g.cells(), m.as_slice(), "row 0 is the image's top row");
    for row in 0..H {
        for col in 0..W {
            let (lo, hi) = cell_box(col, row);
            let o = m[row * W + col];
            // The centre and points well inside the cell, in world coordinates.
            for (u, v) in [(0.5, 0.5), (0.1, 0.1), (0.9, 0.2), (0.2, 0.9), (0.95, 0.95)] {
                let p = [lo[0] + u * (hi[0] - lo[0]), lo[1] + v * (hi[1] - lo[1])];
                assert_eq!(
                    map.point_in_obstacle(pt(p)),
                    o,
                    "pixel ({col}, {row}) at {p:?}"
                );
                assert!(map.point_in_box(pt(p)));
            }
        }
    }
    // The image's top-left pixel is the world's top-left cell; its bottom-right pixel the
    // bottom-right one (y flipped, x not).
    assert!((cell_box(0, 0).1[1] - -3.5).abs() < 1e-12);
    assert!((cell_box(W - 1, H - 1).0[0] - (-8.0 - RES)).abs() < 1e-12);
    assert_eq!(cell_box(W - 1, H - 1).0[1], -5.0);
    // Outside the box (in pixel units the map would start at 0): not in the box, so
    // obstacle for collision.
    for p in [
        [0.5, 0.5],
        [-10.01, -4.0],
        [-9.0, -3.49],
        [-7.99, -4.0],
        [-9.0, -5.01],
    ] {
        assert!(map.point_in_obstacle(pt(p)), "{p:?}");
        assert!(!map.point_in_box(pt(p)), "{p:?}");
    }
}

#[test]
fn segment_queries_at_world_points_match_the_pixels() {
    let m = mask(11);
    let map = load(&m, 11);
    let boxes = obstacle_boxes(&m);
    let mut rng = Rng(2024);
    let (lo, hi) = ([-10.0, -5.0], [-8.0, -3.5]);
    let mut hits = 0;
    for k in 0..1500 {
        let a = [
            rng.range(lo[0] - 0.05, hi[0] + 0.05),
            rng.range(lo[1] - 0.05, hi[1] + 0.05),
        ];
        let b = if k % 3 == 0 {
            // Short segments: a few cells, the grid-walk path of the queries.
            [a[0] + rng.range(-0.2, 0.2), a[1] + rng.range(-0.2, 0.2)]
        } else {
            [rng.range(lo[0], hi[0]), rng.range(lo[1], hi[1])]
        };
        let (collides, inside, clearance) = oracle_segment(&boxes, a, b);
        hits += usize::from(collides);
        let what = format!("segment {a:?} -> {b:?}");
        common::assert_segment_matches(&map, a, b, (collides, inside, clearance), &what);
    }
    assert!(hits > 300 && hits < 1400, "{hits} colliding segments");
}

/// Known world points on the hand-placed block (pixels cols 8..15, rows 5..12): its world
/// box is x in [-10 + 8 r, -10 + 15 r] = [-9.6, -9.25], y in [-5 + (30 - 12) r, -5 + 25 r]
/// = [-4.1, -3.75].
#[test]
fn the_block_is_where_the_resolution_and_origin_put_it() {
    let m = mask(11);
    let map = load(&m, 111);
    assert!(map.point_in_obstacle(pt([-9.425, -3.925])));
    // Just inside and just outside each side of the block (the neighbours of the block
    // may be random obstacles, so only the inside is asserted away from the sides).
    for p in [
        [-9.599, -3.9],
        [-9.251, -3.9],
        [-9.4, -4.099],
        [-9.4, -3.751],
    ] {
        assert!(map.point_in_obstacle(pt(p)), "{p:?}");
    }
    // A horizontal segment through the block's middle row is inside for at least its
    // 0.35 width; a vertical one through its middle column for at least 0.35 height.
    let len = map.segment_inside_length(pt([-9.7, -3.925]), pt([-9.15, -3.925]));
    assert!(len >= 0.35 - 1e-9, "{len}");
    let len = map.segment_inside_length(pt([-9.425, -4.2]), pt([-9.425, -3.65]));
    assert!(len >= 0.35 - 1e-9, "{len}");
    // In pixel units (resolution 1, origin 0) these points would be far outside the map.
    assert!(!map.point_in_box(pt([9.0 + 0.5, 30.0 - 8.5])));
}
