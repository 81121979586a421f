//! A run too large for memory is refused before anything is allocated.

use imoabc_core::algorithms::{Imoabc, ImoabcConfig, Nsga2, Nsga2Config};
use imoabc_core::problems::Zdt;
use imoabc_core::{optimize, Error, RunOptions, Termination, MAX_POPULATION_VALUES};

#[test]
fn a_population_beyond_the_limit_is_an_invalid_config() {
    let problem = Zdt::new(1, 30).unwrap();
    let options = RunOptions::new(1, Termination::cycles(1));
    let too_many = MAX_POPULATION_VALUES / 30 + 1;
    let imoabc = Imoabc::new(ImoabcConfig {
        colony: too_many,
        ..Default::default()
    });
    match optimize(&imoabc, &problem, &options, None) {
        Err(Error::InvalidConfig(msg)) => assert!(msg.contains("population"), "{msg}"),
        other => panic!("expected InvalidConfig, got {other:?}"),
    }
    let nsga2 = Nsga2::new(Nsga2Config {
        population: usize::MAX,
        ..Default::default()
    });
    assert!(matches!(
        optimize(&nsga2, &problem, &options, None),
        Err(Error::InvalidConfig(_))
    ));
    // A normal size runs.
    let small = Imoabc::new(ImoabcConfig {
        colony: 10,
        ..Default::default()
    });
    assert!(optimize(&small, &problem, &options, None).is_ok());

    // The limit is the one in force, not the constant: lowered just under 10 × 30 values,
    // the same colony of 10 is refused; restored, it runs again. (One test function: the
    // limit is process-wide.)
    assert_eq!(imoabc_core::max_population_values(), MAX_POPULATION_VALUES);
    imoabc_core::set_max_population_values(10 * 30 - 1);
    match optimize(&small, &problem, &options, None) {
        Err(Error::InvalidConfig(msg)) => assert!(msg.contains("more than 299 values"), "{msg}"),
        other => panic!("expected InvalidConfig, got {other:?}"),
    }
    imoabc_core::set_max_population_values(10 * 30);
    assert!(optimize(&small, &problem, &options, None).is_ok());
    imoabc_core::set_max_population_values(MAX_POPULATION_VALUES);
}

/// The bee colonies refuse fewer than 4 food sources: 4 runs, 3 is an invalid config.
#[test]
fn the_smallest_bee_colony_is_four() {
    use imoabc_core::algorithms::{Moabc, MoabcConfig};
    let problem = Zdt::new(1, 5).unwrap();
    let options = RunOptions::new(1, Termination::cycles(3));
    for colony in [3, 4] {
        let imoabc = Imoabc::new(ImoabcConfig {
            colony,
            ..Default::default()
        });
        let moabc = Moabc::new(MoabcConfig {
            colony,
            ..Default::default()
        });
        for result in [
            optimize(&imoabc, &problem, &options, None),
            optimize(&moabc, &problem, &options, None),
        ] {
            match colony {
                3 => assert!(matches!(result, Err(Error::InvalidConfig(_)))),
                // Three cycles of employed and onlooker bees after the 4 initial sources.
                _ => assert!(result.unwrap().evaluations >= 4 + 3 * 8),
            }
        }
    }
}
