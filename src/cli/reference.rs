//! `imoabc reference`: the exact reference Pareto front of a map (shortest route at each
//! clearance level), the physical limit any planner run is measured against.

use super::plan::{load_map, parse_point};
use super::{write_json, write_text, CliError};
use imoabc::geometry::Unknown;
use imoabc::planner::{HistoryPoint, PlanResult, Route};
use imoabc::reference::{reference_front, ReferenceFront};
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

/// Runs `imoabc reference`.
pub fn run(args: &ReferenceArgs) -> Result<(), CliError> {
    let (map, name) = load_map(args.map.as_ref(), args.unknown)?;
    let (default_start, default_goal) = map.default_endpoints();
    let start = args.start.unwrap_or(default_start);
    let goal = args.goal.unwrap_or(default_goal);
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
