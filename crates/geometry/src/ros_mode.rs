//! The `mode` of a ROS map_server YAML (a leaf module: errors name it too).

/// A map_server YAML's `mode`: how a pixel's value becomes the cell's.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum RosMode {
    /// `trinary`, map_server's default: occupied, free or unknown by the thresholds, alpha
    /// averaged in with the colour channels.
    #[default]
    Trinary,
    /// `scale`: as trinary here (a cell is an obstacle or not), alpha not averaged in.
    Scale,
    /// `raw`: the pixel value is the cell value as it is (occupancy 0–100 in percent, other
    /// values unknown; for a cost map, the cost); `negate` is ignored.
    Raw,
}

impl RosMode {
    /// The word the YAML writes: `trinary`, `scale` or `raw`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Trinary => "trinary",
            Self::Scale => "scale",
            Self::Raw => "raw",
        }
    }
}

impl std::fmt::Display for RosMode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}
