//! Distance-based indicators: IGD (paper eq. 14) and GD.

use super::common_dimension;

fn euclidean(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

/// For every point of `from`, the Euclidean distance to the nearest point of `to`.
/// `None` when the dimensions differ.
fn nearest_distances<A: AsRef<[f64]>, B: AsRef<[f64]>>(from: &[A], to: &[B]) -> Option<Vec<f64>> {
    common_dimension(from, to)?;
    Some(
        from.iter()
            .map(|p| {
                to.iter()
                    .map(|q| euclidean(p.as_ref(), q.as_ref()))
                    .fold(f64::INFINITY, f64::min)
            })
            .collect(),
    )
}

/// Shared edge-case rules: `Err(value)` to return directly.
fn edge_cases<A: AsRef<[f64]>, B: AsRef<[f64]>>(front: &[A], set: &[B]) -> Result<(), f64> {
    if front.is_empty() {
        return Err(f64::NAN);
    }
    if set.is_empty() {
        return Err(f64::INFINITY);
    }
    Ok(())
}

/// How the nearest distances are averaged over the points they start from.
#[derive(Clone, Copy)]
enum Average {
    /// `(1/n) Σ d`.
    Mean,
    /// `sqrt(Σ d²) / n`.
    RootSumSquares,
}

/// The average (by `average`) over the points of `from` of the distance to the nearest
/// point of `to`, after the shared edge cases of `reference_front` and `set` (`from` and
/// `to` are the two of them, in either order).
fn average_nearest<A: AsRef<[f64]>, B: AsRef<[f64]>, F: AsRef<[f64]>, T: AsRef<[f64]>>(
    reference_front: &[A],
    set: &[B],
    from: &[F],
    to: &[T],
    average: Average,
) -> f64 {
    if let Err(v) = edge_cases(reference_front, set) {
        return v;
    }
    match nearest_distances(from, to) {
        Some(d) => match average {
            Average::Mean => d.iter().sum::<f64>() / d.len() as f64,
            Average::RootSumSquares => d.iter().map(|x| x * x).sum::<f64>().sqrt() / d.len() as f64,
        },
        None => f64::NAN,
    }
}

/// Inverted generational distance, **exactly the paper's eq. 14**:
///
/// `IGD(P*, A) = (1/|P*|) Σ_{v ∈ P*} d(v, A)`,
///
/// the mean, over the points `v` of the true (reference) Pareto front `P*`, of the
/// Euclidean distance `d(v, A)` from `v` to the nearest point of the approximation set
/// `A` (the CEC 2009 competition's definition, Zhang et al. 2009). This is *not* the
/// `sqrt(Σ d²)/|P*|` variant: that one is [`igd_root_sum_squares`].
///
/// Lower is better; `0` when every front point belongs to the set. Never panics:
/// an empty `set` gives `f64::INFINITY`; an empty `reference_front`, or vectors of
/// different lengths, give NaN.
pub fn igd<A: AsRef<[f64]>, B: AsRef<[f64]>>(reference_front: &[A], set: &[B]) -> f64 {
    average_nearest(reference_front, set, reference_front, set, Average::Mean)
}

/// The root-of-sum-of-squares IGD variant, `sqrt(Σ_{v ∈ P*} d(v, A)²) / |P*|`
/// (Van Veldhuizen's form applied to the inverted direction), **not** the paper's
/// eq. 14 (use [`igd`] for that). Same edge cases as [`igd`].
pub fn igd_root_sum_squares<A: AsRef<[f64]>, B: AsRef<[f64]>>(
    reference_front: &[A],
    set: &[B],
) -> f64 {
    average_nearest(
        reference_front,
        set,
        reference_front,
        set,
        Average::RootSumSquares,
    )
}

/// Generational distance with the mean convention (the mirror of [`igd`]):
///
/// `GD(A, P*) = (1/|A|) Σ_{a ∈ A} d(a, P*)`,
///
/// the mean, over the points of the approximation `set`, of the Euclidean distance to the
/// nearest point of the `reference_front` (a sampled true front). Van Veldhuizen's
/// original `sqrt(Σ d²)/|A|` is [`gd_root_sum_squares`]. Never panics: an empty `set`
/// gives `f64::INFINITY`; an empty `reference_front`, or vectors of different lengths,
/// give NaN.
pub fn gd<A: AsRef<[f64]>, B: AsRef<[f64]>>(reference_front: &[A], set: &[B]) -> f64 {
    average_nearest(reference_front, set, set, reference_front, Average::Mean)
}

/// Van Veldhuizen's generational distance `sqrt(Σ_{a ∈ A} d(a, P*)²) / |A|`. Same edge
/// cases as [`gd`].
pub fn gd_root_sum_squares<A: AsRef<[f64]>, B: AsRef<[f64]>>(
    reference_front: &[A],
    set: &[B],
) -> f64 {
    average_nearest(
        reference_front,
        set,
        set,
        reference_front,
        Average::RootSumSquares,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn igd_is_the_mean_distance_of_eq_14() {
        let front = vec![vec![0.0, 0.0], vec![1.0, 1.0]];
        let set = vec![vec![0.0, 1.0]];
        assert_eq!(igd(&front, &set), 1.0);
        assert!((igd_root_sum_squares(&front, &set) - 2f64.sqrt() / 2.0).abs() < 1e-15);
        // Three front points at distances 0, 3 and 4 from the single set point.
        let front = [[0.0, 0.0], [3.0, 0.0], [0.0, 4.0]];
        let set: [&[f64]; 1] = [&[0.0, 0.0]];
        assert!((igd(&front, &set) - 7.0 / 3.0).abs() < 1e-15);
        assert!((igd_root_sum_squares(&front, &set) - 5.0 / 3.0).abs() < 1e-15);
    }

    #[test]
    fn gd_is_the_mean_distance_from_the_set() {
        let front = [[0.0, 0.0], [10.0, 10.0]];
        let set = [[3.0, 4.0], [0.0, 0.0]];
        assert!((gd(&front, &set) - 2.5).abs() < 1e-15);
        assert!((gd_root_sum_squares(&front, &set) - 2.5).abs() < 1e-15);
    }

    #[test]
    fn edge_cases_do_not_panic() {
        let empty: [[f64; 2]; 0] = [];
        let front = [[0.0, 1.0]];
        assert_eq!(igd(&front, &empty), f64::INFINITY);
        assert_eq!(gd(&front, &empty), f64::INFINITY);
        assert!(igd(&empty, &front).is_nan());
        let bad = vec![vec![0.0, 1.0, 2.0]];
        assert!(igd(&front, &bad).is_nan());
        assert!(gd(&front, &bad).is_nan());
        assert_eq!(igd(&front, &front), 0.0);
    }
}
