//! The ZDT test problems ZDT1, ZDT2, ZDT3, ZDT4 and ZDT6.
//!
//! E. Zitzler, K. Deb and L. Thiele, "Comparison of multiobjective evolutionary
//! algorithms: empirical results", Evolutionary Computation 8(2), 173–195, 2000.
//! (ZDT5 is binary-coded and not provided.)

use super::front::{sample_pieces_2d, sqrt_curve, square_curve, Piece};
use super::{invalid_call, TestProblem};
use crate::error::{Error, Result};
use crate::problem::Problem;
use std::f64::consts::PI;

/// The `f1` intervals of ZDT3's disconnected Pareto front.
///
/// These are the standard intervals `[0, 0.0830015349] ∪ [0.1822287280, 0.2577623634] ∪
/// [0.4093136748, 0.4538821041] ∪ [0.6183967944, 0.6525117038] ∪
/// [0.8233317983, 0.8518328654]`, computed to double precision: each right end is a
/// local minimum of `h(f1) = 1 − √f1 − f1 sin(10π f1)`, and each later left end is the
/// point where `h` comes back down to the value at the previous right end. (So a left
/// end ties in `f2` with the previous right end; it is kept, as usual.)
pub const ZDT3_FRONT_INTERVALS: [(f64, f64); 5] = [
    (0.0, 0.083_001_534_926_911_63),
    (0.182_228_728_029_399_78, 0.257_762_363_387_830_2),
    (0.409_313_674_808_656_8, 0.453_882_104_088_830_2),
    (0.618_396_794_439_265_8, 0.652_511_703_804_662_5),
    (0.823_331_798_326_632_7, 0.851_832_865_436_413_9),
];

/// The smallest value of ZDT6's `f1 = 1 − exp(−4 x1) sin⁶(6π x1)` on `[0, 1]`
/// (attained at `x1 ≈ 0.0814577968799836`): the left end of ZDT6's front.
pub const ZDT6_MIN_F1: f64 = 0.280_775_318_815_369_7;

/// One of the ZDT problems (Zitzler, Deb & Thiele 2000), all with two objectives.
///
/// With `g` the distance function of the report:
///
/// - ZDT1: `f1 = x1`, `g = 1 + 9 Σ_{i≥2} x_i/(n−1)`, `f2 = g (1 − √(f1/g))`; `x ∈ [0,1]ⁿ`.
/// - ZDT2: as ZDT1 with `f2 = g (1 − (f1/g)²)`.
/// - ZDT3: as ZDT1 with `f2 = g (1 − √(f1/g) − (f1/g) sin(10π f1))`.
/// - ZDT4: `g = 1 + 10(n−1) + Σ_{i≥2} (x_i² − 10 cos(4π x_i))`, `f2` as ZDT1;
///   `x1 ∈ [0,1]`, `x_i ∈ [−5,5]`.
/// - ZDT6: `f1 = 1 − exp(−4x1) sin⁶(6π x1)`, `g = 1 + 9 (Σ_{i≥2} x_i/(n−1))^0.25`,
///   `f2 = g (1 − (f1/g)²)`; `x ∈ [0,1]ⁿ`.
///
/// Standard dimensions: 30 variables for ZDT1–3, 10 for ZDT4 and ZDT6 ([`Zdt::standard`]).
/// Unconstrained (violation `0`); a call with buffers of the wrong length writes NaN
/// and returns an infinite violation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Zdt {
    k: usize,
    dimension: usize,
}

impl Zdt {
    /// ZDT`k` (`k` in {1, 2, 3, 4, 6}) with `dimension` variables.
    ///
    /// # Errors
    /// [`Error::InvalidProblem`] for another `k` (ZDT5 is binary-coded and not provided)
    /// or fewer than 2 variables.
    pub fn new(k: usize, dimension: usize) -> Result<Zdt> {
        if !matches!(k, 1 | 2 | 3 | 4 | 6) {
            return Err(Error::InvalidProblem(format!(
                "ZDT problems available are 1, 2, 3, 4 and 6, got ZDT{k}"
            )));
        }
        if dimension < 2 {
            return Err(Error::InvalidProblem(format!(
                "ZDT{k} needs at least 2 variables, got {dimension}"
            )));
        }
        Ok(Zdt { k, dimension })
    }

    /// ZDT`k` with its standard dimension: 30 for ZDT1–3, 10 for ZDT4 and ZDT6.
    ///
    /// # Errors
    /// [`Error::InvalidProblem`] when `k` is not in {1, 2, 3, 4, 6}.
    pub fn standard(k: usize) -> Result<Zdt> {
        Zdt::new(k, if k <= 3 { 30 } else { 10 })
    }

    /// The problem number `k` of ZDT`k`.
    pub fn k(&self) -> usize {
        self.k
    }
}

impl Problem for Zdt {
    fn dimension(&self) -> usize {
        self.dimension
    }

    fn n_objectives(&self) -> usize {
        2
    }

    fn bounds(&self) -> Vec<(f64, f64)> {
        (0..self.dimension)
            .map(|i| {
                if self.k == 4 && i > 0 {
                    (-5.0, 5.0)
                } else {
                    (0.0, 1.0)
                }
            })
            .collect()
    }

    fn evaluate(&self, x: &[f64], objectives: &mut [f64]) -> f64 {
        if x.len() != self.dimension || objectives.len() != 2 {
            return invalid_call(objectives);
        }
        let rest = &x[1..];
        let m = rest.len() as f64;
        let (f1, g) = match self.k {
            4 => {
                let s: f64 = rest
                    .iter()
                    .map(|&xi| xi * xi - 10.0 * (4.0 * PI * xi).cos())
                    .sum();
                (x[0], 1.0 + 10.0 * m + s)
            }
            6 => {
                let s: f64 = rest.iter().sum();
                let f1 = 1.0 - (-4.0 * x[0]).exp() * (6.0 * PI * x[0]).sin().powi(6);
                (f1, 1.0 + 9.0 * (s / m).powf(0.25))
            }
            _ => {
                let s: f64 = rest.iter().sum();
                (x[0], 1.0 + 9.0 * s / m)
            }
        };
        let r = f1 / g;
        let h = match self.k {
            2 | 6 => 1.0 - r * r,
            3 => 1.0 - r.sqrt() - r * (10.0 * PI * f1).sin(),
            _ => 1.0 - r.sqrt(),
        };
        objectives[0] = f1;
        objectives[1] = g * h;
        0.0
    }
}

fn zdt3_curve(t: f64) -> [f64; 2] {
    // t = sqrt(f1).
    let f1 = t * t;
    [f1, 1.0 - t - f1 * (10.0 * PI * f1).sin()]
}

impl TestProblem for Zdt {
    fn name(&self) -> String {
        format!("zdt{}", self.k)
    }

    /// The analytic Pareto front (`g = 1`), `n` points evenly spaced by arc length with
    /// the ends of every piece included:
    ///
    /// - ZDT1, ZDT4: `f2 = 1 − √f1`, `f1 ∈ [0, 1]`; ZDT2: `f2 = 1 − f1²`, `f1 ∈ [0, 1]`.
    /// - ZDT3: `f2 = 1 − √f1 − f1 sin(10π f1)` on the five intervals of
    ///   [`ZDT3_FRONT_INTERVALS`].
    /// - ZDT6: `f2 = 1 − f1²`, `f1 ∈ [`[`ZDT6_MIN_F1`]`, 1]`.
    fn pareto_front(&self, n: usize) -> Vec<Vec<f64>> {
        match self.k {
            2 => sample_pieces_2d(
                &[Piece::Curve {
                    curve: square_curve,
                    t0: 0.0,
                    t1: 1.0,
                }],
                n,
            ),
            3 => {
                let pieces = ZDT3_FRONT_INTERVALS.map(|(a, b)| Piece::Curve {
                    curve: zdt3_curve,
                    t0: a.sqrt(),
                    t1: b.sqrt(),
                });
                sample_pieces_2d(&pieces, n)
            }
            6 => sample_pieces_2d(
                &[Piece::Curve {
                    curve: square_curve,
                    t0: ZDT6_MIN_F1,
                    t1: 1.0,
                }],
                n,
            ),
            _ => sample_pieces_2d(
                &[Piece::Curve {
                    curve: sqrt_curve,
                    t0: 0.0,
                    t1: 1.0,
                }],
                n,
            ),
        }
    }
}
