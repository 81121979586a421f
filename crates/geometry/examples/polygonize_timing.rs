//! Wall-clock polygonization time of large maps (a quick check beside the criterion bench
//! `polygonize` group in `benches/geometry.rs`):
//! `cargo run --release -p imoabc-geometry --example polygonize_timing [REPEATS [FILTER]]`
//! (FILTER: only the maps whose `name width` contains it, e.g. `cells, 20 % 2048`).
//!
//! Builds `ObstacleMap::from_mask` (trace outlines + rectangles + BVHs) on 1024 × 1024 and
//! 2048 × 2048 maps: random blocks (the bench's generator, whose cover grows with the size,
//! and the same at a constant 30 % cover) and independent random cells (20 %, the worst case
//! for outline tracing); also on the Moving AI Boston map and the made-up office ROS map.
//! Prints the median of the runs.

use std::path::Path;
use std::time::Instant;

use imoabc_geometry::ObstacleMap;

mod support;
use support::{big_mask, stats_line, Rng};

fn time(name: &str, w: usize, h: usize, mask: &[bool], repeats: usize) {
    if let Some(filter) = std::env::args().nth(2) {
        if !format!("{name} {w}").contains(&filter) {
            return;
        }
    }
    let mut times = Vec::with_capacity(repeats);
    let mut stats = None;
    for _ in 0..repeats {
        let t = Instant::now();
        let map = ObstacleMap::from_mask(w, h, mask, 1.0, [0.0, 0.0]).expect("map");
        times.push(t.elapsed().as_secs_f64());
        stats = Some(map.stats());
    }
    times.sort_by(f64::total_cmp);
    let s = stats.expect("at least one run");
    println!(
        "{name:<22} {w:>5} x {h:<5} median {:>8.1} ms  (min {:>7.1}, max {:>7.1}; {} runs)  {}",
        1e3 * times[times.len() / 2],
        1e3 * times[0],
        1e3 * times[times.len() - 1],
        repeats,
        stats_line(s, "obstacle cells")
    );
}

fn main() {
    let repeats: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(7)
        .max(1);
    let maps = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../maps");
    for (name, path) in [
        ("boston (movingai)", maps.join("movingai/Boston_0_256.map")),
        ("office (ROS, real/)", maps.join("real/office.yaml")),
    ] {
        match ObstacleMap::load(&path) {
            Ok(m) => {
                let g = m.occupancy().expect("raster map");
                time(name, g.width(), g.height(), g.cells(), repeats);
            }
            Err(e) => println!("{name}: skipped ({e})"),
        }
    }
    for n in [1024, 2048] {
        time("random blocks", n, n, &big_mask(n, n as f64), repeats);
        time("random blocks, 30 %", n, n, &big_mask(n, 1000.0), repeats);
        // Worst case for the outlines: independent random cells (like random-32-32-20).
        let mut rng = Rng(7);
        let noise: Vec<bool> = (0..n * n).map(|_| rng.unit() < 0.2).collect();
        time("random cells, 20 %", n, n, &noise, repeats);
    }
}
