//! IMOABC, the paper's improved MOABC (§3.1, steps 1–9): the eq.-13 global neighbourhood
//! search operator for employed bees, eq.-3 onlookers, scouts, an external archive pruned
//! by neighbourhood radius (§3.1.1) and iterative crowding truncation after
//! non-dominated sorting (§3.1.2), and the eq. 11–12 fuzzy ranking of the final set
//! (§3.1.3, applied by [`crate::optimize`]).

use super::colony::IncomparableRule;
use super::mo_colony::{self, ColonySettings, ColonyState, EmployedMove, GlobalForm, GuideSelection};
use crate::driver::{Algorithm, Context};
use crate::error::Result;
use crate::pareto::archive::ArchiveConfig;
use crate::problem::Problem;
use crate::solution::Solution;
use serde::{Deserialize, Serialize};

/// Configuration of [`Imoabc`]. `Default` is the paper's (colony 100, limit 100;
/// Table 1), an archive of 100 and a neighbourhood radius of 0.002 in normalised
/// objective space; eq. 13 is read shift-invariantly and changes one coordinate per move
/// (measured best on UF1–UF6; see the README's "Reading eq. 13").
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ImoabcConfig {
    /// Number of food sources SN.
    pub colony: usize,
    /// Trials without improvement before a source is abandoned.
    pub limit: usize,
    /// The external archive: capacity and neighbourhood radius R_n.
    pub archive: ArchiveConfig,
    /// How x_gbest of eq. 13 is drawn from the archive (the first front).
    pub guide: GuideSelection,
    /// The reading of eq. 13.
    pub global_form: GlobalForm,
    /// Probability that eq. 13 changes a coordinate besides the one it always changes
    /// (0 = one coordinate, like eq. 2; 1 = every coordinate, as printed).
    pub global_rate: f64,
    /// Coordinates changed by the onlookers' eq.-2 move.
    pub dims_per_move: usize,
    /// Greedy selection when neither source nor candidate dominates.
    pub incomparable: IncomparableRule,
}

impl Default for ImoabcConfig {
    fn default() -> Self {
        Self {
            colony: 100,
            limit: 100,
            archive: ArchiveConfig { capacity: 100, neighbourhood_radius: 0.002 },
            guide: GuideSelection::CrowdingTournament,
            global_form: GlobalForm::ShiftInvariant,
            global_rate: 0.0,
            dims_per_move: 1,
            incomparable: IncomparableRule::Random,
        }
    }
}

/// The improved multi-objective artificial bee colony (IMOABC).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Imoabc {
    /// The configuration.
    pub config: ImoabcConfig,
}

impl Imoabc {
    /// An IMOABC with the given configuration.
    pub fn new(config: ImoabcConfig) -> Self {
        Self { config }
    }

    fn settings(&self) -> ColonySettings {
        let c = &self.config;
        ColonySettings {
            colony: c.colony,
            limit: c.limit,
            archive: c.archive,
            employed: EmployedMove::GlobalNeighbourhood { form: c.global_form, rate: c.global_rate },
            guide: c.guide,
            dims_per_move: c.dims_per_move,
            incomparable: c.incomparable,
        }
    }
}

impl Algorithm for Imoabc {
    type State = ColonyState;

    fn name(&self) -> &'static str {
        "imoabc"
    }

    fn validate(&self) -> Result<()> {
        self.settings().validate()
    }

    fn initialize<P: Problem + ?Sized>(&self, ctx: &mut Context<'_, P>) -> Result<ColonyState> {
        mo_colony::initialize(&self.settings(), ctx)
    }

    fn cycle<P: Problem + ?Sized>(&self, state: &mut ColonyState, ctx: &mut Context<'_, P>) -> Result<()> {
        mo_colony::cycle(&self.settings(), state, ctx)
    }

    fn front<'s>(&self, state: &'s ColonyState) -> &'s [Solution] {
        state.archive().members()
    }
}

