//! Regenerates the bundled maps in `maps/` deterministically:
//! `cargo run -p imoabc-geometry --example make_maps` (from the workspace root).
//!
//! Each map is a list of geometric polygons (triangles, quadrilaterals, rotated rectangles,
//! regular polygons, a few concave shapes and a ring) in world coordinates on a 100 × 100
//! grid; a pixel is black (obstacle) when its centre lies inside a polygon. The script
//! checks that the four corners are free with a margin and that both start/goal pairs are
//! joined by free space, then writes the BMPs, a ROS YAML, a polygon JSON example and SVG
//! previews.

use std::f64::consts::PI;
use std::path::Path;

use imoabc_geometry::{LoadOptions, ObstacleMap, Point};

mod support;
use support::{neighbours4, stats_line};

/// A ring of vertices (x, y), y up.
type Ring = Vec<(f64, f64)>;

/// An obstacle: an outer ring and optional holes.
struct Shape {
    outer: Ring,
    holes: Vec<Ring>,
}

fn shape(outer: Ring) -> Shape {
    Shape {
        outer,
        holes: Vec::new(),
    }
}

/// Regular n-gon with centre, circumradius and rotation (degrees).
fn ngon(n: usize, cx: f64, cy: f64, r: f64, rot: f64) -> Ring {
    (0..n)
        .map(|k| {
            let a = rot.to_radians() + 2.0 * PI * k as f64 / n as f64;
            (cx + r * a.cos(), cy + r * a.sin())
        })
        .collect()
}

/// Rectangle of size w × h centred at (cx, cy), rotated by `deg` degrees.
fn rect(cx: f64, cy: f64, w: f64, h: f64, deg: f64) -> Ring {
    let (s, c) = deg.to_radians().sin_cos();
    [(-w, -h), (w, -h), (w, h), (-w, h)]
        .iter()
        .map(|&(x, y)| (cx + 0.5 * (x * c - y * s), cy + 0.5 * (x * s + y * c)))
        .collect()
}

/// A five-pointed star (concave).
fn star(cx: f64, cy: f64, r_out: f64, r_in: f64, rot: f64) -> Ring {
    (0..10)
        .map(|k| {
            let r = if k % 2 == 0 { r_out } else { r_in };
            let a = rot.to_radians() + PI * k as f64 / 5.0;
            (cx + r * a.cos(), cy + r * a.sin())
        })
        .collect()
}

fn poly(points: &[(f64, f64)]) -> Ring {
    points.to_vec()
}

fn in_ring(r: &Ring, x: f64, y: f64) -> bool {
    let mut inside = false;
    for i in 0..r.len() {
        let (ax, ay) = r[i];
        let (bx, by) = r[(i + 1) % r.len()];
        if (ay > y) != (by > y) && x < ax + (y - ay) * (bx - ax) / (by - ay) {
            inside = !inside;
        }
    }
    inside
}

fn in_shape(s: &Shape, x: f64, y: f64) -> bool {
    in_ring(&s.outer, x, y) && !s.holes.iter().any(|h| in_ring(h, x, y))
}

const N: usize = 100;

/// Rasterizes shapes: mask row-major, row 0 = top.
fn rasterize(shapes: &[Shape]) -> Vec<bool> {
    let mut mask = vec![false; N * N];
    for row in 0..N {
        for col in 0..N {
            let (x, y) = (col as f64 + 0.5, (N - 1 - row) as f64 + 0.5);
            mask[row * N + col] = shapes.iter().any(|s| in_shape(s, x, y));
        }
    }
    mask
}

fn map1() -> Vec<Shape> {
    vec![
        shape(rect(30.0, 72.0, 26.0, 10.0, 30.0)),
        shape(poly(&[(55.0, 18.0), (76.0, 24.0), (62.0, 44.0)])),
        shape(ngon(5, 48.0, 55.0, 9.0, 90.0)),
        shape(ngon(6, 77.0, 72.0, 9.0, 0.0)),
        shape(poly(&[
            (14.0, 26.0),
            (32.0, 18.0),
            (37.0, 35.0),
            (20.0, 41.0),
        ])),
        shape(rect(84.0, 42.0, 6.0, 22.0, -15.0)),
    ]
}

fn map2() -> Vec<Shape> {
    vec![
        shape(rect(25.0, 78.0, 30.0, 7.0, -20.0)),
        shape(poly(&[(40.0, 10.0), (62.0, 14.0), (50.0, 30.0)])),
        shape(ngon(5, 22.0, 45.0, 10.0, 18.0)),
        shape(ngon(8, 55.0, 55.0, 11.0, 0.0)),
        shape(poly(&[
            (70.0, 20.0),
            (88.0, 28.0),
            (84.0, 46.0),
            (68.0, 38.0),
        ])),
        shape(rect(80.0, 76.0, 22.0, 8.0, 45.0)),
        shape(poly(&[(10.0, 12.0), (28.0, 16.0), (18.0, 26.0)])),
        shape(ngon(4, 42.0, 86.0, 7.0, 10.0)),
    ]
}

fn map3() -> Vec<Shape> {
    vec![
        // A ring: a square with a square hole.
        Shape {
            outer: rect(50.0, 50.0, 22.0, 22.0, 0.0),
            holes: vec![rect(50.0, 50.0, 10.0, 10.0, 0.0)],
        },
        shape(poly(&[
            (12.0, 60.0),
            (30.0, 60.0),
            (30.0, 66.0),
            (18.0, 66.0),
            (18.0, 84.0),
            (12.0, 84.0),
        ])),
        shape(ngon(3, 22.0, 28.0, 11.0, 90.0)),
        shape(rect(78.0, 22.0, 24.0, 6.0, 35.0)),
        shape(ngon(5, 80.0, 52.0, 8.0, 0.0)),
        shape(ngon(6, 70.0, 82.0, 8.0, 30.0)),
        shape(rect(45.0, 15.0, 5.0, 18.0, 10.0)),
        shape(poly(&[(36.0, 80.0), (52.0, 76.0), (48.0, 92.0)])),
        shape(ngon(7, 28.0, 45.0, 5.0, 0.0)),
        shape(rect(90.0, 70.0, 5.0, 14.0, 0.0)),
        shape(poly(&[
            (58.0, 28.0),
            (66.0, 30.0),
            (64.0, 36.0),
            (56.0, 34.0),
        ])),
    ]
}

fn map4() -> Vec<Shape> {
    vec![
        shape(rect(20.0, 80.0, 18.0, 6.0, 25.0)),
        shape(ngon(5, 40.0, 70.0, 7.0, 10.0)),
        shape(poly(&[(55.0, 80.0), (70.0, 84.0), (62.0, 94.0)])),
        shape(ngon(6, 82.0, 82.0, 6.0, 0.0)),
        shape(rect(12.0, 55.0, 6.0, 16.0, -10.0)),
        shape(star(30.0, 45.0, 9.0, 4.0, 90.0)),
        shape(ngon(4, 52.0, 52.0, 8.0, 20.0)),
        shape(rect(70.0, 60.0, 20.0, 5.0, -35.0)),
        shape(ngon(8, 88.0, 50.0, 6.0, 0.0)),
        shape(poly(&[(15.0, 18.0), (28.0, 14.0), (24.0, 30.0)])),
        shape(rect(42.0, 25.0, 14.0, 6.0, 60.0)),
        shape(ngon(5, 60.0, 30.0, 6.0, 0.0)),
        shape(poly(&[
            (72.0, 12.0),
            (86.0, 16.0),
            (82.0, 30.0),
            (70.0, 26.0),
        ])),
        shape(ngon(3, 50.0, 10.0, 5.0, 90.0)),
        shape(rect(30.0, 62.0, 10.0, 4.0, 0.0)),
        shape(ngon(6, 65.0, 44.0, 4.5, 15.0)),
        shape(poly(&[(40.0, 88.0), (48.0, 86.0), (46.0, 96.0)])),
        shape(rect(85.0, 35.0, 12.0, 4.0, 80.0)),
        shape(ngon(7, 8.0, 38.0, 4.0, 0.0)),
        shape(poly(&[(62.0, 66.0), (70.0, 70.0), (58.0, 74.0)])),
    ]
}

/// Free 4-connected path between two cells (bottom-up), by BFS on the mask.
fn connected(mask: &[bool], from: (usize, usize), to: (usize, usize)) -> bool {
    let idx = |x: usize, y: usize| (N - 1 - y) * N + x;
    let mut seen = vec![false; N * N];
    let mut queue = std::collections::VecDeque::from([from]);
    seen[idx(from.0, from.1)] = true;
    while let Some((x, y)) = queue.pop_front() {
        if (x, y) == to {
            return true;
        }
        for (nx, ny) in neighbours4(x, y, N, N) {
            if !mask[idx(nx, ny)] && !seen[idx(nx, ny)] {
                seen[idx(nx, ny)] = true;
                queue.push_back((nx, ny));
            }
        }
    }
    false
}

/// The corners must be free within this distance.
const MARGIN: f64 = 6.0;

fn check(name: &str, mask: &[bool]) {
    for (cx, cy) in [(0.0, 0.0), (100.0, 100.0), (0.0, 100.0), (100.0, 0.0)] {
        for row in 0..N {
            for col in 0..N {
                if mask[row * N + col] {
                    let (x0, y0) = (col as f64, (N - 1 - row) as f64);
                    let dx = (x0 - cx).max(cx - x0 - 1.0).max(0.0);
                    let dy = (y0 - cy).max(cy - y0 - 1.0).max(0.0);
                    assert!(
                        (dx * dx + dy * dy).sqrt() >= MARGIN,
                        "{name}: obstacle pixel ({col}, {row}) within {MARGIN} of corner ({cx}, {cy})"
                    );
                }
            }
        }
    }
    assert!(
        connected(mask, (0, 0), (N - 1, N - 1)),
        "{name}: no route (0,0)-(100,100)"
    );
    assert!(
        connected(mask, (0, N - 1), (N - 1, 0)),
        "{name}: no route (0,100)-(100,0)"
    );
}

fn write_bmp(path: &Path, mask: &[bool]) {
    let img = image::GrayImage::from_fn(N as u32, N as u32, |x, y| {
        image::Luma([if mask[y as usize * N + x as usize] {
            0
        } else {
            255
        }])
    });
    img.save(path).expect("write BMP");
}

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../maps");
    let preview = root.join("preview");
    std::fs::create_dir_all(&preview).expect("create maps/preview");
    let maps: Vec<(&str, Vec<Shape>)> = vec![
        ("map1", map1()),
        ("map2", map2()),
        ("map3", map3()),
        ("map4", map4()),
        ("empty", Vec::new()),
    ];
    for (name, shapes) in &maps {
        let mask = rasterize(shapes);
        check(name, &mask);
        let path = root.join(format!("{name}.bmp"));
        write_bmp(&path, &mask);
        let map = ObstacleMap::load(&path).expect("reload map");
        let grid = map.occupancy().expect("raster map");
        assert_eq!(grid.cells(), &mask[..], "{name}: BMP round trip");
        std::fs::write(preview.join(format!("{name}.svg")), map.render_svg()).expect("write SVG");
        println!(
            "{name}: {} shapes, {}",
            shapes.len(),
            stats_line(map.stats(), "obstacle pixels")
        );
    }
    // A ROS map_server YAML for map 1.
    std::fs::write(
        root.join("map1.yaml"),
        "image: map1.bmp\nresolution: 1.0\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
    )
    .expect("write YAML");
    // A polygon map: map 3's shapes as exact polygons (a ring with a hole among them).
    let json = imoabc_geometry::MapJson {
        width: 100.0,
        height: 100.0,
        resolution: 1.0,
        origin: [0.0, 0.0],
        obstacles: map3()
            .iter()
            .map(|s| imoabc_geometry::PolygonJson {
                exterior: s
                    .outer
                    .iter()
                    .map(|&(x, y)| [round3(x), round3(y)])
                    .collect(),
                holes: s
                    .holes
                    .iter()
                    .map(|h| h.iter().map(|&(x, y)| [round3(x), round3(y)]).collect())
                    .collect(),
            })
            .collect(),
    };
    let text = serde_json::to_string_pretty(&json).expect("JSON");
    std::fs::write(root.join("polygons.json"), &text).expect("write JSON");
    let pm = ObstacleMap::load(root.join("polygons.json")).expect("reload polygon map");
    std::fs::write(preview.join("polygons.svg"), pm.render_svg()).expect("write SVG");
    let s = pm.stats();
    println!(
        "polygons.json: {} regions, {} holes, {} vertices, {} pieces",
        s.regions, s.holes, s.vertices, s.pieces
    );
    let _ = (LoadOptions::default(), Point::origin());
}

fn round3(v: f64) -> f64 {
    (v * 1000.0).round() / 1000.0
}
