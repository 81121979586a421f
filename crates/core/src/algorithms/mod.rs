//! The optimizers: the bee colonies of the paper and the comparison algorithms.

pub mod operators;
