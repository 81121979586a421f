//! What a plan returns: its routes, the per-cycle history, the progress shown to an
//! observer, and why a plan could not be made.

use crate::objectives::{Labels, ObjectiveSet};
use imoabc_core::StopReason;
use imoabc_geometry::EndpointError;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

use super::FilletedPath;

/// Why a plan could not be made. A run that finds no feasible route is not an error:
/// its [`PlanResult::routes`] is empty.
#[derive(Debug, thiserror::Error)]
pub enum PlanError {
    /// The start or goal cannot be used: outside the map, on a wall of its edge, inside an
    /// obstacle, or not connected to the other.
    #[error(transparent)]
    Endpoint(#[from] EndpointError),
    /// Start and goal coincide.
    #[error("start and goal are the same point ({0}, {1})")]
    StartEqualsGoal(f64, f64),
    /// A planner setting is out of range.
    #[error("invalid planner setting: {0}")]
    InvalidSetting(String),
    /// The optimizer failed (its configuration was rejected).
    #[error(transparent)]
    Optimizer(#[from] imoabc_core::Error),
    /// An objective cannot score routes on this map, or gave a value that is not a
    /// finite number.
    #[error("objective '{name}': {message}")]
    Objective {
        /// The objective's name.
        name: String,
        /// What went wrong.
        message: String,
    },
}

/// One route of the result.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Route {
    /// 1-based rank by fuzzy membership (1 = best compromise).
    pub rank: usize,
    /// Start, the intermediate waypoints, goal, in world coordinates.
    pub waypoints: Vec<[f64; 2]>,
    /// Length (eq. 8).
    pub length: f64,
    /// Safety: the clearance of the whole route (eq. 6–7), capped as configured.
    pub safety: f64,
    /// Smoothness: the total turning of the route in radians ([`turning`](super::turning); an objective
    /// only when [`Planner::objectives`](super::Planner::objectives) selects it, reported always).
    #[serde(default)]
    pub smoothness: f64,
    /// The value of each of the plan's objectives, by name, each in its own direction
    /// (safety as a clearance).
    #[serde(default)]
    pub objectives: BTreeMap<String, f64>,
    /// Fuzzy membership (eq. 11–12) over the plan's objectives (each as minimised: safety
    /// negated); the memberships of a result sum to 1.
    pub membership: f64,
    /// With a minimum turn radius ([`Planner::min_turn_radius`](super::Planner::min_turn_radius)): the curvature-bounded
    /// path the robot drives, whose length and safety `length` and `safety` are.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fillet: Option<FilletedPath>,
}

/// The archive's best value of each objective after one cycle.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HistoryPoint {
    /// Cycle (0 = after initialisation).
    pub cycle: usize,
    /// Evaluations spent so far.
    pub evaluations: u64,
    /// Per objective, by name, the best value among the archive's feasible members in the
    /// objective's own direction (the shortest length, the largest safety, ...); empty
    /// while nothing feasible is known.
    pub best: BTreeMap<String, f64>,
}

/// What [`Planner::plan`](super::Planner::plan) returns.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlanResult {
    /// The names of the objectives the routes were optimised for, in order.
    #[serde(default = "default_objective_names")]
    pub objectives: Vec<String>,
    /// How pictures name each objective, in the order of `objectives`
    /// ([`RouteObjective::labels`](crate::objectives::RouteObjective::labels)); not part of
    /// the JSON (a result read back names its objectives by name alone).
    #[serde(skip)]
    pub labels: Vec<Labels>,
    /// The minimum turn radius the routes were filleted with (0: none).
    #[serde(default)]
    pub min_turn_radius: f64,
    /// The feasible Pareto routes, deduplicated, ordered by membership (best first);
    /// empty when no feasible route was found.
    pub routes: Vec<Route>,
    /// Objective evaluations spent.
    pub evaluations: u64,
    /// Cycles completed.
    pub cycles: usize,
    /// Why the run stopped.
    pub stop_reason: StopReason,
    /// One entry per cycle: the archive's best length and safety.
    pub history: Vec<HistoryPoint>,
}

/// Length and safety, the default objectives.
fn default_objective_names() -> Vec<String> {
    ObjectiveSet::length_safety().names()
}

impl PlanResult {
    /// Each route's objective values in the order of [`objectives`](Self::objectives),
    /// each in its own direction.
    pub fn values(&self) -> Vec<Vec<f64>> {
        self.routes
            .iter()
            .map(|r| {
                self.objectives
                    .iter()
                    .map(|n| r.objectives.get(n).copied().unwrap_or(f64::NAN))
                    .collect()
            })
            .collect()
    }

    /// The best-membership route, if any.
    pub fn best(&self) -> Option<&Route> {
        self.routes.first()
    }

    /// The routes' (length, safety) pairs, in route order.
    pub fn front(&self) -> Vec<[f64; 2]> {
        self.routes.iter().map(|r| [r.length, r.safety]).collect()
    }

    /// The routes' (length, safety, smoothness) triples, in route order.
    pub fn front3(&self) -> Vec<[f64; 3]> {
        self.routes
            .iter()
            .map(|r| [r.length, r.safety, r.smoothness])
            .collect()
    }
}

/// A progress report shown to a planner observer after each cycle.
#[derive(Clone, Debug, PartialEq)]
pub struct Progress {
    /// Cycles done.
    pub cycle: usize,
    /// Cycles requested.
    pub cycles: usize,
    /// The latest history point.
    pub history: HistoryPoint,
}
