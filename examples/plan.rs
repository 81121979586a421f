//! Plans routes on a bundled map with the [`Planner`] builder and prints the Pareto routes,
//! best compromise first.
//!
//! ```text
//! cargo run --release --example plan                    # map 2, (0, 100) -> (100, 0)
//! cargo run --release --example plan -- maps/map4.bmp   # any map imoabc can load
//! ```
//!
//! It needs no cargo feature: it builds with `--no-default-features`.

use imoabc::algorithm::AlgorithmKind;
use imoabc::geometry::{LoadOptions, ObstacleMap};
use imoabc::planner::{PlanError, PlanResult, Planner, Preset};

/// The bundled map 2 (100 x 100 pixels), embedded so the example runs from any folder.
const MAP2: &[u8] = include_bytes!("../maps/map2.bmp");

// ANCHOR: plan
/// Plans from `start` to `goal` on `map` with IMOABC, 50 bees for up to 100 cycles.
fn plan(map: &ObstacleMap, start: [f64; 2], goal: [f64; 2]) -> Result<PlanResult, PlanError> {
    Planner::new(map)
        .start(start)
        .goal(goal)
        .algorithm(AlgorithmKind::Imoabc) // or Moabc, Abc, Nsga2, ...
        .preset(Preset::Guided) // the default; Preset::Paper is the paper's encoding
        .colony(50)
        .iterations(100)
        .seed(7)
        .plan() // a typed PlanError on bad input (start inside an obstacle, ...)
}
// ANCHOR_END: plan

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let (map, name) = match std::env::args_os().nth(1) {
        Some(path) => (
            ObstacleMap::load(&path)?,
            path.to_string_lossy().into_owned(),
        ),
        None => (
            ObstacleMap::from_image_bytes(MAP2, &LoadOptions::default())?,
            "bundled map 2".to_string(),
        ),
    };
    let (start, goal) = ([0.0, map.height()], [map.width(), 0.0]);
    println!("{name}: {}", map.summary());

    let result = plan(&map, start, goal)?;

    println!(
        "{} Pareto routes from {start:?} to {goal:?} after {} evaluations ({} cycles, {:?})",
        result.routes.len(),
        result.evaluations,
        result.cycles,
        result.stop_reason,
    );
    println!("rank   length   safety  membership  waypoints");
    for route in &result.routes {
        println!(
            "{:>4} {:>8.2} {:>8.3} {:>11.4}  {:>9}",
            route.rank,
            route.length,
            route.safety,
            route.membership,
            route.waypoints.len(),
        );
    }
    match result.best() {
        Some(best) => {
            let waypoints: Vec<String> = best
                .waypoints
                .iter()
                .map(|[x, y]| format!("({x:.1}, {y:.1})"))
                .collect();
            println!(
                "best compromise: length {:.2}, safety {:.3}, through {}",
                best.length,
                best.safety,
                waypoints.join(" ")
            );
        }
        None => println!("no feasible route was found"),
    }
    Ok(())
}

// `cargo test` runs this (the example is declared with `test = true` in Cargo.toml).
#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plans_ranked_routes_on_the_bundled_map() {
        let map = ObstacleMap::from_image_bytes(MAP2, &LoadOptions::default()).unwrap();
        let (start, goal) = ([0.0, 100.0], [100.0, 0.0]);
        let result = plan(&map, start, goal).unwrap();
        assert!(!result.routes.is_empty());
        for (i, route) in result.routes.iter().enumerate() {
            assert_eq!(route.rank, i + 1);
            assert_eq!(route.waypoints.first(), Some(&start));
            assert_eq!(route.waypoints.last(), Some(&goal));
            assert!(route.length >= 100.0 * 2f64.sqrt() - 1e-9);
        }
        let memberships: Vec<f64> = result.routes.iter().map(|r| r.membership).collect();
        assert!(memberships.windows(2).all(|w| w[0] >= w[1]));
        assert!((memberships.iter().sum::<f64>() - 1.0).abs() < 1e-9);
    }

    #[test]
    fn a_start_inside_an_obstacle_is_a_typed_error() {
        let map =
            ObstacleMap::from_mask(4, 1, &[true, false, false, false], 1.0, [0.0, 0.0]).unwrap();
        assert!(plan(&map, [0.5, 0.5], [3.5, 0.5]).is_err());
    }
}
