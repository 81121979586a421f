//! DTLZ2 with three objectives (K. Deb, L. Thiele, M. Laumanns, E. Zitzler, "Scalable test
//! problems for evolutionary multiobjective optimization", 2005): the standard
//! many-objective sphere, whose Pareto front is the positive octant of the unit sphere.

use std::f64::consts::FRAC_PI_2;

use super::front::sphere_octant;
use super::{invalid_call, TestProblem};
use crate::error::{Error, Result};
use crate::problem::Problem;

/// The distance variables of the standard DTLZ2 (`k = 10`: `n = M + k − 1 = 12`).
pub const DTLZ2_STANDARD_DIMENSION: usize = 12;

/// DTLZ2 with three objectives on `[0, 1]^n`, `n ≥ 3`:
///
/// `g = Σ_{i ≥ 3} (x_i − 0.5)²`,
/// `f1 = (1 + g) cos(x1 π/2) cos(x2 π/2)`, `f2 = (1 + g) cos(x1 π/2) sin(x2 π/2)`,
/// `f3 = (1 + g) sin(x1 π/2)`.
///
/// The Pareto set is `x_i = 0.5` for `i ≥ 3`; the front `f1² + f2² + f3² = 1`, `f ≥ 0`.
#[derive(Clone, Debug, PartialEq)]
pub struct Dtlz2 {
    dimension: usize,
}

impl Dtlz2 {
    /// DTLZ2 with `dimension` variables (at least 3).
    pub fn new(dimension: usize) -> Result<Self> {
        if dimension < 3 {
            return Err(Error::InvalidProblem(format!(
                "DTLZ2 with three objectives needs at least 3 variables, got {dimension}"
            )));
        }
        Ok(Self { dimension })
    }

    /// The standard instance: 12 variables ([`DTLZ2_STANDARD_DIMENSION`]).
    pub fn standard() -> Self {
        Self {
            dimension: DTLZ2_STANDARD_DIMENSION,
        }
    }
}

impl Problem for Dtlz2 {
    fn dimension(&self) -> usize {
        self.dimension
    }

    fn n_objectives(&self) -> usize {
        3
    }

    fn bounds(&self) -> Vec<(f64, f64)> {
        vec![(0.0, 1.0); self.dimension]
    }

    fn evaluate(&self, x: &[f64], objectives: &mut [f64]) -> f64 {
        if x.len() != self.dimension || objectives.len() != 3 {
            return invalid_call(objectives);
        }
        let g: f64 = x[2..].iter().map(|&xi| (xi - 0.5) * (xi - 0.5)).sum();
        let (s1, c1) = (x[0] * FRAC_PI_2).sin_cos();
        let (s2, c2) = (x[1] * FRAC_PI_2).sin_cos();
        objectives[0] = (1.0 + g) * c1 * c2;
        objectives[1] = (1.0 + g) * c1 * s2;
        objectives[2] = (1.0 + g) * s1;
        0.0
    }
}

impl TestProblem for Dtlz2 {
    fn name(&self) -> String {
        "dtlz2".into()
    }

    /// The unit sphere's positive octant, sampled by [`sphere_octant`].
    fn pareto_front(&self, n: usize) -> Vec<Vec<f64>> {
        sphere_octant(n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_values() {
        let p = Dtlz2::standard();
        let mut f = [0.0; 3];
        // On the Pareto set: the sphere point of (x1, x2).
        let mut x = vec![0.5; 12];
        x[0] = 0.0;
        x[1] = 0.0;
        assert_eq!(p.evaluate(&x, &mut f), 0.0);
        assert!((f[0] - 1.0).abs() < 1e-15 && f[1].abs() < 1e-15 && f[2].abs() < 1e-15);
        x[0] = 1.0;
        p.evaluate(&x, &mut f);
        assert!(f[0].abs() < 1e-15 && f[1].abs() < 1e-15 && (f[2] - 1.0).abs() < 1e-15);
        // Off the set: every objective scales by 1 + g, g = 10 * 0.25.
        let x = [vec![1.0 / 3.0, 0.5], vec![0.0; 10]].concat();
        p.evaluate(&x, &mut f);
        let r = (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt();
        assert!((r - 3.5).abs() < 1e-12, "{r}");
        assert!(
            (f[2] - 3.5 * 0.5).abs() < 1e-12,
            "sin(pi/6) = 1/2: {}",
            f[2]
        );
        assert!(Dtlz2::new(2).is_err());
        assert!(p.evaluate(&[0.5; 11], &mut f).is_infinite() && f[0].is_nan());
    }

    #[test]
    fn the_front_is_on_the_unit_sphere() {
        let front = Dtlz2::standard().pareto_front(300);
        assert!(front.len() > 250);
        for f in front {
            let r: f64 = f.iter().map(|v| v * v).sum::<f64>().sqrt();
            assert!((r - 1.0).abs() < 1e-12, "{f:?}: radius {r}");
            assert!(f.iter().all(|&v| v >= -1e-15), "{f:?}");
        }
    }
}
