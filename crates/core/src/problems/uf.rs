//! The unconstrained CEC 2009 test problems UF1–UF10.
//!
//! Q. Zhang, A. Zhou, S. Zhao, P. N. Suganthan, W. Liu and S. Tiwari, "Multiobjective
//! optimization test instances for the CEC 2009 special session and competition",
//! technical report CES-487, University of Essex, 2008 (revised 2009). The formulas,
//! bounds and the order of floating-point operations follow pagmo2's `cec2009` problem,
//! which matches the report (jMetalPy's UF2 and UF3 are known to differ from it); the
//! values agree with pygmo's to about `1e-15` relative.

use super::front::{
    line_curve, sample_pieces_2d, simplex_lattice, sphere_octant, sqrt_curve, square_curve, Piece,
};
use super::{invalid_call, TestProblem};
use crate::error::{Error, Result};
use crate::problem::Problem;
use std::f64::consts::PI;

/// One of the CEC 2009 unconstrained problems UF1–UF10 (Zhang et al. 2009).
///
/// UF1–UF7 have two objectives and need at least 3 variables; UF8–UF10 have three
/// objectives and need at least 5. The competition used 30 variables
/// ([`Uf::standard`]). Bounds (report, Table 1 / pagmo2):
///
/// | problem | `x1` | `x2` | `x3..xn` |
/// |---|---|---|---|
/// | UF1, UF2, UF5, UF6, UF7 | `[0, 1]` | `[-1, 1]` | `[-1, 1]` |
/// | UF3 | `[0, 1]` | `[0, 1]` | `[0, 1]` |
/// | UF4 | `[0, 1]` | `[-2, 2]` | `[-2, 2]` |
/// | UF8, UF9, UF10 | `[0, 1]` | `[0, 1]` | `[-2, 2]` |
///
/// The problems are unconstrained: [`Problem::evaluate`] returns violation `0`. Called
/// with a decision vector or an objective buffer of the wrong length it writes NaN to
/// the objectives and returns an infinite violation instead of panicking.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Uf {
    k: usize,
    dimension: usize,
}

impl Uf {
    /// The number of variables used by the CEC 2009 competition.
    pub const STANDARD_DIMENSION: usize = 30;

    /// UF`k` with `dimension` variables.
    ///
    /// # Errors
    /// [`Error::InvalidProblem`] when `k` is not in `1..=10`, when `dimension < 3` for
    /// UF1–UF7, or when `dimension < 5` for UF8–UF10 (every objective needs at least one
    /// distance variable).
    pub fn new(k: usize, dimension: usize) -> Result<Uf> {
        if !(1..=10).contains(&k) {
            return Err(Error::InvalidProblem(format!(
                "CEC 2009 UF problems are numbered 1 to 10, got UF{k}"
            )));
        }
        let minimum = if k <= 7 { 3 } else { 5 };
        if dimension < minimum {
            return Err(Error::InvalidProblem(format!(
                "UF{k} needs at least {minimum} variables, got {dimension}"
            )));
        }
        Ok(Uf { k, dimension })
    }

    /// UF`k` with the competition's 30 variables.
    ///
    /// # Errors
    /// [`Error::InvalidProblem`] when `k` is not in `1..=10`.
    pub fn standard(k: usize) -> Result<Uf> {
        Uf::new(k, Self::STANDARD_DIMENSION)
    }

    /// The problem number `k` of UF`k` (`1..=10`).
    pub fn k(&self) -> usize {
        self.k
    }

    fn two_objective(&self, x: &[f64], f: &mut [f64]) {
        let n = self.dimension as f64;
        let x0 = x[0];
        let (mut sum1, mut sum2) = (0.0, 0.0);
        let (mut prod1, mut prod2) = (1.0, 1.0);
        let (mut count1, mut count2) = (0.0, 0.0);
        for (idx, &xj) in x.iter().enumerate().skip(1) {
            let j = (idx + 1) as f64;
            let even = (idx + 1) % 2 == 0;
            // The term added to the odd (J1) or even (J2) group, and the UF3/UF6 product.
            let (term, product) = match self.k {
                1 | 7 => {
                    let y = xj - (6.0 * PI * x0 + j * PI / n).sin();
                    (y * y, 1.0)
                }
                2 => {
                    let a = 0.3 * x0 * (x0 * (24.0 * PI * x0 + 4.0 * j * PI / n).cos() + 2.0);
                    let phase = 6.0 * PI * x0 + j * PI / n;
                    let y = if even {
                        xj - a * phase.sin()
                    } else {
                        xj - a * phase.cos()
                    };
                    (y * y, 1.0)
                }
                3 => {
                    let y = xj - x0.powf(0.5 * (1.0 + 3.0 * (j - 2.0) / (n - 2.0)));
                    (y * y, (20.0 * y * PI / j.sqrt()).cos())
                }
                4 => {
                    let y = xj - (6.0 * PI * x0 + j * PI / n).sin();
                    (y.abs() / (1.0 + (2.0 * y.abs()).exp()), 1.0)
                }
                5 => {
                    let y = xj - (6.0 * PI * x0 + j * PI / n).sin();
                    (2.0 * y * y - (4.0 * PI * y).cos() + 1.0, 1.0)
                }
                _ => {
                    // UF6
                    let y = xj - (6.0 * PI * x0 + j * PI / n).sin();
                    (y * y, (20.0 * y * PI / j.sqrt()).cos())
                }
            };
            if even {
                sum2 += term;
                prod2 *= product;
                count2 += 1.0;
            } else {
                sum1 += term;
                prod1 *= product;
                count1 += 1.0;
            }
        }
        match self.k {
            1 | 2 => {
                f[0] = x0 + 2.0 * sum1 / count1;
                f[1] = 1.0 - x0.sqrt() + 2.0 * sum2 / count2;
            }
            3 => {
                f[0] = x0 + 2.0 * (4.0 * sum1 - 2.0 * prod1 + 2.0) / count1;
                f[1] = 1.0 - x0.sqrt() + 2.0 * (4.0 * sum2 - 2.0 * prod2 + 2.0) / count2;
            }
            4 => {
                f[0] = x0 + 2.0 * sum1 / count1;
                f[1] = 1.0 - x0 * x0 + 2.0 * sum2 / count2;
            }
            5 => {
                let (big_n, eps) = (10.0, 0.1);
                let h = (0.5 / big_n + eps) * (2.0 * big_n * PI * x0).sin().abs();
                f[0] = x0 + h + 2.0 * sum1 / count1;
                f[1] = 1.0 - x0 + h + 2.0 * sum2 / count2;
            }
            6 => {
                let (big_n, eps) = (2.0, 0.1);
                let h = (2.0 * (0.5 / big_n + eps) * (2.0 * big_n * PI * x0).sin()).max(0.0);
                f[0] = x0 + h + 2.0 * (4.0 * sum1 - 2.0 * prod1 + 2.0) / count1;
                f[1] = 1.0 - x0 + h + 2.0 * (4.0 * sum2 - 2.0 * prod2 + 2.0) / count2;
            }
            _ => {
                // UF7
                let y = x0.powf(0.2);
                f[0] = y + 2.0 * sum1 / count1;
                f[1] = 1.0 - y + 2.0 * sum2 / count2;
            }
        }
    }

    fn three_objective(&self, x: &[f64], f: &mut [f64]) {
        let n = self.dimension as f64;
        let (x0, x1) = (x[0], x[1]);
        let (mut sum1, mut sum2, mut sum3) = (0.0, 0.0, 0.0);
        let (mut count1, mut count2, mut count3) = (0.0, 0.0, 0.0);
        for (idx, &xj) in x.iter().enumerate().skip(2) {
            let j = idx + 1;
            let y = xj - 2.0 * x1 * (2.0 * PI * x0 + j as f64 * PI / n).sin();
            let term = if self.k == 10 {
                4.0 * y * y - (8.0 * PI * y).cos() + 1.0
            } else {
                y * y
            };
            match j % 3 {
                1 => {
                    sum1 += term;
                    count1 += 1.0;
                }
                2 => {
                    sum2 += term;
                    count2 += 1.0;
                }
                _ => {
                    sum3 += term;
                    count3 += 1.0;
                }
            }
        }
        if self.k == 9 {
            let eps = 0.1;
            let y = ((1.0 + eps) * (1.0 - 4.0 * (2.0 * x0 - 1.0) * (2.0 * x0 - 1.0))).max(0.0);
            f[0] = 0.5 * (y + 2.0 * x0) * x1 + 2.0 * sum1 / count1;
            f[1] = 0.5 * (y - 2.0 * x0 + 2.0) * x1 + 2.0 * sum2 / count2;
            f[2] = 1.0 - x1 + 2.0 * sum3 / count3;
        } else {
            f[0] = (0.5 * PI * x0).cos() * (0.5 * PI * x1).cos() + 2.0 * sum1 / count1;
            f[1] = (0.5 * PI * x0).cos() * (0.5 * PI * x1).sin() + 2.0 * sum2 / count2;
            f[2] = (0.5 * PI * x0).sin() + 2.0 * sum3 / count3;
        }
    }
}

impl Problem for Uf {
    fn dimension(&self) -> usize {
        self.dimension
    }

    fn n_objectives(&self) -> usize {
        if self.k <= 7 {
            2
        } else {
            3
        }
    }

    fn bounds(&self) -> Vec<(f64, f64)> {
        (0..self.dimension)
            .map(|i| match (self.k, i) {
                (_, 0) => (0.0, 1.0),
                (3, _) => (0.0, 1.0),
                (4, _) => (-2.0, 2.0),
                (8..=10, 1) => (0.0, 1.0),
                (8..=10, _) => (-2.0, 2.0),
                _ => (-1.0, 1.0),
            })
            .collect()
    }

    fn evaluate(&self, x: &[f64], objectives: &mut [f64]) -> f64 {
        if x.len() != self.dimension || objectives.len() != self.n_objectives() {
            return invalid_call(objectives);
        }
        if self.k <= 7 {
            self.two_objective(x, objectives);
        } else {
            self.three_objective(x, objectives);
        }
        0.0
    }
}

/// UF9's front: the plane `f1 + f2 + f3 = 1` where `f1 <= (1 - f3)/4` or
/// `f1 >= 3(1 - f3)/4`; with `f1 = i/H`, `1 - f3 = (i + j)/H`.
fn uf9_keep(i: usize, j: usize, _h: usize) -> bool {
    3 * i <= j || i >= 3 * j
}

impl TestProblem for Uf {
    fn name(&self) -> String {
        format!("uf{}", self.k)
    }

    /// The analytic Pareto front of the CEC 2009 report:
    ///
    /// - UF1, UF2, UF3: `f2 = 1 − √f1`, `f1 ∈ [0, 1]`; UF4: `f2 = 1 − f1²`;
    ///   UF7: `f2 = 1 − f1`: `n` points evenly spaced by arc length, both ends included.
    /// - UF5: the 21 points `f1 = i/20`, `f2 = 1 − f1`, `i = 0..=20` (N = 10), whatever `n`
    ///   (none when `n = 0`).
    /// - UF6: `f2 = 1 − f1` for `f1 ∈ {0} ∪ [1/4, 1/2] ∪ [3/4, 1]` (N = 2): `n` points,
    ///   the isolated `(0, 1)` and the two segments evenly sampled with their ends.
    /// - UF8, UF10: the octant `f1² + f2² + f3² = 1`, `f ≥ 0`: about `n` points on rings
    ///   of equal spacing ([`sphere_octant`]).
    /// - UF9: the two pieces of the plane `f1 + f2 + f3 = 1` with `0 ≤ f1 ≤ (1 − f3)/4`
    ///   or `3(1 − f3)/4 ≤ f1 ≤ 1 − f3`: about `n` points of a triangular lattice.
    fn pareto_front(&self, n: usize) -> Vec<Vec<f64>> {
        match self.k {
            1..=3 => sample_pieces_2d(
                &[Piece::Curve {
                    curve: sqrt_curve,
                    t0: 0.0,
                    t1: 1.0,
                }],
                n,
            ),
            4 => sample_pieces_2d(
                &[Piece::Curve {
                    curve: square_curve,
                    t0: 0.0,
                    t1: 1.0,
                }],
                n,
            ),
            5 => {
                if n == 0 {
                    return Vec::new();
                }
                (0..=20)
                    .map(|i| {
                        let f1 = i as f64 / 20.0;
                        vec![f1, 1.0 - f1]
                    })
                    .collect()
            }
            6 => sample_pieces_2d(
                &[
                    Piece::Point([0.0, 1.0]),
                    Piece::Curve {
                        curve: line_curve,
                        t0: 0.25,
                        t1: 0.5,
                    },
                    Piece::Curve {
                        curve: line_curve,
                        t0: 0.75,
                        t1: 1.0,
                    },
                ],
                n,
            ),
            7 => sample_pieces_2d(
                &[Piece::Curve {
                    curve: line_curve,
                    t0: 0.0,
                    t1: 1.0,
                }],
                n,
            ),
            9 => simplex_lattice(n, uf9_keep),
            _ => sphere_octant(n),
        }
    }
}
