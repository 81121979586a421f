//! `pyimoabc.plan`: the multi-objective path planner, and its result types.
//!
//! The rooms: [`args`] (the objectives and the cost map, checked), [`progress`] (the
//! stderr line or the user's callback), [`result`] (`Route`, `PlanResult`); this file
//! runs the planner.

mod args;
mod progress;
mod result;

pub use progress::Progress;
pub use result::{PlanResult, Route};

use crate::arrays::{self, count};
use crate::costmap::CostMap;
use crate::errors::{no_panic, plan_error};
use crate::map::Map;
use crate::run::{cancelled, interruptible};
use args::{objectives_of, with_cost_obstacles};
use imoabc::algorithm::AlgorithmKind;
use imoabc::planner::{self, Encoding, Planner, Preset};
use imoabc::route_set::RouteSet;
use progress::{report_of, show, Report};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use result::Meta;
use std::ops::ControlFlow;
use std::sync::Arc;

/// Plans collision-free routes on `map` from `start` to `goal` with a bee colony and
/// returns the Pareto set of (length, safety) routes, ranked by fuzzy membership.
///
/// Defaults equal the Rust `Planner`'s: start at the map's bottom-left corner, goal at its
/// top-right corner, IMOABC with colony 100 for 200 iterations, the "guided" preset (at
/// least 6 waypoints), no safe-distance cap, seed 0 (`seed=None` means 0, not a random
/// seed; the `imoabc plan` CLI's default seed is 1), all cores (`threads=None`).
///
/// `algorithm` is one of `pyimoabc.ALGORITHMS`: "imoabc", "moabc", "abc" (length only, one
/// route), "nsga2", "mopso", "mogwo" or "mofa"; `preset` is "guided" (routes bend round guide paths, so they wind
/// through doors and round blocks) or "paper" (the paper's line encoding, 6 waypoints);
/// `encoding`, when given, overrides the preset's: "guided", "line" (lateral offsets
/// across start->goal) or "free" (x, y per waypoint). `patience` stops a run after that
/// many cycles without a gain of the archive's hypervolume (`None`: 10 for the guided
/// encoding, never for line and free; 0: never). `objectives` is ("length", "safety")
/// by default: 1 to 3 entries (a comma-separated string, or a sequence of names and
/// `RouteObjective`s) among the built-ins "length", "safety", "smoothness" (total
/// turning) and "cost" (the exact line integral of `costmap`), and objectives of your own
/// (`RouteObjective`). With `costmap` (a `CostMap` of the map's grid) its cells of cost 253
/// or more are obstacles too.
/// `min_turn_radius` > 0 fillets every corner with an arc of at least that radius and
/// keeps only routes whose filleted path is collision-free (their length and safety are
/// the path's; `Route.fillet` has the arcs). The same
/// seed gives the same routes for any thread count, and the same routes as the Rust API
/// and the CLI. `progress=True` draws a progress line on stderr; a callable is called
/// with a `Progress` after every cycle (from a worker thread, holding the GIL) and stops
/// the run by returning False. The GIL is released while planning; Ctrl-C stops the run
/// and raises KeyboardInterrupt.
///
/// Raises ValueError for a start or goal outside the map or inside an obstacle, and for
/// invalid settings.
#[pyfunction]
#[pyo3(signature = (
    map, start = None, goal = None, algorithm = "imoabc", colony = 100, iterations = 200,
    waypoints = 6, encoding = None, safe_distance = None, seed = None, threads = None,
    progress = None, preset = "guided", patience = None, objectives = None,
    min_turn_radius = 0.0, costmap = None
))]
#[pyo3(
    text_signature = "(map, start=None, goal=None, algorithm='imoabc', colony=100, iterations=200, \
                      waypoints=6, encoding=None, safe_distance=None, seed=None, threads=None, \
                      progress=False, preset='guided', patience=None, objectives=None, \
                      min_turn_radius=0.0, costmap=None)"
)]
#[allow(clippy::too_many_arguments)]
pub fn plan(
    py: Python<'_>,
    map: PyRef<'_, Map>,
    start: Option<&Bound<'_, PyAny>>,
    goal: Option<&Bound<'_, PyAny>>,
    algorithm: &str,
    colony: i64,
    iterations: i64,
    waypoints: i64,
    encoding: Option<&str>,
    safe_distance: Option<f64>,
    seed: Option<&Bound<'_, PyAny>>,
    threads: Option<i64>,
    progress: Option<&Bound<'_, PyAny>>,
    preset: &str,
    patience: Option<i64>,
    objectives: Option<&Bound<'_, PyAny>>,
    min_turn_radius: f64,
    costmap: Option<PyRef<'_, CostMap>>,
) -> PyResult<PlanResult> {
    let kind: AlgorithmKind = algorithm.parse().map_err(PyValueError::new_err)?;
    let cost_map = costmap.as_ref().map(|c| c.inner.clone());
    let (objectives, failures) = match objectives.filter(|o| !o.is_none()) {
        Some(o) => {
            let (set, failures) = objectives_of(py, o, cost_map.clone())?;
            (Some(set), failures)
        }
        None => (None, Vec::new()),
    };
    let preset: Preset = preset.parse().map_err(PyValueError::new_err)?;
    let encoding: Encoding = match encoding {
        Some(e) => e.parse().map_err(PyValueError::new_err)?,
        None => preset.encoding(),
    };
    let start = start
        .filter(|s| !s.is_none())
        .map(|s| arrays::point(s, "start"))
        .transpose()?;
    let goal = goal
        .filter(|g| !g.is_none())
        .map(|g| arrays::point(g, "goal"))
        .transpose()?;
    let patience = match patience {
        None => planner::default_patience(encoding),
        Some(0) => None,
        Some(n) => Some(count("patience", n)?),
    };
    let colony = count("colony", colony)?;
    let iterations = count("iterations", iterations)?;
    let waypoints = count("waypoints", waypoints)?;
    let threads = threads.map(|t| count("threads", t)).transpose()?;
    let seed = arrays::seed(seed)?;
    let report = match progress {
        Some(p) => report_of(p)?,
        None => Report::None,
    };
    let source = map.source.clone();
    let map = match &cost_map {
        None => map.inner.clone(),
        Some(costs) => Arc::new(with_cost_obstacles(&map.inner, costs)?),
    };
    let (default_start, default_goal) = RouteSet::default_endpoints(&map);
    let meta = Meta {
        map: map.clone(),
        source,
        start: start.unwrap_or(default_start),
        goal: goal.unwrap_or(default_goal),
        algorithm: kind,
        seed,
    };
    let result = interruptible(py, |cancel| {
        no_panic(|| {
            let mut failure: Option<PyErr> = None;
            let mut planner = Planner::new(&map)
                .algorithm(kind)
                .colony(colony)
                .iterations(iterations)
                .preset(preset)
                .waypoints(waypoints)
                .encoding(encoding)
                .patience(patience)
                .safe_distance(safe_distance)
                .min_turn_radius(min_turn_radius)
                .seed(seed)
                .threads(threads);
            if let Some(o) = objectives {
                planner = planner.objectives(o);
            }
            if let Some(s) = start {
                planner = planner.start(s);
            }
            if let Some(g) = goal {
                planner = planner.goal(g);
            }
            let report = &report;
            let failure_ref = &mut failure;
            let planned = planner
                .observer(move |p| {
                    if cancelled(cancel) {
                        return ControlFlow::Break(());
                    }
                    if matches!(report, Report::None) {
                        return ControlFlow::Continue(());
                    }
                    Python::attach(|py| show(py, report, p, failure_ref))
                })
                .plan();
            let raised = failures
                .iter()
                .find_map(|f| f.lock().unwrap_or_else(|e| e.into_inner()).take());
            match (failure, raised) {
                (Some(e), _) | (None, Some(e)) => Err(e),
                (None, None) => planned.map_err(plan_error),
            }
        })
    })??;
    Ok(PlanResult {
        inner: result,
        meta,
    })
}
