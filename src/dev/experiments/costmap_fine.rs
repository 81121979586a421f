//! The best (length, cost) front known for a cost-map case besides the plan's: the exact
//! front of a finer grid, against which the plan and a plan of one cycle are measured.
//!
//! The exact front of any-angle routes over a cost map has no known algorithm; the exact
//! front of a finer grid comes close to it from above (its routes are feasible, only
//! longer). The cost map is subdivided `k × k` ([`subdivided`]: the same field, each cell
//! drawn as `k²` cells, so every route keeps its exact integral), and BOA*
//! ([`grid_front_with`]) gives the exact front of its 32-connected grid, whose moves come
//! within 1.4 % of any-angle lengths at `1 / k` of the cell size. Each of its routes is
//! extended to the true start and goal, re-costed by the independent clipping integral
//! ([`cost_integral`]) and checked against the cells of cost 253 or more (the pixel
//! reference); the non-dominated ones are the "fine front". What it holds above a plan of
//! one cycle is what an optimiser could still add to the guides by any measure nobody
//! tuned; a plan beyond it is beyond every grid route of that resolution.

use super::costmap::{routes_check, CostCase};
use super::paths::median;
use crate::geometry::dev::raster_reference::{cost_integral, PixelReference};
use crate::geometry::{CostMap, MapError, Neighbourhood, Point};
use crate::objectives::{Builtins, ObjectiveSet};
use crate::planner::{PlanError, PlanResult, Planner};
use crate::reference::{grid_front, grid_front_with, grid_hypervolume_ratio, GridFrontPoint};
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::time::Instant;

/// `costs` with every cell drawn as `k × k` cells of its cost, at `1 / k` of its
/// resolution and the same origin: the same cost field (every segment has the same
/// integral) on a grid `k` times finer.
pub fn subdivided(costs: &CostMap, k: usize) -> Result<CostMap, MapError> {
    let (w, h) = (costs.width(), costs.height());
    let too_large = || MapError::BadSize {
        width: w as f64 * k as f64,
        height: h as f64 * k as f64,
        reason: "the subdivided grid's size overflows",
    };
    let fw = w.checked_mul(k).ok_or_else(too_large)?;
    let fh = h.checked_mul(k).ok_or_else(too_large)?;
    let cells = (0..fw * fh)
        .map(|i| costs.cells()[(i / fw / k) * w + (i % fw) / k])
        .collect();
    CostMap::new(fw, fh, cells, costs.resolution() / k as f64, costs.origin())
}

/// The fine front of a case: its points and how they were found.
#[derive(Clone, Debug, PartialEq)]
pub struct FineFront {
    /// The non-dominated (length, cost) of the feasible routes, by increasing length.
    pub points: Vec<[f64; 2]>,
    /// Points of the fine grid's exact front.
    pub grid_points: usize,
    /// Its routes that touch a cell of cost 253 or more once extended to the true
    /// endpoints (left out of `points`).
    pub infeasible: usize,
    /// Seconds of the fine grid's BOA*.
    pub seconds: f64,
}

/// The fine front of `case` on its cost map subdivided `k × k` (see the module docs); `None`
/// when the fine grid does not join the endpoints.
pub fn fine_front(case: &CostCase, k: usize) -> Result<Option<FineFront>, MapError> {
    let fine = subdivided(&case.costs, k)?;
    let started = Instant::now();
    let Ok(front) = grid_front_with(&fine, case.start, case.goal, Neighbourhood::ThirtyTwo) else {
        return Ok(None);
    };
    let seconds = started.elapsed().as_secs_f64();
    let pixels = PixelReference::new(&case.costs.obstacle_grid());
    let mut points = Vec::with_capacity(front.len());
    let mut infeasible = 0;
    for p in &front {
        let route = extended_route(p, case.start, case.goal);
        if pixels.polyline_meets_interior(&route) {
            infeasible += 1;
            continue;
        }
        let length: f64 = route.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
        let cost: f64 = route
            .windows(2)
            .map(|w| cost_integral(&case.costs, w[0], w[1]))
            .sum();
        points.push([length, cost]);
    }
    Ok(Some(FineFront {
        points: non_dominated(points),
        grid_points: front.len(),
        infeasible,
        seconds,
    }))
}

/// The route of a grid front point from `start` through its cell centres to `goal`.
fn extended_route(p: &GridFrontPoint, start: [f64; 2], goal: [f64; 2]) -> Vec<Point> {
    let mut route = Vec::with_capacity(p.waypoints.len() + 2);
    route.push(Point::new(start[0], start[1]));
    route.extend(p.waypoints.iter().map(|w| Point::new(w[0], w[1])));
    route.push(Point::new(goal[0], goal[1]));
    route.dedup();
    route
}

/// The (length, cost) points no other dominates, one per pair, by increasing length.
fn non_dominated(mut points: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    points.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    let mut out: Vec<[f64; 2]> = Vec::with_capacity(points.len());
    for p in points {
        if out.last().is_none_or(|q| p[1] < q[1]) {
            out.push(p);
        }
    }
    out
}

/// One case's row: the fine front's ratio and the plans' (medians over the seeds), all
/// against the case's exact 8-connected grid front as in the cost-map table.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FineRow {
    /// The case.
    pub name: String,
    /// The subdivision.
    pub k: usize,
    /// Points of the fine grid's front, and of them the infeasible ones.
    pub grid_points: usize,
    /// Routes of the fine grid's front left out as infeasible.
    pub infeasible: usize,
    /// Seconds of the fine grid's BOA*.
    pub seconds: f64,
    /// The fine front's hypervolume ratio.
    pub hv_fine: f64,
    /// The default plan's ratio.
    pub hv_plan: f64,
    /// The ratio of a plan of one cycle.
    pub hv_one_cycle: f64,
    /// Every route of every plan passed the feasibility and exact-cost checks.
    pub checked: bool,
}

impl FineRow {
    /// What the fine front holds above one cycle: its ratio over one cycle's, less 1.
    pub fn headroom(&self) -> f64 {
        self.hv_fine / self.hv_one_cycle - 1.0
    }

    /// What the default plan holds above one cycle (the colony's gain): its ratio over
    /// one cycle's, less 1.
    pub fn gain(&self) -> f64 {
        self.hv_plan / self.hv_one_cycle - 1.0
    }
}

/// The (length, cost) points of a plan.
fn plan_points(result: &PlanResult) -> Vec<[f64; 2]> {
    result.values().iter().map(|v| [v[0], v[1]]).collect()
}

/// Measures `case`: its fine front on the grid subdivided `k × k`, and its default plan and
/// plan of one cycle over seeds `1..=runs`; `None` when either grid has no route.
pub fn measure_fine(case: &CostCase, k: usize, runs: usize) -> Result<Option<FineRow>, PlanError> {
    let Ok(front) = grid_front(&case.costs, case.start, case.goal) else {
        return Ok(None);
    };
    let Some(top) = fine_front(case, k).map_err(|e| PlanError::InvalidSetting(e.to_string()))?
    else {
        return Ok(None);
    };
    if front.is_empty() {
        return Ok(None);
    }
    let builtins = Builtins {
        cost_map: Some(case.costs.clone()),
    };
    let objectives = ObjectiveSet::parse("length,cost", &builtins).expect("built-ins");
    let pixels = PixelReference::new(&case.costs.obstacle_grid());
    let planner = |seed: u64| {
        Planner::new(&case.map)
            .objectives(objectives.clone())
            .start(case.start)
            .goal(case.goal)
            .seed(seed)
            .threads(Some(1))
    };
    let (mut plan, mut one) = (vec![], vec![]);
    let mut checked = true;
    for seed in 1..=runs as u64 {
        for (iterations, out) in [(None, &mut plan), (Some(1), &mut one)] {
            let p = planner(seed);
            let result = match iterations {
                Some(n) => p.iterations(n).plan()?,
                None => p.plan()?,
            };
            checked &= routes_check(&result, &case.costs, &pixels);
            out.push(grid_hypervolume_ratio(&plan_points(&result), &front));
        }
    }
    Ok(Some(FineRow {
        name: case.name.clone(),
        k,
        grid_points: top.grid_points,
        infeasible: top.infeasible,
        seconds: top.seconds,
        hv_fine: grid_hypervolume_ratio(&top.points, &front),
        hv_plan: median(plan),
        hv_one_cycle: median(one),
        checked,
    }))
}

/// The table: one row per case.
pub fn markdown(rows: &[(String, Option<FineRow>)], runs: usize) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "| case | fine grid front (infeasible) | BOA* s | fine front | plan | 1 cycle | fine front over 1 cycle | plan over 1 cycle | checked |"
    );
    let _ = writeln!(s, "|---|---:|---:|---:|---:|---:|---:|---:|:---:|");
    for (name, row) in rows {
        let Some(r) = row else {
            let _ = writeln!(s, "| {name} | no grid route | | | | | | | |");
            continue;
        };
        let _ = writeln!(
            s,
            "| {name} | {} ({}) | {:.1} | {:.4} | {:.4} | {:.4} | {:+.2} % | {:+.2} % | {} |",
            r.grid_points,
            r.infeasible,
            r.seconds,
            r.hv_fine,
            r.hv_plan,
            r.hv_one_cycle,
            100.0 * r.headroom(),
            100.0 * r.gain(),
            if r.checked { "yes" } else { "**no**" }
        );
    }
    let k = rows.iter().find_map(|(_, r)| r.as_ref().map(|r| r.k));
    let _ = writeln!(
        s,
        "\nFine front: the exact front of the 32-connected grid over the cost map subdivided \
         {k} × {k}, its routes extended to the true start and goal, re-costed by the clipping \
         integral and checked against the cells of cost 253 or more; its hypervolume ratio, \
         as the plans', against the exact 8-connected grid front. Plan and 1 cycle: medians \
         over seeds 1–{runs}; BOA* s: wall seconds, two cases at a time on two cores; \
         checked: every plan's routes pass the cost-map table's checks.",
        k = k.map_or_else(|| "k".to_string(), |k| k.to_string())
    );
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Inflation, ObstacleMap};

    /// A 12 × 9 map, with a block in the middle or empty, inflated.
    fn case_with(block: bool, start: [f64; 2], goal: [f64; 2]) -> CostCase {
        let (w, h) = (12, 9);
        let mut cells = vec![false; w * h];
        for y in 3..6 {
            for x in 5..7 {
                cells[y * w + x] = block;
            }
        }
        let grid = crate::geometry::OccupancyGrid::new(w, h, cells, 1.0, [0.0, 0.0]).unwrap();
        let map = ObstacleMap::from_grid(grid);
        let inflation = Inflation {
            robot_radius: 0.5,
            inflation_radius: 3.0,
            cost_scaling_factor: 1.0,
        };
        CostCase::inflated_by("block".into(), &map, &inflation, start, goal).unwrap()
    }

    fn case() -> CostCase {
        case_with(true, [0.5, 4.5], [11.5, 4.5])
    }

    #[test]
    fn on_an_empty_map_the_fine_front_is_the_straight_route_at_no_cost() {
        // Start and goal on one row of the half cells' centres.
        let c = case_with(false, [0.25, 4.25], [11.75, 4.25]);
        let top = fine_front(&c, 2).unwrap().unwrap();
        assert_eq!(top.points.len(), 1);
        let [length, cost] = top.points[0];
        assert!(
            (length - 11.5).abs() < 1e-12 && cost == 0.0,
            "{length} {cost}"
        );
    }

    #[test]
    fn a_subdivided_cost_map_has_the_same_field_and_integrals() {
        let c = case();
        let fine = subdivided(&c.costs, 3).unwrap();
        assert_eq!((fine.width(), fine.height()), (36, 27));
        assert!((fine.resolution() - 1.0 / 3.0).abs() < 1e-15);
        // Every fine cell centre has the cost of the coarse cell it lies in.
        for k in 0..fine.width() * fine.height() {
            let p = fine.grid_centre(k);
            assert_eq!(fine.cost_at(p), c.costs.cost_at(p), "at {p:?}");
        }
        // Segments in every direction integrate alike on both.
        let mut rng = 7u64;
        let mut next = || {
            rng = rng
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (rng >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..200 {
            let a = Point::new(12.0 * next(), 9.0 * next());
            let b = Point::new(12.0 * next(), 9.0 * next());
            let (x, y) = (c.costs.segment_integral(a, b), fine.segment_integral(a, b));
            assert!(
                (x - y).abs() <= 1e-9 * x.max(1.0),
                "{a:?} {b:?}: {x} vs {y}"
            );
        }
    }

    #[test]
    fn the_fine_front_is_feasible_exactly_costed_and_non_dominated() {
        let c = case();
        let top = fine_front(&c, 2).unwrap().unwrap();
        assert!(top.points.len() >= 2, "{:?}", top.points);
        for w in top.points.windows(2) {
            assert!(w[0][0] < w[1][0] && w[0][1] > w[1][1], "{w:?}");
        }
        // No route is shorter than the straight line, which crosses the block.
        assert!(top.points[0][0] > 11.0);
        assert_eq!(top.infeasible, 0);
        // The finer grid does at least as well as the coarse 8-connected front's ratio.
        let front = grid_front(&c.costs, c.start, c.goal).unwrap();
        assert!(grid_hypervolume_ratio(&top.points, &front) >= 1.0);
    }
}
