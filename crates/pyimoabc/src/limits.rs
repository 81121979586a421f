//! `limits()` and `set_limits(...)`: the process-wide size limits that loaders and runs
//! check before they allocate (see `imoabc_geometry::limits` and
//! `imoabc_core::max_population_values`), readable and overridable from Python.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The size limits in force, as a dict: `max_cells`, `max_polygons`,
/// `max_polygon_vertices`, `max_population_values`.
#[pyfunction]
pub fn limits(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let geometry = imoabc_geometry::limits();
    let out = PyDict::new(py);
    out.set_item("max_cells", geometry.max_cells)?;
    out.set_item("max_polygons", geometry.max_polygons)?;
    out.set_item("max_polygon_vertices", geometry.max_polygon_vertices)?;
    out.set_item(
        "max_population_values",
        imoabc_core::max_population_values(),
    )?;
    Ok(out)
}

/// Changes the size limits for the whole process; the ones not given stay. Each must be a
/// positive integer; on a bad value nothing changes.
#[pyfunction]
#[pyo3(signature = (*, max_cells=None, max_polygons=None, max_polygon_vertices=None, max_population_values=None))]
pub fn set_limits(
    max_cells: Option<i64>,
    max_polygons: Option<i64>,
    max_polygon_vertices: Option<i64>,
    max_population_values: Option<i64>,
) -> PyResult<()> {
    let positive = |name: &str, v: Option<i64>| match v {
        None => Ok(None),
        Some(n) if n > 0 => Ok(Some(n as usize)),
        Some(n) => Err(PyValueError::new_err(format!(
            "{name} must be a positive integer, got {n}"
        ))),
    };
    let max_cells = positive("max_cells", max_cells)?;
    let max_polygons = positive("max_polygons", max_polygons)?;
    let max_polygon_vertices = positive("max_polygon_vertices", max_polygon_vertices)?;
    let max_population_values = positive("max_population_values", max_population_values)?;
    let current = imoabc_geometry::limits();
    imoabc_geometry::limits::set(imoabc_geometry::Limits {
        max_cells: max_cells.unwrap_or(current.max_cells),
        max_polygons: max_polygons.unwrap_or(current.max_polygons),
        max_polygon_vertices: max_polygon_vertices.unwrap_or(current.max_polygon_vertices),
    });
    if let Some(n) = max_population_values {
        imoabc_core::set_max_population_values(n);
    }
    Ok(())
}
