//! Quality indicators of an approximation set of objective vectors (all minimised).
//!
//! Sets are given as `&[impl AsRef<[f64]>]`, so `Vec<Vec<f64>>`, `&[&[f64]]` and
//! `&[[f64; 2]]` all work.
//!
//! - [`igd`]: inverted generational distance, exactly the paper's eq. 14: the **mean**
//!   Euclidean distance from each true-front point to the nearest point of the set.
//!   [`igd_root_sum_squares`] is the other variant found in the literature,
//!   `sqrt(Σ d²) / |P|`; the two are not interchangeable.
//! - [`gd`]: generational distance (mean distance from the set to the front), and
//!   [`gd_root_sum_squares`].
//! - [`spacing`]: Schott's spacing.
//! - [`hypervolume`]: exact dominated hypervolume in any number of objectives.
//!
//! Distance indicators and spacing return `f64` and never panic: malformed input
//! (vectors of different lengths) gives NaN, as documented on each function. The
//! hypervolume returns a `Result` with [`IndicatorError`].

mod distance;
pub(crate) mod hypervolume;
mod spacing;

pub use distance::{gd, gd_root_sum_squares, igd, igd_root_sum_squares};
pub use hypervolume::hypervolume;
pub use spacing::spacing;

/// Why an indicator could not be computed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum IndicatorError {
    /// The reference point has no coordinate.
    #[error("the reference point is empty")]
    EmptyReferencePoint,
    /// A coordinate of the reference point is NaN or infinite.
    #[error("reference point coordinate {index} is not finite: {value}")]
    NonFiniteReference {
        /// The offending coordinate.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// A point of the set does not have as many objectives as the reference point.
    #[error("point {index} has {found} objectives, the reference point has {expected}")]
    DimensionMismatch {
        /// Index of the point in the set.
        index: usize,
        /// Its number of objectives.
        found: usize,
        /// The reference point's number of objectives.
        expected: usize,
    },
}

/// The common length of every vector of the given sets, `None` when they differ (or all
/// sets are empty).
pub(crate) fn common_dimension<A: AsRef<[f64]>, B: AsRef<[f64]>>(
    a: &[A],
    b: &[B],
) -> Option<usize> {
    let first = a
        .first()
        .map(|p| p.as_ref().len())
        .or_else(|| b.first().map(|p| p.as_ref().len()))?;
    let all_match =
        a.iter().all(|p| p.as_ref().len() == first) && b.iter().all(|p| p.as_ref().len() == first);
    all_match.then_some(first)
}
