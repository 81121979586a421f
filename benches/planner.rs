//! Planner benchmarks: one path evaluation, one IMOABC cycle and a whole plan on map 1
//! (colony 100, 200 iterations), and the rayon speed-up of a whole plan (1 vs 2 threads).

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use imoabc::geometry::ObstacleMap;
use imoabc::planner::Planner;
use imoabc_core::algorithms::Imoabc;
use imoabc_core::problems::Uf;
use imoabc_core::{optimize, Algorithm, Context, Problem, RunOptions, Termination};
use std::hint::black_box;

#[path = "../crates/geometry/examples/support/mod.rs"]
mod support;
use support::Rng;

fn map1() -> ObstacleMap {
    ObstacleMap::load(concat!(env!("CARGO_MANIFEST_DIR"), "/maps/map1.bmp")).expect("map 1")
}

fn path_evaluation(c: &mut Criterion) {
    let map = map1();
    let planner = Planner::new(&map);
    let problem = planner.problem().unwrap();
    // A fixed set of random decision vectors inside the bounds, drawn before the timing.
    let bounds = problem.bounds();
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let xs: Vec<Vec<f64>> = (0..256)
        .map(|_| {
            bounds
                .iter()
                .map(|&(lo, hi)| lo + rng.unit() * (hi - lo))
                .collect()
        })
        .collect();
    let mut f = [0.0; 2];
    let mut i = 0;
    c.bench_function("path evaluation (map 1, 6 waypoints)", |b| {
        b.iter(|| {
            i = (i + 1) % xs.len();
            black_box(problem.evaluate(black_box(&xs[i]), &mut f))
        })
    });
}

fn imoabc_cycle(c: &mut Criterion) {
    let map = map1();
    let planner = Planner::new(&map);
    let problem = planner.problem().unwrap();
    let algorithm = Imoabc::default();
    let options = RunOptions::new(1, Termination::cycles(1000));
    c.bench_function("IMOABC cycle (map 1, colony 100)", |b| {
        b.iter_batched(
            || {
                let mut ctx = Context::new(&problem, &options).unwrap();
                let state = algorithm.initialize(&mut ctx).unwrap();
                (ctx, state)
            },
            |(mut ctx, mut state)| {
                algorithm.cycle(&mut state, &mut ctx).unwrap();
                black_box(state)
            },
            BatchSize::SmallInput,
        )
    });
}

fn whole_plan(c: &mut Criterion) {
    let map = map1();
    let mut group = c.benchmark_group("whole plan (map 1, colony 100, 200 iterations)");
    group.sample_size(10);
    for threads in [1, 2] {
        group.bench_function(format!("{threads} thread(s)"), |b| {
            b.iter(|| {
                Planner::new(&map)
                    .seed(1)
                    .threads(Some(threads))
                    .plan()
                    .unwrap()
            })
        });
    }
    group.finish();
}

fn reference_front_map1(c: &mut Criterion) {
    let map = map1();
    let mut group = c.benchmark_group("reference front (map 1, 40 levels)");
    group.sample_size(10);
    group.bench_function("case 1", |b| {
        b.iter(|| imoabc::reference::reference_front(&map, [0.0, 0.0], [100.0, 100.0], 40).unwrap())
    });
    group.finish();
}

/// A 256 x 256 street map in the manner of Moving AI's Boston_0_256, generated so the
/// bench needs no files: districts of city blocks on street grids turned by different
/// angles (so block edges are pixel staircases, with thousands of convex corners), streets
/// 3 to 9 pixels wide, and some blocks left out (squares). Row-major, row 0 the top.
fn city_mask() -> Vec<bool> {
    const N: usize = 256;
    // A small integer hash: deterministic block sizes without a random number crate.
    let hash = |a: i64, b: i64, k: u64| {
        let mut h = (a as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15)
            ^ (b as u64).wrapping_mul(0xC2B2_AE3D_27D4_EB4F)
            ^ k.wrapping_mul(0x1656_67B1_9E37_79F9);
        h ^= h >> 29;
        h = h.wrapping_mul(0xBF58_476D_1CE4_E5B9);
        h ^= h >> 32;
        h
    };
    // Districts: (angle in degrees, block period along u and v).
    let districts = [
        (33.0f64, 26.0, 19.0),
        (-48.0, 23.0, 29.0),
        (8.0, 31.0, 17.0),
        (61.0, 21.0, 24.0),
    ];
    let mut mask = vec![false; N * N];
    for row in 0..N {
        for col in 0..N {
            let (x, y) = (col as f64 + 0.5, (N - 1 - row) as f64 + 0.5);
            // District by quadrant, with a wavy border.
            let wave = 12.0 * (y / 37.0).sin();
            let d = usize::from(x + wave > 128.0) + 2 * usize::from(y - wave > 120.0);
            let (deg, pu, pv) = districts[d];
            let (s, c) = deg.to_radians().sin_cos();
            let (u, v) = (c * x + s * y, -s * x + c * y);
            let (bu, bv) = ((u / pu).floor() as i64, (v / pv).floor() as i64);
            let h = hash(bu, bv, d as u64);
            if h % 11 == 0 {
                continue; // a square
            }
            let (su, sv) = (3.0 + (h >> 8) as f64 % 7.0, 3.0 + (h >> 16) as f64 % 7.0);
            let (fu, fv) = (u - bu as f64 * pu, v - bv as f64 * pv);
            mask[row * N + col] = fu > su && fv > sv;
        }
    }
    mask
}

/// The reference front on a Boston-sized street map (256 x 256, about 3,600 convex
/// corners, 40 levels), from a corner square to the opposite corner: with a fresh
/// visibility graph (as `imoabc reference` runs it) and with a graph whose visible lists
/// are already cached (a second query on the same map).
fn reference_front_city(c: &mut Criterion) {
    let mask = city_mask();
    let map = ObstacleMap::from_mask(256, 256, &mask, 1.0, [0.0, 0.0]).expect("city map");
    let (start, goal) = ([4.5, 251.5], [251.5, 4.5]);
    let mut group = c.benchmark_group("reference front (256 x 256 city, 40 levels)");
    group.sample_size(10);
    group.bench_function("fresh graph", |b| {
        b.iter(|| imoabc::reference::reference_front(&map, start, goal, 40).unwrap())
    });
    let graph = imoabc::roadmap::VisibilityGraph::new(&map);
    imoabc::reference::reference_front_with(&graph, start, goal, 40).unwrap();
    group.bench_function("cached graph", |b| {
        b.iter(|| imoabc::reference::reference_front_with(&graph, start, goal, 40).unwrap())
    });
    group.finish();
}

fn whole_uf_run_threads(c: &mut Criterion) {
    let problem = Uf::standard(1).unwrap();
    let mut group =
        c.benchmark_group("whole IMOABC UF1 run (20,000 evaluations, parallel evaluation)");
    group.sample_size(10);
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        group.bench_function(format!("{threads} thread(s)"), |b| {
            b.iter(|| {
                pool.install(|| {
                    optimize(
                        &Imoabc::default(),
                        &problem,
                        &RunOptions::new(1, Termination::evaluations(20_000)),
                        None,
                    )
                    .unwrap()
                })
            })
        });
    }
    group.finish();
}

criterion_group!(
    benches,
    path_evaluation,
    imoabc_cycle,
    whole_plan,
    reference_front_map1,
    reference_front_city,
    whole_uf_run_threads
);
criterion_main!(benches);
