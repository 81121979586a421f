//! Not part of the stable API: the paper's experiments and the oracles that tests, benches
//! and the CLI's `reproduce` share; may change in any release.
//!
//! [`experiments`] runs the paper's experiments (§4.1 test problems, §4.2 paths) and the
//! project's own (smoothed routes, cost maps), with the statistics their tables report;
//! [`ROUTE_SET_SCHEMA_PATH`] is where the tests find the schema the route-set JSON obeys.

pub mod experiments;

/// Where the schema of [`RouteSet`](crate::route_set::RouteSet) lives, relative to the
/// repository root (it is not part of the published crate).
pub const ROUTE_SET_SCHEMA_PATH: &str = "docs/route-set.schema.json";
