//! Regenerates the made-up "real-world" maps in `maps/real/` deterministically:
//! `cargo run --release -p imoabc-geometry --example make_real_maps` (from the workspace root).
//!
//! * `rooms.png` (120 × 120): 3 × 3 rooms, walls 2 cells thick, one 4-cell door in every
//!   wall between neighbouring rooms, each near one end of its wall (alternating), so a
//!   route zigzags from door to door.
//! * `warehouse.png` (160 × 100): seven long shelf rows, with the cross aisle only at
//!   alternating ends: a route from the bottom to the top snakes through every aisle.
//! * `maze.png` (101 × 101): a perfect maze (one route between any two corridor cells),
//!   corridors 5 cells wide and walls 2 (the right and top outer walls 3), carved by a
//!   depth-first search driven by a seeded SplitMix64.
//! * `narrow-maze.png` (121 × 61): a perfect maze of 60 × 30 corridor cells, corridors and
//!   walls 1 cell wide, by the same search: every route turns at hundreds of corners.
//! * `office.png` + `office.yaml` (1200 × 1000 at 0.05 m, origin [-10, -5]): a ROS
//!   map_server map of an office floor: offices along two corridors, walls 4 cells thick,
//!   doors, desks and cabinets, an open-plan area with desk clusters; unknown (grey 205)
//!   outside the building.
//!
//! Each map has a suggested start and goal (world coordinates, cell centres, near opposite
//! corners). The script checks that both are free with a margin, that free space joins them
//! (4-connected), computes the octile grid length between them (8-connected, no corner
//! cutting, like Moving AI's `optimal_length`), reloads every file with the crate's loaders
//! to check the round trip, and writes `maps/real/README.md` with the numbers. The tests
//! (`crates/geometry/tests/real_maps.rs`) include this file and regenerate the maps to check
//! the committed files cell for cell.

#![allow(dead_code)]

use std::collections::VecDeque;
use std::path::Path;

use imoabc_geometry::{ObstacleMap, Point};

mod support;
use support::{neighbours4, octile_distance, Rng};

/// Grey value of a free cell.
pub const FREE: u8 = 255;
/// Grey value of an obstacle cell.
pub const WALL: u8 = 0;
/// Grey value of a ROS free cell (map_server writes 254).
pub const ROS_FREE: u8 = 254;
/// Grey value of a ROS unknown cell (map_server writes 205; the crate counts it as obstacle).
pub const UNKNOWN: u8 = 205;

/// A grey raster addressed bottom-up: `(x, y)` is column x, y cells from the bottom.
pub struct Raster {
    /// Width in cells.
    pub w: usize,
    /// Height in cells.
    pub h: usize,
    /// Grey values, row-major, row 0 = the **bottom** row.
    pub v: Vec<u8>,
}

impl Raster {
    fn new(w: usize, h: usize, value: u8) -> Self {
        Self {
            w,
            h,
            v: vec![value; w * h],
        }
    }

    /// Sets the cells `[x0, x1) × [y0, y1)` (clipped to the raster).
    fn fill(&mut self, x0: usize, y0: usize, x1: usize, y1: usize, value: u8) {
        for y in y0..y1.min(self.h) {
            for x in x0..x1.min(self.w) {
                self.v[y * self.w + x] = value;
            }
        }
    }

    fn get(&self, x: usize, y: usize) -> u8 {
        self.v[y * self.w + x]
    }

    /// Rows top-down, as in the image file.
    pub fn image_bytes(&self) -> Vec<u8> {
        (0..self.h)
            .rev()
            .flat_map(|y| self.v[y * self.w..(y + 1) * self.w].iter().copied())
            .collect()
    }
}

/// One generated map and how to use it.
pub struct Made {
    /// File stem (`rooms` → `rooms.png`).
    pub name: &'static str,
    /// The raster.
    pub raster: Raster,
    /// World units per cell.
    pub resolution: f64,
    /// World position of the bottom-left corner.
    pub origin: [f64; 2],
    /// Suggested start, world coordinates.
    pub start: [f64; 2],
    /// Suggested goal, world coordinates.
    pub goal: [f64; 2],
    /// One line on what the map is.
    pub what: &'static str,
    /// Free cells around the suggested start and goal, each way (a 1-wide corridor has 0).
    pub margin: usize,
}

impl Made {
    /// The bottom-up cell containing a world point.
    pub fn cell_of(&self, p: [f64; 2]) -> (usize, usize) {
        (
            ((p[0] - self.origin[0]) / self.resolution).floor() as usize,
            ((p[1] - self.origin[1]) / self.resolution).floor() as usize,
        )
    }

    /// Whether a bottom-up cell is an obstacle for the crate's loaders.
    pub fn blocked(&self, x: usize, y: usize) -> bool {
        self.raster.get(x, y) < 128 || self.raster.get(x, y) == UNKNOWN
    }

    /// Number of obstacle cells.
    pub fn obstacle_cells(&self) -> usize {
        (0..self.raster.h)
            .flat_map(|y| (0..self.raster.w).map(move |x| (x, y)))
            .filter(|&(x, y)| self.blocked(x, y))
            .count()
    }
}

/// 3 × 3 rooms, 120 × 120.
pub fn rooms() -> Made {
    let n = 120;
    let mut r = Raster::new(n, n, FREE);
    // Wall k covers [L[k], L[k] + 2) in x (vertical walls) and in y (horizontal walls).
    let lines = [0usize, 39, 79, 118];
    for &l in &lines {
        r.fill(l, 0, l + 2, n, WALL);
        r.fill(0, l, n, l + 2, WALL);
    }
    let room = |i: usize| (lines[i] + 2, lines[i + 1]); // interior span of room i
    for (k, &l) in lines.iter().enumerate().take(3).skip(1) {
        for j in 0..3 {
            // Door in vertical wall k beside room row j: near the top or the bottom of the
            // wall segment, alternating like a checkerboard.
            let (a, b) = room(j);
            let d = if (k + j) % 2 == 0 { b - 3 - 4 } else { a + 3 };
            r.fill(l, d, l + 2, d + 4, FREE);
            // Door in horizontal wall k above room column j: near the left or right end.
            let d = if (k + j) % 2 == 1 { b - 3 - 4 } else { a + 3 };
            r.fill(d, l, d + 4, l + 2, FREE);
        }
    }
    Made {
        name: "rooms",
        raster: r,
        resolution: 1.0,
        origin: [0.0, 0.0],
        start: [6.5, 6.5],
        goal: [113.5, 113.5],
        what: "3 x 3 rooms, walls 2 cells thick, one 4-cell door per wall between neighbouring rooms, near alternating ends",
        margin: MARGIN_CELLS,
    }
}

/// Shelf rows with alternating cross aisles, 160 × 100.
pub fn warehouse() -> Made {
    let (w, h) = (160, 100);
    let mut r = Raster::new(w, h, FREE);
    // Outer walls, 2 cells.
    r.fill(0, 0, w, 2, WALL);
    r.fill(0, h - 2, w, h, WALL);
    r.fill(0, 0, 2, h, WALL);
    r.fill(w - 2, 0, w, h, WALL);
    // Seven shelf rows, 4 cells deep, 8-cell aisles; the cross aisle (8 cells) alternates
    // between the right end (even rows) and the left end (odd rows).
    for k in 0..7 {
        let y0 = 10 + 12 * k;
        let (x0, x1) = if k % 2 == 0 { (2, 150) } else { (10, 158) };
        r.fill(x0, y0, x1, y0 + 4, WALL);
    }
    // Loading dock along the top: pallets and pillars.
    for (x, y, pw, ph) in [
        (20, 91, 6, 4),
        (44, 90, 4, 4),
        (70, 92, 8, 3),
        (100, 90, 4, 4),
        (124, 91, 6, 4),
    ] {
        r.fill(x, y, x + pw, y + ph, WALL);
    }
    Made {
        name: "warehouse",
        raster: r,
        resolution: 1.0,
        origin: [0.0, 0.0],
        start: [6.5, 6.5],
        goal: [153.5, 93.5],
        what: "seven shelf rows (4 cells deep, 8-cell aisles), cross aisles only at alternating ends, pallets on the dock",
        margin: MARGIN_CELLS,
    }
}

/// Carves a perfect maze (one route between any two corridor cells) of `cols × rows`
/// square corridor cells, each `corridor` wide, the one of index `i` starting at `lo(i)`
/// and the next `pitch` further: the cells, then the openings a depth-first search with
/// an explicit stack knocks through the walls, neighbours in a random order drawn from
/// `seed`.
fn carve_perfect_maze(
    r: &mut Raster,
    cols: usize,
    rows: usize,
    lo: impl Fn(usize) -> usize,
    corridor: usize,
    pitch: usize,
    seed: u64,
) {
    for j in 0..rows {
        for i in 0..cols {
            r.fill(lo(i), lo(j), lo(i) + corridor, lo(j) + corridor, FREE);
        }
    }
    let mut rng = Rng(seed);
    let mut seen = vec![false; cols * rows];
    let mut stack = vec![(0usize, 0usize)];
    seen[0] = true;
    while let Some(&(i, j)) = stack.last() {
        let mut next: Vec<(usize, usize)> = Vec::with_capacity(4);
        if i > 0 {
            next.push((i - 1, j));
        }
        if i + 1 < cols {
            next.push((i + 1, j));
        }
        if j > 0 {
            next.push((i, j - 1));
        }
        if j + 1 < rows {
            next.push((i, j + 1));
        }
        next.retain(|&(a, b)| !seen[b * cols + a]);
        if next.is_empty() {
            stack.pop();
            continue;
        }
        let (a, b) = next[rng.range_usize(0, next.len())];
        seen[b * cols + a] = true;
        // Knock out the wall between (i, j) and (a, b).
        let (x0, y0) = (lo(i.min(a)), lo(j.min(b)));
        if a != i {
            r.fill(x0 + corridor, y0, x0 + pitch, y0 + corridor, FREE);
        } else {
            r.fill(x0, y0 + corridor, x0 + corridor, y0 + pitch, FREE);
        }
        stack.push((a, b));
    }
}

/// Seed of the maze generator.
pub const MAZE_SEED: u64 = 20_240_601;

/// A perfect maze, 101 × 101: 14 × 14 corridor cells of 5, walls of 2.
pub fn maze() -> Made {
    let (n, cells, pitch) = (101usize, 14usize, 7usize);
    let mut r = Raster::new(n, n, WALL);
    let lo = |i: usize| 2 + pitch * i; // first cell of corridor i
    carve_perfect_maze(&mut r, cells, cells, lo, 5, pitch, MAZE_SEED);
    Made {
        name: "maze",
        raster: r,
        resolution: 1.0,
        origin: [0.0, 0.0],
        start: [4.5, 4.5],
        goal: [95.5, 95.5],
        what: "perfect maze of 14 x 14 corridor cells (corridors 5 wide, walls 2; right and top outer walls 3), seeded depth-first search",
        margin: MARGIN_CELLS,
    }
}

/// Seed of the narrow maze's generator.
pub const NARROW_MAZE_SEED: u64 = 20_261_221;

/// A perfect maze of 1-wide corridors and 1-thick walls, 121 × 61: 60 × 30 corridor
/// cells. Every route turns at hundreds of corners, and the safest keeps 0.5, the
/// corridors' half-width.
pub fn narrow_maze() -> Made {
    let (cols, rows) = (60usize, 30usize);
    let (w, h) = (2 * cols + 1, 2 * rows + 1);
    let mut r = Raster::new(w, h, WALL);
    let lo = |i: usize| 1 + 2 * i;
    carve_perfect_maze(&mut r, cols, rows, lo, 1, 2, NARROW_MAZE_SEED);
    Made {
        name: "narrow-maze",
        raster: r,
        resolution: 1.0,
        origin: [0.0, 0.0],
        start: [1.5, 1.5],
        goal: [119.5, 59.5],
        what: "perfect maze of 60 x 30 corridor cells (corridors 1 wide, walls 1), seeded depth-first search",
        margin: 0,
    }
}

/// Seed of the office furniture and door placement.
pub const OFFICE_SEED: u64 = 7_350_012;

/// Wall thickness of the office, in cells (0.2 m).
const T: usize = 4;

/// A row of `n` offices filling `[x0, x1) × [y0, y1)` (interiors; partition walls between
/// them are added), each with a 20-cell (1 m) door in the wall at `door_y` (the corridor
/// side: a wall `[door_y, door_y + T)`), a desk and sometimes a cabinet.
#[allow(clippy::too_many_arguments)]
fn office_row(
    r: &mut Raster,
    rng: &mut Rng,
    x0: usize,
    x1: usize,
    y0: usize,
    y1: usize,
    n: usize,
    door_y: usize,
) {
    let pitch = (x1 - x0 + T) / n;
    for m in 0..n {
        let a = x0 + m * pitch;
        let b = if m + 1 == n { x1 } else { a + pitch - T };
        if m + 1 < n {
            r.fill(b, y0, b + T, y1, WALL);
        }
        // Door, off-centre: anywhere that keeps 8 cells (0.4 m) from the partitions.
        let d = rng.range_usize(a + 8, b - 8 - 20);
        r.fill(d, door_y, d + 20, door_y + T, ROS_FREE);
        // Desk 1.6 m x 0.8 m against the back wall (the side away from the door).
        let back_is_top = door_y < y0;
        let dx = rng.range_usize(a + 6, b - 6 - 32);
        let (dy0, dy1) = if back_is_top {
            (y1 - 10 - 16, y1 - 10)
        } else {
            (y0 + 10, y0 + 10 + 16)
        };
        r.fill(dx, dy0, dx + 32, dy1, WALL);
        // A cabinet (0.6 m x 1.2 m) against a side wall in every other office.
        if rng.next_u64() % 2 == 0 {
            let cx = if rng.next_u64() % 2 == 0 { a } else { b - 12 };
            let cy = y0 + (y1 - y0) / 2 - 12;
            r.fill(cx, cy, cx + 12, cy + 24, WALL);
        }
    }
}

/// An office floor as a ROS map: 1200 × 1000 cells at 0.05 m, origin [-10, -5].
pub fn office() -> Made {
    let (w, h) = (1200usize, 1000usize);
    // Unknown outside the building, walls, then free space carved inside.
    let mut r = Raster::new(w, h, UNKNOWN);
    let (bx0, by0, bx1, by1) = (20, 20, 1180, 980); // building outline (outer wall outside edge)
    r.fill(bx0, by0, bx1, by1, WALL);
    let (ix0, iy0, ix1, iy1) = (bx0 + T, by0 + T, bx1 - T, by1 - T); // interior [24, 1176) x [24, 976)
    r.fill(ix0, iy0, ix1, iy1, ROS_FREE);
    let mut rng = Rng(OFFICE_SEED);
    // Bands, bottom-up (cells): office row 1 [24, 164) | wall | corridor 1 [168, 228) | wall |
    // office row 2 [232, 372) | wall | office row 3 [376, 516) | wall | corridor 2 [520, 580) |
    // wall | office row 4 [584, 724) | wall | open-plan area [728, 976).
    for y in [164, 228, 372, 516, 580, 724] {
        r.fill(ix0, y, ix1, y + T, WALL);
    }
    // Office row 1: twelve offices, doors onto corridor 1.
    office_row(&mut r, &mut rng, ix0, ix1, iy0, 164, 12, 164);
    // Rows 2 and 3, split by a central hall x [560, 620) and an east hall x [1096, 1176),
    // both joining corridor 1 to corridor 2.
    for (y0, y1, door_y) in [(232, 372, 228), (376, 516, 516)] {
        r.fill(556, y0, 560, y1, WALL);
        r.fill(620, y0, 624, y1, WALL);
        r.fill(1092, y0, 1096, y1, WALL);
        office_row(&mut r, &mut rng, ix0, 556, y0, y1, 6, door_y);
        office_row(&mut r, &mut rng, 624, 1092, y0, y1, 5, door_y);
    }
    for (x0, x1) in [(560, 620), (1096, ix1)] {
        r.fill(x0, 228, x1, 520, ROS_FREE);
    }
    // Row 4, split by a west passage x [24, 84) and the central hall x [560, 620), both
    // leading from corridor 2 to the open-plan area.
    r.fill(84, 584, 88, 724, WALL);
    r.fill(556, 584, 560, 724, WALL);
    r.fill(620, 584, 624, 724, WALL);
    office_row(&mut r, &mut rng, 88, 556, 584, 724, 5, 580);
    office_row(&mut r, &mut rng, 624, ix1, 584, 724, 6, 580);
    for (x0, x1) in [(ix0, 84), (560, 620)] {
        r.fill(x0, 580, x1, 728, ROS_FREE);
    }
    // Open-plan area: two rows of desk clusters (3 m x 1.6 m) and a few pillars.
    for row in 0..2 {
        for c in 0..8 {
            let x = 110 + 135 * c + rng.range_usize(0, 12);
            let y = 780 + 90 * row + rng.range_usize(0, 8);
            r.fill(x, y, x + 60, y + 32, WALL);
        }
    }
    for x in [300, 600, 900] {
        r.fill(x, 930, x + 8, 938, WALL);
    }
    Made {
        name: "office",
        raster: r,
        resolution: 0.05,
        origin: [-10.0, -5.0],
        // Cell (40, 40), the bottom-left office; cell (1140, 940), the open area's top-right.
        start: [-7.975, -2.975],
        goal: [47.025, 42.025],
        what: "ROS map of an office floor (60 m x 50 m at 0.05 m): 45 offices on two corridors, walls 4 cells, 1 m doors, desks, cabinets, an open-plan area; unknown outside",
        margin: MARGIN_CELLS,
    }
}

/// All four maps.
pub fn all() -> Vec<Made> {
    vec![rooms(), warehouse(), maze(), narrow_maze(), office()]
}

/// The ROS YAML written beside `office.png`.
pub const OFFICE_YAML: &str = "image: office.png\nmode: trinary\nresolution: 0.05\norigin: [-10.0, -5.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";

/// Whether free space (4-connected free cells) joins two cells.
pub fn connected(m: &Made, from: (usize, usize), to: (usize, usize)) -> bool {
    let (w, h) = (m.raster.w, m.raster.h);
    let mut seen = vec![false; w * h];
    let mut queue = VecDeque::from([from]);
    seen[from.1 * w + from.0] = true;
    while let Some((x, y)) = queue.pop_front() {
        if (x, y) == to {
            return true;
        }
        for (nx, ny) in neighbours4(x, y, w, h) {
            if !m.blocked(nx, ny) && !seen[ny * w + nx] {
                seen[ny * w + nx] = true;
                queue.push_back((nx, ny));
            }
        }
    }
    false
}

/// Octile grid length (cells; 8-connected, no corner cutting, diagonal √2) between two cells.
pub fn octile_length(m: &Made, from: (usize, usize), to: (usize, usize)) -> Option<f64> {
    let (w, h) = (m.raster.w, m.raster.h);
    octile_distance(w, h, |x, y| !m.blocked(x, y), from, to)
}

/// Free cells needed around the suggested start and goal (in cells, each way), on every
/// map but the narrow maze.
pub const MARGIN_CELLS: usize = 2;

/// Checks a made map: start and goal free with a margin, and joined by free space.
pub fn check(m: &Made) {
    for p in [m.start, m.goal] {
        let (cx, cy) = m.cell_of(p);
        for y in cy - m.margin..=cy + m.margin {
            for x in cx - m.margin..=cx + m.margin {
                assert!(
                    !m.blocked(x, y),
                    "{}: cell ({x}, {y}) near {p:?} is blocked",
                    m.name
                );
            }
        }
    }
    assert!(
        connected(m, m.cell_of(m.start), m.cell_of(m.goal)),
        "{}: no free route from start to goal",
        m.name
    );
}

fn main() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../maps/real");
    let preview = dir.join("preview");
    std::fs::create_dir_all(&preview).expect("create maps/real/preview");
    let mut rows = Vec::new();
    for m in all() {
        check(&m);
        let file = format!("{}.png", m.name);
        let img = image::GrayImage::from_raw(
            m.raster.w as u32,
            m.raster.h as u32,
            m.raster.image_bytes(),
        )
        .expect("raster size");
        img.save(dir.join(&file)).expect("write PNG");
        let load_path = if m.name == "office" {
            std::fs::write(dir.join("office.yaml"), OFFICE_YAML).expect("write YAML");
            dir.join("office.yaml")
        } else {
            dir.join(&file)
        };
        let map = ObstacleMap::load(&load_path).expect("reload map");
        let s = map.stats();
        assert_eq!(
            s.obstacle_cells,
            m.obstacle_cells(),
            "{}: round trip",
            m.name
        );
        assert_eq!(map.resolution(), m.resolution);
        assert_eq!(map.origin(), m.origin);
        for p in [m.start, m.goal] {
            let p = Point::new(p[0], p[1]);
            assert!(
                map.point_in_box(p) && !map.point_in_obstacle(p),
                "{}: {p}",
                m.name
            );
        }
        let cells = octile_length(&m, m.cell_of(m.start), m.cell_of(m.goal)).expect("route");
        let octile = cells * m.resolution;
        if m.name != "office" {
            std::fs::write(preview.join(format!("{}.svg", m.name)), map.render_svg())
                .expect("write SVG");
        }
        println!(
            "{}: {} x {} cells, {} obstacle cells, {} regions, {} vertices, {} pieces, octile start-goal {:.3}",
            m.name, m.raster.w, m.raster.h, s.obstacle_cells, s.regions, s.vertices, s.pieces, octile
        );
        rows.push((m, s, octile, load_path));
    }
    let mut readme = String::from(README_HEAD);
    for (m, s, octile, path) in &rows {
        let file = path
            .file_name()
            .and_then(|f| f.to_str())
            .unwrap_or_default();
        readme.push_str(&format!(
            "| `{file}` | {} x {} | {} | {} | ({}, {}) | ({}, {}) | {:.3} | {} |\n",
            m.raster.w,
            m.raster.h,
            m.resolution,
            s.obstacle_cells,
            m.start[0],
            m.start[1],
            m.goal[0],
            m.goal[1],
            octile,
            m.what
        ));
    }
    readme.push_str(README_TAIL);
    std::fs::write(dir.join("README.md"), readme).expect("write README");
}

const README_HEAD: &str = "# Made-up real-world maps

Maps shaped like the places a mobile robot works in, where routes must wind: rooms joined
by off-centre doors, warehouse aisles joined only at alternating ends, two mazes (one of
1-wide corridors), and an office floor as a ROS map_server map. Black is obstacle, white free; in `office.png` grey 205 is
unknown (outside the building), which the ROS loader counts as obstacle, and 254 is free.

| file | cells | resolution | obstacle cells | suggested start | suggested goal | octile length | what |
| --- | --- | ---: | ---: | --- | --- | ---: | --- |
";

const README_TAIL: &str = "
Start and goal are world coordinates (origin bottom-left, y up; for the office, metres in
the ROS frame), cell centres near opposite corners, free with at least 2 free cells around
them (in the narrow maze, the corner cells of its 1-wide corridors). *Octile length* is the shortest 8-connected path between their cells' centres that
never cuts a blocked cell's corner (diagonal √2), in world units, like a Moving AI
scenario's `optimal_length`: such a path is collision-free, so the best any-angle route is
never longer.

`office.yaml` (load this one; `ObstacleMap::load(\"maps/real/office.yaml\")`):

```yaml
image: office.png
mode: trinary
resolution: 0.05
origin: [-10.0, -5.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
```

Previews of the small maps (obstacle pixels grey, traced outlines red): `preview/*.svg`.

## How they were made

Deterministically, by `crates/geometry/examples/make_real_maps.rs`:

```
cargo run --release -p imoabc-geometry --example make_real_maps
```

The script draws each map from rectangles (rooms, shelves, walls, doors, furniture), the
maze by a depth-first search and the office's door and furniture positions from a seeded
SplitMix64, checks that start and goal are free and joined by free space, writes the PNGs,
the YAML, the previews and this README, and reloads every file to check the round trip.
Rerunning it reproduces the files byte for byte; `crates/geometry/tests/real_maps.rs`
regenerates the maps and compares them with these files cell for cell.
";
