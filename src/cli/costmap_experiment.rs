//! `imoabc reproduce costmap`: (length, cost) plans against the exact grid front on the
//! bundled maps (both cases) and on Moving AI maps (a top-bucket scenario each).

use super::{progress_bar, write_json, write_text, CliError};
use imoabc::dev::experiments::costmap::{
    markdown, measure_case, CostCase, CostRow, INFLATION, NARROW_INFLATION,
};
use imoabc::dev::experiments::paths::CASES;
use imoabc::geometry::{load_scenarios, ObstacleMap};
use std::path::{Path, PathBuf};

/// Where the README's table sits: between these two lines.
pub const README_MARKERS: [&str; 2] = ["<!-- costmap table -->", "<!-- end costmap table -->"];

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

/// Runs `imoabc reproduce costmap`.
pub fn run(args: &CostmapArgs) -> Result<(), CliError> {
    if args.runs == 0 {
        return Err("--runs must be at least 1".into());
    }
    let mut cases = Vec::new();
    for (mi, map) in super::bundled::bundled_maps()?.iter().enumerate() {
        for (ci, &(start, goal)) in CASES.iter().enumerate() {
            let name = format!("map {}, case {}", mi + 1, ci + 1);
            cases.extend(CostCase::inflated(name, map, start, goal));
        }
    }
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
        let text =
            std::fs::read_to_string(readme).map_err(|e| format!("{}: {e}", readme.display()))?;
        let (Some(a), Some(b)) = (text.find(README_MARKERS[0]), text.find(README_MARKERS[1]))
        else {
            return Err(format!(
                "{} has no lines {} and {} to write the table between",
                readme.display(),
                README_MARKERS[0],
                README_MARKERS[1]
            )
            .into());
        };
        let head = &text[..a + README_MARKERS[0].len()];
        let updated = format!("{head}\n{table}{}", &text[b..]);
        write_text(readme, &updated)?;
        println!("wrote the table into {}", readme.display());
    }
    Ok(())
}
