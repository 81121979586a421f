//! The length objective (eq. 8).

use super::{Labels, RouteObjective, RouteView};

/// The length of the driven path (eq. 8): the sum of the segment lengths, or with a
/// minimum turn radius the filleted path's straight parts and arcs. Minimised.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Length;

impl RouteObjective for Length {
    fn name(&self) -> &str {
        "length"
    }

    fn evaluate(&self, route: &RouteView<'_>) -> f64 {
        route.length()
    }

    /// Twice the shortest length of the first front.
    fn patience_reference(&self, best: f64, _worst: f64, _waypoints: usize) -> f64 {
        2.0 * best
    }

    fn kept_by_tightening(&self) -> bool {
        true
    }

    fn sums_over_segments(&self) -> bool {
        true
    }

    fn labels(&self) -> Labels {
        Labels::named(self.name()).with_axis("path length (world units)")
    }
}
