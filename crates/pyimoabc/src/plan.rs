//! `pyimoabc.plan`: the multi-objective path planner, and its result types.

use crate::arrays::{self, count};
use crate::costmap::CostMap;
use crate::errors::{no_panic, plan_error};
use crate::map::Map;
use crate::objective::{PyObjective, RouteObjective};
use crate::run::{cancelled, interruptible};
use imoabc::algorithm::AlgorithmKind;
use imoabc::objectives::{Builtins, ObjectiveSet};
use imoabc::planner::{self, Encoding, Planner, Preset};
use imoabc::route_set::RouteSet;
use numpy::ndarray::Array1;
use numpy::{IntoPyArray, PyArray2};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};
use std::ops::ControlFlow;
use std::sync::Arc;

/// One route of a plan: start, the intermediate waypoints and goal.
#[pyclass(module = "pyimoabc._pyimoabc", name = "Route", frozen)]
#[derive(Clone)]
pub struct Route {
    inner: planner::Route,
}

#[pymethods]
impl Route {
    /// 1-based rank by fuzzy membership (1 = best compromise).
    #[getter]
    fn rank(&self) -> usize {
        self.inner.rank
    }

    /// Start, the intermediate waypoints and goal as an (n, 2) float64 array (world units).
    #[getter]
    fn waypoints<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        arrays::matrix(&self.inner.waypoints, 2).into_pyarray(py)
    }

    /// Length of the route (paper eq. 8).
    #[getter]
    fn length(&self) -> f64 {
        self.inner.length
    }

    /// Safety: the clearance of the whole route (every segment) from the obstacles,
    /// capped at `safe_distance` when one was given (eq. 6-7).
    #[getter]
    fn safety(&self) -> f64 {
        self.inner.safety
    }

    /// Smoothness: the total turning of the route in radians (the sum of the absolute
    /// heading changes at its interior waypoints; 0 for a straight line).
    #[getter]
    fn smoothness(&self) -> f64 {
        self.inner.smoothness
    }

    /// The value of each of the plan's objectives by name (a dict of floats, each in its
    /// own direction: safety as a clearance).
    #[getter]
    fn objectives<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (name, value) in &self.inner.objectives {
            d.set_item(name, value)?;
        }
        Ok(d)
    }

    /// Fuzzy membership (eq. 11-12) over the plan's objectives; a result's memberships sum
    /// to 1.
    #[getter]
    fn membership(&self) -> f64 {
        self.inner.membership
    }

    /// With `min_turn_radius > 0`: the curvature-bounded path as a dict, "arcs" (a list of
    /// dicts with "centre", "radius", "start_angle", "end_angle"), "polyline" (an (n, 2)
    /// float64 array sampling the path densely), "length" and "tolerance"; else None.
    #[getter]
    fn fillet<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let Some(f) = &self.inner.fillet else {
            return Ok(None);
        };
        let d = PyDict::new(py);
        let arcs = PyList::empty(py);
        for a in &f.arcs {
            let arc = PyDict::new(py);
            arc.set_item("centre", a.centre.to_vec())?;
            arc.set_item("radius", a.radius)?;
            arc.set_item("start_angle", a.start_angle)?;
            arc.set_item("end_angle", a.end_angle)?;
            arcs.append(arc)?;
        }
        d.set_item("arcs", arcs)?;
        d.set_item("polyline", arrays::matrix(&f.polyline, 2).into_pyarray(py))?;
        d.set_item("length", f.length)?;
        d.set_item("tolerance", f.tolerance)?;
        Ok(Some(d))
    }

    /// The route as a dict (rank, waypoints as a list of [x, y], length, safety,
    /// smoothness, objectives (a dict by name), membership, and fillet when there is one),
    /// the shape of one route in the CLI's JSON.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("rank", self.inner.rank)?;
        d.set_item(
            "waypoints",
            self.inner
                .waypoints
                .iter()
                .map(|p| p.to_vec())
                .collect::<Vec<_>>(),
        )?;
        d.set_item("length", self.inner.length)?;
        d.set_item("safety", self.inner.safety)?;
        d.set_item("smoothness", self.inner.smoothness)?;
        d.set_item("objectives", self.objectives(py)?)?;
        d.set_item("membership", self.inner.membership)?;
        if let Some(f) = &self.inner.fillet {
            // The JSON's shape: plain lists, as serde writes them.
            let json = serde_json::to_string(f).unwrap_or_default();
            let value = py.import("json")?.call_method1("loads", (json,))?;
            d.set_item("fillet", value)?;
        }
        Ok(d)
    }

    fn __repr__(&self) -> String {
        format!(
            "Route(rank={}, length={:.4}, safety={:.4}, smoothness={:.4}, membership={:.4}, {} points)",
            self.inner.rank,
            self.inner.length,
            self.inner.safety,
            self.inner.smoothness,
            self.inner.membership,
            self.inner.waypoints.len()
        )
    }
}

/// What `plan` returns: the feasible Pareto routes ordered by membership (best first),
/// empty when no feasible route was found.
#[pyclass(module = "pyimoabc._pyimoabc", name = "PlanResult", frozen)]
pub struct PlanResult {
    inner: planner::PlanResult,
    /// What `to_json()` writes beside the routes: map name and size, start, goal,
    /// algorithm, seed (the route-set schema, `docs/route-set.schema.json`).
    meta: Meta,
}

/// The plan's inputs that the route-set JSON records.
struct Meta {
    map: Arc<imoabc_geometry::ObstacleMap>,
    source: String,
    start: [f64; 2],
    goal: [f64; 2],
    algorithm: AlgorithmKind,
    seed: u64,
}

fn route(r: &planner::Route) -> Route {
    Route { inner: r.clone() }
}

#[pymethods]
impl PlanResult {
    /// The routes, best compromise first (a list of Route).
    #[getter]
    fn routes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        PyList::new(py, self.inner.routes.iter().map(route))
    }

    /// The best-membership route, or None when no feasible route was found.
    #[getter]
    fn best(&self) -> Option<Route> {
        self.inner.best().map(route)
    }

    /// The Pareto front in route order: an (m, k) float64 array of the k objectives'
    /// values in the order of `objectives`, each in its own direction (e.g. (length,
    /// safety)).
    #[getter]
    fn front<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        arrays::matrix(self.inner.values(), self.inner.objectives.len()).into_pyarray(py)
    }

    /// The objectives the routes were optimised for, e.g. ("length", "safety").
    #[getter]
    fn objectives<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        PyTuple::new(py, &self.inner.objectives)
    }

    /// The minimum turn radius the routes were filleted with (0: none).
    #[getter]
    fn min_turn_radius(&self) -> f64 {
        self.inner.min_turn_radius
    }

    /// Objective evaluations spent.
    #[getter]
    fn evaluations(&self) -> u64 {
        self.inner.evaluations
    }

    /// Cycles (iterations) completed.
    #[getter]
    fn cycles(&self) -> usize {
        self.inner.cycles
    }

    /// Why the run stopped: "cycles", "evaluations" or "observer" (a progress callback
    /// asked to stop).
    #[getter]
    fn stop_reason(&self) -> String {
        stop_reason(self.inner.stop_reason)
    }

    /// One entry per cycle (0 = after initialisation) as a dict of 1-D arrays: "cycle",
    /// "evaluations" (int64), "best_length", "best_safety" (float64, NaN while no feasible
    /// route was known).
    #[getter]
    fn history<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let h = &self.inner.history;
        let d = PyDict::new(py);
        d.set_item(
            "cycle",
            Array1::from_iter(h.iter().map(|p| p.cycle as i64)).into_pyarray(py),
        )?;
        d.set_item(
            "evaluations",
            Array1::from_iter(h.iter().map(|p| p.evaluations as i64)).into_pyarray(py),
        )?;
        let opt = |v: Option<f64>| v.unwrap_or(f64::NAN);
        d.set_item(
            "best_length",
            Array1::from_iter(h.iter().map(|p| opt(p.best_length))).into_pyarray(py),
        )?;
        d.set_item(
            "best_safety",
            Array1::from_iter(h.iter().map(|p| opt(p.best_safety))).into_pyarray(py),
        )?;
        Ok(d)
    }

    /// The whole result as route-set JSON text, the schema `imoabc plan --json` writes
    /// (`docs/route-set.schema.json`): map (its path, or "array", "polygons", "json"),
    /// width, height, start, goal, algorithm, seed, evaluations, cycles, stop_reason and
    /// routes, plus the optional per-cycle `history`.
    fn to_json(&self) -> String {
        let m = &self.meta;
        RouteSet::new(
            &m.source,
            &m.map,
            m.start,
            m.goal,
            m.algorithm,
            m.seed,
            &self.inner,
            true,
        )
        .to_json()
    }

    fn __len__(&self) -> usize {
        self.inner.routes.len()
    }

    fn __repr__(&self) -> String {
        let best = self.inner.best().map_or("none".to_string(), |r| {
            format!("length {:.4}, safety {:.4}", r.length, r.safety)
        });
        format!(
            "PlanResult({} routes, best: {best}, {} evaluations, {} cycles)",
            self.inner.routes.len(),
            self.inner.evaluations,
            self.inner.cycles
        )
    }
}

pub fn stop_reason(r: imoabc_core::StopReason) -> String {
    match r {
        imoabc_core::StopReason::Cycles => "cycles",
        imoabc_core::StopReason::Evaluations => "evaluations",
        imoabc_core::StopReason::Observer => "observer",
    }
    .to_string()
}

/// The progress of a plan, shown to a `progress` callback after every cycle.
#[pyclass(module = "pyimoabc._pyimoabc", name = "Progress", frozen)]
pub struct Progress {
    /// Cycles done (0 = after initialisation).
    #[pyo3(get)]
    cycle: usize,
    /// Cycles requested.
    #[pyo3(get)]
    cycles: usize,
    /// Evaluations spent so far.
    #[pyo3(get)]
    evaluations: u64,
    /// Shortest feasible length in the archive (None while nothing feasible is known).
    #[pyo3(get)]
    best_length: Option<f64>,
    /// Largest feasible safety in the archive (None while nothing feasible is known).
    #[pyo3(get)]
    best_safety: Option<f64>,
}

#[pymethods]
impl Progress {
    fn __repr__(&self) -> String {
        format!(
            "Progress(cycle={}/{}, evaluations={}, best_length={:?}, best_safety={:?})",
            self.cycle, self.cycles, self.evaluations, self.best_length, self.best_safety
        )
    }
}

/// What `progress=` asks for.
enum Report {
    None,
    Bar,
    Callback(Py<PyAny>),
}

fn report_of(progress: &Bound<'_, PyAny>) -> PyResult<Report> {
    if progress.is_none() {
        return Ok(Report::None);
    }
    if progress.is_callable() {
        return Ok(Report::Callback(progress.clone().unbind()));
    }
    match progress.extract::<bool>() {
        Ok(true) => Ok(Report::Bar),
        Ok(false) => Ok(Report::None),
        Err(_) => Err(PyValueError::new_err(format!(
            "progress must be a bool or a callable taking a Progress, got {progress}"
        ))),
    }
}

/// Shows one cycle: a stderr bar line or the user's callback. Returns Break when the
/// callback returned False or raised (the exception is kept in `failure`).
fn show(
    py: Python<'_>,
    report: &Report,
    p: &planner::Progress,
    failure: &mut Option<PyErr>,
) -> ControlFlow<()> {
    let outcome: PyResult<bool> = (|| match report {
        Report::None => Ok(true),
        Report::Bar => {
            let best = p
                .history
                .best_length
                .map_or("-".to_string(), |l| format!("{l:.3}"));
            let end = if p.cycle >= p.cycles { "\n" } else { "" };
            let line = format!(
                "\rimoabc: cycle {}/{}  best length {best}{end}",
                p.cycle, p.cycles
            );
            let stderr = py.import("sys")?.getattr("stderr")?;
            stderr.call_method1("write", (line,))?;
            stderr.call_method0("flush")?;
            Ok(true)
        }
        Report::Callback(f) => {
            let arg = Progress {
                cycle: p.cycle,
                cycles: p.cycles,
                evaluations: p.history.evaluations,
                best_length: p.history.best_length,
                best_safety: p.history.best_safety,
            };
            let r = f.bind(py).call1((arg,))?;
            // Returning False (not None) stops the run.
            Ok(!r.is_instance_of::<pyo3::types::PyBool>() || r.extract::<bool>()?)
        }
    })();
    match outcome {
        Ok(true) => ControlFlow::Continue(()),
        Ok(false) => ControlFlow::Break(()),
        Err(e) => {
            *failure = Some(e);
            ControlFlow::Break(())
        }
    }
}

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

/// Where a Python objective keeps its first failure.
type Failure = Arc<std::sync::Mutex<Option<PyErr>>>;

/// `objectives=`: a comma-separated string, or a sequence of names and `RouteObjective`s;
/// with the failure slots of the Python objectives.
fn objectives_of(
    py: Python<'_>,
    o: &Bound<'_, PyAny>,
    cost_map: Option<Arc<imoabc::geometry::CostMap>>,
) -> PyResult<(ObjectiveSet, Vec<Failure>)> {
    let builtins = Builtins { cost_map };
    let value_error = |e: imoabc::objectives::ObjectiveError| PyValueError::new_err(e.to_string());
    if let Ok(s) = o.extract::<String>() {
        return Ok((
            ObjectiveSet::parse(&s, &builtins).map_err(value_error)?,
            Vec::new(),
        ));
    }
    let entries: Vec<Bound<'_, PyAny>> =
        o.try_iter()
            .and_then(|it| it.collect::<PyResult<Vec<_>>>())
            .map_err(|_| {
                PyTypeError::new_err(format!(
                "objectives must be a string or a sequence of names and RouteObjectives, got {}",
                o.get_type().name().map_or_else(|_| "?".into(), |n| n.to_string())
            ))
            })?;
    let mut items: Vec<Arc<dyn imoabc::objectives::RouteObjective>> = Vec::new();
    let mut failures = Vec::new();
    for entry in &entries {
        if let Ok(name) = entry.extract::<String>() {
            items.push(builtins.get(&name).map_err(value_error)?);
        } else if let Ok(user) = entry.cast::<RouteObjective>() {
            let objective = PyObjective::new(py, user.get());
            failures.push(objective.failure());
            items.push(Arc::new(objective));
        } else {
            return Err(PyTypeError::new_err(format!(
                "an objective is a name or a RouteObjective, got {}",
                entry.repr()?
            )));
        }
    }
    Ok((ObjectiveSet::new(items).map_err(value_error)?, failures))
}

/// The map's obstacles and the cost map's cells of cost 253 or more.
fn with_cost_obstacles(
    map: &imoabc_geometry::ObstacleMap,
    costs: &imoabc::geometry::CostMap,
) -> PyResult<imoabc_geometry::ObstacleMap> {
    let grid = map.occupancy().ok_or_else(|| {
        PyValueError::new_err("costmap= needs a raster map (image, ROS or Moving AI)")
    })?;
    imoabc_geometry::ObstacleMap::with_cost_map_obstacles(grid, costs).ok_or_else(|| {
        PyValueError::new_err(format!(
            "the cost map is {} x {} cells, the map {} x {}: they must be the same size",
            costs.width(),
            costs.height(),
            grid.width(),
            grid.height()
        ))
    })
}
