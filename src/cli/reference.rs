//! `imoabc reference`: the exact reference Pareto front of a map (shortest route at each
//! clearance level), the physical limit any planner run is measured against.

use super::costmap::CostMapArgs;
use super::plan::{load_map, parse_point};
use super::{write_json, write_text, CliError};
use imoabc::geometry::Neighbourhood;
use imoabc::geometry::Unknown;
use imoabc::planner::{HistoryPoint, PlanResult, Route};
use imoabc::reference::{grid_front_with, reference_front, ReferenceFront};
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
    /// With length,cost: the cost map.
    #[command(flatten)]
    pub costs: CostMapArgs,
    /// Clearance levels from 0 to the largest clearance any route can have.
    #[arg(long, default_value_t = 40)]
    pub levels: usize,
    /// With length,cost: the grid's moves, 8 (the nearest cells), 16 (also the knight
    /// moves) or 32 (also the moves to cells 3 away), whose routes come within 8.2 %, 2.8 %
    /// and 1.4 % of any-angle lengths.
    #[arg(long, default_value = "8")]
    pub neighbourhood: Neighbourhood,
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
            objectives: [
                ("length".to_string(), p.length),
                ("safety".to_string(), p.clearance),
            ]
            .into_iter()
            .collect(),
            membership,
            fillet: None,
        })
        .collect();
    routes.sort_by(|a, b| b.membership.total_cmp(&a.membership));
    for (i, r) in routes.iter_mut().enumerate() {
        r.rank = i + 1;
    }
    let history: Vec<HistoryPoint> = Vec::new();
    let objectives = imoabc::objectives::ObjectiveSet::length_safety();
    PlanResult {
        objectives: objectives.names(),
        labels: objectives.labels(),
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

/// Runs `imoabc reference --objectives length,cost`.
fn run_cost(
    args: &ReferenceArgs,
    cm: &imoabc::geometry::CostMap,
    name: &str,
    start: [f64; 2],
    goal: [f64; 2],
) -> Result<(), CliError> {
    if args.svg.is_some() {
        return Err("--svg draws the length,safety front only".into());
    }
    let started = std::time::Instant::now();
    let front = grid_front_with(cm, start, goal, args.neighbourhood)?;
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
        "grid front (length, cost, {}-connected) of {name}, ({}, {}) -> ({}, {}): {} points in {:.1} ms",
        args.neighbourhood,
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
    if args.objectives == FrontObjectives::LengthSafety
        && args.neighbourhood != Neighbourhood::Eight
    {
        return Err("--neighbourhood is the grid of the length,cost front".into());
    }
    let (default_start, default_goal) = map.default_endpoints();
    let start = args.start.unwrap_or(default_start);
    let goal = args.goal.unwrap_or(default_goal);
    if args.objectives == FrontObjectives::LengthCost {
        let costs = args.costs.cost_map(&map)?;
        let planning = CostMapArgs::planning_map(&map, &costs)?;
        let (default_start, default_goal) = planning.default_endpoints();
        let start = args.start.unwrap_or(default_start);
        let goal = args.goal.unwrap_or(default_goal);
        return run_cost(args, &costs, &name, start, goal);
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
            cost_map: None,
        };
        write_text(path, &imoabc::render::plan_svg(&figure)?)?;
        println!("wrote {}", path.display());
    }
    Ok(())
}
