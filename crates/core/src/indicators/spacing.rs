//! Schott's spacing.

use super::common_dimension;

/// Schott's spacing (J. R. Schott, "Fault tolerant design using single and
/// multicriteria genetic algorithm optimization", MSc thesis, MIT, 1995):
///
/// `S = sqrt( Σ_i (d̄ − d_i)² / (|A| − 1) )`, `d_i = min_{j ≠ i} Σ_k |f_k(i) − f_k(j)|`,
///
/// with `d̄` the mean of the `d_i` (nearest-neighbour distances in the L1 norm). `0`
/// means evenly spaced neighbours. Never panics: fewer than two points give `0.0`;
/// vectors of different lengths give NaN.
pub fn spacing<A: AsRef<[f64]>>(set: &[A]) -> f64 {
    if set.len() < 2 {
        return 0.0;
    }
    let none: [&[f64]; 0] = [];
    if common_dimension(set, &none).is_none() {
        return f64::NAN;
    }
    let d: Vec<f64> = set
        .iter()
        .enumerate()
        .map(|(i, p)| {
            set.iter()
                .enumerate()
                .filter(|&(j, _)| j != i)
                .map(|(_, q)| {
                    p.as_ref()
                        .iter()
                        .zip(q.as_ref())
                        .map(|(a, b)| (a - b).abs())
                        .sum::<f64>()
                })
                .fold(f64::INFINITY, f64::min)
        })
        .collect();
    let n = d.len() as f64;
    let mean = d.iter().sum::<f64>() / n;
    (d.iter().map(|di| (mean - di) * (mean - di)).sum::<f64>() / (n - 1.0)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn evenly_spaced_points_have_zero_spacing() {
        let set: Vec<[f64; 2]> = (0..=10)
            .map(|i| [i as f64 / 10.0, 1.0 - i as f64 / 10.0])
            .collect();
        assert!(spacing(&set).abs() < 1e-12);
    }

    #[test]
    fn hand_computed_spacing() {
        // 1-D points 0, 1, 3: nearest L1 distances 1, 1, 2; mean 4/3;
        // S = sqrt(((1/3)² + (1/3)² + (2/3)²) / 2) = sqrt(1/3).
        let set = [[0.0], [1.0], [3.0]];
        assert!((spacing(&set) - (1.0f64 / 3.0).sqrt()).abs() < 1e-15);
    }

    #[test]
    fn edge_cases() {
        let one = [[1.0, 2.0]];
        assert_eq!(spacing(&one), 0.0);
        let empty: [[f64; 2]; 0] = [];
        assert_eq!(spacing(&empty), 0.0);
        let bad = vec![vec![0.0, 1.0], vec![1.0]];
        assert!(spacing(&bad).is_nan());
    }
}
