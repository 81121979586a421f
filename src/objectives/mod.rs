//! Objectives are values (ARCHITECTURE.md, "Objectives"): a route is scored by a list of
//! [`RouteObjective`]s, and the planner, the optimizers, the JSON output and the pictures
//! see them only through this trait.
//!
//! The built-ins, one file each: [`Length`] (eq. 8), [`Safety`] (eq. 6–7, maximised),
//! [`Smoothness`] (total turning) and [`Cost`] (the exact line integral of a cost map).
//! A user's objective is one more implementation of the trait:
//!
//! ```
//! use imoabc::objectives::{Direction, RouteObjective, RouteView};
//! /// Time at 0.5 m/s plus 2 s per waypoint (a stop at each corner).
//! struct Time;
//! impl RouteObjective for Time {
//!     fn name(&self) -> &str { "time" }
//!     fn evaluate(&self, route: &RouteView<'_>) -> f64 {
//!         route.length() / 0.5 + 2.0 * route.points().len().saturating_sub(2) as f64
//!     }
//! }
//! assert_eq!(Time.direction(), Direction::Minimise);
//! ```

mod cost;
mod length;
mod safety;
mod set;
mod smoothness;
mod view;

pub use cost::Cost;
pub use length::Length;
pub use safety::Safety;
pub use set::{Builtins, ObjectiveError, ObjectiveSet, MAX_OBJECTIVES};
pub use smoothness::Smoothness;
pub use view::RouteView;

use imoabc_geometry::{CostMap, ObstacleMap};

/// Whether an objective is to be made small or large.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Direction {
    /// Smaller is better (length, cost, turning).
    Minimise,
    /// Larger is better (safety).
    Maximise,
}

impl Direction {
    /// The value as the optimizers see it: every objective minimised, so a maximised one
    /// is negated.
    pub fn minimised(self, value: f64) -> f64 {
        match self {
            Direction::Minimise => value,
            Direction::Maximise => -value,
        }
    }
}

/// How pictures name an objective: its axis, the two ends of a colour ramp over it, and
/// the unit its values are printed with there.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Labels {
    /// The axis description, e.g. "path length (world units)".
    pub axis: String,
    /// The low end of a ramp, e.g. "least cost" or "smoothest".
    pub least: String,
    /// The high end of a ramp, e.g. "most cost" or "most turning".
    pub most: String,
    /// The unit after a value in a legend ("" for none), e.g. "rad".
    pub unit: String,
}

impl Labels {
    /// The labels of an objective known only by its name: the name on the axis, "least
    /// NAME" and "most NAME" at the ends, no unit.
    pub fn named(name: &str) -> Self {
        Labels {
            axis: name.to_string(),
            least: format!("least {name}"),
            most: format!("most {name}"),
            unit: String::new(),
        }
    }

    /// These labels with the axis description `axis`.
    pub fn with_axis(self, axis: &str) -> Self {
        Labels {
            axis: axis.to_string(),
            ..self
        }
    }
}

/// One thing a route is scored on (OMPL's `OptimizationObjective` is the model): a name,
/// a direction and the evaluation of a route.
///
/// Implementations must be pure (the same route gives the same value, whatever thread
/// asks: a run is a function of its seed) and finite on every route; a non-finite value
/// stops the plan with [`PlanError::Objective`](crate::planner::PlanError::Objective).
pub trait RouteObjective: Send + Sync {
    /// The name: the CLI's and Python's `objectives` entry, the JSON field, the axis label.
    /// Names are unique within an [`ObjectiveSet`].
    fn name(&self) -> &str;

    /// Whether the value is minimised (the default) or maximised.
    fn direction(&self) -> Direction {
        Direction::Minimise
    }

    /// The value of the route `route` (in its own direction: safety as a positive
    /// clearance).
    fn evaluate(&self, route: &RouteView<'_>) -> f64;

    /// The values of many routes at once, into `out` (as long as `routes`); the default
    /// evaluates them one by one. An objective that pays per call (a Python callable, a
    /// GPU) overrides it.
    fn evaluate_batch(&self, routes: &[RouteView<'_>], out: &mut [f64]) {
        for (route, value) in routes.iter().zip(out.iter_mut()) {
            *value = self.evaluate(route);
        }
    }

    /// The reference value of this objective (as minimised) for the planner's stagnation
    /// rule (a hypervolume must keep growing), from `best` and `worst`, the least and the
    /// greatest minimised value on the first feasible front, and the routes' interior
    /// waypoints: a value worse than any route of interest. The default lies one span (or
    /// one `|worst|`, whichever is larger) beyond `worst`.
    fn patience_reference(&self, best: f64, worst: f64, waypoints: usize) -> f64 {
        let _ = waypoints;
        worst + (worst - best).max(worst.abs()).max(1e-9)
    }

    /// Whether the value is the line integral of a field that varies over the map: the
    /// sum, over the route's segments, of the value of each segment alone (cost is; length
    /// is a sum too, but of a uniform field, so it says no). The planner's guides then
    /// probe the field cell by cell when there is no [`cost_map`](Self::cost_map).
    /// Default `false`.
    fn additive(&self) -> bool {
        false
    }

    /// Whether the value is the sum, over the route's segments, of the value of each
    /// segment alone (length and cost are; clearance, a minimum, and smoothness, of the
    /// turns between segments, are not): the planner then polishes a front of such
    /// objectives waypoint by waypoint, weighing only the two segments a waypoint moves.
    /// Default: [`additive`](Self::additive).
    fn sums_over_segments(&self) -> bool {
        self.additive()
    }

    /// Whether the planner should score each batch of routes (a colony phase) with one call
    /// of [`evaluate_batch`](Self::evaluate_batch) instead of one [`evaluate`](Self::evaluate)
    /// per route from many threads: for an objective that pays per call or serialises its
    /// calls (a Python callable and its GIL). Default `false`.
    fn batched(&self) -> bool {
        false
    }

    /// Whether the value is the route's clearance (the planner then adds the clearance
    /// lattice's guides and fills the front's clearance gaps). Default `false`.
    fn is_clearance(&self) -> bool {
        false
    }

    /// Whether tightening a route at its own clearance (shortening it without lowering
    /// its clearance) never makes this objective worse; when some objective says no, the
    /// planner offers the untightened route too. Default `false`.
    fn kept_by_tightening(&self) -> bool {
        false
    }

    /// The cost map when the objective is the exact line integral of its cells (which lets
    /// guides search the grid for it); `None` for any other objective.
    fn cost_map(&self) -> Option<&CostMap> {
        None
    }

    /// How pictures name the objective; [`Labels::named`] by default.
    fn labels(&self) -> Labels {
        Labels::named(self.name())
    }

    /// Whether the objective can score routes on `map`; an error names what does not fit
    /// (a cost map of another size, say). Called once before a plan.
    fn check(&self, map: &ObstacleMap) -> Result<(), String> {
        let _ = map;
        Ok(())
    }
}
