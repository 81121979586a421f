//! The problem trait every optimizer is generic over.

use crate::error::{Error, ProblemError, Result};
use crate::solution::Solution;
use rayon::prelude::*;

/// A box-constrained, possibly constrained, multi-objective minimisation problem.
///
/// Evaluation takes `&self` and the trait requires `Sync`, so a colony is evaluated in
/// parallel with rayon (ARCHITECTURE.md, "Core"). Implementations should not allocate in
/// [`Problem::evaluate`]: it is the hot path.
pub trait Problem: Sync {
    /// Number of decision variables.
    fn dimension(&self) -> usize;

    /// Number of objectives (all minimised).
    fn n_objectives(&self) -> usize;

    /// Box bounds `(lower, upper)` of every decision variable, `dimension()` long.
    fn bounds(&self) -> Vec<(f64, f64)>;

    /// Writes the objective values of `x` into `objectives` (`n_objectives()` long) and
    /// returns the total constraint violation (`>= 0`, `0` = feasible).
    fn evaluate(&self, x: &[f64], objectives: &mut [f64]) -> f64;

    /// Decision vectors the initial population should start from (a problem-specific
    /// "sampling", e.g. known good routes), in order; the rest of the population is drawn
    /// uniformly (paper eq. 1). Vectors of the wrong length are ignored and coordinates
    /// are clamped to the bounds. Default: none.
    fn initial_solutions(&self) -> Vec<Vec<f64>> {
        Vec::new()
    }

    /// Evaluates a whole batch in place. The default evaluates the members in parallel
    /// with rayon when `parallel` is set, sequentially otherwise; either way every member
    /// is written only by its own evaluation, so the result does not depend on the number
    /// of threads. Override it to evaluate a batch at once (for example a vectorised
    /// Python objective) or to report failures.
    fn evaluate_batch(
        &self,
        batch: &mut [Solution],
        parallel: bool,
    ) -> std::result::Result<(), ProblemError> {
        let one = |s: &mut Solution| {
            s.violation = self.evaluate(&s.x, &mut s.objectives);
        };
        if parallel && batch.len() > 1 {
            batch.par_iter_mut().for_each(one);
        } else {
            batch.iter_mut().for_each(one);
        }
        Ok(())
    }
}

/// Checks that a problem is well formed: a positive dimension and number of objectives,
/// `dimension()` finite bounds with `lower <= upper`. Returns the bounds.
pub fn validated_bounds<P: Problem + ?Sized>(problem: &P) -> Result<Vec<(f64, f64)>> {
    let dimension = problem.dimension();
    if dimension == 0 {
        return Err(Error::InvalidProblem("the dimension is zero".into()));
    }
    if problem.n_objectives() == 0 {
        return Err(Error::InvalidProblem("the problem has no objective".into()));
    }
    let bounds = problem.bounds();
    if bounds.len() != dimension {
        return Err(Error::InvalidProblem(format!(
            "{} bounds given for {dimension} variables",
            bounds.len()
        )));
    }
    for (j, &(lo, hi)) in bounds.iter().enumerate() {
        if !lo.is_finite() || !hi.is_finite() {
            return Err(Error::InvalidProblem(format!(
                "bound of variable {j} is not finite: [{lo}, {hi}]"
            )));
        }
        if lo > hi {
            return Err(Error::InvalidProblem(format!(
                "bound of variable {j} is inverted: [{lo}, {hi}]"
            )));
        }
    }
    Ok(bounds)
}

/// Implements [`Problem`] for pointers to a problem (`&P`, `Box<P>`) by calling the
/// pointee's methods; `initial_solutions` keeps its default.
macro_rules! forward_problem {
    ($($pointer:ty),+) => {$(
        impl<P: Problem + ?Sized> Problem for $pointer {
            fn dimension(&self) -> usize {
                (**self).dimension()
            }
            fn n_objectives(&self) -> usize {
                (**self).n_objectives()
            }
            fn bounds(&self) -> Vec<(f64, f64)> {
                (**self).bounds()
            }
            fn evaluate(&self, x: &[f64], objectives: &mut [f64]) -> f64 {
                (**self).evaluate(x, objectives)
            }
            fn evaluate_batch(
                &self,
                batch: &mut [Solution],
                parallel: bool,
            ) -> std::result::Result<(), ProblemError> {
                (**self).evaluate_batch(batch, parallel)
            }
        }
    )+};
}

forward_problem!(&P, Box<P>);
