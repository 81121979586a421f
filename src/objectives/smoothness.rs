//! The smoothness objective: total turning.

use super::{Labels, RouteObjective, RouteView};
use crate::planner::smooth::turning;

/// Smoothness: the total turning of the waypoint polyline in radians (the sum of the
/// absolute heading changes at its waypoints, [`turning`]). Minimised.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Smoothness;

impl RouteObjective for Smoothness {
    fn name(&self) -> &str {
        "smoothness"
    }

    fn evaluate(&self, route: &RouteView<'_>) -> f64 {
        turning(route.points())
    }

    /// π per interior waypoint: every waypoint turning back on itself.
    fn patience_reference(&self, _best: f64, _worst: f64, waypoints: usize) -> f64 {
        std::f64::consts::PI * waypoints as f64
    }

    fn labels(&self) -> Labels {
        Labels {
            axis: "smoothness: total turning (rad)".into(),
            least: "smoothest".into(),
            most: "most turning".into(),
            unit: "rad".into(),
        }
    }
}
