//! Core benches: one UF1 evaluation, fast non-dominated sorting and an archive update at
//! 100 and 200 solutions, and a whole IMOABC run of 20,000 evaluations on UF1.
//!
//! `cargo bench --bench core`. The sets are UF1 evaluations of random points pulled
//! towards the Pareto set, so they hold several fronts, like a colony in mid-run.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, BatchSize, BenchmarkId, Criterion};
use imoabc_core::algorithms::Imoabc;
use imoabc_core::pareto::archive::{Archive, ArchiveConfig};
use imoabc_core::pareto::sorting::fast_non_dominated_sort;
use imoabc_core::problems::Uf;
use imoabc_core::{optimize, Problem, RunOptions, Solution, Termination};

#[path = "../crates/geometry/examples/support/mod.rs"]
mod support;
use support::Rng;

/// `n` evaluated UF1 solutions near the Pareto set (x_j = sin(6π x1 + jπ/n) + noise).
fn uf1_set(n: usize, seed: u64) -> Vec<Solution> {
    let p = Uf::standard(1).expect("UF1");
    let d = p.dimension();
    let mut rng = Rng(seed);
    (0..n)
        .map(|_| {
            let x1 = rng.unit();
            let mut x = vec![x1; d];
            for (j, v) in x.iter_mut().enumerate().skip(1) {
                let ps = (6.0 * std::f64::consts::PI * x1
                    + (j + 1) as f64 * std::f64::consts::PI / d as f64)
                    .sin();
                *v = (ps + 0.05 * (rng.unit() - 0.5)).clamp(-1.0, 1.0);
            }
            let mut s = Solution::unevaluated(x, 2);
            s.violation = p.evaluate(&s.x, &mut s.objectives);
            s
        })
        .collect()
}

fn uf1_evaluation(c: &mut Criterion) {
    let p = Uf::standard(1).expect("UF1");
    let set = uf1_set(64, 1);
    let mut f = [0.0; 2];
    let mut i = 0;
    c.bench_function("uf1_evaluation", |b| {
        b.iter(|| {
            i = (i + 1) % set.len();
            black_box(p.evaluate(black_box(&set[i].x), &mut f));
            black_box(f)
        })
    });
}

fn sorting_and_archive(c: &mut Criterion) {
    let mut group = c.benchmark_group("pareto");
    for n in [100usize, 200] {
        let set = uf1_set(n, n as u64);
        group.bench_with_input(BenchmarkId::new("non_dominated_sort", n), &set, |b, set| {
            b.iter(|| black_box(fast_non_dominated_sort(black_box(set))))
        });
        // An archive of 100 (R_n = 0.002, the IMOABC default) updated with the whole set.
        let config = ArchiveConfig {
            capacity: 100,
            neighbourhood_radius: 0.002,
            truncation: Default::default(),
        };
        let mut seeded = Archive::new(config);
        seeded.update(uf1_set(100, 99).iter());
        group.bench_with_input(BenchmarkId::new("archive_update", n), &set, |b, set| {
            b.iter_batched_ref(
                || seeded.clone(),
                |archive| black_box(archive.update(black_box(set).iter())),
                BatchSize::SmallInput,
            )
        });
    }
    group.finish();
}

fn imoabc_run(c: &mut Criterion) {
    let p = Uf::standard(1).expect("UF1");
    let options = RunOptions {
        seed: 1,
        termination: Termination::evaluations(20_000),
        parallel: false,
    };
    let mut group = c.benchmark_group("imoabc");
    group.sample_size(20);
    group.bench_function("uf1_20000_evaluations", |b| {
        b.iter(|| black_box(optimize(&Imoabc::default(), &p, &options, None).expect("run")))
    });
    group.finish();
}

criterion_group!(benches, uf1_evaluation, sorting_and_archive, imoabc_run);
criterion_main!(benches);
