//! The made-up real-world maps in `maps/real/`: each loads, its suggested start and goal are
//! free and joined by free space, the straight line between them is blocked (routes must
//! wind), and the generator (`examples/make_real_maps.rs`, included here) reproduces the
//! committed files cell for cell.

mod common;

// The generator and `common` each load the examples' helpers (`examples/support`).
#[allow(clippy::duplicate_mod)]
#[path = "../examples/make_real_maps.rs"]
mod make_real_maps;

use common::maps_dir;
use imoabc_geometry::{ObstacleMap, Point};
use make_real_maps::Made;

fn real_dir() -> std::path::PathBuf {
    maps_dir().join("real")
}

/// Obstacle cells of each committed map (unknown counts as obstacle in the office).
const OBSTACLE_CELLS: [(&str, usize); 5] = [
    ("rooms", 1760),
    ("warehouse", 5272),
    ("maze", 3351),
    ("narrow-maze", 3782),
    ("office", 211_600),
];

fn load(m: &Made) -> ObstacleMap {
    let file = if m.name == "office" {
        "office.yaml".to_string()
    } else {
        format!("{}.png", m.name)
    };
    ObstacleMap::load(real_dir().join(&file)).unwrap_or_else(|e| panic!("{file}: {e}"))
}

#[test]
fn generator_reproduces_the_committed_files() {
    for m in make_real_maps::all() {
        let png = image::open(real_dir().join(format!("{}.png", m.name)))
            .unwrap()
            .to_luma8();
        assert_eq!(
            (png.width() as usize, png.height() as usize),
            (m.raster.w, m.raster.h),
            "{}",
            m.name
        );
        assert!(
            png.as_raw() == &m.raster.image_bytes(),
            "{}.png differs from the generator: rerun make_real_maps",
            m.name
        );
        let want = OBSTACLE_CELLS.iter().find(|(n, _)| *n == m.name).unwrap().1;
        assert_eq!(m.obstacle_cells(), want, "{}", m.name);
    }
    let yaml = std::fs::read_to_string(real_dir().join("office.yaml")).unwrap();
    assert_eq!(yaml, make_real_maps::OFFICE_YAML);
}

#[test]
fn each_map_loads_with_its_size_and_obstacles() {
    for m in make_real_maps::all() {
        let map = load(&m);
        let g = map.occupancy().unwrap();
        assert_eq!(
            (g.width(), g.height()),
            (m.raster.w, m.raster.h),
            "{}",
            m.name
        );
        assert_eq!(map.resolution(), m.resolution);
        assert_eq!(map.origin(), m.origin);
        // The loader's grid is the generator's obstacle mask (row 0 = top).
        for row in 0..g.height() {
            for col in 0..g.width() {
                assert_eq!(
                    g.is_obstacle(col, row),
                    m.blocked(col, g.height() - 1 - row),
                    "{} cell ({col}, {row})",
                    m.name
                );
            }
        }
        let want = OBSTACLE_CELLS.iter().find(|(n, _)| *n == m.name).unwrap().1;
        assert_eq!(map.stats().obstacle_cells, want, "{}", m.name);
    }
}

#[test]
fn office_is_a_ros_map_in_metres() {
    let map = ObstacleMap::load(real_dir().join("office.yaml")).unwrap();
    let b = map.bounds();
    assert_eq!(b.min, Point::new(-10.0, -5.0));
    assert!(
        (b.max.x - 50.0).abs() < 1e-9 && (b.max.y - 45.0).abs() < 1e-9,
        "{b:?}"
    );
    // Unknown (grey 205) outside the building counts as obstacle; so do the walls.
    assert!(map.point_in_obstacle(Point::new(-9.99, -4.99)));
    assert!(map.point_in_obstacle(Point::new(-8.9, 20.0))); // west outer wall, x in [-9.0, -8.8]
    assert!(!map.point_in_obstacle(Point::new(20.0, 5.0))); // corridor 1, y in [3.4, 6.4]
}

#[test]
fn suggested_start_and_goal_are_free_joined_and_not_in_line_of_sight() {
    let readme = std::fs::read_to_string(real_dir().join("README.md")).unwrap();
    for m in make_real_maps::all() {
        let map = load(&m);
        let (s, g) = (
            Point::new(m.start[0], m.start[1]),
            Point::new(m.goal[0], m.goal[1]),
        );
        for p in [s, g] {
            assert!(map.point_in_box(p), "{}: {p} outside", m.name);
            assert!(!map.point_in_obstacle(p), "{}: {p} in an obstacle", m.name);
            // At least a cell from the walls, or half a cell in a 1-wide corridor.
            let least = if m.margin == 0 { 0.5 } else { 1.0 } * m.resolution;
            assert!(
                map.segment_clearance(p, p).distance >= least,
                "{}: {p}",
                m.name
            );
        }
        assert!(
            map.segment_collides(s, g),
            "{}: start sees the goal",
            m.name
        );
        assert!(
            make_real_maps::connected(&m, m.cell_of(m.start), m.cell_of(m.goal)),
            "{}: no free route",
            m.name
        );
        // Near opposite corners of the map box.
        let b = map.bounds();
        let (w, h) = (b.max.x - b.min.x, b.max.y - b.min.y);
        assert!(
            s.x - b.min.x < 0.1 * w && s.y - b.min.y < 0.1 * h,
            "{}",
            m.name
        );
        assert!(
            b.max.x - g.x < 0.1 * w && b.max.y - g.y < 0.1 * h,
            "{}",
            m.name
        );
        // The README names them.
        let row = format!(
            "| ({}, {}) | ({}, {}) |",
            m.start[0], m.start[1], m.goal[0], m.goal[1]
        );
        assert!(readme.contains(&row), "README lacks {row}");
    }
}

#[test]
fn maze_is_perfect() {
    // 14 x 14 corridor cells of 5 x 5 and, in a spanning tree, 195 openings of 5 x 2.
    let m = make_real_maps::maze();
    assert_eq!(m.obstacle_cells(), 101 * 101 - (196 * 25 + 195 * 10));
    let map = load(&m);
    // The corridors are one free region (one hole in the walls), and a loop of corridors
    // would cut off an island of wall: one wall region means no loop.
    assert_eq!(map.stats().regions, 1, "the walls form one region");
    assert_eq!(map.stats().holes, 1, "the corridors form one free region");
}

#[test]
fn narrow_maze_is_perfect() {
    // 60 x 30 corridor cells of 1 x 1 and, in a spanning tree, 1799 openings of 1 x 1.
    let m = make_real_maps::narrow_maze();
    assert_eq!(m.obstacle_cells(), 121 * 61 - (1800 + 1799));
    let map = load(&m);
    assert_eq!(map.stats().regions, 1, "the walls form one region");
    assert_eq!(map.stats().holes, 1, "the corridors form one free region");
}
