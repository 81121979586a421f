//! `imoabc reference`: the exact reference Pareto front of a map (shortest route at each
//! clearance level), the physical limit any planner run is measured against.

use super::plan::{load_map, parse_point};
use super::{write_json, write_text, CliError};
use imoabc::geometry::Unknown;
use imoabc::geometry::{CostMap, Inflation, ObstacleMap};
use imoabc::planner::{HistoryPoint, PlanResult, Route};
use imoabc::reference::{grid_front, reference_front, ReferenceFront};
use imoabc_core::pareto::fuzzy_membership;
use imoabc_core::StopReason;
use std::path::PathBuf;

/// Arguments of `imoabc reference`.
#[derive(clap::Args, Debug)]
pub struct ReferenceArgs {
    /// The map; the bundled map 1 when omitted.
    pub map: Option<PathBuf>,
    /// Start point "X,Y" (default: as `imoabc plan`'s).
    #[arg(long, value_parser = parse_point, allow_hyphen_values = true)]
    pub start: Option<[f64; 2]>,
    /// Goal point "X,Y" (default: as `imoabc plan`'s).
    #[arg(long, value_parser = parse_point, allow_hyphen_values = true)]
    pub goal: Option<[f64; 2]>,
    /// What a ROS map's unknown cells are: obstacle or free.
    #[arg(long, default_value = "obstacle")]
    pub unknown: Unknown,
    /// The front: length,safety (the exact any-angle front over clearance levels) or
    /// length,cost (the exact front of the 8-connected grid over a cost map, by BOA*).
    #[arg(long, default_value = "length,safety")]
    pub objectives: FrontObjectives,
    /// With length,cost: the cost map, an 8-bit grey PGM/PNG of the map's size whose pixel
    /// value is the cost (Nav2's: 253 and above not traversable); else it is derived from
    /// the map by Nav2's inflation.
    #[arg(long)]
    pub costmap: Option<PathBuf>,
    /// The robot's radius for the derived cost map (world units).
    #[arg(long, default_value_t = 0.1)]
    pub robot_radius: f64,
    /// How far from obstacles the derived cost map adds cost (world units).
    #[arg(long, default_value_t = 0.55)]
    pub inflation_radius: f64,
    /// How fast the derived cost falls off with distance (per world unit).
    #[arg(long, default_value_t = 10.0)]
    pub cost_scaling_factor: f64,
    /// Clearance levels from 0 to the largest clearance any route can have.
    #[arg(long, default_value_t = 40)]
    pub levels: usize,
    /// Write the front as JSON.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Draw the map with the reference routes and the front as SVG.
    #[arg(long)]
    pub svg: Option<PathBuf>,
}

/// The reference front as a plan result (routes ranked by fuzzy membership), for drawing.
pub fn as_plan_result(front: &ReferenceFront) -> PlanResult {
    let objectives: Vec<[f64; 2]> = front
        .points
        .iter()
        .map(|p| [p.length, -p.clearance])
        .collect();
    let refs: Vec<&[f64]> = objectives.iter().map(|o| o.as_slice()).collect();
    let memberships = fuzzy_membership(&refs);
    let mut routes: Vec<Route> = front
        .points
        .iter()
        .zip(memberships)
        .map(|(p, membership)| Route {
            rank: 0,
            waypoints: p.waypoints.clone(),
            length: p.length,
            safety: p.clearance,
            smoothness: imoabc::planner::turning(
                &p.waypoints
                    .iter()
                    .map(|w| imoabc::geometry::Point::new(w[0], w[1]))
                    .collect::<Vec<_>>(),
            ),
            membership,
            fillet: None,
        })
        .collect();
    routes.sort_by(|a, b| b.membership.total_cmp(&a.membership));
    for (i, r) in routes.iter_mut().enumerate() {
        r.rank = i + 1;
    }
    let history: Vec<HistoryPoint> = Vec::new();
    PlanResult {
        objectives: imoabc::planner::Objectives::LengthAndSafety,
        min_turn_radius: 0.0,
        routes,
        evaluations: 0,
        cycles: 0,
        stop_reason: StopReason::Cycles,
        history,
    }
}

/// Which front `imoabc reference` computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FrontObjectives {
    /// Length and safety (clearance).
    LengthSafety,
    /// Length and the cost-map integral.
    LengthCost,
}

impl std::str::FromStr for FrontObjectives {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s.to_ascii_lowercase().replace(' ', "").as_str() {
            "length,safety" => Ok(Self::LengthSafety),
            "length,cost" => Ok(Self::LengthCost),
            _ => Err(format!(
                "the reference front is length,safety or length,cost, got '{s}'"
            )),
        }
    }
}

/// The cost map of `map` for `imoabc reference --objectives length,cost`.
fn cost_map(map: &ObstacleMap, args: &ReferenceArgs) -> Result<CostMap, CliError> {
    let Some(grid) = map.occupancy() else {
        return Err("--objectives length,cost needs a raster map (image, ROS or Moving AI)".into());
    };
    match &args.costmap {
        Some(path) => {
            let cm = CostMap::load(path)?.with_placement(grid.resolution(), grid.origin())?;
            if (cm.width(), cm.height()) != (grid.width(), grid.height()) {
                return Err(format!(
                    "the cost map {} is {} x {} cells, the map {} x {}: they must be the same size",
                    path.display(),
                    cm.width(),
                    cm.height(),
                    grid.width(),
                    grid.height()
                )
                .into());
            }
            Ok(cm)
        }
        None => Ok(CostMap::inflate(
            grid,
            &Inflation {
                robot_radius: args.robot_radius,
                inflation_radius: args.inflation_radius,
                cost_scaling_factor: args.cost_scaling_factor,
            },
        )?),
    }
}

/// Runs `imoabc reference --objectives length,cost`.
fn run_cost(
    args: &ReferenceArgs,
    map: &ObstacleMap,
    name: &str,
    start: [f64; 2],
    goal: [f64; 2],
) -> Result<(), CliError> {
    if args.svg.is_some() {
        return Err("--svg draws the length,safety front only".into());
    }
    let cm = cost_map(map, args)?;
    let started = std::time::Instant::now();
    let front = grid_front(&cm, start, goal)?;
    let elapsed = started.elapsed();
    println!("{:>10} {:>12} {:>9}", "length", "cost", "cells");
    for p in &front {
        println!(
            "{:>10.3} {:>12.3} {:>9}",
            p.length,
            p.cost,
            p.waypoints.len()
        );
    }
    println!(
        "grid front (length, cost) of {name}, ({}, {}) -> ({}, {}): {} points in {:.1} ms",
        start[0],
        start[1],
        goal[0],
        goal[1],
        front.len(),
        elapsed.as_secs_f64() * 1e3
    );
    if let Some(path) = &args.json {
        write_json(path, &front)?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

/// Runs `imoabc reference`.
pub fn run(args: &ReferenceArgs) -> Result<(), CliError> {
    let (map, name) = load_map(args.map.as_ref(), args.unknown)?;
    let (default_start, default_goal) = map.default_endpoints();
    let start = args.start.unwrap_or(default_start);
    let goal = args.goal.unwrap_or(default_goal);
    if args.objectives == FrontObjectives::LengthCost {
        return run_cost(args, &map, &name, start, goal);
    }
    let started = std::time::Instant::now();
    let front = reference_front(&map, start, goal, args.levels)?;
    let elapsed = started.elapsed();
    println!("{:>10} {:>10} {:>9}", "clearance", "length", "vertices");
    for p in &front.points {
        println!(
            "{:>10.4} {:>10.3} {:>9}",
            p.clearance,
            p.length,
            p.waypoints.len()
        );
    }
    println!(
        "reference front of {name}, ({}, {}) -> ({}, {}): {} points from {} levels in {:.1} ms",
        start[0],
        start[1],
        goal[0],
        goal[1],
        front.points.len(),
        args.levels,
        elapsed.as_secs_f64() * 1e3
    );
    if let Some(path) = &args.json {
        write_json(path, &front)?;
        println!("wrote {}", path.display());
    }
    if let Some(path) = &args.svg {
        let result = as_plan_result(&front);
        let points: Vec<[f64; 2]> = front
            .points
            .iter()
            .map(|p| [p.length, p.clearance])
            .collect();
        let figure = imoabc::render::PlanFigure {
            map: &map,
            result: &result,
            start,
            goal,
            title: format!("reference front of {name} ({} levels)", args.levels),
            reference_front: Some(&points),
        };
        write_text(path, &imoabc::render::plan_svg(&figure)?)?;
        println!("wrote {}", path.display());
    }
    Ok(())
}
