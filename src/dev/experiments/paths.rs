//! The paper's path experiments (§4.2, Tables 3 and 4): IMOABC, MOABC and ABC on the four
//! bundled maps, case 1 (0,0)→(100,100) and case 2 (0,100)→(100,0), colony 100, 200
//! iterations, summarised as medians over independent runs.

use crate::algorithm::AlgorithmKind;
use crate::geometry::ObstacleMap;
use crate::planner::{Encoding, PlanError, PlanResult, Planner};
pub use crate::reference::path_hypervolume;
use crate::reference::{gap_summary, hypervolume_ratio, length_gap, ReferenceFront};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;

/// The two start/goal cases of the paper's §4.2.
pub const CASES: [([f64; 2], [f64; 2]); 2] =
    [([0.0, 0.0], [100.0, 100.0]), ([0.0, 100.0], [100.0, 0.0])];

/// One run's summary.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PathRunSummary {
    /// Map number (1–4).
    pub map: usize,
    /// Case number (1 or 2).
    pub case: usize,
    /// The algorithm.
    pub algorithm: AlgorithmKind,
    /// The seed.
    pub seed: u64,
    /// Routes found.
    pub routes: usize,
    /// Longest route (NaN when none).
    pub length_max: f64,
    /// Shortest route.
    pub length_min: f64,
    /// Largest safety.
    pub safety_max: f64,
    /// Smallest safety.
    pub safety_min: f64,
    /// Hypervolume of the routes in (length, −safety) with reference point
    /// (2 × straight-line length, 0).
    pub hypervolume: f64,
    /// Hypervolume of the run over that of the exact reference front (NaN without one).
    pub hypervolume_ratio: f64,
    /// Median relative length gap of the run's routes to the reference's shortest route
    /// with at least the same safety (NaN without a reference).
    pub length_gap: f64,
    /// The (length, safety) front.
    pub front: Vec<[f64; 2]>,
}

/// Summarises one plan.
pub fn summarise(
    map: usize,
    case: usize,
    algorithm: AlgorithmKind,
    seed: u64,
    straight: f64,
    r: &PlanResult,
    reference: Option<&ReferenceFront>,
) -> PathRunSummary {
    let lengths: Vec<f64> = r.routes.iter().map(|x| x.length).collect();
    let safeties: Vec<f64> = r.routes.iter().map(|x| x.safety).collect();
    let max = |v: &[f64]| v.iter().copied().fold(f64::NAN, f64::max);
    let min = |v: &[f64]| v.iter().copied().fold(f64::NAN, f64::min);
    let front = r.front();
    PathRunSummary {
        map,
        case,
        algorithm,
        seed,
        routes: r.routes.len(),
        length_max: max(&lengths),
        length_min: min(&lengths),
        safety_max: max(&safeties),
        safety_min: min(&safeties),
        hypervolume: path_hypervolume(&front, straight),
        hypervolume_ratio: reference.map_or(f64::NAN, |f| hypervolume_ratio(&front, f)),
        length_gap: reference.map_or(f64::NAN, |f| gap_summary(&length_gap(&front, f)).median),
        front,
    }
}

/// The median of `values` (NaNs ignored; NaN when nothing is left).
pub fn median(values: impl IntoIterator<Item = f64>) -> f64 {
    let mut v: Vec<f64> = values.into_iter().filter(|x| !x.is_nan()).collect();
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// Medians over the runs of one (map, case, algorithm).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PathCell {
    /// Map number.
    pub map: usize,
    /// Case number.
    pub case: usize,
    /// Algorithm.
    pub algorithm: AlgorithmKind,
    /// Runs that found at least one route, of all runs.
    pub successful_runs: usize,
    /// All runs.
    pub runs: usize,
    /// Median longest route.
    pub length_max: f64,
    /// Median shortest route.
    pub length_min: f64,
    /// Median largest safety.
    pub safety_max: f64,
    /// Median smallest safety.
    pub safety_min: f64,
    /// Median number of routes.
    pub routes: f64,
    /// Median hypervolume.
    pub hypervolume: f64,
    /// Median hypervolume ratio to the exact reference front.
    pub hypervolume_ratio: f64,
    /// Median (over runs) of the median length gap to the reference front.
    pub length_gap: f64,
}

/// Aggregates the runs of one (map, case, algorithm).
pub fn cell(runs: &[&PathRunSummary]) -> PathCell {
    let first = runs[0];
    let m = |f: fn(&PathRunSummary) -> f64| median(runs.iter().map(|r| f(r)));
    PathCell {
        map: first.map,
        case: first.case,
        algorithm: first.algorithm,
        successful_runs: runs.iter().filter(|r| r.routes > 0).count(),
        runs: runs.len(),
        length_max: m(|r| r.length_max),
        length_min: m(|r| r.length_min),
        safety_max: m(|r| r.safety_max),
        safety_min: m(|r| r.safety_min),
        routes: median(runs.iter().map(|r| r.routes as f64)),
        hypervolume: m(|r| r.hypervolume),
        hypervolume_ratio: m(|r| r.hypervolume_ratio),
        length_gap: m(|r| r.length_gap),
    }
}

/// Settings of the experiment.
#[derive(Clone, Debug)]
pub struct PathExperiment {
    /// The maps, numbered from 1.
    pub maps: Vec<ObstacleMap>,
    /// Algorithms to compare.
    pub algorithms: Vec<AlgorithmKind>,
    /// Runs per (map, case, algorithm), seeds `first_seed..first_seed + runs`.
    pub runs: usize,
    /// First seed.
    pub first_seed: u64,
    /// Colony size.
    pub colony: usize,
    /// Iterations.
    pub iterations: usize,
    /// The waypoint encoding.
    pub encoding: Encoding,
    /// Clearance levels of the reference front of each map and case (0: no reference).
    pub reference_levels: usize,
}

/// Every run of the experiment, executed in parallel; `on_done` is called after each run.
pub fn run_paths(
    e: &PathExperiment,
    on_done: &(dyn Fn() + Sync),
) -> Result<Vec<PathRunSummary>, PlanError> {
    let references: Vec<Vec<Option<ReferenceFront>>> = e
        .maps
        .par_iter()
        .map(|m| {
            CASES
                .iter()
                .map(|&(s, g)| {
                    (e.reference_levels > 0)
                        .then(|| {
                            crate::reference::reference_front(m, s, g, e.reference_levels).ok()
                        })
                        .flatten()
                })
                .collect()
        })
        .collect();
    let mut jobs = Vec::new();
    for (mi, _) in e.maps.iter().enumerate() {
        for (ci, _) in CASES.iter().enumerate() {
            for &a in &e.algorithms {
                for r in 0..e.runs as u64 {
                    jobs.push((mi, ci, a, e.first_seed + r));
                }
            }
        }
    }
    jobs.par_iter()
        .map(|&(mi, ci, a, seed)| {
            let (start, goal) = CASES[ci];
            let result = Planner::new(&e.maps[mi])
                .start(start)
                .goal(goal)
                .algorithm(a)
                .colony(e.colony)
                .iterations(e.iterations)
                .encoding(e.encoding)
                .seed(seed)
                .plan()?;
            on_done();
            let straight = ((goal[0] - start[0]).powi(2) + (goal[1] - start[1]).powi(2)).sqrt();
            Ok(summarise(
                mi + 1,
                ci + 1,
                a,
                seed,
                straight,
                &result,
                references[mi][ci].as_ref(),
            ))
        })
        .collect()
}

/// The medians of every (map, case, algorithm), in map, case, algorithm order.
pub fn cells(runs: &[PathRunSummary], algorithms: &[AlgorithmKind]) -> Vec<PathCell> {
    let mut out = Vec::new();
    let maps = runs.iter().map(|r| r.map).max().unwrap_or(0);
    for map in 1..=maps {
        for case in 1..=CASES.len() {
            for &a in algorithms {
                let group: Vec<&PathRunSummary> = runs
                    .iter()
                    .filter(|r| r.map == map && r.case == case && r.algorithm == a)
                    .collect();
                if !group.is_empty() {
                    out.push(cell(&group));
                }
            }
        }
    }
    out
}

/// One row of the markdown table: indicator, which (max/min), value, digits.
type PathRow = (&'static str, &'static str, fn(&PathCell) -> f64, usize);

/// The tables in the shape of the paper's Tables 3 and 4 (one per case), as markdown.
pub fn markdown(cells: &[PathCell], algorithms: &[AlgorithmKind]) -> String {
    let mut s = String::new();
    let maps = cells.iter().map(|c| c.map).max().unwrap_or(0);
    for case in 1..=CASES.len() {
        let (start, goal) = CASES[case - 1];
        let _ = writeln!(
            s,
            "\n**Case {case}: ({}, {}) → ({}, {})**, medians over runs\n",
            start[0], start[1], goal[0], goal[1]
        );
        let _ = write!(s, "| indicator | map | |");
        for a in algorithms {
            let _ = write!(s, " {} |", a.name().to_uppercase());
        }
        let _ = writeln!(s);
        let _ = writeln!(s, "|---|---|---|{}", "---|".repeat(algorithms.len()));
        let rows: [PathRow; 8] = [
            ("path length", "max", |c| c.length_max, 3),
            ("", "min", |c| c.length_min, 3),
            ("safety", "max", |c| c.safety_max, 3),
            ("", "min", |c| c.safety_min, 3),
            ("routes", "", |c| c.routes, 0),
            ("hypervolume", "", |c| c.hypervolume, 0),
            ("hypervolume / reference", "", |c| c.hypervolume_ratio, 3),
            (
                "length gap to reference (%)",
                "",
                |c| 100.0 * c.length_gap,
                2,
            ),
        ];
        for (name, which, f, digits) in rows {
            for map in 1..=maps {
                let _ = write!(
                    s,
                    "| {} | map {map} | {which} |",
                    if map == 1 { name } else { "" }
                );
                for &a in algorithms {
                    let v = cells
                        .iter()
                        .find(|c| c.map == map && c.case == case && c.algorithm == a)
                        .map(f);
                    match v {
                        Some(v) if v.is_finite() => {
                            let _ = write!(s, " {v:.digits$} |");
                        }
                        _ => {
                            let _ = write!(s, " – |");
                        }
                    }
                }
                let _ = writeln!(s);
            }
        }
    }
    s
}

/// The medians as CSV.
pub fn csv(cells: &[PathCell]) -> String {
    let mut s = String::from(
        "map,case,algorithm,runs,successful_runs,length_max,length_min,safety_max,safety_min,routes,hypervolume,hypervolume_ratio,length_gap\n",
    );
    for c in cells {
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{},{},{},{},{}",
            c.map,
            c.case,
            c.algorithm.name(),
            c.runs,
            c.successful_runs,
            c.length_max,
            c.length_min,
            c.safety_max,
            c.safety_min,
            c.routes,
            c.hypervolume,
            c.hypervolume_ratio,
            c.length_gap
        );
    }
    s
}
