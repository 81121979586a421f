//! MOABC (Hedayatzadeh et al. 2010; paper §2.1, eq. 1–3): archive-guided employed bees,
//! dominance-based onlooker probabilities, scouts, and an external archive clipped by
//! crowding distance.

use super::colony::IncomparableRule;
use super::mo_colony::{
    self, ColonySettings, EmployedMove, GuideSelection, OnlookerBase, OnlookerNeighbour,
    OnlookerSelection,
};
use crate::pareto::archive::ArchiveConfig;
use serde::{Deserialize, Serialize};

/// Configuration of [`Moabc`]. `Default` is the paper's (colony 100, limit 100; Table 1)
/// with an archive of 100.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MoabcConfig {
    /// Number of food sources SN.
    pub colony: usize,
    /// Trials without improvement before a source is abandoned.
    pub limit: usize,
    /// Capacity of the external archive (crowding clipping beyond it).
    pub archive_capacity: usize,
    /// Coordinates changed by an eq.-2 move (classic: 1).
    pub dims_per_move: usize,
    /// Greedy selection when neither source nor candidate dominates.
    pub incomparable: IncomparableRule,
}

impl Default for MoabcConfig {
    fn default() -> Self {
        Self {
            colony: 100,
            limit: 100,
            archive_capacity: 100,
            dims_per_move: 1,
            incomparable: IncomparableRule::Random,
        }
    }
}

/// The multi-objective artificial bee colony of the paper's §2.1.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Moabc {
    /// The configuration.
    pub config: MoabcConfig,
}

impl Moabc {
    /// A MOABC with the given configuration.
    pub fn new(config: MoabcConfig) -> Self {
        Self { config }
    }

    fn settings(&self) -> ColonySettings {
        let c = &self.config;
        ColonySettings {
            colony: c.colony,
            limit: c.limit,
            archive: ArchiveConfig::with_capacity(c.archive_capacity),
            employed: EmployedMove::ArchiveGuided,
            guide: GuideSelection::Uniform,
            dims_per_move: c.dims_per_move,
            incomparable: c.incomparable,
            onlooker_selection: OnlookerSelection::DominanceCount,
            onlooker_neighbour: OnlookerNeighbour::Colony,
            onlooker_base: OnlookerBase::Source,
            employed_schedule: None,
            onlooker_schedule: None,
            scout_line: 0.0,
            employed_near: 0.0,
            employed_near_schedule: None,
            run_moves: None,
        }
    }
}

mo_colony::colony_algorithm!(Moabc, "moabc");
