//! Plans over a Nav2-style cost map with an objective of one's own: (length, cost, time) on
//! the bundled map 1, where `cost` is the exact line integral of the inflated cost map and
//! `time` is a user type implementing [`RouteObjective`].
//!
//! ```text
//! cargo run --release --example objectives
//! ```
//!
//! It needs no cargo feature: it builds with `--no-default-features`.

use imoabc::geometry::{CostMap, Inflation, LoadOptions, ObstacleMap};
use imoabc::objectives::{Builtins, ObjectiveSet, RouteObjective, RouteView};
use imoabc::planner::{PlanResult, Planner};
use std::sync::Arc;

/// The bundled map 1 (100 x 100 pixels), embedded so the example runs from any folder.
const MAP1: &[u8] = include_bytes!("../maps/map1.bmp");

// ANCHOR: time
/// Travel time of a robot driving at `speed` that stops for `stop` seconds at every corner.
struct Time {
    speed: f64,
    stop: f64,
}

impl RouteObjective for Time {
    fn name(&self) -> &str {
        "time"
    }

    fn evaluate(&self, route: &RouteView<'_>) -> f64 {
        let corners = route.points().len().saturating_sub(2);
        route.length() / self.speed + self.stop * corners as f64
    }
}
// ANCHOR_END: time

/// Nav2's inflation in pixels: robot radius 1, inflation radius 8, cost scaling factor 0.5.
const INFLATION: Inflation = Inflation {
    robot_radius: 1.0,
    inflation_radius: 8.0,
    cost_scaling_factor: 0.5,
};

/// Plans (length, cost, time) on `map` with the cost map of its [`INFLATION`].
fn plan(map: &ObstacleMap) -> Result<PlanResult, Box<dyn std::error::Error>> {
    let grid = map.occupancy().ok_or("a cost map needs a raster map")?;
    let costs = Arc::new(CostMap::inflate(grid, &INFLATION)?);
    // Cells of cost 253 and above are not traversable: plan on a map that has them as
    // obstacles.
    let planning = ObstacleMap::from_cost_map(&costs)?;
    let builtins = Builtins {
        cost_map: Some(costs),
    };
    let mut objectives: Vec<Arc<dyn RouteObjective>> =
        vec![builtins.get("length")?, builtins.get("cost")?];
    objectives.push(Arc::new(Time {
        speed: 0.5,
        stop: 2.0,
    }));
    Ok(Planner::new(&planning)
        .objectives(ObjectiveSet::new(objectives)?)
        .colony(40)
        .iterations(40)
        .seed(1)
        .plan()?)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let map = ObstacleMap::from_image_bytes(MAP1, &LoadOptions::default())?;
    let result = plan(&map)?;
    println!(
        "{} Pareto routes over {:?} after {} evaluations",
        result.routes.len(),
        result.objectives,
        result.evaluations
    );
    println!("rank   length      cost     time  membership");
    for route in result.routes.iter().take(10) {
        let value = |name: &str| route.objectives[name];
        println!(
            "{:>4} {:>8.2} {:>9.1} {:>8.1} {:>11.4}",
            route.rank,
            value("length"),
            value("cost"),
            value("time"),
            route.membership
        );
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use imoabc::geometry::Point;

    #[test]
    fn every_route_reports_its_cost_integral_and_the_users_time() {
        let map = ObstacleMap::from_image_bytes(MAP1, &LoadOptions::default()).unwrap();
        let costs = CostMap::inflate(map.occupancy().unwrap(), &INFLATION).unwrap();
        let result = plan(&map).unwrap();
        assert_eq!(result.objectives, ["length", "cost", "time"]);
        assert!(result.routes.len() >= 5, "{} routes", result.routes.len());
        for route in &result.routes {
            let corners = route.waypoints.len() - 2;
            let time = route.length / 0.5 + 2.0 * corners as f64;
            assert!((route.objectives["time"] - time).abs() < 1e-9 * time);
            let points: Vec<Point> = route
                .waypoints
                .iter()
                .map(|p| Point::new(p[0], p[1]))
                .collect();
            let cost = costs.polyline_integral(&points);
            assert!((route.objectives["cost"] - cost).abs() <= 1e-9 * cost.max(1.0));
        }
    }
}
