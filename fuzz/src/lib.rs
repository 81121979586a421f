//! The bodies of the fuzz targets, shared with the regression tests that replay every file
//! under `fuzz/regressions/TARGET/` (`crates/geometry/tests/fuzz_regressions.rs` and
//! `tests/fuzz_regressions.rs` include these files by path).

pub mod geometry_inputs;
pub mod planner_input;
