//! Not part of the stable API: the paper's experiments and the oracles that tests, benches
//! and the CLI's `reproduce` share; may change in any release.
//!
//! [`experiments`] runs the paper's experiments (§4.1 test problems, §4.2 paths) and the
//! project's own (smoothed routes, cost maps), with the statistics their tables report.

pub mod experiments;
