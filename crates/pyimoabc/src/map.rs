//! `pyimoabc.Map`: an obstacle map (from an image, a ROS map, polygons or a numpy mask) and
//! its vectorised geometric queries.

use crate::arrays::{self, rows_of, shaped};
use crate::errors::map_error;
use imoabc_geometry::{
    map_kind, LoadOptions, MapJson, MapKind, ObstacleMap, Point, PolygonJson, Unknown,
};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray2, PyArrayDyn};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::path::PathBuf;
use std::sync::Arc;

/// An obstacle map. World coordinates have the origin at the bottom-left, x right and y
/// up; pixel (col, row) of an image, row 0 the top row, covers
/// [col, col+1] x [H-1-row, H-row] (times the resolution, plus the origin). The robot
/// lives in the map box, whose edge is a wall for collision (outside counts as obstacle)
/// but not for clearance.
///
/// Build one with `Map.load(path)`, `Map.from_array(mask)`, `Map.from_polygons(...)` or
/// `Map.from_json(text)`. Maps are immutable and can be shared between threads.
#[pyclass(module = "pyimoabc._pyimoabc", name = "Map", frozen)]
pub struct Map {
    pub(crate) inner: Arc<ObstacleMap>,
    /// Where the map came from (its path, "array", "polygons" or "json"): the `map` of a
    /// plan's route-set JSON.
    pub(crate) source: String,
}

fn to_point(xy: &[f64]) -> Point {
    Point::new(xy[0], xy[1])
}

fn ring_array<'py>(py: Python<'py>, ring: &[Point]) -> Bound<'py, PyArray2<f64>> {
    arrays::matrix(ring.iter().map(|p| [p.x, p.y]), 2).into_pyarray(py)
}

fn ring_of(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<[f64; 2]>> {
    let a = arrays::f64_matrix(obj, what, Some(2))?;
    Ok(a.rows().into_iter().map(|r| [r[0], r[1]]).collect())
}

fn polygon_of(i: usize, obj: &Bound<'_, PyAny>) -> PyResult<PolygonJson> {
    if let Ok(d) = obj.cast::<PyDict>() {
        let exterior = d.get_item("exterior")?.ok_or_else(|| {
            PyValueError::new_err(format!(
                "obstacle {i}: a dict obstacle needs an 'exterior' key"
            ))
        })?;
        let exterior = ring_of(&exterior, &format!("obstacle {i} exterior"))?;
        let mut holes = Vec::new();
        if let Some(hs) = d.get_item("holes")? {
            for (j, h) in hs.try_iter()?.enumerate() {
                holes.push(ring_of(&h?, &format!("obstacle {i} hole {j}"))?);
            }
        }
        Ok(PolygonJson { exterior, holes })
    } else {
        Ok(PolygonJson {
            exterior: ring_of(obj, &format!("obstacle {i}"))?,
            holes: Vec::new(),
        })
    }
}

impl Map {
    fn wrap(inner: ObstacleMap, source: impl Into<String>) -> Self {
        Self {
            inner: Arc::new(inner),
            source: source.into(),
        }
    }

    /// Applies `f` to every row of `k` numbers of `obj` (shape `(..., k)`) with the GIL
    /// released, returning an array of the leading shape.
    fn map_rows<'py, T: numpy::Element + Clone + Send>(
        &self,
        obj: &Bound<'py, PyAny>,
        k: usize,
        what: &str,
        expected: &str,
        f: impl Fn(&ObstacleMap, &[f64]) -> T + Send + Sync,
    ) -> PyResult<Bound<'py, PyArrayDyn<T>>> {
        let py = obj.py();
        let a = arrays::f64_array(obj, what)?;
        let (lead, flat) = rows_of(&a, k, what, expected)?;
        let map = &*self.inner;
        let values: Vec<T> = py.detach(|| flat.chunks_exact(k).map(|row| f(map, row)).collect());
        Ok(shaped(&lead, values).into_pyarray(py))
    }
}

#[pymethods]
impl Map {
    /// Loads a map file, choosing the reader by extension: .bmp, .png, .pgm (a pixel is an
    /// obstacle when its luminance is below `threshold`, default 128), .yaml / .yml (ROS
    /// map_server, with its own resolution, origin and thresholds), .json (polygons, with
    /// their own resolution and origin) or .map (Moving AI). `resolution` (world units per
    /// pixel, default 1) and `origin` (the world position of the image's bottom-left
    /// corner, default (0, 0)) apply to images only: passing `threshold`, `resolution` or
    /// `origin` for any other kind raises ValueError rather than being ignored. `unknown`
    /// ("obstacle", the default, or "free") applies to ROS maps only: what the cells
    /// between `free_thresh` and `occupied_thresh` are.
    ///
    /// Raises FileNotFoundError for a missing file and ValueError for an unreadable one.
    #[staticmethod]
    #[pyo3(signature = (path, *, threshold = None, resolution = None, origin = None, unknown = None))]
    fn load(
        path: PathBuf,
        threshold: Option<i64>,
        resolution: Option<f64>,
        origin: Option<&Bound<'_, PyAny>>,
        unknown: Option<&str>,
    ) -> PyResult<Self> {
        if let (Some(_), Ok(kind)) = (unknown, map_kind(&path)) {
            if kind != MapKind::RosYaml {
                return Err(PyValueError::new_err(format!(
                    "Map.load: unknown= applies to ROS map YAML files only; {} is not one",
                    path.display()
                )));
            }
        }
        let unknown: Unknown = unknown
            .unwrap_or("obstacle")
            .parse()
            .map_err(|e: String| PyValueError::new_err(format!("Map.load: {e}")))?;
        let given: Vec<&str> = [
            threshold.map(|_| "threshold="),
            resolution.map(|_| "resolution="),
            origin.filter(|o| !o.is_none()).map(|_| "origin="),
        ]
        .into_iter()
        .flatten()
        .collect();
        if let (Some(&first), Ok(kind)) = (given.first(), map_kind(&path)) {
            let what = match kind {
                MapKind::Image => None,
                MapKind::RosYaml => {
                    Some("a ROS map YAML, which sets its own resolution, origin and thresholds")
                }
                MapKind::PolygonJson => Some(
                    "a polygon JSON map, which sets its own resolution and origin and has no pixels to threshold",
                ),
                MapKind::MovingAi => Some(
                    "a Moving AI map, whose cells are one world unit from (0, 0) and have no luminance to threshold",
                ),
            };
            if let Some(what) = what {
                return Err(PyValueError::new_err(format!(
                    "Map.load: {first} applies to images (.bmp, .png, .pgm) only; {} is {what}",
                    path.display()
                )));
            }
        }
        let threshold = threshold.unwrap_or(i64::from(LoadOptions::default().threshold));
        let threshold = u8::try_from(threshold).map_err(|_| {
            PyValueError::new_err(format!("threshold must be in 0..=255, got {threshold}"))
        })?;
        let origin = match origin.filter(|o| !o.is_none()) {
            Some(o) => arrays::point(o, "origin")?,
            None => [0.0, 0.0],
        };
        let options = LoadOptions {
            threshold,
            resolution: resolution.unwrap_or(1.0),
            origin,
            unknown,
        };
        ObstacleMap::load_with(&path, &options)
            .map(|m| Self::wrap(m, path.display().to_string()))
            .map_err(map_error)
    }

    /// A map from a 2-D boolean (or integer, non-zero = obstacle) array of shape
    /// (rows, columns), row 0 the top row, like an image. `resolution` is world units per
    /// cell and `origin` the world position of the bottom-left corner.
    #[staticmethod]
    #[pyo3(signature = (mask, resolution = 1.0, origin = None))]
    fn from_array(
        mask: &Bound<'_, PyAny>,
        resolution: f64,
        origin: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let (w, h, cells) = arrays::mask(mask)?;
        let origin = match origin {
            Some(o) => arrays::point(o, "origin")?,
            None => [0.0, 0.0],
        };
        ObstacleMap::from_mask(w, h, &cells, resolution, origin)
            .map(|m| Self::wrap(m, "array"))
            .map_err(map_error)
    }

    /// A polygon map whose box is `width` x `height` world units, its bottom-left corner
    /// at `origin`: the same units as the obstacles' vertices and as the map's `width` and
    /// `height` properties. `resolution` (world units per cell, default 1) is the cell size
    /// of the polygon JSON (`to_json()` writes `width / resolution` cells); it does not
    /// change the box. Each obstacle is an (n, 2) array of its exterior ring in world
    /// coordinates, or a dict `{"exterior": ring, "holes": [ring, ...]}`. Polygons should
    /// be simple and pairwise disjoint; ring orientation does not matter.
    #[staticmethod]
    #[pyo3(signature = (obstacles, width, height, resolution = 1.0, origin = None))]
    fn from_polygons(
        obstacles: &Bound<'_, PyAny>,
        width: f64,
        height: f64,
        resolution: f64,
        origin: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        if !(width.is_finite() && height.is_finite() && width > 0.0 && height > 0.0) {
            return Err(PyValueError::new_err(format!(
                "width and height are the map box's size in world units and must be finite and positive, got {width} x {height}"
            )));
        }
        let origin = match origin {
            Some(o) => arrays::point(o, "origin")?,
            None => [0.0, 0.0],
        };
        let mut polys = Vec::new();
        for (i, o) in obstacles.try_iter()?.enumerate() {
            polys.push(polygon_of(i, &o?)?);
        }
        // The polygon JSON counts cells; a bad resolution is reported by the map itself.
        let (w, h) = if resolution.is_finite() && resolution > 0.0 {
            (width / resolution, height / resolution)
        } else {
            (width, height)
        };
        let json = MapJson {
            width: w,
            height: h,
            resolution,
            origin,
            obstacles: polys,
        };
        ObstacleMap::from_map_json(&json)
            .map(|m| Self::wrap(m, "polygons"))
            .map_err(map_error)
    }

    /// A polygon map from JSON text in the format of `Map.to_json()` / `imoabc map --json`:
    /// `{"width", "height", "resolution", "origin", "obstacles": [{"exterior", "holes"}]}`
    /// (in that file format `width` and `height` count cells of `resolution` world units;
    /// the vertices are world coordinates).
    #[staticmethod]
    fn from_json(text: &str) -> PyResult<Self> {
        ObstacleMap::from_json_str(text)
            .map(|m| Self::wrap(m, "json"))
            .map_err(map_error)
    }

    /// The map as polygon JSON text (world coordinates); `Map.from_json` reads it back.
    fn to_json(&self) -> String {
        self.inner.to_json_string()
    }

    /// Width of the map box in world units.
    #[getter]
    fn width(&self) -> f64 {
        self.inner.width()
    }

    /// Height of the map box in world units.
    #[getter]
    fn height(&self) -> f64 {
        self.inner.height()
    }

    /// World units per cell (pixel).
    #[getter]
    fn resolution(&self) -> f64 {
        self.inner.resolution()
    }

    /// World position (x, y) of the bottom-left corner.
    #[getter]
    fn origin(&self) -> (f64, f64) {
        let [x, y] = self.inner.origin();
        (x, y)
    }

    /// The map box (x_min, y_min, x_max, y_max).
    #[getter]
    fn bounds(&self) -> (f64, f64, f64, f64) {
        let b = self.inner.bounds();
        (b.min.x, b.min.y, b.max.x, b.max.y)
    }

    /// The obstacle outlines: one (n, 2) float64 array per obstacle (its exterior ring,
    /// world coordinates, implicitly closed).
    #[getter]
    fn obstacles<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        PyList::new(
            py,
            self.inner
                .polygons()
                .iter()
                .map(|p| ring_array(py, &p.exterior)),
        )
    }

    /// The holes of each obstacle, parallel to `obstacles`: a list of (n, 2) arrays each.
    #[getter]
    fn holes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let lists: PyResult<Vec<Bound<'py, PyList>>> = self
            .inner
            .polygons()
            .iter()
            .map(|p| PyList::new(py, p.holes.iter().map(|h| ring_array(py, h))))
            .collect();
        PyList::new(py, lists?)
    }

    /// The raw occupancy mask of a raster map as a (rows, columns) bool array (row 0 the
    /// top row, True = obstacle); None for polygon maps.
    #[getter]
    fn mask<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray2<bool>>> {
        self.inner.occupancy().map(|g| {
            Array2::from_shape_vec((g.height(), g.width()), g.cells().to_vec())
                .expect("grid cells are height x width")
                .into_pyarray(py)
        })
    }

    /// Whether each point lies inside an obstacle: points of shape (..., 2), result of
    /// shape (...) (bool).
    fn contains<'py>(&self, points: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArrayDyn<bool>>> {
        self.map_rows(points, 2, "points", "(..., 2)", |m, r| {
            m.point_in_obstacle(to_point(r))
        })
    }

    /// The distance from each point to the nearest obstacle (0 inside one, inf on a map
    /// without obstacles): points of shape (..., 2), result of shape (...).
    fn clearance<'py>(&self, points: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        self.map_rows(points, 2, "points", "(..., 2)", |m, r| {
            let p = to_point(r);
            m.segment_clearance(p, p).distance
        })
    }

    /// The distance from each segment to the nearest obstacle: segments of shape
    /// (..., 2, 2) (or (..., 4) as x0, y0, x1, y1), result of shape (...).
    fn segment_clearance<'py>(
        &self,
        segments: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let segments = segments_as_rows(segments)?;
        self.map_rows(&segments, 4, "segments", "(..., 2, 2)", |m, r| {
            m.segment_clearance(to_point(&r[..2]), to_point(&r[2..]))
                .distance
        })
    }

    /// Whether each segment meets an obstacle's interior (running along an edge or touching
    /// a convex corner is allowed; passing a diagonal pinch point between two pixels is
    /// not): segments of shape (..., 2, 2) (or (..., 4)), result of shape (...) (bool).
    fn collides<'py>(
        &self,
        segments: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArrayDyn<bool>>> {
        let segments = segments_as_rows(segments)?;
        self.map_rows(&segments, 4, "segments", "(..., 2, 2)", |m, r| {
            m.segment_collides(to_point(&r[..2]), to_point(&r[2..]))
        })
    }

    /// Whether the polyline through `waypoints` (an (n, 2) array, n >= 2) meets an
    /// obstacle's interior.
    fn route_collides(&self, py: Python<'_>, waypoints: &Bound<'_, PyAny>) -> PyResult<bool> {
        let pts = polyline(waypoints)?;
        let map = &*self.inner;
        Ok(py.detach(|| map.polyline_collides(&pts)))
    }

    /// The clearance of the polyline through `waypoints` (an (n, 2) array, n >= 2): the
    /// minimum distance from any of its segments to an obstacle (the planner's safety).
    fn route_clearance(&self, py: Python<'_>, waypoints: &Bound<'_, PyAny>) -> PyResult<f64> {
        let pts = polyline(waypoints)?;
        let map = &*self.inner;
        Ok(py.detach(|| map.polyline_clearance(&pts).distance))
    }

    fn __repr__(&self) -> String {
        let m = &*self.inner;
        let kind = if m.occupancy().is_some() {
            "raster"
        } else {
            "polygon"
        };
        format!(
            "Map({kind}, {} x {} world units, resolution {}, origin {:?}, {} obstacles)",
            m.width(),
            m.height(),
            m.resolution(),
            m.origin(),
            m.polygons().len()
        )
    }
}

/// Segments given as (..., 2, 2) become (..., 4) rows; (..., 4) is taken as it is.
fn segments_as_rows<'py>(obj: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    let py = obj.py();
    let a = arrays::f64_array(obj, "segments")?;
    let shape = a.shape().to_vec();
    let n = shape.len();
    let rows = if n >= 2 && shape[n - 2..] == [2, 2] {
        let mut lead = shape[..n - 2].to_vec();
        lead.push(4);
        a.into_shape_with_order(lead)
            .map_err(|e| PyValueError::new_err(format!("segments: {e}")))?
    } else if n >= 1 && shape[n - 1] == 4 {
        a
    } else {
        return Err(PyValueError::new_err(format!(
            "segments must have shape (..., 2, 2) (or (..., 4)), got shape {shape:?}"
        )));
    };
    Ok(rows.into_pyarray(py).into_any())
}

pub(crate) fn polyline(obj: &Bound<'_, PyAny>) -> PyResult<Vec<Point>> {
    let a = arrays::f64_matrix(obj, "waypoints", Some(2))?;
    if a.nrows() < 2 {
        return Err(PyValueError::new_err(format!(
            "waypoints must hold at least 2 points, got {}",
            a.nrows()
        )));
    }
    Ok(a.rows()
        .into_iter()
        .map(|r| Point::new(r[0], r[1]))
        .collect())
}
