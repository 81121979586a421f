//! The objectives and the cost map of `plan`, checked.

use crate::objective::{PyObjective, RouteObjective};
use imoabc::objectives::{Builtins, ObjectiveSet};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use std::sync::Arc;

/// Where a Python objective keeps its first failure.
pub(super) type Failure = Arc<std::sync::Mutex<Option<PyErr>>>;

/// `objectives=`: a comma-separated string, or a sequence of names and `RouteObjective`s;
/// with the failure slots of the Python objectives.
pub(super) fn objectives_of(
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
pub(super) fn with_cost_obstacles(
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
