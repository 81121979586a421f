//! The planner's builder: settings, checks, the path problem and the run.

use super::cost_guides;
use super::finish::routes_of;
use super::stall::{history_point, Stall};
use super::{
    default_patience, find_guides, Decoder, Encoding, PathProblem, PlanError, PlanResult, Preset,
    Progress,
};
use crate::algorithm::{AlgorithmKind, AlgorithmSettings};
use crate::objectives::ObjectiveSet;
use imoabc_core::algorithms::ImoabcReading;
use imoabc_core::{CycleReport, RunOptions, Termination};
use imoabc_geometry::{ObstacleMap, Point};
use std::ops::ControlFlow;

type ProgressFn<'a> = dyn FnMut(&Progress) -> ControlFlow<()> + Send + 'a;

/// Clearance thresholds of the guide search (see [`guides`](super::guides)).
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
    /// [`PATIENCE_GAIN`](super::PATIENCE_GAIN) (relative) for this many cycles; `None` always runs all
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
    /// that fits ([`smooth::fillet`](super::smooth::fillet)); a route counts as feasible only if that path is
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
        let objectives = problem.objectives();
        let mut watch = |r: &CycleReport<'_>| {
            let point = history_point(r, objectives);
            history.push(point.clone());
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
            labels: problem.objectives().labels(),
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
