//! Geometry benches: segment clearance, collision and inside-length queries on the bundled
//! maps (and the brute-force pixel reference, for the ratio), and polygonization time (up to
//! 2048 x 2048 cells, and the Moving AI Boston and made-up office maps).
//!
//! The `clearance_vs_naive/naive_compound` rows are the baseline: the obvious parry2d
//! construction (one `Compound` of the row-merged obstacle rectangles, queried with
//! `parry2d::query::distance` against a `Segment`), on the same segments in the same run,
//! so the ratio to `bvh` (our query) is measured side by side.
//!
//! `cargo bench --bench geometry`. Each query bench runs a fixed batch of random segments
//! per iteration; divide the reported time by the batch size (or read the element
//! throughput) for the time per query.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use imoabc_geometry::dev::raster_reference::PixelReference;
use imoabc_geometry::parry2d_f64;
use imoabc_geometry::{ObstacleMap, Point};

#[path = "../crates/geometry/examples/support/mod.rs"]
mod support;
use support::{big_mask, Rng};

/// Planner-like segments: a uniform start in the map, a direction and a length up to 30.
fn segments(n: usize, seed: u64) -> Vec<(Point, Point)> {
    let mut rng = Rng(seed);
    (0..n)
        .map(|_| {
            let a = Point::new(100.0 * rng.unit(), 100.0 * rng.unit());
            let ang = std::f64::consts::TAU * rng.unit();
            let len = 30.0 * rng.unit();
            let b = Point::new(
                (a.x + len * ang.cos()).clamp(0.0, 100.0),
                (a.y + len * ang.sin()).clamp(0.0, 100.0),
            );
            (a, b)
        })
        .collect()
}

/// Segments of one length from uniform starts in random directions, clipped to the map.
fn fixed_segments(n: usize, len: f64, seed: u64) -> Vec<(Point, Point)> {
    let mut rng = Rng(seed);
    (0..n)
        .map(|_| {
            let a = Point::new(100.0 * rng.unit(), 100.0 * rng.unit());
            let ang = std::f64::consts::TAU * rng.unit();
            let b = Point::new(
                (a.x + len * ang.cos()).clamp(0.0, 100.0),
                (a.y + len * ang.sin()).clamp(0.0, 100.0),
            );
            (a, b)
        })
        .collect()
}

fn maps() -> Vec<(String, ObstacleMap)> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/maps");
    (1..=4)
        .map(|i| {
            let name = format!("map{i}");
            (
                name.clone(),
                ObstacleMap::load(format!("{dir}/{name}.bmp")).expect("bundled map"),
            )
        })
        .collect()
}

/// The naive parry2d baseline: a `Compound` of the obstacle cells merged along rows into
/// rectangles (parry builds the compound's own BVH), no pruning of ours.
struct NaiveCompound {
    compound: parry2d_f64::shape::Compound,
}

impl NaiveCompound {
    /// Distance from segment `pq` to the obstacles (0 when they meet).
    fn clearance(&self, p: Point, q: Point) -> f64 {
        use parry2d_f64::math::Isometry;
        let segment = parry2d_f64::shape::Segment::new(p, q);
        parry2d_f64::query::distance(
            &Isometry::identity(),
            &segment,
            &Isometry::identity(),
            &self.compound,
        )
        .expect("segment-compound distance is supported")
    }
}

fn naive_compound(map: &ObstacleMap) -> NaiveCompound {
    use parry2d_f64::math::{Isometry, Vector};
    use parry2d_f64::shape::SharedShape;
    let grid = map.occupancy().expect("raster map");
    let (res, origin) = (grid.resolution(), map.bounds().min);
    let mut shapes = Vec::new();
    for y in 0..grid.height() as i64 {
        let mut x = 0;
        while x < grid.width() as i64 {
            if !grid.occ(x, y) {
                x += 1;
                continue;
            }
            let x0 = x;
            while x < grid.width() as i64 && grid.occ(x, y) {
                x += 1;
            }
            let (hx, hy) = (0.5 * (x - x0) as f64 * res, 0.5 * res);
            let centre = Vector::new(
                origin.x + x0 as f64 * res + hx,
                origin.y + y as f64 * res + hy,
            );
            shapes.push((
                Isometry::translation(centre.x, centre.y),
                SharedShape::cuboid(hx, hy),
            ));
        }
    }
    NaiveCompound {
        compound: parry2d_f64::shape::Compound::new(shapes),
    }
}

const BATCH: usize = 1000;

/// The criterion group `group`: `batch` (a run over the [`BATCH`] segments) timed on
/// each map, as its `bvh` row.
fn per_map<T>(
    c: &mut Criterion,
    group: &str,
    maps: &[(String, ObstacleMap)],
    batch: impl Fn(&ObstacleMap) -> T,
) {
    let mut g = c.benchmark_group(group);
    g.throughput(Throughput::Elements(BATCH as u64));
    for (name, map) in maps {
        g.bench_with_input(BenchmarkId::new("bvh", name), map, |b, m| {
            b.iter(|| batch(m))
        });
    }
    g.finish();
}
const REF_BATCH: usize = 50;

fn queries(c: &mut Criterion) {
    let segs = segments(BATCH, 1);
    let ref_segs = &segs[..REF_BATCH];
    let maps = maps();
    per_map(c, "segment_clearance", &maps, |m| {
        let mut s = 0.0;
        for &(p, q) in &segs {
            s += m.segment_clearance(black_box(p), black_box(q)).distance;
        }
        s
    });

    // The anchor: our clearance against the naive parry2d compound, on segments of
    // length 15 (clipped to the map), both in this group.
    let segs15 = fixed_segments(BATCH, 15.0, 3);
    let mut g = c.benchmark_group("clearance_vs_naive");
    g.throughput(Throughput::Elements(BATCH as u64));
    for (name, map) in &maps {
        let naive = naive_compound(map);
        // The baseline must answer the same question: check it on the batch once.
        for &(p, q) in &segs15 {
            let (ours, theirs) = (map.segment_clearance(p, q).distance, naive.clearance(p, q));
            assert!(
                (ours - theirs).abs() <= 1e-9 * (1.0 + ours),
                "{name}: {ours} vs {theirs} for {p} -> {q}"
            );
        }
        g.bench_with_input(BenchmarkId::new("bvh", name), map, |b, m| {
            b.iter(|| {
                let mut s = 0.0;
                for &(p, q) in &segs15 {
                    s += m.segment_clearance(black_box(p), black_box(q)).distance;
                }
                s
            })
        });
        g.bench_with_input(BenchmarkId::new("naive_compound", name), &naive, |b, n| {
            b.iter(|| {
                let mut s = 0.0;
                for &(p, q) in &segs15 {
                    s += n.clearance(black_box(p), black_box(q));
                }
                s
            })
        });
    }
    g.finish();

    per_map(c, "segment_collision", &maps, |m| {
        segs.iter()
            .filter(|&&(p, q)| m.segment_collides(black_box(p), black_box(q)))
            .count()
    });
    per_map(c, "segment_inside_length", &maps, |m| {
        segs.iter()
            .map(|&(p, q)| m.segment_inside_length(black_box(p), black_box(q)))
            .sum::<f64>()
    });

    let mut g = c.benchmark_group("reference");
    g.throughput(Throughput::Elements(REF_BATCH as u64));
    g.sample_size(10);
    for (name, map) in &maps {
        let r = PixelReference::new(map.occupancy().expect("raster"));
        g.bench_with_input(BenchmarkId::new("clearance", name), &r, |b, r| {
            b.iter(|| {
                ref_segs
                    .iter()
                    .map(|&(p, q)| r.segment_distance(black_box(p), black_box(q)))
                    .sum::<f64>()
            })
        });
        g.bench_with_input(BenchmarkId::new("collision", name), &r, |b, r| {
            b.iter(|| {
                ref_segs
                    .iter()
                    .filter(|&&(p, q)| r.segment_meets_interior(black_box(p), black_box(q)))
                    .count()
            })
        });
    }
    g.finish();
}

fn polygonize(c: &mut Criterion) {
    let mut g = c.benchmark_group("polygonize");
    g.sample_size(10);
    let map4 =
        ObstacleMap::load(concat!(env!("CARGO_MANIFEST_DIR"), "/maps/map4.bmp")).expect("map4");
    let m4 = map4.occupancy().expect("raster").cells().to_vec();
    g.bench_function("map4_100x100", |b| {
        b.iter(|| ObstacleMap::from_mask(100, 100, black_box(&m4), 1.0, [0.0, 0.0]).expect("map"))
    });
    let big = big_mask(1000, 1000.0);
    let stats = ObstacleMap::from_mask(1000, 1000, &big, 1.0, [0.0, 0.0])
        .expect("map")
        .stats();
    eprintln!(
        "1000x1000 map: {} obstacle cells, {} regions, {} vertices, {} pieces",
        stats.obstacle_cells, stats.regions, stats.vertices, stats.pieces
    );
    g.bench_function("random_1000x1000", |b| {
        b.iter(|| {
            ObstacleMap::from_mask(1000, 1000, black_box(&big), 1.0, [0.0, 0.0]).expect("map")
        })
    });
    // Large maps (ROS maps at 0.05 m reach these sizes): the same generator at 1024 and 2048
    // (its cover grows with the size: about 33 % and 80 %), and 20 % independent random cells
    // at 2048, the worst case for outline tracing (300 k regions).
    for n in [1024, 2048] {
        let mask = big_mask(n, n as f64);
        g.bench_function(format!("random_{n}x{n}"), |b| {
            b.iter(|| ObstacleMap::from_mask(n, n, black_box(&mask), 1.0, [0.0, 0.0]).expect("map"))
        });
    }
    let mut rng = Rng(7);
    let noise: Vec<bool> = (0..2048 * 2048).map(|_| rng.unit() < 0.2).collect();
    g.bench_function("noise20_2048x2048", |b| {
        b.iter(|| {
            ObstacleMap::from_mask(2048, 2048, black_box(&noise), 1.0, [0.0, 0.0]).expect("map")
        })
    });
    // Real maps: the Moving AI Boston map (256 x 256) and the made-up office (1200 x 1000).
    for (name, file) in [
        ("boston_256x256", "movingai/Boston_0_256.map"),
        ("office_1200x1000", "real/office.yaml"),
    ] {
        let map = ObstacleMap::load(format!("{}/maps/{file}", env!("CARGO_MANIFEST_DIR")))
            .expect("bundled map");
        let grid = map.occupancy().expect("raster").clone();
        g.bench_function(name, |b| {
            b.iter(|| ObstacleMap::from_grid(black_box(grid.clone())))
        });
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(2));
    targets = queries, polygonize
}
criterion_main!(benches);
