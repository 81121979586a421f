//! The safety objective (eq. 6–7).

use super::{Direction, Labels, RouteObjective, RouteView};

/// Safety (eq. 6–7): the least distance from the whole driven path (every segment, not
/// only its nodes) to the obstacles, capped at the planner's safe distance (eq. 6's
/// const) or else at the map box's diagonal, so an obstacle-free map gives a finite
/// value. Maximised.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Safety;

impl RouteObjective for Safety {
    fn name(&self) -> &str {
        "safety"
    }

    fn direction(&self) -> Direction {
        Direction::Maximise
    }

    fn evaluate(&self, route: &RouteView<'_>) -> f64 {
        route.clearance()
    }

    /// 0: no clearance at all (the value is a negated clearance).
    fn patience_reference(&self, _best: f64, _worst: f64, _waypoints: usize) -> f64 {
        0.0
    }

    fn is_clearance(&self) -> bool {
        true
    }

    fn kept_by_tightening(&self) -> bool {
        true
    }

    fn labels(&self) -> Labels {
        Labels::named(self.name()).with_axis("safety: clearance (world units)")
    }
}
