//! When a plan stops early: the stagnation rule of [`Planner::patience`](super::Planner::patience),
//! and the history point of each cycle.

use super::preset::PATIENCE_GAIN;
use super::result::HistoryPoint;
use crate::objectives::ObjectiveSet;
use imoabc_core::CycleReport;
use std::collections::BTreeMap;

/// The stagnation rule of [`Planner::patience`]: the hypervolume of the archive's feasible
/// front, against a reference point fixed from the first feasible front
/// ([`RouteObjective::patience_reference`](crate::objectives::RouteObjective::patience_reference)),
/// must grow by [`PATIENCE_GAIN`] within `patience` cycles. Off for one objective.
pub(super) struct Stall {
    patience: Option<usize>,
    objectives: ObjectiveSet,
    waypoints: usize,
    reference: Option<Vec<f64>>,
    best: f64,
    since: usize,
}

impl Stall {
    /// The rule for `objectives` on routes with `waypoints` interior waypoints.
    pub(super) fn new(
        patience: Option<usize>,
        objectives: &ObjectiveSet,
        waypoints: usize,
    ) -> Self {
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
    pub(super) fn stagnant(&mut self, r: &CycleReport<'_>) -> bool {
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

/// The archive's best value of each of the plan's `objectives` (the front holds them
/// minimised; the history reports each in its own direction).
pub(super) fn history_point(r: &CycleReport<'_>, objectives: &ObjectiveSet) -> HistoryPoint {
    let mut best = BTreeMap::new();
    for (k, objective) in objectives.iter().enumerate() {
        let least = r
            .front
            .iter()
            .filter(|s| s.is_feasible())
            .filter_map(|s| s.objectives.get(k).copied())
            .reduce(f64::min);
        if let Some(least) = least {
            best.insert(
                objective.name().to_string(),
                objective.direction().minimised(least),
            );
        }
    }
    HistoryPoint {
        cycle: r.cycle,
        evaluations: r.evaluations,
        best,
    }
}
