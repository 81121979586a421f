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
        let (lo, hi) = (points[order[0]][k], points[order[n - 1]][k]);
        distance[order[0]] = f64::INFINITY;
        distance[order[n - 1]] = f64::INFINITY;
        let span = hi - lo;
        if !span.is_finite() || span <= 0.0 {
            continue;
        }
        for w in 1..n - 1 {
            let i = order[w];
            if distance[i].is_finite() {
                distance[i] += (points[order[w + 1]][k] - points[order[w - 1]][k]) / span;
            }
        }
    }
    distance
}

#[cfg(test)]
mod tests {
    use super::*;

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

    #[test]
    fn small_fronts_are_infinite() {
        let p = [1.0, 2.0];
        assert!(crowding_distance(&[&p, &p]).iter().all(|d| d.is_infinite()));
        assert!(crowding_distance(&[]).is_empty());
    }
}
