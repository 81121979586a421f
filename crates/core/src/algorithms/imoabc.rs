//! IMOABC, the paper's improved MOABC (§3.1, steps 1–9): the eq.-13 global neighbourhood
//! search operator for employed bees, onlookers that prefer low non-dominated rank and
//! large crowding distance (§3.1.2), eq.-1 scouts, an external archive pruned
//! by neighbourhood radius (§3.1.1) and iterative crowding truncation after
//! non-dominated sorting (§3.1.2), and the eq. 11–12 fuzzy ranking of the final set
//! (§3.1.3, applied by [`crate::optimize`]).

use super::colony::IncomparableRule;
use super::mo_colony::{
    self, ColonySettings, ColonyState, EmployedMove, GlobalForm, GuideSelection, OnlookerNeighbour,
    OnlookerSelection,
};
use crate::driver::{Algorithm, Context};
use crate::error::Result;
use crate::pareto::archive::ArchiveConfig;
use crate::problem::Problem;
use crate::solution::Solution;
use serde::{Deserialize, Serialize};

/// Configuration of [`Imoabc`]. `Default` is the paper's (colony 100, limit 100;
/// Table 1) with these readings of the places where the paper is loose (measured on
/// UF1–UF6, 30 variables; `docs/uf-results.md` has the numbers):
///
/// - archive of 100, neighbourhood radius R_n = 0.002 in objective space normalised by
///   the archive's extremes (§3.1.1), then crowding truncation (§3.1.2);
/// - x_gbest of eq. 13: binary tournament on crowding distance among the archive
///   members (the first front), the less crowded wins ([`GuideSelection::CrowdingTournament`]);
/// - eq. 13 read shift-invariantly ([`GlobalForm::ShiftInvariant`]) and applied to one
///   random coordinate (`global_rate = 0`; as printed, every coordinate, IGD rises
///   10× on UF1);
/// - greedy selection keeps the source unless the candidate dominates it
///   ([`IncomparableRule::KeepSource`]: "individuals with better fitness values have a
///   chance to survive", §3.1.4); every candidate is still offered to the archive;
/// - onlookers choose by binary tournament on (rank, crowding distance) of the colony
///   ([`OnlookerSelection::RankCrowding`], §3.1.2) and move by eq. 2 with a colony
///   neighbour;
/// - scouts restart by eq. 1 (step 6).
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
    /// How onlookers choose a food source (step 4).
    #[serde(default)]
    pub onlooker_selection: OnlookerSelection,
    /// Where the onlookers' eq.-2 neighbour comes from.
    #[serde(default)]
    pub onlooker_neighbour: OnlookerNeighbour,
}

impl Default for ImoabcConfig {
    fn default() -> Self {
        Self {
            colony: 100,
            limit: 100,
            archive: ArchiveConfig {
                capacity: 100,
                neighbourhood_radius: 0.002,
            },
            guide: GuideSelection::CrowdingTournament,
            global_form: GlobalForm::ShiftInvariant,
            global_rate: 0.0,
            dims_per_move: 1,
            incomparable: IncomparableRule::KeepSource,
            onlooker_selection: OnlookerSelection::RankCrowding,
            onlooker_neighbour: OnlookerNeighbour::Colony,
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
            employed: EmployedMove::GlobalNeighbourhood {
                form: c.global_form,
                rate: c.global_rate,
            },
            guide: c.guide,
            dims_per_move: c.dims_per_move,
            incomparable: c.incomparable,
            onlooker_selection: c.onlooker_selection,
            onlooker_neighbour: c.onlooker_neighbour,
        }
    }
}

impl Algorithm for Imoabc {
    type State = ColonyState;

    fn name(&self) -> &'static str {
        "imoabc"
    }

    fn population(&self) -> usize {
        self.config.colony
    }

    fn validate(&self) -> Result<()> {
        self.settings().validate()
    }

    fn initialize<P: Problem + ?Sized>(&self, ctx: &mut Context<'_, P>) -> Result<ColonyState> {
        mo_colony::initialize(&self.settings(), ctx)
    }

    fn cycle<P: Problem + ?Sized>(
        &self,
        state: &mut ColonyState,
        ctx: &mut Context<'_, P>,
    ) -> Result<()> {
        mo_colony::cycle(&self.settings(), state, ctx)
    }

    fn front<'s>(&self, state: &'s ColonyState) -> &'s [Solution] {
        state.archive().members()
    }
}
