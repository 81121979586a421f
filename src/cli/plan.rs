//! `imoabc plan`: plan routes on a map and print, save and draw them. The README's main job.

use super::costmap::CostMapArgs;
use super::{progress_bar, write_text, CliError};
use imoabc::algorithm::AlgorithmKind;
use imoabc::geometry::{LoadOptions, ObstacleMap, Unknown};
use imoabc::objectives::{Builtins, ObjectiveSet};
use imoabc::planner::{Encoding, PlanResult, Planner, Preset, DEFAULT_WAYPOINTS};
use imoabc::reference::Yardstick;
use imoabc::route_set::RouteSet;
use std::ops::ControlFlow;
use std::path::PathBuf;

/// The bundled map 1, embedded so that `imoabc plan` works anywhere.
pub const BUNDLED_MAP1: &[u8] = super::bundled::BUNDLED_MAPS[0];

/// Arguments of `imoabc plan`.
#[derive(clap::Args, Debug)]
pub struct PlanArgs {
    /// The map (BMP/PNG/PGM image, ROS map YAML or polygon JSON); the bundled map 1 when omitted.
    pub map: Option<PathBuf>,
    /// Start point "X,Y" in world coordinates (default: in the largest free region, the
    /// cell nearest the bottom-left corner among those with at least a quarter of the
    /// region's largest clearance; the corner itself when that is the corner cell).
    #[arg(long, value_parser = parse_point, allow_hyphen_values = true)]
    pub start: Option<[f64; 2]>,
    /// Goal point "X,Y" (default: as the start's, nearest the top-right corner).
    #[arg(long, value_parser = parse_point, allow_hyphen_values = true)]
    pub goal: Option<[f64; 2]>,
    /// What a ROS map's unknown cells (between its free and occupied thresholds) are:
    /// obstacle or free.
    #[arg(long, default_value = "obstacle")]
    pub unknown: Unknown,
    /// The optimizer (abc optimises length alone and returns one route).
    #[arg(long, default_value = "imoabc", ignore_case = true,
          value_parser = super::algorithm_parser(&AlgorithmKind::EVERY))]
    pub algorithm: AlgorithmKind,
    /// Colony size SN.
    #[arg(long, default_value_t = 100)]
    pub colony: usize,
    /// Iterations (cycles).
    #[arg(long, default_value_t = 200)]
    pub iterations: usize,
    /// Settings preset: guided (routes bend round guide paths, so they wind through doors
    /// and round blocks) or paper (the paper's line encoding with 6 waypoints).
    #[arg(long, default_value = "guided")]
    pub preset: Preset,
    /// Intermediate waypoints (guided: the least number; a guide with more bends gets one
    /// per bend).
    #[arg(long, default_value_t = DEFAULT_WAYPOINTS)]
    pub waypoints: usize,
    /// Waypoint encoding, overriding the preset's: guided, line (offsets across
    /// start→goal) or free (x, y per waypoint).
    #[arg(long)]
    pub encoding: Option<Encoding>,
    /// Stop after this many cycles without a gain of the archive's hypervolume (0: run
    /// every iteration; default: the preset's, 10 for guided, none for paper).
    #[arg(long)]
    pub patience: Option<usize>,
    /// Cap safety at this distance (the paper's safe distance).
    #[arg(long)]
    pub safe_distance: Option<f64>,
    /// Objectives, comma separated, 1 to 3 of length, safety, smoothness (total turning)
    /// and cost (the cost map's line integral); abc optimises length alone [default:
    /// length,safety].
    #[arg(long)]
    pub objectives: Option<String>,
    /// The cost map of the cost objective (its cells of cost 253 or more are obstacles).
    #[command(flatten)]
    pub costs: CostMapArgs,
    /// The robot's minimum turn radius (world units): every corner is filleted by an arc of
    /// at least this radius and only routes whose filleted path is collision-free are
    /// kept (0: routes are polylines).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub min_turn_radius: f64,
    /// Seed; the same seed gives the same routes for any thread count.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Threads for evaluating the colony (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Write the routes as JSON.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Draw the map, the routes and the Pareto front as SVG.
    #[arg(long)]
    pub svg: Option<PathBuf>,
    /// The same picture as PNG.
    #[arg(long)]
    pub png: Option<PathBuf>,
    /// Also compute the exact reference front (40 levels) and report the run's
    /// hypervolume ratio and length gap against it.
    #[arg(long)]
    pub reference: bool,
}

/// Parses "X,Y".
pub fn parse_point(s: &str) -> Result<[f64; 2], String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    let [x, y] = parts.as_slice() else {
        return Err(format!("expected X,Y, got '{s}'"));
    };
    let num = |v: &str| {
        v.parse::<f64>()
            .map_err(|_| format!("'{v}' is not a number"))
    };
    let p = [num(x)?, num(y)?];
    if p.iter().all(|v| v.is_finite()) {
        Ok(p)
    } else {
        Err(format!("'{s}' is not a finite point"))
    }
}

/// Loads `path`, or the bundled map 1; returns the map and its display name.
pub fn load_map(
    path: Option<&PathBuf>,
    unknown: Unknown,
) -> Result<(ObstacleMap, String), CliError> {
    Ok(match path {
        Some(p) => {
            let options = LoadOptions {
                unknown,
                ..LoadOptions::default()
            };
            (
                ObstacleMap::load_with(p, &options)?,
                p.display().to_string(),
            )
        }
        None => (
            ObstacleMap::from_image_bytes(BUNDLED_MAP1, &LoadOptions::default())?,
            "bundled map 1".to_string(),
        ),
    })
}

/// Runs `imoabc plan`.
pub fn run(args: &PlanArgs) -> Result<(), CliError> {
    let (map, name, costs) = planning_map(args)?;
    let objectives = match &args.objectives {
        Some(list) => Some(ObjectiveSet::parse(
            list,
            &Builtins {
                cost_map: costs.clone(),
            },
        )?),
        None => None,
    };
    let (default_start, default_goal) = RouteSet::default_endpoints(&map);
    let start = args.start.unwrap_or(default_start);
    let goal = args.goal.unwrap_or(default_goal);
    let bar = progress_bar(args.iterations as u64, "iterations");
    let started = std::time::Instant::now();
    let mut planner = Planner::new(&map);
    if let Some(o) = objectives {
        planner = planner.objectives(o);
    }
    let result = planner
        .start(start)
        .goal(goal)
        .algorithm(args.algorithm)
        .colony(args.colony)
        .iterations(args.iterations)
        .preset(args.preset)
        .waypoints(args.waypoints)
        .encoding(args.encoding.unwrap_or(args.preset.encoding()))
        .patience(match args.patience {
            Some(0) => None,
            Some(n) => Some(n),
            None => {
                imoabc::planner::default_patience(args.encoding.unwrap_or(args.preset.encoding()))
            }
        })
        .safe_distance(args.safe_distance)
        .min_turn_radius(args.min_turn_radius)
        .seed(args.seed)
        .threads(args.threads)
        .observer(|p| {
            bar.set_position(p.cycle as u64);
            ControlFlow::Continue(())
        })
        .plan()?;
    let elapsed = started.elapsed();
    bar.finish_and_clear();
    print_routes(&result);
    println!(
        "{} on {name} ({} x {}), start ({}, {}), goal ({}, {}), seed {}: {} routes, {} evaluations, {:.3} s",
        args.algorithm,
        map.width(),
        map.height(),
        start[0],
        start[1],
        goal[0],
        goal[1],
        args.seed,
        result.routes.len(),
        result.evaluations,
        elapsed.as_secs_f64()
    );
    if result.routes.is_empty() {
        println!("no feasible route found: try more iterations, more waypoints or --encoding free");
    }
    let yardstick = Yardstick::of(&result.objectives);
    let reference = if args.reference && yardstick == Some(Yardstick::LengthCost) {
        let costs = costs.as_deref().ok_or("no cost map")?;
        let started = std::time::Instant::now();
        let front = imoabc::reference::grid_front(costs, start, goal)?;
        let took = started.elapsed().as_secs_f64();
        let ratio = imoabc::reference::grid_hypervolume_ratio(&values_2d(&result), &front);
        println!(
            "grid front (8-connected, BOA*): {} points in {took:.3} s; hypervolume ratio {ratio:.4} (reference point 1.1 x the grid front's maxima)",
            front.len()
        );
        None
    } else if args.reference && yardstick.is_none() {
        return Err(format!(
            "--reference compares {} plans with their exact front, not {}",
            Yardstick::listed(),
            result.objectives.join(",")
        )
        .into());
    } else if args.reference {
        let front = imoabc::reference::reference_front(&map, start, goal, 40)?;
        let ratio = imoabc::reference::hypervolume_ratio(&result.front(), &front);
        let gaps =
            imoabc::reference::gap_summary(&imoabc::reference::length_gap(&result.front(), &front));
        let shortest = front.points.first().map_or(f64::NAN, |p| p.length);
        let ours = result
            .routes
            .iter()
            .map(|r| r.length)
            .fold(f64::INFINITY, f64::min);
        let ratio = if ratio.is_nan() {
            "n/a (the exact front has no area: no route keeps a clearance above 0)".to_string()
        } else {
            format!("{ratio:.4}")
        };
        println!(
            "reference: shortest {shortest:.3} (ours {:.3}, {:+.2} %), hypervolume ratio {ratio}, length gap at equal safety median {:.2} % max {:.2} % over {} routes",
            ours,
            100.0 * (ours / shortest - 1.0),
            100.0 * gaps.median,
            100.0 * gaps.max,
            gaps.routes
        );
        Some(
            front
                .points
                .iter()
                .map(|p| [p.length, p.clearance])
                .collect::<Vec<_>>(),
        )
    } else {
        None
    };
    if let Some(path) = &args.json {
        let set = RouteSet::new(
            &name,
            &map,
            start,
            goal,
            args.algorithm,
            args.seed,
            &result,
            false,
        );
        write_text(path, &set.to_json())?;
        println!("wrote {}", path.display());
    }
    let figure = imoabc::render::PlanFigure {
        map: &map,
        result: &result,
        start,
        goal,
        title: format!("{} on {name}, seed {}", args.algorithm, args.seed),
        reference_front: reference.as_deref(),
        cost_map: costs.as_deref(),
    };
    draw(&figure, args)?;
    Ok(())
}

/// The map to plan on, its name and the cost map of the cost objective: with `cost`
/// among the objectives or `--costmap` given, the map's obstacles and the cost map's
/// cells of cost 253 or more (the cost map alone when no map is given with `--costmap`).
fn planning_map(
    args: &PlanArgs,
) -> Result<
    (
        ObstacleMap,
        String,
        Option<std::sync::Arc<imoabc::geometry::CostMap>>,
    ),
    CliError,
> {
    let wants_cost = args
        .objectives
        .as_deref()
        .is_some_and(|o| o.split(',').any(Builtins::needs_cost_map));
    if !wants_cost && args.costs.costmap.is_none() {
        let (map, name) = load_map(args.map.as_ref(), args.unknown)?;
        return Ok((map, name, None));
    }
    if let (None, Some(path)) = (&args.map, &args.costs.costmap) {
        let costs = imoabc::geometry::CostMap::load(path)?;
        let map = ObstacleMap::from_cost_map(&costs)?;
        let name = path.file_name().map_or_else(
            || path.display().to_string(),
            |n| n.to_string_lossy().into_owned(),
        );
        return Ok((map, name, Some(std::sync::Arc::new(costs))));
    }
    let (map, name) = load_map(args.map.as_ref(), args.unknown)?;
    let costs = args.costs.cost_map(&map)?;
    let planning = CostMapArgs::planning_map(&map, &costs)?;
    Ok((planning, name, Some(std::sync::Arc::new(costs))))
}

/// The routes' first two objective values, as (length, cost) points for a hypervolume.
fn values_2d(result: &PlanResult) -> Vec<[f64; 2]> {
    result.values().iter().map(|v| [v[0], v[1]]).collect()
}

fn print_routes(result: &PlanResult) {
    print!("{:>4}", "rank");
    for name in &result.objectives {
        print!(" {name:>12}");
    }
    println!(" {:>11}", "membership");
    for r in &result.routes {
        print!("{:>4}", r.rank);
        for name in &result.objectives {
            print!(
                " {:>12.4}",
                r.objectives.get(name).copied().unwrap_or(f64::NAN)
            );
        }
        println!(" {:>11.4}", r.membership);
    }
}

/// Writes the --svg / --png pictures of `figure`: the map with every route, the best
/// highlighted, and the Pareto front beside it.
fn draw(figure: &imoabc::render::PlanFigure<'_>, args: &PlanArgs) -> Result<(), CliError> {
    if let Some(path) = &args.svg {
        write_text(path, &imoabc::render::plan_svg(figure)?)?;
        println!("wrote {}", path.display());
    }
    if let Some(path) = &args.png {
        super::create_parent(path)?;
        imoabc::render::plan_png(figure, path)?;
        println!("wrote {}", path.display());
    }
    Ok(())
}
