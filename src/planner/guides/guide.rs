//! What the guide search returns: guides and the lattice bottleneck.

use imoabc_geometry::Point;

/// One guide: a polyline from start to goal and the clearance it was built for.
#[derive(Clone, Debug, PartialEq)]
pub struct Guide {
    /// Start, bends, goal (world coordinates).
    pub points: Vec<Point>,
    /// The clearance the guide keeps (0 for the shortest guide).
    pub clearance: f64,
}

/// The guides of a start–goal pair, and the largest clearance a lattice route has.
#[derive(Clone, Debug, PartialEq)]
pub struct Guides {
    /// The guides, shortest first; empty when no collision-free route was found.
    pub guides: Vec<Guide>,
    /// The lattice bottleneck clearance `B` (0 when only clearance-0 routes exist).
    pub bottleneck: f64,
}
