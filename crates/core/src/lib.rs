//! # imoabc-core
//!
//! Bee-colony multi-objective optimizers, generic over a [`Problem`] trait:
//! ABC (Karaboga 2005), MOABC (paper §2.1) and IMOABC (paper §3.1), the Pareto toolkit
//! they share ([`pareto`]), CEC 2009 UF and ZDT test problems ([`problems`]) and quality
//! indicators ([`indicators`]).
//!
//! A run is a pure function of (problem, configuration, seed): random numbers are drawn
//! on the driver's thread, the colony is evaluated in parallel with rayon, and selection
//! is sequential, so the result is bit-identical for any number of threads.

#![warn(missing_docs)]

pub mod algorithms;
pub mod driver;
pub mod error;
pub mod indicators;
pub mod pareto;
pub mod problem;
pub mod problems;
mod rng;
pub mod solution;

pub use driver::{
    max_population_values, optimize, set_max_population_values, Algorithm, Context, CycleReport,
    Observer, OptimizationResult, RunOptions, StopReason, Termination, MAX_POPULATION_VALUES,
};
pub use error::{Error, ProblemError, Result};
pub use problem::Problem;
pub use solution::Solution;
