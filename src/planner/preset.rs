//! Named planner settings and the stagnation rule's defaults.

use super::Encoding;
use serde::{Deserialize, Serialize};

/// A named set of planner settings.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Preset {
    /// The default: the guided encoding (routes bend round guide paths found on the
    /// visibility graph and a clearance lattice, see [`guides`](super::guides)), so routes wind through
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

    /// The preset's stagnation rule (see [`Planner::patience`](super::Planner::patience)): 10 cycles for guided,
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
        crate::named::parse(&Self::ALL, Self::name, s, "preset", "guided or paper")
    }
}

/// Cycles without a gain of the archive's hypervolume after which a guided plan stops.
pub const DEFAULT_PATIENCE: usize = 10;

/// The stagnation rule an encoding gets unless [`Planner::patience`](super::Planner::patience) sets one: 10 cycles
/// for the guided encoding, none for the paper's line and free encodings (which run every
/// iteration, as printed).
pub fn default_patience(encoding: Encoding) -> Option<usize> {
    (encoding == Encoding::Guided).then_some(DEFAULT_PATIENCE)
}

/// Relative hypervolume gain that counts as progress for [`Planner::patience`](super::Planner::patience).
pub const PATIENCE_GAIN: f64 = 1e-4;
