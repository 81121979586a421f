//! A Python objective as a core [`Problem`]: called with the GIL attached on the calling
//! thread, one call per colony phase when it is vectorised; its return value checked
//! (shape, NaN, the violation of a `(objectives, violation)` pair).

use crate::arrays;
use crate::errors::value_error;
use imoabc_core::{Problem, ProblemError, Solution};
use numpy::{IntoPyArray, PyArray1};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

/// A Python objective as a [`Problem`].
pub(super) struct PyProblem {
    pub(super) fun: Py<PyAny>,
    pub(super) bounds: Vec<(f64, f64)>,
    pub(super) m: usize,
    pub(super) vectorized: bool,
}

/// A `(objectives, violation)` pair when `r` is a 2-tuple whose first element is an
/// array (ndim >= 1) or, with one objective, a number.
fn split_pair<'py>(
    r: &Bound<'py, PyAny>,
    m: usize,
    vectorized: bool,
) -> PyResult<(Bound<'py, PyAny>, Option<Bound<'py, PyAny>>)> {
    if let Ok(t) = r.cast::<PyTuple>() {
        if t.len() == 2 {
            let first = t.get_item(0)?;
            let np = r.py().import("numpy")?;
            let ndim: usize = np.call_method1("ndim", (&first,))?.extract()?;
            let is_pair = if vectorized {
                ndim == 2 || (m == 1 && ndim == 1)
            } else {
                ndim >= 1 || m == 1
            };
            if is_pair {
                return Ok((first, Some(t.get_item(1)?)));
            }
        }
    }
    Ok((r.clone(), None))
}

/// Refuses NaN objectives.
fn check_objectives(f: &[f64], x: &[f64]) -> PyResult<()> {
    if f.iter().any(|v| v.is_nan()) {
        return Err(value_error(format!(
            "the objective returned NaN at x = {x:?}"
        )));
    }
    Ok(())
}

/// Refuses a negative or NaN violation.
fn check_violation(v: f64, x: &[f64]) -> PyResult<f64> {
    if v.is_nan() || v < 0.0 {
        return Err(value_error(format!(
            "the constraint violation must be >= 0 (0 = feasible), got {v} at x = {x:?}"
        )));
    }
    Ok(v)
}

impl PyProblem {
    /// Evaluates one solution: `fun(x)`.
    fn one(&self, py: Python<'_>, s: &mut Solution) -> PyResult<()> {
        let x = PyArray1::from_slice(py, &s.x);
        let r = self.fun.bind(py).call1((x,))?;
        let (f, cv) = split_pair(&r, self.m, false)?;
        let f = arrays::f64_vector(&f, "the objective's return value", true)?;
        if f.len() != self.m {
            return Err(value_error(format!(
                "the objective returned {} values, expected n_objectives = {}",
                f.len(),
                self.m
            )));
        }
        check_objectives(f.as_slice().unwrap_or(&[]), &s.x)?;
        s.objectives
            .copy_from_slice(f.as_slice().expect("contiguous"));
        s.violation = match cv {
            Some(v) => check_violation(
                v.extract::<f64>()
                    .map_err(|_| value_error(format!("the violation must be a number, got {v}")))?,
                &s.x,
            )?,
            None => 0.0,
        };
        Ok(())
    }

    /// Evaluates a batch: one `fun(X)` call when vectorised, else `fun(x)` for each.
    fn batch(&self, py: Python<'_>, batch: &mut [Solution]) -> PyResult<()> {
        if !self.vectorized {
            return batch.iter_mut().try_for_each(|s| self.one(py, s));
        }
        let n = batch.len();
        let d = self.bounds.len();
        let xs = arrays::xs(batch, d);
        let r = self.fun.bind(py).call1((xs.into_pyarray(py),))?;
        let (f, cv) = split_pair(&r, self.m, true)?;
        let f = arrays::f64_array(&f, "the objective's return value")?;
        let ok = match f.ndim() {
            2 => f.shape() == [n, self.m],
            1 => self.m == 1 && f.len() == n,
            _ => false,
        };
        if !ok {
            return Err(value_error(format!(
                "a vectorized objective called with X of shape ({n}, {d}) must return shape ({n}, {}), got {:?}",
                self.m,
                f.shape()
            )));
        }
        let cv = match cv {
            Some(c) => {
                let c = arrays::f64_vector(&c, "the violations", self.m == 1 && n == 1)?;
                if c.len() != n {
                    return Err(value_error(format!(
                        "the violations must have shape ({n},), got ({},)",
                        c.len()
                    )));
                }
                Some(c)
            }
            None => None,
        };
        let flat: Vec<f64> = f.iter().copied().collect();
        for (i, s) in batch.iter_mut().enumerate() {
            let row = &flat[i * self.m..(i + 1) * self.m];
            check_objectives(row, &s.x)?;
            s.objectives.copy_from_slice(row);
            s.violation = match &cv {
                Some(c) => check_violation(c[i], &s.x)?,
                None => 0.0,
            };
        }
        Ok(())
    }
}

impl Problem for PyProblem {
    fn dimension(&self) -> usize {
        self.bounds.len()
    }

    fn n_objectives(&self) -> usize {
        self.m
    }

    fn bounds(&self) -> Vec<(f64, f64)> {
        self.bounds.clone()
    }

    /// One evaluation (the driver uses `evaluate_batch`); a failure reads as an
    /// infeasible point with NaN objectives.
    fn evaluate(&self, x: &[f64], objectives: &mut [f64]) -> f64 {
        let mut s = Solution::unevaluated(x.to_vec(), self.m);
        match Python::attach(|py| self.batch(py, std::slice::from_mut(&mut s))) {
            Ok(()) => {
                objectives.copy_from_slice(&s.objectives);
                s.violation
            }
            Err(_) => {
                objectives.fill(f64::NAN);
                f64::INFINITY
            }
        }
    }

    /// The whole batch on the calling thread with the GIL attached, whatever `parallel`.
    fn evaluate_batch(&self, batch: &mut [Solution], _parallel: bool) -> Result<(), ProblemError> {
        Python::attach(|py| self.batch(py, batch)).map_err(|e| Box::new(e) as ProblemError)
    }
}
