//! A candidate solution: decision vector, objective values and constraint violation.

use serde::{Deserialize, Serialize};

/// One point of the search space with its evaluation.
///
/// All objectives are minimised. `violation >= 0`; `0` means feasible (ARCHITECTURE.md, "Core").
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Solution {
    /// The decision vector, inside the problem's box bounds.
    pub x: Vec<f64>,
    /// The objective values (minimised).
    pub objectives: Vec<f64>,
    /// The total constraint violation (`0` = feasible).
    pub violation: f64,
}

impl Solution {
    /// A not-yet-evaluated solution at `x` with room for `n_objectives` values
    /// (objectives are `+inf` and the violation is `+inf` until evaluated).
    pub fn unevaluated(x: Vec<f64>, n_objectives: usize) -> Self {
        Self {
            x,
            objectives: vec![f64::INFINITY; n_objectives],
            violation: f64::INFINITY,
        }
    }

    /// `true` when the solution satisfies every constraint.
    pub fn is_feasible(&self) -> bool {
        self.violation <= 0.0
    }

    /// Copies `other` into `self` reusing the allocations (no allocation when the
    /// lengths already match).
    pub fn copy_from(&mut self, other: &Solution) {
        self.x.clone_from(&other.x);
        self.objectives.clone_from(&other.objectives);
        self.violation = other.violation;
    }
}
