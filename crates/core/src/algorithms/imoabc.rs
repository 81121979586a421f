//! IMOABC, the paper's improved MOABC (§3.1, steps 1–9): the eq.-13 global neighbourhood
//! search operator for employed bees, onlookers that prefer low non-dominated rank and
//! large crowding distance (§3.1.2), eq.-1 scouts, an external archive pruned
//! by neighbourhood radius (§3.1.1) and iterative crowding truncation after
//! non-dominated sorting (§3.1.2), and the eq. 11–12 fuzzy ranking of the final set
//! (§3.1.3, applied by [`crate::optimize`]).

use super::colony::IncomparableRule;
use super::mo_colony::{
    self, ColonySettings, EmployedMove, GlobalForm, GuideSelection, OnlookerBase,
    OnlookerNeighbour, OnlookerSelection, RateSchedule, RunMoves,
};
use crate::pareto::archive::{ArchiveConfig, Truncation};
use serde::{Deserialize, Serialize};

/// Configuration of [`Imoabc`]. `Default` is the **anytime** reading
/// ([`ImoabcReading::Anytime`]), measured on ZDT1–4, 6 at 30,000 evaluations and UF1–UF6 at
/// 100,000 and 500,000 (`docs/uf-results.md` has the numbers):
///
/// - colony SN = 20 food sources (the paper's Table 1 has 100, kept by
///   [`ImoabcConfig::one_coordinate`] and [`ImoabcConfig::paper`]): a small colony runs
///   five times as many cycles on the same budget, which a one-coordinate search in many
///   dimensions needs; the archive keeps 100 members, so the front is as large as before;
/// - limit 150 (trials before a scout, step 6);
/// - the onlookers' eq.-2 move changes one random coordinate plus each other with a
///   decaying modification rate ([`RateSchedule`], Akay & Karaboga 2012): 0.3 at the
///   start, falling linearly to 0 (one coordinate, eq. 2 as printed) when the budget is
///   spent or after 1,000 evaluations per decision variable, whichever comes first;
/// - x_gbest of eq. 13 is, with a probability rising linearly from 0 to 0.8 on the same
///   clock (budget spent or 1,000 evaluations per variable), the archive member nearest to
///   the source in objective space ([`ImoabcConfig::employed_near_schedule`]), otherwise
///   the crowding tournament below: late in a run a source copies coordinates from the
///   converged point next to it on the front instead of from a far one, which matters
///   when the Pareto set is curved (each coordinate's optimum depends on where on the
///   front the source is; UF3 at 500,000 evaluations: 0.105 → 0.056);
/// - scouts restart with probability 0.7 on the archive's front
///   ([`ImoabcConfig::scout_line`]): at `x_g + φ (x_g − x_h)` for an archive member x_g
///   drawn like x_gbest, its neighbour x_h along the front and one `φ ~ U(−1, 1)`
///   (restarts that keep what the archive has learnt), otherwise by eq. 1;
/// - archive of 100, neighbourhood radius R_n = 0.002 in objective space normalised by
///   the archive's extremes (§3.1.1), then crowding truncation (§3.1.2);
/// - otherwise x_gbest of eq. 13: binary tournament on crowding distance among the
///   archive members (the first front), the less crowded wins
///   ([`GuideSelection::CrowdingTournament`]);
/// - eq. 13 read shift-invariantly ([`GlobalForm::ShiftInvariant`]) and applied to one
///   random coordinate (`global_rate = 0`; as printed, every coordinate, IGD rises
///   10× on UF1);
/// - greedy selection keeps the source unless the candidate dominates it
///   ([`IncomparableRule::KeepSource`]: "individuals with better fitness values have a
///   chance to survive", §3.1.4); every candidate is still offered to the archive;
/// - onlookers choose by binary tournament on (rank, crowding distance) of the colony
///   ([`OnlookerSelection::RankCrowding`], §3.1.2) and move by eq. 2 with a colony
///   neighbour.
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
    /// Where the onlookers' eq.-2 move starts.
    #[serde(default)]
    pub onlooker_base: OnlookerBase,
    /// A decaying modification rate for eq. 13, replacing `global_rate`.
    #[serde(default)]
    pub employed_schedule: Option<RateSchedule>,
    /// A decaying modification rate for the onlookers' eq. 2, replacing `dims_per_move`.
    #[serde(default)]
    pub onlooker_schedule: Option<RateSchedule>,
    /// Probability that a scout restarts on the archive's front instead of by eq. 1 (see
    /// [`ColonySettings::scout_line`]; 0: always eq. 1).
    #[serde(default)]
    pub scout_line: f64,
    /// Probability that x_gbest of eq. 13 is the archive member nearest to the source in
    /// objective space (see [`ColonySettings::employed_near`]; 0: always `guide`).
    #[serde(default)]
    pub employed_near: f64,
    /// A schedule for that probability, replacing `employed_near` (`None`: fixed).
    #[serde(default)]
    pub employed_near_schedule: Option<RateSchedule>,
    /// Moves on contiguous runs of coordinates, for problems whose coordinates are
    /// ordered (see [`RunMoves`]; `None` in every reading: the moves pick coordinates
    /// one by one).
    #[serde(default)]
    pub run_moves: Option<RunMoves>,
}

impl Default for ImoabcConfig {
    fn default() -> Self {
        Self::anytime()
    }
}

impl ImoabcConfig {
    /// The anytime reading, `Default` (see [`ImoabcConfig`]): colony 20, limit 150, a
    /// decaying modification rate for the onlookers, a growing share of nearest-member
    /// guides for eq. 13 and scouts that mostly restart on the archive's front, on top of
    /// [`ImoabcConfig::one_coordinate`].
    pub fn anytime() -> Self {
        Self {
            colony: 20,
            limit: 150,
            onlooker_schedule: Some(RateSchedule {
                start: 0.3,
                end: 0.0,
                power: 1.0,
                horizon: 1.0,
                per_dimension: Some(1000.0),
            }),
            scout_line: 0.7,
            employed_near_schedule: Some(RateSchedule {
                start: 0.0,
                end: 0.8,
                power: 1.0,
                horizon: 1.0,
                per_dimension: Some(1000.0),
            }),
            ..Self::one_coordinate()
        }
    }

    /// The anytime reading for problems whose coordinates act together, such as a route's
    /// waypoints (the planner's reading for three objectives): eq. 13 also changes each
    /// other coordinate with a modification rate decaying from 0.8 to 0 on the onlookers'
    /// clock (every coordinate, as printed, is close to the start; one, like eq. 2, at the
    /// end). The archive is truncated by hypervolume contributions
    /// ([`Truncation::Hypervolume`]) instead of crowding distance, which spreads a
    /// three-objective front poorly. A source moves to a candidate that neither dominates
    /// nor is dominated by it when the candidate entered the archive
    /// ([`IncomparableRule::AcceptIfArchived`]): the more objectives, the more candidates are
    /// incomparable with their source, and keeping the source then holds it where the
    /// archive has moved on. On the bundled maps it raised IMOABC's median 3-D
    /// hypervolume of (length, safety, smoothness) above the anytime reading's (README
    /// "Smooth routes"); on UF1–UF6 such moves cost convergence (`docs/uf-results.md`).
    pub fn coupled() -> Self {
        Self {
            employed_schedule: Some(RateSchedule {
                start: 0.8,
                end: 0.0,
                power: 1.0,
                horizon: 1.0,
                per_dimension: Some(1000.0),
            }),
            archive: ArchiveConfig {
                truncation: Truncation::Hypervolume,
                ..Self::anytime().archive
            },
            incomparable: IncomparableRule::AcceptIfArchived,
            ..Self::anytime()
        }
    }

    /// The coupled reading whose onlookers start from archive members drawn like the
    /// employed bees' guides ([`OnlookerBase::Archive`]) instead of from the food source
    /// they chose: they search around the best routes found so far. On (length, cost)
    /// plans of the bundled maps (README "Cost maps") it raised IMOABC's hypervolume at
    /// equal evaluations above NSGA-II's on 7 of 8 cases, where the coupled reading was
    /// above it on 3.
    pub fn coupled_archive() -> Self {
        Self {
            onlooker_base: OnlookerBase::Archive,
            ..Self::coupled()
        }
    }

    /// The previous default, tuned at 500,000 evaluations on UF1–UF6: colony 100, limit
    /// 100, one coordinate per move in both phases, otherwise as [`ImoabcConfig::anytime`].
    pub fn one_coordinate() -> Self {
        Self {
            colony: 100,
            limit: 100,
            archive: ArchiveConfig {
                capacity: 100,
                neighbourhood_radius: 0.002,
                truncation: Truncation::Crowding,
            },
            guide: GuideSelection::CrowdingTournament,
            global_form: GlobalForm::ShiftInvariant,
            global_rate: 0.0,
            dims_per_move: 1,
            incomparable: IncomparableRule::KeepSource,
            onlooker_selection: OnlookerSelection::RankCrowding,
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

    /// The paper read literally (§3.1, steps 1–9, Table 1): colony 100, limit 100, eq. 13
    /// as printed (`r1 x_i + r2 x_gbest + r3 (x_a − x_b)`) on every coordinate, x_gbest
    /// drawn uniformly from the archive, onlookers by eq. 3's roulette (step 4), random
    /// acceptance of incomparable candidates (as MOABC, §2.1), archive of 100 with
    /// R_n = 0.002 and crowding truncation.
    pub fn paper() -> Self {
        Self {
            guide: GuideSelection::Uniform,
            global_form: GlobalForm::AsPrinted,
            global_rate: 1.0,
            incomparable: IncomparableRule::Random,
            onlooker_selection: OnlookerSelection::DominanceCount,
            ..Self::one_coordinate()
        }
    }
}

/// The named IMOABC readings (the command line's `--reading`, experiment tables).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ImoabcReading {
    /// [`ImoabcConfig::anytime`], the default.
    #[default]
    Anytime,
    /// [`ImoabcConfig::one_coordinate`], the default before the anytime reading.
    OneCoordinate,
    /// [`ImoabcConfig::paper`], the paper read literally.
    Paper,
    /// [`ImoabcConfig::coupled`], the anytime reading with many-coordinate eq.-13 moves
    /// early: the planner's for three objectives.
    Coupled,
    /// [`ImoabcConfig::coupled_archive`], the coupled reading whose onlookers search
    /// around archive members: the planner's for objectives other than length and
    /// safety (cost maps, a user's own).
    CoupledArchive,
}

impl ImoabcReading {
    /// Every reading.
    pub const ALL: [ImoabcReading; 5] = [
        ImoabcReading::Anytime,
        ImoabcReading::OneCoordinate,
        ImoabcReading::Paper,
        ImoabcReading::Coupled,
        ImoabcReading::CoupledArchive,
    ];

    /// The name: `anytime`, `one-coordinate`, `paper`, `coupled` or `coupled-archive`.
    pub fn name(self) -> &'static str {
        match self {
            ImoabcReading::Anytime => "anytime",
            ImoabcReading::OneCoordinate => "one-coordinate",
            ImoabcReading::Paper => "paper",
            ImoabcReading::Coupled => "coupled",
            ImoabcReading::CoupledArchive => "coupled-archive",
        }
    }

    /// The configuration of this reading.
    pub fn config(self) -> ImoabcConfig {
        match self {
            ImoabcReading::Anytime => ImoabcConfig::anytime(),
            ImoabcReading::OneCoordinate => ImoabcConfig::one_coordinate(),
            ImoabcReading::Paper => ImoabcConfig::paper(),
            ImoabcReading::Coupled => ImoabcConfig::coupled(),
            ImoabcReading::CoupledArchive => ImoabcConfig::coupled_archive(),
        }
    }
}

impl std::fmt::Display for ImoabcReading {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for ImoabcReading {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|r| r.name().eq_ignore_ascii_case(s.trim()))
            .ok_or_else(|| {
                format!(
                    "unknown IMOABC reading '{s}' (expected anytime, one-coordinate, paper, coupled or coupled-archive)"
                )
            })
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
            onlooker_base: c.onlooker_base,
            employed_schedule: c.employed_schedule,
            onlooker_schedule: c.onlooker_schedule,
            scout_line: c.scout_line,
            employed_near: c.employed_near,
            employed_near_schedule: c.employed_near_schedule,
            run_moves: c.run_moves,
        }
    }
}

mo_colony::colony_algorithm!(Imoabc, "imoabc");
