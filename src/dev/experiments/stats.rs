//! Statistics for comparing algorithms over runs: the Wilcoxon rank-sum test.

/// Two-sided p-value of the Wilcoxon rank-sum (Mann–Whitney U) test of samples `a` and
/// `b`: normal approximation with tie correction and continuity correction (as
/// `scipy.stats.mannwhitneyu(a, b, method="asymptotic")`). NaN when a sample is empty or
/// every value is tied.
pub fn rank_sum_p_value(a: &[f64], b: &[f64]) -> f64 {
    let (n1, n2) = (a.len() as f64, b.len() as f64);
    if a.is_empty() || b.is_empty() {
        return f64::NAN;
    }
    let mut all: Vec<(f64, usize)> = a
        .iter()
        .map(|&v| (v, 0))
        .chain(b.iter().map(|&v| (v, 1)))
        .collect();
    all.sort_by(|x, y| x.0.total_cmp(&y.0));
    let n = all.len();
    let mut rank_sum_a = 0.0;
    let mut tie_term = 0.0;
    let mut i = 0;
    while i < n {
        let mut j = i;
        while j + 1 < n && all[j + 1].0 == all[i].0 {
            j += 1;
        }
        let rank = (i + j) as f64 / 2.0 + 1.0;
        let t = (j - i + 1) as f64;
        tie_term += t * t * t - t;
        rank_sum_a += all[i..=j].iter().filter(|x| x.1 == 0).count() as f64 * rank;
        i = j + 1;
    }
    let u = rank_sum_a - n1 * (n1 + 1.0) / 2.0;
    let mean = n1 * n2 / 2.0;
    let total = n1 + n2;
    let variance = n1 * n2 / 12.0 * ((total + 1.0) - tie_term / (total * (total - 1.0)));
    if variance.is_nan() || variance <= 0.0 {
        return f64::NAN;
    }
    let z = ((u - mean).abs() - 0.5).max(0.0) / variance.sqrt();
    (2.0 * normal_upper_tail(z)).min(1.0)
}

/// P(Z > z) for a standard normal Z, via the complementary error function.
fn normal_upper_tail(z: f64) -> f64 {
    0.5 * erfc(z / std::f64::consts::SQRT_2)
}

/// The complementary error function (Numerical Recipes' Chebyshev fit `erfcc`,
/// relative error below 1.2e-7 everywhere).
fn erfc(x: f64) -> f64 {
    let z = x.abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let poly = -z * z - 1.265_512_23
        + t * (1.000_023_68
            + t * (0.374_091_96
                + t * (0.096_784_18
                    + t * (-0.186_288_06
                        + t * (0.278_868_07
                            + t * (-1.135_203_98
                                + t * (1.488_515_87 + t * (-0.822_152_23 + t * 0.170_872_77))))))));
    let r = t * poly.exp();
    if x >= 0.0 {
        r
    } else {
        2.0 - r
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn separated_samples_match_scipy() {
        // scipy.stats.mannwhitneyu([1,2,3,4,5], [6,7,8,9,10], method="asymptotic"):
        // U = 0, z = (12.5 - 0.5) / sqrt(25 * 11 / 12), p = 0.012185...
        let p = rank_sum_p_value(&[1.0, 2.0, 3.0, 4.0, 5.0], &[6.0, 7.0, 8.0, 9.0, 10.0]);
        assert!((p - 0.012_185_4).abs() < 1e-5, "{p}");
    }

    /// Ties within and across the samples (values shared by `a` and `b`, i.e. zero
    /// differences a_i - b_j): the tie-corrected variance decides the p-value. Expected
    /// values computed independently in python3 (no scipy on this machine) from the
    /// formula scipy's `mannwhitneyu(a, b, method="asymptotic")` uses, by a different
    /// route than the code: U by counting pairs (1 for a_i > b_j, 1/2 for a_i = b_j),
    /// T = sum(t^3 - t) over the tie groups of the pooled sample,
    /// var = n1 n2 / 12 ((N + 1) - T / (N (N - 1))), z = (|U - n1 n2 / 2| - 1/2) / sqrt(var),
    /// p = erfc(z / sqrt 2) with `math.erfc`:
    /// - a = [1, 2, 2, 3, 3, 3, 5, 7], b = [2, 3, 4, 4, 5, 6, 7, 8]: U = 16.5, T = 102,
    ///   var = 88.4, z = 1.595384, p = 0.1106265 (0.1151837 without the tie correction,
    ///   0.0992372 without the continuity correction);
    /// - a = [0.5 x4, 1.0 x2], b = [1.0 x2, 1.5 x4]: U = 2, T = 180, var = 34.90909,
    ///   p = 0.0087060 (0.0130652 without the tie correction);
    /// - a = [1, 1, 1, 2, 2], b = [1, 2, 2, 2, 3]: U = 6.5, T = 180, var = 18.75,
    ///   p = 0.2040239 (0.2505921 without the tie correction).
    #[test]
    fn ties_and_zero_differences_match_the_tie_corrected_formula() {
        let cases: [(&[f64], &[f64], f64); 3] = [
            (
                &[1.0, 2.0, 2.0, 3.0, 3.0, 3.0, 5.0, 7.0],
                &[2.0, 3.0, 4.0, 4.0, 5.0, 6.0, 7.0, 8.0],
                0.110_626_48,
            ),
            (
                &[0.5, 0.5, 0.5, 0.5, 1.0, 1.0],
                &[1.0, 1.0, 1.5, 1.5, 1.5, 1.5],
                0.008_706_02,
            ),
            (
                &[1.0, 1.0, 1.0, 2.0, 2.0],
                &[1.0, 2.0, 2.0, 2.0, 3.0],
                0.204_023_87,
            ),
        ];
        for (a, b, expected) in cases {
            for p in [rank_sum_p_value(a, b), rank_sum_p_value(b, a)] {
                // erfc's fit is good to 1.2e-7 relative; the corrections move p by > 4e-3.
                assert!(
                    (p - expected).abs() < 1e-6,
                    "{a:?} {b:?}: {p} != {expected}"
                );
            }
        }
    }

    #[test]
    fn identical_samples_are_not_significant() {
        let a = [1.0, 2.0, 3.0, 4.0];
        assert!((rank_sum_p_value(&a, &a) - 1.0).abs() < 1e-12);
        assert!(rank_sum_p_value(&[1.0, 1.0], &[1.0, 1.0]).is_nan());
        assert!(rank_sum_p_value(&[], &[1.0]).is_nan());
    }

    #[test]
    fn erfc_known_values() {
        assert!((erfc(0.0) - 1.0).abs() < 1e-7);
        assert!((erfc(1.0) - 0.157_299_207).abs() < 1e-7);
        assert!((erfc(-1.0) - 1.842_700_793).abs() < 1e-7);
    }
}
