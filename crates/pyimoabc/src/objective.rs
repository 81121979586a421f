//! `pyimoabc.RouteObjective`: an objective written in Python, scored on every route the
//! planner considers (the `imoabc::objectives::RouteObjective` trait, implemented by a
//! callable).

use std::sync::{Arc, Mutex};

use imoabc::objectives::{Direction, RouteObjective as RustObjective, RouteView};
use numpy::ndarray::Array2;
use numpy::IntoPyArray;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

/// An objective of the user's: `fn` scores a route, and the planner optimises it beside
/// (or instead of) the built-ins ("length", "safety", "smoothness", "cost").
///
/// With `vectorized=True` (the default) `fn(route)` gets the route the robot drives as an
/// (n, 2) float64 array of points (start first, goal last; world units) and returns a
/// float. With `vectorized=False` `fn(a, b)` is called once per segment with its two
/// end points as float64 arrays of shape (2,), and the route's value is the sum (then the
/// planner's guides probe `fn` on a short segment in every free cell of a raster map and
/// search that field as they search a cost map).
/// `direction` is "min" (the default) or "max". With `costmap` (a `CostMap`) the
/// objective says that `fn` integrates (or follows) that cost map's cells: the planner's
/// guides then search its grid as they do for the built-in "cost". `fn` must be pure (a run is a function of
/// its seed, whatever the thread count). The GIL is held only while `fn` runs. An
/// exception raised by `fn` stops the plan and reaches the caller of `plan`; a return
/// value that is not a float raises TypeError, NaN or infinity ValueError.
#[pyclass(module = "pyimoabc._pyimoabc", name = "RouteObjective", frozen)]
pub struct RouteObjective {
    pub(crate) name: String,
    fun: Py<PyAny>,
    vectorized: bool,
    direction: Direction,
    cost_map: Option<Arc<imoabc::geometry::CostMap>>,
}

#[pymethods]
impl RouteObjective {
    #[new]
    #[pyo3(signature = (name, r#fn, *, vectorized = true, direction = "min", costmap = None))]
    #[pyo3(text_signature = "(name, fn, *, vectorized=True, direction='min', costmap=None)")]
    fn new(
        name: String,
        r#fn: Bound<'_, PyAny>,
        vectorized: bool,
        direction: &str,
        costmap: Option<PyRef<'_, crate::costmap::CostMap>>,
    ) -> PyResult<Self> {
        if name.trim().is_empty() || name.contains(',') {
            return Err(PyValueError::new_err(format!(
                "an objective's name must be a non-empty word without commas, got {name:?}"
            )));
        }
        if !r#fn.is_callable() {
            return Err(PyTypeError::new_err(format!(
                "RouteObjective '{name}': fn must be callable, got {}",
                r#fn.get_type().name()?
            )));
        }
        let direction = match direction {
            "min" => Direction::Minimise,
            "max" => Direction::Maximise,
            other => {
                return Err(PyValueError::new_err(format!(
                    "direction must be \"min\" or \"max\", got {other:?}"
                )))
            }
        };
        Ok(Self {
            name,
            fun: r#fn.unbind(),
            vectorized,
            direction,
            cost_map: costmap.map(|c| c.inner.clone()),
        })
    }

    /// The name (the key of `Route.objectives`).
    #[getter]
    fn name(&self) -> &str {
        &self.name
    }

    /// Whether `fn` takes the whole route (True) or one segment at a time (False).
    #[getter]
    fn vectorized(&self) -> bool {
        self.vectorized
    }

    /// "min" or "max".
    #[getter]
    fn direction(&self) -> &'static str {
        match self.direction {
            Direction::Minimise => "min",
            Direction::Maximise => "max",
        }
    }

    fn __repr__(&self) -> String {
        format!(
            "RouteObjective({:?}, vectorized={}, direction={:?})",
            self.name,
            if self.vectorized { "True" } else { "False" },
            self.direction()
        )
    }
}

/// A Python objective as the planner sees it. The first failure of `fn` is kept for the
/// caller of `plan` (the planner gets NaN, which stops the plan).
pub struct PyObjective {
    name: String,
    fun: Py<PyAny>,
    vectorized: bool,
    direction: Direction,
    cost_map: Option<Arc<imoabc::geometry::CostMap>>,
    failure: Arc<Mutex<Option<PyErr>>>,
}

impl PyObjective {
    /// The planner's view of `objective`.
    pub fn new(py: Python<'_>, objective: &RouteObjective) -> Self {
        Self {
            name: objective.name.clone(),
            fun: objective.fun.clone_ref(py),
            vectorized: objective.vectorized,
            direction: objective.direction,
            cost_map: objective.cost_map.clone(),
            failure: Arc::new(Mutex::new(None)),
        }
    }

    /// Whether `fn` has failed already (then the plan stops; no more calls).
    fn failed(&self) -> bool {
        self.failure
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .is_some()
    }

    /// Keeps `e` unless an earlier failure is kept.
    fn remember(&self, e: PyErr) {
        self.failure
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .get_or_insert(e);
    }

    /// Where the first failure of `fn` is kept.
    pub fn failure(&self) -> Arc<Mutex<Option<PyErr>>> {
        self.failure.clone()
    }

    /// The value of one call's return `r`: a float (a Python float or int, a numpy scalar;
    /// not a bool, not an array).
    fn float(&self, r: &Bound<'_, PyAny>, call: &str) -> PyResult<f64> {
        let array = r.hasattr("shape")? && r.getattr("shape")?.len().is_ok_and(|n| n > 0);
        let value = if r.is_instance_of::<pyo3::types::PyBool>() || array {
            None
        } else {
            r.extract::<f64>().ok()
        };
        let Some(v) = value else {
            return Err(PyTypeError::new_err(format!(
                "RouteObjective '{}': {call} must return a float, got {} {}",
                self.name,
                r.get_type().name()?,
                r.repr()?
            )));
        };
        if !v.is_finite() {
            return Err(PyValueError::new_err(format!(
                "RouteObjective '{}': {call} returned {v} (it must be a finite number)",
                self.name
            )));
        }
        Ok(v)
    }

    /// `fn` on the route through `points`.
    fn call(&self, py: Python<'_>, points: &[imoabc::geometry::Point]) -> PyResult<f64> {
        let f = self.fun.bind(py);
        if self.vectorized {
            let mut a = Array2::<f64>::zeros((points.len(), 2));
            for (i, p) in points.iter().enumerate() {
                a[[i, 0]] = p.x;
                a[[i, 1]] = p.y;
            }
            let r = f.call1((a.into_pyarray(py),))?;
            return self.float(&r, "fn(route)");
        }
        let mut sum = 0.0;
        for w in points.windows(2) {
            let a = numpy::ndarray::arr1(&[w[0].x, w[0].y]).into_pyarray(py);
            let b = numpy::ndarray::arr1(&[w[1].x, w[1].y]).into_pyarray(py);
            let r = f.call1((a, b))?;
            sum += self.float(&r, "fn(a, b)")?;
        }
        Ok(sum)
    }
}

impl RustObjective for PyObjective {
    fn name(&self) -> &str {
        &self.name
    }

    fn direction(&self) -> Direction {
        self.direction
    }

    fn cost_map(&self) -> Option<&imoabc::geometry::CostMap> {
        self.cost_map.as_deref()
    }

    /// Per segment and summed: additive by construction.
    fn additive(&self) -> bool {
        !self.vectorized
    }

    /// A batch with one hold of the GIL, not a thread per route taking turns at it.
    fn batched(&self) -> bool {
        true
    }

    fn evaluate_batch(&self, routes: &[RouteView<'_>], out: &mut [f64]) {
        if self.failed() {
            out.fill(f64::NAN);
            return;
        }
        Python::attach(|py| {
            for (route, value) in routes.iter().zip(out.iter_mut()) {
                *value = match self.call(py, route.driven()) {
                    Ok(v) => v,
                    Err(e) => {
                        self.remember(e);
                        f64::NAN
                    }
                };
            }
        });
    }

    fn evaluate(&self, route: &RouteView<'_>) -> f64 {
        if self.failed() {
            return f64::NAN;
        }
        let points = route.driven();
        Python::attach(|py| match self.call(py, points) {
            Ok(v) => v,
            Err(e) => {
                self.remember(e);
                f64::NAN
            }
        })
    }
}
