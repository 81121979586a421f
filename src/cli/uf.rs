//! `imoabc uf`: a bee colony on a CEC 2009 UF problem, scored by IGD and hypervolume.

use super::{progress_bar, write_json, CliError};
use imoabc::algorithm::{AlgorithmKind, AlgorithmSettings};
use imoabc::dev::experiments::uf::{run_many, Stats};
use imoabc_core::algorithms::ImoabcReading;
use imoabc_core::problems::{by_name, TestProblem};
use imoabc_core::Termination;
use std::path::PathBuf;

/// Arguments of `imoabc uf`.
#[derive(clap::Args, Debug)]
pub struct UfArgs {
    /// The problem: uf1 ... uf10 (or zdt1, zdt2, zdt3, zdt4, zdt6, dtlz2); IGD and hypervolume
    /// need two or more objectives.
    #[arg(long, default_value = "uf1")]
    pub problem: String,
    /// The optimizer (a multi-objective one).
    #[arg(long, default_value = "imoabc", ignore_case = true,
          value_parser = super::algorithm_parser(&AlgorithmKind::MULTI_OBJECTIVE))]
    pub algorithm: AlgorithmKind,
    /// Independent runs (seeds SEED, SEED+1, ...), executed in parallel.
    #[arg(long, default_value_t = 20)]
    pub runs: usize,
    /// Seed of the first run.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Colony size SN (default: 100, or the IMOABC reading's: 20 for `anytime`).
    #[arg(long)]
    pub colony: Option<usize>,
    /// The IMOABC reading: anytime (the default), one-coordinate (the previous default),
    /// paper (the paper read literally), coupled (many-coordinate eq.-13 moves early, the
    /// planner's for three objectives) or coupled-archive (coupled, with onlookers at
    /// archive members: the planner's for objectives beyond length and safety).
    #[arg(long, default_value = "anytime")]
    pub reading: ImoabcReading,
    /// Cycles per run (the paper's maxCycle), unless --evaluations is given.
    #[arg(long, default_value_t = 5000)]
    pub cycles: usize,
    /// Evaluation budget per run; never exceeded. Replaces --cycles.
    #[arg(long)]
    pub evaluations: Option<u64>,
    /// Write every run (seed, IGD, hypervolume, evaluations, front) and the summary as JSON.
    #[arg(long)]
    pub json: Option<PathBuf>,
}

/// Refuses a single-objective optimizer, naming the ones that would do.
pub fn check_multi_objective(algorithm: AlgorithmKind) -> Result<(), CliError> {
    if algorithm.is_multi_objective() {
        return Ok(());
    }
    Err(format!(
        "'{algorithm}' is single-objective; IGD and hypervolume need a multi-objective optimizer: {}",
        AlgorithmKind::names(&AlgorithmKind::MULTI_OBJECTIVE)
    )
    .into())
}

/// Refuses a problem with fewer than two objectives: its IGD and hypervolume mean nothing.
pub fn check_problem(problem: &dyn TestProblem) -> Result<(), CliError> {
    let m = problem.n_objectives();
    if m >= 2 {
        return Ok(());
    }
    Err(format!(
        "{} is a single-objective problem ({m} objective); IGD and hypervolume need two or more: use uf1..uf10, zdt1, zdt2, zdt3, zdt4, zdt6 or dtlz2",
        problem.name()
    )
    .into())
}

/// Runs `imoabc uf`.
pub fn run(args: &UfArgs) -> Result<(), CliError> {
    if args.runs == 0 {
        return Err("--runs must be at least 1".into());
    }
    check_multi_objective(args.algorithm)?;
    let problem = by_name(&args.problem)?;
    check_problem(problem.as_ref())?;
    let termination = match args.evaluations {
        Some(n) => Termination::evaluations(n),
        None => Termination::cycles(args.cycles),
    };
    let defaults = AlgorithmSettings {
        imoabc_reading: args.reading,
        ..AlgorithmSettings::new(args.algorithm)
    };
    let default_colony = match args.algorithm {
        AlgorithmKind::Imoabc => args.reading.config().colony,
        _ => defaults.colony,
    };
    let settings = AlgorithmSettings {
        colony: args.colony.unwrap_or(default_colony),
        ..defaults
    };
    let bar = progress_bar(args.runs as u64, "runs");
    let started = std::time::Instant::now();
    let report = run_many(
        problem.as_ref(),
        &settings,
        termination,
        args.seed,
        args.runs,
        &|| bar.inc(1),
    )?;
    bar.finish_and_clear();
    let s = &report.summary;
    println!(
        "{} on {} ({} variables), {} runs, seeds {}..{}",
        report.algorithm,
        report.problem,
        problem.dimension(),
        args.runs,
        args.seed,
        args.seed + args.runs as u64 - 1
    );
    println!(
        "{:<12} {:>12} {:>12} {:>12} {:>12}",
        "", "mean", "std", "min", "max"
    );
    let row = |name: &str, st: &Stats| {
        println!(
            "{name:<12} {:>12.4e} {:>12.4e} {:>12.4e} {:>12.4e}",
            st.mean, st.std, st.min, st.max
        )
    };
    row("IGD (eq.14)", &s.igd);
    row("hypervolume", &s.hypervolume);
    println!(
        "{:<12} {:>12.0} {:>12.0} {:>12.0} {:>12.0}",
        "evaluations", s.evaluations.mean, s.evaluations.std, s.evaluations.min, s.evaluations.max
    );
    println!("wall time    {:.2} s", started.elapsed().as_secs_f64());
    if let Some(path) = &args.json {
        write_json(path, &report)?;
        println!("wrote {}", path.display());
    }
    Ok(())
}
