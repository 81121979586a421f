//! Crowding distance (Deb et al. 2002; paper §3.1.2, Figure 2).

/// The crowding distance of every point of `points` (objective vectors of one front):
/// for each objective, the normalised gap between a point's two neighbours in that
/// objective, summed over objectives. The boundary points of every objective get
/// `f64::INFINITY`; a front of one or two points is all infinite.
#[allow(clippy::needless_range_loop)] // `k` indexes the inner objective vectors
pub fn crowding_distance(points: &[&[f64]]) -> Vec<f64> {
    let n = points.len();
    let mut distance = vec![0.0; n];
    if n <= 2 {
        distance.iter_mut().for_each(|d| *d = f64::INFINITY);
        return distance;
    }
    let m = points[0].len();
    let mut order: Vec<usize> = (0..n).collect();
    for k in 0..m {
        order.sort_by(|&a, &b| points[a][k].total_cmp(&points[b][k]).then(a.cmp(&b)));
        accumulate_crowding(&mut distance, &order, |i| points[i][k]);
    }
    distance
}

/// One objective's term of [`crowding_distance`] over a front (of at least three points)
/// given in that objective's sorted `order`: its two ends become infinite, every other
/// finite point gains its neighbours' normalised gap. Shared by the fast paths, so that
/// they take the same operations in the same order (the same bits).
pub(crate) fn accumulate_crowding(
    distance: &mut [f64],
    order: &[usize],
    value: impl Fn(usize) -> f64,
) {
    let n = order.len();
    let (lo, hi) = (value(order[0]), value(order[n - 1]));
    distance[order[0]] = f64::INFINITY;
    distance[order[n - 1]] = f64::INFINITY;
    let span = hi - lo;
    if !span.is_finite() || span <= 0.0 {
        return;
    }
    for w in 1..n - 1 {
        let i = order[w];
        if distance[i].is_finite() {
            distance[i] += (value(order[w + 1]) - value(order[w - 1])) / span;
        }
    }
}

/// [`crowding_distance`] of a two-objective front given in its sorted order: the first
/// objective strictly increasing, the second strictly decreasing (a deduplicated
/// non-dominated set sorted by f1, as [`crate::pareto::archive::Archive::members`] keeps
/// it). O(n), no sorting and no allocation beyond `distance`; the same values, bit for
/// bit, as the general function (the per-objective orders are the identity and its
/// reverse, and the sums are taken in the same order).
#[allow(clippy::needless_range_loop)] // `i ± 1` index the neighbours
pub fn crowding_distance_sorted2(
    f: impl Fn(usize) -> (f64, f64),
    n: usize,
    distance: &mut Vec<f64>,
) {
    distance.clear();
    if n <= 2 {
        distance.resize(n, f64::INFINITY);
        return;
    }
    distance.resize(n, 0.0);
    distance[0] = f64::INFINITY;
    distance[n - 1] = f64::INFINITY;
    let span0 = f(n - 1).0 - f(0).0;
    let span1 = f(0).1 - f(n - 1).1;
    if span0.is_finite() && span0 > 0.0 {
        for i in 1..n - 1 {
            distance[i] += (f(i + 1).0 - f(i - 1).0) / span0;
        }
    }
    if span1.is_finite() && span1 > 0.0 {
        for i in 1..n - 1 {
            distance[i] += (f(i - 1).1 - f(i + 1).1) / span1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn sorted_two_objective_crowding_equals_general(
            mut xs in prop::collection::btree_set(0u32..10_000, 0..60),
            gaps in prop::collection::vec(1u32..1000, 60),
        ) {
            let xs: Vec<u32> = std::mem::take(&mut xs).into_iter().collect();
            let mut y = 1.0e6;
            let pts: Vec<Vec<f64>> = xs.iter().zip(&gaps).map(|(&x, &g)| {
                y -= g as f64 * 0.37;
                vec![x as f64 * 0.013, y]
            }).collect();
            let refs: Vec<&[f64]> = pts.iter().map(|p| p.as_slice()).collect();
            let mut fast = Vec::new();
            crowding_distance_sorted2(|i| (pts[i][0], pts[i][1]), pts.len(), &mut fast);
            let general = crowding_distance(&refs);
            let bits = |v: &[f64]| v.iter().map(|d| d.to_bits()).collect::<Vec<_>>();
            prop_assert_eq!(bits(&fast), bits(&general));
        }
    }

    #[test]
    fn hand_computed() {
        let pts: Vec<Vec<f64>> = vec![
            vec![0.0, 4.0],
            vec![1.0, 2.0],
            vec![3.0, 1.0],
            vec![4.0, 0.0],
        ];
        let refs: Vec<&[f64]> = pts.iter().map(|p| p.as_slice()).collect();
        let d = crowding_distance(&refs);
        assert!(d[0].is_infinite() && d[3].is_infinite());
        // point 1: (3-0)/4 + (4-1)/4 = 1.5 ; point 2: (4-1)/4 + (2-0)/4 = 1.25
        assert!((d[1] - 1.5).abs() < 1e-12);
        assert!((d[2] - 1.25).abs() < 1e-12);
    }

    /// An objective with no spread (or an infinite one) adds nothing: no 0/0 or ∞/∞.
    #[test]
    fn objectives_without_a_finite_spread_add_nothing() {
        let pts: Vec<Vec<f64>> = vec![vec![0.0, 1.0], vec![1.0, 1.0], vec![3.0, 1.0]];
        let refs: Vec<&[f64]> = pts.iter().map(|p| p.as_slice()).collect();
        let d = crowding_distance(&refs);
        // Only f1's term: (3 - 0) / 3.
        assert_eq!(d[1], 1.0);
        let pts: Vec<Vec<f64>> = vec![vec![0.0, 0.0], vec![1.0, 2.0], vec![3.0, f64::INFINITY]];
        let refs: Vec<&[f64]> = pts.iter().map(|p| p.as_slice()).collect();
        let d = crowding_distance(&refs);
        assert_eq!(d[1], 1.0, "f2 spans infinity: f1's term only");
    }

    /// The sorted fast path agrees with the general one when an end is infinite (its span
    /// is then skipped, not divided by).
    #[test]
    fn sorted_two_objective_crowding_with_an_infinite_end() {
        let pts = [
            [0.0, f64::INFINITY],
            [1.0, 2.0],
            [2.0, 1.0],
            [f64::INFINITY, 0.0],
        ];
        let refs: Vec<&[f64]> = pts.iter().map(|p| p.as_slice()).collect();
        let general = crowding_distance(&refs);
        let mut fast = Vec::new();
        crowding_distance_sorted2(|i| (pts[i][0], pts[i][1]), pts.len(), &mut fast);
        assert_eq!(fast, general);
        assert_eq!(fast[1], 0.0, "both spans are infinite: nothing to add");
    }

    #[test]
    fn small_fronts_are_infinite() {
        let p = [1.0, 2.0];
        assert!(crowding_distance(&[&p, &p]).iter().all(|d| d.is_infinite()));
        assert!(crowding_distance(&[]).is_empty());
    }
}
