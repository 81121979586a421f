//! `imoabc scen`: run Moving AI scenarios and compare the planner with the octile optimum
//! and the exact reference front, bucket by bucket (OMPL-style time-to-quality).

use super::{progress_bar, write_json, CliError};
use imoabc::algorithm::AlgorithmKind;
use imoabc::dev::experiments::paths::median;
use imoabc::geometry::{load_scenarios, scenario_map_path, MapLookup, ObstacleMap, Scenario};
use imoabc::planner::{Planner, Preset};
use imoabc::reference::{hypervolume_ratio, reference_front};
use serde::Serialize;
use std::path::PathBuf;
use std::time::Instant;

/// Arguments of `imoabc scen`.
#[derive(clap::Args, Debug)]
pub struct ScenArgs {
    /// The Moving AI scenario file (`.scen`); its map is looked up as the scenarios name it
    /// (relative to this file), then by its file name beside this file.
    pub file: PathBuf,
    /// Buckets to run: a comma-separated list of ranges "A..B" (inclusive) and single
    /// numbers, e.g. "70,94" or "0..10,50"; default: all.
    #[arg(long, value_parser = parse_buckets)]
    pub buckets: Option<Buckets>,
    /// Scenarios per bucket (spread evenly over the bucket's scenarios).
    #[arg(long, default_value_t = 1)]
    pub per_bucket: usize,
    /// The optimizer.
    #[arg(long, default_value = "imoabc", ignore_case = true,
          value_parser = super::algorithm_parser(&AlgorithmKind::EVERY))]
    pub algorithm: AlgorithmKind,
    /// Settings preset: guided or paper.
    #[arg(long, default_value = "guided")]
    pub preset: Preset,
    /// Colony size (default: the preset's).
    #[arg(long)]
    pub colony: Option<usize>,
    /// Iterations (default: the preset's).
    #[arg(long)]
    pub iterations: Option<usize>,
    /// Seed of every plan.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Clearance levels of each exact reference front.
    #[arg(long, default_value_t = 40)]
    pub reference_levels: usize,
    /// Write every scenario's numbers as JSON.
    #[arg(long)]
    pub json: Option<PathBuf>,
}

/// The buckets selected by `--buckets`: inclusive ranges.
#[derive(Clone, Debug, PartialEq)]
pub struct Buckets(Vec<(u32, u32)>);

impl Buckets {
    /// Whether bucket `b` is in one of the ranges.
    fn contains(&self, b: u32) -> bool {
        self.0.iter().any(|&(lo, hi)| (lo..=hi).contains(&b))
    }
}

/// Parses a comma-separated list of "A..B" and "A".
fn parse_buckets(s: &str) -> Result<Buckets, String> {
    let bad = |part: &str| {
        format!("expected buckets as a comma-separated list of A..B (A <= B) and A, got '{part}' in '{s}'")
    };
    let ranges = s
        .split(',')
        .map(|part| {
            let (a, b) = match part.split_once("..") {
                Some((a, b)) => (a.trim(), b.trim()),
                None => (part.trim(), part.trim()),
            };
            let a: u32 = a.parse().map_err(|_| bad(part))?;
            let b: u32 = b.parse().map_err(|_| bad(part))?;
            if a > b {
                return Err(bad(part));
            }
            Ok((a, b))
        })
        .collect::<Result<Vec<_>, String>>()?;
    Ok(Buckets(ranges))
}

/// One scenario's outcome.
#[derive(Clone, Debug, Serialize)]
pub struct ScenRow {
    /// The scenario's bucket.
    pub bucket: u32,
    /// Start and goal (world coordinates, cell centres).
    pub start: [f64; 2],
    /// The goal.
    pub goal: [f64; 2],
    /// The scenario's octile optimum.
    pub octile: f64,
    /// The exact shortest route (reference, clearance 0).
    pub exact: f64,
    /// Routes the planner reported.
    pub routes: usize,
    /// The planner's shortest route (NaN without routes).
    pub shortest: f64,
    /// Hypervolume of the planner's front over the reference's.
    pub hypervolume_ratio: f64,
    /// Plan CPU time, one thread (s; wall time where the OS does not report thread CPU).
    pub plan_seconds: f64,
    /// Reference front CPU time, one thread (s).
    pub reference_seconds: f64,
}

/// Picks `per` scenarios spread evenly over each selected bucket, in file order.
fn select(all: &[Scenario], buckets: Option<&Buckets>, per: usize) -> Vec<Scenario> {
    let mut out = Vec::new();
    let mut ids: Vec<u32> = all.iter().map(|s| s.bucket).collect();
    ids.sort_unstable();
    ids.dedup();
    for b in ids {
        if buckets.is_some_and(|set| !set.contains(b)) {
            continue;
        }
        let of: Vec<&Scenario> = all.iter().filter(|s| s.bucket == b).collect();
        let n = per.min(of.len());
        for k in 0..n {
            out.push(of[k * of.len() / n].clone());
        }
    }
    out
}

/// CPU seconds the calling thread has run (Linux `/proc/thread-self/schedstat`, in ns),
/// or wall seconds since the first call where that file is missing.
fn thread_seconds() -> f64 {
    static START: std::sync::OnceLock<Instant> = std::sync::OnceLock::new();
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse::<f64>().ok())
        .map(|ns| ns * 1e-9)
        .unwrap_or_else(|| START.get_or_init(Instant::now).elapsed().as_secs_f64())
}

/// Runs `imoabc scen`.
pub fn run(args: &ScenArgs) -> Result<(), CliError> {
    if args.per_bucket == 0 {
        return Err("--per-bucket must be at least 1".into());
    }
    let all = load_scenarios(&args.file)?;
    let chosen = select(&all, args.buckets.as_ref(), args.per_bucket);
    if chosen.is_empty() {
        return Err(format!(
            "no scenarios in the selected buckets of {}",
            args.file.display()
        )
        .into());
    }
    let (map_path, lookup) = scenario_map_path(&args.file, &chosen[0].map)?;
    if lookup == MapLookup::Beside {
        eprintln!(
            "imoabc: the scenarios name their map `{}`; not found there, using {} beside the scenario file",
            chosen[0].map,
            map_path.display()
        );
    }
    let map = ObstacleMap::load(&map_path)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .map_err(|e| format!("cannot start a thread: {e}"))?;
    let bar = progress_bar(chosen.len() as u64, "scenarios");
    let mut rows = Vec::with_capacity(chosen.len());
    for sc in &chosen {
        let (s, g) = (sc.start_point(), sc.goal_point());
        let (start, goal) = ([s.x, s.y], [g.x, g.y]);
        let row = pool.install(|| -> Result<ScenRow, CliError> {
            let t0 = thread_seconds();
            let mut planner = Planner::new(&map)
                .start(start)
                .goal(goal)
                .algorithm(args.algorithm)
                .preset(args.preset)
                .seed(args.seed);
            if let Some(n) = args.colony {
                planner = planner.colony(n);
            }
            if let Some(n) = args.iterations {
                planner = planner.iterations(n);
            }
            let result = planner.plan()?;
            let plan_seconds = thread_seconds() - t0;
            let t1 = thread_seconds();
            let front = reference_front(&map, start, goal, args.reference_levels)?;
            let reference_seconds = thread_seconds() - t1;
            let shortest = result
                .routes
                .iter()
                .map(|r| r.length)
                .fold(f64::NAN, f64::min);
            Ok(ScenRow {
                bucket: sc.bucket,
                start,
                goal,
                octile: sc.optimal_length,
                exact: front.points.first().map_or(f64::NAN, |p| p.length),
                routes: result.routes.len(),
                shortest,
                hypervolume_ratio: hypervolume_ratio(&result.front(), &front),
                plan_seconds,
                reference_seconds,
            })
        })?;
        rows.push(row);
        bar.inc(1);
    }
    bar.finish_and_clear();
    println!(
        "{} on {} ({} scenarios, seed {}, {} preset; CPU seconds on one thread)",
        args.algorithm,
        map_path.display(),
        rows.len(),
        args.seed,
        args.preset
    );
    println!("| bucket | scenarios | routes | shortest / octile | shortest / exact − 1 | hypervolume ratio | plan CPU s | reference CPU s |");
    println!("|---|---|---|---|---|---|---|---|");
    let mut buckets: Vec<u32> = rows.iter().map(|r| r.bucket).collect();
    buckets.dedup();
    for b in buckets {
        let of: Vec<&ScenRow> = rows.iter().filter(|r| r.bucket == b).collect();
        let m = |f: &dyn Fn(&ScenRow) -> f64| median(of.iter().map(|r| f(r)));
        println!(
            "| {b} | {} | {:.0} | {:.4} | {:+.3} % | {:.3} | {:.3} | {:.3} |",
            of.len(),
            m(&|r| r.routes as f64),
            m(&|r| r.shortest / r.octile),
            100.0 * m(&|r| r.shortest / r.exact - 1.0),
            m(&|r| r.hypervolume_ratio),
            m(&|r| r.plan_seconds),
            m(&|r| r.reference_seconds),
        );
    }
    if let Some(path) = &args.json {
        write_json(path, &rows)?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn buckets_parse() {
        assert_eq!(parse_buckets("3..7"), Ok(Buckets(vec![(3, 7)])));
        assert_eq!(parse_buckets("5"), Ok(Buckets(vec![(5, 5)])));
        assert_eq!(
            parse_buckets("70, 94,0..2"),
            Ok(Buckets(vec![(70, 70), (94, 94), (0, 2)]))
        );
        assert!(parse_buckets("7..3").is_err());
        assert!(parse_buckets("a..b").is_err());
        assert!(parse_buckets("5,").is_err());
        assert!(parse_buckets("5,,6").is_err());
        let set = parse_buckets("1..3,7").unwrap();
        let hits: Vec<u32> = (0..10).filter(|&b| set.contains(b)).collect();
        assert_eq!(hits, [1, 2, 3, 7]);
    }

    #[test]
    fn median_ignores_nan() {
        assert_eq!(median(vec![3.0, f64::NAN, 1.0, 2.0]), 2.0);
        assert_eq!(median(vec![4.0, 1.0]), 2.5);
        assert!(median(vec![f64::NAN]).is_nan());
    }
}
