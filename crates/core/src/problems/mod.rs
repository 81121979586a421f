//! Test problems with known optima: the CEC 2009 UF1–UF10 ([`Uf`]), ZDT1–4, 6 ([`Zdt`])
//! and the single-objective Sphere, Rastrigin and Rosenbrock functions.
//!
//! Every problem implements [`Problem`] (allocation-free evaluation) and
//! [`TestProblem`], which adds a name and a sampler of the analytic Pareto front, the
//! reference set of the IGD indicator ([`crate::indicators::igd`], paper eq. 14).
//!
//! ```
//! use imoabc_core::problems::{by_name, TestProblem};
//! use imoabc_core::Problem;
//!
//! let uf1 = by_name("uf1").unwrap();
//! assert_eq!(uf1.dimension(), 30);
//! let front = uf1.pareto_front(1000);
//! assert_eq!(front.len(), 1000);
//! ```

pub mod dtlz;
pub mod front;
pub mod single;
pub mod uf;
pub mod zdt;

pub use dtlz::Dtlz2;
pub use single::{Rastrigin, Rosenbrock, Sphere};
pub use uf::Uf;
pub use zdt::Zdt;

use crate::error::{Error, Result};
use crate::problem::Problem;

/// The number of front points used by [`TestProblem::reference_front`].
pub const DEFAULT_FRONT_POINTS: usize = 1000;

/// The dimension [`by_name`] gives the single-objective functions.
pub const DEFAULT_SINGLE_DIMENSION: usize = 30;

/// A benchmark problem with a name and a known (analytic) optimum.
///
/// Object safe: `Box<dyn TestProblem>` implements [`Problem`] and [`TestProblem`].
pub trait TestProblem: Problem {
    /// The short lower-case name: `"uf1"`…`"uf10"`, `"zdt1"`…`"zdt6"`, `"dtlz2"`, `"sphere"`,
    /// `"rastrigin"`, `"rosenbrock"` (accepted back by [`by_name`]).
    fn name(&self) -> String;

    /// About `n` objective vectors sampled on the analytic true Pareto front, spread
    /// evenly (each implementation documents its sampling and the exact count).
    /// Single-objective problems return the one optimum objective vector.
    fn pareto_front(&self, n: usize) -> Vec<Vec<f64>>;

    /// [`TestProblem::pareto_front`] with [`DEFAULT_FRONT_POINTS`] (1,000) points.
    fn reference_front(&self) -> Vec<Vec<f64>> {
        self.pareto_front(DEFAULT_FRONT_POINTS)
    }
}

/// Writes NaN to every objective slot and returns an infinite violation: the answer of
/// an evaluation called with buffers of the wrong length (instead of a panic).
pub(crate) fn invalid_call(objectives: &mut [f64]) -> f64 {
    objectives.fill(f64::NAN);
    f64::INFINITY
}

/// Implements [`TestProblem`] for pointers to a test problem (`&T`, `Box<T>`) by calling
/// the pointee's methods.
macro_rules! forward_test_problem {
    ($($pointer:ty),+) => {$(
        impl<T: TestProblem + ?Sized> TestProblem for $pointer {
            fn name(&self) -> String {
                (**self).name()
            }
            fn pareto_front(&self, n: usize) -> Vec<Vec<f64>> {
                (**self).pareto_front(n)
            }
            fn reference_front(&self) -> Vec<Vec<f64>> {
                (**self).reference_front()
            }
        }
    )+};
}

forward_test_problem!(&T, Box<T>);

/// The name of every test problem [`by_name`] knows.
pub const NAMES: [&str; 19] = [
    "uf1",
    "uf2",
    "uf3",
    "uf4",
    "uf5",
    "uf6",
    "uf7",
    "uf8",
    "uf9",
    "uf10",
    "zdt1",
    "zdt2",
    "zdt3",
    "zdt4",
    "zdt6",
    "dtlz2",
    "sphere",
    "rastrigin",
    "rosenbrock",
];

/// The test problem called `name` (case-insensitive, surrounding spaces ignored) with its
/// standard dimension: `"uf1"`…`"uf10"` (30 variables, CEC 2009), `"zdt1"`, `"zdt2"`,
/// `"zdt3"` (30), `"zdt4"`, `"zdt6"` (10), and `"sphere"`, `"rastrigin"`, `"rosenbrock"`
/// ([`DEFAULT_SINGLE_DIMENSION`] = 30 variables).
///
/// # Errors
/// [`Error::InvalidProblem`] naming the unknown problem and the known ones.
pub fn by_name(name: &str) -> Result<Box<dyn TestProblem>> {
    let key = name.trim().to_ascii_lowercase();
    let number = |prefix: &str| -> Option<usize> {
        let digits = key.strip_prefix(prefix)?;
        if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
            return None;
        }
        digits.parse().ok()
    };
    let unknown = || {
        Error::InvalidProblem(format!(
            "unknown test problem {name:?}: expected uf1..uf10, zdt1, zdt2, zdt3, zdt4, zdt6, \
             dtlz2, sphere, rastrigin or rosenbrock"
        ))
    };
    match key.as_str() {
        "sphere" => return Ok(Box::new(Sphere::new(DEFAULT_SINGLE_DIMENSION)?)),
        "rastrigin" => return Ok(Box::new(Rastrigin::new(DEFAULT_SINGLE_DIMENSION)?)),
        "rosenbrock" => return Ok(Box::new(Rosenbrock::new(DEFAULT_SINGLE_DIMENSION)?)),
        "dtlz2" => return Ok(Box::new(Dtlz2::standard())),
        _ => {}
    }
    if let Some(k) = number("uf") {
        return match Uf::standard(k) {
            Ok(p) => Ok(Box::new(p)),
            Err(_) => Err(unknown()),
        };
    }
    if let Some(k) = number("zdt") {
        return match Zdt::standard(k) {
            Ok(p) => Ok(Box::new(p)),
            Err(_) => Err(unknown()),
        };
    }
    Err(unknown())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solution::Solution;

    #[test]
    fn by_name_round_trips() {
        for name in NAMES {
            let p = by_name(name).unwrap();
            assert_eq!(p.name(), name);
            assert!(crate::problem::validated_bounds(&p).is_ok(), "{name}");
        }
        assert_eq!(by_name(" UF3 ").unwrap().name(), "uf3");
        for bad in ["uf0", "uf11", "zdt5", "zdt", "uf", "uf+1", "foo", ""] {
            let err = by_name(bad).err().expect(bad);
            assert!(err.to_string().contains("unknown test problem"), "{err}");
        }
    }

    #[test]
    fn constructors_reject_bad_arguments() {
        assert!(Uf::new(0, 30).is_err());
        assert!(Uf::new(11, 30).is_err());
        assert!(Uf::new(1, 2).is_err());
        assert!(Uf::new(7, 3).is_ok());
        assert!(Uf::new(8, 4).is_err());
        assert!(Uf::new(10, 5).is_ok());
        let msg = Uf::new(9, 4).unwrap_err().to_string();
        assert!(msg.contains("UF9") && msg.contains("at least 5"), "{msg}");
        assert!(Zdt::new(5, 30).is_err());
        assert!(Zdt::new(1, 1).is_err());
        assert!(Sphere::new(0).is_err());
        assert!(Rastrigin::new(1).is_ok());
        assert!(Rosenbrock::new(1).is_err());
        let msg = Rosenbrock::new(1).unwrap_err().to_string();
        assert!(
            msg.contains("rosenbrock needs at least 2 variables"),
            "{msg}"
        );
    }

    #[test]
    fn wrong_buffer_lengths_do_not_panic() {
        let p = Uf::standard(1).unwrap();
        let mut f = [0.0; 2];
        assert_eq!(p.evaluate(&[0.5; 3], &mut f), f64::INFINITY);
        assert!(f.iter().all(|v| v.is_nan()));
        let mut g = [0.0; 3];
        assert_eq!(p.evaluate(&[0.5; 30], &mut g), f64::INFINITY);
    }

    #[test]
    fn boxed_problem_evaluates_like_the_concrete_one() {
        let boxed = by_name("uf8").unwrap();
        let concrete = Uf::standard(8).unwrap();
        let x: Vec<f64> = (0..30).map(|i| 0.3 + 0.01 * i as f64).collect();
        let (mut a, mut b) = ([0.0; 3], [0.0; 3]);
        boxed.evaluate(&x, &mut a);
        concrete.evaluate(&x, &mut b);
        assert_eq!(a, b);
        let mut batch = vec![Solution::unevaluated(x.clone(), 3); 4];
        boxed.evaluate_batch(&mut batch, true).unwrap();
        assert!(batch
            .iter()
            .all(|s| s.objectives == b.to_vec() && s.violation == 0.0));
    }
}
