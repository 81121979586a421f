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

/// SplitMix64.
struct Rng(u64);

impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A deterministic `n × n` mask of `n² / 2500` random discs and rotated rectangles, the
/// generator of `big_mask` in `benches/geometry.rs`, with the shape sizes scaled by `size`
/// (the bench uses `size = n`; `size = 1000` keeps the cover near 30 % at every `n`).
fn big_mask(n: usize, size: f64) -> Vec<bool> {
    let mut rng = Rng(42);
    let shapes: Vec<(f64, f64, f64, f64, f64)> = (0..(n * n) / 2500)
        .map(|_| {
            let s = n as f64;
            (
                s * rng.unit(),
                s * rng.unit(),
                size * (0.005 + 0.02 * rng.unit()),
                size * (0.005 + 0.02 * rng.unit()),
                rng.unit() * 3.0,
            )
        })
        .collect();
    let mut mask = vec![false; n * n];
    for &(cx, cy, w, h, ang) in &shapes {
        let (sn, cs) = ang.sin_cos();
        let r = w.max(h) * 1.5;
        let (x0, x1) = ((cx - r).max(0.0) as usize, ((cx + r) as usize).min(n - 1));
        let (y0, y1) = ((cy - r).max(0.0) as usize, ((cy + r) as usize).min(n - 1));
        for y in y0..=y1 {
            for x in x0..=x1 {
                let (dx, dy) = (x as f64 + 0.5 - cx, y as f64 + 0.5 - cy);
                let (u, v) = (dx * cs + dy * sn, -dx * sn + dy * cs);
                if (u.abs() <= w && v.abs() <= h) || (ang > 2.0 && u * u + v * v <= w * w) {
                    mask[y * n + x] = true;
                }
            }
        }
    }
    mask
}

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
        "{name:<22} {w:>5} x {h:<5} median {:>8.1} ms  (min {:>7.1}, max {:>7.1}; {} runs)  \
         {} obstacle cells, {} regions, {} holes, {} vertices, {} pieces, {} pinches",
        1e3 * times[times.len() / 2],
        1e3 * times[0],
        1e3 * times[times.len() - 1],
        repeats,
        s.obstacle_cells,
        s.regions,
        s.holes,
        s.vertices,
        s.pieces,
        s.pinches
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
