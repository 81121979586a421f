//! The cost-map experiment: (length, cost) plans on Nav2 cost maps measured against the
//! exact front of the 8-connected grid (BOA*, [`grid_front`]): hypervolume ratio, routes,
//! CPU time, what the colony adds over one cycle, and NSGA-II and MOABC at the same
//! number of evaluations. Every route is re-checked: no segment touches a cell of cost 253
//! or more (the pixel reference), and its cost equals the clipping integral
//! ([`cost_integral`]) within 1e-6 relative.

use super::paths::median;
use crate::algorithm::AlgorithmKind;
use crate::geometry::dev::raster_reference::{cost_integral, PixelReference};
use crate::geometry::Neighbourhood;
use crate::geometry::{CostMap, Inflation, ObstacleMap, Point};
use crate::objectives::{Builtins, ObjectiveSet};
use crate::planner::{PlanError, PlanResult, Planner};
use crate::reference::{grid_front, grid_front_with, grid_hypervolume_ratio, GridFrontPoint};
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::sync::Arc;
use std::time::Instant;

/// The inflation of the experiment's cost maps: robot radius 1, inflation radius 8, cost
/// scaling factor 0.5 (cells as world units).
pub const INFLATION: Inflation = Inflation {
    robot_radius: 1.0,
    inflation_radius: 8.0,
    cost_scaling_factor: 0.5,
};

/// The inflation of maps whose corridors [`INFLATION`]'s robot cannot pass (2-cell mazes,
/// 20 % random blocks): robot radius 0.5 (no cell besides the obstacles is inscribed),
/// otherwise the same.
pub const NARROW_INFLATION: Inflation = Inflation {
    robot_radius: 0.5,
    ..INFLATION
};

/// One case: a cost map, the map planned on (its cells of cost 253 or more as obstacles)
/// and the endpoints.
#[derive(Clone, Debug)]
pub struct CostCase {
    /// Shown in the table.
    pub name: String,
    /// The map planned on.
    pub map: ObstacleMap,
    /// The cost map.
    pub costs: Arc<CostMap>,
    /// Start point.
    pub start: [f64; 2],
    /// Goal point.
    pub goal: [f64; 2],
}

impl CostCase {
    /// The case of occupancy map `map` inflated by [`INFLATION`], from `start` to `goal`.
    pub fn inflated(
        name: String,
        map: &ObstacleMap,
        start: [f64; 2],
        goal: [f64; 2],
    ) -> Option<Self> {
        Self::inflated_by(name, map, &INFLATION, start, goal)
    }

    /// The case of occupancy map `map` inflated by `inflation`, from `start` to `goal`.
    pub fn inflated_by(
        name: String,
        map: &ObstacleMap,
        inflation: &Inflation,
        start: [f64; 2],
        goal: [f64; 2],
    ) -> Option<Self> {
        let costs = CostMap::inflate(map.occupancy()?, inflation).ok()?;
        let map = ObstacleMap::from_cost_map(&costs).ok()?;
        Some(Self {
            name,
            map,
            costs: Arc::new(costs),
            start,
            goal,
        })
    }
}

/// One case's measurements (medians over the seeds).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CostRow {
    /// The case.
    pub name: String,
    /// Points of the exact grid front.
    pub grid_points: usize,
    /// CPU seconds of the grid front (BOA*, one thread).
    pub grid_seconds: f64,
    /// Points of the 16-connected grid's front.
    pub fine_points: usize,
    /// CPU seconds of the 16-connected grid's front (BOA*, one thread).
    pub fine_seconds: f64,
    /// The 16-connected grid's front, its routes extended from the start to its cell's
    /// centre and from the goal cell's centre to the goal, by the same ratio as the plans:
    /// a front of feasible any-angle-like routes to compare the plan with.
    pub hv_fine: f64,
    /// Routes of the default plan.
    pub routes: f64,
    /// The default plan's hypervolume over the grid front's (reference point 1.1 × the
    /// grid front's maxima): median and least over the seeds.
    pub hv: f64,
    /// The least of the seeds' ratios.
    pub hv_min: f64,
    /// CPU seconds of the default plan (one thread).
    pub plan_seconds: f64,
    /// The ratio of a plan of one cycle (`iterations(1)`).
    pub hv_one_cycle: f64,
    /// Evaluations of the default plan.
    pub evaluations: f64,
    /// NSGA-II's ratio at the default plan's evaluations.
    pub hv_nsga2: f64,
    /// MOABC's ratio at the default plan's evaluations.
    pub hv_moabc: f64,
    /// Every route of every plan passed the feasibility and exact-cost checks.
    pub checked: bool,
}

/// Whether every route of `result` keeps off the cells of cost 253 or more (by the pixel
/// reference of the cost map's obstacles) and reports its exact cost.
pub fn routes_check(result: &PlanResult, costs: &CostMap, pixels: &PixelReference) -> bool {
    result.routes.iter().all(|r| {
        let p: Vec<Point> = r.waypoints.iter().map(|w| Point::new(w[0], w[1])).collect();
        let free = !pixels.polyline_meets_interior(&p);
        let exact: f64 = p.windows(2).map(|w| cost_integral(costs, w[0], w[1])).sum();
        let cost = r.objectives.get("cost").copied().unwrap_or(f64::NAN);
        free && (cost - exact).abs() <= 1e-6 * exact.max(1.0)
    })
}

/// The (length, cost) points of a plan.
fn points(result: &PlanResult) -> Vec<[f64; 2]> {
    result.values().iter().map(|v| [v[0], v[1]]).collect()
}

/// A (length, cost) planner for `case`, seed `seed`, one thread.
fn planner<'m>(case: &'m CostCase, seed: u64) -> Planner<'m, 'static> {
    let builtins = Builtins {
        cost_map: Some(case.costs.clone()),
    };
    let objectives = ObjectiveSet::parse("length,cost", &builtins).expect("built-ins");
    Planner::new(&case.map)
        .objectives(objectives)
        .start(case.start)
        .goal(case.goal)
        .seed(seed)
        .threads(Some(1))
}

/// The (length, cost) points of grid front routes extended to the true endpoints: from
/// `start` to the first cell centre and from the last to `goal`, each piece's cost its
/// exact line integral.
fn extended(
    costs: &CostMap,
    front: &[GridFrontPoint],
    start: [f64; 2],
    goal: [f64; 2],
) -> Vec<[f64; 2]> {
    let (s, g) = (Point::new(start[0], start[1]), Point::new(goal[0], goal[1]));
    front
        .iter()
        .map(|p| {
            let first = p.waypoints.first().map_or(s, |w| Point::new(w[0], w[1]));
            let last = p.waypoints.last().map_or(g, |w| Point::new(w[0], w[1]));
            let route = [s, first, last, g];
            let length = p.length + (first - s).norm() + (g - last).norm();
            let cost = p.cost
                + costs.segment_integral(route[0], route[1])
                + costs.segment_integral(route[2], route[3]);
            [length, cost]
        })
        .collect()
}

/// Measures `case` over seeds `1..=runs`; `None` when the grid has no route (start or goal
/// in a cell of cost 253 or more, or not joined).
pub fn measure_case(case: &CostCase, runs: usize) -> Result<Option<CostRow>, PlanError> {
    let started = Instant::now();
    let Ok(front) = grid_front(&case.costs, case.start, case.goal) else {
        return Ok(None);
    };
    let grid_seconds = started.elapsed().as_secs_f64();
    if front.is_empty() {
        return Ok(None);
    }
    let started = Instant::now();
    let fine = grid_front_with(&case.costs, case.start, case.goal, Neighbourhood::Sixteen)
        .unwrap_or_default();
    let fine_seconds = started.elapsed().as_secs_f64();
    let hv_fine =
        grid_hypervolume_ratio(&extended(&case.costs, &fine, case.start, case.goal), &front);
    let pixels = PixelReference::new(&case.costs.obstacle_grid());
    let ratio =
        |r: &PlanResult, front: &[GridFrontPoint]| grid_hypervolume_ratio(&points(r), front);
    let (mut hv, mut seconds, mut routes, mut evaluations) = (vec![], vec![], vec![], vec![]);
    let (mut one, mut nsga2, mut moabc) = (vec![], vec![], vec![]);
    let mut checked = true;
    for seed in 1..=runs as u64 {
        let started = Instant::now();
        let result = planner(case, seed).plan()?;
        seconds.push(started.elapsed().as_secs_f64());
        checked &= routes_check(&result, &case.costs, &pixels);
        hv.push(ratio(&result, &front));
        routes.push(result.routes.len() as f64);
        evaluations.push(result.evaluations as f64);
        let single = planner(case, seed).iterations(1).plan()?;
        one.push(ratio(&single, &front));
        for (kind, out) in [
            (AlgorithmKind::Nsga2, &mut nsga2),
            (AlgorithmKind::Moabc, &mut moabc),
        ] {
            let other = planner(case, seed)
                .algorithm(kind)
                .iterations(usize::MAX)
                .patience(None)
                .max_evaluations(Some(result.evaluations))
                .plan()?;
            checked &= routes_check(&other, &case.costs, &pixels);
            out.push(ratio(&other, &front));
        }
    }
    Ok(Some(CostRow {
        name: case.name.clone(),
        grid_points: front.len(),
        grid_seconds,
        fine_points: fine.len(),
        fine_seconds,
        hv_fine,
        routes: median(routes),
        hv: median(hv.iter().copied()),
        hv_min: hv.iter().copied().fold(f64::INFINITY, f64::min),
        plan_seconds: median(seconds),
        hv_one_cycle: median(one),
        evaluations: median(evaluations),
        hv_nsga2: median(nsga2),
        hv_moabc: median(moabc),
        checked,
    }))
}

/// The table: one row per case (a case without a grid route says so).
pub fn markdown(rows: &[(String, Option<CostRow>)], runs: usize) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "| case | grid front | BOA* s | routes | HV ratio (min) | plan s | 1 cycle | NSGA-II | MOABC | 16-grid front | checked |"
    );
    let _ = writeln!(
        s,
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|:---:|"
    );
    for (name, row) in rows {
        let Some(r) = row else {
            let _ = writeln!(s, "| {name} | no grid route | | | | | | | | | |");
            continue;
        };
        let _ = writeln!(
            s,
            "| {name} | {} | {:.3} | {:.0} | {:.4} ({:.4}) | {:.3} | {:.4} | {:.4} | {:.4} | {:.4} ({}, {:.2} s) | {} |",
            r.grid_points,
            r.grid_seconds,
            r.routes,
            r.hv,
            r.hv_min,
            r.plan_seconds,
            r.hv_one_cycle,
            r.hv_nsga2,
            r.hv_moabc,
            r.hv_fine,
            r.fine_points,
            r.fine_seconds,
            if r.checked { "yes" } else { "**no**" }
        );
    }
    let _ = writeln!(
        s,
        "\nMedians over seeds 1–{runs}; HV ratio: the plan's hypervolume over the exact grid \
         front's, reference point 1.1 × the grid front's largest length and cost; times are \
         CPU seconds on one thread; NSGA-II and MOABC get the default plan's evaluations; \
         16-grid front: the exact front of the 16-connected grid (its points, BOA* seconds) \
         with each route extended to the true start and goal, by the same ratio; \
         checked: every route avoids the cells of cost 253 or more (pixel reference) and \
         reports its exact cost (clipping integral, 1e-6 relative)."
    );
    s
}
