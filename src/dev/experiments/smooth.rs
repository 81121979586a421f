//! The smooth-routes experiment: IMOABC, MOABC and NSGA-II planning for
//! (length, safety, smoothness) at equal evaluations, compared by 3-D hypervolume and
//! Wilcoxon rank-sum p-values, and the (length, safety) projection of each front against
//! the exact 2-D reference front.

use super::paths::median;
use super::stats::rank_sum_p_value;
use crate::algorithm::AlgorithmKind;
use crate::geometry::ObstacleMap;
use crate::objectives::ObjectiveSet;
use crate::planner::{PlanError, PlanResult, Planner};
use crate::reference::{hypervolume_ratio, ReferenceFront};
use imoabc_core::algorithms::ImoabcReading;
use imoabc_core::indicators::hypervolume;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;

/// The algorithms compared.
pub const ALGORITHMS: [AlgorithmKind; 3] = [
    AlgorithmKind::Imoabc,
    AlgorithmKind::Moabc,
    AlgorithmKind::Nsga2,
];

/// One map and start/goal pair.
#[derive(Clone, Debug)]
pub struct SmoothCase {
    /// How the table names it ("map 1, case 2", a file name).
    pub name: String,
    /// The map.
    pub map: ObstacleMap,
    /// Start point.
    pub start: [f64; 2],
    /// Goal point.
    pub goal: [f64; 2],
}

/// Settings of the experiment.
#[derive(Clone, Debug)]
pub struct SmoothExperiment {
    /// The map cases.
    pub cases: Vec<SmoothCase>,
    /// Runs per case and algorithm, seeds `1..=runs`.
    pub runs: usize,
    /// Evaluations per run (every algorithm gets the same budget; the patience rule is
    /// off).
    pub evaluations: u64,
    /// Colony (population) size.
    pub colony: usize,
    /// Clearance levels of the exact 2-D reference front of each case (0: none).
    pub reference_levels: usize,
    /// IMOABC's reading (`None`: the planner's default for three objectives, coupled).
    pub reading: Option<ImoabcReading>,
    /// IMOABC's colony (the others use `colony`).
    pub imoabc_colony: usize,
}

/// One run's summary.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SmoothRun {
    /// Index of the case in [`SmoothExperiment::cases`].
    pub case: usize,
    /// The algorithm.
    pub algorithm: AlgorithmKind,
    /// The seed.
    pub seed: u64,
    /// Routes of the front.
    pub routes: usize,
    /// Evaluations spent.
    pub evaluations: u64,
    /// 3-D hypervolume of (length, −safety, smoothness) against [`reference_point`].
    pub hypervolume: f64,
    /// Hypervolume of the (length, safety) projection over the exact front's (NaN without
    /// a reference).
    pub projection_ratio: f64,
    /// The (length, safety, smoothness) front.
    pub front: Vec<[f64; 3]>,
}

/// The issue's reference point for (length, −safety, smoothness): twice the straight
/// start–goal length, safety 0, and π times the number of interior waypoints. Where the
/// shortest collision-free route (`shortest`, from the exact front) is longer than the
/// straight line, twice that: on a maze or a warehouse every route is longer than twice
/// the straight line, and the issue's point would give every front a hypervolume of 0.
pub fn reference_point(
    start: [f64; 2],
    goal: [f64; 2],
    shortest: Option<f64>,
    interior_waypoints: usize,
) -> [f64; 3] {
    let straight = ((goal[0] - start[0]).powi(2) + (goal[1] - start[1]).powi(2)).sqrt();
    let length = shortest.filter(|s| *s > 2.0 * straight).unwrap_or(straight);
    [
        2.0 * length,
        0.0,
        std::f64::consts::PI * interior_waypoints as f64,
    ]
}

/// 3-D hypervolume of a plan's routes (as (length, −safety, smoothness)) against
/// `reference`.
pub fn smooth_hypervolume(result: &PlanResult, reference: &[f64; 3]) -> f64 {
    let points: Vec<[f64; 3]> = result
        .routes
        .iter()
        .map(|r| [r.length, -r.safety, r.smoothness])
        .collect();
    hypervolume(&points, reference).unwrap_or(f64::NAN)
}

/// Length, safety and smoothness.
fn three_objectives() -> ObjectiveSet {
    ObjectiveSet::parse("length,safety,smoothness", &Default::default())
        .expect("the built-ins need nothing")
}

fn planner<'m>(case: &'m SmoothCase, e: &SmoothExperiment) -> Planner<'m, 'static> {
    Planner::new(&case.map)
        .start(case.start)
        .goal(case.goal)
        .objectives(three_objectives())
        .colony(e.colony)
        .iterations(usize::MAX)
        .patience(None)
        .max_evaluations(Some(e.evaluations))
}

/// Every run of the experiment, in parallel; `on_done` is called after each run.
pub fn run_smooth(
    e: &SmoothExperiment,
    on_done: &(dyn Fn() + Sync),
) -> Result<Vec<SmoothRun>, PlanError> {
    let prepared: Vec<(Option<ReferenceFront>, [f64; 3])> = e
        .cases
        .par_iter()
        .map(|c| {
            let front = (e.reference_levels > 0)
                .then(|| {
                    crate::reference::reference_front(&c.map, c.start, c.goal, e.reference_levels)
                        .ok()
                })
                .flatten();
            let problem = planner(c, e).problem()?;
            let shortest = front
                .as_ref()
                .and_then(|f| f.points.first())
                .map(|p| p.length);
            let reference =
                reference_point(c.start, c.goal, shortest, problem.decoder().waypoints());
            Ok((front, reference))
        })
        .collect::<Result<_, PlanError>>()?;
    let jobs: Vec<(usize, AlgorithmKind, u64)> = (0..e.cases.len())
        .flat_map(|c| {
            ALGORITHMS
                .into_iter()
                .flat_map(move |a| (1..=e.runs as u64).map(move |s| (c, a, s)))
        })
        .collect();
    jobs.par_iter()
        .map(|&(c, algorithm, seed)| {
            let colony = if algorithm == AlgorithmKind::Imoabc {
                e.imoabc_colony
            } else {
                e.colony
            };
            let mut p = planner(&e.cases[c], e);
            if let Some(r) = e.reading {
                p = p.imoabc_reading(r);
            }
            let result = p.algorithm(algorithm).colony(colony).seed(seed).plan()?;
            on_done();
            let (front, reference) = &prepared[c];
            Ok(SmoothRun {
                case: c,
                algorithm,
                seed,
                routes: result.routes.len(),
                evaluations: result.evaluations,
                hypervolume: smooth_hypervolume(&result, reference),
                projection_ratio: front
                    .as_ref()
                    .map_or(f64::NAN, |f| hypervolume_ratio(&result.front(), f)),
                front: result.front3(),
            })
        })
        .collect()
}

/// Medians over the runs of one case and algorithm.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SmoothCell {
    /// Case index.
    pub case: usize,
    /// Algorithm.
    pub algorithm: AlgorithmKind,
    /// Median 3-D hypervolume.
    pub hypervolume: f64,
    /// Median projection ratio.
    pub projection_ratio: f64,
    /// Median number of routes.
    pub routes: f64,
    /// Median evaluations.
    pub evaluations: f64,
    /// Two-sided Wilcoxon rank-sum p-value of IMOABC's hypervolumes against this
    /// algorithm's (NaN for IMOABC itself).
    pub p_value: f64,
}

/// The cells of every case, in case and [`ALGORITHMS`] order.
pub fn smooth_cells(runs: &[SmoothRun], cases: usize) -> Vec<SmoothCell> {
    let mut out = Vec::new();
    for case in 0..cases {
        let of = |a: AlgorithmKind| -> Vec<&SmoothRun> {
            runs.iter()
                .filter(|r| r.case == case && r.algorithm == a)
                .collect()
        };
        let imoabc: Vec<f64> = of(AlgorithmKind::Imoabc)
            .iter()
            .map(|r| r.hypervolume)
            .collect();
        for a in ALGORITHMS {
            let rs = of(a);
            let hv: Vec<f64> = rs.iter().map(|r| r.hypervolume).collect();
            out.push(SmoothCell {
                case,
                algorithm: a,
                hypervolume: median(hv.iter().copied()),
                projection_ratio: median(rs.iter().map(|r| r.projection_ratio)),
                routes: median(rs.iter().map(|r| r.routes as f64)),
                evaluations: median(rs.iter().map(|r| r.evaluations as f64)),
                p_value: if a == AlgorithmKind::Imoabc {
                    f64::NAN
                } else {
                    rank_sum_p_value(&imoabc, &hv)
                },
            });
        }
    }
    out
}

/// The markdown table: one row per case, per algorithm its median 3-D hypervolume (the
/// best in bold), IMOABC's p-values, the median projection ratios; then how many cases
/// IMOABC is best on.
pub fn smooth_markdown(cells: &[SmoothCell], names: &[String]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "| case | HV IMOABC | HV MOABC | HV NSGA-II | p vs MOABC | p vs NSGA-II | (length, safety) / exact: IMOABC | MOABC | NSGA-II | routes IMOABC |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|");
    let mut best = 0;
    for (case, name) in names.iter().enumerate() {
        let row: Vec<&SmoothCell> = cells.iter().filter(|c| c.case == case).collect();
        if row.len() != ALGORITHMS.len() {
            continue;
        }
        let top = row
            .iter()
            .map(|c| c.hypervolume)
            .fold(f64::NEG_INFINITY, f64::max);
        if row[0].hypervolume >= top {
            best += 1;
        }
        let hv = |c: &SmoothCell| {
            if c.hypervolume >= top {
                format!("**{:.1}**", c.hypervolume)
            } else {
                format!("{:.1}", c.hypervolume)
            }
        };
        let _ = writeln!(
            s,
            "| {name} | {} | {} | {} | {:.2e} | {:.2e} | {:.4} | {:.4} | {:.4} | {:.0} |",
            hv(row[0]),
            hv(row[1]),
            hv(row[2]),
            row[1].p_value,
            row[2].p_value,
            row[0].projection_ratio,
            row[1].projection_ratio,
            row[2].projection_ratio,
            row[0].routes
        );
    }
    let _ = writeln!(
        s,
        "\nIMOABC has the largest median 3-D hypervolume on {best} of {} cases.",
        names.len()
    );
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_reference_point_is_the_issues() {
        let r = reference_point([0.0, 0.0], [30.0, 40.0], Some(70.0), 6);
        assert_eq!(r[0], 100.0);
        assert_eq!(r[1], 0.0);
        assert!((r[2] - 6.0 * std::f64::consts::PI).abs() < 1e-12);
        // A shortest route longer than twice the straight line sets the length.
        assert_eq!(
            reference_point([0.0, 0.0], [30.0, 40.0], Some(120.0), 6)[0],
            240.0
        );
        assert_eq!(reference_point([0.0, 0.0], [30.0, 40.0], None, 6)[0], 100.0);
    }

    fn run(case: usize, algorithm: AlgorithmKind, seed: u64, hv: f64) -> SmoothRun {
        SmoothRun {
            case,
            algorithm,
            seed,
            routes: 3,
            evaluations: 100,
            hypervolume: hv,
            projection_ratio: 0.9,
            front: Vec::new(),
        }
    }

    #[test]
    fn cells_take_medians_and_count_where_imoabc_is_best() {
        let mut runs = Vec::new();
        for s in 1..=5u64 {
            let s_f = s as f64;
            runs.push(run(0, AlgorithmKind::Imoabc, s, 10.0 + s_f));
            runs.push(run(0, AlgorithmKind::Moabc, s, 1.0 + s_f));
            runs.push(run(0, AlgorithmKind::Nsga2, s, 12.0 + s_f));
        }
        let cells = smooth_cells(&runs, 1);
        assert_eq!(cells[0].hypervolume, 13.0);
        assert_eq!(cells[1].hypervolume, 4.0);
        assert!(cells[0].p_value.is_nan());
        // Completely separated samples of 5: the smallest two-sided p of the test.
        assert!(cells[1].p_value < 0.02, "{}", cells[1].p_value);
        assert!(cells[2].p_value > 0.05, "{}", cells[2].p_value);
        let md = smooth_markdown(&cells, &["m".to_string()]);
        assert!(md.contains("| **15.0** |"), "{md}");
        assert!(md.contains("hypervolume on 0 of 1 cases"), "{md}");
    }
}
