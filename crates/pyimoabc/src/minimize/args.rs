//! The arguments of `minimize`, checked: bounds, reference point, whether `fun` is a pymoo
//! problem.

use crate::arrays;
use crate::errors::value_error;
use pyo3::prelude::*;

/// The (D, 2) `bounds` as [low, high] pairs, checked: finite, not inverted.
pub(super) fn bounds_of(obj: &Bound<'_, PyAny>) -> PyResult<Vec<(f64, f64)>> {
    let b = arrays::f64_matrix(obj, "bounds", Some(2))?;
    if b.nrows() == 0 {
        return Err(value_error(
            "bounds must have at least one row [low, high]".into(),
        ));
    }
    let mut out = Vec::with_capacity(b.nrows());
    for (j, r) in b.rows().into_iter().enumerate() {
        let (lo, hi) = (r[0], r[1]);
        if !lo.is_finite() || !hi.is_finite() {
            return Err(value_error(format!(
                "bounds row {j} is not finite: [{lo}, {hi}]"
            )));
        }
        if lo > hi {
            return Err(value_error(format!(
                "bounds row {j} is inverted: low {lo} > high {hi}"
            )));
        }
        out.push((lo, hi));
    }
    Ok(out)
}

/// The reference point given, checked against `m` objectives.
pub(super) fn reference_of(obj: &Bound<'_, PyAny>, m: usize) -> PyResult<Vec<f64>> {
    let r = arrays::f64_vector(obj, "reference_point", m == 1)?.to_vec();
    if r.len() != m {
        return Err(value_error(format!(
            "reference_point has {} coordinates, the problem has {m} objectives",
            r.len()
        )));
    }
    if let Some(v) = r.iter().find(|v| !v.is_finite()) {
        return Err(value_error(format!(
            "reference_point must be finite, got {v}"
        )));
    }
    Ok(r)
}

/// Whether `obj` looks like a pymoo `Problem` (duck typing: pymoo is not imported).
pub(super) fn is_pymoo_problem(obj: &Bound<'_, PyAny>) -> PyResult<bool> {
    for attr in ["n_var", "n_obj", "xl", "xu", "evaluate"] {
        if !obj.hasattr(attr)? {
            return Ok(false);
        }
    }
    Ok(true)
}
