//! The settings a multi-objective bee colony runs with ([`ColonySettings`]): the moves of
//! the employed and onlooker bees, how guides and sources are chosen, the rate
//! schedules, and their validation.

use crate::algorithms::colony::IncomparableRule;
use crate::algorithms::operators::RunTaper;
use crate::error::{Error, Result};
use crate::pareto::archive::ArchiveConfig;
use serde::{Deserialize, Serialize};

/// The employed bees' move.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EmployedMove {
    /// MOABC (§2.1): eq. 2 with the neighbour x_k drawn from the external archive.
    ArchiveGuided,
    /// IMOABC (§3.1.4): the global neighbourhood search operator of eq. 13,
    /// `v = r1 x_i + r2 x_gbest + r3 (x_a − x_b)`, with (r1, r2, r3) uniform on the
    /// simplex, drawn once per bee update and shared by every coordinate it changes.
    GlobalNeighbourhood {
        /// The form of eq. 13 (see [`GlobalForm`]).
        form: GlobalForm,
        /// Probability that a coordinate takes the eq.-13 value besides the one that
        /// always does; `1` changes every coordinate, as printed in the paper.
        rate: f64,
    },
}

/// How eq. 13 is read.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GlobalForm {
    /// Exactly as printed: `r1 x_i + r2 x_gbest + r3 (x_a − x_b)`. With
    /// `r1 + r2 + r3 = 1` this equals `x_i + r2 (x_gbest − x_i) + r3 (x_a − x_b − x_i)`:
    /// it pulls every coordinate towards 0 by the factor `1 − r3`, so it is not
    /// invariant under a shift of the coordinates.
    AsPrinted,
    /// The shift-invariant reading: `x_i + r2 (x_gbest − x_i) + r3 (x_a − x_b)`, the
    /// same weights without the pull towards the origin.
    ShiftInvariant,
}

/// How a guide (x_k of eq. 2 in MOABC, x_gbest of eq. 13 in IMOABC) is drawn from the
/// archive.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GuideSelection {
    /// Uniformly among the archive's members.
    Uniform,
    /// Binary tournament on crowding distance: of two random members the less crowded one
    /// (sparse regions of the front guide more bees, which spreads the front).
    CrowdingTournament,
}

/// How the onlooker bees choose the food source they exploit (step 4).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum OnlookerSelection {
    /// Roulette wheel on eq. 3, `P_i ∝ dom(i) + 1` (MOABC §2.1; ARCHITECTURE.md, "Reading the paper").
    #[default]
    DominanceCount,
    /// Binary tournament on (non-dominated rank, crowding distance) of the colony: of two
    /// random sources the one of lower rank wins, and of equal rank the less crowded
    /// (§3.1.2: "x is superior to y iff x_rank < y_rank or x_rank = y_rank and
    /// x_dist > y_dist", so that "top-performing individuals have a higher probability
    /// of survival").
    RankCrowding,
}

/// Where the onlookers' eq.-2 neighbour x_k comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum OnlookerNeighbour {
    /// A random other food source, `k ≠ i` (eq. 2 as printed).
    #[default]
    Colony,
    /// An archive member, drawn like the employed bees' guide.
    Archive,
}

/// Where an onlooker's move starts (the x_i of its eq.-2 move).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum OnlookerBase {
    /// The food source it chose (eq. 2 as printed).
    #[default]
    Source,
    /// An archive member drawn like the employed bees' guide (archive-guided onlookers,
    /// in the spirit of "ABC/best" moves): the onlookers search around the best points
    /// found so far, and the candidate replaces the chosen food source when it dominates
    /// it (greedy selection as usual).
    Archive,
}

/// A modification rate that changes over the run (the "modification rate" MR of Akay &
/// Karaboga 2012, made to decay with the budget spent): the probability that a move
/// changes a coordinate besides the one it always changes. Early in a run a move changes
/// many coordinates (fast progress in many dimensions), late in the run one (eq. 2's
/// fine one-coordinate steps):
///
/// `rate(u) = end + (start − end) · (1 − u)^power` for `u < 1`, and `end` after, where
/// `u = max(t / horizon, e / (per_dimension · D))`: `t` in `[0, 1]` is the fraction of the
/// budget spent ([`Context::progress`](crate::driver::Context::progress)), `e` the
/// evaluations spent and `D` the number of decision variables. The second term (when
/// `per_dimension` is set) ends the multi-coordinate phase after a number of evaluations
/// proportional to the dimension, whatever the budget: a long run spends only its start
/// there.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RateSchedule {
    /// The rate at the start of the run, in `[0, 1]`.
    pub start: f64,
    /// The rate from `horizon` on, in `[0, 1]` (0: one coordinate per move).
    pub end: f64,
    /// The shape of the decay (1 linear, larger decays faster at first); positive.
    pub power: f64,
    /// The fraction of the budget, in `(0, 1]`, at which the rate reaches `end`.
    pub horizon: f64,
    /// Evaluations per decision variable after which the rate is `end` at the latest
    /// (`None`: only `horizon` counts).
    #[serde(default)]
    pub per_dimension: Option<f64>,
}

impl RateSchedule {
    /// The rate after the fraction `t` of the budget and `evaluations` evaluations, on a
    /// problem of `dimension` variables.
    #[inline]
    pub fn rate(&self, t: f64, evaluations: u64, dimension: usize) -> f64 {
        let mut u = t / self.horizon;
        if let Some(k) = self.per_dimension {
            u = u.max(evaluations as f64 / (k * dimension.max(1) as f64));
        }
        if u >= 1.0 {
            return self.end;
        }
        self.end + (self.start - self.end) * (1.0 - u).powf(self.power)
    }

    /// Checks that the rates lie in `[0, 1]`, the power is positive and the horizon in
    /// `(0, 1]`.
    pub fn validate(&self) -> Result<()> {
        let unit = |v: f64| (0.0..=1.0).contains(&v);
        if !unit(self.start) || !unit(self.end) {
            return Err(Error::InvalidConfig(format!(
                "rate schedule: start and end must be in [0, 1], got {} and {}",
                self.start, self.end
            )));
        }
        if !(self.power.is_finite() && self.power > 0.0) {
            return Err(Error::InvalidConfig(format!(
                "rate schedule: power must be positive, got {}",
                self.power
            )));
        }
        if self
            .per_dimension
            .is_some_and(|k| !(k.is_finite() && k > 0.0))
        {
            return Err(Error::InvalidConfig(
                "rate schedule: per_dimension must be positive".into(),
            ));
        }
        if !(self.horizon > 0.0 && self.horizon <= 1.0) {
            return Err(Error::InvalidConfig(format!(
                "rate schedule: horizon must be in (0, 1], got {}",
                self.horizon
            )));
        }
        Ok(())
    }
}

/// Run moves (coupled moves) for problems whose coordinates are ordered, so that neighbouring
/// coordinates act together (a route's waypoints, one after another): with a given
/// probability a bee's move changes a contiguous run of coordinates
/// ([`draw_run`](crate::algorithms::operators::draw_run): a log-uniform length up to
/// `longest` of the ordered coordinates) instead of the coordinates its move would pick
/// one by one.
///
/// - An employed bee's eq.-13 move on a run: `v_j = x_j + w_i (e_j − x_j)` for the run's
///   coordinates, `e_j` the eq.-13 value with the bee's one (r1, r2, r3); with eq. 2 (MOABC),
///   as for the onlookers.
/// - An onlooker's eq.-2 move on a run: `v_j = x_j + w_i φ (x_j − k_j)` with one
///   `φ ~ U(−1, 1)` for the whole run
///   ([`abc_run_move`](crate::algorithms::operators::abc_run_move)).
///
/// `w_i` is the [`RunTaper`]'s weight. `None` in [`ColonySettings::run_moves`] (the default
/// of every reading) makes no draw for them: the colony draws only what its other moves
/// draw. A probability of 0 makes no draw either.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunMoves {
    /// Probability, in `[0, 1]`, that an employed bee's move is made on a run.
    pub employed: f64,
    /// Probability, in `[0, 1]`, that an onlooker's move is made on a run.
    pub onlooker: f64,
    /// The longest run as a share, in `(0, 1]`, of the ordered coordinates.
    pub longest: f64,
    /// The first ordered coordinate: coordinates before it are never in a run (a
    /// route's choice of guide, say).
    pub first: usize,
    /// How a run's step is spread over it.
    #[serde(default)]
    pub taper: RunTaper,
}

impl RunMoves {
    /// Checks that the probabilities lie in `[0, 1]` and `longest` in `(0, 1]`.
    pub fn validate(&self) -> Result<()> {
        for (name, p) in [("employed", self.employed), ("onlooker", self.onlooker)] {
            if !(0.0..=1.0).contains(&p) {
                return Err(Error::InvalidConfig(format!(
                    "run moves: {name} must be in [0, 1], got {p}"
                )));
            }
        }
        if !(self.longest > 0.0 && self.longest <= 1.0) {
            return Err(Error::InvalidConfig(format!(
                "run moves: longest must be in (0, 1], got {}",
                self.longest
            )));
        }
        Ok(())
    }
}

/// Everything that distinguishes one multi-objective bee colony from another.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ColonySettings {
    /// Number of food sources SN (= employed bees = onlooker bees).
    pub colony: usize,
    /// Trials without improvement before a source is abandoned to a scout.
    pub limit: usize,
    /// The external archive's capacity and neighbourhood radius.
    pub archive: ArchiveConfig,
    /// The employed bees' move.
    pub employed: EmployedMove,
    /// How archive guides are drawn.
    pub guide: GuideSelection,
    /// Coordinates changed by an eq.-2 move.
    pub dims_per_move: usize,
    /// Greedy selection when neither source nor candidate dominates.
    pub incomparable: IncomparableRule,
    /// How onlookers choose a source.
    pub onlooker_selection: OnlookerSelection,
    /// Where the onlookers' neighbour comes from.
    pub onlooker_neighbour: OnlookerNeighbour,
    /// Where the onlookers' move starts.
    pub onlooker_base: OnlookerBase,
    /// A decaying rate for the employed bees' eq.-13 move, replacing its fixed `rate`
    /// (`None`: the fixed rate).
    pub employed_schedule: Option<RateSchedule>,
    /// A decaying rate for the onlookers' eq.-2 move, replacing `dims_per_move`: the
    /// move changes one random coordinate and each other with the scheduled probability,
    /// each with its own φ (`None`: `dims_per_move` coordinates).
    pub onlooker_schedule: Option<RateSchedule>,
    /// Probability that a scout restarts on the archive's front instead of by eq. 1: at
    /// `x_g + φ (x_g − x_h)` for an archive member x_g (drawn like the guides), its
    /// nearest archive neighbour x_h and one `φ ~ U(−1, 1)` (0: always eq. 1).
    pub scout_line: f64,
    /// Probability that the employed bees' x_gbest is the archive member nearest to the
    /// source in objective space (other than itself) instead of a tournament's (0: never).
    pub employed_near: f64,
    /// A schedule for `employed_near` (the probability follows it; `None`: fixed).
    pub employed_near_schedule: Option<RateSchedule>,
    /// Moves on contiguous runs of coordinates ([`RunMoves`]; `None`: none).
    pub run_moves: Option<RunMoves>,
}

impl ColonySettings {
    /// Checks every parameter; an error names the bad one.
    pub fn validate(&self) -> Result<()> {
        if self.colony < 4 {
            return Err(Error::InvalidConfig(format!(
                "colony must hold at least 4 food sources, got {}",
                self.colony
            )));
        }
        if let EmployedMove::GlobalNeighbourhood { rate, .. } = self.employed {
            if !(0.0..=1.0).contains(&rate) {
                return Err(Error::InvalidConfig(format!(
                    "eq. 13 rate must be in [0, 1], got {rate}"
                )));
            }
        }
        for schedule in [
            self.employed_schedule,
            self.onlooker_schedule,
            self.employed_near_schedule,
        ]
        .into_iter()
        .flatten()
        {
            schedule.validate()?;
        }
        for (name, p) in [
            ("scout_line", self.scout_line),
            ("employed_near", self.employed_near),
        ] {
            if !(0.0..=1.0).contains(&p) {
                return Err(Error::InvalidConfig(format!(
                    "{name} must be in [0, 1], got {p}"
                )));
            }
        }
        if let Some(c) = &self.run_moves {
            c.validate()?;
        }
        if self.dims_per_move == 0 {
            return Err(Error::InvalidConfig(
                "dims_per_move must be positive".into(),
            ));
        }
        self.archive.validate()
    }
}
