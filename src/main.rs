//! The `imoabc` command-line tool: plan routes, inspect maps, run the UF benchmarks and
//! reproduce the paper's experiments. Every subcommand lives in its own module under
//! `src/cli/`; this file only parses arguments and reports errors as one clear line.

use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};

mod cli;

/// Multi-objective bee-colony path planning (IMOABC) for mobile robots.
#[derive(Parser, Debug)]
#[command(
    name = "imoabc",
    version,
    about,
    long_about = None,
    after_help = cli::limits::ENV_HELP
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Plan routes on a map (the bundled map 1 by default) and print, save and draw them.
    Plan(cli::plan::PlanArgs),
    /// The exact reference Pareto front of a map: the shortest route at each clearance level.
    Reference(cli::reference::ReferenceArgs),
    /// Run Moving AI scenarios: routes, shortest against the octile optimum and the exact
    /// shortest, hypervolume ratio and time, per bucket.
    Scen(cli::scen::ScenArgs),
    /// Reproduce the paper's experiments (path tables; UF table and figures).
    Reproduce(cli::reproduce::ReproduceArgs),
    /// Run a bee-colony optimizer on a CEC 2009 UF test problem and report IGD / hypervolume.
    Uf(cli::uf::UfArgs),
    /// Load a map, polygonize its obstacles and report (optionally as JSON / SVG).
    Map(cli::map::MapArgs),
}

/// Parses the command line (clap's usage errors: a few lines on stderr, exit 2).
fn parse() -> Cli {
    let matches = cli::allow_negative_numbers(Cli::command()).get_matches();
    Cli::from_arg_matches(&matches).unwrap_or_else(|e| e.exit())
}

fn main() {
    // Rust ignores SIGPIPE, so printing to a closed pipe (`imoabc plan | head`) panics;
    // restore the default, ending quietly like other Unix tools.
    #[cfg(unix)]
    // SAFETY: setting a signal's disposition to its default before any thread starts.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let cli = parse();
    // Every PNG this run writes names the command that drew it.
    imoabc::render::set_png_command(cli::command_line(std::env::args_os().skip(1)));
    let outcome = cli::limits::from_env().and_then(|()| match &cli.command {
        Command::Plan(args) => cli::plan::run(args),
        Command::Reference(args) => cli::reference::run(args),
        Command::Scen(args) => cli::scen::run(args),
        Command::Reproduce(args) => cli::reproduce::run(args),
        Command::Uf(args) => cli::uf::run(args),
        Command::Map(args) => cli::map::run(args),
    });
    if let Err(error) = outcome {
        eprintln!("imoabc: error: {error}");
        std::process::exit(1);
    }
}
