//! The multi-objective path planner: a builder over a map that returns ranked,
//! collision-free routes (ARCHITECTURE.md, "The planner").
//!
//! ```
//! use imoabc::planner::Planner;
//! use imoabc::geometry::ObstacleMap;
//! let map = ObstacleMap::from_mask(20, 20, &vec![false; 400], 1.0, [0.0, 0.0]).unwrap();
//! let result = Planner::new(&map).start([0.0, 0.0]).goal([20.0, 20.0]).iterations(20).seed(1).plan().unwrap();
//! let best = &result.routes[0];
//! assert!(best.length < 20.0 * 2f64.sqrt() * 1.01);
//! ```

mod builder;
mod cost_guides;
mod encoding;
mod finish;
pub mod guides;
pub mod polish;
pub mod polyline;
mod preset;
mod problem;
mod result;
pub mod rounds;
pub(crate) mod segment_cache;
pub mod smooth;
mod stall;
#[cfg(test)]
mod test_maps;
#[cfg(test)]
mod tests;
mod weighted_polish;

pub use builder::{default_reading, Planner, DEFAULT_WAYPOINTS, GUIDE_LEVELS, MAX_WAYPOINTS};
pub use encoding::{Decoder, Encoding};
pub use finish::FILL_ROUTES;
pub use guides::{find_guides, Guide, Guides};
pub use preset::{default_patience, Preset, DEFAULT_PATIENCE, PATIENCE_GAIN};
pub use problem::{PathProblem, PINCH_VIOLATION};
pub use result::{HistoryPoint, PlanError, PlanResult, Progress, Route};
pub use smooth::{turning, Arc, FilletedPath};
