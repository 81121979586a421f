//! The route-set JSON: one plan's routes with what they were planned on, the one schema
//! that `imoabc plan --json` and Python's `PlanResult.to_json()` both write.
//!
//! The schema is `docs/route-set.schema.json` (JSON Schema, draft 2020-12) in the
//! repository; `tests/docs_promises.rs` and the Python tests check both writers against it.
//!
//! ```
//! use imoabc::algorithm::AlgorithmKind;
//! use imoabc::geometry::ObstacleMap;
//! use imoabc::planner::Planner;
//! use imoabc::route_set::RouteSet;
//! let map = ObstacleMap::from_mask(20, 20, &vec![false; 400], 1.0, [0.0, 0.0]).unwrap();
//! let result = Planner::new(&map).iterations(5).colony(10).seed(1).plan().unwrap();
//! let set = RouteSet::new("empty 20 x 20", &map, [0.0, 0.0], [20.0, 20.0],
//!                         AlgorithmKind::Imoabc, 1, &result, false);
//! let json: serde_json::Value = serde_json::from_str(&set.to_json()).unwrap();
//! assert_eq!(json["algorithm"], "imoabc");
//! assert!(json.get("history").is_none());
//! assert_eq!(RouteSet::from_json(&set.to_json()).unwrap(), set);
//! // A misspelt key is refused, by name.
//! let typo = set.to_json().replacen("\"routes\"", "\"route\"", 1);
//! let e = RouteSet::from_json(&typo).unwrap_err().to_string();
//! assert!(e.contains("unknown field `route`"), "{e}");
//! ```

use crate::algorithm::AlgorithmKind;
use crate::planner::{HistoryPoint, PlanResult, Route};
use imoabc_core::StopReason;
use imoabc_geometry::ObstacleMap;
use serde::{Deserialize, Serialize};

/// One plan's routes and what they were planned on (world coordinates throughout).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RouteSet {
    /// The map: its path, or how it was made ("bundled map 1", "array", "polygons", ...).
    pub map: String,
    /// Width of the map box, world units.
    pub width: f64,
    /// Height of the map box, world units.
    pub height: f64,
    /// The start point.
    pub start: [f64; 2],
    /// The goal point.
    pub goal: [f64; 2],
    /// The optimizer's name ([`AlgorithmKind::name`]).
    pub algorithm: String,
    /// The seed of the run.
    pub seed: u64,
    /// The objectives the routes were optimised for, in order ("length", "safety",
    /// "smoothness").
    pub objectives: Vec<String>,
    /// The minimum turn radius the routes were filleted with (0: none; then routes carry
    /// no `fillet`).
    pub min_turn_radius: f64,
    /// Objective evaluations spent.
    pub evaluations: u64,
    /// Cycles (iterations) completed.
    pub cycles: usize,
    /// Why the run stopped.
    pub stop_reason: StopReason,
    /// The feasible Pareto routes, best fuzzy membership first.
    pub routes: Vec<Route>,
    /// Optional: the archive's best length and safety after every cycle (Python writes it,
    /// the CLI does not).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub history: Option<Vec<HistoryPoint>>,
}

impl RouteSet {
    /// The route set of `result`, planned on `map` (named `name`) from `start` to `goal`
    /// with `algorithm` and `seed`; with the per-cycle history when `history` is true.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        name: &str,
        map: &ObstacleMap,
        start: [f64; 2],
        goal: [f64; 2],
        algorithm: AlgorithmKind,
        seed: u64,
        result: &PlanResult,
        history: bool,
    ) -> Self {
        Self {
            map: name.to_string(),
            width: map.width(),
            height: map.height(),
            start,
            goal,
            algorithm: algorithm.name().to_string(),
            seed,
            objectives: result.objectives.clone(),
            min_turn_radius: result.min_turn_radius,
            evaluations: result.evaluations,
            cycles: result.cycles,
            stop_reason: result.stop_reason,
            routes: result.routes.clone(),
            history: history.then(|| result.history.clone()),
        }
    }

    /// The default start and goal of a map (the `Planner`'s defaults):
    /// [`ObstacleMap::default_endpoints`].
    pub fn default_endpoints(map: &ObstacleMap) -> ([f64; 2], [f64; 2]) {
        map.default_endpoints()
    }

    /// Reads a route set back from its JSON. An unknown key (at any level) is an error
    /// naming it and the keys allowed, so that nothing under a misspelt key is lost.
    ///
    /// # Errors
    /// The parser's error: bad JSON, a missing or unknown field, a value of the wrong type.
    pub fn from_json(text: &str) -> Result<Self, serde_json::Error> {
        serde_json::from_str(text)
    }

    /// Pretty-printed JSON (non-finite numbers, such as an unbounded safety, become
    /// `null`).
    pub fn to_json(&self) -> String {
        // Serialising plain numbers, strings and vectors cannot fail.
        serde_json::to_string_pretty(self).unwrap_or_default()
    }
}
