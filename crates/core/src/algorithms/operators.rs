//! Variation operators and random draws shared by the optimizers.

use crate::rng::Rng;
use rand::RngExt;

mod runs;

pub use runs::{abc_run_move, draw_run, RunTaper};

/// A uniformly random point in the box (paper eq. 1): `x_j = lo_j + U(0,1) (hi_j − lo_j)`.
pub fn random_point(bounds: &[(f64, f64)], rng: &mut Rng) -> Vec<f64> {
    bounds
        .iter()
        .map(|&(lo, hi)| lo + rng.random::<f64>() * (hi - lo))
        .collect()
}

/// Overwrites `x` with a uniformly random point of the box (eq. 1), without allocating.
pub fn randomize(x: &mut [f64], bounds: &[(f64, f64)], rng: &mut Rng) {
    for (v, &(lo, hi)) in x.iter_mut().zip(bounds) {
        *v = lo + rng.random::<f64>() * (hi - lo);
    }
}

/// Clamps every coordinate of `x` into its bound (`lo <= hi`, as validated bounds are).
/// The same values as `f64::clamp` (NaN stays NaN), written without its check of the
/// bounds so that the loop vectorises.
#[inline]
pub fn clamp_to_bounds(x: &mut [f64], bounds: &[(f64, f64)]) {
    for (v, &(lo, hi)) in x.iter_mut().zip(bounds) {
        let mut c = *v;
        if c < lo {
            c = lo;
        }
        if c > hi {
            c = hi;
        }
        *v = c;
    }
}

/// A uniformly random index in `0..n` different from `exclude` (`n >= 2`).
#[inline]
pub fn index_other_than(n: usize, exclude: usize, rng: &mut Rng) -> usize {
    debug_assert!(n >= 2);
    let k = rng.random_range(0..n - 1);
    if k >= exclude {
        k + 1
    } else {
        k
    }
}

/// A point uniformly distributed on the 2-simplex: `(r1, r2, r3) >= 0`, `r1+r2+r3 = 1`
/// (paper eq. 13's weights; ARCHITECTURE.md, "Reading the paper").
#[inline]
pub fn simplex3(rng: &mut Rng) -> [f64; 3] {
    let (a, b): (f64, f64) = (rng.random(), rng.random());
    let (lo, hi) = if a < b { (a, b) } else { (b, a) };
    [lo, hi - lo, 1.0 - hi]
}

/// Roulette-wheel selection: an index drawn with probability proportional to `weights`
/// (non-negative, not all zero; all zero gives a uniform draw).
pub fn roulette(weights: &[f64], total: f64, rng: &mut Rng) -> usize {
    if total.is_nan() || total <= 0.0 {
        return rng.random_range(0..weights.len());
    }
    let mut r = rng.random::<f64>() * total;
    for (i, w) in weights.iter().enumerate() {
        r -= w;
        if r < 0.0 {
            return i;
        }
    }
    weights.len() - 1
}

/// The classic ABC neighbourhood move (paper eq. 2, Karaboga 2005) on `dims` randomly
/// chosen coordinates: `v_j = x_j + φ (x_j − k_j)`, `φ ~ U(−1, 1)`, clamped into the box.
/// `v` must start as a copy of `x`.
pub fn abc_move(
    v: &mut [f64],
    x: &[f64],
    neighbour: &[f64],
    dims: usize,
    bounds: &[(f64, f64)],
    rng: &mut Rng,
) {
    let d = x.len();
    for _ in 0..dims.max(1) {
        let j = rng.random_range(0..d);
        let phi: f64 = rng.random_range(-1.0..=1.0);
        v[j] = (x[j] + phi * (x[j] - neighbour[j])).clamp(bounds[j].0, bounds[j].1);
    }
}

/// Eq. 2 with a modification rate (Akay & Karaboga 2012): one random coordinate always
/// changes and every other with probability `rate`, each changed coordinate by
/// `v_j = x_j + φ_j (x_j − k_j)` with its own `φ_j ~ U(−1, 1)`, clamped into the box.
/// `v` must start as a copy of `x`. Returns how many coordinates were changed.
pub fn abc_move_rate(
    v: &mut [f64],
    x: &[f64],
    neighbour: &[f64],
    rate: f64,
    bounds: &[(f64, f64)],
    rng: &mut Rng,
) -> usize {
    let d = x.len();
    let forced = rng.random_range(0..d);
    if rate <= 0.0 {
        // One coordinate, and no draw per coordinate (the loop below would skip the rest).
        let phi: f64 = rng.random_range(-1.0..=1.0);
        let j = forced;
        v[j] = (x[j] + phi * (x[j] - neighbour[j])).clamp(bounds[j].0, bounds[j].1);
        return 1;
    }
    let mut changed = 0;
    for j in 0..d {
        if j != forced && rng.random::<f64>() >= rate {
            continue;
        }
        let phi: f64 = rng.random_range(-1.0..=1.0);
        v[j] = (x[j] + phi * (x[j] - neighbour[j])).clamp(bounds[j].0, bounds[j].1);
        changed += 1;
    }
    changed
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn simplex_sums_to_one() {
        let mut rng = Rng::seed_from_u64(7);
        for _ in 0..1000 {
            let r = simplex3(&mut rng);
            assert!(r.iter().all(|&v| v >= 0.0));
            assert!((r.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn index_other_than_never_returns_excluded() {
        let mut rng = Rng::seed_from_u64(1);
        for _ in 0..1000 {
            assert_ne!(index_other_than(3, 1, &mut rng), 1);
        }
    }

    #[test]
    fn random_points_stay_in_the_box() {
        let mut rng = Rng::seed_from_u64(3);
        let bounds = [(0.0, 1.0), (-2.0, 5.0)];
        for _ in 0..100 {
            let x = random_point(&bounds, &mut rng);
            assert!((0.0..=1.0).contains(&x[0]) && (-2.0..=5.0).contains(&x[1]));
        }
    }
}
