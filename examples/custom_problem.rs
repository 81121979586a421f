//! Optimises a problem of your own with `imoabc-core` alone: implement [`Problem`], run
//! [`Imoabc`] with [`optimize`], and measure the result against the known front with
//! [`igd`].
//!
//! The problem: two squared distances in the plane, `f1 = |x - a|²` and `f2 = |x - b|²`
//! with `a = (0, 0)` and `b = (1, 1)`, under the constraint `x0 + x1 >= 0.5`. Its Pareto set
//! is the part of the segment `x = (t, t)` with `t` in `[0.25, 1]`, so the true front is
//! `(2t², 2(1 - t)²)` there.
//!
//! ```text
//! cargo run --release --example custom_problem
//! ```
//!
//! It needs no cargo feature: it builds with `--no-default-features`.

use std::ops::ControlFlow;

use imoabc_core::algorithms::{Imoabc, ImoabcConfig};
use imoabc_core::indicators::igd;
use imoabc_core::{
    optimize, CycleReport, Error, Observer, OptimizationResult, Problem, RunOptions, Termination,
};

/// Two squared distances under a linear constraint.
struct TwoTargets;

impl Problem for TwoTargets {
    fn dimension(&self) -> usize {
        2
    }

    fn n_objectives(&self) -> usize {
        2
    }

    fn bounds(&self) -> Vec<(f64, f64)> {
        vec![(-1.0, 2.0); 2]
    }

    /// Writes both objectives and returns the violation of `x0 + x1 >= 0.5` (0 when it
    /// holds). Evaluation is the hot path: it allocates nothing.
    fn evaluate(&self, x: &[f64], objectives: &mut [f64]) -> f64 {
        objectives[0] = x[0] * x[0] + x[1] * x[1];
        objectives[1] = (x[0] - 1.0).powi(2) + (x[1] - 1.0).powi(2);
        (0.5 - x[0] - x[1]).max(0.0)
    }
}

/// `n` points of the true front, `(2t², 2(1 - t)²)` for `t` in `[0.25, 1]`.
fn true_front(n: usize) -> Vec<[f64; 2]> {
    (0..n)
        .map(|i| {
            let t = 0.25 + 0.75 * i as f64 / (n - 1) as f64;
            [2.0 * t * t, 2.0 * (1.0 - t) * (1.0 - t)]
        })
        .collect()
}

/// IMOABC with 50 food sources on [`TwoTargets`] for 20 000 evaluations.
fn run(seed: u64, observer: Option<&mut dyn Observer>) -> Result<OptimizationResult, Error> {
    let algorithm = Imoabc::new(ImoabcConfig {
        colony: 50,
        ..ImoabcConfig::default()
    });
    let options = RunOptions::new(seed, Termination::evaluations(20_000));
    optimize(&algorithm, &TwoTargets, &options, observer)
}

fn main() -> Result<(), Error> {
    // An observer sees every cycle (cycle 0 is the initial colony); it could also stop the
    // run by returning ControlFlow::Break(()).
    let mut observer = |report: &CycleReport<'_>| {
        if report.cycle % 50 == 0 {
            println!(
                "cycle {:>3}: {:>6} evaluations, archive of {}",
                report.cycle,
                report.evaluations,
                report.front.len()
            );
        }
        ControlFlow::Continue(())
    };
    let result = run(1, Some(&mut observer))?;

    let front = result.objectives();
    let reference = true_front(500);
    println!(
        "{} feasible Pareto solutions after {} evaluations ({} cycles, {:?}); IGD {:.5}",
        result.solutions.len(),
        result.evaluations,
        result.cycles,
        result.stop_reason,
        igd(&reference, &front),
    );
    if let (Some(best), Some(m)) = (result.solutions.first(), result.memberships.first()) {
        println!(
            "best compromise (fuzzy membership {m:.4}, eq. 11-12): x = ({:.4}, {:.4}), f = ({:.4}, {:.4})",
            best.x[0], best.x[1], best.objectives[0], best.objectives[1]
        );
    }
    // Six points across the front, from the smallest f1 to the smallest f2.
    let mut by_f1 = result.solutions.clone();
    by_f1.sort_by(|a, b| a.objectives[0].total_cmp(&b.objectives[0]));
    println!("        x0       x1       f1       f2");
    let last = by_f1.len().saturating_sub(1);
    for i in 0..6.min(by_f1.len()) {
        let s = &by_f1[i * last / 5];
        println!(
            "  {:>8.4} {:>8.4} {:>8.4} {:>8.4}",
            s.x[0], s.x[1], s.objectives[0], s.objectives[1]
        );
    }
    Ok(())
}

// `cargo test` runs this (the example is declared with `test = true` in Cargo.toml).
#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_the_true_front() {
        let result = run(1, None).unwrap();
        assert!(result.evaluations <= 20_000);
        assert!(result.solutions.len() >= 20);
        for s in &result.solutions {
            assert!(s.x[0] + s.x[1] >= 0.5, "{:?} violates the constraint", s.x);
        }
        let front = result.objectives();
        let igd = igd(&true_front(500), &front);
        assert!(igd < 0.05, "IGD {igd}");
    }

    #[test]
    fn a_run_is_a_pure_function_of_the_seed() {
        assert_eq!(run(3, None).unwrap(), run(3, None).unwrap());
    }
}
