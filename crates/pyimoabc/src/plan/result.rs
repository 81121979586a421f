//! `Route` and `PlanResult`: a plan's routes, front and history as Python objects, and
//! its route-set JSON.

use crate::arrays;
use crate::run::stop_reason;
use imoabc::algorithm::AlgorithmKind;
use imoabc::planner;
use imoabc::route_set::RouteSet;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};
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
    pub(super) inner: planner::PlanResult,
    /// What `to_json()` writes beside the routes: map name and size, start, goal,
    /// algorithm, seed (the route-set schema, `docs/route-set.schema.json`).
    pub(super) meta: Meta,
}

/// The plan's inputs that the route-set JSON records.
pub(super) struct Meta {
    pub(super) map: Arc<imoabc_geometry::ObstacleMap>,
    pub(super) source: String,
    pub(super) start: [f64; 2],
    pub(super) goal: [f64; 2],
    pub(super) algorithm: AlgorithmKind,
    pub(super) seed: u64,
}

/// A Python `Route` of a planner route.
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
    /// "evaluations" (int64), and for each objective `name` of the plan "best_<name>"
    /// (float64: the best feasible value in the archive in the objective's own direction,
    /// NaN while no feasible route was known).
    #[getter]
    fn history<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let h = &self.inner.history;
        let d = arrays::columns(
            py,
            &[
                ("cycle", h.iter().map(|p| p.cycle as i64).collect()),
                (
                    "evaluations",
                    h.iter().map(|p| p.evaluations as i64).collect(),
                ),
            ],
            &[],
        )?;
        for name in &self.inner.objectives {
            let best: Vec<f64> = h
                .iter()
                .map(|p| p.best.get(name).copied().unwrap_or(f64::NAN))
                .collect();
            d.set_item(format!("best_{name}"), PyArray1::from_vec(py, best))?;
        }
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
