//! numpy in, numpy out: conversions of Python array-likes into owned `ndarray` arrays with
//! shape and dtype checks that raise ValueError with a message naming the argument.

use imoabc_core::Solution;
use numpy::ndarray::{Array1, Array2, ArrayD, IxDyn};
use numpy::{PyArray1, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// `numpy.asarray(obj)`, with a ValueError naming `what` when numpy cannot make an array.
fn asarray<'py>(obj: &Bound<'py, PyAny>, what: &str) -> PyResult<Bound<'py, PyAny>> {
    let np = obj.py().import("numpy")?;
    np.call_method1("asarray", (obj,))
        .map_err(|e| PyValueError::new_err(format!("{what} must be array-like: {e}")))
}

/// The dtype kind character (`'b'`, `'i'`, `'u'`, `'f'`, ...) and the dtype's name.
fn dtype_kind(arr: &Bound<'_, PyAny>) -> PyResult<(String, String)> {
    let dtype = arr.getattr("dtype")?;
    Ok((dtype.getattr("kind")?.extract()?, dtype.str()?.to_string()))
}

/// Any real numeric array-like (integers or floats, not bool, complex, strings or
/// objects) as an owned float64 array.
pub fn f64_array(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<ArrayD<f64>> {
    if let Ok(a) = obj.cast::<PyArrayDyn<f64>>() {
        return Ok(a.readonly().as_array().to_owned());
    }
    let arr = asarray(obj, what)?;
    let (kind, name) = dtype_kind(&arr)?;
    if !matches!(kind.as_str(), "i" | "u" | "f") {
        return Err(PyValueError::new_err(format!(
            "{what} must hold real numbers (an integer or float dtype), got dtype {name}"
        )));
    }
    let arr = arr.call_method1("astype", ("float64",))?;
    let arr: PyReadonlyArrayDyn<'_, f64> = arr.extract()?;
    Ok(arr.as_array().to_owned())
}

/// A 2-D float array with `cols` columns (any number when `None`).
pub fn f64_matrix(
    obj: &Bound<'_, PyAny>,
    what: &str,
    cols: Option<usize>,
) -> PyResult<Array2<f64>> {
    let a = f64_array(obj, what)?;
    let shape = a.shape().to_vec();
    let ok = shape.len() == 2 && cols.is_none_or(|c| shape[1] == c);
    if !ok {
        let want = cols.map_or("(n, k)".to_string(), |c| format!("(n, {c})"));
        return Err(PyValueError::new_err(format!(
            "{what} must have shape {want}, got shape {shape:?}"
        )));
    }
    a.into_dimensionality()
        .map_err(|e| PyValueError::new_err(format!("{what}: {e}")))
}

/// A 1-D float array (a scalar counts as one element when `allow_scalar`).
pub fn f64_vector(obj: &Bound<'_, PyAny>, what: &str, allow_scalar: bool) -> PyResult<Array1<f64>> {
    let a = f64_array(obj, what)?;
    match a.ndim() {
        1 => Ok(a.into_dimensionality().expect("checked 1-D")),
        0 if allow_scalar => Ok(Array1::from_elem(
            1,
            a.into_iter().next().unwrap_or(f64::NAN),
        )),
        _ => Err(PyValueError::new_err(format!(
            "{what} must be 1-D, got shape {:?}",
            a.shape()
        ))),
    }
}

/// A point `(x, y)`.
pub fn point(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<[f64; 2]> {
    let a = f64_array(obj, what)?;
    if a.shape() != [2] {
        return Err(PyValueError::new_err(format!(
            "{what} must be a point (x, y), got shape {:?}",
            a.shape()
        )));
    }
    Ok([a[[0]], a[[1]]])
}

/// A boolean occupancy mask: a 2-D bool or integer array (non-zero = obstacle), row 0 the
/// top row. Returns (width, height, row-major cells).
pub fn mask(obj: &Bound<'_, PyAny>) -> PyResult<(usize, usize, Vec<bool>)> {
    let arr = asarray(obj, "mask")?;
    let (kind, name) = dtype_kind(&arr)?;
    if !matches!(kind.as_str(), "b" | "i" | "u") {
        return Err(PyValueError::new_err(format!(
            "mask must be a bool or integer array (True / non-zero = obstacle), got dtype {name}"
        )));
    }
    // Shape and size first, from the array's header: a huge (e.g. broadcast) array is
    // refused before `astype` copies it.
    let shape: Vec<usize> = arr.getattr("shape")?.extract()?;
    let [h, w] = shape[..] else {
        return Err(PyValueError::new_err(format!(
            "mask must be 2-D (rows, columns), got shape {shape:?}"
        )));
    };
    let limit = imoabc_geometry::limits().max_cells;
    if w.checked_mul(h).is_none_or(|cells| cells > limit) {
        return Err(PyValueError::new_err(format!(
            "map ({w} x {h}) has {} cells, more than the limit of {limit}",
            (w as u128) * (h as u128)
        )));
    }
    let arr = arr.call_method1("astype", ("bool",))?;
    let arr: PyReadonlyArrayDyn<'_, bool> = arr.extract()?;
    Ok((w, h, arr.as_array().iter().copied().collect()))
}

/// Splits an array of shape `(..., k)` into its leading shape and its rows of `k`.
pub fn rows_of(
    a: &ArrayD<f64>,
    k: usize,
    what: &str,
    expected: &str,
) -> PyResult<(Vec<usize>, Vec<f64>)> {
    let shape = a.shape();
    let ok = !shape.is_empty() && shape[shape.len() - 1] == k;
    if !ok {
        return Err(PyValueError::new_err(format!(
            "{what} must have shape {expected}, got shape {shape:?}"
        )));
    }
    Ok((
        shape[..shape.len() - 1].to_vec(),
        a.iter().copied().collect(),
    ))
}

/// An array of the given leading shape.
pub fn shaped<T: Clone>(lead: &[usize], values: Vec<T>) -> ArrayD<T> {
    ArrayD::from_shape_vec(IxDyn(lead), values).expect("one value per row")
}

/// `rows` (all of length `cols`) as a 2-D array (shape `(0, cols)` when empty).
pub fn matrix(rows: impl IntoIterator<Item = impl AsRef<[f64]>>, cols: usize) -> Array2<f64> {
    let mut data = Vec::new();
    let mut n = 0;
    for r in rows {
        data.extend_from_slice(r.as_ref());
        n += 1;
    }
    Array2::from_shape_vec((n, cols), data).expect("rows of equal length")
}

/// A non-negative count argument (ValueError for a negative one).
pub fn count(name: &str, v: i64) -> PyResult<usize> {
    usize::try_from(v).map_err(|_| {
        PyValueError::new_err(format!("{name} must be a non-negative integer, got {v}"))
    })
}

/// A seed: `None` is [`crate::DEFAULT_SEED`]; otherwise an integer in `[0, 2**64)`.
pub fn seed(obj: Option<&Bound<'_, PyAny>>) -> PyResult<u64> {
    match obj {
        None => Ok(crate::DEFAULT_SEED),
        Some(o) if o.is_none() => Ok(crate::DEFAULT_SEED),
        Some(o) => o.extract::<u64>().map_err(|_| {
            PyValueError::new_err(format!(
                "seed must be None or an integer in [0, 2**64), got {o}"
            ))
        }),
    }
}

/// The decision vectors of `set`, an (n, d) float64 array.
pub fn xs(set: &[Solution], d: usize) -> Array2<f64> {
    matrix(set.iter().map(|s| s.x.as_slice()), d)
}

/// The objective values of `set`, an (n, m) float64 array.
pub fn fs(set: &[Solution], m: usize) -> Array2<f64> {
    matrix(set.iter().map(|s| s.objectives.as_slice()), m)
}

/// A dict of 1-D arrays, one per column: the int64 columns `ints`, then the float64
/// columns `floats`, in order (the `history` of a result).
pub fn columns<'py>(
    py: Python<'py>,
    ints: &[(&str, Vec<i64>)],
    floats: &[(&str, Vec<f64>)],
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (name, values) in ints {
        d.set_item(name, PyArray1::from_slice(py, values))?;
    }
    for (name, values) in floats {
        d.set_item(name, PyArray1::from_slice(py, values))?;
    }
    Ok(d)
}
