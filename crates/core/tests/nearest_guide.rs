//! The nearest-member guide of eq. 13 (`ImoabcConfig::employed_near`): with probability
//! p an employed bee's x_gbest is the archive member nearest to its source instead of the
//! crowding tournament's. A fixed seed makes a run a function of the configuration, so
//! runs that must take different paths must end with different fronts:
//! - p = 1 against p = 0: the guide is used at all;
//! - p = 1/2 against p = 1 and p = 0: p is a probability, neither "always" nor "never";
//! - a schedule from 1 to 1 against the fixed p = 1: the schedule replaces the fixed value.

use imoabc_core::algorithms::mo_colony::RateSchedule;
use imoabc_core::algorithms::{Imoabc, ImoabcConfig};
use imoabc_core::problems::Zdt;
use imoabc_core::{optimize, RunOptions, Termination};

fn front(employed_near: f64, schedule: Option<RateSchedule>) -> Vec<Vec<f64>> {
    let problem = Zdt::new(1, 8).unwrap();
    let config = ImoabcConfig {
        employed_near,
        employed_near_schedule: schedule,
        ..ImoabcConfig::anytime()
    };
    let mut options = RunOptions::new(17, Termination::cycles(40));
    options.parallel = false;
    optimize(&Imoabc::new(config), &problem, &options, None)
        .unwrap()
        .objectives()
}

#[test]
fn the_nearest_member_guide_changes_the_run() {
    let (never, half, always) = (front(0.0, None), front(0.5, None), front(1.0, None));
    assert_ne!(
        never, always,
        "p = 1 ran as p = 0: the nearest guide is never taken"
    );
    assert_ne!(half, always, "p = 1/2 ran as p = 1");
    assert_ne!(half, never, "p = 1/2 ran as p = 0");
    assert_eq!(front(0.5, None), half, "a seed must give the same run");
}

#[test]
fn a_schedule_replaces_the_fixed_probability() {
    let one = RateSchedule {
        start: 1.0,
        end: 1.0,
        power: 1.0,
        horizon: 1.0,
        per_dimension: None,
    };
    let zero = RateSchedule {
        start: 0.0,
        end: 0.0,
        ..one
    };
    assert_eq!(front(0.0, Some(one)), front(1.0, None));
    assert_eq!(front(1.0, Some(zero)), front(0.0, None));
}
