//! `imoabc reproduce`: the paper's experiments, as tables (markdown + CSV) and pictures.

use super::bundled::bundled_maps;
use super::{progress_bar, write_json, write_text, CliError};
use imoabc::algorithm::{AlgorithmKind, AlgorithmSettings};
use imoabc::dev::experiments::paths::{self, PathExperiment, CASES};
use imoabc::dev::experiments::stats::rank_sum_p_value;
use imoabc::dev::experiments::uf::{run_many, Stats, UfReport};
use imoabc::geometry::ObstacleMap;
use imoabc::planner::{Encoding, Planner, Preset};
use imoabc_core::problems::{by_name, TestProblem};
use imoabc_core::Termination;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Arguments of `imoabc reproduce`.
#[derive(clap::Args, Debug)]
pub struct ReproduceArgs {
    /// Which experiment.
    #[command(subcommand)]
    pub experiment: Experiment,
}

/// The experiments.
#[derive(clap::Subcommand, Debug)]
pub enum Experiment {
    /// Tables 3 and 4: IMOABC, MOABC and ABC on maps 1–4, cases 1 and 2.
    Paths(PathsArgs),
    /// Table 2, Figures 4 and 5: IGD on UF1–UF6 for every multi-objective algorithm.
    Uf(ReproduceUfArgs),
    /// IMOABC, MOABC and NSGA-II on (length, safety, smoothness) at equal
    /// evaluations: 3-D hypervolume, Wilcoxon p-values, projection against the exact front.
    Smooth(SmoothArgs),
    /// (length, cost) plans on Nav2 cost maps against the exact grid front (BOA*),
    /// one cycle, NSGA-II and MOABC at equal evaluations.
    Costmap(super::costmap_experiment::CostmapArgs),
    /// The exact front of a finer grid (the cost map subdivided, 32-connected, by BOA*) on
    /// the bundled cost-map cases: what it holds above one cycle, and the plan's share.
    CostmapFine(super::costmap_experiment::FineArgs),
}

/// Arguments of `imoabc reproduce smooth`.
#[derive(clap::Args, Debug)]
pub struct SmoothArgs {
    /// Runs per case and algorithm (seeds 1..=RUNS).
    #[arg(long, default_value_t = 10)]
    pub runs: usize,
    /// Evaluations per run, the same for every algorithm.
    #[arg(long, default_value_t = 20_000)]
    pub evaluations: u64,
    /// Colony (population) size.
    #[arg(long, default_value_t = 100)]
    pub colony: usize,
    /// IMOABC's reading (default: the planner's for three objectives, coupled).
    #[arg(long)]
    pub reading: Option<imoabc_core::algorithms::ImoabcReading>,
    /// IMOABC's colony (default: --colony).
    #[arg(long)]
    pub imoabc_colony: Option<usize>,
    /// Also the real maps of the README's "Routes on real maps" (read from maps/).
    #[arg(long)]
    pub real: bool,
    /// Clearance levels of each exact 2-D reference front (0: skip the projection column).
    #[arg(long, default_value_t = 40)]
    pub reference_levels: usize,
    /// Output folder.
    #[arg(long, default_value = "out/smooth")]
    pub out: PathBuf,
}

/// The real-map cases of the README's "Routes on real maps" table: file, start, goal.
pub const REAL_CASES: [(&str, [f64; 2], [f64; 2]); 6] = [
    ("maps/real/rooms.png", [6.5, 6.5], [113.5, 113.5]),
    ("maps/real/warehouse.png", [6.5, 6.5], [153.5, 93.5]),
    ("maps/real/maze.png", [4.5, 4.5], [95.5, 95.5]),
    ("maps/real/office.yaml", [-7.975, -2.975], [47.025, 42.025]),
    (
        "maps/movingai/random-32-32-20.map",
        [2.5, 1.5],
        [31.5, 31.5],
    ),
    (
        "maps/movingai/Boston_0_256.map",
        [125.5, 254.5],
        [26.5, 22.5],
    ),
];

/// Arguments of `imoabc reproduce paths`.
#[derive(clap::Args, Debug)]
pub struct PathsArgs {
    /// Runs per map, case and algorithm (seeds 1..=RUNS).
    #[arg(long, default_value_t = 20)]
    pub runs: usize,
    /// Colony size.
    #[arg(long, default_value_t = 100)]
    pub colony: usize,
    /// Iterations.
    #[arg(long, default_value_t = 200)]
    pub iterations: usize,
    /// Presets to run, comma separated, each into its own folder under --out: guided (the
    /// default planner) and paper (the paper's line encoding with 6 waypoints).
    #[arg(long, default_value = "guided,paper", value_delimiter = ',')]
    pub presets: Vec<Preset>,
    /// Waypoint encoding, overriding the presets' (then only one preset runs, into --out).
    #[arg(long)]
    pub encoding: Option<Encoding>,
    /// Clearance levels of each exact reference front (0: skip the reference columns).
    #[arg(long, default_value_t = 40)]
    pub reference_levels: usize,
    /// Output folder.
    #[arg(long, default_value = "out/paths")]
    pub out: PathBuf,
}

/// Arguments of `imoabc reproduce uf`.
#[derive(clap::Args, Debug)]
pub struct ReproduceUfArgs {
    /// Runs per problem and algorithm (seeds 1..=RUNS).
    #[arg(long, default_value_t = 20)]
    pub runs: usize,
    /// Evaluations per run (equal for every algorithm).
    #[arg(long, default_value_t = 500_000)]
    pub evaluations: u64,
    /// Problems, comma separated.
    #[arg(long, default_value = "uf1,uf2,uf3,uf4,uf5,uf6", value_delimiter = ',')]
    pub problems: Vec<String>,
    /// Algorithms, comma separated (default: every multi-objective one).
    #[arg(long, value_delimiter = ',', ignore_case = true,
          value_parser = super::algorithm_parser(&AlgorithmKind::MULTI_OBJECTIVE))]
    pub algorithms: Vec<AlgorithmKind>,
    /// Output folder.
    #[arg(long, default_value = "out/uf")]
    pub out: PathBuf,
}

/// Runs `imoabc reproduce`.
pub fn run(args: &ReproduceArgs) -> Result<(), CliError> {
    match &args.experiment {
        Experiment::Paths(a) => run_paths(a),
        Experiment::Uf(a) => run_uf(a),
        Experiment::Smooth(a) => run_smooth(a),
        Experiment::Costmap(a) => super::costmap_experiment::run(a),
        Experiment::CostmapFine(a) => super::costmap_experiment::run_fine(a),
    }
}

fn run_smooth(args: &SmoothArgs) -> Result<(), CliError> {
    use imoabc::dev::experiments::smooth::{self, SmoothCase, SmoothExperiment, ALGORITHMS};
    if args.runs == 0 {
        return Err("--runs must be at least 1".into());
    }
    let mut cases = Vec::new();
    for (mi, map) in bundled_maps()?.into_iter().enumerate() {
        for (ci, &(start, goal)) in CASES.iter().enumerate() {
            cases.push(SmoothCase {
                name: format!("map {}, case {}", mi + 1, ci + 1),
                map: map.clone(),
                start,
                goal,
            });
        }
    }
    if args.real {
        for (path, start, goal) in REAL_CASES {
            cases.push(SmoothCase {
                name: format!("`{path}`"),
                map: ObstacleMap::load(path)?,
                start,
                goal,
            });
        }
    }
    let experiment = SmoothExperiment {
        cases,
        runs: args.runs,
        evaluations: args.evaluations,
        colony: args.colony,
        reference_levels: args.reference_levels,
        reading: args.reading,
        imoabc_colony: args.imoabc_colony.unwrap_or(args.colony),
    };
    let total = experiment.cases.len() * ALGORITHMS.len() * args.runs;
    let bar = progress_bar(total as u64, "plans");
    let started = std::time::Instant::now();
    let runs = smooth::run_smooth(&experiment, &|| bar.inc(1))?;
    bar.finish_and_clear();
    let cells = smooth::smooth_cells(&runs, experiment.cases.len());
    let names: Vec<String> = experiment.cases.iter().map(|c| c.name.clone()).collect();
    let flags = format!(
        "{}{}{}",
        args.reading
            .map_or(String::new(), |r| format!(" --reading {r}")),
        args.imoabc_colony
            .map_or(String::new(), |c| format!(" --imoabc-colony {c}")),
        if args.real { " --real" } else { "" }
    );
    let mut md = format!(
        "# Smooth routes: (length, safety, smoothness)\n\nIMOABC, MOABC and NSGA-II, guided encoding, colony {}, {} evaluations per run (patience off), {} runs per cell (seeds 1..={}), medians over runs. HV: 3-D hypervolume of (length, −safety, smoothness), reference point (2 × straight length (2 × the exact shortest where that is longer than twice the straight line), 0, π × interior waypoints); IMOABC: {} reading, colony {}; p: two-sided Wilcoxon rank-sum of IMOABC's hypervolumes against the other's; (length, safety) / exact: hypervolume of the front's (length, safety) projection over the exact 2-D front's ({} levels).\nCommand: `imoabc reproduce smooth --runs {} --evaluations {}{}`. Wall time {:.1} s.\n\n",
        args.colony,
        args.evaluations,
        args.runs,
        args.runs,
        args.reading
            .map_or("coupled (the planner's)".to_string(), |r| r.to_string()),
        experiment.imoabc_colony,
        args.reference_levels,
        args.runs,
        args.evaluations,
        flags,
        started.elapsed().as_secs_f64()
    );
    md.push_str(&smooth::smooth_markdown(&cells, &names));
    println!("{md}");
    write_text(&args.out.join("smooth.md"), &md)?;
    write_json(&args.out.join("smooth-runs.json"), &runs)?;
    write_json(&args.out.join("smooth-cells.json"), &cells)?;
    Ok(())
}

fn run_paths(args: &PathsArgs) -> Result<(), CliError> {
    if args.runs == 0 {
        return Err("--runs must be at least 1".into());
    }
    if let Some(e) = args.encoding {
        return run_paths_with(args, e, &e.to_string(), &args.out);
    }
    if args.presets.is_empty() {
        return Err("--presets must name at least one preset".into());
    }
    for p in &args.presets {
        run_paths_with(
            args,
            p.encoding(),
            &format!("{p} preset"),
            &args.out.join(p.name()),
        )?;
    }
    Ok(())
}

/// One path experiment with one encoding, written into `out`.
fn run_paths_with(
    args: &PathsArgs,
    encoding: Encoding,
    label: &str,
    out: &Path,
) -> Result<(), CliError> {
    let maps = bundled_maps()?;
    let algorithms = AlgorithmKind::ALL.to_vec();
    let experiment = PathExperiment {
        maps,
        algorithms: algorithms.clone(),
        runs: args.runs,
        first_seed: 1,
        colony: args.colony,
        iterations: args.iterations,
        encoding,
        reference_levels: args.reference_levels,
    };
    let total = experiment.maps.len() * CASES.len() * algorithms.len() * args.runs;
    let bar = progress_bar(total as u64, "plans");
    let started = std::time::Instant::now();
    let runs = paths::run_paths(&experiment, &|| bar.inc(1))?;
    bar.finish_and_clear();
    let cells = paths::cells(&runs, &algorithms);
    let mut md = format!(
        "# Path experiments (paper §4.2, Tables 3–4), {label}\n\nColony {}, {} iterations, {} encoding, {} runs per cell (seeds 1..={}), medians over runs; exact reference fronts with {} levels.\nCommand: `imoabc reproduce paths --runs {} --encoding {}`. Wall time {:.1} s.\n",
        args.colony,
        args.iterations,
        encoding,
        args.runs,
        args.runs,
        args.reference_levels,
        args.runs,
        encoding,
        started.elapsed().as_secs_f64()
    );
    md.push_str(&paths::markdown(&cells, &algorithms));
    println!("{md}");
    write_text(&out.join("paths.md"), &md)?;
    write_text(&out.join("paths.csv"), &paths::csv(&cells))?;
    write_json(&out.join("paths-runs.json"), &runs)?;
    // One picture per map and case, from the first seed's run of every algorithm.
    for (mi, map) in experiment.maps.iter().enumerate() {
        for (ci, &(start, goal)) in CASES.iter().enumerate() {
            let results = algorithms
                .iter()
                .map(|&a| {
                    Planner::new(map)
                        .start(start)
                        .goal(goal)
                        .algorithm(a)
                        .colony(args.colony)
                        .iterations(args.iterations)
                        .encoding(encoding)
                        .seed(1)
                        .plan()
                })
                .collect::<Result<Vec<_>, _>>()?;
            let names: Vec<String> = algorithms.iter().map(|a| a.name().to_uppercase()).collect();
            let panels: Vec<(&str, &imoabc::planner::PlanResult)> = names
                .iter()
                .map(String::as_str)
                .zip(results.iter())
                .collect();
            let title = format!(
                "map {}, case {}: ({}, {}) → ({}, {}), seed 1",
                mi + 1,
                ci + 1,
                start[0],
                start[1],
                goal[0],
                goal[1]
            );
            let stem = out.join(format!("map{}-case{}", mi + 1, ci + 1));
            let svg = imoabc::render::compare_svg(map, &panels, start, goal, &title)?;
            write_text(&stem.with_extension("svg"), &svg)?;
            imoabc::render::compare_png(
                map,
                &panels,
                start,
                goal,
                &title,
                &stem.with_extension("png"),
            )?;
        }
    }
    println!(
        "wrote {}/paths.md, paths.csv, paths-runs.json and map*-case*.svg / .png",
        out.display()
    );
    Ok(())
}

fn run_uf(args: &ReproduceUfArgs) -> Result<(), CliError> {
    if args.runs == 0 {
        return Err("--runs must be at least 1".into());
    }
    let algorithms = if args.algorithms.is_empty() {
        AlgorithmKind::MULTI_OBJECTIVE.to_vec()
    } else {
        args.algorithms.clone()
    };
    for &a in &algorithms {
        super::uf::check_multi_objective(a)?;
    }
    let problems = args
        .problems
        .iter()
        .map(|p| by_name(p))
        .collect::<Result<Vec<_>, _>>()?;
    for p in &problems {
        super::uf::check_problem(p.as_ref())?;
    }
    let bar = progress_bar(
        (problems.len() * algorithms.len() * args.runs) as u64,
        "runs",
    );
    let started = std::time::Instant::now();
    let mut reports: Vec<UfReport> = Vec::new();
    for p in &problems {
        for &a in &algorithms {
            let settings = AlgorithmSettings::new(a);
            let termination = Termination::evaluations(args.evaluations);
            reports.push(run_many(
                p.as_ref(),
                &settings,
                termination,
                1,
                args.runs,
                &|| bar.inc(1),
            )?);
        }
    }
    bar.finish_and_clear();
    let md = uf_markdown(
        &reports,
        &problems,
        &algorithms,
        args,
        started.elapsed().as_secs_f64(),
    );
    println!("{md}");
    write_text(&args.out.join("uf.md"), &md)?;
    write_text(&args.out.join("uf.csv"), &uf_csv(&reports))?;
    write_json(&args.out.join("uf-runs.json"), &reports)?;
    let budget = format!(
        "{} of {} evaluations",
        if args.runs == 1 {
            "1 run".to_string()
        } else {
            format!("{} runs", args.runs)
        },
        thousands(args.evaluations)
    );
    write_uf_figures(&args.out, &reports, &problems, &algorithms, &budget)?;
    println!(
        "wrote {}/uf.md, uf.csv, uf-runs.json, boxplot-*.svg / .png and fronts-*.svg / .png",
        args.out.display()
    );
    Ok(())
}

fn find<'a>(
    reports: &'a [UfReport],
    problem: &str,
    algorithm: AlgorithmKind,
) -> Option<&'a UfReport> {
    reports
        .iter()
        .find(|r| r.problem == problem && r.algorithm == algorithm.name())
}

fn igds(r: &UfReport) -> Vec<f64> {
    r.runs.iter().map(|x| x.igd).collect()
}

/// A row of the UF table: its label and the statistic it shows.
type StatRow = (&'static str, fn(&Stats) -> f64);

fn uf_markdown(
    reports: &[UfReport],
    problems: &[Box<dyn TestProblem>],
    algorithms: &[AlgorithmKind],
    args: &ReproduceUfArgs,
    seconds: f64,
) -> String {
    let mut s = format!(
        "# UF benchmark (paper Table 2)\n\nIGD (paper eq. 14, mean distance from 1,000 true-front points) over {} runs (seeds 1..={}), {} evaluations per run for every algorithm, colony/population 100, archive 100. Command: `imoabc reproduce uf --runs {} --evaluations {}`. Wall time {:.0} s.\n\n",
        args.runs, args.runs, args.evaluations, args.runs, args.evaluations, seconds
    );
    let _ = write!(s, "| problem | |");
    for a in algorithms {
        let _ = write!(s, " {} |", a.name().to_uppercase());
    }
    let _ = writeln!(s);
    let _ = writeln!(s, "|---|---|{}", "---|".repeat(algorithms.len()));
    for p in problems {
        let name = p.name();
        let stats: Vec<Option<Stats>> = algorithms
            .iter()
            .map(|&a| find(reports, &name, a).map(|r| r.summary.igd))
            .collect();
        let best_mean = stats
            .iter()
            .flatten()
            .map(|s| s.mean)
            .fold(f64::INFINITY, f64::min);
        let rows: [StatRow; 4] = [
            ("max", |s| s.max),
            ("min", |s| s.min),
            ("mean", |s| s.mean),
            ("std", |s| s.std),
        ];
        for (label, f) in rows {
            let _ = write!(
                s,
                "| {} | {label} |",
                if label == "max" {
                    name.to_uppercase()
                } else {
                    String::new()
                }
            );
            for st in &stats {
                match st {
                    Some(st) if label == "mean" && st.mean == best_mean => {
                        let _ = write!(s, " **{:.3e}** |", f(st));
                    }
                    Some(st) => {
                        let _ = write!(s, " {:.3e} |", f(st));
                    }
                    None => {
                        let _ = write!(s, " – |");
                    }
                }
            }
            let _ = writeln!(s);
        }
        // Wilcoxon rank-sum p-values of IMOABC against each other algorithm.
        if let Some(base) = find(reports, &name, AlgorithmKind::Imoabc) {
            let _ = write!(s, "| | p (vs IMOABC) |");
            for &a in algorithms {
                match (a, find(reports, &name, a)) {
                    (AlgorithmKind::Imoabc, _) | (_, None) => {
                        let _ = write!(s, " – |");
                    }
                    (_, Some(other)) => {
                        let _ = write!(s, " {:.2e} |", rank_sum_p_value(&igds(base), &igds(other)));
                    }
                }
            }
            let _ = writeln!(s);
        }
    }
    s.push_str("\nBold: the best mean. p: two-sided Wilcoxon rank-sum test of IMOABC's IGDs against the column's (normal approximation with tie and continuity correction).\n");
    s
}

fn uf_csv(reports: &[UfReport]) -> String {
    let mut s = String::from(
        "problem,algorithm,runs,igd_mean,igd_std,igd_min,igd_max,hv_mean,evaluations_mean\n",
    );
    for r in reports {
        let (i, h) = (&r.summary.igd, &r.summary.hypervolume);
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{}",
            r.problem,
            r.algorithm,
            r.runs.len(),
            i.mean,
            i.std,
            i.min,
            i.max,
            h.mean,
            r.summary.evaluations.mean
        );
    }
    s
}

/// `n` with a comma between groups of three digits ("50,000").
fn thousands(n: u64) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i) % 3 == 0 {
            out.push(',');
        }
        out.push(c);
    }
    out
}

/// The box plot and, for 2 objectives, the median-IGD fronts of each problem; their
/// titles name the `budget` ("20 runs of 500,000 evaluations").
fn write_uf_figures(
    out: &Path,
    reports: &[UfReport],
    problems: &[Box<dyn TestProblem>],
    algorithms: &[AlgorithmKind],
    budget: &str,
) -> Result<(), CliError> {
    for p in problems {
        let name = p.name();
        let groups: Vec<(&str, Vec<f64>)> = algorithms
            .iter()
            .filter_map(|&a| find(reports, &name, a).map(|r| (a.name(), igds(r))))
            .collect();
        let title = format!("{}: IGD over {budget}", name.to_uppercase());
        write_text(
            &out.join(format!("boxplot-{name}.svg")),
            &imoabc::render::boxplot_svg(&title, "IGD (eq. 14)", &groups, true)?,
        )?;
        imoabc::render::boxplot_png(
            &title,
            "IGD (eq. 14)",
            &groups,
            true,
            &out.join(format!("boxplot-{name}.png")),
        )?;
        if p.n_objectives() != 2 {
            continue;
        }
        // Each algorithm's median-IGD run.
        let series: Vec<(&str, Vec<Vec<f64>>)> = algorithms
            .iter()
            .filter_map(|&a| {
                let r = find(reports, &name, a)?;
                let mut order: Vec<usize> = (0..r.runs.len()).collect();
                order.sort_by(|&x, &y| r.runs[x].igd.total_cmp(&r.runs[y].igd));
                Some((a.name(), r.runs[order[order.len() / 2]].front.clone()))
            })
            .collect();
        let front = p.pareto_front(1000);
        let title = format!("{}: median-IGD fronts, {budget}", name.to_uppercase());
        write_text(
            &out.join(format!("fronts-{name}.svg")),
            &imoabc::render::fronts_svg(&title, Some(&front), &series)?,
        )?;
        imoabc::render::fronts_png(
            &title,
            Some(&front),
            &series,
            &out.join(format!("fronts-{name}.png")),
        )?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::thousands;

    #[test]
    fn thousands_are_separated_by_commas() {
        let shown: Vec<String> = [0, 999, 1000, 50_000, 500_000, 1_234_567]
            .into_iter()
            .map(thousands)
            .collect();
        assert_eq!(
            shown,
            ["0", "999", "1,000", "50,000", "500,000", "1,234,567"]
        );
    }
}
