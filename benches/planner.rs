//! Planner benchmarks: one path evaluation, one IMOABC cycle and a whole plan on map 1
//! (colony 100, 200 iterations), and the rayon speed-up of a whole plan (1 vs 2 threads).

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use imoabc::geometry::ObstacleMap;
use imoabc::planner::Planner;
use imoabc_core::algorithms::Imoabc;
use imoabc_core::problems::Uf;
use imoabc_core::{optimize, Algorithm, Context, Problem, RunOptions, Termination};
use std::hint::black_box;

fn map1() -> ObstacleMap {
    ObstacleMap::load(concat!(env!("CARGO_MANIFEST_DIR"), "/maps/map1.bmp")).expect("map 1")
}

fn path_evaluation(c: &mut Criterion) {
    let map = map1();
    let planner = Planner::new(&map);
    let problem = planner.problem().unwrap();
    // A fixed set of random decision vectors inside the bounds (xorshift, no allocation in the loop).
    let bounds = problem.bounds();
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let xs: Vec<Vec<f64>> = (0..256)
        .map(|_| {
            bounds
                .iter()
                .map(|&(lo, hi)| lo + next() * (hi - lo))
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
    whole_uf_run_threads
);
criterion_main!(benches);
