//! Single-objective benchmark functions: Sphere, Rastrigin and Rosenbrock.
//!
//! All three have the known optimum value `0`; [`TestProblem::pareto_front`] returns
//! that one objective vector `[0.0]`.

use super::{invalid_call, TestProblem};
use crate::error::{Error, Result};
use crate::problem::Problem;
use std::f64::consts::PI;

fn check_dimension(name: &str, dimension: usize, minimum: usize) -> Result<()> {
    if dimension < minimum {
        return Err(Error::InvalidProblem(format!(
            "{name} needs at least {minimum} variable{}, got {dimension}",
            if minimum == 1 { "" } else { "s" }
        )));
    }
    Ok(())
}

macro_rules! single_objective_common {
    ($ty:ident, $name:literal, min_dimension: $min:expr, bounds: ($lo:expr, $hi:expr)) => {
        impl $ty {
            /// The box bound of every variable.
            pub const BOUNDS: (f64, f64) = ($lo, $hi);

            const MIN_DIMENSION: usize = $min;

            /// The function in `dimension` variables.
            ///
            /// # Errors
            /// [`Error::InvalidProblem`] when `dimension` is below the minimum
            /// (1 for Sphere and Rastrigin, 2 for Rosenbrock).
            pub fn new(dimension: usize) -> Result<$ty> {
                check_dimension($name, dimension, Self::MIN_DIMENSION)?;
                Ok($ty { dimension })
            }
        }

        impl TestProblem for $ty {
            fn name(&self) -> String {
                $name.to_string()
            }

            /// The known optimum objective vector `[0.0]` (one point, whatever `n`;
            /// none when `n = 0`).
            fn pareto_front(&self, n: usize) -> Vec<Vec<f64>> {
                if n == 0 {
                    Vec::new()
                } else {
                    vec![vec![0.0]]
                }
            }
        }
    };
}

macro_rules! problem_impl {
    ($ty:ident, |$x:ident| $body:expr) => {
        impl Problem for $ty {
            fn dimension(&self) -> usize {
                self.dimension
            }
            fn n_objectives(&self) -> usize {
                1
            }
            fn bounds(&self) -> Vec<(f64, f64)> {
                vec![Self::BOUNDS; self.dimension]
            }
            fn evaluate(&self, $x: &[f64], objectives: &mut [f64]) -> f64 {
                if $x.len() != self.dimension || objectives.len() != 1 {
                    return invalid_call(objectives);
                }
                objectives[0] = $body;
                0.0
            }
        }
    };
}

/// The sphere function `f(x) = Σ x_i²` on `[−5.12, 5.12]ⁿ`; minimum `0` at `x = 0`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Sphere {
    dimension: usize,
}

single_objective_common!(Sphere, "sphere", min_dimension: 1, bounds: (-5.12, 5.12));
problem_impl!(Sphere, |x| x.iter().map(|v| v * v).sum());

/// The Rastrigin function `f(x) = 10n + Σ (x_i² − 10 cos(2π x_i))` on `[−5.12, 5.12]ⁿ`;
/// minimum `0` at `x = 0`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rastrigin {
    dimension: usize,
}

single_objective_common!(Rastrigin, "rastrigin", min_dimension: 1, bounds: (-5.12, 5.12));
problem_impl!(Rastrigin, |x| {
    10.0 * x.len() as f64
        + x.iter()
            .map(|v| v * v - 10.0 * (2.0 * PI * v).cos())
            .sum::<f64>()
});

/// The Rosenbrock function `f(x) = Σ_{i<n} 100 (x_{i+1} − x_i²)² + (1 − x_i)²` on
/// `[−5, 10]ⁿ` (the common bounds of e.g. Surjanovic & Bingham's library; the other
/// classic choice, De Jong's `[−2.048, 2.048]`, also contains the optimum); minimum `0`
/// at `x = (1, …, 1)`. Needs at least 2 variables.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rosenbrock {
    dimension: usize,
}

single_objective_common!(Rosenbrock, "rosenbrock", min_dimension: 2, bounds: (-5.0, 10.0));
problem_impl!(Rosenbrock, |x| {
    x.windows(2)
        .map(|w| {
            let a = w[1] - w[0] * w[0];
            let b = 1.0 - w[0];
            100.0 * a * a + b * b
        })
        .sum()
});
