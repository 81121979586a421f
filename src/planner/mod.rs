//! The multi-objective path planner: a builder over a map that returns ranked,
//! collision-free routes (ARCHITECTURE.md, "The planner").
//!
//! ```
//! use imoabc::planner::Planner;
//! use imoabc::geometry::ObstacleMap;
//! let map = ObstacleMap::from_mask(20, 20, &vec![false; 400], 1.0, [0.0, 0.0]).unwrap();
//! let result = Planner::new(&map).start([0.0, 0.0]).goal([20.0, 20.0]).iterations(20).seed(1).plan().unwrap();
//! let best = &result.routes[0];
//! assert!(best.length < 20.0 * 2f64.sqrt() * 1.01);
//! ```

mod cost_guides;
mod encoding;
pub mod guides;
pub mod polish;
mod problem;
pub mod smooth;
#[cfg(test)]
mod test_maps;
#[cfg(test)]
mod tests;

pub use encoding::{Decoder, Encoding};
pub use guides::{find_guides, Guide, Guides};
pub use problem::{PathProblem, PINCH_VIOLATION};
pub use smooth::{turning, Arc, FilletedPath};

use crate::algorithm::{AlgorithmKind, AlgorithmSettings};
use crate::objectives::ObjectiveSet;
use imoabc_core::algorithms::ImoabcReading;
use imoabc_core::pareto::fuzzy_membership;
use imoabc_core::{CycleReport, RunOptions, Solution, StopReason, Termination};
use imoabc_geometry::{EndpointError, ObstacleMap, Point};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::ops::ControlFlow;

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
    /// Smoothness: the total turning of the route in radians ([`turning`]; an objective
    /// only when [`Planner::objectives`] selects it, reported always).
    #[serde(default)]
    pub smoothness: f64,
    /// The value of each of the plan's objectives, by name, each in its own direction
    /// (safety as a clearance).
    #[serde(default)]
    pub objectives: BTreeMap<String, f64>,
    /// Fuzzy membership (eq. 11–12) over the plan's objectives (each as minimised: safety
    /// negated); the memberships of a result sum to 1.
    pub membership: f64,
    /// With a minimum turn radius ([`Planner::min_turn_radius`]): the curvature-bounded
    /// path the robot drives, whose length and safety `length` and `safety` are.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fillet: Option<FilletedPath>,
}

/// The archive's best length and best safety after one cycle.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HistoryPoint {
    /// Cycle (0 = after initialisation).
    pub cycle: usize,
    /// Evaluations spent so far.
    pub evaluations: u64,
    /// Shortest feasible length in the archive (`None` while nothing feasible is known).
    pub best_length: Option<f64>,
    /// Largest feasible safety in the archive.
    pub best_safety: Option<f64>,
}

/// What [`Planner::plan`] returns.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlanResult {
    /// The names of the objectives the routes were optimised for, in order.
    #[serde(default = "default_objective_names")]
    pub objectives: Vec<String>,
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
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Progress {
    /// Cycles done.
    pub cycle: usize,
    /// Cycles requested.
    pub cycles: usize,
    /// The latest history point.
    pub history: HistoryPoint,
}

type ProgressFn<'a> = dyn FnMut(&Progress) -> ControlFlow<()> + Send + 'a;

/// A named set of planner settings.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Preset {
    /// The default: the guided encoding (routes bend round guide paths found on the
    /// visibility graph and a clearance lattice, see [`guides`]), so routes wind through
    /// doors and round blocks; as many waypoints as the guides need, at least 6.
    #[default]
    Guided,
    /// The paper's configuration (§4.2): a straight start→goal line cut by 6
    /// perpendicular lines (the line encoding), 6 waypoints, colony 100, 200 iterations.
    Paper,
}

impl Preset {
    /// Both presets.
    pub const ALL: [Preset; 2] = [Preset::Guided, Preset::Paper];

    /// The lowercase name.
    pub fn name(self) -> &'static str {
        match self {
            Preset::Guided => "guided",
            Preset::Paper => "paper",
        }
    }

    /// The preset's stagnation rule (see [`Planner::patience`]): 10 cycles for guided,
    /// none for the paper (which always runs its 200 iterations).
    pub fn patience(self) -> Option<usize> {
        default_patience(self.encoding())
    }

    /// The preset's encoding.
    pub fn encoding(self) -> Encoding {
        match self {
            Preset::Guided => Encoding::Guided,
            Preset::Paper => Encoding::Line,
        }
    }
}

impl std::fmt::Display for Preset {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Preset {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|p| p.name().eq_ignore_ascii_case(s))
            .ok_or_else(|| format!("unknown preset '{s}' (expected guided or paper)"))
    }
}

/// Cycles without a gain of the archive's hypervolume after which a guided plan stops.
pub const DEFAULT_PATIENCE: usize = 10;

/// The stagnation rule an encoding gets unless [`Planner::patience`] sets one: 10 cycles
/// for the guided encoding, none for the paper's line and free encodings (which run every
/// iteration, as printed).
pub fn default_patience(encoding: Encoding) -> Option<usize> {
    (encoding == Encoding::Guided).then_some(DEFAULT_PATIENCE)
}

/// Relative hypervolume gain that counts as progress for [`Planner::patience`].
pub const PATIENCE_GAIN: f64 = 1e-4;

/// Clearance thresholds of the guide search (see [`guides`]).
pub const GUIDE_LEVELS: usize = 24;

/// Builds and runs a plan on a map. Defaults: start at the map's bottom-left corner, goal
/// at its top-right corner, IMOABC with colony 100 for 200 iterations (the paper's
/// §4.2), the [`Preset::Guided`] encoding with at least 6 waypoints, no safe-distance
/// cap, seed 0, the current rayon pool. [`Planner::preset`]`(Preset::Paper)` gives the
/// paper's line encoding with 6 waypoints.
pub struct Planner<'m, 'o> {
    map: &'m ObstacleMap,
    start: Option<[f64; 2]>,
    goal: Option<[f64; 2]>,
    algorithm: AlgorithmKind,
    colony: usize,
    iterations: usize,
    waypoints: usize,
    encoding: Encoding,
    safe_distance: Option<f64>,
    /// `None`: the encoding's default ([`default_patience`]).
    patience: Option<Option<usize>>,
    seed: u64,
    threads: Option<usize>,
    objectives: Option<ObjectiveSet>,
    min_turn_radius: f64,
    max_evaluations: Option<u64>,
    imoabc_reading: Option<ImoabcReading>,
    observer: Option<Box<ProgressFn<'o>>>,
}

/// The largest number of intermediate waypoints a plan accepts.
pub const MAX_WAYPOINTS: usize = 10_000;

/// The default number of intermediate waypoints.
pub const DEFAULT_WAYPOINTS: usize = 6;

impl<'m, 'o> Planner<'m, 'o> {
    /// A planner on `map` with the defaults.
    pub fn new(map: &'m ObstacleMap) -> Self {
        Self {
            map,
            start: None,
            goal: None,
            algorithm: AlgorithmKind::Imoabc,
            colony: 100,
            iterations: 200,
            waypoints: DEFAULT_WAYPOINTS,
            encoding: Preset::default().encoding(),
            safe_distance: None,
            patience: None,
            seed: 0,
            threads: None,
            objectives: None,
            min_turn_radius: 0.0,
            max_evaluations: None,
            imoabc_reading: None,
            observer: None,
        }
    }

    /// The start point (world coordinates; default: the map's bottom-left corner).
    pub fn start(mut self, p: [f64; 2]) -> Self {
        self.start = Some(p);
        self
    }

    /// The goal point (default: the map's top-right corner).
    pub fn goal(mut self, p: [f64; 2]) -> Self {
        self.goal = Some(p);
        self
    }

    /// The optimizer (default IMOABC). ABC minimises length alone and returns one route.
    pub fn algorithm(mut self, kind: AlgorithmKind) -> Self {
        self.algorithm = kind;
        self
    }

    /// Colony size SN (default 100).
    pub fn colony(mut self, n: usize) -> Self {
        self.colony = n;
        self
    }

    /// Iterations (cycles, default 200).
    pub fn iterations(mut self, n: usize) -> Self {
        self.iterations = n;
        self
    }

    /// Applies a preset: its encoding and waypoints (both presets keep colony 100 and 200
    /// iterations). Later calls of [`encoding`](Self::encoding) or
    /// [`waypoints`](Self::waypoints) override it.
    pub fn preset(mut self, preset: Preset) -> Self {
        self.encoding = preset.encoding();
        self.waypoints = DEFAULT_WAYPOINTS;
        self.patience = None;
        self
    }

    /// Stop early once the archive's hypervolume (of (length, −safety), reference point
    /// twice the first feasible length found, safety 0) has not grown by more than
    /// [`PATIENCE_GAIN`] (relative) for this many cycles; `None` always runs all
    /// iterations. Default: the encoding's ([`default_patience`]: 10 cycles for guided,
    /// none for line and free).
    pub fn patience(mut self, cycles: Option<usize>) -> Self {
        self.patience = Some(cycles);
        self
    }

    /// Intermediate waypoints n (default [`DEFAULT_WAYPOINTS`]; with the guided encoding,
    /// the least number: a guide with more bends gets one waypoint per bend).
    pub fn waypoints(mut self, n: usize) -> Self {
        self.waypoints = n;
        self
    }

    /// The encoding (default [`Encoding::Guided`]; the paper's is [`Encoding::Line`]).
    pub fn encoding(mut self, e: Encoding) -> Self {
        self.encoding = e;
        self
    }

    /// Cap safety at this distance (eq. 6's safe distance; default none).
    pub fn safe_distance(mut self, d: Option<f64>) -> Self {
        self.safe_distance = d;
        self
    }

    /// The seed (default 0). The same seed gives the same routes for any thread count.
    pub fn seed(mut self, s: u64) -> Self {
        self.seed = s;
        self
    }

    /// Threads for evaluating the colony (default: the current rayon pool).
    pub fn threads(mut self, n: Option<usize>) -> Self {
        self.threads = n;
        self
    }

    /// What the routes are optimised for: 1 to 3 [`RouteObjective`](crate::objectives::RouteObjective)s
    /// (default: length and safety for the multi-objective algorithms, length for ABC,
    /// which takes one objective only).
    pub fn objectives(mut self, objectives: ObjectiveSet) -> Self {
        self.objectives = Some(objectives);
        self
    }

    /// The robot's minimum turn radius R (world units; default 0: routes are polylines).
    /// With R > 0 every corner of a route is filleted by the largest arc of radius ≥ R
    /// that fits ([`smooth::fillet`]); a route counts as feasible only if that path is
    /// collision-free, and its length and safety are the path's.
    pub fn min_turn_radius(mut self, radius: f64) -> Self {
        self.min_turn_radius = radius;
        self
    }

    /// Stop after this many objective evaluations as well (default: none, only the
    /// iterations and patience stop a run); for comparisons at equal evaluations.
    pub fn max_evaluations(mut self, budget: Option<u64>) -> Self {
        self.max_evaluations = budget;
        self
    }

    /// Which IMOABC reading plans (IMOABC only; the colony stays
    /// [`colony`](Self::colony)). Default: [`default_reading`].
    pub fn imoabc_reading(mut self, reading: ImoabcReading) -> Self {
        self.imoabc_reading = Some(reading);
        self
    }

    /// A callback after every cycle; returning `ControlFlow::Break(())` stops the run.
    pub fn observer(mut self, f: impl FnMut(&Progress) -> ControlFlow<()> + Send + 'o) -> Self {
        self.observer = Some(Box::new(f));
        self
    }

    /// Checks the settings and endpoints and builds the path problem.
    pub fn problem(&self) -> Result<PathProblem<'m>, PlanError> {
        let (default_start, default_goal) = self.map.default_endpoints();
        let (start, goal) = self.map.check_endpoints(
            self.start.unwrap_or(default_start),
            self.goal.unwrap_or(default_goal),
        )?;
        if start == goal {
            return Err(PlanError::StartEqualsGoal(start.x, start.y));
        }
        if self.waypoints == 0 {
            return Err(PlanError::InvalidSetting(
                "waypoints must be at least 1".into(),
            ));
        }
        if self.waypoints > MAX_WAYPOINTS {
            return Err(PlanError::InvalidSetting(format!(
                "waypoints must be at most {MAX_WAYPOINTS}, got {}",
                self.waypoints
            )));
        }
        if self.iterations == 0 {
            return Err(PlanError::InvalidSetting(
                "iterations must be at least 1".into(),
            ));
        }
        if let Some(d) = self.safe_distance {
            if d.is_nan() || d <= 0.0 || !d.is_finite() {
                return Err(PlanError::InvalidSetting(format!(
                    "safe distance must be positive, got {d}"
                )));
            }
        }
        if self.threads == Some(0) {
            return Err(PlanError::InvalidSetting(
                "threads must be at least 1".into(),
            ));
        }
        let objectives = match (&self.objectives, self.algorithm.is_multi_objective()) {
            (None, true) => ObjectiveSet::length_safety(),
            (None, false) => ObjectiveSet::length_only(),
            (Some(o), multi) if multi || o.len() == 1 => o.clone(),
            (Some(o), _) => {
                return Err(PlanError::InvalidSetting(format!(
                    "{} optimises one objective: objectives '{o}' need a multi-objective algorithm",
                    self.algorithm
                )))
            }
        };
        for o in objectives.iter() {
            o.check(self.map).map_err(|message| PlanError::Objective {
                name: o.name().to_string(),
                message,
            })?;
        }
        let decoder = if self.encoding == Encoding::Guided {
            // Objectives that integrate a field (a cost map, or an additive objective probed
            // cell by cell) get the grid's weighted-sum routes; the clearance lattice's
            // guides serve the clearance, and every plan without a field to search.
            let cost_routes = guide_field(&objectives, self.map, self.safe_distance)
                .map(|costs| cost_guides::cost_guides(self.map, &costs, start, goal))
                .unwrap_or_default();
            let clearance_guides =
                cost_routes.is_empty() || objectives.iter().any(|o| o.is_clearance());
            let b = self.map.bounds();
            let (found, bottleneck) = if clearance_guides {
                let graph = crate::roadmap::VisibilityGraph::new(self.map);
                let found = find_guides(&graph, start, goal, GUIDE_LEVELS);
                let bottleneck = found.bottleneck;
                (found.guides, bottleneck)
            } else {
                let widest = cost_routes
                    .iter()
                    .map(|r| self.map.polyline_clearance(r).distance)
                    .fold(0.0, f64::max);
                (Vec::new(), widest)
            };
            let max_offset = (2.0 * bottleneck).max(0.02 * (b.max - b.min).norm());
            let mut polylines: Vec<&[Point]> = found.iter().map(|g| g.points.as_slice()).collect();
            polylines.extend(cost_routes.iter().map(Vec::as_slice));
            Decoder::guided(start, goal, &polylines, self.waypoints, max_offset)
        } else {
            Decoder::new(
                self.encoding,
                start,
                goal,
                self.waypoints,
                self.map.bounds(),
            )
        };
        if !(self.min_turn_radius >= 0.0 && self.min_turn_radius.is_finite()) {
            return Err(PlanError::InvalidSetting(format!(
                "minimum turn radius must be finite and at least 0, got {}",
                self.min_turn_radius
            )));
        }
        if self.max_evaluations == Some(0) {
            return Err(PlanError::InvalidSetting(
                "max evaluations must be at least 1".into(),
            ));
        }
        Ok(
            PathProblem::new(self.map, decoder, self.safe_distance, objectives)
                .with_min_turn_radius(self.min_turn_radius),
        )
    }

    /// Runs the plan: guides, colony and tightening all on `threads` threads (default:
    /// rayon's global pool, all cores).
    pub fn plan(self) -> Result<PlanResult, PlanError> {
        match self.threads {
            None => self.plan_here(),
            Some(0) => Err(PlanError::InvalidSetting(
                "threads must be at least 1".into(),
            )),
            Some(n) => rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .map_err(|e| PlanError::InvalidSetting(format!("cannot start {n} threads: {e}")))?
                .install(|| self.plan_here()),
        }
    }

    /// [`plan`](Self::plan) on the current rayon pool.
    fn plan_here(mut self) -> Result<PlanResult, PlanError> {
        let problem = self.problem()?;
        let limit = imoabc_core::max_population_values();
        if self
            .colony
            .checked_mul(imoabc_core::Problem::dimension(&problem))
            .is_none_or(|v| v > limit)
        {
            return Err(PlanError::InvalidSetting(format!(
                "colony {} is too large: with {} decision variables a run would hold more than {limit} values",
                self.colony,
                imoabc_core::Problem::dimension(&problem)
            )));
        }
        let reading = self
            .imoabc_reading
            .unwrap_or_else(|| default_reading(problem.objectives()));
        let settings = AlgorithmSettings {
            colony: self.colony,
            imoabc_reading: reading,
            ..AlgorithmSettings::new(self.algorithm)
        };
        let mut termination = Termination::cycles(self.iterations);
        termination.max_evaluations = self.max_evaluations;
        let options = RunOptions::new(self.seed, termination);
        let iterations = self.iterations;
        // Reserve for a typical run only: `iterations` may be huge (a run stopped by an
        // observer or the patience rule), and the history grows as cycles complete.
        let mut history = Vec::with_capacity(iterations.saturating_add(1).min(4096));
        let mut user = self.observer.take();
        let mut stall = Stall::new(
            self.patience
                .unwrap_or_else(|| default_patience(self.encoding)),
            problem.objectives(),
            problem.decoder().waypoints(),
        );
        let positions = (
            problem.objectives().position("length"),
            problem.objectives().position("safety"),
        );
        let mut watch = |r: &CycleReport<'_>| {
            let point = history_point(r, positions);
            history.push(point);
            if stall.stagnant(r) {
                return ControlFlow::Break(());
            }
            match user.as_mut() {
                Some(f) => f(&Progress {
                    cycle: r.cycle,
                    cycles: iterations,
                    history: point,
                }),
                None => ControlFlow::Continue(()),
            }
        };
        let result = settings.run(&problem, &options, Some(&mut watch))?;
        let tighten = problem.decoder().encoding() == Encoding::Guided;
        let routes = routes_of(&problem, &result.solutions, tighten);
        if let Some((name, value)) = problem.failure() {
            return Err(PlanError::Objective {
                name: name.clone(),
                message: format!("gave {value} for a route (objectives must be finite numbers)"),
            });
        }
        Ok(PlanResult {
            objectives: problem.objectives().names(),
            min_turn_radius: problem.min_turn_radius(),
            routes,
            evaluations: result.evaluations,
            cycles: result.cycles,
            stop_reason: result.stop_reason,
            history,
        })
    }
}

/// The field the guides search for `objectives` (ARCHITECTURE.md, "Objectives"): the
/// cost map of the first objective that has one, else the probed field
/// ([`cost_guides::probed_cost_map`]) of the first
/// [`additive`](crate::objectives::RouteObjective::additive) objective; `None` when
/// neither exists.
fn guide_field<'a>(
    objectives: &'a ObjectiveSet,
    map: &ObstacleMap,
    safe_distance: Option<f64>,
) -> Option<std::borrow::Cow<'a, imoabc_geometry::CostMap>> {
    if let Some(costs) = objectives.iter().find_map(|o| o.cost_map()) {
        return Some(std::borrow::Cow::Borrowed(costs));
    }
    let b = map.bounds();
    let cap = safe_distance.unwrap_or((b.max - b.min).norm());
    objectives
        .iter()
        .filter(|o| o.additive())
        .find_map(|o| cost_guides::probed_cost_map(map, o.as_ref(), cap))
        .map(std::borrow::Cow::Owned)
}

/// The IMOABC reading a plan gets unless [`Planner::imoabc_reading`] sets one: the
/// one-coordinate reading when tightening keeps every objective (length and safety,
/// [`kept_by_tightening`](crate::objectives::RouteObjective::kept_by_tightening), which
/// the pinned path tables use), the
/// coupled reading ([`ImoabcConfig::coupled`](imoabc_core::algorithms::ImoabcConfig::coupled))
/// for three objectives (README "Smooth routes": at 20,000 evaluations its median 3-D
/// hypervolume is above the anytime reading's on 7 of the 8 bundled map-cases and above
/// the one-coordinate reading's on 8 of 8), and the coupled reading with onlookers at
/// archive members
/// ([`ImoabcConfig::coupled_archive`](imoabc_core::algorithms::ImoabcConfig::coupled_archive))
/// for any other one or two (README "Cost maps").
pub fn default_reading(objectives: &ObjectiveSet) -> ImoabcReading {
    if objectives.len() == 3 {
        ImoabcReading::Coupled
    } else if objectives.iter().all(|o| o.kept_by_tightening()) {
        ImoabcReading::OneCoordinate
    } else {
        ImoabcReading::CoupledArchive
    }
}

/// The stagnation rule of [`Planner::patience`]: the hypervolume of the archive's feasible
/// front, against a reference point fixed from the first feasible front
/// ([`RouteObjective::patience_reference`](crate::objectives::RouteObjective::patience_reference)),
/// must grow by [`PATIENCE_GAIN`] within `patience` cycles. Off for one objective.
struct Stall {
    patience: Option<usize>,
    objectives: ObjectiveSet,
    waypoints: usize,
    reference: Option<Vec<f64>>,
    best: f64,
    since: usize,
}

impl Stall {
    /// The rule for `objectives` on routes with `waypoints` interior waypoints.
    fn new(patience: Option<usize>, objectives: &ObjectiveSet, waypoints: usize) -> Self {
        Self {
            patience: patience.filter(|_| objectives.len() >= 2),
            objectives: objectives.clone(),
            waypoints,
            reference: None,
            best: 0.0,
            since: 0,
        }
    }

    /// Whether the run has made no progress for `patience` cycles (after this report).
    fn stagnant(&mut self, r: &CycleReport<'_>) -> bool {
        let Some(patience) = self.patience else {
            return false;
        };
        let points: Vec<&[f64]> = r
            .front
            .iter()
            .filter(|s| s.is_feasible())
            .map(|s| s.objectives.as_slice())
            .collect();
        if points.is_empty() {
            return false;
        }
        let (objectives, waypoints) = (&self.objectives, self.waypoints);
        let reference = self.reference.get_or_insert_with(|| {
            objectives
                .iter()
                .enumerate()
                .map(|(k, o)| {
                    let best = points.iter().map(|p| p[k]).fold(f64::INFINITY, f64::min);
                    let worst = points
                        .iter()
                        .map(|p| p[k])
                        .fold(f64::NEG_INFINITY, f64::max);
                    o.patience_reference(best, worst, waypoints)
                })
                .collect()
        });
        let hv = imoabc_core::indicators::hypervolume(&points, reference).unwrap_or(0.0);
        if hv > self.best * (1.0 + PATIENCE_GAIN) {
            self.best = hv;
            self.since = 0;
        } else {
            self.since += 1;
        }
        self.since >= patience
    }
}

/// The archive's best length and safety, where `positions` (of length, of safety) says
/// which objectives they are.
fn history_point(r: &CycleReport<'_>, positions: (Option<usize>, Option<usize>)) -> HistoryPoint {
    let feasible = r.front.iter().filter(|s| s.is_feasible());
    let (mut best_length, mut best_safety) = (None::<f64>, None::<f64>);
    for s in feasible {
        if let Some(&length) = positions.0.and_then(|k| s.objectives.get(k)) {
            best_length = Some(best_length.map_or(length, |b| b.min(length)));
        }
        if let Some(&neg) = positions.1.and_then(|k| s.objectives.get(k)) {
            best_safety = Some(best_safety.map_or(-neg, |b| b.max(-neg)));
        }
    }
    HistoryPoint {
        cycle: r.cycle,
        evaluations: r.evaluations,
        best_length,
        best_safety,
    }
}

/// A guided front is filled up to this many routes (where the corridors allow) by
/// [`fill_front`].
pub const FILL_ROUTES: usize = 20;

/// A route measured for the result: its polyline, length, safety and smoothness (of the
/// filleted path when there is one) and its objective values (each in its own direction).
struct Measured {
    points: Vec<Point>,
    length: f64,
    safety: f64,
    smoothness: f64,
    values: Vec<f64>,
    fillet: Option<FilletedPath>,
}

impl Measured {
    /// The objective values as the optimizers see them (all minimised).
    fn minimised(&self, problem: &PathProblem<'_>) -> Vec<f64> {
        problem
            .objectives()
            .iter()
            .zip(&self.values)
            .map(|(o, &v)| o.direction().minimised(v))
            .collect()
    }
}

/// Measures a collision-free polyline of clearance `safety`: as it is, or through its
/// filleted path when the problem has a minimum turn radius (`None` when that path cannot
/// be made or collides, see [`PathProblem`], or when an objective is not finite on it).
fn measure(problem: &PathProblem<'_>, points: Vec<Point>, safety: f64) -> Option<Measured> {
    let smoothness = turning(&points);
    let fillet = match problem.fillet(&points) {
        None => None,
        Some(Err(_)) => return None,
        Some(Ok(path)) => Some(path),
    };
    let (length, safety, values) = {
        let view = problem.view(&points);
        let view = match &fillet {
            None => view.with_clearance(safety),
            Some(path) => view.with_fillet(path),
        };
        if fillet
            .as_ref()
            .is_some_and(|path| view.clearance() <= path.tolerance)
        {
            return None;
        }
        let values = problem.values(&view)?;
        (view.length(), view.clearance(), values)
    };
    Some(Measured {
        points,
        length,
        safety,
        smoothness,
        values,
        fillet,
    })
}

/// Fills the largest safety gaps of a guided front: while it has fewer than
/// [`FILL_ROUTES`] non-dominated routes, the route below the widest remaining gap is
/// [`polish::inflate`]d to the gap's middle clearance (same corridor, tightened) and
/// string-pulled at it; a result shorter than the route above the gap is a new Pareto
/// route, else the gap is left. Each gap is tried once, so this ends after at most
/// `2 · FILL_ROUTES` inflations. Gaps are those of the (length, safety) projection,
/// whatever the objectives. Returns the number of gaps tried.
fn fill_front(problem: &PathProblem<'_>, routes: &mut Vec<Measured>) -> usize {
    let map = problem.map();
    let mut tried: Vec<(f64, f64)> = Vec::new();
    for _ in 0..2 * FILL_ROUTES {
        // The non-dominated routes by rising safety (and length).
        let objective = |i: usize| [routes[i].length, -routes[i].safety];
        let mut front: Vec<usize> = (0..routes.len())
            .filter(|&i| {
                !(0..routes.len())
                    .any(|j| imoabc_core::pareto::pareto_dominates(&objective(j), &objective(i)))
            })
            .collect();
        front.sort_by(|&a, &b| routes[a].safety.total_cmp(&routes[b].safety));
        front.dedup_by(|a, b| {
            routes[*a].length == routes[*b].length && routes[*a].safety == routes[*b].safety
        });
        if front.len() >= FILL_ROUTES {
            return tried.len();
        }
        let gap = front
            .windows(2)
            .map(|w| (w[0], w[1]))
            .filter(|&(lo, hi)| !tried.contains(&(routes[lo].safety, routes[hi].safety)))
            .max_by(|a, b| {
                (routes[a.1].safety - routes[a.0].safety)
                    .total_cmp(&(routes[b.1].safety - routes[b.0].safety))
            });
        let Some((lo, hi)) = gap else {
            return tried.len();
        };
        tried.push((routes[lo].safety, routes[hi].safety));
        let target = 0.5 * (routes[lo].safety + routes[hi].safety);
        // String-pulled at the target: inflation subdivides the route twice, and a route
        // filled from a filled one would grow fourfold again (on the narrow maze, routes
        // of 47,745 points).
        let Some(points) =
            polish::inflate(map, &routes[lo].points, target).map(|p| guides::pull(map, &p, target))
        else {
            continue;
        };

        if map.polyline_collides(&points) {
            continue;
        }
        let safety = problem.safety_of(&points);
        let Some(m) = measure(problem, points, safety) else {
            continue;
        };
        if m.safety > routes[lo].safety && m.length < routes[hi].length {
            routes.push(m);
        }
    }
    tried.len()
}

/// The route itself when it is collision-free; else, when it only touches obstacles by
/// rounding (its inside length within [`inside_tolerance`](crate::roadmap::inside_tolerance)
/// of zero on every segment: waypoints on a guide's segment between obstacle corners lie
/// a few ulps off it), the route without its waypoints that lie within rounding of the
/// segment between their neighbours, if that is collision-free; else `None`.
fn touching_free(map: &ObstacleMap, route: Vec<Point>) -> Option<Vec<Point>> {
    if !map.polyline_collides(&route) {
        return Some(route);
    }
    let grazes = route.windows(2).all(|w| {
        map.segment_inside_length(w[0], w[1]) <= crate::roadmap::inside_tolerance(w[0], w[1])
    });
    if !grazes {
        return None;
    }
    let mut kept: Vec<Point> = Vec::with_capacity(route.len());
    for &q in &route {
        while let [.., a, m] = kept[..] {
            let off = crate::roadmap::segment_box_dist2(a, q, m, m).sqrt();
            if off <= crate::roadmap::inside_tolerance(a, q) && !map.segment_collides(a, q) {
                kept.pop();
            } else {
                break;
            }
        }
        kept.push(q);
    }
    (!map.polyline_collides(&kept)).then_some(kept)
}

/// `points` subdivided (midpoints inserted) until it has at least `least` points; as it is
/// when the subdivided route collides (a midpoint is a rounding off its segment: on a
/// route that touches an obstacle's corner it may cut into it).
fn with_least_points(map: &ObstacleMap, points: Vec<Point>, least: usize) -> Vec<Point> {
    if points.len() >= least {
        return points;
    }
    let mut more = polish::subdivide(&points);
    while more.len() < least {
        more = polish::subdivide(&more);
    }
    if map.polyline_collides(&more) {
        points
    } else {
        more
    }
}

/// Turns the optimizer's feasible set into routes: re-evaluates the objectives on the
/// decoded waypoints (after [`polish::tighten`]ing each at its own safety when `tighten`
/// is set; tightening keeps length and clearance from getting worse, so with any other
/// objective, or a minimum turn radius, the untightened route is offered too), drops any
/// route that an exact segment test finds colliding (none should) or whose fillets fail,
/// fills the largest safety gaps of a guided front that has safety as an objective
/// ([`fill_front`]), merges routes with the same rounded objectives, keeps the
/// non-dominated ones and ranks them by fuzzy membership over the plan's objectives.
fn routes_of(problem: &PathProblem<'_>, solutions: &[Solution], tighten: bool) -> Vec<Route> {
    use rayon::prelude::*;
    let map = problem.map();
    let tightening_keeps_all = problem.objectives().iter().all(|o| o.kept_by_tightening());
    let keep_raw = !tighten || !tightening_keeps_all || problem.min_turn_radius() > 0.0;
    let measured: Vec<Vec<Measured>> = solutions
        .par_iter()
        .map(|s| {
            let mut out = Vec::new();
            let Some(raw) = touching_free(map, problem.route(&s.x)) else {
                return out;
            };
            let raw_safety = problem.safety_of(&raw);
            if tighten {
                let mut points = polish::subdivide(&raw);
                polish::tighten(map, &mut points, raw_safety);
                if let Some(points) = touching_free(map, points) {
                    let safety = problem.safety_of(&points);
                    out.extend(measure(problem, points, safety));
                }
            }
            if keep_raw {
                out.extend(measure(problem, raw, raw_safety));
            }
            out
        })
        .collect();
    let mut measured: Vec<Measured> = measured.into_iter().flatten().collect();
    if tighten && problem.objectives().iter().any(|o| o.is_clearance()) {
        fill_front(problem, &mut measured);
    }
    let mut routes: Vec<(Route, Vec<f64>)> = Vec::new();
    // Every route has at least the encoding's waypoints, as decoded routes do; a filled
    // route (string-pulled) may have fewer, and gets midpoints (the route does not change)
    // unless they would collide.
    let least = problem.decoder().waypoints() + 2;
    for mut m in measured {
        m.points = with_least_points(map, m.points, least);
        let v = m.minimised(problem);
        let key = |v: &[f64]| v.iter().map(|x| (x * 1e9).round()).collect::<Vec<f64>>();
        if routes.iter().any(|(_, w)| key(w) == key(&v)) {
            continue;
        }
        routes.push((
            Route {
                rank: 0,
                waypoints: m.points.iter().map(|p| [p.x, p.y]).collect(),
                length: m.length,
                safety: m.safety,
                smoothness: m.smoothness,
                objectives: problem
                    .objectives()
                    .names()
                    .into_iter()
                    .zip(m.values)
                    .collect(),
                membership: 0.0,
                fillet: m.fillet,
            },
            v,
        ));
    }
    // Keep only the non-dominated routes.
    let keep: Vec<bool> = routes
        .iter()
        .map(|(_, a)| {
            !routes
                .iter()
                .any(|(_, b)| imoabc_core::pareto::pareto_dominates(b, a))
        })
        .collect();
    let kept: Vec<(Route, Vec<f64>)> = routes
        .into_iter()
        .zip(keep)
        .filter(|(_, k)| *k)
        .map(|(r, _)| r)
        .collect();
    let refs: Vec<&[f64]> = kept.iter().map(|(_, v)| v.as_slice()).collect();
    let memberships = fuzzy_membership(&refs);
    let mut kept: Vec<Route> = kept
        .into_iter()
        .zip(memberships)
        .map(|((mut r, _), m)| {
            r.membership = m;
            r
        })
        .collect();
    kept.sort_by(|a, b| {
        b.membership
            .total_cmp(&a.membership)
            .then(a.length.total_cmp(&b.length))
    });
    for (i, r) in kept.iter_mut().enumerate() {
        r.rank = i + 1;
    }
    kept
}
