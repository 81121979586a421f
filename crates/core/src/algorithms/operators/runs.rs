//! Coupled moves: the neighbourhood moves of eq. 2 and eq. 13 applied to a contiguous run
//! of coordinates at once, for problems whose coordinates are ordered (a route's
//! waypoints one after another), so that a stretch of the solution moves together
//! instead of one coordinate at a time.

use crate::rng::Rng;
use rand::RngExt;
use serde::{Deserialize, Serialize};
use std::ops::Range;

/// How the step of a coupled move is spread over its run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RunTaper {
    /// Every coordinate of the run takes the whole step.
    #[default]
    Flat,
    /// The step is weighted by a raised cosine, `w_i = sin²(π (i + 1) / (L + 1))` for the
    /// run's `i`-th of `L` coordinates: largest in the middle, small at both ends, so the
    /// run blends into the coordinates beside it (a smooth bump along a route).
    Cosine,
}

impl RunTaper {
    /// The weight of the `i`-th of `len` coordinates of a run (`i < len`), in `(0, 1]`.
    #[inline]
    pub fn weight(self, i: usize, len: usize) -> f64 {
        match self {
            RunTaper::Flat => 1.0,
            RunTaper::Cosine => {
                let s = (std::f64::consts::PI * (i + 1) as f64 / (len + 1) as f64).sin();
                s * s
            }
        }
    }
}

/// A contiguous run of coordinates inside `first..d`: its length `L` is drawn
/// log-uniformly from `1..=longest` (`P(L = l) ∝ ln((l + 1) / l)`, so short runs are
/// common and every scale up to `longest` is tried), where `longest` is
/// `⌈share · (d − first)⌉` (at least 1), then its start uniformly. `None`, with no draw,
/// when `first >= d` (no ordered coordinates). Two draws otherwise.
pub fn draw_run(first: usize, d: usize, share: f64, rng: &mut Rng) -> Option<Range<usize>> {
    let m = d.checked_sub(first).filter(|&m| m > 0)?;
    let longest = ((share * m as f64).ceil() as usize).clamp(1, m);
    let u: f64 = rng.random();
    let len = (((longest + 1) as f64).powf(u).floor() as usize).clamp(1, longest);
    let start = first + rng.random_range(0..=m - len);
    Some(start..start + len)
}

/// Eq. 2 on a run: `v_j = x_j + w_i φ (x_j − k_j)` for the run's coordinates `j` (the
/// `i`-th of them weighted by `taper`), one `φ ~ U(−1, 1)` for the whole run, clamped
/// into the box. `v` must start as a copy of `x`; coordinates outside the run keep it.
/// One draw.
pub fn abc_run_move(
    v: &mut [f64],
    x: &[f64],
    neighbour: &[f64],
    run: Range<usize>,
    taper: RunTaper,
    bounds: &[(f64, f64)],
    rng: &mut Rng,
) {
    let phi: f64 = rng.random_range(-1.0..=1.0);
    let len = run.len();
    for (i, j) in run.enumerate() {
        let step = taper.weight(i, len) * phi * (x[j] - neighbour[j]);
        v[j] = (x[j] + step).clamp(bounds[j].0, bounds[j].1);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn runs_are_contiguous_inside_the_ordered_coordinates_and_take_every_length() {
        let mut rng = Rng::seed_from_u64(11);
        let (first, d) = (1, 41);
        let mut seen = [0usize; 41];
        for _ in 0..20_000 {
            let r = draw_run(first, d, 0.5, &mut rng).expect("ordered coordinates");
            assert!(r.start >= first && r.end <= d && !r.is_empty(), "{r:?}");
            assert!(r.len() <= 20, "{r:?}");
            seen[r.len()] += 1;
        }
        assert!(seen[1..=20].iter().all(|&c| c > 0), "{seen:?}");
        // Log-uniform: a run of 1 is about ln 2 / ln 21 of the draws, one of 20 ln(21/20) / ln 21.
        assert!(seen[1] > 3 * seen[20], "{seen:?}");
        assert_eq!(draw_run(5, 5, 0.5, &mut rng), None);
        assert_eq!(draw_run(0, 1, 1.0, &mut rng), Some(0..1));
    }

    #[test]
    fn a_run_move_changes_the_run_only_within_the_box() {
        let mut rng = Rng::seed_from_u64(5);
        let d = 30;
        let bounds: Vec<(f64, f64)> = (0..d).map(|j| (-1.0 - j as f64 * 0.1, 2.0)).collect();
        for taper in [RunTaper::Flat, RunTaper::Cosine] {
            for _ in 0..2000 {
                let x: Vec<f64> = bounds
                    .iter()
                    .map(|&(lo, hi)| lo + rng.random::<f64>() * (hi - lo))
                    .collect();
                let k: Vec<f64> = bounds
                    .iter()
                    .map(|&(lo, hi)| lo + rng.random::<f64>() * (hi - lo))
                    .collect();
                let run = draw_run(2, d, 1.0, &mut rng).expect("run");
                let mut v = x.clone();
                abc_run_move(&mut v, &x, &k, run.clone(), taper, &bounds, &mut rng);
                for j in 0..d {
                    assert!(v[j] >= bounds[j].0 && v[j] <= bounds[j].1);
                    if !run.contains(&j) {
                        assert_eq!(v[j], x[j], "coordinate {j} outside {run:?}");
                    }
                }
            }
        }
    }

    #[test]
    fn a_flat_run_takes_one_step_factor_and_a_cosine_run_a_bump() {
        let mut rng = Rng::seed_from_u64(9);
        let bounds = vec![(-100.0, 100.0); 8];
        let x = vec![1.0; 8];
        let k = vec![0.0; 8];
        let mut v = x.clone();
        abc_run_move(&mut v, &x, &k, 2..7, RunTaper::Flat, &bounds, &mut rng);
        let step = v[2] - x[2];
        assert!(step.abs() <= 1.0);
        assert!(
            v[2..7].iter().all(|&vj| (vj - x[2] - step).abs() < 1e-15),
            "{v:?}"
        );
        let mut w = x.clone();
        abc_run_move(&mut w, &x, &k, 2..7, RunTaper::Cosine, &bounds, &mut rng);
        let s: Vec<f64> = w[2..7].iter().map(|&wj| wj - 1.0).collect();
        // Symmetric, largest in the middle, the middle taking the whole step.
        assert!(
            (s[0] - s[4]).abs() < 1e-12 && (s[1] - s[3]).abs() < 1e-12,
            "{s:?}"
        );
        assert!(
            s[2].abs() >= s[1].abs() && s[1].abs() >= s[0].abs(),
            "{s:?}"
        );
        assert!((RunTaper::Cosine.weight(2, 5) - 1.0).abs() < 1e-12);
        assert!((RunTaper::Cosine.weight(0, 1) - 1.0).abs() < 1e-12);
    }
}
