//! `pyimoabc.reference`: the exact reference Pareto front of a start–goal pair.

use crate::arrays;
use crate::errors::no_panic;
use crate::map::Map;
use numpy::ndarray::Array2;
use numpy::IntoPyArray;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// The exact reference front: for `levels` clearance levels from 0 to the largest
/// clearance any route can have, the shortest route with at least that clearance, reduced
/// to the non-dominated (length, clearance) pairs (the yardstick of `imoabc reference`;
/// the planner never calls it).
///
/// Returns a dict: `"front"`, an (m, 2) float64 array of (length, clearance) by increasing
/// length; `"routes"`, a list of m (k, 2) arrays of waypoints; `"start"`, `"goal"`.
/// `start`/`goal` default to the map's bottom-left and top-right corners. The GIL is
/// released while computing.
///
/// Raises ValueError for a start or goal outside the map or inside an obstacle, start ==
/// goal, `levels < 1`, or when no collision-free route joins start and goal.
#[pyfunction]
#[pyo3(signature = (map, start = None, goal = None, levels = 40))]
pub fn reference<'py>(
    py: Python<'py>,
    map: PyRef<'_, Map>,
    start: Option<&Bound<'py, PyAny>>,
    goal: Option<&Bound<'py, PyAny>>,
    levels: i64,
) -> PyResult<Bound<'py, PyDict>> {
    let (default_start, default_goal) = map.inner.default_endpoints();
    let start = match start.filter(|s| !s.is_none()) {
        Some(s) => arrays::point(s, "start")?,
        None => default_start,
    };
    let goal = match goal.filter(|g| !g.is_none()) {
        Some(g) => arrays::point(g, "goal")?,
        None => default_goal,
    };
    let levels = arrays::count("levels", levels)?;
    let inner = map.inner.clone();
    let front = py.detach(|| {
        no_panic(|| {
            imoabc::reference::reference_front(&inner, start, goal, levels)
                .map_err(|e| PyValueError::new_err(e.to_string()))
        })
    })?;
    let out = PyDict::new(py);
    let mut pairs = Array2::<f64>::zeros((front.points.len(), 2));
    for (i, p) in front.points.iter().enumerate() {
        pairs[[i, 0]] = p.length;
        pairs[[i, 1]] = p.clearance;
    }
    out.set_item("front", pairs.into_pyarray(py))?;
    let routes = PyList::empty(py);
    for p in &front.points {
        routes.append(arrays::matrix(&p.waypoints, 2).into_pyarray(py))?;
    }
    out.set_item("routes", routes)?;
    out.set_item("start", start.to_vec())?;
    out.set_item("goal", goal.to_vec())?;
    Ok(out)
}
