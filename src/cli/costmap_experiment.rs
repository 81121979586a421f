//! `imoabc reproduce costmap`: (length, cost) plans against the exact grid front on the
//! bundled maps (both cases) and on Moving AI maps (a top-bucket scenario each).

use super::{progress_bar, write_json, write_text, CliError};
use imoabc::dev::experiments::costmap::{
    markdown, measure_case, CostCase, CostRow, INFLATION, NARROW_INFLATION,
};
use imoabc::dev::experiments::costmap_fine::{markdown as fine_markdown, measure_fine, FineRow};
use imoabc::dev::experiments::paths::CASES;
use imoabc::geometry::{load_scenarios, ObstacleMap};
use rayon::prelude::*;
use std::path::{Path, PathBuf};

/// Where the README's table sits: between these two lines.
pub const README_MARKERS: [&str; 2] = ["<!-- costmap table -->", "<!-- end costmap table -->"];

/// Where the fine-front table sits: between these two lines.
pub const FINE_MARKERS: [&str; 2] = [
    "<!-- costmap fine table -->",
    "<!-- end costmap fine table -->",
];

/// Arguments of `imoabc reproduce costmap-fine`.
#[derive(clap::Args, Debug)]
pub struct FineArgs {
    /// Each cost-map cell is drawn as SUBDIVIDE × SUBDIVIDE cells for the fine grid.
    #[arg(long, default_value_t = 2)]
    pub subdivide: usize,
    /// Runs per case of the plan and of one cycle (seeds 1..=RUNS).
    #[arg(long, default_value_t = 5)]
    pub runs: usize,
    /// Also write the table into this markdown file, between the lines
    /// `<!-- costmap fine table -->` and `<!-- end costmap fine table -->`.
    #[arg(long)]
    pub readme: Option<PathBuf>,
    /// Output folder.
    #[arg(long, default_value = "out/costmap-fine")]
    pub out: PathBuf,
}

/// Arguments of `imoabc reproduce costmap`.
#[derive(clap::Args, Debug)]
pub struct CostmapArgs {
    /// Runs per case (seeds 1..=RUNS).
    #[arg(long, default_value_t = 5)]
    pub runs: usize,
    /// A folder of Moving AI maps with their `.scen` files (each map: the first scenario of
    /// the highest bucket whose start and goal are joined on the inflated grid).
    #[arg(long, default_value = "maps/movingai")]
    pub movingai: PathBuf,
    /// Also write the table into this markdown file, between the lines
    /// `<!-- costmap table -->` and `<!-- end costmap table -->`.
    #[arg(long)]
    pub readme: Option<PathBuf>,
    /// Output folder.
    #[arg(long, default_value = "out/costmap")]
    pub out: PathBuf,
}

/// The Moving AI cases of `dir`, by file name: per map with a `.scen` file, the first
/// scenario of the highest bucket whose endpoints the inflated grid joins.
fn movingai_cases(dir: &Path) -> Result<Vec<CostCase>, CliError> {
    let mut maps: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "map"))
        .filter(|p| p.with_extension("map.scen").exists())
        .collect();
    maps.sort();
    let mut cases = Vec::new();
    for path in maps {
        let map = ObstacleMap::load(&path)?;
        let scenarios = load_scenarios(path.with_extension("map.scen"))?;
        let name = path
            .file_name()
            .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
        let mut buckets: Vec<u32> = scenarios.iter().map(|s| s.bucket).collect();
        buckets.sort_unstable();
        buckets.dedup();
        // The first scenario of the highest bucket whose endpoints the inflated grid joins
        // (its free cells joined over shared edges, as the grid's moves join them); with
        // the narrow robot where the default one passes nowhere.
        let mut chosen = None;
        for (inflation, label) in [(&INFLATION, ""), (&NARROW_INFLATION, ", R 0.5")] {
            let Some(inflated) =
                CostCase::inflated_by(String::new(), &map, inflation, [0.0; 2], [0.0; 2])
            else {
                continue;
            };
            chosen = buckets.iter().rev().find_map(|&bucket| {
                scenarios
                    .iter()
                    .filter(|s| s.bucket == bucket)
                    .find_map(|s| {
                        let (a, b) = (s.start_point(), s.goal_point());
                        let (start, goal) = ([a.x, a.y], [b.x, b.y]);
                        inflated
                            .map
                            .check_endpoints(start, goal)
                            .is_ok()
                            .then(|| CostCase {
                                name: format!("`{name}` bucket {bucket}{label}"),
                                start,
                                goal,
                                ..inflated.clone()
                            })
                    })
            });
            if chosen.is_some() {
                break;
            }
        }
        match chosen {
            Some(c) => cases.push(c),
            None => eprintln!("{name}: no scenario is joined on the inflated grid"),
        }
    }
    Ok(cases)
}

/// The bundled maps' cases (maps 1–4, both cases) on their cost maps by [`INFLATION`].
fn bundled_cases() -> Result<Vec<CostCase>, CliError> {
    let mut cases = Vec::new();
    for (mi, map) in super::bundled::bundled_maps()?.iter().enumerate() {
        for (ci, &(start, goal)) in CASES.iter().enumerate() {
            let name = format!("map {}, case {}", mi + 1, ci + 1);
            cases.extend(CostCase::inflated(name, map, start, goal));
        }
    }
    Ok(cases)
}

/// Writes `table` into the markdown file `readme` between the lines `markers`.
fn write_between(readme: &Path, markers: [&str; 2], table: &str) -> Result<(), CliError> {
    let text = std::fs::read_to_string(readme).map_err(|e| format!("{}: {e}", readme.display()))?;
    let (Some(a), Some(b)) = (text.find(markers[0]), text.find(markers[1])) else {
        return Err(format!(
            "{} has no lines {} and {} to write the table between",
            readme.display(),
            markers[0],
            markers[1]
        )
        .into());
    };
    let head = &text[..a + markers[0].len()];
    write_text(readme, &format!("{head}\n{table}{}", &text[b..]))?;
    println!("wrote the table into {}", readme.display());
    Ok(())
}

/// Runs `imoabc reproduce costmap-fine` on the bundled cases, two at a time.
pub fn run_fine(args: &FineArgs) -> Result<(), CliError> {
    if args.runs == 0 || args.subdivide == 0 {
        return Err("--runs and --subdivide must be at least 1".into());
    }
    let cases = bundled_cases()?;
    let bar = progress_bar(cases.len() as u64, "cases");
    let rows: Vec<(String, Option<FineRow>)> = cases
        .par_iter()
        .map(|case| {
            let row = measure_fine(case, args.subdivide, args.runs);
            bar.inc(1);
            row.map(|r| (case.name.clone(), r))
        })
        .collect::<Result<_, _>>()?;
    bar.finish_and_clear();
    let table = fine_markdown(&rows, args.runs);
    println!("{table}");
    write_text(&args.out.join("costmap-fine.md"), &table)?;
    write_json(&args.out.join("costmap-fine-rows.json"), &rows)?;
    if let Some(readme) = &args.readme {
        write_between(readme, FINE_MARKERS, &table)?;
    }
    Ok(())
}

/// Runs `imoabc reproduce costmap`.
pub fn run(args: &CostmapArgs) -> Result<(), CliError> {
    if args.runs == 0 {
        return Err("--runs must be at least 1".into());
    }
    let mut cases = bundled_cases()?;
    cases.extend(movingai_cases(&args.movingai)?);
    let bar = progress_bar(cases.len() as u64, "cases");
    let mut rows: Vec<(String, Option<CostRow>)> = Vec::new();
    for case in &cases {
        rows.push((case.name.clone(), measure_case(case, args.runs)?));
        bar.inc(1);
    }
    bar.finish_and_clear();
    let table = markdown(&rows, args.runs);
    let md = format!(
        "# Cost maps: (length, cost) against the exact grid front\n\nCost maps by Nav2's inflation (robot radius {}, inflation radius {}, cost scaling factor {}, in cells); default plan settings.\nCommand: `imoabc reproduce costmap --runs {}`.\n\n{table}",
        INFLATION.robot_radius, INFLATION.inflation_radius, INFLATION.cost_scaling_factor, args.runs
    );
    println!("{md}");
    write_text(&args.out.join("costmap.md"), &md)?;
    write_json(&args.out.join("costmap-rows.json"), &rows)?;
    if let Some(readme) = &args.readme {
        write_between(readme, README_MARKERS, &table)?;
    }
    Ok(())
}
