//! `CostMap` and `grid_front`: Nav2 cost maps and the exact (length, cost) front of their
//! 8-connected grid (the wrappers of `imoabc_geometry::CostMap` and
//! `imoabc::reference::grid_front`).

use std::path::PathBuf;
use std::sync::Arc;

use imoabc::geometry::{CostMap as RustCostMap, Inflation};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::arrays;
use crate::errors::{map_error, no_panic};
use crate::map::{polyline, Map};

/// A cost map in Nav2's convention: an 8-bit cost per cell of the map's grid (0 free,
/// 1-252 graded, 253 inscribed, 254 lethal, 255 unknown; 253 and above not traversable).
/// Build one with `CostMap.load(path)` (an 8-bit grey PGM or PNG whose pixel value is the
/// cost) or `CostMap.inflate(map, ...)` (Nav2's inflation layer of a raster map).
#[pyclass(module = "pyimoabc", frozen)]
pub struct CostMap {
    pub(crate) inner: Arc<RustCostMap>,
}

#[pymethods]
impl CostMap {
    /// Loads an 8-bit grey PGM or PNG whose pixel value is the cost, placed at
    /// `resolution` (default 1) and `origin` (default (0, 0)), or a ROS map_server YAML with
    /// `mode: raw` (which gives its own resolution and origin). Raises FileNotFoundError
    /// for a missing file and ValueError for a colour or 16-bit image or a YAML of another
    /// mode.
    #[staticmethod]
    #[pyo3(signature = (path, *, resolution = None, origin = None))]
    fn load(
        path: PathBuf,
        resolution: Option<f64>,
        origin: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let origin = origin
            .filter(|o| !o.is_none())
            .map(|o| arrays::point(o, "origin"))
            .transpose()?;
        let yaml = imoabc::geometry::map_kind(&path)
            .is_ok_and(|k| k == imoabc::geometry::MapKind::RosYaml);
        if yaml && (resolution.is_some() || origin.is_some()) {
            return Err(PyValueError::new_err(format!(
                "{}: a cost map YAML gives its own resolution and origin; do not pass them",
                path.display()
            )));
        }
        let loaded = RustCostMap::load(&path).map_err(map_error)?;
        let inner = if yaml {
            loaded
        } else {
            loaded
                .with_placement(resolution.unwrap_or(1.0), origin.unwrap_or([0.0, 0.0]))
                .map_err(map_error)?
        };
        Ok(Self {
            inner: Arc::new(inner),
        })
    }

    /// Nav2's inflation of a raster map (world units): lethal (254) in obstacles,
    /// inscribed (253) up to `robot_radius`, 252·exp(-k·(d - robot_radius)) rounded down up
    /// to `inflation_radius`, 0 beyond; `k` is `cost_scaling_factor`. Raises ValueError for
    /// a polygon map, negative or NaN parameters, or an inflation radius below the robot's.
    #[staticmethod]
    #[pyo3(signature = (map, *, robot_radius = 0.1, inflation_radius = 0.55, cost_scaling_factor = 10.0))]
    fn inflate(
        py: Python<'_>,
        map: PyRef<'_, Map>,
        robot_radius: f64,
        inflation_radius: f64,
        cost_scaling_factor: f64,
    ) -> PyResult<Self> {
        let inner = map.inner.clone();
        let inflation = Inflation {
            robot_radius,
            inflation_radius,
            cost_scaling_factor,
        };
        let Some(_) = inner.occupancy() else {
            return Err(PyValueError::new_err(
                "CostMap.inflate needs a raster map (an image, ROS or Moving AI map), not a polygon map",
            ));
        };
        let cm = py
            .detach(|| RustCostMap::inflate(inner.occupancy().expect("checked above"), &inflation));
        Ok(Self {
            inner: Arc::new(cm.map_err(map_error)?),
        })
    }

    /// The costs as a (rows, columns) uint8 array, row 0 the top row.
    #[getter]
    fn array<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<u8>> {
        let c = &self.inner;
        Array2::from_shape_vec((c.height(), c.width()), c.cells().to_vec())
            .expect("cost-map cells are height x width")
            .into_pyarray(py)
    }

    /// (width, height) in cells.
    #[getter]
    fn shape(&self) -> (usize, usize) {
        (self.inner.width(), self.inner.height())
    }

    /// World units per cell.
    #[getter]
    fn resolution(&self) -> f64 {
        self.inner.resolution()
    }

    /// The exact line integral of the cost along the polyline through `waypoints` (an
    /// (n, 2) array, n >= 2): per cell crossed, length inside it times its cost; a piece
    /// along a cell edge takes the mean of the two cells beside it.
    fn route_cost(&self, py: Python<'_>, waypoints: &Bound<'_, PyAny>) -> PyResult<f64> {
        let pts = polyline(waypoints)?;
        let c = &*self.inner;
        Ok(py.detach(|| c.polyline_integral(&pts)))
    }

    fn __repr__(&self) -> String {
        format!(
            "CostMap({} x {} cells, resolution {})",
            self.inner.width(),
            self.inner.height(),
            self.inner.resolution()
        )
    }
}

/// The exact (length, cost) Pareto front of the 8-connected grid of `costmap` between the
/// cells holding `start` and `goal` (BOA*), by increasing length: a list of dicts with
/// "length", "cost" and "waypoints" (an (n, 2) array of cell centres). `neighbourhood`
/// 16 or 32 takes the grid with the moves to the cells 2 or 3 away too
/// (`imoabc_geometry::Neighbourhood`). Raises ValueError when start or goal lies outside
/// the map or in a cell that is not traversable, or no route joins them, or for another
/// neighbourhood.
#[pyfunction]
#[pyo3(signature = (costmap, start, goal, neighbourhood = 8))]
pub fn grid_front<'py>(
    py: Python<'py>,
    costmap: PyRef<'_, CostMap>,
    start: &Bound<'py, PyAny>,
    goal: &Bound<'py, PyAny>,
    neighbourhood: u32,
) -> PyResult<Vec<Bound<'py, PyDict>>> {
    let (s, g) = (arrays::point(start, "start")?, arrays::point(goal, "goal")?);
    let neighbourhood: imoabc::geometry::Neighbourhood = neighbourhood
        .to_string()
        .parse()
        .map_err(|e: String| PyValueError::new_err(format!("grid_front: {e}")))?;
    let inner = costmap.inner.clone();
    let front = py.detach(|| {
        no_panic(|| {
            imoabc::reference::grid_front_with(&inner, s, g, neighbourhood)
                .map_err(|e| PyValueError::new_err(format!("grid_front: {e}")))
        })
    })?;
    front
        .into_iter()
        .map(|p| {
            let d = PyDict::new(py);
            d.set_item("length", p.length)?;
            d.set_item("cost", p.cost)?;
            d.set_item("waypoints", arrays::matrix(p.waypoints, 2).into_pyarray(py))?;
            Ok(d)
        })
        .collect()
}
