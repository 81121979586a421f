//! Fuzzy-membership ranking of a Pareto set (paper §3.1.3, eq. 11–12).

/// The normalised fuzzy membership of every point of a set of minimised objective
/// vectors. For each objective i, eq. 11 gives η_i = 1 at the set's minimum, 0 at its
/// maximum and linear in between (1 when the objective is constant over the set); eq. 12
/// sums η_i over the objectives and normalises over the set, so the memberships sum to 1.
/// The larger the membership, the better the compromise. Empty in, empty out.
///
/// For path planning apply it to (length, −safety), both minimised (ARCHITECTURE.md, "Reading the paper").
pub fn fuzzy_membership(points: &[&[f64]]) -> Vec<f64> {
    let n = points.len();
    if n == 0 {
        return Vec::new();
    }
    let m = points[0].len();
    let mut sums = vec![0.0; n];
    for i in 0..m {
        let (lo, hi) = points
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p[i]), hi.max(p[i]))
            });
        for (k, p) in points.iter().enumerate() {
            sums[k] += membership_eq11(p[i], lo, hi);
        }
    }
    let total: f64 = sums.iter().sum();
    if total > 0.0 {
        sums.iter().map(|s| s / total).collect()
    } else {
        vec![1.0 / n as f64; n]
    }
}

/// Eq. 11: the membership of value `v` of an objective whose set extremes are `lo`, `hi`.
fn membership_eq11(v: f64, lo: f64, hi: f64) -> f64 {
    let spread = hi.partial_cmp(&lo) == Some(std::cmp::Ordering::Greater);
    if !spread || v <= lo {
        1.0
    } else if v >= hi {
        0.0
    } else {
        (hi - v) / (hi - lo)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_computed_memberships() {
        // Points (0,10), (5,5), (10,0): η = (1,0), (0.5,0.5), (0,1) → each sums to 1.
        let pts = [[0.0, 10.0], [5.0, 5.0], [10.0, 0.0]];
        let refs: Vec<&[f64]> = pts.iter().map(|p| p.as_slice()).collect();
        let mu = fuzzy_membership(&refs);
        for v in &mu {
            assert!((v - 1.0 / 3.0).abs() < 1e-12);
        }
        // (0,10), (2,4), (10,0): η sums 1, 0.8+0.6=1.4, 1 → total 3.4.
        let pts = [[0.0, 10.0], [2.0, 4.0], [10.0, 0.0]];
        let refs: Vec<&[f64]> = pts.iter().map(|p| p.as_slice()).collect();
        let mu = fuzzy_membership(&refs);
        assert!((mu[1] - 1.4 / 3.4).abs() < 1e-12);
        assert!((mu.iter().sum::<f64>() - 1.0).abs() < 1e-12);
    }

    /// Eq. 11 with extremes away from 0: η = (f_max − f) / (f_max − f_min).
    #[test]
    fn memberships_with_offset_extremes() {
        // f1 in [1, 3]: η1 = 1, 0.5, 0; f2 in [1, 4]: η2 = 0, 1/3, 1.
        let pts = [[1.0, 4.0], [2.0, 3.0], [3.0, 1.0]];
        let refs: Vec<&[f64]> = pts.iter().map(|p| p.as_slice()).collect();
        let m = fuzzy_membership(&refs);
        let total = 1.0 + (0.5 + 1.0 / 3.0) + 1.0;
        for (got, want) in m
            .iter()
            .zip([1.0 / total, (0.5 + 1.0 / 3.0) / total, 1.0 / total])
        {
            assert!((got - want).abs() < 1e-12, "{m:?}");
        }
    }

    #[test]
    fn single_point_and_empty() {
        assert_eq!(fuzzy_membership(&[&[3.0, 4.0]]), vec![1.0]);
        assert!(fuzzy_membership(&[]).is_empty());
    }
}
