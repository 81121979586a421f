//! The planner's memory limit (README "Bad input": population × dimension ≤
//! `max_population_values`), at its boundary. One test in its own binary: it sets the
//! process-wide limit.

use imoabc::geometry::ObstacleMap;
use imoabc::planner::{Planner, Preset};

#[test]
fn a_colony_exactly_at_the_value_limit_plans_and_one_value_more_is_refused() {
    let map = ObstacleMap::from_mask(10, 10, &[false; 100], 1.0, [0.0, 0.0]).unwrap();
    // The paper's line encoding: one decision variable per waypoint, 6 waypoints; a colony
    // of 4 holds 24 values.
    let plan = || {
        Planner::new(&map)
            .preset(Preset::Paper)
            .colony(4)
            .iterations(2)
            .seed(1)
            .plan()
    };
    imoabc::core::set_max_population_values(24);
    let at_limit = plan();
    imoabc::core::set_max_population_values(23);
    let above = plan();
    imoabc::core::set_max_population_values(imoabc::core::MAX_POPULATION_VALUES);
    assert!(at_limit.is_ok_and(|r| !r.routes.is_empty()));
    assert_eq!(
        above.unwrap_err().to_string(),
        "invalid planner setting: colony 4 is too large: with 6 decision variables a run would hold more than 23 values"
    );
}
