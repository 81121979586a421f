//! Quality indicators of an approximation set (all objectives minimised), numpy in.

use crate::arrays;
use imoabc_core::indicators;
use numpy::ndarray::Array2;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// A set of objective vectors.
type Set = Vec<Vec<f64>>;

fn rows(a: &Array2<f64>) -> Vec<Vec<f64>> {
    a.rows().into_iter().map(|r| r.to_vec()).collect()
}

fn pair(reference_front: &Bound<'_, PyAny>, front: &Bound<'_, PyAny>) -> PyResult<(Set, Set)> {
    let r = arrays::f64_matrix(reference_front, "reference_front", None)?;
    let f = arrays::f64_matrix(front, "front", None)?;
    if r.ncols() != f.ncols() {
        return Err(PyValueError::new_err(format!(
            "front has {} objectives but reference_front has {}",
            f.ncols(),
            r.ncols()
        )));
    }
    if r.nrows() == 0 {
        return Err(PyValueError::new_err("reference_front is empty"));
    }
    Ok((rows(&r), rows(&f)))
}

/// Inverted generational distance (paper eq. 14): the mean Euclidean distance from each
/// point of `reference_front` (k, M) to the nearest point of `front` (n, M). Lower is
/// better; inf for an empty front. Note the order: reference first, as in the Rust API.
#[pyfunction]
pub fn igd(reference_front: &Bound<'_, PyAny>, front: &Bound<'_, PyAny>) -> PyResult<f64> {
    let (r, f) = pair(reference_front, front)?;
    Ok(indicators::igd(&r, &f))
}

/// Generational distance: the mean distance from each point of `front` (n, M) to the
/// nearest point of `reference_front` (k, M).
#[pyfunction]
pub fn gd(reference_front: &Bound<'_, PyAny>, front: &Bound<'_, PyAny>) -> PyResult<f64> {
    let (r, f) = pair(reference_front, front)?;
    Ok(indicators::gd(&r, &f))
}

/// The exact hypervolume dominated by `front` (n, M) up to `reference_point` (M,) (all
/// objectives minimised; points not dominating the reference point add nothing).
#[pyfunction]
pub fn hypervolume(front: &Bound<'_, PyAny>, reference_point: &Bound<'_, PyAny>) -> PyResult<f64> {
    let f = arrays::f64_matrix(front, "front", None)?;
    let r = arrays::f64_vector(reference_point, "reference_point", false)?;
    indicators::hypervolume(&rows(&f), r.as_slice().unwrap_or(&[]))
        .map_err(|e| PyValueError::new_err(e.to_string()))
}

/// Schott's spacing of `front` (n, M): the standard deviation of nearest-neighbour
/// distances (0 for evenly spread points).
#[pyfunction]
pub fn spacing(front: &Bound<'_, PyAny>) -> PyResult<f64> {
    let f = arrays::f64_matrix(front, "front", None)?;
    Ok(indicators::spacing(&rows(&f)))
}
