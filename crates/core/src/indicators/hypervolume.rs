//! Exact dominated hypervolume.
//!
//! Two objectives: one sweep along `f1` (`O(n log n)`). Three objectives: a sweep along
//! `f3` that keeps the 2-D non-dominated staircase of the points seen so far and adds
//! its area times the slab depth (`O(n²)`). More objectives: hypervolume by slicing
//! objectives (HSO, While et al. 2006) on the last objective, recursing down to the 3-D
//! sweep (`O(n^{d−1})`), exact but only practical for small sets or few objectives.

use super::IndicatorError;

/// The exact hypervolume (Lebesgue measure) of the region of objective space dominated
/// by `set` and bounded by `reference_point`, for minimised objectives:
/// the volume of `⋃_{a ∈ set} [a_1, r_1] × … × [a_d, r_d]`.
///
/// Points that do not strictly dominate the reference point in every coordinate
/// (`a_k < r_k` for all `k`; NaN coordinates never do) contribute nothing, so the result
/// is `0` for an empty set. A contributing point with a `−∞` coordinate makes the volume
/// `f64::INFINITY`. Exact for any number of objectives (see the module notes on cost).
///
/// # Errors
/// - [`IndicatorError::EmptyReferencePoint`] for a zero-length reference point;
/// - [`IndicatorError::NonFiniteReference`] when a reference coordinate is NaN or ±∞;
/// - [`IndicatorError::DimensionMismatch`] when a point's length differs from the
///   reference point's.
///
/// ```
/// use imoabc_core::indicators::hypervolume;
/// let set = [[0.0, 1.0], [0.5, 0.5], [1.0, 0.0]];
/// let hv = hypervolume(&set, &[1.1, 1.1]).unwrap();
/// assert!((hv - 0.46).abs() < 1e-12);
/// ```
pub fn hypervolume<A: AsRef<[f64]>>(
    set: &[A],
    reference_point: &[f64],
) -> Result<f64, IndicatorError> {
    let d = reference_point.len();
    if d == 0 {
        return Err(IndicatorError::EmptyReferencePoint);
    }
    if let Some((index, &value)) = reference_point
        .iter()
        .enumerate()
        .find(|(_, v)| !v.is_finite())
    {
        return Err(IndicatorError::NonFiniteReference { index, value });
    }
    let mut flat = Vec::with_capacity(set.len() * d);
    for (index, point) in set.iter().enumerate() {
        let p = point.as_ref();
        if p.len() != d {
            return Err(IndicatorError::DimensionMismatch {
                index,
                found: p.len(),
                expected: d,
            });
        }
        if p.iter().zip(reference_point).all(|(a, r)| a < r) {
            if p.iter().any(|a| a.is_infinite()) {
                return Ok(f64::INFINITY);
            }
            flat.extend_from_slice(p);
        }
    }
    Ok(volume(&mut flat, d, reference_point))
}

/// Hypervolume of the points stored row-major in `flat` (stride `d`), every one of them
/// strictly dominating `r` (`r.len() >= d`; only its first `d` coordinates are used).
/// Reorders `flat`.
fn volume(flat: &mut [f64], d: usize, r: &[f64]) -> f64 {
    let n = flat.len() / d;
    if n == 0 {
        return 0.0;
    }
    match d {
        1 => r[0] - flat.iter().copied().fold(f64::INFINITY, f64::min),
        2 => area_2d(flat, r),
        3 => volume_3d(flat, r),
        _ => slice_last(flat, d, r),
    }
}

/// Sorts the rows of `flat` (stride `d`) by coordinate `key` ascending, then by the
/// other coordinates (a deterministic order for ties).
fn sort_rows(flat: &mut [f64], d: usize, key: usize) {
    let mut rows: Vec<&[f64]> = flat.chunks_exact(d).collect();
    rows.sort_by(|a, b| {
        a[key].total_cmp(&b[key]).then_with(|| {
            a.iter()
                .zip(b.iter())
                .fold(std::cmp::Ordering::Equal, |o, (x, y)| {
                    o.then(x.total_cmp(y))
                })
        })
    });
    let sorted: Vec<f64> = rows.concat();
    flat.copy_from_slice(&sorted);
}

/// 2-D sweep: sort by `f1`, accumulate the rectangles each new minimum of `f2` adds.
fn area_2d(flat: &mut [f64], r: &[f64]) -> f64 {
    sort_rows(flat, 2, 0);
    let mut best_y = r[1];
    let mut area = 0.0;
    for p in flat.chunks_exact(2) {
        if p[1] < best_y {
            area += (r[0] - p[0]) * (best_y - p[1]);
            best_y = p[1];
        }
    }
    area
}

/// 3-D sweep along `f3` over a 2-D staircase of the points seen so far.
fn volume_3d(flat: &mut [f64], r: &[f64]) -> f64 {
    sort_rows(flat, 3, 2);
    let rows: Vec<&[f64]> = flat.chunks_exact(3).collect();
    // Non-dominated (f1, f2) pairs: f1 strictly increasing, f2 strictly decreasing.
    let mut stair: Vec<(f64, f64)> = Vec::with_capacity(rows.len());
    let mut area = 0.0;
    let mut total = 0.0;
    for (i, p) in rows.iter().enumerate() {
        if insert_staircase(&mut stair, p[0], p[1]) {
            area = staircase_area(&stair, r);
        }
        let next = rows.get(i + 1).map_or(r[2], |q| q[2]);
        total += area * (next - p[2]);
    }
    total
}

/// Inserts `(x, y)` into the staircase unless a member weakly dominates it, removing
/// the members it dominates. Returns whether the staircase changed.
pub(crate) fn insert_staircase(stair: &mut Vec<(f64, f64)>, x: f64, y: f64) -> bool {
    let idx = stair.partition_point(|q| q.0 <= x);
    if idx > 0 && stair[idx - 1].1 <= y {
        return false;
    }
    let start = if idx > 0 && stair[idx - 1].0 == x {
        idx - 1
    } else {
        idx
    };
    let mut end = idx;
    while end < stair.len() && stair[end].1 >= y {
        end += 1;
    }
    stair.splice(start..end, std::iter::once((x, y)));
    true
}

pub(crate) fn staircase_area(stair: &[(f64, f64)], r: &[f64]) -> f64 {
    stair
        .iter()
        .enumerate()
        .map(|(k, &(x, y))| {
            let next_x = stair.get(k + 1).map_or(r[0], |q| q.0);
            (next_x - x) * (r[1] - y)
        })
        .sum()
}

/// HSO on the last objective: between consecutive values of `f_d`, the slab's volume is
/// the `(d − 1)`-dimensional hypervolume of the points below it times its depth.
fn slice_last(flat: &mut [f64], d: usize, r: &[f64]) -> f64 {
    sort_rows(flat, d, d - 1);
    let n = flat.len() / d;
    let mut projected: Vec<f64> = Vec::with_capacity(n * (d - 1));
    let mut scratch: Vec<f64> = Vec::with_capacity(n * (d - 1));
    let mut total = 0.0;
    for i in 0..n {
        let p = &flat[i * d..(i + 1) * d];
        projected.extend_from_slice(&p[..d - 1]);
        let next = if i + 1 < n {
            flat[(i + 1) * d + d - 1]
        } else {
            r[d - 1]
        };
        let depth = next - p[d - 1];
        if depth > 0.0 {
            scratch.clear();
            scratch.extend_from_slice(&projected);
            total += volume(&mut scratch, d - 1, r) * depth;
        }
    }
    total
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_computed_2d() {
        let set = vec![vec![0.0, 1.0], vec![0.5, 0.5], vec![1.0, 0.0]];
        let hv = hypervolume(&set, &[1.1, 1.1]).unwrap();
        // 1.1 * 0.1 + 0.6 * 0.5 + 0.1 * 0.5.
        assert!((hv - 0.46).abs() < 1e-12, "{hv}");
    }

    #[test]
    fn hand_computed_3d() {
        // Boxes [1,2]×[0,2]², … : 3·4 − 3·2 + 1 = 7 (the cube minus [0,1)³).
        let set = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let hv = hypervolume(&set, &[2.0, 2.0, 2.0]).unwrap();
        assert!((hv - 7.0).abs() < 1e-12, "{hv}");
    }

    #[test]
    fn hand_computed_4d_and_1d() {
        let set = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]];
        // 2·2·2·2 each, intersection [1,2]²×[0,2]² = 4: 8 + 8 − 4 = 12.
        let hv = hypervolume(&set, &[2.0; 4]).unwrap();
        assert!((hv - 12.0).abs() < 1e-12, "{hv}");
        let hv = hypervolume(&[[0.25], [0.5]], &[1.0]).unwrap();
        assert!((hv - 0.75).abs() < 1e-15);
    }

    #[test]
    fn points_not_dominating_the_reference_contribute_nothing() {
        let set = [[1.1, 0.0], [0.0, 2.0], [f64::NAN, 0.0], [0.5, 0.5]];
        let hv = hypervolume(&set, &[1.1, 1.1]).unwrap();
        assert!((hv - 0.36).abs() < 1e-12, "{hv}");
        let empty: [[f64; 3]; 0] = [];
        assert_eq!(hypervolume(&empty, &[1.0, 1.0, 1.0]).unwrap(), 0.0);
        let unbounded = [[f64::NEG_INFINITY, 0.0]];
        assert_eq!(hypervolume(&unbounded, &[1.0, 1.0]).unwrap(), f64::INFINITY);
    }

    #[test]
    fn bad_input_is_an_error() {
        let set = [vec![0.0, 0.0], vec![0.0]];
        assert_eq!(
            hypervolume(&set, &[1.0, 1.0]),
            Err(IndicatorError::DimensionMismatch {
                index: 1,
                found: 1,
                expected: 2
            })
        );
        assert_eq!(
            hypervolume(&set[..1], &[]),
            Err(IndicatorError::EmptyReferencePoint)
        );
        assert!(matches!(
            hypervolume(&set[..1], &[1.0, f64::NAN]),
            Err(IndicatorError::NonFiniteReference { index: 1, .. })
        ));
    }

    #[test]
    fn duplicates_and_ties() {
        let set = [
            [0.5, 0.5, 0.5],
            [0.5, 0.5, 0.5],
            [0.5, 0.2, 0.5],
            [0.2, 0.5, 0.5],
        ];
        // All boxes have depth 0.5 in f3; in (f1, f2) the staircase is (0.2, 0.5),
        // (0.5, 0.2) ((0.5, 0.5) is dominated): 0.3·0.5 + 0.5·0.8 = 0.55.
        let hv = hypervolume(&set, &[1.0, 1.0, 1.0]).unwrap();
        assert!((hv - 0.55 * 0.5).abs() < 1e-12, "{hv}");
    }
}
